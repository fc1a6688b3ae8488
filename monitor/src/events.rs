//! Events from the blocks of [`crate::bands`]: each alarm is raised once its reading has
//! stayed beyond its level for [`MonitorConfig::persistence`] blocks in a row and cleared once
//! it has stayed below `hysteresis` × the level for as many (hysteresis and persistence), so
//! a reading that hovers at its level raises one event, not one per block.

use crate::MonitorConfig;
use crate::bands::{Block, Direction};

/// What happened.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum EventKind {
    /// Oil whirl onset: a subsynchronous component has exceeded
    /// [`MonitorConfig::whirl_threshold`]. The event's time and speed are where its
    /// amplitude crossed the threshold (interpolated between the last block below and the
    /// first above); ratio, frequency and direction are the first block's above.
    WhirlOnset {
        /// Whirl frequency over running speed, dimensionless.
        ratio: f32,
        /// Whirl frequency, Hz.
        frequency: f32,
        /// Radius of the whirl component in the first block above the threshold, m.
        amplitude: f32,
        /// Forward (oil whirl) or backward.
        direction: Direction,
    },
    /// The subsynchronous component fell back below `hysteresis` × the threshold.
    WhirlCleared {
        /// Its radius in the block that cleared it, m.
        amplitude: f32,
    },
    /// Oil whip lock-in: during a whirl the whirl frequency stopped following the speed
    /// (its change over a speed change of [`LOCK_SPAN`] is below
    /// [`MonitorConfig::lock_slope`] of the speed's): the whirl has locked onto a natural
    /// frequency of the rotor.
    WhipLockIn {
        /// Whirl frequency at the lock-in, Hz.
        frequency: f32,
        /// Whirl frequency over running speed there, dimensionless.
        ratio: f32,
        /// Measured `Δf_whirl / Δf_rot` over the span, dimensionless.
        slope: f32,
    },
    /// The 1x orbit's semi-major axis exceeded [`MonitorConfig::sync_alarm`].
    SynchronousAlarm {
        /// Semi-major axis of the 1x orbit, m.
        amplitude: f32,
    },
    /// The 1x orbit fell back below `hysteresis` × the alarm level.
    SynchronousCleared {
        /// Semi-major axis of the 1x orbit, m.
        amplitude: f32,
    },
    /// The static position moved more than [`MonitorConfig::drift_limit`] from its
    /// baseline (the first analysed block's, or [`crate::Monitor::set_baseline`]).
    PositionDrift {
        /// Distance from the baseline, m.
        drift: f32,
        /// Static position `(x, y)`, m.
        position: [f32; 2],
    },
    /// The static position came back within `hysteresis` × the drift limit.
    PositionRestored {
        /// Distance from the baseline, m.
        drift: f32,
    },
}

impl EventKind {
    /// A short name (the CLI's `kind`).
    pub fn name(&self) -> &'static str {
        match self {
            Self::WhirlOnset { .. } => "whirl_onset",
            Self::WhirlCleared { .. } => "whirl_cleared",
            Self::WhipLockIn { .. } => "whip_lock_in",
            Self::SynchronousAlarm { .. } => "sync_alarm",
            Self::SynchronousCleared { .. } => "sync_cleared",
            Self::PositionDrift { .. } => "position_drift",
            Self::PositionRestored { .. } => "position_restored",
        }
    }

    /// The event's main figure (the CLI's `value`): the whirl ratio of an onset (-), the
    /// whip frequency of a lock-in (Hz), the amplitude of the others (m) or the drift (m).
    pub fn value(&self) -> f32 {
        match *self {
            Self::WhirlOnset { ratio, .. } => ratio,
            Self::WhirlCleared { amplitude } => amplitude,
            Self::WhipLockIn { frequency, .. } => frequency,
            Self::SynchronousAlarm { amplitude } | Self::SynchronousCleared { amplitude } => {
                amplitude
            }
            Self::PositionDrift { drift, .. } | Self::PositionRestored { drift } => drift,
        }
    }
}

/// One event.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Event {
    /// Time, s (from the first sample).
    pub time: f64,
    /// Speed, rev/min.
    pub speed_rpm: f32,
    /// What happened.
    pub kind: EventKind,
}

/// Relative speed change over which the whip detector compares the whirl frequency's change
/// with the speed's: 5 %, two or three blocks of a fast run-up, far above the frequency's
/// resolution (a twentieth of a bin, 0.0025x).
pub const LOCK_SPAN: f32 = 0.05;

/// A level with hysteresis and persistence.
#[derive(Clone, Copy, Debug, Default)]
struct Latch {
    active: bool,
    count: u8,
}

impl Latch {
    /// Feeds one reading; `Some(true)` when the latch raises, `Some(false)` when it clears.
    fn feed(&mut self, value: f32, level: f32, hysteresis: f32, persistence: u8) -> Option<bool> {
        let beyond = if self.active {
            !(value < hysteresis * level)
        } else {
            value > level
        };
        if beyond == self.active {
            self.count = 0;
            return None;
        }
        self.count = self.count.saturating_add(1);
        if self.count >= persistence {
            self.active = !self.active;
            self.count = 0;
            Some(self.active)
        } else {
            None
        }
    }
}

/// The event logic's state.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Detector {
    whirl: Latch,
    sync: Latch,
    drift: Latch,
    /// The last valid block's subsynchronous radius, time and speed (for the onset's crossing).
    prev_sub: Option<(f32, f64, f32)>,
    /// Crossing time, speed and the first block's figures of a whirl being confirmed.
    pending: Option<(f64, f32, Block)>,
    /// Reference (running speed Hz, whirl Hz) of the whip detector.
    lock_ref: Option<(f32, f32)>,
    locked: bool,
    lock_count: u8,
    pub(crate) baseline: Option<[f32; 2]>,
}

impl Detector {
    /// The events of one block, in order, through `emit`.
    pub(crate) fn feed(&mut self, cfg: &MonitorConfig, b: &Block, mut emit: impl FnMut(Event)) {
        if !b.valid {
            return;
        }
        let (h, n) = (cfg.hysteresis, cfg.persistence);
        let amp = b.sub.amplitude;
        // Oil whirl.
        if !self.whirl.active && self.whirl.count == 0 && amp > cfg.whirl_threshold {
            // First block above: where the amplitude crossed the threshold.
            let (t, s) = match self.prev_sub {
                Some((a0, t0, s0)) if a0 < cfg.whirl_threshold && amp > a0 => {
                    let q = (cfg.whirl_threshold - a0) / (amp - a0);
                    (t0 + (b.time - t0) * q as f64, s0 + (b.speed_rpm - s0) * q)
                }
                _ => (b.time, b.speed_rpm),
            };
            self.pending = Some((t, s, *b));
        }
        match self.whirl.feed(amp, cfg.whirl_threshold, h, n) {
            Some(true) => {
                if let Some((time, speed_rpm, first)) = self.pending.take() {
                    emit(Event {
                        time,
                        speed_rpm,
                        kind: EventKind::WhirlOnset {
                            ratio: first.sub.ratio,
                            frequency: first.sub.frequency,
                            amplitude: first.sub.amplitude,
                            direction: first.sub.direction,
                        },
                    });
                }
                self.lock_ref = Some((b.speed_rpm / 60.0, b.sub.frequency));
                self.locked = false;
                self.lock_count = 0;
            }
            Some(false) => {
                emit(Event {
                    time: b.time,
                    speed_rpm: b.speed_rpm,
                    kind: EventKind::WhirlCleared { amplitude: amp },
                });
                self.lock_ref = None;
            }
            None => {
                if !self.whirl.active && self.whirl.count == 0 {
                    self.pending = None;
                }
            }
        }
        self.prev_sub = Some((amp, b.time, b.speed_rpm));
        // Whip lock-in while whirling.
        if let (true, false, Some((f0, w0))) = (self.whirl.active, self.locked, self.lock_ref) {
            let f = b.speed_rpm / 60.0;
            let df = f - f0;
            if df.abs() > LOCK_SPAN * f0 {
                let slope = (b.sub.frequency - w0) / df;
                if slope < cfg.lock_slope {
                    self.lock_count = self.lock_count.saturating_add(1);
                    if self.lock_count >= n {
                        self.locked = true;
                        emit(Event {
                            time: b.time,
                            speed_rpm: b.speed_rpm,
                            kind: EventKind::WhipLockIn {
                                frequency: b.sub.frequency,
                                ratio: b.sub.ratio,
                                slope,
                            },
                        });
                    }
                } else {
                    self.lock_count = 0;
                }
                self.lock_ref = Some((f, b.sub.frequency));
            }
        }
        // 1x amplitude.
        let sync = b.sync_amplitude();
        match self.sync.feed(sync, cfg.sync_alarm, h, n) {
            Some(true) => emit(Event {
                time: b.time,
                speed_rpm: b.speed_rpm,
                kind: EventKind::SynchronousAlarm { amplitude: sync },
            }),
            Some(false) => emit(Event {
                time: b.time,
                speed_rpm: b.speed_rpm,
                kind: EventKind::SynchronousCleared { amplitude: sync },
            }),
            None => {}
        }
        // Static position.
        let base = *self.baseline.get_or_insert(b.static_position);
        let dx = b.static_position[0] - base[0];
        let dy = b.static_position[1] - base[1];
        let drift = libm::sqrtf(dx * dx + dy * dy);
        match self.drift.feed(drift, cfg.drift_limit, h, n) {
            Some(true) => emit(Event {
                time: b.time,
                speed_rpm: b.speed_rpm,
                kind: EventKind::PositionDrift {
                    drift,
                    position: b.static_position,
                },
            }),
            Some(false) => emit(Event {
                time: b.time,
                speed_rpm: b.speed_rpm,
                kind: EventKind::PositionRestored { drift },
            }),
            None => {}
        }
    }
}
