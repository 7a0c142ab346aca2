//! The self-calibration experiment shared by `tests/tests/calibration.rs`
//! and the `calibration_mc` example: a landing from the approach on the
//! simulator (its own aerodynamics and engines), estimated offline with the
//! correct aircraft file and with a perturbed one, each with and without
//! calibration.

use estimator::calibrate::{estimate_calibrated, Calibration, CalibrationConfig, FactorSet};
use estimator::uncertainty::{mean_sigma, MeanSigma, Mu};
use estimator::{estimate_offline, Aircraft, Estimate, FdrSample};
use runway_friction_sim::tyre::Surface;
use runway_friction_sim::{estimator_config, run_landing, FdrConfig, LandingResult, RunOptions, Scenario};

/// Multiplicative errors of the estimator's aircraft file: lift (every CL
/// term), drag (every CD term), thrust (the thrust model, here the recorded
/// net thrust) and mass (the recorded gross weight).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Perturbation {
    pub cl: f64,
    pub cd: f64,
    pub thrust: f64,
    pub mass: f64,
    /// The spoiler drag increment's own error on top of `cd` (1: it
    /// follows the drag scale): the error the file's `[uncertainty]`
    /// declares for it (`ground_drag_scale`'s prior is the drag fraction).
    pub spoiler: f64,
    /// The one sigma the perturbed file declares for its lift, drag,
    /// thrust and mass: the standard deviation of the distribution the
    /// factors were drawn from ([`draw_perturbation_with`]), or
    /// [`DECLARED_SIGMA`] for a hand-made perturbation.
    pub declared_sigma: f64,
}

/// The one-sigma the perturbed file declares for its lift, drag, thrust and
/// mass in `[uncertainty]` (the experimenter knows how far off it may be; a
/// file claiming the default 2-5 % while off by 25 % would make any sigma
/// coverage meaningless). The hand-made perturbations' (single factors);
/// a drawn one declares its distribution's ([`draw_perturbation_with`]).
pub const DECLARED_SIGMA: f64 = 0.135;

impl Perturbation {
    pub const NONE: Perturbation = Perturbation {
        cl: 1.0,
        cd: 1.0,
        thrust: 1.0,
        mass: 1.0,
        spoiler: 1.0,
        declared_sigma: DECLARED_SIGMA,
    };

    pub fn aircraft(&self, ac: &Aircraft) -> Aircraft {
        // Every CD term times cd: the spoiler increment follows the drag
        // scale when `ground_drag_scale` is 1 (its scale is additive,
        // `drag_scale + ground_drag_scale - 1`; setting it to cd as well
        // scaled the spoiler drag by 2 cd - 1).
        let mut a = FactorSet {
            lift_scale: self.cl,
            drag_scale: self.cd,
            ground_drag_scale: self.spoiler,
            ..FactorSet::default()
        }
        .apply_to_aircraft(ac);
        a.mass.mass_kg *= self.mass;
        if *self != Perturbation::NONE {
            let u = &mut a.uncertainty;
            let sd = self.declared_sigma;
            u.lift_fraction = Some(sd);
            u.drag_fraction = Some(sd);
            u.thrust_fraction = sd;
            u.mass_fraction = sd;
        }
        a
    }

    pub fn samples(&self, s: &[FdrSample]) -> Vec<FdrSample> {
        s.iter()
            .map(|x| {
                let mut o = *x;
                o.net_thrust_n.iter_mut().for_each(|t| *t *= self.thrust);
                o.mass_kg *= self.mass;
                o
            })
            .collect()
    }
}

/// A landing from the default approach (400 ft, 3 deg, 4 s free roll) on a
/// built-in surface, Appendix M recorder (8 Hz) with noise, quantisation
/// and bias when `noise`; the simulator's truth frames kept (for
/// [`truth_main_tyre_mu`]).
pub fn approach_landing(surface: &str, seed: u64, noise: bool) -> (Scenario, RunOptions, LandingResult) {
    approach_landing_with_free_roll(surface, seed, noise, None)
}

/// [`approach_landing`] with the free roll (touchdown to braking) set to
/// `free_roll_s` instead of the approach default.
pub fn approach_landing_with_free_roll(
    surface: &str,
    seed: u64,
    noise: bool,
    free_roll_s: Option<f64>,
) -> (Scenario, RunOptions, LandingResult) {
    landing(
        surface,
        seed,
        RecorderErrors::from_noise(noise),
        free_roll_s,
        true,
    )
}

/// Which of the recorder's errors a landing draws.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RecorderErrors {
    /// Exact values at the Appendix M rates (no noise, quantisation, bias).
    None,
    /// Noise and quantisation, no accelerometer bias.
    NoiseAndQuantisation,
    /// Noise, quantisation and the declared accelerometer biases.
    All,
}

impl RecorderErrors {
    fn from_noise(noise: bool) -> Self {
        if noise {
            RecorderErrors::All
        } else {
            RecorderErrors::None
        }
    }
}

/// [`approach_landing_with_truth`] with the recorder's errors chosen.
pub fn approach_landing_with_truth_and_errors(
    surface: &str,
    seed: u64,
    errors: RecorderErrors,
) -> (Scenario, RunOptions, LandingResult) {
    landing(surface, seed, errors, None, true)
}

fn landing(
    surface: &str,
    seed: u64,
    errors: RecorderErrors,
    free_roll_s: Option<f64>,
    keep_truth: bool,
) -> (Scenario, RunOptions, LandingResult) {
    let noise = errors != RecorderErrors::None;
    let bias = errors == RecorderErrors::All;
    let ac = Aircraft::default_bizjet();
    let mut sc = Scenario::thesis(Surface::builtin(surface).expect("a built-in surface"));
    let mut approach = runway_friction_sim::autopilot::ApproachConfig::default();
    if let Some(f) = free_roll_s {
        approach.free_roll_s = f;
    }
    sc.landing.approach = Some(approach);
    let mut fdr = FdrConfig::appendix_m();
    fdr.noise = noise;
    fdr.quantise = noise;
    fdr.bias = bias;
    // A probe's knob (the aero_probe example, docs/estimator.md "Held slow
    // parameters"): every channel sampled at most this often (s).
    // `PROBE_CHANNELS`: only these (indices of `FdrConfig::parameters`,
    // comma-separated).
    if let Ok(v) = std::env::var("PROBE_INTERVAL_S") {
        let dt: f64 = v.parse().expect("PROBE_INTERVAL_S");
        let only: Option<Vec<usize>> = std::env::var("PROBE_CHANNELS")
            .ok()
            .map(|c| c.split(',').map(|i| i.parse().expect("PROBE_CHANNELS")).collect());
        for (i, p) in fdr.params_mut().into_iter().enumerate() {
            if only.as_ref().is_none_or(|o| o.contains(&i)) {
                p.interval_s = p.interval_s.min(dt);
            }
        }
    }
    let (wind_seed, fdr_seed) = runway_friction_sim::batch::run_seeds(seed, 0);
    fdr.seed = fdr_seed;
    if bias {
        // Accelerometer biases as the aircraft file declares them
        // (`uncertainty.specific_force_bias_mps2`, one sigma 0.0196 m/s^2 =
        // 2 mg per axis): the Appendix M recorder's own specs carry none.
        let sigma_g = Aircraft::default_bizjet().uncertainty.specific_force_bias_mps2 / estimator::G0_MPS2;
        let mut z = normal_stream(fdr_seed ^ 0xb1a5);
        fdr.long_accel.bias = sigma_g * z();
        fdr.lat_accel.bias = sigma_g * z();
        fdr.normal_accel.bias = sigma_g * z();
    }
    // The pitch's quantisation grid at a random origin per landing: the
    // recorder adds its noise, the harness quantises (below).
    let pitch_grid = (noise && fdr.pitch.resolution > 0.0).then(|| {
        let step_deg = fdr.pitch.resolution;
        fdr.pitch.resolution = 0.0;
        let origin_deg = step_deg * (uniform_stream(fdr_seed ^ 0x9a1d)() - 0.5);
        (step_deg, origin_deg)
    });
    let opts = RunOptions {
        fdr,
        seed: wind_seed,
        keep_truth,
        ..RunOptions::default()
    };
    let mut r = run_landing(&ac, &sc, &opts, |_| {}).expect("the landing runs");
    // Every landing of the Monte Carlo flies the same roll, so with the
    // recorder's grid at 0 every run's pitch carries the same quantisation
    // error, and a coverage count over runs would test one draw of it. The
    // file's sigma claims a uniform error of unknown phase (attitude_rad,
    // 0.5 deg / sqrt 12): what a fleet of landings whose attitudes differ by
    // fractions of a degree (weight, trim, runway slope) gives. So the
    // grid's origin is drawn per landing, uniform over one step. (The
    // run's own in-process estimates, `r.estimates` and the summary's
    // estimated means, saw the pitch before this quantisation; the harness
    // estimates offline from the frames.)
    if let Some((step_deg, origin_deg)) = pitch_grid {
        for f in &mut r.frames {
            let p = f.sample.attitude.pitch_rad.to_degrees() - origin_deg;
            f.sample.attitude.pitch_rad = ((p / step_deg).round() * step_deg + origin_deg).to_radians();
        }
    }
    (sc, opts, r)
}

/// [`approach_landing`] (noise on) keeping the simulator's truth frames,
/// for [`truth_main_tyre_mu`].
pub fn approach_landing_with_truth(surface: &str, seed: u64) -> (Scenario, RunOptions, LandingResult) {
    landing(surface, seed, RecorderErrors::All, None, true)
}

/// [`approach_landing_with_truth`] with the recorder's noise, quantisation
/// and bias off (the model's own error, alone).
pub fn approach_landing_exact_with_truth(surface: &str, seed: u64) -> (Scenario, RunOptions, LandingResult) {
    landing(surface, seed, RecorderErrors::None, None, true)
}

/// The truth's own main-gear tyre coefficient over full braking: the mains'
/// longitudinal friction over their normal load, summed over the truth
/// frames of [`braking_interval`] (the quantity the estimator's
/// `mu_braking` measures, over the same interval: like against like).
/// Needs a landing run with `keep_truth`.
pub fn truth_main_tyre_mu(r: &LandingResult) -> f64 {
    let (t0, t1) = braking_interval(r);
    r.truth_main_gear_mu_between(t0, t1)
        .expect("no truth frames in full braking (run with keep_truth)")
}

/// The interval both sides of a comparison average over: full braking
/// (antiskid active under pilot braking) shrunk at both ends by the
/// estimator's half window plus a frame. An estimate within half a window
/// of brake application or release is smoothed over frames on both sides
/// of it (the 1 s window's quadratic fit), so it is not a braking frame's
/// estimate, and averaged with the rest it biased the mean towards the
/// rolling level: -0.6 pp on the dry landing, and by an amount that
/// depended on the accelerometer's sample rate (4 Hz held -0.57 %, 8 Hz
/// -1.08 %; shrunk, +0.04 and -0.03 %: docs/estimator.md, "Against the
/// truth").
pub fn braking_interval(r: &LandingResult) -> (f64, f64) {
    let dt = match r.frames.as_slice() {
        [a, b, ..] => b.sample.time_s - a.sample.time_s,
        _ => 0.0,
    };
    let cfg = estimator::EstimatorConfig {
        sample_interval_s: dt,
        ..estimator::EstimatorConfig::default()
    };
    let edge = cfg
        .window_samples()
        .map_or(0.0, |n| ((n - 1) / 2) as f64 * dt + dt);
    (
        r.summary.full_braking_start_s + edge,
        r.summary.full_braking_end_s - edge,
    )
}

/// The correct aircraft file on one landing kept with its truth: the mean
/// full-braking `mu_braking` uncalibrated and calibrated, and the
/// calibration.
pub struct TruthComparison {
    pub truth: f64,
    pub uncalibrated: f64,
    pub calibrated: f64,
    /// The reported sigma of each mean ([`braking_mean`]).
    pub uncalibrated_sigma: f64,
    pub calibrated_sigma: f64,
    pub calibration: Calibration,
}

impl TruthComparison {
    pub fn uncalibrated_error(&self) -> f64 {
        self.uncalibrated / self.truth - 1.0
    }
    pub fn calibrated_error(&self) -> f64 {
        self.calibrated / self.truth - 1.0
    }
    /// What calibration changes on the correct file.
    pub fn change(&self) -> f64 {
        self.calibrated / self.uncalibrated - 1.0
    }
}

/// Estimate a landing run with the truth kept, with the correct file,
/// uncalibrated and calibrated with `cal`.
pub fn compare_with_truth(
    sc: &Scenario,
    opts: &RunOptions,
    r: &LandingResult,
    cal: &CalibrationConfig,
) -> TruthComparison {
    compare_with_truth_model(sc, opts, r, cal, TruthModel::default())
}

/// How much of the truth's own model the estimator is given
/// ([`compare_with_truth_model`]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TruthModel {
    /// The truth's aerodynamic force and moment at each frame
    /// (`use_external_aero`).
    pub aero: bool,
    /// The truth's engine geometry (position, incidence, toe) in the file,
    /// declared exact (`thrust_incidence_rad` 0): the shipped file's thrust
    /// line is 2.0 deg, the truth's 2.5 deg.
    pub thrust_line: bool,
    /// Overrides the file's declared thrust-line sigma
    /// (`uncertainty.thrust_incidence_rad`).
    pub thrust_incidence_sigma_rad: Option<f64>,
}

/// [`compare_with_truth`] with parts of the truth's own model given
/// ([`TruthModel`]): with both, a model that is right in its
/// aerodynamics and its thrust geometry, so that what calibration changes
/// is what it fits of the recorder (thrust, biases, rolling resistance) and
/// of what is left (gear, tyres, mass properties), not of the file's
/// aerodynamics.
pub fn compare_with_truth_model(
    sc: &Scenario,
    opts: &RunOptions,
    r: &LandingResult,
    cal: &CalibrationConfig,
    model: TruthModel,
) -> TruthComparison {
    let mut ac = Aircraft::default_bizjet();
    if model.thrust_line {
        let truth = runway_friction_sim::truth::TruthAircraft::default_bizjet();
        assert_eq!(
            truth.engines.len(),
            ac.engines.len(),
            "the truth's engines against the file's"
        );
        for (e, t) in ac.engines.iter_mut().zip(&truth.engines) {
            e.position_m = t.position_m;
            e.incidence_rad = t.incidence_rad;
            e.toe_rad = t.toe_rad;
        }
        // The truth's geometry is known exactly: the file declares no
        // thrust-line uncertainty (the shipped file declares 0.5 deg).
        ac.uncertainty.thrust_incidence_rad = 0.0;
    }
    if let Some(sigma) = model.thrust_incidence_sigma_rad {
        ac.uncertainty.thrust_incidence_rad = sigma;
    }
    let truth_aero = model.aero;
    let mut cfg = estimator_config(&ac, sc, opts).expect("config");
    let mut samples = offline_samples(r);
    if truth_aero {
        cfg.use_external_aero = true;
        for s in &mut samples {
            let i = r
                .truth
                .partition_point(|t| t.time_s < s.time_s)
                .min(r.truth.len() - 1);
            let t = &r.truth[i];
            s.external_aero = Some(estimator::ExternalAero {
                force_body_n: t.aero_force_body_n,
                moment_body_n_m: t.aero_moment_body_n_m,
            });
        }
    }
    let plain = estimate_offline(ac.clone(), cfg.clone(), &samples).expect("estimate");
    let (calibration, _, calibrated) = estimate_calibrated(&ac, &cfg, &samples, cal).expect("calibrate");
    let ((uncalibrated, uncalibrated_sigma), (calibrated, calibrated_sigma)) =
        (braking_mean(r, &plain), braking_mean(r, &calibrated));
    TruthComparison {
        truth: truth_main_tyre_mu(r),
        uncalibrated,
        calibrated,
        uncalibrated_sigma,
        calibrated_sigma,
        calibration,
    }
}

/// Mean `mu_braking` over the valid estimates of [`braking_interval`], with the
/// sigma of that mean ([`mean_sigma`]: the correlated part kept, the noise
/// averaged down) and, for comparison, the rules it replaces.
pub fn braking_mean(r: &LandingResult, e: &[Estimate]) -> (f64, f64) {
    let m = braking_mean_sigma(r, e);
    (m.mean, m.sigma)
}

/// [`braking_mean`] in full.
pub fn braking_mean_sigma(r: &LandingResult, e: &[Estimate]) -> MeanSigma {
    let (t0, t1) = braking_interval(r);
    mean_sigma(
        e.iter().filter(|e| e.valid && e.time_s >= t0 && e.time_s <= t1),
        Mu::Braking,
    )
    .expect("valid estimates in full braking")
}

/// One landing estimated four ways.
#[derive(Clone, Debug)]
pub struct Outcome {
    /// Correct file, no calibration: the reference.
    pub nominal: f64,
    /// Correct file, calibrated.
    pub nominal_calibrated: f64,
    /// Perturbed file, no calibration, and its reported sigma.
    pub perturbed: f64,
    pub perturbed_sigma: f64,
    /// Perturbed file, calibrated, and its reported sigma.
    pub calibrated: f64,
    pub calibrated_sigma: f64,
    /// The two means in full ([`braking_mean_sigma`]: the parts, the old
    /// rules).
    pub perturbed_mean: MeanSigma,
    pub calibrated_mean: MeanSigma,
    pub calibration: Calibration,
    /// The simulator's mean full-braking mu (its summary).
    pub truth: f64,
    /// The truth's own main-gear tyre coefficient over full braking
    /// ([`truth_main_tyre_mu`]): what `mu_braking` measures.
    pub truth_tyre: f64,
    pub perturbation: Perturbation,
}

impl Outcome {
    pub fn change_uncalibrated(&self) -> f64 {
        self.perturbed / self.nominal - 1.0
    }
    pub fn change_calibrated(&self) -> f64 {
        self.calibrated / self.nominal - 1.0
    }
}

/// Estimate `r` with the correct and the perturbed file, with and without
/// calibration (`r` run with its truth kept, as [`approach_landing`] does).
pub fn evaluate(sc: &Scenario, opts: &RunOptions, r: &LandingResult, p: Perturbation) -> Outcome {
    evaluate_with(sc, opts, r, p, &CalibrationConfig::default())
}

/// [`evaluate`] with the calibration's settings.
pub fn evaluate_with(
    sc: &Scenario,
    opts: &RunOptions,
    r: &LandingResult,
    p: Perturbation,
    cal: &CalibrationConfig,
) -> Outcome {
    let ac = Aircraft::default_bizjet();
    let cfg = estimator_config(&ac, sc, opts).expect("config");
    let samples = offline_samples(r);
    let nominal = estimate_offline(ac.clone(), cfg.clone(), &samples).expect("estimate");
    let (_, _, nominal_cal) = estimate_calibrated(&ac, &cfg, &samples, cal).expect("calibrate");
    let pac = p.aircraft(&ac);
    let ps = p.samples(&samples);
    let (calibration, prior, calibrated) = estimate_calibrated(&pac, &cfg, &ps, cal).expect("calibrate");
    let perturbed_mean = braking_mean_sigma(r, &prior);
    let calibrated_mean = braking_mean_sigma(r, &calibrated);
    Outcome {
        nominal: braking_mean(r, &nominal).0,
        nominal_calibrated: braking_mean(r, &nominal_cal).0,
        perturbed: perturbed_mean.mean,
        perturbed_sigma: perturbed_mean.sigma,
        calibrated: calibrated_mean.mean,
        calibrated_sigma: calibrated_mean.sigma,
        perturbed_mean,
        calibrated_mean,
        calibration,
        truth: r.summary.mu_true_mean_full_braking,
        truth_tyre: truth_main_tyre_mu(r),
        perturbation: p,
    }
}

/// A one-line account of a calibration's factors.
pub fn describe(c: &Calibration) -> String {
    c.factors
        .iter()
        .chain(&c.airborne_factors)
        .map(|f| match f.sigma {
            Some(s) => format!("{} {:.4}+-{:.4}", f.name, f.value, s),
            None => format!("{} {:?}", f.name, f.status),
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// The landing's recorder frames as the offline path reads them
/// (`ingest::estimate_recording`): the slow parameters the frames hold
/// interpolated between their samples ([`estimator::held`]).
pub fn offline_samples(r: &LandingResult) -> Vec<FdrSample> {
    let frames: Vec<FdrSample> = r.frames.iter().map(|f| f.sample).collect();
    estimator::held::reconstruct_held(&frames).0
}

/// Uniform draws on (0, 1) from a deterministic stream of `seed`.
fn uniform_stream(seed: u64) -> impl FnMut() -> f64 {
    let mut state = seed;
    move || {
        state = runway_friction_sim::batch::run_seeds(state, 7).0;
        ((state >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }
}

/// Standard normal draws from a deterministic stream of `seed`.
fn normal_stream(seed: u64) -> impl FnMut() -> f64 {
    let mut uniform = uniform_stream(seed);
    move || {
        let (u1, u2) = (uniform(), uniform());
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }
}

/// The standard deviation of a unit normal truncated to `[-k, k]`:
/// `sqrt(1 - 2 k phi(k) / (2 Phi(k) - 1))`, by Simpson's rule over the
/// density (0.880 at `k = 2`).
pub fn truncated_normal_sd(k: f64) -> f64 {
    let n = 2000;
    let h = 2.0 * k / n as f64;
    let (mut m0, mut m2) = (0.0, 0.0);
    for i in 0..=n {
        let z = -k + i as f64 * h;
        let w = if i == 0 || i == n {
            1.0
        } else if i % 2 == 1 {
            4.0
        } else {
            2.0
        };
        let p = w * (-0.5 * z * z).exp();
        m0 += p;
        m2 += p * z * z;
    }
    (m2 / m0).sqrt()
}

/// A draw of the four factors, each `1 + e` with `e` normal (sigma
/// `bound / 2`) truncated to `[-bound, bound]` (redrawn outside), from a
/// deterministic stream of `seed`; the spoiler increment follows the drag.
/// The file declares the truncated distribution's standard deviation,
/// `bound / 2` times [`truncated_normal_sd`] of 2 (0.119 for the issue's
/// +-27 %): declaring the untruncated `bound / 2` (0.135) overstated every
/// factor's error by 14 %, and a sigma built on it over-covered.
pub fn draw_perturbation(seed: u64, bound: f64) -> Perturbation {
    draw_perturbation_with(seed, bound, false)
}

/// [`draw_perturbation`], with `spoiler_independent` the spoiler drag
/// increment's own error drawn as well (the same distribution, after the
/// four, so the four are the same draws).
pub fn draw_perturbation_with(seed: u64, bound: f64, spoiler_independent: bool) -> Perturbation {
    let mut state = seed;
    let mut uniform = || {
        state = runway_friction_sim::batch::run_seeds(state, 7).0;
        ((state >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    };
    let mut e = || loop {
        // Box-Muller.
        let (u1, u2) = (uniform(), uniform());
        let z = (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos();
        let x = 0.5 * bound * z;
        if x.abs() <= bound {
            return 1.0 + x;
        }
    };
    let (cl, cd, thrust, mass) = (e(), e(), e(), e());
    Perturbation {
        cl,
        cd,
        thrust,
        mass,
        spoiler: if spoiler_independent { e() } else { 1.0 },
        declared_sigma: 0.5 * bound * truncated_normal_sd(2.0),
    }
}
