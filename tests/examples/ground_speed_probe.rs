//! The accelerometer biases from the ground speed (`calibrate::kinematic`)
//! on simulated approach landings with the correct file: the ground runs,
//! the fitted biases against the drawn ones, each factor's reason, the
//! group RMS. `cargo run --release -p integration-tests --example ground_speed_probe -- wet 3`
use estimator::calibrate::{estimate_calibrated, CalibrationConfig, FactorKind};
use estimator::Aircraft;
use integration_tests::calibration::{approach_landing_with_truth, offline_samples};
use runway_friction_sim::estimator_config;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let surface = args.get(1).cloned().unwrap_or("wet".into());
    let seeds: u64 = args.get(2).map_or(3, |s| s.parse().expect("seeds"));
    let ac = Aircraft::default_bizjet();
    for seed in 1..=seeds {
        let (sc, opts, r) = approach_landing_with_truth(&surface, seed);
        let cfg = estimator_config(&ac, &sc, &opts).expect("config");
        let samples = offline_samples(&r);
        let cal = CalibrationConfig {
            use_ground_speed: true,
            ..CalibrationConfig::default()
        };
        let (c, _, _) = estimate_calibrated(&ac, &cfg, &samples, &cal).expect("calibrate");
        println!(
            "{surface} {seed}: drawn bias x {:+.4} z {:+.4} m/s^2",
            opts.fdr.long_accel.bias * estimator::G0_MPS2,
            -opts.fdr.normal_accel.bias * estimator::G0_MPS2
        );
        for s in &c.segments {
            println!(
                "   segment {} {:.1}-{:.1} s",
                s.kind.name(),
                s.start_time_s,
                s.end_time_s
            );
        }
        for k in [
            FactorKind::AccelBiasX,
            FactorKind::AccelBiasZ,
            FactorKind::DragScale,
        ] {
            let f = c.factor(k);
            println!(
                "   {} {:+.4} +- {:.4} {:?} {:?} {}",
                f.name,
                f.value,
                f.sigma.unwrap_or(f64::NAN),
                f.status,
                f.segments,
                f.reason.as_deref().unwrap_or("")
            );
        }
        if args.iter().any(|a| a == "--rows") {
            let prior = estimator::estimate_offline(ac.clone(), cfg.clone(), &samples).expect("estimate");
            let (_, rows) = estimator::calibrate::kinematic::ground_rows(&cfg, &samples, &prior);
            let sxy: f64 = rows.iter().map(|r| r.a_bias_x * r.r0).sum();
            let sxx: f64 = rows.iter().map(|r| r.a_bias_x * r.a_bias_x).sum();
            let b = -sxy / sxx;
            // The error of the along-runway specific force the estimator
            // uses, over full braking: recorded (attitude and force) less
            // the truth's.
            let (sh, ch) = cfg.runway.heading_rad.sin_cos();
            let along = |att: &estimator::frames::EulerAngles,
                         f: estimator::frames::Vec3<estimator::frames::Body>| {
                let v = att.body_to::<estimator::frames::Ned>() * f;
                v.x() * ch + v.y() * sh
            };
            let (mut n, mut e) = (0.0, 0.0);
            let dt = samples[1].time_s - samples[0].time_s;
            for t in r.truth.iter().filter(|t| t.full_braking) {
                let i = ((t.time_s - samples[0].time_s) / dt).round() as usize;
                if let Some(x) = samples.get(i) {
                    e += along(&x.attitude, x.specific_force_body_mps2)
                        - along(&t.attitude_ned, t.specific_force_body_mps2);
                    n += 1.0;
                }
            }
            println!("   data-only x bias {b:+.4} m/s^2; the along-runway specific force's error over full braking {:+.4}", e / n);
            for k in &rows {
                let t = &r.frames[k.frame];
                println!(
                    "   t {:6.2} gs {:6.2} pitch {:+.2} deg truth pitch {:+.3} resid {:+.3} after bias {:+.3}",
                    t.sample.time_s,
                    samples[k.frame].ground_speed_mps,
                    t.sample.attitude.pitch_rad.to_degrees(),
                    r.truth.iter().min_by(|a, b| (a.time_s - t.sample.time_s).abs().total_cmp(&(b.time_s - t.sample.time_s).abs())).map_or(f64::NAN, |x| x.attitude_runway.pitch_rad.to_degrees()),
                    k.r0,
                    k.r0 + b * k.a_bias_x
                );
            }
        }
        for (g, rms) in &c.residual_rms {
            println!("   rms {g}: {rms:.4}");
        }
    }
}
