//! Real-time self-calibration (issue 9): the offline method of
//! [`super::calibrate`] run recursively, frame by frame, with fixed-size
//! storage, and per configuration.
//!
//! **What it is.** A recursive MAP (prior-weighted least squares), not a
//! Kalman filter: the factors are constants, so a Kalman filter on them
//! would be the same information filter with a zero process noise, and the
//! offline method's re-weighting (each equation group's residual variance
//! and lag-1 autocorrelation, re-estimated over four passes, docs/estimator.md)
//! needs the residuals' second moments, which a Kalman filter does not keep.
//! Instead each configuration accumulates, per equation group, the
//! sufficient statistics of its rows: `sum r0^2`, `sum a r0`, `sum a a^T`
//! and the same lag-1 products over consecutive frames. The residual sum of
//! squares and the lag-1 autocorrelation at any factor values are quadratic
//! forms in them, so the offline [`super::lsq`] fit (passes, prior kept one
//! factor at a time, bounds, covariance with the rolling-resistance error
//! and the fixed factors' prior propagated) is replayed exactly on
//! `NF x NF` arrays: nothing is allocated per frame.
//!
//! **Columns.** As offline, by running the estimator itself with each
//! factor stepped ([`FactorKind::step`]): one [`Estimator`] for the aircraft
//! file as it is, one per factor stepped, one with the factor-covered terms
//! of the uncertainty table set to zero (the calibrated `mu_sigma` adds the
//! factors' posterior covariance instead). Ten estimator steps per frame.
//!
//! **Segments, causally.** The same rules as [`super::segments`], decided
//! on the estimate stream (the estimate of frame `j` emerges one filter
//! delay `h` after its input): airborne (air/ground discrete air, airspeed
//! above [`MIN_AIRBORNE_TAS_MPS`], estimate usable), free roll (on the
//! ground with the estimator's quasi-static load above its gates, ground
//! speed above [`FREE_ROLL_MIN_SPEED_MPS`], no braking from brake pressure /
//! antiskid / wheel slip or, with none of them recorded, the deceleration
//! rule; and, online only, no reverser transit: an engine's recorded thrust
//! changing sign ends the run). A row is committed once the next `h + 1`
//! frames confirm the run (the offline end margin), after the start margin
//! (`h + 1` frames, plus [`FREE_ROLL_SETTLE_S`] on the free roll), and a run
//! counts once it has [`MIN_SEGMENT_S`] of rows: the rows wait in a ring of
//! `h + 2` entries, a run's first rows in a tentative accumulator.
//! Standing segments are not used online (they come after the landing).
//!
//! **Per configuration.** The approach (airborne) rows and the free-roll
//! rows go to separate fits. The approach fit is reported (it tells the
//! operator the file is off) but its lift, drag and trim are not applied to
//! the ground roll: fitted in the flap / approach-alpha / out-of-ground-
//! effect configuration, they do not hold with spoilers, ground effect and
//! alpha near zero. Its configuration-independent factors (thrust scale,
//! accelerometer biases) become the ground fit's prior when the approach
//! identified them separately (posterior correlation with every other
//! factor at most 0.9) and [`OnlineConfig::chain_approach`] is set. The
//! ground roll uses the free-roll fit: at idle thrust the free roll sees
//! `drag - thrust` (and the x bias) along one direction, so the individual
//! factors are split by their priors and what is determined is their
//! combination, the ground-configuration "drag minus idle thrust"
//! correction ([`OnlineReport::ground_correction_n`]), which is what the
//! braking estimate needs: the full covariance goes into `mu_sigma`.
//!
//! **Freeze.** At the first braking frame after touchdown (estimate time:
//! the frame with the brakes on; in input time one filter delay later) the
//! ground fit is solved for the last time and the factors freeze. From that
//! frame on the estimate is the calibrated one; before it the uncalibrated
//! one. The calibrated estimate is formed from the stepped runs: the tyre
//! wrench, the total normal load and the total friction are affine in the
//! factors, so `q(theta) = q0 + sum dq/dtheta_j (theta_j - theta0_j)` is
//! exact for them; the per-gear split of the longitudinal friction (shared
//! in proportion to the loads) is bilinear, so the per-gear loads carry a
//! second-order term (below 1e-5 of mu on the simulator's landings).
//! Validity and the friction-limited decision are the uncalibrated frame's.

// Matrix code on fixed-size arrays: index loops read as the algebra.
#![allow(clippy::needless_range_loop)]

use super::factors::{FactorKind, FactorSet};
use super::lsq::{CalibrationLimits, FactorStatus, NF};
use super::segments::{
    SegmentKind, BRAKE_OFF_FRACTION, DECEL_BRAKE_MARGIN, FREE_ROLL_MAX_SLIP, FREE_ROLL_MIN_SPEED_MPS,
    FREE_ROLL_SETTLE_S, MIN_AIRBORNE_TAS_MPS, MIN_SEGMENT_S,
};
use super::CalibrationConfig;
use crate::aircraft::{Aircraft, MAX_ENGINES};
use crate::estimator::{ConfigError, Estimator, EstimatorConfig};
use crate::sample::{status, Estimate, FdrSample};
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;

/// Equation groups: airborne tyre force x, z, moment y; free roll (as
/// offline, [`super::GROUPS`] without the standing ones).
pub const NG: usize = 4;

/// Status bits that make a frame unusable for calibration (as offline).
const UNUSABLE: u32 = status::WARMING_UP
    | status::INPUT_INVALID
    | status::HELD_IN_WINDOW
    | status::TIME_DISCONTINUITY
    | status::NO_EXTERNAL_AERO;

/// Passes of the fit (as offline).
const PASSES: usize = 4;

/// Posterior correlation above which an identified factor is only "partly
/// identified" (as offline).
const PARTLY_CORRELATION: f64 = 0.9;

/// Settings of the online calibrator.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct OnlineConfig {
    /// Rolling-resistance sigma fraction, pitch-trim prior. The limits are
    /// [`CalibrationLimits::default`]; `use_airborne` false drops the
    /// approach rows (angle of attack not recorded); `apply_pitch_trim` is
    /// moot (the ground roll does not apply the approach's trim).
    pub rolling_resistance_sigma_fraction: f64,
    pub pitch_trim_prior_sigma: f64,
    pub use_airborne: bool,
    /// Let the approach's separately identified configuration-independent
    /// factors (thrust scale, accelerometer biases) be the ground fit's
    /// prior (default true).
    pub chain_approach: bool,
    /// Ground fit: keep the factors that carry the free roll's combination
    /// (drag less idle thrust, x bias) free when the data narrow the
    /// combination, even if none of them is narrowed on its own (default
    /// true). False applies the offline rule factor by factor, which on a
    /// 4 s free roll keeps every factor at its prior.
    pub ground_combination: bool,
}

impl Default for OnlineConfig {
    fn default() -> Self {
        let c = CalibrationConfig::default();
        Self {
            rolling_resistance_sigma_fraction: c.rolling_resistance_sigma_fraction,
            pitch_trim_prior_sigma: c.pitch_trim_prior_sigma,
            use_airborne: c.use_airborne,
            chain_approach: true,
            ground_combination: true,
        }
    }
}

impl OnlineConfig {
    /// The offline settings these correspond to (for comparisons).
    pub fn calibration_config(&self) -> CalibrationConfig {
        CalibrationConfig {
            rolling_resistance_sigma_fraction: self.rolling_resistance_sigma_fraction,
            pitch_trim_prior_sigma: self.pitch_trim_prior_sigma,
            use_airborne: self.use_airborne,
            ..CalibrationConfig::default()
        }
    }
}

/// Where the calibrator is (the FMU adds 0 for "off").
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum OnlineState {
    /// Before the first frame on the ground: approach rows are collected.
    CollectingApproach,
    /// On the ground, brakes off: free-roll rows are collected.
    CollectingFreeRoll,
    /// Brakes applied: the factors are frozen and applied.
    Frozen,
}

impl OnlineState {
    /// 1, 2, 3 (0 is "off" in the FMU).
    pub fn code(self) -> i32 {
        match self {
            OnlineState::CollectingApproach => 1,
            OnlineState::CollectingFreeRoll => 2,
            OnlineState::Frozen => 3,
        }
    }
}

/// Why a factor kept its prior or what limited it (no strings: nothing is
/// allocated per frame; [`FactorReason::describe`] words it).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum FactorReason {
    /// No rows yet in this configuration.
    NoSegment,
    /// Its term is zero in every row (no spoilers, no reverse thrust).
    ZeroTerm,
    /// The data alone determine it to `own_sigma` only, no better than the prior.
    TooLittleInformation { ratio: f64, own_sigma: f64 },
    /// Cannot be told from `partner` (column correlation).
    CannotBeToldFrom {
        ratio: f64,
        #[serde(with = "by_index::kind")]
        partner: FactorKind,
        correlation: f64,
    },
    /// Not narrowed on its own (posterior sigma `ratio` of the prior's), but
    /// part of the combination the free roll determines (drag less idle
    /// thrust and x bias), with `share` of its prior variance: fitted with
    /// it, the prior splitting the combination between the factors.
    InCombination { ratio: f64, share: f64 },
    /// Identified, but only in combination with `partner` (posterior correlation).
    PartlyIdentified {
        #[serde(with = "by_index::kind")]
        partner: FactorKind,
        correlation: f64,
    },
    /// Fitted outside the bounds: fixed at the bound.
    AtBound { fitted: f64, bound: f64 },
}

impl FactorReason {
    pub fn describe(&self) -> String {
        match self {
            FactorReason::NoSegment => "no segment of this configuration yet: prior kept".into(),
            FactorReason::ZeroTerm => super::lsq::ZERO_TERM.into(),
            FactorReason::TooLittleInformation { ratio, own_sigma } => format!(
                "not identified by this flight: prior kept (posterior sigma {ratio:.2} of the prior): the data alone determine it to {own_sigma:.3e} only, no better than the prior"
            ),
            FactorReason::CannotBeToldFrom {
                ratio,
                partner,
                correlation,
            } => format!(
                "not identified by this flight: prior kept (posterior sigma {ratio:.2} of the prior): cannot be told from {} (column correlation {correlation:.3})",
                partner.name()
            ),
            FactorReason::InCombination { ratio, share } => format!(
                "identified in combination only: the free roll determines drag less idle thrust (and x bias) together; this factor's posterior sigma is {ratio:.2} of its prior, it carries {:.0} % of the combination's prior variance and takes its prior-weighted part of the correction",
                100.0 * share
            ),
            FactorReason::PartlyIdentified { partner, correlation } => format!(
                "partly identified: posterior correlation {correlation:.2} with {}, only their combination is determined",
                partner.name()
            ),
            FactorReason::AtBound { fitted, bound } => {
                format!("fitted {fitted:.4} outside the bounds: fixed at {bound}")
            }
        }
    }
}

/// One factor of one configuration.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct OnlineFactor {
    #[serde(with = "by_index::kind")]
    pub kind: FactorKind,
    pub value: f64,
    /// Posterior one sigma (the prior's when kept or at a bound).
    pub sigma: f64,
    /// The prior this configuration's fit used (mean, one sigma).
    pub prior_value: f64,
    pub prior_sigma: f64,
    #[serde(with = "by_index::status")]
    pub status: FactorStatus,
    pub reason: Option<FactorReason>,
    /// The segment kind the data came from (None when the prior is kept).
    #[serde(with = "by_index::segment")]
    pub segment: Option<SegmentKind>,
    /// The prior came from the approach's fit (chained), not the file.
    pub prior_from_approach: bool,
    /// Rows of this configuration's fit (frames; the approach has three
    /// equations per frame).
    pub frames: usize,
}

impl OnlineFactor {
    /// 0 prior kept, 1 identified, 2 identified only in combination
    /// (posterior correlation above 0.9), 3 at a bound.
    pub fn status_code(&self) -> i32 {
        match (self.status, self.reason) {
            (FactorStatus::PriorKept, _) => 0,
            (
                FactorStatus::Identified,
                Some(FactorReason::PartlyIdentified { .. } | FactorReason::InCombination { .. }),
            ) => 2,
            (FactorStatus::Identified, _) => 1,
            (FactorStatus::AtBound, _) => 3,
        }
    }
}

/// One configuration's fit: every factor, the full covariance
/// ([`FactorKind::ALL`] order) and the residual RMS per group.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ConfigFit {
    pub factors: [OnlineFactor; NF],
    pub covariance: [[f64; NF]; NF],
    pub group_rms: [f64; NG],
    pub frames: usize,
    /// Ground fit with the combination rule: the combination's posterior
    /// sigma (data and prior) over its prior sigma (identified at or below
    /// [`CalibrationLimits::max_posterior_prior_ratio`]); NaN otherwise.
    pub combination_ratio: f64,
}

impl ConfigFit {
    pub fn factor(&self, k: FactorKind) -> &OnlineFactor {
        &self.factors[index(k)]
    }
    /// The factor set (kept factors at their prior value).
    pub fn set(&self) -> FactorSet {
        let mut s = FactorSet::default();
        for f in &self.factors {
            s.set(f.kind, f.value);
        }
        s
    }
}

/// What the calibrator reports.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct OnlineReport {
    pub state: OnlineState,
    /// The approach (airborne) configuration: reported, not applied.
    pub approach: ConfigFit,
    /// The ground roll's factors: the free-roll fit (frozen at brake application).
    pub ground: ConfigFit,
    /// The free roll's longitudinal correction at its mean frame,
    /// `sum_j a_j (theta_j - theta0_j)` over the ground factors (N, positive
    /// when the file's drag less thrust was too small: more retarding force
    /// is aerodynamic, less is left for the tyres), and its one sigma from
    /// the full covariance: the "drag minus idle thrust" combination the
    /// free roll determines even when the factors are not separated.
    pub ground_correction_n: f64,
    pub ground_correction_sigma_n: f64,
}

fn index(k: FactorKind) -> usize {
    FactorKind::ALL.iter().position(|x| *x == k).unwrap_or(0)
}

/// Serde of the offline types that are `Serialize` only (the FMU saves the
/// calibrator in its FMU state): by index or code.
mod by_index {
    use super::{FactorKind, FactorStatus, SegmentKind};
    use serde::de::Error;
    use serde::{Deserialize, Deserializer, Serializer};

    pub mod kind {
        use super::*;
        pub fn serialize<S: Serializer>(k: &FactorKind, s: S) -> Result<S::Ok, S::Error> {
            s.serialize_u8(super::super::index(*k) as u8)
        }
        pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<FactorKind, D::Error> {
            let i = u8::deserialize(d)?;
            FactorKind::ALL
                .get(i as usize)
                .copied()
                .ok_or_else(|| D::Error::custom("factor index out of range"))
        }
    }
    pub mod status {
        use super::*;
        const ALL: [FactorStatus; 3] = [
            FactorStatus::PriorKept,
            FactorStatus::Identified,
            FactorStatus::AtBound,
        ];
        pub fn serialize<S: Serializer>(k: &FactorStatus, s: S) -> Result<S::Ok, S::Error> {
            s.serialize_u8(ALL.iter().position(|x| x == k).unwrap_or(0) as u8)
        }
        pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<FactorStatus, D::Error> {
            let i = u8::deserialize(d)?;
            ALL.get(i as usize)
                .copied()
                .ok_or_else(|| D::Error::custom("factor status out of range"))
        }
    }
    pub mod segment {
        use super::*;
        const ALL: [SegmentKind; 3] = [
            SegmentKind::Airborne,
            SegmentKind::FreeRoll,
            SegmentKind::Standing,
        ];
        pub fn serialize<S: Serializer>(k: &Option<SegmentKind>, s: S) -> Result<S::Ok, S::Error> {
            match k {
                Some(k) => s.serialize_some(&(ALL.iter().position(|x| x == k).unwrap_or(0) as u8)),
                None => s.serialize_none(),
            }
        }
        pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Option<SegmentKind>, D::Error> {
            match Option::<u8>::deserialize(d)? {
                None => Ok(None),
                Some(i) => ALL
                    .get(i as usize)
                    .copied()
                    .map(Some)
                    .ok_or_else(|| D::Error::custom("segment kind out of range")),
            }
        }
    }
}

/// Sufficient statistics of one equation group.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
struct GroupStats {
    n: f64,
    s00: f64,
    sa0: [f64; NF],
    saa: [[f64; NF]; NF],
    sa: [f64; NF],
    sar: [f64; NF],
    amax: [f64; NF],
    /// Lag-1 pairs (consecutive frames): sum r0_i r0_j, sum (a_i r0_j + a_j r0_i),
    /// sum a_i a_j^T, and the pair means of the lag-0 terms.
    p00: f64,
    pa0: [f64; NF],
    paa: [[f64; NF]; NF],
    d00: f64,
    da0: [f64; NF],
    daa: [[f64; NF]; NF],
    last: Option<(u64, f64, [f64; NF])>,
}

impl GroupStats {
    fn add(&mut self, frame: u64, r0: f64, a: &[f64; NF], rr_sens: f64) {
        self.n += 1.0;
        self.s00 += r0 * r0;
        for i in 0..NF {
            self.sa0[i] += a[i] * r0;
            self.sa[i] += a[i];
            self.sar[i] += a[i] * rr_sens;
            self.amax[i] = self.amax[i].max(a[i].abs());
            for j in 0..NF {
                self.saa[i][j] += a[i] * a[j];
            }
        }
        if let Some((f, r1, a1)) = self.last {
            if frame == f + 1 {
                self.p00 += r1 * r0;
                self.d00 += 0.5 * (r1 * r1 + r0 * r0);
                for i in 0..NF {
                    self.pa0[i] += a1[i] * r0 + a[i] * r1;
                    self.da0[i] += 0.5 * (a1[i] * r1 + a[i] * r0);
                    for j in 0..NF {
                        self.paa[i][j] += a1[i] * a[j];
                        self.daa[i][j] += 0.5 * (a1[i] * a1[j] + a[i] * a[j]);
                    }
                }
            }
        }
        self.last = Some((frame, r0, *a));
    }

    fn merge(&mut self, o: &GroupStats) {
        if o.n == 0.0 {
            return;
        }
        self.n += o.n;
        self.s00 += o.s00;
        self.p00 += o.p00;
        self.d00 += o.d00;
        for i in 0..NF {
            self.sa0[i] += o.sa0[i];
            self.sa[i] += o.sa[i];
            self.sar[i] += o.sar[i];
            self.amax[i] = self.amax[i].max(o.amax[i]);
            self.pa0[i] += o.pa0[i];
            self.da0[i] += o.da0[i];
            for j in 0..NF {
                self.saa[i][j] += o.saa[i][j];
                self.paa[i][j] += o.paa[i][j];
                self.daa[i][j] += o.daa[i][j];
            }
        }
        self.last = o.last;
    }

    /// RMS residual and correlation inflation at factor offsets `d`.
    fn stats(&self, d: &[f64; NF]) -> (f64, f64) {
        if self.n == 0.0 {
            return (f64::NAN, 1.0);
        }
        let quad = |c: f64, l: &[f64; NF], q: &[[f64; NF]; NF], two: f64| {
            let mut s = c;
            for i in 0..NF {
                s += two * d[i] * l[i];
                for j in 0..NF {
                    s += d[i] * q[i][j] * d[j];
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
        ((ss / self.n).sqrt(), (1.0 + rho) / (1.0 - rho))
    }
}

/// One configuration's accumulated rows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
struct Accumulator {
    groups: [GroupStats; NG],
    frames: usize,
}

impl Accumulator {
    fn merge(&mut self, o: &Accumulator) {
        for g in 0..NG {
            self.groups[g].merge(&o.groups[g]);
        }
        self.frames += o.frames;
    }
}

/// One frame's rows, waiting for the run to confirm it.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct PendingRow {
    frame: u64,
    n: usize,
    group: [usize; 3],
    r0: [f64; 3],
    a: [[f64; NF]; 3],
    rr_sens: f64,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
enum RowKind {
    Air,
    Free,
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct Run {
    kind: RowKind,
    start: u64,
    committed: usize,
}

/// Fixed-size Cholesky inverse of the leading `n x n` block; `None` when
/// not positive definite.
fn spd_inverse(a: &[[f64; NF]; NF], n: usize) -> Option<[[f64; NF]; NF]> {
    let mut l = [[0.0; NF]; NF];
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
    let mut inv = [[0.0; NF]; NF];
    for c in 0..n {
        let mut y = [0.0; NF];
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

#[derive(Clone, Copy, Debug, PartialEq)]
enum FState {
    Free,
    Prior(FactorReason),
    Bound(f64, FactorReason),
}

struct Solved {
    active: [usize; NF],
    n: usize,
    delta: [f64; NF],
    own_sigma: [f64; NF],
    /// The data-and-prior inverse over the active factors (position order).
    own: [[f64; NF]; NF],
    cov: [[f64; NF]; NF],
}

/// The prior of one configuration's fit: mean offset from the identity and
/// one sigma per factor.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Prior {
    mean: [f64; NF],
    sigma: [f64; NF],
}

fn normal(acc: &Accumulator, w: &[f64; NG], d: &[f64; NF]) -> ([[f64; NF]; NF], [f64; NF], [f64; NF]) {
    let mut nm = [[0.0; NF]; NF];
    let mut b = [0.0; NF];
    let mut brr = [0.0; NF];
    for (g, st) in acc.groups.iter().enumerate() {
        if st.n == 0.0 {
            continue;
        }
        let wg = w[g];
        for i in 0..NF {
            // b_i = -sum w a_i (r0 + a . d)
            let mut ad = 0.0;
            for j in 0..NF {
                nm[i][j] += wg * st.saa[i][j];
                ad += st.saa[i][j] * d[j];
            }
            b[i] -= wg * (st.sa0[i] + ad);
            brr[i] += wg * st.sar[i];
        }
    }
    (nm, b, brr)
}

fn solve(acc: &Accumulator, w: &[f64; NG], d: &[f64; NF], state: &[FState; NF], prior: &Prior) -> Solved {
    let (nm, b, brr) = normal(acc, w, d);
    let mut active = [0usize; NF];
    let mut n = 0;
    let mut fixed = [0usize; NF];
    let mut nx = 0;
    for j in 0..NF {
        if state[j] == FState::Free {
            active[n] = j;
            n += 1;
        } else {
            fixed[nx] = j;
            nx += 1;
        }
    }
    let var = |j: usize| prior.sigma[j] * prior.sigma[j];
    let mut cov = [[0.0; NF]; NF];
    for &x in &fixed[..nx] {
        cov[x][x] = var(x);
    }
    let mut out = Solved {
        active,
        n,
        delta: [0.0; NF],
        own_sigma: [0.0; NF],
        own: [[0.0; NF]; NF],
        cov,
    };
    if n == 0 {
        return out;
    }
    let mut a = [[0.0; NF]; NF];
    for p in 0..n {
        for q in 0..n {
            a[p][q] = nm[active[p]][active[q]];
        }
        a[p][p] += 1.0 / var(active[p]);
    }
    let inv = spd_inverse(&a, n).unwrap_or([[0.0; NF]; NF]);
    out.own = inv;
    // MAP with prior mean m: (N + P) delta = b + P m (b at the current offsets d,
    // which hold zero for the free factors).
    let mut rhs = [0.0; NF];
    for p in 0..n {
        let j = active[p];
        rhs[p] = b[j] + prior.mean[j] / var(j);
    }
    let mut drr = [0.0; NF];
    for p in 0..n {
        for q in 0..n {
            out.delta[p] += inv[p][q] * rhs[q];
            drr[p] += inv[p][q] * brr[active[q]];
        }
        out.own_sigma[p] = inv[p][p].max(0.0).sqrt();
    }
    // G = A^-1 N_fx.
    let mut g = [[0.0; NF]; NF];
    for p in 0..n {
        for (q, &x) in fixed[..nx].iter().enumerate() {
            for r in 0..n {
                g[p][q] += inv[p][r] * nm[active[r]][x];
            }
        }
    }
    for p in 0..n {
        for q in 0..n {
            let mut c = inv[p][q] + drr[p] * drr[q];
            for (k, &x) in fixed[..nx].iter().enumerate() {
                c += g[p][k] * var(x) * g[q][k];
            }
            out.cov[active[p]][active[q]] = c;
        }
        for (k, &x) in fixed[..nx].iter().enumerate() {
            let c = -g[p][k] * var(x);
            out.cov[active[p]][x] = c;
            out.cov[x][active[p]] = c;
        }
    }
    out
}

fn not_identified(nm: &[[f64; NF]; NF], s: &Solved, j: usize, prior: f64, ratio: f64) -> FactorReason {
    let own = 1.0 / nm[j][j].sqrt();
    if !own.is_finite() || own > prior {
        return FactorReason::TooLittleInformation {
            ratio,
            own_sigma: own,
        };
    }
    let partner = s.active[..s.n]
        .iter()
        .filter(|&&i| i != j)
        .map(|&i| (i, nm[i][j] / (nm[i][i] * nm[j][j]).sqrt()))
        .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()));
    match partner {
        Some((i, r)) => FactorReason::CannotBeToldFrom {
            ratio,
            partner: FactorKind::ALL[i],
            correlation: r,
        },
        None => FactorReason::TooLittleInformation {
            ratio,
            own_sigma: own,
        },
    }
}

/// A factor carrying less than this share of the combination's prior
/// variance is not kept free for the combination's sake (as the offline
/// attribution's 5 %).
const COMBINATION_MIN_SHARE: f64 = 0.05;

/// The combination `c . delta` over the active factors: its posterior sigma
/// (data and prior) over its prior sigma, and each active factor's share of
/// its prior variance `c_j^2 sigma_j^2 / sum`.
fn combination_shares(c: &[f64; NF], s: &Solved, prior: &Prior) -> (f64, [f64; NF]) {
    let mut share = [0.0; NF];
    let mut v0 = 0.0;
    for p in 0..s.n {
        let j = s.active[p];
        share[p] = (c[j] * prior.sigma[j]).powi(2);
        v0 += share[p];
    }
    if v0 <= 0.0 {
        return (f64::INFINITY, share);
    }
    for x in share.iter_mut() {
        *x /= v0;
    }
    // Posterior variance of c . delta from data and prior alone (as the
    // factors' own sigmas: what the flight narrowed, before the rolling
    // resistance's error and the fixed factors are propagated).
    let mut v = 0.0;
    for p in 0..s.n {
        for q in 0..s.n {
            v += c[s.active[p]] * s.own[p][q] * c[s.active[q]];
        }
    }
    ((v.max(0.0) / v0).sqrt(), share)
}

/// The offline [`super::lsq::fit`] on sufficient statistics.
#[allow(clippy::too_many_arguments)]
fn fit(
    acc: &Accumulator,
    prior: &Prior,
    limits: &CalibrationLimits,
    weight_n: f64,
    chord_m: f64,
    segment: SegmentKind,
    chained: &[bool; NF],
    combination: Option<&[f64; NF]>,
) -> ConfigFit {
    let mut state = [FState::Free; NF];
    let rows = acc.groups.iter().map(|g| g.n).sum::<f64>();
    for (j, st) in state.iter_mut().enumerate() {
        let amax = acc.groups.iter().map(|g| g.amax[j]).fold(0.0, f64::max);
        if amax < 1e-9 * weight_n {
            *st = FState::Prior(if rows == 0.0 {
                FactorReason::NoSegment
            } else {
                FactorReason::ZeroTerm
            });
        }
    }
    let structural = state;
    let mut sg = [0.01 * weight_n; NG];
    sg[2] *= chord_m;
    let mut infl = [1.0; NG];
    let mut last: Option<Solved> = None;
    let mut rms = [f64::NAN; NG];
    let offsets = |state: &[FState; NF]| {
        let mut d = [0.0; NF];
        for j in 0..NF {
            d[j] = match state[j] {
                FState::Free => 0.0,
                FState::Prior(_) => prior.mean[j],
                FState::Bound(v, _) => v - FactorKind::ALL[j].identity(),
            };
        }
        d
    };
    let full = |s: &Solved, d: &[f64; NF]| {
        let mut x = *d;
        for p in 0..s.n {
            x[s.active[p]] += s.delta[p];
        }
        x
    };
    let group_stats = |x: &[f64; NF]| {
        let mut r = [f64::NAN; NG];
        let mut i = [1.0; NG];
        for g in 0..NG {
            (r[g], i[g]) = acc.groups[g].stats(x);
        }
        (r, i)
    };
    let mut final_shares = None;
    let mut pass_ratio = f64::NAN;
    for pass in 0..PASSES {
        if pass > 0 {
            state = structural;
        }
        let w: [f64; NG] = std::array::from_fn(|g| 1.0 / (sg[g] * sg[g] * infl[g]));
        let mut pass_stats = None;
        let mut first_solve = true;
        // At most 2 NF refits: each one fixes a factor.
        for _ in 0..=2 * NF {
            let d = offsets(&state);
            let s = solve(acc, &w, &d, &state, prior);
            // With a combination direction (the free roll's mean column):
            // when the data narrow the combination, the factors that carry
            // it stay free even if none is narrowed on its own.
            let shares = combination.map(|c| combination_shares(c, &s, prior));
            if first_solve {
                // The combination with every factor that has a term free.
                pass_ratio = shares.map_or(f64::NAN, |(r, _)| r);
                first_solve = false;
            }
            let protected = |p: usize| {
                shares.is_some_and(|(ratio, share)| {
                    ratio <= limits.max_posterior_prior_ratio && share[p] >= COMBINATION_MIN_SHARE
                })
            };
            let worst = (0..s.n)
                .filter(|&p| !protected(p))
                .map(|p| (p, s.own_sigma[p] / prior.sigma[s.active[p]]))
                .max_by(|a, b| a.1.total_cmp(&b.1));
            if let Some((p, ratio)) = worst {
                if ratio > limits.max_posterior_prior_ratio {
                    let j = s.active[p];
                    let (nm, _, _) = normal(acc, &w, &d);
                    state[j] = FState::Prior(not_identified(&nm, &s, j, prior.sigma[j], ratio));
                    continue;
                }
            }
            let x = full(&s, &d);
            if pass_stats.is_none() {
                pass_stats = Some(group_stats(&x));
            }
            let out = (0..s.n)
                .filter_map(|p| {
                    let k = FactorKind::ALL[s.active[p]];
                    let v = k.identity() + s.delta[p];
                    let [lo, hi] = limits.bounds(k);
                    let excess = (lo - v).max(v - hi);
                    (excess > 0.0).then_some((p, v.clamp(lo, hi), v, excess / (hi - lo)))
                })
                .max_by(|a, b| a.3.total_cmp(&b.3));
            if let Some((p, b, v, _)) = out {
                state[s.active[p]] = FState::Bound(b, FactorReason::AtBound { fitted: v, bound: b });
                continue;
            }
            rms = group_stats(&x).0;
            final_shares = shares;
            let (r, i) = pass_stats.unwrap_or((rms, infl));
            if pass + 1 < PASSES {
                for g in 0..NG {
                    if r[g].is_finite() && r[g] > 0.0 {
                        sg[g] = r[g].max(1e-3 * sg[g]);
                    }
                }
                infl = i;
            }
            last = Some(s);
            break;
        }
    }
    let mut covariance = [[0.0; NF]; NF];
    match &last {
        Some(s) => covariance = s.cov,
        None => {
            for (j, row) in covariance.iter_mut().enumerate() {
                row[j] = prior.sigma[j] * prior.sigma[j];
            }
        }
    }
    let factors = std::array::from_fn(|j| {
        let k = FactorKind::ALL[j];
        let prior_value = k.identity() + prior.mean[j];
        let mut f = OnlineFactor {
            kind: k,
            value: prior_value,
            sigma: prior.sigma[j],
            prior_value,
            prior_sigma: prior.sigma[j],
            status: FactorStatus::PriorKept,
            reason: None,
            segment: None,
            prior_from_approach: chained[j],
            frames: acc.frames,
        };
        let fitted = last
            .as_ref()
            .and_then(|s| s.active[..s.n].iter().position(|&a| a == j).map(|p| s.delta[p]));
        match (state[j], fitted) {
            (FState::Free, Some(dv)) => {
                f.value = k.identity() + dv;
                f.sigma = covariance[j][j].max(0.0).sqrt();
                f.status = FactorStatus::Identified;
                f.segment = Some(segment);
                // What the flight narrowed (data and prior alone, the
                // pruning's measure), not the propagated posterior sigma.
                let own = last.as_ref().and_then(|s| {
                    s.active[..s.n].iter().position(|&a| a == j).map(|p| {
                        (
                            s.own_sigma[p] / prior.sigma[j],
                            final_shares.map_or(0.0, |(_, sh)| sh[p]),
                        )
                    })
                });
                if let (Some(_), Some((ratio, share))) = (combination, own) {
                    if ratio > limits.max_posterior_prior_ratio {
                        // Free only as part of the combination.
                        f.reason = Some(FactorReason::InCombination { ratio, share });
                        return f;
                    }
                }
                let partner = (0..NF)
                    .filter(|&i| i != j && covariance[i][i] > 0.0 && covariance[j][j] > 0.0)
                    .map(|i| (i, covariance[i][j] / (covariance[i][i] * covariance[j][j]).sqrt()))
                    .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()));
                if let Some((i, c)) = partner.filter(|p| p.1.abs() > PARTLY_CORRELATION) {
                    f.reason = Some(FactorReason::PartlyIdentified {
                        partner: FactorKind::ALL[i],
                        correlation: c,
                    });
                }
            }
            (FState::Bound(v, why), _) => {
                f.value = v;
                f.status = FactorStatus::AtBound;
                f.reason = Some(why);
                f.segment = Some(segment);
            }
            (FState::Prior(why), _) => f.reason = Some(why),
            (FState::Free, None) => f.reason = Some(FactorReason::NoSegment),
        }
        f
    });
    ConfigFit {
        factors,
        covariance,
        group_rms: rms,
        frames: acc.frames,
        combination_ratio: pass_ratio,
    }
}

/// The prior one sigma of every factor from the aircraft file (as offline).
fn file_prior_sigmas(ac: &Aircraft, pitch_trim_prior_sigma: f64) -> [f64; NF] {
    let u = &ac.uncertainty;
    FactorKind::ALL.map(|k| {
        let s = match k {
            FactorKind::LiftScale => u.lift_fraction(),
            FactorKind::DragScale | FactorKind::GroundDragScale => u.drag_fraction(),
            FactorKind::ThrustScale | FactorKind::ReverseThrustScale => u.thrust_fraction,
            FactorKind::AccelBiasX | FactorKind::AccelBiasZ => u.specific_force_bias_mps2,
            FactorKind::PitchTrim => pitch_trim_prior_sigma,
        };
        if s.is_finite() {
            s.max(1e-9)
        } else {
            1e-9
        }
    })
}

/// The factors that do not depend on the configuration: identified on the
/// approach, they are the ground fit's prior.
const CONFIGURATION_INDEPENDENT: [FactorKind; 3] = [
    FactorKind::ThrustScale,
    FactorKind::AccelBiasX,
    FactorKind::AccelBiasZ,
];

/// The real-time calibrator with its estimators.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct OnlineCalibrator {
    config: OnlineConfig,
    /// The aircraft file as it is.
    prior: Estimator,
    /// The file with the factor-covered uncertainty terms zero.
    sigma_base: Estimator,
    /// One per [`FactorKind::ALL`], that factor stepped.
    stepped: Vec<Estimator>,
    /// The raw samples whose estimates have not emerged yet (newest last).
    /// With a flag: an engine's thrust changed sign at this frame.
    inputs: VecDeque<(FdrSample, bool)>,
    ring: VecDeque<PendingRow>,
    delay: usize,
    margin: u64,
    settle: u64,
    min_frames: usize,
    weight_n: f64,
    chord_m: f64,
    rr: [(f64, f64); 3],
    rr_mean: f64,
    max_brake_pressure_pa: f64,
    file_prior: [f64; NF],
    state: OnlineState,
    /// Estimate frames seen.
    frame: u64,
    run: Option<Run>,
    tentative: Accumulator,
    approach: Accumulator,
    ground: Accumulator,
    evidence_seen: bool,
    braked: bool,
    last_thrust_negative: Option<[bool; MAX_ENGINES]>,
    report: OnlineReport,
    /// Rows were committed since the last solve.
    dirty: bool,
}

impl OnlineCalibrator {
    pub fn new(
        aircraft: Aircraft,
        config: EstimatorConfig,
        online: OnlineConfig,
    ) -> Result<Self, ConfigError> {
        let prior = Estimator::new(aircraft.clone(), config.clone())?;
        let mut zeroed = aircraft.clone();
        {
            let u = &mut zeroed.uncertainty;
            if !config.use_external_aero {
                u.lift_fraction = Some(0.0);
                u.drag_fraction = Some(0.0);
            }
            u.thrust_fraction = 0.0;
            u.specific_force_bias_mps2 = 0.0;
        }
        let sigma_base = Estimator::new(zeroed, config.clone())?;
        let mut stepped = Vec::with_capacity(NF);
        for k in FactorKind::ALL {
            let mut set = FactorSet::default();
            set.set(k, k.identity() + k.step());
            stepped.push(Estimator::new(set.apply_to_aircraft(&aircraft), config.clone())?);
        }
        let window = config.window_samples()?;
        let dt = config.sample_interval_s;
        let delay = prior.delay_samples();
        let g = &aircraft.gear;
        let rr = [&g.nose, &g.left, &g.right]
            .map(|l| (l.tyre.rolling_resistance, l.tyre.rolling_resistance_per_mps));
        let file_prior = file_prior_sigmas(&aircraft, online.pitch_trim_prior_sigma);
        let empty = fit(
            &Accumulator::default(),
            &Prior {
                mean: [0.0; NF],
                sigma: file_prior,
            },
            &CalibrationLimits::default(),
            1.0,
            1.0,
            SegmentKind::Airborne,
            &[false; NF],
            None,
        );
        Ok(Self {
            inputs: VecDeque::with_capacity(delay + 2),
            ring: VecDeque::with_capacity(window / 2 + 3),
            delay,
            margin: (window / 2 + 1) as u64,
            settle: (FREE_ROLL_SETTLE_S / dt).ceil() as u64,
            min_frames: ((MIN_SEGMENT_S / dt).ceil() as usize).max(window / 2 + 1),
            weight_n: aircraft.mass.mass_kg * crate::G0_MPS2,
            chord_m: aircraft.geometry.mean_chord_m,
            rr_mean: (rr[0].0 + rr[1].0 + rr[2].0) / 3.0,
            rr,
            max_brake_pressure_pa: config.max_brake_pressure_pa,
            file_prior,
            state: OnlineState::CollectingApproach,
            frame: 0,
            run: None,
            tentative: Accumulator::default(),
            approach: Accumulator::default(),
            ground: Accumulator::default(),
            evidence_seen: false,
            braked: false,
            last_thrust_negative: None,
            report: OnlineReport {
                state: OnlineState::CollectingApproach,
                approach: empty,
                ground: empty,
                ground_correction_n: 0.0,
                ground_correction_sigma_n: 0.0,
            },
            dirty: false,
            config: online,
            prior,
            sigma_base,
            stepped,
        })
    }

    pub fn report(&self) -> &OnlineReport {
        &self.report
    }
    pub fn state(&self) -> OnlineState {
        self.state
    }
    pub fn estimator(&self) -> &Estimator {
        &self.prior
    }

    /// Check a calibrator restored from bytes (as [`Estimator::check_restored`]).
    pub fn check_restored(&self) -> Result<(), ConfigError> {
        let bad = || ConfigError::Invalid {
            field: "state",
            value: "restored online calibrator".into(),
            reason: "its internal state does not match its aircraft and settings",
        };
        self.prior.check_restored()?;
        self.sigma_base.check_restored()?;
        if self.stepped.len() != NF || self.delay != self.prior.delay_samples() {
            return Err(bad());
        }
        for e in &self.stepped {
            e.check_restored()?;
        }
        if self.inputs.len() > self.delay + 1 || self.ring.len() > self.margin as usize + 2 {
            return Err(bad());
        }
        Ok(())
    }

    /// Restore the buffer capacity the step relies on (a clone or a
    /// deserialized copy may have less), so that no step allocates.
    pub fn reserve(&mut self) {
        self.inputs
            .reserve((self.delay + 2).saturating_sub(self.inputs.len()));
        self.ring
            .reserve((self.margin as usize + 3).saturating_sub(self.ring.len()));
    }

    fn braking(&self, s: &FdrSample) -> bool {
        let bp = s
            .brake_pressure_pa
            .is_some_and(|b| b[0].max(b[1]) > BRAKE_OFF_FRACTION * self.max_brake_pressure_pa);
        let skid = s.antiskid_active == Some(true);
        let slip = s.main_wheel_speed_mps.is_some_and(|w| {
            s.ground_speed_mps > FREE_ROLL_MIN_SPEED_MPS
                && w.iter()
                    .any(|v| (s.ground_speed_mps - v) / s.ground_speed_mps > FREE_ROLL_MAX_SLIP)
        });
        bp || skid || slip
    }

    fn free_quantity(&self, gs: f64, e: &Estimate) -> (f64, f64) {
        let resist: f64 = (0..3)
            .map(|i| (self.rr[i].0 + self.rr[i].1 * gs) * e.gear[i].normal_load_n)
            .sum();
        (e.longitudinal_friction_n - resist, resist)
    }

    /// One recorder frame: returns the estimate of the frame one filter
    /// delay back, calibrated once frozen, uncalibrated before.
    pub fn step(&mut self, s: &FdrSample) -> Estimate {
        let e0 = self.prior.step(s);
        let base = self.sigma_base.step(s);
        let mut es = [Estimate::default(); NF];
        for (j, k) in FactorKind::ALL.iter().enumerate() {
            let mut set = FactorSet::default();
            set.set(*k, k.identity() + k.step());
            es[j] = self.stepped[j].step(&set.apply_to_sample(s));
        }
        // Reverser transit from the raw input stream.
        let neg: [bool; MAX_ENGINES] = std::array::from_fn(|i| s.net_thrust_n[i] < 0.0);
        let transit = self.last_thrust_negative.is_some_and(|l| l != neg);
        self.last_thrust_negative = Some(neg);
        self.inputs.push_back((*s, transit));
        if self.inputs.len() > self.delay + 1 {
            self.inputs.pop_front();
        }
        if self.inputs.len() < self.delay + 1 {
            return e0;
        }
        let Some((frame_in, transit)) = self.inputs.front().copied() else {
            return e0;
        };
        if self.state != OnlineState::Frozen {
            self.observe(&frame_in, transit, &e0, &es);
        }
        if self.state == OnlineState::Frozen {
            self.calibrated(&e0, &base, &es)
        } else {
            e0
        }
    }

    fn observe(&mut self, s: &FdrSample, transit: bool, e0: &Estimate, es: &[Estimate; NF]) {
        let i = self.frame;
        self.frame += 1;
        let same_frame = s.time_s == e0.time_s;
        let seen = same_frame && e0.status & status::WARMING_UP == 0;
        let usable = same_frame && e0.status & UNUSABLE == 0;
        let loaded =
            s.on_ground != Some(false) && e0.status & (status::LOW_TOTAL_LOAD | status::AIRBORNE) == 0;
        let evidence =
            s.brake_pressure_pa.is_some() || s.antiskid_active.is_some() || s.main_wheel_speed_mps.is_some();
        self.evidence_seen |= evidence;
        let mut braking = self.braking(s);
        if !self.evidence_seen {
            if !loaded {
                self.braked = false;
            }
            if e0.valid && e0.mu_longitudinal > self.rr_mean + DECEL_BRAKE_MARGIN {
                self.braked = true;
            }
            braking |= self.braked;
        }
        let air = self.config.use_airborne
            && usable
            && s.on_ground == Some(false)
            && s.true_airspeed_mps > MIN_AIRBORNE_TAS_MPS;
        let free = usable && loaded && s.ground_speed_mps > FREE_ROLL_MIN_SPEED_MPS && !braking && !transit;
        let kind = if air {
            Some(RowKind::Air)
        } else if free {
            Some(RowKind::Free)
        } else {
            None
        };
        if self.run.map(|r| r.kind) != kind {
            self.ring.clear();
            self.tentative = Accumulator::default();
            self.run = kind.map(|kind| Run {
                kind,
                start: i,
                committed: 0,
            });
        }
        if let Some(kind) = kind {
            let row = match kind {
                RowKind::Air => {
                    let q = |e: &Estimate| {
                        [
                            e.tyre_force_body_n.x(),
                            e.tyre_force_body_n.z(),
                            e.tyre_moment_body_n_m.y(),
                        ]
                    };
                    let q0 = q(e0);
                    let mut a = [[0.0; NF]; 3];
                    for (j, k) in FactorKind::ALL.iter().enumerate() {
                        let qj = q(&es[j]);
                        for c in 0..3 {
                            a[c][j] = (qj[c] - q0[c]) / k.step();
                        }
                    }
                    PendingRow {
                        frame: i,
                        n: 3,
                        group: [0, 1, 2],
                        r0: q0,
                        a,
                        rr_sens: 0.0,
                    }
                }
                RowKind::Free => {
                    let gs = s.ground_speed_mps;
                    let (q0, resist) = self.free_quantity(gs, e0);
                    let mut a = [[0.0; NF]; 3];
                    for (j, k) in FactorKind::ALL.iter().enumerate() {
                        a[0][j] = (self.free_quantity(gs, &es[j]).0 - q0) / k.step();
                    }
                    PendingRow {
                        frame: i,
                        n: 1,
                        group: [3, 3, 3],
                        r0: [q0, 0.0, 0.0],
                        a,
                        rr_sens: -resist * self.config.rolling_resistance_sigma_fraction,
                    }
                }
            };
            self.ring.push_back(row);
            if self.commit(i) {
                self.dirty = true;
            }
        }
        // Configuration changes.
        match self.state {
            OnlineState::CollectingApproach if seen && loaded => {
                self.state = OnlineState::CollectingFreeRoll;
                if braking {
                    self.freeze();
                }
            }
            OnlineState::CollectingFreeRoll if seen && loaded && braking => self.freeze(),
            _ => {}
        }
        if self.state != OnlineState::Frozen && self.dirty {
            self.solve_all();
            self.dirty = false;
        }
        self.report.state = self.state;
    }

    /// Commit the rows the run now confirms (frame `i` is the newest);
    /// true when a configuration's accumulator changed.
    fn commit(&mut self, i: u64) -> bool {
        let Some(mut run) = self.run else { return false };
        let mut changed = false;
        let lead = match run.kind {
            RowKind::Air => 0,
            RowKind::Free => self.settle,
        };
        while let Some(row) = self.ring.front().copied() {
            if row.frame + self.margin > i {
                break;
            }
            self.ring.pop_front();
            if row.frame < run.start + self.margin + lead {
                continue;
            }
            let direct = run.committed >= self.min_frames;
            {
                let acc = if direct {
                    match run.kind {
                        RowKind::Air => &mut self.approach,
                        RowKind::Free => &mut self.ground,
                    }
                } else {
                    &mut self.tentative
                };
                for c in 0..row.n {
                    acc.groups[row.group[c]].add(row.frame, row.r0[c], &row.a[c], row.rr_sens);
                }
                acc.frames += 1;
            }
            changed |= direct;
            run.committed += 1;
            if run.committed == self.min_frames {
                let t = self.tentative;
                match run.kind {
                    RowKind::Air => self.approach.merge(&t),
                    RowKind::Free => self.ground.merge(&t),
                }
                self.tentative = Accumulator::default();
                changed = true;
            }
        }
        self.run = Some(run);
        changed
    }

    fn file_prior(&self) -> Prior {
        Prior {
            mean: [0.0; NF],
            sigma: self.file_prior,
        }
    }

    fn solve_all(&mut self) {
        let approach = fit(
            &self.approach,
            &self.file_prior(),
            &CalibrationLimits::default(),
            self.weight_n,
            self.chord_m,
            SegmentKind::Airborne,
            &[false; NF],
            None,
        );
        let mut prior = self.file_prior();
        let mut chained = [false; NF];
        if self.config.chain_approach {
            for k in CONFIGURATION_INDEPENDENT {
                let f = approach.factor(k);
                if f.status_code() == 1 {
                    let j = index(k);
                    prior.mean[j] = f.value - k.identity();
                    prior.sigma[j] = f.sigma.max(1e-9);
                    chained[j] = true;
                }
            }
        }
        // The combination at the free roll's mean frame.
        let n = self.ground.groups[3].n;
        let mean_a: [f64; NF] = std::array::from_fn(|j| {
            if n > 0.0 {
                self.ground.groups[3].sa[j] / n
            } else {
                0.0
            }
        });
        let ground = fit(
            &self.ground,
            &prior,
            &CalibrationLimits::default(),
            self.weight_n,
            self.chord_m,
            SegmentKind::FreeRoll,
            &chained,
            self.config.ground_combination.then_some(&mean_a),
        );
        let (mut corr, mut var) = (0.0, 0.0);
        if n > 0.0 {
            let a = mean_a;
            for i in 0..NF {
                corr += a[i] * (ground.factors[i].value - ground.factors[i].prior_value);
                for j in 0..NF {
                    var += a[i] * ground.covariance[i][j] * a[j];
                }
            }
            // The residual is (tyre force less rolling resistance); the
            // correction of drag less thrust is minus its change.
            corr = -corr;
        }
        self.report.approach = approach;
        self.report.ground = ground;
        self.report.ground_correction_n = corr;
        self.report.ground_correction_sigma_n = var.max(0.0).sqrt();
    }

    fn freeze(&mut self) {
        self.ring.clear();
        self.tentative = Accumulator::default();
        self.run = None;
        self.solve_all();
        self.state = OnlineState::Frozen;
    }

    /// The calibrated estimate from the stepped runs (see the module doc).
    fn calibrated(&self, e0: &Estimate, base: &Estimate, es: &[Estimate; NF]) -> Estimate {
        let g = &self.report.ground;
        let mut out = *e0;
        if !e0.valid {
            return out;
        }
        let mut d = [0.0; NF];
        let mut step = [0.0; NF];
        for (j, k) in FactorKind::ALL.iter().enumerate() {
            d[j] = g.factors[j].value - k.identity();
            step[j] = k.step();
        }
        let lin = |f: &dyn Fn(&Estimate) -> f64| {
            let q0 = f(e0);
            let mut q = q0;
            for j in 0..NF {
                q += (f(&es[j]) - q0) / step[j] * d[j];
            }
            q
        };
        let col = |f: &dyn Fn(&Estimate) -> f64, j: usize| (f(&es[j]) - f(e0)) / step[j];
        for gi in 0..3 {
            out.gear[gi].normal_load_n = lin(&|e: &Estimate| e.gear[gi].normal_load_n);
            out.gear[gi].longitudinal_friction_n = lin(&|e: &Estimate| e.gear[gi].longitudinal_friction_n);
            out.gear[gi].lateral_friction_n = lin(&|e: &Estimate| e.gear[gi].lateral_friction_n);
            let fx = lin(&|e: &Estimate| e.gear[gi].force_runway_n.x());
            let fy = lin(&|e: &Estimate| e.gear[gi].force_runway_n.y());
            let fz = lin(&|e: &Estimate| e.gear[gi].force_runway_n.z());
            out.gear[gi].force_runway_n = crate::frames::Vec3::new(fx, fy, fz);
        }
        let total = |e: &Estimate| e.total_normal_load_n;
        let long = |e: &Estimate| e.longitudinal_friction_n;
        let lat = |e: &Estimate| e.lateral_friction_n;
        let nose = |e: &Estimate| e.gear[0].normal_load_n;
        let main = |e: &Estimate| e.gear[1].normal_load_n + e.gear[2].normal_load_n;
        out.total_normal_load_n = lin(&total);
        out.longitudinal_friction_n = lin(&long);
        out.lateral_friction_n = lin(&lat);
        let tf = |c: usize| move |e: &Estimate| e.tyre_force_body_n.to_array()[c];
        let tm = |c: usize| move |e: &Estimate| e.tyre_moment_body_n_m.to_array()[c];
        out.tyre_force_body_n = crate::frames::Vec3::new(lin(&tf(0)), lin(&tf(1)), lin(&tf(2)));
        out.tyre_moment_body_n_m = crate::frames::Vec3::new(lin(&tm(0)), lin(&tm(1)), lin(&tm(2)));
        // The nose rolling-resistance coefficient the frame used.
        let n0 = nose(e0);
        let c_rr = if n0.abs() > 1.0 {
            (long(e0) - e0.mu_braking * main(e0)) / n0
        } else {
            self.rr[0].0
        };
        let (nt, lg, mn, ns) = (
            out.total_normal_load_n,
            out.longitudinal_friction_n,
            lin(&main),
            lin(&nose),
        );
        if !(nt.abs() > 1.0 && mn.abs() > 1.0) {
            return out;
        }
        let (mu, mu_lat, mu_b) = (lg / nt, out.lateral_friction_n / nt, (lg - c_rr * ns) / mn);
        if !(mu.is_finite() && mu_lat.is_finite() && mu_b.is_finite()) {
            // A stepped run without a finite estimate: the uncalibrated frame.
            return *e0;
        }
        out.mu_longitudinal = mu;
        out.mu_lateral = mu_lat;
        out.mu_braking = mu_b;
        // J C J^T with the frozen covariance; J at the calibrated point.
        let mut jm = [0.0; NF];
        let mut jb = [0.0; NF];
        for j in 0..NF {
            let (dl, dn, dm, dns) = (col(&long, j), col(&total, j), col(&main, j), col(&nose, j));
            jm[j] = (dl - out.mu_longitudinal * dn) / nt;
            jb[j] = (dl - c_rr * dns - out.mu_braking * dm) / mn;
        }
        let (mut v0, mut v1) = (0.0, 0.0);
        for i in 0..NF {
            for j in 0..NF {
                v0 += jm[i] * g.covariance[i][j] * jm[j];
                v1 += jb[i] * g.covariance[i][j] * jb[j];
            }
        }
        if v0.is_finite() {
            out.mu_longitudinal_sigma = (base.mu_longitudinal_sigma.powi(2) + v0.max(0.0)).sqrt();
        }
        if v1.is_finite() {
            out.mu_braking_sigma = (base.mu_braking_sigma.powi(2) + v1.max(0.0)).sqrt();
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::super::lsq::{self, Row};
    use super::*;

    const PRIOR: [f64; NF] = [0.05, 0.05, 0.05, 0.02, 0.02, 0.02, 0.02, 0.02];

    /// Rows whose residual vanishes at `truth`, with a slow (autocorrelated)
    /// deterministic disturbance of `noise` N.
    fn rows(
        truth: &[f64; NF],
        columns: impl Fn(usize, usize) -> [f64; NF],
        groups: &[usize],
        n: usize,
        noise: f64,
    ) -> Vec<Row> {
        let mut out = Vec::new();
        for k in 0..n {
            for &g in groups {
                let a = columns(k, g);
                let r0 = -(0..NF)
                    .map(|j| a[j] * (truth[j] - FactorKind::ALL[j].identity()))
                    .sum::<f64>()
                    + noise * ((k as f64 * 0.31 + g as f64).sin() + 0.5 * (k as f64 * 2.39996).sin());
                out.push(Row {
                    group: g,
                    kind: if g == 3 {
                        SegmentKind::FreeRoll
                    } else {
                        SegmentKind::Airborne
                    },
                    frame: k,
                    r0,
                    a: std::array::from_fn(|j| if j < NF { a[j] } else { 0.0 }),
                    rr_sens: if g == 3 { 150.0 } else { 0.0 },
                });
            }
        }
        out
    }

    fn accumulate(rows: &[Row]) -> Accumulator {
        let mut acc = Accumulator::default();
        let mut last = usize::MAX;
        for r in rows {
            let a: [f64; NF] = std::array::from_fn(|j| r.a[j]);
            acc.groups[r.group].add(r.frame as u64, r.r0, &a, r.rr_sens);
            if r.frame != last {
                acc.frames += 1;
                last = r.frame;
            }
        }
        acc
    }

    fn file_prior() -> Prior {
        Prior {
            mean: [0.0; NF],
            sigma: PRIOR,
        }
    }

    fn assert_same(rows: &[Row], prior: &[f64; NF]) {
        let limits = CalibrationLimits::default();
        let wide: [f64; lsq::NP] = std::array::from_fn(|j| if j < NF { prior[j] } else { 0.05 });
        let off = lsq::fit(rows, &[], 60_000.0, 2.0, &limits, &wide);
        let p = Prior {
            mean: [0.0; NF],
            sigma: *prior,
        };
        let on = fit(
            &accumulate(rows),
            &p,
            &limits,
            60_000.0,
            2.0,
            SegmentKind::Airborne,
            &[false; NF],
            None,
        );
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * (1.0 + a.abs().max(b.abs()));
        for j in 0..NF {
            let (a, b) = (&on.factors[j], &off.factors[j]);
            assert_eq!(a.status, b.status, "{}: {a:?} vs {b:?}", b.name);
            assert!(close(a.value, b.value), "{}: {} vs {}", b.name, a.value, b.value);
            assert!(
                close(a.sigma, b.sigma.unwrap()),
                "{}: {} vs {:?}",
                b.name,
                a.sigma,
                b.sigma
            );
            for i in 0..NF {
                assert!(close(on.covariance[i][j], off.covariance[i][j]), "cov {i} {j}");
            }
        }
        for g in 0..NG {
            assert!(
                close(on.group_rms[g], off.group_rms[g])
                    || (on.group_rms[g].is_nan() && off.group_rms[g].is_nan()),
                "group {g}: {} vs {}",
                on.group_rms[g],
                off.group_rms[g]
            );
        }
    }

    #[test]
    fn sufficient_statistics_replay_the_offline_fit() {
        let mut t: [f64; NF] = std::array::from_fn(|j| FactorKind::ALL[j].identity());
        t[0] = 1.08; // lift
        t[1] = 0.93; // drag
        t[7] = 0.01; // trim
                     // Airborne x, z, moment and a free roll, separable columns: identified.
        let cols = |k: usize, g: usize| {
            let x = k as f64 / 300.0;
            let mut a = [0.0; NF];
            a[0] = [200.0, -9000.0 * (1.0 + 0.2 * x), 3000.0, 50.0][g];
            a[1] = [-2500.0 * (1.0 + x * x), 300.0, -800.0, -2000.0 * (1.0 - 0.5 * x)][g];
            a[3] = [1500.0, 0.0, 400.0, 1200.0][g];
            a[5] = [-6400.0, 0.0, 0.0, -6400.0][g];
            a[7] = [0.0, 0.0, 90_000.0 * (1.0 + 0.3 * x), 0.0][g];
            a
        };
        assert_same(&rows(&t, cols, &[0, 1, 2, 3], 300, 150.0), &PRIOR);
        // Drag and thrust nearly collinear: the prior is kept for one of them,
        // named with the other, and the others refitted.
        let collinear = |k: usize, _g: usize| {
            let mut a = [0.0; NF];
            a[1] = -(2000.0 + (k % 5) as f64);
            a[3] = 0.999 * (2000.0 + (k % 5) as f64);
            a[0] = 40.0;
            a
        };
        assert_same(&rows(&t, collinear, &[3], 200, 100.0), &PRIOR);
        // A factor far outside its bounds, with a wide prior: at the bound.
        let mut wide = PRIOR;
        wide[1] = 0.6;
        let mut t3 = t;
        t3[1] = 3.0;
        assert_same(&rows(&t3, cols, &[0, 1, 2, 3], 100, 10.0), &wide);
    }

    #[test]
    fn the_combination_rule_fits_what_the_free_roll_sees() {
        // Free roll: drag, idle thrust and x bias along nearly one direction.
        let mut t: [f64; NF] = std::array::from_fn(|j| FactorKind::ALL[j].identity());
        t[1] = 1.04;
        let cols = |k: usize, _g: usize| {
            let x = k as f64 / 40.0;
            let mut a = [0.0; NF];
            a[1] = -6500.0 * (1.0 - 0.05 * x);
            a[3] = 3000.0;
            a[5] = -6400.0;
            a
        };
        // A file that declares its bias to 0.05 m/s^2: the combination's
        // prior is wider than the drag's alone.
        let mut prior = file_prior();
        prior.sigma[5] = 0.05;
        let r = rows(&t, cols, &[3], 20, 1300.0);
        let acc = accumulate(&r);
        let n = acc.groups[3].n;
        let c: [f64; NF] = std::array::from_fn(|j| acc.groups[3].sa[j] / n);
        let limits = CalibrationLimits::default();
        let file_prior = || prior;
        let per_factor = fit(
            &acc,
            &file_prior(),
            &limits,
            60_000.0,
            2.0,
            SegmentKind::FreeRoll,
            &[false; NF],
            None,
        );
        // Factor by factor: nothing narrowed enough, every prior kept.
        assert!(per_factor
            .factors
            .iter()
            .all(|f| f.status == FactorStatus::PriorKept));
        let comb = fit(
            &acc,
            &file_prior(),
            &limits,
            60_000.0,
            2.0,
            SegmentKind::FreeRoll,
            &[false; NF],
            Some(&c),
        );
        assert!(comb.combination_ratio <= 0.8, "{}", comb.combination_ratio);
        let drag = comb.factor(FactorKind::DragScale);
        assert_eq!(drag.status_code(), 2, "{drag:?}");
        // The combination (the correction of the mean frame) is recovered.
        let fitted: f64 = (0..NF)
            .map(|j| c[j] * (comb.factors[j].value - FactorKind::ALL[j].identity()))
            .sum();
        let want: f64 = (0..NF)
            .map(|j| c[j] * (t[j] - FactorKind::ALL[j].identity()))
            .sum();
        let sigma: f64 = (0..NF)
            .flat_map(|i| (0..NF).map(move |j| (i, j)))
            .map(|(i, j)| c[i] * comb.covariance[i][j] * c[j])
            .sum::<f64>()
            .sqrt();
        assert!(
            (fitted - want).abs() < 3.0 * sigma,
            "{fitted} vs {want} +- {sigma}"
        );
        // MAP: pulled towards the prior by about (posterior/prior variance),
        // but on the right side.
        assert!(fitted * want > 0.0, "{fitted} vs {want}");
        let off: f64 = (0..NF)
            .map(|j| c[j] * (per_factor.factors[j].value - FactorKind::ALL[j].identity()))
            .sum();
        assert_eq!(off, 0.0, "factor by factor nothing is applied");
        // With ten times the information the combination is recovered.
        let acc = accumulate(&rows(&t, cols, &[3], 200, 1300.0 / 10f64.sqrt()));
        let comb = fit(
            &acc,
            &file_prior(),
            &limits,
            60_000.0,
            2.0,
            SegmentKind::FreeRoll,
            &[false; NF],
            Some(&c),
        );
        let fitted: f64 = (0..NF)
            .map(|j| c[j] * (comb.factors[j].value - FactorKind::ALL[j].identity()))
            .sum();
        assert!((fitted - want).abs() < 0.2 * want.abs(), "{fitted} vs {want}");
    }

    #[test]
    fn fixed_size_inverse_is_the_inverse() {
        let mut a = [[0.0; NF]; NF];
        for i in 0..5 {
            for j in 0..5 {
                a[i][j] = 1.0 / (1.0 + i as f64 + j as f64) + if i == j { 1.0 } else { 0.0 };
            }
        }
        let inv = spd_inverse(&a, 5).unwrap();
        for i in 0..5 {
            for j in 0..5 {
                let p: f64 = (0..5).map(|k| a[i][k] * inv[k][j]).sum();
                assert!((p - if i == j { 1.0 } else { 0.0 }).abs() < 1e-12);
            }
        }
        a[2][2] = -1.0;
        assert!(spd_inverse(&a, 5).is_none());
    }
}
