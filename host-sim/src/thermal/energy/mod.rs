//! The 3-D thermal model of a film (physics notes §5, the seed's S 24-30): the energy
//! equation on the film's grid times `nz` layers across the gap, coupled to heat conduction
//! in the solids around it (conjugate: the oil sticks to the walls, so the walls' heat
//! flux is conduction, no film coefficient), one sparse linear system ([`EnergySolver`]).
//!
//! # The film's cells
//!
//! Each node of the kernel's grid is a column of `nz` layers of equal thickness `h/nz`;
//! each cell is a finite volume of the steady energy equation (the quasi-static thermal
//! state of the seed, solved on its thermal step):
//!
//! - **convection** of the kernel's own face flows ([`FlowField`], from
//!   [`whirl_kernel::Journal::fluxes_in`]), each face's Poiseuille and Couette flow split over
//!   the layers by the velocity profiles across the gap with the viscosity varying across
//!   it (S 25-29, `profile.rs`), upwind per layer (a layer's flow may run against the
//!   others': back-flow at a film's inlet is upwinded like any other);
//! - the **flow across the gap** (the seed leaves it out): each layer's continuity closed
//!   by the flow to the layer above, so every cell conserves mass exactly and the upwind
//!   scheme is conservative and bounded; the storage of a column (its content changing
//!   with its gap, split over its layers in proportion) closes the column's balance;
//! - **conduction** across the gap and along each layer, at the effective conductivity
//!   `F λ` of a partly filled gap (oil streamers between the walls, the gas insulating);
//! - the **dissipation** of the kernel's film (Couette shear per node, the Poiseuille work
//!   per face, split half to each side: the same total as the film's
//!   [`whirl_kernel::FilmOutput::dissipation`], so the heat is the friction power the rotor
//!   feels), spread over the column's layers by the local shear `η (∂u/∂z)²`;
//! - **grooves** (the kernel's supply nodes, grouped into connected grooves): one perfectly
//!   mixed temperature each, with fresh oil at the supply temperature making up what the
//!   groove sends into the film beyond the share `carry_over` of the hot oil that flows
//!   back into it (the lumped model's key, same meaning; the rest spills); a connecting
//!   channel's oil enters its mouth's column at the supply temperature;
//! - **edges**: no conduction across them (adiabatic, physics notes §5); oil that leaves
//!   takes its cell's temperature, oil drawn in enters at the supply temperature.
//!
//! # Walls and solids
//!
//! Each wall of a film is adiabatic, at a fixed temperature, or a solid's surface: the
//! shaft (rotationally symmetric, [`solids::Shaft`]: its surface cell of each axial row
//! takes the heat of every column of that row, the spinning shaft averaging it around),
//! or a shell ([`solids::Shell`]: bushing, ring, housing, 3-D). The link from a film's wall
//! cell to a solid's surface cell is the series of their half cells.
//!
//! # Viscosity back to the film
//!
//! The kernel's film takes one viscosity per node: the layers' viscosities averaged across
//! the gap (the seed's advice: the viscosity, not the temperature, so the strong
//! dependence is not understated), and the mean temperature for the gas solubility
//! ([`whirl_kernel::Workspace::set_viscosity_field`]). The caller iterates film solve →
//! energy solve → viscosity field (Picard, relaxed) to the fixed point.
//!
//! # Conservation
//!
//! Every flow between two cells appears in both rows with opposite signs; what crosses the
//! system's boundary (edges, grooves, channels, storage, prescribed temperatures) is
//! recorded as it is assembled ([`sparse::HeatLedger`]), so the solved system's heat
//! released and heat leaving can be compared: [`Energy::ledger`].
//!
//! Layer: uses the kernel and faer; used by [`crate::thermal`]'s 3-D statics.

mod film;
mod flow;
mod profile;
mod ring;
mod solids;
mod solver;
mod sparse;
#[cfg(test)]
mod tests;

pub use film::FilmCells;
pub use flow::FlowField;
pub use ring::{RingEnergy, RingModel, RingSolids};
pub use solids::{Plate, Shaft, Shell};
pub use solver::{EnergySolver, SolveStats};
pub use sparse::HeatLedger;

use crate::SimError;
use sparse::Assembly;
use whirl_kernel::Viscosity;

/// The oil's properties for the energy equation.
#[derive(Clone, Copy, Debug)]
pub struct Oil {
    /// Density, kg/m³.
    pub density: f64,
    /// Specific heat, J/(kg K).
    pub specific_heat: f64,
    /// Thermal conductivity, W/(m K).
    pub conductivity: f64,
    /// Viscosity law.
    pub viscosity: Viscosity<f64>,
}

/// A film's wall (ζ = 0: the journal; ζ = 1: the bore).
#[derive(Clone, Copy, Debug)]
pub enum Wall<'a> {
    /// No heat through it.
    Adiabatic,
    /// At a fixed temperature, K.
    Fixed(f64),
    /// A solid's surface: for each film node, the solid cell it touches and that cell's
    /// half resistance towards the surface (m² K/W).
    Solid {
        /// Solid cell of each film node.
        node: &'a [usize],
        /// Its resistance, m² K/W.
        resistance: &'a [f64],
    },
}

/// What is on one side of a journal film.
#[derive(Clone, Debug)]
pub enum Side {
    /// An adiabatic wall.
    Adiabatic,
    /// A wall at a fixed temperature, K.
    Fixed(f64),
    /// The shaft ([`Shaft`]; its radius the film's): conductivity W/(m K), radial cells,
    /// and the shaft temperature beyond the film's edges with its distance, (K, m).
    Shaft {
        /// W/(m K).
        conductivity: f64,
        /// Radial cells.
        nr: usize,
        /// (K, m), or adiabatic ends.
        ends: Option<(f64, f64)>,
    },
    /// A shell (bushing, housing) outside the bore: wall thickness (m), conductivity
    /// W/(m K), cells through the wall, and the temperature outside with its distance.
    Shell {
        /// Wall thickness, m.
        thickness: f64,
        /// W/(m K).
        conductivity: f64,
        /// Cells through the wall.
        nr: usize,
        /// (K, m), or adiabatic outside.
        outside: Option<(f64, f64)>,
    },
    /// A flat plate behind a thrust face's film ([`Plate`]: the runner on the journal's
    /// side, the pads on the bore's): thickness (m), conductivity W/(m K), cells through it,
    /// whether it spins (one cell around per row: the runner), and the temperature held
    /// behind its back with its distance.
    Plate {
        /// Thickness, m.
        thickness: f64,
        /// W/(m K).
        conductivity: f64,
        /// Cells through the plate.
        nz: usize,
        /// Spins under the film (the runner): each row's heat averaged around.
        spins: bool,
        /// (K, m), or an adiabatic back.
        back: Option<(f64, f64)>,
    },
}

/// The 3-D thermal model of one journal film between its two sides.
#[derive(Clone, Debug)]
pub struct JournalModel {
    /// Layers across the gap.
    pub nz: usize,
    /// Oil.
    pub oil: Oil,
    /// Fresh oil temperature, K.
    pub supply_temperature: f64,
    /// Carry-over of the grooves, in [0, 1].
    pub carry_over: f64,
    /// Journal radius, m.
    pub radius: f64,
    /// Mean clearance, m (the bore's radius is `radius + clearance`).
    pub clearance: f64,
    /// The journal's side.
    pub journal: Side,
    /// The bore's side.
    pub bore: Side,
}

/// Where a [`JournalModel`]'s unknowns sit: the film's cells, then its solids.
struct Layout {
    cells: FilmCells,
    shaft: Option<Shaft>,
    shell: Option<Shell>,
    journal_plate: Option<Plate>,
    bore_plate: Option<Plate>,
    /// Number of unknowns.
    end: usize,
}

/// A solved energy system of one film and its solids.
#[derive(Clone, Debug)]
pub struct Energy {
    /// The film's layout.
    pub cells: FilmCells,
    /// The shaft, if modelled.
    pub shaft: Option<Shaft>,
    /// The shell whose outer surface is the film's journal (a ring's, for its outer film).
    pub journal_shell: Option<Shell>,
    /// The shell around the bore, if modelled.
    pub shell: Option<Shell>,
    /// The plate on the journal's side (a thrust face's runner), if modelled.
    pub journal_plate: Option<Plate>,
    /// The plate on the bore's side (a thrust face's pads), if modelled.
    pub bore_plate: Option<Plate>,
    /// Every unknown's temperature, K.
    pub temperature: Vec<f64>,
    /// Where the heat went.
    pub ledger: HeatLedger,
    /// The journal wall's fixed temperature, if fixed.
    journal_fixed: Option<f64>,
    /// The bore wall's fixed temperature, if fixed.
    bore_fixed: Option<f64>,
}

impl JournalModel {
    /// The unknowns' starting temperatures for `flow`: the supply temperature everywhere.
    pub fn start(&self, flow: &FlowField) -> Vec<f64> {
        vec![self.supply_temperature; self.layout(flow).end]
    }

    fn layout(&self, flow: &FlowField) -> Layout {
        let cells = FilmCells::new(flow, self.nz, 0);
        let rows = flow.row_widths();
        let mut next = cells.end;
        let plate = |side: &Side, next: &mut usize| match side {
            Side::Plate {
                thickness,
                conductivity,
                nz,
                spins,
                back,
            } => {
                let p = Plate {
                    thickness: *thickness,
                    conductivity: *conductivity,
                    nt: if *spins { 1 } else { flow.nx },
                    nx: flow.nx,
                    nz: *nz,
                    arcs: flow.dx.clone(),
                    rows: rows.clone(),
                    back: *back,
                    offset: *next,
                };
                *next += p.len();
                Some(p)
            }
            _ => None,
        };
        let journal_plate = plate(&self.journal, &mut next);
        let bore_plate = plate(&self.bore, &mut next);
        let shaft = match &self.journal {
            Side::Shaft {
                conductivity,
                nr,
                ends,
            } => {
                let s = Shaft {
                    radius: self.radius,
                    conductivity: *conductivity,
                    nr: *nr,
                    rows: rows.clone(),
                    ends: *ends,
                    offset: next,
                };
                next += s.len();
                Some(s)
            }
            _ => None,
        };
        let shell = match &self.bore {
            Side::Shell {
                thickness,
                conductivity,
                nr,
                outside,
            } => {
                let inner = self.radius + self.clearance;
                let s = Shell {
                    inner,
                    outer: inner + thickness,
                    conductivity: *conductivity,
                    nt: flow.nx,
                    nr: *nr,
                    rows,
                    outside: *outside,
                    offset: next,
                };
                next += s.len();
                Some(s)
            }
            _ => None,
        };
        Layout {
            cells,
            shaft,
            shell,
            journal_plate,
            bore_plate,
            end: next,
        }
    }

    /// Solves the energy of `flow`'s film with the layers' viscosities at `previous` (a
    /// vector of [`JournalModel::start`]'s layout: the last iterate), with a fresh
    /// [`EnergySolver`] (a fixed-point iteration keeps one: [`JournalModel::solve_with`]).
    pub fn solve(&self, flow: &FlowField, previous: &[f64]) -> Result<Energy, SimError> {
        self.solve_with(&mut EnergySolver::new(), flow, previous)
    }

    /// [`JournalModel::solve`] with `solver`, kept by the caller between the solves of a
    /// fixed-point iteration (its pattern is reused while the system's entries stay where
    /// they were), the solve started from `previous`.
    pub fn solve_with(
        &self,
        solver: &mut EnergySolver,
        flow: &FlowField,
        previous: &[f64],
    ) -> Result<Energy, SimError> {
        self.solve_released(solver, flow, previous, None)
    }

    /// [`JournalModel::solve_with`] with the film's dissipation released when its cells
    /// were at `released_at` (K, of the same layout; `None`: as given) and following the
    /// solved temperatures: each cell's heat `q η(T)/η(T_released)` (the shear dissipation
    /// `η (∂u/∂z)²` at the flows' shear rates), linearised at `previous`, implicit in the
    /// system. A thermal update at fixed motion is then a Newton step of its balance, which
    /// a lagged dissipation would overshoot once `β ΔT` exceeds 1 (`β = −d ln η/dT`, `ΔT` the
    /// rise).
    pub fn solve_released(
        &self,
        solver: &mut EnergySolver,
        flow: &FlowField,
        previous: &[f64],
        released_at: Option<&[f64]>,
    ) -> Result<Energy, SimError> {
        flow.check("film")?;
        let Layout {
            cells,
            shaft,
            shell,
            journal_plate,
            bore_plate,
            end: n,
        } = self.layout(flow);
        if previous.len() != n || released_at.is_some_and(|r| r.len() != n) {
            return Err(SimError::Numerics(format!(
                "energy system: {} starting and {} release temperatures for {n} unknowns",
                previous.len(),
                released_at.map_or(n, <[f64]>::len)
            )));
        }
        let nn = flow.nx * flow.ny;
        let mut sys = Assembly::new(n);
        let (jn, jr) = match &shaft {
            Some(s) => (
                (0..nn).map(|m| s.surface(m % flow.ny)).collect(),
                vec![s.surface_resistance(); nn],
            ),
            None => (Vec::new(), Vec::new()),
        };
        let (bn, br) = match &shell {
            Some(s) => (
                (0..nn)
                    .map(|m| s.cell(s.around(m / flow.ny, flow.nx), m % flow.ny, 0))
                    .collect(),
                vec![s.surface_resistance(); nn],
            ),
            None => (Vec::new(), Vec::new()),
        };
        let (jn, jr) = match &journal_plate {
            Some(p) => (
                (0..nn).map(|m| p.cell(0, m % flow.ny, 0)).collect(),
                vec![p.surface_resistance(); nn],
            ),
            None => (jn, jr),
        };
        let (bn, br) = match &bore_plate {
            Some(p) => (
                (0..nn)
                    .map(|m| p.cell(p.around(m / flow.ny), m % flow.ny, 0))
                    .collect(),
                vec![p.surface_resistance(); nn],
            ),
            None => (bn, br),
        };
        let journal = match &self.journal {
            Side::Shaft { .. } | Side::Plate { .. } => Wall::Solid {
                node: &jn,
                resistance: &jr,
            },
            Side::Fixed(t) => Wall::Fixed(*t),
            _ => Wall::Adiabatic,
        };
        let bore = match &self.bore {
            Side::Shell { .. } | Side::Plate { .. } => Wall::Solid {
                node: &bn,
                resistance: &br,
            },
            Side::Fixed(t) => Wall::Fixed(*t),
            _ => Wall::Adiabatic,
        };
        film::assemble(
            &mut sys,
            &cells,
            &film::FilmInput {
                flow,
                oil: &self.oil,
                previous,
                supply_temperature: self.supply_temperature,
                carry_over: self.carry_over,
                journal,
                bore,
                released_at,
            },
        );
        if let Some(s) = &shaft {
            s.assemble(&mut sys);
        }
        if let Some(s) = &shell {
            s.assemble(&mut sys);
        }
        for p in journal_plate.iter().chain(&bore_plate) {
            p.assemble(&mut sys);
        }
        let temperature = sys.solve_with(solver, Some(previous))?;
        let ledger = sys.audit(&temperature);
        let fixed = |s: &Side| match s {
            Side::Fixed(t) => Some(*t),
            _ => None,
        };
        Ok(Energy {
            cells,
            shaft,
            journal_shell: None,
            shell,
            journal_plate,
            bore_plate,
            temperature,
            ledger,
            journal_fixed: fixed(&self.journal),
            bore_fixed: fixed(&self.bore),
        })
    }
}

impl Energy {
    /// Temperature of node `n`'s layer `k`, K.
    pub fn cell(&self, n: usize, k: usize) -> f64 {
        self.temperature[self.cells.cell(n, k)]
    }

    /// Mean temperature across the gap of node `n`, K.
    pub fn node_mean(&self, n: usize) -> f64 {
        let nz = self.cells.nz;
        (0..nz).map(|k| self.cell(n, k)).sum::<f64>() / nz as f64
    }

    /// The node's viscosity for the Reynolds equation: the layers' viscosities averaged
    /// across the gap, Pa s.
    pub fn node_viscosity(&self, oil: &Oil, n: usize) -> f64 {
        let nz = self.cells.nz;
        (0..nz)
            .map(|k| oil.viscosity.at(self.cell(n, k)))
            .sum::<f64>()
            / nz as f64
    }

    /// Hottest oil, K.
    pub fn max_oil(&self) -> f64 {
        let n = self.cells.nx * self.cells.ny;
        (0..n)
            .flat_map(|m| (0..self.cells.nz).map(move |k| (m, k)))
            .map(|(m, k)| self.cell(m, k))
            .fold(f64::MIN, f64::max)
    }

    /// Area-weighted mean of the film's oil, K.
    pub fn mean_oil(&self, flow: &FlowField) -> f64 {
        let n = flow.nx * flow.ny;
        let a: f64 = flow.area.iter().sum();
        (0..n)
            .map(|m| self.node_mean(m) * flow.area[m])
            .sum::<f64>()
            / a
    }

    /// Mean temperature of the journal's surface, K: the shaft's surface cells, a fixed
    /// wall's temperature, or (adiabatic) the oil on it.
    pub fn journal_surface(&self, flow: &FlowField) -> f64 {
        if let Some(s) = &self.shaft {
            return s.surface_mean(&self.temperature);
        }
        if let Some(s) = &self.journal_shell {
            return s.surface_mean(&self.temperature, true);
        }
        if let Some(p) = &self.journal_plate {
            return p.surface_mean(&self.temperature);
        }
        self.journal_fixed
            .unwrap_or_else(|| self.layer_mean(flow, 0))
    }

    /// Mean temperature of the bore's surface, K.
    pub fn bore_surface(&self, flow: &FlowField) -> f64 {
        if let Some(s) = &self.shell {
            return s.surface_mean(&self.temperature, false);
        }
        if let Some(p) = &self.bore_plate {
            return p.surface_mean(&self.temperature);
        }
        self.bore_fixed
            .unwrap_or_else(|| self.layer_mean(flow, self.cells.nz - 1))
    }

    fn layer_mean(&self, flow: &FlowField, k: usize) -> f64 {
        let n = flow.nx * flow.ny;
        let a: f64 = flow.area.iter().sum();
        (0..n).map(|m| self.cell(m, k) * flow.area[m]).sum::<f64>() / a
    }

    /// Mean temperature of the groove oil, K (`None` without grooves).
    pub fn groove_mean(&self) -> Option<f64> {
        let g = &self.cells.grooves;
        (!g.is_empty())
            .then(|| g.iter().map(|&u| self.temperature[u]).sum::<f64>() / g.len() as f64)
    }

    /// The bore's wall temperature around row `j` (one per column, K): at its surface (the
    /// series link of the film's wall layer and the shell's first cell) and `depth` (m) below
    /// it (linear between the surface and the cells' centres, as a thermocouple in the bush
    /// reads it). `None` without a shell.
    pub fn bore_wall(
        &self,
        flow: &FlowField,
        oil: &Oil,
        j: usize,
        depth: f64,
    ) -> Option<Vec<(f64, f64)>> {
        let s = self.shell.as_ref()?;
        let (nx, ny, nz) = (self.cells.nx, self.cells.ny, self.cells.nz);
        let dr = (s.outer - s.inner) / s.nr as f64;
        let rs = s.surface_resistance();
        Some(
            (0..nx)
                .map(|i| {
                    let n = i * ny + j;
                    let (tf, rf) = match self.cells.column[n] {
                        Some(_) => {
                            let lam = oil.conductivity * flow.fraction[n].clamp(0.0, 1.0);
                            (
                                self.cell(n, nz - 1),
                                0.5 * flow.gap[n] / nz as f64 / lam.max(f64::MIN_POSITIVE),
                            )
                        }
                        None => (self.cell(n, 0), 0.5 * flow.gap[n] / oil.conductivity),
                    };
                    let it = s.around(i, nx);
                    let tc = self.temperature[s.cell(it, j, 0)];
                    let surface = (tf / rf + tc / rs) / (1.0 / rf + 1.0 / rs);
                    // Centres at (m + ½) Δr below the surface.
                    let at = if depth <= 0.5 * dr {
                        surface + (tc - surface) * depth / (0.5 * dr)
                    } else {
                        let x = depth / dr - 0.5;
                        let m = (x.floor() as usize).min(s.nr - 1);
                        let m1 = (m + 1).min(s.nr - 1);
                        let w = (x - m as f64).clamp(0.0, 1.0);
                        let a = self.temperature[s.cell(it, j, m)];
                        let b = self.temperature[s.cell(it, j, m1)];
                        a + (b - a) * w
                    };
                    (surface, at)
                })
                .collect(),
        )
    }

    /// The node viscosity and temperature fields for the kernel (row-major `nx·ny`).
    pub fn kernel_fields(&self, oil: &Oil) -> (Vec<f64>, Vec<f64>) {
        let n = self.cells.nx * self.cells.ny;
        (
            (0..n).map(|m| self.node_viscosity(oil, m)).collect(),
            (0..n).map(|m| self.node_mean(m)).collect(),
        )
    }
}

/// The lumped model's figures ([`crate::thermal::ThermalReport`]) of a solved film `e` with
/// its flows `flow`: the hottest cell, the area-weighted mean, the grooves' mixed and the
/// edges' outlet temperatures (`supply`, K, without grooves or outflow), the solids' mean
/// surface temperatures, the film's heat to the oil and to its walls, its dissipation, the
/// balance's error and the hot mean clearance `clearance` (m).
pub fn report(
    e: &Energy,
    flow: &FlowField,
    supply: f64,
    clearance: f64,
) -> crate::thermal::ThermalReport {
    let l = &e.ledger;
    crate::thermal::ThermalReport {
        max_temperature_K: e.max_oil(),
        mean_temperature_K: e.mean_oil(flow),
        inlet_temperature_K: e.groove_mean().unwrap_or(supply),
        outlet_temperature_K: l.outlet_temperature().unwrap_or(supply),
        journal_temperature_K: e.journal_surface(flow),
        bore_temperature_K: e.bore_surface(flow),
        heat_to_oil_W: l.to_oil(),
        heat_to_solids_W: l.fixed,
        energy_balance_rel_error: l.rel_error(),
        dissipation_W: l.sources,
        hot_clearance_m: clearance,
    }
}
