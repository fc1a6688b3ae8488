//! Fuzzing of the monitor's public API (proptest): settings from anywhere, sample streams
//! with glitches (NaN, ±inf, huge displacements, negative, zero and absurd speeds, speed
//! steps), and film-model updates at arbitrary positions, speeds, temperatures, masses and
//! thermal balances. The property: every call returns finite figures or a documented
//! error, the counters add up, and nothing panics. Coverage and the long run:
//! `docs/fuzzing.md`; `WHIRL_FUZZ_CASES=N` runs N cases per property. Shrunk failures are
//! kept as named tests at the end of this file.

use core::f32::consts::TAU;
use proptest::prelude::*;
use whirl_kernel::fixtures;
use whirl_kernel::{
    Cavitation, ElrodAdams, HalfSommerfeld, Journal, LumpedFilm, SolveError, SwiftStieber,
};
use whirl_monitor::model::stability;
use whirl_monitor::{
    Block, EventKind, FilmEstimate, FilmModel, MAX_DISPLACEMENT, ModelError, ModelInput, Monitor,
    MonitorConfig, Sample,
};

/// The model's film grid: small (a case solves several films), the kernel's coarsest.
const NX: usize = 16;
const NY: usize = 6;

/// Newton budget of the model's solves (`SolveOptions::default()`, which it uses).
const MODEL_ITERATIONS: u16 = 50;

/// Most samples one case feeds: a few blocks at the lowest sample density that still
/// analyses (4 per revolution, 20 revolutions a block), more at a fast sample rate.
const MAX_SAMPLES: usize = 6000;

/// Cases per property of the CI tier (streams, film-model updates, stability), sized with
/// the kernel's fuzzing (measured in `docs/fuzzing.md`).
const STREAM_CASES: u32 = 3000;
const MODEL_CASES: u32 = 2000;
const STABILITY_CASES: u32 = 50000;

/// Cases per property: the CI tier's, or `WHIRL_FUZZ_CASES` for a long run.
fn cases(ci: u32) -> u32 {
    std::env::var("WHIRL_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(ci)
}

fn config(ci: u32) -> ProptestConfig {
    ProptestConfig {
        cases: cases(ci),
        max_global_rejects: 0,
        ..ProptestConfig::default()
    }
}

/// As the kernel's fuzzing: special values every parameter is tried at.
const SPECIALS: [f32; 14] = [
    f32::NAN,
    f32::INFINITY,
    f32::NEG_INFINITY,
    0.0,
    -0.0,
    1.0,
    -1.0,
    f32::MIN_POSITIVE,
    1e-45,
    -1e-45,
    f32::MAX,
    -f32::MAX,
    1e-38,
    1e38,
];

/// A value around `nominal`: mostly a factor 0.5 to 2, often any decade from 1e-30 to 1e30
/// of it with either sign, sometimes special.
fn wild(nominal: f32) -> BoxedStrategy<f32> {
    prop_oneof![
        5 => (0.5..2.0f32).prop_map(move |s| nominal * s),
        3 => (-30i32..=30, any::<bool>(), 1.0..10.0f32).prop_map(move |(e, neg, m)| {
            let v = nominal * m * 10f32.powi(e);
            if neg { -v } else { v }
        }),
        2 => prop::sample::select(SPECIALS.to_vec()),
    ]
    .boxed()
}

/// As the kernel's fuzzing: in `nominal·[lo, hi)`, [`wild`] with odds `(10 − p) : 12 p`.
fn mostly(nominal: f32, lo: f32, hi: f32, p: u32) -> BoxedStrategy<f32> {
    prop_oneof![12 * p => (lo..hi).prop_map(move |s| nominal * s), (10 - p) => wild(nominal)]
        .boxed()
}

fn monitor_config() -> impl Strategy<Value = MonitorConfig> {
    (
        mostly(2000.0, 0.5, 4.0, 8),
        mostly(5e-6, 0.3, 3.0, 8),
        mostly(1e-5, 0.3, 3.0, 8),
        mostly(1e-5, 0.3, 3.0, 8),
        mostly(0.7, 0.1, 1.4, 8),
        prop_oneof![6 => 1u8..=4, 1 => any::<u8>()],
        mostly(0.2, 0.1, 4.0, 8),
    )
        .prop_map(
            |(sample_rate, whirl, sync, drift, hysteresis, persistence, lock)| MonitorConfig {
                sample_rate,
                whirl_threshold: whirl,
                sync_alarm: sync,
                drift_limit: drift,
                hysteresis,
                persistence,
                lock_slope: lock,
            },
        )
}

/// A probe signal: a static position that drifts, a 1x orbit, a subsynchronous whirl at a
/// ratio of the speed or locked on a frequency, noise, on a speed ramp; and glitches.
#[derive(Clone, Debug)]
struct Signal {
    samples: usize,
    rpm: [f32; 2],
    offset: [f32; 2],
    drift: [f32; 2],
    sync: f32,
    whirl: f32,
    ratio: f32,
    /// Whirl on a fixed frequency (Hz) instead of a ratio (oil whip).
    locked: Option<f32>,
    noise: f32,
    /// `(sample, kind, value)`: the sample replaced by a glitch.
    glitches: Vec<(usize, u8, f32)>,
}

fn signal() -> impl Strategy<Value = Signal> {
    (
        0usize..MAX_SAMPLES,
        [mostly(6000.0, 0.0, 3.0, 8), mostly(6000.0, 0.0, 3.0, 8)],
        [mostly(1e-5, -3.0, 3.0, 8), mostly(1e-5, -3.0, 3.0, 8)],
        [mostly(1e-6, -3.0, 3.0, 8), mostly(1e-6, -3.0, 3.0, 8)],
        mostly(1e-5, 0.0, 3.0, 8),
        mostly(1e-5, 0.0, 3.0, 8),
        mostly(0.45, 0.1, 2.0, 8),
        prop_oneof![3 => Just(None), 1 => mostly(40.0, 0.5, 2.0, 8).prop_map(Some)],
        mostly(1e-7, 0.0, 10.0, 8),
        prop::collection::vec((0usize..MAX_SAMPLES, 0u8..8, wild(1.0)), 0..12),
    )
        .prop_map(
            |(samples, rpm, offset, drift, sync, whirl, ratio, locked, noise, glitches)| Signal {
                samples,
                rpm,
                offset,
                drift,
                sync,
                whirl,
                ratio,
                locked,
                noise,
                glitches,
            },
        )
}

impl Signal {
    /// The samples at `rate` (Hz), each computed from the time alone (no state: the signal
    /// is a pure function, so a glitch changes one sample only).
    fn samples(&self, rate: f32) -> Vec<Sample> {
        let dt = if rate.is_finite() && rate > 0.0 {
            1.0 / rate
        } else {
            5e-4
        };
        let n = self.samples.max(1) as f32;
        let mut angle = 0.0f32;
        let mut whirl_angle = 0.0f32;
        let mut out: Vec<Sample> = (0..self.samples)
            .map(|i| {
                let s = i as f32 / n;
                let rpm = self.rpm[0] + (self.rpm[1] - self.rpm[0]) * s;
                let omega = rpm * TAU / 60.0;
                angle = (angle + omega * dt) % TAU;
                let wf = match self.locked {
                    Some(f) => f * TAU,
                    None => self.ratio * omega,
                };
                whirl_angle = (whirl_angle + wf * dt) % TAU;
                // A cheap deterministic noise.
                let h = ((i as u32).wrapping_mul(2_654_435_761) >> 8) as f32 / 16_777_216.0 - 0.5;
                Sample {
                    x: self.offset[0]
                        + self.drift[0] * s
                        + self.sync * angle.cos()
                        + self.whirl * whirl_angle.cos()
                        + self.noise * h,
                    y: self.offset[1]
                        + self.drift[1] * s
                        + self.sync * angle.sin()
                        + self.whirl * whirl_angle.sin()
                        - self.noise * h,
                    speed_rpm: rpm,
                }
            })
            .collect();
        for &(at, kind, v) in &self.glitches {
            if let Some(s) = out.get_mut(at) {
                match kind {
                    0 => s.x = v,
                    1 => s.y = v,
                    2 => s.speed_rpm = v,
                    3 => s.x = f32::NAN,
                    4 => s.speed_rpm = -s.speed_rpm - 1.0,
                    5 => s.speed_rpm = 0.0,
                    6 => {
                        s.x = v;
                        s.y = -v;
                    }
                    _ => s.speed_rpm *= 10.0,
                }
            }
        }
        out
    }
}

/// What `Monitor::push` documents it takes.
fn valid_sample(s: &Sample) -> bool {
    s.x.abs() <= MAX_DISPLACEMENT
        && s.y.abs() <= MAX_DISPLACEMENT
        && s.speed_rpm.is_finite()
        && s.speed_rpm >= 0.0
}

/// Every figure of a block finite; an analysed block's whirl ratio inside the band
/// (bins 1 to 18 of 20 revolutions, refined by at most half a bin: 0.025 to 0.925), its
/// radii non-negative; a block that was not analysed has its figures zero, as documented.
fn check_block(b: &Block) -> Result<(), TestCaseError> {
    let figures = [
        b.speed_rpm,
        b.static_position[0],
        b.static_position[1],
        b.drift[0],
        b.drift[1],
        b.envelope[0],
        b.envelope[1],
        b.sync_forward.re,
        b.sync_forward.im,
        b.sync_backward.re,
        b.sync_backward.im,
        b.sub.amplitude,
        b.sub.ratio,
        b.sub.frequency,
        b.sub.counter_amplitude,
    ];
    prop_assert!(b.time.is_finite(), "block time {}", b.time);
    for (k, v) in figures.iter().enumerate() {
        prop_assert!(v.is_finite(), "block figure {k} = {v}: {b:?}");
    }
    prop_assert!(b.speed_rpm >= 0.0, "{b:?}");
    if b.valid {
        prop_assert!(
            b.sub.ratio >= 0.025 && b.sub.ratio <= 0.925,
            "whirl ratio {} outside the band",
            b.sub.ratio
        );
        prop_assert!(b.sub.amplitude >= 0.0 && b.sub.counter_amplitude >= 0.0);
        prop_assert!(b.envelope[0] >= 0.0 && b.envelope[1] >= 0.0);
        all_finite_amplitudes(b)?;
    } else {
        prop_assert!(
            figures[1..].iter().all(|&v| v == 0.0),
            "figures of an unanalysed block: {b:?}"
        );
    }
    Ok(())
}

fn all_finite_amplitudes(b: &Block) -> Result<(), TestCaseError> {
    prop_assert!(b.sync_amplitude().is_finite() && b.sync_amplitude_x().is_finite());
    Ok(())
}

fn check_event_kind(k: &EventKind) -> Result<(), TestCaseError> {
    prop_assert!(!k.name().is_empty());
    prop_assert!(k.value().is_finite(), "event value: {k:?}");
    match *k {
        EventKind::WhirlOnset {
            ratio,
            frequency,
            amplitude,
            ..
        } => prop_assert!(ratio.is_finite() && frequency.is_finite() && amplitude.is_finite()),
        EventKind::WhipLockIn {
            frequency,
            ratio,
            slope,
        } => prop_assert!(frequency.is_finite() && ratio.is_finite() && slope.is_finite()),
        EventKind::PositionDrift { drift, position } => {
            prop_assert!(drift.is_finite() && position[0].is_finite() && position[1].is_finite())
        }
        _ => {}
    }
    Ok(())
}

/// Feeds `signal` through a monitor of `cfg` and checks every block, event and counter.
fn monitor_case(
    cfg: MonitorConfig,
    signal: &Signal,
    baseline: Option<[f32; 2]>,
) -> Result<(), TestCaseError> {
    let mut m = match Monitor::new(cfg) {
        Ok(m) => m,
        Err(e) => {
            prop_assert!(!e.to_string().is_empty());
            prop_assert!(cfg.validate().is_err());
            return Ok(());
        }
    };
    prop_assert_eq!(*m.config(), cfg);
    if let Some(b) = baseline {
        let admissible = b.iter().all(|v| v.abs() <= MAX_DISPLACEMENT);
        match m.set_baseline(b) {
            Ok(()) => prop_assert!(admissible, "baseline {b:?} accepted"),
            Err(e) => {
                prop_assert!(!admissible, "baseline {b:?} refused");
                prop_assert!(!e.to_string().is_empty());
            }
        }
    }
    let (mut accepted, mut rejected, mut blocks, mut popped) = (0u64, 0u32, 0u32, 0u64);
    let mut any_valid = false;
    for s in signal.samples(cfg.sample_rate) {
        let before = m.dropped_events();
        let block = m.push(&s);
        if valid_sample(&s) {
            accepted += 1;
        } else {
            rejected += 1;
            prop_assert!(block.is_none(), "a rejected sample closed a block");
        }
        prop_assert_eq!(m.samples(), accepted);
        prop_assert_eq!(m.rejected_samples(), rejected);
        if let Some(b) = block {
            prop_assert_eq!(b.index, blocks, "blocks out of order");
            blocks += 1;
            check_block(&b)?;
            any_valid |= b.valid;
        }
        prop_assert!(m.dropped_events() >= before);
        // Read the queue now and then, as a firmware loop would.
        if accepted % 97 == 0 {
            while let Some(e) = m.pop_event() {
                popped += 1;
                prop_assert!(e.time.is_finite() && e.speed_rpm.is_finite(), "{e:?}");
                check_event_kind(&e.kind)?;
            }
        }
    }
    while let Some(e) = m.pop_event() {
        popped += 1;
        prop_assert!(e.time.is_finite() && e.speed_rpm.is_finite(), "{e:?}");
        check_event_kind(&e.kind)?;
    }
    let _ = popped;
    match m.last_block() {
        Some(b) => {
            prop_assert!(b.valid && any_valid);
            check_block(b)?;
        }
        None => prop_assert!(!any_valid, "a valid block was not kept"),
    }
    Ok(())
}

proptest! {
    #![proptest_config(config(STREAM_CASES))]

    /// Any settings, any stream: finite blocks and events, counters that add up.
    #[test]
    fn monitor_streams_give_finite_blocks_and_events(
        cfg in monitor_config(),
        s in signal(),
        baseline in prop_oneof![3 => Just(None), 1 => [wild(1e-5), wild(1e-5)].prop_map(Some)],
    ) {
        monitor_case(cfg, &s, baseline)?;
    }
}

// ---------------------------------------------------------------------------------------
// The film model
// ---------------------------------------------------------------------------------------

fn check_estimate(e: &FilmEstimate) -> Result<(), TestCaseError> {
    let v = [
        e.load[0],
        e.load[1],
        e.load_magnitude,
        e.min_film,
        e.power_loss,
        e.film_temperature,
        e.balance_temperature,
    ];
    for (k, x) in v.iter().enumerate() {
        prop_assert!(x.is_finite(), "estimate figure {k} = {x}: {e:?}");
    }
    for r in e.stiffness.iter().chain(e.damping.iter()) {
        prop_assert!(r[0].is_finite() && r[1].is_finite(), "{e:?}");
    }
    prop_assert!(e.min_film > 0.0);
    prop_assert!(e.iterations <= MODEL_ITERATIONS);
    if let Some(s) = e.stability {
        prop_assert!(
            s.whirl_ratio.is_finite() && s.critical_mass.is_finite() && s.margin.is_finite(),
            "{s:?}"
        );
    }
    Ok(())
}

fn check_model_error(e: &ModelError) -> Result<(), TestCaseError> {
    prop_assert!(!e.to_string().is_empty());
    match *e {
        ModelError::Input(p) => prop_assert!(!p.to_string().is_empty()),
        ModelError::Solve(s) => match s {
            SolveError::NotConverged {
                iterations,
                residual,
            } => prop_assert!(iterations <= MODEL_ITERATIONS && !residual.is_nan()),
            SolveError::GapClosed { i, j } => {
                prop_assert!((i as usize) < NX && (j as usize) < NY)
            }
            SolveError::NonFinite | SolveError::Singular => {}
            other => prop_assert!(false, "unexpected model error {other:?}"),
        },
    }
    Ok(())
}

#[derive(Clone, Debug)]
struct Update {
    position: [f32; 2],
    speed_rpm: f32,
    temperature: f32,
    reset: bool,
}

fn update() -> impl Strategy<Value = Update> {
    (
        (mostly(0.5, 0.0, 1.5, 8), wild(1.0)),
        prop_oneof![8 => Just(None), 1 => [wild(5e-5), wild(5e-5)].prop_map(Some)],
        mostly(6000.0, -0.5, 4.0, 8),
        mostly(330.0, 0.8, 1.3, 8),
        prop::bool::weighted(0.1),
    )
        .prop_map(|((eps, a), raw, speed_rpm, temperature, reset)| {
            let c = fixtures::PLAIN_CLEARANCE as f32;
            Update {
                position: raw.unwrap_or([eps * c * a.cos(), eps * c * a.sin()]),
                speed_rpm,
                temperature,
                reset,
            }
        })
}

fn lumped() -> impl Strategy<Value = Option<LumpedFilm<f32>>> {
    prop_oneof![
        1 => Just(None),
        2 => (
            mostly(313.0, 0.9, 1.1, 8),
            mostly(0.8, 0.0, 1.25, 8),
            prop_oneof![Just(None), mostly(1e-5, 0.5, 2.0, 8).prop_map(Some)],
            mostly(850.0, 0.9, 1.1, 8),
            mostly(1900.0, 0.9, 1.1, 8),
            mostly(0.13, 0.9, 1.1, 8),
        )
            .prop_map(|(supply_temperature, carry_over, supply_flow, density, specific_heat, conductivity)| {
                Some(LumpedFilm {
                    supply_temperature,
                    carry_over,
                    supply_flow,
                    density,
                    specific_heat,
                    conductivity,
                })
            }),
    ]
}

fn model_case<C: Cavitation<f32>>(
    film: &Journal<f32, C, NX, NY>,
    thermal: Option<LumpedFilm<f32>>,
    mass: Option<f32>,
    updates: &[Update],
) -> Result<(), TestCaseError> {
    let mut m = Box::new(FilmModel::<NX, NY>::new());
    match m.set_thermal(thermal) {
        Ok(()) => {}
        Err(e) => {
            prop_assert!(thermal.is_some_and(|t| t.validate().is_err()), "{e}");
        }
    }
    match m.set_mass(mass) {
        Ok(()) => prop_assert!(mass.is_none_or(|x| x > 0.0 && x.is_finite())),
        Err(e) => {
            prop_assert!(!e.to_string().is_empty());
            prop_assert!(mass.is_some());
        }
    }
    for u in updates {
        if u.reset {
            m.reset();
        }
        let input = ModelInput {
            position: u.position,
            speed_rpm: u.speed_rpm,
            temperature: u.temperature,
        };
        match m.update(film, &input) {
            Ok(e) => check_estimate(&e)?,
            Err(e) => check_model_error(&e)?,
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(config(MODEL_CASES))]

    /// Film-model updates of the plain test journal (f32) with every cavitation model, any
    /// thermal balance and mass, at any position, speed and temperature.
    #[test]
    fn film_model_updates_are_finite_or_fail_cleanly(
        model in 0u8..4,
        thermal in lumped(),
        mass in prop_oneof![2 => Just(None), 1 => wild(10.0).prop_map(Some)],
        updates in prop::collection::vec(update(), 1..5),
    ) {
        match model {
            0 => model_case(&fixtures::plain_journal::<f32, _, NX, NY>(fixtures::two_phase()).unwrap(), thermal, mass, &updates)?,
            1 => model_case(&fixtures::plain_journal::<f32, _, NX, NY>(HalfSommerfeld).unwrap(), thermal, mass, &updates)?,
            2 => model_case(&fixtures::plain_journal::<f32, _, NX, NY>(SwiftStieber { p_cav: fixtures::AMBIENT as f32 }).unwrap(), thermal, mass, &updates)?,
            _ => model_case(&fixtures::plain_journal::<f32, _, NX, NY>(ElrodAdams::new(0.3 * fixtures::AMBIENT as f32).unwrap()).unwrap(), thermal, mass, &updates)?,
        }
    }
}

proptest! {
    #![proptest_config(config(STABILITY_CASES))]

    /// Lund's threshold from any coefficients, speed and mass: `None`, or finite figures.
    #[test]
    fn stability_is_none_or_finite(
        k in [[wild(1e7), wild(1e6)], [wild(-1e6), wild(1e7)]],
        d in [[wild(1e4), wild(1e3)], [wild(1e3), wild(1e4)]],
        omega in wild(600.0),
        mass in wild(5.0),
    ) {
        if let Some(s) = stability(&k, &d, omega, mass) {
            prop_assert!(
                s.whirl_ratio.is_finite() && s.critical_mass.is_finite() && s.margin.is_finite(),
                "{s:?} from {k:?} {d:?} {omega} {mass}"
            );
            prop_assert!(s.whirl_ratio > 0.0 && s.critical_mass > 0.0);
        }
    }
}

// ---------------------------------------------------------------------------------------
// Regressions found by the fuzzing above (each the shrunk case, named for what it was)
// ---------------------------------------------------------------------------------------

/// Lund's threshold gave a NaN margin for a negative mass and an infinite one for a mass of
/// 1.2e-38 kg (accepted by `set_mass`), and a zero whirl ratio at an infinite speed.
#[test]
fn regression_stability_margin_of_absurd_masses_and_speeds() {
    let k = [[5e6, 5e5], [-5e5, 5e6]];
    let d = [[5e3, -1e3], [5e2, 1e-4]];
    assert!(stability(&k, &d, 300.0, -5.0).is_none());
    assert!(stability(&k, &d, 300.0, 1.175_494_4e-38).is_none());
    assert!(stability(&k, &d, f32::INFINITY, 2.5).is_none());
    let d = [[5e3, 0.0], [0.0, 5e3]];
    let s = stability(&[[5e6, 1e6], [-1e6, 5e6]], &d, 300.0, 2.5).unwrap();
    assert!(s.margin.is_finite() && s.whirl_ratio > 0.0, "{s:?}");
}

/// A 1x orbit of 4e19 m (a finite glitch) overflowed the block's sums to an infinite 1x
/// amplitude; such samples are now skipped and counted.
#[test]
fn regression_huge_finite_displacement_is_rejected() {
    let mut m = Monitor::new(MonitorConfig::new(1000.0, 1.5e-6)).unwrap();
    m.push(&Sample {
        x: 4.089e19,
        y: 0.0,
        speed_rpm: 6318.0,
    });
    assert_eq!(m.rejected_samples(), 1);
    assert_eq!(m.samples(), 0);
}

/// A drift baseline of 1e38 m made the drift from it infinite, and the drift event carried
/// it.
#[test]
fn regression_out_of_range_baseline_is_refused() {
    let mut m = Monitor::new(MonitorConfig::new(1000.0, 1.5e-6)).unwrap();
    assert!(m.set_baseline([1e38, 0.0]).is_err());
    assert!(m.set_baseline([f32::NAN, 0.0]).is_err());
    assert!(m.set_baseline([1e-5, -2e-5]).is_ok());
}

/// Speed glitches of 1e6 and 8.3e6 rpm at 5.2 kHz turned a step's shaft angle into up to
/// 4 rad, where the phasor's Taylor rotation (accurate to 0.16 rad) and its Newton step
/// diverge: the block's 1x was NaN. Long steps now take the phasor from the angle itself.
#[test]
fn regression_speed_glitch_keeps_the_blocks_finite() {
    let rate = 5186.363_f32;
    let mut m = Monitor::new(MonitorConfig::new(rate, 1.5e-6)).unwrap();
    let n = 3631usize;
    let mut blocks = 0;
    for i in 0..n {
        let speed_rpm = match i {
            3225 => 1.0e6,
            3586 => 8_321_422.5,
            _ => 3207.9724 * i as f32 / n as f32,
        };
        m.push(&Sample {
            x: 0.0,
            y: 0.0,
            speed_rpm,
        });
        if let Some(b) = m.last_block()
            && b.index >= blocks
        {
            blocks = b.index + 1;
            let sync = [b.sync_forward, b.sync_backward];
            assert!(
                sync.iter().all(|c| c.re.is_finite() && c.im.is_finite()),
                "block {} has a non-finite 1x: {b:?}",
                b.index
            );
        }
    }
    assert!(blocks > 1, "the glitches close blocks");
}
