//! One landing end to end: simulate the truth, record the FDR, run an
//! estimator on the frames (the packaged FMU through the FMI API, or the
//! library in-process), optionally write a Rerun recording, and summarise.
//!
//! The two averages are the thesis's (section 4.1.1): over the ground roll,
//! from touchdown (main-gear weight on wheels) to the stop, and during full
//! braking, from the brake command to the antiskid's hand-over to 25 %
//! braking at 25 kt. Estimates are matched to those phases by their own time
//! stamp (the sample they describe, i.e. after the estimator's delay), and
//! only valid estimates are averaged.

use crate::dynamics::{Simulator, TruthSample};
use crate::fdr::{FdrConfig, FdrFrame, FdrRecorder};
use crate::scenario::{Scenario, SimError};
use crate::truth::TruthAircraft;
use estimator::rcam::{braking_action, BrakingAction};
use estimator::{Aircraft, Estimate, Estimator, EstimatorConfig, FdrSample};
use serde::Serialize;

/// A boxed error from an estimator or observer outside this crate.
pub type BoxError = Box<dyn std::error::Error + Send + Sync>;

/// Something that turns recorder frames into friction estimates: the
/// library in-process, or (in the `runway-mu` crate) the packaged FMU.
pub trait FrictionEstimator {
    /// One frame in, the estimate for the frame the filter delay ago out.
    fn step(&mut self, frame: &FdrSample) -> Result<Estimate, BoxError>;
    /// Short description for logs ("in-process", "FMI 2.0 FMU ...").
    fn describe(&self) -> String;
    /// Close down cleanly (terminate an FMU).
    fn finish(&mut self) -> Result<(), BoxError> {
        Ok(())
    }
}

impl FrictionEstimator for Estimator {
    fn step(&mut self, frame: &FdrSample) -> Result<Estimate, BoxError> {
        Ok(Estimator::step(self, frame))
    }
    fn describe(&self) -> String {
        "in-process estimator".into()
    }
}

/// Something that watches a landing: every truth sample, every recorder
/// frame with its estimate (e.g. a Rerun recording).
pub trait LandingObserver {
    /// `last` is true for the final sample.
    fn truth(&mut self, t: &TruthSample, last: bool) -> Result<(), BoxError>;
    fn frame(&mut self, f: &FdrFrame, e: &Estimate) -> Result<(), BoxError>;
}

/// Options of a landing run beyond the scenario.
#[derive(Clone, Debug)]
pub struct RunOptions {
    pub fdr: FdrConfig,
    /// Seed of the wind gusts (the FDR noise has its own in `fdr.seed`).
    pub seed: u64,
    /// Keep every truth sample (needed for the CSV); otherwise only summaries.
    pub keep_truth: bool,
    /// Estimator settings; `sample_interval_s` and `runway` are overwritten
    /// from the recorder and the scenario.
    pub estimator: EstimatorConfig,
    /// The simulated aircraft (the truth); `aircraft` in the run functions is
    /// the estimator's approximation of it.
    pub truth: TruthAircraft,
}

impl Default for RunOptions {
    fn default() -> Self {
        Self {
            fdr: FdrConfig::appendix_m(),
            seed: 0,
            keep_truth: true,
            estimator: EstimatorConfig::default(),
            truth: TruthAircraft::default_bizjet(),
        }
    }
}

/// Averages and distances of one landing (SI).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Summary {
    pub surface: String,
    pub crosswind: String,
    pub seed: u64,
    pub fdr_rate_hz: f64,
    pub fdr_noise: bool,
    pub fdr_quantised: bool,
    pub step_rate_hz: f64,
    /// Wheel and antiskid sub-steps per step (1: single-rate RK4).
    pub wheel_substeps: u32,
    /// The multirate rigid body's Runge-Kutta method (unused with one sub-step).
    pub rigid_body_integrator: crate::scenario::RigidBodyIntegrator,
    pub touchdown_time_s: f64,
    pub stop_time_s: f64,
    /// Distance along the runway from touchdown to the stop.
    pub stopping_distance_m: f64,
    /// Stop position from the threshold.
    pub stop_position_m: f64,
    pub runway_length_m: f64,
    pub overrun: bool,
    pub max_lateral_deviation_m: f64,
    pub ground_roll_time_s: f64,
    pub full_braking_start_s: f64,
    pub full_braking_end_s: f64,
    pub mu_true_mean_ground_roll: f64,
    pub mu_true_mean_full_braking: f64,
    pub mu_est_mean_ground_roll: f64,
    pub mu_est_mean_full_braking: f64,
    /// (est - true) / true of the full-braking average.
    pub mu_est_error_full_braking: f64,
    pub mu_braking_est_mean_full_braking: f64,
    pub mu_lateral_true_mean_ground_roll: f64,
    pub mu_lateral_est_mean_ground_roll: f64,
    pub valid_estimates: usize,
    pub fdr_frames: usize,
    pub braking_action: Option<BrakingAction>,
    /// Simulated seconds per wall-clock second of the simulation itself.
    pub realtime_factor: f64,
}

/// Everything a landing produces.
#[derive(Clone, Debug)]
pub struct LandingResult {
    pub truth: Vec<TruthSample>,
    pub frames: Vec<FdrFrame>,
    pub estimates: Vec<Estimate>,
    pub summary: Summary,
}

impl LandingResult {
    /// The truth's own main-gear tyre coefficient over full braking: the
    /// main legs' longitudinal friction over their normal load, summed over
    /// the truth samples between the summary's full-braking start and end.
    /// It is the quantity the estimator's `mu_braking` measures (like
    /// against like; the aircraft-level `mu_true` also counts the nose
    /// wheel's rolling resistance). `None` without truth samples in that
    /// interval (run with `RunOptions::keep_truth`).
    pub fn truth_main_gear_mu_full_braking(&self) -> Option<f64> {
        self.truth_main_gear_mu_between(self.summary.full_braking_start_s, self.summary.full_braking_end_s)
    }

    /// [`Self::truth_main_gear_mu_full_braking`] over the truth frames from
    /// `t0` to `t1` (s).
    pub fn truth_main_gear_mu_between(&self, t0: f64, t1: f64) -> Option<f64> {
        let (friction_n, load_n) = self
            .truth
            .iter()
            .filter(|t| t.time_s >= t0 && t.time_s <= t1)
            .fold((0.0, 0.0), |(f, n), t| {
                t.gear[1..].iter().fold((f, n), |(f, n), g| {
                    (f + g.longitudinal_friction_n, n + g.normal_load_n)
                })
            });
        (load_n > 0.0).then(|| friction_n / load_n)
    }
}

fn mean(it: impl Iterator<Item = f64>) -> f64 {
    let (s, n) = it.fold((0.0, 0usize), |(s, n), v| (s + v, n + 1));
    if n == 0 {
        f64::NAN
    } else {
        s / n as f64
    }
}

/// Running accumulators for the truth phases (so the truth need not be kept).
#[derive(Default)]
struct Phase {
    sum: f64,
    n: usize,
}
impl Phase {
    fn add(&mut self, v: f64) {
        self.sum += v;
        self.n += 1;
    }
    fn mean(&self) -> f64 {
        if self.n == 0 {
            f64::NAN
        } else {
            self.sum / self.n as f64
        }
    }
}

/// The estimator settings a run uses: the recorder's frame interval and the
/// scenario's runway over `options.estimator`.
pub fn estimator_config(
    aircraft: &Aircraft,
    scenario: &Scenario,
    options: &RunOptions,
) -> Result<EstimatorConfig, SimError> {
    let fdr = FdrRecorder::new(options.fdr.clone(), aircraft).map_err(SimError::Invalid)?;
    Ok(EstimatorConfig {
        sample_interval_s: fdr.frame_interval_s(),
        runway: scenario.runway.orientation,
        ..options.estimator.clone()
    })
}

/// Simulate, record, estimate in-process. `progress` is called about once
/// per simulated second with the truth.
pub fn run_landing(
    aircraft: &Aircraft,
    scenario: &Scenario,
    options: &RunOptions,
    progress: impl FnMut(&TruthSample),
) -> Result<LandingResult, SimError> {
    let mut est = Estimator::new(aircraft.clone(), estimator_config(aircraft, scenario, options)?)?;
    run_landing_with(aircraft, scenario, options, &mut est, None, progress)
}

/// The run length [`run_landing_with`] reserves its sample vectors for:
/// the thesis landing lasts about 18 s, a landing from the 400 ft
/// approach about a minute.
const RESERVED_DURATION_S: f64 = 64.0;

/// Simulate, record and estimate with `est` (for example the FMU), showing
/// every sample to `recorder` when given. On an estimator error the run
/// stops and the error is returned; the recorder stays with the caller, who
/// closes it.
pub fn run_landing_with(
    aircraft: &Aircraft,
    scenario: &Scenario,
    options: &RunOptions,
    est: &mut dyn FrictionEstimator,
    mut recorder: Option<&mut dyn LandingObserver>,
    mut progress: impl FnMut(&TruthSample),
) -> Result<LandingResult, SimError> {
    let mut sim =
        Simulator::new(options.truth.clone(), scenario.clone(), options.seed).map_err(SimError::Invalid)?;
    let mut fdr = FdrRecorder::new(options.fdr.clone(), aircraft).map_err(SimError::Invalid)?;

    // Room for the samples of a landing up to `RESERVED_DURATION_S` (or
    // the scenario's time limit, if shorter): the vectors then do not
    // reallocate and copy their frames as they grow (longer runs grow
    // as usual).
    let reserved_s = scenario.landing.max_time_s.min(RESERVED_DURATION_S);
    let reserve = |rate_hz: f64| (reserved_s * rate_hz).ceil() as usize + 1;
    let n_frames = reserve(options.fdr.frame_rate_hz);
    let mut truth = Vec::with_capacity(if options.keep_truth {
        reserve(1.0 / sim.step_s())
    } else {
        0
    });
    let mut frames = Vec::with_capacity(n_frames);
    let mut estimates = Vec::with_capacity(n_frames);
    let (mut roll, mut braking, mut lat) = (Phase::default(), Phase::default(), Phase::default());
    let (mut fb_start, mut fb_end) = (f64::NAN, f64::NAN);
    let mut x_td = f64::NAN;
    let mut max_lat: f64 = 0.0;
    let steps_per_s = (1.0 / sim.step_s()).round() as u64;
    let wall = std::time::Instant::now();
    let mut k: u64 = 0;
    let mut handle = |t: &TruthSample, sim: &Simulator| -> Result<(), SimError> {
        if let Some(td) = sim.touchdown_time_s() {
            if x_td.is_nan() {
                x_td = sim
                    .touchdown_crossing()
                    .map_or(t.position_runway_m.x(), |(_, p)| p.x());
            }
            if t.time_s >= td {
                roll.add(t.mu_true);
                lat.add(t.mu_lateral_true);
                max_lat = max_lat.max(t.position_runway_m.y().abs());
            }
        }
        if t.full_braking {
            braking.add(t.mu_true);
            if fb_start.is_nan() {
                fb_start = t.time_s;
            }
            fb_end = t.time_s;
        }
        if let Some(r) = recorder.as_deref_mut() {
            r.truth(t, sim.finished()).map_err(SimError::Observer)?;
        }
        // The next truth sample is the next step's: the recorder copies this
        // one only when it will interpolate between the two.
        if let Some(f) = fdr.push_before(t, sim.next_time_s()) {
            let e = est.step(&f.sample).map_err(SimError::EstimatorStep)?;
            if let Some(r) = recorder.as_deref_mut() {
                r.frame(&f, &e).map_err(SimError::Observer)?;
            }
            estimates.push(e);
            frames.push(f);
        }
        if options.keep_truth {
            truth.push(*t);
        }
        Ok(())
    };
    handle(sim.truth(), &sim)?;
    while !sim.finished() {
        sim.step();
        handle(sim.truth(), &sim)?;
        k += 1;
        if k.is_multiple_of(steps_per_s) {
            progress(sim.truth());
        }
    }
    est.finish().map_err(SimError::EstimatorStep)?;
    let elapsed = wall.elapsed().as_secs_f64();
    let last = *sim.truth();
    let td = sim.touchdown_time_s().unwrap_or(f64::NAN);
    let t_stop = last.time_s;

    let in_phase = |e: &&Estimate, a: f64, b: f64| e.valid && e.time_s >= a - 1e-9 && e.time_s <= b + 1e-9;
    let est_roll = mean(
        estimates
            .iter()
            .filter(|e| in_phase(e, td, t_stop))
            .map(|e| e.mu_longitudinal),
    );
    let est_brk = mean(
        estimates
            .iter()
            .filter(|e| in_phase(e, fb_start, fb_end))
            .map(|e| e.mu_longitudinal),
    );
    let est_brk_b = mean(
        estimates
            .iter()
            .filter(|e| in_phase(e, fb_start, fb_end))
            .map(|e| e.mu_braking),
    );
    let est_lat = mean(
        estimates
            .iter()
            .filter(|e| in_phase(e, td, t_stop))
            .map(|e| e.mu_lateral),
    );
    let friction_limited = braking.n > 0;
    let summary = Summary {
        surface: scenario.runway.surface.name.clone(),
        crosswind: scenario.landing.crosswind.name().to_string(),
        seed: options.seed,
        fdr_rate_hz: options.fdr.frame_rate_hz,
        fdr_noise: options.fdr.noise,
        fdr_quantised: options.fdr.quantise,
        step_rate_hz: scenario.landing.step_rate_hz,
        wheel_substeps: scenario.landing.wheel_substeps,
        rigid_body_integrator: scenario.landing.rigid_body_integrator,
        touchdown_time_s: td,
        stop_time_s: t_stop,
        stopping_distance_m: last.position_runway_m.x() - x_td,
        stop_position_m: last.position_runway_m.x(),
        runway_length_m: scenario.runway.length_m,
        overrun: last.position_runway_m.x() > scenario.runway.length_m,
        max_lateral_deviation_m: max_lat,
        ground_roll_time_s: t_stop - td,
        full_braking_start_s: fb_start,
        full_braking_end_s: fb_end,
        mu_true_mean_ground_roll: roll.mean(),
        mu_true_mean_full_braking: braking.mean(),
        mu_est_mean_ground_roll: est_roll,
        mu_est_mean_full_braking: est_brk,
        mu_est_error_full_braking: (est_brk - braking.mean()) / braking.mean(),
        mu_braking_est_mean_full_braking: est_brk_b,
        mu_lateral_true_mean_ground_roll: lat.mean(),
        mu_lateral_est_mean_ground_roll: est_lat,
        valid_estimates: estimates.iter().filter(|e| e.valid).count(),
        fdr_frames: frames.len(),
        braking_action: braking_action(est_brk_b, friction_limited),
        realtime_factor: t_stop / elapsed.max(1e-9),
    };
    Ok(LandingResult {
        truth,
        frames,
        estimates,
        summary,
    })
}
