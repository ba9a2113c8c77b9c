//! Criterion benchmark of one guidance update per branch, through the safe Rust API.
//! `cargo bench --bench update`. The C-ABI comparison against Basilisk is
//! `benches/run_c_bench.sh`.

use criterion::{criterion_group, criterion_main, BatchSize, Criterion};
use std::hint::black_box;
use sunsafepoint::{Parameters, SunSafePoint, Vector3};

/// 64 sun headings (one benchmark iteration updates through all of them) at angles in [lo, hi] from b3 (the commanded axis), |s| in [0.5, 2] or
/// as given, with body rates; deterministic.
fn inputs(lo: f64, hi: f64, norm: (f64, f64)) -> Vec<(Vector3<f64>, Vector3<f64>)> {
    let mut state = 0x2545_F491_4F6C_DD1Du64;
    let mut uniform = move |a: f64, b: f64| {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        a + (b - a) * (state >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..64)
        .map(|_| {
            let (phi, psi, n) = (uniform(lo, hi), uniform(0.0, std::f64::consts::TAU), uniform(norm.0, norm.1));
            let sun = n * Vector3::new(phi.sin() * psi.cos(), phi.sin() * psi.sin(), phi.cos());
            let rate = Vector3::new(uniform(-0.5, 0.5), uniform(-0.5, 0.5), uniform(-0.5, 0.5));
            (sun, rate)
        })
        .collect()
}

fn update_per_branch(c: &mut Criterion) {
    let small_angle = 0.01f64.to_radians(); // the memo's test value
    let pi = std::f64::consts::PI;
    let branches = [
        ("normal", inputs(0.05, pi - 0.05, (0.5, 2.0)), 0.0),
        ("aligned", inputs(0.0, 0.5 * small_angle, (0.5, 2.0)), 0.0),
        ("opposed", inputs(pi - 0.5 * small_angle, pi, (0.5, 2.0)), 0.0),
        ("no_sun", inputs(0.05, pi - 0.05, (0.001, 0.09)), 0.0),
        ("spin", inputs(0.05, pi - 0.05, (0.5, 2.0)), 0.1),
    ];
    let mut group = c.benchmark_group("update");
    group.throughput(criterion::Throughput::Elements(64));
    for (name, cases, spin) in branches {
        let mut parameters = Parameters::new(Vector3::z());
        parameters.minUnitMag = 0.1;
        parameters.smallAngle = small_angle;
        parameters.omega_RN_B = Vector3::new(0.0, 0.0, 0.1);
        parameters.sunAxisSpinRate = spin;
        let module = SunSafePoint::new(parameters).expect("valid parameters");
        group.bench_function(name, |b| {
            b.iter_batched_ref(
                || module,
                |module| {
                    for (sun, rate) in &cases {
                        black_box(module.update(black_box(sun), black_box(rate)).expect("finite inputs"));
                    }
                },
                BatchSize::SmallInput,
            )
        });
    }
    group.finish();
}

criterion_group!(benches, update_per_branch);
criterion_main!(benches);
