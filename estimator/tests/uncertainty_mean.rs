//! The sigma of a phase's mean (issue 9, "Honest uncertainty";
//! `runway_friction_estimator::uncertainty`): over a phase the bias-like
//! sources (model factors, mass, accelerometer bias, attitude resolution)
//! are the same in every frame and the recorder noise is not. A Monte Carlo
//! over exactly constructed steady braking-roll phases of 40 frames (5 s at
//! 8 Hz) draws the bias-like errors once per run and the noise per frame,
//! with the aircraft file's sigmas, and counts how often the noiseless
//! phase mean lies within the reported 1 and 2 sigma of the estimated one.
//! Two recorders: the file's default noise (the correlated part
//! dominates), and an accelerometer ten times as noisy (the noise part
//! dominates). With 600 runs the binomial one-sigma of a 68 % share is
//! 1.9 % and of a 95 % share 0.9 %: the test allows three of them.
//! It also checks that the two rules this replaces fail on the noisy
//! recorder: the mean of the per-frame sigmas, and the noise not averaged
//! down.
mod common;

use common::*;
use runway_friction_estimator::uncertainty::{mean_sigma, MeanSigma, Mu};
use runway_friction_estimator::{Aircraft, Estimate, Estimator, EstimatorConfig, FdrSample};

const PHASE: usize = 40;

/// The steady frame held for the window plus the phase (the first half
/// window and the last are warming up and the tail).
fn phase_samples(b: &Built, cfg: &EstimatorConfig) -> Vec<FdrSample> {
    let s0 = b.samples[b.centre];
    let n = PHASE + cfg.window_samples().unwrap() - 1;
    (0..n)
        .map(|k| {
            let mut s = s0;
            s.time_s = 100.0 + k as f64 * cfg.sample_interval_s;
            s
        })
        .collect()
}

fn run_phase(ac: Aircraft, cfg: &EstimatorConfig, samples: &[FdrSample]) -> Vec<Estimate> {
    let mut est = Estimator::new(ac, cfg.clone()).unwrap();
    samples.iter().map(|s| est.step(s)).filter(|e| e.valid).collect()
}

/// Hits within 1 and 2 sigma for three rules: the derived one, the mean of
/// the per-frame sigmas, and the noise not averaged down.
fn coverage(noise_scale: f64, runs: usize, seed: u64) -> [[f64; 2]; 3] {
    let cfg = EstimatorConfig::default();
    let mut b = build(&Case::default(), &cfg);
    b.aircraft.uncertainty.specific_force_mps2 *= noise_scale;
    let samples = phase_samples(&b, &cfg);
    let truth = run_phase(b.aircraft.clone(), &cfg, &samples);
    assert_eq!(truth.len(), PHASE);
    let truth = mean_sigma(&truth, Mu::Braking).unwrap().mean;
    let u = b.aircraft.uncertainty.clone();
    let mut rng = Normal(seed);
    let mut hits = [[0usize; 2]; 3];
    let mut shown = false;
    for _ in 0..runs {
        let p = Perturbation::draw(&b.aircraft, &mut rng);
        let noisy: Vec<FdrSample> = samples.iter().map(|s| p.sample(s, &u, &mut rng)).collect();
        let ac = p.aircraft;
        let est = run_phase(ac, &cfg, &noisy);
        assert_eq!(est.len(), PHASE);
        let m: MeanSigma = mean_sigma(&est, Mu::Braking).unwrap();
        if !shown {
            eprintln!("noise x{noise_scale}: {m:?}");
            shown = true;
        }
        let err = (m.mean - truth).abs();
        let sigmas = [
            m.sigma,
            m.mean_frame_sigma,
            m.sigma_correlated.hypot(m.sigma_noise_per_frame),
        ];
        for (h, s) in hits.iter_mut().zip(sigmas) {
            h[0] += usize::from(err <= s);
            h[1] += usize::from(err <= 2.0 * s);
        }
    }
    hits.map(|h| h.map(|k| k as f64 / runs as f64))
}

#[test]
fn sigma_of_a_phase_mean_covers_68_and_95_percent() {
    let runs = 600;
    let tol = |p: f64| 3.0 * (p * (1.0 - p) / runs as f64).sqrt();
    for (k, scale) in [1.0, 10.0].into_iter().enumerate() {
        let c = coverage(scale, runs, 0x51f1_5eed + k as u64);
        eprintln!(
            "accelerometer noise x{scale}: within 1 / 2 sigma: derived {:.1} / {:.1} %, mean per-frame sigma {:.1} / {:.1} %, noise not averaged {:.1} / {:.1} %",
            100.0 * c[0][0],
            100.0 * c[0][1],
            100.0 * c[1][0],
            100.0 * c[1][1],
            100.0 * c[2][0],
            100.0 * c[2][1]
        );
        assert!(
            (c[0][0] - 0.68).abs() < tol(0.68),
            "x{scale}: {:.3} within 1 sigma",
            c[0][0]
        );
        assert!(
            (c[0][1] - 0.95).abs() < tol(0.95),
            "x{scale}: {:.3} within 2 sigma",
            c[0][1]
        );
        if scale > 1.0 {
            // The replaced rules over-cover where the noise dominates.
            for (rule, r) in [("mean per-frame sigma", c[1]), ("noise not averaged", c[2])] {
                assert!(r[0] > 0.68 + tol(0.68), "{rule}: {:.3} within 1 sigma", r[0]);
                assert!(r[1] > 0.95 + tol(0.95), "{rule}: {:.3} within 2 sigma", r[1]);
            }
        }
    }
}
