//! Static equilibrium of one film's journal under an external force, with the film's contact:
//! the host's Newton-equilibrium helper (position steps limited to [`EQUILIBRIUM_MAX_STEP`]
//! clearances).

use super::{Contact, FilmBearing, FilmLoad, FilmMotion, Linearise};
use crate::SimError;

/// One film at static equilibrium (with its contact).
#[derive(Clone, Copy, Debug, Default)]
pub struct FilmEquilibrium {
    /// Journal position relative to the bore, m.
    pub position: [f64; 2],
    /// Film solution there.
    pub load: FilmLoad,
    /// Contact force on the journal, N.
    pub contact: [f64; 2],
}

/// Newton iterations of one film equilibrium.
const EQUILIBRIUM_ITERATIONS: usize = 80;
/// Converged when the Newton step is below this fraction of the clearance.
const EQUILIBRIUM_STEP_TOL: f64 = 1e-10;
/// A Newton step beyond this many clearances comes from a stiffness at round-off, not from
/// the film: a squeeze film at rest carries nothing (forces ~1e-14 N, steps of 1e15
/// clearances), and the contact alone must carry the net force. (Taken as a film stiffness,
/// its round-off sent the capped steps on a random walk that reached the contact in 64 of
/// the 80 iterations for a pinned semi-floating ring's outer film, and missed it in 80 after
/// a change of the film solve at its tolerance.)
const NO_STIFFNESS_STEP: f64 = 1e6;
/// Out of contact, a Newton step beyond this many clearances says the film cannot carry the
/// force within its clearance: the contact must, so the step goes where it does (as with no
/// stiffness). (A pinned ring's squeeze film at rest, its contact onset moved by a thermal
/// clearance change, stepped just out of contact, and its film's small stiffness sent it
/// 0.2 clearances away per step; it did not come back in 80.)
const OUT_OF_CLEARANCE_STEP: f64 = 1.0;
/// Largest Newton step of a static equilibrium, fraction of the clearance: every host
/// equilibrium (one film here, the whole run-up model in [`crate::runup`]) limits its steps
/// so (the kernel's own [`whirl_kernel::Journal::equilibrium`] likewise).
pub const EQUILIBRIUM_MAX_STEP: f64 = 0.2;

/// The factor that limits a Newton step whose largest component is `step` clearances to
/// [`EQUILIBRIUM_MAX_STEP`] (1 for a step within the limit).
pub fn cap_step(step: f64) -> f64 {
    if step > EQUILIBRIUM_MAX_STEP {
        EQUILIBRIUM_MAX_STEP / step
    } else {
        1.0
    }
}

/// A start for [`film_equilibrium`]: 0.3 of the clearance `c` (m) along the force `f`.
pub fn start_along(c: f64, f: [f64; 2]) -> [f64; 2] {
    let fr = (f[0] * f[0] + f[1] * f[1]).sqrt().max(1e-300);
    [0.3 * c * f[0] / fr, 0.3 * c * f[1] / fr]
}

/// Static equilibrium of the journal of `film` (with the contact law) under the external
/// force `external` (N, on the journal) at spins `omega`, `omega_bushing` (rad/s): Newton on
/// the position with the film's and the contact's stiffness, steps limited to a fifth of the
/// clearance and halved while a trial position closes the film. `tilt` is the journal's
/// (fixed) slope (g_X, g_Y).
#[allow(clippy::too_many_arguments)]
pub fn film_equilibrium(
    film: &mut dyn FilmBearing,
    contact: &Contact,
    clearance: f64,
    external: [f64; 2],
    omega: f64,
    omega_bushing: f64,
    tilt: [f64; 2],
    start: [f64; 2],
) -> Result<FilmEquilibrium, SimError> {
    let motion = |e: [f64; 2]| FilmMotion {
        pose: [e[0], e[1], tilt[0], tilt[1]],
        rate: [0.0; 4],
        omega,
        omega_bushing,
    };
    let mut e = start;
    let mut load = film.evaluate(&motion(e), None, Linearise::Translation)?;
    for _ in 0..EQUILIBRIUM_ITERATIONS {
        let c = contact.load(e, [0.0; 2], load.h_min);
        let r = [
            load.force[0] + c.force[0] + external[0],
            load.force[1] + c.force[1] + external[1],
        ];
        // K de = r with K = K_film + K_contact (K = −∂F/∂e).
        let k = [
            [
                load.stiffness[0][0] + c.stiffness[0][0],
                load.stiffness[0][1] + c.stiffness[0][1],
            ],
            [
                load.stiffness[1][0] + c.stiffness[1][0],
                load.stiffness[1][1] + c.stiffness[1][1],
            ],
        ];
        let det = k[0][0] * k[1][1] - k[0][1] * k[1][0];
        let newton = [
            (k[1][1] * r[0] - k[0][1] * r[1]) / det,
            (k[0][0] * r[1] - k[1][0] * r[0]) / det,
        ];
        let reach = (newton[0] * newton[0] + newton[1] * newton[1]).sqrt();
        let touching = c.force[0] != 0.0 || c.force[1] != 0.0;
        let stiff = det.abs() > 0.0
            && det.is_finite()
            && reach <= NO_STIFFNESS_STEP * clearance
            && (touching || reach <= OUT_OF_CLEARANCE_STEP * clearance);
        let mut de = if stiff {
            newton
        } else {
            // No stiffness (a squeeze film at rest, out of contact): go to where the contact
            // alone carries the net force, `k δ^{3/2} = |r|` along r, with the film's own
            // smallest gap (the one the contact law sees: on the grid's nodes, not the
            // bore's): the clearance along e is `h_min + |e|`. (The nominal clearance put
            // the ring of a pinned semi-floating ring 0.2 µm short of its contact onset on
            // a 32-cell grid, where no contact held it.)
            let fr = (r[0] * r[0] + r[1] * r[1]).sqrt();
            if fr == 0.0 {
                film.accept()?;
                return Ok(FilmEquilibrium {
                    position: e,
                    load,
                    contact: [0.0; 2],
                });
            }
            let reach = load.h_min + (e[0] * e[0] + e[1] * e[1]).sqrt();
            let target = reach - contact.onset_film + (fr / contact.stiffness).powf(2.0 / 3.0);
            let dir = [r[0] / fr, r[1] / fr];
            [target * dir[0] - e[0], target * dir[1] - e[1]]
        };
        let step = (de[0] * de[0] + de[1] * de[1]).sqrt() / clearance;
        let s = cap_step(step);
        de = [de[0] * s, de[1] * s];
        let mut trial_ok = None;
        for _ in 0..30 {
            let t = [e[0] + de[0], e[1] + de[1]];
            match film.evaluate(&motion(t), None, Linearise::Translation) {
                Ok(l) => {
                    trial_ok = Some((t, l));
                    break;
                }
                Err(SimError::Film { .. }) => {
                    film.reject();
                    de = [de[0] * 0.5, de[1] * 0.5];
                }
                Err(other) => return Err(other),
            }
        }
        let Some((t, l)) = trial_ok else {
            return Err(SimError::Numerics(
                "film equilibrium: no admissible Newton step (film closes)".into(),
            ));
        };
        e = t;
        load = l;
        if step < EQUILIBRIUM_STEP_TOL {
            let c = contact.load(e, [0.0; 2], load.h_min);
            film.accept()?;
            return Ok(FilmEquilibrium {
                position: e,
                load,
                contact: c.force,
            });
        }
    }
    Err(SimError::Numerics(format!(
        "film equilibrium under {external:?} N did not converge in {EQUILIBRIUM_ITERATIONS} Newton steps"
    )))
}
