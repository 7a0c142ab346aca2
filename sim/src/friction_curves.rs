//! The thesis's braking-curve test (Figures 7-12, Table 2): the computation
//! behind `runway-mu friction-curves`, and the calibration of the slip curve.
//!
//! Test input: constant main-gear reaction 28537.7337 N, main tyre, ground
//! speed 50 m/s held for 2 s then decelerating at 2.5 m/s^2, fixed slip per
//! run. The thesis plots (and, we find, averages) t in [0, 20] s; the mean is
//! the plain mean of samples every 0.01 s, the way a fixed-step Simulink log
//! is averaged. Changing the sample step to 0.001-0.02 s moves the means by
//! < 0.01 %; extending the window to the 22 s stop would not.

use serde::Serialize;

use crate::tyre::braking::{braking_coefficient_with, SlipCurve, THESIS_SLIP_CURVE};
use crate::tyre::{Surface, Tyre};

/// Constant main-gear reaction of the test, N.
pub const TEST_REACTION_N: f64 = 28537.7337;
/// Initial ground speed, m/s.
pub const TEST_INITIAL_SPEED_MPS: f64 = 50.0;
/// Time the initial speed is held, s.
pub const TEST_HOLD_S: f64 = 2.0;
/// Deceleration after the hold, m/s^2.
pub const TEST_DECELERATION_MPS2: f64 = 2.5;
/// End of the averaging window, s.
pub const TEST_WINDOW_END_S: f64 = 20.0;
/// Sampling step of the run, s.
pub const TEST_SAMPLE_STEP_S: f64 = 0.01;
/// The ten fixed slips of Figures 7-12.
pub const TEST_SLIPS: [f64; 10] = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0];

/// Ground speed of the test at time `t_s`.
pub fn test_speed_mps(t_s: f64) -> f64 {
    if t_s <= TEST_HOLD_S {
        TEST_INITIAL_SPEED_MPS
    } else {
        (TEST_INITIAL_SPEED_MPS - TEST_DECELERATION_MPS2 * (t_s - TEST_HOLD_S)).max(0.0)
    }
}

/// One fixed-slip run on one surface.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FrictionCurveRow {
    /// "dry" | "wet" | "snow-ice".
    pub surface: String,
    /// Fixed slip ratio of the run.
    pub slip: f64,
    /// Mean braking coefficient over the window.
    pub mean_mu: f64,
    /// Largest coefficient in the run.
    pub max_mu: f64,
    /// Smallest coefficient in the run.
    pub min_mu: f64,
}

/// Table 2 row.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BrakingSummaryRow {
    /// "dry" | "wet" | "snow-ice".
    pub surface: String,
    /// Largest coefficient over the ten fixed-slip runs.
    pub mu_max: f64,
    /// Smallest coefficient over the ten fixed-slip runs.
    pub mu_min: f64,
    /// Largest run mean over a fine slip sweep.
    pub max_mean_mu: f64,
    /// Slip at which that largest mean occurs.
    pub slip_at_max_mean: f64,
}

fn builtins() -> [Surface; 3] {
    [Surface::dry(), Surface::wet(), Surface::snow_ice()]
}

/// Runs the test at one slip with a given curve; (mean, max, min).
pub fn run_with(curve: &SlipCurve, surface: &Surface, slip: f64) -> (f64, f64, f64) {
    let n = (TEST_WINDOW_END_S / TEST_SAMPLE_STEP_S).round() as usize;
    let (mut sum, mut max, mut min) = (0.0, f64::MIN, f64::MAX);
    for i in 0..=n {
        let v = test_speed_mps(i as f64 * TEST_SAMPLE_STEP_S);
        let mu = braking_coefficient_with(curve, surface, slip, v, TEST_REACTION_N, &Tyre::MAIN_GEAR)
            .map(|b| b.mu)
            .unwrap_or(f64::NAN);
        sum += mu;
        max = max.max(mu);
        min = min.min(mu);
    }
    (sum / (n + 1) as f64, max, min)
}

/// Figures 7-12: 10 slips x 3 built-in surfaces.
pub fn friction_curves() -> Vec<FrictionCurveRow> {
    let mut rows = Vec::with_capacity(30);
    for surface in builtins() {
        for &slip in &TEST_SLIPS {
            let (mean_mu, max_mu, min_mu) = run_with(&THESIS_SLIP_CURVE, &surface, slip);
            rows.push(FrictionCurveRow {
                surface: surface.name.clone(),
                slip,
                mean_mu,
                max_mu,
                min_mu,
            });
        }
    }
    rows
}

/// Slip (and mean) maximising the run mean: 0.005 sweep, then 0.0005
/// refinement around the best point.
pub fn max_mean_with(curve: &SlipCurve, surface: &Surface, lo: f64, hi: f64) -> (f64, f64) {
    let mut best = (lo, f64::MIN);
    let coarse = ((hi - lo) / 0.005).round() as usize;
    for k in 0..=coarse {
        let s = lo + k as f64 * 0.005;
        let m = run_with(curve, surface, s).0;
        if m > best.1 {
            best = (s, m);
        }
    }
    let centre = best.0;
    for k in 0..=20 {
        let s = (centre - 0.005 + k as f64 * 0.0005).clamp(0.0, 1.0);
        let m = run_with(curve, surface, s).0;
        if m > best.1 {
            best = (s, m);
        }
    }
    best
}

/// Table 2 reproduction.
pub fn braking_summary() -> Vec<BrakingSummaryRow> {
    builtins()
        .iter()
        .map(|surface| {
            let (mut mu_max, mut mu_min) = (f64::MIN, f64::MAX);
            for &slip in &TEST_SLIPS {
                let (_, mx, mn) = run_with(&THESIS_SLIP_CURVE, surface, slip);
                mu_max = mu_max.max(mx);
                mu_min = mu_min.min(mn);
            }
            let (slip_at_max_mean, max_mean_mu) = max_mean_with(&THESIS_SLIP_CURVE, surface, 0.0, 1.0);
            BrakingSummaryRow {
                surface: surface.name.clone(),
                mu_max,
                mu_min,
                max_mean_mu,
                slip_at_max_mean,
            }
        })
        .collect()
}

/// Dry-surface calibration targets (thesis values, divided by nothing: the
/// dry surface is used directly).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CalibrationTargets {
    /// Run means at [`TEST_SLIPS`].
    pub means: [f64; 10],
    /// Table 2 mu max.
    pub mu_max: f64,
    /// Table 2 mu min.
    pub mu_min: f64,
    /// Table 2 max of average.
    pub max_mean: f64,
    /// Table 2 slip of the max of average.
    pub slip_at_max_mean: f64,
}

/// Relative errors of a curve against the targets on the dry surface
/// (means, max, min, max-mean, then half the slip offset).
pub fn calibration_errors(curve: &SlipCurve, t: &CalibrationTargets) -> [f64; 14] {
    let dry = Surface::dry();
    let mut e = [0.0; 14];
    let (mut mx, mut mn) = (f64::MIN, f64::MAX);
    for (i, &slip) in TEST_SLIPS.iter().enumerate() {
        let (m, a, b) = run_with(curve, &dry, slip);
        e[i] = m / t.means[i] - 1.0;
        mx = mx.max(a);
        mn = mn.min(b);
    }
    e[10] = mx / t.mu_max - 1.0;
    e[11] = mn / t.mu_min - 1.0;
    let (s, m) = max_mean_with(curve, &dry, 0.15, 0.35);
    e[12] = m / t.max_mean - 1.0;
    e[13] = 0.5 * (s - t.slip_at_max_mean);
    e
}

fn cost(x: &[f64; 5], t: &CalibrationTargets) -> f64 {
    if x.iter().any(|v| !v.is_finite())
        || x[0] <= 0.0
        || x[1] <= 0.0
        || x[2] < 0.0
        || x[3] <= 0.0
        || x[4] <= 0.2
    {
        return 1e9;
    }
    let e = calibration_errors(&to_curve(x), t);
    let worst = e.iter().fold(0.0_f64, |a, v| a.max(v.abs()));
    e.iter().map(|v| v * v).sum::<f64>() + 10.0 * worst * worst
}

fn to_curve(x: &[f64; 5]) -> SlipCurve {
    SlipCurve {
        c1: x[0],
        c2: x[1],
        c3: x[2],
        sliding_speed_scale_mps: 1.0 / x[3],
        sliding_exponent: x[4],
    }
}

/// The documented calibration: Nelder-Mead (6 restarts x `iterations`) on
/// `(c1, c2, c3, 1/V_C, M)` from Burckhardt's dry-asphalt set. Slow (minutes
/// in release); run by the ignored `recalibrate` test.
pub fn calibrate_slip_curve(t: &CalibrationTargets, iterations: usize) -> SlipCurve {
    let mut x0 = [1.2801, 23.99, 0.52, 0.02, 1.0];
    for _ in 0..6 {
        let mut sx = [x0; 6];
        for (i, p) in sx.iter_mut().skip(1).enumerate() {
            p[i] *= 1.2;
        }
        let mut fx = sx.map(|p| cost(&p, t));
        for _ in 0..iterations {
            let mut idx = [0usize, 1, 2, 3, 4, 5];
            idx.sort_by(|&a, &b| fx[a].total_cmp(&fx[b]));
            sx = idx.map(|i| sx[i]);
            fx = idx.map(|i| fx[i]);
            let mut c = [0.0; 5];
            for p in &sx[..5] {
                for j in 0..5 {
                    c[j] += p[j] / 5.0;
                }
            }
            let lerp = |k: f64| -> [f64; 5] { std::array::from_fn(|j| c[j] + k * (c[j] - sx[5][j])) };
            let xr = lerp(1.0);
            let fr = cost(&xr, t);
            if fr < fx[0] {
                let xe = lerp(2.0);
                let fe = cost(&xe, t);
                (sx[5], fx[5]) = if fe < fr { (xe, fe) } else { (xr, fr) };
            } else if fr < fx[4] {
                (sx[5], fx[5]) = (xr, fr);
            } else {
                let xc = lerp(-0.5);
                let fc = cost(&xc, t);
                if fc < fx[5] {
                    (sx[5], fx[5]) = (xc, fc);
                } else {
                    for i in 1..6 {
                        sx[i] = std::array::from_fn(|j| sx[0][j] + 0.5 * (sx[i][j] - sx[0][j]));
                        fx[i] = cost(&sx[i], t);
                    }
                }
            }
        }
        let best = (0..6).min_by(|&a, &b| fx[a].total_cmp(&fx[b])).unwrap_or(0);
        x0 = sx[best];
    }
    to_curve(&x0)
}
