//! The estimator recovers gear forces it was given, to 1e-9 relative, for
#![allow(clippy::needless_range_loop)] // index loops mirror the component maths
//! forward-constructed cases (see common.rs for how a case is built).
mod common;
use common::*;
use runway_friction_estimator::equilibrium::GearForcesBody;
use runway_friction_estimator::{EstimatorConfig, RunwayOrientation, Vec3};

const TOL: f64 = 1e-9;

fn check(case: Case) {
    let cfg = EstimatorConfig {
        runway: case.runway,
        ..EstimatorConfig::default()
    };
    let b = build(&case, &cfg);
    let e = run(&b, &cfg);
    assert!(e.valid, "status {:#x}", e.status);
    assert_eq!(e.time_s, b.samples[b.centre].time_s);
    let g = &case.gear;
    // The solved body-axis unknowns, through the residual wrench.
    let w = [
        e.body_rates_radps.x(),
        e.body_rates_radps.y(),
        e.body_rates_radps.z(),
    ];
    for i in 0..3 {
        assert!(
            (w[i] - b.omega[i]).abs() < 1e-9,
            "omega {i}: {} vs {}",
            w[i],
            b.omega[i]
        );
        let wd = e.body_angular_accel_radps2.to_array()[i];
        assert!(
            (wd - b.omega_dot[i]).abs() < 1e-7,
            "omega_dot {i}: {wd} vs {}",
            b.omega_dot[i]
        );
    }
    let body_total = Vec3::<runway_friction_estimator::Body>::new(
        g.longitudinal_x_n,
        g.nose_lateral_y_n + g.main_lateral_y_n,
        g.nose_z_n + g.left_z_n + g.right_z_n,
    );
    assert!((e.tyre_force_body_n - body_total).norm() / body_total.norm() < TOL);
    // Normal loads and friction in runway axes, per gear, from the chosen
    // forces with the documented load-proportional sharing.
    let n_body = [-g.nose_z_n, -g.left_z_n, -g.right_z_n];
    let n_sum: f64 = n_body.iter().sum();
    let main = n_body[1] + n_body[2];
    let fb = [
        Vec3::new(
            g.longitudinal_x_n * n_body[0] / n_sum,
            g.nose_lateral_y_n,
            g.nose_z_n,
        ),
        Vec3::new(
            g.longitudinal_x_n * n_body[1] / n_sum,
            g.main_lateral_y_n * n_body[1] / main,
            g.left_z_n,
        ),
        Vec3::new(
            g.longitudinal_x_n * n_body[2] / n_sum,
            g.main_lateral_y_n * n_body[2] / main,
            g.right_z_n,
        ),
    ];
    let att = b.samples[b.centre].attitude;
    let c_rb = case.runway.body_to_runway(&att);
    let x_rwy = c_rb * Vec3::new(1.0, 0.0, 0.0);
    let psi = x_rwy.y().atan2(x_rwy.x());
    let (mut long, mut lat, mut nsum) = (0.0, 0.0, 0.0);
    for i in 0..3 {
        let fr = c_rb * fb[i];
        let n = -fr.z();
        let lo = -(fr.x() * psi.cos() + fr.y() * psi.sin());
        let la = -fr.x() * psi.sin() + fr.y() * psi.cos();
        assert!(
            rel(e.gear[i].normal_load_n, n) < TOL,
            "gear {i} N {} vs {n}",
            e.gear[i].normal_load_n
        );
        assert!(rel(e.gear[i].longitudinal_friction_n, lo) < TOL, "gear {i} long");
        assert!(rel(e.gear[i].lateral_friction_n, la) < TOL, "gear {i} lat");
        long += lo;
        lat += la;
        nsum += n;
    }
    assert!(rel(e.mu_longitudinal, long / nsum) < TOL);
    assert!(rel(e.mu_lateral, lat / nsum) < TOL);
}

#[test]
fn level_braking_roll() {
    check(Case::default());
}

#[test]
fn nose_up_pitch_and_pitching() {
    check(Case {
        euler0: [0.0, 3f64.to_radians(), 0.3],
        euler_rate: [0.0, -0.02, 0.0],
        ..Case::default()
    });
}

#[test]
fn roll_with_roll_rate() {
    check(Case {
        euler0: [2f64.to_radians(), 0.5f64.to_radians(), 1.0],
        euler_rate: [0.03, 0.0, 0.01],
        gear: GearForcesBody {
            left_z_n: -30_000.0,
            right_z_n: -19_000.0,
            ..Case::default().gear
        },
        ..Case::default()
    });
}

#[test]
fn sideslip_in_crosswind() {
    check(Case {
        beta_rad: 6f64.to_radians(),
        euler0: [0.5f64.to_radians(), 0.8f64.to_radians(), 2.0],
        euler_rate: [0.0, 0.0, 0.02],
        gear: GearForcesBody {
            nose_lateral_y_n: -1500.0,
            main_lateral_y_n: -4200.0,
            ..Case::default().gear
        },
        ..Case::default()
    });
}

#[test]
fn runway_gradient_uphill_heading_east() {
    let grad = 0.012f64.atan();
    check(Case {
        euler0: [0.0, grad + 1f64.to_radians(), 90f64.to_radians()],
        runway: RunwayOrientation {
            heading_rad: 90f64.to_radians(),
            gradient_rad: grad,
        },
        ..Case::default()
    });
}

#[test]
fn offset_accelerometer_with_rates() {
    check(Case {
        euler0: [1f64.to_radians(), 1f64.to_radians(), 0.7],
        euler_rate: [0.02, -0.03, 0.05],
        accelerometer_m: Some([2.1, 0.3, -0.4]),
        ..Case::default()
    });
}

#[test]
fn recorded_body_rates_are_used_when_present() {
    check(Case {
        euler0: [0.5f64.to_radians(), 1f64.to_radians(), 0.2],
        euler_rate: [0.02, -0.01, 0.04],
        accelerometer_m: Some([1.0, 0.0, 0.2]),
        recorded_rates: true,
        ..Case::default()
    });
}
