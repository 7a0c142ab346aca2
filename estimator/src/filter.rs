//! Causal, linear-phase smoothing and differentiation for real time.
//!
//! The thesis differentiated filtered Euler angles with a continuous filter
//! offline and noted that real time needs a discrete one whose delay the other
//! signals must share. A recursive low-pass would have a frequency-dependent
//! delay, so no single shift of the other signals keeps them in sync. A
//! symmetric FIR does: a least-squares quadratic fit over the last `N`
//! samples (Savitzky-Golay), evaluated at the window's centre, delays every
//! frequency by exactly `(N - 1) / 2` samples and reproduces value, slope and
//! curvature of any quadratic exactly. Every signal the equilibrium uses goes
//! through the same window, smoothed or merely delayed, so all stay aligned.
//!
//! Fixed-capacity arrays keep the per-sample step free of allocation.

use serde::{Deserialize, Serialize};

/// Longest window supported (samples).
/// 129 frames: a 1 s window up to 128 Hz, 2 s up to 64 Hz.
pub const MAX_WINDOW: usize = 129;

/// Quadratic Savitzky-Golay weights for value, first and second derivative
/// at the centre of an odd window of `n` equally spaced samples.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SavitzkyGolay {
    n: usize,
    dt_s: f64,
    #[serde(with = "serde_arrays")]
    w0: [f64; MAX_WINDOW],
    #[serde(with = "serde_arrays")]
    w1: [f64; MAX_WINDOW],
    #[serde(with = "serde_arrays")]
    w2: [f64; MAX_WINDOW],
}

impl SavitzkyGolay {
    /// `n` must be odd, 3..=MAX_WINDOW; `dt_s` positive.
    pub fn new(n: usize, dt_s: f64) -> Option<Self> {
        if !(3..=MAX_WINDOW).contains(&n) || n.is_multiple_of(2) || !(dt_s.is_finite() && dt_s > 0.0) {
            return None;
        }
        let h = (n / 2) as f64;
        // Moments of k = -h..h.
        let s2 = h * (h + 1.0) * (2.0 * h + 1.0) / 3.0;
        let nn = n as f64;
        let s4: f64 = (0..n).map(|i| (i as f64 - h).powi(4)).sum();
        let mut w0 = [0.0; MAX_WINDOW];
        let mut w1 = [0.0; MAX_WINDOW];
        let mut w2 = [0.0; MAX_WINDOW];
        let det = nn * s4 - s2 * s2;
        for i in 0..n {
            // Index 0 is the oldest sample, k = -h.
            let k = i as f64 - h;
            w0[i] = (s4 - s2 * k * k) / det;
            w1[i] = k / (s2 * dt_s);
            // a2 = sum (N k^2 - s2) y / det; second derivative = 2 a2 / dt^2.
            w2[i] = 2.0 * (nn * k * k - s2) / (det * dt_s * dt_s);
        }
        Some(Self { n, dt_s, w0, w1, w2 })
    }
    pub fn len(&self) -> usize {
        self.n
    }
    pub fn is_empty(&self) -> bool {
        false
    }
    /// Delay of every output behind the newest input, in samples.
    pub fn delay_samples(&self) -> usize {
        self.n / 2
    }
    pub fn delay_s(&self) -> f64 {
        self.delay_samples() as f64 * self.dt_s
    }
    /// Value, first and second derivative at the centre of `window` (oldest first).
    pub fn apply(&self, window: &Window) -> (f64, f64, f64) {
        let mut v = 0.0;
        let mut d1 = 0.0;
        let mut d2 = 0.0;
        for (((y, w0), w1), w2) in window.samples().iter().zip(&self.w0).zip(&self.w1).zip(&self.w2) {
            v += w0 * y;
            d1 += w1 * y;
            d2 += w2 * y;
        }
        (v, d1, d2)
    }
    /// Standard deviation of the smoothed value relative to that of white
    /// noise on the input: `sqrt(sum w0^2)`.
    pub fn noise_gain(&self) -> f64 {
        self.w0[..self.n].iter().map(|w| w * w).sum::<f64>().sqrt()
    }
    /// Standard deviations of the first and second derivative relative to
    /// that of white noise on the input: `sqrt(sum w1^2)`, `sqrt(sum w2^2)`.
    pub fn derivative_noise_gains(&self) -> (f64, f64) {
        let g1 = self.w1[..self.n].iter().map(|w| w * w).sum::<f64>().sqrt();
        let g2 = self.w2[..self.n].iter().map(|w| w * w).sum::<f64>().sqrt();
        (g1, g2)
    }
    /// How the first and second derivatives' noise averages over a run of
    /// `N >= len()` consecutive outputs, in frames: the mean's sigma is the
    /// per-frame sigma times this over `N`. The mean of `N` outputs weights
    /// input frame `j` by `c_j / N`, `c_j` the sum of the weights that
    /// reach it; a derivative's weights sum to zero, so the interior frames
    /// cancel and only the ends are left, `c = P_m` at one end and `-P_m`
    /// at the other (`P_m` the sum of the first `m` weights). Returns
    /// `sqrt(2 sum_{m=1}^{n-1} P_m^2) / g` for each derivative, `g` its
    /// noise gain ([`Self::derivative_noise_gains`]).
    pub fn derivative_mean_edge_frames(&self) -> (f64, f64) {
        let (g1, g2) = self.derivative_noise_gains();
        let edge = |w: &[f64], g: f64| {
            let mut p = 0.0;
            let mut ss = 0.0;
            for wi in &w[..self.n - 1] {
                p += wi;
                ss += p * p;
            }
            if g > 0.0 {
                (2.0 * ss).sqrt() / g
            } else {
                0.0
            }
        };
        (edge(&self.w1, g1), edge(&self.w2, g2))
    }
    /// Smoothed value at the centre only (the derivatives skipped).
    pub fn smooth(&self, window: &Window) -> f64 {
        self.w0.iter().zip(window.samples()).map(|(w, y)| w * y).sum()
    }
    /// The centre sample itself: the "delay only" path.
    pub fn centre(&self, window: &Window) -> f64 {
        window.get(self.n / 2)
    }
}

/// A fixed-capacity ring buffer of the last `n` samples of one signal.
///
/// Every sample is written twice, at `head` and `head + n`, so the window
/// in time order is the contiguous slice `buf[head..head + n]`: reading it
/// costs no modulo, which matters because every step reads every channel's
/// whole window.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Window {
    n: usize,
    /// Index of the oldest sample (the next one to be overwritten).
    head: usize,
    filled: usize,
    #[serde(with = "serde_arrays")]
    buf: [f64; 2 * MAX_WINDOW],
}

impl Window {
    pub fn new(n: usize) -> Self {
        Self {
            n: n.clamp(1, MAX_WINDOW),
            head: 0,
            filled: 0,
            buf: [0.0; 2 * MAX_WINDOW],
        }
    }
    pub fn push(&mut self, y: f64) {
        self.buf[self.head] = y;
        self.buf[self.head + self.n] = y;
        self.head += 1;
        if self.head == self.n {
            self.head = 0;
        }
        self.filled = (self.filled + 1).min(self.n);
    }
    /// Samples held so far (at most the window length).
    pub fn filled(&self) -> usize {
        self.filled
    }
    /// Whether the buffer's bookkeeping fits a window of `n` samples (for
    /// state restored from bytes, which skip the constructor).
    pub fn is_consistent_with(&self, n: usize) -> bool {
        self.n == n && n <= MAX_WINDOW && self.head < n && self.filled <= n
    }
    pub fn is_full(&self) -> bool {
        self.filled == self.n
    }
    /// The window in time order, oldest first.
    pub fn samples(&self) -> &[f64] {
        &self.buf[self.head..self.head + self.n]
    }
    /// Sample `i` of the window, 0 the oldest.
    pub fn get(&self, i: usize) -> f64 {
        self.buf[self.head + i]
    }
    pub fn newest(&self) -> f64 {
        self.buf[self.head + self.n - 1]
    }
    pub fn clear(&mut self) {
        self.head = 0;
        self.filled = 0;
        self.buf = [0.0; 2 * MAX_WINDOW];
    }
}

/// Serde for fixed arrays longer than 32 (serde derives only up to 32).
mod serde_arrays {
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    pub fn serialize<S: Serializer, const N: usize>(a: &[f64; N], s: S) -> Result<S::Ok, S::Error> {
        a.as_slice().serialize(s)
    }
    pub fn deserialize<'de, D: Deserializer<'de>, const N: usize>(d: D) -> Result<[f64; N], D::Error> {
        let v = Vec::<f64>::deserialize(d)?;
        v.try_into()
            .map_err(|_| serde::de::Error::custom("window array has the wrong length"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(sg: &SavitzkyGolay, f: impl Fn(f64) -> f64, dt: f64, steps: usize) -> Vec<(f64, f64, f64, f64)> {
        let mut w = Window::new(sg.len());
        let mut out = Vec::new();
        for k in 0..steps {
            let t = k as f64 * dt;
            w.push(f(t));
            if w.is_full() {
                let (v, d1, d2) = sg.apply(&w);
                out.push((t, v, d1, d2));
            }
        }
        out
    }

    #[test]
    fn ramp_is_delayed_by_exactly_half_the_window() {
        // A 0.3 rad/s ramp through a 9-sample window at 8 Hz: value lags by
        // exactly 4 samples = 0.5 s, slope is exact, curvature zero.
        let dt = 0.125;
        let sg = SavitzkyGolay::new(9, dt).unwrap();
        assert_eq!(sg.delay_samples(), 4);
        assert_eq!(sg.delay_s(), 0.5);
        for (t, v, d1, d2) in run(&sg, |t| 0.3 * t + 0.1, dt, 40) {
            assert!((v - (0.3 * (t - 0.5) + 0.1)).abs() < 1e-12, "t={t} v={v}");
            assert!((d1 - 0.3).abs() < 1e-12);
            assert!(d2.abs() < 1e-10);
        }
    }

    #[test]
    fn quadratic_is_reproduced_with_its_derivatives() {
        let dt = 0.02;
        let sg = SavitzkyGolay::new(15, dt).unwrap();
        let delay = sg.delay_s();
        for (t, v, d1, d2) in run(&sg, |t| 2.0 - 0.7 * t + 0.45 * t * t, dt, 80) {
            let tc = t - delay;
            assert!((v - (2.0 - 0.7 * tc + 0.45 * tc * tc)).abs() < 1e-10);
            assert!((d1 - (-0.7 + 0.9 * tc)).abs() < 1e-9);
            assert!((d2 - 0.9).abs() < 1e-7);
        }
    }

    #[test]
    fn rejects_even_or_oversized_windows() {
        assert!(SavitzkyGolay::new(4, 0.1).is_none());
        assert!(SavitzkyGolay::new(MAX_WINDOW + 2, 0.1).is_none());
        assert!(SavitzkyGolay::new(5, 0.0).is_none());
    }
}
