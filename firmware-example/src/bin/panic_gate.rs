//! `panic_gate`: links only if no kernel call of [`whirl_firmware::cases::CASES`] and no call
//! of the condition monitor can panic: the monitor calls of its fuzzer
//! (`tests/monitor/fuzz_monitor.rs`): `MonitorConfig::{new, validate}`, `Monitor::{new,
//! config, set_baseline, push, pop_event, last_block, dropped_events, rejected_samples,
//! samples}`, `Block::{sync_amplitude, sync_amplitude_x}`, `EventKind::{name, value}`,
//! `FilmModel::{new, set_thermal, set_mass, reset, update}` (the firmware's bearing and the
//! plain test journal with every cavitation model) and `model::stability`. The kernel
//! fuzzer's entry points have their own gates (`panic_gate_{journal,thrust}_{f32,f64}`,
//! [`whirl_firmware::gate`]).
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
use whirl_kernel::{Cavitation, ElrodAdams, HalfSommerfeld, Journal, SwiftStieber, fixtures};
use whirl_monitor::model::stability;
use whirl_monitor::{FilmModel, ModelInput, Monitor, MonitorConfig, Sample};

/// The monitor's film model on an opaque input, its thermal balance, mass and reset too.
fn film_model<C: Cavitation<f32>>(
    film: &Journal<f32, C, { recording::MODEL_NX }, { recording::MODEL_NY }>,
) {
    let mut model = FilmModel::<{ recording::MODEL_NX }, { recording::MODEL_NY }>::new();
    let _ = black_box(model.set_thermal(black_box(None)));
    let _ = black_box(model.set_mass(black_box(None)));
    if black_box(false) {
        model.reset();
    }
    let input = black_box(ModelInput {
        position: [0.0, 0.0],
        speed_rpm: 0.0,
        temperature: 0.0,
    });
    let _ = black_box(model.update(black_box(film), &input));
}

#[entry]
fn main() -> ! {
    for case in CASES {
        let eval = black_box(case.eval);
        let _ = black_box(eval(&black_box(case.inputs)));
    }
    let _ = black_box(MonitorConfig::new(black_box(1.0), black_box(1.0)).validate());
    // The monitor on opaque settings and samples: every sample, block end and event path.
    if let Ok(mut monitor) = Monitor::new(black_box(recording::config())) {
        let _ = black_box(monitor.config());
        let _ = black_box(monitor.set_baseline(black_box([0.0, 0.0])));
        for _ in 0..black_box(1usize) {
            let s = black_box(Sample {
                x: 0.0,
                y: 0.0,
                speed_rpm: 0.0,
            });
            let _ = black_box(monitor.push(&s));
            if let Some(e) = black_box(monitor.pop_event()) {
                let _ = black_box((e.kind.name(), e.kind.value()));
            }
            if let Some(b) = black_box(monitor.last_block()) {
                let _ = black_box((b.sync_amplitude(), b.sync_amplitude_x()));
            }
        }
        let _ = black_box((
            monitor.dropped_events(),
            monitor.rejected_samples(),
            monitor.samples(),
        ));
    }
    let _ = black_box(stability(
        &black_box([[0.0; 2]; 2]),
        &black_box([[0.0; 2]; 2]),
        black_box(0.0),
        black_box(0.0),
    ));
    // The film model on an opaque input: the firmware's bearing, and the plain test journal
    // with every other cavitation model.
    if let Ok(film) = recording::bearing() {
        film_model(&film);
    }
    if let Ok(film) = fixtures::plain_journal(HalfSommerfeld) {
        film_model(&film);
    }
    if let Ok(film) = fixtures::plain_journal(SwiftStieber {
        p_cav: black_box(0.0),
    }) {
        film_model(&film);
    }
    if let Ok(m) = ElrodAdams::new(black_box(0.0))
        && let Ok(film) = fixtures::plain_journal(m)
    {
        film_model(&film);
    }
    loop {
        cortex_m::asm::wfi();
    }
}

whirl_firmware::gate_panic_handler!();
