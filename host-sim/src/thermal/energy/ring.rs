//! The 3-D thermal model of a floating ring: its inner film (between the shaft and the
//! ring), the ring (a shell through its wall), its outer film (between the ring and the
//! housing) and, for `"3d"`, the shaft and the housing, as one conjugate system.
//!
//! The ring's shell lies on the inner film's rows and columns; the outer film's nodes touch
//! the ring's outer surface at the ring cell their angle and axial position fall in (the
//! outer film may be wider or on another grid: a node beyond the ring's rows touches its end
//! row). A spinning ring (full-floating) is rotationally symmetric: one cell around, as the
//! shaft.

use super::film::{self, FilmCells, FilmInput};
use super::solids::{Shaft, Shell};
use super::sparse::Assembly;
use super::{Energy, EnergySolver, FlowField, HeatLedger, Oil, Wall};
use crate::SimError;

/// The solids of a ring's 3-D model (`None` in [`RingModel::solids`]: every wall adiabatic,
/// the `"adiabatic"` model).
#[derive(Clone, Debug)]
pub struct RingSolids {
    /// Shaft conductivity, W/(m K), radial cells, and its ends held (K, m) or adiabatic.
    pub shaft: (f64, usize, Option<(f64, f64)>),
    /// Ring conductivity, W/(m K), and cells through its wall.
    pub ring: (f64, usize),
    /// Housing thickness (m), conductivity (W/(m K)), cells through its wall, and its
    /// outside held (K, m of its own material: `λ/h` for a film coefficient `h`) or
    /// adiabatic.
    pub housing: (f64, f64, usize, Option<(f64, f64)>),
}

/// The 3-D thermal model of a floating ring.
#[derive(Clone, Debug)]
pub struct RingModel {
    /// Layers across each gap.
    pub nz: usize,
    /// Oil.
    pub oil: Oil,
    /// Fresh oil temperature, K.
    pub supply_temperature: f64,
    /// Carry-over of the grooves, in [0, 1].
    pub carry_over: f64,
    /// Inner film: journal radius and mean clearance, m.
    pub inner: (f64, f64),
    /// Outer film: ring outer radius (its journal) and mean clearance, m.
    pub outer: (f64, f64),
    /// Whether the ring spins (its shell then one cell around).
    pub spinning: bool,
    /// The solids (`None`: adiabatic walls).
    pub solids: Option<RingSolids>,
}

/// A solved ring: each film's view of the one system, the ring's shell.
#[derive(Clone, Debug)]
pub struct RingEnergy {
    /// The inner film (journal: the shaft; bore: the ring's inner surface).
    pub inner: Energy,
    /// The outer film (journal: the ring's outer surface; bore: the housing).
    pub outer: Energy,
    /// The ring, if modelled.
    pub ring: Option<Shell>,
    /// The whole system's heat ledger.
    pub ledger: HeatLedger,
}

struct Layout {
    inner: FilmCells,
    outer: FilmCells,
    shaft: Option<Shaft>,
    ring: Option<Shell>,
    housing: Option<Shell>,
    n: usize,
}

impl RingModel {
    fn layout(&self, fi: &FlowField, fo: &FlowField) -> Layout {
        let inner = FilmCells::new(fi, self.nz, 0);
        let outer = FilmCells::new(fo, self.nz, inner.end);
        let mut next = outer.end;
        let (mut shaft, mut ring, mut housing) = (None, None, None);
        if let Some(s) = &self.solids {
            let rows_i = fi.row_widths();
            let sh = Shaft {
                radius: self.inner.0,
                conductivity: s.shaft.0,
                nr: s.shaft.1,
                rows: rows_i.clone(),
                ends: s.shaft.2,
                offset: next,
            };
            next += sh.len();
            let rg = Shell {
                inner: self.inner.0 + self.inner.1,
                outer: self.outer.0,
                conductivity: s.ring.0,
                nt: if self.spinning { 1 } else { fi.nx },
                nr: s.ring.1,
                rows: rows_i,
                outside: None,
                offset: next,
            };
            next += rg.len();
            let inner_h = self.outer.0 + self.outer.1;
            let hs = Shell {
                inner: inner_h,
                outer: inner_h + s.housing.0,
                conductivity: s.housing.1,
                nt: fo.nx,
                nr: s.housing.2,
                rows: fo.row_widths(),
                outside: s.housing.3,
                offset: next,
            };
            next += hs.len();
            (shaft, ring, housing) = (Some(sh), Some(rg), Some(hs));
        }
        Layout {
            n: next.max(outer.end),
            inner,
            outer,
            shaft,
            ring,
            housing,
        }
    }

    /// The unknowns' starting temperatures: the supply temperature everywhere.
    pub fn start(&self, fi: &FlowField, fo: &FlowField) -> Vec<f64> {
        vec![self.supply_temperature; self.layout(fi, fo).n]
    }

    /// Solves the ring's energy with both films' flows, the layers' viscosities at
    /// `previous` (of [`RingModel::start`]'s layout), with a fresh [`EnergySolver`].
    pub fn solve(
        &self,
        fi: &FlowField,
        fo: &FlowField,
        previous: &[f64],
    ) -> Result<RingEnergy, SimError> {
        self.solve_with(&mut EnergySolver::new(), fi, fo, previous)
    }

    /// [`RingModel::solve`] with `solver`, kept by the caller between the solves of a
    /// fixed-point iteration, started from `previous`.
    pub fn solve_with(
        &self,
        solver: &mut EnergySolver,
        fi: &FlowField,
        fo: &FlowField,
        previous: &[f64],
    ) -> Result<RingEnergy, SimError> {
        self.solve_released(solver, fi, fo, previous, None)
    }

    /// [`RingModel::solve_with`] with the films' dissipation released at the temperatures
    /// `released_at` (of the same layout) and following the solved ones
    /// ([`JournalModel::solve_released`](super::JournalModel::solve_released)).
    pub fn solve_released(
        &self,
        solver: &mut EnergySolver,
        fi: &FlowField,
        fo: &FlowField,
        previous: &[f64],
        released_at: Option<&[f64]>,
    ) -> Result<RingEnergy, SimError> {
        let l = self.layout(fi, fo);
        fi.check("inner film")?;
        fo.check("outer film")?;
        if released_at.is_some_and(|r| r.len() != l.n) {
            return Err(SimError::Numerics(format!(
                "ring energy system: release temperatures for {} unknowns, not {}",
                released_at.map_or(0, <[f64]>::len),
                l.n
            )));
        }
        if previous.len() != l.n {
            return Err(SimError::Numerics(format!(
                "ring energy system: {} starting temperatures for {} unknowns",
                previous.len(),
                l.n
            )));
        }
        let mut sys = Assembly::new(l.n);
        let (ni, no) = (fi.nx * fi.ny, fo.nx * fo.ny);
        // The walls' solid cells and resistances per film node.
        let (mut sj, mut rj, mut rb, mut rrb) = (vec![], vec![], vec![], vec![]);
        let (mut oj, mut roj, mut ob, mut rob) = (vec![], vec![], vec![], vec![]);
        if let (Some(sh), Some(rg), Some(hs)) = (&l.shaft, &l.ring, &l.housing) {
            sj = (0..ni).map(|m| sh.surface(m % fi.ny)).collect();
            rj = vec![sh.surface_resistance(); ni];
            rb = (0..ni)
                .map(|m| rg.cell(rg.around(m / fi.ny, fi.nx), m % fi.ny, 0))
                .collect();
            rrb = vec![rg.surface_resistance(); ni];
            // The outer film's rows onto the ring's by axial position (centred films).
            let yi = row_centres(fi);
            let yo = row_centres(fo);
            let row_of = |y: f64| {
                yi.iter()
                    .enumerate()
                    .min_by(|a, b| (a.1 - y).abs().total_cmp(&(b.1 - y).abs()))
                    .map_or(0, |(k, _)| k)
            };
            oj = (0..no)
                .map(|m| {
                    rg.cell(
                        rg.around(m / fo.ny, fo.nx),
                        row_of(yo[m % fo.ny]),
                        rg.nr - 1,
                    )
                })
                .collect();
            roj = vec![rg.surface_resistance(); no];
            ob = (0..no)
                .map(|m| hs.cell(hs.around(m / fo.ny, fo.nx), m % fo.ny, 0))
                .collect();
            rob = vec![hs.surface_resistance(); no];
        }
        let solid =
            |node: &'_ [usize], res: &'_ [f64]| -> bool { !node.is_empty() && !res.is_empty() };
        let wall = |node, res| {
            if solid(node, res) {
                Wall::Solid {
                    node,
                    resistance: res,
                }
            } else {
                Wall::Adiabatic
            }
        };
        let input = |flow, journal, bore| FilmInput {
            flow,
            oil: &self.oil,
            previous,
            supply_temperature: self.supply_temperature,
            carry_over: self.carry_over,
            journal,
            bore,
            released_at,
        };
        sys.tag = 0;
        film::assemble(
            &mut sys,
            &l.inner,
            &input(fi, wall(&sj, &rj), wall(&rb, &rrb)),
        );
        sys.tag = 1;
        film::assemble(
            &mut sys,
            &l.outer,
            &input(fo, wall(&oj, &roj), wall(&ob, &rob)),
        );
        sys.tag = 2;
        for s in l.shaft.iter() {
            s.assemble(&mut sys);
        }
        for s in l.ring.iter().chain(l.housing.iter()) {
            s.assemble(&mut sys);
        }
        let temperature = sys.solve_with(solver, Some(previous))?;
        let ledger = sys.audit(&temperature);
        // Each film's own ledger: its oil's exits and its heat; what it does not carry away
        // it gives its walls.
        let part = |tag: usize| {
            let mut p = sys.audit_part(&temperature, tag);
            p.fixed = p.sources - p.to_oil();
            p
        };
        let view = |cells: FilmCells, shaft, journal_shell, shell, tag| Energy {
            cells,
            shaft,
            journal_shell,
            shell,
            temperature: temperature.clone(),
            ledger: part(tag),
            journal_plate: None,
            bore_plate: None,
            journal_fixed: None,
            bore_fixed: None,
        };
        Ok(RingEnergy {
            inner: view(l.inner, l.shaft, None, l.ring.clone(), 0),
            outer: view(l.outer, None, l.ring.clone(), l.housing, 1),
            ring: l.ring,
            ledger,
        })
    }
}

/// Axial position of each row's centre of a film, m, from its middle.
fn row_centres(f: &FlowField) -> Vec<f64> {
    let w = f.row_widths();
    let total: f64 = w.iter().sum();
    let mut y = -0.5 * total;
    w.iter()
        .map(|&wj| {
            let c = y + 0.5 * wj;
            y += wj;
            c
        })
        .collect()
}

impl RingEnergy {
    /// The ring's mean temperature, K (by volume; `None` without solids).
    pub fn ring_temperature(&self) -> Option<f64> {
        self.ring.as_ref().map(|r| r.mean(&self.inner.temperature))
    }
}
