//! Implementations of the `whirl` subcommands. Each submodule owns one subcommand: its
//! argument struct (clap derive) and its `run` function; `checkpoint` holds the run-up's
//! checkpoint files.

pub mod bearing;
pub mod checkpoint;
pub mod linear;
pub mod modes;
pub mod monitor;
pub mod report;
pub mod runup;
pub mod thrust;
