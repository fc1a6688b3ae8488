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
//! - `film_80x13_f64_field`: the 80 × 13 film of `film_80x13_f64` with an exponential
//!   viscosity law (0.02 Pa·s at the fixtures' temperature, −3 %/K), warm (`warm_1pct` as
//!   above), without a temperature field, with a uniform one at the film temperature
//!   (`warm_1pct_uniform_field`: the same Newton path and results, bitwise, so the
//!   difference is the field's own cost: its pass over the faces and the node temperatures
//!   of the solubility, whose temperature terms the uniform loops hoist), and with a hot spot
//!   (`warm_1pct_hot_spot`: +30 K at the minimum film, 0.5 rad wide, over ±5 K across the
//!   width, the viscosity varying 3.3x over the film: another film, whose warm solves take 4
//!   and 6 Newton iterations where the uniform film's take 5 and 3)
//!   (`cargo bench --bench film -- field`). Measured, machine idle: 294 µs, 325 µs (+11 %:
//!   the solubility's temperature terms per node, several divisions a node in each
//!   fraction and trial-point loop, and the pass over the faces) and 454 µs.
//! - `thrust_8x30x12_f64`: the 8-pad thrust film of the kernel's thrust tests
//!   (`tests/kernel/thrust.rs`: r 8-16 mm, 10° feed grooves at 3 bar, 60 % taper of 25 µm,
//!   12 µm land gap, 60 000 rpm, two-phase, free-draining edges, centrifugal flow) on the
//!   seed's pad grid, 30 × 12 per pad, all 8 pads per solve; the runner tilted by
//!   (2, −1)·10⁻⁴ rad. `cold` forgets every pad's warm start before each solve; `warm_1pct`
//!   alternates between that pose and one moved axially by 1 % of the land gap and tilted
//!   1 % further, each solve warm-started from the other's solution
//!   (`cargo bench --bench film -- thrust`).
//!
//! Targets (not asserted): 80 × 13 f64 warm ≤ 1 ms, cold ≤ 5 ms; 32 × 8 f32 warm ≤ 50 µs;
//! thrust 8 × 30 × 12 f64 (all pads) warm ≤ 1 ms, cold ≤ 10 ms (measured, machine idle: cold
//! 0.750 ms, warm 0.680 ms, 1 Newton iteration per pad; 0.84 ms warm, 2 iterations, while the
//! pads tried chord steps on each other's factors).

use core::hint::black_box;
use core::time::Duration;
use criterion::{BenchmarkGroup, Criterion, criterion_main, measurement::WallTime};
use whirl_kernel::fixtures::{self, AMBIENT, TEMPERATURE};
use whirl_kernel::{
    Boundary, Edges, Field, FilmState, Fluid, Journal, Kinematics, Pose, Real, SolveOptions,
    Thrust, ThrustKinematics, ThrustPads, TwoPhase, Viscosity, Workspace,
};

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
        Self::of(journal, None)
    }

    /// The seed-like film with the exponential oil of `film_80x13_f64_field`, without a
    /// temperature field, with a uniform one at the film temperature or with the hot spot.
    fn exponential_oil(field: Option<bool>) -> Self {
        let mut journal = fixtures::seed_inner_film::<T, _, NX, NY>(fixtures::two_phase::<T>())
            .expect("seed-like inner film");
        journal.fluid.viscosity = Viscosity::Exponential {
            eta_ref: T::from_f64(0.02),
            t_ref: T::from_f64(TEMPERATURE),
            beta: T::from_f64(0.03),
        };
        let field = field.map(|hot| {
            let mut t = Box::new([[T::from_f64(TEMPERATURE); NY]; NX]);
            for (i, ti) in t.iter_mut().enumerate().filter(|_| hot) {
                // The minimum film of the journal below the centre: θ = 270°.
                let d = (journal.grid.theta(i).to_f64() - 1.5 * core::f64::consts::PI) / 0.5;
                for (j, v) in ti.iter_mut().enumerate() {
                    let y = (journal.grid.y(j) / journal.grid.width).to_f64();
                    *v = T::from_f64(TEMPERATURE + 30.0 * (-d * d).exp() + 10.0 * y);
                }
            }
            t
        });
        Self::of(journal, field)
    }

    fn of(journal: Journal<T, TwoPhase<T>, NX, NY>, field: Option<Box<Field<T, NX, NY>>>) -> Self {
        let mut c = Self {
            journal,
            state: Box::new(FilmState::new(T::from_f64(AMBIENT))),
            ws: Box::new(Workspace::new()),
            kin: [kin(-E_DOWN), kin(-E_DOWN * (1.0 + STEP))],
            opts: SolveOptions::default(),
        };
        if let Some(t) = field {
            c.ws.set_temperature_field(&c.journal.fluid, &t)
                .expect("temperature field");
        }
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

fn film_80x13_f64_field(cr: &mut Criterion) {
    let mut g = cr.benchmark_group("film_80x13_f64_field");
    for (name, field) in [
        ("warm_1pct", None),
        ("warm_1pct_uniform_field", Some(false)),
        ("warm_1pct_hot_spot", Some(true)),
    ] {
        let mut c = Case::<f64, 80, 13>::exponential_oil(field);
        let mut which = 0;
        g.bench_function(name, |b| {
            b.iter(|| {
                which ^= 1;
                c.solve(which)
            })
        });
    }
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

/// Cells per pad pitch of the seed's thrust grid.
const THRUST_NX: usize = 30;
/// Radial nodes of the seed's thrust grid.
const THRUST_NY: usize = 12;

/// The 8-pad reference thrust film of `tests/kernel/thrust.rs` (with centrifugal flow), its
/// states (one per pad) and workspace on the heap, warmed up at the base pose.
struct ThrustCase {
    bearing: Thrust<f64, TwoPhase<f64>, THRUST_NX, THRUST_NY>,
    states: Vec<FilmState<f64, THRUST_NX, THRUST_NY>>,
    ws: Box<Workspace<f64, THRUST_NX, THRUST_NY>>,
    kin: [ThrustKinematics<f64>; 2],
    opts: SolveOptions<f64>,
}

impl ThrustCase {
    fn new() -> Self {
        let land_gap = 12e-6;
        let pads =
            ThrustPads::new(8, 10f64.to_radians(), 0.6, 25e-6, land_gap, 2e-4).expect("pads");
        let bearing = Thrust::new(
            0.008,
            0.016,
            pads,
            fixtures::two_phase(),
            Fluid {
                density: fixtures::OIL_DENSITY,
                specific_heat: 1900.0,
                conductivity: 0.13,
                viscosity: Viscosity::Constant(0.01),
            },
            Boundary {
                ambient_pressure: AMBIENT,
                supply_pressure: 3e5,
                edges: Edges::FreeDraining,
            },
            true,
        )
        .expect("reference thrust film");
        let omega = 60_000.0 / 60.0 * core::f64::consts::TAU;
        let pose = |axial: f64, tilt: [f64; 2]| ThrustKinematics {
            tilt,
            ..ThrustKinematics::steady(axial, omega, TEMPERATURE)
        };
        let tilt = [2e-4, -1e-4];
        let moved = [tilt[0] * (1.0 + STEP), tilt[1] * (1.0 + STEP)];
        let mut c = Self {
            states: vec![FilmState::new(AMBIENT); bearing.n_pads()],
            bearing,
            ws: Box::new(Workspace::new()),
            kin: [pose(0.0, tilt), pose(STEP * land_gap, moved)],
            opts: SolveOptions::default(),
        };
        c.solve(0);
        c
    }

    fn solve(&mut self, which: usize) -> f64 {
        self.bearing
            .solve(
                &mut self.states,
                &mut self.ws,
                black_box(&self.kin[which]),
                black_box(&self.opts),
            )
            .expect("thrust film solve")
            .axial_force
    }
}

fn thrust_8x30x12_f64(cr: &mut Criterion) {
    let mut g = cr.benchmark_group("thrust_8x30x12_f64");
    {
        let mut c = ThrustCase::new();
        g.bench_function("cold", |b| {
            b.iter(|| {
                for s in c.states.iter_mut() {
                    s.reset();
                }
                c.solve(0)
            })
        });
    }
    {
        let mut c = ThrustCase::new();
        let mut which = 0;
        g.bench_function("warm_1pct", |b| {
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
    use super::{film_32x8_f32, film_80x13_f64, film_80x13_f64_field, film_ci, thrust_8x30x12_f64};
    criterion::criterion_group!(
        benches,
        film_80x13_f64,
        film_80x13_f64_field,
        film_32x8_f32,
        film_ci,
        thrust_8x30x12_f64
    );
}
criterion_main!(groups::benches);
