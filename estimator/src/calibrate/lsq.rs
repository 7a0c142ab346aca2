//! The weighted linear least squares with identifiability checks.
//!
//! Model: each row's residual is affine in the factors,
//! `r(theta) = r0 + a . (theta - theta0)`, and should vanish. Rows fall in
//! groups (airborne force x, z, moment y; free roll; standing x, z), each
//! with its own residual variance `s_g^2`, estimated from the first pass's
//! residuals, and a correlation inflation `(1 + rho) / (1 - rho)` from the
//! residuals' lag-1 autocorrelation `rho` (the window smooths neighbouring
//! frames together and model errors are slow, so frames are not independent
//! samples: without it the sigmas would be too small by about the root of
//! the window). Weights `1 / (s_g^2 infl_g)`; covariance the inverse normal
//! matrix, plus the free roll's rolling-resistance error propagated through
//! the same solve.
//!
//! Refusals, in this order, one factor at a time, refitting after each:
//! 1. a factor whose term is zero in every row (nothing to fit);
//! 2. condition number of the column-scaled normal matrix above
//!    [`CalibrationLimits::max_condition_number`]: the factor with the
//!    lowest priority ([`FactorKind::ALL`] order) among those with at least
//!    half the largest share of the weakest eigenvector is refused as "not
//!    separable" from the strongest other one;
//! 3. a sigma above the factor's limit (the data does not determine it);
//! 4. a value outside the bounds: fixed at the bound, reported, the others refitted.

use super::factors::{FactorKind, FactorSet};
use super::segments::{Segment, SegmentKind};
use nalgebra::{DMatrix, DVector};
use serde::Serialize;

pub const NF: usize = FactorKind::ALL.len();
const NG: usize = super::GROUPS.len();

/// Reason given for a factor whose term never appears.
pub const ZERO_TERM: &str =
    "its term is zero in every calibration frame (e.g. spoilers stowed, no reverse thrust, no thrust recorded)";

/// Thresholds and bounds (state them in reports).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CalibrationLimits {
    /// Largest condition number of the column-scaled normal matrix (100:
    /// two factors whose columns correlate above 0.98 are not separated).
    pub max_condition_number: f64,
    /// Largest sigma of a scale factor for it to be used (0.1).
    pub max_scale_sigma: f64,
    /// Largest sigma of an accelerometer bias (m/s^2; 0.01 g).
    pub max_bias_sigma_mps2: f64,
    /// Largest sigma of the pitch trim (0.02 in Cm).
    pub max_trim_sigma: f64,
    /// Bounds of the scale factors ([0.5, 2]).
    pub scale_bounds: [f64; 2],
    /// Bound of the biases (+-0.05 g).
    pub bias_bound_mps2: f64,
    /// Bound of the pitch trim (+-0.1 in Cm).
    pub trim_bound: f64,
}

impl Default for CalibrationLimits {
    fn default() -> Self {
        Self {
            max_condition_number: 100.0,
            max_scale_sigma: 0.1,
            max_bias_sigma_mps2: 0.01 * crate::G0_MPS2,
            max_trim_sigma: 0.02,
            scale_bounds: [0.5, 2.0],
            bias_bound_mps2: 0.05 * crate::G0_MPS2,
            trim_bound: 0.1,
        }
    }
}

impl CalibrationLimits {
    fn sigma_limit(&self, k: FactorKind) -> f64 {
        match k {
            FactorKind::AccelBiasX | FactorKind::AccelBiasZ => self.max_bias_sigma_mps2,
            FactorKind::PitchTrim => self.max_trim_sigma,
            _ => self.max_scale_sigma,
        }
    }
    pub fn bounds(&self, k: FactorKind) -> [f64; 2] {
        match k {
            FactorKind::AccelBiasX | FactorKind::AccelBiasZ => [-self.bias_bound_mps2, self.bias_bound_mps2],
            FactorKind::PitchTrim => [-self.trim_bound, self.trim_bound],
            _ => self.scale_bounds,
        }
    }
}

/// One equation: residual `r0` at the a priori factors, its derivative `a`
/// per factor, and its derivative `rr_sens` per sigma of rolling resistance.
#[derive(Clone, Debug)]
pub struct Row {
    pub group: usize,
    pub kind: SegmentKind,
    pub frame: usize,
    pub r0: f64,
    pub a: [f64; NF],
    pub rr_sens: f64,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FactorStatus {
    Identified,
    /// Fitted outside its bounds: fixed at the bound.
    AtBound,
    /// Not identifiable from these segments: the a priori value is kept.
    Refused,
}

/// One factor's outcome.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FactorResult {
    pub kind: FactorKind,
    pub name: &'static str,
    /// The value applied (the a priori one when refused).
    pub value: f64,
    /// One sigma, when it was identified (none when refused or at a bound:
    /// a bounded factor is fixed, its sigma is not known from the data).
    pub sigma: Option<f64>,
    pub a_priori: f64,
    pub bounds: [f64; 2],
    pub status: FactorStatus,
    /// Why it was refused or bounded.
    pub reason: Option<String>,
    /// Segment kinds that carry at least 5 % of its information.
    pub segments: Vec<SegmentKind>,
    /// Frames in those segments.
    pub frames: usize,
}

impl FactorResult {
    pub(crate) fn refuse(&mut self, reason: String) {
        self.status = FactorStatus::Refused;
        self.value = self.a_priori;
        self.sigma = None;
        self.reason = Some(reason);
    }
}

pub struct Fit {
    pub factors: Vec<FactorResult>,
    pub set: FactorSet,
    pub condition_number: f64,
    pub group_rms: [f64; NG],
    pub notes: Vec<String>,
}

enum State {
    Free,
    Refused(String),
    Bound(f64, String),
}

struct Solved {
    active: Vec<usize>,
    delta: Vec<f64>,
    sigma: Vec<f64>,
    cond: f64,
    weakest: Vec<f64>,
}

/// Solve over the free factors; `fixed` offsets are already in `r0s`.
fn solve(rows: &[Row], r0s: &[f64], w: &[f64; NG], active: &[usize]) -> Option<Solved> {
    let n = active.len();
    if n == 0 {
        return None;
    }
    let mut nm = DMatrix::<f64>::zeros(n, n);
    let mut b = DVector::<f64>::zeros(n);
    let mut brr = DVector::<f64>::zeros(n);
    for (row, r0) in rows.iter().zip(r0s) {
        let wg = w[row.group];
        for (p, &i) in active.iter().enumerate() {
            let ai = row.a[i];
            if ai == 0.0 {
                continue;
            }
            b[p] -= wg * ai * r0;
            brr[p] += wg * ai * row.rr_sens;
            for (q, &j) in active.iter().enumerate() {
                nm[(p, q)] += wg * ai * row.a[j];
            }
        }
    }
    let d: Vec<f64> = (0..n).map(|p| 1.0 / nm[(p, p)].sqrt()).collect();
    let mut s = nm.clone();
    for p in 0..n {
        for q in 0..n {
            s[(p, q)] *= d[p] * d[q];
        }
    }
    let eig = s.symmetric_eigen();
    let (mut imin, mut lmin, mut lmax) = (0, f64::INFINITY, 0.0f64);
    for (i, l) in eig.eigenvalues.iter().enumerate() {
        if *l < lmin {
            lmin = *l;
            imin = i;
        }
        lmax = lmax.max(*l);
    }
    let cond = if lmin > 0.0 { lmax / lmin } else { f64::INFINITY };
    let weakest: Vec<f64> = eig.eigenvectors.column(imin).iter().copied().collect();
    let inv = nm.clone().try_inverse();
    let (delta, sigma) = match inv {
        Some(inv) if cond.is_finite() => {
            let delta = &inv * &b;
            let drr = &inv * &brr;
            let sigma = (0..n)
                .map(|p| (inv[(p, p)] + drr[p] * drr[p]).max(0.0).sqrt())
                .collect();
            (delta.iter().copied().collect(), sigma)
        }
        _ => (vec![0.0; n], vec![f64::INFINITY; n]),
    };
    Some(Solved {
        active: active.to_vec(),
        delta,
        sigma,
        cond,
        weakest,
    })
}

/// Per-group RMS residual and correlation inflation at the given factors.
fn group_stats(rows: &[Row], r0s: &[f64], active: &[usize], delta: &[f64]) -> ([f64; NG], [f64; NG]) {
    let res: Vec<f64> = rows
        .iter()
        .zip(r0s)
        .map(|(row, r0)| r0 + active.iter().zip(delta).map(|(&i, d)| row.a[i] * d).sum::<f64>())
        .collect();
    let mut rms = [f64::NAN; NG];
    let mut infl = [1.0; NG];
    for g in 0..NG {
        let idx: Vec<usize> = (0..rows.len()).filter(|&i| rows[i].group == g).collect();
        if idx.is_empty() {
            continue;
        }
        let ss: f64 = idx.iter().map(|&i| res[i] * res[i]).sum();
        rms[g] = (ss / idx.len() as f64).sqrt();
        let (mut num, mut den) = (0.0, 0.0);
        for w in idx.windows(2) {
            let (i, j) = (w[0], w[1]);
            if rows[j].frame == rows[i].frame + 1 {
                num += res[i] * res[j];
                den += 0.5 * (res[i] * res[i] + res[j] * res[j]);
            }
        }
        let rho = if den > 0.0 {
            (num / den).clamp(0.0, 0.99)
        } else {
            0.0
        };
        infl[g] = (1.0 + rho) / (1.0 - rho);
    }
    (rms, infl)
}

pub fn fit(
    rows: &[Row],
    segments: &[Segment],
    weight_n: f64,
    chord_m: f64,
    limits: &CalibrationLimits,
) -> Fit {
    let mut state: Vec<State> = (0..NF).map(|_| State::Free).collect();
    for (j, st) in state.iter_mut().enumerate() {
        if rows.iter().all(|r| r.a[j].abs() < 1e-9 * weight_n) {
            *st = State::Refused(if rows.is_empty() {
                "no calibration segment (airborne, free roll or standing) in the recording".into()
            } else {
                ZERO_TERM.into()
            });
        }
    }
    // First pass: a priori scatter (1 % of the weight; 1 % of the weight
    // times a chord for the moment), then the residuals' own.
    let mut sg = [0.01 * weight_n; NG];
    sg[2] *= chord_m;
    let mut infl = [1.0; NG];
    let mut last: Option<Solved> = None;
    let mut notes = Vec::new();
    let mut rms = [f64::NAN; NG];
    for pass in 0..2 {
        if pass == 1 {
            // Free everything that a condition or sigma refusal took out in
            // the first pass: the weights have changed.
            for st in state.iter_mut() {
                if let State::Refused(r) = st {
                    if r != ZERO_TERM && !r.starts_with("no calibration") {
                        *st = State::Free;
                    }
                }
                if matches!(st, State::Bound(..)) {
                    *st = State::Free;
                }
            }
        }
        let w: [f64; NG] = std::array::from_fn(|g| 1.0 / (sg[g] * sg[g] * infl[g]));
        loop {
            let mut r0s: Vec<f64> = rows.iter().map(|r| r.r0).collect();
            for (j, st) in state.iter().enumerate() {
                if let State::Bound(v, _) = st {
                    let k = FactorKind::ALL[j];
                    for (r0, row) in r0s.iter_mut().zip(rows) {
                        *r0 += row.a[j] * (v - k.identity());
                    }
                }
            }
            let active: Vec<usize> = (0..NF).filter(|&j| matches!(state[j], State::Free)).collect();
            let Some(s) = solve(rows, &r0s, &w, &active) else {
                last = None;
                break;
            };
            let name = |p: usize| FactorKind::ALL[s.active[p]].name();
            if s.cond > limits.max_condition_number {
                // The factors that make up the weakest direction (at least
                // half the largest share); refuse the one of lowest priority
                // (latest in FactorKind::ALL), name the strongest other.
                let vmax = s.weakest.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                let involved: Vec<usize> = (0..s.active.len())
                    .filter(|p| s.weakest[*p].abs() >= 0.5 * vmax)
                    .collect();
                let refuse = *involved
                    .iter()
                    .max_by_key(|p| s.active[**p])
                    .expect("one at least");
                let partner = (0..s.active.len())
                    .filter(|p| *p != refuse)
                    .max_by(|a, b| s.weakest[*a].abs().total_cmp(&s.weakest[*b].abs()))
                    .map_or("the rest", name);
                state[s.active[refuse]] = State::Refused(format!(
                    "not separable from {partner} in these segments: condition number {:.0} above {:.0}",
                    s.cond, limits.max_condition_number
                ));
                continue;
            }
            let worst = (0..s.active.len())
                .map(|p| (p, s.sigma[p] / limits.sigma_limit(FactorKind::ALL[s.active[p]])))
                .max_by(|a, b| a.1.total_cmp(&b.1));
            if let Some((p, ratio)) = worst {
                if ratio > 1.0 {
                    let k = FactorKind::ALL[s.active[p]];
                    state[s.active[p]] = State::Refused(format!(
                        "sigma {:.3e} above the limit {:.3e}: these segments do not determine it",
                        s.sigma[p],
                        limits.sigma_limit(k)
                    ));
                    continue;
                }
            }
            let out = (0..s.active.len())
                .filter_map(|p| {
                    let k = FactorKind::ALL[s.active[p]];
                    let v = k.identity() + s.delta[p];
                    let [lo, hi] = limits.bounds(k);
                    let excess = (lo - v).max(v - hi);
                    (excess > 0.0).then_some((p, v.clamp(lo, hi), v, excess / (hi - lo)))
                })
                .max_by(|a, b| a.3.total_cmp(&b.3));
            if let Some((p, b, v, _)) = out {
                state[s.active[p]] =
                    State::Bound(b, format!("fitted {v:.4} outside the bounds: fixed at {b}"));
                continue;
            }
            let (r, i) = group_stats(rows, &r0s, &s.active, &s.delta);
            rms = r;
            if pass == 0 {
                for g in 0..NG {
                    if r[g].is_finite() && r[g] > 0.0 {
                        // Floor: a thousandth of the first guess, so a
                        // perfect synthetic fit does not divide by zero.
                        sg[g] = r[g].max(1e-3 * sg[g]);
                    }
                }
                infl = i;
            }
            last = Some(s);
            break;
        }
    }
    if rows.is_empty() {
        notes.push("no segment where the tyre forces are known: nothing calibrated".into());
    }
    // Information share per segment kind, for the attribution.
    let w: [f64; NG] = std::array::from_fn(|g| 1.0 / (sg[g] * sg[g] * infl[g]));
    let kinds = [
        SegmentKind::Airborne,
        SegmentKind::FreeRoll,
        SegmentKind::Standing,
    ];
    let mut set = FactorSet::default();
    let mut factors = Vec::new();
    for (j, k) in FactorKind::ALL.iter().enumerate() {
        let info: Vec<f64> = kinds
            .iter()
            .map(|kind| {
                rows.iter()
                    .filter(|r| r.kind == *kind)
                    .map(|r| w[r.group] * r.a[j] * r.a[j])
                    .sum()
            })
            .collect();
        let total: f64 = info.iter().sum();
        let segs: Vec<SegmentKind> = kinds
            .iter()
            .zip(&info)
            .filter(|(_, i)| total > 0.0 && **i > 0.05 * total)
            .map(|(k, _)| *k)
            .collect();
        let frames = segments
            .iter()
            .filter(|s| segs.contains(&s.kind))
            .map(Segment::frames)
            .sum();
        let fitted = last.as_ref().and_then(|s| {
            s.active
                .iter()
                .position(|&a| a == j)
                .map(|p| (k.identity() + s.delta[p], s.sigma[p]))
        });
        let mut r = FactorResult {
            kind: *k,
            name: k.name(),
            value: k.identity(),
            sigma: None,
            a_priori: k.identity(),
            bounds: limits.bounds(*k),
            status: FactorStatus::Refused,
            reason: None,
            segments: segs,
            frames,
        };
        match (&state[j], fitted) {
            (State::Free, Some((v, s))) => {
                r.value = v;
                r.sigma = Some(s);
                r.status = FactorStatus::Identified;
            }
            (State::Bound(v, why), _) => {
                r.value = *v;
                r.status = FactorStatus::AtBound;
                r.reason = Some(why.clone());
            }
            (State::Refused(why), _) => r.refuse(why.clone()),
            (State::Free, None) => r.refuse("no solution".into()),
        }
        set.set(*k, r.value);
        factors.push(r);
    }
    Fit {
        factors,
        set,
        condition_number: last.as_ref().map_or(f64::NAN, |s| s.cond),
        group_rms: rms,
        notes,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(group: usize, frame: usize, a: [f64; NF], truth: &[f64; NF], noise: f64) -> Row {
        // r(theta) = r0 + a . (theta - theta0) vanishes at `truth`.
        let r0 = -(0..NF)
            .map(|j| a[j] * (truth[j] - FactorKind::ALL[j].identity()))
            .sum::<f64>()
            + noise;
        Row {
            group,
            kind: SegmentKind::Airborne,
            frame,
            r0,
            a,
            rr_sens: 0.0,
        }
    }

    fn truth() -> [f64; NF] {
        let mut t: [f64; NF] = std::array::from_fn(|j| FactorKind::ALL[j].identity());
        t[0] = 1.1; // lift
        t[1] = 0.9; // drag
        t
    }

    #[test]
    fn separable_factors_are_recovered_with_a_sigma_that_covers_the_error() {
        let t = truth();
        let mut rows = Vec::new();
        for k in 0..400 {
            let x = k as f64 / 400.0;
            let mut a = [0.0; NF];
            a[0] = 1000.0 * (1.0 + x);
            a[1] = 800.0 * (1.0 + 3.0 * x * x);
            // Deterministic, zero-mean "noise" of 20 N.
            let noise = 20.0 * (k as f64 * 2.39996).sin();
            rows.push(row(0, k, a, &t, noise));
        }
        let f = fit(&rows, &[], 60_000.0, 2.0, &CalibrationLimits::default());
        for j in [0, 1] {
            let r = &f.factors[j];
            assert_eq!(r.status, FactorStatus::Identified, "{}", r.name);
            let s = r.sigma.unwrap();
            assert!(
                (r.value - t[j]).abs() < 3.0 * s && s < 0.05,
                "{} {} +- {s}",
                r.name,
                r.value
            );
        }
        // Factors with no term are refused as such.
        assert_eq!(f.factors[3].reason.as_deref(), Some(ZERO_TERM));
    }

    #[test]
    fn collinear_factors_are_refused_by_priority_and_bounds_are_reported() {
        let t = truth();
        let mut rows = Vec::new();
        for k in 0..400 {
            let mut a = [0.0; NF];
            a[1] = 800.0 + (k % 7) as f64;
            a[3] = -(800.0 + (k % 7) as f64) * 0.999; // thrust: nearly opposite to drag
            rows.push(row(0, k, a, &t, 0.0));
        }
        let f = fit(&rows, &[], 60_000.0, 2.0, &CalibrationLimits::default());
        assert_eq!(f.factors[3].status, FactorStatus::Refused);
        assert!(f.factors[3]
            .reason
            .as_deref()
            .unwrap()
            .contains("not separable from drag_scale"));
        // A drag 3x the file's is outside [0.5, 2]: fixed at 2 and reported.
        let mut t3 = t;
        t3[1] = 3.0;
        let rows: Vec<Row> = (0..100)
            .map(|k| {
                let mut a = [0.0; NF];
                a[1] = 800.0 + k as f64;
                row(0, k, a, &t3, 0.0)
            })
            .collect();
        let f = fit(&rows, &[], 60_000.0, 2.0, &CalibrationLimits::default());
        assert_eq!(f.factors[1].status, FactorStatus::AtBound);
        assert_eq!(f.factors[1].value, 2.0);
    }
}
