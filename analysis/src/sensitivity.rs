//! `sensitivity`: one a priori parameter of the estimator at a time, from
//! -25 % to +25 % (thesis Tables 17-25), on the same simulated landings.
//!
//! For every parameter ([`Param::ALL`] by default: the thesis's CL, CD,
//! thrust, mass, angle of attack and sideslip, and every other one the
//! estimator takes from its aircraft file) and surface: the change of the
//! average estimated mu from the unperturbed estimate (the baseline, itself
//! off the truth by the aircraft file's model error), the slope (least
//! squares over the errors within +-10 %), the largest change, the ranking by
//! it, and the accuracy the parameter needs for under 1 % change (the
//! largest error within which every error on every surface stays under the
//! threshold, interpolated between grid points).
//!
//! The slope is compared with the first-order prediction of the estimator's
//! own uncertainty model (`Estimator::mu_sigmas`, reached through its public
//! output: the same frames estimated with an aircraft file whose
//! `[uncertainty]` has only that parameter's term, at 1 = 100 %, so
//! `mu_longitudinal_sigma` is the model's `|d mu / d fraction|`). The model
//! has terms for mass, lift (with side force and moments), drag and thrust.

use crate::case::{score, Context};
use crate::output::{ensure_dir, write_json, Written};
use crate::params::{perturbed, Param};
use crate::plot::{line_plot, LinePlot, Series};
use crate::table::{pct, sig, Table};
use crate::thesis::ThesisFigures;
use crate::AnalysisError;
use estimator::aircraft::Uncertainty;
use estimator::{Aircraft, Estimate, FdrSample};
use rayon::prelude::*;
use runway_friction_sim::{CrosswindProfile, FdrConfig};
use serde::Serialize;
use std::path::Path;

#[derive(Clone, Debug)]
pub struct SensitivityConfig {
    pub surfaces: Vec<String>,
    pub params: Vec<Param>,
    /// Fractional errors (0.1 = +10 %); 0 is added if missing.
    pub fractions: Vec<f64>,
    pub seed: u64,
    pub fdr: FdrConfig,
    /// The change the accuracy column is for (0.01 = 1 %).
    pub threshold: f64,
    /// Crosswind of the landings (calm by default; a crosswind gives the
    /// sideslip and lateral-directional terms something to act on).
    pub crosswind: CrosswindProfile,
}

impl Default for SensitivityConfig {
    fn default() -> Self {
        Self {
            surfaces: vec!["dry".into(), "wet".into(), "snow-ice".into()],
            params: Param::ALL.to_vec(),
            fractions: (-5..=5).map(|i| i as f64 * 0.05).collect(),
            seed: 1,
            fdr: FdrConfig::appendix_m(),
            threshold: 0.01,
            crosswind: CrosswindProfile::None,
        }
    }
}

#[derive(Clone, Debug, Serialize)]
pub struct Point {
    pub param: Param,
    pub surface: String,
    pub fraction: f64,
    pub mu_est_full_braking: f64,
    pub mu_est_ground_roll: f64,
    /// Relative change of the full-braking average from the unperturbed estimate.
    pub change_full_braking: f64,
    pub change_ground_roll: f64,
    /// Relative change of the main-gear braking mu (full braking): the load
    /// split between nose and mains (CG, wheelbase, moments, inertia) moves
    /// this one, not the aircraft-level mu.
    pub change_braking: f64,
}

#[derive(Clone, Debug, Serialize)]
pub struct SurfaceSlope {
    pub surface: String,
    /// d(relative change of mu, full braking) / d(fraction), least squares within +-10 %.
    pub slope: f64,
    /// The uncertainty model's |slope|, where it has a term for the parameter.
    pub model_abs_slope: Option<f64>,
}

#[derive(Clone, Debug, Serialize)]
pub struct ParamSummary {
    pub param: Param,
    pub name: String,
    pub description: String,
    pub rank: usize,
    /// Largest |change| over every error and surface (full braking).
    pub max_abs_change: f64,
    /// The same for the main-gear braking mu.
    pub max_abs_change_braking: f64,
    pub slopes: Vec<SurfaceSlope>,
    /// Largest error within which the change stays under the threshold on
    /// every surface; None when even the largest error tried does.
    pub accuracy_needed: Option<f64>,
}

#[derive(Clone, Debug, Serialize)]
pub struct Baseline {
    pub surface: String,
    pub mu_true_full_braking: f64,
    pub mu_est_full_braking: f64,
    pub error_full_braking: f64,
}

#[derive(Clone, Debug, Serialize)]
pub struct SensitivityResult {
    pub estimation_step: String,
    pub crosswind: String,
    pub threshold: f64,
    pub max_fraction: f64,
    pub baselines: Vec<Baseline>,
    pub points: Vec<Point>,
    /// In rank order.
    pub params: Vec<ParamSummary>,
}

/// The uncertainty model with only `param`'s term, at 100 %.
fn model_term(param: Param) -> Option<Uncertainty> {
    let mut u = Uncertainty {
        specific_force_mps2: 0.0,
        aero_force_fraction: 0.0,
        thrust_fraction: 0.0,
        mass_fraction: 0.0,
        attitude_rad: 0.0,
        specific_force_bias_mps2: 0.0,
        lift_fraction: Some(0.0),
        drag_fraction: Some(0.0),
        attitude_noise_rad: None,
        thrust_incidence_rad: 0.0,
    };
    match param {
        Param::Mass => u.mass_fraction = 1.0,
        Param::Lift => u.lift_fraction = Some(1.0),
        Param::Drag => u.drag_fraction = Some(1.0),
        Param::Thrust => u.thrust_fraction = 1.0,
        _ => return None,
    }
    Some(u)
}

fn full_braking_mean(run: &crate::TruthRun, est: &[Estimate], f: impl Fn(&Estimate) -> f64) -> f64 {
    let s = &run.summary;
    let v: Vec<f64> = est
        .iter()
        .filter(|e| {
            e.valid && e.time_s >= s.full_braking_start_s - 1e-9 && e.time_s <= s.full_braking_end_s + 1e-9
        })
        .map(f)
        .collect();
    if v.is_empty() {
        f64::NAN
    } else {
        v.iter().sum::<f64>() / v.len() as f64
    }
}

/// Least-squares slope through (x, y) pairs.
pub fn slope(points: &[(f64, f64)]) -> f64 {
    let n = points.len() as f64;
    let mx = points.iter().map(|p| p.0).sum::<f64>() / n;
    let my = points.iter().map(|p| p.1).sum::<f64>() / n;
    let sxy: f64 = points.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let sxx: f64 = points.iter().map(|p| (p.0 - mx).powi(2)).sum();
    sxy / sxx
}

/// Largest `a` with |change(f)| <= threshold for every |f| <= a, the
/// crossing interpolated linearly between grid points; None if never crossed.
pub fn accuracy_needed(curve: &[(f64, f64)], threshold: f64) -> Option<f64> {
    let mut best: Option<f64> = None;
    for side in [1.0, -1.0] {
        let mut pts: Vec<(f64, f64)> = curve
            .iter()
            .filter(|p| p.0 * side >= 0.0)
            .map(|p| (p.0.abs(), p.1.abs()))
            .collect();
        pts.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut prev = (0.0, 0.0);
        for p in pts {
            if p.1.is_nan() || p.1 > threshold {
                let a = if p.1.is_finite() && p.1 > prev.1 {
                    prev.0 + (threshold - prev.1) / (p.1 - prev.1) * (p.0 - prev.0)
                } else {
                    prev.0
                };
                best = Some(best.map_or(a, |b: f64| b.min(a)));
                break;
            }
            prev = p;
        }
    }
    best
}

fn estimate(
    ctx: &Context,
    run: &crate::TruthRun,
    fdr: &FdrConfig,
    aircraft: &Aircraft,
    frames: &[FdrSample],
) -> Result<Vec<Estimate>, AnalysisError> {
    ctx.step
        .estimate(aircraft, &ctx.estimator_config(run, fdr)?, frames)
}

pub fn run(ctx: &Context, cfg: &SensitivityConfig) -> Result<SensitivityResult, AnalysisError> {
    let mut fractions = cfg.fractions.clone();
    if fractions.iter().any(|f| !(f.is_finite() && *f > -1.0)) {
        return Err(AnalysisError::Invalid(format!(
            "sensitivity: fractions {fractions:?} must be finite and above -1"
        )));
    }
    if !fractions.contains(&0.0) {
        fractions.push(0.0);
    }
    fractions.sort_by(f64::total_cmp);
    fractions.dedup();
    let sims: Vec<(String, CrosswindProfile)> =
        cfg.surfaces.iter().map(|s| (s.clone(), cfg.crosswind)).collect();
    let runs = ctx.simulate_all(&sims, cfg.seed)?;
    let frames: Vec<Vec<FdrSample>> = runs
        .iter()
        .map(|r| ctx.record(r, &cfg.fdr))
        .collect::<Result<_, _>>()?;
    let nominal: Vec<crate::Score> = runs
        .iter()
        .zip(&frames)
        .map(|(r, f)| Ok(score(r, &estimate(ctx, r, &cfg.fdr, &ctx.aircraft, f)?)))
        .collect::<Result<_, AnalysisError>>()?;
    let n_runs = runs.len();
    let jobs: Vec<(Param, f64, usize)> = cfg
        .params
        .iter()
        .flat_map(|p| {
            fractions
                .iter()
                .flat_map(move |f| (0..n_runs).map(move |i| (*p, *f, i)))
        })
        .collect();
    let points: Vec<Point> = jobs
        .par_iter()
        .map(|&(param, f, i)| {
            let (a, fr) = perturbed(&ctx.aircraft, &frames[i], &[(param, f)]);
            let s = score(&runs[i], &estimate(ctx, &runs[i], &cfg.fdr, &a, &fr)?);
            let n = &nominal[i];
            Ok(Point {
                param,
                surface: sims[i].0.clone(),
                fraction: f,
                mu_est_full_braking: s.mu_est_full_braking,
                mu_est_ground_roll: s.mu_est_ground_roll,
                change_full_braking: (s.mu_est_full_braking - n.mu_est_full_braking) / n.mu_est_full_braking,
                change_ground_roll: (s.mu_est_ground_roll - n.mu_est_ground_roll) / n.mu_est_ground_roll,
                change_braking: (s.mu_braking_est_full_braking - n.mu_braking_est_full_braking)
                    / n.mu_braking_est_full_braking,
            })
        })
        .collect::<Result<_, AnalysisError>>()?;
    let mut params: Vec<ParamSummary> = cfg
        .params
        .par_iter()
        .map(|&param| {
            let mut slopes = Vec::new();
            let mut curve_all = Vec::new();
            for (i, (surface, _)) in sims.iter().enumerate() {
                let curve: Vec<(f64, f64)> = points
                    .iter()
                    .filter(|p| p.param == param && p.surface == *surface)
                    .map(|p| (p.fraction, p.change_full_braking))
                    .collect();
                let near: Vec<(f64, f64)> = curve
                    .iter()
                    .copied()
                    .filter(|p| p.0.abs() <= 0.1 + 1e-12)
                    .collect();
                let near = if near.len() >= 2 { near } else { curve.clone() };
                let model_abs_slope = match model_term(param) {
                    Some(u) => {
                        let mut a = ctx.aircraft.clone();
                        a.uncertainty = u;
                        let est = estimate(ctx, &runs[i], &cfg.fdr, &a, &frames[i])?;
                        Some(
                            full_braking_mean(&runs[i], &est, |e| e.mu_longitudinal_sigma)
                                / nominal[i].mu_est_full_braking,
                        )
                    }
                    None => None,
                };
                slopes.push(SurfaceSlope {
                    surface: surface.clone(),
                    slope: slope(&near),
                    model_abs_slope,
                });
                curve_all.extend(curve);
            }
            let max_abs_change = curve_all
                .iter()
                .map(|p| if p.1.is_finite() { p.1.abs() } else { f64::INFINITY })
                .fold(0.0, f64::max);
            // The accuracy must hold on every surface: the pointwise worst curve.
            let mut worst: Vec<(f64, f64)> = Vec::new();
            for f in &fractions {
                let w = curve_all
                    .iter()
                    .filter(|p| p.0 == *f)
                    .map(|p| if p.1.is_finite() { p.1.abs() } else { f64::INFINITY })
                    .fold(0.0, f64::max);
                worst.push((*f, w));
            }
            let max_abs_change_braking = points
                .iter()
                .filter(|p| p.param == param)
                .map(|p| {
                    if p.change_braking.is_finite() {
                        p.change_braking.abs()
                    } else {
                        f64::INFINITY
                    }
                })
                .fold(0.0, f64::max);
            Ok(ParamSummary {
                max_abs_change_braking,
                param,
                name: param.name().into(),
                description: param.description().into(),
                rank: 0,
                max_abs_change,
                slopes,
                accuracy_needed: accuracy_needed(&worst, cfg.threshold),
            })
        })
        .collect::<Result<_, AnalysisError>>()?;
    params.sort_by(|a, b| b.max_abs_change.total_cmp(&a.max_abs_change));
    for (k, p) in params.iter_mut().enumerate() {
        p.rank = k + 1;
    }
    Ok(SensitivityResult {
        estimation_step: ctx.step.name(),
        crosswind: cfg.crosswind.name().to_string(),
        threshold: cfg.threshold,
        max_fraction: fractions.iter().fold(0.0, |m: f64, f| m.max(f.abs())),
        baselines: runs
            .iter()
            .zip(&nominal)
            .map(|(r, n)| Baseline {
                surface: r.summary.surface.clone(),
                mu_true_full_braking: n.mu_true_full_braking,
                mu_est_full_braking: n.mu_est_full_braking,
                error_full_braking: n.error_full_braking,
            })
            .collect(),
        points,
        params,
    })
}

impl SensitivityResult {
    pub fn surfaces(&self) -> Vec<String> {
        self.baselines.iter().map(|b| b.surface.clone()).collect()
    }

    pub fn tables(&self, thesis: &ThesisFigures) -> Vec<Table> {
        let surfaces = self.surfaces();
        let mut header: Vec<String> = vec![
            "rank".into(),
            "parameter".into(),
            "what a fraction f does".into(),
            "max |change|".into(),
            "max |change| braking mu".into(),
        ];
        for s in &surfaces {
            header.push(format!("slope {s} (% per %)"));
            header.push(format!("model |slope| {s}"));
        }
        header.push(format!(
            "accuracy for < {} % change",
            sig(100.0 * self.threshold, 2)
        ));
        header.push("thesis".into());
        let mut rank = Table {
            title: format!(
                "Parameter ranking by the largest change in average mu (full braking), one at a time, crosswind {}",
                self.crosswind
            ),
            header,
            rows: Vec::new(),
        };
        for p in &self.params {
            let mut row = vec![
                p.rank.to_string(),
                p.name.clone(),
                p.description.clone(),
                pct(p.max_abs_change, 2).trim_start_matches('+').to_string(),
                pct(p.max_abs_change_braking, 2)
                    .trim_start_matches('+')
                    .to_string(),
            ];
            for s in &p.slopes {
                row.push(sig(s.slope, 3));
                row.push(s.model_abs_slope.map_or("-".into(), |m| sig(m, 3)));
            }
            row.push(match p.accuracy_needed {
                Some(a) => format!("+-{} %", sig(100.0 * a, 2)),
                None => format!("> +-{} %", sig(100.0 * self.max_fraction, 2)),
            });
            row.push(if p.rank == 1 {
                thesis.cell("accuracy_for_1pct", true)
            } else {
                "-".into()
            });
            rank.push(row);
        }
        let mut pts = Table::new(
            "Change in average estimated mu per parameter error (from the unperturbed estimate)",
            &[
                "parameter",
                "surface",
                "error",
                "mu est, full braking",
                "change, full braking",
                "change, ground roll",
                "change, braking mu",
            ],
        );
        for p in &self.points {
            pts.push(vec![
                p.param.name().into(),
                p.surface.clone(),
                pct(p.fraction, 0),
                sig(p.mu_est_full_braking, 5),
                pct(p.change_full_braking, 3),
                pct(p.change_ground_roll, 3),
                pct(p.change_braking, 3),
            ]);
        }
        let mut base = Table::new(
            "Baseline: the unperturbed estimate against the truth",
            &[
                "surface",
                "mu true, full braking",
                "mu est, full braking",
                "error",
            ],
        );
        for b in &self.baselines {
            base.push(vec![
                b.surface.clone(),
                sig(b.mu_true_full_braking, 5),
                sig(b.mu_est_full_braking, 5),
                pct(b.error_full_braking, 2),
            ]);
        }
        vec![rank, pts, base]
    }

    pub fn write(&self, dir: &Path, thesis: &ThesisFigures) -> Result<Written, AnalysisError> {
        ensure_dir(dir)?;
        let mut w = Written::default();
        let tables = self.tables(thesis);
        w.files.extend(tables[0].write(dir, "ranking")?);
        w.files.extend(tables[1].write(dir, "sensitivity")?);
        w.files.extend(tables[2].write(dir, "baseline")?);
        w.tables = tables;
        for s in self.surfaces() {
            let series = self
                .params
                .iter()
                .take(8)
                .enumerate()
                .map(|(i, p)| {
                    Series::new(
                        p.name.clone(),
                        self.points
                            .iter()
                            .filter(|q| q.param == p.param && q.surface == s)
                            .map(|q| (100.0 * q.fraction, 100.0 * q.change_full_braking))
                            .collect(),
                        i,
                    )
                })
                .collect();
            let stem = format!("sensitivity_{s}");
            let p = LinePlot {
                title: format!("Change in average mu (full braking), {s}: the 8 highest-ranked parameters"),
                x_label: "parameter error (%)".into(),
                y_label: "change in average mu (%)".into(),
                series,
                log10_x: false,
                markers: true,
                y_range: None,
                legend: plotters::chart::SeriesLabelPosition::LowerLeft,
            };
            w.files.extend(line_plot(dir, &stem, &p)?);
            w.plots.push((format!("Sensitivity, {s}"), stem));
        }
        w.files.push(write_json(dir, self)?);
        Ok(w)
    }
}
