//! A table written twice: CSV (for tools) and Markdown (for the report),
//! from the same formatted cells so the two never disagree.

use crate::AnalysisError;
use std::path::{Path, PathBuf};

#[derive(Clone, Debug, Default, PartialEq)]
pub struct Table {
    pub title: String,
    pub header: Vec<String>,
    pub rows: Vec<Vec<String>>,
}

/// A number with `digits` significant digits; "n/a" for NaN, scientific
/// below 1e-3, "0" below 1e-12 (round-off of an exact zero).
pub fn sig(v: f64, digits: usize) -> String {
    if !v.is_finite() {
        return "n/a".into();
    }
    if v.abs() < 1e-12 {
        return "0".into();
    }
    if v.abs() < 1e-3 {
        return format!("{:.*e}", digits.saturating_sub(1), v);
    }
    let mag = v.abs().log10().floor() as i64;
    let decimals = (digits as i64 - 1 - mag).max(0) as usize;
    format!("{v:.decimals$}")
}

/// A fraction as a percentage with `decimals` decimals and its sign.
pub fn pct(fraction: f64, decimals: usize) -> String {
    if !fraction.is_finite() {
        return "n/a".into();
    }
    format!("{:+.decimals$} %", 100.0 * fraction)
}

impl Table {
    pub fn new(title: impl Into<String>, header: &[&str]) -> Self {
        Self {
            title: title.into(),
            header: header.iter().map(|s| s.to_string()).collect(),
            rows: Vec::new(),
        }
    }

    pub fn push(&mut self, row: Vec<String>) {
        debug_assert_eq!(row.len(), self.header.len(), "row width of table {}", self.title);
        self.rows.push(row);
    }

    /// GitHub-flavoured Markdown, pipes in cells escaped.
    pub fn markdown(&self) -> String {
        let esc = |s: &String| s.replace('|', "\\|");
        let mut out = String::new();
        out.push_str(&format!(
            "| {} |\n",
            self.header.iter().map(esc).collect::<Vec<_>>().join(" | ")
        ));
        out.push_str(&format!("|{}\n", "---|".repeat(self.header.len())));
        for r in &self.rows {
            out.push_str(&format!(
                "| {} |\n",
                r.iter().map(esc).collect::<Vec<_>>().join(" | ")
            ));
        }
        out
    }

    /// Write `DIR/STEM.csv` and `DIR/STEM.md` (title as a heading); returns both paths.
    pub fn write(&self, dir: &Path, stem: &str) -> Result<Vec<PathBuf>, AnalysisError> {
        let csv_path = dir.join(format!("{stem}.csv"));
        let mut w = csv::Writer::from_path(&csv_path).map_err(|e| AnalysisError::io(&csv_path, e))?;
        w.write_record(&self.header)
            .map_err(|e| AnalysisError::io(&csv_path, e))?;
        for r in &self.rows {
            w.write_record(r).map_err(|e| AnalysisError::io(&csv_path, e))?;
        }
        w.flush().map_err(|e| AnalysisError::io(&csv_path, e))?;
        let md_path = dir.join(format!("{stem}.md"));
        std::fs::write(&md_path, format!("## {}\n\n{}", self.title, self.markdown()))
            .map_err(|e| AnalysisError::io(&md_path, e))?;
        Ok(vec![csv_path, md_path])
    }
}
