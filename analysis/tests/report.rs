//! `report` at a tiny size, and the output writers on their own: the report
//! embeds plots that exist, labels the thesis's figures, and its summary
//! parses; tables round-trip through CSV; plots are valid PNG and SVG; the
//! thesis-figures file loads and rejects a bad entry by name.

use runway_friction_analysis::estimation::EstimationConfig;
use runway_friction_analysis::monte_carlo::MonteCarloConfig;
use runway_friction_analysis::plot::{
    histogram, line_plot, Histogram, LinePlot, Series, SeriesLabelPosition,
};
use runway_friction_analysis::rate_sweep::RateSweepConfig;
use runway_friction_analysis::report::{self, ReportConfig};
use runway_friction_analysis::sensitivity::SensitivityConfig;
use runway_friction_analysis::table::{sig, Table};
use runway_friction_analysis::thesis::ThesisFigures;
use runway_friction_analysis::{Context, Param};
use runway_friction_sim::CrosswindProfile;

#[test]
fn tiny_report_embeds_existing_plots_and_the_thesis_figures() {
    let ctx = Context::default();
    let surfaces = vec!["dry".to_string()];
    let cfg = ReportConfig {
        estimation: EstimationConfig {
            surfaces: surfaces.clone(),
            crosswinds: vec![CrosswindProfile::Steady],
            noise_scales: vec![1.0],
            ..EstimationConfig::default()
        },
        rate_sweep: RateSweepConfig {
            surfaces: surfaces.clone(),
            rates_hz: vec![50.0, 8.0],
            ..RateSweepConfig::default()
        },
        sensitivity: SensitivityConfig {
            surfaces: surfaces.clone(),
            params: vec![Param::Mass, Param::Drag],
            fractions: vec![-0.1, 0.1],
            ..SensitivityConfig::default()
        },
        monte_carlo: MonteCarloConfig {
            surfaces,
            runs: 4,
            ..MonteCarloConfig::default()
        },
    };
    let dir = tempfile::tempdir().unwrap();
    let thesis = ThesisFigures::builtin();
    let (r, path) = report::run(
        &ctx,
        &cfg,
        &thesis,
        dir.path(),
        "runway-mu analyze report --out X",
    )
    .unwrap();
    let md = std::fs::read_to_string(&path).unwrap();
    assert!(md.contains("Reproduce with `runway-mu analyze report --out X`"));
    let mut images = 0;
    for part in md.split("](").skip(1) {
        let link = &part[..part.find(')').unwrap()];
        if link.ends_with(".png") || link.ends_with(".svg") {
            assert!(dir.path().join(link).exists(), "{link} is linked but not written");
            images += 1;
        }
    }
    assert!(images >= 8, "{images} plot links");
    for id in [
        "lowest_usable_rate_hz",
        "accuracy_for_1pct",
        "monte_carlo_worst_case",
        "mu_full_braking_dry",
    ] {
        let label = thesis
            .get(id)
            .unwrap()
            .label(id == "accuracy_for_1pct" || id == "monte_carlo_worst_case");
        assert!(md.contains(&label), "the report shows the thesis's {id}: {label}");
    }
    // Every figure of the thesis file is in the report, beside ours.
    for f in &thesis.figure {
        assert!(md.contains(&f.quantity), "{} missing from the report", f.id);
    }
    let row = md
        .lines()
        .find(|l| l.contains(&thesis.get("mu_full_braking_dry").unwrap().quantity))
        .unwrap();
    let truth = r.estimation.baseline("dry").unwrap().score.mu_true_full_braking;
    assert!(
        row.contains(&sig(truth, 5)),
        "our dry full-braking average beside the thesis's: {row}"
    );
    // The key findings come from the results.
    let worst = r.monte_carlo.stats[0].worst_abs_change;
    assert_eq!(r.findings.monte_carlo_worst_case[0].1, worst);
    assert_eq!(r.findings.ranking[0].0, r.sensitivity.params[0].name);
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("summary.json")).unwrap()).unwrap();
    assert_eq!(json["monte_carlo_runs"], 4);
    for sub in ["estimation", "rate-sweep", "sensitivity", "monte-carlo"] {
        assert!(dir.path().join(sub).join("summary.json").exists(), "{sub}");
    }
}

#[test]
fn tables_plots_and_the_thesis_file_are_valid() {
    let dir = tempfile::tempdir().unwrap();
    let mut t = Table::new("T", &["a", "b|c"]);
    t.push(vec!["1".into(), "x, \"y\"".into()]);
    t.write(dir.path(), "t").unwrap();
    let mut rd = csv::Reader::from_path(dir.path().join("t.csv")).unwrap();
    assert_eq!(rd.headers().unwrap(), vec!["a", "b|c"]);
    let rows: Vec<csv::StringRecord> = rd.records().map(|r| r.unwrap()).collect();
    assert_eq!(rows[0], vec!["1", "x, \"y\""]);
    assert_eq!(t.markdown(), "| a | b\\|c |\n|---|---|\n| 1 | x, \"y\" |\n");
    assert_eq!(sig(0.123456, 3), "0.123");
    assert_eq!(sig(2.5e-5, 2), "2.5e-5");
    assert_eq!(sig(3e-17, 3), "0");

    let p = LinePlot {
        title: "Test plot".into(),
        x_label: "x".into(),
        y_label: "y".into(),
        series: vec![Series::new(
            "line",
            vec![(0.5, 1.0), (5.0, 2.0), (50.0, f64::NAN)],
            0,
        )],
        log10_x: true,
        markers: true,
        y_range: None,
        legend: SeriesLabelPosition::UpperRight,
    };
    line_plot(dir.path(), "p", &p).unwrap();
    let png = std::fs::read(dir.path().join("p.png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    assert_eq!(&png[12..16], b"IHDR");
    let width = u32::from_be_bytes(png[16..20].try_into().unwrap());
    let height = u32::from_be_bytes(png[20..24].try_into().unwrap());
    assert_eq!((width, height), (1000, 650));
    let svg = std::fs::read_to_string(dir.path().join("p.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("Test plot") && svg.trim_end().ends_with("</svg>"));
    let h = Histogram {
        title: "H".into(),
        x_label: "v".into(),
        samples: vec![("a".into(), vec![1.0, 2.0, 2.5, 3.0])],
        bins: 3,
    };
    histogram(dir.path(), "h", &h).unwrap();
    assert!(std::fs::metadata(dir.path().join("h.png")).unwrap().len() > 1000);
    // Nothing to draw is an error naming the file, not a blank plot.
    let empty = LinePlot {
        series: vec![Series::new("none", vec![(f64::NAN, 1.0)], 0)],
        ..p
    };
    let e = line_plot(dir.path(), "e", &empty).unwrap_err().to_string();
    assert!(e.contains("e.png"), "{e}");

    let th = ThesisFigures::builtin();
    for id in [
        "mu_ground_roll_dry",
        "mu_full_braking_dry",
        "mu_ground_roll_wet",
        "mu_full_braking_wet",
        "lowest_usable_rate_hz",
        "accuracy_for_1pct",
        "monte_carlo_bound",
        "monte_carlo_worst_case",
    ] {
        let f = th.get(id).unwrap_or_else(|| panic!("{id} missing"));
        assert!(!f.source.is_empty());
        assert!(f.label(false).contains("(thesis, "), "{}", f.label(false));
    }
    assert_eq!(th.get("mu_full_braking_dry").unwrap().value, 0.56276);
    let bad =
        "[[figure]]\nid = \"x\"\nquantity = \"q\"\nvalue = 1.0\nrelation = \"roughly\"\nsource = \"p. 1\"\n";
    let e = ThesisFigures::from_toml_str(bad, "f.toml")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("f.toml") && e.contains("`x`") && e.contains("roughly"),
        "{e}"
    );
}
