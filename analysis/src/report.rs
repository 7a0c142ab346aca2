//! `report`: every analysis at its default size into one directory and one
//! Markdown report (`report.md`) with its plots. Every number in the report
//! comes from the run; the only figures typed in are the thesis's, read from
//! `data/reference/thesis-figures.toml` and labelled as the thesis's.

use crate::case::Context;
use crate::estimation::{self, EstimationConfig, EstimationResult};
use crate::monte_carlo::{self, MonteCarloConfig, MonteCarloResult};
use crate::output::{ensure_dir, write_json, Written};
use crate::rate_sweep::{self, RateSweepConfig, RateSweepResult};
use crate::sensitivity::{self, SensitivityConfig, SensitivityResult};
use crate::table::{pct, sig, Table};
use crate::thesis::ThesisFigures;
use crate::AnalysisError;
use serde::Serialize;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

#[derive(Clone, Debug, Default)]
pub struct ReportConfig {
    pub estimation: EstimationConfig,
    pub rate_sweep: RateSweepConfig,
    pub sensitivity: SensitivityConfig,
    pub monte_carlo: MonteCarloConfig,
}

/// The key findings, also written to `summary.json`.
#[derive(Clone, Debug, Serialize)]
pub struct KeyFindings {
    pub estimation_step: String,
    /// (surface, baseline relative error of the full-braking average).
    pub baseline_error_full_braking: Vec<(String, f64)>,
    /// Lowest rate within 1 % and 5 % with the filters (None: none below the reference).
    pub lowest_rate_1pct_hz: Option<f64>,
    pub lowest_rate_5pct_hz: Option<f64>,
    /// Parameter names in rank order with the accuracy each needs for < 1 %.
    pub ranking: Vec<(String, Option<f64>)>,
    /// (surface, worst |change| over the Monte Carlo runs).
    pub monte_carlo_worst_case: Vec<(String, f64)>,
    pub monte_carlo_runs: usize,
    pub monte_carlo_landings_wall_s: f64,
    pub total_wall_s: f64,
}

pub struct Report {
    pub estimation: EstimationResult,
    pub rate_sweep: RateSweepResult,
    pub sensitivity: SensitivityResult,
    pub monte_carlo: MonteCarloResult,
    pub findings: KeyFindings,
}

/// Run every analysis and write them under `dir` (one subdirectory each)
/// with `dir/report.md` and `dir/summary.json`. `command` is the command line
/// printed in the report as the way to reproduce it.
pub fn run(
    ctx: &Context,
    cfg: &ReportConfig,
    thesis: &ThesisFigures,
    dir: &Path,
    command: &str,
) -> Result<(Report, PathBuf), AnalysisError> {
    ensure_dir(dir)?;
    let t0 = Instant::now();
    let est = estimation::run(ctx, &cfg.estimation)?;
    let w_est = est.write(&dir.join("estimation"), thesis)?;
    let rate = rate_sweep::run(ctx, &cfg.rate_sweep)?;
    let w_rate = rate.write(&dir.join("rate-sweep"), thesis)?;
    let sens = sensitivity::run(ctx, &cfg.sensitivity)?;
    let w_sens = sens.write(&dir.join("sensitivity"), thesis)?;
    let mc = monte_carlo::run(ctx, &cfg.monte_carlo)?;
    let w_mc = mc.write(&dir.join("monte-carlo"), thesis)?;
    let lowest = |t: f64| {
        rate.lowest
            .iter()
            .find(|l| l.filtered && (l.threshold - t).abs() < 1e-12)
            .and_then(|l| l.lowest_rate_hz)
    };
    let findings = KeyFindings {
        estimation_step: ctx.step.name(),
        baseline_error_full_braking: cfg
            .estimation
            .surfaces
            .iter()
            .filter_map(|s| est.baseline(s).map(|c| (s.clone(), c.score.error_full_braking)))
            .collect(),
        lowest_rate_1pct_hz: lowest(0.01),
        lowest_rate_5pct_hz: lowest(0.05),
        ranking: sens
            .params
            .iter()
            .map(|p| (p.name.clone(), p.accuracy_needed))
            .collect(),
        monte_carlo_worst_case: mc
            .stats
            .iter()
            .map(|s| (s.surface.clone(), s.worst_abs_change))
            .collect(),
        monte_carlo_runs: mc.runs,
        monte_carlo_landings_wall_s: mc.landings_wall_s,
        total_wall_s: t0.elapsed().as_secs_f64(),
    };
    write_json(dir, &findings)?;
    let report = Report {
        estimation: est,
        rate_sweep: rate,
        sensitivity: sens,
        monte_carlo: mc,
        findings,
    };
    let md = markdown(&report, thesis, command, ctx, [&w_est, &w_rate, &w_sens, &w_mc]);
    let path = dir.join("report.md");
    std::fs::write(&path, md).map_err(|e| AnalysisError::io(&path, e))?;
    Ok((report, path))
}

fn plots(out: &mut String, sub: &str, w: &Written) {
    for (caption, stem) in &w.plots {
        let _ = writeln!(
            out,
            "![{caption}]({sub}/{stem}.png)\n\n*{caption} ([SVG]({sub}/{stem}.svg)).*\n"
        );
    }
}

fn table(out: &mut String, w: &Written, i: usize) {
    if let Some(t) = w.tables.get(i) {
        let _ = writeln!(out, "**{}**\n\n{}", t.title, t.markdown());
    }
}

fn rate_text(r: Option<f64>) -> String {
    r.map_or("none below the reference rate".into(), |r| {
        format!("{} Hz", sig(r, 3))
    })
}

/// Every figure of the thesis-figures file with our counterpart from this run.
pub fn thesis_table(r: &Report, thesis: &ThesisFigures) -> Table {
    let mut t = Table::new(
        "The thesis's figures beside ours",
        &["thesis figure", "thesis (source)", "ours", "what ours is"],
    );
    let base = |s: &str| r.estimation.baseline(s).map(|c| c.score);
    for f in &thesis.figure {
        let surface = f.id.rsplit('_').next().unwrap_or("");
        let (ours, what) = match f.id.as_str() {
            id if id.starts_with("mu_ground_roll_") => match base(surface) {
                Some(s) => (
                    format!(
                        "{} (est {})",
                        sig(s.mu_true_ground_roll, 5),
                        sig(s.mu_est_ground_roll, 5)
                    ),
                    "true (estimated) ground-roll average, no noise".to_string(),
                ),
                None => ("-".into(), "surface not run".into()),
            },
            id if id.starts_with("mu_full_braking_") => match base(surface) {
                Some(s) => (
                    format!(
                        "{} (est {})",
                        sig(s.mu_true_full_braking, 5),
                        sig(s.mu_est_full_braking, 5)
                    ),
                    "true (estimated) full-braking average, no noise".to_string(),
                ),
                None => ("-".into(), "surface not run".into()),
            },
            "mu_brake_onset_snow-ice" => match base("snow-ice") {
                Some(s) => (
                    sig(s.mu_true_full_braking, 5),
                    "true full-braking average (the thesis's averages were lost)".to_string(),
                ),
                None => ("-".into(), "surface not run".into()),
            },
            id if id.starts_with("full_braking_end_") => {
                let s = id.trim_start_matches("full_braking_end_").trim_end_matches("_s");
                match base(s) {
                    Some(sc) => (
                        sig(sc.full_braking_end_s, 3),
                        "end of full braking (25 kt), s".to_string(),
                    ),
                    None => ("-".into(), "surface not run".into()),
                }
            }
            "lowest_usable_rate_hz" => (
                format!(
                    "{} / {}",
                    rate_text(r.findings.lowest_rate_1pct_hz),
                    rate_text(r.findings.lowest_rate_5pct_hz)
                ),
                "lowest rate within 1 % / 5 % of the 50 Hz estimate, with filters".to_string(),
            ),
            "accuracy_for_1pct" => match r.sensitivity.params.first() {
                Some(p) => (
                    p.accuracy_needed.map_or(
                        format!("> +-{} %", sig(100.0 * r.sensitivity.max_fraction, 2)),
                        |a| format!("+-{} %", sig(100.0 * a, 2)),
                    ),
                    format!("accuracy the top-ranked parameter ({}) needs for < 1 %", p.name),
                ),
                None => ("-".into(), "no parameter run".into()),
            },
            "sensitivity_range" => (
                format!("+-{} %", sig(100.0 * r.sensitivity.max_fraction, 3)),
                "largest one-at-a-time error".to_string(),
            ),
            "monte_carlo_bound" => (
                format!("+-{} %", sig(100.0 * r.monte_carlo.bound, 3)),
                format!("bound (sigma {} %)", sig(100.0 * r.monte_carlo.sigma, 3)),
            ),
            "monte_carlo_worst_case" => (
                r.monte_carlo
                    .stats
                    .iter()
                    .map(|s| {
                        format!(
                            "{} {}",
                            s.surface,
                            pct(s.worst_abs_change, 2).trim_start_matches('+')
                        )
                    })
                    .collect::<Vec<_>>()
                    .join(", "),
                format!("worst |change| over {} runs", r.monte_carlo.runs),
            ),
            _ => ("-".into(), "no counterpart in these analyses".into()),
        };
        let as_pct = matches!(
            f.id.as_str(),
            "accuracy_for_1pct" | "sensitivity_range" | "monte_carlo_bound" | "monte_carlo_worst_case"
        );
        t.push(vec![f.quantity.clone(), f.label(as_pct), ours, what]);
    }
    t
}

fn markdown(r: &Report, thesis: &ThesisFigures, command: &str, ctx: &Context, w: [&Written; 4]) -> String {
    let f = &r.findings;
    let mut o = String::new();
    let _ = writeln!(o, "# Runway friction: the thesis's analyses\n");
    let _ = writeln!(
        o,
        "Reproduce with `{command}`. Estimation step: {}. Truth: the simulator's own aircraft \
         ({}); the estimator's aircraft file ({}) is an operator's approximation of it, so the \
         estimate is off the truth even without noise: that baseline error is stated first, and \
         the sensitivity and Monte Carlo results are changes from it. Figures marked *thesis* are \
         Curry (2013)'s, read from `data/reference/thesis-figures.toml`; every other number comes \
         from this run ({} s wall on {} threads).\n",
        f.estimation_step,
        ctx.truth.name,
        ctx.aircraft.name,
        sig(f.total_wall_s, 3),
        r.monte_carlo.threads,
    );
    let _ = writeln!(o, "## Key findings\n");
    let base: Vec<String> = f
        .baseline_error_full_braking
        .iter()
        .map(|(s, e)| format!("{s} {}", pct(*e, 2)))
        .collect();
    let _ = writeln!(
        o,
        "- **Baseline error** (no noise, full-braking average, {} Hz recorder): {}.",
        r.estimation.fdr_rate_hz,
        base.join(", ")
    );
    let _ = writeln!(
        o,
        "- **Lowest usable recorder rate** (with the filters, every surface, change from {} Hz): \
         within 1 %: {}; within 5 %: {}. Thesis: {}.",
        r.rate_sweep.reference_rate_hz,
        rate_text(f.lowest_rate_1pct_hz),
        rate_text(f.lowest_rate_5pct_hz),
        thesis.cell("lowest_usable_rate_hz", false)
    );
    let rank: Vec<String> = r
        .sensitivity
        .params
        .iter()
        .take(6)
        .map(|p| {
            format!(
                "{} ({}: {})",
                p.name,
                pct(p.max_abs_change, 2).trim_start_matches('+'),
                p.accuracy_needed.map_or(
                    format!("> +-{} %", sig(100.0 * r.sensitivity.max_fraction, 2)),
                    |a| format!("+-{} %", sig(100.0 * a, 2))
                )
            )
        })
        .collect();
    let _ = writeln!(
        o,
        "- **Parameter ranking** (largest change in average mu over +-{} %, and the accuracy needed \
         for under {} % change): {}. Thesis: high-priority parameters need {}.",
        sig(100.0 * r.sensitivity.max_fraction, 2),
        sig(100.0 * r.sensitivity.threshold, 2),
        rank.join("; "),
        thesis.cell("accuracy_for_1pct", true)
    );
    let worst: Vec<String> = f
        .monte_carlo_worst_case
        .iter()
        .map(|(s, v)| format!("{s} {}", pct(*v, 2).trim_start_matches('+')))
        .collect();
    let _ = writeln!(
        o,
        "- **Monte Carlo worst case** ({} runs, every parameter at once, bounded at +-{} %): {}. Thesis: {}.",
        f.monte_carlo_runs,
        sig(100.0 * r.monte_carlo.bound, 3),
        worst.join(", "),
        thesis.cell("monte_carlo_worst_case", true)
    );
    let _ = writeln!(
        o,
        "- **Speed**: {} Monte Carlo landings ({} runs x {} surfaces{}) estimated in {} s wall; the \
         surfaces' simulations took {} s.\n",
        r.monte_carlo.landings,
        r.monte_carlo.runs,
        r.monte_carlo.stats.len(),
        if r.monte_carlo.resimulated {
            ", each simulated anew"
        } else {
            ", re-estimating each surface's one simulated landing"
        },
        sig(r.monte_carlo.landings_wall_s, 3),
        sig(r.monte_carlo.simulate_wall_s, 3)
    );

    let t = thesis_table(r, thesis);
    let _ = writeln!(o, "**{}**\n\n{}", t.title, t.markdown());
    let _ = writeln!(o, "## Estimation (thesis Tables 7, 9, 11)\n");
    table(&mut o, w[0], 0);
    table(&mut o, w[0], 1);
    plots(&mut o, "estimation", w[0]);

    let _ = writeln!(o, "## Recorder rate (thesis Tables 12-15)\n");
    table(&mut o, w[1], 1);
    plots(&mut o, "rate-sweep", w[1]);
    table(&mut o, w[1], 0);

    let _ = writeln!(
        o,
        "## Sensitivity, one parameter at a time (thesis Tables 17-25)\n"
    );
    let _ = writeln!(
        o,
        "Slope: relative change of the full-braking average per unit fractional error (1 = 1 % per %), \
         least squares within +-10 %. Model |slope|: the estimator's own first-order uncertainty model \
         for the same parameter (mass, lift, drag, thrust terms). Every point: `sensitivity/sensitivity.csv`.\n"
    );
    table(&mut o, w[2], 2);
    table(&mut o, w[2], 0);
    plots(&mut o, "sensitivity", w[2]);

    let _ = writeln!(
        o,
        "## Monte Carlo, every parameter at once (thesis Tables 26-30)\n"
    );
    table(&mut o, w[3], 0);
    let _ = writeln!(o, "Every run's errors and results: `monte-carlo/runs.csv`.\n");
    plots(&mut o, "monte-carlo", w[3]);
    o
}
