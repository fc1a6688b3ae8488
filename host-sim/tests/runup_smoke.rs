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
