//! Where the tyre forces are known: segment detection from the frames.
//!
//! - **Airborne**: the air/ground discrete says air (all gear unloaded), the
//!   airspeed is above [`MIN_AIRBORNE_TAS_MPS`] and the height above the
//!   runway is known (recorded, or from the pressure altitude:
//!   [`super::height`]): the tyre wrench is zero.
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
use serde::{Deserialize, Serialize};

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
    /// On the ground and moving (free roll and braking alike): the ground
    /// speed's change against the integrated specific force
    /// ([`super::kinematic`]), no force model.
    GroundRun,
}

impl SegmentKind {
    pub fn name(self) -> &'static str {
        match self {
            SegmentKind::Airborne => "airborne",
            SegmentKind::FreeRoll => "free_roll",
            SegmentKind::Standing => "standing",
            SegmentKind::GroundRun => "ground_run",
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

// The per-frame rules, one function each, shared by [`find_segments`] and
// the causal detector of the real-time calibrator ([`super::online`]).

/// The frame's estimate is usable for calibration.
pub(crate) fn usable(e: &Estimate) -> bool {
    e.status & UNUSABLE == 0
}

/// Brake pressure, antiskid or wheel slip say the brakes are on.
pub(crate) fn braking(s: &FdrSample, max_bp: f64) -> bool {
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

/// The frame records any brake evidence (pressure, antiskid, wheel speeds).
pub(crate) fn brake_evidence(s: &FdrSample) -> bool {
    s.brake_pressure_pa.is_some() || s.antiskid_active.is_some() || s.main_wheel_speed_mps.is_some()
}

/// On the ground with the estimator's quasi-static load above its gates.
pub(crate) fn loaded(s: &FdrSample, e: &Estimate) -> bool {
    s.on_ground != Some(false) && e.status & (status::LOW_TOTAL_LOAD | status::AIRBORNE) == 0
}

/// An airborne calibration frame: the tyre wrench is zero. It needs a
/// height above the runway (recorded, or derived from the pressure altitude
/// by [`super::height`]): without one the estimator evaluates the
/// aerodynamics in the on-ground ground effect.
pub(crate) fn airborne_frame(s: &FdrSample, e: &Estimate) -> bool {
    usable(e)
        && s.on_ground == Some(false)
        && s.true_airspeed_mps > MIN_AIRBORNE_TAS_MPS
        && s.height_above_runway_m.is_some_and(f64::is_finite)
}

/// A free-roll frame before the deceleration rule: loaded, rolling, no
/// recorded brake evidence of braking.
pub(crate) fn free_roll_frame(s: &FdrSample, e: &Estimate, max_bp: f64) -> bool {
    usable(e) && loaded(s, e) && s.ground_speed_mps > FREE_ROLL_MIN_SPEED_MPS && !braking(s, max_bp)
}

/// A standing frame: on the ground, at rest.
fn standing_frame(s: &FdrSample) -> bool {
    !matches!(s.on_ground, Some(false))
        && s.ground_speed_mps < STANDING_MAX_SPEED_MPS
        && s.specific_force_body_mps2.is_finite()
}

/// Without brake evidence in the recording: a free roll ends at the
/// deceleration of the first brake application (the a priori longitudinal
/// mu above the rolling resistance `rr` by [`DECEL_BRAKE_MARGIN`]), until
/// the load goes (a lift-off). Fed frame by frame, in order.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub(crate) struct DecelRule {
    braked: bool,
}

impl DecelRule {
    /// True when the frame is braking by this rule.
    pub(crate) fn step(&mut self, loaded: bool, e: &Estimate, rr: f64) -> bool {
        if !loaded {
            self.braked = false;
        }
        if e.valid && e.mu_longitudinal > rr + DECEL_BRAKE_MARGIN {
            self.braked = true;
        }
        self.braked
    }
}

/// The margins of a segment, in frames.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub(crate) struct Margins {
    /// Dropped at both ends: half a filter window plus a frame.
    pub end: usize,
    /// Dropped after a free roll's start ([`FREE_ROLL_SETTLE_S`]).
    pub settle: usize,
    /// The shortest run kept ([`MIN_SEGMENT_S`], at least half a window).
    pub min_frames: usize,
}

impl Margins {
    pub(crate) fn new(window: usize, dt: f64) -> Self {
        Self {
            end: window / 2 + 1,
            settle: (FREE_ROLL_SETTLE_S / dt).ceil() as usize,
            min_frames: ((MIN_SEGMENT_S / dt).ceil() as usize).max(window / 2 + 1),
        }
    }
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
    let m = Margins::new(config.window_samples().unwrap_or(9), config.sample_interval_s);
    let evidence = samples.iter().any(brake_evidence);
    let air: Vec<bool> = (0..n).map(|k| airborne_frame(&samples[k], &prior[k])).collect();
    let mut free: Vec<bool> = (0..n)
        .map(|k| free_roll_frame(&samples[k], &prior[k], config.max_brake_pressure_pa))
        .collect();
    if !evidence {
        let mut rule = DecelRule::default();
        for k in 0..n {
            if rule.step(loaded(&samples[k], &prior[k]), &prior[k], rr) {
                free[k] = false;
            }
        }
    }
    let stand: Vec<bool> = samples[..n].iter().map(standing_frame).collect();
    let mut out = Vec::new();
    for (kind, mask, lead) in [
        (SegmentKind::Airborne, &air, 0),
        (SegmentKind::FreeRoll, &free, m.settle),
        (SegmentKind::Standing, &stand, 0),
    ] {
        for (a, b) in runs(mask) {
            let (a, b) = (a + m.end + lead, b.saturating_sub(m.end));
            if b >= a && b + 1 - a >= m.min_frames {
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
