//! Cornering force and its combination with braking (crosswind cases).
//!
//! The lateral curve reuses the braking curve's shape with slip angle in
//! place of slip ratio: `mu_y(alpha) = mu_x(s = S_P tan(alpha)/tan(ALPHA_P))`.
//! Combined slip uses the normalised-slip ("similarity") friction-circle
//! construction: with `rx = s / S_P`, `ry = tan(alpha) / tan(ALPHA_P)` and
//! `r = hypot(rx, ry)`, the resultant coefficient is the braking curve at
//! the equivalent slip `min(r S_P, 1)` and it is split along `(rx, ry)`.
//! Hence pure braking and pure cornering are reproduced exactly, and the
//! resultant `hypot(mu_x, mu_y)` can never exceed the peak of the braking
//! curve at that speed, i.e. the friction available on the surface.
//!
//! Sign convention: the slip angle is `alpha = atan2(v_y, v_x)` of the
//! wheel-centre ground velocity in wheel axes (x along the wheel heading,
//! y to the right). The lateral coefficient has the sign of `alpha` and the
//! lateral tyre force is `-mu_y * load` along y (it opposes the lateral
//! sliding); the longitudinal force is `-mu_x * load` along x.

use super::braking::{braking_coefficient, pressure_factor, BrakingFriction, THESIS_SLIP_CURVE};
use super::{check_dynamic_inputs, InvalidParameter, Surface, Tyre};

/// Slip ratio used to normalise longitudinal slip. Taken from the thesis
/// (maximum of the average braking COF at slip 0.25, Table 2); only the
/// ratio between the two normalisations matters.
pub const REFERENCE_PEAK_SLIP: f64 = 0.25;

/// Slip angle at which cornering friction peaks, rad. Estimated: 8 deg,
/// typical of aircraft bias-ply tyres (NASA TR R-64 measurements peak at
/// roughly 6-10 deg); the thesis gives no cornering data.
pub const PEAK_SLIP_ANGLE_RAD: f64 = 8.0 * std::f64::consts::PI / 180.0;

/// Largest accepted |slip angle|, rad (beyond 80 deg the wheel is sliding
/// sideways and the slip-angle description breaks down).
pub const MAX_SLIP_ANGLE_RAD: f64 = 80.0 * std::f64::consts::PI / 180.0;

/// Longitudinal and lateral friction coefficients of one tyre.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CombinedFriction {
    /// Longitudinal (braking) coefficient, >= 0, opposing the motion.
    pub longitudinal: f64,
    /// Lateral coefficient, sign of the slip angle (see module doc).
    pub lateral: f64,
}

impl CombinedFriction {
    /// Magnitude of the resultant coefficient.
    pub fn resultant(&self) -> f64 {
        self.longitudinal.hypot(self.lateral)
    }
}

/// Peak coefficient available at `speed_mps` (friction-circle radius).
pub fn available_mu(surface: &Surface, speed_mps: f64, tyre: &Tyre) -> f64 {
    surface.mu_ref * pressure_factor(tyre) * THESIS_SLIP_CURVE.peak(speed_mps).1
}

/// Pure cornering coefficient (free-rolling wheel).
pub fn lateral_coefficient(
    surface: &Surface,
    slip_angle_rad: f64,
    speed_mps: f64,
    load_n: f64,
    tyre: &Tyre,
) -> Result<f64, InvalidParameter> {
    Ok(combined_coefficients(surface, 0.0, slip_angle_rad, speed_mps, load_n, tyre)?.lateral)
}

/// Combined braking and cornering coefficients.
pub fn combined_coefficients(
    surface: &Surface,
    slip_ratio: f64,
    slip_angle_rad: f64,
    speed_mps: f64,
    load_n: f64,
    tyre: &Tyre,
) -> Result<CombinedFriction, InvalidParameter> {
    check_dynamic_inputs(speed_mps, load_n)?;
    if !slip_angle_rad.is_finite() || slip_angle_rad.abs() > MAX_SLIP_ANGLE_RAD {
        return Err(InvalidParameter::new(
            "slip_angle_rad",
            slip_angle_rad,
            "must be finite with |slip angle| <= 80 deg",
        ));
    }
    if !slip_ratio.is_finite() || !(0.0..=1.0).contains(&slip_ratio) {
        return Err(InvalidParameter::new(
            "slip_ratio",
            slip_ratio,
            "must be in [0, 1] (braking)",
        ));
    }
    let rx = slip_ratio / REFERENCE_PEAK_SLIP;
    let ry = slip_angle_rad.tan() / PEAK_SLIP_ANGLE_RAD.tan();
    let r = rx.hypot(ry);
    if r == 0.0 {
        // Validate the remaining inputs even when no force is produced.
        braking_coefficient(surface, 0.0, speed_mps, load_n, tyre)?;
        return Ok(CombinedFriction {
            longitudinal: 0.0,
            lateral: 0.0,
        });
    }
    let equivalent_slip = (r * REFERENCE_PEAK_SLIP).min(1.0);
    let BrakingFriction { mu, .. } = braking_coefficient(surface, equivalent_slip, speed_mps, load_n, tyre)?;
    Ok(CombinedFriction {
        longitudinal: mu * rx / r,
        lateral: mu * ry / r,
    })
}
