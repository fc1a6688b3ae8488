//! CLI tests: the `whirl` binary end to end (case files in, JSON, tables, plots and one-line
//! errors out), one module per subcommand.
//!
//! One test binary: `cargo test -p whirl-sim --test cli`.

#[path = "../support/mod.rs"]
mod support;

mod bad_input;
mod bearing;
mod linear;
mod modes;
mod monitor;
mod report;
mod report_html;
mod resume;
mod runup;
mod thrust;
