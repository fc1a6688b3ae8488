/*
 * icount: a QEMU TCG plugin that counts guest instructions between two marker functions.
 *
 *   qemu-system-arm ... -d plugin \
 *     -plugin ./libicount.so,begin=0xADDR,end=0xADDR[,stack_lo=0xADDR,stack_hi=0xADDR]
 *
 * `begin` and `end` are the addresses of the firmware's `whirl_icount_begin` and
 * `whirl_icount_end` (from llvm-nm; the Thumb bit is ignored). Each execution of the first
 * instruction of `begin` opens a region, the next execution of the first instruction of
 * `end` closes it; the region's count is the number of guest instructions executed in
 * between. Regions are numbered 0, 1, ... in execution order.
 *
 * With `stack_lo`/`stack_hi` (the end of the statics and the initial stack pointer) the
 * plugin also records the lowest address stored to in [stack_lo, stack_hi): the stack
 * high-water mark of the whole run.
 *
 * At exit it prints, through QEMU's log (hence `-d plugin`):
 *   icount region <k> <instructions>
 *   icount total <instructions>
 *   icount stack <bytes>          (only with stack_lo/stack_hi)
 *   icount errors <n>             (unbalanced markers or too many regions; 0 when all is well)
 *
 * These are instruction counts from QEMU's TCG, not cycles: QEMU does not model the
 * pipeline, wait states or the FPU latencies of a real Cortex-M4F.
 */
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "qemu-plugin-v1.h"

QEMU_PLUGIN_EXPORT int qemu_plugin_version = QEMU_PLUGIN_VERSION;

#define MAX_REGIONS 256

static uint64_t begin_pc = UINT64_MAX, end_pc = UINT64_MAX;
static uint64_t stack_lo, stack_hi;
static bool track_stack;

/* Instructions executed so far (single vCPU: mps2 boards have one core). */
static uint64_t executed;
static uint64_t region_start;
static bool in_region;
static uint64_t counts[MAX_REGIONS];
static size_t n_regions;
static unsigned errors;
static uint64_t lowest_store = UINT64_MAX;

static void on_begin(unsigned int vcpu, void *userdata)
{
    (void)vcpu;
    (void)userdata;
    if (in_region) {
        errors++;
    }
    in_region = true;
    region_start = executed;
}

static void on_end(unsigned int vcpu, void *userdata)
{
    (void)vcpu;
    (void)userdata;
    if (!in_region) {
        errors++;
        return;
    }
    in_region = false;
    if (n_regions < MAX_REGIONS) {
        counts[n_regions] = executed - region_start;
    } else {
        errors++;
    }
    n_regions++;
}

static void on_store(unsigned int vcpu, qemu_plugin_meminfo_t info, uint64_t vaddr,
                     void *userdata)
{
    (void)vcpu;
    (void)info;
    (void)userdata;
    if (vaddr >= stack_lo && vaddr < stack_hi && vaddr < lowest_store) {
        lowest_store = vaddr;
    }
}

static void on_translate(qemu_plugin_id_t id, struct qemu_plugin_tb *tb)
{
    (void)id;
    size_t n = qemu_plugin_tb_n_insns(tb);
    for (size_t i = 0; i < n; i++) {
        struct qemu_plugin_insn *insn = qemu_plugin_tb_get_insn(tb, i);
        uint64_t pc = qemu_plugin_insn_vaddr(insn);
        /* Same relative order of callback and count on both markers: the offsets cancel. */
        if (pc == begin_pc) {
            qemu_plugin_register_vcpu_insn_exec_cb(insn, on_begin, QEMU_PLUGIN_CB_NO_REGS, NULL);
        } else if (pc == end_pc) {
            qemu_plugin_register_vcpu_insn_exec_cb(insn, on_end, QEMU_PLUGIN_CB_NO_REGS, NULL);
        }
        qemu_plugin_register_vcpu_insn_exec_inline(insn, QEMU_PLUGIN_INLINE_ADD_U64, &executed, 1);
        if (track_stack) {
            qemu_plugin_register_vcpu_mem_cb(insn, on_store, QEMU_PLUGIN_CB_NO_REGS,
                                             QEMU_PLUGIN_MEM_W, NULL);
        }
    }
}

static void on_atexit(qemu_plugin_id_t id, void *userdata)
{
    (void)id;
    (void)userdata;
    char line[96];
    size_t shown = n_regions < MAX_REGIONS ? n_regions : MAX_REGIONS;
    for (size_t k = 0; k < shown; k++) {
        snprintf(line, sizeof line, "icount region %zu %" PRIu64 "\n", k, counts[k]);
        qemu_plugin_outs(line);
    }
    snprintf(line, sizeof line, "icount total %" PRIu64 "\n", executed);
    qemu_plugin_outs(line);
    if (track_stack) {
        uint64_t used = lowest_store == UINT64_MAX ? 0 : stack_hi - lowest_store;
        snprintf(line, sizeof line, "icount stack %" PRIu64 "\n", used);
        qemu_plugin_outs(line);
    }
    if (in_region) {
        errors++;
    }
    snprintf(line, sizeof line, "icount errors %u\n", errors);
    qemu_plugin_outs(line);
}

static int parse_address(const char *arg, const char *key, uint64_t *out)
{
    size_t len = strlen(key);
    if (strncmp(arg, key, len) != 0 || arg[len] != '=') {
        return 0;
    }
    char *end;
    *out = strtoull(arg + len + 1, &end, 0);
    return *end == '\0' ? 1 : -1;
}

QEMU_PLUGIN_EXPORT int qemu_plugin_install(qemu_plugin_id_t id, const qemu_info_t *info,
                                           int argc, char **argv)
{
    (void)info;
    bool have_begin = false, have_end = false, have_lo = false, have_hi = false;
    for (int i = 0; i < argc; i++) {
        int r;
        if ((r = parse_address(argv[i], "begin", &begin_pc)) != 0) {
            have_begin = r > 0;
        } else if ((r = parse_address(argv[i], "end", &end_pc)) != 0) {
            have_end = r > 0;
        } else if ((r = parse_address(argv[i], "stack_lo", &stack_lo)) != 0) {
            have_lo = r > 0;
        } else if ((r = parse_address(argv[i], "stack_hi", &stack_hi)) != 0) {
            have_hi = r > 0;
        } else {
            r = -1;
        }
        if (r < 0) {
            fprintf(stderr, "icount: bad argument '%s'\n", argv[i]);
            return -1;
        }
    }
    if (!have_begin || !have_end) {
        fprintf(stderr, "icount: needs begin=ADDR,end=ADDR\n");
        return -1;
    }
    /* Thumb function symbols carry bit 0; instruction addresses do not. */
    begin_pc &= ~(uint64_t)1;
    end_pc &= ~(uint64_t)1;
    if (begin_pc == end_pc) {
        fprintf(stderr, "icount: begin and end markers share an address\n");
        return -1;
    }
    track_stack = have_lo && have_hi && stack_hi > stack_lo;
    qemu_plugin_register_vcpu_tb_trans_cb(id, on_translate);
    qemu_plugin_register_atexit_cb(id, on_atexit, NULL);
    return 0;
}
