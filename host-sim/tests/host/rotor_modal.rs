//! Modal reduction and Campbell diagram on the example rotors: Craig-Bampton against the
//! unreduced model, reduced-matrix properties, speed-dependent bearings, mode tracking and
//! critical speeds.

use crate::support::example;
use whirl_sim::config::ModesCase;
use whirl_sim::rotor::{
    LinearBearing, ModalOptions, NodeId, RAD_PER_S_PER_RPM, ReducedRotor, Reduction, Rotor, Whirl,
    campbell, modal,
};

/// Default reduction (4 modes + 24 fixed-interface modes) against the full model: the reported
/// modes lie far below the highest kept fixed-interface mode, so the truncation error is
/// ~ (f / f_cut)^2 x static correction: measured < 1e-7 on both examples. An eigenvalue
/// error of `eps |lambda|` moves the log decrement by up to `2 pi eps` (absolute), which is
/// how the log decrements are compared.
const RTOL_REDUCTION: f64 = 1e-6;

fn case(name: &str) -> (Rotor, Vec<f64>, usize) {
    let text = std::fs::read_to_string(example(name)).unwrap();
    let c = ModesCase::from_toml(name, &text).unwrap();
    (
        c.rotor().build().unwrap(),
        c.speeds().unwrap(),
        c.analysis.modes,
    )
}

#[test]
fn craig_bampton_matches_the_full_model_on_the_examples() {
    for name in ["jeffcott_rotor.toml", "turbocharger_rotor.toml"] {
        let (rotor, speeds, modes) = case(name);
        let reduced = ModalOptions::new(modes);
        let full = ModalOptions {
            modes,
            reduction: Reduction::Full,
        };
        let mut worst: f64 = 0.0;
        for &s in speeds.iter().step_by(4) {
            let (a, b) = (
                modal(&rotor, s, &reduced).unwrap(),
                modal(&rotor, s, &full).unwrap(),
            );
            assert_eq!(a.modes.len(), b.modes.len());
            for (ma, mb) in a.modes.iter().zip(&b.modes) {
                let err = ma.frequency_hz / mb.frequency_hz - 1.0;
                // (No one-sided Ritz bound: damping and gyroscopic coupling break it.)
                worst = worst.max(err.abs());
                assert!(
                    (ma.log_dec - mb.log_dec).abs()
                        < core::f64::consts::TAU * RTOL_REDUCTION + 1e-4 * mb.log_dec.abs(),
                    "{name}: log dec {} vs {} at {} Hz",
                    ma.log_dec,
                    mb.log_dec,
                    mb.frequency_hz
                );
                if s > 0.0 {
                    assert_eq!(ma.whirl, mb.whirl, "{name} at {s} rad/s");
                }
            }
        }
        println!("{name}: worst relative frequency difference reduced vs full {worst:.2e}");
        assert!(worst < RTOL_REDUCTION, "{name}: {worst:e}");
    }
}

#[test]
fn reduced_matrices_keep_structure_and_rigid_body_motion() {
    let (rotor, _, _) = case("turbocharger_rotor.toml");
    let nodes: Vec<NodeId> = rotor.bearings().iter().map(|b| b.node).collect();
    let red = ReducedRotor::craig_bampton(&rotor, &nodes, 12).unwrap();
    let n = red.n_reduced();
    // 3 boundary nodes (thrust ring, two journals) x 4 + axial + 12 modes.
    assert_eq!(n, 3 * 4 + 1 + 12);
    let (m, k, g) = (red.mass(), red.stiffness(), red.gyroscopic());
    let scale = |a: whirl_sim::rotor::faer::MatRef<'_, f64>| {
        (0..n)
            .flat_map(|i| (0..n).map(move |j| (i, j)))
            .fold(0.0_f64, |x, (i, j)| x.max(a[(i, j)].abs()))
    };
    for i in 0..n {
        for j in 0..n {
            assert!((m[(i, j)] - m[(j, i)]).abs() <= 1e-12 * scale(m));
            assert!((k[(i, j)] - k[(j, i)]).abs() <= 1e-12 * scale(k));
            assert!((g[(i, j)] + g[(j, i)]).abs() <= 1e-12 * scale(g));
        }
    }
    // Boundary DOF are physical: expanding a unit boundary coordinate gives that DOF exactly.
    let [x, ..] = red.node_dofs(NodeId(5)).unwrap();
    let mut q = vec![0.0; n];
    q[x] = 1.0;
    let full = red.expand(&q);
    assert_eq!(full[rotor.node_dofs(NodeId(5))[0]], 1.0);
    assert_eq!(full[rotor.node_dofs(NodeId(9))[0]], 0.0);
    // Total mass survives the reduction: unit x translation of all boundary nodes is the rigid
    // translation (static constraint modes are exact for rigid motion).
    let mut t = vec![0.0; n];
    for nd in &nodes {
        t[red.node_dofs(*nd).unwrap()[0]] = 1.0;
    }
    let rigid = red.expand(&t);
    for i in 0..rotor.n_nodes() {
        let [xi, yi, txi, tyi] = rotor.node_dofs(NodeId(i as u16));
        assert!(
            (rigid[xi] - 1.0).abs() < 1e-9
                && rigid[yi].abs() < 1e-12
                && rigid[txi].abs() < 1e-9
                && rigid[tyi].abs() < 1e-9
        );
    }
    let mass: f64 = (0..n)
        .map(|i| (0..n).map(|j| t[i] * m[(i, j)] * t[j]).sum::<f64>())
        .sum();
    assert!((mass / rotor.total_mass() - 1.0).abs() < 1e-10, "{mass}");
    // A bearing on a node that is not a boundary node is refused.
    let red2 = ReducedRotor::craig_bampton(&rotor, &[NodeId(5)], 8).unwrap();
    let mut kk = whirl_sim::rotor::faer::Mat::<f64>::zeros(red2.n_reduced(), red2.n_reduced());
    let mut cc = kk.clone();
    assert!(
        red2.add_bearings_into(&rotor, 0.0, kk.as_mut(), cc.as_mut())
            .is_err()
    );
}

#[test]
fn turbocharger_campbell_tracks_modes_and_finds_critical_speeds() {
    let (rotor, speeds, modes) = case("turbocharger_rotor.toml");
    let c = campbell(&rotor, &speeds, &ModalOptions::new(modes)).unwrap();
    assert_eq!(c.results.len(), speeds.len());
    // Every critical speed: the crossing track is forward and brackets the 1x line.
    assert!(!c.critical_speeds.is_empty());
    for cs in &c.critical_speeds {
        let t = &c.tracks[cs.track];
        assert_eq!(c.track_whirl(t), Whirl::Forward);
        let f_at = |k: usize| {
            t.points
                .iter()
                .find(|p| p.0 == k)
                .map(|&(k, m)| c.results[k].modes[m].frequency_hz)
        };
        let k = speeds.iter().position(|&s| s > cs.speed).unwrap();
        let (f0, f1) = (f_at(k - 1).unwrap(), f_at(k).unwrap());
        let (h0, h1) = (
            f0 - speeds[k - 1] / core::f64::consts::TAU,
            f1 - speeds[k] / core::f64::consts::TAU,
        );
        assert!(
            h0 * h1 <= 0.0,
            "the track crosses 1x between the bracketing speeds"
        );
        println!("critical speed {:.0} rpm", cs.speed / RAD_PER_S_PER_RPM);
    }
    // Gyroscopics: along every track that is forward at the top speed, the frequency at the top
    // speed is not below the one at rest; backward tracks the opposite.
    for t in &c.tracks {
        if t.points.len() < speeds.len() {
            continue;
        }
        let (first, last) = (t.points[0], *t.points.last().unwrap());
        let f0 = c.results[first.0].modes[first.1].frequency_hz;
        let f1 = c.results[last.0].modes[last.1].frequency_hz;
        match c.results[last.0].modes[last.1].whirl {
            Whirl::Forward => assert!(f1 >= f0 * (1.0 - 1e-9), "forward track {f0} -> {f1}"),
            Whirl::Backward => assert!(f1 <= f0 * (1.0 + 1e-9), "backward track {f0} -> {f1}"),
        }
    }
}

#[test]
fn speed_dependent_bearing_is_interpolated_in_the_modal_analysis() {
    let (rotor, _, _) = case("jeffcott_rotor.toml");
    let mut bearings: Vec<LinearBearing> = rotor.bearings().to_vec();
    // Stiffness doubles between 0 and 10000 rpm; at 5000 rpm the analysis must see 1.5x.
    for b in &mut bearings {
        b.speeds = vec![0.0, 10_000.0 * RAD_PER_S_PER_RPM];
        let k0 = b.stiffness[0];
        b.stiffness = vec![k0, [[2.0 * k0[0][0], 0.0], [0.0, 2.0 * k0[1][1]]]];
        b.damping = vec![b.damping[0]; 2];
    }
    let table = Rotor::new(
        rotor.elements().to_vec(),
        rotor.disks().to_vec(),
        bearings.clone(),
        vec![],
    )
    .unwrap();
    let mut fixed = bearings.clone();
    for b in &mut fixed {
        let k = [
            [1.5 * b.stiffness[0][0][0], 0.0],
            [0.0, 1.5 * b.stiffness[0][1][1]],
        ];
        *b = LinearBearing::constant(b.node, k, b.damping[0]);
    }
    let constant = Rotor::new(
        rotor.elements().to_vec(),
        rotor.disks().to_vec(),
        fixed,
        vec![],
    )
    .unwrap();
    let s = 5000.0 * RAD_PER_S_PER_RPM;
    let opts = ModalOptions::new(4);
    let (a, b) = (
        modal(&table, s, &opts).unwrap(),
        modal(&constant, s, &opts).unwrap(),
    );
    for (ma, mb) in a.modes.iter().zip(&b.modes) {
        assert!((ma.frequency_hz / mb.frequency_hz - 1.0).abs() < 1e-10);
    }
    // At rest the table gives the original bearings, and the interpolated stiffness is
    // visible in the frequencies (the check above could not pass by accident).
    let (r0, t0) = (
        modal(&rotor, 0.0, &opts).unwrap(),
        modal(&table, 0.0, &opts).unwrap(),
    );
    assert!((r0.modes[0].frequency_hz / t0.modes[0].frequency_hz - 1.0).abs() < 1e-10);
    let original = modal(&rotor, s, &opts).unwrap();
    assert!(
        a.modes[0].frequency_hz > original.modes[0].frequency_hz * (1.0 + 1e-4),
        "stiffer bearings at speed"
    );
}
