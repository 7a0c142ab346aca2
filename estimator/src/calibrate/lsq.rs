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
//!
//! One implementation for the offline and the real-time calibration: the
//! rows go into [`Stats`], fixed-size sufficient statistics per equation
//! group (`sum r0^2`, `sum a r0`, `sum a a^T` over the parameters and the
//! nuisance, the same lag-1 products over consecutive frames, row and run
//! counts), from which the residual RMS and the autocorrelation at any
//! parameter values are quadratic forms; [`fit_stats`] solves from them,
//! allocation-free (fixed-size Cholesky). The offline [`fit`] feeds its
//! rows into a [`Stats`] and words the result; the real-time calibrator
//! ([`super::online`]) accumulates frame by frame into one.

// Matrix code on fixed-size arrays: index loops read as the algebra.
#![allow(clippy::needless_range_loop)]

use super::factors::{FactorKind, FactorSet};
use super::segments::{Segment, SegmentKind};
use serde::{Deserialize, Serialize};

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
/// Equation groups ([`super::GROUPS`]).
pub const NG: usize = super::GROUPS.len();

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

/// An airborne row's columns per configuration: the approach's own lift,
/// drag, thrust and trim ([`AIRBORNE_KINDS`]) take the ground-roll
/// factors' columns, and the spoiler increment (the ground configuration's)
/// is zero. `a` holds the columns of [`FactorKind::ALL`] in its first
/// [`NF`] entries.
pub fn to_airborne_columns(a: &mut [f64; NP]) {
    for (p, k) in AIRBORNE_KINDS.iter().enumerate() {
        let g = ground_index(*k);
        (a[NF + p], a[g]) = (a[g], 0.0);
    }
    a[ground_index(FactorKind::GroundDragScale)] = 0.0;
}

/// A free-roll row's columns: the spoiler drag increment
/// ([`FactorKind::GroundDragScale`]) is not fitted there. In the free roll
/// the spoiler drag and the runway contaminant's displacement drag (CS-25
/// AMC 25.1591: `0.5 rho V^2 C_D` over the tyre's frontal area in the
/// layer) are both speed-squared and cannot be told apart, and the runway
/// state is what is being measured: fitted, a wet or snow-covered runway's
/// contaminant drag was taken for spoiler drag and removed from the tyre
/// force (a -0.7 % shift of the braking mu on the simulator's snow-ice
/// landings, and the worst case of perturbed files 2.6 % instead of 1.4 %).
/// The increment keeps its prior, which stays in `mu_sigma`, and follows
/// the drag scale (additively, [`FactorKind::GroundDragScale`]), which the
/// free roll and the approach do see.
pub fn to_free_roll_columns(a: &mut [f64; NP]) {
    a[ground_index(FactorKind::GroundDragScale)] = 0.0;
}

/// Reason of the spoiler drag increment's prior kept when the spoilers were
/// out in a free roll ([`to_free_roll_columns`]).
pub const SPOILER_NOT_FROM_FREE_ROLL: &str = "not fitted on the free roll: there the spoiler drag and the runway contaminant's displacement drag are both speed-squared and cannot be told apart, and the runway state is what is being measured; prior kept (in mu_sigma), the increment follows drag_scale";

/// Parameter index of a ground-roll factor (its position in [`FactorKind::ALL`]).
pub fn ground_index(k: FactorKind) -> usize {
    FactorKind::ALL.iter().position(|x| *x == k).unwrap_or(0)
}

/// Reason given for a factor whose term never appears.
pub const ZERO_TERM: &str =
    "its term is zero in every calibration frame (e.g. spoilers stowed, no reverse thrust, no thrust recorded)";

/// Thresholds and bounds (state them in reports).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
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
/// per factor, its derivative `rr_sens` per sigma of rolling resistance and
/// `tl_sens` per sigma of the thrust line's incidence (the two nuisances).
#[derive(Clone, Debug)]
pub struct Row {
    pub group: usize,
    pub kind: SegmentKind,
    pub frame: usize,
    pub r0: f64,
    /// Per parameter ([`NP`]: the ground-roll factors, then the airborne ones).
    pub a: [f64; NP],
    pub rr_sens: f64,
    pub tl_sens: f64,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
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
    /// The thrust line's incidence error, estimated with the factors: value
    /// and posterior sigma in prior sigmas (None without a declared
    /// incidence sigma or without airborne rows).
    pub thrust_line: Option<(f64, f64)>,
    pub notes: Vec<String>,
}

/// The parameters and the two nuisances (indices [`RR`], [`TL`]): the
/// columns the sufficient statistics are kept over.
pub const NE: usize = NP + 2;
/// Index of the rolling-resistance nuisance (its column `rr_sens`: per
/// sigma of the file's rolling resistance; prior one sigma).
const RR: usize = NP;
/// Index of the thrust-line nuisance (its column `tl_sens`: per sigma of
/// the file's `uncertainty.thrust_incidence_rad`; prior one sigma): the
/// thrust's moment arm is uncertain, so the moment rows do not pin the
/// thrust scale to the file's thrust line.
const TL: usize = NP + 1;
/// A nuisance parameter (estimated with the factors, marginalised out).
const fn nuisance(i: usize) -> bool {
    i >= NP
}

/// Sufficient statistics of one equation group's rows: the residual sum of
/// squares and the lag-1 autocorrelation at any parameter offsets are
/// quadratic forms in them, so the fit needs nothing else. Fixed size,
/// allocation-free, mergeable (the real-time calibrator keeps them).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct GroupStats {
    /// Rows.
    pub n: f64,
    /// Contiguous runs of frames (the correlation inflation's cap).
    runs: usize,
    s00: f64,
    sa0: [f64; NE],
    saa: [[f64; NE]; NE],
    /// Sum of the columns (the group's mean column).
    sa: [f64; NE],
    /// Largest |column| (a term that is zero in every row).
    amax: [f64; NE],
    /// Lag-1 pairs (consecutive frames): sum r0_i r0_j, sum (a_i r0_j +
    /// a_j r0_i), sum a_i a_j^T, and the pair means of the lag-0 terms.
    p00: f64,
    pa0: [f64; NE],
    paa: [[f64; NE]; NE],
    d00: f64,
    da0: [f64; NE],
    daa: [[f64; NE]; NE],
    last: Option<(u64, f64, [f64; NE])>,
}

impl GroupStats {
    /// Add one row: residual `r0` and its columns (the parameters, then the
    /// rolling-resistance sensitivity).
    pub fn add(&mut self, frame: u64, r0: f64, a: &[f64; NE]) {
        self.n += 1.0;
        self.s00 += r0 * r0;
        for i in 0..NE {
            self.sa0[i] += a[i] * r0;
            self.sa[i] += a[i];
            self.amax[i] = self.amax[i].max(a[i].abs());
            for j in 0..NE {
                self.saa[i][j] += a[i] * a[j];
            }
        }
        match self.last {
            Some((f, r1, a1)) if frame == f + 1 => {
                self.p00 += r1 * r0;
                self.d00 += 0.5 * (r1 * r1 + r0 * r0);
                for i in 0..NE {
                    self.pa0[i] += a1[i] * r0 + a[i] * r1;
                    self.da0[i] += 0.5 * (a1[i] * r1 + a[i] * r0);
                    for j in 0..NE {
                        self.paa[i][j] += a1[i] * a[j];
                        self.daa[i][j] += 0.5 * (a1[i] * a1[j] + a[i] * a[j]);
                    }
                }
            }
            _ => self.runs += 1,
        }
        self.last = Some((frame, r0, *a));
    }

    /// Append `o`, whose rows follow these (its first row does not pair
    /// with this one's last).
    pub fn merge(&mut self, o: &GroupStats) {
        if o.n == 0.0 {
            return;
        }
        self.n += o.n;
        self.runs += o.runs;
        self.s00 += o.s00;
        self.p00 += o.p00;
        self.d00 += o.d00;
        for i in 0..NE {
            self.sa0[i] += o.sa0[i];
            self.sa[i] += o.sa[i];
            self.amax[i] = self.amax[i].max(o.amax[i]);
            self.pa0[i] += o.pa0[i];
            self.da0[i] += o.da0[i];
            for j in 0..NE {
                self.saa[i][j] += o.saa[i][j];
                self.paa[i][j] += o.paa[i][j];
                self.daa[i][j] += o.daa[i][j];
            }
        }
        self.last = o.last;
    }

    /// The mean column of the rows (parameters only).
    pub fn mean_column(&self) -> [f64; NP] {
        std::array::from_fn(|j| if self.n > 0.0 { self.sa[j] / self.n } else { 0.0 })
    }

    /// RMS residual and correlation inflation `(1 + rho) / (1 - rho)`
    /// (at most the frames per contiguous run) at offsets `x`.
    fn stats(&self, x: &[f64; NE]) -> (f64, f64) {
        if self.n == 0.0 {
            return (f64::NAN, 1.0);
        }
        let quad = |c: f64, l: &[f64; NE], q: &[[f64; NE]; NE], two: f64| {
            let mut s = c;
            for i in 0..NE {
                s += two * x[i] * l[i];
                for j in 0..NE {
                    s += x[i] * q[i][j] * x[j];
                }
            }
            s
        };
        let ss = quad(self.s00, &self.sa0, &self.saa, 2.0).max(0.0);
        let num = quad(self.p00, &self.pa0, &self.paa, 1.0);
        let den = quad(self.d00, &self.da0, &self.daa, 2.0);
        let rho = if den > 0.0 {
            (num / den).clamp(0.0, 0.99)
        } else {
            0.0
        };
        // At most the frames per contiguous run: a correlation time longer
        // than the run (a slow model error) still leaves each run one
        // sample of its mean, which the AR(1) formula would count as less.
        let cap = (self.n / self.runs.max(1) as f64).max(1.0);
        ((ss / self.n).sqrt(), ((1.0 + rho) / (1.0 - rho)).min(cap))
    }
}

/// Position of a segment kind in [`Stats`]' attribution.
fn kind_index(k: SegmentKind) -> usize {
    match k {
        SegmentKind::Airborne => 0,
        SegmentKind::FreeRoll => 1,
        SegmentKind::Standing => 2,
        SegmentKind::GroundRun => 3,
    }
}

const KINDS: [SegmentKind; 4] = [
    SegmentKind::Airborne,
    SegmentKind::FreeRoll,
    SegmentKind::Standing,
    SegmentKind::GroundRun,
];

/// The sufficient statistics of a set of rows, per equation group, and
/// per segment kind the information each parameter gets (the attribution).
/// What [`fit`] feeds its rows into and [`fit_stats`] solves from.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Stats {
    pub groups: [GroupStats; NG],
    /// Per segment kind and group: sum a_j^2.
    kind_aa: [[[f64; NP]; NG]; KINDS.len()],
    /// Frames (kept by the caller: a frame may give several rows).
    pub frames: usize,
    /// The configuration coupling: per [`AIRBORNE_KINDS`] entry, the
    /// information `1 / sigma^2` of the pseudo-observation "the ground
    /// roll's factor equals the approach's" (0: the two configurations are
    /// independent). Enters the normal matrix like a row of known weight
    /// ([`Stats::set_coupling`]).
    pub coupling: [f64; AIRBORNE_KINDS.len()],
}

impl Stats {
    /// Couple each ground-roll factor of [`AIRBORNE_KINDS`] to the
    /// approach's: `sigma[p]` is the one-sigma difference between the two
    /// configurations' factors (a fraction for the scales, Cm for the
    /// trim); infinite or NaN leaves the pair independent, 0 is not
    /// allowed (it would make the two one parameter: floored at 1e-6).
    pub fn set_coupling(&mut self, sigma: &[f64; AIRBORNE_KINDS.len()]) {
        self.coupling = sigma.map(|s| {
            if s.is_finite() {
                1.0 / (s.max(1e-6) * s.max(1e-6))
            } else {
                0.0
            }
        });
    }

    /// Add one row (see [`Row`]).
    #[allow(clippy::too_many_arguments)]
    pub fn add(
        &mut self,
        group: usize,
        kind: SegmentKind,
        frame: u64,
        r0: f64,
        a: &[f64; NP],
        rr_sens: f64,
        tl_sens: f64,
    ) {
        let mut e = [0.0; NE];
        e[..NP].copy_from_slice(a);
        e[RR] = rr_sens;
        e[TL] = tl_sens;
        self.groups[group].add(frame, r0, &e);
        let k = &mut self.kind_aa[kind_index(kind)][group];
        for j in 0..NP {
            k[j] += a[j] * a[j];
        }
    }

    /// Append `o` (rows that follow these).
    pub fn merge(&mut self, o: &Stats) {
        for g in 0..NG {
            self.groups[g].merge(&o.groups[g]);
            for k in 0..KINDS.len() {
                for j in 0..NP {
                    self.kind_aa[k][g][j] += o.kind_aa[k][g][j];
                }
            }
        }
        self.frames += o.frames;
    }

    pub fn rows(&self) -> f64 {
        self.groups.iter().map(|g| g.n).sum()
    }

    fn amax(&self, j: usize) -> f64 {
        self.groups.iter().map(|g| g.amax[j]).fold(0.0, f64::max)
    }
}

/// Why a parameter kept its prior or what limits it; no strings (the
/// real-time fit allocates nothing): [`FactorReason::describe`] words it.
/// Partners are parameter indices ([`param_name`]).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum FactorReason {
    /// No rows at all.
    NoSegment,
    /// Its term is zero in every row ([`ZERO_TERM`]).
    ZeroTerm,
    /// The data alone determine it to `own_sigma` only, no better than the prior.
    TooLittleInformation {
        ratio: f64,
        prior_sigma: f64,
        own_sigma: f64,
    },
    /// Not narrowed enough, and no other free factor to name.
    NotNarrowed {
        ratio: f64,
        prior_sigma: f64,
        own_sigma: f64,
    },
    /// Cannot be told from `partner` (column correlation).
    CannotBeToldFrom {
        ratio: f64,
        prior_sigma: f64,
        partner: usize,
        correlation: f64,
        condition_number: f64,
    },
    /// Not narrowed on its own (posterior sigma `ratio` of the prior's), but
    /// part of the combination the fit was told to judge (the free roll's
    /// drag less idle thrust and x bias), with `share` of its prior
    /// variance: fitted with it, the prior splitting the combination.
    InCombination { ratio: f64, share: f64 },
    /// Identified, but only in combination with `partner` (posterior correlation).
    PartlyIdentified { partner: usize, correlation: f64 },
    /// Fitted outside the bounds: fixed at the bound.
    AtBound { fitted: f64, bound: f64 },
    /// No solution.
    NoSolution,
}

impl FactorReason {
    pub fn describe(&self) -> String {
        let head = |ratio: f64, prior: f64| {
            format!("not identified by this flight: prior kept (posterior sigma {ratio:.2} of the prior {prior:.3e})")
        };
        match *self {
            FactorReason::NoSegment => {
                "no calibration segment (airborne, free roll or standing) in the recording".into()
            }
            FactorReason::ZeroTerm => ZERO_TERM.into(),
            FactorReason::TooLittleInformation {
                ratio,
                prior_sigma,
                own_sigma,
            } => format!(
                "{}: the data alone determine it to {own_sigma:.3e} only, no better than the prior",
                head(ratio, prior_sigma)
            ),
            FactorReason::NotNarrowed {
                ratio,
                prior_sigma,
                own_sigma,
            } => format!("{}: the data alone determine it to {own_sigma:.3e}", head(ratio, prior_sigma)),
            FactorReason::CannotBeToldFrom {
                ratio,
                prior_sigma,
                partner,
                correlation,
                condition_number,
            } => format!(
                "{}: cannot be told from {} (column correlation {correlation:.3}; condition number {condition_number:.0} of the factors still free)",
                head(ratio, prior_sigma),
                param_name(partner)
            ),
            FactorReason::InCombination { ratio, share } => format!(
                "identified in combination only: the free roll determines drag less idle thrust (and x bias) together; this factor's posterior sigma is {ratio:.2} of its prior, it carries {:.0} % of the combination's prior variance and takes its prior-weighted part of the correction",
                100.0 * share
            ),
            FactorReason::PartlyIdentified { partner, correlation } => format!(
                "partly identified: posterior correlation {correlation:.2} with {}, only their combination is determined",
                param_name(partner)
            ),
            FactorReason::AtBound { fitted, bound } => {
                format!("fitted {fitted:.4} outside the bounds: fixed at {bound}")
            }
            FactorReason::NoSolution => "no solution".into(),
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum State {
    Free,
    Prior(FactorReason),
    Bound(f64, FactorReason),
}

/// Fixed-size Cholesky inverse of the leading `n x n` block; `None` when
/// not positive definite.
fn spd_inverse(a: &[[f64; NE]; NE], n: usize) -> Option<[[f64; NE]; NE]> {
    let mut l = [[0.0; NE]; NE];
    for i in 0..n {
        for j in 0..=i {
            let mut s = a[i][j];
            for k in 0..j {
                s -= l[i][k] * l[j][k];
            }
            if i == j {
                if s.is_nan() || s <= 0.0 {
                    return None;
                }
                l[i][i] = s.sqrt();
            } else {
                l[i][j] = s / l[j][j];
            }
        }
    }
    // inv = L^-T L^-1, column by column.
    let mut inv = [[0.0; NE]; NE];
    for c in 0..n {
        let mut y = [0.0; NE];
        for i in 0..n {
            let mut s = if i == c { 1.0 } else { 0.0 };
            for k in 0..i {
                s -= l[i][k] * y[k];
            }
            y[i] = s / l[i][i];
        }
        for i in (0..n).rev() {
            let mut s = y[i];
            for k in i + 1..n {
                s -= l[k][i] * inv[k][c];
            }
            inv[i][c] = s / l[i][i];
        }
    }
    Some(inv)
}

struct Solved {
    /// Free parameters.
    free: [bool; NP],
    /// Offsets from the a priori values of every parameter (the fixed ones'
    /// included) and, at [`RR`], the rolling-resistance nuisance's estimate
    /// in its prior sigmas.
    x: [f64; NE],
    /// The data-and-prior inverse over the free parameters and the
    /// nuisance (identity elsewhere); its diagonal is each free factor's
    /// posterior variance from data and prior alone, with the nuisance
    /// estimated alongside (not the fixed factors' propagated prior): the
    /// measure of how much this flight narrowed the prior.
    own: [[f64; NE]; NE],
    /// Posterior covariance over all NP parameters.
    cov: [[f64; NP]; NP],
}

impl Solved {
    fn own_sigma(&self, j: usize) -> f64 {
        self.own[j][j].max(0.0).sqrt()
    }
    fn n_free(&self) -> usize {
        self.free.iter().filter(|f| **f).count()
    }
}

/// Data-only normal matrix over the parameters and the nuisance, and the
/// right-hand side at offsets `d` (the fixed parameters' values).
fn normal(st: &Stats, w: &[f64; NG], d: &[f64; NE]) -> ([[f64; NE]; NE], [f64; NE]) {
    let mut nm = [[0.0; NE]; NE];
    let mut b = [0.0; NE];
    for (g, gs) in st.groups.iter().enumerate() {
        if gs.n == 0.0 {
            continue;
        }
        let wg = w[g];
        for i in 0..NE {
            // b_i = -sum w a_i (r0 + a . d)
            let mut ad = 0.0;
            for j in 0..NE {
                nm[i][j] += wg * gs.saa[i][j];
                ad += gs.saa[i][j] * d[j];
            }
            b[i] -= wg * (gs.sa0[i] + ad);
        }
    }
    // The configuration coupling: the pseudo-observation theta_ground -
    // theta_approach = 0 with information c, at the a priori values (both
    // identities), so its residual at the offsets is the offsets'
    // difference.
    // Only where the approach has rows: without them the approach's factor
    // is its prior, the same file's, and the coupling would count that
    // prior twice (a ground factor "identified" by nothing).
    for (p, &c) in st.coupling.iter().enumerate() {
        if c == 0.0 || st.amax(NF + p) == 0.0 {
            continue;
        }
        let (g, a) = (ground_index(AIRBORNE_KINDS[p]), NF + p);
        nm[g][g] += c;
        nm[a][a] += c;
        nm[g][a] -= c;
        nm[a][g] -= c;
        let r = d[g] - d[a];
        b[g] -= c * r;
        b[a] += c * r;
    }
    (nm, b)
}

/// The priors' information on the packed free parameters and the nuisances
/// (`idx`: their parameter indices, [`RR`] and [`TL`] for the nuisances):
/// `1 / sigma^2` on the diagonal, one (their columns are per sigma) for
/// the nuisances. The one place the prior enters the normal matrix.
fn add_prior_information(a: &mut [[f64; NE]; NE], idx: &[usize], prior: &[f64; NP]) {
    for (p, &i) in idx.iter().enumerate() {
        let s = if nuisance(i) { 1.0 } else { prior[i] };
        a[p][p] += 1.0 / (s * s);
    }
}

/// MAP solve over the free parameters with Gaussian priors `prior` (one
/// sigma each, about the a priori value), the fixed ones at offsets `d`.
/// The free roll's reference, the file's rolling resistance, is uncertain:
/// its error is a nuisance parameter (prior one sigma) estimated with the
/// factors, so a free-roll residual the rolling resistance explains as well
/// as the drag is not all taken for drag. The fixed factors' prior variance
/// is propagated into the free ones through the cross terms.
fn solve(st: &Stats, w: &[f64; NG], d: &[f64; NE], free: &[bool; NP], prior: &[f64; NP]) -> Solved {
    let (nm, b) = normal(st, w, d);
    let mut out = Solved {
        free: *free,
        x: *d,
        own: [[0.0; NE]; NE],
        cov: [[0.0; NP]; NP],
    };
    out.own[RR][RR] = 1.0;
    out.own[TL][TL] = 1.0;
    for x in (0..NP).filter(|&x| !free[x]) {
        out.cov[x][x] = prior[x] * prior[x];
    }
    if out.n_free() == 0 {
        return out;
    }
    // The free parameters and the nuisance, packed; identity elsewhere in
    // the unpacked inverse.
    let ext = |i: usize| nuisance(i) || free[i];
    let mut idx = [0usize; NE];
    let mut m = 0;
    for i in (0..NE).filter(|&i| ext(i)) {
        idx[m] = i;
        m += 1;
    }
    let mut a = [[0.0; NE]; NE];
    for p in 0..m {
        for q in 0..m {
            a[p][q] = nm[idx[p]][idx[q]];
        }
    }
    add_prior_information(&mut a, &idx[..m], prior);
    // The prior makes A positive definite; Cholesky cannot fail unless a
    // prior sigma is zero or not finite (checked by the caller).
    let packed = spd_inverse(&a, m).unwrap_or([[0.0; NE]; NE]);
    let mut inv = [[0.0; NE]; NE];
    for i in (0..NE).filter(|&i| !ext(i)) {
        inv[i][i] = 1.0;
    }
    for p in 0..m {
        for q in 0..m {
            inv[idx[p]][idx[q]] = packed[p][q];
        }
    }
    for i in (0..NE).filter(|&i| ext(i)) {
        out.x[i] = (0..NE).filter(|&j| ext(j)).map(|j| inv[i][j] * b[j]).sum();
    }
    // G = A^-1 N_fx: d delta_f / d theta_x = -G.
    let fixed = |x: usize| x < NP && !free[x];
    let mut g = [[0.0; NP]; NE];
    for p in (0..NE).filter(|&p| ext(p)) {
        for x in (0..NP).filter(|&x| fixed(x)) {
            g[p][x] = (0..NE).filter(|&r| ext(r)).map(|r| inv[p][r] * nm[r][x]).sum();
        }
    }
    for p in (0..NP).filter(|&p| free[p]) {
        for q in (0..NP).filter(|&q| free[q]) {
            let prop: f64 = (0..NP)
                .filter(|&x| fixed(x))
                .map(|x| g[p][x] * prior[x] * prior[x] * g[q][x])
                .sum();
            out.cov[p][q] = inv[p][q] + prop;
        }
        for x in (0..NP).filter(|&x| fixed(x)) {
            let c = -g[p][x] * prior[x] * prior[x];
            out.cov[p][x] = c;
            out.cov[x][p] = c;
        }
    }
    out.own = inv;
    out
}

/// Condition number of the column-scaled data-only normal matrix over the
/// parameters in `idx` (identity elsewhere: the scaled matrix's eigenvalues
/// straddle 1, so that changes neither extreme).
fn condition(nm: &[[f64; NE]; NE], idx: &[bool; NP]) -> f64 {
    if !idx.iter().any(|i| *i) {
        return f64::NAN;
    }
    let s = nalgebra::SMatrix::<f64, NP, NP>::from_fn(|i, j| {
        if idx[i] && idx[j] {
            nm[i][j] / (nm[i][i] * nm[j][j]).sqrt()
        } else if i == j {
            1.0
        } else {
            0.0
        }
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

/// Why the data do not determine parameter `j` given the others free
/// (`free` contains `j`): too little information of its own, or a column
/// nearly parallel to another one's. The condition number (an eigen
/// decomposition) only when `worded`: the reasons of the passes before the
/// last are discarded (each pass starts again from the structural state),
/// and the real-time fit runs every frame.
fn not_identified(
    nm: &[[f64; NE]; NE],
    free: &[bool; NP],
    j: usize,
    prior_sigma: f64,
    ratio: f64,
    worded: bool,
) -> FactorReason {
    let own_sigma = 1.0 / nm[j][j].sqrt();
    if !own_sigma.is_finite() || own_sigma > prior_sigma {
        return FactorReason::TooLittleInformation {
            ratio,
            prior_sigma,
            own_sigma,
        };
    }
    let partner = (0..NP)
        .filter(|&i| free[i] && i != j)
        .map(|i| (i, nm[i][j] / (nm[i][i] * nm[j][j]).sqrt()))
        .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()));
    match partner {
        Some((partner, correlation)) => FactorReason::CannotBeToldFrom {
            ratio,
            prior_sigma,
            partner,
            correlation,
            condition_number: if worded { condition(nm, free) } else { f64::NAN },
        },
        None => FactorReason::NotNarrowed {
            ratio,
            prior_sigma,
            own_sigma,
        },
    }
}

/// A factor carrying less than this share of the combination's prior
/// variance is not kept free for the combination's sake (as the
/// attribution's 5 %).
const COMBINATION_MIN_SHARE: f64 = 0.05;

/// The combination `c . delta` over the free parameters: its posterior
/// sigma (data and prior alone) over its prior sigma, and each free
/// parameter's share of its prior variance `c_j^2 sigma_j^2 / sum`.
fn combination_shares(c: &[f64; NP], s: &Solved, prior: &[f64; NP]) -> (f64, [f64; NP]) {
    let mut share = [0.0; NP];
    for j in (0..NP).filter(|&j| s.free[j]) {
        share[j] = (c[j] * prior[j]).powi(2);
    }
    let v0: f64 = share.iter().sum();
    if v0 <= 0.0 {
        return (f64::INFINITY, share);
    }
    for x in share.iter_mut() {
        *x /= v0;
    }
    let mut v = 0.0;
    for i in (0..NP).filter(|&i| s.free[i]) {
        for j in (0..NP).filter(|&j| s.free[j]) {
            v += c[i] * s.own[i][j] * c[j];
        }
    }
    ((v.max(0.0) / v0).sqrt(), share)
}

/// Passes of the fit: the first with a priori scatter, the next ones with
/// the residuals' own (the residuals of a shrunk fit include the prior's
/// pull, so one re-weighting is not enough when the data are precise).
const PASSES: usize = 4;

/// Widening of the priors in the fit the residual scatter is taken about.
const WIDE_PRIOR: f64 = 10.0;

/// Posterior correlation above which an identified factor is only "partly
/// identified".
const PARTLY_CORRELATION: f64 = 0.9;

/// The outcome of [`fit_stats`]: fixed size, no strings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StatsFit {
    pub status: [FactorStatus; NP],
    pub reason: [Option<FactorReason>; NP],
    /// The values applied (the a priori one when the prior is kept).
    pub value: [f64; NP],
    /// One posterior sigma (the prior's when kept or at a bound).
    pub sigma: [f64; NP],
    /// Full posterior covariance, fixed parameters with their prior
    /// variance and its effect on the free ones.
    pub covariance: [[f64; NP]; NP],
    /// Condition number of the column-scaled data-only normal matrix of the
    /// factors finally free (NaN without rows).
    pub condition_number: f64,
    pub group_rms: [f64; NG],
    /// The last pass's group weights.
    pub weights: [f64; NG],
    /// The rolling-resistance nuisance (value, sigma, in prior sigmas;
    /// None without free-roll rows).
    pub rolling_resistance: Option<(f64, f64)>,
    /// The thrust-line nuisance (value, sigma, in prior sigmas; None
    /// without a term in any row).
    pub thrust_line: Option<(f64, f64)>,
    /// With a combination: its posterior sigma over its prior sigma, every
    /// factor with a term free (the last pass); NaN otherwise.
    pub combination_ratio: f64,
}

/// The prior-weighted (MAP) least squares from sufficient statistics.
/// `prior_sigma`: one sigma per parameter (positive, finite).
/// `combination`: a direction in parameter space (the free roll's mean
/// column) whose factors stay free, each taking its prior-weighted part,
/// when the data narrow that combination to at most
/// [`CalibrationLimits::max_posterior_prior_ratio`] of its prior, even if
/// none of them is narrowed on its own (the real-time ground fit; the
/// offline fit passes None: the rule factor by factor).
pub fn fit_stats(
    st: &Stats,
    weight_n: f64,
    chord_m: f64,
    limits: &CalibrationLimits,
    prior_sigma: &[f64; NP],
    combination: Option<&[f64; NP]>,
) -> StatsFit {
    let rows = st.rows();
    let mut state = [State::Free; NP];
    // A parameter coupled to its other configuration's is seen through it.
    let coupled_amax = |j: usize| {
        let p = if j < NF {
            AIRBORNE_KINDS.iter().position(|k| ground_index(*k) == j)
        } else {
            Some(j - NF)
        };
        match p {
            Some(p) if st.coupling[p] > 0.0 => st.amax(ground_index(AIRBORNE_KINDS[p])).max(st.amax(NF + p)),
            _ => st.amax(j),
        }
    };
    for (j, s) in state.iter_mut().enumerate() {
        if coupled_amax(j) < 1e-9 * weight_n {
            *s = State::Prior(if rows == 0.0 {
                FactorReason::NoSegment
            } else {
                FactorReason::ZeroTerm
            });
        }
    }
    let structural = state;
    // First pass: a priori scatter (1 % of the weight; 1 % of the weight
    // times a chord for the moment), then the residuals' own.
    let mut sg = [0.01 * weight_n; NG];
    sg[2] *= chord_m;
    // The ground speed's balance is in m/s: a priori its resolution.
    sg[super::GROUND_SPEED_GROUP] = 0.3;
    let sg0 = sg;
    let mut infl = [1.0; NG];
    let mut last: Option<Solved> = None;
    let mut rms = [f64::NAN; NG];
    let mut w = [0.0; NG];
    let mut final_shares = None;
    let mut combination_ratio = f64::NAN;
    let offsets = |state: &[State; NP]| {
        let mut d = [0.0; NE];
        for j in 0..NP {
            if let State::Bound(v, _) = state[j] {
                d[j] = v - param_kind(j).identity();
            }
        }
        d
    };
    let group_stats = |x: &[f64; NE]| {
        let mut r = [f64::NAN; NG];
        let mut i = [1.0; NG];
        for g in 0..NG {
            (r[g], i[g]) = st.groups[g].stats(x);
        }
        (r, i)
    };
    for pass in 0..PASSES {
        if pass > 0 {
            // The weights have changed: start again from the structural state.
            state = structural;
        }
        w = std::array::from_fn(|g| 1.0 / (sg[g] * sg[g] * infl[g]));
        let mut pass_stats = None;
        let mut first_solve = true;
        // Each refit fixes a parameter: at most NP + 1 solves.
        for _ in 0..=NP {
            let d = offsets(&state);
            let free: [bool; NP] = std::array::from_fn(|j| state[j] == State::Free);
            let s = solve(st, &w, &d, &free, prior_sigma);
            let shares = combination.map(|c| combination_shares(c, &s, prior_sigma));
            if first_solve {
                combination_ratio = shares.map_or(f64::NAN, |(r, _)| r);
                first_solve = false;
            }
            let protected = |j: usize| {
                shares.is_some_and(|(ratio, share)| {
                    ratio <= limits.max_posterior_prior_ratio && share[j] >= COMBINATION_MIN_SHARE
                })
            };
            // Prior kept: the factor whose posterior is least narrowed, one
            // at a time (keeping one changes the others' posteriors).
            let worst = (0..NP)
                .filter(|&j| free[j] && !protected(j))
                .map(|j| (j, s.own_sigma(j) / prior_sigma[j]))
                .max_by(|a, b| a.1.total_cmp(&b.1));
            if let Some((j, ratio)) = worst {
                if ratio > limits.max_posterior_prior_ratio {
                    let (nm, _) = normal(st, &w, &d);
                    let worded = pass + 1 == PASSES;
                    state[j] = State::Prior(not_identified(&nm, &free, j, prior_sigma[j], ratio, worded));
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
                let sw = solve(st, &w, &d, &free, &wide);
                pass_stats = Some(group_stats(&sw.x));
            }
            let out = (0..NP)
                .filter(|&j| free[j])
                .filter_map(|j| {
                    let k = param_kind(j);
                    let v = k.identity() + s.x[j];
                    let [lo, hi] = limits.bounds(k);
                    let excess = (lo - v).max(v - hi);
                    (excess > 0.0).then_some((j, v.clamp(lo, hi), v, excess / (hi - lo)))
                })
                .max_by(|a, b| a.3.total_cmp(&b.3));
            if let Some((j, b, v, _)) = out {
                state[j] = State::Bound(b, FactorReason::AtBound { fitted: v, bound: b });
                continue;
            }
            rms = group_stats(&s.x).0;
            final_shares = shares;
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
    let mut covariance = [[0.0; NP]; NP];
    match &last {
        Some(s) => covariance = s.cov,
        None => {
            for (j, row) in covariance.iter_mut().enumerate() {
                row[j] = prior_sigma[j] * prior_sigma[j];
            }
        }
    }
    let mut out = StatsFit {
        status: [FactorStatus::PriorKept; NP],
        reason: [None; NP],
        value: std::array::from_fn(|j| param_kind(j).identity()),
        sigma: *prior_sigma,
        covariance,
        condition_number: f64::NAN,
        group_rms: rms,
        weights: w,
        rolling_resistance: last
            .as_ref()
            .filter(|_| st.amax(RR) > 0.0)
            .map(|s| (s.x[RR], s.own_sigma(RR))),
        thrust_line: last
            .as_ref()
            .filter(|_| st.amax(TL) > 0.0)
            .map(|s| (s.x[TL], s.own_sigma(TL))),
        combination_ratio,
    };
    for j in 0..NP {
        let fitted = last.as_ref().filter(|s| s.free[j]).map(|s| s.x[j]);
        match (state[j], fitted) {
            (State::Free, Some(dv)) => {
                let s = last.as_ref().expect("fitted");
                out.value[j] = param_kind(j).identity() + dv;
                out.sigma[j] = covariance[j][j].max(0.0).sqrt();
                out.status[j] = FactorStatus::Identified;
                let ratio = s.own_sigma(j) / prior_sigma[j];
                if combination.is_some() && ratio > limits.max_posterior_prior_ratio {
                    // Free only as part of the combination.
                    let share = final_shares.map_or(0.0, |(_, sh)| sh[j]);
                    out.reason[j] = Some(FactorReason::InCombination { ratio, share });
                    continue;
                }
                // A strong posterior correlation: only a combination is
                // determined (the covariance carries it into mu).
                let partner = (0..NP)
                    .filter(|&i| i != j && covariance[i][i] > 0.0 && covariance[j][j] > 0.0)
                    .map(|i| (i, covariance[i][j] / (covariance[i][i] * covariance[j][j]).sqrt()))
                    .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()));
                if let Some((partner, correlation)) = partner.filter(|p| p.1.abs() > PARTLY_CORRELATION) {
                    out.reason[j] = Some(FactorReason::PartlyIdentified { partner, correlation });
                }
            }
            (State::Bound(v, why), _) => {
                out.value[j] = v;
                out.status[j] = FactorStatus::AtBound;
                out.reason[j] = Some(why);
            }
            (State::Prior(why), _) => out.reason[j] = Some(why),
            (State::Free, None) => out.reason[j] = Some(FactorReason::NoSolution),
        }
    }
    if rows > 0.0 {
        let free: [bool; NP] = std::array::from_fn(|j| last.as_ref().is_some_and(|s| s.free[j]));
        out.condition_number = condition(&normal(st, &w, &[0.0; NE]).0, &free);
    }
    out
}

/// The prior-weighted (MAP) least squares on rows: their sufficient
/// statistics ([`Stats`]) solved by [`fit_stats`], and the report (reasons
/// worded, the segments each factor's information came from). `prior_sigma`:
/// one sigma per factor from the aircraft file's declared uncertainty
/// (positive, finite).
pub fn fit(
    rows: &[Row],
    segments: &[Segment],
    weight_n: f64,
    chord_m: f64,
    limits: &CalibrationLimits,
    prior_sigma: &[f64; NP],
    coupling_sigma: &[f64; AIRBORNE_KINDS.len()],
) -> Fit {
    let mut st = Stats::default();
    st.set_coupling(coupling_sigma);
    for r in rows {
        st.add(r.group, r.kind, r.frame as u64, r.r0, &r.a, r.rr_sens, r.tl_sens);
    }
    let sf = fit_stats(&st, weight_n, chord_m, limits, prior_sigma, None);
    let mut notes = Vec::new();
    if rows.is_empty() {
        notes.push("no segment where the tyre forces are known: nothing calibrated".into());
    }
    let mut set = FactorSet::default();
    let mut factors = Vec::new();
    for j in 0..NP {
        let k = param_kind(j);
        // Information share per segment kind, for the attribution.
        let info: Vec<f64> = (0..KINDS.len())
            .map(|ki| (0..NG).map(|g| sf.weights[g] * st.kind_aa[ki][g][j]).sum())
            .collect();
        let total: f64 = info.iter().sum();
        let segs: Vec<SegmentKind> = KINDS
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
        let mut r = FactorResult {
            kind: k,
            name: param_name(j),
            value: sf.value[j],
            sigma: Some(sf.sigma[j]),
            a_priori: k.identity(),
            prior_sigma: prior_sigma[j],
            bounds: limits.bounds(k),
            status: sf.status[j],
            reason: sf.reason[j].map(|r| r.describe()),
            segments: segs,
            frames,
        };
        if r.status == FactorStatus::PriorKept {
            let why = r.reason.take().unwrap_or_default();
            r.keep_prior(why);
        }
        if j < NF {
            set.set(k, r.value);
        }
        factors.push(r);
    }
    // The airborne configuration: its own lift, drag and trim, the shared
    // factors (thrust, biases) as fitted.
    let mut airborne_set = set;
    for (p, k) in AIRBORNE_KINDS.iter().enumerate() {
        airborne_set.set(*k, factors[NF + p].value);
    }
    Fit {
        factors,
        set,
        airborne_set,
        covariance: sf.covariance,
        condition_number: sf.condition_number,
        group_rms: sf.group_rms,
        rolling_resistance: sf.rolling_resistance,
        thrust_line: sf.thrust_line,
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
            tl_sens: 0.0,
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
        let f = fit_uncoupled(&rows, &PRIOR);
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

    const UNCOUPLED: [f64; AIRBORNE_KINDS.len()] = [f64::INFINITY; AIRBORNE_KINDS.len()];

    /// The fit of these tests: a 60 kN aircraft, 2 m chord, default limits,
    /// the configurations uncoupled.
    fn fit_uncoupled(rows: &[Row], prior: &[f64; NP]) -> Fit {
        fit(
            rows,
            &[],
            60_000.0,
            2.0,
            &CalibrationLimits::default(),
            prior,
            &UNCOUPLED,
        )
    }

    /// Approach rows that see only the approach's lift (parameter NF): the
    /// ground roll's lift (parameter 0) has no row of its own. Uncoupled it
    /// keeps its prior; coupled with a configuration sigma it follows the
    /// approach's as far as the two priors and the coupling say (the
    /// Gaussian product: (1 + x) with x = 0.1 / (1 + (sc^2 + sa^2) / sp^2)),
    /// and with sigma 0 it is the approach's.
    #[test]
    fn the_configuration_coupling_carries_the_approach_to_the_ground_roll() {
        let mut t: [f64; NP] = std::array::from_fn(|j| param_kind(j).identity());
        t[NF] = 1.1;
        let rows: Vec<Row> = (0..400)
            .map(|k| {
                let mut a = [0.0; NP];
                a[NF] = 1000.0 * (1.0 + (k % 5) as f64);
                row(0, k, a, &t, 20.0 * (k as f64 * 2.39996).sin())
            })
            .collect();
        let fit_with = |sc: f64| {
            let mut c = UNCOUPLED;
            c[0] = sc;
            fit(
                &rows,
                &[],
                60_000.0,
                2.0,
                &CalibrationLimits::default(),
                &PRIOR,
                &c,
            )
        };
        let free = fit_with(f64::INFINITY);
        assert_eq!(free.factors[0].status, FactorStatus::PriorKept);
        assert_eq!(free.factors[0].value, 1.0);
        let approach = &free.factors[NF];
        assert!((approach.value - 1.1).abs() < 0.002, "{}", approach.value);
        let sp = PRIOR[0];
        let sa = approach.sigma.unwrap();
        for sc in [0.0, 0.02, 0.05] {
            let f = fit_with(sc);
            let expect = 1.0 + (approach.value - 1.0) / (1.0 + (sc * sc + sa * sa) / (sp * sp));
            let g = &f.factors[0];
            assert!(
                (g.value - expect).abs() < 2e-3,
                "sigma {sc}: {} against {expect}",
                g.value
            );
            // Its posterior sigma: the prior and the coupled approach combined.
            let s = 1.0 / (1.0 / (sp * sp) + 1.0 / (sc * sc + sa * sa)).sqrt();
            assert!(
                (g.sigma.unwrap() - s).abs() < 0.1 * s,
                "sigma {sc}: {:?} against {s}",
                g.sigma
            );
        }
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
        let f = fit_uncoupled(&rows, &PRIOR);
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
        let f = fit_uncoupled(&rows, &PRIOR);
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
        let f = fit_uncoupled(&rows, &wide);
        assert_eq!(f.factors[1].status, FactorStatus::AtBound);
        assert_eq!(f.factors[1].value, 2.0);
    }

    /// The sufficient statistics give the rows' own residual RMS and lag-1
    /// inflation (with its cap at the frames per run) at any offsets, and
    /// merging two blocks of rows equals accumulating them in one.
    #[test]
    fn statistics_replay_the_rows() {
        let mut rows = Vec::new();
        for k in 0..120usize {
            // Two runs (a gap at 60), a slow and a fast disturbance.
            let frame = if k < 60 { k } else { k + 5 };
            let mut a = [0.0; NP];
            a[1] = 800.0 * (1.0 + (k as f64 * 0.05).cos());
            a[5] = -6400.0;
            a[NF] = 300.0 * (k as f64 * 0.11).sin();
            let r0 = 200.0 * (k as f64 * 0.07).sin() + 40.0 * (k as f64 * 2.39996).sin();
            rows.push((frame, r0, a, 90.0 + k as f64, 50.0 * (k as f64 * 0.13).cos()));
        }
        let mut all = Stats::default();
        let (mut first, mut second) = (Stats::default(), Stats::default());
        for (i, (f, r0, a, rr, tl)) in rows.iter().enumerate() {
            all.add(3, SegmentKind::FreeRoll, *f as u64, *r0, a, *rr, *tl);
            let half = if i < 60 { &mut first } else { &mut second };
            half.add(3, SegmentKind::FreeRoll, *f as u64, *r0, a, *rr, *tl);
        }
        first.merge(&second);
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * (1.0 + a.abs().max(b.abs()));
        for x in [[0.0; NE], std::array::from_fn(|j| 0.01 * (j as f64 - 4.0))] {
            // Direct: residuals, RMS, lag-1 correlation over consecutive frames.
            let res: Vec<f64> = rows
                .iter()
                .map(|(_, r0, a, rr, tl)| {
                    r0 + (0..NP).map(|j| a[j] * x[j]).sum::<f64>() + rr * x[RR] + tl * x[TL]
                })
                .collect();
            let rms = (res.iter().map(|r| r * r).sum::<f64>() / res.len() as f64).sqrt();
            let (mut num, mut den) = (0.0, 0.0);
            for i in 1..rows.len() {
                if rows[i].0 == rows[i - 1].0 + 1 {
                    num += res[i] * res[i - 1];
                    den += 0.5 * (res[i] * res[i] + res[i - 1] * res[i - 1]);
                }
            }
            let rho = (num / den).clamp(0.0, 0.99);
            let infl = ((1.0 + rho) / (1.0 - rho)).min(60.0);
            for st in [&all, &first] {
                let (r, i) = st.groups[3].stats(&x);
                assert!(close(r, rms), "{r} vs {rms}");
                assert!(close(i, infl), "{i} vs {infl}");
            }
        }
        assert_eq!(all.groups[3].runs, 2);
        assert_eq!(first.groups[3].runs, 2);
    }

    #[test]
    fn fixed_size_inverse_is_the_inverse() {
        let mut a = [[0.0; NE]; NE];
        for i in 0..NE {
            for j in 0..NE {
                a[i][j] = 1.0 / (1.0 + i as f64 + j as f64) + if i == j { 1.0 } else { 0.0 };
            }
        }
        let inv = spd_inverse(&a, NE).unwrap();
        for i in 0..NE {
            for j in 0..NE {
                let p: f64 = (0..NE).map(|k| a[i][k] * inv[k][j]).sum();
                assert!((p - if i == j { 1.0 } else { 0.0 }).abs() < 1e-12);
            }
        }
        a[2][2] = -1.0;
        assert!(spd_inverse(&a, NE).is_none());
    }
}
