//! `runway-mu estimate`: a recorder export in, a runway condition report out.
//! A thin layer over `runway_friction_ingest::estimate_file`.

use estimator::Aircraft;
use runway_friction_ingest::report::write_frames_csv;
use runway_friction_ingest::{estimate_file, EstimateOptions, Mapping};
use runway_friction_viewer::{AircraftShape, EstimateFrame, FdrFrame, LandingRecording, RunwayInfo};
use std::io::Write;
use std::path::{Path, PathBuf};

#[derive(clap::Args, Debug)]
pub struct EstimateArgs {
    /// Recorder export: wide CSV (heading block, units row), long CSV (time, parameter, value)
    /// or an .xlsx workbook; the format is detected.
    #[arg(long, value_name = "FILE")]
    pub fdr: PathBuf,
    /// Aircraft TOML file (e.g. estimator/aircraft/g650.toml).
    #[arg(long, value_name = "FILE")]
    pub aircraft: PathBuf,
    /// Mapping TOML file: columns to estimator inputs, units, encodings (docs/ingest.md).
    /// Default: FILE with its extension replaced by `.map.toml`.
    #[arg(long, value_name = "FILE")]
    pub map: Option<PathBuf>,
    /// Write the JSON report (schema runway-friction-report v2, docs/ingest.md) here.
    #[arg(long, value_name = "FILE")]
    pub json: Option<PathBuf>,
    /// Write a Rerun recording of the estimate (no truth) here.
    #[arg(long, value_name = "FILE")]
    pub rrd: Option<PathBuf>,
    /// Write the per-frame estimate as CSV here.
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Runway length, metres (overrides the mapping's constants).
    #[arg(long, value_name = "M")]
    pub runway_length: Option<f64>,
    /// Runway heading, degrees true (default: the mapping's, else the mean heading on the roll).
    #[arg(long, value_name = "DEG")]
    pub runway_heading: Option<f64>,
    /// Touchdown point (landing) or start of the roll (take-off) from the threshold, metres
    /// (default: the mapping's, else 1000 ft for a landing and 0 for a take-off).
    #[arg(long, value_name = "M")]
    pub touchdown_distance: Option<f64>,
    /// Estimator frame rate, hertz (default: the fastest acceleration or attitude channel).
    #[arg(long, value_name = "HZ")]
    pub frame_rate: Option<f64>,
    /// Filter window, odd number of frames (default: about one second).
    #[arg(long, value_name = "N")]
    pub filter_window: Option<usize>,
    /// Self-calibrate the aircraft model on the recording's airborne, free-roll and standing
    /// segments (the default; kept for explicitness). The approach's factors inform the
    /// ground roll's through the configuration coupling (docs/estimator.md, "Self-calibration").
    #[arg(long, conflicts_with = "no_calibrate")]
    pub calibrate: bool,
    /// Use the aircraft file as it is, without self-calibration.
    #[arg(long)]
    pub no_calibrate: bool,
    /// Also fit the accelerometer biases on the ground runs' ground speed against the
    /// integrated specific force (off by default: docs/estimator.md, "The ground speed").
    #[arg(long, conflicts_with = "no_calibrate")]
    pub ground_speed_bias: bool,
}

/// `FILE.csv` -> `FILE.map.toml`.
pub fn default_map_path(fdr: &Path) -> PathBuf {
    fdr.with_extension("map.toml")
}

fn positive(name: &str, v: Option<f64>) -> Result<(), String> {
    match v {
        Some(x) if !(x.is_finite() && x > 0.0) => Err(format!("--{name} {x}: must be a positive number")),
        _ => Ok(()),
    }
}

pub fn run(a: EstimateArgs) -> Result<(), String> {
    positive("runway-length", a.runway_length)?;
    positive("frame-rate", a.frame_rate)?;
    if let Some(d) = a.touchdown_distance {
        if !(d.is_finite() && d >= 0.0) {
            return Err(format!("--touchdown-distance {d}: must be zero or positive"));
        }
    }
    if let Some(h) = a.runway_heading {
        if !h.is_finite() {
            return Err(format!("--runway-heading {h}: must be a number of degrees"));
        }
    }
    let aircraft = Aircraft::from_file(&a.aircraft).map_err(|e| e.to_string())?;
    let map_path = a.map.clone().unwrap_or_else(|| default_map_path(&a.fdr));
    if !map_path.is_file() {
        return Err(format!(
            "mapping file {} not found: pass --map FILE (format in docs/ingest.md)",
            map_path.display()
        ));
    }
    let mapping = Mapping::from_file(&map_path).map_err(|e| e.to_string())?;
    let options = EstimateOptions {
        frame_rate_hz: a.frame_rate,
        runway_length_m: a.runway_length,
        runway_heading_true_deg: a.runway_heading,
        touchdown_distance_m: a.touchdown_distance,
        filter_window: a.filter_window,
        calibrate: !a.no_calibrate,
        ground_speed_bias: a.ground_speed_bias,
    };
    let out = estimate_file(
        &a.fdr,
        &mapping,
        &aircraft,
        &a.aircraft.display().to_string(),
        &options,
    )
    .map_err(|e| e.to_string())?;
    // Everything computed: only now write the outputs.
    let write = |path: &PathBuf,
                 f: &dyn Fn(&mut std::io::BufWriter<std::fs::File>) -> std::io::Result<()>| {
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        }
        let file = std::fs::File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let mut w = std::io::BufWriter::new(file);
        f(&mut w)
            .and_then(|_| w.flush())
            .map_err(|e| format!("{}: {e}", path.display()))
    };
    if let Some(p) = &a.json {
        let json = serde_json::to_string_pretty(&out.report).map_err(|e| e.to_string())?;
        write(p, &|w| writeln!(w, "{json}"))?;
    }
    if let Some(p) = &a.csv {
        write(p, &|w| write_frames_csv(w, &out.frames))?;
    }
    if let Some(p) = &a.rrd {
        if let Some(dir) = p.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        }
        write_rrd(p, &aircraft, &out).map_err(|e| format!("{}: {e}", p.display()))?;
    }
    print!("{}", out.text);
    Ok(())
}

/// The estimate as a Rerun recording: the same entities as a simulated
/// landing's estimate and recorder channels, time from the first frame.
fn write_rrd(path: &Path, aircraft: &Aircraft, out: &runway_friction_ingest::Outcome) -> Result<(), String> {
    let shape = AircraftShape {
        gear_contact_body_m: aircraft.gear_contacts_from_cg().map(|c| c.to_array()),
        fuselage_length_m: aircraft.geometry.fuselage_length_m,
        wing_span_m: aircraft.geometry.wing_span_m,
    };
    let runway = RunwayInfo {
        length_m: out.report.runway.length_m.unwrap_or(3000.0),
        width_m: 45.0,
        surface: "unknown (estimated from the recording)".into(),
    };
    let mut rec =
        LandingRecording::create(path, "runway-friction", &runway, &shape).map_err(|e| e.to_string())?;
    let t0 = out.frames.first().map_or(0.0, |f| f.sample.time_s);
    for f in &out.frames {
        let s = &f.sample;
        let e = &f.estimate;
        let params = [
            (
                "fdr_long_accel_g",
                s.specific_force_body_mps2.x() / estimator::G0_MPS2,
            ),
            (
                "fdr_lat_accel_g",
                s.specific_force_body_mps2.y() / estimator::G0_MPS2,
            ),
            (
                "fdr_normal_accel_g",
                -s.specific_force_body_mps2.z() / estimator::G0_MPS2,
            ),
            ("fdr_pitch_deg", s.attitude.pitch_rad.to_degrees()),
            ("fdr_roll_deg", s.attitude.roll_rad.to_degrees()),
            ("fdr_heading_deg", s.attitude.yaw_rad.to_degrees()),
            ("fdr_ground_speed_kt", s.ground_speed_mps * 3600.0 / 1852.0),
            ("fdr_airspeed_kt", s.true_airspeed_mps * 3600.0 / 1852.0),
        ];
        let named: Vec<(&str, f64)> = params.iter().copied().filter(|(_, v)| v.is_finite()).collect();
        rec.log_fdr(&FdrFrame {
            time_s: s.time_s - t0,
            params: &named,
        })
        .map_err(|e| e.to_string())?;
        rec.log_estimate(&EstimateFrame::from_estimate(e, e.time_s - t0))
            .map_err(|e| e.to_string())?;
    }
    rec.finish().map_err(|e| e.to_string())
}
