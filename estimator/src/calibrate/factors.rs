//! The calibration factors and how they are applied: to the aircraft file
//! (aerodynamic scales, pitching-moment trim) and to the recorder frames
//! (thrust scales, accelerometer biases).
//!
//! Every factor enters the estimator's equations linearly: the lift scale
//! multiplies every lift term (and divides the induced-drag factor by its
//! square, so the drag stays exactly what the drag scale says), the drag
//! scale every drag term, the ground-drag scale adds to it on the spoiler
//! increment, the thrust scales the recorded forward and reverse
//! net thrust, the biases are subtracted from the recorded specific force,
//! the trim is added to `cm0`. So the tyre wrench the estimator solves for is
//! affine in the factors, which is what makes the least squares exact.

use crate::aircraft::Aircraft;
use crate::frames::{Body, Vec3};
use crate::sample::FdrSample;
use serde::Serialize;

/// The factors the calibration can identify.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FactorKind {
    /// Multiplies every lift term of the aerodynamic build-up.
    LiftScale,
    /// Multiplies every drag term.
    DragScale,
    /// The spoiler drag increment's (the ground configuration's drag) own
    /// scale relative to the drag scale, additively: `cd_spoiler` is
    /// multiplied by `drag_scale + ground_drag_scale - 1`, so that when it
    /// is not identified (1) the spoiler drag follows the drag scale, and
    /// the model stays affine in the factors.
    GroundDragScale,
    /// Multiplies the recorded forward (positive) net thrust.
    ThrustScale,
    /// Multiplies the recorded reverse (negative) net thrust.
    ReverseThrustScale,
    /// Accelerometer bias along body x (m/s^2), subtracted from the record.
    AccelBiasX,
    /// Accelerometer bias along body z (m/s^2), subtracted from the record.
    AccelBiasZ,
    /// Added to the pitching-moment coefficient `cm0`.
    PitchTrim,
}

impl FactorKind {
    /// Also the report order and the order of the covariance matrix
    /// (aerodynamic scales, thrust, biases, trim).
    pub const ALL: [FactorKind; 8] = [
        FactorKind::LiftScale,
        FactorKind::DragScale,
        FactorKind::GroundDragScale,
        FactorKind::ThrustScale,
        FactorKind::ReverseThrustScale,
        FactorKind::AccelBiasX,
        FactorKind::AccelBiasZ,
        FactorKind::PitchTrim,
    ];

    /// Name in reports (snake case, with unit when not dimensionless).
    pub fn name(self) -> &'static str {
        match self {
            FactorKind::LiftScale => "lift_scale",
            FactorKind::DragScale => "drag_scale",
            FactorKind::GroundDragScale => "ground_drag_scale",
            FactorKind::ThrustScale => "thrust_scale",
            FactorKind::ReverseThrustScale => "reverse_thrust_scale",
            FactorKind::AccelBiasX => "accel_bias_x_mps2",
            FactorKind::AccelBiasZ => "accel_bias_z_mps2",
            FactorKind::PitchTrim => "pitch_trim_cm",
        }
    }

    /// The a priori value (no correction).
    pub fn identity(self) -> f64 {
        match self {
            FactorKind::AccelBiasX | FactorKind::AccelBiasZ | FactorKind::PitchTrim => 0.0,
            _ => 1.0,
        }
    }

    /// Step used to form the factor's column of the linear model; the model
    /// is affine in the factor, so the step only sets the rounding.
    pub(crate) fn step(self) -> f64 {
        match self {
            FactorKind::AccelBiasX | FactorKind::AccelBiasZ => 0.1,
            FactorKind::PitchTrim => 0.01,
            _ => 0.5,
        }
    }
}

/// A full set of factor values (identity: the aircraft file as it is).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct FactorSet {
    pub lift_scale: f64,
    pub drag_scale: f64,
    pub ground_drag_scale: f64,
    pub thrust_scale: f64,
    pub reverse_thrust_scale: f64,
    pub accel_bias_body_mps2: Vec3<Body>,
    pub pitch_trim_cm: f64,
}

impl Default for FactorSet {
    fn default() -> Self {
        Self {
            lift_scale: 1.0,
            drag_scale: 1.0,
            ground_drag_scale: 1.0,
            thrust_scale: 1.0,
            reverse_thrust_scale: 1.0,
            accel_bias_body_mps2: Vec3::zero(),
            pitch_trim_cm: 0.0,
        }
    }
}

impl FactorSet {
    pub fn get(&self, k: FactorKind) -> f64 {
        match k {
            FactorKind::LiftScale => self.lift_scale,
            FactorKind::DragScale => self.drag_scale,
            FactorKind::GroundDragScale => self.ground_drag_scale,
            FactorKind::ThrustScale => self.thrust_scale,
            FactorKind::ReverseThrustScale => self.reverse_thrust_scale,
            FactorKind::AccelBiasX => self.accel_bias_body_mps2.x(),
            FactorKind::AccelBiasZ => self.accel_bias_body_mps2.z(),
            FactorKind::PitchTrim => self.pitch_trim_cm,
        }
    }

    pub fn set(&mut self, k: FactorKind, v: f64) {
        let b = self.accel_bias_body_mps2;
        match k {
            FactorKind::LiftScale => self.lift_scale = v,
            FactorKind::DragScale => self.drag_scale = v,
            FactorKind::GroundDragScale => self.ground_drag_scale = v,
            FactorKind::ThrustScale => self.thrust_scale = v,
            FactorKind::ReverseThrustScale => self.reverse_thrust_scale = v,
            FactorKind::AccelBiasX => self.accel_bias_body_mps2 = Vec3::new(v, b.y(), b.z()),
            FactorKind::AccelBiasZ => self.accel_bias_body_mps2 = Vec3::new(b.x(), b.y(), v),
            FactorKind::PitchTrim => self.pitch_trim_cm = v,
        }
    }

    /// The aircraft file with the aerodynamic factors applied.
    pub fn apply_to_aircraft(&self, ac: &Aircraft) -> Aircraft {
        let mut out = ac.clone();
        let a = &mut out.aero;
        let (kl, kd) = (self.lift_scale, self.drag_scale);
        a.scale_lift(kl);
        a.scale_parasite_drag(kd);
        // The spoiler increment: the drag scale plus its own (additive).
        // Induced drag k CL^2: CL is now kl times larger, the drag must be
        // kd times the file's.
        a.cd_induced_k *= kd / (kl * kl);
        a.cd_spoiler *= kd + self.ground_drag_scale - 1.0;
        a.cm0 += self.pitch_trim_cm;
        out
    }

    /// One recorder frame with the thrust scales and biases applied.
    pub fn apply_to_sample(&self, s: &FdrSample) -> FdrSample {
        let mut o = *s;
        for t in o.net_thrust_n.iter_mut() {
            *t *= if *t >= 0.0 {
                self.thrust_scale
            } else {
                self.reverse_thrust_scale
            };
        }
        o.specific_force_body_mps2 = o.specific_force_body_mps2 - self.accel_bias_body_mps2;
        o
    }

    pub fn apply_to_samples(&self, s: &[FdrSample]) -> Vec<FdrSample> {
        s.iter().map(|x| self.apply_to_sample(x)).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::aero::{aero_wrench, AeroState};

    #[test]
    fn lift_and_drag_scales_act_on_lift_and_drag_only() {
        let ac = Aircraft::default_bizjet();
        let st = AeroState {
            alpha_rad: 0.08,
            true_airspeed_mps: 60.0,
            air_density_kg_m3: 1.2,
            flap_rad: 0.6,
            spoiler_fraction: 0.5,
            height_above_ground_m: 3.0,
            ..AeroState::default()
        };
        let c0 = crate::aero::coefficients(&ac, &st);
        let f = FactorSet {
            lift_scale: 1.2,
            drag_scale: 0.9,
            ground_drag_scale: 1.0,
            ..FactorSet::default()
        };
        let c1 = crate::aero::coefficients(&f.apply_to_aircraft(&ac), &st);
        assert!((c1.cl / c0.cl - 1.2).abs() < 1e-12);
        // All drag scales by 0.9 (the ground-drag scale is 1: it follows).
        assert!((c1.cd / c0.cd - 0.9).abs() < 1e-12);
        let g = FactorSet {
            ground_drag_scale: 1.5,
            ..FactorSet::default()
        };
        let c2 = crate::aero::coefficients(&g.apply_to_aircraft(&ac), &st);
        let spoiler = ac.aero.cd_spoiler * ac.aero.spoiler_effectiveness(0.5);
        assert!((c2.cd - c0.cd - 0.5 * spoiler).abs() < 1e-12);
        let w = aero_wrench(&FactorSet::default().apply_to_aircraft(&ac), &st);
        assert_eq!(w, aero_wrench(&ac, &st));
    }
}
