//! The simulator's own atmosphere: the troposphere of the U.S. Standard
//! Atmosphere 1976 written from its defining constants (universal gas
//! constant and molar mass of air), with a temperature offset for a
//! non-standard day and the hydrostatic pressure change with height above
//! the field. The estimator has its own ISA density from pressure altitude
//! and OAT (`estimator::atmosphere`); the truth computes pressure where the
//! aircraft is and reports the pressure altitude an altimeter would read.

use estimator::G0_MPS2;

/// Universal gas constant (J/(mol K)), USSA 1976 value.
pub const UNIVERSAL_GAS_CONSTANT_J_PER_MOL_K: f64 = 8.314_32;
/// Mean molar mass of dry air (kg/mol), USSA 1976.
pub const MOLAR_MASS_AIR_KG_PER_MOL: f64 = 0.028_964_4;
/// Specific gas constant of dry air, from the two above (J/(kg K)).
pub const R_AIR_J_PER_KG_K: f64 = UNIVERSAL_GAS_CONSTANT_J_PER_MOL_K / MOLAR_MASS_AIR_KG_PER_MOL;
/// Ratio of specific heats of air.
pub const GAMMA_AIR: f64 = 1.4;
/// Sea-level standard pressure (Pa) and temperature (K).
pub const SEA_LEVEL_PRESSURE_PA: f64 = 101_325.0;
pub const SEA_LEVEL_TEMPERATURE_K: f64 = 288.15;
/// Tropospheric lapse rate (K/m, temperature falls with height).
pub const LAPSE_RATE_K_PER_M: f64 = 0.0065;
/// Sea-level standard density, for density ratios (kg/m^3).
pub const SEA_LEVEL_DENSITY_KG_M3: f64 = SEA_LEVEL_PRESSURE_PA / (R_AIR_J_PER_KG_K * SEA_LEVEL_TEMPERATURE_K);
/// Hydrostatic exponent g0 / (R L).
const HYDROSTATIC_EXPONENT: f64 = G0_MPS2 / (R_AIR_J_PER_KG_K * LAPSE_RATE_K_PER_M);

/// Air at one point.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AirState {
    pub pressure_pa: f64,
    pub temperature_k: f64,
    pub density_kg_m3: f64,
    pub speed_of_sound_mps: f64,
}

/// The atmosphere over one field: its pressure altitude fixes the field's
/// static pressure (by definition of pressure altitude), its outside air
/// temperature the day; above the field temperature falls at the standard
/// lapse rate and pressure follows hydrostatically.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Atmosphere {
    field_pressure_pa: f64,
    field_temperature_k: f64,
    /// `(field_pressure_pa / SEA_LEVEL_PRESSURE_PA)^(1 / HYDROSTATIC_EXPONENT)`,
    /// for [`Self::pressure_altitude_of`].
    field_pressure_root: f64,
}

/// Standard-atmosphere pressure at a pressure altitude.
pub fn standard_pressure_pa(pressure_altitude_m: f64) -> f64 {
    SEA_LEVEL_PRESSURE_PA
        * (1.0 - LAPSE_RATE_K_PER_M * pressure_altitude_m / SEA_LEVEL_TEMPERATURE_K)
            .powf(HYDROSTATIC_EXPONENT)
}

/// Pressure altitude of a static pressure (inverse of [`standard_pressure_pa`]).
pub fn pressure_altitude_m(pressure_pa: f64) -> f64 {
    SEA_LEVEL_TEMPERATURE_K / LAPSE_RATE_K_PER_M
        * (1.0 - (pressure_pa / SEA_LEVEL_PRESSURE_PA).powf(1.0 / HYDROSTATIC_EXPONENT))
}

impl Atmosphere {
    pub fn new(field_pressure_altitude_m: f64, field_temperature_k: f64) -> Self {
        let field_pressure_pa = standard_pressure_pa(field_pressure_altitude_m);
        Self {
            field_pressure_pa,
            field_temperature_k,
            field_pressure_root: (field_pressure_pa / SEA_LEVEL_PRESSURE_PA).powf(1.0 / HYDROSTATIC_EXPONENT),
        }
    }

    /// Air at `height_m` above the field.
    pub fn at_height(&self, height_m: f64) -> AirState {
        let t = self.field_temperature_k - LAPSE_RATE_K_PER_M * height_m;
        let p = self.field_pressure_pa * (t / self.field_temperature_k).powf(HYDROSTATIC_EXPONENT);
        AirState {
            pressure_pa: p,
            temperature_k: t,
            density_kg_m3: p / (R_AIR_J_PER_KG_K * t),
            speed_of_sound_mps: (GAMMA_AIR * R_AIR_J_PER_KG_K * t).sqrt(),
        }
    }

    /// Altitude a standard altimeter (1013.25 hPa) reads at `height_m` above the field.
    pub fn pressure_altitude_at(&self, height_m: f64) -> f64 {
        pressure_altitude_m(self.at_height(height_m).pressure_pa)
    }

    /// [`pressure_altitude_m`] of `air`, a state [`Self::at_height`] gave,
    /// without a `pow`: there `p = p_f (T / T_f)^n`, so
    /// `(p / p0)^(1/n) = (p_f / p0)^(1/n) T / T_f`, the field's root taken
    /// once (the same altitude to rounding: 1e-9 m in the test below).
    pub fn pressure_altitude_of(&self, air: &AirState) -> f64 {
        SEA_LEVEL_TEMPERATURE_K / LAPSE_RATE_K_PER_M
            * (1.0 - self.field_pressure_root * (air.temperature_k / self.field_temperature_k))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn standard_day_matches_the_published_tables() {
        // USSA 1976: sea level 1.2250 kg/m^3, 340.29 m/s; 1524 m: 84 307 Pa, 1.0556 kg/m^3.
        let a = Atmosphere::new(0.0, SEA_LEVEL_TEMPERATURE_K);
        let s = a.at_height(0.0);
        assert!((s.density_kg_m3 - 1.2250).abs() < 2e-4, "{}", s.density_kg_m3);
        assert!((s.speed_of_sound_mps - 340.29).abs() < 0.02);
        let h = a.at_height(1524.0);
        assert!((h.pressure_pa - 84_307.0).abs() < 20.0, "{}", h.pressure_pa);
        assert!((h.density_kg_m3 - 1.0556).abs() < 5e-4);
        assert!((a.pressure_altitude_at(1524.0) - 1524.0).abs() < 1e-6);
    }

    #[test]
    fn pressure_altitude_of_a_state_is_that_of_its_pressure() {
        for (field_pa_m, oat_k) in [(0.0, 288.15), (400.0, 250.0), (1600.0, 310.0)] {
            let a = Atmosphere::new(field_pa_m, oat_k);
            for h in [-2.0, 0.0, 3.5, 120.0, 1500.0] {
                let s = a.at_height(h);
                let d = a.pressure_altitude_of(&s) - pressure_altitude_m(s.pressure_pa);
                assert!(
                    d.abs() < 1e-9,
                    "field {field_pa_m} m, {oat_k} K, height {h} m: {d}"
                );
            }
            // Another day's state reads differently: the identity is this profile's.
            let other = Atmosphere::new(field_pa_m + 300.0, oat_k).at_height(0.0);
            assert!((a.pressure_altitude_of(&other) - pressure_altitude_m(other.pressure_pa)).abs() > 1.0);
        }
    }

    #[test]
    fn on_a_cold_day_the_altimeter_over_reads_the_height_above_the_field() {
        // Colder air is denser, so pressure falls faster with height: 120 m
        // above a field at ISA-30 K the pressure altitude has risen by more.
        let a = Atmosphere::new(400.0, 288.15 - 0.0065 * 400.0 - 30.0);
        let rise = a.pressure_altitude_at(120.0) - a.pressure_altitude_at(0.0);
        assert!(rise > 120.0 * 1.08 && rise < 120.0 * 1.14, "{rise}");
    }
}
