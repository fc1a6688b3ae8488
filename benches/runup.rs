//! Run-up step timings: one accepted step of the built-in reference turbocharger (two
//! semi-floating ring bearings, each an inner and an outer film, and two 8-pad thrust faces;
//! lumped thermal state) at the two presets, from the same state every time.
//!
//! - `step_seed`: the seed preset (80 × 13 journal films, 30 × 12 per thrust pad, rtol =
//!   atol = 1e-4), the state after [`WARM_STEPS`] steps of the run-up: what one step of
//!   `whirl runup --preset seed` costs (the whole run takes ~160 k of them).
//! - `step_quick`: the same at the quick preset (32 × 8, 8 × 6, 1e-3).
//!
//! Each sample restores the run from bytes ([`RunUp::restore`], untimed) and times one
//! [`RunUp::step`]. Before timing, the bench prints what [`WARM_STEPS`] steps cost by kind of
//! film solve and by film (the run's own counters, as in `run.json`'s `cost`).
//!
//! With `WHIRL_BENCH_SCALING=1` it first prints the mean cost of a step over [`WARM_STEPS`]
//! steps for each journal grid (32 × 8 … 160 × 26, thrust pads at 30 × 12) at both presets'
//! tolerances: docs/performance.md's scaling table.
//!
//! `cargo bench --bench runup`.

// criterion_group! generates an undocumented function.
#![allow(missing_docs)]

use core::time::Duration;
use criterion::{Criterion, criterion_group, criterion_main};
use whirl::sim::cli::runup::{Preset, load};
use whirl::sim::runup::{RunUp, SolveKind};

/// Steps run before the state the bench restores (the films warm, the start's transient
/// under way).
const WARM_STEPS: usize = 200;

/// The mean wall time of a step (ms) over [`WARM_STEPS`] steps from the start of the
/// built-in case at the seed preset with journal grid `grid` and tolerance `tol`.
fn scaling_point(grid: (usize, usize), tol: f64) -> f64 {
    let (mut case, rotor, _, _) = load(None, Some(Preset::Seed)).expect("built-in case");
    for f in &mut case.film {
        (f.grid.nx, f.grid.ny) = grid;
        if let Some(r) = &mut f.ring {
            r.outer_grid = Some(whirl::sim::config::GridConfig {
                nx: grid.0,
                ny: grid.1,
            });
        }
    }
    case.integration.rtol = tol;
    case.integration.atol = tol;
    let mut run = RunUp::new(&case, &rotor).expect("run-up model");
    let start = std::time::Instant::now();
    for _ in 0..WARM_STEPS {
        run.step().expect("run-up step");
    }
    1e3 * start.elapsed().as_secs_f64() / WARM_STEPS as f64
}

fn prepared(preset: Preset) -> (RunUp, Vec<u8>) {
    let (case, rotor, _, _) = load(None, Some(preset)).expect("built-in case");
    let mut run = RunUp::new(&case, &rotor).expect("run-up model");
    let start = std::time::Instant::now();
    for _ in 0..WARM_STEPS {
        run.step().expect("run-up step");
    }
    let wall = start.elapsed().as_secs_f64();
    let st = run.stats();
    eprintln!(
        "{preset:?}: {WARM_STEPS} steps to t = {:.4} s in {wall:.2} s ({:.2} ms a step), {} rejected",
        run.time(),
        1e3 * wall / WARM_STEPS as f64,
        st.rejected_steps
    );
    for k in SolveKind::ALL {
        let c = st.film_solves_by_kind[k as usize];
        eprintln!(
            "  {:<12} {:>7} solves {:>8} kernel iterations {:>8.3} s",
            k.key(),
            c.solves,
            c.kernel_iterations,
            c.wall_s
        );
    }
    for (name, c) in run.film_names().iter().zip(&st.film_solves_by_film) {
        eprintln!(
            "  film {:<18} {:>7} solves {:>8} kernel iterations {:>8.3} s CPU",
            name, c.solves, c.kernel_iterations, c.wall_s
        );
    }
    let bytes = run.save().expect("run-up state");
    (run, bytes)
}

fn bench(cr: &mut Criterion) {
    if std::env::var_os("WHIRL_BENCH_SCALING").is_some() {
        for grid in [(32, 8), (48, 10), (80, 13), (160, 26)] {
            for tol in [1e-3, 1e-4] {
                eprintln!(
                    "scaling: journal films {}x{}, thrust pads 30x12, tolerance {tol:.0e}: {:.2} ms a step",
                    grid.0,
                    grid.1,
                    scaling_point(grid, tol)
                );
            }
        }
    }
    let mut g = cr.benchmark_group("runup");
    g.sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(5));
    for (name, preset) in [("step_quick", Preset::Quick), ("step_seed", Preset::Seed)] {
        let (mut run, bytes) = prepared(preset);
        g.bench_function(name, |b| {
            b.iter_custom(|iters| {
                let mut total = Duration::ZERO;
                for _ in 0..iters {
                    run.restore(&bytes).expect("restore");
                    let start = std::time::Instant::now();
                    run.step().expect("run-up step");
                    total += start.elapsed();
                }
                total
            });
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
