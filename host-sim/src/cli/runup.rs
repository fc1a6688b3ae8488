//! `whirl runup [CASE.toml] [--out DIR] [--preset quick|seed]`: the nonlinear run-up.

use crate::SimError;
use crate::config::{ModesCase, RotorConfig};
use crate::film::REYNOLDS_WARNING;
use crate::post::{RunInfo, column};
use crate::runup::{RunUp, RunUpCase, Sample};
use clap::{Args, ValueEnum};
use std::io::Write;
use std::path::{Path, PathBuf};

mod cost;
use cost::{Phases, RunCost};

/// The built-in reference turbocharger (examples/turbocharger.toml with its rotor file).
const BUILTIN_CASE: &str = include_str!("../../../examples/turbocharger.toml");
const BUILTIN_ROTOR: &str = include_str!("../../../examples/turbocharger_rotor.toml");

/// Simulates a rotor accelerating through its speed range on nonlinear oil films solved at
/// every time step, and records the motion (unbalance resonance, oil whirl, oil whip).
///
/// Without a case file it runs the built-in reference turbocharger at the quick preset.
/// Results go to DIR: timeseries.csv (streamed while running), run.json, the resolved case,
/// and the post-processing (spectrogram, envelope, eccentricities, orbits, summary.json; see
/// docs/output.md). A progress bar on stderr shows simulated time, speed and steps per second.
///
/// A long run can be stopped and continued: it writes a checkpoint every 30 s of wall time
/// and on Ctrl-C (SIGINT/SIGTERM: it finishes its step, writes, exits), and
/// `whirl runup --resume DIR` continues it with the same results as a run that was never
/// stopped (docs/runup.md, "Checkpoints and resuming").
#[derive(Args, Debug)]
pub struct RunUpArgs {
    /// Case file (TOML); see docs/runup.md. Default: the built-in turbocharger.
    pub case: Option<PathBuf>,
    /// Output folder (created).
    #[arg(long, default_value = "out/runup")]
    pub out: PathBuf,
    /// Resolution preset: `quick` (32 x 8 journal films, 8 x 6 thrust pads, ramp shortened to
    /// at most 2 s, tolerances 1e-3) or `seed` (80 x 13 journal films, 30 x 12 thrust pads,
    /// 10 s ramp, rtol = atol = 1e-4 as the seed paper).
    /// Default: the case as written, or `quick` for the built-in case.
    #[arg(long, value_enum)]
    pub preset: Option<Preset>,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
    /// Print summary.json on stdout instead of the summary table.
    #[arg(long)]
    pub json: bool,
    /// Write a checkpoint (DIR/checkpoint.bin, the state of the whole run) every SECONDS of
    /// wall time, so a run that is killed can be resumed with `--resume DIR`. 0: never. A
    /// run also writes one when it stops on SIGINT/SIGTERM (Ctrl-C: it finishes its step,
    /// writes, and exits) and when a solver failure ends it.
    #[arg(long, value_name = "SECONDS", default_value_t = 30.0)]
    pub checkpoint_every: f64,
    /// Also write a checkpoint every STEPS accepted steps (reproducible checkpoint times,
    /// for tests).
    #[arg(long, value_name = "STEPS")]
    pub checkpoint_every_steps: Option<u64>,
    /// Continue the run in DIR from its last checkpoint (the previous one if the last is
    /// corrupt or truncated; from t = 0 if there is none yet): same case and preset as the
    /// interrupted run (taken from DIR/resume.json unless CASE is given), and the same
    /// timeseries.csv and summary.json figures as a run that was never interrupted. A
    /// checkpoint of another case or build is refused. DIR replaces --out.
    #[arg(long, value_name = "DIR")]
    pub resume: Option<PathBuf>,
}

/// Set by SIGINT/SIGTERM: the run-up stops after its step with a checkpoint.
static STOP: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// Makes SIGINT (Ctrl-C) and SIGTERM stop a running [`run`] cleanly: it finishes its step,
/// writes its checkpoint and recording, and returns [`SimError::Interrupted`]. The `whirl`
/// binary installs it; a library caller that wants it calls it once (it replaces the
/// process's default action for these signals).
pub fn stop_on_signals() -> Result<(), SimError> {
    ctrlc::set_handler(|| STOP.store(true, std::sync::atomic::Ordering::SeqCst))
        .map_err(|e| SimError::Numerics(format!("cannot handle SIGINT/SIGTERM: {e}")))
}

/// What `--resume DIR` needs to rebuild the run: `DIR/resume.json`, written at the start.
#[derive(serde::Serialize, serde::Deserialize)]
struct ResumeInfo {
    /// The case file (absolute), `None` for the built-in case.
    case: Option<PathBuf>,
    /// The preset given (`None`: the case as written or the built-in's default).
    preset: Option<String>,
}

/// Resolution presets.
#[derive(Clone, Copy, Debug, ValueEnum, PartialEq, Eq)]
pub enum Preset {
    /// Coarse and short, for a first look: 32 x 8 journal films, 8 x 6 thrust pads, the ramp
    /// at most 2 s, tolerances 1e-3 (the built-in turbocharger: about a minute on 2 cores).
    Quick,
    /// The seed paper's discretisation and tolerances: 80 x 13 journal films, 30 x 12 thrust
    /// pads, the 10 s ramp, rtol = atol = 1e-4 (the built-in turbocharger: about half an hour
    /// on 2 cores).
    Seed,
}

fn apply_preset(case: &mut RunUpCase, preset: Preset) {
    let (nx, ny) = match preset {
        Preset::Quick => (32, 8),
        Preset::Seed => (80, 13),
    };
    for f in &mut case.film {
        (f.grid.nx, f.grid.ny) = (nx, ny);
        if let Some(r) = &mut f.ring {
            r.outer_grid = Some(crate::config::GridConfig { nx, ny });
        }
    }
    // Thrust faces: the firmware's coarse pad grid, or the seed's 30 x 12 per pad.
    let per_pad = match preset {
        Preset::Quick => [8, 6],
        Preset::Seed => [30, 12],
    };
    for t in &mut case.thrust {
        t.grid.per_pad = per_pad;
    }
    match preset {
        Preset::Quick => {
            let d = case.speed.duration.min(2.0);
            case.speed.set_duration(d);
            case.integration.rtol = 1e-3;
            case.integration.atol = 1e-3;
        }
        Preset::Seed => {
            case.speed.set_duration(10.0);
            case.integration.rtol = 1e-4;
            case.integration.atol = 1e-4;
        }
    }
}

/// Streams uniformly spaced samples to CSV, interpolating between accepted steps (cubic
/// Hermite for the record node, linear for film values).
struct Recorder {
    out: std::io::BufWriter<std::fs::File>,
    dt: f64,
    next: f64,
    prev: Option<Sample>,
    rows: u64,
    /// Bytes written (header included).
    bytes: u64,
}

impl Recorder {
    fn new(path: &Path, dt: f64, record: &str, films: &[String]) -> Result<Self, SimError> {
        let err = |e: std::io::Error| SimError::output(path.display(), e);
        let file = std::fs::File::create(path).map_err(err)?;
        let mut out = std::io::BufWriter::new(file);
        let mut header = vec![
            column::TIME.to_string(),
            column::SPEED.to_string(),
            column::x(record),
            column::y(record),
        ];
        for f in films {
            header.extend(column::film(f));
        }
        let header = header.join(",");
        writeln!(out, "{header}").map_err(err)?;
        Ok(Self {
            out,
            dt,
            next: 0.0,
            prev: None,
            rows: 0,
            bytes: header.len() as u64 + 1,
        })
    }

    /// Continues the file at `path` from a checkpoint's position: cut back to the bytes it
    /// had then (a killed run may have written more), appended to from there; `prev` is the
    /// run's sample at the checkpoint.
    fn resume(
        path: &Path,
        dt: f64,
        pos: &super::checkpoint::Position,
        prev: Sample,
    ) -> Result<Self, SimError> {
        let err = |e: std::io::Error| SimError::output(path.display(), e);
        let file = std::fs::OpenOptions::new()
            .write(true)
            .open(path)
            .map_err(err)?;
        let len = file.metadata().map_err(err)?.len();
        if len < pos.csv_bytes {
            return Err(SimError::Checkpoint(format!(
                "{} has {len} bytes, fewer than the {} of the checkpoint: the recording \
                 does not belong to it; run without --resume to start over",
                path.display(),
                pos.csv_bytes
            )));
        }
        file.set_len(pos.csv_bytes).map_err(err)?;
        let mut file = file;
        std::io::Seek::seek(&mut file, std::io::SeekFrom::Start(pos.csv_bytes)).map_err(err)?;
        Ok(Self {
            out: std::io::BufWriter::new(file),
            dt,
            next: pos.next_sample,
            prev: Some(prev),
            rows: pos.rows,
            bytes: pos.csv_bytes,
        })
    }

    /// Writes out what is buffered and syncs it (before a checkpoint names its length).
    fn sync(&mut self) -> std::io::Result<()> {
        self.out.flush()?;
        self.out.get_ref().sync_data()
    }

    fn observe(&mut self, s: Sample) -> std::io::Result<()> {
        if let Some(p) = &self.prev {
            let h = s.time - p.time;
            while self.next <= s.time + 1e-15 && h > 0.0 {
                let u = ((self.next - p.time) / h).clamp(0.0, 1.0);
                let (h00, h10, h01, h11) = (
                    2.0 * u * u * u - 3.0 * u * u + 1.0,
                    u * u * u - 2.0 * u * u + u,
                    -2.0 * u * u * u + 3.0 * u * u,
                    u * u * u - u * u,
                );
                let herm = |k: usize| {
                    h00 * p.record[k]
                        + h10 * h * p.record_rate[k]
                        + h01 * s.record[k]
                        + h11 * h * s.record_rate[k]
                };
                let lin = |a: f64, b: f64| a + u * (b - a);
                let mut line = format!(
                    "{:.9e},{:.6e},{:.9e},{:.9e}",
                    self.next,
                    lin(p.speed_rpm, s.speed_rpm),
                    herm(0),
                    herm(1)
                );
                for (a, b) in p.films.iter().zip(&s.films) {
                    line += &format!(
                        ",{:.9e},{:.9e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e}",
                        lin(a.position[0], b.position[0]),
                        lin(a.position[1], b.position[1]),
                        lin(a.eccentricity, b.eccentricity),
                        lin(a.fraction_min, b.fraction_min),
                        lin(a.fraction_min_interior, b.fraction_min_interior),
                        lin(a.force[0], b.force[0]),
                        lin(a.force[1], b.force[1]),
                        lin(a.h_min, b.h_min),
                        lin(a.power_loss, b.power_loss),
                        lin(a.side_flow, b.side_flow)
                    );
                    line += &format!(
                        ",{:.6e},{:.6e},{:.6e},{:.9e}",
                        lin(a.temperature, b.temperature),
                        lin(a.solids[0], b.solids[0]),
                        lin(a.solids[1], b.solids[1]),
                        lin(a.clearance, b.clearance)
                    );
                }
                writeln!(self.out, "{line}")?;
                self.bytes += line.len() as u64 + 1;
                self.rows += 1;
                self.next += self.dt;
                if self.rows.is_multiple_of(2000) {
                    self.out.flush()?;
                }
            }
        } else {
            self.next = s.time;
        }
        self.prev = Some(s);
        Ok(())
    }
}

/// The built-in reference turbocharger (examples/turbocharger.toml) and its rotor.
pub fn builtin() -> Result<(RunUpCase, RotorConfig), SimError> {
    let c = RunUpCase::from_toml(BUILTIN_CASE)?;
    let mut r = ModesCase::from_toml("examples/turbocharger_rotor.toml", BUILTIN_ROTOR)?.rotor();
    c.replace_film_bearings(&mut r);
    r.unbalance.extend(c.unbalance.iter().cloned());
    r.bearing.extend(c.bearing.iter().cloned());
    Ok((c, r))
}

/// The case file at `path` (its rotor file resolved) or the built-in turbocharger without
/// one, with its display name.
fn read_case(path: Option<&Path>) -> Result<(RunUpCase, RotorConfig, String), SimError> {
    match path {
        Some(path) => {
            let (c, r) = RunUpCase::from_file(path)?;
            Ok((c, r, path.display().to_string()))
        }
        None => {
            let (c, r) = builtin()?;
            Ok((c, r, "built-in turbocharger".to_string()))
        }
    }
}

/// The preset a run uses: the one given, else `quick` for the built-in case.
fn preset_for(path: Option<&Path>, preset: Option<Preset>) -> Option<Preset> {
    preset.or(if path.is_none() {
        Some(Preset::Quick)
    } else {
        None
    })
}

/// A run-up case ready to run: the case file at `path` (its rotor file resolved), or the
/// built-in turbocharger without one, with `preset` applied (`quick` for the built-in case
/// when none is given). Returns the case, its rotor, its display name and the preset used.
pub fn load(
    path: Option<&Path>,
    preset: Option<Preset>,
) -> Result<(RunUpCase, RotorConfig, String, Option<Preset>), SimError> {
    let (mut case, rotor, name) = read_case(path)?;
    let preset = preset_for(path, preset);
    if let Some(p) = preset {
        apply_preset(&mut case, p);
    }
    Ok((case, rotor, name, preset))
}

/// Writes a checkpoint of `run` into `dir` with the recorder's position (its buffered rows
/// written and synced first, so the length the checkpoint names is on disk).
fn write_checkpoint(
    run: &mut RunUp,
    rec: &mut Recorder,
    dir: &Path,
    case_hash: u64,
    wall_s: f64,
) -> Result<u64, SimError> {
    rec.sync()
        .map_err(|e| SimError::output(dir.join("timeseries.csv").display(), e))?;
    let payload = run.save()?;
    let pos = super::checkpoint::Position {
        csv_bytes: rec.bytes,
        rows: rec.rows,
        next_sample: rec.next,
        wall_s,
        time: run.time(),
        speed_rpm: run.sample().speed_rpm,
    };
    super::checkpoint::write(dir, case_hash, &pos, &payload)
}

/// Runs the command; returns the summary text.
pub fn run(args: &RunUpArgs) -> Result<String, SimError> {
    // The case and preset of a resumed run: as given, else as the run was started with.
    let stored: Option<ResumeInfo> = match (&args.resume, &args.case) {
        (Some(dir), None) => {
            let file = dir.join("resume.json");
            let text = std::fs::read_to_string(&file).map_err(|e| {
                SimError::Checkpoint(format!(
                    "{}: {e}: {} holds no run to resume; give its case, `whirl runup CASE \
                     --resume DIR`",
                    file.display(),
                    dir.display()
                ))
            })?;
            Some(
                serde_json::from_str(&text)
                    .map_err(|e| SimError::Checkpoint(format!("{}: {e}", file.display())))?,
            )
        }
        _ => None,
    };
    let case_path = args
        .case
        .clone()
        .or_else(|| stored.as_ref().and_then(|s| s.case.clone()));
    let preset_arg = match (
        args.preset,
        stored.as_ref().and_then(|s| s.preset.as_deref()),
    ) {
        (Some(p), _) => Some(p),
        (None, Some(p)) => Some(
            Preset::from_str(p, true)
                .map_err(|e| SimError::Checkpoint(format!("resume.json: preset {p:?}: {e}")))?,
        ),
        (None, None) => None,
    };
    let (case, rotor, name) = read_case(case_path.as_deref())?;
    let preset = preset_for(case_path.as_deref(), preset_arg);
    let info = ResumeInfo {
        case: case_path
            .as_ref()
            .map(|p| std::fs::canonicalize(p).unwrap_or_else(|_| p.clone())),
        preset: preset_arg.map(|p| format!("{p:?}").to_lowercase()),
    };
    run_loaded(args, case, &rotor, &name, preset, &info)
}

/// Runs a loaded case (`name` is the case's name in run.json) at `preset` into `args.out`
/// (or the folder of `args.resume`), with the command's other options (`args.case` and
/// `args.preset` are not read); returns what `whirl runup` prints. The Python package calls
/// this too. Its run folder's `resume.json` names no case file: resume it with its case.
pub fn run_case(
    args: &RunUpArgs,
    case: RunUpCase,
    rotor: &RotorConfig,
    name: &str,
    preset: Option<Preset>,
) -> Result<String, SimError> {
    let info = ResumeInfo {
        case: None,
        preset: preset.map(|p| format!("{p:?}").to_lowercase()),
    };
    run_loaded(args, case, rotor, name, preset, &info)
}

fn run_loaded(
    args: &RunUpArgs,
    mut case: RunUpCase,
    rotor: &RotorConfig,
    name: &str,
    preset: Option<Preset>,
    info: &ResumeInfo,
) -> Result<String, SimError> {
    if let Some(p) = preset {
        apply_preset(&mut case, p);
    }
    let io = |p: &Path| {
        let p = p.display().to_string();
        move |e: std::io::Error| SimError::output(&p, e)
    };
    let out_dir = args.resume.clone().unwrap_or_else(|| args.out.clone());
    if !(args.checkpoint_every >= 0.0 && args.checkpoint_every.is_finite()) {
        return Err(SimError::config(
            "--checkpoint-every",
            "seconds of wall time, >= 0 (0: no periodic checkpoints)",
        ));
    }
    // The resolved case (every key, its defaults and the preset applied, and the rotor
    // tables): a checkpoint of any other case is refused.
    let case_hash = super::checkpoint::fnv64(format!("{case:?}\n{rotor:?}\n{preset:?}").as_bytes());
    std::fs::create_dir_all(&out_dir).map_err(io(&out_dir))?;
    // The checkpoint is checked before anything is written: a refused one leaves the
    // folder as it was.
    let mut warnings = Vec::new();
    let loaded = match &args.resume {
        Some(_) => super::checkpoint::load(&out_dir, case_hash, &mut warnings)?,
        None => None,
    };
    for w in &warnings {
        eprintln!("whirl: warning: {w}");
    }
    let resume_json = out_dir.join("resume.json");
    let text = serde_json::to_string_pretty(info)
        .map_err(|e| SimError::output(resume_json.display(), e))?;
    std::fs::write(&resume_json, text).map_err(io(&resume_json))?;
    STOP.store(false, std::sync::atomic::Ordering::SeqCst);
    let start = std::time::Instant::now();
    let mut phases = Phases::default();
    let mut run = RunUp::new(&case, rotor)?;
    phases.setup_s = start.elapsed().as_secs_f64();
    let films = run.film_names();
    let max_hz = case.speed.max_rpm / 60.0;
    let dt_out = 1.0 / (max_hz * case.output.samples_per_revolution);
    let csv = out_dir.join("timeseries.csv");
    let (mut rec, wall_before) = match &loaded {
        Some(c) => {
            run.restore(&c.payload)
                .map_err(|e| SimError::Checkpoint(format!("{}: {e}", c.file.display())))?;
            if !args.quiet {
                eprintln!(
                    "whirl: resuming from {} at t = {:.6} s ({:.0} rpm)",
                    c.file.display(),
                    c.position.time,
                    c.position.speed_rpm
                );
            }
            let rec = Recorder::resume(&csv, dt_out, &c.position, run.sample())?;
            (rec, c.position.wall_s)
        }
        None => {
            let mut rec = Recorder::new(&csv, dt_out, run.record_name(), &films)?;
            rec.observe(run.sample()).map_err(io(&csv))?;
            (rec, 0.0)
        }
    };
    let bar = if args.quiet {
        indicatif::ProgressBar::hidden()
    } else {
        let b = indicatif::ProgressBar::new(1000);
        b.set_style(
            indicatif::ProgressStyle::with_template(
                "{spinner} [{elapsed_precise}] {bar:30} {msg} (ETA {eta})",
            )
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        b
    };
    let end = run.end_time();
    let mut last_checkpoint = std::time::Instant::now();
    let mut checkpoints = true;
    let stopped = || STOP.load(std::sync::atomic::Ordering::SeqCst);
    while run.time() < end * (1.0 - 1e-12) {
        let t_step = std::time::Instant::now();
        let stepped = run.step();
        phases.stepping_s += t_step.elapsed().as_secs_f64();
        if let Err(e) = stepped {
            // The run stops: keep what was recorded and a checkpoint of the last accepted
            // step (its motion and the films' accepted histories).
            bar.finish_and_clear();
            let wall = wall_before + start.elapsed().as_secs_f64();
            let saved = checkpoints
                && write_checkpoint(&mut run, &mut rec, &out_dir, case_hash, wall).is_ok();
            let _ = rec.sync();
            return Err(SimError::Numerics(format!(
                "{e}; the recording up to t = {:.6} s is kept in {}{}",
                run.time(),
                csv.display(),
                if saved {
                    format!(
                        ", a checkpoint of that step in {}",
                        out_dir.join(super::checkpoint::LATEST).display()
                    )
                } else {
                    String::new()
                }
            )));
        }
        let t_rec = std::time::Instant::now();
        rec.observe(run.sample()).map_err(io(&csv))?;
        phases.recording_s += t_rec.elapsed().as_secs_f64();
        let st = run.stats();
        let due = (args.checkpoint_every > 0.0
            && last_checkpoint.elapsed().as_secs_f64() >= args.checkpoint_every)
            || args
                .checkpoint_every_steps
                .is_some_and(|k| k > 0 && st.steps.is_multiple_of(k));
        if stopped() || (due && checkpoints) {
            let t_ckp = std::time::Instant::now();
            let wall = wall_before + start.elapsed().as_secs_f64();
            if let Err(e) = write_checkpoint(&mut run, &mut rec, &out_dir, case_hash, wall) {
                if stopped() {
                    return Err(e);
                }
                eprintln!("whirl: warning: {e}; no further checkpoints");
                checkpoints = false;
            }
            last_checkpoint = std::time::Instant::now();
            phases.checkpoints_s += t_ckp.elapsed().as_secs_f64();
        }
        if stopped() {
            bar.finish_and_clear();
            return Err(SimError::Interrupted {
                time: run.time(),
                speed_rpm: run.sample().speed_rpm,
                dir: out_dir.display().to_string(),
            });
        }
        if st.steps % 20 == 0 {
            let s = run.sample();
            bar.set_position((1000.0 * run.time() / end) as u64);
            bar.set_message(format!(
                "t {:.3}/{:.1} s, {:.0} rpm, {:.0} steps/s",
                run.time(),
                end,
                s.speed_rpm,
                st.steps as f64 / start.elapsed().as_secs_f64().max(1e-9)
            ));
        }
    }
    bar.finish_and_clear();
    rec.out.flush().map_err(io(&csv))?;
    let wall = wall_before + start.elapsed().as_secs_f64();
    let model_reynolds = run
        .model()
        .modified_reynolds(crate::units::rad_per_s(case.speed.max_rpm));
    let st = run.stats();
    let info = RunInfo {
        case: Some(name.to_string()),
        max_speed_rpm: Some(case.speed.max_rpm),
        min_speed_rpm: Some(case.speed.min_rpm),
        duration_s: Some(case.speed.duration),
        record_node: Some(run.record_name().to_string()),
        films: Some(films.clone()),
        thrust_films: Some(case.thrust.iter().map(|t| t.name.clone()).collect()),
        wall_time_s: Some(wall),
        steps: Some(st.steps),
        rejected_steps: Some(st.rejected_steps),
        film_solves: Some(st.film_solves),
        unsettled_edge_solves: Some(st.unsettled_edge_solves),
        storage_limited_steps: Some(st.storage_limited),
        storage_over_tolerance_steps: Some(st.storage_over_tolerance),
        newton_iterations: Some(st.newton_iterations),
        preset: preset.map(|p| format!("{p:?}").to_lowercase()),
        thermal_model: Some(case.thermal.model.name().into()),
        thermal_step_s: (case.thermal.model != crate::config::ThermalModel::Isothermal)
            .then_some(case.thermal.step),
        thermal_updates: Some(st.thermal_updates),
        thermal_balance_error: Some(st.thermal_balance_error),
        thermal_wall_time_s: Some(st.thermal_seconds),
        thermal_energy_wall_time_s: case
            .thermal
            .model
            .is_3d()
            .then_some(st.thermal_energy_seconds),
        thermal_energy_solves: case.thermal.model.is_3d().then(|| {
            let (s, i, f) = st.thermal_energy_counts;
            [s, i, f]
        }),
        modified_reynolds: Some(films.iter().cloned().zip(model_reynolds).collect()),
        extra: Default::default(),
    };
    let run_json = out_dir.join("run.json");
    let write_info = |cost: &RunCost| -> Result<(), SimError> {
        let mut info = info.clone();
        let value =
            serde_json::to_value(cost).map_err(|e| SimError::output(run_json.display(), e))?;
        info.extra.insert("cost".into(), value);
        let text = serde_json::to_string_pretty(&info)
            .map_err(|e| SimError::output(run_json.display(), e))?;
        std::fs::write(&run_json, text).map_err(io(&run_json))
    };
    let mut cost = RunCost::new(&st, &films, phases, wall);
    write_info(&cost)?;
    let t_post = std::time::Instant::now();
    let summary = crate::post::report(&out_dir, &crate::post::ReportOptions::default())?;
    // The post-processing's own time, known only now: run.json again with it.
    cost.wall_s.post_s = Some(t_post.elapsed().as_secs_f64());
    write_info(&cost)?;
    if args.json {
        return serde_json::to_string_pretty(&summary)
            .map_err(|e| SimError::output("stdout (JSON)", e));
    }
    let head = format!(
        "whirl runup: {name}{}\n  simulated {:.2} s ({:.0} -> {:.0} rpm) in {:.1} s wall\n  {} steps ({} rejected), {} film solves\n  {} step attempts with a film's storage error over its tolerance ({})\n",
        preset.map_or(String::new(), |p| format!(
            " (preset {})",
            format!("{p:?}").to_lowercase()
        )),
        case.speed.duration,
        case.speed.min_rpm,
        case.speed.max_rpm,
        wall,
        st.steps,
        st.rejected_steps,
        st.film_solves,
        st.storage_over_tolerance,
        if case.integration.storage_control() {
            format!("{} limited the step", st.storage_limited)
        } else {
            "not controlled: integration.storage_error_control = false".to_string()
        },
    );
    let head = if st.thermal_updates > 0 {
        head + &format!(
            "  thermal ({}): {} updates every {:.1} ms in {:.2} s wall{}, energy balance closed to {:.1e}\n",
            case.thermal.model.name(),
            st.thermal_updates,
            1e3 * case.thermal.step,
            st.thermal_seconds,
            if case.thermal.model.is_3d() {
                let (s, i, f) = st.thermal_energy_counts;
                format!(
                    " ({:.2} s of it in {s} energy solves: {:.0} iterations each, {f} preconditioners)",
                    st.thermal_energy_seconds,
                    i as f64 / s.max(1) as f64
                )
            } else {
                String::new()
            },
            st.thermal_balance_error
        )
    } else {
        head
    };
    let edges = if st.unsettled_edge_solves > 0 {
        format!(
            "  {} film solves left an edge node's draining condition unsettled (it sits on the switch)\n",
            st.unsettled_edge_solves
        )
    } else {
        String::new()
    };
    Ok(head + &edges + &summary_table(&summary, &out_dir))
}

/// The seed's Table 1 figures and each film's extremes, for the terminal (`f_Rot` = speed /
/// max speed, `f` = frequency / max speed).
fn summary_table(s: &crate::post::Summary, out: &Path) -> String {
    use std::fmt::Write;
    let fig = &s.figures;
    let opt = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.3}"));
    let mut t = String::new();
    let _ = writeln!(
        t,
        "\n  synchronous resonance   f_Rot {:>7}   1x amplitude {} m",
        opt(fig.synchronous_resonance_f_rot),
        fig.synchronous_resonance_amplitude
            .map_or("-".to_string(), |a| format!("{a:.3e}"))
    );
    let _ = writeln!(
        t,
        "  whip onset              f_Rot {:>7}   threshold {:.3e} m",
        opt(fig.whip_onset_f_rot),
        fig.whip_threshold
    );
    let _ = writeln!(
        t,
        "  whip frequency          f     {:>7}",
        opt(fig.whip_frequency_f)
    );
    let _ = writeln!(
        t,
        "  max amplitude s_x       {:.3e} m at f_Rot {}",
        fig.max_amplitude,
        opt(fig.max_amplitude_f_rot)
    );
    if !s.film_extremes.is_empty() {
        let w = s
            .film_extremes
            .keys()
            .map(|k| k.len())
            .max()
            .unwrap_or(4)
            .max(4);
        let reynolds = s.run.modified_reynolds.clone().unwrap_or_default();
        let _ = writeln!(
            t,
            "\n  {:<w$}   eps max (f_Rot)    F_min (f_Rot)    interior (f_Rot)   Re* (max speed)",
            "film"
        );
        for (name, e) in &s.film_extremes {
            let re = reynolds
                .get(name)
                .map_or("-".to_string(), |r| format!("{r:.3}"));
            let _ = writeln!(
                t,
                "  {name:<w$}   {:.3} ({:.3})      {:.3} ({:.3})      {}   {re}",
                e.eps_max,
                e.eps_max_f_rot,
                e.fmin_min,
                e.fmin_min_f_rot,
                match (e.fmin_interior_min, e.fmin_interior_min_f_rot) {
                    (Some(f), Some(r)) => format!("{f:.3} ({r:.3})"),
                    _ => "-            ".to_string(),
                }
            );
        }
        for (name, r) in reynolds.iter().filter(|(_, r)| **r > REYNOLDS_WARNING) {
            let _ = writeln!(
                t,
                "  warning: film {name}: modified Reynolds number {r:.2} > {REYNOLDS_WARNING}: \
                 its fluid inertia, which the Reynolds equation neglects, is not small"
            );
        }
    }
    let _ = write!(
        t,
        "\n  results in {}: summary.json (all figures), spectrogram.png, envelope.png,\n  eccentricity.png, fmin.png, orbit_*.png, timeseries.csv / .npy (docs/output.md)",
        out.display()
    );
    t
}
