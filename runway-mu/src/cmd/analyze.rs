//! `runway-mu analyze`: the thesis's analyses (the `runway-friction-analysis`
//! crate, docs/analysis.md). Each subcommand writes its tables (CSV and
//! Markdown), plots (PNG and SVG) and `summary.json` to `--out DIR`, and
//! prints its main table.

use super::land::{CrosswindArg, SurfaceArg};
use estimator::Aircraft;
use runway_friction_analysis::estimation::{self, EstimationConfig};
use runway_friction_analysis::monte_carlo::{self, MonteCarloConfig};
use runway_friction_analysis::output::Written;
use runway_friction_analysis::rate_sweep::{self, RateSweepConfig};
use runway_friction_analysis::report::{self, ReportConfig};
use runway_friction_analysis::sensitivity::{self, SensitivityConfig};
use runway_friction_analysis::thesis::ThesisFigures;
use runway_friction_analysis::{Context, Offline, Param};
use runway_friction_sim::{FdrConfig, TruthAircraft};
use std::path::PathBuf;

#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(subcommand)]
    what: What,
}

#[derive(clap::Subcommand, Debug)]
enum What {
    /// True vs estimated mu per surface: no noise, white noise, each crosswind (Tables 7, 9, 11).
    Estimation(EstimationArgs),
    /// Change in average mu against recorder rate, 50 Hz to 0.5 Hz, with and without filters (Tables 12-15).
    RateSweep(RateArgs),
    /// One a priori parameter at a time, -25 % to +25 %: change, ranking, accuracy needed (Tables 17-25).
    Sensitivity(SensitivityArgs),
    /// Every a priori parameter at once, normal bounded at +-27 % (Tables 26-30).
    MonteCarlo(MonteCarloArgs),
    /// All four at their default sizes into one Markdown report with its plots.
    Report(ReportArgs),
}

#[derive(clap::Args, Debug)]
struct Common {
    /// Output directory (created).
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// Runway surfaces (repeat; default dry, wet and snow-ice).
    #[arg(long = "surface", value_enum)]
    surfaces: Vec<SurfaceArg>,
    /// Seed of the gusts and the recorder noise (and of the Monte Carlo draws).
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// The estimator's aircraft TOML file (default: the shipped light twin-jet).
    #[arg(long, value_name = "FILE")]
    aircraft: Option<PathBuf>,
    /// The simulated aircraft's own data file (default: sim/aircraft/bizjet-truth.toml).
    #[arg(long, value_name = "FILE")]
    truth: Option<PathBuf>,
    /// The thesis's figures (default: data/reference/thesis-figures.toml, compiled in).
    #[arg(long, value_name = "FILE")]
    thesis: Option<PathBuf>,
    /// Worker threads (default: all cores).
    #[arg(long, value_name = "N")]
    jobs: Option<usize>,
    /// The estimation step every analysis runs on the frames.
    #[arg(long, value_enum, default_value = "causal")]
    step: StepArg,
}

/// `--step`: which estimator turns the frames into estimates.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
enum StepArg {
    /// The real-time estimator, one step per frame (as the FMU).
    Causal,
    /// The same estimator offline, zero-phase (the window centred on every frame).
    Offline,
}

#[derive(clap::Args, Debug)]
struct EstimationArgs {
    #[command(flatten)]
    common: Common,
    /// Noise cases: every recorder noise sigma times each scale (repeat; default 1 and 2).
    #[arg(long = "noise-scale", value_name = "K", allow_negative_numbers = true)]
    noise_scales: Vec<f64>,
    /// A high-rate recorder at HZ instead of the thesis's Appendix M recorder (8 Hz).
    #[arg(long, value_name = "HZ")]
    fdr_rate: Option<f64>,
    /// No quantisation to the recorder resolutions.
    #[arg(long)]
    exact: bool,
}

#[derive(clap::Args, Debug)]
struct RateArgs {
    #[command(flatten)]
    common: Common,
    /// Recorder rates in hertz, comma separated (default 50,40,25,20,16,10,8,5,4,2,1,0.5).
    #[arg(long, value_delimiter = ',', value_name = "HZ,...")]
    rates: Vec<f64>,
    /// Add the recorder's seeded white noise at every rate.
    #[arg(long)]
    noise: bool,
}

#[derive(clap::Args, Debug)]
struct SensitivityArgs {
    #[command(flatten)]
    common: Common,
    /// Parameters (repeat; default all): CL, CD, CY, Cl, Cm, Cn, thrust, mass, alpha, beta, cg_x,
    /// cg_height, inertia, wing_area, wheelbase, main_track, aero_ref, ground_effect, thrust_incidence.
    #[arg(long = "param", value_name = "NAME")]
    params: Vec<String>,
    /// Largest error, percent.
    #[arg(
        long,
        default_value_t = 25.0,
        value_name = "PCT",
        allow_negative_numbers = true
    )]
    max_error: f64,
    /// Error steps on each side of zero.
    #[arg(long, default_value_t = 5)]
    steps: usize,
    /// Crosswind of the landings (default calm): gives sideslip and the lateral terms an effect.
    #[arg(long, value_enum, default_value = "none")]
    crosswind: CrosswindArg,
}

#[derive(clap::Args, Debug)]
struct McArgs {
    /// Monte Carlo runs (each one landing per surface).
    #[arg(long, default_value_t = 1000)]
    runs: usize,
    /// Standard deviation of each parameter's error, percent.
    #[arg(
        long,
        default_value_t = 9.0,
        value_name = "PCT",
        allow_negative_numbers = true
    )]
    sigma: f64,
    /// Bound of each parameter's error, percent (redrawn beyond it).
    #[arg(
        long,
        default_value_t = 27.0,
        value_name = "PCT",
        allow_negative_numbers = true
    )]
    bound: f64,
    /// Simulate every run's landing anew (run_landing) instead of re-estimating each surface's one landing.
    #[arg(long)]
    resimulate: bool,
}

#[derive(clap::Args, Debug)]
struct MonteCarloArgs {
    #[command(flatten)]
    common: Common,
    #[command(flatten)]
    mc: McArgs,
}

#[derive(clap::Args, Debug)]
struct ReportArgs {
    #[command(flatten)]
    common: Common,
    #[command(flatten)]
    mc: McArgs,
}

fn context(c: &Common) -> Result<(Context, ThesisFigures, Vec<String>), String> {
    // Refuse an unusable output directory before minutes of simulation.
    std::fs::create_dir_all(&c.out).map_err(|e| format!("--out {}: {e}", c.out.display()))?;
    let mut ctx = Context::default();
    if c.step == StepArg::Offline {
        ctx.step = Box::new(Offline);
    }
    if let Some(p) = &c.aircraft {
        ctx.aircraft = Aircraft::from_file(p).map_err(|e| e.to_string())?;
    }
    if let Some(p) = &c.truth {
        ctx.truth = TruthAircraft::from_file(p).map_err(|e| e.to_string())?;
    }
    let thesis = match &c.thesis {
        Some(p) => ThesisFigures::from_file(p).map_err(|e| e.to_string())?,
        None => ThesisFigures::builtin(),
    };
    let surfaces = if c.surfaces.is_empty() {
        vec!["dry".into(), "wet".into(), "snow-ice".into()]
    } else {
        c.surfaces.iter().map(|s| s.name().to_string()).collect()
    };
    Ok((ctx, thesis, surfaces))
}

fn mc_config(m: &McArgs, surfaces: &[String], seed: u64) -> Result<MonteCarloConfig, String> {
    if !(m.sigma.is_finite() && m.sigma >= 0.0) {
        return Err(format!("--sigma {}: must be zero or positive", m.sigma));
    }
    if !(m.bound.is_finite() && m.bound > 0.0 && m.bound < 100.0) {
        return Err(format!("--bound {}: must be between 0 and 100 %", m.bound));
    }
    Ok(MonteCarloConfig {
        surfaces: surfaces.to_vec(),
        runs: m.runs,
        seed,
        sigma: m.sigma / 100.0,
        bound: m.bound / 100.0,
        resimulate: m.resimulate,
        ..MonteCarloConfig::default()
    })
}

fn finish(w: &Written) {
    if let Some(t) = w.tables.first() {
        println!("{}\n\n{}", t.title, t.markdown());
    }
    for f in &w.files {
        eprintln!("wrote {}", f.display());
    }
}

fn with_pool<T>(jobs: Option<usize>, f: impl FnOnce() -> T + Send) -> Result<T, String>
where
    T: Send,
{
    let mut b = rayon::ThreadPoolBuilder::new();
    if let Some(n) = jobs {
        if n == 0 {
            return Err("--jobs 0: must be at least 1".into());
        }
        b = b.num_threads(n);
    }
    let pool = b.build().map_err(|e| format!("--jobs: {e}"))?;
    Ok(pool.install(f))
}

pub fn run(a: Args) -> Result<(), String> {
    let err = |e: runway_friction_analysis::AnalysisError| e.to_string();
    match a.what {
        What::Estimation(x) => {
            let (ctx, thesis, surfaces) = context(&x.common)?;
            let mut fdr = match x.fdr_rate {
                Some(hz) if hz.is_finite() && hz > 0.0 => FdrConfig::high_rate(hz),
                Some(hz) => return Err(format!("--fdr-rate {hz}: must be positive")),
                None => FdrConfig::appendix_m(),
            };
            fdr.quantise = !x.exact;
            if let Some(k) = x.noise_scales.iter().find(|k| !(k.is_finite() && **k >= 0.0)) {
                return Err(format!("--noise-scale {k}: must be zero or positive"));
            }
            let cfg = EstimationConfig {
                surfaces,
                seed: x.common.seed,
                fdr,
                noise_scales: if x.noise_scales.is_empty() {
                    EstimationConfig::default().noise_scales
                } else {
                    x.noise_scales
                },
                ..EstimationConfig::default()
            };
            let r = with_pool(x.common.jobs, || estimation::run(&ctx, &cfg))?.map_err(err)?;
            finish(&r.write(&x.common.out, &thesis).map_err(err)?);
        }
        What::RateSweep(x) => {
            let (ctx, thesis, surfaces) = context(&x.common)?;
            let cfg = RateSweepConfig {
                surfaces,
                seed: x.common.seed,
                rates_hz: if x.rates.is_empty() {
                    RateSweepConfig::default().rates_hz
                } else {
                    x.rates
                },
                noise: x.noise,
                ..RateSweepConfig::default()
            };
            let r = with_pool(x.common.jobs, || rate_sweep::run(&ctx, &cfg))?.map_err(err)?;
            let w = r.write(&x.common.out, &thesis).map_err(err)?;
            if let Some(t) = w.tables.get(1) {
                println!("{}\n\n{}", t.title, t.markdown());
            }
            finish(&w);
        }
        What::Sensitivity(x) => {
            let (ctx, thesis, surfaces) = context(&x.common)?;
            let params = if x.params.is_empty() {
                Param::ALL.to_vec()
            } else {
                x.params
                    .iter()
                    .map(|n| Param::from_name(n).ok_or_else(|| format!("--param {n}: unknown parameter")))
                    .collect::<Result<_, _>>()?
            };
            if !(x.max_error.is_finite() && x.max_error > 0.0 && x.max_error < 100.0) || x.steps == 0 {
                return Err(format!(
                    "--max-error {} / --steps {}: the error must be between 0 and 100 % and the steps at least 1",
                    x.max_error, x.steps
                ));
            }
            let n = x.steps as i64;
            let cfg = SensitivityConfig {
                surfaces,
                params,
                seed: x.common.seed,
                fractions: (-n..=n)
                    .map(|i| i as f64 / n as f64 * x.max_error / 100.0)
                    .collect(),
                crosswind: x.crosswind.profile(),
                ..SensitivityConfig::default()
            };
            let r = with_pool(x.common.jobs, || sensitivity::run(&ctx, &cfg))?.map_err(err)?;
            finish(&r.write(&x.common.out, &thesis).map_err(err)?);
        }
        What::MonteCarlo(x) => {
            let (ctx, thesis, surfaces) = context(&x.common)?;
            let cfg = mc_config(&x.mc, &surfaces, x.common.seed)?;
            let r = with_pool(x.common.jobs, || monte_carlo::run(&ctx, &cfg))?.map_err(err)?;
            finish(&r.write(&x.common.out, &thesis).map_err(err)?);
            eprintln!(
                "{} landings ({} runs x {} surfaces{}) estimated in {:.2} s wall on {} threads; nominal simulations {:.2} s",
                r.landings,
                r.runs,
                r.stats.len(),
                if r.resimulated { ", each simulated anew" } else { "" },
                r.landings_wall_s,
                r.threads,
                r.simulate_wall_s
            );
        }
        What::Report(x) => {
            let (ctx, thesis, surfaces) = context(&x.common)?;
            let seed = x.common.seed;
            let cfg = ReportConfig {
                estimation: EstimationConfig {
                    surfaces: surfaces.clone(),
                    seed,
                    ..EstimationConfig::default()
                },
                rate_sweep: RateSweepConfig {
                    surfaces: surfaces.clone(),
                    seed,
                    ..RateSweepConfig::default()
                },
                sensitivity: SensitivityConfig {
                    surfaces: surfaces.clone(),
                    seed,
                    ..SensitivityConfig::default()
                },
                monte_carlo: mc_config(&x.mc, &surfaces, seed)?,
            };
            let command = std::env::args()
                .enumerate()
                .map(|(i, a)| if i == 0 { "runway-mu".to_string() } else { a })
                .collect::<Vec<_>>()
                .join(" ");
            let (_, path) = with_pool(x.common.jobs, || {
                report::run(&ctx, &cfg, &thesis, &x.common.out, &command)
            })?
            .map_err(err)?;
            println!("{}", path.display());
        }
    }
    Ok(())
}
