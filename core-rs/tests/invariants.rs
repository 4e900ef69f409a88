//! Cross-module invariants of the geodesic and the spline, as property tests
//! over random cameras at scales from 1e-15 to 1e15.

mod common;

use glam::DVec3;
use optflowcam_core::{
    angle_between, distance, find_gaps, CameraPath, Camera, CatmullRom, Geodesic, Method, UserKey, PAPER_RHO,
};
use common::camera_at;
use proptest::prelude::*;

fn scaled_pair() -> impl Strategy<Value = (Camera, Camera, f64)> {
    (-15i32..=15).prop_flat_map(|e| {
        let scale = 10f64.powi(e);
        (camera_at(scale), camera_at(scale), Just(scale))
    })
}

fn finite(c: &Camera) -> bool {
    c.m.is_finite() && c.s.is_finite() && c.s > 0.0 && c.q.is_finite()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn geodesic_hits_its_endpoints((a, b, _) in scaled_pair()) {
        let g = Geodesic::new(a, b, PAPER_RHO);
        prop_assert_eq!(g.at(0.0), a);
        let end = g.at(1.0);
        prop_assert_eq!((end.m, end.s), (b.m, b.s));
        // The same rotation, possibly as −q (a quaternion sign is not a rotation).
        prop_assert!(distance(&end, &b, PAPER_RHO) < 1e-15);
    }

    #[test]
    fn geodesic_is_symmetric_at_one_half((a, b, _) in scaled_pair()) {
        let ab = Geodesic::new(a, b, PAPER_RHO);
        prop_assume!(ab.rotation().angle() < std::f64::consts::PI - 1e-6); // at π the two ways are both shortest
        let ba = Geodesic::new(b, a, PAPER_RHO);
        let (p, q) = (ab.at(0.5), ba.at(0.5));
        let d = distance(&p, &q, PAPER_RHO);
        prop_assert!(d < 1e-9 * ab.distance().max(1.0), "γ_ab(½) and γ_ba(½) differ by {}", d);
    }

    #[test]
    fn geodesic_has_constant_speed((a, b, _) in scaled_pair(), t in 0.0..1.0f64) {
        let g = Geodesic::new(a, b, PAPER_RHO);
        let total = g.distance();
        let partial = distance(&a, &g.at(t), PAPER_RHO);
        prop_assert!((partial - t * total).abs() < 1e-8 * total.max(1e-3),
            "dist(a, γ({})) = {} but t·dist(a, b) = {}", t, partial, t * total);
    }

    #[test]
    fn geodesic_never_produces_nan((a, b, _) in scaled_pair(), t in -3.0..4.0f64) {
        let c = Geodesic::new(a, b, PAPER_RHO).at(t);
        prop_assert!(finite(&c), "γ({}) = {:?}", t, c);
    }

    #[test]
    fn spline_passes_through_its_keyframes_and_stays_finite(
        keys in (-15i32..=15).prop_flat_map(|e| prop::collection::vec(camera_at(10f64.powi(e)), 2..6)),
        steps in prop::collection::vec(0.1..5.0f64, 5),
    ) {
        let mut knots = vec![0.0];
        for s in steps.iter().take(keys.len() - 1) {
            knots.push(knots.last().unwrap() + s);
        }
        let spline = CatmullRom::new(&keys, &knots, PAPER_RHO);
        for (k, &t) in keys.iter().zip(&knots) {
            let c = spline.at(t);
            prop_assert!(distance(&c, k, PAPER_RHO) < 1e-9, "at t={}: {:?} vs {:?}", t, c, k);
        }
        let last = *knots.last().unwrap();
        for i in 0..=50 {
            let c = spline.at(last * f64::from(i) / 50.0);
            prop_assert!(finite(&c), "sample {}: {:?}", i, c);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    /// Sorted sampling (level-1 steppers, two samples per pair pyramid, knots
    /// one at a time) gives the cameras of pointwise evaluation, at scales from
    /// 1e-15 to 1e15, from the first to the last keyframe. Knot ratios stay
    /// within 16 and times within the keyframes: beyond, the pyramid's
    /// extrapolation amplifies roundings (a stepper's ulps as much as the closed
    /// form's) past 1e-10, and `tests/limits.rs` checks what holds there (finite output).
    #[test]
    fn sorted_sampling_is_pointwise_evaluation(
        keys in (-15i32..=15).prop_flat_map(|e| prop::collection::vec(camera_at(10f64.powi(e)), 2..7)),
        steps in prop::collection::vec(0.25..4.0f64, 6),
        count in 2usize..300,
    ) {
        let mut knots = vec![0.0];
        for s in steps.iter().take(keys.len() - 1) {
            knots.push(knots.last().unwrap() + s);
        }
        let spline = CatmullRom::new(&keys, &knots, PAPER_RHO);
        let last = *knots.last().unwrap();
        let mut times: Vec<f64> = (0..count).map(|i| last * i as f64 / (count - 1) as f64).collect();
        times.extend_from_slice(&knots);
        times.sort_by(f64::total_cmp);
        let mut sampled = Vec::with_capacity(times.len());
        spline.sample_sorted(&times, |t, c| sampled.push((t, c)));
        prop_assert_eq!(sampled.len(), times.len());
        for (t, c) in sampled {
            let want = spline.at(t);
            if !finite(&want) {
                continue; // beyond the f64 range of the path (crate::limits); not what this compares
            }
            prop_assert!(finite(&c), "t = {}: {:?}, pointwise {:?}", t, c, want);
            // Relative to the camera's own size: far outside the keyframes `s` can
            // be 1e-40 of |m|, where a rounding of `m` is a large metric distance.
            let scale = want.s.max(want.m.length());
            let (dm, ds, angle) = ((c.m - want.m).length() / scale, (c.s - want.s).abs() / want.s, angle_between(c.q, want.q));
            prop_assert!(dm < 1e-10 && ds < 1e-10 && angle < 1e-10,
                "t = {}: sorted {:?} vs pointwise {:?} (m {:e}, s {:e}, angle {:e})", t, c, want, dm, ds, angle);
        }
    }
}

/// C¹ at the interior knots (finite differences), on gap-free splines.
#[test]
fn spline_is_c1_at_knots_away_from_gaps() {
    let mut checked = 0;
    for seed in 0..80u32 {
        let keys = tour(5, seed);
        let knots: Vec<f64> = (0..keys.len()).map(|i| i as f64 * 2.0 + f64::from(seed % 3) * 0.1 * i as f64).collect();
        let spline = CatmullRom::new(&keys, &knots, PAPER_RHO);
        if !find_gaps(&spline).expect("finite path").is_empty() {
            continue;
        }
        checked += 1;
        for (seg, &t) in knots.iter().enumerate().skip(1).take(keys.len() - 2) {
            let h = 1e-6;
            let left = spline.pyramid_in(seg - 1, t - h).c;
            let right = spline.pyramid_in(seg, t + h).c;
            let at = spline.at(t);
            let vl = (at.m - left.m) / h;
            let vr = (right.m - at.m) / h;
            let scale = vl.length().max(vr.length()).max(at.s);
            assert!((vl - vr).length() < 1e-3 * scale, "seed {seed} knot {seg}: ṁ⁻ {vl:?} vs ṁ⁺ {vr:?}");
            let sl = (at.s / left.s).ln() / h;
            let sr = (right.s / at.s).ln() / h;
            assert!((sl - sr).abs() < 1e-3 * sl.abs().max(sr.abs()).max(1.0), "seed {seed} knot {seg}: (ln s)' {sl} vs {sr}");
        }
    }
    assert!(checked >= 30, "only {checked} gap-free splines among the seeds");
}

/// Smooth gap-free paths get no spurious insertions (the add-on's length rule
/// inserts keyframes on smooth fast decelerations).
#[test]
fn no_gaps_on_smooth_paths() {
    // Straight dolly with a 1e6 zoom: strong deceleration, no rotation at all.
    let keys: Vec<UserKey> = (0..4)
        .map(|i| {
            let z = 10f64.powi(2 * i);
            UserKey { time: f64::from(i), poi: DVec3::ZERO, offset: DVec3::new(0.0, 0.0, z), up: DVec3::Y, vfov: 0.8 }
        })
        .collect();
    let path = CameraPath::new(&keys, Method::OptFlowCam, PAPER_RHO, 1.5);
    assert!(find_gaps(path.spline().unwrap()).expect("finite path").is_empty());
}

fn tour(n: usize, seed: u32) -> Vec<Camera> {
    let mut state = seed.wrapping_mul(2_654_435_761).wrapping_add(1);
    let mut rnd = move || {
        state = state.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
        f64::from(state) / 4_294_967_296.0
    };
    (0..n)
        .map(|_| {
            let poi = DVec3::new(rnd() * 10.0, rnd() * 2.0, rnd() * 10.0);
            let az = rnd() * std::f64::consts::TAU;
            let dir = DVec3::new(az.cos(), 0.3 + rnd(), az.sin()).normalize();
            Camera::from_look_at(poi + dir * (0.5 + 5.0 * rnd()), poi, DVec3::Y, 1.0)
        })
        .collect()
}
