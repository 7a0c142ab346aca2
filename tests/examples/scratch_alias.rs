use integration_tests::calibration::*;
fn main() {
    for surface in ["dry", "wet", "snow-ice"] {
        let (_sc, _opts, r) = approach_landing_with_truth_and_errors(surface, 1, RecorderErrors::None);
        let fb: Vec<_> = r.truth.iter().filter(|t| t.full_braking).collect();
        let n = fb.len() as f64;
        let mean = fb.iter().map(|t| t.specific_force_body_mps2.x()).sum::<f64>() / n;
        let dt = fb[1].time_s - fb[0].time_s;
        // zero crossings of the detrended signal
        let mut zc = 0;
        for w in fb.windows(2) {
            let (a, b) = (
                w[0].specific_force_body_mps2.x() - mean,
                w[1].specific_force_body_mps2.x() - mean,
            );
            if a.signum() != b.signum() {
                zc += 1;
            }
        }
        let rms = (fb
            .iter()
            .map(|t| (t.specific_force_body_mps2.x() - mean).powi(2))
            .sum::<f64>()
            / n)
            .sqrt();
        let t0 = fb[0].time_s;
        let t1 = fb.last().unwrap().time_s;
        // sampled at grids of 0.125 and 0.25 s
        let sampled = |h: f64, phase: f64| {
            let (mut s, mut k) = (0.0, 0.0);
            for t in fb.iter() {
                let x = ((t.time_s - phase) / h).round() * h + phase;
                if (t.time_s - x).abs() < dt / 2.0 {
                    s += t.specific_force_body_mps2.x();
                    k += 1.0;
                }
            }
            s / k
        };
        println!("{surface}: dt {dt:.4} s, {:.1} s, mean fx {mean:.4}, rms {rms:.4}, {:.2} Hz crossings/2; sampled 8 Hz {:.4} / 4 Hz {:.4} / 4 Hz+1/8 {:.4}",
            t1 - t0, zc as f64 / 2.0 / (t1 - t0), sampled(0.125, 0.0), sampled(0.25, 0.0), sampled(0.25, 0.125));
    }
}
