//! Pointwise checks of the estimator against the truth, instant by instant
//! rather than as phase averages: the aircraft-level coefficient, the
//! main-gear braking coefficient against the main tyres' own coefficient,
//! the per-gear normal loads and the nose share, and the estimator's
//! external-aerodynamics path on a landing.
//!
//! Setting: the thesis landing (wet and dry), exact 50 Hz recording with the
//! radio height (no quantisation, no noise) and the shortest filter window,
//! so what remains is the estimator's own error (its aircraft file against
//! the truth's aerodynamics, its quasi-static gear model against the
//! truth's struts, its filter) and not the recorder's. Every estimate is
//! paired with the truth sample at the time it describes (the estimate's
//! own time stamp, i.e. after the filter delay); the truth is also averaged
//! over the estimator's window centred on that time, which is what a
//! linear-phase smoothing filter can at best return. Figures in
//! docs/simulator.md (`cargo test --release -p runway-friction-sim --test
//! pointwise -- --nocapture`).

use estimator::{Aircraft, Estimate, Estimator, ExternalAero};
use runway_friction_sim::landing::estimator_config;
use runway_friction_sim::tyre::Surface;
use runway_friction_sim::{run_landing, FdrConfig, LandingResult, RunOptions, Scenario, TruthSample};
use std::sync::OnceLock;

/// Measured RMS figures (docs/simulator.md), asserted at 1.25 times.
const WET_MU_RMS: f64 = 0.0052;
const DRY_BRAKING_RMS: f64 = 0.0115;
const WET_BRAKING_RMS: f64 = 0.0061;

/// Filter window (frames) for noise-free frames, as in `tests/landing.rs`.
const WINDOW: usize = 9;
const FRAME_RATE_HZ: f64 = 50.0;

fn options() -> RunOptions {
    let mut fdr = FdrConfig::high_rate(FRAME_RATE_HZ);
    fdr.quantise = false;
    fdr.record_aero_height = true;
    let mut opts = RunOptions {
        fdr,
        keep_truth: true,
        ..RunOptions::default()
    };
    opts.estimator.filter_window_samples = WINDOW;
    opts
}

fn scenario(surface: &str) -> Scenario {
    Scenario::thesis(Surface::builtin(surface).unwrap())
}

fn landing(surface: &str) -> &'static LandingResult {
    static DRY: OnceLock<LandingResult> = OnceLock::new();
    static WET: OnceLock<LandingResult> = OnceLock::new();
    let cell = match surface {
        "dry" => &DRY,
        "wet" => &WET,
        _ => unreachable!(),
    };
    cell.get_or_init(|| {
        run_landing(
            &Aircraft::default_bizjet(),
            &scenario(surface),
            &options(),
            |_| {},
        )
        .unwrap()
    })
}

/// The truth sample at `time_s` (the truth has one per step from t = 0).
fn truth_at(r: &LandingResult, time_s: f64) -> &TruthSample {
    let dt = 1.0 / r.summary.step_rate_hz;
    let k = ((time_s / dt).round() as usize).min(r.truth.len() - 1);
    let t = &r.truth[k];
    assert!((t.time_s - time_s).abs() < 1e-6, "no truth sample at {time_s} s");
    t
}

/// Mean of `f` over the truth samples inside the estimator's window
/// centred on `time_s`.
fn truth_window_mean(r: &LandingResult, time_s: f64, f: impl Fn(&TruthSample) -> f64) -> f64 {
    let half = 0.5 * (WINDOW - 1) as f64 / FRAME_RATE_HZ;
    let (sum, n) = r
        .truth
        .iter()
        .filter(|t| (t.time_s - time_s).abs() <= half + 1e-9)
        .fold((0.0, 0usize), |(s, n), t| (s + f(t), n + 1));
    sum / n as f64
}

/// Valid estimates inside full braking (truth's flag at the estimate's time).
fn full_braking<'a>(r: &'a LandingResult, estimates: &'a [Estimate]) -> Vec<(&'a Estimate, &'a TruthSample)> {
    estimates
        .iter()
        .filter(|e| e.valid && e.time_s > 0.0)
        .map(|e| (e, truth_at(r, e.time_s)))
        .filter(|(_, t)| t.full_braking)
        .collect()
}

fn rms(v: impl Iterator<Item = f64>) -> f64 {
    let (s, n) = v.fold((0.0, 0usize), |(s, n), x| (s + x * x, n + 1));
    (s / n as f64).sqrt()
}

/// Main-gear tyre coefficient of the truth: the mains' friction along the
/// heading over their normal load.
fn main_tyre_mu(t: &TruthSample) -> f64 {
    let (l, r) = (&t.gear[1], &t.gear[2]);
    (l.longitudinal_friction_n + r.longitudinal_friction_n) / (l.normal_load_n + r.normal_load_n)
}

/// The instantaneous aircraft-level coefficient: RMS of the estimate
/// against the truth at the instant each estimate describes. The truth
/// ripples with the antiskid's cycle (its standard deviation over full
/// braking is printed); the estimate follows it to within the RMS below
/// (tried: stamping the estimates two frames, 40 ms, early raises it to
/// 0.0205 dry).
#[test]
fn instantaneous_mu_error_rms_over_full_braking() {
    // (surface, measured RMS) in docs/simulator.md; asserted at 1.25 times.
    for (surface, documented_rms) in [("dry", 0.0091), ("wet", WET_MU_RMS)] {
        let r = landing(surface);
        let pts = full_braking(r, &r.estimates);
        assert!(
            pts.len() > 300,
            "{surface}: {} estimates in full braking",
            pts.len()
        );
        let n = pts.len() as f64;
        let e_rms = rms(pts.iter().map(|(e, t)| e.mu_longitudinal - t.mu_true));
        let mean_err = pts
            .iter()
            .map(|(e, t)| e.mu_longitudinal - t.mu_true)
            .sum::<f64>()
            / n;
        let mean_true = pts.iter().map(|(_, t)| t.mu_true).sum::<f64>() / n;
        let spread = rms(pts.iter().map(|(_, t)| t.mu_true - mean_true));
        println!(
            "{surface}: {} estimates; RMS error {e_rms:.5} (mean {mean_err:+.5}); truth standard deviation {spread:.5}",
            pts.len()
        );
        assert!(e_rms < 1.25 * documented_rms, "{surface}: RMS {e_rms}");
        // Tracking, not a constant: well inside the truth's own variation.
        assert!(e_rms < 0.6 * spread, "{surface}: RMS {e_rms} vs spread {spread}");
    }
}

/// The estimator's main-gear braking coefficient (friction less the nose
/// wheel's rolling resistance, over the main-gear load) against the main
/// tyres' own coefficient in the truth, instant by instant.
#[test]
fn braking_mu_matches_the_main_gear_tyre_mu() {
    for (surface, documented_rms) in [("dry", DRY_BRAKING_RMS), ("wet", WET_BRAKING_RMS)] {
        let r = landing(surface);
        let pts = full_braking(r, &r.estimates);
        let n = pts.len() as f64;
        let mean_est = pts.iter().map(|(e, _)| e.mu_braking).sum::<f64>() / n;
        // Phase means of the truth over every step (sampled at the frames
        // only, the antiskid's ripple aliases into the mean by ~0.002).
        let fb: Vec<&TruthSample> = r.truth.iter().filter(|t| t.full_braking).collect();
        let mean_tyre = fb.iter().map(|t| main_tyre_mu(t)).sum::<f64>() / fb.len() as f64;
        let mean_aircraft = fb.iter().map(|t| t.mu_true).sum::<f64>() / fb.len() as f64;
        let e_rms = rms(pts.iter().map(|(e, t)| e.mu_braking - main_tyre_mu(t)));
        println!(
            "{surface}: main-gear tyre mu {mean_tyre:.5}, estimated braking mu {mean_est:.5} (error {:+.5}), RMS {e_rms:.5}; aircraft-level mu {mean_aircraft:.5}",
            mean_est - mean_tyre
        );
        // The braking coefficient is the mains', well above the aircraft's
        // (the unbraked nose wheel carries ~20 % of the load under braking).
        assert!(
            mean_tyre > 1.15 * mean_aircraft,
            "{surface}: {mean_tyre} vs {mean_aircraft}"
        );
        // The mean error is the aircraft file's model gap scaled to the
        // mains (+0.06 % dry, +0.28 % wet of the aircraft-level mu: 0.0003,
        // 0.0012), within 0.002.
        assert!(
            (mean_est - mean_tyre).abs() < 0.002,
            "{surface}: {mean_est} vs {mean_tyre}"
        );
        assert!(e_rms < 1.25 * documented_rms, "{surface}: RMS {e_rms}");
    }
}

/// Per-gear normal loads: the estimator's quasi-static moment balance
/// against the truth's struts, gear by gear, and its nose share against
/// the truth's and against static + (a/g) h / l.
#[test]
fn per_gear_normal_loads_and_the_nose_share_follow_the_truth() {
    let truth_ac = runway_friction_sim::TruthAircraft::default_bizjet();
    let [nose, left, right] = truth_ac.gear_contacts_from_cg();
    let x_main = 0.5 * (left.x() + right.x());
    let wheelbase = nose.x() - x_main;
    let static_share = -x_main / wheelbase;
    let h = 0.5 * (left.z() + right.z());
    for surface in ["dry", "wet"] {
        let r = landing(surface);
        let pts = full_braking(r, &r.estimates);
        let weight = r.truth[0].mass_kg * estimator::G0_MPS2;
        for (g, name) in ["nose", "left", "right"].iter().enumerate() {
            let err = rms(pts.iter().map(|(e, _)| {
                e.gear[g].normal_load_n - truth_window_mean(r, e.time_s, |t| t.gear[g].normal_load_n)
            }));
            println!(
                "{surface}: {name} gear normal load RMS error {err:.0} N ({:.4} of the weight)",
                err / weight
            );
            assert!(err < 0.01 * weight, "{surface} {name}: RMS {err} N");
        }
        let (mut dev_truth, mut dev_law) = (0.0, 0.0);
        for (e, _) in &pts {
            let share_est = e.gear[0].normal_load_n / e.total_normal_load_n;
            let share_truth =
                truth_window_mean(r, e.time_s, |t| t.gear[0].normal_load_n / t.total_normal_load_n);
            let decel = -truth_window_mean(r, e.time_s, |t| t.specific_force_body_mps2.x());
            let law = static_share + decel / estimator::G0_MPS2 * h / wheelbase;
            dev_truth += (share_est - share_truth) / pts.len() as f64;
            dev_law += (share_est - law) / pts.len() as f64;
        }
        println!("{surface}: estimated nose share minus truth {dev_truth:+.4}, minus static + (a/g) h/l {dev_law:+.4}");
        assert!(
            dev_truth.abs() < 0.005,
            "{surface}: nose share off the truth by {dev_truth}"
        );
        // The law leaves out the flap pitching moment and the thrust line
        // (one-sided, see tests/gear_loads.rs): the estimator, which models
        // both, sits above it by about as much as the truth does.
        assert!(
            (0.0..0.025).contains(&dev_law),
            "{surface}: nose share off the law by {dev_law}"
        );
    }
}

/// The estimator's external-aerodynamics path on a landing: fed the truth's
/// own aerodynamic force and moment at each frame, it no longer carries its
/// aircraft file's model gap (+0.28 % wet with the file), so the
/// full-braking estimate is the truth to the filter's own error. On the
/// 1 kHz single-rate reference truth: the default scheme's own error in the
/// mean true mu (+0.06 % wet, docs/simulator.md "Step-size study") is of
/// the size of the figure checked.
#[test]
fn external_aero_from_the_truth_removes_the_model_gap() {
    let ac = Aircraft::default_bizjet();
    let mut sc = scenario("wet");
    sc.landing.step_rate_hz = 1000.0;
    sc.landing.wheel_substeps = 1;
    let opts = options();
    let reference = run_landing(&ac, &sc, &opts, |_| {}).unwrap();
    let r = &reference;
    let mut cfg = estimator_config(&ac, &sc, &opts).unwrap();
    cfg.use_external_aero = true;
    let mut est = Estimator::new(ac.clone(), cfg).unwrap();
    let estimates: Vec<Estimate> = r
        .frames
        .iter()
        .map(|f| {
            let mut s = f.sample;
            let t = truth_at(r, s.time_s);
            s.external_aero = Some(ExternalAero {
                force_body_n: t.aero_force_body_n,
                moment_body_n_m: t.aero_moment_body_n_m,
            });
            est.step(&s)
        })
        .collect();
    let (a, b) = (r.summary.full_braking_start_s, r.summary.full_braking_end_s);
    let mean = |v: &[Estimate]| {
        let in_fb: Vec<f64> = v
            .iter()
            .filter(|e| e.valid && e.time_s >= a - 1e-9 && e.time_s <= b + 1e-9)
            .map(|e| e.mu_longitudinal)
            .collect();
        assert!(in_fb.len() > 300, "{} estimates in full braking", in_fb.len());
        in_fb.iter().sum::<f64>() / in_fb.len() as f64
    };
    let truth = r.summary.mu_true_mean_full_braking;
    let err_file = mean(&r.estimates) / truth - 1.0;
    let err_ext = mean(&estimates) / truth - 1.0;
    let e_rms = rms(full_braking(r, &estimates)
        .iter()
        .map(|(e, t)| e.mu_longitudinal - t.mu_true));
    println!(
        "wet: full-braking error with the aircraft file {:+.3} %, with the truth's aero supplied {:+.3} % (pointwise RMS {e_rms:.5}, with the file {WET_MU_RMS})",
        100.0 * err_file,
        100.0 * err_ext
    );
    assert!(err_file > 0.002, "the file's model gap is there: {err_file}");
    assert!(err_ext.abs() < 0.0005, "external aero: error {err_ext}");
    assert!(err_ext.abs() < 0.25 * err_file, "{err_ext} vs {err_file}");
}
