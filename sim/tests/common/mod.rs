//! Helpers shared by the simulator's test files.
#![allow(dead_code)]

use estimator::aero::AeroState;
use runway_friction_sim::TruthSample;

/// The truth's aerodynamic state as the estimator's model takes it
/// ([`TruthSample::estimator_aero_state`]).
pub fn estimator_aero_state(t: &TruthSample) -> AeroState {
    t.estimator_aero_state()
}
