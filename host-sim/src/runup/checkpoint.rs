//! A run-up's state as bytes (a checkpoint's payload): everything that later arithmetic
//! reads, so a run restored into a model built from the same case continues bit for bit.
//!
//! Written: the motion ([`State`]: t, z, ż, z̈, the next step), the integrator's counters
//! and last rejection, every film's memory ([`crate::film::FilmBearing::save_state`]: kernel
//! states, accepted history, the workspace's factorisation its next solve's chord steps
//! reuse, clearance), the films' last loads (what the recorder samples) and the lumped
//! thermal state with its update clock. The model itself is not written: it is rebuilt from
//! the case, and the checkpoint's header ties the two together (`cli::runup`).

use super::state::{Films, State};
use super::thermal::ThermalRun;
use super::{Integrator, RunStats, RunUp};
use crate::SimError;
use crate::film::FilmLoad;
use crate::film::persist::{Decoder, Encoder};
use crate::rotor::faer::Mat;
use whirl_kernel::FilmFlows;

fn put_flows(e: &mut Encoder, f: &FilmFlows<f64>) {
    for x in [
        f.dissipation,
        f.groove_feed,
        f.groove_return,
        f.other_inflow,
        f.inverse_gap_area,
    ] {
        e.f64(x);
    }
}

fn get_flows(d: &mut Decoder<'_>) -> FilmFlows<f64> {
    FilmFlows {
        dissipation: d.f64(),
        groove_feed: d.f64(),
        groove_return: d.f64(),
        other_inflow: d.f64(),
        inverse_gap_area: d.f64(),
    }
}

fn put_load(e: &mut Encoder, l: &FilmLoad) {
    for x in l.force {
        e.f64(x);
    }
    for row in l.stiffness.iter().chain(l.damping.iter()) {
        for &x in row {
            e.f64(x);
        }
    }
    for x in [
        l.fraction_min,
        l.fraction_min_interior,
        l.h_min,
        l.p_max,
        l.torque_journal,
        l.torque_bushing,
        l.power_loss,
    ] {
        e.f64(x);
    }
    put_flows(e, &l.flows);
    for x in [l.side_flow, l.supply_flow, l.channel_flow] {
        e.f64(x);
    }
    for &x in &l.channel_flows {
        e.f64(x);
    }
    e.f64(l.storage_flow);
    e.f64(l.mass_balance_error);
    e.u64(u64::from(l.iterations));
    e.u64(u64::from(l.unsettled_edges));
}

fn get_load(d: &mut Decoder<'_>) -> FilmLoad {
    let mut l = FilmLoad::default();
    for x in &mut l.force {
        *x = d.f64();
    }
    for row in l.stiffness.iter_mut().chain(l.damping.iter_mut()) {
        for x in row {
            *x = d.f64();
        }
    }
    for x in [
        &mut l.fraction_min,
        &mut l.fraction_min_interior,
        &mut l.h_min,
        &mut l.p_max,
        &mut l.torque_journal,
        &mut l.torque_bushing,
        &mut l.power_loss,
    ] {
        *x = d.f64();
    }
    l.flows = get_flows(d);
    for x in [&mut l.side_flow, &mut l.supply_flow, &mut l.channel_flow] {
        *x = d.f64();
    }
    for x in &mut l.channel_flows {
        *x = d.f64();
    }
    l.storage_flow = d.f64();
    l.mass_balance_error = d.f64();
    l.iterations = d.u64() as u16;
    l.unsettled_edges = d.u64() as u16;
    l
}

fn put_stats(e: &mut Encoder, s: &RunStats) {
    for x in [
        s.steps,
        s.rejected_steps,
        s.newton_iterations,
        s.jacobian_refreshes,
        s.storage_limited,
        s.storage_over_tolerance,
        s.factorisations,
    ] {
        e.u64(x);
    }
    e.f64(s.factor_seconds);
}

fn get_stats(d: &mut Decoder<'_>) -> RunStats {
    RunStats {
        steps: d.u64(),
        rejected_steps: d.u64(),
        newton_iterations: d.u64(),
        jacobian_refreshes: d.u64(),
        storage_limited: d.u64(),
        storage_over_tolerance: d.u64(),
        factorisations: d.u64(),
        factor_seconds: d.f64(),
        ..RunStats::default()
    }
}

impl ThermalRun {
    fn save(&self, e: &mut Encoder) -> Result<(), SimError> {
        if !self.energy.is_empty()
            || self.acc_field.iter().any(Option::is_some)
            || self.field_from.iter().any(Option::is_some)
            || self.field_to.iter().any(Option::is_some)
        {
            return Err(SimError::Numerics(
                "checkpoints are offered for the isothermal and lumped thermal models only \
                 (the 3-D energy model's state is not stored); run with --checkpoint-every 0"
                    .into(),
            ));
        }
        e.f64(self.next);
        e.u64(self.acc.len() as u64);
        for f in &self.acc {
            put_flows(e, f);
        }
        e.f64s(&self.acc_temp);
        e.f64(self.since);
        e.u64(self.from.len() as u64);
        for &(a, b) in &self.from {
            e.f64(a);
            e.f64(b);
        }
        e.u64(self.to.len() as u64);
        for t in &self.to {
            e.bool(t.is_some());
            let (a, b) = t.unwrap_or((0.0, 0.0));
            e.f64(a);
            e.f64(b);
        }
        e.f64(self.acc_t);
        e.u64(self.solids.len() as u64);
        for s in &self.solids {
            e.f64(s[0]);
            e.f64(s[1]);
        }
        e.u64(self.updates);
        e.f64(self.worst_balance);
        e.f64(self.seconds);
        e.f64(self.energy_seconds);
        e.u64(self.acc_field.len() as u64);
        Ok(())
    }

    /// Restores into a thermal run built by the model's start (its lengths and 3-D groups).
    fn restore(&mut self, d: &mut Decoder<'_>) {
        self.next = d.f64();
        let n = d.u64() as usize;
        if n != self.acc.len() {
            d.fail("thermal: another number of films");
            return;
        }
        for f in &mut self.acc {
            *f = get_flows(d);
        }
        self.acc_temp = d.f64s_of(self.acc_temp.len(), "thermal temperatures");
        self.since = d.f64();
        if d.u64() as usize != self.from.len() {
            d.fail("thermal: another number of films");
            return;
        }
        for f in &mut self.from {
            *f = (d.f64(), d.f64());
        }
        if d.u64() as usize != self.to.len() {
            d.fail("thermal: another number of films");
            return;
        }
        for t in &mut self.to {
            let some = d.bool();
            let v = (d.f64(), d.f64());
            *t = some.then_some(v);
        }
        self.acc_t = d.f64();
        if d.u64() as usize != self.solids.len() {
            d.fail("thermal: another number of films");
            return;
        }
        for s in &mut self.solids {
            *s = [d.f64(), d.f64()];
        }
        self.updates = d.u64();
        self.worst_balance = d.f64();
        self.seconds = d.f64();
        self.energy_seconds = d.f64();
        if d.u64() as usize != self.acc_field.len() {
            d.fail("thermal: another number of 3-D films");
        }
    }
}

impl Films {
    fn save(&mut self, e: &mut Encoder) -> Result<(), SimError> {
        e.u64(self.films.len() as u64);
        for f in &mut self.films {
            f.save_state(e);
        }
        for l in &self.last {
            put_load(e, l);
        }
        for c in &self.last_contact {
            e.f64(c[0]);
            e.f64(c[1]);
        }
        e.u64(self.solves);
        e.u64(self.unsettled);
        for c in self.by_kind.iter().chain(&self.by_film) {
            e.u64(c.solves);
            e.u64(c.kernel_iterations);
            e.f64(c.wall_s);
        }
        e.bool(self.thermal.is_some());
        if let Some(t) = &self.thermal {
            t.save(e)?;
        }
        Ok(())
    }

    fn restore(&mut self, d: &mut Decoder<'_>) {
        if d.u64() as usize != self.films.len() {
            d.fail("another number of films");
            return;
        }
        for f in &mut self.films {
            f.restore_state(d);
        }
        for l in &mut self.last {
            *l = get_load(d);
        }
        for c in &mut self.last_contact {
            *c = [d.f64(), d.f64()];
        }
        self.solves = d.u64();
        self.unsettled = d.u64();
        for c in self.by_kind.iter_mut().chain(&mut self.by_film) {
            c.solves = d.u64();
            c.kernel_iterations = d.u64();
            c.wall_s = d.f64();
        }
        let thermal = d.bool();
        match (&mut self.thermal, thermal) {
            (Some(t), true) => t.restore(d),
            (None, false) => {}
            _ => d.fail("the thermal model differs"),
        }
    }
}

impl State {
    fn save(&self, e: &mut Encoder) {
        e.f64(self.t);
        e.f64s(&self.z);
        e.f64s(&self.v);
        e.f64s(&self.a);
        e.f64(self.h);
    }
    fn restore(&mut self, d: &mut Decoder<'_>) {
        let n = self.z.len();
        self.t = d.f64();
        self.z = d.f64s_of(n, "coordinates");
        self.v = d.f64s_of(n, "rates");
        self.a = d.f64s_of(n, "accelerations");
        self.h = d.f64();
    }
}

impl Integrator {
    fn save(&self, e: &mut Encoder) {
        put_stats(e, &self.stats);
        e.bool(self.last_reject.is_some());
        e.str(self.last_reject.as_deref().unwrap_or(""));
        // The kept linearisation: the next step iterates with it.
        e.bool(self.jacobian.is_some());
        if let Some(j) = &self.jacobian {
            e.u64(j.kf.nrows() as u64);
            for m in [&j.kf, &j.cf] {
                let v: Vec<f64> = (0..m.ncols())
                    .flat_map(|c| (0..m.nrows()).map(move |r| m[(r, c)]))
                    .collect();
                e.f64s(&v);
            }
            e.u64(u64::from(j.age));
        }
    }
    /// `n_dof`: the model's coordinates (the kept linearisation's size).
    fn restore(&mut self, d: &mut Decoder<'_>, n_dof: usize) {
        self.stats = get_stats(d);
        let some = d.bool();
        let r = d.str();
        self.last_reject = some.then_some(r);
        self.jacobian = None;
        if d.bool() {
            let n = d.u64() as usize;
            if n != n_dof {
                d.fail("film linearisation: another number of coordinates");
                return;
            }
            let mut mats = [Mat::<f64>::zeros(n, n), Mat::<f64>::zeros(n, n)];
            for m in &mut mats {
                let v = d.f64s_of(n * n, "film linearisation");
                if v.len() == n * n {
                    for c in 0..n {
                        for r in 0..n {
                            m[(r, c)] = v[c * n + r];
                        }
                    }
                }
            }
            let age = d.u64() as u32;
            let [kf, cf] = mats;
            self.jacobian = Some(super::integrator::FilmJacobian { kf, cf, age });
        }
    }
}

impl RunUp {
    /// The run's state as bytes ([`RunUp::restore`] reads them back into a run built from
    /// the same case). `&mut`: the films' memory is visited in place, not changed. Errors
    /// for a run whose state is not stored (the 3-D thermal model).
    pub fn save(&mut self) -> Result<Vec<u8>, SimError> {
        let mut e = Encoder::default();
        self.state.save(&mut e);
        self.integrator.save(&mut e);
        self.films.save(&mut e)?;
        Ok(e.buf)
    }

    /// Restores a state [`RunUp::save`] wrote, into this run (built from the same case):
    /// afterwards it continues as the saved run would have. Errors for a payload of another
    /// model (another number of coordinates or films, another film kind or grid) or a
    /// truncated one; the run is then not usable.
    pub fn restore(&mut self, payload: &[u8]) -> Result<(), SimError> {
        let mut d = Decoder::new(payload);
        self.state.restore(&mut d);
        self.integrator.restore(&mut d, self.state.z.len());
        self.films.restore(&mut d);
        d.finish()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::runup::RunUpCase;

    fn build(name: &str) -> RunUp {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../examples")
            .join(name);
        let (mut case, rotor) = RunUpCase::from_file(&path).unwrap();
        // The quick preset's grids.
        for f in &mut case.film {
            (f.grid.nx, f.grid.ny) = (32, 8);
            if let Some(r) = &mut f.ring {
                r.outer_grid = Some(crate::config::GridConfig { nx: 32, ny: 8 });
            }
        }
        for t in &mut case.thrust {
            t.grid.per_pad = [8, 6];
        }
        RunUp::new(&case, &rotor).unwrap()
    }

    /// The saved bytes without the wall-time counters (which differ between two runs).
    fn bytes(run: &mut RunUp) -> Vec<u8> {
        if let Some(t) = &mut run.films.thermal {
            t.seconds = 0.0;
            t.energy_seconds = 0.0;
        }
        for c in run.films.by_kind.iter_mut().chain(&mut run.films.by_film) {
            c.wall_s = 0.0;
        }
        run.integrator.stats.factor_seconds = 0.0;
        run.save().unwrap()
    }

    /// Runs `n` steps, checkpoints, runs to `m`; a fresh run restored from the checkpoint
    /// runs to `m` too: both end bitwise alike (motion, every film's memory, loads, thermal
    /// state, counters). This is the test that finds a value the checkpoint misses.
    fn resume_is_bitwise(name: &str, n: usize, m: usize) {
        let mut a = build(name);
        for _ in 0..n {
            a.step().unwrap();
        }
        let saved = a.save().unwrap();
        for _ in n..m {
            a.step().unwrap();
        }
        let mut b = build(name);
        b.restore(&saved).unwrap();
        for _ in n..m {
            b.step().unwrap();
        }
        assert_eq!(a.state(), b.state(), "{name}: motion after the resume");
        let (ba, bb) = (bytes(&mut a), bytes(&mut b));
        assert_eq!(ba.len(), bb.len());
        let first = ba.iter().zip(&bb).position(|(x, y)| x != y);
        assert_eq!(
            first, None,
            "{name}: checkpoints differ from byte {first:?}"
        );
        // A truncated or foreign payload is refused.
        let mut c = build(name);
        assert!(c.restore(&saved[..saved.len() - 1]).is_err());
    }

    #[test]
    fn jeffcott_resumes_bitwise() {
        resume_is_bitwise("jeffcott.toml", 150, 300);
    }

    /// Rings (inner and outer films, spin), thrust faces and the lumped thermal state with
    /// its update clock (the thermal step is crossed several times).
    #[test]
    fn turbocharger_resumes_bitwise() {
        resume_is_bitwise("turbocharger.toml", 200, 400);
    }
}
