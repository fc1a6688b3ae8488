//! The forces on the model at a state: gravity, unbalance, the axial load and every film
//! (solved in parallel), with the films' linearisation when the integrator or a static
//! problem asks for it.

use super::Model;
use super::state::{Films, SolveKind};
use crate::SimError;
use crate::film::{FilmLoad, FilmMotion, Linearise};
use crate::rotor::faer::Mat;

impl Model {
    /// External and film forces at (t, z, v) into `f`; with `jac`, the films' stiffness and
    /// damping are added into `kf`, `cf`. `kind` says what the films are solved for (their
    /// cost is counted under it).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn forces(
        &self,
        kind: SolveKind,
        films: &mut Films,
        t: f64,
        z: &[f64],
        v: &[f64],
        dt: Option<f64>,
        f: &mut [f64],
        jac: Option<(&mut Mat<f64>, &mut Mat<f64>)>,
    ) -> Result<(), SimError> {
        let omega = self.speed.speed(t);
        let unb = self.unbalance(self.speed.angle(t), omega, self.speed.acceleration(t));
        for (i, fi) in f.iter_mut().enumerate() {
            *fi = self.gravity[i] + unb[i];
        }
        f[self.red.axial_index()] += self.axial_force(omega);
        self.film_forces(kind, films, z, v, omega, dt, f, jac)
    }

    /// Solves every film at (z, v) and adds its forces (and with `jac` its linearisation)
    /// into `f`; the loads are kept as the films' last.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn film_forces(
        &self,
        kind: SolveKind,
        films: &mut Films,
        z: &[f64],
        v: &[f64],
        omega: f64,
        dt: Option<f64>,
        f: &mut [f64],
        jac: Option<(&mut Mat<f64>, &mut Mat<f64>)>,
    ) -> Result<(), SimError> {
        let linearise = jac.is_some();
        let mut jac = jac;
        let (motions, loads) = self.evaluate_films(kind, films, z, v, omega, dt, linearise)?;
        for (s, (m, load)) in motions.iter().zip(loads).enumerate() {
            let j = jac.as_mut().map(|(k, c)| (&mut **k, &mut **c));
            films.last_contact[s] = self.add_site_load(s, m, &load, f, j);
            films.last[s] = load;
        }
        Ok(())
    }

    /// Solves every film at (z, v) — in parallel on the machine's cores (the films are
    /// independent given the state) — and returns their motions and loads in site order,
    /// or the first film's error in site order. Their cost is counted under `kind`.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn evaluate_films(
        &self,
        kind: SolveKind,
        films: &mut Films,
        z: &[f64],
        v: &[f64],
        omega: f64,
        dt: Option<f64>,
        linearise: bool,
    ) -> Result<(Vec<FilmMotion>, Vec<FilmLoad>), SimError> {
        use rayon::prelude::*;
        let start = std::time::Instant::now();
        let motions: Vec<FilmMotion> = (0..self.sites.len())
            .map(|s| self.motion(s, z, v, omega))
            .collect();
        let loads = films
            .films
            .par_iter_mut()
            .zip(self.sites.par_iter())
            .zip(motions.par_iter())
            // One film a task: the films' costs differ by 4x (a thrust face against a
            // journal film), and rayon's default halves would leave a core idle.
            .with_max_len(1)
            .map(|((film, site), m)| {
                // A site with translation coordinates only needs half the columns.
                let lin = match (linearise, site.terms.len() > 2) {
                    (false, _) => Linearise::No,
                    (true, false) => Linearise::Translation,
                    (true, true) => Linearise::Full,
                };
                let start = std::time::Instant::now();
                let load = film.evaluate(m, dt, lin);
                (load, start.elapsed().as_secs_f64())
            })
            .collect::<Vec<_>>();
        let loads: Vec<_> = loads
            .into_iter()
            .zip(&mut films.by_film)
            .map(|((load, seconds), cost)| {
                cost.solves += 1;
                cost.kernel_iterations += load.as_ref().map_or(0, |l| u64::from(l.iterations));
                cost.wall_s += seconds;
                load
            })
            .collect();
        // Every film is solved even when one fails, so the films' warm starts and cached
        // factorisations never depend on which task the thread pool ran first: the first
        // failure in site order is reported, and the run stays reproducible to the bit.
        films.solves += loads.len() as u64;
        let cost = &mut films.by_kind[kind as usize];
        cost.solves += loads.len() as u64;
        cost.kernel_iterations += loads
            .iter()
            .map(|l| l.as_ref().map_or(0, |l| u64::from(l.iterations)))
            .sum::<u64>();
        cost.wall_s += start.elapsed().as_secs_f64();
        let loads = loads.into_iter().collect::<Result<Vec<_>, _>>()?;
        films.unsettled += loads.iter().filter(|l| l.unsettled_edges > 0).count() as u64;
        Ok((motions, loads))
    }
}
