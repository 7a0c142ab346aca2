//! The flight-data recorder: what the estimator is allowed to see.
//!
//! Each parameter is sampled from the truth at its own interval (14 CFR 121
//! Appendix M and a real regional-jet recorder, see below), optionally
//! corrupted by seeded white noise and a bias, quantised to its recorded
//! resolution in its recorded unit (g, deg, kt, ft, ...), and held until its
//! next sample. At every recorder frame the latest value of every parameter
//! is converted to SI and emitted as an [`estimator::FdrSample`]. The truth
//! is never passed through: the estimator only gets frames.
//!
//! Default ("Appendix M") parameter set:
//!
//! | parameter | interval (s) | resolution | noise sigma (with `--noise`) | source of the interval |
//! |---|---|---|---|---|
//! | normal acceleration | 0.125 | 0.004 g | 0.002 g | App. M #5 |
//! | longitudinal acceleration | 0.25 | 0.004 g | 0.002 g | App. M #11 |
//! | lateral acceleration | 0.25 | 0.004 g | 0.002 g | App. M #18 |
//! | pitch | 0.25 | 0.5 deg | 0.05 deg | App. M #6, 121.344(f) option |
//! | roll | 0.5 | 0.5 deg | 0.05 deg | App. M #7 option |
//! | heading | 1 | 0.5 deg | 0.1 deg | App. M #4 |
//! | angle of attack | 0.5 | 0.3 % of 60 deg = 0.18 deg | 0.1 deg | App. M #32 option |
//! | sideslip | 1 | 0.5 deg | 0.1 deg | App. M #70 |
//! | airspeed (TAS) | 1 | 1 kt | 0.5 kt | App. M #3 |
//! | ground speed | 1 | 0.2 % of 500 kt = 1 kt | 0.2 kt | App. M #34 |
//! | pressure altitude | 1 | 5 ft | 5 ft | App. M #2 |
//! | outside air temperature | 2 | 0.3 K | 0.3 K | App. M #10 |
//! | net thrust per engine | 1 | 0.3 % of max thrust | 1 % of max thrust | App. M #9 |
//! | ground spoiler | 0.5 | 0.5 % | 0.5 % | App. M #23 option |
//! | flap | 2 | 0.5 % of 0.7 rad | 0.1 deg | App. M #8 |
//! | brake pressure L/R | 1 | 0.1 MPa | 0.05 MPa | App. M #68 |
//! | air/ground | 0.25 | discrete | - | App. M #31 recommended |
//! | elevator (pitch control surface) | 0.5 | 0.2 % of 50 deg = 0.1 deg | 0.1 deg | App. M #13 |
//!
//! The noise figures stand in for the thesis's Table 8 (its values were
//! lost): about half an Appendix-M resolution step or a fraction of the
//! stated accuracy, i.e. random sensor noise, not calibration error (that is
//! what `bias` is for). A high-rate recorder (`--fdr-rate HZ`) samples every
//! parameter at HZ with the same resolutions; `exact` mode turns
//! quantisation off for noise-free algorithm checks.
//!
//! Accelerations are recorded as the three body-axis specific-force
//! components in g at the CG, the normal one as load factor (+1 g at rest),
//! as recorders do. Mass is not recorded; frames carry the known landing
//! mass. Air/ground is the main-gear weight-on-wheels discrete.
//!
//! The elevator is recorded as the pitch control surface position (App. M
//! #13: 0.5 s, resolution 0.2 % of the full range, about +-25 deg; no
//! figure in data/reference/), positive trailing edge down as the
//! estimator's `elevator_rad`. The truth has no movable stabiliser, so
//! `stabiliser_rad` stays 0, which is the truth's fixed incidence.

use crate::dynamics::TruthSample;
use estimator::{Aircraft, EulerAngles, FdrSample, Vec3, G0_MPS2, MAX_ENGINES};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

const KT: f64 = crate::wind::KT_TO_MPS;
const FT: f64 = crate::scenario::FT_TO_M;
/// Full brake pressure (3000 psi) recorded for a brake command of 1.
pub const FULL_BRAKE_PRESSURE_PA: f64 = 20.684e6;

/// Recording of one parameter.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParamSpec {
    /// Sample interval (s).
    pub interval_s: f64,
    /// Resolution in the recorded unit (0: not quantised).
    pub resolution: f64,
    /// White-noise standard deviation in the recorded unit.
    pub noise_sigma: f64,
    /// Bias in the recorded unit.
    #[serde(default)]
    pub bias: f64,
}

impl ParamSpec {
    const fn new(interval_s: f64, resolution: f64, noise_sigma: f64) -> Self {
        Self {
            interval_s,
            resolution,
            noise_sigma,
            bias: 0.0,
        }
    }
}

/// Recorded channels, in CSV column order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(usize)]
pub enum Channel {
    LongAccel,
    LatAccel,
    NormalAccel,
    Pitch,
    Roll,
    Heading,
    AngleOfAttack,
    Sideslip,
    Airspeed,
    GroundSpeed,
    PressureAltitude,
    OutsideAirTemperature,
    Spoiler,
    Flap,
    BrakePressureLeft,
    BrakePressureRight,
    AirGround,
    Elevator,
    Thrust0,
}

/// Number of channels (the thrust channels are the last MAX_ENGINES).
pub const N_CHANNELS: usize = Channel::Thrust0 as usize + MAX_ENGINES;

/// CSV column names with units, in channel order.
pub fn channel_names() -> Vec<String> {
    let mut v: Vec<String> = [
        "fdr_long_accel_g",
        "fdr_lat_accel_g",
        "fdr_normal_accel_g",
        "fdr_pitch_deg",
        "fdr_roll_deg",
        "fdr_heading_deg",
        "fdr_aoa_deg",
        "fdr_sideslip_deg",
        "fdr_airspeed_kt",
        "fdr_ground_speed_kt",
        "fdr_pressure_altitude_ft",
        "fdr_oat_k",
        "fdr_spoiler_fraction",
        "fdr_flap_deg",
        "fdr_brake_pressure_left_pa",
        "fdr_brake_pressure_right_pa",
        "fdr_air_ground",
        "fdr_elevator_deg",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    for i in 0..MAX_ENGINES {
        v.push(format!("fdr_thrust_{}_n", i + 1));
    }
    v
}

/// Recorder configuration.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FdrConfig {
    /// Frame rate: how often a complete frame is emitted to the estimator.
    pub frame_rate_hz: f64,
    /// Quantise to the resolutions (on by default; off = exact mode).
    pub quantise: bool,
    /// Add the configured white noise.
    pub noise: bool,
    /// Add the configured biases.
    pub bias: bool,
    pub seed: u64,
    /// Record radio height of the aerodynamic reference point (not in the
    /// thesis's FDR list; off by default, so the estimator falls back to the
    /// on-ground height the aircraft's gear geometry gives).
    pub record_aero_height: bool,
    pub long_accel: ParamSpec,
    pub lat_accel: ParamSpec,
    pub normal_accel: ParamSpec,
    pub pitch: ParamSpec,
    pub roll: ParamSpec,
    pub heading: ParamSpec,
    pub angle_of_attack: ParamSpec,
    pub sideslip: ParamSpec,
    pub airspeed: ParamSpec,
    pub ground_speed: ParamSpec,
    pub pressure_altitude: ParamSpec,
    pub outside_air_temperature: ParamSpec,
    pub spoiler: ParamSpec,
    pub flap: ParamSpec,
    pub brake_pressure: ParamSpec,
    pub air_ground: ParamSpec,
    /// Pitch control surface (elevator) position, deg.
    #[serde(default = "elevator_spec")]
    pub elevator: ParamSpec,
    /// Thrust resolution and noise as fractions of each engine's max thrust.
    pub thrust_fraction_of_max: ParamSpec,
}

impl Default for FdrConfig {
    fn default() -> Self {
        Self::appendix_m()
    }
}

fn elevator_spec() -> ParamSpec {
    ParamSpec::new(0.5, 0.002 * 50.0, 0.1)
}

/// Resolution improvement of [`FdrConfig::high_rate`]: three more bits.
pub const HIGH_RATE_RESOLUTION_GAIN: f64 = 8.0;

impl FdrConfig {
    /// The Appendix-M-based recorder of the module table, 8 Hz frames.
    pub fn appendix_m() -> Self {
        Self {
            frame_rate_hz: 8.0,
            quantise: true,
            noise: false,
            bias: false,
            seed: 0,
            record_aero_height: false,
            long_accel: ParamSpec::new(0.25, 0.004, 0.002),
            lat_accel: ParamSpec::new(0.25, 0.004, 0.002),
            normal_accel: ParamSpec::new(0.125, 0.004, 0.002),
            pitch: ParamSpec::new(0.25, 0.5, 0.05),
            roll: ParamSpec::new(0.5, 0.5, 0.05),
            heading: ParamSpec::new(1.0, 0.5, 0.1),
            angle_of_attack: ParamSpec::new(0.5, 0.003 * 60.0, 0.1),
            sideslip: ParamSpec::new(1.0, 0.5, 0.1),
            airspeed: ParamSpec::new(1.0, 1.0, 0.5),
            ground_speed: ParamSpec::new(1.0, 0.002 * 500.0, 0.2),
            pressure_altitude: ParamSpec::new(1.0, 5.0, 5.0),
            outside_air_temperature: ParamSpec::new(2.0, 0.3, 0.3),
            spoiler: ParamSpec::new(0.5, 0.005, 0.005),
            flap: ParamSpec::new(2.0, 0.005 * 0.7f64.to_degrees(), 0.1),
            brake_pressure: ParamSpec::new(1.0, 0.1e6, 0.05e6),
            air_ground: ParamSpec::new(0.25, 0.0, 0.0),
            elevator: elevator_spec(),
            thrust_fraction_of_max: ParamSpec::new(1.0, 0.003, 0.01),
        }
    }

    /// A high-rate recorder (a quick-access or flight-test recorder): every
    /// parameter sampled at `rate_hz`, frames at `rate_hz`, and words three
    /// bits longer than the Appendix M minimum resolutions (pitch 0.0625 deg
    /// instead of 0.5 deg; a 12-bit attitude word gives 0.088 deg).
    ///
    /// Why the finer words: without noise a quantised attitude is a constant
    /// bias, not noise, and the estimator needs the attitude to put the tyre
    /// forces into runway axes; a 0.25 deg pitch bias alone is 0.0044 in mu,
    /// 2 % of a snow-covered runway's. A recorder fast enough to be worth
    /// 50 Hz records finer words than the regulatory minimum.
    pub fn high_rate(rate_hz: f64) -> Self {
        let mut c = Self::appendix_m();
        c.frame_rate_hz = rate_hz;
        for p in c.params_mut() {
            p.interval_s = 1.0 / rate_hz;
            p.resolution /= HIGH_RATE_RESOLUTION_GAIN;
        }
        c
    }

    /// Every recorded parameter with its name and recorded unit, in the
    /// order of [`Self::params_mut`]: the one list of the recorder's
    /// parameters for tables and studies (a channel added here reaches them).
    pub fn parameters(&self) -> [(&'static str, &'static str, &ParamSpec); 18] {
        [
            ("longitudinal acceleration", "g", &self.long_accel),
            ("lateral acceleration", "g", &self.lat_accel),
            ("normal acceleration", "g", &self.normal_accel),
            ("pitch", "deg", &self.pitch),
            ("roll", "deg", &self.roll),
            ("heading", "deg", &self.heading),
            ("angle of attack", "deg", &self.angle_of_attack),
            ("sideslip", "deg", &self.sideslip),
            ("airspeed (TAS)", "kt", &self.airspeed),
            ("ground speed", "kt", &self.ground_speed),
            ("pressure altitude", "ft", &self.pressure_altitude),
            ("outside air temperature", "K", &self.outside_air_temperature),
            ("ground spoiler", "fraction", &self.spoiler),
            ("flap", "deg", &self.flap),
            ("brake pressure", "Pa", &self.brake_pressure),
            ("air/ground", "discrete", &self.air_ground),
            ("elevator", "deg", &self.elevator),
            (
                "net thrust per engine",
                "fraction of max thrust",
                &self.thrust_fraction_of_max,
            ),
        ]
    }

    /// Every recorded parameter's spec, mutable (same order as
    /// [`Self::parameters`]).
    pub fn params_mut(&mut self) -> [&mut ParamSpec; 18] {
        [
            &mut self.long_accel,
            &mut self.lat_accel,
            &mut self.normal_accel,
            &mut self.pitch,
            &mut self.roll,
            &mut self.heading,
            &mut self.angle_of_attack,
            &mut self.sideslip,
            &mut self.airspeed,
            &mut self.ground_speed,
            &mut self.pressure_altitude,
            &mut self.outside_air_temperature,
            &mut self.spoiler,
            &mut self.flap,
            &mut self.brake_pressure,
            &mut self.air_ground,
            &mut self.elevator,
            &mut self.thrust_fraction_of_max,
        ]
    }

    /// Spec per channel (thrust channels scaled to each engine's max thrust).
    pub fn channel_specs(&self, aircraft: &Aircraft) -> [ParamSpec; N_CHANNELS] {
        let mut s = [ParamSpec::new(1.0, 0.0, 0.0); N_CHANNELS];
        let base = [
            self.long_accel,
            self.lat_accel,
            self.normal_accel,
            self.pitch,
            self.roll,
            self.heading,
            self.angle_of_attack,
            self.sideslip,
            self.airspeed,
            self.ground_speed,
            self.pressure_altitude,
            self.outside_air_temperature,
            self.spoiler,
            self.flap,
            self.brake_pressure,
            self.brake_pressure,
            self.air_ground,
            self.elevator,
        ];
        s[..base.len()].copy_from_slice(&base);
        for i in 0..MAX_ENGINES {
            let max = aircraft.engines.get(i).map_or(0.0, |e| e.max_thrust_n);
            let t = self.thrust_fraction_of_max;
            s[Channel::Thrust0 as usize + i] = ParamSpec {
                interval_s: t.interval_s,
                resolution: t.resolution * max,
                noise_sigma: t.noise_sigma * max,
                bias: t.bias * max,
            };
        }
        s
    }

    pub fn validate(&self) -> Result<(), String> {
        if !(self.frame_rate_hz.is_finite() && self.frame_rate_hz > 0.0 && self.frame_rate_hz <= 1000.0) {
            return Err(format!(
                "fdr frame_rate_hz = {}: must be in (0, 1000] Hz",
                self.frame_rate_hz
            ));
        }
        let mut c = self.clone();
        for p in c.params_mut() {
            if !(p.interval_s.is_finite() && p.interval_s > 0.0) {
                return Err(format!(
                    "fdr parameter interval_s = {}: must be positive",
                    p.interval_s
                ));
            }
            let ok = p.resolution.is_finite()
                && p.resolution >= 0.0
                && p.noise_sigma.is_finite()
                && p.noise_sigma >= 0.0
                && p.bias.is_finite();
            if !ok {
                return Err("fdr parameter resolution/noise_sigma must be >= 0 and bias finite".into());
            }
        }
        Ok(())
    }
}

/// One recorder frame: the SI sample for the estimator and the raw values
/// in recorded units (for the CSV).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FdrFrame {
    pub sample: FdrSample,
    pub raw: [f64; N_CHANNELS],
}

/// Streaming recorder: feed it every truth sample in time order.
#[derive(Clone, Debug)]
pub struct FdrRecorder {
    config: FdrConfig,
    specs: [ParamSpec; N_CHANNELS],
    next_sample_s: [f64; N_CHANNELS],
    held: [f64; N_CHANNELS],
    has_value: bool,
    next_frame: u64,
    rng: ChaCha8Rng,
    mass_kg: f64,
    n_engines: usize,
    held_height_m: f64,
    /// The previous truth sample (the sampling instants between it and the
    /// current one are interpolated), held apart from its flag so that not
    /// keeping a sample costs no copy of it (an `Option` of it, its flag in
    /// a niche, was copied whole either way).
    prev: TruthSample,
    /// Whether `prev` holds the previous truth sample.
    has_prev: bool,
    /// The earliest of `next_sample_s` (no parameter is due before it).
    next_instant_s: f64,
}

/// Tolerance of the sampling instants against the truth's time stamps.
const SAMPLE_TIME_EPS_S: f64 = 1e-9;

fn wrap_360(deg: f64) -> f64 {
    let d = deg.rem_euclid(360.0);
    if d >= 360.0 {
        0.0
    } else {
        d
    }
}

impl FdrRecorder {
    pub fn new(config: FdrConfig, aircraft: &Aircraft) -> Result<Self, String> {
        config.validate()?;
        let specs = config.channel_specs(aircraft);
        Ok(Self {
            rng: ChaCha8Rng::seed_from_u64(config.seed),
            config,
            specs,
            next_sample_s: [0.0; N_CHANNELS],
            held: [0.0; N_CHANNELS],
            has_value: false,
            next_frame: 0,
            mass_kg: aircraft.mass.mass_kg,
            n_engines: aircraft.engines.len(),
            held_height_m: 0.0,
            prev: TruthSample::default(),
            has_prev: false,
            next_instant_s: 0.0,
        })
    }

    pub fn config(&self) -> &FdrConfig {
        &self.config
    }
    pub fn frame_interval_s(&self) -> f64 {
        1.0 / self.config.frame_rate_hz
    }

    fn gaussian(&mut self) -> f64 {
        // Box-Muller; one draw per call keeps the stream simple and deterministic.
        let u1: f64 = 1.0 - self.rng.random::<f64>();
        let u2: f64 = self.rng.random::<f64>();
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }

    /// The truth value of a channel in recorded units.
    pub fn measure(ch: usize, t: &TruthSample) -> f64 {
        let f = t.specific_force_body_mps2;
        match ch {
            c if c == Channel::LongAccel as usize => f.x() / G0_MPS2,
            c if c == Channel::LatAccel as usize => f.y() / G0_MPS2,
            c if c == Channel::NormalAccel as usize => -f.z() / G0_MPS2,
            c if c == Channel::Pitch as usize => t.attitude_ned.pitch_rad.to_degrees(),
            c if c == Channel::Roll as usize => t.attitude_ned.roll_rad.to_degrees(),
            c if c == Channel::Heading as usize => wrap_360(t.attitude_ned.yaw_rad.to_degrees()),
            c if c == Channel::AngleOfAttack as usize => t.alpha_rad.to_degrees(),
            c if c == Channel::Sideslip as usize => t.beta_rad.to_degrees(),
            c if c == Channel::Airspeed as usize => t.true_airspeed_mps / KT,
            c if c == Channel::GroundSpeed as usize => t.ground_speed_mps / KT,
            c if c == Channel::PressureAltitude as usize => t.pressure_altitude_m / FT,
            c if c == Channel::OutsideAirTemperature as usize => t.outside_air_temperature_k,
            c if c == Channel::Spoiler as usize => t.spoiler_fraction,
            c if c == Channel::Flap as usize => t.flap_rad.to_degrees(),
            c if c == Channel::BrakePressureLeft as usize => t.gear[1].brake_command * FULL_BRAKE_PRESSURE_PA,
            c if c == Channel::BrakePressureRight as usize => {
                t.gear[2].brake_command * FULL_BRAKE_PRESSURE_PA
            }
            c if c == Channel::AirGround as usize => {
                if t.weight_on_wheels {
                    1.0
                } else {
                    0.0
                }
            }
            c if c == Channel::Elevator as usize => t.elevator_rad.to_degrees(),
            c => t.net_thrust_n[c - Channel::Thrust0 as usize],
        }
    }

    /// Feed one truth sample; returns a frame when one falls due.
    ///
    /// A parameter whose sampling instant falls between the previous truth
    /// sample and this one (a simulator step that is not a divisor of the
    /// recorder's intervals) is sampled at its instant, linearly
    /// interpolated between the two truth samples (a discrete: the nearer
    /// one); a frame carries only values sampled at or before its time.
    /// Where the instants fall on truth samples (within 1 ns) the sample is
    /// used as it is.
    pub fn push(&mut self, t: &TruthSample) -> Option<FdrFrame> {
        self.push_before(t, f64::INFINITY)
    }

    /// [`Self::push`] from a caller that knows the time of the truth sample
    /// it will push next (a simulator's next step, `next_time_s` exactly
    /// as that sample will carry it; `f64::INFINITY` when unknown): the
    /// recorder keeps a copy of `t` for the interpolation only when a
    /// parameter's instant or the next frame falls before `next_time_s`,
    /// the only case in which the next push reads it (the frames are the
    /// same as [`Self::push`]'s, bit for bit, when the next sample does
    /// come at `next_time_s`; a later one has the instants between it and
    /// `t` sampled from it rather than interpolated).
    pub fn push_before(&mut self, t: &TruthSample, next_time_s: f64) -> Option<FdrFrame> {
        let frame_time = self.next_frame as f64 * self.frame_interval_s();
        let frame_due = t.time_s + SAMPLE_TIME_EPS_S >= frame_time;
        // Parameters due at or before the frame go into it, later ones after.
        self.sample_due(t, if frame_due { frame_time } else { t.time_s });
        if frame_due || !self.has_value {
            self.held_height_m = match self.previous() {
                Some(p) if frame_due && frame_time < t.time_s - SAMPLE_TIME_EPS_S => {
                    let f = (frame_time - p.time_s) / (t.time_s - p.time_s);
                    p.aero_height_m + f * (t.aero_height_m - p.aero_height_m)
                }
                _ => t.aero_height_m,
            };
        }
        self.has_value = true;
        if !frame_due {
            self.keep_previous(t, next_time_s);
            return None;
        }
        self.next_frame += 1;
        let f = self.frame(frame_time);
        self.sample_due(t, t.time_s);
        self.keep_previous(t, next_time_s);
        Some(f)
    }

    /// Keep `t` for the next push's interpolation if a parameter's instant
    /// or the next frame falls before `next_time_s` (`next_instant_s` is the
    /// earliest parameter instant), the only case in which that push reads it.
    fn keep_previous(&mut self, t: &TruthSample, next_time_s: f64) {
        let next_frame_s = self.next_frame as f64 * self.frame_interval_s();
        self.has_prev = self.next_instant_s.min(next_frame_s) < next_time_s;
        if self.has_prev {
            self.prev = *t;
        }
    }

    /// The previous truth sample, if kept.
    fn previous(&self) -> Option<&TruthSample> {
        self.has_prev.then_some(&self.prev)
    }

    /// Sample every parameter whose next instant is at or before `limit_s`
    /// (at most this truth sample's time).
    fn sample_due(&mut self, t: &TruthSample, limit_s: f64) {
        if limit_s + SAMPLE_TIME_EPS_S < self.next_instant_s {
            return;
        }
        for ch in 0..N_CHANNELS {
            let instant = self.next_sample_s[ch];
            if limit_s + SAMPLE_TIME_EPS_S < instant {
                continue;
            }
            let spec = self.specs[ch];
            let discrete = ch == Channel::AirGround as usize;
            let mut v = match self.previous() {
                Some(p) if instant < t.time_s - SAMPLE_TIME_EPS_S && p.time_s < instant => {
                    let f = (instant - p.time_s) / (t.time_s - p.time_s);
                    let (v0, v1) = (Self::measure(ch, p), Self::measure(ch, t));
                    if discrete {
                        if f < 0.5 {
                            v0
                        } else {
                            v1
                        }
                    } else if ch == Channel::Heading as usize {
                        // The shorter way round.
                        let d = (v1 - v0 + 180.0).rem_euclid(360.0) - 180.0;
                        wrap_360(v0 + f * d)
                    } else {
                        v0 + f * (v1 - v0)
                    }
                }
                _ => Self::measure(ch, t),
            };
            let unused_engine =
                ch >= Channel::Thrust0 as usize && ch - Channel::Thrust0 as usize >= self.n_engines;
            if !discrete && !unused_engine {
                if self.config.bias {
                    v += spec.bias;
                }
                if self.config.noise && spec.noise_sigma > 0.0 {
                    v += spec.noise_sigma * self.gaussian();
                }
                if self.config.quantise && spec.resolution > 0.0 {
                    v = (v / spec.resolution).round() * spec.resolution;
                }
                if ch == Channel::Heading as usize {
                    v = wrap_360(v);
                }
                if ch == Channel::Spoiler as usize {
                    v = v.clamp(0.0, 1.0);
                }
                if ch == Channel::BrakePressureLeft as usize || ch == Channel::BrakePressureRight as usize {
                    v = v.max(0.0);
                }
            }
            self.held[ch] = v;
            // Next sample on the parameter's own grid.
            let k = ((t.time_s + SAMPLE_TIME_EPS_S) / spec.interval_s).floor() + 1.0;
            self.next_sample_s[ch] = k * spec.interval_s;
        }
        self.next_instant_s = self.next_sample_s.iter().copied().fold(f64::INFINITY, f64::min);
    }

    fn frame(&self, time_s: f64) -> FdrFrame {
        let h = &self.held;
        let g = |c: Channel| h[c as usize];
        let mut thrust = [0.0; MAX_ENGINES];
        thrust.copy_from_slice(&h[Channel::Thrust0 as usize..Channel::Thrust0 as usize + MAX_ENGINES]);
        let sample = FdrSample {
            time_s,
            specific_force_body_mps2: Vec3::new(
                g(Channel::LongAccel) * G0_MPS2,
                g(Channel::LatAccel) * G0_MPS2,
                -g(Channel::NormalAccel) * G0_MPS2,
            ),
            attitude: EulerAngles::new(
                g(Channel::Roll).to_radians(),
                g(Channel::Pitch).to_radians(),
                g(Channel::Heading).to_radians(),
            ),
            body_rates_radps: None,
            alpha_rad: g(Channel::AngleOfAttack).to_radians(),
            beta_rad: g(Channel::Sideslip).to_radians(),
            true_airspeed_mps: g(Channel::Airspeed).max(0.0) * KT,
            ground_speed_mps: g(Channel::GroundSpeed).max(0.0) * KT,
            pressure_altitude_m: g(Channel::PressureAltitude) * FT,
            outside_air_temperature_k: g(Channel::OutsideAirTemperature),
            net_thrust_n: thrust,
            mass_kg: self.mass_kg,
            flap_rad: g(Channel::Flap).to_radians(),
            spoiler_fraction: g(Channel::Spoiler),
            elevator_rad: g(Channel::Elevator).to_radians(),
            // The truth's stabiliser is fixed (its incidence is in the
            // aerodynamic tables): nothing to record.
            stabiliser_rad: 0.0,
            brake_pressure_pa: Some([g(Channel::BrakePressureLeft), g(Channel::BrakePressureRight)]),
            // Appendix M records neither wheel speeds nor the antiskid
            // discrete: the friction-limited decision rests on brake pressure.
            antiskid_active: None,
            main_wheel_speed_mps: None,
            on_ground: Some(g(Channel::AirGround) > 0.5),
            height_above_runway_m: if self.config.record_aero_height {
                Some(self.held_height_m)
            } else {
                None
            },
            external_aero: None,
        };
        FdrFrame { sample, raw: *h }
    }
}
