//! Self-calibration against the truth simulator's own main-gear tyre mu
//! (issue 9): approach landings, the correct aircraft file, Appendix M
//! recorder with noise, quantisation and bias (no radio height: the
//! airborne frames' height comes from the pressure altitude), held slow
//! parameters reconstructed as offline; dry, wet and snow-ice.
//!
//! The approach's factors are fitted on the airborne rows and coupled to
//! the ground roll's with the configuration sigma
//! (`CalibrationConfig::configuration_sigma`). Checked per surface:
//! - the approach's lift and drag scales are identified and within the
//!   file's declared 5 % of 1: the file's approach aerodynamics are within
//!   2-3 % of the simulator's with the truth's own inputs
//!   (`aero_probe` example). The check discriminates: with the airborne
//!   frames evaluated at the on-ground height (what the estimator did
//!   before the height was derived) the lift scale is below 0.95 (full
//!   ground effect on the whole approach: 0.915, drag 1.16);
//! - the coupled ground-roll lift moved towards the approach's;
//! - against the truth, calibration moves the correct file's braking mu by
//!   at most 0.5 percentage point more error (the file's ground-roll error
//!   is not the approach's: on the 60 landings of the `calibration_truth`
//!   example dry and wet are 0.1-0.2 pp further from the truth calibrated,
//!   snow-ice 0.4 pp closer), and changes it by less than 0.8 %
//!   (issue 9 asks for 0.3 %: the worst over those 60 landings is 0.38 /
//!   0.55 / 0.99 %, 0.21 / 0.32 / 0.64 % without the accelerometer biases:
//!   docs/estimator.md, "What the change is made of"; the shipped file is
//!   not the truth's model);
//! - with a model that is the truth's (its aerodynamics and thrust line),
//!   calibration changes the braking mu by under 0.3 % with the recorder's
//!   noise and quantisation, under 0.1 % with an exact recorder
//!   (`calibration_leaves_a_correct_model_alone`).
//!
//! Debug build: three landings from a 400 ft approach.

use estimator::calibrate::{estimate_calibrated, CalibrationConfig, FactorKind, FactorStatus};
use estimator::{Aircraft, FdrSample};
use integration_tests::calibration::{
    approach_landing_with_truth, approach_landing_with_truth_and_errors, compare_with_truth,
    compare_with_truth_model, describe, offline_samples, RecorderErrors, TruthModel,
};

/// Issue 9's "calibration changes the estimate by less than 0.3 % with the
/// correct aircraft file", with a file that is correct: the truth's own
/// aerodynamic force and moment at each frame and its engine geometry (the
/// shipped file's thrust line is 2.0 deg, the truth's 2.5 deg, and the
/// shipped aerodynamics are a fit within 2-5 %), declared exact. Four
/// noisy landings per surface, one exact. With an exact recorder
/// calibration changes the braking mean by under 0.1 % (measured at most
/// 0.02 / 0.01 / 0.04 % over 20 landings, `calibration_truth -- 20
/// --truth-aero --truth-thrust-line --exact`); with the recorder's noise
/// and quantisation by under 0.3 % (at most 0.22 / 0.25 / 0.29 % over 20).
/// (With the recorder's 2 mg biases drawn as well the change is the
/// biases' correction, up to 1.7 %, and the worst error falls from 3.8 to
/// 2.1 % on snow-ice: that is what calibration is for.) A model that is
/// wrong fails the 0.1 %: the next test's thrust line, declared exact,
/// changes it by 1.24 %.
#[test]
fn calibration_leaves_a_correct_model_alone() {
    let model = TruthModel {
        aero: true,
        thrust_line: true,
        thrust_incidence_sigma_rad: None,
    };
    // The exact recorder draws nothing, so one landing per surface is all
    // of them.
    for (errors, limit, seeds) in [
        (RecorderErrors::None, 1e-3, 1),
        (RecorderErrors::NoiseAndQuantisation, 3e-3, 4),
    ] {
        for surface in ["dry", "wet", "snow-ice"] {
            for seed in 1..=seeds {
                let (sc, opts, r) = approach_landing_with_truth_and_errors(surface, seed, errors);
                let c = compare_with_truth_model(&sc, &opts, &r, &CalibrationConfig::default(), model);
                eprintln!(
                    "{errors:?} {surface} {seed}: uncalibrated {:+.2} %, calibrated {:+.2} %, change {:+.3} %",
                    100.0 * c.uncalibrated_error(),
                    100.0 * c.calibrated_error(),
                    100.0 * c.change()
                );
                assert!(
                    c.change().abs() < limit,
                    "{errors:?} {surface} {seed}: calibration changed a correct model by {:+.3} %\n   {}",
                    100.0 * c.change(),
                    describe(&c.calibration)
                );
            }
        }
    }
}

/// A thrust line 0.5 deg off (the shipped file's 2.0 deg against the
/// truth's 2.5 deg) with the truth's own aerodynamics, exact recorder,
/// snow-ice: the file declares its incidence to 0.5 deg
/// (`uncertainty.thrust_incidence_rad`), a nuisance of the calibration, and
/// calibration moves the braking mean towards the truth (measured +0.33 to
/// +0.08 %, a change of 0.25 %). Declared exact, the approach's moment rows
/// fit the thrust scale to the wrong thrust line (airborne thrust 1.037) and
/// the mean moves away from the truth (+0.33 to -0.91 %, a change of
/// 1.24 %), which is what the nuisance is for: with the built-in
/// aerodynamics the pitch trim takes most of it up, with external
/// aerodynamics (the FMU in a host's simulation) nothing else can.
#[test]
fn a_wrong_thrust_line_is_a_nuisance_of_the_calibration() {
    let (sc, opts, r) = approach_landing_with_truth_and_errors("snow-ice", 1, RecorderErrors::None);
    let run = |sigma: Option<f64>| {
        let model = TruthModel {
            aero: true,
            thrust_line: false,
            thrust_incidence_sigma_rad: sigma,
        };
        compare_with_truth_model(&sc, &opts, &r, &CalibrationConfig::default(), model)
    };
    let declared = run(None);
    let exact = run(Some(0.0));
    for (name, c) in [("declared 0.5 deg", &declared), ("declared exact", &exact)] {
        eprintln!(
            "thrust line {name}: uncalibrated {:+.2} %, calibrated {:+.2} %, change {:+.3} %\n   {}",
            100.0 * c.uncalibrated_error(),
            100.0 * c.calibrated_error(),
            100.0 * c.change(),
            c.calibration.notes.join("; ")
        );
    }
    assert!(
        declared.calibrated_error().abs() < declared.uncalibrated_error().abs(),
        "the nuisance: calibrated {:+.3} % vs uncalibrated {:+.3} %",
        100.0 * declared.calibrated_error(),
        100.0 * declared.uncalibrated_error()
    );
    assert!(
        declared.change().abs() < 3e-3,
        "{:+.3} %",
        100.0 * declared.change()
    );
    assert!(
        exact.calibrated_error().abs() > exact.uncalibrated_error().abs() + 5e-3,
        "without the nuisance the thrust line is fitted: calibrated {:+.3} % vs uncalibrated {:+.3} %",
        100.0 * exact.calibrated_error(),
        100.0 * exact.uncalibrated_error()
    );
}

#[test]
fn calibration_with_the_correct_file_does_not_move_the_braking_mu_away_from_the_truth() {
    for surface in ["dry", "wet", "snow-ice"] {
        let (sc, opts, r) = approach_landing_with_truth(surface, 1);
        let c = compare_with_truth(&sc, &opts, &r, &CalibrationConfig::default());
        eprintln!(
            "{surface}: truth {:.4}, uncalibrated {:+.2} %, calibrated {:+.2} %, change {:+.3} %\n   {}",
            c.truth,
            100.0 * c.uncalibrated_error(),
            100.0 * c.calibrated_error(),
            100.0 * c.change(),
            describe(&c.calibration)
        );
        assert!(
            c.calibrated_error().abs() <= c.uncalibrated_error().abs() + 5e-3,
            "{surface}: calibrated error {:+.2} % larger than uncalibrated {:+.2} % by more than 0.5 pp",
            100.0 * c.calibrated_error(),
            100.0 * c.uncalibrated_error()
        );
        assert!(
            c.change().abs() < 8e-3,
            "{surface}: calibration changed the correct file by {:+.3} %",
            100.0 * c.change()
        );
        let approach = |cal: &estimator::calibrate::Calibration, k: FactorKind| {
            cal.airborne_factors
                .iter()
                .find(|f| f.kind == k)
                .cloned()
                .expect("the approach's factor is reported")
        };
        for k in [FactorKind::LiftScale, FactorKind::DragScale] {
            let a = approach(&c.calibration, k);
            assert_eq!(a.status, FactorStatus::Identified, "{a:?}");
            assert!((0.95..1.05).contains(&a.value), "{surface}: {a:?}");
        }
        // The coupling carries the approach's lift (0.98) to the ground
        // roll's (file prior 1 +- 0.05, configuration sigma 0.05).
        let lift = c.calibration.set.lift_scale;
        let air_lift = approach(&c.calibration, FactorKind::LiftScale).value;
        assert!(
            lift < 1.0 && lift > air_lift,
            "ground {lift}, approach {air_lift}"
        );

        // The discrimination: the airborne frames at the on-ground height.
        let ac = Aircraft::default_bizjet();
        let cfg = runway_friction_sim::estimator_config(&ac, &sc, &opts).unwrap();
        let at_ground: Vec<FdrSample> = offline_samples(&r)
            .into_iter()
            .map(|mut s| {
                if s.on_ground == Some(false) {
                    s.height_above_runway_m = Some(ac.aero_height_on_ground_m());
                }
                s
            })
            .collect();
        let (wrong, _, _) =
            estimate_calibrated(&ac, &cfg, &at_ground, &CalibrationConfig::default()).unwrap();
        let w = approach(&wrong, FactorKind::LiftScale);
        assert!(
            w.value < 0.95,
            "{surface}: in ground effect the approach lift reads {w:?}"
        );
    }
}

/// The held slow parameters: with an exact Appendix M recorder the held
/// 1 Hz airspeed and ground speed lag the braking roll's deceleration and
/// bias the braking mu low. Both remedies remove that: the estimator's own
/// carry-forward of a repeated speed by the measured acceleration (real
/// time, `Estimator`'s `HeldSpeed`) and the offline interpolation
/// (`estimator::held`). The baseline is a hold neither can see: each
/// repeated speed nudged by a different 1e-9 m/s, so no two frames repeat
/// (dry -1.42 %, wet -1.22 % against the truth's tyre mu over the braking
/// interval). Checked: each remedy at least 0.5 pp closer to the truth than
/// that baseline (carried forward -0.21 / -0.06 %, reconstructed +0.04 /
/// +0.24 %), and the two within 0.4 pp of each other: the reconstruction
/// places each sample half a frame before the first frame that shows it
/// (where a recorder's sample falls on average), while the simulator's
/// samples fall on the frame instants, so offline the speed leads by half a
/// frame and the braking mu reads 0.25-0.3 pp higher than carried forward.
#[test]
fn the_hold_lag_is_removed_in_real_time_and_offline() {
    use integration_tests::calibration::{approach_landing_exact_with_truth, braking_mean};
    let ac = Aircraft::default_bizjet();
    for surface in ["dry", "wet"] {
        let (sc, opts, r) = approach_landing_exact_with_truth(surface, 1);
        let cfg = runway_friction_sim::estimator_config(&ac, &sc, &opts).unwrap();
        let held: Vec<FdrSample> = r.frames.iter().map(|f| f.sample).collect();
        let unseen: Vec<FdrSample> = held
            .iter()
            .enumerate()
            .map(|(i, s)| {
                let mut s = *s;
                s.true_airspeed_mps += 1e-9 * i as f64;
                s.ground_speed_mps += 1e-9 * i as f64;
                s
            })
            .collect();
        let truth = integration_tests::calibration::truth_main_tyre_mu(&r);
        let err = |s: &[FdrSample]| {
            let e = estimator::estimate_offline(ac.clone(), cfg.clone(), s).unwrap();
            braking_mean(&r, &e).0 / truth - 1.0
        };
        let (e_unseen, e_carried, e_rec) = (err(&unseen), err(&held), err(&offline_samples(&r)));
        eprintln!(
            "{surface}: hold unseen {:+.2} %, carried forward {:+.2} %, reconstructed {:+.2} %",
            100.0 * e_unseen,
            100.0 * e_carried,
            100.0 * e_rec
        );
        for (what, e) in [("carried forward", e_carried), ("reconstructed", e_rec)] {
            assert!(
                e.abs() < e_unseen.abs() - 5e-3,
                "{surface}: {what} {:+.2} % against the unseen hold's {:+.2} %",
                100.0 * e,
                100.0 * e_unseen
            );
        }
        assert!(
            (e_carried - e_rec).abs() < 4e-3,
            "{surface}: carried {:+.2} % vs reconstructed {:+.2} %",
            100.0 * e_carried,
            100.0 * e_rec
        );
    }
}

/// The ground speed's rows (`calibrate::kinematic`, opt-in) on snow-ice
/// landings, whose 25 s rolls give them the most: a ground run is found
/// and enters the x bias's information; where the bias is identified its
/// sigma is narrower than the prior; off by default; and over seeds 1-3
/// the calibrated braking mu is closer to the truth's tyre mu with them
/// (|error| summed 2.1 % against 3.6 % without: docs/estimator.md, "The
/// ground speed", has the 20-landing figures per surface).
#[test]
fn the_ground_speed_rows_inform_the_along_runway_bias_on_a_long_roll() {
    use estimator::calibrate::SegmentKind;
    let cal = CalibrationConfig {
        use_ground_speed: true,
        ..CalibrationConfig::default()
    };
    let (mut sum_with, mut sum_without) = (0.0, 0.0);
    for seed in 1..=3 {
        let (sc, opts, r) = approach_landing_with_truth("snow-ice", seed);
        let without = compare_with_truth(&sc, &opts, &r, &CalibrationConfig::default());
        let with = compare_with_truth(&sc, &opts, &r, &cal);
        eprintln!(
            "snow-ice {seed}: uncalibrated {:+.2} %, calibrated {:+.2} % without the ground speed, {:+.2} % with\n   {}",
            100.0 * with.uncalibrated_error(),
            100.0 * without.calibrated_error(),
            100.0 * with.calibrated_error(),
            describe(&with.calibration)
        );
        assert!(without
            .calibration
            .segments
            .iter()
            .all(|s| s.kind != SegmentKind::GroundRun));
        let run = with
            .calibration
            .segments
            .iter()
            .find(|s| s.kind == SegmentKind::GroundRun)
            .expect("a ground run");
        assert!(run.end_time_s - run.start_time_s > 20.0, "{run:?}");
        let bx = with.calibration.factor(FactorKind::AccelBiasX);
        assert!(bx.segments.contains(&SegmentKind::GroundRun), "{bx:?}");
        if bx.status == FactorStatus::Identified {
            assert!(bx.sigma.unwrap() < 0.8 * bx.prior_sigma, "{bx:?}");
        }
        sum_with += with.calibrated_error().abs();
        sum_without += without.calibrated_error().abs();
    }
    assert!(
        sum_with < sum_without,
        "with {sum_with:.4} without {sum_without:.4}"
    );
}
