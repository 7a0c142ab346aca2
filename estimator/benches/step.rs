//! Cost of one real-time estimator step (one recorder frame).
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use runway_friction_estimator::{Aircraft, Estimator, EstimatorConfig, EulerAngles, FdrSample, Vec3};

fn sample(k: usize) -> FdrSample {
    let t = k as f64 * 0.125;
    FdrSample {
        time_s: t,
        specific_force_body_mps2: Vec3::new(-4.0 + 0.01 * (t * 3.0).sin(), 0.02, -9.7),
        attitude: EulerAngles::new(0.001 * t.sin(), 0.012, 1.2),
        alpha_rad: 0.012,
        true_airspeed_mps: 40.0,
        ground_speed_mps: 40.0,
        outside_air_temperature_k: 288.15,
        net_thrust_n: [1100.0, 1100.0, 0.0, 0.0],
        mass_kg: 6400.0,
        flap_rad: 0.61,
        spoiler_fraction: 1.0,
        on_ground: Some(true),
        ..FdrSample::default()
    }
}

fn bench(c: &mut Criterion) {
    let mut est = Estimator::new(Aircraft::default_bizjet(), EstimatorConfig::default()).unwrap();
    // Frames keep advancing in time (a wrap-around would restart the window).
    let mut k = 0;
    let mut last = None;
    c.bench_function("estimator_step_window9", |b| {
        b.iter(|| {
            k += 1;
            last = Some(est.step(black_box(&sample(k))));
        })
    });
    let last = last.expect("benchmark ran");
    assert!(
        last.valid,
        "the benchmarked steps must be valid estimates (status {:#x})",
        last.status
    );
}

criterion_group!(benches, bench);
criterion_main!(benches);
