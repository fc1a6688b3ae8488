#![cfg_attr(not(test), no_std)]
#![doc = include_str!("../README.md")]
#![warn(clippy::std_instead_of_core, clippy::alloc_instead_of_core)]
// `!(x > y)` is deliberate: it is also true for NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod bands;
pub mod events;
pub mod model;

pub use bands::{
    BINS, BLOCK_REVOLUTIONS, BandTracker, Block, Complex, Direction, SUB_FIRST, SUB_LAST, SYNC,
    Subsynchronous,
};
pub use events::{Event, EventKind, LOCK_SPAN};
pub use model::{FilmEstimate, FilmModel, GRAVITY, ModelError, ModelInput, Stability};
pub use whirl_kernel::ParamError;

use events::Detector;

/// Capacity of the event queue: events beyond it push out the oldest
/// ([`Monitor::dropped_events`] counts them). Sixteen cover a whole run-up (onset, lock-in,
/// an alarm and a drift, each raised and cleared) between two reads.
pub const EVENT_QUEUE: usize = 16;

/// Largest probe displacement a sample may carry, m: no probe of a journal bearing reads a
/// metre, so a larger value is a glitch or a unit error, and is skipped like a non-finite
/// one ([`Monitor::push`]). (Without the bound a finite glitch of 4e19 m overflowed the
/// block's f32 sums to an infinite 1x amplitude.)
pub const MAX_DISPLACEMENT: f32 = 1.0;

/// One sample of a probe pair, taken at the monitor's fixed sample rate.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Sample {
    /// Displacement along the x probe, m (the probe's gap change, zero at the bore centre
    /// for the model-based part; any zero for the bands).
    pub x: f32,
    /// Displacement along the y probe, m (90° from x in the direction of rotation).
    pub y: f32,
    /// Shaft speed, rev/min (≥ 0), from the keyphasor or a tacho, at this sample.
    pub speed_rpm: f32,
}

/// Settings of a [`Monitor`]. Levels are in metres of the probes' displacement.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct MonitorConfig {
    /// Sample rate, Hz (must exceed 4x the highest speed: [`bands::MIN_SAMPLES_PER_REVOLUTION`]).
    pub sample_rate: f32,
    /// Whirl onset level on the subsynchronous component's radius, m.
    pub whirl_threshold: f32,
    /// Alarm level on the 1x orbit's semi-major axis, m.
    pub sync_alarm: f32,
    /// Alarm level on the static position's distance from its baseline, m.
    pub drift_limit: f32,
    /// An active alarm clears below this share of its level, dimensionless, in (0, 1].
    pub hysteresis: f32,
    /// Blocks in a row beyond (or back within) a level before an event, ≥ 1.
    pub persistence: u8,
    /// Whip lock-in: the whirl frequency's change over the speed's, dimensionless, below which
    /// the whirl counts as locked (an oil whirl follows the speed at its ratio, ~0.45; a whip
    /// stays on the rotor's natural frequency, ~0).
    pub lock_slope: f32,
}

impl MonitorConfig {
    /// Defaults for a sample rate (Hz) and a whirl threshold (m): the 1x alarm and the drift
    /// limit at twice the whirl threshold, hysteresis 0.7, persistence 2 blocks, lock slope
    /// 0.2.
    pub fn new(sample_rate: f32, whirl_threshold: f32) -> Self {
        Self {
            sample_rate,
            whirl_threshold,
            sync_alarm: 2.0 * whirl_threshold,
            drift_limit: 2.0 * whirl_threshold,
            hysteresis: 0.7,
            persistence: 2,
            lock_slope: 0.2,
        }
    }

    /// Checks the settings; the error names the field and its unit.
    pub fn validate(&self) -> Result<(), ParamError> {
        for (v, what) in [
            (self.sample_rate, "sample rate (Hz)"),
            (self.whirl_threshold, "whirl threshold (m)"),
            (self.sync_alarm, "1x alarm level (m)"),
            (self.drift_limit, "drift limit (m)"),
            (self.hysteresis, "hysteresis (-)"),
        ] {
            if !v.is_finite() {
                return Err(ParamError::NonFinite(what));
            }
            if !(v > 0.0) {
                return Err(ParamError::NonPositive(what));
            }
        }
        // The sample period too: a subnormal rate (1e-45 Hz) has an infinite period, and
        // every block time came out NaN.
        if !(1.0 / self.sample_rate).is_finite() {
            return Err(ParamError::OutOfRange(
                "sample rate (Hz), its period must be finite",
            ));
        }
        if self.hysteresis > 1.0 {
            return Err(ParamError::OutOfRange("hysteresis (-), in (0, 1]"));
        }
        if self.persistence == 0 {
            return Err(ParamError::NonPositive("persistence (blocks)"));
        }
        if !(self.lock_slope > 0.0 && self.lock_slope < 1.0) {
            return Err(ParamError::OutOfRange("whip lock slope (-), in (0, 1)"));
        }
        Ok(())
    }
}

/// The per-sample monitor of one probe pair: band tracking, events and their queue.
pub struct Monitor {
    config: MonitorConfig,
    bands: BandTracker,
    detector: Detector,
    events: heapless::Deque<Event, EVENT_QUEUE>,
    dropped: u32,
    rejected: u32,
    last: Option<Block>,
}

impl Monitor {
    /// A monitor with validated settings.
    pub fn new(config: MonitorConfig) -> Result<Self, ParamError> {
        config.validate()?;
        Ok(Self {
            config,
            bands: BandTracker::new(1.0 / config.sample_rate),
            detector: Detector::default(),
            events: heapless::Deque::new(),
            dropped: 0,
            rejected: 0,
            last: None,
        })
    }

    /// The settings.
    pub fn config(&self) -> &MonitorConfig {
        &self.config
    }

    /// Feeds one sample (bounded time: no loop depends on the data). Returns the block this
    /// sample completed, if any; its events are in the queue ([`Monitor::pop_event`]). A
    /// sample with a non-finite value, a displacement beyond ±[`MAX_DISPLACEMENT`] or a
    /// negative speed is skipped and counted ([`Monitor::rejected_samples`]); the angle then
    /// advances as if it had not been taken.
    pub fn push(&mut self, s: &Sample) -> Option<Block> {
        let within = |v: f32| v.abs() <= MAX_DISPLACEMENT;
        if !(within(s.x) && within(s.y) && s.speed_rpm.is_finite() && s.speed_rpm >= 0.0) {
            self.rejected = self.rejected.saturating_add(1);
            return None;
        }
        let omega = s.speed_rpm * (core::f32::consts::TAU / 60.0);
        let block = self.bands.push(s.x, s.y, omega)?;
        let Self {
            detector,
            events,
            dropped,
            config,
            ..
        } = self;
        detector.feed(config, &block, |e| {
            if let Err(e) = events.push_back(e) {
                let _ = events.pop_front();
                let _ = events.push_back(e);
                *dropped = dropped.saturating_add(1);
            }
        });
        if block.valid {
            self.last = Some(block);
        }
        Some(block)
    }

    /// The oldest event not yet read.
    pub fn pop_event(&mut self) -> Option<Event> {
        self.events.pop_front()
    }

    /// Events pushed out of the full queue so far.
    pub fn dropped_events(&self) -> u32 {
        self.dropped
    }

    /// Samples skipped as invalid so far.
    pub fn rejected_samples(&self) -> u32 {
        self.rejected
    }

    /// Samples accepted so far.
    pub fn samples(&self) -> u64 {
        self.bands.samples()
    }

    /// The last analysed block (its static position feeds [`FilmModel::update`]).
    pub fn last_block(&self) -> Option<&Block> {
        self.last.as_ref()
    }

    /// Sets the baseline of the static-position drift alarm, m (default: the first analysed
    /// block's static position). Errors (the baseline unchanged): a coordinate that is not
    /// finite or beyond ±[`MAX_DISPLACEMENT`] (a drift from it would overflow, and no
    /// block's position can be there).
    pub fn set_baseline(&mut self, position: [f32; 2]) -> Result<(), ParamError> {
        for v in position {
            if !v.is_finite() {
                return Err(ParamError::NonFinite("drift baseline (m)"));
            }
            if !(v.abs() <= MAX_DISPLACEMENT) {
                return Err(ParamError::OutOfRange("drift baseline (m, within +-1 m)"));
            }
        }
        self.detector.baseline = Some(position);
        Ok(())
    }
}

#[cfg(test)]
mod tests;
