//! Real-time behaviour: filter delay alignment, bad-input recovery, the
//! offline zero-phase mode, and an allocation-free step.
use runway_friction_estimator::{
    estimate_offline, status, Aircraft, Estimate, Estimator, EstimatorConfig, EulerAngles, FdrSample, Vec3,
    G0_MPS2,
};
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

/// Counts allocations made by the current thread's tests while armed.
struct Counting;
static ALLOCS: AtomicUsize = AtomicUsize::new(0);
thread_local!(static ARMED: std::cell::Cell<bool> = const { std::cell::Cell::new(false) });
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        if ARMED.with(|a| a.get()) {
            ALLOCS.fetch_add(1, Ordering::SeqCst);
        }
        unsafe { System.alloc(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        unsafe { System.dealloc(p, l) }
    }
}
#[global_allocator]
static A: Counting = Counting;

const DT: f64 = 0.125;

/// Ground roll decelerating at 3 m/s^2 with a pitch ramp of 0.02 rad/s and a
/// specific-force ramp.
fn sample(k: usize) -> FdrSample {
    let t = k as f64 * DT;
    FdrSample {
        time_s: t,
        specific_force_body_mps2: Vec3::new(-1.0 - 0.1 * t, 0.0, -G0_MPS2),
        attitude: EulerAngles::new(0.0, 0.01 + 0.02 * t, 0.0),
        ground_speed_mps: 40.0,
        outside_air_temperature_k: 288.15,
        mass_kg: 6400.0,
        on_ground: Some(true),
        ..FdrSample::default()
    }
}

#[test]
fn ramp_through_the_rate_path_is_delayed_by_the_documented_amount() {
    // Window 9 at 8 Hz: delay (9 - 1) / 2 = 4 samples = 0.5 s.
    let mut est = Estimator::new(Aircraft::default_bizjet(), EstimatorConfig::default()).unwrap();
    assert_eq!(est.delay_s(), 0.5);
    for k in 0..40 {
        let e = est.step(&sample(k));
        if k < 8 {
            assert_ne!(e.status & status::WARMING_UP, 0);
            continue;
        }
        let t_newest = k as f64 * DT;
        assert!((e.time_s - (t_newest - 0.5)).abs() < 1e-12);
        // Pitch rate q = theta_dot exactly; the specific force seen is the
        // one of 0.5 s ago, so the friction is m (1 + 0.1 (t - 0.5)).
        assert!(
            (e.body_rates_radps.y() - 0.02).abs() < 1e-12,
            "{}",
            e.body_rates_radps.y()
        );
        let fx_then = -1.0 - 0.1 * (t_newest - 0.5);
        assert!((e.tyre_force_body_n.x() - 6400.0 * fx_then).abs() < 1e-8);
    }
}

#[test]
fn nan_input_is_flagged_and_the_estimator_recovers_next_sample() {
    let cfg = EstimatorConfig::default();
    let mut est = Estimator::new(Aircraft::default_bizjet(), cfg).unwrap();
    let bad_k = 15;
    let mut out: Vec<Estimate> = Vec::new();
    for k in 0..40 {
        let mut s = sample(k);
        if k == bad_k {
            s.specific_force_body_mps2 = Vec3::new(f64::NAN, 0.0, f64::INFINITY);
            s.mass_kg = -1.0;
        }
        out.push(est.step(&s));
    }
    for (k, e) in out.iter().enumerate() {
        let fields = [
            e.mu_longitudinal,
            e.mu_lateral,
            e.mu_braking,
            e.total_normal_load_n,
            e.longitudinal_friction_n,
        ];
        assert!(fields.iter().all(|v| v.is_finite()), "non-finite output at {k}");
        if k < 8 {
            continue;
        }
        // The estimate about input bad_k comes out 4 frames later and says
        // its input was bad; the 8 estimates whose window still holds the
        // replacement say so too; after that the estimator is back.
        if k == bad_k + 4 {
            assert!(!e.valid);
            assert_ne!(e.status & status::INPUT_INVALID, 0);
            assert_eq!(e.time_s, bad_k as f64 * DT);
        } else if (bad_k..bad_k + 9).contains(&k) {
            assert!(!e.valid, "k={k}");
            assert_eq!(e.status, status::HELD_IN_WINDOW, "k={k}");
        } else {
            assert!(e.valid, "k={k} status={:#x}", e.status);
        }
    }
}

#[test]
fn a_missing_frame_restarts_the_window_instead_of_differentiating_across_it() {
    let mut est = Estimator::new(Aircraft::default_bizjet(), EstimatorConfig::default()).unwrap();
    let mut statuses = Vec::new();
    for k in (0..40).filter(|k| *k != 20) {
        statuses.push((k, est.step(&sample(k))));
    }
    for (k, e) in statuses {
        match k {
            21 => assert_ne!(e.status & status::TIME_DISCONTINUITY, 0),
            22..=28 => assert_ne!(e.status & status::WARMING_UP, 0, "k={k}"),
            29.. => {
                assert!(e.valid, "k={k}");
                assert!((e.body_rates_radps.y() - 0.02).abs() < 1e-12);
            }
            8..=19 => assert!(e.valid),
            _ => {}
        }
    }
}

#[test]
fn offline_mode_keeps_one_estimate_per_input_even_after_a_bad_start() {
    let mut samples: Vec<FdrSample> = (0..40).map(sample).collect();
    samples[0].mass_kg = f64::NAN;
    samples[1].specific_force_body_mps2 = Vec3::new(f64::NAN, 0.0, 0.0);
    let off = estimate_offline(Aircraft::default_bizjet(), EstimatorConfig::default(), &samples).unwrap();
    assert_eq!(off.len(), samples.len());
    for (j, e) in off.iter().enumerate() {
        assert_eq!(e.time_s, samples[j].time_s, "j={j}");
        match j {
            0 | 1 => assert_ne!(e.status & status::INPUT_INVALID, 0),
            2..=5 => assert_ne!(e.status & status::HELD_IN_WINDOW, 0, "j={j}"),
            _ => assert!(e.valid, "j={j} status={:#x}", e.status),
        }
    }
}

#[test]
fn out_of_range_inputs_are_rejected() {
    let est = Estimator::new(Aircraft::default_bizjet(), EstimatorConfig::default()).unwrap();
    let ok = sample(0);
    assert!(est.sample_is_usable(&ok));
    for bad in [
        FdrSample {
            ground_speed_mps: -1.0,
            ..ok
        },
        FdrSample {
            spoiler_fraction: 1.5,
            ..ok
        },
        FdrSample {
            outside_air_temperature_k: 0.0,
            ..ok
        },
        FdrSample {
            attitude: EulerAngles::new(0.0, 2.0, 0.0),
            ..ok
        },
        FdrSample {
            net_thrust_n: [1e9, 0.0, 0.0, 0.0],
            ..ok
        },
        FdrSample {
            time_s: f64::NAN,
            ..ok
        },
    ] {
        assert!(!est.sample_is_usable(&bad), "{bad:?}");
    }
}

#[test]
fn heading_wrap_does_not_create_a_yaw_rate() {
    let mut est = Estimator::new(Aircraft::default_bizjet(), EstimatorConfig::default()).unwrap();
    let mut last = Estimate::default();
    for k in 0..30 {
        let mut s = sample(k);
        s.attitude = EulerAngles::new(0.0, 0.01, (6.2 + 0.01 * k as f64) % std::f64::consts::TAU);
        last = est.step(&s);
        if k > 8 {
            // r = psi_dot cos(phi) cos(theta) = 0.08 cos(0.01).
            assert!(
                (last.body_rates_radps.z() - 0.08 * 0.01f64.cos()).abs() < 1e-9,
                "r = {}",
                last.body_rates_radps.z()
            );
        }
    }
    assert!(last.valid);
}

#[test]
fn offline_mode_is_the_causal_one_without_the_delay() {
    let samples: Vec<FdrSample> = (0..60).map(sample).collect();
    let cfg = EstimatorConfig::default();
    let off = estimate_offline(Aircraft::default_bizjet(), cfg.clone(), &samples).unwrap();
    assert_eq!(off.len(), samples.len());
    let mut est = Estimator::new(Aircraft::default_bizjet(), cfg).unwrap();
    let causal: Vec<Estimate> = samples.iter().map(|s| est.step(s)).collect();
    for (j, e) in off.iter().enumerate() {
        assert_eq!(e.time_s, samples[j].time_s);
        if (4..56).contains(&j) {
            // Interior: identical to the causal estimate 4 frames later.
            assert_eq!(*e, causal[j + 4]);
        }
    }
}

#[test]
fn reset_returns_to_the_fresh_state() {
    let fresh = Estimator::new(Aircraft::default_bizjet(), EstimatorConfig::default()).unwrap();
    let mut est = fresh.clone();
    for k in 0..20 {
        est.step(&sample(k));
    }
    est.reset();
    assert_eq!(est, fresh);
}

#[test]
fn the_step_allocates_nothing() {
    let mut est = Estimator::new(Aircraft::default_bizjet(), EstimatorConfig::default()).unwrap();
    let samples: Vec<FdrSample> = (0..50).map(sample).collect();
    let mut bad = samples[20];
    bad.alpha_rad = f64::NAN;
    ALLOCS.store(0, Ordering::SeqCst);
    ARMED.with(|a| a.set(true));
    for s in &samples[..20] {
        std::hint::black_box(est.step(s));
    }
    std::hint::black_box(est.step(&bad));
    for s in &samples[21..] {
        std::hint::black_box(est.step(s));
    }
    ARMED.with(|a| a.set(false));
    assert_eq!(ALLOCS.load(Ordering::SeqCst), 0);
}
