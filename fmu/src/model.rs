//! The FMI-version-independent model core: one instance's state machine,
//! variable storage, parameters, inputs, outputs and its estimator.
//!
//! The FMI 2 and FMI 3 layers translate C types and call in here; every
//! check of the state machine, of value references and of step sizes lives
//! here once. Nothing is shared between instances.

use crate::variables::{self as vars, vr, Causality, Start, Var, VarType, Variability, N_VARS, VARIABLES};
use estimator::{
    status, Aircraft, Body, Estimate, Estimator, EstimatorConfig, EulerAngles, ExternalAero, FdrSample,
    RunwayOrientation, Vec3, MAX_ENGINES,
};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// Return status, ordered as both standards order theirs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
}

/// The co-simulation state machine (both standards' states that a
/// synchronous, event-free co-simulation slave can be in).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum State {
    Instantiated,
    InitializationMode,
    /// FMI 2 "step complete", FMI 3 "step mode".
    StepMode,
    Terminated,
    Error,
    Fatal,
}

impl State {
    /// Every state but Fatal: where reset, debug logging and the FMU-state
    /// functions are allowed.
    pub const LIVE: &'static [State] = &[
        State::Instantiated,
        State::InitializationMode,
        State::StepMode,
        State::Terminated,
        State::Error,
    ];

    pub fn name(self) -> &'static str {
        match self {
            State::Instantiated => "Instantiated",
            State::InitializationMode => "InitializationMode",
            State::StepMode => "StepMode",
            State::Terminated => "Terminated",
            State::Error => "Error",
            State::Fatal => "Fatal",
        }
    }
}

/// Where messages go: the host's callback, bound by the FMI layer.
pub trait Logger: Send {
    fn log(&self, status: Status, category: &str, message: &str);
}

/// A logger that drops everything (for tests and the benchmark).
pub struct NullLogger;
impl Logger for NullLogger {
    fn log(&self, _: Status, _: &str, _: &str) {}
}

/// Every variable's current value, indexed by value reference.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Values {
    pub real: Vec<f64>,
    pub int: Vec<i32>,
    pub boolean: Vec<bool>,
    pub string: Vec<String>,
}

impl Values {
    pub fn start() -> Self {
        let mut v = Values {
            real: vec![0.0; N_VARS],
            int: vec![0; N_VARS],
            boolean: vec![false; N_VARS],
            string: vec![String::new(); N_VARS],
        };
        for var in VARIABLES {
            let i = var.vr as usize;
            match var.start {
                Start::Real(x) => v.real[i] = x,
                Start::Integer(x) => v.int[i] = x,
                Start::Boolean(x) => v.boolean[i] = x,
                Start::String(x) => v.string[i] = x.to_string(),
                Start::None => {}
            }
        }
        v
    }
}

/// Everything a saved FMU state holds: bit-identical continuation needs the
/// values, the estimator's windows and the state machine.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Snapshot {
    /// The GUID of the FMU that made it; a state from another build is refused.
    pub guid: String,
    pub state: State,
    pub values: Values,
    pub estimator: Option<Estimator>,
    pub time: f64,
    /// The aircraft mass used when the mass input is 0.
    pub default_mass_kg: f64,
}

impl Snapshot {
    pub fn to_bytes(&self) -> Result<Vec<u8>, String> {
        let mut out = Vec::new();
        ciborium::into_writer(self, &mut out).map_err(|e| format!("cannot serialize the FMU state: {e}"))?;
        Ok(out)
    }
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, String> {
        let s: Snapshot = ciborium::from_reader(bytes)
            .map_err(|e| format!("not a serialized RunwayFriction FMU state: {e}"))?;
        if s.guid != vars::GUID {
            return Err(format!(
                "the serialized FMU state is from a different FMU (GUID {} instead of {})",
                s.guid,
                vars::GUID
            ));
        }
        if s.values.real.len() != N_VARS
            || s.values.int.len() != N_VARS
            || s.values.boolean.len() != N_VARS
            || s.values.string.len() != N_VARS
        {
            return Err("the serialized FMU state has the wrong number of variables".into());
        }
        if let Some(e) = &s.estimator {
            e.check_restored()
                .map_err(|e| format!("the serialized FMU state is corrupt: {e}"))?;
        }
        Ok(s)
    }
}

/// The aircraft field the `k`-th override parameter (from
/// [`vars::AIRCRAFT_OVERRIDES`]) stands for.
fn aircraft_field(a: &mut Aircraft, k: usize) -> &mut f64 {
    let m = &mut a.mass;
    let g = &mut a.gear;
    match k {
        0 => &mut m.mass_kg,
        1..=3 => &mut m.cg_m[k - 1],
        4 => &mut m.ixx_kg_m2,
        5 => &mut m.iyy_kg_m2,
        6 => &mut m.izz_kg_m2,
        7 => &mut m.ixz_kg_m2,
        8..=10 => &mut g.nose.contact_m[k - 8],
        11..=13 => &mut g.left.contact_m[k - 11],
        _ => &mut g.right.contact_m[(k - 14).min(2)],
    }
}

/// Relative tolerance on the communication step size.
pub const STEP_TOLERANCE: f64 = 1e-9;

/// One FMU instance.
pub struct Model {
    pub instance_name: String,
    logger: Box<dyn Logger>,
    pub debug_logging: bool,
    state: State,
    resource_dir: Option<PathBuf>,
    values: Values,
    estimator: Option<Estimator>,
    time: f64,
    default_mass_kg: f64,
}

/// Which kind of access a call needs.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Access {
    Get,
    Set,
}

impl Model {
    pub fn new(
        instance_name: &str,
        resource_dir: Option<PathBuf>,
        logger: Box<dyn Logger>,
        debug: bool,
    ) -> Self {
        Model {
            instance_name: instance_name.to_string(),
            logger,
            debug_logging: debug,
            state: State::Instantiated,
            resource_dir,
            values: Values::start(),
            estimator: None,
            time: 0.0,
            default_mass_kg: 0.0,
        }
    }

    pub fn state(&self) -> State {
        self.state
    }
    pub fn time(&self) -> f64 {
        self.time
    }
    pub fn estimator(&self) -> Option<&Estimator> {
        self.estimator.as_ref()
    }

    /// Log an error and move to the error state; returns [`Status::Error`].
    pub fn error(&mut self, message: &str) -> Status {
        self.logger.log(Status::Error, "logStatusError", message);
        if self.state != State::Fatal {
            self.state = State::Error;
        }
        Status::Error
    }
    /// Log an error that leaves the state as it is (a refused state restore).
    pub fn error_keep_state(&self, message: &str) -> Status {
        self.logger.log(Status::Error, "logStatusError", message);
        Status::Error
    }
    pub fn fatal(&mut self, message: &str) -> Status {
        self.logger.log(Status::Fatal, "logStatusFatal", message);
        self.state = State::Fatal;
        Status::Fatal
    }
    pub fn warning(&self, message: &str) -> Status {
        self.logger.log(Status::Warning, "logStatusWarning", message);
        Status::Warning
    }
    pub fn debug(&self, message: &str) {
        if self.debug_logging {
            self.logger.log(Status::Ok, "logAll", message);
        }
    }

    /// Check that `call` is allowed in the current state; log and error otherwise.
    pub fn require(&mut self, call: &str, allowed: &[State]) -> Result<(), Status> {
        if self.state == State::Fatal {
            self.logger.log(
                Status::Fatal,
                "logStatusFatal",
                &format!("{call}: the instance is in state Fatal; only FreeInstance is allowed"),
            );
            return Err(Status::Fatal);
        }
        if allowed.contains(&self.state) {
            return Ok(());
        }
        let names: Vec<&str> = allowed.iter().map(|s| s.name()).collect();
        let msg = format!(
            "{call}: not allowed in state {} (allowed in: {})",
            self.state.name(),
            names.join(", ")
        );
        Err(self.error(&msg))
    }

    // ---- life cycle -------------------------------------------------------

    pub fn setup_experiment(&mut self, call: &str, start_time: f64) -> Status {
        if let Err(s) = self.require(call, &[State::Instantiated]) {
            return s;
        }
        if !start_time.is_finite() {
            return self.error(&format!("{call}: start time {start_time} is not finite"));
        }
        self.time = start_time;
        self.values.real[vr::TIME as usize] = start_time;
        Status::Ok
    }

    pub fn enter_initialization_mode(&mut self, call: &str) -> Status {
        if let Err(s) = self.require(call, &[State::Instantiated]) {
            return s;
        }
        self.state = State::InitializationMode;
        // Outputs are calculated initial unknowns: what a master reads in
        // initialization mode is the warming-up estimate, as after it.
        let t = self.time;
        self.write_outputs(&Estimate {
            time_s: t,
            status: status::WARMING_UP,
            ..Estimate::default()
        });
        Status::Ok
    }

    pub fn exit_initialization_mode(&mut self, call: &str) -> Status {
        if let Err(s) = self.require(call, &[State::InitializationMode]) {
            return s;
        }
        match self.build_estimator() {
            Ok(est) => {
                self.debug(&format!(
                    "{call}: aircraft `{}`, frame interval {} s, delay {} s",
                    est.aircraft().name,
                    est.config().sample_interval_s,
                    est.delay_s()
                ));
                self.estimator = Some(est);
                let t = self.time;
                self.write_outputs(&Estimate {
                    time_s: t,
                    status: status::WARMING_UP,
                    ..Estimate::default()
                });
                self.state = State::StepMode;
                Status::Ok
            }
            Err(msg) => self.error(&format!("{call}: {msg}")),
        }
    }

    pub fn terminate(&mut self, call: &str) -> Status {
        if let Err(s) = self.require(call, &[State::StepMode]) {
            return s;
        }
        self.state = State::Terminated;
        Status::Ok
    }

    /// Back to the freshly instantiated state (name, logger, resources and
    /// debug logging stay).
    pub fn reset(&mut self, call: &str) -> Status {
        if let Err(s) = self.require(call, State::LIVE) {
            return s;
        }
        self.state = State::Instantiated;
        self.values = Values::start();
        self.estimator = None;
        self.time = 0.0;
        self.default_mass_kg = 0.0;
        Status::Ok
    }

    // ---- aircraft and configuration --------------------------------------

    fn resolve_aircraft(&self) -> Result<Aircraft, String> {
        let file = self.values.string[vr::AIRCRAFT_FILE as usize].trim().to_string();
        if file.is_empty() {
            return Ok(Aircraft::default_bizjet());
        }
        let path = Path::new(&file);
        let path = if path.is_absolute() {
            path.to_path_buf()
        } else {
            match &self.resource_dir {
                Some(dir) => dir.join(path),
                // The shipped default is compiled in as well: a host that
                // gives no resource location still gets it.
                None if matches!(
                    vars::by_vr(vr::AIRCRAFT_FILE).map(|v| v.start),
                    Some(vars::Start::String(s)) if s == file
                ) =>
                {
                    self.debug(&format!(
                        "no resource location: using the built-in copy of `{file}`"
                    ));
                    return Ok(Aircraft::default_bizjet());
                }
                None => {
                    return Err(format!(
                        "aircraft_file `{file}` is relative but the host gave no resource location to resolve it against"
                    ))
                }
            }
        };
        Aircraft::from_file(&path).map_err(|e| e.to_string())
    }

    fn build_estimator(&mut self) -> Result<Estimator, String> {
        let mut aircraft = self.resolve_aircraft()?;
        let origin = format!(
            "{} with the FMU's parameter overrides",
            self.values.string[vr::AIRCRAFT_FILE as usize]
        );
        // Overrides: a parameter different from its start value wins.
        for (k, r) in vars::AIRCRAFT_OVERRIDES.enumerate() {
            let value = self.values.real[r as usize];
            let start = match vars::by_vr(r).map(|v| v.start) {
                Some(Start::Real(s)) => s,
                _ => f64::NAN,
            };
            if value.to_bits() != start.to_bits() {
                *aircraft_field(&mut aircraft, k) = value;
            }
        }
        aircraft.validate(&origin).map_err(|e| e.to_string())?;
        let real = |r: u32| self.values.real[r as usize];
        let window = self.values.int[vr::FILTER_WINDOW as usize];
        let config = EstimatorConfig {
            sample_interval_s: real(vr::FDR_INTERVAL),
            filter_window_samples: usize::try_from(window).unwrap_or(0),
            smooth_measurements: self.values.boolean[vr::SMOOTH_MEASUREMENTS as usize],
            runway: RunwayOrientation {
                heading_rad: real(vr::RUNWAY_HEADING),
                gradient_rad: real(vr::RUNWAY_GRADIENT),
            },
            min_total_load_fraction: real(vr::MIN_TOTAL_LOAD_FRACTION),
            min_gear_load_fraction: real(vr::MIN_GEAR_LOAD_FRACTION),
            min_ground_speed_mps: real(vr::MIN_GROUND_SPEED),
            use_external_aero: self.values.boolean[vr::USE_EXTERNAL_AERO as usize],
        };
        if window < 0 {
            return Err(format!(
                "parameter filter_window = {window}: must be odd, from 3 to 65"
            ));
        }
        let est = Estimator::new(aircraft, config).map_err(|e| e.to_string())?;
        // Report the effective aircraft values through the override parameters.
        let mut a = est.aircraft().clone();
        for (k, r) in vars::AIRCRAFT_OVERRIDES.enumerate() {
            self.values.real[r as usize] = *aircraft_field(&mut a, k);
        }
        self.default_mass_kg = a.mass.mass_kg;
        Ok(est)
    }

    // ---- variable access ---------------------------------------------------

    fn lookup(&mut self, call: &str, r: u32, ty: VarType, access: Access) -> Result<&'static Var, Status> {
        let Some(var) = vars::by_vr(r) else {
            return Err(self.error(&format!("{call}: unknown value reference {r}")));
        };
        if var.ty != ty {
            return Err(self.error(&format!(
                "{call}: value reference {r} is `{}`, a {} variable, not {}",
                var.name,
                var.ty.fmi2_name(),
                ty.fmi2_name()
            )));
        }
        if access == Access::Set {
            let ok = match (var.causality, self.state) {
                (Causality::Input, State::Instantiated | State::InitializationMode | State::StepMode) => true,
                (Causality::Parameter, State::Instantiated | State::InitializationMode) => true,
                (Causality::Parameter, State::StepMode) => var.variability != Variability::Fixed,
                _ => false,
            };
            if !ok {
                let why = match var.causality {
                    Causality::Output => "it is an output".to_string(),
                    Causality::Independent => "it is the independent variable".to_string(),
                    Causality::Parameter => format!(
                        "it is a fixed parameter, settable only before ExitInitializationMode (state is {})",
                        self.state.name()
                    ),
                    Causality::Input => format!("inputs cannot be set in state {}", self.state.name()),
                };
                return Err(self.error(&format!(
                    "{call}: cannot set value reference {r} (`{}`): {why}",
                    var.name
                )));
            }
        }
        Ok(var)
    }

    const GET_STATES: &'static [State] = &[
        State::InitializationMode,
        State::StepMode,
        State::Terminated,
        State::Error,
    ];
    const SET_STATES: &'static [State] = &[State::Instantiated, State::InitializationMode, State::StepMode];

    fn check_lengths(&mut self, call: &str, nvr: usize, nvalues: usize) -> Result<(), Status> {
        if nvr != nvalues {
            return Err(self.error(&format!(
                "{call}: {nvr} value references but {nvalues} values (all variables here are scalars)"
            )));
        }
        Ok(())
    }

    pub fn get_real(&mut self, call: &str, vrs: &[u32], out: &mut [f64]) -> Status {
        if let Err(s) = self.require(call, Self::GET_STATES) {
            return s;
        }
        if let Err(s) = self.check_lengths(call, vrs.len(), out.len()) {
            return s;
        }
        for (r, o) in vrs.iter().zip(out.iter_mut()) {
            if let Err(s) = self.lookup(call, *r, VarType::Real, Access::Get) {
                return s;
            }
            *o = self.values.real[*r as usize];
        }
        Status::Ok
    }

    pub fn set_real(&mut self, call: &str, vrs: &[u32], values: &[f64]) -> Status {
        if let Err(s) = self.require(call, Self::SET_STATES) {
            return s;
        }
        if let Err(s) = self.check_lengths(call, vrs.len(), values.len()) {
            return s;
        }
        for (r, v) in vrs.iter().zip(values) {
            if let Err(s) = self.lookup(call, *r, VarType::Real, Access::Set) {
                return s;
            }
            self.values.real[*r as usize] = *v;
        }
        Status::Ok
    }

    pub fn get_integer(&mut self, call: &str, vrs: &[u32], out: &mut [i32]) -> Status {
        if let Err(s) = self.require(call, Self::GET_STATES) {
            return s;
        }
        if let Err(s) = self.check_lengths(call, vrs.len(), out.len()) {
            return s;
        }
        for (r, o) in vrs.iter().zip(out.iter_mut()) {
            if let Err(s) = self.lookup(call, *r, VarType::Integer, Access::Get) {
                return s;
            }
            *o = self.values.int[*r as usize];
        }
        Status::Ok
    }

    pub fn set_integer(&mut self, call: &str, vrs: &[u32], values: &[i32]) -> Status {
        if let Err(s) = self.require(call, Self::SET_STATES) {
            return s;
        }
        if let Err(s) = self.check_lengths(call, vrs.len(), values.len()) {
            return s;
        }
        for (r, v) in vrs.iter().zip(values) {
            if let Err(s) = self.lookup(call, *r, VarType::Integer, Access::Set) {
                return s;
            }
            self.values.int[*r as usize] = *v;
        }
        Status::Ok
    }

    pub fn get_boolean(&mut self, call: &str, vrs: &[u32], out: &mut [bool]) -> Status {
        if let Err(s) = self.require(call, Self::GET_STATES) {
            return s;
        }
        if let Err(s) = self.check_lengths(call, vrs.len(), out.len()) {
            return s;
        }
        for (r, o) in vrs.iter().zip(out.iter_mut()) {
            if let Err(s) = self.lookup(call, *r, VarType::Boolean, Access::Get) {
                return s;
            }
            *o = self.values.boolean[*r as usize];
        }
        Status::Ok
    }

    pub fn set_boolean(&mut self, call: &str, vrs: &[u32], values: &[bool]) -> Status {
        if let Err(s) = self.require(call, Self::SET_STATES) {
            return s;
        }
        if let Err(s) = self.check_lengths(call, vrs.len(), values.len()) {
            return s;
        }
        for (r, v) in vrs.iter().zip(values) {
            if let Err(s) = self.lookup(call, *r, VarType::Boolean, Access::Set) {
                return s;
            }
            self.values.boolean[*r as usize] = *v;
        }
        Status::Ok
    }

    /// String values by reference; the FMI layer copies them to C strings.
    pub fn get_string(&mut self, call: &str, vrs: &[u32], out: &mut Vec<String>) -> Status {
        if let Err(s) = self.require(call, Self::GET_STATES) {
            return s;
        }
        out.clear();
        for r in vrs {
            if let Err(s) = self.lookup(call, *r, VarType::String, Access::Get) {
                return s;
            }
            out.push(self.values.string[*r as usize].clone());
        }
        Status::Ok
    }

    pub fn set_string(&mut self, call: &str, vrs: &[u32], values: &[String]) -> Status {
        if let Err(s) = self.require(call, Self::SET_STATES) {
            return s;
        }
        if let Err(s) = self.check_lengths(call, vrs.len(), values.len()) {
            return s;
        }
        for (r, v) in vrs.iter().zip(values) {
            if let Err(s) = self.lookup(call, *r, VarType::String, Access::Set) {
                return s;
            }
            self.values.string[*r as usize] = v.clone();
        }
        Status::Ok
    }

    // ---- stepping ----------------------------------------------------------

    /// The FDR frame the current inputs describe, stamped `time_s`.
    pub fn sample(&self, time_s: f64) -> FdrSample {
        let r = |v: u32| self.values.real[v as usize];
        let b = |v: u32| self.values.boolean[v as usize];
        let v3 = |v: u32| Vec3::<Body>::new(r(v), r(v + 1), r(v + 2));
        let mut thrust = [0.0; MAX_ENGINES];
        for (i, t) in thrust.iter_mut().enumerate() {
            *t = r(vr::THRUST_1 + i as u32);
        }
        let mass = r(vr::MASS);
        FdrSample {
            time_s,
            specific_force_body_mps2: v3(vr::SPECIFIC_FORCE_X),
            attitude: EulerAngles {
                roll_rad: r(vr::ROLL),
                pitch_rad: r(vr::PITCH),
                yaw_rad: r(vr::HEADING),
            },
            body_rates_radps: b(vr::BODY_RATES_AVAILABLE).then(|| v3(vr::BODY_RATE_P)),
            alpha_rad: r(vr::ALPHA),
            beta_rad: r(vr::BETA),
            true_airspeed_mps: r(vr::TRUE_AIRSPEED),
            ground_speed_mps: r(vr::GROUND_SPEED),
            pressure_altitude_m: r(vr::PRESSURE_ALTITUDE),
            outside_air_temperature_k: r(vr::OUTSIDE_AIR_TEMPERATURE),
            net_thrust_n: thrust,
            mass_kg: if mass == 0.0 { self.default_mass_kg } else { mass },
            flap_rad: r(vr::FLAP),
            spoiler_fraction: r(vr::SPOILER),
            brake_pressure_pa: b(vr::BRAKE_PRESSURE_AVAILABLE)
                .then(|| [r(vr::BRAKE_PRESSURE_LEFT), r(vr::BRAKE_PRESSURE_RIGHT)]),
            on_ground: b(vr::ON_GROUND_KNOWN).then(|| b(vr::ON_GROUND)),
            height_above_runway_m: b(vr::HEIGHT_AVAILABLE).then(|| r(vr::HEIGHT_ABOVE_RUNWAY)),
            external_aero: (b(vr::USE_EXTERNAL_AERO) && b(vr::EXT_AERO_AVAILABLE)).then(|| ExternalAero {
                force_body_n: v3(vr::EXT_AERO_FORCE_X),
                moment_body_n_m: v3(vr::EXT_AERO_MOMENT_X),
            }),
        }
    }

    fn write_outputs(&mut self, e: &Estimate) {
        let r = &mut self.values.real;
        for (i, g) in e.gear.iter().enumerate() {
            let base = (vr::GEAR_OUTPUTS + 3 * i as u32) as usize;
            r[base] = g.normal_load_n;
            r[base + 1] = g.longitudinal_friction_n;
            r[base + 2] = g.lateral_friction_n;
        }
        r[vr::TOTAL_NORMAL_LOAD as usize] = e.total_normal_load_n;
        r[vr::LONGITUDINAL_FRICTION as usize] = e.longitudinal_friction_n;
        r[vr::LATERAL_FRICTION as usize] = e.lateral_friction_n;
        r[vr::MU_LONGITUDINAL as usize] = e.mu_longitudinal;
        r[vr::MU_LATERAL as usize] = e.mu_lateral;
        r[vr::MU_BRAKING as usize] = e.mu_braking;
        r[vr::MU_SIGMA as usize] = e.mu_longitudinal_sigma;
        r[vr::ESTIMATE_TIME as usize] = e.time_s;
        self.values.boolean[vr::VALID as usize] = e.valid;
        self.values.int[vr::STATUS as usize] = e.status as i32;
    }

    /// One communication step: one estimator step on the current inputs,
    /// stamped at `current_communication_point` (the time the inputs were set
    /// for); afterwards the FMU's time is `current_communication_point + h`.
    pub fn do_step(&mut self, call: &str, current_communication_point: f64, h: f64) -> Status {
        if let Err(s) = self.require(call, &[State::StepMode]) {
            return s;
        }
        let interval = self.values.real[vr::FDR_INTERVAL as usize];
        if !(h.is_finite() && (h - interval).abs() <= STEP_TOLERANCE * interval) {
            return self.error(&format!(
                "{call}: communication step size {h} s differs from the FDR frame interval fdr_interval = {interval} s; \
                 each doStep must advance exactly one FDR frame"
            ));
        }
        if !current_communication_point.is_finite() {
            return self.error(&format!(
                "{call}: currentCommunicationPoint {current_communication_point} is not finite"
            ));
        }
        // Co-simulation time is continuous: each step starts where the last
        // one ended (the standard's rule; a master that skips or repeats a
        // point would feed the filter unevenly spaced frames).
        if (current_communication_point - self.time).abs() > STEP_TOLERANCE * interval {
            return self.error(&format!(
                "{call}: currentCommunicationPoint {current_communication_point} s is not the end of the \
                 previous step ({} s)",
                self.time
            ));
        }
        let sample = self.sample(current_communication_point);
        let Some(est) = self.estimator.as_mut() else {
            return self.error(&format!("{call}: no estimator (internal error)"));
        };
        let e = est.step(&sample);
        self.write_outputs(&e);
        self.time = current_communication_point + h;
        self.values.real[vr::TIME as usize] = self.time;
        Status::Ok
    }

    // ---- FMU state -------------------------------------------------------------

    pub fn snapshot(&mut self, call: &str) -> Result<Snapshot, Status> {
        self.require(call, State::LIVE)?;
        Ok(Snapshot {
            guid: vars::GUID.to_string(),
            state: self.state,
            values: self.values.clone(),
            estimator: self.estimator.clone(),
            time: self.time,
            default_mass_kg: self.default_mass_kg,
        })
    }

    /// Overwrite `target` in place (the FMI "update an existing state" case).
    pub fn snapshot_into(&mut self, call: &str, target: &mut Snapshot) -> Status {
        if let Err(s) = self.require(call, State::LIVE) {
            return s;
        }
        target.guid.clear();
        target.guid.push_str(vars::GUID);
        target.state = self.state;
        target.values.clone_from(&self.values);
        target.estimator.clone_from(&self.estimator);
        target.time = self.time;
        target.default_mass_kg = self.default_mass_kg;
        Status::Ok
    }

    pub fn restore(&mut self, call: &str, s: &Snapshot) -> Status {
        if let Err(st) = self.require(call, State::LIVE) {
            return st;
        }
        if s.guid != vars::GUID {
            return self.error_keep_state(&format!("{call}: the FMU state belongs to a different FMU"));
        }
        if s.state == State::Fatal || s.state == State::Error {
            return self.error_keep_state(&format!(
                "{call}: cannot restore a state saved in state {}",
                s.state.name()
            ));
        }
        self.state = s.state;
        self.values.clone_from(&s.values);
        self.estimator.clone_from(&s.estimator);
        self.time = s.time;
        self.default_mass_kg = s.default_mass_kg;
        Status::Ok
    }

    pub fn check_state_call(&mut self, call: &str) -> Result<(), Status> {
        self.require(call, State::LIVE)
    }
}
