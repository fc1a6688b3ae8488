//! Instruction-count markers.
//!
//! The QEMU TCG plugin `tools/qemu-icount` counts the guest instructions executed from the
//! first instruction of [`whirl_icount_begin`] to the first instruction of
//! [`whirl_icount_end`], once per pair, and prints one count per region in order. The
//! firmware prints `region <k> <name>` before region `k`, and the CI script joins the two.
//! The addresses come from `llvm-nm`, hence the unmangled names; the bodies differ so the
//! linker cannot fold the two functions into one address.
//!
//! QEMU counts instructions, not cycles: on a Cortex-M4F a load takes 2 cycles, a taken branch
//! 2-4, a VDIV.F32 14, so cycles are roughly 1.2-2x the count for this kind of code.

use core::hint::black_box;

use crate::cases::{KernelError, Values};

/// Name printed for region 0, the calibration of the markers themselves.
pub const OVERHEAD_NAME: &str = "marker_overhead";

/// Opens a measured region. Does nothing but exist at a known address.
#[allow(
    unsafe_code,
    reason = "no_mangle gives the plugin a stable symbol name to find"
)]
#[unsafe(no_mangle)]
#[inline(never)]
pub extern "C" fn whirl_icount_begin() {
    black_box(0xB1u32);
}

/// Closes a measured region. A body different from [`whirl_icount_begin`]'s.
#[allow(
    unsafe_code,
    reason = "no_mangle gives the plugin a stable symbol name to find"
)]
#[unsafe(no_mangle)]
#[inline(never)]
pub extern "C" fn whirl_icount_end() {
    black_box(0xE2u32);
}

/// Runs `f` between the two markers and returns its result.
#[inline(always)]
pub fn measure<R>(f: impl FnOnce() -> R) -> R {
    whirl_icount_begin();
    let r = f();
    whirl_icount_end();
    r
}

/// The calibration call of region 0: an indirect call that copies its inputs to its result,
/// which every measured case also does.
pub fn identity(x: &Values) -> Result<Values, KernelError> {
    Ok(*x)
}
