//! The raw FMI 2.0 and FMI 3.0 function tables and the calls made through them.
//!
//! The `fmi` crate unpacks the archive, parses the model description and
//! opens the shared library (its bindgen `Fmi2Binding` / `Fmi3Binding`). This
//! module copies the function pointers the master needs out of that binding
//! once, at load time, so a missing symbol is a load error instead of a panic
//! inside a later call (the binding's own methods `expect` on a missing
//! symbol), and instantiates with the master's own logger callbacks (see
//! [`crate::log`]).
//!
//! Every function here returns the raw FMI status; the caller
//! ([`crate::CoSimFmu`]) turns it into a [`crate::MasterError`] with the FMU's
//! log.

use std::ffi::{c_char, c_void, CStr};

use fmi::fmi2::binding as b2;
use fmi::fmi3::binding as b3;

use crate::log::{rf_fmi_master_fmi2_logger, LogSink};

/// `Option<fn>` → `fn`: the bindgen `...TYPE` aliases are `Option<fn>`, the
/// tables below hold the bare (always present) function pointers.
pub(crate) trait Unopt {
    type F;
}
impl<F> Unopt for Option<F> {
    type F = F;
}
type Fn<T> = <T as Unopt>::F;

/// Copy one function pointer out of a bindgen binding, or name the missing
/// symbol.
fn sym<F: Copy, E: std::fmt::Display>(r: &Result<F, E>, name: &str) -> Result<F, String> {
    r.as_ref()
        .copied()
        .map_err(|e| format!("function {name} not found in the shared library: {e}"))
}

/// FMI 2.0 functions used by the master.
pub(crate) struct Fmi2Api {
    pub instantiate: Fn<b2::fmi2InstantiateTYPE>,
    pub free_instance: Fn<b2::fmi2FreeInstanceTYPE>,
    pub setup_experiment: Fn<b2::fmi2SetupExperimentTYPE>,
    pub enter_initialization_mode: Fn<b2::fmi2EnterInitializationModeTYPE>,
    pub exit_initialization_mode: Fn<b2::fmi2ExitInitializationModeTYPE>,
    pub terminate: Fn<b2::fmi2TerminateTYPE>,
    pub do_step: Fn<b2::fmi2DoStepTYPE>,
    pub get_real: Fn<b2::fmi2GetRealTYPE>,
    pub get_integer: Fn<b2::fmi2GetIntegerTYPE>,
    pub get_boolean: Fn<b2::fmi2GetBooleanTYPE>,
    pub get_string: Fn<b2::fmi2GetStringTYPE>,
    pub set_real: Fn<b2::fmi2SetRealTYPE>,
    pub set_integer: Fn<b2::fmi2SetIntegerTYPE>,
    pub set_boolean: Fn<b2::fmi2SetBooleanTYPE>,
    pub set_string: Fn<b2::fmi2SetStringTYPE>,
}

impl Fmi2Api {
    pub(crate) fn from_binding(b: &b2::Fmi2Binding) -> Result<Self, String> {
        Ok(Fmi2Api {
            instantiate: sym(&b.fmi2Instantiate, "fmi2Instantiate")?,
            free_instance: sym(&b.fmi2FreeInstance, "fmi2FreeInstance")?,
            setup_experiment: sym(&b.fmi2SetupExperiment, "fmi2SetupExperiment")?,
            enter_initialization_mode: sym(&b.fmi2EnterInitializationMode, "fmi2EnterInitializationMode")?,
            exit_initialization_mode: sym(&b.fmi2ExitInitializationMode, "fmi2ExitInitializationMode")?,
            terminate: sym(&b.fmi2Terminate, "fmi2Terminate")?,
            do_step: sym(&b.fmi2DoStep, "fmi2DoStep")?,
            get_real: sym(&b.fmi2GetReal, "fmi2GetReal")?,
            get_integer: sym(&b.fmi2GetInteger, "fmi2GetInteger")?,
            get_boolean: sym(&b.fmi2GetBoolean, "fmi2GetBoolean")?,
            get_string: sym(&b.fmi2GetString, "fmi2GetString")?,
            set_real: sym(&b.fmi2SetReal, "fmi2SetReal")?,
            set_integer: sym(&b.fmi2SetInteger, "fmi2SetInteger")?,
            set_boolean: sym(&b.fmi2SetBoolean, "fmi2SetBoolean")?,
            set_string: sym(&b.fmi2SetString, "fmi2SetString")?,
        })
    }
}

/// FMI 3.0 functions used by the master.
pub(crate) struct Fmi3Api {
    pub instantiate_co_simulation: Fn<b3::fmi3InstantiateCoSimulationTYPE>,
    pub free_instance: Fn<b3::fmi3FreeInstanceTYPE>,
    pub enter_initialization_mode: Fn<b3::fmi3EnterInitializationModeTYPE>,
    pub exit_initialization_mode: Fn<b3::fmi3ExitInitializationModeTYPE>,
    pub terminate: Fn<b3::fmi3TerminateTYPE>,
    pub do_step: Fn<b3::fmi3DoStepTYPE>,
    pub get_float64: Fn<b3::fmi3GetFloat64TYPE>,
    pub get_int32: Fn<b3::fmi3GetInt32TYPE>,
    pub get_boolean: Fn<b3::fmi3GetBooleanTYPE>,
    pub get_string: Fn<b3::fmi3GetStringTYPE>,
    pub set_float64: Fn<b3::fmi3SetFloat64TYPE>,
    pub set_int32: Fn<b3::fmi3SetInt32TYPE>,
    pub set_boolean: Fn<b3::fmi3SetBooleanTYPE>,
    pub set_string: Fn<b3::fmi3SetStringTYPE>,
}

impl Fmi3Api {
    pub(crate) fn from_binding(b: &b3::Fmi3Binding) -> Result<Self, String> {
        Ok(Fmi3Api {
            instantiate_co_simulation: sym(&b.fmi3InstantiateCoSimulation, "fmi3InstantiateCoSimulation")?,
            free_instance: sym(&b.fmi3FreeInstance, "fmi3FreeInstance")?,
            enter_initialization_mode: sym(&b.fmi3EnterInitializationMode, "fmi3EnterInitializationMode")?,
            exit_initialization_mode: sym(&b.fmi3ExitInitializationMode, "fmi3ExitInitializationMode")?,
            terminate: sym(&b.fmi3Terminate, "fmi3Terminate")?,
            do_step: sym(&b.fmi3DoStep, "fmi3DoStep")?,
            get_float64: sym(&b.fmi3GetFloat64, "fmi3GetFloat64")?,
            get_int32: sym(&b.fmi3GetInt32, "fmi3GetInt32")?,
            get_boolean: sym(&b.fmi3GetBoolean, "fmi3GetBoolean")?,
            get_string: sym(&b.fmi3GetString, "fmi3GetString")?,
            set_float64: sym(&b.fmi3SetFloat64, "fmi3SetFloat64")?,
            set_int32: sym(&b.fmi3SetInt32, "fmi3SetInt32")?,
            set_boolean: sym(&b.fmi3SetBoolean, "fmi3SetBoolean")?,
            set_string: sym(&b.fmi3SetString, "fmi3SetString")?,
        })
    }
}

/// Owned FMI 2 callback table; boxed by the caller so its address stays
/// valid for the instance's lifetime (FMI 2.0 lets the FMU keep the pointer).
pub(crate) fn fmi2_callbacks(sink: *const LogSink) -> b2::fmi2CallbackFunctions {
    b2::fmi2CallbackFunctions {
        logger: Some(rf_fmi_master_fmi2_logger),
        allocateMemory: Some(libc_calloc),
        freeMemory: Some(libc_free),
        stepFinished: None,
        componentEnvironment: sink as *mut c_void,
    }
}

unsafe extern "C" {
    #[link_name = "calloc"]
    fn libc_calloc(nobj: usize, size: usize) -> *mut c_void;
    #[link_name = "free"]
    fn libc_free(obj: *mut c_void);
}

/// Copy a string the FMU returned (valid until its next call) into Rust.
///
/// # Safety
/// `p` is null or a NUL-terminated string valid for the duration of this call.
pub(crate) unsafe fn copy_c_string(p: *const c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        // SAFETY: per this function's contract.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

pub(crate) use b2::fmi2Component;
pub(crate) use b3::fmi3Instance;
