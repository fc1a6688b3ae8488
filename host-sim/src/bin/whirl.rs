//! `whirl`: rotors on hydrodynamic bearings from the command line.

use clap::{Parser, Subcommand};

/// Rotors on hydrodynamic (oil-film) bearings: films, rotors, run-ups.
///
/// All inputs and outputs are SI (m, kg, s, Pa, N, K) unless a key says otherwise
/// (`speed_rpm`, `*_deg`). Case files are TOML; see docs/ for every key.
#[derive(Parser)]
#[command(name = "whirl", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {}

fn main() -> anyhow::Result<()> {
    let cli = Cli::parse();
    match cli.command {}
}
