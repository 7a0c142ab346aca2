//! The aerodynamic terms of issue 9: drag due to sideslip, drag rising with
//! angle of attack, a scale on the ground-effect reduction of induced drag,
//! elevator and stabiliser lift and pitching moment, a spoiler effectiveness
//! curve; and old aircraft files giving the same coefficients as before.
use runway_friction_estimator::aero::{coefficients, AeroState};
use runway_friction_estimator::aircraft::DEFAULT_AIRCRAFT_TOML;
use runway_friction_estimator::{
    Aircraft, AircraftError, Estimator, EstimatorConfig, EulerAngles, FdrSample, Vec3, G0_MPS2,
};

/// The build-up as it was before issue 9, written out independently.
fn old_cl_cd_cm(ac: &Aircraft, s: &AeroState) -> (f64, f64, f64) {
    let a = &ac.aero;
    let g = &ac.geometry;
    let v = s.true_airspeed_mps.max(1.0);
    let q_hat = s.body_rates_radps.y() * g.mean_chord_m / (2.0 * v);
    let h = s.height_above_ground_m.max(0.0);
    let ge = 1.0
        + a.ground_effect.lift_increase
            * (-h / (a.ground_effect.lift_decay_span_fraction * g.wing_span_m)).exp();
    let cl = (a.cl0
        + a.cl_alpha_per_rad * s.alpha_rad
        + a.cl_flap_per_rad * s.flap_rad
        + a.cl_spoiler * s.spoiler_fraction
        + a.cl_q * q_hat)
        * ge;
    let x = 16.0 * h / g.wing_span_m;
    let cd = a.cd0
        + a.cd_gear
        + a.cd_flap_per_rad * s.flap_rad
        + a.cd_spoiler * s.spoiler_fraction
        + a.cd_induced_k * cl * cl * (x * x / (1.0 + x * x));
    let cm = a.cm0
        + a.cm_alpha_per_rad * s.alpha_rad
        + a.cm_flap_per_rad * s.flap_rad
        + a.cm_spoiler * s.spoiler_fraction
        + a.cm_q * q_hat;
    (cl, cd, cm)
}

fn states() -> Vec<AeroState> {
    let mut v = Vec::new();
    for (i, alpha) in [-0.05, 0.0, 0.04, 0.12].iter().enumerate() {
        for (j, spoiler) in [0.0, 0.3, 0.75, 1.0].iter().enumerate() {
            v.push(AeroState {
                alpha_rad: *alpha,
                beta_rad: 0.05 * (i as f64 - 1.5),
                true_airspeed_mps: 30.0 + 10.0 * j as f64,
                air_density_kg_m3: 1.2,
                flap_rad: 0.1 * j as f64,
                spoiler_fraction: *spoiler,
                body_rates_radps: Vec3::new(0.01, 0.03 * (i as f64 - 1.0), -0.02),
                height_above_ground_m: [0.5, 2.0, 8.0, 60.0][(i + j) % 4],
                elevator_rad: 0.1,
                stabiliser_rad: -0.03,
            });
        }
    }
    v
}

/// The shipped file without its elevator terms: a file written before the
/// new fields existed.
fn old_toml() -> String {
    DEFAULT_AIRCRAFT_TOML
        .lines()
        .filter(|l| !l.starts_with("cl_elevator_per_rad") && !l.starts_with("cm_elevator_per_rad"))
        .map(|l| format!("{l}\n"))
        .collect()
}

fn old_file() -> Aircraft {
    Aircraft::from_toml_str(&old_toml(), "old.toml").unwrap()
}

#[test]
fn an_old_file_gives_bit_identical_coefficients() {
    // A file with none of the new fields; even with elevator and
    // stabiliser inputs present, its coefficients are the old build-up's.
    assert!(!DEFAULT_AIRCRAFT_TOML.contains("cd_beta2"));
    assert!(DEFAULT_AIRCRAFT_TOML.contains("cm_elevator_per_rad"));
    let ac = old_file();
    for s in states() {
        let c = coefficients(&ac, &s);
        let (cl, cd, cm) = old_cl_cd_cm(&ac, &s);
        assert_eq!(c.cl.to_bits(), cl.to_bits(), "{s:?}");
        assert_eq!(c.cd.to_bits(), cd.to_bits(), "{s:?}");
        assert_eq!(c.c_pitch.to_bits(), cm.to_bits(), "{s:?}");
    }
}

fn with(extra: &str) -> Result<Aircraft, AircraftError> {
    let text = old_toml().replace("[aero.ground_effect]", &format!("{extra}\n[aero.ground_effect]"));
    Aircraft::from_toml_str(&text, "test.toml")
}

#[test]
fn each_new_term_adds_what_its_field_says() {
    let base = old_file();
    let ac = with(
        "cd_alpha_per_rad = 0.05\ncd_alpha2_per_rad2 = 0.8\ncd_beta2_per_rad2 = 0.6\n\
         cl_elevator_per_rad = 0.35\ncm_elevator_per_rad = -1.2\n\
         cl_stabiliser_per_rad = 0.5\ncm_stabiliser_per_rad = -2.0\n\
         spoiler_effectiveness = [[0.0, 0.0], [0.2, 0.05], [0.5, 0.6], [1.0, 1.0]]",
    )
    .unwrap();
    for s in states() {
        let b = coefficients(&base, &s);
        let c = coefficients(&ac, &s);
        let eff = ac.aero.spoiler_effectiveness(s.spoiler_fraction);
        let ge = runway_friction_estimator::aero::lift_ground_effect_factor(&ac, s.height_above_ground_m);
        let d_cl_oge = 0.35 * s.elevator_rad
            + 0.5 * s.stabiliser_rad
            + base.aero.cl_spoiler * (eff - s.spoiler_fraction);
        assert!((c.cl - b.cl - d_cl_oge * ge).abs() < 1e-12, "{s:?}");
        let d_cm = -1.2 * s.elevator_rad - 2.0 * s.stabiliser_rad
            + base.aero.cm_spoiler * (eff - s.spoiler_fraction);
        assert!((c.c_pitch - b.c_pitch - d_cm).abs() < 1e-12);
        let phi =
            runway_friction_estimator::aero::induced_drag_ground_effect_factor(&ac, s.height_above_ground_m);
        let d_cd = 0.05 * s.alpha_rad
            + 0.8 * s.alpha_rad.powi(2)
            + 0.6 * s.beta_rad.powi(2)
            + base.aero.cd_spoiler * (eff - s.spoiler_fraction)
            + base.aero.cd_induced_k * (c.cl * c.cl - b.cl * b.cl) * phi;
        assert!((c.cd - b.cd - d_cd).abs() < 1e-12, "{s:?}");
        // Side force and lateral moments untouched.
        assert_eq!((c.cy, c.c_roll, c.c_yaw), (b.cy, b.c_roll, b.c_yaw));
    }
    // The curve: its points, linear between them, clamped outside.
    let a = &ac.aero;
    assert_eq!(a.spoiler_effectiveness(0.2), 0.05);
    assert!((a.spoiler_effectiveness(0.35) - 0.325).abs() < 1e-12);
    assert_eq!(a.spoiler_effectiveness(1.0), 1.0);
    assert_eq!(a.spoiler_effectiveness(1.5), 1.0);
    assert_eq!(base.aero.spoiler_effectiveness(0.37), 0.37);
}

#[test]
fn ground_effect_scale_on_induced_drag() {
    let h = 2.0;
    let mc =
        runway_friction_estimator::aero::induced_drag_ground_effect_factor(&Aircraft::default_bizjet(), h);
    assert!(mc < 0.9);
    let scaled = |s: f64| {
        let ac = Aircraft::from_toml_str(
            &DEFAULT_AIRCRAFT_TOML.replace(
                "lift_decay_span_fraction = 0.25",
                &format!("lift_decay_span_fraction = 0.25\ninduced_drag_reduction_scale = {s}"),
            ),
            "t",
        )
        .unwrap();
        runway_friction_estimator::aero::induced_drag_ground_effect_factor(&ac, h)
    };
    assert_eq!(scaled(1.0), mc);
    assert_eq!(scaled(0.0), 1.0);
    assert!((scaled(0.5) - (1.0 - 0.5 * (1.0 - mc))).abs() < 1e-15);
}

#[test]
fn bad_new_fields_are_named() {
    for (extra, field) in [
        ("cd_beta2_per_rad2 = -0.1", "aero.cd_beta2_per_rad2"),
        ("cd_alpha2_per_rad2 = -1.0", "aero.cd_alpha2_per_rad2"),
        (
            "spoiler_effectiveness = [[0.0, 0.0], [0.5, 0.7], [0.4, 0.9]]",
            "aero.spoiler_effectiveness[2]",
        ),
        (
            "spoiler_effectiveness = [[0.0, 0.0], [0.5, 1.2]]",
            "aero.spoiler_effectiveness[1]",
        ),
    ] {
        match with(extra) {
            Err(AircraftError::Invalid { field: f, .. }) => assert_eq!(f, field, "{extra}"),
            other => panic!("{extra}: {other:?}"),
        }
    }
}

#[test]
fn the_estimator_takes_the_elevator_moment_off_the_tyres() {
    // Steady roll at 50 m/s; the elevator's pitching moment (no lift term
    // here) must show up, with the opposite sign, in the tyre moment.
    let ac = with("cm_elevator_per_rad = -1.2").unwrap();
    let run = |elevator: f64| {
        let mut est = Estimator::new(ac.clone(), EstimatorConfig::default()).unwrap();
        let mut last = None;
        for k in 0..20 {
            let e = est.step(&FdrSample {
                time_s: k as f64 * 0.125,
                specific_force_body_mps2: Vec3::new(-1.0, 0.0, -0.8 * G0_MPS2),
                attitude: EulerAngles::new(0.0, 0.0, 0.0),
                true_airspeed_mps: 50.0,
                ground_speed_mps: 50.0,
                outside_air_temperature_k: 288.15,
                mass_kg: 6400.0,
                elevator_rad: elevator,
                on_ground: Some(true),
                ..FdrSample::default()
            });
            last = Some(e);
        }
        last.unwrap()
    };
    let (a, b) = (run(0.0), run(0.1));
    let rho = runway_friction_estimator::atmosphere::air_density_kg_m3(0.0, 288.15);
    let g = &ac.geometry;
    let dm = 0.5 * rho * 50.0 * 50.0 * g.wing_area_m2 * g.mean_chord_m * -1.2 * 0.1;
    let d_tyre = b.tyre_moment_body_n_m.y() - a.tyre_moment_body_n_m.y();
    assert!((d_tyre + dm).abs() < 1e-6 * dm.abs(), "{d_tyre} vs {}", -dm);
    // Nose-down elevator moment: the tyres must supply nose-up moment, i.e.
    // more load on the nose.
    assert!(b.gear[0].normal_load_n > a.gear[0].normal_load_n + 0.5 * dm.abs() / 10.0);
}
