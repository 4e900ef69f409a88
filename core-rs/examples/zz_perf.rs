use glam::DVec3;
use optflowcam_core::{CameraPath, Method, UserKey, PAPER_RHO};
fn tour(n: usize) -> Vec<UserKey> {
    let mut seed: u32 = 12345;
    let mut rnd = move || { seed = seed.wrapping_mul(1664525).wrapping_add(1013904223); seed as f64 / 4294967296.0 };
    (0..n).map(|i| {
        let poi = DVec3::new(rnd() * 20.0 - 10.0, rnd() * 4.0, rnd() * 20.0 - 10.0);
        let dist = 0.5 * 30f64.powf(rnd());
        let (az, el) = (rnd() * std::f64::consts::TAU, 0.1 + rnd() * 0.9);
        let dir = DVec3::new(az.cos() * el.cos(), el.sin(), az.sin() * el.cos());
        let _ = rnd();
        UserKey { time: i as f64 * 2.0, poi, offset: dir * dist, up: DVec3::Y, vfov: 45f64.to_radians() }
    }).collect()
}
fn main() {
    let n: usize = std::env::var("KEYS").ok().and_then(|r| r.parse().ok()).unwrap_or(20);
    let count: usize = std::env::var("COUNT").ok().and_then(|r| r.parse().ok()).unwrap_or(2000);
    let reps: usize = std::env::var("REPS").ok().and_then(|r| r.parse().ok()).unwrap_or(300);
    let keys = tour(n);
    let times: Vec<f64> = (0..count).map(|i| keys[n - 1].time * i as f64 / (count - 1) as f64).collect();
    let mut out = Vec::with_capacity(count * 13);
    let start = std::time::Instant::now();
    for _ in 0..reps {
        out.clear();
        let path = CameraPath::new(&keys, Method::OptFlowCam, PAPER_RHO, 16.0 / 9.0);
        path.sample_into(&times, &mut out).unwrap();
    }
    println!("{:.3} ms", start.elapsed().as_secs_f64() * 1e3 / reps as f64);
}
