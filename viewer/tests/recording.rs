//! End-to-end: write a synthetic landing, decode the `.rrd`, compare bit for bit.

use std::path::PathBuf;

use runway_friction_viewer::{
    entity_paths, read_scalar_series, sim_time_nanos, AircraftShape, EstimateFrame, FdrFrame,
    LandingRecording, RunwayInfo, TruthFrame, ViewerError,
};

const STEPS: usize = 300;
const DT_S: f64 = 0.05;
/// Estimates are invalid for the first steps (estimator warming up).
const FIRST_VALID_STEP: usize = 20;
/// The FDR records at 8 Hz on its own clock, offset from the simulation steps.
const FDR_DT_S: f64 = 0.125;
const FDR_T0_S: f64 = 0.01;

fn tmp_path(name: &str) -> PathBuf {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("runway-friction-viewer-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

fn runway() -> RunwayInfo {
    RunwayInfo {
        length_m: 3000.0,
        width_m: 45.0,
        surface: "wet, 3 mm standing water".into(),
    }
}

fn shape() -> AircraftShape {
    AircraftShape {
        gear_contact_body_m: [[14.0, 0.0, 3.0], [-1.5, -3.8, 3.1], [-1.5, 3.8, 3.1]],
        fuselage_length_m: 38.0,
        wing_span_m: 34.0,
    }
}

/// A landing roll from a formula: decelerating, slight yaw oscillation, braking from 3 s.
fn truth(i: usize) -> TruthFrame {
    let t = i as f64 * DT_S;
    let v0 = 70.0;
    let a = 2.5;
    let v = (v0 - a * t).max(0.0);
    let x = 300.0 + v0 * t - 0.5 * a * t * t;
    let yaw = 0.02 * (0.7 * t).sin();
    let pitch = 0.03 * (-t).exp();
    // q = yaw about z, then pitch about y (runway_from_body).
    let (cy, sy) = ((yaw / 2.0).cos(), (yaw / 2.0).sin());
    let (cp, sp) = ((pitch / 2.0).cos(), (pitch / 2.0).sin());
    let q = [cy * cp, -sy * sp, cy * sp, sy * cp];
    let brake = if t > 3.0 { (0.3 * (t - 3.0)).min(0.8) } else { 0.0 };
    let antiskid = brake * (1.0 - 0.1 * (5.0 * t).sin().abs());
    let slip = [0.05 * antiskid + 0.001 * (3.0 * t).sin(), 0.05 * antiskid];
    let weight_n = 60_000.0 * 9.81;
    let lift_share = (1.0 - t / 15.0).clamp(0.0, 1.0) * 0.4;
    let nz = weight_n * (1.0 - lift_share);
    let loads = [0.08 * nz, 0.46 * nz, 0.46 * nz];
    let mu = 0.05 + 0.25 * antiskid + 1e-3 * (t * 1.3).cos();
    let mu_lat = 0.01 * (0.7 * t).cos();
    let force = |k: usize, m: f64| [-m * loads[k], mu_lat * loads[k], -loads[k]];
    TruthFrame {
        time_s: t,
        position_runway_m: [x, 0.5 * (0.3 * t).sin(), -3.2],
        attitude_runway_from_body: q,
        ground_speed_mps: v,
        wheel_speed_mps: [v * (1.0 - slip[0]), v * (1.0 - slip[1])],
        slip_ratio: slip,
        brake_command: [brake, brake * 0.98],
        brake_after_antiskid: [antiskid, antiskid * 0.98],
        gear_force_runway_n: [force(0, 0.01), force(1, mu), force(2, mu)],
        normal_load_n: loads,
        mu_true: mu,
        mu_true_lateral: mu_lat,
    }
}

fn estimate(i: usize) -> EstimateFrame {
    let tr = truth(i);
    EstimateFrame {
        time_s: tr.time_s,
        valid: i >= FIRST_VALID_STEP,
        mu_longitudinal: tr.mu_true * (1.0 + 0.05 * (tr.time_s * 2.1).sin()),
        mu_lateral: tr.mu_true_lateral + 0.002,
        mu_braking: tr.mu_true * 1.1,
        normal_load_n: tr.normal_load_n.map(|n| n * 1.02),
    }
}

fn fdr_time(k: usize) -> f64 {
    FDR_T0_S + k as f64 * FDR_DT_S
}

fn fdr_values(k: usize) -> [(&'static str, f64); 3] {
    let t = fdr_time(k);
    [
        ("pitch_deg", 1.5 * (-t).exp() + 0.01 * (t * 3.0).sin()),
        ("groundspeed_kt", (70.0 - 2.5 * t) * 1.943_844),
        ("brake_pressure_left_psi", 1200.0 * (t / 15.0)),
    ]
}

/// Log steps `0..steps` (truth, estimate and the FDR samples that fall before each step).
fn log_steps(rec: &mut LandingRecording, steps: usize) -> Result<(), ViewerError> {
    let mut k = 0;
    for i in 0..steps {
        let t = i as f64 * DT_S;
        while fdr_time(k) <= t {
            let params = fdr_values(k);
            rec.log_fdr(&FdrFrame {
                time_s: fdr_time(k),
                params: &params,
            })?;
            k += 1;
        }
        rec.log_truth(&truth(i))?;
        rec.log_estimate(&estimate(i))?;
    }
    Ok(())
}

fn assert_series(path: &PathBuf, entity: &str, expected: &[(f64, f64)]) {
    let got = read_scalar_series(path, entity).unwrap();
    assert_eq!(got.len(), expected.len(), "{entity}: number of samples");
    for (n, (&(tg, vg), &(te, ve))) in got.iter().zip(expected).enumerate() {
        assert_eq!(
            vg.to_bits(),
            ve.to_bits(),
            "{entity}[{n}]: value {vg} != logged {ve}"
        );
        // Rerun stores integer nanoseconds: the time comes back as that, exactly.
        assert_eq!(
            tg,
            sim_time_nanos(te) as f64 / 1e9,
            "{entity}[{n}]: time {tg} != logged {te}"
        );
        assert!((tg - te).abs() <= 1e-9, "{entity}[{n}]: time {tg} vs {te}");
    }
}

fn expected_entities() -> Vec<String> {
    let mut e: Vec<String> = [
        "world",
        "world/runway",
        "world/runway/markings",
        "world/runway/label",
        "runway_info",
        "world/aircraft/shape",
        "world/aircraft/gear/nose",
        "world/aircraft/gear/left",
        "world/aircraft/gear/right",
        "world/aircraft",
        "world/aircraft/gear/nose/force",
        "world/aircraft/gear/left/force",
        "world/aircraft/gear/right/force",
        "friction/mu_true",
        "friction/mu_estimated",
        "friction/mu_braking_estimated",
        "friction/mu_lateral_true",
        "friction/mu_lateral_estimated",
        "gear/slip/left",
        "gear/slip/right",
        "brakes/left/commanded",
        "brakes/left/after_antiskid",
        "brakes/right/commanded",
        "brakes/right/after_antiskid",
        "speed/ground_speed",
        "speed/wheel/left",
        "speed/wheel/right",
        "fdr/pitch_deg",
        "fdr/groundspeed_kt",
        "fdr/brake_pressure_left_psi",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    for g in ["nose", "left", "right"] {
        e.push(format!("gear/normal_load/{g}/true"));
        e.push(format!("gear/normal_load/{g}/estimated"));
    }
    e
}

#[test]
fn full_landing_round_trips_bit_for_bit() {
    let path = tmp_path("full.rrd");
    let mut rec =
        LandingRecording::create(&path, "runway_friction_test", &runway(), &shape()).expect("create");
    log_steps(&mut rec, STEPS).unwrap();
    rec.finish().expect("finish");

    let entities = entity_paths(&path).unwrap();
    for e in expected_entities() {
        assert!(entities.contains(&e), "missing entity {e} in {entities:?}");
    }

    let truths: Vec<TruthFrame> = (0..STEPS).map(truth).collect();
    let valid: Vec<EstimateFrame> = (0..STEPS).map(estimate).filter(|e| e.valid).collect();
    assert_eq!(valid.len(), STEPS - FIRST_VALID_STEP);

    let series = |f: &dyn Fn(&TruthFrame) -> f64| -> Vec<(f64, f64)> {
        truths.iter().map(|t| (t.time_s, f(t))).collect()
    };
    let est_series = |f: &dyn Fn(&EstimateFrame) -> f64| -> Vec<(f64, f64)> {
        valid.iter().map(|e| (e.time_s, f(e))).collect()
    };

    assert_series(&path, "friction/mu_true", &series(&|t| t.mu_true));
    assert_series(&path, "friction/mu_lateral_true", &series(&|t| t.mu_true_lateral));
    assert_series(
        &path,
        "/friction/mu_estimated",
        &est_series(&|e| e.mu_longitudinal),
    );
    assert_series(
        &path,
        "friction/mu_lateral_estimated",
        &est_series(&|e| e.mu_lateral),
    );
    assert_series(
        &path,
        "friction/mu_braking_estimated",
        &est_series(&|e| e.mu_braking),
    );
    for (i, g) in ["nose", "left", "right"].iter().enumerate() {
        assert_series(
            &path,
            &format!("gear/normal_load/{g}/true"),
            &series(&|t| t.normal_load_n[i]),
        );
        assert_series(
            &path,
            &format!("gear/normal_load/{g}/estimated"),
            &est_series(&|e| e.normal_load_n[i]),
        );
    }
    for (i, g) in ["left", "right"].iter().enumerate() {
        assert_series(&path, &format!("gear/slip/{g}"), &series(&|t| t.slip_ratio[i]));
        assert_series(
            &path,
            &format!("speed/wheel/{g}"),
            &series(&|t| t.wheel_speed_mps[i]),
        );
        assert_series(
            &path,
            &format!("brakes/{g}/commanded"),
            &series(&|t| t.brake_command[i]),
        );
        assert_series(
            &path,
            &format!("brakes/{g}/after_antiskid"),
            &series(&|t| t.brake_after_antiskid[i]),
        );
    }
    assert_series(&path, "speed/ground_speed", &series(&|t| t.ground_speed_mps));

    // FDR: at the recorder's own times, exactly what was passed in.
    let last_t = (STEPS - 1) as f64 * DT_S;
    let fdr_k: Vec<usize> = (0..).take_while(|&k| fdr_time(k) <= last_t).collect();
    for (p, name) in ["pitch_deg", "groundspeed_kt", "brake_pressure_left_psi"]
        .iter()
        .enumerate()
    {
        let expected: Vec<(f64, f64)> = fdr_k.iter().map(|&k| (fdr_time(k), fdr_values(k)[p].1)).collect();
        assert_series(&path, &format!("fdr/{name}"), &expected);
    }

    // No estimate before it became valid: no NaN, no placeholder.
    let est = read_scalar_series(&path, "friction/mu_estimated").unwrap();
    assert!(est.iter().all(|(_, v)| v.is_finite()));
    assert_eq!(est[0].0, valid[0].time_s);
}

#[test]
fn dropped_without_finish_is_complete() {
    let path = tmp_path("dropped.rrd");
    {
        let mut rec = LandingRecording::create(&path, "runway_friction_test", &runway(), &shape()).unwrap();
        log_steps(&mut rec, 50).unwrap();
        // no finish(): Drop must flush and close
    }
    let mu = read_scalar_series(&path, "friction/mu_true").unwrap();
    assert_eq!(mu.len(), 50);
    assert_eq!(mu[49].1.to_bits(), truth(49).mu_true.to_bits());
}

#[test]
fn dropped_during_panic_is_complete() {
    let path = tmp_path("panicked.rrd");
    let p = path.clone();
    let result = std::panic::catch_unwind(move || {
        let mut rec = LandingRecording::create(&p, "runway_friction_test", &runway(), &shape()).unwrap();
        log_steps(&mut rec, 40).unwrap();
        panic!("simulated failure mid-landing");
    });
    assert!(result.is_err());
    let mu = read_scalar_series(&path, "friction/mu_true").unwrap();
    assert_eq!(mu.len(), 40);
    assert!(entity_paths(&path)
        .unwrap()
        .contains(&"world/aircraft".to_string()));
}

#[test]
fn errors_name_the_file() {
    let bad = std::env::temp_dir().join("runway-friction-viewer-no-such-dir/x/y.rrd");
    let err = LandingRecording::create(&bad, "t", &runway(), &shape()).unwrap_err();
    assert!(matches!(err, ViewerError::Create { .. }), "{err:?}");
    assert!(err.to_string().contains("y.rrd"), "{err}");

    let missing = tmp_path("never-written.rrd");
    let err = read_scalar_series(&missing, "friction/mu_true").unwrap_err();
    assert!(err.to_string().contains("never-written.rrd"), "{err}");

    let not_rrd = tmp_path("not-an-rrd.rrd");
    std::fs::write(&not_rrd, b"this is not an rrd file at all").unwrap();
    let err = entity_paths(&not_rrd).unwrap_err();
    assert!(matches!(err, ViewerError::Decode { .. }), "{err:?}");
    assert!(err.to_string().contains("not-an-rrd.rrd"), "{err}");
}

#[test]
fn bad_fdr_name_is_rejected() {
    let path = tmp_path("bad-fdr.rrd");
    let mut rec = LandingRecording::create(&path, "runway_friction_test", &runway(), &shape()).unwrap();
    let err = rec
        .log_fdr(&FdrFrame {
            time_s: 0.0,
            params: &[("pitch deg/raw", 1.0)],
        })
        .unwrap_err();
    assert!(matches!(err, ViewerError::FdrName { .. }), "{err:?}");
    rec.finish().unwrap();
}
