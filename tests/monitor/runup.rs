//! The monitor on the host's run-ups against the post-processing: the Jeffcott example
//! (`examples/jeffcott.toml`, 3 s) and the reference turbocharger at the quick preset
//! (the built-in case), probe noise added to the record node's two probes.
//!
//! Reference: `whirl report`'s `whip_onset_f_rot` (a short-time Fourier transform of the x
//! motion, the first frame over the threshold from which 90 % of the rest stay over it) and
//! its `whip_frequency_f`. The monitor runs on the same record node's x and y with the same
//! threshold (`whip_threshold` of summary.json, applied to the whirl radius), online: it
//! cannot look ahead as the post-processing's persistence does.
//!
//! Measured: onset 1.23 % of the speed range from the post-processing's on the Jeffcott
//! run-up (7 642 against 7 777 rpm; ratio 0.383 against 0.403), 1.59 % on the turbocharger's
//! (13 578 against 14 152 rpm; ratio 0.454 against 0.470). The monitor's onset is the
//! earlier one on both: online it sees the whirl cross the threshold, the post-processing's
//! frame is a window later and waits for the whirl to stay. The two run-ups take 311 s
//! together in the test profile on the loaded 2-core machine (about a minute each in
//! release): within CI's time, so they run with `cargo test --workspace`
//! (`cargo test --test monitor runup -- --nocapture` prints the figures).

use whirl_monitor::MonitorConfig;
use whirl_sim::cli::monitor::{AnalyseOptions, ModelFilm, analyse, pairs};
use whirl_sim::cli::runup::{RunUpArgs, run};
use whirl_sim::config::BearingCase;
use whirl_sim::post::recording::{Recording, RunInfo, column};

/// The acceptance: the onset within 2 % of the speed range.
const ONSET_TOL_OF_RANGE: f64 = 0.02;
/// Whirl ratio against the spectrogram's frequency over speed at the onset: the spectrogram
/// resolves frequencies to its resolution (`stft.resolution_f`, ~0.006-0.01 in f), the
/// monitor to a tenth of its bins (0.005x) on a steady tone; a whirl that is growing and
/// sweeping through its onset frame moves both. 0.03.
const RATIO_TOL: f64 = 0.03;
/// Probe noise as a share of the whirl threshold, rms on each probe.
const NOISE_OF_THRESHOLD: f64 = 0.1;

struct Reference {
    onset_f_rot: f64,
    whip_f: f64,
    threshold: f64,
    max_rpm: f64,
    min_rpm: f64,
}

fn reference(dir: &std::path::Path) -> Reference {
    let text = std::fs::read_to_string(dir.join("summary.json")).unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    let num = |k: &str| {
        v.get(k)
            .and_then(|x| x.as_f64())
            .unwrap_or_else(|| panic!("summary.json: {k} missing or null"))
    };
    Reference {
        onset_f_rot: num("whip_onset_f_rot"),
        whip_f: num("whip_frequency_f"),
        threshold: num("whip_threshold"),
        max_rpm: num("max_speed_rpm"),
        min_rpm: num("min_speed_rpm"),
    }
}

/// Deterministic noise of unit variance (sum of four uniforms).
fn noise(seed: &mut u64) -> f64 {
    let mut s = 0.0;
    for _ in 0..4 {
        *seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        s += (*seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
    }
    s * 3.0f64.sqrt()
}

/// The load estimate against the run-up's own film force (the block's mean of `fx_`,
/// `fy_`), for the blocks below the whirl onset (in whirl and whip the orbit's mean is no
/// longer the quasi-static equilibrium): the 5 %.
const RUNUP_LOAD_RTOL: f64 = 0.05;

/// The Jeffcott example's bearings as a `whirl bearing` case (`examples/jeffcott.toml`).
const JEFFCOTT_BEARING: &str = "[geometry]\nradius = 0.0125\nwidth = 0.0125\nclearance = 4.0e-5\n\
    [fluid]\ndensity = 850.0\nviscosity = 0.015\n[operating]\nspeed_rpm = 3000.0\n\
    load = [0.0, -60.0]\n[cavitation]\nmodel = \"two-phase\"\nedges = \"ambient\"\n";

fn check(case: Option<&str>, name: &str) {
    let out = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("monitor-{name}"));
    let args = RunUpArgs {
        case: case.map(Into::into),
        out: out.clone(),
        preset: None,
        quiet: true,
        json: true,
        checkpoint_every: 0.0,
        checkpoint_every_steps: None,
        resume: None,
    };
    run(&args).unwrap();
    let r = reference(&out);
    let rec = Recording::from_csv(&out.join("timeseries.csv")).unwrap();
    let info = RunInfo::from_json_file(&out.join("run.json"))
        .unwrap()
        .unwrap();
    let node = info.record_node.clone().unwrap();
    // Probe noise on the record node's two probes.
    let sigma = NOISE_OF_THRESHOLD * r.threshold;
    let mut seed = 7u64;
    let names = rec.names().to_vec();
    let columns: Vec<Vec<f64>> = names
        .iter()
        .map(|n| {
            let c = rec.column(n).unwrap();
            if *n == column::x(&node) || *n == column::y(&node) {
                c.iter().map(|v| v + sigma * noise(&mut seed)).collect()
            } else {
                c.to_vec()
            }
        })
        .collect();
    let rec = Recording::new(names, columns).unwrap();
    let pairs = pairs(&rec, Some(&info)).unwrap();
    let config = MonitorConfig::new(rec.sample_rate() as f32, r.threshold as f32);
    let opts = AnalyseOptions {
        temperature: None,
        case_temperature: 323.15,
    };
    let bearing = case
        .is_some()
        .then(|| ModelFilm::from_case(&BearingCase::from_toml(JEFFCOTT_BEARING).unwrap()).unwrap());
    let report = analyse(&rec, &pairs, &config, bearing.as_ref(), &opts).unwrap();
    let p = &report.first;
    if bearing.is_some() {
        check_load(&rec, &report.pairs[1..], p.whirl_onset_s.unwrap());
    }
    let onset_rpm = p
        .whirl_onset_rpm
        .unwrap_or_else(|| panic!("{name}: no whirl onset; events {:?}", p.events));
    let want_rpm = r.onset_f_rot * r.max_rpm;
    let err = (onset_rpm - want_rpm).abs() / (r.max_rpm - r.min_rpm);
    let ratio = p.whirl_ratio.unwrap();
    let want_ratio = r.whip_f / r.onset_f_rot;
    eprintln!(
        "{name}: onset {onset_rpm:.0} rpm (post {want_rpm:.0} rpm): {:.2} % of the range; \
         ratio {ratio:.3} (post {want_ratio:.3}); threshold {:.2} um; events {:?}",
        100.0 * err,
        1e6 * r.threshold,
        p.events
    );
    assert!(
        err < ONSET_TOL_OF_RANGE,
        "{name}: onset error {err} of the range"
    );
    assert!(
        (ratio - want_ratio).abs() < RATIO_TOL,
        "{name}: ratio {ratio} vs {want_ratio}"
    );
}

/// Each journal pair's load estimate below the onset against its film's mean force.
fn check_load(rec: &Recording, pairs: &[whirl_sim::cli::monitor::PairReport], onset_s: f64) {
    let time = rec.time();
    let t0 = time[0];
    let mut worst = 0.0f64;
    for p in pairs {
        let fx = rec.column(&column::fx(&p.name)).unwrap();
        let fy = rec.column(&column::fy(&p.name)).unwrap();
        let mut n = 0;
        for (b, e) in &p.block_list {
            let Some(e) = e else { continue };
            // 20 revolutions around the block's centre, in time.
            let half = 10.0 / (b.speed_rpm as f64 / 60.0);
            if t0 + b.time + half >= onset_s {
                continue;
            }
            let idx: Vec<usize> = (0..time.len())
                .filter(|&i| (time[i] - t0 - b.time).abs() <= half)
                .collect();
            let mean = |c: &[f64]| idx.iter().map(|&i| c[i]).sum::<f64>() / idx.len() as f64;
            // The load on the film is minus the film's force on the journal.
            let (wx, wy) = (-mean(fx), -mean(fy));
            let w = wx.hypot(wy);
            let err = (e.load[0] as f64 - wx).hypot(e.load[1] as f64 - wy) / w;
            worst = worst.max(err);
            n += 1;
        }
        assert!(n >= 3, "{}: {n} blocks below the onset", p.name);
    }
    eprintln!(
        "load estimate against the run-up's film force below the onset: {:.2} % at worst",
        100.0 * worst
    );
    assert!(worst < RUNUP_LOAD_RTOL, "load error {worst}");
}

#[test]
fn jeffcott_onset_matches_the_post_processing() {
    check(Some("examples/jeffcott.toml"), "jeffcott");
}

#[test]
fn turbocharger_onset_matches_the_post_processing() {
    check(None, "turbocharger");
}
