//! `runway-mu land --online-calibration`: the FMU's real-time calibration
//! from the command line. The summary JSON carries the calibration state
//! and the approach and ground-roll factors of an approach landing.
//!
//! Needs the packaged FMU (`cargo xtask fmu`; `RUNWAY_FRICTION_FMU_DIR`
//! points elsewhere); an FMU without the parameter `online_calibration`
//! (a stale package from before the real-time calibration) fails the test.

use runway_friction_fmi_master::{CoSimFmu, FmiVersion};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn runway_mu(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_runway-mu"))
        .args(args)
        .output()
        .unwrap()
}

fn fmu_path() -> PathBuf {
    let dir = std::env::var_os("RUNWAY_FRICTION_FMU_DIR")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("CARGO_TARGET_DIR").map(|t| PathBuf::from(t).join("fmu")))
        .unwrap_or_else(|| PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../target/fmu")));
    let p = dir.join("RunwayFriction.fmu");
    assert!(
        p.is_file(),
        "{} not found: run `cargo xtask fmu` first",
        p.display()
    );
    p
}

fn has_online_calibration(fmu: &Path) -> bool {
    let f = CoSimFmu::load(fmu, FmiVersion::Fmi2, "test").expect("load the FMU");
    f.variable("online_calibration").is_ok()
}

#[test]
fn online_calibration_summary_carries_state_and_ground_roll_factors() {
    let fmu = fmu_path();
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("runway-mu-online-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let json = dir.join("summary.json");
    let args = [
        "land",
        "--approach",
        "--surface",
        "wet",
        "--quiet",
        "--online-calibration",
        "--fmu",
        fmu.to_str().unwrap(),
        "--json",
        json.to_str().unwrap(),
    ];
    let out = runway_mu(&args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!err.contains("panicked"), "{err}");
    // The packaged FMU is this workspace's: it must have the real-time
    // calibration (a stale `target/fmu` from before it fails here rather
    // than passing on the refusal path).
    assert!(
        has_online_calibration(&fmu),
        "{} has no parameter online_calibration: stale FMU, rebuild with `cargo xtask fmu`",
        fmu.display()
    );
    assert!(out.status.success(), "{err}");
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let c = &v["online_calibration"];
    assert!(c.is_object(), "no online_calibration in {v}");
    // The brakes were applied: the calibration froze, after touchdown and
    // before the full braking ended.
    assert_eq!(c["calibration_state"], 3, "{c}");
    let frozen = c["frozen_at_estimate_time_s"]
        .as_f64()
        .expect("frozen_at_estimate_time_s");
    let td = v["touchdown_time_s"].as_f64().unwrap();
    let fb_end = v["full_braking_end_s"].as_f64().unwrap();
    assert!(
        frozen > td && frozen < fb_end,
        "froze at {frozen} s, touchdown {td} s"
    );
    for phase in ["approach", "ground_roll"] {
        let factors = c[phase]
            .as_object()
            .unwrap_or_else(|| panic!("no {phase} in {c}"));
        assert!(!factors.is_empty(), "{phase}: no factors");
        for (name, f) in factors {
            let value = f["value"]
                .as_f64()
                .unwrap_or_else(|| panic!("{phase}.{name}: {f}"));
            let sigma = f["sigma"]
                .as_f64()
                .unwrap_or_else(|| panic!("{phase}.{name}: {f}"));
            assert!(
                value.is_finite() && sigma.is_finite() && sigma > 0.0,
                "{phase}.{name}: {f}"
            );
            // Factors have a status; a derived figure (the correction) may not.
            if let Some(status) = f.get("status") {
                let status = status.as_i64().unwrap_or_else(|| panic!("{phase}.{name}: {f}"));
                assert!((0..=3).contains(&status), "{phase}.{name}: {f}");
            }
        }
    }
    // The free roll identifies the ground-roll drag on this landing (alone
    // or in combination with another factor).
    let drag = c["ground_roll"]["drag_scale"]["status"].as_i64();
    assert!(matches!(drag, Some(1 | 2)), "{c}");
    // Without the flag there is no calibration in the summary.
    let plain = runway_mu(&[
        "land",
        "--approach",
        "--surface",
        "wet",
        "--quiet",
        "--fmu",
        fmu.to_str().unwrap(),
    ]);
    assert!(plain.status.success());
    let p: serde_json::Value = serde_json::from_slice(&plain.stdout).unwrap();
    assert!(p.get("online_calibration").is_none());
    // The uncalibrated means the calibrated run reports are the plain run's
    // estimate (the FMU's *_uncalibrated outputs are the file as it is).
    // The calibrated run also sets the runway's pressure altitude, which
    // gives the airborne frames a height (their ground effect): the frames
    // whose filter window reaches back across touchdown differ a little, so
    // the whole ground roll's mean agrees to 1e-3; full braking, a window
    // and more after touchdown, to the last bits.
    for (cal, plain_key, tol) in [
        (
            "mu_est_uncalibrated_mean_ground_roll",
            "mu_est_mean_ground_roll",
            1e-3,
        ),
        (
            "mu_est_uncalibrated_mean_full_braking",
            "mu_est_mean_full_braking",
            1e-12,
        ),
        (
            "mu_braking_est_uncalibrated_mean_full_braking",
            "mu_braking_est_mean_full_braking",
            1e-12,
        ),
    ] {
        let a = c[cal].as_f64().unwrap_or_else(|| panic!("no {cal} in {c}"));
        let b = p[plain_key].as_f64().unwrap();
        assert!((a - b).abs() <= tol * b.abs(), "{cal} {a} vs {plain_key} {b}");
    }
    eprintln!(
        "full-braking mu: calibrated {}, uncalibrated {}",
        v["mu_est_mean_full_braking"], c["mu_est_uncalibrated_mean_full_braking"]
    );
}

#[test]
fn online_calibration_is_refused_in_process() {
    let out = runway_mu(&["land", "--in-process", "--online-calibration", "--quiet"]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("--online-calibration") && err.contains("--in-process"),
        "{err}"
    );
    assert!(!err.contains("panicked"), "{err}");
}
