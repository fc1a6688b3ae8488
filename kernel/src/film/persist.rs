//! Persistence of a film's mutable memory: every value of a [`FilmState`] and of a
//! [`Workspace`]'s Newton memory that a later solve reads, visited in a fixed order, so a
//! caller can store a run and continue it bit for bit (a run-up's checkpoint).
//!
//! One visitor serves both directions: a saving visitor copies the values out, a restoring
//! one overwrites them. The order is part of the stored format: change it only with the
//! format's version.

use super::assembly::Row;
use super::{FilmState, Solver, Workspace};
use crate::gap::Pose;
use crate::real::Real;

/// Visits the values of a film's memory ([`FilmState::persist`], [`Workspace::persist`]):
/// reals and bytes, in the order the memory lists them. A saving visitor reads the slices, a
/// restoring one writes them.
pub trait StateVisitor<T> {
    /// A run of reals.
    fn reals(&mut self, values: &mut [T]);
    /// A run of bytes (flags, row kinds, pivots).
    fn bytes(&mut self, values: &mut [u8]);
}

fn flag<T>(v: &mut dyn StateVisitor<T>, b: &mut bool) {
    let mut x = [u8::from(*b)];
    v.bytes(&mut x);
    *b = x[0] != 0;
}

fn pose<T: Real>(v: &mut dyn StateVisitor<T>, p: &mut Pose<T>) {
    let mut x = [p.ex, p.ey, p.gx, p.gy];
    v.reals(&mut x);
    [p.ex, p.ey, p.gx, p.gy] = x;
}

impl<T: Real, const NX: usize, const NY: usize> FilmState<T, NX, NY> {
    /// Visits every value of the state (warm start, history and its flags): what a film
    /// needs to continue from here bit for bit, with [`Workspace::persist`].
    pub fn persist(&mut self, v: &mut dyn StateVisitor<T>) {
        v.reals(self.pressure.as_flattened_mut());
        v.reals(self.volume_prev.as_flattened_mut());
        v.reals(self.volume_prev2.as_flattened_mut());
        v.reals(core::slice::from_mut(&mut self.dt_prev));
        pose(v, &mut self.pose_prev);
        v.bytes(core::slice::from_mut(&mut self.depth));
        flag(v, &mut self.rate);
        flag(v, &mut self.mid_step);
        flag(v, &mut self.warm);
    }
}

impl<T: Real, const NX: usize, const NY: usize> Solver<T, NX, NY> {
    fn persist(&mut self, v: &mut dyn StateVisitor<T>) {
        let sys = &mut self.sys;
        v.reals(sys.diag.as_flattened_mut().as_flattened_mut());
        v.reals(sys.lower.as_flattened_mut());
        v.reals(sys.upper.as_flattened_mut());
        v.reals(sys.fill.as_flattened_mut().as_flattened_mut());
        v.bytes(sys.pivots.as_flattened_mut());
        for f in [
            &mut self.gx,
            &mut self.gy,
            &mut self.cx,
            &mut self.sa,
            &mut self.sb,
            &mut self.f,
            &mut self.df,
            &mut self.r,
            &mut self.trial,
            &mut self.eta,
            &mut self.temp,
        ] {
            v.reals(f.as_flattened_mut());
        }
        let mut rows = [[0u8; NY]; NX];
        for (a, b) in rows.iter_mut().zip(self.rows.iter()) {
            for (x, r) in a.iter_mut().zip(b.iter()) {
                *x = *r as u8;
            }
        }
        v.bytes(rows.as_flattened_mut());
        for (a, b) in rows.iter().zip(self.rows.iter_mut()) {
            for (x, r) in a.iter().zip(b.iter_mut()) {
                *r = match x {
                    1 => Row::Supply,
                    2 => Row::Ambient,
                    3 => Row::Drain,
                    4 => Row::Cavitated,
                    _ => Row::Flow,
                };
            }
        }
        v.reals(core::slice::from_mut(&mut self.g0));
        v.reals(&mut self.ch_g);
        v.reals(core::slice::from_mut(&mut self.eta_ref));
        v.reals(&mut self.lam);
        flag(v, &mut self.field);
        flag(v, &mut self.forward);
        flag(v, &mut self.centrifugal);
        flag(v, &mut self.factored);
    }
}

impl<T: Real, const NX: usize, const NY: usize, S> Workspace<T, NX, NY, S> {
    /// Visits the Newton memory a later solve reads: the factorisation a solve's chord steps
    /// reuse and the rows it belongs to, the face coefficients, the temperature field
    /// ([`Workspace::set_temperature_field`]) and the flags. The coefficient scratch is not
    /// visited: every linearisation writes its right-hand sides before it reads them.
    pub fn persist(&mut self, v: &mut dyn StateVisitor<T>) {
        self.solver.persist(v);
    }
}

impl<T: Real, C, const NX: usize, const NY: usize, const P: bool> super::Journal<T, C, NX, NY, P> {
    /// Visits the film's clearance as a thermal change left it
    /// ([`Journal::set_clearance_change`](super::Journal::set_clearance_change) moves it by
    /// increments: restoring the change alone would not give the same bits).
    pub fn persist_clearance(&mut self, v: &mut dyn StateVisitor<T>) {
        let g = &mut self.geometry;
        v.reals(g.c_node.as_flattened_mut());
        v.reals(g.c_face.as_flattened_mut());
        v.reals(core::slice::from_mut(&mut g.c_mean));
        v.reals(core::slice::from_mut(&mut g.dc));
    }
}
