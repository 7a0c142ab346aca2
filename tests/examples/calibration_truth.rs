//! Does self-calibration move the braking mu towards the truth? Approach
//! landings (Appendix M recorder with noise, the correct aircraft file),
//! the main-gear braking mu averaged over full braking, uncalibrated and
//! calibrated, against the truth's own main-gear tyre coefficient (the
//! mains' longitudinal friction over their normal load) over the same
//! interval: like against like. Per surface: the mean and worst error of
//! each, and the largest change calibration makes on the correct file
//! (issue 9's goal: < 0.3 %). `--transfer` applies the approach's lift,
//! drag, thrust and trim to the ground roll (the old single-configuration
//! calibration, `CalibrationConfig::airborne_to_ground`) for comparison.
//! `--exact` records without noise, quantisation or bias, `--no-bias`
//! without the accelerometer biases (the change on the correct file taken
//! apart: what calibration corrects of the recorder, and of the file).
//! `--ground-speed` fits the accelerometer biases on the ground speed too
//! (`calibrate::kinematic`).
//! `--truth-aero` gives the estimator the truth's own aerodynamic force and
//! moment (`use_external_aero`), `--truth-thrust-line` the truth's engine
//! geometry (its thrust line is 2.5 deg, the shipped file's 2.0 deg): with
//! both the model is right, and what calibration changes is what it fits
//! of the recorder.
//! `--incidence-sigma RAD` overrides the file's declared thrust-line sigma
//! (`uncertainty.thrust_incidence_rad`, the calibration's thrust-line
//! nuisance; 0 turns it off).
//! `--rr-sigma X` sets the rolling-resistance nuisance's one sigma (a
//! fraction of the file's, default 0.5).
//! `cargo run --release -p integration-tests --example calibration_truth -- [seeds] [--transfer] [--exact | --no-bias] [--ground-speed] [--truth-aero] [--truth-thrust-line] [--incidence-sigma RAD] [--rr-sigma X]`

use estimator::calibrate::CalibrationConfig;
use integration_tests::calibration::{
    approach_landing_with_truth_and_errors, compare_with_truth_model, describe, RecorderErrors, TruthModel,
};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let seeds: u64 = args
        .get(1)
        .filter(|a| !a.starts_with("--"))
        .map_or(3, |s| s.parse().expect("seeds: an integer"));
    let rr_sigma: Option<f64> = args.iter().position(|a| a == "--rr-sigma").map(|i| {
        args.get(i + 1)
            .and_then(|v| v.parse().ok())
            .expect("--rr-sigma needs a number")
    });
    let mut cal = CalibrationConfig {
        airborne_to_ground: args.iter().any(|a| a == "--transfer"),
        use_ground_speed: args.iter().any(|a| a == "--ground-speed"),
        ..CalibrationConfig::default()
    };
    if let Some(x) = rr_sigma {
        cal.rolling_resistance_sigma_fraction = x;
    }
    let errors = if args.iter().any(|a| a == "--exact") {
        RecorderErrors::None
    } else if args.iter().any(|a| a == "--no-bias") {
        RecorderErrors::NoiseAndQuantisation
    } else {
        RecorderErrors::All
    };
    let model = TruthModel {
        aero: args.iter().any(|a| a == "--truth-aero"),
        thrust_line: args.iter().any(|a| a == "--truth-thrust-line"),
        thrust_incidence_sigma_rad: args.iter().position(|a| a == "--incidence-sigma").map(|i| {
            args.get(i + 1)
                .and_then(|v| v.parse().ok())
                .expect("--incidence-sigma needs a value (rad)")
        }),
    };
    println!("recorder errors: {errors:?}; of the truth's own model given: {model:?}");
    println!("surface seed | truth main-tyre mu | uncalibrated (error) | calibrated (error) | change");
    for surface in ["dry", "wet", "snow-ice"] {
        let (mut eu, mut ec, mut wu, mut wc, mut wch) = (0.0, 0.0, 0.0f64, 0.0f64, 0.0f64);
        // The correct file's declared uncertainty against a truth that is
        // not its own model: runs within 1 and 2 reported sigmas.
        let mut cover = [[0usize; 2]; 2];
        for seed in 1..=seeds {
            let (sc, opts, r) = approach_landing_with_truth_and_errors(surface, seed, errors);
            let c = compare_with_truth_model(&sc, &opts, &r, &cal, model);
            println!(
                "{surface} {seed} | {:.4} | {:.4} ({:+.2} %) | {:.4} ({:+.2} %) | {:+.3} %",
                c.truth,
                c.uncalibrated,
                100.0 * c.uncalibrated_error(),
                c.calibrated,
                100.0 * c.calibrated_error(),
                100.0 * c.change()
            );
            if seed == 1 {
                println!("   {}", describe(&c.calibration));
            }
            eu += c.uncalibrated_error() / seeds as f64;
            ec += c.calibrated_error() / seeds as f64;
            wu = wu.max(c.uncalibrated_error().abs());
            wc = wc.max(c.calibrated_error().abs());
            wch = wch.max(c.change().abs());
            for (i, (m, sg)) in [
                (c.uncalibrated, c.uncalibrated_sigma),
                (c.calibrated, c.calibrated_sigma),
            ]
            .into_iter()
            .enumerate()
            {
                cover[i][0] += usize::from((m - c.truth).abs() <= sg);
                cover[i][1] += usize::from((m - c.truth).abs() <= 2.0 * sg);
            }
        }
        println!(
            "{surface}: the correct file's sigma against the truth: within 1 / 2 sigma uncalibrated {} / {}, calibrated {} / {} of {seeds}",
            cover[0][0], cover[0][1], cover[1][0], cover[1][1]
        );
        println!(
            "{surface}: error against the truth, mean / worst: uncalibrated {:+.2} / {:.2} %, calibrated {:+.2} / {:.2} %; calibration changes the correct file by at most {:.3} %",
            100.0 * eu,
            100.0 * wu,
            100.0 * ec,
            100.0 * wc,
            100.0 * wch
        );
    }
}
