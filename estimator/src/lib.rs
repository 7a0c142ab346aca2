//! Runway friction from flight-data-recorder parameters.
//!
//! During the ground roll every force on an aircraft is known from its
//! recorder and a priori model except the tyre forces. Subtracting the
//! aerodynamic and thrust forces and moments from what the accelerometers and
//! attitude say the aircraft is doing leaves the tyre wrench about the CG;
//! the six-unknown equilibrium of Curry (2013) splits it into per-gear normal
//! loads and friction; their ratio is the runway's friction coefficient.
//!
//! - [`aircraft`]: the a priori aircraft file and its checks.
//! - [`aero`], [`atmosphere`]: forces the estimator must subtract.
//! - [`filter`]: the causal linear-phase window all signals share.
//! - [`equilibrium`]: the reduced six-unknown solve.
//! - [`estimator`]: the per-sample step and the offline variant.
//! - [`frames`]: frame-typed vectors (body, NED, runway, wind).
//! - [`held`]: offline reconstruction of slow parameters a frame-based recording holds.
//! - [`thrust`]: net thrust from recorded N1 or EPR when the aircraft file has an engine model.
//! - Products: [`friction_limited`] (was the braking limited by the runway?) and
//!   [`rcam`] (runway condition code and braking-action term from a braking coefficient).

pub mod aero;
pub mod aircraft;
pub mod atmosphere;
pub mod calibrate;
pub mod equilibrium;
pub mod estimator;
pub mod filter;
pub mod frames;
pub mod friction_limited;
pub mod held;
pub mod rcam;
pub mod sample;
pub mod thrust;
pub mod uncertainty;

pub use aircraft::{Aircraft, AircraftError, MAX_ENGINES};
pub use estimator::{estimate_offline, ConfigError, Estimator, EstimatorConfig};
pub use frames::{Body, EulerAngles, Ned, Runway, RunwayOrientation, Vec3, Wind};
pub use sample::{status, Estimate, ExternalAero, FdrSample, GearEstimate};

/// Standard gravity (m/s^2).
pub const G0_MPS2: f64 = 9.806_65;
