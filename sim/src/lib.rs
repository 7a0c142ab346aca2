//! The "truth": a six-degree-of-freedom landing simulator with tyre friction,
//! antiskid and a flight-data recorder.
pub mod antiskid;
pub mod tyre;
pub mod friction_curves;
