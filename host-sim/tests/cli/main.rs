//! CLI tests: the `whirl` binary end to end (case files in, JSON, tables, plots and one-line
//! errors out), one module per subcommand.
//!
//! One test binary: `cargo test -p whirl-sim --test cli`.

#[path = "../support/mod.rs"]
mod support;

mod bearing;
mod modes;
mod monitor;
mod report;
mod resume;
mod runup;
mod thrust;
