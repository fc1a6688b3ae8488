//! The bad-input catalogue: every subcommand fed what engineers get wrong (wrong types,
//! missing and unknown keys, out-of-range and non-finite values, inconsistent geometry,
//! unreadable, empty and binary files, a load beyond the film's capacity, a speed range
//! whose films never lift the rotor). Each must exit non-zero with one line that names the
//! key or file (and the unit where a number is wrong), never panic, and leave no output that
//! looks complete (a failed run-up writes no `summary.json`).

use std::path::{Path, PathBuf};

use crate::support::{example, example_text, temp_dir, whirl};

/// One bad input: the command line (`{F}` is replaced by the case file's path, `{D}` by the
/// case's folder), the case file's bytes (if any) and the texts the error line must hold.
struct Case {
    name: &'static str,
    args: Vec<String>,
    file: Option<Vec<u8>>,
    /// Every one of these must be in the error line (the key or file, and the unit).
    says: Vec<&'static str>,
}

fn case(name: &'static str, args: &[&str], file: Option<String>, says: &[&'static str]) -> Case {
    Case {
        name,
        args: args.iter().map(|s| s.to_string()).collect(),
        file: file.map(String::into_bytes),
        says: says.to_vec(),
    }
}

/// `example`'s text with `old` replaced by `new` (which must be there: an edit that does
/// nothing would test the unedited example).
fn edit(example: &str, old: &str, new: &str) -> String {
    let text = example_text(example);
    assert!(text.contains(old), "{example} lacks `{old}`");
    text.replacen(old, new, 1)
}

fn cases() -> Vec<Case> {
    let b = "bearing.toml";
    let t = "thrust.toml";
    let r = "jeffcott_rotor.toml";
    let j = "jeffcott.toml";
    let bearing = &["bearing", "{F}"];
    let thrust = &["thrust", "{F}"];
    let modes = &["modes", "{F}"];
    let runup = &["runup", "{F}", "--out", "{D}/out", "--quiet"];
    let monitor = &["monitor", "{F}"];
    let rotor_head = "[material]\ndensity = 7800.0\nyoungs_modulus = 2.1e11\nshear_modulus = 8.1e10\n\
                      [analysis]\nspeeds_rpm = [0.0]\nmodes = 2\n";
    vec![
        // --- whirl bearing
        case(
            "bearing: a string for a number",
            bearing,
            Some(edit(b, "clearance = 5.0e-5", "clearance = \"fifty\"")),
            &["clearance"],
        ),
        case(
            "bearing: missing radius",
            bearing,
            Some(edit(b, "radius = 0.025 ", "# radius")),
            &["radius"],
        ),
        case(
            "bearing: unknown key",
            bearing,
            Some(edit(b, "[geometry]", "[geometry]\ncolour = 1")),
            &["colour"],
        ),
        case(
            "bearing: infinite width",
            bearing,
            Some(edit(b, "width = 0.025 ", "width = inf ")),
            &["geometry.width", "m"],
        ),
        case(
            "bearing: negative radius",
            bearing,
            Some(edit(b, "radius = 0.025 ", "radius = -0.025 ")),
            &["geometry.radius", "m"],
        ),
        case(
            "bearing: clearance larger than the radius",
            bearing,
            Some(edit(b, "clearance = 5.0e-5", "clearance = 0.03")),
            &["geometry.clearance"],
        ),
        case(
            "bearing: groove longer than the bearing",
            bearing,
            Some(edit(b, "length = 0.015 ", "length = 0.030 ")),
            &["length", "m"],
        ),
        case(
            "bearing: groove span over 360 deg",
            bearing,
            Some(edit(b, "span_deg = 20.0", "span_deg = 400.0")),
            &["span_deg", "deg"],
        ),
        case(
            "bearing: grid not offered",
            bearing,
            Some(edit(b, "nx = 80", "nx = 81")),
            &["grid"],
        ),
        case(
            "bearing: NaN speed",
            bearing,
            Some(edit(b, "speed_rpm = 6000.0", "speed_rpm = nan")),
            &["operating.speed_rpm", "rpm"],
        ),
        case(
            "bearing: zero density",
            bearing,
            Some(edit(b, "density = 850.0 ", "density = 0.0 ")),
            &["fluid.density", "kg/m^3"],
        ),
        case(
            "bearing: negative Bunsen coefficient",
            bearing,
            Some(edit(b, "bunsen = 0.085", "bunsen = -0.085")),
            &["bunsen"],
        ),
        case(
            "bearing: negative supply pressure",
            bearing,
            Some(edit(
                b,
                "supply_pressure = 2.0e5",
                "supply_pressure = -2.0e5",
            )),
            &["supply_pressure", "Pa"],
        ),
        case(
            "bearing: preload of a lobed bore over 1",
            bearing,
            Some(edit(
                b,
                "# [geometry.multilobe]",
                "[geometry.multilobe]\nlobes = 3\npreload = 1.2\nfirst_lobe_deg = 90.0\n#",
            )),
            &["preload"],
        ),
        case(
            "bearing: unknown cavitation model",
            bearing,
            Some(edit(b, "model = \"two-phase\"", "model = \"elrod\"")),
            &["model"],
        ),
        case(
            "bearing: a load beyond the film's capacity",
            bearing,
            Some(edit(b, "load = [0.0, -2000.0]", "load = [0.0, -2.0e9]")),
            &["capacity", "touch the bore", "N"],
        ),
        case(
            "bearing: load and position both given",
            bearing,
            Some(edit(
                b,
                "# position = [0.0, -2.5e-5]",
                "position = [0.0, -2.5e-5]",
            )),
            &["operating"],
        ),
        case(
            "bearing: an empty file",
            bearing,
            Some(String::new()),
            &["geometry"],
        ),
        case("bearing: a binary file", bearing, None, &["UTF-8"]),
        case(
            "bearing: no such file",
            &["bearing", "{D}/missing.toml"],
            None,
            &["missing.toml"],
        ),
        case(
            "bearing: a folder for the file",
            &["bearing", "{D}"],
            None,
            &["cannot read"],
        ),
        case(
            "bearing: invalid TOML",
            bearing,
            Some("[geometry\nradius = 0.025\n".into()),
            &["line 1"],
        ),
        // --- whirl thrust
        case(
            "thrust: inner radius above the outer",
            thrust,
            Some(edit(t, "inner_radius = 0.008", "inner_radius = 0.020")),
            &["inner_radius", "m"],
        ),
        case(
            "thrust: no pads",
            thrust,
            Some(edit(t, "pads = 8 ", "pads = 0 ")),
            &["pads"],
        ),
        case(
            "thrust: groove wider than a pad pitch",
            thrust,
            Some(edit(t, "groove_deg = 10.0", "groove_deg = 50.0")),
            &["groove_deg", "deg"],
        ),
        case(
            "thrust: taper fraction over 1",
            thrust,
            Some(edit(t, "taper_fraction = 0.6", "taper_fraction = 1.6")),
            &["taper_fraction"],
        ),
        case(
            "thrust: negative load",
            thrust,
            Some(edit(t, "load = 200.0 ", "load = -200.0 ")),
            &["load", "N"],
        ),
        case(
            "thrust: pad grid not offered",
            thrust,
            Some(edit(t, "per_pad = [30, 12]", "per_pad = [31, 12]")),
            &["grid"],
        ),
        case(
            "thrust: a string for the viscosity",
            thrust,
            Some(edit(t, "viscosity = 0.01 ", "viscosity = \"thin\" ")),
            &["viscosity"],
        ),
        case(
            "thrust: unknown key",
            thrust,
            Some(edit(t, "[operating]", "[operating]\nspeed = 3")),
            &["speed"],
        ),
        case(
            "thrust: an empty file",
            thrust,
            Some(String::new()),
            &["geometry"],
        ),
        case("thrust: a binary file", thrust, None, &["UTF-8"]),
        // --- whirl modes
        case(
            "modes: disk on a node out of range",
            modes,
            Some(edit(r, "node = 5", "node = 99")),
            &["node"],
        ),
        case(
            "modes: negative element length",
            modes,
            Some(format!(
                "{rotor_head}[[shaft]]\nlength = -0.1\nouter_diameter = 0.03\n"
            )),
            &["length", "m"],
        ),
        case(
            "modes: zero diameter",
            modes,
            Some(format!(
                "{rotor_head}[[shaft]]\nlength = 0.1\nouter_diameter = 0.0\n"
            )),
            &["outer_diameter", "m"],
        ),
        case(
            "modes: inner diameter over the outer",
            modes,
            Some(format!(
                "{rotor_head}[[shaft]]\nlength = 0.1\nouter_diameter = 0.03\ninner_diameter = 0.04\n"
            )),
            &["inner_diameter"],
        ),
        case(
            "modes: no shaft",
            modes,
            Some(rotor_head.to_string()),
            &["shaft"],
        ),
        case(
            "modes: negative Young's modulus",
            modes,
            Some(edit(
                r,
                "youngs_modulus = 2.11e11",
                "youngs_modulus = -2.11e11",
            )),
            &["youngs_modulus", "Pa"],
        ),
        case(
            "modes: an empty file",
            modes,
            Some(String::new()),
            &["shaft"],
        ),
        case("modes: a binary file", modes, None, &["UTF-8"]),
        // --- whirl runup
        case(
            "runup: film on a node out of range",
            runup,
            Some(edit(j, "node = 10", "node = 99")),
            &["node"],
        ),
        case(
            "runup: max speed below min speed",
            runup,
            Some(edit(j, "max_rpm = 12000.0", "max_rpm = 500.0")),
            &["speed.max_rpm", "speed.min_rpm", "rev/min"],
        ),
        case(
            "runup: zero ramp duration",
            runup,
            Some(edit(j, "duration = 3.0 ", "duration = 0.0 ")),
            &["speed.duration", "s"],
        ),
        case(
            "runup: negative tolerance",
            runup,
            Some(edit(j, "rtol = 1.0e-4", "rtol = -1.0e-4")),
            &["rtol"],
        ),
        case(
            "runup: record node out of range",
            runup,
            Some(edit(j, "record_node = 5 ", "record_node = 50 ")),
            &["record_node"],
        ),
        case(
            "runup: unknown integrator",
            runup,
            Some(edit(j, "method = \"tr-bdf2\"", "method = \"euler\"")),
            &["method"],
        ),
        case(
            "runup: unknown key in a film",
            runup,
            Some(edit(j, "tilt = false ", "tilt = false\nwobble = 1 ")),
            &["wobble"],
        ),
        case(
            "runup: missing rotor file",
            runup,
            Some(edit(
                j,
                "rotor_file = \"jeffcott_rotor.toml\"",
                "rotor_file = \"nowhere.toml\"",
            )),
            &["nowhere.toml"],
        ),
        case(
            "runup: films that never lift the rotor",
            runup,
            Some(edit_speed(j)),
            &["touches the bore", "speed.min_rpm"],
        ),
        case(
            "runup: an empty file",
            runup,
            Some(String::new()),
            &["film"],
        ),
        case("runup: a binary file", runup, None, &["UTF-8"]),
        // --- whirl monitor
        case(
            "monitor: an empty file",
            monitor,
            Some(String::new()),
            &["header"],
        ),
        case(
            "monitor: a missing column",
            monitor,
            Some("time_s,x_m\n0.0,1e-6\n".into()),
            &["column"],
        ),
        case(
            "monitor: text in a number",
            monitor,
            Some("time_s,speed_rpm,x_m,y_m\n0.0,1000,abc,1e-6\n".into()),
            &["line 2"],
        ),
        case("monitor: a binary file", monitor, None, &["UTF-8"]),
        case(
            "monitor: no such file",
            &["monitor", "{D}/missing.csv"],
            None,
            &["missing.csv"],
        ),
        // --- whirl report
        case(
            "report: no run folder",
            &["report", "{D}/no-run"],
            None,
            &["timeseries.csv"],
        ),
        case(
            "report: an empty recording",
            &["report", "{D}"],
            None,
            &["timeseries.csv"],
        ),
        case(
            "report: negative orbit speed",
            &["report", "{D}", "--orbits", "-0.5"],
            None,
            &["--orbits"],
        ),
        case(
            "report: zero whip ratio",
            &["report", "{D}", "--whip-ratio", "0"],
            None,
            &["--whip-ratio"],
        ),
        case(
            "report: negative whip threshold",
            &["report", "{D}", "--whip-threshold", "-1e-6"],
            None,
            &["--whip-threshold", "m"],
        ),
        // --- whirl linear
        case(
            "linear: a scan of one speed",
            &["linear", "{F}", "--speeds", "1"],
            Some(example_text(j)),
            &["--speeds"],
        ),
    ]
}

/// The Jeffcott case run between 0.1 and 0.2 rpm: its films cannot carry the rotor there.
fn edit_speed(j: &str) -> String {
    edit(j, "min_rpm = 1000.0", "min_rpm = 0.1").replacen("max_rpm = 12000.0", "max_rpm = 0.2", 1)
}

/// A binary file: bytes that are not UTF-8 (a PNG header and noise).
fn binary() -> Vec<u8> {
    let mut v = b"\x89PNG\r\n\x1a\n".to_vec();
    v.extend((0..512u32).map(|i| (i.wrapping_mul(2_654_435_761) >> 13) as u8 | 0x80));
    v
}

fn run_case(c: &Case, dir: &Path) -> (bool, String, String) {
    // Each case in its own folder, with the example rotor files its case may reference.
    let _ = std::fs::remove_dir_all(dir);
    std::fs::create_dir_all(dir).unwrap();
    for f in ["jeffcott_rotor.toml", "turbocharger_rotor.toml"] {
        std::fs::copy(example(f), dir.join(f)).unwrap();
    }
    let file = dir.join("case.toml");
    match &c.file {
        Some(bytes) => std::fs::write(&file, bytes).unwrap(),
        None if c.says.contains(&"UTF-8") => std::fs::write(&file, binary()).unwrap(),
        None => {}
    }
    if c.name.starts_with("report: an empty recording") {
        std::fs::write(dir.join("timeseries.csv"), "").unwrap();
    }
    let args: Vec<String> = c
        .args
        .iter()
        .map(|a| {
            a.replace("{F}", file.to_str().unwrap())
                .replace("{D}", dir.to_str().unwrap())
        })
        .collect();
    let out = whirl().args(&args).output().unwrap();
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
    )
}

#[test]
fn every_bad_input_ends_with_one_line_naming_the_key_and_the_unit() {
    let cases = cases();
    assert!(cases.len() >= 50, "the catalogue has {} cases", cases.len());
    let root: PathBuf = temp_dir("bad-input");
    let mut failures = Vec::new();
    for (k, c) in cases.iter().enumerate() {
        let dir = root.join(format!("case{k}"));
        let (ok, err, stdout) = run_case(c, &dir);
        let line = err.trim();
        let mut why = Vec::new();
        if ok {
            why.push("exit status 0".to_string());
        }
        if line.contains("panicked") || line.contains("RUST_BACKTRACE") {
            why.push("a panic".into());
        }
        if line.lines().count() != 1 {
            why.push(format!("{} lines on stderr", line.lines().count()));
        }
        if line.to_lowercase().contains("nan") && !c.name.contains("NaN") {
            why.push("a NaN in the message".into());
        }
        for s in &c.says {
            if !line.contains(s) {
                why.push(format!("does not say `{s}`"));
            }
        }
        if !stdout.trim().is_empty() {
            why.push("printed results on stdout".into());
        }
        // A failed run-up leaves no summary that looks complete.
        if c.args[0] == "runup" && dir.join("out").join("summary.json").exists() {
            why.push("left out/summary.json".into());
        }
        if !why.is_empty() {
            failures.push(format!("{}: {} -- stderr: {line}", c.name, why.join(", ")));
        }
    }
    let _ = std::fs::remove_dir_all(&root);
    assert!(
        failures.is_empty(),
        "{} of {} bad inputs mishandled:\n{}",
        failures.len(),
        cases.len(),
        failures.join("\n")
    );
}
