//! `monte-carlo`: every a priori parameter wrong at once (thesis Tables
//! 26-30). Each run draws one fractional error per parameter from a normal
//! distribution of standard deviation `sigma` (9 %) truncated at `bound`
//! (27 %, the thesis's limit: so the bound is three sigma, our assumption,
//! the thesis's distribution parameters were lost), redrawn when outside;
//! the seeds of run `i` are `run_seeds(seed, i)` of the simulator's batch, so
//! the result is identical whatever the thread count. Per surface: the
//! distribution of the average estimated mu during full braking (histogram,
//! mean, standard deviation, percentiles), its change from the unperturbed
//! estimate (the baseline), the worst case and the run that gave it.
//!
//! By default every run re-estimates the surface's one simulated landing
//! (the truth does not depend on the estimator's file, docs/analysis.md);
//! `resimulate` simulates and records every run's landing anew through
//! `run_landing` (identical numbers, checked by the tests; it measures full
//! landings per second).

use crate::case::{score, Context, TruthRun};
use crate::output::{ensure_dir, write_json, Written};
use crate::params::{perturbed, Param};
use crate::plot::{histogram, Histogram};
use crate::table::{pct, sig, Table};
use crate::thesis::ThesisFigures;
use crate::AnalysisError;
use estimator::FdrSample;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use runway_friction_sim::{run_landing, run_seeds, CrosswindProfile, FdrConfig, RunOptions};
use serde::Serialize;
use std::path::Path;
use std::time::Instant;

#[derive(Clone, Debug)]
pub struct MonteCarloConfig {
    pub surfaces: Vec<String>,
    pub params: Vec<Param>,
    pub runs: usize,
    pub seed: u64,
    /// Standard deviation of each fractional error.
    pub sigma: f64,
    /// Truncation of each fractional error (|f| <= bound).
    pub bound: f64,
    pub fdr: FdrConfig,
    /// Simulate every run's landing anew instead of re-estimating one.
    pub resimulate: bool,
    pub bins: usize,
}

impl Default for MonteCarloConfig {
    fn default() -> Self {
        Self {
            surfaces: vec!["dry".into(), "wet".into(), "snow-ice".into()],
            params: Param::ALL.to_vec(),
            runs: 1000,
            seed: 1,
            sigma: 0.09,
            bound: 0.27,
            fdr: FdrConfig::appendix_m(),
            resimulate: false,
            bins: 30,
        }
    }
}

#[derive(Clone, Debug, Serialize)]
pub struct Run {
    pub index: usize,
    /// One fractional error per parameter, in `MonteCarloResult::params` order.
    pub errors: Vec<f64>,
    /// Average estimated mu during full braking, per surface.
    pub mu_est_full_braking: Vec<f64>,
    /// Its relative change from the unperturbed estimate, per surface.
    pub change: Vec<f64>,
}

#[derive(Clone, Debug, Serialize)]
pub struct SurfaceStats {
    pub surface: String,
    pub mu_true_full_braking: f64,
    /// The unperturbed estimate (the baseline).
    pub mu_est_nominal: f64,
    pub baseline_error: f64,
    pub mean_mu: f64,
    pub sd_mu: f64,
    pub mean_change: f64,
    pub sd_change: f64,
    pub p05_change: f64,
    pub p50_change: f64,
    pub p95_change: f64,
    pub min_change: f64,
    pub max_change: f64,
    /// Largest |change| and its run.
    pub worst_abs_change: f64,
    pub worst_run: usize,
    /// Runs without a valid full-braking estimate (left out of the statistics).
    pub failed_runs: usize,
}

#[derive(Clone, Debug, Serialize)]
pub struct MonteCarloResult {
    pub estimation_step: String,
    pub runs: usize,
    pub seed: u64,
    pub sigma: f64,
    pub bound: f64,
    pub params: Vec<String>,
    pub resimulated: bool,
    pub stats: Vec<SurfaceStats>,
    /// Landings estimated (runs x surfaces) and the wall time of that part.
    pub landings: usize,
    pub landings_wall_s: f64,
    /// Wall time of the surfaces' nominal simulations.
    pub simulate_wall_s: f64,
    pub threads: usize,
    pub bins: usize,
    pub run_detail: Vec<Run>,
}

/// A standard normal draw (Box-Muller).
fn normal(rng: &mut ChaCha8Rng) -> f64 {
    let u1: f64 = 1.0 - rng.random::<f64>();
    let u2: f64 = rng.random::<f64>();
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

/// Run `index`'s fractional errors: normal(0, sigma), redrawn outside +-bound.
pub fn draw_errors(seed: u64, index: usize, n: usize, sigma: f64, bound: f64) -> Vec<f64> {
    let mut rng = ChaCha8Rng::seed_from_u64(run_seeds(seed, index).0);
    (0..n)
        .map(|_| {
            if sigma == 0.0 {
                return 0.0;
            }
            loop {
                let f = sigma * normal(&mut rng);
                if f.abs() <= bound {
                    return f;
                }
            }
        })
        .collect()
}

/// Percentile `q` (0..1) of sorted values, linear between ranks.
pub fn percentile(sorted: &[f64], q: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let x = q * (sorted.len() - 1) as f64;
    let (i, fr) = (x.floor() as usize, x - x.floor());
    if i + 1 < sorted.len() {
        sorted[i] * (1.0 - fr) + sorted[i + 1] * fr
    } else {
        sorted[i]
    }
}

fn mean_sd(v: &[f64]) -> (f64, f64) {
    let n = v.len() as f64;
    let m = v.iter().sum::<f64>() / n;
    let var = if v.len() > 1 {
        v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (n - 1.0)
    } else {
        0.0
    };
    (m, var.sqrt())
}

pub fn run(ctx: &Context, cfg: &MonteCarloConfig) -> Result<MonteCarloResult, AnalysisError> {
    if cfg.runs == 0 {
        return Err(AnalysisError::Invalid(
            "monte-carlo: --runs must be at least 1".into(),
        ));
    }
    if !(cfg.sigma >= 0.0 && cfg.bound > 0.0 && cfg.bound < 1.0) {
        return Err(AnalysisError::Invalid(format!(
            "monte-carlo: sigma {} must be >= 0 and bound {} in (0, 1)",
            cfg.sigma, cfg.bound
        )));
    }
    let t0 = Instant::now();
    let sims: Vec<(String, CrosswindProfile)> = cfg
        .surfaces
        .iter()
        .map(|s| (s.clone(), CrosswindProfile::None))
        .collect();
    let truth = ctx.simulate_all(&sims, cfg.seed)?;
    let frames: Vec<Vec<FdrSample>> = truth
        .iter()
        .map(|r| ctx.record(r, &cfg.fdr))
        .collect::<Result<_, _>>()?;
    let nominal: Vec<f64> = truth
        .iter()
        .zip(&frames)
        .map(|(r, f)| {
            let est = ctx
                .step
                .estimate(&ctx.aircraft, &ctx.estimator_config(r, &cfg.fdr)?, f)?;
            Ok(score(r, &est).mu_est_full_braking)
        })
        .collect::<Result<_, AnalysisError>>()?;
    let simulate_wall_s = t0.elapsed().as_secs_f64();

    let t1 = Instant::now();
    let estimate_one = |surface: usize, errors: &[(Param, f64)]| -> Result<f64, AnalysisError> {
        let (run, frames_i): (std::borrow::Cow<TruthRun>, std::borrow::Cow<[FdrSample]>) = if cfg.resimulate {
            let opts = RunOptions {
                fdr: cfg.fdr.clone(),
                seed: cfg.seed,
                keep_truth: false,
                estimator: ctx.estimator.clone(),
                truth: ctx.truth.clone(),
            };
            let r = run_landing(&ctx.aircraft, &truth[surface].scenario, &opts, |_| {})?;
            let fr: Vec<FdrSample> = r.frames.iter().map(|f| f.sample).collect();
            let tr = TruthRun {
                scenario: truth[surface].scenario.clone(),
                seed: cfg.seed,
                truth: Vec::new(),
                summary: r.summary,
            };
            (std::borrow::Cow::Owned(tr), std::borrow::Cow::Owned(fr))
        } else {
            (
                std::borrow::Cow::Borrowed(&truth[surface]),
                std::borrow::Cow::Borrowed(&frames[surface][..]),
            )
        };
        let (a, fr) = perturbed(&ctx.aircraft, &frames_i, errors);
        let est = ctx
            .step
            .estimate(&a, &ctx.estimator_config(&run, &cfg.fdr)?, &fr)?;
        Ok(score(&run, &est).mu_est_full_braking)
    };
    let run_detail: Vec<Run> = (0..cfg.runs)
        .into_par_iter()
        .map(|index| {
            let errors = draw_errors(cfg.seed, index, cfg.params.len(), cfg.sigma, cfg.bound);
            let pairs: Vec<(Param, f64)> = cfg.params.iter().copied().zip(errors.iter().copied()).collect();
            let mu: Vec<f64> = (0..truth.len())
                .map(|s| estimate_one(s, &pairs))
                .collect::<Result<_, _>>()?;
            let change = mu.iter().zip(&nominal).map(|(m, n)| (m - n) / n).collect();
            Ok(Run {
                index,
                errors,
                mu_est_full_braking: mu,
                change,
            })
        })
        .collect::<Result<_, AnalysisError>>()?;
    let landings_wall_s = t1.elapsed().as_secs_f64();

    let stats = truth
        .iter()
        .enumerate()
        .map(|(s, r)| {
            let ok: Vec<&Run> = run_detail.iter().filter(|x| x.change[s].is_finite()).collect();
            let mu: Vec<f64> = ok.iter().map(|x| x.mu_est_full_braking[s]).collect();
            let mut ch: Vec<f64> = ok.iter().map(|x| x.change[s]).collect();
            let (mean_mu, sd_mu) = mean_sd(&mu);
            let (mean_change, sd_change) = mean_sd(&ch);
            let worst = ok
                .iter()
                .max_by(|a, b| a.change[s].abs().total_cmp(&b.change[s].abs()))
                .map(|x| (x.change[s].abs(), x.index))
                .unwrap_or((f64::NAN, 0));
            ch.sort_by(f64::total_cmp);
            SurfaceStats {
                surface: r.summary.surface.clone(),
                mu_true_full_braking: r.summary.mu_true_mean_full_braking,
                mu_est_nominal: nominal[s],
                baseline_error: (nominal[s] - r.summary.mu_true_mean_full_braking)
                    / r.summary.mu_true_mean_full_braking,
                mean_mu,
                sd_mu,
                mean_change,
                sd_change,
                p05_change: percentile(&ch, 0.05),
                p50_change: percentile(&ch, 0.50),
                p95_change: percentile(&ch, 0.95),
                min_change: ch.first().copied().unwrap_or(f64::NAN),
                max_change: ch.last().copied().unwrap_or(f64::NAN),
                worst_abs_change: worst.0,
                worst_run: worst.1,
                failed_runs: run_detail.len() - ok.len(),
            }
        })
        .collect();
    Ok(MonteCarloResult {
        estimation_step: ctx.step.name(),
        runs: cfg.runs,
        seed: cfg.seed,
        sigma: cfg.sigma,
        bound: cfg.bound,
        params: cfg.params.iter().map(|p| p.name().to_string()).collect(),
        resimulated: cfg.resimulate,
        stats,
        landings: cfg.runs * truth.len(),
        landings_wall_s,
        simulate_wall_s,
        threads: rayon::current_num_threads(),
        bins: cfg.bins,
        run_detail,
    })
}

impl MonteCarloResult {
    pub fn tables(&self, thesis: &ThesisFigures) -> Vec<Table> {
        let mut t = Table::new(
            format!(
                "Distribution of the average estimated mu during full braking, {} runs, every parameter normal(0, {} %) bounded at +-{} %",
                self.runs,
                sig(100.0 * self.sigma, 3),
                sig(100.0 * self.bound, 3)
            ),
            &[
                "surface",
                "mu true",
                "mu est, nominal",
                "baseline error",
                "mean mu",
                "sd mu",
                "mean change",
                "sd change",
                "5th pct change",
                "median change",
                "95th pct change",
                "min change",
                "max change",
                "worst |change| (run)",
                "thesis worst case",
            ],
        );
        for s in &self.stats {
            t.push(vec![
                s.surface.clone(),
                sig(s.mu_true_full_braking, 5),
                sig(s.mu_est_nominal, 5),
                pct(s.baseline_error, 2),
                sig(s.mean_mu, 5),
                sig(s.sd_mu, 3),
                pct(s.mean_change, 2),
                pct(s.sd_change, 2),
                pct(s.p05_change, 2),
                pct(s.p50_change, 2),
                pct(s.p95_change, 2),
                pct(s.min_change, 2),
                pct(s.max_change, 2),
                format!(
                    "{} ({})",
                    pct(s.worst_abs_change, 2).trim_start_matches('+'),
                    s.worst_run
                ),
                thesis.cell("monte_carlo_worst_case", true),
            ]);
        }
        let mut runs_header: Vec<String> = vec!["run".into()];
        runs_header.extend(self.params.iter().map(|p| format!("error {p}")));
        for s in &self.stats {
            runs_header.push(format!("mu est {}", s.surface));
            runs_header.push(format!("change {}", s.surface));
        }
        let mut runs = Table {
            title: "Every Monte Carlo run: its parameter errors and results".into(),
            header: runs_header,
            rows: Vec::new(),
        };
        for r in &self.run_detail {
            let mut row = vec![r.index.to_string()];
            row.extend(r.errors.iter().map(|e| format!("{e:.5}")));
            for (m, c) in r.mu_est_full_braking.iter().zip(&r.change) {
                row.push(sig(*m, 6));
                row.push(format!("{c:.6}"));
            }
            runs.push(row);
        }
        vec![t, runs]
    }

    pub fn write(&self, dir: &Path, thesis: &ThesisFigures) -> Result<Written, AnalysisError> {
        ensure_dir(dir)?;
        let mut w = Written::default();
        let tables = self.tables(thesis);
        w.files.extend(tables[0].write(dir, "monte_carlo")?);
        w.files.extend(tables[1].write(dir, "runs")?);
        w.tables = vec![tables[0].clone()];
        let h = Histogram {
            title: format!(
                "Change in average mu from nominal, {} Monte Carlo runs",
                self.runs
            ),
            x_label: "change in average mu, full braking (%)".into(),
            samples: self
                .stats
                .iter()
                .enumerate()
                .map(|(s, st)| {
                    (
                        st.surface.clone(),
                        self.run_detail.iter().map(|r| 100.0 * r.change[s]).collect(),
                    )
                })
                .collect(),
            bins: self.bins,
        };
        w.files.extend(histogram(dir, "histogram", &h)?);
        w.plots.push((
            "Monte Carlo: distribution of the change from nominal".into(),
            "histogram".into(),
        ));
        w.files.push(write_json(dir, self)?);
        Ok(w)
    }
}
