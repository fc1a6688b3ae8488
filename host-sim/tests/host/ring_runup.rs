//! Floating rings in the run-up (physics notes §3, §7): the reference turbocharger on
//! semi-floating rings (examples/turbocharger.toml) at the reduced 32 × 8 grid.
//!
//! Checked: the oil balance of every ring bearing along the run (outer groove + channels =
//! side leakage + storage of both films, to the film solver's tolerance); a semi-floating ring
//! pressed onto the housing is held by its contact without chatter or step-size collapse; a
//! full-floating ring keeps the speed of its torque balance when the shaft speed is constant.
//! Measured values are printed
//! (`cargo test -p whirl-sim --test host ring_runup -- --nocapture`).

use crate::support::{example_text, examples_dir};
use whirl_sim::runup::{RunUp, RunUpCase};

/// The reference case with `edits` (old, new) applied, at 32 × 8, from `min_rpm` to
/// `max_rpm` over `duration` s.
fn case(
    edits: &[(&str, &str)],
    min_rpm: f64,
    max_rpm: f64,
    duration: f64,
) -> (RunUpCase, whirl_sim::rotor::RotorConfig) {
    let examples = examples_dir();
    let mut text = example_text("turbocharger.toml");
    for (old, new) in edits {
        assert!(text.contains(old), "example lacks `{old}`");
        text = text.replace(old, new);
    }
    let mut c = RunUpCase::from_toml(&text).unwrap();
    for f in &mut c.film {
        (f.grid.nx, f.grid.ny) = (32, 8);
    }
    for t in &mut c.thrust {
        t.grid.per_pad = [8, 6];
    }
    c.speed.min_rpm = min_rpm;
    c.speed.max_rpm = max_rpm;
    c.speed.duration = duration;
    c.integration.rtol = 1e-3;
    c.integration.atol = 1e-3;
    let rotor = c.rotor(&examples).unwrap();
    (c, rotor)
}

/// Oil balance of one ring bearing at one step: the film solves close their balances to
/// ~1e-12 of the flow scale (the Newton tolerance 1e-10 of the flux scale, which the Couette
/// throughput dominates); the sum over two films inherits that.
const RTOL_OIL_BALANCE: f64 = 1e-8;

/// Pressed onto the housing, the ring must stay in contact: its outer film below the onset
/// film (2 µm) and above half of it (the contact does not yield under the load).
const CONTACT_BAND_M: (f64, f64) = (1.0e-6, 2.0e-6);
/// Rejected steps, at most this fraction of the accepted ones (chatter on the contact would
/// reject most steps: before the step's Newton iteration re-linearised the films on slow
/// contraction, this case rejected 29 % of 4701 steps in 0.05 s).
const MAX_REJECTED_FRACTION: f64 = 0.1;
/// The mean step must stay within this factor of the step limit (a revolution / 20): no
/// collapse of the step size.
const MIN_MEAN_STEP_FRACTION: f64 = 0.05;

#[test]
fn semi_floating_rings_balance_their_oil_and_rest_on_their_contact() {
    let (c, rotor) = case(&[], 4000.0, 6000.0, 0.1);
    let mut run = RunUp::new(&c, &rotor).unwrap();
    let names = run.film_names();
    assert_eq!(
        names,
        [
            "compressor_inner",
            "compressor_outer",
            "turbine_inner",
            "turbine_outer",
            "thrust_ring",
            "auxiliary"
        ]
    );
    let mut worst: f64 = 0.0;
    let mut contact_range = (f64::INFINITY, 0.0_f64);
    let mut h_range = (f64::INFINITY, 0.0_f64);
    let mut steps = 0;
    while run.time() < run.end_time() {
        run.step().unwrap();
        steps += 1;
        let s = run.sample();
        for b in 0..2 {
            let (inner, outer) = (&s.films[2 * b], &s.films[2 * b + 1]);
            let supply = outer.supply_flow + inner.channel_flow;
            let out = inner.side_flow + outer.side_flow + inner.storage_flow + outer.storage_flow;
            let scale = supply.abs().max(out.abs());
            worst = worst.max((supply - out).abs() / scale);
        }
        let turbine_outer = &s.films[3];
        let f = (turbine_outer.contact_force[0].powi(2) + turbine_outer.contact_force[1].powi(2))
            .sqrt();
        contact_range = (contact_range.0.min(f), contact_range.1.max(f));
        h_range = (
            h_range.0.min(turbine_outer.h_min),
            h_range.1.max(turbine_outer.h_min),
        );
    }
    let st = run.stats();
    let max_step = 60.0 / 6000.0 / 20.0;
    let mean_step = run.end_time() / st.steps as f64;
    println!(
        "{steps} steps ({} rejected), mean step {mean_step:.2e} s (limit {max_step:.2e}); \
         oil balance worst {worst:.1e}; turbine ring contact {:.1}..{:.1} N, outer h_min \
         {:.3e}..{:.3e} m",
        st.rejected_steps, contact_range.0, contact_range.1, h_range.0, h_range.1
    );
    assert!(worst < RTOL_OIL_BALANCE, "oil balance {worst:e}");
    assert!(h_range.0 > CONTACT_BAND_M.0 && h_range.1 < CONTACT_BAND_M.1);
    // The static share of the turbine bearing (165 N) plus the ring's weight, steady.
    assert!(
        contact_range.0 > 150.0 && contact_range.1 < 200.0,
        "{contact_range:?}"
    );
    assert!((st.rejected_steps as f64) < MAX_REJECTED_FRACTION * st.steps as f64);
    assert!(mean_step > MIN_MEAN_STEP_FRACTION * max_step);
}

/// Ring speed held at constant shaft speed: the dynamic torque balance `J ω̇ = T_i + T_o`
/// starts at the static one (the static equilibrium's ring speed), so the ring speed may only
/// drift by the integration error over the run: measured 2.4e-5 and 1.4e-4 in 0.02 s.
const RTOL_RING_SPEED: f64 = 1e-3;

#[test]
fn full_floating_ring_keeps_its_torque_balance_speed() {
    let (c, rotor) = case(
        &[(
            "kind = \"semi-floating\"\nmass = 0.21                   # kg",
            "kind = \"full-floating\"\nmass = 0.21                   # kg\npolar_inertia = 1.5e-4",
        )],
        20000.0,
        20000.0,
        0.02,
    );
    let mut run = RunUp::new(&c, &rotor).unwrap();
    let start = run.sample().ring_speeds_rpm;
    while run.time() < run.end_time() {
        run.step().unwrap();
    }
    let end = run.sample().ring_speeds_rpm;
    println!(
        "full-floating rings at 20000 rpm: speeds {start:?} -> {end:?} rpm (ratios {:.4}, {:.4})",
        end[0] / 20000.0,
        end[1] / 20000.0
    );
    for (a, b) in start.iter().zip(&end) {
        assert!(
            *a > 0.2 * 20000.0 && *a < 0.6 * 20000.0,
            "ratio {}",
            a / 20000.0
        );
        assert!((a - b).abs() < RTOL_RING_SPEED * a, "{a} -> {b}");
    }
    // Lifted off: a spinning ring's outer film carries it.
    let s = run.sample();
    assert!(
        s.films[3].contact_force == [0.0, 0.0],
        "{:?}",
        s.films[3].contact_force
    );
}
