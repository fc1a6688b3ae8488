//! `panic_gate`: links only if no kernel call of [`whirl_firmware::cases::CASES`] and no call
//! of the condition monitor (a sample, its events, a film model update) can panic.
//!
//! Every case is called through an opaque function pointer on opaque inputs
//! (`core::hint::black_box`), so the optimiser must keep each call valid for any input. The
//! panic handler calls a function that is defined nowhere: if any panic path survives release
//! optimisation with LTO, the handler is reachable and the link fails with
//! `undefined symbol: whirl_kernel_panic_path_is_reachable`. Build it with
//! `cargo build --release --features panic-gate --bin panic_gate`; it is never run.
//! When it fails, `bash tools/panic-sites` lists the source lines of the surviving panic paths.
#![no_std]
#![no_main]

use core::hint::black_box;

use cortex_m_rt::entry;
use whirl_firmware::cases::CASES;
use whirl_firmware::recording;
use whirl_monitor::{FilmModel, ModelInput, Monitor, Sample};

#[entry]
fn main() -> ! {
    for case in CASES {
        let eval = black_box(case.eval);
        let _ = black_box(eval(&black_box(case.inputs)));
    }
    // The monitor on opaque settings and samples: every sample, block end and event path.
    if let Ok(mut monitor) = Monitor::new(black_box(recording::config())) {
        for _ in 0..black_box(1usize) {
            let s = black_box(Sample {
                x: 0.0,
                y: 0.0,
                speed_rpm: 0.0,
            });
            let _ = black_box(monitor.push(&s));
            let _ = black_box(monitor.pop_event());
            let _ = black_box(monitor.last_block());
        }
    }
    // The film model on an opaque input.
    if let Ok(film) = recording::bearing() {
        let mut model = FilmModel::<{ recording::MODEL_NX }, { recording::MODEL_NY }>::new();
        let input = black_box(ModelInput {
            position: [0.0, 0.0],
            speed_rpm: 0.0,
            temperature: 0.0,
        });
        let _ = black_box(model.update(black_box(&film), &input));
    }
    loop {
        cortex_m::asm::wfi();
    }
}

whirl_firmware::gate_panic_handler!();
