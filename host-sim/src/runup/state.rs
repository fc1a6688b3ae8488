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
