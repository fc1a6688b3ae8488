//! `monitor`: the condition-monitoring demo. Evaluates the kernel on fixed inputs, prints the
//! results and exits through semihosting with code 0 only if every output matches the value
//! the host computed for the same inputs.
#![no_std]
#![no_main]

use cortex_m_rt::{ExceptionFrame, entry, exception};
use cortex_m_semihosting::{debug, hprintln};
use panic_semihosting as _;

#[entry]
fn main() -> ! {
    hprintln!("whirl condition-monitoring demo: whirl-kernel on Cortex-M4F, f32");
    let summary = whirl_firmware::run();
    hprintln!(
        "{} outputs match the host, {} differ (largest difference {} ulp, budget rel {:e})",
        summary.passed,
        summary.failed,
        summary.max_ulp,
        whirl_firmware::RTOL_HOST_VS_TARGET
    );
    if summary.failed == 0 && summary.passed > 0 {
        debug::exit(debug::EXIT_SUCCESS);
    } else {
        debug::exit(debug::EXIT_FAILURE);
    }
    // Only reached if no debugger or emulator handles semihosting.
    loop {
        cortex_m::asm::wfi();
    }
}

/// A fault ends the run at once with a failure code, instead of hanging until the timeout.
#[allow(
    unsafe_code,
    reason = "cortex-m-rt requires the HardFault handler to be an unsafe fn"
)]
#[exception]
unsafe fn HardFault(frame: &ExceptionFrame) -> ! {
    hprintln!("HardFault at pc {:#010x}", frame.pc());
    debug::exit(debug::EXIT_FAILURE);
    loop {
        cortex_m::asm::wfi();
    }
}
