//! `whirl linear`: the run-up model linearised at a scan of speeds, on the Jeffcott case.
//! Checked against the rotor's own physics: the unbalance response peaks where the spin
//! meets the lightly damped mode (two independent computations: a forced linear solve and
//! the eigenvalues), and the plain journal's instability is a half-frequency whirl.

use crate::support::{example, json_of, temp_dir, whirl};

/// Speeds in the scan: 1000 to 12000 rpm, a spacing of 0.0076 in f_Rot.
const SPEEDS: usize = 121;
/// Peak of the vertical response vs the lightly damped mode's frequency, in f_Rot: one
/// spacing of the scan (the peak is taken at a scan point) plus the 0.1 % a damping ratio of
/// 0.035 puts the damped peak above the mode.
const RESONANCE_TOL: f64 = 0.008;
/// Whirl ratio at the threshold of a plain journal's oil whirl: just below one half (the
/// oil's mean circumferential speed is half the journal's), lowered by the rotor's
/// flexibility toward its first mode.
const WHIRL_RATIO: std::ops::Range<f64> = 0.4..0.6;

#[test]
fn jeffcott_resonance_sits_on_its_first_mode_and_its_threshold_is_a_half_frequency_whirl() {
    let dir = temp_dir("cli-linear");
    let csv = dir.join("linear.csv");
    let v = json_of(
        whirl()
            .arg("linear")
            .arg(example("jeffcott.toml"))
            .args(["--speeds", "121", "--json", "--csv"])
            .arg(&csv),
    );
    let points = v["points"].as_array().unwrap();
    assert_eq!(points.len(), SPEEDS);
    let col = |p: &serde_json::Value, k: &str| p[k].as_f64().unwrap();
    let argmax = |k: &str| {
        points
            .iter()
            .max_by(|a, b| col(a, k).total_cmp(&col(b, k)))
            .map(|p| col(p, "f_rot"))
            .unwrap()
    };
    // The film is stiffer vertically (it carries the weight): the vertical response peaks
    // where the spin meets the least damped mode (the more damped horizontal mode lies
    // below it), that mode's frequency at the peak's speed.
    let peak_y = argmax("response_y_m");
    let at_peak = points.iter().find(|p| col(p, "f_rot") == peak_y).unwrap();
    let f_mode = at_peak["modes"][0]["f"].as_f64().unwrap();
    assert!(
        (peak_y - f_mode).abs() < RESONANCE_TOL,
        "vertical response peaks at f_Rot {peak_y:.4}, the mode is at f {f_mode:.4}"
    );
    // The reported resonance is the horizontal response's peak, refined within a spacing.
    let resonance = v["resonance_f_rot"].as_f64().unwrap();
    let spacing = col(&points[1], "f_rot") - col(&points[0], "f_rot");
    assert!((resonance - argmax("response_x_m")).abs() <= spacing);
    // Threshold: stable below, the least damped mode growing above.
    let threshold = v["threshold_f_rot"].as_f64().unwrap();
    for p in points {
        let f_rot = p["f_rot"].as_f64().unwrap();
        let growth = p["modes"][0]["growth_rate_per_s"].as_f64().unwrap();
        if f_rot < threshold {
            assert!(
                growth < 0.0,
                "stable below the threshold: {growth} at {f_rot}"
            );
        } else {
            assert!(
                growth >= 0.0,
                "unstable above the threshold: {growth} at {f_rot}"
            );
        }
    }
    let ratio = v["threshold_f"].as_f64().unwrap() / threshold;
    assert!(WHIRL_RATIO.contains(&ratio), "whirl ratio {ratio:.3}");
    // The CSV: a header and one row per speed.
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap();
    assert!(header.starts_with("speed_rpm,f_rot,response_x_m,response_y_m,mode1_f"));
    assert_eq!(lines.count(), SPEEDS);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_scan_of_one_speed_is_refused_naming_the_option() {
    let out = whirl()
        .arg("linear")
        .arg(example("jeffcott.toml"))
        .args(["--speeds", "1"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("--speeds") && !err.contains("panicked"),
        "{err}"
    );
}
