//! The importer's main test: a simulated landing written as a docket-style
//! CSV (multi-rate Appendix M channels with per-channel offsets, g and
//! degrees, magnetic heading, CAS, discretes as words) comes back through
//! `estimate` to within 1 % of the estimate from the recorder's clean frames.

mod common;

use runway_friction_ingest::{estimate_file, EstimateOptions, Mapping};

fn round_trip(quantise: bool) {
    let l = common::landing(quantise);
    let (csv, map) = common::docket(&l, &format!("landing-q{}.csv", quantise as u8));
    let mapping = Mapping::from_toml_str(&map, "docket.map.toml").unwrap();
    let out = estimate_file(
        &csv,
        &mapping,
        &l.aircraft,
        "bizjet",
        &EstimateOptions {
            runway_heading_true_deg: Some(l.scenario.runway.orientation.heading_rad.to_degrees()),
            runway_length_m: Some(l.scenario.runway.length_m),
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(
        out.report.frames.rate_hz, 8.0,
        "frame rate from the 8 Hz normal acceleration"
    );
    assert_eq!(out.report.events.len(), 1, "{}", out.text);
    let ev = &out.report.events[0];
    assert_eq!(ev.kind, runway_friction_ingest::events::EventKind::Landing);
    let td = ev.touchdown_time_s.unwrap();
    assert!(
        (td - l.result.summary.touchdown_time_s).abs() < 0.3,
        "touchdown {td} vs {}",
        l.result.summary.touchdown_time_s
    );
    let (a, b) = (
        l.result.summary.full_braking_start_s,
        l.result.summary.full_braking_end_s,
    );
    for (what, f) in [
        (
            "mu_longitudinal",
            (|e: &estimator::Estimate| e.mu_longitudinal) as fn(&estimator::Estimate) -> f64,
        ),
        ("mu_braking", |e: &estimator::Estimate| e.mu_braking),
    ] {
        let (clean, nc) = common::mean_in(l.clean.iter().copied(), a, b, f);
        let (docket, nd) = common::mean_in(out.frames.iter().map(|f| f.estimate), a, b, f);
        let err = (docket - clean) / clean;
        eprintln!("quantised {quantise}: {what} full braking: clean frames {clean:.4} ({nc}), docket {docket:.4} ({nd}), {:+.3} %", 100.0 * err);
        assert!(nd + 2 >= nc, "as many valid frames: {nd} vs {nc}");
        assert!(
            err.abs() < 0.01,
            "{what}: docket {docket} vs clean {clean}: {:+.2} %",
            100.0 * err
        );
    }
    // The docket's slow channels were interpolated on their own time
    // stamps: nothing is held, so the held-parameter reconstruction
    // (estimator::held) leaves the frames as they are and says nothing.
    assert!(
        !out.report
            .assumptions
            .iter()
            .any(|a| a.contains("held slow parameters")),
        "{:?}",
        out.report.assumptions
    );
    // Every input is accounted for; the derived ones say so.
    let src = |i: &str| out.report.inputs.iter().find(|s| s.input == i).map(|s| s.source);
    assert_eq!(src("heading_true"), Some("derived"));
    assert_eq!(src("tas"), Some("derived"));
    assert_eq!(src("long_accel"), Some("recorded"));
    // The antiskid discrete decides friction-limited during full braking.
    let first = &ev.thirds[0];
    assert_eq!(first.figure, "friction_limited", "{}", out.text);
    assert!(first.rwycc.is_some());
}

#[test]
fn docket_export_round_trips_within_one_percent_exact() {
    round_trip(false);
}

#[test]
fn docket_export_round_trips_within_one_percent_quantised() {
    round_trip(true);
}
