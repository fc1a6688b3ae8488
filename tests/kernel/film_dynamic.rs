//! Frequency-dependent coefficients of the mass-conserving two-phase film
//! (`Journal::dynamic_coefficients`) against the time-domain film: the journal is driven on a
//! small harmonic orbit with the history transient (the discrete `∂(hF)/∂t` of the run-up), and
//! the in-phase and quadrature parts of the film force over a period give the dynamic stiffness
//! and damping that the frequency-domain solve must reproduce. Independent code paths: the
//! frequency-domain solve never integrates in time, the time-domain one never forms `S`.
//! Measured values are printed (`cargo test --test kernel film_dynamic -- --nocapture`).

use core::f64::consts::{FRAC_PI_2, TAU};
use whirl_kernel::fixtures::{self, AMBIENT, PLAIN_CLEARANCE, PLAIN_WIDTH};
use whirl_kernel::{
    AxialGroove, Boundary, Edges, FilmState, Grid, Grooved, HalfSommerfeld, Journal, Kinematics,
    PlainBore, Pose, PoseRate, SolveOptions, Transient, TwoPhase, Workspace,
};

const OMEGA: f64 = 6000.0 / 60.0 * TAU;
const NX: usize = 48;
const NY: usize = 10;

/// The grooved two-phase test journal of film_properties.rs (supply groove at the top, 2 bar,
/// free-draining edges).
fn film() -> Journal<f64, TwoPhase<f64>, NX, NY> {
    let g = [AxialGroove {
        centre: FRAC_PI_2,
        span: 0.3,
        length: 0.6 * PLAIN_WIDTH,
        depth: 2e-4,
    }];
    Journal::new(
        Grid::new(fixtures::PLAIN_RADIUS, PLAIN_WIDTH).unwrap(),
        &Grooved {
            bore: PlainBore::new(PLAIN_CLEARANCE).unwrap(),
            grooves: &g,
        },
        fixtures::two_phase(),
        fixtures::oil(),
        Boundary {
            ambient_pressure: AMBIENT,
            supply_pressure: 2e5,
            edges: Edges::FreeDraining,
        },
    )
    .unwrap()
}

fn kin(ey: f64) -> Kinematics<f64> {
    Kinematics::steady(
        Pose {
            ey,
            ..Pose::default()
        },
        OMEGA,
        fixtures::TEMPERATURE,
    )
}

/// Dynamic (K, C) along Y from a driven orbit `e_Y = e₀ + a sin(ωt)`: Fourier coefficients
/// of F_Y over the last of `periods` periods, `steps` steps per period.
fn time_domain(ey0: f64, whirl: f64, periods: usize, steps: usize) -> (f64, f64) {
    let j = film();
    let amp = 1e-3 * PLAIN_CLEARANCE;
    let dt = TAU / whirl / steps as f64;
    let mut s = Box::new(FilmState::new(AMBIENT));
    let mut ws = Box::new(Workspace::new());
    // Start: the quasi-static film at the orbit's initial pose and rate, accepted as the
    // history (consistent: no start transient to decay).
    let mut k_start = kin(ey0);
    k_start.rate.vy = amp * whirl;
    j.solve(&mut s, &mut ws, &k_start, &SolveOptions::default())
        .unwrap();
    j.accept(&mut s, &k_start, &Transient::QuasiStatic).unwrap();
    let transient = Transient::bdf2(dt);
    let opts = SolveOptions {
        tolerance: 1e-13,
        transient,
        ..SolveOptions::default()
    };
    let (mut a_sin, mut a_cos, mut mean) = (0.0, 0.0, 0.0);
    for n in 1..=periods * steps {
        let t = n as f64 * dt;
        let mut k = kin(ey0 + amp * (whirl * t).sin());
        k.rate = PoseRate {
            vy: amp * whirl * (whirl * t).cos(),
            ..PoseRate::default()
        };
        let out = j.solve(&mut s, &mut ws, &k, &opts).unwrap();
        j.accept(&mut s, &k, &transient).unwrap();
        if n > (periods - 1) * steps {
            a_sin += out.force[1] * (whirl * t).sin();
            a_cos += out.force[1] * (whirl * t).cos();
            mean += out.force[1];
        }
    }
    let _ = mean;
    let norm = 2.0 / steps as f64;
    // F_Y = F₀ − K a sin − ωC a cos (Z = K + iωC acting on q̂ = −i a).
    let k = -a_sin * norm / amp;
    let c = -a_cos * norm / (amp * whirl);
    (k, c)
}

/// Agreement of the frequency-domain coefficients with the time-domain film: the history
/// transient is the second-order backward difference, whose relative phase error is
/// `(ωΔt)²/3` = 8e-5 at 400 steps per period (backward Euler's first-order π/400, 0.8 %,
/// needed 2 %); 1e-3 leaves room for the orbit's finite amplitude.
const RTOL_DYNAMIC: f64 = 1e-3;

#[test]
fn dynamic_coefficients_match_the_time_domain_film_with_history() {
    let j = film();
    let ey0 = -0.4 * PLAIN_CLEARANCE;
    let k0 = kin(ey0);
    let mut s = Box::new(FilmState::new(AMBIENT));
    let mut ws = Box::new(Workspace::new());
    let opts = SolveOptions::default();
    j.solve(&mut s, &mut ws, &k0, &opts).unwrap();
    let qs = j.coefficients(&s, &mut ws, &k0, &opts).unwrap();
    for ratio in [0.5, 1.0] {
        let whirl = ratio * OMEGA;
        let dynm = j
            .dynamic_coefficients(&s, &mut ws, &k0, &opts, whirl)
            .unwrap();
        let (kt, ct) = time_domain(ey0, whirl, 3, 400);
        let z = |k: f64, c: f64| (k * k + (whirl * c).powi(2)).sqrt();
        let scale = z(kt, ct);
        let err_dyn = z(dynm.stiffness[1][1] - kt, dynm.damping[1][1] - ct) / scale;
        let err_qs = z(qs.stiffness[1][1] - kt, qs.damping[1][1] - ct) / scale;
        println!(
            "whirl {ratio} x spin: time domain K_yy {kt:.5e} N/m, C_yy {ct:.5e} N s/m; \
             dynamic {:.5e}, {:.5e} (impedance error {err_dyn:.2e}); quasi-static {:.5e}, \
             {:.5e} (error {err_qs:.2e})",
            dynm.stiffness[1][1], dynm.damping[1][1], qs.stiffness[1][1], qs.damping[1][1]
        );
        assert!(err_dyn < RTOL_DYNAMIC, "dynamic {err_dyn:e}");
        assert!(err_dyn < 0.5 * err_qs, "the storage term must matter here");
    }
}

/// At vanishing frequency the dynamic stiffness is the quasi-static one. The damping is not:
/// the storage `h ∂F/∂t` is, like the squeeze term, proportional to the frequency, so the
/// mass-conserving film has damping of its own that the quasi-static `F ∂h/∂t` leaves out
/// (printed). Models without storage return the quasi-static coefficients at any frequency.
#[test]
fn dynamic_coefficients_reduce_to_the_quasi_static_ones() {
    let j = film();
    let k0 = kin(-0.4 * PLAIN_CLEARANCE);
    let mut s = Box::new(FilmState::new(AMBIENT));
    let mut ws = Box::new(Workspace::new());
    let opts = SolveOptions::default();
    j.solve(&mut s, &mut ws, &k0, &opts).unwrap();
    let qs = j.coefficients(&s, &mut ws, &k0, &opts).unwrap();
    let slow = j
        .dynamic_coefficients(&s, &mut ws, &k0, &opts, 1e-6 * OMEGA)
        .unwrap();
    let scale = qs.stiffness[1][1].abs();
    for a in 0..2 {
        for b in 0..2 {
            assert!((slow.stiffness[a][b] - qs.stiffness[a][b]).abs() < 1e-7 * scale);
        }
    }
    println!(
        "omega -> 0: damping of the mass-conserving film {:?} N s/m vs quasi-static {:?}",
        [
            slow.damping[0][0],
            slow.damping[0][1],
            slow.damping[1][0],
            slow.damping[1][1]
        ],
        [
            qs.damping[0][0],
            qs.damping[0][1],
            qs.damping[1][0],
            qs.damping[1][1]
        ]
    );
    let hs = fixtures::plain_journal::<f64, _, NX, NY>(HalfSommerfeld).unwrap();
    let mut s = Box::new(FilmState::new(AMBIENT));
    hs.solve(&mut s, &mut ws, &k0, &opts).unwrap();
    let a = hs.coefficients(&s, &mut ws, &k0, &opts).unwrap();
    let b = hs
        .dynamic_coefficients(&s, &mut ws, &k0, &opts, OMEGA)
        .unwrap();
    assert_eq!(a, b);
}
