//! The estimator behind the packaged FMU (what `runway-mu land` runs by
//! default) against the same estimator in-process (`--in-process`), on one
//! approach landing: every output the FMU reports, frame by frame.
//!
//! Needs the packaged FMUs (`cargo xtask fmu`, as `scripts/test.sh` does
//! first; `RUNWAY_FRICTION_FMU_DIR` or `CARGO_TARGET_DIR` point elsewhere);
//! a missing FMU fails the test with that instruction.

use estimator::friction_limited::Evidence;
use estimator::{Aircraft, Estimate, Estimator, FdrSample};
use runway_friction_fmi_master::FmiVersion;
use runway_friction_sim::landing::BoxError;
use runway_friction_sim::tyre::Surface;
use runway_friction_sim::{
    estimator_config, run_landing_with, FdrConfig, FrictionEstimator, RunOptions, Scenario,
};
use runway_mu::cosim::FmuEstimator;
use std::path::PathBuf;

fn fmu_path(version: FmiVersion) -> PathBuf {
    let dir = std::env::var_os("RUNWAY_FRICTION_FMU_DIR")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("CARGO_TARGET_DIR").map(|t| PathBuf::from(t).join("fmu")))
        .unwrap_or_else(|| PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../target/fmu")));
    let p = dir.join(match version {
        FmiVersion::Fmi2 => "RunwayFriction.fmu",
        FmiVersion::Fmi3 => "RunwayFriction-fmi3.fmu",
    });
    assert!(
        p.is_file(),
        "{} not found: run `cargo xtask fmu` first",
        p.display()
    );
    p
}

/// The FMU with one recorder input changed before it reaches the FMU: the
/// test's check that the comparison can fail.
struct Altered<F: FnMut(&mut FdrSample)> {
    inner: FmuEstimator,
    alter: F,
}

impl<F: FnMut(&mut FdrSample)> FrictionEstimator for Altered<F> {
    fn step(&mut self, s: &FdrSample) -> Result<Estimate, BoxError> {
        let mut s = *s;
        (self.alter)(&mut s);
        self.inner.step(&s)
    }
    fn describe(&self) -> String {
        self.inner.describe()
    }
    fn finish(&mut self) -> Result<(), BoxError> {
        self.inner.finish()
    }
}

struct Setup {
    aircraft: Aircraft,
    scenario: Scenario,
    options: RunOptions,
}

fn approach(surface: Surface, fdr: FdrConfig) -> Setup {
    let mut scenario = Scenario::thesis(surface);
    scenario.landing.approach = Some(Default::default());
    Setup {
        aircraft: Aircraft::default_bizjet(),
        scenario,
        options: RunOptions {
            fdr,
            seed: 3,
            ..RunOptions::default()
        },
    }
}

fn estimates(s: &Setup, est: &mut dyn FrictionEstimator) -> Vec<Estimate> {
    run_landing_with(&s.aircraft, &s.scenario, &s.options, est, None, |_| {})
        .expect("the landing runs")
        .estimates
}

fn in_process(s: &Setup) -> Vec<Estimate> {
    let cfg = estimator_config(&s.aircraft, &s.scenario, &s.options).unwrap();
    estimates(s, &mut Estimator::new(s.aircraft.clone(), cfg).unwrap())
}

fn fmu(s: &Setup, version: FmiVersion, alter: impl FnMut(&mut FdrSample)) -> Vec<Estimate> {
    let cfg = estimator_config(&s.aircraft, &s.scenario, &s.options).unwrap();
    let inner = FmuEstimator::load(&fmu_path(version), version, &cfg, None, 0.0).expect("load the FMU");
    estimates(s, &mut Altered { inner, alter })
}

/// Every output the FMU reports, by name (Booleans and codes as 0 / 1 / n).
fn outputs(e: &Estimate) -> Vec<(&'static str, f64)> {
    let b = |v: bool| if v { 1.0 } else { 0.0 };
    let g = &e.gear;
    vec![
        ("estimate_time", e.time_s),
        ("valid", b(e.valid)),
        ("status", e.status as f64),
        ("nose_normal_load", g[0].normal_load_n),
        ("left_normal_load", g[1].normal_load_n),
        ("right_normal_load", g[2].normal_load_n),
        ("nose_longitudinal_friction", g[0].longitudinal_friction_n),
        ("left_longitudinal_friction", g[1].longitudinal_friction_n),
        ("right_longitudinal_friction", g[2].longitudinal_friction_n),
        ("nose_lateral_friction", g[0].lateral_friction_n),
        ("left_lateral_friction", g[1].lateral_friction_n),
        ("right_lateral_friction", g[2].lateral_friction_n),
        ("total_normal_load", e.total_normal_load_n),
        ("longitudinal_friction", e.longitudinal_friction_n),
        ("lateral_friction", e.lateral_friction_n),
        ("mu_longitudinal", e.mu_longitudinal),
        ("mu_lateral", e.mu_lateral),
        ("mu_braking", e.mu_braking),
        ("mu_sigma", e.mu_longitudinal_sigma),
        ("mu_braking_sigma", e.mu_braking_sigma),
        ("friction_limited", b(e.friction_limited.limited)),
        (
            "friction_limited_evidence",
            e.friction_limited.evidence.code() as f64,
        ),
    ]
}

/// The largest disagreement: (output, frame, in-process value, FMU value,
/// |difference| over max(1, |in-process value|)).
fn worst(a: &[Estimate], b: &[Estimate]) -> (&'static str, usize, f64, f64, f64) {
    assert_eq!(a.len(), b.len(), "frame counts differ");
    let mut w = ("", 0, 0.0, 0.0, -1.0);
    for (k, (x, y)) in a.iter().zip(b).enumerate() {
        for ((name, u), (_, v)) in outputs(x).into_iter().zip(outputs(y)) {
            let d = if u == v {
                0.0
            } else {
                (u - v).abs() / u.abs().max(1.0)
            };
            let d = if d.is_nan() { f64::INFINITY } else { d };
            if d > w.4 {
                w = (name, k, u, v, d);
            }
        }
    }
    w
}

/// Relative tolerance (of max(1, |value|)): none. The FMU runs the same
/// estimator code on the same f64 inputs with the same settings, and its
/// frame clock stamps the frame with the same time, so every output agrees
/// to the last bit (measured: 0 on both landings below). Anything above
/// zero is a dropped, mis-mapped or differently configured input.
const TOLERANCE: f64 = 0.0;

fn check(surface: Surface, fdr: FdrConfig, version: FmiVersion) {
    let name = surface.name.clone();
    let s = approach(surface, fdr);
    let a = in_process(&s);
    let b = fmu(&s, version, |_| {});
    assert!(
        a.iter().filter(|e| e.valid).count() > 50,
        "{name}: too few valid estimates"
    );
    // The decision rests on the recorded brake pressure (Appendix M has
    // neither wheel speeds nor the antiskid discrete).
    assert!(
        a.iter().any(|e| e.friction_limited.evidence != Evidence::None),
        "{name}: no frame with braking evidence to compare"
    );
    let (out, k, u, v, d) = worst(&a, &b);
    assert!(
        d <= TOLERANCE,
        "{name} {version}: {out} at frame {k}: in-process {u}, FMU {v} (relative {d:e})"
    );
    eprintln!(
        "{name} {version}: {} frames ({} valid, {} friction-limited), largest relative difference {d:e}",
        a.len(),
        a.iter().filter(|e| e.valid).count(),
        a.iter().filter(|e| e.friction_limited.limited).count()
    );
}

#[test]
fn fmu_and_in_process_agree_on_every_output_of_an_approach_landing() {
    check(Surface::wet(), FdrConfig::appendix_m(), FmiVersion::Fmi2);
    check(Surface::snow_ice(), FdrConfig::high_rate(20.0), FmiVersion::Fmi3);
}

/// The comparison above has the power to see a dropped input: with the
/// elevator or the brake pressures kept from the FMU, it fails.
#[test]
fn a_dropped_input_breaks_the_agreement() {
    let s = approach(Surface::wet(), FdrConfig::appendix_m());
    let a = in_process(&s);
    let no_elevator = fmu(&s, FmiVersion::Fmi2, |f| f.elevator_rad = 0.0);
    let (out, _, _, _, d) = worst(&a, &no_elevator);
    assert!(d > 1e-4, "elevator dropped: largest difference {d:e} ({out})");
    let no_brakes = fmu(&s, FmiVersion::Fmi2, |f| f.brake_pressure_pa = None);
    let differs = a
        .iter()
        .zip(&no_brakes)
        .any(|(x, y)| x.friction_limited != y.friction_limited);
    assert!(
        differs,
        "brake pressure dropped: the friction-limited decision did not change"
    );
}
