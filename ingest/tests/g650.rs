//! End to end on a real docket export: the NTSB DCA11MA076 G650 take-off
//! runs (data/ntsb-dca11ma076-g650/486142.csv) with the shipped mapping and
//! G650-class aircraft file.

use estimator::Aircraft;
use runway_friction_ingest::events::EventKind;
use runway_friction_ingest::{estimate_file, EstimateOptions, Mapping};
use std::path::Path;

fn repo(p: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(p)
}

#[test]
fn g650_take_off_rolls_and_rolling_resistance() {
    let mapping = Mapping::from_file(&repo("data/ntsb-dca11ma076-g650/486142.map.toml")).unwrap();
    let aircraft = Aircraft::from_file(&repo("estimator/aircraft/g650.toml")).unwrap();
    let out = estimate_file(
        &repo("data/ntsb-dca11ma076-g650/486142.csv"),
        &mapping,
        &aircraft,
        "estimator/aircraft/g650.toml",
        &EstimateOptions::default(),
    )
    .unwrap();
    eprintln!("{}", out.text);
    let r = &out.report;
    assert_eq!(r.file.format, "wide CSV (','-delimited)");
    assert_eq!(
        r.frames.rate_hz, 10.0,
        "the file's 10 Hz accelerations set the frame rate"
    );
    assert!(
        r.file.heading.iter().any(|l| l.contains("DCA11MA076")),
        "heading block kept"
    );
    let take_offs: Vec<_> = r.events.iter().filter(|e| e.kind == EventKind::TakeOff).collect();
    assert_eq!(take_offs.len(), 2, "runs 7A1 and 7A2");
    // Brake release of 7A1 is at about 33951 s, of 7A2 at about 34398 s; lift-off
    // (main gear) some 35 s later at 130-140 kt.
    for (e, release) in take_offs.iter().zip([33951.0, 34398.0]) {
        assert!(
            (e.start_time_s - release).abs() < 1.5,
            "start {} vs {release}",
            e.start_time_s
        );
        let lo = e.lift_off_time_s.unwrap();
        assert!(
            (30.0..40.0).contains(&(lo - e.start_time_s)),
            "roll {} s",
            lo - e.start_time_s
        );
        assert!((125.0..150.0).contains(&e.max_ground_speed_kt));
        // At 5-30 kt aerodynamic forces are small: the residual longitudinal
        // tyre force over the normal load is the rolling resistance, small and
        // positive (literature ~0.02, data/reference/public-sources.md).
        let low = e.low_speed.as_ref().expect("frames at 5-30 kt");
        eprintln!(
            "low-speed residual mu {:.4} +- {:.4} over {} frames",
            low.mu_longitudinal_mean, low.mu_longitudinal_sigma, low.frames
        );
        assert!(low.frames >= 30);
        assert!(
            low.mu_longitudinal_mean > 0.0 && low.mu_longitudinal_mean < 0.04,
            "{}",
            low.mu_longitudinal_mean
        );
        // No wheel braking on a take-off run: no code is given.
        assert!(e.thirds.iter().all(|t| t.rwycc.is_none()));
    }
    let src = |i: &str| r.inputs.iter().find(|s| s.input == i).unwrap().source;
    assert_eq!(src("tas"), "derived");
    assert_eq!(src("heading_true"), "derived");
    assert_eq!(src("alpha"), "derived");
    assert_eq!(src("pressure_altitude"), "derived");
    assert_eq!(src("mass"), "defaulted");
    // The JSON carries the schema and version.
    let json = serde_json::to_value(r).unwrap();
    assert_eq!(json["schema"], "runway-friction-report");
    assert_eq!(json["schema_version"], 2);
}

#[test]
fn g650_self_calibration_identifies_thrust_drag_and_biases_and_keeps_the_other_priors() {
    use estimator::calibrate::FactorStatus;
    let mapping = Mapping::from_file(&repo("data/ntsb-dca11ma076-g650/486142.map.toml")).unwrap();
    let aircraft = Aircraft::from_file(&repo("estimator/aircraft/g650.toml")).unwrap();
    let path = repo("data/ntsb-dca11ma076-g650/486142.csv");
    let out = estimate_file(
        &path,
        &mapping,
        &aircraft,
        "g650.toml",
        &EstimateOptions::default(),
    )
    .unwrap();
    eprintln!("{}", out.text);
    let c = out.report.calibration.as_ref().expect("calibration by default");
    assert!(c.applied);
    let kinds: Vec<&str> = c.segments.iter().map(|s| s.kind).collect();
    // Brake holds at rest and take-off rolls; the airborne frames after
    // lift-off are not used (alpha is derived from pitch on this recording).
    assert!(
        kinds.contains(&"standing") && kinds.contains(&"free_roll"),
        "{kinds:?}"
    );
    assert!(!kinds.contains(&"airborne"), "{kinds:?}");
    let f = |n: &str| c.factors.iter().find(|f| f.name == n).unwrap();
    // Physically plausible: net thrust within 10 % of the recorded one, biases
    // an installed accelerometer reads a few mg off (and the pitch offset times g is in x).
    let t = f("thrust_scale");
    assert_eq!(t.status, FactorStatus::Identified);
    assert!((0.9..1.1).contains(&t.value) && t.sigma.unwrap() < 0.05, "{t:?}");
    for n in ["accel_bias_x_mps2", "accel_bias_z_mps2"] {
        let b = f(n);
        assert_eq!(b.status, FactorStatus::Identified, "{n}");
        assert!(b.value.abs() < 0.02 * estimator::G0_MPS2, "{b:?}");
        assert!(b.segments.contains(&"standing"), "{b:?}");
    }
    // The long take-off free rolls narrow the drag's prior by half (the
    // prior-weighted fit uses what they say); nothing sees lift, spoiler
    // drag or pitch trim on the ground without alpha: their priors are kept.
    let d = f("drag_scale");
    assert_eq!(d.status, FactorStatus::Identified);
    assert!((0.6..1.4).contains(&d.value) && d.sigma.unwrap() < 0.08, "{d:?}");
    assert!(d.segments.contains(&"free_roll"), "{d:?}");
    for n in ["lift_scale", "ground_drag_scale", "pitch_trim_cm"] {
        assert_eq!(f(n).status, FactorStatus::PriorKept, "{n}");
        assert!(f(n).reason.is_some());
    }
    // The approach configuration is not calibrated (no usable airborne
    // segment), and the report says so per factor.
    assert_eq!(c.airborne_factors.len(), 4);
    for a in &c.airborne_factors {
        assert_eq!(a.status, FactorStatus::PriorKept, "{a:?}");
        assert!(
            a.reason.as_deref().unwrap().contains("no airborne segment"),
            "{a:?}"
        );
    }
    assert!(out.text.contains("calibration: applied"));
    assert!(out.text.contains("applied to the ground roll"));
    assert!(out.text.contains("reported, not applied to the ground roll"));
    // The calibrated section A of both take-off rolls (no wheel braking) is
    // rolling resistance: positive and below 0.04.
    let take_offs: Vec<_> = out
        .report
        .events
        .iter()
        .filter(|e| e.kind == EventKind::TakeOff)
        .collect();
    for e in &take_offs {
        let a = e.thirds[0].mu_braking_mean.expect("section A estimated");
        assert!((0.0..0.04).contains(&a), "section A mu_braking {a}");
    }
    // --no-calibrate: no calibration in the report, the a priori estimate.
    let off = estimate_file(
        &path,
        &mapping,
        &aircraft,
        "g650.toml",
        &EstimateOptions {
            calibrate: false,
            ..Default::default()
        },
    )
    .unwrap();
    assert!(off.report.calibration.is_none());
}
