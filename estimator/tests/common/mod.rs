//! Forward construction of estimator inputs from chosen tyre forces.
//!
//! A case picks the six reduced gear-force unknowns, the aero state, thrust,
//! mass, attitude and Euler-angle rates. The tyre moment comes from explicit
//! cross products at the contact points; the angular acceleration follows
//! from Euler's equation; the Euler-angle second derivatives that produce it
//! are found numerically from the first-order kinematics alone, so the test
//! does not reuse the estimator's closed-form derivative.
#![allow(dead_code, clippy::needless_range_loop)]

use nalgebra::{Matrix3, Vector3};
use runway_friction_estimator::aero::{aero_wrench, thrust_wrench, AeroState};
use runway_friction_estimator::aircraft::Uncertainty;
use runway_friction_estimator::atmosphere::air_density_kg_m3;
use runway_friction_estimator::equilibrium::{Equilibrium, GearForcesBody};
use runway_friction_estimator::{
    Aircraft, Body, Estimate, Estimator, EstimatorConfig, EulerAngles, FdrSample, RunwayOrientation, Vec3,
};

#[derive(Clone, Debug)]
pub struct Case {
    pub euler0: [f64; 3],
    pub euler_rate: [f64; 3],
    pub gear: GearForcesBody,
    pub alpha_rad: f64,
    pub beta_rad: f64,
    pub tas_mps: f64,
    pub mass_kg: f64,
    pub thrust_n: [f64; 4],
    pub flap_rad: f64,
    pub spoiler: f64,
    pub runway: RunwayOrientation,
    pub accelerometer_m: Option<[f64; 3]>,
    pub recorded_rates: bool,
}

impl Default for Case {
    fn default() -> Self {
        Self {
            euler0: [0.0, 0.0, 0.0],
            euler_rate: [0.0; 3],
            gear: GearForcesBody {
                longitudinal_x_n: -18_000.0,
                nose_lateral_y_n: 300.0,
                main_lateral_y_n: -800.0,
                nose_z_n: -9_000.0,
                left_z_n: -24_000.0,
                right_z_n: -25_500.0,
            },
            alpha_rad: 0.02,
            beta_rad: 0.0,
            tas_mps: 40.0,
            mass_kg: 6400.0,
            thrust_n: [1100.0, 1100.0, 0.0, 0.0],
            flap_rad: 0.61,
            spoiler: 1.0,
            runway: RunwayOrientation::default(),
            accelerometer_m: None,
            recorded_rates: false,
        }
    }
}

pub fn body_rates(e: [f64; 3], ed: [f64; 3]) -> Vector3<f64> {
    let (sf, cf) = e[0].sin_cos();
    let (st, ct) = e[1].sin_cos();
    Vector3::new(
        ed[0] - ed[2] * st,
        ed[1] * cf + ed[2] * sf * ct,
        -ed[1] * sf + ed[2] * cf * ct,
    )
}

fn euler_at(c: &Case, e2: &Vector3<f64>, t: f64) -> ([f64; 3], [f64; 3]) {
    let mut e = [0.0; 3];
    let mut ed = [0.0; 3];
    for i in 0..3 {
        e[i] = c.euler0[i] + c.euler_rate[i] * t + 0.5 * e2[i] * t * t;
        ed[i] = c.euler_rate[i] + e2[i] * t;
    }
    (e, ed)
}

/// omega_dot at t = 0 for Euler second derivatives e2, by central differences.
fn omega_dot(c: &Case, e2: &Vector3<f64>) -> Vector3<f64> {
    let h = 1e-5;
    let (ep, edp) = euler_at(c, e2, h);
    let (em, edm) = euler_at(c, e2, -h);
    (body_rates(ep, edp) - body_rates(em, edm)) / (2.0 * h)
}

#[derive(Clone)]
pub struct Built {
    pub aircraft: Aircraft,
    pub samples: Vec<FdrSample>,
    /// Index of the sample whose estimate is checked (the window centre).
    pub centre: usize,
    pub omega: Vector3<f64>,
    pub omega_dot: Vector3<f64>,
}

pub fn tyre_wrench(eq: &Equilibrium, ac: &Aircraft, g: &GearForcesBody) -> (Vec3<Body>, Vec3<Body>) {
    let [n, l, r] = ac.gear_contacts_from_cg();
    let m = (l + r) * 0.5;
    let fx = Vec3::<Body>::new(g.longitudinal_x_n, 0.0, 0.0);
    let parts = [
        (eq.longitudinal_point, fx),
        (n, Vec3::new(0.0, g.nose_lateral_y_n, g.nose_z_n)),
        (m, Vec3::new(0.0, g.main_lateral_y_n, 0.0)),
        (l, Vec3::new(0.0, 0.0, g.left_z_n)),
        (r, Vec3::new(0.0, 0.0, g.right_z_n)),
    ];
    let mut f = Vec3::zero();
    let mut mo = Vec3::zero();
    for (p, fi) in parts {
        f += fi;
        mo += p.cross(&fi);
    }
    (f, mo)
}

pub fn build(c: &Case, cfg: &EstimatorConfig) -> Built {
    let mut ac = Aircraft::default_bizjet();
    ac.sensors.accelerometer_m = c.accelerometer_m;
    let eq = Equilibrium::new(
        ac.gear_contacts_from_cg(),
        ac.static_gear_loads_n(ac.mass.mass_kg),
    )
    .unwrap();
    let omega = body_rates(c.euler0, c.euler_rate);
    let rho = air_density_kg_m3(0.0, 288.15);
    let aero = aero_wrench(
        &ac,
        &AeroState {
            alpha_rad: c.alpha_rad,
            beta_rad: c.beta_rad,
            true_airspeed_mps: c.tas_mps,
            air_density_kg_m3: rho,
            flap_rad: c.flap_rad,
            spoiler_fraction: c.spoiler,
            body_rates_radps: Vec3::from_na(omega),
            height_above_ground_m: ac.aero_height_on_ground_m(),
            ..AeroState::default()
        },
    );
    let thrust = thrust_wrench(&ac, &c.thrust_n);
    let (f_tyre, m_tyre) = tyre_wrench(&eq, &ac, &c.gear);
    let inertia: Matrix3<f64> = ac.inertia_kg_m2();
    let m_total = aero.moment_n_m + thrust.moment_n_m + m_tyre;
    let omega_dot = inertia.try_inverse().unwrap() * (m_total.na() - omega.cross(&(inertia * omega)));
    // omega_dot is affine in e2: find e2 from four evaluations.
    let z = Vector3::zeros();
    let base = omega_dot_of(c, &z);
    let mut jac = Matrix3::zeros();
    for i in 0..3 {
        let mut e = Vector3::zeros();
        e[i] = 1.0;
        jac.set_column(i, &(omega_dot_of(c, &e) - base));
    }
    let e2 = jac.try_inverse().unwrap() * (omega_dot - base);
    let f_cg = (aero.force_n + thrust.force_n + f_tyre) * (1.0 / c.mass_kg);
    let f_meas = match ac.accelerometer_from_cg() {
        Some(r) => {
            let (w, wd) = (Vec3::<Body>::from_na(omega), Vec3::<Body>::from_na(omega_dot));
            f_cg + wd.cross(&r) + w.cross(&w.cross(&r))
        }
        None => f_cg,
    };
    let n = cfg.window_samples().unwrap();
    let centre = n / 2;
    let dt = cfg.sample_interval_s;
    let samples = (0..n)
        .map(|k| {
            let t = (k as f64 - centre as f64) * dt;
            // With recorded rates the attitude is held and the rates ramp
            // linearly with the chosen angular acceleration, which the
            // window differentiates exactly.
            let (e, _) = if c.recorded_rates {
                (c.euler0, c.euler_rate)
            } else {
                euler_at(c, &e2, t)
            };
            FdrSample {
                time_s: 100.0 + t,
                specific_force_body_mps2: f_meas,
                attitude: EulerAngles::new(e[0], e[1], e[2]),
                body_rates_radps: c.recorded_rates.then(|| Vec3::from_na(omega + omega_dot * t)),
                alpha_rad: c.alpha_rad,
                beta_rad: c.beta_rad,
                true_airspeed_mps: c.tas_mps,
                ground_speed_mps: c.tas_mps,
                pressure_altitude_m: 0.0,
                outside_air_temperature_k: 288.15,
                net_thrust_n: c.thrust_n,
                mass_kg: c.mass_kg,
                flap_rad: c.flap_rad,
                spoiler_fraction: c.spoiler,
                on_ground: Some(true),
                ..FdrSample::default()
            }
        })
        .collect();
    Built {
        aircraft: ac,
        samples,
        centre,
        omega,
        omega_dot,
    }
}

fn omega_dot_of(c: &Case, e2: &Vector3<f64>) -> Vector3<f64> {
    omega_dot(c, e2)
}

pub fn run(b: &Built, cfg: &EstimatorConfig) -> Estimate {
    let mut est = Estimator::new(b.aircraft.clone(), cfg.clone()).unwrap();
    let mut last = Estimate::default();
    for s in &b.samples {
        last = est.step(s);
    }
    last
}

pub fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1.0)
}

/// xorshift64* with Box-Muller: deterministic standard normals for the
/// uncertainty Monte Carlos.
pub struct Normal(pub u64);
impl Normal {
    pub fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        ((self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }
    pub fn next(&mut self) -> f64 {
        let (u1, u2) = (self.uniform(), self.uniform());
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }
}

/// The aircraft with its lift build-up (and the pitching moment with it)
/// times `lift` and its drag build-up times `drag`: the file's lift and
/// drag errors as the uncertainty table declares them. The lift and
/// parasite-drag lists are the model's own (`AeroModel::scale_lift`,
/// `scale_parasite_drag`); induced drag scales with CL^2, so its factor is
/// divided by the lift scale squared to keep it a drag error.
pub fn scaled(ac: &Aircraft, lift: f64, drag: f64) -> Aircraft {
    let mut a = ac.clone();
    let m = &mut a.aero;
    m.scale_lift(lift);
    for c in [
        &mut m.cm0,
        &mut m.cm_alpha_per_rad,
        &mut m.cm_flap_per_rad,
        &mut m.cm_spoiler,
        &mut m.cm_q,
    ] {
        *c *= lift;
    }
    m.cd_induced_k *= drag / (lift * lift);
    m.scale_parasite_drag(drag);
    m.cd_spoiler *= drag;
    a
}

/// One draw of the aircraft-file and recorder errors the uncertainty table
/// declares (lift, drag, mass, thrust, accelerometer bias, pitch offset),
/// constant over a run; [`Perturbation::sample`] adds the per-frame noise.
pub struct Perturbation {
    pub aircraft: Aircraft,
    mass: f64,
    thrust: f64,
    bias: Vec3<Body>,
    pitch_offset_rad: f64,
}

impl Perturbation {
    pub fn draw(ac: &Aircraft, rng: &mut Normal) -> Self {
        let u = &ac.uncertainty;
        let aircraft = scaled(
            ac,
            1.0 + u.lift_fraction() * rng.next(),
            1.0 + u.drag_fraction() * rng.next(),
        );
        let mass = 1.0 + u.mass_fraction * rng.next();
        let thrust = 1.0 + u.thrust_fraction * rng.next();
        let bias = Vec3::new(rng.next(), rng.next(), rng.next()) * u.specific_force_bias_mps2;
        let pitch_offset_rad = u.attitude_rad * rng.next();
        Self {
            aircraft,
            mass,
            thrust,
            bias,
            pitch_offset_rad,
        }
    }

    /// The recorded frame `s` with this run's errors and fresh noise on the
    /// specific force and the attitude (`u`: the unperturbed file's table).
    pub fn sample(&self, s: &FdrSample, u: &Uncertainty, rng: &mut Normal) -> FdrSample {
        let mut s = *s;
        s.mass_kg *= self.mass;
        s.net_thrust_n.iter_mut().for_each(|t| *t *= self.thrust);
        s.specific_force_body_mps2 = s.specific_force_body_mps2
            + self.bias
            + Vec3::new(rng.next(), rng.next(), rng.next()) * u.specific_force_mps2;
        // The resolution's offset per run, the noise per frame as the file
        // declares it (`attitude_noise_rad`, else `attitude_rad`).
        let a = s.attitude;
        let n = u.attitude_noise();
        s.attitude = EulerAngles::new(
            a.roll_rad + n * rng.next(),
            a.pitch_rad + self.pitch_offset_rad + n * rng.next(),
            a.yaw_rad + n * rng.next(),
        );
        s
    }
}
