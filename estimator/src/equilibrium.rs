//! The six-unknown force and moment equilibrium of the thesis (section 3.2.3).
//!
//! With all three gear on the ground there are nine tyre-force components and
//! six equations, so the problem is statically indeterminate. The thesis
//! reduces it to six unknowns, in body axes:
//!
//! - `X`: total longitudinal friction, applied at the load-weighted mean
//!   contact height on the plane of symmetry (so it pitches but does not yaw:
//!   differential braking is not separable from the data);
//! - `Y_n`, `Y_m`: nose and main-gear lateral friction, the latter at the
//!   mid-point of the two main contacts (equal main contact heights);
//! - `Z_n`, `Z_l`, `Z_r`: body-z forces at the nose, left and right contacts
//!   (normal loads are their negatives), since strut deflection is taken along
//!   body z.
//!
//! The coefficient matrix depends on geometry alone, so it is inverted once
//! when the aircraft is set and each sample costs a 6x6 matrix-vector product.

use crate::frames::{Body, Vec3};
use nalgebra::{Matrix6, Vector6};
use serde::{Deserialize, Serialize};

/// The solved unknowns, body axes (N).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct GearForcesBody {
    pub longitudinal_x_n: f64,
    pub nose_lateral_y_n: f64,
    pub main_lateral_y_n: f64,
    pub nose_z_n: f64,
    pub left_z_n: f64,
    pub right_z_n: f64,
}

impl GearForcesBody {
    fn from_vector(u: &Vector6<f64>) -> Self {
        Self {
            longitudinal_x_n: u[0],
            nose_lateral_y_n: u[1],
            main_lateral_y_n: u[2],
            nose_z_n: u[3],
            left_z_n: u[4],
            right_z_n: u[5],
        }
    }
    pub fn to_vector(&self) -> Vector6<f64> {
        Vector6::new(
            self.longitudinal_x_n,
            self.nose_lateral_y_n,
            self.main_lateral_y_n,
            self.nose_z_n,
            self.left_z_n,
            self.right_z_n,
        )
    }
}

/// Geometry of the reduced problem and its inverse.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Equilibrium {
    /// Maps unknowns to the tyre wrench `[Fx, Fy, Fz, L, M, N]`.
    forward: Matrix6<f64>,
    inverse: Matrix6<f64>,
    /// Where `X` acts, relative to the CG.
    pub longitudinal_point: Vec3<Body>,
    pub main_midpoint: Vec3<Body>,
}

impl Equilibrium {
    /// `contacts`: nose, left, right contact points from the CG; `static_loads_n`
    /// weights the point where the lumped longitudinal friction acts.
    pub fn new(contacts: [Vec3<Body>; 3], static_loads_n: [f64; 3]) -> Option<Self> {
        let [n, l, r] = contacts;
        let m = (l + r) * 0.5;
        let total: f64 = static_loads_n.iter().sum();
        let z_x = (n.z() * static_loads_n[0] + l.z() * static_loads_n[1] + r.z() * static_loads_n[2]) / total;
        let x_pt = Vec3::new(0.0, 0.0, z_x);
        #[rustfmt::skip]
        let a = Matrix6::new(
            1.0,  0.0,     0.0,     0.0,     0.0,     0.0,
            0.0,  1.0,     1.0,     0.0,     0.0,     0.0,
            0.0,  0.0,     0.0,     1.0,     1.0,     1.0,
            0.0,  -n.z(),  -m.z(),  n.y(),   l.y(),   r.y(),
            z_x,  0.0,     0.0,     -n.x(),  -l.x(),  -r.x(),
            0.0,  n.x(),   m.x(),   0.0,     0.0,     0.0,
        );
        let inverse = a.try_inverse()?;
        if !inverse.iter().all(|v| v.is_finite()) {
            return None;
        }
        Some(Self {
            forward: a,
            inverse,
            longitudinal_point: x_pt,
            main_midpoint: m,
        })
    }

    /// Solve for the gear forces from the tyre force and moment about the CG.
    pub fn solve(&self, force_n: Vec3<Body>, moment_n_m: Vec3<Body>) -> GearForcesBody {
        let b = Vector6::new(
            force_n.x(),
            force_n.y(),
            force_n.z(),
            moment_n_m.x(),
            moment_n_m.y(),
            moment_n_m.z(),
        );
        GearForcesBody::from_vector(&(self.inverse * b))
    }

    /// The tyre wrench these gear forces produce: the forward model the
    /// solve inverts (tests construct cases with it).
    pub fn wrench(&self, g: &GearForcesBody) -> (Vec3<Body>, Vec3<Body>) {
        let w = self.forward * g.to_vector();
        (Vec3::new(w[0], w[1], w[2]), Vec3::new(w[3], w[4], w[5]))
    }
}
