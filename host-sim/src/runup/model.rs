//! The run-up's immutable model: the reduced rotor and its matrices, the film sites with the
//! bodies they couple, the floating rings' DOFs, the speed profile and the integration
//! options, built once from a case. The films themselves (kernel state, lubricant history,
//! workspace) are the run's working data ([`Films`]); the model can build a fresh set.

use super::SpeedProfile;
use super::state::Films;
use crate::SimError;
use crate::config::{
    AxialLoadConfig, FilmConfig, IntegrationConfig, RingKind, RotorConfig, RunUpCase,
    ThrustFaceConfig,
};
use crate::film::{
    Contact, FilmBearing, FilmLoad, FilmMotion, FilmSpec, ThrustAsFilm, ThrustSpec, build_film,
    build_thrust, modified_reynolds,
};
use crate::ring::build_ring;
use crate::rotor::faer::Mat;
use crate::rotor::{NodeId, ReducedRotor, Rotor};
use crate::units::{RAD_PER_S_PER_RPM, rpm};

/// Rotor-node DOF order `(x, y, θx, θy)` → film coordinate `(e_X, e_Y, g_X, g_Y)`: the node
/// DOF index of each film coordinate and its sign.
const FILM_MAP: [(usize, f64); 4] = [(0, 1.0), (1, 1.0), (3, 1.0), (2, -1.0)];

/// How one surface of a film spins.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Spin {
    /// With the shaft: the speed profile Ω(t).
    Shaft,
    /// Not at all (the housing, a semi-floating ring).
    Fixed,
    /// At the rate of this DOF (a full-floating ring's spin angle).
    Dof(usize),
}

impl Spin {
    fn dof(self) -> Option<usize> {
        match self {
            Self::Dof(d) => Some(d),
            _ => None,
        }
    }
}

/// One film of the model, between a journal body and a bore body.
pub(crate) struct Site {
    pub(crate) name: String,
    /// Film coordinate i = Σ sign·z[dof] over `terms[i]` (journal terms +, bore terms −).
    pub(crate) terms: Vec<Vec<(usize, f64)>>,
    /// Translation DOFs watched by the error control and the Newton iterations.
    pub(crate) watch: Vec<usize>,
    pub(crate) clearance: f64,
    journal_spin: Spin,
    bore_spin: Spin,
    /// Petroff torque slope 2π η R³ B / c, N·m·s (the iteration matrix's ∂T/∂ω only).
    petroff: f64,
    pub(crate) contact: Option<Contact>,
    /// `ρ c² / η` of the film (at its fluid temperature), s: its modified Reynolds number
    /// per rad/s of shaft speed ([`crate::film::modified_reynolds`]).
    reynolds_per_omega: f64,
}

/// A floating ring: DOFs appended to the rotor's reduced coordinates.
#[derive(Clone, Debug)]
pub(crate) struct Ring {
    pub(crate) kind: RingKind,
    /// (x_r, y_r) DOFs.
    pub(crate) dofs: [usize; 2],
    /// Spin-angle DOF of a full-floating ring.
    pub(crate) spin: Option<usize>,
    /// Index of its outer film's site.
    pub(crate) outer_site: usize,
    /// Index of its inner film's site.
    pub(crate) inner_site: usize,
}

/// The immutable model of a run-up ([`super::RunUp`] pairs it with a state and its films).
pub struct Model {
    pub(crate) red: ReducedRotor,
    rotor: Rotor,
    pub(crate) gravity: Vec<f64>,
    /// Mass, stiffness, gyroscopic and acceleration-stiffness matrices of all DOFs (rotor
    /// reduced coordinates, then the rings'), built once.
    pub(crate) m_all: Mat<f64>,
    pub(crate) k_all: Mat<f64>,
    pub(crate) g_all: Mat<f64>,
    pub(crate) ka_all: Mat<f64>,
    pub(crate) sites: Vec<Site>,
    pub(crate) rings: Vec<Ring>,
    axial_load: Option<AxialLoadConfig>,
    pub(crate) record_rows: [usize; 2],
    pub(crate) speed: SpeedProfile,
    pub(crate) opts: IntegrationConfig,
    /// Smallest clearance of all films, m (the error control's length scale).
    pub(crate) c_ref: f64,
    pub(crate) max_step: f64,
    record_name: String,
    /// The case's `[[film]]` tables, from which [`Model::films`] builds the films.
    film_cases: Vec<FilmConfig>,
    /// The case's `[[thrust]]` faces (their sites follow the journal films').
    thrust_cases: Vec<ThrustFaceConfig>,
    /// The thermal model (`[thermal] model = "lumped"`), None when isothermal.
    pub(crate) thermal: Option<super::thermal::RunUpThermal>,
}

/// The film spec of a `[[film]]` table.
fn film_spec(f: &FilmConfig) -> FilmSpec<'_> {
    FilmSpec {
        geometry: &f.geometry,
        fluid: &f.fluid,
        cavitation: &f.cavitation,
        ambient_pressure: f.ambient_pressure,
        supply_pressure: f.supply_pressure.unwrap_or(f.ambient_pressure),
        channels: &[],
    }
}

/// The films of the `[[film]]` tables in site order (a journal film, or a ring's inner and
/// outer films), then the `[[thrust]]` faces'.
fn build_films(
    cases: &[FilmConfig],
    thrusts: &[ThrustFaceConfig],
    scheme: whirl_kernel::TimeScheme,
) -> Result<Vec<Box<dyn FilmBearing>>, SimError> {
    let mut films = Vec::new();
    for (i, f) in cases.iter().enumerate() {
        let prefix = format!("film[{i}].");
        let spec = film_spec(f);
        let grid = (f.grid.nx, f.grid.ny);
        match &f.ring {
            None => films.push(build_film(&spec, grid, &f.name, &prefix)?),
            Some(rc) => {
                let fr = build_ring(&spec, rc, grid, &f.name, &prefix)?;
                films.push(fr.inner);
                films.push(fr.outer);
            }
        }
    }
    for (i, t) in thrusts.iter().enumerate() {
        let prefix = format!("thrust[{i}].");
        let spec = ThrustSpec {
            geometry: &t.geometry,
            fluid: &t.fluid,
            cavitation: &t.cavitation,
            land_gap: t.land_gap,
            ambient_pressure: t.ambient_pressure,
            supply_pressure: t.supply_pressure.unwrap_or(t.ambient_pressure),
            centrifugal: t.centrifugal,
            sealed_outer_rim: t.sealed_outer_rim,
        };
        let film = build_thrust(&spec, t.grid.per_pad, &t.name, &prefix)?;
        films.push(Box::new(ThrustAsFilm::new(
            film,
            t.temperature_table.clone(),
        )));
    }
    for f in &mut films {
        f.set_history_scheme(scheme);
    }
    Ok(films)
}

impl Model {
    /// Builds the model from a case and its rotor tables, and the films of its sites.
    pub fn new(
        case: &RunUpCase,
        rotor_cfg: &RotorConfig,
    ) -> Result<(Self, Vec<Box<dyn FilmBearing>>), SimError> {
        let rotor = rotor_cfg.build()?;
        case.validate(rotor.n_nodes())?;
        let record = NodeId(case.output.record_node.unwrap_or(case.film[0].node));
        let mut boundary: Vec<NodeId> = case.film.iter().map(|f| NodeId(f.node)).collect();
        boundary.extend(case.thrust.iter().map(|t| NodeId(t.node)));
        boundary.push(record);
        for b in rotor.bearings() {
            boundary.push(b.node);
        }
        let red = ReducedRotor::craig_bampton(&rotor, &boundary, case.integration.interior_modes)?;
        let n = red.n_reduced();
        let rad = RAD_PER_S_PER_RPM;
        let speed = SpeedProfile::table(
            case.speed
                .points()
                .iter()
                .map(|p| (p[0], p[1] * rad))
                .collect(),
        );
        let films = build_films(&case.film, &case.thrust, case.integration.film_scheme()?)?;
        let mut sites = Vec::new();
        let mut rings = Vec::new();
        let mut n_all = n;
        for (i, f) in case.film.iter().enumerate() {
            let prefix = format!("film[{i}].");
            let dofs = red.node_dofs(NodeId(f.node)).ok_or_else(|| {
                SimError::config(
                    format!("{prefix}node"),
                    "not a physical node of the reduced model",
                )
            })?;
            let coords = if f.tilt { 4 } else { 2 };
            let shaft_terms: Vec<Vec<(usize, f64)>> = FILM_MAP
                .iter()
                .take(coords)
                .map(|&(d, sign)| vec![(dofs[d], sign)])
                .collect();
            let eta = f.fluid.kernel().viscosity.at(f.fluid.temperature);
            let reynolds = |c: f64| modified_reynolds(f.fluid.density, 1.0, c, eta);
            let petroff = |r: f64, b: f64, c: f64| core::f64::consts::TAU * eta * r.powi(3) * b / c;
            let Some(rc) = &f.ring else {
                sites.push(Site {
                    name: f.name.clone(),
                    terms: shaft_terms,
                    watch: vec![dofs[0], dofs[1]],
                    clearance: f.geometry.min_clearance(),
                    journal_spin: Spin::Shaft,
                    bore_spin: Spin::Fixed,
                    petroff: 0.0,
                    contact: None,
                    reynolds_per_omega: reynolds(f.geometry.clearance),
                });
                continue;
            };
            let ring_dofs = [n_all, n_all + 1];
            n_all += 2;
            let spin = match rc.kind {
                RingKind::SemiFloating => None,
                RingKind::FullFloating => {
                    if rc.polar_inertia.is_none() {
                        return Err(SimError::config(
                            format!("{prefix}ring.polar_inertia"),
                            "a full-floating ring in a run-up needs its polar moment of inertia (kg m^2)",
                        ));
                    }
                    n_all += 1;
                    Some(n_all - 1)
                }
            };
            let ring_spin = spin.map_or(Spin::Fixed, Spin::Dof);
            // Inner film: shaft minus ring (the ring does not tilt).
            let mut inner_terms = shaft_terms;
            inner_terms[0].push((ring_dofs[0], -1.0));
            inner_terms[1].push((ring_dofs[1], -1.0));
            let g = &f.geometry;
            let contact = Some(Contact::from(&rc.contact));
            rings.push(Ring {
                kind: rc.kind,
                dofs: ring_dofs,
                spin,
                inner_site: sites.len(),
                outer_site: sites.len() + 1,
            });
            sites.push(Site {
                name: format!("{}_inner", f.name),
                terms: inner_terms,
                watch: vec![dofs[0], dofs[1], ring_dofs[0], ring_dofs[1]],
                clearance: g.min_clearance(),
                journal_spin: Spin::Shaft,
                bore_spin: ring_spin,
                petroff: petroff(g.radius, g.width, g.clearance),
                contact,
                reynolds_per_omega: reynolds(g.clearance),
            });
            let o = &rc.outer;
            sites.push(Site {
                name: format!("{}_outer", f.name),
                terms: vec![vec![(ring_dofs[0], 1.0)], vec![(ring_dofs[1], 1.0)]],
                watch: vec![ring_dofs[0], ring_dofs[1]],
                clearance: o.clearance,
                journal_spin: ring_spin,
                bore_spin: Spin::Fixed,
                petroff: petroff(o.radius, o.width, o.clearance),
                contact,
                reynolds_per_omega: reynolds(o.clearance),
            });
        }
        // The error control's length: the journal films' clearances (a thrust face's land
        // gap scales its axial Newton steps only).
        let c_ref = sites
            .iter()
            .map(|s| s.clearance)
            .fold(f64::INFINITY, f64::min);
        // Thrust faces: film coordinates (z, –, β_X, β_Y) = sign·(z, –, θ_x, θ_y) of the
        // collar node (docs/runup.md: the face's frame is the rotor's, mirrored in z for a
        // −z face), the generalised forces back with the same signs.
        let axial = red.axial_index();
        for (i, t) in case.thrust.iter().enumerate() {
            let dofs = red.node_dofs(NodeId(t.node)).ok_or_else(|| {
                SimError::config(
                    format!("thrust[{i}].node"),
                    "not a physical node of the reduced model",
                )
            })?;
            let d = t.direction.sign();
            let eta = t.fluid.kernel().viscosity.at(t.fluid.temperature);
            sites.push(Site {
                name: t.name.clone(),
                terms: vec![
                    vec![(axial, d)],
                    vec![],
                    vec![(dofs[2], d)],
                    vec![(dofs[3], d)],
                ],
                watch: vec![axial],
                clearance: t.land_gap,
                journal_spin: Spin::Shaft,
                bore_spin: Spin::Fixed,
                petroff: 0.0,
                contact: None,
                reynolds_per_omega: modified_reynolds(t.fluid.density, 1.0, t.land_gap, eta),
            });
        }
        let rec = red
            .node_dofs(record)
            .ok_or_else(|| SimError::config("output.record_node", "not a physical node"))?;
        let pad = |a: crate::rotor::faer::MatRef<'_, f64>| {
            Mat::from_fn(
                n_all,
                n_all,
                |i, j| if i < n && j < n { a[(i, j)] } else { 0.0 },
            )
        };
        let mut m_all = pad(red.mass());
        let k_all = pad(red.stiffness());
        let g_all = pad(red.gyroscopic());
        let ka_all = pad(red.acceleration_stiffness());
        let mut gravity = red.project(&rotor.gravity_load(case.integration.gravity));
        gravity.resize(n_all, 0.0);
        for (r, f) in rings
            .iter()
            .zip(case.film.iter().filter_map(|f| f.ring.as_ref()))
        {
            m_all[(r.dofs[0], r.dofs[0])] = f.mass;
            m_all[(r.dofs[1], r.dofs[1])] = f.mass;
            gravity[r.dofs[1]] = -f.mass * case.integration.gravity;
            if let Some(d) = r.spin {
                m_all[(d, d)] = f.polar_inertia.unwrap_or(0.0);
            }
        }
        let rev = core::f64::consts::TAU / speed.max();
        let max_step = case.integration.max_step.unwrap_or(rev / 20.0);
        let record_name = case
            .output
            .record_name
            .clone()
            .unwrap_or(format!("node{}", record.0));
        let model = Self {
            red,
            rotor,
            gravity,
            m_all,
            k_all,
            g_all,
            ka_all,
            sites,
            rings,
            axial_load: case.axial_load.clone(),
            record_rows: [rec[0], rec[1]],
            speed,
            opts: case.integration.clone(),
            c_ref,
            max_step,
            record_name,
            film_cases: case.film.clone(),
            thrust_cases: case.thrust.clone(),
            thermal: super::thermal::RunUpThermal::new(case),
        };
        Ok((model, films))
    }

    /// A fresh set of the model's films (cold: no warm start, full-film history), in site
    /// order.
    pub fn films(&self) -> Result<Films, SimError> {
        Ok(Films::new(build_films(
            &self.film_cases,
            &self.thrust_cases,
            self.opts.film_scheme()?,
        )?))
    }

    /// Number of DOFs: the rotor's reduced coordinates, then the rings'.
    pub fn n_dof(&self) -> usize {
        self.m_all.nrows()
    }
    /// Speed profile.
    pub fn speed_profile(&self) -> &SpeedProfile {
        &self.speed
    }
    /// Names of the films, in order.
    pub fn film_names(&self) -> Vec<String> {
        self.sites.iter().map(|s| s.name.clone()).collect()
    }
    /// Name of the recorded node.
    pub fn record_name(&self) -> &str {
        &self.record_name
    }
    /// Each film's modified Reynolds number `ρ Ω c²/η` at the shaft speed `omega` (rad/s),
    /// in film order ([`crate::film::modified_reynolds`]; viscosity at the film's fluid
    /// temperature).
    pub fn modified_reynolds(&self, omega: f64) -> Vec<f64> {
        self.sites
            .iter()
            .map(|s| s.reynolds_per_omega * omega.abs())
            .collect()
    }
    /// Whether the films carry their lubricant history (`integration.film_history`).
    pub fn film_history(&self) -> bool {
        self.opts.film_history
    }

    /// Stiffness and damping of the linear bearings at speed `omega` (rad/s): their tables
    /// may depend on speed, so they are evaluated at every use.
    pub(crate) fn linear_bearings(&self, omega: f64) -> Result<(Mat<f64>, Mat<f64>), SimError> {
        let n = self.n_dof();
        let nr = self.red.n_reduced();
        let mut k = Mat::<f64>::zeros(n, n);
        let mut c = Mat::<f64>::zeros(n, n);
        self.red.add_bearings_into(
            &self.rotor,
            omega,
            k.as_mut().submatrix_mut(0, 0, nr, nr),
            c.as_mut().submatrix_mut(0, 0, nr, nr),
        )?;
        Ok((k, c))
    }

    /// The unbalance load at (φ, Ω, Ω̇) on all DOFs.
    pub(crate) fn unbalance(&self, phi: f64, omega: f64, alpha: f64) -> Vec<f64> {
        let mut full = vec![0.0; self.rotor.n_dof()];
        self.rotor.add_unbalance_load(phi, omega, alpha, &mut full);
        let mut f = self.red.project(&full);
        f.resize(self.n_dof(), 0.0);
        f
    }

    /// The speed-dependent axial force at spin `omega` (rad/s), N.
    pub(crate) fn axial_force(&self, omega: f64) -> f64 {
        self.axial_load
            .as_ref()
            .map_or(0.0, |a| a.force(rpm(omega)))
    }

    /// DOFs without static stiffness that the static problems hold: the rotor's axial DOF
    /// (it floats axially, unless thrust faces hold it) and the rings' spin angles.
    pub(crate) fn held_dofs(&self) -> Vec<usize> {
        let mut h = if self.thrust_cases.is_empty() {
            vec![self.red.axial_index()]
        } else {
            Vec::new()
        };
        h.extend(self.rings.iter().filter_map(|r| r.spin));
        h
    }

    /// The kinematics of site `s`'s film at (z, v) with the shaft spinning at `omega`.
    pub(crate) fn motion(&self, s: usize, z: &[f64], v: &[f64], omega: f64) -> FilmMotion {
        let site = &self.sites[s];
        let spin = |s: Spin| match s {
            Spin::Shaft => omega,
            Spin::Fixed => 0.0,
            Spin::Dof(d) => v[d],
        };
        let mut m = FilmMotion {
            omega: spin(site.journal_spin),
            omega_bushing: spin(site.bore_spin),
            ..FilmMotion::default()
        };
        for (i, terms) in site.terms.iter().enumerate() {
            for &(d, sign) in terms {
                m.pose[i] += sign * z[d];
                m.rate[i] += sign * v[d];
            }
        }
        m
    }

    /// Adds site `s`'s film `load` (and its contact at `motion`) into `f` and, with `jac`,
    /// its stiffness and damping into `kf`, `cf`. Returns the contact force.
    pub(crate) fn add_site_load(
        &self,
        s: usize,
        motion: &FilmMotion,
        load: &FilmLoad,
        f: &mut [f64],
        jac: Option<(&mut Mat<f64>, &mut Mat<f64>)>,
    ) -> [f64; 2] {
        let site = &self.sites[s];
        let contact = site.contact.map(|c| {
            c.load(
                [motion.pose[0], motion.pose[1]],
                [motion.rate[0], motion.rate[1]],
                load.h_min,
            )
        });
        let mut q = load.force;
        if let Some(c) = &contact {
            q[0] += c.force[0];
            q[1] += c.force[1];
        }
        for (i, terms) in site.terms.iter().enumerate() {
            for &(d, sign) in terms {
                f[d] += sign * q[i];
            }
        }
        let (sj, sb) = (site.journal_spin.dof(), site.bore_spin.dof());
        if let Some(d) = sj {
            f[d] += load.torque_journal;
        }
        if let Some(d) = sb {
            f[d] += load.torque_bushing;
        }
        if let Some((kf, cf)) = jac {
            for (i, ti) in site.terms.iter().enumerate() {
                for (j, tj) in site.terms.iter().enumerate() {
                    let (mut k, mut c) = (load.stiffness[i][j], load.damping[i][j]);
                    if let (Some(cl), true) = (&contact, i < 2 && j < 2) {
                        k += cl.stiffness[i][j];
                        c += cl.damping[i][j];
                    }
                    for &(di, si) in ti {
                        for &(dj, sj) in tj {
                            kf[(di, dj)] += si * sj * k;
                            cf[(di, dj)] += si * sj * c;
                        }
                    }
                }
            }
            // Torques: Petroff slopes ∂T_journal/∂ω_journal = −P, ∂T_journal/∂ω_bore = +P
            // (and alike for the bore): damping entries of the spin DOFs.
            let p = site.petroff;
            for (a, b) in [(sj, sj), (sb, sb)] {
                if let (Some(a), Some(b)) = (a, b) {
                    cf[(a, b)] += p;
                }
            }
            for (a, b) in [(sj, sb), (sb, sj)] {
                if let (Some(a), Some(b)) = (a, b) {
                    cf[(a, b)] -= p;
                }
            }
        }
        contact.map_or([0.0; 2], |c| c.force)
    }

    /// `K + K_b + K_f` and `C_b + Ω G + C_f` for given film matrices at spin `omega`.
    pub(crate) fn system_matrices(
        &self,
        omega: f64,
        kf: &Mat<f64>,
        cf: &Mat<f64>,
    ) -> Result<(Mat<f64>, Mat<f64>), SimError> {
        let (kb, cb) = self.linear_bearings(omega)?;
        let k = &self.k_all + &kb + kf;
        let c = &cb + &self.g_all * omega + cf;
        Ok((k, c))
    }
}
