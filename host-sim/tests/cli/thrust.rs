//! `whirl thrust` end to end: the example face, its JSON keys, the gap of the load against the
//! film at that gap, the signs of a tilt, and one-line errors on bad input.

use crate::support::{edited_example, example, example_text, json_of, run, temp_dir, whirl};

/// The kernel's axial equilibrium stops at `sqrt(1e-10)·1e-2` of the load.
const EQUILIBRIUM_RTOL: f64 = 1e-7;

fn case_json(text: &str, tag: &str) -> serde_json::Value {
    let path = temp_dir("thrust").join(format!("{tag}.toml"));
    std::fs::write(&path, text).unwrap();
    json_of(whirl().arg("thrust").arg(&path).arg("--json"))
}

fn num(v: &serde_json::Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("{key} is not a number"))
}

#[test]
fn example_face_carries_its_load_and_reports_every_key() {
    let v = json_of(
        whirl()
            .arg("thrust")
            .arg(example("thrust.toml"))
            .arg("--json"),
    );
    for key in [
        "gap_m",
        "axial_force_N",
        "moment_Nm",
        "friction_torque_Nm",
        "power_loss_W",
        "min_film_m",
        "max_pressure_Pa",
        "min_fraction",
        "inner_flow_m3_s",
        "outer_flow_m3_s",
        "supply_flow_m3_s",
        "stiffness",
        "damping",
        "mass_balance_rel_error",
        "iterations",
    ] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    let load = 200.0;
    assert!((num(&v, "axial_force_N") - load).abs() <= EQUILIBRIUM_RTOL * load);
    // The oil balance: the grooves feed both rims.
    let (qs, qi, qo) = (
        num(&v, "supply_flow_m3_s"),
        num(&v, "inner_flow_m3_s"),
        num(&v, "outer_flow_m3_s"),
    );
    assert!((qs - qi - qo).abs() <= 1e-9 * qs, "{qs} vs {qi} + {qo}");
    // Power = torque x speed.
    let omega = 60_000.0 / 60.0 * std::f64::consts::TAU;
    let (t, p) = (num(&v, "friction_torque_Nm"), num(&v, "power_loss_W"));
    assert!(t > 0.0 && (p - t * omega).abs() <= 1e-9 * p);
    // The same face at the gap it found carries the same load (the film at a gap and the
    // equilibrium are one solver).
    let gap = num(&v, "gap_m");
    let at_gap = case_json(
        &edited_example(
            "thrust.toml",
            &[("load = 200.0", &format!("gap = {gap:e}"))],
        ),
        "at-gap",
    );
    let f = num(&at_gap, "axial_force_N");
    assert!(
        (f - load).abs() <= 1e-6 * load,
        "{f} N at the equilibrium gap"
    );
    assert!((num(&at_gap, "gap_m") - gap).abs() <= 1e-15);
}

#[test]
fn a_tilted_runner_is_restored_and_the_stiffness_is_its_slope() {
    let tilt = 2e-4;
    let v = case_json(
        &edited_example(
            "thrust.toml",
            &[
                ("load = 200.0", "gap = 2.0e-5"),
                ("tilt = [0.0, 0.0]", &format!("tilt = [{tilt:e}, 0.0]")),
            ],
        ),
        "tilted",
    );
    let mx = v["moment_Nm"][0].as_f64().unwrap();
    let k = &v["stiffness"];
    let kbb = k[1][1].as_f64().unwrap();
    assert!(mx < 0.0, "M_X = {mx} for beta_X > 0");
    assert!(kbb > 0.0);
    // Small tilt: the moment is close to −K·beta (the linearisation about the tilted state;
    // within 10 % over the 20 % of the film the tilt moves at the rim).
    let aligned = case_json(
        &edited_example("thrust.toml", &[("load = 200.0", "gap = 2.0e-5")]),
        "aligned",
    );
    let k0 = aligned["stiffness"][1][1].as_f64().unwrap();
    assert!(
        (mx + k0 * tilt).abs() <= 0.1 * k0 * tilt,
        "M_X {mx}, K {k0}"
    );
}

#[test]
fn bad_input_exits_non_zero_with_one_line_naming_the_key() {
    let base = example_text("thrust.toml");
    let cases = [
        (
            base.replace("outer_radius = 0.016", "outer_radius = 0.006"),
            "geometry.outer_radius",
        ),
        (
            base.replace("groove_deg = 10.0", "groove_deg = 50.0"),
            "geometry.groove_deg",
        ),
        (
            base.replace("taper_fraction = 0.6", "taper_fraction = 1.5"),
            "geometry.taper_fraction",
        ),
        (
            base.replace("load = 200.0", "load = -200.0"),
            "operating.load",
        ),
        (
            base.replace("load = 200.0", "load = 200.0\ngap = 1e-5"),
            "operating",
        ),
        (
            base.replace("per_pad = [30, 12]", "per_pad = [31, 12]"),
            "grid.per_pad",
        ),
        // A groove narrower than a cell of the 8-cell pad grid (45 deg pitch).
        (
            base.replace("per_pad = [30, 12]", "per_pad = [8, 6]")
                .replace("groove_deg = 10.0", "groove_deg = 2.0"),
            "groove",
        ),
    ];
    for (n, (text, key)) in cases.into_iter().enumerate() {
        let path = temp_dir("thrust").join(format!("bad-{n}.toml"));
        std::fs::write(&path, &text).unwrap();
        let out = run(["thrust", path.to_str().unwrap()]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "accepted bad input for {key}");
        assert_eq!(err.trim().lines().count(), 1, "not one line: {err}");
        assert!(err.contains(key), "{key} not named in: {err}");
    }
}

#[test]
fn a_sealed_outer_rim_lets_nothing_out_there() {
    let v = case_json(
        &edited_example(
            "thrust.toml",
            &[("sealed_outer_rim = false", "sealed_outer_rim = true")],
        ),
        "sealed",
    );
    assert_eq!(num(&v, "outer_flow_m3_s"), 0.0);
    let (qs, qi) = (num(&v, "supply_flow_m3_s"), num(&v, "inner_flow_m3_s"));
    assert!((qs - qi).abs() <= 1e-9 * qs, "{qs} vs {qi}");
    // At the same load the film is thicker than the open rim's.
    let open = json_of(
        whirl()
            .arg("thrust")
            .arg(example("thrust.toml"))
            .arg("--json"),
    );
    assert!(num(&v, "gap_m") > num(&open, "gap_m"));
}
