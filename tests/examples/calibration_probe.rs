//! One simulated approach landing (surface as the first argument, default
//! wet) estimated with the correct file and with single-factor perturbations
//! (thrust x0.8, CD x1.25, CL x0.8, mass x1.2): the change of the mean
//! braking mu with and without calibration, and every factor's outcome with
//! its reason. `cargo run --release -p integration-tests --example calibration_probe -- wet`

use integration_tests::calibration::*;
fn main() {
    let surface = std::env::args().nth(1).unwrap_or("wet".into());
    let (sc, opts, r) = approach_landing(&surface, 1, true);
    let n = Perturbation::NONE;
    for p in [
        n,
        Perturbation { thrust: 0.8, ..n },
        Perturbation { cd: 1.25, ..n },
        Perturbation { cl: 0.8, ..n },
        Perturbation { mass: 1.2, ..n },
    ] {
        let o = evaluate(&sc, &opts, &r, p);
        println!(
            "{p:?}: uncal {:+.2} % cal {:+.2} % sigma {:.2} %",
            100.0 * o.change_uncalibrated(),
            100.0 * o.change_calibrated(),
            100.0 * o.calibrated_sigma / o.nominal
        );
        println!("   {}", describe(&o.calibration));
        for f in &o.calibration.factors {
            if f.reason.is_some() && f.kind != estimator::calibrate::FactorKind::ReverseThrustScale {
                println!("     {}: {}", f.name, f.reason.as_deref().unwrap());
            }
        }
    }
}
