//! `panic_gate_journal_f64`: links only if none of the journal films' calls of the kernel fuzzer (`tests/kernel/fuzz_kernel.rs`), its pointwise
//! models and thermal helpers, in f64, can panic.
//!
//! The calls and what they cover: [`whirl_firmware::gate`]; the panic handler and how the
//! link fails: `src/bin/panic_gate.rs`. Build it with
//! `cargo build --release --features panic-gate --bin panic_gate_journal_f64`; it is never run.
//! When it fails, `bash tools/panic-sites panic_gate_journal_f64` lists the source lines of the surviving
//! panic paths.
#![no_std]
#![no_main]

use cortex_m_rt::entry;

#[entry]
fn main() -> ! {
    whirl_firmware::gate::journal_entry_points::<f64>();
    loop {
        cortex_m::asm::wfi();
    }
}

whirl_firmware::gate_panic_handler!();
