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

use super::braking::{
    braking_coefficient, braking_coefficient_validated, pressure_factor, BrakingFriction, THESIS_SLIP_CURVE,
};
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
    combined_impl::<true>(surface, slip_ratio, slip_angle_rad, speed_mps, load_n, tyre)
}

/// The combined model; `CHECKED` re-validates the surface and the tyre
/// (in the braking model, so the errors come in the same order).
fn combined_impl<const CHECKED: bool>(
    surface: &Surface,
    slip_ratio: f64,
    slip_angle_rad: f64,
    speed_mps: f64,
    load_n: f64,
    tyre: &Tyre,
) -> Result<CombinedFriction, InvalidParameter> {
    let braking = |s: f64| {
        if CHECKED {
            braking_coefficient(surface, s, speed_mps, load_n, tyre)
        } else {
            braking_coefficient_validated(&THESIS_SLIP_CURVE, surface, s, speed_mps, load_n, tyre)
        }
    };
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
        braking(0.0)?;
        return Ok(CombinedFriction {
            longitudinal: 0.0,
            lateral: 0.0,
        });
    }
    let equivalent_slip = (r * REFERENCE_PEAK_SLIP).min(1.0);
    let BrakingFriction { mu, .. } = braking(equivalent_slip)?;
    Ok(CombinedFriction {
        longitudinal: mu * rx / r,
        lateral: mu * ry / r,
    })
}

/// The combined coefficients of one tyre on one surface with the inputs
/// validated once, for the simulator's inner loop: the same formulas as
/// [`combined_coefficients`] (above the static regime), plus the slope of
/// the longitudinal coefficient with respect to slip, which the
/// simulator's linearly implicit wheel update needs. Both come from the
/// same three transcendental evaluations.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CombinedCurve {
    /// `mu_ref` times the tyre-pressure factor.
    scale: f64,
    curve: super::braking::SlipCurve,
    /// `1 / tan(PEAK_SLIP_ANGLE_RAD)`.
    inv_tan_peak: f64,
    /// The same tyre's rolling resistance on the same surface.
    rolling: super::RollingConstants,
}

/// Combined coefficients and the longitudinal slope.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CombinedWithSlope {
    pub longitudinal: f64,
    pub lateral: f64,
    /// `d longitudinal / d slip_ratio` and `d lateral / d slip_ratio` at
    /// fixed slip angle and speed.
    pub longitudinal_slope: f64,
    pub lateral_slope: f64,
}

impl CombinedCurve {
    /// Validates the surface and the tyre (the errors of [`combined_coefficients`]).
    pub fn new(surface: &Surface, tyre: &Tyre) -> Result<Self, InvalidParameter> {
        surface.validate()?;
        tyre.validate()?;
        Ok(Self {
            scale: surface.mu_ref * pressure_factor(tyre),
            curve: THESIS_SLIP_CURVE,
            inv_tan_peak: 1.0 / PEAK_SLIP_ANGLE_RAD.tan(),
            rolling: super::RollingConstants::new(surface, tyre),
        })
    }

    /// Rolling resistance of this tyre on this surface
    /// ([`super::rolling_resistance`], its factors computed once).
    pub(crate) fn rolling_resistance(
        &self,
        speed_mps: f64,
        load_n: f64,
    ) -> Result<super::RollingResistance, InvalidParameter> {
        self.rolling.resistance(speed_mps, load_n)
    }

    /// Normalised braking curve `f(s, V)` and `df/ds`.
    fn normalised_with_slope(&self, slip: f64, speed_mps: f64) -> (f64, f64) {
        let c = &self.curve;
        let s = slip.clamp(0.0, 1.0);
        let v = speed_mps.max(0.0);
        let e2 = (-c.c2 * s).exp();
        let adhesion = c.c1 * (1.0 - e2) - c.c3 * s;
        let d_adhesion = c.c1 * c.c2 * e2 - c.c3;
        let sliding = (s * v / c.sliding_speed_scale_mps).powf(c.sliding_exponent);
        let d_sliding = if s > 0.0 {
            c.sliding_exponent * sliding / s
        } else {
            0.0
        };
        let e = (-sliding).exp();
        // `normalised` clamps a negative curve (large c3) to zero.
        if adhesion >= 0.0 {
            (adhesion * e, (d_adhesion - adhesion * d_sliding) * e)
        } else {
            (0.0, 0.0)
        }
    }

    /// Coefficients alone (the simulator's truth at each step): the same
    /// inputs and formulas as [`Self::coefficients_with_slope`], without the
    /// slope.
    pub fn coefficients(&self, slip_ratio: f64, tan_slip_angle: f64, speed_mps: f64) -> CombinedFriction {
        let rx = slip_ratio / REFERENCE_PEAK_SLIP;
        let ry = tan_slip_angle * self.inv_tan_peak;
        let r = (rx * rx + ry * ry).sqrt();
        if r == 0.0 {
            return CombinedFriction {
                longitudinal: 0.0,
                lateral: 0.0,
            };
        }
        let mu = self.scale
            * self
                .curve
                .normalised((r * REFERENCE_PEAK_SLIP).min(1.0), speed_mps);
        CombinedFriction {
            longitudinal: mu * rx / r,
            lateral: mu * ry / r,
        }
    }

    /// Coefficients at slip ratio `slip_ratio` (0..1), the tangent of the
    /// slip angle (within [`MAX_SLIP_ANGLE_RAD`]) and speed (at or above
    /// the static speed; below it the caller uses [`combined_coefficients`]).
    pub fn coefficients_with_slope(
        &self,
        slip_ratio: f64,
        tan_slip_angle: f64,
        speed_mps: f64,
    ) -> CombinedWithSlope {
        let rx = slip_ratio / REFERENCE_PEAK_SLIP;
        let ry = tan_slip_angle * self.inv_tan_peak;
        // The components are coefficients of order one: no overflow for `hypot` to guard.
        let r = (rx * rx + ry * ry).sqrt();
        if r == 0.0 {
            let (_, df) = self.normalised_with_slope(0.0, speed_mps);
            return CombinedWithSlope {
                longitudinal: 0.0,
                lateral: 0.0,
                longitudinal_slope: self.scale * df,
                lateral_slope: 0.0,
            };
        }
        let unclamped = r * REFERENCE_PEAK_SLIP;
        let equivalent_slip = unclamped.min(1.0);
        let (f, df) = self.normalised_with_slope(equivalent_slip, speed_mps);
        let mu = self.scale * f;
        let (ux, uy) = (rx / r, ry / r);
        let d_equivalent = if unclamped < 1.0 { ux } else { 0.0 };
        // d(rx / r)/ds and d(ry / r)/ds with rx = s / S_P.
        let d_ux = uy * uy / (r * REFERENCE_PEAK_SLIP);
        let d_uy = -ux * uy / (r * REFERENCE_PEAK_SLIP);
        CombinedWithSlope {
            longitudinal: mu * ux,
            lateral: mu * uy,
            longitudinal_slope: self.scale * (df * d_equivalent * ux + f * d_ux),
            lateral_slope: self.scale * (df * d_equivalent * uy + f * d_uy),
        }
    }
}

#[cfg(test)]
mod fast_path_tests {
    use super::*;

    /// The fast path gives the validated function's coefficients and a
    /// slope equal to its central difference, braking and combined.
    #[test]
    fn fast_path_matches_the_validated_model_and_its_slope() {
        for surface in [Surface::dry(), Surface::wet(), Surface::snow_ice()] {
            for tyre in [Tyre::MAIN_GEAR, Tyre::NOSE_GEAR] {
                let fast = CombinedCurve::new(&surface, &tyre).unwrap();
                for &v in &[0.2, 3.0, 20.0, 50.0] {
                    for &a in &[0.0, 0.01, -0.05, 0.3] {
                        for &s in &[0.0, 0.02, 0.1, 0.25, 0.5, 0.9] {
                            let f = fast.coefficients_with_slope(s, f64::tan(a), v);
                            let r = combined_coefficients(&surface, s, a, v, 1e4, &tyre).unwrap();
                            let plain = fast.coefficients(s, f64::tan(a), v);
                            // Same formulas, grouped as the public function groups them.
                            assert!((plain.longitudinal - f.longitudinal).abs() < 1e-15, "{s} {a} {v}");
                            assert!((plain.lateral - f.lateral).abs() < 1e-15, "{s} {a} {v}");
                            assert!((plain.longitudinal - r.longitudinal).abs() < 1e-12, "{s} {a} {v}");
                            assert!((f.longitudinal - r.longitudinal).abs() < 1e-12, "{s} {a} {v}");
                            assert!((f.lateral - r.lateral).abs() < 1e-12, "{s} {a} {v}");
                            let h = 1e-6;
                            let lo =
                                combined_coefficients(&surface, (s - h).max(0.0), a, v, 1e4, &tyre).unwrap();
                            let hi = combined_coefficients(&surface, s + h, a, v, 1e4, &tyre).unwrap();
                            let fd = (hi.longitudinal - lo.longitudinal) / (s + h - (s - h).max(0.0));
                            let fd_y = (hi.lateral - lo.lateral) / (s + h - (s - h).max(0.0));
                            assert!(
                                (f.lateral_slope - fd_y).abs() < 1e-4 * (1.0 + fd_y.abs()),
                                "{s} {a} {v}"
                            );
                            assert!(
                                (f.longitudinal_slope - fd).abs() < 1e-4 * (1.0 + fd.abs()),
                                "{} slip {s} angle {a} speed {v}: slope {} vs {fd}",
                                surface.name,
                                f.longitudinal_slope
                            );
                        }
                    }
                }
            }
        }
    }
}
