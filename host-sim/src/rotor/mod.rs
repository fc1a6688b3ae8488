//! Finite-element rotor: Timoshenko shaft elements, rigid disks, linear bearings, unbalance
//! and gravity loads, Craig-Bampton reduction, damped modal analysis and Campbell diagrams.
//!
//! Layer: uses [`crate::config`] (its tables are built into a [`Rotor`] in `build.rs`);
//! used by [`crate::runup`] and the CLI.
//!
//! # Frame and sign conventions
//! - Inertial frame (physics.md §1): `x` horizontal, `y` vertical up (gravity along `-y`),
//!   `z` along the rotor axis from the compressor (node 0) to the turbine. Node `i` sits at
//!   `z_i`, the sum of the lengths of elements `0..i`.
//! - Spin `Omega` is positive about `+z`, i.e. from `+x` towards `+y`; the spin angle `phi`
//!   is measured the same way. Forward whirl turns in that sense.
//! - `theta_x` and `theta_y` are the (small) rotations of the cross-section about `+x` and
//!   `+y` (right-hand rule). For an Euler-Bernoulli beam, `theta_y = dx/dz` and
//!   `theta_x = -dy/dz`; a Timoshenko section differs from the slope by the shear angle.
//!   The slopes of the journal axis used by the film gap (physics.md §1) are therefore
//!   `gX = dX/dZ = theta_y` and `gY = dY/dZ = -theta_x`.
//! - Forces and moments on the rotor are positive along and about the positive axes.
//!
//! # Indexing convention
//! Node `i` ([`NodeId`]) owns the global DOF `4 i + (0, 1, 2, 3) = (x, y, theta_x, theta_y)`
//! ([`Dof`], [`Rotor::index`], [`Rotor::node_dofs`]); the rigid axial DOF of the whole rotor is
//! the last index, `4 n_nodes` ([`Rotor::axial_index`]), with the total mass as its inertia.
//! Matrices are dense (a rotor has ~50 nodes, ~200 DOF).
//!
//! # Equations of motion
//! ```text
//! M q'' + (C + Omega G) q' + (K + alpha K_a) q = f_unbalance(phi, Omega, alpha) + f_gravity + f_bearings
//! ```
//! with `M, K, G, K_a` from [`Rotor::matrices`], linear bearings added by
//! [`Rotor::add_bearings_into`], loads from [`Rotor::add_unbalance_load`],
//! [`Rotor::gravity_load`] and, for nonlinear films, [`Rotor::add_node_load`] at the DOF of the
//! bearing node. [`ReducedRotor`] condenses the free rotor (Craig-Bampton) with the bearing
//! nodes kept physical, which is what a run-up integrates.
//!
//! # What the caller provides
//! SI values (m, kg, kg m^2, Pa, N/m, N s/m, rad/s). Speeds in rpm appear only in case files
//! and outputs whose key says `_rpm`. [`Rotor::new`] validates every part and assembles once;
//! the rotor is immutable afterwards.
//!
//! ```
//! use whirl_sim::rotor::{LinearBearing, Material, ModalOptions, NodeId, Rotor, ShaftElement, modal};
//! let steel = Material::steel();
//! let shaft = vec![ShaftElement::cylinder(0.05, 0.0, 0.02, &steel); 8];
//! let bearings = vec![LinearBearing::isotropic(NodeId(0), 1e7, 100.0), LinearBearing::isotropic(NodeId(8), 1e7, 100.0)];
//! let rotor = Rotor::new(shaft, vec![], bearings, vec![])?;
//! let result = modal(&rotor, 1000.0, &ModalOptions::new(4))?;
//! assert_eq!(result.modes.len(), 4);
//! # Ok::<(), whirl_sim::SimError>(())
//! ```

pub mod assembly;
pub mod bearing;
mod build;
pub mod campbell;
pub mod disk;
pub mod material;
pub mod modal;
pub mod reduction;
pub mod shaft;

pub use crate::config::{ModesCase, RotorConfig};
pub use assembly::{DOF_PER_NODE, Direction, Dof, NodeId, Rotor, STANDARD_GRAVITY, SystemMatrices};
pub use bearing::LinearBearing;
pub use campbell::{Campbell, CriticalSpeed, RAD_PER_S_PER_RPM, Track, campbell};
pub use disk::{Disk, Unbalance};
pub use material::{Material, cowper_shear_coefficient};
pub use modal::{
    ModalOptions, ModalResult, ModalSolver, Mode, Reduction, Whirl, modal, rigid_body_modes,
    undamped_frequencies,
};
pub use reduction::ReducedRotor;
pub use shaft::ShaftElement;

/// The dense linear-algebra crate of the public matrices ([`faer::Mat`]), re-exported so
/// callers can name its types without a version mismatch.
pub use faer;
