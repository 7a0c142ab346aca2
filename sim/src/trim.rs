//! Trim of the truth aircraft on the approach: the angle of attack, elevator
//! and throttle at which it flies the glide path at constant speed, wings
//! level, with zero pitch acceleration. Newton's method on the body-axis
//! force and pitching-moment balance with a finite-difference Jacobian.

use crate::autopilot::Trim;
use crate::truth::aero::{aero_forces, AeroInputs, Surfaces};
use crate::truth::{AirState, EngineState, TruthAircraft};
use estimator::{Body, Vec3, G0_MPS2};

/// Newton iterations and convergence tolerance on the scaled residual.
const MAX_ITERATIONS: usize = 30;
const TOLERANCE: f64 = 1e-10;
/// Finite-difference steps of the Jacobian (rad, rad, throttle fraction).
const STEPS: [f64; 3] = [1e-6, 1e-6, 1e-6];

/// Body-axis residuals (x force / W, z force / W, pitch moment / (W c)) at
/// `u = [alpha, elevator, throttle]` flying `speed_mps` on the flight path
/// angle `gamma_rad` (negative descending).
fn residual(
    ac: &TruthAircraft,
    air: &AirState,
    flap_rad: f64,
    height_m: f64,
    speed_mps: f64,
    gamma_rad: f64,
    u: [f64; 3],
) -> [f64; 3] {
    let [alpha, elevator, throttle] = u;
    let theta = alpha + gamma_rad;
    let a = aero_forces(
        &ac.aero,
        &ac.reference,
        ac.aero_reference_from_cg(),
        &AeroInputs {
            alpha_rad: alpha,
            beta_rad: 0.0,
            true_airspeed_mps: speed_mps,
            air_density_kg_m3: air.density_kg_m3,
            mach: speed_mps / air.speed_of_sound_mps,
            flap_rad,
            spoiler_position: 0.0,
            body_rates_radps: Vec3::zero(),
            height_m,
            surfaces: Surfaces {
                elevator_rad: elevator,
                ..Surfaces::default()
            },
            wind_axes_sin_cos: None,
        },
    );
    let sigma = air.density_kg_m3 / crate::truth::atmosphere::SEA_LEVEL_DENSITY_KG_M3;
    let (mut f, mut m) = (a.force_body_n, a.moment_body_n_m);
    for (i, e) in ac.engines.iter().enumerate() {
        let st = EngineState {
            spool: throttle,
            ..EngineState::default()
        };
        let t = Vec3::<Body>::from_array(e.direction())
            * st.net_thrust_n(e, speed_mps / air.speed_of_sound_mps, sigma);
        f += t;
        m += ac.engine_position_from_cg(i).cross(&t);
    }
    let w = ac.mass.mass_kg * G0_MPS2;
    let g_body = Vec3::<Body>::new(-w * theta.sin(), 0.0, w * theta.cos());
    let f = f + g_body;
    [f.x() / w, f.z() / w, m.y() / (w * ac.reference.mean_chord_m)]
}

/// Solve the trim; fails (naming the reason) when the aircraft cannot fly
/// the approach at that speed (beyond its lift, elevator or thrust).
pub fn trim_approach(
    ac: &TruthAircraft,
    air: &AirState,
    flap_rad: f64,
    height_m: f64,
    speed_mps: f64,
    gamma_rad: f64,
) -> Result<Trim, String> {
    let f = |u: [f64; 3]| residual(ac, air, flap_rad, height_m, speed_mps, gamma_rad, u);
    let mut u = [0.02, -0.1, 0.2];
    for _ in 0..MAX_ITERATIONS {
        let r = f(u);
        if r.iter().map(|v| v * v).sum::<f64>().sqrt() < TOLERANCE {
            let t = Trim {
                alpha_rad: u[0],
                elevator_rad: u[1],
                throttle: u[2],
            };
            if !(0.0..=1.0).contains(&t.throttle) {
                return Err(format!(
                    "approach trim needs throttle {:.2} (outside idle..max): the speed or glide path cannot be flown",
                    t.throttle
                ));
            }
            if t.elevator_rad.abs() > 0.35 || t.alpha_rad.abs() > 0.25 {
                return Err(format!(
                    "approach trim at alpha {:.1} deg, elevator {:.1} deg is outside the tables: speed too low",
                    t.alpha_rad.to_degrees(),
                    t.elevator_rad.to_degrees()
                ));
            }
            return Ok(t);
        }
        // Jacobian by forward differences, then one Newton step (Cramer).
        let mut j = [[0.0; 3]; 3];
        for k in 0..3 {
            let mut up = u;
            up[k] += STEPS[k];
            let rp = f(up);
            for i in 0..3 {
                j[i][k] = (rp[i] - r[i]) / STEPS[k];
            }
        }
        let du = solve3(j, [-r[0], -r[1], -r[2]]).ok_or("approach trim: singular Jacobian")?;
        for k in 0..3 {
            u[k] += du[k];
        }
    }
    Err("approach trim did not converge".into())
}

fn det3(m: &[[f64; 3]; 3]) -> f64 {
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}

fn solve3(m: [[f64; 3]; 3], b: [f64; 3]) -> Option<[f64; 3]> {
    let d = det3(&m);
    if d.abs() < 1e-300 {
        return None;
    }
    let mut x = [0.0; 3];
    for (k, xk) in x.iter_mut().enumerate() {
        let mut mk = m;
        for i in 0..3 {
            mk[i][k] = b[i];
        }
        *xk = det3(&mk) / d;
    }
    Some(x)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::truth::Atmosphere;

    #[test]
    fn trimmed_on_the_glide_path_the_forces_balance_and_the_throttle_is_plausible() {
        let ac = TruthAircraft::default_bizjet();
        let air = Atmosphere::new(0.0, 288.15).at_height(120.0);
        let v = 54.0;
        let g = -3f64.to_radians();
        let t = trim_approach(&ac, &air, 0.61, 120.0, v, g).unwrap();
        let r = residual(
            &ac,
            &air,
            0.61,
            120.0,
            v,
            g,
            [t.alpha_rad, t.elevator_rad, t.throttle],
        );
        assert!(r.iter().all(|x| x.abs() < 1e-9), "{r:?}");
        // Landing flap, 105 kt: a few degrees of alpha, trailing edge up,
        // some thrust against the drag the descent does not pay for.
        assert!((0.0..0.12).contains(&t.alpha_rad), "alpha {}", t.alpha_rad);
        assert!(t.elevator_rad < 0.0, "elevator {}", t.elevator_rad);
        assert!((0.02..0.6).contains(&t.throttle), "throttle {}", t.throttle);
        // Too slow to fly: an error, not a wrong trim.
        assert!(trim_approach(&ac, &air, 0.61, 120.0, 25.0, g).is_err());
    }
}
