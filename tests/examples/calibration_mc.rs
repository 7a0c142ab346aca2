//! Monte Carlo of the self-calibration (issue 9's acceptance): landings from
//! the approach on the simulator, recorder noise, quantisation and bias on
//! (the pitch grid's origin drawn per landing: `calibration::landing`),
//! each estimated with an aircraft file whose CL, CD, thrust and mass are
//! all off at once (normal, sigma 13.5 %, bounded at +-27 %), with and
//! without calibration. Reports per surface the worst-case and RMS change of
//! the landing's mean full-braking mu_braking against the correct file and
//! against the calibrated correct file, and the coverage of the sigma of
//! the mean (calibrated and not) of the truth's main-gear tyre mu, with the
//! derived rule (`estimator::uncertainty::mean_sigma`) and the two it
//! replaces.
//!
//! `cargo run --release -p integration-tests --example calibration_mc -- --runs 200`
//! (options: `--surfaces dry,wet,snow-ice`, `--bound 0.27`, `--seed 9`,
//! `--threads 2`, `--free-roll S` touchdown to braking, default 4 s,
//! `--transfer`: the approach's scales applied to the ground roll,
//! `--spoiler`: the spoiler drag increment's own error drawn as well,
//! `--uncoupled`: the approach's factors not carried to the ground roll,
//! `--ground-speed`: the accelerometer biases fitted on the ground speed
//! too, `calibrate::kinematic`; `--csv PATH`: every run's perturbation,
//! truth, estimates and sigmas, one row each).

use estimator::calibrate::CalibrationConfig;
use integration_tests::calibration::{
    approach_landing_with_free_roll, draw_perturbation_with, evaluate_with, Outcome,
};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

fn arg<T: std::str::FromStr>(args: &[String], name: &str, default: T) -> T {
    match args.iter().position(|a| a == name) {
        Some(i) => args
            .get(i + 1)
            .and_then(|v| v.parse().ok())
            .unwrap_or_else(|| panic!("{name} needs a value")),
        None => default,
    }
}

const CSV_HEADER: &str = "surface,run,cl,cd,thrust,mass,spoiler,declared_sigma,truth_tyre,nominal,nominal_calibrated,perturbed,perturbed_sigma,calibrated,calibrated_sigma,calibrated_sigma_correlated,calibrated_sigma_noise\n";

/// One row per run ([`CSV_HEADER`]), appended to `path`.
fn write_runs(path: &str, surface: &str, v: &[(usize, Outcome)]) {
    use std::io::Write;
    let mut f = std::fs::OpenOptions::new()
        .append(true)
        .open(path)
        .unwrap_or_else(|e| panic!("{path}: {e}"));
    for (i, o) in v {
        let p = &o.perturbation;
        writeln!(
            f,
            "{surface},{i},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            p.cl,
            p.cd,
            p.thrust,
            p.mass,
            p.spoiler,
            p.declared_sigma,
            o.truth_tyre,
            o.nominal,
            o.nominal_calibrated,
            o.perturbed,
            o.perturbed_mean.sigma,
            o.calibrated,
            o.calibrated_mean.sigma,
            o.calibrated_mean.sigma_correlated,
            o.calibrated_mean.sigma_noise
        )
        .unwrap_or_else(|e| panic!("{path}: {e}"));
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let runs: usize = arg(&args, "--runs", 200);
    let bound: f64 = arg(&args, "--bound", 0.27);
    let seed: u64 = arg(&args, "--seed", 9);
    let threads: usize = arg(&args, "--threads", 2);
    let surfaces: String = arg(&args, "--surfaces", "dry,wet,snow-ice".to_string());
    // Every run's perturbation, truth, estimates and sigmas, one CSV row
    // each (appended per surface; the file is started afresh).
    let csv: Option<String> = args
        .iter()
        .position(|a| a == "--csv")
        .map(|i| args.get(i + 1).expect("--csv needs a path").clone());
    if let Some(path) = csv.as_ref() {
        std::fs::write(path, CSV_HEADER).unwrap_or_else(|e| panic!("{path}: {e}"));
    }
    // Touchdown to braking (s); 0 keeps the approach default (4 s).
    let free_roll_s: f64 = arg(&args, "--free-roll", 0.0);
    // The spoiler drag increment's own error drawn too (the file declares
    // it: ground_drag_scale's prior).
    let spoiler_independent = args.iter().any(|a| a == "--spoiler");
    // The approach's lift, drag, thrust and trim applied to the ground roll.
    let mut cal = CalibrationConfig {
        airborne_to_ground: args.iter().any(|a| a == "--transfer"),
        use_ground_speed: args.iter().any(|a| a == "--ground-speed"),
        ..CalibrationConfig::default()
    };
    // The configurations independent: the approach's factors reported only.
    if args.iter().any(|a| a == "--uncoupled") {
        cal.configuration_sigma = [f64::INFINITY; 4];
    }
    println!("{runs} landings per surface from the approach, recorder noise/quantisation/bias on, CL, CD, thrust, mass each 1 + N(0, {:.3}) bounded at +-{bound}", bound / 2.0);
    for surface in surfaces.split(',') {
        let next = AtomicUsize::new(0);
        let out: Mutex<Vec<(usize, Outcome)>> = Mutex::new(Vec::new());
        std::thread::scope(|s| {
            for _ in 0..threads {
                s.spawn(|| loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    if i >= runs {
                        break;
                    }
                    let run_seed = seed.wrapping_mul(1000).wrapping_add(i as u64);
                    let (sc, opts, r) = approach_landing_with_free_roll(
                        surface,
                        run_seed,
                        true,
                        (free_roll_s > 0.0).then_some(free_roll_s),
                    );
                    let p = draw_perturbation_with(run_seed ^ 0x5eed, bound, spoiler_independent);
                    let o = evaluate_with(&sc, &opts, &r, p, &cal);
                    out.lock().unwrap().push((i, o));
                });
            }
        });
        let mut v = out.into_inner().unwrap();
        v.sort_by_key(|(i, _)| *i);
        if let Some(path) = csv.as_ref() {
            write_runs(path, surface, &v);
        }
        let stats = |f: &dyn Fn(&Outcome) -> f64| {
            let x: Vec<f64> = v.iter().map(|(_, o)| f(o)).collect();
            let worst = x.iter().fold(0.0f64, |m, e| m.max(e.abs()));
            let rms = (x.iter().map(|e| e * e).sum::<f64>() / x.len() as f64).sqrt();
            let mean = x.iter().sum::<f64>() / x.len() as f64;
            (worst, rms, mean)
        };
        let (wu, ru, mu) = stats(&|o| o.change_uncalibrated());
        let (wc, rc, mc) = stats(&|o| o.change_calibrated());
        let (wn, _, _) = stats(&|o| o.nominal_calibrated / o.nominal - 1.0);
        // Coverage against the truth's own main-gear tyre mu over full
        // braking (issue 9's definition: the true mean within the reported
        // sigma of the mean), for three rules of the sigma of a mean: the
        // derived one (correlated part kept, noise averaged down), the mean
        // of the per-frame sigmas (the old rule), and the noise not
        // averaged down.
        let cover =
            |k: f64, est: &dyn Fn(&Outcome) -> (f64, estimator::uncertainty::MeanSigma), rule: usize| {
                v.iter()
                    .filter(|(_, o)| {
                        let (m, ms) = est(o);
                        let sigma = match rule {
                            0 => ms.sigma,
                            1 => ms.mean_frame_sigma,
                            _ => ms.sigma_correlated.hypot(ms.sigma_noise_per_frame),
                        };
                        (m - o.truth_tyre).abs() <= k * sigma
                    })
                    .count() as f64
                    / v.len() as f64
            };
        let cal = |o: &Outcome| (o.calibrated, o.calibrated_mean);
        let unc = |o: &Outcome| (o.perturbed, o.perturbed_mean);
        let z_rms = |est: &dyn Fn(&Outcome) -> (f64, estimator::uncertainty::MeanSigma)| {
            (v.iter()
                .map(|(_, o)| {
                    let (m, ms) = est(o);
                    ((m - o.truth_tyre) / ms.sigma).powi(2)
                })
                .sum::<f64>()
                / v.len() as f64)
                .sqrt()
        };
        let mean_of = |f: &dyn Fn(&Outcome) -> f64| v.iter().map(|(_, o)| f(o)).sum::<f64>() / v.len() as f64;
        for (name, est) in [
            ("calibrated", &cal as &dyn Fn(&Outcome) -> _),
            ("uncalibrated", &unc),
        ] {
            println!(
                "{surface:>8}: {name:>12} vs the truth's main-gear tyre mu: within 1 / 2 sigma {:.0} / {:.0} % (rms error/sigma {:.2}); old rule (mean per-frame sigma) {:.0} / {:.0} %; noise not averaged {:.0} / {:.0} % | sigma of the mean {:.4} = correlated {:.4} (+) noise {:.4} (per frame {:.4}), mean per-frame sigma {:.4}, N {:.0}, N_eff {:.1}",
                100.0 * cover(1.0, est, 0),
                100.0 * cover(2.0, est, 0),
                z_rms(est),
                100.0 * cover(1.0, est, 1),
                100.0 * cover(2.0, est, 1),
                100.0 * cover(1.0, est, 2),
                100.0 * cover(2.0, est, 2),
                mean_of(&|o| est(o).1.sigma),
                mean_of(&|o| est(o).1.sigma_correlated),
                mean_of(&|o| est(o).1.sigma_noise),
                mean_of(&|o| est(o).1.sigma_noise_per_frame),
                mean_of(&|o| est(o).1.mean_frame_sigma),
                mean_of(&|o| est(o).1.frames as f64),
                mean_of(&|o| est(o).1.effective_frames),
            );
        }
        // Against the calibrated correct-file estimate: what the data say
        // whatever the file (the shipped file is not the simulator's
        // truth). The recorder's noise and biases are the same in both, so
        // the sigma over-covers here by construction.
        let (wa, ra, ma) = stats(&|o| o.calibrated / o.nominal_calibrated - 1.0);
        let cover_a = |k: f64| {
            v.iter()
                .filter(|(_, o)| (o.calibrated - o.nominal_calibrated).abs() <= k * o.calibrated_sigma)
                .count() as f64
                / v.len() as f64
        };
        let (_, _, tn) = stats(&|o| o.nominal / o.truth - 1.0);
        let (_, _, tc) = stats(&|o| o.nominal_calibrated / o.truth - 1.0);
        let (_, _, tt) = stats(&|o| o.nominal / o.truth_tyre - 1.0);
        println!(
            "{surface:>8}: calibrated vs calibrated correct file: worst {:.2} % rms {:.2} % mean {:+.2} %, within 1/2 sigma {:.0} / {:.0} % | correct file vs the truth's mean full-braking mu: uncalibrated {:+.2} %, calibrated {:+.2} %; vs its main-gear tyre mu: uncalibrated {:+.2} %",
            100.0 * wa, 100.0 * ra, 100.0 * ma, 100.0 * cover_a(1.0), 100.0 * cover_a(2.0), 100.0 * tn, 100.0 * tc, 100.0 * tt
        );
        if let Some((i, o)) = v.iter().max_by(|a, b| {
            (a.1.calibrated / a.1.nominal_calibrated - 1.0)
                .abs()
                .total_cmp(&(b.1.calibrated / b.1.nominal_calibrated - 1.0).abs())
        }) {
            println!(
                "{surface:>8}: worst run {i}: {:?}: uncalibrated {:+.2} %, calibrated {:+.2} %\n          {}",
                o.perturbation,
                100.0 * o.change_uncalibrated(),
                100.0 * (o.calibrated / o.nominal_calibrated - 1.0),
                integration_tests::calibration::describe(&o.calibration)
            );
        }
        // Which perturbation drives the change: least squares of the change
        // on the four factors' offsets (and their products with each other
        // left out: the response is close to linear at 13.5 %).
        for (name, f) in [
            (
                "uncalibrated",
                &(|o: &Outcome| o.change_uncalibrated()) as &dyn Fn(&Outcome) -> f64,
            ),
            ("calibrated", &|o: &Outcome| {
                o.calibrated / o.nominal_calibrated - 1.0
            }),
        ] {
            let rows: Vec<([f64; 5], f64)> = v
                .iter()
                .map(|(_, o)| {
                    let p = &o.perturbation;
                    ([1.0, p.cl - 1.0, p.cd - 1.0, p.thrust - 1.0, p.mass - 1.0], f(o))
                })
                .collect();
            let (b, r2) = least_squares_5(&rows);
            println!(
                "{surface:>8}: {name:>12} change = {:+.4} {:+.4} dCL {:+.4} dCD {:+.4} dT {:+.4} dm (R^2 {:.3}): per 27 % each {:.2} / {:.2} / {:.2} / {:.2} %",
                b[0], b[1], b[2], b[3], b[4], r2,
                27.0 * b[1].abs(), 27.0 * b[2].abs(), 27.0 * b[3].abs(), 27.0 * b[4].abs()
            );
        }
        let nominal_mean = v.iter().map(|(_, o)| o.nominal).sum::<f64>() / v.len() as f64;
        println!(
            "{surface:>8}: mean braking mu {nominal_mean:.4} (correct file) | change with the perturbed file: uncalibrated worst {:.2} % rms {:.2} % mean {:+.2} % | calibrated worst {:.2} % rms {:.2} % mean {:+.2} % | correct file, calibration changes it by at most {:.3} %",
            100.0 * wu, 100.0 * ru, 100.0 * mu, 100.0 * wc, 100.0 * rc, 100.0 * mc, 100.0 * wn
        );
    }
}

/// Ordinary least squares of `y` on five regressors (nalgebra's SVD) and
/// the R^2.
fn least_squares_5(rows: &[([f64; 5], f64)]) -> ([f64; 5], f64) {
    let x = nalgebra::DMatrix::from_fn(rows.len(), 5, |i, j| rows[i].0[j]);
    let y = nalgebra::DVector::from_iterator(rows.len(), rows.iter().map(|r| r.1));
    let b = x.clone().svd(true, true).solve(&y, 1e-12).expect("least squares");
    let fit = &x * &b;
    let mean = y.mean();
    let ss_res = (&y - fit).norm_squared();
    let ss_tot = y.iter().map(|v| (v - mean).powi(2)).sum::<f64>();
    (std::array::from_fn(|i| b[i]), 1.0 - ss_res / ss_tot)
}
