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
    /// `[alpha, beta].sin_cos()` from the air velocity's components:
    /// `(w, u) / |(u, w)|` and `(v / V, |(u, w)| / V)` (the identities of
    /// `atan2` and `asin`; `(0, 1)` where the angle is zero by convention).
    pub wind_axes_sin_cos: [(f64, f64); 2],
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
    let (u, v, w) = (v_air_b.x(), v_air_b.y(), v_air_b.z());
    // Air-velocity components: no overflow for `hypot` to guard.
    let uw = (u * u + w * w).sqrt();
    let (beta, sin_cos_beta) = if tas > MIN_AIRSPEED_FOR_SIDESLIP_MPS {
        let sin_beta = (v / tas).clamp(-1.0, 1.0);
        (sin_beta.asin(), (sin_beta, (uw / tas).min(1.0)))
    } else {
        (0.0, (0.0, 1.0))
    };
    let sin_cos_alpha = if uw > 0.0 { (w / uw, u / uw) } else { (0.0, 1.0) };
    let height_ned = -(*ctx.c_ned_runway * position_runway_m).z();
    let air = ctx
        .held_air
        .unwrap_or_else(|| ctx.atmosphere.at_height(height_ned));
    AirData {
        true_airspeed_mps: tas,
        alpha_rad: w.atan2(u),
        beta_rad: beta,
        mach: tas / air.speed_of_sound_mps,
        aero_height_m: -(position_runway_m + *c_runway_body * ctx.aero_reference_body_m).z(),
        height_above_field_m: height_ned,
        air,
        wind_axes_sin_cos: [sin_cos_alpha, sin_cos_beta],
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use estimator::frames::EulerAngles;

    /// The wind-axis sines and cosines from the components are those of
    /// the angles the air data report, over attitudes, winds and the
    /// zero-airspeed conventions.
    #[test]
    fn wind_axes_sin_cos_are_the_angles_own() {
        let atmosphere = Atmosphere::new(0.0, 288.15);
        let c_ned_runway = estimator::frames::RunwayOrientation {
            heading_rad: 0.4,
            gradient_rad: 0.0,
        }
        .runway_to_ned();
        let ctx = AirDataContext {
            atmosphere: &atmosphere,
            c_ned_runway: &c_ned_runway,
            aero_reference_body_m: Vec3::zero(),
            held_air: None,
        };
        let pos = Vec3::<Runway>::new(0.0, 0.0, -3.0);
        for attitude in [(0.0, 0.0, 0.0), (0.1, 0.2, -0.3), (-0.05, -0.4, 2.0)] {
            let c: Rotation<Body, Runway> =
                EulerAngles::new(attitude.0, attitude.1, attitude.2).body_to::<Runway>();
            for vel in [
                (60.0, 0.0, 2.0),
                (-5.0, 3.0, 1.0),
                (0.3, -0.2, 0.1),
                (0.0, 0.0, 0.0),
                (40.0, -12.0, -6.0),
            ] {
                let ad = air_data(
                    &ctx,
                    &c,
                    pos,
                    Vec3::new(vel.0, vel.1, vel.2),
                    Vec3::new(1.0, -2.0, 0.0),
                );
                let [(sa, ca), (sb, cb)] = ad.wind_axes_sin_cos;
                let (ea, eb) = (ad.alpha_rad.sin_cos(), ad.beta_rad.sin_cos());
                for (x, y) in [(sa, ea.0), (ca, ea.1), (sb, eb.0), (cb, eb.1)] {
                    assert!((x - y).abs() < 1e-14, "{attitude:?} {vel:?}: {x} vs {y}");
                }
            }
            // No air velocity at all: the conventions (0, 1).
            let still = air_data(&ctx, &c, pos, Vec3::zero(), Vec3::zero());
            assert_eq!(still.wind_axes_sin_cos, [(0.0, 1.0), (0.0, 1.0)]);
        }
    }
}
