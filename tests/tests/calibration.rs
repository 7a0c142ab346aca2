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
    approach_landing, describe, draw_perturbation_with, evaluate, truncated_normal_sd, Perturbation,
};

/// The perturbed files declare the standard deviation of the distribution
/// their factors are drawn from (a coverage count tests the sigma against
/// that distribution): 4000 draws' sample standard deviation per factor
/// against the declared one, within 5 % (the sampling error of a standard
/// deviation from 4000 draws is 1.1 %; declaring the untruncated sigma is
/// 14 % off), and the draws stay within the bound.
#[test]
fn perturbed_files_declare_the_spread_they_are_drawn_with() {
    assert!((truncated_normal_sd(2.0) - 0.8796).abs() < 1e-4);
    assert!((truncated_normal_sd(8.0) - 1.0).abs() < 1e-9);
    let bound = 0.27;
    let draws: Vec<Perturbation> = (0..4000)
        .map(|i| draw_perturbation_with(i, bound, true))
        .collect();
    let declared = draws[0].declared_sigma;
    for (name, f) in [
        ("cl", (|p: &Perturbation| p.cl) as fn(&Perturbation) -> f64),
        ("cd", |p| p.cd),
        ("thrust", |p| p.thrust),
        ("mass", |p| p.mass),
        ("spoiler", |p| p.spoiler),
    ] {
        let x: Vec<f64> = draws.iter().map(f).collect();
        let m = x.iter().sum::<f64>() / x.len() as f64;
        let sd = (x.iter().map(|v| (v - m).powi(2)).sum::<f64>() / (x.len() - 1) as f64).sqrt();
        eprintln!("{name}: mean {m:.4}, sd {sd:.4}, declared {declared:.4}");
        assert!(
            (sd / declared - 1.0).abs() < 0.05,
            "{name}: sd {sd:.4}, declared {declared:.4}"
        );
        assert!(x.iter().all(|v| (v - 1.0).abs() <= bound));
    }
}

#[test]
fn correct_and_perturbed_aircraft_files_on_a_wet_approach_landing() {
    let (sc, opts, r) = approach_landing("wet", 3, true);
    let p = Perturbation {
        cl: 0.85,
        cd: 1.2,
        thrust: 0.9,
        mass: 1.05,
        ..Perturbation::NONE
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

/// The calibrated sigma's mass term is the mass's effect through the
/// calibration: a file and recording whose mass is 5 % off move the
/// calibrated braking mean by what the mass slot predicts (its mean over
/// full braking, scaled from the declared mass sigma to 5 %), within a
/// quarter. At fixed factors (the estimator's own slot, which the
/// calibrated sigma carried before) the prediction is under half of it on
/// this landing (measured -0.00088, predicted -0.00091, at fixed factors
/// -0.00042), and fails the same tolerance: the scales fitted with the
/// wrong mass move the braking estimate as well.
#[test]
fn the_calibrated_mass_term_is_the_mass_effect_through_the_calibration() {
    use estimator::calibrate::{estimate_calibrated, CalibrationConfig};
    use estimator::sample::MASS_SLOT;
    use integration_tests::calibration::{braking_interval, offline_samples};
    let (sc, opts, r) = approach_landing("dry", 5, true);
    let ac = estimator::Aircraft::default_bizjet();
    let cfg = runway_friction_sim::estimator_config(&ac, &sc, &opts).unwrap();
    let p = draw_perturbation_with(5, 0.27, true);
    let (t0, t1) = braking_interval(&r);
    let braking = |e: &[estimator::Estimate]| -> Vec<estimator::Estimate> {
        e.iter()
            .filter(|e| e.valid && e.time_s >= t0 && e.time_s <= t1)
            .copied()
            .collect()
    };
    let mean = |e: &[estimator::Estimate], f: &dyn Fn(&estimator::Estimate) -> f64| {
        e.iter().map(f).sum::<f64>() / e.len() as f64
    };
    let cal = CalibrationConfig::default();
    let run = |mass: f64| {
        let mut pac = p.aircraft(&ac);
        pac.mass.mass_kg *= mass;
        let s: Vec<_> = p
            .samples(&offline_samples(&r))
            .into_iter()
            .map(|x| estimator::FdrSample {
                mass_kg: x.mass_kg * mass,
                ..x
            })
            .collect();
        let (_, prior, est) = estimate_calibrated(&pac, &cfg, &s, &cal).unwrap();
        (braking(&prior), braking(&est), pac.uncertainty.mass_fraction)
    };
    let (prior, est, sigma_m) = run(1.0);
    let (_, est_off, _) = run(1.05);
    let actual = mean(&est_off, &|e| e.mu_braking) - mean(&est, &|e| e.mu_braking);
    let per = 0.05 / sigma_m;
    let predicted = mean(&est, &|e| e.mu_braking_parts.correlated[MASS_SLOT]) * per;
    let fixed = mean(&prior, &|e| e.mu_braking_parts.correlated[MASS_SLOT]) * per;
    eprintln!("mass +5 %: calibrated mean moves {actual:+.5}; mass term predicts {predicted:+.5}; at fixed factors {fixed:+.5}");
    assert!(
        actual.abs() > 2e-4,
        "the mass error reaches the calibrated mean: {actual:+.5}"
    );
    assert!(
        (actual - predicted).abs() < 0.25 * actual.abs(),
        "actual {actual:+.5}, predicted {predicted:+.5}"
    );
    assert!(
        (actual - fixed).abs() > 0.25 * actual.abs(),
        "the landing does not tell the two apart: actual {actual:+.5}, at fixed factors {fixed:+.5}"
    );
}
