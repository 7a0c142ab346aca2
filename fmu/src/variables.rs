//! The one variable table. Everything else — the model core's storage, the
//! FMI 2 and FMI 3 model descriptions, the GUID / instantiation token and the
//! tests of the committed XML — is derived from [`VARIABLES`].
//!
//! Value references are unique across all types (FMI 3 requires it) and equal
//! to the variable's position in the table, so a lookup is an index.

#![forbid(unsafe_code)]

/// FMI base type (FMI 2 name; FMI 3 uses Float64, Int32, Boolean, String).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
}

impl VarType {
    pub const fn fmi2_name(self) -> &'static str {
        match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
        }
    }
    pub const fn fmi3_name(self) -> &'static str {
        match self {
            VarType::Real => "Float64",
            VarType::Integer => "Int32",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Independent,
    Parameter,
    Input,
    Output,
}

impl Causality {
    pub const fn name(self) -> &'static str {
        match self {
            Causality::Independent => "independent",
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Discrete,
    Continuous,
}

impl Variability {
    pub const fn name(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// The `initial` attribute, written only where the table gives one.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Calculated,
}

impl Initial {
    pub const fn name(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Calculated => "calculated",
        }
    }
}

/// Start value; `None` for calculated outputs and the independent variable.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Start {
    None,
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(&'static str),
}

/// One model variable.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Var {
    pub name: &'static str,
    pub vr: u32,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    /// SI unit (declared in the unit definitions), `None` for dimensionless.
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    pub description: &'static str,
    pub start: Start,
    /// Parameters: the allowed range, written as `min` / `max` in the model
    /// description and enforced by Set (an out-of-range value is an error).
    pub range: Option<(f64, f64)>,
    /// Inputs: the plausible range. Set accepts any value (the recorder said
    /// so), but a frame with an input outside it is not used: the estimator
    /// holds the last good frame and the estimate has status bit 2 (input
    /// invalid). Written into the variable's description, not as `min` /
    /// `max`, so that importers do not refuse a recorder's glitch.
    pub plausible: Option<(f64, f64)>,
}

impl Var {
    /// With `min` / `max` (parameters).
    const fn range(mut self, lo: f64, hi: f64) -> Var {
        self.range = Some((lo, hi));
        self
    }
    /// With a plausible range (inputs).
    const fn plausible(mut self, lo: f64, hi: f64) -> Var {
        self.plausible = Some((lo, hi));
        self
    }
}

/// A unit definition: SI exponents and its display units
/// (`display = factor * value + offset`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UnitDef {
    pub name: &'static str,
    /// (SI base unit, exponent), as written in `<BaseUnit>`.
    pub base: &'static [(&'static str, i32)],
    pub display: &'static [DisplayUnit],
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DisplayUnit {
    pub name: &'static str,
    pub factor: f64,
    pub offset: f64,
}

const fn du(name: &'static str, factor: f64, offset: f64) -> DisplayUnit {
    DisplayUnit { name, factor, offset }
}

const DEG_PER_RAD: f64 = 180.0 / std::f64::consts::PI;
const G0: f64 = estimator::G0_MPS2;

pub const UNITS: &[UnitDef] = &[
    UnitDef {
        name: "s",
        base: &[("s", 1)],
        display: &[],
    },
    UnitDef {
        name: "m",
        base: &[("m", 1)],
        display: &[du("ft", 1.0 / 0.3048, 0.0)],
    },
    UnitDef {
        name: "m/s",
        base: &[("m", 1), ("s", -1)],
        display: &[du("kt", 3600.0 / 1852.0, 0.0)],
    },
    UnitDef {
        name: "m/s2",
        base: &[("m", 1), ("s", -2)],
        display: &[du("g", 1.0 / G0, 0.0)],
    },
    UnitDef {
        name: "rad",
        base: &[("rad", 1)],
        display: &[du("deg", DEG_PER_RAD, 0.0)],
    },
    UnitDef {
        name: "rad/s",
        base: &[("s", -1), ("rad", 1)],
        display: &[du("deg/s", DEG_PER_RAD, 0.0)],
    },
    UnitDef {
        name: "K",
        base: &[("K", 1)],
        display: &[du("degC", 1.0, -273.15)],
    },
    UnitDef {
        name: "N",
        base: &[("kg", 1), ("m", 1), ("s", -2)],
        display: &[du("kN", 1.0e-3, 0.0)],
    },
    UnitDef {
        name: "N.m",
        base: &[("kg", 1), ("m", 2), ("s", -2)],
        display: &[du("kN.m", 1.0e-3, 0.0)],
    },
    UnitDef {
        name: "Pa",
        base: &[("kg", 1), ("m", -1), ("s", -2)],
        display: &[du("psi", 1.0 / 6_894.757_293_168_361, 0.0)],
    },
    UnitDef {
        name: "kg",
        base: &[("kg", 1)],
        display: &[],
    },
    UnitDef {
        name: "kg.m2",
        base: &[("kg", 1), ("m", 2)],
        display: &[],
    },
];

const fn real(
    vr: u32,
    name: &'static str,
    causality: Causality,
    unit: Option<&'static str>,
    display_unit: Option<&'static str>,
    start: f64,
    description: &'static str,
) -> Var {
    let (variability, initial, start) = match causality {
        Causality::Parameter => (Variability::Fixed, Some(Initial::Exact), Start::Real(start)),
        Causality::Input => (Variability::Discrete, None, Start::Real(start)),
        Causality::Output => (Variability::Discrete, Some(Initial::Calculated), Start::None),
        Causality::Independent => (Variability::Continuous, None, Start::None),
    };
    Var {
        name,
        vr,
        ty: VarType::Real,
        causality,
        variability,
        initial,
        unit,
        display_unit,
        description,
        start,
        range: None,
        plausible: None,
    }
}

const fn boolean(
    vr: u32,
    name: &'static str,
    causality: Causality,
    start: bool,
    description: &'static str,
) -> Var {
    let (variability, initial, start) = match causality {
        Causality::Parameter => (Variability::Fixed, Some(Initial::Exact), Start::Boolean(start)),
        Causality::Output => (Variability::Discrete, Some(Initial::Calculated), Start::None),
        _ => (Variability::Discrete, None, Start::Boolean(start)),
    };
    Var {
        name,
        vr,
        ty: VarType::Boolean,
        causality,
        variability,
        initial,
        unit: None,
        display_unit: None,
        description,
        start,
        range: None,
        plausible: None,
    }
}

const fn integer(
    vr: u32,
    name: &'static str,
    causality: Causality,
    start: i32,
    description: &'static str,
) -> Var {
    let (variability, initial, start) = match causality {
        Causality::Parameter => (Variability::Fixed, Some(Initial::Exact), Start::Integer(start)),
        Causality::Output => (Variability::Discrete, Some(Initial::Calculated), Start::None),
        _ => (Variability::Discrete, None, Start::Integer(start)),
    };
    Var {
        name,
        vr,
        ty: VarType::Integer,
        causality,
        variability,
        initial,
        unit: None,
        display_unit: None,
        description,
        start,
        range: None,
        plausible: None,
    }
}

use Causality::{Input as IN, Output as OUT, Parameter as PAR};

const S: Option<&str> = Some("s");
const M: Option<&str> = Some("m");
const FT: Option<&str> = Some("ft");
const MPS: Option<&str> = Some("m/s");
const KT: Option<&str> = Some("kt");
const MPS2: Option<&str> = Some("m/s2");
const GU: Option<&str> = Some("g");
const RAD: Option<&str> = Some("rad");
const DEG: Option<&str> = Some("deg");
const RADPS: Option<&str> = Some("rad/s");
const DEGPS: Option<&str> = Some("deg/s");
const KELVIN: Option<&str> = Some("K");
const DEGC: Option<&str> = Some("degC");
const NEWTON: Option<&str> = Some("N");
const KN: Option<&str> = Some("kN");
const NM: Option<&str> = Some("N.m");
const KNM: Option<&str> = Some("kN.m");
const PA: Option<&str> = Some("Pa");
const PSI: Option<&str> = Some("psi");
const KG: Option<&str> = Some("kg");
const KGM2: Option<&str> = Some("kg.m2");
const NONE: Option<&str> = None;

/// Value references of the variables the model core reads or writes by name.
pub mod vr {
    pub const TIME: u32 = 0;
    // Parameters.
    pub const AIRCRAFT_FILE: u32 = 1;
    pub const FDR_INTERVAL: u32 = 2;
    pub const FILTER_WINDOW: u32 = 3;
    pub const SMOOTH_MEASUREMENTS: u32 = 4;
    pub const RUNWAY_HEADING: u32 = 5;
    pub const RUNWAY_GRADIENT: u32 = 6;
    pub const USE_EXTERNAL_AERO: u32 = 7;
    pub const MIN_TOTAL_LOAD_FRACTION: u32 = 8;
    pub const MIN_GEAR_LOAD_FRACTION: u32 = 9;
    pub const MIN_GROUND_SPEED: u32 = 10;
    /// First of the aircraft overrides (see [`super::AIRCRAFT_OVERRIDES`]).
    pub const AIRCRAFT_MASS: u32 = 11;
    pub const AIRCRAFT_CG_X: u32 = 12;
    pub const AIRCRAFT_IXX: u32 = 15;
    pub const NOSE_GEAR_X: u32 = 19;
    pub const LEFT_GEAR_X: u32 = 22;
    pub const RIGHT_GEAR_X: u32 = 25;
    // Inputs.
    pub const SPECIFIC_FORCE_X: u32 = 28;
    pub const ROLL: u32 = 31;
    pub const PITCH: u32 = 32;
    pub const HEADING: u32 = 33;
    pub const BODY_RATE_P: u32 = 34;
    pub const BODY_RATES_AVAILABLE: u32 = 37;
    pub const ALPHA: u32 = 38;
    pub const BETA: u32 = 39;
    pub const TRUE_AIRSPEED: u32 = 40;
    pub const GROUND_SPEED: u32 = 41;
    pub const PRESSURE_ALTITUDE: u32 = 42;
    pub const OUTSIDE_AIR_TEMPERATURE: u32 = 43;
    pub const THRUST_1: u32 = 44;
    pub const MASS: u32 = 48;
    pub const FLAP: u32 = 49;
    pub const SPOILER: u32 = 50;
    pub const BRAKE_PRESSURE_LEFT: u32 = 51;
    pub const BRAKE_PRESSURE_RIGHT: u32 = 52;
    pub const BRAKE_PRESSURE_AVAILABLE: u32 = 53;
    pub const ON_GROUND: u32 = 54;
    pub const ON_GROUND_KNOWN: u32 = 55;
    pub const HEIGHT_ABOVE_RUNWAY: u32 = 56;
    pub const HEIGHT_AVAILABLE: u32 = 57;
    pub const EXT_AERO_FORCE_X: u32 = 58;
    pub const EXT_AERO_MOMENT_X: u32 = 61;
    pub const EXT_AERO_AVAILABLE: u32 = 64;
    // Outputs.
    pub const NOSE_NORMAL_LOAD: u32 = 65;
    /// Per gear (nose, left, right): normal load, longitudinal, lateral friction.
    pub const GEAR_OUTPUTS: u32 = NOSE_NORMAL_LOAD;
    pub const TOTAL_NORMAL_LOAD: u32 = 74;
    pub const LONGITUDINAL_FRICTION: u32 = 75;
    pub const LATERAL_FRICTION: u32 = 76;
    pub const MU_LONGITUDINAL: u32 = 77;
    pub const MU_LATERAL: u32 = 78;
    pub const MU_BRAKING: u32 = 79;
    pub const MU_SIGMA: u32 = 80;
    pub const VALID: u32 = 81;
    pub const STATUS: u32 = 82;
    pub const ESTIMATE_TIME: u32 = 83;
    // Override switches (parameters, after the outputs so that the value
    // references of everything before them stay as they were).
    pub const OVERRIDE_MASS: u32 = 84;
    pub const OVERRIDE_CG: u32 = 85;
    pub const OVERRIDE_INERTIA: u32 = 86;
    pub const OVERRIDE_NOSE_GEAR: u32 = 87;
    pub const OVERRIDE_LEFT_GEAR: u32 = 88;
    pub const OVERRIDE_RIGHT_GEAR: u32 = 89;
    // Added with issue 9 (after everything else, so that earlier value
    // references stay as they were).
    pub const FILTER_WINDOW_DURATION: u32 = 90;
    pub const MIN_GEAR_STATIC_FRACTION: u32 = 91;
    pub const ELEVATOR: u32 = 92;
    pub const STABILISER: u32 = 93;
    pub const MU_BRAKING_SIGMA: u32 = 94;
    // Added with issue 8: the friction-limited decision.
    pub const MAX_BRAKE_PRESSURE: u32 = 95;
    pub const ANTISKID_ACTIVE: u32 = 96;
    pub const ANTISKID_ACTIVE_KNOWN: u32 = 97;
    pub const WHEEL_SPEED_LEFT: u32 = 98;
    pub const WHEEL_SPEED_RIGHT: u32 = 99;
    pub const WHEEL_SPEEDS_AVAILABLE: u32 = 100;
    pub const FRICTION_LIMITED: u32 = 101;
    pub const FRICTION_LIMITED_EVIDENCE: u32 = 102;
    // Added with issue 9, real-time calibration (after everything else).
    pub const ONLINE_CALIBRATION: u32 = 103;
    pub const CALIBRATION_STATE: u32 = 104;
    pub const MU_LONGITUDINAL_UNCALIBRATED: u32 = 105;
    pub const MU_BRAKING_UNCALIBRATED: u32 = 106;
    /// Per factor of [`super::APPROACH_FACTORS`]: value, sigma, status.
    pub const APPROACH_FACTORS: u32 = 107;
    /// Per factor of [`super::GROUND_ROLL_FACTORS`]: value, sigma, status.
    pub const GROUND_ROLL_FACTORS: u32 = 125;
    pub const GROUND_ROLL_CORRECTION: u32 = 143;
    pub const GROUND_ROLL_CORRECTION_SIGMA: u32 = 144;
    // Added with issue 9: the runway's pressure altitude, for a height on
    // the approach without a radio height (after everything else).
    pub const RUNWAY_PRESSURE_ALTITUDE: u32 = 145;
    pub const RUNWAY_PRESSURE_ALTITUDE_AVAILABLE: u32 = 146;
    /// Per factor of [`super::GROUND_ROLL_COUPLED_FACTORS`]: value, sigma,
    /// status (the ground roll's lift and trim, which reach it from the
    /// approach through the configuration coupling).
    pub const GROUND_ROLL_COUPLED_FACTORS: u32 = 147;
}

/// The approach (airborne) configuration's factors the FMU reports (value,
/// sigma, status from [`vr::APPROACH_FACTORS`]): reported, and carried to
/// the ground roll's through the configuration coupling.
pub const APPROACH_FACTORS: [FactorKind; 6] = [
    FactorKind::LiftScale,
    FactorKind::DragScale,
    FactorKind::ThrustScale,
    FactorKind::PitchTrim,
    FactorKind::AccelBiasX,
    FactorKind::AccelBiasZ,
];

/// The ground roll's factors the free roll does not see, which the
/// approach's reach through the configuration coupling (from
/// [`vr::GROUND_ROLL_COUPLED_FACTORS`]): applied to the braking estimate
/// like [`GROUND_ROLL_FACTORS`].
pub const GROUND_ROLL_COUPLED_FACTORS: [FactorKind; 2] = [FactorKind::LiftScale, FactorKind::PitchTrim];

/// The ground-roll factors (from [`vr::GROUND_ROLL_FACTORS`]): fitted on the
/// free roll (and, through the configuration coupling, the approach),
/// frozen at brake application, applied to the braking estimate.
pub const GROUND_ROLL_FACTORS: [FactorKind; 6] = [
    FactorKind::DragScale,
    FactorKind::GroundDragScale,
    FactorKind::ThrustScale,
    FactorKind::ReverseThrustScale,
    FactorKind::AccelBiasX,
    FactorKind::AccelBiasZ,
];

use estimator::calibrate::FactorKind;

/// The override switch of the `k`-th parameter of [`AIRCRAFT_OVERRIDES`].
pub const fn override_switch(k: usize) -> u32 {
    match k {
        0 => vr::OVERRIDE_MASS,
        1..=3 => vr::OVERRIDE_CG,
        4..=7 => vr::OVERRIDE_INERTIA,
        8..=10 => vr::OVERRIDE_NOSE_GEAR,
        11..=13 => vr::OVERRIDE_LEFT_GEAR,
        _ => vr::OVERRIDE_RIGHT_GEAR,
    }
}

/// The aircraft-file overrides, in table order from [`vr::AIRCRAFT_MASS`].
/// Each group has a Boolean switch ([`override_switch`]): with it true, the
/// group's parameters the host set replace the aircraft file's values; with
/// it false the file's values are used (and a parameter the host set anyway
/// draws a warning). Before initialization they show the file's values once
/// it is loaded (at EnterInitializationMode and on setting aircraft_file);
/// after it, the values in effect.
pub const AIRCRAFT_OVERRIDES: std::ops::Range<u32> = vr::AIRCRAFT_MASS..vr::SPECIFIC_FORCE_X;

pub const VARIABLES: &[Var] = &[
    Var {
        name: "time",
        vr: vr::TIME,
        ty: VarType::Real,
        causality: Causality::Independent,
        variability: Variability::Continuous,
        initial: None,
        unit: S,
        display_unit: None,
        description: "Simulation time",
        start: Start::None,
        range: None,
        plausible: None,
    },
    // ---- parameters -----------------------------------------------------
    Var {
        name: "aircraft_file",
        vr: vr::AIRCRAFT_FILE,
        ty: VarType::String,
        causality: PAR,
        variability: Variability::Fixed,
        initial: Some(Initial::Exact),
        unit: None,
        display_unit: None,
        description: "Aircraft file (TOML); a relative path is resolved against the FMU's resources folder, an absolute path is used as is, empty selects the built-in default aircraft",
        start: Start::String("bizjet.toml"),
        range: None,
        plausible: None,
    },
    real(2, "fdr_interval", PAR, S, NONE, 0.125, "FDR frame interval: the FMU's own frame clock takes one frame of the inputs at each instant start time + k fdr_interval; communication steps may have any size up to fdr_interval").range(0.001, 2.0),
    integer(3, "filter_window", PAR, 0, "Filter window length in FDR frames (odd, 3 to 129); 0 derives it from filter_window_duration. Estimates lag the input by (frames - 1)/2 frames").range(0.0, 129.0),
    boolean(4, "smooth_measurements", PAR, true, "Smooth every measured signal over the filter window (true) or only delay it (false)"),
    real(5, "runway_heading", PAR, RAD, DEG, 0.0, "True heading of the runway centre line in the landing direction").range(-std::f64::consts::TAU, std::f64::consts::TAU),
    real(6, "runway_gradient", PAR, RAD, DEG, 0.0, "Runway gradient along the landing direction, positive uphill (below 0.2 rad)").range(-0.19, 0.19),
    boolean(7, "use_external_aero", PAR, false, "Use the ext_aero_* inputs instead of the built-in aerodynamic model"),
    real(8, "min_total_load_fraction", PAR, NONE, NONE, 0.3, "Minimum total normal load, as a fraction of the weight, for a valid estimate").range(0.0, 1.0),
    real(9, "min_gear_load_fraction", PAR, NONE, NONE, 0.0, "Minimum quasi-static normal load on each gear, as a fraction of the weight, for a valid estimate (a floor beside min_gear_static_fraction)").range(0.0, 1.0),
    real(10, "min_ground_speed", PAR, MPS, KT, 1.0, "Minimum ground speed for a valid estimate").range(0.0, 100.0),
    real(11, "aircraft_mass", PAR, KG, NONE, 6400.0, "Default mass (replaces mass.mass_kg of the aircraft file with override_mass); used when the mass input is 0").range(1.0, 1.0e6),
    real(12, "aircraft_cg_x", PAR, M, NONE, 0.0, "CG x from the geometry reference point, body axes (with override_cg: replaces mass.cg_m[0])").range(-100.0, 100.0),
    real(13, "aircraft_cg_y", PAR, M, NONE, 0.0, "CG y from the geometry reference point, body axes (with override_cg: replaces mass.cg_m[1])").range(-100.0, 100.0),
    real(14, "aircraft_cg_z", PAR, M, NONE, 0.0, "CG z from the geometry reference point, body axes (with override_cg: replaces mass.cg_m[2])").range(-100.0, 100.0),
    real(15, "aircraft_ixx", PAR, KGM2, NONE, 32300.0, "Roll inertia about the CG (with override_inertia: replaces mass.ixx_kg_m2)").range(0.0, 1.0e10),
    real(16, "aircraft_iyy", PAR, KGM2, NONE, 43500.0, "Pitch inertia about the CG (with override_inertia: replaces mass.iyy_kg_m2)").range(0.0, 1.0e10),
    real(17, "aircraft_izz", PAR, KGM2, NONE, 71400.0, "Yaw inertia about the CG (with override_inertia: replaces mass.izz_kg_m2)").range(0.0, 1.0e10),
    real(18, "aircraft_ixz", PAR, KGM2, NONE, 1500.0, "Product of inertia Ixz (with override_inertia: replaces mass.ixz_kg_m2)").range(-1.0e10, 1.0e10),
    real(19, "nose_gear_x", PAR, M, NONE, 5.95, "Nose tyre contact point x, body axes from the reference point (with override_nose_gear: replaces gear.nose.contact_m[0])").range(-100.0, 100.0),
    real(20, "nose_gear_y", PAR, M, NONE, 0.0, "Nose tyre contact point y (with override_nose_gear: replaces gear.nose.contact_m[1])").range(-100.0, 100.0),
    real(21, "nose_gear_z", PAR, M, NONE, 1.5, "Nose tyre contact point z (with override_nose_gear: replaces gear.nose.contact_m[2])").range(-100.0, 100.0),
    real(22, "left_gear_x", PAR, M, NONE, -0.55, "Left main tyre contact point x (with override_left_gear: replaces gear.left.contact_m[0])").range(-100.0, 100.0),
    real(23, "left_gear_y", PAR, M, NONE, -1.65, "Left main tyre contact point y (with override_left_gear: replaces gear.left.contact_m[1])").range(-100.0, 100.0),
    real(24, "left_gear_z", PAR, M, NONE, 1.5, "Left main tyre contact point z (with override_left_gear: replaces gear.left.contact_m[2])").range(-100.0, 100.0),
    real(25, "right_gear_x", PAR, M, NONE, -0.55, "Right main tyre contact point x (with override_right_gear: replaces gear.right.contact_m[0])").range(-100.0, 100.0),
    real(26, "right_gear_y", PAR, M, NONE, 1.65, "Right main tyre contact point y (with override_right_gear: replaces gear.right.contact_m[1])").range(-100.0, 100.0),
    real(27, "right_gear_z", PAR, M, NONE, 1.5, "Right main tyre contact point z (with override_right_gear: replaces gear.right.contact_m[2])").range(-100.0, 100.0),
    // ---- inputs ---------------------------------------------------------
    real(28, "specific_force_x", IN, MPS2, GU, 0.0, "Accelerometer specific force along body x (longitudinal acceleration; 0 at rest)").plausible(-2.0 * G0, 2.0 * G0),
    real(29, "specific_force_y", IN, MPS2, GU, 0.0, "Accelerometer specific force along body y (lateral acceleration)").plausible(-2.0 * G0, 2.0 * G0),
    real(30, "specific_force_z", IN, MPS2, GU, -G0, "Accelerometer specific force along body z (body z is down: -1 g at rest on level ground)").plausible(-4.0 * G0, G0),
    real(31, "roll", IN, RAD, DEG, 0.0, "Roll angle").plausible(-std::f64::consts::PI, std::f64::consts::PI),
    real(32, "pitch", IN, RAD, DEG, 0.0, "Pitch angle").plausible(-std::f64::consts::FRAC_PI_2, std::f64::consts::FRAC_PI_2),
    real(33, "heading", IN, RAD, DEG, 0.0, "True heading (yaw angle)").plausible(-std::f64::consts::TAU, std::f64::consts::TAU),
    real(34, "body_rate_p", IN, RADPS, DEGPS, 0.0, "Body roll rate (used when body_rates_available)").plausible(-std::f64::consts::PI, std::f64::consts::PI),
    real(35, "body_rate_q", IN, RADPS, DEGPS, 0.0, "Body pitch rate (used when body_rates_available)").plausible(-std::f64::consts::PI, std::f64::consts::PI),
    real(36, "body_rate_r", IN, RADPS, DEGPS, 0.0, "Body yaw rate (used when body_rates_available)").plausible(-std::f64::consts::PI, std::f64::consts::PI),
    boolean(37, "body_rates_available", IN, false, "True when the recorder supplies body rates; otherwise they are derived from the Euler angles"),
    real(38, "alpha", IN, RAD, DEG, 0.0, "Angle of attack").plausible(-std::f64::consts::FRAC_PI_2, std::f64::consts::FRAC_PI_2),
    real(39, "beta", IN, RAD, DEG, 0.0, "Angle of sideslip").plausible(-std::f64::consts::FRAC_PI_2, std::f64::consts::FRAC_PI_2),
    real(40, "true_airspeed", IN, MPS, KT, 0.0, "True airspeed").plausible(0.0, 400.0),
    real(41, "ground_speed", IN, MPS, KT, 0.0, "Ground speed").plausible(0.0, 400.0),
    real(42, "pressure_altitude", IN, M, FT, 0.0, "Pressure altitude").plausible(-1000.0, 11000.0),
    real(43, "outside_air_temperature", IN, KELVIN, DEGC, 288.15, "Outside (static) air temperature").plausible(150.0, 350.0),
    real(44, "thrust_1", IN, NEWTON, KN, 0.0, "Net thrust of engine 1 along its thrust line, negative in reverse").plausible(-1.0e6, 1.0e6),
    real(45, "thrust_2", IN, NEWTON, KN, 0.0, "Net thrust of engine 2 along its thrust line, negative in reverse").plausible(-1.0e6, 1.0e6),
    real(46, "thrust_3", IN, NEWTON, KN, 0.0, "Net thrust of engine 3 (ignored when the aircraft has fewer engines)").plausible(-1.0e6, 1.0e6),
    real(47, "thrust_4", IN, NEWTON, KN, 0.0, "Net thrust of engine 4 (ignored when the aircraft has fewer engines)").plausible(-1.0e6, 1.0e6),
    real(48, "mass", IN, KG, NONE, 0.0, "Gross mass from the FDR; 0 means not recorded and selects aircraft_mass").plausible(0.0, 1.0e6),
    real(49, "flap", IN, RAD, DEG, 0.0, "Flap deflection").plausible(-0.1, std::f64::consts::FRAC_PI_2),
    real(50, "spoiler", IN, NONE, NONE, 0.0, "Spoiler deployment, 0 stowed to 1 fully deployed").plausible(0.0, 1.0),
    real(51, "brake_pressure_left", IN, PA, PSI, 0.0, "Left brake pressure (reported only; used when brake_pressure_available)").plausible(-1.0e6, 5.0e7),
    real(52, "brake_pressure_right", IN, PA, PSI, 0.0, "Right brake pressure (reported only; used when brake_pressure_available)").plausible(-1.0e6, 5.0e7),
    boolean(53, "brake_pressure_available", IN, false, "True when the recorder supplies brake pressures"),
    boolean(54, "on_ground", IN, true, "Air/ground discrete: true on ground (used when on_ground_known)"),
    boolean(55, "on_ground_known", IN, false, "True when the air/ground discrete is recorded"),
    real(56, "height_above_runway", IN, M, FT, 0.0, "Height of the aerodynamic reference above the runway for ground effect (used when height_above_runway_available)").plausible(-1.0, 10000.0),
    boolean(57, "height_above_runway_available", IN, false, "True when height_above_runway is measured; otherwise the aircraft file's on-ground value is used (on airborne frames with runway_pressure_altitude_available, that value plus the pressure altitude above the runway's)"),
    real(58, "ext_aero_force_x", IN, NEWTON, KN, 0.0, "External aerodynamic force about the CG, body x (used with use_external_aero)").plausible(-1.0e7, 1.0e7),
    real(59, "ext_aero_force_y", IN, NEWTON, KN, 0.0, "External aerodynamic force, body y (used with use_external_aero)").plausible(-1.0e7, 1.0e7),
    real(60, "ext_aero_force_z", IN, NEWTON, KN, 0.0, "External aerodynamic force, body z (used with use_external_aero)").plausible(-1.0e7, 1.0e7),
    real(61, "ext_aero_moment_x", IN, NM, KNM, 0.0, "External aerodynamic moment about the CG, body x (used with use_external_aero)").plausible(-1.0e9, 1.0e9),
    real(62, "ext_aero_moment_y", IN, NM, KNM, 0.0, "External aerodynamic moment about the CG, body y (used with use_external_aero)").plausible(-1.0e9, 1.0e9),
    real(63, "ext_aero_moment_z", IN, NM, KNM, 0.0, "External aerodynamic moment about the CG, body z (used with use_external_aero)").plausible(-1.0e9, 1.0e9),
    boolean(64, "ext_aero_available", IN, false, "True when the ext_aero_* inputs hold a value this frame (with use_external_aero)"),
    // ---- outputs --------------------------------------------------------
    real(65, "nose_normal_load", OUT, NEWTON, KN, 0.0, "Nose gear normal load (runway normal)"),
    real(66, "nose_longitudinal_friction", OUT, NEWTON, KN, 0.0, "Nose gear longitudinal friction, positive retarding"),
    real(67, "nose_lateral_friction", OUT, NEWTON, KN, 0.0, "Nose gear lateral friction, positive to the right"),
    real(68, "left_normal_load", OUT, NEWTON, KN, 0.0, "Left main gear normal load"),
    real(69, "left_longitudinal_friction", OUT, NEWTON, KN, 0.0, "Left main gear longitudinal friction, positive retarding"),
    real(70, "left_lateral_friction", OUT, NEWTON, KN, 0.0, "Left main gear lateral friction, positive to the right"),
    real(71, "right_normal_load", OUT, NEWTON, KN, 0.0, "Right main gear normal load"),
    real(72, "right_longitudinal_friction", OUT, NEWTON, KN, 0.0, "Right main gear longitudinal friction, positive retarding"),
    real(73, "right_lateral_friction", OUT, NEWTON, KN, 0.0, "Right main gear lateral friction, positive to the right"),
    real(74, "total_normal_load", OUT, NEWTON, KN, 0.0, "Total normal load on all gears"),
    real(75, "longitudinal_friction", OUT, NEWTON, KN, 0.0, "Total longitudinal friction, positive retarding"),
    real(76, "lateral_friction", OUT, NEWTON, KN, 0.0, "Total lateral friction, positive to the right"),
    real(77, "mu_longitudinal", OUT, NONE, NONE, 0.0, "Longitudinal friction over total normal load (0 when not valid)"),
    real(78, "mu_lateral", OUT, NONE, NONE, 0.0, "Lateral friction over total normal load (0 when not valid)"),
    real(79, "mu_braking", OUT, NONE, NONE, 0.0, "Main-gear braking coefficient: longitudinal friction less nose rolling resistance over main-gear load (0 when not valid)"),
    real(80, "mu_sigma", OUT, NONE, NONE, 0.0, "One-sigma uncertainty of mu_longitudinal: accelerometer noise and bias, attitude, differentiated-attitude angular accelerations, mass, lift, drag and thrust factors from the aircraft file's uncertainty table (0 when not valid)"),
    boolean(81, "valid", OUT, false, "True when the estimate is valid (status = 0)"),
    integer(82, "status", OUT, 0, "Reasons the estimate is not valid, as bits: 1 warming up, 2 input invalid, 4 airborne, 8 low total load, 16 gear unloaded, 32 low speed, 64 no external aero, 128 a replaced frame in the filter window, 256 frame spacing broke (window restarted)"),
    real(83, "estimate_time", OUT, S, NONE, 0.0, "Time of the FDR frame the outputs describe: the newest input's communication point less the filter delay"),
    // ---- override switches (parameters) -----------------------------------
    boolean(84, "override_mass", PAR, false, "True: aircraft_mass (if set) replaces mass.mass_kg of the aircraft file; false: the file's value is used"),
    boolean(85, "override_cg", PAR, false, "True: the aircraft_cg_* parameters that were set replace mass.cg_m of the aircraft file; false: the file's values are used"),
    boolean(86, "override_inertia", PAR, false, "True: the aircraft_ixx/iyy/izz/ixz parameters that were set replace the aircraft file's; false: the file's values are used"),
    boolean(87, "override_nose_gear", PAR, false, "True: the nose_gear_* parameters that were set replace gear.nose.contact_m of the aircraft file; false: the file's values are used"),
    boolean(88, "override_left_gear", PAR, false, "True: the left_gear_* parameters that were set replace gear.left.contact_m of the aircraft file; false: the file's values are used"),
    boolean(89, "override_right_gear", PAR, false, "True: the right_gear_* parameters that were set replace gear.right.contact_m of the aircraft file; false: the file's values are used"),
    // ---- added with issue 9 -------------------------------------------------
    real(90, "filter_window_duration", PAR, S, NONE, 1.0, "Filter window span from oldest to newest frame; frames = duration / fdr_interval + 1, rounded, then up to odd, at least 5 (used when filter_window = 0). 1 s keeps the nose-load noise of twice-differentiated pitch below 0.25 % of the weight from 8 Hz up").range(0.01, 10.0),
    real(91, "min_gear_static_fraction", PAR, NONE, NONE, 0.1, "Minimum quasi-static normal load on each gear, as a fraction of that gear's static load at the current mass, for a valid estimate").range(0.0, 1.0),
    real(92, "elevator", IN, RAD, DEG, 0.0, "Elevator deflection, positive trailing edge down; enters lift and pitching moment through aero.cl_elevator_per_rad and aero.cm_elevator_per_rad (0 when not recorded)").plausible(-std::f64::consts::FRAC_PI_4, std::f64::consts::FRAC_PI_4),
    real(93, "stabiliser", IN, RAD, DEG, 0.0, "Horizontal stabiliser incidence, positive leading edge up; enters lift and pitching moment through aero.cl_stabiliser_per_rad and aero.cm_stabiliser_per_rad (0 when not recorded)").plausible(-std::f64::consts::FRAC_PI_4, std::f64::consts::FRAC_PI_4),
    real(94, "mu_braking_sigma", OUT, NONE, NONE, 0.0, "One-sigma uncertainty of mu_braking from the same sources as mu_sigma (0 when not valid)"),
    // ---- added with issue 8: was the braking friction-limited? ----------------
    real(95, "max_brake_pressure", PAR, PA, PSI, 20.684e6, "Maximum brake pressure of the brake system, for the friction-limited decision from recorded brake pressure (default a 3000 psi system)").range(1.0e5, 1.0e8),
    boolean(96, "antiskid_active", IN, false, "Antiskid active (releasing) discrete (used when antiskid_active_known)"),
    boolean(97, "antiskid_active_known", IN, false, "True when the recorder supplies the antiskid-active discrete"),
    real(98, "wheel_speed_left", IN, MPS, KT, 0.0, "Left main-wheel peripheral speed (used when wheel_speeds_available)").plausible(-1.0, 400.0),
    real(99, "wheel_speed_right", IN, MPS, KT, 0.0, "Right main-wheel peripheral speed (used when wheel_speeds_available)").plausible(-1.0, 400.0),
    boolean(100, "wheel_speeds_available", IN, false, "True when the recorder supplies main-wheel speeds"),
    boolean(101, "friction_limited", OUT, false, "True when the braking of the described frame was limited by the runway's friction (antiskid cycling, wheel slip at its limit, or brake pressure near maximum while the deceleration does not follow): mu_braking then measures the runway; false: mu_braking is the friction used, a lower bound"),
    integer(102, "friction_limited_evidence", OUT, 0, "What decided friction_limited: 0 nothing recorded that could tell (not limited), 1 antiskid discrete, 2 wheel slip, 3 brake pressure"),
    // ---- added with issue 9: real-time calibration ---------------------------
    boolean(103, "online_calibration", PAR, false, "Calibrate the aircraft model on this flight in real time: fit on the approach and the free roll, freeze at brake application, apply the ground-roll factors to the braking estimate (docs/fmu.md, Real-time calibration). Off by default: the outputs are then the uncalibrated estimate and calibration_state is 0"),
    integer(104, "calibration_state", OUT, 0, "Real-time calibration: 0 off (online_calibration false), 1 collecting the approach, 2 collecting the free roll, 3 frozen (brakes applied: the ground-roll factors are applied to the outputs); in estimate time (the frame estimate_time describes)"),
    real(105, "mu_longitudinal_uncalibrated", OUT, NONE, NONE, 0.0, "mu_longitudinal with the aircraft file as it is (equal to mu_longitudinal unless calibration_state = 3)"),
    real(106, "mu_braking_uncalibrated", OUT, NONE, NONE, 0.0, "mu_braking with the aircraft file as it is (equal to mu_braking unless calibration_state = 3)"),
    real(107, "approach_lift_scale", OUT, NONE, NONE, 0.0, "Approach (airborne) configuration: lift scale (every CL term); the a priori value 1 until identified; reaches the ground roll through the configuration coupling"),
    real(108, "approach_lift_scale_sigma", OUT, NONE, NONE, 0.0, "One-sigma uncertainty of approach_lift_scale (the aircraft file's prior while not identified)"),
    integer(109, "approach_lift_scale_status", OUT, 0, "approach_lift_scale: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound"),
    real(110, "approach_drag_scale", OUT, NONE, NONE, 0.0, "Approach (airborne) configuration: drag scale (every CD term); the a priori value 1 until identified; reaches the ground roll through the configuration coupling"),
    real(111, "approach_drag_scale_sigma", OUT, NONE, NONE, 0.0, "One-sigma uncertainty of approach_drag_scale (the aircraft file's prior while not identified)"),
    integer(112, "approach_drag_scale_status", OUT, 0, "approach_drag_scale: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound"),
    real(113, "approach_thrust_scale", OUT, NONE, NONE, 0.0, "Approach (airborne) configuration: forward thrust scale; the a priori value 1 until identified; reaches the ground roll through the configuration coupling"),
    real(114, "approach_thrust_scale_sigma", OUT, NONE, NONE, 0.0, "One-sigma uncertainty of approach_thrust_scale (the aircraft file's prior while not identified)"),
    integer(115, "approach_thrust_scale_status", OUT, 0, "approach_thrust_scale: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound"),
    real(116, "approach_pitch_trim", OUT, NONE, NONE, 0.0, "Approach (airborne) configuration: pitching-moment trim added to cm0; the a priori value 0 until identified; reaches the ground roll through the configuration coupling"),
    real(117, "approach_pitch_trim_sigma", OUT, NONE, NONE, 0.0, "One-sigma uncertainty of approach_pitch_trim (the aircraft file's prior while not identified)"),
    integer(118, "approach_pitch_trim_status", OUT, 0, "approach_pitch_trim: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound"),
    real(119, "approach_accel_bias_x", OUT, MPS2, NONE, 0.0, "Approach (airborne) configuration: x accelerometer bias, subtracted from specific_force_x; the a priori value 0 until identified; shared with the ground roll (ground_roll_accel_bias_x)"),
    real(120, "approach_accel_bias_x_sigma", OUT, MPS2, NONE, 0.0, "One-sigma uncertainty of approach_accel_bias_x (the aircraft file's prior while not identified)"),
    integer(121, "approach_accel_bias_x_status", OUT, 0, "approach_accel_bias_x: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound"),
    real(122, "approach_accel_bias_z", OUT, MPS2, NONE, 0.0, "Approach (airborne) configuration: z accelerometer bias, subtracted from specific_force_z; the a priori value 0 until identified; shared with the ground roll (ground_roll_accel_bias_z)"),
    real(123, "approach_accel_bias_z_sigma", OUT, MPS2, NONE, 0.0, "One-sigma uncertainty of approach_accel_bias_z (the aircraft file's prior while not identified)"),
    integer(124, "approach_accel_bias_z_status", OUT, 0, "approach_accel_bias_z: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound"),
    real(125, "ground_roll_drag_scale", OUT, NONE, NONE, 0.0, "Ground roll: drag scale in the ground configuration (every CD term), fitted on the free roll, frozen at brake application and applied to the outputs from calibration_state = 3"),
    real(126, "ground_roll_drag_scale_sigma", OUT, NONE, NONE, 0.0, "One-sigma uncertainty of ground_roll_drag_scale"),
    integer(127, "ground_roll_drag_scale_status", OUT, 0, "ground_roll_drag_scale: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound"),
    real(128, "ground_roll_spoiler_drag_scale", OUT, NONE, NONE, 0.0, "Ground roll: spoiler drag increment's own scale, additive to the drag scale, fitted on the free roll, frozen at brake application and applied to the outputs from calibration_state = 3"),
    real(129, "ground_roll_spoiler_drag_scale_sigma", OUT, NONE, NONE, 0.0, "One-sigma uncertainty of ground_roll_spoiler_drag_scale"),
    integer(130, "ground_roll_spoiler_drag_scale_status", OUT, 0, "ground_roll_spoiler_drag_scale: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound"),
    real(131, "ground_roll_thrust_scale", OUT, NONE, NONE, 0.0, "Ground roll: forward (idle) thrust scale, fitted on the free roll (the approach's own is approach_thrust_scale), frozen at brake application and applied to the outputs from calibration_state = 3"),
    real(132, "ground_roll_thrust_scale_sigma", OUT, NONE, NONE, 0.0, "One-sigma uncertainty of ground_roll_thrust_scale"),
    integer(133, "ground_roll_thrust_scale_status", OUT, 0, "ground_roll_thrust_scale: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound"),
    real(134, "ground_roll_reverse_thrust_scale", OUT, NONE, NONE, 0.0, "Ground roll: reverse thrust scale, fitted on the free roll, frozen at brake application and applied to the outputs from calibration_state = 3"),
    real(135, "ground_roll_reverse_thrust_scale_sigma", OUT, NONE, NONE, 0.0, "One-sigma uncertainty of ground_roll_reverse_thrust_scale"),
    integer(136, "ground_roll_reverse_thrust_scale_status", OUT, 0, "ground_roll_reverse_thrust_scale: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound"),
    real(137, "ground_roll_accel_bias_x", OUT, MPS2, NONE, 0.0, "Ground roll: x accelerometer bias, shared by the configurations: fitted on the approach and the free roll together (equal to approach_accel_bias_x), frozen at brake application and applied to the outputs from calibration_state = 3"),
    real(138, "ground_roll_accel_bias_x_sigma", OUT, MPS2, NONE, 0.0, "One-sigma uncertainty of ground_roll_accel_bias_x"),
    integer(139, "ground_roll_accel_bias_x_status", OUT, 0, "ground_roll_accel_bias_x: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound"),
    real(140, "ground_roll_accel_bias_z", OUT, MPS2, NONE, 0.0, "Ground roll: z accelerometer bias, shared by the configurations: fitted on the approach and the free roll together (equal to approach_accel_bias_z), frozen at brake application and applied to the outputs from calibration_state = 3"),
    real(141, "ground_roll_accel_bias_z_sigma", OUT, MPS2, NONE, 0.0, "One-sigma uncertainty of ground_roll_accel_bias_z"),
    integer(142, "ground_roll_accel_bias_z_status", OUT, 0, "ground_roll_accel_bias_z: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound"),
    real(143, "ground_roll_correction", OUT, NEWTON, KN, 0.0, "The free roll's correction of drag less idle thrust (and x bias): the retarding force the ground-roll factors add at the free roll's mean frame, positive when the file's drag less thrust was too small; determined even when drag and thrust are not separated"),
    real(144, "ground_roll_correction_sigma", OUT, NEWTON, KN, 0.0, "One-sigma uncertainty of ground_roll_correction, from the factors' full covariance"),
    // ---- added with issue 9: a height for the approach from the pressure altitude
    real(145, "runway_pressure_altitude", PAR, M, FT, 0.0, "Pressure altitude of the runway's touchdown zone (used when runway_pressure_altitude_available): an airborne frame (on_ground_known and on_ground false) without height_above_runway_available then has the height above the runway of the aircraft file's on-ground value plus max(0, pressure_altitude - runway_pressure_altitude): the approach's ground effect, and rows for the real-time calibration's approach fit. From the airport elevation and the QNH, or the recorder's on-ground pressure altitude at the same airport (docs/fmu.md, Real-time calibration); -1000 m to 6000 m covers every runway at any QNH").range(-1000.0, 6000.0),
    boolean(146, "runway_pressure_altitude_available", PAR, false, "True when runway_pressure_altitude is given: the approach's airborne frames without a measured height get one from the pressure altitude; false: they keep the aircraft file's on-ground value (and the real-time calibration uses no approach rows without height_above_runway_available)"),
    real(147, "ground_roll_lift_scale", OUT, NONE, NONE, 0.0, "Ground roll: lift scale (every CL term) in the ground configuration; the free roll does not see it, the approach's approach_lift_scale reaches it through the configuration coupling (one sigma 5 % apart); frozen at brake application and applied to the outputs from calibration_state = 3"),
    real(148, "ground_roll_lift_scale_sigma", OUT, NONE, NONE, 0.0, "One-sigma uncertainty of ground_roll_lift_scale"),
    integer(149, "ground_roll_lift_scale_status", OUT, 0, "ground_roll_lift_scale: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound"),
    real(150, "ground_roll_pitch_trim", OUT, NONE, NONE, 0.0, "Ground roll: pitching-moment trim added to cm0 in the ground configuration; from the approach's approach_pitch_trim through the configuration coupling (one sigma 0.008 apart); frozen at brake application and applied to the outputs from calibration_state = 3"),
    real(151, "ground_roll_pitch_trim_sigma", OUT, NONE, NONE, 0.0, "One-sigma uncertainty of ground_roll_pitch_trim"),
    integer(152, "ground_roll_pitch_trim_status", OUT, 0, "ground_roll_pitch_trim: 0 prior kept (not identified by this flight, or no data yet), 1 identified, 2 identified only in combination with another factor (posterior correlation above 0.9), 3 fitted outside its bounds and fixed at the bound"),
];

/// Number of variables (and one more than the largest value reference).
pub const N_VARS: usize = VARIABLES.len();

/// The variable with value reference `vr`, if any.
pub fn by_vr(vr: u32) -> Option<&'static Var> {
    VARIABLES.get(vr as usize).filter(|v| v.vr == vr)
}

/// The variable called `name`, if any.
pub fn by_name(name: &str) -> Option<&'static Var> {
    VARIABLES.iter().find(|v| v.name == name)
}

// ---- GUID / instantiation token ------------------------------------------

/// Bump when the model's behaviour or its saved-state layout changes without
/// a change to the table or the shipped aircraft file (both are hashed).
pub const MODEL_REVISION: &str = "runway-friction-fmu model 7";

const fn fnv1a(mut h: u64, bytes: &[u8]) -> u64 {
    let mut i = 0;
    while i < bytes.len() {
        h ^= bytes[i] as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
        i += 1;
    }
    h
}

const fn hash_table(seed: u64) -> u64 {
    let mut h = fnv1a(seed, MODEL_REVISION.as_bytes());
    let mut i = 0;
    while i < VARIABLES.len() {
        let v = &VARIABLES[i];
        h = fnv1a(h, v.name.as_bytes());
        h = fnv1a(h, &v.vr.to_le_bytes());
        h = fnv1a(h, v.ty.fmi2_name().as_bytes());
        h = fnv1a(h, v.causality.name().as_bytes());
        h = fnv1a(h, v.variability.name().as_bytes());
        if let Some(u) = v.unit {
            h = fnv1a(h, u.as_bytes());
        }
        if let Some(init) = v.initial {
            h = fnv1a(h, init.name().as_bytes());
        }
        h = match v.start {
            Start::None => h,
            Start::Real(x) => fnv1a(h, &x.to_bits().to_le_bytes()),
            Start::Integer(x) => fnv1a(h, &x.to_le_bytes()),
            Start::Boolean(b) => fnv1a(h, &[b as u8]),
            Start::String(t) => fnv1a(h, t.as_bytes()),
        };
        if let Some((lo, hi)) = v.range {
            h = fnv1a(h, b"range");
            h = fnv1a(h, &lo.to_bits().to_le_bytes());
            h = fnv1a(h, &hi.to_bits().to_le_bytes());
        }
        if let Some((lo, hi)) = v.plausible {
            h = fnv1a(h, b"plausible");
            h = fnv1a(h, &lo.to_bits().to_le_bytes());
            h = fnv1a(h, &hi.to_bits().to_le_bytes());
        }
        h = fnv1a(h, b";");
        i += 1;
    }
    // The shipped aircraft is part of the model: a description and a binary
    // built from different aircraft files must not pass for each other.
    fnv1a(h, estimator::aircraft::DEFAULT_AIRCRAFT_TOML.as_bytes())
}

const fn guid_bytes() -> [u8; 38] {
    let hi = hash_table(0xcbf2_9ce4_8422_2325);
    let lo = hash_table(0x84222325_cbf29ce4);
    let hex = b"0123456789abcdef";
    let mut out = [0u8; 38];
    out[0] = b'{';
    out[37] = b'}';
    let mut pos = 1;
    let mut nibble = 0;
    while nibble < 32 {
        if nibble == 8 || nibble == 12 || nibble == 16 || nibble == 20 {
            out[pos] = b'-';
            pos += 1;
        }
        let word = if nibble < 16 { hi } else { lo };
        let shift = 60 - 4 * (nibble % 16);
        out[pos] = hex[((word >> shift) & 0xf) as usize];
        pos += 1;
        nibble += 1;
    }
    out
}

const GUID_BYTES: [u8; 38] = guid_bytes();

/// The FMI 2 GUID and FMI 3 instantiation token, derived from the table.
pub const GUID: &str = match std::str::from_utf8(&GUID_BYTES) {
    Ok(s) => s,
    Err(_) => panic!("GUID is ASCII"),
};

const _: () = {
    // Value reference == table position, checked at compile time.
    let mut i = 0;
    while i < VARIABLES.len() {
        assert!(
            VARIABLES[i].vr as usize == i,
            "value reference must equal the table position"
        );
        i += 1;
    }
};

#[cfg(test)]
mod tests {
    use super::*;
    use estimator::Aircraft;

    #[test]
    fn names_unique_and_described() {
        for (i, a) in VARIABLES.iter().enumerate() {
            assert!(!a.description.is_empty(), "{} has no description", a.name);
            for b in &VARIABLES[i + 1..] {
                assert_ne!(a.name, b.name);
            }
            if let Some(u) = a.unit {
                let def = UNITS
                    .iter()
                    .find(|d| d.name == u)
                    .unwrap_or_else(|| panic!("unit {u} not defined"));
                if let Some(d) = a.display_unit {
                    assert!(
                        def.display.iter().any(|x| x.name == d),
                        "{}: display unit {d}",
                        a.name
                    );
                }
            } else {
                assert!(a.display_unit.is_none());
            }
        }
    }

    #[test]
    fn override_starts_match_the_shipped_aircraft() {
        let a = Aircraft::default_bizjet();
        let m = &a.mass;
        let g = &a.gear;
        let want = [
            m.mass_kg,
            m.cg_m[0],
            m.cg_m[1],
            m.cg_m[2],
            m.ixx_kg_m2,
            m.iyy_kg_m2,
            m.izz_kg_m2,
            m.ixz_kg_m2,
            g.nose.contact_m[0],
            g.nose.contact_m[1],
            g.nose.contact_m[2],
            g.left.contact_m[0],
            g.left.contact_m[1],
            g.left.contact_m[2],
            g.right.contact_m[0],
            g.right.contact_m[1],
            g.right.contact_m[2],
        ];
        let got: Vec<f64> = AIRCRAFT_OVERRIDES
            .map(|r| match by_vr(r).map(|v| v.start) {
                Some(Start::Real(x)) => x,
                other => panic!("{other:?}"),
            })
            .collect();
        assert_eq!(got, want);
    }

    #[test]
    fn named_vrs_point_at_the_right_names() {
        for (v, name) in [
            (vr::AIRCRAFT_IXX, "aircraft_ixx"),
            (vr::NOSE_GEAR_X, "nose_gear_x"),
            (vr::LEFT_GEAR_X, "left_gear_x"),
            (vr::RIGHT_GEAR_X, "right_gear_x"),
            (vr::AIRCRAFT_CG_X, "aircraft_cg_x"),
            (vr::SPECIFIC_FORCE_X, "specific_force_x"),
            (vr::ROLL, "roll"),
            (vr::PITCH, "pitch"),
            (vr::HEADING, "heading"),
            (vr::BODY_RATE_P, "body_rate_p"),
            (vr::BODY_RATES_AVAILABLE, "body_rates_available"),
            (vr::ALPHA, "alpha"),
            (vr::BETA, "beta"),
            (vr::TRUE_AIRSPEED, "true_airspeed"),
            (vr::GROUND_SPEED, "ground_speed"),
            (vr::PRESSURE_ALTITUDE, "pressure_altitude"),
            (vr::OUTSIDE_AIR_TEMPERATURE, "outside_air_temperature"),
            (vr::THRUST_1, "thrust_1"),
            (vr::MASS, "mass"),
            (vr::FLAP, "flap"),
            (vr::SPOILER, "spoiler"),
            (vr::BRAKE_PRESSURE_LEFT, "brake_pressure_left"),
            (vr::BRAKE_PRESSURE_RIGHT, "brake_pressure_right"),
            (vr::BRAKE_PRESSURE_AVAILABLE, "brake_pressure_available"),
            (vr::ON_GROUND, "on_ground"),
            (vr::ON_GROUND_KNOWN, "on_ground_known"),
            (vr::HEIGHT_ABOVE_RUNWAY, "height_above_runway"),
            (vr::HEIGHT_AVAILABLE, "height_above_runway_available"),
            (vr::EXT_AERO_FORCE_X, "ext_aero_force_x"),
            (vr::EXT_AERO_MOMENT_X, "ext_aero_moment_x"),
            (vr::EXT_AERO_AVAILABLE, "ext_aero_available"),
            (vr::NOSE_NORMAL_LOAD, "nose_normal_load"),
            (vr::TOTAL_NORMAL_LOAD, "total_normal_load"),
            (vr::LONGITUDINAL_FRICTION, "longitudinal_friction"),
            (vr::LATERAL_FRICTION, "lateral_friction"),
            (vr::MU_LONGITUDINAL, "mu_longitudinal"),
            (vr::MU_LATERAL, "mu_lateral"),
            (vr::MU_BRAKING, "mu_braking"),
            (vr::MU_SIGMA, "mu_sigma"),
            (vr::VALID, "valid"),
            (vr::STATUS, "status"),
            (vr::ESTIMATE_TIME, "estimate_time"),
            (vr::FDR_INTERVAL, "fdr_interval"),
            (vr::FILTER_WINDOW, "filter_window"),
            (vr::SMOOTH_MEASUREMENTS, "smooth_measurements"),
            (vr::RUNWAY_HEADING, "runway_heading"),
            (vr::RUNWAY_GRADIENT, "runway_gradient"),
            (vr::USE_EXTERNAL_AERO, "use_external_aero"),
            (vr::MIN_TOTAL_LOAD_FRACTION, "min_total_load_fraction"),
            (vr::MIN_GEAR_LOAD_FRACTION, "min_gear_load_fraction"),
            (vr::MIN_GROUND_SPEED, "min_ground_speed"),
            (vr::AIRCRAFT_FILE, "aircraft_file"),
            (vr::AIRCRAFT_MASS, "aircraft_mass"),
        ] {
            assert_eq!(by_vr(v).map(|x| x.name), Some(name));
        }
        assert_eq!(
            by_name("right_gear_z").map(|v| v.vr),
            Some(AIRCRAFT_OVERRIDES.end - 1)
        );
        assert_eq!(
            by_name("ext_aero_available").map(|v| v.vr),
            Some(vr::NOSE_NORMAL_LOAD - 1)
        );
        assert_eq!(
            by_name("override_right_gear").map(|v| v.vr),
            Some(vr::OVERRIDE_RIGHT_GEAR)
        );
        assert_eq!(
            by_vr(vr::FILTER_WINDOW_DURATION).map(|v| v.name),
            Some("filter_window_duration")
        );
        assert_eq!(
            by_vr(vr::MIN_GEAR_STATIC_FRACTION).map(|v| v.name),
            Some("min_gear_static_fraction")
        );
        assert_eq!(by_vr(vr::ELEVATOR).map(|v| v.name), Some("elevator"));
        assert_eq!(by_vr(vr::STABILISER).map(|v| v.name), Some("stabiliser"));
        assert_eq!(
            by_vr(vr::MU_BRAKING_SIGMA).map(|v| v.name),
            Some("mu_braking_sigma")
        );
        assert_eq!(by_vr(vr::OVERRIDE_MASS).map(|v| v.name), Some("override_mass"));
        assert_eq!(
            by_vr(vr::RUNWAY_PRESSURE_ALTITUDE).map(|v| v.name),
            Some("runway_pressure_altitude")
        );
        assert_eq!(
            by_vr(vr::RUNWAY_PRESSURE_ALTITUDE_AVAILABLE).map(|v| v.name),
            Some("runway_pressure_altitude_available")
        );
        for k in 0..AIRCRAFT_OVERRIDES.len() {
            let v = by_vr(AIRCRAFT_OVERRIDES.start + k as u32).unwrap();
            let switch = by_vr(override_switch(k)).unwrap().name;
            assert!(v.description.contains(switch), "{}: {switch}", v.name);
        }
    }

    #[test]
    fn guid_shape() {
        assert_eq!(GUID.len(), 38);
        assert!(GUID.starts_with('{') && GUID.ends_with('}'));
    }
}
