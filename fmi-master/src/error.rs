//! Errors of the co-simulation master.

use std::fmt;
use std::path::PathBuf;

/// Status returned by an FMI function (FMI 2 and FMI 3 share the codes 0–4;
/// `Pending` exists only in FMI 2).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FmiStatus {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
    Pending,
    /// A code outside the standard (a broken FMU).
    Unknown(u32),
}

impl FmiStatus {
    pub(crate) fn from_raw(code: u32) -> Self {
        match code {
            0 => FmiStatus::Ok,
            1 => FmiStatus::Warning,
            2 => FmiStatus::Discard,
            3 => FmiStatus::Error,
            4 => FmiStatus::Fatal,
            5 => FmiStatus::Pending,
            other => FmiStatus::Unknown(other),
        }
    }

    /// `Ok` and `Warning` let the simulation go on; everything else is an
    /// error for this master (it does not support asynchronous `Pending`
    /// steps, and a `Discard`ed step did not reach the requested time).
    pub(crate) fn is_success(self) -> bool {
        matches!(self, FmiStatus::Ok | FmiStatus::Warning)
    }
}

impl fmt::Display for FmiStatus {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FmiStatus::Ok => f.write_str("OK"),
            FmiStatus::Warning => f.write_str("Warning"),
            FmiStatus::Discard => f.write_str("Discard"),
            FmiStatus::Error => f.write_str("Error"),
            FmiStatus::Fatal => f.write_str("Fatal"),
            FmiStatus::Pending => f.write_str("Pending"),
            FmiStatus::Unknown(c) => write!(f, "unknown status {c}"),
        }
    }
}

/// The FMU's log lines, for an error message.
pub struct LogLines<'a>(pub &'a [String]);

impl fmt::Display for LogLines<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.0.is_empty() {
            return f.write_str(" (the FMU logged nothing)");
        }
        f.write_str("; FMU log: ")?;
        for (i, m) in self.0.iter().enumerate() {
            if i > 0 {
                f.write_str(" | ")?;
            }
            f.write_str(m)?;
        }
        Ok(())
    }
}

/// Everything that can go wrong loading or driving an FMU.
///
/// Errors of an FMI call carry the call, the status and the messages the FMU
/// logged during that call, so a caller can stop a run with the FMU's own
/// explanation (`Display` includes them).
#[derive(Debug, thiserror::Error)]
pub enum MasterError {
    /// The .fmu file could not be opened or read.
    #[error("cannot open FMU {}: {source}", path.display())]
    Open { path: PathBuf, source: std::io::Error },

    /// The archive or its model description is not a usable FMU of the
    /// requested FMI version.
    #[error("cannot import FMU {}: {message}", path.display())]
    Import { path: PathBuf, message: String },

    /// The shared library is missing, cannot be loaded, or lacks a function.
    #[error("cannot load the binary of FMU {}: {message}", path.display())]
    Binary { path: PathBuf, message: String },

    /// The instantiate function returned a null instance.
    #[error("{call} of FMU {} returned no instance{}", path.display(), LogLines(log))]
    Instantiate {
        call: &'static str,
        path: PathBuf,
        log: Vec<String>,
    },

    /// No variable of that name in the model description.
    #[error("FMU {} has no variable named `{name}`", path.display())]
    VariableNotFound { name: String, path: PathBuf },

    /// The variable exists but has another type than the accessor needs.
    #[error("variable `{name}` of FMU {} is {actual}, not {expected}", path.display())]
    WrongType {
        name: String,
        path: PathBuf,
        expected: &'static str,
        actual: &'static str,
    },

    /// An FMI function returned a status other than OK or Warning.
    #[error("{call} returned {status}{}", LogLines(log))]
    Call {
        call: &'static str,
        status: FmiStatus,
        log: Vec<String>,
    },

    /// The FMU asked to end the simulation (FMI 3 `terminateSimulation`).
    #[error("{call}: the FMU requested to terminate the simulation{}", LogLines(log))]
    TerminateRequested { call: &'static str, log: Vec<String> },

    /// A call with arguments the master refuses before reaching the FMU.
    #[error("invalid argument to {call}: {message}")]
    InvalidArgument { call: &'static str, message: String },

    /// The FMU returned Fatal earlier; the standard forbids any further call.
    #[error("{call}: the FMU returned Fatal earlier; no further FMI call is allowed")]
    AfterFatal { call: &'static str },
}

impl MasterError {
    /// The FMI status, for errors of an FMI call.
    pub fn status(&self) -> Option<FmiStatus> {
        match self {
            MasterError::Call { status, .. } => Some(*status),
            _ => None,
        }
    }

    /// The FMU's own log messages attached to this error (empty if none).
    pub fn fmu_log(&self) -> &[String] {
        match self {
            MasterError::Call { log, .. }
            | MasterError::Instantiate { log, .. }
            | MasterError::TerminateRequested { log, .. } => log,
            _ => &[],
        }
    }

    /// The FMI function that failed, for errors of an FMI call.
    pub fn call(&self) -> Option<&'static str> {
        match self {
            MasterError::Call { call, .. }
            | MasterError::Instantiate { call, .. }
            | MasterError::TerminateRequested { call, .. }
            | MasterError::InvalidArgument { call, .. }
            | MasterError::AfterFatal { call } => Some(call),
            _ => None,
        }
    }
}
