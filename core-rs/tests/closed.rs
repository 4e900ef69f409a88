//! The closed (periodic) spline: C¹ across the seam, the open spline away from
//! it, the closed path's FOV, arc length, gaps and repair over the closing segment.

use glam::{DQuat, DVec3};
use optflowcam_core::{
    distance, measure_arc_length, repair_spline_gaps, Camera, CameraPath, CatmullRom, GapCache, Method, UserKey, PAPER_RHO,
};

/// Six keyframes around a scene, with changing scale, roll and uneven knots.
fn cameras() -> (Vec<Camera>, Vec<f64>) {
    let c = |m: [f64; 3], s: f64, axis: [f64; 3], ang: f64| Camera {
        m: DVec3::from_array(m),
        s,
        q: DQuat::from_axis_angle(DVec3::from_array(axis).normalize(), ang),
    };
    let keys = vec![
        c([0.0, 0.0, 0.0], 1.0, [0.0, 1.0, 0.0], 0.0),
        c([3.0, 1.0, 0.0], 0.2, [0.0, 1.0, 0.1], 0.9),
        c([5.0, -1.0, 2.0], 4.0, [0.3, 1.0, 0.0], 1.8),
        c([4.0, 0.0, 5.0], 0.5, [0.0, 1.0, 0.3], 2.7),
        c([1.0, 2.0, 6.0], 2.0, [0.1, 1.0, 0.0], 3.6),
        c([-2.0, 0.5, 3.0], 0.8, [0.0, 1.0, -0.2], 4.8),
    ];
    (keys, vec![0.0, 1.0, 2.5, 4.0, 4.7, 6.0])
}

const CLOSING_KNOT: f64 = 7.3;
const F: f64 = 0.6;

/// Second-order one-sided difference quotient of `g` at `t`, from the side `dir` (−1 left, +1 right).
fn one_sided<V>(g: impl Fn(f64) -> V, t: f64, h: f64, dir: f64) -> V
where
    V: std::ops::Mul<f64, Output = V> + std::ops::Sub<Output = V> + std::ops::Add<Output = V>,
{
    let (f0, f1, f2) = (g(t), g(t + dir * h), g(t + 2.0 * dir * h));
    (f1 * 4.0 - f0 * 3.0 - f2) * (dir / (2.0 * h))
}

fn relative(a: DVec3, b: DVec3) -> f64 {
    (a - b).length() / a.length().max(b.length()).max(1e-300)
}

#[test]
fn the_periodic_spline_is_c1_across_the_seam() {
    let (keys, knots) = cameras();
    let spline = CatmullRom::closed(&keys, &knots, CLOSING_KNOT, PAPER_RHO);
    let last = spline.segment_count() - 1;
    assert_eq!(last, keys.len() - 1, "a closed path has one segment per keyframe");
    let (t_end, t_start) = (CLOSING_KNOT, knots[0]);
    // The left side is the closing segment ending at the loop end; the right side is segment 0 from the start.
    let left = |t: f64| spline.pyramid_in(last, t).c;
    let right = |t: f64| spline.pyramid_in(0, t).c;
    assert!(distance(&left(t_end), &right(t_start), PAPER_RHO) < 1e-14, "the seam is continuous");
    let h = 1e-4;
    let dl = one_sided(|t| left(t).eye(F), t_end, h, -1.0);
    let dr = one_sided(|t| right(t).eye(F), t_start, h, 1.0);
    assert!(relative(dl, dr) < 1e-6, "eye velocity across the seam: {dl:?} vs {dr:?} (relative {})", relative(dl, dr));
    let vl = one_sided(|t| left(t).view(), t_end, h, -1.0);
    let vr = one_sided(|t| right(t).view(), t_start, h, 1.0);
    assert!(relative(vl, vr) < 1e-6, "view-direction velocity across the seam: {vl:?} vs {vr:?}");
    let sl = one_sided(|t| left(t).s.ln(), t_end, h, -1.0);
    let sr = one_sided(|t| right(t).s.ln(), t_start, h, 1.0);
    assert!((sl - sr).abs() < 1e-6 * sl.abs().max(sr.abs()), "ln s velocity across the seam: {sl} vs {sr}");
    // The seam is like any interior knot: the same check at knot 3 passes with the same tolerance.
    let (a, b) = (|t: f64| spline.pyramid_in(2, t).c.eye(F), |t: f64| spline.pyramid_in(3, t).c.eye(F));
    assert!(relative(one_sided(a, knots[3], h, -1.0), one_sided(b, knots[3], h, 1.0)) < 1e-6);
}

#[test]
fn away_from_the_seam_it_is_the_open_spline() {
    let (keys, knots) = cameras();
    let closed = CatmullRom::closed(&keys, &knots, CLOSING_KNOT, PAPER_RHO);
    let open = CatmullRom::new(&keys, &knots, PAPER_RHO);
    // Segments 2 ..= n − 3 use neither end condition nor the closing copy.
    for seg in 2..=keys.len() - 3 {
        let (t1, t2) = closed.segment_range(seg);
        for i in 0..=20 {
            let t = t1 + (t2 - t1) * f64::from(i) / 20.0;
            let (c, o) = (closed.pyramid_in(seg, t).c, open.pyramid_in(seg, t).c);
            assert_eq!(c, o, "segment {seg} at t = {t}");
        }
    }
    // The segments next to the seam differ (their neighbours wrapped around).
    let t = 0.5 * (knots[0] + knots[1]);
    assert!(distance(&closed.at(t), &open.at(t), PAPER_RHO) > 1e-6, "segment 0 uses the last keyframe as its neighbour");
}

#[test]
fn edits_of_a_closed_spline_keep_the_copy_of_the_first_keyframe() {
    let (keys, knots) = cameras();
    let mut spline = CatmullRom::closed(&keys, &knots, CLOSING_KNOT, PAPER_RHO);
    let moved = Camera { m: DVec3::new(0.5, 0.2, -0.3), ..keys[0] };
    spline.replace_key(0, moved, knots[0]);
    let rebuilt = CatmullRom::closed(&[&[moved], &keys[1..]].concat(), &knots, CLOSING_KNOT, PAPER_RHO);
    for t in [0.3, 3.1, 6.4, 7.2] {
        assert_eq!(spline.at(t), rebuilt.at(t), "t = {t}");
    }
    let inserted = spline.at(6.6);
    spline.insert_key(6, inserted, 6.6);
    assert_eq!(spline.keys().len(), keys.len() + 2, "six keyframes, one inserted, the closing copy");
    assert!(distance(&spline.at(6.6), &inserted, PAPER_RHO) < 1e-12);
}

fn user_keys() -> Vec<UserKey> {
    let (keys, knots) = cameras();
    let fovs = [50.0, 30.0, 60.0, 45.0, 20.0, 70.0f64];
    keys.iter()
        .zip(&knots)
        .zip(fovs)
        .map(|((c, &t), fov)| {
            let vfov = fov.to_radians();
            let f = optflowcam_core::focal_from_vfov(vfov, 1.5);
            UserKey { time: t, poi: c.m, offset: c.eye_offset(f), up: c.up(), vfov }
        })
        .collect()
}

#[test]
fn a_closed_path_returns_to_its_first_keyframe_with_a_continuous_fov_rate() {
    let keys = user_keys();
    let closing = CLOSING_KNOT - 6.0;
    let path = CameraPath::closed(&keys, Method::OptFlowCam, PAPER_RHO, 1.5, closing);
    assert_eq!(path.time_span(), (0.0, CLOSING_KNOT));
    let (end, start) = (path.at(CLOSING_KNOT), path.at(0.0));
    assert!((end.camera.eye(end.f) - keys[0].eye()).length() < 1e-12, "the loop end is the first keyframe");
    assert!((end.vfov - start.vfov).abs() < 1e-14);
    let h = 1e-4;
    let lens = |t: f64| (0.5 * path.vfov_at(t)).tan().ln();
    let (l, r) = (one_sided(lens, CLOSING_KNOT, h, -1.0), one_sided(lens, 0.0, h, 1.0));
    assert!((l - r).abs() < 1e-6 * l.abs().max(r.abs()), "FOV rate across the seam: {l} vs {r}");
    // The arc length covers the closing segment.
    let table = measure_arc_length(&path).unwrap();
    assert_eq!(*table.times.last().unwrap(), CLOSING_KNOT);
    let open = measure_arc_length(&CameraPath::new(&keys, Method::OptFlowCam, PAPER_RHO, 1.5)).unwrap();
    assert!(table.total() > open.total(), "closed {} vs open {}", table.total(), open.total());
    // An edit of a closed path rebuilds it whole.
    let mut edited = path.clone();
    let change = edited.replace_key(2, UserKey { vfov: 0.4, ..keys[2] });
    assert!(change.everything && change.end == CLOSING_KNOT);
}

#[test]
fn gaps_in_the_closing_segment_are_found_and_repaired() {
    // Four views around a POI, the last one rolled onto its side: the
    // periodic neighbours of the closing segment (from the last keyframe back
    // to the first) make its level-1 rotations turn past π.
    let k = |t: f64, eye: [f64; 3], up: [f64; 3]| {
        UserKey::look_at(t, DVec3::from_array(eye), DVec3::ZERO, DVec3::from_array(up), 0.8)
    };
    let keys = vec![
        k(0.0, [5.0, 0.0, 0.1], [0.0, 1.0, 0.0]),
        k(1.0, [0.2, 0.0, -5.0], [0.0, 1.0, 0.0]),
        k(2.0, [-0.3, 5.0, -0.1], [1.0, 0.0, 0.0]),
        k(2.2, [0.0, 0.0, 5.0], [0.0, 1.0, 0.0]),
    ];
    let path = CameraPath::closed(&keys, Method::OptFlowCam, PAPER_RHO, 1.5, 1.0);
    let spline = path.spline().unwrap();
    let gaps = GapCache::new(spline.segment_count()).gaps(spline).unwrap();
    let closing_gaps: Vec<_> = gaps.iter().filter(|g| g.segment == keys.len() - 1).collect();
    assert!(!closing_gaps.is_empty(), "expected a gap in the closing segment; gaps: {gaps:?}");
    let repair = repair_spline_gaps(spline.clone()).unwrap();
    assert!(repair.remaining.is_empty(), "remaining gaps: {:?}", repair.remaining);
    assert!(repair.inserted.iter().any(|i| i.time > 2.2 && i.time < 3.2), "a keyframe inside the closing segment");
    let last = repair.keys.len() - 1;
    assert_eq!(repair.keys[last], repair.keys[0], "the repaired spline still closes on its first keyframe");
}
