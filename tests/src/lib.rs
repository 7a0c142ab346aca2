//! Shared helpers of the cross-crate tests in `tests/tests/`.
//!
//! They need the packaged FMUs (`cargo xtask fmu`, as `scripts/test.sh`
//! does first); a missing FMU fails the test with that instruction.

pub mod calibration;

use estimator::Aircraft;
use runway_friction_fmi_master::FmiVersion;
use runway_friction_sim::tyre::Surface;
use runway_friction_sim::{
    estimator_config, run_landing_with, FdrConfig, LandingObserver, LandingResult, RunOptions, Scenario,
};
use runway_friction_viewer::RunwayInfo;
use runway_mu::cosim::FmuEstimator;
use runway_mu::record::LandingRecorder;
use std::path::{Path, PathBuf};

/// Where `cargo xtask fmu` puts the FMUs (`RUNWAY_FRICTION_FMU_DIR` overrides).
pub fn fmu_path(version: FmiVersion) -> PathBuf {
    let dir = std::env::var_os("RUNWAY_FRICTION_FMU_DIR")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("CARGO_TARGET_DIR").map(|t| PathBuf::from(t).join("fmu")))
        .unwrap_or_else(|| PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../target/fmu")));
    let file = match version {
        FmiVersion::Fmi2 => "RunwayFriction.fmu",
        FmiVersion::Fmi3 => "RunwayFriction-fmi3.fmu",
    };
    let p = dir.join(file);
    assert!(
        p.is_file(),
        "{} not found: run `cargo xtask fmu` first",
        p.display()
    );
    p
}

/// One landing on `surface` with the estimator behind the packaged FMU,
/// optionally recorded to `rrd`.
pub fn land_through_fmu(
    surface: &str,
    fdr: FdrConfig,
    version: FmiVersion,
    rrd: Option<&Path>,
) -> LandingResult {
    let aircraft = Aircraft::default_bizjet();
    let scenario = Scenario::thesis(Surface::builtin(surface).expect("built-in surface"));
    let options = RunOptions {
        fdr,
        seed: 1,
        keep_truth: true,
        ..RunOptions::default()
    };
    let cfg = estimator_config(&aircraft, &scenario, &options).expect("estimator settings");
    let mut fmu = FmuEstimator::load(&fmu_path(version), version, &cfg, None, 0.0).expect("load the FMU");
    let mut recorder = rrd.map(|p| {
        let runway = RunwayInfo {
            length_m: scenario.runway.length_m,
            width_m: scenario.runway.width_m,
            surface: scenario.runway.surface.name.clone(),
        };
        LandingRecorder::create(p, &aircraft, runway, scenario.landing.step_rate_hz, 100.0)
            .expect("create the recording")
    });
    let result = run_landing_with(
        &aircraft,
        &scenario,
        &options,
        &mut fmu,
        recorder.as_mut().map(|r| r as &mut dyn LandingObserver),
        |_| {},
    )
    .expect("the landing runs");
    if let Some(r) = recorder {
        r.finish().expect("close the recording");
    }
    result
}
