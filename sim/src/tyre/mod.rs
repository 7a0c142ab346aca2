//! Tyre-runway friction model after Balkwill (Transport Canada TP 14289E) as
//! used in the thesis (sections 2.3 and 3.1.1).
//!
//! Following Balkwill, the force resisting a rolling/braked tyre is the
//! simple sum, without cross coupling, of
//! 1. carcass hysteresis rolling resistance ([`rolling`]),
//! 2. contaminant displacement/compression drag ([`rolling`]),
//! 3. braking friction between rubber and pavement ([`braking`]),
//!
//! plus, for crosswind cases, a cornering force sharing the same friction
//! budget ([`cornering`]).
//!
//! Conventions used throughout (wheel axes: x forward along the wheel
//! heading, y to the right, z down):
//! - slip ratio `s = (V_ground - V_wheel) / V_ground`, with
//!   `V_wheel = omega * R`: 0 free rolling, 1 locked;
//! - every *coefficient* returned is a non-negative magnitude (except the
//!   lateral one, which carries the sign of the slip angle); the matching
//!   longitudinal force is `coefficient * load` and acts *opposite* to the
//!   ground velocity of the wheel centre;
//! - vertical load is positive in compression; a load <= 0 means the wheel
//!   is off the ground and every coefficient is 0.

pub mod braking;
pub mod cornering;
pub mod rolling;
pub mod surface;

pub use braking::{braking_coefficient, BrakingFriction, BrakingRegime};
pub use cornering::{
    combined_coefficients, lateral_coefficient, CombinedCurve, CombinedFriction, CombinedWithSlope,
};
pub(crate) use rolling::RollingConstants;
pub use rolling::{rolling_resistance, RollingResistance};
pub use surface::{Surface, UnknownSurface};

use serde::{Deserialize, Serialize};

/// A model input outside its domain. `field` names the offending quantity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InvalidParameter {
    /// Name of the offending field or argument (e.g. `"mu_ref"`).
    pub field: &'static str,
    /// The rejected value (NaN when not numeric).
    pub value: f64,
    /// What was expected.
    pub reason: &'static str,
}

impl InvalidParameter {
    pub(crate) fn new(field: &'static str, value: f64, reason: &'static str) -> Self {
        Self { field, value, reason }
    }
}

impl std::fmt::Display for InvalidParameter {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "invalid {} = {}: {}", self.field, self.value, self.reason)
    }
}

impl std::error::Error for InvalidParameter {}

/// Atmospheric pressure (thesis Table 1), Pa. Normalises inflation pressure.
pub const ATMOSPHERIC_PRESSURE_PA: f64 = 101.325e3;

/// Main-gear inflation pressure, Pa.
///
/// Estimated: the thesis does not print it. H22x8.25-10 12PR tyres on
/// regional/business jets are rated around 130-150 psi; 0.95 MPa (138 psi)
/// is taken. The braking curve is calibrated at this pressure, so the
/// ESDU-type pressure correction is exactly 1 for the main tyre.
pub const MAIN_TYRE_PRESSURE_PA: f64 = 0.95e6;

/// Nose-gear inflation pressure, Pa. Estimated (~116 psi, typical for
/// 18x4.4 10PR nose tyres; not printed in the thesis).
pub const NOSE_TYRE_PRESSURE_PA: f64 = 0.80e6;

/// Geometry and inflation of one tyre.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Tyre {
    /// Inflated outside diameter, m.
    pub diameter_m: f64,
    /// Inflated section width, m.
    pub width_m: f64,
    /// Inflation pressure (gauge), Pa.
    pub inflation_pressure_pa: f64,
}

impl Tyre {
    /// Main gear H22x8.25-10 12PR TL: D = 0.5582 m, w = 0.2096 m (thesis
    /// section 2.3); pressure estimated ([`MAIN_TYRE_PRESSURE_PA`]).
    pub const MAIN_GEAR: Tyre = Tyre {
        diameter_m: 0.5582,
        width_m: 0.2096,
        inflation_pressure_pa: MAIN_TYRE_PRESSURE_PA,
    };

    /// Nose gear 18x4.4 10PR TL. Estimated dimensions: the size code gives
    /// 18 in (0.457 m) nominal diameter and 4.4 in (0.112 m) section width;
    /// the thesis does not print inflated values. Pressure estimated
    /// ([`NOSE_TYRE_PRESSURE_PA`]).
    pub const NOSE_GEAR: Tyre = Tyre {
        diameter_m: 0.457,
        width_m: 0.112,
        inflation_pressure_pa: NOSE_TYRE_PRESSURE_PA,
    };

    /// Rolling radius taken as the inflated radius (deflection neglected, as
    /// in the thesis), m.
    pub fn radius_m(&self) -> f64 {
        0.5 * self.diameter_m
    }

    /// Checks the geometry against a broad aircraft-tyre envelope.
    pub fn validate(&self) -> Result<(), InvalidParameter> {
        if !self.diameter_m.is_finite() || self.diameter_m <= 0.05 || self.diameter_m > 2.5 {
            return Err(InvalidParameter::new(
                "diameter_m",
                self.diameter_m,
                "must be in (0.05, 2.5] m",
            ));
        }
        if !self.width_m.is_finite() || self.width_m <= 0.01 || self.width_m > self.diameter_m {
            return Err(InvalidParameter::new(
                "width_m",
                self.width_m,
                "must be in (0.01 m, diameter_m]",
            ));
        }
        if !self.inflation_pressure_pa.is_finite()
            || self.inflation_pressure_pa < 0.1e6
            || self.inflation_pressure_pa > 3.0e6
        {
            return Err(InvalidParameter::new(
                "inflation_pressure_pa",
                self.inflation_pressure_pa,
                "must be in [0.1, 3.0] MPa",
            ));
        }
        Ok(())
    }
}

/// Common checks of the dynamic inputs shared by all sub-models.
pub(crate) fn check_dynamic_inputs(speed_mps: f64, load_n: f64) -> Result<(), InvalidParameter> {
    if !speed_mps.is_finite() || speed_mps < 0.0 {
        return Err(InvalidParameter::new(
            "speed_mps",
            speed_mps,
            "ground speed magnitude must be finite and >= 0",
        ));
    }
    if !load_n.is_finite() {
        return Err(InvalidParameter::new("load_n", load_n, "must be finite"));
    }
    Ok(())
}
