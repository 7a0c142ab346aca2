//! Rolling resistance: carcass hysteresis plus contaminant drag (Balkwill).
//!
//! Reconstruction (the thesis's equations were lost, its Table 1 constants
//! survived):
//!
//! **Carcass hysteresis.** Table 1 prints two "constants in the definition of
//! the rolling friction coefficient", `3.7699e-3 N^-1/3` and
//! `4.608e-5 N^-1/3 m^-1` (English `2.31e-5 lbf^-1/3 ft^-1`). The two unit
//! systems agree only if the second constant multiplies a speed (the table
//! gives the main-gear speed in ft/s), and the `N^-1/3` says both multiply
//! `F_z^(1/3)`. Table 1 also lists atmospheric pressure, which only makes
//! sense as the scale for inflation pressure. We therefore take
//!
//! `mu_carcass = (K0 + K1 V) * (F_z * A_main / A)^(1/3) * p_atm / p`
//!
//! with `A = w D` the tyre's frontal "size". The `A_main / A` factor is our
//! estimate of the size dependence (hysteresis loss grows with deflection,
//! i.e. with load per unit tyre size); it is exactly 1 for the main tyre, so
//! the printed constants are used as printed. For the thesis's test reaction
//! (28537.7 N) this gives 0.012-0.020 (main) and 0.019-0.031 (nose) over
//! 0-50 m/s, inside the 0.01-0.05 span of Figures 5-6.
//!
//! **Contaminant drag.** Pressure drag of the contaminant pushed ahead of
//! the tyre, `0.5 rho V^2 C_D w d` (the CS-25 AMC 25.1591 displacement-drag
//! form), plus skin friction along the wetted arc of the tyre, whose chord
//! is `2 sqrt(D d)` for `d << D`. The second term is where the tyre diameter
//! enters. Hydroplaning (drag falling off above `9 sqrt(p_psi)` kt) is not
//! modelled: the thesis's wet case is a thin film where it is negligible.
//!
//! The third Balkwill source, braking friction, is in [`super::braking`].

use super::{check_dynamic_inputs, InvalidParameter, Surface, Tyre, ATMOSPHERIC_PRESSURE_PA};

/// Speed-independent carcass constant, N^-1/3 (thesis Table 1, as printed).
pub const CARCASS_K0_PER_CBRT_N: f64 = 3.7699e-3;

/// Speed-proportional carcass constant, N^-1/3 (m/s)^-1 (thesis Table 1,
/// printed as "N^-1/3 m^-1"; its English twin 2.31e-5 lbf^-1/3 ft^-1
/// converts to it exactly when read per ft/s, see the module doc).
pub const CARCASS_K1_PER_CBRT_N_PER_MPS: f64 = 4.608e-5;

/// Displacement (pressure) drag coefficient of a contaminant layer ahead of
/// the tyre: 0.75, the value CS-25 AMC 25.1591 gives for water and slush.
pub const DISPLACEMENT_DRAG_COEFFICIENT: f64 = 0.75;

/// Skin-friction coefficient of the contaminant along the wetted tyre arc.
/// Estimated (turbulent flat-plate order of magnitude, 0.003-0.005).
pub const CONTAMINANT_SKIN_FRICTION_COEFFICIENT: f64 = 0.004;

/// The two rolling-resistance sources as coefficients (force / load).
/// Both are magnitudes; the force opposes the wheel-centre ground velocity.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RollingResistance {
    /// Carcass hysteresis coefficient.
    pub carcass: f64,
    /// Contaminant displacement/compression drag coefficient.
    pub contaminant: f64,
}

impl RollingResistance {
    /// Total rolling-resistance coefficient.
    pub fn total(&self) -> f64 {
        self.carcass + self.contaminant
    }
}

/// Rolling resistance of one tyre at ground speed `speed_mps` under the
/// vertical load `load_n`. A load <= 0 (wheel airborne) gives zeros.
pub fn rolling_resistance(
    surface: &Surface,
    tyre: &Tyre,
    speed_mps: f64,
    load_n: f64,
) -> Result<RollingResistance, InvalidParameter> {
    surface.validate()?;
    tyre.validate()?;
    rolling_resistance_validated(surface, tyre, speed_mps, load_n)
}

/// [`rolling_resistance`] for a surface and tyre the caller has already
/// validated (the simulator checks both once, at construction): the same
/// formulas and input checks, without re-validating the parameter sets on
/// every call of the inner loop.
pub(crate) fn rolling_resistance_validated(
    surface: &Surface,
    tyre: &Tyre,
    speed_mps: f64,
    load_n: f64,
) -> Result<RollingResistance, InvalidParameter> {
    RollingConstants::new(surface, tyre).resistance(speed_mps, load_n)
}

/// The load- and speed-independent factors of [`rolling_resistance`] for
/// one validated tyre on one validated surface, computed once (the
/// simulator's legs evaluate the resistance several times per step): the
/// formulas' own products, so [`Self::resistance`] gives the same bits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct RollingConstants {
    /// Main-gear tyre size over this tyre's (width x diameter).
    size_ratio: f64,
    /// Atmospheric over inflation pressure.
    pressure_ratio: f64,
    /// Half the contaminant density (kg/m^3).
    half_density_kg_m3: f64,
    width_m: f64,
    /// `C_disp depth + C_f wetted chord` (m); `None` without a layer.
    drag_length_m: Option<f64>,
}

impl RollingConstants {
    pub(crate) fn new(surface: &Surface, tyre: &Tyre) -> Self {
        let main = Tyre::MAIN_GEAR;
        // A layer deeper than the tyre radius would submerge the axle: cap it.
        let depth_m = surface.contaminant_depth_m.min(tyre.radius_m());
        Self {
            size_ratio: (main.width_m * main.diameter_m) / (tyre.width_m * tyre.diameter_m),
            pressure_ratio: ATMOSPHERIC_PRESSURE_PA / tyre.inflation_pressure_pa,
            half_density_kg_m3: 0.5 * surface.contaminant_density_kg_m3,
            width_m: tyre.width_m,
            drag_length_m: (depth_m > 0.0).then(|| {
                let wetted_chord_m = 2.0 * (tyre.diameter_m * depth_m).sqrt();
                DISPLACEMENT_DRAG_COEFFICIENT * depth_m
                    + CONTAMINANT_SKIN_FRICTION_COEFFICIENT * wetted_chord_m
            }),
        }
    }

    /// The resistance at ground speed `speed_mps` under `load_n` (the input
    /// checks of [`rolling_resistance`]).
    pub(crate) fn resistance(
        &self,
        speed_mps: f64,
        load_n: f64,
    ) -> Result<RollingResistance, InvalidParameter> {
        check_dynamic_inputs(speed_mps, load_n)?;
        if load_n <= 0.0 {
            return Ok(RollingResistance::default());
        }
        let carcass = (CARCASS_K0_PER_CBRT_N + CARCASS_K1_PER_CBRT_N_PER_MPS * speed_mps)
            * cube_root(load_n * self.size_ratio)
            * self.pressure_ratio;
        let contaminant = match self.drag_length_m {
            Some(length_m) => {
                let dynamic_pressure_pa = self.half_density_kg_m3 * speed_mps * speed_mps;
                let drag_n = dynamic_pressure_pa * self.width_m * length_m;
                drag_n / load_n
            }
            None => 0.0,
        };
        Ok(RollingResistance { carcass, contaminant })
    }
}

/// Cube root of a positive finite `x` to within 2 ulp of `f64::cbrt`, in a
/// fraction of its instructions (the simulator evaluates the carcass term
/// several times per step): an exponent-third first guess from the bit
/// pattern (within 4 %), then three Halley steps (cubic convergence:
/// 4e-2, 1e-5, 1e-15, then rounding). Zero, subnormal and non-finite inputs go to
/// `f64::cbrt`.
fn cube_root(x: f64) -> f64 {
    if !(x.is_finite() && x > f64::MIN_POSITIVE) {
        return x.cbrt();
    }
    // Divide the biased exponent (and mantissa bits) by three.
    const THIRD_OF_BIAS: u64 = 0x2A9F_7893_782D_A1CE;
    let mut y = f64::from_bits(x.to_bits() / 3 + THIRD_OF_BIAS);
    for _ in 0..3 {
        let y3 = y * y * y;
        y *= (y3 + 2.0 * x) / (2.0 * y3 + x);
    }
    y
}

#[cfg(test)]
mod cube_root_tests {
    use super::cube_root;

    /// Within 2 ulp of the correctly rounded root over the loads the model
    /// sees and far beyond (1e-6 N to 1e12 N), cubes included.
    #[test]
    fn cube_root_matches_cbrt_to_two_ulp() {
        let mut x = 1e-6_f64;
        while x < 1e12 {
            let (a, b) = (cube_root(x), x.cbrt());
            assert!((a - b).abs() <= 2.0 * f64::EPSILON * b, "{x}: {a} vs {b}");
            x *= 1.013;
        }
        for k in 1..200 {
            let c = f64::from(k);
            assert!((cube_root(c * c * c) - c).abs() <= 2.0 * f64::EPSILON * c, "{c}");
        }
        assert_eq!(cube_root(0.0), 0.0);
    }
}
