//! Rigid-body six-degree-of-freedom ground-roll dynamics: the truth.
//!
//! State (runway axes are inertial: flat, non-rotating earth, the runway
//! plane tilted by its gradient, so gravity has a component along the
//! runway):
//! - CG position and velocity in [`Runway`] axes;
//! - attitude as the unit quaternion `q_runway_body`;
//! - body rates (rad/s, body axes);
//! - per wheel (nose, left, right) the angular speed and the *transient*
//!   longitudinal slip that the tyre force follows (relaxation-length model).
//!
//! Forces: the truth aircraft's own aerodynamic tables ([`crate::truth`]:
//! ground effect from the actual height of the aerodynamic reference above
//! the runway, rate-limited spoilers, flap, Mach, wind) in its own
//! atmosphere, its engines (spool lag, thrust lapse, reversers), and per gear an oleo
//! strut (massless spring-damper along body z, compression from the contact
//! geometry, normal load never negative) with the tyre engineer's Balkwill
//! friction model at the contact point.
//!
//! Why a relaxation length: with the slip ratio taken instantaneously from
//! wheel speed, the wheel spin equation's eigenvalue is `mu' N R^2 / (I V)`,
//! which grows without bound as the aircraft slows (about 10^4 1/s at a few
//! m/s on the nose wheel) and would need microsecond steps. A real tyre
//! builds its force over a rolling distance of the order of its radius
//! (Pacejka's relaxation length `sigma`): `sigma ds/dt = (V - omega R) - |V| s`,
//! whose steady state is the kinematic slip. The coupled wheel-tyre mode is
//! then an oscillator of bounded frequency (a few hundred rad/s) that RK4
//! integrates at 1 kHz with a converged result (see docs/simulator.md).
//!
//! Integration (docs/simulator.md, "Integration scheme"): by default
//! multirate, the rigid body by a fixed-step explicit Runge-Kutta method
//! (`landing.rigid_body_integrator`, default Ralston's RK2) at the step
//! rate with the main wheels' spin, transient slip and the antiskid
//! sub-cycled `wheel_substeps` times per step and the unbraked nose wheel
//! once, by a linearly implicit update ([`Simulator::step`]); with one
//! sub-step, classical RK4 of the whole
//! state. Controls (brake torque, steering, spoilers, thrust) are held over
//! each (sub-)step: the antiskid and the steering law are sampled
//! controllers.

use crate::air_data::{air_data, AirDataContext};
use crate::antiskid::{Antiskid, AntiskidInputs};
use crate::autopilot::{ApInputs, Autopilot};
pub use crate::gear::GearTruth;
use crate::gear::{
    kinematic_slip, speed_mps, tan_slip_angle, tyre_curve_speed_mps, BodyState, GearLeg, LegInputs,
    LegKinematics, AIRBORNE_SLIP_RELAXATION_S,
};
use crate::rigid_body::{quaternion_rate, MassModel};
use crate::scenario::{LandingConfig, RigidBodyIntegrator, Scenario};
use crate::truth::aero::Surfaces;
use crate::truth::aero::{aero_forces_with, AeroForces, SurfaceTerms};
use crate::truth::{AeroInputs, Atmosphere, EngineState, RateLimited, TruthAircraft};
use crate::tyre::{self, Surface};
use crate::wind::WindField;
use estimator::frames::Rotation;
use estimator::{Body, EulerAngles, Ned, Runway, Vec3, G0_MPS2, MAX_ENGINES};
use nalgebra::{Matrix3, Quaternion, UnitQuaternion};
use serde::Serialize;

/// Number of gear legs (nose, left main, right main).
pub const N_GEAR: usize = 3;
/// Gear names in index order.
pub const GEAR_NAMES: [&str; N_GEAR] = ["nose", "left", "right"];

// State vector layout.
const POS: usize = 0;
const VEL: usize = 3;
const QUAT: usize = 6;
const RATES: usize = 10;
const WHEEL: usize = 13;
const SLIP: usize = 16;
const NX: usize = 19;

type StateVec = [f64; NX];

/// How the tyre forces enter a derivative evaluation.
#[derive(Clone, Copy, Debug)]
enum TyreForces<'a> {
    /// The tyre model at the state's wheel speeds and transient slips
    /// (single-rate RK4, and the truth at every step).
    Instantaneous,
    /// Longitudinal and lateral coefficients per leg held over the step
    /// (the multirate scheme's rigid-body stages: the sub-cycled wheels'
    /// mean coefficients), and the air state held over the step; the wheel
    /// states are not differentiated. The legs' kinematics at the
    /// evaluated state when the caller has them already (the first stage,
    /// at the step's start).
    Held(
        &'a [(f64, f64); N_GEAR],
        crate::truth::AirState,
        Option<&'a [LegKinematics; N_GEAR]>,
        Option<&'a AeroForces>,
    ),
}

/// What the truth evaluation at the current state computed that the next
/// step's first rigid-body stage, at the same state, can reuse bit for bit:
/// the legs' contact kinematics (under the steering it used) and the
/// aerodynamic force and moment (under its spoiler and surface positions).
#[derive(Clone, Copy, Debug, Default)]
struct StepStart {
    kinematics: [LegKinematics; N_GEAR],
    steering_rad: f64,
    aero: AeroForces,
    spoiler_fraction: f64,
    surfaces: Surfaces,
    /// The atmosphere at the CG.
    air: crate::truth::AirState,
}

impl StepStart {
    /// The aerodynamics at the step's start if the controls they depend on
    /// have not moved since the truth evaluation.
    fn aero_under(&self, u: &Controls) -> Option<&AeroForces> {
        let same = |a: f64, b: f64| a.to_bits() == b.to_bits();
        let (s, v) = (&self.surfaces, &u.surfaces);
        (same(self.spoiler_fraction, u.spoiler_fraction)
            && same(s.elevator_rad, v.elevator_rad)
            && same(s.aileron_rad, v.aileron_rad)
            && same(s.rudder_rad, v.rudder_rad))
        .then_some(&self.aero)
    }
}

/// Linearly implicit (Rosenbrock-type, trapezoidal weight) wheel update:
/// `(I - gamma h J) dx = h f(x)`, second order for `gamma = 1/2` and
/// A-stable, so the wheel-tyre mode (a few hundred rad/s, faster on the
/// nose wheel at low speed) never limits the sub-step.
const WHEEL_IMPLICIT_GAMMA: f64 = 0.5;
/// Largest transient-slip change of one linearised wheel update; a larger
/// one splits the sub-step (at most [`WHEEL_MAX_SPLIT`] parts).
const WHEEL_MAX_SLIP_CHANGE: f64 = 0.02;
const WHEEL_MAX_SPLIT: usize = 64;
/// Below this determinant of `I - gamma h J` (a wheel far beyond the
/// friction peak at a long sub-step) the update falls back to explicit Euler.
const WHEEL_IMPLICIT_MIN_DET: f64 = 0.1;

/// Gear indices.
const NOSE: usize = 0;
const LEFT: usize = 1;
const RIGHT: usize = 2;
/// Below this total normal load the aircraft-level coefficients are undefined (reported 0).
const MU_MIN_TOTAL_LOAD_N: f64 = 1.0;
/// Weight-on-wheels threshold: strut compression.
const WOW_COMPRESSION_M: f64 = 0.01;
/// Steering law: look-ahead distance, lateral-rate lead, heading and yaw-rate gains.
const STEER_LOOKAHEAD_M: f64 = 30.0;
const STEER_LEAD_S: f64 = 2.0;
const STEER_HEADING_GAIN: f64 = 3.0;
const STEER_RATE_GAIN_S: f64 = 1.0;
/// Steering authority: full below this ground speed, falling as 1/V above
/// it, never below the minimum fraction.
const STEER_FULL_AUTHORITY_SPEED_MPS: f64 = 8.0;
const STEER_MIN_AUTHORITY: f64 = 0.1;
/// Floor on the speed in the steering authority's 1/V (no division by zero at rest).
const STEER_MIN_SPEED_MPS: f64 = 1e-3;
/// The antiskid of an unbraked main leg gets a vanishing torque rather than none
/// (its constructor rejects zero).
const UNBRAKED_LEG_TORQUE_N_M: f64 = 1e-9;
/// Reverser interlock: the throttle may leave reverse idle once the doors
/// have travelled this far.
const REVERSER_INTERLOCK_POSITION: f64 = 0.9;

/// The whole truth at one instant (one row per integration step).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct TruthSample {
    pub time_s: f64,
    pub position_runway_m: Vec3<Runway>,
    pub velocity_runway_mps: Vec3<Runway>,
    /// `q_runway_body` as (w, x, y, z).
    pub attitude_runway_quat: [f64; 4],
    /// Euler angles relative to the runway and to NED (yaw = true heading).
    pub attitude_runway: EulerAngles,
    pub attitude_ned: EulerAngles,
    pub body_rates_radps: Vec3<Body>,
    /// CG speed in the runway plane.
    pub ground_speed_mps: f64,
    pub true_airspeed_mps: f64,
    pub alpha_rad: f64,
    pub beta_rad: f64,
    pub wind_runway_mps: Vec3<Runway>,
    pub cg_height_m: f64,
    /// Height of the aerodynamic reference point above the runway.
    pub aero_height_m: f64,
    pub pressure_altitude_m: f64,
    pub outside_air_temperature_k: f64,
    /// The truth atmosphere's density at the CG and the flight Mach number.
    pub air_density_kg_m3: f64,
    pub mach: f64,
    pub gear: [GearTruth; N_GEAR],
    pub total_normal_load_n: f64,
    /// Aircraft-level coefficients exactly as the estimator defines them.
    pub mu_true: f64,
    pub mu_lateral_true: f64,
    /// True accelerometer: (aero + thrust + tyre forces) / m at the CG, body axes.
    pub specific_force_body_mps2: Vec3<Body>,
    pub aero_force_body_n: Vec3<Body>,
    /// Aerodynamic moment about the CG, body axes.
    pub aero_moment_body_n_m: Vec3<Body>,
    pub thrust_force_body_n: Vec3<Body>,
    pub tyre_force_body_n: Vec3<Body>,
    pub tyre_moment_body_n_m: Vec3<Body>,
    pub net_thrust_n: [f64; MAX_ENGINES],
    pub flap_rad: f64,
    /// Spoiler position (fraction of full travel) and reverser door positions.
    pub spoiler_fraction: f64,
    pub reverser_position: [f64; MAX_ENGINES],
    /// Control surfaces (rad) and throttle (0 idle .. 1 max) the autopilot commands.
    pub elevator_rad: f64,
    pub aileron_rad: f64,
    pub rudder_rad: f64,
    pub throttle: f64,
    pub steering_rad: f64,
    /// Pilot brake command (0..1).
    pub brake_command_pilot: f64,
    /// Full braking with the antiskid in control (the thesis's braking phase).
    pub full_braking: bool,
    pub weight_on_wheels: bool,
    pub mass_kg: f64,
}

impl TruthSample {
    /// The truth's aerodynamic state as the estimator's model takes it
    /// (every input the estimator's build-up has, the elevator included;
    /// the truth has no stabiliser): what the estimator's aircraft file
    /// predicts at the simulator's own state, for comparing the two models.
    pub fn estimator_aero_state(&self) -> estimator::aero::AeroState {
        estimator::aero::AeroState {
            alpha_rad: self.alpha_rad,
            beta_rad: self.beta_rad,
            true_airspeed_mps: self.true_airspeed_mps,
            air_density_kg_m3: self.air_density_kg_m3,
            flap_rad: self.flap_rad,
            spoiler_fraction: self.spoiler_fraction,
            body_rates_radps: self.body_rates_radps,
            height_above_ground_m: self.aero_height_m,
            elevator_rad: self.elevator_rad,
            stabiliser_rad: 0.0,
        }
    }
}

/// Controls held over one integration step.
#[derive(Clone, Copy, Debug, Default)]
struct Controls {
    brake_torque_n_m: [f64; N_GEAR],
    steering_rad: f64,
    spoiler_fraction: f64,
    net_thrust_n: [f64; MAX_ENGINES],
    /// Control surfaces (approach autopilot; neutral otherwise).
    surfaces: Surfaces,
    /// Engine thrust summed about the CG, body axes.
    thrust_force_body_n: Vec3<Body>,
    thrust_moment_body_n_m: Vec3<Body>,
    /// The aerodynamic table terms at the landing's flap setting and the
    /// held spoiler position (always `SurfaceTerms::at(flap, spoiler_fraction)`).
    aero_surface_terms: SurfaceTerms,
}

/// Reference density of the thrust lapse (the engines' sea-level rating).
const THRUST_RATING_DENSITY_KG_M3: f64 = crate::truth::atmosphere::SEA_LEVEL_DENSITY_KG_M3;

/// The landing simulator.
#[derive(Clone, Debug)]
pub struct Simulator {
    aircraft: TruthAircraft,
    scenario: Scenario,
    wind: WindField,
    gear: [GearLeg; N_GEAR],
    mass: MassModel,
    antiskid: [Antiskid; 2],
    aero_reference: Vec3<Body>,
    gravity_runway: Vec3<Runway>,
    c_ned_runway: Rotation<Runway, Ned>,
    /// The runway heading (in [-pi, pi)) when the runway is level: the NED
    /// attitude is then the runway attitude turned by it.
    level_runway_heading_rad: Option<f64>,
    atmosphere: Atmosphere,
    dt: f64,
    step_index: u64,
    x: StateVec,
    controls: Controls,
    pilot_brake: f64,
    antiskid_active: [bool; 2],
    brake_command: [f64; N_GEAR],
    touchdown_time_s: Option<f64>,
    spoilers: RateLimited,
    engines: [EngineState; MAX_ENGINES],
    autopilot: Option<Autopilot>,
    /// Boxed, with a spare of each (below), so that the truth evaluation
    /// fills a sample in place and the step swaps pointers instead of
    /// copying whole samples.
    truth: Box<TruthSample>,
    /// The state derivative at the current state (from the truth evaluation):
    /// the multirate scheme's predictor.
    dx_truth: StateVec,
    /// The truth evaluation's kinematics and aerodynamics at the current state.
    step_start: Box<StepStart>,
    /// The previous truth sample's and step start's buffers, which the next
    /// truth evaluation overwrites field by field (every field is written).
    spare: Option<(Box<TruthSample>, Box<StepStart>)>,
    /// Per engine: thrust direction and position from the CG (body axes)
    /// and the spool lag's factor over one step.
    engine_constants: Vec<(Vec3<Body>, Vec3<Body>, f64)>,
    /// Per engine: the first engine of the same thrust range (type), whose
    /// Mach lapse lookup it shares within a step.
    thrust_type: Vec<usize>,
    /// Per engine: the first engine of the same density exponent, whose
    /// density lapse it shares; and those first engines.
    lapse_type: Vec<usize>,
    lapse_leaders: Vec<usize>,
    /// Wheel and antiskid sub-steps per rigid-body step (1: single-rate RK4).
    wheel_substeps: usize,
    /// Each leg's tyre model with its inputs validated (multirate wheels).
    curves: [tyre::CombinedCurve; N_GEAR],
    /// Time and CG position of the touchdown, interpolated between the
    /// last airborne and the first weight-on-wheels sample.
    touchdown_crossing: Option<(f64, Vec3<Runway>)>,
}

fn to_arr(m: &Matrix3<f64>) -> [[f64; 3]; 3] {
    [
        [m[(0, 0)], m[(0, 1)], m[(0, 2)]],
        [m[(1, 0)], m[(1, 1)], m[(1, 2)]],
        [m[(2, 0)], m[(2, 1)], m[(2, 2)]],
    ]
}

fn v3<F: estimator::frames::Frame>(x: &StateVec, i: usize) -> Vec3<F> {
    Vec3::new(x[i], x[i + 1], x[i + 2])
}
fn put3<F: estimator::frames::Frame>(x: &mut StateVec, i: usize, v: Vec3<F>) {
    x[i..i + 3].copy_from_slice(&v.to_array());
}
fn quat_components(x: &StateVec) -> [f64; 4] {
    [x[QUAT], x[QUAT + 1], x[QUAT + 2], x[QUAT + 3]]
}
/// NED Euler angles from the runway-relative ones on a level runway
/// (`heading_rad` the runway's, in [-pi, pi)): the runway-to-NED rotation is
/// then a pure heading about the vertical, so roll and pitch are the same
/// angles and the yaw is the runway yaw plus the runway heading, wrapped to
/// [-pi, pi] as `atan2` gives it (the full conversion's angles to rounding,
/// without its matrix product, `asin`, `cos` and two `atan2`; checked
/// against it in `tests::level_runway_euler_angles_are_the_full_conversion`).
fn level_runway_ned_euler((roll, pitch, yaw_runway): (f64, f64, f64), heading_rad: f64) -> (f64, f64, f64) {
    let mut yaw = yaw_runway + heading_rad;
    if yaw > std::f64::consts::PI {
        yaw -= std::f64::consts::TAU;
    } else if yaw < -std::f64::consts::PI {
        yaw += std::f64::consts::TAU;
    }
    (roll, pitch, yaw)
}

/// A runway heading in [-pi, pi).
fn wrap_heading_rad(h: f64) -> f64 {
    (h + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI
}

fn quat(x: &StateVec) -> UnitQuaternion<f64> {
    UnitQuaternion::new_normalize(Quaternion::new(x[QUAT], x[QUAT + 1], x[QUAT + 2], x[QUAT + 3]))
}

impl Simulator {
    /// Set up the landing at t = 0. Fails if the tyre data are outside the
    /// friction model's domain.
    pub fn new(aircraft: TruthAircraft, scenario: Scenario, seed: u64) -> Result<Self, String> {
        let lc = &scenario.landing;
        lc.validate().map_err(|(f, m)| format!("landing.{f}: {m}"))?;
        scenario
            .runway
            .surface
            .validate()
            .map_err(|e| format!("runway.surface: {e}"))?;
        aircraft.validate().map_err(|e| format!("truth aircraft: {e}"))?;
        let contacts = aircraft.gear_contacts_from_cg();
        let static_loads = aircraft.static_gear_loads_n();
        let legs = [&aircraft.gear.nose, &aircraft.gear.left, &aircraft.gear.right];
        let mut gear: Vec<GearLeg> = Vec::with_capacity(N_GEAR);
        for (i, leg) in legs.iter().enumerate() {
            let t = tyre::Tyre {
                diameter_m: leg.tyre.diameter_m,
                width_m: leg.tyre.width_m,
                inflation_pressure_pa: leg.tyre.inflation_pressure_pa,
            };
            t.validate()
                .map_err(|e| format!("aircraft gear.{}.tyre: {e}", GEAR_NAMES[i]))?;
            // The file's contact point is at static deflection; the strut
            // extends by the static stroke when unloaded.
            let static_stroke = static_loads[i] / leg.strut.stiffness_n_per_m;
            let wheels = leg.wheels as f64;
            gear.push(GearLeg {
                extended_point: contacts[i] + Vec3::new(0.0, 0.0, static_stroke),
                stiffness_n_per_m: leg.strut.stiffness_n_per_m,
                damping_n_s_per_m: leg.strut.damping_n_s_per_m,
                max_stroke_m: leg.strut.max_stroke_m,
                tyre: t,
                radius_m: t.radius_m(),
                // A multi-wheel leg is one equivalent wheel carrying its load.
                inertia_kg_m2: leg.tyre.wheel_inertia_kg_m2 * wheels,
                relaxation_length_m: lc.slip_relaxation_radius_fraction * t.radius_m(),
            });
        }
        let gear: [GearLeg; N_GEAR] = gear.try_into().expect("three legs");
        let mut curves = Vec::with_capacity(N_GEAR);
        for (i, g) in gear.iter().enumerate() {
            curves.push(
                tyre::CombinedCurve::new(&scenario.runway.surface, &g.tyre)
                    .map_err(|e| format!("aircraft gear.{}.tyre: {e}", GEAR_NAMES[i]))?,
            );
        }
        let curves: [tyre::CombinedCurve; N_GEAR] = curves.try_into().expect("three legs");
        let mk_antiskid = |leg: &estimator::aircraft::Gear, name: &str| {
            let torque = leg.max_brake_torque_n_m * leg.wheels as f64;
            Antiskid::new(torque.max(UNBRAKED_LEG_TORQUE_N_M))
                .map_err(|e| format!("aircraft gear.{name}: {e}"))
        };
        let antiskid = [
            mk_antiskid(&aircraft.gear.left, "left")?,
            mk_antiskid(&aircraft.gear.right, "right")?,
        ];
        let inertia = aircraft.inertia_kg_m2();
        let mass_kg = aircraft.mass.mass_kg;
        let inertia_inv = Matrix3::from_fn(|i, j| inertia[i][j])
            .try_inverse()
            .ok_or("aircraft inertia is singular")?;
        let c_ned_runway = scenario.runway.orientation.runway_to_ned();
        let gravity_runway = c_ned_runway.inverse() * Vec3::<Ned>::new(0.0, 0.0, G0_MPS2);

        let atmosphere = Atmosphere::new(
            scenario.runway.elevation_m,
            scenario.runway.outside_air_temperature_k,
        );
        let wind = WindField::new(lc.crosswind, seed);
        // Initial state: wings level, pitch and heading in NED, flight path
        // angle = pitch - alpha. The thesis's landing starts with the CG at
        // the given runway-normal height; an approach starts trimmed on the
        // glide path with the main gear at the start height.
        let heading = scenario.runway.orientation.heading_rad;
        let (pitch, gamma, v, trim) = match &lc.approach {
            None => (
                lc.initial_pitch_rad,
                lc.initial_pitch_rad - lc.initial_alpha_rad,
                lc.initial_ground_speed_mps,
                None,
            ),
            Some(ap) => {
                let air = atmosphere.at_height(ap.start_height_m);
                let trim = crate::trim::trim_approach(
                    &aircraft,
                    &air,
                    lc.flap_rad,
                    ap.start_height_m,
                    ap.approach_speed_mps,
                    -ap.glide_path_rad,
                )?;
                (
                    trim.alpha_rad - ap.glide_path_rad,
                    -ap.glide_path_rad,
                    ap.approach_speed_mps,
                    Some(trim),
                )
            }
        };
        let att_ned = EulerAngles::new(0.0, pitch, heading);
        let c_rb = scenario.runway.orientation.body_to_runway(&att_ned);
        let v_ned = Vec3::<Ned>::new(
            v * gamma.cos() * heading.cos(),
            v * gamma.cos() * heading.sin(),
            -v * gamma.sin(),
        );
        let mut x = [0.0; NX];
        let pos0 = match &lc.approach {
            None => Vec3::<Runway>::new(0.0, 0.0, -lc.initial_cg_height_m),
            Some(ap) => {
                let main_r = c_rb * gear[1].extended_point;
                Vec3::<Runway>::new(
                    ap.aim_point_m - ap.start_height_m / ap.glide_path_rad.tan(),
                    0.0,
                    -ap.start_height_m - main_r.z(),
                )
            }
        };
        put3(&mut x, POS, pos0);
        let mut vel0 = c_ned_runway.inverse() * v_ned;
        if lc.approach.is_some() {
            // The approach speed is an airspeed: the ground velocity carries the wind.
            vel0 += wind.wind_runway_mps(0.0);
        }
        put3(&mut x, VEL, vel0);
        let q = c_rb.quaternion();
        x[QUAT..QUAT + 4].copy_from_slice(&[q.w, q.i, q.j, q.k]);
        let dt = 1.0 / lc.step_rate_hz;
        let wheel_substeps = lc.wheel_substeps as usize;
        let orientation = &scenario.runway.orientation;
        let level_runway_heading_rad =
            (orientation.gradient_rad == 0.0).then(|| wrap_heading_rad(orientation.heading_rad));
        let mut sim = Self {
            aircraft,
            scenario,
            wind,
            gear,
            antiskid,
            mass: MassModel {
                mass_kg,
                inertia_kg_m2: inertia,
                inertia_inv: to_arr(&inertia_inv),
            },
            aero_reference: Vec3::zero(),
            gravity_runway,
            c_ned_runway,
            level_runway_heading_rad,
            atmosphere,
            dt,
            step_index: 0,
            x,
            controls: Controls::default(),
            pilot_brake: 0.0,
            antiskid_active: [false; 2],
            brake_command: [0.0; N_GEAR],
            touchdown_time_s: None,
            spoilers: RateLimited::default(),
            engines: [EngineState::default(); MAX_ENGINES],
            autopilot: None,
            truth: Box::default(),
            dx_truth: [0.0; NX],
            step_start: Box::default(),
            spare: None,
            engine_constants: Vec::new(),
            thrust_type: Vec::new(),
            lapse_type: Vec::new(),
            lapse_leaders: Vec::new(),
            wheel_substeps,
            curves,
            touchdown_crossing: None,
        };
        if let (Some(ap), Some(trim)) = (&sim.scenario.landing.approach, trim) {
            for e in sim.engines.iter_mut() {
                e.spool = trim.throttle;
            }
            sim.autopilot = Some(Autopilot::new(ap.clone(), trim));
            sim.controls.surfaces.elevator_rad = trim.elevator_rad;
        }
        sim.aero_reference = sim.aircraft.aero_reference_from_cg();
        sim.engine_constants = (0..sim.aircraft.engines.len())
            .map(|i| {
                let e = &sim.aircraft.engines[i];
                (
                    Vec3::<Body>::from_array(e.direction()),
                    sim.aircraft.engine_position_from_cg(i),
                    EngineState::spool_factor(e, dt),
                )
            })
            .collect();
        let engines = &sim.aircraft.engines;
        sim.thrust_type = (0..engines.len())
            .map(|i| {
                (0..i)
                    .find(|&j| engines[j].same_thrust_range(&engines[i]))
                    .unwrap_or(i)
            })
            .collect();
        let same_exponent = |a: usize, b: usize| {
            engines[a].density_exponent.to_bits() == engines[b].density_exponent.to_bits()
        };
        sim.lapse_type = (0..engines.len())
            .map(|i| (0..i).find(|&j| same_exponent(j, i)).unwrap_or(i))
            .collect();
        sim.lapse_leaders = (0..engines.len()).filter(|&i| sim.lapse_type[i] == i).collect();
        sim.controls.aero_surface_terms = SurfaceTerms::at(
            &sim.aircraft.aero,
            sim.scenario.landing.flap_rad,
            sim.controls.spoiler_fraction,
        );
        // The initial truth (air data for the engines), the controls from it,
        // then the truth under those controls.
        sim.refresh_truth();
        sim.update_controls(0.0, true);
        sim.refresh_truth();
        Ok(sim)
    }

    pub fn aircraft(&self) -> &TruthAircraft {
        &self.aircraft
    }
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }
    pub fn landing(&self) -> &LandingConfig {
        &self.scenario.landing
    }
    pub fn surface(&self) -> &Surface {
        &self.scenario.runway.surface
    }
    pub fn step_s(&self) -> f64 {
        self.dt
    }
    pub fn time_s(&self) -> f64 {
        self.step_index as f64 * self.dt
    }
    /// The time the next [`Self::step`] ends at (its truth sample's time).
    pub fn next_time_s(&self) -> f64 {
        (self.step_index + 1) as f64 * self.dt
    }
    /// Truth at the current time.
    pub fn truth(&self) -> &TruthSample {
        &self.truth
    }
    pub fn touchdown_time_s(&self) -> Option<f64> {
        self.touchdown_time_s
    }
    /// Set every wheel's angular speed (e.g. pre-spun for verification runs).
    pub fn set_wheel_speeds_radps(&mut self, w: [f64; N_GEAR]) {
        self.x[WHEEL..WHEEL + N_GEAR].copy_from_slice(&w);
        self.refresh_truth();
    }

    /// The truth (and the derivative) at the current state and controls.
    fn refresh_truth(&mut self) {
        // The evaluation writes every field of both, so the previous
        // step's buffers are reused as they are.
        let (mut truth, mut start) = self.spare.take().unwrap_or_default();
        let dx = self.evaluate_with(
            self.time_s(),
            &self.x,
            &self.controls,
            TyreForces::Instantaneous,
            Some(&mut truth),
            Some(&mut start),
        );
        self.dx_truth = dx;
        let truth = std::mem::replace(&mut self.truth, truth);
        let start = std::mem::replace(&mut self.step_start, start);
        self.spare = Some((truth, start));
    }
    /// Free-rolling wheel speeds at the current ground speed.
    pub fn spin_up_wheels(&mut self) {
        let v = self.truth.ground_speed_mps;
        let w = [0, 1, 2].map(|i| v / self.gear[i].radius_m);
        self.set_wheel_speeds_radps(w);
    }

    /// Has the run reached its end (stopped after touchdown, or timed out)?
    pub fn finished(&self) -> bool {
        let lc = &self.scenario.landing;
        (self.touchdown_time_s.is_some() && self.truth.ground_speed_mps < lc.stop_speed_mps)
            || self.time_s() >= lc.max_time_s
    }

    /// Pilot, antiskid (when `antiskid`; the multirate scheme runs it in
    /// the wheel sub-steps), spoilers, thrust and steering: sampled at the
    /// step rate; the actuators and engines advance by `dt_actuators` (0
    /// when only reading the initial positions).
    fn update_controls(&mut self, dt_actuators: f64, antiskid: bool) {
        let lc = &self.scenario.landing;
        let t = self.time_s();
        let tr = &self.truth;
        if self.touchdown_time_s.is_none() && self.step_index > 0 && tr.weight_on_wheels {
            self.touchdown_time_s = Some(t);
        }
        let td = self.touchdown_time_s;
        let brake_time = match (&lc.approach, td) {
            (Some(ap), Some(t0)) => t0 + ap.free_roll_s,
            _ => lc.brake_onset_s,
        };
        self.pilot_brake = if lc.brakes_enabled && td.is_some() && t >= brake_time {
            1.0
        } else {
            0.0
        };
        for k in (0..2).filter(|_| antiskid) {
            let g = &tr.gear[k + 1];
            let out = self.antiskid[k].update(
                self.dt,
                AntiskidInputs {
                    brake_command: self.pilot_brake,
                    ground_speed_mps: tr.ground_speed_mps,
                    wheel_slip: if g.normal_load_n > 0.0 { g.slip_ratio } else { 0.0 },
                },
            );
            self.antiskid_active[k] = out.active;
            self.brake_command[k + 1] = out.brake_command;
            self.controls.brake_torque_n_m[k + 1] = out.brake_torque_nm;
        }
        // Ground spoilers: armed, deployed at touchdown at the actuator's rate.
        // The first call (t = 0) only reads the positions.
        let spoiler_cmd = if td.is_some() { 1.0 } else { 0.0 };
        self.spoilers
            .update(spoiler_cmd, self.aircraft.spoilers.deploy_time_s, dt_actuators);
        // The flap and spoiler table terms, looked up again only when the
        // spoilers have moved (the flap is the landing's, fixed).
        if self.spoilers.position.to_bits() != self.controls.spoiler_fraction.to_bits() {
            self.controls.spoiler_fraction = self.spoilers.position;
            self.controls.aero_surface_terms =
                SurfaceTerms::at(&self.aircraft.aero, lc.flap_rad, self.controls.spoiler_fraction);
        }
        // Engines: idle, or reverse selected `reverse_delay_s` after
        // touchdown; the throttle advances to reverse power once the doors
        // are nearly open (the reverser interlock) and returns to idle below
        // the cancel speed.
        let reverse_selected = lc.reverse_thrust && td.is_some_and(|t0| t >= t0 + lc.reverse_delay_s);
        let reverse_power = reverse_selected && tr.ground_speed_mps > lc.reverse_cancel_speed_mps;
        let density_ratio = tr.air_density_kg_m3 / THRUST_RATING_DENSITY_KG_M3;
        // The approach autopilot (surfaces and throttle); idle and neutral otherwise.
        let main_h = if self.autopilot.is_some() {
            self.main_gear_height_m()
        } else {
            0.0
        };
        let ap_throttle = match self.autopilot.as_mut() {
            Some(ap) => {
                let a = tr.attitude_runway;
                let w = tr.body_rates_radps;
                let out = if dt_actuators > 0.0 {
                    ap.update(&ApInputs {
                        dt_s: dt_actuators,
                        x_m: tr.position_runway_m.x(),
                        y_m: tr.position_runway_m.y(),
                        vy_mps: tr.velocity_runway_mps.y(),
                        main_gear_height_m: main_h,
                        climb_rate_mps: -tr.velocity_runway_mps.z(),
                        ground_speed_mps: tr.ground_speed_mps,
                        true_airspeed_mps: tr.true_airspeed_mps,
                        roll_rad: a.roll_rad,
                        pitch_rad: a.pitch_rad,
                        yaw_rad: a.yaw_rad,
                        beta_rad: tr.beta_rad,
                        p_radps: w.x(),
                        q_radps: w.y(),
                        r_radps: w.z(),
                        time_since_touchdown_s: td.map(|t0| t - t0),
                    })
                } else {
                    ap.outputs()
                };
                self.controls.surfaces = Surfaces {
                    elevator_rad: out.elevator_rad,
                    aileron_rad: out.aileron_rad,
                    rudder_rad: out.rudder_rad,
                };
                out.throttle
            }
            None => 0.0,
        };
        let mut thrust = [0.0; MAX_ENGINES];
        // The density lapse once per exponent, in a loop of its own (a
        // memo inside the engine loop let the compiler speculate the `pow`
        // for every engine).
        let mut lapse = [0.0; MAX_ENGINES];
        if lc.thrust_enabled {
            for &j in &self.lapse_leaders {
                lapse[j] = self.aircraft.engines[j].density_lapse(density_ratio);
            }
        }
        let mut thrust_range = [(0.0, 0.0); MAX_ENGINES];
        let (mut f_t, mut m_t) = (Vec3::<Body>::zero(), Vec3::<Body>::zero());
        for (i, e) in self.aircraft.engines.iter().enumerate() {
            let st = &mut self.engines[i];
            let doors_open = st.reverser.position >= REVERSER_INTERLOCK_POSITION;
            let throttle = if reverse_selected && e.has_reverser() {
                if reverse_power && doors_open {
                    lc.reverse_throttle
                } else {
                    0.0
                }
            } else {
                ap_throttle
            };
            let (direction, position, spool_factor) = &self.engine_constants[i];
            let k = if dt_actuators == self.dt {
                *spool_factor
            } else {
                EngineState::spool_factor(e, dt_actuators)
            };
            st.update_with_spool_factor(e, throttle, reverse_selected, dt_actuators, k);
            if lc.thrust_enabled {
                let lapse = lapse[self.lapse_type[i]];
                // Engines of one type share the Mach lapse.
                let first = self.thrust_type[i];
                thrust_range[i] = if first < i {
                    thrust_range[first]
                } else {
                    e.thrust_range_at_mach(tr.mach)
                };
                thrust[i] = st.net_thrust_from(e, lapse, thrust_range[i]);
                let f = *direction * thrust[i];
                f_t += f;
                m_t += position.cross(&f);
            }
        }
        self.controls.net_thrust_n = thrust;
        self.controls.thrust_force_body_n = f_t;
        self.controls.thrust_moment_body_n_m = m_t;
        // Nose-wheel steering: PD on the heading error toward a look-ahead
        // point on the centre line; authority reduced at speed, as real
        // tiller/pedal steering is.
        self.controls.steering_rad = if lc.steering_enabled && tr.gear[0].normal_load_n > 0.0 {
            let y = tr.position_runway_m.y();
            let vy = tr.velocity_runway_mps.y();
            // The heading in the runway plane: the truth's runway yaw, at
            // this state (the same angle as `atan2` of the body x axis's
            // runway components, to rounding).
            let psi = tr.attitude_runway.yaw_rad;
            let psi_cmd = -((y + STEER_LEAD_S * vy) / STEER_LOOKAHEAD_M).atan();
            let r = tr.body_rates_radps.z();
            let limit = self.aircraft.gear.nose.max_steering_rad
                * (STEER_FULL_AUTHORITY_SPEED_MPS / tr.ground_speed_mps.max(STEER_MIN_SPEED_MPS))
                    .clamp(STEER_MIN_AUTHORITY, 1.0);
            (-STEER_HEADING_GAIN * (psi - psi_cmd) - STEER_RATE_GAIN_S * r).clamp(-limit, limit)
        } else {
            0.0
        };
    }

    /// Height of the lower main wheel's extended bottom point above the runway.
    fn main_gear_height_m(&self) -> f64 {
        let c = self.c_rb(&self.x);
        let pos: Vec3<Runway> = v3(&self.x, POS);
        (1..N_GEAR)
            .map(|i| -(pos + c * self.gear[i].extended_point).z())
            .fold(f64::INFINITY, f64::min)
    }

    /// The autopilot's flight phase, when flying an approach.
    pub fn autopilot_phase(&self) -> Option<crate::autopilot::Phase> {
        self.autopilot.as_ref().map(|a| a.phase())
    }

    fn c_rb(&self, x: &StateVec) -> Rotation<Body, Runway> {
        Rotation::from_matrix_unchecked(quat(x).to_rotation_matrix())
    }

    /// The rigid body as the legs see it at `x`.
    fn body_state<'a>(x: &StateVec, c: &'a Rotation<Body, Runway>) -> BodyState<'a> {
        BodyState {
            c_runway_body: c,
            position_runway_m: v3(x, POS),
            velocity_runway_mps: v3(x, VEL),
            body_rates_radps: v3(x, RATES),
        }
    }

    /// Every leg's contact kinematics at `x` (nose wheel steered).
    fn leg_kinematics(&self, x: &StateVec, steering_rad: f64) -> [LegKinematics; N_GEAR] {
        let c = Rotation::<Body, Runway>::from_quaternion_wxyz(quat_components(x));
        let body = Self::body_state(x, &c);
        // Built in place (an array `map` assembled the legs on the stack
        // and copied them out).
        [
            self.gear[NOSE].kinematics(&body, steering_rad),
            self.gear[LEFT].kinematics(&body, 0.0),
            self.gear[RIGHT].kinematics(&body, 0.0),
        ]
    }

    /// State derivative at `(t, x)` under `u`; the truth is written to
    /// `truth_out` when given (the Runge-Kutta stages do not need it; every
    /// field is written, so the previous step's sample is reused); with
    /// `record` (the truth evaluation) the legs' kinematics, the
    /// aerodynamics and the air state are kept for the next step's first
    /// stage.
    fn evaluate_with(
        &self,
        t: f64,
        x: &StateVec,
        u: &Controls,
        tyres: TyreForces,
        mut truth_out: Option<&mut TruthSample>,
        mut record: Option<&mut StepStart>,
    ) -> StateVec {
        let full = truth_out.is_some();
        let ac = &self.aircraft;
        let lc = &self.scenario.landing;
        let q = quat_components(x);
        let c = Rotation::<Body, Runway>::from_quaternion_wxyz(q);
        let pos: Vec3<Runway> = v3(x, POS);
        let vel: Vec3<Runway> = v3(x, VEL);
        let omega: Vec3<Body> = v3(x, RATES);
        let body = Self::body_state(x, &c);

        let mut dx = [0.0; NX];
        let mut tyre_f_b = Vec3::<Body>::zero();
        let mut tyre_m_b = Vec3::<Body>::zero();
        match tyres {
            TyreForces::Instantaneous => {
                // Heading in the runway plane (the estimator's along/across axes).
                // `atan2(y, x).sin_cos()` as `(y, x) / |(y, x)|`, without the
                // trigonometry (the same to rounding; exactly (0, 1) on the
                // centre-line heading).
                let x_r = c * Vec3::<Body>::new(1.0, 0.0, 0.0);
                let r = (x_r.x() * x_r.x() + x_r.y() * x_r.y()).sqrt();
                let heading_sin_cos = (x_r.y() / r, x_r.x() / r);
                for (i, leg) in self.gear.iter().enumerate() {
                    // The surface and the tyres were validated in `new`
                    // (`CombinedCurve::new`).
                    let out = leg.evaluate_validated(
                        &self.scenario.runway.surface,
                        &self.curves[i],
                        &body,
                        &LegInputs {
                            wheel_speed_radps: x[WHEEL + i],
                            tyre_slip: x[SLIP + i],
                            steering_rad: if i == NOSE { u.steering_rad } else { 0.0 },
                            brake_torque_n_m: u.brake_torque_n_m[i],
                            heading_sin_cos,
                        },
                    );
                    tyre_f_b += out.force_body_n;
                    tyre_m_b += out.moment_body_n_m;
                    if let Some(r) = record.as_deref_mut() {
                        r.kinematics[i] = out.kinematics;
                    }
                    dx[WHEEL + i] = out.wheel_acceleration_radps2;
                    dx[SLIP + i] = out.tyre_slip_rate_per_s;
                    // The legs' truth straight into the sample.
                    if let Some(tr) = truth_out.as_deref_mut() {
                        tr.gear[i] = GearTruth {
                            brake_command: self.brake_command[i],
                            antiskid_active: i != NOSE && self.antiskid_active[i - 1],
                            ..out.truth
                        };
                    }
                }
            }
            TyreForces::Held(coefficients, _, known, _) => {
                if let Some(tr) = truth_out.as_deref_mut() {
                    tr.gear = [GearTruth::default(); N_GEAR];
                }
                for (i, leg) in self.gear.iter().enumerate() {
                    let k = match known {
                        Some(kin) => kin[i],
                        None => leg.kinematics(&body, if i == NOSE { u.steering_rad } else { 0.0 }),
                    };
                    let (mu_x, mu_y) = coefficients[i];
                    let (_, f_b, m_b) = leg.tyre_force(&c, &k, mu_x, mu_y);
                    tyre_f_b += f_b;
                    tyre_m_b += m_b;
                }
            }
        }

        let wind = self.wind.wind_runway_mps(t);
        let air_data_here = || {
            air_data(
                &AirDataContext {
                    atmosphere: &self.atmosphere,
                    c_ned_runway: &self.c_ned_runway,
                    aero_reference_body_m: self.aero_reference,
                    held_air: match tyres {
                        TyreForces::Held(_, air, _, _) => Some(air),
                        TyreForces::Instantaneous => None,
                    },
                },
                &c,
                pos,
                vel,
                wind,
            )
        };
        let aero_from = |ad: &crate::air_data::AirData| {
            if lc.aero_enabled {
                aero_forces_with(
                    &ac.aero,
                    &ac.reference,
                    self.aero_reference,
                    &AeroInputs {
                        alpha_rad: ad.alpha_rad,
                        beta_rad: ad.beta_rad,
                        true_airspeed_mps: ad.true_airspeed_mps,
                        air_density_kg_m3: ad.air.density_kg_m3,
                        mach: ad.mach,
                        flap_rad: lc.flap_rad,
                        spoiler_position: u.spoiler_fraction,
                        body_rates_radps: omega,
                        height_m: ad.aero_height_m,
                        surfaces: u.surfaces,
                        wind_axes_sin_cos: Some(ad.wind_axes_sin_cos),
                    },
                    &u.aero_surface_terms,
                )
            } else {
                AeroForces::default()
            }
        };
        let (ad, aero) = match tyres {
            // The first stage of a step whose controls left the truth's
            // aerodynamics unchanged (the air data are not needed there).
            TyreForces::Held(_, _, _, Some(known)) if !full => (Default::default(), *known),
            _ => {
                let ad = air_data_here();
                let aero = aero_from(&ad);
                (ad, aero)
            }
        };
        if let Some(r) = record {
            r.air = ad.air;
            r.aero = aero;
            r.spoiler_fraction = u.spoiler_fraction;
            r.surfaces = u.surfaces;
            r.steering_rad = u.steering_rad;
        }

        let f_b = aero.force_body_n + u.thrust_force_body_n + tyre_f_b;
        let m_b = aero.moment_body_n_m + u.thrust_moment_body_n_m + tyre_m_b;
        put3(&mut dx, POS, vel);
        put3(
            &mut dx,
            VEL,
            self.mass.linear_acceleration(self.gravity_runway, &c, f_b),
        );
        dx[QUAT..QUAT + 4].copy_from_slice(&quaternion_rate(q, omega));
        put3(&mut dx, RATES, self.mass.angular_acceleration(omega, m_b));

        let Some(truth) = truth_out else {
            return dx;
        };
        // Truth outputs (into the caller's sample, every field: no copy of a
        // whole sample here; the legs' truth was written above).
        truth.time_s = t;
        truth.mass_kg = ac.mass.mass_kg;
        let qn = quat(x);
        let c_rb: Rotation<Body, Runway> = Rotation::from_matrix_unchecked(qn.to_rotation_matrix());
        let runway_euler = c_rb.matrix().euler_angles();
        let (r_rw, p_rw, y_rw) = runway_euler;
        let (r_ned, p_ned, y_ned) = match self.level_runway_heading_rad {
            // Away from the +-90 deg pitch singularity (there the full conversion's own branch).
            Some(h) if c_rb.matrix()[(2, 0)].abs() < 1.0 => level_runway_ned_euler(runway_euler, h),
            _ => self.c_ned_runway.after(&c_rb).matrix().euler_angles(),
        };
        truth.position_runway_m = pos;
        truth.velocity_runway_mps = vel;
        truth.attitude_runway_quat = [qn.w, qn.i, qn.j, qn.k];
        truth.attitude_runway = EulerAngles::new(r_rw, p_rw, y_rw);
        truth.attitude_ned = EulerAngles::new(r_ned, p_ned, y_ned);
        truth.body_rates_radps = omega;
        truth.ground_speed_mps = speed_mps(vel.x(), vel.y());
        truth.true_airspeed_mps = ad.true_airspeed_mps;
        truth.alpha_rad = ad.alpha_rad;
        truth.beta_rad = ad.beta_rad;
        truth.wind_runway_mps = wind;
        truth.cg_height_m = -pos.z();
        truth.aero_height_m = ad.aero_height_m;
        // `ad.air` is the atmosphere at `ad.height_above_field_m` (the truth
        // is never evaluated on held air): its pressure altitude without
        // evaluating the atmosphere twice, nor a `pow`.
        truth.pressure_altitude_m = self.atmosphere.pressure_altitude_of(&ad.air);
        truth.outside_air_temperature_k = ad.air.temperature_k;
        truth.air_density_kg_m3 = ad.air.density_kg_m3;
        truth.mach = ad.mach;
        let total_n: f64 = truth.gear.iter().map(|g| g.normal_load_n).sum();
        truth.total_normal_load_n = total_n;
        let long: f64 = truth.gear.iter().map(|g| g.longitudinal_friction_n).sum();
        let lat: f64 = truth.gear.iter().map(|g| g.lateral_friction_n).sum();
        (truth.mu_true, truth.mu_lateral_true) = if total_n > MU_MIN_TOTAL_LOAD_N {
            (long / total_n, lat / total_n)
        } else {
            (0.0, 0.0)
        };
        truth.specific_force_body_mps2 = f_b * (1.0 / self.mass.mass_kg);
        truth.aero_force_body_n = aero.force_body_n;
        truth.aero_moment_body_n_m = aero.moment_body_n_m;
        truth.thrust_force_body_n = u.thrust_force_body_n;
        truth.tyre_force_body_n = tyre_f_b;
        truth.tyre_moment_body_n_m = tyre_m_b;
        truth.net_thrust_n = u.net_thrust_n;
        truth.flap_rad = lc.flap_rad;
        truth.spoiler_fraction = u.spoiler_fraction;
        for (i, e) in self.engines.iter().enumerate() {
            truth.reverser_position[i] = e.reverser.position;
        }
        truth.elevator_rad = u.surfaces.elevator_rad;
        truth.aileron_rad = u.surfaces.aileron_rad;
        truth.rudder_rad = u.surfaces.rudder_rad;
        truth.throttle = self.engines[0].spool;
        truth.steering_rad = u.steering_rad;
        truth.brake_command_pilot = self.pilot_brake;
        truth.full_braking = self.pilot_brake > 0.0 && self.antiskid_active.iter().any(|a| *a);
        truth.weight_on_wheels = truth.gear[LEFT].strut_compression_m > WOW_COMPRESSION_M
            || truth.gear[RIGHT].strut_compression_m > WOW_COMPRESSION_M;
        dx
    }

    /// Advance one step (single-rate RK4, or the multirate scheme when the
    /// scenario sub-steps the wheels); returns the truth at the new time.
    pub fn step(&mut self) -> &TruthSample {
        let main_compression = |t: &TruthSample| {
            t.gear[LEFT]
                .strut_compression_m
                .max(t.gear[RIGHT].strut_compression_m)
        };
        let before = (
            self.truth.time_s,
            self.truth.position_runway_m,
            main_compression(&self.truth),
            self.truth.weight_on_wheels,
        );
        if self.wheel_substeps > 1 {
            self.step_multirate();
        } else {
            self.step_single_rate();
        }
        if self.touchdown_crossing.is_none() && self.truth.weight_on_wheels && !before.3 {
            let c1 = main_compression(&self.truth);
            let f = ((WOW_COMPRESSION_M - before.2) / (c1 - before.2)).clamp(0.0, 1.0);
            let p = self.truth.position_runway_m;
            self.touchdown_crossing = Some((
                before.0 + f * (self.truth.time_s - before.0),
                before.1 + (p - before.1) * f,
            ));
        }
        &self.truth
    }

    /// Time and CG position at touchdown (main-gear strut compression
    /// crossing the weight-on-wheels threshold, interpolated between the
    /// steps, so a landing's distances do not depend on the step size);
    /// `None` before touchdown or when the run started on its wheels.
    pub fn touchdown_crossing(&self) -> Option<(f64, Vec3<Runway>)> {
        self.touchdown_crossing
    }

    /// Classical RK4 of the whole state, every control sampled at the step
    /// rate (the step study's reference scheme).
    fn step_single_rate(&mut self) {
        self.update_controls(self.dt, true);
        let u = self.controls;
        let t = self.time_s();
        let h = self.dt;
        let x0 = self.x;
        let axpy = |a: &StateVec, k: &StateVec, s: f64| {
            let mut o = *a;
            for (oi, ki) in o.iter_mut().zip(k.iter()) {
                *oi += s * ki;
            }
            o
        };
        let f = TyreForces::Instantaneous;
        let k1 = self.evaluate_with(t, &x0, &u, f, None, None);
        let k2 = self.evaluate_with(t + 0.5 * h, &axpy(&x0, &k1, 0.5 * h), &u, f, None, None);
        let k3 = self.evaluate_with(t + 0.5 * h, &axpy(&x0, &k2, 0.5 * h), &u, f, None, None);
        let k4 = self.evaluate_with(t + h, &axpy(&x0, &k3, h), &u, f, None, None);
        let mut x = x0;
        for i in 0..NX {
            x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        let qn = quat(&x);
        x[QUAT..QUAT + 4].copy_from_slice(&[qn.w, qn.i, qn.j, qn.k]);
        for i in 0..N_GEAR {
            x[WHEEL + i] = x[WHEEL + i].max(0.0);
        }
        self.x = x;
        self.step_index += 1;
        self.refresh_truth();
    }

    /// Multirate step: the rigid body (with aerodynamics, engines, struts,
    /// autopilot and steering) by the scenario's Runge-Kutta method at the
    /// step rate; the stiff part, each main wheel's spin and transient slip
    /// and the antiskid, sub-cycled at `wheel_substeps` times that rate on
    /// the body's contact kinematics interpolated over the step (the
    /// unbraked nose wheel in one update over the step), with one
    /// tyre-model evaluation per (sub-)step (linearly implicit update). The
    /// body then sees each leg's friction coefficients averaged over the
    /// sub-steps, applied with the normal load and geometry of every stage,
    /// so the tyre impulse over the step is the sub-cycled one.
    fn step_multirate(&mut self) {
        self.update_controls(self.dt, false);
        let t = self.time_s();
        let big_h = self.dt;
        let n_sub = self.wheel_substeps;
        let h = big_h / n_sub as f64;
        let x0 = self.x;
        let steering = self.controls.steering_rad;
        // The body at the end of the step, predicted by explicit Euler on
        // the derivative at its start: only the legs' kinematics (loads and
        // contact velocities) are interpolated between the two.
        let mut xp = x0;
        for (p, d) in xp[..WHEEL].iter_mut().zip(&self.dx_truth[..WHEEL]) {
            *p += big_h * d;
        }
        // The truth evaluation at the step's start computed the legs'
        // kinematics: the mains' as they are, the nose's if the steering
        // has not moved since.
        if self.step_start.steering_rad.to_bits() != steering.to_bits() {
            let c = Rotation::<Body, Runway>::from_quaternion_wxyz(quat_components(&x0));
            self.step_start.kinematics[NOSE] =
                self.gear[NOSE].kinematics(&Self::body_state(&x0, &c), steering);
            self.step_start.steering_rad = steering;
        }
        let kin0 = &self.step_start.kinematics;
        let kin1 = self.leg_kinematics(&xp, steering);
        let gs0 = speed_mps(x0[VEL], x0[VEL + 1]);
        let gs1 = speed_mps(xp[VEL], xp[VEL + 1]);
        let rolling = |k: &LegKinematics, i: usize| {
            if k.normal_load_n > 0.0 {
                self.curves[i]
                    .rolling_resistance(speed_mps(k.vx_mps, k.vy_mps), k.normal_load_n)
                    .map(|r| r.total())
                    .unwrap_or(0.0)
            } else {
                0.0
            }
        };
        // At the step's start the truth has just evaluated the rolling coefficient.
        let rr0 = [NOSE, LEFT, RIGHT].map(|i| self.truth.gear[i].rolling_coefficient);
        let rr1 = [
            rolling(&kin1[NOSE], NOSE),
            rolling(&kin1[LEFT], LEFT),
            rolling(&kin1[RIGHT], RIGHT),
        ];
        let lerp = |a: f64, b: f64, f: f64| a + (b - a) * f;
        let mut omega = [x0[WHEEL], x0[WHEEL + 1], x0[WHEEL + 2]];
        let mut slip = [x0[SLIP], x0[SLIP + 1], x0[SLIP + 2]];
        let mut mean = [(0.0, 0.0); N_GEAR];
        for j in 0..n_sub {
            // The antiskid samples the wheels at the start of the sub-step.
            let f0 = j as f64 / n_sub as f64;
            for k in 0..2 {
                let g = k + 1;
                let load = lerp(kin0[g].normal_load_n, kin1[g].normal_load_n, f0);
                let vx = lerp(kin0[g].vx_mps, kin1[g].vx_mps, f0);
                let out = self.antiskid[k].update(
                    h,
                    AntiskidInputs {
                        brake_command: self.pilot_brake,
                        ground_speed_mps: lerp(gs0, gs1, f0),
                        wheel_slip: if load > 0.0 {
                            kinematic_slip(vx, omega[g] * self.gear[g].radius_m)
                        } else {
                            0.0
                        },
                    },
                );
                self.antiskid_active[k] = out.active;
                self.brake_command[g] = out.brake_command;
                self.controls.brake_torque_n_m[g] = out.brake_torque_nm;
            }
            // The wheels, on the kinematics at the sub-step's midpoint.
            let fm = (j as f64 + 0.5) / n_sub as f64;
            // The main wheels; the unbraked nose wheel after the loop.
            for i in LEFT..=RIGHT {
                let (w1, s1, mu_x, mu_y) = self.wheel_substep(
                    i,
                    h,
                    lerp(kin0[i].normal_load_n, kin1[i].normal_load_n, fm),
                    lerp(kin0[i].vx_mps, kin1[i].vx_mps, fm),
                    lerp(kin0[i].vy_mps, kin1[i].vy_mps, fm),
                    lerp(rr0[i], rr1[i], fm),
                    self.controls.brake_torque_n_m[i],
                    omega[i],
                    slip[i],
                );
                omega[i] = w1;
                slip[i] = s1;
                mean[i].0 += mu_x / n_sub as f64;
                mean[i].1 += mu_y / n_sub as f64;
            }
        }
        // The nose wheel has no brake and no antiskid sampling its slip:
        // one implicit update over the whole step on the kinematics at its
        // midpoint (A-stable, and split where the slip moves fast, as at
        // the nose gear's touchdown), its coefficients held over the step.
        let (w1, s1, mu_x, mu_y) = self.wheel_substep(
            NOSE,
            big_h,
            lerp(kin0[NOSE].normal_load_n, kin1[NOSE].normal_load_n, 0.5),
            lerp(kin0[NOSE].vx_mps, kin1[NOSE].vx_mps, 0.5),
            lerp(kin0[NOSE].vy_mps, kin1[NOSE].vy_mps, 0.5),
            lerp(rr0[NOSE], rr1[NOSE], 0.5),
            self.controls.brake_torque_n_m[NOSE],
            omega[NOSE],
            slip[NOSE],
        );
        (omega[NOSE], slip[NOSE]) = (w1, s1);
        mean[NOSE] = (mu_x, mu_y);
        let u = &self.controls;
        // The atmosphere at the CG's height at the step's start.
        // (the truth evaluation at the step's start computed it, at the same state).
        let air = self.step_start.air;
        let held = TyreForces::Held(&mean, air, None, None);
        let axpy = |a: &StateVec, k: &StateVec, s: f64| {
            let mut o = *a;
            for (oi, ki) in o.iter_mut().zip(k.iter()) {
                *oi += s * ki;
            }
            o
        };
        // The first stage is at the step's start, whose leg kinematics
        // (under the same steering) the sub-steps interpolated from.
        let first = TyreForces::Held(&mean, air, Some(kin0), self.step_start.aero_under(u));
        let k1 = self.evaluate_with(t, &x0, u, first, None, None);
        let mut x = x0;
        match self.scenario.landing.rigid_body_integrator {
            RigidBodyIntegrator::Rk4 => {
                let k2 =
                    self.evaluate_with(t + 0.5 * big_h, &axpy(&x0, &k1, 0.5 * big_h), u, held, None, None);
                let k3 =
                    self.evaluate_with(t + 0.5 * big_h, &axpy(&x0, &k2, 0.5 * big_h), u, held, None, None);
                let k4 = self.evaluate_with(t + big_h, &axpy(&x0, &k3, big_h), u, held, None, None);
                for i in 0..WHEEL {
                    x[i] += big_h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
                }
            }
            RigidBodyIntegrator::Rk3 => {
                // Ralston's third-order method (nodes 0, 1/2, 3/4).
                let k2 =
                    self.evaluate_with(t + 0.5 * big_h, &axpy(&x0, &k1, 0.5 * big_h), u, held, None, None);
                let k3 = self.evaluate_with(
                    t + 0.75 * big_h,
                    &axpy(&x0, &k2, 0.75 * big_h),
                    u,
                    held,
                    None,
                    None,
                );
                for i in 0..WHEEL {
                    x[i] += big_h / 9.0 * (2.0 * k1[i] + 3.0 * k2[i] + 4.0 * k3[i]);
                }
            }
            RigidBodyIntegrator::Rk2 => {
                // Ralston's second-order method (nodes 0, 2/3).
                let c2 = 2.0 / 3.0;
                let k2 = self.evaluate_with(t + c2 * big_h, &axpy(&x0, &k1, c2 * big_h), u, held, None, None);
                for i in 0..WHEEL {
                    x[i] += big_h * (0.25 * k1[i] + 0.75 * k2[i]);
                }
            }
        }
        let qn = quat(&x);
        x[QUAT..QUAT + 4].copy_from_slice(&[qn.w, qn.i, qn.j, qn.k]);
        x[WHEEL..WHEEL + N_GEAR].copy_from_slice(&omega);
        x[SLIP..SLIP + N_GEAR].copy_from_slice(&slip);
        self.x = x;
        self.step_index += 1;
        self.refresh_truth();
    }

    /// One wheel sub-step of leg `i` over `h` (see [`Self::wheel_update`]).
    /// Where the tyre curve's linearisation would not hold over the
    /// sub-step, a slip change above [`WHEEL_MAX_SLIP_CHANGE`] (touchdown
    /// spin-up, brake application), the sub-step is split into equal
    /// parts; the mean coefficients are then the parts' average.
    #[allow(clippy::too_many_arguments)]
    fn wheel_substep(
        &self,
        i: usize,
        h: f64,
        load_n: f64,
        vx: f64,
        vy: f64,
        rolling_coefficient: f64,
        brake_torque_n_m: f64,
        omega: f64,
        slip: f64,
    ) -> (f64, f64, f64, f64) {
        let one = self.wheel_update(
            i,
            h,
            load_n,
            vx,
            vy,
            rolling_coefficient,
            brake_torque_n_m,
            omega,
            slip,
        );
        let change = (one.1 - slip).abs();
        if change <= WHEEL_MAX_SLIP_CHANGE {
            return one;
        }
        let parts = ((change / WHEEL_MAX_SLIP_CHANGE).ceil() as usize).min(WHEEL_MAX_SPLIT);
        let hp = h / parts as f64;
        let (mut w, mut s, mut mx, mut my) = (omega, slip, 0.0, 0.0);
        for _ in 0..parts {
            let (w1, s1, mu_x, mu_y) =
                self.wheel_update(i, hp, load_n, vx, vy, rolling_coefficient, brake_torque_n_m, w, s);
            (w, s) = (w1, s1);
            mx += mu_x / parts as f64;
            my += mu_y / parts as f64;
        }
        (w, s, mx, my)
    }

    /// One linearly implicit update of leg `i`'s (wheel speed, transient
    /// slip) over `h` on the given load, contact velocity (along, across
    /// the wheel), rolling coefficient and brake torque, with the exact
    /// Jacobian of the tyre curve. Returns the new wheel speed and slip and
    /// the update's mean tyre coefficients (longitudinal, lateral) to
    /// second order.
    #[allow(clippy::too_many_arguments)]
    fn wheel_update(
        &self,
        i: usize,
        h: f64,
        load_n: f64,
        vx: f64,
        vy: f64,
        rolling_coefficient: f64,
        brake_torque_n_m: f64,
        omega: f64,
        slip: f64,
    ) -> (f64, f64, f64, f64) {
        let leg = &self.gear[i];
        let a = WHEEL_IMPLICIT_GAMMA * h;
        if load_n <= 0.0 {
            // Airborne: the tread deflection relaxes (linear), the wheel
            // spins down only under a brake.
            let ds = h * leg.slip_rate(0.0, vx, omega, slip) / (1.0 + a / AIRBORNE_SLIP_RELAXATION_S);
            let dw = h * leg.wheel_acceleration(omega, vx, 0.0, 0.0, 0.0, brake_torque_n_m);
            return ((omega + dw).max(0.0), slip + ds, 0.0, 0.0);
        }
        let s = slip.clamp(-1.0, 1.0);
        let c = self.curves[i].coefficients_with_slope(
            s.abs(),
            tan_slip_angle(vx, vy),
            tyre_curve_speed_mps(vx, vy),
        );
        let sign = s.signum();
        let mu_x = c.longitudinal * sign;
        let mu_y = c.lateral;
        // d mu_x / d s = f'(|s|) (the curve is odd in s); zero where the slip is clamped.
        let inside = slip.abs() < 1.0;
        let dmu_x = if inside { c.longitudinal_slope } else { 0.0 };
        let dmu_y = if inside { c.lateral_slope * sign } else { 0.0 };
        let f_w = leg.wheel_acceleration(omega, vx, load_n, mu_x, rolling_coefficient, brake_torque_n_m);
        let f_s = leg.slip_rate(load_n, vx, omega, slip);
        // A wheel held at zero speed by its brake has no slope in omega or s.
        let locked = omega <= 0.0 && f_w <= 0.0;
        let j_ws = if locked {
            0.0
        } else {
            dmu_x * load_n * leg.radius_m / leg.inertia_kg_m2
        };
        let j_sw = -leg.radius_m / leg.relaxation_length_m;
        let j_ss = -vx.abs() / leg.relaxation_length_m;
        let (m12, m21, m22) = (-a * j_ws, -a * j_sw, 1.0 - a * j_ss);
        let det = m22 - m12 * m21;
        let (r_w, r_s) = (h * f_w, h * f_s);
        let (dw, ds) = if det > WHEEL_IMPLICIT_MIN_DET {
            ((r_w * m22 - m12 * r_s) / det, (r_s - m21 * r_w) / det)
        } else {
            (r_w, r_s)
        };
        let w1 = (omega + dw).max(0.0);
        let ds_mid = 0.5 * ((s + ds).clamp(-1.0, 1.0) - s);
        (w1, slip + ds, mu_x + dmu_x * ds_mid, mu_y + dmu_y * ds_mid)
    }

    /// Specific force the truth reports, for checks: equals the state
    /// derivative minus gravity, rotated to body axes.
    pub fn acceleration_runway_mps2(&self) -> Vec3<Runway> {
        v3(&self.dx_truth, VEL)
    }

    /// Gravity in runway axes.
    pub fn gravity_runway_mps2(&self) -> Vec3<Runway> {
        self.gravity_runway
    }
}

/// Rotate a runway-axis vector into NED (helper for users of the truth).
pub fn runway_to_ned(orientation: &estimator::RunwayOrientation, v: Vec3<Runway>) -> Vec3<Ned> {
    orientation.runway_to_ned() * v
}

#[cfg(test)]
mod tests {
    use super::*;
    use estimator::frames::EulerAngles;

    /// On a level runway the NED Euler angles from the runway ones equal
    /// the full conversion's to rounding, over attitudes and runway
    /// headings all round (the yaw wrap included); a sloped runway is not
    /// a pure heading (the shortcut would be wrong there, and is not used).
    #[test]
    fn level_runway_euler_angles_are_the_full_conversion() {
        let mut worst = 0.0_f64;
        for heading_deg in [-180.0, -135.0, 0.0, 17.0, 90.0, 179.9, 270.0, 359.0] {
            let orientation = estimator::frames::RunwayOrientation {
                heading_rad: f64::to_radians(heading_deg),
                gradient_rad: 0.0,
            };
            let c_nr = orientation.runway_to_ned();
            let h = wrap_heading_rad(orientation.heading_rad);
            for (roll, pitch, yaw) in [
                (0.0, 0.05, 0.0),
                (0.1, -0.2, 3.0),
                (-0.3, 0.4, -3.1),
                (0.02, 1.2, 1.0),
            ] {
                let c_rb: Rotation<Body, Runway> = EulerAngles::new(roll, pitch, yaw).body_to::<Runway>();
                let full = c_nr.after(&c_rb).matrix().euler_angles();
                let fast = level_runway_ned_euler(c_rb.matrix().euler_angles(), h);
                let d_yaw = (fast.2 - full.2 + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
                    - std::f64::consts::PI;
                worst = worst
                    .max((fast.0 - full.0).abs())
                    .max((fast.1 - full.1).abs())
                    .max(d_yaw.abs());
                assert!(
                    (-std::f64::consts::PI..=std::f64::consts::PI).contains(&fast.2),
                    "{fast:?}"
                );
            }
        }
        assert!(worst < 1e-14, "{worst}");
        let sloped = estimator::frames::RunwayOrientation {
            heading_rad: 0.3,
            gradient_rad: 0.01,
        };
        let c_rb: Rotation<Body, Runway> = EulerAngles::new(0.0, 0.05, 0.0).body_to::<Runway>();
        let full = sloped.runway_to_ned().after(&c_rb).matrix().euler_angles();
        let fast = level_runway_ned_euler(c_rb.matrix().euler_angles(), sloped.heading_rad);
        assert!((fast.1 - full.1).abs() > 5e-3, "{fast:?} {full:?}");
    }
}
