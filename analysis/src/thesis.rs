//! The thesis's own figures, from one file in the repository
//! (`data/reference/thesis-figures.toml`, compiled in; another file can be
//! given). Every figure carries its table or page, and is printed labelled
//! as the thesis's beside ours.

use crate::table::sig;
use crate::AnalysisError;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The repository's thesis-figures file, compiled in.
pub const DEFAULT_FILE: &str = include_str!("../../data/reference/thesis-figures.toml");

/// One figure of the thesis.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Figure {
    pub id: String,
    pub quantity: String,
    pub value: f64,
    /// "=", "about", "below" or "at least".
    pub relation: String,
    /// Section, table or figure, and page.
    pub source: String,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ThesisFigures {
    pub figure: Vec<Figure>,
}

const RELATIONS: [&str; 4] = ["=", "about", "below", "at least"];

impl ThesisFigures {
    pub fn from_toml_str(text: &str, origin: &str) -> Result<Self, AnalysisError> {
        let f: Self = toml::from_str(text).map_err(|e| AnalysisError::Io {
            path: origin.to_string(),
            message: e.to_string().trim_end().to_string(),
        })?;
        for (i, fig) in f.figure.iter().enumerate() {
            let bad = |m: String| AnalysisError::Io {
                path: origin.to_string(),
                message: format!("figure {} (`{}`): {m}", i + 1, fig.id),
            };
            if !RELATIONS.contains(&fig.relation.as_str()) {
                return Err(bad(format!(
                    "relation `{}` is not one of {RELATIONS:?}",
                    fig.relation
                )));
            }
            if !fig.value.is_finite() {
                return Err(bad("value must be finite".into()));
            }
            if f.figure[..i].iter().any(|g| g.id == fig.id) {
                return Err(bad("id given twice".into()));
            }
        }
        Ok(f)
    }

    /// The repository's file (compiled in).
    pub fn builtin() -> Self {
        Self::from_toml_str(DEFAULT_FILE, "data/reference/thesis-figures.toml")
            .expect("the compiled-in thesis-figures file is checked by the tests")
    }

    pub fn from_file(path: &Path) -> Result<Self, AnalysisError> {
        let text = std::fs::read_to_string(path).map_err(|e| AnalysisError::io(path, e))?;
        Self::from_toml_str(&text, &path.display().to_string())
    }

    pub fn get(&self, id: &str) -> Option<&Figure> {
        self.figure.iter().find(|f| f.id == id)
    }

    /// "0.56276 (thesis, section ...)" or "n/a (not in the thesis)" for a
    /// table cell; `as_percent` shows a fraction as a percentage.
    pub fn cell(&self, id: &str, as_percent: bool) -> String {
        match self.get(id) {
            Some(f) => f.label(as_percent),
            None => "-".into(),
        }
    }
}

/// "2.00000" -> "2", "0.562760" -> "0.56276": the figure as the thesis prints it.
fn trim_zeros(s: String) -> String {
    if s.contains('.') && !s.contains('e') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

impl Figure {
    /// The value with its relation, labelled as the thesis's.
    pub fn label(&self, as_percent: bool) -> String {
        let v = if as_percent {
            format!("{} %", trim_zeros(sig(100.0 * self.value, 6)))
        } else {
            trim_zeros(sig(self.value, 6))
        };
        let rel = match self.relation.as_str() {
            "=" => String::new(),
            r => format!("{r} "),
        };
        format!("{rel}{v} (thesis, {})", self.source)
    }
}
