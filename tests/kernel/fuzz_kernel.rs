//! Fuzzing of the kernel's public entry points (proptest): every call, at arbitrary inputs,
//! returns `Ok` with every output finite, or one of its documented errors, and never panics
//! nor works past its iteration budget. Inputs are drawn far outside the physical range on
//! purpose: NaN, ±inf, zero, negative, subnormal, huge and tiny values of every parameter,
//! pose, rate and option ([`wild`]), next to physical ones, in `f64` and `f32`.
//!
//! Where the film, thrust and monitor code runs on firmware, a panic or a NaN that leaves a
//! call is a field failure; this is the test of that contract. What is covered and how to
//! run the long campaign: `docs/fuzzing.md`. The default case counts keep the CI tier short;
//! `WHIRL_FUZZ_CASES=N` runs N cases per property. Shrunk failures are kept as named tests at
//! the end of this file (and proptest's seeds in `tests/proptest-regressions/fuzz_kernel.txt`).

use core::f64::consts::TAU;
use proptest::prelude::*;
use whirl_kernel::{
    AxialGroove, Boundary, Cavitation, Channel, CircumferentialGroove, Edges, ElrodAdams,
    FilmFlows, FilmFluxes, FilmOutput, FilmState, Fluid, Grid, Grooved, HalfSommerfeld, Journal,
    Kinematics, LumpedFilm, Multilobe, NotFed, ParamError, PlainBore, Pose, PoseRate, Real,
    SolveError, SolveOptions, StorageTolerance, SwiftStieber, ThermalClearance, ThermalNetwork,
    Thrust, ThrustKinematics, ThrustOutput, ThrustPads, TimeScheme, Transient, TwoPhase, Viscosity,
    ViscosityTable, Workspace,
};

// ---------------------------------------------------------------------------------------
// Budgets and case counts
// ---------------------------------------------------------------------------------------

/// Journal grid of the fuzzed films: the kernel's smallest admissible circumferential count
/// times two, and a few axial rows; small, so a case costs well under a millisecond, and
/// coarse, which is where a film is most fragile.
const NX: usize = 16;
const NY: usize = 6;
/// Thrust pad grid (one pad's sector).
const TX: usize = 8;
const TY: usize = 5;

/// Outer iterations of `Journal::equilibrium` (its `max_outer`): the bound on the iteration
/// count it reports with `NotConverged`.
const JOURNAL_EQUILIBRIUM_ITERATIONS: u16 = 60;
/// Newton steps of `Thrust::equilibrium` (its `EQUILIBRIUM_ITERATIONS`).
const THRUST_EQUILIBRIUM_ITERATIONS: u16 = 60;
/// GMRES iterations of `Journal::dynamic_coefficients` at most (12-vector restarts, 20
/// cycles): the bound on what it reports with `NotConverged`.
const DYNAMIC_ITERATIONS: u16 = 240;

/// Cases per property of the CI tier: the journal calls, the thrust calls, and each of the
/// pointwise properties (cavitation, gaps, viscosity, thermal). Sized so that the whole fuzz
/// set stays well inside its share of CI (measured in `docs/fuzzing.md`).
const JOURNAL_CASES: u32 = 6000;
const THRUST_CASES: u32 = 3000;
const POINTWISE_CASES: u32 = 20000;

/// Cases per property: the CI tier's, or `WHIRL_FUZZ_CASES` for a long run.
fn cases(ci: u32) -> u32 {
    std::env::var("WHIRL_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(ci)
}

fn config(ci: u32) -> ProptestConfig {
    ProptestConfig {
        cases: cases(ci),
        // A rejected case is one outside a documented domain (`prop_assume!`).
        max_global_rejects: u32::MAX,
        max_local_rejects: u32::MAX,
        ..ProptestConfig::default()
    }
}

// ---------------------------------------------------------------------------------------
// Inputs
// ---------------------------------------------------------------------------------------

/// Values every parameter is tried at: the non-finite ones, signed zeros, the extremes of
/// both scalars (f32's overflow to inf when narrowed), subnormals, and ±1.
const SPECIALS: [f64; 18] = [
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    0.0,
    -0.0,
    1.0,
    -1.0,
    f64::MIN_POSITIVE,
    5e-324,
    -5e-324,
    f64::MAX,
    -f64::MAX,
    1e-300,
    1e300,
    1e-40,
    3.5e38,
    f32::MAX as f64,
    f32::MIN_POSITIVE as f64,
];

/// A parameter around its `nominal` value: mostly physical (a factor 0.5 to 2), often any
/// decade from 1e-40 to 1e40 of it with either sign, sometimes a special value.
fn wild(nominal: f64) -> BoxedStrategy<f64> {
    prop_oneof![
        5 => (0.5..2.0f64).prop_map(move |s| nominal * s),
        3 => (-40i32..=40, any::<bool>(), 1.0..10.0f64)
            .prop_map(move |(e, neg, m)| {
                let v = nominal * m * 10f64.powi(e);
                if neg { -v } else { v }
            }),
        2 => prop::sample::select(SPECIALS.to_vec()),
    ]
    .boxed()
}

/// A parameter in `nominal·[lo, hi)`, [`wild`] with odds `(10 − p) : 12 p`: a film has a
/// dozen such parameters, and about two cases in three should build and solve (measured on
/// the CI tier's cases; the rest probe the validation), so each is wild only now and then.
fn mostly(nominal: f64, lo: f64, hi: f64, p: u32) -> BoxedStrategy<f64> {
    prop_oneof![12 * p => (lo..hi).prop_map(move |s| nominal * s), (10 - p) => wild(nominal)]
        .boxed()
}

/// A film's bore profile: the clearance (m) and what surrounds it.
#[derive(Clone, Debug)]
enum Bore {
    Plain(f64),
    Lobes {
        lobes: u8,
        clearance: f64,
        preload: f64,
        first: f64,
    },
    /// Plain bore with axial supply grooves (`fed`: held at supply pressure, else [`NotFed`]).
    Grooved {
        clearance: f64,
        grooves: Vec<[f64; 4]>,
        fed: bool,
    },
    /// A squeeze-film land split by a circumferential supply groove.
    Circumferential {
        clearance: f64,
        width: f64,
        depth: f64,
    },
}

fn bore() -> impl Strategy<Value = Bore> {
    let c = || mostly(5e-5, 0.5, 2.0, 8);
    prop_oneof![
        c().prop_map(Bore::Plain),
        (
            prop_oneof![4 => 2u8..=5, 1 => any::<u8>()],
            c(),
            mostly(0.3, 0.0, 2.5, 7),
            wild(1.5)
        )
            .prop_map(|(lobes, clearance, preload, first)| Bore::Lobes {
                lobes,
                clearance,
                preload,
                first,
            }),
        (
            c(),
            prop::collection::vec(
                (
                    wild(1.5),
                    mostly(0.3, 0.2, 2.0, 7),
                    mostly(0.015, 0.3, 1.2, 7),
                    wild(2e-4)
                )
                    .prop_map(|(a, b, l, d)| [a, b, l, d]),
                0..3
            ),
            prop::bool::weighted(0.8)
        )
            .prop_map(|(clearance, grooves, fed)| Bore::Grooved {
                clearance,
                grooves,
                fed,
            }),
        (c(), mostly(0.005, 0.5, 2.0, 7), wild(5e-4)).prop_map(|(clearance, width, depth)| {
            Bore::Circumferential {
                clearance,
                width,
                depth,
            }
        }),
    ]
}

/// A viscosity law with its parameters as drawn (validated only by the kernel).
fn viscosity() -> impl Strategy<Value = Viscosity<f64>> {
    prop_oneof![
        4 => mostly(0.02, 0.5, 2.0, 7).prop_map(Viscosity::Constant),
        1 => (wild(5e-5), wild(900.0), wild(-160.0)).prop_map(|(a, b, c)| Viscosity::Vogel { a, b, c }),
        1 => (wild(0.02), wild(323.0), wild(0.03)).prop_map(|(eta_ref, t_ref, beta)| {
            Viscosity::Exponential { eta_ref, t_ref, beta }
        }),
        1 => prop::collection::vec((wild(320.0), wild(0.02)), 0..5).prop_map(|mut pts| {
            // Mostly increasing temperatures, so some tables are valid.
            pts.sort_by(|a, b| a.0.total_cmp(&b.0));
            match ViscosityTable::new(&pts) {
                Ok(t) => Viscosity::Table(t),
                Err(_) => Viscosity::Constant(f64::NAN),
            }
        }),
    ]
}

fn fluid() -> impl Strategy<Value = Fluid<f64>> {
    (
        mostly(850.0, 0.8, 1.2, 8),
        wild(1900.0),
        wild(0.13),
        viscosity(),
    )
        .prop_map(|(density, specific_heat, conductivity, viscosity)| Fluid {
            density,
            specific_heat,
            conductivity,
            viscosity,
        })
}

fn boundary() -> impl Strategy<Value = Boundary<f64>> {
    (
        mostly(1e5, 0.5, 2.0, 8),
        mostly(2e5, 0.5, 3.0, 8),
        prop::bool::ANY,
    )
        .prop_map(|(a, s, free)| Boundary {
            ambient_pressure: a,
            supply_pressure: s,
            edges: if free {
                Edges::FreeDraining
            } else {
                Edges::Ambient
            },
        })
}

/// Which cavitation model, with its parameters as drawn.
#[derive(Clone, Copy, Debug)]
enum Model {
    HalfSommerfeld,
    SwiftStieber(f64),
    /// Built by `TwoPhase::new` when `validated`, else as a struct literal (its fields are
    /// public, so a caller can skip the check).
    TwoPhase([f64; 4], bool),
    Jfo(f64, bool),
}

fn model() -> impl Strategy<Value = Model> {
    prop_oneof![
        Just(Model::HalfSommerfeld),
        mostly(1e5, 0.2, 1.0, 8).prop_map(Model::SwiftStieber),
        (
            (
                mostly(1e5, 0.5, 2.0, 8),
                mostly(293.15, 0.9, 1.1, 8),
                mostly(0.01, 0.1, 10.0, 8),
                mostly(0.085, 0.5, 2.0, 8)
            ),
            prop::bool::weighted(0.8)
        )
            .prop_map(|((p0, t0, r, a), v)| Model::TwoPhase([p0, t0, r, a], v)),
        (mostly(3e4, 0.3, 3.0, 8), prop::bool::weighted(0.8)).prop_map(|(p, v)| Model::Jfo(p, v)),
    ]
}

fn channels() -> impl Strategy<Value = Vec<Channel<f64>>> {
    prop_oneof![
        4 => Just(Vec::new()),
        1 => prop::collection::vec(
            (wild(1.0), mostly(0.0, -0.01, 0.01, 8), wild(1e-3), wild(3e-3)).prop_map(
                |(angle, axial_position, radius, length)| Channel {
                    angle,
                    axial_position,
                    radius,
                    length,
                }
            ),
            0..10
        ),
    ]
}

/// The film as the caller gives it to `Journal::with_channels`.
#[derive(Clone, Debug)]
struct FilmSpec {
    radius: f64,
    width: f64,
    bore: Bore,
    model: Model,
    fluid: Fluid<f64>,
    boundary: Boundary<f64>,
    channels: Vec<Channel<f64>>,
}

fn film_spec() -> impl Strategy<Value = FilmSpec> {
    (
        mostly(0.025, 0.2, 4.0, 8),
        mostly(0.025, 0.2, 4.0, 8),
        bore(),
        model(),
        fluid(),
        boundary(),
        channels(),
    )
        .prop_map(
            |(radius, width, bore, model, fluid, boundary, channels)| FilmSpec {
                radius,
                width,
                bore,
                model,
                fluid,
                boundary,
                channels,
            },
        )
}

/// A kinematic state in units of the clearance `c` and the speed `omega`: the eccentricity
/// ratio, tilt and rates mostly inside the bore, sometimes anything.
#[derive(Clone, Copy, Debug)]
struct KinSpec {
    /// Eccentricity ratio and its angle.
    eps: f64,
    angle: f64,
    /// Edge displacement of the tilt over c, and its angle.
    tilt: f64,
    tilt_angle: f64,
    /// Squeeze velocities over c·ω, tilt rates over (tilt)·ω.
    rate: [f64; 4],
    omega_journal: f64,
    omega_bushing: f64,
    temperature: f64,
    /// Raw overrides of the pose and rates (m, m/s), NaN where unused.
    raw: [f64; 8],
}

fn kin_spec() -> impl Strategy<Value = KinSpec> {
    (
        (mostly(0.5, 0.0, 1.9, 8), wild(1.0)),
        (mostly(0.1, 0.0, 2.0, 8), wild(1.0)),
        [
            mostly(0.2, -2.0, 2.0, 8),
            mostly(0.2, -2.0, 2.0, 8),
            mostly(0.2, -2.0, 2.0, 8),
            mostly(0.2, -2.0, 2.0, 8),
        ],
        mostly(1000.0, -2.0, 2.0, 8),
        prop_oneof![4 => Just(0.0), 1 => wild(300.0)],
        mostly(323.0, 0.9, 1.2, 8),
        prop_oneof![
            6 => Just([f64::NAN; 8]),
            1 => [
                wild(1e-5), wild(1e-5), wild(1e-4), wild(1e-4),
                wild(1e-2), wild(1e-2), wild(1.0), wild(1.0)
            ],
        ],
    )
        .prop_map(
            |(
                (eps, angle),
                (tilt, tilt_angle),
                rate,
                omega_journal,
                omega_bushing,
                temperature,
                raw,
            )| {
                KinSpec {
                    eps,
                    angle,
                    tilt,
                    tilt_angle,
                    rate,
                    omega_journal,
                    omega_bushing,
                    temperature,
                    raw,
                }
            },
        )
}

impl KinSpec {
    /// The kinematics of a film of clearance `c` (m) and width `b` (m), in scalar `T`; the
    /// raw overrides replace the scaled values where drawn (their first entry says whether).
    fn kinematics<T: Real>(&self, c: f64, b: f64) -> Kinematics<T> {
        let w = self.omega_journal;
        let g = self.tilt * c / (0.5 * b);
        let mut v = [
            self.eps * c * self.angle.cos(),
            self.eps * c * self.angle.sin(),
            g * self.tilt_angle.cos(),
            g * self.tilt_angle.sin(),
            self.rate[0] * c * w,
            self.rate[1] * c * w,
            self.rate[2] * g * w,
            self.rate[3] * g * w,
        ];
        if !self.raw[0].is_nan() || !self.raw[7].is_nan() {
            v = self.raw;
        }
        let t = T::from_f64;
        Kinematics {
            pose: Pose {
                ex: t(v[0]),
                ey: t(v[1]),
                gx: t(v[2]),
                gy: t(v[3]),
            },
            rate: PoseRate {
                vx: t(v[4]),
                vy: t(v[5]),
                wx: t(v[6]),
                wy: t(v[7]),
            },
            omega_journal: t(w),
            omega_bushing: t(self.omega_bushing),
            temperature: t(self.temperature),
        }
    }
}

/// Solver options: default or drawn tolerance, an iteration budget from none to generous,
/// any transient.
#[derive(Clone, Copy, Debug)]
struct OptSpec {
    tolerance: Option<f64>,
    max_iterations: u16,
    transient: u8,
    dt: f64,
}

fn opt_spec() -> impl Strategy<Value = OptSpec> {
    (
        prop_oneof![4 => Just(None), 1 => wild(1e-8).prop_map(Some)],
        prop_oneof![4 => Just(50u16), 2 => 0u16..80, 1 => any::<u16>().prop_map(|n| n % 400)],
        prop_oneof![4 => Just(0u8), 3 => 1u8..=4],
        mostly(1e-4, 0.1, 10.0, 7),
    )
        .prop_map(|(tolerance, max_iterations, transient, dt)| OptSpec {
            tolerance,
            max_iterations,
            transient,
            dt,
        })
}

impl OptSpec {
    fn options<T: Real>(&self) -> SolveOptions<T> {
        let d = SolveOptions::<T>::default();
        let dt = T::from_f64(self.dt);
        let scheme = |scheme| Transient::History { dt, scheme };
        SolveOptions {
            tolerance: self.tolerance.map_or(d.tolerance, T::from_f64),
            max_iterations: self.max_iterations,
            transient: match self.transient {
                0 => Transient::QuasiStatic,
                1 => scheme(TimeScheme::Bdf2),
                2 => scheme(TimeScheme::BackwardEuler),
                3 => scheme(TimeScheme::Split),
                _ => scheme(TimeScheme::TrBdf2),
            },
        }
    }
}

// ---------------------------------------------------------------------------------------
// The properties' checks
// ---------------------------------------------------------------------------------------

fn finite<T: Real>(v: T) -> bool {
    v.is_finite()
}

/// Bitwise equality of two scalars (NaN equals itself).
trait BitsEq {
    fn to_bits_eq(self, o: Self) -> bool;
}

impl<T: Real> BitsEq for T {
    fn to_bits_eq(self, o: Self) -> bool {
        self.to_f64().to_bits() == o.to_f64().to_bits()
            || (self.to_f64().is_nan() && o.to_f64().is_nan())
    }
}

macro_rules! all_finite {
    ($what:expr, $($v:expr),+ $(,)?) => {{
        $(
            prop_assert!(finite($v), "{}: {} = {:?} is not finite", $what, stringify!($v), $v);
        )+
    }};
}

fn field_finite<T: Real, const X: usize, const Y: usize>(
    what: &str,
    f: &[[T; Y]; X],
) -> Result<(), TestCaseError> {
    for (i, row) in f.iter().enumerate() {
        for (j, v) in row.iter().enumerate() {
            prop_assert!(v.is_finite(), "{what}[{i}][{j}] = {v:?}");
        }
    }
    Ok(())
}

/// Every output of a converged journal solve finite, its iterations within the budget, the
/// gap open (a closed one is `GapClosed`), its fractions in [0, 1].
fn check_output<T: Real>(o: &FilmOutput<T>, budget: u16) -> Result<(), TestCaseError> {
    all_finite!(
        "film output",
        o.force[0],
        o.force[1],
        o.moment[0],
        o.moment[1],
        o.h_min,
        o.p_max,
        o.fraction_min,
        o.fraction_min_interior,
        o.side_flow,
        o.edge_flows[0],
        o.edge_flows[1],
        o.supply_flow,
        o.channel_flow,
        o.storage_flow,
        o.cavitation_source,
        o.mass_balance_error,
        o.torque_journal,
        o.torque_bushing,
        o.power_loss,
        o.dissipation,
        o.groove_feed,
        o.groove_return,
        o.edge_inflow,
        o.edge_outflow,
        o.inverse_gap_area,
    );
    for q in o.channel_flows {
        all_finite!("film output", q);
    }
    prop_assert!(o.info.residual.is_finite(), "residual {}", o.info.residual);
    prop_assert!(
        o.info.iterations <= budget,
        "{} iterations, budget {budget}",
        o.info.iterations
    );
    prop_assert!(o.h_min > T::ZERO, "h_min {:?} on a converged film", o.h_min);
    let unit = |f: T| f >= T::ZERO && f <= T::ONE;
    prop_assert!(
        unit(o.fraction_min) && unit(o.fraction_min_interior),
        "fractions {:?} {:?}",
        o.fraction_min,
        o.fraction_min_interior
    );
    Ok(())
}

/// What a failing call may return: one of the documented errors, with its diagnostics in
/// range (`NotConverged` within `budget` iterations and a finite residual, a closed gap on
/// the grid), `SchemeMismatch` only for a TR-BDF2 transient, `StateCount` only from a
/// thrust film. Its `Display` must not panic either.
fn check_error(
    e: &SolveError,
    budget: u16,
    nx: usize,
    ny: usize,
    trbdf2: bool,
    thrust: bool,
) -> Result<(), TestCaseError> {
    let _ = format!("{e}");
    match *e {
        SolveError::NotConverged {
            iterations,
            residual,
        } => {
            prop_assert!(
                iterations <= budget,
                "{iterations} iterations, budget {budget}"
            );
            prop_assert!(!residual.is_nan(), "NotConverged with a NaN residual");
        }
        SolveError::GapClosed { i, j } => {
            prop_assert!(
                (i as usize) < nx && (j as usize) < ny,
                "gap closed at ({i}, {j})"
            );
        }
        SolveError::NonFinite | SolveError::Singular => {}
        SolveError::SchemeMismatch => prop_assert!(trbdf2, "SchemeMismatch without TR-BDF2"),
        SolveError::StateCount { .. } => prop_assert!(thrust, "StateCount from a journal"),
        _ => prop_assert!(false, "undocumented error {e:?}"),
    }
    Ok(())
}

fn check_param_error(e: &ParamError) {
    // Display of every variant names the field; it must not panic.
    let s = format!("{e}");
    assert!(!s.is_empty());
}

fn coefficients_finite<T: Real>(
    what: &str,
    k: &[[T; 4]; 4],
    c: &[[T; 4]; 4],
) -> Result<(), TestCaseError> {
    field_finite(&format!("{what} stiffness"), k)?;
    field_finite(&format!("{what} damping"), c)
}

// ---------------------------------------------------------------------------------------
// Journal and squeeze films
// ---------------------------------------------------------------------------------------

/// Builds the film of `spec` in scalar `T` with cavitation model `cav`.
fn build<T: Real, C: Cavitation<T>>(
    spec: &FilmSpec,
    cav: C,
) -> Result<Journal<T, C, NX, NY>, ParamError> {
    let t = T::from_f64;
    let grid = Grid::new(t(spec.radius), t(spec.width))?;
    let v = &spec.fluid.viscosity;
    let viscosity = match *v {
        Viscosity::Constant(e) => Viscosity::Constant(t(e)),
        Viscosity::Vogel { a, b, c } => Viscosity::Vogel {
            a: t(a),
            b: t(b),
            c: t(c),
        },
        Viscosity::Exponential {
            eta_ref,
            t_ref,
            beta,
        } => Viscosity::Exponential {
            eta_ref: t(eta_ref),
            t_ref: t(t_ref),
            beta: t(beta),
        },
        Viscosity::Table(ref table) => {
            let pts: Vec<(T, T)> = table.points().map(|(a, b)| (t(a), t(b))).collect();
            Viscosity::Table(ViscosityTable::new(&pts)?)
        }
    };
    let fluid = Fluid {
        density: t(spec.fluid.density),
        specific_heat: t(spec.fluid.specific_heat),
        conductivity: t(spec.fluid.conductivity),
        viscosity,
    };
    let b = spec.boundary;
    let boundary = Boundary {
        ambient_pressure: t(b.ambient_pressure),
        supply_pressure: t(b.supply_pressure),
        edges: b.edges,
    };
    let channels: Vec<Channel<T>> = spec
        .channels
        .iter()
        .map(|c| Channel {
            angle: t(c.angle),
            axial_position: t(c.axial_position),
            radius: t(c.radius),
            length: t(c.length),
        })
        .collect();
    match &spec.bore {
        &Bore::Plain(c) => {
            let gap = PlainBore::new(t(c))?;
            Journal::with_channels(grid, &gap, cav, fluid, boundary, &channels)
        }
        &Bore::Lobes {
            lobes,
            clearance,
            preload,
            first,
        } => {
            // Checked, and as the public fields let a caller build it unchecked.
            let gap = Multilobe {
                lobes,
                lobe_clearance: t(clearance),
                preload: t(preload),
                first_lobe: t(first),
            };
            if Multilobe::new(lobes, t(clearance), t(preload), t(first)).is_ok() {
                prop_assert_ok_gap(&gap);
            }
            Journal::with_channels(grid, &gap, cav, fluid, boundary, &channels)
        }
        Bore::Grooved {
            clearance,
            grooves,
            fed,
        } => {
            let gs: Vec<AxialGroove<T>> = grooves
                .iter()
                .map(|g| AxialGroove {
                    centre: t(g[0]),
                    span: t(g[1]),
                    length: t(g[2]),
                    depth: t(g[3]),
                })
                .collect();
            for g in &gs {
                if let Err(e) = g.validate() {
                    check_param_error(&e);
                }
            }
            let gap = Grooved {
                bore: PlainBore::new(t(*clearance))?,
                grooves: &gs,
            };
            if *fed {
                Journal::with_channels(grid, &gap, cav, fluid, boundary, &channels)
            } else {
                Journal::with_channels(grid, &NotFed(gap), cav, fluid, boundary, &channels)
            }
        }
        &Bore::Circumferential {
            clearance,
            width,
            depth,
        } => {
            let gap = CircumferentialGroove {
                bore: PlainBore::new(t(clearance))?,
                width: t(width),
                depth: t(depth),
            };
            Journal::with_channels(grid, &gap, cav, fluid, boundary, &channels)
        }
    }
}

/// A validated multilobe bore has a finite, positive clearance everywhere in
/// `[c_l (1 − m), c_l (1 + m)]`.
fn prop_assert_ok_gap<T: Real>(m: &Multilobe<T>) {
    use whirl_kernel::Gap;
    for k in 0..64 {
        let th = T::from_f64(k as f64 * TAU / 64.0 - 7.0);
        let c = m.clearance(th, T::ZERO);
        let (lo, hi) = (
            m.lobe_clearance * (T::ONE - m.preload),
            m.lobe_clearance * (T::ONE + m.preload),
        );
        let slack = T::from_f64(1e-5) * m.lobe_clearance;
        assert!(
            c.is_finite() && c > T::ZERO && c >= lo - slack && c <= hi + slack,
            "multilobe clearance {c:?} outside [{lo:?}, {hi:?}] at {th:?}: {m:?}"
        );
    }
}

/// Tampering with a built film's public fields after `Journal::new` (they are `pub`): the
/// solve must still fail cleanly.
#[derive(Clone, Copy, Debug)]
enum Tamper {
    None,
    Radius(f64),
    Width(f64),
    Viscosity(f64),
    Density(f64),
    Ambient(f64),
    Supply(f64),
}

fn tamper() -> impl Strategy<Value = Tamper> {
    prop_oneof![
        12 => Just(Tamper::None),
        1 => wild(0.025).prop_map(Tamper::Radius),
        1 => wild(0.025).prop_map(Tamper::Width),
        1 => wild(0.02).prop_map(Tamper::Viscosity),
        1 => wild(850.0).prop_map(Tamper::Density),
        1 => wild(1e5).prop_map(Tamper::Ambient),
        1 => wild(2e5).prop_map(Tamper::Supply),
    ]
}

fn apply_tamper<T: Real, C: Cavitation<T>>(j: &mut Journal<T, C, NX, NY>, t: Tamper) {
    let f = T::from_f64;
    match t {
        Tamper::None => {}
        Tamper::Radius(v) => j.grid.radius = f(v),
        Tamper::Width(v) => j.grid.width = f(v),
        Tamper::Viscosity(v) => j.fluid.viscosity = Viscosity::Constant(f(v)),
        Tamper::Density(v) => j.fluid.density = f(v),
        Tamper::Ambient(v) => j.boundary.ambient_pressure = f(v),
        Tamper::Supply(v) => j.boundary.supply_pressure = f(v),
    }
}

/// Everything one case does after a film is built.
#[derive(Clone, Debug)]
struct Calls {
    kin: KinSpec,
    /// A second state for the warm solve, the flows and the coefficients.
    kin2: KinSpec,
    opts: OptSpec,
    whirl: f64,
    load: [f64; 2],
    clearance_change: f64,
    /// A temperature field: uniform, or one node different.
    field: Option<(f64, f64)>,
    /// Viscosities set directly, uniform.
    eta_field: Option<f64>,
    /// Overwrite one node of the warm state's unknowns before the warm solve.
    corrupt: Option<f64>,
    equilibrium: bool,
    tamper: Tamper,
}

fn calls() -> impl Strategy<Value = Calls> {
    (
        kin_spec(),
        kin_spec(),
        opt_spec(),
        prop_oneof![2 => Just(0.0), 3 => mostly(500.0, -2.0, 2.0, 7)],
        [mostly(100.0, -50.0, 50.0, 8), mostly(100.0, -50.0, 50.0, 8)],
        prop_oneof![3 => Just(0.0), 1 => wild(5e-6)],
        prop_oneof![4 => Just(None), 1 => (mostly(330.0, 0.9, 1.2, 7), wild(330.0)).prop_map(Some)],
        prop_oneof![6 => Just(None), 1 => wild(0.02).prop_map(Some)],
        prop_oneof![8 => Just(None), 1 => wild(1e5).prop_map(Some)],
        prop::bool::weighted(0.15),
        tamper(),
    )
        .prop_map(
            |(
                kin,
                kin2,
                opts,
                whirl,
                load,
                clearance_change,
                field,
                eta_field,
                corrupt,
                equilibrium,
                tamper,
            )| {
                Calls {
                    kin,
                    kin2,
                    opts,
                    whirl,
                    load,
                    clearance_change,
                    field,
                    eta_field,
                    corrupt,
                    equilibrium,
                    tamper,
                }
            },
        )
}

/// The whole sequence of journal calls of one case in scalar `T`: build, cold solve, fields,
/// coefficients (all four), flows, history, warm solve, clearance change, temperature and
/// viscosity fields, equilibrium.
fn exercise_journal<T: Real, C: Cavitation<T>>(
    spec: &FilmSpec,
    cav: C,
    calls: &Calls,
) -> Result<(), TestCaseError> {
    let mut j = match build::<T, C>(spec, cav) {
        Ok(j) => j,
        Err(e) => {
            check_param_error(&e);
            return Ok(());
        }
    };
    apply_tamper(&mut j, calls.tamper);
    let c = j.mean_clearance().to_f64();
    prop_assert!(c.is_finite() && c > 0.0, "mean clearance {c}");
    let b = j.grid.width.to_f64();
    let kin = calls.kin.kinematics::<T>(c, b);
    let kin2 = calls.kin2.kinematics::<T>(c, b);
    let opts = calls.opts.options::<T>();
    let budget = opts.max_iterations;
    let trbdf2 = matches!(
        opts.transient,
        Transient::History {
            scheme: TimeScheme::TrBdf2,
            ..
        }
    );
    let err = |e: &SolveError, budget: u16| check_error(e, budget, NX, NY, trbdf2, false);
    let mut state = Box::new(FilmState::<T, NX, NY>::new(T::from_f64(
        spec.boundary.ambient_pressure,
    )));
    let mut ws = Box::new(Workspace::<T, NX, NY>::new());

    if let Some((t0, t1)) = calls.field {
        let mut f = [[T::from_f64(t0); NY]; NX];
        f[NX / 2][NY / 2] = T::from_f64(t1);
        match ws.set_temperature_field(&j.fluid, &f) {
            Ok(()) => {
                prop_assert!(ws.has_temperature_field());
                field_finite("viscosity field", ws.viscosity_field().unwrap())?;
            }
            Err(e) => {
                check_param_error(&e);
                prop_assert!(!ws.has_temperature_field(), "a failed field stays set");
            }
        }
    }
    if let Some(eta) = calls.eta_field {
        let f = [[T::from_f64(eta); NY]; NX];
        let t = [[T::from_f64(calls.kin.temperature); NY]; NX];
        if let Err(e) = ws.set_viscosity_field(&f, &t) {
            check_param_error(&e);
            prop_assert!(!ws.has_temperature_field(), "a failed field stays set");
        }
    }

    let out = match j.solve(&mut state, &mut ws, &kin, &opts) {
        Ok(o) => {
            if std::env::var("WHIRL_FUZZ_TRACE").is_ok() {
                eprintln!("solved");
            }
            o
        }
        Err(e) => {
            err(&e, budget)?;
            // A failed solve leaves a finite iterate (the error's documented promise).
            field_finite("pressure after a failed solve", &state.pressure)?;
            prop_assert!(!state.is_warm());
            return Ok(());
        }
    };
    check_output(&out, budget)?;
    prop_assert!(state.is_warm());
    field_finite("pressure", &state.pressure)?;
    field_finite("film pressure", &j.pressure_field(&state))?;
    let fr = j.fraction_field_in(&state, &ws, kin.temperature);
    field_finite("fraction", &fr)?;
    for v in fr.iter().flatten() {
        prop_assert!(*v >= T::ZERO && *v <= T::ONE, "fraction {v:?}");
    }
    let flows = FilmFlows::of(&out);
    all_finite!("film flows", flows.other_inflow);

    // Linearisations at the converged state.
    match j.coefficients(&state, &mut ws, &kin, &opts) {
        Ok(k) => coefficients_finite("coefficients", &k.stiffness, &k.damping)?,
        Err(e) => err(&e, budget)?,
    }
    match j.coefficients_translational(&state, &mut ws, &kin, &opts) {
        Ok(k) => coefficients_finite("translational", &k.stiffness, &k.damping)?,
        Err(e) => err(&e, budget)?,
    }
    if !ws.has_temperature_field() {
        let mut slim = Box::new(whirl_kernel::TranslationalWorkspace::<T, NX, NY>::translational());
        let mut s2 = state.clone();
        match j.solve(&mut s2, &mut slim, &kin, &opts) {
            Ok(o) => {
                check_output(&o, budget)?;
                match j.coefficients_translational_in(&s2, &mut slim, &kin, &opts) {
                    Ok(k) => coefficients_finite("translational_in", &k.stiffness, &k.damping)?,
                    Err(e) => err(&e, budget)?,
                }
            }
            Err(e) => err(&e, budget)?,
        }
    }
    match j.dynamic_coefficients(&state, &mut ws, &kin, &opts, T::from_f64(calls.whirl)) {
        Ok(k) => coefficients_finite("dynamic", &k.stiffness, &k.damping)?,
        Err(e) => err(&e, budget.max(DYNAMIC_ITERATIONS))?,
    }

    // Face flows and the time history.
    let mut fl = Box::new(FilmFluxes::<T, NX, NY>::new());
    match j.fluxes_in(&state, &mut ws, &kin, &opts.transient, &mut fl) {
        Ok(()) => {
            for (name, f) in [
                ("poiseuille_x", &fl.poiseuille_x),
                ("couette_x", &fl.couette_x),
                ("flow_y", &fl.flow_y),
                ("storage", &fl.storage),
                ("channel", &fl.channel),
                ("fraction", &fl.fraction),
                ("gap", &fl.gap),
                ("area", &fl.area),
            ] {
                field_finite(name, f)?;
            }
            for i in 0..NX {
                for jj in 0..NY {
                    all_finite!("net outflow", fl.net_outflow(i, jj));
                }
            }
        }
        Err(e) => err(&e, budget)?,
    }
    let accepted = j.accept_in(&mut state, &ws, &kin, &opts.transient);
    match accepted {
        Ok(()) => {
            field_finite("accepted content", &state.volume_prev)?;
            match j.storage_error(
                &state,
                &ws,
                &kin2,
                &opts.transient,
                None,
                StorageTolerance {
                    atol: T::from_f64(1e-3 * c),
                    rtol: T::from_f64(1e-3),
                },
            ) {
                Ok(e) => all_finite!("storage error", e),
                Err(e) => err(&e, budget)?,
            }
        }
        Err(e) => err(&e, budget)?,
    }

    // A warm solve at the second state, from a possibly corrupted warm start.
    if let Some(v) = calls.corrupt {
        state.pressure[NX / 3][NY / 2] = T::from_f64(v);
    }
    let before = state.pressure;
    match j.solve(&mut state, &mut ws, &kin2, &opts) {
        Ok(o) => check_output(&o, budget)?,
        Err(e) => {
            err(&e, budget)?;
            // Cold after an iterate, untouched after an input error.
            let same = state
                .pressure
                .iter()
                .flatten()
                .zip(before.iter().flatten())
                .all(|(a, b)| a.to_bits_eq(*b));
            prop_assert!(
                !state.is_warm() || same,
                "a failed solve ({e:?}) left a changed state warm"
            );
            // The caller's own NaN stays where it put it, but the state is cold: the next
            // solve does not start from it.
            if calls.corrupt.is_none() {
                field_finite("pressure after a failed warm solve", &state.pressure)?;
            }
        }
    }

    // A thermal clearance change, the history carried across.
    let old = j.clearance_change();
    match j.set_clearance_change(T::from_f64(calls.clearance_change)) {
        Ok(()) => {
            let c2 = j.mean_clearance();
            prop_assert!(c2.is_finite() && c2 > T::ZERO, "mean clearance {c2:?}");
            j.carry_history(&mut state, old);
            if state.history_depth() > 0 {
                field_finite("carried content", &state.volume_prev)?;
            }
            match j.solve(&mut state, &mut ws, &kin, &opts) {
                Ok(o) => check_output(&o, budget)?,
                Err(e) => err(&e, budget)?,
            }
        }
        Err(e) => {
            check_param_error(&e);
            prop_assert_eq!(
                j.clearance_change(),
                old,
                "a failed change changed the film"
            );
        }
    }

    if calls.equilibrium {
        let load = [T::from_f64(calls.load[0]), T::from_f64(calls.load[1])];
        state.reset();
        match j.equilibrium(&mut state, &mut ws, load, &kin, &opts) {
            Ok((k, o)) => {
                check_output(&o, budget)?;
                all_finite!("equilibrium pose", k.pose.ex, k.pose.ey);
            }
            Err(e) => err(&e, budget.max(JOURNAL_EQUILIBRIUM_ITERATIONS))?,
        }
    }
    Ok(())
}

fn journal_case<T: Real>(spec: &FilmSpec, calls: &Calls) -> Result<(), TestCaseError> {
    let t = T::from_f64;
    match spec.model {
        Model::HalfSommerfeld => exercise_journal::<T, _>(spec, HalfSommerfeld, calls),
        Model::SwiftStieber(p) => {
            exercise_journal::<T, _>(spec, SwiftStieber { p_cav: t(p) }, calls)
        }
        Model::TwoPhase([p0, t0, r, a], validated) => {
            let m = if validated {
                match TwoPhase::new(t(p0), t(t0), t(r), t(a)) {
                    Ok(m) => m,
                    Err(e) => {
                        check_param_error(&e);
                        return Ok(());
                    }
                }
            } else {
                TwoPhase {
                    p0: t(p0),
                    t0: t(t0),
                    r_b0: t(r),
                    alpha_b: t(a),
                }
            };
            exercise_journal::<T, _>(spec, m, calls)
        }
        Model::Jfo(p, validated) => {
            let m = if validated {
                match ElrodAdams::new(t(p)) {
                    Ok(m) => m,
                    Err(e) => {
                        check_param_error(&e);
                        return Ok(());
                    }
                }
            } else {
                ElrodAdams { p_cav: t(p) }
            };
            exercise_journal::<T, _>(spec, m, calls)
        }
    }
}

proptest! {
    #![proptest_config(config(JOURNAL_CASES))]

    /// Journal and squeeze films of every bore and model in f64, every call.
    #[test]
    fn journal_calls_f64_are_finite_or_fail_cleanly(spec in film_spec(), c in calls()) {
        journal_case::<f64>(&spec, &c)?;
    }

    /// The same in f32 (the firmware's scalar: overflow comes 10^270 earlier).
    #[test]
    fn journal_calls_f32_are_finite_or_fail_cleanly(spec in film_spec(), c in calls()) {
        journal_case::<f32>(&spec, &c)?;
    }
}

// ---------------------------------------------------------------------------------------
// Thrust faces
// ---------------------------------------------------------------------------------------

#[derive(Clone, Debug)]
struct ThrustSpec {
    inner: f64,
    outer: f64,
    pads: u8,
    /// Groove angle over the pitch, taper share, taper depth, land gap, groove depth.
    pad: [f64; 5],
    validated: bool,
    model: Model,
    fluid: Fluid<f64>,
    boundary: Boundary<f64>,
    centrifugal: bool,
    sealed: bool,
}

fn thrust_spec() -> impl Strategy<Value = ThrustSpec> {
    (
        (mostly(0.03, 0.5, 2.0, 8), mostly(0.06, 0.9, 2.0, 8)),
        prop_oneof![6 => 2u8..=8, 1 => any::<u8>().prop_map(|n| n % 40)],
        [
            mostly(0.3, 0.1, 2.5, 8),
            mostly(0.5, 0.0, 2.0, 8),
            mostly(5e-5, 0.0, 2.0, 8),
            mostly(3e-5, 0.3, 3.0, 8),
            wild(1e-3),
        ],
        prop::bool::weighted(0.8),
        model(),
        fluid(),
        boundary(),
        prop::bool::ANY,
        prop::bool::weighted(0.2),
    )
        .prop_map(
            |(
                (inner, outer),
                pads,
                pad,
                validated,
                model,
                fluid,
                boundary,
                centrifugal,
                sealed,
            )| {
                ThrustSpec {
                    inner,
                    outer,
                    pads,
                    pad,
                    validated,
                    model,
                    fluid,
                    boundary,
                    centrifugal,
                    sealed,
                }
            },
        )
}

#[derive(Clone, Debug)]
struct ThrustCalls {
    /// Axial position over the land gap, tilt (rad), rates, spin, temperature.
    axial: f64,
    tilt: [f64; 2],
    axial_rate: f64,
    tilt_rate: [f64; 2],
    omega: f64,
    temperature: f64,
    opts: OptSpec,
    /// States given: the pad count plus this (usually 0).
    state_offset: i8,
    pad: usize,
    load: f64,
    equilibrium: bool,
}

fn thrust_calls() -> impl Strategy<Value = ThrustCalls> {
    (
        mostly(0.5, -1.5, 3.0, 8),
        [mostly(1e-4, -1.0, 1.0, 8), mostly(1e-4, -1.0, 1.0, 8)],
        prop_oneof![3 => Just(0.0), 1 => wild(1e-3)],
        [
            prop_oneof![3 => Just(0.0), 1 => wild(1e-2)],
            prop_oneof![3 => Just(0.0), 1 => wild(1e-2)],
        ],
        mostly(300.0, -2.0, 2.0, 8),
        mostly(323.0, 0.9, 1.2, 8),
        opt_spec(),
        prop_oneof![8 => Just(0i8), 1 => -2i8..=2],
        0usize..10,
        mostly(2000.0, 0.01, 10.0, 8),
        prop::bool::weighted(0.15),
    )
        .prop_map(
            |(
                axial,
                tilt,
                axial_rate,
                tilt_rate,
                omega,
                temperature,
                opts,
                state_offset,
                pad,
                load,
                equilibrium,
            )| {
                ThrustCalls {
                    axial,
                    tilt,
                    axial_rate,
                    tilt_rate,
                    omega,
                    temperature,
                    opts,
                    state_offset,
                    pad,
                    load,
                    equilibrium,
                }
            },
        )
}

fn check_thrust_output<T: Real>(o: &ThrustOutput<T>, budget: u16) -> Result<(), TestCaseError> {
    all_finite!(
        "thrust output",
        o.axial_force,
        o.moment[0],
        o.moment[1],
        o.friction_torque,
        o.power_loss,
        o.dissipation,
        o.groove_feed,
        o.groove_return,
        o.edge_inflow,
        o.edge_outflow,
        o.inverse_gap_area,
        o.min_film,
        o.max_pressure,
        o.min_fraction,
        o.min_fraction_interior,
        o.inner_flow,
        o.outer_flow,
        o.supply_flow,
        o.storage_flow,
        o.mass_balance_error,
    );
    prop_assert!(o.info.residual.is_finite());
    prop_assert!(
        o.info.iterations <= budget,
        "{} > {budget}",
        o.info.iterations
    );
    prop_assert!(o.min_film > T::ZERO, "min film {:?}", o.min_film);
    Ok(())
}

fn exercise_thrust<T: Real, C: Cavitation<T>>(
    spec: &ThrustSpec,
    cav: C,
    calls: &ThrustCalls,
) -> Result<(), TestCaseError> {
    let t = T::from_f64;
    let [g, tau, d, land, gd] = spec.pad;
    let pitch = TAU / f64::from(spec.pads.max(1));
    let pads = if spec.validated {
        match ThrustPads::new(spec.pads, t(g * pitch), t(tau), t(d), t(land), t(gd)) {
            Ok(p) => p,
            Err(e) => {
                check_param_error(&e);
                return Ok(());
            }
        }
    } else {
        ThrustPads {
            pads: spec.pads,
            groove: t(g * pitch),
            taper_fraction: t(tau),
            taper_depth: t(d),
            land_gap: t(land),
            groove_depth: t(gd),
        }
    };
    let fluid = Fluid {
        density: t(spec.fluid.density),
        specific_heat: t(spec.fluid.specific_heat),
        conductivity: t(spec.fluid.conductivity),
        viscosity: match spec.fluid.viscosity {
            Viscosity::Constant(e) => Viscosity::Constant(t(e)),
            _ => Viscosity::Constant(t(0.02)),
        },
    };
    let b = spec.boundary;
    let boundary = Boundary {
        ambient_pressure: t(b.ambient_pressure),
        supply_pressure: t(b.supply_pressure),
        edges: b.edges,
    };
    let th = match Thrust::<T, C, TX, TY>::new(
        t(spec.inner),
        t(spec.outer),
        pads,
        cav,
        fluid,
        boundary,
        spec.centrifugal,
    ) {
        Ok(th) => th,
        Err(e) => {
            check_param_error(&e);
            return Ok(());
        }
    };
    let th = if spec.sealed {
        th.with_sealed_outer_rim()
    } else {
        th
    };
    let n = th.n_pads();
    let given = (n as i64 + i64::from(calls.state_offset)).max(0) as usize;
    let amb = boundary.ambient_pressure;
    let mut states = vec![FilmState::<T, TX, TY>::new(amb); given];
    let mut ws = Box::new(Workspace::<T, TX, TY>::new());
    let kin = ThrustKinematics {
        axial: t(calls.axial * spec.pad[3]),
        tilt: [t(calls.tilt[0]), t(calls.tilt[1])],
        axial_rate: t(calls.axial_rate),
        tilt_rate: [t(calls.tilt_rate[0]), t(calls.tilt_rate[1])],
        omega: t(calls.omega),
        temperature: t(calls.temperature),
    };
    let opts = calls.opts.options::<T>();
    let budget = opts.max_iterations;
    let trbdf2 = matches!(
        opts.transient,
        Transient::History {
            scheme: TimeScheme::TrBdf2,
            ..
        }
    );
    let err = |e: &SolveError, budget: u16| -> Result<(), TestCaseError> {
        check_error(e, budget, TX, TY, trbdf2, true)?;
        if let SolveError::StateCount { expected, given: g } = *e {
            prop_assert_eq!(usize::from(expected), n);
            prop_assert!(usize::from(g) != n || g == 0);
        }
        Ok(())
    };
    let out = match th.solve(&mut states, &mut ws, &kin, &opts) {
        Ok(o) => o,
        Err(e) => return err(&e, budget),
    };
    prop_assert_eq!(given, n, "a solve with the wrong state count succeeded");
    check_thrust_output(&out, budget)?;
    let flows = FilmFlows::of_thrust(&out);
    all_finite!("thrust flows", flows.other_inflow);
    for s in &states {
        field_finite("thrust pressure", &th.pressure_field(s))?;
        field_finite("thrust fraction", &th.fraction_field(s, kin.temperature))?;
        field_finite(
            "thrust fraction_in",
            &th.fraction_field_in(s, &ws, kin.temperature),
        )?;
    }
    for k in [0, n / 2, n.saturating_sub(1)] {
        all_finite!("pad radius", th.radius(k % TY), th.angle(k, k % TX));
    }
    match th.coefficients(&states, &mut ws, &kin, &opts) {
        Ok(c) => {
            field_finite("thrust stiffness", &c.stiffness)?;
            field_finite("thrust damping", &c.damping)?;
        }
        Err(e) => err(&e, budget)?,
    }
    match th.axial_coefficients(&states, &mut ws, &kin, &opts) {
        Ok((k, c)) => all_finite!("axial coefficients", k, c),
        Err(e) => err(&e, budget)?,
    }
    let mut fl = Box::new(FilmFluxes::<T, TX, TY>::new());
    let pad = calls.pad;
    match th.pad_fluxes_in(
        pad,
        &states[pad.min(n - 1)],
        &mut ws,
        &kin,
        &opts.transient,
        &mut fl,
    ) {
        Ok(()) => {
            prop_assert!(pad < n, "fluxes of pad {pad} of {n}");
            field_finite("pad flow_y", &fl.flow_y)?;
            field_finite("pad poiseuille_x", &fl.poiseuille_x)?;
        }
        Err(e) => err(&e, budget)?,
    }
    match th.accept_in(&mut states, &ws, &kin, &opts.transient) {
        Ok(()) => {
            match th.storage_error(
                &states,
                &ws,
                &kin,
                &opts.transient,
                None,
                StorageTolerance {
                    atol: t(1e-3 * spec.pad[3]),
                    rtol: t(1e-3),
                },
            ) {
                Ok(e) => all_finite!("thrust storage error", e),
                Err(e) => err(&e, budget)?,
            }
        }
        Err(e) => err(&e, budget)?,
    }
    if let Err(e) = th.accept(&mut states, &kin, &opts.transient) {
        err(&e, budget)?;
    }
    if calls.equilibrium {
        for s in states.iter_mut() {
            s.reset();
        }
        match th.equilibrium(&mut states, &mut ws, t(calls.load), &kin, &opts) {
            Ok((k, o)) => {
                check_thrust_output(&o, budget)?;
                all_finite!("thrust equilibrium", k.axial);
            }
            Err(e) => err(&e, budget.max(THRUST_EQUILIBRIUM_ITERATIONS))?,
        }
    }
    Ok(())
}

fn thrust_case<T: Real>(spec: &ThrustSpec, calls: &ThrustCalls) -> Result<(), TestCaseError> {
    let t = T::from_f64;
    match spec.model {
        Model::HalfSommerfeld => exercise_thrust::<T, _>(spec, HalfSommerfeld, calls),
        Model::SwiftStieber(p) => {
            exercise_thrust::<T, _>(spec, SwiftStieber { p_cav: t(p) }, calls)
        }
        Model::TwoPhase([p0, t0, r, a], _) => exercise_thrust::<T, _>(
            spec,
            TwoPhase {
                p0: t(p0),
                t0: t(t0),
                r_b0: t(r),
                alpha_b: t(a),
            },
            calls,
        ),
        Model::Jfo(p, _) => exercise_thrust::<T, _>(spec, ElrodAdams { p_cav: t(p) }, calls),
    }
}

proptest! {
    #![proptest_config(config(THRUST_CASES))]

    /// Thrust faces of every model, pad count (also too few or too many film states) and
    /// call, in f64.
    #[test]
    fn thrust_calls_f64_are_finite_or_fail_cleanly(spec in thrust_spec(), c in thrust_calls()) {
        thrust_case::<f64>(&spec, &c)?;
    }

    /// The same in f32.
    #[test]
    fn thrust_calls_f32_are_finite_or_fail_cleanly(spec in thrust_spec(), c in thrust_calls()) {
        thrust_case::<f32>(&spec, &c)?;
    }
}

// ---------------------------------------------------------------------------------------
// Models and helpers without a film: cavitation, gap, grid, viscosity, thermal
// ---------------------------------------------------------------------------------------

/// The pointwise models' pressure domain, Pa: far above any film's (1e8 Pa is a very
/// loaded one), far below f32's overflow.
const MAX_POINTWISE_PRESSURE: f64 = 1.0e30;

/// Slack of the bounds checked on the pointwise models: a few ulps of f32.
const UNIT_SLACK: f64 = 1e-6;

fn models_case<T: Real>(
    tp: [f64; 4],
    p_cav: f64,
    p: f64,
    t: f64,
    theta: f64,
) -> Result<(), TestCaseError> {
    let f = T::from_f64;
    let slack = f(UNIT_SLACK);
    let unit = |v: T| v >= -slack && v <= T::ONE + slack;
    if let Ok(m) = TwoPhase::new(f(tp[0]), f(tp[1]), f(tp[2]), f(tp[3])) {
        // Its domain: temperatures where the saturation pressure is a number (the doc of
        // `saturation_pressure`); `new` checks it at T0.
        prop_assert!(m.saturation_pressure(m.t0).is_finite());
        let ps = m.saturation_pressure(f(t));
        let in_domain = ps.is_finite() && ps >= f(TwoPhase::<f64>::MIN_SATURATION_PRESSURE);
        if p.is_finite() && f(p).is_finite() && in_domain {
            let fr = m.fraction(f(p), f(t));
            prop_assert!(unit(fr.f) && fr.df_dp >= T::ZERO, "{fr:?}");
            let pr = m.pressure_related(f(p), f(t));
            // Pressures of a film: the round trip through the universal variable stays
            // finite below 1e30 Pa (near f32::MAX it overflows by rounding).
            prop_assume!(f(p).abs() < f(MAX_POINTWISE_PRESSURE));
            let (u, du) = m.universal(f(p), f(t));
            all_finite!("two-phase", ps, fr.df_dp, pr, u, du, m.pressure_of(u, f(t)));
        }
    }
    match ElrodAdams::new(f(p_cav)) {
        Ok(m) => {
            if p.is_finite() && f(p).is_finite() {
                let fr = m.fraction(f(p), f(t));
                prop_assert!(unit(fr.f) && fr.df_dp >= T::ZERO, "{fr:?}");
                let (pp, dp) = m.film_pressure(f(p));
                all_finite!("JFO", pp, dp);
                prop_assert!(pp >= m.p_cav);
                if theta.is_finite() {
                    all_finite!("JFO unknown", m.unknown_of(f(p), f(theta)));
                }
            }
        }
        Err(e) => check_param_error(&e),
    }
    let hs = HalfSommerfeld;
    if p.is_finite() && f(p).is_finite() {
        prop_assert!(Cavitation::<T>::load_pressure(&hs, f(p)) >= T::ZERO);
    }
    Ok(())
}

#[allow(clippy::too_many_arguments)] // One per drawn parameter of the case.
fn gap_case<T: Real>(
    c: f64,
    lobes: u8,
    preload: f64,
    first: f64,
    groove: [f64; 4],
    theta: f64,
    r: f64,
    b: f64,
) -> Result<(), TestCaseError> {
    use whirl_kernel::Gap;
    let f = T::from_f64;
    match PlainBore::new(f(c)) {
        Ok(g) => prop_assert!(g.clearance(f(theta), T::ZERO) > T::ZERO),
        Err(e) => check_param_error(&e),
    }
    match Multilobe::new(lobes, f(c), f(preload), f(first)) {
        Ok(m) => {
            prop_assert_ok_gap(&m);
            all_finite!("min clearance", m.min_clearance());
            prop_assert!(m.min_clearance() > T::ZERO);
        }
        Err(e) => check_param_error(&e),
    }
    let g = AxialGroove {
        centre: f(groove[0]),
        span: f(groove[1]),
        length: f(groove[2]),
        depth: f(groove[3]),
    };
    match (g.validate(), PlainBore::new(f(c))) {
        (Ok(()), Ok(bore)) if theta.is_finite() && f(theta).is_finite() => {
            let gs = [g];
            let gap = Grooved { bore, grooves: &gs };
            let cl = gap.clearance(f(theta), T::ZERO);
            prop_assert!(cl.is_finite() && cl > T::ZERO, "grooved clearance {cl:?}");
        }
        (Err(e), _) => check_param_error(&e),
        _ => {}
    }
    match Grid::<T, NX, NY>::new(f(r), f(b)) {
        Ok(grid) => {
            all_finite!("grid", grid.dtheta(), grid.dy());
            for i in [0, NX - 1] {
                all_finite!("grid theta", grid.theta(i));
            }
            for j in 0..NY {
                all_finite!("grid y", grid.y(j), grid.y_weight(j));
            }
        }
        Err(e) => check_param_error(&e),
    }
    match ThrustPads::new(lobes, f(first), f(preload), f(c), f(c), f(groove[3])) {
        Ok(p) => {
            all_finite!(
                "pads",
                p.pitch(),
                p.pad_arc(),
                p.pad_start(usize::from(lobes))
            );
            prop_assert!(p.pad_arc() > T::ZERO);
            let cl = p.clearance(f(if theta.is_finite() { theta } else { 0.0 }), T::ZERO);
            prop_assert!(cl.is_finite() && cl > T::ZERO, "pad clearance {cl:?}");
        }
        Err(e) => check_param_error(&e),
    }
    Ok(())
}

fn viscosity_case<T: Real>(
    law: &Viscosity<f64>,
    pts: &[(f64, f64)],
    temp: f64,
) -> Result<(), TestCaseError> {
    let f = T::from_f64;
    let law: Viscosity<T> = match *law {
        Viscosity::Constant(e) => Viscosity::Constant(f(e)),
        Viscosity::Vogel { a, b, c } => Viscosity::Vogel {
            a: f(a),
            b: f(b),
            c: f(c),
        },
        Viscosity::Exponential {
            eta_ref,
            t_ref,
            beta,
        } => Viscosity::Exponential {
            eta_ref: f(eta_ref),
            t_ref: f(t_ref),
            beta: f(beta),
        },
        Viscosity::Table(_) => Viscosity::Constant(f(0.02)),
    };
    if law.validate_at(f(temp)).is_ok() {
        let eta = law.at(f(temp));
        prop_assert!(
            eta.is_finite() && eta > T::ZERO,
            "{law:?} at {temp}: {eta:?}"
        );
    }
    let pts_t: Vec<(T, T)> = pts.iter().map(|&(a, b)| (f(a), f(b))).collect();
    match ViscosityTable::new(&pts_t) {
        Ok(table) => {
            prop_assert_eq!(table.points().len(), pts.len());
            for (t, eta) in table.points() {
                prop_assert!(t.is_finite() && eta.is_finite() && eta > T::ZERO);
                // At its own points the table gives its values back (ln, then exp).
                let back = table.at(t);
                prop_assert!(back.is_finite() && back > T::ZERO, "at {t:?}: {back:?}");
            }
            let v = Viscosity::Table(table);
            match v.validate_at(f(temp)) {
                Ok(()) => {
                    let eta = v.at(f(temp));
                    prop_assert!(eta.is_finite() && eta > T::ZERO);
                }
                Err(e) => check_param_error(&e),
            }
            let fl = Fluid {
                density: f(850.0),
                specific_heat: f(1900.0),
                conductivity: f(0.13),
                viscosity: v,
            };
            if let Err(e) = fl.validate_at(f(temp)) {
                check_param_error(&e);
            }
        }
        Err(e) => check_param_error(&e),
    }
    Ok(())
}

#[derive(Clone, Debug)]
struct ThermalSpec {
    lumped: [f64; 6],
    supply: bool,
    flows: [f64; 5],
    walls: [Option<f64>; 2],
    network: Vec<(u8, usize, usize, f64, f64)>,
    clearance: [f64; 5],
    temps: [f64; 3],
}

fn thermal_spec() -> impl Strategy<Value = ThermalSpec> {
    (
        [
            mostly(313.0, 0.9, 1.1, 8),
            mostly(0.8, 0.0, 1.25, 8),
            mostly(1e-5, 0.5, 2.0, 8),
            mostly(850.0, 0.9, 1.1, 8),
            mostly(1900.0, 0.9, 1.1, 8),
            mostly(0.13, 0.9, 1.1, 8),
        ],
        prop::bool::ANY,
        [
            mostly(100.0, 0.0, 10.0, 7),
            mostly(1e-5, 0.0, 2.0, 7),
            mostly(5e-6, 0.0, 2.0, 7),
            mostly(1e-6, 0.0, 2.0, 7),
            mostly(10.0, 0.1, 10.0, 7),
        ],
        [
            prop_oneof![Just(None), mostly(330.0, 0.9, 1.1, 7).prop_map(Some)],
            prop_oneof![Just(None), mostly(330.0, 0.9, 1.1, 7).prop_map(Some)],
        ],
        prop::collection::vec(
            (
                0u8..3,
                0usize..5,
                0usize..5,
                mostly(10.0, 0.0, 10.0, 7),
                mostly(330.0, 0.9, 1.1, 7),
            ),
            0..10,
        ),
        [
            mostly(1e-3, 0.5, 2.0, 8),
            mostly(293.0, 0.9, 1.1, 8),
            mostly(1.2e-5, 0.5, 2.0, 8),
            mostly(1.1e-5, 0.5, 2.0, 8),
            mostly(1.0, 0.99, 1.01, 8),
        ],
        [
            mostly(350.0, 0.8, 1.3, 8),
            mostly(350.0, 0.8, 1.3, 8),
            mostly(0.05, 0.5, 2.0, 8),
        ],
    )
        .prop_map(
            |(lumped, supply, flows, walls, network, clearance, temps)| ThermalSpec {
                lumped,
                supply,
                flows,
                walls,
                network,
                clearance,
                temps,
            },
        )
}

fn thermal_case<T: Real>(s: &ThermalSpec) -> Result<(), TestCaseError> {
    let f = T::from_f64;
    let l = LumpedFilm {
        supply_temperature: f(s.lumped[0]),
        carry_over: f(s.lumped[1]),
        supply_flow: s.supply.then(|| f(s.lumped[2])),
        density: f(s.lumped[3]),
        specific_heat: f(s.lumped[4]),
        conductivity: f(s.lumped[5]),
    };
    let flows = FilmFlows {
        dissipation: f(s.flows[0]),
        groove_feed: f(s.flows[1]),
        groove_return: f(s.flows[2]),
        other_inflow: f(s.flows[3]),
        inverse_gap_area: f(s.flows[4]),
    };
    let mean = flows.add_scaled(&flows, f(0.5));
    let _ = mean;
    match l.oil_path(&flows) {
        Ok(p) => {
            all_finite!(
                "oil path",
                p.conductance,
                p.inlet_share,
                p.inflow,
                p.carried,
                p.fresh,
                p.feed,
                p.returned
            );
            prop_assert!(p.inlet_share >= T::ZERO && p.inlet_share <= T::ONE, "{p:?}");
            prop_assert!(p.conductance >= T::ZERO);
        }
        Err(e) => check_param_error(&e),
    }
    let walls = [s.walls[0].map(f), s.walls[1].map(f)];
    match l.film_temperature(&flows, walls[0], walls[1]) {
        Ok((tf, p)) => {
            all_finite!("film temperature", tf);
            // The infallible diagnostics below: finite where every figure is of physical
            // size (products of a few of them must not overflow f32).
            let physical =
                s.lumped.iter().chain(s.flows.iter()).all(|v| v.abs() < 1e6) && tf.abs() < f(1e6);
            prop_assume!(physical);
            let gw = l.wall_conductance(&flows);
            // Infallible: finite wherever it enters the balance (with a wall).
            if walls.iter().any(Option::is_some) {
                all_finite!("wall conductance", gw);
            }
            let t = l.temperatures(&p, tf);
            all_finite!("temperatures", t.film, t.inlet, t.outlet, t.groove);
            let ws: Vec<(T, T)> = walls.iter().flatten().map(|&w| (w, gw)).collect();
            let b = l.balance(&flows, &p, tf, &ws);
            all_finite!(
                "balance",
                b.heat_to_oil,
                b.heat_to_solids,
                b.energy_balance_rel_error
            );
        }
        Err(e) => check_param_error(&e),
    }
    let mut net = ThermalNetwork::<T, 3>::new();
    for &(kind, a, b, g, t) in &s.network {
        match kind {
            0 => net.link(a, b, f(g)),
            1 => net.to_fixed(a, f(t), f(g)),
            _ => net.source(a, f(g)),
        }
    }
    match net.solve() {
        Ok(x) => {
            for v in x {
                all_finite!("network", v);
            }
        }
        Err(e) => check_param_error(&e),
    }
    let tc = ThermalClearance {
        relative_clearance_ref: f(s.clearance[0]),
        temperature_ref: f(s.clearance[1]),
        expansion_bore: f(s.clearance[2]),
        expansion_journal: f(s.clearance[3]),
        diameter_ratio: f(s.clearance[4]),
    };
    let [tb, tj, r] = s.temps.map(f);
    let inputs = [
        tc.relative_clearance_ref,
        tc.temperature_ref,
        tc.expansion_bore,
        tc.expansion_journal,
        tc.diameter_ratio,
        tb,
        tj,
        r,
    ];
    // Infallible helpers: finite for finite inputs of physical size (|x| < 1e6, which no
    // ratio, temperature or radius exceeds; their products stay far below overflow).
    if inputs.iter().all(|v| v.is_finite() && v.abs() < f(1e6)) {
        let a = tc.relative_clearance(tb);
        let b = tc.relative_clearance_at(tb, tb);
        all_finite!(
            "thermal clearance",
            a,
            b,
            tc.clearance(tb, r),
            tc.clearance_at(tb, tj, r)
        );
        // One temperature for both is the one-temperature law, to rounding.
        let scale = tc.relative_clearance_ref.abs()
            + (tc.expansion_bore.abs() + (tc.expansion_journal * tc.diameter_ratio).abs())
                * (tb - tc.temperature_ref).abs();
        prop_assert!(
            (a - b).abs() <= f(8.0) * T::EPSILON * scale,
            "{a:?} vs {b:?}"
        );
    }
    Ok(())
}

proptest! {
    #![proptest_config(config(POINTWISE_CASES))]

    /// Cavitation models pointwise: fractions in [0, 1] with a non-negative slope, finite
    /// universal variables and pressures for every validated model.
    #[test]
    fn cavitation_models_stay_in_range(
        tp in [mostly(1e5, 0.5, 2.0, 7), mostly(293.0, 0.9, 1.1, 7), mostly(0.01, 0.1, 10.0, 7), mostly(0.085, 0.1, 2.0, 7)],
        p_cav in mostly(3e4, 0.3, 3.0, 7),
        p in mostly(1e5, -1.0, 5.0, 7),
        t in mostly(323.0, 0.8, 1.3, 7),
        theta in mostly(0.5, -1.0, 3.0, 7),
    ) {
        models_case::<f64>(tp, p_cav, p, t, theta)?;
        models_case::<f32>(tp, p_cav, p, t, theta)?;
    }

    /// Bores, grooves, grids and thrust pads: a validated object gives a finite, positive
    /// clearance and finite grid geometry.
    #[test]
    fn gaps_and_grids_are_finite_when_valid(
        c in mostly(5e-5, 0.5, 2.0, 7),
        lobes in any::<u8>(),
        preload in mostly(0.3, 0.0, 3.0, 7),
        first in wild(1.0),
        groove in [wild(1.0), mostly(0.3, 0.0, 2.0, 7), mostly(0.01, 0.1, 2.0, 7), mostly(2e-4, 0.0, 2.0, 7)],
        theta in wild(1.0),
        r in mostly(0.025, 0.5, 2.0, 7),
        b in mostly(0.025, 0.5, 2.0, 7),
    ) {
        gap_case::<f64>(c, lobes, preload, first, groove, theta, r, b)?;
        gap_case::<f32>(c, lobes, preload, first, groove, theta, r, b)?;
    }

    /// Viscosity laws and tables: a law that validates at a temperature gives a finite,
    /// positive viscosity there; a table that builds returns its points.
    #[test]
    fn viscosity_is_finite_where_valid(
        law in viscosity(),
        pts in prop::collection::vec((mostly(320.0, 0.8, 1.3, 8), mostly(0.02, 0.1, 10.0, 8)), 0..20)
            .prop_map(|mut p| { p.sort_by(|a, b| a.0.total_cmp(&b.0)); p }),
        temp in mostly(330.0, 0.5, 1.5, 7),
    ) {
        viscosity_case::<f64>(&law, &pts, temp)?;
        viscosity_case::<f32>(&law, &pts, temp)?;
    }

    /// The thermal helpers: lumped film balance, oil path, network and thermal clearance.
    #[test]
    fn thermal_helpers_are_finite_or_fail_cleanly(s in thermal_spec()) {
        thermal_case::<f64>(&s)?;
        thermal_case::<f32>(&s)?;
    }
}

// ---------------------------------------------------------------------------------------
// Regressions found by the fuzzing above (each the shrunk case, named for what it was)
// ---------------------------------------------------------------------------------------

/// An f32 half-Sommerfeld film squeezed at 1.3e17 c·ω (4e15 m/s) converged, and returned
/// `Ok` with an infinite dissipation: a result that overflows is now `NonFinite`.
#[test]
fn regression_f32_squeeze_overflow_is_non_finite_not_inf() {
    let j = whirl_kernel::fixtures::plain_journal_with::<f32, _, NX, NY>(
        0.089,
        0.075,
        2.5e-5,
        HalfSommerfeld,
    )
    .unwrap();
    let mut s = Box::new(FilmState::new(1e5f32));
    let mut ws = Box::new(Workspace::<f32, NX, NY>::new());
    let mut k = Kinematics::steady(Pose::default(), -1334.8f32, 290.7);
    k.rate.vy = 1.3289e17 * 2.5e-5 * 1334.8;
    match j.solve(&mut s, &mut ws, &k, &SolveOptions::default()) {
        Ok(o) => assert!(
            o.dissipation.is_finite() && o.power_loss.is_finite(),
            "{o:?}"
        ),
        Err(e) => assert_eq!(e, SolveError::NonFinite),
    }
}

/// An f64 squeeze-film land with its bore spinning at f64::MAX rad/s returned an infinite
/// power loss.
#[test]
fn regression_f64_bore_spin_at_max_is_non_finite_not_inf() {
    let j = whirl_kernel::fixtures::plain_journal_with::<f64, _, NX, NY>(
        0.005,
        0.00025,
        2.5e-5,
        HalfSommerfeld,
    )
    .unwrap();
    let mut s = Box::new(FilmState::new(1e5));
    let mut ws = Box::new(Workspace::<f64, NX, NY>::new());
    let mut k = Kinematics::steady(Pose::default(), 0.0, 290.7);
    k.omega_bushing = f64::MAX;
    match j.solve(&mut s, &mut ws, &k, &SolveOptions::default()) {
        Ok(o) => assert!(o.power_loss.is_finite(), "{o:?}"),
        Err(e) => assert_eq!(e, SolveError::NonFinite),
    }
}

/// A multilobe bore accepted a first lobe at 3.4e38 rad (f32), whose wrap onto the lobes
/// overflowed to a NaN clearance.
#[test]
fn regression_multilobe_angle_at_f32_max_is_refused() {
    assert!(Multilobe::new(7, 2.5e-5f32, 0.27, f32::MAX).is_err());
    assert!(Multilobe::new(7, 2.5e-5f32, 0.27, 900.0).is_ok());
}

/// A viscosity table took η = 3.4e38 Pa·s in f32, stored ln η, and gave back an infinite η.
#[test]
fn regression_viscosity_table_at_f32_max_is_refused() {
    assert!(ViscosityTable::new(&[(256.0f32, f32::MAX), (388.2, 0.002)]).is_err());
    assert!(ViscosityTable::new(&[(256.0f32, 1e30), (388.2, 0.002)]).is_ok());
}

/// Two-phase models whose scale overflowed (f32 r_B0 = 7e31: ∂F/∂p = NaN) or underflowed
/// (p0 = 1e-23 Pa: ∂F/∂p = inf) were accepted.
#[test]
fn regression_two_phase_outside_its_domain_is_refused() {
    assert!(TwoPhase::new(5e4f32, 263.7, 7.166_722_8e31, 0.0085).is_err());
    assert!(TwoPhase::new(1e-23f32, 263.7, 0.001, 0.0085).is_err());
    let m = TwoPhase::new(5e4f32, 263.7, 0.001, 0.0085).unwrap();
    assert!(m.fraction(0.0, 258.4).df_dp.is_finite());
}

/// The lumped oil path of a subnormal groove feed formed 0/0 (the product of two small
/// flows underflowed), and one of 3.4e38 m³/s (f32) an infinite conductance.
#[test]
fn regression_oil_path_at_the_ends_of_the_range() {
    let l = LumpedFilm {
        supply_temperature: 281.7,
        carry_over: 0.0,
        supply_flow: None,
        density: 765.0,
        specific_heat: 1710.0,
        conductivity: 0.117,
    };
    let tiny = FilmFlows {
        groove_feed: 5e-324,
        inverse_gap_area: 1.0,
        ..FilmFlows::default()
    };
    let p = l.oil_path(&tiny).unwrap();
    assert!(
        p.conductance.is_finite() && p.inlet_share.is_finite(),
        "{p:?}"
    );
    let lf = LumpedFilm {
        supply_temperature: 281.7f32,
        carry_over: 0.0,
        supply_flow: None,
        density: 765.0,
        specific_heat: 1710.0,
        conductivity: 0.117,
    };
    let huge = FilmFlows {
        groove_feed: f32::MAX,
        ..FilmFlows::default()
    };
    assert!(lf.oil_path(&huge).is_err());
}

/// A film whose public ambient pressure was set to NaN after it was built started its cold
/// solve from a NaN field, which the failed solve then left in the state.
#[test]
fn regression_boundary_set_to_nan_after_build_fails_before_touching_the_state() {
    let mut j = whirl_kernel::fixtures::plain_journal::<f64, _, NX, NY>(HalfSommerfeld).unwrap();
    j.boundary.ambient_pressure = f64::NAN;
    let mut s = Box::new(FilmState::new(1e5));
    let mut ws = Box::new(Workspace::<f64, NX, NY>::new());
    let k = Kinematics::steady(Pose::default(), 1000.0, 323.0);
    let e = j.solve(&mut s, &mut ws, &k, &SolveOptions::default());
    assert_eq!(e.unwrap_err(), SolveError::NonFinite);
    assert!(s.pressure.iter().flatten().all(|p| *p == 1e5));
}

/// An equilibrium that ran out of iterations (here under no load, which the film carries
/// nowhere exactly) reported a NaN residual.
#[test]
fn regression_equilibrium_not_converged_reports_a_number() {
    let j = whirl_kernel::fixtures::plain_journal_with::<f64, _, NX, NY>(
        0.005,
        0.068,
        2.5e-5,
        HalfSommerfeld,
    )
    .unwrap();
    let mut s = Box::new(FilmState::new(1e5));
    let mut ws = Box::new(Workspace::<f64, NX, NY>::new());
    let mut k = Kinematics::steady(
        Pose {
            ex: 0.51 * 2.5e-5,
            ..Pose::default()
        },
        0.0,
        347.5,
    );
    k.omega_bushing = 222.0;
    match j.equilibrium(&mut s, &mut ws, [0.0, 0.0], &k, &SolveOptions::default()) {
        Ok((k, o)) => assert!(k.pose.ex.is_finite() && o.force[0].is_finite()),
        Err(SolveError::NotConverged { residual, .. }) => assert!(!residual.is_nan()),
        Err(e) => panic!("{e:?}"),
    }
}

/// A converged two-phase solve at −24 058 K (a kinematics temperature below absolute zero)
/// returned lubricant fractions of −0.97: the temperature must be positive.
#[test]
fn regression_negative_temperature_is_refused() {
    let cav = whirl_kernel::TwoPhase::new(5.0e4, 263.835, 1e-3, 0.0425).unwrap();
    let j = whirl_kernel::fixtures::plain_journal_with::<f64, _, NX, NY>(0.005, 0.005, 2.5e-5, cav)
        .unwrap();
    let mut s = Box::new(FilmState::new(1e5));
    let mut ws = Box::new(Workspace::<f64, NX, NY>::new());
    for t in [-24_058.1, 0.0] {
        let k = Kinematics::steady(Pose::default(), 0.0, t);
        assert!(
            matches!(
                j.solve(&mut s, &mut ws, &k, &SolveOptions::default()),
                Err(SolveError::NonFinite)
            ),
            "a film at {t} K is refused"
        );
    }
    let k = Kinematics::steady(Pose::default(), 100.0, 263.835);
    let o = j
        .solve(&mut s, &mut ws, &k, &SolveOptions::default())
        .unwrap();
    assert!((0.0..=1.0).contains(&o.fraction_min));
}

/// A lobed bore of subnormal lobe clearance (5e-324 m) was accepted and its gap rounded to
/// 0: a minimum clearance below a nanometre is refused.
#[test]
fn regression_subnormal_lobe_clearance_is_refused() {
    assert!(Multilobe::<f64>::new(4, 5e-324, 0.857_656, -3.3e-12).is_err());
    assert!(Multilobe::<f64>::new(3, 1e-9, 0.5, 0.0).is_err());
    assert!(Multilobe::<f32>::new(3, 4.0e-5, 0.3, 1.57).is_ok());
}
