//! Air data from the rigid body's state: the air-relative velocity in body
//! axes (ground velocity less the wind), TAS, alpha, beta, the height of the
//! aerodynamic reference above the runway (ground effect), and the truth
//! atmosphere at the CG's height above the field.

use crate::truth::{AirState, Atmosphere};
use estimator::frames::Rotation;
use estimator::{Body, Ned, Runway, Vec3};

/// Below this airspeed the sideslip is undefined and reported as zero.
const MIN_AIRSPEED_FOR_SIDESLIP_MPS: f64 = 1e-6;

#[derive(Clone, Copy, Debug, Default)]
pub struct AirData {
    pub true_airspeed_mps: f64,
    pub alpha_rad: f64,
    pub beta_rad: f64,
    pub mach: f64,
    /// Height of the aerodynamic reference point above the runway plane.
    pub aero_height_m: f64,
    /// CG height above the field in NED (the atmosphere's height).
    pub height_above_field_m: f64,
    pub air: AirState,
}

/// Inputs besides the state.
pub struct AirDataContext<'a> {
    pub atmosphere: &'a Atmosphere,
    pub c_ned_runway: &'a Rotation<Runway, Ned>,
    /// Aerodynamic reference point relative to the CG.
    pub aero_reference_body_m: Vec3<Body>,
    /// Air state to use instead of the atmosphere at the CG's height (the
    /// multirate scheme holds it over a rigid-body step: it changes by
    /// a few 1e-6 of itself per step on a 3 deg approach).
    pub held_air: Option<AirState>,
}

pub fn air_data(
    ctx: &AirDataContext,
    c_runway_body: &Rotation<Body, Runway>,
    position_runway_m: Vec3<Runway>,
    velocity_runway_mps: Vec3<Runway>,
    wind_runway_mps: Vec3<Runway>,
) -> AirData {
    let v_air_b = c_runway_body.apply_inverse(velocity_runway_mps - wind_runway_mps);
    let tas = v_air_b.norm();
    let beta = if tas > MIN_AIRSPEED_FOR_SIDESLIP_MPS {
        (v_air_b.y() / tas).clamp(-1.0, 1.0).asin()
    } else {
        0.0
    };
    let height_ned = -(*ctx.c_ned_runway * position_runway_m).z();
    let air = ctx
        .held_air
        .unwrap_or_else(|| ctx.atmosphere.at_height(height_ned));
    AirData {
        true_airspeed_mps: tas,
        alpha_rad: v_air_b.z().atan2(v_air_b.x()),
        beta_rad: beta,
        mach: tas / air.speed_of_sound_mps,
        aero_height_m: -(position_runway_m + *c_runway_body * ctx.aero_reference_body_m).z(),
        height_above_field_m: height_ned,
        air,
    }
}
