//! Monte Carlo speed: the target is 1,000 Monte Carlo landings in
//! under 10 s on this machine. Two figures in the same run:
//!
//! - `reuse_1000`: `analyze monte-carlo --runs 1000` on one surface, the
//!   default: the surface's landing simulated once (the truth does not depend
//!   on the estimator's file), 1,000 perturbed estimates of its frames;
//! - `resimulate_20`: 20 runs each simulated, recorded and estimated anew
//!   through `run_landing` (`--resimulate`); times 50 it is the cost of
//!   1,000 full landings.
//!
//! `cargo bench -p runway-friction-analysis --bench monte_carlo`.
use criterion::{criterion_group, criterion_main, Criterion};
use runway_friction_analysis::monte_carlo::{run, MonteCarloConfig};
use runway_friction_analysis::Context;
use std::time::Duration;

fn bench(c: &mut Criterion) {
    let ctx = Context::default();
    let mut g = c.benchmark_group("monte_carlo");
    g.sample_size(10).measurement_time(Duration::from_secs(20));
    let cfg = MonteCarloConfig {
        surfaces: vec!["wet".into()],
        runs: 1000,
        ..MonteCarloConfig::default()
    };
    g.bench_function("reuse_1000", |b| b.iter(|| run(&ctx, &cfg).unwrap()));
    let cfg = MonteCarloConfig {
        runs: 20,
        resimulate: true,
        ..cfg
    };
    g.bench_function("resimulate_20", |b| b.iter(|| run(&ctx, &cfg).unwrap()));
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
