//! Run-up end to end on a short ramp: static equilibrium carries the weight, the integrator
//! advances without step collapse, and the recorded motion stays inside the clearance.

use std::path::Path;
use whirl_sim::runup::{RunUp, RunUpCase};

fn jeffcott(duration: f64) -> (RunUpCase, whirl_sim::rotor::RotorConfig) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/jeffcott.toml");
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
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/jeffcott.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    let a = text.find("[speed]").unwrap();
    let b = a + text[a..].find("\n[").unwrap_or(text.len() - a);
    let with = |speed: &str| {
        let mut t = text.clone();
        t.replace_range(a..b, speed);
        let mut c = RunUpCase::from_toml(&t).unwrap();
        c.rotor_file = c.rotor_file.map(|f| {
            Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("../examples")
                .join(f)
        });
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
