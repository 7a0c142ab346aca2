//! `monte-carlo` at a tiny size: deterministic whatever the thread count,
//! errors within the bound, zero spread gives zero change, re-simulating
//! every landing gives the same numbers as re-estimating one, statistics
//! agree with the runs.

use runway_friction_analysis::monte_carlo::{self, draw_errors, percentile, MonteCarloConfig};
use runway_friction_analysis::thesis::ThesisFigures;
use runway_friction_analysis::Context;

fn cfg(runs: usize) -> MonteCarloConfig {
    MonteCarloConfig {
        surfaces: vec!["snow-ice".into()],
        runs,
        seed: 3,
        ..MonteCarloConfig::default()
    }
}

fn pool(n: usize) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new().num_threads(n).build().unwrap()
}

#[test]
fn deterministic_bounded_and_consistent() {
    let ctx = Context::default();
    let c = cfg(12);
    let one = pool(1).install(|| monte_carlo::run(&ctx, &c)).unwrap();
    let two = pool(2).install(|| monte_carlo::run(&ctx, &c)).unwrap();
    for (a, b) in one.run_detail.iter().zip(&two.run_detail) {
        assert_eq!(a.errors, b.errors);
        assert_eq!(a.mu_est_full_braking, b.mu_est_full_braking);
    }
    for r in &one.run_detail {
        assert_eq!(r.errors.len(), one.params.len());
        assert!(r.errors.iter().all(|e| e.abs() <= c.bound), "{:?}", r.errors);
    }
    // Different runs draw different errors.
    assert_ne!(one.run_detail[0].errors, one.run_detail[1].errors);
    let s = &one.stats[0];
    let changes: Vec<f64> = one.run_detail.iter().map(|r| r.change[0]).collect();
    let mean = changes.iter().sum::<f64>() / changes.len() as f64;
    assert!((s.mean_change - mean).abs() < 1e-15);
    assert!(
        s.sd_change > 1e-4,
        "every parameter wrong at once spreads the estimate: {}",
        s.sd_change
    );
    let worst = changes.iter().fold(0.0f64, |m, c| m.max(c.abs()));
    assert_eq!(s.worst_abs_change, worst);
    assert!(s.min_change <= s.p05_change && s.p05_change <= s.p50_change);
    assert!(s.p50_change <= s.p95_change && s.p95_change <= s.max_change);
    assert_eq!(s.failed_runs, 0);

    let dir = tempfile::tempdir().unwrap();
    one.write(dir.path(), &ThesisFigures::builtin()).unwrap();
    let rows = csv::Reader::from_path(dir.path().join("runs.csv"))
        .unwrap()
        .records()
        .count();
    assert_eq!(rows, 12);
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("summary.json")).unwrap()).unwrap();
    assert_eq!(json["stats"][0]["surface"], "snow-ice");
    assert!(dir.path().join("histogram.png").exists() && dir.path().join("histogram.svg").exists());
}

#[test]
fn zero_spread_is_the_nominal_and_resimulation_agrees() {
    let ctx = Context::default();
    let mut c = cfg(2);
    c.sigma = 0.0;
    let r = monte_carlo::run(&ctx, &c).unwrap();
    assert!(r.run_detail.iter().all(|x| x.change[0] == 0.0));
    let c = cfg(2);
    let reuse = monte_carlo::run(&ctx, &c).unwrap();
    let resim = monte_carlo::run(
        &ctx,
        &MonteCarloConfig {
            resimulate: true,
            ..c
        },
    )
    .unwrap();
    assert!(resim.resimulated);
    for (a, b) in reuse.run_detail.iter().zip(&resim.run_detail) {
        assert_eq!(a.mu_est_full_braking, b.mu_est_full_braking);
    }
}

#[test]
fn draws_are_truncated_normal_and_percentiles_interpolate() {
    let e: Vec<f64> = (0..400).flat_map(|i| draw_errors(9, i, 5, 0.09, 0.27)).collect();
    assert!(e.iter().all(|x| x.abs() <= 0.27));
    let m = e.iter().sum::<f64>() / e.len() as f64;
    let sd = (e.iter().map(|x| (x - m).powi(2)).sum::<f64>() / e.len() as f64).sqrt();
    assert!(m.abs() < 0.01 && (sd - 0.09).abs() < 0.01, "mean {m}, sd {sd}");
    assert_eq!(percentile(&[0.0, 1.0, 2.0, 3.0], 0.5), 1.5);
    assert_eq!(percentile(&[0.0, 1.0, 2.0, 3.0], 1.0), 3.0);
}
