//! Step-size study: the thesis landing on dry, wet and snow/ice with each
//! integration scheme against the 1 kHz single-rate RK4 reference run of
//! the same model (same seed, same recorder). A scheme is `RATExN`: the
//! rigid body at RATE Hz with N wheel/antiskid sub-steps per step
//! (multirate; `RATExNrk2` / `rk3` / `rk4` its Runge-Kutta method, RK4 when
//! not given), `RATEx1` single-rate RK4. Without schemes, the rows of the
//! table in docs/simulator.md. Prints, per scheme, the relative
//! error of the stopping distance and of the mean true and estimated mu
//! during full braking, and the CPU time per simulated second of the truth
//! alone.
//!
//! `cargo run --release -p runway-friction-sim --example step_study [--approach] [RATExN[rkK] ...]`

use estimator::Aircraft;
use runway_friction_sim::tyre::Surface;
use runway_friction_sim::{
    run_landing, FdrConfig, RigidBodyIntegrator, RunOptions, Scenario, Simulator, Summary, TruthAircraft,
};
use std::time::Instant;

fn summary(ac: &Aircraft, sc: &Scenario) -> Summary {
    let opts = RunOptions {
        keep_truth: false,
        ..RunOptions::default()
    };
    run_landing(ac, sc, &opts, |_| {}).expect("landing").summary
}

/// Mean estimated mu in full braking with an exact 50 Hz recorder (no
/// quantisation: the Appendix-M estimate moves in quanta when a recorded
/// pitch value flips a resolution step, this one converges smoothly).
fn exact_estimate(ac: &Aircraft, sc: &Scenario) -> f64 {
    let mut fdr = FdrConfig::high_rate(50.0);
    fdr.quantise = false;
    fdr.record_aero_height = true;
    let opts = RunOptions {
        fdr,
        keep_truth: false,
        ..RunOptions::default()
    };
    run_landing(ac, sc, &opts, |_| {})
        .expect("landing")
        .summary
        .mu_est_mean_full_braking
}

/// CPU (wall, single thread) milliseconds per simulated second of the truth alone.
fn truth_ms_per_sim_s(sc: &Scenario) -> f64 {
    let n = 3;
    let mut sim_s = 0.0;
    let t0 = Instant::now();
    for _ in 0..n {
        let mut sim = Simulator::new(TruthAircraft::default_bizjet(), sc.clone(), 0).expect("sim");
        while !sim.finished() {
            sim.step();
        }
        sim_s += sim.time_s();
    }
    t0.elapsed().as_secs_f64() * 1e3 / sim_s
}

/// `RATExN[rkK]` (or `RATE`: single rate); `rk3` / `rk2` select the
/// multirate rigid body's Runge-Kutta method (default RK4).
fn parse_scheme(a: &str) -> (f64, u32, RigidBodyIntegrator) {
    let (a, integrator) = match a.split_once("rk") {
        Some((head, "4")) => (head, RigidBodyIntegrator::Rk4),
        Some((head, "3")) => (head, RigidBodyIntegrator::Rk3),
        Some((head, "2")) => (head, RigidBodyIntegrator::Rk2),
        Some(_) => panic!("scheme RATExNrkK: K is 2, 3 or 4"),
        None => (a, RigidBodyIntegrator::Rk4),
    };
    let (r, n) = a.split_once('x').unwrap_or((a, "1"));
    (
        r.parse().expect("scheme RATExN: RATE in Hz"),
        n.parse().expect("scheme RATExN: N sub-steps"),
        integrator,
    )
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    // `--approach`: the landings fly the 3 deg approach from 400 ft first.
    let approach = args.iter().any(|a| a == "--approach");
    let schemes: Vec<(f64, u32, RigidBodyIntegrator)> = args
        .iter()
        .filter(|a| *a != "--approach")
        .map(|a| parse_scheme(a))
        .collect();
    let schemes = if schemes.is_empty() {
        use RigidBodyIntegrator::{Rk2, Rk3, Rk4};
        // The table in docs/simulator.md, "Step-size study".
        vec![
            (500.0, 1, Rk4),
            (250.0, 1, Rk4),
            (200.0, 1, Rk4),
            (100.0, 1, Rk4),
            (200.0, 2, Rk4),
            (125.0, 3, Rk2),
            (100.0, 2, Rk2),
            (100.0, 3, Rk4),
            (100.0, 3, Rk3),
            (100.0, 3, Rk2),
            (100.0, 4, Rk2),
            (80.0, 4, Rk2),
            (50.0, 6, Rk2),
        ]
    } else {
        schemes
    };
    let ac = Aircraft::default_bizjet();
    println!("surface   body_hz x substeps  d_stop_%   d_mu_true_fb_%  d_mu_est_fb_%  d_mu_est_exact50_%  ms_per_sim_s");
    for surface in [Surface::dry(), Surface::wet(), Surface::snow_ice()] {
        let mut sc = Scenario::thesis(surface.clone());
        if approach {
            sc.landing.approach = Some(Default::default());
        }
        sc.landing.step_rate_hz = 1000.0;
        sc.landing.wheel_substeps = 1;
        sc.landing.rigid_body_integrator = RigidBodyIntegrator::Rk4;
        let r = summary(&ac, &sc);
        let r_exact = exact_estimate(&ac, &sc);
        println!(
            "{:<9} {:>7.0} x {:<3}  (reference: {:.2} m, mu_true {:.5}, mu_est {:.5}, exact 50 Hz {:.5})  {:.3}",
            surface.name,
            1000.0,
            1,
            r.stopping_distance_m,
            r.mu_true_mean_full_braking,
            r.mu_est_mean_full_braking,
            r_exact,
            truth_ms_per_sim_s(&sc)
        );
        for &(hz, n, integrator) in &schemes {
            sc.landing.step_rate_hz = hz;
            sc.landing.wheel_substeps = n;
            sc.landing.rigid_body_integrator = integrator;
            let s = summary(&ac, &sc);
            let rel = |a: f64, b: f64| 100.0 * (a - b) / b;
            println!(
                "{:<9} {:>7.0} x {:<3} {:<3}  {:>+8.4}   {:>+13.4}  {:>+13.4}  {:>+17.4}   {:.3}",
                surface.name,
                hz,
                n,
                match (n, integrator) {
                    (1, _) | (_, RigidBodyIntegrator::Rk4) => "rk4",
                    (_, RigidBodyIntegrator::Rk3) => "rk3",
                    (_, RigidBodyIntegrator::Rk2) => "rk2",
                },
                rel(s.stopping_distance_m, r.stopping_distance_m),
                rel(s.mu_true_mean_full_braking, r.mu_true_mean_full_braking),
                rel(s.mu_est_mean_full_braking, r.mu_est_mean_full_braking),
                rel(exact_estimate(&ac, &sc), r_exact),
                truth_ms_per_sim_s(&sc)
            );
        }
    }
}
