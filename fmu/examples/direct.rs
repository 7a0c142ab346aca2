//! Run the estimator directly (not through FMI) on a CSV of FMU inputs.
//!
//! ```text
//! cargo run -p runway-friction-fmu --example direct -- IN.csv OUT.csv
//! ```
//!
//! IN.csv: a header of `time` and FMU input variable names (any subset, any
//! order; a missing input takes its start value), then one row per FDR frame.
//! Booleans are 0/1 or true/false. The estimator uses the FMU's default
//! parameters and the shipped aircraft (estimator/aircraft/bizjet.toml).
//!
//! OUT.csv: `time` (the input frame's time) and every FMU output, one row
//! per input row, numbers written so that they parse back bit-identically.
//! This is the reference the Python tests hold the FMU to.

use estimator::{Aircraft, Body, Estimator, EstimatorConfig, EulerAngles, FdrSample, Vec3, MAX_ENGINES};
use runway_friction_fmu::variables::{self as vars, Causality, Start, VARIABLES};
use std::collections::HashMap;
use std::process::ExitCode;

fn run(input: &str, output: &str) -> Result<usize, String> {
    let text = std::fs::read_to_string(input).map_err(|e| format!("read {input}: {e}"))?;
    let mut lines = text.lines().filter(|l| !l.trim().is_empty());
    let header: Vec<String> = lines
        .next()
        .ok_or("empty input file")?
        .split(',')
        .map(|s| s.trim().to_string())
        .collect();
    let time_col = header
        .iter()
        .position(|h| h == "time")
        .ok_or("no `time` column")?;
    for h in &header {
        let ok = h == "time"
            || VARIABLES
                .iter()
                .any(|v| v.name == h && v.causality == Causality::Input);
        if !ok {
            return Err(format!("column `{h}` is not an FMU input"));
        }
    }
    // Start values of every input.
    let mut defaults: HashMap<&str, f64> = HashMap::new();
    for v in VARIABLES.iter().filter(|v| v.causality == Causality::Input) {
        let x = match v.start {
            Start::Real(x) => x,
            Start::Boolean(b) => f64::from(u8::from(b)),
            Start::Integer(i) => f64::from(i),
            _ => 0.0,
        };
        defaults.insert(v.name, x);
    }
    let aircraft = Aircraft::default_bizjet();
    let default_mass = aircraft.mass.mass_kg;
    let mut est = Estimator::new(aircraft, EstimatorConfig::default()).map_err(|e| e.to_string())?;

    let outputs: Vec<&str> = VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| v.name)
        .collect();
    let mut out = String::new();
    out.push_str("time,");
    out.push_str(&outputs.join(","));
    out.push('\n');
    let mut rows = 0;
    for (n, line) in lines.enumerate() {
        let cells: Vec<&str> = line.split(',').map(str::trim).collect();
        if cells.len() != header.len() {
            return Err(format!(
                "row {}: {} cells for {} columns",
                n + 2,
                cells.len(),
                header.len()
            ));
        }
        let mut row = defaults.clone();
        let mut time = 0.0;
        for (k, (h, c)) in header.iter().zip(&cells).enumerate() {
            let x = match *c {
                "true" | "True" => 1.0,
                "false" | "False" => 0.0,
                _ => c
                    .parse::<f64>()
                    .map_err(|e| format!("row {} column `{h}`: {e}", n + 2))?,
            };
            if k == time_col {
                time = x;
            } else if let Some(slot) = row.get_mut(h.as_str()) {
                *slot = x;
            }
        }
        let r = |name: &str| row.get(name).copied().unwrap_or(0.0);
        let b = |name: &str| r(name) != 0.0;
        let v3 = |a: &str, bb: &str, c: &str| Vec3::<Body>::new(r(a), r(bb), r(c));
        let mut thrust = [0.0; MAX_ENGINES];
        for (i, t) in thrust.iter_mut().enumerate() {
            *t = r(&format!("thrust_{}", i + 1));
        }
        let mass = r("mass");
        let sample = FdrSample {
            time_s: time,
            specific_force_body_mps2: v3("specific_force_x", "specific_force_y", "specific_force_z"),
            attitude: EulerAngles {
                roll_rad: r("roll"),
                pitch_rad: r("pitch"),
                yaw_rad: r("heading"),
            },
            body_rates_radps: b("body_rates_available")
                .then(|| v3("body_rate_p", "body_rate_q", "body_rate_r")),
            alpha_rad: r("alpha"),
            beta_rad: r("beta"),
            true_airspeed_mps: r("true_airspeed"),
            ground_speed_mps: r("ground_speed"),
            pressure_altitude_m: r("pressure_altitude"),
            outside_air_temperature_k: r("outside_air_temperature"),
            net_thrust_n: thrust,
            mass_kg: if mass == 0.0 { default_mass } else { mass },
            flap_rad: r("flap"),
            spoiler_fraction: r("spoiler"),
            elevator_rad: r("elevator"),
            stabiliser_rad: r("stabiliser"),
            brake_pressure_pa: b("brake_pressure_available")
                .then(|| [r("brake_pressure_left"), r("brake_pressure_right")]),
            antiskid_active: b("antiskid_active_known").then(|| b("antiskid_active")),
            main_wheel_speed_mps: b("wheel_speeds_available")
                .then(|| [r("wheel_speed_left"), r("wheel_speed_right")]),
            on_ground: b("on_ground_known").then(|| b("on_ground")),
            height_above_runway_m: b("height_above_runway_available").then(|| r("height_above_runway")),
            // The FMU's default parameters have use_external_aero = false.
            external_aero: None,
        };
        let e = est.step(&sample);
        let mut vals: Vec<String> = vec![format!("{time:?}")];
        for g in &e.gear {
            vals.push(format!("{:?}", g.normal_load_n));
            vals.push(format!("{:?}", g.longitudinal_friction_n));
            vals.push(format!("{:?}", g.lateral_friction_n));
        }
        for x in [
            e.total_normal_load_n,
            e.longitudinal_friction_n,
            e.lateral_friction_n,
            e.mu_longitudinal,
            e.mu_lateral,
            e.mu_braking,
            e.mu_longitudinal_sigma,
        ] {
            vals.push(format!("{x:?}"));
        }
        vals.push(u8::from(e.valid).to_string());
        vals.push(e.status.to_string());
        vals.push(format!("{:?}", e.time_s));
        // Added after the override switches (value reference 94).
        vals.push(format!("{:?}", e.mu_braking_sigma));
        // Added with the friction-limited decision (value references 101, 102).
        vals.push(u8::from(e.friction_limited.limited).to_string());
        vals.push(e.friction_limited.evidence.code().to_string());
        // Added with the real-time calibration (value references 104-144),
        // off at the FMU's default parameters: state 0, the uncalibrated mu,
        // every factor at its a priori value with sigma and status 0.
        vals.push("0".into());
        vals.push(format!("{:?}", e.mu_longitudinal));
        vals.push(format!("{:?}", e.mu_braking));
        for k in vars::APPROACH_FACTORS.iter().chain(&vars::GROUND_ROLL_FACTORS) {
            vals.push(format!("{:?}", k.identity()));
            vals.push(format!("{:?}", 0.0));
            vals.push("0".into());
        }
        vals.push(format!("{:?}", 0.0));
        vals.push(format!("{:?}", 0.0));
        // Added with the configuration coupling (value references 147-152):
        // the ground roll's lift and trim, at their a priori values.
        for k in &vars::GROUND_ROLL_COUPLED_FACTORS {
            vals.push(format!("{:?}", k.identity()));
            vals.push(format!("{:?}", 0.0));
            vals.push("0".into());
        }
        out.push_str(&vals.join(","));
        out.push('\n');
        rows += 1;
    }
    // The columns written above follow the table's output order.
    if outputs.len() != 9 + 7 + 3 + 1 + 2 + 3 + 36 + 2 + 6 {
        return Err("the FMU output table changed; update examples/direct.rs".into());
    }
    std::fs::write(output, out).map_err(|e| format!("write {output}: {e}"))?;
    Ok(rows)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.len() != 2 {
        eprintln!("usage: direct IN.csv OUT.csv");
        return ExitCode::from(2);
    }
    match run(&args[0], &args[1]) {
        Ok(n) => {
            println!("{n} frames");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("direct: {e}");
            ExitCode::FAILURE
        }
    }
}
