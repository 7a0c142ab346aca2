//! `runway-mu batch`: many landings of one scenario in one process over all
//! cores, each with its own seeds derived from the master seed and the run
//! index (identical results whatever the thread count), the estimator
//! in-process. A progress bar on a terminal, quiet otherwise; one summary row
//! per run as CSV and/or JSON, and the batch statistics on stdout.

use super::land::{CrosswindArg, SurfaceArg};
use estimator::Aircraft;
use indicatif::{ProgressBar, ProgressStyle};
use runway_friction_sim::tyre::Surface;
use runway_friction_sim::{
    run_batch, BatchRun, FdrConfig, RigidBodyIntegrator, RunOptions, Scenario, TruthAircraft,
};
use serde::Serialize;
use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};

#[derive(clap::Args, Debug)]
pub struct Args {
    /// Number of landings.
    #[arg(long, default_value_t = 100)]
    runs: usize,
    /// Master seed (integer): run i's gust and recorder-noise seeds derive from it and i.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Worker threads (default: all cores).
    #[arg(long, value_name = "N")]
    jobs: Option<usize>,
    /// Runway surface: dry, wet or snow-ice (overrides a scenario file's surface).
    #[arg(long, value_enum)]
    surface: Option<SurfaceArg>,
    /// Crosswind profile (from the right): none, steady, gusting, ramp.
    #[arg(long, value_enum)]
    crosswind: Option<CrosswindArg>,
    /// Add seeded white noise to every recorded FDR parameter.
    #[arg(long)]
    noise: bool,
    /// Exact recorder: no quantisation to the FDR resolutions.
    #[arg(long)]
    exact: bool,
    /// Rigid-body integration rate of the simulator, hertz (default: the scenario's, 100 Hz).
    #[arg(long, value_name = "HZ")]
    step_rate: Option<f64>,
    /// Wheel and antiskid sub-steps per rigid-body step (default: the scenario's, 3;
    /// 1 = single-rate RK4, with --step-rate 1000 the step study's reference).
    #[arg(long, value_name = "N")]
    wheel_substeps: Option<u32>,
    /// Runge-Kutta method of the multirate rigid body (default: the scenario's, rk2).
    #[arg(long, value_enum)]
    rigid_body_integrator: Option<IntegratorArg>,
    /// Fly a stabilised 3 deg approach from 400 ft instead of the thesis's start on the runway.
    #[arg(long)]
    approach: bool,
    /// The estimator's aircraft TOML file (default: the shipped light twin-jet).
    #[arg(long, value_name = "FILE")]
    aircraft: Option<PathBuf>,
    /// The simulated aircraft's own data file (default: sim/aircraft/bizjet-truth.toml).
    #[arg(long, value_name = "FILE")]
    truth: Option<PathBuf>,
    /// Scenario TOML file (`[runway]`, optional `[landing]` overrides).
    #[arg(long, value_name = "FILE")]
    scenario: Option<PathBuf>,
    /// Write one summary row per run to this CSV file.
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
    /// Write every run's full summary to this JSON file (an array in run order).
    #[arg(long, value_name = "FILE")]
    json: Option<PathBuf>,
    /// No progress bar.
    #[arg(long)]
    quiet: bool,
}

/// `--rigid-body-integrator`.
#[derive(clap::ValueEnum, Clone, Copy, Debug)]
enum IntegratorArg {
    Rk2,
    Rk3,
    Rk4,
}

impl IntegratorArg {
    fn method(self) -> RigidBodyIntegrator {
        match self {
            Self::Rk2 => RigidBodyIntegrator::Rk2,
            Self::Rk3 => RigidBodyIntegrator::Rk3,
            Self::Rk4 => RigidBodyIntegrator::Rk4,
        }
    }
}

/// One CSV row: the run's seeds and the summary's main figures (SI).
#[derive(Serialize)]
struct Row<'a> {
    index: usize,
    seed: u64,
    fdr_seed: u64,
    surface: &'a str,
    crosswind: &'a str,
    touchdown_time_s: f64,
    stop_time_s: f64,
    stopping_distance_m: f64,
    overrun: bool,
    max_lateral_deviation_m: f64,
    mu_true_mean_ground_roll: f64,
    mu_true_mean_full_braking: f64,
    mu_est_mean_ground_roll: f64,
    mu_est_mean_full_braking: f64,
    mu_est_error_full_braking: f64,
    mu_braking_est_mean_full_braking: f64,
    rwycc: Option<u8>,
    valid_estimates: usize,
}

impl<'a> From<&'a BatchRun> for Row<'a> {
    fn from(r: &'a BatchRun) -> Self {
        let s = &r.summary;
        Row {
            index: r.index,
            seed: r.seed,
            fdr_seed: r.fdr_seed,
            surface: &s.surface,
            crosswind: &s.crosswind,
            touchdown_time_s: s.touchdown_time_s,
            stop_time_s: s.stop_time_s,
            stopping_distance_m: s.stopping_distance_m,
            overrun: s.overrun,
            max_lateral_deviation_m: s.max_lateral_deviation_m,
            mu_true_mean_ground_roll: s.mu_true_mean_ground_roll,
            mu_true_mean_full_braking: s.mu_true_mean_full_braking,
            mu_est_mean_ground_roll: s.mu_est_mean_ground_roll,
            mu_est_mean_full_braking: s.mu_est_mean_full_braking,
            mu_est_error_full_braking: s.mu_est_error_full_braking,
            mu_braking_est_mean_full_braking: s.mu_braking_est_mean_full_braking,
            rwycc: s.braking_action.as_ref().map(|b| b.rwycc),
            valid_estimates: s.valid_estimates,
        }
    }
}

fn write_csv(path: &Path, runs: &[BatchRun]) -> Result<(), String> {
    let err = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
    let mut w = ::csv::Writer::from_path(path).map_err(|e| err(&e))?;
    for r in runs {
        w.serialize(Row::from(r)).map_err(|e| err(&e))?;
    }
    w.flush().map_err(|e| err(&e))
}

fn write_json(path: &Path, runs: &[BatchRun]) -> Result<(), String> {
    let err = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
    let file = std::fs::File::create(path).map_err(|e| err(&e))?;
    let mut w = std::io::BufWriter::new(file);
    serde_json::to_writer_pretty(&mut w, runs).map_err(|e| err(&e))?;
    w.flush().map_err(|e| err(&e))
}

/// Mean and sample standard deviation of the finite values, with their count.
fn stats(v: impl Iterator<Item = f64>) -> (f64, f64, usize) {
    let v: Vec<f64> = v.filter(|x| x.is_finite()).collect();
    let n = v.len();
    if n == 0 {
        return (f64::NAN, f64::NAN, 0);
    }
    let m = v.iter().sum::<f64>() / n as f64;
    let var = if n > 1 {
        v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (n - 1) as f64
    } else {
        0.0
    };
    (m, var.sqrt(), n)
}

/// Run `runway-mu batch`.
pub fn run(a: Args) -> Result<(), String> {
    if a.runs == 0 {
        return Err("--runs 0: must be at least 1".into());
    }
    let aircraft = match &a.aircraft {
        Some(p) => Aircraft::from_file(p).map_err(|e| e.to_string())?,
        None => Aircraft::default_bizjet(),
    };
    let mut scenario = match &a.scenario {
        Some(p) => Scenario::from_file(p, None).map_err(|e| e.to_string())?,
        None => Scenario::thesis(Surface::dry()),
    };
    if let Some(s) = a.surface {
        scenario.runway.surface = Surface::builtin(s.name()).map_err(|e| format!("--surface: {e}"))?;
    }
    if let Some(c) = a.crosswind {
        scenario.landing.crosswind = c.profile();
    }
    if a.approach && scenario.landing.approach.is_none() {
        scenario.landing.approach = Some(Default::default());
    }
    if let Some(r) = a.step_rate {
        if !(r.is_finite() && (50.0..=20_000.0).contains(&r)) {
            return Err(format!("--step-rate {r}: must be between 50 and 20000 Hz"));
        }
        scenario.landing.step_rate_hz = r;
    }
    if let Some(n) = a.wheel_substeps {
        if !(1..=runway_friction_sim::scenario::MAX_WHEEL_SUBSTEPS).contains(&n) {
            return Err(format!(
                "--wheel-substeps {n}: must be between 1 and {}",
                runway_friction_sim::scenario::MAX_WHEEL_SUBSTEPS
            ));
        }
        scenario.landing.wheel_substeps = n;
    }
    if let Some(i) = a.rigid_body_integrator {
        scenario.landing.rigid_body_integrator = i.method();
    }
    let truth = match &a.truth {
        Some(p) => TruthAircraft::from_file(p).map_err(|e| e.to_string())?,
        None => TruthAircraft::default_bizjet(),
    };
    let mut fdr = FdrConfig::appendix_m();
    fdr.noise = a.noise;
    fdr.quantise = !a.exact;
    let options = RunOptions {
        fdr,
        keep_truth: false,
        truth,
        ..RunOptions::default()
    };
    let mut pool = rayon::ThreadPoolBuilder::new();
    if let Some(j) = a.jobs {
        if j == 0 {
            return Err("--jobs 0: must be at least 1".into());
        }
        pool = pool.num_threads(j);
    }
    let pool = pool.build().map_err(|e| format!("thread pool: {e}"))?;
    let bar = if a.quiet || !std::io::stderr().is_terminal() {
        ProgressBar::hidden()
    } else {
        let b = ProgressBar::new(a.runs as u64);
        b.set_style(
            ProgressStyle::with_template("{elapsed_precise} [{bar:40}] {pos}/{len} landings, eta {eta}")
                .map_err(|e| e.to_string())?
                .progress_chars("=> "),
        );
        b
    };
    let wall = std::time::Instant::now();
    let runs = pool
        .install(|| run_batch(&aircraft, &scenario, &options, a.runs, a.seed, &|| bar.inc(1)))
        .map_err(|e| e.to_string())?;
    let elapsed_s = wall.elapsed().as_secs_f64();
    bar.finish_and_clear();
    if let Some(p) = &a.csv {
        write_csv(p, &runs)?;
    }
    if let Some(p) = &a.json {
        write_json(p, &runs)?;
    }
    let (e_m, e_sd, e_n) = stats(runs.iter().map(|r| r.summary.mu_est_error_full_braking));
    let (d_m, d_sd, _) = stats(runs.iter().map(|r| r.summary.stopping_distance_m));
    let sim_s: f64 = runs.iter().map(|r| r.summary.stop_time_s).sum();
    let out = serde_json::json!({
        "runs": runs.len(),
        "threads": pool.current_num_threads(),
        "master_seed": a.seed,
        "wall_time_s": elapsed_s,
        "simulated_s": sim_s,
        "stopping_distance_m": { "mean": d_m, "std": d_sd },
        "mu_est_error_full_braking": { "mean": e_m, "std": e_sd, "runs": e_n },
        "overruns": runs.iter().filter(|r| r.summary.overrun).count(),
    });
    println!(
        "{}",
        serde_json::to_string_pretty(&out).map_err(|e| e.to_string())?
    );
    Ok(())
}
