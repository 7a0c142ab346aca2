//! Cost of the real-time calibration per recorder frame: the online
//! calibrator (ten estimator steps, the row bookkeeping and, while
//! collecting, a fit on every frame that committed rows) against the plain
//! estimator, over one simulated approach landing (8 Hz, 4 s free roll).
//! `cargo bench -p runway-friction-fmu --bench online_step`

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use estimator::calibrate::{OnlineCalibrator, OnlineConfig};
use estimator::{Aircraft, Estimator, FdrSample};
use runway_friction_sim::tyre::Surface;
use runway_friction_sim::{estimator_config, run_landing, FdrConfig, RunOptions, Scenario};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let ac = Aircraft::default_bizjet();
    let mut sc = Scenario::thesis(Surface::builtin("wet").expect("a built-in surface"));
    sc.landing.approach = Some(runway_friction_sim::autopilot::ApproachConfig::default());
    let mut fdr = FdrConfig::appendix_m();
    (fdr.noise, fdr.quantise, fdr.bias) = (true, true, true);
    let opts = RunOptions {
        fdr,
        ..RunOptions::default()
    };
    let r = run_landing(&ac, &sc, &opts, |_| {}).expect("the landing runs");
    let cfg = estimator_config(&ac, &sc, &opts).expect("config");
    let samples: Vec<FdrSample> = r.frames.iter().map(|f| f.sample).collect();
    let mut g = c.benchmark_group("landing");
    g.throughput(Throughput::Elements(samples.len() as u64));
    g.bench_function("estimator", |b| {
        b.iter(|| {
            let mut e = Estimator::new(ac.clone(), cfg.clone()).unwrap();
            for s in &samples {
                black_box(e.step(s));
            }
        })
    });
    g.bench_function("online_calibrator", |b| {
        b.iter(|| {
            let mut e = OnlineCalibrator::new(ac.clone(), cfg.clone(), OnlineConfig::default()).unwrap();
            for s in &samples {
                black_box(e.step(s));
            }
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
