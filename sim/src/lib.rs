//! The "truth": a six-degree-of-freedom landing simulator with tyre friction,
//! antiskid and a flight-data recorder. A library only: the command line,
//! FMU co-simulation, Rerun recordings and CSV live in the `runway-mu` crate.
//!
//! - [`dynamics`]: the simulator: state, controls, the multirate and RK4 schemes ([`Simulator`]), over
//!   [`gear`] (strut, contact, wheel), [`air_data`] and [`rigid_body`].
//! - [`autopilot`], [`trim`]: the approach autopilot (glide path, flare,
//!   de-rotation) and the trim it starts from.
//! - [`scenario`]: runway, landing settings and the scenario TOML file.
//! - [`wind`]: named crosswind profiles.
//! - [`fdr`]: the flight-data recorder, Appendix M rates and resolutions.
//! - [`landing`]: simulate, record, estimate and summarise one landing.
//! - [`batch`]: many landings over all cores, deterministic per master seed.
//! - [`truth`]: the simulated aircraft's own aerodynamics, engines and
//!   atmosphere (its data file is not the estimator's).
//! - [`docket`]: a landing's recorder data as an accident-docket-style CSV.
//! - [`tyre`], [`antiskid`], [`friction_curves`]: the tyre-runway friction
//!   model, antiskid and wheel dynamics.
//!
//! See docs/simulator.md for the model, its checks and its figures.
pub mod air_data;
pub mod antiskid;
pub mod autopilot;
pub mod batch;
pub mod docket;
pub mod dynamics;
pub mod fdr;
pub mod friction_curves;
pub mod gear;
pub mod landing;
pub mod rigid_body;
pub mod scenario;
pub mod trim;
pub mod truth;
pub mod tyre;
pub mod wind;

pub use batch::{run_batch, run_seeds, BatchRun};
pub use dynamics::{GearTruth, Simulator, TruthSample, GEAR_NAMES, N_GEAR};
/// The braking-action logic lives with the estimator's products.
pub use estimator::rcam;
pub use fdr::{FdrConfig, FdrFrame, FdrRecorder, ParamSpec};
pub use landing::{
    estimator_config, run_landing, run_landing_with, FrictionEstimator, LandingObserver, LandingResult,
    RunOptions, Summary,
};
pub use scenario::{LandingConfig, RigidBodyIntegrator, Runway, Scenario, SimError};
pub use truth::TruthAircraft;
pub use wind::{CrosswindProfile, WindField};
