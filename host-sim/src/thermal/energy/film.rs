//! One film's cells in the energy system: `nx × ny` columns of `nz` layers, convection by
//! the kernel's face flows split over the layers by the velocity profiles, continuity of
//! each layer closed by the flow across the gap, conduction across the gap and along each
//! layer, the dissipation, the grooves' mixing, the walls.

use super::profile::Profile;
use super::sparse::{Assembly, ExitKind};
use super::{FlowField, Oil, Wall};
use whirl_kernel::NodeKind;

/// Temperature step of the viscosity's logarithmic slope by central differences, K (the
/// laws are smooth on this scale; the slope only sets the linearisation, not the heat).
const VISCOSITY_SLOPE_STEP: f64 = 0.01;

/// Where one film's unknowns sit in the system.
#[derive(Clone, Debug)]
pub struct FilmCells {
    /// Columns around, across and layers across the gap.
    pub nx: usize,
    /// Nodes across the width.
    pub ny: usize,
    /// Layers across the gap.
    pub nz: usize,
    /// First unknown of each node's column (`None`: a groove node, at its groove's
    /// temperature, or an edge node: the film's boundary, whose half cell belongs to its
    /// interior neighbour's column, as the kernel's edge rows are boundary conditions and
    /// not volumes).
    pub column: Vec<Option<usize>>,
    /// The groove of each node (`None`: not a groove node).
    pub groove_of: Vec<Option<usize>>,
    /// The unknown of each groove's mixing temperature.
    pub grooves: Vec<usize>,
    /// One past the film's last unknown.
    pub end: usize,
}

impl FilmCells {
    /// The layout of `flow`'s film with `nz` layers from unknown `offset` on: the supply
    /// nodes grouped into grooves (connected across faces, around the film too), one
    /// mixing unknown each; every other node a column of `nz` cells.
    pub fn new(flow: &FlowField, nz: usize, offset: usize) -> Self {
        let (nx, ny) = (flow.nx, flow.ny);
        let n = nx * ny;
        let mut groove_of = vec![None; n];
        let mut count = 0;
        for start in 0..n {
            if flow.kind[start] != NodeKind::Supply || groove_of[start].is_some() {
                continue;
            }
            let mut stack = vec![start];
            groove_of[start] = Some(count);
            while let Some(m) = stack.pop() {
                let (i, j) = (m / ny, m % ny);
                let mut nb = vec![((i + 1) % nx) * ny + j, ((i + nx - 1) % nx) * ny + j];
                if j + 1 < ny {
                    nb.push(i * ny + j + 1);
                }
                if j > 0 {
                    nb.push(i * ny + j - 1);
                }
                for q in nb {
                    if flow.kind[q] == NodeKind::Supply && groove_of[q].is_none() {
                        groove_of[q] = Some(count);
                        stack.push(q);
                    }
                }
            }
            count += 1;
        }
        let mut next = offset;
        let mut column = vec![None; n];
        for ((c, g), kind) in column.iter_mut().zip(&groove_of).zip(&flow.kind) {
            if g.is_none() && *kind != NodeKind::Edge {
                *c = Some(next);
                next += nz;
            }
        }
        let grooves = (0..count).map(|g| next + g).collect();
        Self {
            nx,
            ny,
            nz,
            column,
            groove_of,
            grooves,
            end: next + count,
        }
    }

    /// The unknown of node `n`'s layer `k` (its groove's for a groove node; an edge node's
    /// interior neighbour's).
    pub fn cell(&self, n: usize, k: usize) -> usize {
        let n = self.owner(n);
        match self.column[n] {
            Some(c) => c + k,
            None => self.grooves[self.groove_of[n].unwrap_or(0)],
        }
    }

    /// The node whose unknowns stand for node `n`: itself, or an edge node's interior
    /// neighbour.
    pub fn owner(&self, n: usize) -> usize {
        let j = n % self.ny;
        if self.column[n].is_none() && self.groove_of[n].is_none() {
            if j == 0 {
                return n + 1;
            }
            if j + 1 == self.ny {
                return n - 1;
            }
        }
        n
    }

    /// Whether node `n` is an edge node (no unknowns of its own).
    pub fn is_edge(&self, n: usize) -> bool {
        self.column[n].is_none() && self.groove_of[n].is_none()
    }
}

/// What the film's assembly is given.
pub struct FilmInput<'a> {
    /// The film's flows.
    pub flow: &'a FlowField,
    /// The oil.
    pub oil: &'a Oil,
    /// Temperatures of the previous iterate for the layers' viscosities, K (indexed by
    /// unknown; the whole system's vector).
    pub previous: &'a [f64],
    /// Temperature of fresh oil (grooves, channels, oil drawn in over an edge), K.
    pub supply_temperature: f64,
    /// Share of the hot oil flowing into a groove that stays and mixes, in [0, 1].
    pub carry_over: f64,
    /// The journal's wall (ζ = 0).
    pub journal: Wall<'a>,
    /// The bore's wall (ζ = 1).
    pub bore: Wall<'a>,
    /// The temperatures (K, indexed by unknown) at which the flows' dissipation was
    /// released, when it is to follow the solved temperatures (each cell's heat scaled by its
    /// viscosity's change, linearised at `previous`); `None`:
    /// the dissipation as given.
    pub released_at: Option<&'a [f64]>,
}

/// The effective conductivity of a node's oil, W/(m K): the liquid's share of the gap
/// conducts (the striated film of a cavitated zone: streamers of oil between the walls,
/// the gas between them taken as insulating).
fn conductivity(oil: &Oil, fraction: f64) -> f64 {
    oil.conductivity * fraction.clamp(0.0, 1.0)
}

/// What a node is to the energy system.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Role {
    /// A column of cells (its first unknown).
    Column(usize),
    /// A groove node (its groove).
    Groove(usize),
    /// An edge node: the boundary.
    Edge,
}

fn role(cells: &FilmCells, n: usize) -> Role {
    match (cells.column[n], cells.groove_of[n]) {
        (Some(c), _) => Role::Column(c),
        (None, Some(g)) => Role::Groove(g),
        _ => Role::Edge,
    }
}

/// Assembles the film into `sys`.
pub fn assemble(sys: &mut Assembly, cells: &FilmCells, input: &FilmInput<'_>) {
    let FilmInput {
        flow,
        oil,
        previous,
        ..
    } = *input;
    let (nx, ny, nz) = (cells.nx, cells.ny, cells.nz);
    let rc = oil.density * oil.specific_heat;
    let c = input.carry_over;
    let ts = input.supply_temperature;
    let idx = |i: usize, j: usize| i * ny + j;
    // Layer viscosities of each node from the previous iterate (an edge node's: its
    // owner's).
    let mut eta = vec![0.0; nx * ny * nz];
    for n in 0..nx * ny {
        for k in 0..nz {
            eta[n * nz + k] = oil.viscosity.at(previous[cells.cell(n, k)]);
        }
    }
    let layers = |n: usize| &eta[n * nz..(n + 1) * nz];
    // Net outflow of each column's cells over its faces (m³/s): the continuity across the
    // gap.
    let mut out = vec![0.0; nx * ny * nz];
    let ng = cells.grooves.len();
    let mut groove_out = vec![0.0; ng];
    let mut groove_in = vec![0.0; ng];
    let mut groove_ext = vec![0.0; ng];
    let mut face_eta = vec![0.0; nz];
    let mut sp = vec![0.0; nz];
    let mut sc = vec![0.0; nz];
    // A face's flows, layer by layer, from node a to node b.
    // Net outflow along the edge strips (the half cells between an edge node and the face
    // to its interior neighbour, lumped into that neighbour's column): what a strip does
    // not pass on along the edge leaves over it (or is drawn in).
    let mut strip_out = vec![0.0; nx * ny * nz];
    let mut face = |sys: &mut Assembly,
                    a: usize,
                    b: usize,
                    poiseuille: f64,
                    couette: f64,
                    speeds: (f64, f64),
                    strip: bool| {
        let (ra, rb) = (role(cells, a), role(cells, b));
        match (ra, rb) {
            (Role::Groove(_), Role::Groove(_)) | (Role::Edge, Role::Edge) => return,
            _ => {}
        }
        for (k, fe) in face_eta.iter_mut().enumerate() {
            *fe = match (ra, rb) {
                (Role::Column(_), Role::Column(_)) => 0.5 * (layers(a)[k] + layers(b)[k]),
                (Role::Column(_), _) => layers(a)[k],
                _ => layers(b)[k],
            };
        }
        let p = Profile::new(&face_eta);
        p.poiseuille_shares(&mut sp);
        p.couette_shares(speeds.0, speeds.1, &mut sc);
        for k in 0..nz {
            let q = sp[k] * poiseuille + sc[k] * couette;
            if q == 0.0 {
                continue;
            }
            let (from, to, rf, rt) = if q > 0.0 {
                (a, b, ra, rb)
            } else {
                (b, a, rb, ra)
            };
            let (q, m) = (q.abs(), rc * q.abs());
            match (rf, rt) {
                (Role::Column(cf), Role::Column(ct)) => {
                    sys.convect(cf + k, ct + k, m);
                    let o = if strip { &mut strip_out } else { &mut out };
                    o[from * nz + k] += q;
                    o[to * nz + k] -= q;
                }
                (Role::Groove(g), Role::Column(ct)) => {
                    let u = cells.grooves[g];
                    groove_out[g] += q;
                    sys.convect(u, ct + k, m);
                    let o = if strip { &mut strip_out } else { &mut out };
                    o[to * nz + k] -= q;
                }
                (Role::Column(cf), Role::Groove(g)) => {
                    let u = cells.grooves[g];
                    groove_in[g] += q;
                    // The carried share mixes in the groove; the rest spills out.
                    sys.add(cf + k, cf + k, m);
                    sys.add(u, cf + k, -c * m);
                    sys.record_out(cf + k, (1.0 - c) * m, ExitKind::Supply);
                    let o = if strip { &mut strip_out } else { &mut out };
                    o[from * nz + k] += q;
                }
                (Role::Column(cf), Role::Edge) => {
                    sys.convect_out(cf + k, m, ExitKind::Edge);
                    out[from * nz + k] += q;
                }
                (Role::Edge, Role::Column(ct)) => {
                    sys.convect_in(ct + k, m, ts, ExitKind::Edge);
                    out[to * nz + k] -= q;
                }
                (Role::Groove(g), Role::Edge) => {
                    groove_out[g] += q;
                    sys.convect_out(cells.grooves[g], m, ExitKind::Edge);
                }
                (Role::Edge, Role::Groove(g)) => {
                    groove_ext[g] += q;
                    sys.convect_in(cells.grooves[g], m, ts, ExitKind::Edge);
                }
                _ => {}
            }
        }
    };
    for i in 0..nx {
        let ie = (i + 1) % nx;
        for j in 0..ny {
            let speeds = (flow.journal_speed[j], flow.bore_speed[j]);
            let n = idx(i, j);
            if cells.is_edge(n) {
                // An edge strip moves along the edge as the row beside it (its share of that
                // row's face flows, by area: the kernel's edge rows are boundary
                // conditions, their own faces balance nothing), between the columns the
                // strip belongs to.
                let o = cells.owner(n);
                let share = flow.area[n] / flow.area[o];
                face(
                    sys,
                    o,
                    cells.owner(idx(ie, j)),
                    share * flow.poiseuille_x[o],
                    share * flow.couette_x[o],
                    speeds,
                    true,
                );
            } else {
                face(
                    sys,
                    n,
                    idx(ie, j),
                    flow.poiseuille_x[n],
                    flow.couette_x[n],
                    speeds,
                    false,
                );
            }
            if j + 1 < ny {
                face(sys, n, idx(i, j + 1), flow.flow_y[n], 0.0, speeds, false);
            }
        }
    }
    // The strips' balance closed over the edge.
    for (cell, &q) in strip_out.iter().enumerate() {
        let n = cell / nz;
        let Some(c0) = cells.column[n] else { continue };
        let u = c0 + cell % nz;
        if q > 0.0 {
            sys.convect_in(u, rc * q, ts, ExitKind::Edge);
        } else if q < 0.0 {
            sys.convect_out(u, -rc * q, ExitKind::Edge);
        }
    }
    // Columns: storage, channels, the flow across the gap.
    let per = 1.0 / nz as f64;
    for n in 0..nx * ny {
        let Some(c0) = cells.column[n] else { continue };
        let cell_out = &out[n * nz..(n + 1) * nz];
        // The column's storage closes its balance exactly (the solve's residual goes into
        // it): each layer's content changes with the gap, `1/nz` each.
        let ch = flow.channel[n];
        let net: f64 = cell_out.iter().sum();
        let storage = ch - net;
        let mut w = 0.0; // flow across the gap out of the layer below, m³/s
        for (k, &ok) in cell_out.iter().enumerate() {
            let cell = c0 + k;
            sys.convect_out(cell, rc * storage * per, ExitKind::Storage);
            let q_ch = ch * per;
            if q_ch > 0.0 {
                sys.convect_in(cell, rc * q_ch, ts, ExitKind::Supply);
            } else if q_ch < 0.0 {
                sys.convect_out(cell, -rc * q_ch, ExitKind::Supply);
            }
            // Continuity of layer k: out_k + storage/nz − channel/nz + w_up − w = 0.
            let w_up = w - (ok + (storage - ch) * per);
            if k + 1 < nz {
                if w_up >= 0.0 {
                    sys.convect(cell, cell + 1, rc * w_up);
                } else {
                    sys.convect(cell + 1, cell, -rc * w_up);
                }
            }
            w = w_up;
        }
    }
    // Grooves: fresh oil makes up what the groove sends out beyond the carried return
    // (and any oil drawn in over an edge); an excess spills.
    for g in 0..ng {
        let u = cells.grooves[g];
        let fresh = (groove_out[g] - c * groove_in[g] - groove_ext[g]).max(0.0);
        let spill = c * groove_in[g] + groove_ext[g] + fresh - groove_out[g];
        sys.convect_in(u, rc * fresh, ts, ExitKind::Supply);
        if spill > 0.0 {
            sys.convect_out(u, rc * spill, ExitKind::Supply);
        }
        if groove_out[g] == 0.0 && groove_in[g] == 0.0 {
            // A groove with no flow: at the supply temperature.
            sys.fixed_link(u, ts, 1.0);
        }
    }
    conduction(sys, cells, input);
    dissipation(sys, cells, input, &eta);
}

/// The area of each node with its edge neighbours' half cells, m² (zero for edge nodes).
fn owned_areas(cells: &FilmCells, flow: &FlowField) -> Vec<f64> {
    let mut a = vec![0.0; flow.area.len()];
    for (n, &an) in flow.area.iter().enumerate() {
        a[cells.owner(n)] += an;
    }
    a
}

/// Conduction across the gap, along each layer and into the walls.
fn conduction(sys: &mut Assembly, cells: &FilmCells, input: &FilmInput<'_>) {
    let flow = input.flow;
    let (nx, ny, nz) = (cells.nx, cells.ny, cells.nz);
    let per = 1.0 / nz as f64;
    let owned = owned_areas(cells, flow);
    for (n, &a) in owned.iter().enumerate() {
        let (i, j) = (n / ny, n % ny);
        let h = flow.gap[n];
        let lam = conductivity(input.oil, flow.fraction[n]);
        let c0 = match role(cells, n) {
            Role::Edge => continue,
            Role::Groove(g) => {
                // A groove: mixed, its core half the gap from each wall.
                let u = cells.grooves[g];
                let half = 0.5 * h / input.oil.conductivity.max(f64::MIN_POSITIVE);
                wall(sys, &input.journal, n, u, a, half);
                wall(sys, &input.bore, n, u, a, half);
                continue;
            }
            Role::Column(c0) => c0,
        };
        let d = h * per;
        if lam > 0.0 {
            for k in 0..nz - 1 {
                sys.link(c0 + k, c0 + k + 1, lam * a / d);
            }
        }
        let half = 0.5 * d / lam.max(f64::MIN_POSITIVE);
        wall(sys, &input.journal, n, c0, a, half);
        wall(sys, &input.bore, n, c0 + nz - 1, a, half);
        // Along the layers, to the east and north neighbours that are columns too.
        let ie = (i + 1) % nx;
        let mut along = |m: usize, width: f64, length: f64| {
            let Some(d0) = cells.column[m] else { return };
            let lf = 0.5 * (lam + conductivity(input.oil, flow.fraction[m]));
            let df = 0.5 * (h + flow.gap[m]) * per;
            let g = lf * df * width / length;
            if g > 0.0 {
                for k in 0..nz {
                    sys.link(c0 + k, d0 + k, g);
                }
            }
        };
        along(ie * ny + j, a / flow.dx[j], flow.dx[j]);
        if j + 1 < ny {
            along(i * ny + j + 1, 0.5 * (flow.dx[j] + flow.dx[j + 1]), flow.dy);
        }
    }
}

/// A cell `cell` of node `n` (area `a`, m²; resistance to its wall face `half`, m² K/W)
/// against the wall.
fn wall(sys: &mut Assembly, w: &Wall<'_>, n: usize, cell: usize, a: f64, half: f64) {
    match w {
        Wall::Adiabatic => {}
        Wall::Fixed(t) => sys.fixed_link(cell, *t, a / half),
        Wall::Solid { node, resistance } => sys.link(cell, node[n], a / (half + resistance[n])),
    }
}

/// The dissipation of each node (the kernel's terms: the Couette shear at the node and
/// half the Poiseuille work of each face beside it; an edge node's to its owner) spread
/// over its column's layers by the profile's shear; a groove's into its mixing.
fn dissipation(sys: &mut Assembly, cells: &FilmCells, input: &FilmInput<'_>, eta: &[f64]) {
    let flow = input.flow;
    let (nx, ny, nz) = (cells.nx, cells.ny, cells.nz);
    // Each node's heat, an edge node's to its owner.
    let mut total = vec![0.0; nx * ny];
    for (n, d) in flow.dissipation.iter().enumerate() {
        total[cells.owner(n)] += d;
    }
    // Released at `released_at`, each cell's heat follows its own viscosity: the shear
    // dissipation `η (∂u/∂z)²` at the flows' shear rates, linearised at the last iterate.
    let heat = |sys: &mut Assembly, c: usize, q: f64| match input.released_at {
        None => sys.source(c, q),
        Some(at) => {
            let (law, t0) = (&input.oil.viscosity, input.previous[c]);
            let scale = law.at(t0) / law.at(at[c]);
            let dt = VISCOSITY_SLOPE_STEP;
            let slope = (law.at(t0 + dt).ln() - law.at(t0 - dt).ln()) / (2.0 * dt);
            sys.source_linear(c, q * scale, q * scale * slope, t0);
        }
    };
    let mut s = vec![0.0; nz];
    for n in 0..nx * ny {
        let (i, j) = (n / ny, n % ny);
        let c0 = match role(cells, n) {
            Role::Edge => continue,
            Role::Groove(g) => {
                heat(sys, cells.grooves[g], total[n]);
                continue;
            }
            Role::Column(c0) => c0,
        };
        let iw = (i + nx - 1) % nx;
        let gx = -(flow.drop_x[n] + flow.drop_x[iw * ny + j]) / (2.0 * flow.dx[j]);
        let gy = match j {
            0 => -flow.drop_y[n] / flow.dy,
            _ => -(flow.drop_y[n] + flow.drop_y[n - 1]) / (2.0 * flow.dy),
        };
        // The Couette shear's power scales with the liquid's share, its shear rate with the
        // root of it.
        let du = (flow.bore_speed[j] - flow.journal_speed[j]) * flow.shear_fraction[n].sqrt();
        Profile::new(&eta[n * nz..(n + 1) * nz]).dissipation_shares(
            gx,
            gy,
            du,
            flow.gap[n],
            &mut s,
        );
        for (k, sk) in s.iter().enumerate() {
            heat(sys, c0 + k, total[n] * sk);
        }
    }
}
