//! Per-frame cost of driving the packaged FMU: `set_reals` (every Real
//! input) + `do_step` + `get_reals` (every Real output), FMI 2 and FMI 3.
//!
//! Needs `cargo xtask fmu` first (target/fmu/ or RUNWAY_FRICTION_FMU_DIR).

#[path = "../tests/common/mod.rs"]
mod common;

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use runway_friction_fmi_master::{Causality, FmiVersion, VarHandle, VarType};

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("cosim_frame");
    for version in [FmiVersion::Fmi2, FmiVersion::Fmi3] {
        let mut fmu = common::load(version);
        fmu.setup_and_initialize(0.0).unwrap();
        let h = fmu.get_real("fdr_interval").unwrap();
        for &(name, value) in common::GROUND_ROLL_BOOLS {
            fmu.set_bool(name, value).unwrap();
        }
        let handles = |c: Causality| -> Vec<VarHandle> {
            fmu.variables()
                .iter()
                .filter(|v| v.causality == c && v.var_type == VarType::Real)
                .map(|v| fmu.resolve(&v.name).unwrap())
                .collect()
        };
        let inputs = handles(Causality::Input);
        let outputs = handles(Causality::Output);
        // Start values of the ground roll for the inputs it names, 0 otherwise.
        let roll = common::ground_roll_reals(0.0);
        // Inputs the ground roll does not name keep their start values
        // (outside air temperature, pressure altitude, ...): a zero there
        // would make every frame unusable and time only the FMI calls.
        let names: Vec<String> = inputs
            .iter()
            .map(|hd| {
                fmu.variables()
                    .iter()
                    .find(|v| v.value_reference == hd.value_reference())
                    .unwrap()
                    .name
                    .clone()
            })
            .collect();
        let mut values: Vec<f64> = names
            .iter()
            .map(|name| match roll.iter().find(|(n, _)| n == name) {
                Some((_, v)) => *v,
                None => fmu.get_real(name).unwrap(),
            })
            .collect();
        let speed = inputs
            .iter()
            .position(|&hd| Some(hd) == fmu.resolve("ground_speed").ok())
            .unwrap();
        let mut out = vec![0.0; outputs.len()];
        let mut t = 0.0;
        let mut k: u64 = 0;
        eprintln!(
            "{version}: {} Real inputs, {} Real outputs",
            inputs.len(),
            outputs.len()
        );
        group.bench_function(format!("{version:?}"), |b| {
            b.iter(|| {
                // Keep speed positive however long criterion runs.
                values[speed] = 20.0 + (k % 64) as f64 * 0.1;
                fmu.set_reals(&inputs, &values).unwrap();
                fmu.do_step(t, h).unwrap();
                fmu.get_reals(&outputs, &mut out).unwrap();
                k += 1;
                t = k as f64 * h;
                black_box(&out);
            })
        });
        assert!(out.iter().all(|x| x.is_finite()));
        assert!(
            fmu.get_bool("valid").unwrap(),
            "the benchmarked frames must be valid estimates"
        );
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
