//! Nonlinear run-up: a rotor accelerating through its speed range on oil films solved at
//! every step (physics notes §7).
//!
//! # Model
//!
//! `M z̈ + (C + Ω G) ż + (K + Ω̇ K_a) z = f_unbalance(φ, Ω, Ω̇) + f_gravity + Σ f_film(z, ż)`
//! in Craig-Bampton coordinates `z` ([`crate::rotor::ReducedRotor`]) with the film and record nodes kept
//! physical, so a film's journal pose is read straight from `z`. Films are kernel journal
//! films between a rotor node and the fixed housing; the journal pose is
//! `(e_X, e_Y, g_X, g_Y) = (x, y, θ_y, −θ_x)` of the node (the rotor's slope convention), and
//! the film's generalised forces map back as `f_x = F_X`, `f_y = F_Y`, `f_θx = −∬y dF_Y`,
//! `f_θy = ∬y dF_X`.
//!
//! Floating rings ([`crate::ring`]) are bodies of their own: two translations `(x_r, y_r)`
//! appended to `z` (mass m_r, gravity), and for a full-floating ring a spin angle whose rate
//! is the ring speed (inertia J_r, driven by the films' torques). A film couples any two
//! bodies by their relative kinematics: the inner film's pose is shaft minus ring, the outer
//! film's the ring's; each film's force acts on its journal body and, reversed, on its bore
//! body. Films of a ring also carry the contact law of [`crate::film::Contact`].
//!
//! # Integration
//!
//! TR-BDF2 by default (`integration.method = "tr-bdf2"`; Bank et al. 1985): each step of
//! size h is a trapezoidal stage over γh (γ = 2 − √2) and a variable-step second-order
//! backward difference through t, t + γh, t + h, for the coordinates and rates and for the
//! films' lubricant contents ([`whirl_kernel::TimeScheme::TrBdf2`]) alike: second order,
//! L-stable, the films exactly conservative. Each stage solves for its end acceleration by
//! Newton with the iteration matrix `M + γh/2 (C + Ω G + C_f) + (γh/2)² (K + Ω̇ K_a + K_f)`
//! (the same for both stages with this γ), where `K_f`, `C_f` are the films' linearised
//! coefficients at the first stage's predictor (kernel sensitivity solves, refreshed every
//! step and when a correction contracts slowly). Local error `|C| h² |z̈₁ − z̈₀|` with the
//! scheme's error constant |C| = 0.0404, measured on the film and record nodes'
//! displacements and scaled by the smallest clearance: `err = max |e| / (atol c + rtol |x|)`.
//! Steps with `err > 1` are rejected; the next step is `h · clamp(0.8 err^(−1/3), 0.3, 1.5)`.
//!
//! `method = "trapezoidal"`: the trapezoidal rule (Newmark average acceleration, the method
//! of MATLAB's `ode23t` used by the seed), iteration matrix `M + h/2 (…) + h²/4 (…)`, local
//! error the difference of corrector and second-order Taylor predictor divided by 3
//! (Milne's device for this pair); the films' history then by `integration.history_scheme`
//! ([`whirl_kernel::TimeScheme`]): the split `F₋₁ ḣ + h ΔF/Δt` with the motion's own rate
//! (default there, first order), the content's second-order backward difference or backward
//! Euler.
//!
//! The films' lubricant history is advanced on accepted steps (and stages) only. Its local
//! error ([`whirl_kernel::Journal::storage_error`], RMS over a film's nodes against
//! `atol c + rtol V`) is counted, and enters `err` when `integration.storage_error_control`
//! is set.
//!
//! # Speed
//!
//! Linear ramp `Ω(t) = Ω₀ + (Ω₁ − Ω₀) t/T`; spin angle `φ = Ω₀ t + ½ Ω̇ t²` exactly.
//!
//! # Files
//!
//! | file | owns |
//! |---|---|
//! | `model.rs` | [`Model`]: the immutable model (reduced rotor, matrices, film sites and the bodies they couple, rings, speed profile, options) |
//! | `state.rs` | [`State`] (one plain value: t, z, ż, z̈, next step) and [`Films`] (the sites' films with their kernel states and histories) |
//! | `forces.rs` | the forces on the model at a state, the films solved in parallel |
//! | `statics.rs` | the static equilibrium at a constant speed (rings through [`crate::ring`]'s statics), the consistent initial acceleration |
//! | `integrator.rs` | [`Integrator`]: TR-BDF2 or the trapezoidal rule with adaptive steps |
//! | `linear.rs` | linear stability, threshold and unbalance response: functions of a model and an [`OperatingPoint`] |
//! | `speed.rs` | [`SpeedProfile`] |
//! | `sample.rs` | [`Sample`]: what observers see after each step |
//!
//! [`RunUp`] bundles a model, a state, its films and an integrator for the common loop.
//!
//! Layer: uses [`crate::config`], [`crate::film`], [`crate::ring`] and [`crate::rotor`];
//! used by the CLI.

mod checkpoint;
mod energy;
mod forces;
mod integrator;
pub mod linear;
mod model;
mod sample;
mod speed;
mod state;
mod statics;
mod thermal;

pub use crate::config::{
    AxialLoadConfig, FilmConfig, IntegrationConfig, OutputConfig, RunUpCase, SpeedConfig,
};
pub use integrator::{Integrator, RunStats};
pub use linear::{OperatingPoint, Stability, Threshold};
pub use model::Model;
pub use sample::{FilmSample, Sample};
pub use speed::SpeedProfile;
pub use state::{Films, SolveCounts, SolveKind, State};

use crate::SimError;
use crate::config::RotorConfig;
use crate::rotor::faer::c64;

/// A run-up in progress: its model, the state of the motion, the films and the integrator.
/// The caller owns the loop: `while run.time() < run.end_time() { run.step()?; }`.
pub struct RunUp {
    model: Model,
    state: State,
    films: Films,
    integrator: Integrator,
}

impl RunUp {
    /// Builds the model from a case and its rotor tables and starts at its static
    /// equilibrium at the start speed, with the acceleration consistent there.
    pub fn new(case: &RunUpCase, rotor_cfg: &RotorConfig) -> Result<Self, SimError> {
        let (model, films) = Model::new(case, rotor_cfg)?;
        let mut films = Films::new(films);
        let mut state = State::at_rest(model.n_dof(), model.max_step / 10.0);
        let omega = model.speed.speed(0.0);
        model
            .equilibrium_at(&mut state, &mut films, omega)
            .map_err(|e| match e {
                SimError::Film {
                    context,
                    source: source @ whirl_kernel::SolveError::GapClosed { .. },
                } => SimError::Film {
                    context: format!(
                        "{context}; at the start speed ({:.1} rev/min) the films do not carry \
                         the rotor: raise speed.min_rpm",
                        crate::units::rpm(omega)
                    ),
                    source,
                },
                e => e,
            })?;
        model.consistent_acceleration(&mut state, &mut films)?;
        model.thermal_start(&mut state, &mut films, omega)?;
        Ok(Self {
            model,
            state,
            films,
            integrator: Integrator::default(),
        })
    }

    /// The model.
    pub fn model(&self) -> &Model {
        &self.model
    }
    /// The state of the motion.
    pub fn state(&self) -> &State {
        &self.state
    }
    /// Current time, s.
    pub fn time(&self) -> f64 {
        self.state.t
    }
    /// End of the ramp, s.
    pub fn end_time(&self) -> f64 {
        self.model.speed.duration()
    }
    /// Counters.
    pub fn stats(&self) -> RunStats {
        self.integrator.stats(&self.films)
    }
    /// Speed profile.
    pub fn speed_profile(&self) -> SpeedProfile {
        self.model.speed.clone()
    }
    /// Names of the films, in order.
    pub fn film_names(&self) -> Vec<String> {
        self.model.film_names()
    }
    /// Name of the recorded node.
    pub fn record_name(&self) -> &str {
        self.model.record_name()
    }
    /// The current state as a sample.
    pub fn sample(&self) -> Sample {
        self.model.sample(&self.state, &self.films)
    }

    /// Advances one accepted step (rejected attempts are retried with smaller steps). On an
    /// error the motion and the films' histories are those of the last accepted step (a
    /// checkpoint of it can be written).
    pub fn step(&mut self) -> Result<(), SimError> {
        let r = self
            .integrator
            .step(&self.model, &mut self.state, &mut self.films);
        if r.is_err() {
            self.films.reject();
        }
        r
    }

    /// Adds `velocity` (ẋ, ẏ in m/s) to the record node: an impulse that starts free motion
    /// from the current state (used to measure the growth or decay of the whirl modes). The
    /// acceleration is made consistent with the new state.
    pub fn kick_record_node(&mut self, velocity: [f64; 2]) -> Result<(), SimError> {
        let [rx, ry] = self.model.record_rows;
        self.state.v[rx] += velocity[0];
        self.state.v[ry] += velocity[1];
        self.model
            .consistent_acceleration(&mut self.state, &mut self.films)
    }

    /// An operating point for the linear analyses: a copy of the run's state and films (the
    /// run itself is not moved).
    pub fn operating_point(&self) -> OperatingPoint {
        OperatingPoint {
            state: self.state.clone(),
            films: self.films.duplicate(),
        }
    }

    /// [`linear::stability`] at `rpm`, starting from the run's current state.
    pub fn stability(&self, rpm: f64) -> Result<Stability, SimError> {
        linear::stability(&self.model, &mut self.operating_point(), rpm)
    }

    /// [`linear::unbalance_response`] at `rpm`, starting from the run's current state.
    pub fn unbalance_response(&self, rpm: f64) -> Result<[c64; 2], SimError> {
        linear::unbalance_response(&self.model, &mut self.operating_point(), rpm)
    }

    /// [`linear::stability_threshold`] between `lo_rpm` and `hi_rpm`, starting from the
    /// run's current state.
    pub fn stability_threshold(
        &self,
        lo_rpm: f64,
        hi_rpm: f64,
        scan: usize,
        tol_rpm: f64,
    ) -> Result<Option<Threshold>, SimError> {
        let mut p = self.operating_point();
        linear::stability_threshold(&self.model, &mut p, lo_rpm, hi_rpm, scan, tol_rpm)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn jeffcott() -> RunUp {
        let path =
            std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/jeffcott.toml");
        let (mut case, rotor) = RunUpCase::from_file(&path).unwrap();
        for f in &mut case.film {
            (f.grid.nx, f.grid.ny) = (32, 8);
        }
        RunUp::new(&case, &rotor).unwrap()
    }

    /// A linear analysis works on its own operating point: the run's state is bitwise the
    /// same afterwards, and the analysis of a copy equals the analysis of the original.
    #[test]
    fn linear_analyses_leave_the_run_as_it_is() {
        let run = jeffcott();
        let before = run.state().clone();
        let s1 = run.stability(9000.0).unwrap();
        let _ = run.unbalance_response(9000.0).unwrap();
        assert_eq!(run.state(), &before);
        let s2 = run.stability(9000.0).unwrap();
        assert_eq!(s1.eigenvalues, s2.eigenvalues);
        // The analysis moved its own point to the 9000 rpm equilibrium, away from the start.
        let mut p = run.operating_point();
        linear::stability(run.model(), &mut p, 9000.0).unwrap();
        assert_ne!(p.state.z, before.z);
    }

    /// `Films::pair_mut` hands out two distinct films in the order asked, and refuses a film
    /// paired with itself or out of range.
    #[test]
    fn film_pairs_are_distinct() {
        let run = jeffcott();
        let mut films = run.films.duplicate();
        let n = films.films.len();
        assert_eq!(n, 2);
        let (a, b) = films.pair_mut(1, 0).unwrap();
        assert!(!std::ptr::addr_eq(a as *const _, b as *const _));
        assert!(films.pair_mut(0, 0).is_err());
        assert!(films.pair_mut(0, 2).is_err());
    }
}
