//! Run-up end to end on a short ramp: static equilibrium carries the weight, the integrator
//! advances without step collapse, and the recorded motion stays inside the clearance.

use std::path::Path;

use crate::support::{example, example_text, examples_dir};
use whirl_sim::runup::{RunUp, RunUpCase};

fn jeffcott(duration: f64) -> (RunUpCase, whirl_sim::rotor::RotorConfig) {
    let path = example("jeffcott.toml");
    let (mut case, rotor) = RunUpCase::from_file(&path).unwrap();
    case.speed.duration = duration;
    (case, rotor)
}

/// At the start speed the films carry the rotor's weight: the static equilibrium's vertical
/// film forces add up to m g (the linear end bearings of the rotor file were replaced by the
/// films, so nothing else carries it). Tolerance: the equilibrium converges to 1e-9 of the
/// clearance in displacement, far below 0.1 % in force.
#[test]
fn static_equilibrium_carries_the_weight() {
    const RTOL_WEIGHT: f64 = 1e-3;
    let (case, rotor_cfg) = jeffcott(0.01);
    let rotor = rotor_cfg.build().unwrap();
    assert!(
        rotor.bearings().is_empty(),
        "film nodes' linear bearings must be dropped"
    );
    let run = RunUp::new(&case, &rotor_cfg).unwrap();
    let s = run.sample();
    let fy: f64 = s.films.iter().map(|f| f.force[1]).sum();
    let weight = rotor.total_mass() * whirl_sim::rotor::STANDARD_GRAVITY;
    assert!(
        (fy - weight).abs() < RTOL_WEIGHT * weight,
        "films carry {fy} N of {weight} N"
    );
    for f in &s.films {
        assert!(f.eccentricity > 0.0 && f.eccentricity < 1.0);
        assert!(f.position[1] < 0.0, "journal sinks under gravity");
    }
}

#[test]
fn short_ramp_integrates_and_stays_in_the_clearance() {
    let (case, rotor_cfg) = jeffcott(0.02);
    let mut run = RunUp::new(&case, &rotor_cfg).unwrap();
    while run.time() < run.end_time() * (1.0 - 1e-12) {
        run.step().unwrap();
        for f in &run.sample().films {
            assert!(f.eccentricity < 1.0 && f.eccentricity.is_finite());
        }
    }
    let st = run.stats();
    assert!(st.steps > 10, "{st:?}");
    assert!(st.rejected_steps < st.steps, "{st:?}");
}

/// A speed table drives the run: the recorded speed follows the piecewise-linear table at
/// every accepted step (the steps end on its breakpoints), and bad tables are refused with
/// the key.
#[test]
fn speed_table_drives_the_run() {
    let text = example_text("jeffcott.toml");
    let a = text.find("[speed]").unwrap();
    let b = a + text[a..].find("\n[").unwrap_or(text.len() - a);
    let with = |speed: &str| {
        let mut t = text.clone();
        t.replace_range(a..b, speed);
        let mut c = RunUpCase::from_toml(&t).unwrap();
        c.rotor_file = c.rotor_file.map(|f| examples_dir().join(f));
        c
    };
    let case = with("[speed]\ntable = [[0.0, 2000.0], [0.02, 3000.0], [0.04, 3000.0]]\n");
    assert_eq!(
        (case.speed.min_rpm, case.speed.max_rpm, case.speed.duration),
        (2000.0, 3000.0, 0.04)
    );
    let rotor = case.rotor(Path::new(".")).unwrap();
    let mut run = RunUp::new(&case, &rotor).unwrap();
    let mut last = 0.0;
    while run.time() < run.end_time() * (1.0 - 1e-12) {
        run.step().unwrap();
        let s = run.sample();
        let expected = if s.time <= 0.02 {
            2000.0 + 1000.0 * s.time / 0.02
        } else {
            3000.0
        };
        assert!(
            (s.speed_rpm - expected).abs() < 1e-9 * expected,
            "{} at {}",
            s.speed_rpm,
            s.time
        );
        last = s.time;
    }
    assert!((last - 0.04).abs() < 1e-12);
    for (speed, key) in [
        ("[speed]\ntable = [[0.0, 2000.0]]\n", "speed.table"),
        (
            "[speed]\ntable = [[0.1, 2000.0], [0.2, 3000.0]]\n",
            "speed.table",
        ),
        (
            "[speed]\ntable = [[0.0, 2000.0], [0.0, 3000.0]]\n",
            "speed.table[1]",
        ),
        (
            "[speed]\ntable = [[0.0, 2000.0], [0.1, -3.0]]\n",
            "speed.table[1]",
        ),
        (
            "[speed]\nmax_rpm = 5.0\ntable = [[0.0, 2000.0], [0.1, 3000.0]]\n",
            "speed.table",
        ),
    ] {
        let c = with(speed);
        let e = c.validate(100).unwrap_err().to_string();
        assert!(e.contains(key), "{key}: {e}");
    }
}

/// The speed-dependent axial load is carried by the rotor's axial support: at the static
/// start the reference turbocharger (thrust bearing k_zz = 2e8 N/m in its rotor file) sits
/// at z = F(min speed)/k_zz (the axial DOF is uncoupled from the lateral ones in the linear
/// rotor, so this is exact up to the equilibrium's convergence).
#[test]
fn axial_load_table_is_carried_by_the_thrust_bearing() {
    let examples = examples_dir();
    let mut text = example_text("turbocharger_journal.toml");
    text.push_str("\n[axial_load]\ntable = [[2000.0, 100.0], [6000.0, 300.0], [40000.0, 900.0]]\n");
    let mut case = RunUpCase::from_toml(&text).unwrap();
    for f in &mut case.film {
        (f.grid.nx, f.grid.ny) = (32, 8);
    }
    case.validate(100).unwrap();
    let rotor = case.rotor(&examples).unwrap();
    let a = case.axial_load.as_ref().unwrap();
    // 4000 rpm lies halfway between the first two points.
    assert_eq!(a.force(4000.0), 200.0);
    assert_eq!(a.force(1000.0), 100.0);
    assert_eq!(a.force(50000.0), 900.0);
    let run = RunUp::new(&case, &rotor).unwrap();
    let z = run.sample().axial;
    println!(
        "axial displacement at 4000 rpm: {z:.6e} m (F/k = {:.6e} m)",
        200.0 / 2e8
    );
    assert!((z - 200.0 / 2e8).abs() < 1e-9 * 200.0 / 2e8);
    let mut bad = case.clone();
    bad.axial_load.as_mut().unwrap().table[1][0] = 1000.0;
    let e = bad.validate(100).unwrap_err().to_string();
    assert!(e.contains("axial_load.table[1]"), "{e}");
}

/// With thrust faces in place of the rotor file's axial spring (the reference turbocharger's
/// thrust ring "+z" and auxiliary bearing "-z"), the speed-dependent axial load is carried by
/// their films: at the static start the faces' axial forces on the rotor balance the load
/// (the "+z" face's force counts +, the "-z" face's −), and the rotor has moved towards the
/// face that carries it.
#[test]
fn axial_load_table_is_carried_by_the_thrust_films() {
    /// The static equilibrium's residual: its step tolerance 1e-9 of the land gap times the
    /// faces' axial stiffness (~1e8 N/m) against a 200 N load.
    const BALANCE_RTOL: f64 = 1e-6;
    let examples = examples_dir();
    let mut text = example_text("turbocharger.toml");
    // Pointing to -z, as the compressor's thrust does: the "+z" face (thrust ring) carries it.
    text.push_str("\n[axial_load]\ntable = [[2000.0, -100.0], [6000.0, -300.0]]\n");
    let mut case = RunUpCase::from_toml(&text).unwrap();
    for f in &mut case.film {
        (f.grid.nx, f.grid.ny) = (32, 8);
    }
    for t in &mut case.thrust {
        t.grid.per_pad = [8, 6];
    }
    let rotor = case.rotor(&examples).unwrap();
    // The thrust faces replaced the rotor file's tilt and axial springs at node 3.
    let b = rotor.bearing.iter().find(|b| b.node == 3).unwrap();
    assert_eq!((b.kzz, b.tilt_stiffness), (0.0, 0.0));
    let run = RunUp::new(&case, &rotor).unwrap();
    let s = run.sample();
    let names = run.film_names();
    let force = |name: &str| {
        let k = names.iter().position(|n| n == name).unwrap();
        s.films[k].force[0]
    };
    let (f_ring, f_aux) = (force("thrust_ring"), force("auxiliary"));
    let net = f_ring - f_aux;
    println!(
        "at 4000 rpm: thrust ring {f_ring:.3} N, auxiliary {f_aux:.3} N, net {net:.4} N against 200 N; z = {:.4e} m",
        s.axial
    );
    assert!((net - 200.0).abs() <= BALANCE_RTOL * 200.0, "net {net} N");
    assert!(s.axial < 0.0 && f_ring > f_aux);
}
