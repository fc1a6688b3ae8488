//! Connecting channels of a floating ring (physics notes §3): Hagen-Poiseuille flow from the
//! outer film's supply groove into a film node, solved with the film as one Newton system.
//!
//! Independent checks: the resistance network of a linear (full) film, the oil balance of a
//! channel-fed two-phase film, and the consistency of the coefficients with finite
//! differences when channels feed the film. Measured values are printed
//! (`cargo test --test kernel film_channels -- --nocapture`).

use core::f64::consts::{PI, TAU};
use whirl_kernel::fixtures::{self, AMBIENT, PLAIN_CLEARANCE, PLAIN_RADIUS, PLAIN_WIDTH};
use whirl_kernel::{
    AxialGroove, Boundary, Cavitation, Channel, Edges, FilmOutput, FilmState, Gap, Grid, Grooved,
    HalfSommerfeld, Journal, Kinematics, NotFed, ParamError, PlainBore, Pose, SolveOptions,
    TwoPhase, Workspace,
};

const OMEGA: f64 = 6000.0 / 60.0 * TAU;
const T_FILM: f64 = fixtures::TEMPERATURE;
const P_SUPPLY: f64 = 3.0e5;
const NX: usize = 48;
const NY: usize = 11;

fn kin(ex: f64, ey: f64) -> Kinematics<f64> {
    Kinematics::steady(
        Pose {
            ex,
            ey,
            gx: 0.0,
            gy: 0.0,
        },
        OMEGA,
        T_FILM,
    )
}

fn boundary(edges: Edges) -> Boundary<f64> {
    Boundary {
        ambient_pressure: AMBIENT,
        supply_pressure: P_SUPPLY,
        edges,
    }
}

fn solve<C: Cavitation<f64>>(j: &Journal<f64, C, NX, NY>, k: &Kinematics<f64>) -> FilmOutput<f64> {
    let mut s = Box::new(FilmState::new(AMBIENT));
    let mut ws = Box::new(Workspace::new());
    j.solve(&mut s, &mut ws, k, &SolveOptions::default())
        .unwrap()
}

fn grid() -> Grid<f64, NX, NY> {
    Grid::new(PLAIN_RADIUS, PLAIN_WIDTH).unwrap()
}

/// Node of the mouth used below: cell 12 (θ = 12.5 Δθ), mid-width node 5 (y = 0).
const MOUTH_I: usize = 12;
const MOUTH_J: usize = 5;

fn mouth_angle() -> f64 {
    (MOUTH_I as f64 + 0.5) * TAU / NX as f64
}

/// A supply hole at the mouth node (no added depth), narrower than the kernel resolves a
/// groove edge (1/256 of a cell): the node alone is held at the supply pressure, the
/// Dirichlet row the network identity compares with.
fn hole() -> [AxialGroove<f64>; 1] {
    [AxialGroove {
        centre: mouth_angle(),
        span: 1e-3 * TAU / NX as f64,
        length: 1e-3 * PLAIN_WIDTH / (NY - 1) as f64,
        depth: 0.0,
    }]
}

/// Relative tolerance of the network identity: the film is linear (full film), so the
/// identity holds to the solver's residual (1e-10 of the flux scale) amplified by the
/// conditioning of three separate solves.
const RTOL_NETWORK: f64 = 1e-7;

/// A full (half-Sommerfeld, all pressures above ambient) film is linear in p, so the node at
/// the channel mouth sees the film as a driving-point resistance `R_f` in series with the
/// channel's `R_c = 8 η L/(π r⁴)`: with `p₀` the node's pressure without any source and
/// `Q_h` the flow of a supply hole held at `p_s` on that node, `R_f = (p_s − p₀)/Q_h`, and the
/// channel must carry `Q_c = (p_s − p₀)/(R_c + R_f)`. Three solves by different code paths
/// (no source; a Dirichlet row; the channel's source term) must satisfy that identity.
#[test]
fn channel_in_series_with_a_linear_film_obeys_the_resistance_network() {
    let bore = PlainBore::new(PLAIN_CLEARANCE).unwrap();
    let oil = fixtures::oil::<f64>();
    let b = boundary(Edges::Ambient);
    // Centred and not rotating: no hydrodynamic pressure, p ≥ ambient everywhere, so the
    // half-Sommerfeld film is a full, linear film. (With rotation the Gümbel clamp would
    // make it nonlinear.)
    let k = Kinematics::steady(Pose::default(), 0.0, T_FILM);
    let plain = Journal::<f64, _, NX, NY>::new(grid(), &bore, HalfSommerfeld, oil, b).unwrap();
    let mut s0 = Box::new(FilmState::new(AMBIENT));
    let mut ws = Box::new(Workspace::new());
    plain
        .solve(&mut s0, &mut ws, &k, &SolveOptions::default())
        .unwrap();
    let p0 = s0.pressure[MOUTH_I][MOUTH_J];
    let h = hole();
    let holed = Journal::<f64, _, NX, NY>::new(
        grid(),
        &Grooved { bore, grooves: &h },
        HalfSommerfeld,
        oil,
        b,
    )
    .unwrap();
    let q_hole = solve(&holed, &k).supply_flow;
    let r_film = (P_SUPPLY - p0) / q_hole;
    let eta = oil.viscosity.at(T_FILM);
    for (radius, length) in [(0.1e-3, 3e-3), (0.3e-3, 3e-3), (1.5e-3, 2e-3)] {
        let ch = Channel {
            angle: mouth_angle(),
            axial_position: 0.0,
            radius,
            length,
        };
        let fed =
            Journal::<f64, _, NX, NY>::with_channels(grid(), &bore, HalfSommerfeld, oil, b, &[ch])
                .unwrap();
        let out = solve(&fed, &k);
        let r_channel = 8.0 * eta * length / (PI * radius.powi(4));
        let expected = (P_SUPPLY - p0) / (r_channel + r_film);
        let err = (out.channel_flow - expected).abs() / expected;
        println!(
            "r_b {radius:.1e} m, L {length:.1e} m: R_c/R_f = {:.3e}, Q = {:.6e} m^3/s \
             (network {expected:.6e}), rel. error {err:.1e}, balance {:.1e}",
            r_channel / r_film,
            out.channel_flow,
            out.mass_balance_error
        );
        assert!(err < RTOL_NETWORK, "network identity off by {err:e}");
        assert!((out.channel_flows[0] - out.channel_flow).abs() <= 1e-15 * expected);
        assert!(out.mass_balance_error < 1e-8);
        assert_eq!(out.supply_flow, 0.0, "no groove is held at supply pressure");
    }
}

/// Seed-like inner film of a semi-floating ring: plain bore with three shallow grooves at the
/// channel mouths (not held at supply pressure), three channels from the 3 bar outer groove,
/// free-draining edges, two-phase cavitation.
fn channel_fed_two_phase() -> Journal<f64, TwoPhase<f64>, NX, NY> {
    let mouths = [PI / 6.0, 5.0 * PI / 6.0, 3.0 * PI / 2.0];
    let grooves = mouths.map(|c| AxialGroove {
        centre: c,
        span: 0.25,
        length: 0.3 * PLAIN_WIDTH,
        depth: 1e-4,
    });
    let gap = NotFed(Grooved {
        bore: PlainBore::new(PLAIN_CLEARANCE).unwrap(),
        grooves: &grooves,
    });
    assert!(!gap.fed(mouths[0], 0.0));
    let channels = mouths.map(|a| Channel {
        angle: a,
        axial_position: 0.0,
        radius: 0.75e-3,
        length: 4e-3,
    });
    Journal::with_channels(
        grid(),
        &gap,
        fixtures::two_phase(),
        fixtures::oil(),
        boundary(Edges::FreeDraining),
        &channels,
    )
    .unwrap()
}

/// Steady oil balance of a film fed only through channels: what the channels bring in leaves
/// over the edges (storage zero), to the solver tolerance.
const RTOL_OIL_BALANCE: f64 = 1e-8;

#[test]
fn channel_fed_two_phase_film_balances_its_oil() {
    let j = channel_fed_two_phase();
    for eps in [0.0, 0.3, 0.6, 0.8] {
        let out = solve(
            &j,
            &kin(0.1 * eps * PLAIN_CLEARANCE, -eps * PLAIN_CLEARANCE),
        );
        let sum: f64 = out.channel_flows.iter().sum();
        let rel = (out.channel_flow - out.side_flow).abs() / out.side_flow.abs();
        println!(
            "eps {eps}: channels {:.4e} m^3/s ({:.3e} {:.3e} {:.3e}), side {:.4e}, \
             F_min {:.3}, p_max {:.3e} Pa, balance {:.1e}",
            out.channel_flow,
            out.channel_flows[0],
            out.channel_flows[1],
            out.channel_flows[2],
            out.side_flow,
            out.fraction_min,
            out.p_max,
            out.mass_balance_error
        );
        assert!(out.side_flow > 0.0, "oil leaves over the edges");
        assert!(rel < RTOL_OIL_BALANCE, "channels vs side flow {rel:e}");
        assert!(out.mass_balance_error < RTOL_OIL_BALANCE);
        assert!((sum - out.channel_flow).abs() <= 1e-12 * out.channel_flow.abs());
        assert!(out.channel_flows[3..].iter().all(|&q| q == 0.0));
        if eps == 0.0 {
            // Centred: the three channels are alike up to the grid's placement of the mouths
            // (cells 4, 20 and 36 of 48 are exactly 120 degrees apart).
            let spread = (out.channel_flows[0] - out.channel_flows[1])
                .abs()
                .max((out.channel_flows[0] - out.channel_flows[2]).abs());
            assert!(spread < 1e-6 * out.channel_flow.abs(), "spread {spread:e}");
        }
    }
}

/// Central-difference step (fraction of the clearance) and tolerance: as the kernel's
/// coefficient tests in film_properties.rs (same discrete force, tighter solves).
const REL_STEP: f64 = 1e-5;
const RTOL_COEFFICIENTS: f64 = 1e-6;

/// The channels' source terms enter the Newton Jacobian the coefficients are solved with:
/// the stiffness must still be the derivative of the nonlinear force.
#[test]
fn coefficients_of_a_channel_fed_film_match_finite_differences() {
    let j = channel_fed_two_phase();
    let k0 = kin(0.05 * PLAIN_CLEARANCE, -0.4 * PLAIN_CLEARANCE);
    let opts = SolveOptions::default();
    let mut s = Box::new(FilmState::new(AMBIENT));
    let mut ws = Box::new(Workspace::new());
    let base = j.solve(&mut s, &mut ws, &k0, &opts).unwrap();
    let coef = j.coefficients(&s, &mut ws, &k0, &opts).unwrap();
    let tight = SolveOptions {
        tolerance: 1e-13,
        ..opts
    };
    let step = REL_STEP * PLAIN_CLEARANCE;
    let mut err: f64 = 0.0;
    let mut scale: f64 = 0.0;
    for q in 0..2 {
        let mut f = [[0.0; 2]; 2];
        for (n, sign) in [1.0, -1.0].into_iter().enumerate() {
            let mut kq = k0;
            if q == 0 {
                kq.pose.ex += sign * step;
            } else {
                kq.pose.ey += sign * step;
            }
            let mut sq = s.clone();
            let o = j.solve(&mut sq, &mut ws, &kq, &tight).unwrap();
            assert_eq!(
                (o.info.cavitated_nodes, o.info.draining_edges),
                (base.info.cavitated_nodes, base.info.draining_edges),
                "precondition: no node crosses a kink"
            );
            f[n] = o.force;
        }
        for (a, row) in coef.stiffness.iter().take(2).enumerate() {
            let fd = -(f[0][a] - f[1][a]) / (2.0 * step);
            scale = scale.max(fd.abs());
            err = err.max((row[q] - fd).abs());
        }
    }
    let rel = err / scale;
    println!("channel-fed film: stiffness vs central differences, relative error {rel:.2e}");
    assert!(rel < RTOL_COEFFICIENTS, "{rel:e}");
}

#[test]
fn bad_channels_are_refused_with_their_field() {
    let bore = PlainBore::new(PLAIN_CLEARANCE).unwrap();
    let ok = Channel {
        angle: 1.0,
        axial_position: 0.0,
        radius: 1e-3,
        length: 3e-3,
    };
    let build = |gap: &dyn Fn() -> Result<Journal<f64, HalfSommerfeld, NX, NY>, ParamError>| {
        gap().map(|_| ()).unwrap_err().to_string()
    };
    let with = |chs: &[Channel<f64>]| {
        let chs = chs.to_vec();
        move || {
            Journal::<f64, _, NX, NY>::with_channels(
                grid(),
                &bore,
                HalfSommerfeld,
                fixtures::oil(),
                boundary(Edges::Ambient),
                &chs,
            )
        }
    };
    let e = build(&with(&[Channel { radius: 0.0, ..ok }]));
    assert!(e.contains("channel radius (m)"), "{e}");
    let e = build(&with(&[Channel { length: -1.0, ..ok }]));
    assert!(e.contains("channel length (m)"), "{e}");
    let e = build(&with(&[Channel {
        axial_position: PLAIN_WIDTH,
        ..ok
    }]));
    assert!(e.contains("channel axial position"), "{e}");
    let e = build(&with(&[ok, ok]));
    assert!(e.contains("two channel mouths"), "{e}");
    let e = build(&with(&[ok; 9]));
    assert!(e.contains("number of channels"), "{e}");
    // A mouth inside a groove held at supply pressure.
    let h = hole();
    let e = Journal::<f64, _, NX, NY>::with_channels(
        grid(),
        &Grooved { bore, grooves: &h },
        HalfSommerfeld,
        fixtures::oil(),
        boundary(Edges::Ambient),
        &[Channel {
            angle: mouth_angle(),
            ..ok
        }],
    )
    .map(|_| ())
    .unwrap_err()
    .to_string();
    assert!(e.contains("inside a supply groove"), "{e}");
}
