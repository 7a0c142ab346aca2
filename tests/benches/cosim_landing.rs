//! Wall time of the main job: one full landing with the estimator behind
//! the packaged FMU (FMI 2 and FMI 3) and, in the second case, the Rerun
//! recording written too. Needs `cargo xtask fmu` first.
use criterion::{criterion_group, criterion_main, Criterion};
use integration_tests::land_through_fmu;
use runway_friction_fmi_master::FmiVersion;
use runway_friction_sim::FdrConfig;

fn bench(c: &mut Criterion) {
    let dir = tempfile::tempdir().unwrap();
    let rrd = dir.path().join("bench.rrd");
    let mut g = c.benchmark_group("landing_wet_cosim");
    g.sample_size(10);
    g.bench_function("fmi2", |b| {
        b.iter(|| land_through_fmu("wet", FdrConfig::appendix_m(), FmiVersion::Fmi2, None))
    });
    g.bench_function("fmi3", |b| {
        b.iter(|| land_through_fmu("wet", FdrConfig::appendix_m(), FmiVersion::Fmi3, None))
    });
    g.bench_function("fmi2_with_rrd", |b| {
        b.iter(|| land_through_fmu("wet", FdrConfig::appendix_m(), FmiVersion::Fmi2, Some(&rrd)))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
