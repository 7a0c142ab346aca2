//! Self-calibration against the truth simulator (issue 9's acceptance):
//! landings from the approach on the simulator, whose aerodynamics and
//! engines are its own (sim/src/truth/), not the estimator's model.
//!
//! The shipped aircraft file is not the simulator's truth: with the
//! elevator recorded, the approach says its lift is about 8.5 % high, so
//! calibration moves even the "correct"-file estimate (by -2.7 % on this
//! landing). The reference for a perturbed file is therefore the calibrated
//! correct-file estimate: what the data say, whatever the file.
//!
//! (a) With the shipped file, calibration identifies the lift scale and
//!     moves the mean full-braking mu_braking by less than 4 %.
//! (b) With a perturbed file (CL -15 %, CD +20 %, thrust -10 %, mass +5 %,
//!     uncalibrated change above 3 %) the calibrated mean is within a fifth
//!     of that change, and within two reported sigmas, of the calibrated
//!     correct-file one.
//! (c) A small Monte Carlo of files perturbed at once in all four (bounded
//!     normal, +-27 %), recorder noise on: every calibrated mean within two
//!     reported sigmas of the calibrated correct-file one, and their summed
//!     change under 0.7 of the uncalibrated one. The large run is
//!     the `calibration_mc` example, its figures in docs/estimator.md
//!     ("Self-calibration").
//!
//! Debug build: four landings from a 400 ft approach, about a minute each.

use estimator::calibrate::{FactorKind, FactorStatus};
use integration_tests::calibration::{approach_landing, describe, draw_perturbation, evaluate, Perturbation};

#[test]
fn correct_and_perturbed_aircraft_files_on_a_wet_approach_landing() {
    let (sc, opts, r) = approach_landing("wet", 3, true);
    let p = Perturbation {
        cl: 0.85,
        cd: 1.2,
        thrust: 0.9,
        mass: 1.05,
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
    // The approach and the free roll were found and used.
    for k in [FactorKind::LiftScale, FactorKind::DragScale] {
        assert_eq!(o.calibration.factor(k).status, FactorStatus::Identified, "{k:?}");
    }
    // (a)
    let shift = o.nominal_calibrated / o.nominal - 1.0;
    assert!(
        shift.abs() < 0.04,
        "correct file: calibration moved the braking mu by {:+.3} %",
        100.0 * shift
    );
    let lift = o.calibration.factor(FactorKind::LiftScale);
    assert!(lift.sigma.unwrap() < 0.02, "{lift:?}");
    // (b) The perturbation matters (the check can fail) and calibration
    // removes most of it.
    let uncal = o.perturbed - o.nominal;
    assert!(uncal.abs() > 0.03 * o.nominal, "{}", o.change_uncalibrated());
    let cal = o.calibrated - o.nominal_calibrated;
    assert!(
        cal.abs() < 0.2 * uncal.abs(),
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
    let (mut sum_uncal, mut sum_cal) = (0.0, 0.0);
    for (i, surface) in ["dry", "wet", "snow-ice"].iter().enumerate() {
        let seed = 100 + i as u64;
        let (sc, opts, r) = approach_landing(surface, seed, true);
        let p = draw_perturbation(seed, 0.27);
        let o = evaluate(&sc, &opts, &r, p);
        let cal = o.calibrated / o.nominal_calibrated - 1.0;
        eprintln!(
            "{surface}: {p:?}: uncalibrated {:+.2} %, calibrated vs calibrated correct file {:+.2} % (sigma {:.2} %)",
            100.0 * o.change_uncalibrated(),
            100.0 * cal,
            100.0 * o.calibrated_sigma / o.nominal
        );
        sum_uncal += o.change_uncalibrated().abs();
        sum_cal += cal.abs();
        assert!(
            (o.calibrated - o.nominal_calibrated).abs() < 2.0 * o.calibrated_sigma,
            "{surface}: calibrated {:.4} vs calibrated correct-file {:.4}, sigma {:.4}",
            o.calibrated,
            o.nominal_calibrated,
            o.calibrated_sigma
        );
    }
    // Together the three calibrated files are markedly closer (fails when
    // calibration is not applied: then the two sums are equal).
    assert!(
        sum_cal < 0.7 * sum_uncal,
        "calibrated {:.2} % vs uncalibrated {:.2} % summed over the surfaces",
        100.0 * sum_cal,
        100.0 * sum_uncal
    );
}
