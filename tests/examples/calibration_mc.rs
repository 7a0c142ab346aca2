//! Monte Carlo of the self-calibration (issue 9's acceptance): landings from
//! the approach on the simulator, recorder noise, quantisation and bias on,
//! each estimated with an aircraft file whose CL, CD, thrust and mass are
//! all off at once (normal, sigma 13.5 %, bounded at +-27 %), with and
//! without calibration. Reports per surface the worst-case and RMS change of
//! the landing's mean full-braking mu_braking against the correct file and
//! against the calibrated correct file, and the coverage of the calibrated
//! sigma.
//!
//! `cargo run --release -p integration-tests --example calibration_mc -- --runs 200`
//! (options: `--surfaces dry,wet,snow-ice`, `--bound 0.27`, `--seed 9`,
//! `--threads 2`, `--free-roll S` touchdown to braking, default 4 s).

use integration_tests::calibration::{approach_landing_with_free_roll, draw_perturbation, evaluate, Outcome};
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

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let runs: usize = arg(&args, "--runs", 200);
    let bound: f64 = arg(&args, "--bound", 0.27);
    let seed: u64 = arg(&args, "--seed", 9);
    let threads: usize = arg(&args, "--threads", 2);
    let surfaces: String = arg(&args, "--surfaces", "dry,wet,snow-ice".to_string());
    // Touchdown to braking (s); 0 keeps the approach default (4 s).
    let free_roll_s: f64 = arg(&args, "--free-roll", 0.0);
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
                    let p = draw_perturbation(run_seed ^ 0x5eed, bound);
                    let o = evaluate(&sc, &opts, &r, p);
                    out.lock().unwrap().push((i, o));
                });
            }
        });
        let mut v = out.into_inner().unwrap();
        v.sort_by_key(|(i, _)| *i);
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
        let cover = |k: f64| {
            v.iter()
                .filter(|(_, o)| (o.calibrated - o.nominal).abs() <= k * o.calibrated_sigma)
                .count() as f64
                / v.len() as f64
        };
        // Against the calibrated correct-file estimate: what the data say
        // whatever the file (the shipped file is not the simulator's truth).
        let (wa, ra, ma) = stats(&|o| o.calibrated / o.nominal_calibrated - 1.0);
        let cover_a = |k: f64| {
            v.iter()
                .filter(|(_, o)| (o.calibrated - o.nominal_calibrated).abs() <= k * o.calibrated_sigma)
                .count() as f64
                / v.len() as f64
        };
        let (_, _, tn) = stats(&|o| o.nominal / o.truth - 1.0);
        let (_, _, tc) = stats(&|o| o.nominal_calibrated / o.truth - 1.0);
        println!(
            "{surface:>8}: calibrated vs calibrated correct file: worst {:.2} % rms {:.2} % mean {:+.2} %, within 1/2 sigma {:.0} / {:.0} % | correct file vs the truth's mean full-braking mu: uncalibrated {:+.2} %, calibrated {:+.2} %",
            100.0 * wa, 100.0 * ra, 100.0 * ma, 100.0 * cover_a(1.0), 100.0 * cover_a(2.0), 100.0 * tn, 100.0 * tc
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
        let nominal_mean = v.iter().map(|(_, o)| o.nominal).sum::<f64>() / v.len() as f64;
        println!(
            "{surface:>8}: mean braking mu {nominal_mean:.4} (correct file) | change with the perturbed file: uncalibrated worst {:.2} % rms {:.2} % mean {:+.2} % | calibrated worst {:.2} % rms {:.2} % mean {:+.2} % | correct file, calibration changes it by at most {:.3} % | calibrated change within 1/2 sigma: {:.0} / {:.0} %",
            100.0 * wu, 100.0 * ru, 100.0 * mu, 100.0 * wc, 100.0 * rc, 100.0 * mc, 100.0 * wn, 100.0 * cover(1.0), 100.0 * cover(2.0)
        );
    }
}
