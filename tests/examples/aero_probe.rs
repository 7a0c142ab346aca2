//! The shipped aircraft file's aerodynamics against the simulator's truth
//! along one approach landing: at each truth sample, the file's lift and drag
//! (from the truth's own alpha, airspeed, density, surfaces, rates, height)
//! over the truth's aerodynamic force in wind axes, binned by phase.
//! `cargo run --release -p integration-tests --example aero_probe -- dry`
use estimator::aero::{aero_wrench, AeroState};
use estimator::Aircraft;
use integration_tests::calibration::{approach_landing_exact_with_truth, approach_landing_with_truth};

fn main() {
    let surface = std::env::args().nth(1).unwrap_or("dry".into());
    let (_sc, _opts, r) = approach_landing_with_truth(&surface, 1);
    let ac = Aircraft::default_bizjet();
    let mut last_bin = String::new();
    let (mut n, mut sl, mut sd, mut slt, mut sdt, mut sm, mut smt) = (0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    for t in r.truth.iter().step_by(10) {
        let s = t.estimator_aero_state();
        let w = aero_wrench(&ac, &s);
        let (ca, sa) = (t.alpha_rad.cos(), t.alpha_rad.sin());
        // Wind axes (beta ~ 0): drag = -(x cos a + z sin a), lift = -(z cos a - x sin a).
        let lift = |f: estimator::frames::Vec3<estimator::frames::Body>| -(f.z() * ca - f.x() * sa);
        let drag = |f: estimator::frames::Vec3<estimator::frames::Body>| -(f.x() * ca + f.z() * sa);
        let bin = if !t.weight_on_wheels {
            if t.aero_height_m > 30.0 {
                "airborne h>30m"
            } else {
                "airborne flare h<30m"
            }
        } else if t.full_braking {
            "full braking"
        } else if t.brake_command_pilot > 0.0 {
            "braking (not full)"
        } else {
            "ground free roll"
        };
        if bin != last_bin && n > 0 {
            println!(
                "{last_bin:>22}: {n:4} samples, file/truth lift {:.4} drag {:.4}; mean truth lift {:.0} N drag {:.0} N, pitch moment file-truth {:+.0} N m",
                sl / slt, sd / sdt, slt / n as f64, sdt / n as f64, (sm - smt) / n as f64
            );
            (n, sl, sd, slt, sdt, sm, smt) = (0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
        }
        last_bin = bin.to_string();
        n += 1;
        sl += lift(w.force_n);
        sd += drag(w.force_n);
        slt += lift(t.aero_force_body_n);
        sdt += drag(t.aero_force_body_n);
        sm += w.moment_n_m.y();
        smt += t.aero_moment_body_n_m.y();
    }
    println!(
        "{last_bin:>22}: {n:4} samples, file/truth lift {:.4} drag {:.4}; mean truth lift {:.0} N drag {:.0} N",
        sl / slt, sd / sdt, slt / n as f64, sdt / n as f64
    );
    // The recorder's inputs against the truth at the same instant, airborne.
    let mut k = 0;
    let (mut da, mut dv, mut drho, mut dh, mut dfx, mut dfz, mut de, mut m) =
        (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0);
    for f in &r.frames {
        let s = &f.sample;
        while k + 1 < r.truth.len() && r.truth[k + 1].time_s <= s.time_s {
            k += 1;
        }
        let t = &r.truth[k];
        if t.weight_on_wheels || t.aero_height_m < 30.0 {
            continue;
        }
        m += 1;
        da += s.alpha_rad - t.alpha_rad;
        dv += s.true_airspeed_mps - t.true_airspeed_mps;
        drho += estimator::atmosphere::air_density_kg_m3(s.pressure_altitude_m, s.outside_air_temperature_k)
            / t.air_density_kg_m3
            - 1.0;
        dh += s.height_above_runway_m.unwrap_or(f64::NAN) - t.aero_height_m;
        dfx += s.specific_force_body_mps2.x() - t.specific_force_body_mps2.x();
        dfz += s.specific_force_body_mps2.z() - t.specific_force_body_mps2.z();
        de += s.elevator_rad - t.elevator_rad;
    }
    let m = m as f64;
    println!(
        "recorded - truth, airborne h>30 m, {m} frames: alpha {:+.3} deg, TAS {:+.3} m/s, density {:+.4}, height {:+.2} m, fx {:+.4} fz {:+.4} m/s^2, elevator {:+.3} deg",
        (da / m).to_degrees(), dv / m, drho / m, dh / m, dfx / m, dfz / m, (de / m).to_degrees()
    );

    // The braking estimate's parts against the truth's, exact recorder, in
    // full braking: total retarding tyre force, nose and main loads, the
    // nose's rolling resistance, and mu_braking.
    let (sc, opts, r) = approach_landing_exact_with_truth(&surface, 1);
    for (what, samples) in [
        (
            "held frames",
            r.frames
                .iter()
                .map(|f| f.sample)
                .collect::<Vec<estimator::FdrSample>>(),
        ),
        (
            "offline (held parameters reconstructed)",
            integration_tests::calibration::offline_samples(&r),
        ),
    ] {
        println!("{what}:");
        let cfg = runway_friction_sim::estimator_config(&ac, &sc, &opts).unwrap();
        let est = estimator::estimate_offline(ac.clone(), cfg, &samples).unwrap();
        let (t0, t1) = (r.summary.full_braking_start_s, r.summary.full_braking_end_s);
        let mut k = 0;
        let mut acc = [0.0f64; 10];
        let mut body = [0.0f64; 9];
        let mut extra = [0.0f64; 4];
        for e in est.iter().filter(|e| e.valid && e.time_s >= t0 && e.time_s <= t1) {
            while k + 1 < r.truth.len() && r.truth[k + 1].time_s <= e.time_s {
                k += 1;
            }
            let t = &r.truth[k];
            let g = &t.gear;
            let long_t: f64 = g.iter().map(|x| x.longitudinal_friction_n).sum();
            acc[0] += e.longitudinal_friction_n;
            acc[1] += long_t;
            acc[2] += e.gear[0].normal_load_n;
            acc[3] += g[0].normal_load_n;
            acc[4] += e.gear[1].normal_load_n + e.gear[2].normal_load_n;
            acc[5] += g[1].normal_load_n + g[2].normal_load_n;
            acc[6] += g[0].longitudinal_friction_n;
            acc[7] += e.mu_braking;
            acc[8] += (g[1].longitudinal_friction_n + g[2].longitudinal_friction_n)
                / (g[1].normal_load_n + g[2].normal_load_n);
            acc[9] += 1.0;
            body[0] += e.tyre_force_body_n.x() - t.tyre_force_body_n.x();
            body[1] += e.tyre_force_body_n.z() - t.tyre_force_body_n.z();
            body[2] += e.tyre_moment_body_n_m.y() - t.tyre_moment_body_n_m.y();
            let s = &samples[samples.iter().position(|s| s.time_s >= e.time_s).unwrap_or(0)];
            body[3] += (s.attitude.pitch_rad - t.attitude_runway.pitch_rad).to_degrees();
            body[4] += t.mass_kg * t.specific_force_body_mps2.x()
                - t.aero_force_body_n.x()
                - t.thrust_force_body_n.x()
                - t.tyre_force_body_n.x();
            body[5] += t.tyre_force_body_n.x();
            body[6] += t.attitude_runway.pitch_rad.to_degrees();
            body[7] +=
                s.mass_kg * s.specific_force_body_mps2.x() - t.mass_kg * t.specific_force_body_mps2.x();
            let st = AeroState {
                alpha_rad: s.alpha_rad,
                beta_rad: s.beta_rad,
                true_airspeed_mps: s.true_airspeed_mps,
                air_density_kg_m3: estimator::atmosphere::air_density_kg_m3(
                    s.pressure_altitude_m,
                    s.outside_air_temperature_k,
                ),
                flap_rad: s.flap_rad,
                spoiler_fraction: s.spoiler_fraction,
                body_rates_radps: t.body_rates_radps,
                height_above_ground_m: ac.aero_height_on_ground_m(),
                elevator_rad: s.elevator_rad,
                stabiliser_rad: 0.0,
            };
            body[8] += aero_wrench(&ac, &st).force_n.x() - t.aero_force_body_n.x();
            extra[0] +=
                estimator::aero::thrust_wrench(&ac, &s.net_thrust_n).force_n.x() - t.thrust_force_body_n.x();
            extra[1] += (s.alpha_rad - t.alpha_rad).to_degrees();
            extra[2] += s.spoiler_fraction - t.spoiler_fraction;
            extra[3] += s.true_airspeed_mps - t.true_airspeed_mps;
        }
        println!(
        "recorded m f_x - truth {:+.0} N; file aero x at the recorded inputs - truth {:+.0} N; thrust x {:+.0} N; alpha {:+.3} deg, spoiler {:+.4}, TAS {:+.3} m/s",
        body[7] / acc[9], body[8] / acc[9], extra[0] / acc[9], extra[1] / acc[9], extra[2] / acc[9], extra[3] / acc[9]
    );
        println!(
        "body axes, estimate - truth: tyre force x {:+.0} N z {:+.0} N, moment y {:+.0} N m; recorded pitch - truth {:+.3} deg; truth m f - aero - thrust - tyre (x) {:+.1} N; truth tyre x {:.0} N, pitch {:.2} deg",
        body[0] / acc[9], body[1] / acc[9], body[2] / acc[9], body[3] / acc[9], body[4] / acc[9], body[5] / acc[9], body[6] / acc[9]
    );
        let n = acc[9];
        println!(
        "full braking, exact recorder, {n} frames: retarding tyre force est {:.0} truth {:.0} N ({:+.0}); nose load est {:.0} truth {:.0} N ({:+.0}); main load est {:.0} truth {:.0} N ({:+.0}); truth nose friction {:.0} N; mu_braking est {:.4} truth {:.4} ({:+.2} %)",
        acc[0] / n, acc[1] / n, (acc[0] - acc[1]) / n,
        acc[2] / n, acc[3] / n, (acc[2] - acc[3]) / n,
        acc[4] / n, acc[5] / n, (acc[4] - acc[5]) / n,
        acc[6] / n, acc[7] / n, acc[8] / n, 100.0 * (acc[7] / acc[8] - 1.0)
    );
    }
}
