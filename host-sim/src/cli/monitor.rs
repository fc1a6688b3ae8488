//! `whirl monitor`: the condition monitor (`whirl-monitor`, the firmware's library, the same
//! `f32` code) over a recorded signal: a CSV of probe samples or a run-up's folder.
//!
//! [`analyse`] is the library entry point (the tests call it on run-ups); [`run`] adds the
//! file handling, the plot and the printing.

use std::path::{Path, PathBuf};

use serde::Serialize;
use whirl_kernel::{
    AxialGroove, Boundary, Cavitation, Edges, Fluid, Grid, Grooved, HalfSommerfeld, Journal,
    Multilobe, PlainBore, TwoPhase, Viscosity, ViscosityTable,
};
use whirl_monitor::{
    Block, EventKind, FilmEstimate, FilmModel, ModelInput, Monitor, MonitorConfig, Sample,
};

use crate::SimError;
use crate::config::{BearingCase, CavitationModel, EdgeConfig};
use crate::plot::{LineChart, Rgb, Series, SeriesStyle, write_png};
use crate::post::recording::{Recording, RunInfo, column};

/// The model film's grid, cells around: 32, so that a 12° feed groove holds a node (the
/// firmware's plain bearing runs at 24 x 6).
pub const MODEL_NX: usize = 32;
/// Nodes across the width of the model film.
pub const MODEL_NY: usize = 8;

/// Arguments of `whirl monitor`.
#[derive(Debug, Clone, clap::Args)]
#[command(
    about = "Condition monitoring of a recorded probe signal: whirl onset, whip lock-in, \
             1x alarm, static-position drift, and the bearing load from the static position",
    long_about = "Condition monitoring of a recorded probe signal, with the library the \
        firmware runs (whirl-monitor, f32): the same samples give the same events on the \
        target.\n\n\
        INPUT is a CSV of samples at a fixed rate with the columns\n\
        \x20 time_s     time, s (uniform steps)\n\
        \x20 speed_rpm  shaft speed, rev/min (keyphasor or tacho)\n\
        \x20 x_m, y_m   one probe pair: displacement along two orthogonal probes, m, y 90 \
        degrees from x in the direction of rotation\n\
        \x20 x2_m, y2_m, x3_m, ...  more probe pairs (one monitor each)\n\
        or a run folder of `whirl runup` (its timeseries.csv): the record node's x_NODE_m, \
        y_NODE_m (the motion `whirl report` analyses) and every film's journal position \
        ex_FILM_m, ey_FILM_m.\n\n\
        Every 20 shaft revolutions each pair gives its 1x orbit, the strongest component in \
        0.05-0.9x (radius, whirl ratio, frequency, forward or backward), its static position \
        and envelope (docs/monitor.md). Events: whirl_onset (its time, speed, ratio and \
        amplitude), whirl_cleared, whip_lock_in, sync_alarm, sync_cleared, position_drift, \
        position_restored; each needs --persistence blocks beyond its level and clears \
        below --hysteresis times it.\n\n\
        With --bearing CASE.toml (a `whirl bearing` case: the bearing's geometry, oil and \
        cavitation) the film model solves the bearing at each block's static position of \
        the journal pairs (a CSV's pairs; a run folder's films): the bearing load, minimum \
        film, power loss and linear stability. The journal position must then be relative to \
        the bore centre.\n\n\
        Writes monitor.png (the tracked bands against speed) and monitor_blocks.csv into \
        --out (default: the run folder, or the CSV's folder). Prints a summary, or with \
        --json the keys whirl_onset_s, whirl_onset_rpm, whirl_ratio, whirl_frequency_hz, \
        events [{time_s, kind, value}], static_position_m, estimated_load_N, min_film_m of \
        the first pair, and `pairs` with the same keys for every pair.\n\n\
        Example: whirl monitor out/jeffcott --whirl-threshold 5e-6 --json"
)]
pub struct MonitorArgs {
    /// A CSV of samples (time_s, speed_rpm, x_m, y_m, ...) or a `whirl runup` folder.
    pub input: PathBuf,
    /// Print machine-readable JSON on stdout instead of the summary.
    #[arg(long)]
    pub json: bool,
    /// Whirl onset level on the subsynchronous component's radius, m [default: a fifth of
    /// the --bearing clearance, else 5e-6].
    #[arg(long, value_name = "M")]
    pub whirl_threshold: Option<f64>,
    /// 1x alarm level on the orbit's semi-major axis, m [default: twice the whirl threshold].
    #[arg(long, value_name = "M")]
    pub sync_alarm: Option<f64>,
    /// Static-position drift alarm level, m [default: twice the whirl threshold].
    #[arg(long, value_name = "M")]
    pub drift_limit: Option<f64>,
    /// Share of a level below which an active alarm clears, in (0, 1].
    #[arg(long, value_name = "RATIO", default_value_t = 0.7)]
    pub hysteresis: f64,
    /// Blocks (20 revolutions each) in a row beyond a level before an event.
    #[arg(long, value_name = "BLOCKS", default_value_t = 2)]
    pub persistence: u8,
    /// A `whirl bearing` case: the film model of the journal pairs (load, film, power).
    #[arg(long, value_name = "CASE.toml")]
    pub bearing: Option<PathBuf>,
    /// Oil film temperature for the film model, K [default: a run folder's temp_FILM_K
    /// column, else the case's fluid.temperature].
    #[arg(long, value_name = "K")]
    pub temperature: Option<f64>,
    /// Folder for monitor.png and monitor_blocks.csv [default: the input's folder].
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Write no files.
    #[arg(long)]
    pub no_plot: bool,
}

/// One probe pair of a recording.
#[derive(Clone, Debug, PartialEq)]
pub struct Pair {
    /// Name in the report (`x_m`, the record node's or the film's name).
    pub name: String,
    /// Column of the x probe, m.
    pub x: String,
    /// Column of the y probe, m.
    pub y: String,
    /// A journal's position in its bearing (the film model applies).
    pub journal: bool,
    /// Column of its film temperature, K, if recorded.
    pub temperature: Option<String>,
}

/// The probe pairs of a recording: a CSV's `x_m, y_m, x2_m, y2_m, ...`, or a run folder's
/// record node and films (`run` given).
pub fn pairs(rec: &Recording, run: Option<&RunInfo>) -> Result<Vec<Pair>, SimError> {
    let mut out = Vec::new();
    match run {
        None => {
            for k in 1.. {
                let suffix = if k == 1 { String::new() } else { k.to_string() };
                let (x, y) = (format!("x{suffix}_m"), format!("y{suffix}_m"));
                match (rec.try_column(&x).is_some(), rec.try_column(&y).is_some()) {
                    (true, true) => out.push(Pair {
                        name: x.clone(),
                        x,
                        y,
                        journal: true,
                        temperature: None,
                    }),
                    (false, false) => break,
                    (true, false) => return Err(missing(&y, "m", "its pair's y probe")),
                    (false, true) => return Err(missing(&x, "m", "its pair's x probe")),
                }
            }
            if out.is_empty() {
                return Err(missing(
                    "x_m",
                    "m",
                    "a CSV needs time_s, speed_rpm, x_m, y_m (more pairs as x2_m, y2_m)",
                ));
            }
        }
        Some(info) => {
            let nodes = rec.nodes();
            let node = info
                .record_node
                .clone()
                .or_else(|| nodes.first().cloned())
                .ok_or_else(|| missing("x_NODE_m", "m", "no rotor node in the run folder"))?;
            out.push(Pair {
                name: node.clone(),
                x: column::x(&node),
                y: column::y(&node),
                journal: false,
                temperature: None,
            });
            let films = info.films.clone().unwrap_or_else(|| rec.films());
            let thrust = info.thrust_films.clone().unwrap_or_default();
            for f in films.iter().filter(|f| !thrust.contains(f)) {
                out.push(Pair {
                    name: f.clone(),
                    x: column::ex(f),
                    y: column::ey(f),
                    journal: true,
                    temperature: rec.try_column(&column::temp(f)).map(|_| column::temp(f)),
                });
            }
            for p in &out {
                for c in [&p.x, &p.y] {
                    if rec.try_column(c).is_none() {
                        return Err(missing(c, "m", "named by the run folder's run.json"));
                    }
                }
            }
        }
    }
    Ok(out)
}

fn missing(col: &str, unit: &str, why: &str) -> SimError {
    SimError::Data {
        path: "input".into(),
        reason: format!("column `{col}` ({unit}) is missing: {why}"),
    }
}

/// The film model's bearing: a kernel film in f32 at [`MODEL_NX`] x [`MODEL_NY`].
pub struct ModelFilm {
    film: FilmKind,
}

enum FilmKind {
    TwoPhase(Box<Journal<f32, TwoPhase<f32>, MODEL_NX, MODEL_NY>>),
    HalfSommerfeld(Box<Journal<f32, HalfSommerfeld, MODEL_NX, MODEL_NY>>),
}

impl ModelFilm {
    /// The film of a `whirl bearing` case (plain or multilobe bore, axial supply grooves;
    /// two-phase or half-Sommerfeld). Errors name the key.
    pub fn from_case(case: &BearingCase) -> Result<Self, SimError> {
        let geo = &case.geometry;
        let f = |v: f64| v as f32;
        let grid = Grid::<f32, MODEL_NX, MODEL_NY>::new(f(geo.radius), f(geo.width))
            .map_err(|e| SimError::config("geometry", e.to_string()))?;
        if geo.circumferential_groove.is_some() {
            return Err(SimError::config(
                "geometry.circumferential_groove",
                "the monitor's film model takes plain and lobed bores with axial grooves only",
            ));
        }
        let grooves: Vec<AxialGroove<f32>> = geo
            .axial_groove
            .iter()
            .map(|g| AxialGroove {
                centre: f(g.center_deg).to_radians(),
                span: f(g.span_deg).to_radians(),
                length: f(g.length.unwrap_or(geo.width)),
                depth: f(g.depth),
            })
            .collect();
        let fl = case.fluid.kernel();
        let viscosity = match fl.viscosity {
            Viscosity::Constant(v) => Viscosity::Constant(f(v)),
            Viscosity::Vogel { a, b, c } => Viscosity::Vogel {
                a: f(a),
                b: f(b),
                c: f(c),
            },
            Viscosity::Exponential {
                eta_ref,
                t_ref,
                beta,
            } => Viscosity::Exponential {
                eta_ref: f(eta_ref),
                t_ref: f(t_ref),
                beta: f(beta),
            },
            Viscosity::Table(t) => {
                let pts: Vec<(f32, f32)> = t.points().map(|(a, b)| (f(a), f(b))).collect();
                Viscosity::Table(
                    ViscosityTable::new(&pts)
                        .map_err(|e| SimError::config("fluid.table", e.to_string()))?,
                )
            }
        };
        let fluid = Fluid {
            density: f(fl.density),
            specific_heat: f(fl.specific_heat),
            conductivity: f(fl.conductivity),
            viscosity,
        };
        let boundary = Boundary {
            ambient_pressure: f(case.operating.ambient_pressure),
            supply_pressure: f(case.operating.supply_pressure()),
            edges: match case.cavitation.edges() {
                EdgeConfig::Ambient => Edges::Ambient,
                EdgeConfig::FreeDraining => Edges::FreeDraining,
            },
        };
        let cav = &case.cavitation;
        let c = f(geo.clearance);
        let key = |e: whirl_kernel::ParamError| SimError::config("geometry", e.to_string());
        fn build<C: Cavitation<f32>, G: whirl_kernel::Gap<f32>>(
            grid: Grid<f32, MODEL_NX, MODEL_NY>,
            gap: &G,
            cav: C,
            fluid: Fluid<f32>,
            boundary: Boundary<f32>,
        ) -> Result<Box<Journal<f32, C, MODEL_NX, MODEL_NY>>, SimError> {
            Journal::new(grid, gap, cav, fluid, boundary)
                .map(Box::new)
                .map_err(|e| SimError::config("bearing case", e.to_string()))
        }
        macro_rules! with_bore {
            ($cav:expr, $variant:ident) => {
                match &geo.multilobe {
                    None => {
                        let gap = Grooved {
                            bore: PlainBore::new(c).map_err(key)?,
                            grooves: &grooves,
                        };
                        FilmKind::$variant(build(grid, &gap, $cav, fluid, boundary)?)
                    }
                    Some(m) => {
                        let bore = Multilobe::new(
                            m.lobes,
                            c,
                            f(m.preload),
                            f(m.first_lobe_deg).to_radians(),
                        )
                        .map_err(|e| SimError::config("geometry.multilobe", e.to_string()))?;
                        let gap = Grooved {
                            bore,
                            grooves: &grooves,
                        };
                        FilmKind::$variant(build(grid, &gap, $cav, fluid, boundary)?)
                    }
                }
            };
        }
        let film = match cav.model {
            CavitationModel::TwoPhase => {
                let tp = TwoPhase::new(
                    f(cav.reference_pressure),
                    f(cav.reference_temperature),
                    f(cav.bubble_content),
                    f(cav.bunsen),
                )
                .map_err(|e| SimError::config("cavitation", e.to_string()))?;
                with_bore!(tp, TwoPhase)
            }
            CavitationModel::HalfSommerfeld => with_bore!(HalfSommerfeld, HalfSommerfeld),
            other => {
                return Err(SimError::config(
                    "cavitation.model",
                    format!(
                        "the monitor's film model takes \"two-phase\" or \"half-sommerfeld\", not \"{}\"",
                        other.name()
                    ),
                ));
            }
        };
        Ok(Self { film })
    }

    fn update(
        &self,
        model: &mut FilmModel<MODEL_NX, MODEL_NY>,
        input: &ModelInput,
    ) -> Result<FilmEstimate, whirl_monitor::ModelError> {
        match &self.film {
            FilmKind::TwoPhase(j) => model.update(j, input),
            FilmKind::HalfSommerfeld(j) => model.update(j, input),
        }
    }
}

/// Settings of [`analyse`] beyond the monitor's.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AnalyseOptions {
    /// Film temperature of the model, K (overrides a recorded one).
    pub temperature: Option<f64>,
    /// The case's film temperature, K (when nothing else gives one).
    pub case_temperature: f64,
}

/// One event as reported.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct EventReport {
    /// Time, s.
    pub time_s: f64,
    /// Speed, rev/min.
    pub speed_rpm: f64,
    /// `whirl_onset`, `whirl_cleared`, `whip_lock_in`, `sync_alarm`, `sync_cleared`,
    /// `position_drift`, `position_restored`.
    pub kind: &'static str,
    /// Whirl ratio (onset, -), whip frequency (lock-in, Hz), amplitude or drift (m).
    pub value: f64,
}

/// The result of one pair.
#[allow(non_snake_case)]
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PairReport {
    /// Pair name.
    pub name: String,
    /// Time of the first whirl onset, s (`null`: none).
    pub whirl_onset_s: Option<f64>,
    /// Speed at the onset, rev/min.
    pub whirl_onset_rpm: Option<f64>,
    /// Whirl frequency over running speed at the onset.
    pub whirl_ratio: Option<f64>,
    /// Whirl frequency at the onset, Hz.
    pub whirl_frequency_hz: Option<f64>,
    /// Every event in order.
    pub events: Vec<EventReport>,
    /// Static position of the last analysed block (x, y), m.
    pub static_position_m: Option<[f64; 2]>,
    /// Bearing load estimated at the last block (x, y), N (journal pairs with --bearing).
    pub estimated_load_N: Option<[f64; 2]>,
    /// Minimum film thickness there, m.
    pub min_film_m: Option<f64>,
    /// Friction power there, W.
    pub power_loss_W: Option<f64>,
    /// Linear stability margin there (critical journal mass over the load's mass, minus 1).
    pub stability_margin: Option<f64>,
    /// Film model updates that failed (the journal outside the film's range, a solve that
    /// did not converge): the estimate is the last good one.
    pub model_failures: usize,
    /// Analysed blocks.
    pub blocks: usize,
    /// Samples skipped as invalid (non-finite, negative speed).
    pub rejected_samples: u32,
    /// The blocks, for the plot and the CSV (not serialised).
    #[serde(skip)]
    pub block_list: Vec<(Block, Option<FilmEstimate>)>,
}

/// The monitor over every pair of `rec` (the first pair's figures at the top level).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MonitorReport {
    /// The first pair's result.
    #[serde(flatten)]
    pub first: PairReport,
    /// Sample rate, Hz.
    pub sample_rate_hz: f64,
    /// Whirl threshold used, m.
    pub whirl_threshold_m: f64,
    /// Every pair.
    pub pairs: Vec<PairReport>,
}

/// Runs the monitor over the pairs of `rec` with `config` (its sample rate is overridden by
/// the recording's), the film model on the journal pairs if `film` is given.
pub fn analyse(
    rec: &Recording,
    pairs: &[Pair],
    config: &MonitorConfig,
    film: Option<&ModelFilm>,
    opts: &AnalyseOptions,
) -> Result<MonitorReport, SimError> {
    let rate = rec.sample_rate();
    let config = MonitorConfig {
        sample_rate: rate as f32,
        ..*config
    };
    let speed = rec.speed_rpm();
    let time = rec.time();
    let mut reports = Vec::new();
    for p in pairs {
        let mut m = Monitor::new(config).map_err(|e| SimError::config("monitor", e.to_string()))?;
        let xs = rec.column(&p.x)?;
        let ys = rec.column(&p.y)?;
        let temps = p.temperature.as_ref().and_then(|c| rec.try_column(c));
        let mut model = film
            .filter(|_| p.journal)
            .map(|_| Box::new(FilmModel::<MODEL_NX, MODEL_NY>::new()));
        let mut events = Vec::new();
        let mut blocks = Vec::new();
        let mut failures = 0;
        let mut last_estimate = None;
        for i in 0..xs.len() {
            let s = Sample {
                x: xs[i] as f32,
                y: ys[i] as f32,
                speed_rpm: speed[i] as f32,
            };
            if let Some(b) = m.push(&s) {
                let mut est = None;
                if let (Some(model), Some(film), true) = (model.as_mut(), film, b.valid) {
                    let t = opts
                        .temperature
                        .or_else(|| temps.map(|c| c[i]))
                        .unwrap_or(opts.case_temperature);
                    let input = ModelInput {
                        position: b.static_position,
                        speed_rpm: b.speed_rpm,
                        temperature: t as f32,
                    };
                    match film.update(model, &input) {
                        Ok(e) => {
                            est = Some(e);
                            last_estimate = Some(e);
                        }
                        Err(_) => failures += 1,
                    }
                }
                blocks.push((b, est));
            }
            while let Some(e) = m.pop_event() {
                events.push(e);
            }
        }
        // Times from the recording's own clock (the monitor counts samples from the first).
        let t0 = time.first().copied().unwrap_or(0.0);
        let onset = events
            .iter()
            .find(|e| matches!(e.kind, EventKind::WhirlOnset { .. }));
        let (ratio, freq) = match onset.map(|e| e.kind) {
            Some(EventKind::WhirlOnset {
                ratio, frequency, ..
            }) => (Some(ratio as f64), Some(frequency as f64)),
            _ => (None, None),
        };
        let last = blocks.iter().rev().find(|(b, _)| b.valid).map(|(b, _)| *b);
        reports.push(PairReport {
            name: p.name.clone(),
            whirl_onset_s: onset.map(|e| t0 + e.time),
            whirl_onset_rpm: onset.map(|e| e.speed_rpm as f64),
            whirl_ratio: ratio,
            whirl_frequency_hz: freq,
            events: events
                .iter()
                .map(|e| EventReport {
                    time_s: t0 + e.time,
                    speed_rpm: e.speed_rpm as f64,
                    kind: e.kind.name(),
                    value: e.kind.value() as f64,
                })
                .collect(),
            static_position_m: last.map(|b| b.static_position.map(|v| v as f64)),
            estimated_load_N: last_estimate.map(|e: FilmEstimate| e.load.map(|v| v as f64)),
            min_film_m: last_estimate.map(|e| e.min_film as f64),
            power_loss_W: last_estimate.map(|e| e.power_loss as f64),
            stability_margin: last_estimate
                .and_then(|e| e.stability)
                .map(|s| s.margin as f64)
                .filter(|v| v.is_finite()),
            model_failures: failures,
            blocks: blocks.iter().filter(|(b, _)| b.valid).count(),
            rejected_samples: m.rejected_samples(),
            block_list: blocks,
        });
    }
    let first = reports
        .first()
        .cloned()
        .ok_or_else(|| missing("x_m", "m", "no probe pair"))?;
    Ok(MonitorReport {
        first,
        sample_rate_hz: rate,
        whirl_threshold_m: config.whirl_threshold as f64,
        pairs: reports,
    })
}

/// Runs `whirl monitor`; returns the text to print.
pub fn run(args: &MonitorArgs) -> Result<String, SimError> {
    let (rec, info, folder) = if args.input.is_dir() {
        let rec = Recording::from_csv(&args.input.join("timeseries.csv"))?;
        let info = RunInfo::from_json_file(&args.input.join("run.json"))?.unwrap_or_default();
        (rec, Some(info), args.input.clone())
    } else {
        let rec = Recording::from_csv(&args.input)?;
        let folder = args
            .input
            .parent()
            .map(Path::to_path_buf)
            .unwrap_or_default();
        (rec, None, folder)
    };
    let pairs = pairs(&rec, info.as_ref())?;
    let case = match &args.bearing {
        Some(p) => {
            let c = BearingCase::from_file(p)?;
            c.validate()?;
            Some(c)
        }
        None => None,
    };
    let film = case.as_ref().map(ModelFilm::from_case).transpose()?;
    let positive = |v: f64, key: &str, unit: &str| {
        if v.is_finite() && v > 0.0 {
            Ok(v)
        } else {
            Err(SimError::config(key, format!("must be positive, {unit}")))
        }
    };
    let threshold = match args.whirl_threshold {
        Some(t) => positive(t, "--whirl-threshold", "m")?,
        None => case.as_ref().map_or(5e-6, |c| 0.2 * c.geometry.clearance),
    };
    let mut config = MonitorConfig::new(rec.sample_rate() as f32, threshold as f32);
    if let Some(v) = args.sync_alarm {
        config.sync_alarm = positive(v, "--sync-alarm", "m")? as f32;
    }
    if let Some(v) = args.drift_limit {
        config.drift_limit = positive(v, "--drift-limit", "m")? as f32;
    }
    if !(args.hysteresis > 0.0 && args.hysteresis <= 1.0) {
        return Err(SimError::config("--hysteresis", "must be in (0, 1]"));
    }
    config.hysteresis = args.hysteresis as f32;
    if args.persistence == 0 {
        return Err(SimError::config(
            "--persistence",
            "must be at least 1 block",
        ));
    }
    config.persistence = args.persistence;
    if let Some(t) = args.temperature {
        positive(t, "--temperature", "K")?;
    }
    let opts = AnalyseOptions {
        temperature: args.temperature,
        case_temperature: case.as_ref().map_or(323.15, |c| c.fluid.temperature),
    };
    let report = analyse(&rec, &pairs, &config, film.as_ref(), &opts)?;
    if !args.no_plot {
        let out = args.out.clone().unwrap_or(folder);
        std::fs::create_dir_all(&out).map_err(|e| SimError::output(out.display(), e))?;
        write_outputs(&report, &out)?;
        eprintln!(
            "wrote {} and {}",
            out.join("monitor.png").display(),
            out.join("monitor_blocks.csv").display()
        );
    }
    if args.json {
        return serde_json::to_string_pretty(&report)
            .map_err(|e| SimError::output("stdout (JSON)", e));
    }
    Ok(summary(&report))
}

fn summary(r: &MonitorReport) -> String {
    let mut s = format!(
        "whirl monitor: {} pair(s), {:.0} Hz, whirl threshold {:.2} um\n",
        r.pairs.len(),
        r.sample_rate_hz,
        1e6 * r.whirl_threshold_m
    );
    for p in &r.pairs {
        s += &format!("\n{} ({} blocks)\n", p.name, p.blocks);
        match (p.whirl_onset_s, p.whirl_onset_rpm, p.whirl_ratio) {
            (Some(t), Some(n), Some(q)) => {
                s += &format!("  whirl onset       {t:.3} s at {n:.0} rpm, ratio {q:.3}\n")
            }
            _ => s += "  whirl onset       none\n",
        }
        if let Some([x, y]) = p.static_position_m {
            s += &format!("  static position   ({:.2}, {:.2}) um\n", 1e6 * x, 1e6 * y);
        }
        if let Some([x, y]) = p.estimated_load_N {
            s += &format!("  estimated load    ({x:.2}, {y:.2}) N\n");
        }
        if let Some(h) = p.min_film_m {
            s += &format!("  min film          {:.2} um\n", 1e6 * h);
        }
        for e in &p.events {
            s += &format!(
                "  {:>9.3} s {:>8.0} rpm  {:<18} {:.4e}\n",
                e.time_s, e.speed_rpm, e.kind, e.value
            );
        }
    }
    s
}

/// monitor.png (the first pair's and every pair's bands against speed) and
/// monitor_blocks.csv (every block of every pair).
fn write_outputs(r: &MonitorReport, out: &Path) -> Result<(), SimError> {
    let colors = [
        Rgb(31, 119, 180),
        Rgb(214, 39, 40),
        Rgb(44, 160, 44),
        Rgb(148, 103, 189),
    ];
    let mut series = Vec::new();
    for (k, p) in r.pairs.iter().enumerate() {
        let c = colors[k % colors.len()];
        let pts = |f: &dyn Fn(&Block) -> f32| {
            p.block_list
                .iter()
                .filter(|(b, _)| b.valid)
                .map(|(b, _)| (b.speed_rpm as f64, 1e6 * f(b) as f64))
                .collect::<Vec<_>>()
        };
        series.push(Series {
            label: Some(format!("{}: 1x", p.name)),
            points: pts(&|b| b.sync_amplitude()),
            color: c,
            style: SeriesStyle::Line,
        });
        series.push(Series {
            label: Some(format!("{}: 0.05-0.9x", p.name)),
            points: pts(&|b| b.sub.amplitude),
            color: c,
            style: SeriesStyle::Dashed,
        });
    }
    let speeds: Vec<f64> = r
        .first
        .block_list
        .iter()
        .map(|(b, _)| b.speed_rpm as f64)
        .collect();
    let (lo, hi) = speeds
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    if lo.is_finite() && hi > lo {
        series.push(Series {
            label: Some("whirl threshold".into()),
            points: vec![
                (lo, 1e6 * r.whirl_threshold_m),
                (hi, 1e6 * r.whirl_threshold_m),
            ],
            color: Rgb(90, 90, 90),
            style: SeriesStyle::Dashed,
        });
    }
    let chart = LineChart {
        title: "Tracked bands (20-revolution blocks)".into(),
        x_label: "speed (rpm)".into(),
        y_label: "radius (um)".into(),
        series,
        x_range: None,
        y_range: None,
    };
    write_png(&chart, &out.join("monitor.png"), (1000, 600))?;
    let mut csv = String::from(
        "pair,time_s,speed_rpm,sync_m,sync_x_m,sub_m,sub_ratio,sub_frequency_hz,sub_direction,\
         static_x_m,static_y_m,envelope_x_m,envelope_y_m,load_x_N,load_y_N,min_film_m\n",
    );
    for p in &r.pairs {
        for (b, e) in p.block_list.iter().filter(|(b, _)| b.valid) {
            let (lx, ly, h) = e.map_or((f64::NAN, f64::NAN, f64::NAN), |e| {
                (e.load[0] as f64, e.load[1] as f64, e.min_film as f64)
            });
            csv += &format!(
                "{},{},{},{:e},{:e},{:e},{},{},{:?},{:e},{:e},{:e},{:e},{},{},{:e}\n",
                p.name,
                b.time,
                b.speed_rpm,
                b.sync_amplitude(),
                b.sync_amplitude_x(),
                b.sub.amplitude,
                b.sub.ratio,
                b.sub.frequency,
                b.sub.direction,
                b.static_position[0],
                b.static_position[1],
                b.envelope[0],
                b.envelope[1],
                lx,
                ly,
                h
            );
        }
    }
    let path = out.join("monitor_blocks.csv");
    std::fs::write(&path, csv).map_err(|e| SimError::output(path.display(), e))
}
