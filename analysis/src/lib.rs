//! The thesis's analyses (Curry 2013, section 4) over the simulator (the
//! truth) and the estimator (the method), as library functions the
//! `runway-mu analyze` command calls:
//!
//! - [`estimation`]: true against estimated friction per surface, without
//!   noise, with white recorder noise and with each crosswind profile
//!   (thesis Tables 7, 9, 11);
//! - [`rate_sweep`]: the change in average mu against the recorder rate,
//!   with and without the filters (Tables 12-15);
//! - [`sensitivity`]: one a priori parameter of the estimator's aircraft
//!   file at a time, -25 % to +25 % (Tables 17-25), against the estimator's
//!   own first-order uncertainty model;
//! - [`monte_carlo`]: every a priori parameter at once, normal and bounded at
//!   +-27 % (Tables 26-30);
//! - [`report`]: all of them into one Markdown report.
//!
//! Shared machinery: [`case`] (simulate a landing once, re-record it, run an
//! [`case::EstimationStep`] on the frames, score the result against the
//! truth), [`params`] (the a priori parameters and how a fractional error is
//! applied to the aircraft file or the frames), [`table`] (CSV and Markdown),
//! [`plot`] (PNG and SVG with plotters) and [`thesis`] (the thesis's own
//! figures, read from `data/reference/thesis-figures.toml`).
//!
//! The truth is the simulator's own aircraft (`sim/aircraft/bizjet-truth.toml`);
//! the estimator's file (`estimator/aircraft/bizjet.toml`) is an operator's
//! approximation of it, so the baseline error is not zero. Sensitivity and
//! Monte Carlo results are changes from that baseline. See docs/analysis.md.
pub mod case;
pub mod estimation;
pub mod monte_carlo;
pub mod output;
pub mod params;
pub mod plot;
pub mod rate_sweep;
pub mod report;
pub mod sensitivity;
pub mod table;
pub mod thesis;

pub use case::{Context, EstimationStep, InProcess, Offline, Score, TruthRun};
pub use params::Param;

/// Errors of an analysis; each names its input.
#[derive(Debug, thiserror::Error)]
pub enum AnalysisError {
    #[error(transparent)]
    Sim(#[from] runway_friction_sim::SimError),
    #[error(transparent)]
    Estimator(#[from] estimator::ConfigError),
    #[error("{path}: {message}")]
    Io { path: String, message: String },
    #[error("{0}")]
    Invalid(String),
}

impl AnalysisError {
    pub fn io(path: &std::path::Path, e: impl std::fmt::Display) -> Self {
        Self::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        }
    }
}
