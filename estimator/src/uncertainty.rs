//! The sigma of a phase's mean (a runway third, the full-braking phase)
//! from the per-frame [`SigmaParts`] (docs/estimator.md, "Sigma of a
//! phase's mean").
//!
//! The per-frame sigma mixes sources that are the same in every frame of a
//! landing (model factors, mass, biases, attitude resolution, the
//! calibrated factors' posterior) with recorder noise that is independent
//! from frame to frame before the filter window correlates it. The mean of
//! `N` frames keeps the first in full and averages the second down:
//!
//! `sigma_mean^2 = |mean_f s_f|^2 + mean_f(noise_f^2) min(1, tau / N)
//!                 + mean_f(rate_noise_f)^2 min(1, (K / N)^2)`
//!
//! with `s_f` the frame's correlated sensitivity vector (slots
//! [`crate::sample::CORRELATED_SOURCES`]; after calibration its slots
//! 8.. hold `J_f` along the eigenvectors of the factors' posterior
//! covariance `C`, so `|mean_f s_f|^2` over those slots is
//! `mean(J) C mean(J)^T`), `tau = 1 / g^2` the correlation length in frames
//! of white noise through the smoothing window (`g` its noise gain; 1 when
//! the measurements are not smoothed), hence `N_eff = N / tau = N g^2`, and
//! `K` the end effect of a derivative window
//! ([`crate::filter::SavitzkyGolay::derivative_mean_edge_frames`]); both
//! are carried by each frame ([`SigmaParts::noise_frames`],
//! [`SigmaParts::rate_edge_frames`]). The rule assumes the
//! recorder's noise white before the window (the simulator's is; a real
//! recorder's quantisation of a slowly varying parameter is not noise but a
//! bias, and is counted as one: the attitude resolution).

use crate::sample::{Estimate, SigmaParts, ATTITUDE_SLOT, N_CORRELATED};
use serde::Serialize;

/// Which coefficient.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mu {
    Longitudinal,
    Braking,
}

/// The mean of a coefficient over a set of frames and its sigma.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct MeanSigma {
    pub frames: usize,
    pub mean: f64,
    /// The sigma of the mean, `sqrt(correlated^2 + noise^2)`.
    pub sigma: f64,
    /// The part that does not average down, `|mean_f s_f|`.
    pub sigma_correlated: f64,
    /// The noise part after averaging.
    pub sigma_noise: f64,
    /// Effective number of independent frames of the smoothed noise,
    /// `N_eff = N / tau` (at least 1).
    pub effective_frames: f64,
    /// The mean of the per-frame sigmas (the rule this replaces: it takes
    /// every source as fully correlated), for comparison.
    pub mean_frame_sigma: f64,
    /// The noise part not averaged down, `sqrt(mean(noise^2) +
    /// mean(rate_noise)^2)`, for comparison.
    pub sigma_noise_per_frame: f64,
}

fn parts(e: &Estimate, which: Mu) -> (f64, &SigmaParts, f64) {
    match which {
        Mu::Longitudinal => (
            e.mu_longitudinal,
            &e.mu_longitudinal_parts,
            e.mu_longitudinal_sigma,
        ),
        Mu::Braking => (e.mu_braking, &e.mu_braking_parts, e.mu_braking_sigma),
    }
}

/// The mean of `which` over the valid frames of `estimates` and the sigma
/// of that mean (module docs; the correlation lengths are the frames' own,
/// averaged). `None` when no frame is valid.
pub fn mean_sigma<'a>(estimates: impl IntoIterator<Item = &'a Estimate>, which: Mu) -> Option<MeanSigma> {
    let mut n = 0usize;
    let (mut sum, mut sum_sigma, mut noise2, mut rate) = (0.0, 0.0, 0.0, 0.0);
    let (mut tau, mut edge) = (0.0, 0.0);
    let mut corr = [0.0; N_CORRELATED];
    let (mut pitch, mut pitch2, mut step, mut dither) = (0.0, 0.0, 0.0, 0.0);
    for e in estimates.into_iter().filter(|e| e.valid) {
        let (mu, p, sigma) = parts(e, which);
        pitch += p.attitude_pitch_rad;
        pitch2 += p.attitude_pitch_rad * p.attitude_pitch_rad;
        step += p.attitude_step_rad;
        dither += p.attitude_dither_rad;
        n += 1;
        sum += mu;
        sum_sigma += sigma;
        noise2 += p.noise * p.noise;
        rate += p.rate_noise;
        tau += p.noise_frames;
        edge += p.rate_edge_frames;
        corr.iter_mut().zip(&p.correlated).for_each(|(c, s)| *c += s);
    }
    if n == 0 {
        return None;
    }
    let nf = n as f64;
    // The attitude resolution averages as the pitch moves through its
    // steps and as its declared noise dithers them.
    let spread2 = (pitch2 / nf - (pitch / nf).powi(2)).max(0.0);
    let (step, dither) = (step / nf, dither / nf);
    let signal = signal_spread(spread2, step, dither);
    corr[ATTITUDE_SLOT] *= quantisation_mean_factor(signal, step, dither);
    let corr2: f64 = corr.iter().map(|c| (c / nf).powi(2)).sum();
    let tau = (tau / nf).max(1.0);
    let noise_var = noise2 / nf * (tau / nf).min(1.0);
    let rate_var = (rate / nf).powi(2) * (edge / nf / nf).min(1.0).powi(2);
    let sigma_noise = (noise_var + rate_var).sqrt();
    let sigma_correlated = corr2.sqrt();
    Some(MeanSigma {
        frames: n,
        mean: sum / nf,
        sigma: (corr2 + noise_var + rate_var).sqrt(),
        sigma_correlated,
        sigma_noise,
        effective_frames: (nf / tau).max(1.0),
        mean_frame_sigma: sum_sigma / nf,
        sigma_noise_per_frame: (noise2 / nf + (rate / nf).powi(2)).sqrt(),
    })
}

/// The spread of the signal itself (its standard deviation over the
/// phase) from the quantised values' variance `var`: Sheppard's correction
/// takes the quantisation's own `step^2 / 12` out. With noise before the
/// quantiser the values also flip between neighbouring steps near a step
/// boundary, and those flips alone give a variance of up to `step^2 / 4`
/// (equal odds of the two steps) even for a constant signal; only what is
/// above that (and above Sheppard's term plus the noise's variance) is
/// taken as the signal's movement. The test of
/// [`quantisation_mean_factor`] measures the rule.
pub fn signal_spread(var: f64, step: f64, noise: f64) -> f64 {
    let own = if noise > 0.0 {
        (step * step / 12.0 + noise * noise).max(step * step / 4.0)
    } else {
        step * step / 12.0
    };
    (var - own).max(0.0).sqrt()
}

/// Terms of the Fourier series of the quantisation error in
/// [`quantisation_mean_factor`] (the tail beyond is below 2 % of the sum).
const QUANTISATION_TERMS: usize = 50;

/// The sigma of the mean quantisation error of a signal over a phase, as a
/// fraction of one frame's (`step / sqrt 12`), for a signal whose values
/// over the phase spread with standard deviation `spread` (same unit as
/// `step`), with white Gaussian noise of sigma `noise` added before the
/// quantiser, and an unknown offset against the quantiser's steps
/// (uniform).
///
/// The error `q(x) - x` is a sawtooth of period `step`,
/// `sum_k (step / (pi k)) (-1)^k sin(2 pi k x / step)`; over the phase each
/// harmonic averages by the characteristic function of the spread at
/// `2 pi k / step`, and over the offset its mean square is half its
/// amplitude's square, so the variance of the mean is
/// `step^2 / (2 pi^2) sum_k c_k^2 / k^2` against `step^2 / 12` (all
/// `c_k = 1`) for one frame. `c_k` is taken as the larger of a Gaussian's,
/// `exp(-2 pi^2 k^2 s^2 / step^2)`, and a uniform sweep's of the same
/// spread, `|sinc(pi k sqrt(12) s / step)|`, whose tail decays slowly: the
/// phase's distribution is neither. The noise is independent of the
/// signal, so its characteristic function multiplies:
/// `exp(-2 pi^2 k^2 noise^2 / step^2)` (the dither of Widrow's
/// quantisation theorem). 1 for a constant signal (a bias) without noise,
/// near 0 once the signal sweeps through a few steps. A step of 0 (nothing
/// quantised) gives 1.
pub fn quantisation_mean_factor(spread: f64, step: f64, noise: f64) -> f64 {
    let finite = |v: f64| v.is_finite() && v > 0.0;
    if !(step > 0.0 && (finite(spread) || finite(noise))) {
        return 1.0;
    }
    let gauss = |r: f64, k: f64| {
        if finite(r) {
            (-2.0 * std::f64::consts::PI.powi(2) * k * k * r * r).exp()
        } else {
            1.0
        }
    };
    let (r, rn) = (spread / step, noise / step);
    let (mut num, mut den) = (0.0, 0.0);
    for k in 1..=QUANTISATION_TERMS {
        let k = k as f64;
        let w = 1.0 / (k * k);
        let sweep = if finite(r) {
            let x = std::f64::consts::PI * k * 12f64.sqrt() * r;
            (x.sin() / x).abs()
        } else {
            1.0
        };
        let c = gauss(r, k).max(sweep) * gauss(rn, k);
        num += w * c * c;
        den += w;
    }
    (num / den).sqrt()
}

#[cfg(test)]
mod tests {

    /// Unit normal draws from a seeded LCG (Box-Muller): the tests' noise.
    fn gaussian_stream(seed: u64) -> impl FnMut() -> f64 {
        let mut state = seed;
        move || {
            let mut u = || {
                state = state
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                ((state >> 11) as f64 + 0.5) / (1u64 << 53) as f64
            };
            let (u1, u2) = (u(), u());
            (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
        }
    }

    /// The factor against the quantisation it models: signals over a phase
    /// (constant, drifting, sweeping, noisy, narrow across a step
    /// boundary), some with Gaussian noise added before the quantiser (the
    /// file's declared `attitude_noise_rad`), each quantised at 1000
    /// offsets against the steps; the rms over offsets of the phase's mean
    /// error, against the factor times one frame's `step / sqrt 12`, with
    /// the spread taken as `mean_sigma` takes it ([`signal_spread`]). It must not understate (at least 0.75 of the
    /// observed), must fall once the signal sweeps through steps, and with
    /// declared noise on a nearly constant signal (the ground roll's pitch)
    /// must not overstate by more than a quarter: without the dither the
    /// factor there was 1, against 0.67 observed at a tenth of a step.
    #[test]
    fn quantisation_mean_factor_covers_the_averaged_quantisation_error() {
        let step = 0.5f64;
        let n = 60;
        let shapes: Vec<(&str, Vec<f64>, f64)> = vec![
            ("constant", vec![0.0; n], 0.0),
            (
                "drift of a quarter step",
                (0..n).map(|i| 0.125 * i as f64 / n as f64).collect(),
                0.0,
            ),
            (
                "sweep of one step",
                (0..n).map(|i| step * i as f64 / n as f64).collect(),
                0.0,
            ),
            (
                "sweep of two steps",
                (0..n).map(|i| 2.0 * step * i as f64 / n as f64).collect(),
                0.0,
            ),
            (
                "sweep of three and a half",
                (0..n).map(|i| 3.5 * step * i as f64 / n as f64).collect(),
                0.0,
            ),
            (
                "sinusoid of one step",
                (0..n).map(|i| 0.5 * step * (0.3 * i as f64).sin()).collect(),
                0.0,
            ),
            (
                "noise of 0.3 step",
                (0..n)
                    .map(|i| {
                        0.3 * step
                            * ((i as f64 * 12.9898).sin() * 43758.5453)
                                .fract()
                                .abs()
                                .mul_add(2.0, -1.0)
                            * 1.7
                    })
                    .collect(),
                0.0,
            ),
            // Long phases, so that the noise's own average (the noise
            // term's, which mean_sigma averages down separately) is small
            // against the dithered bias the factor models.
            (
                "constant, declared noise of 0.1 step",
                vec![0.0; 40 * n],
                0.1 * step,
            ),
            (
                "constant, declared noise of 0.2 step",
                vec![0.0; 40 * n],
                0.2 * step,
            ),
            (
                "drift of a quarter step, declared noise of 0.1 step",
                (0..40 * n).map(|i| 0.125 * i as f64 / (40 * n) as f64).collect(),
                0.1 * step,
            ),
            (
                "sweep of two steps, declared noise of 0.1 step",
                (0..40 * n)
                    .map(|i| 2.0 * step * i as f64 / (40 * n) as f64)
                    .collect(),
                0.1 * step,
            ),
        ];
        let mut gauss = gaussian_stream(0x2545_f491_4f6c_dd1d);
        for (name, x, noise) in shapes {
            let (mut ss, mut factor) = (0.0, 0.0);
            let offsets = 1000;
            for o in 0..offsets {
                let off = step * (o as f64 + 0.5) / offsets as f64;
                let q: Vec<f64> = x
                    .iter()
                    .map(|v| ((v + off + noise * gauss()) / step).round() * step)
                    .collect();
                let len = x.len() as f64;
                let mean_err = q.iter().zip(&x).map(|(q, v)| q - (v + off)).sum::<f64>() / len;
                ss += mean_err * mean_err;
                let m = q.iter().sum::<f64>() / len;
                let var = q.iter().map(|v| (v - m).powi(2)).sum::<f64>() / len;
                factor += quantisation_mean_factor(signal_spread(var, step, noise), step, noise);
            }
            let observed = (ss / offsets as f64).sqrt() / (step / 12f64.sqrt());
            let modelled = factor / offsets as f64;
            eprintln!("{name}: observed {observed:.3}, modelled {modelled:.3} (of one frame's)");
            assert!(
                modelled >= 0.75 * observed,
                "{name}: modelled {modelled:.3} < observed {observed:.3}"
            );
            if name.starts_with("sweep of t") {
                assert!(modelled < 0.3, "{name}: {modelled:.3}");
            }
            if name.starts_with("constant, declared") {
                assert!(
                    modelled <= 1.25 * observed,
                    "{name}: {modelled:.3} vs {observed:.3}"
                );
            }
        }
        assert_eq!(quantisation_mean_factor(0.0, step, 0.0), 1.0);
        assert_eq!(quantisation_mean_factor(0.3, 0.0, 0.1), 1.0);
        // Noise alone dithers.
        assert!(quantisation_mean_factor(0.0, step, 0.1 * step) < 0.7);
    }

    use super::*;

    fn frame(mu: f64, corr: f64, noise: f64, rate: f64) -> Estimate {
        let mut p = SigmaParts::default();
        p.correlated[3] = corr;
        p.noise = noise;
        p.rate_noise = rate;
        p.noise_frames = 231.0 / 59.0;
        p.rate_edge_frames = 3.0;
        Estimate {
            valid: true,
            mu_braking: mu,
            mu_braking_parts: p,
            mu_braking_sigma: p.total(),
            ..Estimate::default()
        }
    }

    #[test]
    fn correlated_part_stays_noise_part_averages_down() {
        // 9 frames at 8 Hz, quadratic: g^2 = 59/231, tau = 3.92 frames.
        let tau = 231.0 / 59.0;
        let one = mean_sigma(&[frame(0.3, 0.01, 0.0, 0.0)], Mu::Braking).unwrap();
        assert!((one.sigma - 0.01).abs() < 1e-15);
        let many: Vec<Estimate> = (0..400).map(|_| frame(0.3, 0.01, 0.02, 0.02)).collect();
        let m = mean_sigma(&many, Mu::Braking).unwrap();
        assert!((m.sigma_correlated - 0.01).abs() < 1e-12, "{m:?}");
        let expect_noise = (0.02f64.powi(2) * tau / 400.0 + (0.02 * 3.0 / 400.0f64).powi(2)).sqrt();
        assert!((m.sigma_noise / expect_noise - 1.0).abs() < 1e-12, "{m:?}");
        assert!(m.sigma < m.mean_frame_sigma / 2.0, "{m:?}");
        // A single frame keeps its whole noise (the cap).
        let single = mean_sigma(&[frame(0.3, 0.0, 0.02, 0.0)], Mu::Braking).unwrap();
        assert!((single.sigma - 0.02).abs() < 1e-15);
        // Opposite-signed sensitivities cancel in the mean.
        let pm = [frame(0.3, 0.01, 0.0, 0.0), frame(0.3, -0.01, 0.0, 0.0)];
        assert!(mean_sigma(&pm, Mu::Braking).unwrap().sigma < 1e-15);
        let invalid = Estimate::default();
        assert!(mean_sigma(&[invalid], Mu::Braking).is_none());
    }

    /// The averaging rule against a direct simulation: white noise through
    /// the estimator's own smoothing and second-derivative windows.
    #[test]
    fn averaging_matches_white_noise_through_the_windows() {
        use crate::estimator::EstimatorConfig;
        use crate::filter::{SavitzkyGolay, Window};
        let cfg = EstimatorConfig::default();
        let n = cfg.window_samples().unwrap();
        let sg = SavitzkyGolay::new(n, cfg.sample_interval_s).unwrap();
        let g = sg.noise_gain();
        let (g1, g2) = sg.derivative_noise_gains();
        let (k1, k2) = sg.derivative_mean_edge_frames();
        let frames = 40;
        let trials = 4000;
        let mut gauss = gaussian_stream(12345);
        let (mut ss0, mut ss1, mut ss2) = (0.0, 0.0, 0.0);
        for _ in 0..trials {
            let mut w = Window::new(n);
            let (mut m0, mut m1, mut m2, mut k) = (0.0, 0.0, 0.0, 0);
            for _ in 0..frames + n - 1 {
                w.push(gauss());
                if w.is_full() {
                    let (v, d1, d2) = sg.apply(&w);
                    m0 += v;
                    m1 += d1;
                    m2 += d2;
                    k += 1;
                }
            }
            ss0 += (m0 / k as f64).powi(2);
            ss1 += (m1 / k as f64).powi(2);
            ss2 += (m2 / k as f64).powi(2);
        }
        let sd0 = (ss0 / trials as f64).sqrt();
        let sd1 = (ss1 / trials as f64).sqrt();
        let sd2 = (ss2 / trials as f64).sqrt();
        // Predicted: per-frame sigmas g, g1 and g2 through the rule.
        let p0 = g * (1.0 / (g * g) / frames as f64).sqrt();
        let p1 = g1 * k1 / frames as f64;
        let p2 = g2 * k2 / frames as f64;
        assert!(
            (sd1 / p1 - 1.0).abs() < 0.08,
            "first derivative: simulated {sd1:.5}, predicted {p1:.5}"
        );
        assert!(
            (sd0 / p0 - 1.0).abs() < 0.08,
            "smoothed: simulated {sd0:.5}, predicted {p0:.5}"
        );
        assert!(
            (sd2 / p2 - 1.0).abs() < 0.08,
            "differentiated: simulated {sd2:.5}, predicted {p2:.5}"
        );
        // And the old rule (the per-frame sigma) is far off for both.
        assert!(g > 2.0 * sd0 && g1 > 5.0 * sd1 && g2 > 5.0 * sd2);
    }
}
