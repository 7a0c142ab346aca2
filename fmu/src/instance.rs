//! What the FMI 2 and FMI 3 layers share: the heap object behind an instance
//! handle, the panic guard and raw-pointer helpers.

use crate::model::{Model, Snapshot, Status};
use std::any::Any;
use std::ffi::{c_char, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;

/// The object an `fmi2Component` / `fmi3Instance` points to.
pub struct Instance {
    pub model: Model,
    /// Backing store for strings handed out by GetString: valid until the
    /// next call on this instance.
    pub strings: Vec<CString>,
    pub string_ptrs: Vec<*const c_char>,
}

impl Instance {
    pub fn new(model: Model) -> Self {
        Instance {
            model,
            strings: Vec::new(),
            string_ptrs: Vec::new(),
        }
    }
}

/// A saved FMU state handed to the host as an opaque pointer.
pub struct SavedState {
    pub snapshot: Snapshot,
}

/// The FMU-state entry points of both FMI versions, whose opaque state types
/// are both `void*`; `arg` is the version's parameter name for messages.
pub mod saved_state {
    use super::{Instance, SavedState, Snapshot, Status};
    use std::ffi::c_void;
    use std::ptr::null_mut;

    /// Into `*out`: allocates a state when it is null, else updates it in place.
    ///
    /// # Safety
    /// `out` is null or points to null or to a state this library allocated.
    pub unsafe fn get(i: &mut Instance, call: &str, arg: &str, out: *mut *mut c_void) -> Status {
        if out.is_null() {
            return i.model.error(&format!("{call}: {arg} is NULL"));
        }
        // SAFETY: non-null out pointer (caller contract).
        let existing = unsafe { *out };
        if existing.is_null() {
            match i.model.snapshot(call) {
                Ok(snapshot) => {
                    // SAFETY: as above; the box is freed by `free`.
                    unsafe { *out = Box::into_raw(Box::new(SavedState { snapshot })) as *mut c_void };
                    Status::Ok
                }
                Err(s) => s,
            }
        } else {
            // SAFETY: a state this library allocated (caller contract).
            let saved = unsafe { &mut *(existing as *mut SavedState) };
            i.model.snapshot_into(call, &mut saved.snapshot)
        }
    }

    /// # Safety
    /// `state` is null or a state this library allocated.
    pub unsafe fn set(i: &mut Instance, call: &str, arg: &str, state: *mut c_void) -> Status {
        if state.is_null() {
            return i.model.error_keep_state(&format!("{call}: {arg} is NULL"));
        }
        // SAFETY: a state this library allocated (caller contract).
        let saved = unsafe { &*(state as *const SavedState) };
        i.model.restore(call, &saved.snapshot)
    }

    /// # Safety
    /// `state` is null or points to null or to a state this library allocated.
    pub unsafe fn free(i: &mut Instance, call: &str, arg: &str, state: *mut *mut c_void) -> Status {
        if state.is_null() {
            return i.model.error_keep_state(&format!("{call}: {arg} is NULL"));
        }
        // SAFETY: non-null pointer (caller contract).
        let p = unsafe { *state };
        if !p.is_null() {
            // SAFETY: a state this library allocated, freed once and nulled.
            drop(unsafe { Box::from_raw(p as *mut SavedState) });
            unsafe { *state = null_mut() };
        }
        Status::Ok
    }

    /// The serialized bytes of `state`.
    ///
    /// # Safety
    /// `state` is null or a state this library allocated.
    pub unsafe fn serialize(
        i: &mut Instance,
        call: &str,
        arg: &str,
        state: *mut c_void,
    ) -> Result<Vec<u8>, Status> {
        i.model.check_state_call(call)?;
        if state.is_null() {
            return Err(i.model.error_keep_state(&format!("{call}: {arg} is NULL")));
        }
        // SAFETY: a state this library allocated (caller contract).
        let saved = unsafe { &*(state as *const SavedState) };
        saved
            .snapshot
            .to_bytes()
            .map_err(|e| i.model.error_keep_state(&format!("{call}: {e}")))
    }

    /// Store a deserialized snapshot into `*out` (allocating when null).
    ///
    /// # Safety
    /// `out` is non-null and points to null or to a state this library allocated.
    pub unsafe fn store(out: *mut *mut c_void, snapshot: Snapshot) {
        // SAFETY: caller contract.
        let existing = unsafe { *out };
        if existing.is_null() {
            unsafe { *out = Box::into_raw(Box::new(SavedState { snapshot })) as *mut c_void };
        } else {
            // SAFETY: a state this library allocated.
            unsafe { (*(existing as *mut SavedState)).snapshot = snapshot };
        }
    }
}

pub fn panic_message(p: &(dyn Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic".to_string()
    }
}

/// Run `f` on the instance behind `handle`, turning a null handle into
/// `Error` and a panic into `Fatal` (logged; the instance is then unusable).
///
/// # Safety
/// `handle` must be null or a pointer returned by this library's instantiate
/// functions and not yet freed.
pub unsafe fn guarded(handle: *mut c_void, call: &str, f: impl FnOnce(&mut Instance) -> Status) -> Status {
    if handle.is_null() {
        return Status::Error;
    }
    // SAFETY: per the contract above.
    let inst = unsafe { &mut *(handle as *mut Instance) };
    match catch_unwind(AssertUnwindSafe(|| f(&mut *inst))) {
        Ok(s) => s,
        Err(p) => {
            let msg = panic_message(p.as_ref());
            // A panic inside the logger itself must not escape either.
            let _ = catch_unwind(AssertUnwindSafe(|| {
                inst.model
                    .fatal(&format!("{call}: internal error (panic): {msg}"));
            }));
            Status::Fatal
        }
    }
}

/// A slice from a host pointer and length; `None` when the pointer is null
/// and the length is not zero.
///
/// # Safety
/// A non-null `p` must point to `n` valid `T`s.
pub unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: per the contract above.
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

/// # Safety
/// A non-null `p` must point to `n` writable `T`s.
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: per the contract above.
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

/// A host C string, `None` when null.
///
/// # Safety
/// A non-null `p` must be NUL-terminated.
pub unsafe fn c_str(p: *const c_char) -> Option<String> {
    if p.is_null() {
        None
    } else {
        // SAFETY: per the contract above.
        Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    }
}

/// A message as a C string (interior NULs replaced).
pub fn c_message(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).unwrap_or_default()
}

/// The resource directory from an FMI 2 `fmuResourceLocation` URI
/// (`file:///path`, `file:/path`, `file://localhost/path`, percent-encoded).
pub fn path_from_file_uri(uri: &str) -> Option<PathBuf> {
    let rest = uri.strip_prefix("file:")?;
    let rest = if let Some(r) = rest.strip_prefix("//") {
        // authority: empty or localhost
        if let Some(r2) = r.strip_prefix("localhost") {
            r2
        } else if r.starts_with('/') {
            r
        } else {
            return None;
        }
    } else {
        rest
    };
    if !rest.starts_with('/') {
        return None;
    }
    let bytes = rest.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            if i + 2 >= bytes.len() {
                return None;
            }
            let hex = std::str::from_utf8(&bytes[i + 1..i + 3]).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    Some(PathBuf::from(String::from_utf8(out).ok()?))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn file_uris() {
        assert_eq!(
            path_from_file_uri("file:///tmp/a%20b/resources/"),
            Some(PathBuf::from("/tmp/a b/resources/"))
        );
        assert_eq!(path_from_file_uri("file:/tmp/x"), Some(PathBuf::from("/tmp/x")));
        assert_eq!(
            path_from_file_uri("file://localhost/tmp/x"),
            Some(PathBuf::from("/tmp/x"))
        );
        assert_eq!(path_from_file_uri("http://x/y"), None);
        assert_eq!(path_from_file_uri("file:///tmp/%4"), None);
    }
}
