//! `rate-sweep`: the change in the average estimated mu against the recorder
//! rate, with and without the filters (thesis Tables 12-15).
//!
//! Each rate is a high-rate recorder (`FdrConfig::high_rate`: every parameter
//! sampled and framed at the rate, the finer words of a recorder fast enough
//! to be worth it) on the same simulated landing. "With filters" is the
//! estimator's default: every signal smoothed by the Savitzky-Golay window of
//! `filter_window_s` (1 s, at least 5 frames). "Without filters" keeps only
//! what the method needs to differentiate the attitude: a 3-frame window (a
//! quadratic through three frames: central differences, no smoothing) and the
//! measurements only delayed to stay in step. The change is relative to the
//! highest rate's estimate with the same filter setting; the lowest usable
//! rate at a threshold is the lowest rate down to which every rate on every
//! surface stays within it (full-braking average).

use crate::case::{score, Context, Score};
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
pub struct RateSweepConfig {
    pub surfaces: Vec<String>,
    /// Recorder rates, hertz; the highest is the reference.
    pub rates_hz: Vec<f64>,
    pub seed: u64,
    /// The thresholds of the lowest usable rate (fractions).
    pub thresholds: Vec<f64>,
    /// Add the recorder's seeded white noise (off: the rate is the only change).
    pub noise: bool,
}

impl Default for RateSweepConfig {
    fn default() -> Self {
        Self {
            surfaces: vec!["dry".into(), "wet".into(), "snow-ice".into()],
            rates_hz: vec![50.0, 40.0, 25.0, 20.0, 16.0, 10.0, 8.0, 5.0, 4.0, 2.0, 1.0, 0.5],
            seed: 1,
            thresholds: vec![0.01, 0.05],
            noise: false,
        }
    }
}

#[derive(Clone, Debug, Serialize)]
pub struct Point {
    pub surface: String,
    pub rate_hz: f64,
    pub filtered: bool,
    pub filter_window_frames: usize,
    pub score: Score,
    /// (est(rate) - est(reference)) / est(reference), full-braking average.
    pub change_full_braking: f64,
    /// The same for the ground-roll average.
    pub change_ground_roll: f64,
}

#[derive(Clone, Debug, Serialize)]
pub struct Lowest {
    pub filtered: bool,
    pub threshold: f64,
    /// None: not even the highest rate but one stays within it.
    pub lowest_rate_hz: Option<f64>,
}

#[derive(Clone, Debug, Serialize)]
pub struct RateSweepResult {
    pub estimation_step: String,
    pub noise: bool,
    pub reference_rate_hz: f64,
    pub points: Vec<Point>,
    pub lowest: Vec<Lowest>,
}

pub fn run(ctx: &Context, cfg: &RateSweepConfig) -> Result<RateSweepResult, AnalysisError> {
    let mut rates = cfg.rates_hz.clone();
    if rates.is_empty() || rates.iter().any(|r| !(r.is_finite() && *r > 0.0)) {
        return Err(AnalysisError::Invalid(format!(
            "rate sweep: rates {rates:?} must be positive and at least one"
        )));
    }
    rates.sort_by(|a, b| b.total_cmp(a));
    rates.dedup();
    let sims: Vec<(String, CrosswindProfile)> = cfg
        .surfaces
        .iter()
        .map(|s| (s.clone(), CrosswindProfile::None))
        .collect();
    let runs = ctx.simulate_all(&sims, cfg.seed)?;
    let jobs: Vec<(usize, f64, bool)> = (0..runs.len())
        .flat_map(|i| rates.iter().flat_map(move |r| [(i, *r, true), (i, *r, false)]))
        .collect();
    let scored: Vec<(usize, f64, bool, usize, Score)> = jobs
        .par_iter()
        .map(|&(i, rate, filtered)| {
            let run = &runs[i];
            let mut fdr = FdrConfig::high_rate(rate);
            fdr.noise = cfg.noise;
            fdr.seed = cfg.seed;
            let frames = ctx.record(run, &fdr)?;
            let mut ec = ctx.estimator_config(run, &fdr)?;
            if !filtered {
                ec.filter_window_samples = 3;
                ec.smooth_measurements = false;
            }
            let window = ec.window_samples()?;
            let est = ctx.step.estimate(&ctx.aircraft, &ec, &frames)?;
            Ok((i, rate, filtered, window, score(run, &est)))
        })
        .collect::<Result<_, AnalysisError>>()?;
    let reference = |i: usize, filtered: bool| {
        scored
            .iter()
            .find(|p| p.0 == i && p.1 == rates[0] && p.2 == filtered)
            .map(|p| p.4)
            .expect("the reference rate is in the sweep")
    };
    let points: Vec<Point> = scored
        .iter()
        .map(|&(i, rate, filtered, window, s)| {
            let r = reference(i, filtered);
            Point {
                surface: sims[i].0.clone(),
                rate_hz: rate,
                filtered,
                filter_window_frames: window,
                score: s,
                change_full_braking: (s.mu_est_full_braking - r.mu_est_full_braking) / r.mu_est_full_braking,
                change_ground_roll: (s.mu_est_ground_roll - r.mu_est_ground_roll) / r.mu_est_ground_roll,
            }
        })
        .collect();
    let mut lowest = Vec::new();
    for filtered in [true, false] {
        for &threshold in &cfg.thresholds {
            lowest.push(Lowest {
                filtered,
                threshold,
                lowest_rate_hz: lowest_within(&points, &rates, filtered, threshold),
            });
        }
    }
    Ok(RateSweepResult {
        estimation_step: ctx.step.name(),
        noise: cfg.noise,
        reference_rate_hz: rates[0],
        points,
        lowest,
    })
}

/// The lowest rate such that it and every higher rate stay within
/// `threshold` on every surface (a NaN change, no valid estimate in the
/// phase, is outside).
pub fn lowest_within(points: &[Point], rates_desc: &[f64], filtered: bool, threshold: f64) -> Option<f64> {
    let mut best = None;
    for &r in rates_desc.iter().skip(1) {
        let ok = points
            .iter()
            .filter(|p| p.filtered == filtered && p.rate_hz == r)
            .all(|p| p.change_full_braking.abs() <= threshold);
        if !ok {
            break;
        }
        best = Some(r);
    }
    best
}

impl RateSweepResult {
    pub fn tables(&self, thesis: &ThesisFigures) -> Vec<Table> {
        let mut t = Table::new(
            format!(
                "Change in average estimated mu against recorder rate (reference {} Hz, same filter setting, {})",
                self.reference_rate_hz,
                if self.noise { "with recorder noise" } else { "no noise" }
            ),
            &[
                "surface",
                "rate (Hz)",
                "filters",
                "window (frames)",
                "mu est, full braking",
                "change, full braking",
                "change, ground roll",
                "error vs truth, full braking",
            ],
        );
        for p in &self.points {
            t.push(vec![
                p.surface.clone(),
                sig(p.rate_hz, 3),
                if p.filtered { "with" } else { "without" }.into(),
                p.filter_window_frames.to_string(),
                sig(p.score.mu_est_full_braking, 5),
                pct(p.change_full_braking, 2),
                pct(p.change_ground_roll, 2),
                pct(p.score.error_full_braking, 2),
            ]);
        }
        let mut l = Table::new(
            "Lowest recorder rate within each threshold on every surface",
            &["filters", "threshold", "lowest rate (Hz)", "thesis"],
        );
        for x in &self.lowest {
            l.push(vec![
                if x.filtered { "with" } else { "without" }.into(),
                format!("{} %", sig(100.0 * x.threshold, 2)),
                x.lowest_rate_hz
                    .map_or("none below the reference".into(), |r| sig(r, 3)),
                thesis.cell("lowest_usable_rate_hz", false),
            ]);
        }
        vec![t, l]
    }

    pub fn write(&self, dir: &Path, thesis: &ThesisFigures) -> Result<Written, AnalysisError> {
        ensure_dir(dir)?;
        let mut w = Written::default();
        let tables = self.tables(thesis);
        w.files.extend(tables[0].write(dir, "rate_sweep")?);
        w.files.extend(tables[1].write(dir, "lowest_rate")?);
        w.tables = tables;
        let mut surfaces: Vec<&str> = self.points.iter().map(|p| p.surface.as_str()).collect();
        surfaces.dedup();
        let mut series = Vec::new();
        for (i, s) in surfaces.iter().enumerate() {
            for filtered in [true, false] {
                let mut line = Series::new(
                    format!("{s}, {} filters", if filtered { "with" } else { "without" }),
                    self.points
                        .iter()
                        .filter(|p| p.surface == *s && p.filtered == filtered)
                        .map(|p| (p.rate_hz, 100.0 * p.change_full_braking))
                        .collect(),
                    i,
                );
                line.width = if filtered { 3 } else { 1 };
                series.push(line);
            }
        }
        let p = LinePlot {
            title: format!(
                "Change in average mu (full braking) vs recorder rate, from {} Hz",
                self.reference_rate_hz
            ),
            x_label: "recorder rate (Hz, log scale)".into(),
            y_label: "change in average mu (%)".into(),
            series,
            log10_x: true,
            markers: true,
            y_range: None,
            legend: plotters::chart::SeriesLabelPosition::LowerRight,
        };
        w.files.extend(line_plot(dir, "rate_sweep", &p)?);
        w.plots.push((
            "Change in average mu against recorder rate".into(),
            "rate_sweep".into(),
        ));
        w.files.push(write_json(dir, self)?);
        Ok(w)
    }
}
