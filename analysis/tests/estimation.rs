//! `estimation` at a tiny size: structure, outputs, and physics (more noise
//! never improves the error; a crosswind gives a lateral mu the estimate
//! follows, calm gives none).

use runway_friction_analysis::estimation::{self, EstimationConfig};
use runway_friction_analysis::thesis::ThesisFigures;
use runway_friction_analysis::Context;
use runway_friction_sim::{CrosswindProfile, FdrConfig};

#[test]
fn more_noise_never_improves_the_error_and_crosswind_gives_lateral_mu() {
    let ctx = Context::default();
    let mut fdr = FdrConfig::appendix_m();
    // Exact words: with quantisation, noise dithers the resolution bias away
    // and can improve an average; the claim is about noise alone.
    fdr.quantise = false;
    let cfg = EstimationConfig {
        surfaces: vec!["wet".into()],
        crosswinds: vec![CrosswindProfile::Steady],
        noise_scales: vec![1.0, 2.0, 4.0],
        seed: 5,
        fdr,
    };
    let r = estimation::run(&ctx, &cfg).unwrap();
    assert_eq!(r.cases.len(), 5, "baseline, three noise levels, one crosswind");
    let rms = |k: f64| {
        r.cases
            .iter()
            .find(|c| c.crosswind == "none" && c.noise_scale == k)
            .unwrap()
            .score
            .rms_error_ground_roll
    };
    let levels = [rms(0.0), rms(1.0), rms(2.0), rms(4.0)];
    for w in levels.windows(2) {
        assert!(
            w[1] > w[0],
            "RMS instantaneous error must grow with the noise: {levels:?}"
        );
    }
    // The noise is really there: four times the sigma is clearly worse.
    assert!(levels[3] > 1.2 * levels[0], "{levels:?}");
    // Variances are printed for every recorded parameter.
    assert!(r.noise.len() >= 15);
    for n in &r.noise {
        assert!(
            n.sigma > 0.0 && (n.variance - n.sigma * n.sigma).abs() < 1e-15,
            "{n:?}"
        );
    }
    let calm = r.baseline("wet").unwrap();
    assert!(
        calm.score.mu_lateral_true_ground_roll.abs() < 2e-3,
        "{:?}",
        calm.score
    );
    assert!(
        calm.score.mu_lateral_est_ground_roll.abs() < 2e-3,
        "{:?}",
        calm.score
    );
    let wind = r.cases.iter().find(|c| c.crosswind == "steady").unwrap();
    let (t, e) = (
        wind.score.mu_lateral_true_ground_roll,
        wind.score.mu_lateral_est_ground_roll,
    );
    assert!(t.abs() > 0.01, "a 10 kt crosswind loads the tyres sideways: {t}");
    assert!(
        (e - t).abs() < 0.25 * t.abs(),
        "lateral mu true {t}, estimated {e}"
    );

    // Outputs: table CSV + MD, plot PNG + SVG, JSON, all parse.
    let dir = tempfile::tempdir().unwrap();
    let w = r.write(dir.path(), &ThesisFigures::builtin()).unwrap();
    let mut csv = csv::Reader::from_path(dir.path().join("estimation.csv")).unwrap();
    assert_eq!(csv.headers().unwrap().len(), w.tables[0].header.len());
    assert_eq!(csv.records().count(), r.cases.len());
    let md = std::fs::read_to_string(dir.path().join("estimation.md")).unwrap();
    assert!(md.contains("| wet | no noise (baseline) |"), "{md}");
    assert!(
        md.contains("(thesis, "),
        "the thesis's figures are labelled: {md}"
    );
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("summary.json")).unwrap()).unwrap();
    assert_eq!(json["cases"].as_array().unwrap().len(), 5);
    assert_eq!(json["noise"].as_array().unwrap().len(), r.noise.len());
    let png = std::fs::read(dir.path().join("mu_time.png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    let svg = std::fs::read_to_string(dir.path().join("mu_time.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
}
