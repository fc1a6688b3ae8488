//! Events on synthetic run-ups whose onset, ratio and amplitude are known in closed form.

use super::*;
use std::vec::Vec;

/// Sample rate of the synthetic signals, Hz.
const RATE: f64 = 5000.0;
/// Run-up of the synthetic signals: 2 000 to 8 000 rpm.
const RPM0: f64 = 2000.0;
const RPM1: f64 = 8000.0;
/// Duration of the ramp, s.
const DURATION: f64 = 12.0;
/// Whirl threshold of the tests, m.
const THRESHOLD: f64 = 4e-6;

/// Onset speed tolerance, as a share of the speed range: the subsynchronous radius is read
/// once a block (20 revolutions: 0.13-0.6 % of the range on this ramp) and the crossing is
/// interpolated linearly between block centres; the Hann-weighted mean of a linearly growing
/// amplitude is its value at the centre, so the residual is the window's asymmetry in time
/// on an accelerating shaft. 0.5 % of the range.
const ONSET_SPEED_TOL: f64 = 0.005;
/// Whirl ratio tolerance: a tenth of a bin (0.05x / 10): the Hann two-bin estimate is exact
/// for a stationary tone; the whirl's growth and the noise move it slightly.
const RATIO_TOL: f32 = 0.005;

fn rpm_at(t: f64) -> f64 {
    RPM0 + (RPM1 - RPM0) * (t / DURATION).min(1.0)
}

/// A deterministic, roughly Gaussian noise (sum of four uniforms of an LCG), unit variance.
struct Noise(u64);
impl Noise {
    fn next(&mut self) -> f64 {
        let mut s = 0.0;
        for _ in 0..4 {
            self.0 = self
                .0
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            s += (self.0 >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
        }
        s * (3.0f64).sqrt()
    }
}

/// Runs the ramp through a monitor: `signal(t, φ, speed_rpm) -> (x, y)` plus noise of
/// standard deviation `sigma` (m) on each probe; returns the events and the blocks.
fn run(
    cfg: MonitorConfig,
    sigma: f64,
    signal: impl Fn(f64, f64, f64) -> (f64, f64),
) -> (Vec<Event>, Vec<Block>) {
    let mut m = Monitor::new(cfg).unwrap();
    let mut noise = Noise(17);
    let dt = 1.0 / RATE;
    let n = (DURATION * RATE) as usize;
    let (mut phi, mut events, mut blocks) = (0.0f64, Vec::new(), Vec::new());
    for i in 0..n {
        let t = i as f64 * dt;
        if i > 0 {
            phi += 0.5 * (rpm_at(t - dt) + rpm_at(t)) / 60.0 * core::f64::consts::TAU * dt;
        }
        let rpm = rpm_at(t);
        let (x, y) = signal(t, phi, rpm);
        let s = Sample {
            x: (x + sigma * noise.next()) as f32,
            y: (y + sigma * noise.next()) as f32,
            speed_rpm: rpm as f32,
        };
        if let Some(b) = m.push(&s) {
            blocks.push(b);
        }
        while let Some(e) = m.pop_event() {
            events.push(e);
        }
    }
    assert_eq!(m.dropped_events(), 0);
    (events, blocks)
}

fn config() -> MonitorConfig {
    MonitorConfig {
        sync_alarm: 50e-6,
        drift_limit: 50e-6,
        ..MonitorConfig::new(RATE as f32, THRESHOLD as f32)
    }
}

/// 1x (8 µm), 2x (3 µm elliptic), probe noise (1 µm rms) and a static offset rising 20 µm
/// over the ramp: the synchronous lines and the drift stay out of the band; no whirl.
fn background(t: f64, phi: f64) -> (f64, f64) {
    let rise = 20e-6 * t / DURATION;
    (
        8e-6 * phi.cos() + 3e-6 * (2.0 * phi + 0.4).cos() - 10e-6,
        8e-6 * phi.sin() + 1.5e-6 * (2.0 * phi + 0.4).sin() - 30e-6 + rise,
    )
}

#[test]
fn no_whirl_event_from_noise_2x_and_drift() {
    let (events, blocks) = run(config(), 1e-6, |t, phi, _| background(t, phi));
    assert!(events.is_empty(), "{events:?}");
    // The band's largest reading over the run stays well below the threshold (the test
    // would otherwise pass by a hair).
    let worst = blocks
        .iter()
        .map(|b| b.sub.amplitude)
        .fold(0.0f32, f32::max);
    eprintln!("largest subsynchronous radius without whirl: {worst:e} m");
    assert!(
        worst < 0.25 * THRESHOLD as f32,
        "largest subsynchronous radius {worst}"
    );
}

/// A forward whirl at 0.46x whose radius grows linearly with speed from 0 at 4 000 rpm to
/// 12 µm at 8 000 rpm crosses the 4 µm threshold at 4 000 + 4 000/3 rpm: one onset there,
/// with the ratio, frequency, direction and amplitude of the synthetic whirl.
#[test]
fn whirl_onset_at_the_known_speed_ratio_and_amplitude() {
    let ratio = 0.46;
    let grow = |rpm: f64| (12e-6 * (rpm - 4000.0) / 4000.0).max(0.0);
    let (events, _) = run(config(), 1e-6, |t, phi, rpm| {
        let (x, y) = background(t, phi);
        let a = grow(rpm);
        (x + a * (ratio * phi).cos(), y + a * (ratio * phi).sin())
    });
    let onsets: Vec<_> = events
        .iter()
        .filter(|e| matches!(e.kind, EventKind::WhirlOnset { .. }))
        .collect();
    assert_eq!(onsets.len(), 1, "{events:?}");
    let e = onsets[0];
    let want = 4000.0 + 4000.0 * THRESHOLD / 12e-6;
    let err = (e.speed_rpm as f64 - want).abs() / (RPM1 - RPM0);
    eprintln!("onset {e:?}: speed error {err:.5} of the range (want {want} rpm)");
    assert!(
        err < ONSET_SPEED_TOL,
        "onset {} rpm, want {want}",
        e.speed_rpm
    );
    let EventKind::WhirlOnset {
        ratio: r,
        frequency,
        amplitude,
        direction,
    } = e.kind
    else {
        unreachable!()
    };
    assert_eq!(direction, Direction::Forward);
    assert!((r - ratio as f32).abs() < RATIO_TOL, "ratio {r}");
    let f = r * e.speed_rpm / 60.0;
    assert!(
        (frequency - f).abs() < 0.02 * f,
        "frequency {frequency}, {f}"
    );
    // The first block above reads the whirl radius at its centre: just above the threshold,
    // below what one block more of growth gives.
    let block_rpm = (RPM1 - RPM0) / DURATION * 20.0 * 60.0 / e.speed_rpm as f64;
    let block_growth = 12e-6 / 4000.0 * block_rpm;
    assert!(
        amplitude as f64 > THRESHOLD && (amplitude as f64) < THRESHOLD + 3.0 * block_growth,
        "amplitude {amplitude}, block growth {block_growth}"
    );
    // And its time is the onset speed's on the ramp.
    let t_want = (e.speed_rpm as f64 - RPM0) / (RPM1 - RPM0) * DURATION;
    assert!((e.time - t_want).abs() < 2.0 / RATE);
}

/// A whirl at 0.46x from 3 000 rpm that locks onto the natural frequency of 0.46 × 5 000 rpm
/// from 5 000 rpm on (oil whip): one onset, then one lock-in once the speed has moved
/// [`LOCK_SPAN`] beyond 5 000 rpm for two blocks, with the whip frequency.
#[test]
fn whip_locks_in_after_the_lock_speed() {
    let lock = 5000.0;
    let f_whip = 0.46 * lock / 60.0;
    let (events, _) = run(config(), 1e-6, |t, phi, rpm| {
        let (x, y) = background(t, phi);
        if rpm < 3000.0 {
            return (x, y);
        }
        // Whirl phase: 0.46 φ below the lock speed; above it, the whip's own frequency.
        let t_lock = (lock - RPM0) / (RPM1 - RPM0) * DURATION;
        let psi = if rpm < lock {
            0.46 * phi
        } else {
            let phi_lock = core::f64::consts::TAU / 60.0
                * (RPM0 * t_lock + 0.5 * (RPM1 - RPM0) / DURATION * t_lock * t_lock);
            0.46 * phi_lock + core::f64::consts::TAU * f_whip * (t - t_lock)
        };
        (x + 10e-6 * psi.cos(), y + 10e-6 * psi.sin())
    });
    let kinds: Vec<_> = events.iter().map(|e| e.kind.name()).collect();
    assert_eq!(kinds, ["whirl_onset", "whip_lock_in"], "{events:?}");
    let e = &events[1];
    let EventKind::WhipLockIn { frequency, .. } = e.kind else {
        unreachable!()
    };
    assert!(
        (frequency as f64 - f_whip).abs() < 0.01 * f_whip,
        "{frequency} vs {f_whip}"
    );
    // Found after the lock speed, within the span and two more blocks' worth of speed.
    let s = e.speed_rpm as f64;
    eprintln!("lock-in {e:?}");
    assert!(
        s > lock && s < lock * (1.0 + 3.0 * LOCK_SPAN as f64),
        "lock-in at {s} rpm"
    );
}

/// A 1x orbit that grows through the alarm level and a static position that walks away
/// from its start: one 1x alarm and one drift event, each within the persistence of its
/// crossing; a whirl that appears and vanishes raises an onset and a clearance.
#[test]
fn alarms_with_hysteresis() {
    let cfg = MonitorConfig {
        sync_alarm: 20e-6,
        drift_limit: 15e-6,
        ..config()
    };
    let (events, blocks) = run(cfg, 1e-6, |t, phi, rpm| {
        let a1 = 10e-6 + 20e-6 * t / DURATION; // crosses 20 µm at t = DURATION/2
        let walk = 30e-6 * t / DURATION; // crosses 15 µm at t = DURATION/2
        let whirl = if (4000.0..6000.0).contains(&rpm) {
            8e-6
        } else {
            0.0
        };
        (
            a1 * phi.cos() + walk + whirl * (0.42 * phi).cos(),
            a1 * phi.sin() + whirl * (0.42 * phi).sin(),
        )
    });
    let kinds: Vec<_> = events.iter().map(|e| e.kind.name()).collect();
    assert_eq!(
        kinds.iter().filter(|k| **k == "sync_alarm").count(),
        1,
        "{events:?}"
    );
    assert_eq!(kinds.iter().filter(|k| **k == "position_drift").count(), 1);
    assert_eq!(kinds.iter().filter(|k| **k == "whirl_onset").count(), 1);
    assert_eq!(kinds.iter().filter(|k| **k == "whirl_cleared").count(), 1);
    // Each raised within persistence + 1 blocks of its closed-form crossing.
    let block_at = |t: f64| blocks.iter().position(|b| b.time > t).unwrap();
    for name in ["sync_alarm", "position_drift"] {
        let e = events.iter().find(|e| e.kind.name() == name).unwrap();
        let k = blocks.iter().position(|b| b.time == e.time).unwrap();
        let k0 = block_at(DURATION / 2.0);
        assert!(
            k >= k0 && k <= k0 + 2,
            "{name}: block {k}, crossing at block {k0}"
        );
    }
}

/// Non-finite samples are skipped and counted; they raise nothing.
#[test]
fn bad_samples_are_counted_not_processed() {
    let mut m = Monitor::new(config()).unwrap();
    for s in [
        Sample {
            x: f32::NAN,
            y: 0.0,
            speed_rpm: 3000.0,
        },
        Sample {
            x: 0.0,
            y: f32::INFINITY,
            speed_rpm: 3000.0,
        },
        Sample {
            x: 0.0,
            y: 0.0,
            speed_rpm: -1.0,
        },
    ] {
        assert!(m.push(&s).is_none());
    }
    assert_eq!(m.rejected_samples(), 3);
    assert_eq!(m.samples(), 0);
    let bad = MonitorConfig {
        hysteresis: 1.5,
        ..config()
    };
    assert_eq!(
        Monitor::new(bad).err(),
        Some(ParamError::OutOfRange("hysteresis (-), in (0, 1]"))
    );
}
