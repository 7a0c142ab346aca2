//! Frame and sign conventions, each pinned by a hand-checked number.
mod common;
use common::rel;
use runway_friction_estimator::{
    Aircraft, Estimate, Estimator, EstimatorConfig, EulerAngles, FdrSample, RunwayOrientation, Vec3, G0_MPS2,
};

/// A sample of an aircraft with no airspeed and no thrust: only tyres act.
fn still(fx: f64, fy: f64, yaw: f64) -> FdrSample {
    FdrSample {
        specific_force_body_mps2: Vec3::new(fx, fy, -G0_MPS2),
        attitude: EulerAngles::new(0.0, 0.0, yaw),
        ground_speed_mps: 20.0,
        outside_air_temperature_k: 288.15,
        mass_kg: 6400.0,
        on_ground: Some(true),
        ..FdrSample::default()
    }
}

fn settle(s: FdrSample, cfg: EstimatorConfig) -> Estimate {
    let mut est = Estimator::new(Aircraft::default_bizjet(), cfg).unwrap();
    let mut e = Estimate::default();
    for k in 0..20 {
        e = est.step(&FdrSample {
            time_s: k as f64 * 0.125,
            ..s
        });
    }
    e
}

#[test]
fn at_rest_loads_split_by_cg_position() {
    // W = 6400 kg * 9.80665 = 62 762.56 N; wheelbase 6.5 m, CG 0.55 m ahead
    // of the mains: nose 62 762.56 * 0.55 / 6.5 = 5 310.678 N, each main
    // (62 762.56 - 5 310.678) / 2 = 28 725.941 N.
    let e = settle(still(0.0, 0.0, 0.0), EstimatorConfig::default());
    assert!(
        (e.gear[0].normal_load_n - 5_310.678).abs() < 1e-3,
        "{}",
        e.gear[0].normal_load_n
    );
    assert!((e.gear[1].normal_load_n - 28_725.941).abs() < 1e-3);
    assert!((e.gear[2].normal_load_n - 28_725.941).abs() < 1e-3);
    assert!(e.mu_longitudinal.abs() < 1e-12);
}

#[test]
fn deceleration_is_positive_friction_and_loads_the_nose() {
    // fx = -3 m/s^2: friction 6400 * 3 = 19 200 N retarding, mu = 19 200 /
    // 62 762.56 = 0.305915. The friction acts 1.50 m below the CG, pitching
    // the nose down by 1.50 * 19 200 = 28 800 N m, which the 6.5 m wheelbase
    // turns into 4 430.77 N more on the nose: 9 741.45 N.
    let e = settle(still(-3.0, 0.0, 0.0), EstimatorConfig::default());
    assert!(e.valid);
    assert!((e.longitudinal_friction_n - 19_200.0).abs() < 1e-6);
    assert!(
        (e.mu_longitudinal - 0.305_915).abs() < 1e-6,
        "{}",
        e.mu_longitudinal
    );
    assert!(
        (e.gear[0].normal_load_n - 9_741.45).abs() < 1e-2,
        "{}",
        e.gear[0].normal_load_n
    );
    // Braking mu: less the nose's 0.02 rolling resistance, over the mains.
    let nose_rr = 0.02 * e.gear[0].normal_load_n;
    let main = e.gear[1].normal_load_n + e.gear[2].normal_load_n;
    assert!(rel(e.mu_braking, (19_200.0 - nose_rr) / main) < 1e-12);
}

#[test]
fn mu_uncertainty_combines_smoothed_accelerometer_noise_and_attitude() {
    // Same braking case (mu = 0.305915, N = W = 62 762.56 N, no aero, no
    // thrust). Accelerometer 0.01132 m/s^2 through the 9-frame window:
    // gain sqrt(sum w0^2) = sqrt(0.255411) = 0.505382, so 6400 * 0.01132 *
    // 0.505382 / 62 762.56 * sqrt(1 + mu^2) = 6.1006e-4. The mass error
    // cancels exactly here (m fx = -mu m fz). Accelerometer bias 0.002 g,
    // not smoothed: 6400 * 0.0196133 / 62 762.56 * sqrt(1 + mu^2) =
    // 2.0915e-3. Attitude: resolution 0.00252 rad plus the file's
    // attitude noise 0.000873 rad smoothed: (1 + mu^2) * hypot(0.00252,
    // 0.000873 * 0.505382) = 2.7977e-3 (d mu / d pitch is 1 + mu^2 for
    // the total load). The angular accelerations move load between
    // gears, not the total. Together 3.5460e-3.
    let e = settle(still(-3.0, 0.0, 0.0), EstimatorConfig::default());
    assert!(
        (e.mu_longitudinal_sigma - 3.545_971e-3).abs() < 1e-8,
        "{}",
        e.mu_longitudinal_sigma
    );
}

#[test]
fn rightward_tyre_force_is_positive_lateral_friction() {
    // fy = +0.5 m/s^2 with no aero: tyres push right with 3 200 N,
    // mu_lateral = 3 200 / 62 762.56 = 0.050986.
    let e = settle(still(0.0, 0.5, 0.0), EstimatorConfig::default());
    assert!((e.lateral_friction_n - 3_200.0).abs() < 1e-6);
    assert!((e.mu_lateral - 0.050_986).abs() < 1e-6);
}

#[test]
fn runway_frame_follows_the_runway_heading() {
    // Runway 09 (heading east), aircraft heading east and braking: the tyre
    // force points west in NED but along -x in runway axes.
    let cfg = EstimatorConfig {
        runway: RunwayOrientation {
            heading_rad: 90f64.to_radians(),
            gradient_rad: 0.0,
        },
        ..EstimatorConfig::default()
    };
    let e = settle(still(-3.0, 0.0, 90f64.to_radians()), cfg);
    let f: f64 = e.gear.iter().map(|g| g.force_runway_n.x()).sum();
    assert!((f + 19_200.0).abs() < 1e-6, "{f}");
    // 5 deg crab to the right of the runway: the along-heading friction is
    // unchanged, the runway-x component is 19 200 cos 5 deg.
    let e = settle(still(-3.0, 0.0, 95f64.to_radians()), cfg_clone(90.0));
    let f: f64 = e.gear.iter().map(|g| g.force_runway_n.x()).sum();
    assert!((f + 19_200.0 * 5f64.to_radians().cos()).abs() < 1e-6);
    assert!((e.longitudinal_friction_n - 19_200.0).abs() < 1e-6);
}

fn cfg_clone(heading_deg: f64) -> EstimatorConfig {
    EstimatorConfig {
        runway: RunwayOrientation {
            heading_rad: heading_deg.to_radians(),
            gradient_rad: 0.0,
        },
        ..EstimatorConfig::default()
    }
}

#[test]
fn aero_drag_and_lift_are_taken_out_of_the_tyre_forces() {
    // 40 m/s at alpha = beta = 0, ISA sea level (rho = 101 325 / (287.05287 *
    // 288.15) = 1.225000), full flap 0.61 rad, spoilers out, idle thrust 0.
    // From estimator/aircraft/bizjet.toml: ground-effect height 1.50 - 0.35 = 1.15 m;
    // lift factor 1 + 0.10 exp(-1.15 / (0.25 * 15.49)) = 1.074302;
    // CL = (0.15 + 1.45 * 0.61 - 0.90) * 1.074302 = 0.144494;
    // McCormick (16 * 1.15 / 15.49)^2 / (1 + ...) = 0.585236;
    // CD = 0.022 + 0.015 + 0.061 + 0.06 + 0.0508 CL^2 0.585236 = 0.158621;
    // q S = 0.5 * 1.225 * 40^2 * 30.7 = 30 086.0 N: drag 4 772.26 N, lift
    // 4 347.26 N. With fx = -3 m/s^2 the tyres supply 19 200 - 4 772.26 =
    // 14 427.74 N and carry 62 762.56 - 4 347.26 = 58 415.30 N: mu 0.246986.
    let mut s = still(-3.0, 0.0, 0.0);
    s.true_airspeed_mps = 40.0;
    s.ground_speed_mps = 40.0;
    s.flap_rad = 0.61;
    s.spoiler_fraction = 1.0;
    let e = settle(s, EstimatorConfig::default());
    assert!(e.valid);
    assert!(
        (e.longitudinal_friction_n - 14_427.74).abs() < 0.01,
        "{}",
        e.longitudinal_friction_n
    );
    assert!(
        (e.total_normal_load_n - 58_415.30).abs() < 0.01,
        "{}",
        e.total_normal_load_n
    );
    assert!(
        (e.mu_longitudinal - 0.246_986).abs() < 1e-6,
        "{}",
        e.mu_longitudinal
    );
}

#[test]
fn airborne_discrete_makes_the_estimate_invalid() {
    let mut s = still(-3.0, 0.0, 0.0);
    s.on_ground = Some(false);
    let e = settle(s, EstimatorConfig::default());
    assert!(!e.valid);
    assert_ne!(e.status & runway_friction_estimator::status::AIRBORNE, 0);
    assert_eq!(e.mu_longitudinal, 0.0);
}
