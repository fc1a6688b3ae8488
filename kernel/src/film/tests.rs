//! Unit tests of the film solver: closed forms, conservation and symmetry.

use super::Edges;
use super::*;
use crate::cavitation::{HalfSommerfeld, SwiftStieber};
use crate::fixtures::{
    self, AMBIENT, OIL_VISCOSITY, PLAIN_CLEARANCE, PLAIN_RADIUS, PLAIN_WIDTH, TEMPERATURE,
};
use crate::gap::{PlainBore, Pose, PoseRate};
use std::boxed::Box;

const OMEGA: f64 = 6000.0 / 60.0 * core::f64::consts::TAU;

fn kin(ex: f64, ey: f64) -> Kinematics<f64> {
    Kinematics::steady(
        Pose {
            ex,
            ey,
            gx: 0.0,
            gy: 0.0,
        },
        OMEGA,
        TEMPERATURE,
    )
}

fn boxed<const NX: usize, const NY: usize>()
-> (Box<FilmState<f64, NX, NY>>, Box<Workspace<f64, NX, NY>>) {
    (
        Box::new(FilmState::new(AMBIENT)),
        Box::new(Workspace::new()),
    )
}

/// Petroff: a centred journal carries no load and brakes with T = 2π η ω R³ B / c.
/// Relative tolerance: the discrete sum of a constant shear is exact up to rounding.
#[test]
fn centred_journal_has_zero_force_and_petroff_torque() {
    const RTOL_PETROFF: f64 = 1e-9;
    let j = fixtures::plain_journal::<f64, _, 32, 8>(HalfSommerfeld).unwrap();
    let (mut s, mut w) = boxed::<32, 8>();
    let out = j
        .solve(&mut s, &mut w, &kin(0.0, 0.0), &SolveOptions::default())
        .unwrap();
    assert!(
        out.force[0].abs() < 1e-9 && out.force[1].abs() < 1e-9,
        "{:?}",
        out.force
    );
    let petroff =
        core::f64::consts::TAU * OIL_VISCOSITY * OMEGA * PLAIN_RADIUS.powi(3) * PLAIN_WIDTH
            / PLAIN_CLEARANCE;
    assert!(
        (-out.torque_journal - petroff).abs() / petroff < RTOL_PETROFF,
        "{} vs {petroff}",
        out.torque_journal
    );
    assert!((out.power_loss - petroff * OMEGA).abs() / (petroff * OMEGA) < RTOL_PETROFF);
}

#[test]
fn all_models_converge_and_conserve_mass() {
    let opts = SolveOptions::default();
    let k = kin(0.0, -0.6 * PLAIN_CLEARANCE);
    let hs = fixtures::plain_journal::<f64, _, 48, 10>(HalfSommerfeld).unwrap();
    let ss = fixtures::plain_journal::<f64, _, 48, 10>(SwiftStieber { p_cav: AMBIENT }).unwrap();
    let tp = fixtures::plain_journal::<f64, _, 48, 10>(fixtures::two_phase::<f64>()).unwrap();
    let (mut s, mut w) = boxed::<48, 10>();
    let o_hs = hs.solve(&mut s, &mut w, &k, &opts).unwrap();
    s.reset();
    let o_ss = ss.solve(&mut s, &mut w, &k, &opts).unwrap();
    s.reset();
    let o_tp = tp.solve(&mut s, &mut w, &k, &opts).unwrap();
    std::println!("HS {:?}\nSS {:?}\nTP {:?}", o_hs, o_ss, o_tp);
    for o in [&o_hs, &o_ss, &o_tp] {
        // Load carried upwards against a journal pushed down.
        assert!(o.force[1] > 0.0);
        assert!(o.mass_balance_error < 1e-6, "{}", o.mass_balance_error);
    }
    assert!(o_tp.fraction_min < 1.0 && o_tp.fraction_min > 0.0);
    assert_eq!(o_tp.cavitation_source, 0.0);
}

#[test]
fn two_phase_equals_half_sommerfeld_while_full() {
    // Supply and ambient far above saturation keep the film full everywhere: the models
    // must then agree (the forces differ only by the clip of negative gauge pressure, which
    // never happens when p stays above ambient... so compare total absolute pressure fields).
    let high = Boundary {
        ambient_pressure: 5.0e6,
        supply_pressure: 5.0e6,
        edges: Edges::Ambient,
    };
    let mk = |b| {
        Journal::<f64, _, 32, 8>::new(
            Grid::new(PLAIN_RADIUS, PLAIN_WIDTH).unwrap(),
            &PlainBore {
                clearance: PLAIN_CLEARANCE,
            },
            b,
            fixtures::oil(),
            high,
        )
    };
    let tp = mk(fixtures::two_phase::<f64>()).unwrap();
    let k = kin(0.0, -0.2 * PLAIN_CLEARANCE);
    let opts = SolveOptions::default();
    let (mut s1, mut w) = boxed::<32, 8>();
    let o_tp = tp.solve(&mut s1, &mut w, &k, &opts).unwrap();
    let hs = Journal::<f64, _, 32, 8>::new(
        Grid::new(PLAIN_RADIUS, PLAIN_WIDTH).unwrap(),
        &PlainBore {
            clearance: PLAIN_CLEARANCE,
        },
        HalfSommerfeld,
        fixtures::oil(),
        high,
    )
    .unwrap();
    let mut s2 = Box::new(FilmState::new(5.0e6));
    let o_hs = hs.solve(&mut s2, &mut w, &k, &opts).unwrap();
    assert_eq!(o_tp.fraction_min, 1.0);
    let mut worst: f64 = 0.0;
    for i in 0..32 {
        for jj in 0..8 {
            worst = worst.max((s1.pressure[i][jj] - s2.pressure[i][jj]).abs());
        }
    }
    assert!(worst < 1e-6 * o_hs.p_max, "{worst}");
}

/// The analytic Newton Jacobian against central differences of the residual, on a
/// two-phase film with pressures straddling the saturation pressure and drained edges.
#[test]
fn jacobian_matches_finite_differences() {
    // Central differences with a relative step of 1e-7; their round-off grows with the
    // storage term's share of the residual (its weight ~1/Δt: Δt = 2e-4 s keeps it near
    // the 1e4 /s the bound was set with).
    const RTOL_JAC: f64 = 1e-6;
    let j = fixtures::plain_journal::<f64, _, 12, 5>(fixtures::two_phase::<f64>()).unwrap();
    let (mut s, mut ws) = boxed::<12, 5>();
    // The Newton memory alone: the internals under test.
    let w = &mut ws.solver;
    let k = Kinematics {
        rate: PoseRate {
            vx: 1e-3,
            vy: -2e-3,
            wx: 0.0,
            wy: 0.0,
        },
        ..kin(1e-5, -2e-5)
    };
    let (v1, v2) = stored_contents();
    // Two stored steps, the last 1.3e-4 s apart: the second-order weights with ω ≠ 1.
    s.set_history(&v1, k.pose, Some((&v2, 1.3e-4)));
    j.prepare(w, &s, &k, &Transient::bdf2(2e-4)).unwrap();
    for i in 0..12 {
        for jj in 0..5 {
            s.pressure[i][jj] = 2e4 + 1.5e4 * ((i * 7 + jj * 3) % 11) as f64;
        }
    }
    s.pressure[3][1] = 0.7e5; // below ambient: drained edge
    let p0 = s.pressure;
    j.fractions(w, &p0, k.temperature, false);
    j.decide_rows(w, &p0, true);
    j.assemble(w, &p0, true);
    let sys_diag = w.sys.diag;
    let (lo, up) = (w.sys.lower, w.sys.upper);
    let mut worst: f64 = 0.0;
    for ic in 0..12 {
        for jc in 0..5 {
            let h = 1e-7 * p0[ic][jc];
            let mut col = [[0.0; 5]; 12];
            for sign in [1.0, -1.0] {
                let mut p = p0;
                p[ic][jc] += sign * h;
                j.fractions(w, &p, k.temperature, false);
                j.assemble(w, &p, false);
                for i in 0..12 {
                    for jj in 0..5 {
                        col[i][jj] += sign * w.r[i][jj] / (2.0 * h);
                    }
                }
            }
            for i in 0..12 {
                for jj in 0..5 {
                    let an = if i == ic {
                        sys_diag[i][jj][jc]
                    } else if ic == (i + 11) % 12 && jj == jc {
                        lo[i][jj]
                    } else if ic == (i + 1) % 12 && jj == jc {
                        up[i][jj]
                    } else {
                        0.0
                    };
                    let scale = sys_diag[i][jj][jj].abs();
                    worst = worst.max((an - col[i][jj]).abs() / scale);
                }
            }
        }
    }
    assert!(worst < RTOL_JAC, "worst relative Jacobian error {worst:e}");
}

/// Two-phase film with a supply groove and free-draining edges: converges from cold and
/// warm, keeps 0 < F <= 1, is full wherever the pressure is above saturation, closes the mass
/// balance, and the seed-like inner film reaches edge fractions in the range the seed reports
/// for its inner films (F 0.30-0.52; our geometry is only seed-like, hence the wider band).
#[test]
fn two_phase_grooved_film_is_sensible() {
    const MASS_BALANCE_TOL: f64 = 1e-9;
    const SEED_F_MIN_BAND: (f64, f64) = (0.2, 0.7);
    // Newton in the universal variable: a cold solve converges in ~10 iterations.
    const COLD_ITERATIONS: u16 = 12; // measured 9
    let g = [crate::gap::AxialGroove {
        centre: core::f64::consts::FRAC_PI_2,
        span: 0.3,
        length: 0.6 * PLAIN_WIDTH,
        depth: 2e-4,
    }];
    let gap = crate::gap::Grooved {
        bore: PlainBore {
            clearance: PLAIN_CLEARANCE,
        },
        grooves: &g,
    };
    let b = Boundary {
        ambient_pressure: AMBIENT,
        supply_pressure: 2e5,
        edges: Edges::FreeDraining,
    };
    let cav = fixtures::two_phase::<f64>();
    let j = Journal::<f64, _, 48, 10>::new(
        Grid::new(PLAIN_RADIUS, PLAIN_WIDTH).unwrap(),
        &gap,
        cav,
        fixtures::oil(),
        b,
    )
    .unwrap();
    let (mut s, mut w) = boxed::<48, 10>();
    let p_sat = cav.saturation_pressure(TEMPERATURE);
    for (n, eps) in [0.3, 0.5, 0.7, 0.8].into_iter().enumerate() {
        let o = j
            .solve(
                &mut s,
                &mut w,
                &kin(0.0, -eps * PLAIN_CLEARANCE),
                &SolveOptions::default(),
            )
            .unwrap();
        if n > 0 {
            assert!(
                o.info.iterations <= 8,
                "warm start took {} iterations",
                o.info.iterations
            );
        }
        assert!(o.fraction_min_interior > 0.0 && o.fraction_min_interior < 1.0);
        // The whole-film minimum includes the edges (drained ones whose extrapolation dips
        // below zero are ghosts and do not count).
        assert!(o.fraction_min > 0.0 && o.fraction_min <= o.fraction_min_interior);
        assert_eq!(o.info.unsettled_edges, 0);
        assert!(
            o.mass_balance_error < MASS_BALANCE_TOL,
            "{}",
            o.mass_balance_error
        );
        assert!(o.supply_flow > 0.0 && o.side_flow > 0.0);
        let f = j.fraction_field(&s, TEMPERATURE);
        for i in 0..48 {
            for jj in 1..9 {
                assert!(f[i][jj] > 0.0 && f[i][jj] <= 1.0);
                if s.pressure[i][jj] >= p_sat {
                    assert_eq!(f[i][jj], 1.0);
                }
            }
        }
    }
    let js = fixtures::seed_inner_film::<f64, _, 48, 10>(cav).unwrap();
    s.reset();
    let mut k = kin(0.0, -10e-6);
    k.omega_journal = core::f64::consts::TAU * 1500.0;
    let o = js
        .solve(&mut s, &mut w, &k, &SolveOptions::default())
        .unwrap();
    std::println!(
        "seed inner film cold solve: {} iterations",
        o.info.iterations
    );
    assert!(
        o.info.iterations <= COLD_ITERATIONS,
        "cold start took {}",
        o.info.iterations
    );
    assert!(
        o.fraction_min_interior > SEED_F_MIN_BAND.0 && o.fraction_min_interior < SEED_F_MIN_BAND.1,
        "{}",
        o.fraction_min_interior
    );
    assert!(o.info.draining_edges > 0);
}

/// At a fine host grid the workspace is megabytes (7.2 MiB at 160 × 41 in f64): boxing it
/// must not pass through the stack, and no call may keep grid-sized scratch there. A thread
/// with a 1 MiB stack (half the default of test threads) builds, solves and linearises it.
#[test]
fn fine_grid_runs_on_a_small_stack() {
    std::thread::Builder::new()
        .stack_size(1 << 20)
        .spawn(|| {
            let j =
                fixtures::plain_journal::<f64, _, 160, 41>(fixtures::two_phase::<f64>()).unwrap();
            let (mut s, mut w) = boxed::<160, 41>();
            let k = kin(0.3 * PLAIN_CLEARANCE, -0.4 * PLAIN_CLEARANCE);
            let opts = SolveOptions::default();
            j.solve(&mut s, &mut w, &k, &opts).unwrap();
            j.coefficients(&s, &mut w, &k, &opts).unwrap();
            j.dynamic_coefficients(&s, &mut w, &k, &opts, OMEGA)
                .unwrap();
            j.equilibrium(&mut s, &mut w, [0.0, -100.0], &k, &opts)
                .unwrap();
        })
        .unwrap()
        .join()
        .unwrap();
}

/// Edge nodes the solver reports settled agree with the converged field, and the ones it does
/// not are counted: independently of the solver's row bookkeeping, a drained edge (pressure
/// off ambient) must have its interior neighbour below ambient, a held edge (at ambient) at
/// or above it. Warm jumps between distant poses with tight iteration budgets freeze the
/// edge switch early (after half the budget), which is where a silent freeze used to hide.
#[test]
fn edge_conditions_are_rechecked_at_convergence() {
    let g = [crate::gap::AxialGroove {
        centre: core::f64::consts::FRAC_PI_2,
        span: 0.3,
        length: 0.6 * PLAIN_WIDTH,
        depth: 2e-4,
    }];
    let gap = crate::gap::Grooved {
        bore: PlainBore {
            clearance: PLAIN_CLEARANCE,
        },
        grooves: &g,
    };
    let b = Boundary {
        ambient_pressure: AMBIENT,
        supply_pressure: 2e5,
        edges: Edges::FreeDraining,
    };
    let j = Journal::<f64, _, 48, 10>::new(
        Grid::new(PLAIN_RADIUS, PLAIN_WIDTH).unwrap(),
        &gap,
        fixtures::two_phase::<f64>(),
        fixtures::oil(),
        b,
    )
    .unwrap();
    let (mut s, mut w) = boxed::<48, 10>();
    let mut converged = 0;
    let mut drained_seen = 0;
    for budget in [4u16, 6, 8, 12, 50] {
        for (a, bb) in [(0.1, 0.8), (0.8, 0.1), (0.3, 0.75), (0.75, 0.3)] {
            let opts = SolveOptions {
                max_iterations: budget,
                ..SolveOptions::default()
            };
            s.reset();
            j.solve(
                &mut s,
                &mut w,
                &kin(0.0, -a * PLAIN_CLEARANCE),
                &SolveOptions::default(),
            )
            .unwrap();
            let k = kin(0.3 * bb * PLAIN_CLEARANCE, -bb * PLAIN_CLEARANCE);
            let Ok(o) = j.solve(&mut s, &mut w, &k, &opts) else {
                std::println!("budget {budget}, {a} -> {bb}: not converged");
                continue;
            };
            std::println!(
                "budget {budget}, {a} -> {bb}: {} iterations, {} drained, {} unsettled",
                o.info.iterations,
                o.info.draining_edges,
                o.info.unsettled_edges
            );
            converged += 1;
            let p = &s.pressure;
            let mut disagree = 0u16;
            for i in 0..48 {
                for (e, n) in [(0, 1), (9, 8)] {
                    let drained = p[i][e] != AMBIENT;
                    drained_seen += drained as usize;
                    if drained != (p[i][n] < AMBIENT) {
                        disagree += 1;
                    }
                }
            }
            assert_eq!(
                o.info.unsettled_edges, disagree,
                "budget {budget}, {a} -> {bb}: reported vs counted unsettled edges"
            );
            if budget == 50 {
                assert_eq!(disagree, 0, "a full budget settles the edges ({a} -> {bb})");
            }
        }
    }
    assert!(
        converged >= 6 && drained_seen > 0,
        "precondition: {converged} solves"
    );
}

/// The analytic Newton Jacobian of a JFO film against central differences of the residual:
/// spinning, tilted and moving journal in the history transient, the unknowns on both
/// branches (full film and cavitated, none within the difference step of the kink, where the
/// one-sided Jacobian is the full-film side's), a drained edge.
#[test]
fn jfo_jacobian_matches_finite_differences() {
    const RTOL_JAC: f64 = 1e-6; // central differences with a step of 1e-7 of the unknown
    use crate::cavitation::{Cavitation, ElrodAdams};
    const P_CAV: f64 = 0.5e5;
    let cav = ElrodAdams::new(P_CAV).unwrap();
    let j = Journal::<f64, _, 12, 5>::new(
        Grid::new(PLAIN_RADIUS, PLAIN_WIDTH).unwrap(),
        &crate::gap::Grooved {
            bore: PlainBore {
                clearance: PLAIN_CLEARANCE,
            },
            grooves: &[crate::gap::AxialGroove {
                centre: 1.0,
                span: 0.6,
                length: 0.5 * PLAIN_WIDTH,
                depth: 1e-4,
            }],
        },
        cav,
        fixtures::oil(),
        Boundary {
            ambient_pressure: AMBIENT,
            supply_pressure: 2e5,
            edges: Edges::FreeDraining,
        },
    )
    .unwrap();
    let (mut s, mut ws) = boxed::<12, 5>();
    let w = &mut ws.solver;
    let k = Kinematics {
        rate: PoseRate {
            vx: 1e-3,
            vy: -2e-3,
            wx: 0.05,
            wy: 0.0,
        },
        ..kin(1e-5, -2e-5)
    };
    let fl = cav.floor().unwrap();
    let (mut full, mut cavitated) = (0, 0);
    let (v1, v2) = stored_contents();
    // Two stored steps, the last 1.3e-4 s apart: the second-order weights with ω ≠ 1.
    s.set_history(&v1, k.pose, Some((&v2, 1.3e-4)));
    j.prepare(w, &s, &k, &Transient::bdf2(1e-4)).unwrap();
    for i in 0..12 {
        for jj in 0..5 {
            // Unknowns from the floor (θ = 0.1) to 3.5 bar, none near the kink.
            let u = fl + 1e4 + 3.3e4 * ((i * 7 + jj * 3) % 11) as f64;
            s.pressure[i][jj] = if (u - P_CAV).abs() < 5e3 { u + 1e4 } else { u };
            if jj > 0 && jj < 4 {
                if s.pressure[i][jj] >= P_CAV {
                    full += 1;
                } else {
                    cavitated += 1;
                }
            }
        }
    }
    s.pressure[3][1] = 0.7e5; // below ambient: drained edge
    let p0 = s.pressure;
    j.fractions(w, &p0, k.temperature, false);
    j.decide_rows(w, &p0, true);
    assert!(
        w.rows.iter().flatten().any(|&r| r == Row::Drain),
        "precondition"
    );
    assert!(
        w.rows.iter().flatten().any(|&r| r == Row::Supply),
        "precondition"
    );
    assert!(full > 5 && cavitated > 5, "precondition: both branches");
    j.assemble(w, &p0, true);
    let sys_diag = w.sys.diag;
    let (lo, up) = (w.sys.lower, w.sys.upper);
    let mut worst: f64 = 0.0;
    for ic in 0..12 {
        for jc in 0..5 {
            let h = 1e-7 * p0[ic][jc].abs().max(AMBIENT);
            let mut col = [[0.0; 5]; 12];
            for sign in [1.0, -1.0] {
                let mut p = p0;
                p[ic][jc] += sign * h;
                j.fractions(w, &p, k.temperature, false);
                j.assemble(w, &p, false);
                for i in 0..12 {
                    for jj in 0..5 {
                        col[i][jj] += sign * w.r[i][jj] / (2.0 * h);
                    }
                }
            }
            for i in 0..12 {
                for jj in 0..5 {
                    let an = if i == ic {
                        sys_diag[i][jj][jc]
                    } else if ic == (i + 11) % 12 && jj == jc {
                        lo[i][jj]
                    } else if ic == (i + 1) % 12 && jj == jc {
                        up[i][jj]
                    } else {
                        0.0
                    };
                    let scale = sys_diag[i][jj][jj].abs();
                    worst = worst.max((an - col[i][jj]).abs() / scale);
                }
            }
        }
    }
    std::println!(
        "JFO Jacobian: {full} full, {cavitated} cavitated interior nodes; worst {worst:e}"
    );
    assert!(worst < RTOL_JAC, "worst relative Jacobian error {worst:e}");
}

/// A JFO film needs its boundary pressures at or above the cavitation pressure (the boundary
/// rows hold the unknown there, which must be a film pressure).
#[test]
fn jfo_rejects_boundary_pressures_below_the_cavitation_pressure() {
    use crate::cavitation::ElrodAdams;
    let e = fixtures::plain_journal::<f64, _, 16, 5>(ElrodAdams::new(1.5 * AMBIENT).unwrap())
        .unwrap_err();
    assert_eq!(
        e,
        crate::error::ParamError::OutOfRange(
            "ambient pressure below the cavitation pressure (Pa, absolute)"
        )
    );
    assert!(fixtures::plain_journal::<f64, _, 16, 5>(ElrodAdams::new(AMBIENT).unwrap()).is_ok());
}

/// A quasi-static JFO squeeze film without spin (a state found by random sampling): during
/// the iteration some cavitated nodes close faster than anything carries their lubricant
/// away, so their rows have no usable diagonal and take the full-film one (`assemble`;
/// without it: not converged in 50 iterations). Converges, closes the mass balance, keeps
/// 0 ≤ θ ≤ 1, and the converged film is the quasi-static JFO one: without sliding a
/// cavitated node stores θ·ḣ and is fed only by Poiseuille inflow at the cavitation pressure,
/// so it holds lubricant (θ > 0) only where the gap opens (ḣ > 0).
#[test]
fn jfo_quasi_static_squeeze_without_spin_converges() {
    use crate::cavitation::ElrodAdams;
    let j = fixtures::plain_journal::<f64, _, 32, 9>(ElrodAdams::new(0.3e5).unwrap()).unwrap();
    let k = Kinematics {
        pose: Pose {
            ex: 6.7956e-6,
            ey: -9.0634e-6,
            gx: -6.744e-6,
            gy: -7.672e-7,
        },
        rate: PoseRate {
            vx: 0.013841,
            vy: 0.025593,
            wx: 0.0021376,
            wy: -0.0023444,
        },
        omega_journal: 0.0,
        omega_bushing: 0.0,
        temperature: TEMPERATURE,
    };
    let (mut s, mut ws) = boxed::<32, 9>();
    let o = j
        .solve(&mut s, &mut ws, &k, &SolveOptions::default())
        .unwrap();
    let w = &ws.solver;
    // Quasi-static storage sa = ΔA·ḣ: its sign is the gap's.
    let (mut opening, mut closing) = (0, 0);
    for i in 0..32 {
        for jj in 1..8 {
            if w.rows[i][jj] == Row::Flow && w.f[i][jj] < 1.0 && w.f[i][jj] > 0.0 {
                if w.sa[i][jj] > 0.0 {
                    opening += 1;
                } else {
                    closing += 1;
                }
            }
        }
    }
    std::println!(
        "{} iterations, {} cavitated nodes ({opening} holding lubricant in an opening gap, \
         {closing} in a closing one); mass balance {:e}",
        o.info.iterations,
        o.info.cavitated_nodes,
        o.mass_balance_error
    );
    assert!(opening > 0, "precondition: a cavity holding lubricant");
    assert_eq!(closing, 0, "lubricant held in a closing cavity");
    assert!(o.mass_balance_error < 1e-9, "{}", o.mass_balance_error);
    let f = j.fraction_field(&s, TEMPERATURE);
    assert!(f.iter().flatten().all(|&v| (0.0..=1.0).contains(&v)));
}

/// The supply grooves' edge angles by rotation off the face's middle ([`build::rotated`])
/// against libm's `sin_cos` of the whole angle, over every face and half a cell either side,
/// at 3 to 160 cells: within a few ε (measured: 2.3 ε in f32, 2 ε in f64).
#[test]
fn rotated_angles_match_libm() {
    fn worst<T: Real>(nx: usize) -> f64 {
        let dth = T::TAU / T::from_usize(nx);
        let mut worst: f64 = 0.0;
        for i in 0..nx {
            let thf = (T::from_usize(i) + T::ONE) * dth;
            for k in 0..=16 {
                let off = (T::from_usize(k) / T::from_usize(16) - T::HALF) * dth;
                let (s, c) = build::rotated(thf.sin_cos(), off);
                let (s_ref, c_ref) = (thf + off).sin_cos();
                let ulp = T::EPSILON.to_f64();
                worst = worst
                    .max((s - s_ref).abs().to_f64() / ulp)
                    .max((c - c_ref).abs().to_f64() / ulp);
            }
        }
        worst
    }
    for nx in [3, 8, 32, 160] {
        let (w32, w64) = (worst::<f32>(nx), worst::<f64>(nx));
        std::println!("{nx} cells: f32 {w32:.2} ε, f64 {w64:.2} ε");
        assert!(
            w32 <= 4.0 && w64 <= 4.0,
            "{nx} cells: f32 {w32} ε, f64 {w64} ε"
        );
    }
}

/// Two stored lubricant contents of a 12 × 5 film (m), uneven across the nodes, for the
/// second-order weights' checks.
fn stored_contents() -> ([[f64; 5]; 12], [[f64; 5]; 12]) {
    let (mut v1, mut v2) = ([[0.0; 5]; 12], [[0.0; 5]; 12]);
    for i in 0..12 {
        for jj in 0..5 {
            v1[i][jj] = PLAIN_CLEARANCE * (0.5 + 0.04 * (i as f64));
            v2[i][jj] = PLAIN_CLEARANCE * (0.6 + 0.01 * (((i * 5 + jj * 3) % 7) as f64));
        }
    }
    (v1, v2)
}

/// A bore with every kind of face for the temperature field's checks: a fed axial groove
/// (supply-groove edges across x- and y-faces), a shallow pocket that is not fed (steps of the
/// bore across x- and y-faces) and plain lands; the edges fall inside cells.
struct EveryFace;

impl EveryFace {
    fn groove(theta: f64, y: f64) -> bool {
        (1.0..=1.5).contains(&theta) && y.abs() <= 0.3 * PLAIN_WIDTH
    }
    fn pocket(theta: f64, y: f64) -> bool {
        (3.45..=4.2).contains(&theta) && y.abs() <= 0.2 * PLAIN_WIDTH
    }
}

impl crate::gap::Gap<f64> for EveryFace {
    fn clearance(&self, theta: f64, y: f64) -> f64 {
        let mut c = PLAIN_CLEARANCE;
        if Self::groove(theta, y) {
            c += 2e-4;
        }
        if Self::pocket(theta, y) {
            c += 6e-5;
        }
        c
    }
    fn fed(&self, theta: f64, y: f64) -> bool {
        Self::groove(theta, y)
    }
}

/// The [`EveryFace`] film at 24 × 9, two-phase, free-draining edges, fed at 2 bar, with one
/// channel into a land and an exponential viscosity law; and a temperature field that
/// varies in both directions (310 K to 423 K).
fn every_face_film() -> (
    Journal<f64, crate::cavitation::TwoPhase<f64>, 24, 9>,
    Field<f64, 24, 9>,
) {
    let fluid = crate::fluid::Fluid {
        density: fixtures::OIL_DENSITY,
        specific_heat: 1900.0,
        conductivity: fixtures::OIL_CONDUCTIVITY,
        viscosity: crate::fluid::Viscosity::Exponential {
            eta_ref: 0.02,
            t_ref: 323.15,
            beta: 0.03,
        },
    };
    let boundary = Boundary {
        ambient_pressure: AMBIENT,
        supply_pressure: 2e5,
        edges: Edges::FreeDraining,
    };
    let channel = Channel {
        angle: 5.5,
        axial_position: 0.0,
        radius: 1e-3,
        length: 5e-3,
    };
    let j = Journal::with_channels(
        Grid::new(PLAIN_RADIUS, PLAIN_WIDTH).unwrap(),
        &EveryFace,
        fixtures::two_phase(),
        fluid,
        boundary,
        &[channel],
    )
    .unwrap();
    let mut t = [[0.0; 9]; 24];
    for (i, ti) in t.iter_mut().enumerate() {
        for (jj, v) in ti.iter_mut().enumerate() {
            *v = 310.0 + 4.0 * i as f64 + 2.5 * jj as f64;
        }
    }
    (j, t)
}

/// With a temperature field, every face coefficient of `prepare` against its closed form
/// written out here (not through the solver's helpers): a plain face `h³/(12 η_f)` at the
/// mean of its nodes' viscosities (`Δy/Δx` or `Δx/Δy` of the grid), a face across a bore
/// step `1/(12 (s η_a/h_a³ + (1 − s) η_b/h_b³))` with the Couette gap
/// `Σ w η/h² / Σ w η/h³`, a face across a supply groove's edge `h_l³/(12 η_l land)` at the
/// land node's viscosity, the Couette coefficients `u h Δy/2` unchanged, and the channel's
/// conductance `π r⁴/(8 η L)` at its mouth's viscosity. Tolerance: a few roundings of
/// products and quotients of O(1) relative size (the solver divides by `η_ref` and
/// multiplies back).
#[test]
fn temperature_field_faces_follow_the_series_rule() {
    const RTOL_FACE: f64 = 1e-13;
    let (j, t) = every_face_film();
    let (s, mut ws) = boxed::<24, 9>();
    ws.set_temperature_field(&j.fluid, &t).unwrap();
    let mut k = kin(0.2 * PLAIN_CLEARANCE, -0.3 * PLAIN_CLEARANCE);
    k.pose.gx = 0.1 * PLAIN_CLEARANCE / PLAIN_WIDTH;
    let w = &mut ws.solver;
    j.prepare(w, &s, &k, &Transient::QuasiStatic).unwrap();
    let g = &j.geometry;
    let eta = |i: usize, jj: usize| j.fluid.viscosity.at(t[i][jj]);
    let (dx, dy) = (PLAIN_RADIUS * g.dth, j.grid.dy());
    let (kx1, ky1) = (dy / (12.0 * dx), dx / (12.0 * dy));
    let u_half = OMEGA * PLAIN_RADIUS * 0.5;
    let close = |a: f64, b: f64| (a - b).abs() <= RTOL_FACE * b.abs();
    let mut kinds = [0usize; 6];
    for i in 0..24 {
        let ie = (i + 1) % 24;
        for jj in 0..9 {
            let (ha, hb) = (j.h_node(&k.pose, i, jj), j.h_node(&k.pose, ie, jj));
            let (ea, eb) = (eta(i, jj), eta(ie, jj));
            let (gx, cx) = if g.fed_x[i][jj] > 0 {
                kinds[0] += 1;
                let seg = j.fed_segment_x(i, jj, g.fed_x[i][jj]);
                let land = if g.fed[i][jj] { eb } else { ea };
                let hl = seg.gap(&k.pose);
                (kx1 * hl.powi(3) / (seg.land * land), u_half * hl * dy)
            } else if g.step_x[i][jj] > 0 {
                kinds[1] += 1;
                let sh = g.step_x[i][jj] as f64 / 256.0;
                let d = sh * ea / ha.powi(3) + (1.0 - sh) * eb / hb.powi(3);
                let n = sh * ea / ha.powi(2) + (1.0 - sh) * eb / hb.powi(2);
                (kx1 / d, u_half * n / d * dy)
            } else {
                kinds[2] += 1;
                let hf = j.h_face(&k.pose, i, jj);
                (kx1 * hf.powi(3) / (0.5 * (ea + eb)), u_half * hf * dy)
            };
            assert!(close(w.gx[i][jj], gx), "gx ({i}, {jj})");
            assert!(close(w.cx[i][jj], cx), "cx ({i}, {jj})");
            if jj + 1 == 9 {
                continue;
            }
            let hn = j.h_node(&k.pose, i, jj + 1);
            let en = eta(i, jj + 1);
            let gy = if g.fed_y[i][jj] > 0 {
                kinds[3] += 1;
                let seg = j.fed_segment_y(i, jj, g.fed_y[i][jj]);
                let land = if g.fed[i][jj] { en } else { ea };
                ky1 * seg.gap(&k.pose).powi(3) / (seg.land * land)
            } else if g.step_y[i][jj] > 0 {
                kinds[4] += 1;
                let sh = g.step_y[i][jj] as f64 / 256.0;
                ky1 / (sh * ea / ha.powi(3) + (1.0 - sh) * en / hn.powi(3))
            } else {
                kinds[5] += 1;
                ky1 * (0.5 * (ha + hn)).powi(3) / (0.5 * (ea + en))
            };
            assert!(close(w.gy[i][jj], gy), "gy ({i}, {jj})");
        }
    }
    // Every kind of face is there (fed and stepped, in x and in y).
    assert!(kinds.iter().all(|&n| n > 0), "face kinds {kinds:?}");
    let c = &j.channels[0];
    let k_channel = core::f64::consts::PI * 1e-3f64.powi(4) / (8.0 * 5e-3);
    assert!(close(
        w.ch_g[0],
        k_channel / eta(c.i as usize, c.j as usize)
    ));
    // The field really varies across these faces (else the means would not be tested).
    assert!(eta(0, 0) / eta(23, 8) > 10.0);
}

/// The analytic Newton Jacobian against central differences of the residual with a
/// temperature field: the lubricant fraction and its slope at each node's own temperature
/// (the pressures straddle the saturation pressure, which the field moves by 36 %), the
/// faces at theirs. Tolerance as [`jacobian_matches_finite_differences`]'s.
#[test]
fn jacobian_with_a_temperature_field_matches_finite_differences() {
    const RTOL_JAC: f64 = 1e-6;
    let (j, t) = every_face_film();
    let (mut s, mut ws) = boxed::<24, 9>();
    ws.set_temperature_field(&j.fluid, &t).unwrap();
    let w = &mut ws.solver;
    let k = Kinematics {
        rate: PoseRate {
            vx: 1e-3,
            vy: -2e-3,
            wx: 0.0,
            wy: 0.0,
        },
        ..kin(1e-5, -2e-5)
    };
    j.prepare(w, &s, &k, &Transient::backward_euler(2e-4))
        .unwrap();
    for i in 0..24 {
        for jj in 0..9 {
            s.pressure[i][jj] = 2e4 + 1.5e4 * ((i * 7 + jj * 3) % 11) as f64;
        }
    }
    let p0 = s.pressure;
    // Nodes below saturation at their own temperature but not at the coldest one's: the
    // field's solubility is in the Jacobian.
    let cav = fixtures::two_phase::<f64>();
    assert!(
        p0.iter()
            .flatten()
            .zip(t.iter().flatten())
            .any(|(&p, &tt)| {
                p < cav.saturation_pressure(tt) && p > cav.saturation_pressure(310.0)
            })
    );
    // (`temperature` is unused with a field: a nonsense value shows it.)
    j.fractions(w, &p0, 1.0, false);
    for i in 0..24 {
        for jj in 0..9 {
            let fr = crate::cavitation::Cavitation::fraction(&cav, p0[i][jj], t[i][jj]);
            assert_eq!((w.f[i][jj], w.df[i][jj]), (fr.f, fr.df_dp));
        }
    }
    j.decide_rows(w, &p0, true);
    j.assemble(w, &p0, true);
    let (sys_diag, lo, up) = (w.sys.diag, w.sys.lower, w.sys.upper);
    let mut worst: f64 = 0.0;
    for ic in 0..24 {
        for jc in 0..9 {
            let h = 1e-7 * p0[ic][jc];
            let mut col = [[0.0; 9]; 24];
            for sign in [1.0, -1.0] {
                let mut p = p0;
                p[ic][jc] += sign * h;
                j.fractions(w, &p, 1.0, false);
                j.assemble(w, &p, false);
                for i in 0..24 {
                    for jj in 0..9 {
                        col[i][jj] += sign * w.r[i][jj] / (2.0 * h);
                    }
                }
            }
            for i in 0..24 {
                for jj in 0..9 {
                    let an = if i == ic {
                        sys_diag[i][jj][jc]
                    } else if ic == (i + 23) % 24 && jj == jc {
                        lo[i][jj]
                    } else if ic == (i + 1) % 24 && jj == jc {
                        up[i][jj]
                    } else {
                        0.0
                    };
                    let scale = sys_diag[i][jj][jj].abs();
                    worst = worst.max((an - col[i][jj]).abs() / scale);
                }
            }
        }
    }
    assert!(worst < RTOL_JAC, "worst relative Jacobian error {worst:e}");
}

/// Setting and clearing a field drop the workspace's factors (they belong to other
/// viscosities); a rejected field leaves none; the reference viscosity is the midpoint of the
/// field's extremes, exactly the viscosity of a uniform field.
#[test]
fn temperature_field_flags() {
    let (j, t) = every_face_film();
    let (mut s, mut ws) = boxed::<24, 9>();
    let k = kin(0.0, -0.3 * PLAIN_CLEARANCE);
    j.solve(&mut s, &mut ws, &k, &SolveOptions::default())
        .unwrap();
    assert!(
        ws.solver.factored,
        "precondition: a solve leaves its factors"
    );
    ws.set_temperature_field(&j.fluid, &t).unwrap();
    assert!(!ws.solver.factored && ws.has_temperature_field());
    let (lo, hi) = (
        j.fluid.viscosity.at(t[23][8]),
        j.fluid.viscosity.at(t[0][0]),
    );
    assert_eq!(ws.solver.eta_ref, 0.5 * (lo + hi));
    j.solve(&mut s, &mut ws, &k, &SolveOptions::default())
        .unwrap();
    ws.clear_temperature_field();
    assert!(!ws.solver.factored && !ws.has_temperature_field());
    assert!(ws.temperature_field().is_none() && ws.viscosity_field().is_none());
    let uniform = [[350.0; 9]; 24];
    ws.set_temperature_field(&j.fluid, &uniform).unwrap();
    assert_eq!(ws.solver.eta_ref, j.fluid.viscosity.at(350.0));
    let mut bad = t;
    bad[7][3] = f64::INFINITY;
    assert!(ws.set_temperature_field(&j.fluid, &bad).is_err());
    assert!(!ws.has_temperature_field());
}

/// A viscosity field set directly at the law's values of a temperature field solves
/// bitwise as that temperature field; a non-positive viscosity is rejected and leaves no
/// field.
#[test]
fn viscosity_field_at_the_law_is_the_temperature_field() {
    let (j, t) = every_face_film();
    let k = kin(0.0, -0.3 * PLAIN_CLEARANCE);
    let (mut s1, mut w1) = boxed::<24, 9>();
    w1.set_temperature_field(&j.fluid, &t).unwrap();
    let o1 = j
        .solve(&mut s1, &mut w1, &k, &SolveOptions::default())
        .unwrap();
    let mut eta = t;
    for (e, ti) in eta.iter_mut().flatten().zip(t.iter().flatten()) {
        *e = j.fluid.viscosity.at(*ti);
    }
    let (mut s2, mut w2) = boxed::<24, 9>();
    w2.set_viscosity_field(&eta, &t).unwrap();
    let o2 = j
        .solve(&mut s2, &mut w2, &k, &SolveOptions::default())
        .unwrap();
    assert_eq!(o1, o2);
    eta[3][4] = 0.0;
    assert!(w2.set_viscosity_field(&eta, &t).is_err());
    assert!(!w2.has_temperature_field());
}

/// The slim workspace's translational coefficients are the full workspace's, bit for bit
/// (the same factorisation and right-hand sides; only the scratch's size differs).
#[test]
fn translational_workspace_gives_the_same_coefficients() {
    let j = fixtures::plain_journal::<f64, _, 32, 8>(fixtures::two_phase()).unwrap();
    let (mut s, mut ws) = boxed::<32, 8>();
    let mut s2 = s.clone();
    let mut slim = Box::new(TranslationalWorkspace::<f64, 32, 8>::translational());
    let k = kin(0.3 * PLAIN_CLEARANCE, -0.4 * PLAIN_CLEARANCE);
    let opts = SolveOptions::default();
    j.solve(&mut s, &mut ws, &k, &opts).unwrap();
    j.solve(&mut s2, &mut slim, &k, &opts).unwrap();
    let full = j
        .coefficients_translational(&s, &mut ws, &k, &opts)
        .unwrap();
    let thin = j
        .coefficients_translational_in(&s2, &mut slim, &k, &opts)
        .unwrap();
    assert_eq!(full, thin);
    assert!(full.stiffness[0][0] != 0.0 && full.damping[1][1] != 0.0);
}
