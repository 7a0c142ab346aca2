//! The truth's engines and the deployment dynamics of spoilers and reversers.
//!
//! Net thrust of a turbofan at a spool state `n` (0 = idle, 1 = maximum):
//! `T = sigma^k [T_idle L_idle(M) + n (T_max L_max(M) - T_idle L_idle(M))]`,
//! with the density ratio `sigma`, an exponent `k` (about 0.7 for a
//! high-bypass fan) and Mach lapse tables. Idle thrust falls steeply with
//! speed: the fan's gross thrust barely changes while the ram drag of the
//! intake flow grows with airspeed. The spool follows the throttle as a
//! first-order lag (the acceleration schedule of the fuel control), and the
//! reverser doors move at a finite rate; with the doors open the engine
//! delivers `-efficiency * T` (the cascade turns the fan stream forward).
//!
//! These are discrete-time states updated by the controls at the step rate
//! (their time constants are seconds, the step milliseconds).

use super::table::Table1;
use serde::{Deserialize, Serialize};

/// One engine of the truth aircraft.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EngineSpec {
    pub name: String,
    /// Thrust application point relative to the geometry reference point, body axes.
    pub position_m: [f64; 3],
    /// Thrust-line incidence, positive nose-up (thrust toward body -z).
    pub incidence_rad: f64,
    #[serde(default)]
    pub toe_rad: f64,
    /// Sea-level static thrust at maximum and at idle.
    pub max_thrust_n: f64,
    pub idle_thrust_n: f64,
    /// Fraction of static idle / maximum thrust left at a Mach number.
    pub idle_lapse_mach: Table1,
    pub max_lapse_mach: Table1,
    pub density_exponent: f64,
    pub spool_time_constant_s: f64,
    /// Reverse thrust as a fraction of forward at the same spool state (0: no reverser).
    #[serde(default)]
    pub reverse_efficiency: f64,
    /// Time for the reverser doors to travel fully.
    #[serde(default)]
    pub reverser_transit_s: f64,
}

impl EngineSpec {
    pub fn has_reverser(&self) -> bool {
        self.reverse_efficiency > 0.0
    }

    /// Forward net thrust at spool state `spool` (0..1), Mach and density ratio.
    pub fn forward_thrust_n(&self, spool: f64, mach: f64, density_ratio: f64) -> f64 {
        self.forward_thrust_with_density_lapse(spool, mach, self.density_lapse(density_ratio))
    }

    /// The density part of the thrust lapse, `sigma^n` (the same for
    /// engines of the same exponent at the same density).
    pub fn density_lapse(&self, density_ratio: f64) -> f64 {
        density_ratio.max(0.0).powf(self.density_exponent)
    }

    /// [`Self::forward_thrust_n`] with [`Self::density_lapse`] evaluated already.
    pub fn forward_thrust_with_density_lapse(&self, spool: f64, mach: f64, density_lapse: f64) -> f64 {
        Self::forward_thrust_from(spool, density_lapse, self.thrust_range_at_mach(mach))
    }

    /// Idle and maximum forward thrust at `mach`, before the density lapse
    /// (the Mach lapse tables looked up).
    pub fn thrust_range_at_mach(&self, mach: f64) -> (f64, f64) {
        (
            self.idle_thrust_n * self.idle_lapse_mach.eval(mach),
            self.max_thrust_n * self.max_lapse_mach.eval(mach),
        )
    }

    /// Forward thrust from [`Self::thrust_range_at_mach`] and [`Self::density_lapse`].
    pub fn forward_thrust_from(spool: f64, density_lapse: f64, (idle, max): (f64, f64)) -> f64 {
        density_lapse * (idle + spool.clamp(0.0, 1.0) * (max - idle))
    }

    /// Same [`Self::thrust_range_at_mach`] at every Mach (engines of one type).
    pub fn same_thrust_range(&self, other: &Self) -> bool {
        self.idle_thrust_n.to_bits() == other.idle_thrust_n.to_bits()
            && self.max_thrust_n.to_bits() == other.max_thrust_n.to_bits()
            && self.idle_lapse_mach == other.idle_lapse_mach
            && self.max_lapse_mach == other.max_lapse_mach
    }

    /// Unit thrust direction in body axes.
    pub fn direction(&self) -> [f64; 3] {
        let (i, t) = (self.incidence_rad, self.toe_rad);
        [i.cos() * t.cos(), t.sin() * i.cos(), -i.sin()]
    }
}

/// A position that moves toward its command at a bounded rate (full travel
/// 0..1 in `transit_s`; instantaneous when `transit_s` is 0).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RateLimited {
    pub position: f64,
}

impl RateLimited {
    pub fn update(&mut self, command: f64, transit_s: f64, dt: f64) {
        let target = command.clamp(0.0, 1.0);
        if transit_s <= 0.0 {
            self.position = target;
            return;
        }
        let max_move = dt / transit_s;
        self.position += (target - self.position).clamp(-max_move, max_move);
    }
}

/// State of one engine: spool and reverser doors.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EngineState {
    /// 0 at idle, 1 at maximum.
    pub spool: f64,
    pub reverser: RateLimited,
}

impl EngineState {
    /// Advance by `dt` toward `throttle` (0..1) with the reverser commanded
    /// open (`reverse`). The exact solution of the first-order lag over the
    /// step, so any step size is stable.
    pub fn update(&mut self, spec: &EngineSpec, throttle: f64, reverse: bool, dt: f64) {
        self.update_with_spool_factor(spec, throttle, reverse, dt, Self::spool_factor(spec, dt));
    }

    /// The spool lag's step factor `1 - exp(-dt / tau)`.
    pub fn spool_factor(spec: &EngineSpec, dt: f64) -> f64 {
        1.0 - (-dt / spec.spool_time_constant_s).exp()
    }

    /// [`Self::update`] with [`Self::spool_factor`] evaluated already (a
    /// fixed-step caller computes it once).
    pub fn update_with_spool_factor(
        &mut self,
        spec: &EngineSpec,
        throttle: f64,
        reverse: bool,
        dt: f64,
        k: f64,
    ) {
        self.spool += k * (throttle.clamp(0.0, 1.0) - self.spool);
        let doors = if reverse && spec.has_reverser() { 1.0 } else { 0.0 };
        self.reverser.update(doors, spec.reverser_transit_s, dt);
    }

    /// Net thrust along the thrust line (negative in reverse).
    pub fn net_thrust_n(&self, spec: &EngineSpec, mach: f64, density_ratio: f64) -> f64 {
        self.net_thrust_with_density_lapse(spec, mach, spec.density_lapse(density_ratio))
    }

    /// [`Self::net_thrust_n`] with [`EngineSpec::density_lapse`] evaluated already.
    pub fn net_thrust_with_density_lapse(&self, spec: &EngineSpec, mach: f64, density_lapse: f64) -> f64 {
        self.net_thrust_from(spec, density_lapse, spec.thrust_range_at_mach(mach))
    }

    /// [`Self::net_thrust_with_density_lapse`] with the Mach lapse looked up
    /// already ([`EngineSpec::thrust_range_at_mach`]).
    pub fn net_thrust_from(&self, spec: &EngineSpec, density_lapse: f64, range: (f64, f64)) -> f64 {
        let fwd = EngineSpec::forward_thrust_from(self.spool, density_lapse, range);
        let d = self.reverser.position;
        fwd * ((1.0 - d) - d * spec.reverse_efficiency)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn engine() -> EngineSpec {
        EngineSpec {
            name: "e".into(),
            position_m: [0.0; 3],
            incidence_rad: 0.0,
            toe_rad: 0.0,
            max_thrust_n: 10_000.0,
            idle_thrust_n: 1000.0,
            idle_lapse_mach: Table1::new(vec![0.0, 0.2], vec![1.0, 0.5]).unwrap(),
            max_lapse_mach: Table1::new(vec![0.0, 0.2], vec![1.0, 0.9]).unwrap(),
            density_exponent: 0.7,
            spool_time_constant_s: 1.0,
            reverse_efficiency: 0.4,
            reverser_transit_s: 2.0,
        }
    }

    #[test]
    fn idle_thrust_lapses_with_mach_and_density() {
        let e = engine();
        assert_eq!(e.forward_thrust_n(0.0, 0.0, 1.0), 1000.0);
        assert!((e.forward_thrust_n(0.0, 0.1, 1.0) - 750.0).abs() < 1e-9);
        assert!((e.forward_thrust_n(1.0, 0.2, 0.8) - 9000.0 * 0.8f64.powf(0.7)).abs() < 1e-6);
    }

    #[test]
    fn spool_lags_and_reverser_doors_move_at_their_rate() {
        let e = engine();
        let mut s = EngineState::default();
        // One time constant at 1 ms steps: 63.2 % of the way.
        for _ in 0..1000 {
            s.update(&e, 1.0, true, 1e-3);
        }
        assert!((s.spool - (1.0 - (-1.0f64).exp())).abs() < 1e-9);
        assert!((s.reverser.position - 0.5).abs() < 1e-9);
        for _ in 0..1000 {
            s.update(&e, 1.0, true, 1e-3);
        }
        assert!((s.reverser.position - 1.0).abs() < 1e-12);
        let t = s.net_thrust_n(&e, 0.0, 1.0);
        assert!((t + 0.4 * e.forward_thrust_n(s.spool, 0.0, 1.0)).abs() < 1e-9);
        // An engine without a reverser never opens its doors.
        let mut plain = EngineState::default();
        plain.update(
            &EngineSpec {
                reverse_efficiency: 0.0,
                ..e
            },
            0.0,
            true,
            1.0,
        );
        assert_eq!(plain.reverser.position, 0.0);
    }
}
