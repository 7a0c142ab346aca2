//! CSV writers with unit-suffixed column names.
//!
//! [`write_landing_csv`] writes one row per truth step (optionally decimated)
//! with the truth, the latest FDR frame at or before that time (sample and
//! hold, recorded units) and the latest estimate whose own time stamp is at
//! or before it, so the three can be plotted on one time axis without
//! re-sampling. [`write_fdr_csv`] writes the recorder frames alone.

use estimator::{Estimate, MAX_ENGINES};
use runway_friction_sim::fdr::{channel_names, FdrFrame};
use runway_friction_sim::{TruthSample, GEAR_NAMES};
use std::io::{self, Write};

fn truth_header() -> Vec<String> {
    let mut h: Vec<String> = [
        "time_s",
        "x_runway_m",
        "y_runway_m",
        "z_runway_m",
        "vx_runway_mps",
        "vy_runway_mps",
        "vz_runway_mps",
        "roll_runway_rad",
        "pitch_runway_rad",
        "yaw_runway_rad",
        "heading_true_rad",
        "p_radps",
        "q_radps",
        "r_radps",
        "ground_speed_mps",
        "true_airspeed_mps",
        "alpha_rad",
        "beta_rad",
        "crosswind_from_right_mps",
        "cg_height_m",
        "aero_height_m",
        "specific_force_x_body_mps2",
        "specific_force_y_body_mps2",
        "specific_force_z_body_mps2",
        "spoiler_fraction",
        "steering_rad",
        "brake_command_pilot",
        "full_braking",
        "weight_on_wheels",
        "total_normal_load_n",
        "mu_true",
        "mu_lateral_true",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    for g in GEAR_NAMES {
        for c in [
            "normal_load_n",
            "force_x_runway_n",
            "force_y_runway_n",
            "force_z_runway_n",
            "longitudinal_friction_n",
            "lateral_friction_n",
            "strut_compression_m",
            "wheel_speed_radps",
            "slip_ratio",
            "tyre_slip",
            "slip_angle_rad",
            "mu_x",
            "mu_y",
            "rolling_coefficient",
            "brake_command",
            "brake_torque_n_m",
        ] {
            h.push(format!("{g}_{c}"));
        }
    }
    for i in 0..MAX_ENGINES {
        h.push(format!("thrust_{}_n", i + 1));
    }
    h
}

fn truth_row(t: &TruthSample, out: &mut Vec<f64>) {
    let b = |v: bool| if v { 1.0 } else { 0.0 };
    out.extend_from_slice(&[
        t.time_s,
        t.position_runway_m.x(),
        t.position_runway_m.y(),
        t.position_runway_m.z(),
        t.velocity_runway_mps.x(),
        t.velocity_runway_mps.y(),
        t.velocity_runway_mps.z(),
        t.attitude_runway.roll_rad,
        t.attitude_runway.pitch_rad,
        t.attitude_runway.yaw_rad,
        t.attitude_ned.yaw_rad,
        t.body_rates_radps.x(),
        t.body_rates_radps.y(),
        t.body_rates_radps.z(),
        t.ground_speed_mps,
        t.true_airspeed_mps,
        t.alpha_rad,
        t.beta_rad,
        -t.wind_runway_mps.y(),
        t.cg_height_m,
        t.aero_height_m,
        t.specific_force_body_mps2.x(),
        t.specific_force_body_mps2.y(),
        t.specific_force_body_mps2.z(),
        t.spoiler_fraction,
        t.steering_rad,
        t.brake_command_pilot,
        b(t.full_braking),
        b(t.weight_on_wheels),
        t.total_normal_load_n,
        t.mu_true,
        t.mu_lateral_true,
    ]);
    for g in &t.gear {
        out.extend_from_slice(&[
            g.normal_load_n,
            g.force_runway_n.x(),
            g.force_runway_n.y(),
            g.force_runway_n.z(),
            g.longitudinal_friction_n,
            g.lateral_friction_n,
            g.strut_compression_m,
            g.wheel_speed_radps,
            g.slip_ratio,
            g.tyre_slip,
            g.slip_angle_rad,
            g.mu_x,
            g.mu_y,
            g.rolling_coefficient,
            g.brake_command,
            g.brake_torque_n_m,
        ]);
    }
    out.extend_from_slice(&t.net_thrust_n);
}

/// Columns of an estimate before the per-gear ones.
const N_ESTIMATE_SCALARS: usize = 13;

/// `est_friction_limited_evidence` is the FMU's `friction_limited_evidence`
/// code: 0 nothing recorded that could tell, 1 antiskid discrete, 2 wheel
/// slip, 3 brake pressure.
fn estimate_header() -> Vec<String> {
    let mut h: Vec<String> = [
        "est_time_s",
        "est_valid",
        "est_status",
        "est_mu_longitudinal",
        "est_mu_lateral",
        "est_mu_braking",
        "est_mu_longitudinal_sigma",
        "est_total_normal_load_n",
        "est_mu_braking_sigma",
        "est_friction_limited",
        "est_friction_limited_evidence",
        "est_longitudinal_friction_n",
        "est_lateral_friction_n",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    for g in GEAR_NAMES {
        h.push(format!("est_{g}_normal_load_n"));
        h.push(format!("est_{g}_longitudinal_friction_n"));
        h.push(format!("est_{g}_lateral_friction_n"));
    }
    h
}

fn estimate_row(e: Option<&Estimate>, out: &mut Vec<f64>) {
    let Some(e) = e else {
        out.extend(std::iter::repeat_n(
            f64::NAN,
            N_ESTIMATE_SCALARS + 3 * GEAR_NAMES.len(),
        ));
        return;
    };
    out.extend_from_slice(&[
        e.time_s,
        if e.valid { 1.0 } else { 0.0 },
        e.status as f64,
        e.mu_longitudinal,
        e.mu_lateral,
        e.mu_braking,
        e.mu_longitudinal_sigma,
        e.total_normal_load_n,
        e.mu_braking_sigma,
        if e.friction_limited.limited { 1.0 } else { 0.0 },
        e.friction_limited.evidence.code() as f64,
        e.longitudinal_friction_n,
        e.lateral_friction_n,
    ]);
    for g in &e.gear {
        out.extend_from_slice(&[g.normal_load_n, g.longitudinal_friction_n, g.lateral_friction_n]);
    }
}

fn write_row(w: &mut impl Write, row: &[f64]) -> io::Result<()> {
    let mut first = true;
    for v in row {
        if !first {
            w.write_all(b",")?;
        }
        first = false;
        if v.is_nan() {
            // Empty cell: no value yet.
        } else {
            // Display is the shortest round-trip form ("3" for 3.0, "-0"
            // for -0.0): the file holds every value to the last bit.
            write!(w, "{v}")?;
        }
    }
    w.write_all(b"\n")
}

/// Truth + held FDR + held estimate, one row every `decimate` truth steps.
pub fn write_landing_csv(
    w: &mut impl Write,
    truth: &[TruthSample],
    frames: &[FdrFrame],
    estimates: &[Estimate],
    decimate: usize,
) -> io::Result<()> {
    let mut header = truth_header();
    header.push("fdr_time_s".into());
    header.extend(channel_names());
    header.extend(estimate_header());
    writeln!(w, "{}", header.join(","))?;
    let decimate = decimate.max(1);
    let mut fi = 0usize;
    let mut row = Vec::with_capacity(header.len());
    // Estimates are in input order; their time stamps are non-decreasing.
    let mut order: Vec<&Estimate> = estimates.iter().filter(|e| e.time_s.is_finite()).collect();
    order.sort_by(|a, b| a.time_s.total_cmp(&b.time_s));
    let mut ei = 0usize;
    for (k, t) in truth.iter().enumerate() {
        while fi < frames.len() && frames[fi].sample.time_s <= t.time_s + 1e-9 {
            fi += 1;
        }
        while ei < order.len() && order[ei].time_s <= t.time_s + 1e-9 {
            ei += 1;
        }
        if k % decimate != 0 && k + 1 != truth.len() {
            continue;
        }
        row.clear();
        truth_row(t, &mut row);
        match fi.checked_sub(1).map(|i| &frames[i]) {
            Some(f) => {
                row.push(f.sample.time_s);
                row.extend_from_slice(&f.raw);
            }
            None => row.extend(std::iter::repeat_n(f64::NAN, 1 + channel_names().len())),
        }
        estimate_row(ei.checked_sub(1).map(|i| order[i]), &mut row);
        write_row(w, &row)?;
    }
    Ok(())
}

/// The recorder frames alone, in recorded units.
pub fn write_fdr_csv(w: &mut impl Write, frames: &[FdrFrame]) -> io::Result<()> {
    writeln!(w, "time_s,{}", channel_names().join(","))?;
    let mut row = Vec::new();
    for f in frames {
        row.clear();
        row.push(f.sample.time_s);
        row.extend_from_slice(&f.raw);
        write_row(w, &row)?;
    }
    Ok(())
}

/// The recorder frames as the FMU's inputs (SI, FMU variable names, booleans
/// as 0/1, a `time` column first): what an FMI master feeds the FMU, for
/// replaying a landing in another tool such as fmpy.
pub fn write_fmu_inputs_csv(w: &mut impl Write, frames: &[FdrFrame]) -> io::Result<()> {
    use crate::cosim::{fmu_inputs, BOOL_INPUTS, N_REAL_INPUTS, REAL_INPUTS};
    let mut header = vec!["time"];
    header.extend_from_slice(&REAL_INPUTS[..N_REAL_INPUTS]);
    header.extend_from_slice(&BOOL_INPUTS);
    writeln!(w, "{}", header.join(","))?;
    let mut row = Vec::with_capacity(header.len());
    for f in frames {
        let (reals, flags) = fmu_inputs(&f.sample);
        row.clear();
        row.push(f.sample.time_s);
        row.extend_from_slice(&reals);
        row.extend(flags.iter().map(|b| if *b { 1.0 } else { 0.0 }));
        write_row(w, &row)?;
    }
    Ok(())
}
