//! `whirl monitor` end to end on a CSV with a known whirl: the JSON keys, the files,
//! and one-line errors that name the missing column and its unit.

use crate::support::{json_of, run, temp_dir, whirl};

/// A CSV of one probe pair at 4 kHz: 6 000 rpm, 10 µm of 1x and, from 2 s on, a forward
/// whirl of 8 µm at 0.44x.
fn write_csv(dir: &std::path::Path, header: &str) -> std::path::PathBuf {
    let path = dir.join("signal.csv");
    let mut text = format!("{header}\n");
    let (rate, rpm) = (4000.0, 6000.0);
    for i in 0..(4.0 * rate) as usize {
        let t = i as f64 / rate;
        let phi = std::f64::consts::TAU * rpm / 60.0 * t;
        let w = if t >= 2.0 { 8e-6 } else { 0.0 };
        let x = 10e-6 * phi.cos() + w * (0.44 * phi).cos();
        let y = 10e-6 * phi.sin() + w * (0.44 * phi).sin();
        text += &format!("{t},{rpm},{x:e},{y:e}\n");
    }
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn whirl_monitor_json_keys_and_files() {
    let dir = temp_dir("monitor");
    let csv = write_csv(&dir, "time_s,speed_rpm,x_m,y_m");
    let out = dir.join("out");
    let v = json_of(
        whirl()
            .arg("monitor")
            .arg(&csv)
            .args(["--json", "--whirl-threshold", "4e-6", "--out"])
            .arg(&out),
    );
    for key in [
        "whirl_onset_s",
        "whirl_onset_rpm",
        "whirl_ratio",
        "whirl_frequency_hz",
        "events",
        "static_position_m",
        "estimated_load_N",
        "min_film_m",
        "pairs",
    ] {
        assert!(v.get(key).is_some(), "key {key} missing: {v}");
    }
    // The whirl starts at 2 s: its onset within the block it starts in (20 revolutions,
    // 0.2 s at 6 000 rpm), at the whirl's ratio.
    let onset = v["whirl_onset_s"].as_f64().unwrap();
    assert!((1.8..2.4).contains(&onset), "onset {onset} s");
    let ratio = v["whirl_ratio"].as_f64().unwrap();
    assert!((ratio - 0.44).abs() < 0.005, "ratio {ratio}");
    // (The 10 µm of 1x may raise a synchronous alarm first: the whirl's onset is one of
    // the events.)
    let events = v["events"].as_array().unwrap();
    assert!(
        events.iter().any(|e| e["kind"] == "whirl_onset"),
        "no whirl_onset event: {events:?}"
    );
    // No bearing case: no film model figures.
    assert!(v["estimated_load_N"].is_null());
    for f in ["monitor.png", "monitor_blocks.csv"] {
        assert!(out.join(f).is_file(), "{f} not written");
    }
}

#[test]
fn whirl_monitor_names_the_missing_column() {
    let dir = temp_dir("monitor-bad");
    let csv = write_csv(&dir, "time_s,speed_rpm,x_m,z_m");
    let out = run(["monitor".as_ref(), csv.as_os_str(), "--no-plot".as_ref()]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("`y_m` (m)"), "{err}");
    let good = write_csv(&temp_dir("monitor-bad-flag"), "time_s,speed_rpm,x_m,y_m");
    let out = run([
        "monitor".as_ref(),
        good.as_os_str(),
        "--whirl-threshold=-1".as_ref(),
    ]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("--whirl-threshold") && err.contains(", m"),
        "{err}"
    );
}
