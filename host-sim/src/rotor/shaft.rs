//! Timoshenko shaft element (Nelson 1980; Friswell et al. 2010, ch. 5).
//!
//! The element is built from the planar Timoshenko beam with cubic interpolation and the
//! shear parameter `Phi = 12 E I / (kappa G A L^2)` (Przemieniecki 1968; Friswell et al. 2010,
//! eqs. 5.104-5.107): stiffness, translational mass, rotary inertia. The same planar matrices
//! act in the x-z plane on `(x, theta_y)` and in the y-z plane on `(y, -theta_x)` (see the sign
//! conventions in [`crate::rotor`]); the gyroscopic matrix couples the two planes with the polar
//! inertia per length `rho J = 2 rho I`.

use super::material::{Material, cowper_shear_coefficient};

/// One shaft element: a circular (optionally hollow) cylinder of constant section between two
/// consecutive nodes. Stepped shafts are lists of elements.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShaftElement {
    /// Length L, m.
    pub length: f64,
    /// Outer diameter d_o, m.
    pub outer_diameter: f64,
    /// Inner diameter d_i (0 for a solid shaft), m.
    pub inner_diameter: f64,
    /// Added mass carried by the element without adding stiffness (blades, nuts, sleeves), kg.
    /// It is spread uniformly over the length and adds translational inertia only.
    pub added_mass: f64,
    /// Material of the element.
    pub material: Material,
}

/// Planar 4 x 4 element matrix on `(w1, phi1, w2, phi2)`.
pub(crate) type Planar = [[f64; 4]; 4];

impl ShaftElement {
    /// Solid or hollow cylinder without added mass: `length`, `inner_diameter`, `outer_diameter`
    /// in m.
    pub fn cylinder(
        length: f64,
        inner_diameter: f64,
        outer_diameter: f64,
        material: &Material,
    ) -> Self {
        Self {
            length,
            outer_diameter,
            inner_diameter,
            added_mass: 0.0,
            material: *material,
        }
    }

    /// The same element with `added_mass` (kg) spread over its length.
    pub fn with_added_mass(self, added_mass: f64) -> Self {
        Self { added_mass, ..self }
    }

    /// Cross-section area A, m^2.
    pub fn area(&self) -> f64 {
        core::f64::consts::FRAC_PI_4 * (self.outer_diameter.powi(2) - self.inner_diameter.powi(2))
    }

    /// Second moment of area I about a diameter, m^4 (the polar moment is `J = 2 I`).
    pub fn second_moment(&self) -> f64 {
        core::f64::consts::PI / 64.0 * (self.outer_diameter.powi(4) - self.inner_diameter.powi(4))
    }

    /// Shear coefficient kappa (Cowper 1966, see [`cowper_shear_coefficient`]).
    pub fn shear_coefficient(&self) -> f64 {
        cowper_shear_coefficient(
            self.material.poisson_ratio(),
            self.inner_diameter,
            self.outer_diameter,
        )
    }

    /// Shear parameter `Phi = 12 E I / (kappa G A L^2)`, dimensionless (0: Euler-Bernoulli).
    pub fn shear_parameter(&self) -> f64 {
        let m = &self.material;
        12.0 * m.youngs_modulus * self.second_moment()
            / (self.shear_coefficient() * m.shear_modulus * self.area() * self.length.powi(2))
    }

    /// Mass of the element including its added mass, kg.
    pub fn mass(&self) -> f64 {
        self.material.density * self.area() * self.length + self.added_mass
    }

    /// Polar moment of inertia about the shaft axis (shaft material only), kg m^2.
    pub fn polar_inertia(&self) -> f64 {
        2.0 * self.material.density * self.second_moment() * self.length
    }

    /// Planar bending + shear stiffness on `(w1, phi1, w2, phi2)`, N/m, N, N m.
    pub(crate) fn planar_stiffness(&self) -> Planar {
        let l = self.length;
        let phi = self.shear_parameter();
        let c = self.material.youngs_modulus * self.second_moment() / ((1.0 + phi) * l.powi(3));
        let (a, b, d, e) = (12.0, 6.0 * l, (4.0 + phi) * l * l, (2.0 - phi) * l * l);
        scale(
            c,
            [[a, b, -a, b], [b, d, -b, e], [-a, -b, a, -b], [b, e, -b, d]],
        )
    }

    /// Planar translational mass on `(w1, phi1, w2, phi2)` including the added mass.
    pub(crate) fn planar_translational_mass(&self) -> Planar {
        let l = self.length;
        let p = self.shear_parameter();
        let p2 = p * p;
        let c = self.mass() / (1.0 + p).powi(2);
        let m1 = 13.0 / 35.0 + 7.0 / 10.0 * p + p2 / 3.0;
        let m2 = (11.0 / 210.0 + 11.0 / 120.0 * p + p2 / 24.0) * l;
        let m3 = 9.0 / 70.0 + 3.0 / 10.0 * p + p2 / 6.0;
        let m4 = -(13.0 / 420.0 + 3.0 / 40.0 * p + p2 / 24.0) * l;
        let m5 = (1.0 / 105.0 + p / 60.0 + p2 / 120.0) * l * l;
        let m6 = -(1.0 / 140.0 + p / 60.0 + p2 / 120.0) * l * l;
        scale(
            c,
            [
                [m1, m2, m3, m4],
                [m2, m5, -m4, m6],
                [m3, -m4, m1, -m2],
                [m4, m6, -m2, m5],
            ],
        )
    }

    /// Planar rotary inertia `int rho I N_phi^T N_phi dz` on `(w1, phi1, w2, phi2)`.
    pub(crate) fn planar_rotary_inertia(&self) -> Planar {
        let l = self.length;
        let p = self.shear_parameter();
        let p2 = p * p;
        let c = self.material.density * self.second_moment() / ((1.0 + p).powi(2) * l);
        let r1 = 6.0 / 5.0;
        let r2 = (1.0 / 10.0 - p / 2.0) * l;
        let r3 = (2.0 / 15.0 + p / 6.0 + p2 / 3.0) * l * l;
        let r4 = (-1.0 / 30.0 - p / 6.0 + p2 / 6.0) * l * l;
        scale(
            c,
            [
                [r1, r2, -r1, r2],
                [r2, r3, -r2, r4],
                [-r1, -r2, r1, -r2],
                [r2, r4, -r2, r3],
            ],
        )
    }
}

fn scale(c: f64, mut m: Planar) -> Planar {
    for row in &mut m {
        for v in row {
            *v *= c;
        }
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    fn element() -> ShaftElement {
        ShaftElement::cylinder(0.05, 0.004, 0.02, &Material::steel()).with_added_mass(0.1)
    }

    /// A rigid translation carries the whole element mass; a rigid rotation about the left node
    /// gives zero elastic force and the rotary inertia rho I L.
    #[test]
    fn rigid_body_checks() {
        let e = element();
        let m = e.planar_translational_mass();
        let t = [1.0, 0.0, 1.0, 0.0];
        let mass: f64 = (0..4)
            .map(|i| (0..4).map(|j| t[i] * m[i][j] * t[j]).sum::<f64>())
            .sum();
        assert!((mass - e.mass()).abs() < 1e-12 * e.mass());
        let l = e.length;
        let r = [0.0, 1.0, l, 1.0];
        let k = e.planar_stiffness();
        for row in &k {
            let f: f64 = (0..4).map(|j| row[j] * r[j]).sum();
            assert!(
                f.abs() < 1e-6 * k[0][0] * l,
                "rigid rotation loads the element: {f}"
            );
        }
        let j = e.planar_rotary_inertia();
        let rot: f64 = (0..4)
            .map(|i| (0..4).map(|jj| r[i] * j[i][jj] * r[jj]).sum::<f64>())
            .sum();
        let expected = e.material.density * e.second_moment() * l;
        assert!((rot - expected).abs() < 1e-12 * expected);
    }
}
