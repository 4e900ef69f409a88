//! Native benchmarks of the path sampling (criterion). `npm run bench` runs
//! these and reads the medians; see scripts/bench.mjs.

use criterion::{criterion_group, criterion_main, Criterion};
use glam::DVec3;
use optflowcam_core::{CameraPath, Method, UserKey, PAPER_RHO};
use std::hint::black_box;
use std::time::Duration;

/// Deterministic keyframes: a tour with zooms and turns, one FOV (same generator as scripts/bench-keys.mjs).
fn tour(n: usize) -> Vec<UserKey> {
    let mut seed: u32 = 12345;
    let mut rnd = move || {
        seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
        f64::from(seed) / 4_294_967_296.0
    };
    (0..n)
        .map(|i| {
            let poi = DVec3::new(rnd() * 20.0 - 10.0, rnd() * 4.0, rnd() * 20.0 - 10.0);
            let dist = 0.5 * 30f64.powf(rnd());
            let (az, el) = (rnd() * std::f64::consts::TAU, 0.1 + rnd() * 0.9);
            let dir = DVec3::new(az.cos() * el.cos(), el.sin(), az.sin() * el.cos());
            let _fov_draw = rnd(); // the benchmark paths keep one FOV (45°), the common case
            UserKey { time: i as f64 * 2.0, poi, offset: dir * dist, up: DVec3::Y, vfov: 45f64.to_radians() }
        })
        .collect()
}

fn uniform_times(keys: &[UserKey], count: usize) -> Vec<f64> {
    let (a, b) = (keys[0].time, keys[keys.len() - 1].time);
    (0..count).map(|i| a + (b - a) * i as f64 / (count - 1) as f64).collect()
}

fn bench(c: &mut Criterion) {
    for (name, n, count) in [("native_spline_6key_200", 6, 200), ("native_spline_20key_2000", 20, 2000)] {
        let keys = tour(n);
        let times = uniform_times(&keys, count);
        let mut out = Vec::with_capacity(count * 13);
        c.bench_function(name, |b| {
            b.iter(|| {
                out.clear();
                let path = CameraPath::new(black_box(&keys), Method::OptFlowCam, PAPER_RHO, 16.0 / 9.0);
                path.sample_into(black_box(&times), &mut out).expect("a finite path");
                black_box(out.len())
            });
        });
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().warm_up_time(Duration::from_millis(800)).measurement_time(Duration::from_secs(2)).sample_size(30);
    targets = bench
}
criterion_main!(benches);
