//! The thesis's landing (section 4.1) on the three built-in surfaces, and
//! the estimator fed by the recorder.
//!
//! Landings are cached per configuration so each runs once per test binary.
//! In a debug build one landing takes 2-4 s; the whole file well under 20 s
//! on two cores.

use estimator::Aircraft;
use runway_friction_sim::tyre::cornering::available_mu;
use runway_friction_sim::tyre::{Surface, Tyre};
use runway_friction_sim::{
    run_landing, CrosswindProfile, FdrConfig, LandingResult, RunOptions, Scenario, Summary,
};
use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
enum Fdr {
    /// 50 Hz recorder, Appendix M resolutions, no noise.
    HighRate50,
    /// 50 Hz, exact values, radio height recorded, on the truth of the
    /// 1 kHz single-rate reference scheme (no integration error in the figure).
    Exact50Reference,
}

type Cache = Mutex<HashMap<(String, Fdr, CrosswindProfile), Arc<OnceLock<LandingResult>>>>;

fn landing(surface: &str, fdr: Fdr, wind: CrosswindProfile) -> LandingResult {
    static CACHE: OnceLock<Cache> = OnceLock::new();
    let cell = {
        let mut map = CACHE.get_or_init(Default::default).lock().unwrap();
        map.entry((surface.to_string(), fdr, wind)).or_default().clone()
    };
    cell.get_or_init(|| {
        let ac = Aircraft::default_bizjet();
        let mut sc = Scenario::thesis(Surface::builtin(surface).unwrap());
        sc.landing.crosswind = wind;
        let exact = fdr == Fdr::Exact50Reference;
        if exact {
            sc.landing.step_rate_hz = 1000.0;
            sc.landing.wheel_substeps = 1;
        }
        let mut f = FdrConfig::high_rate(50.0);
        if exact {
            f.quantise = false;
            f.record_aero_height = true;
        }
        let mut opts = RunOptions {
            fdr: f,
            seed: 7,
            keep_truth: true,
            ..RunOptions::default()
        };
        if exact {
            // Noise-free frames: the shortest window follows the dynamics
            // best (the default 1 s span is chosen for recorder noise).
            opts.estimator.filter_window_samples = 9;
        }
        run_landing(&ac, &sc, &opts, |_| {}).unwrap()
    })
    .clone()
}

fn summary(surface: &str) -> Summary {
    landing(surface, Fdr::HighRate50, CrosswindProfile::None).summary
}

#[test]
fn stopping_distance_and_friction_are_ordered_dry_wet_snow_ice() {
    let (d, w, s) = (summary("dry"), summary("wet"), summary("snow-ice"));
    assert!(d.stopping_distance_m < w.stopping_distance_m && w.stopping_distance_m < s.stopping_distance_m);
    assert!(d.mu_true_mean_full_braking > w.mu_true_mean_full_braking);
    assert!(w.mu_true_mean_full_braking > s.mu_true_mean_full_braking);
    assert!(w.mu_true_mean_ground_roll > s.mu_true_mean_ground_roll);
    for x in [&d, &w, &s] {
        assert!(
            x.touchdown_time_s < 1.0,
            "{}: touchdown at {} s",
            x.surface,
            x.touchdown_time_s
        );
        assert!((x.full_braking_start_s - 2.7).abs() < 0.01);
        assert!(!x.overrun);
    }
}

/// What the thesis's numbers imply and this aircraft can be held to: the
/// ratio of wet to dry aircraft-level friction during full braking (thesis
/// 0.42144 / 0.56276 = 0.749), which is set by the tyre model and the
/// antiskid, not by the aircraft's load distribution.
#[test]
fn wet_to_dry_full_braking_ratio_matches_the_thesis_within_5_percent() {
    let r = summary("wet").mu_true_mean_full_braking / summary("dry").mu_true_mean_full_braking;
    let thesis = 0.42144 / 0.56276;
    assert!((r / thesis - 1.0).abs() < 0.05, "ratio {r} vs thesis {thesis}");
}

/// The thesis's ground-roll averages (dry 0.37248, wet 0.30115) within 10 %.
#[test]
fn thesis_ground_roll_figures_within_10_percent() {
    let (d, w) = (summary("dry"), summary("wet"));
    let d_err = d.mu_true_mean_ground_roll / 0.37248 - 1.0;
    let w_err = w.mu_true_mean_ground_roll / 0.30115 - 1.0;
    assert!(
        d_err.abs() < 0.10,
        "dry ground roll {} ({:+.1} %)",
        d.mu_true_mean_ground_roll,
        100.0 * d_err
    );
    assert!(
        w_err.abs() < 0.10,
        "wet ground roll {} ({:+.1} %)",
        w.mu_true_mean_ground_roll,
        100.0 * w_err
    );
}

/// The thesis's full-braking averages (dry 0.56276, wet 0.42144): a known
/// gap of 10-13 % (docs/simulator.md). The main gear brake at the tyre
/// model's peak (next test) and the tyre model matches the thesis's tables
/// within 2 %; what is left is the load carried by the unbraked nose wheel,
/// set by the CG height over the wheelbase of an aircraft whose geometry the
/// thesis does not publish. This bound holds the gap where it is measured.
#[test]
fn thesis_full_braking_figures_known_gap_stays_below_15_percent() {
    let (d, w) = (summary("dry"), summary("wet"));
    let d_err = d.mu_true_mean_full_braking / 0.56276 - 1.0;
    let w_err = w.mu_true_mean_full_braking / 0.42144 - 1.0;
    assert!(
        d_err.abs() < 0.15,
        "dry full braking {} ({:+.1} %)",
        d.mu_true_mean_full_braking,
        100.0 * d_err
    );
    assert!(
        w_err.abs() < 0.15,
        "wet full braking {} ({:+.1} %)",
        w.mu_true_mean_full_braking,
        100.0 * w_err
    );
}

/// During full braking the antiskid holds the main wheels near the peak of
/// the tyre model's slip curve: main-gear braking coefficient between 85 %
/// and 100.5 % of the peak available at the instantaneous speed.
#[test]
fn antiskid_brakes_the_mains_near_the_tyre_peak_on_every_surface() {
    let ac = Aircraft::default_bizjet();
    let t = &ac.gear.left.tyre;
    let tyre = Tyre {
        diameter_m: t.diameter_m,
        width_m: t.width_m,
        inflation_pressure_pa: t.inflation_pressure_pa,
    };
    for s in ["dry", "wet", "snow-ice"] {
        let surface = Surface::builtin(s).unwrap();
        let r = landing(s, Fdr::HighRate50, CrosswindProfile::None);
        let (mut eff, mut n) = (0.0, 0);
        for tr in r.truth.iter().filter(|t| t.full_braking && t.time_s > 3.2) {
            for g in &tr.gear[1..] {
                eff += g.mu_x / available_mu(&surface, tr.ground_speed_mps, &tyre);
                n += 1;
            }
        }
        let eff = eff / n as f64;
        assert!((0.85..=1.005).contains(&eff), "{s}: antiskid efficiency {eff}");
    }
}

/// The acceptance check of the estimator: fed the recorder at 50 Hz with
/// Appendix-M quantisation and no noise, its full-braking average is within
/// 1 % of the truth on all three surfaces.
#[test]
fn estimator_at_50_hz_reproduces_the_full_braking_mu_within_1_percent() {
    for s in ["dry", "wet", "snow-ice"] {
        let x = summary(s);
        let e = x.mu_est_error_full_braking;
        assert!(
            e.abs() < 0.01,
            "{s}: estimate {} vs truth {} ({:+.3} %)",
            x.mu_est_mean_full_braking,
            x.mu_true_mean_full_braking,
            100.0 * e
        );
        assert!(x.valid_estimates > 300);
    }
}

/// With exact (unquantised) recording and the radio height of the
/// aerodynamic reference recorded, what is left is the estimator's model of
/// the aircraft: its linear build-up under-predicts the truth's drag and
/// lift during braking by a few percent (tests/truth_model.rs), so it
/// over-estimates mu, by +0.06 / +0.28 / +0.79 % dry / wet / snow-ice
/// (docs/simulator.md; an absolute error of 0.0003-0.0017 in mu, hence
/// larger relative to a low mu). Measured on the 1 kHz single-rate
/// reference truth: the default scheme's own error in the mean true mu
/// (+0.09 % dry, docs/simulator.md "Step-size study") is larger than the
/// dry model gap. A one-sided band: the sign is the model gap's, the bound
/// the documented figure with a quarter of margin.
#[test]
fn estimator_with_exact_recording_overestimates_by_the_model_gap_only() {
    for (s, documented) in [("dry", 0.0006), ("wet", 0.0028), ("snow-ice", 0.0079)] {
        let x = landing(s, Fdr::Exact50Reference, CrosswindProfile::None).summary;
        let e = x.mu_est_error_full_braking;
        assert!(
            e > 0.0 && e < 1.25 * documented,
            "{s}: {:+.4} % (documented {:+.2} %)",
            100.0 * e,
            100.0 * documented
        );
    }
}

/// Steady 10 kt crosswind from the right: the nose-wheel steering holds the
/// centre line, the tyres push right against the aerodynamic side force,
/// and the estimator sees the lateral friction with the right sign and size.
#[test]
fn steady_crosswind_is_held_and_the_lateral_friction_is_estimated() {
    let r = landing("wet", Fdr::HighRate50, CrosswindProfile::Steady);
    let x = &r.summary;
    assert!(
        x.max_lateral_deviation_m < 2.0,
        "lateral deviation {} m",
        x.max_lateral_deviation_m
    );
    assert!(
        x.mu_lateral_true_mean_ground_roll > 0.02,
        "lateral mu {}",
        x.mu_lateral_true_mean_ground_roll
    );
    let rel = x.mu_lateral_est_mean_ground_roll / x.mu_lateral_true_mean_ground_roll - 1.0;
    assert!(rel.abs() < 0.2, "lateral estimate off by {:+.1} %", 100.0 * rel);
    assert!(x.mu_est_error_full_braking.abs() < 0.02);
}

/// Truth is recorded at every step, the FDR only at its frames, and the
/// summary's averages are the means of the truth over the phases.
#[test]
fn summary_averages_are_the_truth_phase_means() {
    let r = landing("dry", Fdr::HighRate50, CrosswindProfile::None);
    let s = &r.summary;
    let fb: Vec<f64> = r
        .truth
        .iter()
        .filter(|t| t.full_braking)
        .map(|t| t.mu_true)
        .collect();
    let m = fb.iter().sum::<f64>() / fb.len() as f64;
    assert!((m - s.mu_true_mean_full_braking).abs() < 1e-12);
    let dt = 1.0 / s.step_rate_hz;
    assert!((s.full_braking_end_s - s.full_braking_start_s - (fb.len() - 1) as f64 * dt).abs() < 1e-6);
    assert!((r.frames.len() as f64 - s.stop_time_s * 50.0).abs() <= 2.0);
    assert!(s.braking_action.as_ref().unwrap().rwycc == 5);
    // Touchdown to stop, and the stop is below 2 kt.
    let last = r.truth.last().unwrap();
    assert!(last.ground_speed_mps < 2.0 * 1852.0 / 3600.0);
}

/// A 1 % downhill runway heading 270 deg (a scenario file): gravity along
/// the runway takes g sin(0.573 deg) = 0.098 m/s^2 off the braking
/// deceleration, and the estimator, told the gradient, still recovers the
/// coefficient within 1 %. (The stopping distance from touchdown is no
/// measure here: on a falling runway the aircraft floats longer and touches
/// down slower.)
#[test]
fn downhill_runway_from_a_scenario_file_costs_deceleration_and_is_estimated() {
    let opts = RunOptions {
        fdr: FdrConfig::high_rate(50.0),
        keep_truth: true,
        ..RunOptions::default()
    };
    let run = |text: &str| {
        let sc = Scenario::from_toml_str(text, "runway.toml", None).unwrap();
        run_landing(&Aircraft::default_bizjet(), &sc, &opts, |_| {}).unwrap()
    };
    let down = run("[runway]\nheading_deg = 270.0\ngradient_percent = -1.0\nsurface = \"dry\"\n");
    let level = run("[runway]\nheading_deg = 270.0\nsurface = \"dry\"\n");
    // Mean deceleration over full braking.
    let decel = |r: &runway_friction_sim::LandingResult| {
        let fb: Vec<_> = r.truth.iter().filter(|t| t.full_braking).collect();
        let (a, b) = (fb[0], fb[fb.len() - 1]);
        (a.ground_speed_mps - b.ground_speed_mps) / (b.time_s - a.time_s)
    };
    let loss = decel(&level) - decel(&down);
    let g_along = 9.80665 * (0.01f64).atan().sin();
    assert!(
        (loss - g_along).abs() < 0.3 * g_along,
        "deceleration lost {loss} m/s^2, gravity {g_along}"
    );
    let x = down.summary;
    // Friction itself hardly changes (normal load cos(0.6 deg)).
    assert!((x.mu_true_mean_full_braking / level.summary.mu_true_mean_full_braking - 1.0).abs() < 0.01);
    assert!(
        x.mu_est_error_full_braking.abs() < 0.01,
        "{:+.3} %",
        100.0 * x.mu_est_error_full_braking
    );
}

/// Inside a landing, below the antiskid's 25 kt hand-over the mains get 25 %
/// of the pilot's full command (no slip regulation), the full-braking phase
/// has ended, and the wheels keep turning to the stop.
#[test]
fn below_25_kt_the_antiskid_hands_over_to_a_quarter_of_the_command() {
    use runway_friction_sim::antiskid::{ANTISKID_MIN_SPEED_MPS, LOW_SPEED_BRAKE_FRACTION};
    let r = landing("wet", Fdr::HighRate50, CrosswindProfile::None);
    let slow: Vec<_> = r
        .truth
        .iter()
        .filter(|t| t.brake_command_pilot == 1.0 && t.ground_speed_mps < ANTISKID_MIN_SPEED_MPS - 0.5)
        .collect();
    assert!(slow.len() > 500, "{} samples below 25 kt", slow.len());
    for t in &slow {
        assert!(
            !t.full_braking,
            "t = {}: still full braking at {} m/s",
            t.time_s, t.ground_speed_mps
        );
        for g in &t.gear[1..] {
            assert!(!g.antiskid_active);
            assert!(
                (g.brake_command - LOW_SPEED_BRAKE_FRACTION).abs() < 1e-12,
                "command {}",
                g.brake_command
            );
            assert!(
                g.slip_ratio < 0.2,
                "slip {} at {} m/s",
                g.slip_ratio,
                t.ground_speed_mps
            );
        }
    }
    assert!(r.summary.full_braking_end_s < slow[0].time_s + 1e-9);
}
