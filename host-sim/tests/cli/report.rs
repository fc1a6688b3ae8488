//! `whirl report` end to end on a synthetic run-up with known answers
//! (tests/support/synthetic_run.rs): every file, the summary keys, and a bad record node.

use crate::support::synthetic_run::{DURATION, FILMS, NODE, SAMPLE_RATE, remove, synthetic_run};
use crate::support::{json_of, whirl};

/// Parses a `.npy` header: (shape, data offset).
fn npy_shape(bytes: &[u8]) -> (Vec<usize>, usize) {
    assert_eq!(&bytes[..8], b"\x93NUMPY\x01\x00");
    let len = u16::from_le_bytes([bytes[8], bytes[9]]) as usize;
    let header = std::str::from_utf8(&bytes[10..10 + len]).unwrap();
    assert!(header.contains("'descr': '<f8'") && header.contains("'fortran_order': False"));
    let shape = header
        .split("'shape': (")
        .nth(1)
        .unwrap()
        .split(')')
        .next()
        .unwrap();
    let shape = shape
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(|s| s.parse().unwrap())
        .collect();
    (shape, 10 + len)
}

#[test]
fn whirl_report_writes_every_file_and_the_summary_keys() {
    let dir = synthetic_run("cli");
    let printed = json_of(
        whirl()
            .arg("report")
            .arg(&dir)
            .args(["--orbits", "0.3,0.62,0.97"]),
    );
    let text = std::fs::read_to_string(dir.join("summary.json")).unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(printed, v, "stdout is the summary");
    for key in [
        "synchronous_resonance_f_rot",
        "synchronous_resonance_amplitude",
        "whip_onset_f_rot",
        "whip_frequency_f",
        "whip_threshold",
        "max_amplitude",
        "max_amplitude_f_rot",
        "max_speed_rpm",
        "min_speed_rpm",
        "duration_s",
        "record_node",
        "films",
        "wall_time_s",
        "steps",
        "film_solves",
        "rejected_steps",
        "integrator",
        "stft",
        "whip_criterion",
        "film_extremes",
        "orbits",
        "files",
    ] {
        assert!(v.get(key).is_some(), "summary.json lacks `{key}`");
    }
    assert!(v["whip_onset_f_rot"].is_number() && v["synchronous_resonance_f_rot"].is_number());
    assert_eq!(v["orbits"].as_array().unwrap().len(), 3);
    let pngs = [
        "spectrogram.png".to_string(),
        "envelope.png".into(),
        "eccentricity.png".into(),
        "fmin.png".into(),
        format!("orbit_{NODE}.png"),
        format!("orbit_{}.png", FILMS[0]),
        format!("orbit_{}.png", FILMS[1]),
    ];
    let files: Vec<&str> = v["files"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f.as_str().unwrap())
        .collect();
    for png in &pngs {
        assert!(files.contains(&png.as_str()), "{png} not listed");
        let bytes = std::fs::read(dir.join(png)).unwrap();
        assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "{png}");
        // A drawn chart with axes, labels and data, not an empty canvas.
        assert!(bytes.len() > 20_000, "{png}: {} bytes", bytes.len());
    }
    // NumPy files: shapes match the CSV and the spectrogram settings.
    let columns = std::fs::read_to_string(dir.join("columns.txt")).unwrap();
    let names: Vec<&str> = columns.lines().collect();
    assert_eq!(names[..2], ["time_s", "speed_rpm"]);
    let n = (DURATION * SAMPLE_RATE) as usize + 1;
    let bytes = std::fs::read(dir.join("timeseries.npy")).unwrap();
    let (shape, offset) = npy_shape(&bytes);
    assert_eq!(shape, vec![n, names.len()]);
    assert_eq!(bytes.len() - offset, n * names.len() * 8);
    assert_eq!(offset % 64, 0);
    // Row 1, column 0 is the second time sample.
    let at = offset + names.len() * 8;
    let t1 = f64::from_le_bytes(bytes[at..at + 8].try_into().unwrap());
    assert!((t1 - 1.0 / SAMPLE_RATE).abs() < 1e-12);
    let frames = v["stft"]["frames"].as_u64().unwrap() as usize;
    let bytes = std::fs::read(dir.join("spectrogram.npy")).unwrap();
    let (shape, offset) = npy_shape(&bytes);
    assert_eq!(shape[0], frames);
    assert_eq!(bytes.len() - offset, shape[0] * shape[1] * 8);
    let bytes = std::fs::read(dir.join("spectrogram_f.npy")).unwrap();
    assert_eq!(npy_shape(&bytes).0, vec![shape[1]]);
    let frames_csv = std::fs::read_to_string(dir.join("frames.csv")).unwrap();
    assert_eq!(frames_csv.lines().count(), frames + 1);

    // Bad input: one line naming the problem, non-zero exit.
    let out = whirl()
        .arg("report")
        .arg(&dir)
        .args(["--record-node", "nowhere"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("x_nowhere_m") && err.lines().count() == 1,
        "{err}"
    );
    remove(&dir);
}

/// A film that `run.json` names a thrust face gets no orbit plot (it moves axially); the
/// others keep theirs.
#[test]
fn thrust_faces_get_no_orbit_plot() {
    let dir = synthetic_run("cli-thrust");
    let run = dir.join("run.json");
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&run).unwrap()).unwrap();
    v["thrust_films"] = serde_json::json!([FILMS[1]]);
    std::fs::write(&run, serde_json::to_string(&v).unwrap()).unwrap();
    let s = json_of(whirl().arg("report").arg(&dir));
    let files: Vec<&str> = s["files"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f.as_str().unwrap())
        .collect();
    assert!(files.contains(&format!("orbit_{}.png", FILMS[0]).as_str()));
    assert!(!files.contains(&format!("orbit_{}.png", FILMS[1]).as_str()));
    assert!(!dir.join(format!("orbit_{}.png", FILMS[1])).exists());
    remove(&dir);
}
