//! Floating-ring bearing timings: the example semi-floating ring (examples/floating_ring.toml:
//! three-lobe inner film fed by three channels, squeeze-film outer land with a circumferential
//! groove, two-phase, both films 80 × 13, f64).
//!
//! - `coupled_warm_1pct`: one coupled solve of both films (inner film with its channels, outer
//!   film), alternating between two states 1 % apart in journal position and squeeze velocity,
//!   each warm-started from the other's solution: the cost per ring bearing per film
//!   evaluation of a run-up step.
//! - `equilibrium`: the static equilibrium of shaft and ring from cold films (what
//!   `whirl bearing` does).
//!
//! `cargo bench --bench ring`; the `ring_ci` group is short (`-- ring_ci`).

// criterion_group! generates an undocumented function.
#![allow(missing_docs)]

use core::hint::black_box;
use core::time::Duration;
use criterion::{Criterion, criterion_group, criterion_main};
use whirl::sim::config::BearingCase;
use whirl::sim::film::{FilmMotion, FilmSpec, Linearise};
use whirl::sim::ring::{FloatingRing, build_ring};

fn case() -> BearingCase {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/floating_ring.toml");
    BearingCase::from_file(std::path::Path::new(path)).expect("example ring case")
}

fn ring(c: &BearingCase) -> FloatingRing {
    let ring = c.ring.as_ref().expect("a [ring] table");
    let spec = FilmSpec::of_case(c);
    build_ring(&spec, ring, (c.grid.nx, c.grid.ny), "bench", "").expect("ring films")
}

fn bench(cr: &mut Criterion) {
    let c = case();
    let omega = whirl::sim::units::rad_per_s(c.operating.speed_rpm);
    // Inner film: journal 0.3 of its smallest clearance below centre; outer film: ring at
    // 0.5 of its clearance, squeezing downwards at 1 mm/s.
    let ci = 4.0e-5 * 0.7;
    let co = 7.0e-5;
    let motions = |s: f64| {
        (
            FilmMotion {
                pose: [0.0, -0.3 * ci * s, 0.0, 0.0],
                omega,
                ..FilmMotion::default()
            },
            FilmMotion {
                pose: [0.0, -0.5 * co * s, 0.0, 0.0],
                rate: [0.0, -1e-3 * s, 0.0, 0.0],
                ..FilmMotion::default()
            },
        )
    };
    let mut r = ring(&c);
    let states = [motions(1.0), motions(1.01)];
    for _ in 0..2 {
        for (a, b) in &states {
            let li = r
                .inner
                .evaluate(a, None, Linearise::No)
                .expect("inner film");
            let lo = r
                .outer
                .evaluate(b, None, Linearise::No)
                .expect("outer film");
            eprintln!(
                "ring: warm Newton iterations inner {}, outer {}",
                li.iterations, lo.iterations
            );
        }
    }
    let mut g = cr.benchmark_group("ring_ci");
    g.sample_size(20)
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(2));
    let mut k = 0;
    g.bench_function("coupled_warm_1pct_80x13", |b| {
        b.iter(|| {
            k ^= 1;
            let (a, o) = &states[k];
            let li = r.inner.evaluate(a, None, Linearise::No).expect("inner");
            let lo = r.outer.evaluate(o, None, Linearise::No).expect("outer");
            black_box((li.force, lo.force))
        })
    });
    g.bench_function("equilibrium_80x13", |b| {
        b.iter(|| {
            let mut fresh = ring(&c);
            let load = c.operating.load.expect("load");
            black_box(
                fresh
                    .equilibrium(load, [0.0, -9.80665], omega)
                    .expect("equilibrium")
                    .outer
                    .position,
            )
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
