//! Self-calibration against the truth simulator (issue 9's acceptance):
//! landings from the approach on the simulator, whose aerodynamics and
//! engines are its own (sim/src/truth/), not the estimator's model.
//!
//! (a) With the correct aircraft file, calibration changes the mean
//!     full-braking mu_braking by less than 0.3 %.
//! (b) With a perturbed file (CL -15 %, CD +20 %, thrust -10 %, mass +5 %)
//!     the calibrated mean is much closer to the correct-file estimate than
//!     the uncalibrated one (under 0.6 of its change), and within two
//!     reported sigmas of it.
//! (c) A small Monte Carlo of files perturbed at once in all four (bounded
//!     normal, +-27 %), recorder noise on: every calibrated mean within two
//!     reported sigmas of the correct-file one. The goal (worst
//!     case under 2 % with calibration) is NOT met: the large run is the
//!     `calibration_mc` example, its figures and the reasons in
//!     docs/estimator.md ("Self-calibration").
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
        assert_ne!(o.calibration.factor(k).status, FactorStatus::Refused, "{k:?}");
    }
    // (a)
    assert!(
        (o.nominal_calibrated / o.nominal - 1.0).abs() < 0.003,
        "correct file: calibration moved the braking mu by {:+.3} %",
        100.0 * (o.nominal_calibrated / o.nominal - 1.0)
    );
    // (b) The perturbation matters (the check can fail) and calibration removes most of it.
    assert!(
        o.change_uncalibrated().abs() > 0.03,
        "{}",
        o.change_uncalibrated()
    );
    assert!(
        o.change_calibrated().abs() < 0.6 * o.change_uncalibrated().abs(),
        "calibrated {:+.2} % vs uncalibrated {:+.2} %",
        100.0 * o.change_calibrated(),
        100.0 * o.change_uncalibrated()
    );
    assert!(
        (o.calibrated - o.nominal).abs() < 2.0 * o.calibrated_sigma,
        "calibrated error {:.4} outside its sigma {:.4}",
        o.calibrated - o.nominal,
        o.calibrated_sigma
    );
}

#[test]
fn small_monte_carlo_of_perturbed_files() {
    for (i, surface) in ["dry", "wet", "snow-ice"].iter().enumerate() {
        let seed = 100 + i as u64;
        let (sc, opts, r) = approach_landing(surface, seed, true);
        let p = draw_perturbation(seed, 0.27);
        let o = evaluate(&sc, &opts, &r, p);
        eprintln!(
            "{surface}: {p:?}: uncalibrated {:+.2} %, calibrated {:+.2} % (sigma {:.2} %)",
            100.0 * o.change_uncalibrated(),
            100.0 * o.change_calibrated(),
            100.0 * o.calibrated_sigma / o.nominal
        );
        assert!(
            (o.calibrated - o.nominal).abs() < 2.0 * o.calibrated_sigma,
            "{surface}: calibrated {:.4} vs correct-file {:.4}, sigma {:.4}",
            o.calibrated,
            o.nominal,
            o.calibrated_sigma
        );
    }
}
