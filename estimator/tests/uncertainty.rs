//! Honest uncertainty (issue 9): the reported one-sigma of mu_longitudinal
//! and mu_braking covers the errors the aircraft file's uncertainty table
//! describes. A Monte Carlo perturbs the inputs of exactly constructed
//! frames (accelerometer noise and bias, attitude resolution and noise,
//! mass, lift, drag and thrust factors, all drawn with the file's sigmas)
//! and counts how often the true value lies within the reported 1 and 2
//! sigma: 68 % and 95 % for Gaussian errors.
mod common;

use common::*;
use runway_friction_estimator::{Estimate, Estimator, EstimatorConfig};

/// Coverage fractions (1 sigma, 2 sigma) for mu_longitudinal and mu_braking.
fn coverage(case: &Case, runs: usize, seed: u64) -> ([f64; 2], [f64; 2]) {
    let cfg = EstimatorConfig {
        runway: case.runway,
        ..EstimatorConfig::default()
    };
    let b = build(case, &cfg);
    let truth = run(&b, &cfg);
    assert!(truth.valid, "{:#b}", truth.status);
    let u = b.aircraft.uncertainty.clone();
    let mut rng = Normal(seed);
    let mut hits = [[0usize; 2]; 2];
    for _ in 0..runs {
        let p = Perturbation::draw(&b.aircraft, &mut rng);
        let mut est = Estimator::new(p.aircraft.clone(), cfg.clone()).unwrap();
        let mut e = Estimate::default();
        for s in &b.samples {
            let s = p.sample(s, &u, &mut rng);
            e = est.step(&s);
        }
        assert!(e.valid);
        let errs = [
            (
                (e.mu_longitudinal - truth.mu_longitudinal).abs(),
                e.mu_longitudinal_sigma,
            ),
            ((e.mu_braking - truth.mu_braking).abs(), e.mu_braking_sigma),
        ];
        for (i, (err, sigma)) in errs.iter().enumerate() {
            hits[i][0] += usize::from(*err <= *sigma);
            hits[i][1] += usize::from(*err <= 2.0 * *sigma);
        }
    }
    let f = |h: usize| h as f64 / runs as f64;
    ([f(hits[0][0]), f(hits[0][1])], [f(hits[1][0]), f(hits[1][1])])
}

#[test]
fn reported_sigmas_cover_68_and_95_percent() {
    // RUNWAY_MU_MC_RUNS overrides the size (the docs quote a large run).
    let runs = std::env::var("RUNWAY_MU_MC_RUNS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(2000);
    let cases = [
        ("braking roll", Case::default()),
        (
            "pitching, rolling, at speed",
            Case {
                euler0: [0.02, 0.03, 0.4],
                euler_rate: [0.01, -0.02, 0.005],
                tas_mps: 60.0,
                ..Case::default()
            },
        ),
    ];
    for (k, (name, case)) in cases.iter().enumerate() {
        let (lon, brk) = coverage(case, runs, 0x9e37_79b9_7f4a_7c15 + k as u64);
        eprintln!(
            "{name}: mu_longitudinal {:.1} % / {:.1} %, mu_braking {:.1} % / {:.1} % within 1 / 2 sigma",
            100.0 * lon[0],
            100.0 * lon[1],
            100.0 * brk[0],
            100.0 * brk[1]
        );
        for (label, c) in [("mu_longitudinal", lon), ("mu_braking", brk)] {
            assert!(
                (c[0] - 0.68).abs() < 0.05,
                "{name} {label}: {:.3} within 1 sigma",
                c[0]
            );
            assert!(
                (c[1] - 0.95).abs() < 0.03,
                "{name} {label}: {:.3} within 2 sigma",
                c[1]
            );
        }
    }
}

#[test]
fn each_source_counts() {
    // With every figure zero the sigma is zero; each figure alone gives a
    // positive sigma, and the accelerometer bias alone gives exactly the
    // first-order value m b / N along x (level attitude, no rotation).
    let case = Case::default();
    let cfg = EstimatorConfig::default();
    let b = build(&case, &cfg);
    let with = |set: &dyn Fn(&mut runway_friction_estimator::aircraft::Uncertainty)| {
        let mut ac = b.aircraft.clone();
        let u = &mut ac.uncertainty;
        u.specific_force_mps2 = 0.0;
        u.specific_force_bias_mps2 = 0.0;
        u.aero_force_fraction = 0.0;
        u.lift_fraction = None;
        u.drag_fraction = None;
        u.thrust_fraction = 0.0;
        u.mass_fraction = 0.0;
        u.attitude_rad = 0.0;
        u.attitude_noise_rad = None;
        set(u);
        let mut est = Estimator::new(ac, cfg.clone()).unwrap();
        let mut e = Estimate::default();
        for s in &b.samples {
            e = est.step(s);
        }
        assert!(e.valid);
        e
    };
    let none = with(&|_| {});
    assert_eq!((none.mu_longitudinal_sigma, none.mu_braking_sigma), (0.0, 0.0));
    type Set = fn(&mut runway_friction_estimator::aircraft::Uncertainty);
    let sources: [(&str, Set); 8] = [
        ("noise", |u| u.specific_force_mps2 = 0.01),
        ("bias", |u| u.specific_force_bias_mps2 = 0.02),
        ("lift", |u| u.lift_fraction = Some(0.05)),
        ("drag", |u| u.drag_fraction = Some(0.05)),
        ("thrust", |u| u.thrust_fraction = 0.05),
        ("mass", |u| u.mass_fraction = 0.01),
        ("attitude", |u| u.attitude_rad = 0.0025),
        ("attitude noise", |u| u.attitude_noise_rad = Some(0.001)),
    ];
    for (name, set) in sources {
        let e = with(&set);
        assert!(
            e.mu_longitudinal_sigma > 0.0 || name.starts_with("attitude") && e.mu_braking_sigma > 0.0,
            "{name}"
        );
        assert!(e.mu_braking_sigma > 0.0, "{name}");
    }
    let e = with(&|u| u.specific_force_bias_mps2 = 0.02);
    let m = case.mass_kg;
    let n = e.total_normal_load_n;
    let mu = e.mu_longitudinal;
    // x and z axes: (m b / N) and (mu m b / N); y does not enter mu.
    let want = (m * 0.02 / n) * (1.0 + mu * mu).sqrt();
    assert!(
        (e.mu_longitudinal_sigma - want).abs() < 1e-3 * want,
        "{} vs {want}",
        e.mu_longitudinal_sigma
    );
}

/// The attitude terms are the coefficients' own derivatives by the pitch:
/// the same frames with the pitch stepped move mu_longitudinal and
/// mu_braking by the attitude slot's sensitivity (within 0.5 %). A pitch
/// error moves every gear's normal load into its friction, the nose's
/// too, so mu_braking (over the mains' load alone) moves by more than
/// `1 + mu_b^2` per radian: by about `N / N_main` more. (The first form of
/// the term was `1 + mu_b^2`: 1.130 against 1.294 here, 14 % low.)
#[test]
fn attitude_terms_are_the_pitch_derivatives() {
    attitude_terms_match(&Case::default(), true);
    // Rolled 1.1 deg, 23 deg off the runway heading, pitching and rolling:
    // the pitch axis is not the body y axis and the heading moves too.
    attitude_terms_match(
        &Case {
            euler0: [0.02, 0.03, 0.4],
            euler_rate: [0.01, -0.02, 0.005],
            ..Case::default()
        },
        false,
    );
}

fn attitude_terms_match(case: &Case, nose_check: bool) {
    use runway_friction_estimator::sample::ATTITUDE_SLOT;
    let cfg = EstimatorConfig {
        runway: case.runway,
        ..EstimatorConfig::default()
    };
    let b = build(case, &cfg);
    let e0 = run(&b, &cfg);
    assert!(e0.valid);
    let step = 1e-4;
    let mut stepped = b.clone();
    for s in &mut stepped.samples {
        s.attitude.pitch_rad += step;
    }
    let e1 = run(&stepped, &cfg);
    assert!(e1.valid);
    let a = b.aircraft.uncertainty.attitude_rad;
    for (name, d, slot, mu) in [
        (
            "mu_longitudinal",
            (e1.mu_longitudinal - e0.mu_longitudinal) / step,
            e0.mu_longitudinal_parts.correlated[ATTITUDE_SLOT],
            e0.mu_longitudinal,
        ),
        (
            "mu_braking",
            (e1.mu_braking - e0.mu_braking) / step,
            e0.mu_braking_parts.correlated[ATTITUDE_SLOT],
            e0.mu_braking,
        ),
    ] {
        eprintln!(
            "{name}: d/dpitch {d:.4}, slot / attitude_rad {:.4}, 1 + mu^2 {:.4}",
            slot / a,
            1.0 + mu * mu
        );
        assert!(
            (slot / a / d - 1.0).abs() < 5e-3,
            "{name}: slot {:.4} vs {d:.4}",
            slot / a
        );
    }
    if !nose_check {
        return;
    }
    let nose_share = e0.gear[0].normal_load_n / e0.total_normal_load_n;
    assert!(nose_share > 0.05, "the case loads the nose: {nose_share:.3}");
    let d_b = e0.mu_braking_parts.correlated[ATTITUDE_SLOT] / a;
    assert!(
        d_b > (1.0 + e0.mu_braking.powi(2)) * (1.0 + 0.5 * nose_share),
        "{d_b:.4}"
    );
}
