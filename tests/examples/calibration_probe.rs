use integration_tests::calibration::*;
fn main() {
    let surface = std::env::args().nth(1).unwrap_or("wet".into());
    let (sc, opts, r) = approach_landing(&surface, 1, true);
    for p in [Perturbation::NONE, Perturbation { cl: 0.9, cd: 1.2, thrust: 0.85, mass: 1.1 }] {
        let o = evaluate(&sc, &opts, &r, p);
        println!("{p:?}\n truth {:.4} nominal {:.4} nominal_cal {:.4} pert {:.4}+-{:.4} cal {:.4}+-{:.4}", o.truth, o.nominal, o.nominal_calibrated, o.perturbed, o.perturbed_sigma, o.calibrated, o.calibrated_sigma);
        println!(" {}", describe(&o.calibration));
        for f in &o.calibration.factors { println!("   {} {:?} {:?} {:?} {}", f.name, f.status, f.reason, f.segments, f.frames); }
        for s in &o.calibration.segments { println!("   seg {:?} {:.1}-{:.1}", s.kind, s.start_time_s, s.end_time_s); }
        println!("   cond {:.1} rms {:?} notes {:?}", o.calibration.condition_number, o.calibration.residual_rms, o.calibration.notes);
    }
}
