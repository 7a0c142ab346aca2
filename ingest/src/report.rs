//! The runway condition report: per event, per runway third, the braking
//! coefficient, its one-sigma, the friction-limited share and the code.
//!
//! JSON schema: docs/ingest.md ("The report"); [`SCHEMA`] and
//! [`SCHEMA_VERSION`] identify it, and any change of meaning bumps the version.

use crate::assemble::{assemble, Assembled, FrameOptions, InputSource, STALE_INPUT};
use crate::events::{self, Event, EventKind};
use crate::mapping::Mapping;
use crate::reader::{self, Recording};
use crate::units::Quantity;
use crate::IngestError;
use estimator::friction_limited::{self as fl, Evidence};
use estimator::rcam;
use estimator::uncertainty::{mean_sigma, Mu};
use estimator::{estimate_offline, Aircraft, Estimate, EstimatorConfig, FdrSample, RunwayOrientation};
use serde::Serialize;
use std::path::Path;

pub const SCHEMA: &str = "runway-friction-report";
/// 2: adds `calibration` (self-calibration of the aircraft model, issue 9;
/// its `airborne_factors` and each factor's `applied_to` are additive).
pub const SCHEMA_VERSION: u32 = 2;

/// Default touchdown point of a landing from the threshold: the standard
/// 1000 ft aiming point.
pub const DEFAULT_TOUCHDOWN_DISTANCE_M: f64 = 304.8;
pub use fl::DEFAULT_MAX_BRAKE_PRESSURE_PA;
/// Share of friction-limited frames above which a third's figure is a
/// measurement of the runway rather than a lower bound.
pub const MEASURED_SHARE: f64 = 0.5;
/// Speed band of the low-speed rolling-resistance figure (5 to 30 kt).
pub const LOW_SPEED_BAND_MPS: (f64, f64) = (2.57, 15.43);

/// Caller's settings over the mapping's.
#[derive(Clone, Debug)]
pub struct EstimateOptions {
    pub frame_rate_hz: Option<f64>,
    pub runway_length_m: Option<f64>,
    pub runway_heading_true_deg: Option<f64>,
    pub touchdown_distance_m: Option<f64>,
    /// Odd filter length; default spans about one second.
    pub filter_window: Option<usize>,
    /// Self-calibrate the aircraft model on the recording's own airborne,
    /// free-roll and standing segments (default true; `runway-mu estimate
    /// --no-calibrate` turns it off). Where no factor is identified (no
    /// segment, or none that narrows the file's declared uncertainty) the
    /// a priori estimate is reported, and the report says so. The factors
    /// are per configuration, coupled: the approach's inform the ground
    /// roll's as far as a file's error carries over between them
    /// (docs/estimator.md, "Self-calibration").
    pub calibrate: bool,
    /// Fit the accelerometer biases on the ground speed's change against
    /// the integrated specific force as well (`runway-mu estimate
    /// --ground-speed-bias`; default false: `CalibrationConfig::use_ground_speed`,
    /// docs/estimator.md "The ground speed").
    pub ground_speed_bias: bool,
}

impl Default for EstimateOptions {
    fn default() -> Self {
        Self {
            frame_rate_hz: None,
            runway_length_m: None,
            runway_heading_true_deg: None,
            touchdown_distance_m: None,
            filter_window: None,
            calibrate: true,
            ground_speed_bias: false,
        }
    }
}

/// One calibration factor in the report.
#[derive(Clone, Debug, Serialize)]
pub struct FactorReport {
    pub name: &'static str,
    /// "identified", "at_bound" or "prior_kept".
    pub status: estimator::calibrate::FactorStatus,
    /// The value applied (the a priori value when the prior is kept).
    pub value: f64,
    /// Posterior one sigma (the prior's when the prior is kept).
    pub sigma: Option<f64>,
    pub a_priori: f64,
    /// Prior one sigma: the aircraft file's declared uncertainty.
    pub prior_sigma: f64,
    pub bounds: [f64; 2],
    /// Why the prior was kept, the factor bounded, or only a combination
    /// with another factor identified.
    pub reason: Option<String>,
    pub segments: Vec<&'static str>,
    pub frames: usize,
    /// Where the value is used: "ground roll" (every frame of the
    /// calibrated estimate) or "approach (reported, not applied)".
    pub applied_to: &'static str,
}

#[derive(Clone, Debug, Serialize)]
pub struct SegmentReport {
    pub kind: &'static str,
    pub start_time_s: f64,
    pub end_time_s: f64,
    pub frames: usize,
}

/// The self-calibration (docs/estimator.md, "Self-calibration").
#[derive(Clone, Debug, Serialize)]
pub struct CalibrationReport {
    /// Whether the estimate in this report used the calibrated model.
    pub applied: bool,
    pub segments: Vec<SegmentReport>,
    /// The factors applied to the ground roll: the ground configuration's
    /// lift, drag and spoiler drag (from the free roll), the thrust scales
    /// and accelerometer biases (configuration-independent, from every
    /// segment).
    pub factors: Vec<FactorReport>,
    /// The approach configuration's own lift, drag, thrust and trim
    /// (airborne segments): reported (a file that is off shows here), not
    /// applied to the ground roll.
    pub airborne_factors: Vec<FactorReport>,
    pub condition_number: Option<f64>,
    pub residual_rms: Vec<(String, f64)>,
    pub limits: estimator::calibrate::CalibrationLimits,
    pub notes: Vec<String>,
    /// Full posterior covariance of the factors (`factors` order), which
    /// the calibrated `mu_sigma` carries in place of the aircraft file's
    /// lift, drag, thrust and bias fractions.
    pub covariance: Vec<Vec<f64>>,
}

const GROUND_ROLL: &str = "ground roll";
const APPROACH: &str = "approach (reported, not applied)";

fn factor_report(f: &estimator::calibrate::FactorResult, applied_to: &'static str) -> FactorReport {
    FactorReport {
        name: f.name,
        status: f.status,
        value: f.value,
        sigma: f.sigma,
        a_priori: f.a_priori,
        prior_sigma: f.prior_sigma,
        bounds: f.bounds,
        reason: f.reason.clone(),
        segments: f.segments.iter().map(|s| s.name()).collect(),
        frames: f.frames,
        applied_to,
    }
}

fn calibration_report(c: &estimator::calibrate::Calibration, applied: bool) -> CalibrationReport {
    CalibrationReport {
        applied,
        segments: c
            .segments
            .iter()
            .map(|s| SegmentReport {
                kind: s.kind.name(),
                start_time_s: s.start_time_s,
                end_time_s: s.end_time_s,
                frames: s.frames(),
            })
            .collect(),
        factors: c.factors.iter().map(|f| factor_report(f, GROUND_ROLL)).collect(),
        airborne_factors: c
            .airborne_factors
            .iter()
            .map(|f| factor_report(f, APPROACH))
            .collect(),
        condition_number: c.condition_number.is_finite().then_some(c.condition_number),
        residual_rms: c.residual_rms.clone(),
        limits: estimator::calibrate::CalibrationLimits::default(),
        notes: c.notes.clone(),
        covariance: c.covariance.clone(),
    }
}

#[derive(Clone, Debug, Serialize)]
pub struct FileInfo {
    pub path: String,
    pub format: String,
    pub heading: Vec<String>,
    pub data_rows: usize,
    pub time_span_s: [f64; 2],
    pub mapping: String,
}

#[derive(Clone, Debug, Serialize)]
pub struct AircraftInfo {
    pub name: String,
    pub file: String,
}

#[derive(Clone, Debug, Serialize)]
pub struct RunwayInfo {
    pub name: Option<String>,
    pub heading_true_deg: f64,
    pub heading_source: String,
    pub length_m: Option<f64>,
    /// How the thirds are laid out.
    pub thirds: String,
}

#[derive(Clone, Debug, Serialize)]
pub struct FrameInfo {
    pub rate_hz: f64,
    pub rate_source: String,
    pub count: usize,
    pub valid: usize,
    pub stale: usize,
    pub filter_window_samples: usize,
    /// Status bit the importer adds for a stale input channel.
    pub stale_status_bit: u32,
}

#[derive(Clone, Debug, Serialize)]
pub struct ThirdReport {
    /// "A" (first third from the threshold), "B", "C".
    pub section: &'static str,
    pub from_m: f64,
    pub to_m: f64,
    pub frames: usize,
    pub valid_frames: usize,
    pub mu_braking_mean: Option<f64>,
    /// One-sigma of the mean over the third's valid frames
    /// (`estimator::uncertainty::mean_sigma`): the correlated part, which
    /// is the same in every frame, in full, and the recorder noise averaged
    /// down over the effective number of independent frames;
    /// `sqrt(correlated^2 + noise^2)`.
    pub mu_braking_sigma: Option<f64>,
    /// The two parts of `mu_braking_sigma`.
    pub mu_braking_sigma_correlated: Option<f64>,
    pub mu_braking_sigma_noise: Option<f64>,
    /// Effective number of independent frames of the smoothed noise, `N_eff`.
    pub mu_braking_effective_frames: Option<f64>,
    /// The frames' standard deviation (noise and the runway's own variation
    /// along the third), for information: not part of the sigma.
    pub mu_braking_scatter: Option<f64>,
    pub friction_limited_share: Option<f64>,
    pub friction_limited_evidence: Evidence,
    /// "friction_limited" (measures the runway), "lower_bound" (friction
    /// used), "no_braking" or "no_data".
    pub figure: &'static str,
    pub rwycc: Option<u8>,
    pub braking_action: Option<String>,
    pub near_code_boundary: bool,
}

#[derive(Clone, Debug, Serialize)]
pub struct LowSpeed {
    pub band_kt: [f64; 2],
    pub frames: usize,
    /// Total longitudinal tyre force over total normal load.
    pub mu_longitudinal_mean: f64,
    pub mu_longitudinal_sigma: f64,
}

#[derive(Clone, Debug, Serialize)]
pub struct EventReport {
    pub index: usize,
    pub kind: EventKind,
    pub start_time_s: f64,
    pub end_time_s: f64,
    pub touchdown_time_s: Option<f64>,
    pub lift_off_time_s: Option<f64>,
    /// Touchdown point (landing) or start of roll, from the threshold.
    pub start_distance_m: f64,
    pub start_distance_source: String,
    pub roll_distance_m: f64,
    pub max_ground_speed_kt: f64,
    pub thirds: Vec<ThirdReport>,
    /// Codes per third, "5/4/4" style ("-" where none).
    pub rwycc_by_third: String,
    pub low_speed: Option<LowSpeed>,
}

#[derive(Clone, Debug, Serialize)]
pub struct Rules {
    pub friction_limited: String,
    pub rcam_table: Vec<(f64, u8, &'static str)>,
    pub rcam_source: &'static str,
    pub rcam_boundary_uncertainty: f64,
    pub measured_share: f64,
}

/// The report (JSON schema: docs/ingest.md).
#[derive(Clone, Debug, Serialize)]
pub struct Report {
    pub schema: &'static str,
    pub schema_version: u32,
    pub generated_by: String,
    pub file: FileInfo,
    pub aircraft: AircraftInfo,
    pub runway: RunwayInfo,
    pub frames: FrameInfo,
    pub inputs: Vec<InputSource>,
    pub assumptions: Vec<String>,
    pub events: Vec<EventReport>,
    /// The self-calibration; absent unless `calibrate`.
    pub calibration: Option<CalibrationReport>,
    pub rules: Rules,
}

/// One frame of the estimate, for the CSV and the recording.
#[derive(Clone, Debug)]
pub struct FrameOut {
    pub sample: FdrSample,
    pub estimate: Estimate,
    pub friction_limited: bool,
    pub event: Option<usize>,
    pub third: Option<usize>,
    pub runway_x_m: Option<f64>,
}

/// Everything [`estimate_file`] produces.
pub struct Outcome {
    pub report: Report,
    pub frames: Vec<FrameOut>,
    pub text: String,
}

/// Read, map, resample, estimate and report one file.
pub fn estimate_file(
    path: &Path,
    mapping: &Mapping,
    aircraft: &Aircraft,
    aircraft_origin: &str,
    options: &EstimateOptions,
) -> Result<Outcome, IngestError> {
    let rec = reader::read(path, mapping)?;
    estimate_recording(&rec, mapping, aircraft, aircraft_origin, options)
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

/// The same from an already-read recording.
pub fn estimate_recording(
    rec: &Recording,
    map: &Mapping,
    aircraft: &Aircraft,
    aircraft_origin: &str,
    options: &EstimateOptions,
) -> Result<Outcome, IngestError> {
    let heading_opt = options.runway_heading_true_deg.map(f64::to_radians);
    let asm = assemble(
        rec,
        map,
        aircraft,
        &FrameOptions {
            frame_rate_hz: options.frame_rate_hz,
            runway_heading_true_rad: heading_opt,
            runway_gradient_rad: 0.0,
        },
    )?;
    let Assembled {
        frame_interval_s: dt,
        ref samples,
        ..
    } = asm;
    let mut assumptions = asm.assumptions.clone();
    // A frame-based recording that repeats a slow parameter's last sample
    // in every frame (a zero-order hold) lags by half its interval: undone
    // here (estimator::held). Channels the assembly interpolated on their
    // own time stamps change every frame and are untouched.
    let (unheld, held) = estimator::held::reconstruct_held(samples);
    let samples = &unheld;
    let restored: Vec<String> = held
        .iter()
        .filter(|c| c.frames_changed > 0)
        .map(|c| format!("{} (every {} frames)", c.name, c.interval_frames))
        .collect();
    if !restored.is_empty() {
        assumptions.push(format!(
            "held slow parameters interpolated between their samples (a zero-order hold lags by half an interval): {}",
            restored.join(", ")
        ));
    }
    let n = samples.len();
    let gs: Vec<f64> = samples.iter().map(|s| s.ground_speed_mps).collect();
    let times: Vec<f64> = samples.iter().map(|s| s.time_s).collect();
    let found = events::find(&times, &asm.main_on_ground, &gs);

    // Runway heading: given, or the mean true heading over the fast part of the rolls.
    let (heading_rad, heading_source) = match asm.runway_heading_rad {
        Some(h) => (h, "given".to_string()),
        None => {
            let (mut s, mut c) = (0.0, 0.0);
            for e in &found {
                for k in e.first..=e.last {
                    if gs[k] > events::RUN_MIN_MPS {
                        s += samples[k].attitude.yaw_rad.sin();
                        c += samples[k].attitude.yaw_rad.cos();
                    }
                }
            }
            if s == 0.0 && c == 0.0 {
                (
                    samples.first().map_or(0.0, |s| s.attitude.yaw_rad),
                    "derived: the first frame's heading (no ground roll found)".into(),
                )
            } else {
                (
                    s.atan2(c).rem_euclid(std::f64::consts::TAU),
                    "derived: mean true heading on the ground rolls above 30 kt".into(),
                )
            }
        }
    };
    // The brakes' maximum pressure, for the friction-limited decision.
    let max_bp = map.constant(
        "max_brake_pressure",
        &map.constants.max_brake_pressure,
        Quantity::Pressure,
    )?;
    if max_bp.is_none() && samples.iter().any(|s| s.brake_pressure_pa.is_some()) {
        assumptions.push(format!(
            "maximum brake pressure {:.0} psi (defaulted: a 3000 psi system)",
            DEFAULT_MAX_BRAKE_PRESSURE_PA / 6894.757
        ));
    }
    let max_bp = max_bp.unwrap_or(DEFAULT_MAX_BRAKE_PRESSURE_PA);
    let config = EstimatorConfig {
        sample_interval_s: dt,
        // 0: the estimator's default span (1 s) over this frame rate.
        filter_window_samples: options.filter_window.unwrap_or(0),
        max_brake_pressure_pa: max_bp,
        runway: RunwayOrientation {
            heading_rad,
            gradient_rad: 0.0,
        },
        ..EstimatorConfig::default()
    };
    assumptions.push("runway gradient 0 (level runway)".into());
    let rate = 1.0 / dt;
    let window = config.window_samples()?;
    let (mut estimates, calibration) = if !options.calibrate {
        (estimate_offline(aircraft.clone(), config, samples)?, None)
    } else {
        let alpha_recorded = asm
            .sources
            .iter()
            .any(|i| i.input == "alpha" && i.source == "recorded");
        let cal = estimator::calibrate::CalibrationConfig {
            use_airborne: alpha_recorded,
            use_ground_speed: options.ground_speed_bias,
            ..Default::default()
        };
        let (c, prior, calibrated) =
            estimator::calibrate::estimate_calibrated(aircraft, &config, samples, &cal)?;
        let applied = c.any_identified();
        if applied {
            assumptions.push(
                "aircraft model self-calibrated on the recording's own segments (see calibration)".into(),
            );
        }
        let report = calibration_report(&c, applied);
        (if applied { calibrated } else { prior }, Some(report))
    };
    for (e, st) in estimates.iter_mut().zip(&asm.stale) {
        if !st.is_empty() {
            e.status |= STALE_INPUT;
            e.valid = false;
        }
    }

    // Friction-limited per frame: the estimator decides it from each
    // frame's brake evidence (estimator::friction_limited), as in the FMU.
    let decisions: Vec<fl::FrictionLimited> = estimates.iter().map(|e| e.friction_limited).collect();

    let runway_length = match options.runway_length_m {
        Some(l) => Some(l),
        None => map.constant("runway_length", &map.constants.runway_length, Quantity::Length)?,
    };
    let td_given = match options.touchdown_distance_m {
        Some(d) => Some(d),
        None => map.constant(
            "touchdown_distance",
            &map.constants.touchdown_distance,
            Quantity::Length,
        )?,
    };

    let mut frames: Vec<FrameOut> = (0..n)
        .map(|k| FrameOut {
            sample: samples[k],
            estimate: estimates[k],
            friction_limited: decisions[k].limited,
            event: None,
            third: None,
            runway_x_m: None,
        })
        .collect();
    let mut reports = Vec::new();
    for (i, ev) in found.iter().enumerate() {
        reports.push(event_report(
            i,
            ev,
            &mut frames,
            &decisions,
            runway_length,
            td_given,
        ));
    }
    let thirds_basis = match runway_length {
        Some(l) => format!("runway thirds of {l:.0} m from the threshold; positions from the start point plus the integrated ground speed"),
        None => "runway length not given: thirds of each event's own roll distance".into(),
    };
    let valid = estimates.iter().filter(|e| e.valid).count();
    let report = Report {
        schema: SCHEMA,
        schema_version: SCHEMA_VERSION,
        generated_by: format!("runway-friction-ingest {}", env!("CARGO_PKG_VERSION")),
        file: FileInfo {
            path: rec.origin.clone(),
            format: rec.format.to_string(),
            heading: rec.heading.iter().filter(|l| !l.is_empty()).cloned().collect(),
            data_rows: rec.data_rows,
            time_span_s: [rec.first_time_s, rec.last_time_s],
            mapping: map.origin.clone(),
        },
        aircraft: AircraftInfo {
            name: aircraft.name.clone(),
            file: aircraft_origin.to_string(),
        },
        runway: RunwayInfo {
            name: map.constants.runway_name.clone(),
            heading_true_deg: heading_rad.to_degrees(),
            heading_source,
            length_m: runway_length,
            thirds: thirds_basis,
        },
        frames: FrameInfo {
            rate_hz: rate,
            rate_source: asm.frame_rate_source.clone(),
            count: n,
            valid,
            stale: asm.stale.iter().filter(|s| !s.is_empty()).count(),
            filter_window_samples: window,
            stale_status_bit: STALE_INPUT,
        },
        inputs: asm.sources.clone(),
        assumptions,
        events: reports,
        calibration,
        rules: Rules {
            friction_limited: format!(
                "estimator::friction_limited: antiskid active; else wheel slip >= {}; else brake pressure >= {} of max and demanded mu > {} x measured; never below {} m/s or mu_braking {}; otherwise a lower bound",
                fl::SLIP_LIMIT,
                fl::PRESSURE_NEAR_MAX_FRACTION,
                fl::DEMAND_MARGIN,
                fl::MIN_BRAKING_SPEED_MPS,
                fl::MIN_MU_BRAKING
            ),
            rcam_table: rcam::RCAM_TABLE.iter().map(|(lo, c, t)| (if lo.is_finite() { *lo } else { 0.0 }, *c, *t)).collect(),
            rcam_source: rcam::RCAM_SOURCE,
            rcam_boundary_uncertainty: rcam::CODE_BOUNDARY_UNCERTAINTY,
            measured_share: MEASURED_SHARE,
        },
    };
    let text = text_summary(&report);
    Ok(Outcome { report, frames, text })
}

fn event_report(
    index: usize,
    ev: &Event,
    frames: &mut [FrameOut],
    decisions: &[fl::FrictionLimited],
    runway_length: Option<f64>,
    td_given: Option<f64>,
) -> EventReport {
    let (start_distance, start_source) = match (td_given, ev.kind) {
        (Some(d), _) => (d, "given".to_string()),
        (None, EventKind::Landing | EventKind::TouchAndGo) => (
            DEFAULT_TOUCHDOWN_DISTANCE_M,
            "defaulted: the standard 1000 ft aiming point".to_string(),
        ),
        (None, _) => (0.0, "defaulted: the roll starts at the threshold".to_string()),
    };
    let first = ev.touchdown_index.unwrap_or(ev.first);
    // Position along the runway: start point plus the integrated ground speed.
    let mut x = start_distance;
    let mut xs = vec![f64::NAN; frames.len()];
    xs[first] = x;
    for k in first + 1..=ev.last {
        let dt = frames[k].sample.time_s - frames[k - 1].sample.time_s;
        x += 0.5 * (frames[k].sample.ground_speed_mps + frames[k - 1].sample.ground_speed_mps) * dt;
        xs[k] = x;
    }
    let roll = x - start_distance;
    let (lo, len) = match runway_length {
        Some(l) => (0.0, l),
        None => (start_distance, roll.max(1e-6)),
    };
    let mut thirds = Vec::new();
    let names = ["A", "B", "C"];
    let mut per: [Vec<usize>; 3] = Default::default();
    for k in first..=ev.last {
        let t = (((xs[k] - lo) / len * 3.0).floor().max(0.0) as usize).min(2);
        frames[k].event = Some(index);
        frames[k].third = Some(t);
        frames[k].runway_x_m = Some(xs[k]);
        per[t].push(k);
    }
    for (t, ks) in per.iter().enumerate() {
        let valid: Vec<usize> = ks.iter().copied().filter(|k| frames[*k].estimate.valid).collect();
        let mus: Vec<f64> = valid.iter().map(|k| frames[*k].estimate.mu_braking).collect();
        let evidence = valid
            .iter()
            .map(|k| decisions[*k].evidence)
            .find(|e| *e != Evidence::None)
            .unwrap_or(Evidence::None);
        let mut r = ThirdReport {
            section: names[t],
            from_m: lo + len * t as f64 / 3.0,
            to_m: lo + len * (t + 1) as f64 / 3.0,
            frames: ks.len(),
            valid_frames: valid.len(),
            mu_braking_mean: None,
            mu_braking_sigma: None,
            mu_braking_sigma_correlated: None,
            mu_braking_sigma_noise: None,
            mu_braking_effective_frames: None,
            mu_braking_scatter: None,
            friction_limited_share: None,
            friction_limited_evidence: evidence,
            figure: "no_data",
            rwycc: None,
            braking_action: None,
            near_code_boundary: false,
        };
        if !mus.is_empty() {
            let (m, sd) = mean_sd(&mus);
            let ms = mean_sigma(valid.iter().map(|k| &frames[*k].estimate), Mu::Braking)
                .expect("the third has valid frames");
            let limited: Vec<usize> = valid.iter().copied().filter(|k| decisions[*k].limited).collect();
            let share = limited.len() as f64 / valid.len() as f64;
            r.mu_braking_mean = Some(m);
            r.mu_braking_scatter = Some(sd);
            r.mu_braking_sigma = Some(ms.sigma);
            r.mu_braking_sigma_correlated = Some(ms.sigma_correlated);
            r.mu_braking_sigma_noise = Some(ms.sigma_noise);
            r.mu_braking_effective_frames = Some(ms.effective_frames);
            r.friction_limited_share = Some(share);
            let braking = ev.kind.braking() && m >= fl::MIN_MU_BRAKING;
            if braking {
                let (mu_code, figure) = if share >= MEASURED_SHARE {
                    let lm: Vec<f64> = limited.iter().map(|k| frames[*k].estimate.mu_braking).collect();
                    (mean_sd(&lm).0, "friction_limited")
                } else {
                    (m, "lower_bound")
                };
                let (code, term) = rcam::code_for(mu_code);
                r.figure = figure;
                r.rwycc = Some(code);
                r.braking_action = Some(term.to_string());
                r.near_code_boundary = rcam::near_boundary(mu_code);
            } else {
                r.figure = "no_braking";
            }
        }
        thirds.push(r);
    }
    let rwycc_by_third = thirds
        .iter()
        .map(|t| t.rwycc.map_or("-".to_string(), |c| c.to_string()))
        .collect::<Vec<_>>()
        .join("/");
    let low: Vec<usize> = (ev.first..=ev.last)
        .filter(|k| {
            let f = &frames[*k];
            f.estimate.valid
                && (LOW_SPEED_BAND_MPS.0..=LOW_SPEED_BAND_MPS.1).contains(&f.sample.ground_speed_mps)
        })
        .collect();
    let low_speed = (!low.is_empty()).then(|| {
        let ms = mean_sigma(low.iter().map(|k| &frames[*k].estimate), Mu::Longitudinal)
            .expect("the band has valid frames");
        LowSpeed {
            band_kt: [5.0, 30.0],
            frames: low.len(),
            mu_longitudinal_mean: ms.mean,
            mu_longitudinal_sigma: ms.sigma,
        }
    });
    let t = |k: usize| frames[k].sample.time_s;
    EventReport {
        index,
        kind: ev.kind,
        start_time_s: t(ev.first),
        end_time_s: t(ev.last),
        touchdown_time_s: ev.touchdown_index.map(t),
        lift_off_time_s: ev.lift_off_index.map(t),
        start_distance_m: start_distance,
        start_distance_source: start_source,
        roll_distance_m: roll,
        max_ground_speed_kt: (ev.first..=ev.last)
            .map(|k| frames[k].sample.ground_speed_mps)
            .fold(0.0, f64::max)
            / (1852.0 / 3600.0),
        thirds,
        rwycc_by_third,
        low_speed,
    }
}

/// The short text a duty officer reads.
pub fn text_summary(r: &Report) -> String {
    let mut s = String::new();
    use std::fmt::Write;
    let _ = writeln!(s, "RUNWAY FRICTION REPORT  ({} v{})", r.schema, r.schema_version);
    let _ = writeln!(s, "file      {}  [{}]", r.file.path, r.file.format);
    let _ = writeln!(s, "aircraft  {}", r.aircraft.name);
    let _ = writeln!(
        s,
        "runway    {}heading {:.0} deg true ({}), {}",
        r.runway
            .name
            .as_ref()
            .map(|n| format!("{n}, "))
            .unwrap_or_default(),
        r.runway.heading_true_deg,
        r.runway.heading_source,
        r.runway
            .length_m
            .map_or("length not given".to_string(), |l| format!("{l:.0} m"))
    );
    let _ = writeln!(
        s,
        "frames    {} at {:.3} Hz, {} valid, {} stale",
        r.frames.count, r.frames.rate_hz, r.frames.valid, r.frames.stale
    );
    if r.events.is_empty() {
        let _ = writeln!(
            s,
            "no landing, take-off run or rejected take-off found in the file"
        );
    }
    for e in &r.events {
        let _ = writeln!(
            s,
            "\n#{} {} {:.1}-{:.1} s, {:.0} m roll from {:.0} m ({}), max {:.0} kt",
            e.index + 1,
            e.kind.label().to_uppercase(),
            e.start_time_s,
            e.end_time_s,
            e.roll_distance_m,
            e.start_distance_m,
            e.start_distance_source,
            e.max_ground_speed_kt
        );
        let _ = writeln!(s, "   RWYCC {}", e.rwycc_by_third);
        for t in &e.thirds {
            let mu = match (t.mu_braking_mean, t.mu_braking_sigma) {
                (Some(m), Some(sg)) => format!(
                    "mu_braking {m:.3} +- {sg:.3} (correlated {:.3}, noise {:.3} over {:.0} effective frames)",
                    t.mu_braking_sigma_correlated.unwrap_or(f64::NAN),
                    t.mu_braking_sigma_noise.unwrap_or(f64::NAN),
                    t.mu_braking_effective_frames.unwrap_or(f64::NAN)
                ),
                _ => "no valid estimate".into(),
            };
            let what = match t.figure {
                "friction_limited" => format!(
                    "friction-limited ({:.0} %): BRAKING ACTION {}{}",
                    100.0 * t.friction_limited_share.unwrap_or(0.0),
                    t.braking_action.as_deref().unwrap_or("").to_uppercase(),
                    if t.near_code_boundary {
                        " (near a code boundary)"
                    } else {
                        ""
                    }
                ),
                "lower_bound" => format!(
                    "NOT friction-limited ({:.0} %): at least {}",
                    100.0 * t.friction_limited_share.unwrap_or(0.0),
                    t.braking_action.as_deref().unwrap_or("").to_uppercase()
                ),
                "no_braking" => "no wheel braking".into(),
                _ => String::new(),
            };
            let _ = writeln!(
                s,
                "   {} {:>5.0}-{:<5.0} m  {mu}  {what}",
                t.section, t.from_m, t.to_m
            );
        }
        if let Some(l) = &e.low_speed {
            let _ = writeln!(
                s,
                "   5-30 kt: residual longitudinal tyre force / normal load {:.4} +- {:.4} ({} frames; rolling resistance ~0.02)",
                l.mu_longitudinal_mean, l.mu_longitudinal_sigma, l.frames
            );
        }
    }
    let derived: Vec<&str> = r
        .inputs
        .iter()
        .filter(|i| i.source != "recorded")
        .map(|i| i.input.as_str())
        .collect();
    if !derived.is_empty() {
        let _ = writeln!(
            s,
            "\nderived or defaulted inputs: {} (details in the JSON)",
            derived.join(", ")
        );
    }
    match &r.calibration {
        None => {
            let _ = writeln!(
                s,
                "\ncalibration: off (--no-calibrate): the a priori aircraft model as it is"
            );
        }
        Some(c) => {
            let segs: Vec<String> = c
                .segments
                .iter()
                .map(|g| {
                    format!(
                        "{} {:.1}-{:.1} s ({} frames)",
                        g.kind, g.start_time_s, g.end_time_s, g.frames
                    )
                })
                .collect();
            let _ = writeln!(
                s,
                "\ncalibration: {} (segments: {})",
                if c.applied {
                    "applied"
                } else {
                    "nothing identified, a priori model used"
                },
                if segs.is_empty() {
                    "none".to_string()
                } else {
                    segs.join(", ")
                }
            );
            for (head, list) in [
                (
                    "applied to the ground roll (free roll and braking, every frame of the estimate):",
                    &c.factors,
                ),
                (
                    "approach configuration (airborne segments; reported, not applied to the ground roll):",
                    &c.airborne_factors,
                ),
            ] {
                if list.is_empty() {
                    continue;
                }
                let _ = writeln!(s, "  {head}");
                for f in list {
                    let _ = writeln!(s, "   {:<24} {}", f.name, factor_line(f));
                }
            }
            for n in &c.notes {
                let _ = writeln!(s, "   note: {n}");
            }
        }
    }
    s
}

fn factor_line(f: &FactorReport) -> String {
    match (f.status, f.sigma) {
        (estimator::calibrate::FactorStatus::Identified, Some(sg)) => format!(
            "{:.4} +- {:.4}  from {} ({} frames){}",
            f.value,
            sg,
            f.segments.join(" + "),
            f.frames,
            f.reason.as_deref().map_or(String::new(), |r| format!("; {r}"))
        ),
        (estimator::calibrate::FactorStatus::AtBound, _) => {
            format!("{:.4} AT BOUND: {}", f.value, f.reason.as_deref().unwrap_or(""))
        }
        (_, sg) => format!(
            "{:.4} +- {:.4}  {}",
            f.value,
            sg.unwrap_or(f64::NAN),
            f.reason
                .as_deref()
                .unwrap_or("not identified by this flight: prior kept")
        ),
    }
}

/// Per-frame CSV of the estimate (SI, unit-suffixed columns).
pub fn write_frames_csv(w: &mut impl std::io::Write, frames: &[FrameOut]) -> std::io::Result<()> {
    writeln!(
        w,
        "time_s,valid,status,event,third,runway_x_m,ground_speed_mps,mu_longitudinal,mu_longitudinal_sigma,mu_braking,mu_lateral,friction_limited,normal_load_nose_n,normal_load_left_n,normal_load_right_n"
    )?;
    for f in frames {
        let e = &f.estimate;
        let opt = |v: Option<usize>| v.map_or(String::new(), |v| v.to_string());
        writeln!(
            w,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            f.sample.time_s,
            e.valid as u8,
            e.status,
            opt(f.event),
            f.third.map_or(String::new(), |t| ["A", "B", "C"][t].to_string()),
            f.runway_x_m.map_or(String::new(), |x| format!("{x:.2}")),
            f.sample.ground_speed_mps,
            e.mu_longitudinal,
            e.mu_longitudinal_sigma,
            e.mu_braking,
            e.mu_lateral,
            f.friction_limited as u8,
            e.gear[0].normal_load_n,
            e.gear[1].normal_load_n,
            e.gear[2].normal_load_n
        )?;
    }
    Ok(())
}
