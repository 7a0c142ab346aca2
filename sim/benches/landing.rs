//! One full landing (the thesis's dry landing to the stop) with the
//! scenario's default scheme (100 Hz rigid body by Ralston's RK2, main
//! wheels and antiskid sub-stepped three times) and with the 1 kHz
//! single-rate RK4 reference, truth
//! alone and with recorder and estimator; and a batch of 100 landings over
//! all cores (`run_batch`). The figure of merit is CPU time per simulated
//! second (printed after the run for the truth alone).

use criterion::{criterion_group, criterion_main, Criterion};
use estimator::Aircraft;
use runway_friction_sim::tyre::Surface;
use runway_friction_sim::{run_batch, run_landing, RunOptions, Scenario, Simulator, TruthAircraft};
use std::hint::black_box;

/// The 1 kHz reference rate of the step-size study (docs/simulator.md).
const REFERENCE_RATE_HZ: f64 = 1000.0;

fn simulate(ac: &TruthAircraft, sc: &Scenario) -> f64 {
    let mut sim = Simulator::new(ac.clone(), sc.clone(), 0).unwrap();
    while !sim.finished() {
        sim.step();
    }
    sim.time_s()
}

fn bench(c: &mut Criterion) {
    let ac = Aircraft::default_bizjet();
    let sc = Scenario::thesis(Surface::dry());
    let default_hz = sc.landing.step_rate_hz;
    let scheme = format!("{default_hz:.0}hz_x{}", sc.landing.wheel_substeps);
    let mut reference = sc.clone();
    reference.landing.step_rate_hz = REFERENCE_RATE_HZ;
    reference.landing.wheel_substeps = 1;
    let truth = TruthAircraft::default_bizjet();
    let sim_s = simulate(&truth, &sc);
    let opts = RunOptions {
        keep_truth: false,
        ..RunOptions::default()
    };
    let mut g = c.benchmark_group("landing");
    g.sample_size(10);
    g.bench_function(format!("dry_truth_only_default_{scheme}"), |b| {
        b.iter(|| black_box(simulate(&truth, &sc)))
    });
    g.bench_function(format!("dry_truth_fdr_estimator_default_{scheme}"), |b| {
        b.iter(|| black_box(run_landing(&ac, &sc, &opts, |_| {}).unwrap().summary.stop_time_s))
    });
    g.bench_function("dry_truth_only_reference_1khz_single_rate", |b| {
        b.iter(|| black_box(simulate(&truth, &reference)))
    });
    g.finish();
    let mut g = c.benchmark_group("batch");
    g.sample_size(10);
    g.bench_function(format!("dry_100_landings_all_cores_{scheme}"), |b| {
        b.iter(|| black_box(run_batch(&ac, &sc, &opts, 100, 1, &|| {}).unwrap().len()))
    });
    g.finish();
    // A direct figure for the docs.
    let n = 5;
    let t0 = std::time::Instant::now();
    for _ in 0..n {
        black_box(simulate(&truth, &sc));
    }
    let per = t0.elapsed().as_secs_f64() / n as f64;
    println!(
        "landing: {sim_s:.2} simulated s with {scheme} in {:.1} ms per landing = {:.3} ms per simulated s",
        per * 1e3,
        per * 1e3 / sim_s
    );
}

criterion_group!(benches, bench);
criterion_main!(benches);
