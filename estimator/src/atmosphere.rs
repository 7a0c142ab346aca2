//! Air density from what the recorder gives: pressure altitude and outside air
//! temperature. Pressure altitude fixes static pressure through the ISA
//! pressure law by definition; the measured temperature then gives density
//! through the gas law, which is more accurate on a non-standard day than the
//! ISA density at that altitude.

/// ISA sea-level pressure (Pa).
pub const P0_PA: f64 = 101_325.0;
/// ISA sea-level temperature (K).
pub const T0_K: f64 = 288.15;
/// Specific gas constant of dry air (J/(kg K)).
pub const R_AIR: f64 = 287.052_87;
/// ISA tropospheric lapse rate (K/m).
pub const LAPSE_K_PER_M: f64 = 0.006_5;
/// Exponent g0 / (R L) of the ISA pressure law.
const PRESSURE_EXPONENT: f64 = crate::G0_MPS2 / (R_AIR * LAPSE_K_PER_M);

/// Static pressure at a pressure altitude (troposphere, below 11 km).
pub fn static_pressure_pa(pressure_altitude_m: f64) -> f64 {
    P0_PA * (1.0 - LAPSE_K_PER_M * pressure_altitude_m / T0_K).powf(PRESSURE_EXPONENT)
}

/// ISA temperature at a pressure altitude.
pub fn isa_temperature_k(pressure_altitude_m: f64) -> f64 {
    T0_K - LAPSE_K_PER_M * pressure_altitude_m
}

/// Density from pressure altitude and outside air temperature.
pub fn air_density_kg_m3(pressure_altitude_m: f64, outside_air_temperature_k: f64) -> f64 {
    static_pressure_pa(pressure_altitude_m) / (R_AIR * outside_air_temperature_k)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sea_level_isa_density() {
        // ISA sea level: 1.225 kg/m^3.
        assert!((air_density_kg_m3(0.0, T0_K) - 1.225).abs() < 5e-4);
    }

    #[test]
    fn isa_at_5000_ft() {
        // ISA tables: 1524 m, 84 307 Pa, 278.24 K, 1.0556 kg/m^3.
        let h = 1524.0;
        assert!((static_pressure_pa(h) - 84_307.0).abs() < 20.0);
        assert!((air_density_kg_m3(h, isa_temperature_k(h)) - 1.0556).abs() < 5e-4);
    }
}
