//! The crate's one mapping of a `[cavitation]` table onto the kernel's models: the model is a
//! type parameter of every kernel film, so a caller hands over what it builds with the model
//! ([`WithCavitation`]) and gets it back built with the configured one.

use crate::SimError;
use crate::config::{CavitationConfig, CavitationModel};
use whirl_kernel::{Cavitation, ElrodAdams, HalfSommerfeld, SwiftStieber, TwoPhase};

/// What a caller builds with a cavitation model (a film of a given grid).
pub(crate) trait WithCavitation {
    /// What is built.
    type Output;
    /// Builds it with `model`.
    fn with<C: Cavitation<f64> + Send + Sync + Copy + 'static>(
        self,
        model: C,
    ) -> Result<Self::Output, SimError>;
}

/// Builds `w` with the model of `c`; `ambient_pressure` (Pa absolute) is the default
/// cavitation pressure of Swift-Stieber and JFO, `prefix` the key path of the table's parent
/// (error messages).
pub(crate) fn with_cavitation<W: WithCavitation>(
    c: &CavitationConfig,
    ambient_pressure: f64,
    prefix: &str,
    w: W,
) -> Result<W::Output, SimError> {
    let err = |e: whirl_kernel::ParamError| {
        SimError::config(format!("{prefix}cavitation"), e.to_string())
    };
    let p_cav = c.cavitation_pressure.unwrap_or(ambient_pressure);
    match c.model {
        CavitationModel::TwoPhase => w.with(
            TwoPhase::new(
                c.reference_pressure,
                c.reference_temperature,
                c.bubble_content,
                c.bunsen,
            )
            .map_err(err)?,
        ),
        CavitationModel::HalfSommerfeld => w.with(HalfSommerfeld),
        CavitationModel::SwiftStieber => w.with(SwiftStieber { p_cav }),
        CavitationModel::Jfo => w.with(ElrodAdams::new(p_cav).map_err(err)?),
    }
}
