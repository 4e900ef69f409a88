//! Image-flow speed `sqrt(ċᵀ M̄ ċ)` with the paper's metric, Eq. (22).
//!
//! In the chart at `c = (m, s, R)` a velocity `ċ = (ṁ, ṡ, ω)` (ω the angular
//! velocity) has squared length `|ṁ|²/s² + ṡ²/(4s²) + |ω|²/6` (Eqs. 22, 66–67).
//! This measures how fast the 3D image flows, independent of the scene, and
//! is constant and equal to the distance along a geodesic (Theorem 1).
//!
//! This is the paper's metric (ρ = √2) whatever ρ a path was built with: it
//! measures perceived motion, not the interpolation's own metric.

use crate::camera::Camera;
use crate::path::SAMPLE_STRIDE;
use crate::rotation::angle_between;
use glam::{DQuat, DVec3};

/// Metric length of the step from `a` to `b`, measured in the chart at `at`
/// (a first-order approximation of their distance, exact as the step → 0).
#[must_use]
pub fn step_length(a: &Camera, b: &Camera, at_scale: f64) -> f64 {
    let dm = (b.m - a.m).length() / at_scale;
    let dln_s = (b.s / a.s).ln();
    let angle = angle_between(a.q, b.q);
    (dm * dm + 0.25 * dln_s * dln_s + angle * angle / 6.0).sqrt()
}

/// Speed of a path `c(t)` at `t` by a central difference of half-width `h`.
#[must_use]
pub fn speed_at(path: impl Fn(f64) -> Camera, t: f64, h: f64) -> f64 {
    let (a, b) = (path(t - h), path(t + h));
    step_length(&a, &b, path(t).s) / (2.0 * h)
}

/// Speed per sample of a [`SAMPLE_STRIDE`] sample array: central differences
/// between the neighbouring samples, one-sided at the ends. Where both
/// neighbours have the sample's own time (three or more samples at one time,
/// or two at an end), the difference is taken between the nearest samples at
/// other times; with fewer than two distinct times the speed is 0. Always
/// finite (a step over a time difference below the `f64` range is reported as
/// `f64::MAX`).
#[must_use]
pub fn speed_of_samples(samples: &[f64]) -> Vec<f64> {
    let n = samples.len() / SAMPLE_STRIDE;
    let time = |i: usize| samples[i * SAMPLE_STRIDE];
    let cam = |i: usize| {
        let s = &samples[i * SAMPLE_STRIDE..(i + 1) * SAMPLE_STRIDE];
        Camera { m: DVec3::new(s[4], s[5], s[6]), s: s[11], q: DQuat::from_xyzw(s[7], s[8], s[9], s[10]) }
    };
    // The run of equal times holding the current sample: [run_start, run_end), the end found when needed.
    let (mut run_start, mut run_end) = (0, None);
    (0..n)
        .map(|i| {
            if i > 0 && time(i) != time(i - 1) {
                (run_start, run_end) = (i, None);
            }
            let (mut lo, mut hi) = (i.saturating_sub(1), (i + 1).min(n - 1));
            if time(lo) == time(hi) {
                let end = *run_end.get_or_insert_with(|| (i + 1..n).find(|&j| time(j) != time(i)).unwrap_or(n));
                (lo, hi) = (run_start.saturating_sub(1), end.min(n - 1));
            }
            let dt = (time(hi) - time(lo)).abs();
            if dt == 0.0 {
                return 0.0;
            }
            // The three.js quaternion differs from R's by a fixed local turn, which
            // leaves relative rotation angles unchanged.
            (step_length(&cam(lo), &cam(hi), cam(i).s) / dt).min(f64::MAX)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geodesic::{Geodesic, PAPER_RHO};

    #[test]
    fn geodesic_speed_is_constant_and_equals_the_distance() {
        let a = Camera { m: DVec3::new(1.0, 2.0, 3.0), s: 0.8, q: DQuat::from_axis_angle(DVec3::X, 0.3) };
        let b = Camera { m: DVec3::new(40.0, -1.0, 2.5), s: 0.05, q: DQuat::from_axis_angle(DVec3::new(0.0, 1.0, 0.3).normalize(), 2.0) };
        let g = Geodesic::new(a, b, PAPER_RHO);
        let dist = g.distance();
        for t in [0.0, 0.1, 0.37, 0.5, 0.8, 1.0] {
            let v = speed_at(|t| g.at(t), t, 1e-5);
            assert!((v - dist).abs() < 1e-7 * dist, "t={t}: speed {v} vs distance {dist}");
        }
    }

    #[test]
    fn repeated_times_use_the_nearest_other_times() {
        let g = Geodesic::new(
            Camera { m: DVec3::ZERO, s: 1.0, q: DQuat::IDENTITY },
            Camera { m: DVec3::X, s: 2.0, q: DQuat::from_axis_angle(DVec3::Y, 0.5) },
            PAPER_RHO,
        );
        let mut samples = Vec::new();
        for t in [0.0, 0.5, 0.5, 0.5, 1.0] {
            let c = g.at(t);
            let q = c.three_quaternion();
            samples.extend_from_slice(&[t, 0.0, 0.0, 0.0, c.m.x, c.m.y, c.m.z, q.x, q.y, q.z, q.w, c.s, 0.8]);
        }
        let v = speed_of_samples(&samples);
        assert!(v.iter().all(|x| x.is_finite() && *x > 0.0), "{v:?}");
        // The middle of the three samples at 0.5 s: from 0 s to 1 s.
        let sample = |i: usize| &samples[i * SAMPLE_STRIDE..(i + 1) * SAMPLE_STRIDE];
        let whole = speed_of_samples(&[sample(0), sample(2), sample(4)].concat());
        assert_eq!(v[2], whole[1]);
        let still: Vec<f64> = samples[..SAMPLE_STRIDE].repeat(3);
        assert_eq!(speed_of_samples(&still), vec![0.0; 3]);
    }
}
