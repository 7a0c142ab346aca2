//! Offline reconstruction of slow parameters held in a frame-based
//! recording.
//!
//! A flight-data recorder samples each parameter at its own rate (Appendix
//! M: airspeed, ground speed, thrust and pressure altitude once a second,
//! the angle of attack twice) and a frame-based readout repeats the last
//! sample in every frame until the next one: a zero-order hold, whose
//! value is on average half a sample interval old. In the braking ground
//! roll the speed falls by up to 6 m/s every second, so the held airspeed
//! reads about 2-3 m/s high, the drag 5-10 % high early in the roll, and
//! the braking mu low: on the simulator's dry approach landing with an
//! exact Appendix M recorder the estimate was 1.4 % below the truth's tyre
//! mu over the braking interval with the hold, +0.04 % reconstructed
//! (`cargo test -p integration-tests --test calibration_truth -- the_hold
//! --nocapture`; docs/estimator.md, "Held slow parameters").
//!
//! [`reconstruct_held`] undoes the hold offline: for each channel of
//! [`HELD_CHANNELS`], a new value is placed half a frame before the first
//! frame that shows it (the sample fell somewhere in the frame interval
//! before), and the frames between two placements are interpolated
//! linearly, over at most the channel's sample interval (the shortest run
//! of one value between two changes, in frames): a value that does not
//! change for longer (a quantised signal at rest) stays constant until one
//! interval before the change. A channel whose every run is one frame long
//! (sampled every frame, or a recording the ingest has already
//! interpolated on its own time stamps) is left as it is. The real-time
//! estimator (the FMU) cannot do this without a sample interval's latency
//! and does not. Discretes and step-like channels (brake pressure, the
//! air/ground discrete, flap, spoiler) are not touched; nor are the
//! accelerations and attitude, at 4-8 Hz, which the estimator's window
//! smooths.

use crate::sample::FdrSample;
use crate::MAX_ENGINES;

/// A reconstructed channel: name, read, write.
type Channel = (&'static str, fn(&FdrSample) -> f64, fn(&mut FdrSample, f64));

macro_rules! thrust_channel {
    ($i:literal, $name:literal) => {
        (
            $name,
            |s: &FdrSample| s.net_thrust_n[$i],
            |s: &mut FdrSample, v: f64| s.net_thrust_n[$i] = v,
        )
    };
}

/// The channels [`reconstruct_held`] interpolates.
pub const HELD_CHANNELS: [Channel; 9 + MAX_ENGINES] = [
    (
        "true_airspeed",
        |s| s.true_airspeed_mps,
        |s, v| s.true_airspeed_mps = v,
    ),
    (
        "ground_speed",
        |s| s.ground_speed_mps,
        |s, v| s.ground_speed_mps = v,
    ),
    (
        "pressure_altitude",
        |s| s.pressure_altitude_m,
        |s, v| s.pressure_altitude_m = v,
    ),
    (
        "outside_air_temperature",
        |s| s.outside_air_temperature_k,
        |s, v| s.outside_air_temperature_k = v,
    ),
    ("alpha", |s| s.alpha_rad, |s, v| s.alpha_rad = v),
    ("beta", |s| s.beta_rad, |s, v| s.beta_rad = v),
    ("elevator", |s| s.elevator_rad, |s, v| s.elevator_rad = v),
    ("stabiliser", |s| s.stabiliser_rad, |s, v| s.stabiliser_rad = v),
    ("mass", |s| s.mass_kg, |s, v| s.mass_kg = v),
    thrust_channel!(0, "thrust_0"),
    thrust_channel!(1, "thrust_1"),
    thrust_channel!(2, "thrust_2"),
    thrust_channel!(3, "thrust_3"),
];

/// One channel's outcome.
#[derive(Clone, Debug, PartialEq)]
pub struct HeldChannel {
    pub name: &'static str,
    /// The sample interval found (frames): the shortest run of one value
    /// between two changes. 1: nothing to do.
    pub interval_frames: usize,
    /// Frames whose value was interpolated.
    pub frames_changed: usize,
}

/// `samples` (a frame-based recording, frames in time order at a constant
/// interval) with the held channels interpolated (module docs), and what
/// was done per channel.
pub fn reconstruct_held(samples: &[FdrSample]) -> (Vec<FdrSample>, Vec<HeldChannel>) {
    let mut out = samples.to_vec();
    let mut report = Vec::new();
    let n = samples.len();
    if n < 3 {
        return (out, report);
    }
    let frame_s = (samples[n - 1].time_s - samples[0].time_s) / (n - 1) as f64;
    if !(frame_s.is_finite() && frame_s > 0.0) {
        return (out, report);
    }
    for (name, get, set) in HELD_CHANNELS {
        let v: Vec<f64> = samples.iter().map(get).collect();
        if v.iter().any(|x| !x.is_finite()) {
            continue;
        }
        // Run starts: the frames where the value changes.
        let starts: Vec<usize> = (0..n)
            .filter(|&i| i == 0 || v[i].to_bits() != v[i - 1].to_bits())
            .collect();
        if starts.len() < 3 {
            continue;
        }
        // Interior runs only (the first and last are cut by the record).
        let interval = starts.windows(2).skip(1).map(|w| w[1] - w[0]).min().unwrap_or(1);
        if interval <= 1 {
            report.push(HeldChannel {
                name,
                interval_frames: 1,
                frames_changed: 0,
            });
            continue;
        }
        let mut changed = 0;
        // The value of run k is placed half a frame before its first frame;
        // between run k's placement and run k+1's, over at most `interval`
        // frames before the latter, linear.
        let span_s = interval as f64 * frame_s;
        for w in starts.windows(2).skip(1) {
            let (a, b) = (w[0], w[1]);
            let t_b = samples[b].time_s - 0.5 * frame_s;
            let t_a = (samples[a].time_s - 0.5 * frame_s).max(t_b - span_s);
            for (i, o) in out.iter_mut().enumerate().take(b).skip(a) {
                let t = samples[i].time_s;
                let x = if t <= t_a {
                    v[a]
                } else {
                    v[a] + (v[b] - v[a]) * (t - t_a) / (t_b - t_a)
                };
                if x.to_bits() != v[i].to_bits() {
                    set(o, x);
                    changed += 1;
                }
            }
        }
        // The last run: from its placement on, held (nothing after it).
        report.push(HeldChannel {
            name,
            interval_frames: interval,
            frames_changed: changed,
        });
    }
    (out, report)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frames(f: impl Fn(f64) -> f64, held_every: usize, n: usize) -> Vec<FdrSample> {
        (0..n)
            .map(|i| {
                let t = i as f64 * 0.125;
                // The recorder's sample instant: the last multiple of the
                // interval at or before the frame.
                let ts = (i / held_every * held_every) as f64 * 0.125;
                FdrSample {
                    time_s: t,
                    true_airspeed_mps: f(ts),
                    ground_speed_mps: f(t),
                    ..FdrSample::default()
                }
            })
            .collect()
    }

    #[test]
    fn a_held_decelerating_speed_is_restored_to_within_a_frame_of_lag() {
        // 60 m/s falling at 5 m/s^2, sampled at 1 Hz into 8 Hz frames.
        let speed = |t: f64| 60.0 - 5.0 * t;
        let s = frames(speed, 8, 80);
        let held_error: f64 = s[8..72]
            .iter()
            .map(|x| x.true_airspeed_mps - speed(x.time_s))
            .sum::<f64>()
            / 64.0;
        assert!((held_error - 5.0 * 0.4375).abs() < 1e-9, "{held_error}");
        let (r, rep) = reconstruct_held(&s);
        let tas = rep.iter().find(|c| c.name == "true_airspeed").unwrap();
        assert_eq!(tas.interval_frames, 8);
        // Each value is placed half a frame before the first frame that
        // shows it (a recorder's sample falls anywhere in the frame
        // interval before). Here the samples were taken at the frame
        // instants, so the restored line leads by half a frame (0.0625 s,
        // 0.31 m/s) where the hold lagged by 0.44 s (2.19 m/s).
        for x in &r[8..72] {
            let e = x.true_airspeed_mps - speed(x.time_s);
            assert!((e + 5.0 * 0.0625).abs() < 1e-9, "{} {e}", x.time_s);
        }
        // A channel sampled every frame is untouched.
        let gs = rep.iter().find(|c| c.name == "ground_speed").unwrap();
        assert_eq!((gs.interval_frames, gs.frames_changed), (1, 0));
        assert!(r
            .iter()
            .zip(&s)
            .all(|(a, b)| a.ground_speed_mps == b.ground_speed_mps));
    }

    #[test]
    fn a_value_at_rest_stays_until_one_interval_before_it_changes() {
        // 2 Hz samples (4 frames) of a signal at rest, then a step.
        let step = |t: f64| if t < 5.0 { 0.1 } else { 0.3 };
        let mut s = frames(step, 4, 80);
        // Two changes before the step, so the interval is seen.
        for (i, x) in s.iter_mut().enumerate().take(12) {
            x.true_airspeed_mps = [0.0, 0.05, 0.1][i / 4];
        }
        let (r, rep) = reconstruct_held(&s);
        assert_eq!(rep[0].interval_frames, 4);
        // The step at frame 40 (5.0 s): constant 0.1 until one interval
        // (0.5 s) before its placement at 4.9375 s, then linear.
        for x in &r[12..36] {
            assert_eq!(x.true_airspeed_mps, 0.1, "{}", x.time_s);
        }
        assert!(r[37].true_airspeed_mps > 0.1 && r[39].true_airspeed_mps < 0.3);
        assert!(r[40..].iter().all(|x| x.true_airspeed_mps == 0.3));
    }
}
