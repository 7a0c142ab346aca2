//! One-dimensional lookup tables, as JSBSim's `<table>`: breakpoints
//! strictly increasing, linear between them, the end values held outside.

use serde::{Deserialize, Serialize};

/// `y(x)` by linear interpolation over breakpoints `x`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Table1 {
    pub x: Vec<f64>,
    pub y: Vec<f64>,
}

impl Table1 {
    /// A table from breakpoints and values (checked).
    pub fn new(x: Vec<f64>, y: Vec<f64>) -> Result<Self, String> {
        let t = Self { x, y };
        t.validate()?;
        Ok(t)
    }

    /// At least one point, as many values as breakpoints, all finite,
    /// breakpoints strictly increasing.
    pub fn validate(&self) -> Result<(), String> {
        if self.x.is_empty() {
            return Err("table has no breakpoints".into());
        }
        if self.x.len() != self.y.len() {
            return Err(format!(
                "{} breakpoints but {} values",
                self.x.len(),
                self.y.len()
            ));
        }
        if let Some(i) = self.x.iter().chain(&self.y).position(|v| !v.is_finite()) {
            return Err(format!("entry {i} is not finite"));
        }
        if let Some(i) = self.x.windows(2).position(|w| w[1] <= w[0]) {
            return Err(format!(
                "breakpoints must increase strictly: x[{}] = {} then x[{}] = {}",
                i,
                self.x[i],
                i + 1,
                self.x[i + 1]
            ));
        }
        Ok(())
    }

    /// Interpolated value; held at the first and last value outside the range.
    pub fn eval(&self, x: f64) -> f64 {
        let (xs, ys) = (&self.x, &self.y);
        let n = xs.len();
        if x <= xs[0] {
            return ys[0];
        }
        if x >= xs[n - 1] {
            return ys[n - 1];
        }
        // Tables are short (under 16 points): a linear scan beats a bisection.
        let i = xs.iter().position(|&b| b > x).unwrap_or(n - 1);
        let (x0, x1, y0, y1) = (xs[i - 1], xs[i], ys[i - 1], ys[i]);
        y0 + (y1 - y0) * (x - x0) / (x1 - x0)
    }

    /// Slope at `x` (of the segment holding it; zero outside the range).
    pub fn slope(&self, x: f64) -> f64 {
        let (xs, ys) = (&self.x, &self.y);
        let n = xs.len();
        if n < 2 || x < xs[0] || x > xs[n - 1] {
            return 0.0;
        }
        let i = xs.iter().position(|&b| b > x).unwrap_or(n - 1).max(1);
        (ys[i] - ys[i - 1]) / (xs[i] - xs[i - 1])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolates_and_holds_the_ends() {
        let t = Table1::new(vec![0.0, 1.0, 3.0], vec![1.0, 3.0, 2.0]).unwrap();
        assert_eq!(t.eval(-1.0), 1.0);
        assert_eq!(t.eval(0.5), 2.0);
        assert_eq!(t.eval(2.0), 2.5);
        assert_eq!(t.eval(9.0), 2.0);
        assert_eq!(t.slope(0.5), 2.0);
        assert_eq!(t.slope(2.0), -0.5);
    }

    #[test]
    fn rejects_unsorted_or_mismatched_tables() {
        assert!(Table1::new(vec![0.0, 0.0], vec![1.0, 2.0])
            .unwrap_err()
            .contains("x[0]"));
        assert!(Table1::new(vec![0.0, 1.0], vec![1.0])
            .unwrap_err()
            .contains("2 breakpoints"));
        assert!(Table1::new(vec![], vec![]).is_err());
        assert!(Table1::new(vec![0.0], vec![f64::NAN]).is_err());
    }
}
