//! Properties of the film solver at random kinematic states (proptest): where
//! film_properties.rs checks fixed poses, these draw eccentricity, tilt, squeeze and tilt
//! rates and speed at random (`kinematics()`).
//!
//! Each property compares two solves, or the flows of one solve, so a failure is a finding
//! about the discrete film, not about the test: proptest then shrinks it to a small case and
//! prints the inputs, and keeps its seed in `tests/proptest-regressions/random_poses.txt`,
//! which is re-run first on every run (the case recorded there is the cold-start
//! non-convergence described at `solve_by_continuation`). Few cases, about a second in all;
//! run more with `PROPTEST_CASES=3000 cargo test --test kernel random_poses`.

use core::f64::consts::{FRAC_PI_2, TAU};
use proptest::prelude::*;
use whirl_kernel::fixtures::{self, AMBIENT, PLAIN_CLEARANCE, PLAIN_RADIUS, PLAIN_WIDTH};
use whirl_kernel::{
    AxialGroove, Boundary, Cavitation, Edges, ElrodAdams, FilmOutput, FilmState, Grid, Grooved,
    HalfSommerfeld, Journal, Kinematics, PlainBore, Pose, PoseRate, SolveError, SolveOptions,
    SwiftStieber, Workspace,
};

/// Circumferential cells: even, so that a point reflection (rotation by π) maps cell `i` onto
/// cell `i + NX/2` (cell centres at `(i + ½)·2π/NX`).
const NX: usize = 32;
const NY: usize = 9;

/// Random kinematic state of the plain test journal: eccentricity up to 0.7 c at any angle, a
/// tilt that keeps the edges at least 0.15 c from contact, squeeze velocities up to
/// 0.5 c·ω and tilt rates of the same order, 1000 to 20000 rpm.
fn kinematics() -> impl Strategy<Value = Kinematics<f64>> {
    (
        0.0..0.7f64,
        0.0..TAU,
        0.0..0.15f64,
        0.0..TAU,
        (-0.5..0.5f64, -0.5..0.5f64),
        (-0.5..0.5f64, -0.5..0.5f64),
        1000.0..20000.0f64,
    )
        .prop_map(|(eps, a, tilt, b, (vx, vy), (wx, wy), rpm)| {
            let c = PLAIN_CLEARANCE;
            let omega = rpm / 60.0 * TAU;
            // Edge displacement = tilt · B/2; 0.15 c at most.
            let g = tilt * c / (0.5 * PLAIN_WIDTH);
            Kinematics {
                pose: Pose {
                    ex: eps * c * a.cos(),
                    ey: eps * c * a.sin(),
                    gx: g * b.cos(),
                    gy: g * b.sin(),
                },
                rate: PoseRate {
                    vx: vx * c * omega,
                    vy: vy * c * omega,
                    wx: wx * g * omega,
                    wy: wy * g * omega,
                },
                omega_journal: omega,
                omega_bushing: 0.0,
                temperature: fixtures::TEMPERATURE,
            }
        })
}

/// The kinematic state rotated by π about the bearing axis: every displacement, tilt and
/// their rates change sign, the speeds stay.
fn reflected(k: &Kinematics<f64>) -> Kinematics<f64> {
    let (p, r) = (k.pose, k.rate);
    Kinematics {
        pose: Pose {
            ex: -p.ex,
            ey: -p.ey,
            gx: -p.gx,
            gy: -p.gy,
        },
        rate: PoseRate {
            vx: -r.vx,
            vy: -r.vy,
            wx: -r.wx,
            wy: -r.wy,
        },
        ..*k
    }
}

fn solve<C: Cavitation<f64>>(j: &Journal<f64, C, NX, NY>, k: &Kinematics<f64>) -> FilmOutput<f64> {
    let mut s = Box::new(FilmState::new(AMBIENT));
    let mut ws = Box::new(Workspace::new());
    j.solve(&mut s, &mut ws, k, &SolveOptions::default())
        .unwrap()
}

/// Point reflection of a plain bore with ambient edges: node `i` of one solve sees the gap of
/// node `i + NX/2` of the other up to the rounding of cos/sin, and both cold solves take the
/// same Newton path, so force and moment change sign to round-off times a modest condition
/// factor: the bound of the grid rotations in film_properties.rs (`RTOL_GRID_ROTATION`).
/// Relative to the load of the state, `|F|` or `|M|/(B/2)` whichever is larger (moment in
/// the same units times B/2), so that a nearly aligned journal's small moment is compared
/// with the film's load rather than with itself.
const RTOL_REFLECTION: f64 = 1e-12;

fn norm(v: [f64; 2]) -> f64 {
    v[0].hypot(v[1])
}

fn check_reflection<C: Cavitation<f64>>(cav: C, k: &Kinematics<f64>) -> Result<(), TestCaseError> {
    let j = fixtures::plain_journal::<f64, _, NX, NY>(cav).unwrap();
    let (a, b) = (solve(&j, k), solve(&j, &reflected(k)));
    let arm = 0.5 * PLAIN_WIDTH;
    let load = norm(a.force).max(norm(a.moment) / arm);
    let ef = norm([a.force[0] + b.force[0], a.force[1] + b.force[1]]) / load;
    let em = norm([a.moment[0] + b.moment[0], a.moment[1] + b.moment[1]]) / (load * arm);
    prop_assert!(
        ef < RTOL_REFLECTION,
        "force {:?} vs {:?}: {ef:e}",
        a.force,
        b.force
    );
    prop_assert!(
        em < RTOL_REFLECTION,
        "moment {:?} vs {:?}: {em:e}",
        a.moment,
        b.moment
    );
    // Scalars of the film do not change under the reflection: the power loss relative to
    // itself, the side flow (zero without squeeze and cavitation) to the Couette throughput.
    let ep = (a.power_loss - b.power_loss).abs() / a.power_loss.abs();
    let es = (a.side_flow - b.side_flow).abs() / couette(k);
    prop_assert!(
        ep < RTOL_REFLECTION,
        "power loss {} vs {}: {ep:e}",
        a.power_loss,
        b.power_loss
    );
    prop_assert!(
        es < RTOL_REFLECTION,
        "side flow {} vs {}: {es:e}",
        a.side_flow,
        b.side_flow
    );
    Ok(())
}

/// Couette throughput of the plain test journal, (u_S + u_H)/2·c·B, m³/s: the flow scale of
/// the kernel's `mass_balance_error`.
fn couette(k: &Kinematics<f64>) -> f64 {
    0.5 * (k.omega_journal + k.omega_bushing) * PLAIN_RADIUS * PLAIN_CLEARANCE * PLAIN_WIDTH
}

/// The grooved journal of film_properties.rs with cavitation model `cav`: supply groove at
/// the top (θ = 90°), 2 bar, free-draining edges.
fn grooved<C: Cavitation<f64>>(cav: C) -> Journal<f64, C, NX, NY> {
    let g = [AxialGroove {
        centre: FRAC_PI_2,
        span: 0.3,
        length: 0.6 * PLAIN_WIDTH,
        depth: 2e-4,
    }];
    let gap = Grooved {
        bore: PlainBore::new(PLAIN_CLEARANCE).unwrap(),
        grooves: &g,
    };
    let b = Boundary {
        ambient_pressure: AMBIENT,
        supply_pressure: 2e5,
        edges: Edges::FreeDraining,
    };
    Journal::new(
        Grid::new(PLAIN_RADIUS, PLAIN_WIDTH).unwrap(),
        &gap,
        cav,
        fixtures::oil(),
        b,
    )
    .unwrap()
}

/// Solves the film at `k` from a cold start and, if Newton does not converge from there
/// (`NotConverged`), as the kernel's error documents: from a better start, here by
/// continuation in the squeeze and tilt rates (0, ¼, ½, ¾ of them, then all, each solve
/// warm-started from the last). Quasi-static solves keep no history, so the converged film is
/// the same whichever start reached it. (Found by this test: the grooved film does not converge
/// from cold within 50 iterations at, e.g., ε 0.39 with a squeeze velocity of 0.5 c·ω.)
fn solve_by_continuation<C: Cavitation<f64>>(
    j: &Journal<f64, C, NX, NY>,
    k: &Kinematics<f64>,
) -> Result<FilmOutput<f64>, SolveError> {
    let opts = SolveOptions::default();
    let mut ws = Box::new(Workspace::new());
    let cold = j.solve(&mut Box::new(FilmState::new(AMBIENT)), &mut ws, k, &opts);
    if !matches!(cold, Err(SolveError::NotConverged { .. })) {
        return cold;
    }
    let mut s = Box::new(FilmState::new(AMBIENT));
    for step in 0..4 {
        let f = f64::from(step) / 4.0;
        let r = k.rate;
        let partial = Kinematics {
            rate: PoseRate {
                vx: f * r.vx,
                vy: f * r.vy,
                wx: f * r.wx,
                wy: f * r.wy,
            },
            ..*k
        };
        j.solve(&mut s, &mut ws, &partial, &opts)?;
    }
    j.solve(&mut s, &mut ws, k, &opts)
}

/// Oil balance of one converged solve, supply = side flow + storage, relative to the largest
/// flow and the Couette throughput: the Newton tolerance (1e-10 of the flux scale) summed over
/// the rows; the kernel's unit test of this film holds 1e-9 at fixed poses, the channel-fed
/// film of film_channels.rs 1e-8. Independent of `mass_balance_error`: summed here from the
/// reported flows.
const RTOL_OIL_BALANCE: f64 = 1e-8;
/// An edge node may end on the free-draining switch (counted in `SolveInfo::unsettled_edges`;
/// the kernel's unit test checks the count against the field): where the neighbour sits at
/// ambient pressure, along the stretches where the cavitation zone meets an edge. Measured
/// up to 10 of the 64 edge nodes over 300 random states; a quarter of them would be an edge
/// left undecided wholesale.
const MAX_UNSETTLED_EDGES: u16 = 16;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn point_reflection_of_the_state_negates_force_and_moment(k in kinematics(), model in 0..4u8) {
        match model {
            0 => check_reflection(HalfSommerfeld, &k)?,
            1 => check_reflection(SwiftStieber { p_cav: AMBIENT }, &k)?,
            2 => check_reflection(fixtures::two_phase::<f64>(), &k)?,
            // JFO below ambient: the flooded edges feed the cavity (at p_cav = p_amb nothing
            // would, and the plain journal's steady film is starved).
            _ => check_reflection(ElrodAdams::new(0.3 * AMBIENT).unwrap(), &k)?,
        }
    }

    #[test]
    fn oil_balance_of_a_grooved_two_phase_film_closes(k in kinematics()) {
        let o = solve_by_continuation(&grooved(fixtures::two_phase::<f64>()), &k).unwrap();
        check_oil_balance(&o, &k)?;
        // The two-phase film never empties: positive minima, edges included.
        prop_assert!(o.fraction_min > 0.0, "{}", o.fraction_min);
    }

    #[test]
    fn oil_balance_of_a_grooved_jfo_film_closes(k in kinematics()) {
        let o = solve_by_continuation(&grooved(ElrodAdams::new(AMBIENT).unwrap()), &k).unwrap();
        check_oil_balance(&o, &k)?;
        prop_assert_eq!(o.cavitation_source, 0.0, "JFO conserves mass");
    }
}

/// The oil balance of the solved film `o` at `k` within [`RTOL_OIL_BALANCE`], lubricant
/// fractions in [0, 1] (the two-phase film stays above 0, a JFO cavity may empty), and at most
/// [`MAX_UNSETTLED_EDGES`] edges on the free-draining switch.
fn check_oil_balance(o: &FilmOutput<f64>, k: &Kinematics<f64>) -> Result<(), TestCaseError> {
    let supply = o.supply_flow + o.channel_flow + o.cavitation_source;
    let out = o.side_flow + o.storage_flow;
    let scale = supply.abs().max(out.abs()).max(couette(k));
    let err = (supply - out).abs() / scale;
    prop_assert!(
        err < RTOL_OIL_BALANCE,
        "supply {supply:e}, out {out:e}: {err:e}"
    );
    prop_assert!(
        o.mass_balance_error < RTOL_OIL_BALANCE,
        "{:e}",
        o.mass_balance_error
    );
    prop_assert!(
        o.fraction_min_interior >= 0.0 && o.fraction_min_interior <= 1.0,
        "{}",
        o.fraction_min_interior
    );
    // The whole film's minimum includes the edges (drained ones whose extrapolation dips
    // below the floor are ghosts and do not count): never above the interior's.
    prop_assert!(o.fraction_min >= 0.0 && o.fraction_min <= o.fraction_min_interior);
    prop_assert!(
        o.info.unsettled_edges <= MAX_UNSETTLED_EDGES,
        "{} unsettled edges",
        o.info.unsettled_edges
    );
    Ok(())
}
