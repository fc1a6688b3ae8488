//! Film solve timings.
//!
//! - `film_80x13_f64`: the seed-like inner film (three lobes, three fed grooves, free-draining
//!   edges, two-phase) on the seed's journal grid, 1500 Hz, 10 µm below centre. `cold`
//!   forgets the warm start before every solve (full-film step, then Newton); `warm_1pct`
//!   alternates between two positions 1 % apart, each solve warm-started from the other's
//!   solution (the situation inside a time integrator).
//! - `film_32x8_f32`: the same film in single precision on a firmware-sized grid, warm.
//! - `film_ci`: the same three cases with a short measurement, for quick runs
//!   (`cargo bench --bench film -- film_ci`).
//!
//! Targets (not asserted): 80 × 13 f64 warm ≤ 1 ms, cold ≤ 5 ms; 32 × 8 f32 warm ≤ 50 µs.

use core::hint::black_box;
use core::time::Duration;
use criterion::{BenchmarkGroup, Criterion, criterion_main, measurement::WallTime};
use whirl_kernel::fixtures::{self, AMBIENT, TEMPERATURE};
use whirl_kernel::{FilmState, Journal, Kinematics, Pose, Real, SolveOptions, TwoPhase, Workspace};

/// Journal speed of the seed-like inner film, rad/s (1500 Hz).
const OMEGA: f64 = 1500.0 * core::f64::consts::TAU;
/// Journal position below the bore centre, m (ε ≈ 0.5 of the minimum lobe clearance).
const E_DOWN: f64 = 10e-6;
/// Relative position change between the two alternating warm solves.
const STEP: f64 = 0.01;

fn kin<T: Real>(ey: f64) -> Kinematics<T> {
    Kinematics::steady(
        Pose {
            ex: T::ZERO,
            ey: T::from_f64(ey),
            gx: T::ZERO,
            gy: T::ZERO,
        },
        T::from_f64(OMEGA),
        T::from_f64(TEMPERATURE),
    )
}

/// A film with its state and workspace on the heap, warmed up at the base position.
struct Case<T: Real, const NX: usize, const NY: usize> {
    journal: Journal<T, TwoPhase<T>, NX, NY>,
    state: Box<FilmState<T, NX, NY>>,
    ws: Box<Workspace<T, NX, NY>>,
    kin: [Kinematics<T>; 2],
    opts: SolveOptions<T>,
}

impl<T: Real, const NX: usize, const NY: usize> Case<T, NX, NY> {
    fn new() -> Self {
        let journal = fixtures::seed_inner_film::<T, _, NX, NY>(fixtures::two_phase::<T>())
            .expect("seed-like inner film");
        let mut c = Self {
            journal,
            state: Box::new(FilmState::new(T::from_f64(AMBIENT))),
            ws: Box::new(Workspace::new()),
            kin: [kin(-E_DOWN), kin(-E_DOWN * (1.0 + STEP))],
            opts: SolveOptions::default(),
        };
        c.solve(0);
        c
    }

    fn solve(&mut self, which: usize) -> [T; 2] {
        self.journal
            .solve(
                &mut self.state,
                &mut self.ws,
                black_box(&self.kin[which]),
                black_box(&self.opts),
            )
            .expect("film solve")
            .force
    }
}

fn cold<T: Real, const NX: usize, const NY: usize>(g: &mut BenchmarkGroup<'_, WallTime>) {
    let mut c = Case::<T, NX, NY>::new();
    g.bench_function("cold", |b| {
        b.iter(|| {
            c.state.reset();
            c.solve(0)
        })
    });
}

fn warm<T: Real, const NX: usize, const NY: usize>(g: &mut BenchmarkGroup<'_, WallTime>) {
    let mut c = Case::<T, NX, NY>::new();
    let mut which = 0;
    g.bench_function("warm_1pct", |b| {
        b.iter(|| {
            which ^= 1;
            c.solve(which)
        })
    });
}

fn film_80x13_f64(cr: &mut Criterion) {
    let mut g = cr.benchmark_group("film_80x13_f64");
    cold::<f64, 80, 13>(&mut g);
    warm::<f64, 80, 13>(&mut g);
    g.finish();
}

fn film_32x8_f32(cr: &mut Criterion) {
    let mut g = cr.benchmark_group("film_32x8_f32");
    warm::<f32, 32, 8>(&mut g);
    g.finish();
}

fn film_ci(cr: &mut Criterion) {
    let mut g = cr.benchmark_group("film_ci");
    g.measurement_time(Duration::from_secs(1))
        .warm_up_time(Duration::from_millis(300))
        .sample_size(10);
    {
        let mut c = Case::<f64, 80, 13>::new();
        g.bench_function("80x13_f64_cold", |b| {
            b.iter(|| {
                c.state.reset();
                c.solve(0)
            })
        });
        let mut which = 0;
        g.bench_function("80x13_f64_warm_1pct", |b| {
            b.iter(|| {
                which ^= 1;
                c.solve(which)
            })
        });
    }
    {
        let mut c = Case::<f32, 32, 8>::new();
        let mut which = 0;
        g.bench_function("32x8_f32_warm_1pct", |b| {
            b.iter(|| {
                which ^= 1;
                c.solve(which)
            })
        });
    }
    g.finish();
}

/// The macro's generated function has no doc comment: keep it out of the crate's public items.
mod groups {
    use super::{film_32x8_f32, film_80x13_f64, film_ci};
    criterion::criterion_group!(benches, film_80x13_f64, film_32x8_f32, film_ci);
}
criterion_main!(groups::benches);
