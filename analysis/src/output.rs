//! Output directories and the JSON summary.

use crate::AnalysisError;
use serde::Serialize;
use std::path::{Path, PathBuf};

/// Create `dir` (and its parents).
pub fn ensure_dir(dir: &Path) -> Result<(), AnalysisError> {
    std::fs::create_dir_all(dir).map_err(|e| AnalysisError::io(dir, e))
}

/// Write `value` as pretty JSON to `DIR/summary.json`.
pub fn write_json<T: Serialize>(dir: &Path, value: &T) -> Result<PathBuf, AnalysisError> {
    let path = dir.join("summary.json");
    let text = serde_json::to_string_pretty(value).map_err(|e| AnalysisError::io(&path, e))?;
    std::fs::write(&path, text + "\n").map_err(|e| AnalysisError::io(&path, e))?;
    Ok(path)
}

/// Serialise NaN as JSON null (serde_json writes non-finite floats as null
/// already; this keeps the intent visible where a mean can be empty).
pub fn finite_or_none(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}

/// What an analysis wrote: every file, its tables and plots (for the report).
#[derive(Clone, Debug, Default)]
pub struct Written {
    pub files: Vec<PathBuf>,
    pub tables: Vec<crate::table::Table>,
    /// (caption, file stem in the analysis directory): STEM.png and STEM.svg.
    pub plots: Vec<(String, String)>,
}
