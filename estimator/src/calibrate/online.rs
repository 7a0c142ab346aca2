//! Real-time self-calibration (issue 9): the offline method of
//! [`super::calibrate`] run recursively, frame by frame, with fixed-size
//! storage.
//!
//! **What it is.** A recursive MAP (prior-weighted least squares), not a
//! Kalman filter: the factors are constants, so a Kalman filter on them
//! would be the same information filter with a zero process noise, and the
//! offline method's re-weighting (each equation group's residual variance
//! and lag-1 autocorrelation, re-estimated over four passes, docs/estimator.md)
//! needs the residuals' second moments, which a Kalman filter does not keep.
//! The rows go into the offline fit's own sufficient statistics
//! ([`lsq::Stats`]) and are solved by its own solver ([`lsq::fit_stats`]):
//! one implementation, so the real-time fit is the offline one on the
//! frames seen so far, with the same parameters ([`lsq::NP`]: the ground
//! roll's factors and the approach configuration's own), the same
//! rolling-resistance nuisance, noise estimate, bounds and covariance.
//!
//! **Columns.** As offline, by running the estimator itself with each
//! factor stepped ([`FactorKind::step`]): one [`Estimator`] for the aircraft
//! file as it is, one per factor stepped, one with the factor-covered terms
//! of the uncertainty table set to zero (the calibrated `mu_sigma` adds the
//! factors' posterior covariance instead). Ten estimator steps per frame.
//! An airborne row's columns are split per configuration as offline
//! ([`lsq::to_airborne_columns`]).
//!
//! **Segments, causally.** The rules of [`super::segments`], one function
//! each, applied on the estimate stream (the estimate of frame `j` emerges
//! one filter delay `h` after its input), plus one online-only rule: an
//! engine's recorded thrust changing sign (reverser transit) ends a free
//! roll. A row is committed once the next `h + 1` frames confirm the run
//! (the offline end margin), after the start margin (plus the free roll's
//! settling time), and a run counts once it has the offline minimum length:
//! the rows wait in a ring of `h + 2` entries, a run's first rows in a
//! tentative accumulator. Standing segments are not used online (they come
//! after the landing).
//!
//! **Per configuration**, as offline: the approach configuration's own
//! lift, drag, thrust and trim are reported ([`OnlineReport::approach`]),
//! not applied; the ground roll uses the ground factors
//! ([`OnlineReport::ground`]), which the free roll determines, with the
//! accelerometer biases shared with the approach. One online-only option,
//! [`OnlineConfig::ground_combination`]: at idle thrust the free roll sees
//! `drag - thrust` (and the x bias) along one direction, so the individual
//! factors are not narrowed; the fit may then judge their combination
//! ([`OnlineReport::ground_correction_n`]).
//!
//! **Freeze.** At the first braking frame after touchdown (estimate time:
//! the frame with the brakes on; in input time one filter delay later) the
//! fit is solved for the last time and the factors freeze. From that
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
pub use super::lsq::FactorReason;
use super::lsq::{self, CalibrationLimits, FactorStatus, Stats, NF, NG, NP};
use super::segments::{self, DecelRule, Margins, SegmentKind};
use super::CalibrationConfig;
use crate::aircraft::{Aircraft, MAX_ENGINES};
use crate::estimator::{ConfigError, Estimator, EstimatorConfig};
use crate::sample::{status, Estimate, FdrSample};
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;

/// Settings of the online calibrator.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct OnlineConfig {
    /// Rolling-resistance sigma fraction, pitch-trim prior; `use_airborne` false drops the
    /// approach rows (angle of attack not recorded); `apply_pitch_trim` is
    /// moot (the ground roll does not apply the approach's trim).
    pub rolling_resistance_sigma_fraction: f64,
    pub pitch_trim_prior_sigma: f64,
    pub use_airborne: bool,
    /// Thresholds and bounds, as offline ([`CalibrationConfig::limits`]).
    pub limits: CalibrationLimits,
    /// Keep the factors that carry the free roll's combination (drag less
    /// idle thrust, x bias) free when the data narrow the combination, even
    /// if none of them is narrowed on its own (default true). False is the
    /// offline rule factor by factor: the fit then equals the offline
    /// `calibrate` on the same frames.
    pub ground_combination: bool,
    /// The configuration coupling, as offline
    /// ([`CalibrationConfig::configuration_sigma`]).
    pub configuration_sigma: [f64; lsq::AIRBORNE_KINDS.len()],
}

impl Default for OnlineConfig {
    fn default() -> Self {
        let c = CalibrationConfig::default();
        Self {
            rolling_resistance_sigma_fraction: c.rolling_resistance_sigma_fraction,
            pitch_trim_prior_sigma: c.pitch_trim_prior_sigma,
            use_airborne: c.use_airborne,
            limits: c.limits,
            ground_combination: true,
            configuration_sigma: c.configuration_sigma,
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
            limits: self.limits.clone(),
            configuration_sigma: self.configuration_sigma,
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

/// One factor of one configuration.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct OnlineFactor {
    #[serde(with = "by_index::kind")]
    pub kind: FactorKind,
    pub value: f64,
    /// Posterior one sigma (the prior's when kept or at a bound).
    pub sigma: f64,
    pub prior_sigma: f64,
    pub status: FactorStatus,
    pub reason: Option<FactorReason>,
    /// The configuration's segment kind (None when the prior is kept).
    #[serde(with = "by_index::segment")]
    pub segment: Option<SegmentKind>,
    /// Frames of this configuration's segments.
    pub frames: usize,
}

impl OnlineFactor {
    /// 0 prior kept, 1 identified, 2 identified only in combination
    /// (posterior correlation above 0.9, or the combination rule), 3 at a bound.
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

/// One configuration's view of the fit: every factor of [`FactorKind::ALL`]
/// as that configuration uses it, their full covariance, and the residual
/// RMS per equation group ([`super::GROUPS`]).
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
    /// Placeholder before the first solve (the constructor solves at once).
    const EMPTY: ConfigFit = ConfigFit {
        factors: [OnlineFactor {
            kind: FactorKind::LiftScale,
            value: 1.0,
            sigma: 0.0,
            prior_sigma: 0.0,
            status: FactorStatus::PriorKept,
            reason: None,
            segment: None,
            frames: 0,
        }; NF],
        covariance: [[0.0; NF]; NF],
        group_rms: [f64::NAN; NG],
        frames: 0,
        combination_ratio: f64::NAN,
    };

    pub fn factor(&self, k: FactorKind) -> &OnlineFactor {
        &self.factors[lsq::ground_index(k)]
    }
    /// The factor set (kept factors at their prior value).
    pub fn set(&self) -> FactorSet {
        let mut s = FactorSet::default();
        for f in &self.factors {
            s.set(f.kind, f.value);
        }
        s
    }

    /// The view of `fit` with the parameter of each factor given by `param`.
    fn view(
        fit: &lsq::StatsFit,
        prior: &[f64; NP],
        param: impl Fn(usize) -> usize,
        segment: SegmentKind,
        frames: usize,
    ) -> Self {
        let p: [usize; NF] = std::array::from_fn(param);
        ConfigFit {
            factors: std::array::from_fn(|j| {
                let q = p[j];
                OnlineFactor {
                    kind: FactorKind::ALL[j],
                    value: fit.value[q],
                    sigma: fit.sigma[q],
                    prior_sigma: prior[q],
                    status: fit.status[q],
                    reason: fit.reason[q],
                    segment: (fit.status[q] != FactorStatus::PriorKept).then_some(segment),
                    frames,
                }
            }),
            covariance: std::array::from_fn(|i| std::array::from_fn(|j| fit.covariance[p[i]][p[j]])),
            group_rms: fit.group_rms,
            frames,
            combination_ratio: f64::NAN,
        }
    }
}

/// What the calibrator reports.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct OnlineReport {
    pub state: OnlineState,
    /// The approach (airborne) configuration: its own lift, drag, thrust
    /// and trim, the shared factors as fitted; reported, not applied.
    pub approach: ConfigFit,
    /// The ground roll's factors (frozen at brake application).
    pub ground: ConfigFit,
    /// The free roll's longitudinal correction at its mean frame,
    /// `-sum_j a_j (theta_j - theta0_j)` over the ground factors (N, positive
    /// when the file's drag less thrust was too small: more retarding force
    /// is aerodynamic, less is left for the tyres), and its one sigma from
    /// the full covariance: the "drag minus idle thrust" combination the
    /// free roll determines even when the factors are not separated.
    pub ground_correction_n: f64,
    pub ground_correction_sigma_n: f64,
}

/// Serde of the offline types that are `Serialize` only (factor and segment kinds) (the FMU saves the
/// calibrator in its FMU state): by index or code.
mod by_index {
    use super::{lsq, FactorKind, SegmentKind};
    use serde::de::Error;
    use serde::{Deserialize, Deserializer, Serializer};

    pub mod kind {
        use super::*;
        pub fn serialize<S: Serializer>(k: &FactorKind, s: S) -> Result<S::Ok, S::Error> {
            s.serialize_u8(lsq::ground_index(*k) as u8)
        }
        pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<FactorKind, D::Error> {
            let i = u8::deserialize(d)?;
            FactorKind::ALL
                .get(i as usize)
                .copied()
                .ok_or_else(|| D::Error::custom("factor index out of range"))
        }
    }
    pub mod segment {
        use super::*;
        const ALL: [SegmentKind; 4] = [
            SegmentKind::Airborne,
            SegmentKind::FreeRoll,
            SegmentKind::Standing,
            SegmentKind::GroundRun,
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

/// One frame's rows, waiting for the run to confirm it.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct PendingRow {
    frame: u64,
    n: usize,
    group: [usize; 3],
    r0: [f64; 3],
    a: [[f64; NP]; 3],
    rr_sens: f64,
    tl_sens: [f64; 3],
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct Run {
    #[serde(with = "by_index::segment")]
    kind: Option<SegmentKind>,
    start: u64,
    committed: usize,
}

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
    margins: Margins,
    weight_n: f64,
    chord_m: f64,
    rr: [(f64, f64); 3],
    rr_mean: f64,
    max_brake_pressure_pa: f64,
    prior_sigma: [f64; NP],
    state: OnlineState,
    /// Estimate frames seen.
    frame: u64,
    run: Option<Run>,
    /// A run's first rows, until it has lasted the minimum segment length.
    tentative: Box<Stats>,
    /// Every committed row (both configurations: one fit, as offline).
    stats: Box<Stats>,
    /// Committed frames per configuration.
    approach_frames: usize,
    free_frames: usize,
    evidence_seen: bool,
    decel: DecelRule,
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
        let delay = prior.delay_samples();
        let g = &aircraft.gear;
        let rr = [&g.nose, &g.left, &g.right]
            .map(|l| (l.tyre.rolling_resistance, l.tyre.rolling_resistance_per_mps));
        let prior_sigma = super::prior_sigmas(&aircraft, &online.calibration_config());
        let mut stats: Box<Stats> = Box::default();
        stats.set_coupling(&online.configuration_sigma);
        let mut c = Self {
            inputs: VecDeque::with_capacity(delay + 2),
            ring: VecDeque::with_capacity(window / 2 + 3),
            delay,
            margins: Margins::new(window, config.sample_interval_s),
            weight_n: aircraft.mass.mass_kg * crate::G0_MPS2,
            chord_m: aircraft.geometry.mean_chord_m,
            rr_mean: (rr[0].0 + rr[1].0 + rr[2].0) / 3.0,
            rr,
            max_brake_pressure_pa: config.max_brake_pressure_pa,
            prior_sigma,
            state: OnlineState::CollectingApproach,
            frame: 0,
            run: None,
            tentative: Box::default(),
            stats,
            approach_frames: 0,
            free_frames: 0,
            evidence_seen: false,
            decel: DecelRule::default(),
            last_thrust_negative: None,
            report: OnlineReport {
                state: OnlineState::CollectingApproach,
                approach: ConfigFit::EMPTY,
                ground_correction_n: 0.0,
                ground_correction_sigma_n: 0.0,
                ground: ConfigFit::EMPTY,
            },
            dirty: false,
            config: online,
            prior,
            sigma_base,
            stepped,
        };
        c.solve_all();
        Ok(c)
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
        if self.inputs.len() > self.delay + 1 || self.ring.len() > self.margins.end + 2 {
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
            .reserve((self.margins.end + 3).saturating_sub(self.ring.len()));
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

    /// The segment rules of [`segments`], causally, on one frame.
    fn observe(&mut self, s: &FdrSample, transit: bool, e0: &Estimate, es: &[Estimate; NF]) {
        let i = self.frame;
        self.frame += 1;
        let same_frame = s.time_s == e0.time_s;
        let seen = same_frame && e0.status & status::WARMING_UP == 0;
        let loaded = segments::loaded(s, e0);
        self.evidence_seen |= segments::brake_evidence(s);
        let mut braking = segments::braking(s, self.max_brake_pressure_pa);
        // Without brake evidence so far, the deceleration rule.
        let decel = self.decel.step(loaded, e0, self.rr_mean) && !self.evidence_seen;
        braking |= decel;
        let air = self.config.use_airborne && same_frame && segments::airborne_frame(s, e0);
        let free =
            same_frame && segments::free_roll_frame(s, e0, self.max_brake_pressure_pa) && !decel && !transit;
        let kind = if air {
            Some(SegmentKind::Airborne)
        } else if free {
            Some(SegmentKind::FreeRoll)
        } else {
            None
        };
        if self.run.and_then(|r| r.kind) != kind {
            self.ring.clear();
            *self.tentative = Stats::default();
            self.run = kind.map(|kind| Run {
                kind: Some(kind),
                start: i,
                committed: 0,
            });
        }
        if let Some(kind) = kind {
            let mut a = [[0.0; NP]; 3];
            let row = if kind == SegmentKind::Airborne {
                let q = |e: &Estimate| {
                    [
                        e.tyre_force_body_n.x(),
                        e.tyre_force_body_n.z(),
                        e.tyre_moment_body_n_m.y(),
                    ]
                };
                let q0 = q(e0);
                for (j, k) in FactorKind::ALL.iter().enumerate() {
                    let qj = q(&es[j]);
                    for c in 0..3 {
                        a[c][j] = (qj[c] - q0[c]) / k.step();
                    }
                }
                for ac in a.iter_mut() {
                    lsq::to_airborne_columns(ac);
                }
                PendingRow {
                    frame: i,
                    n: 3,
                    group: [0, 1, 2],
                    r0: q0,
                    a,
                    rr_sens: 0.0,
                    tl_sens: super::thrust_line_sensitivity(self.prior.aircraft(), s),
                }
            } else {
                let gs = s.ground_speed_mps;
                let (q0, resist) = self.free_quantity(gs, e0);
                for (j, k) in FactorKind::ALL.iter().enumerate() {
                    a[0][j] = (self.free_quantity(gs, &es[j]).0 - q0) / k.step();
                }
                lsq::to_free_roll_columns(&mut a[0]);
                PendingRow {
                    frame: i,
                    n: 1,
                    group: [3, 3, 3],
                    r0: [q0, 0.0, 0.0],
                    a,
                    rr_sens: -resist * self.config.rolling_resistance_sigma_fraction,
                    tl_sens: [0.0; 3],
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
    /// true when the accumulated rows changed.
    fn commit(&mut self, i: u64) -> bool {
        let Some(mut run) = self.run else { return false };
        let Some(kind) = run.kind else { return false };
        let mut changed = false;
        let lead = if kind == SegmentKind::FreeRoll {
            self.margins.settle as u64
        } else {
            0
        };
        let end = self.margins.end as u64;
        while let Some(row) = self.ring.front().copied() {
            if row.frame + end > i {
                break;
            }
            self.ring.pop_front();
            if row.frame < run.start + end + lead {
                continue;
            }
            let direct = run.committed >= self.margins.min_frames;
            {
                let acc = if direct {
                    &mut self.stats
                } else {
                    &mut self.tentative
                };
                for c in 0..row.n {
                    acc.add(
                        row.group[c],
                        kind,
                        row.frame,
                        row.r0[c],
                        &row.a[c],
                        row.rr_sens,
                        row.tl_sens[c],
                    );
                }
                acc.frames += 1;
            }
            if direct {
                self.count_frames(kind, 1);
            }
            changed |= direct;
            run.committed += 1;
            if run.committed == self.margins.min_frames {
                self.stats.merge(&self.tentative);
                self.count_frames(kind, self.tentative.frames);
                *self.tentative = Stats::default();
                changed = true;
            }
        }
        self.run = Some(run);
        changed
    }

    fn count_frames(&mut self, kind: SegmentKind, n: usize) {
        match kind {
            SegmentKind::Airborne => self.approach_frames += n,
            _ => self.free_frames += n,
        }
    }

    /// Solve the offline fit on the rows so far, and view it per configuration.
    fn solve_all(&mut self) {
        let free_roll = &self.stats.groups[3];
        let mean_a = free_roll.mean_column();
        let combination = (self.config.ground_combination && free_roll.n > 0.0).then_some(&mean_a);
        let fit = lsq::fit_stats(
            &self.stats,
            self.weight_n,
            self.chord_m,
            &self.config.limits,
            &self.prior_sigma,
            combination,
        );
        let approach_param = |j: usize| lsq::airborne_index(FactorKind::ALL[j]).unwrap_or(j);
        let approach = ConfigFit::view(
            &fit,
            &self.prior_sigma,
            approach_param,
            SegmentKind::Airborne,
            self.approach_frames,
        );
        let mut ground = ConfigFit::view(
            &fit,
            &self.prior_sigma,
            |j| j,
            SegmentKind::FreeRoll,
            self.free_frames,
        );
        ground.combination_ratio = fit.combination_ratio;
        let (mut corr, mut var) = (0.0, 0.0);
        if free_roll.n > 0.0 {
            for i in 0..NP {
                corr += mean_a[i] * (fit.value[i] - lsq::param_kind(i).identity());
                for j in 0..NP {
                    var += mean_a[i] * fit.covariance[i][j] * mean_a[j];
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
        *self.tentative = Stats::default();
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
    use super::*;

    fn prior() -> [f64; NP] {
        [
            0.05, 0.05, 0.05, 0.02, 0.02, 0.02, 0.02, 0.02, 0.05, 0.05, 0.02, 0.02,
        ]
    }

    /// Free-roll rows whose residual vanishes at `truth`, with a slow
    /// (autocorrelated) deterministic disturbance of `noise` N.
    fn free_roll(truth: &[f64; NP], columns: impl Fn(usize) -> [f64; NP], n: usize, noise: f64) -> Stats {
        let mut st = Stats::default();
        for k in 0..n {
            let a = columns(k);
            let r0 = -(0..NP)
                .map(|j| a[j] * (truth[j] - lsq::param_kind(j).identity()))
                .sum::<f64>()
                + noise * ((k as f64 * 0.31 + 3.0).sin() + 0.5 * (k as f64 * 2.39996).sin());
            st.add(3, SegmentKind::FreeRoll, k as u64, r0, &a, 150.0, 0.0);
            st.frames += 1;
        }
        st
    }

    fn along(c: &[f64; NP], f: &lsq::StatsFit) -> f64 {
        (0..NP)
            .map(|j| c[j] * (f.value[j] - lsq::param_kind(j).identity()))
            .sum()
    }

    #[test]
    fn the_combination_rule_fits_what_the_free_roll_sees() {
        // Free roll: drag, idle thrust and x bias along nearly one direction.
        let mut t: [f64; NP] = std::array::from_fn(|j| lsq::param_kind(j).identity());
        t[1] = 1.04;
        let cols = |k: usize| {
            let x = k as f64 / 40.0;
            let mut a = [0.0; NP];
            a[1] = -6500.0 * (1.0 - 0.05 * x);
            a[3] = 3000.0;
            a[5] = -6400.0;
            a
        };
        // A file that declares its bias to 0.05 m/s^2: the combination's
        // prior is wider than the drag's alone.
        let mut prior = prior();
        prior[5] = 0.05;
        let st = free_roll(&t, cols, 20, 1300.0);
        let c = st.groups[3].mean_column();
        let limits = CalibrationLimits::default();
        let per_factor = lsq::fit_stats(&st, 60_000.0, 2.0, &limits, &prior, None);
        // Factor by factor: nothing narrowed enough, every prior kept.
        assert!(per_factor.status.iter().all(|s| *s == FactorStatus::PriorKept));
        assert_eq!(along(&c, &per_factor), 0.0, "factor by factor nothing is applied");
        let comb = lsq::fit_stats(&st, 60_000.0, 2.0, &limits, &prior, Some(&c));
        assert!(comb.combination_ratio <= 0.8, "{}", comb.combination_ratio);
        assert!(
            matches!(comb.reason[1], Some(FactorReason::InCombination { .. })),
            "{:?}",
            comb.reason[1]
        );
        // The combination (the correction of the mean frame) is recovered
        // within its sigma, pulled towards the prior but on the right side.
        let fitted = along(&c, &comb);
        let want: f64 = (0..NP)
            .map(|j| c[j] * (t[j] - lsq::param_kind(j).identity()))
            .sum();
        let sigma: f64 = (0..NP)
            .flat_map(|i| (0..NP).map(move |j| (i, j)))
            .map(|(i, j)| c[i] * comb.covariance[i][j] * c[j])
            .sum::<f64>()
            .sqrt();
        assert!(
            (fitted - want).abs() < 3.0 * sigma,
            "{fitted} vs {want} +- {sigma}"
        );
        assert!(fitted * want > 0.0, "{fitted} vs {want}");
        // With ten times the information the combination is recovered.
        let st = free_roll(&t, cols, 200, 1300.0 / 10f64.sqrt());
        let comb = lsq::fit_stats(&st, 60_000.0, 2.0, &limits, &prior, Some(&c));
        let fitted = along(&c, &comb);
        assert!((fitted - want).abs() < 0.2 * want.abs(), "{fitted} vs {want}");
    }
}
