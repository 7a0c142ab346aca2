//! The truth's aerodynamics: coefficient tables in the JSBSim manner.
//!
//! `CL = [CL(alpha) + dCL(flap) + dCL(spoiler) + CLq q c/2V] * K_ge(h/b)`,
//! `CD = CD0 + CDgear + dCD(flap) + dCD(spoiler) + dCD(Mach) + CL^2 / (pi e AR) * K_i(h/b)`,
//! `Cm = Cm(alpha) + dCm(flap) + dCm(spoiler) + dCm_ge(h/b) + Cmq q c/2V`,
//! lateral-directional derivatives linear in beta, p, r. Forces are built in
//! wind axes and rotated to body axes; moments are about the aerodynamic
//! reference point, transferred to the CG.
//!
//! Nothing here comes from the estimator's model (`estimator::aero`): the
//! estimator's aircraft file is a linear fit of this aircraft, and the force
//! residual between them is measured in `tests/truth_model.rs`.

use super::table::Table1;
use estimator::{Body, Vec3};
use serde::{Deserialize, Serialize};

/// Floor on the airspeed in the rate non-dimensionalisation (b/2V, c/2V),
/// so a stopped aircraft has finite non-dimensional rates.
const RATE_NONDIM_MIN_SPEED_MPS: f64 = 1.0;

/// Aerodynamic reference geometry.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Reference {
    pub wing_area_m2: f64,
    pub wing_span_m: f64,
    pub mean_chord_m: f64,
    /// Quarter chord of the MAC, body axes, relative to the geometry reference point.
    pub aero_reference_point_m: [f64; 3],
}

impl Reference {
    pub fn aspect_ratio(&self) -> f64 {
        self.wing_span_m * self.wing_span_m / self.wing_area_m2
    }
}

/// Coefficient tables (see the module documentation and the truth file).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AeroTables {
    pub cl_alpha: Table1,
    pub cl_flap: Table1,
    pub cl_spoiler: Table1,
    pub cl_ground_effect: Table1,
    pub cl_q: f64,
    pub cd0: f64,
    pub cd_gear: f64,
    pub cd_flap: Table1,
    pub cd_spoiler: Table1,
    pub cd_mach: Table1,
    pub oswald_efficiency: f64,
    pub cd_induced_ground_effect: Table1,
    pub cy_beta_per_rad: f64,
    pub cl_roll_beta_per_rad: f64,
    pub cl_roll_p: f64,
    pub cl_roll_r: f64,
    pub cn_beta_per_rad: f64,
    pub cn_p: f64,
    pub cn_r: f64,
    pub cm_alpha: Table1,
    pub cm_flap: Table1,
    pub cm_spoiler: Table1,
    pub cm_ground_effect: Table1,
    pub cm_q: f64,
    /// Control derivatives (per rad of surface deflection; elevator and
    /// rudder positive trailing edge down / left, aileron positive right
    /// trailing edge up, as in JSBSim).
    pub cl_elevator_per_rad: f64,
    pub cm_elevator_per_rad: f64,
    pub cl_roll_aileron_per_rad: f64,
    pub cn_aileron_per_rad: f64,
    pub cy_rudder_per_rad: f64,
    pub cl_roll_rudder_per_rad: f64,
    pub cn_rudder_per_rad: f64,
}

impl AeroTables {
    /// The tables by field name, for validation messages.
    pub fn tables(&self) -> [(&'static str, &Table1); 12] {
        [
            ("cl_alpha", &self.cl_alpha),
            ("cl_flap", &self.cl_flap),
            ("cl_spoiler", &self.cl_spoiler),
            ("cl_ground_effect", &self.cl_ground_effect),
            ("cd_flap", &self.cd_flap),
            ("cd_spoiler", &self.cd_spoiler),
            ("cd_mach", &self.cd_mach),
            ("cd_induced_ground_effect", &self.cd_induced_ground_effect),
            ("cm_alpha", &self.cm_alpha),
            ("cm_flap", &self.cm_flap),
            ("cm_spoiler", &self.cm_spoiler),
            ("cm_ground_effect", &self.cm_ground_effect),
        ]
    }

    /// The scalar coefficients by field name.
    pub fn scalars(&self) -> [(&'static str, f64); 19] {
        [
            ("cl_q", self.cl_q),
            ("cd0", self.cd0),
            ("cd_gear", self.cd_gear),
            ("oswald_efficiency", self.oswald_efficiency),
            ("cy_beta_per_rad", self.cy_beta_per_rad),
            ("cl_roll_beta_per_rad", self.cl_roll_beta_per_rad),
            ("cl_roll_p", self.cl_roll_p),
            ("cl_roll_r", self.cl_roll_r),
            ("cn_beta_per_rad", self.cn_beta_per_rad),
            ("cn_p", self.cn_p),
            ("cn_r", self.cn_r),
            ("cm_q", self.cm_q),
            ("cl_elevator_per_rad", self.cl_elevator_per_rad),
            ("cm_elevator_per_rad", self.cm_elevator_per_rad),
            ("cl_roll_aileron_per_rad", self.cl_roll_aileron_per_rad),
            ("cn_aileron_per_rad", self.cn_aileron_per_rad),
            ("cy_rudder_per_rad", self.cy_rudder_per_rad),
            ("cl_roll_rudder_per_rad", self.cl_roll_rudder_per_rad),
            ("cn_rudder_per_rad", self.cn_rudder_per_rad),
        ]
    }
}

/// What the aerodynamics see at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AeroInputs {
    pub alpha_rad: f64,
    pub beta_rad: f64,
    pub true_airspeed_mps: f64,
    pub air_density_kg_m3: f64,
    pub mach: f64,
    pub flap_rad: f64,
    /// Spoiler position, fraction of full travel.
    pub spoiler_position: f64,
    pub body_rates_radps: Vec3<Body>,
    /// Height of the aerodynamic reference point above the runway.
    pub height_m: f64,
    pub surfaces: Surfaces,
    /// `[alpha, beta].sin_cos()` when the caller has them from the air
    /// velocity's components (the simulator's air data: the same angles'
    /// sines and cosines to rounding, without the trigonometry); `None`:
    /// computed from `alpha_rad` and `beta_rad`.
    pub wind_axes_sin_cos: Option<[(f64, f64); 2]>,
}

/// Control-surface deflections (rad); zero is the neutral the tables are
/// built at (what the ground roll flies).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Surfaces {
    pub elevator_rad: f64,
    pub aileron_rad: f64,
    pub rudder_rad: f64,
}

/// Lift, drag, side force (wind axes) and roll, pitch, yaw (body axes) coefficients.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Coefficients {
    pub cl: f64,
    pub cd: f64,
    pub cy: f64,
    pub c_roll: f64,
    pub c_pitch: f64,
    pub c_yaw: f64,
}

/// Aerodynamic force and moment about the CG, body axes.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AeroForces {
    pub force_body_n: Vec3<Body>,
    pub moment_body_n_m: Vec3<Body>,
    pub coefficients: Coefficients,
}

/// The table terms that depend on the flap and spoiler positions alone:
/// the simulator holds both over a rigid-body step, so it looks these up
/// once per step rather than in every derivative evaluation.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SurfaceTerms {
    pub cl_flap: f64,
    pub cl_spoiler: f64,
    pub cd_flap: f64,
    pub cd_spoiler: f64,
    pub cm_flap: f64,
    pub cm_spoiler: f64,
}

impl SurfaceTerms {
    /// The terms at flap deflection `flap_rad` and spoiler position
    /// `spoiler_position` (fraction of full travel).
    pub fn at(t: &AeroTables, flap_rad: f64, spoiler_position: f64) -> Self {
        Self {
            cl_flap: t.cl_flap.eval(flap_rad),
            cl_spoiler: t.cl_spoiler.eval(spoiler_position),
            cd_flap: t.cd_flap.eval(flap_rad),
            cd_spoiler: t.cd_spoiler.eval(spoiler_position),
            cm_flap: t.cm_flap.eval(flap_rad),
            cm_spoiler: t.cm_spoiler.eval(spoiler_position),
        }
    }
}

/// The coefficient build-up.
pub fn coefficients(t: &AeroTables, r: &Reference, s: &AeroInputs) -> Coefficients {
    coefficients_with(t, r, s, &SurfaceTerms::at(t, s.flap_rad, s.spoiler_position))
}

/// [`coefficients`] with the flap and spoiler terms looked up already
/// (`terms` must be [`SurfaceTerms::at`] `s.flap_rad`, `s.spoiler_position`).
pub fn coefficients_with(
    t: &AeroTables,
    r: &Reference,
    s: &AeroInputs,
    terms: &SurfaceTerms,
) -> Coefficients {
    debug_assert_eq!(*terms, SurfaceTerms::at(t, s.flap_rad, s.spoiler_position));
    let v = s.true_airspeed_mps.max(RATE_NONDIM_MIN_SPEED_MPS);
    let w = s.body_rates_radps;
    let p_hat = w.x() * r.wing_span_m / (2.0 * v);
    let q_hat = w.y() * r.mean_chord_m / (2.0 * v);
    let r_hat = w.z() * r.wing_span_m / (2.0 * v);
    let h_over_b = s.height_m.max(0.0) / r.wing_span_m;
    let d = s.surfaces;
    let cl_free = t.cl_alpha.eval(s.alpha_rad)
        + terms.cl_flap
        + terms.cl_spoiler
        + t.cl_q * q_hat
        + t.cl_elevator_per_rad * d.elevator_rad;
    let cl = cl_free * t.cl_ground_effect.eval(h_over_b);
    let induced = cl * cl / (std::f64::consts::PI * t.oswald_efficiency * r.aspect_ratio())
        * t.cd_induced_ground_effect.eval(h_over_b);
    let cd = t.cd0 + t.cd_gear + terms.cd_flap + terms.cd_spoiler + t.cd_mach.eval(s.mach) + induced;
    Coefficients {
        cl,
        cd,
        cy: t.cy_beta_per_rad * s.beta_rad + t.cy_rudder_per_rad * d.rudder_rad,
        c_roll: t.cl_roll_beta_per_rad * s.beta_rad
            + t.cl_roll_p * p_hat
            + t.cl_roll_r * r_hat
            + t.cl_roll_aileron_per_rad * d.aileron_rad
            + t.cl_roll_rudder_per_rad * d.rudder_rad,
        c_pitch: t.cm_alpha.eval(s.alpha_rad)
            + terms.cm_flap
            + terms.cm_spoiler
            + t.cm_ground_effect.eval(h_over_b)
            + t.cm_q * q_hat
            + t.cm_elevator_per_rad * d.elevator_rad,
        c_yaw: t.cn_beta_per_rad * s.beta_rad
            + t.cn_p * p_hat
            + t.cn_r * r_hat
            + t.cn_aileron_per_rad * d.aileron_rad
            + t.cn_rudder_per_rad * d.rudder_rad,
    }
}

/// Rotate a wind-axis vector into body axes: `C_body_wind = Ry(-alpha) Rz(beta)`,
/// whose first column (the wind x axis) is the air velocity's direction
/// `(cos a cos b, sin b, sin a cos b)`.
fn wind_to_body((sa, ca): (f64, f64), (sb, cb): (f64, f64), v: [f64; 3]) -> Vec3<Body> {
    Vec3::new(
        ca * cb * v[0] - ca * sb * v[1] - sa * v[2],
        sb * v[0] + cb * v[1],
        sa * cb * v[0] - sa * sb * v[1] + ca * v[2],
    )
}

/// Force and moment about the CG; `arp_from_cg` is the aerodynamic reference
/// point relative to the CG.
pub fn aero_forces(t: &AeroTables, r: &Reference, arp_from_cg: Vec3<Body>, s: &AeroInputs) -> AeroForces {
    aero_forces_with(
        t,
        r,
        arp_from_cg,
        s,
        &SurfaceTerms::at(t, s.flap_rad, s.spoiler_position),
    )
}

/// [`aero_forces`] with the flap and spoiler terms looked up already (see
/// [`coefficients_with`]).
pub fn aero_forces_with(
    t: &AeroTables,
    r: &Reference,
    arp_from_cg: Vec3<Body>,
    s: &AeroInputs,
    terms: &SurfaceTerms,
) -> AeroForces {
    let c = coefficients_with(t, r, s, terms);
    let qs = 0.5 * s.air_density_kg_m3 * s.true_airspeed_mps * s.true_airspeed_mps * r.wing_area_m2;
    // Wind axes: drag along -x, side force along +y, lift along -z.
    let [sin_cos_alpha, sin_cos_beta] = s
        .wind_axes_sin_cos
        .unwrap_or_else(|| [s.alpha_rad.sin_cos(), s.beta_rad.sin_cos()]);
    let force = wind_to_body(sin_cos_alpha, sin_cos_beta, [-qs * c.cd, qs * c.cy, -qs * c.cl]);
    let about_arp = Vec3::<Body>::new(
        qs * r.wing_span_m * c.c_roll,
        qs * r.mean_chord_m * c.c_pitch,
        qs * r.wing_span_m * c.c_yaw,
    );
    let (a, f) = (arp_from_cg, force);
    let transfer = Vec3::<Body>::new(
        a.y() * f.z() - a.z() * f.y(),
        a.z() * f.x() - a.x() * f.z(),
        a.x() * f.y() - a.y() * f.x(),
    );
    AeroForces {
        force_body_n: force,
        moment_body_n_m: Vec3::new(
            about_arp.x() + transfer.x(),
            about_arp.y() + transfer.y(),
            about_arp.z() + transfer.z(),
        ),
        coefficients: c,
    }
}
