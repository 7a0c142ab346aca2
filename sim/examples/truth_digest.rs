//! Bit-level digest of the default landings, for checking that a speed
//! change leaves the results exactly as they were: for the thesis landing
//! and the approach on dry, wet and snow-ice, a hash of every truth
//! sample's bits (the simulator alone) and the in-process landing's
//! summary (truth + recorder + estimator) at full precision.
//! Run it before and after a change and compare the output (`diff`).
//!
//! `cargo run --release -p runway-friction-sim --example truth_digest`

use estimator::Aircraft;
use runway_friction_sim::tyre::Surface;
use runway_friction_sim::{run_landing, RunOptions, Scenario, Simulator, TruthAircraft, TruthSample};
use std::collections::hash_map::DefaultHasher;
use std::hash::Hasher;

/// Feed the bits of the sample's state, loads, forces and coefficients.
fn feed(h: &mut DefaultHasher, t: &TruthSample) {
    let mut put = |v: f64| h.write_u64(v.to_bits());
    put(t.time_s);
    t.position_runway_m.to_array().into_iter().for_each(&mut put);
    t.velocity_runway_mps.to_array().into_iter().for_each(&mut put);
    t.attitude_runway_quat.into_iter().for_each(&mut put);
    t.body_rates_radps.to_array().into_iter().for_each(&mut put);
    t.specific_force_body_mps2
        .to_array()
        .into_iter()
        .for_each(&mut put);
    t.aero_force_body_n.to_array().into_iter().for_each(&mut put);
    [
        t.alpha_rad,
        t.beta_rad,
        t.true_airspeed_mps,
        t.mu_true,
        t.mu_lateral_true,
        t.pressure_altitude_m,
    ]
    .into_iter()
    .for_each(&mut put);
    for g in &t.gear {
        [
            g.normal_load_n,
            g.wheel_speed_radps,
            g.tyre_slip,
            g.mu_x,
            g.mu_y,
            g.brake_torque_n_m,
        ]
        .into_iter()
        .for_each(&mut put);
    }
}

fn main() -> Result<(), String> {
    for approach in [false, true] {
        for surface in [Surface::dry(), Surface::wet(), Surface::snow_ice()] {
            let mut sc = Scenario::thesis(surface);
            if approach {
                sc.landing.approach = Some(Default::default());
            }
            let mut sim = Simulator::new(TruthAircraft::default_bizjet(), sc.clone(), 0)?;
            let mut h = DefaultHasher::new();
            while !sim.finished() {
                feed(&mut h, sim.step());
            }
            let opts = RunOptions {
                keep_truth: false,
                ..RunOptions::default()
            };
            let s = run_landing(&Aircraft::default_bizjet(), &sc, &opts, |_| {})
                .map_err(|e| e.to_string())?
                .summary;
            println!(
                "{} approach={approach} truth_hash={:016x} steps_s={:?} stop_m={:?} mu_true_fb={:?} mu_est_fb={:?} mu_est_roll={:?} frames={}",
                sc.runway.surface.name,
                h.finish(),
                sim.time_s(),
                s.stopping_distance_m,
                s.mu_true_mean_full_braking,
                s.mu_est_mean_full_braking,
                s.mu_est_mean_ground_roll,
                s.fdr_frames
            );
        }
    }
    Ok(())
}
