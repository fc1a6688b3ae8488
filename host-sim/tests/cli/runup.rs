//! `whirl runup` end to end: the summary table, `--json`, a missing case file and a history
//! scheme set under TR-BDF2.

use crate::support::{example, example_text, temp_dir, whirl};

/// `whirl runup` from the command line on a short Jeffcott ramp: the summary table names the
/// seed's figures and every film, `--json` prints exactly `summary.json`, and a missing case
/// file is an error naming the path (no panic).
#[test]
fn whirl_runup_prints_the_summary_table_or_json() {
    let dir = temp_dir("runup-cli");
    let rotor = example("jeffcott_rotor.toml");
    let text = example_text("jeffcott.toml")
        .replace(
            "rotor_file = \"jeffcott_rotor.toml\"",
            &format!("rotor_file = {:?}", rotor.display().to_string()),
        )
        .replace("duration = 3.0 ", "duration = 0.2 ");
    assert!(
        text.contains("duration = 0.2 "),
        "precondition: ramp shortened"
    );
    let case = dir.join("case.toml");
    std::fs::write(&case, text).unwrap();
    let run = |extra: &[&str], out: &str| {
        let o = whirl()
            .arg("runup")
            .arg(&case)
            .args(["--preset", "quick", "--quiet", "--out"])
            .arg(dir.join(out))
            .args(extra)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        String::from_utf8(o.stdout).unwrap()
    };
    let table = run(&[], "table");
    for key in [
        "synchronous resonance",
        "whip onset",
        "whip frequency",
        "max amplitude",
        "left",
        "right",
        "summary.json",
    ] {
        assert!(table.contains(key), "table lacks {key:?}:\n{table}");
    }
    let json = run(&["--json"], "json");
    let printed: serde_json::Value = serde_json::from_str(&json).unwrap();
    let written: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("json/summary.json")).unwrap()).unwrap();
    assert_eq!(printed, written, "--json prints summary.json");
    assert!(printed.get("whip_onset_f_rot").is_some());
    // Each film's modified Reynolds number at the highest speed is the closed form of the
    // case's values, rho Omega c^2 / eta (850 kg/m^3, 12000 rpm, c = 40 um, 0.015 Pa s).
    let expected = 850.0 * 12000.0 * std::f64::consts::TAU / 60.0 * 4e-5f64.powi(2) / 0.015;
    for film in ["left", "right"] {
        let re = printed["modified_reynolds"][film].as_f64().unwrap();
        assert!(
            (re - expected).abs() <= 1e-12 * expected,
            "{film}: {re} vs {expected}"
        );
    }
    assert!(table.contains("Re* (max speed)"), "{table}");
    assert!(table.contains("interior (f_Rot)"), "{table}");
    // A history scheme of the trapezoidal rule set under TR-BDF2 is an error naming the key.
    let mixed = dir.join("mixed.toml");
    let text = std::fs::read_to_string(&case).unwrap();
    std::fs::write(
        &mixed,
        text.replace(
            "[integration]\n",
            "[integration]\nhistory_scheme = \"bdf2\"\n",
        ),
    )
    .unwrap();
    assert!(
        std::fs::read_to_string(&mixed)
            .unwrap()
            .contains("history_scheme"),
        "precondition: key set"
    );
    let o = whirl()
        .arg("runup")
        .arg(&mixed)
        .args(["--quiet", "--out"])
        .arg(dir.join("mixed"))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "mixed schemes must fail");
    assert!(
        err.contains("integration.history_scheme")
            && err.contains("tr-bdf2")
            && !err.contains("panicked"),
        "{err}"
    );
    let missing = whirl()
        .args(["runup", "no-such-case.toml", "--quiet", "--out"])
        .arg(dir.join("missing"))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&missing.stderr);
    assert!(!missing.status.success());
    assert!(
        err.contains("no-such-case.toml") && !err.contains("panicked"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
