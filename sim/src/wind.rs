//! Crosswind profiles.
//!
//! The thesis flew its crosswind cases from a table of profiles (its Table 10)
//! whose values were lost with the PDF's text. These named profiles are in
//! the same spirit: a calm reference, a steady crosswind, a gusting one and a
//! crosswind that builds up during the roll. All blow *from the right* of the
//! landing direction, so the air moves toward runway -y, the aircraft sees
//! positive sideslip (air velocity relative to the aircraft has +y) and
//! weathervanes to the right unless the nose wheel holds it.
//!
//! | name | wind across the runway, from the right |
//! |---|---|
//! | `none` | 0 |
//! | `steady` | 10 kt |
//! | `gusting` | 10 kt mean plus deterministic gusts of up to 5 kt (three sinusoids, periods 1.7 to 7.3 s, seeded phases) |
//! | `ramp` | 0 kt at t = 0 rising linearly to 15 kt at t = 15 s, then held |
//!
//! Wind is a function of time only (no spatial gradient, no turbulence
//! spectrum): the purpose is a repeatable lateral excitation of the
//! estimator, not a certification-grade atmosphere.

use estimator::{Runway, Vec3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

/// One knot in m/s.
pub const KT_TO_MPS: f64 = 1852.0 / 3600.0;

/// Named crosswind profile.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum CrosswindProfile {
    #[default]
    None,
    Steady,
    Gusting,
    Ramp,
}

impl CrosswindProfile {
    pub const NAMES: [&'static str; 4] = ["none", "steady", "gusting", "ramp"];

    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "none" => Some(Self::None),
            "steady" => Some(Self::Steady),
            "gusting" => Some(Self::Gusting),
            "ramp" => Some(Self::Ramp),
            _ => None,
        }
    }
    pub fn name(&self) -> &'static str {
        match self {
            Self::None => "none",
            Self::Steady => "steady",
            Self::Gusting => "gusting",
            Self::Ramp => "ramp",
        }
    }
}

/// A crosswind profile instantiated with its seed.
#[derive(Clone, Debug, PartialEq)]
pub struct WindField {
    profile: CrosswindProfile,
    /// (amplitude m/s, angular frequency rad/s, phase rad) of the gust sinusoids.
    gusts: [(f64, f64, f64); 3],
}

impl WindField {
    pub fn new(profile: CrosswindProfile, seed: u64) -> Self {
        // The gust phases come from their own stream so that changing the
        // FDR noise does not change the wind.
        let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x5749_4e44);
        let periods_s = [7.3, 3.1, 1.7];
        // Amplitudes sum to 5 kt so the gust never exceeds 5 kt.
        let amps_kt = [2.5, 1.5, 1.0];
        let mut gusts = [(0.0, 0.0, 0.0); 3];
        for (g, (p, a)) in gusts.iter_mut().zip(periods_s.iter().zip(amps_kt.iter())) {
            let phase: f64 = rng.random::<f64>() * std::f64::consts::TAU;
            *g = (a * KT_TO_MPS, std::f64::consts::TAU / p, phase);
        }
        Self { profile, gusts }
    }

    pub fn profile(&self) -> CrosswindProfile {
        self.profile
    }

    /// Crosswind speed from the right (m/s) at time `t_s`.
    pub fn crosswind_from_right_mps(&self, t_s: f64) -> f64 {
        match self.profile {
            CrosswindProfile::None => 0.0,
            CrosswindProfile::Steady => 10.0 * KT_TO_MPS,
            CrosswindProfile::Gusting => {
                10.0 * KT_TO_MPS
                    + self
                        .gusts
                        .iter()
                        .map(|(a, w, ph)| a * (w * t_s + ph).sin())
                        .sum::<f64>()
            }
            CrosswindProfile::Ramp => 15.0 * KT_TO_MPS * (t_s / 15.0).clamp(0.0, 1.0),
        }
    }

    /// Velocity of the air mass over the runway, runway axes (the air moves
    /// toward -y when the wind blows from the right).
    pub fn wind_runway_mps(&self, t_s: f64) -> Vec3<Runway> {
        Vec3::new(0.0, -self.crosswind_from_right_mps(t_s), 0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gusts_stay_within_5_kt_of_the_mean_and_are_seeded() {
        let a = WindField::new(CrosswindProfile::Gusting, 1);
        let b = WindField::new(CrosswindProfile::Gusting, 1);
        let c = WindField::new(CrosswindProfile::Gusting, 2);
        let mut differs = false;
        for i in 0..2000 {
            let t = i as f64 * 0.01;
            let w = a.crosswind_from_right_mps(t);
            assert!((w - 10.0 * KT_TO_MPS).abs() <= 5.0 * KT_TO_MPS + 1e-12);
            assert_eq!(w, b.crosswind_from_right_mps(t));
            differs |= w != c.crosswind_from_right_mps(t);
        }
        assert!(differs);
    }

    #[test]
    fn ramp_reaches_15_kt() {
        let w = WindField::new(CrosswindProfile::Ramp, 0);
        assert_eq!(w.crosswind_from_right_mps(0.0), 0.0);
        assert!((w.crosswind_from_right_mps(30.0) - 15.0 * KT_TO_MPS).abs() < 1e-12);
        assert!(w.wind_runway_mps(30.0).y() < 0.0);
    }
}
