//! Capture of the FMU's log messages.
//!
//! The FMU reports what went wrong only through its logger callback, so the
//! master installs its own callbacks (instead of the `fmi` crate's, which
//! forward to the process-global `log` facade with a null environment and
//! cannot tell two instances apart). Each instance gets a heap-pinned
//! [`LogSink`] whose address is passed to the FMU as the component / instance
//! environment; the callbacks append to that sink only.
//!
//! The callbacks run inside FMU code, across an `extern "C"` boundary, so they
//! must never unwind: they do not allocate more than the message, they accept
//! null pointers and invalid UTF-8, and they recover a poisoned mutex.

use std::collections::VecDeque;
use std::ffi::{c_char, c_uint, c_void, CStr};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Mutex;

use crate::FmiStatus;

/// Messages kept before the oldest is dropped (a chatty FMU must not grow the
/// buffer without bound in a long run).
pub const LOG_CAPACITY: usize = 4096;

/// Messages copied into an error when the failing call itself logged nothing.
const CONTEXT_MESSAGES: usize = 8;

/// One instance's message buffer. Shared by the FMU callbacks (through the
/// environment pointer) and the owning `CoSimFmu`.
#[derive(Debug, Default)]
pub(crate) struct LogSink {
    messages: Mutex<VecDeque<(u64, String)>>,
    /// Sequence number the next message will get; read lock-free before every
    /// FMI call so an error can pick exactly the messages that call produced.
    next_seq: AtomicU64,
}

impl LogSink {
    /// Sequence mark to pass to [`LogSink::since`] after a call.
    #[inline]
    pub(crate) fn mark(&self) -> u64 {
        self.next_seq.load(Ordering::Acquire)
    }

    pub(crate) fn push(&self, text: String) {
        let mut q = self.messages.lock().unwrap_or_else(|p| p.into_inner());
        let seq = self.next_seq.load(Ordering::Relaxed);
        if q.len() == LOG_CAPACITY {
            q.pop_front();
        }
        q.push_back((seq, text));
        self.next_seq.store(seq + 1, Ordering::Release);
    }

    /// Messages logged at or after `mark` (copies; the buffer is not drained).
    /// When there are none, the last few messages, as context.
    pub(crate) fn since(&self, mark: u64) -> Vec<String> {
        let q = self.messages.lock().unwrap_or_else(|p| p.into_inner());
        let new: Vec<String> = q
            .iter()
            .filter(|(s, _)| *s >= mark)
            .map(|(_, m)| m.clone())
            .collect();
        if !new.is_empty() {
            return new;
        }
        let skip = q.len().saturating_sub(CONTEXT_MESSAGES);
        q.iter().skip(skip).map(|(_, m)| m.clone()).collect()
    }

    /// Remove and return all messages, oldest first.
    pub(crate) fn drain(&self) -> Vec<String> {
        let mut q = self.messages.lock().unwrap_or_else(|p| p.into_inner());
        q.drain(..).map(|(_, m)| m).collect()
    }
}

/// Text of a C string the FMU passed, tolerating null and invalid UTF-8.
///
/// # Safety
/// `p` is null or points to a NUL-terminated string valid for this call.
unsafe fn text(p: *const c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        // SAFETY: non-null and NUL-terminated per this function's contract.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

fn format_message(status: FmiStatus, category: &str, message: &str) -> String {
    if category.is_empty() {
        format!("[{status}] {message}")
    } else {
        format!("[{status}] {category}: {message}")
    }
}

/// # Safety
/// `env` is null or the `LogSink` pointer the master registered; the string
/// pointers are null or NUL-terminated.
unsafe fn record(env: *mut c_void, status: FmiStatus, category: *const c_char, message: *const c_char) {
    if env.is_null() {
        return;
    }
    // SAFETY: the master passes `&LogSink` (boxed, so its address is stable)
    // as the environment and keeps it alive until after the instance is freed,
    // so the FMU can only call back while the sink exists. Only shared access
    // is taken; the sink synchronises internally.
    let sink = unsafe { &*(env as *const LogSink) };
    // SAFETY: FMI guarantees NUL-terminated strings; `text` handles null.
    let (category, message) = unsafe { (text(category), text(message)) };
    sink.push(format_message(status, &category, &message));
}

/// Called by the C trampoline `rf_fmi_master_fmi2_logger` (csrc/fmi2_logger.c)
/// with the message already formatted.
///
/// # Safety
/// As for [`record`]; only the trampoline calls it.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn rf_fmi_master_fmi2_log(
    env: *mut c_void,
    _instance_name: *const c_char,
    status: c_uint,
    category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: forwarded contract; see `record`.
    unsafe { record(env, FmiStatus::from_raw(status), category, message) }
}

unsafe extern "C" {
    /// The variadic FMI 2 logger (csrc/fmi2_logger.c).
    pub(crate) fn rf_fmi_master_fmi2_logger(
        env: *mut c_void,
        instance_name: *const c_char,
        status: c_uint,
        category: *const c_char,
        message: *const c_char,
        ...
    );
}

/// The FMI 3 log-message callback (not variadic: the FMU formats).
///
/// # Safety
/// As for [`record`]; the FMU calls it with the environment the master gave.
pub(crate) unsafe extern "C" fn fmi3_log_message(
    env: *mut c_void,
    status: c_uint,
    category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: see `record`.
    unsafe { record(env, FmiStatus::from_raw(status), category, message) }
}
