//! The contact law of a film's two surfaces: a smooth penalty where the film's minimum
//! thickness falls below an onset film (a floating ring on the housing, the journal on the
//! ring). Its parameters are the case's `[ring.contact]` ([`ContactConfig`]).

use crate::config::ContactConfig;

/// The contact law of [`ContactConfig`], on the "journal" body of one film (the ring in the
/// outer film, the shaft in the inner film).
#[derive(Clone, Copy, Debug)]
pub struct Contact {
    /// Film thickness at the onset of contact, m.
    pub onset_film: f64,
    /// Penalty stiffness, N/m^1.5.
    pub stiffness: f64,
    /// Hunt-Crossley damping, s/m.
    pub damping: f64,
}

/// Contact force on the journal and its Jacobians.
#[derive(Clone, Copy, Debug, Default)]
pub struct ContactLoad {
    /// Force on the journal (F_X, F_Y), N (pushes it back towards the bore centre).
    pub force: [f64; 2],
    /// −∂F/∂e, N/m.
    pub stiffness: [[f64; 2]; 2],
    /// −∂F/∂ė, N·s/m.
    pub damping: [[f64; 2]; 2],
}

impl From<&ContactConfig> for Contact {
    fn from(c: &ContactConfig) -> Self {
        Self {
            onset_film: c.onset_film,
            stiffness: c.stiffness,
            damping: c.damping,
        }
    }
}

impl Contact {
    /// Contact at journal position `e` and velocity `v` (m, m/s) relative to the bore, for
    /// a film of minimum thickness `h_min` (m). The interference is `δ = onset − h_min`; the
    /// force acts along the line of centres `ê = e/|e|` (for a plain bore `∂h_min/∂e = −ê`
    /// exactly; for lobed bores it is the direction of closest approach to first order).
    pub fn load(&self, e: [f64; 2], v: [f64; 2], h_min: f64) -> ContactLoad {
        let d = self.onset_film - h_min;
        let r = (e[0] * e[0] + e[1] * e[1]).sqrt();
        if d <= 0.0 || r == 0.0 {
            return ContactLoad::default();
        }
        let n = [e[0] / r, e[1] / r];
        let ddot = v[0] * n[0] + v[1] * n[1];
        let k = self.stiffness;
        let a = self.damping;
        let elastic = k * d.powf(1.5);
        let factor = (1.0 + a * ddot).max(0.0);
        let f = elastic * factor;
        // dF/dδ (radial), and the tangential rotation of the direction (F/r).
        let df_dd = 1.5 * k * d.sqrt() * factor;
        let mut stiffness = [[0.0; 2]; 2];
        let mut damping = [[0.0; 2]; 2];
        for i in 0..2 {
            for j in 0..2 {
                let nn = n[i] * n[j];
                let tt = if i == j { 1.0 } else { 0.0 } - nn;
                stiffness[i][j] = df_dd * nn + f / r * tt;
                if factor > 0.0 {
                    damping[i][j] = elastic * a * nn;
                }
            }
        }
        ContactLoad {
            force: [-f * n[0], -f * n[1]],
            stiffness,
            damping,
        }
    }
}
