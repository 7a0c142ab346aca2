//! Step-size study: the fixed-step result must not depend on the step.
//! The dry landing by single-rate RK4 at 500 Hz, 1 kHz and 2 kHz: stopping
//! distance and the two mean coefficients agree within 0.1 %
//! (docs/simulator.md has the table; regenerate it with `cargo test
//! --release -p runway-friction-sim --test step_size -- --nocapture`), and
//! the default scheme (multirate) meets the speed work's accuracy criteria
//! against the 1 kHz single-rate reference on dry, wet and snow-ice:
//! stopping distance, mean true and mean estimated mu during full braking
//! within 0.1 %. The wider study over schemes and surfaces is `cargo run
//! --release -p runway-friction-sim --example step_study`.

use estimator::Aircraft;
use runway_friction_sim::tyre::Surface;
use runway_friction_sim::{run_landing, RunOptions, Scenario, Summary};

/// The landing on `surface` with the rigid body at `rate_hz` and
/// `substeps` wheel sub-steps (`None`: the default scheme).
fn run_on(surface: Surface, scheme: Option<(f64, u32)>) -> Summary {
    let mut sc = Scenario::thesis(surface);
    if let Some((rate_hz, substeps)) = scheme {
        sc.landing.step_rate_hz = rate_hz;
        sc.landing.wheel_substeps = substeps;
    }
    let opts = RunOptions {
        keep_truth: false,
        ..RunOptions::default()
    };
    run_landing(&Aircraft::default_bizjet(), &sc, &opts, |_| {})
        .unwrap()
        .summary
}

/// Single-rate RK4 on the dry runway.
fn run(rate_hz: f64) -> Summary {
    run_on(Surface::dry(), Some((rate_hz, 1)))
}

#[test]
fn default_scheme_is_within_0_1_percent_of_the_1khz_reference() {
    let lc = Scenario::thesis(Surface::dry()).landing;
    assert!(
        lc.step_rate_hz * f64::from(lc.wheel_substeps) < 1000.0,
        "the default is the faster scheme"
    );
    for surface in [Surface::dry(), Surface::wet(), Surface::snow_ice()] {
        let name = surface.name.clone();
        let (d, r) = (run_on(surface.clone(), None), run_on(surface, Some((1000.0, 1))));
        within_0_1_percent(&name, &d, &r);
    }
}

/// The single-rate scheme's lower rate fails the criteria the multirate
/// scheme meets at a lower rigid-body rate: what the sub-stepping buys.
#[test]
fn single_rate_rk4_at_250_hz_misses_the_estimate_criterion() {
    let (d, r) = (run(250.0), run(1000.0));
    let e = (d.mu_est_mean_full_braking / r.mu_est_mean_full_braking - 1.0).abs();
    assert!(e > 1e-3, "250 Hz single rate: estimated mean within {e}");
}

fn within_0_1_percent(surface: &str, d: &Summary, r: &Summary) {
    let rel = |a: f64, b: f64| (a / b - 1.0).abs();
    for (what, a, b) in [
        ("stopping distance", d.stopping_distance_m, r.stopping_distance_m),
        (
            "mean true mu, full braking",
            d.mu_true_mean_full_braking,
            r.mu_true_mean_full_braking,
        ),
        (
            "mean estimated mu, full braking",
            d.mu_est_mean_full_braking,
            r.mu_est_mean_full_braking,
        ),
    ] {
        assert!(
            rel(a, b) < 1e-3,
            "{surface}, {} Hz x {}: {what}: {a} vs {b} at 1 kHz",
            d.step_rate_hz,
            d.wheel_substeps
        );
    }
}

#[test]
fn rk4_step_size_study_converges_within_0_1_percent() {
    let runs: Vec<(f64, Summary)> = [500.0, 1000.0, 2000.0].iter().map(|r| (*r, run(*r))).collect();
    let reference = &runs[2].1;
    println!("| step rate (Hz) | stopping distance (m) | ground roll (s) | mean mu ground roll | mean mu full braking |");
    println!("|---|---|---|---|---|");
    for (r, s) in &runs {
        println!(
            "| {r:.0} | {:.3} | {:.3} | {:.5} | {:.5} |",
            s.stopping_distance_m,
            s.ground_roll_time_s,
            s.mu_true_mean_ground_roll,
            s.mu_true_mean_full_braking
        );
    }
    for (r, s) in &runs[..2] {
        let rel = |a: f64, b: f64| (a / b - 1.0).abs();
        assert!(
            rel(s.stopping_distance_m, reference.stopping_distance_m) < 1e-3,
            "{r} Hz distance"
        );
        assert!(
            rel(s.mu_true_mean_ground_roll, reference.mu_true_mean_ground_roll) < 1e-3,
            "{r} Hz roll mu"
        );
        assert!(
            rel(s.mu_true_mean_full_braking, reference.mu_true_mean_full_braking) < 1e-3,
            "{r} Hz braking mu"
        );
    }
}
