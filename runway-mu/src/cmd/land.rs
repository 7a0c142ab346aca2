//! `runway-mu land`: simulate one landing, record its FDR, estimate friction
//! (through the packaged FMU or in-process), write the results.

use clap::ValueEnum;
use estimator::Aircraft;
use runway_friction_fmi_master::FmiVersion;
use runway_friction_sim::tyre::Surface;
use runway_friction_sim::{
    estimator_config, run_landing_with, CrosswindProfile, FdrConfig, FrictionEstimator, LandingObserver,
    RunOptions, Scenario, TruthAircraft,
};
use runway_friction_viewer::RunwayInfo;
use runway_mu::cosim::{FmuEstimator, FmuSetup};
use runway_mu::csv::{write_fdr_csv, write_fmu_inputs_csv, write_landing_csv};
use runway_mu::record::LandingRecorder;
use std::io::Write;
use std::path::PathBuf;

/// `--surface`: the built-in surfaces.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum SurfaceArg {
    Dry,
    Wet,
    #[value(name = "snow-ice")]
    SnowIce,
}

impl SurfaceArg {
    pub(crate) fn name(self) -> &'static str {
        match self {
            SurfaceArg::Dry => "dry",
            SurfaceArg::Wet => "wet",
            SurfaceArg::SnowIce => "snow-ice",
        }
    }
}

/// `--crosswind`: the named profiles (docs/simulator.md).
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum CrosswindArg {
    /// Calm.
    None,
    /// 10 kt from the right.
    Steady,
    /// 10 kt with gusts up to 5 kt.
    Gusting,
    /// 0 to 15 kt over the first 15 s.
    Ramp,
}

impl CrosswindArg {
    pub(crate) fn profile(self) -> CrosswindProfile {
        match self {
            CrosswindArg::None => CrosswindProfile::None,
            CrosswindArg::Steady => CrosswindProfile::Steady,
            CrosswindArg::Gusting => CrosswindProfile::Gusting,
            CrosswindArg::Ramp => CrosswindProfile::Ramp,
        }
    }
}

/// `--fmi-version`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum FmiVersionArg {
    #[value(name = "2")]
    Fmi2,
    #[value(name = "3")]
    Fmi3,
}

impl FmiVersionArg {
    fn version(self) -> FmiVersion {
        match self {
            FmiVersionArg::Fmi2 => FmiVersion::Fmi2,
            FmiVersionArg::Fmi3 => FmiVersion::Fmi3,
        }
    }
}

#[derive(clap::Args, Debug)]
pub struct LandArgs {
    /// Runway surface: dry, wet or snow-ice (a scenario file's surface overrides the default dry;
    /// this flag overrides the file).
    #[arg(long, value_enum)]
    surface: Option<SurfaceArg>,
    /// Crosswind profile (from the right): none, steady (10 kt), gusting (10 kt + up to 5 kt gusts),
    /// ramp (0 to 15 kt over the first 15 s).
    #[arg(long, value_enum)]
    crosswind: Option<CrosswindArg>,
    /// Add seeded white noise to every recorded FDR parameter (sigmas in docs/simulator.md).
    #[arg(long)]
    noise: bool,
    /// High-rate recorder: sample every parameter and emit frames at HZ (hertz). Default: the
    /// Appendix M parameter intervals with 8 Hz frames.
    #[arg(long, value_name = "HZ")]
    fdr_rate: Option<f64>,
    /// Exact recorder: no quantisation to the FDR resolutions (noise-free algorithm checks).
    #[arg(long)]
    exact: bool,
    /// Record the radio height of the aerodynamic reference point (for ground effect); by default
    /// the estimator uses the on-ground height its gear geometry gives.
    #[arg(long)]
    record_height: bool,
    /// Seed (integer) of the FDR noise and the crosswind gusts.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Integration rate of the simulator, hertz.
    #[arg(long, value_name = "HZ")]
    step_rate: Option<f64>,
    /// Fly a stabilised 3 deg approach from 400 ft (autopilot, flare) instead of the thesis's
    /// start on the runway; the scenario's `[landing.approach]` table refines it.
    #[arg(long)]
    approach: bool,
    /// With an approach: free roll from touchdown to the brake application, seconds.
    #[arg(long, value_name = "S", requires = "approach")]
    free_roll: Option<f64>,
    /// Write truth + FDR + estimate time histories to this CSV file (one row per simulator step,
    /// see --csv-every).
    #[arg(long, value_name = "FILE")]
    csv: Option<PathBuf>,
    /// Write one CSV row every N simulator steps.
    #[arg(long, value_name = "N", default_value_t = 1)]
    csv_every: usize,
    /// Write the recorder frames alone (recorded units) to this CSV file.
    #[arg(long, value_name = "FILE")]
    fdr_csv: Option<PathBuf>,
    /// Write the summary JSON to this file (it is always printed on stdout).
    #[arg(long, value_name = "FILE")]
    json: Option<PathBuf>,
    /// The estimator's aircraft TOML file (default: the shipped light twin-jet,
    /// estimator/aircraft/bizjet.toml), an approximation of the simulated aircraft.
    #[arg(long, value_name = "FILE")]
    aircraft: Option<PathBuf>,
    /// The simulated aircraft's own data file: aerodynamic tables, engines,
    /// mass and gear (default: sim/aircraft/bizjet-truth.toml, the airplane
    /// the shipped estimator file approximates).
    #[arg(long, value_name = "FILE")]
    truth: Option<PathBuf>,
    /// Scenario TOML file: `[runway]` length_m, width_m, heading_deg, gradient_percent, elevation_m,
    /// surface (name or table) and optional `[landing]` overrides.
    #[arg(long, value_name = "FILE")]
    scenario: Option<PathBuf>,
    /// No progress lines on stderr.
    #[arg(long)]
    quiet: bool,
    /// Estimator FMU to co-simulate with (default: the one `cargo xtask fmu`
    /// built, target/fmu/RunwayFriction.fmu, or RunwayFriction-fmi3.fmu with
    /// --fmi-version 3).
    #[arg(long, value_name = "FILE")]
    fmu: Option<PathBuf>,
    /// FMI version of the FMU: 2 or 3 (default: what the --fmu file's model
    /// description declares, else 2).
    #[arg(long, value_enum)]
    fmi_version: Option<FmiVersionArg>,
    /// Run the estimator library in-process instead of through an FMU.
    #[arg(long, conflicts_with = "fmu")]
    in_process: bool,
    /// FMU path only (not with --in-process): set the FMU's parameter online_calibration, which
    /// calibrates the aircraft model on this flight in real time (fit on the approach and the free
    /// roll, frozen at brake application, the ground-roll factors applied to the braking estimate),
    /// and put the calibration state and the approach and ground-roll factors (value, sigma,
    /// status) in the summary JSON under "online_calibration". Most useful with --approach. The
    /// FMU's runway_pressure_altitude is set to the scenario's field pressure altitude, so the
    /// approach rows have heights (the simulator's recorder has no radio height).
    #[arg(long)]
    online_calibration: bool,
    /// Write a Rerun recording (.rrd) of truth vs estimate; open it with `rerun FILE`.
    #[arg(long, value_name = "FILE")]
    rrd: Option<PathBuf>,
    /// Logging rate of the truth in the recording (Hz).
    #[arg(long, value_name = "HZ", default_value_t = 100.0)]
    rrd_rate: f64,
    /// Write the recorder frames as the FMU's inputs (SI, FMU variable names),
    /// for replaying the landing in another FMI tool.
    #[arg(long, value_name = "FILE")]
    fmu_inputs_csv: Option<PathBuf>,
    /// Write the landing as an accident-docket-style CSV (multi-rate Appendix M channels with
    /// per-channel offsets, g and degrees, heading block, discretes as words) and its mapping
    /// file beside it (FILE with the extension .map.toml), for `runway-mu estimate`.
    #[arg(long, value_name = "FILE")]
    docket_csv: Option<PathBuf>,
}

/// Run `runway-mu land`.
pub fn run(a: LandArgs) -> Result<(), String> {
    let aircraft = match &a.aircraft {
        Some(p) => Aircraft::from_file(p).map_err(|e| e.to_string())?,
        None => Aircraft::default_bizjet(),
    };
    let flag_surface = match a.surface {
        Some(s) => Some(Surface::builtin(s.name()).map_err(|e| format!("--surface: {e}"))?),
        None => None,
    };
    let mut scenario = match &a.scenario {
        Some(p) => Scenario::from_file(p, None).map_err(|e| e.to_string())?,
        None => Scenario::thesis(Surface::dry()),
    };
    if let Some(s) = flag_surface {
        scenario.runway.surface = s;
    }
    if let Some(c) = a.crosswind {
        scenario.landing.crosswind = c.profile();
    }
    if a.approach && scenario.landing.approach.is_none() {
        scenario.landing.approach = Some(Default::default());
    }
    if let (Some(s), Some(ap)) = (a.free_roll, scenario.landing.approach.as_mut()) {
        if !(s.is_finite() && s >= 0.0) {
            return Err(format!("--free-roll {s}: must be zero or positive seconds"));
        }
        ap.free_roll_s = s;
    }
    if let Some(r) = a.step_rate {
        if !(r.is_finite() && (50.0..=20_000.0).contains(&r)) {
            return Err(format!("--step-rate {r}: must be between 50 and 20000 Hz"));
        }
        scenario.landing.step_rate_hz = r;
    }
    let mut fdr = match a.fdr_rate {
        Some(hz) => {
            if !(hz.is_finite() && hz > 0.0 && hz <= scenario.landing.step_rate_hz) {
                return Err(format!(
                    "--fdr-rate {hz}: must be positive and at most the step rate ({} Hz)",
                    scenario.landing.step_rate_hz
                ));
            }
            FdrConfig::high_rate(hz)
        }
        None => FdrConfig::appendix_m(),
    };
    fdr.noise = a.noise;
    fdr.quantise = !a.exact;
    fdr.seed = a.seed;
    fdr.record_aero_height = a.record_height;
    let keep_truth = a.csv.is_some() || a.docket_csv.is_some();
    let truth = match &a.truth {
        Some(p) => TruthAircraft::from_file(p).map_err(|e| e.to_string())?,
        None => {
            if a.aircraft.is_some() && !a.quiet {
                eprintln!(
                    "runway-mu: simulating the shipped aircraft ({}); pass --truth FILE for another airplane",
                    runway_friction_sim::truth::DEFAULT_TRUTH_ORIGIN
                );
            }
            TruthAircraft::default_bizjet()
        }
    };
    let options = RunOptions {
        fdr,
        seed: a.seed,
        keep_truth,
        truth,
        ..RunOptions::default()
    };
    let quiet = a.quiet;
    let version = match (a.fmi_version, &a.fmu) {
        (Some(v), _) => v.version(),
        (None, Some(p)) => runway_friction_fmi_master::fmi_version_of(p).map_err(|e| e.to_string())?,
        (None, None) => FmiVersion::Fmi2,
    };
    if !(a.rrd_rate.is_finite() && a.rrd_rate > 0.0) {
        return Err(format!("--rrd-rate {}: must be positive", a.rrd_rate));
    }
    if a.online_calibration && a.in_process {
        return Err(
            "--online-calibration runs inside the estimator FMU (its parameter online_calibration): it cannot be combined with --in-process"
                .into(),
        );
    }
    let est_cfg = estimator_config(&aircraft, &scenario, &options).map_err(|e| e.to_string())?;
    let mut in_process = None;
    let mut fmu = None;
    if a.in_process {
        in_process = Some(estimator::Estimator::new(aircraft.clone(), est_cfg).map_err(|e| e.to_string())?);
    } else {
        let path = a.fmu.clone().unwrap_or_else(|| default_fmu(version));
        if !path.is_file() {
            return Err(format!(
                "FMU {} not found: build it with `cargo xtask fmu`, pass --fmu FILE, or use --in-process",
                path.display()
            ));
        }
        let aircraft_file = match &a.aircraft {
            Some(p) => Some(std::path::absolute(p).map_err(|e| format!("{}: {e}", p.display()))?),
            None => None,
        };
        let setup = FmuSetup {
            aircraft_file: aircraft_file.as_deref(),
            online_calibration: a.online_calibration,
            // The simulator's recorder has no radio height: the real-time
            // calibrator's approach rows take their heights from the
            // runway's pressure altitude, which the scenario knows (as an
            // operator knows the field elevation and the QNH).
            runway_pressure_altitude_m: a.online_calibration.then_some(scenario.runway.elevation_m),
        };
        fmu = Some(
            FmuEstimator::load_with(&path, version, &est_cfg, &setup, 0.0)
                .map_err(|e| format!("loading the estimator FMU: {e}"))?,
        );
    }
    let estimator: &mut dyn FrictionEstimator = match (&mut in_process, &mut fmu) {
        (Some(e), _) => e,
        (None, Some(f)) => f,
        (None, None) => return Err("no estimator was set up".into()),
    };
    if !quiet {
        eprintln!("runway-mu: estimator: {}", estimator.describe());
    }
    let mut recorder = match &a.rrd {
        Some(p) => Some(
            LandingRecorder::create(
                p,
                &aircraft,
                RunwayInfo {
                    length_m: scenario.runway.length_m,
                    width_m: scenario.runway.width_m,
                    surface: scenario.runway.surface.name.clone(),
                },
                scenario.landing.step_rate_hz,
                a.rrd_rate,
            )
            .map_err(|e| e.to_string())?,
        ),
        None => None,
    };
    let run = run_landing_with(
        &aircraft,
        &scenario,
        &options,
        estimator,
        recorder.as_mut().map(|r| r as &mut dyn LandingObserver),
        |t| {
            if !quiet {
                eprintln!(
                    "runway-mu: t = {:5.1} s, ground speed {:5.1} kt, x = {:6.1} m, mu_true {:.3}",
                    t.time_s,
                    t.ground_speed_mps / runway_friction_sim::wind::KT_TO_MPS,
                    t.position_runway_m.x(),
                    t.mu_true
                );
            }
        },
    );
    // Close the recording whatever happened, so what was logged is readable.
    let closed = recorder.map(|r| r.finish()).transpose();
    let result = run.map_err(|e| {
        let e = e.to_string();
        match (&a.aircraft, e.starts_with("aircraft ")) {
            (Some(p), true) => format!("aircraft file {}: {}", p.display(), &e["aircraft ".len()..]),
            _ => e,
        }
    })?;
    closed.map_err(|e| e.to_string())?;
    let write_file =
        |path: &PathBuf, f: &dyn Fn(&mut std::io::BufWriter<std::fs::File>) -> std::io::Result<()>| {
            let file = std::fs::File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
            let mut w = std::io::BufWriter::new(file);
            f(&mut w)
                .and_then(|_| w.flush())
                .map_err(|e| format!("{}: {e}", path.display()))
        };
    if let Some(p) = &a.csv {
        write_file(p, &|w| {
            write_landing_csv(w, &result.truth, &result.frames, &result.estimates, a.csv_every)
        })?;
    }
    if let Some(p) = &a.fdr_csv {
        write_file(p, &|w| write_fdr_csv(w, &result.frames))?;
    }
    if let Some(p) = &a.fmu_inputs_csv {
        write_file(p, &|w| write_fmu_inputs_csv(w, &result.frames))?;
    }
    if let Some(p) = &a.docket_csv {
        let what = format!("simulated landing, surface {}", scenario.runway.surface.name);
        write_file(p, &|w| {
            runway_friction_sim::docket::write_docket_csv(w, &result.truth, &aircraft, &options.fdr, &what)
        })?;
        let map = runway_friction_sim::docket::mapping_toml(&aircraft);
        write_file(&p.with_extension("map.toml"), &|w| write!(w, "{map}"))?;
    }
    let mut summary = serde_json::to_value(&result.summary).map_err(|e| e.to_string())?;
    if let (Some(c), serde_json::Value::Object(m)) =
        (fmu.as_ref().and_then(|f| f.calibration()), &mut summary)
    {
        let mut j = c.to_json();
        let s = &result.summary;
        let (long, brk) = c.uncalibrated_mean(s.full_braking_start_s, s.full_braking_end_s);
        let (roll, _) = c.uncalibrated_mean(s.touchdown_time_s, s.stop_time_s);
        if let serde_json::Value::Object(o) = &mut j {
            // The summary's mu_est_* are the calibrated estimate; these the
            // same means with the aircraft file as it is.
            for (k, v) in [
                ("mu_est_uncalibrated_mean_ground_roll", roll),
                ("mu_est_uncalibrated_mean_full_braking", long),
                ("mu_braking_est_uncalibrated_mean_full_braking", brk),
            ] {
                o.insert(
                    k.into(),
                    serde_json::Number::from_f64(v).map_or(serde_json::Value::Null, Into::into),
                );
            }
        }
        m.insert("online_calibration".into(), j);
    }
    let json = serde_json::to_string_pretty(&summary).map_err(|e| e.to_string())?;
    if let Some(p) = &a.json {
        write_file(p, &|w| writeln!(w, "{json}"))?;
    }
    println!("{json}");
    if !quiet {
        for (what, p) in [
            ("summary", &a.json),
            ("time histories", &a.csv),
            ("recording", &a.rrd),
        ] {
            if let Some(p) = p {
                eprintln!("runway-mu: {what} written to {}", p.display());
            }
        }
        if let Some(p) = &a.rrd {
            eprintln!("runway-mu: open the recording with `rerun {}`", p.display());
        }
    }
    Ok(())
}

/// The FMU `cargo xtask fmu` writes: `$CARGO_TARGET_DIR/fmu/` or the
/// workspace's `target/fmu/`.
fn default_fmu(version: FmiVersion) -> PathBuf {
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../target")));
    let file = match version {
        FmiVersion::Fmi2 => "RunwayFriction.fmu",
        FmiVersion::Fmi3 => "RunwayFriction-fmi3.fmu",
    };
    target.join("fmu").join(file)
}
