//! The FMI-version-independent model core: one instance's state machine,
//! variable storage, parameters, inputs, outputs and its estimator.
//!
//! The FMI 2 and FMI 3 layers translate C types and call in here; every
//! check of the state machine, of value references and of step sizes lives
//! here once. Nothing is shared between instances.

#![forbid(unsafe_code)]

use crate::variables::{self as vars, vr, Causality, Start, Var, VarType, Variability, N_VARS, VARIABLES};
use estimator::calibrate::{height, OnlineCalibrator, OnlineConfig};
use estimator::{
    status, Aircraft, Body, Estimate, Estimator, EstimatorConfig, EulerAngles, ExternalAero, FdrSample,
    RunwayOrientation, Vec3, MAX_ENGINES,
};
use serde::{Deserialize, Serialize};
use std::ffi::{c_char, CStr, CString};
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

/// The FMU's own frame clock: frame `k` is the instant
/// `anchor_s + (k - anchor_frame) * fdr_interval`; see [`Model::do_step`].
/// The anchor starts at the start time and moves to a communication point
/// that lands on a frame instant (within [`time_tolerance`]): a host
/// stepping one frame at a time then defines the frame times itself, and
/// its floating-point accumulation of `t += h` never drifts off the clock.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct FrameClock {
    pub anchor_s: f64,
    pub anchor_frame: u64,
    /// Index of the next frame instant not yet taken.
    pub next_frame: u64,
    /// The newest frame's estimate, held until its frame completes (its
    /// instant plus one `fdr_interval`), then written to the outputs.
    pub pending: Option<Pending>,
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Pending {
    pub complete_s: f64,
    /// What the outputs show (calibrated once the calibration is frozen).
    pub estimate: Estimate,
    /// The aircraft file as it is (the `*_uncalibrated` outputs).
    pub uncalibrated: Estimate,
}

impl FrameClock {
    fn new(start_s: f64) -> Self {
        FrameClock {
            anchor_s: start_s,
            anchor_frame: 0,
            next_frame: 0,
            pending: None,
        }
    }
    /// The instant of frame `k >= anchor_frame`, computed from the anchor
    /// (no accumulated rounding).
    pub fn instant(&self, k: u64, interval: f64) -> f64 {
        self.anchor_s + k.saturating_sub(self.anchor_frame) as f64 * interval
    }
}

/// Everything a saved FMU state holds: bit-identical continuation needs the
/// values, the estimator's windows, the frame clock and the state machine.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Snapshot {
    /// The GUID of the FMU that made it; a state from another build is refused.
    pub guid: String,
    pub state: State,
    pub values: Values,
    pub estimator: Option<Estimator>,
    /// The real-time calibrator (with `online_calibration`).
    pub calibrator: Option<Box<OnlineCalibrator>>,
    pub time: f64,
    pub clock: FrameClock,
    /// The aircraft mass used when the mass input is 0.
    pub default_mass_kg: f64,
    pub host_set: OverridesSet,
}

/// The serialized form: `MAGIC`, format version (u32 LE), payload length
/// (u64 LE), the CBOR payload, then an FNV-1a 64 checksum (u64 LE) of
/// everything before it. The length must match exactly; each FNV-1a step is
/// a bijection of the running hash, so any change confined to one byte (any
/// single-bit flip) changes the checksum.
pub const STATE_MAGIC: &[u8; 8] = b"RWFMUST\0";
pub const STATE_FORMAT_VERSION: u32 = 6;
const STATE_HEADER: usize = 8 + 4 + 8;

pub fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in bytes {
        h ^= u64::from(*b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

impl Snapshot {
    pub fn to_bytes(&self) -> Result<Vec<u8>, String> {
        let mut out = Vec::with_capacity(64 * 1024);
        out.extend_from_slice(STATE_MAGIC);
        out.extend_from_slice(&STATE_FORMAT_VERSION.to_le_bytes());
        out.extend_from_slice(&0u64.to_le_bytes());
        ciborium::into_writer(self, &mut out).map_err(|e| format!("cannot serialize the FMU state: {e}"))?;
        let len = (out.len() - STATE_HEADER) as u64;
        out[12..20].copy_from_slice(&len.to_le_bytes());
        let sum = fnv1a64(&out);
        out.extend_from_slice(&sum.to_le_bytes());
        Ok(out)
    }

    pub fn from_bytes(bytes: &[u8]) -> Result<Self, String> {
        let n = bytes.len();
        if n < STATE_HEADER + 8 || &bytes[..8] != STATE_MAGIC {
            return Err("not a serialized RunwayFriction FMU state (no state header)".into());
        }
        let version = u32::from_le_bytes([bytes[8], bytes[9], bytes[10], bytes[11]]);
        if version != STATE_FORMAT_VERSION {
            return Err(format!(
                "serialized FMU state format version {version}; this FMU reads version {STATE_FORMAT_VERSION}"
            ));
        }
        let mut len = [0u8; 8];
        len.copy_from_slice(&bytes[12..20]);
        let len = u64::from_le_bytes(len);
        let want = (STATE_HEADER + 8) as u64;
        if len.checked_add(want) != Some(n as u64) {
            return Err(format!(
                "the serialized FMU state is {n} bytes but its header says {} (truncated or with trailing data)",
                len.saturating_add(want)
            ));
        }
        let body = &bytes[..n - 8];
        let mut sum = [0u8; 8];
        sum.copy_from_slice(&bytes[n - 8..]);
        if fnv1a64(body) != u64::from_le_bytes(sum) {
            return Err("the serialized FMU state fails its checksum (corrupted)".into());
        }
        let s: Snapshot = ciborium::from_reader(&body[STATE_HEADER..])
            .map_err(|e| format!("not a serialized RunwayFriction FMU state: {e}"))?;
        if s.guid != vars::GUID {
            return Err(format!(
                "the serialized FMU state is from a different FMU (GUID {} instead of {})",
                s.guid,
                vars::GUID
            ));
        }
        s.check()?;
        Ok(s)
    }

    /// Structural and finiteness checks of a state from outside.
    fn check(&self) -> Result<(), String> {
        let v = &self.values;
        if v.real.len() != N_VARS
            || v.int.len() != N_VARS
            || v.boolean.len() != N_VARS
            || v.string.len() != N_VARS
        {
            return Err("the serialized FMU state has the wrong number of variables".into());
        }
        let finite = |name: &str, x: f64| {
            if x.is_finite() {
                Ok(())
            } else {
                Err(format!(
                    "the serialized FMU state is corrupt: {name} = {x} is not finite"
                ))
            }
        };
        finite("time", self.time)?;
        finite("frame clock anchor", self.clock.anchor_s)?;
        if self.clock.anchor_frame > self.clock.next_frame {
            return Err("the serialized FMU state is corrupt: its frame clock is inconsistent".into());
        }
        finite("default mass", self.default_mass_kg)?;
        if let Some(p) = &self.clock.pending {
            finite("pending frame completion", p.complete_s)?;
        }
        // Parameters and outputs are never non-finite in a live instance;
        // inputs may be (the recorder said so).
        for var in VARIABLES {
            if var.ty == VarType::Real && var.causality != Causality::Input {
                let x = v.real[var.vr as usize];
                if var.causality != Causality::Independent || self.state != State::Instantiated {
                    finite(var.name, x)?;
                }
                if let (Causality::Parameter, Some((lo, hi))) = (var.causality, var.range) {
                    if !(lo..=hi).contains(&x) {
                        return Err(format!(
                            "the serialized FMU state is corrupt: {} = {x} is outside [{lo}, {hi}]",
                            var.name
                        ));
                    }
                }
            }
        }
        let needs_estimator = match self.state {
            State::StepMode | State::Terminated => Some(true),
            State::Instantiated | State::InitializationMode => Some(false),
            State::Error | State::Fatal => None,
        };
        if needs_estimator.is_some_and(|n| n != self.estimator.is_some()) {
            return Err(format!(
                "the serialized FMU state is corrupt: state {} {} an estimator",
                self.state.name(),
                if self.estimator.is_some() {
                    "with"
                } else {
                    "without"
                }
            ));
        }
        if let Some(e) = &self.estimator {
            e.check_restored()
                .map_err(|e| format!("the serialized FMU state is corrupt: {e}"))?;
        }
        if self.calibrator.is_some() && self.estimator.is_none() {
            return Err("the serialized FMU state is corrupt: a calibrator without an estimator".into());
        }
        if let Some(c) = &self.calibrator {
            c.check_restored()
                .map_err(|e| format!("the serialized FMU state is corrupt: {e}"))?;
        }
        Ok(())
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

/// Relative tolerance on the contiguity of communication points (of one
/// frame interval), never below [`ULPS_TOLERANCE`] units of the
/// floating-point spacing of the times compared: at an epoch start time
/// (1.7e9 s) one unit is 2.4e-7 s, far above 1e-9 of a frame.
pub const STEP_TOLERANCE: f64 = 1e-9;
pub const ULPS_TOLERANCE: f64 = 16.0;

/// The spacing of f64 values at `x` (one unit in the last place).
pub fn ulp(x: f64) -> f64 {
    let x = x.abs();
    if !x.is_finite() {
        return f64::NAN;
    }
    let next = f64::from_bits(x.to_bits() + 1);
    next - x
}

/// Tolerance for "the same time" at magnitude `t`.
pub fn time_tolerance(interval: f64, t: f64) -> f64 {
    (STEP_TOLERANCE * interval).max(ULPS_TOLERANCE * ulp(t))
}

/// The states each call is allowed in: one table, checked by
/// [`Model::require`] (after the Reference FMUs' `MASK_fmi2...`). FMI 2
/// and FMI 3 share it; their state names map as documented in docs/fmu.md.
pub mod allowed {
    use super::State;

    pub type Mask = u8;
    pub const fn bit(s: State) -> Mask {
        1 << (s as u8)
    }
    const I: Mask = bit(State::Instantiated);
    const INIT: Mask = bit(State::InitializationMode);
    const STEP: Mask = bit(State::StepMode);
    const TERM: Mask = bit(State::Terminated);
    const ERR: Mask = bit(State::Error);

    pub const SETUP_EXPERIMENT: Mask = I;
    pub const ENTER_INITIALIZATION_MODE: Mask = I;
    pub const EXIT_INITIALIZATION_MODE: Mask = INIT;
    pub const DO_STEP: Mask = STEP;
    pub const TERMINATE: Mask = STEP;
    pub const RESET: Mask = I | INIT | STEP | TERM | ERR;
    pub const GET: Mask = INIT | STEP | TERM | ERR;
    pub const SET: Mask = I | INIT | STEP;
    pub const FMU_STATE: Mask = I | INIT | STEP | TERM | ERR;
    pub const DEBUG_LOGGING: Mask = I | INIT | STEP | TERM | ERR;
    /// fmi2GetRealStatus / fmi2GetBooleanStatus: FMI 2 allows the status
    /// functions from step-complete on (stepComplete, stepFailed, terminated).
    pub const GET_STATUS: Mask = STEP | TERM;
    /// Unsupported functions: logged and refused in any live state.
    pub const UNSUPPORTED: Mask = I | INIT | STEP | TERM | ERR;

    /// The table, for the documentation and the call x state tests.
    pub const TABLE: &[(&str, Mask)] = &[
        ("SetupExperiment", SETUP_EXPERIMENT),
        ("EnterInitializationMode", ENTER_INITIALIZATION_MODE),
        ("ExitInitializationMode", EXIT_INITIALIZATION_MODE),
        ("DoStep", DO_STEP),
        ("Terminate", TERMINATE),
        ("Reset", RESET),
        ("Get", GET),
        ("Set", SET),
        ("FMU state", FMU_STATE),
        ("SetDebugLogging", DEBUG_LOGGING),
        ("GetRealStatus / GetBooleanStatus", GET_STATUS),
    ];

    pub fn names(mask: Mask) -> String {
        let mut out = String::new();
        for s in State::LIVE {
            if mask & bit(*s) != 0 {
                if !out.is_empty() {
                    out.push_str(", ");
                }
                out.push_str(s.name());
            }
        }
        out
    }
}

/// A scalar type of the variable table with its storage in [`Values`]:
/// the one generic get/set.
pub trait Scalar: Copy {
    const TY: VarType;
    fn load(v: &Values, i: usize) -> Self;
    fn store(v: &mut Values, i: usize, x: Self);
    /// Parameters: `Err(reason)` when `x` is outside the variable's range.
    fn check(_var: &Var, _x: Self) -> Result<(), String> {
        Ok(())
    }
}

impl Scalar for f64 {
    const TY: VarType = VarType::Real;
    fn load(v: &Values, i: usize) -> Self {
        v.real[i]
    }
    fn store(v: &mut Values, i: usize, x: Self) {
        v.real[i] = x;
    }
    fn check(var: &Var, x: Self) -> Result<(), String> {
        match (var.causality, var.range) {
            (Causality::Parameter, Some((lo, hi))) if !(x >= lo && x <= hi) => Err(format!(
                "{x} is outside its range [{lo}, {hi}]{}",
                var.unit.map(|u| format!(" {u}")).unwrap_or_default()
            )),
            _ => Ok(()),
        }
    }
}

impl Scalar for i32 {
    const TY: VarType = VarType::Integer;
    fn load(v: &Values, i: usize) -> Self {
        v.int[i]
    }
    fn store(v: &mut Values, i: usize, x: Self) {
        v.int[i] = x;
    }
    fn check(var: &Var, x: Self) -> Result<(), String> {
        match var.range {
            Some((lo, hi)) if !(f64::from(x) >= lo && f64::from(x) <= hi) => {
                Err(format!("{x} is outside its range [{lo}, {hi}]"))
            }
            _ => Ok(()),
        }
    }
}

impl Scalar for bool {
    const TY: VarType = VarType::Boolean;
    fn load(v: &Values, i: usize) -> Self {
        v.boolean[i]
    }
    fn store(v: &mut Values, i: usize, x: Self) {
        v.boolean[i] = x;
    }
}

/// One FMU instance.
pub struct Model {
    pub instance_name: String,
    logger: Box<dyn Logger>,
    pub debug_logging: bool,
    state: State,
    resource_dir: Option<PathBuf>,
    values: Values,
    /// The String variables as C strings for GetString (pointers valid until
    /// the next Set, Reset or state restore), rebuilt only when they change.
    c_strings: Vec<CString>,
    estimator: Option<Estimator>,
    calibrator: Option<Box<OnlineCalibrator>>,
    time: f64,
    clock: FrameClock,
    default_mass_kg: f64,
    /// Which aircraft override parameters the host has set (by position in
    /// [`vars::AIRCRAFT_OVERRIDES`]).
    host_set: OverridesSet,
}

/// Which of the aircraft override parameters the host has set.
pub type OverridesSet = [bool; N_OVERRIDES];
pub const N_OVERRIDES: usize = (vars::AIRCRAFT_OVERRIDES.end - vars::AIRCRAFT_OVERRIDES.start) as usize;

/// Which kind of access a call needs.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Access {
    Get,
    Set,
}

fn c_strings_of(values: &Values) -> Vec<CString> {
    values
        .string
        .iter()
        .map(|s| CString::new(s.replace('\0', " ")).unwrap_or_default())
        .collect()
}

impl Model {
    pub fn new(
        instance_name: &str,
        resource_dir: Option<PathBuf>,
        logger: Box<dyn Logger>,
        debug: bool,
    ) -> Self {
        let values = Values::start();
        Model {
            instance_name: instance_name.to_string(),
            logger,
            debug_logging: debug,
            state: State::Instantiated,
            resource_dir,
            c_strings: c_strings_of(&values),
            values,
            estimator: None,
            calibrator: None,
            time: 0.0,
            clock: FrameClock::new(0.0),
            default_mass_kg: 0.0,
            host_set: [false; N_OVERRIDES],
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
    pub fn calibrator(&self) -> Option<&OnlineCalibrator> {
        self.calibrator.as_deref()
    }
    pub fn clock(&self) -> &FrameClock {
        &self.clock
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

    fn refuse(&mut self, call: &str, mask: allowed::Mask) -> Status {
        if self.state == State::Fatal {
            self.logger.log(
                Status::Fatal,
                "logStatusFatal",
                &format!("{call}: the instance is in state Fatal; only FreeInstance is allowed"),
            );
            return Status::Fatal;
        }
        let msg = format!(
            "{call}: not allowed in state {} (allowed in: {})",
            self.state.name(),
            allowed::names(mask)
        );
        self.error(&msg)
    }

    /// The one guard: is `call` allowed in the current state (per [`allowed`])?
    pub fn require(&mut self, call: &str, mask: allowed::Mask) -> Result<(), Status> {
        if mask & allowed::bit(self.state) != 0 {
            Ok(())
        } else {
            Err(self.refuse(call, mask))
        }
    }

    /// As [`Self::require`], but a refusal leaves the state as it is (for
    /// unsupported functions and FMU-state calls whose failure the standard
    /// does not make an instance error).
    pub fn require_keep_state(&mut self, call: &str, mask: allowed::Mask) -> Result<(), Status> {
        if mask & allowed::bit(self.state) != 0 {
            return Ok(());
        }
        if self.state == State::Fatal {
            return Err(self.refuse(call, mask));
        }
        Err(self.error_keep_state(&format!(
            "{call}: not allowed in state {} (allowed in: {})",
            self.state.name(),
            allowed::names(mask)
        )))
    }

    // ---- life cycle -------------------------------------------------------

    pub fn setup_experiment(&mut self, call: &str, start_time: f64) -> Status {
        if let Err(s) = self.require(call, allowed::SETUP_EXPERIMENT) {
            return s;
        }
        if !start_time.is_finite() {
            return self.error(&format!("{call}: start time {start_time} is not finite"));
        }
        self.time = start_time;
        self.clock = FrameClock::new(start_time);
        self.values.real[vr::TIME as usize] = start_time;
        Status::Ok
    }

    pub fn enter_initialization_mode(&mut self, call: &str) -> Status {
        if let Err(s) = self.require(call, allowed::ENTER_INITIALIZATION_MODE) {
            return s;
        }
        self.state = State::InitializationMode;
        self.preview_aircraft();
        // Outputs are calculated initial unknowns: what a master reads in
        // initialization mode is the warming-up estimate, as after it,
        // stamped like the first frame's (start less the filter delay) so
        // that estimate_time never steps back.
        let t = self.time - self.configured_delay_s();
        let e = Estimate {
            time_s: t,
            status: status::WARMING_UP,
            ..Estimate::default()
        };
        self.write_outputs(&e, &e);
        Status::Ok
    }

    pub fn exit_initialization_mode(&mut self, call: &str) -> Status {
        if let Err(s) = self.require(call, allowed::EXIT_INITIALIZATION_MODE) {
            return s;
        }
        match self.build_estimator() {
            Ok((est, ignored)) => {
                self.debug(&format!(
                    "{call}: aircraft `{}`, frame interval {} s, delay {} s",
                    est.aircraft().name,
                    est.config().sample_interval_s,
                    est.delay_s()
                ));
                let t = self.time - est.delay_s();
                self.calibrator = None;
                if self.values.boolean[vr::ONLINE_CALIBRATION as usize] {
                    match OnlineCalibrator::new(
                        est.aircraft().clone(),
                        est.config().clone(),
                        OnlineConfig::default(),
                    ) {
                        Ok(c) => self.calibrator = Some(Box::new(c)),
                        Err(e) => return self.error(&format!("{call}: online calibration: {e}")),
                    }
                }
                self.estimator = Some(est);
                let e = Estimate {
                    time_s: t,
                    status: status::WARMING_UP,
                    ..Estimate::default()
                };
                self.write_outputs(&e, &e);
                self.state = State::StepMode;
                let mut status = Status::Ok;
                for w in &ignored {
                    status = self.warning(&format!("{call}: {w}"));
                }
                status
            }
            Err(msg) => self.error(&format!("{call}: {msg}")),
        }
    }

    pub fn terminate(&mut self, call: &str) -> Status {
        if let Err(s) = self.require(call, allowed::TERMINATE) {
            return s;
        }
        self.state = State::Terminated;
        Status::Ok
    }

    /// Back to the freshly instantiated state (name, logger, resources and
    /// debug logging stay).
    pub fn reset(&mut self, call: &str) -> Status {
        if let Err(s) = self.require(call, allowed::RESET) {
            return s;
        }
        self.state = State::Instantiated;
        self.values = Values::start();
        self.c_strings = c_strings_of(&self.values);
        self.estimator = None;
        self.calibrator = None;
        self.time = 0.0;
        self.clock = FrameClock::new(0.0);
        self.default_mass_kg = 0.0;
        self.host_set = [false; N_OVERRIDES];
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
        crate::aircraft_file::load(&path)
    }

    /// Show the aircraft file's values through the override parameters the
    /// host has not set (quietly: a file that cannot be read now is
    /// reported by ExitInitializationMode).
    fn preview_aircraft(&mut self) {
        if let Ok(mut a) = self.resolve_aircraft() {
            for (k, r) in vars::AIRCRAFT_OVERRIDES.enumerate() {
                if !self.host_set[k] {
                    self.values.real[r as usize] = *aircraft_field(&mut a, k);
                }
            }
        }
    }

    /// The aircraft file with the switched-on overrides applied, and the
    /// warnings for parameters set without their switch.
    fn effective_aircraft(&mut self) -> Result<(Aircraft, Vec<String>), String> {
        let mut aircraft = self.resolve_aircraft()?;
        let mut ignored = Vec::new();
        for (k, r) in vars::AIRCRAFT_OVERRIDES.enumerate() {
            let switch = vars::override_switch(k);
            if !self.host_set[k] {
                continue;
            }
            let value = self.values.real[r as usize];
            let field = aircraft_field(&mut aircraft, k);
            if self.values.boolean[switch as usize] {
                *field = value;
            } else if value.to_bits() != field.to_bits() {
                let name = vars::by_vr(r).map_or("?", |v| v.name);
                let sw = vars::by_vr(switch).map_or("?", |v| v.name);
                ignored.push(format!(
                    "parameter {name} = {value} was set but {sw} is false: the aircraft file's {} is used (set {sw} = true to override it)",
                    *field
                ));
            }
        }
        Ok((aircraft, ignored))
    }

    /// The estimator settings from the parameters.
    fn config(&self) -> Result<EstimatorConfig, String> {
        let real = |r: u32| self.values.real[r as usize];
        let window = self.values.int[vr::FILTER_WINDOW as usize];
        if window < 0 {
            return Err(format!(
                "parameter filter_window = {window}: must be 0 (derive it from filter_window_duration) or odd, from 3 to 129"
            ));
        }
        Ok(EstimatorConfig {
            sample_interval_s: real(vr::FDR_INTERVAL),
            filter_window_s: real(vr::FILTER_WINDOW_DURATION),
            filter_window_samples: usize::try_from(window).unwrap_or(0),
            smooth_measurements: self.values.boolean[vr::SMOOTH_MEASUREMENTS as usize],
            runway: RunwayOrientation {
                heading_rad: real(vr::RUNWAY_HEADING),
                gradient_rad: real(vr::RUNWAY_GRADIENT),
            },
            min_total_load_fraction: real(vr::MIN_TOTAL_LOAD_FRACTION),
            min_gear_load_fraction: real(vr::MIN_GEAR_LOAD_FRACTION),
            min_gear_static_fraction: real(vr::MIN_GEAR_STATIC_FRACTION),
            min_ground_speed_mps: real(vr::MIN_GROUND_SPEED),
            use_external_aero: self.values.boolean[vr::USE_EXTERNAL_AERO as usize],
            max_brake_pressure_pa: real(vr::MAX_BRAKE_PRESSURE),
        })
    }

    /// The filter delay the parameters give (0 when they are invalid: the
    /// error is reported by ExitInitializationMode).
    fn configured_delay_s(&self) -> f64 {
        self.config()
            .ok()
            .and_then(|c| {
                c.window_samples()
                    .ok()
                    .map(|n| (n / 2) as f64 * c.sample_interval_s)
            })
            .unwrap_or(0.0)
    }

    fn build_estimator(&mut self) -> Result<(Estimator, Vec<String>), String> {
        let (aircraft, ignored) = self.effective_aircraft()?;
        let origin = format!(
            "{} with the FMU's parameter overrides",
            self.values.string[vr::AIRCRAFT_FILE as usize]
        );
        aircraft.validate(&origin).map_err(|e| e.to_string())?;
        let config = self.config()?;
        let est = Estimator::new(aircraft, config).map_err(|e| e.to_string())?;
        // Report the effective aircraft values through the override parameters.
        let mut a = est.aircraft().clone();
        for (k, r) in vars::AIRCRAFT_OVERRIDES.enumerate() {
            self.values.real[r as usize] = *aircraft_field(&mut a, k);
        }
        self.default_mass_kg = a.mass.mass_kg;
        Ok((est, ignored))
    }

    // ---- variable access ---------------------------------------------------

    /// Check one value reference for a Get or Set of type `ty`; nothing is
    /// read or written.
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

    fn check_lengths(&mut self, call: &str, nvr: usize, nvalues: usize) -> Result<(), Status> {
        if nvr != nvalues {
            return Err(self.error(&format!(
                "{call}: {nvr} value references but {nvalues} values (all variables here are scalars)"
            )));
        }
        Ok(())
    }

    /// Get: every value reference is checked before anything is written;
    /// `conv` turns the stored value into the host's type. Allocates nothing.
    pub fn get<T: Scalar, C>(
        &mut self,
        call: &str,
        vrs: &[u32],
        out: &mut [C],
        conv: impl Fn(T) -> C,
    ) -> Status {
        if let Err(s) = self.require(call, allowed::GET) {
            return s;
        }
        if let Err(s) = self.check_lengths(call, vrs.len(), out.len()) {
            return s;
        }
        for r in vrs {
            if let Err(s) = self.lookup(call, *r, T::TY, Access::Get) {
                return s;
            }
        }
        for (r, o) in vrs.iter().zip(out.iter_mut()) {
            *o = conv(T::load(&self.values, *r as usize));
        }
        Status::Ok
    }

    /// Set: every value reference and value is checked before anything is
    /// stored (a refused call changes nothing). Allocates nothing.
    pub fn set<T: Scalar, C: Copy>(
        &mut self,
        call: &str,
        vrs: &[u32],
        values: &[C],
        conv: impl Fn(C) -> T,
    ) -> Status {
        if let Err(s) = self.require(call, allowed::SET) {
            return s;
        }
        if let Err(s) = self.check_lengths(call, vrs.len(), values.len()) {
            return s;
        }
        for (r, v) in vrs.iter().zip(values) {
            let var = match self.lookup(call, *r, T::TY, Access::Set) {
                Ok(var) => var,
                Err(s) => return s,
            };
            if let Err(why) = T::check(var, conv(*v)) {
                return self.error(&format!(
                    "{call}: parameter `{}` (value reference {r}) = {why}",
                    var.name
                ));
            }
        }
        for (r, v) in vrs.iter().zip(values) {
            T::store(&mut self.values, *r as usize, conv(*v));
            if vars::AIRCRAFT_OVERRIDES.contains(r) {
                self.host_set[(*r - vars::AIRCRAFT_OVERRIDES.start) as usize] = true;
            }
        }
        Status::Ok
    }

    pub fn get_real(&mut self, call: &str, vrs: &[u32], out: &mut [f64]) -> Status {
        self.get(call, vrs, out, |x: f64| x)
    }
    pub fn set_real(&mut self, call: &str, vrs: &[u32], values: &[f64]) -> Status {
        self.set(call, vrs, values, |x: f64| x)
    }
    pub fn get_integer(&mut self, call: &str, vrs: &[u32], out: &mut [i32]) -> Status {
        self.get(call, vrs, out, |x: i32| x)
    }
    pub fn set_integer(&mut self, call: &str, vrs: &[u32], values: &[i32]) -> Status {
        self.set(call, vrs, values, |x: i32| x)
    }

    /// GetString: the C string pointers into `out` (valid until the next Set
    /// of that string, Reset, state restore or FreeInstance). Allocates nothing.
    pub fn get_string(&mut self, call: &str, vrs: &[u32], out: &mut [*const c_char]) -> Status {
        self.get_string_with(call, vrs, out.len(), |k, p| out[k] = p)
    }

    /// As [`Self::get_string`], writing through `put(index, pointer)`.
    pub fn get_string_with(
        &mut self,
        call: &str,
        vrs: &[u32],
        n_out: usize,
        mut put: impl FnMut(usize, *const c_char),
    ) -> Status {
        if let Err(s) = self.require(call, allowed::GET) {
            return s;
        }
        if let Err(s) = self.check_lengths(call, vrs.len(), n_out) {
            return s;
        }
        for r in vrs {
            if let Err(s) = self.lookup(call, *r, VarType::String, Access::Get) {
                return s;
            }
        }
        for (k, r) in vrs.iter().enumerate() {
            put(k, self.c_strings[*r as usize].as_ptr());
        }
        Status::Ok
    }

    /// SetString from host C strings: all value references and pointers are
    /// checked first; then each string is copied into its variable's storage.
    pub fn set_string(&mut self, call: &str, vrs: &[u32], values: &[Option<&CStr>]) -> Status {
        if let Err(s) = self.require(call, allowed::SET) {
            return s;
        }
        if let Err(s) = self.check_lengths(call, vrs.len(), values.len()) {
            return s;
        }
        self.set_string_checked(call, vrs, |k| values[k])
    }

    /// SetString with the `k`-th value from `value(k)` (None for NULL).
    pub fn set_string_with<'a>(
        &mut self,
        call: &str,
        vrs: &[u32],
        n_values: usize,
        value: impl Fn(usize) -> Option<&'a CStr>,
    ) -> Status {
        if let Err(s) = self.require(call, allowed::SET) {
            return s;
        }
        if let Err(s) = self.check_lengths(call, vrs.len(), n_values) {
            return s;
        }
        self.set_string_checked(call, vrs, value)
    }

    fn set_string_checked<'a>(
        &mut self,
        call: &str,
        vrs: &[u32],
        value: impl Fn(usize) -> Option<&'a CStr>,
    ) -> Status {
        for (k, r) in vrs.iter().enumerate() {
            if let Err(s) = self.lookup(call, *r, VarType::String, Access::Set) {
                return s;
            }
            if value(k).is_none() {
                return self.error(&format!("{call}: value for value reference {r} is NULL"));
            }
            if value(k).map_or(0, |c| c.to_bytes().len()) > MAX_STRING_BYTES {
                return self.error(&format!(
                    "{call}: value for value reference {r} is longer than {MAX_STRING_BYTES} bytes"
                ));
            }
        }
        for (k, r) in vrs.iter().enumerate() {
            if let Some(c) = value(k) {
                let i = *r as usize;
                let text = c.to_string_lossy();
                let dst = &mut self.values.string[i];
                dst.clear();
                dst.push_str(&text);
                self.c_strings[i] = c.to_owned();
            }
        }
        if vrs.contains(&vr::AIRCRAFT_FILE) && self.state == State::InitializationMode {
            self.preview_aircraft();
        }
        Status::Ok
    }

    // ---- stepping ----------------------------------------------------------

    /// Input `v`, or NaN when it lies outside its plausible range (the
    /// estimator then holds the last good frame, with status bit 2).
    fn input(&self, v: u32) -> f64 {
        let x = self.values.real[v as usize];
        match VARIABLES[v as usize].plausible {
            Some((lo, hi)) if !(x >= lo && x <= hi) => f64::NAN,
            _ => x,
        }
    }

    /// The FDR frame the current inputs describe, stamped `time_s`.
    pub fn sample(&self, time_s: f64) -> FdrSample {
        let r = |v: u32| self.input(v);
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
            elevator_rad: r(vr::ELEVATOR),
            stabiliser_rad: r(vr::STABILISER),
            brake_pressure_pa: b(vr::BRAKE_PRESSURE_AVAILABLE)
                .then(|| [r(vr::BRAKE_PRESSURE_LEFT), r(vr::BRAKE_PRESSURE_RIGHT)]),
            antiskid_active: b(vr::ANTISKID_ACTIVE_KNOWN).then(|| b(vr::ANTISKID_ACTIVE)),
            main_wheel_speed_mps: b(vr::WHEEL_SPEEDS_AVAILABLE)
                .then(|| [r(vr::WHEEL_SPEED_LEFT), r(vr::WHEEL_SPEED_RIGHT)]),
            on_ground: b(vr::ON_GROUND_KNOWN).then(|| b(vr::ON_GROUND)),
            height_above_runway_m: self.height_above_runway_m(),
            external_aero: (b(vr::USE_EXTERNAL_AERO) && b(vr::EXT_AERO_AVAILABLE)).then(|| ExternalAero {
                force_body_n: v3(vr::EXT_AERO_FORCE_X),
                moment_body_n_m: v3(vr::EXT_AERO_MOMENT_X),
            }),
        }
    }

    /// The frame's height of the aerodynamic reference above the runway:
    /// the measured one with `height_above_runway_available`; else, on an
    /// airborne frame (the air/ground discrete recorded and saying air) with
    /// `runway_pressure_altitude_available`, the on-ground height plus the
    /// pressure altitude above the runway's
    /// ([`height::height_from_pressure_altitude`], the offline calibration's
    /// formula), capped at the input's plausible maximum (ground effect is
    /// nil far below it); else none (the estimator uses the on-ground
    /// height). On-ground frames keep the gear's height: a barometric one
    /// would add the pressure altitude's noise to the ground roll's ground
    /// effect. The estimator sees the derived height too: on an airborne
    /// frame it changes only the ground effect of an estimate that is not
    /// valid anyway (status bit 4), and the calibrator's approach rows need
    /// it ([`estimator::calibrate::segments`]).
    fn height_above_runway_m(&self) -> Option<f64> {
        let b = |v: u32| self.values.boolean[v as usize];
        if b(vr::HEIGHT_AVAILABLE) {
            return Some(self.input(vr::HEIGHT_ABOVE_RUNWAY));
        }
        let airborne = b(vr::ON_GROUND_KNOWN) && !b(vr::ON_GROUND);
        if !(airborne && b(vr::RUNWAY_PRESSURE_ALTITUDE_AVAILABLE)) {
            return None;
        }
        let on_ground_m = self.estimator.as_ref()?.aircraft().aero_height_on_ground_m();
        let h = height::height_from_pressure_altitude(
            on_ground_m,
            self.input(vr::PRESSURE_ALTITUDE),
            self.values.real[vr::RUNWAY_PRESSURE_ALTITUDE as usize],
        );
        let max_m = VARIABLES[vr::HEIGHT_ABOVE_RUNWAY as usize]
            .plausible
            .map_or(f64::INFINITY, |(_, hi)| hi);
        // NaN (an implausible pressure altitude) stays NaN: the frame is
        // then invalid for its pressure altitude anyway.
        Some(if h > max_m { max_m } else { h })
    }

    fn write_outputs(&mut self, e: &Estimate, uncalibrated: &Estimate) {
        self.write_calibration_outputs(uncalibrated);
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
        r[vr::MU_BRAKING_SIGMA as usize] = e.mu_braking_sigma;
        r[vr::ESTIMATE_TIME as usize] = e.time_s;
        self.values.boolean[vr::VALID as usize] = e.valid;
        self.values.int[vr::STATUS as usize] = e.status as i32;
        self.values.boolean[vr::FRICTION_LIMITED as usize] = e.friction_limited.limited;
        self.values.int[vr::FRICTION_LIMITED_EVIDENCE as usize] = e.friction_limited.evidence.code();
    }

    /// The uncalibrated mu and the calibrator's state and factors (the
    /// prior values, state 0, when calibration is off).
    fn write_calibration_outputs(&mut self, uncalibrated: &Estimate) {
        let r = &mut self.values.real;
        let int = &mut self.values.int;
        r[vr::MU_LONGITUDINAL_UNCALIBRATED as usize] = uncalibrated.mu_longitudinal;
        r[vr::MU_BRAKING_UNCALIBRATED as usize] = uncalibrated.mu_braking;
        let Some(c) = self.calibrator.as_deref() else {
            int[vr::CALIBRATION_STATE as usize] = 0;
            for (base, kinds) in [
                (vr::APPROACH_FACTORS, &vars::APPROACH_FACTORS[..]),
                (vr::GROUND_ROLL_FACTORS, &vars::GROUND_ROLL_FACTORS[..]),
                (
                    vr::GROUND_ROLL_COUPLED_FACTORS,
                    &vars::GROUND_ROLL_COUPLED_FACTORS[..],
                ),
            ] {
                for (i, k) in kinds.iter().enumerate() {
                    let v = (base + 3 * i as u32) as usize;
                    r[v] = k.identity();
                    r[v + 1] = 0.0;
                    int[v + 2] = 0;
                }
            }
            r[vr::GROUND_ROLL_CORRECTION as usize] = 0.0;
            r[vr::GROUND_ROLL_CORRECTION_SIGMA as usize] = 0.0;
            return;
        };
        let rep = c.report();
        int[vr::CALIBRATION_STATE as usize] = rep.state.code();
        for (base, kinds, fit) in [
            (vr::APPROACH_FACTORS, &vars::APPROACH_FACTORS[..], &rep.approach),
            (
                vr::GROUND_ROLL_FACTORS,
                &vars::GROUND_ROLL_FACTORS[..],
                &rep.ground,
            ),
            (
                vr::GROUND_ROLL_COUPLED_FACTORS,
                &vars::GROUND_ROLL_COUPLED_FACTORS[..],
                &rep.ground,
            ),
        ] {
            for (i, k) in kinds.iter().enumerate() {
                let v = (base + 3 * i as u32) as usize;
                let f = fit.factor(*k);
                r[v] = finite_or(f.value, k.identity());
                r[v + 1] = finite_or(f.sigma, 0.0);
                int[v + 2] = f.status_code();
            }
        }
        r[vr::GROUND_ROLL_CORRECTION as usize] = finite_or(rep.ground_correction_n, 0.0);
        r[vr::GROUND_ROLL_CORRECTION_SIGMA as usize] = finite_or(rep.ground_correction_sigma_n, 0.0);
    }

    /// One communication step from `t` = currentCommunicationPoint to `t + h`.
    ///
    /// The FMU keeps its own frame clock ([`FrameClock`]): frame `k` is the
    /// instant `t_k = start + k * fdr_interval`. **Sample-and-hold at the
    /// communication point**: frame `k` takes the inputs as they stand at
    /// the first communication point at or after `t_k` (within
    /// [`time_tolerance`]), stamped `t_k`. Its estimate is held and written
    /// to the outputs when the frame completes, at `t_k + fdr_interval`;
    /// between completions the outputs hold. So the outputs at host time `T`
    /// are those of the last frame completed by `T`, whatever the host's
    /// step, and a host that sets the recorder's latest frame at each point
    /// gets the same estimates at any step up to one frame.
    ///
    /// A step after which more than one frame instant would be due at the
    /// next communication point (in effect `h > fdr_interval`) is refused
    /// before anything changes: the inputs of the frames in between do not
    /// exist, and the FMU does not invent them.
    pub fn do_step(&mut self, call: &str, t: f64, h: f64) -> Status {
        if let Err(s) = self.require(call, allowed::DO_STEP) {
            return s;
        }
        if !t.is_finite() {
            return self.error(&format!("{call}: currentCommunicationPoint {t} is not finite"));
        }
        if !(h.is_finite() && h > 0.0) {
            return self.error(&format!(
                "{call}: communicationStepSize {h} s: must be a positive finite number"
            ));
        }
        let interval = self.values.real[vr::FDR_INTERVAL as usize];
        let end = t + h;
        let tol = time_tolerance(interval, t.abs().max(end.abs()));
        // Co-simulation time is continuous: each step starts where the last
        // one ended (a master that skips or repeats a point would feed the
        // filter unevenly spaced frames).
        if (t - self.time).abs() > tol {
            return self.error(&format!(
                "{call}: currentCommunicationPoint {t} s is not the end of the previous step ({} s)",
                self.time
            ));
        }
        let k = self.clock.next_frame;
        let due = self.clock.instant(k, interval);
        let takes_frame = due <= t + tol;
        let mut clock = self.clock;
        if takes_frame && (due - t).abs() <= tol {
            clock.anchor_s = t;
            clock.anchor_frame = k;
        }
        let first_left = if takes_frame { k + 1 } else { k };
        let after_next = clock.instant(first_left + 1, interval);
        if after_next <= end + tol {
            return self.error(&format!(
                "{call}: the step from {t} s to {end} s (communicationStepSize {h} s) is longer than one FDR frame \
                 (fdr_interval = {interval} s): the frames at {} s and {after_next} s would both fall due at its end, \
                 and only one set of inputs can be given there. Use communication steps of at most fdr_interval \
                 (any size up to it is fine; fdr_interval itself is the most efficient)",
                clock.instant(first_left, interval)
            ));
        }
        if takes_frame {
            let sample = self.sample(clock.instant(k, interval));
            let Some(est) = self.estimator.as_mut() else {
                return self.error(&format!("{call}: no estimator (internal error)"));
            };
            let e = est.step(&sample);
            let shown = match self.calibrator.as_deref_mut() {
                Some(c) => c.step(&sample),
                None => e,
            };
            clock.pending = Some(Pending {
                complete_s: clock.instant(k + 1, interval),
                estimate: shown,
                uncalibrated: e,
            });
            clock.next_frame = k + 1;
        }
        if let Some(p) = clock.pending {
            if p.complete_s <= end + tol {
                self.write_outputs(&p.estimate, &p.uncalibrated);
                clock.pending = None;
            }
        }
        self.clock = clock;
        self.time = end;
        self.values.real[vr::TIME as usize] = end;
        Status::Ok
    }

    // ---- FMU state -------------------------------------------------------------

    pub fn snapshot(&mut self, call: &str) -> Result<Snapshot, Status> {
        self.require_keep_state(call, allowed::FMU_STATE)?;
        Ok(Snapshot {
            guid: vars::GUID.to_string(),
            state: self.state,
            values: self.values.clone(),
            estimator: self.estimator.clone(),
            calibrator: self.calibrator.clone(),
            time: self.time,
            clock: self.clock,
            default_mass_kg: self.default_mass_kg,
            host_set: self.host_set,
        })
    }

    /// Overwrite `target` in place (the FMI "update an existing state" case).
    pub fn snapshot_into(&mut self, call: &str, target: &mut Snapshot) -> Status {
        if let Err(s) = self.require_keep_state(call, allowed::FMU_STATE) {
            return s;
        }
        target.guid.clear();
        target.guid.push_str(vars::GUID);
        target.state = self.state;
        target.values.clone_from(&self.values);
        target.estimator.clone_from(&self.estimator);
        target.calibrator.clone_from(&self.calibrator);
        target.time = self.time;
        target.clock = self.clock;
        target.default_mass_kg = self.default_mass_kg;
        target.host_set = self.host_set;
        Status::Ok
    }

    pub fn restore(&mut self, call: &str, s: &Snapshot) -> Status {
        if let Err(st) = self.require_keep_state(call, allowed::FMU_STATE) {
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
        self.c_strings = c_strings_of(&self.values);
        self.estimator.clone_from(&s.estimator);
        self.calibrator.clone_from(&s.calibrator);
        if let Some(c) = self.calibrator.as_deref_mut() {
            c.reserve();
        }
        self.time = s.time;
        self.clock = s.clock;
        self.default_mass_kg = s.default_mass_kg;
        self.host_set = s.host_set;
        Status::Ok
    }

    pub fn check_state_call(&mut self, call: &str) -> Result<(), Status> {
        self.require_keep_state(call, allowed::FMU_STATE)
    }
}

/// `x`, or `fallback` when not finite (an output is never NaN).
fn finite_or(x: f64, fallback: f64) -> f64 {
    if x.is_finite() {
        x
    } else {
        fallback
    }
}

/// The longest String value SetString accepts (an aircraft file path).
pub const MAX_STRING_BYTES: usize = 64 * 1024;
