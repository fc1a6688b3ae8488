//! `whirl runup` checkpoints and `--resume`: a run killed (SIGKILL at a random point) or
//! interrupted (SIGINT) and resumed writes the same `timeseries.csv`, bytes, and the same
//! `summary.json` figures as a run that was never stopped; a corrupt or truncated latest
//! checkpoint is refused and the previous one used; a checkpoint of another case is refused.

use crate::support::{example, example_text, temp_dir, whirl};
use std::path::{Path, PathBuf};
use std::process::{Child, Stdio};
use std::time::{Duration, Instant};

/// The Jeffcott example with its rotor file's absolute path and the ramp `duration` s.
fn jeffcott_case(dir: &Path, duration: &str) -> PathBuf {
    let rotor = example("jeffcott_rotor.toml");
    let text = example_text("jeffcott.toml")
        .replace(
            "rotor_file = \"jeffcott_rotor.toml\"",
            &format!("rotor_file = {:?}", rotor.display().to_string()),
        )
        .replace("duration = 3.0 ", &format!("duration = {duration} "));
    assert!(
        text.contains(&format!("duration = {duration} ")),
        "precondition: ramp set"
    );
    let case = dir.join(format!("jeffcott-{duration}.toml"));
    std::fs::write(&case, text).unwrap();
    case
}

/// `timeseries.csv` and the figures of `summary.json` (without the wall times and the
/// case's name, which differ between runs).
fn outputs(dir: &Path) -> (Vec<u8>, serde_json::Value) {
    let csv = std::fs::read(dir.join("timeseries.csv")).unwrap();
    let mut s: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("summary.json")).unwrap()).unwrap();
    let o = s.as_object_mut().unwrap();
    for k in [
        "wall_time_s",
        "thermal_wall_time_s",
        "thermal_energy_wall_time_s",
        "case",
    ] {
        o.remove(k);
    }
    // The cost's counts must agree too; its times cannot.
    strip_times(&mut s);
    (csv, s)
}

/// Removes every key that holds a wall time (`…_s`, `wall_ms`) from `v`, recursively.
fn strip_times(v: &mut serde_json::Value) {
    if let Some(o) = v.as_object_mut() {
        o.retain(|k, _| !(k.ends_with("_s") || k == "wall_ms"));
        for x in o.values_mut() {
            strip_times(x);
        }
    }
}

fn spawn(case: &Path, out: &Path, extra: &[&str]) -> Child {
    whirl()
        .arg("runup")
        .arg(case)
        .args(["--preset", "quick", "--quiet", "--out"])
        .arg(out)
        .args(extra)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

fn complete(case: &Path, out: &Path, extra: &[&str]) {
    let o = spawn(case, out, extra).wait_with_output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

/// Resumes `dir` (the case from its `resume.json`); returns stderr.
fn resume(dir: &Path) -> String {
    let o = whirl()
        .args(["runup", "--quiet", "--resume"])
        .arg(dir)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert!(o.status.success(), "resume failed: {err}");
    err
}

/// Waits until `dir` holds a checkpoint (panics after a minute or if the run ended).
fn wait_for_checkpoint(child: &mut Child, dir: &Path) {
    let t0 = Instant::now();
    while !dir.join("checkpoint.bin").exists() {
        assert!(
            child.try_wait().unwrap().is_none(),
            "run ended before a checkpoint"
        );
        assert!(
            t0.elapsed() < Duration::from_secs(60),
            "no checkpoint within 60 s"
        );
        std::thread::sleep(Duration::from_millis(5));
    }
}

/// A pseudo-random delay of up to `max_ms` (from the clock: each run kills elsewhere).
fn random_delay(max_ms: u64) -> Duration {
    let ns = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .unwrap()
        .subsec_nanos();
    Duration::from_millis(u64::from(ns) % max_ms.max(1))
}

/// Kill -9 at a random point after the first checkpoint, resume: the same outputs as the
/// uninterrupted reference. Returns the killed run's folder.
fn killed_and_resumed(case: &Path, reference: &Path, dir: &Path, extra: &[&str], max_ms: u64) {
    let mut child = spawn(case, dir, extra);
    wait_for_checkpoint(&mut child, dir);
    std::thread::sleep(random_delay(max_ms));
    let finished = child.try_wait().unwrap().is_some();
    let _ = child.kill();
    let _ = child.wait();
    assert!(!finished, "the run ended before it was killed: lengthen it");
    resume(dir);
    assert!(
        outputs(dir) == outputs(reference),
        "resumed outputs differ from the reference"
    );
}

/// The Jeffcott quick run-up (ramp shortened to 0.4 s: 2 cores, CI budget), killed at a
/// random point and resumed; then interrupted by SIGINT and resumed; then resumed once more
/// from a corrupt and from a truncated latest checkpoint (the previous one is used); and a
/// checkpoint of another case is refused.
#[test]
fn runup_resume_after_kill_sigint_and_corrupt_checkpoint_is_bitwise() {
    let dir = temp_dir("runup-resume");
    let case = jeffcott_case(&dir, "0.4");
    let reference = dir.join("reference");
    // Checkpoints as often as the tests need them (every 50 steps); the reference runs
    // without: checkpoints do not change the run.
    let ck = [
        "--checkpoint-every",
        "0.05",
        "--checkpoint-every-steps",
        "50",
    ];
    complete(&case, &reference, &["--checkpoint-every", "0"]);
    assert!(!reference.join("checkpoint.bin").exists());

    killed_and_resumed(&case, &reference, &dir.join("killed"), &ck, 1500);

    // SIGINT: the run finishes its step, writes its checkpoint and says how to resume.
    let sigint = dir.join("sigint");
    let child = spawn(&case, &sigint, &["--checkpoint-every", "0"]);
    // Started: resume.json is written before the static start.
    let t0 = Instant::now();
    while !sigint.join("timeseries.csv").exists() {
        assert!(t0.elapsed() < Duration::from_secs(60));
        std::thread::sleep(Duration::from_millis(5));
    }
    std::thread::sleep(Duration::from_millis(300) + random_delay(500));
    let pid = child.id().to_string();
    assert!(
        std::process::Command::new("kill")
            .args(["-INT", &pid])
            .status()
            .unwrap()
            .success()
    );
    let o = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success(), "an interrupted run exits non-zero");
    assert!(
        err.contains("interrupted at t = ")
            && err.contains("--resume")
            && !err.contains("panicked"),
        "{err}"
    );
    assert!(sigint.join("checkpoint.bin").exists());
    resume(&sigint);
    assert!(
        outputs(&sigint) == outputs(&reference),
        "SIGINT + resume differs"
    );

    // A corrupt latest checkpoint (one byte flipped), then a truncated one: refused with a
    // warning, the previous one used, the same outputs.
    let killed = dir.join("killed");
    assert!(killed.join("checkpoint.prev.bin").exists());
    for damage in ["flip", "truncate"] {
        let file = killed.join("checkpoint.bin");
        let mut bytes = std::fs::read(&file).unwrap();
        if damage == "flip" {
            let mid = bytes.len() / 2;
            bytes[mid] ^= 0x40;
        } else {
            bytes.truncate(bytes.len() * 2 / 3);
        }
        std::fs::write(&file, &bytes).unwrap();
        let err = resume(&killed);
        assert!(
            err.contains("checkpoint.bin") && err.contains("trying the previous"),
            "{damage}: {err}"
        );
        assert!(
            outputs(&killed) == outputs(&reference),
            "{damage}: resumed outputs differ"
        );
    }

    // A checkpoint of another case (a longer ramp) is refused, and the folder is left as it
    // was (its resume.json still names its own case).
    let before = std::fs::read(killed.join("resume.json")).unwrap();
    let other = jeffcott_case(&dir, "0.5");
    let o = whirl()
        .arg("runup")
        .arg(&other)
        .args(["--preset", "quick", "--quiet", "--resume"])
        .arg(&killed)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success());
    assert!(
        err.contains("another case") && !err.contains("panicked"),
        "{err}"
    );
    assert_eq!(std::fs::read(killed.join("resume.json")).unwrap(), before);
    let _ = std::fs::remove_dir_all(&dir);
}

/// The reference turbocharger's quick run-up (floating rings, thrust faces, lumped thermal;
/// its ramp shortened to 0.1 s for the CI budget), killed at a random point and resumed:
/// the same outputs as the uninterrupted run.
#[test]
fn runup_resume_turbocharger_after_kill_is_bitwise() {
    let dir = temp_dir("runup-resume-tc");
    let rotor = example("turbocharger_rotor.toml");
    let text = example_text("turbocharger.toml");
    let text = text
        .replace(
            "rotor_file = \"turbocharger_rotor.toml\"",
            &format!("rotor_file = {:?}", rotor.display().to_string()),
        )
        .replacen("duration = 10.0 ", "duration = 0.1 ", 1);
    assert!(
        text.contains("duration = 0.1 "),
        "precondition: ramp shortened"
    );
    let case = dir.join("turbocharger.toml");
    std::fs::write(&case, text).unwrap();
    let reference = dir.join("reference");
    complete(&case, &reference, &["--checkpoint-every", "0"]);
    let ck = ["--checkpoint-every", "0", "--checkpoint-every-steps", "100"];
    killed_and_resumed(&case, &reference, &dir.join("killed"), &ck, 1000);
    let _ = std::fs::remove_dir_all(&dir);
}

/// A solver failure ends the run (here a 20 g m unbalance makes the journal touch the bore:
/// the step size collapses) with the time, speed, film and reason, keeps the recording up to
/// the last accepted step and writes a checkpoint of that step.
#[test]
fn runup_failure_keeps_the_recording_and_a_checkpoint() {
    let dir = temp_dir("runup-failure");
    let case = jeffcott_case(&dir, "0.4");
    let text = std::fs::read_to_string(&case).unwrap().replacen(
        "magnitude = 1.0e-5 ",
        "magnitude = 2.0e-2 ",
        1,
    );
    assert!(
        text.contains("magnitude = 2.0e-2 "),
        "precondition: unbalance set"
    );
    std::fs::write(&case, text).unwrap();
    let out = dir.join("out");
    let o = spawn(&case, &out, &["--checkpoint-every", "0"])
        .wait_with_output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success());
    for key in [
        "step size collapsed",
        " s (",
        "rpm",
        "gap closed",
        "timeseries.csv",
        "checkpoint.bin",
    ] {
        assert!(err.contains(key), "{key:?} missing: {err}");
    }
    // Either journal of the symmetric rotor may touch first.
    assert!(
        err.contains("film left") || err.contains("film right"),
        "the film missing: {err}"
    );
    assert!(!err.contains("panicked"), "{err}");
    let rows = std::fs::read_to_string(out.join("timeseries.csv"))
        .unwrap()
        .lines()
        .count();
    assert!(rows > 100, "the recording is kept ({rows} lines)");
    assert!(out.join("checkpoint.bin").exists());
    let _ = std::fs::remove_dir_all(&dir);
}
