//! `sensitivity` at a tiny size. Physics: a +10 % mass error moves the mean
//! mu as the linearised equilibrium predicts (the estimated tyre force
//! changes by 0.1 m f, put into runway axes); more drag in the file takes
//! friction away; the CG position moves load between nose and mains but not
//! the aircraft-level mu; the uncertainty model's drag term is the slope.

use estimator::{Runway, Vec3};
use runway_friction_analysis::case::{score, truth_at, Context};
use runway_friction_analysis::sensitivity::{self, accuracy_needed, SensitivityConfig};
use runway_friction_analysis::thesis::ThesisFigures;
use runway_friction_analysis::Param;
use runway_friction_sim::{CrosswindProfile, FdrConfig};

#[test]
fn ten_percent_mass_error_moves_mean_mu_as_the_linearisation_predicts() {
    let ctx = Context::default();
    let fdr = FdrConfig::appendix_m();
    let run = ctx.simulate("dry", CrosswindProfile::None, 1).unwrap();
    let frames = ctx.record(&run, &fdr).unwrap();
    let ec = ctx.estimator_config(&run, &fdr).unwrap();
    let nominal = ctx.step.estimate(&ctx.aircraft, &ec, &frames).unwrap();
    let (mut heavy_ac, mut heavy_frames) = (ctx.aircraft.clone(), frames.clone());
    Param::Mass.apply(0.10, &mut heavy_ac, &mut heavy_frames);
    let heavy = ctx.step.estimate(&heavy_ac, &ec, &heavy_frames).unwrap();
    let measured = score(&run, &heavy).mu_est_full_braking - score(&run, &nominal).mu_est_full_braking;

    // Linearisation: the estimated tyre force is m f - aero - thrust, so a
    // mass error dm adds dm f to it, f the true specific force (from the
    // simulator, not the estimator). In runway axes, along the heading and the
    // normal, mu = F / N moves by (dF - mu dN) / N at the estimator's own
    // operating point (its mu and N: the two terms nearly cancel, so the
    // truth's mu, 1.5 % off the estimate, would not do).
    let s = &run.summary;
    let mut sum = 0.0;
    let mut n = 0;
    for e in nominal
        .iter()
        .filter(|e| e.valid && e.time_s >= s.full_braking_start_s && e.time_s <= s.full_braking_end_s)
    {
        let t = truth_at(&run.truth, e.time_s).unwrap();
        let c_rb = t.attitude_runway.body_to::<Runway>();
        let df = c_rb * (t.specific_force_body_mps2 * (0.10 * t.mass_kg));
        let x = c_rb * Vec3::new(1.0, 0.0, 0.0);
        let (s_h, c_h) = x.y().atan2(x.x()).sin_cos();
        let dx = -(df.x() * c_h + df.y() * s_h);
        let dn = -df.z();
        sum += (dx - e.mu_longitudinal * dn) / e.total_normal_load_n;
        n += 1;
    }
    let predicted = sum / n as f64;
    assert!(predicted.abs() > 2e-4, "the effect is measurable: {predicted}");
    assert!(
        measured * predicted > 0.0 && (measured - predicted).abs() <= 0.2 * predicted.abs(),
        "+10 % mass: measured change of mean mu {measured:+.6}, linearised {predicted:+.6}"
    );
}

#[test]
fn drag_takes_friction_away_cg_moves_only_the_load_split_and_the_model_gives_the_slope() {
    let ctx = Context::default();
    let cfg = SensitivityConfig {
        surfaces: vec!["wet".into()],
        params: vec![Param::Drag, Param::CgLongitudinal, Param::Mass],
        fractions: vec![-0.1, 0.1],
        ..SensitivityConfig::default()
    };
    let r = sensitivity::run(&ctx, &cfg).unwrap();
    assert_eq!(r.points.len(), 3 * 3, "zero is added to the fractions");
    assert!(r
        .points
        .iter()
        .filter(|p| p.fraction == 0.0)
        .all(|p| p.change_full_braking == 0.0));
    let ranks: Vec<usize> = r.params.iter().map(|p| p.rank).collect();
    assert_eq!(ranks, vec![1, 2, 3]);
    assert!(r
        .params
        .windows(2)
        .all(|w| w[0].max_abs_change >= w[1].max_abs_change));
    let get = |p: Param| r.params.iter().find(|s| s.param == p).unwrap();
    let drag = get(Param::Drag);
    // More drag in the file explains more of the deceleration: less tyre friction.
    assert!(drag.slopes[0].slope < -0.02, "{:?}", drag.slopes);
    let model = drag.slopes[0].model_abs_slope.unwrap();
    assert!(
        (model - drag.slopes[0].slope.abs()).abs() < 0.05 * model,
        "drag: model |slope| {model}, measured {}",
        drag.slopes[0].slope
    );
    // The CG moves the load between nose and mains: the main-gear braking mu
    // changes, the total friction over the total load does not.
    let cg = get(Param::CgLongitudinal);
    assert!(
        cg.max_abs_change < 1e-9,
        "aircraft-level mu moved by {}",
        cg.max_abs_change
    );
    assert!(
        cg.max_abs_change_braking > 1e-3,
        "braking mu moved by {}",
        cg.max_abs_change_braking
    );
    assert!(cg.slopes[0].model_abs_slope.is_none());
    assert_eq!(cg.accuracy_needed, None);

    let dir = tempfile::tempdir().unwrap();
    let w = r.write(dir.path(), &ThesisFigures::builtin()).unwrap();
    let rows = csv::Reader::from_path(dir.path().join("sensitivity.csv"))
        .unwrap()
        .records()
        .count();
    assert_eq!(rows, r.points.len());
    assert_eq!(w.plots.len(), 1);
    assert!(
        dir.path().join("sensitivity_wet.png").exists() && dir.path().join("sensitivity_wet.svg").exists()
    );
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("summary.json")).unwrap()).unwrap();
    assert_eq!(json["params"][0]["rank"], 1);
}

#[test]
fn accuracy_needed_interpolates_the_threshold_crossing() {
    // |change| = 0.2 f: crosses 1 % at f = 5 % on both sides.
    let curve: Vec<(f64, f64)> = (-5..=5)
        .map(|i| (i as f64 * 0.05, 0.2 * i as f64 * 0.05))
        .collect();
    let a = accuracy_needed(&curve, 0.01).unwrap();
    assert!((a - 0.05).abs() < 1e-12, "{a}");
    // Asymmetric: the worse side decides.
    let curve = vec![(-0.2, -0.005), (0.0, 0.0), (0.1, 0.02)];
    assert!((accuracy_needed(&curve, 0.01).unwrap() - 0.05).abs() < 1e-12);
    // Never crossed.
    assert_eq!(
        accuracy_needed(&[(-0.25, 0.001), (0.0, 0.0), (0.25, 0.002)], 0.01),
        None
    );
}

#[test]
fn sideslip_matters_only_with_a_crosswind() {
    let ctx = Context::default();
    let base = SensitivityConfig {
        surfaces: vec!["snow-ice".into()],
        params: vec![Param::Sideslip],
        fractions: vec![-0.25, 0.25],
        ..SensitivityConfig::default()
    };
    let calm = sensitivity::run(&ctx, &base).unwrap();
    assert_eq!(
        calm.params[0].max_abs_change, 0.0,
        "no sideslip, nothing to scale"
    );
    let windy = sensitivity::run(
        &ctx,
        &SensitivityConfig {
            crosswind: CrosswindProfile::Steady,
            ..base
        },
    )
    .unwrap();
    assert_eq!(windy.crosswind, "steady");
    assert!(
        windy.params[0].max_abs_change > 1e-3,
        "a 25 % sideslip error in a 10 kt crosswind: {}",
        windy.params[0].max_abs_change
    );
}
