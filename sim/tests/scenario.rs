//! Scenario files: runway geometry, surfaces (built-in or user-defined),
//! landing overrides, and errors that name the file and the field.

use runway_friction_sim::tyre::Surface;
use runway_friction_sim::{CrosswindProfile, RigidBodyIntegrator, Scenario, SimError};

#[test]
fn user_defined_surface_and_runway_are_read_in_si() {
    let text = r#"
[runway]
length_m = 1500.0
width_m = 30.0
heading_deg = 90.0
gradient_percent = 1.0
elevation_m = 500.0
[runway.surface]
name = "grooved-wet"
mu_ref = 0.70
macro_texture_depth_m = 1.0e-3
contaminant_depth_m = 1.0e-3
contaminant_density_kg_m3 = 1000.0

[landing]
crosswind = "gusting"
brake_onset_s = 3.0
"#;
    let s = Scenario::from_toml_str(text, "test.toml", None).unwrap();
    assert_eq!(s.runway.surface.name, "grooved-wet");
    assert_eq!(s.runway.length_m, 1500.0);
    assert!((s.runway.orientation.heading_rad - 90f64.to_radians()).abs() < 1e-12);
    assert!((s.runway.orientation.gradient_rad - 0.01f64.atan()).abs() < 1e-12);
    // ISA at 500 m when no temperature is given.
    assert!((s.runway.outside_air_temperature_k - (288.15 - 3.25)).abs() < 1e-9);
    assert_eq!(s.landing.crosswind, CrosswindProfile::Gusting);
    assert_eq!(s.landing.brake_onset_s, 3.0);
    // Unset landing fields keep the thesis's values.
    assert_eq!(s.landing.step_rate_hz, 100.0);
    assert_eq!(s.landing.wheel_substeps, 3);
    assert_eq!(s.landing.rigid_body_integrator, RigidBodyIntegrator::Rk2);
    // The rigid body's method by name.
    let s = Scenario::from_toml_str("[landing]\nrigid_body_integrator = \"rk4\"\n", "c.toml", None).unwrap();
    assert_eq!(s.landing.rigid_body_integrator, RigidBodyIntegrator::Rk4);
    let e = Scenario::from_toml_str("[landing]\nrigid_body_integrator = \"euler\"\n", "d.toml", None)
        .unwrap_err()
        .to_string();
    assert!(e.contains("rigid_body_integrator") || e.contains("euler"), "{e}");
}

#[test]
fn builtin_surface_by_name_and_default_surface() {
    let s = Scenario::from_toml_str("[runway]\nsurface = \"snow-ice\"\n", "a.toml", None).unwrap();
    assert_eq!(s.runway.surface, Surface::snow_ice());
    let s = Scenario::from_toml_str("", "b.toml", Some(Surface::wet())).unwrap();
    assert_eq!(s.runway.surface, Surface::wet());
}

fn err(text: &str) -> String {
    match Scenario::from_toml_str(text, "bad.toml", None) {
        Err(e) => e.to_string(),
        Ok(_) => panic!("accepted {text}"),
    }
}

#[test]
fn errors_name_the_file_and_the_field() {
    let e = err("[runway]\nlength_m = -3.0\n");
    assert!(e.contains("bad.toml") && e.contains("runway.length_m"), "{e}");
    let e = err("[runway]\nsurface = \"slush\"\n");
    assert!(e.contains("runway.surface") && e.contains("slush"), "{e}");
    let e = err("[runway.surface]\nname = \"x\"\nmu_ref = 3.0\nmacro_texture_depth_m = 0.0\ncontaminant_depth_m = 0.0\ncontaminant_density_kg_m3 = 0.0\n");
    assert!(e.contains("mu_ref"), "{e}");
    let e = err("[runway]\nlenght_m = 3.0\n");
    assert!(e.contains("bad.toml") && e.contains("lenght_m"), "{e}");
    let e = err("[landing]\nstep_rate_hz = 0.0\n");
    assert!(e.contains("landing.step_rate_hz"), "{e}");
    let e = err("[landing]\ncrosswind = \"typhoon\"\n");
    assert!(e.contains("typhoon") || e.contains("crosswind"), "{e}");
}

#[test]
fn missing_file_is_named() {
    let e = Scenario::from_file(std::path::Path::new("/nonexistent/rwy.toml"), None).unwrap_err();
    assert!(matches!(e, SimError::Io { .. }));
    assert!(e.to_string().contains("/nonexistent/rwy.toml"));
}

#[test]
fn approach_table_is_read_and_checked() {
    let s = Scenario::from_toml_str("[landing.approach]\nfree_roll_s = 6.5\n", "a.toml", None).unwrap();
    let a = s.landing.approach.unwrap();
    assert_eq!(a.free_roll_s, 6.5);
    // Unset fields take the stabilised-approach defaults: 400 ft, 3 deg.
    assert!((a.start_height_m - 121.92).abs() < 1e-9);
    assert!((a.glide_path_rad - 3f64.to_radians()).abs() < 1e-12);
    // No table: the thesis's start on the runway.
    assert!(Scenario::from_toml_str("", "b.toml", None)
        .unwrap()
        .landing
        .approach
        .is_none());
    let e = err("[landing.approach]\nflare_height_m = 200.0\n");
    assert!(e.contains("landing.approach.flare_height_m"), "{e}");
    let e = err("[landing.approach]\nglide_path_rad = 0.5\n");
    assert!(e.contains("landing.approach.glide_path_rad"), "{e}");
}
