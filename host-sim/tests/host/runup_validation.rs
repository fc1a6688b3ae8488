//! Validation of the nonlinear run-up against the linearised model of the same rotor and films
//! (issue acceptance: whip onset vs the linear stability threshold, small-unbalance response
//! vs the linear unbalance response).

use crate::support::{example, example_text, examples_dir, temp_dir};
use whirl_sim::config::IntegrationMethod;
use whirl_sim::runup::{RunUp, RunUpCase};

fn jeffcott() -> (RunUpCase, whirl_sim::rotor::RotorConfig) {
    RunUpCase::from_file(&example("jeffcott.toml")).unwrap()
}

/// Speed resolution of the linear threshold search, rev/min (0.1 % of the threshold).
const THRESHOLD_TOL_RPM: f64 = 5.0;

/// The linear stability threshold of the Jeffcott rotor on its two plain bearings: below it
/// every mode of the linearised system decays, above it one grows (oil whip), and the mode
/// that goes unstable whirls subsynchronously.
#[test]
fn jeffcott_linear_threshold_is_a_subsynchronous_whirl() {
    let (case, rotor) = jeffcott();
    let run = RunUp::new(&case, &rotor).unwrap();
    let th = run
        .stability_threshold(2000.0, 12000.0, 21, THRESHOLD_TOL_RPM)
        .unwrap()
        .expect("the Jeffcott rotor must go unstable below 12000 rpm");
    let below = run.stability(th.speed_rpm * 0.97).unwrap();
    let above = run.stability(th.speed_rpm * 1.03).unwrap();
    println!(
        "threshold {:.0} rpm, whirl {:.2} Hz (ratio {:.3}); growth below {:.3} /s, above {:.3} /s; eps {:?}",
        th.speed_rpm,
        th.frequency_hz,
        th.frequency_hz * 60.0 / th.speed_rpm,
        below.growth_rate(),
        above.growth_rate(),
        below.eccentricity
    );
    assert!(below.growth_rate() < 0.0 && above.growth_rate() > 0.0);
    let ratio = th.frequency_hz * 60.0 / th.speed_rpm;
    // A subsynchronous forward whirl. Measured 0.522 with the films' lubricant history
    // (frequency-dependent coefficients); 0.571 with quasi-static coefficients, the whirl
    // frequency ratio of these two-phase films at the equilibrium (0.572 from the classical
    // rigid-rotor criterion on the `whirl bearing` coefficients at the same load and speed).
    assert!(
        ratio > 0.3 && ratio < 0.7,
        "whirl ratio at the threshold {ratio}"
    );
}

/// Growth rate (1/s) of the free whirl of the disk at the constant speed `rpm`, measured on the
/// nonlinear model (films solved at every step with their lubricant history): static
/// equilibrium, a small velocity kick, `duration` s of motion; the rate is the least-squares
/// slope of the log of the per-period peak distance from the equilibrium over the second half.
fn nonlinear_growth_rate(
    rpm: f64,
    whirl_hz: f64,
    duration: f64,
    history: bool,
    tol: f64,
    max_step: Option<f64>,
    method: IntegrationMethod,
) -> f64 {
    let (case, rotor) = jeffcott();
    growth_rate_of(
        case, rotor, rpm, whirl_hz, duration, history, tol, max_step, method,
    )
}

/// [`nonlinear_growth_rate`] of the case `(case, rotor)`.
#[allow(clippy::too_many_arguments)]
fn growth_rate_of(
    mut case: RunUpCase,
    rotor: whirl_sim::rotor::RotorConfig,
    rpm: f64,
    whirl_hz: f64,
    duration: f64,
    history: bool,
    tol: f64,
    max_step: Option<f64>,
    method: IntegrationMethod,
) -> f64 {
    case.integration.max_step = max_step;
    case.integration.method = method;
    case.unbalance.clear();
    let mut rotor = rotor;
    rotor.unbalance.clear();
    case.speed.min_rpm = rpm;
    case.speed.max_rpm = rpm;
    case.speed.duration = duration;
    case.integration.film_history = history;
    case.integration.rtol = tol;
    case.integration.atol = tol;
    let mut run = RunUp::new(&case, &rotor).unwrap();
    let eq = run.sample().record;
    // Kick to 1e-3 of the clearance at the whirl frequency: linear motion.
    let clearance = case.film[0].geometry.min_clearance();
    let v0 = core::f64::consts::TAU * whirl_hz * 1e-3 * clearance;
    run.kick_record_node([v0, 0.0]).unwrap();
    let period = 1.0 / whirl_hz;
    let mut peaks: Vec<(f64, f64)> = Vec::new();
    let mut window_end = period;
    let mut peak = (0.0, 0.0);
    while run.time() < run.end_time() * (1.0 - 1e-12) {
        run.step().unwrap();
        let s = run.sample();
        let d = ((s.record[0] - eq[0]).powi(2) + (s.record[1] - eq[1]).powi(2)).sqrt();
        if d > peak.1 {
            peak = (s.time, d);
        }
        if s.time >= window_end {
            peaks.push(peak);
            peak = (0.0, 0.0);
            window_end += period;
        }
    }
    if let Some(&(_, last)) = peaks.last() {
        println!(
            "  {rpm:.0} rpm, history {history}, max_step {max_step:?}: last peak {:.2e} of the \
             clearance",
            last / clearance
        );
    }
    let fit: Vec<(f64, f64)> = peaks
        .into_iter()
        .filter(|&(t, d)| t > 0.5 * duration && d > 0.0)
        .map(|(t, d)| (t, d.ln()))
        .collect();
    let n = fit.len() as f64;
    let (st, sy) = fit.iter().fold((0.0, 0.0), |a, p| (a.0 + p.0, a.1 + p.1));
    let (mt, my) = (st / n, sy / n);
    let (num, den) = fit.iter().fold((0.0, 0.0), |a, p| {
        (a.0 + (p.0 - mt) * (p.1 - my), a.1 + (p.0 - mt).powi(2))
    });
    num / den
}

/// Acceptance: the speed where the nonlinear model starts to whip agrees within 5 % with the
/// linear stability threshold, for both film models: quasi-static films against the
/// quasi-static coefficients (measured +0.3 %), and the run-up's default films with lubricant
/// history against the frequency-dependent coefficients evaluated at the critical mode's
/// frequency (measured below). Measured at constant speeds 4 % below and above each linear
/// threshold (a ramp adds a lag that depends on the ramp rate and on the seed amplitude; the
/// constant-speed growth rate does not): the nonlinear growth rates are interpolated to their
/// zero, and each is compared with the linear eigenvalue's real part.
#[test]
fn jeffcott_whip_onset_matches_the_linear_threshold() {
    /// Acceptance tolerance of the onsets.
    const ONSET_RTOL: f64 = 0.05;
    /// Quasi-static nonlinear films vs the linear eigenvalue: the same model, so only the
    /// finite kick, the step error and the peak-fit differ (measured 0.9 % and 1.2 %).
    const GROWTH_RTOL: f64 = 0.05;
    /// Films with history under the default integrator (TR-BDF2, the film contents by its
    /// stages), the acceptance's 5 %: measured +0.43 % below and −4.41 % above the
    /// threshold at the default step, where the rates have converged with the step to
    /// 0.3 % (`jeffcott_growth_rates_with_history_converge_at_second_order`): the 4 % left
    /// above is not the step's, and the first-order split converges to the same rate; the
    /// finite amplitude is not it either (the fit over a run half as long, ending at 0.01 c,
    /// moved it by < 0.5 %). (The trapezoidal rule with the split history was 5.8 % and
    /// 15 % off at the default step.)
    const GROWTH_RTOL_HISTORY: f64 = 0.05;
    /// Simulated time of the growth-rate runs, s: the rate is fitted over the second half
    /// (from the kick of 1e-3 of the clearance, +5 /s ends near 0.2 c: shortening the run to
    /// 0.6 s, ending at 0.01 c, moved the fitted rate by < 0.5 %, so the whirl is still
    /// linear).
    const DURATION: f64 = 1.2;
    /// Quasi-static onset vs the linear threshold (interpolated between the same two speeds).
    const QS_ONSET_RTOL: f64 = 0.01;
    let (case, rotor) = jeffcott();
    let mut qs_case = case.clone();
    qs_case.integration.film_history = false;
    let report = |history: bool| {
        let c = if history { &case } else { &qs_case };
        let lin = RunUp::new(c, &rotor).unwrap();
        let th = lin
            .stability_threshold(2000.0, 12000.0, 21, THRESHOLD_TOL_RPM)
            .unwrap()
            .unwrap();
        let (lo, hi) = (0.96 * th.speed_rpm, 1.04 * th.speed_rpm);
        let lin_g = (
            lin.stability(lo).unwrap().growth_rate(),
            lin.stability(hi).unwrap().growth_rate(),
        );
        let grow = |rpm, duration| {
            nonlinear_growth_rate(
                rpm,
                th.frequency_hz,
                duration,
                history,
                1e-4,
                None,
                IntegrationMethod::default(),
            )
        };
        let nl_g = (grow(lo, DURATION), grow(hi, DURATION));
        let onset = lo + (hi - lo) * nl_g.0 / (nl_g.0 - nl_g.1);
        println!(
            "{}: linear threshold {:.0} rpm ({:.2} Hz); growth at {lo:.0} rpm linear {:.3} /s, \
             nonlinear {:.3} /s; at {hi:.0} rpm linear {:.3} /s, nonlinear {:.3} /s; \
             nonlinear onset {onset:.0} rpm ({:+.2} %)",
            if history {
                "films with history"
            } else {
                "quasi-static films"
            },
            th.speed_rpm,
            th.frequency_hz,
            lin_g.0,
            nl_g.0,
            lin_g.1,
            nl_g.1,
            100.0 * (onset / th.speed_rpm - 1.0)
        );
        (th.speed_rpm, lin_g, nl_g, onset)
    };
    let (th_qs, lin_qs, nl_qs, onset_qs) = report(false);
    assert!((nl_qs.0 - lin_qs.0).abs() < GROWTH_RTOL * lin_qs.0.abs());
    assert!((nl_qs.1 - lin_qs.1).abs() < GROWTH_RTOL * lin_qs.1.abs());
    assert!((onset_qs / th_qs - 1.0).abs() < QS_ONSET_RTOL);
    let (th_h, lin_h, nl_h, onset_h) = report(true);
    assert!(nl_h.0 < 0.0 && nl_h.1 > 0.0);
    assert!((nl_h.0 - lin_h.0).abs() < GROWTH_RTOL_HISTORY * lin_h.0.abs());
    assert!((nl_h.1 - lin_h.1).abs() < GROWTH_RTOL_HISTORY * lin_h.1.abs());
    assert!(
        (onset_h / th_h - 1.0).abs() < ONSET_RTOL,
        "onset {onset_h} vs {th_h}"
    );
    // The lubricant history stabilises: its threshold lies above the quasi-static one.
    assert!(th_h > th_qs);
}

/// Acceptance: below the onset, the steady response to a small unbalance agrees within 5 %
/// with the linear unbalance response about the static equilibrium, for both film models
/// (quasi-static coefficients for quasi-static films; the frequency-dependent coefficients at
/// the spin frequency for films with lubricant history). Measured: see the printout
/// (quasi-static x 0.02 %, y 1.4 %: the film's nonlinearity over a 10 % eccentricity swing).
/// Constant speed 3000 rpm (below the first critical, about 0.6 of the threshold), 10 g mm at
/// the disk; the steady amplitude is half the peak-to-peak motion of the disk over the last 20
/// revolutions, after the start transient has decayed (decay rate well above 10 /s here).
#[test]
fn jeffcott_unbalance_response_matches_the_linear_response() {
    /// Acceptance tolerance. Doubling the duration changes the amplitudes by < 1e-4: the
    /// start transient has decayed.
    const RESPONSE_RTOL: f64 = 0.05;
    const RPM: f64 = 3000.0;
    const DURATION: f64 = 1.2;
    for history in [false, true] {
        let (mut case, rotor) = jeffcott();
        case.integration.film_history = history;
        case.speed.min_rpm = RPM;
        case.speed.max_rpm = RPM;
        case.speed.duration = DURATION;
        let lin = RunUp::new(&case, &rotor).unwrap();
        let [xh, yh] = lin.unbalance_response(RPM).unwrap();
        let mut run = RunUp::new(&case, &rotor).unwrap();
        let rev = 60.0 / RPM;
        let (mut xr, mut yr) = ((f64::MAX, f64::MIN), (f64::MAX, f64::MIN));
        while run.time() < run.end_time() * (1.0 - 1e-12) {
            run.step().unwrap();
            let s = run.sample();
            if s.time > run.end_time() - 20.0 * rev {
                xr = (xr.0.min(s.record[0]), xr.1.max(s.record[0]));
                yr = (yr.0.min(s.record[1]), yr.1.max(s.record[1]));
            }
        }
        let (ax, ay) = (0.5 * (xr.1 - xr.0), 0.5 * (yr.1 - yr.0));
        println!(
            "unbalance response at {RPM} rpm, history {history}: x {ax:.4e} m (linear {:.4e}, \
             {:+.2} %), y {ay:.4e} m (linear {:.4e}, {:+.2} %)",
            xh.norm(),
            100.0 * (ax / xh.norm() - 1.0),
            yh.norm(),
            100.0 * (ay / yh.norm() - 1.0),
        );
        assert!((ax / xh.norm() - 1.0).abs() < RESPONSE_RTOL);
        assert!((ay / yh.norm() - 1.0).abs() < RESPONSE_RTOL);
    }
}

/// Acceptance: tightening rtol and atol tenfold moves the whip onset by less than 1 %. The
/// reference turbocharger on 32 x 8 two-phase films, ramped through its oil-whirl onset
/// (about 17000 rpm) at the quick preset's rate (18000 rpm/s), from 12000 to 24000 rpm, at
/// rtol = atol = 1e-3 and 1e-4; the onset is the report's `whip_onset_f_rot`.
/// (Constant-speed growth rates do not test this: there the step is held by `max_step`.)
#[test]
fn turbocharger_whip_onset_converges_with_the_tolerance() {
    /// Acceptance tolerance.
    const ONSET_TOL_RTOL: f64 = 0.01;
    let examples = examples_dir();
    let base = example_text("turbocharger_journal.toml");
    let dir = temp_dir("tol");
    std::fs::copy(
        examples.join("turbocharger_rotor.toml"),
        dir.join("turbocharger_rotor.toml"),
    )
    .unwrap();
    for key in [
        "nx = 48",
        "ny = 10",
        "min_rpm = 4000.0",
        "max_rpm = 40000.0",
        "duration = 10.0",
        "rtol = 1.0e-4",
        "atol = 1.0e-4",
    ] {
        assert!(
            base.contains(key),
            "examples/turbocharger_journal.toml no longer has `{key}`"
        );
    }
    let onset = |tol: f64| {
        let text = base
            .replace("nx = 48", "nx = 32")
            .replace("ny = 10", "ny = 8")
            .replace("min_rpm = 4000.0", "min_rpm = 12000.0")
            .replace("max_rpm = 40000.0", "max_rpm = 24000.0")
            .replace(
                "duration = 10.0",
                &format!("duration = {}", 12000.0 / 18000.0),
            )
            .replace("rtol = 1.0e-4", &format!("rtol = {tol:e}"))
            .replace("atol = 1.0e-4", &format!("atol = {tol:e}"));
        let case = dir.join(format!("case-{tol:e}.toml"));
        std::fs::write(&case, text).unwrap();
        let out = dir.join(format!("out-{tol:e}"));
        whirl_sim::cli::runup::run(&whirl_sim::cli::runup::RunUpArgs {
            case: Some(case),
            out: out.clone(),
            preset: None,
            quiet: true,
            json: false,
            checkpoint_every: 0.0,
            checkpoint_every_steps: None,
            resume: None,
        })
        .unwrap();
        let summary: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap())
                .unwrap();
        summary["whip_onset_f_rot"]
            .as_f64()
            .expect("the turbocharger whirls between 12000 and 24000 rpm")
    };
    let (loose, tight) = (onset(1e-3), onset(1e-4));
    println!(
        "whip onset f_Rot at tolerance 1e-3: {loose:.5}, at 1e-4: {tight:.5} ({:+.3} %)",
        100.0 * (loose / tight - 1.0)
    );
    assert!((loose / tight - 1.0).abs() < ONSET_TOL_RTOL);
    let _ = std::fs::remove_dir_all(&dir);
}

/// Acceptance (lubricant history): the nonlinear growth rates with the films' history
/// converge at second order with the step under the run-up's default integrator (TR-BDF2:
/// the motion and the film contents by the same L-stable second-order scheme), and at first
/// order under the trapezoidal rule with the split history (the check can fail). The step
/// refined as a whole: the step limit at 1/20, 1/40, 1/80 of a revolution with the
/// tolerances divided by 8 each time (a third-order local error), at the speeds 4 % below and
/// above the linear threshold. Observed order `log2((g₁ − g₂)/(g₂ − g₃))`; measured 1.51
/// (below) and 2.22 (above) for TR-BDF2, whose three rates lie within 0.3 % of each other;
/// 0.06 and 0.88 for the split (at rev/20 5.8 % and 15 % off the linear rates).
#[test]
fn jeffcott_growth_rates_with_history_converge_at_second_order() {
    /// Smallest observed order of TR-BDF2's rates (measured 1.51 and 2.22: the rates below
    /// the threshold differ by 0.2 % and 0.07 %, where the peak fit's own noise enters).
    const MIN_ORDER: f64 = 1.4;
    /// Largest observed order of the split scheme (measured 0.06 and 0.88).
    const MAX_ORDER_SPLIT: f64 = 1.3;
    let (case, rotor) = jeffcott();
    let lin = RunUp::new(&case, &rotor).unwrap();
    let th = lin
        .stability_threshold(2000.0, 12000.0, 21, THRESHOLD_TOL_RPM)
        .unwrap()
        .unwrap();
    for method in [IntegrationMethod::TrBdf2, IntegrationMethod::Trapezoidal] {
        for factor in [0.96, 1.04] {
            let rpm = factor * th.speed_rpm;
            let linear = lin.stability(rpm).unwrap().growth_rate();
            let rev = 60.0 / rpm;
            let g: Vec<f64> = [(20.0, 1e-4), (40.0, 1.25e-5), (80.0, 1.5625e-6)]
                .iter()
                .map(|&(div, tol)| {
                    nonlinear_growth_rate(
                        rpm,
                        th.frequency_hz,
                        1.2,
                        true,
                        tol,
                        Some(rev / div),
                        method,
                    )
                })
                .collect();
            let order = ((g[0] - g[1]) / (g[1] - g[2])).abs().log2();
            println!(
                "{method:?} at {rpm:.0} rpm: growth {:.4}, {:.4}, {:.4} /s at rev/20, /40, /80 \
                 (linear {linear:.4} /s, rev/20 {:+.2} %): observed order {order:.2}",
                g[0],
                g[1],
                g[2],
                100.0 * (g[0] / linear - 1.0)
            );
            match method {
                IntegrationMethod::TrBdf2 => assert!(order > MIN_ORDER, "order {order}"),
                IntegrationMethod::Trapezoidal => {
                    assert!(order < MAX_ORDER_SPLIT, "the check can fail: {order}")
                }
            }
        }
    }
}

/// The Jeffcott rotor with a double-acting thrust bearing at its left bearing's node: two
/// faces on one collar (r 15-35 mm, 8 pads, 25 um land gap each). Their tilt stiffness
/// (about 5.5e4 N m/rad a face at 7500 rpm, against the shaft end's 3EI/L = 2.4e4) holds the
/// shaft's slope at that end: the rotor's first mode stiffens and the whip threshold moves.
fn jeffcott_with_thrust() -> (RunUpCase, whirl_sim::rotor::RotorConfig) {
    let face = |name: &str, direction: &str| {
        format!(
            "[[thrust]]\nname = \"{name}\"\nnode = 0\ndirection = \"{direction}\"\nland_gap = 2.5e-5\n\
             [thrust.geometry]\ninner_radius = 0.015\nouter_radius = 0.035\npads = 8\n\
             groove_deg = 8.0\ntaper_fraction = 0.6\ntaper_depth = 2.5e-5\n\
             [thrust.fluid]\ndensity = 850.0\nviscosity = 0.015\n\
             [thrust.grid]\nper_pad = [8, 6]\n\n"
        )
    };
    let text = example_text("jeffcott.toml").replacen(
        "[speed]",
        &format!(
            "{}{}[speed]",
            face("thrust_a", "+z"),
            face("thrust_b", "-z")
        ),
        1,
    );
    let dir = temp_dir("runup-thrust");
    let path = dir.join("jeffcott_thrust.toml");
    std::fs::write(&path, text).unwrap();
    std::fs::copy(
        example("jeffcott_rotor.toml"),
        dir.join("jeffcott_rotor.toml"),
    )
    .unwrap();
    RunUpCase::from_file(&path).unwrap()
}

/// Acceptance (thrust bearings): with thrust films in place of springs, on a rotor where their
/// tilt stiffness matters, the nonlinear whip onset still agrees with the linear threshold
/// within 5 % (films with lubricant history, the default integrator; method as in
/// `jeffcott_whip_onset_matches_the_linear_threshold`). "Matters": the threshold moves by
/// more than `THRUST_SHIFT_MIN` against the same rotor without the thrust bearing.
#[test]
fn jeffcott_with_thrust_films_whips_at_the_linear_threshold() {
    const ONSET_RTOL: f64 = 0.05;
    /// The thrust films' tilt stiffness must move the threshold by at least this (else the
    /// check would not test them).
    const THRUST_SHIFT_MIN: f64 = 0.05;
    const DURATION: f64 = 1.2;
    let (plain_case, plain_rotor) = jeffcott();
    let plain = RunUp::new(&plain_case, &plain_rotor)
        .unwrap()
        .stability_threshold(2000.0, 16000.0, 29, THRESHOLD_TOL_RPM)
        .unwrap()
        .unwrap();
    let (case, rotor) = jeffcott_with_thrust();
    let lin = RunUp::new(&case, &rotor).unwrap();
    let th = lin
        .stability_threshold(2000.0, 16000.0, 29, THRESHOLD_TOL_RPM)
        .unwrap()
        .expect("the rotor with thrust films must go unstable below 16000 rpm");
    let (lo, hi) = (0.96 * th.speed_rpm, 1.04 * th.speed_rpm);
    let lin_g = (
        lin.stability(lo).unwrap().growth_rate(),
        lin.stability(hi).unwrap().growth_rate(),
    );
    let grow = |rpm| {
        growth_rate_of(
            case.clone(),
            rotor.clone(),
            rpm,
            th.frequency_hz,
            DURATION,
            true,
            1e-4,
            None,
            IntegrationMethod::default(),
        )
    };
    let nl_g = (grow(lo), grow(hi));
    let onset = lo + (hi - lo) * nl_g.0 / (nl_g.0 - nl_g.1);
    println!(
        "without thrust films: threshold {:.0} rpm ({:.2} Hz); with: {:.0} rpm ({:.2} Hz, {:+.1} %); \
         growth at {lo:.0} rpm linear {:.3} /s, nonlinear {:.3} /s; at {hi:.0} rpm linear {:.3} /s, \
         nonlinear {:.3} /s; nonlinear onset {onset:.0} rpm ({:+.2} %)",
        plain.speed_rpm,
        plain.frequency_hz,
        th.speed_rpm,
        th.frequency_hz,
        100.0 * (th.speed_rpm / plain.speed_rpm - 1.0),
        lin_g.0,
        nl_g.0,
        lin_g.1,
        nl_g.1,
        100.0 * (onset / th.speed_rpm - 1.0)
    );
    assert!((th.speed_rpm / plain.speed_rpm - 1.0).abs() > THRUST_SHIFT_MIN);
    assert!(lin_g.0 < 0.0 && lin_g.1 > 0.0);
    assert!(nl_g.0 < 0.0 && nl_g.1 > 0.0);
    assert!(
        (onset / th.speed_rpm - 1.0).abs() < ONSET_RTOL,
        "onset {onset} vs {}",
        th.speed_rpm
    );
}
