//! `whirl modes` end to end: the example rotors give JSON with the documented keys, the table
//! output works, and bad input exits non-zero with one line naming the key.

use crate::support::{example, example_text, json_of, temp_dir, whirl};

#[test]
fn examples_give_json_with_documented_keys() {
    for name in ["jeffcott_rotor.toml", "turbocharger_rotor.toml"] {
        let v = json_of(whirl().arg("modes").arg(example(name)).arg("--json"));
        let modes = v["modes"].as_array().unwrap();
        assert!(modes.len() > 5, "{name}: one entry per speed");
        for m in modes {
            let f = m["frequencies_hz"].as_array().unwrap();
            let d = m["log_dec"].as_array().unwrap();
            let w = m["whirl"].as_array().unwrap();
            assert!(m["speed_rpm"].is_number());
            assert!(
                !f.is_empty() && f.len() == d.len() && f.len() == w.len(),
                "{name}"
            );
            let f: Vec<f64> = f.iter().map(|x| x.as_f64().unwrap()).collect();
            assert!(
                f.windows(2).all(|p| p[0] <= p[1]),
                "{name}: sorted by frequency"
            );
            assert!(f[0] > 1.0, "{name}: rigid-body zero modes are left out");
            assert!(w.iter().all(|x| x == "forward" || x == "backward"));
        }
        let crit = v["critical_speeds_rpm"].as_array().unwrap();
        assert!(
            !crit.is_empty(),
            "{name}: both examples cross 1x within their speed range"
        );
    }
    // Jeffcott: the first critical speed is the disk's bending mode (hand check 3760 rpm for a
    // massless shaft on rigid supports; the shaft's mass and the bearings lower it).
    let v = json_of(
        whirl()
            .arg("modes")
            .arg(example("jeffcott_rotor.toml"))
            .arg("--json"),
    );
    let c0 = v["critical_speeds_rpm"][0].as_f64().unwrap();
    assert!((3300.0..3760.0).contains(&c0), "{c0}");
}

#[test]
fn table_and_plot() {
    let png = std::env::temp_dir().join(format!("whirl-modes-cli-{}.png", std::process::id()));
    let out = whirl()
        .arg("modes")
        .arg(example("turbocharger_rotor.toml"))
        .arg("--plot")
        .arg(&png)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.contains("speed 20000 rpm") && text.contains("critical speeds"),
        "{text}"
    );
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    assert!(bytes.len() > 10_000, "a drawn chart, not an empty image");
    std::fs::remove_file(&png).ok();
}

#[test]
fn bad_input_exits_non_zero_with_one_line_naming_the_key() {
    let base = example_text("jeffcott_rotor.toml");
    let dir = temp_dir("modes-bad");
    let cases = [
        (
            "negative length",
            base.replacen(
                "length = 0.05              # m, element 0",
                "length = -0.05 # m",
                1,
            ),
            "shaft[0].length",
            Some("m"),
        ),
        (
            "node out of range",
            base.replacen("node = 5", "node = 11", 1),
            "disk[0].node",
            None,
        ),
        (
            "NaN",
            base.replacen("kxx = 5.0e7                # N/m", "kxx = nan", 1),
            "bearing[0].kxx",
            Some("N/m"),
        ),
        (
            "unknown key",
            base.replacen(
                "cyy = 500.0                # N s/m",
                "cyy = 500.0\ncqq = 1.0",
                1,
            ),
            "cqq",
            None,
        ),
        (
            "descending speeds",
            base.replacen("1000.0, 2000.0", "2000.0, 1000.0", 1),
            "analysis.speeds_rpm",
            Some("rpm"),
        ),
    ];
    for (what, text, key, unit) in cases {
        assert_ne!(text, base, "{what}: the replacement must change the file");
        let path = dir.join("bad.toml");
        std::fs::write(&path, &text).unwrap();
        let out = whirl()
            .arg("modes")
            .arg(&path)
            .arg("--json")
            .output()
            .unwrap();
        assert!(!out.status.success(), "{what}: must fail");
        assert!(out.stdout.is_empty(), "{what}: nothing on stdout");
        let err = String::from_utf8(out.stderr).unwrap();
        assert_eq!(
            err.trim_end().lines().count(),
            1,
            "{what}: one line, got {err:?}"
        );
        assert!(err.contains(key), "{what}: {err}");
        if let Some(u) = unit {
            assert!(err.contains(&format!("in {u}")), "{what}: unit in {err}");
        }
    }
    std::fs::remove_dir_all(&dir).ok();
}
