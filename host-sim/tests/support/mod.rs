//! What the test binaries of whirl-sim (`host`, `cli`) share: the example cases, temporary
//! folders, the `whirl` binary and the synthetic run-up of the post-processing tests.
//!
//! Each binary includes this module from its `main.rs` with
//! `#[path = "../support/mod.rs"] mod support;` and uses a part of it, hence `dead_code` is
//! allowed here.
#![allow(dead_code)]

use std::ffi::OsStr;
use std::path::PathBuf;
use std::process::{Command, Output};

pub mod synthetic_run;

/// The repository's `examples/` folder.
pub fn examples_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join("examples")
}

/// Path of the example case `name` (a file of `examples/`, e.g. `"bearing.toml"`).
pub fn example(name: &str) -> PathBuf {
    examples_dir().join(name)
}

/// Text of the example case `name`.
pub fn example_text(name: &str) -> String {
    std::fs::read_to_string(example(name)).unwrap()
}

/// Text of the example case `name` with `edits` applied in order: each `(old, new)` replaces
/// the first occurrence of `old`, which must be there (an edit that silently does nothing
/// would test the unedited example).
pub fn edited_example(name: &str, edits: &[(&str, &str)]) -> String {
    let mut text = example_text(name);
    for (old, new) in edits {
        assert!(text.contains(old), "example lacks `{old}`");
        text = text.replacen(old, new, 1);
    }
    text
}

/// A folder of the system's temporary directory for this test process, created if missing:
/// `whirl-<tag>-<process id>`. Tests of one binary run in one process, so each names its own
/// `tag`.
pub fn temp_dir(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("whirl-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The `whirl` binary of this package, ready for arguments. A backtrace request in the
/// caller's environment is removed: it would add lines to the one-line errors the tests count.
pub fn whirl() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_whirl"));
    c.env_remove("RUST_BACKTRACE")
        .env_remove("RUST_LIB_BACKTRACE");
    c
}

/// Runs `whirl` with `args` to completion: exit status, stdout and stderr.
pub fn run<I, S>(args: I) -> Output
where
    I: IntoIterator<Item = S>,
    S: AsRef<OsStr>,
{
    whirl().args(args).output().unwrap()
}

/// Runs the `whirl` command `c` to completion, asserts that it succeeded (showing its
/// stderr if not) and parses its stdout as JSON.
pub fn json_of(c: &mut Command) -> serde_json::Value {
    let out = c.output().unwrap();
    assert!(
        out.status.success(),
        "whirl failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("stdout is JSON")
}
