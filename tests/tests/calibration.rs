//! Self-calibration against the truth simulator (issue 9's acceptance):
//! landings from the approach on the simulator, whose aerodynamics and
//! engines are its own (sim/src/truth/), not the estimator's model.
//!
//! The factors are per configuration: the ground roll uses the free roll's
//! drag (and idle thrust where separable), the shared accelerometer biases
//! and the file's ground lift; the approach's lift, drag, thrust and trim
//! are reported, not applied (`calibration_truth.rs` checks why against
//! the truth's own main-gear tyre mu).
//!
//! (a) With the shipped file, the approach's lift scale is identified and
//!     calibration moves the mean full-braking mu_braking by less than
//!     0.3 % (issue 9's goal).
//! (b) With a perturbed file (CL -15 %, CD +20 %, thrust -10 %, mass +5 %,
//!     uncalibrated change above 3 %) the free roll identifies the ground
//!     drag, and the calibrated mean is closer to the correct-file one
//!     (within three quarters of the uncalibrated change; measured 0.58)
//!     and within two reported sigmas of it.
//! (c) A small Monte Carlo, eight landings per surface, of files perturbed
//!     at once in all four (bounded normal, +-27 %), recorder noise on:
//!     the calibrated change against the calibrated correct file has an
//!     rms under 0.8 of the uncalibrated one (measured about 0.6; fails
//!     when calibration is not applied: then they are equal), at least
//!     20 of the 24 lie within two reported sigmas of it, and against the
//!     truth's main-gear tyre mu the coverage of the sigma of the mean
//!     (`estimator::uncertainty`) is within a binomial tolerance of 68 and
//!     95 %. The large run is the
//!     `calibration_mc` example, its figures in docs/estimator.md
//!     ("Self-calibration").
//!
//! Debug build: 25 landings from a 400 ft approach, about a second each.

use estimator::calibrate::{FactorKind, FactorStatus, SegmentKind};
use integration_tests::calibration::{
    approach_landing, describe, draw_perturbation_with, evaluate, Perturbation,
};

#[test]
fn correct_and_perturbed_aircraft_files_on_a_wet_approach_landing() {
    let (sc, opts, r) = approach_landing("wet", 3, true);
    let p = Perturbation {
        cl: 0.85,
        cd: 1.2,
        thrust: 0.9,
        mass: 1.05,
        spoiler: 1.0,
    };
    let o = evaluate(&sc, &opts, &r, p);
    eprintln!("{}", describe(&o.calibration));
    eprintln!(
        "truth {:.4}; correct file {:.4}, calibrated {:.4} ({:+.3} %); perturbed {:.4} ({:+.2} %), calibrated {:.4} +- {:.4} ({:+.2} %)",
        o.truth,
        o.nominal,
        o.nominal_calibrated,
        100.0 * (o.nominal_calibrated / o.nominal - 1.0),
        o.perturbed,
        100.0 * o.change_uncalibrated(),
        o.calibrated,
        o.calibrated_sigma,
        100.0 * o.change_calibrated()
    );
    // The approach and the free roll were found and used: the ground
    // drag from the free roll, the lift from the approach (reported only).
    let drag = o.calibration.factor(FactorKind::DragScale);
    assert_eq!(drag.status, FactorStatus::Identified, "{drag:?}");
    assert!(drag.segments.contains(&SegmentKind::FreeRoll), "{drag:?}");
    let lift = o
        .calibration
        .airborne_factors
        .iter()
        .find(|f| f.kind == FactorKind::LiftScale)
        .unwrap();
    assert_eq!(lift.status, FactorStatus::Identified, "{lift:?}");
    assert!(lift.sigma.unwrap() < 0.02, "{lift:?}");
    // (a)
    let shift = o.nominal_calibrated / o.nominal - 1.0;
    assert!(
        shift.abs() < 0.003,
        "correct file: calibration moved the braking mu by {:+.3} %",
        100.0 * shift
    );
    // (b) The perturbation matters (the check can fail) and calibration
    // removes most of it.
    let uncal = o.perturbed - o.nominal;
    assert!(uncal.abs() > 0.03 * o.nominal, "{}", o.change_uncalibrated());
    let cal = o.calibrated - o.nominal_calibrated;
    assert!(
        cal.abs() < 0.75 * uncal.abs(),
        "calibrated {cal:+.4} vs uncalibrated {uncal:+.4}"
    );
    assert!(
        cal.abs() < 2.0 * o.calibrated_sigma,
        "calibrated error {cal:.4} outside its sigma {:.4}",
        o.calibrated_sigma
    );
}

#[test]
fn small_monte_carlo_of_perturbed_files() {
    let (mut ss_uncal, mut ss_cal, mut within, mut n) = (0.0, 0.0, 0, 0);
    let mut truth_within = [0usize; 2];
    for (i, surface) in ["dry", "wet", "snow-ice"].iter().enumerate() {
        for k in 0..8 {
            let seed = 100 + 10 * i as u64 + k;
            let (sc, opts, r) = approach_landing(surface, seed, true);
            let p = draw_perturbation_with(seed, 0.27, true);
            let o = evaluate(&sc, &opts, &r, p);
            let cal = o.calibrated / o.nominal_calibrated - 1.0;
            eprintln!(
                "{surface} {seed}: uncalibrated {:+.2} %, calibrated vs calibrated correct file {:+.2} % (sigma {:.2} %)",
                100.0 * o.change_uncalibrated(),
                100.0 * cal,
                100.0 * o.calibrated_sigma / o.nominal
            );
            ss_uncal += o.change_uncalibrated().powi(2);
            ss_cal += cal.powi(2);
            n += 1;
            if (o.calibrated - o.nominal_calibrated).abs() < 2.0 * o.calibrated_sigma {
                within += 1;
            }
            // Against the truth's own main-gear tyre mu (issue 9's coverage).
            let err = (o.calibrated - o.truth_tyre).abs();
            truth_within[0] += usize::from(err <= o.calibrated_sigma);
            truth_within[1] += usize::from(err <= 2.0 * o.calibrated_sigma);
            // The sigma of the mean is formed from its parts: the noise part
            // averaged down below its per-frame value.
            let m = &o.calibrated_mean;
            assert!(m.sigma_noise < m.sigma_noise_per_frame, "{m:?}");
            assert!(
                (m.sigma - m.sigma_correlated.hypot(m.sigma_noise)).abs() < 1e-12,
                "{m:?}"
            );
        }
    }
    let (rms_uncal, rms_cal) = ((ss_uncal / n as f64).sqrt(), (ss_cal / n as f64).sqrt());
    eprintln!(
        "rms change: uncalibrated {:.2} %, calibrated {:.2} %; within 2 sigma {within} of {n}",
        100.0 * rms_uncal,
        100.0 * rms_cal
    );
    assert!(
        rms_cal < 0.8 * rms_uncal,
        "calibrated rms {:.2} % vs uncalibrated {:.2} %",
        100.0 * rms_cal,
        100.0 * rms_uncal
    );
    assert!(within >= 20, "{within} of {n} within two sigmas");
    // Binomial tolerance at this size: three binomial sigmas about the
    // goal (68 % within 1 sigma: 16.3 +- 6.9 of 24; 95 % within 2 sigma:
    // at least 19.6 of 24). At 24 landings this catches a sigma that is off
    // by a large factor (zero, half, three times), not the 25 % of the old
    // mean-of-per-frame-sigma rule:
    // the noise part is under a tenth of the sigma on these landings
    // (estimator/tests/uncertainty_mean.rs checks the rule where it is
    // not). The large run's figures are in docs/estimator.md.
    let nf = n as f64;
    let band = |p: f64| 3.0 * (nf * p * (1.0 - p)).sqrt();
    eprintln!(
        "against the truth's main-gear tyre mu: {} / {} of {n} within 1 / 2 sigma",
        truth_within[0], truth_within[1]
    );
    assert!(
        (truth_within[0] as f64 - 0.68 * nf).abs() <= band(0.68),
        "{} of {n} within one sigma of the truth",
        truth_within[0]
    );
    assert!(
        truth_within[1] as f64 >= 0.95 * nf - band(0.95),
        "{} of {n} within two sigmas of the truth",
        truth_within[1]
    );
}
