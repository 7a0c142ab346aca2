//! One simulated landing reused by every analysis: simulate the truth once,
//! re-record it with any recorder, run an estimation step on the frames and
//! score the estimate against the truth.
//!
//! Why simulate once: the truth does not depend on the estimator's aircraft
//! file, so a sensitivity or Monte Carlo case needs only a new estimate on the
//! same frames (the recorder is deterministic per seed: re-recording the kept
//! truth gives exactly the frames `run_landing` recorded, which
//! `tests/pipeline.rs` checks). `monte_carlo` can still simulate every run
//! anew (`MonteCarloConfig::resimulate`) to measure full landings.

use crate::AnalysisError;
use estimator::{Aircraft, Estimate, Estimator, EstimatorConfig, FdrSample};
use rayon::prelude::*;
use runway_friction_sim::tyre::Surface;
use runway_friction_sim::{
    estimator_config, run_landing, CrosswindProfile, FdrConfig, FdrRecorder, RunOptions, Scenario, Summary,
    TruthAircraft, TruthSample,
};
use serde::Serialize;

/// Turns a landing's recorder frames into estimates, one per frame, in frame
/// order. The analyses take it as a parameter so another estimator (for
/// example one that calibrates itself on the landing) can be compared on the
/// same frames.
pub trait EstimationStep: Send + Sync {
    /// Short name for tables and the report.
    fn name(&self) -> String;
    /// Estimate `frames` with the estimator's aircraft file `aircraft` and
    /// settings `config` (frame interval and runway already set).
    fn estimate(
        &self,
        aircraft: &Aircraft,
        config: &EstimatorConfig,
        frames: &[FdrSample],
    ) -> Result<Vec<Estimate>, AnalysisError>;
}

/// The shipped estimator in-process, causal, one `step` per frame: exactly
/// what `run_landing` and the FMU do.
#[derive(Clone, Copy, Debug, Default)]
pub struct InProcess;

impl EstimationStep for InProcess {
    fn name(&self) -> String {
        "in-process estimator (causal)".into()
    }
    fn estimate(
        &self,
        aircraft: &Aircraft,
        config: &EstimatorConfig,
        frames: &[FdrSample],
    ) -> Result<Vec<Estimate>, AnalysisError> {
        let mut est = Estimator::new(aircraft.clone(), config.clone())?;
        Ok(frames.iter().map(|f| est.step(f)).collect())
    }
}

/// The same estimator offline and zero-phase (`estimator::estimate_offline`:
/// the window centred on every frame, no delay), as a second step to
/// compare on the same frames; `out[j]` describes frame `j`.
#[derive(Clone, Copy, Debug, Default)]
pub struct Offline;

impl EstimationStep for Offline {
    fn name(&self) -> String {
        "offline estimator (zero-phase)".into()
    }
    fn estimate(
        &self,
        aircraft: &Aircraft,
        config: &EstimatorConfig,
        frames: &[FdrSample],
    ) -> Result<Vec<Estimate>, AnalysisError> {
        Ok(estimator::estimate_offline(
            aircraft.clone(),
            config.clone(),
            frames,
        )?)
    }
}

/// What every analysis shares: the estimator's aircraft file (the operator's
/// approximation), the simulated aircraft (the truth), the estimator
/// settings, the estimation step and the simulator's step rate.
pub struct Context {
    pub aircraft: Aircraft,
    pub truth: TruthAircraft,
    pub estimator: EstimatorConfig,
    pub step: Box<dyn EstimationStep>,
    /// Integration rate of the simulator (500 Hz default, docs/simulator.md).
    pub step_rate_hz: f64,
}

impl Default for Context {
    fn default() -> Self {
        Self {
            aircraft: Aircraft::default_bizjet(),
            truth: TruthAircraft::default_bizjet(),
            estimator: EstimatorConfig::default(),
            step: Box::new(InProcess),
            step_rate_hz: runway_friction_sim::LandingConfig::default().step_rate_hz,
        }
    }
}

/// One simulated landing with its truth kept.
#[derive(Clone, Debug)]
pub struct TruthRun {
    pub scenario: Scenario,
    /// Seed of the wind gusts.
    pub seed: u64,
    pub truth: Vec<TruthSample>,
    /// `run_landing`'s summary (phase times, true averages, and the default
    /// Appendix M recorder's in-process estimate).
    pub summary: Summary,
}

/// A surface by its built-in name (dry, wet, snow-ice).
pub fn surface(name: &str) -> Result<Surface, AnalysisError> {
    Surface::builtin(name).map_err(|e| AnalysisError::Invalid(format!("surface `{name}`: {e}")))
}

impl Context {
    /// The thesis's landing on `surface_name` with `crosswind`.
    pub fn scenario(
        &self,
        surface_name: &str,
        crosswind: CrosswindProfile,
    ) -> Result<Scenario, AnalysisError> {
        let mut s = Scenario::thesis(surface(surface_name)?);
        s.landing.crosswind = crosswind;
        s.landing.step_rate_hz = self.step_rate_hz;
        Ok(s)
    }

    fn options(&self, fdr: &FdrConfig, seed: u64, keep_truth: bool) -> RunOptions {
        RunOptions {
            fdr: fdr.clone(),
            seed,
            keep_truth,
            estimator: self.estimator.clone(),
            truth: self.truth.clone(),
        }
    }

    /// Simulate one landing and keep its truth.
    pub fn simulate(
        &self,
        surface_name: &str,
        crosswind: CrosswindProfile,
        seed: u64,
    ) -> Result<TruthRun, AnalysisError> {
        let scenario = self.scenario(surface_name, crosswind)?;
        let r = run_landing(
            &self.aircraft,
            &scenario,
            &self.options(&FdrConfig::appendix_m(), seed, true),
            |_| {},
        )?;
        Ok(TruthRun {
            scenario,
            seed,
            truth: r.truth,
            summary: r.summary,
        })
    }

    /// Simulate several landings over all cores, in the order given.
    pub fn simulate_all(
        &self,
        cases: &[(String, CrosswindProfile)],
        seed: u64,
    ) -> Result<Vec<TruthRun>, AnalysisError> {
        cases
            .par_iter()
            .map(|(s, c)| self.simulate(s, *c, seed))
            .collect()
    }

    /// The estimator settings for `run` recorded with `fdr`: the recorder's
    /// frame interval and the scenario's runway over [`Context::estimator`].
    pub fn estimator_config(
        &self,
        run: &TruthRun,
        fdr: &FdrConfig,
    ) -> Result<EstimatorConfig, AnalysisError> {
        Ok(estimator_config(
            &self.aircraft,
            &run.scenario,
            &self.options(fdr, run.seed, false),
        )?)
    }

    /// Record `run`'s truth with `fdr` (the nominal aircraft gives the
    /// recorded mass and the thrust channels' scale, as in `run_landing`).
    pub fn record(&self, run: &TruthRun, fdr: &FdrConfig) -> Result<Vec<FdrSample>, AnalysisError> {
        let mut rec = FdrRecorder::new(fdr.clone(), &self.aircraft).map_err(AnalysisError::Invalid)?;
        Ok(run
            .truth
            .iter()
            .filter_map(|t| rec.push(t).map(|f| f.sample))
            .collect())
    }
}

/// True and estimated averages of one landing (the thesis's two phases,
/// docs/simulator.md) and the RMS of the instantaneous error.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Score {
    pub mu_true_ground_roll: f64,
    pub mu_true_full_braking: f64,
    pub mu_est_ground_roll: f64,
    pub mu_est_full_braking: f64,
    /// (est - true) / true of the ground-roll average.
    pub error_ground_roll: f64,
    /// (est - true) / true of the full-braking average.
    pub error_full_braking: f64,
    /// RMS over the valid estimates in the ground roll of (est - true) at the
    /// instant each estimate describes (NaN when the truth was not kept).
    pub rms_error_ground_roll: f64,
    pub mu_lateral_true_ground_roll: f64,
    pub mu_lateral_est_ground_roll: f64,
    /// Main-gear braking mu (less the nose wheel's rolling resistance),
    /// estimated, full-braking average: what a braking-action report uses.
    pub mu_braking_est_full_braking: f64,
    /// Valid estimates in the full-braking phase.
    pub valid_full_braking: usize,
    /// End of the full-braking phase (the antiskid's hand-over at 25 kt), s.
    pub full_braking_end_s: f64,
}

fn mean(v: impl Iterator<Item = f64>) -> f64 {
    let (s, n) = v.fold((0.0, 0usize), |(s, n), x| (s + x, n + 1));
    if n == 0 {
        f64::NAN
    } else {
        s / n as f64
    }
}

/// The truth sample nearest `time_s` (the truth is in time order); None
/// when the truth was not kept.
pub fn truth_at(truth: &[TruthSample], time_s: f64) -> Option<&TruthSample> {
    let i = truth.partition_point(|t| t.time_s < time_s);
    if i == 0 {
        return truth.first();
    }
    if i >= truth.len() {
        return truth.last();
    }
    if (truth[i].time_s - time_s).abs() < (time_s - truth[i - 1].time_s).abs() {
        Some(&truth[i])
    } else {
        Some(&truth[i - 1])
    }
}

/// Score `estimates` against `run`: the estimates whose own time stamp falls
/// in a phase are averaged, valid ones only (as `run_landing` does).
pub fn score(run: &TruthRun, estimates: &[Estimate]) -> Score {
    let s = &run.summary;
    let in_phase = |e: &Estimate, a: f64, b: f64| e.valid && e.time_s >= a - 1e-9 && e.time_s <= b + 1e-9;
    let roll: Vec<&Estimate> = estimates
        .iter()
        .filter(|e| in_phase(e, s.touchdown_time_s, s.stop_time_s))
        .collect();
    let braking: Vec<&Estimate> = estimates
        .iter()
        .filter(|e| in_phase(e, s.full_braking_start_s, s.full_braking_end_s))
        .collect();
    let est_roll = mean(roll.iter().map(|e| e.mu_longitudinal));
    let est_brk = mean(braking.iter().map(|e| e.mu_longitudinal));
    let rms = mean(roll.iter().map(|e| {
        let d = e.mu_longitudinal - truth_at(&run.truth, e.time_s).map_or(f64::NAN, |t| t.mu_true);
        d * d
    }))
    .sqrt();
    Score {
        mu_true_ground_roll: s.mu_true_mean_ground_roll,
        mu_true_full_braking: s.mu_true_mean_full_braking,
        mu_est_ground_roll: est_roll,
        mu_est_full_braking: est_brk,
        error_ground_roll: (est_roll - s.mu_true_mean_ground_roll) / s.mu_true_mean_ground_roll,
        error_full_braking: (est_brk - s.mu_true_mean_full_braking) / s.mu_true_mean_full_braking,
        rms_error_ground_roll: rms,
        mu_lateral_true_ground_roll: s.mu_lateral_true_mean_ground_roll,
        mu_lateral_est_ground_roll: mean(roll.iter().map(|e| e.mu_lateral)),
        mu_braking_est_full_braking: mean(braking.iter().map(|e| e.mu_braking)),
        valid_full_braking: braking.len(),
        full_braking_end_s: s.full_braking_end_s,
    }
}

/// Recorder settings with every parameter's noise sigma scaled by `scale`.
pub fn scale_noise(fdr: &FdrConfig, scale: f64) -> FdrConfig {
    let mut c = fdr.clone();
    for p in c.params_mut() {
        p.noise_sigma *= scale;
    }
    c
}

/// The recorder's noise per parameter: (name, sigma, unit), for the tables.
pub fn noise_table(fdr: &FdrConfig, scale: f64) -> Vec<(&'static str, f64, &'static str)> {
    fdr.parameters()
        .into_iter()
        .filter(|(_, _, p)| p.noise_sigma > 0.0) // the discretes have none
        .map(|(name, unit, p)| (name, p.noise_sigma * scale, unit))
        .collect()
}
