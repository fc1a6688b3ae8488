//! [`FlowField`]: a converged film's face flows and node values on the host, the energy
//! equation's convection and dissipation input (the kernel's [`FilmFluxes`] at any grid).

use crate::SimError;
use whirl_kernel::{Field, FilmFluxes, NodeKind};

/// A converged film's flows on the host (the kernel's [`FilmFluxes`] at any grid, node
/// `n = i·ny + j`), with the node viscosities the solve used. Units as [`FilmFluxes`].
#[derive(Clone, Debug, Default)]
pub struct FlowField {
    /// Cells around.
    pub nx: usize,
    /// Nodes across.
    pub ny: usize,
    /// Poiseuille flow through the x-face (to `i + 1`), m³/s.
    pub poiseuille_x: Vec<f64>,
    /// Couette flow through the x-face, m³/s.
    pub couette_x: Vec<f64>,
    /// Pressure drop across the x-face, Pa.
    pub drop_x: Vec<f64>,
    /// Flow through the y-face (to `j + 1`), m³/s.
    pub flow_y: Vec<f64>,
    /// Pressure drop across the y-face, Pa.
    pub drop_y: Vec<f64>,
    /// Poiseuille conductance of the x-face, m³/(s Pa).
    pub conductance_x: Vec<f64>,
    /// Poiseuille conductance of the y-face, m³/(s Pa).
    pub conductance_y: Vec<f64>,
    /// Rate of change of the node's lubricant content, m³/s.
    pub storage: Vec<f64>,
    /// Inflow from a connecting channel, m³/s.
    pub channel: Vec<f64>,
    /// Lubricant fraction.
    pub fraction: Vec<f64>,
    /// Share of the full-film shear the node carries.
    pub shear_fraction: Vec<f64>,
    /// Gap, m.
    pub gap: Vec<f64>,
    /// Node area, m².
    pub area: Vec<f64>,
    /// Node kinds.
    pub kind: Vec<NodeKind>,
    /// Circumferential spacing of each row, m.
    pub dx: Vec<f64>,
    /// Axial spacing, m.
    pub dy: f64,
    /// Journal surface speed of each row, m/s.
    pub journal_speed: Vec<f64>,
    /// Bore surface speed of each row, m/s.
    pub bore_speed: Vec<f64>,
    /// Node viscosity of the solve, Pa s.
    pub viscosity: Vec<f64>,
    /// Each node's dissipation, W ([`FlowField::node_dissipation`] of the solve; a time
    /// mean of fields keeps the mean of the products, not the product of the means).
    pub dissipation: Vec<f64>,
}

impl FlowField {
    /// The host copy of `f`, with the node viscosities `eta` (Pa s) the solve used.
    pub fn of<const NX: usize, const NY: usize>(
        f: &FilmFluxes<f64, NX, NY>,
        eta: impl Fn(usize, usize) -> f64,
    ) -> Self {
        let flat = |a: &Field<f64, NX, NY>| a.iter().flatten().copied().collect::<Vec<_>>();
        let mut field = Self {
            nx: NX,
            ny: NY,
            poiseuille_x: flat(&f.poiseuille_x),
            couette_x: flat(&f.couette_x),
            drop_x: flat(&f.drop_x),
            flow_y: flat(&f.flow_y),
            drop_y: flat(&f.drop_y),
            conductance_x: flat(&f.conductance_x),
            conductance_y: flat(&f.conductance_y),
            storage: flat(&f.storage),
            channel: flat(&f.channel),
            fraction: flat(&f.fraction),
            shear_fraction: flat(&f.shear_fraction),
            gap: flat(&f.gap),
            area: flat(&f.area),
            kind: f.kind.iter().flatten().copied().collect(),
            dx: f.dx.to_vec(),
            dy: f.dy,
            journal_speed: f.journal_speed.to_vec(),
            bore_speed: f.bore_speed.to_vec(),
            viscosity: (0..NX)
                .flat_map(|i| (0..NY).map(move |j| (i, j)))
                .map(|(i, j)| eta(i, j))
                .collect(),
            dissipation: Vec::new(),
        };
        field.dissipation = field.node_dissipation();
        field
    }

    /// The node, face and row values, for the weighted sums of a time mean (with `dy`).
    fn values(&self) -> [&Vec<f64>; 18] {
        [
            &self.poiseuille_x,
            &self.couette_x,
            &self.drop_x,
            &self.flow_y,
            &self.drop_y,
            &self.conductance_x,
            &self.conductance_y,
            &self.storage,
            &self.channel,
            &self.fraction,
            &self.shear_fraction,
            &self.gap,
            &self.area,
            &self.dx,
            &self.journal_speed,
            &self.bore_speed,
            &self.viscosity,
            &self.dissipation,
        ]
    }

    /// [`FlowField::values`], mutable.
    fn values_mut(&mut self) -> [&mut Vec<f64>; 18] {
        [
            &mut self.poiseuille_x,
            &mut self.couette_x,
            &mut self.drop_x,
            &mut self.flow_y,
            &mut self.drop_y,
            &mut self.conductance_x,
            &mut self.conductance_y,
            &mut self.storage,
            &mut self.channel,
            &mut self.fraction,
            &mut self.shear_fraction,
            &mut self.gap,
            &mut self.area,
            &mut self.dx,
            &mut self.journal_speed,
            &mut self.bore_speed,
            &mut self.viscosity,
            &mut self.dissipation,
        ]
    }

    /// `self += w · other` for a time mean of the flows of one film (`other` on the same
    /// grid; its node kinds are taken). The flows are linear in the weights, so every node's
    /// balance holds for the mean as it held for each field.
    pub fn add_scaled(&mut self, other: &FlowField, w: f64) -> Result<(), SimError> {
        if (self.nx, self.ny) != (other.nx, other.ny) {
            return Err(SimError::Numerics(format!(
                "flow field mean: a {} x {} field added to a {} x {} one",
                other.nx, other.ny, self.nx, self.ny
            )));
        }
        for (mine, theirs) in self.values_mut().into_iter().zip(other.values()) {
            for (a, b) in mine.iter_mut().zip(theirs.iter()) {
                *a += w * b;
            }
        }
        self.dy += w * other.dy;
        self.kind.clone_from(&other.kind);
        Ok(())
    }

    /// Checks that every value has its grid's length (`what` names the film).
    pub fn check(&self, what: &str) -> Result<(), SimError> {
        let (nn, ny) = (self.nx * self.ny, self.ny);
        let rows = [&self.dx, &self.journal_speed, &self.bore_speed];
        let bad = self.values().iter().any(|v| {
            let row = rows.iter().any(|r| std::ptr::eq(*r, *v));
            v.len() != if row { ny } else { nn }
        }) || self.kind.len() != nn;
        if bad {
            return Err(SimError::Numerics(format!(
                "{what}: a flow field whose values do not all have its {} x {} grid's length",
                self.nx, self.ny
            )));
        }
        Ok(())
    }

    /// Every value times `w` (a time mean's sum divided by its interval).
    pub fn scale(&mut self, w: f64) {
        for v in self.values_mut() {
            v.iter_mut().for_each(|a| *a *= w);
        }
        self.dy *= w;
    }

    /// A field of this one's grid and kinds with every value zero (a time mean's start).
    pub fn zeroed(&self) -> Self {
        let mut z = self.clone();
        z.scale(0.0);
        z
    }

    /// Axial length of each row's cells, m (the rows' shares of the width).
    pub fn row_widths(&self) -> Vec<f64> {
        (0..self.ny).map(|j| self.area[j] / self.dx[j]).collect()
    }

    /// Each node's dissipation, W: the kernel's terms ([`whirl_kernel::FilmOutput::dissipation`]
    /// node by node): the Couette shear `η F_s (u_H − u_S)²/h` over the node's area and half
    /// the Poiseuille work `g Δp²` of each face beside it.
    pub fn node_dissipation(&self) -> Vec<f64> {
        let (nx, ny) = (self.nx, self.ny);
        let mut d = vec![0.0; nx * ny];
        for i in 0..nx {
            let ie = (i + 1) % nx;
            for j in 0..ny {
                let n = i * ny + j;
                let du = self.bore_speed[j] - self.journal_speed[j];
                d[n] += self.viscosity[n] * self.shear_fraction[n] * du * du / self.gap[n]
                    * self.area[n];
                let px = self.conductance_x[n] * self.drop_x[n].powi(2);
                d[n] += 0.5 * px;
                d[ie * ny + j] += 0.5 * px;
                if j + 1 < ny {
                    let py = self.conductance_y[n] * self.drop_y[n].powi(2);
                    d[n] += 0.5 * py;
                    d[n + 1] += 0.5 * py;
                }
            }
        }
        d
    }
}
