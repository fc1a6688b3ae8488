// The condition monitor on a probe recording: what the firmware runs and the build script
// reproduces on the host (the same `whirl_monitor` code in f32).
//
// This file is compiled twice, like `cases.rs`: into the firmware library (`mod recording`)
// and into `build.rs` (`include!`), which generates the recording, runs the monitor over it
// and writes the events and film estimates the firmware must reproduce. It may therefore use
// only `core`, `whirl_kernel` and `whirl_monitor`, with absolute paths, and no inner
// attributes or inner doc comments.
//
// The recording is a probe pair at a journal bearing (displacement of the journal in its
// bore, two probes 90° apart) and the tacho speed, as a 16-bit ADC stream delivers them:
// x and y as signed counts of `METRES_PER_COUNT`, the speed in rev/min, little-endian,
// `SAMPLE_BYTES` per sample at `RATE`.

use whirl_kernel::{Boundary, Edges, Fluid, Grid, Journal, PlainBore, TwoPhase, Viscosity};
use whirl_monitor::{FilmEstimate, FilmModel, ModelError, ModelInput, Monitor, MonitorConfig, Sample};

/// Sample rate of the recording, Hz.
pub const RATE: f32 = 2000.0;
/// Displacement per count of the recording's probes, m (10 nm: ±328 µm full scale).
pub const METRES_PER_COUNT: f32 = 1.0e-8;
/// Bytes per sample: x (i16 counts), y (i16 counts), speed (u16 rev/min).
pub const SAMPLE_BYTES: usize = 6;

/// The sample in `b` (one `SAMPLE_BYTES` record).
pub fn decode(b: &[u8; SAMPLE_BYTES]) -> Sample {
    let x = i16::from_le_bytes([b[0], b[1]]);
    let y = i16::from_le_bytes([b[2], b[3]]);
    let rpm = u16::from_le_bytes([b[4], b[5]]);
    Sample {
        x: f32::from(x) * METRES_PER_COUNT,
        y: f32::from(y) * METRES_PER_COUNT,
        speed_rpm: f32::from(rpm),
    }
}

/// The monitor's settings for the recording: whirl onset at a 4 µm whirl radius (a tenth of
/// the bearing's clearance), the 1x alarm at 25 µm, the drift alarm at 8 µm.
pub fn config() -> MonitorConfig {
    MonitorConfig {
        sync_alarm: 25.0e-6,
        drift_limit: 8.0e-6,
        ..MonitorConfig::new(RATE, 4.0e-6)
    }
}

/// Grid of the monitor's film model (24 cells around, 6 nodes across).
pub const MODEL_NX: usize = 24;
/// Axial nodes of the monitor's film model.
pub const MODEL_NY: usize = 6;

/// The monitored bearing: the Jeffcott example's plain journal bearing (R 12.5 mm,
/// B 12.5 mm, c 40 µm, 15 mPa s, flooded edges, two-phase oil), at the model grid in f32.
pub fn bearing() -> Result<Journal<f32, TwoPhase<f32>, MODEL_NX, MODEL_NY>, whirl_kernel::ParamError> {
    Journal::new(
        Grid::new(0.0125, 0.0125)?,
        &PlainBore::new(40.0e-6)?,
        TwoPhase::new(1.0e5, 293.15, 0.01, 0.085)?,
        Fluid {
            density: 850.0,
            specific_heat: 2000.0,
            conductivity: 0.13,
            viscosity: Viscosity::Constant(0.015),
        },
        Boundary {
            ambient_pressure: 1.0e5,
            supply_pressure: 1.0e5,
            edges: Edges::Ambient,
        },
    )
}

/// Film temperature of the model updates, K.
pub const MODEL_TEMPERATURE: f32 = 323.15;

/// One event as compared between host and target: kind, time (s), speed (rev/min), value.
pub type EventRecord = (&'static str, f64, f32, f32);

/// Runs the monitor over every sample of `recording`, calling `event` for each event and
/// `block` for each block; returns the monitor (its last block feeds the model).
pub fn run(
    monitor: &mut Monitor,
    recording: &[u8],
    mut event: impl FnMut(EventRecord),
    mut block: impl FnMut(usize),
) {
    for (k, chunk) in recording.chunks_exact(SAMPLE_BYTES).enumerate() {
        let mut b = [0u8; SAMPLE_BYTES];
        b.copy_from_slice(chunk);
        if monitor.push(&decode(&b)).is_some() {
            block(k);
        }
        while let Some(e) = monitor.pop_event() {
            event((e.kind.name(), e.time, e.speed_rpm, e.kind.value()));
        }
    }
}

/// The film estimate outputs compared between host and target.
pub fn estimate_values(e: &FilmEstimate) -> [f32; 8] {
    let (ratio, margin) = match e.stability {
        Some(s) => (s.whirl_ratio, s.margin),
        None => (0.0, 0.0),
    };
    [
        e.load[0],
        e.load[1],
        e.min_film,
        e.power_loss,
        e.stiffness[0][1],
        e.damping[0][0],
        ratio,
        margin,
    ]
}

/// Names and units of [`estimate_values`].
pub const ESTIMATE_OUTPUTS: [&str; 8] = [
    "load_x (N)",
    "load_y (N)",
    "h_min (m)",
    "P_loss (W)",
    "K_xy (N/m)",
    "C_xx (N s/m)",
    "whirl ratio",
    "margin",
];

/// The model update at the recording's last static position and speed (cold), then again
/// after the journal moved by 1 % of the clearance (warm).
pub fn model_updates(
    model: &mut FilmModel<MODEL_NX, MODEL_NY>,
    film: &Journal<f32, TwoPhase<f32>, MODEL_NX, MODEL_NY>,
    position: [f32; 2],
    speed_rpm: f32,
    mut measure: impl FnMut(&mut dyn FnMut() -> Result<FilmEstimate, ModelError>) -> Result<FilmEstimate, ModelError>,
) -> [Result<FilmEstimate, ModelError>; 2] {
    model.reset();
    let cold = ModelInput {
        position,
        speed_rpm,
        temperature: MODEL_TEMPERATURE,
    };
    let warm = ModelInput {
        position: [position[0] + 0.4e-6, position[1] - 0.4e-6],
        ..cold
    };
    let a = measure(&mut || model.update(film, &cold));
    let b = measure(&mut || model.update(film, &warm));
    [a, b]
}
