//! Does self-calibration move the braking mu towards the truth? One
//! approach landing per surface (Appendix M recorder with noise, the
//! correct aircraft file), the main-gear braking mu averaged over full
//! braking, uncalibrated and calibrated, against the truth's own main-gear
//! tyre coefficient (the mains' longitudinal friction over their normal
//! load) averaged over the same interval: like against like.
//! `cargo run --release -p integration-tests --example calibration_truth -- [seeds]`

use estimator::calibrate::{estimate_calibrated, CalibrationConfig};
use estimator::{estimate_offline, Aircraft, FdrSample};
use integration_tests::calibration::{braking_mean, describe};
use runway_friction_sim::tyre::Surface;
use runway_friction_sim::{estimator_config, run_landing, FdrConfig, RunOptions, Scenario};

fn main() {
    let seeds: u64 = std::env::args()
        .nth(1)
        .map_or(3, |s| s.parse().expect("seeds: an integer"));
    let ac = Aircraft::default_bizjet();
    println!("surface seed | truth main-tyre mu | uncalibrated (error) | calibrated (error)");
    for surface in ["dry", "wet", "snow-ice"] {
        for seed in 1..=seeds {
            let mut sc = Scenario::thesis(Surface::builtin(surface).expect("a built-in surface"));
            sc.landing.approach = Some(runway_friction_sim::autopilot::ApproachConfig::default());
            let mut fdr = FdrConfig::appendix_m();
            (fdr.noise, fdr.quantise, fdr.bias) = (true, true, true);
            let (wind_seed, fdr_seed) = runway_friction_sim::batch::run_seeds(seed, 0);
            fdr.seed = fdr_seed;
            let opts = RunOptions {
                fdr,
                seed: wind_seed,
                keep_truth: true,
                ..RunOptions::default()
            };
            let r = run_landing(&ac, &sc, &opts, |_| {}).expect("the landing runs");
            let (t0, t1) = (r.summary.full_braking_start_s, r.summary.full_braking_end_s);
            let (fric, load) =
                r.truth
                    .iter()
                    .filter(|t| t.time_s >= t0 && t.time_s <= t1)
                    .fold((0.0, 0.0), |(f, n), t| {
                        let (a, b) = (&t.gear[1], &t.gear[2]);
                        (
                            f + a.longitudinal_friction_n + b.longitudinal_friction_n,
                            n + a.normal_load_n + b.normal_load_n,
                        )
                    });
            let truth = fric / load;
            let cfg = estimator_config(&ac, &sc, &opts).expect("config");
            let samples: Vec<FdrSample> = r.frames.iter().map(|f| f.sample).collect();
            let plain = estimate_offline(ac.clone(), cfg.clone(), &samples).expect("estimate");
            let (cal, _, calibrated) =
                estimate_calibrated(&ac, &cfg, &samples, &CalibrationConfig::default()).expect("calibrate");
            let (u, _) = braking_mean(&r, &plain);
            let (c, _) = braking_mean(&r, &calibrated);
            println!(
                "{surface} {seed} | {truth:.4} | {u:.4} ({:+.2} %) | {c:.4} ({:+.2} %)",
                100.0 * (u / truth - 1.0),
                100.0 * (c / truth - 1.0)
            );
            if seed == 1 {
                println!("   {}", describe(&cal));
            }
        }
    }
}
