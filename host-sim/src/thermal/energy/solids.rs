//! Heat conduction in the solids around the films (S 30): the shaft, rotationally
//! symmetric (r-z: it spins far faster than the heat diffuses around it, so it sees each
//! film's heat averaged around), and bushings, rings and housings as cylindrical shells
//! (r-θ-z), each on the axial rows of the film it carries. Steady finite volumes; the
//! conductance between two cells is the series of their half cells (the harmonic mean of
//! their conductivities where they differ, physics notes §5).

use super::sparse::Assembly;

/// The shaft under a film: `nr` annular cells from the axis to the journal surface on each
/// of the film's axial rows.
#[derive(Clone, Debug)]
pub struct Shaft {
    /// Journal radius, m.
    pub radius: f64,
    /// Thermal conductivity, W/(m K).
    pub conductivity: f64,
    /// Radial cells.
    pub nr: usize,
    /// Axial length of each row's cells, m (the film rows' widths).
    pub rows: Vec<f64>,
    /// Prescribed temperature of the shaft beyond its ends and the distance from the
    /// film's edge where it holds, (K, m); `None`: adiabatic ends.
    pub ends: Option<(f64, f64)>,
    /// First unknown.
    pub offset: usize,
}

impl Shaft {
    /// Number of unknowns.
    pub fn len(&self) -> usize {
        self.nr * self.rows.len()
    }

    /// Whether it has no unknowns.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Unknown of row `j`, radial cell `m` (0 at the axis).
    pub fn cell(&self, j: usize, m: usize) -> usize {
        self.offset + j * self.nr + m
    }

    /// The surface cell of row `j`.
    pub fn surface(&self, j: usize) -> usize {
        self.cell(j, self.nr - 1)
    }

    /// Resistance of a surface cell's outer half, m² K/W.
    pub fn surface_resistance(&self) -> f64 {
        0.5 * self.radius / self.nr as f64 / self.conductivity
    }

    /// Assembles the conduction.
    pub(super) fn assemble(&self, sys: &mut Assembly) {
        let (nr, lam) = (self.nr, self.conductivity);
        let dr = self.radius / nr as f64;
        let ring = |m: usize| std::f64::consts::PI * dr * dr * ((m + 1).pow(2) - m.pow(2)) as f64;
        let ny = self.rows.len();
        for (j, &lj) in self.rows.iter().enumerate() {
            for m in 0..nr {
                if m + 1 < nr {
                    let rf = (m + 1) as f64 * dr;
                    sys.link(
                        self.cell(j, m),
                        self.cell(j, m + 1),
                        lam * std::f64::consts::TAU * rf * lj / dr,
                    );
                }
                if j + 1 < ny {
                    let l = 0.5 * (lj + self.rows[j + 1]);
                    sys.link(self.cell(j, m), self.cell(j + 1, m), lam * ring(m) / l);
                }
            }
        }
        if let Some((t, l)) = self.ends {
            for j in [0, ny - 1] {
                for m in 0..nr {
                    sys.fixed_link(self.cell(j, m), t, lam * ring(m) / (0.5 * self.rows[j] + l));
                }
            }
        }
    }

    /// Mean surface temperature, K (by row length).
    pub fn surface_mean(&self, t: &[f64]) -> f64 {
        let total: f64 = self.rows.iter().sum();
        (0..self.rows.len())
            .map(|j| t[self.surface(j)] * self.rows[j])
            .sum::<f64>()
            / total
    }
}

/// A cylindrical shell (a bushing, ring or housing) around a film: `nt` cells around (1:
/// rotationally symmetric, for a ring that spins), the film's axial rows, `nr` cells
/// through the wall from its inner to its outer radius.
#[derive(Clone, Debug)]
pub struct Shell {
    /// Inner radius, m.
    pub inner: f64,
    /// Outer radius, m.
    pub outer: f64,
    /// Thermal conductivity, W/(m K).
    pub conductivity: f64,
    /// Cells around.
    pub nt: usize,
    /// Cells through the wall.
    pub nr: usize,
    /// Axial length of each row's cells, m.
    pub rows: Vec<f64>,
    /// A prescribed temperature beyond the outer surface and the distance from it where it
    /// holds, (K, m); `None`: the outer surface is left to the caller (another film) or
    /// adiabatic.
    pub outside: Option<(f64, f64)>,
    /// First unknown.
    pub offset: usize,
}

impl Shell {
    /// Number of unknowns.
    pub fn len(&self) -> usize {
        self.nt * self.rows.len() * self.nr
    }

    /// Whether it has no unknowns.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Unknown of cell (around `it`, row `j`, through the wall `m`: 0 at the inner surface).
    pub fn cell(&self, it: usize, j: usize, m: usize) -> usize {
        self.offset + (it * self.rows.len() + j) * self.nr + m
    }

    /// Radial cell thickness, m.
    fn dr(&self) -> f64 {
        (self.outer - self.inner) / self.nr as f64
    }

    /// Resistance of a surface cell's half towards its surface, m² K/W.
    pub fn surface_resistance(&self) -> f64 {
        0.5 * self.dr() / self.conductivity
    }

    /// The cell around of a film column `i` of `nx`.
    pub fn around(&self, i: usize, nx: usize) -> usize {
        if self.nt == 1 { 0 } else { i * self.nt / nx }
    }

    /// Assembles the conduction (and the outside boundary, if prescribed).
    pub(super) fn assemble(&self, sys: &mut Assembly) {
        let (nt, nr, lam) = (self.nt, self.nr, self.conductivity);
        let dr = self.dr();
        let dth = std::f64::consts::TAU / nt as f64;
        let ny = self.rows.len();
        let r = |m: usize| self.inner + (m as f64 + 0.5) * dr;
        for it in 0..nt {
            for (j, &lj) in self.rows.iter().enumerate() {
                for m in 0..nr {
                    let c = self.cell(it, j, m);
                    if m + 1 < nr {
                        let rf = self.inner + (m + 1) as f64 * dr;
                        sys.link(c, self.cell(it, j, m + 1), lam * rf * dth * lj / dr);
                    }
                    if nt > 1 {
                        let n = self.cell((it + 1) % nt, j, m);
                        sys.link(c, n, lam * dr * lj / (r(m) * dth));
                    }
                    if j + 1 < ny {
                        let l = 0.5 * (lj + self.rows[j + 1]);
                        sys.link(c, self.cell(it, j + 1, m), lam * r(m) * dth * dr / l);
                    }
                }
                if let Some((t, l)) = self.outside {
                    let g = lam * self.outer * dth * lj / (0.5 * dr + l);
                    sys.fixed_link(self.cell(it, j, nr - 1), t, g);
                }
            }
        }
    }

    /// Mean temperature of the inner (`outer = false`) or outer surface cells, K.
    pub fn surface_mean(&self, t: &[f64], outer: bool) -> f64 {
        let m = if outer { self.nr - 1 } else { 0 };
        let total: f64 = self.rows.iter().sum::<f64>() * self.nt as f64;
        let mut s = 0.0;
        for it in 0..self.nt {
            for (j, &lj) in self.rows.iter().enumerate() {
                s += t[self.cell(it, j, m)] * lj;
            }
        }
        s / total
    }

    /// Mean temperature of the whole shell, K (by volume).
    pub fn mean(&self, t: &[f64]) -> f64 {
        let dr = self.dr();
        let (mut s, mut v) = (0.0, 0.0);
        for it in 0..self.nt {
            for (j, &lj) in self.rows.iter().enumerate() {
                for m in 0..self.nr {
                    let vol = (self.inner + (m as f64 + 0.5) * dr) * lj;
                    s += t[self.cell(it, j, m)] * vol;
                    v += vol;
                }
            }
        }
        s / v
    }
}

/// A flat plate under (or over) a thrust face's film, on one pad pitch of its polar grid:
/// the runner's collar (`nt = 1`: it spins far faster than the heat diffuses around it, so
/// each radial row's cells see the heat of the whole row, as the shaft sees a journal
/// film's) or the pads' ring (`nt` the film's columns: fixed, 3-D). `nz` cells through its
/// thickness from the film's surface (`m = 0`) to its back, on the film's rows; around, the
/// pitch repeats (every pad alike); the inner and outer rims are adiabatic. The pads' ring is
/// one solid across the feed grooves (the grooves are cut into it). The in-plane metric is
/// the film's own: each row's column arc `arcs[j]` (m, `r_j Δθ`) and radial width `rows[j]`.
#[derive(Clone, Debug)]
pub struct Plate {
    /// Thickness, m.
    pub thickness: f64,
    /// Thermal conductivity, W/(m K).
    pub conductivity: f64,
    /// Cells around the pitch: 1 (spinning) or the film's columns.
    pub nt: usize,
    /// The film's columns over the pitch.
    pub nx: usize,
    /// Cells through the thickness.
    pub nz: usize,
    /// Arc length of one film column on each row, m.
    pub arcs: Vec<f64>,
    /// Radial width of each row's cells, m.
    pub rows: Vec<f64>,
    /// A prescribed temperature behind the back face and the distance from it where it
    /// holds, (K, m); `None`: an adiabatic back.
    pub back: Option<(f64, f64)>,
    /// First unknown.
    pub offset: usize,
}

impl Plate {
    /// Number of unknowns.
    pub fn len(&self) -> usize {
        self.nt * self.rows.len() * self.nz
    }

    /// Whether it has no unknowns.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Unknown of cell (around `it`, row `j`, through the plate `m`: 0 at the film).
    pub fn cell(&self, it: usize, j: usize, m: usize) -> usize {
        self.offset + (it * self.rows.len() + j) * self.nz + m
    }

    /// The plate's cell around of film column `i`.
    pub fn around(&self, i: usize) -> usize {
        if self.nt == 1 {
            0
        } else {
            i * self.nt / self.nx
        }
    }

    fn dz(&self) -> f64 {
        self.thickness / self.nz as f64
    }

    /// Film columns per plate cell around.
    fn columns(&self) -> f64 {
        self.nx as f64 / self.nt as f64
    }

    /// Resistance of a surface cell's half towards the film, m² K/W.
    pub fn surface_resistance(&self) -> f64 {
        0.5 * self.dz() / self.conductivity
    }

    /// Face area of a cell of row `j` towards the film (and through the plate), m².
    fn area(&self, j: usize) -> f64 {
        self.columns() * self.arcs[j] * self.rows[j]
    }

    /// Assembles the conduction (and the back, if prescribed).
    pub(super) fn assemble(&self, sys: &mut Assembly) {
        let (nt, nz, lam) = (self.nt, self.nz, self.conductivity);
        let dz = self.dz();
        let ny = self.rows.len();
        let cols = self.columns();
        for it in 0..nt {
            for j in 0..ny {
                let a = self.area(j);
                for m in 0..nz {
                    let c = self.cell(it, j, m);
                    if m + 1 < nz {
                        sys.link(c, self.cell(it, j, m + 1), lam * a / dz);
                    }
                    if nt > 1 {
                        let n = self.cell((it + 1) % nt, j, m);
                        sys.link(c, n, lam * self.rows[j] * dz / (cols * self.arcs[j]));
                    }
                    if j + 1 < ny {
                        let arc = 0.5 * cols * (self.arcs[j] + self.arcs[j + 1]);
                        let l = 0.5 * (self.rows[j] + self.rows[j + 1]);
                        sys.link(c, self.cell(it, j + 1, m), lam * arc * dz / l);
                    }
                }
                if let Some((t, l)) = self.back {
                    sys.fixed_link(self.cell(it, j, nz - 1), t, lam * a / (0.5 * dz + l));
                }
            }
        }
    }

    /// Mean temperature of the surface cells towards the film, K (by area).
    pub fn surface_mean(&self, t: &[f64]) -> f64 {
        let (mut s, mut w) = (0.0, 0.0);
        for it in 0..self.nt {
            for j in 0..self.rows.len() {
                let a = self.area(j);
                s += t[self.cell(it, j, 0)] * a;
                w += a;
            }
        }
        s / w
    }
}
