//! The thrust film (`whirl_kernel::thrust`): the taper-flat and inclined slider closed forms,
//! grid convergence, the coefficients against finite differences, the lubricant balance, the
//! moments of an aligned and a tilted collar and the centrifugal flow.
//!
//! The reference bearing of these tests is a small turbocharger-like thrust face: 8 pads from
//! r = 8 mm to 16 mm, 10° feed grooves, the leading 60 % of each pad tapered by 25 µm, a
//! 12 µm land gap, 60 000 rpm, η = 0.01 Pa·s, supply 3 bar, two-phase cavitation with
//! free-draining edges. Measured values are printed
//! (`cargo test --test kernel thrust -- --nocapture`).

use core::f64::consts::TAU;
use whirl_kernel::fixtures::{self, AMBIENT};
use whirl_kernel::{
    Boundary, Cavitation, Edges, FilmState, Fluid, HalfSommerfeld, Real, SolveOptions, Thrust,
    ThrustCoefficients, ThrustKinematics, ThrustOutput, ThrustPads, TimeScheme, Transient,
    TwoPhase, Viscosity, Workspace,
};

const INNER: f64 = 0.008;
const OUTER: f64 = 0.016;
const PADS: u8 = 8;
const GROOVE_DEG: f64 = 10.0;
const TAPER_FRACTION: f64 = 0.6;
const TAPER_DEPTH: f64 = 25e-6;
const LAND_GAP: f64 = 12e-6;
const GROOVE_DEPTH: f64 = 2e-4;
/// 60 000 rpm, rad/s.
const OMEGA: f64 = 60_000.0 / 60.0 * TAU;
const ETA: f64 = 0.01;
const SUPPLY: f64 = 3e5;
const T_FILM: f64 = fixtures::TEMPERATURE;

fn oil<T: Real>(eta: f64) -> Fluid<T> {
    Fluid {
        density: T::from_f64(fixtures::OIL_DENSITY),
        specific_heat: T::from_f64(1900.0),
        conductivity: T::from_f64(0.13),
        viscosity: Viscosity::Constant(T::from_f64(eta)),
    }
}

fn pads(taper_fraction: f64, taper_depth: f64) -> ThrustPads<f64> {
    ThrustPads::new(
        PADS,
        GROOVE_DEG.to_radians(),
        taper_fraction,
        taper_depth,
        LAND_GAP,
        GROOVE_DEPTH,
    )
    .unwrap()
}

fn reference<const NX: usize, const NY: usize>(
    centrifugal: bool,
) -> Thrust<f64, TwoPhase<f64>, NX, NY> {
    Thrust::new(
        INNER,
        OUTER,
        pads(TAPER_FRACTION, TAPER_DEPTH),
        fixtures::two_phase(),
        oil(ETA),
        Boundary {
            ambient_pressure: AMBIENT,
            supply_pressure: SUPPLY,
            edges: Edges::FreeDraining,
        },
        centrifugal,
    )
    .unwrap()
}

/// One film state per pad (cold) and a workspace of one pad's grid.
fn boxed<const NX: usize, const NY: usize>(
    pads: usize,
) -> (Vec<FilmState<f64, NX, NY>>, Box<Workspace<f64, NX, NY>>) {
    (
        vec![FilmState::new(AMBIENT); pads],
        Box::new(Workspace::new()),
    )
}

fn tight() -> SolveOptions<f64> {
    SolveOptions {
        tolerance: 1e-12,
        max_iterations: 80,
        ..SolveOptions::default()
    }
}

fn solve<C: Cavitation<f64>, const NX: usize, const NY: usize>(
    t: &Thrust<f64, C, NX, NY>,
    kin: &ThrustKinematics<f64>,
) -> ThrustOutput<f64> {
    let (mut st, mut ws) = boxed::<NX, NY>(t.n_pads());
    t.solve(&mut st, &mut ws, kin, &tight()).unwrap()
}

/// The runner at the land gap, tilted by `tilt` (rad).
fn kin(axial: f64, tilt: [f64; 2], omega: f64) -> ThrustKinematics<f64> {
    ThrustKinematics {
        tilt,
        ..ThrustKinematics::steady(axial, omega, T_FILM)
    }
}

fn fmt3(m: &[[f64; 3]; 3]) -> String {
    m.iter()
        .map(|r| format!("[{:.4e} {:.4e} {:.4e}]", r[0], r[1], r[2]))
        .collect::<Vec<_>>()
        .join(" ")
}

// ---- The 1-D slider closed forms ------------------------------------------------------------

/// Line load (N per m of pad width) of the infinitely wide taper-flat slider: a pad of length
/// `l` whose first `tau·l` (taper) narrows linearly from `h0 + d` to `h0`, flat at `h0` over
/// the rest, the runner sliding at `u` over it, gauge pressure zero at both ends.
///
/// Derivation: the 1-D Reynolds equation `(h³ p')' = 6 η u h'` integrates to
/// `h³ p' = 6 η u (h − h*)` with the film `h*` where `p' = 0`. On the taper (`a = τ l`,
/// `h1 = h0 + d`, `dx = −(a/d) dh`) `p(x) = k [(a/d)(1/h − 1/h1) − h* (a/(2d))(1/h² − 1/h1²)]`,
/// `k = 6 η u`, so at its end `p_a = A − h* B` with `A = k (a/d)(1/h0 − 1/h1)` and
/// `B = k (a/(2d))(1/h0² − 1/h1²)`. On the flat `p' = k (h0 − h*)/h0³` is constant and
/// brings `p_a` to zero over `l − a`: `p_a = C (h* − h0)` with `C = k (l − a)/h0³`. Hence
/// `h* = (A + C h0)/(B + C)`, and the load is the taper's integral
/// `k (a/d) [(a/d) ln(h1/h0) − a/h1 − (h*/2)((a/d)(1/h0 − 1/h1) − a/h1²)]` plus the flat's
/// triangle `p_a (l − a)/2`. For `τ = 1` (the inclined slider) `C = 0` and
/// `h* = 2 h0 h1/(h0 + h1)`.
fn taper_flat_line_load(l: f64, tau: f64, h0: f64, d: f64, u: f64, eta: f64) -> f64 {
    if d == 0.0 || tau == 0.0 {
        return 0.0;
    }
    let a = tau * l;
    let h1 = h0 + d;
    let k = 6.0 * eta * u;
    let big_a = k * (a / d) * (1.0 / h0 - 1.0 / h1);
    let big_b = k * (a / (2.0 * d)) * (1.0 / (h0 * h0) - 1.0 / (h1 * h1));
    let big_c = k * (l - a) / (h0 * h0 * h0);
    let h_star = (big_a + big_c * h0) / (big_b + big_c);
    let p_a = big_a - h_star * big_b;
    let taper = k
        * (a / d)
        * ((a / d) * (h1 / h0).ln()
            - a / h1
            - 0.5 * h_star * ((a / d) * (1.0 / h0 - 1.0 / h1) - a / (h1 * h1)));
    taper + p_a * (l - a) * 0.5
}

/// The slider limit: many short pads (`WIDE_PADS` around a collar of mean radius 1 m, 0.3 m
/// wide: each pad ~10x wider than long) so that the mid-radius line is a 1-D slider.
const WIDE_PADS: u8 = 200;
/// Cells per pad pitch; the groove is exactly 2 of them (its edges on cell faces), the pad 28.
/// (Measured: the inclined slider, whose pressure peaks next to its trailing edge, is 0.70 %
/// low with 18 pad cells and 0.17 % with 38: second order.)
const WIDE_CELLS: usize = 30;
/// Radial nodes (odd: one row on the mean radius).
const WIDE_NY: usize = 21;
/// Load of the mid-radius line against the closed form: the acceptance bound. What is left
/// is the discretisation over 28 cells of the pad (second order, ~0.3 % for the inclined
/// slider), the radial curvature of the polar film, relative `4 ψ_pad²/π²` ~ 4e-4, and the
/// side leakage at the mid radius, `exp(−π b/(2 L))` ~ 1e-7.
const SLIDER_RTOL: f64 = 5e-3;

/// Mid-radius line load of the wide-pad collar (N/m) and the closed form's, for taper
/// fraction `tau`.
fn wide_pad_line_load(tau: f64) -> (f64, f64) {
    let (h0, d, omega, eta) = (50e-6, 50e-6, 10.0, 0.02);
    let pitch = TAU / WIDE_PADS as f64;
    let cell = pitch / WIDE_CELLS as f64;
    let groove = 2.0 * cell;
    let p = ThrustPads::new(WIDE_PADS, groove, tau, d, h0, 1e-3).unwrap();
    let t: Thrust<f64, HalfSommerfeld, WIDE_CELLS, WIDE_NY> = Thrust::new(
        0.85,
        1.15,
        p,
        HalfSommerfeld,
        oil(eta),
        Boundary {
            ambient_pressure: AMBIENT,
            supply_pressure: AMBIENT,
            edges: Edges::Ambient,
        },
        false,
    )
    .unwrap();
    let (mut st, mut ws) = boxed::<WIDE_CELLS, WIDE_NY>(t.n_pads());
    t.solve(&mut st, &mut ws, &kin(0.0, [0.0; 2], omega), &tight())
        .unwrap();
    let pf = t.pressure_field(&st[0]);
    let jm = WIDE_NY / 2;
    let r = t.radius(jm);
    assert!((r - 1.0).abs() < 1e-12);
    // Pad 0's cells: from the groove's edge (a face) over the pad arc; the midpoint rule with
    // the gauge pressure zero at the pad's ends.
    let cells = WIDE_CELLS - 2;
    let load: f64 = (1..1 + cells)
        .map(|i| (pf[i][jm] - AMBIENT) * r * cell)
        .sum();
    let l = r * (pitch - groove);
    (load, taper_flat_line_load(l, tau, h0, d, omega * r, eta))
}

#[test]
fn wide_pad_carries_the_taper_flat_slider_load() {
    for tau in [0.5, 1.0] {
        let (load, exact) = wide_pad_line_load(tau);
        let err = (load - exact).abs() / exact;
        println!(
            "taper fraction {tau}: line load {load:.6e} N/m, closed form {exact:.6e} (rel {err:.2e})"
        );
        assert!(err <= SLIDER_RTOL, "τ = {tau}: {load} vs {exact}");
    }
}

#[test]
fn pads_without_taper_carry_nothing() {
    // A parallel film: no wedge, no pressure (supply at ambient), at the reference grid.
    let t: Thrust<f64, HalfSommerfeld, 12, 9> = Thrust::new(
        INNER,
        OUTER,
        pads(TAPER_FRACTION, 0.0),
        HalfSommerfeld,
        oil(ETA),
        fixtures::ambient(),
        false,
    )
    .unwrap();
    let out = solve(&t, &kin(0.0, [0.0; 2], OMEGA));
    let scale = AMBIENT * TAU * INNER * (OUTER - INNER);
    println!("untapered: F_z = {:.3e} N", out.axial_force);
    // Round-off of a zero gauge field (the ambient pressure's ulps over the face).
    assert!(out.axial_force.abs() <= 1e-12 * scale);
}

// ---- Grid convergence -----------------------------------------------------------------------

/// The observed order of force and moments from three grids (cells per pad 12, 24, 48 and
/// radial nodes 5, 9, 17: both spacings halve). Second order expected; the bound leaves room
/// for the cavitated and drained regions' kinks.
const MIN_ORDER: f64 = 1.5;

fn generalised<const NX: usize, const NY: usize>() -> [f64; 3] {
    let t = reference::<NX, NY>(true);
    let out = solve(&t, &kin(0.0, [2e-4, -1e-4], OMEGA));
    [out.axial_force, out.moment[0], out.moment[1]]
}

#[test]
fn force_and_moments_converge_with_the_grid() {
    let q1 = generalised::<12, 5>();
    let q2 = generalised::<24, 9>();
    let q3 = generalised::<48, 17>();
    for (k, name) in ["F_z", "M_X", "M_Y"].iter().enumerate() {
        let order = ((q1[k] - q2[k]).abs() / (q2[k] - q3[k]).abs()).log2();
        println!(
            "{name}: {:.6e} {:.6e} {:.6e}, observed order {order:.2}",
            q1[k], q2[k], q3[k]
        );
        assert!(order >= MIN_ORDER, "{name}: order {order}");
    }
}

// ---- Coefficients ---------------------------------------------------------------------------

/// Analytic against central differences of the re-solved film (rows unchanged): relative to the
/// largest entry of each 3x3 matrix. Steps 1e-5 of the gap (truncation ~1e-10) at a solve
/// tolerance of 1e-12 (round-off of the difference ~1e-7).
const COEFF_RTOL: f64 = 1e-6;

fn coefficients_vs_differences<C: Cavitation<f64> + Copy, const NX: usize, const NY: usize>(
    t: &Thrust<f64, C, NX, NY>,
    k0: ThrustKinematics<f64>,
    transient: Transient<f64>,
) {
    let opts = SolveOptions {
        transient,
        ..tight()
    };
    let (mut st, mut ws) = boxed::<NX, NY>(t.n_pads());
    // A history solve needs a stored content: accept a quasi-static solve first.
    let base_opts = tight();
    t.solve(&mut st, &mut ws, &k0, &base_opts).unwrap();
    t.accept(&mut st, &k0, &Transient::QuasiStatic).unwrap();
    let history = st.clone();
    t.solve(&mut st, &mut ws, &k0, &opts).unwrap();
    let c: ThrustCoefficients<f64> = t.coefficients(&st, &mut ws, &k0, &opts).unwrap();
    let mut q = |k: &ThrustKinematics<f64>| {
        let mut s = history.clone();
        let out = t.solve(&mut s, &mut ws, k, &opts).unwrap();
        [out.axial_force, out.moment[0], out.moment[1]]
    };
    let dz = 1e-5 * LAND_GAP;
    let db = dz / OUTER;
    let steps = [dz, db, db];
    let set = |k: &mut ThrustKinematics<f64>, b: usize, v: f64, rate: bool| match (b, rate) {
        (0, false) => k.axial += v,
        (0, true) => k.axial_rate += v,
        (b, false) => k.tilt[b - 1] += v,
        (b, true) => k.tilt_rate[b - 1] += v,
    };
    for (rate, m, name) in [(false, &c.stiffness, "K"), (true, &c.damping, "C")] {
        // Rate steps: the squeeze of the same gap change over 1 ms.
        let scale_t = if rate { 1e3 } else { 1.0 };
        let mut fd = [[0.0; 3]; 3];
        for b in 0..3 {
            let h = steps[b] * scale_t;
            let (mut kp, mut km) = (k0, k0);
            set(&mut kp, b, h, rate);
            set(&mut km, b, -h, rate);
            let (qp, qm) = (q(&kp), q(&km));
            for a in 0..3 {
                fd[a][b] = -(qp[a] - qm[a]) / (2.0 * h);
            }
        }
        // With a stored history the storage does not depend on the rates (the squeeze acts
        // through the content's change): zero damping, and zero differences.
        let big = m
            .iter()
            .flatten()
            .fold(0.0f64, |a, v| a.max(v.abs()))
            .max(f64::MIN_POSITIVE);
        let err = (0..9).fold(0.0f64, |e, n| {
            e.max((m[n / 3][n % 3] - fd[n / 3][n % 3]).abs())
        }) / big;
        println!(
            "{name}: analytic {}\n   differences {}\n   rel {err:.2e}",
            fmt3(m),
            fmt3(&fd)
        );
        assert!(err <= COEFF_RTOL, "{name}: {err}");
    }
}

#[test]
fn coefficients_match_finite_differences() {
    let t = reference::<16, 7>(true);
    let k0 = kin(1e-6, [3e-4, -2e-4], OMEGA);
    coefficients_vs_differences(&t, k0, Transient::QuasiStatic);
    coefficients_vs_differences(
        &t,
        k0,
        Transient::History {
            dt: 1e-5,
            scheme: TimeScheme::Bdf2,
        },
    );
    // Half-Sommerfeld, ambient edges.
    let hs: Thrust<f64, HalfSommerfeld, 16, 7> = Thrust::new(
        INNER,
        OUTER,
        pads(TAPER_FRACTION, TAPER_DEPTH),
        HalfSommerfeld,
        oil(ETA),
        Boundary {
            ambient_pressure: AMBIENT,
            supply_pressure: SUPPLY,
            edges: Edges::Ambient,
        },
        true,
    )
    .unwrap();
    coefficients_vs_differences(&hs, k0, Transient::QuasiStatic);
}

// ---- Balance, symmetry, tilt ----------------------------------------------------------------

/// The lubricant balance closes to round-off: supply = inner + outer + storage.
const BALANCE_TOL: f64 = 1e-9;

#[test]
fn lubricant_balance_closes_in_steady_and_history_solves() {
    let t = reference::<16, 7>(true);
    let k0 = kin(0.0, [2e-4, 1e-4], OMEGA);
    let (mut st, mut ws) = boxed(t.n_pads());
    let opts = tight();
    let out = t.solve(&mut st, &mut ws, &k0, &opts).unwrap();
    println!(
        "steady: supply {:.4e} inner {:.4e} outer {:.4e} m^3/s, error {:.1e}",
        out.supply_flow, out.inner_flow, out.outer_flow, out.mass_balance_error
    );
    assert!(out.mass_balance_error <= BALANCE_TOL);
    let closure = (out.supply_flow - out.inner_flow - out.outer_flow - out.storage_flow).abs();
    assert!(closure <= BALANCE_TOL * out.supply_flow.abs());
    // A squeeze step with the lubricant history: the runner closing at 1 mm/s.
    t.accept(&mut st, &k0, &Transient::QuasiStatic).unwrap();
    let mut k1 = k0;
    let dt = 1e-5;
    k1.axial_rate = -1e-3;
    k1.axial = -1e-3 * dt;
    let hist = SolveOptions {
        transient: Transient::History {
            dt,
            scheme: TimeScheme::BackwardEuler,
        },
        ..opts
    };
    let out = t.solve(&mut st, &mut ws, &k1, &hist).unwrap();
    println!(
        "history: supply {:.4e} storage {:.4e} m^3/s, error {:.1e}",
        out.supply_flow, out.storage_flow, out.mass_balance_error
    );
    assert!(out.storage_flow < 0.0, "a closing film loses lubricant");
    assert!(out.mass_balance_error <= BALANCE_TOL);
}

/// An aligned collar's pads are alike: the moments cancel to round-off of the force times the
/// radius.
const ALIGNED_MOMENT_TOL: f64 = 1e-12;

#[test]
fn aligned_collar_has_no_moment_and_a_tilt_is_restored() {
    let t = reference::<16, 7>(true);
    let aligned = solve(&t, &kin(0.0, [0.0; 2], OMEGA));
    let scale = aligned.axial_force * OUTER;
    println!(
        "aligned: F_z {:.4e} N, M {:.3e} {:.3e} N m",
        aligned.axial_force, aligned.moment[0], aligned.moment[1]
    );
    assert!(aligned.axial_force > 0.0);
    for m in aligned.moment {
        assert!(m.abs() <= ALIGNED_MOMENT_TOL * scale);
    }
    // β_X > 0 opens the gap at +Y: the pressure there falls, M_X < 0 (restoring).
    let beta = 2e-4;
    let tx = solve(&t, &kin(0.0, [beta, 0.0], OMEGA));
    let ty = solve(&t, &kin(0.0, [0.0, beta], OMEGA));
    println!(
        "β_X: M = {:.4e} {:.4e}; β_Y: M = {:.4e} {:.4e}",
        tx.moment[0], tx.moment[1], ty.moment[0], ty.moment[1]
    );
    assert!(tx.moment[0] < 0.0 && ty.moment[1] < 0.0);
    // ... and the film is stiff against it: K_ββ > 0 on the diagonal.
    let (mut st, mut ws) = boxed(t.n_pads());
    let k0 = kin(0.0, [0.0; 2], OMEGA);
    t.solve(&mut st, &mut ws, &k0, &tight()).unwrap();
    let c = t.coefficients(&st, &mut ws, &k0, &tight()).unwrap();
    println!("K = {}", fmt3(&c.stiffness));
    for a in 0..3 {
        assert!(c.stiffness[a][a] > 0.0 && c.damping[a][a] > 0.0);
    }
    // The axial pair alone agrees with the full matrix.
    let (kzz, czz) = t.axial_coefficients(&st, &mut ws, &k0, &tight()).unwrap();
    assert!((kzz - c.stiffness[0][0]).abs() <= 1e-12 * kzz);
    assert!((czz - c.damping[0][0]).abs() <= 1e-12 * czz);
}

#[test]
fn centrifugal_flow_leaves_at_the_outer_rim_and_vanishes_at_rest() {
    let with = reference::<16, 7>(true);
    let without = reference::<16, 7>(false);
    let k0 = kin(0.0, [0.0; 2], OMEGA);
    let (a, b) = (solve(&with, &k0), solve(&without, &k0));
    println!(
        "outer flow {:.4e} (without centrifugal {:.4e}), inner {:.4e} ({:.4e}) m^3/s",
        a.outer_flow, b.outer_flow, a.inner_flow, b.inner_flow
    );
    assert!(a.outer_flow > b.outer_flow && a.outer_flow > 0.0);
    assert!(a.inner_flow < b.inner_flow);
    // At rest, squeezed: the same film with and without the term, to the last bits.
    let mut k1 = kin(0.0, [1e-4, 0.0], 0.0);
    k1.axial_rate = -1e-3;
    let (a, b) = (solve(&with, &k1), solve(&without, &k1));
    assert_eq!(a.axial_force, b.axial_force);
    assert_eq!(a.outer_flow, b.outer_flow);
}

#[test]
fn axial_equilibrium_carries_the_load() {
    let t = reference::<16, 7>(true);
    let (mut st, mut ws) = boxed(t.n_pads());
    let load = 200.0;
    let (k, out) = t
        .equilibrium(&mut st, &mut ws, load, &kin(0.0, [0.0; 2], OMEGA), &tight())
        .unwrap();
    println!(
        "load {load} N at z = {:.3e} m (film {:.3e} m)",
        k.axial, out.min_film
    );
    assert!((out.axial_force - load).abs() <= 1e-6 * load);
    // A heavier load closes the film.
    let (k2, _) = t
        .equilibrium(&mut st, &mut ws, 2.0 * load, &k, &tight())
        .unwrap();
    assert!(k2.axial < k.axial);
}

/// Every cavitation model solves the reference face: the pads run nearly full (the grooves
/// feed them at 3 bar, the tapers converge), so the models' loads agree closely; the
/// mass-conserving ones close their oil balance.
#[test]
fn every_cavitation_model_solves_the_reference_face() {
    /// Spread of the axial force over the models, relative: they differ only in the rim nodes
    /// below the two-phase oil's saturation pressure (measured 5e-5).
    const MODEL_SPREAD: f64 = 1e-3;
    let b = |edges| Boundary {
        ambient_pressure: AMBIENT,
        supply_pressure: SUPPLY,
        edges,
    };
    let k0 = kin(0.0, [2e-4, -1e-4], OMEGA);
    let p = pads(TAPER_FRACTION, TAPER_DEPTH);
    let two_phase = solve(&reference::<16, 7>(true), &k0);
    let hs: Thrust<f64, HalfSommerfeld, 16, 7> = Thrust::new(
        INNER,
        OUTER,
        p,
        HalfSommerfeld,
        oil(ETA),
        b(Edges::Ambient),
        true,
    )
    .unwrap();
    let ss: Thrust<f64, whirl_kernel::SwiftStieber<f64>, 16, 7> = Thrust::new(
        INNER,
        OUTER,
        p,
        whirl_kernel::SwiftStieber { p_cav: AMBIENT },
        oil(ETA),
        b(Edges::Ambient),
        true,
    )
    .unwrap();
    let jfo: Thrust<f64, whirl_kernel::ElrodAdams<f64>, 16, 7> = Thrust::new(
        INNER,
        OUTER,
        p,
        whirl_kernel::ElrodAdams::new(AMBIENT).unwrap(),
        oil(ETA),
        b(Edges::FreeDraining),
        true,
    )
    .unwrap();
    let outs = [
        ("two-phase", two_phase),
        ("half-Sommerfeld", solve(&hs, &k0)),
        ("Swift-Stieber", solve(&ss, &k0)),
        ("JFO", solve(&jfo, &k0)),
    ];
    for (name, o) in &outs {
        println!(
            "{name}: F_z {:.5e} N, M {:.4e} {:.4e} N m, F_min {:.3}, balance {:.1e}",
            o.axial_force, o.moment[0], o.moment[1], o.min_fraction, o.mass_balance_error
        );
        let spread = (o.axial_force - outs[0].1.axial_force).abs() / outs[0].1.axial_force;
        assert!(spread <= MODEL_SPREAD, "{name}: {spread}");
    }
    for (_, o) in [&outs[0], &outs[3]] {
        assert!(o.mass_balance_error <= BALANCE_TOL);
    }
    // A cavitating face: flat pads under a tilted runner, fed at ambient pressure. The
    // runner's tilt makes a converging wedge on some pads and a diverging one on the others,
    // where the film ruptures; the mass-conserving models (two-phase, JFO) close their oil
    // balance through the cavities and carry the same load to the spread of their cavity
    // models: the two-phase film holds 3 % free gas even at ambient pressure (F = 0.97 at the
    // rims), so its mixture is compressible where JFO's liquid is not and it builds a little
    // less pressure (measured: 6.4 % less load).
    const CAVITATING_SPREAD: f64 = 0.10;
    let flat = pads(TAPER_FRACTION, 0.0);
    let amb = Boundary {
        ambient_pressure: AMBIENT,
        supply_pressure: AMBIENT,
        edges: Edges::FreeDraining,
    };
    let tp: Thrust<f64, TwoPhase<f64>, 16, 7> = Thrust::new(
        INNER,
        OUTER,
        flat,
        fixtures::two_phase(),
        oil(ETA),
        amb,
        true,
    )
    .unwrap();
    let jf: Thrust<f64, whirl_kernel::ElrodAdams<f64>, 16, 7> = Thrust::new(
        INNER,
        OUTER,
        flat,
        whirl_kernel::ElrodAdams::new(AMBIENT).unwrap(),
        oil(ETA),
        amb,
        true,
    )
    .unwrap();
    let kt = kin(0.0, [4e-4, 0.0], OMEGA);
    let (a, b) = (solve(&tp, &kt), solve(&jf, &kt));
    for (name, o) in [("two-phase", &a), ("JFO", &b)] {
        println!(
            "cavitating, {name}: F_z {:.5e} N, M {:.4e} {:.4e} N m, F_min {:.3}, {} cavitated nodes, balance {:.1e}",
            o.axial_force,
            o.moment[0],
            o.moment[1],
            o.min_fraction_interior,
            o.info.cavitated_nodes,
            o.mass_balance_error
        );
        assert!(o.info.cavitated_nodes > 0 && o.min_fraction_interior < 0.9);
        assert!(o.mass_balance_error <= BALANCE_TOL);
    }
    let spread = (a.axial_force - b.axial_force).abs() / b.axial_force;
    assert!(spread <= CAVITATING_SPREAD, "{spread}");
}

/// The sealed outer rim: nothing leaves there, the oil balance closes through the inner rim
/// alone, the rim's pressure rises (the centrifugal flow and the Poiseuille flow that left
/// there are held) so the face carries more, and the coefficients stay the derivatives of the
/// re-solved film.
#[test]
fn a_sealed_outer_rim_holds_the_oil() {
    let open = reference::<16, 7>(true);
    let sealed = reference::<16, 7>(true).with_sealed_outer_rim();
    let k0 = kin(0.0, [2e-4, -1e-4], OMEGA);
    let (a, b) = (solve(&open, &k0), solve(&sealed, &k0));
    println!(
        "open rim: F_z {:.5e} N, outer {:.4e} inner {:.4e} m^3/s; sealed: F_z {:.5e} N, outer {:.1e}, inner {:.4e} m^3/s, balance {:.1e}",
        a.axial_force,
        a.outer_flow,
        a.inner_flow,
        b.axial_force,
        b.outer_flow,
        b.inner_flow,
        b.mass_balance_error
    );
    assert_eq!(b.outer_flow, 0.0);
    assert!(b.mass_balance_error <= BALANCE_TOL);
    assert!((b.supply_flow - b.inner_flow).abs() <= BALANCE_TOL * b.supply_flow.abs());
    assert!(b.axial_force > a.axial_force);
    coefficients_vs_differences(&sealed, k0, Transient::QuasiStatic);
}
