//! Offline self-calibration of the a priori aircraft model on the same
//! recording (issue 9; the identifiability argument is in docs/estimator.md,
//! "Self-calibration").
//!
//! Where the tyre forces are known ([`segments`]: airborne approach, free
//! roll, standing) the estimator's own equations give a residual that must
//! vanish: the whole tyre wrench in the air, the longitudinal tyre force
//! less the rolling resistance in the free roll, the specific force less
//! gravity at rest. Every factor ([`factors`]) enters that residual linearly,
//! so one weighted linear least squares over all segments identifies them
//! together ([`lsq`]), each with a sigma from the residual variance and the
//! normal matrix, the segments it came from and their frames. The least
//! squares is prior-weighted (MAP): each factor has a Gaussian prior about
//! its a priori value with the aircraft file's declared uncertainty, so a
//! direction the flight does not see stays at the prior instead of being
//! fitted to noise. A factor whose posterior sigma is still close to its
//! prior's is reported "not identified by this flight: prior kept" with the
//! reason; a factor outside its bounds is fixed at the bound and reported.
//! The full posterior covariance goes into `mu_sigma` and `mu_braking_sigma`
//! ([`estimate_calibrated`]).
//!
//! The factors are per configuration, coupled: the approach's own lift,
//! drag, thrust and trim ([`Calibration::airborne_factors`]) are fitted on
//! the airborne rows; the ground roll's ([`Calibration::factors`]) on the
//! free roll and standing segments, and tied to the approach's by a
//! pseudo-observation "equal, give or take the configuration sigma"
//! ([`CalibrationConfig::configuration_sigma`]), so the approach informs
//! the ground roll as far as a file's error carries over between
//! configurations. The spoiler drag increment (ground only) has its own
//! factor. The free roll's reference, the file's rolling resistance, is a
//! nuisance estimated with the factors. Airborne frames need a height
//! above the runway ([`height`]).
//!
//! The columns of the linear model are formed by running the estimator
//! itself ([`crate::estimate_offline`]) with each factor stepped: no second
//! copy of the equations. Allocation is fine here (offline); the per-frame
//! estimator is untouched.

pub mod factors;
pub mod height;
pub mod kinematic;
pub mod lsq;
pub mod online;
pub mod segments;

pub use factors::{FactorKind, FactorSet};
pub use lsq::{CalibrationLimits, FactorResult, FactorStatus};
pub use online::{OnlineCalibrator, OnlineConfig, OnlineReport, OnlineState};
pub use segments::{find_segments, Segment, SegmentKind};

use crate::aircraft::Aircraft;
use crate::estimator::{estimate_offline, ConfigError, EstimatorConfig};
use crate::frames::{Body, Ned, Vec3};
use crate::sample::{Estimate, FdrSample};
use serde::Serialize;

/// Settings of the calibration.
#[derive(Clone, Debug, PartialEq)]
pub struct CalibrationConfig {
    /// One-sigma fractional error of the aircraft file's rolling resistance,
    /// which the free roll takes as the longitudinal tyre force; the error
    /// is a nuisance estimated with the factors (default 0.5: 0.02 +- 0.01,
    /// the spread of carcass hysteresis over speed, load and tyre, 0.012 to
    /// 0.031 in the simulator's Balkwill model, plus a wet or contaminated
    /// runway's displacement drag, which the calibration cannot tell from
    /// aerodynamic drag and which is what is being measured: the runway
    /// state is not known when calibrating).
    pub rolling_resistance_sigma_fraction: f64,
    pub limits: CalibrationLimits,
    /// Apply the pitching-moment trim identified on the approach to the
    /// whole recording (default true).
    pub apply_pitch_trim: bool,
    /// Use airborne segments (default true). Set false when the angle of
    /// attack is not recorded but derived from pitch (valid on the ground
    /// only): the airborne aerodynamics would be evaluated at a wrong alpha.
    pub use_airborne: bool,
    /// Prior one sigma of the pitch trim (in Cm). The aircraft file declares
    /// no pitching-moment uncertainty; default 0.02, the spread of a
    /// business jet's zero-lift pitching moment with flap setting and
    /// centre-of-gravity position.
    pub pitch_trim_prior_sigma: f64,
    /// Fit one lift, drag and pitch trim for the whole recording, i.e.
    /// apply the approach's scales to the ground roll (default false: the
    /// factors are per configuration, and the ground roll uses only what
    /// the free roll and the standing segments identify, plus the
    /// configuration-independent thrust and accelerometer biases). Kept for
    /// comparison: on the simulator's approach landings the approach's
    /// scales moved the braking mu away from the truth.
    pub airborne_to_ground: bool,
    /// The configuration coupling ([`lsq::Stats::set_coupling`]): one sigma
    /// of the difference between the ground roll's and the approach's
    /// lift scale, drag scale, thrust scale and pitch trim
    /// ([`lsq::AIRBORNE_KINDS`] order). Infinite: independent
    /// configurations (the approach's factors reported only); 0 is
    /// [`CalibrationConfig::airborne_to_ground`]. Default
    /// [`DEFAULT_CONFIGURATION_SIGMA`].
    pub configuration_sigma: [f64; lsq::AIRBORNE_KINDS.len()],
    /// Use the ground runs' ground speed against the integrated specific
    /// force for the accelerometer biases ([`kinematic`]; default false:
    /// on the simulator's landings it halved the correct file's snow-ice
    /// error and left dry and wet as they were, but with perturbed files
    /// its bias traded against their drag and thrust and the snow-ice
    /// worst case grew from 3.0 to 3.6 %: docs/estimator.md "The ground
    /// speed").
    pub use_ground_speed: bool,
}

/// How far a file's error may differ between the approach and the ground
/// configuration, one sigma: lift 5 %, drag 2 %, thrust 2 %, pitch trim
/// 0.008 in Cm. The lift and drag scales multiply the terms both
/// configurations share (cl0, flap, alpha; cd0, gear, flap, induced); the
/// ground-only terms have their own factor (the spoiler drag,
/// `ground_drag_scale`) or are not fitted (the ground effect, the spoiler
/// lift): their error is the difference. Measured on the shipped file
/// against the simulator's own aerodynamics, with the truth's inputs
/// (`cargo run --release -p integration-tests --example aero_probe`): file
/// over truth, approach and free roll, lift 1.022 and 0.944, drag 0.976
/// and 0.954. The lift's 8 % difference is wider than 5 %, and the ground
/// lift moves mu little (a small part of the load at braking speeds); the
/// thrust is the same engine in both. A judgment with one
/// measurement behind it, not a fit: docs/estimator.md, "Self-calibration".
pub const DEFAULT_CONFIGURATION_SIGMA: [f64; lsq::AIRBORNE_KINDS.len()] = [0.05, 0.02, 0.02, 0.008];

impl Default for CalibrationConfig {
    fn default() -> Self {
        Self {
            rolling_resistance_sigma_fraction: 0.5,
            limits: CalibrationLimits::default(),
            apply_pitch_trim: true,
            use_airborne: true,
            pitch_trim_prior_sigma: 0.02,
            airborne_to_ground: false,
            configuration_sigma: DEFAULT_CONFIGURATION_SIGMA,
            use_ground_speed: false,
        }
    }
}

/// The outcome: segments, every factor with its value or the reason why
/// the prior was kept, and the factor set to apply.
#[derive(Clone, Debug, Serialize)]
pub struct Calibration {
    pub segments: Vec<Segment>,
    /// The factors applied to the ground roll (every frame of the
    /// calibrated estimate), in [`FactorKind::ALL`] order: the lift, drag
    /// and spoiler drag of the ground configuration (from the free roll),
    /// and the configuration-independent thrust scales and accelerometer
    /// biases (from every segment).
    pub factors: Vec<FactorResult>,
    /// The factors applied: identified (or at a bound) ones at their value,
    /// prior-kept ones at the a priori value.
    pub set: FactorSet,
    /// The approach configuration's own lift scale, drag scale and pitch
    /// trim (flap, approach alpha, out of ground effect), fitted on the
    /// airborne segments: reported (a file that is off shows here), not
    /// applied to the ground roll. Kinds [`lsq::AIRBORNE_KINDS`], names
    /// `airborne_*`. Empty with [`CalibrationConfig::airborne_to_ground`].
    pub airborne_factors: Vec<FactorResult>,
    /// [`Calibration::set`] with the airborne lift, drag and trim.
    pub airborne_set: FactorSet,
    /// Full posterior covariance of the ground-roll factors, in
    /// [`FactorKind::ALL`] order (units of the factors: 1, m/s^2, Cm).
    pub covariance: Vec<Vec<f64>>,
    /// Condition number of the column-scaled data-only normal matrix of the
    /// factors finally identified (1 is perfectly separated).
    pub condition_number: f64,
    /// RMS residual per equation group after the fit (N or N m).
    pub residual_rms: Vec<(String, f64)>,
    pub notes: Vec<String>,
}

impl Calibration {
    /// True when at least one factor was identified.
    pub fn any_identified(&self) -> bool {
        self.factors.iter().any(|f| f.status != FactorStatus::PriorKept)
    }

    pub fn factor(&self, k: FactorKind) -> &FactorResult {
        self.factors
            .iter()
            .find(|f| f.kind == k)
            .expect("every kind is reported")
    }

    /// The calibrated aircraft: the factors applied, and the uncertainty
    /// table's terms that the factors cover (lift, drag, thrust, x/z
    /// accelerometer bias) set to zero, because [`estimate_calibrated`]
    /// adds the factors' full posterior covariance instead (with
    /// `external_aero`, the built-in model's factors do not apply and the
    /// lift and drag fractions stay). The y bias goes with them: it does
    /// not enter the longitudinal friction or the load split.
    pub fn aircraft(&self, ac: &Aircraft, external_aero: bool) -> Aircraft {
        let mut out = self.set.apply_to_aircraft(ac);
        let u = &mut out.uncertainty;
        if !external_aero {
            u.lift_fraction = Some(0.0);
            u.drag_fraction = Some(0.0);
        }
        u.thrust_fraction = 0.0;
        u.specific_force_bias_mps2 = 0.0;
        out
    }

    pub fn samples(&self, samples: &[FdrSample]) -> Vec<FdrSample> {
        self.set.apply_to_samples(samples)
    }
}

// Every ground-roll factor has a correlated slot of its own.
const _: () = assert!(lsq::NF <= crate::sample::N_CORRELATED - crate::sample::CALIBRATION_SLOT);

/// Equation groups (each with its own residual variance).
pub(crate) const GROUPS: [&str; 7] = [
    "airborne tyre force x (N)",
    "airborne tyre force z (N)",
    "airborne tyre moment y (N m)",
    "free-roll longitudinal force less rolling resistance (N)",
    "standing specific force along the heading x mass (N)",
    "standing specific force z plus g x mass (N)",
    "ground speed less the integrated along-runway specific force (m/s)",
];

/// The group of the ground runs' rows ([`kinematic`]).
pub(crate) const GROUND_SPEED_GROUP: usize = 6;

/// Position of `k` in [`FactorKind::ALL`].
fn index(k: FactorKind) -> usize {
    FactorKind::ALL
        .iter()
        .position(|x| *x == k)
        .expect("every kind is in ALL")
}

/// The per-frame quantities the residuals are made of, from one estimate run.
fn air_quantities(e: &Estimate) -> [f64; 3] {
    [
        e.tyre_force_body_n.x(),
        e.tyre_force_body_n.z(),
        e.tyre_moment_body_n_m.y(),
    ]
}

/// The airborne rows' [`air_quantities`] per sigma of the thrust line's
/// incidence (`uncertainty.thrust_incidence_rad`): the tyre wrench is
/// `m f - aero - thrust`, so it moves by minus the thrust wrench's
/// incidence derivative. The free roll's thrust is along the runway to
/// within `sin i`, a second-order change there, and gets none.
pub(crate) fn thrust_line_sensitivity(ac: &Aircraft, s: &FdrSample) -> [f64; 3] {
    let sigma = ac.uncertainty.thrust_incidence_rad;
    if sigma == 0.0 {
        return [0.0; 3];
    }
    let d = crate::aero::thrust_wrench_incidence_derivative(ac, &s.net_thrust_n);
    [
        -d.force_n.x() * sigma,
        -d.force_n.z() * sigma,
        -d.moment_n_m.y() * sigma,
    ]
}

fn rolling_coefficients(ac: &Aircraft, gs: f64) -> [f64; 3] {
    let g = &ac.gear;
    [&g.nose, &g.left, &g.right].map(|l| l.tyre.rolling_resistance + l.tyre.rolling_resistance_per_mps * gs)
}

fn free_quantity(ac: &Aircraft, s: &FdrSample, e: &Estimate) -> (f64, f64) {
    let rr = rolling_coefficients(ac, s.ground_speed_mps);
    let resist: f64 = (0..3).map(|i| rr[i] * e.gear[i].normal_load_n).sum();
    (e.longitudinal_friction_n - resist, resist)
}

/// Calibrate on `samples`. Returns the calibration (possibly with every
/// factor at its prior, when no segment is found) and the a priori estimates.
pub fn calibrate(
    aircraft: &Aircraft,
    config: &EstimatorConfig,
    samples: &[FdrSample],
    cal: &CalibrationConfig,
) -> Result<(Calibration, Vec<Estimate>), ConfigError> {
    let mut notes = Vec::new();
    let filled = height::airborne_heights(samples, aircraft.aero_height_on_ground_m());
    let samples = match &filled {
        Some((s, fill)) => {
            notes.push(height_note(fill));
            s.as_slice()
        }
        None => samples,
    };
    let prior = estimate_offline(aircraft.clone(), config.clone(), samples)?;
    let rr_mean = {
        let r = rolling_coefficients(aircraft, 0.0);
        (r[0] + r[1] + r[2]) / 3.0
    };
    let mut segments = find_segments(config, samples, &prior, rr_mean);
    let dropped_airborne = !cal.use_airborne && segments.iter().any(|s| s.kind == SegmentKind::Airborne);
    if dropped_airborne {
        segments.retain(|s| s.kind != SegmentKind::Airborne);
        notes.push("airborne segments not used: the angle of attack is not recorded (derived from pitch, valid on the ground only)".to_string());
    }
    // The ground runs: the accelerometer's along-runway error from the
    // ground speed (held samples reconstructed: a held speed lags by half
    // its interval, which over a braking roll's changing deceleration would
    // read as a bias).
    let mut ground_speed_rows = Vec::new();
    if cal.use_ground_speed {
        let (reconstructed, _) = crate::held::reconstruct_held(samples);
        let (runs, rows) = kinematic::ground_rows(config, &reconstructed, &prior);
        segments.extend(runs);
        segments.sort_by_key(|s| s.first);
        ground_speed_rows = rows;
    }
    let mut rows = Vec::new();
    if !dropped_airborne && segments.iter().all(|s| s.kind != SegmentKind::Airborne) {
        notes.push(if samples.iter().all(|s| s.on_ground.is_none()) {
            "no airborne segment: the recording has no air/ground discrete".to_string()
        } else {
            "no airborne segment in the recording".to_string()
        });
    }
    // The spoilers were out in a free roll (their drag increment had a
    // term there, which the fit does not use: lsq::to_free_roll_columns).
    let mut spoiler_in_free_roll = false;
    if !segments.is_empty() {
        // Columns: the estimator re-run with each factor stepped.
        let mut runs = Vec::new();
        for k in FactorKind::ALL {
            let mut set = FactorSet::default();
            set.set(k, k.identity() + k.step());
            let est = estimate_offline(
                set.apply_to_aircraft(aircraft),
                config.clone(),
                &set.apply_to_samples(samples),
            )?;
            runs.push(est);
        }
        for seg in &segments {
            for f in seg.first..=seg.last {
                let s = &samples[f];
                match seg.kind {
                    // Its rows come from `kinematic` (below).
                    SegmentKind::GroundRun => {}
                    SegmentKind::Airborne => {
                        let q0 = air_quantities(&prior[f]);
                        let tl = thrust_line_sensitivity(aircraft, s);
                        for (c, q) in q0.iter().enumerate() {
                            let mut a = [0.0; lsq::NP];
                            for (j, k) in FactorKind::ALL.iter().enumerate() {
                                a[j] = (air_quantities(&runs[j][f])[c] - q) / k.step();
                            }
                            if !cal.airborne_to_ground {
                                lsq::to_airborne_columns(&mut a);
                            }
                            rows.push(lsq::Row {
                                group: c,
                                kind: seg.kind,
                                frame: f,
                                r0: *q,
                                a,
                                rr_sens: 0.0,
                                tl_sens: tl[c],
                            });
                        }
                    }
                    SegmentKind::FreeRoll => {
                        let (q0, resist) = free_quantity(aircraft, s, &prior[f]);
                        let mut a = [0.0; lsq::NP];
                        for (j, k) in FactorKind::ALL.iter().enumerate() {
                            a[j] = (free_quantity(aircraft, s, &runs[j][f]).0 - q0) / k.step();
                        }
                        spoiler_in_free_roll |= a[index(FactorKind::GroundDragScale)] != 0.0;
                        lsq::to_free_roll_columns(&mut a);
                        rows.push(lsq::Row {
                            group: 3,
                            kind: seg.kind,
                            frame: f,
                            r0: q0,
                            a,
                            rr_sens: -resist * cal.rolling_resistance_sigma_fraction,
                            tl_sens: 0.0,
                        });
                    }
                    SegmentKind::Standing => {
                        // At rest the specific force is minus gravity:
                        // f_ned = (0, 0, -g). Residuals along the runway
                        // heading and down, times the mass.
                        let c_nb = s.attitude.body_to::<Ned>();
                        let (sh, ch) = config.runway.heading_rad.sin_cos();
                        let along = |v: Vec3<Ned>| v.x() * ch + v.y() * sh;
                        let m = s.mass_kg;
                        let f_ned = c_nb * s.specific_force_body_mps2;
                        let ex = c_nb * Vec3::<Body>::new(1.0, 0.0, 0.0);
                        let ez = c_nb * Vec3::<Body>::new(0.0, 0.0, 1.0);
                        let ix = index(FactorKind::AccelBiasX);
                        let iz = index(FactorKind::AccelBiasZ);
                        let mut ax = [0.0; lsq::NP];
                        ax[ix] = -m * along(ex);
                        ax[iz] = -m * along(ez);
                        let mut az = [0.0; lsq::NP];
                        az[ix] = -m * ex.z();
                        az[iz] = -m * ez.z();
                        for (group, r0, a) in [
                            (4, m * along(f_ned), ax),
                            (5, m * (f_ned.z() + crate::G0_MPS2), az),
                        ] {
                            rows.push(lsq::Row {
                                group,
                                kind: seg.kind,
                                frame: f,
                                r0,
                                a,
                                rr_sens: 0.0,
                                tl_sens: 0.0,
                            });
                        }
                    }
                }
            }
        }
    }
    // One row a second of each ground run; consecutive rows of a run get
    // consecutive frame numbers (the least squares pairs them for the
    // residual's lag-1 correlation), runs apart by a gap.
    let mut pair_id = 0;
    for k in &ground_speed_rows {
        if k.seq == 0 {
            pair_id += 2;
        }
        let mut a = [0.0; lsq::NP];
        a[index(FactorKind::AccelBiasX)] = k.a_bias_x;
        a[index(FactorKind::AccelBiasZ)] = k.a_bias_z;
        rows.push(lsq::Row {
            group: GROUND_SPEED_GROUP,
            kind: SegmentKind::GroundRun,
            frame: pair_id,
            r0: k.r0,
            a,
            rr_sens: 0.0,
            tl_sens: 0.0,
        });
        pair_id += 1;
    }
    let weight_n = aircraft.mass.mass_kg * crate::G0_MPS2;
    let prior_sigma = prior_sigmas(aircraft, cal);
    let mut fit = lsq::fit(
        &rows,
        &segments,
        weight_n,
        aircraft.geometry.mean_chord_m,
        &cal.limits,
        &prior_sigma,
        &if cal.airborne_to_ground {
            [f64::INFINITY; lsq::AIRBORNE_KINDS.len()]
        } else {
            cal.configuration_sigma
        },
    );
    let has_air = segments.iter().any(|s| s.kind == SegmentKind::Airborne);
    let mut airborne_factors = fit.factors.split_off(lsq::NF);
    let mut airborne_set = fit.airborne_set;
    if cal.airborne_to_ground {
        airborne_factors.clear();
        airborne_set = fit.set;
    }
    if config.use_external_aero {
        for f in fit.factors.iter_mut().chain(airborne_factors.iter_mut()) {
            if matches!(
                f.kind,
                FactorKind::LiftScale
                    | FactorKind::DragScale
                    | FactorKind::GroundDragScale
                    | FactorKind::PitchTrim
            ) && f.status != FactorStatus::PriorKept
            {
                f.keep_prior(
                    "external aerodynamics configured: the built-in model's factors do not apply".into(),
                );
                fit.set.set(f.kind, f.kind.identity());
                airborne_set.set(f.kind, f.kind.identity());
            }
        }
    }
    for f in airborne_factors.iter_mut() {
        if !has_air && f.status == FactorStatus::PriorKept {
            f.reason = Some("no airborne segment used: the approach configuration is not calibrated".into());
        }
    }
    if !cal.airborne_to_ground {
        // The ground configuration's lift and pitching moment: the free
        // roll's longitudinal balance does not see them (the lift only
        // through the rolling resistance of the load it takes off), and the
        // approach's do not hold on the ground.
        for f in fit.factors.iter_mut() {
            if matches!(f.kind, FactorKind::LiftScale | FactorKind::PitchTrim)
                && f.status == FactorStatus::PriorKept
            {
                let air = lsq::airborne_index(f.kind).and_then(|p| airborne_factors.get(p - lsq::NF));
                let coupling = lsq::AIRBORNE_KINDS
                    .iter()
                    .position(|k| *k == f.kind)
                    .map_or(f64::INFINITY, |p| cal.configuration_sigma[p]);
                let told = match air {
                    Some(a) if a.status != FactorStatus::PriorKept && coupling.is_finite() => format!(
                        "; coupled to the approach's {} {:.4} +- {:.4} with a configuration sigma of {coupling}, which does not narrow it below {} of its prior",
                        a.name,
                        a.value,
                        a.sigma.unwrap_or(f64::NAN),
                        cal.limits.max_posterior_prior_ratio
                    ),
                    Some(a) if a.status != FactorStatus::PriorKept => format!(
                        "; the approach's {} {:.4} +- {:.4} is not applied (configurations uncoupled)",
                        a.name,
                        a.value,
                        a.sigma.unwrap_or(f64::NAN)
                    ),
                    _ => String::new(),
                };
                f.reason = Some(format!(
                    "ground configuration (spoilers, ground effect, alpha near zero): not identified by the free roll, whose longitudinal balance does not determine it: the aircraft file's value is kept with its prior sigma{told}"
                ));
            }
        }
    }
    if spoiler_in_free_roll {
        // Not a zero term: its prior stays in mu_sigma (estimate_calibrated
        // leaves only zero-term factors out).
        for f in fit.factors.iter_mut() {
            if f.kind == FactorKind::GroundDragScale && f.status == FactorStatus::PriorKept {
                f.reason = Some(lsq::SPOILER_NOT_FROM_FREE_ROLL.into());
            }
        }
    }
    if !cal.apply_pitch_trim {
        fit.set.pitch_trim_cm = 0.0;
        notes.push("pitch trim identified but not applied (apply_pitch_trim = false)".into());
    }
    let identified = |k: FactorKind| {
        fit.factors
            .iter()
            .find(|f| f.kind == k)
            .is_some_and(|f| f.status == FactorStatus::Identified)
    };
    if identified(FactorKind::LiftScale) {
        notes.push(
            "mass is not a factor: the lift, drag and thrust scales are fitted with the recorded mass, so a mass error is absorbed and cancels in mu (docs/estimator.md)"
                .into(),
        );
    }
    if !cal.airborne_to_ground && segments.iter().any(|s| s.kind == SegmentKind::FreeRoll) {
        let corr = fit.covariance[index(FactorKind::DragScale)][index(FactorKind::ThrustScale)]
            / (fit.covariance[index(FactorKind::DragScale)][index(FactorKind::DragScale)]
                * fit.covariance[index(FactorKind::ThrustScale)][index(FactorKind::ThrustScale)])
            .sqrt();
        if identified(FactorKind::DragScale) && corr.abs() > 0.5 {
            notes.push(format!(
                "ground roll: drag_scale and thrust_scale are correlated {corr:.2} after the fit: at idle thrust the free roll determines their combination (drag less idle thrust) better than either, and that combination is what the braking estimate needs; the covariance carries it into mu_sigma"
            ));
        }
    }
    if let Some((d, sd)) = fit.rolling_resistance {
        let f = cal.rolling_resistance_sigma_fraction;
        notes.push(format!(
            "free roll: the rolling resistance it takes as the tyre force, estimated with the factors as a nuisance: {:.4} +- {:.4} (the file's {:.4} +- {:.4})",
            rr_mean * (1.0 + d * f),
            rr_mean * sd * f,
            rr_mean,
            rr_mean * f
        ));
    }
    if let Some((d, sd)) = fit.thrust_line {
        let f = aircraft.uncertainty.thrust_incidence_rad.to_degrees();
        notes.push(format!(
            "approach: the thrust line's incidence error, estimated with the factors as a nuisance: {:+.2} +- {:.2} deg (the file declares +- {f:.2} deg)",
            d * f,
            sd * f
        ));
    }
    notes.extend(fit.notes);
    Ok((
        Calibration {
            segments,
            factors: fit.factors,
            set: fit.set,
            airborne_factors,
            airborne_set,
            covariance: fit.covariance[..lsq::NF]
                .iter()
                .map(|r| r[..lsq::NF].to_vec())
                .collect(),
            condition_number: fit.condition_number,
            residual_rms: GROUPS
                .iter()
                .zip(fit.group_rms)
                .filter(|(_, r)| r.is_finite())
                .map(|(g, r)| (g.to_string(), r))
                .collect(),
            notes,
        },
        prior,
    ))
}

/// The calibration's note on the airborne frames' heights.
fn height_note(fill: &height::HeightFill) -> String {
    let refs: Vec<String> = fill.references_m.iter().map(|p| format!("{p:.1} m")).collect();
    let mut n = format!(
        "airborne frames without a recorded height above the runway: {} got one from the pressure altitude above the on-ground pressure altitude next to them ({}), for the ground effect",
        fill.derived_frames,
        if refs.is_empty() { "none found".to_string() } else { refs.join(", ") }
    );
    if fill.missing_frames > 0 {
        n.push_str(&format!(
            "; {} have no on-ground frame within {} s and are not used",
            fill.missing_frames,
            height::REFERENCE_WINDOW_S
        ));
    }
    n
}

/// The prior one sigma of every factor, from the aircraft file's declared
/// uncertainty (the spoiler drag increment as uncertain as the drag; both
/// thrust directions as the recorded thrust), floored at 1e-9 so a file
/// that declares an exact value fixes the factor instead of dividing by zero.
pub(crate) fn prior_sigmas(ac: &Aircraft, cal: &CalibrationConfig) -> [f64; lsq::NP] {
    let u = &ac.uncertainty;
    std::array::from_fn(|j| {
        let k = lsq::param_kind(j);
        let s = match k {
            FactorKind::LiftScale => u.lift_fraction(),
            FactorKind::DragScale | FactorKind::GroundDragScale => u.drag_fraction(),
            FactorKind::ThrustScale | FactorKind::ReverseThrustScale => u.thrust_fraction,
            FactorKind::AccelBiasX | FactorKind::AccelBiasZ => u.specific_force_bias_mps2,
            FactorKind::PitchTrim => cal.pitch_trim_prior_sigma,
        };
        if s.is_finite() {
            s.max(1e-9)
        } else {
            1e-9
        }
    })
}

/// Calibrate, then estimate the recording with the calibrated aircraft and
/// frames. Returns the calibration, the a priori and the calibrated
/// estimates. The calibrated `mu_sigma` and `mu_braking_sigma` are the
/// estimator's own (noise, mass, attitude) plus `J C J^T`, with `C` the
/// factors' full posterior covariance and `J` each frame's derivative of mu
/// by each factor (the estimator re-run with that factor stepped about its
/// calibrated value): correlated factors (drag and thrust on the approach)
/// are then counted with their correlation, not as independent errors.
/// Each frame's `J` along the eigenvectors of `C` (scaled by the roots of
/// its eigenvalues) goes into the correlated slots of its
/// [`crate::sample::SigmaParts`] from [`crate::sample::CALIBRATION_SLOT`]:
/// the sigma of a phase's mean ([`crate::uncertainty::mean_sigma`]) then
/// carries `mean(J) C mean(J)^T`.
pub fn estimate_calibrated(
    aircraft: &Aircraft,
    config: &EstimatorConfig,
    samples: &[FdrSample],
    cal: &CalibrationConfig,
) -> Result<(Calibration, Vec<Estimate>, Vec<Estimate>), ConfigError> {
    let (c, prior) = calibrate(aircraft, config, samples, cal)?;
    let raw = samples;
    // The same airborne heights as the calibration's (the ground roll's
    // frames are unchanged by them).
    let filled = height::airborne_heights(samples, aircraft.aero_height_on_ground_m());
    let samples = filled.as_ref().map_or(samples, |(s, _)| s.as_slice());
    if !c.any_identified() {
        let same = prior.clone();
        return Ok((c, prior, same));
    }
    let ext = config.use_external_aero;
    let mut est = estimate_offline(c.aircraft(aircraft, ext), config.clone(), &c.samples(samples))?;
    let mut jac: Vec<(usize, Vec<(f64, f64)>)> = Vec::new();
    for (j, k) in FactorKind::ALL.iter().enumerate() {
        if c.covariance[j][j] <= 0.0 || c.factor(*k).reason.as_deref() == Some(lsq::ZERO_TERM) {
            continue;
        }
        let mut set = c.set;
        set.set(*k, c.set.get(*k) + k.step());
        let stepped = Calibration { set, ..c.clone() };
        let run = estimate_offline(
            stepped.aircraft(aircraft, ext),
            config.clone(),
            &stepped.samples(samples),
        )?;
        let d = est
            .iter()
            .zip(&run)
            .map(|(e, r)| {
                if !(e.valid && r.valid) {
                    return (f64::NAN, f64::NAN);
                }
                (
                    (r.mu_longitudinal - e.mu_longitudinal) / k.step(),
                    (r.mu_braking - e.mu_braking) / k.step(),
                )
            })
            .collect();
        jac.push((j, d));
    }
    // C = V L V^T over the factors used: frame f's J_f V sqrt(L) are its
    // effects of independent unit errors, stored in the correlated slots
    // from CALIBRATION_SLOT (so that a phase's mean carries
    // mean(J) C mean(J)^T, crate::uncertainty) and added to the frame's
    // sigmas (J C J^T).
    let m = jac.len();
    let cov = nalgebra::DMatrix::from_fn(m, m, |a, b| c.covariance[jac[a].0][jac[b].0]);
    let eig = nalgebra::SymmetricEigen::new(cov);
    for (f, e) in est.iter_mut().enumerate() {
        if !e.valid {
            continue;
        }
        for d in 0..m {
            let scale = eig.eigenvalues[d].max(0.0).sqrt();
            let (mut s0, mut s1) = (0.0, 0.0);
            for (a, (_, da)) in jac.iter().enumerate() {
                s0 += da[f].0 * eig.eigenvectors[(a, d)];
                s1 += da[f].1 * eig.eigenvectors[(a, d)];
            }
            let slot = crate::sample::CALIBRATION_SLOT + d;
            // A non-finite derivative (a frame valid in one run only)
            // contributes nothing rather than poison the frame.
            e.mu_longitudinal_parts.correlated[slot] = if s0.is_finite() { s0 * scale } else { 0.0 };
            e.mu_braking_parts.correlated[slot] = if s1.is_finite() { s1 * scale } else { 0.0 };
        }
    }
    // The mass is not a factor: the scales are fitted with the recorded
    // mass, so a mass error moves the fitted scales as well, and what
    // reaches mu is its derivative through the calibration (a consider
    // parameter of the fit), not the one at fixed factors that the
    // estimator's mass slot holds. The whole calibration is redone with
    // the mass stepped. On the simulator's perturbed-file landings the two
    // differ in size and can differ in sign (the sigma_probe example prints
    // both; tests/tests/calibration.rs holds one landing to it).
    let mass = |m: &[FdrSample]| -> Vec<FdrSample> {
        m.iter()
            .map(|x| FdrSample {
                mass_kg: x.mass_kg * (1.0 + MASS_STEP),
                ..*x
            })
            .collect()
    };
    let mut ac_m = aircraft.clone();
    ac_m.mass.mass_kg *= 1.0 + MASS_STEP;
    let (c_m, _) = calibrate(&ac_m, config, &mass(raw), cal)?;
    let run_m = estimate_offline(
        c_m.aircraft(&ac_m, ext),
        config.clone(),
        &c_m.samples(&mass(samples)),
    )?;
    let sigma_m = aircraft.uncertainty.mass_fraction;
    for (e, r) in est.iter_mut().zip(&run_m) {
        if !e.valid {
            continue;
        }
        let d = |a: f64, b: f64| {
            let v = (b - a) / MASS_STEP * sigma_m;
            if r.valid && v.is_finite() {
                v
            } else {
                0.0
            }
        };
        e.mu_longitudinal_parts.correlated[crate::sample::MASS_SLOT] =
            d(e.mu_longitudinal, r.mu_longitudinal);
        e.mu_braking_parts.correlated[crate::sample::MASS_SLOT] = d(e.mu_braking, r.mu_braking);
        e.mu_longitudinal_sigma = e.mu_longitudinal_parts.total();
        e.mu_braking_sigma = e.mu_braking_parts.total();
    }
    Ok((c, prior, est))
}

/// The relative mass step of the mass's derivative through the
/// calibration ([`estimate_calibrated`]).
const MASS_STEP: f64 = 0.01;
