//! The shared machinery: re-recording a kept truth gives exactly the frames
//! (and so the estimate) `run_landing` produced, and the baseline error
//! against the simulator's own aircraft is not zero.

use runway_friction_analysis::case::{score, truth_at, Context};
use runway_friction_sim::{CrosswindProfile, FdrConfig};

#[test]
fn re_recorded_estimate_equals_run_landings_own_and_baseline_error_is_not_zero() {
    let ctx = Context::default();
    let run = ctx.simulate("dry", CrosswindProfile::None, 1).unwrap();
    let fdr = FdrConfig::appendix_m();
    let frames = ctx.record(&run, &fdr).unwrap();
    assert_eq!(
        frames.len(),
        run.summary.fdr_frames,
        "one frame per recorder frame of the run"
    );
    let est = ctx
        .step
        .estimate(&ctx.aircraft, &ctx.estimator_config(&run, &fdr).unwrap(), &frames)
        .unwrap();
    let s = score(&run, &est);
    // Bit-identical to the in-process estimate inside run_landing.
    assert_eq!(s.mu_est_full_braking, run.summary.mu_est_mean_full_braking);
    assert_eq!(s.mu_est_ground_roll, run.summary.mu_est_mean_ground_roll);
    assert_eq!(
        s.mu_lateral_est_ground_roll,
        run.summary.mu_lateral_est_mean_ground_roll
    );
    // The estimator's file is an approximation of the truth: a real, small baseline error.
    assert!(
        s.error_full_braking.abs() > 1e-4 && s.error_full_braking.abs() < 0.05,
        "baseline error {}",
        s.error_full_braking
    );
    assert!(
        s.valid_full_braking > 20,
        "{} valid estimates in full braking",
        s.valid_full_braking
    );
    // The RMS of the instantaneous error is against the truth nearest each estimate's instant.
    assert!(s.rms_error_ground_roll.is_finite() && s.rms_error_ground_roll > 0.0);
    let t = truth_at(&run.truth, 5.0).unwrap();
    assert!(
        (t.time_s - 5.0).abs() <= 0.5 / ctx.step_rate_hz + 1e-9,
        "nearest truth sample {}",
        t.time_s
    );
}

#[test]
fn the_estimation_step_is_a_parameter() {
    use runway_friction_analysis::estimation::{self, EstimationConfig};
    use runway_friction_analysis::Offline;
    let cfg = EstimationConfig {
        surfaces: vec!["wet".into()],
        crosswinds: vec![],
        noise_scales: vec![],
        ..EstimationConfig::default()
    };
    let causal = estimation::run(&Context::default(), &cfg).unwrap();
    let ctx = Context {
        step: Box::new(Offline),
        ..Context::default()
    };
    let offline = estimation::run(&ctx, &cfg).unwrap();
    assert!(
        offline.estimation_step.contains("offline"),
        "{}",
        offline.estimation_step
    );
    let (a, b) = (
        causal.baseline("wet").unwrap().score,
        offline.baseline("wet").unwrap().score,
    );
    // The causal estimate of a frame is stamped with the instant it describes
    // (the window's centre), so inside the record the zero-phase offline
    // estimate is the same window at the same instant: identical averages
    // over full braking; they differ only at the record's ends.
    assert_eq!(a.mu_est_full_braking, b.mu_est_full_braking);
    assert!((a.mu_est_ground_roll - b.mu_est_ground_roll).abs() < 0.01 * a.mu_est_ground_roll);
}
