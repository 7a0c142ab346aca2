//! Antiskid and wheel rotational dynamics (thesis section 3.1.2).
//!
//! The thesis modified the MathWorks ABS example (its ref. [14]): there a
//! bang-bang law on slip error drives the *rate* of brake pressure through a
//! hydraulic lag and an integrator. The thesis replaced the bang-bang law by
//! a proportional gain on the slip error (desired slip 0.25, where Table 2
//! puts the maximum average braking COF). We keep the example's
//! rate-acting path (pressure level = integral of gain x slip error), which
//! removes the steady-state offset on every surface whatever `mu_ref` is,
//! and add a direct proportional path for damping, because beyond the
//! friction peak the wheel is open-loop unstable; the sum passes through
//! the 10 ms hydraulic lag.
//!
//! Gating (section 3.1.2): the antiskid works only while braking is
//! commanded and the ground speed exceeds 25 kt; below 25 kt the brake
//! command passed through is 25 % of the pilot's command.

use crate::tyre::{InvalidParameter, Tyre};

/// Desired slip ratio (thesis Tables 2 and 4).
pub const DESIRED_SLIP: f64 = 0.25;

/// 25 kt in m/s: antiskid activation threshold.
pub const ANTISKID_MIN_SPEED_MPS: f64 = 25.0 * 1852.0 / 3600.0;

/// Fraction of the pilot's brake command passed below 25 kt.
pub const LOW_SPEED_BRAKE_FRACTION: f64 = 0.25;

/// Proportional gain on slip error, (brake-command fraction per second) per
/// unit slip error. Chosen so a fully spun-up wheel (slip ~ 0, error 0.25)
/// ramps the brake to full command in 0.2 s, comparable with hydraulic brake
/// rise times, while keeping the loop well damped at 1 kHz on all three
/// surfaces (checked by the quarter-car tests). The thesis's value was lost.
pub const SLIP_ERROR_GAIN_PER_S: f64 = 20.0;

/// Direct proportional gain on slip error, brake-command fraction per unit
/// slip error. Beyond the friction peak the wheel is open-loop unstable
/// (d mu / d slip < 0); the direct term adds the damping the rate-acting
/// loop alone lacks (without it the quarter-car test limit-cycles between
/// slip 0 and 0.6). 2.0 gives ~50 1/s of closed-loop wheel bandwidth at
/// 50 m/s with the default brake capacity, far above the ~12 1/s
/// instability, and stays stable at 1 kHz. Tuned on the quarter-car test.
pub const SLIP_ERROR_DIRECT_GAIN: f64 = 2.0;

/// Hydraulic line lag, s (MathWorks ABS example value, the thesis's base).
pub const HYDRAULIC_LAG_S: f64 = 0.01;

/// Rolling friction coefficient used inside the thesis's wheel loop.
pub const LOOP_ROLLING_COEFFICIENT: f64 = 0.04;

/// Slip floor while the wheel rolls on the ground: the Table 3 curve gives
/// zero friction at zero slip, so a wheel that reached `s = 0` exactly
/// would get no spin-up torque; the floor keeps `s` >= this value.
pub const SLIP_FLOOR: f64 = 1.0e-3;

/// Below this ground speed the aircraft is considered stopped, m/s.
pub const STOPPED_SPEED_MPS: f64 = 0.05;

/// Thesis Table 3: normalised friction `mu / mu_ref` versus slip, used inside
/// the antiskid/wheel loop. (slip, mu/mu_ref) pairs.
pub const TABLE3_MU_OF_SLIP: [(f64, f64); 21] = [
    (0.00, 0.00),
    (0.05, 0.40),
    (0.10, 0.80),
    (0.15, 0.97),
    (0.20, 1.00),
    (0.25, 0.98),
    (0.30, 0.96),
    (0.35, 0.94),
    (0.40, 0.92),
    (0.45, 0.90),
    (0.50, 0.88),
    (0.55, 0.855),
    (0.60, 0.83),
    (0.65, 0.81),
    (0.70, 0.79),
    (0.75, 0.77),
    (0.80, 0.75),
    (0.85, 0.73),
    (0.90, 0.72),
    (0.95, 0.71),
    (1.00, 0.70),
];

/// Table 3 by linear interpolation; slip is clamped to [0, 1] (NaN -> 0).
pub fn table3_normalised_mu(slip: f64) -> f64 {
    let s = if slip.is_nan() { 0.0 } else { slip.clamp(0.0, 1.0) };
    for w in TABLE3_MU_OF_SLIP.windows(2) {
        let ((s0, m0), (s1, m1)) = (w[0], w[1]);
        if s <= s1 {
            return m0 + (m1 - m0) * (s - s0) / (s1 - s0);
        }
    }
    TABLE3_MU_OF_SLIP[TABLE3_MU_OF_SLIP.len() - 1].1
}

/// Inputs of one antiskid update.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AntiskidInputs {
    /// Pilot brake command in [0, 1] (values outside are clamped).
    pub brake_command: f64,
    /// Aircraft ground speed, m/s.
    pub ground_speed_mps: f64,
    /// Measured wheel slip ratio.
    pub wheel_slip: f64,
}

/// Output of one antiskid update.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AntiskidOutput {
    /// Brake command after antiskid, in [0, 1].
    pub brake_command: f64,
    /// Brake torque, N m (`brake_command * max_brake_torque_nm`).
    pub brake_torque_nm: f64,
    /// Whether the slip loop was in control.
    pub active: bool,
}

/// Proportional antiskid with a hydraulic-lag state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Antiskid {
    /// Maximum brake torque at full command, N m.
    pub max_brake_torque_nm: f64,
    /// Gain on slip error (see [`SLIP_ERROR_GAIN_PER_S`]).
    pub gain_per_s: f64,
    /// Desired slip.
    pub desired_slip: f64,
    /// Direct gain (see [`SLIP_ERROR_DIRECT_GAIN`]).
    pub direct_gain: f64,
    integral: f64,
    command: f64,
    /// The hydraulic lag's discrete gain `1 - exp(-dt / lag)` for the last
    /// `dt` (the simulator calls with a fixed step: one `exp` per run).
    lag_gain: (f64, f64),
}

/// Maximum brake torque of one main wheel, N m. Estimated: enough to lock
/// the wheel on dry pavement at the thesis's gear reaction
/// (0.909 * 28537.7 N * 0.279 m ~ 7.2 kN m) with margin.
pub const DEFAULT_MAX_BRAKE_TORQUE_NM: f64 = 12_000.0;

impl Default for Antiskid {
    fn default() -> Self {
        Self {
            max_brake_torque_nm: DEFAULT_MAX_BRAKE_TORQUE_NM,
            gain_per_s: SLIP_ERROR_GAIN_PER_S,
            desired_slip: DESIRED_SLIP,
            direct_gain: SLIP_ERROR_DIRECT_GAIN,
            integral: 0.0,
            command: 0.0,
            lag_gain: (0.0, 0.0),
        }
    }
}

impl Antiskid {
    /// Antiskid with the given brake torque capacity and default gains.
    pub fn new(max_brake_torque_nm: f64) -> Result<Self, InvalidParameter> {
        if !max_brake_torque_nm.is_finite() || max_brake_torque_nm <= 0.0 {
            return Err(InvalidParameter {
                field: "max_brake_torque_nm",
                value: max_brake_torque_nm,
                reason: "must be finite and > 0",
            });
        }
        Ok(Self {
            max_brake_torque_nm,
            ..Self::default()
        })
    }

    /// Current internal (antiskid-modulated) command.
    pub fn command(&self) -> f64 {
        self.command
    }

    /// Advances the controller by `dt_s`. Non-finite inputs are treated as
    /// "no braking" / "stopped" so the output is always a valid command.
    pub fn update(&mut self, dt_s: f64, inputs: AntiskidInputs) -> AntiskidOutput {
        let dt = if dt_s.is_finite() { dt_s.max(0.0) } else { 0.0 };
        let pilot = if inputs.brake_command.is_finite() {
            inputs.brake_command.clamp(0.0, 1.0)
        } else {
            0.0
        };
        let speed = if inputs.ground_speed_mps.is_finite() {
            inputs.ground_speed_mps
        } else {
            0.0
        };
        let (command, active) = if pilot <= 0.0 {
            self.command = 0.0;
            self.integral = 0.0;
            (0.0, false)
        } else if speed <= ANTISKID_MIN_SPEED_MPS {
            // Keep the loop state consistent with what is applied.
            self.command = LOW_SPEED_BRAKE_FRACTION * pilot;
            self.integral = self.command;
            (self.command, false)
        } else {
            let slip = if inputs.wheel_slip.is_finite() {
                inputs.wheel_slip.clamp(0.0, 1.0)
            } else {
                1.0 // unknown slip: release, the safe direction
            };
            let error = self.desired_slip - slip;
            // Pressure level integrates the slip error (anti-windup clamp).
            self.integral = (self.integral + self.gain_per_s * error * dt).clamp(0.0, pilot);
            let demand = (self.integral + self.direct_gain * error).clamp(0.0, pilot);
            // First-order hydraulic lag (exact discretisation: stable for any dt).
            if self.lag_gain.0 != dt {
                self.lag_gain = (dt, 1.0 - (-dt / HYDRAULIC_LAG_S).exp());
            }
            let a = self.lag_gain.1;
            self.command = (self.command + a * (demand - self.command)).clamp(0.0, pilot);
            (self.command, true)
        };
        AntiskidOutput {
            brake_command: command,
            brake_torque_nm: command * self.max_brake_torque_nm,
            active,
        }
    }
}

/// Inputs of the wheel spin equation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelLoads {
    /// Aircraft ground speed at the axle, m/s (>= 0).
    pub ground_speed_mps: f64,
    /// Vertical load on the tyre, N (<= 0: airborne).
    pub load_n: f64,
    /// Braking friction coefficient at the contact patch.
    pub friction_coefficient: f64,
    /// Rolling-resistance coefficient.
    pub rolling_coefficient: f64,
    /// Brake torque magnitude, N m (>= 0).
    pub brake_torque_nm: f64,
}

/// One wheel/tyre spinning about its axle.
///
/// `I domega/dt = mu F_z R - T_brake - mu_r F_z R` with `omega >= 0`
/// (forward rolling). Friction spins the wheel up; the brake and the
/// rolling resistance slow it. A brake is a friction device, so it can stop
/// the wheel but never reverse it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wheel {
    /// Rolling radius, m.
    pub radius_m: f64,
    /// Polar moment of inertia, kg m^2.
    pub inertia_kg_m2: f64,
    /// Angular speed, rad/s (>= 0).
    pub angular_speed_radps: f64,
}

/// Rotating mass of one main wheel + tyre + brake rotors, kg. Estimated
/// (tyre ~12 kg, wheel halves and rotors ~23 kg for this size).
pub const MAIN_WHEEL_MASS_KG: f64 = 35.0;

impl Wheel {
    /// Solid disc of constant density (the thesis's upper bound on inertia):
    /// `I = m R^2 / 2`.
    pub fn solid_disc(tyre: &Tyre, mass_kg: f64) -> Result<Self, InvalidParameter> {
        tyre.validate()?;
        if !mass_kg.is_finite() || mass_kg <= 0.0 {
            return Err(InvalidParameter {
                field: "mass_kg",
                value: mass_kg,
                reason: "must be finite and > 0",
            });
        }
        let r = tyre.radius_m();
        Ok(Self {
            radius_m: r,
            inertia_kg_m2: 0.5 * mass_kg * r * r,
            angular_speed_radps: 0.0,
        })
    }

    /// Free-rolling angular speed at `ground_speed_mps`.
    pub fn free_rolling_radps(&self, ground_speed_mps: f64) -> f64 {
        ground_speed_mps.max(0.0) / self.radius_m
    }

    /// Slip ratio with the thesis's floor: in [`SLIP_FLOOR`, 1] while
    /// moving, 0 once stopped.
    pub fn slip_ratio(&self, ground_speed_mps: f64) -> f64 {
        if ground_speed_mps.is_nan() || ground_speed_mps <= STOPPED_SPEED_MPS {
            return 0.0;
        }
        let v_wheel = self.angular_speed_radps * self.radius_m;
        ((ground_speed_mps - v_wheel) / ground_speed_mps).clamp(SLIP_FLOOR, 1.0)
    }

    /// `domega/dt`, rad/s^2, with the brake unable to reverse the wheel.
    pub fn derivative(&self, loads: &WheelLoads) -> f64 {
        let fz = loads.load_n.max(0.0);
        let friction_torque = loads.friction_coefficient.max(0.0) * fz * self.radius_m;
        let rolling_torque = loads.rolling_coefficient.max(0.0) * fz * self.radius_m;
        let brake = loads.brake_torque_nm.max(0.0);
        let net = friction_torque - brake - rolling_torque;
        if self.angular_speed_radps <= 0.0 && net < 0.0 {
            0.0
        } else {
            net / self.inertia_kg_m2
        }
    }

    /// Advances by `dt_s` with `mu_of_slip` giving the braking coefficient
    /// for a slip ratio. Internally sub-steps so explicit Euler stays stable
    /// for the stiff spin-up (slope of mu(slip) up to ~10 mu_ref): the
    /// number of sub-steps is a deterministic function of the inputs.
    /// After each sub-step omega is clamped to [0, V (1 - SLIP_FLOOR) / R].
    pub fn step<F: Fn(f64) -> f64>(
        &mut self,
        dt_s: f64,
        ground_speed_mps: f64,
        load_n: f64,
        rolling_coefficient: f64,
        brake_torque_nm: f64,
        mu_of_slip: F,
    ) {
        if !dt_s.is_finite() || dt_s <= 0.0 || !ground_speed_mps.is_finite() {
            return;
        }
        let v = ground_speed_mps.max(0.0);
        let fz = if load_n.is_finite() { load_n.max(0.0) } else { 0.0 };
        // |d(domega/dt)/domega| <= k mu' Fz R^2 / (I V); keep h * that <= 0.5.
        const MAX_SLOPE: f64 = 15.0;
        let stiffness = MAX_SLOPE * fz * self.radius_m * self.radius_m / (self.inertia_kg_m2 * v.max(0.5));
        let n = ((dt_s * stiffness / 0.5).ceil() as usize).clamp(1, 1000);
        let h = dt_s / n as f64;
        let omega_max = v * (1.0 - SLIP_FLOOR) / self.radius_m;
        for _ in 0..n {
            let slip = self.slip_ratio(v);
            let loads = WheelLoads {
                ground_speed_mps: v,
                load_n: fz,
                friction_coefficient: if v > STOPPED_SPEED_MPS {
                    mu_of_slip(slip)
                } else {
                    0.0
                },
                rolling_coefficient,
                brake_torque_nm,
            };
            let w = self.angular_speed_radps + h * self.derivative(&loads);
            self.angular_speed_radps = w.clamp(0.0, omega_max.max(0.0));
        }
    }
}
