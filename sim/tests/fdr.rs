//! The recorder: per-parameter sample-and-hold at its own interval,
//! quantisation to the recorded resolution, seeded noise, frames at the
//! frame rate, SI at the edge.

use estimator::{Aircraft, EulerAngles, Vec3, G0_MPS2};
use runway_friction_sim::{FdrConfig, FdrFrame, FdrRecorder, TruthSample};

/// A synthetic truth at 1 kHz: pitch ramps 0.9 deg/s, heading ramps through
/// north, specific force ramps.
fn synthetic(n: usize) -> Vec<TruthSample> {
    (0..n)
        .map(|k| {
            let t = k as f64 * 1e-3;
            TruthSample {
                time_s: t,
                attitude_ned: EulerAngles::new(0.0, (0.9 * t).to_radians(), (-2.0 + 3.0 * t).to_radians()),
                specific_force_body_mps2: Vec3::new(-0.1 * t * G0_MPS2, 0.0, -G0_MPS2),
                true_airspeed_mps: 50.0 - t,
                ground_speed_mps: 50.0 - t,
                outside_air_temperature_k: 288.15,
                mass_kg: 6400.0,
                weight_on_wheels: t > 0.6,
                ..TruthSample::default()
            }
        })
        .collect()
}

fn record(cfg: FdrConfig, truth: &[TruthSample]) -> Vec<FdrFrame> {
    let mut r = FdrRecorder::new(cfg, &Aircraft::default_bizjet()).unwrap();
    truth.iter().filter_map(|t| r.push(t)).collect()
}

#[test]
fn appendix_m_recorder_holds_each_parameter_at_its_own_interval() {
    let truth = synthetic(4001);
    let frames = record(FdrConfig::appendix_m(), &truth);
    // 8 Hz frames from t = 0 to 4 s.
    assert_eq!(frames.len(), 33);
    for (j, f) in frames.iter().enumerate() {
        assert!((f.sample.time_s - j as f64 * 0.125).abs() < 1e-12);
        // Pitch sampled every 0.25 s and quantised to 0.5 deg.
        let t_pitch = (f.sample.time_s / 0.25 + 1e-9).floor() * 0.25;
        let want = ((0.9 * t_pitch) / 0.5).round() * 0.5;
        assert!(
            (f.sample.attitude.pitch_rad.to_degrees() - want).abs() < 1e-9,
            "pitch at {}",
            f.sample.time_s
        );
        // Heading sampled every 1 s, wrapped into [0, 360).
        let t_hdg = f.sample.time_s.floor();
        let want = ((-2.0 + 3.0 * t_hdg) / 0.5).round() * 0.5;
        let got = f.sample.attitude.yaw_rad.to_degrees();
        assert!(
            (got - want.rem_euclid(360.0)).abs() < 1e-9,
            "heading {got} vs {want}"
        );
        assert!((0.0..360.0).contains(&got));
        // Normal acceleration: 1 g load factor -> (0, 0, -g) specific force.
        assert!((f.sample.specific_force_body_mps2.z() + G0_MPS2).abs() < 1e-12);
        // Long accel on 0.004 g steps.
        let q = f.raw[0] / 0.004;
        assert!((q - q.round()).abs() < 1e-9);
        assert_eq!(f.sample.mass_kg, 6400.0);
        assert_eq!(f.sample.on_ground, Some(f.sample.time_s >= 0.75 - 1e-9));
    }
}

#[test]
fn high_rate_exact_recorder_passes_the_truth_through() {
    let truth = synthetic(1001);
    let mut cfg = FdrConfig::high_rate(50.0);
    cfg.quantise = false;
    let frames = record(cfg, &truth);
    assert_eq!(frames.len(), 51);
    for f in &frames {
        let k = (f.sample.time_s * 1000.0).round() as usize;
        let t = &truth[k];
        assert!((f.sample.attitude.pitch_rad - t.attitude_ned.pitch_rad).abs() < 1e-12);
        assert!((f.sample.specific_force_body_mps2.x() - t.specific_force_body_mps2.x()).abs() < 1e-12);
        assert!((f.sample.true_airspeed_mps - t.true_airspeed_mps).abs() < 1e-9);
    }
}

#[test]
fn noise_is_seeded_deterministic_and_of_the_configured_size() {
    let truth = synthetic(20001);
    let mut cfg = FdrConfig::high_rate(100.0);
    cfg.quantise = false;
    cfg.noise = true;
    cfg.seed = 3;
    let a = record(cfg.clone(), &truth);
    let b = record(cfg.clone(), &truth);
    cfg.seed = 4;
    let c = record(cfg.clone(), &truth);
    assert_eq!(a, b);
    assert_ne!(a, c);
    // Normal-acceleration noise: sigma 0.002 g.
    let res: Vec<f64> = a.iter().map(|f| f.raw[2] - 1.0).collect();
    let m = res.iter().sum::<f64>() / res.len() as f64;
    let sd = (res.iter().map(|r| (r - m).powi(2)).sum::<f64>() / res.len() as f64).sqrt();
    assert!((sd / 0.002 - 1.0).abs() < 0.1, "sd {sd}");
    assert!(m.abs() < 3.0 * 0.002 / (res.len() as f64).sqrt() * 2.0);
}

#[test]
fn bias_shifts_the_recorded_value() {
    let truth = synthetic(1001);
    let mut cfg = FdrConfig::high_rate(10.0);
    cfg.quantise = false;
    cfg.bias = true;
    cfg.pitch.bias = 0.3;
    let frames = record(cfg, &truth);
    let f = &frames[5];
    assert!((f.sample.attitude.pitch_rad.to_degrees() - (0.45 + 0.3)).abs() < 1e-9);
}

#[test]
fn invalid_recorder_settings_are_rejected_by_name() {
    let mut cfg = FdrConfig::appendix_m();
    cfg.frame_rate_hz = 0.0;
    let e = FdrRecorder::new(cfg, &Aircraft::default_bizjet()).unwrap_err();
    assert!(e.contains("frame_rate_hz"), "{e}");
}

/// A truth at 30 Hz (its steps fall on none of the 8 Hz recorder's
/// instants): every exact-recorded parameter equals the linear ramp at its
/// own sampling instant (the interpolation between the bracketing samples),
/// heading through north included, frames stamped on their grid, and the
/// air/ground discrete taken from the nearer sample.
#[test]
fn steps_off_the_recorder_grid_are_interpolated_at_the_sampling_instants() {
    let truth: Vec<TruthSample> = synthetic(4001)
        .into_iter()
        .filter(|t| ((t.time_s * 1e3).round() as usize).is_multiple_of(33))
        .collect();
    let mut cfg = FdrConfig::appendix_m();
    cfg.quantise = false;
    let frames = record(cfg, &truth);
    // Frames at 0, 0.125, ... 3.875 s (the last truth sample is at 3.993 s).
    assert_eq!(frames.len(), 32);
    for (j, f) in frames.iter().enumerate() {
        let t = j as f64 * 0.125;
        assert!((f.sample.time_s - t).abs() < 1e-12);
        let t_pitch = (t / 0.25 + 1e-9).floor() * 0.25;
        assert!(
            (f.sample.attitude.pitch_rad.to_degrees() - 0.9 * t_pitch).abs() < 1e-9,
            "pitch at {t}: {}",
            f.sample.attitude.pitch_rad.to_degrees()
        );
        let t_hdg = t.floor();
        let want = (-2.0 + 3.0 * t_hdg).rem_euclid(360.0);
        let got = f.sample.attitude.yaw_rad.to_degrees();
        assert!((got - want).abs() < 1e-9, "heading at {t}: {got} vs {want}");
        // Longitudinal acceleration every 0.25 s: -0.1 t g.
        assert!((f.sample.specific_force_body_mps2.x() / G0_MPS2 + 0.1 * t_pitch).abs() < 1e-12);
        // Air/ground every 0.25 s: weight on wheels from 0.6 s; the samples
        // bracketing 0.75 s are 0.726 (on the ground) and 0.759 s.
        let t_wow = (t / 0.25 + 1e-9).floor() * 0.25;
        assert_eq!(f.sample.on_ground, Some(t_wow > 0.6), "air/ground at {t}");
    }
}

/// `push_before` (the simulator loop's call, which keeps the previous truth
/// sample only when an instant falls before the next sample) records the
/// same frames, bit for bit, as `push`, which always keeps it: here on a
/// 30 ms truth step, which falls between most of the Appendix-M sampling
/// instants, so the interpolation between samples is exercised throughout.
#[test]
fn push_before_records_the_same_frames_as_push() {
    let truth: Vec<TruthSample> = synthetic(4001).into_iter().step_by(30).collect();
    let expected = record(FdrConfig::appendix_m(), &truth);
    let mut r = FdrRecorder::new(FdrConfig::appendix_m(), &Aircraft::default_bizjet()).unwrap();
    let got: Vec<FdrFrame> = truth
        .iter()
        .enumerate()
        .filter_map(|(k, t)| r.push_before(t, truth.get(k + 1).map_or(f64::INFINITY, |n| n.time_s)))
        .collect();
    assert_eq!(got.len(), expected.len());
    assert!(expected.len() > 30);
    for (g, e) in got.iter().zip(&expected) {
        let bits = |f: &FdrFrame| f.raw.map(f64::to_bits);
        assert_eq!(bits(g), bits(e), "frame at {} s", e.sample.time_s);
    }
}
