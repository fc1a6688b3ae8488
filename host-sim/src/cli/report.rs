//! `whirl report`: regenerates the plots, data files and `summary.json` of a run folder from
//! its `timeseries.csv` and `run.json` (see [`crate::post`] and docs/output.md).

use std::path::PathBuf;

use crate::SimError;
use crate::post::ReportOptions;

/// Arguments of `whirl report`.
#[derive(Debug, Clone, clap::Args)]
#[command(
    about = "Post-process a run-up folder: spectrogram, envelope, eccentricities, lubricant \
             fraction, orbits, summary.json (resonance, oil whip onset and frequency) and \
             report.html",
    long_about = "Post-process a run-up folder.\n\n\
        Reads DIR/timeseries.csv and DIR/run.json (written by the run-up) and writes into DIR: \
        summary.json (synchronous resonance f_Rot, oil whip onset f_Rot and frequency f, \
        maximum envelope amplitude, plus the run's cost from run.json), spectrogram.png \
        (waterfall: f_Rot = speed / max speed against f = frequency / max speed, with the 1x \
        and 0.5x lines), envelope.png, eccentricity.png, fmin.png, orbit_<node>.png, \
        orbit_<film>.png, temperature.png and clearance.png (when the thermal state moves), \
        report.html (one self-contained page: the seed paper's Table 1 next to the run's \
        figures, and every plot; open it in a browser), and NumPy-loadable data: \
        timeseries.npy + columns.txt, spectrogram.npy, spectrogram_f_rot.npy, \
        spectrogram_f.npy, frames.csv. Every file, column and key is defined in \
        docs/output.md.\n\n\
        --compare DIR2 puts a second run (post-processed with the same options) on the same \
        report.html, side by side: e.g. the two-phase and the half-Sommerfeld run of a case.\n\n\
        The summary is also printed on stdout as JSON.\n\n\
        Examples: whirl report runs/seed --orbits 0.48,0.62,0.97\n\
        whirl report runs/two-phase --label two-phase --compare runs/hs --compare-label half-Sommerfeld"
)]
pub struct ReportArgs {
    /// Run folder holding timeseries.csv (and run.json).
    pub dir: PathBuf,
    /// Rotor node whose horizontal motion x_NAME_m is analysed [default: run.json's
    /// record_node, else the first node in the CSV].
    #[arg(long, value_name = "NAME")]
    pub record_node: Option<String>,
    /// Speeds f_Rot = speed / max speed at which orbits are drawn, comma-separated.
    #[arg(
        long,
        value_name = "F_ROT,..",
        value_delimiter = ',',
        default_value = "0.48,0.62,0.97",
        allow_hyphen_values = true
    )]
    pub orbits: Vec<f64>,
    /// Spectrogram window, samples [default: sqrt(run duration / max speed in rev/s) in time,
    /// which balances frequency and speed resolution].
    #[arg(long, value_name = "SAMPLES")]
    pub window: Option<usize>,
    /// Step between spectrogram frames, samples [default: about 200 frames over the run].
    #[arg(long, value_name = "SAMPLES")]
    pub hop: Option<usize>,
    /// Whip threshold as a fraction of the highest 1x amplitude of the run.
    #[arg(
        long,
        value_name = "RATIO",
        default_value_t = 0.2,
        allow_hyphen_values = true
    )]
    pub whip_ratio: f64,
    /// Absolute whip threshold on the subsynchronous amplitude, m (overrides --whip-ratio).
    #[arg(long, value_name = "M", allow_hyphen_values = true)]
    pub whip_threshold: Option<f64>,
    /// Write the data files and summary.json only, no PNGs and no report.html.
    #[arg(long)]
    pub no_plots: bool,
    /// Label of this run in report.html [default: the folder's name]
    #[arg(long)]
    pub label: Option<String>,
    /// A second run folder to compare with (e.g. the half-Sommerfeld run of the same case):
    /// it is post-processed with the same options, and DIR/report.html shows both runs side
    /// by side (Table 1 rows and every figure)
    #[arg(long, value_name = "DIR2")]
    pub compare: Option<PathBuf>,
    /// Label of the compared run [default: its folder's name]
    #[arg(long, requires = "compare")]
    pub compare_label: Option<String>,
}

impl ReportArgs {
    /// The library options these arguments select.
    pub fn options(&self) -> Result<ReportOptions, SimError> {
        let mut o = ReportOptions {
            record_node: self.record_node.clone(),
            orbit_f_rot: self.orbits.clone(),
            plots: !self.no_plots,
            label: self.label.clone(),
            ..ReportOptions::default()
        };
        if let Some(f) = self.orbits.iter().find(|f| !(f.is_finite() && **f > 0.0)) {
            return Err(SimError::config(
                "--orbits",
                format!("f_Rot values must be positive (got {f})"),
            ));
        }
        o.stft.window = self.window;
        o.stft.hop = self.hop;
        if !(self.whip_ratio.is_finite() && self.whip_ratio > 0.0) {
            return Err(SimError::config("--whip-ratio", "must be positive"));
        }
        o.whip.threshold_ratio = self.whip_ratio;
        if let Some(t) = self.whip_threshold {
            if !(t.is_finite() && t > 0.0) {
                return Err(SimError::config("--whip-threshold", "must be positive, m"));
            }
            o.whip.threshold = Some(t);
        }
        Ok(o)
    }
}

/// Runs `whirl report`: writes the outputs into the folder, prints the summary JSON on stdout
/// and the files written on stderr.
pub fn run(args: &ReportArgs) -> Result<(), SimError> {
    let opts = args.options()?;
    if args.compare.is_some() && !opts.plots {
        return Err(SimError::config(
            "--compare",
            "compares the runs' figures in report.html, which --no-plots turns off",
        ));
    }
    let summary = crate::post::report(&args.dir, &opts)?;
    if let Some(other) = &args.compare {
        let other_opts = ReportOptions {
            label: args.compare_label.clone(),
            ..opts.clone()
        };
        let other_summary = crate::post::report(other, &other_opts)?;
        let label = |l: &Option<String>, d: &std::path::Path| {
            l.clone().unwrap_or_else(|| crate::post::folder_label(d))
        };
        let path = crate::post::html::write(&[
            crate::post::html::Run {
                label: label(&args.label, &args.dir),
                dir: &args.dir,
                summary: &summary,
            },
            crate::post::html::Run {
                label: label(&args.compare_label, other),
                dir: other,
                summary: &other_summary,
            },
        ])?;
        eprintln!("wrote {} (both runs)", path.display());
    }
    let json =
        serde_json::to_string_pretty(&summary).map_err(|e| SimError::output("stdout (JSON)", e))?;
    {
        use std::io::Write;
        let mut stdout = std::io::stdout().lock();
        match writeln!(stdout, "{json}").and_then(|()| stdout.flush()) {
            // A reader that closed the pipe early has what it wanted.
            Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
                return Err(SimError::output("stdout", e));
            }
            _ => {}
        }
    }
    for f in &summary.files {
        eprintln!("wrote {}", args.dir.join(f).display());
    }
    Ok(())
}
