//! `rate-sweep` at a tiny size: structure, the lowest-rate rule, and physics
//! (a coarser recorder moves the smoothed average further from the 50 Hz one).

use runway_friction_analysis::rate_sweep::{self, RateSweepConfig};
use runway_friction_analysis::thesis::ThesisFigures;
use runway_friction_analysis::Context;

#[test]
fn coarser_recorder_moves_the_average_and_the_lowest_rate_follows_the_table() {
    let ctx = Context::default();
    let cfg = RateSweepConfig {
        surfaces: vec!["dry".into()],
        rates_hz: vec![8.0, 50.0, 1.0],
        ..RateSweepConfig::default()
    };
    let r = rate_sweep::run(&ctx, &cfg).unwrap();
    assert_eq!(r.reference_rate_hz, 50.0, "the highest rate is the reference");
    assert_eq!(r.points.len(), 3 * 2);
    let at = |rate: f64, filtered: bool| {
        r.points
            .iter()
            .find(|p| p.rate_hz == rate && p.filtered == filtered)
            .unwrap()
    };
    assert_eq!(at(50.0, true).change_full_braking, 0.0);
    assert_eq!(at(50.0, true).filter_window_frames, 51, "1 s at 50 Hz");
    assert_eq!(at(50.0, false).filter_window_frames, 3);
    assert_eq!(at(1.0, true).filter_window_frames, 5, "at least 5 frames");
    // With the filters, 1 Hz frames (a 4 s window) smear the brake application.
    let (c8, c1) = (
        at(8.0, true).change_full_braking,
        at(1.0, true).change_full_braking,
    );
    assert!(
        c1.abs() > 3.0 * c8.abs() && c1.abs() > 0.005,
        "8 Hz {c8:+.5}, 1 Hz {c1:+.5}"
    );
    // The lowest rate at each threshold is what the points say.
    for l in &r.lowest {
        let ok = |rate: f64| at(rate, l.filtered).change_full_braking.abs() <= l.threshold;
        let expect = if ok(8.0) && ok(1.0) {
            Some(1.0)
        } else if ok(8.0) {
            Some(8.0)
        } else {
            None
        };
        assert_eq!(l.lowest_rate_hz, expect, "{l:?}");
    }
    let dir = tempfile::tempdir().unwrap();
    r.write(dir.path(), &ThesisFigures::builtin()).unwrap();
    let rows = csv::Reader::from_path(dir.path().join("rate_sweep.csv"))
        .unwrap()
        .records()
        .count();
    assert_eq!(rows, 6);
    let md = std::fs::read_to_string(dir.path().join("lowest_rate.md")).unwrap();
    assert!(md.contains("(thesis, abstract"), "{md}");
    let png = std::fs::read(dir.path().join("rate_sweep.png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
}
