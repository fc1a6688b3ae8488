//! The statics of a floating ring, one owner for `whirl bearing` and the run-up's static
//! start: the ring in equilibrium on its outer film (and contact) under its inner film's
//! push, the speed of a full-floating ring from the torque balance of both films, and the
//! lumped film temperatures.

use super::{FloatingRing, RingKind};
use crate::SimError;
use crate::film::{
    Contact, FilmBearing, FilmEquilibrium, FilmMotion, Linearise, film_equilibrium, start_along,
};

/// The ring in equilibrium on its outer film (and contact, `clearance` m) under the push of
/// the inner film: `inner_force` and `inner_contact` are the inner film's and its contact's
/// forces on the shaft journal (N; the ring feels their opposite), `weight` the ring's
/// weight (N); the ring spins at `ring_speed` (rad/s) in the fixed housing. Shared by
/// `whirl bearing` and the run-up's static start.
pub fn ring_on_outer_film(
    outer: &mut dyn FilmBearing,
    contact: &Contact,
    clearance: f64,
    inner_force: [f64; 2],
    inner_contact: [f64; 2],
    weight: [f64; 2],
    ring_speed: f64,
) -> Result<FilmEquilibrium, SimError> {
    let push = [
        -inner_force[0] - inner_contact[0] + weight[0],
        -inner_force[1] - inner_contact[1] + weight[1],
    ];
    film_equilibrium(
        outer,
        contact,
        clearance,
        push,
        ring_speed,
        0.0,
        [0.0; 2],
        start_along(clearance, push),
    )
}

/// Static equilibrium of shaft and ring.
#[derive(Clone, Debug)]
pub struct RingState {
    /// Ring speed, rad/s.
    pub ring_speed: f64,
    /// Inner film (journal relative to ring).
    pub inner: FilmEquilibrium,
    /// Outer film (ring relative to housing).
    pub outer: FilmEquilibrium,
    /// Film temperatures (inner, outer) the films were solved at, K.
    pub temperatures: [f64; 2],
    /// The lumped thermal solution of both films and the ring (with a [`super::Thermal`] model).
    pub thermal: Option<crate::thermal::RingThermal>,
    /// The 3-D thermal solution (with a [`super::Energy3d`] model) and both films' flows.
    pub energy: Option<Box<RingField>>,
}

/// A ring's solved 3-D thermal state and the flows it was solved for.
#[derive(Clone, Debug)]
pub struct RingField {
    /// The solution.
    pub energy: crate::thermal::energy::RingEnergy,
    /// The inner film's flows.
    pub inner: crate::thermal::energy::FlowField,
    /// The outer film's flows.
    pub outer: crate::thermal::energy::FlowField,
}

/// Converged when no clearance change moves by more than this, m.
const CLEARANCE_TOL: f64 = 1e-11;

/// Bisection steps (Illinois) of the full-floating ring's speed ratio.
const SPEED_RATIO_ITERATIONS: usize = 60;
/// Converged when the torque imbalance is below this fraction of the inner film's torque.
const TORQUE_TOL: f64 = 1e-8;

/// Root of the net torque on a ring `torque(ratio)` (N·m) for a ring speed ratio in (0, 1) by
/// the Illinois method: positive at rest (the inner film drags the ring), negative at the
/// shaft speed. The last evaluation is at the returned root. `what` names the ring in errors.
fn illinois(
    mut torque: impl FnMut(f64) -> Result<f64, SimError>,
    what: &str,
) -> Result<f64, SimError> {
    let (mut a, mut b) = (0.0, 1.0);
    let mut fa = torque(a)?;
    let mut fb = torque(b)?;
    if !(fa > 0.0 && fb < 0.0) {
        return Err(SimError::Numerics(format!(
            "{what}: no torque balance between ring speed 0 and the shaft speed (torques {fa:e}, {fb:e} N m)"
        )));
    }
    let scale = fa.abs();
    let mut side = 0;
    for _ in 0..SPEED_RATIO_ITERATIONS {
        let m = (a * fb - b * fa) / (fb - fa);
        let fm = torque(m)?;
        if fm.abs() < TORQUE_TOL * scale || (b - a) < 1e-12 {
            return Ok(m);
        }
        if (fm > 0.0) == (fa > 0.0) {
            a = m;
            fa = fm;
            if side == -1 {
                fb *= 0.5;
            }
            side = -1;
        } else {
            b = m;
            fb = fm;
            if side == 1 {
                fa *= 0.5;
            }
            side = 1;
        }
    }
    Err(SimError::Numerics(format!(
        "{what}: the torque balance did not converge"
    )))
}

impl FloatingRing {
    /// Equilibrium of shaft and ring under `load` on the journal (N) and gravity `g` (m/s²,
    /// vector) on the ring, at shaft speed `omega` (rad/s); the ring's speed from the torque
    /// balance for a full-floating ring, zero for a semi-floating one.
    pub fn equilibrium(
        &mut self,
        load: [f64; 2],
        g: [f64; 2],
        omega: f64,
    ) -> Result<RingState, SimError> {
        if self.energy.is_some() && self.kind == RingKind::FullFloating {
            return self.three_d_spinning(load, g, omega);
        }
        let (_, st) = ring_speed_statics(self.kind, omega, "full-floating ring", |w| {
            let st = self.at_ring_speed(load, g, omega, w)?;
            Ok((
                st.inner.load.torque_bushing + st.outer.load.torque_journal,
                st,
            ))
        })?;
        Ok(st)
    }

    /// Equilibrium of both films at a given ring speed (rad/s); with a [`Thermal`] model the
    /// films' temperatures are iterated to their energy balances.
    fn at_ring_speed(
        &mut self,
        load: [f64; 2],
        g: [f64; 2],
        omega: f64,
        ring_speed: f64,
    ) -> Result<RingState, SimError> {
        use crate::thermal::{FIXED_POINT_ITERATIONS, FIXED_POINT_RELAXATION, FIXED_POINT_TOL};
        if self.energy.is_some() {
            return self.three_d(load, g, omega, ring_speed);
        }
        let Some(th) = self.thermal else {
            return self.isothermal(load, g, omega, ring_speed);
        };
        for _ in 0..FIXED_POINT_ITERATIONS {
            let mut st = self.isothermal(load, g, omega, ring_speed)?;
            let sol = crate::thermal::ring_network(
                &th.model,
                &st.inner.load.flows,
                &st.outer.load.flows,
                th.shaft,
                th.housing,
                "floating ring",
            )?;
            // Each film's temperature and hot clearance (bore, journal at their own).
            let targets = [
                (
                    sol.inner.balance.temperatures.film,
                    th.inner_law
                        .map_or(0.0, |l| l.change(sol.ring, sol.inner.journal)),
                ),
                (
                    sol.outer.balance.temperatures.film,
                    th.outer_law
                        .map_or(0.0, |l| l.change(sol.outer.bore, sol.ring)),
                ),
            ];
            let mut moved: f64 = 0.0;
            let mut moved_c: f64 = 0.0;
            for (film, (t_next, dc_next)) in [self.inner.as_mut(), self.outer.as_mut()]
                .into_iter()
                .zip(targets)
            {
                let (t, dc) = (film.temperature(), film.clearance_change());
                moved = moved.max((t_next - t).abs());
                moved_c = moved_c.max((dc_next - dc).abs());
                film.set_temperature(t + FIXED_POINT_RELAXATION * (t_next - t));
                film.set_clearance_change(dc + FIXED_POINT_RELAXATION * (dc_next - dc))?;
            }
            if moved < FIXED_POINT_TOL && moved_c < CLEARANCE_TOL {
                st.thermal = Some(sol);
                return Ok(st);
            }
        }
        Err(SimError::Numerics(
            "floating ring: the lumped film temperatures did not converge".into(),
        ))
    }

    /// [`FloatingRing::at_ring_speed`] with the 3-D model: both films solved at their
    /// viscosity fields, the conjugate system of both films and the solids, the fields and
    /// clearances relaxed to the fixed point (as `whirl bearing`'s journal, [`crate::bearing`]).
    fn three_d(
        &mut self,
        load: [f64; 2],
        g: [f64; 2],
        omega: f64,
        ring_speed: f64,
    ) -> Result<RingState, SimError> {
        self.three_d_loop(|ring| ring.isothermal(load, g, omega, ring_speed))
    }

    /// A full-floating ring with the 3-D model: the torque balance inside the fixed point.
    /// Each iterate finds the ring's speed and both films' equilibria at the films' current
    /// viscosity fields, then solves the energy of that state (the spinning ring one cell
    /// around: it averages its films' heat). Solving the whole 3-D fixed point at each trial
    /// speed instead put the bracket's end at rest, where the outer film carries the ring on
    /// its contact and the fixed point of its thin, hot contact zone did not converge.
    fn three_d_spinning(
        &mut self,
        load: [f64; 2],
        g: [f64; 2],
        omega: f64,
    ) -> Result<RingState, SimError> {
        let kind = self.kind;
        self.three_d_loop(|ring| {
            let (_, st) = ring_speed_statics(kind, omega, "full-floating ring", |w| {
                let st = ring.isothermal(load, g, omega, w)?;
                Ok((
                    st.inner.load.torque_bushing + st.outer.load.torque_journal,
                    st,
                ))
            })?;
            Ok(st)
        })
    }

    /// The 3-D fixed point around `solve` (both films' statics at their current viscosity
    /// fields and clearances; its last solves are the state returned).
    fn three_d_loop(
        &mut self,
        mut solve: impl FnMut(&mut Self) -> Result<RingState, SimError>,
    ) -> Result<RingState, SimError> {
        use crate::thermal::{FIXED_POINT_ITERATIONS, Picard};
        let Some(th) = self.energy.clone() else {
            return solve(self);
        };
        let mut state: Option<Vec<f64>> = None;
        let mut solver = crate::thermal::energy::EnergySolver::new();
        let mut picard = Picard::default();
        let mut last = f64::INFINITY;
        for _ in 0..FIXED_POINT_ITERATIONS {
            let mut st = solve(self)?;
            let fi = self.inner.flow_field()?;
            let fo = self.outer.flow_field()?;
            let prev = state.take().unwrap_or_else(|| th.model.start(&fi, &fo));
            let mut e = th.model.solve_with(&mut solver, &fi, &fo, &prev)?;
            let change = e
                .inner
                .temperature
                .iter()
                .zip(&prev)
                .fold(0.0f64, |a, (t, p)| a.max((t - p).abs()));
            // Each film's hot clearance from its bore's and journal's mean surfaces.
            let targets = [
                th.inner_law.map_or(0.0, |l| {
                    l.change(e.inner.bore_surface(&fi), e.inner.journal_surface(&fi))
                }),
                th.outer_law.map_or(0.0, |l| {
                    l.change(e.outer.bore_surface(&fo), e.outer.journal_surface(&fo))
                }),
            ];
            let moved_c = [self.inner.as_ref(), self.outer.as_ref()]
                .iter()
                .zip(targets)
                .fold(0.0f64, |a, (f, t)| a.max((t - f.clearance_change()).abs()));
            if picard.converged(change, moved_c, CLEARANCE_TOL) {
                st.energy = Some(Box::new(RingField {
                    energy: e,
                    inner: fi,
                    outer: fo,
                }));
                return Ok(st);
            }
            let w = picard.relaxation();
            let mut relaxed = e.inner.temperature.clone();
            for (t, p) in relaxed.iter_mut().zip(&prev) {
                *t = p + w * (*t - p);
            }
            e.inner.temperature.clone_from(&relaxed);
            e.outer.temperature.clone_from(&relaxed);
            for (film, (view, target)) in [self.inner.as_mut(), self.outer.as_mut()]
                .into_iter()
                .zip([&e.inner, &e.outer].into_iter().zip(targets))
            {
                let (eta, temp) = view.kernel_fields(&th.model.oil);
                film.set_viscosity_field(Some((&eta, &temp)))?;
                let dc = film.clearance_change();
                film.set_clearance_change(dc + w * (target - dc))?;
            }
            state = Some(relaxed);
            last = change;
        }
        Err(SimError::Numerics(format!(
            "floating ring: the 3-D thermal state did not converge in {FIXED_POINT_ITERATIONS} iterations (the last changed a temperature by {last:.3e} K)"
        )))
    }

    fn isothermal(
        &mut self,
        load: [f64; 2],
        g: [f64; 2],
        omega: f64,
        ring_speed: f64,
    ) -> Result<RingState, SimError> {
        let inner = film_equilibrium(
            self.inner.as_mut(),
            &self.contact,
            self.inner_clearance,
            load,
            omega,
            ring_speed,
            [0.0; 2],
            start_along(self.inner_clearance, load),
        )?;
        // The inner film pushes the ring with −(film force on the journal) = the journal's
        // load; gravity adds the ring's weight.
        let outer = ring_on_outer_film(
            self.outer.as_mut(),
            &self.contact,
            self.outer_clearance,
            [inner.load.force[0], inner.load.force[1]],
            inner.contact,
            [self.mass * g[0], self.mass * g[1]],
            ring_speed,
        )?;
        Ok(RingState {
            ring_speed,
            inner,
            outer,
            temperatures: [self.inner.temperature(), self.outer.temperature()],
            thermal: None,
            energy: None,
        })
    }
}

/// The speed of a ring (rad/s) and the solution of its statics there: at rest for a
/// semi-floating ring; for a full-floating ring at the root of the net torque on it,
/// `solve(w) = (torque N·m, solution)`, by [`illinois`] on the speed ratio to the shaft's
/// `omega` (rad/s). The solution returned is the last one solved, at the root.
pub(crate) fn ring_speed_statics<S>(
    kind: RingKind,
    omega: f64,
    what: &str,
    mut solve: impl FnMut(f64) -> Result<(f64, S), SimError>,
) -> Result<(f64, S), SimError> {
    match kind {
        RingKind::SemiFloating => Ok((0.0, solve(0.0)?.1)),
        RingKind::FullFloating => {
            let mut last = None;
            let ratio = illinois(
                |ratio| {
                    let (t, s) = solve(ratio * omega)?;
                    last = Some(s);
                    Ok(t)
                },
                what,
            )?;
            let s = last.ok_or_else(|| SimError::Numerics(format!("{what}: no solve")))?;
            Ok((ratio * omega, s))
        }
    }
}

/// One film of a ring as the ring's statics see it: the film, its contact law, its
/// clearance (m).
pub struct RingFilm<'a> {
    /// The film.
    pub film: &'a mut dyn FilmBearing,
    /// Its contact law, if any.
    pub contact: Option<Contact>,
    /// Its smallest clearance, m.
    pub clearance: f64,
}

/// A ring of kind `kind` put on its outer film under the push of its inner film, whose
/// journal is held at `inner_motion` relative to the ring (its bore speed is the ring
/// speed): at rest for a semi-floating ring, at the speed of the torque balance of both films
/// for a full-floating one (shaft speed `omega`, rad/s). `weight` is the ring's weight (N).
/// Returns the ring speed (rad/s) and the ring's position in the housing (m). The trial
/// solves of the inner film are rejected (its history is kept); the outer film's equilibrium
/// is accepted. `what` names the ring in errors.
pub fn place_on_outer_film(
    kind: RingKind,
    inner: RingFilm<'_>,
    inner_motion: FilmMotion,
    outer: RingFilm<'_>,
    weight: [f64; 2],
    omega: f64,
    what: &str,
) -> Result<(f64, [f64; 2]), SimError> {
    let contact = outer.contact.unwrap_or(Contact {
        onset_film: 0.0,
        stiffness: 0.0,
        damping: 0.0,
    });
    ring_speed_statics(kind, omega, what, |w| {
        let mut m = inner_motion;
        m.omega_bushing = w;
        let l = inner.film.evaluate(&m, None, Linearise::No)?;
        inner.film.reject();
        let c = inner.contact.map_or([0.0; 2], |c| {
            c.load([m.pose[0], m.pose[1]], [0.0; 2], l.h_min).force
        });
        let eq = ring_on_outer_film(
            outer.film,
            &contact,
            outer.clearance,
            [l.force[0], l.force[1]],
            c,
            weight,
            w,
        )?;
        Ok((l.torque_bushing + eq.load.torque_journal, eq.position))
    })
}

/// The speed (rad/s) of a full-floating ring whose films hold their poses (`inner_motion`:
/// journal relative to the ring, `outer_motion`: ring relative to the housing): the root of
/// the net torque of both films on the ring, the shaft spinning at `omega` (rad/s). Trial
/// solves are rejected (both films keep their history). `what` names the ring in errors.
pub fn balance_speed(
    inner: &mut dyn FilmBearing,
    inner_motion: FilmMotion,
    outer: &mut dyn FilmBearing,
    outer_motion: FilmMotion,
    omega: f64,
    what: &str,
) -> Result<f64, SimError> {
    let (w, ()) = ring_speed_statics(RingKind::FullFloating, omega, what, |w| {
        let (mut a, mut b) = (inner_motion, outer_motion);
        a.omega_bushing = w;
        b.omega = w;
        let ti = inner.evaluate(&a, None, Linearise::No)?;
        let to = outer.evaluate(&b, None, Linearise::No)?;
        inner.reject();
        outer.reject();
        Ok((ti.torque_bushing + to.torque_journal, ()))
    })?;
    Ok(w)
}
