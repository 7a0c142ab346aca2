//! Aerodynamic and thrust forces and moments from the aircraft model.
//!
//! The build-up is linear in its derivatives, as identified from flight test
//! for a training-device model, with two nonlinear ground-effect terms,
//! because near the runway lift rises and induced drag falls, and a wrong
//! ground-effect model leaks straight into the friction estimate (a 1 %
//! error in drag is at least a 1 % error in mu, FAA TC-14/32).

use crate::aircraft::{Aircraft, MAX_ENGINES};
use crate::frames::{Body, Rotation, Vec3, Wind};
use nalgebra::Rotation3;

/// Aerodynamic state at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AeroState {
    pub alpha_rad: f64,
    pub beta_rad: f64,
    pub true_airspeed_mps: f64,
    pub air_density_kg_m3: f64,
    pub flap_rad: f64,
    /// Spoiler deployment as a fraction of full (0..1).
    pub spoiler_fraction: f64,
    /// Body rates relative to the air mass (the ground is inertial here).
    pub body_rates_radps: Vec3<Body>,
    /// Height of the aerodynamic reference point above the runway.
    pub height_above_ground_m: f64,
    /// Elevator deflection, positive trailing edge down.
    pub elevator_rad: f64,
    /// Horizontal stabiliser incidence, positive leading edge up.
    pub stabiliser_rad: f64,
}

/// Force and moment about the CG, body axes.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Wrench {
    pub force_n: Vec3<Body>,
    pub moment_n_m: Vec3<Body>,
}

impl core::ops::Add for Wrench {
    type Output = Wrench;
    fn add(self, o: Wrench) -> Wrench {
        Wrench {
            force_n: self.force_n + o.force_n,
            moment_n_m: self.moment_n_m + o.moment_n_m,
        }
    }
}

/// Non-dimensional coefficients: CL, CD, CY (wind axes) and Cl, Cm, Cn (body axes).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AeroCoefficients {
    pub cl: f64,
    pub cd: f64,
    pub cy: f64,
    pub c_roll: f64,
    pub c_pitch: f64,
    pub c_yaw: f64,
}

/// `C_body_wind` for angle of attack and sideslip.
pub fn wind_to_body(alpha_rad: f64, beta_rad: f64) -> Rotation<Wind, Body> {
    // C_body_wind = Ry(-alpha) Rz(beta) as active rotations, so the wind x
    // axis lands on (cos a cos b, sin b, sin a cos b): u, v, w of the air
    // velocity over its magnitude.
    let m =
        Rotation3::from_euler_angles(0.0, -alpha_rad, 0.0) * Rotation3::from_euler_angles(0.0, 0.0, beta_rad);
    Rotation::from_matrix_unchecked(m)
}

/// Lift multiplier in ground effect.
pub fn lift_ground_effect_factor(ac: &Aircraft, height_m: f64) -> f64 {
    let ge = &ac.aero.ground_effect;
    let h = height_m.max(0.0);
    1.0 + ge.lift_increase * (-h / (ge.lift_decay_span_fraction * ac.geometry.wing_span_m)).exp()
}

/// Induced-drag multiplier in ground effect: McCormick's factor
/// `phi = (16 h/b)^2 / (1 + (16 h/b)^2)`, its reduction `1 - phi` scaled by
/// `ground_effect.induced_drag_reduction_scale` (1: McCormick as is).
pub fn induced_drag_ground_effect_factor(ac: &Aircraft, height_m: f64) -> f64 {
    let x = 16.0 * height_m.max(0.0) / ac.geometry.wing_span_m;
    let phi = x * x / (1.0 + x * x);
    let s = ac.aero.ground_effect.induced_drag_reduction_scale;
    if s == 1.0 {
        phi
    } else {
        1.0 - s * (1.0 - phi)
    }
}

/// The coefficient build-up.
pub fn coefficients(ac: &Aircraft, s: &AeroState) -> AeroCoefficients {
    let a = &ac.aero;
    let g = &ac.geometry;
    let v = s.true_airspeed_mps.max(1.0);
    let p_hat = s.body_rates_radps.x() * g.wing_span_m / (2.0 * v);
    let q_hat = s.body_rates_radps.y() * g.mean_chord_m / (2.0 * v);
    let r_hat = s.body_rates_radps.z() * g.wing_span_m / (2.0 * v);
    let spoiler = a.spoiler_effectiveness(s.spoiler_fraction);
    // Terms an older file does not have are zero there and skipped, so such
    // a file gives bit-identical coefficients.
    let opt = |k: f64, x: f64| if k == 0.0 { 0.0 } else { k * x };
    let cl_oge = a.cl0
        + a.cl_alpha_per_rad * s.alpha_rad
        + a.cl_flap_per_rad * s.flap_rad
        + a.cl_spoiler * spoiler
        + a.cl_q * q_hat
        + opt(a.cl_elevator_per_rad, s.elevator_rad)
        + opt(a.cl_stabiliser_per_rad, s.stabiliser_rad);
    let cl = cl_oge * lift_ground_effect_factor(ac, s.height_above_ground_m);
    let cd = a.cd0
        + a.cd_gear
        + a.cd_flap_per_rad * s.flap_rad
        + a.cd_spoiler * spoiler
        + a.cd_induced_k * cl * cl * induced_drag_ground_effect_factor(ac, s.height_above_ground_m)
        + opt(a.cd_alpha_per_rad, s.alpha_rad)
        + opt(a.cd_alpha2_per_rad2, s.alpha_rad * s.alpha_rad)
        + opt(a.cd_beta2_per_rad2, s.beta_rad * s.beta_rad);
    AeroCoefficients {
        cl,
        cd,
        cy: a.cy_beta_per_rad * s.beta_rad,
        c_roll: a.cl_roll_beta_per_rad * s.beta_rad + a.cl_roll_p * p_hat + a.cl_roll_r * r_hat,
        c_pitch: a.cm0
            + a.cm_alpha_per_rad * s.alpha_rad
            + a.cm_flap_per_rad * s.flap_rad
            + a.cm_spoiler * spoiler
            + a.cm_q * q_hat
            + opt(a.cm_elevator_per_rad, s.elevator_rad)
            + opt(a.cm_stabiliser_per_rad, s.stabiliser_rad),
        c_yaw: a.cn_beta_per_rad * s.beta_rad + a.cn_p * p_hat + a.cn_r * r_hat,
    }
}

/// Aerodynamic force and moment about the CG in body axes.
pub fn aero_wrench(ac: &Aircraft, s: &AeroState) -> Wrench {
    let c = coefficients(ac, s);
    let g = &ac.geometry;
    let qs = 0.5 * s.air_density_kg_m3 * s.true_airspeed_mps * s.true_airspeed_mps * g.wing_area_m2;
    // Wind axes: drag along -x, side force along +y, lift along -z.
    let f_wind = Vec3::<Wind>::new(-qs * c.cd, qs * c.cy, -qs * c.cl);
    let force = wind_to_body(s.alpha_rad, s.beta_rad) * f_wind;
    let moment_ref = Vec3::<Body>::new(
        qs * g.wing_span_m * c.c_roll,
        qs * g.mean_chord_m * c.c_pitch,
        qs * g.wing_span_m * c.c_yaw,
    );
    Wrench {
        force_n: force,
        moment_n_m: moment_ref + ac.aero_reference_from_cg().cross(&force),
    }
}

/// Thrust force and moment about the CG in body axes; `net_thrust_n[i]` is
/// engine i's net thrust along its thrust line (negative in reverse).
pub fn thrust_wrench(ac: &Aircraft, net_thrust_n: &[f64; MAX_ENGINES]) -> Wrench {
    let mut w = Wrench::default();
    for (i, t) in net_thrust_n.iter().enumerate().take(ac.engines.len()) {
        let f = ac.engine_thrust_direction(i) * *t;
        w.force_n += f;
        w.moment_n_m += ac.engine_position_from_cg(i).cross(&f);
    }
    w
}

/// The derivative of [`thrust_wrench`] by a common error of every engine's
/// thrust-line incidence (per rad): the derivative of
/// [`Aircraft::engine_thrust_direction`], `(-sin i cos toe, -sin i sin
/// toe, -cos i)`, times the thrust. For the calibration's thrust-line
/// nuisance; allocation-free.
pub fn thrust_wrench_incidence_derivative(ac: &Aircraft, net_thrust_n: &[f64; MAX_ENGINES]) -> Wrench {
    let mut w = Wrench::default();
    for (i, t) in net_thrust_n.iter().enumerate().take(ac.engines.len()) {
        let e = &ac.engines[i];
        let (si, ci) = e.incidence_rad.sin_cos();
        let (st, ct) = e.toe_rad.sin_cos();
        let f = Vec3::<Body>::new(-si * ct, -si * st, -ci) * *t;
        w.force_n += f;
        w.moment_n_m += ac.engine_position_from_cg(i).cross(&f);
    }
    w
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn incidence_derivative_matches_stepped_thrust_lines() {
        let mut ac = Aircraft::default_bizjet();
        ac.engines[1].toe_rad = 0.03;
        let t = {
            let mut t = [0.0; MAX_ENGINES];
            t[0] = 9000.0;
            t[1] = 7000.0;
            t
        };
        let d = thrust_wrench_incidence_derivative(&ac, &t);
        let h = 1e-6;
        let mut stepped = ac.clone();
        stepped.engines.iter_mut().for_each(|e| e.incidence_rad += h);
        let (w0, w1) = (thrust_wrench(&ac, &t), thrust_wrench(&stepped, &t));
        for k in 0..3 {
            let fd = (w1.force_n.to_array()[k] - w0.force_n.to_array()[k]) / h;
            let md = (w1.moment_n_m.to_array()[k] - w0.moment_n_m.to_array()[k]) / h;
            assert!(
                (fd - d.force_n.to_array()[k]).abs() < 1e-3 * (1.0 + fd.abs()),
                "force {k}: {fd} vs {:?}",
                d.force_n
            );
            assert!(
                (md - d.moment_n_m.to_array()[k]).abs() < 1e-3 * (1.0 + md.abs()),
                "moment {k}: {md} vs {:?}",
                d.moment_n_m
            );
        }
        // Nose-up incidence turns the thrust up (body -z): a negative z force.
        assert!(d.force_n.z() < 0.0);
    }

    #[test]
    fn wind_axes_at_positive_alpha_tilt_lift_forward() {
        // At alpha = 10 deg, lift (wind -z) has a forward (+x) body component
        // of L sin(alpha); drag (wind -x) opposes the air velocity, whose
        // body w is positive, so it has an upward (-z) one of D sin(alpha).
        let c = wind_to_body(10f64.to_radians(), 0.0);
        let lift = c * Vec3::<Wind>::new(0.0, 0.0, -1.0);
        assert!((lift.x() - 10f64.to_radians().sin()).abs() < 1e-15);
        assert!((lift.z() + 10f64.to_radians().cos()).abs() < 1e-15);
        let drag = c * Vec3::<Wind>::new(-1.0, 0.0, 0.0);
        assert!((drag.z() + 10f64.to_radians().sin()).abs() < 1e-15);
    }

    #[test]
    fn positive_sideslip_is_wind_from_the_right() {
        // beta > 0: the air-relative velocity has a positive body y component.
        let c = wind_to_body(0.0, 5f64.to_radians());
        let v = c * Vec3::<Wind>::new(1.0, 0.0, 0.0);
        assert!((v.y() - 5f64.to_radians().sin()).abs() < 1e-15);
    }

    #[test]
    fn ground_effect_raises_lift_and_cuts_induced_drag_near_the_ground() {
        let ac = Aircraft::default_bizjet();
        assert!(lift_ground_effect_factor(&ac, 1.0) > lift_ground_effect_factor(&ac, 10.0));
        assert!((lift_ground_effect_factor(&ac, 1e4) - 1.0).abs() < 1e-12);
        // McCormick at h/b = 1/16: factor 0.5.
        let h = ac.geometry.wing_span_m / 16.0;
        assert!((induced_drag_ground_effect_factor(&ac, h) - 0.5).abs() < 1e-15);
    }

    #[test]
    fn thrust_above_cg_pitches_nose_down() {
        // Engines above the CG (negative z) with forward thrust give a
        // negative (nose-down) pitching moment.
        let ac = Aircraft::default_bizjet();
        let w = thrust_wrench(&ac, &[1000.0, 1000.0, 0.0, 0.0]);
        assert!(w.force_n.x() > 1990.0 && w.moment_n_m.y() < 0.0);
        assert!(w.moment_n_m.z().abs() < 1e-9 && w.force_n.y().abs() < 1e-9);
    }
}
