//! The energy system's sparse assembly ([`super::solver`] solves it), and the
//! ledger of every heat flow that crosses the system's boundary (the energy audit).

use super::solver::EnergySolver;
use crate::SimError;
use faer::sparse::Triplet;

/// A heat flow out of the system: `coeff · T[node] + constant`, W (negative: in).
#[derive(Clone, Copy, Debug)]
pub(super) struct Exit {
    /// The unknown the flow depends on (`None`: a constant).
    pub node: Option<usize>,
    /// W/K.
    pub coeff: f64,
    /// W.
    pub constant: f64,
    /// What the flow is (the audit's and the report's breakdown).
    pub kind: ExitKind,
    /// The part of the system it belongs to ([`Assembly::tag`]).
    pub tag: usize,
}

/// What crosses the boundary.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum ExitKind {
    /// Oil leaving or entering over the film edges, its enthalpy (relative to 0 K).
    Edge,
    /// Fresh oil into a groove or a channel, spilled oil out of a groove.
    Supply,
    /// Oil into the films' storage (their lubricant content changing).
    Storage,
    /// Heat through a prescribed-temperature boundary (a wall or a solid's face).
    Fixed,
}

/// A linear system `A T = b` in the temperatures, K, assembled row by row: each row is the
/// heat balance of one cell (W: out minus in, = its sources).
pub(super) struct Assembly {
    n: usize,
    entries: Vec<Triplet<usize, usize, f64>>,
    rhs: Vec<f64>,
    exits: Vec<Exit>,
    /// Heat released in the system, W.
    pub sources: f64,
    /// The part being assembled (a film of several): its exits and sources are told apart
    /// by [`Assembly::audit_part`].
    pub tag: usize,
    /// Heat released per part, W.
    part_sources: Vec<f64>,
    /// Heat released that depends on the temperature, linearised: `(cell, dq/dT W/K,
    /// q − dq/dT · T₀ W, part)` ([`Assembly::source_linear`]).
    linear_sources: Vec<(usize, f64, f64, usize)>,
}

impl Assembly {
    /// An empty system of `n` unknowns.
    pub fn new(n: usize) -> Self {
        Self {
            n,
            entries: Vec::with_capacity(12 * n),
            rhs: vec![0.0; n],
            exits: Vec::new(),
            sources: 0.0,
            tag: 0,
            part_sources: Vec::new(),
            linear_sources: Vec::new(),
        }
    }

    /// `A[r][c] += v`.
    #[inline]
    pub fn add(&mut self, r: usize, c: usize, v: f64) {
        self.entries.push(Triplet::new(r, c, v));
    }

    /// Conduction `g` (W/K) between unknowns `a` and `b`.
    pub fn link(&mut self, a: usize, b: usize, g: f64) {
        self.add(a, a, g);
        self.add(b, b, g);
        self.add(a, b, -g);
        self.add(b, a, -g);
    }

    /// Conduction `g` (W/K) from unknown `a` to a fixed temperature `t` (K): a boundary.
    pub fn fixed_link(&mut self, a: usize, t: f64, g: f64) {
        self.add(a, a, g);
        self.rhs[a] += g * t;
        self.exit(Some(a), g, -g * t, ExitKind::Fixed);
    }

    /// Heat `q` (W) released in cell `a`.
    pub fn source(&mut self, a: usize, q: f64) {
        self.rhs[a] += q;
        self.sources += q;
        if self.part_sources.len() <= self.tag {
            self.part_sources.resize(self.tag + 1, 0.0);
        }
        self.part_sources[self.tag] += q;
    }

    /// Heat `q` (W) released in cell `a` at its temperature `t0` (K), changing with its
    /// temperature at `dq` (W/K): `q + dq (T − t0)`, implicit in the system (a negative
    /// `dq`, the dissipation falling with the viscosity, adds to the diagonal).
    pub fn source_linear(&mut self, a: usize, q: f64, dq: f64, t0: f64) {
        self.add(a, a, -dq);
        let constant = q - dq * t0;
        self.rhs[a] += constant;
        self.linear_sources.push((a, dq, constant, self.tag));
    }

    /// A flow `m` (W/K: ρ c_p times the volume flow) carried from cell `from` to cell `to`
    /// at `from`'s temperature (upwind): conservative, the two rows' terms cancel.
    #[inline]
    pub fn convect(&mut self, from: usize, to: usize, m: f64) {
        self.add(from, from, m);
        self.add(to, from, -m);
    }

    /// A flow `m` (W/K) out of the system from cell `a` at its temperature.
    pub fn convect_out(&mut self, a: usize, m: f64, kind: ExitKind) {
        self.add(a, a, m);
        self.exit(Some(a), m, 0.0, kind);
    }

    /// A flow `m` (W/K) into cell `a` from outside at temperature `t` (K).
    pub fn convect_in(&mut self, a: usize, m: f64, t: f64, kind: ExitKind) {
        self.rhs[a] += m * t;
        self.exit(None, 0.0, -m * t, kind);
    }

    /// A flow `m` (W/K) out of the system from cell `a` whose diagonal term is in its row
    /// already (part of an outflow another call put there).
    pub fn record_out(&mut self, a: usize, m: f64, kind: ExitKind) {
        self.exit(Some(a), m, 0.0, kind);
    }

    /// Records a boundary flow (the terms are in the rows already).
    fn exit(&mut self, node: Option<usize>, coeff: f64, constant: f64, kind: ExitKind) {
        self.exits.push(Exit {
            node,
            coeff,
            constant,
            kind,
            tag: self.tag,
        });
    }

    /// Solves the system with a fresh [`EnergySolver`], from zero: the temperatures, K.
    #[cfg(test)]
    pub fn solve(&self) -> Result<Vec<f64>, SimError> {
        self.solve_with(&mut EnergySolver::new(), None)
    }

    /// Solves the system with `solver` (its pattern kept from the last solve if the entries
    /// did not move), starting from `guess` (the last iterate): the temperatures, K.
    ///
    /// The unknowns are solved as rises above a uniform reference (the guess's mean): the
    /// enthalpy the oil carries at that temperature is then out of the right-hand side, so
    /// the Krylov solve's relative tolerance is relative to the heat the system moves, not to
    /// `ρ c_p Q T` (an absolute temperature of ~400 K made it ~1e-9 of the dissipation).
    pub fn solve_with(
        &self,
        solver: &mut EnergySolver,
        guess: Option<&[f64]>,
    ) -> Result<Vec<f64>, SimError> {
        let t_ref = guess
            .filter(|g| !g.is_empty())
            .map_or(0.0, |g| g.iter().sum::<f64>() / g.len() as f64);
        let mut b = self.rhs.clone();
        for e in &self.entries {
            b[e.row] -= e.val * t_ref;
        }
        let g: Option<Vec<f64>> = guess.map(|g| g.iter().map(|v| v - t_ref).collect());
        let x = solver.solve(self.n, &self.entries, &b, g.as_deref())?;
        Ok(x.into_iter().map(|v| v + t_ref).collect())
    }

    /// The heat leaving the system by kind at the temperatures `t`, W:
    /// `(edges, supply, storage, fixed)`.
    pub fn audit(&self, t: &[f64]) -> HeatLedger {
        self.ledger(t, None)
    }

    /// [`Assembly::audit`] of the exits and sources of part `tag` alone.
    pub fn audit_part(&self, t: &[f64], tag: usize) -> HeatLedger {
        self.ledger(t, Some(tag))
    }

    fn ledger(&self, t: &[f64], tag: Option<usize>) -> HeatLedger {
        let mut l = HeatLedger::default();
        for e in self.exits.iter().filter(|e| tag.is_none_or(|g| e.tag == g)) {
            let q = e.coeff * e.node.map_or(0.0, |n| t[n]) + e.constant;
            if e.kind == ExitKind::Edge && e.node.is_some() {
                l.edge_out_capacity += e.coeff;
                l.edge_out_enthalpy += q;
            }
            match e.kind {
                ExitKind::Edge => l.edges += q,
                ExitKind::Supply => l.supply += q,
                ExitKind::Storage => l.storage += q,
                ExitKind::Fixed => l.fixed += q,
            }
        }
        l.sources = match tag {
            None => self.sources,
            Some(g) => self.part_sources.get(g).copied().unwrap_or(0.0),
        };
        l.sources += self
            .linear_sources
            .iter()
            .filter(|s| tag.is_none_or(|g| s.3 == g))
            .map(|&(a, dq, c, _)| dq * t[a] + c)
            .sum::<f64>();
        l
    }
}

/// Where the heat of the system goes, W (out positive; enthalpy relative to 0 K: only the
/// sum of the oil's terms means something, the oil's mass balance closing).
#[derive(Clone, Copy, Debug, Default)]
pub struct HeatLedger {
    /// Oil over the film edges.
    pub edges: f64,
    /// Oil through grooves and channels (fresh supply in, spill out).
    pub supply: f64,
    /// Oil into storage.
    pub storage: f64,
    /// Heat through prescribed-temperature boundaries.
    pub fixed: f64,
    /// Heat released (dissipation).
    pub sources: f64,
    /// ρ c_p times the flow leaving over the edges, W/K.
    pub edge_out_capacity: f64,
    /// Its enthalpy flow (relative to 0 K), W.
    pub edge_out_enthalpy: f64,
}

impl HeatLedger {
    /// The heat the oil carries away, W.
    pub fn to_oil(&self) -> f64 {
        self.edges + self.supply + self.storage
    }

    /// The mixed temperature of the oil leaving over the edges, K (`None`: none leaves).
    pub fn outlet_temperature(&self) -> Option<f64> {
        (self.edge_out_capacity > 0.0).then(|| self.edge_out_enthalpy / self.edge_out_capacity)
    }

    /// |out − released| / released.
    pub fn rel_error(&self) -> f64 {
        let out = self.to_oil() + self.fixed;
        if self.sources.abs() > 0.0 {
            (out - self.sources).abs() / self.sources.abs()
        } else {
            (out - self.sources).abs()
        }
    }
}
