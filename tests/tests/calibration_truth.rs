//! Self-calibration against the truth simulator's own main-gear tyre mu
//! (issue 9): approach landings, the correct aircraft file, Appendix M
//! recorder with noise, quantisation and bias; dry, wet and snow-ice.
//!
//! The factors are per configuration: the ground roll uses what the free
//! roll and standing segments identify, and the approach's lift, drag,
//! thrust and trim are reported, not applied (on these landings the
//! approach says the file's lift is 8.5 % high and its drag 16 % low, and
//! applying that to the ground roll moved the braking mu away from the
//! truth: -2 % to -4 %).
//!
//! Checked per surface:
//! - the calibrated main-gear braking mu's error against the truth's
//!   main-gear tyre mu is not larger than the uncalibrated one (margin
//!   0.1 percentage point);
//! - calibration changes the correct file's estimate by less than 0.3 %
//!   (issue 9's goal; the `calibration_truth` example measures it on 60
//!   landings: docs/estimator.md, "Self-calibration");
//! - the approach was used: its lift scale is identified (the file's
//!   approach lift is high) and reported, not applied;
//! - the check discriminates: with the approach's scales applied to the
//!   ground roll (`airborne_to_ground`, the old single-configuration
//!   calibration) the calibrated error is larger than the uncalibrated one
//!   by more than 1 percentage point.
//!
//! Debug build: three landings from a 400 ft approach.

use estimator::calibrate::{CalibrationConfig, FactorKind, FactorStatus};
use integration_tests::calibration::{approach_landing_with_truth, compare_with_truth, describe};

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
            c.calibrated_error().abs() <= c.uncalibrated_error().abs() + 1e-3,
            "{surface}: calibrated error {:+.2} % larger than uncalibrated {:+.2} %",
            100.0 * c.calibrated_error(),
            100.0 * c.uncalibrated_error()
        );
        assert!(
            c.change().abs() < 3e-3,
            "{surface}: calibration changed the correct file by {:+.3} %",
            100.0 * c.change()
        );
        let air = c
            .calibration
            .airborne_factors
            .iter()
            .find(|f| f.kind == FactorKind::LiftScale)
            .expect("the approach's lift scale is reported");
        assert_eq!(air.status, FactorStatus::Identified, "{air:?}");
        assert!((0.85..0.97).contains(&air.value), "{air:?}");
        assert_eq!(
            c.calibration.set.lift_scale, 1.0,
            "not applied to the ground roll"
        );
        let transfer = CalibrationConfig {
            airborne_to_ground: true,
            ..CalibrationConfig::default()
        };
        let t = compare_with_truth(&sc, &opts, &r, &transfer);
        eprintln!(
            "{surface}: approach scales applied to the ground roll: calibrated {:+.2} %",
            100.0 * t.calibrated_error()
        );
        assert!(
            t.calibrated_error().abs() > c.uncalibrated_error().abs() + 0.01,
            "{surface}: the single-configuration calibration no longer moves the estimate away ({:+.2} %): revisit the per-configuration argument",
            100.0 * t.calibrated_error()
        );
    }
}
