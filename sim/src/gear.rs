//! One landing-gear leg: oleo strut, tyre contact and wheel spin.
//!
//! - **Strut**: a massless spring-damper along body z. Its compression is
//!   the penetration of the fully extended tyre point below the runway plane
//!   measured along the strut, its rate from the contact point's velocity;
//!   the load is `max(0, k s + c s_dot)` (no ground pull) plus a stiff
//!   bottoming spring beyond the stroke, along the runway normal.
//! - **Contact**: the tyre engineer's combined friction (braking + cornering
//!   on one friction circle) on the transient slip the tyre force follows
//!   (relaxation length `sigma`: `sigma ds/dt = (V_x - omega R) - |V_x| s`)
//!   and the slip angle of the contact point's ground velocity.
//! - **Wheel**: `I domega/dt = mu N R - T_brake - mu_rr N R` (the tyre
//!   engineer's `Wheel::derivative`), negative slip driving the wheel.

use crate::antiskid::{Wheel, WheelLoads, STOPPED_SPEED_MPS};
use crate::tyre::{self, Surface};
use estimator::frames::Rotation;
use estimator::{Body, Runway, Vec3};
use serde::Serialize;

/// Minimum longitudinal speed in the slip-angle denominator: below it the
/// slip angle is undefined and the lateral force fades out with speed.
const SLIP_ANGLE_MIN_SPEED_MPS: f64 = 1.0;
/// Velocity ratio below which [`slip_angle_rad`] is the ratio itself (2^-27).
pub const SLIP_ANGLE_SMALL_RATIO: f64 = 7.450_580_596_923_828e-9;
/// Floor on the speed passed to the slip curve (twice the tyre model's
/// static-regime speed): near standstill the force stays a tyre spring up
/// to the friction limit (an aircraft at rest stays at rest).
const TYRE_CURVE_MIN_SPEED_MPS: f64 = 2.0 * tyre::braking::STATIC_SPEED_MPS;
/// Bottoming stiffness multiplier beyond the strut's maximum stroke.
const BOTTOMING_FACTOR: f64 = 20.0;
/// Floor on the cosine of the strut axis to the runway normal, so the
/// compression along the strut stays finite at extreme attitudes (78 deg).
const STRUT_AXIS_MIN_COS: f64 = 0.2;
/// Off the ground the tread deflection (transient slip) relaxes with this time constant.
pub(crate) const AIRBORNE_SLIP_RELAXATION_S: f64 = 0.01;
/// Floor on the in-plane length of the wheel heading (a wheel pointing
/// straight down has none).
const MIN_HEADING_NORM: f64 = 1e-9;

/// Fixed data of one leg.
#[derive(Clone, Debug)]
pub struct GearLeg {
    /// Fully extended tyre bottom point relative to the CG, body axes.
    pub extended_point: Vec3<Body>,
    pub stiffness_n_per_m: f64,
    pub damping_n_s_per_m: f64,
    pub max_stroke_m: f64,
    pub tyre: tyre::Tyre,
    pub radius_m: f64,
    /// A multi-wheel leg is one equivalent wheel carrying its load.
    pub inertia_kg_m2: f64,
    pub relaxation_length_m: f64,
}

/// Truth for one gear leg at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct GearTruth {
    /// Runway-normal load (N, >= 0).
    pub normal_load_n: f64,
    /// Total tyre force on the aircraft (normal + friction), runway axes.
    pub force_runway_n: Vec3<Runway>,
    /// In-plane component along the aircraft heading, positive retarding.
    pub longitudinal_friction_n: f64,
    /// In-plane component across the heading, positive to the right.
    pub lateral_friction_n: f64,
    pub strut_compression_m: f64,
    pub wheel_speed_radps: f64,
    /// Kinematic slip ratio `(V_x - omega R) / V_x` of the wheel centre's
    /// ground velocity along the wheel heading (what wheel-speed sensors see).
    pub slip_ratio: f64,
    /// Transient slip the tyre force follows.
    pub tyre_slip: f64,
    pub slip_angle_rad: f64,
    /// Tyre coefficients: longitudinal (along the wheel, retarding),
    /// lateral (signed as the slip angle) and rolling resistance.
    pub mu_x: f64,
    pub mu_y: f64,
    pub rolling_coefficient: f64,
    /// Brake command after antiskid (0..1) and brake torque (N m).
    pub brake_command: f64,
    pub brake_torque_n_m: f64,
    pub antiskid_active: bool,
}

/// The rigid body's state as a leg sees it.
#[derive(Clone, Copy, Debug)]
pub struct BodyState<'a> {
    pub c_runway_body: &'a Rotation<Body, Runway>,
    pub position_runway_m: Vec3<Runway>,
    pub velocity_runway_mps: Vec3<Runway>,
    pub body_rates_radps: Vec3<Body>,
}

/// The leg's own state and inputs.
#[derive(Clone, Copy, Debug)]
pub struct LegInputs {
    pub wheel_speed_radps: f64,
    pub tyre_slip: f64,
    pub steering_rad: f64,
    pub brake_torque_n_m: f64,
    /// Aircraft heading in the runway plane: (sin, cos) (for the truth's
    /// along/across split).
    pub heading_sin_cos: (f64, f64),
}

/// What a leg gives back.
#[derive(Clone, Copy, Debug)]
pub struct LegOutputs {
    pub force_body_n: Vec3<Body>,
    /// About the CG.
    pub moment_body_n_m: Vec3<Body>,
    pub wheel_acceleration_radps2: f64,
    pub tyre_slip_rate_per_s: f64,
    pub truth: GearTruth,
    /// The contact kinematics the outputs were computed from.
    pub kinematics: LegKinematics,
}

/// A leg's contact kinematics at one instant (everything but the tyre model).
#[derive(Clone, Copy, Debug, Default)]
pub struct LegKinematics {
    /// Strut load along the runway normal (N, >= 0).
    pub normal_load_n: f64,
    pub compression_m: f64,
    /// Compressed contact point relative to the CG, body axes.
    pub contact_body_m: Vec3<Body>,
    /// Wheel heading and the horizontal normal to its right, runway plane.
    pub heading_runway: Vec3<Runway>,
    pub lateral_runway: Vec3<Runway>,
    /// Contact-point ground velocity along and across the wheel heading.
    pub vx_mps: f64,
    pub vy_mps: f64,
}

/// Strut compression, its rate, the compressed contact point (body axes)
/// and its ground velocity (runway axes).
struct StrutState {
    compression_m: f64,
    load_n: f64,
    contact_body_m: Vec3<Body>,
    contact_velocity_runway_mps: Vec3<Runway>,
}

impl GearLeg {
    fn strut(&self, b: &BodyState) -> StrutState {
        let c = b.c_runway_body;
        let strut_axis = Vec3::<Body>::new(0.0, 0.0, 1.0);
        let cos_axis = (*c * strut_axis).z().max(STRUT_AXIS_MIN_COS);
        let p_ext = b.position_runway_m + *c * self.extended_point;
        let s = (p_ext.z() / cos_axis).max(0.0);
        let r_c = self.extended_point - strut_axis * s;
        let v_c = b.velocity_runway_mps + *c * b.body_rates_radps.cross(&r_c);
        let s_dot = v_c.z() / cos_axis;
        let mut load = self.stiffness_n_per_m * s + self.damping_n_s_per_m * s_dot;
        if s > self.max_stroke_m {
            load += BOTTOMING_FACTOR * self.stiffness_n_per_m * (s - self.max_stroke_m);
        }
        StrutState {
            compression_m: s,
            load_n: if s > 0.0 { load.max(0.0) } else { 0.0 },
            contact_body_m: r_c,
            contact_velocity_runway_mps: v_c,
        }
    }

    /// Contact kinematics: strut load, contact point, wheel heading and the
    /// contact point's ground velocity along and across it (no tyre model).
    pub fn kinematics(&self, b: &BodyState, steering_rad: f64) -> LegKinematics {
        let c = b.c_runway_body;
        let st = self.strut(b);
        // Wheel heading in the runway plane and the contact point's ground
        // velocity along (vx) and across (vy) it.
        let delta = steering_rad;
        // Unsteered (the main legs, and the nose wheel centred): cos 0 and
        // sin 0 exactly, without the trigonometry.
        let (cos_d, sin_d) = if delta.to_bits() == 0 {
            (1.0, 0.0)
        } else {
            (delta.cos(), delta.sin())
        };
        let fwd_r = *c * Vec3::<Body>::new(cos_d, sin_d, 0.0);
        // Unit-vector components: no overflow for `hypot` to guard.
        let h = (fwd_r.x() * fwd_r.x() + fwd_r.y() * fwd_r.y())
            .sqrt()
            .max(MIN_HEADING_NORM);
        let e_f = Vec3::<Runway>::new(fwd_r.x() / h, fwd_r.y() / h, 0.0);
        let e_l = Vec3::<Runway>::new(-e_f.y(), e_f.x(), 0.0);
        let vx = st.contact_velocity_runway_mps.dot(&e_f);
        let vy = st.contact_velocity_runway_mps.dot(&e_l);
        LegKinematics {
            normal_load_n: st.load_n,
            compression_m: st.compression_m,
            contact_body_m: st.contact_body_m,
            heading_runway: e_f,
            lateral_runway: e_l,
            vx_mps: vx,
            vy_mps: vy,
        }
    }

    /// Tyre force and moment about the CG for the coefficients `mu_x`
    /// (along the wheel, retarding) and `mu_y` (across it), runway and body axes.
    pub fn tyre_force(
        &self,
        c: &Rotation<Body, Runway>,
        k: &LegKinematics,
        mu_x: f64,
        mu_y: f64,
    ) -> (Vec3<Runway>, Vec3<Body>, Vec3<Body>) {
        let n = k.normal_load_n;
        // Friction opposes the wheel's slip, the normal load is along the
        // runway normal (up).
        let f_r = k.heading_runway * (-mu_x * n) + k.lateral_runway * (-mu_y * n) + Vec3::new(0.0, 0.0, -n);
        let f_b = c.apply_inverse(f_r);
        (f_r, f_b, k.contact_body_m.cross(&f_b))
    }

    /// Forces, moments, wheel and slip rates and the truth of this leg.
    pub fn evaluate(&self, surface: &Surface, b: &BodyState, u: &LegInputs) -> LegOutputs {
        self.evaluate_impl(surface, None, b, u)
    }

    /// [`Self::evaluate`] on a surface the caller has validated together
    /// with this leg's tyre (the simulator, once at construction): the
    /// same model without re-validating both on every call.
    /// `curve` is this leg's tyre on `surface` ([`tyre::CombinedCurve::new`]
    /// validated both).
    pub(crate) fn evaluate_validated(
        &self,
        surface: &Surface,
        curve: &tyre::CombinedCurve,
        b: &BodyState,
        u: &LegInputs,
    ) -> LegOutputs {
        self.evaluate_impl(surface, Some(curve), b, u)
    }

    /// With `curve`, the surface and tyre are taken as validated.
    fn evaluate_impl(
        &self,
        surface: &Surface,
        curve: Option<&tyre::CombinedCurve>,
        b: &BodyState,
        u: &LegInputs,
    ) -> LegOutputs {
        let c = b.c_runway_body;
        let k = self.kinematics(b, u.steering_rad);
        let n = k.normal_load_n;
        let (vx, vy) = (k.vx_mps, k.vy_mps);
        let speed = speed_mps(vx, vy);
        let omega_w = u.wheel_speed_radps;
        let slip = u.tyre_slip.clamp(-1.0, 1.0);
        let alpha = slip_angle_rad(vx, vy);
        let (mu_x, mu_y, rr) = if n > 0.0 {
            // Below the tyre model's static speed its coefficient is the
            // held-brake limit whatever the slip; near standstill the
            // transient slip is the tread deflection over sigma, so the
            // slip curve is evaluated at a small floor speed instead.
            let v_curve = speed.max(TYRE_CURVE_MIN_SPEED_MPS);
            let cf = match curve {
                None => tyre::combined_coefficients(surface, slip.abs(), alpha, v_curve, n, &self.tyre)
                    .unwrap_or(tyre::CombinedFriction {
                        longitudinal: 0.0,
                        lateral: 0.0,
                    }),
                // The same model on the validated curve (its inputs are in
                // range by construction: slip in [0, 1], the slip angle's
                // tangent clamped, the speed floored).
                Some(curve) => curve.coefficients(slip.abs(), tan_slip_angle(vx, vy), v_curve),
            };
            let rr = match curve {
                None => tyre::rolling_resistance(surface, &self.tyre, speed, n),
                Some(curve) => curve.rolling_resistance(speed, n),
            }
            .map(|r| r.total())
            .unwrap_or(0.0);
            (cf.longitudinal * slip.signum(), cf.lateral, rr)
        } else {
            (0.0, 0.0, 0.0)
        };
        let (f_r, f_b, m_b) = self.tyre_force(c, &k, mu_x, mu_y);
        let domega = self.wheel_acceleration(omega_w, vx, n, mu_x, rr, u.brake_torque_n_m);
        let slip_rate = self.slip_rate(n, vx, omega_w, u.tyre_slip);

        let (s_h, c_h) = u.heading_sin_cos;
        LegOutputs {
            force_body_n: f_b,
            moment_body_n_m: m_b,
            wheel_acceleration_radps2: domega,
            tyre_slip_rate_per_s: slip_rate,
            truth: GearTruth {
                normal_load_n: -f_r.z(),
                force_runway_n: f_r,
                longitudinal_friction_n: -(f_r.x() * c_h + f_r.y() * s_h),
                lateral_friction_n: -f_r.x() * s_h + f_r.y() * c_h,
                strut_compression_m: k.compression_m,
                wheel_speed_radps: omega_w,
                slip_ratio: kinematic_slip(vx, omega_w * self.radius_m),
                tyre_slip: slip,
                slip_angle_rad: alpha,
                mu_x,
                mu_y,
                rolling_coefficient: rr,
                brake_torque_n_m: u.brake_torque_n_m,
                ..GearTruth::default()
            },
            kinematics: k,
        }
    }

    /// Wheel spin: friction spins up, brake and rolling resistance slow it
    /// (rolling resistance reaches the aircraft through the slip it causes);
    /// negative slip (wheel faster than the ground) is added as a braking
    /// torque.
    pub fn wheel_acceleration(
        &self,
        omega_radps: f64,
        vx_mps: f64,
        load_n: f64,
        mu_x: f64,
        rolling_coefficient: f64,
        brake_torque_n_m: f64,
    ) -> f64 {
        let wheel = Wheel {
            radius_m: self.radius_m,
            inertia_kg_m2: self.inertia_kg_m2,
            angular_speed_radps: omega_radps,
        };
        let mut domega = wheel.derivative(&WheelLoads {
            ground_speed_mps: vx_mps.max(0.0),
            load_n,
            friction_coefficient: mu_x.max(0.0),
            rolling_coefficient,
            brake_torque_nm: brake_torque_n_m,
        });
        if mu_x < 0.0 {
            domega += mu_x * load_n * self.radius_m / self.inertia_kg_m2;
        }
        domega
    }

    /// Rate of the transient slip: `sigma ds/dt = (V_x - omega R) - |V_x| s`
    /// on the ground, relaxing to zero in the air.
    pub fn slip_rate(&self, load_n: f64, vx_mps: f64, omega_radps: f64, tyre_slip: f64) -> f64 {
        if load_n > 0.0 {
            ((vx_mps - omega_radps * self.radius_m) - vx_mps.abs() * tyre_slip) / self.relaxation_length_m
        } else {
            -tyre_slip / AIRBORNE_SLIP_RELAXATION_S
        }
    }
}

/// Kinematic slip ratio `(V_x - omega R) / V_x` (0 below the stopped speed).
pub fn kinematic_slip(vx_mps: f64, wheel_surface_speed_mps: f64) -> f64 {
    if vx_mps > STOPPED_SPEED_MPS {
        ((vx_mps - wheel_surface_speed_mps) / vx_mps).clamp(-1.0, 1.0)
    } else {
        0.0
    }
}

/// Slip angle of the contact point's ground velocity, limited to the tyre
/// model's domain.
///
/// Where the velocity ratio `z = v_y / v_x` is below [`SLIP_ANGLE_SMALL_RATIO`]
/// (a straight roll without crosswind) the angle is `z` itself:
/// `atan z = z (1 - z^2/3 + ...)` and `z^2/3 < 2^-55.5` there, under a
/// third of half the double's relative rounding step, so `z` rounded is
/// `atan2`'s correctly rounded result or its neighbour (within 1 ulp; exactly
/// `atan2`'s signed zero when `v_y` is zero), at a division's cost.
pub fn slip_angle_rad(vx_mps: f64, vy_mps: f64) -> f64 {
    let x = vx_mps.abs().max(SLIP_ANGLE_MIN_SPEED_MPS);
    if vy_mps.abs() < SLIP_ANGLE_SMALL_RATIO * x {
        // Far inside the clamp below.
        return vy_mps / x;
    }
    vy_mps.atan2(x).clamp(
        -tyre::cornering::MAX_SLIP_ANGLE_RAD,
        tyre::cornering::MAX_SLIP_ANGLE_RAD,
    )
}

/// Tangent of [`slip_angle_rad`] without the trigonometry.
pub fn tan_slip_angle(vx_mps: f64, vy_mps: f64) -> f64 {
    let max = tyre::cornering::MAX_SLIP_ANGLE_RAD.tan();
    (vy_mps / vx_mps.abs().max(SLIP_ANGLE_MIN_SPEED_MPS)).clamp(-max, max)
}

/// Magnitude of a ground velocity (m/s: no overflow for `hypot` to guard,
/// and `sqrt` is the cheaper in the simulator's inner loop).
pub fn speed_mps(vx_mps: f64, vy_mps: f64) -> f64 {
    (vx_mps * vx_mps + vy_mps * vy_mps).sqrt()
}

/// Speed passed to the slip curve (see [`TYRE_CURVE_MIN_SPEED_MPS`]).
pub fn tyre_curve_speed_mps(vx_mps: f64, vy_mps: f64) -> f64 {
    speed_mps(vx_mps, vy_mps).max(TYRE_CURVE_MIN_SPEED_MPS)
}

#[cfg(test)]
mod slip_angle_tests {
    use super::*;

    /// Below the small-ratio threshold the ratio is `atan2` within 1 ulp
    /// (and its signed zero exactly); above it `atan2` itself.
    #[test]
    fn small_slip_angles_are_the_velocity_ratio_to_one_ulp() {
        for vx in [-60.0, -3.0, 0.4, 1.0, 7.5, 51.3] {
            let x = f64::abs(vx).max(SLIP_ANGLE_MIN_SPEED_MPS);
            let mut z = 1e-30;
            while z < SLIP_ANGLE_SMALL_RATIO {
                for vy in [z * x, -z * x] {
                    let (fast, exact) = (slip_angle_rad(vx, vy), vy.atan2(x));
                    let ulp = f64::EPSILON * exact.abs();
                    assert!((fast - exact).abs() <= ulp, "{vx} {vy}: {fast} vs {exact}");
                }
                z *= 1.37;
            }
            for vy in [0.0, -0.0] {
                assert_eq!(slip_angle_rad(vx, vy).to_bits(), vy.atan2(x).to_bits());
            }
            let vy = 2.0 * SLIP_ANGLE_SMALL_RATIO * x;
            assert_eq!(slip_angle_rad(vx, vy), vy.atan2(x));
        }
    }
}
