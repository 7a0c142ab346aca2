//! Where the tyre forces are known: segment detection from the frames.
//!
//! - **Airborne**: the air/ground discrete says air (all gear unloaded) and
//!   the airspeed is above [`MIN_AIRBORNE_TAS_MPS`]: the tyre wrench is zero.
//! - **Free roll**: on the ground (air/ground discrete, and the estimator's
//!   quasi-static total load above its gate) and no braking: the
//!   longitudinal tyre force is the rolling resistance of the gear that
//!   carry the load. The nose gear need not be down yet: the longitudinal
//!   balance does not depend on how the load is shared (each gear's rolling
//!   resistance is applied to its own estimated load), and on a landing the
//!   derotation takes half of a typical 4 s free roll. "No braking" is read from the recorded brake
//!   pressure (below [`BRAKE_OFF_FRACTION`] of the maximum), the antiskid
//!   discrete (not active) and the main-wheel speeds (slip below
//!   [`FREE_ROLL_MAX_SLIP`]), whichever are recorded; a recording with none of
//!   them ends each free roll at the first frame whose a priori longitudinal
//!   mu exceeds the rolling resistance by [`DECEL_BRAKE_MARGIN`] (the
//!   deceleration of a brake application).
//! - **Standing**: on the ground below [`STANDING_MAX_SPEED_MPS`]: the
//!   specific force is gravity, which calibrates the accelerometer bias.
//!
//! Each raw mask is shrunk by half a filter window plus a frame at both ends, so no smoothed
//! frame mixes frames from both sides of a transition (touchdown, brake
//! application, lift-off), and the free roll also loses
//! [`FREE_ROLL_SETTLE_S`] after its start (touchdown's strut transient).
//! Runs shorter than [`MIN_SEGMENT_S`] (or half a window) are dropped.

use crate::estimator::EstimatorConfig;
use crate::sample::{status, Estimate, FdrSample};
use serde::Serialize;

pub const MIN_AIRBORNE_TAS_MPS: f64 = 20.0;
pub const BRAKE_OFF_FRACTION: f64 = 0.05;
pub const FREE_ROLL_MAX_SLIP: f64 = 0.03;
pub const FREE_ROLL_MIN_SPEED_MPS: f64 = 3.0;
pub const DECEL_BRAKE_MARGIN: f64 = 0.05;
/// 0.5 m/s (1 kt): an inertial ground speed at rest drifts by a fraction of a knot.
pub const STANDING_MAX_SPEED_MPS: f64 = 0.5;
pub const FREE_ROLL_SETTLE_S: f64 = 0.5;
pub const MIN_SEGMENT_S: f64 = 1.0;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SegmentKind {
    Airborne,
    FreeRoll,
    Standing,
}

impl SegmentKind {
    pub fn name(self) -> &'static str {
        match self {
            SegmentKind::Airborne => "airborne",
            SegmentKind::FreeRoll => "free_roll",
            SegmentKind::Standing => "standing",
        }
    }
}

/// One contiguous run of frames of one kind (indices into the samples, inclusive).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Segment {
    pub kind: SegmentKind,
    pub first: usize,
    pub last: usize,
    pub start_time_s: f64,
    pub end_time_s: f64,
}

impl Segment {
    pub fn frames(&self) -> usize {
        self.last + 1 - self.first
    }
}

/// Status bits that make a frame's numbers untrustworthy for calibration.
const UNUSABLE: u32 = status::WARMING_UP
    | status::INPUT_INVALID
    | status::HELD_IN_WINDOW
    | status::TIME_DISCONTINUITY
    | status::NO_EXTERNAL_AERO;

fn braking(s: &FdrSample, max_bp: f64) -> bool {
    let bp = s
        .brake_pressure_pa
        .is_some_and(|b| b[0].max(b[1]) > BRAKE_OFF_FRACTION * max_bp);
    let skid = s.antiskid_active == Some(true);
    let slip = s.main_wheel_speed_mps.is_some_and(|w| {
        s.ground_speed_mps > FREE_ROLL_MIN_SPEED_MPS
            && w.iter()
                .any(|v| (s.ground_speed_mps - v) / s.ground_speed_mps > FREE_ROLL_MAX_SLIP)
    });
    bp || skid || slip
}

fn runs(mask: &[bool]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut k = 0;
    while k < mask.len() {
        if mask[k] {
            let a = k;
            while k + 1 < mask.len() && mask[k + 1] {
                k += 1;
            }
            out.push((a, k));
        }
        k += 1;
    }
    out
}

/// Find the segments. `prior` is the a priori estimate of the same samples
/// (`estimate_offline` with the uncalibrated aircraft), whose status bits
/// say which frames have every gear loaded and which are usable.
pub fn find_segments(
    config: &EstimatorConfig,
    samples: &[FdrSample],
    prior: &[Estimate],
    rr: f64,
) -> Vec<Segment> {
    let n = samples.len().min(prior.len());
    let window = config.window_samples().unwrap_or(9);
    let dt = config.sample_interval_s;
    let min_frames = ((MIN_SEGMENT_S / dt).ceil() as usize).max(window / 2 + 1);
    let usable: Vec<bool> = (0..n).map(|k| prior[k].status & UNUSABLE == 0).collect();
    let evidence = samples.iter().any(|s| {
        s.brake_pressure_pa.is_some() || s.antiskid_active.is_some() || s.main_wheel_speed_mps.is_some()
    });
    let loaded = |k: usize| {
        samples[k].on_ground != Some(false)
            && prior[k].status & (status::LOW_TOTAL_LOAD | status::AIRBORNE) == 0
    };
    let air: Vec<bool> = (0..n)
        .map(|k| {
            usable[k]
                && samples[k].on_ground == Some(false)
                && samples[k].true_airspeed_mps > MIN_AIRBORNE_TAS_MPS
        })
        .collect();
    let mut free: Vec<bool> = (0..n)
        .map(|k| {
            usable[k]
                && loaded(k)
                && samples[k].ground_speed_mps > FREE_ROLL_MIN_SPEED_MPS
                && !braking(&samples[k], config.max_brake_pressure_pa)
        })
        .collect();
    if !evidence {
        // No brake evidence recorded: a free roll ends at the deceleration
        // of the first brake application.
        let mut braked = false;
        for k in 0..n {
            if !loaded(k) {
                braked = false;
            }
            if prior[k].valid && prior[k].mu_longitudinal > rr + DECEL_BRAKE_MARGIN {
                braked = true;
            }
            if braked {
                free[k] = false;
            }
        }
    }
    let stand: Vec<bool> = (0..n)
        .map(|k| {
            !matches!(samples[k].on_ground, Some(false))
                && samples[k].ground_speed_mps < STANDING_MAX_SPEED_MPS
                && samples[k].specific_force_body_mps2.is_finite()
        })
        .collect();
    let settle = (FREE_ROLL_SETTLE_S / dt).ceil() as usize;
    let mut out = Vec::new();
    for (kind, mask, lead) in [
        (SegmentKind::Airborne, &air, 0),
        (SegmentKind::FreeRoll, &free, settle),
        (SegmentKind::Standing, &stand, 0),
    ] {
        for (a, b) in runs(mask) {
            let margin = window / 2 + 1;
            let (a, b) = (a + margin + lead, b.saturating_sub(margin));
            if b >= a && b + 1 - a >= min_frames {
                out.push(Segment {
                    kind,
                    first: a,
                    last: b,
                    start_time_s: samples[a].time_s,
                    end_time_s: samples[b].time_s,
                });
            }
        }
    }
    out.sort_by_key(|x| x.first);
    out
}
