//! Speed of one thesis landing, best of `N` repeats, in CPU milliseconds
//! of the process per simulated second, as one JSON line:
//! `{"ms_per_sim_s": .., "stop_time_s": .., "step_rate_hz": .., "surface": .., "truth_only": ..}`.
//! By default the in-process landing (truth + FDR + estimator, as `runway-mu
//! land --in-process` runs it); `--truth-only` times the simulator alone, for
//! profilers (`perf record`, `valgrind --tool=callgrind`). A release binary
//! of the simulator crate alone (no Rerun, no FMI), which
//! scripts/bench-jsbsim.sh times next to JSBSim.
//!
//! `cargo run --release -p runway-friction-sim --example landing_speed -- [N] [--rate HZ] [--substeps N] [--integrator rk4|rk3|rk2] [--surface NAME] [--truth-only]`

use estimator::{Aircraft, EstimatorConfig};
use runway_friction_sim::tyre::Surface;
use runway_friction_sim::{
    run_landing, FdrConfig, RigidBodyIntegrator, RunOptions, Scenario, Simulator, TruthAircraft,
};

/// CPU seconds this process has used (all threads), as Python's
/// `time.process_time()` that times JSBSim in tests/bench/bench_jsbsim.py.
fn process_cpu_s() -> f64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `ts` is a valid, writable timespec for the duration of the
    // call, and CLOCK_PROCESS_CPUTIME_ID is supported on Linux.
    let rc = unsafe { libc::clock_gettime(libc::CLOCK_PROCESS_CPUTIME_ID, &mut ts) };
    assert_eq!(rc, 0, "clock_gettime(CLOCK_PROCESS_CPUTIME_ID) failed");
    ts.tv_sec as f64 + 1e-9 * ts.tv_nsec as f64
}

/// One landing: (CPU seconds, simulated seconds to the stop). The aircraft
/// files are parsed before the clock starts (as JSBSim's timing in
/// tests/bench/bench_jsbsim.py starts after its script and aircraft are
/// loaded); the simulator's set-up, trim included, is timed.
fn one(
    sc: &Scenario,
    files: &(TruthAircraft, Option<Aircraft>),
    truth_only: bool,
) -> Result<(f64, f64), String> {
    let (truth, aircraft) = files;
    // `RunOptions::default()` but for the kept truth (and without parsing
    // the truth aircraft's file again).
    let opts = RunOptions {
        fdr: FdrConfig::appendix_m(),
        seed: 0,
        keep_truth: false,
        estimator: EstimatorConfig::default(),
        truth: truth.clone(),
    };
    let t0 = process_cpu_s();
    let stop_s = if truth_only {
        let mut sim = Simulator::new(truth.clone(), sc.clone(), 0)?;
        while !sim.finished() {
            sim.step();
        }
        sim.time_s()
    } else {
        let aircraft = aircraft
            .as_ref()
            .ok_or("the in-process landing needs the estimator's aircraft")?;
        run_landing(aircraft, sc, &opts, |_| {})
            .map_err(|e| e.to_string())?
            .summary
            .stop_time_s
    };
    Ok((process_cpu_s() - t0, stop_s))
}

fn main() -> Result<(), String> {
    let mut n = 5usize;
    let mut rate = None;
    let mut substeps = None;
    let mut integrator = None;
    let mut surface = Surface::wet();
    let mut truth_only = false;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--rate" => {
                let v = args.next().ok_or("--rate needs a value in Hz")?;
                rate = Some(v.parse::<f64>().map_err(|e| format!("--rate {v}: {e}"))?);
            }
            "--substeps" => {
                let v = args.next().ok_or("--substeps needs a count")?;
                substeps = Some(v.parse::<u32>().map_err(|e| format!("--substeps {v}: {e}"))?);
            }
            "--integrator" => {
                let v = args.next().ok_or("--integrator needs rk4, rk3 or rk2")?;
                integrator = Some(match v.as_str() {
                    "rk4" => RigidBodyIntegrator::Rk4,
                    "rk3" => RigidBodyIntegrator::Rk3,
                    "rk2" => RigidBodyIntegrator::Rk2,
                    _ => return Err(format!("--integrator {v}: rk4, rk3 or rk2")),
                });
            }
            "--surface" => {
                let v = args.next().ok_or("--surface needs a name")?;
                surface = Surface::builtin(&v).map_err(|e| format!("--surface {v}: {e}"))?;
            }
            "--truth-only" => truth_only = true,
            _ => n = a.parse().map_err(|e| format!("repeat count {a}: {e}"))?,
        }
    }
    let mut sc = Scenario::thesis(surface);
    if let Some(r) = rate {
        sc.landing.step_rate_hz = r;
    }
    if let Some(n) = substeps {
        sc.landing.wheel_substeps = n;
    }
    if let Some(i) = integrator {
        sc.landing.rigid_body_integrator = i;
    }
    let files = (
        TruthAircraft::default_bizjet(),
        (!truth_only).then(Aircraft::default_bizjet),
    );
    let mut best = f64::INFINITY;
    let mut stop = 0.0;
    for _ in 0..n.max(1) {
        let (cpu_s, stop_s) = one(&sc, &files, truth_only)?;
        best = best.min(cpu_s * 1e3 / stop_s);
        stop = stop_s;
    }
    println!(
        "{{\"ms_per_sim_s\": {best:.6}, \"stop_time_s\": {stop:.3}, \"step_rate_hz\": {:.1}, \"wheel_substeps\": {}, \"rigid_body_integrator\": \"{:?}\", \"surface\": \"{}\", \"truth_only\": {truth_only}}}",
        sc.landing.step_rate_hz,
        sc.landing.wheel_substeps,
        sc.landing.rigid_body_integrator,
        sc.runway.surface.name
    );
    Ok(())
}
