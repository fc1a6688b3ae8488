//! The films' thermal figures: the viscous dissipation against independent measures of the
//! same power (a squeeze-film damper's damping, a journal's friction torque), the gross flows
//! of the grooves and edges against the net flows, the lumped energy balance and the thermal
//! clearance against hand calculations.
//!
//! Every tolerance is a named constant with the reason for its size; the measured values are
//! printed (`cargo test --test kernel thermal -- --nocapture`).

use core::f64::consts::TAU;
use whirl_kernel::fixtures::{self, PLAIN_CLEARANCE};
use whirl_kernel::{
    Boundary, Cavitation, Edges, FilmOutput, FilmState, Journal, Kinematics, Pose, PoseRate,
    SolveOptions, Workspace,
};

/// Film temperature, K.
const T_FILM: f64 = fixtures::TEMPERATURE;

fn solve<C: Cavitation<f64>, const NX: usize, const NY: usize>(
    film: &Journal<f64, C, NX, NY>,
    kin: &Kinematics<f64>,
) -> FilmOutput<f64> {
    let mut st: Box<FilmState<f64, NX, NY>> =
        Box::new(FilmState::new(film.boundary.ambient_pressure));
    let mut ws: Box<Workspace<f64, NX, NY>> = Box::new(Workspace::new());
    film.solve(&mut st, &mut ws, kin, &SolveOptions::default())
        .unwrap()
}

fn pose(ex: f64, ey: f64) -> Pose<f64> {
    Pose {
        ex,
        ey,
        gx: 0.0,
        gy: 0.0,
    }
}

/// Ambient pressure of the squeeze-film cases, Pa: high enough that the film stays above
/// the two-phase model's saturation pressure all round the orbit (a full film, whose
/// dissipation the linear damping predicts).
const SQUEEZE_AMBIENT: f64 = 1.0e6;
/// Orbit radius of the squeeze-film case as a share of the clearance: small enough that the
/// nonlinearity of the damping, `C(ε)/C(0) − 1 = 1.5 ε² + …` for the short damper
/// (6e-4 here), stays well inside the tolerance.
const SQUEEZE_ORBIT: f64 = 0.02;
/// Whirl speed of the orbit, rad/s.
const SQUEEZE_WHIRL: f64 = TAU * 100.0;
/// A squeeze-film damper on a circular orbit dissipates `c w² e²` (its damping `c` at the
/// centre, the orbit speed `w e`): the acceptance bound, 1 %.
const SQUEEZE_DISSIPATION_RTOL: f64 = 0.01;
/// The discrete dissipation is the work of the film's force on the moving journal: the
/// Poiseuille faces' `Σ g Δp²` equals `Σ p (−A ḣ)` over the volumes (summation by parts
/// of the flux balance), the force's node sum, up to the integrals' end corrections (the
/// force's Euler-Maclaurin terms, a few 1e-3 at 32 × 8) and round-off.
const SQUEEZE_WORK_RTOL: f64 = 1e-2;

/// A squeeze film (no spin) on a small circular orbit about the centre dissipates what its
/// damping predicts, and its friction power is zero: the dissipation, not the friction
/// power, is what heats a squeeze film.
#[test]
fn squeeze_film_on_a_circular_orbit_dissipates_its_damping_power() {
    const NX: usize = 64;
    const NY: usize = 16;
    let mut film: Journal<f64, _, NX, NY> =
        fixtures::plain_journal(fixtures::two_phase::<f64>()).unwrap();
    film.boundary = Boundary {
        ambient_pressure: SQUEEZE_AMBIENT,
        supply_pressure: SQUEEZE_AMBIENT,
        edges: Edges::Ambient,
    };
    let centre = Kinematics::steady(pose(0.0, 0.0), 0.0, T_FILM);
    let mut st: Box<FilmState<f64, NX, NY>> = Box::new(FilmState::new(SQUEEZE_AMBIENT));
    let mut ws: Box<Workspace<f64, NX, NY>> = Box::new(Workspace::new());
    let opts = SolveOptions::default();
    film.solve(&mut st, &mut ws, &centre, &opts).unwrap();
    let c = film.coefficients(&st, &mut ws, &centre, &opts).unwrap();
    let damping = c.damping[1][1];
    let e = SQUEEZE_ORBIT * PLAIN_CLEARANCE;
    let v = SQUEEZE_WHIRL * e;
    let orbit = Kinematics {
        rate: PoseRate {
            vx: 0.0,
            vy: v,
            wx: 0.0,
            wy: 0.0,
        },
        ..Kinematics::steady(pose(e, 0.0), 0.0, T_FILM)
    };
    let out = solve(&film, &orbit);
    let predicted = damping * v * v;
    let work = -(out.force[0] * 0.0 + out.force[1] * v);
    println!(
        "squeeze: C_yy {damping:.6e} N s/m, c w^2 e^2 {predicted:.6e} W, dissipation {:.6e} W, \
         work of the force {work:.6e} W, friction power {:.3e} W, min fraction {:.6}",
        out.dissipation, out.power_loss, out.fraction_min
    );
    assert!(out.fraction_min > 1.0 - 1e-12, "the film must stay full");
    assert_eq!(out.power_loss, 0.0);
    assert!((out.dissipation - predicted).abs() <= SQUEEZE_DISSIPATION_RTOL * predicted);
    assert!((out.dissipation - work).abs() <= SQUEEZE_WORK_RTOL * work);
}

/// Steady journal: the dissipation against the friction power at three grids.
fn journal_dissipation<const NX: usize, const NY: usize>() -> (f64, f64) {
    let film: Journal<f64, _, NX, NY> =
        fixtures::plain_journal(fixtures::two_phase::<f64>()).unwrap();
    let omega = TAU * 100.0;
    let out = solve(
        &film,
        &Kinematics::steady(pose(0.0, -0.6 * PLAIN_CLEARANCE), omega, T_FILM),
    );
    println!(
        "journal {NX}x{NY}: dissipation {:.6e} W, friction power {:.6e} W, rel diff {:.3e}, fmin {:.3}",
        out.dissipation,
        out.power_loss,
        (out.dissipation - out.power_loss) / out.power_loss,
        out.fraction_min
    );
    (out.dissipation, out.power_loss)
}

/// A steady journal's dissipation and its friction power differ by the discretisation
/// (the torque's pressure term and the faces' Poiseuille sum are different quadratures of
/// the same work; the edges are at ambient pressure, so no pressure work leaves): measured
/// 8.8e-4, 5.9e-4, 4.2e-4 at 32 × 8, 64 × 16, 128 × 32 (the cavitation boundary's
/// first-order error). The bound at the finest grid.
const JOURNAL_DISSIPATION_RTOL: f64 = 1e-3;

/// The dissipation of a spinning journal (its Couette and Poiseuille flows' work) converges
/// to its friction power (the torque times the speed): two integrals of one power.
#[test]
fn journal_dissipation_converges_to_its_friction_power() {
    let a = journal_dissipation::<32, 8>();
    let b = journal_dissipation::<64, 16>();
    let c = journal_dissipation::<128, 32>();
    let rel = |x: (f64, f64)| ((x.0 - x.1) / x.1).abs();
    assert!(rel(c) < rel(b) && rel(b) < rel(a));
    assert!(rel(c) < JOURNAL_DISSIPATION_RTOL);
}

/// Closure of the gross flows on the net flows: to the Newton tolerance of the solve (1e-10
/// of the largest flux term) summed over the groove's and edges' nodes.
const GROSS_FLOW_RTOL: f64 = 1e-7;

/// The gross exchange of the grooves with the lands nets to the grooves' supply, the gross
/// edge flows to the side flow; the Couette flow carries oil into every groove (a positive
/// return), the seed's inner film spinning at 0.5 of its clearance.
#[test]
fn gross_groove_and_edge_flows_net_to_the_supply_and_side_flows() {
    const NX: usize = 80;
    const NY: usize = 13;
    let film: Journal<f64, _, NX, NY> =
        fixtures::seed_inner_film(fixtures::two_phase::<f64>()).unwrap();
    let kin = Kinematics::steady(pose(0.0, -0.5 * 20e-6), TAU * 1000.0, T_FILM);
    let out = solve(&film, &kin);
    println!(
        "inner film: supply {:.6e}, feed {:.6e}, return {:.6e}, side {:.6e}, edge out {:.6e},          in {:.6e} m^3/s; dissipation {:.4e} W, friction {:.4e} W",
        out.supply_flow,
        out.groove_feed,
        out.groove_return,
        out.side_flow,
        out.edge_outflow,
        out.edge_inflow,
        out.dissipation,
        out.power_loss
    );
    assert!(out.groove_return > 0.0 && out.groove_feed > out.groove_return);
    let net = out.groove_feed - out.groove_return;
    assert!((net - out.supply_flow).abs() <= GROSS_FLOW_RTOL * out.groove_feed);
    let side = out.edge_outflow - out.edge_inflow;
    assert!((side - out.side_flow).abs() <= GROSS_FLOW_RTOL * out.edge_outflow);
}

/// Round-off of a clearance built into the bore against the same clearance reached by a
/// change (the node clearances differ by an ulp or two), relative to the force.
const CLEARANCE_CHANGE_RTOL: f64 = 1e-9;

/// A uniform clearance change is the bore built with the changed clearance: the same
/// film force at the same pose, and the history carried across keeps each node's
/// lubricant fraction.
#[test]
fn a_clearance_change_is_the_bore_built_with_that_clearance() {
    const NX: usize = 32;
    const NY: usize = 8;
    let dc = 4e-6;
    let mut changed: Journal<f64, _, NX, NY> =
        fixtures::plain_journal(fixtures::two_phase::<f64>()).unwrap();
    let built: Journal<f64, _, NX, NY> = fixtures::plain_journal_with(
        fixtures::PLAIN_RADIUS,
        fixtures::PLAIN_WIDTH,
        PLAIN_CLEARANCE + dc,
        fixtures::two_phase::<f64>(),
    )
    .unwrap();
    let kin = Kinematics::steady(pose(0.0, -30e-6), TAU * 50.0, T_FILM);
    // A history stored before the change, at the old clearance.
    let mut st: Box<FilmState<f64, NX, NY>> = Box::new(FilmState::new(fixtures::AMBIENT));
    let mut ws: Box<Workspace<f64, NX, NY>> = Box::new(Workspace::new());
    changed
        .solve(&mut st, &mut ws, &kin, &SolveOptions::default())
        .unwrap();
    changed
        .accept(&mut st, &kin, &whirl_kernel::Transient::QuasiStatic)
        .unwrap();
    let before = changed.fraction_field(&st, T_FILM);
    let content_before = st.volume_prev;
    changed.set_clearance_change(dc).unwrap();
    assert_eq!(changed.clearance_change(), dc);
    assert!((changed.mean_clearance() - built.mean_clearance()).abs() < 1e-18);
    let a = solve(&changed, &kin);
    let b = solve(&built, &kin);
    let rel = ((a.force[0] - b.force[0]).powi(2) + (a.force[1] - b.force[1]).powi(2)).sqrt()
        / (b.force[0].powi(2) + b.force[1].powi(2)).sqrt();
    println!(
        "clearance change: force {:?} vs built {:?} N, rel {rel:.2e}",
        a.force, b.force
    );
    assert!(rel < CLEARANCE_CHANGE_RTOL);
    // The carried history: contents scaled by h_new/h_old at the stored pose.
    changed.carry_history(&mut st, 0.0);
    let h = |c: f64, i: usize| {
        let th = (i as f64 + 0.5) * TAU / NX as f64;
        c + 30e-6 * th.sin()
    };
    for i in 0..NX {
        for j in 0..NY {
            let k = h(PLAIN_CLEARANCE + dc, i) / h(PLAIN_CLEARANCE, i);
            assert!(
                (st.volume_prev[i][j] - k * content_before[i][j]).abs()
                    < 1e-12 * k * content_before[i][j]
            );
            // The fraction F = V/h of each node is what it was.
            let f = st.volume_prev[i][j] / h(PLAIN_CLEARANCE + dc, i);
            assert!(
                (f - before[i][j]).abs() < 1e-9,
                "{i} {j}: {f} vs {}",
                before[i][j]
            );
        }
    }
    // A change that closes the bore is refused, and leaves the film as it was.
    assert!(changed.set_clearance_change(-PLAIN_CLEARANCE).is_err());
    assert_eq!(changed.clearance_change(), dc);
    assert!(changed.set_clearance_change(f64::NAN).is_err());
}
