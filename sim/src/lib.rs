//! The "truth": a six-degree-of-freedom landing simulator with tyre friction,
//! antiskid and a flight-data recorder.
pub mod antiskid;
pub mod tyre;
pub mod friction_curves;
pub mod csv;
pub mod dynamics;
pub mod fdr;
pub mod landing;
pub mod rcam;
pub mod scenario;
pub mod wind;

pub use dynamics::{GearTruth, Simulator, TruthSample, GEAR_NAMES, N_GEAR};
pub use fdr::{FdrConfig, FdrFrame, FdrRecorder, ParamSpec};
pub use landing::{run_landing, LandingResult, RunOptions, Summary};
pub use scenario::{LandingConfig, Runway, Scenario, SimError};
pub use wind::{CrosswindProfile, WindField};
