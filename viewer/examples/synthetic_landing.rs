//! Write a synthetic landing roll to an `.rrd` file, for looking at the layout without the
//! simulator: `cargo run -p runway-friction-viewer --example synthetic_landing -- out.rrd`.

use runway_friction_viewer::{
    AircraftShape, EstimateFrame, FdrFrame, LandingRecording, RunwayInfo, TruthFrame, ViewerError,
};

fn main() -> Result<(), ViewerError> {
    let path = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "synthetic_landing.rrd".into());
    let shape = AircraftShape {
        gear_contact_body_m: [[14.0, 0.0, 3.0], [-1.5, -3.8, 3.1], [-1.5, 3.8, 3.1]],
        fuselage_length_m: 38.0,
        wing_span_m: 34.0,
    };
    let runway = RunwayInfo {
        length_m: 3000.0,
        width_m: 45.0,
        surface: "wet, 3 mm standing water".into(),
    };
    let mut rec = LandingRecording::create(&path, "runway_friction_example", &runway, &shape)?;

    let dt = 0.05;
    let mass_kg = 60_000.0;
    for i in 0..600 {
        let t = i as f64 * dt;
        let brake = if t > 3.0 { (0.3 * (t - 3.0)).min(0.8) } else { 0.0 };
        let antiskid = brake * (1.0 - 0.15 * (5.0 * t).sin().abs());
        let mu = 0.04 + 0.22 * antiskid;
        let decel = 0.5 + 9.81 * mu;
        let v0 = 70.0;
        let t_stop = v0 / decel;
        let tc = t.min(t_stop);
        let v = (v0 - decel * tc).max(0.0);
        let x = 250.0 + v0 * tc - 0.5 * decel * tc * tc;
        let yaw: f64 = 0.02 * (0.5 * t).sin();
        let pitch: f64 = 0.04 * (-0.8 * t).exp();
        let (cy, sy) = ((yaw / 2.0).cos(), (yaw / 2.0).sin());
        let (cp, sp) = ((pitch / 2.0).cos(), (pitch / 2.0).sin());
        let lift_share = (1.0 - t / 12.0).clamp(0.0, 1.0) * 0.5;
        let nz = mass_kg * 9.81 * (1.0 - lift_share);
        let loads = [0.08 * nz, 0.46 * nz, 0.46 * nz];
        let mu_lat = 0.01 * (0.5 * t).cos();
        let slip = 0.08 * antiskid;
        let force = |k: usize, m: f64| [-m * loads[k], -mu_lat * loads[k], -loads[k]];
        rec.log_truth(&TruthFrame {
            time_s: t,
            position_runway_m: [x, 0.8 * (0.3 * t).sin(), -3.1],
            attitude_runway_from_body: [cy * cp, -sy * sp, cy * sp, sy * cp],
            ground_speed_mps: v,
            wheel_speed_mps: [v * (1.0 - slip), v * (1.0 - slip * 0.97)],
            slip_ratio: [slip, slip * 0.97],
            brake_command: [brake, brake],
            brake_after_antiskid: [antiskid, antiskid * 0.98],
            gear_force_runway_n: [force(0, 0.01), force(1, mu), force(2, mu)],
            normal_load_n: loads,
            mu_true: mu,
            mu_true_lateral: mu_lat,
        })?;
        rec.log_estimate(&EstimateFrame {
            time_s: t,
            valid: t > 1.5,
            mu_longitudinal: mu * (1.0 + 0.08 * (2.0 * t).sin()),
            mu_lateral: mu_lat + 0.003,
            mu_braking: mu * 1.1,
            normal_load_n: loads.map(|n| n * (1.0 + 0.03 * (t).cos())),
        })?;
        if i % 4 == 1 {
            rec.log_fdr(&FdrFrame {
                time_s: t,
                params: &[
                    ("pitch_deg", pitch.to_degrees()),
                    ("heading_deg", 90.0 + yaw.to_degrees()),
                    ("groundspeed_kt", v * 1.943_844),
                ],
            })?;
        }
    }
    rec.finish()?;
    println!("wrote {path}");
    Ok(())
}
