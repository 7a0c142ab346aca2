//! The simulator as an FMI co-simulation master.
//!
//! A real user receives the estimator as `RunwayFriction.fmu`, not as a Rust
//! crate, so the landing runs it that way: load the packaged file, set its
//! parameters, and for every recorder frame set the inputs, call doStep with
//! the frame interval and read the outputs. The in-process estimator
//! implements the same trait ([`FrictionEstimator`], from the simulator
//! library) so a run can compare the two.

use estimator::friction_limited::{Evidence, FrictionLimited};
use estimator::{Estimate, EstimatorConfig, FdrSample, GearEstimate};
use runway_friction_fmi_master::{Causality, CoSimFmu, FmiVersion, MasterError, VarHandle, VarType};
use runway_friction_sim::landing::BoxError;
use runway_friction_sim::FrictionEstimator;
use std::path::Path;

/// Boolean inputs in the order [`fmu_inputs`] returns them.
pub const BOOL_INPUTS: [&str; N_BOOL_INPUTS] = [
    "body_rates_available",
    "brake_pressure_available",
    "on_ground",
    "on_ground_known",
    "height_above_runway_available",
    "ext_aero_available",
    "antiskid_active",
    "antiskid_active_known",
    "wheel_speeds_available",
];
/// How many Boolean inputs [`fmu_inputs`] returns.
pub const N_BOOL_INPUTS: usize = 9;

/// One recorder frame as the FMU's inputs: the Real inputs in the order of
/// [`REAL_INPUTS`] and the Boolean ones in the order of [`BOOL_INPUTS`] (SI).
///
/// Every field of [`FdrSample`] the FMU has an input for is passed. What the
/// recorder did not record (an `Option` that is `None`) goes in as its
/// availability flag set false, with 0 in the value (the FMU then ignores
/// the value, exactly as the in-process estimator ignores a `None`). The
/// gross mass is passed as recorded: 0 means not recorded to the FMU, which
/// then uses its `aircraft_mass`.
pub fn fmu_inputs(s: &FdrSample) -> ([f64; N_REAL_INPUTS], [bool; N_BOOL_INPUTS]) {
    let ext = s.external_aero.unwrap_or_default();
    let brakes = s.brake_pressure_pa.unwrap_or([0.0; 2]);
    let wheels = s.main_wheel_speed_mps.unwrap_or([0.0; 2]);
    let f = s.specific_force_body_mps2;
    let w = s.body_rates_radps.unwrap_or_default();
    let reals = [
        f.x(),
        f.y(),
        f.z(),
        s.attitude.roll_rad,
        s.attitude.pitch_rad,
        s.attitude.yaw_rad,
        w.x(),
        w.y(),
        w.z(),
        s.alpha_rad,
        s.beta_rad,
        s.true_airspeed_mps,
        s.ground_speed_mps,
        s.pressure_altitude_m,
        s.outside_air_temperature_k,
        s.net_thrust_n[0],
        s.net_thrust_n[1],
        s.net_thrust_n[2],
        s.net_thrust_n[3],
        s.mass_kg,
        s.flap_rad,
        s.spoiler_fraction,
        brakes[0],
        brakes[1],
        s.height_above_runway_m.unwrap_or(0.0),
        ext.force_body_n.x(),
        ext.force_body_n.y(),
        ext.force_body_n.z(),
        ext.moment_body_n_m.x(),
        ext.moment_body_n_m.y(),
        ext.moment_body_n_m.z(),
        s.elevator_rad,
        s.stabiliser_rad,
        wheels[0],
        wheels[1],
    ];
    let flags = [
        s.body_rates_radps.is_some(),
        s.brake_pressure_pa.is_some(),
        s.on_ground.unwrap_or(false),
        s.on_ground.is_some(),
        s.height_above_runway_m.is_some(),
        s.external_aero.is_some(),
        s.antiskid_active.unwrap_or(false),
        s.antiskid_active.is_some(),
        s.main_wheel_speed_mps.is_some(),
    ];
    (reals, flags)
}

/// Real inputs in the order [`fmu_inputs`] returns them (FMU variable names).
pub const REAL_INPUTS: [&str; N_REAL_INPUTS] = [
    "specific_force_x",
    "specific_force_y",
    "specific_force_z",
    "roll",
    "pitch",
    "heading",
    "body_rate_p",
    "body_rate_q",
    "body_rate_r",
    "alpha",
    "beta",
    "true_airspeed",
    "ground_speed",
    "pressure_altitude",
    "outside_air_temperature",
    "thrust_1",
    "thrust_2",
    "thrust_3",
    "thrust_4",
    "mass",
    "flap",
    "spoiler",
    "brake_pressure_left",
    "brake_pressure_right",
    "height_above_runway",
    "ext_aero_force_x",
    "ext_aero_force_y",
    "ext_aero_force_z",
    "ext_aero_moment_x",
    "ext_aero_moment_y",
    "ext_aero_moment_z",
    "elevator",
    "stabiliser",
    "wheel_speed_left",
    "wheel_speed_right",
];
/// How many Real inputs [`fmu_inputs`] returns.
pub const N_REAL_INPUTS: usize = 35;

/// Real outputs [`FmuEstimator`] reads back after every step, in the order
/// `step_fmu` unpacks them.
const REAL_OUTPUTS: [&str; 18] = [
    "nose_normal_load",
    "left_normal_load",
    "right_normal_load",
    "nose_longitudinal_friction",
    "left_longitudinal_friction",
    "right_longitudinal_friction",
    "nose_lateral_friction",
    "left_lateral_friction",
    "right_lateral_friction",
    "total_normal_load",
    "longitudinal_friction",
    "lateral_friction",
    "mu_longitudinal",
    "mu_lateral",
    "mu_braking",
    "mu_sigma",
    "mu_braking_sigma",
    "estimate_time",
];

/// The [`Evidence`] of the FMU's `friction_limited_evidence` code.
fn evidence_of_code(code: i32) -> Result<Evidence, String> {
    [
        Evidence::None,
        Evidence::Antiskid,
        Evidence::WheelSlip,
        Evidence::BrakePressure,
    ]
    .into_iter()
    .find(|e| e.code() == code)
    .ok_or_else(|| format!("output friction_limited_evidence = {code}: not a known evidence code (0 to 3)"))
}

/// Output-name prefixes of the FMU's real-time calibration factors.
const CALIBRATION_PHASES: [&str; 2] = ["approach_", "ground_roll_"];

/// Is `name` one of the real-time calibration outputs [`FmuEstimator`]
/// reads when `online_calibration` is set? Found by name in the FMU's model
/// description, so that outputs added later are read without a change here.
fn is_calibration_output(name: &str) -> bool {
    name == "calibration_state"
        || name.ends_with("_uncalibrated")
        || CALIBRATION_PHASES.iter().any(|p| name.starts_with(p))
}

/// The real-time calibration outputs of the last completed frame.
#[derive(Clone, Debug, Default)]
pub struct OnlineCalibration {
    /// Every calibration output by name (Integers as their value), in
    /// model-description order.
    pub values: Vec<(String, f64)>,
    /// `estimate_time` of the first frame with the calibration frozen
    /// (`calibration_state` 3: brakes applied, the ground-roll factors are
    /// applied from then on), if it froze.
    pub frozen_at_estimate_time_s: Option<f64>,
    /// Per frame: (`estimate_time`, `valid`, `mu_longitudinal_uncalibrated`,
    /// `mu_braking_uncalibrated`), NaN where the FMU lacks the output: the
    /// estimate with the aircraft file as it is, beside the calibrated one.
    pub uncalibrated: Vec<(f64, bool, f64, f64)>,
}

/// `calibration_state` when the FMU has frozen its calibration and applies
/// the ground-roll factors (docs/fmu.md, "Real-time calibration").
pub const CALIBRATION_FROZEN: f64 = 3.0;

impl OnlineCalibration {
    /// The value of output `name`, if the FMU has it.
    pub fn get(&self, name: &str) -> Option<f64> {
        self.values.iter().find(|(n, _)| n == name).map(|(_, v)| *v)
    }

    /// Mean uncalibrated (`mu_longitudinal`, `mu_braking`) over the valid
    /// frames whose estimate time lies in `[from_s, to_s]` (the summary's
    /// phase rule); NaN without such frames.
    pub fn uncalibrated_mean(&self, from_s: f64, to_s: f64) -> (f64, f64) {
        let (mut n, mut a, mut b) = (0usize, 0.0, 0.0);
        for &(t, valid, x, y) in &self.uncalibrated {
            if valid && t >= from_s - 1e-9 && t <= to_s + 1e-9 {
                n += 1;
                a += x;
                b += y;
            }
        }
        if n == 0 {
            (f64::NAN, f64::NAN)
        } else {
            (a / n as f64, b / n as f64)
        }
    }

    /// For the landing summary: `calibration_state`, the frame it froze, and
    /// per phase (`approach`, `ground_roll`) each factor's `value`, `sigma`
    /// and `status` (the FMU's `<phase>_<factor>`, `_sigma` and `_status`).
    pub fn to_json(&self) -> serde_json::Value {
        use serde_json::{Map, Value};
        let mut out = Map::new();
        if let Some(s) = self.get("calibration_state") {
            out.insert("calibration_state".into(), Value::from(s as i64));
        }
        out.insert(
            "frozen_at_estimate_time_s".into(),
            self.frozen_at_estimate_time_s.map_or(Value::Null, Value::from),
        );
        for prefix in CALIBRATION_PHASES {
            let mut phase = Map::new();
            for (name, v) in &self.values {
                let Some(rest) = name.strip_prefix(prefix) else {
                    continue;
                };
                let (factor, field) = if let Some(f) = rest.strip_suffix("_sigma") {
                    (f, "sigma")
                } else if let Some(f) = rest.strip_suffix("_status") {
                    (f, "status")
                } else {
                    (rest, "value")
                };
                let value = if field == "status" {
                    Value::from(*v as i64)
                } else {
                    Value::from(*v)
                };
                let entry = phase
                    .entry(factor.to_string())
                    .or_insert_with(|| Value::Object(Map::new()));
                if let Value::Object(m) = entry {
                    m.insert(field.into(), value);
                }
            }
            out.insert(prefix.trim_end_matches('_').into(), Value::Object(phase));
        }
        Value::Object(out)
    }
}

/// The calibration outputs' handles (Reals) or names (Integers).
struct CalibrationReader {
    reals: Vec<(usize, VarHandle)>,
    integers: Vec<(usize, String)>,
    buf: Vec<f64>,
    handles: Vec<VarHandle>,
    latest: OnlineCalibration,
}

impl CalibrationReader {
    fn new(fmu: &CoSimFmu) -> Result<Self, String> {
        let mut latest = OnlineCalibration::default();
        let (mut reals, mut integers) = (Vec::new(), Vec::new());
        for v in fmu.variables() {
            if v.causality != Causality::Output || !is_calibration_output(&v.name) {
                continue;
            }
            let k = latest.values.len();
            match v.var_type {
                VarType::Real => reals.push((k, fmu.resolve(&v.name).map_err(|e| e.to_string())?)),
                VarType::Integer => integers.push((k, v.name.clone())),
                // A Boolean or String calibration output: not read.
                _ => continue,
            }
            latest.values.push((v.name.clone(), f64::NAN));
        }
        if latest.values.iter().all(|(n, _)| n != "calibration_state") {
            return Err("the FMU has no output calibration_state".into());
        }
        let handles = reals.iter().map(|(_, h)| *h).collect();
        Ok(Self {
            buf: vec![0.0; reals.len()],
            handles,
            reals,
            integers,
            latest,
        })
    }

    fn read(&mut self, fmu: &mut CoSimFmu, estimate_time_s: f64, valid: bool) -> Result<(), MasterError> {
        fmu.get_reals(&self.handles, &mut self.buf)?;
        for ((k, _), v) in self.reals.iter().zip(&self.buf) {
            self.latest.values[*k].1 = *v;
        }
        for (k, name) in &self.integers {
            self.latest.values[*k].1 = fmu.get_integer(name)? as f64;
        }
        if self.latest.frozen_at_estimate_time_s.is_none()
            && self.latest.get("calibration_state") == Some(CALIBRATION_FROZEN)
        {
            self.latest.frozen_at_estimate_time_s = Some(estimate_time_s);
        }
        let get = |n: &str| self.latest.get(n).unwrap_or(f64::NAN);
        let row = (
            estimate_time_s,
            valid,
            get("mu_longitudinal_uncalibrated"),
            get("mu_braking_uncalibrated"),
        );
        self.latest.uncalibrated.push(row);
        Ok(())
    }
}

/// How [`FmuEstimator::load_with`] sets the FMU up beyond the estimator
/// settings.
#[derive(Clone, Debug, Default)]
pub struct FmuSetup<'a> {
    /// The FMU's `aircraft_file` parameter (an absolute path; a relative one
    /// is resolved in the FMU's resources); `None` keeps the FMU's default.
    pub aircraft_file: Option<&'a Path>,
    /// Set the FMU's `online_calibration` parameter and read its
    /// calibration outputs after every step ([`FmuEstimator::calibration`]).
    /// An FMU without that parameter is refused with a message naming it.
    pub online_calibration: bool,
    /// Set the FMU's `runway_pressure_altitude` (m) and its `_available`
    /// flag: the runway's pressure altitude, from which the real-time
    /// calibrator derives the approach's heights when no radio height is
    /// recorded. An FMU without that parameter is refused with a message
    /// naming it.
    pub runway_pressure_altitude_m: Option<f64>,
}

/// The estimator behind the FMI API of the packaged FMU.
pub struct FmuEstimator {
    fmu: CoSimFmu,
    inputs: [VarHandle; N_REAL_INPUTS],
    outputs: [VarHandle; REAL_OUTPUTS.len()],
    values_in: [f64; N_REAL_INPUTS],
    values_out: [f64; REAL_OUTPUTS.len()],
    calibration: Option<CalibrationReader>,
    interval_s: f64,
    description: String,
}

impl FmuEstimator {
    /// Load `path` (FMI `version`), set the parameters from the estimator
    /// settings and initialise at `start_time_s`. `aircraft_file`, when
    /// given, is passed as the FMU's `aircraft_file` parameter (an absolute
    /// path; a relative one is resolved in the FMU's resources).
    pub fn load(
        path: &Path,
        version: FmiVersion,
        config: &EstimatorConfig,
        aircraft_file: Option<&Path>,
        start_time_s: f64,
    ) -> Result<Self, MasterError> {
        let fmu = Self::instantiate(path, version, config, aircraft_file)?;
        Self::initialize(fmu, path, version, config, None, start_time_s)
    }

    /// [`FmuEstimator::load`] with the further settings of `setup`.
    pub fn load_with(
        path: &Path,
        version: FmiVersion,
        config: &EstimatorConfig,
        setup: &FmuSetup,
        start_time_s: f64,
    ) -> Result<Self, LoadError> {
        let mut fmu = Self::instantiate(path, version, config, setup.aircraft_file)?;
        let calibration = if setup.online_calibration {
            let missing = |what: String| {
                LoadError::Setup(format!(
                    "{}: {what}: it has no real-time calibration (an FMU built before it? rebuild with `cargo xtask fmu`)",
                    path.display()
                ))
            };
            match fmu.variable("online_calibration") {
                Ok(v) if v.causality == Causality::Parameter && v.var_type == VarType::Boolean => {}
                Ok(v) => {
                    return Err(missing(format!(
                        "variable online_calibration is a {} {}, not a Boolean parameter",
                        v.var_type.name(),
                        v.causality
                    )))
                }
                Err(_) => return Err(missing("no parameter online_calibration".into())),
            }
            fmu.set_bool("online_calibration", true)?;
            Some(CalibrationReader::new(&fmu).map_err(missing)?)
        } else {
            None
        };
        if let Some(palt) = setup.runway_pressure_altitude_m {
            for name in ["runway_pressure_altitude", "runway_pressure_altitude_available"] {
                if fmu.variable(name).is_err() {
                    return Err(LoadError::Setup(format!(
                        "{}: no parameter {name} (an FMU built before it? rebuild with `cargo xtask fmu`)",
                        path.display()
                    )));
                }
            }
            fmu.set_real("runway_pressure_altitude", palt)?;
            fmu.set_bool("runway_pressure_altitude_available", true)?;
        }
        Ok(Self::initialize(
            fmu,
            path,
            version,
            config,
            calibration,
            start_time_s,
        )?)
    }

    /// Load the FMU, check it has every variable the steps use, and set
    /// the parameters from the estimator settings.
    fn instantiate(
        path: &Path,
        version: FmiVersion,
        config: &EstimatorConfig,
        aircraft_file: Option<&Path>,
    ) -> Result<CoSimFmu, MasterError> {
        let mut fmu = CoSimFmu::load(path, version, "runway-mu")?;
        // Fail at load, not at the first step, if a name is missing.
        for name in REAL_INPUTS.iter().chain(&REAL_OUTPUTS) {
            fmu.resolve(name)?;
        }
        for name in BOOL_INPUTS.iter().chain(&["valid", "friction_limited"]) {
            fmu.variable(name)?;
        }
        for name in ["status", "friction_limited_evidence"] {
            fmu.variable(name)?;
        }
        fmu.set_real("fdr_interval", config.sample_interval_s)?;
        fmu.set_integer("filter_window", config.filter_window_samples as i32)?;
        fmu.set_real("filter_window_duration", config.filter_window_s)?;
        fmu.set_bool("smooth_measurements", config.smooth_measurements)?;
        fmu.set_real("runway_heading", config.runway.heading_rad)?;
        fmu.set_real("runway_gradient", config.runway.gradient_rad)?;
        fmu.set_real("min_total_load_fraction", config.min_total_load_fraction)?;
        fmu.set_real("min_gear_load_fraction", config.min_gear_load_fraction)?;
        fmu.set_real("min_gear_static_fraction", config.min_gear_static_fraction)?;
        fmu.set_real("min_ground_speed", config.min_ground_speed_mps)?;
        fmu.set_bool("use_external_aero", config.use_external_aero)?;
        fmu.set_real("max_brake_pressure", config.max_brake_pressure_pa)?;
        if let Some(file) = aircraft_file {
            fmu.set_string("aircraft_file", &file.display().to_string())?;
        }
        Ok(fmu)
    }

    /// Initialise at `start_time_s` and resolve the step's handles.
    fn initialize(
        mut fmu: CoSimFmu,
        path: &Path,
        version: FmiVersion,
        config: &EstimatorConfig,
        calibration: Option<CalibrationReader>,
        start_time_s: f64,
    ) -> Result<Self, MasterError> {
        let resolve_all =
            |fmu: &CoSimFmu, names: &[&str], out: &mut [VarHandle]| -> Result<(), MasterError> {
                for (o, n) in out.iter_mut().zip(names) {
                    *o = fmu.resolve(n)?;
                }
                Ok(())
            };
        let first = fmu.resolve(REAL_INPUTS[0])?;
        let mut inputs = [first; N_REAL_INPUTS];
        resolve_all(&fmu, &REAL_INPUTS, &mut inputs)?;
        let mut outputs = [first; REAL_OUTPUTS.len()];
        resolve_all(&fmu, &REAL_OUTPUTS, &mut outputs)?;
        fmu.setup_and_initialize(start_time_s)?;
        Ok(Self {
            description: format!(
                "{version} FMU {}{}",
                path.display(),
                if calibration.is_some() {
                    ", online calibration on"
                } else {
                    ""
                }
            ),
            fmu,
            inputs,
            outputs,
            values_in: [0.0; N_REAL_INPUTS],
            values_out: [0.0; REAL_OUTPUTS.len()],
            calibration,
            interval_s: config.sample_interval_s,
        })
    }

    /// The FMU's log lines collected so far.
    pub fn log_messages(&mut self) -> Vec<String> {
        self.fmu.log_messages()
    }

    /// The real-time calibration outputs of the last completed frame, when
    /// loaded with [`FmuSetup::online_calibration`].
    pub fn calibration(&self) -> Option<&OnlineCalibration> {
        self.calibration.as_ref().map(|c| &c.latest)
    }
}

/// Why [`FmuEstimator::load_with`] failed.
#[derive(Debug)]
pub enum LoadError {
    /// An FMI call or a variable lookup.
    Master(MasterError),
    /// The FMU cannot do what the setup asks (the message names the file
    /// and the variable).
    Setup(String),
}

impl From<MasterError> for LoadError {
    fn from(e: MasterError) -> Self {
        LoadError::Master(e)
    }
}

impl std::fmt::Display for LoadError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            LoadError::Master(e) => e.fmt(f),
            LoadError::Setup(m) => f.write_str(m),
        }
    }
}

impl std::error::Error for LoadError {}

impl FrictionEstimator for FmuEstimator {
    fn step(&mut self, s: &FdrSample) -> Result<Estimate, BoxError> {
        self.step_fmu(s)
    }

    fn describe(&self) -> String {
        self.description.clone()
    }

    fn finish(&mut self) -> Result<(), BoxError> {
        Ok(self.fmu.terminate()?)
    }
}

impl FmuEstimator {
    /// One frame through the FMU's FMI calls.
    fn step_fmu(&mut self, s: &FdrSample) -> Result<Estimate, BoxError> {
        let (reals, flags) = fmu_inputs(s);
        self.values_in = reals;
        self.fmu.set_reals(&self.inputs, &self.values_in)?;
        for (name, value) in BOOL_INPUTS.iter().zip(flags) {
            self.fmu.set_bool(name, value)?;
        }
        // The FMU stamps the inputs at the communication point.
        self.fmu.do_step(s.time_s, self.interval_s)?;
        self.fmu.get_reals(&self.outputs, &mut self.values_out)?;
        let valid = self.fmu.get_bool("valid")?;
        let status = self.fmu.get_integer("status")? as u32;
        let limited = self.fmu.get_bool("friction_limited")?;
        let evidence = evidence_of_code(self.fmu.get_integer("friction_limited_evidence")?)?;
        let o = &self.values_out;
        let gear = |i: usize| GearEstimate {
            normal_load_n: o[i],
            longitudinal_friction_n: o[3 + i],
            lateral_friction_n: o[6 + i],
            ..GearEstimate::default()
        };
        let e = Estimate {
            time_s: o[17],
            valid,
            status,
            gear: [gear(0), gear(1), gear(2)],
            total_normal_load_n: o[9],
            longitudinal_friction_n: o[10],
            lateral_friction_n: o[11],
            mu_longitudinal: o[12],
            mu_lateral: o[13],
            mu_braking: o[14],
            mu_longitudinal_sigma: o[15],
            mu_braking_sigma: o[16],
            friction_limited: FrictionLimited { limited, evidence },
            ..Estimate::default()
        };
        if let Some(c) = self.calibration.as_mut() {
            c.read(&mut self.fmu, e.time_s, e.valid)?;
        }
        Ok(e)
    }
}
