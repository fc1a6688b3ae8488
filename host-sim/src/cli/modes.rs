//! `whirl modes`: damped natural frequencies, log decrements, whirl directions and critical
//! speeds of a rotor on linear bearings over a list of speeds (Campbell diagram).

use std::io::Write;
use std::path::PathBuf;

use serde::Serialize;

use crate::SimError;
use crate::config::ModesCase;
use crate::rotor::{Campbell, ModalOptions, RAD_PER_S_PER_RPM, Reduction, Rotor, campbell};

/// Arguments of `whirl modes`.
#[derive(Debug, Clone, clap::Args)]
#[command(
    about = "Campbell diagram of a rotor on linear bearings: damped natural frequencies, log \
             decrement, forward/backward whirl and critical speeds",
    long_about = "Campbell diagram of a rotor on linear bearings.\n\n\
        Reads a rotor case (TOML: [material], [[shaft]], [[disk]], [[bearing]], [analysis]; \
        see docs/rotor.md), solves the damped eigenproblem at every speed of \
        analysis.speeds_rpm and prints, per speed, the damped natural frequencies (Hz), the \
        logarithmic decrements and the whirl direction of the lowest analysis.modes modes \
        (rigid-body and overdamped modes are left out), then the critical speeds (forward \
        whirl crossing the 1x line, interpolated between speeds).\n\n\
        Example: whirl modes examples/jeffcott_rotor.toml --plot campbell.png"
)]
pub struct ModesArgs {
    /// Rotor case file (TOML).
    pub rotor: PathBuf,
    /// Print machine-readable JSON on stdout instead of the table:
    /// {"modes": [{"speed_rpm", "frequencies_hz", "log_dec", "whirl"}], "critical_speeds_rpm"}.
    #[arg(long)]
    pub json: bool,
    /// Also write the Campbell diagram (frequency over speed, forward/backward whirl, 1x line,
    /// critical speeds) as a PNG to this path.
    #[arg(long, value_name = "PNG")]
    pub plot: Option<PathBuf>,
}

/// JSON output of `whirl modes --json`.
#[derive(Debug, Clone, Serialize)]
pub struct ModesReport {
    /// One entry per analysis speed.
    pub modes: Vec<SpeedModes>,
    /// Critical speeds, rpm.
    pub critical_speeds_rpm: Vec<f64>,
}

/// Modes at one speed, sorted by frequency.
#[derive(Debug, Clone, Serialize)]
pub struct SpeedModes {
    /// Spin speed, rpm.
    pub speed_rpm: f64,
    /// Damped natural frequencies, Hz.
    pub frequencies_hz: Vec<f64>,
    /// Logarithmic decrements, dimensionless.
    pub log_dec: Vec<f64>,
    /// Whirl directions, "forward" or "backward".
    pub whirl: Vec<crate::rotor::Whirl>,
}

impl ModesReport {
    /// Report of a Campbell diagram.
    pub fn new(c: &Campbell) -> Self {
        Self {
            modes: c
                .results
                .iter()
                .map(|r| SpeedModes {
                    speed_rpm: r.speed / RAD_PER_S_PER_RPM,
                    frequencies_hz: r.modes.iter().map(|m| m.frequency_hz).collect(),
                    log_dec: r.modes.iter().map(|m| m.log_dec).collect(),
                    whirl: r.modes.iter().map(|m| m.whirl).collect(),
                })
                .collect(),
            critical_speeds_rpm: c
                .critical_speeds
                .iter()
                .map(|s| s.speed / RAD_PER_S_PER_RPM)
                .collect(),
        }
    }
}

/// The rotor of a loaded case and its Campbell diagram over `analysis.speeds_rpm`.
pub fn solve(case: &ModesCase) -> Result<(Rotor, Campbell), SimError> {
    let speeds = case.speeds()?;
    let rotor = case.rotor().build()?;
    let mut options = ModalOptions::new(case.analysis.modes);
    match case.analysis.interior_modes {
        Some(0) => options.reduction = Reduction::Full,
        Some(n) => options.reduction = Reduction::CraigBampton { interior_modes: n },
        None => {}
    }
    let diagram = campbell(&rotor, &speeds, &options)?;
    Ok((rotor, diagram))
}

/// The text of `whirl modes --json` (the Python package calls this too).
pub fn json(report: &ModesReport) -> Result<String, SimError> {
    serde_json::to_string_pretty(report).map_err(|e| SimError::output("stdout (JSON)", e))
}

/// Runs `whirl modes`: results on stdout, the plot path (if any) on stderr.
pub fn run(args: &ModesArgs) -> Result<(), SimError> {
    let path = args.rotor.display().to_string();
    let text = std::fs::read_to_string(&args.rotor).map_err(|e| SimError::Parse {
        path: path.clone(),
        reason: e.to_string(),
    })?;
    let case = ModesCase::from_toml(&path, &text)?;
    let (rotor, diagram) = solve(&case)?;
    let report = ModesReport::new(&diagram);
    let out_err = |e: std::io::Error| SimError::output("stdout", e);
    let mut out = std::io::stdout().lock();
    if args.json {
        writeln!(out, "{}", json(&report)?).map_err(out_err)?;
    } else {
        write_table(&mut out, &report, rotor.n_nodes(), rotor.total_mass()).map_err(out_err)?;
    }
    if let Some(png) = &args.plot {
        let name = args
            .rotor
            .file_stem()
            .map_or("rotor".into(), |s| s.to_string_lossy().into_owned());
        diagram.write_png(png, &format!("Campbell diagram: {name}"))?;
        eprintln!("wrote {}", png.display());
    }
    Ok(())
}

fn write_table(
    out: &mut impl Write,
    r: &ModesReport,
    nodes: usize,
    mass: f64,
) -> std::io::Result<()> {
    writeln!(out, "rotor: {nodes} nodes, {:.3} kg", mass)?;
    for s in &r.modes {
        writeln!(out, "\nspeed {:.0} rpm", s.speed_rpm)?;
        writeln!(out, "  mode  frequency (Hz)  log dec   whirl")?;
        for (i, ((f, d), w)) in s
            .frequencies_hz
            .iter()
            .zip(&s.log_dec)
            .zip(&s.whirl)
            .enumerate()
        {
            let w = match w {
                crate::rotor::Whirl::Forward => "forward",
                crate::rotor::Whirl::Backward => "backward",
            };
            writeln!(out, "  {:>4}  {:>14.3}  {:>8.4}  {w}", i + 1, f, d)?;
        }
    }
    if r.critical_speeds_rpm.is_empty() {
        writeln!(out, "\ncritical speeds: none in the speed range")?;
    } else {
        let list: Vec<String> = r
            .critical_speeds_rpm
            .iter()
            .map(|s| format!("{s:.0}"))
            .collect();
        writeln!(
            out,
            "\ncritical speeds (forward whirl = 1x): {} rpm",
            list.join(", ")
        )?;
    }
    Ok(())
}
