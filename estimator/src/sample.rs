//! What goes in and what comes out of one estimator step.

use crate::aircraft::MAX_ENGINES;
use crate::frames::{Body, EulerAngles, Runway, Vec3};
use crate::friction_limited::FrictionLimited;
use serde::{Deserialize, Serialize};

/// Aerodynamic force and moment supplied by another tool's model, about the
/// CG in body axes, used instead of the built-in build-up when configured.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ExternalAero {
    pub force_body_n: Vec3<Body>,
    pub moment_body_n_m: Vec3<Body>,
}

/// One flight-data-recorder frame, converted to SI at the edge.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct FdrSample {
    pub time_s: f64,
    /// Accelerometer specific force (non-gravitational acceleration), body
    /// axes: at rest on level ground it reads (0, 0, -g).
    pub specific_force_body_mps2: Vec3<Body>,
    /// Attitude relative to NED; yaw is true heading.
    pub attitude: EulerAngles,
    /// Body rates when the aircraft records them; otherwise derived from the
    /// Euler angles.
    pub body_rates_radps: Option<Vec3<Body>>,
    pub alpha_rad: f64,
    pub beta_rad: f64,
    pub true_airspeed_mps: f64,
    pub ground_speed_mps: f64,
    pub pressure_altitude_m: f64,
    pub outside_air_temperature_k: f64,
    /// Net thrust per engine along its thrust line, negative in reverse.
    pub net_thrust_n: [f64; MAX_ENGINES],
    pub mass_kg: f64,
    pub flap_rad: f64,
    /// Spoiler deployment, 0 stowed to 1 fully deployed.
    pub spoiler_fraction: f64,
    /// Elevator deflection, positive trailing edge down (nose down); 0 when
    /// not recorded (the aircraft file's elevator terms then see neutral).
    #[serde(default)]
    pub elevator_rad: f64,
    /// Horizontal stabiliser incidence, positive leading edge up; 0 when
    /// not recorded.
    #[serde(default)]
    pub stabiliser_rad: f64,
    /// Left and right brake pressures: evidence for the friction-limited
    /// decision ([`crate::friction_limited`]), not part of the equilibrium.
    pub brake_pressure_pa: Option<[f64; 2]>,
    /// Antiskid active (releasing) discrete, when recorded.
    #[serde(default)]
    pub antiskid_active: Option<bool>,
    /// Left and right main-wheel peripheral speeds, when recorded.
    #[serde(default)]
    pub main_wheel_speed_mps: Option<[f64; 2]>,
    /// Air/ground discrete: `Some(true)` on ground.
    pub on_ground: Option<bool>,
    /// Height of the aerodynamic reference above the runway for ground
    /// effect; the aircraft file's on-ground value when absent.
    pub height_above_runway_m: Option<f64>,
    pub external_aero: Option<ExternalAero>,
}

/// Reasons an estimate is not valid, as bits.
pub mod status {
    /// The filter window has not filled yet: the frame is a warming-up
    /// frame, stamped with its time less the filter delay like every other
    /// (so estimate times rise monotonically from the first step), and
    /// carries no estimate.
    pub const WARMING_UP: u32 = 1 << 0;
    /// The input sample this estimate refers to had a non-finite or out-of-range value.
    pub const INPUT_INVALID: u32 = 1 << 1;
    /// The air/ground discrete said air.
    pub const AIRBORNE: u32 = 1 << 2;
    /// Total quasi-static normal load below the configured fraction of the weight.
    pub const LOW_TOTAL_LOAD: u32 = 1 << 3;
    /// One gear's quasi-static normal load below the larger of the
    /// configured fraction of the weight and the configured fraction of that
    /// gear's static load.
    pub const GEAR_UNLOADED: u32 = 1 << 4;
    /// Ground speed below the configured minimum.
    pub const LOW_SPEED: u32 = 1 << 5;
    /// External aerodynamics configured but not supplied.
    pub const NO_EXTERNAL_AERO: u32 = 1 << 6;
    /// A sample inside the filter window was bad and replaced by the last
    /// good one: the smoothed values and derivatives are not trustworthy
    /// until it has left the window (the window length less one, in frames).
    pub const HELD_IN_WINDOW: u32 = 1 << 7;
    /// The frame spacing broke (a gap, a repeat or time going backwards):
    /// the window restarted at this sample.
    pub const TIME_DISCONTINUITY: u32 = 1 << 8;
}

/// Forces on one gear leg (N). Friction is positive when it retards the
/// aircraft (longitudinal) or pushes it right (lateral), in the runway plane
/// along and across the aircraft's heading.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct GearEstimate {
    pub normal_load_n: f64,
    pub longitudinal_friction_n: f64,
    pub lateral_friction_n: f64,
    /// Tyre force on the aircraft, runway axes.
    pub force_runway_n: Vec3<Runway>,
}

/// One estimator output.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Estimate {
    /// Time of the input sample this estimate describes (the newest input
    /// time less the filter delay).
    pub time_s: f64,
    pub valid: bool,
    /// [`status`] bits; zero when valid.
    pub status: u32,
    /// Nose, left main, right main.
    pub gear: [GearEstimate; 3],
    pub total_normal_load_n: f64,
    pub longitudinal_friction_n: f64,
    pub lateral_friction_n: f64,
    /// Total longitudinal friction over total normal reaction (thesis definition).
    pub mu_longitudinal: f64,
    /// Total lateral friction over total normal reaction.
    pub mu_lateral: f64,
    /// Main-gear braking coefficient: longitudinal friction less the unbraked
    /// nose wheel's rolling resistance, over the main-gear normal load.
    pub mu_braking: f64,
    /// One-sigma uncertainty of `mu_longitudinal` (first-order propagation of
    /// the aircraft file's `uncertainty` figures; see `Estimator::mu_sigma`).
    pub mu_longitudinal_sigma: f64,
    /// One-sigma uncertainty of `mu_braking`, from the same sources.
    pub mu_braking_sigma: f64,
    /// `mu_longitudinal_sigma` split into the parts that do and do not
    /// average down over the frames of a phase (`mu_longitudinal_sigma^2`
    /// is their sum of squares); [`crate::uncertainty::mean_sigma`] forms
    /// the sigma of a phase's mean from them. Zero when not valid.
    #[serde(default)]
    pub mu_longitudinal_parts: SigmaParts,
    /// The same split of `mu_braking_sigma`.
    #[serde(default)]
    pub mu_braking_parts: SigmaParts,
    /// Was the braking of this frame limited by the runway's friction (then
    /// `mu_braking` measures the runway), or is `mu_braking` only the
    /// friction used, a lower bound? Decided from the frame's recorded brake
    /// evidence by [`crate::friction_limited`]; not limited when not valid.
    #[serde(default)]
    pub friction_limited: FrictionLimited,
    /// Tyre force and moment about the CG (the equilibrium's right-hand side).
    pub tyre_force_body_n: Vec3<Body>,
    pub tyre_moment_body_n_m: Vec3<Body>,
    /// Body rates and angular accelerations the step used.
    pub body_rates_radps: Vec3<Body>,
    pub body_angular_accel_radps2: Vec3<Body>,
}

/// Number of correlated (bias-like) source slots in [`SigmaParts`].
pub const N_CORRELATED: usize = 16;

/// The correlated sources, by slot of [`SigmaParts::correlated`]: the
/// estimator's own (0..8) and the calibrated factors' posterior (8..16).
pub const CORRELATED_SOURCES: [&str; N_CORRELATED] = [
    "accelerometer bias x",
    "accelerometer bias y",
    "accelerometer bias z",
    "mass",
    "drag factor",
    "lift factor",
    "thrust factor",
    "attitude resolution",
    "calibration posterior direction 1",
    "calibration posterior direction 2",
    "calibration posterior direction 3",
    "calibration posterior direction 4",
    "calibration posterior direction 5",
    "calibration posterior direction 6",
    "calibration posterior direction 7",
    "calibration posterior direction 8",
];

/// First slot of [`SigmaParts::correlated`] that the self-calibration
/// fills ([`crate::calibrate::estimate_calibrated`]).
pub const CALIBRATION_SLOT: usize = 8;

/// Slot of [`SigmaParts::correlated`] of the attitude resolution: a bias
/// while the attitude reads the same, averaged over a phase whose pitch
/// moves ([`crate::uncertainty::mean_sigma`]).
pub const ATTITUDE_SLOT: usize = 7;

/// Slot of [`SigmaParts::correlated`] of the mass: the derivative at fixed
/// factors from the estimator, the derivative through the calibration
/// after [`crate::calibrate::estimate_calibrated`].
pub const MASS_SLOT: usize = 3;

/// One frame's sigma split by how it behaves over the frames of a phase
/// (docs/estimator.md, "Sigma of a phase's mean"). The frame's sigma is
/// `sqrt(|correlated|^2 + noise^2 + rate_noise^2)`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct SigmaParts {
    /// Signed one-sigma effect on mu of each source that is the same in
    /// every frame of a landing (slots [`CORRELATED_SOURCES`]): the
    /// accelerometer biases, the mass, the model factors, the attitude
    /// resolution, and after calibration the factors' posterior along the
    /// eigenvectors of its covariance (so that the slots are independent
    /// and `sum_k s_k^2` is `J C J^T`). Over a phase they do not average
    /// down: the phase's mean carries the mean of each slot.
    pub correlated: [f64; N_CORRELATED],
    /// Sigma of the window-smoothed white recorder noise (accelerometer,
    /// attitude through the tyre-force rotation): over a phase it averages
    /// down by the frames over the smoothing window's correlation length.
    pub noise: f64,
    /// Correlation length of `noise` in frames: `1 / g^2` for white noise
    /// through the smoothing window of noise gain `g` (1 unsmoothed), so
    /// `N` frames hold `N_eff = N / noise_frames` independent samples.
    pub noise_frames: f64,
    /// Sigma of the noise of the differentiated attitude (or recorded
    /// rates) through `I w_dot`: the derivative window's weights sum to
    /// zero, so over a phase only its ends are left (a difference of two
    /// rates over the phase's duration).
    pub rate_noise: f64,
    /// End effect of that derivative window, in frames: over `N >= window`
    /// frames the mean's sigma is `rate_noise * rate_edge_frames / N`
    /// ([`crate::filter::SavitzkyGolay::derivative_mean_edge_frames`]).
    pub rate_edge_frames: f64,
    /// The frame's pitch relative to the runway (rad), and the attitude's
    /// quantisation step (rad; `sqrt 12` times the file's `attitude_rad`):
    /// over a phase the resolution's error averages as the pitch moves
    /// through the steps ([`ATTITUDE_SLOT`], [`crate::uncertainty::mean_sigma`]).
    #[serde(default)]
    pub attitude_pitch_rad: f64,
    #[serde(default)]
    pub attitude_step_rad: f64,
    /// The noise that dithers that quantisation (rad, one sigma; the file's
    /// `attitude_noise_rad`, 0 when not declared).
    #[serde(default)]
    pub attitude_dither_rad: f64,
}

impl SigmaParts {
    /// The frame's sigma, `sqrt(|correlated|^2 + noise^2 + rate_noise^2)`.
    pub fn total(&self) -> f64 {
        (self.correlated.iter().map(|s| s * s).sum::<f64>()
            + self.noise * self.noise
            + self.rate_noise * self.rate_noise)
            .sqrt()
    }
}
