//! The truth is not the estimator's model: how far apart the simulator's
//! aerodynamics and engines (sim/aircraft/bizjet-truth.toml) are from the
//! estimator's aircraft file (estimator/aircraft/bizjet.toml) over a landing,
//! and the estimator error that difference causes, against the first-order
//! prediction from the equilibrium equations.
//!
//! `cargo test --release -p runway-friction-sim --test truth_model -- --nocapture`
//! prints the residual table quoted in docs/simulator.md.

mod common;

use estimator::aero::{aero_wrench, thrust_wrench};
use estimator::{Aircraft, Body, EulerAngles, Runway, Vec3, G0_MPS2};
use runway_friction_sim::tyre::Surface;
use runway_friction_sim::{run_landing, FdrConfig, LandingResult, RunOptions, Scenario, TruthSample};

/// Exact 50 Hz recording with the radio height on the 1 kHz single-rate
/// reference truth: the estimator's only error source left is its model of
/// the aircraft (and its filter). (The default scheme's own error in the
/// mean true mu, +0.09 % dry, docs/simulator.md "Step-size study", is of
/// the size of the dry model gap this file predicts.)
fn exact_landing(surface: &str) -> LandingResult {
    let mut fdr = FdrConfig::high_rate(50.0);
    fdr.quantise = false;
    fdr.record_aero_height = true;
    let mut opts = RunOptions {
        fdr,
        seed: 7,
        keep_truth: true,
        ..RunOptions::default()
    };
    // Noise-free frames: the shortest window (9 frames, 0.16 s) follows the
    // dynamics best, so what remains is the model error this file measures
    // (the default 1 s span is chosen for recorder noise, docs/estimator.md).
    opts.estimator.filter_window_samples = 9;
    let mut sc = Scenario::thesis(Surface::builtin(surface).unwrap());
    sc.landing.step_rate_hz = 1000.0;
    sc.landing.wheel_substeps = 1;
    run_landing(&Aircraft::default_bizjet(), &sc, &opts, |_| {}).unwrap()
}

/// Truth minus estimator model of aero + thrust force at the truth's state, body axes.
fn residual_body_n(ac: &Aircraft, t: &TruthSample) -> (Vec3<Body>, Vec3<Body>) {
    let est_aero = aero_wrench(ac, &common::estimator_aero_state(t));
    let est_thrust = thrust_wrench(ac, &t.net_thrust_n);
    (
        t.aero_force_body_n - est_aero.force_n,
        t.thrust_force_body_n - est_thrust.force_n,
    )
}

/// The residual in the estimator's runway axes: along the heading (forward)
/// and along the runway normal (down).
fn along_and_normal(t: &TruthSample, r: Vec3<Body>) -> (f64, f64) {
    let a = t.attitude_runway;
    let r_rw: Vec3<Runway> = EulerAngles::new(a.roll_rad, a.pitch_rad, a.yaw_rad).body_to::<Runway>() * r;
    let (s, c) = a.yaw_rad.sin_cos();
    (r_rw.x() * c + r_rw.y() * s, r_rw.z())
}

fn rms(v: &[f64]) -> f64 {
    (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt()
}

/// Over the ground roll the estimator's linear build-up is a few percent
/// off the truth's tables in drag and lift: distinct models (a residual of
/// at least 1 % of the aerodynamic force, so the accuracy tests no longer
/// check the estimator against itself) and a fair approximation (below 10 %).
#[test]
fn estimator_aircraft_file_approximates_the_truth_within_a_few_percent() {
    let ac = Aircraft::default_bizjet();
    let r = exact_landing("wet");
    let td = r.summary.touchdown_time_s;
    let roll: Vec<&TruthSample> = r.truth.iter().filter(|t| t.time_s >= td).collect();
    let (mut dx, mut dz, mut drag, mut lift, mut thr) = (vec![], vec![], vec![], vec![], vec![]);
    for t in &roll {
        let (ra, rt) = residual_body_n(&ac, t);
        dx.push(ra.x());
        dz.push(ra.z());
        drag.push(t.aero_force_body_n.x());
        lift.push(t.aero_force_body_n.z());
        thr.push(rt.x());
    }
    let w = ac.mass.mass_kg * G0_MPS2;
    let (rx, rz, fx, fz, rt) = (rms(&dx), rms(&dz), rms(&drag), rms(&lift), rms(&thr));
    println!("wet landing, ground roll ({} samples):", roll.len());
    println!(
        "  body-x aero: RMS residual {rx:.0} N of RMS {fx:.0} N ({:.1} %), {:.4} W",
        100.0 * rx / fx,
        rx / w
    );
    println!(
        "  body-z aero: RMS residual {rz:.0} N of RMS {fz:.0} N ({:.1} %), {:.4} W",
        100.0 * rz / fz,
        rz / w
    );
    println!("  thrust lines (body x): RMS residual {rt:.2} N");
    let mx = dx.iter().fold(0f64, |m, v| m.max(v.abs()));
    let mz = dz.iter().fold(0f64, |m, v| m.max(v.abs()));
    println!("  max |residual| x {mx:.0} N, z {mz:.0} N");
    for (name, res, of) in [("drag axis", rx, fx), ("lift axis", rz, fz)] {
        assert!(
            (0.01..0.10).contains(&(res / of)),
            "{name}: residual {res:.0} N is {:.2} % of {of:.0} N",
            100.0 * res / of
        );
    }
}

/// The estimator's full-braking error with exact recording is what its
/// model error predicts to first order: with the aero + thrust residual r
/// (truth minus estimator model) along the heading r_x and the runway
/// normal r_z, the estimated tyre force is off by r, so
/// `mu_est - mu = (-r_x + mu r_z) / N`. Averaged over full braking the
/// prediction and the estimator's actual error agree within 20 % (plus the
/// filter's own 2e-4 of mu).
#[test]
fn estimator_error_is_the_linearised_effect_of_the_model_residual() {
    let ac = Aircraft::default_bizjet();
    for s in ["dry", "wet", "snow-ice"] {
        let r = exact_landing(s);
        let fb: Vec<&TruthSample> = r.truth.iter().filter(|t| t.full_braking).collect();
        let predicted = fb
            .iter()
            .map(|t| {
                let (ra, rt) = residual_body_n(&ac, t);
                let (rx, rz) = along_and_normal(t, ra + rt);
                (-rx + t.mu_true * rz) / t.total_normal_load_n
            })
            .sum::<f64>()
            / fb.len() as f64;
        let x = &r.summary;
        let actual = x.mu_est_mean_full_braking - x.mu_true_mean_full_braking;
        println!(
            "{s}: full-braking mu {:.5}, estimator error {actual:+.5} ({:+.3} %), predicted {predicted:+.5}",
            x.mu_true_mean_full_braking,
            100.0 * x.mu_est_error_full_braking
        );
        assert!(
            predicted.abs() > 2e-4,
            "{s}: no model residual left ({predicted})"
        );
        let slack = 0.2 * predicted.abs() + 2e-4 * x.mu_true_mean_full_braking;
        assert!(
            (actual - predicted).abs() < slack,
            "{s}: error {actual:+.5} vs predicted {predicted:+.5}"
        );
    }
}
