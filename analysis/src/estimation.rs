//! `estimation`: true against estimated friction on each surface, without
//! noise, with seeded white noise on every recorded parameter, and with each
//! crosswind profile (thesis Tables 7, 9 and 11).
//!
//! Per case: the average aircraft-level mu over the ground roll and during
//! full braking, true and estimated, their relative error, the RMS of the
//! instantaneous error over the ground roll, and the lateral mu. The noise
//! cases scale every parameter's sigma of the recorder (docs/simulator.md,
//! the stand-in for the thesis's lost Table 8) by `noise_scales`; the
//! variances are tabulated. The error without noise is the baseline: the
//! estimator's aircraft file is an approximation of the simulated aircraft.

use crate::case::{noise_table, scale_noise, score, Context, Score};
use crate::output::{ensure_dir, write_json, Written};
use crate::plot::{line_plot, LinePlot, Series};
use crate::table::{pct, sig, Table};
use crate::thesis::ThesisFigures;
use crate::AnalysisError;
use rayon::prelude::*;
use runway_friction_sim::{CrosswindProfile, FdrConfig};
use serde::Serialize;
use std::path::Path;

#[derive(Clone, Debug)]
pub struct EstimationConfig {
    pub surfaces: Vec<String>,
    /// Crosswind cases (each without noise); `None` is always run.
    pub crosswinds: Vec<CrosswindProfile>,
    /// Noise cases: every recorder sigma times each scale (calm).
    pub noise_scales: Vec<f64>,
    /// Seed of the gusts and the recorder noise.
    pub seed: u64,
    /// The recorder (default: the thesis's Appendix M recorder, 8 Hz).
    pub fdr: FdrConfig,
}

impl Default for EstimationConfig {
    fn default() -> Self {
        Self {
            surfaces: vec!["dry".into(), "wet".into(), "snow-ice".into()],
            crosswinds: vec![
                CrosswindProfile::Steady,
                CrosswindProfile::Gusting,
                CrosswindProfile::Ramp,
            ],
            noise_scales: vec![1.0, 2.0],
            seed: 1,
            fdr: FdrConfig::appendix_m(),
        }
    }
}

#[derive(Clone, Debug, Serialize)]
pub struct Case {
    pub surface: String,
    pub crosswind: String,
    /// 0 without noise.
    pub noise_scale: f64,
    pub score: Score,
}

#[derive(Clone, Debug, Serialize)]
pub struct NoiseEntry {
    pub parameter: String,
    /// Noise sigma at scale 1 in the recorded unit.
    pub sigma: f64,
    pub variance: f64,
    pub unit: String,
}

/// (time, mu) points of one line.
pub type Trace = Vec<(f64, f64)>;

#[derive(Clone, Debug, Serialize)]
pub struct EstimationResult {
    pub estimation_step: String,
    pub fdr_rate_hz: f64,
    pub fdr_quantised: bool,
    pub seed: u64,
    pub noise: Vec<NoiseEntry>,
    pub cases: Vec<Case>,
    /// Per surface (calm, no noise): (time, true mu) and (time, estimated mu).
    #[serde(skip)]
    pub traces: Vec<(String, Trace, Trace)>,
}

pub fn run(ctx: &Context, cfg: &EstimationConfig) -> Result<EstimationResult, AnalysisError> {
    let mut sims = Vec::new();
    for s in &cfg.surfaces {
        sims.push((s.clone(), CrosswindProfile::None));
        for c in cfg.crosswinds.iter().filter(|c| **c != CrosswindProfile::None) {
            sims.push((s.clone(), *c));
        }
    }
    let runs = ctx.simulate_all(&sims, cfg.seed)?;
    // (run index, noise scale)
    let mut jobs: Vec<(usize, f64)> = Vec::new();
    for (i, (_, c)) in sims.iter().enumerate() {
        jobs.push((i, 0.0));
        if *c == CrosswindProfile::None {
            jobs.extend(cfg.noise_scales.iter().filter(|s| **s > 0.0).map(|s| (i, *s)));
        }
    }
    let results: Vec<(Case, Option<(Trace, Trace)>)> = jobs
        .par_iter()
        .map(|&(i, scale)| {
            let run = &runs[i];
            let mut fdr = cfg.fdr.clone();
            if scale > 0.0 {
                fdr = scale_noise(&fdr, scale);
                fdr.noise = true;
                fdr.seed = cfg.seed;
            }
            let frames = ctx.record(run, &fdr)?;
            let est = ctx
                .step
                .estimate(&ctx.aircraft, &ctx.estimator_config(run, &fdr)?, &frames)?;
            let sc = score(run, &est);
            let trace = (scale == 0.0 && sims[i].1 == CrosswindProfile::None).then(|| {
                let truth = run
                    .truth
                    .iter()
                    .step_by(10)
                    .map(|t| (t.time_s, t.mu_true))
                    .collect();
                let e = est
                    .iter()
                    .filter(|e| e.valid)
                    .map(|e| (e.time_s, e.mu_longitudinal))
                    .collect();
                (truth, e)
            });
            Ok((
                Case {
                    surface: sims[i].0.clone(),
                    crosswind: sims[i].1.name().to_string(),
                    noise_scale: scale,
                    score: sc,
                },
                trace,
            ))
        })
        .collect::<Result<_, AnalysisError>>()?;
    let mut cases = Vec::new();
    let mut traces = Vec::new();
    for (c, t) in results {
        if let Some((truth, est)) = t {
            traces.push((c.surface.clone(), truth, est));
        }
        cases.push(c);
    }
    Ok(EstimationResult {
        estimation_step: ctx.step.name(),
        fdr_rate_hz: cfg.fdr.frame_rate_hz,
        fdr_quantised: cfg.fdr.quantise,
        seed: cfg.seed,
        noise: noise_table(&cfg.fdr, 1.0)
            .into_iter()
            .map(|(p, s, u)| NoiseEntry {
                parameter: p.into(),
                sigma: s,
                variance: s * s,
                unit: u.into(),
            })
            .collect(),
        cases,
        traces,
    })
}

impl EstimationResult {
    /// The calm, noise-free case of `surface` (the baseline).
    pub fn baseline(&self, surface: &str) -> Option<&Case> {
        self.cases
            .iter()
            .find(|c| c.surface == surface && c.crosswind == "none" && c.noise_scale == 0.0)
    }

    pub fn tables(&self, thesis: &ThesisFigures) -> Vec<Table> {
        let mut t = Table::new(
            format!(
                "True and estimated average mu ({} Hz recorder{}, {})",
                self.fdr_rate_hz,
                if self.fdr_quantised {
                    ", quantised"
                } else {
                    ", exact"
                },
                self.estimation_step
            ),
            &[
                "surface",
                "case",
                "mu true, ground roll",
                "mu est, ground roll",
                "error, ground roll",
                "mu true, full braking",
                "mu est, full braking",
                "error, full braking",
                "RMS instantaneous error",
                "mu lateral true",
                "mu lateral est",
                "thesis, ground roll",
                "thesis, full braking",
            ],
        );
        for c in &self.cases {
            let s = &c.score;
            let case = match (c.crosswind.as_str(), c.noise_scale) {
                ("none", 0.0) => "no noise (baseline)".to_string(),
                ("none", n) => format!("white noise x{n}"),
                (w, _) => format!("crosswind {w}"),
            };
            let baseline = c.crosswind == "none" && c.noise_scale == 0.0;
            let th = |q: &str| {
                if baseline {
                    thesis.cell(&format!("mu_{q}_{}", c.surface), false)
                } else {
                    "-".into()
                }
            };
            t.push(vec![
                c.surface.clone(),
                case,
                sig(s.mu_true_ground_roll, 5),
                sig(s.mu_est_ground_roll, 5),
                pct(s.error_ground_roll, 2),
                sig(s.mu_true_full_braking, 5),
                sig(s.mu_est_full_braking, 5),
                pct(s.error_full_braking, 2),
                sig(s.rms_error_ground_roll, 3),
                sig(s.mu_lateral_true_ground_roll, 3),
                sig(s.mu_lateral_est_ground_roll, 3),
                th("ground_roll"),
                th("full_braking"),
            ]);
        }
        let mut n = Table::new(
            "Recorder white noise at scale 1 (seeded; sigma in the recorded unit)",
            &["parameter", "sigma", "variance", "unit"],
        );
        for e in &self.noise {
            n.push(vec![
                e.parameter.clone(),
                sig(e.sigma, 3),
                sig(e.variance, 3),
                e.unit.clone(),
            ]);
        }
        vec![t, n]
    }

    pub fn write(&self, dir: &Path, thesis: &ThesisFigures) -> Result<Written, AnalysisError> {
        ensure_dir(dir)?;
        let mut w = Written::default();
        let tables = self.tables(thesis);
        w.files.extend(tables[0].write(dir, "estimation")?);
        w.files.extend(tables[1].write(dir, "noise")?);
        w.tables = tables;
        let mut series = Vec::new();
        for (i, (s, truth, est)) in self.traces.iter().enumerate() {
            let mut t = Series::new(format!("{s} true"), truth.clone(), i);
            t.width = 1;
            series.push(t);
            let mut e = Series::new(format!("{s} estimated"), est.clone(), i);
            e.width = 3;
            series.push(e);
        }
        if !series.is_empty() {
            let p = LinePlot {
                title: "Aircraft-level mu, true and estimated (calm, no noise)".into(),
                x_label: "time (s)".into(),
                y_label: "mu longitudinal".into(),
                series,
                log10_x: false,
                markers: false,
                // The touchdown and brake-release spikes of the truth would squash the rest.
                y_range: Some((-0.1, 0.8)),
                legend: plotters::chart::SeriesLabelPosition::UpperRight,
            };
            w.files.extend(line_plot(dir, "mu_time", &p)?);
            w.plots
                .push(("True and estimated mu against time".into(), "mu_time".into()));
        }
        w.files.push(write_json(dir, self)?);
        Ok(w)
    }
}
