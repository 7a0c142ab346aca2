//! Runway and landing configuration, and the optional scenario TOML file.
//!
//! ```toml
//! [runway]
//! length_m = 1800.0
//! width_m = 30.0
//! heading_deg = 270.0        # true heading of the landing direction
//! gradient_percent = -0.5    # positive: the surface rises in the landing direction
//! elevation_m = 430.0        # field pressure altitude
//! surface = "wet"            # "dry" | "wet" | "snow-ice", or a table:
//! # [runway.surface]
//! # name = "grooved-wet"
//! # mu_ref = 0.70
//! # macro_texture_depth_m = 1.0e-3
//! # contaminant_depth_m = 1.0e-3
//! # contaminant_density_kg_m3 = 1000.0
//!
//! [landing]                  # every field optional, defaults = the thesis's landing
//! crosswind = "steady"
//! brake_onset_s = 2.7
//! ```
//!
//! Angles and gradients are given in degrees and percent in the file (named
//! so) because that is how runways are published; everything is SI inside.

use crate::autopilot::ApproachConfig;
use crate::tyre::surface::Surface;
use crate::wind::{CrosswindProfile, KT_TO_MPS};
use estimator::RunwayOrientation;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// One foot in metres.
pub const FT_TO_M: f64 = 0.3048;

/// Errors from configuration files and runs; each names its input.
#[derive(Debug, thiserror::Error)]
pub enum SimError {
    #[error("scenario file {origin}: {message}")]
    Scenario { origin: String, message: String },
    #[error("scenario file {origin}: `{field}`: {message}")]
    ScenarioField {
        origin: String,
        field: String,
        message: String,
    },
    #[error("{path}: {message}")]
    Io { path: String, message: String },
    #[error(transparent)]
    Aircraft(#[from] estimator::AircraftError),
    #[error(transparent)]
    Estimator(#[from] estimator::ConfigError),
    #[error(transparent)]
    Truth(#[from] crate::truth::TruthFileError),
    #[error("{0}")]
    Invalid(String),
    /// An external estimator (e.g. the FMU) failed a step; its own message
    /// (for an FMU, with the FMU's log lines).
    #[error("{0}")]
    EstimatorStep(Box<dyn std::error::Error + Send + Sync>),
    /// A landing observer (e.g. a recording) failed.
    #[error("{0}")]
    Observer(Box<dyn std::error::Error + Send + Sync>),
}

/// A surface in a scenario: a built-in name or a full description.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum SurfaceSpec {
    Builtin(String),
    Custom(Surface),
}

impl SurfaceSpec {
    pub fn resolve(&self) -> Result<Surface, String> {
        match self {
            SurfaceSpec::Builtin(name) => Surface::builtin(name).map_err(|e| e.to_string()),
            SurfaceSpec::Custom(s) => s.clone().validated().map_err(|e| e.to_string()),
        }
    }
}

/// The runway in a scenario file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunwayFile {
    #[serde(default = "default_length")]
    pub length_m: f64,
    #[serde(default = "default_width")]
    pub width_m: f64,
    #[serde(default)]
    pub heading_deg: f64,
    #[serde(default)]
    pub gradient_percent: f64,
    #[serde(default)]
    pub elevation_m: f64,
    /// Outside air temperature; ISA at the elevation when absent.
    #[serde(default)]
    pub outside_air_temperature_k: Option<f64>,
    #[serde(default)]
    pub surface: Option<SurfaceSpec>,
}

fn default_length() -> f64 {
    2000.0
}
fn default_width() -> f64 {
    45.0
}

impl Default for RunwayFile {
    fn default() -> Self {
        Self {
            length_m: default_length(),
            width_m: default_width(),
            heading_deg: 0.0,
            gradient_percent: 0.0,
            elevation_m: 0.0,
            outside_air_temperature_k: None,
            surface: None,
        }
    }
}

/// The runway as the simulator uses it (SI).
#[derive(Clone, Debug, PartialEq)]
pub struct Runway {
    pub length_m: f64,
    pub width_m: f64,
    pub orientation: RunwayOrientation,
    /// Field pressure altitude.
    pub elevation_m: f64,
    pub outside_air_temperature_k: f64,
    pub surface: Surface,
}

impl Runway {
    /// A level sea-level ISA runway, 2000 m x 45 m, heading north.
    pub fn with_surface(surface: Surface) -> Self {
        Self {
            length_m: default_length(),
            width_m: default_width(),
            orientation: RunwayOrientation::default(),
            elevation_m: 0.0,
            outside_air_temperature_k: estimator::atmosphere::T0_K,
            surface,
        }
    }
    pub fn air_density_kg_m3(&self) -> f64 {
        estimator::atmosphere::air_density_kg_m3(self.elevation_m, self.outside_air_temperature_k)
    }
}

/// Default integration scheme (docs/simulator.md, step-size study): the
/// rigid body at 100 Hz by Ralston's second-order Runge-Kutta method, the
/// wheels and antiskid at 300 Hz (three implicit sub-steps): within 0.09 %
/// of the 1 kHz single-rate reference on dry, wet and snow-ice. The
/// recorder interpolates the instants that fall between steps (0.125 s is
/// 12.5 steps).
pub const DEFAULT_STEP_RATE_HZ: f64 = 100.0;
pub const DEFAULT_WHEEL_SUBSTEPS: u32 = 3;
pub const DEFAULT_RIGID_BODY_INTEGRATOR: RigidBodyIntegrator = RigidBodyIntegrator::Rk2;

/// Explicit Runge-Kutta method of the multirate scheme's rigid body (its
/// stiff part, the wheels, is sub-cycled implicitly; see docs/simulator.md,
/// "Integration scheme").
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum RigidBodyIntegrator {
    /// Classical fourth-order Runge-Kutta: four derivative evaluations per step.
    Rk4,
    /// Ralston's third-order method: three evaluations.
    Rk3,
    /// Ralston's second-order method: two evaluations (the default: the
    /// body's own dynamics are smooth at 100 Hz, the study's error comes
    /// from the wheel coupling, not the body's integration order).
    #[default]
    Rk2,
}

impl RigidBodyIntegrator {
    /// Derivative evaluations per step.
    pub fn stages(self) -> usize {
        match self {
            Self::Rk4 => 4,
            Self::Rk3 => 3,
            Self::Rk2 => 2,
        }
    }
}

/// Upper bound on `LandingConfig::wheel_substeps` (a typo guard).
pub const MAX_WHEEL_SUBSTEPS: u32 = 1000;

/// Landing and simulation settings. Defaults reproduce the thesis's landing
/// (section 4.1): 6.4 ft CG height with the mains touching, 100 kt, alpha
/// and pitch 1 deg, wings level, full braking at 2.7 s, stop below 2 kt.
/// The antiskid's 25 kt hand-over to 25 % braking belongs to the antiskid
/// (`antiskid::ANTISKID_MIN_SPEED_MPS`, `LOW_SPEED_BRAKE_FRACTION`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct LandingConfig {
    /// Rate of the rigid-body step (and of the truth samples, the
    /// steering, spoilers, engines and autopilot). See `wheel_substeps`
    /// and the step-size study in docs/simulator.md for the default.
    pub step_rate_hz: f64,
    /// Wheel-spin, transient-slip and antiskid sub-steps per rigid-body
    /// step (multirate scheme); 1 selects single-rate RK4 of the whole
    /// state with the antiskid at the step rate (the study's 1 kHz
    /// reference: `step_rate_hz = 1000`, `wheel_substeps = 1`).
    pub wheel_substeps: u32,
    /// Explicit Runge-Kutta method of the rigid body in the multirate
    /// scheme (`wheel_substeps > 1`; single-rate runs are classical RK4).
    pub rigid_body_integrator: RigidBodyIntegrator,
    /// CG height above the runway at t = 0 (runway-normal).
    pub initial_cg_height_m: f64,
    /// Ground speed at t = 0.
    pub initial_ground_speed_mps: f64,
    pub initial_alpha_rad: f64,
    pub initial_pitch_rad: f64,
    pub flap_rad: f64,
    /// Time (from t = 0) at which full braking is commanded.
    pub brake_onset_s: f64,
    /// The run ends below this ground speed.
    pub stop_speed_mps: f64,
    /// Select reverse thrust `reverse_delay_s` after touchdown (if the
    /// aircraft has reversers; the spoilers' deployment time is the
    /// aircraft's, in the truth file).
    pub reverse_thrust: bool,
    pub reverse_delay_s: f64,
    /// Throttle in reverse (0 = reverse idle, 1 = maximum reverse).
    pub reverse_throttle: f64,
    /// Reverse power is cancelled (reverse idle) below this ground speed.
    pub reverse_cancel_speed_mps: f64,
    pub crosswind: CrosswindProfile,
    /// Safety stop.
    pub max_time_s: f64,
    /// Physics switches for verification runs.
    pub aero_enabled: bool,
    pub thrust_enabled: bool,
    pub brakes_enabled: bool,
    pub steering_enabled: bool,
    /// Relaxation length of the longitudinal tyre slip as a fraction of the
    /// tyre radius (transient tyre model; see docs/simulator.md).
    pub slip_relaxation_radius_fraction: f64,
    /// Fly a stabilised approach from a few hundred feet instead of the
    /// thesis's start on the runway (`initial_*` and `brake_onset_s` are
    /// then unused: braking starts `approach.free_roll_s` after touchdown).
    pub approach: Option<ApproachConfig>,
}

impl Default for LandingConfig {
    fn default() -> Self {
        Self {
            step_rate_hz: DEFAULT_STEP_RATE_HZ,
            wheel_substeps: DEFAULT_WHEEL_SUBSTEPS,
            rigid_body_integrator: DEFAULT_RIGID_BODY_INTEGRATOR,
            initial_cg_height_m: 6.4 * FT_TO_M,
            initial_ground_speed_mps: 100.0 * KT_TO_MPS,
            initial_alpha_rad: 1f64.to_radians(),
            initial_pitch_rad: 1f64.to_radians(),
            flap_rad: 0.61,
            brake_onset_s: 2.7,
            stop_speed_mps: 2.0 * KT_TO_MPS,
            reverse_thrust: false,
            reverse_delay_s: 1.0,
            reverse_throttle: 1.0,
            reverse_cancel_speed_mps: 60.0 * KT_TO_MPS,
            crosswind: CrosswindProfile::None,
            max_time_s: 180.0,
            aero_enabled: true,
            thrust_enabled: true,
            brakes_enabled: true,
            steering_enabled: true,
            slip_relaxation_radius_fraction: 1.0,
            approach: None,
        }
    }
}

impl LandingConfig {
    pub fn validate(&self) -> Result<(), (&'static str, String)> {
        let pos = |name: &'static str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err((name, format!("{v} must be a positive finite number")))
            }
        };
        pos("step_rate_hz", self.step_rate_hz)?;
        if !(1..=MAX_WHEEL_SUBSTEPS).contains(&self.wheel_substeps) {
            return Err((
                "wheel_substeps",
                format!("{} must be in 1..={MAX_WHEEL_SUBSTEPS}", self.wheel_substeps),
            ));
        }
        pos("initial_cg_height_m", self.initial_cg_height_m)?;
        if !(self.initial_ground_speed_mps.is_finite() && self.initial_ground_speed_mps >= 0.0) {
            return Err((
                "initial_ground_speed_mps",
                format!("{} must be zero or positive", self.initial_ground_speed_mps),
            ));
        }
        pos("stop_speed_mps", self.stop_speed_mps)?;
        if !(self.reverse_delay_s.is_finite() && self.reverse_delay_s >= 0.0) {
            return Err((
                "reverse_delay_s",
                format!("{} must be >= 0", self.reverse_delay_s),
            ));
        }
        if !(self.reverse_throttle.is_finite() && (0.0..=1.0).contains(&self.reverse_throttle)) {
            return Err((
                "reverse_throttle",
                format!("{} must be in [0, 1]", self.reverse_throttle),
            ));
        }
        pos("max_time_s", self.max_time_s)?;
        pos(
            "slip_relaxation_radius_fraction",
            self.slip_relaxation_radius_fraction,
        )?;
        if !(self.brake_onset_s.is_finite() && self.brake_onset_s >= 0.0) {
            return Err(("brake_onset_s", format!("{} must be >= 0", self.brake_onset_s)));
        }
        for (n, v) in [
            ("initial_alpha_rad", self.initial_alpha_rad),
            ("initial_pitch_rad", self.initial_pitch_rad),
        ] {
            if !(v.is_finite() && v.abs() < 0.5) {
                return Err((n, format!("{v} must be finite and below 0.5 rad")));
            }
        }
        if !(self.flap_rad.is_finite() && (0.0..1.2).contains(&self.flap_rad)) {
            return Err(("flap_rad", format!("{} must be in [0, 1.2) rad", self.flap_rad)));
        }
        if let Some(a) = &self.approach {
            a.validate()?;
        }
        Ok(())
    }
}

/// A scenario file: runway plus optional landing overrides.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    #[serde(default)]
    pub runway: RunwayFile,
    #[serde(default)]
    pub landing: LandingConfig,
}

/// A resolved scenario.
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    pub runway: Runway,
    pub landing: LandingConfig,
}

impl Scenario {
    /// The thesis's landing on a built-in or given surface.
    pub fn thesis(surface: Surface) -> Self {
        Self {
            runway: Runway::with_surface(surface),
            landing: LandingConfig::default(),
        }
    }

    /// Parse a scenario; `default_surface` is used when the file names none.
    pub fn from_toml_str(
        text: &str,
        origin: &str,
        default_surface: Option<Surface>,
    ) -> Result<Self, SimError> {
        let f: ScenarioFile = toml::from_str(text).map_err(|e| SimError::Scenario {
            origin: origin.to_string(),
            message: e.to_string().trim_end().to_string(),
        })?;
        let field = |field: &str, message: String| SimError::ScenarioField {
            origin: origin.to_string(),
            field: field.to_string(),
            message,
        };
        let r = &f.runway;
        for (name, v) in [("runway.length_m", r.length_m), ("runway.width_m", r.width_m)] {
            if !(v.is_finite() && v > 0.0) {
                return Err(field(name, format!("{v} must be a positive finite number")));
            }
        }
        if !r.heading_deg.is_finite() {
            return Err(field(
                "runway.heading_deg",
                format!("{} must be finite", r.heading_deg),
            ));
        }
        if !(r.gradient_percent.is_finite() && r.gradient_percent.abs() <= 5.0) {
            return Err(field(
                "runway.gradient_percent",
                format!("{} must be within +/-5 %", r.gradient_percent),
            ));
        }
        if !(r.elevation_m.is_finite() && (-500.0..=5000.0).contains(&r.elevation_m)) {
            return Err(field(
                "runway.elevation_m",
                format!("{} must be between -500 and 5000 m", r.elevation_m),
            ));
        }
        let oat = r
            .outside_air_temperature_k
            .unwrap_or_else(|| estimator::atmosphere::isa_temperature_k(r.elevation_m));
        if !(oat.is_finite() && (200.0..=330.0).contains(&oat)) {
            return Err(field(
                "runway.outside_air_temperature_k",
                format!("{oat} must be between 200 and 330 K"),
            ));
        }
        let surface = match (&r.surface, default_surface) {
            (Some(spec), _) => spec.resolve().map_err(|m| field("runway.surface", m))?,
            (None, Some(s)) => s,
            (None, None) => Surface::dry(),
        };
        f.landing
            .validate()
            .map_err(|(n, m)| field(&format!("landing.{n}"), m))?;
        Ok(Self {
            runway: Runway {
                length_m: r.length_m,
                width_m: r.width_m,
                orientation: RunwayOrientation {
                    heading_rad: r.heading_deg.to_radians(),
                    gradient_rad: (r.gradient_percent / 100.0).atan(),
                },
                elevation_m: r.elevation_m,
                outside_air_temperature_k: oat,
                surface,
            },
            landing: f.landing,
        })
    }

    pub fn from_file(path: &Path, default_surface: Option<Surface>) -> Result<Self, SimError> {
        let text = std::fs::read_to_string(path).map_err(|e| SimError::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        Self::from_toml_str(&text, &path.display().to_string(), default_surface)
    }
}
