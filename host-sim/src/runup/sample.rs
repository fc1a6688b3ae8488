//! What observers see of a run after every accepted step.

use super::Model;
use super::state::{Films, State};
use crate::units::rpm;

/// A state sample handed to observers after every accepted step.
#[derive(Clone, Debug)]
pub struct Sample {
    /// Time, s.
    pub time: f64,
    /// Speed, rev/min.
    pub speed_rpm: f64,
    /// Record node (x, y), m.
    pub record: [f64; 2],
    /// Record node velocity (ẋ, ẏ), m/s.
    pub record_rate: [f64; 2],
    /// Per film: journal (e_X, e_Y) m, ε, F_min, (F_X, F_Y) N.
    pub films: Vec<FilmSample>,
    /// Speed of each floating ring, rev/min (in the order of the films with rings).
    pub ring_speeds_rpm: Vec<f64>,
    /// Axial displacement of the rotor, m.
    pub axial: f64,
}

/// Per-film values of a [`Sample`].
#[derive(Clone, Copy, Debug)]
pub struct FilmSample {
    /// Journal position (e_X, e_Y), m.
    pub position: [f64; 2],
    /// Normalised eccentricity |e|/c with the film's hot clearance c (its smallest
    /// clearance as built plus the thermal change).
    pub eccentricity: f64,
    /// Film temperature (viscosity, gas solubility), K.
    pub temperature: f64,
    /// Temperatures of the film's journal and bore (shaft, ring, housing), K: at the last
    /// thermal update (isothermal: the film's temperature).
    pub solids: [f64; 2],
    /// Hot clearance: the smallest clearance as built plus the thermal change, m.
    pub clearance: f64,
    /// Minimum lubricant fraction over the whole film (edges included).
    pub fraction_min: f64,
    /// Minimum lubricant fraction over the interior (flux-balance) nodes.
    pub fraction_min_interior: f64,
    /// Film force on the journal, N.
    pub force: [f64; 2],
    /// Minimum film thickness, m.
    pub h_min: f64,
    /// Power dissipated in the film, W.
    pub power_loss: f64,
    /// Contact force on the journal, N (films of floating rings).
    pub contact_force: [f64; 2],
    /// Side leakage, m³/s.
    pub side_flow: f64,
    /// Flow from grooves held at supply pressure, m³/s.
    pub supply_flow: f64,
    /// Flow in through connecting channels, m³/s.
    pub channel_flow: f64,
    /// Rate of change of the film's lubricant volume, m³/s.
    pub storage_flow: f64,
}

impl Model {
    /// The state as a sample: the record node, every film's figures at its last evaluation,
    /// the rings' speeds.
    pub fn sample(&self, state: &State, films: &Films) -> Sample {
        let (z, v) = (&state.z, &state.v);
        Sample {
            time: state.t,
            speed_rpm: rpm(self.speed.speed(state.t)),
            record: [z[self.record_rows[0]], z[self.record_rows[1]]],
            record_rate: [v[self.record_rows[0]], v[self.record_rows[1]]],
            films: self
                .sites
                .iter()
                .enumerate()
                .map(|(i, s)| {
                    let m = self.motion(i, z, v, 0.0);
                    let (ex, ey) = (m.pose[0], m.pose[1]);
                    let last = &films.last[i];
                    let film = &films.films[i];
                    let temperature = film.temperature();
                    let clearance = s.clearance + film.clearance_change();
                    let solids = films
                        .thermal
                        .as_ref()
                        .map_or([temperature; 2], |t| t.solids[i]);
                    FilmSample {
                        position: [ex, ey],
                        eccentricity: (ex * ex + ey * ey).sqrt() / clearance,
                        temperature,
                        solids,
                        clearance,
                        fraction_min: last.fraction_min,
                        fraction_min_interior: last.fraction_min_interior,
                        force: [last.force[0], last.force[1]],
                        h_min: last.h_min,
                        power_loss: last.power_loss,
                        contact_force: films.last_contact[i],
                        side_flow: last.side_flow,
                        supply_flow: last.supply_flow,
                        channel_flow: last.channel_flow,
                        storage_flow: last.storage_flow,
                    }
                })
                .collect(),
            axial: z[self.red.axial_index()],
            ring_speeds_rpm: self
                .rings
                .iter()
                .map(|r| r.spin.map_or(0.0, |d| rpm(v[d])))
                .collect(),
        }
    }
}
