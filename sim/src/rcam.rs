//! Braking-action report: runway condition code (FAA TALPA RCAM / ICAO GRF)
//! from an airplane wheel-braking coefficient.
//!
//! The matrix ties codes to contaminants and pilot-reported braking action;
//! AC 25-32 / AMC 25.1592 give airplane braking coefficients per code. The
//! figures we have are recalled, not checked (public-sources.md: code 4 ~
//! 0.20, 3 ~ 0.16, 2 ~ 0.12-0.13, 1 ~ 0.08-0.10), so the thresholds below are
//! the midpoints between those levels. Code 6 ("dry") is never derived
//! from a coefficient: in the matrix it is an observation of the
//! contaminant, and a friction measurement cannot tell a dry runway from a
//! well-draining wet one, so anything at or above the code-5 level reports
//! code 5, "good". It is a reporting convenience, not a certified mapping:
//! change the table, not the estimator, when better figures are available.

use serde::Serialize;

/// (lower bound of mu_braking, code, braking action).
pub const RCAM_TABLE: [(f64, u8, &str); 6] = [
    (0.22, 5, "good"),
    (0.18, 4, "good to medium"),
    (0.14, 3, "medium"),
    (0.105, 2, "medium to poor"),
    (0.05, 1, "poor"),
    (f64::NEG_INFINITY, 0, "nil"),
];

/// A braking-action report.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct BrakingAction {
    pub rwycc: u8,
    pub braking_action: String,
    pub mu_braking: f64,
    /// Whether the braking was friction-limited (antiskid in control), so
    /// the coefficient measures the runway rather than the pilot's pedal.
    pub friction_limited: bool,
    pub report: String,
}

/// Code and braking action for an airplane braking coefficient.
pub fn code_for(mu_braking: f64) -> (u8, &'static str) {
    for (lo, code, text) in RCAM_TABLE {
        if mu_braking >= lo {
            return (code, text);
        }
    }
    (0, "nil")
}

/// Build the report. `mu_braking` NaN (no valid estimate) gives no code.
pub fn braking_action(mu_braking: f64, friction_limited: bool) -> Option<BrakingAction> {
    if !mu_braking.is_finite() {
        return None;
    }
    let (rwycc, text) = code_for(mu_braking);
    let report = format!(
        "BRAKING ACTION {} (RWYCC {rwycc}), estimated airplane braking coefficient {mu_braking:.2}{}",
        text.to_uppercase(),
        if friction_limited {
            ", friction-limited"
        } else {
            ", NOT friction-limited (lower bound)"
        }
    );
    Some(BrakingAction {
        rwycc,
        braking_action: text.to_string(),
        mu_braking,
        friction_limited,
        report,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_follow_the_recalled_levels() {
        assert_eq!(code_for(0.6).0, 5);
        assert_eq!(code_for(0.30).0, 5);
        assert_eq!(code_for(0.20).0, 4);
        assert_eq!(code_for(0.16).0, 3);
        assert_eq!(code_for(0.12).0, 2);
        assert_eq!(code_for(0.09).0, 1);
        assert_eq!(code_for(0.01).0, 0);
        assert!(braking_action(f64::NAN, true).is_none());
    }
}
