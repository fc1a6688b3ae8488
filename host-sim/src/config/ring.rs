//! `[ring]` (in `whirl bearing`) and `[film.ring]` (in a run-up): the floating ring between
//! the journal film and the housing. SI units. See `docs/floating-ring.md`.

use super::check::{finite, non_negative, positive};
use super::{GeometryConfig, GridConfig};
use crate::SimError;
use serde::Deserialize;

/// Whether the ring spins.
#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum RingKind {
    /// Held against rotation (anti-rotation pin): the seed's bearing. Its outer film only
    /// squeezes.
    #[default]
    SemiFloating,
    /// Free to spin: its speed follows from the torques of both films.
    FullFloating,
}

/// A floating ring: the inner film is the journal film of the enclosing table
/// (`[geometry]`, `[cavitation]`, `[grid]`); this table adds the ring body, the outer film
/// and the channels through the ring wall.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RingConfig {
    /// `"semi-floating"` (default) or `"full-floating"`.
    #[serde(default)]
    pub kind: RingKind,
    /// Ring mass m_r, kg.
    pub mass: f64,
    /// Polar moment of inertia of the ring about its axis, kg·m² (full-floating rings in a
    /// run-up).
    pub polar_inertia: Option<f64>,
    /// Outer film (ring-housing squeeze film): `radius` is the ring's outer radius r_a,
    /// `width` the outer land width, `clearance` the radial clearance c_a; usually with a
    /// `[…outer.circumferential_groove]` fed at the supply pressure.
    pub outer: GeometryConfig,
    /// Grid of the outer film (default: the inner film's).
    pub outer_grid: Option<GridConfig>,
    /// Connecting channels from the outer groove to the inner film.
    #[serde(default)]
    pub channel: Vec<ChannelConfig>,
    /// Contact of the ring with the housing and of the journal with the ring.
    #[serde(default)]
    pub contact: ContactConfig,
}

/// `[[ring.channel]]`: a radial hole through the ring wall.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ChannelConfig {
    /// Angle of the mouth, degrees from +X towards +Y.
    pub angle_deg: f64,
    /// Channel radius r_b, m.
    pub radius: f64,
    /// Channel length L, m (default: the ring wall, r_a − (R + c) of the inner film).
    pub length: Option<f64>,
    /// Axial position of the mouth from mid-width, m (default 0).
    #[serde(default)]
    pub axial_position: f64,
}

/// `[ring.contact]`: a smooth penalty contact (Hunt-Crossley form) that acts where a film's
/// minimum thickness falls below `onset_film`:
/// `F = k δ^{3/2} (1 + α δ̇)` (clamped at zero) along the line of centres, with the
/// interference `δ = onset_film − h_min`. It is C¹ in δ (no force jump at the onset), which
/// keeps the implicit integrator's steps from collapsing when a ring settles on the housing.
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactConfig {
    /// Film thickness where the asperities start to touch, m (default 2 µm: about three
    /// composite roughnesses of ground surfaces, Ra 0.4 µm each).
    #[serde(default = "default_onset")]
    pub onset_film: f64,
    /// Penalty stiffness k, N/m^1.5 (default 1e12: 100 N compress the contact by 0.2 µm,
    /// a tenth of the onset film, so the film never closes under the loads of these rings).
    #[serde(default = "default_stiffness")]
    pub stiffness: f64,
    /// Hunt-Crossley damping α, s/m (default 1e3: a loss of energy of a few percent in an
    /// impact at 1 mm/s... 10 mm/s, the ring's approach speeds).
    #[serde(default = "default_contact_damping")]
    pub damping: f64,
}

fn default_onset() -> f64 {
    2e-6
}
fn default_stiffness() -> f64 {
    1e12
}
fn default_contact_damping() -> f64 {
    1e3
}

impl Default for ContactConfig {
    fn default() -> Self {
        Self {
            onset_film: default_onset(),
            stiffness: default_stiffness(),
            damping: default_contact_damping(),
        }
    }
}

impl RingConfig {
    /// Checks the ring against its inner film `inner`; `prefix` is the key path of the
    /// table (`"ring."` or `"film[0].ring."`).
    pub fn validate(&self, prefix: &str, inner: &GeometryConfig) -> Result<(), SimError> {
        let k = |name: &str| format!("{prefix}{name}");
        positive(&k("mass"), self.mass, "kg")?;
        if let Some(j) = self.polar_inertia {
            positive(&k("polar_inertia"), j, "kg m^2")?;
        }
        self.outer.validate_table(&k("outer."))?;
        let bore = inner.radius + inner.clearance;
        if self.outer.radius <= bore {
            return Err(SimError::config(
                k("outer.radius"),
                format!(
                    "the ring's outer radius must exceed its bore radius R + c = {bore:e} m (m)"
                ),
            ));
        }
        if self.outer.multilobe.is_some() {
            return Err(SimError::config(
                k("outer.multilobe"),
                "the outer film of a floating ring is a plain squeeze-film land",
            ));
        }
        if self.channel.len() > whirl_kernel::MAX_CHANNELS {
            return Err(SimError::config(
                k("channel"),
                format!("at most {} channels", whirl_kernel::MAX_CHANNELS),
            ));
        }
        for (n, c) in self.channel.iter().enumerate() {
            let key = |f: &str| format!("{prefix}channel[{n}].{f}");
            finite(&key("angle_deg"), c.angle_deg, "degrees")?;
            positive(&key("radius"), c.radius, "m")?;
            if let Some(l) = c.length {
                positive(&key("length"), l, "m")?;
            }
            if !c.axial_position.is_finite() || c.axial_position.abs() >= inner.width / 2.0 {
                return Err(SimError::config(
                    key("axial_position"),
                    "must lie inside the inner film, |y| < width/2 (m)",
                ));
            }
        }
        let c = &self.contact;
        positive(&k("contact.onset_film"), c.onset_film, "m")?;
        positive(&k("contact.stiffness"), c.stiffness, "N/m^1.5")?;
        non_negative(&k("contact.damping"), c.damping, "s/m")?;
        let c_min = inner.min_clearance().min(self.outer.clearance);
        if c.onset_film >= 0.5 * c_min {
            return Err(SimError::config(
                k("contact.onset_film"),
                format!("must be well below the clearances (< {:e} m)", 0.5 * c_min),
            ));
        }
        Ok(())
    }

    /// The kernel channels of the inner film of radius `inner.radius`.
    pub fn kernel_channels(&self, inner: &GeometryConfig) -> Vec<whirl_kernel::Channel<f64>> {
        let wall = self.outer.radius - (inner.radius + inner.clearance);
        self.channel
            .iter()
            .map(|c| whirl_kernel::Channel {
                angle: c.angle_deg.to_radians(),
                axial_position: c.axial_position,
                radius: c.radius,
                length: c.length.unwrap_or(wall),
            })
            .collect()
    }
}
