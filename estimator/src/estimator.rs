//! The real-time estimator: one call per recorder frame, nothing allocated.
//!
//! Per frame the step (1) checks the sample and holds the last good one in
//! its place if it is bad, so a NaN never enters the filter; (2) pushes every
//! signal into a window of the same length; (3) at the window's centre takes
//! smoothed values, Euler-angle rates and accelerations (or recorded rates);
//! (4) forms the residual tyre force and moment about the CG; (5) solves the
//! six-unknown equilibrium; (6) expresses the forces in runway axes and forms
//! the friction coefficients and their uncertainty.

use crate::aero::{aero_wrench, thrust_wrench, AeroState, Wrench};
use crate::aircraft::{Aircraft, MAX_ENGINES};
use crate::atmosphere::air_density_kg_m3;
use crate::equilibrium::Equilibrium;
use crate::filter::{SavitzkyGolay, Window, MAX_WINDOW};
use crate::frames::{Body, EulerAngles, RunwayOrientation, Vec3};
use crate::friction_limited::{BrakeRecord, BrakingEvidence, FrictionLimited};
use crate::sample::{status, Estimate, FdrSample, GearEstimate, SigmaParts};
use serde::{Deserialize, Serialize};
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI, TAU};

/// Settings of one estimator instance.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct EstimatorConfig {
    /// Recorder frame interval; samples must arrive at this spacing.
    pub sample_interval_s: f64,
    /// Filter window span in seconds, from the oldest to the newest frame
    /// of the window; the frame count is derived from it and the frame
    /// interval ([`EstimatorConfig::window_samples`]). The default, 1 s, is
    /// chosen from the recorder's attitude noise (docs/estimator.md,
    /// "Filter window"): it keeps the nose-load noise from twice
    /// differentiated pitch below 0.25 % of the weight at any frame rate
    /// from 8 Hz up, and it gives the 9 frames the thesis rate (8 Hz) used.
    pub filter_window_s: f64,
    /// Filter window length in frames (odd, 3..=[`MAX_WINDOW`]); when
    /// non-zero it overrides `filter_window_s` (the option of callers that
    /// count frames). 0, the default, derives it from `filter_window_s`.
    /// The delay is half of one less than the frame count, in frames.
    pub filter_window_samples: usize,
    /// Smooth every measured signal with the window (true) or only delay it
    /// to stay in sync with the differentiated attitude (false).
    pub smooth_measurements: bool,
    pub runway: RunwayOrientation,
    /// Minimum total normal load, as a fraction of the weight, for a valid estimate.
    pub min_total_load_fraction: f64,
    /// Minimum normal load on each gear, as a fraction of the weight (a
    /// floor common to all gears; 0 by default, the static-share rule below
    /// is the one that fits every aircraft).
    pub min_gear_load_fraction: f64,
    /// Minimum normal load on each gear, as a fraction of that gear's own
    /// static load at the current mass ([`Aircraft::static_gear_loads_n`]):
    /// 0.1 by default, i.e. 0.85 % of the weight on the shipped bizjet's
    /// nose (static share 8.5 %) and 0.8-1.2 % on an airliner's (8-12 %),
    /// whose nose carries 1.4-1.8 % of the weight in the free roll.
    /// The gate is applied to the quasi-static loads (see `evaluate`).
    pub min_gear_static_fraction: f64,
    /// Minimum ground speed for a valid estimate.
    pub min_ground_speed_mps: f64,
    /// Use [`FdrSample::external_aero`] instead of the built-in model.
    pub use_external_aero: bool,
    /// The brakes' maximum pressure, for the friction-limited decision from
    /// recorded brake pressure ([`crate::friction_limited`]).
    pub max_brake_pressure_pa: f64,
}

impl Default for EstimatorConfig {
    fn default() -> Self {
        Self {
            sample_interval_s: 0.125,
            filter_window_s: DEFAULT_FILTER_WINDOW_S,
            filter_window_samples: 0,
            smooth_measurements: true,
            runway: RunwayOrientation::default(),
            min_total_load_fraction: 0.3,
            min_gear_load_fraction: 0.0,
            min_gear_static_fraction: 0.1,
            min_ground_speed_mps: 1.0,
            use_external_aero: false,
            max_brake_pressure_pa: crate::friction_limited::DEFAULT_MAX_BRAKE_PRESSURE_PA,
        }
    }
}

/// Default filter window span (s); see [`EstimatorConfig::filter_window_s`].
pub const DEFAULT_FILTER_WINDOW_S: f64 = 1.0;

/// Fewest frames a window derived from `filter_window_s` has: a quadratic
/// fitted to 3 frames interpolates them (no smoothing at all), 5 is the
/// first window that averages noise at all.
pub const MIN_DERIVED_WINDOW: usize = 5;

impl EstimatorConfig {
    /// The filter window in frames: `filter_window_samples` when set,
    /// otherwise `filter_window_s / sample_interval_s + 1` rounded to the
    /// nearest frame and then up to odd, at least [`MIN_DERIVED_WINDOW`].
    pub fn window_samples(&self) -> Result<usize, ConfigError> {
        let bad = |field, value: String, reason| Err(ConfigError::Invalid { field, value, reason });
        if self.filter_window_samples != 0 {
            let n = self.filter_window_samples;
            if !(3..=MAX_WINDOW).contains(&n) || n.is_multiple_of(2) {
                return bad(
                    "filter_window_samples",
                    format!("{n}"),
                    "must be odd, from 3 to 129 (or 0 to derive it from filter_window_s)",
                );
            }
            return Ok(n);
        }
        let (t, dt) = (self.filter_window_s, self.sample_interval_s);
        if !(t.is_finite() && t > 0.0) {
            return bad("filter_window_s", format!("{t}"), "must be positive");
        }
        if !(dt.is_finite() && dt > 0.0) {
            return bad("sample_interval_s", format!("{dt}"), "must be positive");
        }
        let frames = (t / dt).round() + 1.0;
        if frames > MAX_WINDOW as f64 {
            return bad(
                "filter_window_s",
                format!("{t}"),
                "spans more than 129 frames at this sample interval",
            );
        }
        // frames <= MAX_WINDOW, which is odd, so rounding up to odd stays within it.
        let n = (frames as usize).max(MIN_DERIVED_WINDOW);
        Ok(n | 1)
    }
}

/// A configuration or aircraft problem found when building an estimator.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum ConfigError {
    #[error("estimator config: `{field}` = {value}: {reason}")]
    Invalid {
        field: &'static str,
        value: String,
        reason: &'static str,
    },
    #[error(transparent)]
    Aircraft(#[from] crate::aircraft::AircraftError),
}

/// Allowed deviation of a frame spacing from the configured interval, as a
/// fraction of it (recorder clocks jitter; a missed frame is a 100 % jump).
const TIME_TOLERANCE: f64 = 0.01;

// Channel layout of the per-signal windows.
const FX: usize = 0;
const ROLL: usize = 3;
const PITCH: usize = 4;
const YAW: usize = 5;
const P: usize = 6;
const ALPHA: usize = 9;
const BETA: usize = 10;
const TAS: usize = 11;
const GS: usize = 12;
const PALT: usize = 13;
const OAT: usize = 14;
const THRUST: usize = 15;
const MASS: usize = THRUST + MAX_ENGINES;
const FLAP: usize = MASS + 1;
const SPOILER: usize = MASS + 2;
const HEIGHT: usize = MASS + 3;
const ELEVATOR: usize = MASS + 4;
const STABILISER: usize = MASS + 5;
const EXT_F: usize = MASS + 6;
const EXT_M: usize = EXT_F + 3;
/// 1 when recorded rates were present, 0 otherwise.
const HAS_RATES: usize = EXT_M + 3;
const HAS_EXT: usize = HAS_RATES + 1;
/// 1 ground, 0 air, -1 unknown.
const ON_GROUND: usize = HAS_EXT + 1;
/// Brake evidence, carried through the window so that it describes the same
/// frame as the estimate: left/right brake pressure and its flag, left/right
/// main-wheel speed and its flag, antiskid (1 active, 0 not, -1 unknown).
const BRAKE: usize = ON_GROUND + 1;
const HAS_BRAKE: usize = BRAKE + 2;
const WHEEL: usize = HAS_BRAKE + 1;
const HAS_WHEEL: usize = WHEEL + 2;
const ANTISKID: usize = HAS_WHEEL + 1;
const SAMPLE_OK: usize = ANTISKID + 1;
const TIME: usize = SAMPLE_OK + 1;
const NCH: usize = TIME + 1;

/// Causal friction estimator for one aircraft.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Estimator {
    aircraft: Aircraft,
    config: EstimatorConfig,
    equilibrium: Equilibrium,
    sg: SavitzkyGolay,
    windows: Vec<Window>,
    /// The last usable sample's channels (valid when `has_last_good`).
    last_good: Vec<f64>,
    has_last_good: bool,
    scratch: Vec<f64>,
    /// Raw Euler angles of the last good sample and the unwrap offsets.
    last_raw_euler: Option<[f64; 3]>,
    /// Ground-effect height when none is recorded (from the aircraft geometry).
    aero_height_on_ground_m: f64,
    /// Main-gear braking force at full brake pressure (from the aircraft).
    brake_force_capacity_n: f64,
    euler_offset: [f64; 3],
    /// The held airspeed and ground speed ([`HeldSpeed`]).
    #[serde(default)]
    held_speed: [HeldSpeed; 2],
}

/// The longest recorder interval a held speed is carried forward over (s).
pub const MAX_HOLD_S: f64 = 2.0;

/// A recorded speed, when it was first seen, and how long the previous
/// value lasted. A frame-based recorder repeats a slow parameter's last
/// sample until the next (Appendix M: the airspeed and ground speed once a
/// second), so in the braking roll the held speed reads up to one
/// interval's deceleration high, the drag too high and the braking mu low
/// (-1.1 % on the simulator's dry landing, exact recorder). The estimator
/// carries a repeated value forward by the along-runway acceleration the
/// accelerometers and attitude measure, `v + a (t - t_first_seen)`: causal,
/// no latency. Only over the recorder's own interval, learned from the
/// channel (the previous value's duration, at most [`MAX_HOLD_S`]): a value
/// that lasts longer (a constant, a stuck channel, a synthetic constant) is
/// the recorded value again, and nothing changes for a channel that updates
/// every frame. The airspeed is carried with the ground's acceleration (the
/// wind taken as steady over one interval). Offline,
/// [`crate::held::reconstruct_held`] interpolates instead and leaves nothing
/// repeated.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
struct HeldSpeed {
    bits: u64,
    first_seen_s: f64,
    /// The previous value's duration (s); 0 before one has been seen.
    previous_s: f64,
    seen: bool,
}

impl HeldSpeed {
    /// The speed at `t_s` from the recorded `raw` and the acceleration.
    fn carry(&mut self, raw: f64, t_s: f64, accel_mps2: f64) -> f64 {
        if !self.seen || raw.to_bits() != self.bits {
            let previous_s = if self.seen { t_s - self.first_seen_s } else { 0.0 };
            *self = HeldSpeed {
                bits: raw.to_bits(),
                first_seen_s: t_s,
                previous_s: if previous_s.is_finite() && previous_s <= MAX_HOLD_S {
                    previous_s
                } else {
                    0.0
                },
                seen: true,
            };
        }
        let age = t_s - self.first_seen_s;
        if age > 0.0 && age < self.previous_s && accel_mps2.is_finite() {
            (raw + accel_mps2 * age).max(0.0)
        } else {
            raw
        }
    }
}

impl Estimator {
    pub fn new(aircraft: Aircraft, config: EstimatorConfig) -> Result<Self, ConfigError> {
        aircraft.validate("(in memory)")?;
        let bad = |field, value: String, reason| Err(ConfigError::Invalid { field, value, reason });
        if !(config.sample_interval_s.is_finite() && config.sample_interval_s > 0.0) {
            return bad(
                "sample_interval_s",
                format!("{}", config.sample_interval_s),
                "must be positive",
            );
        }
        let n = config.window_samples()?;
        for (field, v) in [
            ("min_total_load_fraction", config.min_total_load_fraction),
            ("min_gear_load_fraction", config.min_gear_load_fraction),
            ("min_gear_static_fraction", config.min_gear_static_fraction),
            ("min_ground_speed_mps", config.min_ground_speed_mps),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return bad(field, format!("{v}"), "must be zero or positive");
            }
        }
        if !(config.max_brake_pressure_pa.is_finite() && config.max_brake_pressure_pa > 0.0) {
            return bad(
                "max_brake_pressure_pa",
                format!("{}", config.max_brake_pressure_pa),
                "must be positive",
            );
        }
        if !(config.runway.heading_rad.is_finite() && config.runway.gradient_rad.abs() < 0.2) {
            return bad(
                "runway",
                format!("{:?}", config.runway),
                "heading must be finite and gradient below 0.2 rad",
            );
        }
        let sg = SavitzkyGolay::new(n, config.sample_interval_s).expect("checked above");
        let equilibrium = Equilibrium::new(
            aircraft.gear_contacts_from_cg(),
            aircraft.static_gear_loads_n(aircraft.mass.mass_kg),
        )
        .ok_or(ConfigError::Invalid {
            field: "aircraft.gear",
            value: "contact points".into(),
            reason: "gear geometry makes the equilibrium singular",
        })?;
        let aero_height_on_ground_m = aircraft.aero_height_on_ground_m();
        let brake_force_capacity_n = crate::friction_limited::brake_force_capacity_n(&aircraft);
        Ok(Self {
            aircraft,
            config,
            equilibrium,
            sg,
            windows: vec![Window::new(n); NCH],
            last_good: vec![0.0; NCH],
            has_last_good: false,
            scratch: vec![0.0; NCH],
            last_raw_euler: None,
            aero_height_on_ground_m,
            brake_force_capacity_n,
            euler_offset: [0.0; 3],
            held_speed: [HeldSpeed::default(); 2],
        })
    }

    pub fn aircraft(&self) -> &Aircraft {
        &self.aircraft
    }
    pub fn config(&self) -> &EstimatorConfig {
        &self.config
    }
    /// How far each estimate lags the newest input.
    pub fn delay_s(&self) -> f64 {
        self.sg.delay_s()
    }
    pub fn delay_samples(&self) -> usize {
        self.sg.delay_samples()
    }

    /// Check the invariants the constructor establishes, for an estimator
    /// restored from bytes (deserialisation bypasses [`Estimator::new`]):
    /// rebuilds the derived parts from the aircraft and settings and compares.
    pub fn check_restored(&self) -> Result<(), ConfigError> {
        let fresh = Estimator::new(self.aircraft.clone(), self.config.clone())?;
        let n = fresh.sg.len();
        let consistent = self.sg == fresh.sg
            && self.equilibrium == fresh.equilibrium
            && self.aero_height_on_ground_m.to_bits() == fresh.aero_height_on_ground_m.to_bits()
            && self.windows.len() == NCH
            && self.windows.iter().all(|w| w.is_consistent_with(n))
            && self.last_good.len() == NCH
            && self.scratch.len() == NCH;
        if consistent {
            Ok(())
        } else {
            Err(ConfigError::Invalid {
                field: "state",
                value: "restored estimator".into(),
                reason: "its internal state does not match its aircraft and settings",
            })
        }
    }

    /// Back to the freshly constructed state.
    pub fn reset(&mut self) {
        self.windows.iter_mut().for_each(Window::clear);
        self.has_last_good = false;
        self.last_good.iter_mut().for_each(|v| *v = 0.0);
        self.scratch.iter_mut().for_each(|v| *v = 0.0);
        self.last_raw_euler = None;
        self.euler_offset = [0.0; 3];
        self.held_speed = [HeldSpeed::default(); 2];
    }

    /// Range and finiteness check of one sample; `false` means do not use it.
    pub fn sample_is_usable(&self, s: &FdrSample) -> bool {
        let thrust_limit = 4.0
            * self
                .aircraft
                .engines
                .iter()
                .map(|e| e.max_thrust_n)
                .fold(0.0, f64::max);
        let finite_in = |v: f64, lo: f64, hi: f64| v.is_finite() && v >= lo && v <= hi;
        let f = &s.specific_force_body_mps2;
        f.is_finite()
            && f.norm() < 100.0
            && s.time_s.is_finite()
            && finite_in(s.attitude.roll_rad, -PI, PI)
            && finite_in(s.attitude.pitch_rad, -FRAC_PI_2, FRAC_PI_2)
            && finite_in(s.attitude.yaw_rad, -TAU, TAU)
            && s.body_rates_radps
                .is_none_or(|w| w.is_finite() && w.norm() < 10.0)
            && finite_in(s.alpha_rad, -FRAC_PI_2, FRAC_PI_2)
            && finite_in(s.beta_rad, -FRAC_PI_2, FRAC_PI_2)
            && finite_in(s.true_airspeed_mps, 0.0, 400.0)
            && finite_in(s.ground_speed_mps, 0.0, 400.0)
            && finite_in(s.pressure_altitude_m, -1_000.0, 11_000.0)
            && finite_in(s.outside_air_temperature_k, 150.0, 350.0)
            && s.net_thrust_n
                .iter()
                .all(|t| finite_in(*t, -thrust_limit, thrust_limit))
            && finite_in(s.mass_kg, 1.0, 1.0e6)
            && finite_in(s.flap_rad, -0.1, FRAC_PI_2)
            && finite_in(s.spoiler_fraction, 0.0, 1.0)
            && finite_in(s.elevator_rad, -FRAC_PI_4, FRAC_PI_4)
            && finite_in(s.stabiliser_rad, -FRAC_PI_4, FRAC_PI_4)
            && s.height_above_runway_m
                .is_none_or(|h| finite_in(h, -1.0, 10_000.0))
            && s.external_aero
                .is_none_or(|e| e.force_body_n.is_finite() && e.moment_body_n_m.is_finite())
            && s.brake_pressure_pa
                .is_none_or(|b| b.iter().all(|p| p.is_finite()))
            && s.main_wheel_speed_mps
                .is_none_or(|w| w.iter().all(|v| v.is_finite()))
    }

    fn unwrap_euler(&mut self, e: &EulerAngles) -> [f64; 3] {
        let raw = [e.roll_rad, e.pitch_rad, e.yaw_rad];
        if let Some(last) = self.last_raw_euler {
            for i in [0, 2] {
                // Remove whole turns between consecutive samples, however
                // many (recorders wrap at 0/360 or at +-180 deg).
                let d = raw[i] - last[i];
                self.euler_offset[i] -= TAU * (d / TAU).round();
            }
        }
        self.last_raw_euler = Some(raw);
        [
            raw[0] + self.euler_offset[0],
            raw[1],
            raw[2] + self.euler_offset[2],
        ]
    }

    fn channels(&mut self, s: &FdrSample) {
        let e = self.unwrap_euler(&s.attitude);
        // The along-heading acceleration in the runway plane, from the
        // specific force and gravity, for the held speeds.
        let c_rb = self.config.runway.body_to_runway(&s.attitude);
        let g_rwy = self.config.runway.runway_to_ned().inverse()
            * Vec3::<crate::frames::Ned>::new(0.0, 0.0, crate::G0_MPS2);
        let a_rwy = c_rb * s.specific_force_body_mps2 + g_rwy;
        let x = c_rb * Vec3::<Body>::new(1.0, 0.0, 0.0);
        let h = x.x().hypot(x.y());
        let accel_along = if h > 0.0 {
            (a_rwy.x() * x.x() + a_rwy.y() * x.y()) / h
        } else {
            f64::NAN
        };
        let tas = self.held_speed[0].carry(s.true_airspeed_mps, s.time_s, accel_along);
        let gs = self.held_speed[1].carry(s.ground_speed_mps, s.time_s, accel_along);
        let c = &mut self.scratch;
        c[FX..FX + 3].copy_from_slice(&s.specific_force_body_mps2.to_array());
        c[ROLL..ROLL + 3].copy_from_slice(&e);
        c[P..P + 3].copy_from_slice(&s.body_rates_radps.unwrap_or_default().to_array());
        c[ALPHA] = s.alpha_rad;
        c[BETA] = s.beta_rad;
        c[TAS] = tas;
        c[GS] = gs;
        c[PALT] = s.pressure_altitude_m;
        c[OAT] = s.outside_air_temperature_k;
        let n_eng = self.aircraft.engines.len();
        c[THRUST..THRUST + MAX_ENGINES].copy_from_slice(&s.net_thrust_n);
        // Absent engines carry no thrust, whatever placeholder the recorder wrote.
        c[THRUST + n_eng..THRUST + MAX_ENGINES]
            .iter_mut()
            .for_each(|t| *t = 0.0);
        c[MASS] = s.mass_kg;
        c[FLAP] = s.flap_rad;
        c[SPOILER] = s.spoiler_fraction;
        c[HEIGHT] = s.height_above_runway_m.unwrap_or(self.aero_height_on_ground_m);
        c[ELEVATOR] = s.elevator_rad;
        c[STABILISER] = s.stabiliser_rad;
        let ext = s.external_aero.unwrap_or_default();
        c[EXT_F..EXT_F + 3].copy_from_slice(&ext.force_body_n.to_array());
        c[EXT_M..EXT_M + 3].copy_from_slice(&ext.moment_body_n_m.to_array());
        c[HAS_RATES] = if s.body_rates_radps.is_some() { 1.0 } else { 0.0 };
        c[HAS_EXT] = if s.external_aero.is_some() { 1.0 } else { 0.0 };
        c[ON_GROUND] = match s.on_ground {
            Some(true) => 1.0,
            Some(false) => 0.0,
            None => -1.0,
        };
        let brake = s.brake_pressure_pa.unwrap_or_default();
        c[BRAKE..BRAKE + 2].copy_from_slice(&brake);
        c[HAS_BRAKE] = if s.brake_pressure_pa.is_some() { 1.0 } else { 0.0 };
        let wheel = s.main_wheel_speed_mps.unwrap_or_default();
        c[WHEEL..WHEEL + 2].copy_from_slice(&wheel);
        c[HAS_WHEEL] = if s.main_wheel_speed_mps.is_some() {
            1.0
        } else {
            0.0
        };
        c[ANTISKID] = match s.antiskid_active {
            Some(true) => 1.0,
            Some(false) => 0.0,
            None => -1.0,
        };
        c[SAMPLE_OK] = 1.0;
        c[TIME] = s.time_s;
    }

    /// Feed one recorder frame; returns the estimate for the frame
    /// [`Self::delay_samples`] frames earlier.
    pub fn step(&mut self, s: &FdrSample) -> Estimate {
        if self.sample_is_usable(s) {
            self.channels(s);
            self.last_good.copy_from_slice(&self.scratch);
            self.has_last_good = true;
        } else {
            // Hold the last good sample in the bad one's place, marked bad,
            // with the bad sample's time if it has one.
            if !self.has_last_good {
                // Stamped like every warming-up frame (its time less the
                // delay), so estimate times never step back when the first
                // good frame arrives.
                return Estimate {
                    time_s: if s.time_s.is_finite() {
                        s.time_s - self.sg.delay_s()
                    } else {
                        0.0
                    },
                    status: status::INPUT_INVALID | status::WARMING_UP,
                    ..Estimate::default()
                };
            }
            self.scratch.copy_from_slice(&self.last_good);
            self.scratch[SAMPLE_OK] = 0.0;
            if s.time_s.is_finite() {
                self.scratch[TIME] = s.time_s;
            }
        }
        // The window's weights assume frames exactly `sample_interval_s`
        // apart: on a gap, a repeat or a step back in time the window
        // restarts rather than differentiate across the break.
        let mut restarted = 0;
        if self.windows[TIME].filled() > 0 {
            let dt = self.scratch[TIME] - self.windows[TIME].newest();
            let nominal = self.config.sample_interval_s;
            if (dt - nominal).abs() > TIME_TOLERANCE * nominal {
                self.windows.iter_mut().for_each(Window::clear);
                restarted = status::TIME_DISCONTINUITY;
            }
        }
        for (w, v) in self.windows.iter_mut().zip(self.scratch.iter()) {
            w.push(*v);
        }
        if !self.windows[TIME].is_full() {
            return Estimate {
                time_s: self.scratch[TIME] - self.sg.delay_s(),
                status: status::WARMING_UP | restarted,
                ..Estimate::default()
            };
        }
        self.evaluate()
    }

    fn value(&self, ch: usize) -> f64 {
        if self.config.smooth_measurements {
            self.sg.smooth(&self.windows[ch])
        } else {
            self.sg.centre(&self.windows[ch])
        }
    }
    fn value3(&self, ch: usize) -> Vec3<Body> {
        Vec3::new(self.value(ch), self.value(ch + 1), self.value(ch + 2))
    }
    fn centre(&self, ch: usize) -> f64 {
        self.sg.centre(&self.windows[ch])
    }
    fn window_all(&self, ch: usize, v: f64) -> bool {
        (0..self.sg.len()).all(|i| self.windows[ch].get(i) == v)
    }

    /// Rates and angular accelerations at the window centre.
    fn rates(&self) -> (EulerAngles, Vec3<Body>, Vec3<Body>) {
        let (phi, dphi, ddphi) = self.sg.apply(&self.windows[ROLL]);
        let (theta, dtheta, ddtheta) = self.sg.apply(&self.windows[PITCH]);
        let (psi, dpsi, ddpsi) = self.sg.apply(&self.windows[YAW]);
        let att = EulerAngles::new(phi, theta, psi);
        if self.window_all(HAS_RATES, 1.0) {
            let mut w = [0.0; 3];
            let mut wd = [0.0; 3];
            for i in 0..3 {
                let (v, d, _) = self.sg.apply(&self.windows[P + i]);
                w[i] = if self.config.smooth_measurements {
                    v
                } else {
                    self.centre(P + i)
                };
                wd[i] = d;
            }
            return (att, Vec3::from_array(w), Vec3::from_array(wd));
        }
        // Body rates from Euler-angle rates (3-2-1 kinematics) and their
        // exact time derivative.
        let (sf, cf) = phi.sin_cos();
        let (st, ct) = theta.sin_cos();
        let p = dphi - dpsi * st;
        let q = dtheta * cf + dpsi * sf * ct;
        let r = -dtheta * sf + dpsi * cf * ct;
        let pd = ddphi - ddpsi * st - dpsi * dtheta * ct;
        let qd = ddtheta * cf - dtheta * dphi * sf + ddpsi * sf * ct + dpsi * dphi * cf * ct
            - dpsi * dtheta * sf * st;
        let rd = -ddtheta * sf - dtheta * dphi * cf + ddpsi * cf * ct
            - dpsi * dphi * sf * ct
            - dpsi * dtheta * cf * st;
        (att, Vec3::new(p, q, r), Vec3::new(pd, qd, rd))
    }

    /// One-sigma uncertainties of `mu_longitudinal` and `mu_braking` by
    /// first-order propagation of every error source through the same
    /// equations (docs/estimator.md, "Uncertainty"). Each source perturbs
    /// the tyre wrench `(dF, dM)` (body axes, about the CG); the equilibrium
    /// is linear, so its effect on the retarding force `X`, the total
    /// normal load `N` and the nose load `N_n` follows exactly:
    /// `dmu = (dX - mu dN) / N`,
    /// `dmu_b = (dX - rr dN_n - mu_b (dN - dN_n)) / N_main`.
    /// Independent sources add in quadrature; each is recorded in the
    /// frame's [`SigmaParts`] by how it behaves over a phase (bias-like,
    /// smoothed noise, differentiated noise):
    /// - accelerometer noise per axis (reduced by the window's smoothing
    ///   gain) and bias per axis (not reduced);
    /// - angular accelerations from twice-differentiated attitude noise
    ///   (the window's second-derivative gain times `attitude_rad`), or from
    ///   once-differentiated recorded rates (whose noise is taken as
    ///   `attitude_rad / dt`), through `I w_dot`: they move load between
    ///   nose and mains (`mu_braking`), not the total;
    /// - mass (`m f` scales with it);
    /// - drag and lift (with side force and the aerodynamic moment) factors,
    ///   independent; thrust factor;
    /// - attitude relative to the runway, which rotates the tyre force
    ///   between the runway plane and its normal: `d_pitch` (the
    ///   coefficients' derivatives by the pitch, about `1 + mu^2` for
    ///   `mu_longitudinal` and `1 + mu_b^2 + N_nose / N_main` for
    ///   `mu_braking`) times `dtheta`, the resolution (a bias within the
    ///   window) and the smoothed noise, `attitude_noise_rad g0` (that
    ///   noise `attitude_rad` when the file does not declare it).
    #[allow(clippy::too_many_arguments)]
    fn mu_sigmas(
        &self,
        mu: f64,
        mu_b: f64,
        n: (f64, f64, f64),
        mass_kg: f64,
        f_cg: Vec3<Body>,
        aero: &Wrench,
        thrust: &Wrench,
        rotation: (&crate::frames::Rotation<Body, crate::frames::Runway>, f64, f64),
        d_pitch: (f64, f64),
    ) -> (SigmaParts, SigmaParts) {
        let u = &self.aircraft.uncertainty;
        let (total_n, main_n, rr) = n;
        let (c_rb, c_h, s_h) = rotation;
        let effect = |df: Vec3<Body>, dm: Vec3<Body>| {
            let fr = *c_rb * df;
            let dx = -(fr.x() * c_h + fr.y() * s_h);
            let dn = -fr.z();
            let dn_nose = -self.equilibrium.solve(df, dm).nose_z_n;
            (
                (dx - mu * dn) / total_n,
                (dx - rr * dn_nose - mu_b * (dn - dn_nose)) / main_n,
            )
        };
        let (mut pl, mut pb) = (SigmaParts::default(), SigmaParts::default());
        // Independent sources within one class add in quadrature.
        let mut noise = (0.0, 0.0);
        let mut rate = (0.0, 0.0);
        let sq = |acc: &mut (f64, f64), (a, b): (f64, f64)| {
            acc.0 += a * a;
            acc.1 += b * b;
        };
        let mut slot = |k: usize, (a, b): (f64, f64)| {
            pl.correlated[k] = a;
            pb.correlated[k] = b;
        };
        let zero = Vec3::<Body>::zero();
        let smooth_gain = if self.config.smooth_measurements {
            self.sg.noise_gain()
        } else {
            1.0
        };
        let (g1, g2) = self.sg.derivative_noise_gains();
        let (k1, k2) = self.sg.derivative_mean_edge_frames();
        let (sigma_wdot, edge) = if self.window_all(HAS_RATES, 1.0) {
            (g1 * u.attitude_rad / self.config.sample_interval_s, k1)
        } else {
            (g2 * u.attitude_rad, k2)
        };
        // Always-smoothed attitude noise and smoothed (or not) measurement
        // noise share one correlation length: the window's when smoothing.
        let noise_frames = 1.0 / (smooth_gain * smooth_gain);
        (pl.noise_frames, pb.noise_frames) = (noise_frames, noise_frames);
        (pl.rate_edge_frames, pb.rate_edge_frames) = (edge, edge);
        let inertia = self.aircraft.inertia_kg_m2();
        for i in 0..3 {
            let mut e = [0.0; 3];
            e[i] = 1.0;
            let e = Vec3::<Body>::from_array(e);
            sq(
                &mut noise,
                effect(e * (mass_kg * u.specific_force_mps2 * smooth_gain), zero),
            );
            slot(i, effect(e * (mass_kg * u.specific_force_bias_mps2), zero));
            let col = inertia.column(i);
            sq(
                &mut rate,
                effect(zero, Vec3::new(col[0], col[1], col[2]) * sigma_wdot),
            );
        }
        slot(
            crate::sample::MASS_SLOT,
            effect(f_cg * (mass_kg * u.mass_fraction), zero),
        );
        // Drag along the air velocity; the rest of the force is lift and
        // side force.
        let alpha = self.value(ALPHA);
        let beta = self.value(BETA);
        let d_hat = crate::aero::wind_to_body(alpha, beta) * Vec3::<crate::frames::Wind>::new(-1.0, 0.0, 0.0);
        let drag = d_hat * aero.force_n.dot(&d_hat);
        let r_aero = self.aircraft.aero_reference_from_cg();
        let drag_moment = r_aero.cross(&drag);
        let df = u.drag_fraction();
        slot(4, effect(-(drag * df), -(drag_moment * df)));
        let lf = u.lift_fraction();
        slot(
            5,
            effect(
                -((aero.force_n - drag) * lf),
                -((aero.moment_n_m - drag_moment) * lf),
            ),
        );
        let tf = u.thrust_fraction;
        slot(6, effect(-(thrust.force_n * tf), -(thrust.moment_n_m * tf)));
        // The attitude error: its resolution (not reduced by the window, a
        // bias over a phase: the attitude changes by less than a
        // resolution step over seconds of ground roll) and its noise after
        // smoothing.
        let rot = |a: f64| (d_pitch.0 * a, d_pitch.1 * a);
        slot(crate::sample::ATTITUDE_SLOT, rot(u.attitude_rad));
        let x_rwy = *c_rb * Vec3::<Body>::new(1.0, 0.0, 0.0);
        let pitch_rwy = (-x_rwy.z()).clamp(-1.0, 1.0).asin();
        for p in [&mut pl, &mut pb] {
            p.attitude_pitch_rad = pitch_rwy;
            p.attitude_step_rad = 12f64.sqrt() * u.attitude_rad;
            p.attitude_dither_rad = u.attitude_dither_rad();
        }
        let att_noise = u.attitude_noise() * smooth_gain;
        sq(&mut noise, rot(att_noise));
        (pl.noise, pb.noise) = (noise.0.sqrt(), noise.1.sqrt());
        (pl.rate_noise, pb.rate_noise) = (rate.0.sqrt(), rate.1.sqrt());
        (pl, pb)
    }

    fn evaluate(&self) -> Estimate {
        let ac = &self.aircraft;
        let time_s = self.centre(TIME);
        let sample_ok = self.centre(SAMPLE_OK) == 1.0;
        let (attitude, omega, omega_dot) = self.rates();
        let mass_kg = self.value(MASS);

        // Specific force at the CG from the accelerometer's.
        let mut f_cg = self.value3(FX);
        if let Some(r) = ac.accelerometer_from_cg() {
            f_cg = f_cg - omega_dot.cross(&r) - omega.cross(&omega.cross(&r));
        }

        let mut status_bits = 0;
        let aero = if self.config.use_external_aero {
            if !self.window_all(HAS_EXT, 1.0) {
                status_bits |= status::NO_EXTERNAL_AERO;
            }
            Wrench {
                force_n: self.value3(EXT_F),
                moment_n_m: self.value3(EXT_M),
            }
        } else {
            aero_wrench(
                ac,
                &AeroState {
                    alpha_rad: self.value(ALPHA),
                    beta_rad: self.value(BETA),
                    true_airspeed_mps: self.value(TAS).max(0.0),
                    air_density_kg_m3: air_density_kg_m3(self.value(PALT), self.value(OAT)),
                    flap_rad: self.value(FLAP),
                    spoiler_fraction: self.value(SPOILER).clamp(0.0, 1.0),
                    body_rates_radps: omega,
                    height_above_ground_m: self.value(HEIGHT),
                    elevator_rad: self.value(ELEVATOR),
                    stabiliser_rad: self.value(STABILISER),
                },
            )
        };
        let mut thrust_n = [0.0; MAX_ENGINES];
        for (i, t) in thrust_n.iter_mut().enumerate() {
            *t = self.value(THRUST + i);
        }
        let thrust = thrust_wrench(ac, &thrust_n);

        // Residual tyre wrench about the CG, body axes.
        let inertia = ac.inertia_kg_m2();
        let w = omega.na();
        let h_dot = inertia * omega_dot.na() + w.cross(&(inertia * w));
        let tyre_force = f_cg * mass_kg - aero.force_n - thrust.force_n;
        let tyre_moment = Vec3::<Body>::from_na(h_dot) - aero.moment_n_m - thrust.moment_n_m;
        let g = self.equilibrium.solve(tyre_force, tyre_moment);

        // Per-gear body-axis forces: the lumped longitudinal friction and the
        // main lateral force are shared in proportion to normal load.
        let n_body = [-g.nose_z_n, -g.left_z_n, -g.right_z_n];
        let n_sum: f64 = n_body.iter().sum();
        let share = |i: usize| {
            if n_sum.abs() > 1.0 {
                n_body[i] / n_sum
            } else {
                1.0 / 3.0
            }
        };
        let main_sum = n_body[1] + n_body[2];
        let main_share = |i: usize| {
            if main_sum.abs() > 1.0 {
                n_body[i] / main_sum
            } else {
                0.5
            }
        };
        let body_forces = [
            Vec3::<Body>::new(g.longitudinal_x_n * share(0), g.nose_lateral_y_n, g.nose_z_n),
            Vec3::new(
                g.longitudinal_x_n * share(1),
                g.main_lateral_y_n * main_share(1),
                g.left_z_n,
            ),
            Vec3::new(
                g.longitudinal_x_n * share(2),
                g.main_lateral_y_n * main_share(2),
                g.right_z_n,
            ),
        ];

        // Runway axes, then along and across the heading in the runway plane.
        let c_rb = self.config.runway.body_to_runway(&attitude);
        let x_rwy = c_rb * Vec3::<Body>::new(1.0, 0.0, 0.0);
        let (s_h, c_h) = x_rwy.y().atan2(x_rwy.x()).sin_cos();
        let gear = gears_on_runway(&c_rb, (c_h, s_h), &body_forces);
        let total_n: f64 = gear.iter().map(|g| g.normal_load_n).sum();
        let long: f64 = gear.iter().map(|g| g.longitudinal_friction_n).sum();
        let lat: f64 = gear.iter().map(|g| g.lateral_friction_n).sum();
        let gs = self.value(GS);
        let nose = &ac.gear.nose.tyre;
        let rr = nose.rolling_resistance + nose.rolling_resistance_per_mps * gs;
        let nose_rr = rr * gear[0].normal_load_n;
        let main_n = gear[1].normal_load_n + gear[2].normal_load_n;

        // Validity.
        let weight = mass_kg * crate::G0_MPS2;
        if !sample_ok {
            status_bits |= status::INPUT_INVALID;
        } else if !self.window_all(SAMPLE_OK, 1.0) {
            status_bits |= status::HELD_IN_WINDOW;
        }
        if self.centre(ON_GROUND) == 0.0 {
            status_bits |= status::AIRBORNE;
        }
        // The load gates look at the quasi-static loads: the same
        // equilibrium without the rotational term `I w_dot + w x I w`. That
        // term carries the twice-differentiated attitude noise, which is also
        // in the loads that mu is formed with; gating on it would keep the
        // frames whose noise happened to load the nose and unload the mains,
        // and bias the mean of mu_braking (docs/estimator.md, "Validity gating").
        let qs = self
            .equilibrium
            .solve(tyre_force, -aero.moment_n_m - thrust.moment_n_m);
        let qs_loads = [-qs.nose_z_n, -qs.left_z_n, -qs.right_z_n];
        let qs_total: f64 = qs_loads.iter().sum();
        if total_n.is_nan() || qs_total.is_nan() || qs_total <= self.config.min_total_load_fraction * weight {
            status_bits |= status::LOW_TOTAL_LOAD;
        }
        let static_loads = ac.static_gear_loads_n(mass_kg);
        let unloaded = qs_loads.iter().zip(static_loads).any(|(n, n_static)| {
            let min = (self.config.min_gear_load_fraction * weight)
                .max(self.config.min_gear_static_fraction * n_static);
            n.is_nan() || *n <= min
        });
        if unloaded {
            status_bits |= status::GEAR_UNLOADED;
        }
        if gs.is_nan() || gs < self.config.min_ground_speed_mps {
            status_bits |= status::LOW_SPEED;
        }
        let finite = long.is_finite() && lat.is_finite() && total_n.is_finite();
        if !finite {
            status_bits |= status::INPUT_INVALID;
        }
        let valid = status_bits == 0;

        let mu = if valid { long / total_n } else { 0.0 };
        let mu_b = if valid { (long - nose_rr) / main_n } else { 0.0 };
        let (mu_parts, mu_braking_parts) = if valid {
            // The coefficients' derivatives by the pitch (a pitch error
            // moves every gear's normal load into its friction, the
            // nose's too, so mu_braking over the mains' load moves by
            // about (1 + mu_b^2 + N_nose / N_main) per radian, not
            // 1 + mu_b^2).
            let d = pitch_derivatives(&c_rb, x_rwy, (c_h, s_h), attitude.roll_rad, &body_forces, &gear);
            let d_pitch = (
                (d.longitudinal_friction_n - mu * d.total_normal_load_n) / total_n,
                (d.longitudinal_friction_n
                    - rr * d.nose_normal_load_n
                    - mu_b * (d.total_normal_load_n - d.nose_normal_load_n))
                    / main_n,
            );
            self.mu_sigmas(
                mu,
                mu_b,
                (total_n, main_n, rr),
                mass_kg,
                f_cg,
                &aero,
                &thrust,
                (&c_rb, c_h, s_h),
                d_pitch,
            )
        } else {
            (SigmaParts::default(), SigmaParts::default())
        };
        let (mu_sigma, mu_braking_sigma) = (mu_parts.total(), mu_braking_parts.total());

        let friction_limited = if valid {
            let flag = |ch: usize| self.centre(ch) == 1.0;
            let record = BrakeRecord {
                antiskid_active: match self.centre(ANTISKID) {
                    a if a > 0.5 => Some(true),
                    a if a >= 0.0 => Some(false),
                    _ => None,
                },
                main_wheel_speed_mps: flag(HAS_WHEEL).then(|| [self.centre(WHEEL), self.centre(WHEEL + 1)]),
                brake_pressure_pa: flag(HAS_BRAKE).then(|| [self.centre(BRAKE), self.centre(BRAKE + 1)]),
            };
            crate::friction_limited::friction_limited(&BrakingEvidence::from_record(
                &record,
                main_n,
                mu_b,
                gs,
                self.config.max_brake_pressure_pa,
                self.brake_force_capacity_n,
            ))
        } else {
            FrictionLimited::default()
        };

        let (tyre_force, tyre_moment) = if finite {
            (tyre_force, tyre_moment)
        } else {
            (Vec3::zero(), Vec3::zero())
        };
        Estimate {
            time_s,
            valid,
            status: status_bits,
            gear: if finite {
                gear
            } else {
                [GearEstimate::default(); 3]
            },
            total_normal_load_n: if finite { total_n } else { 0.0 },
            longitudinal_friction_n: if finite { long } else { 0.0 },
            lateral_friction_n: if finite { lat } else { 0.0 },
            mu_longitudinal: mu,
            mu_lateral: if valid { lat / total_n } else { 0.0 },
            mu_braking: mu_b,
            mu_longitudinal_sigma: mu_sigma,
            mu_braking_sigma,
            mu_longitudinal_parts: mu_parts,
            mu_braking_parts,
            friction_limited,
            tyre_force_body_n: tyre_force,
            tyre_moment_body_n_m: tyre_moment,
            body_rates_radps: if finite { omega } else { Vec3::zero() },
            body_angular_accel_radps2: if finite { omega_dot } else { Vec3::zero() },
        }
    }
}

/// Derivatives by the pitch (per rad) of the gears' resolved loads.
struct PitchDerivatives {
    total_normal_load_n: f64,
    nose_normal_load_n: f64,
    longitudinal_friction_n: f64,
}

/// How [`gears_on_runway`]'s loads move with the recorded pitch, the body
/// forces held. With the Euler attitude (yaw, pitch, roll) the body to
/// runway rotation's derivative by the pitch is `C_rb [a x]`, `a = (0,
/// cos roll, -sin roll)` the pitch axis in body axes, so each gear's
/// runway force moves by `C_rb (a x f_b)` and the heading in the runway
/// plane by the same rotation of the body x axis. Analytic, so the per-step
/// cost is three cross products (`estimator/tests/uncertainty.rs` checks it
/// against the pitch stepped in the frames).
fn pitch_derivatives(
    c_rb: &crate::frames::Rotation<Body, crate::frames::Runway>,
    x_rwy: Vec3<crate::frames::Runway>,
    (c_h, s_h): (f64, f64),
    roll_rad: f64,
    body_forces: &[Vec3<Body>; 3],
    gear: &[GearEstimate; 3],
) -> PitchDerivatives {
    let (s_r, c_r) = roll_rad.sin_cos();
    let axis = Vec3::<Body>::new(0.0, c_r, -s_r);
    let dx_rwy = *c_rb * axis.cross(&Vec3::<Body>::new(1.0, 0.0, 0.0));
    let h2 = x_rwy.x() * x_rwy.x() + x_rwy.y() * x_rwy.y();
    let dh = if h2 > 0.0 {
        (x_rwy.x() * dx_rwy.y() - x_rwy.y() * dx_rwy.x()) / h2
    } else {
        0.0
    };
    let mut d = PitchDerivatives {
        total_normal_load_n: 0.0,
        nose_normal_load_n: 0.0,
        longitudinal_friction_n: 0.0,
    };
    for (i, (fb, g)) in body_forces.iter().zip(gear).enumerate() {
        let fr = g.force_runway_n;
        let dfr = *c_rb * axis.cross(fb);
        let dn = -dfr.z();
        d.total_normal_load_n += dn;
        if i == 0 {
            d.nose_normal_load_n = dn;
        }
        d.longitudinal_friction_n += -(dfr.x() * c_h + dfr.y() * s_h) + dh * (fr.x() * s_h - fr.y() * c_h);
    }
    d
}

/// Each gear's body-axis force resolved on the runway: its normal load and
/// its friction along and across the heading in the runway plane (`c_h`,
/// `s_h`: the cosine and sine of the body x axis's heading there).
fn gears_on_runway(
    c_rb: &crate::frames::Rotation<Body, crate::frames::Runway>,
    (c_h, s_h): (f64, f64),
    body_forces: &[Vec3<Body>; 3],
) -> [GearEstimate; 3] {
    let mut gear = [GearEstimate::default(); 3];
    for (ge, fb) in gear.iter_mut().zip(body_forces.iter()) {
        let fr = *c_rb * *fb;
        ge.force_runway_n = fr;
        ge.normal_load_n = -fr.z();
        ge.longitudinal_friction_n = -(fr.x() * c_h + fr.y() * s_h);
        ge.lateral_friction_n = -fr.x() * s_h + fr.y() * c_h;
    }
    gear
}

/// Offline, zero-phase estimate of a whole recording: the same symmetric
/// window, centred on every sample, with the record's ends extended by
/// holding the first and last usable samples, so every input gets an
/// estimate (`out[j]` describes `samples[j]`) and none lags its input.
/// Inputs the filter could not centre on (unusable ones, or around a time
/// discontinuity) get an invalid placeholder with their time.
pub fn estimate_offline(
    aircraft: Aircraft,
    config: EstimatorConfig,
    samples: &[FdrSample],
) -> Result<Vec<Estimate>, ConfigError> {
    let mut est = Estimator::new(aircraft, config)?;
    let h = est.delay_samples();
    let dt = est.config.sample_interval_s;
    let mut out: Vec<Estimate> = samples
        .iter()
        .map(|s| Estimate {
            time_s: s.time_s,
            status: status::INPUT_INVALID,
            ..Estimate::default()
        })
        .collect();
    let usable = |s: &&FdrSample| est.sample_is_usable(s);
    let (Some(first), Some(last)) = (samples.iter().find(usable), samples.iter().rev().find(usable)) else {
        return Ok(out);
    };
    let (first, last) = (*first, *last);
    let (t_start, t_end) = (samples[0].time_s, samples[samples.len() - 1].time_s);
    let at = |template: FdrSample, time_s: f64| {
        let mut s = template;
        s.time_s = time_s;
        s
    };
    let lead = (1..=h).rev().map(|k| at(first, t_start - k as f64 * dt));
    let trail = (1..=h).map(|k| at(last, t_end + k as f64 * dt));
    // Estimates come out in time order; match each to its input by time.
    let mut cursor = 0;
    for s in lead.chain(samples.iter().copied()).chain(trail) {
        let e = est.step(&s);
        if e.status & status::WARMING_UP != 0 {
            continue;
        }
        while cursor < samples.len() && samples[cursor].time_s < e.time_s {
            cursor += 1;
        }
        if cursor < samples.len() && samples[cursor].time_s == e.time_s {
            out[cursor] = e;
            cursor += 1;
        }
    }
    Ok(out)
}
