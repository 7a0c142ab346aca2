//! Real-time calibration (issue 9): the online calibrator against the
//! offline `calibrate` on the same frames, its allocation-free step, and the
//! FMU's approach + free roll + braking sequence (factors freeze at brake
//! application; the calibrated braking mu agrees with the offline
//! calibrated estimate with the same factors).
//!
//! The frames: one simulated approach landing (`runway-friction-sim`, its
//! own aerodynamics, 400 ft 3 deg approach, 4 s free roll, Appendix M
//! recorder with noise, quantisation and bias).

use estimator::calibrate::{
    calibrate, height, Calibration, FactorKind, FactorResult, FactorSet, FactorStatus, OnlineCalibrator,
    OnlineConfig, OnlineState,
};
use estimator::{estimate_offline, Aircraft, Estimate, EstimatorConfig, FdrSample};
use runway_friction_fmu::model::{Logger, Model, NullLogger, Status};
use runway_friction_fmu::variables::{self as vars, vr};
use runway_friction_sim::tyre::Surface;
use runway_friction_sim::{estimator_config, run_landing, FdrConfig, RunOptions, Scenario};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::{Arc, Mutex, OnceLock};

struct Counting;
thread_local! {
    static COUNTING: Cell<bool> = const { Cell::new(false) };
    static COUNT: Cell<usize> = const { Cell::new(0) };
}
// SAFETY: forwards to the system allocator; only counts.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        if COUNTING.with(Cell::get) {
            COUNT.with(|c| c.set(c.get() + 1));
        }
        // SAFETY: the caller's contract, passed on.
        unsafe { System.alloc(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        // SAFETY: the caller's contract, passed on.
        unsafe { System.dealloc(p, l) }
    }
}
#[global_allocator]
static A: Counting = Counting;

struct Landing {
    ac: Aircraft,
    cfg: EstimatorConfig,
    samples: Vec<FdrSample>,
    /// The scenario's field pressure altitude (the runway's, from the
    /// airport's elevation and the QNH as a pilot would have it).
    runway_elevation_m: f64,
}

/// One approach landing on a wet runway (simulated once per test binary).
fn landing() -> &'static Landing {
    static L: OnceLock<Landing> = OnceLock::new();
    L.get_or_init(|| {
        let ac = Aircraft::default_bizjet();
        let mut sc = Scenario::thesis(Surface::builtin("wet").expect("a built-in surface"));
        let free_roll_s: f64 = std::env::var("FREE_ROLL").map_or(8.0, |v| v.parse().unwrap());
        sc.landing.approach = Some(runway_friction_sim::autopilot::ApproachConfig {
            free_roll_s,
            ..Default::default()
        });
        let mut fdr = FdrConfig::appendix_m();
        (fdr.noise, fdr.quantise, fdr.bias) = (true, true, true);
        fdr.seed = 7;
        // A radio height: the real-time calibrator's approach rows need one
        // (it cannot know the runway's pressure altitude before touchdown),
        // and the offline one then uses the same heights.
        fdr.record_aero_height = true;
        let opts = RunOptions {
            fdr,
            seed: 3,
            ..RunOptions::default()
        };
        let r = run_landing(&ac, &sc, &opts, |_| {}).expect("the landing runs");
        let cfg = estimator_config(&ac, &sc, &opts).expect("config");
        let samples = r.frames.iter().map(|f| f.sample).collect();
        Landing {
            ac,
            cfg,
            samples,
            runway_elevation_m: sc.runway.elevation_m,
        }
    })
}

fn braking(s: &FdrSample, cfg: &EstimatorConfig) -> bool {
    s.brake_pressure_pa
        .is_some_and(|b| b[0].max(b[1]) > 0.05 * cfg.max_brake_pressure_pa)
}

/// Index of the first frame on the ground, and of the first braking frame.
fn events(l: &Landing) -> (usize, usize) {
    let td = l
        .samples
        .iter()
        .position(|s| s.on_ground == Some(true))
        .expect("a touchdown");
    let kb = td
        + l.samples[td..]
            .iter()
            .position(|s| braking(s, &l.cfg))
            .expect("a brake application");
    (td, kb)
}

fn run_online(l: &Landing, online: OnlineConfig) -> (OnlineCalibrator, Vec<Estimate>) {
    let mut c = OnlineCalibrator::new(l.ac.clone(), l.cfg.clone(), online).expect("calibrator");
    let out = l.samples.iter().map(|s| c.step(s)).collect();
    (c, out)
}

/// Relative-or-absolute closeness.
fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * (1.0 + a.abs().max(b.abs()))
}

/// The offline factor the configuration `what` uses: the approach's own
/// (`airborne_*`) for the lift, drag, thrust and trim on the approach, the
/// ground roll's otherwise.
fn offline_factor<'a>(what: &str, offline: &'a Calibration, k: FactorKind) -> &'a FactorResult {
    let own = offline.airborne_factors.iter().find(|f| f.kind == k);
    match own {
        Some(f) if what == "approach" => f,
        _ => offline.factor(k),
    }
}

fn compare(what: &str, online: &estimator::calibrate::online::ConfigFit, offline: &Calibration, tol: f64) {
    let mut identified = 0;
    for k in FactorKind::ALL {
        let (on, off) = (online.factor(k), offline_factor(what, offline, k));
        assert_eq!(on.status, off.status, "{what} {}: {on:?} vs {off:?}", k.name());
        assert!(
            close(on.value, off.value, tol),
            "{what} {}: value {} online, {} offline",
            k.name(),
            on.value,
            off.value
        );
        let s_off = off.sigma.unwrap_or(f64::NAN);
        assert!(
            close(on.sigma, s_off, tol),
            "{what} {}: sigma {} online, {s_off} offline",
            k.name(),
            on.sigma
        );
        identified += usize::from(on.status == FactorStatus::Identified);
    }
    // The residual RMS per equation group: a function of every row, so it
    // checks the accumulated rows themselves, not only what the fit made
    // of them (the free roll keeps every factor at its prior factor by
    // factor, so its values alone would compare priors).
    let mut groups = 0;
    for (name, rms) in &offline.residual_rms {
        let g = [
            "airborne tyre force x",
            "airborne tyre force z",
            "airborne tyre moment y",
            "free-roll",
        ]
        .iter()
        .position(|p| name.starts_with(p))
        .unwrap_or_else(|| panic!("{what}: unexpected group {name}"));
        assert!(
            close(online.group_rms[g], *rms, tol),
            "{what} {name}: {} vs {rms}",
            online.group_rms[g]
        );
        groups += 1;
    }
    assert!(groups > 0, "{what}: no group compared");
    assert!(
        identified > 0 || what != "approach",
        "{what}: nothing identified, the comparison would be empty"
    );
}

/// The online fit equals the offline `calibrate` on the same frames: the
/// recording cut after the brake application (where the online fit
/// freezes), starting `h` frames in (the delay: the offline estimate
/// extends the record's first frame backwards, so its first `h` frames have
/// estimates the causal one cannot have). Both configurations: the
/// approach's own factors against `airborne_factors`, the ground roll's
/// against `factors`. Tolerance 1e-9 (relative): the same rows in the same
/// statistics and solver, accumulated in another grouping (the online
/// tentative accumulator of a run's first second, merged).
#[test]
fn online_fit_equals_offline_calibrate_on_the_same_frames() {
    let l = landing();
    let h = l.cfg.window_samples().unwrap() / 2;
    let (_, kb) = events(l);
    let online = OnlineConfig {
        ground_combination: false,
        ..OnlineConfig::default()
    };
    let (c, _) = run_online(l, online.clone());
    assert_eq!(c.state(), OnlineState::Frozen);
    let rep = c.report();
    let (off, _) = calibrate(
        &l.ac,
        &l.cfg,
        &l.samples[h..kb + 4 * h],
        &online.calibration_config(),
    )
    .unwrap();
    compare("approach", &rep.approach, &off, 1e-9);
    compare("ground roll", &rep.ground, &off, 1e-9);
    // The free roll fits drag less thrust: the combination is determined.
    assert!(rep.ground_correction_sigma_n > 0.0 && rep.ground_correction_n.is_finite());
    println!(
        "approach frames {}, free-roll frames {}; ground correction {:.0} +- {:.0} N",
        rep.approach.frames, rep.ground.frames, rep.ground_correction_n, rep.ground_correction_sigma_n
    );
    // The default (combination rule, approach chained) on the same frames.
    let (d, _) = run_online(l, OnlineConfig::default());
    let d = d.report();
    for (what, fit) in [("approach", &d.approach), ("ground roll", &d.ground)] {
        for f in &fit.factors {
            println!(
                "{what} {} = {:.4} +- {:.4} status {}: {}",
                f.kind.name(),
                f.value,
                f.sigma,
                f.status_code(),
                f.reason.map_or(String::new(), |r| r.describe())
            );
        }
    }
    println!(
        "default: ground correction {:.0} +- {:.0} N, combination posterior/prior sigma {:.3}",
        d.ground_correction_n, d.ground_correction_sigma_n, d.ground.combination_ratio
    );
    // The combination rule: with the rolling-resistance nuisance fitted
    // alongside, the free roll narrows drag less thrust less than it would
    // alone; the rule keeps the combination's factors free exactly when its
    // posterior sigma is at most 0.8 of its prior's.
    let ratio = d.ground.combination_ratio;
    assert!(ratio.is_finite() && ratio > 0.0 && ratio < 1.0, "{ratio}");
    // Narrowed: the drag is free, in the combination (2) or identified on
    // its own (1: the configuration coupling carries the approach's drag).
    let drag = d.ground.factor(FactorKind::DragScale).status_code();
    if ratio <= 0.8 {
        assert!(
            matches!(drag, 1 | 2),
            "combination ratio {ratio}, drag status {drag}"
        );
    } else {
        // Not narrowed: the default is the offline rule, factor by factor.
        assert_eq!(d.ground.set(), rep.ground.set());
    }
}

#[test]
fn the_online_step_allocates_nothing() {
    let l = landing();
    let mut c = OnlineCalibrator::new(l.ac.clone(), l.cfg.clone(), OnlineConfig::default()).unwrap();
    COUNT.with(|n| n.set(0));
    COUNTING.with(|a| a.set(true));
    for s in &l.samples {
        std::hint::black_box(c.step(s));
    }
    COUNTING.with(|a| a.set(false));
    assert_eq!(c.state(), OnlineState::Frozen, "the sequence reached the braking");
    assert_eq!(
        COUNT.with(Cell::get),
        0,
        "allocations in the online calibrator's step"
    );
}

// ---- through the FMU --------------------------------------------------------

fn set_inputs(m: &mut Model, s: &FdrSample) {
    let f = s.specific_force_body_mps2;
    let mut reals = vec![
        (vr::SPECIFIC_FORCE_X, f.x()),
        (vr::SPECIFIC_FORCE_X + 1, f.y()),
        (vr::SPECIFIC_FORCE_X + 2, f.z()),
        (vr::ROLL, s.attitude.roll_rad),
        (vr::PITCH, s.attitude.pitch_rad),
        (vr::HEADING, s.attitude.yaw_rad),
        (vr::ALPHA, s.alpha_rad),
        (vr::BETA, s.beta_rad),
        (vr::TRUE_AIRSPEED, s.true_airspeed_mps),
        (vr::GROUND_SPEED, s.ground_speed_mps),
        (vr::PRESSURE_ALTITUDE, s.pressure_altitude_m),
        (vr::OUTSIDE_AIR_TEMPERATURE, s.outside_air_temperature_k),
        (vr::MASS, s.mass_kg),
        (vr::FLAP, s.flap_rad),
        (vr::SPOILER, s.spoiler_fraction),
        (vr::ELEVATOR, s.elevator_rad),
        (vr::STABILISER, s.stabiliser_rad),
    ];
    for i in 0..estimator::MAX_ENGINES {
        reals.push((vr::THRUST_1 + i as u32, s.net_thrust_n[i]));
    }
    if let Some(w) = s.body_rates_radps {
        reals.extend([
            (vr::BODY_RATE_P, w.x()),
            (vr::BODY_RATE_P + 1, w.y()),
            (vr::BODY_RATE_P + 2, w.z()),
        ]);
    }
    if let Some(b) = s.brake_pressure_pa {
        reals.extend([(vr::BRAKE_PRESSURE_LEFT, b[0]), (vr::BRAKE_PRESSURE_RIGHT, b[1])]);
    }
    if let Some(w) = s.main_wheel_speed_mps {
        reals.extend([(vr::WHEEL_SPEED_LEFT, w[0]), (vr::WHEEL_SPEED_RIGHT, w[1])]);
    }
    if let Some(hgt) = s.height_above_runway_m {
        reals.push((vr::HEIGHT_ABOVE_RUNWAY, hgt));
    }
    let (r, v): (Vec<u32>, Vec<f64>) = reals.into_iter().unzip();
    assert_eq!(m.set_real("set", &r, &v), Status::Ok);
    let bools = [
        (vr::BODY_RATES_AVAILABLE, s.body_rates_radps.is_some()),
        (vr::BRAKE_PRESSURE_AVAILABLE, s.brake_pressure_pa.is_some()),
        (vr::WHEEL_SPEEDS_AVAILABLE, s.main_wheel_speed_mps.is_some()),
        (vr::ANTISKID_ACTIVE, s.antiskid_active == Some(true)),
        (vr::ANTISKID_ACTIVE_KNOWN, s.antiskid_active.is_some()),
        (vr::ON_GROUND, s.on_ground == Some(true)),
        (vr::ON_GROUND_KNOWN, s.on_ground.is_some()),
        (vr::HEIGHT_AVAILABLE, s.height_above_runway_m.is_some()),
    ];
    let (r, v): (Vec<u32>, Vec<bool>) = bools.into_iter().unzip();
    assert_eq!(m.set("set", &r, &v, |x: bool| x), Status::Ok);
}

/// Per frame: estimate time, calibration state, mu_braking, the
/// uncalibrated one, valid, and every factor output (value, sigma, status).
struct Row {
    t: f64,
    state: i32,
    mu_b: f64,
    mu_b_uncal: f64,
    valid: bool,
    factors: Vec<(f64, f64, i32)>,
}

fn run_fmu(l: &Landing, online: bool) -> Vec<Row> {
    run_fmu_on(l, &l.samples, online, None)
}

/// The FMU on `samples` (frames of the landing `l`), with the parameter
/// `runway_pressure_altitude` set (and its `_available` flag true) when
/// `runway_palt_m` is given.
fn run_fmu_on(l: &Landing, samples: &[FdrSample], online: bool, runway_palt_m: Option<f64>) -> Vec<Row> {
    let mut m = Model::new("online", None, Box::new(NullLogger), false);
    let dt = l.cfg.sample_interval_s;
    let t0 = samples[0].time_s;
    assert_eq!(m.setup_experiment("setup", t0), Status::Ok);
    assert_eq!(m.set_real("set", &[vr::FDR_INTERVAL], &[dt]), Status::Ok);
    assert_eq!(
        m.set_real("set", &[vr::RUNWAY_HEADING], &[l.cfg.runway.heading_rad]),
        Status::Ok
    );
    assert_eq!(
        m.set("set", &[vr::ONLINE_CALIBRATION], &[online], |x: bool| x),
        Status::Ok
    );
    if let Some(p) = runway_palt_m {
        assert_eq!(
            m.set_real("set", &[vr::RUNWAY_PRESSURE_ALTITUDE], &[p]),
            Status::Ok
        );
        assert_eq!(
            m.set(
                "set",
                &[vr::RUNWAY_PRESSURE_ALTITUDE_AVAILABLE],
                &[true],
                |x: bool| x
            ),
            Status::Ok
        );
    }
    assert_eq!(m.enter_initialization_mode("enter"), Status::Ok);
    assert_eq!(m.exit_initialization_mode("exit"), Status::Ok);
    // The approach's six, the ground roll's six, then its two coupled ones.
    let factor_vrs: Vec<u32> = (0..14)
        .map(|i| match i {
            0..6 => vr::APPROACH_FACTORS + 3 * i,
            6..12 => vr::GROUND_ROLL_FACTORS + 3 * (i - 6),
            _ => vr::GROUND_ROLL_COUPLED_FACTORS + 3 * (i - 12),
        })
        .collect();
    let mut rows = Vec::new();
    COUNT.with(|n| n.set(0));
    for (k, s) in samples.iter().enumerate() {
        set_inputs(&mut m, s);
        let t = t0 + k as f64 * dt;
        COUNTING.with(|a| a.set(true));
        let st = m.do_step("step", t, dt);
        COUNTING.with(|a| a.set(false));
        assert_eq!(st, Status::Ok);
        let mut r = [0.0; 3];
        m.get_real(
            "get",
            &[vr::ESTIMATE_TIME, vr::MU_BRAKING, vr::MU_BRAKING_UNCALIBRATED],
            &mut r,
        );
        let mut st = [0];
        m.get_integer("get", &[vr::CALIBRATION_STATE], &mut st);
        let mut valid = [false];
        m.get("get", &[vr::VALID], &mut valid, |x: bool| x);
        let factors = factor_vrs
            .iter()
            .map(|&v| {
                let mut x = [0.0; 2];
                m.get_real("get", &[v, v + 1], &mut x);
                let mut s = [0];
                m.get_integer("get", &[v + 2], &mut s);
                (x[0], x[1], s[0])
            })
            .collect();
        rows.push(Row {
            t: r[0],
            state: st[0],
            mu_b: r[1],
            mu_b_uncal: r[2],
            valid: valid[0],
            factors,
        });
    }
    assert_eq!(
        COUNT.with(Cell::get),
        0,
        "allocations in DoStep (online_calibration = {online})"
    );
    rows
}

/// Approach, free roll, braking through the FMU: the state goes 1 -> 2 -> 3,
/// freezing at the estimate of the brake-application frame; the factor
/// outputs do not change after it and are the calibrator's report; the
/// braking mu is the calibrator's own output, bit for bit (uncalibrated
/// before the freeze). With online_calibration off the outputs are the
/// uncalibrated estimate, bit for bit, and the state is 0. No DoStep
/// allocates, calibration on or off.
#[test]
fn fmu_freezes_at_brake_application_and_outputs_the_calibrator() {
    let l = landing();
    let (_, kb) = events(l);
    let t_brake = l.samples[kb].time_s;
    let rows = run_fmu(l, true);
    // The state sequence.
    let states: Vec<i32> = rows.iter().map(|r| r.state).collect();
    let first = |s: i32| states.iter().position(|x| *x == s).unwrap_or(usize::MAX);
    assert!(
        first(1) < first(2) && first(2) < first(3) && first(3) < rows.len(),
        "{states:?}"
    );
    assert!(states.windows(2).all(|w| w[1] >= w[0]), "state never goes back");
    let frozen_at = &rows[first(3)];
    assert!(
        (frozen_at.t - t_brake).abs() < 1e-9,
        "freezes at the brake application frame ({t_brake} s), not {} s",
        frozen_at.t
    );
    // Frozen factors do not move.
    let f3 = &rows[first(3)].factors;
    assert!(rows[first(3)..].iter().all(|r| &r.factors == f3));
    // ... and were being fitted before (the approach's lift and drag move).
    let approach: Vec<&Row> = rows.iter().filter(|r| r.state == 1).collect();
    assert!(approach[approach.len() / 2].factors[..6] != approach.last().unwrap().factors[..6]);
    // Before the freeze the outputs are the uncalibrated estimate.
    assert!(rows[..first(3)]
        .iter()
        .all(|r| r.mu_b.to_bits() == r.mu_b_uncal.to_bits()));
    // The calibrator itself on the same frames.
    let mut c = OnlineCalibrator::new(l.ac.clone(), l.cfg.clone(), OnlineConfig::default()).unwrap();
    let direct: Vec<Estimate> = l.samples.iter().map(|s| c.step(s)).collect();
    let set: FactorSet = c.report().ground.set();
    for (i, k) in vars::GROUND_ROLL_FACTORS.iter().enumerate() {
        assert_eq!(f3[6 + i].0, set.get(*k), "{} output", k.name());
    }
    // The lift and trim the approach hands the ground roll through the
    // coupling are applied, and reported.
    for (i, k) in vars::GROUND_ROLL_COUPLED_FACTORS.iter().enumerate() {
        assert_eq!(f3[12 + i].0, set.get(*k), "{} output", k.name());
    }
    assert!(f3[12].0 != 1.0, "the coupled ground lift moved: {:?}", f3[12]);
    let braking: Vec<(&Row, &Estimate)> = rows
        .iter()
        .zip(&direct)
        .filter(|(r, _)| r.state == 3 && r.valid)
        .collect();
    assert!(braking.len() > 20, "{} braking frames", braking.len());
    assert!(braking
        .iter()
        .all(|(r, e)| r.mu_b.to_bits() == e.mu_braking.to_bits()));
    // Off: state 0 and the uncalibrated estimate.
    let off = run_fmu(l, false);
    assert!(off.iter().all(|r| r.state == 0));
    assert!(off.iter().zip(&rows).all(
        |(a, b)| a.mu_b.to_bits() == b.mu_b_uncal.to_bits() && a.mu_b.to_bits() == a.mu_b_uncal.to_bits()
    ));
}

/// The calibrated estimate after the freeze equals the offline estimate
/// with the same ground-roll factors applied (`estimate_offline` with the
/// frozen factor set, the zero-phase whole-recording mode) within 1e-5 in
/// mean mu_braking: the calibrator forms it from the stepped runs (affine
/// in the factors except the per-gear split, a second-order term). On this
/// landing the default limits keep every ground factor at its prior (the
/// file is the truth's: the free roll narrows drag less thrust to 0.86 of
/// its prior, not 0.8), so the check runs with the limit at 0.9, where the
/// free roll's factors are applied.
#[test]
fn calibrated_estimate_equals_the_offline_estimate_with_the_frozen_factors() {
    let l = landing();
    let online = OnlineConfig {
        limits: estimator::calibrate::CalibrationLimits {
            max_posterior_prior_ratio: 0.9,
            ..Default::default()
        },
        ..OnlineConfig::default()
    };
    let (c, out) = run_online(l, online);
    assert_eq!(c.state(), OnlineState::Frozen);
    let set: FactorSet = c.report().ground.set();
    assert!(
        set != FactorSet::default(),
        "the ground roll calibrated something"
    );
    let calibrated = estimate_offline(
        set.apply_to_aircraft(&l.ac),
        l.cfg.clone(),
        &set.apply_to_samples(&l.samples),
    )
    .unwrap();
    let uncal = estimate_offline(l.ac.clone(), l.cfg.clone(), &l.samples).unwrap();
    let (_, kb) = events(l);
    let t_brake = l.samples[kb].time_s;
    let at = |t: f64, e: &[Estimate]| {
        e.iter()
            .find(|x| (x.time_s - t).abs() < 1e-9)
            .map(|x| x.mu_braking)
    };
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let frames: Vec<&Estimate> = out
        .iter()
        .filter(|e| {
            e.valid
                && e.time_s >= t_brake
                && l.samples
                    .iter()
                    .any(|s| (s.time_s - e.time_s).abs() < 1e-9 && braking(s, &l.cfg))
        })
        .collect();
    assert!(frames.len() > 20, "{} braking frames", frames.len());
    let on: Vec<f64> = frames.iter().map(|e| e.mu_braking).collect();
    let off: Vec<f64> = frames
        .iter()
        .map(|e| at(e.time_s, &calibrated).expect("same frame"))
        .collect();
    let un: Vec<f64> = frames
        .iter()
        .map(|e| at(e.time_s, &uncal).expect("same frame"))
        .collect();
    let (on, off, un) = (mean(&on), mean(&off), mean(&un));
    println!(
        "mean mu_braking over {} braking frames: online calibrated {on:.7}, offline with the frozen factors {off:.7}, uncalibrated {un:.7}",
        frames.len()
    );
    assert!((on - off).abs() < 1e-5, "{on} vs {off}");
    assert!(
        (on - un).abs() > 1e-4,
        "calibration changed nothing: the comparison would not test it"
    );
}

/// The FMU state round trip keeps the calibrator: a run restored mid-free-
/// roll continues bit for bit.
#[test]
fn fmu_state_round_trip_keeps_the_calibration() {
    let l = landing();
    let (td, _) = events(l);
    let dt = l.cfg.sample_interval_s;
    let t0 = l.samples[0].time_s;
    let mk = || {
        let mut m = Model::new("online", None, Box::new(NullLogger), false);
        m.setup_experiment("setup", t0);
        m.set_real("set", &[vr::FDR_INTERVAL], &[dt]);
        m.set_real("set", &[vr::RUNWAY_HEADING], &[l.cfg.runway.heading_rad]);
        m.set("set", &[vr::ONLINE_CALIBRATION], &[true], |x: bool| x);
        m.enter_initialization_mode("enter");
        assert_eq!(m.exit_initialization_mode("exit"), Status::Ok);
        m
    };
    let mut a = mk();
    let cut = td + 10;
    for (k, s) in l.samples[..cut].iter().enumerate() {
        set_inputs(&mut a, s);
        assert_eq!(a.do_step("step", t0 + k as f64 * dt, dt), Status::Ok);
    }
    let bytes = a.snapshot("get").unwrap().to_bytes().unwrap();
    let snap = runway_friction_fmu::model::Snapshot::from_bytes(&bytes).unwrap();
    assert!(snap.calibrator.is_some());
    let mut b = mk();
    assert_eq!(b.restore("set", &snap), Status::Ok);
    for (k, s) in l.samples.iter().enumerate().skip(cut) {
        for m in [&mut a, &mut b] {
            set_inputs(m, s);
            assert_eq!(m.do_step("step", t0 + k as f64 * dt, dt), Status::Ok);
        }
    }
    // Debug text: the report holds NaN (the RMS of an empty group).
    assert_eq!(
        format!("{:?}", a.calibrator().unwrap().report()),
        format!("{:?}", b.calibrator().unwrap().report())
    );
    assert_eq!(b.calibrator().unwrap().state(), OnlineState::Frozen);
}

// ---- without a radio height: runway_pressure_altitude -------------------------

/// The landing's frames as a recorder without a radio height gives them:
/// the simulator's `record_aero_height = false` drops only this field (the
/// recorder holds the height either way, sim/src/fdr.rs), so these are the
/// frames of `fdr.record_aero_height = false` on the same run.
fn without_radio_height(l: &Landing) -> Vec<FdrSample> {
    l.samples
        .iter()
        .map(|s| FdrSample {
            height_above_runway_m: None,
            ..*s
        })
        .collect()
}

/// The approach factor outputs (value, sigma, status) of the last row.
fn approach_outputs(rows: &[Row]) -> &[(f64, f64, i32)] {
    &rows.last().expect("rows").factors[..vars::APPROACH_FACTORS.len()]
}

fn approach_index(k: FactorKind) -> usize {
    vars::APPROACH_FACTORS
        .iter()
        .position(|x| *x == k)
        .expect("an approach factor")
}

/// Without a radio height the real-time calibrator has no approach rows:
/// every approach factor keeps its prior. With `runway_pressure_altitude`
/// set to the scenario's field elevation (what a user has from the
/// airport's elevation and the QNH; the recorder's pressure altitude
/// carries its Appendix M bias and noise against it, and the static source
/// sits above the runway), the approach's lift scale is identified and
/// within 5 % of 1 (the file's approach lift is about 0.98 of the
/// simulator's), and a 10 m error in the parameter moves it by less than
/// 0.01. The ground roll's frames are unchanged: the uncalibrated
/// estimate a filter window after touchdown is bit for bit the one without
/// the parameter. No DoStep allocates (checked in `run_fmu_on`).
#[test]
fn the_runway_pressure_altitude_gives_the_approach_rows_without_a_radio_height() {
    let l = landing();
    let samples = without_radio_height(l);
    assert!(samples.iter().any(|s| s.on_ground == Some(false)), "an approach");
    let none = run_fmu_on(l, &samples, true, None);
    for (k, (v, _, status)) in vars::APPROACH_FACTORS.iter().zip(approach_outputs(&none)) {
        assert_eq!(*status, 0, "{} without a height: status", k.name());
        assert_eq!(*v, k.identity(), "{} without a height: value", k.name());
    }
    let with = run_fmu_on(l, &samples, true, Some(l.runway_elevation_m));
    let out = approach_outputs(&with);
    for (k, (v, sg, st)) in vars::APPROACH_FACTORS.iter().zip(out) {
        println!("approach {} = {v:.4} +- {sg:.4} status {st}", k.name());
    }
    let (lift, lift_sigma, lift_status) = out[approach_index(FactorKind::LiftScale)];
    assert_eq!(lift_status, 1, "approach lift scale identified");
    assert!(
        (0.95..=1.05).contains(&lift) && lift_sigma > 0.0,
        "approach lift scale {lift} +- {lift_sigma}"
    );
    // A runway pressure altitude 10 m off (a wrong QNH by about 1.2 hPa)
    // moves the ground effect only in the last span above the runway: the
    // approach's lift scale moves by less than 0.01 (measured: -10 m
    // +0.0017, +10 m -0.0060 on this landing).
    for dz in [-10.0, 10.0] {
        let off = run_fmu_on(l, &samples, true, Some(l.runway_elevation_m + dz));
        let (v, _, st) = approach_outputs(&off)[approach_index(FactorKind::LiftScale)];
        assert!(
            st == 1 && (v - lift).abs() < 0.01,
            "runway pressure altitude {dz:+} m off: lift {v} (status {st}) against {lift}"
        );
    }
    // The on-ground frames keep the gear's height: a window after the
    // touchdown the uncalibrated estimates are those without the parameter.
    let td = samples.iter().position(|s| s.on_ground == Some(true)).unwrap();
    let window_s = (l.cfg.window_samples().unwrap() as f64) * l.cfg.sample_interval_s;
    let t_settled = samples[td].time_s + window_s;
    let mut compared = 0;
    for (a, b) in none.iter().zip(&with) {
        if a.t >= t_settled {
            assert_eq!(
                a.mu_b_uncal.to_bits(),
                b.mu_b_uncal.to_bits(),
                "frame at {} s",
                a.t
            );
            compared += usize::from(a.valid);
        }
    }
    assert!(compared > 20, "{compared} valid ground frames compared");
}

/// Through the FMU with `runway_pressure_altitude` the offline reference
/// (`height::airborne_heights`: the median recorded pressure altitude of
/// the on-ground frames after touchdown), the approach's factors are bit
/// for bit those of the calibrator stepped on the offline code's own
/// heights: the FMU derives every airborne frame's height with the same
/// formula ([`height::height_from_pressure_altitude`]), leaves the
/// on-ground frames alone, and the calibrator sees what it would see
/// offline (the online fit equals the offline `calibrate` on the same
/// frames, `online_fit_equals_offline_calibrate_on_the_same_frames`).
#[test]
fn the_fmu_heights_from_the_runway_pressure_altitude_are_the_offline_ones() {
    let l = landing();
    let samples = without_radio_height(l);
    let (filled, fill) = height::airborne_heights(&samples, l.ac.aero_height_on_ground_m())
        .expect("airborne frames without a height");
    assert!(fill.derived_frames > 100, "{fill:?}");
    let p0 = fill.references_m[0];
    assert!(
        fill.references_m.iter().all(|p| *p == p0),
        "one runway: {:?}",
        fill.references_m
    );
    let rows = run_fmu_on(l, &samples, true, Some(p0));
    let (c, _) = {
        let mut c = OnlineCalibrator::new(l.ac.clone(), l.cfg.clone(), OnlineConfig::default()).unwrap();
        let out: Vec<Estimate> = filled.iter().map(|s| c.step(s)).collect();
        (c, out)
    };
    let rep = c.report();
    assert!(rep.approach.frames > 0, "the approach has rows");
    let out = approach_outputs(&rows);
    for (i, k) in vars::APPROACH_FACTORS.iter().enumerate() {
        let f = rep.approach.factor(*k);
        assert_eq!(
            (out[i].0.to_bits(), out[i].1.to_bits(), out[i].2),
            (f.value.to_bits(), f.sigma.to_bits(), f.status_code()),
            "approach {}: FMU {:?}, calibrator {f:?}",
            k.name(),
            out[i]
        );
    }
    assert_eq!(out[approach_index(FactorKind::LiftScale)].2, 1, "lift identified");
}

/// A logger that keeps the messages.
struct Capture(Arc<Mutex<Vec<String>>>);
impl Logger for Capture {
    fn log(&self, _: Status, _: &str, message: &str) {
        self.0.lock().unwrap().push(message.to_string());
    }
}

/// A runway pressure altitude outside -1000..6000 m (no runway is there at
/// any QNH), NaN or infinite is refused with an error naming the variable,
/// and changes nothing; one inside is taken.
#[test]
fn an_implausible_runway_pressure_altitude_is_refused_naming_it() {
    let var = vars::by_vr(vr::RUNWAY_PRESSURE_ALTITUDE).unwrap();
    assert_eq!(var.name, "runway_pressure_altitude");
    assert_eq!(var.range, Some((-1000.0, 6000.0)));
    for bad in [6000.5, -1000.5, 1.0e9, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let log = Arc::new(Mutex::new(Vec::new()));
        let mut m = Model::new("palt", None, Box::new(Capture(log.clone())), false);
        assert_eq!(
            m.set_real("fmi2SetReal", &[vr::RUNWAY_PRESSURE_ALTITUDE], &[bad]),
            Status::Error,
            "runway_pressure_altitude = {bad}"
        );
        let msgs = log.lock().unwrap().join("\n");
        assert!(
            msgs.contains("runway_pressure_altitude") && msgs.contains("range"),
            "{bad}: {msgs}"
        );
    }
    let mut m = Model::new("palt", None, Box::new(NullLogger), false);
    assert_eq!(
        m.set_real(
            "set",
            &[vr::RUNWAY_PRESSURE_ALTITUDE, vr::FDR_INTERVAL],
            &[1e9, 0.25]
        ),
        Status::Error
    );
    // The refused Set changed nothing (the start values stand; Get is
    // allowed in the Error state the refusal left).
    let mut got = [f64::NAN; 2];
    assert_eq!(
        m.get_real("get", &[vr::RUNWAY_PRESSURE_ALTITUDE, vr::FDR_INTERVAL], &mut got),
        Status::Ok
    );
    assert_eq!(got, [0.0, 0.125]);
    let mut m = Model::new("palt", None, Box::new(NullLogger), false);
    assert_eq!(
        m.set_real("set", &[vr::RUNWAY_PRESSURE_ALTITUDE], &[1609.0]),
        Status::Ok
    );
    assert_eq!(m.enter_initialization_mode("enter"), Status::Ok);
    let mut got = [0.0];
    assert_eq!(
        m.get_real("get", &[vr::RUNWAY_PRESSURE_ALTITUDE], &mut got),
        Status::Ok
    );
    assert_eq!(got[0], 1609.0);
}

/// The per-frame rule, on the FMU's own frame (`Model::sample`): a measured
/// height wins; else an airborne frame (air/ground discrete recorded and
/// saying air) with `runway_pressure_altitude_available` gets the on-ground
/// height plus the pressure altitude above the runway's (never less than
/// the on-ground height); on the ground, without the discrete, or without
/// the parameter there is none (the estimator's on-ground height).
#[test]
fn the_frame_height_rule() {
    let ac = Aircraft::default_bizjet();
    let h0 = ac.aero_height_on_ground_m();
    let runway_m = 1609.0;
    let mk = |available: bool| {
        let mut m = Model::new("rule", None, Box::new(NullLogger), false);
        assert_eq!(
            m.set_real("set", &[vr::RUNWAY_PRESSURE_ALTITUDE], &[runway_m]),
            Status::Ok
        );
        let flag = [available];
        assert_eq!(
            m.set(
                "set",
                &[vr::RUNWAY_PRESSURE_ALTITUDE_AVAILABLE],
                &flag,
                |x: bool| x
            ),
            Status::Ok
        );
        assert_eq!(m.enter_initialization_mode("enter"), Status::Ok);
        assert_eq!(m.exit_initialization_mode("exit"), Status::Ok);
        m
    };
    let height = |m: &mut Model, palt: f64, known: bool, on_ground: bool, measured: Option<f64>| {
        let r = [vr::PRESSURE_ALTITUDE, vr::HEIGHT_ABOVE_RUNWAY];
        assert_eq!(
            m.set_real("set", &r, &[palt, measured.unwrap_or(0.0)]),
            Status::Ok
        );
        let b = [vr::ON_GROUND_KNOWN, vr::ON_GROUND, vr::HEIGHT_AVAILABLE];
        let v = [known, on_ground, measured.is_some()];
        assert_eq!(m.set("set", &b, &v, |x: bool| x), Status::Ok);
        m.sample(0.0).height_above_runway_m
    };
    let mut m = mk(true);
    let h = height(&mut m, runway_m + 30.0, true, false, None).expect("a derived height");
    assert!((h - (h0 + 30.0)).abs() < 1e-9, "{h} vs {}", h0 + 30.0);
    assert_eq!(height(&mut m, runway_m - 2.0, true, false, None), Some(h0));
    assert_eq!(
        height(&mut m, runway_m + 30.0, true, false, Some(12.5)),
        Some(12.5)
    );
    assert_eq!(height(&mut m, runway_m + 1.0, true, true, None), None);
    assert_eq!(height(&mut m, runway_m + 30.0, false, false, None), None);
    // An implausible pressure altitude: the frame is invalid for it anyway.
    assert!(height(&mut m, 1.0e6, true, false, None).is_some_and(f64::is_nan));
    let mut off = mk(false);
    assert_eq!(height(&mut off, runway_m + 30.0, true, false, None), None);
}
