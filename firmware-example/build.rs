//! Build script: places `memory.x` for cortex-m-rt's `link.x`, and computes on the host the
//! results the firmware must reproduce (same kernel code, same f32 inputs) into
//! `OUT_DIR/expected.rs`.

use core::fmt::Write as _;
use std::path::PathBuf;
use std::{env, fs};

#[allow(dead_code)]
mod cases {
    include!("src/cases.rs");
}

#[allow(dead_code)]
mod recording {
    include!("src/recording.rs");
}

fn main() {
    let out = PathBuf::from(env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"));

    fs::copy("memory.x", out.join("memory.x")).expect("copy memory.x to OUT_DIR");
    println!("cargo:rustc-link-search={}", out.display());
    println!("cargo:rustc-link-arg-bins=-Tlink.x");
    println!("cargo:rerun-if-changed=memory.x");
    println!("cargo:rerun-if-changed=src/cases.rs");
    println!("cargo:rerun-if-changed=src/recording.rs");
    println!("cargo:rerun-if-changed=../kernel/src");
    println!("cargo:rerun-if-changed=../monitor/src");

    // The `deliberate-mismatch` feature shifts one expected value by 1e-3 (relative), far
    // outside the tolerance: the firmware must then report a mismatch and exit non-zero.
    let perturb = env::var_os("CARGO_FEATURE_DELIBERATE_MISMATCH").is_some();

    let mut rows = String::new();
    for (k, case) in cases::CASES.iter().enumerate() {
        let mut got = match (case.eval)(&case.inputs) {
            Ok(v) => v,
            Err(e) => panic!("case {} fails on the host: {e}", case.name),
        };
        assert!(
            !case.outputs.is_empty() && case.outputs.len() <= cases::SLOTS,
            "case {}: 1..={} outputs",
            case.name,
            cases::SLOTS
        );
        if perturb && k == 0 {
            got[0] *= 1.0 + 1e-3;
        }
        let bits: Vec<String> = got
            .iter()
            .map(|v| format!("f32::from_bits({:#010x})", v.to_bits()))
            .collect();
        let shown: Vec<String> = got[..case.outputs.len()]
            .iter()
            .map(|v| format!("{v:e}"))
            .collect();
        writeln!(rows, "    // {}: {}", case.name, shown.join(", ")).unwrap();
        writeln!(rows, "    ({:?}, [{}]),", case.name, bits.join(", ")).unwrap();
    }
    let n = cases::CASES.len();
    let text = format!(
        "/// Name and host result of each case, in the order of `CASES`.\n\
         pub const EXPECTED: [(&str, crate::cases::Values); {n}] = [\n{rows}];\n"
    );
    fs::write(out.join("expected.rs"), text).expect("write expected.rs");

    monitor_expected(&out, perturb);
}

/// The probe recording (`OUT_DIR/recording.bin`) and what the monitor makes of it on the
/// host (`OUT_DIR/expected_monitor.rs`): the events and the film model's estimates at the
/// recording's last static position.
fn monitor_expected(out: &std::path::Path, perturb: bool) {
    let bytes = synthetic_recording();
    fs::write(out.join("recording.bin"), &bytes).expect("write recording.bin");
    let mut monitor = whirl_monitor::Monitor::new(recording::config()).expect("monitor config");
    let mut events = Vec::new();
    let mut blocks = 0usize;
    recording::run(&mut monitor, &bytes, |e| events.push(e), |_| blocks += 1);
    assert!(
        events.len() >= 3,
        "the recording raises its events on the host: {events:?}"
    );
    let last = *monitor
        .last_block()
        .expect("the recording has analysed blocks");
    let film = recording::bearing().expect("the monitor's bearing");
    let mut model = Box::new(whirl_monitor::FilmModel::new());
    let est = recording::model_updates(
        &mut model,
        &film,
        last.static_position,
        last.speed_rpm,
        |f| f(),
    );
    let mut text = String::new();
    writeln!(
        text,
        "/// Blocks of the recording.\npub const BLOCKS: usize = {blocks};"
    )
    .unwrap();
    writeln!(
        text,
        "/// The events the host's monitor raises on the recording: kind, time (s), speed \
         (rpm), value.\npub const EVENTS: [crate::recording::EventRecord; {}] = [",
        events.len()
    )
    .unwrap();
    for (k, (kind, t, s, v)) in events.iter().enumerate() {
        // The mismatch self-test perturbs the first event's value.
        let v = if perturb && k == 0 {
            v * (1.0 + 1e-3)
        } else {
            *v
        };
        writeln!(
            text,
            "    // {kind} at {t:.4} s, {s:.1} rpm: {v:e}\n    ({kind:?}, f64::from_bits({:#018x}), \
             f32::from_bits({:#010x}), f32::from_bits({:#010x})),",
            t.to_bits(),
            s.to_bits(),
            v.to_bits()
        )
        .unwrap();
    }
    writeln!(text, "];").unwrap();
    writeln!(
        text,
        "/// The static position (m) and speed (rpm) of the recording's last block.\n\
         pub const LAST_BLOCK: ([f32; 2], f32) = ([f32::from_bits({:#010x}), f32::from_bits({:#010x})], \
         f32::from_bits({:#010x}));",
        last.static_position[0].to_bits(),
        last.static_position[1].to_bits(),
        last.speed_rpm.to_bits()
    )
    .unwrap();
    writeln!(text, "/// The film model's estimates there, cold then warm.\npub const ESTIMATES: [[f32; 8]; 2] = [").unwrap();
    for e in &est {
        let e = e.as_ref().expect("the model update on the host");
        let v: Vec<String> = recording::estimate_values(e)
            .iter()
            .map(|v| format!("f32::from_bits({:#010x})", v.to_bits()))
            .collect();
        writeln!(text, "    [{}],", v.join(", ")).unwrap();
    }
    writeln!(text, "];").unwrap();
    fs::write(out.join("expected_monitor.rs"), text).expect("write expected_monitor.rs");
}

/// A run-up of a journal in its bearing, as the probes and the tacho would record it: the
/// speed ramps from 2 500 to 8 000 rpm in 3 s; the journal's static position rises 10 µm
/// (the film's eccentricity falling with speed) from (8, −22) µm; a forward 1x orbit of 6 µm,
/// an elliptic 2x of 1.5 µm, probe noise of 0.3 µm rms; an oil whirl at 0.47x that grows from
/// zero at 4 500 rpm to 12 µm at 8 000 rpm and locks onto the rotor's natural frequency
/// (0.47 × 6 500 rpm) from 6 500 rpm on (oil whip). Quantised to the recording's counts.
fn synthetic_recording() -> Vec<u8> {
    use core::f64::consts::TAU;
    let rate = recording::RATE as f64;
    let (rpm0, rpm1, duration) = (2500.0f64, 8000.0f64, 3.0f64);
    let rpm = |t: f64| rpm0 + (rpm1 - rpm0) * t / duration;
    // Shaft angle of the linear ramp, rad.
    let angle = |t: f64| TAU / 60.0 * (rpm0 * t + 0.5 * (rpm1 - rpm0) / duration * t * t);
    let t_lock = (6500.0 - rpm0) / (rpm1 - rpm0) * duration;
    let f_whip = 0.47 * 6500.0 / 60.0;
    let mut lcg = 0x2545_f491_4f6c_dd1du64;
    let mut noise = || {
        let mut s = 0.0;
        for _ in 0..4 {
            lcg = lcg
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            s += (lcg >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
        }
        0.3e-6 * s * 3.0f64.sqrt()
    };
    let n = (duration * rate) as usize;
    let mut bytes = Vec::with_capacity(n * recording::SAMPLE_BYTES);
    for i in 0..n {
        let t = i as f64 / rate;
        let s = rpm(t);
        let phi = angle(t);
        let rise = 10e-6 * t / duration;
        let whirl = (12e-6 * (s - 4500.0) / 3500.0).max(0.0);
        let psi = if t < t_lock {
            0.47 * phi
        } else {
            0.47 * angle(t_lock) + TAU * f_whip * (t - t_lock)
        };
        let x = 8e-6 + 6e-6 * phi.cos() + 1.5e-6 * (2.0 * phi).cos() + whirl * psi.cos() + noise();
        let y = -22e-6
            + rise
            + 6e-6 * phi.sin()
            + 0.75e-6 * (2.0 * phi).sin()
            + whirl * psi.sin()
            + noise();
        let counts = |v: f64| (v / recording::METRES_PER_COUNT as f64).round() as i16;
        bytes.extend_from_slice(&counts(x).to_le_bytes());
        bytes.extend_from_slice(&counts(y).to_le_bytes());
        bytes.extend_from_slice(&(s.round() as u16).to_le_bytes());
    }
    bytes
}
