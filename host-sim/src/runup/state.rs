//! The run-up's working data: the state of the motion (one plain value) and the films with
//! their kernel states, lubricant history and workspaces.

use crate::SimError;
use crate::film::{FilmBearing, FilmLoad};

/// The state of the motion: time, the model's coordinates and their rates, and the step the
/// integrator tries next. One plain value: it can be copied, compared and stored.
#[derive(Clone, Debug, PartialEq)]
pub struct State {
    /// Time, s.
    pub t: f64,
    /// Coordinates `z` of the model (rotor reduced coordinates, then the rings'), m and rad.
    pub z: Vec<f64>,
    /// Their rates ż.
    pub v: Vec<f64>,
    /// Their accelerations z̈ (consistent with the equations of motion at (t, z, ż)).
    pub a: Vec<f64>,
    /// Size of the next step the integrator tries, s.
    pub h: f64,
}

impl State {
    /// At rest at the origin at t = 0, the first step `h` s.
    pub fn at_rest(n_dof: usize, h: f64) -> Self {
        Self {
            t: 0.0,
            z: vec![0.0; n_dof],
            v: vec![0.0; n_dof],
            a: vec![0.0; n_dof],
            h,
        }
    }
}

/// What a film solve was for: the run's cost by kind ([`RunStats::film_solves_by_kind`]).
///
/// [`RunStats::film_solves_by_kind`]: super::RunStats::film_solves_by_kind
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SolveKind {
    /// The static equilibrium and the consistent start (linearised).
    Statics = 0,
    /// A stage's predictor, linearised: the film solve and its sensitivity solves.
    Predictor = 1,
    /// A corrector iterate: forces only.
    Iterate = 2,
    /// A corrector iterate re-linearised (the correction contracted slowly).
    Relinearise = 3,
    /// The converged end of a stage or step solved once more, so the accepted lubricant
    /// history and the recorded film values belong to it.
    StageEnd = 4,
}

impl SolveKind {
    /// Number of kinds.
    pub const COUNT: usize = 5;
    /// Every kind, in index order.
    pub const ALL: [SolveKind; Self::COUNT] = [
        SolveKind::Statics,
        SolveKind::Predictor,
        SolveKind::Iterate,
        SolveKind::Relinearise,
        SolveKind::StageEnd,
    ];
    /// The key of the kind in `run.json`.
    pub fn key(self) -> &'static str {
        match self {
            SolveKind::Statics => "statics",
            SolveKind::Predictor => "predictor",
            SolveKind::Iterate => "iterate",
            SolveKind::Relinearise => "relinearise",
            SolveKind::StageEnd => "stage_end",
        }
    }
}

/// The cost of one kind of film solve over a run.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct SolveCounts {
    /// Film solves (one per film per evaluation of the films).
    pub solves: u64,
    /// Kernel Newton iterations of those solves (their sensitivity solves not counted).
    pub kernel_iterations: u64,
    /// Wall time of the evaluations, s (the films are solved in parallel: this is the
    /// time the run waited for them, not CPU time).
    pub wall_s: f64,
}

/// The films of a model's sites (in site order) with the loads of their last evaluation.
pub struct Films {
    pub(crate) films: Vec<Box<dyn FilmBearing>>,
    /// Load of each film's last evaluation.
    pub(crate) last: Vec<FilmLoad>,
    /// Contact force of each film's last evaluation, N.
    pub(crate) last_contact: Vec<[f64; 2]>,
    /// Film solves so far.
    pub(crate) solves: u64,
    /// Film solves whose kernel left an edge node unsettled (`FilmLoad::unsettled_edges`).
    pub(crate) unsettled: u64,
    /// The cost of the film solves by [`SolveKind`] (index: the kind's value).
    pub(crate) by_kind: [SolveCounts; SolveKind::COUNT],
    /// The cost of each film's solves (site order; `wall_s` is the time of the film's own
    /// solves on whichever core ran them: their CPU time).
    pub(crate) by_film: Vec<SolveCounts>,
    /// The thermal state's working data (a lumped thermal run-up, once started).
    pub(crate) thermal: Option<super::thermal::ThermalRun>,
}

impl Films {
    /// The films `films`, none evaluated yet.
    pub fn new(films: Vec<Box<dyn FilmBearing>>) -> Self {
        let n = films.len();
        Self {
            films,
            last: vec![FilmLoad::default(); n],
            last_contact: vec![[0.0; 2]; n],
            solves: 0,
            unsettled: 0,
            by_kind: [SolveCounts::default(); SolveKind::COUNT],
            by_film: vec![SolveCounts::default(); n],
            thermal: None,
        }
    }

    /// A copy with the same kernel states and lubricant histories (and fresh workspaces), for
    /// an analysis that must leave these films as they are.
    pub fn duplicate(&self) -> Self {
        Self {
            films: self.films.iter().map(|f| f.boxed_clone()).collect(),
            last: self.last.clone(),
            last_contact: self.last_contact.clone(),
            solves: self.solves,
            unsettled: self.unsettled,
            by_kind: self.by_kind,
            by_film: self.by_film.clone(),
            thermal: self.thermal.clone(),
        }
    }

    /// Film solves so far.
    pub fn solves(&self) -> u64 {
        self.solves
    }

    /// Makes every film's last solution its accepted history.
    pub(crate) fn accept(&mut self) -> Result<(), SimError> {
        for f in &mut self.films {
            f.accept()?;
        }
        Ok(())
    }

    /// Makes every film's last solution the history of its next solve, as the first stage
    /// of a TR-BDF2 step ([`FilmBearing::accept_stage`]); [`Films::reject`] drops it.
    pub(crate) fn accept_stage(&mut self) -> Result<(), SimError> {
        for f in &mut self.films {
            f.accept_stage()?;
        }
        Ok(())
    }

    /// The largest of the films' storage error estimates over the step of their last
    /// solves, in tolerances ([`FilmBearing::storage_error`]).
    pub(crate) fn storage_error(&self, atol: f64, rtol: f64) -> Result<f64, SimError> {
        let mut worst: f64 = 0.0;
        for f in &self.films {
            worst = worst.max(f.storage_error(atol, rtol)?);
        }
        Ok(worst)
    }

    /// Restores every film's accepted history (dropping a stage accepted since).
    pub(crate) fn reject(&mut self) {
        for f in &mut self.films {
            f.reject();
        }
    }

    /// Mutable access to two different films, `i != j`.
    pub(crate) fn pair_mut(
        &mut self,
        i: usize,
        j: usize,
    ) -> Result<(&mut dyn FilmBearing, &mut dyn FilmBearing), SimError> {
        if i == j || i.max(j) >= self.films.len() {
            return Err(SimError::Numerics(format!(
                "film pair ({i}, {j}) of {} films",
                self.films.len()
            )));
        }
        let (lo, hi) = self.films.split_at_mut(i.max(j));
        let (a, b) = (lo[i.min(j)].as_mut(), hi[0].as_mut());
        Ok(if i < j { (a, b) } else { (b, a) })
    }
}
