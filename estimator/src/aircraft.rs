//! A priori aircraft data: the aircraft file.
//!
//! Everything the equilibrium needs that a flight-data recorder does not
//! record lives here: mass properties, where the tyres touch the runway
//! relative to the CG, the aerodynamic build-up and the engines' thrust lines.
//! The file is TOML so that an engineer can read, diff and review it; every
//! field is SI and named with its unit. Geometry is given in body axes
//! relative to a fixed reference point (`geometry.reference_point`, e.g. the
//! nominal CG) so that a CG shift is one number (`mass.cg_m`) rather than an
//! edit of every position.

use crate::frames::{Body, Vec3};
use nalgebra::Matrix3;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// Errors from reading or checking an aircraft file. Each names the file and
/// the offending field so the user can fix it without guessing.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum AircraftError {
    #[error("aircraft file {origin}: {message}")]
    Parse { origin: String, message: String },
    #[error("aircraft file {origin}: `{field}` = {value}: {reason}")]
    Invalid {
        origin: String,
        field: String,
        value: String,
        reason: &'static str,
    },
    #[error("aircraft file {origin}: cannot read: {message}")]
    Io { origin: String, message: String },
}

/// Mass properties.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MassProperties {
    /// Default (landing) mass; an FDR-derived gross weight overrides it per sample.
    pub mass_kg: f64,
    /// CG position relative to the geometry reference point, body axes.
    pub cg_m: [f64; 3],
    /// Inertia tensor about the CG in body axes: Ixx, Iyy, Izz and the
    /// product of inertia Ixz (positive as in `I = [[Ixx,0,-Ixz],[0,Iyy,0],[-Ixz,0,Izz]]`).
    pub ixx_kg_m2: f64,
    pub iyy_kg_m2: f64,
    pub izz_kg_m2: f64,
    #[serde(default)]
    pub ixz_kg_m2: f64,
}

/// Wing reference geometry.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Geometry {
    pub wing_area_m2: f64,
    pub wing_span_m: f64,
    pub mean_chord_m: f64,
    /// Aerodynamic reference point (quarter chord of the MAC), relative to the
    /// geometry reference point, body axes.
    pub aero_reference_point_m: [f64; 3],
    /// Fuselage length, for drawing only.
    pub fuselage_length_m: f64,
}

/// One tyre.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Tyre {
    /// Designation, e.g. "H22x8.25-10 12PR TL".
    pub designation: String,
    pub diameter_m: f64,
    pub width_m: f64,
    pub inflation_pressure_pa: f64,
    /// Wheel plus tyre polar moment of inertia about the axle.
    pub wheel_inertia_kg_m2: f64,
    /// A priori free-rolling resistance coefficient at low speed (carcass
    /// hysteresis); the estimator subtracts the nose wheel's share from the
    /// longitudinal friction to isolate main-gear braking.
    pub rolling_resistance: f64,
    /// Increase of the rolling-resistance coefficient per m/s of ground speed.
    #[serde(default)]
    pub rolling_resistance_per_mps: f64,
}

/// One oleo strut, sized for the simulator (the estimator does not need it).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Strut {
    pub stiffness_n_per_m: f64,
    pub damping_n_s_per_m: f64,
    pub max_stroke_m: f64,
}

/// One landing-gear leg.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Gear {
    /// Tyre contact point with the strut at its static deflection, relative to
    /// the geometry reference point, body axes.
    pub contact_m: [f64; 3],
    /// Number of wheels on the leg.
    pub wheels: u32,
    pub tyre: Tyre,
    pub strut: Strut,
    /// Maximum brake torque per wheel (0 for an unbraked leg).
    #[serde(default)]
    pub max_brake_torque_n_m: f64,
    /// Maximum nose-wheel steering angle (0 when not steerable).
    #[serde(default)]
    pub max_steering_rad: f64,
}

/// Tricycle gear.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LandingGear {
    pub nose: Gear,
    pub left: Gear,
    pub right: Gear,
}

/// One engine.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Engine {
    pub name: String,
    /// Thrust application point relative to the geometry reference point, body axes.
    pub position_m: [f64; 3],
    /// Thrust-line incidence: positive nose-up, rotating the thrust vector
    /// from body x toward body -z.
    pub incidence_rad: f64,
    /// Thrust-line toe: positive toward body +y.
    #[serde(default)]
    pub toe_rad: f64,
    /// Sea-level static maximum thrust.
    pub max_thrust_n: f64,
    /// Idle thrust at rest (sim).
    pub idle_thrust_n: f64,
    /// Maximum reverse thrust magnitude (sim); 0 without reversers.
    #[serde(default)]
    pub max_reverse_thrust_n: f64,
    /// Net thrust from a recorded N1 or EPR, for recordings without a thrust
    /// channel (optional; see [`crate::thrust`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub thrust_model: Option<crate::thrust::ThrustModel>,
}

/// Ground effect on lift and induced drag as a function of height over span.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GroundEffect {
    /// Fractional lift increase in ground contact: CL *= 1 + dcl * exp(-h/(decay*b)).
    pub lift_increase: f64,
    pub lift_decay_span_fraction: f64,
    /// Scale of McCormick's induced-drag reduction in ground effect (a
    /// fittable factor): the induced drag is multiplied by
    /// `1 - s (1 - phi(h))` with McCormick's `phi`. Default 1: McCormick's
    /// factor as is (older files); 0 turns ground effect on induced drag off.
    #[serde(default = "one")]
    pub induced_drag_reduction_scale: f64,
}

fn one() -> f64 {
    1.0
}

/// Aerodynamic build-up. Forces in wind axes, moments in body axes about the
/// aerodynamic reference point; rates are non-dimensionalised with b/2V
/// (p, r) and c/2V (q).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AeroModel {
    pub cl0: f64,
    pub cl_alpha_per_rad: f64,
    pub cl_flap_per_rad: f64,
    /// Lift change at full spoiler deployment (negative).
    pub cl_spoiler: f64,
    pub cl_q: f64,
    pub cd0: f64,
    /// Landing gear down drag increment.
    pub cd_gear: f64,
    pub cd_flap_per_rad: f64,
    /// Drag change at full spoiler deployment.
    pub cd_spoiler: f64,
    /// Induced drag factor k in CD = ... + k CL^2 (out of ground effect).
    pub cd_induced_k: f64,
    pub cy_beta_per_rad: f64,
    pub cl_roll_beta_per_rad: f64,
    pub cl_roll_p: f64,
    pub cl_roll_r: f64,
    pub cm0: f64,
    pub cm_alpha_per_rad: f64,
    pub cm_flap_per_rad: f64,
    pub cm_spoiler: f64,
    pub cm_q: f64,
    pub cn_beta_per_rad: f64,
    pub cn_p: f64,
    pub cn_r: f64,
    pub ground_effect: GroundEffect,
    // ---- terms added with issue 9; all optional, 0 (or linear) by default
    // so that older files give identical results.
    /// Drag rising with angle of attack beyond the induced drag of the lift
    /// (fuselage and flap profile drag): `CD += cd_alpha alpha + cd_alpha2 alpha^2`.
    #[serde(default)]
    pub cd_alpha_per_rad: f64,
    #[serde(default)]
    pub cd_alpha2_per_rad2: f64,
    /// Drag due to sideslip: `CD += cd_beta2 beta^2` (symmetric in beta).
    #[serde(default)]
    pub cd_beta2_per_rad2: f64,
    /// Elevator (positive trailing edge down) lift and pitching moment.
    #[serde(default)]
    pub cl_elevator_per_rad: f64,
    #[serde(default)]
    pub cm_elevator_per_rad: f64,
    /// Trimmable horizontal stabiliser (positive leading edge up, i.e.
    /// nose-down trim) lift and pitching moment.
    #[serde(default)]
    pub cl_stabiliser_per_rad: f64,
    #[serde(default)]
    pub cm_stabiliser_per_rad: f64,
    /// Spoiler effectiveness curve: points `[deployment fraction,
    /// effectiveness]` with the fraction rising from 0 to 1 and the
    /// effectiveness (the fraction of the full-deployment `cl_spoiler`,
    /// `cd_spoiler`, `cm_spoiler` increments) from 0 to 1, interpolated
    /// linearly. Empty (default): effectiveness equals the deployment
    /// (the linear term of older files).
    #[serde(default)]
    pub spoiler_effectiveness: Vec<[f64; 2]>,
}

impl AeroModel {
    /// Every lift coefficient of the build-up times `k` (CL0, alpha, flap,
    /// spoiler, pitch rate, elevator, stabiliser). One list, so that a lift
    /// term added to the model is scaled by every user of a lift factor
    /// (self-calibration, the sensitivity analyses).
    pub fn scale_lift(&mut self, k: f64) {
        for c in [
            &mut self.cl0,
            &mut self.cl_alpha_per_rad,
            &mut self.cl_flap_per_rad,
            &mut self.cl_spoiler,
            &mut self.cl_q,
            &mut self.cl_elevator_per_rad,
            &mut self.cl_stabiliser_per_rad,
        ] {
            *c *= k;
        }
    }

    /// The drag build-up's parasite and attitude terms times `k` (CD0, gear,
    /// flap, alpha, alpha squared, sideslip squared). The spoiler increment
    /// and the induced-drag factor are left to the caller, whose scaling of
    /// them differs (self-calibration gives the spoiler its own factor and
    /// keeps induced drag consistent with a lift scale).
    pub fn scale_parasite_drag(&mut self, k: f64) {
        for c in [
            &mut self.cd0,
            &mut self.cd_gear,
            &mut self.cd_flap_per_rad,
            &mut self.cd_alpha_per_rad,
            &mut self.cd_alpha2_per_rad2,
            &mut self.cd_beta2_per_rad2,
        ] {
            *c *= k;
        }
    }

    /// Spoiler effectiveness at deployment `fraction` (0..1).
    pub fn spoiler_effectiveness(&self, fraction: f64) -> f64 {
        let x = fraction.clamp(0.0, 1.0);
        let c = &self.spoiler_effectiveness;
        if c.is_empty() {
            return x;
        }
        match c.iter().position(|p| p[0] >= x) {
            Some(i) if i == 0 || c[i][0] == x => c[i][1],
            Some(i) => {
                let ([x0, y0], [x1, y1]) = (c[i - 1], c[i]);
                y0 + (y1 - y0) * (x - x0) / (x1 - x0)
            }
            None => c[c.len() - 1][1],
        }
    }
}

/// Where the accelerometer sits, when not at the CG.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sensors {
    /// Accelerometer position relative to the geometry reference point, body axes.
    #[serde(default)]
    pub accelerometer_m: Option<[f64; 3]>,
}

/// One-sigma uncertainties the estimator propagates into its mu uncertainty.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Uncertainty {
    /// Accelerometer noise plus resolution, per axis.
    pub specific_force_mps2: f64,
    /// Fractional error of the aerodynamic force model.
    pub aero_force_fraction: f64,
    /// Fractional error of recorded net thrust.
    pub thrust_fraction: f64,
    /// Fractional error of mass.
    pub mass_fraction: f64,
    /// Attitude (pitch) error relative to the runway, which rotates the tyre
    /// force between the runway plane and its normal.
    #[serde(default = "default_attitude_rad")]
    pub attitude_rad: f64,
    /// Accelerometer bias per axis (not reduced by smoothing or averaging).
    /// Default: 0.002 g, half an Appendix-M resolution step: a zero offset
    /// smaller than one recorded step is invisible in the recording, and
    /// servo accelerometers after installation hold 1-3 mg.
    #[serde(default = "default_bias_mps2")]
    pub specific_force_bias_mps2: f64,
    /// Fractional errors of lift (with side force and the aerodynamic
    /// moment) and of drag, independent of each other; each defaults to
    /// `aero_force_fraction`.
    #[serde(default)]
    pub lift_fraction: Option<f64>,
    #[serde(default)]
    pub drag_fraction: Option<f64>,
    /// The recorded attitude's own noise before its quantisation (rad, one
    /// sigma: the attitude source's noise and the airframe's vibration).
    /// It is the smoothed attitude noise term of `mu_sigma`, and it dithers
    /// the quantisation: over a phase the resolution's error averages by
    /// the noise's characteristic function at the steps' harmonics
    /// ([`crate::uncertainty::quantisation_mean_factor`]; 0.67 of it left
    /// for noise of a tenth of a step). Absent (older files): `attitude_rad`
    /// stands for the noise as well and no dither is credited, the
    /// conservative reading.
    #[serde(default)]
    pub attitude_noise_rad: Option<f64>,
    /// One sigma of the engines' thrust-line incidence (rad, a common error
    /// of every engine's `incidence_rad`). The approach's pitching-moment
    /// rows see the thrust through its moment arm; with the incidence
    /// uncertain, its error is a nuisance of the self-calibration
    /// (`calibrate::lsq`, beside the rolling resistance), so the moment
    /// rows do not fit the thrust scale to a wrong thrust line. Default 0:
    /// the geometry taken as exact (older files).
    #[serde(default)]
    pub thrust_incidence_rad: f64,
}

fn default_bias_mps2() -> f64 {
    0.002 * crate::G0_MPS2
}

impl Uncertainty {
    pub fn lift_fraction(&self) -> f64 {
        self.lift_fraction.unwrap_or(self.aero_force_fraction)
    }
    pub fn drag_fraction(&self) -> f64 {
        self.drag_fraction.unwrap_or(self.aero_force_fraction)
    }
    /// The attitude noise of the smoothed-noise term: the declared
    /// `attitude_noise_rad`, else `attitude_rad`.
    pub fn attitude_noise(&self) -> f64 {
        self.attitude_noise_rad.unwrap_or(self.attitude_rad)
    }
    /// The noise that dithers the attitude's quantisation: the declared
    /// `attitude_noise_rad`, else none.
    pub fn attitude_dither_rad(&self) -> f64 {
        self.attitude_noise_rad.unwrap_or(0.0)
    }
}

/// The Appendix M 0.5 deg pitch resolution as uniform quantisation noise.
fn default_attitude_rad() -> f64 {
    0.5f64.to_radians() / 12f64.sqrt()
}

impl Default for Uncertainty {
    fn default() -> Self {
        Self {
            specific_force_mps2: 0.004 * crate::G0_MPS2 / 12f64.sqrt(),
            aero_force_fraction: 0.05,
            thrust_fraction: 0.02,
            mass_fraction: 0.01,
            attitude_rad: default_attitude_rad(),
            specific_force_bias_mps2: default_bias_mps2(),
            lift_fraction: None,
            drag_fraction: None,
            attitude_noise_rad: None,
            thrust_incidence_rad: 0.0,
        }
    }
}

/// The whole aircraft file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Aircraft {
    pub name: String,
    pub mass: MassProperties,
    pub geometry: Geometry,
    pub gear: LandingGear,
    pub engines: Vec<Engine>,
    pub aero: AeroModel,
    #[serde(default)]
    pub sensors: Sensors,
    #[serde(default)]
    pub uncertainty: Uncertainty,
}

/// Maximum engines the allocation-free per-sample path carries.
pub const MAX_ENGINES: usize = 4;

/// The default aircraft file shipped with the crate.
pub const DEFAULT_AIRCRAFT_TOML: &str = include_str!("../aircraft/bizjet.toml");

impl Aircraft {
    /// The shipped light twin-jet.
    pub fn default_bizjet() -> Self {
        Self::from_toml_str(DEFAULT_AIRCRAFT_TOML, "estimator/aircraft/bizjet.toml")
            .expect("the shipped aircraft file is valid (checked by tests)")
    }

    /// Parse and check. `origin` names the input in errors (a path or a label).
    pub fn from_toml_str(text: &str, origin: &str) -> Result<Self, AircraftError> {
        let a: Aircraft = toml::from_str(text).map_err(|e| AircraftError::Parse {
            origin: origin.to_string(),
            message: e.to_string().trim_end().to_string(),
        })?;
        a.validate(origin)?;
        Ok(a)
    }

    pub fn from_file(path: &Path) -> Result<Self, AircraftError> {
        let origin = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| AircraftError::Io {
            origin: origin.clone(),
            message: e.to_string(),
        })?;
        Self::from_toml_str(&text, &origin)
    }

    /// Inertia tensor about the CG, body axes.
    pub fn inertia_kg_m2(&self) -> Matrix3<f64> {
        let m = &self.mass;
        Matrix3::new(
            m.ixx_kg_m2,
            0.0,
            -m.ixz_kg_m2,
            0.0,
            m.iyy_kg_m2,
            0.0,
            -m.ixz_kg_m2,
            0.0,
            m.izz_kg_m2,
        )
    }

    fn relative_to_cg(&self, p: [f64; 3]) -> Vec3<Body> {
        Vec3::from_array(p) - Vec3::from_array(self.mass.cg_m)
    }

    /// Gear contact points relative to the CG: nose, left, right.
    pub fn gear_contacts_from_cg(&self) -> [Vec3<Body>; 3] {
        [
            self.relative_to_cg(self.gear.nose.contact_m),
            self.relative_to_cg(self.gear.left.contact_m),
            self.relative_to_cg(self.gear.right.contact_m),
        ]
    }
    pub fn aero_reference_from_cg(&self) -> Vec3<Body> {
        self.relative_to_cg(self.geometry.aero_reference_point_m)
    }
    pub fn accelerometer_from_cg(&self) -> Option<Vec3<Body>> {
        self.sensors.accelerometer_m.map(|p| self.relative_to_cg(p))
    }
    pub fn engine_position_from_cg(&self, i: usize) -> Vec3<Body> {
        self.relative_to_cg(self.engines[i].position_m)
    }
    /// Unit thrust direction of engine `i`, body axes.
    pub fn engine_thrust_direction(&self, i: usize) -> Vec3<Body> {
        let e = &self.engines[i];
        Vec3::new(
            e.incidence_rad.cos() * e.toe_rad.cos(),
            e.toe_rad.sin() * e.incidence_rad.cos(),
            -e.incidence_rad.sin(),
        )
    }

    /// Height of the aerodynamic reference point above a level runway with
    /// the aircraft at rest on its gear (struts at static deflection): the
    /// ground-effect height the estimator uses when no height is recorded.
    /// Derived from the geometry rather than given, so the two cannot disagree.
    pub fn aero_height_on_ground_m(&self) -> f64 {
        let loads = self.static_gear_loads_n(self.mass.mass_kg);
        let contacts = self.gear_contacts_from_cg();
        let total: f64 = loads.iter().sum();
        let z_contact: f64 = contacts.iter().zip(loads).map(|(c, n)| c.z() * n).sum::<f64>() / total;
        z_contact - self.aero_reference_from_cg().z()
    }

    /// Static gear loads on level ground (N): nose, left, right; from the CG
    /// position alone, which is what the at-rest check holds the sim to.
    pub fn static_gear_loads_n(&self, mass_kg: f64) -> [f64; 3] {
        let [n, l, r] = self.gear_contacts_from_cg();
        let w = mass_kg * crate::G0_MPS2;
        let x_main = 0.5 * (l.x() + r.x());
        let nose = w * (-x_main) / (n.x() - x_main);
        let main = w - nose;
        // Lateral split from the roll balance about the CG.
        let left = main * r.y() / (r.y() - l.y());
        [nose, left, main - left]
    }

    /// Check the physics of the file; the first problem found is reported by field name.
    pub fn validate(&self, origin: &str) -> Result<(), AircraftError> {
        let bad = |field: String, value: String, reason: &'static str| {
            Err(AircraftError::Invalid {
                origin: origin.to_string(),
                field,
                value,
                reason,
            })
        };
        macro_rules! positive {
            ($v:expr, $name:literal) => {
                if !($v.is_finite() && $v > 0.0) {
                    return bad(
                        $name.to_string(),
                        format!("{}", $v),
                        "must be a positive finite number",
                    );
                }
            };
        }
        macro_rules! non_negative {
            ($v:expr, $name:literal) => {
                if !($v.is_finite() && $v >= 0.0) {
                    return bad(
                        $name.to_string(),
                        format!("{}", $v),
                        "must be zero or positive",
                    );
                }
            };
        }
        macro_rules! finite3 {
            ($v:expr, $name:literal) => {
                if !$v.iter().all(|c: &f64| c.is_finite()) {
                    return bad(
                        $name.to_string(),
                        format!("{:?}", $v),
                        "must be three finite numbers",
                    );
                }
            };
        }
        let m = &self.mass;
        positive!(m.mass_kg, "mass.mass_kg");
        finite3!(m.cg_m, "mass.cg_m");
        positive!(m.ixx_kg_m2, "mass.ixx_kg_m2");
        positive!(m.iyy_kg_m2, "mass.iyy_kg_m2");
        positive!(m.izz_kg_m2, "mass.izz_kg_m2");
        if !m.ixz_kg_m2.is_finite() {
            return bad(
                "mass.ixz_kg_m2".to_string(),
                format!("{}", m.ixz_kg_m2),
                "must be finite",
            );
        }
        if self.inertia_kg_m2().cholesky().is_none() {
            return bad(
                "mass.ixz_kg_m2".to_string(),
                format!("{}", m.ixz_kg_m2),
                "inertia tensor is not positive definite (Ixz^2 must be below Ixx*Izz)",
            );
        }
        // Triangle inequalities of a physical rigid body.
        if m.ixx_kg_m2 + m.iyy_kg_m2 < m.izz_kg_m2
            || m.iyy_kg_m2 + m.izz_kg_m2 < m.ixx_kg_m2
            || m.ixx_kg_m2 + m.izz_kg_m2 < m.iyy_kg_m2
        {
            return bad(
                "mass.izz_kg_m2".to_string(),
                format!("{}", m.izz_kg_m2),
                "principal inertias violate the triangle inequality of a rigid body",
            );
        }
        let g = &self.geometry;
        positive!(g.wing_area_m2, "geometry.wing_area_m2");
        positive!(g.wing_span_m, "geometry.wing_span_m");
        positive!(g.mean_chord_m, "geometry.mean_chord_m");
        positive!(g.fuselage_length_m, "geometry.fuselage_length_m");
        finite3!(g.aero_reference_point_m, "geometry.aero_reference_point_m");
        if self.relative_to_cg(g.aero_reference_point_m).z()
            >= self.relative_to_cg(self.gear.left.contact_m).z()
        {
            return bad(
                "geometry.aero_reference_point_m".to_string(),
                format!("{:?}", g.aero_reference_point_m),
                "the aerodynamic reference point must be above the tyre contact points",
            );
        }

        for (leg, name) in [
            (&self.gear.nose, "nose"),
            (&self.gear.left, "left"),
            (&self.gear.right, "right"),
        ] {
            let p = |field: &str| format!("gear.{name}.{field}");
            if !leg.contact_m.iter().all(|c| c.is_finite()) {
                return bad(
                    p("contact_m"),
                    format!("{:?}", leg.contact_m),
                    "must be three finite numbers",
                );
            }
            let t = &leg.tyre;
            let s = &leg.strut;
            for (field, v) in [
                ("tyre.diameter_m", t.diameter_m),
                ("tyre.width_m", t.width_m),
                ("tyre.inflation_pressure_pa", t.inflation_pressure_pa),
                ("tyre.wheel_inertia_kg_m2", t.wheel_inertia_kg_m2),
                ("strut.stiffness_n_per_m", s.stiffness_n_per_m),
                ("strut.max_stroke_m", s.max_stroke_m),
            ] {
                if !(v.is_finite() && v > 0.0) {
                    return bad(p(field), format!("{v}"), "must be a positive finite number");
                }
            }
            for (field, v) in [
                ("strut.damping_n_s_per_m", s.damping_n_s_per_m),
                ("max_brake_torque_n_m", leg.max_brake_torque_n_m),
                ("max_steering_rad", leg.max_steering_rad),
                ("tyre.rolling_resistance_per_mps", t.rolling_resistance_per_mps),
            ] {
                if !(v.is_finite() && v >= 0.0) {
                    return bad(p(field), format!("{v}"), "must be zero or positive");
                }
            }
            if !(t.rolling_resistance.is_finite() && (0.0..0.5).contains(&t.rolling_resistance)) {
                return bad(
                    p("tyre.rolling_resistance"),
                    format!("{}", t.rolling_resistance),
                    "must be in [0, 0.5)",
                );
            }
            if leg.wheels == 0 {
                return bad(p("wheels"), "0".into(), "a gear leg needs at least one wheel");
            }
        }
        let [n, l, r] = self.gear_contacts_from_cg();
        if n.x() <= l.x().max(r.x()) {
            return bad(
                "gear.nose.contact_m".to_string(),
                format!("{:?}", self.gear.nose.contact_m),
                "nose gear must be ahead of (larger x than) both main gears",
            );
        }
        if !(n.x() > 0.0 && l.x() < 0.0 && r.x() < 0.0) {
            return bad(
                "mass.cg_m".to_string(),
                format!("{:?}", self.mass.cg_m),
                "the CG must lie between the nose gear and the main gears (tricycle)",
            );
        }
        if !(l.y() < 0.0 && r.y() > 0.0) {
            return bad(
                "gear.left.contact_m".to_string(),
                format!("{:?}", self.gear.left.contact_m),
                "left main gear must be at negative y and right at positive y (body y is right)",
            );
        }
        if !(n.z() > 0.0 && l.z() > 0.0 && r.z() > 0.0) {
            return bad(
                "gear.nose.contact_m".to_string(),
                format!("{:?}", self.gear.nose.contact_m),
                "tyre contact points must be below the CG (positive body z)",
            );
        }
        if self.engines.is_empty() || self.engines.len() > MAX_ENGINES {
            return bad(
                "engines".to_string(),
                format!("{} engines", self.engines.len()),
                "between 1 and 4 engines are supported",
            );
        }
        for (i, e) in self.engines.iter().enumerate() {
            if !e.position_m.iter().all(|c| c.is_finite()) {
                return bad(
                    format!("engines[{i}].position_m"),
                    format!("{:?}", e.position_m),
                    "must be three finite numbers",
                );
            }
            if !(e.incidence_rad.is_finite() && e.incidence_rad.abs() < 0.5) {
                return bad(
                    format!("engines[{i}].incidence_rad"),
                    format!("{}", e.incidence_rad),
                    "must be finite and below 0.5 rad",
                );
            }
            if !(e.toe_rad.is_finite() && e.toe_rad.abs() < 0.5) {
                return bad(
                    format!("engines[{i}].toe_rad"),
                    format!("{}", e.toe_rad),
                    "must be finite and below 0.5 rad",
                );
            }
            if !(e.max_thrust_n.is_finite() && e.max_thrust_n > 0.0) {
                return bad(
                    format!("engines[{i}].max_thrust_n"),
                    format!("{}", e.max_thrust_n),
                    "must be a positive finite number",
                );
            }
            if !(e.idle_thrust_n.is_finite() && (0.0..=e.max_thrust_n).contains(&e.idle_thrust_n)) {
                return bad(
                    format!("engines[{i}].idle_thrust_n"),
                    format!("{}", e.idle_thrust_n),
                    "must be between 0 and max_thrust_n",
                );
            }
            if let Some(m) = &e.thrust_model {
                if let Err((field, reason)) = m.check() {
                    return bad(
                        format!("engines[{i}].thrust_model.{field}"),
                        format!("{:?}", m),
                        reason,
                    );
                }
            }
            if !(e.max_reverse_thrust_n.is_finite() && e.max_reverse_thrust_n >= 0.0) {
                return bad(
                    format!("engines[{i}].max_reverse_thrust_n"),
                    format!("{}", e.max_reverse_thrust_n),
                    "must be zero or positive",
                );
            }
        }
        let a = &self.aero;
        let coeffs = [
            ("aero.cl0", a.cl0),
            ("aero.cl_alpha_per_rad", a.cl_alpha_per_rad),
            ("aero.cl_flap_per_rad", a.cl_flap_per_rad),
            ("aero.cl_spoiler", a.cl_spoiler),
            ("aero.cl_q", a.cl_q),
            ("aero.cd_flap_per_rad", a.cd_flap_per_rad),
            ("aero.cd_spoiler", a.cd_spoiler),
            ("aero.cy_beta_per_rad", a.cy_beta_per_rad),
            ("aero.cl_roll_beta_per_rad", a.cl_roll_beta_per_rad),
            ("aero.cl_roll_p", a.cl_roll_p),
            ("aero.cl_roll_r", a.cl_roll_r),
            ("aero.cm0", a.cm0),
            ("aero.cm_alpha_per_rad", a.cm_alpha_per_rad),
            ("aero.cm_flap_per_rad", a.cm_flap_per_rad),
            ("aero.cm_spoiler", a.cm_spoiler),
            ("aero.cm_q", a.cm_q),
            ("aero.cn_beta_per_rad", a.cn_beta_per_rad),
            ("aero.cn_p", a.cn_p),
            ("aero.cn_r", a.cn_r),
            ("aero.ground_effect.lift_increase", a.ground_effect.lift_increase),
            ("aero.cd_alpha_per_rad", a.cd_alpha_per_rad),
            ("aero.cl_elevator_per_rad", a.cl_elevator_per_rad),
            ("aero.cm_elevator_per_rad", a.cm_elevator_per_rad),
            ("aero.cl_stabiliser_per_rad", a.cl_stabiliser_per_rad),
            ("aero.cm_stabiliser_per_rad", a.cm_stabiliser_per_rad),
        ];
        for (name, v) in coeffs {
            if !v.is_finite() {
                return bad(name.to_string(), format!("{v}"), "must be finite");
            }
        }
        non_negative!(a.cd0, "aero.cd0");
        non_negative!(a.cd_gear, "aero.cd_gear");
        non_negative!(a.cd_induced_k, "aero.cd_induced_k");
        positive!(
            a.ground_effect.lift_decay_span_fraction,
            "aero.ground_effect.lift_decay_span_fraction"
        );
        non_negative!(a.cd_alpha2_per_rad2, "aero.cd_alpha2_per_rad2");
        non_negative!(a.cd_beta2_per_rad2, "aero.cd_beta2_per_rad2");
        let s_ge = a.ground_effect.induced_drag_reduction_scale;
        if !(s_ge.is_finite() && (0.0..=2.0).contains(&s_ge)) {
            return bad(
                "aero.ground_effect.induced_drag_reduction_scale".to_string(),
                format!("{s_ge}"),
                "must be in [0, 2]",
            );
        }
        let curve = &a.spoiler_effectiveness;
        for (i, p) in curve.iter().enumerate() {
            let ordered = i == 0 || (p[0] > curve[i - 1][0] && p[1] >= curve[i - 1][1]);
            if !(p.iter().all(|v| v.is_finite() && (0.0..=1.0).contains(v)) && ordered) {
                return bad(
                    format!("aero.spoiler_effectiveness[{i}]"),
                    format!("{p:?}"),
                    "points must be [fraction, effectiveness] in [0, 1], fraction strictly rising, effectiveness not falling",
                );
            }
        }
        if let Some(p) = self.sensors.accelerometer_m {
            finite3!(p, "sensors.accelerometer_m");
        }
        let u = &self.uncertainty;
        non_negative!(u.specific_force_mps2, "uncertainty.specific_force_mps2");
        non_negative!(u.aero_force_fraction, "uncertainty.aero_force_fraction");
        non_negative!(u.thrust_fraction, "uncertainty.thrust_fraction");
        non_negative!(u.mass_fraction, "uncertainty.mass_fraction");
        non_negative!(u.attitude_rad, "uncertainty.attitude_rad");
        non_negative!(u.specific_force_bias_mps2, "uncertainty.specific_force_bias_mps2");
        non_negative!(u.lift_fraction(), "uncertainty.lift_fraction");
        non_negative!(u.drag_fraction(), "uncertainty.drag_fraction");
        non_negative!(u.attitude_noise(), "uncertainty.attitude_noise_rad");
        non_negative!(u.thrust_incidence_rad, "uncertainty.thrust_incidence_rad");
        Ok(())
    }
}
