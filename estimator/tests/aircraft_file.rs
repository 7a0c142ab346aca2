//! Aircraft-file rejection: each bad file gives a message naming the field.
use runway_friction_estimator::aircraft::DEFAULT_AIRCRAFT_TOML;
use runway_friction_estimator::Aircraft;

fn err(text: &str) -> String {
    Aircraft::from_toml_str(text, "test.toml")
        .unwrap_err()
        .to_string()
}

fn replace(from: &str, to: &str) -> String {
    assert!(
        DEFAULT_AIRCRAFT_TOML.contains(from),
        "fixture line missing: {from}"
    );
    DEFAULT_AIRCRAFT_TOML.replacen(from, to, 1)
}

#[test]
fn shipped_file_is_valid_and_matches_the_thesis_reaction() {
    let a = Aircraft::default_bizjet();
    let [n, l, r] = a.static_gear_loads_n(a.mass.mass_kg);
    // About 28.5 kN per main gear (thesis test reaction 28 537.7 N).
    assert!((l - 28_537.7).abs() / 28_537.7 < 0.01 && (r - l).abs() < 1e-9);
    assert!(n > 0.0 && (n + l + r - a.mass.mass_kg * 9.80665).abs() < 1e-6);
    assert_eq!(a.gear.left.tyre.designation, "H22x8.25-10 12PR TL");
}

#[test]
fn unknown_key_is_rejected_with_its_name_and_line() {
    let m = err(&replace(
        "mass_kg = 6400.0",
        "mass_kg = 6400.0\nmass_lb = 14000.0",
    ));
    assert!(
        m.contains("test.toml") && m.contains("mass_lb") && m.contains("line"),
        "{m}"
    );
}

#[test]
fn missing_field_is_named() {
    let m = err(&replace("iyy_kg_m2 = 43500.0\n", ""));
    assert!(m.contains("missing field `iyy_kg_m2`"), "{m}");
}

#[test]
fn negative_mass_is_rejected() {
    let m = err(&replace("mass_kg = 6400.0", "mass_kg = -6400.0"));
    assert_eq!(
        m,
        "aircraft file test.toml: `mass.mass_kg` = -6400: must be a positive finite number"
    );
}

#[test]
fn main_gear_ahead_of_nose_is_rejected() {
    let m = err(&replace(
        "contact_m = [-0.55, -1.65, 1.50]",
        "contact_m = [6.0, -1.65, 1.50]",
    ));
    assert_eq!(
        m,
        "aircraft file test.toml: `gear.nose.contact_m` = [5.95, 0.0, 1.5]: nose gear must be ahead of (larger x than) both main gears"
    );
}

#[test]
fn non_positive_definite_inertia_is_rejected() {
    let m = err(&replace("ixz_kg_m2 = 1500.0", "ixz_kg_m2 = 60000.0"));
    assert!(
        m.contains("`mass.ixz_kg_m2` = 60000") && m.contains("not positive definite"),
        "{m}"
    );
}

#[test]
fn wrong_type_names_the_line() {
    let m = err(&replace("wing_area_m2 = 30.7", "wing_area_m2 = \"big\""));
    assert!(m.contains("wing_area_m2") && m.contains("line"), "{m}");
}

#[test]
fn bad_tyre_value_names_the_leg() {
    let m = err(&replace("diameter_m = 0.4572", "diameter_m = 0.0"));
    assert!(m.contains("`gear.nose.tyre.diameter_m` = 0"), "{m}");
}

#[test]
fn missing_file_names_the_path() {
    let e = Aircraft::from_file(std::path::Path::new("/nonexistent/plane.toml")).unwrap_err();
    assert!(e.to_string().contains("/nonexistent/plane.toml"));
}
