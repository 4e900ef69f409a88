//! Unit tests of `spline.rs` (the open spline's invariants).

use super::*;
use crate::geodesic::{distance, PAPER_RHO};
use glam::{DQuat, DVec3};

fn keys() -> Vec<Camera> {
    let c = |m: [f64; 3], s: f64, axis: [f64; 3], ang: f64| Camera {
        m: DVec3::from_array(m),
        s,
        q: DQuat::from_axis_angle(DVec3::from_array(axis).normalize(), ang),
    };
    vec![
        c([0.0, 0.0, 0.0], 1.0, [0.0, 1.0, 0.0], 0.0),
        c([3.0, 1.0, 0.0], 0.2, [0.0, 1.0, 0.1], 0.6),
        c([5.0, -1.0, 2.0], 4.0, [0.3, 1.0, 0.0], 1.0),
        c([6.0, 0.0, 3.0], 0.5, [0.0, 1.0, 0.3], 1.3),
    ]
}

#[test]
fn passes_through_its_keyframes() {
    let k = keys();
    let spline = CatmullRom::new(&k, &[0.0, 1.0, 2.5, 4.0], PAPER_RHO);
    for (i, &t) in spline.knots().iter().enumerate() {
        let c = spline.at(t);
        assert!(distance(&c, &k[i], PAPER_RHO) < 1e-12, "key {i}: {c:?} vs {:?}", k[i]);
    }
}

#[test]
fn is_continuous_and_c1_at_interior_knots() {
    let k = keys();
    let spline = CatmullRom::new(&k, &[0.0, 1.0, 2.5, 4.0], PAPER_RHO);
    for seg in 1..spline.segment_count() {
        let t = spline.knots()[seg];
        let h = 1e-5;
        // Left and right pyramids agree at the knot.
        let left = spline.pyramid_in(seg - 1, t).c;
        let right = spline.pyramid_in(seg, t).c;
        assert!(distance(&left, &right, PAPER_RHO) < 1e-12);
        // One-sided difference quotients agree (C¹).
        let dl = (spline.pyramid_in(seg - 1, t).c.m - spline.pyramid_in(seg - 1, t - h).c.m) / h;
        let dr = (spline.pyramid_in(seg, t + h).c.m - spline.pyramid_in(seg, t).c.m) / h;
        assert!((dl - dr).length() < 1e-3 * dl.length().max(1.0), "knot {seg}: {dl:?} vs {dr:?}");
        let sl = (spline.pyramid_in(seg - 1, t).c.s.ln() - spline.pyramid_in(seg - 1, t - h).c.s.ln()) / h;
        let sr = (spline.pyramid_in(seg, t + h).c.s.ln() - spline.pyramid_in(seg, t).c.s.ln()) / h;
        assert!((sl - sr).abs() < 1e-3 * sl.abs().max(1.0), "knot {seg}: ln s' {sl} vs {sr}");
    }
}

#[test]
fn sorted_sampling_matches_pointwise_evaluation() {
    let k = keys();
    let spline = CatmullRom::new(&k, &[0.0, 1.0, 2.5, 4.0], PAPER_RHO);
    let times: Vec<f64> = (0..=40).map(|i| f64::from(i) * 0.1).collect();
    let mut got = Vec::new();
    spline.sample_sorted(&times, |t, c| got.push((t, c)));
    assert_eq!(got.len(), times.len());
    for (t, c) in got {
        let want = spline.at(t);
        let scale = want.s.max(want.m.length());
        assert!((c.m - want.m).length() < 1e-13 * scale && (c.s - want.s).abs() < 1e-13 * want.s, "t = {t}: {c:?} vs {want:?}");
        assert!(crate::rotation::angle_between(c.q, want.q) < 1e-13, "t = {t}");
        // Knots are evaluated exactly.
        if spline.knots().contains(&t) {
            assert_eq!(c, want, "knot t = {t}");
        }
    }
}
