//! Real-time calibration against the truth: approach landings on the
//! simulator (its own aerodynamics and engines; Appendix M recorder with
//! noise, quantisation and bias), the main-gear braking mu averaged over
//! full braking, against the truth's own main-gear tyre coefficient over the
//! same interval, estimated four ways: uncalibrated, offline
//! `estimate_calibrated` (all segments, one factor set), and the online
//! calibrator (per configuration, frozen at brake application), with the
//! correct aircraft file and with the perturbed one (CL x0.92,
//! CD x1.15, thrust x0.9, mass +3 %, declaring 13.5 % in `[uncertainty]`).
//!
//! The recorder has no radio height, so by default the online calibrator
//! has no approach rows. With the third argument `palt` its airborne frames
//! get the height the FMU derives from its parameter
//! `runway_pressure_altitude` set to the scenario's field elevation
//! ([`height::height_from_pressure_altitude`], what the FMU does with
//! `runway_pressure_altitude_available`).
//!
//! `cargo run --release -p runway-friction-fmu --example online_calibration_truth -- [seeds] [free_roll_s] [palt]`

use estimator::calibrate::{
    estimate_calibrated, height, CalibrationConfig, FactorKind, FactorSet, OnlineCalibrator, OnlineConfig,
};
use estimator::{estimate_offline, Aircraft, Estimate, FdrSample};
use runway_friction_sim::tyre::Surface;
use runway_friction_sim::{estimator_config, run_landing, FdrConfig, RunOptions, Scenario};

fn mean_braking(e: &[Estimate], t0: f64, t1: f64) -> f64 {
    let sel: Vec<f64> = e
        .iter()
        .filter(|e| e.valid && e.time_s >= t0 && e.time_s <= t1)
        .map(|e| e.mu_braking)
        .collect();
    sel.iter().sum::<f64>() / sel.len() as f64
}

fn perturbed(ac: &Aircraft) -> Aircraft {
    let mut a = FactorSet {
        lift_scale: 0.92,
        drag_scale: 1.15,
        ..FactorSet::default()
    }
    .apply_to_aircraft(ac);
    a.mass.mass_kg *= 1.03;
    let u = &mut a.uncertainty;
    u.lift_fraction = Some(0.135);
    u.drag_fraction = Some(0.135);
    u.thrust_fraction = 0.135;
    u.mass_fraction = 0.135;
    a
}

fn main() {
    let mut args = std::env::args().skip(1);
    let seeds: u64 = args.next().map_or(2, |s| s.parse().expect("seeds: an integer"));
    let free_roll_s: f64 = args
        .next()
        .map_or(4.0, |s| s.parse().expect("free roll: seconds"));
    let runway_palt = match args.next().as_deref() {
        None => false,
        Some("palt") => true,
        Some(other) => panic!("third argument `{other}`: `palt` or nothing"),
    };
    let ac = Aircraft::default_bizjet();
    println!(
        "online approach heights: {}",
        if runway_palt {
            "from the runway's pressure altitude (the field elevation)"
        } else {
            "none (no approach rows)"
        }
    );
    println!("free roll {free_roll_s} s; errors against the truth's main-gear tyre mu over full braking");
    println!("surface seed file | truth | uncalibrated | offline calibrated | online calibrated | online ground correction (N) | online approach lift / drag scale");
    let mut worst = [0.0f64; 3];
    let mut rms = [0.0f64; 3];
    let mut n = 0.0;
    for surface in ["dry", "wet", "snow-ice"] {
        for seed in 1..=seeds {
            let mut sc = Scenario::thesis(Surface::builtin(surface).expect("a built-in surface"));
            sc.landing.approach = Some(runway_friction_sim::autopilot::ApproachConfig {
                free_roll_s,
                ..Default::default()
            });
            let mut fdr = FdrConfig::appendix_m();
            (fdr.noise, fdr.quantise, fdr.bias) = (true, true, true);
            let (wind_seed, fdr_seed) = runway_friction_sim::batch::run_seeds(seed, 0);
            fdr.seed = fdr_seed;
            let opts = RunOptions {
                fdr,
                seed: wind_seed,
                keep_truth: true,
                ..RunOptions::default()
            };
            let r = run_landing(&ac, &sc, &opts, |_| {}).expect("the landing runs");
            let (t0, t1) = (r.summary.full_braking_start_s, r.summary.full_braking_end_s);
            let truth = r
                .truth_main_gear_mu_full_braking()
                .expect("truth samples in full braking");
            let cfg = estimator_config(&ac, &sc, &opts).expect("config");
            let recorded: Vec<FdrSample> = r.frames.iter().map(|f| f.sample).collect();
            for (file, a, samples) in [
                ("correct", ac.clone(), recorded.clone()),
                (
                    "perturbed",
                    perturbed(&ac),
                    recorded
                        .iter()
                        .map(|s| {
                            let mut o = *s;
                            o.net_thrust_n.iter_mut().for_each(|t| *t *= 0.9);
                            o.mass_kg *= 1.03;
                            o
                        })
                        .collect(),
                ),
            ] {
                let plain = estimate_offline(a.clone(), cfg.clone(), &samples).expect("estimate");
                let (_, _, offline) = estimate_calibrated(&a, &cfg, &samples, &CalibrationConfig::default())
                    .expect("calibrate");
                let mut c =
                    OnlineCalibrator::new(a.clone(), cfg.clone(), OnlineConfig::default()).expect("online");
                let h0 = a.aero_height_on_ground_m();
                let online: Vec<Estimate> = samples
                    .iter()
                    .map(|s| {
                        let mut o = *s;
                        if runway_palt && o.on_ground == Some(false) && o.height_above_runway_m.is_none() {
                            o.height_above_runway_m = Some(height::height_from_pressure_altitude(
                                h0,
                                o.pressure_altitude_m,
                                sc.runway.elevation_m,
                            ));
                        }
                        c.step(&o)
                    })
                    .collect();
                let m = [
                    mean_braking(&plain, t0, t1),
                    mean_braking(&offline, t0, t1),
                    mean_braking(&online, t0, t1),
                ];
                let err = m.map(|x| 100.0 * (x / truth - 1.0));
                println!(
                    "{surface} {seed} {file} | {truth:.4} | {:.4} ({:+.2} %) | {:.4} ({:+.2} %) | {:.4} ({:+.2} %) | {:.0} +- {:.0} (ratio {:.2}) | {:.3} / {:.3}",
                    m[0],
                    err[0],
                    m[1],
                    err[1],
                    m[2],
                    err[2],
                    c.report().ground_correction_n,
                    c.report().ground_correction_sigma_n,
                    c.report().ground.combination_ratio,
                    c.report().approach.factor(FactorKind::LiftScale).value,
                    c.report().approach.factor(FactorKind::DragScale).value,
                );
                if file == "correct" {
                    for i in 0..3 {
                        worst[i] = worst[i].max(err[i].abs());
                        rms[i] += err[i] * err[i];
                    }
                    n += 1.0;
                }
            }
        }
    }
    println!(
        "correct file, worst / rms error: uncalibrated {:.2} / {:.2} %, offline {:.2} / {:.2} %, online {:.2} / {:.2} %",
        worst[0],
        (rms[0] / n).sqrt(),
        worst[1],
        (rms[1] / n).sqrt(),
        worst[2],
        (rms[2] / n).sqrt()
    );
}
