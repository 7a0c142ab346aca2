//! The ground speed against the integrated specific force: the
//! accelerometer's error along the runway, without the aircraft model.
//!
//! On the ground the aircraft moves along the runway, so the rate of change
//! of the recorded ground speed (inertial or satellite, an instrument
//! independent of the recorder's accelerometers) is the horizontal specific
//! force along the runway: gravity is vertical and has no horizontal part,
//! so neither the runway slope nor any force model enters. Integrated over
//! a ground run,
//!
//! ```text
//! GS(t) = GS(t0) + integral [ u . C_nb(t) (f_rec(t) - b) ] dt
//! ```
//!
//! with `u` the runway heading's horizontal unit vector, `C_nb` the recorded
//! attitude and `b` the accelerometer biases (x, z). Every row is one
//! instant of the run; the unknown `GS(t0)` is removed by centring the rows
//! on their mean (Frisch-Waugh: exactly the least squares with an
//! intercept). A run is cut into pieces, each with its own intercept, where
//! the specific force steps ([`STEP_MPS2`]: brake application and release):
//! there the integral of channels held at different rates, or recorded
//! with a time skew against the ground speed, jumps by the step times the
//! lag (a 5 m/s^2 brake application and a 0.125 s hold: 0.6 m/s), which
//! would otherwise read as a bias. What the rows measure is the error of the
//! along-runway specific force the equilibrium uses, whatever its source:
//! the accelerometer's bias, or the recorded pitch's constant error over
//! the run (a 0.25 deg quantisation step is 4.4 mg along the runway). The
//! braking roll is used too: the tyre forces do not enter.
//!
//! Rows are one second apart ([`ROW_SPACING_S`]): the Appendix M rate of
//! the ground speed, whose samples (held between, or interpolated by
//! [`crate::held::reconstruct_held`]) are the information; rows at every
//! frame would count one sample several times. The residual's lag-1
//! correlation (the integrated accelerometer noise, the attitude's steps)
//! is estimated by the least squares from consecutive rows and inflates the
//! sigma ([`super::lsq`]).
//!
//! Assumptions, stated: the ground speed is along the runway (the lateral
//! velocity on a runway is a few percent of the speed at most: a cosine
//! error below 0.1 %); the recorded ground speed has no scale error (a
//! scale error `k` reads as a bias `k` times the mean deceleration); the
//! recording's ground-speed samples are at least [`ROW_SPACING_S`] apart
//! or the recording is reconstructed.

use super::segments::{Segment, SegmentKind};
use crate::estimator::EstimatorConfig;
use crate::frames::{Body, Ned, Vec3};
use crate::sample::{status, Estimate, FdrSample};

/// Spacing of the rows (s): the Appendix M ground-speed interval.
pub const ROW_SPACING_S: f64 = 1.0;
/// Slowest ground speed used (m/s): below it the recorded speed's sign and
/// the along-runway direction are not defined (stopping, turning off).
pub const MIN_SPEED_MPS: f64 = 3.0;
/// Shortest run used (s): a run must hold several ground-speed samples.
pub const MIN_RUN_S: f64 = 5.0;
/// A step of the along-runway specific force between two rows larger than
/// this (m/s^2) starts a new piece with its own intercept: a brake
/// application is 2-6 m/s^2, the recorded pitch's 0.5 deg step 0.09 m/s^2
/// (which is an error to be measured, not a step to be cut at).
pub const STEP_MPS2: f64 = 0.5;
/// Fewest rows a piece needs (an intercept and a slope, and a residual).
pub const MIN_PIECE_ROWS: usize = 3;

/// One row: the centred residual `r0` (m/s) and its derivatives per m/s^2
/// of body-x and body-z bias, at sample index `frame` (the row's
/// consecutive index within its run is `seq`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KinematicRow {
    pub frame: usize,
    pub seq: usize,
    pub r0: f64,
    pub a_bias_x: f64,
    pub a_bias_z: f64,
    /// The along-runway specific force at the row (m/s^2): the column of
    /// a time skew, projected out of the others ([`ground_rows`]).
    pub skew: f64,
    /// The specific force stepped since the previous row (the row is not
    /// used; it separates two pieces).
    pub step: bool,
}

/// A frame the ground-speed balance may use: on the ground, moving along
/// the runway, its inputs valid.
fn usable(s: &FdrSample, e: &Estimate) -> bool {
    let on_ground = s.on_ground.unwrap_or(e.status & status::AIRBORNE == 0);
    on_ground
        && e.status & status::INPUT_INVALID == 0
        && s.ground_speed_mps.is_finite()
        && s.ground_speed_mps >= MIN_SPEED_MPS
        && s.time_s.is_finite()
}

/// The ground runs (segments of kind [`SegmentKind::GroundRun`]) and their
/// rows.
pub fn ground_rows(
    config: &EstimatorConfig,
    samples: &[FdrSample],
    estimates: &[Estimate],
) -> (Vec<Segment>, Vec<KinematicRow>) {
    let (sh, ch) = config.runway.heading_rad.sin_cos();
    let along = |v: Vec3<Ned>| v.x() * ch + v.y() * sh;
    let mut segments = Vec::new();
    let mut rows = Vec::new();
    let n = samples.len().min(estimates.len());
    let mut i = 0;
    while i < n {
        if !usable(&samples[i], &estimates[i]) {
            i += 1;
            continue;
        }
        let first = i;
        while i + 1 < n
            && usable(&samples[i + 1], &estimates[i + 1])
            && samples[i + 1].time_s > samples[i].time_s
        {
            i += 1;
        }
        let last = i;
        i += 1;
        let (t0, t1) = (samples[first].time_s, samples[last].time_s);
        if t1 - t0 < MIN_RUN_S {
            continue;
        }
        // Integrals from the run's start (trapezoid): the specific force
        // along the runway, and the body x and z unit vectors along it.
        let mut acc = [0.0f64; 3];
        let mut prev: Option<(f64, [f64; 3])> = None;
        let mut next_row_t = t0;
        let mut run_rows = Vec::new();
        // The range of the along-runway specific force since the last row.
        let (mut f_min, mut f_max) = (f64::INFINITY, f64::NEG_INFINITY);
        for (f, s) in samples.iter().enumerate().take(last + 1).skip(first) {
            let c = s.attitude.body_to::<Ned>();
            let q = [
                along(c * s.specific_force_body_mps2),
                along(c * Vec3::<Body>::new(1.0, 0.0, 0.0)),
                along(c * Vec3::<Body>::new(0.0, 0.0, 1.0)),
            ];
            if let Some((tp, qp)) = prev {
                let dt = s.time_s - tp;
                for k in 0..3 {
                    acc[k] += 0.5 * dt * (q[k] + qp[k]);
                }
            }
            prev = Some((s.time_s, q));
            // A step of the along-runway specific force since the last row
            // (brake application or release, reverser, spoilers): the
            // channels' different hold lags and any time skew between the
            // ground speed and the accelerometers leave a jump of the
            // integral there, so the rows on either side get their own
            // intercepts, and the row at the step is dropped.
            let prev_q = prev.map_or(q[0], |p| p.1[0]);
            let (lo, hi) = (f_min.min(q[0]).min(prev_q), f_max.max(q[0]).max(prev_q));
            (f_min, f_max) = (lo, hi);
            if s.time_s + 1e-9 >= next_row_t {
                run_rows.push(KinematicRow {
                    frame: f,
                    seq: run_rows.len(),
                    r0: s.ground_speed_mps - acc[0],
                    a_bias_x: acc[1],
                    a_bias_z: acc[2],
                    skew: q[0],
                    step: hi - lo > STEP_MPS2,
                });
                next_row_t = s.time_s + ROW_SPACING_S;
                (f_min, f_max) = (q[0], q[0]);
            }
            prev = Some((s.time_s, q));
        }
        // Pieces: a new intercept wherever the specific force steps.
        let first_row = rows.len();
        for piece in run_rows.split_mut(|r| r.step) {
            if piece.len() < MIN_PIECE_ROWS {
                continue;
            }
            let m = piece.len() as f64;
            let mean = |g: fn(&KinematicRow) -> f64| piece.iter().map(g).sum::<f64>() / m;
            let (r, x, z, f) = (
                mean(|r| r.r0),
                mean(|r| r.a_bias_x),
                mean(|r| r.a_bias_z),
                mean(|r| r.skew),
            );
            for (seq, row) in piece.iter_mut().enumerate() {
                row.r0 -= r;
                row.a_bias_x -= x;
                row.a_bias_z -= z;
                row.skew -= f;
                row.seq = seq;
            }
            rows.extend_from_slice(piece);
        }
        if rows.len() == first_row {
            continue;
        }
        // The time skew between the ground speed and the integral (a held
        // channel's lag, a recorder's latency): GS(t + tau) = GS(t) + tau
        // a(t), a column proportional to the specific force, projected out
        // of the run's rows (its least squares eliminated exactly). Left
        // in, a skew times a deceleration that drifts over the braking
        // roll reads as a bias.
        let run = &mut rows[first_row..];
        let cc: f64 = run.iter().map(|r| r.skew * r.skew).sum();
        if cc > 0.0 {
            let proj = |g: fn(&KinematicRow) -> f64| run.iter().map(|r| r.skew * g(r)).sum::<f64>() / cc;
            let (pr, px, pz) = (proj(|r| r.r0), proj(|r| r.a_bias_x), proj(|r| r.a_bias_z));
            for row in run.iter_mut() {
                row.r0 -= pr * row.skew;
                row.a_bias_x -= px * row.skew;
                row.a_bias_z -= pz * row.skew;
            }
        }
        segments.push(Segment {
            kind: SegmentKind::GroundRun,
            first,
            last,
            start_time_s: t0,
            end_time_s: t1,
        });
    }
    (segments, rows)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frames::EulerAngles;

    /// A braking roll at a known deceleration, recorded with an x bias.
    fn roll(bias_x: f64, pitch_rad: f64) -> (EstimatorConfig, Vec<FdrSample>, Vec<Estimate>) {
        let mut cfg = EstimatorConfig::default();
        cfg.runway.heading_rad = 1.2;
        let dt = 0.125;
        let decel = 2.5;
        let mut samples = Vec::new();
        for k in 0..200 {
            let t = k as f64 * dt;
            let gs = 60.0 - decel * t;
            let mut s = FdrSample {
                time_s: t,
                ..FdrSample::default()
            };
            s.attitude = EulerAngles::new(0.0, pitch_rad, cfg.runway.heading_rad);
            s.ground_speed_mps = gs;
            s.true_airspeed_mps = gs;
            s.on_ground = Some(true);
            // True specific force: -decel along the runway, -g vertical;
            // in body axes, pitched up by `pitch_rad`.
            let (sp, cp) = pitch_rad.sin_cos();
            let g = crate::G0_MPS2;
            let fx = -decel * cp + g * sp;
            let fz = -decel * sp - g * cp;
            s.specific_force_body_mps2 = Vec3::new(fx + bias_x, 0.0, fz);
            samples.push(s);
        }
        let est = vec![Estimate::default(); samples.len()];
        (cfg, samples, est)
    }

    /// The least-squares slope of the centred rows on the x column.
    fn bias_of(rows: &[KinematicRow]) -> f64 {
        let sxy: f64 = rows.iter().map(|r| r.a_bias_x * r.r0).sum();
        let sxx: f64 = rows.iter().map(|r| r.a_bias_x * r.a_bias_x).sum();
        -sxy / sxx
    }

    #[test]
    fn a_bias_along_the_runway_is_the_slope_of_the_speed_residual() {
        for (bias, pitch) in [(0.0196, 0.0), (-0.03, 0.02), (0.0, 0.035)] {
            let (cfg, s, e) = roll(bias, pitch);
            let (segs, rows) = ground_rows(&cfg, &s, &e);
            assert_eq!(segs.len(), 1);
            assert_eq!(segs[0].kind, SegmentKind::GroundRun);
            // One row a second down to 3 m/s (t = 22.8 s).
            assert_eq!(rows.len(), 23, "{rows:?}");
            let b = bias_of(&rows);
            assert!((b - bias).abs() < 1e-9, "bias {bias} pitch {pitch}: fitted {b}");
            // Centred: the intercept is gone.
            assert!(rows.iter().map(|r| r.r0).sum::<f64>().abs() < 1e-9);
        }
    }

    #[test]
    fn a_lagging_accelerometer_at_brake_application_does_not_read_as_a_bias() {
        // Free roll at -0.5 m/s^2, brakes on at 8 s (-4 m/s^2); the
        // accelerometer's record lags the ground speed by 0.25 s (a held
        // 4 Hz channel and a skew) and carries a 2 mg bias.
        let mut cfg = EstimatorConfig::default();
        cfg.runway.heading_rad = 0.3;
        let g = crate::G0_MPS2;
        let decel = |t: f64| if t < 8.0 { 0.5 } else { 4.0 };
        let speed = |t: f64| {
            if t < 8.0 {
                60.0 - 0.5 * t
            } else {
                56.0 - 4.0 * (t - 8.0)
            }
        };
        let bias = 0.0196;
        let samples: Vec<FdrSample> = (0..160)
            .map(|k| {
                let t = k as f64 * 0.125;
                FdrSample {
                    time_s: t,
                    attitude: EulerAngles::new(0.0, 0.0, cfg.runway.heading_rad),
                    ground_speed_mps: speed(t),
                    on_ground: Some(true),
                    specific_force_body_mps2: Vec3::new(-decel(t - 0.25) + bias, 0.0, -g),
                    ..FdrSample::default()
                }
            })
            .collect();
        let e = vec![Estimate::default(); samples.len()];
        let (_, rows) = ground_rows(&cfg, &samples, &e);
        // The row across the step is dropped: two pieces.
        assert_eq!(rows.iter().filter(|r| r.seq == 0).count(), 2, "{rows:?}");
        let b = bias_of(&rows);
        assert!((b - bias).abs() < 2e-3, "fitted {b}");
    }

    #[test]
    fn a_pitch_error_reads_as_its_along_runway_specific_force() {
        // The record is right but the attitude reads 0.25 deg high: the
        // estimator's along-runway specific force is off by -g sin(0.25
        // deg), which the rows measure as an x bias of -g tan(0.25 deg).
        let (cfg, mut s, e) = roll(0.0, 0.0);
        let err = 0.25f64.to_radians();
        for x in &mut s {
            x.attitude = EulerAngles::new(0.0, err, cfg.runway.heading_rad);
        }
        let (_, rows) = ground_rows(&cfg, &s, &e);
        let b = bias_of(&rows);
        let expect = -crate::G0_MPS2 * err.tan();
        assert!(
            (b - expect).abs() < 0.02 * expect.abs(),
            "fitted {b}, expected {expect}"
        );
    }

    #[test]
    fn slow_airborne_or_short_runs_give_no_rows() {
        let (cfg, mut s, e) = roll(0.0, 0.0);
        for x in s.iter_mut().skip(30) {
            x.on_ground = Some(false);
        }
        // 30 frames = 3.6 s: shorter than MIN_RUN_S.
        let (segs, rows) = ground_rows(&cfg, &s, &e);
        assert!(segs.is_empty() && rows.is_empty());
        let (cfg, mut s, e) = roll(0.0, 0.0);
        for x in &mut s {
            x.ground_speed_mps = 2.0;
        }
        assert!(ground_rows(&cfg, &s, &e).1.is_empty());
    }
}
