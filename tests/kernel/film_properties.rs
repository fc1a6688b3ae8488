//! Properties of the film solver that hold whatever the bearing: consistency of the linearised
//! coefficients with the nonlinear force, symmetry, grid convergence, precision, conservation
//! of lubricant in time, and agreement of the cavitation models where they must agree.
//!
//! Fixtures: the plain test journal of `whirl_kernel::fixtures` (R = 25 mm, B = 25 mm,
//! c = 50 µm, η = 0.02 Pa·s) at 6000 rpm, and the same journal with one axial supply groove at
//! the top (θ = 90°) fed at 2 bar with free-draining edges (the two-phase film of the kernel's
//! unit tests). Every tolerance is a named constant with the reason for its size; the measured
//! values are printed (`cargo test --test kernel film_properties -- --nocapture`).

use crate::content_balance::ContentBalance;
use core::f64::consts::{FRAC_PI_2, TAU};
use whirl_kernel::fixtures::{self, AMBIENT, PLAIN_CLEARANCE, PLAIN_RADIUS, PLAIN_WIDTH};
use whirl_kernel::{
    AxialGroove, Boundary, Cavitation, CircumferentialGroove, Edges, FilmOutput, FilmState, Grid,
    Grooved, HalfSommerfeld, Journal, Kinematics, PlainBore, Pose, PoseRate, Real, SolveError,
    SolveInfo, SolveOptions, SwiftStieber, TR_BDF2_GAMMA, TimeScheme, Transient, Workspace,
};

/// Journal speed, rad/s (6000 rpm).
const OMEGA: f64 = 6000.0 / 60.0 * TAU;
/// Film temperature, K.
const T_FILM: f64 = fixtures::TEMPERATURE;

fn boxed<T: Real, const NX: usize, const NY: usize>(
    p_amb: T,
) -> (Box<FilmState<T, NX, NY>>, Box<Workspace<T, NX, NY>>) {
    (Box::new(FilmState::new(p_amb)), Box::new(Workspace::new()))
}

fn kin<T: Real>(ex: f64, ey: f64, omega: f64) -> Kinematics<T> {
    Kinematics::steady(
        Pose {
            ex: T::from_f64(ex),
            ey: T::from_f64(ey),
            gx: T::ZERO,
            gy: T::ZERO,
        },
        T::from_f64(omega),
        T::from_f64(T_FILM),
    )
}

/// The plain journal with one axial supply groove at the top (θ = 90°, 0.3 rad span, 60 % of
/// the width, 0.2 mm deep) fed at 2 bar, free-draining edges, two-phase cavitation.
fn grooved_two_phase<T: Real, const NX: usize, const NY: usize>()
-> Journal<T, whirl_kernel::TwoPhase<T>, NX, NY> {
    let g = [AxialGroove {
        centre: T::from_f64(FRAC_PI_2),
        span: T::from_f64(0.3),
        length: T::from_f64(0.6 * PLAIN_WIDTH),
        depth: T::from_f64(2e-4),
    }];
    let gap = Grooved {
        bore: PlainBore::new(T::from_f64(PLAIN_CLEARANCE)).unwrap(),
        grooves: &g,
    };
    let b = Boundary {
        ambient_pressure: T::from_f64(AMBIENT),
        supply_pressure: T::from_f64(2e5),
        edges: Edges::FreeDraining,
    };
    Journal::new(
        Grid::new(T::from_f64(PLAIN_RADIUS), T::from_f64(PLAIN_WIDTH)).unwrap(),
        &gap,
        fixtures::two_phase::<T>(),
        fixtures::oil(),
        b,
    )
    .unwrap()
}

fn norm2(f: [f64; 2]) -> f64 {
    (f[0] * f[0] + f[1] * f[1]).sqrt()
}

fn rotate(f: [f64; 2], a: f64) -> [f64; 2] {
    let (s, c) = a.sin_cos();
    [c * f[0] - s * f[1], s * f[0] + c * f[1]]
}

// ---------------------------------------------------------------------------------------------
// 1. Linearised coefficients against finite differences of the nonlinear force.
// ---------------------------------------------------------------------------------------------
// (Steps that keep every node's kind. With steps that move the cavitation boundary:
// film_coefficient_check.rs.)

/// Relative step of the finite differences: position step `REL_STEP·c`, velocity step
/// `REL_STEP·c·ω`. Truncation error `O(REL_STEP²)` ≈ 1e-10 relative. The discrete force is
/// only piecewise smooth (F(p) has a kink at the saturation pressure, rows switch between
/// kinds), and the step must stay inside one piece: at ε = 0.2 a step of 1e-4 already moves
/// two nodes across saturation (FD error 8e-4), 3e-5 does not (1e-9). The perturbed solves
/// must report the base solve's cavitated-node and drained-edge counts (asserted).
const REL_STEP: f64 = 1e-5;
/// Residual tolerance of the perturbed solves: tighter than the default (1e-10) so the
/// force noise divided by the step (1e-13 / 1e-5) stays below the tolerance.
const FD_SOLVE_TOLERANCE: f64 = 1e-13;
/// Coefficients against central differences, relative to the largest entry of each 2×2
/// block: well above the step-size and convergence noise (measured 6e-12 to 1.2e-9). Both
/// sides are derivatives of the same discrete force, so anything larger is an inconsistency
/// of the sensitivity solve.
const RTOL_COEFFICIENTS: f64 = 1e-6;

/// Translational K and C (2×2 blocks) by central differences of re-solved forces, each
/// perturbed solve warm-started from the converged base state. Asserts that no perturbed
/// solve changes the base solve's node classification (`info`).
fn fd_coefficients<C: Cavitation<f64>, const NX: usize, const NY: usize>(
    j: &Journal<f64, C, NX, NY>,
    base: &FilmState<f64, NX, NY>,
    k0: &Kinematics<f64>,
    info: &SolveInfo,
) -> ([[f64; 2]; 2], [[f64; 2]; 2]) {
    let opts = SolveOptions {
        tolerance: FD_SOLVE_TOLERANCE,
        ..SolveOptions::default()
    };
    let step_e = REL_STEP * PLAIN_CLEARANCE;
    let step_v = step_e * OMEGA;
    let mut ws = Box::new(Workspace::new());
    let mut k = [[0.0; 2]; 2];
    let mut c = [[0.0; 2]; 2];
    for q in 0..4 {
        let mut f = [[0.0; 2]; 2];
        for (n, sign) in [1.0, -1.0].into_iter().enumerate() {
            let mut kq = *k0;
            match q {
                0 => kq.pose.ex += sign * step_e,
                1 => kq.pose.ey += sign * step_e,
                2 => kq.rate.vx += sign * step_v,
                _ => kq.rate.vy += sign * step_v,
            }
            let mut s = Box::new(*base);
            let o = j.solve(&mut s, &mut ws, &kq, &opts).unwrap();
            assert_eq!(
                (o.info.cavitated_nodes, o.info.draining_edges),
                (info.cavitated_nodes, info.draining_edges),
                "precondition: the step {q} must not move a node across a kink"
            );
            f[n] = o.force;
        }
        for a in 0..2 {
            if q < 2 {
                k[a][q] = -(f[0][a] - f[1][a]) / (2.0 * step_e);
            } else {
                c[a][q - 2] = -(f[0][a] - f[1][a]) / (2.0 * step_v);
            }
        }
    }
    (k, c)
}

/// Largest entry-wise difference of the translational 2×2 block of `an` from `fd`, relative
/// to the largest entry of `fd` (cross-coupled entries can be small, so each is judged
/// against the block).
fn block_error(an: &[[f64; 4]; 4], fd: &[[f64; 2]; 2]) -> f64 {
    let mut scale: f64 = 0.0;
    let mut err: f64 = 0.0;
    for a in 0..2 {
        for b in 0..2 {
            scale = scale.max(fd[a][b].abs());
            err = err.max((an[a][b] - fd[a][b]).abs());
        }
    }
    err / scale
}

/// Solves at `k0`, returns the relative errors (K, C) of the kernel's coefficients against
/// finite differences and the converged base state.
fn coefficient_errors<C: Cavitation<f64>, const NX: usize, const NY: usize>(
    name: &str,
    j: &Journal<f64, C, NX, NY>,
    k0: &Kinematics<f64>,
) -> (f64, f64, Box<FilmState<f64, NX, NY>>) {
    let opts = SolveOptions::default();
    let (mut s, mut ws) = boxed::<f64, NX, NY>(AMBIENT);
    let o = j.solve(&mut s, &mut ws, k0, &opts).unwrap();
    let coef = j.coefficients(&s, &mut ws, k0, &opts).unwrap();
    let (kf, cf) = fd_coefficients(j, &s, k0, &o.info);
    let (ek, ec) = (
        block_error(&coef.stiffness, &kf),
        block_error(&coef.damping, &cf),
    );
    println!(
        "{name}: {} cavitated nodes, {} draining edges; K {} / FD {} N/m; \
         C {} / FD {} N s/m; relative error K {ek:.2e}, C {ec:.2e}",
        o.info.cavitated_nodes,
        o.info.draining_edges,
        show(&coef.stiffness),
        show2(&kf),
        show(&coef.damping),
        show2(&cf),
    );
    (ek, ec, s)
}

fn show2(m: &[[f64; 2]; 2]) -> String {
    format!(
        "[{:.5e} {:.5e}; {:.5e} {:.5e}]",
        m[0][0], m[0][1], m[1][0], m[1][1]
    )
}

fn show(m: &[[f64; 4]; 4]) -> String {
    show2(&[[m[0][0], m[0][1]], [m[1][0], m[1][1]]])
}

/// Lowest extrapolated edge pressure of a state, Pa (absolute).
fn edge_pressure_min<const NX: usize, const NY: usize>(s: &FilmState<f64, NX, NY>) -> f64 {
    s.pressure
        .iter()
        .map(|c| c[0].min(c[NY - 1]))
        .fold(f64::MAX, f64::min)
}

/// Two-phase film with a supply groove and free-draining edges at ε = 0.12, where the film
/// ruptures (F < 0.9) and the edges drain but no drained edge node is extrapolated below
/// zero pressure (asserted: see the test below for the case where one is). (This was
/// ε = 0.2 until the groove's faces carried its edges exactly: there, and down to 0.15, a
/// drained edge node now dips below zero; the coefficients still match to 1e-9, but the
/// precondition of this case no longer holds.)
#[test]
fn coefficients_match_finite_differences_two_phase_grooved() {
    let j = grooved_two_phase::<f64, 48, 10>();
    let k0 = kin(0.0, -0.12 * PLAIN_CLEARANCE, OMEGA);
    let (ek, ec, s) = coefficient_errors("two-phase grooved, eps 0.12", &j, &k0);
    assert!(edge_pressure_min(&s) > 0.0, "precondition: no clamped edge");
    assert!(
        j.fraction_field(&s, T_FILM)
            .iter()
            .flatten()
            .any(|&f| f < 0.9)
    );
    assert!(ek < RTOL_COEFFICIENTS, "stiffness error {ek:e}");
    assert!(ec < RTOL_COEFFICIENTS, "damping error {ec:e}");
}

/// All eight coefficient columns (journal displacement, tilt and their rates) of a tilted
/// journal in the history transient (the run-up's linearisation) against central differences
/// of re-solved generalised forces `(F_X, F_Y, ∬y dF_X, ∬y dF_Y)`, each 2×2 block judged
/// against its largest entry. The tilt steps are the displacement steps over the width.
/// The translational variant must give the same translational columns, bitwise, and zero
/// tilt columns.
///
/// Two histories: one accepted at a nearby pose (the content schemes' storage then depends on
/// the pose alone, `w F ∂h/∂q`: the rate columns vanish, in the re-solved films too), and
/// none (the full film at the current gap moved at the current rate: the rates enter through
/// `V₋₁ = h − ḣΔt`); the split scheme, whose storage `F₋₁ ḣ + h (F − F₋₁)/Δt` has rate
/// columns of its own; and TR-BDF2's trapezoidal stage from a stored content and rate.
#[test]
fn coefficients_of_a_tilted_journal_with_history_match_finite_differences() {
    tilted_history_case(true, TimeScheme::Bdf2);
    tilted_history_case(false, TimeScheme::Bdf2);
    tilted_history_case(true, TimeScheme::Split);
    tilted_history_case(true, TimeScheme::TrBdf2);
}

fn tilted_history_case(stored: bool, scheme: TimeScheme) {
    println!("history stored: {stored}, {scheme:?}");
    let j = grooved_two_phase::<f64, 48, 10>();
    let c = PLAIN_CLEARANCE;
    let mut k0 = kin(0.05 * c, -0.25 * c, OMEGA);
    k0.pose.gx = 0.1 * c / PLAIN_WIDTH;
    k0.pose.gy = -0.15 * c / PLAIN_WIDTH;
    k0.rate = PoseRate {
        vx: 0.02 * c * OMEGA,
        vy: -0.01 * c * OMEGA,
        wx: 0.01 * c * OMEGA / PLAIN_WIDTH,
        wy: 0.02 * c * OMEGA / PLAIN_WIDTH,
    };
    // History: the lubricant field of a solve at a nearby pose, accepted; dt of a run-up step.
    let dt = 1e-4;
    let history = SolveOptions {
        transient: Transient::History { dt, scheme },
        ..SolveOptions::default()
    };
    let (mut s, mut ws) = boxed::<f64, 48, 10>(AMBIENT);
    let mut kp = k0;
    kp.pose.ey += 0.01 * c;
    j.solve(&mut s, &mut ws, &kp, &SolveOptions::default())
        .unwrap();
    j.accept(&mut s, &kp, &Transient::QuasiStatic).unwrap();
    if !stored {
        s.clear_history();
    }
    if scheme == TimeScheme::TrBdf2 {
        // A step boundary with a stored rate: the trapezoidal stage, whose storage adds the
        // rate as a constant (m/s, a smooth field of the squeeze's size).
        let mut rate = [[0.0; 10]; 48];
        for (i, ri) in rate.iter_mut().enumerate() {
            for (jj, r) in ri.iter_mut().enumerate() {
                *r = 0.02 * c * OMEGA * (0.3 * i as f64 + 0.5 * jj as f64).sin();
            }
        }
        let v = s.volume_prev;
        s.set_history_with_rate(&v, &rate, kp.pose);
        assert!(s.holds_rate(), "precondition: the trapezoidal stage");
    }
    let o = j.solve(&mut s, &mut ws, &k0, &history).unwrap();
    let full = j.coefficients(&s, &mut ws, &k0, &history).unwrap();
    let trans = j
        .coefficients_translational(&s, &mut ws, &k0, &history)
        .unwrap();
    let fd_opts = SolveOptions {
        tolerance: FD_SOLVE_TOLERANCE,
        ..history
    };
    let q_of = |o: &FilmOutput<f64>| [o.force[0], o.force[1], o.moment[1], -o.moment[0]];
    let step_e = REL_STEP * c;
    let steps = [
        step_e,
        step_e,
        step_e / PLAIN_WIDTH,
        step_e / PLAIN_WIDTH,
        step_e * OMEGA,
        step_e * OMEGA,
        step_e * OMEGA / PLAIN_WIDTH,
        step_e * OMEGA / PLAIN_WIDTH,
    ];
    let mut fd = [[0.0; 8]; 4];
    let mut ws2 = Box::new(Workspace::new());
    for (q, &h) in steps.iter().enumerate() {
        let mut qf = [[0.0; 4]; 2];
        for (n, sign) in [1.0, -1.0].into_iter().enumerate() {
            let mut kq = k0;
            let d = sign * h;
            match q {
                0 => kq.pose.ex += d,
                1 => kq.pose.ey += d,
                2 => kq.pose.gx += d,
                3 => kq.pose.gy += d,
                4 => kq.rate.vx += d,
                5 => kq.rate.vy += d,
                6 => kq.rate.wx += d,
                _ => kq.rate.wy += d,
            }
            let mut sq = s.clone();
            let oq = j.solve(&mut sq, &mut ws2, &kq, &fd_opts).unwrap();
            assert_eq!(
                (oq.info.cavitated_nodes, oq.info.draining_edges),
                (o.info.cavitated_nodes, o.info.draining_edges),
                "precondition: the step {q} must not move a node across a kink"
            );
            qf[n] = q_of(&oq);
        }
        for a in 0..4 {
            fd[a][q] = -(qf[0][a] - qf[1][a]) / (2.0 * h);
        }
    }
    let an = |a: usize, q: usize| {
        if q < 4 {
            full.stiffness[a][q]
        } else {
            full.damping[a][q - 4]
        }
    };
    let mut worst: f64 = 0.0;
    for (ra, qa) in [
        (0, 0),
        (0, 2),
        (2, 0),
        (2, 2),
        (0, 4),
        (0, 6),
        (2, 4),
        (2, 6),
    ] {
        let (mut scale, mut err) = (0.0f64, 0.0f64);
        for (a, row) in fd.iter().enumerate().skip(ra).take(2) {
            for (q, &v) in row.iter().enumerate().skip(qa).take(2) {
                scale = scale.max(v.abs());
                err = err.max((an(a, q) - v).abs());
            }
        }
        if stored && qa >= 4 && scheme != TimeScheme::Split {
            // No rate dependence with a stored content history: both sides exactly zero.
            assert!(scale == 0.0 && err == 0.0, "rate columns {scale:e} {err:e}");
            continue;
        }
        println!(
            "block rows {ra}.. cols {qa}..: relative error {:.2e}",
            err / scale
        );
        worst = worst.max(err / scale);
    }
    // A stored history of a cavitated film keeps the zone (without one the film starts
    // full, and one step of 0.1 ms fills most of it).
    assert!(
        !stored || o.fraction_min < 0.9,
        "precondition: a cavitated zone (the history terms act on F)"
    );
    assert!(worst < RTOL_COEFFICIENTS, "coefficient error {worst:e}");
    for a in 0..4 {
        for q in [0, 1] {
            assert_eq!(
                trans.stiffness[a][q].to_bits(),
                full.stiffness[a][q].to_bits()
            );
            assert_eq!(trans.damping[a][q].to_bits(), full.damping[a][q].to_bits());
        }
        for q in [2, 3] {
            assert_eq!(trans.stiffness[a][q], 0.0);
            assert_eq!(trans.damping[a][q], 0.0);
        }
    }
}

/// Where a free-draining edge node is extrapolated below the floor of the two-phase model
/// (p < 0, here one column at ε ≥ 0.3), `load()` clamps its load pressure to the floor, and
/// the coefficient path (`load_slope`) must then give that node slope 0. (Without it K and C
/// were off by 6.3e-5 and 8.0e-5 relative, constant for steps from 1e-3 to 1e-6: not a
/// finite-difference error but the clamped nodes' share of ∂F/∂q.)
#[test]
fn coefficients_match_finite_differences_two_phase_clamped_edge() {
    let j = grooved_two_phase::<f64, 48, 10>();
    let k0 = kin(0.1 * PLAIN_CLEARANCE, -0.5 * PLAIN_CLEARANCE, OMEGA);
    let (ek, ec, s) = coefficient_errors("two-phase grooved, eps 0.5", &j, &k0);
    assert!(edge_pressure_min(&s) < 0.0, "precondition: a clamped edge");
    assert!(ek < RTOL_COEFFICIENTS, "stiffness error {ek:e}");
    assert!(ec < RTOL_COEFFICIENTS, "damping error {ec:e}");
}

/// Swift-Stieber plain journal (ambient edges, p_cav = ambient) at ε ≈ 0.5: the cavitated set
/// is frozen in the kernel's coefficients; the steps are small enough not to move it
/// (asserted in `fd_coefficients`: a moved rupture node changes the force by O(Δθ)).
#[test]
fn coefficients_match_finite_differences_swift_stieber() {
    let j = fixtures::plain_journal::<f64, _, 48, 10>(SwiftStieber { p_cav: AMBIENT }).unwrap();
    let k0 = kin(0.1 * PLAIN_CLEARANCE, -0.5 * PLAIN_CLEARANCE, OMEGA);
    let (ek, ec, _) = coefficient_errors("Swift-Stieber, eps 0.51", &j, &k0);
    assert!(ek < RTOL_COEFFICIENTS, "stiffness error {ek:e}");
    assert!(ec < RTOL_COEFFICIENTS, "damping error {ec:e}");
}

/// Half-Sommerfeld: the kernel's coefficients weight the cells the clip line crosses by their
/// positive share (sub-cell), while the reported force clips whole nodes, so finite
/// differences of that force differ from the coefficients at O(Δθ): whether the node next to
/// the clip line counts or not shifts the FD derivative by up to one cell of the positive arc
/// (≈ π), Δθ/π ≈ 4 % at 48 cells, and more where dp/dq peaks near the clip line. Loose
/// tolerances: 10 % at 48 cells (measured 7.8 %), 1 % at 96 and 192 cells (measured 0.13 % at
/// both: at NY = 10 the difference stops falling with NX; not investigated further).
const RTOL_COEFFICIENTS_HS: (f64, f64) = (0.1, 0.01);

fn hs_coefficient_error<const NX: usize>() -> f64 {
    let j = fixtures::plain_journal::<f64, _, NX, 10>(HalfSommerfeld).unwrap();
    let k0 = kin(0.1 * PLAIN_CLEARANCE, -0.5 * PLAIN_CLEARANCE, OMEGA);
    let (ek, ec, _) = coefficient_errors(&format!("half-Sommerfeld {NX}x10"), &j, &k0);
    ek.max(ec)
}

#[test]
fn coefficients_match_finite_differences_half_sommerfeld_loosely() {
    let e = [
        hs_coefficient_error::<48>(),
        hs_coefficient_error::<96>(),
        hs_coefficient_error::<192>(),
    ];
    println!(
        "half-Sommerfeld: coefficients vs FD {:.2e} / {:.2e} / {:.2e} at 48 / 96 / 192 cells",
        e[0], e[1], e[2]
    );
    assert!(e[0] < RTOL_COEFFICIENTS_HS.0, "48 cells: {:e}", e[0]);
    assert!(e[1] < RTOL_COEFFICIENTS_HS.1, "96 cells: {:e}", e[1]);
    assert!(e[2] < RTOL_COEFFICIENTS_HS.1, "192 cells: {:e}", e[2]);
}

// ---------------------------------------------------------------------------------------------
// 2. Centred journal.
// ---------------------------------------------------------------------------------------------

fn centred_force<C: Cavitation<f64>>(cav: C) -> FilmOutput<f64> {
    let j = fixtures::plain_journal::<f64, _, 48, 10>(cav).unwrap();
    let (mut s, mut ws) = boxed::<f64, 48, 10>(AMBIENT);
    j.solve(
        &mut s,
        &mut ws,
        &kin(0.0, 0.0, OMEGA),
        &SolveOptions::default(),
    )
    .unwrap()
}

#[test]
fn centred_journal_carries_no_load() {
    // Scale: the load of the same journal at ε = 0.5. A centred plain journal has uniform
    // gap and uniform Couette flux, so any force is round-off in the force sum.
    const RTOL: f64 = 1e-10;
    let j = fixtures::plain_journal::<f64, _, 48, 10>(HalfSommerfeld).unwrap();
    let (mut s, mut ws) = boxed::<f64, 48, 10>(AMBIENT);
    let w_ref = norm2(
        j.solve(
            &mut s,
            &mut ws,
            &kin(0.0, -0.5 * PLAIN_CLEARANCE, OMEGA),
            &SolveOptions::default(),
        )
        .unwrap()
        .force,
    );
    for (name, o) in [
        ("half-Sommerfeld", centred_force(HalfSommerfeld)),
        (
            "Swift-Stieber",
            centred_force(SwiftStieber { p_cav: AMBIENT }),
        ),
        ("two-phase", centred_force(fixtures::two_phase::<f64>())),
    ] {
        let rel = norm2(o.force) / w_ref;
        println!("{name}: centred force {:?} N, relative {rel:.2e}", o.force);
        assert!(rel < RTOL, "{name}: centred force {:?}", o.force);
    }
}

// ---------------------------------------------------------------------------------------------
// 3. Rotational symmetry of the plain journal.
// ---------------------------------------------------------------------------------------------

/// Solves the plain journal (cold) displaced by `e` at angle `a`: (force, state).
fn at_angle<C: Cavitation<f64>, const NX: usize, const NY: usize>(
    j: &Journal<f64, C, NX, NY>,
    e: f64,
    a: f64,
) -> ([f64; 2], Box<FilmState<f64, NX, NY>>) {
    let (mut s, mut ws) = boxed::<f64, NX, NY>(AMBIENT);
    let o = j
        .solve(
            &mut s,
            &mut ws,
            &kin(e * a.cos(), e * a.sin(), OMEGA),
            &SolveOptions::default(),
        )
        .unwrap();
    (o.force, s)
}

/// An exact grid rotation maps node i to node i + k with the same gap up to the rounding of
/// cos/sin, and both cold solves take the same Newton path: force and pressure agree to
/// round-off (measured 1e-15) times a modest condition factor.
const RTOL_GRID_ROTATION: f64 = 1e-12;
/// Rotation by half a cell (the worst alignment of the pressure peak and the rupture line
/// with the nodes) at 64 × 10: a discretisation error, bounded by the grid error of the load
/// itself at this resolution (64 × 17 is 4.6e-3 below the Richardson limit, test 4).
/// Measured 0.4e-3 (half-Sommerfeld) to 1.4e-3 (two-phase).
const RTOL_HALF_CELL_ROTATION: f64 = 5e-3;

fn check_rotation<C: Cavitation<f64>>(name: &str, cav: C) {
    const NX: usize = 64;
    const NY: usize = 10;
    const SHIFT: usize = 5;
    let j = fixtures::plain_journal::<f64, _, NX, NY>(cav).unwrap();
    let e = 0.6 * PLAIN_CLEARANCE;
    let a0 = -1.2;
    let dth = TAU / NX as f64;
    let (f0, s0) = at_angle(&j, e, a0);
    let (f1, s1) = at_angle(&j, e, a0 + SHIFT as f64 * dth);
    let w = norm2(f0);
    let r0 = rotate(f0, SHIFT as f64 * dth);
    let err_f = norm2([f1[0] - r0[0], f1[1] - r0[1]]) / w;
    let p_scale = s0
        .pressure
        .iter()
        .flatten()
        .fold(0.0f64, |m, &p| m.max(p - AMBIENT));
    let mut err_p: f64 = 0.0;
    for i in 0..NX {
        for jj in 0..NY {
            err_p = err_p.max((s1.pressure[(i + SHIFT) % NX][jj] - s0.pressure[i][jj]).abs());
        }
    }
    err_p /= p_scale;
    let off = 0.5 * dth;
    let (f2, _) = at_angle(&j, e, a0 + off);
    let r2 = rotate(f0, off);
    let err_off = norm2([f2[0] - r2[0], f2[1] - r2[1]]) / w;
    println!(
        "{name}: |F| {w:.3} N; {SHIFT}-cell rotation: force {err_f:.2e}, pressure {err_p:.2e}; \
         half-cell rotation: force {err_off:.2e}"
    );
    assert!(
        err_f < RTOL_GRID_ROTATION,
        "{name}: grid-rotated force {err_f:e}"
    );
    assert!(
        err_p < RTOL_GRID_ROTATION,
        "{name}: grid-rotated pressure {err_p:e}"
    );
    assert!(
        err_off < RTOL_HALF_CELL_ROTATION,
        "{name}: half-cell-rotated force {err_off:e}"
    );
}

#[test]
fn rotated_position_rotates_the_force() {
    check_rotation("half-Sommerfeld", HalfSommerfeld);
    check_rotation("Swift-Stieber", SwiftStieber { p_cav: AMBIENT });
    check_rotation("two-phase", fixtures::two_phase::<f64>());
}

// ---------------------------------------------------------------------------------------------
// 4. Grid convergence of the load capacity.
// ---------------------------------------------------------------------------------------------

/// Largest relative difference of the load on the coarse grids (32 × 9, 64 × 17) from the
/// finest (128 × 33). With the axial end corrections of the force quadrature (the parabolic
/// axial profile integrated exactly, `Journal::axial_end_corrections`) the axial error is
/// gone to higher order, and what is left is the rupture (Swift-Stieber) or clip
/// (half-Sommerfeld) line's position between nodes: small and not monotone in the grid.
/// Measured: Swift-Stieber 3.1e-4 (not monotone), half-Sommerfeld 1.7e-3 (monotone, order
/// 1.9: the clip line). (Before
/// the end corrections the trapezoidal rule's `(Δy/B)²` made the convergence a clean
/// second order, observed 1.81 / 1.99, with the finest grid 1.3e-3 / 0.9e-3 below its
/// Richardson limit.) Bound: a grid fine enough for design-table comparisons (3 %
/// tolerances in `film_validation`) by an order of magnitude.
const RTOL_GRID_SPREAD: f64 = 3e-3;

fn load_capacity<C: Cavitation<f64>, const NX: usize, const NY: usize>(cav: C, eps: f64) -> f64 {
    let j = fixtures::plain_journal::<f64, _, NX, NY>(cav).unwrap();
    let (f, _) = at_angle(&j, eps * PLAIN_CLEARANCE, -FRAC_PI_2);
    norm2(f)
}

/// Load of the plain journal (L/D = 0.5) at ε = 0.6 on grids refined by 2 in both directions
/// (NX doubles, the number of axial intervals NY − 1 doubles).
fn check_convergence<C: Cavitation<f64>>(name: &str, cav: C) {
    const EPS: f64 = 0.6;
    // The finest grid's workspace is megabytes: boxed (`at_angle`), like every film here.
    let (w1, w2, w3) = (
        load_capacity::<_, 32, 9>(cav, EPS),
        load_capacity::<_, 64, 17>(cav, EPS),
        load_capacity::<_, 128, 33>(cav, EPS),
    );
    let spread = ((w1 - w3).abs()).max((w2 - w3).abs()) / w3;
    println!(
        "{name}: W = {w1:.4} / {w2:.4} / {w3:.4} N on 32x9 / 64x17 / 128x33; coarse grids \
         within {spread:.2e} of the finest"
    );
    assert!(
        spread < RTOL_GRID_SPREAD,
        "{name}: coarse grids {spread:e} off"
    );
}

#[test]
fn load_capacity_converges_under_grid_refinement() {
    check_convergence("Swift-Stieber", SwiftStieber { p_cav: AMBIENT });
    check_convergence("half-Sommerfeld", HalfSommerfeld);
}

// ---------------------------------------------------------------------------------------------
// 5. Single against double precision.
// ---------------------------------------------------------------------------------------------

/// Budget of the f32 force relative to f64: the f32 default residual tolerance (2e-5). A
/// converged f32 solve is not expected closer to the exact discrete solution than its
/// stopping criterion allows; f32 rounding of the inputs alone (6e-8) is far below it.
/// Measured 1.6e-7 (two-phase grooved), 2.7e-7 (half-Sommerfeld).
const RTOL_F32: f64 = 2e-5;

fn f32_vs_f64<C32, C64>(
    name: &str,
    j32: &Journal<f32, C32, 32, 8>,
    j64: &Journal<f64, C64, 32, 8>,
) -> f64
where
    C32: Cavitation<f32>,
    C64: Cavitation<f64>,
{
    let (ex, ey) = (0.1 * PLAIN_CLEARANCE, -0.5 * PLAIN_CLEARANCE);
    let opts = SolveOptions::<f32>::default();
    let (mut s, mut ws) = boxed::<f32, 32, 8>(AMBIENT as f32);
    let o32 = j32
        .solve(&mut s, &mut ws, &kin(ex, ey, OMEGA), &opts)
        .unwrap();
    assert!(o32.info.residual <= opts.tolerance, "{name}: f32 residual");
    let (mut s, mut ws) = boxed::<f64, 32, 8>(AMBIENT);
    let o64 = j64
        .solve(
            &mut s,
            &mut ws,
            &kin(ex, ey, OMEGA),
            &SolveOptions::default(),
        )
        .unwrap();
    let f = [o32.force[0] as f64, o32.force[1] as f64];
    let rel = norm2([f[0] - o64.force[0], f[1] - o64.force[1]]) / norm2(o64.force);
    println!(
        "{name}: f32 {:?} N ({} iterations, residual {:.2e}), f64 {:?} N ({} iterations): \
         relative difference {rel:.2e}",
        o32.force, o32.info.iterations, o32.info.residual, o64.force, o64.info.iterations
    );
    rel
}

#[test]
fn single_precision_matches_double() {
    let tp = f32_vs_f64(
        "two-phase grooved",
        &grooved_two_phase::<f32, 32, 8>(),
        &grooved_two_phase::<f64, 32, 8>(),
    );
    let hs = f32_vs_f64(
        "half-Sommerfeld",
        &fixtures::plain_journal::<f32, _, 32, 8>(HalfSommerfeld).unwrap(),
        &fixtures::plain_journal::<f64, _, 32, 8>(HalfSommerfeld).unwrap(),
    );
    assert!(tp < RTOL_F32, "two-phase: f32 off by {tp:e}");
    assert!(hs < RTOL_F32, "half-Sommerfeld: f32 off by {hs:e}");
}

// ---------------------------------------------------------------------------------------------
// 6. The history transient: exact lubricant conservation under any motion, the schemes'
//    order, and the storage's error estimate.
// ---------------------------------------------------------------------------------------------

const SQ_NX: usize = 48;
const SQ_NY: usize = 10;

/// Gap h at the node centres θ_i = (i + ½)·2π/NX of a plain bore (physics notes §1).
fn gap_field(pose: &Pose<f64>, clearance: f64) -> [[f64; SQ_NY]; SQ_NX] {
    let dth = TAU / SQ_NX as f64;
    let mut h = [[0.0; SQ_NY]; SQ_NX];
    for (i, hi) in h.iter_mut().enumerate() {
        let th = (i as f64 + 0.5) * dth;
        for (jj, hv) in hi.iter_mut().enumerate() {
            let y = -0.5 * PLAIN_WIDTH + jj as f64 * PLAIN_WIDTH / (SQ_NY - 1) as f64;
            *hv =
                clearance - (pose.ex + pose.gx * y) * th.cos() - (pose.ey + pose.gy * y) * th.sin();
        }
    }
    h
}

/// Σ over the interior control volumes of `a·b·R Δθ Δy`. These are the volumes that carry a
/// balance (and so a storage term): the edge nodes hold boundary rows, and their half-cells
/// of the trapezoid rule store nothing.
fn interior_integral(a: &[[f64; SQ_NY]; SQ_NX], b: &[[f64; SQ_NY]; SQ_NX]) -> f64 {
    let da = PLAIN_RADIUS * TAU / SQ_NX as f64 * PLAIN_WIDTH / (SQ_NY - 1) as f64;
    let mut v = 0.0;
    for (ai, bi) in a.iter().zip(b) {
        for jj in 1..SQ_NY - 1 {
            v += ai[jj] * bi[jj] * da;
        }
    }
    v
}

/// The journal's motion as the run-up moves it: the trapezoidal rule, `q₁ = q₀ + Δt (q̇₀ +
/// q̇₁)/2`, `q̇₁ = q̇₀ + Δt (q̈₀ + q̈₁)/2`, with an acceleration that changes every step and
/// steps of varying size (neither the gap's rate nor its change over a step is then that of
/// a constant velocity, `Δh ≠ ḣ Δt`). Starts at `pose0` with the rate `rate0`; `accel(t)`
/// (m/s², rad/s² for the tilts) drives e_Y and g_X.
struct TrapezoidalMotion {
    t: f64,
    pose: Pose<f64>,
    rate: PoseRate<f64>,
    accel: [f64; 2],
    step: usize,
}

impl TrapezoidalMotion {
    /// Acceleration of e_Y (m/s²) and g_X (rad/s²) at t: a swing over the run.
    fn accel(t: f64) -> [f64; 2] {
        [
            0.06 * (TAU * t / SQ_DURATION).cos(),
            -2.0 * (TAU * t / SQ_DURATION).sin(),
        ]
    }
    fn new(pose: Pose<f64>, rate: PoseRate<f64>) -> Self {
        Self {
            t: 0.0,
            pose,
            rate,
            accel: Self::accel(0.0),
            step: 0,
        }
    }
    /// The next step of about `dt` (s), varying by ±40 % from step to step.
    fn next_step(&mut self, dt: f64) -> f64 {
        self.step += 1;
        dt * (1.0 + 0.4 * (1.7 * self.step as f64).sin())
    }
    /// Advances by exactly `h` (s); returns it.
    fn advance_by(&mut self, h: f64) -> f64 {
        let a1 = Self::accel(self.t + h);
        let v1 = [
            self.rate.vy + 0.5 * h * (self.accel[0] + a1[0]),
            self.rate.wx + 0.5 * h * (self.accel[1] + a1[1]),
        ];
        self.pose.ey += 0.5 * h * (self.rate.vy + v1[0]);
        self.pose.gx += 0.5 * h * (self.rate.wx + v1[1]);
        (self.rate.vy, self.rate.wx) = (v1[0], v1[1]);
        self.accel = a1;
        self.t += h;
        h
    }
    fn kinematics(&self, omega: f64) -> Kinematics<f64> {
        Kinematics {
            pose: self.pose,
            rate: self.rate,
            omega_journal: omega,
            omega_bushing: 0.0,
            temperature: T_FILM,
        }
    }
}

struct SqueezeRun {
    /// Σ |∬hF dA change| over the steps, m³, from the test's own gap and the solved fraction
    /// field: the scale of the balance.
    volume_change: f64,
    /// Σ |defect| of the scheme's recurrence of that content with the net inflow through the
    /// boundary (supply − side), m³ ([`ContentBalance`]).
    defect: f64,
    /// Largest relative closure error of a step's own balance, supply − side = storage.
    closure: f64,
    /// Smallest lubricant fraction met.
    fraction_min: f64,
    /// Steps taken.
    steps: usize,
}

/// A non-rotating plain journal (two-phase, ambient edges) pulled away from the bottom of the
/// bore from ε = 0.6 at `SQ_SPEED`, accelerated and tilted ([`TrapezoidalMotion`]), over
/// `SQ_DURATION` in steps of about `dt`, each accepted. The start is the quasi-static film
/// at the initial motion, accepted as the history.
fn squeeze_run(scheme: TimeScheme, dt: f64) -> SqueezeRun {
    let c = PLAIN_CLEARANCE;
    let j = fixtures::plain_journal::<f64, _, SQ_NX, SQ_NY>(fixtures::two_phase::<f64>()).unwrap();
    let (mut s, mut ws) = boxed::<f64, SQ_NX, SQ_NY>(AMBIENT);
    let mut motion = TrapezoidalMotion::new(
        Pose {
            ey: -0.6 * c,
            ..Pose::default()
        },
        PoseRate {
            vy: SQ_SPEED,
            ..PoseRate::default()
        },
    );
    let qs = Transient::QuasiStatic;
    let k = motion.kinematics(0.0);
    let o = j
        .solve(&mut s, &mut ws, &k, &SolveOptions::default())
        .unwrap();
    j.accept(&mut s, &k, &qs).unwrap();
    let _ = o;
    let mut v_prev = interior_integral(&gap_field(&k.pose, c), &j.fraction_field(&s, T_FILM));
    let mut balance = ContentBalance::new(scheme, v_prev);
    let mut run = SqueezeRun {
        volume_change: 0.0,
        defect: 0.0,
        closure: 0.0,
        fraction_min: 1.0,
        steps: 0,
    };
    while motion.t < SQ_DURATION * (1.0 - 1e-9) {
        let step = motion.next_step(dt);
        for h in stages(scheme, step) {
            motion.advance_by(h);
            let k = motion.kinematics(0.0);
            let transient = Transient::History { dt: h, scheme };
            let opts = SolveOptions {
                transient,
                ..SolveOptions::default()
            };
            let o = j.solve(&mut s, &mut ws, &k, &opts).unwrap();
            j.accept(&mut s, &k, &transient).unwrap();
            let q = o.supply_flow - o.side_flow;
            run.closure = run
                .closure
                .max((q - o.storage_flow).abs() / o.storage_flow.abs());
            run.fraction_min = run.fraction_min.min(o.fraction_min);
            let v = interior_integral(&gap_field(&k.pose, c), &j.fraction_field(&s, T_FILM));
            run.defect += balance.step(h, v, q).abs();
            run.volume_change += (v - v_prev).abs();
            v_prev = v;
        }
        run.steps += 1;
    }
    run
}

/// The solves of one step of `dt` (s) under `scheme`: TR-BDF2's two stages, `γΔt` and
/// `(1 − γ)Δt`, or the one step.
fn stages(scheme: TimeScheme, dt: f64) -> Vec<f64> {
    if scheme == TimeScheme::TrBdf2 {
        vec![TR_BDF2_GAMMA * dt, (1.0 - TR_BDF2_GAMMA) * dt]
    } else {
        vec![dt]
    }
}

/// Squeeze speed, m/s, and run: ε from 0.6 towards 0.3 in 15 ms, deep film rupture under
/// the receding journal.
const SQ_SPEED: f64 = 5e-4;
const SQ_DURATION: f64 = 0.015;
/// The kernel's own per-step closure, supply − side = storage: solver tolerance (measured
/// 1e-11 relative).
const RTOL_FLUX_CLOSURE: f64 = 1e-9;
/// Exact discrete conservation: the content follows the scheme's recurrence with the
/// boundary inflow, step after step, to solver tolerance and round-off (measured ≈ 1e-11 of
/// the content's change; rebuilding the previous content from the current gap, `h − ḣΔt`,
/// missed it by the difference between `ḣΔt` and the step's true `Δh`).
const RTOL_CONSERVATION: f64 = 1e-9;

/// The content schemes conserve the lubricant exactly under the run-up's own motion (trapezoidal,
/// accelerating, variable steps), at two step sizes, through a deep rupture of the film:
/// the content the test computes from its own gap and the solved fraction field follows the
/// scheme's recurrence with the flow through the film's boundary.
#[test]
fn history_transient_conserves_lubricant_exactly() {
    for scheme in [
        TimeScheme::Bdf2,
        TimeScheme::BackwardEuler,
        TimeScheme::TrBdf2,
    ] {
        for dt in [5e-4, 2.5e-4] {
            let r = squeeze_run(scheme, dt);
            let defect = r.defect / r.volume_change;
            println!(
                "{scheme:?}, {} steps of about {dt:.1e} s: content moved {:.6e} m3, recurrence \
                 defect {defect:.2e} of it, step closure {:.1e}, F_min {:.1e}",
                r.steps, r.volume_change, r.closure, r.fraction_min
            );
            assert!(r.fraction_min < 0.5, "precondition: the film ruptures");
            assert!(
                r.closure < RTOL_FLUX_CLOSURE,
                "flux closure {:e}",
                r.closure
            );
            assert!(
                defect < RTOL_CONSERVATION,
                "{scheme:?}: lubricant volume off by {defect:e}"
            );
        }
    }
}

/// In a full film the storage is the squeeze `∂h/∂t`, whatever the history. The history's
/// backward difference approximates it: the force of the history film against the
/// quasi-static film's along the same trapezoidal motion (accelerating, variable steps), at
/// two step sizes over the same 10 ms. The largest deviation must fall at second order for
/// the second-order schemes, BDF2 and TR-BDF2 (measured 2.00 and 1.96, printed), and at
/// first order for backward Euler; the bounds leave room for the uneven steps.
const FULL_FILM_MIN_ORDER_SECOND: f64 = 1.7;
const FULL_FILM_MAX_ORDER_EULER: f64 = 1.3;

#[test]
fn history_is_the_squeeze_in_a_full_film_to_the_scheme_order() {
    // The full film of section 7: ambient 2 bar, a circumferential groove fed at 50 bar.
    const P_AMB: f64 = 2e5;
    let b = Boundary {
        ambient_pressure: P_AMB,
        supply_pressure: 50e5,
        edges: Edges::Ambient,
    };
    let gap = CircumferentialGroove {
        bore: PlainBore::new(PLAIN_CLEARANCE).unwrap(),
        width: 0.2 * PLAIN_WIDTH,
        depth: 5e-4,
    };
    let grid = Grid::new(PLAIN_RADIUS, PLAIN_WIDTH).unwrap();
    let j = Journal::<f64, _, 48, 10>::new(grid, &gap, fixtures::two_phase(), fixtures::oil(), b)
        .unwrap();
    let start = kin::<f64>(0.1 * PLAIN_CLEARANCE, -0.3 * PLAIN_CLEARANCE, OMEGA);
    let worst_deviation = |scheme: TimeScheme, dt: f64| -> f64 {
        let mut motion = TrapezoidalMotion::new(
            start.pose,
            PoseRate {
                vy: SQ_SPEED,
                ..PoseRate::default()
            },
        );
        let (mut s, mut ws) = boxed::<f64, 48, 10>(P_AMB);
        let mut sq = Box::new(FilmState::new(P_AMB));
        let k = motion.kinematics(OMEGA);
        j.solve(&mut s, &mut ws, &k, &SolveOptions::default())
            .unwrap();
        j.accept(&mut s, &k, &Transient::QuasiStatic).unwrap();
        let (mut worst, mut fraction_min) = (0.0f64, 1.0f64);
        // Skip the first 2 ms: the start's backward-Euler step.
        while motion.t < 0.01 {
            let step = motion.next_step(dt);
            let mut o = None;
            for h in stages(scheme, step) {
                motion.advance_by(h);
                let k = motion.kinematics(OMEGA);
                let transient = Transient::History { dt: h, scheme };
                let opts = SolveOptions {
                    transient,
                    ..SolveOptions::default()
                };
                o = Some(j.solve(&mut s, &mut ws, &k, &opts).unwrap());
                j.accept(&mut s, &k, &transient).unwrap();
            }
            let (o, k) = (o.unwrap(), motion.kinematics(OMEGA));
            let o_qs = j
                .solve(&mut sq, &mut ws, &k, &SolveOptions::default())
                .unwrap();
            fraction_min = fraction_min.min(o.fraction_min);
            if motion.t > 0.002 {
                let rel = norm2([o.force[0] - o_qs.force[0], o.force[1] - o_qs.force[1]])
                    / norm2(o_qs.force);
                worst = worst.max(rel);
            }
        }
        assert_eq!(fraction_min, 1.0, "precondition: full film");
        worst
    };
    for scheme in [
        TimeScheme::Bdf2,
        TimeScheme::BackwardEuler,
        TimeScheme::TrBdf2,
    ] {
        let (e1, e2) = (worst_deviation(scheme, 2e-4), worst_deviation(scheme, 1e-4));
        let order = (e1 / e2).log2();
        println!(
            "{scheme:?}: history vs quasi-static force in a full film: {e1:.2e} at 0.2 ms, \
             {e2:.2e} at 0.1 ms (order {order:.2})"
        );
        if scheme != TimeScheme::BackwardEuler {
            assert!(
                order > FULL_FILM_MIN_ORDER_SECOND,
                "{scheme:?}: order {order}"
            );
        } else {
            assert!(
                order < FULL_FILM_MAX_ORDER_EULER,
                "the check can fail: {order}"
            );
        }
    }
}

/// The storage's error estimate is the scheme's local error, `2/9·Δt³·|V'''|` for the
/// second-order backward difference and `|C(γ)|·Δt³·|V'''|` (`C = −0.0404`) for a TR-BDF2
/// step: a centred journal in a bore whose clearance moves with the jerk
/// `d³h/dt³ = −A Ω sin(Ω t)` (`h = c + A/Ω²·(1 − cos Ω t)`, sampled in closed form on
/// varying steps: a trapezoidal integration of it would add its own step-to-step local
/// error to the samples, which a third divided difference of them amplifies back to the
/// jerk's size), the film rebuilt at each solve's clearance, at rest, its content carried
/// by the history, full film (ambient 5 bar, so every node's content is `h`): the estimate
/// must equal the
/// scheme's constant times `Δt³·A Ω |sin(Ω t)|/atol` from the closed-form jerk. The divided
/// difference spans four stored contents and is first order on uneven steps: 10 % at about
/// 200 steps per period, away from the jerk's zeros.
const RTOL_STORAGE_ERROR: f64 = 0.1;
/// TR-BDF2's local error constant `|C(γ)| = (3γ² − 4γ + 2)/(12 (2 − γ))` at `γ = 2 − √2`,
/// from the scheme's Taylor expansion (Hosea and Shampine 1996): `√2/2 − 2/3`.
const TR_BDF2_ERROR_CONSTANT: f64 = 0.040_440_114_519_880_8;

#[test]
fn storage_error_is_the_scheme_local_error() {
    use whirl_kernel::{EarlierContent, StorageTolerance};
    const NX: usize = 16;
    const NY: usize = 7;
    const P_AMB: f64 = 5e5;
    let (amp, omega) = (2e3 * PLAIN_CLEARANCE, TAU / 0.01);
    let gap = |t: f64| PLAIN_CLEARANCE + amp / (omega * omega) * (1.0 - (omega * t).cos());
    let jerk = |t: f64| -amp * omega * (omega * t).sin();
    let b = Boundary {
        ambient_pressure: P_AMB,
        supply_pressure: P_AMB,
        edges: Edges::Ambient,
    };
    let grid = Grid::<f64, NX, NY>::new(PLAIN_RADIUS, PLAIN_WIDTH).unwrap();
    let film = |h: f64| {
        let bore = PlainBore::new(h).unwrap();
        Journal::new(grid, &bore, fixtures::two_phase(), fixtures::oil(), b).unwrap()
    };
    let at_rest = Kinematics::steady(Pose::default(), 0.0, T_FILM);
    let tol = StorageTolerance {
        atol: 1e-4 * PLAIN_CLEARANCE,
        rtol: 0.0,
    };
    // The kernel's constant, which the run-up's step control uses, is the same number.
    assert!(
        (whirl_kernel::TR_BDF2_ERROR_CONSTANT - TR_BDF2_ERROR_CONSTANT).abs() < 1e-17,
        "kernel TR-BDF2 error constant"
    );
    for (scheme, constant) in [
        (TimeScheme::Bdf2, 2.0 / 9.0),
        (TimeScheme::TrBdf2, TR_BDF2_ERROR_CONSTANT),
    ] {
        let (mut s, mut ws) = boxed::<f64, NX, NY>(P_AMB);
        let (mut t, mut h) = (0.0, gap(0.0));
        s.set_history(&[[h; NY]; NX], Pose::default(), None);
        // The oldest content the next estimate reads, and its time.
        let mut earlier: Option<([[f64; NY]; NX], f64, f64)> = None;
        let mut times = vec![0.0];
        let (mut worst, mut checked) = (0.0f64, 0);
        for n in 1..=300 {
            let dt = 0.01 / 200.0 * (1.0 + 0.3 * (1.3 * n as f64).sin());
            let parts = stages(scheme, dt);
            let last = parts.len() - 1;
            for (k, &ds) in parts.iter().enumerate() {
                t += ds;
                h = gap(t);
                times.push(t);
                let j = film(h);
                let transient = Transient::History { dt: ds, scheme };
                let opts = SolveOptions {
                    transient,
                    ..SolveOptions::default()
                };
                let o = j.solve(&mut s, &mut ws, &at_rest, &opts).unwrap();
                assert_eq!(o.fraction_min, 1.0, "precondition: full film");
                if k == last {
                    let e = j
                        .storage_error(
                            &s,
                            &ws,
                            &at_rest,
                            &transient,
                            earlier
                                .as_ref()
                                .map(|(v, d, _)| EarlierContent { volume: v, dt: *d }),
                            tol,
                        )
                        .unwrap();
                    // The third divided difference through the four contents (the earlier
                    // one's and the last three solves') is `V'''` near their mean time:
                    // compare with the jerk there, away from its zeros, where a relative
                    // comparison means something.
                    if let Some((_, _, t0)) = earlier {
                        let m = times.len();
                        let mid = 0.25 * (t0 + times[m - 3] + times[m - 2] + times[m - 1]);
                        if (omega * mid).sin().abs() > 0.3 {
                            let expected = constant * dt * dt * dt * jerk(mid).abs() / tol.atol;
                            worst = worst.max((e / expected - 1.0).abs());
                            checked += 1;
                        }
                    }
                } else {
                    assert_eq!(
                        j.storage_error(&s, &ws, &at_rest, &transient, None, tol),
                        Err(SolveError::SchemeMismatch),
                        "a first stage has no error of its own"
                    );
                }
                // Before the accept: the content this accept moves out of the estimate's
                // reach next time (BDF2: the one two steps back; TR-BDF2 after its second
                // stage: its first stage's).
                let next_earlier = if scheme == TimeScheme::TrBdf2 {
                    (k == last && s.history_depth() >= 2).then(|| {
                        let tn = times[times.len() - 2];
                        (s.volume_prev, ds, tn)
                    })
                } else {
                    (s.history_depth() >= 2)
                        .then(|| (s.volume_prev2, s.dt_prev, times[times.len() - 3]))
                };
                j.accept(&mut s, &at_rest, &transient).unwrap();
                // The stored content is the gap (a full film).
                for v in s.volume_prev.iter().flatten() {
                    assert!((v - h).abs() < 1e-15, "content {v} vs gap {h}");
                }
                if scheme != TimeScheme::TrBdf2 || k == last {
                    earlier = next_earlier;
                }
            }
        }
        println!(
            "{scheme:?}: storage error estimate vs the scheme's local error: worst {worst:.2e} \
             over {checked} steps"
        );
        assert!(checked > 100, "precondition");
        assert!(
            worst < RTOL_STORAGE_ERROR,
            "{scheme:?}: estimate off by {worst:e}"
        );
    }
}

// ---------------------------------------------------------------------------------------------
// 7. Half-Sommerfeld equals two-phase while the film is full.
// ---------------------------------------------------------------------------------------------

/// With every node above saturation (F ≡ 1) and above ambient (no clip), both models solve
/// the same linear system; the two-phase Newton stops after the full-film step. Solver
/// tolerance (measured: bit-identical).
const RTOL_FULL_FILM: f64 = 1e-10;

#[test]
fn half_sommerfeld_equals_two_phase_in_a_full_film() {
    // Ambient 2 bar (above the 1.23 bar saturation pressure at 50 °C) and a circumferential
    // groove at mid-width fed at 50 bar: every node stays above ambient and saturation.
    const P_AMB: f64 = 2e5;
    let b = Boundary {
        ambient_pressure: P_AMB,
        supply_pressure: 50e5,
        edges: Edges::Ambient,
    };
    let gap = CircumferentialGroove {
        bore: PlainBore::new(PLAIN_CLEARANCE).unwrap(),
        width: 0.2 * PLAIN_WIDTH,
        depth: 5e-4,
    };
    let grid = Grid::new(PLAIN_RADIUS, PLAIN_WIDTH).unwrap();
    let cav = fixtures::two_phase::<f64>();
    let tp = Journal::<f64, _, 48, 10>::new(grid, &gap, cav, fixtures::oil(), b).unwrap();
    let hs =
        Journal::<f64, _, 48, 10>::new(grid, &gap, HalfSommerfeld, fixtures::oil(), b).unwrap();
    let k = kin(0.1 * PLAIN_CLEARANCE, -0.4 * PLAIN_CLEARANCE, OMEGA);
    let opts = SolveOptions::default();
    let (mut s1, mut ws) = boxed::<f64, 48, 10>(P_AMB);
    let mut s2 = Box::new(FilmState::new(P_AMB));
    let o_tp = tp.solve(&mut s1, &mut ws, &k, &opts).unwrap();
    let o_hs = hs.solve(&mut s2, &mut ws, &k, &opts).unwrap();
    let p_min = s2
        .pressure
        .iter()
        .flat_map(|c| c[1..9].iter())
        .fold(f64::MAX, |m, &p| m.min(p));
    let rel =
        norm2([o_tp.force[0] - o_hs.force[0], o_tp.force[1] - o_hs.force[1]]) / norm2(o_hs.force);
    println!(
        "two-phase {:?} N, half-Sommerfeld {:?} N: relative {rel:.2e}; lowest interior gauge \
         pressure {:.0} Pa, F_min {}",
        o_tp.force,
        o_hs.force,
        p_min - P_AMB,
        o_tp.fraction_min
    );
    assert!(p_min > P_AMB, "precondition: no negative gauge pressure");
    assert!(p_min > cav.saturation_pressure(T_FILM), "precondition");
    assert_eq!(o_tp.fraction_min, 1.0, "precondition: full film");
    assert!(rel < RTOL_FULL_FILM, "forces differ by {rel:e}");
    assert!(norm2(o_hs.force) > 10.0, "the film must carry a load");
}

// ---------------------------------------------------------------------------------------------
// 8. Axial feed grooves: the force does not depend on where a groove edge falls in a cell.
// ---------------------------------------------------------------------------------------------

/// Turning the whole bearing (two axial supply grooves and the journal's displacement) by a
/// fraction of a cell moves every groove edge through the cell while leaving the physics
/// unchanged: the force turns with it and keeps its size. Acceptance of the film-fidelity
/// work: within 1 % wherever the edges fall (measured two-phase / half-Sommerfeld 0.93 % /
/// 0.73 % at 48 × 10, 0.24 % / 0.13 % at 80 × 13, 0.04 % at 160 × 26; before the groove's
/// footprint entered the faces, the volumes and the force integrals: 4.6 %, 2.1 % and
/// 0.29 %, a sawtooth that jumped as an edge crossed a node).
const RTOL_GROOVE_EDGE_POSITION: f64 = 0.01;
/// The firmware's 32 × 8 misses the 1 % (measured 2.6 % both models; before: 5.7 %); bound
/// with a third of margin. Where the 2.6 % comes from is measured by
/// [`axial_groove_edges_alone_and_the_journal_alone`]: the groove edges' own part is 2.9 %,
/// the journal's (the grid's rotation error) 1.2-1.3 %, the two partly cancelling in the
/// whole turn.
const RTOL_GROOVE_EDGE_POSITION_32X8: f64 = 0.035;

/// The whole turn of [`axial_groove_force_is_independent_of_the_edge_position`] moves two
/// things through the cells at once: the groove edges and the journal's pressure field (the
/// minimum film, the peak, the rupture line), and a grid has a sub-cell error for each. Here
/// they are moved one at a time, each against the 160 × 26 film of the same geometry (the
/// physics changes with either turn alone): the spread over the cell of the difference
/// between the grid's force and the reference's, relative to the reference force.
///
/// The groove edges alone (the grooves turned through a cell, the journal's pose held on the
/// grid) — the acceptance's own measure, "force independent of where the groove edge falls in
/// a cell": measured two-phase / half-Sommerfeld 0.27 % / 0.18 % at 80 × 13, within the 1 %.
const RTOL_GROOVE_EDGES_ALONE: f64 = 0.01;
/// ... at 48 × 10: measured 1.09 % / 0.996 %: two-phase just over the 1 % that the whole turn
/// meets there (0.93 %: the journal's part, below, cancels some of it). Bound with a third of
/// margin.
const RTOL_GROOVE_EDGES_ALONE_48X10: f64 = 0.015;
/// ... at 32 × 8: measured 2.92 % / 2.97 %: the groove edges themselves, not the grid's
/// rotation error, are what misses the 1 % on the firmware's grid. Measured splits of it
/// (not asserted: they need the film's integrals of a given pressure field):
///
/// - the solution and the quadrature take about equal parts: the 32 × 8 integrals applied to
///   the 160 × 29 solution sampled at the 32 × 8 nodes (the grids' nodes coincide) spread by
///   1.2 % / 1.9 % as the whole bearing turns, the 32 × 8 solution against those sampled
///   values by 2.1 % / 2.2 % (the 160 × 29 film itself moves by 0.2 % over these turns);
/// - most of the solution's part sits at the grooves' axial ends: through grooves (over the
///   whole width, no ends) leave 0.6 % / 0.3 % of it, grooves of 45 % to 65 % of the width
///   0.9 % to 1.5 %, the 70 % grooves here 2.1 % / 2.2 % (their ends 5 % of a row spacing
///   from the first land row). Beside a groove's axial end the first land row is held near
///   the supply pressure on the columns of the fed nodes only: the edge across the width is
///   placed inside its cell, the groove's extent along that row is not;
/// - the pressure the grooves shape is not resolved at 32 cells: the lower groove cuts the
///   film's 20 bar peak down to the supply pressure over 1.6 cells, and the 5 bar hump
///   between its trailing edge and the minimum film is 2.5 cells wide.
///
/// Tried and measured, then dropped (none reaches 1 %): the first Euler-Maclaurin correction
/// of the circumferential integrals at each groove edge (the quadratic through the edge and
/// the two land nodes: the quadrature's part 1.2 % → 0.7 % / 1.9 % → 1.5 %, the whole turn
/// 2.6 % → 2.4 % / 2.2 %); the faces beside a groove's edge as wide as the land volumes
/// they bound (their conductances scaled to the volumes' extents: the whole turn 2.6 % →
/// 2.4 % / 2.3 %, through grooves worse, 1.6 % → 2.2 % / 1.8 % → 2.0 %); the exact
/// integral of the positive part of the linear interpolant for half-Sommerfeld's clip (the plain bore's rotation error 1.2 % → 0.3 % of its force, the grooved film's 2.6 %
/// unchanged). Splitting by the plain bore at the same pose (grooved − plain) does not
/// measure the grooves' part: the grooves take the plain film's peak into their supply (the
/// plain bore carries 1.8 kN here, the grooved one 0.93 kN), so its rotation error is not the
/// grooved film's, and the difference spreads by 2.9 % / 4.5 % (two-phase with held edges: a
/// plain bore has no supply to drain them), more than the grooved film itself.
const RTOL_GROOVE_EDGES_ALONE_32X8: f64 = 0.035;
/// The journal alone (its displacement turned through a cell, the grooves held on the grid):
/// the grid's own rotation error, the minimum film, the peak and the rupture line falling
/// between nodes; measured 0.41 % / 0.24 % at 48 × 10, 0.08 % / 0.10 % at 80 × 13.
const RTOL_JOURNAL_TURN: f64 = 0.01;
/// ... at 32 × 8: measured 1.31 % / 1.16 % (the plain bore at the same pose: 0.7 % / 1.2 % of
/// its own force). Bound with a half of margin.
const RTOL_JOURNAL_TURN_32X8: f64 = 0.02;
/// The reference's own part: the 160 × 26 film's force against the 320 × 52 one's moves by
/// at most 0.064 % over the largest of these turns, a 32 × 8 cell, either turn alone
/// (two-phase, measured once: the 320 × 52 solves take 20 s), a fifteenth of the smallest
/// bound above.
const REFERENCE_SPREAD: f64 = 6.4e-4;

/// Force on the journal in the grid's frame with the two axial grooves turned by
/// `groove_turn` and the journal's displacement by `journal_turn` (rad).
fn grooved_pair_force<C: Cavitation<f64>, const NX: usize, const NY: usize>(
    cav: C,
    groove_turn: f64,
    journal_turn: f64,
) -> [f64; 2] {
    let g = [
        AxialGroove {
            centre: FRAC_PI_2 + groove_turn,
            span: 0.35,
            length: 0.7 * PLAIN_WIDTH,
            depth: 2e-4,
        },
        AxialGroove {
            centre: -FRAC_PI_2 + groove_turn,
            span: 0.35,
            length: 0.7 * PLAIN_WIDTH,
            depth: 2e-4,
        },
    ];
    let gap = Grooved {
        bore: PlainBore::new(PLAIN_CLEARANCE).unwrap(),
        grooves: &g,
    };
    let b = Boundary {
        ambient_pressure: AMBIENT,
        supply_pressure: 3e5,
        edges: Edges::FreeDraining,
    };
    let j = Journal::<f64, C, NX, NY>::new(
        Grid::new(PLAIN_RADIUS, PLAIN_WIDTH).unwrap(),
        &gap,
        cav,
        fixtures::oil(),
        b,
    )
    .unwrap();
    // Load downwards: the journal sits below the centre, between the grooves.
    let a = -FRAC_PI_2 + 0.5 + journal_turn;
    let e = 0.6 * PLAIN_CLEARANCE;
    let (mut s, mut ws) = boxed::<f64, NX, NY>(AMBIENT);
    let o = j
        .solve(
            &mut s,
            &mut ws,
            &kin(e * a.cos(), e * a.sin(), OMEGA),
            &SolveOptions::default(),
        )
        .unwrap();
    o.force
}

/// Turns per cell of the sweeps.
const TURN_STEPS: usize = 8;

fn groove_edge_spread<C: Cavitation<f64>, const NX: usize, const NY: usize>(cav: C) -> f64 {
    let dth = TAU / NX as f64;
    let f0 = grooved_pair_force::<C, NX, NY>(cav, 0.0, 0.0);
    let mut worst: f64 = 0.0;
    for k in 1..=TURN_STEPS {
        let t = dth * k as f64 / TURN_STEPS as f64;
        let f = rotate(grooved_pair_force::<C, NX, NY>(cav, t, t), -t);
        worst = worst.max(norm2([f[0] - f0[0], f[1] - f0[1]]) / norm2(f0));
    }
    worst
}

/// The spread over a cell of the `NX × NY` film's force error against the 160 × 26 film of
/// the same geometry, with the grooves turned (`grooves`) or the journal (`!grooves`) by
/// fractions of an `NX` cell, relative to the reference force at the start.
fn error_spread<C: Cavitation<f64>, const NX: usize, const NY: usize>(
    cav: C,
    grooves: bool,
) -> f64 {
    let dth = TAU / NX as f64;
    let mut first = None;
    let mut worst: f64 = 0.0;
    for k in 0..=TURN_STEPS {
        let t = dth * k as f64 / TURN_STEPS as f64;
        let (tg, tj) = if grooves { (t, 0.0) } else { (0.0, t) };
        let f = grooved_pair_force::<C, NX, NY>(cav, tg, tj);
        let r = grooved_pair_force::<C, 160, 26>(cav, tg, tj);
        let e = [f[0] - r[0], f[1] - r[1]];
        let (e0, n0) = *first.get_or_insert((e, norm2(r)));
        worst = worst.max(norm2([e[0] - e0[0], e[1] - e0[1]]) / n0);
    }
    worst
}

#[test]
fn axial_groove_force_is_independent_of_the_edge_position() {
    let tp = fixtures::two_phase::<f64>();
    let hs = HalfSommerfeld;
    let rows = [
        (
            "two-phase 32x8",
            groove_edge_spread::<_, 32, 8>(tp),
            RTOL_GROOVE_EDGE_POSITION_32X8,
        ),
        (
            "two-phase 48x10",
            groove_edge_spread::<_, 48, 10>(tp),
            RTOL_GROOVE_EDGE_POSITION,
        ),
        (
            "two-phase 80x13",
            groove_edge_spread::<_, 80, 13>(tp),
            RTOL_GROOVE_EDGE_POSITION,
        ),
        (
            "two-phase 160x26",
            groove_edge_spread::<_, 160, 26>(tp),
            RTOL_GROOVE_EDGE_POSITION,
        ),
        (
            "half-Sommerfeld 32x8",
            groove_edge_spread::<_, 32, 8>(hs),
            RTOL_GROOVE_EDGE_POSITION_32X8,
        ),
        (
            "half-Sommerfeld 48x10",
            groove_edge_spread::<_, 48, 10>(hs),
            RTOL_GROOVE_EDGE_POSITION,
        ),
        (
            "half-Sommerfeld 80x13",
            groove_edge_spread::<_, 80, 13>(hs),
            RTOL_GROOVE_EDGE_POSITION,
        ),
    ];
    for (name, spread, _) in rows {
        println!("{name}: force change as the groove edges cross a cell {spread:.2e}");
    }
    // Second order: halving the cell at least halves the spread (measured x8 from 80 x 13
    // to 160 x 26).
    assert!(rows[3].1 < 0.5 * rows[2].1 && rows[2].1 < 0.5 * rows[1].1);
    for (name, spread, tol) in rows {
        assert!(
            spread < tol,
            "{name}: force moves by {spread:e} with the groove edge position"
        );
    }
}

#[test]
fn axial_groove_edges_alone_and_the_journal_alone() {
    let tp = fixtures::two_phase::<f64>();
    let hs = HalfSommerfeld;
    // (name, groove edges alone, journal alone, their bounds)
    let rows = [
        (
            "two-phase 32x8",
            error_spread::<_, 32, 8>(tp, true),
            error_spread::<_, 32, 8>(tp, false),
            RTOL_GROOVE_EDGES_ALONE_32X8,
            RTOL_JOURNAL_TURN_32X8,
        ),
        (
            "two-phase 48x10",
            error_spread::<_, 48, 10>(tp, true),
            error_spread::<_, 48, 10>(tp, false),
            RTOL_GROOVE_EDGES_ALONE_48X10,
            RTOL_JOURNAL_TURN,
        ),
        (
            "two-phase 80x13",
            error_spread::<_, 80, 13>(tp, true),
            error_spread::<_, 80, 13>(tp, false),
            RTOL_GROOVE_EDGES_ALONE,
            RTOL_JOURNAL_TURN,
        ),
        (
            "half-Sommerfeld 32x8",
            error_spread::<_, 32, 8>(hs, true),
            error_spread::<_, 32, 8>(hs, false),
            RTOL_GROOVE_EDGES_ALONE_32X8,
            RTOL_JOURNAL_TURN_32X8,
        ),
        (
            "half-Sommerfeld 48x10",
            error_spread::<_, 48, 10>(hs, true),
            error_spread::<_, 48, 10>(hs, false),
            RTOL_GROOVE_EDGES_ALONE_48X10,
            RTOL_JOURNAL_TURN,
        ),
        (
            "half-Sommerfeld 80x13",
            error_spread::<_, 80, 13>(hs, true),
            error_spread::<_, 80, 13>(hs, false),
            RTOL_GROOVE_EDGES_ALONE,
            RTOL_JOURNAL_TURN,
        ),
    ];
    for (name, edges, journal, _, _) in rows {
        println!(
            "{name}: force error spread against 160x26 as the groove edges alone cross a cell \
             {edges:.2e}, as the journal alone does {journal:.2e}"
        );
    }
    for (name, edges, journal, tol_edges, tol_journal) in rows {
        assert!(
            edges < tol_edges,
            "{name}: the groove edges alone move the force by {edges:e}"
        );
        assert!(
            journal < tol_journal,
            "{name}: the journal's turn alone moves the force by {journal:e}"
        );
        // What is measured must stand clear of the reference's own variation.
        assert!(edges > 2.0 * REFERENCE_SPREAD, "{name}: precondition");
    }
    // The groove edges' part converges at second order: each refinement (x1.5, x1.67) cuts
    // it at least by half (measured x2.7 and x4).
    for m in [0, 3] {
        assert!(rows[m + 1].1 < 0.5 * rows[m].1 && rows[m + 2].1 < 0.5 * rows[m + 1].1);
    }
}
