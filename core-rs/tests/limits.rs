//! The finite-output guarantee (`src/limits.rs`) as property tests: random
//! cameras at scales from 1e-15 to 1e15, knot ratios up to
//! [`KNOT_RATIO_LIMIT`]: every sample, gap and repair is finite; beyond it:
//! finite, or a [`UserError`] naming keyframes — never a NaN.

mod common;

use glam::DVec3;
use optflowcam_core::{
    find_gaps, focal_from_vfov, knot_ratio, repair_gaps, speed_of_samples, Camera, CameraPath, CatmullRom, Method,
    UserError, UserKey, KNOT_RATIO_LIMIT, PAPER_RHO, SAMPLE_STRIDE,
};
use common::camera_at;
use proptest::prelude::*;

const ASPECT: f64 = 1.5;
const VFOV: f64 = 0.8;

/// 3–7 cameras at one scale in 1e-15…1e15, and interval lengths (log-uniform in
/// `[1, max_ratio]`, with every other one pinned to an end so the ratio is reached).
fn path_case(max_ratio: f64) -> impl Strategy<Value = (Vec<Camera>, Vec<f64>)> {
    let ln_max = max_ratio.ln();
    (-15i32..=15)
        .prop_flat_map(|e| prop::collection::vec(camera_at(10f64.powi(e)), 3..8))
        .prop_flat_map(move |keys| {
            let n = keys.len();
            (Just(keys), prop::collection::vec(0.0..=1.0f64, n - 1), any::<bool>())
        })
        .prop_map(move |(keys, u, pinned_odd)| {
            let mut knots = vec![0.0];
            for (i, x) in u.iter().enumerate() {
                let x = if (i % 2 == 1) == pinned_odd { x.round() } else { *x };
                knots.push(knots[i] + (x * ln_max).exp());
            }
            (keys, knots)
        })
}

fn user_keys(keys: &[Camera], knots: &[f64]) -> Vec<UserKey> {
    let f = focal_from_vfov(VFOV, ASPECT);
    keys.iter().zip(knots).map(|(c, &time)| UserKey { time, poi: c.m, offset: c.eye_offset(f), up: c.up(), vfov: VFOV }).collect()
}

fn sample_times(knots: &[f64], count: usize) -> Vec<f64> {
    let (a, b) = (knots[0], knots[knots.len() - 1]);
    (0..count).map(|i| a + (b - a) * i as f64 / (count - 1) as f64).collect()
}

/// Names keyframes that exist, and says so in words.
fn is_a_clear_error(e: &UserError, n: usize) -> bool {
    !e.keys().is_empty() && e.keys().iter().all(|&k| k < n) && e.to_string().contains("keyframes")
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn within_the_limit_every_sample_is_finite((keys, knots) in path_case(KNOT_RATIO_LIMIT)) {
        prop_assert!(knot_ratio(&knots) <= KNOT_RATIO_LIMIT * (1.0 + 1e-12));
        let spline = CatmullRom::new(&keys, &knots, PAPER_RHO);
        for t in sample_times(&knots, 400) {
            let c = spline.at(t);
            prop_assert!(c.is_representable(), "t = {}: {:?} (knots {:?})", t, c, knots);
        }
        let path = CameraPath::new(&user_keys(&keys, &knots), Method::OptFlowCam, PAPER_RHO, ASPECT);
        let mut out = Vec::new();
        let sampled = path.sample_into(&sample_times(&knots, 200), &mut out);
        prop_assert!(sampled.is_ok(), "{:?}", sampled);
        prop_assert!(out.iter().all(|v| v.is_finite()));
        prop_assert!(speed_of_samples(&out).iter().all(|v| v.is_finite() && *v >= 0.0));
        let gaps = find_gaps(&spline);
        prop_assert!(gaps.is_ok(), "{:?}", gaps);
        for g in gaps.unwrap() {
            prop_assert!(g.time.is_finite() && g.before.is_representable() && g.after.is_representable());
        }
    }

}

proptest! {
    // Beyond the limit most evaluations take the log form (slower): fewer cases.
    #![proptest_config(ProptestConfig::with_cases(60))]

    #[test]
    fn beyond_the_limit_finite_or_a_clear_error((keys, knots) in path_case(1e6)) {
        let n = keys.len();
        let path = CameraPath::new(&user_keys(&keys, &knots), Method::OptFlowCam, PAPER_RHO, ASPECT);
        let mut out = Vec::new();
        match path.sample_into(&sample_times(&knots, 100), &mut out) {
            Ok(()) => prop_assert!(out.iter().all(|v| v.is_finite()), "a non-finite sample without an error"),
            Err(e) => prop_assert!(is_a_clear_error(&e, n), "{}", e),
        }
        // The gap grid grows with the turn of the extrapolated rotations (src/gap_search.rs);
        // past a ratio of 1e4 it is tens of thousands of points per segment: slow in a debug build.
        if knot_ratio(&knots) <= 1e4 {
            match find_gaps(path.spline().unwrap()) {
                Ok(gaps) => prop_assert!(gaps.iter().all(|g| g.before.is_representable() && g.after.is_representable())),
                Err(e) => prop_assert!(is_a_clear_error(&e, n), "{}", e),
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn gap_repair_is_finite_or_a_clear_error((keys, knots) in path_case(1e4)) {
        match repair_gaps(&keys, &knots, PAPER_RHO) {
            Ok(r) => {
                prop_assert!(r.inserted.iter().all(|i| i.time.is_finite() && i.camera.is_representable()));
                prop_assert!(r.knots.windows(2).all(|w| w[0] < w[1]));
            }
            Err(e) => prop_assert!(is_a_clear_error(&e, keys.len()), "{}", e),
        }
    }
}

/// The case of the issue: keyframes at 0 s, 1e-5 s and 1 s. Before the log
/// form and this check, 624 of 1000 samples came out non-finite, silently.
#[test]
fn keyframes_1e5_apart_next_to_1_s_name_the_short_pair() {
    let key = |time: f64, eye: [f64; 3], poi: [f64; 3]| {
        UserKey::look_at(time, DVec3::from_array(eye), DVec3::from_array(poi), DVec3::Y, VFOV)
    };
    let keys = [key(0.0, [0.0, 1.0, 5.0], [0.0; 3]), key(1e-5, [4.0, 2.0, 1.0], [3.0, 0.0, 0.0]), key(1.0, [1.0, 8.0, 9.0], [0.0; 3])];
    let path = CameraPath::new(&keys, Method::OptFlowCam, PAPER_RHO, ASPECT);
    let times = sample_times(&[0.0, 1.0], 1000);
    let e = path.sample_into(&times, &mut Vec::new()).unwrap_err();
    assert_eq!(e.keys(), &[0, 1]);
    assert!(e.to_string().starts_with("keyframes 1 and 2 are 1e-5 s apart but their neighbours 1 s: the spline overshoots"), "{e}");
    // The other methods are fine with the same keyframes.
    for method in [Method::LinearEyePoi, Method::Transformation, Method::EuclideanCatmullRom] {
        let mut out = Vec::new();
        CameraPath::new(&keys, method, PAPER_RHO, ASPECT).sample_into(&times, &mut out).unwrap();
        assert!(out.iter().all(|v| v.is_finite()) && out.len() == times.len() * SAMPLE_STRIDE, "{method:?}");
    }
    // 1e-2 s (ratio 100, within the limit) is finite.
    let even = [keys[0], UserKey { time: 1e-2, ..keys[1] }, keys[2]];
    let mut out = Vec::new();
    CameraPath::new(&even, Method::OptFlowCam, PAPER_RHO, ASPECT).sample_into(&times, &mut out).unwrap();
    assert!(out.iter().all(|v| v.is_finite()));
}
