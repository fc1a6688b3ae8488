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
enum Command {
    /// Campbell diagram of a rotor on linear bearings (damped modes, log dec, critical speeds).
    Modes(whirl_sim::cli::modes::ModesArgs),
    /// One journal film: static equilibrium under a load (or a prescribed position), film
    /// extremes, friction, flows and the 8 linearised coefficients.
    ///
    /// A case with `[ring]` is a floating ring (both films, the ring's speed and position).
    /// `[thermal] model` sets the oil's temperature: "isothermal" (default), "lumped" (one
    /// energy balance per film), "adiabatic" or "3d" (the energy equation across the gap,
    /// with the shaft, ring and housing conducting for "3d"). Case format:
    /// docs/bearing-case.md, thermal keys: docs/thermal.md; example: examples/bearing.toml.
    Bearing(whirl_sim::cli::bearing::BearingArgs),
    /// Post-process a run-up folder: spectrogram, envelope, eccentricities, orbits,
    /// summary.json (resonance, oil whip onset and frequency) and report.html.
    Report(whirl_sim::cli::report::ReportArgs),
    /// One thrust-bearing face (tapered sector pads, feed grooves): the film at a gap or the
    /// axial equilibrium under a load, tilting moments, friction, flows and the 3x3
    /// coefficients in (z, beta_X, beta_Y).
    Thrust(whirl_sim::cli::thrust::ThrustArgs),
    /// Nonlinear run-up through the speed range on oil films solved at every step; without a
    /// case, the built-in reference turbocharger at the quick preset.
    Runup(whirl_sim::cli::runup::RunUpArgs),
    /// The run-up's model linearised at a scan of constant speeds: unbalance response, damped
    /// modes, linear unbalance resonance and oil-whip threshold (seconds, not minutes).
    Linear(whirl_sim::cli::linear::LinearArgs),
    // No doc comment: it would replace the command's own long help (MonitorArgs).
    Monitor(whirl_sim::cli::monitor::MonitorArgs),
}

/// Prints a command's text on stdout. A reader that closed the pipe early (`whirl ... | head`)
/// has what it wanted: that ends the command without an error (`println!` would panic).
fn out(text: &str) -> std::io::Result<()> {
    use std::io::Write;
    let mut stdout = std::io::stdout().lock();
    match writeln!(stdout, "{text}").and_then(|()| stdout.flush()) {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        r => r,
    }
}

fn main() -> std::process::ExitCode {
    let cli = Cli::parse();
    let result: anyhow::Result<()> = (|| {
        match cli.command {
            Command::Modes(args) => whirl_sim::cli::modes::run(&args)?,
            Command::Bearing(args) => out(&whirl_sim::cli::bearing::run(&args)?)?,
            Command::Report(args) => whirl_sim::cli::report::run(&args)?,
            Command::Runup(args) => {
                whirl_sim::cli::runup::stop_on_signals()?;
                out(&whirl_sim::cli::runup::run(&args)?)?;
            }
            Command::Linear(args) => out(&whirl_sim::cli::linear::run(&args)?)?,
            Command::Thrust(args) => out(&whirl_sim::cli::thrust::run(&args)?)?,
            Command::Monitor(args) => out(&whirl_sim::cli::monitor::run(&args)?)?,
        }
        Ok(())
    })();
    match result {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            // One line: the error and its causes.
            // An error whose message already ends with its cause's text is not repeated.
            let mut line = String::new();
            for cause in e.chain().map(|c| c.to_string()) {
                if !line.ends_with(&cause) {
                    if !line.is_empty() {
                        line += ": ";
                    }
                    line += &cause;
                }
            }
            eprintln!("whirl: {line}");
            std::process::ExitCode::from(2)
        }
    }
}
