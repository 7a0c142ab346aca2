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
    calibrate, Calibration, FactorKind, FactorResult, FactorSet, FactorStatus, OnlineCalibrator,
    OnlineConfig, OnlineState,
};
use estimator::{estimate_offline, Aircraft, Estimate, EstimatorConfig, FdrSample};
use runway_friction_fmu::model::{Model, NullLogger, Status};
use runway_friction_fmu::variables::{self as vars, vr};
use runway_friction_sim::tyre::Surface;
use runway_friction_sim::{estimator_config, run_landing, FdrConfig, RunOptions, Scenario};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::OnceLock;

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
        Landing { ac, cfg, samples }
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
    let mut m = Model::new("online", None, Box::new(NullLogger), false);
    let dt = l.cfg.sample_interval_s;
    let t0 = l.samples[0].time_s;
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
    assert_eq!(m.enter_initialization_mode("enter"), Status::Ok);
    assert_eq!(m.exit_initialization_mode("exit"), Status::Ok);
    let factor_vrs: Vec<u32> = (0..12)
        .map(|i| if i < 6 { vr::APPROACH_FACTORS } else { vr::GROUND_ROLL_FACTORS - 18 } + 3 * i)
        .collect();
    let mut rows = Vec::new();
    COUNT.with(|n| n.set(0));
    for (k, s) in l.samples.iter().enumerate() {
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
