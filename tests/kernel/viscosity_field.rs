//! A workspace's temperature field (`Workspace::set_temperature_field`): a temperature and a
//! viscosity per node in place of the film's uniform temperature, for every call that uses
//! the workspace.
//!
//! - A uniform field at the film temperature changes nothing, bitwise (solve, coefficients,
//!   dynamic coefficients, the lubricant history, the storage error, equilibrium; journal
//!   films with fed grooves, bore steps and channels, and a thrust bearing whose pads share
//!   the workspace).
//! - Closed form: a centred plain journal at rest fed by a circumferential groove, one land
//!   hot and the other cold: each land's flow is its own `Δp·2πR c³/(12 η L)`; and Petroff:
//!   the shear, torque and dissipation of a centred journal at each node's viscosity.
//! - A hot spot: the analytic coefficients are the derivative of the discrete force
//!   (central differences), journal and thrust.
//! - A uniform field at another temperature is the uniform solve at that temperature (both
//!   the viscosity and the two-phase gas solubility follow the field, not the kinematics).
//! - The lubricant history stores the contents at the node temperatures.
//! - A field with a temperature that is not finite and positive is rejected, by name.
//!
//! Every tolerance is a named constant with the reason for its size; the measured values are
//! printed (`cargo test --test kernel viscosity_field -- --nocapture`).

use core::f64::consts::{FRAC_PI_2, TAU};
use whirl_kernel::fixtures::{self, AMBIENT, PLAIN_CLEARANCE, PLAIN_RADIUS, PLAIN_WIDTH};
use whirl_kernel::{
    AxialGroove, Boundary, Cavitation, Channel, CircumferentialGroove, Edges, ElrodAdams, Field,
    FilmOutput, FilmState, Fluid, Gap, Grid, Grooved, Journal, Kinematics, NotFed, ParamError,
    PlainBore, Pose, PoseRate, SolveOptions, Thrust, ThrustKinematics, ThrustPads, Transient,
    TwoPhase, Viscosity, Workspace,
};

/// Journal speed, rad/s (6000 rpm).
const OMEGA: f64 = 6000.0 / 60.0 * TAU;
/// Film temperature of the kinematics, K.
const T_FILM: f64 = fixtures::TEMPERATURE;

/// A mineral oil's exponential viscosity law: 0.02 Pa·s at the film temperature, −3 %/K
/// (a factor 3.3 over 40 K), so that temperature differences show in the viscosities.
fn warm_oil() -> Fluid<f64> {
    Fluid {
        density: fixtures::OIL_DENSITY,
        specific_heat: 1900.0,
        conductivity: fixtures::OIL_CONDUCTIVITY,
        viscosity: Viscosity::Exponential {
            eta_ref: 0.02,
            t_ref: T_FILM,
            beta: 0.03,
        },
    }
}

fn kin(ex: f64, ey: f64, omega: f64, temperature: f64) -> Kinematics<f64> {
    Kinematics::steady(
        Pose {
            ex,
            ey,
            gx: 0.0,
            gy: 0.0,
        },
        omega,
        temperature,
    )
}

fn boxed<const NX: usize, const NY: usize>()
-> (Box<FilmState<f64, NX, NY>>, Box<Workspace<f64, NX, NY>>) {
    (
        Box::new(FilmState::new(AMBIENT)),
        Box::new(Workspace::new()),
    )
}

/// Two values' bit patterns are equal: their `Debug` forms are (shortest round-trip digits,
/// `-0.0` apart from `0.0`; none of these values is a NaN).
fn assert_bitwise<D: core::fmt::Debug>(what: &str, a: &D, b: &D) {
    let (a, b) = (format!("{a:?}"), format!("{b:?}"));
    assert!(a == b, "{what} differs:\n  {a}\n  {b}");
}

/// The same temperature at every node.
fn uniform<const NX: usize, const NY: usize>(t: f64) -> Box<Field<f64, NX, NY>> {
    Box::new([[t; NY]; NX])
}

/// A bore with every kind of face: a fed axial groove at the top (its edges cross x- and
/// y-faces), a shallow pocket that is not fed below it on the right (steps of the bore
/// across x- and y-faces) and plain lands.
#[derive(Clone, Copy)]
struct EveryFace;

impl EveryFace {
    fn groove(theta: f64, y: f64) -> bool {
        (FRAC_PI_2 - 0.15..=FRAC_PI_2 + 0.15).contains(&theta) && y.abs() <= 0.3 * PLAIN_WIDTH
    }
    fn pocket(theta: f64, y: f64) -> bool {
        (5.0..=5.6).contains(&theta) && y.abs() <= 0.2 * PLAIN_WIDTH
    }
}

impl Gap<f64> for EveryFace {
    fn clearance(&self, theta: f64, y: f64) -> f64 {
        let mut c = PLAIN_CLEARANCE;
        if Self::groove(theta, y) {
            c += 2e-4;
        }
        if Self::pocket(theta, y) {
            c += 3e-5;
        }
        c
    }
    fn fed(&self, theta: f64, y: f64) -> bool {
        Self::groove(theta, y)
    }
}

/// The plain test journal with [`EveryFace`]'s bore, fed at 2 bar, free-draining edges, the
/// exponential oil and a channel into the land at 200°.
fn every_face<C: Cavitation<f64>, const NX: usize, const NY: usize>(
    cav: C,
) -> Journal<f64, C, NX, NY> {
    let boundary = Boundary {
        ambient_pressure: AMBIENT,
        supply_pressure: 2e5,
        edges: Edges::FreeDraining,
    };
    let channel = Channel {
        angle: 200f64.to_radians(),
        axial_position: 0.1 * PLAIN_WIDTH,
        radius: 5e-4,
        length: 5e-3,
    };
    Journal::with_channels(
        Grid::new(PLAIN_RADIUS, PLAIN_WIDTH).unwrap(),
        &EveryFace,
        cav,
        warm_oil(),
        boundary,
        &[channel],
    )
    .unwrap()
}

/// A hot spot around the minimum film of a journal loaded downwards (θ = 252°, 40 K above
/// the film temperature, 0.6 rad wide) on an axial gradient of ±8 K across the width.
fn hot_spot<const NX: usize, const NY: usize>(grid: &Grid<f64, NX, NY>) -> Box<Field<f64, NX, NY>> {
    let mut t = uniform::<NX, NY>(T_FILM);
    for (i, ti) in t.iter_mut().enumerate() {
        let d = (grid.theta(i) - 4.4) / 0.6;
        for (j, v) in ti.iter_mut().enumerate() {
            *v = T_FILM + 40.0 * (-d * d).exp() + 16.0 * grid.y(j) / grid.width;
        }
    }
    t
}

// ---------------------------------------------------------------------------------------------
// 1. A uniform field at the film temperature is no field.
// ---------------------------------------------------------------------------------------------

/// Every call of one journal film with and without a uniform field at the kinematics'
/// temperature, bitwise: the solve, the coefficients, the dynamic coefficients (two-phase
/// only), a history step (accepted with [`Journal::accept_in`] against [`Journal::accept`]),
/// its coefficients and storage error, the fraction field and an equilibrium.
///
/// Bitwise, not to a tolerance: with a uniform field the face constants take the field's
/// viscosity, computed by the same law at the same temperature, every face factor
/// `η_ref/η_f` is exactly 1 and every stepped face's weights exactly `s`, `1 − s` (the
/// midpoint of equal extremes and the mean of equal viscosities are exact), and the node
/// temperatures are the kinematics' value.
fn uniform_field_case<C: Cavitation<f64>, const NX: usize, const NY: usize>(
    name: &str,
    j: &Journal<f64, C, NX, NY>,
    k: &Kinematics<f64>,
    dynamic: bool,
) {
    let opts = SolveOptions::default();
    let (mut s0, mut w0) = boxed::<NX, NY>();
    let (mut s1, mut w1) = boxed::<NX, NY>();
    w1.set_temperature_field(&j.fluid, &uniform(k.temperature))
        .unwrap();
    let o0 = j.solve(&mut s0, &mut w0, k, &opts).unwrap();
    let o1 = j.solve(&mut s1, &mut w1, k, &opts).unwrap();
    println!(
        "{name}: F = ({:.3}, {:.3}) N, F_min {:.3}, {} iterations",
        o0.force[0], o0.force[1], o0.fraction_min, o0.info.iterations
    );
    assert_bitwise(name, &o0, &o1);
    assert_bitwise(name, &s0.pressure, &s1.pressure);
    let c0 = j.coefficients(&s0, &mut w0, k, &opts).unwrap();
    let c1 = j.coefficients(&s1, &mut w1, k, &opts).unwrap();
    assert_bitwise(name, &c0, &c1);
    let ct0 = j
        .coefficients_translational(&s0, &mut w0, k, &opts)
        .unwrap();
    let ct1 = j
        .coefficients_translational(&s1, &mut w1, k, &opts)
        .unwrap();
    assert_bitwise(name, &ct0, &ct1);
    if dynamic {
        let d0 = j
            .dynamic_coefficients(&s0, &mut w0, k, &opts, 0.5 * OMEGA)
            .unwrap();
        let d1 = j
            .dynamic_coefficients(&s1, &mut w1, k, &opts, 0.5 * OMEGA)
            .unwrap();
        assert_bitwise(name, &d0, &d1);
    }
    assert_bitwise(
        name,
        &j.fraction_field(&s0, k.temperature),
        &j.fraction_field_in(&s1, &w1, k.temperature),
    );
    // A history step from the accepted solution, at a pose 1 % of the clearance away.
    j.accept(&mut s0, k, &Transient::QuasiStatic).unwrap();
    j.accept_in(&mut s1, &w1, k, &Transient::QuasiStatic)
        .unwrap();
    assert_bitwise(name, &s0.volume_prev, &s1.volume_prev);
    let history = SolveOptions {
        transient: Transient::bdf2(1e-4),
        ..opts
    };
    let mut k2 = *k;
    k2.pose.ey -= 0.01 * j.mean_clearance();
    k2.rate.vy = -0.01 * j.mean_clearance() / 1e-4;
    let h0 = j.solve(&mut s0, &mut w0, &k2, &history).unwrap();
    let h1 = j.solve(&mut s1, &mut w1, &k2, &history).unwrap();
    assert_bitwise(name, &h0, &h1);
    let hc0 = j.coefficients(&s0, &mut w0, &k2, &history).unwrap();
    let hc1 = j.coefficients(&s1, &mut w1, &k2, &history).unwrap();
    assert_bitwise(name, &hc0, &hc1);
    j.accept(&mut s0, &k2, &history.transient).unwrap();
    j.accept_in(&mut s1, &w1, &k2, &history.transient).unwrap();
    assert_bitwise(name, &s0.volume_prev, &s1.volume_prev);
    assert_bitwise(name, &s0.volume_prev2, &s1.volume_prev2);
    // A backward-Euler step: its error estimate needs no earlier content (the second-order
    // one's is zero without it).
    let euler = SolveOptions {
        transient: Transient::backward_euler(1e-4),
        ..opts
    };
    let mut k3 = k2;
    k3.pose.ey -= 0.01 * j.mean_clearance();
    j.solve(&mut s0, &mut w0, &k3, &euler).unwrap();
    j.solve(&mut s1, &mut w1, &k3, &euler).unwrap();
    let tol = whirl_kernel::StorageTolerance {
        atol: 1e-3 * j.mean_clearance(),
        rtol: 1e-3,
    };
    let e0 = j
        .storage_error(&s0, &w0, &k3, &euler.transient, None, tol)
        .unwrap();
    let e1 = j
        .storage_error(&s1, &w1, &k3, &euler.transient, None, tol)
        .unwrap();
    assert!(e0 > 0.0, "precondition: a storage error to compare");
    assert_bitwise(name, &e0, &e1);
    // An equilibrium (solves and sensitivities in one call).
    let (mut q0, mut q1) = (
        Box::new(FilmState::new(AMBIENT)),
        Box::new(FilmState::new(AMBIENT)),
    );
    let load = [0.0, -0.5 * o0.force[1].abs().max(100.0)];
    let e0 = j.equilibrium(&mut q0, &mut w0, load, k, &opts).unwrap();
    let e1 = j.equilibrium(&mut q1, &mut w1, load, k, &opts).unwrap();
    assert_bitwise(name, &e0, &e1);
}

#[test]
fn uniform_field_at_the_film_temperature_is_no_field() {
    let c = PLAIN_CLEARANCE;
    let k = kin(0.1 * c, -0.4 * c, OMEGA, T_FILM);
    // Fed groove (supply-groove edges), a pocket (bore steps) and a channel.
    uniform_field_case(
        "every face, two-phase",
        &every_face::<_, 48, 10>(fixtures::two_phase()),
        &k,
        true,
    );
    uniform_field_case(
        "every face, JFO",
        &every_face::<_, 48, 10>(ElrodAdams::new(0.5e5).unwrap()),
        &k,
        false,
    );
    // The seed-like inner film (three lobes, three fed grooves) with the exponential oil,
    // at a temperature away from the law's reference.
    let mut seed = fixtures::seed_inner_film::<f64, _, 48, 10>(fixtures::two_phase()).unwrap();
    seed.fluid = warm_oil();
    uniform_field_case(
        "seed inner film, two-phase, 353 K",
        &seed,
        &kin(2e-6, -8e-6, 3000.0, 353.15),
        true,
    );
    // Not-fed grooves at channel mouths: a film fed by its channels alone.
    let deg = core::f64::consts::PI / 180.0;
    let grooves = [
        AxialGroove {
            centre: 30.0 * deg,
            span: 15.0 * deg,
            length: 0.006,
            depth: 1e-4,
        },
        AxialGroove {
            centre: 200.0 * deg,
            span: 15.0 * deg,
            length: 0.006,
            depth: 1e-4,
        },
    ];
    let gap = NotFed(Grooved {
        bore: PlainBore::new(3e-5).unwrap(),
        grooves: &grooves,
    });
    let channels = grooves.map(|g| Channel {
        angle: g.centre,
        axial_position: 0.0,
        radius: 1e-3,
        length: 5e-3,
    });
    let boundary = Boundary {
        ambient_pressure: AMBIENT,
        supply_pressure: 3e5,
        edges: Edges::FreeDraining,
    };
    let fed_by_channels = Journal::<f64, _, 48, 10>::with_channels(
        Grid::new(9e-3, 9e-3).unwrap(),
        &gap,
        fixtures::two_phase(),
        warm_oil(),
        boundary,
        &channels,
    )
    .unwrap();
    uniform_field_case(
        "channel-fed pockets, two-phase",
        &fed_by_channels,
        &kin(2e-6, -8e-6, 3000.0, T_FILM),
        true,
    );
}

/// The 8-pad reference thrust film of `tests/kernel/thrust.rs` (two-phase, centrifugal
/// flow, free-draining edges) with the exponential oil, its pads sharing one workspace: a
/// uniform field at the film temperature gives every pad's solve and the bearing's
/// coefficients bitwise.
#[test]
fn uniform_field_serves_every_pad_of_a_thrust_bearing() {
    let pads = ThrustPads::new(8, 10f64.to_radians(), 0.6, 25e-6, 12e-6, 2e-4).unwrap();
    let boundary = Boundary {
        ambient_pressure: AMBIENT,
        supply_pressure: 3e5,
        edges: Edges::FreeDraining,
    };
    let t: Thrust<f64, TwoPhase<f64>, 16, 7> = Thrust::new(
        0.008,
        0.016,
        pads,
        fixtures::two_phase(),
        warm_oil(),
        boundary,
        true,
    )
    .unwrap();
    let k = ThrustKinematics {
        tilt: [2e-4, -1e-4],
        axial_rate: 1e-4,
        ..ThrustKinematics::steady(0.0, 6000.0, 340.0)
    };
    let opts = SolveOptions::default();
    let mut s0 = vec![FilmState::new(AMBIENT); 8];
    let mut s1 = s0.clone();
    let (mut w0, mut w1) = (Box::new(Workspace::new()), Box::new(Workspace::new()));
    w1.set_temperature_field(&t.film().fluid, &uniform(340.0))
        .unwrap();
    let o0 = t.solve(&mut s0, &mut w0, &k, &opts).unwrap();
    let o1 = t.solve(&mut s1, &mut w1, &k, &opts).unwrap();
    println!("thrust: F_z {:.2} N", o0.axial_force);
    assert_bitwise("thrust", &o0, &o1);
    let c0 = t.coefficients(&s0, &mut w0, &k, &opts).unwrap();
    let c1 = t.coefficients(&s1, &mut w1, &k, &opts).unwrap();
    assert_bitwise("thrust", &c0, &c1);
    t.accept(&mut s0, &k, &Transient::QuasiStatic).unwrap();
    t.accept_in(&mut s1, &w1, &k, &Transient::QuasiStatic)
        .unwrap();
    for (a, b) in s0.iter().zip(s1.iter()) {
        assert_bitwise("thrust contents", &a.volume_prev, &b.volume_prev);
    }
    let sealed = t.with_sealed_outer_rim();
    let o0 = sealed.solve(&mut s0, &mut w0, &k, &opts).unwrap();
    let o1 = sealed.solve(&mut s1, &mut w1, &k, &opts).unwrap();
    assert_bitwise("sealed thrust", &o0, &o1);
}

// ---------------------------------------------------------------------------------------------
// 2. Closed form: two lands at their own viscosities.
// ---------------------------------------------------------------------------------------------

/// Axial nodes of the closed-form film: 40 intervals of 0.625 mm across the 25 mm.
const LAND_NY: usize = 41;
/// Circumferential groove width, m: its edges at ±2.8 mm fall at 0.48 of a cell (not on a
/// node), so the lands end at the groove's located edges.
const GROOVE_WIDTH: f64 = 5.6e-3;
/// Length of each land, m.
const LAND_LENGTH: f64 = 0.5 * (PLAIN_WIDTH - GROOVE_WIDTH);
/// Supply and ambient pressures, Pa.
const P_SUPPLY: f64 = 3e5;
/// Temperatures of the land at y < 0 (edge j = 0), of the land at y > 0 and of the groove,
/// K: 3.3x and 0.74x the viscosity at the kinematics' temperature; the groove's is hotter
/// still, so a face across a groove edge that took the groove node's viscosity would show.
const T_HOT_LAND: f64 = T_FILM + 40.0;
const T_COLD_LAND: f64 = T_FILM - 10.0;
const T_GROOVE: f64 = T_FILM + 80.0;
/// The edge flows against the closed form, relative. The pressure is linear in each land
/// (no spin, no squeeze: `∂²p/∂y² = 0` with a constant viscosity per land), which the
/// finite volumes reproduce exactly; what differs is the land's length on the grid, from
/// the bearing edge to the groove's edge as located between its nodes: to 1/256 of a cell
/// (8 bisections), `Δy/(256 L) = 2.5e-4` of the land. Round-off of the linear solve is
/// below 1e-12.
const RTOL_LAND: f64 = (PLAIN_WIDTH / (LAND_NY - 1) as f64) / (256.0 * LAND_LENGTH);

#[test]
fn each_land_passes_the_flow_of_its_own_viscosity() {
    let gap = CircumferentialGroove {
        bore: PlainBore::new(PLAIN_CLEARANCE).unwrap(),
        width: GROOVE_WIDTH,
        depth: 5e-4,
    };
    let boundary = Boundary {
        ambient_pressure: AMBIENT,
        supply_pressure: P_SUPPLY,
        edges: Edges::Ambient,
    };
    let grid = Grid::new(PLAIN_RADIUS, PLAIN_WIDTH).unwrap();
    let j =
        Journal::<f64, _, 8, LAND_NY>::new(grid, &gap, fixtures::two_phase(), warm_oil(), boundary)
            .unwrap();
    let mut t = uniform::<8, LAND_NY>(T_GROOVE);
    for ti in t.iter_mut() {
        for (jj, v) in ti.iter_mut().enumerate() {
            let y = grid.y(jj);
            if y < -0.5 * GROOVE_WIDTH {
                *v = T_HOT_LAND;
            } else if y > 0.5 * GROOVE_WIDTH {
                *v = T_COLD_LAND;
            }
        }
    }
    let (mut s, mut ws) = boxed::<8, LAND_NY>();
    ws.set_temperature_field(&j.fluid, &t).unwrap();
    let k = kin(0.0, 0.0, 0.0, T_FILM);
    let o = j
        .solve(&mut s, &mut ws, &k, &SolveOptions::default())
        .unwrap();
    let closed = |temperature: f64| {
        let eta = j.fluid.viscosity.at(temperature);
        (P_SUPPLY - AMBIENT) * TAU * PLAIN_RADIUS * PLAIN_CLEARANCE.powi(3)
            / (12.0 * eta * LAND_LENGTH)
    };
    let (q_hot, q_cold) = (closed(T_HOT_LAND), closed(T_COLD_LAND));
    let e_hot = (o.edge_flows[0] - q_hot).abs() / q_hot;
    let e_cold = (o.edge_flows[1] - q_cold).abs() / q_cold;
    println!(
        "lands: hot {:.6e} m^3/s (closed form {q_hot:.6e}, error {e_hot:.2e}), cold {:.6e} \
         ({q_cold:.6e}, {e_cold:.2e}); tolerance {RTOL_LAND:.2e}",
        o.edge_flows[0], o.edge_flows[1]
    );
    assert!(e_hot < RTOL_LAND && e_cold < RTOL_LAND);
    // The groove supplies both lands.
    assert!(((o.supply_flow - q_hot - q_cold) / (q_hot + q_cold)).abs() < RTOL_LAND);
    // The same film at the kinematics' uniform temperature: equal flows, off both closed
    // forms by far more than the tolerance (what the comparison above would see if the
    // field were ignored).
    ws.clear_temperature_field();
    let u = j
        .solve(&mut s, &mut ws, &k, &SolveOptions::default())
        .unwrap();
    let off = |q: f64, closed: f64| (q - closed).abs() / closed;
    assert!(off(u.edge_flows[0], q_hot) > 100.0 * RTOL_LAND);
    assert!(off(u.edge_flows[1], q_cold) > 100.0 * RTOL_LAND);
}

/// Petroff with a field: a centred plain journal spinning at ambient pressure everywhere
/// (no pressure gradient; half-Sommerfeld, so the shear is the full film's) under a field
/// that varies around and across the film. The film torque on the journal is
/// `−Σ η_ij ω R/c · R · R Δθ w_j` and the dissipation `Σ η_ij (ω R)²/c · R Δθ w_j` over the
/// nodes, each at its own viscosity (`w_j` the trapezoid weights across the width): the
/// node sums the kernel integrates, to round-off.
#[test]
fn shear_takes_each_nodes_viscosity() {
    /// Round-off of two sums of 480 positive terms.
    const RTOL_PETROFF: f64 = 1e-12;
    let j = fixtures::plain_journal_with::<f64, _, 48, 10>(
        PLAIN_RADIUS,
        PLAIN_WIDTH,
        PLAIN_CLEARANCE,
        whirl_kernel::HalfSommerfeld,
    )
    .unwrap();
    let mut j = j;
    j.fluid = warm_oil();
    let mut t = uniform::<48, 10>(T_FILM);
    for (i, ti) in t.iter_mut().enumerate() {
        for (jj, v) in ti.iter_mut().enumerate() {
            *v = T_FILM + 25.0 * j.grid.theta(i).sin() + 12.0 * j.grid.y(jj) / PLAIN_WIDTH;
        }
    }
    let (mut s, mut ws) = boxed::<48, 10>();
    ws.set_temperature_field(&j.fluid, &t).unwrap();
    let k = kin(0.0, 0.0, OMEGA, T_FILM);
    let o = j
        .solve(&mut s, &mut ws, &k, &SolveOptions::default())
        .unwrap();
    let dth = TAU / 48.0;
    let eta_sum: f64 = (0..48)
        .flat_map(|i| (0..10).map(move |jj| (i, jj)))
        .map(|(i, jj)| j.fluid.viscosity.at(t[i][jj]) * j.grid.y_weight(jj))
        .sum();
    let torque = -OMEGA * PLAIN_RADIUS.powi(3) / PLAIN_CLEARANCE * dth * eta_sum;
    let dissipation =
        (OMEGA * PLAIN_RADIUS).powi(2) / PLAIN_CLEARANCE * PLAIN_RADIUS * dth * eta_sum;
    let e_torque = (o.torque_journal - torque).abs() / torque.abs();
    let e_diss = (o.dissipation - dissipation).abs() / dissipation;
    println!("Petroff with a field: torque error {e_torque:.1e}, dissipation {e_diss:.1e}");
    assert!(e_torque < RTOL_PETROFF && e_diss < RTOL_PETROFF);
    assert!((o.power_loss - dissipation).abs() < RTOL_PETROFF * dissipation);
    // At the kinematics' uniform temperature instead: off by the field's mean viscosity.
    ws.clear_temperature_field();
    let u = j
        .solve(&mut s, &mut ws, &k, &SolveOptions::default())
        .unwrap();
    assert!((u.torque_journal - torque).abs() / torque.abs() > 1e-2);
}

// ---------------------------------------------------------------------------------------------
// 3. The coefficients under a hot spot: the derivative of the discrete force.
// ---------------------------------------------------------------------------------------------

/// Relative step of the finite differences (as `film_properties.rs`: position steps
/// `REL_STEP·c`, velocity steps `REL_STEP·c·ω`, tilts over the width): truncation error
/// ~1e-10, and small enough that no node changes kind (asserted).
const REL_STEP: f64 = 1e-5;
/// Residual tolerance of the perturbed solves: the force noise over the step (1e-13/1e-5)
/// stays below the tolerance.
const FD_SOLVE_TOLERANCE: f64 = 1e-13;
/// Coefficients against central differences, relative to the largest entry of each 2×2
/// block: the tolerance of the same check without a field (`film_properties.rs`,
/// measured there 6e-12 to 1.2e-9). Both sides are derivatives of one discrete force; a
/// face factor missing from the derivatives (the field's viscosity varies by 1.9x over
/// the film) shows as a per cent.
const RTOL_COEFFICIENTS: f64 = 1e-6;
/// The field must move the coefficients by more than this, relative (else the check above
/// would not see a missing factor).
const FIELD_EFFECT_MIN: f64 = 1e-2;

/// Largest relative difference of two sets of 2×2 blocks (each block against its own
/// largest entry of `reference`).
fn block_error(an: &[[f64; 8]; 4], reference: &[[f64; 8]; 4]) -> f64 {
    let mut worst: f64 = 0.0;
    for ra in [0, 2] {
        for qa in [0, 2, 4, 6] {
            let (mut scale, mut err) = (0.0f64, 0.0f64);
            for a in ra..ra + 2 {
                for q in qa..qa + 2 {
                    scale = scale.max(reference[a][q].abs());
                    err = err.max((an[a][q] - reference[a][q]).abs());
                }
            }
            if scale > 0.0 {
                worst = worst.max(err / scale);
            }
        }
    }
    worst
}

/// All eight coefficient columns of a tilted, moving journal on [`EveryFace`]'s bore
/// (supply-groove edges, bore steps, a channel), two-phase, under a hot spot, against
/// central differences of re-solved generalised forces `(F_X, F_Y, ∬y dF_X, ∬y dF_Y)`.
#[test]
fn coefficients_under_a_hot_spot_match_finite_differences() {
    let j = every_face::<_, 48, 10>(fixtures::two_phase());
    let c = PLAIN_CLEARANCE;
    let mut k0 = kin(0.05 * c, -0.12 * c, OMEGA, T_FILM);
    k0.pose.gx = 0.05 * c / PLAIN_WIDTH;
    k0.pose.gy = -0.08 * c / PLAIN_WIDTH;
    k0.rate = PoseRate {
        vx: 0.01 * c * OMEGA,
        vy: -0.005 * c * OMEGA,
        wx: 0.005 * c * OMEGA / PLAIN_WIDTH,
        wy: 0.01 * c * OMEGA / PLAIN_WIDTH,
    };
    let opts = SolveOptions::default();
    let (mut s, mut ws) = boxed::<48, 10>();
    ws.set_temperature_field(&j.fluid, &hot_spot(&j.grid))
        .unwrap();
    let eta = ws.viscosity_field().unwrap();
    let (lo, hi) = eta
        .iter()
        .flatten()
        .fold((f64::MAX, 0.0f64), |(lo, hi), &v| (lo.min(v), hi.max(v)));
    println!("hot spot: viscosity {lo:.4e} to {hi:.4e} Pa s");
    let o = j.solve(&mut s, &mut ws, &k0, &opts).unwrap();
    assert!(
        o.fraction_min_interior < 0.95,
        "precondition: a cavitated zone ({})",
        o.fraction_min_interior
    );
    let an = j.coefficients(&s, &mut ws, &k0, &opts).unwrap();
    let fd_opts = SolveOptions {
        tolerance: FD_SOLVE_TOLERANCE,
        ..opts
    };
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
    let q_of = |o: &FilmOutput<f64>| [o.force[0], o.force[1], o.moment[1], -o.moment[0]];
    let mut fd = [[0.0; 8]; 4];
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
            let oq = j.solve(&mut sq, &mut ws, &kq, &fd_opts).unwrap();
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
    let matrix = |cf: &whirl_kernel::Coefficients<f64>| {
        let mut m = [[0.0; 8]; 4];
        for (a, row) in m.iter_mut().enumerate() {
            row[..4].copy_from_slice(&cf.stiffness[a]);
            row[4..].copy_from_slice(&cf.damping[a]);
        }
        m
    };
    let err = block_error(&matrix(&an), &fd);
    // The same pose without the field (the factors matter).
    ws.clear_temperature_field();
    let mut su = Box::new(FilmState::new(AMBIENT));
    j.solve(&mut su, &mut ws, &k0, &opts).unwrap();
    let uniform = j.coefficients(&su, &mut ws, &k0, &opts).unwrap();
    let effect = block_error(&matrix(&uniform), &matrix(&an));
    println!(
        "hot spot coefficients against differences: {err:.2e} (tolerance \
         {RTOL_COEFFICIENTS:.0e}); the field moves them by {effect:.2e}"
    );
    assert!(err < RTOL_COEFFICIENTS, "coefficient error {err:e}");
    assert!(effect > FIELD_EFFECT_MIN, "field effect {effect:e}");
}

/// The reference thrust bearing's coefficients in `(z, β_X, β_Y)` with a field hot at the
/// outer radius and towards each pad's trailing edge (the same field on every pad: they share
/// the workspace), against central differences of the re-solved bearing, each 3×3 matrix
/// judged against its largest entry (the polar form's metric with the faces' factors).
#[test]
fn thrust_coefficients_with_a_field_match_finite_differences() {
    const NX: usize = 16;
    const NY: usize = 7;
    let land_gap = 12e-6;
    let pads = ThrustPads::new(8, 10f64.to_radians(), 0.6, 25e-6, land_gap, 2e-4).unwrap();
    let boundary = Boundary {
        ambient_pressure: AMBIENT,
        supply_pressure: 3e5,
        edges: Edges::FreeDraining,
    };
    let t: Thrust<f64, TwoPhase<f64>, NX, NY> = Thrust::new(
        0.008,
        0.016,
        pads,
        fixtures::two_phase(),
        warm_oil(),
        boundary,
        true,
    )
    .unwrap();
    let omega = 6000.0;
    let k0 = ThrustKinematics {
        tilt: [2e-4, -1e-4],
        ..ThrustKinematics::steady(0.0, omega, T_FILM)
    };
    let mut field = uniform::<NX, NY>(T_FILM);
    for (i, fi) in field.iter_mut().enumerate() {
        for (j, v) in fi.iter_mut().enumerate() {
            *v = T_FILM + 3.0 * i as f64 + 5.0 * j as f64;
        }
    }
    let opts = SolveOptions::default();
    let mut s = vec![FilmState::new(AMBIENT); 8];
    let mut ws = Box::new(Workspace::new());
    ws.set_temperature_field(&t.film().fluid, &field).unwrap();
    let o = t.solve(&mut s, &mut ws, &k0, &opts).unwrap();
    let an = t.coefficients(&s, &mut ws, &k0, &opts).unwrap();
    let fd_opts = SolveOptions {
        tolerance: FD_SOLVE_TOLERANCE,
        ..opts
    };
    let hz = REL_STEP * land_gap;
    let hb = hz / 0.016;
    let steps = [hz, hb, hb, hz * omega, hb * omega, hb * omega];
    let mut fd = [[0.0; 6]; 3];
    for (q, &h) in steps.iter().enumerate() {
        let mut qf = [[0.0; 3]; 2];
        for (n, sign) in [1.0, -1.0].into_iter().enumerate() {
            let mut kq = k0;
            let d = sign * h;
            match q {
                0 => kq.axial += d,
                1 => kq.tilt[0] += d,
                2 => kq.tilt[1] += d,
                3 => kq.axial_rate += d,
                4 => kq.tilt_rate[0] += d,
                _ => kq.tilt_rate[1] += d,
            }
            let mut sq = s.clone();
            let oq = t.solve(&mut sq, &mut ws, &kq, &fd_opts).unwrap();
            assert_eq!(
                (oq.info.cavitated_nodes, oq.info.draining_edges),
                (o.info.cavitated_nodes, o.info.draining_edges),
                "precondition: the step {q} must not move a node across a kink"
            );
            qf[n] = [oq.axial_force, oq.moment[0], oq.moment[1]];
        }
        for a in 0..3 {
            fd[a][q] = -(qf[0][a] - qf[1][a]) / (2.0 * h);
        }
    }
    let mut worst: f64 = 0.0;
    for (m, off) in [(&an.stiffness, 0), (&an.damping, 3)] {
        let scale = (0..3)
            .flat_map(|a| (0..3).map(move |b| (a, b)))
            .fold(0.0f64, |s, (a, b)| s.max(fd[a][b + off].abs()));
        for a in 0..3 {
            for b in 0..3 {
                worst = worst.max((m[a][b] - fd[a][b + off]).abs() / scale);
            }
        }
    }
    println!("thrust coefficients with a field against differences: {worst:.2e}");
    assert!(
        worst < RTOL_COEFFICIENTS,
        "thrust coefficient error {worst:e}"
    );
}

// ---------------------------------------------------------------------------------------------
// 4. A uniform field at another temperature: the kinematics' temperature is unused.
// ---------------------------------------------------------------------------------------------

/// The other temperature, K (30 K above the kinematics'): the viscosity 0.41x, the two-phase
/// saturation pressure 9 % higher.
const T_OTHER: f64 = T_FILM + 30.0;
/// The uniform solves at the two temperatures must differ by more than this in force
/// (relative) and in the smallest lubricant fraction, so that the bitwise equality below
/// could fail: far above the solves' convergence noise (tolerance 1e-10), below the smallest
/// effect, the isoviscous film's through the solubility alone (measured: force 4.1e-4,
/// fraction 1.0e-3; with the exponential oil 1.2 and 2.4e-2).
const TEMPERATURE_EFFECT_MIN: f64 = 1e-5;

/// A cavitated two-phase film solved with a uniform field at [`T_OTHER`] and kinematics at
/// [`T_FILM`] against the same film solved without a field at `T_OTHER`, bitwise (solve,
/// coefficients, contents, fraction field). With the exponential oil both the viscosity and
/// the solubility differ between the two temperatures; with a constant viscosity only the
/// solubility does.
#[test]
fn uniform_field_at_another_temperature_is_the_solve_at_that_temperature() {
    let c = PLAIN_CLEARANCE;
    for (name, fluid) in [
        ("exponential oil", warm_oil()),
        ("isoviscous oil", fixtures::oil()),
    ] {
        let mut j = every_face::<_, 48, 10>(fixtures::two_phase());
        j.fluid = fluid;
        let k_film = kin(0.1 * c, -0.5 * c, OMEGA, T_FILM);
        let k_other = Kinematics {
            temperature: T_OTHER,
            ..k_film
        };
        let opts = SolveOptions::default();
        let (mut s0, mut w0) = boxed::<48, 10>();
        let (mut s1, mut w1) = boxed::<48, 10>();
        let (mut s2, mut w2) = boxed::<48, 10>();
        w1.set_temperature_field(&j.fluid, &uniform(T_OTHER))
            .unwrap();
        let o_other = j.solve(&mut s0, &mut w0, &k_other, &opts).unwrap();
        let o_field = j.solve(&mut s1, &mut w1, &k_film, &opts).unwrap();
        let o_film = j.solve(&mut s2, &mut w2, &k_film, &opts).unwrap();
        assert_bitwise(name, &o_other, &o_field);
        let c0 = j.coefficients(&s0, &mut w0, &k_other, &opts).unwrap();
        let c1 = j.coefficients(&s1, &mut w1, &k_film, &opts).unwrap();
        assert_bitwise(name, &c0, &c1);
        assert_bitwise(
            name,
            &j.fraction_field(&s0, T_OTHER),
            &j.fraction_field_in(&s1, &w1, T_FILM),
        );
        j.accept(&mut s0, &k_other, &Transient::QuasiStatic)
            .unwrap();
        j.accept_in(&mut s1, &w1, &k_film, &Transient::QuasiStatic)
            .unwrap();
        assert_bitwise(name, &s0.volume_prev, &s1.volume_prev);
        let force = |o: &FilmOutput<f64>| (o.force[0].powi(2) + o.force[1].powi(2)).sqrt();
        let d_force = (force(&o_film) - force(&o_other)).abs() / force(&o_other);
        let d_fraction = (o_film.fraction_min - o_other.fraction_min).abs();
        println!(
            "{name}: {T_FILM} K against {T_OTHER} K: force {d_force:.2e}, F_min {:.4} against \
             {:.4}",
            o_film.fraction_min, o_other.fraction_min
        );
        assert!(o_other.fraction_min < 0.9, "precondition: a cavitated film");
        assert!(d_force > TEMPERATURE_EFFECT_MIN && d_fraction > TEMPERATURE_EFFECT_MIN);
    }
}

/// The lubricant history of a film under a hot spot: [`Journal::accept_in`] stores each
/// node's content `h F(p, T)` at the node's own temperature, [`Journal::accept`] at the
/// kinematics' (their ratio is `F(p, T_node)/F(p, T_film)` node by node, to round-off), and
/// the two differ where the film is cavitated.
#[test]
fn accepted_contents_take_the_node_temperatures() {
    /// Ratio of two contents against the ratio of the fractions: a few roundings.
    const RTOL_CONTENT: f64 = 1e-14;
    let j = every_face::<_, 48, 10>(fixtures::two_phase());
    let c = PLAIN_CLEARANCE;
    let k = kin(0.1 * c, -0.5 * c, OMEGA, T_FILM);
    let field = hot_spot(&j.grid);
    let (mut s, mut ws) = boxed::<48, 10>();
    ws.set_temperature_field(&j.fluid, &field).unwrap();
    j.solve(&mut s, &mut ws, &k, &SolveOptions::default())
        .unwrap();
    let mut uniform_state = s.clone();
    j.accept_in(&mut s, &ws, &k, &Transient::QuasiStatic)
        .unwrap();
    j.accept(&mut uniform_state, &k, &Transient::QuasiStatic)
        .unwrap();
    let cav = j.cavitation;
    let mut largest: f64 = 0.0;
    for i in 0..48 {
        for jj in 0..10 {
            let p = s.pressure[i][jj];
            if cav.fraction(p, T_FILM).f == 0.0 {
                // An empty node (a drained edge extrapolated below zero pressure).
                assert_eq!(s.volume_prev[i][jj], 0.0);
                continue;
            }
            let expected = cav.fraction(p, field[i][jj]).f / cav.fraction(p, T_FILM).f;
            let ratio = s.volume_prev[i][jj] / uniform_state.volume_prev[i][jj];
            assert!(
                (ratio - expected).abs() <= RTOL_CONTENT * expected,
                "node ({i}, {jj})"
            );
            largest = largest.max((ratio - 1.0).abs());
        }
    }
    println!("contents at the node temperatures: up to {largest:.2e} off the uniform ones");
    assert!(largest > 1e-2, "the hot spot must reach the cavitated zone");
}

// ---------------------------------------------------------------------------------------------
// 5. Rejected fields.
// ---------------------------------------------------------------------------------------------

/// A temperature that is NaN, infinite, zero or negative is rejected with the field's name
/// and unit; a temperature outside the viscosity law's range (Vogel: `T + c ≤ 0`) with the
/// law's; and the workspace is left without a field (a solve is then bitwise the uniform
/// one), also when a valid field was set before.
#[test]
fn a_field_with_a_bad_temperature_is_rejected_by_name() {
    let j = every_face::<_, 24, 8>(fixtures::two_phase());
    let (mut s0, mut w0) = boxed::<24, 8>();
    let (mut s1, mut w1) = boxed::<24, 8>();
    let k = kin(0.0, -0.3 * PLAIN_CLEARANCE, OMEGA, T_FILM);
    let reference = j
        .solve(&mut s0, &mut w0, &k, &SolveOptions::default())
        .unwrap();
    let name = "temperature field (K)";
    for (bad, expected) in [
        (f64::NAN, ParamError::NonFinite(name)),
        (f64::INFINITY, ParamError::NonFinite(name)),
        (0.0, ParamError::NonPositive(name)),
        (-20.0, ParamError::NonPositive(name)),
    ] {
        let mut t = uniform::<24, 8>(T_FILM + 20.0);
        w1.set_temperature_field(&j.fluid, &t).unwrap();
        t[17][5] = bad;
        let e = w1.set_temperature_field(&j.fluid, &t).unwrap_err();
        assert_eq!(e, expected, "temperature {bad}");
        assert!(!w1.has_temperature_field() && w1.temperature_field().is_none());
        s1.reset();
        let o = j
            .solve(&mut s1, &mut w1, &k, &SolveOptions::default())
            .unwrap();
        assert_bitwise("after a rejected field", &reference, &o);
    }
    assert_eq!(
        format!("{}", ParamError::NonFinite(name)),
        "temperature field (K) must be a finite number"
    );
    // A Vogel law outside its range: T + c = 350 − 400 < 0.
    let vogel = Fluid {
        viscosity: Viscosity::Vogel {
            a: 5e-5,
            b: 900.0,
            c: -400.0,
        },
        ..warm_oil()
    };
    let e = w1
        .set_temperature_field(&vogel, &uniform(350.0))
        .unwrap_err();
    assert_eq!(e, ParamError::NonPositive("temperature + Vogel c (K)"));
    assert!(!w1.has_temperature_field());
}
