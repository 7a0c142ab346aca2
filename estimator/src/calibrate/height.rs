//! The height above the runway of the airborne frames, for the ground
//! effect of the calibration's airborne rows.
//!
//! A recording without a radio height gets the aircraft file's on-ground
//! height of the aerodynamic reference on every frame
//! ([`FdrSample::height_above_runway_m`] `None`). On the ground that is
//! right; in the air it puts the whole approach in full ground effect: on
//! the simulator's approach landings the shipped file's lift came out 7 %
//! too high and its induced drag 40 % too low there, and the approach's
//! calibrated lift and drag scales read 0.915 and 1.16 on the correct file
//! (they are 1.02 and 0.98 with the truth's own inputs). So an airborne
//! frame without a recorded height gets one from the pressure altitude,
//! referenced to the pressure altitude on the ground next to it:
//!
//! `h = h_ground + max(0, palt - palt_ground)`
//!
//! with `h_ground` the file's on-ground height and `palt_ground` the median
//! recorded pressure altitude of the on-ground frames (air/ground discrete)
//! within [`REFERENCE_WINDOW_S`] of the airborne run's nearest end (the
//! touchdown of an approach, the lift-off of a take-off). Assumptions: the
//! runway is where the aircraft touches down or lifts off, the static
//! source's error changes little between the ground roll and the flare, and
//! the pressure altitude's noise (the Appendix M 5 ft) matters only below a
//! span, where the ground effect changes with height. An airborne run with
//! no on-ground frame within the window keeps no height, and
//! [`super::segments`] does not use it (an airborne row needs a height).
//! On-ground frames are left as they are: their height is the gear's, and a
//! barometric one would add the pressure altitude's noise to the ground
//! effect of every frame of the ground roll.
//!
//! In real time the reference cannot be taken from frames that have not
//! happened: the FMU takes it from its parameter `runway_pressure_altitude`
//! instead and applies the same [`height_from_pressure_altitude`].

use crate::sample::FdrSample;

/// How far from an airborne run's end the on-ground frames of its reference
/// pressure altitude may be (s).
pub const REFERENCE_WINDOW_S: f64 = 20.0;

/// The height above the runway of the aerodynamic reference of an airborne
/// frame at pressure altitude `palt_m` over a runway at `runway_palt_m`:
/// `on_ground_height_m + max(0, palt_m - runway_palt_m)` (module docs).
/// Below the runway's pressure altitude (the static source's error, noise)
/// it is the on-ground height: the aircraft is not below the runway. The one
/// formula of the offline [`airborne_heights`] and the FMU's real-time
/// approach rows (its `runway_pressure_altitude` parameter); NaN in, NaN
/// out.
pub fn height_from_pressure_altitude(on_ground_height_m: f64, palt_m: f64, runway_palt_m: f64) -> f64 {
    let above_m = palt_m - runway_palt_m;
    if above_m.is_nan() {
        return f64::NAN;
    }
    on_ground_height_m + above_m.max(0.0)
}

/// What [`airborne_heights`] did.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct HeightFill {
    /// Airborne frames that got a height from the pressure altitude.
    pub derived_frames: usize,
    /// Airborne frames left without a height (no on-ground reference).
    pub missing_frames: usize,
    /// The reference pressure altitudes used (m), one per airborne run.
    pub references_m: Vec<f64>,
}

/// `samples` with a height on every airborne frame (air/ground discrete
/// says air) that has none, from its pressure altitude (module docs). Frames
/// with a recorded height, and on-ground frames, are unchanged. Returns
/// `None` when nothing needs deriving (every airborne frame has a height,
/// or there is none).
pub fn airborne_heights(
    samples: &[FdrSample],
    on_ground_height_m: f64,
) -> Option<(Vec<FdrSample>, HeightFill)> {
    let needs = |s: &FdrSample| s.on_ground == Some(false) && s.height_above_runway_m.is_none();
    if !samples.iter().any(needs) {
        return None;
    }
    let mut out = samples.to_vec();
    let mut fill = HeightFill::default();
    let mut i = 0;
    while i < samples.len() {
        if samples[i].on_ground != Some(false) {
            i += 1;
            continue;
        }
        let first = i;
        while i < samples.len() && samples[i].on_ground == Some(false) {
            i += 1;
        }
        let last = i - 1;
        let reference = ground_reference(samples, first, last);
        for s in out[first..=last].iter_mut() {
            if s.height_above_runway_m.is_some() {
                continue;
            }
            match reference {
                Some(p0) if s.pressure_altitude_m.is_finite() => {
                    s.height_above_runway_m = Some(height_from_pressure_altitude(
                        on_ground_height_m,
                        s.pressure_altitude_m,
                        p0,
                    ));
                    fill.derived_frames += 1;
                }
                _ => fill.missing_frames += 1,
            }
        }
        if let Some(p0) = reference {
            fill.references_m.push(p0);
        }
    }
    Some((out, fill))
}

/// The median pressure altitude of the on-ground frames within the window
/// of the airborne run `first..=last`'s nearer end: after it (touchdown)
/// when there are such frames, else before it (lift-off).
fn ground_reference(samples: &[FdrSample], first: usize, last: usize) -> Option<f64> {
    let ground = |s: &&FdrSample| s.on_ground == Some(true) && s.pressure_altitude_m.is_finite();
    let t_end = samples[last].time_s;
    let after: Vec<f64> = samples[last + 1..]
        .iter()
        .take_while(|s| s.time_s - t_end <= REFERENCE_WINDOW_S)
        .filter(ground)
        .map(|s| s.pressure_altitude_m)
        .collect();
    let t_start = samples[first].time_s;
    let before = || -> Vec<f64> {
        samples[..first]
            .iter()
            .rev()
            .take_while(|s| t_start - s.time_s <= REFERENCE_WINDOW_S)
            .filter(ground)
            .map(|s| s.pressure_altitude_m)
            .collect()
    };
    let mut v = if after.is_empty() { before() } else { after };
    if v.is_empty() {
        return None;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    Some(if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frame(t: f64, on_ground: bool, palt: f64) -> FdrSample {
        FdrSample {
            time_s: t,
            on_ground: Some(on_ground),
            pressure_altitude_m: palt,
            ..FdrSample::default()
        }
    }

    #[test]
    fn approach_heights_are_referenced_to_the_touchdown() {
        // 10 s descending at 2 m/s to a runway at 300 m pressure altitude,
        // then 10 s on the ground with the pressure altitude scattered
        // about it.
        let mut s: Vec<FdrSample> = (0..10)
            .map(|i| frame(i as f64, false, 320.0 - 2.0 * i as f64))
            .collect();
        s.extend((10..20).map(|i| frame(i as f64, true, 300.0 + if i % 2 == 0 { 1.5 } else { -1.5 })));
        let (out, fill) = airborne_heights(&s, 1.15).expect("airborne frames lack a height");
        assert_eq!(fill.derived_frames, 10);
        assert_eq!(fill.missing_frames, 0);
        assert_eq!(fill.references_m, vec![300.0]);
        assert_eq!(out[0].height_above_runway_m, Some(1.15 + 20.0));
        assert_eq!(out[9].height_above_runway_m, Some(1.15 + 2.0));
        // The ground frames are untouched: the gear's height, not a
        // barometric one.
        assert!(out[10..].iter().all(|f| f.height_above_runway_m.is_none()));
    }

    #[test]
    fn the_height_formula_clamps_below_the_runway_and_passes_nan() {
        assert_eq!(height_from_pressure_altitude(1.5, 330.0, 300.0), 31.5);
        // A static-source reading below the runway: on the ground height.
        assert_eq!(height_from_pressure_altitude(1.5, 297.0, 300.0), 1.5);
        assert!(height_from_pressure_altitude(1.5, f64::NAN, 300.0).is_nan());
        assert!(height_from_pressure_altitude(1.5, 300.0, f64::NAN).is_nan());
    }

    #[test]
    fn a_take_off_is_referenced_to_the_ground_roll_before_it() {
        let mut s: Vec<FdrSample> = (0..5).map(|i| frame(i as f64, true, 50.0)).collect();
        s.extend((5..10).map(|i| frame(i as f64, false, 50.0 + 10.0 * (i - 4) as f64)));
        let (out, fill) = airborne_heights(&s, 1.0).unwrap();
        assert_eq!(fill.references_m, vec![50.0]);
        assert_eq!(out[9].height_above_runway_m, Some(51.0));
    }

    #[test]
    fn recorded_heights_are_kept_and_a_run_without_ground_stays_without() {
        let mut s = vec![frame(0.0, false, 100.0), frame(1.0, false, 90.0)];
        s[0].height_above_runway_m = Some(42.0);
        // No on-ground frame at all: no reference.
        let (out, fill) = airborne_heights(&s, 1.0).unwrap();
        assert_eq!(out[0].height_above_runway_m, Some(42.0));
        assert_eq!(out[1].height_above_runway_m, None);
        assert_eq!((fill.derived_frames, fill.missing_frames), (0, 1));
        // Every airborne frame has its height: nothing to do.
        s[1].height_above_runway_m = Some(40.0);
        assert!(airborne_heights(&s, 1.0).is_none());
        // A ground frame outside the window is not a reference.
        let far = vec![
            frame(0.0, false, 100.0),
            frame(REFERENCE_WINDOW_S + 1.0, true, 10.0),
        ];
        assert_eq!(airborne_heights(&far, 1.0).unwrap().1.missing_frames, 1);
    }
}
