//! Where the calibrated sigma of the full-braking mean comes from, on
//! perturbed-file Monte Carlo landings: each correlated slot's mean over
//! the phase before the phase's averaging (rms over runs), and the
//! calibration's posterior per factor; perturbed files drawn with the
//! spoiler increment's own error; for the first three runs, the mass term
//! at fixed factors and through the calibration.
//! `cargo run --release -p integration-tests --example sigma_probe -- dry 20`
use estimator::calibrate::{estimate_calibrated, CalibrationConfig, FactorKind};
use estimator::Aircraft;
use integration_tests::calibration::*;

fn main() {
    let mut a = std::env::args().skip(1);
    let surface = a.next().unwrap_or("dry".into());
    let runs: u64 = a.next().map_or(20, |s| s.parse().unwrap());
    let ac = Aircraft::default_bizjet();
    let mut slot_ss = [0.0f64; estimator::sample::N_CORRELATED];
    let mut err_ss = 0.0;
    let mut sig_ss = 0.0;
    let mut fac_ss = [0.0f64; 8];
    for i in 0..runs {
        let seed = 9000 + i;
        let (sc, opts, r) = approach_landing(&surface, seed, true);
        let p = draw_perturbation_with(seed ^ 0x5eed, 0.27, true);
        let cfg = runway_friction_sim::estimator_config(&ac, &sc, &opts).unwrap();
        let s = p.samples(&offline_samples(&r));
        let pac = p.aircraft(&ac);
        let (c, prior, est) = estimate_calibrated(&pac, &cfg, &s, &CalibrationConfig::default()).unwrap();
        let (t0, t1) = (r.summary.full_braking_start_s, r.summary.full_braking_end_s);
        let ph: Vec<_> = est
            .iter()
            .filter(|e| e.valid && e.time_s >= t0 && e.time_s <= t1)
            .collect();
        if i < 3 {
            // The mass term per percent of mass: the estimator's (at fixed
            // factors, the a priori run) and the calibrated one (through
            // the calibration, estimate_calibrated).
            let per = |v: &[&estimator::Estimate]| {
                v.iter()
                    .map(|e| e.mu_braking_parts.correlated[estimator::sample::MASS_SLOT])
                    .sum::<f64>()
                    / v.len() as f64
                    / (100.0 * pac.uncertainty.mass_fraction)
            };
            let pr: Vec<_> = prior
                .iter()
                .filter(|e| e.valid && e.time_s >= t0 && e.time_s <= t1)
                .collect();
            println!(
                "  run {i}: mass term per percent of mass over full braking: at fixed factors {:+.2e}, through the calibration {:+.2e}",
                per(&pr),
                per(&ph)
            );
        }
        let n = ph.len() as f64;
        for (k, ss) in slot_ss.iter_mut().enumerate() {
            let m = ph.iter().map(|e| e.mu_braking_parts.correlated[k]).sum::<f64>() / n;
            *ss += m * m;
        }
        let ms = braking_mean_sigma(&r, &est);
        sig_ss += ms.sigma * ms.sigma;
        let truth = truth_main_tyre_mu(&r);
        if i < 3 {
            let p: Vec<f64> = ph
                .iter()
                .map(|e| e.time_s)
                .filter_map(|t| s.iter().find(|x| x.time_s >= t))
                .map(|x| x.attitude.pitch_rad.to_degrees())
                .collect();
            let (lo, hi) = p
                .iter()
                .fold((f64::MAX, f64::MIN), |(a, b), v| (a.min(*v), b.max(*v)));
            println!(
                "  run {i}: recorded pitch over full braking {lo:.2} .. {hi:.2} deg, {} frames",
                p.len()
            );
        }
        err_ss += (ms.mean - truth).powi(2);
        for (j, ss) in fac_ss.iter_mut().enumerate() {
            *ss += c.covariance[j][j];
        }
    }
    let rn = runs as f64;
    println!(
        "{surface}, {runs} runs: rms error {:.4}, rms sigma {:.4}",
        (err_ss / rn).sqrt(),
        (sig_ss / rn).sqrt()
    );
    let names = [
        "bias x",
        "bias y",
        "bias z",
        "mass",
        "drag",
        "lift",
        "thrust",
        "attitude res",
    ];
    for (k, ss) in slot_ss.iter().enumerate() {
        let v = (ss / rn).sqrt();
        if v > 0.0 {
            println!(
                "  slot {k:2} {:>14}: {v:.4}",
                if k < 8 { names[k] } else { "calibration" }
            );
        }
    }
    for (j, k) in FactorKind::ALL.iter().enumerate() {
        println!(
            "  posterior sigma {:>22}: {:.4}",
            k.name(),
            (fac_ss[j] / rn).sqrt()
        );
    }
}
