//! Measures how many grid steps per segment the gap search needs
//! (`src/gap_search.rs`): on random paths, the gaps found with a few step
//! counts against a 768-step scan.
//!
//! `cargo run --release -p optflowcam-core --example gap_scan_steps -- [paths]`

use glam::{DQuat, DVec3};
use optflowcam_core::{parametrized_knots, segment_gap_times, Camera, CatmullRom, PAPER_RHO};

const REFERENCE_STEPS: usize = 768;
/// Grid sizes tried: `max(min, ceil(turn / step_turn))` for (min, step_turn); (12, 0.25)
/// is the search's rule (`MIN_SCAN_STEPS`, `SCAN_STEP_TURN`); infinite step_turn is a fixed grid.
const CANDIDATES: [(usize, f64); 7] = [(8, 0.5), (8, 0.25), (12, 0.25), (8, 0.125), (16, 0.125), (32, f64::INFINITY), (96, f64::INFINITY)];

fn main() {
    let paths: usize = std::env::args().nth(1).and_then(|a| a.parse().ok()).unwrap_or(4000);
    let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut rnd = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let (mut reference_total, mut missed, mut extra) = (0usize, [0usize; CANDIDATES.len()], [0usize; CANDIDATES.len()]);
    for p in 0..paths {
        let scale = 10f64.powf(rnd() * 6.0 - 3.0);
        let n = 3 + (rnd() * 6.0) as usize;
        let keys: Vec<Camera> = (0..n)
            .map(|_| {
                let m = DVec3::new(rnd() * 20.0 - 10.0, rnd() * 4.0, rnd() * 20.0 - 10.0) * scale;
                let s = 10f64.powf(rnd() * 2.0 - 1.0) * scale;
                let q = DQuat::from_xyzw(rnd() - 0.5, rnd() - 0.5, rnd() - 0.5, rnd() - 0.5).normalize();
                Camera { m, s, q }
            })
            .collect();
        // Uniform, centripetal and chordal knots, and random intervals up to 128× uneven (the guaranteed range).
        let knots = if p % 4 == 3 {
            (0..n).scan(0.0, |t, i| { if i > 0 { *t += 128f64.powf(rnd()); } Some(*t) }).collect()
        } else {
            let Ok(k) = parametrized_knots(&keys, [0.0, 0.5, 1.0][p % 4], 0.0, 10.0, PAPER_RHO) else { continue };
            k
        };
        let spline = CatmullRom::new(&keys, &knots, PAPER_RHO);
        for seg in 0..spline.segment_count() {
            let turn = spline.level1_turn(seg);
            let reference = segment_gap_times(&spline, seg, REFERENCE_STEPS.max((32.0 * turn).ceil() as usize));
            reference_total += reference.len();
            let span = knots[seg + 1] - knots[seg];
            for (c, &(min, step_turn)) in CANDIDATES.iter().enumerate() {
                let got = segment_gap_times(&spline, seg, min.max((turn / step_turn).ceil() as usize));
                let close = |a: &(f64, _), b: &(f64, _)| (a.0 - b.0).abs() <= 1e-9 * span;
                missed[c] += reference.iter().filter(|r| !got.iter().any(|g| close(g, r))).count();
                extra[c] += got.iter().filter(|g| !reference.iter().any(|r| close(g, r))).count();
            }
        }
    }
    println!("{paths} paths, {reference_total} gaps with max({REFERENCE_STEPS}, 32 per radian of turn) steps");
    for (c, (min, step_turn)) in CANDIDATES.iter().enumerate() {
        println!(
            "  at least {min:>2} steps, one per {step_turn} rad: missed {} ({:.3} %), extra {}",
            missed[c],
            100.0 * missed[c] as f64 / reference_total.max(1) as f64,
            extra[c]
        );
    }
}
