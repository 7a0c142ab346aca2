//! The prior-weighted (MAP) linear least squares.
//!
//! Model: each row's residual is affine in the factors,
//! `r(theta) = r0 + a . (theta - theta0)`, and should vanish. Rows fall in
//! groups (airborne force x, z, moment y; free roll; standing x, z), each
//! with its own residual variance `s_g^2`, estimated from the residuals of
//! a fit with ten times wider priors (the data's scatter, not the prior's
//! pull), and a correlation inflation `(1 + rho) / (1 - rho)` from the
//! residuals' lag-1 autocorrelation `rho` (the window smooths neighbouring
//! frames together and model errors are slow, so frames are not independent
//! samples), at most the frames per contiguous run. Weights
//! `1 / (s_g^2 infl_g)`.
//!
//! Parameters ([`NP`]): the ground roll's factors ([`FactorKind::ALL`]),
//! then the approach configuration's own ([`AIRBORNE_KINDS`]); the
//! rolling-resistance error of the free roll's reference is a nuisance
//! estimated alongside (prior one sigma).
//!
//! Each factor has a Gaussian prior about its a priori value with the
//! aircraft file's declared sigma; the normal matrix gets `1 / sigma^2` on
//! its diagonal, so a direction the data do not see stays at the prior.
//! One factor at a time, refitting after each:
//! 1. a factor whose term is zero in every row: prior kept (nothing to fit);
//! 2. a factor whose posterior sigma (data and prior alone) is above
//!    [`CalibrationLimits::max_posterior_prior_ratio`] of its prior's:
//!    "not identified by this flight: prior kept", with the reason (too
//!    little information of its own, or the factor it cannot be told from);
//! 3. a value outside the bounds: fixed at the bound, reported, the others
//!    refitted.
//!
//! Covariance: the posterior of the free factors (with the rolling-resistance
//! nuisance marginalised) plus the fixed factors' prior variance propagated
//! through the cross terms; the full matrix is returned.

use super::factors::{FactorKind, FactorSet};
use super::segments::{Segment, SegmentKind};
use nalgebra::{DMatrix, DVector};
use serde::Serialize;

/// The factors applied to the ground roll ([`FactorKind::ALL`]).
pub const NF: usize = FactorKind::ALL.len();
/// The approach configuration's own factors (flap, approach alpha, out of
/// ground effect), fitted on the airborne rows only and reported; not
/// applied to the ground roll (docs/estimator.md, "Self-calibration").
/// The thrust too: at approach power, where on a stabilised approach only
/// `drag - thrust` is seen (and the thrust's pitching moment is collinear
/// with the trim); the ground roll's idle thrust is the free roll's.
pub const AIRBORNE_KINDS: [FactorKind; 4] = [
    FactorKind::LiftScale,
    FactorKind::DragScale,
    FactorKind::ThrustScale,
    FactorKind::PitchTrim,
];
/// Report names of [`AIRBORNE_KINDS`].
pub const AIRBORNE_NAMES: [&str; 4] = [
    "airborne_lift_scale",
    "airborne_drag_scale",
    "airborne_thrust_scale",
    "airborne_pitch_trim_cm",
];
/// All parameters of the fit: the [`NF`] ground-roll factors, then the
/// airborne configuration's.
pub const NP: usize = NF + AIRBORNE_KINDS.len();
const NG: usize = super::GROUPS.len();

/// The factor kind of parameter `j` (its identity, step and bounds).
pub fn param_kind(j: usize) -> FactorKind {
    if j < NF {
        FactorKind::ALL[j]
    } else {
        AIRBORNE_KINDS[j - NF]
    }
}

/// The report name of parameter `j`.
pub fn param_name(j: usize) -> &'static str {
    if j < NF {
        FactorKind::ALL[j].name()
    } else {
        AIRBORNE_NAMES[j - NF]
    }
}

/// Parameter index of an airborne-configuration factor.
pub fn airborne_index(k: FactorKind) -> Option<usize> {
    AIRBORNE_KINDS.iter().position(|a| *a == k).map(|p| NF + p)
}

/// Reason given for a factor whose term never appears.
pub const ZERO_TERM: &str =
    "its term is zero in every calibration frame (e.g. spoilers stowed, no reverse thrust, no thrust recorded)";

/// Thresholds and bounds (state them in reports).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CalibrationLimits {
    /// A factor whose posterior sigma is above this fraction of its prior
    /// sigma is "not identified by this flight": the data have added less
    /// than a fifth to what the aircraft file already said, so its a priori
    /// value is kept (0.8).
    pub max_posterior_prior_ratio: f64,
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
            max_posterior_prior_ratio: 0.8,
            scale_bounds: [0.5, 2.0],
            bias_bound_mps2: 0.05 * crate::G0_MPS2,
            trim_bound: 0.1,
        }
    }
}

impl CalibrationLimits {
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
    /// Per parameter ([`NP`]: the ground-roll factors, then the airborne ones).
    pub a: [f64; NP],
    pub rr_sens: f64,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FactorStatus {
    /// The posterior is markedly narrower than the prior: the flight
    /// determines the factor.
    Identified,
    /// Fitted outside its bounds: fixed at the bound.
    AtBound,
    /// Not identified by this flight: the a priori value is kept (its prior
    /// sigma still enters the mu uncertainty).
    PriorKept,
}

/// One factor's outcome.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FactorResult {
    pub kind: FactorKind,
    pub name: &'static str,
    /// The value applied (the a priori one when the prior is kept).
    pub value: f64,
    /// One posterior sigma (the prior sigma when the prior is kept or the
    /// factor is at a bound: the data do not say more about it).
    pub sigma: Option<f64>,
    pub a_priori: f64,
    /// One sigma of the prior (the aircraft file's declared uncertainty).
    pub prior_sigma: f64,
    pub bounds: [f64; 2],
    pub status: FactorStatus,
    /// Why the prior was kept or the factor bounded.
    pub reason: Option<String>,
    /// Segment kinds that carry at least 5 % of its information.
    pub segments: Vec<SegmentKind>,
    /// Frames in those segments.
    pub frames: usize,
}

impl FactorResult {
    pub(crate) fn keep_prior(&mut self, reason: String) {
        self.status = FactorStatus::PriorKept;
        self.value = self.a_priori;
        self.sigma = Some(self.prior_sigma);
        self.reason = Some(reason);
    }
}

pub struct Fit {
    /// Every parameter ([`NP`]), ground-roll factors first.
    pub factors: Vec<FactorResult>,
    /// The ground-roll factors' values.
    pub set: FactorSet,
    /// The airborne configuration's values (lift, drag, trim; the rest as in `set`).
    pub airborne_set: FactorSet,
    /// Full posterior covariance of all parameters ([`NP`]),
    /// fixed ones (prior kept, at a bound) with their prior variance and its
    /// effect on the free ones.
    pub covariance: [[f64; NP]; NP],
    /// Condition number of the column-scaled data-only normal matrix of the
    /// identified factors (1 is perfectly separated).
    pub condition_number: f64,
    pub group_rms: [f64; NG],
    /// The free roll's rolling-resistance error, estimated with the factors:
    /// value and posterior sigma in prior sigmas (None without free roll).
    pub rolling_resistance: Option<(f64, f64)>,
    pub notes: Vec<String>,
}

#[derive(Clone)]
enum State {
    Free,
    Prior(String),
    Bound(f64, String),
}

struct Solved {
    active: Vec<usize>,
    delta: Vec<f64>,
    /// The rolling-resistance nuisance's estimate and posterior sigma (in
    /// its prior sigmas).
    rr_delta: f64,
    rr_sigma: f64,
    /// Posterior sigma of each free factor from data and prior alone, with
    /// the rolling-resistance nuisance estimated alongside (not the fixed
    /// factors' propagated prior): the measure of how much this flight
    /// narrowed the prior.
    own_sigma: Vec<f64>,
    /// Posterior covariance over all NP factors.
    cov: DMatrix<f64>,
}

/// Index of the rolling-resistance nuisance in the extended normal matrix.
const RR: usize = NP;

/// Data-only normal matrix over all factors and the rolling-resistance
/// nuisance (index [`RR`], its column `rr_sens`: per sigma of the file's
/// rolling resistance), and the right-hand side.
fn normal(rows: &[Row], r0s: &[f64], w: &[f64; NG]) -> (DMatrix<f64>, DVector<f64>) {
    let mut nm = DMatrix::<f64>::zeros(NP + 1, NP + 1);
    let mut b = DVector::<f64>::zeros(NP + 1);
    for (row, r0) in rows.iter().zip(r0s) {
        let wg = w[row.group];
        let col = |i: usize| if i == RR { row.rr_sens } else { row.a[i] };
        for i in 0..=NP {
            let ai = col(i);
            if ai == 0.0 {
                continue;
            }
            b[i] -= wg * ai * r0;
            for j in 0..=NP {
                nm[(i, j)] += wg * ai * col(j);
            }
        }
    }
    (nm, b)
}

/// Condition number of the column-scaled matrix over `idx`.
fn condition(nm: &DMatrix<f64>, idx: &[usize]) -> f64 {
    let n = idx.len();
    if n == 0 {
        return f64::NAN;
    }
    let s = DMatrix::<f64>::from_fn(n, n, |p, q| {
        let (i, j) = (idx[p], idx[q]);
        nm[(i, j)] / (nm[(i, i)] * nm[(j, j)]).sqrt()
    });
    let e = s.symmetric_eigen().eigenvalues;
    let lmin = e.iter().fold(f64::INFINITY, |m, l| m.min(*l));
    let lmax = e.iter().fold(0.0f64, |m, l| m.max(*l));
    if lmin > 0.0 {
        lmax / lmin
    } else {
        f64::INFINITY
    }
}

/// MAP solve over the free factors with Gaussian priors `prior` (one sigma
/// each, about the a priori value); fixed offsets are already in `r0s`.
/// The free roll's reference, the file's rolling resistance, is uncertain:
/// its error is a nuisance parameter (prior one sigma) estimated with the
/// factors, so a free-roll residual the rolling resistance explains as well
/// as the drag is not all taken for drag. The fixed factors' prior variance
/// is propagated into the free ones through the cross terms.
fn solve(rows: &[Row], r0s: &[f64], w: &[f64; NG], active: &[usize], prior: &[f64; NP]) -> Solved {
    let (nm, b) = normal(rows, r0s, w);
    let n = active.len();
    let fixed: Vec<usize> = (0..NP).filter(|j| !active.contains(j)).collect();
    let mut cov = DMatrix::<f64>::zeros(NP, NP);
    for &x in &fixed {
        cov[(x, x)] = prior[x] * prior[x];
    }
    if n == 0 {
        return Solved {
            active: vec![],
            delta: vec![],
            rr_delta: 0.0,
            rr_sigma: 1.0,
            own_sigma: vec![],
            cov,
        };
    }
    // The free factors and the nuisance (prior one sigma: its unit).
    let ext: Vec<usize> = active.iter().copied().chain([RR]).collect();
    let pe = |i: usize| if i == RR { 1.0 } else { prior[i] };
    let ne = ext.len();
    let a = DMatrix::<f64>::from_fn(ne, ne, |p, q| {
        nm[(ext[p], ext[q])]
            + if p == q {
                1.0 / (pe(ext[p]) * pe(ext[p]))
            } else {
                0.0
            }
    });
    // The prior makes A positive definite; Cholesky cannot fail unless a
    // prior sigma is zero or not finite (checked by the caller).
    let inv = a
        .cholesky()
        .map(|c| c.inverse())
        .unwrap_or_else(|| DMatrix::zeros(ne, ne));
    let bf = DVector::<f64>::from_fn(ne, |p, _| b[ext[p]]);
    let delta = &inv * bf;
    // G = A^-1 N_fx: d delta_f / d theta_x = -G.
    let nfx = DMatrix::<f64>::from_fn(ne, fixed.len(), |p, q| nm[(ext[p], fixed[q])]);
    let g = &inv * nfx;
    let px = DMatrix::<f64>::from_diagonal(&DVector::from_iterator(
        fixed.len(),
        fixed.iter().map(|&x| prior[x] * prior[x]),
    ));
    let cff = &inv + &g * &px * g.transpose();
    let cfx = -(&g * &px);
    for p in 0..n {
        for q in 0..n {
            cov[(active[p], active[q])] = cff[(p, q)];
        }
        for (q, &x) in fixed.iter().enumerate() {
            cov[(active[p], x)] = cfx[(p, q)];
            cov[(x, active[p])] = cfx[(p, q)];
        }
    }
    Solved {
        active: active.to_vec(),
        delta: delta.iter().take(n).copied().collect(),
        rr_delta: delta[n],
        rr_sigma: inv[(n, n)].max(0.0).sqrt(),
        own_sigma: (0..n).map(|p| inv[(p, p)].max(0.0).sqrt()).collect(),
        cov,
    }
}

/// Why the data do not determine factor `j` given the others in `active`
/// (which contains `j`): too little information of its own, or a column
/// nearly parallel to another one's.
fn not_identified_reason(nm: &DMatrix<f64>, active: &[usize], j: usize, prior: f64, ratio: f64) -> String {
    let own = 1.0 / nm[(j, j)].sqrt();
    let head = format!(
        "not identified by this flight: prior kept (posterior sigma {:.2} of the prior {:.3e})",
        ratio, prior
    );
    if !own.is_finite() || own > prior {
        return format!("{head}: the data alone determine it to {own:.3e} only, no better than the prior");
    }
    let partner = active
        .iter()
        .filter(|&&i| i != j)
        .map(|&i| (i, nm[(i, j)] / (nm[(i, i)] * nm[(j, j)]).sqrt()))
        .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()));
    match partner {
        Some((i, r)) => format!(
            "{head}: cannot be told from {} (column correlation {r:.3}; condition number {:.0} of the factors still free)",
            param_name(i),
            condition(nm, active)
        ),
        None => format!("{head}: the data alone determine it to {own:.3e}"),
    }
}

/// Per-group RMS residual and correlation inflation at the given factors.
fn group_stats(rows: &[Row], r0s: &[f64], s: &Solved) -> ([f64; NG], [f64; NG]) {
    let res: Vec<f64> = rows
        .iter()
        .zip(r0s)
        .map(|(row, r0)| {
            r0 + row.rr_sens * s.rr_delta
                + s.active
                    .iter()
                    .zip(&s.delta)
                    .map(|(&i, d)| row.a[i] * d)
                    .sum::<f64>()
        })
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
        let (mut num, mut den, mut runs) = (0.0, 0.0, 1usize);
        for w in idx.windows(2) {
            let (i, j) = (w[0], w[1]);
            if rows[j].frame == rows[i].frame + 1 {
                num += res[i] * res[j];
                den += 0.5 * (res[i] * res[i] + res[j] * res[j]);
            } else {
                runs += 1;
            }
        }
        let rho = if den > 0.0 {
            (num / den).clamp(0.0, 0.99)
        } else {
            0.0
        };
        // At most the frames per contiguous run: a correlation time longer
        // than the run (a slow model error) still leaves each run one
        // sample of its mean, which the AR(1) formula would count as less.
        infl[g] = ((1.0 + rho) / (1.0 - rho)).min((idx.len() as f64 / runs as f64).max(1.0));
    }
    (rms, infl)
}

/// Passes of the fit: the first with a priori scatter, the next ones with
/// the residuals' own (the residuals of a shrunk fit include the prior's
/// pull, so one re-weighting is not enough when the data are precise).
const PASSES: usize = 4;

/// Widening of the priors in the fit the residual scatter is taken about.
const WIDE_PRIOR: f64 = 10.0;

/// The prior-weighted (MAP) least squares. `prior_sigma`: one sigma per
/// factor from the aircraft file's declared uncertainty (positive, finite).
pub fn fit(
    rows: &[Row],
    segments: &[Segment],
    weight_n: f64,
    chord_m: f64,
    limits: &CalibrationLimits,
    prior_sigma: &[f64; NP],
) -> Fit {
    let mut state: Vec<State> = (0..NP).map(|_| State::Free).collect();
    for (j, st) in state.iter_mut().enumerate() {
        if rows.iter().all(|r| r.a[j].abs() < 1e-9 * weight_n) {
            *st = State::Prior(if rows.is_empty() {
                "no calibration segment (airborne, free roll or standing) in the recording".into()
            } else {
                ZERO_TERM.into()
            });
        }
    }
    let structural = state.clone();
    // First pass: a priori scatter (1 % of the weight; 1 % of the weight
    // times a chord for the moment), then the residuals' own.
    let mut sg = [0.01 * weight_n; NG];
    sg[2] *= chord_m;
    let sg0 = sg;
    let mut infl = [1.0; NG];
    let mut last: Option<Solved> = None;
    let mut notes = Vec::new();
    let mut rms = [f64::NAN; NG];
    let mut w = [0.0; NG];
    for pass in 0..PASSES {
        if pass > 0 {
            // The weights have changed: start again from the structural state.
            state = structural.clone();
        }
        w = std::array::from_fn(|g| 1.0 / (sg[g] * sg[g] * infl[g]));
        let mut pass_stats = None;
        loop {
            let mut r0s: Vec<f64> = rows.iter().map(|r| r.r0).collect();
            for (j, st) in state.iter().enumerate() {
                if let State::Bound(v, _) = st {
                    let k = param_kind(j);
                    for (r0, row) in r0s.iter_mut().zip(rows) {
                        *r0 += row.a[j] * (v - k.identity());
                    }
                }
            }
            let active: Vec<usize> = (0..NP).filter(|&j| matches!(state[j], State::Free)).collect();
            let s = solve(rows, &r0s, &w, &active, prior_sigma);
            // Prior kept: the factor whose posterior is least narrowed, one
            // at a time (keeping one changes the others' posteriors).
            let worst = (0..s.active.len())
                .map(|p| (p, s.own_sigma[p] / prior_sigma[s.active[p]]))
                .max_by(|a, b| a.1.total_cmp(&b.1));
            if let Some((p, ratio)) = worst {
                if ratio > limits.max_posterior_prior_ratio {
                    let j = s.active[p];
                    let (nm, _) = normal(rows, &r0s, &w);
                    state[j] = State::Prior(not_identified_reason(&nm, &s.active, j, prior_sigma[j], ratio));
                    continue;
                }
            }
            // The scatter for the next pass's weights comes from the first
            // unbounded solution: a factor fixed at a bound leaves its model
            // error in the residuals, which would drown the rest.
            if pass_stats.is_none() {
                // The scatter is the data's, not the prior's: taken about
                // a fit whose priors are ten times wider, so an error the
                // model can explain (a drag error on a short free roll)
                // is not counted as noise, which would lower the group's
                // weight and keep the error unexplained.
                let wide: [f64; NP] = std::array::from_fn(|j| WIDE_PRIOR * prior_sigma[j]);
                let sw = solve(rows, &r0s, &w, &s.active, &wide);
                pass_stats = Some(group_stats(rows, &r0s, &sw));
            }
            let out = (0..s.active.len())
                .filter_map(|p| {
                    let k = param_kind(s.active[p]);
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
            rms = group_stats(rows, &r0s, &s).0;
            let (r, i) = pass_stats.unwrap_or((rms, infl));
            if pass + 1 < PASSES {
                for g in 0..NG {
                    if r[g].is_finite() && r[g] > 0.0 {
                        // Floor: a thousandth of the first guess (not of
                        // the last pass's, which would shrink each pass),
                        // so a perfect synthetic fit does not divide by zero.
                        sg[g] = r[g].max(1e-3 * sg0[g]);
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
    let rolling_resistance = last
        .as_ref()
        .filter(|_| rows.iter().any(|r| r.rr_sens != 0.0))
        .map(|s| (s.rr_delta, s.rr_sigma));
    let kinds = [
        SegmentKind::Airborne,
        SegmentKind::FreeRoll,
        SegmentKind::Standing,
    ];
    let mut set = FactorSet::default();
    let mut factors = Vec::new();
    let mut covariance = [[0.0; NP]; NP];
    if let Some(s) = &last {
        for (i, row) in covariance.iter_mut().enumerate() {
            for (j, c) in row.iter_mut().enumerate() {
                *c = s.cov[(i, j)];
            }
        }
    } else {
        for (j, row) in covariance.iter_mut().enumerate() {
            row[j] = prior_sigma[j] * prior_sigma[j];
        }
    }
    for j in 0..NP {
        let k = &param_kind(j);
        // Information share per segment kind, for the attribution.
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
                .map(|p| (k.identity() + s.delta[p], s.cov[(j, j)].max(0.0).sqrt()))
        });
        let mut r = FactorResult {
            kind: *k,
            name: param_name(j),
            value: k.identity(),
            sigma: Some(prior_sigma[j]),
            a_priori: k.identity(),
            prior_sigma: prior_sigma[j],
            bounds: limits.bounds(*k),
            status: FactorStatus::PriorKept,
            reason: None,
            segments: segs,
            frames,
        };
        match (&state[j], fitted) {
            (State::Free, Some((v, s))) => {
                r.value = v;
                r.sigma = Some(s);
                r.status = FactorStatus::Identified;
                // A strong posterior correlation: only a combination is
                // determined (the covariance carries it into mu).
                let partner = (0..NP)
                    .filter(|&i| i != j && covariance[i][i] > 0.0 && covariance[j][j] > 0.0)
                    .map(|i| (i, covariance[i][j] / (covariance[i][i] * covariance[j][j]).sqrt()))
                    .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()));
                if let Some((i, c)) = partner.filter(|p| p.1.abs() > 0.9) {
                    r.reason = Some(format!(
                        "partly identified: posterior correlation {c:.2} with {}, only their combination is determined",
                        param_name(i)
                    ));
                }
            }
            (State::Bound(v, why), _) => {
                r.value = *v;
                r.status = FactorStatus::AtBound;
                r.reason = Some(why.clone());
            }
            (State::Prior(why), _) => r.keep_prior(why.clone()),
            (State::Free, None) => r.keep_prior("no solution".into()),
        }
        if j < NF {
            set.set(*k, r.value);
        }
        factors.push(r);
    }
    // The airborne configuration: its own lift, drag and trim, the shared
    // factors (thrust, biases) as fitted.
    let mut airborne_set = set;
    for (p, k) in AIRBORNE_KINDS.iter().enumerate() {
        airborne_set.set(*k, factors[NF + p].value);
    }
    let identified: Vec<usize> = last.as_ref().map_or(vec![], |s| s.active.clone());
    let condition_number = if rows.is_empty() {
        f64::NAN
    } else {
        let r0s: Vec<f64> = rows.iter().map(|r| r.r0).collect();
        condition(&normal(rows, &r0s, &w).0, &identified)
    };
    Fit {
        factors,
        set,
        airborne_set,
        covariance,
        condition_number,
        group_rms: rms,
        rolling_resistance,
        notes,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(group: usize, frame: usize, a: [f64; NP], truth: &[f64; NP], noise: f64) -> Row {
        // r(theta) = r0 + a . (theta - theta0) vanishes at `truth`.
        let r0 = -(0..NP)
            .map(|j| a[j] * (truth[j] - param_kind(j).identity()))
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

    fn truth() -> [f64; NP] {
        let mut t: [f64; NP] = std::array::from_fn(|j| param_kind(j).identity());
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
            let mut a = [0.0; NP];
            a[0] = 1000.0 * (1.0 + x);
            a[1] = 800.0 * (1.0 + 3.0 * x * x);
            // Deterministic, zero-mean "noise" of 20 N.
            let noise = 20.0 * (k as f64 * 2.39996).sin();
            rows.push(row(0, k, a, &t, noise));
        }
        let f = fit(&rows, &[], 60_000.0, 2.0, &CalibrationLimits::default(), &PRIOR);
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
        // Factors with no term keep their prior, with that reason.
        assert_eq!(f.factors[3].reason.as_deref(), Some(ZERO_TERM));
    }

    const PRIOR: [f64; NP] = [
        0.05, 0.05, 0.05, 0.02, 0.02, 0.02, 0.02, 0.02, 0.05, 0.05, 0.02, 0.02,
    ];

    #[test]
    fn collinear_factors_share_the_prior_and_bounds_are_reported() {
        let t = truth();
        let mut rows = Vec::new();
        for k in 0..400 {
            let mut a = [0.0; NP];
            a[1] = 800.0 + (k % 7) as f64;
            a[3] = -(800.0 + (k % 7) as f64) * 0.999; // thrust: nearly opposite to drag
            rows.push(row(0, k, a, &t, 0.0));
        }
        let f = fit(&rows, &[], 60_000.0, 2.0, &CalibrationLimits::default(), &PRIOR);
        // Only drag - thrust is determined (-0.1). The thrust's prior is
        // the tighter: the data do not narrow it, so it is kept, named with
        // the factor it cannot be told from, and the drag takes the
        // combination, correlated with the kept thrust through the prior.
        let (d, th) = (f.factors[1].value - 1.0, f.factors[3].value - 1.0);
        assert_eq!(f.factors[3].status, FactorStatus::PriorKept);
        assert_eq!(th, 0.0);
        assert!(f.factors[3]
            .reason
            .as_deref()
            .unwrap()
            .contains("cannot be told from drag_scale"));
        assert!((d + 0.1).abs() < 2e-3, "{d}");
        let c = f.covariance[1][3] / (f.covariance[1][1] * f.covariance[3][3]).sqrt();
        assert!(c > 0.9, "correlation {c}");
        assert!(f.factors[1].reason.as_deref().unwrap().contains("thrust_scale"));
        // A factor the data hardly see keeps its prior, with the reason.
        let rows: Vec<Row> = (0..100)
            .map(|k| {
                let mut a = [0.0; NP];
                a[0] = 1000.0;
                a[7] = 1e-3 * (1.0 + (k % 3) as f64);
                row(0, k, a, &t, 20.0 * (k as f64 * 2.39996).sin())
            })
            .collect();
        let f = fit(&rows, &[], 60_000.0, 2.0, &CalibrationLimits::default(), &PRIOR);
        assert_eq!(f.factors[0].status, FactorStatus::Identified);
        assert_eq!(f.factors[7].status, FactorStatus::PriorKept);
        assert_eq!(f.factors[7].value, 0.0);
        assert!(f.factors[7].reason.as_deref().unwrap().contains("prior kept"));
        // A drag 3x the file's is outside [0.5, 2]: fixed at 2 and reported.
        let mut t3 = t;
        t3[1] = 3.0;
        let rows: Vec<Row> = (0..100)
            .map(|k| {
                let mut a = [0.0; NP];
                a[1] = 800.0 + k as f64;
                row(0, k, a, &t3, 0.0)
            })
            .collect();
        // (A file that declares its drag to +-50 %: the data dominate.)
        let mut wide = PRIOR;
        wide[1] = 0.5;
        let f = fit(&rows, &[], 60_000.0, 2.0, &CalibrationLimits::default(), &wide);
        assert_eq!(f.factors[1].status, FactorStatus::AtBound);
        assert_eq!(f.factors[1].value, 2.0);
    }
}
