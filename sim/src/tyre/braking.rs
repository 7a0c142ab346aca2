//! Braking friction coefficient versus slip ratio and ground speed.
//!
//! The thesis found (Figures 7-12) that the braking coefficient on every
//! surface is `mu_ref` times one surface-independent function `f(s, V)`:
//! each column of its table is the dry column scaled by `mu_ref / 0.909` to
//! five digits. We reconstruct `f` as a Burckhardt slip curve whose level
//! falls with *sliding speed* `s V` (Burckhardt's velocity-extended form, as
//! in Kiencke & Nielsen):
//!
//! `f(s, V) = [C1 (1 - exp(-C2 s)) - C3 s] * exp(-(s V / V_C)^M)`
//!
//! Why this form: rubber friction drops with the speed at which the tread
//! slides over the pavement (flash heating, reduced adhesion time, viscous
//! film), and the sliding speed of a braked tyre is `s V`. It reproduces the
//! three ESDU/Balkwill features at once: a peak near `s` = 0.2-0.3 that
//! hardly moves with speed, a peak level that falls slowly with speed, and a
//! locked-wheel (skid) level that falls much faster with speed than the peak
//! (ESDU's `mu_skid / mu_max = 48.1 / (50.2 + V_kt)` behaviour). A separable
//! `peak(V) * shape(s)` cannot match the thesis's min/max spread (Table 2)
//! together with its averages; see `friction_curves` for the calibration.
//!
//! The three regimes of the thesis:
//! - **static** (`V` below [`STATIC_SPEED_MPS`]): slip is undefined; the
//!   coefficient blends to the `V = 0` curve's value at full slip, which is
//!   the friction limit a held brake can use;
//! - **slipping** (`0 < s < 1`): the curve above;
//! - **full skid** (`s` within [`FULL_SKID_SLIP`] of 1): the same curve
//!   (labelled separately), so the coefficient is continuous across regimes.
//!
//! Tyre pressure enters through the ESDU-type dry-runway factor
//! `(1 - 0.0011 p_psi)`, normalised to the calibration (main-tyre)
//! pressure so the thesis values are reproduced exactly for the main tyre.

use super::{check_dynamic_inputs, InvalidParameter, Surface, Tyre, MAIN_TYRE_PRESSURE_PA};

/// Ground speed below which the tyre is treated as static, m/s.
/// Slip ratio is 0/0 at standstill; 0.1 m/s is well below any speed the
/// FDR resolves (0.2 % of range), so the blend never affects estimates.
pub const STATIC_SPEED_MPS: f64 = 0.1;

/// Slip within this distance of 1 is reported as the full-skid regime.
pub const FULL_SKID_SLIP: f64 = 1.0e-3;

/// ESDU-type pressure sensitivity of peak friction, 1/psi (public MATLAB
/// ground-roll model: `mu_max = 0.912 (1 - 0.0011 p)`; fidelity unverified).
pub const PRESSURE_SENSITIVITY_PER_PSI: f64 = 0.0011;

const PA_PER_PSI: f64 = 6894.757;

/// Parameters of the surface-independent slip curve `f(s, V)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SlipCurve {
    /// Asymptotic adhesion level at zero sliding speed (Burckhardt c1).
    pub c1: f64,
    /// Rise rate of adhesion with slip (Burckhardt c2).
    pub c2: f64,
    /// Linear decay with slip (Burckhardt c3).
    pub c3: f64,
    /// Sliding speed at which friction has fallen by 1/e, m/s.
    pub sliding_speed_scale_mps: f64,
    /// Exponent of the sliding-speed decay.
    pub sliding_exponent: f64,
}

/// The slip curve calibrated against the thesis's Figures 7-12 and Table 2.
///
/// Procedure (`friction_curves::calibrate_slip_curve`, rerun with
/// `cargo test -p runway-friction-sim --release --test friction_model --
/// --ignored recalibrate`): Nelder-Mead from Burckhardt's published
/// dry-asphalt set (c1 = 1.2801, c2 = 23.99, c3 = 0.52) with
/// `V_C = 50 m/s, M = 1`, minimising the sum of squared relative errors of
/// the ten fixed-slip run averages (dry column / 0.909), Table 2's max and
/// min, the max of the average (slip sweep 0.15-0.35 step 0.01) and a
/// penalty on its slip moving from 0.25, plus 10x the squared worst error.
/// Runs use the Figures 7-12 test: 50 m/s held 2 s, then -2.5 m/s^2,
/// sampled every 0.01 s over t in [0, 20] s and averaged per sample.
/// The fit drives `c3` to ~0: at these sliding speeds the post-peak decay is
/// explained entirely by the sliding-speed term, so it is set to 0.
pub const THESIS_SLIP_CURVE: SlipCurve = SlipCurve {
    c1: BURCKHARDT_C1,
    c2: BURCKHARDT_C2,
    c3: BURCKHARDT_C3,
    sliding_speed_scale_mps: SLIDING_SPEED_SCALE_MPS,
    sliding_exponent: SLIDING_EXPONENT,
};

/// Fitted adhesion level (see [`THESIS_SLIP_CURVE`] for the procedure).
pub const BURCKHARDT_C1: f64 = 0.815_337;
/// Fitted slip rise rate (see [`THESIS_SLIP_CURVE`]).
pub const BURCKHARDT_C2: f64 = 12.181_28;
/// Fitted linear slip decay; the fit returned ~1e-17, i.e. 0.
pub const BURCKHARDT_C3: f64 = 0.0;
/// Fitted sliding-speed scale, m/s (fit returned 1/0.026029).
pub const SLIDING_SPEED_SCALE_MPS: f64 = 1.0 / 0.026_029_18;
/// Fitted sliding-speed exponent.
pub const SLIDING_EXPONENT: f64 = 1.538_05;

impl SlipCurve {
    /// `f(s, V)`: braking coefficient divided by `mu_ref`. `slip` is clamped
    /// to [0, 1] and `speed_mps` to >= 0, so any finite input is safe.
    pub fn normalised(&self, slip: f64, speed_mps: f64) -> f64 {
        let s = slip.clamp(0.0, 1.0);
        let v = speed_mps.max(0.0);
        let adhesion = self.c1 * (1.0 - (-self.c2 * s).exp()) - self.c3 * s;
        let sliding = (s * v / self.sliding_speed_scale_mps).powf(self.sliding_exponent);
        (adhesion * (-sliding).exp()).max(0.0)
    }

    /// Peak of `f(., V)` and the slip where it occurs (golden-section search
    /// on [0, 1]; the curve is unimodal in slip). Deterministic, no alloc.
    pub fn peak(&self, speed_mps: f64) -> (f64, f64) {
        let (mut a, mut b) = (0.0_f64, 1.0_f64);
        let r = 0.5 * (5.0_f64.sqrt() - 1.0);
        let mut x1 = b - r * (b - a);
        let mut x2 = a + r * (b - a);
        let mut f1 = self.normalised(x1, speed_mps);
        let mut f2 = self.normalised(x2, speed_mps);
        for _ in 0..60 {
            if f1 < f2 {
                a = x1;
                x1 = x2;
                f1 = f2;
                x2 = a + r * (b - a);
                f2 = self.normalised(x2, speed_mps);
            } else {
                b = x2;
                x2 = x1;
                f2 = f1;
                x1 = b - r * (b - a);
                f1 = self.normalised(x1, speed_mps);
            }
        }
        let s = 0.5 * (a + b);
        (s, self.normalised(s, speed_mps))
    }

    /// Coefficient available to a held brake at standstill (`f(1, 0)`).
    pub fn static_normalised(&self) -> f64 {
        self.normalised(1.0, 0.0)
    }
}

/// Which of the thesis's three braking cases applies.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BrakingRegime {
    /// Ground speed ~ 0: the coefficient is the static friction limit.
    Static,
    /// 0 <= slip < 1 at speed.
    Slipping,
    /// Wheel locked (slip ~ 1).
    FullSkid,
}

/// Braking friction of one tyre.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BrakingFriction {
    /// Braking coefficient (force / vertical load), >= 0, opposing motion.
    pub mu: f64,
    /// Regime used.
    pub regime: BrakingRegime,
}

/// ESDU-type pressure factor, 1 at the calibration pressure.
pub fn pressure_factor(tyre: &Tyre) -> f64 {
    let f = |p_pa: f64| 1.0 - PRESSURE_SENSITIVITY_PER_PSI * p_pa / PA_PER_PSI;
    // Tyre::validate caps pressure at 3 MPa, where f is still ~0.52.
    f(tyre.inflation_pressure_pa) / f(MAIN_TYRE_PRESSURE_PA)
}

/// Braking friction coefficient with the thesis-calibrated curve.
///
/// `slip_ratio` = (V_ground - V_wheel) / V_ground in [0, 1] (braking only;
/// driven wheels with negative slip are outside this model).
pub fn braking_coefficient(
    surface: &Surface,
    slip_ratio: f64,
    speed_mps: f64,
    load_n: f64,
    tyre: &Tyre,
) -> Result<BrakingFriction, InvalidParameter> {
    braking_coefficient_with(&THESIS_SLIP_CURVE, surface, slip_ratio, speed_mps, load_n, tyre)
}

/// [`braking_coefficient`] with an explicit slip curve (for calibration and
/// sensitivity studies).
pub fn braking_coefficient_with(
    curve: &SlipCurve,
    surface: &Surface,
    slip_ratio: f64,
    speed_mps: f64,
    load_n: f64,
    tyre: &Tyre,
) -> Result<BrakingFriction, InvalidParameter> {
    surface.validate()?;
    tyre.validate()?;
    braking_coefficient_validated(curve, surface, slip_ratio, speed_mps, load_n, tyre)
}

/// [`braking_coefficient_with`] for a surface and tyre the caller has
/// already validated: the same formulas and input checks.
pub(crate) fn braking_coefficient_validated(
    curve: &SlipCurve,
    surface: &Surface,
    slip_ratio: f64,
    speed_mps: f64,
    load_n: f64,
    tyre: &Tyre,
) -> Result<BrakingFriction, InvalidParameter> {
    check_dynamic_inputs(speed_mps, load_n)?;
    if !slip_ratio.is_finite() || !(0.0..=1.0).contains(&slip_ratio) {
        return Err(InvalidParameter::new(
            "slip_ratio",
            slip_ratio,
            "must be in [0, 1] (braking)",
        ));
    }
    let scale = surface.mu_ref * pressure_factor(tyre);
    let (normalised, regime) = if speed_mps < STATIC_SPEED_MPS {
        let w = speed_mps / STATIC_SPEED_MPS;
        let at_edge = curve.normalised(slip_ratio, STATIC_SPEED_MPS);
        (
            (1.0 - w) * curve.static_normalised() + w * at_edge,
            BrakingRegime::Static,
        )
    } else if slip_ratio >= 1.0 - FULL_SKID_SLIP {
        (curve.normalised(slip_ratio, speed_mps), BrakingRegime::FullSkid)
    } else {
        (curve.normalised(slip_ratio, speed_mps), BrakingRegime::Slipping)
    };
    let mu = if load_n > 0.0 { scale * normalised } else { 0.0 };
    Ok(BrakingFriction { mu, regime })
}
