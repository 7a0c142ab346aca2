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
use runway_friction_sim::{run_landing, RigidBodyIntegrator, RunOptions, Scenario, Summary};

/// The landing on `surface` with the rigid body at `rate_hz` and
/// `substeps` wheel sub-steps (`None`: the default scheme).
fn run_on(surface: Surface, scheme: Option<(f64, u32)>) -> Summary {
    run_with(surface, scheme, None)
}

/// [`run_on`] with the multirate rigid body's method (`None`: the default).
fn run_with(
    surface: Surface,
    scheme: Option<(f64, u32)>,
    integrator: Option<RigidBodyIntegrator>,
) -> Summary {
    let mut sc = Scenario::thesis(surface);
    if let Some((rate_hz, substeps)) = scheme {
        sc.landing.step_rate_hz = rate_hz;
        sc.landing.wheel_substeps = substeps;
    }
    if let Some(i) = integrator {
        sc.landing.rigid_body_integrator = i;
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

/// Single-rate RK4 at the default's rigid-body rate, 100 Hz, misses the
/// mean true mu (+0.28 % on dry in the study) and the exact-recorder
/// estimate (+0.15 %) that the multirate scheme meets at that rate: what
/// the sub-stepping buys. (At 250 Hz single-rate RK4 now meets all three:
/// its earlier +0.20 % Appendix-M estimate was the recorder sampling a
/// step late, off the 8 Hz grid, which the recorder now interpolates.)
#[test]
fn single_rate_rk4_at_100_hz_misses_the_true_mu_criterion() {
    let (d, r) = (run(100.0), run(1000.0));
    let e = (d.mu_true_mean_full_braking / r.mu_true_mean_full_braking - 1.0).abs();
    assert!(e > 1e-3, "100 Hz single rate: mean true mu within {e}");
}

/// The criteria can fail a multirate scheme too: the rigid body at 50 Hz
/// (RK2, wheels at 300 Hz as in the default) misses the mean true mu
/// (+0.15 % on dry in the study) while the default meets it.
#[test]
fn multirate_rk2_at_50_hz_misses_the_true_mu_criterion() {
    let r = run(1000.0);
    let coarse = run_with(Surface::dry(), Some((50.0, 6)), Some(RigidBodyIntegrator::Rk2));
    let e = (coarse.mu_true_mean_full_braking / r.mu_true_mean_full_braking - 1.0).abs();
    assert!(e > 1e-3, "50 Hz x 6 RK2: mean true mu within {e}");
    let (what, worst) = worst_criterion(&run_on(Surface::dry(), None), &r);
    assert!(worst < 1e-3, "default scheme, dry: {what} within {worst}");
}

/// The criterion furthest from the reference: (name, relative difference).
fn worst_criterion(d: &Summary, r: &Summary) -> (&'static str, f64) {
    criteria(d, r)
        .into_iter()
        .map(|(what, a, b)| (what, (a / b - 1.0).abs()))
        .fold(("none", 0.0), |w, c| if c.1 > w.1 { c } else { w })
}

fn criteria(d: &Summary, r: &Summary) -> [(&'static str, f64, f64); 3] {
    [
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
    ]
}

fn within_0_1_percent(surface: &str, d: &Summary, r: &Summary) {
    for (what, a, b) in criteria(d, r) {
        assert!(
            (a / b - 1.0).abs() < 1e-3,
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
