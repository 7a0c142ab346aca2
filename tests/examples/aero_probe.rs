//! The shipped aircraft file's aerodynamics against the simulator's truth
//! along one approach landing: at each truth sample, the file's lift and drag
//! (from the truth's own alpha, airspeed, density, surfaces, rates, height)
//! over the truth's aerodynamic force in wind axes, binned by phase.
//! `cargo run --release -p integration-tests --example aero_probe -- dry`
use estimator::aero::{aero_wrench, AeroState};
use estimator::Aircraft;
use integration_tests::calibration::approach_landing_with_truth;

fn main() {
    let surface = std::env::args().nth(1).unwrap_or("dry".into());
    let (_sc, _opts, r) = approach_landing_with_truth(&surface, 1);
    let ac = Aircraft::default_bizjet();
    let mut last_bin = String::new();
    let (mut n, mut sl, mut sd, mut slt, mut sdt, mut sm, mut smt) = (0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    for t in r.truth.iter().step_by(10) {
        let s = AeroState {
            alpha_rad: t.alpha_rad,
            beta_rad: t.beta_rad,
            true_airspeed_mps: t.true_airspeed_mps,
            air_density_kg_m3: t.air_density_kg_m3,
            flap_rad: t.flap_rad,
            spoiler_fraction: t.spoiler_fraction,
            body_rates_radps: t.body_rates_radps,
            height_above_ground_m: t.aero_height_m,
            elevator_rad: t.elevator_rad,
            stabiliser_rad: 0.0,
        };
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
}
