//! Runway surface descriptions.
//!
//! A surface carries the only runway-dependent inputs of the Balkwill-type
//! model: the reference braking coefficient `mu_ref`, the macro-texture depth
//! and the depth and density of any loose contaminant. Everything else in the
//! friction model (speed, load, tyre size and pressure) belongs to the
//! aircraft. Users can describe their own runways in TOML; unknown keys are
//! rejected so a misspelt field cannot silently fall back to a default.

use serde::{Deserialize, Serialize};

use super::InvalidParameter;

/// Density of liquid water, kg/m^3. Used for the built-in wet surface.
pub const WATER_DENSITY_KG_M3: f64 = 1000.0;

/// Density of the contaminant on the built-in snow/ice surface, kg/m^3.
///
/// Estimated: the thesis's Table 1 lists a "snow/ice" density but its value
/// was lost in extraction. 400 kg/m^3 sits between wet snow (~300-500) and
/// compacted snow (~500); ice itself (917) does not "displace" like a loose
/// layer, so the lower, snow-like figure is the more meaningful drag input.
pub const SNOW_DENSITY_KG_M3: f64 = 400.0;

/// Water depth of the built-in wet surface, m.
///
/// Table 1 prints 5.0800e-4 m (exactly 0.02 in) among the contaminant depths.
/// It is the only printed depth inside the "wet, <= 3 mm" band of the runway
/// condition matrix, so it is assigned to the wet case.
pub const WET_WATER_DEPTH_M: f64 = 5.08e-4;

/// Contaminant depth of the built-in snow/ice surface, m.
///
/// Table 1 also prints 2e-2 m, 4e-3 m and 1.57e-2 m with their assignment
/// lost. 4 mm is taken as a thin compacted-snow/ice layer (just over the
/// 3 mm "contaminated" threshold); the deeper values would describe loose
/// snow or slush, for which users should define their own surface.
pub const SNOW_ICE_DEPTH_M: f64 = 4.0e-3;

/// Macro-texture depth used by all three built-in surfaces, m.
///
/// Table 1 prints "2.34e-3 in" for the macro-texture, i.e. 5.94e-5 m. That is
/// very smooth for a grooved runway (typical 0.5-1.5 mm) but it is what the
/// thesis used. It does not enter the braking coefficient (the thesis found
/// the braking COF to be `mu_ref` times a surface-independent function), so
/// it is carried for users and validated only.
pub const BUILTIN_MACRO_TEXTURE_DEPTH_M: f64 = 2.34e-3 * 0.0254;

/// Largest accepted contaminant depth, m. Beyond ~10 cm the displacement drag
/// form (a thin layer in front of a rolling tyre) is no longer meaningful.
pub const MAX_CONTAMINANT_DEPTH_M: f64 = 0.1;

/// Largest accepted macro-texture depth, m (real pavements: < 3 mm).
pub const MAX_MACRO_TEXTURE_DEPTH_M: f64 = 0.01;

/// Largest accepted contaminant density, kg/m^3 (just above sea water/slush).
pub const MAX_CONTAMINANT_DENSITY_KG_M3: f64 = 1100.0;

/// Largest accepted reference friction coefficient. Dry rubber on textured
/// pavement rarely exceeds ~1.0; 1.5 leaves room for test surfaces.
pub const MAX_MU_REF: f64 = 1.5;

/// A runway surface.
///
/// ```toml
/// name = "grooved-wet"
/// mu_ref = 0.70
/// macro_texture_depth_m = 1.0e-3
/// contaminant_depth_m = 1.0e-3
/// contaminant_density_kg_m3 = 1000.0
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Surface {
    /// Free-form label ("dry", "wet", "snow-ice" for the built-ins).
    pub name: String,
    /// Reference braking friction coefficient: the scale of the whole braking
    /// curve (thesis Table 1: dry 0.909, wet 0.630, snow/ice 0.360).
    pub mu_ref: f64,
    /// Mean macro-texture depth of the pavement, m.
    pub macro_texture_depth_m: f64,
    /// Depth of loose contaminant (water, slush, snow), m. 0 for dry.
    pub contaminant_depth_m: f64,
    /// Density of the contaminant, kg/m^3. Ignored when the depth is 0.
    pub contaminant_density_kg_m3: f64,
}

/// Names accepted by [`Surface::builtin`].
pub const BUILTIN_SURFACE_NAMES: [&str; 3] = ["dry", "wet", "snow-ice"];

impl Surface {
    /// Dry pavement, `mu_ref` = 0.909 (thesis Table 1).
    pub fn dry() -> Self {
        Self {
            name: "dry".to_owned(),
            mu_ref: 0.909,
            macro_texture_depth_m: BUILTIN_MACRO_TEXTURE_DEPTH_M,
            contaminant_depth_m: 0.0,
            contaminant_density_kg_m3: 0.0,
        }
    }

    /// Wet pavement, `mu_ref` = 0.630 (thesis Table 1), 0.5 mm of water.
    pub fn wet() -> Self {
        Self {
            name: "wet".to_owned(),
            mu_ref: 0.630,
            macro_texture_depth_m: BUILTIN_MACRO_TEXTURE_DEPTH_M,
            contaminant_depth_m: WET_WATER_DEPTH_M,
            contaminant_density_kg_m3: WATER_DENSITY_KG_M3,
        }
    }

    /// Snow or ice covered pavement, `mu_ref` = 0.360 (thesis Table 1).
    pub fn snow_ice() -> Self {
        Self {
            name: "snow-ice".to_owned(),
            mu_ref: 0.360,
            macro_texture_depth_m: BUILTIN_MACRO_TEXTURE_DEPTH_M,
            contaminant_depth_m: SNOW_ICE_DEPTH_M,
            contaminant_density_kg_m3: SNOW_DENSITY_KG_M3,
        }
    }

    /// Built-in surface by name: "dry" | "wet" | "snow-ice".
    pub fn builtin(name: &str) -> Result<Self, UnknownSurface> {
        match name {
            "dry" => Ok(Self::dry()),
            "wet" => Ok(Self::wet()),
            "snow-ice" => Ok(Self::snow_ice()),
            other => Err(UnknownSurface(other.to_owned())),
        }
    }

    /// Checks every field; the error names the first offending field.
    pub fn validate(&self) -> Result<(), InvalidParameter> {
        if self.name.trim().is_empty() {
            return Err(InvalidParameter::new("name", f64::NAN, "must not be empty"));
        }
        if !self.mu_ref.is_finite() || self.mu_ref <= 0.0 || self.mu_ref > MAX_MU_REF {
            return Err(InvalidParameter::new(
                "mu_ref",
                self.mu_ref,
                "must satisfy 0 < mu_ref <= 1.5",
            ));
        }
        check_range(
            "macro_texture_depth_m",
            self.macro_texture_depth_m,
            0.0,
            MAX_MACRO_TEXTURE_DEPTH_M,
        )?;
        check_range(
            "contaminant_depth_m",
            self.contaminant_depth_m,
            0.0,
            MAX_CONTAMINANT_DEPTH_M,
        )?;
        check_range(
            "contaminant_density_kg_m3",
            self.contaminant_density_kg_m3,
            0.0,
            MAX_CONTAMINANT_DENSITY_KG_M3,
        )?;
        if self.contaminant_depth_m > 0.0 && self.contaminant_density_kg_m3 <= 0.0 {
            return Err(InvalidParameter::new(
                "contaminant_density_kg_m3",
                self.contaminant_density_kg_m3,
                "must be > 0 when contaminant_depth_m > 0",
            ));
        }
        Ok(())
    }

    /// Returns the surface if it is valid (convenient after deserialising).
    pub fn validated(self) -> Result<Self, InvalidParameter> {
        self.validate()?;
        Ok(self)
    }
}

fn check_range(field: &'static str, value: f64, lo: f64, hi: f64) -> Result<(), InvalidParameter> {
    if !value.is_finite() || value < lo || value > hi {
        return Err(InvalidParameter::new(
            field,
            value,
            "is out of range (must be finite, non-negative and below the model limit)",
        ));
    }
    Ok(())
}

/// A surface name that is not one of [`BUILTIN_SURFACE_NAMES`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct UnknownSurface(pub String);

impl std::fmt::Display for UnknownSurface {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "unknown surface {:?}; built-in surfaces are \"dry\", \"wet\", \"snow-ice\"",
            self.0
        )
    }
}

impl std::error::Error for UnknownSurface {}
