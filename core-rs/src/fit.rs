//! Keyframe fitting: the fewest keyframes, placed at recorded samples, whose
//! OptFlowCam spline stays within a tolerance of every recorded camera.
//!
//! # Deviation
//!
//! A recording fixes each camera's eye, orientation and FOV — what it shows —
//! but not its point of interest: every POI on the view ray gives the same
//! image. The deviation of the fitted path from recorded camera `i` (time
//! `t_i`) is therefore measured to the nearest of those cameras:
//!
//! `dev_i = max( min_σ dist(C(t_i), c_i(σ)),  |λ(t_i) − λ_i| / ρ² )`
//!
//! * `dist` is the paper's geodesic distance (Eq. 36, Eq. 37 for `d = 0`);
//!   `c_i(σ) = (e_i + f_i·σ·a_i, σ, R_i)` are the cameras with the recorded eye
//!   `e_i`, orientation `R_i` and focal factor `f_i`; the minimum has a closed
//!   form (`nearest_zoom_pan`). The POI the importer chose for a recorded
//!   camera matters only where that camera becomes a keyframe.
//! * `λ = ln tan(vfov/2)` is the lens; the fitted lens `λ(t)` is the scalar
//!   Catmull-Rom on the same knots that `crate::path` plays. A lens change by
//!   `Δλ` at a fixed eye scales `s` by `e^{Δλ}`, a pure zoom whose distance is
//!   `|Δλ|/ρ²` (Eq. 37), so both terms are in the same metric units.
//!
//! One metric unit is a pan of the view by its own width at the POI distance
//! (`ds² = (|dm|² + ds²/ρ⁴)/s²` for the `(m, s)` part, `s` = the view's width),
//! so `dev · width_px` is the image shift in pixels of a pan; a rotation by `ξ`
//! costs `ξ/√6` and shifts the image centre by about `ξ·f` widths; a zoom
//! moves the image edge by `ρ²·dev/2` widths. See [`DEFAULT_TOLERANCE`].
//!
//! # Algorithm and what it guarantees
//!
//! 0. **Seeds**: the first and last samples, and every sample where the
//!    recording's second derivative jumps (`crate::kinks`): the keyframes of a
//!    recorded spline (ours, or Blender's F-curves) are found there.
//! 1. **Greedy insertion**: starting from the seeds, while the
//!    worst deviation exceeds the tolerance, make its sample a keyframe.
//!    A Catmull-Rom segment depends only on its four nearest keyframes, so an
//!    insertion re-evaluates only the samples of the four segments it touches.
//! 2. **Removal pass**: each interior keyframe, left to right, is dropped if
//!    every sample of the segments it touched stays within the tolerance.
//! 3. **Gaps** (Sec. 4.5, Fig. 4): a gap between recorded samples would be
//!    invisible to the deviation check, so the samples on both sides of every
//!    gap of the result become keyframes and steps 1 and 3 repeat.
//!
//! The result is within the tolerance at **every recorded sample** (unless
//! `max_keys` stops the insertion first, which the result reports), always
//! terminates (with every sample a keyframe the spline interpolates them all),
//! and is **1-minimal**: no single keyframe can be removed without exceeding
//! the tolerance somewhere. It is not guaranteed to be the global minimum
//! (that is a combinatorial search); on smooth recordings it needs a small
//! multiple of the keyframes a hand-made path has. Between samples nothing is
//! known about the recording, so nothing is checked there.
//!
//! # Input
//!
//! Recorded cameras come as POI, eye offset (`eye − POI`), up and vertical FOV,
//! so that a camera a nanometre from its POI at 10¹⁶ m keeps its precision:
//! `s = |offset|/f` and `a = −offset/|offset|` never subtract large numbers.

use crate::camera::{focal_from_vfov, Camera};
use crate::gaps::find_gaps;
use crate::kinks::kink_candidates;
use crate::path::scalar_catmull_rom;
use crate::rotation::angle_between;
use crate::spline::CatmullRom;
use glam::{DMat3, DVec3};
use std::ops::RangeInclusive;

/// Default tolerance, metric units: `2.5·10⁻⁴`.
///
/// On a 1920-pixel-wide frame that is a pan of 0.48 px at the POI distance, a
/// zoom that moves the frame's edge by 0.48 px, a roll that moves its corners
/// by 0.7 px, or a turn (yaw/pitch) of 6.1·10⁻⁴ rad that moves the image
/// centre by 1.0 px at a 60° horizontal FOV: the fitted shot looks identical.
pub const DEFAULT_TOLERANCE: f64 = 2.5e-4;

/// Kinks of the recording smaller than this fraction of the tolerance (per step², see
/// `crate::kinks`) are not worth a keyframe: missing a knot by the segment length `L`
/// costs about `|Δc''|·L²/8`, and `L` is rarely below 30 steps.
const KINK_FLOOR: f64 = 1e-3;
/// How many times gap repair and re-insertion may alternate.
const MAX_GAP_PASSES: usize = 8;

/// One recorded camera in the paper's form, with its lens `ln tan(vfov/2)`.
#[derive(Clone, Copy, Debug)]
pub struct RecordedCamera {
    /// Seconds; strictly increasing along a recording.
    pub time: f64,
    pub camera: Camera,
    /// `ln tan(vfov/2)`.
    pub lens: f64,
    /// `f` of Eq. (9) for this camera's FOV and the output aspect.
    pub focal: f64,
}

impl RecordedCamera {
    /// A camera from its POI, eye offset `eye − poi`, up and vertical FOV (rad).
    ///
    /// Preconditions (checked where user data enters, `crate::wasm_fit`):
    /// `offset ≠ 0`, `up ∦ offset`, `vfov ∈ (0, π)`, `aspect > 0`.
    #[must_use]
    pub fn new(time: f64, poi: DVec3, offset: DVec3, up: DVec3, vfov: f64, aspect: f64) -> Self {
        let dist = offset.length();
        debug_assert!(dist > 0.0 && vfov > 0.0 && aspect > 0.0);
        let a = -offset / dist;
        let r = up.cross(a).normalize();
        let u = a.cross(r);
        let camera = Camera::from_msr(poi, dist / focal_from_vfov(vfov, aspect), DMat3::from_cols(r, u, a));
        Self::from_camera(time, camera, vfov, aspect)
    }

    /// A paper camera with its vertical FOV (rad) at `time`.
    #[must_use]
    pub fn from_camera(time: f64, camera: Camera, vfov: f64, aspect: f64) -> Self {
        Self { time, camera, lens: (0.5 * vfov).tan().ln(), focal: focal_from_vfov(vfov, aspect) }
    }
}

/// The `(m, s)` part of the distance from `camera` to the nearest camera that
/// shows the recorded image: the same eye, view direction `a` and focal factor
/// `f`, any POI `e + f·σ·a` on the view ray (scale `σ > 0`).
///
/// With `w = s/ρ²` the `(m, s)` metric is the hyperbolic half-space metric over
/// `ρ⁴`, so `dist = acosh(1 + X)/ρ²` with `X = (ρ⁴|Δm|² + Δs²)/(2 s σ)`
/// (this is Eq. 36's `|Δr|/κ`). With `p = m − e`, `X(σ)` is
/// `(Aσ − 2B + C/σ)/(2s)` for `A = ρ⁴f² + 1`, `B = ρ⁴f(p·a) + s`,
/// `C = ρ⁴|p|² + s²`, smallest at `σ = √(C/A)`, where
/// `X = (AC − B²)/(s(√(AC) + B))` and `AC − B² = ρ⁸f²|p × a|² + ρ⁴|p − f·s·a|²`
/// (no cancellation). `acosh(1 + X) = 2·asinh(√(X/2))`.
fn nearest_zoom_pan(camera: &Camera, recorded: &RecordedCamera, rho: f64) -> f64 {
    let rho4 = (rho * rho) * (rho * rho);
    let (a, f, s) = (recorded.camera.view(), recorded.focal, camera.s);
    // p = m − e = (m − m_rec) + f·s_rec·a: no large coordinates are subtracted from each other.
    let dm = camera.m - recorded.camera.m;
    let p = dm + (f * recorded.camera.s) * a;
    let q = dm + (f * (recorded.camera.s - s)) * a; // p − f·s·a
    let (big_a, big_b, big_c) = (rho4 * f * f + 1.0, rho4 * f * p.dot(a) + s, rho4 * p.length_squared() + s * s);
    let root = (big_a * big_c).sqrt();
    let x = if root + big_b > 0.0 {
        (rho4 * rho4 * f * f * p.cross(a).length_squared() + rho4 * q.length_squared()) / (s * (root + big_b))
    } else {
        (root - big_b) / s // the POI of `camera` lies straight behind the recorded eye
    };
    2.0 * (0.5 * x).sqrt().asinh() / (rho * rho)
}

/// The deviation of a path camera and lens from a recorded camera (module docs):
/// the distance to the nearest camera with the recorded image, or the lens term.
#[must_use]
pub fn deviation(camera: &Camera, lens: f64, recorded: &RecordedCamera, rho: f64) -> f64 {
    let zoom_pan = nearest_zoom_pan(camera, recorded, rho);
    let xi = angle_between(camera.q, recorded.camera.q);
    let view = (zoom_pan * zoom_pan + xi * xi / 6.0).sqrt();
    view.max((lens - recorded.lens).abs() / (rho * rho))
}

/// What to fit.
#[derive(Clone, Copy, Debug)]
pub struct FitOptions {
    /// Largest allowed deviation, metric units (> 0).
    pub tolerance: f64,
    /// At most this many keyframes (≥ 2).
    pub max_keys: usize,
    /// Zoom-out amount ρ of the path.
    pub rho: f64,
}

/// The fitted keyframes.
#[derive(Clone, Debug)]
pub struct Fit {
    /// Indices of the recorded samples that are keyframes, increasing; first and last included.
    pub keys: Vec<usize>,
    /// Deviation of the fitted path at every recorded sample.
    pub deviations: Vec<f64>,
    /// Gaps the fitted path still has (0 unless `max_keys` stopped the repair).
    pub gaps: usize,
}

impl Fit {
    /// The sample with the largest deviation, and that deviation.
    #[must_use]
    pub fn worst(&self) -> (usize, f64) {
        self.deviations.iter().copied().enumerate().fold((0, 0.0), |best, (i, d)| if d > best.1 { (i, d) } else { best })
    }
}

/// Fits keyframes to `recorded` (≥ 2 cameras, strictly increasing times); see the module docs.
#[must_use]
pub fn fit_keyframes(recorded: &[RecordedCamera], options: FitOptions) -> Fit {
    debug_assert!(recorded.len() >= 2 && options.tolerance > 0.0 && options.max_keys >= 2);
    let fitter = Fitter { recorded, times: recorded.iter().map(|r| r.time).collect(), options };
    let n = recorded.len();
    let mut keys = vec![0];
    let kinks = kink_candidates(recorded, options.rho, options.tolerance * KINK_FLOOR);
    if kinks.len() + 2 <= options.max_keys {
        keys.extend(kinks.into_iter().filter(|&k| k > 0 && k < n - 1));
    }
    keys.push(n - 1);
    let mut deviations = vec![0.0; n];
    fitter.evaluate(&keys, 0..=keys.len() - 2, &mut deviations);
    fitter.insert_until_within(&mut keys, &mut deviations);
    fitter.remove_redundant(&mut keys, &mut deviations);
    let mut gaps = 0;
    for _ in 0..MAX_GAP_PASSES {
        gaps = fitter.insert_at_gaps(&mut keys, &mut deviations);
        if gaps == 0 {
            break;
        }
        fitter.insert_until_within(&mut keys, &mut deviations);
    }
    if gaps > 0 {
        gaps = find_gaps(&fitter.spline(&keys)).len();
    }
    Fit { keys, deviations, gaps }
}

struct Fitter<'a> {
    recorded: &'a [RecordedCamera],
    times: Vec<f64>,
    options: FitOptions,
}

impl Fitter<'_> {
    fn spline(&self, keys: &[usize]) -> CatmullRom {
        let cams: Vec<Camera> = keys.iter().map(|&k| self.recorded[k].camera).collect();
        let knots: Vec<f64> = keys.iter().map(|&k| self.times[k]).collect();
        CatmullRom::new(&cams, &knots, self.options.rho)
    }

    /// Writes the deviation of every sample in segments `segs` (segment `j` runs
    /// from `keys[j]` to `keys[j + 1]`) into `out`; returns their maximum.
    ///
    /// A segment depends on its four nearest keyframes only, so a spline over
    /// the segments' keys plus one on each side gives exactly the full spline there.
    fn evaluate(&self, keys: &[usize], segs: RangeInclusive<usize>, out: &mut [f64]) -> f64 {
        let (first, last) = (*segs.start(), *segs.end());
        let lo = first.saturating_sub(1);
        let hi = (last + 2).min(keys.len() - 1);
        let window = &keys[lo..=hi];
        let spline = self.spline(window);
        let knots: Vec<f64> = window.iter().map(|&k| self.times[k]).collect();
        let lenses: Vec<f64> = window.iter().map(|&k| self.recorded[k].lens).collect();
        let from = keys[first];
        let mut i = from;
        let mut worst = 0.0_f64;
        spline.sample_sorted(&self.times[from..=keys[last + 1]], |t, camera| {
            let lens = scalar_catmull_rom(&lenses, &knots, t);
            let d = deviation(&camera, lens, &self.recorded[i], self.options.rho);
            out[i] = d;
            worst = worst.max(d);
            i += 1;
        });
        worst
    }

    /// Inserts `sample` as a keyframe and re-evaluates what it changed.
    fn insert(&self, keys: &mut Vec<usize>, sample: usize, deviations: &mut [f64]) {
        let p = keys.partition_point(|&k| k < sample);
        debug_assert!(p > 0 && p < keys.len() && keys[p] != sample);
        keys.insert(p, sample);
        // Segment j depends on keyframes j−1 ..= j+2: keyframe p on segments p−2 ..= p+1.
        let segs = p.saturating_sub(2)..=(p + 1).min(keys.len() - 2);
        self.evaluate(keys, segs, deviations);
    }

    /// Step 1: the worst sample becomes a keyframe until all are within the tolerance.
    fn insert_until_within(&self, keys: &mut Vec<usize>, deviations: &mut [f64]) {
        while keys.len() < self.options.max_keys {
            let (worst, d) = worst_of(deviations);
            if d <= self.options.tolerance {
                return;
            }
            self.insert(keys, worst, deviations);
        }
    }

    /// Step 2: drops every interior keyframe the tolerance allows, left to right.
    fn remove_redundant(&self, keys: &mut Vec<usize>, deviations: &mut [f64]) {
        let mut trial_deviations = deviations.to_vec();
        let mut p = 1;
        while p + 1 < keys.len() {
            let mut trial = keys.clone();
            trial.remove(p);
            // In `trial`, the segments that had keyframe p among their four are p−2 ..= p.
            let segs = p.saturating_sub(2)..=p.min(trial.len() - 2);
            let (from, to) = (trial[*segs.start()], trial[*segs.end() + 1]);
            if self.evaluate(&trial, segs, &mut trial_deviations) <= self.options.tolerance {
                deviations[from..=to].copy_from_slice(&trial_deviations[from..=to]);
                *keys = trial;
            } else {
                trial_deviations[from..=to].copy_from_slice(&deviations[from..=to]);
                p += 1;
            }
        }
    }

    /// Step 3: makes the samples around every gap keyframes; returns how many gaps there were.
    fn insert_at_gaps(&self, keys: &mut Vec<usize>, deviations: &mut [f64]) -> usize {
        let gaps = find_gaps(&self.spline(keys));
        for gap in &gaps {
            let after = self.times.partition_point(|&t| t <= gap.time).min(self.times.len() - 1);
            for sample in [after.saturating_sub(1), after] {
                if keys.len() < self.options.max_keys && keys.binary_search(&sample).is_err() {
                    self.insert(keys, sample, deviations);
                }
            }
        }
        gaps.len()
    }
}

fn worst_of(deviations: &[f64]) -> (usize, f64) {
    deviations.iter().copied().enumerate().fold((0, f64::NEG_INFINITY), |best, (i, d)| if d > best.1 { (i, d) } else { best })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geodesic::{distance, PAPER_RHO};

    const ASPECT: f64 = 16.0 / 9.0;

    /// A recording: an orbit around a slowly moving POI with a zoom and a roll.
    fn orbit(frames: usize, scale: f64) -> Vec<RecordedCamera> {
        (0..frames)
            .map(|i| {
                let t = i as f64 / 30.0;
                let a = t * 0.6;
                let poi = DVec3::new(0.3 * t.sin(), 0.1 * t, 0.0) * scale;
                let offset = DVec3::new(4.0 * a.cos(), 1.0 + 0.5 * (2.0 * a).sin(), 4.0 * a.sin()) * scale * (1.0 + 0.3 * t.cos());
                let up = DVec3::new(0.1 * t.sin(), 1.0, 0.0);
                RecordedCamera::new(t, poi, offset, up, (40.0 + 10.0 * (0.5 * t).sin()).to_radians(), ASPECT)
            })
            .collect()
    }

    fn options(tolerance: f64) -> FitOptions {
        FitOptions { tolerance, max_keys: 100_000, rho: PAPER_RHO }
    }

    /// Deviations of the spline through `keys`, evaluated independently of the fitter (full spline, pointwise).
    fn check(recorded: &[RecordedCamera], keys: &[usize]) -> f64 {
        let cams: Vec<Camera> = keys.iter().map(|&k| recorded[k].camera).collect();
        let knots: Vec<f64> = keys.iter().map(|&k| recorded[k].time).collect();
        let lenses: Vec<f64> = keys.iter().map(|&k| recorded[k].lens).collect();
        let spline = CatmullRom::new(&cams, &knots, PAPER_RHO);
        recorded
            .iter()
            .map(|r| deviation(&spline.at(r.time), scalar_catmull_rom(&lenses, &knots, r.time), r, PAPER_RHO))
            .fold(0.0, f64::max)
    }

    #[test]
    fn stays_within_the_tolerance_at_every_sample() {
        let rec = orbit(451, 1.0);
        for tol in [1e-2, DEFAULT_TOLERANCE, 1e-5] {
            let fit = fit_keyframes(&rec, options(tol));
            let worst = check(&rec, &fit.keys);
            assert!(worst <= tol * (1.0 + 1e-9), "tol {tol}: worst {worst} with {} keys", fit.keys.len());
            assert!((fit.worst().1 - worst).abs() <= 1e-9 * tol.max(worst), "reported {} vs checked {worst}", fit.worst().1);
            assert_eq!(fit.keys.first(), Some(&0));
            assert_eq!(fit.keys.last(), Some(&(rec.len() - 1)));
            assert!(fit.keys.windows(2).all(|w| w[0] < w[1]));
            assert_eq!(fit.gaps, 0);
        }
    }

    #[test]
    fn a_looser_tolerance_needs_fewer_keys_and_a_spline_recording_few() {
        let rec = orbit(451, 1.0);
        let counts: Vec<usize> = [1e-2, 1e-3, 1e-4].iter().map(|&t| fit_keyframes(&rec, options(t)).keys.len()).collect();
        assert!(counts.windows(2).all(|w| w[0] <= w[1]), "counts {counts:?}");
        // A recording of an OptFlowCam path through 5 keyframes is refitted with about as many.
        let source: Vec<usize> = vec![0, 100, 220, 330, 450];
        let cams: Vec<Camera> = source.iter().map(|&k| rec[k].camera).collect();
        let knots: Vec<f64> = source.iter().map(|&k| rec[k].time).collect();
        let lenses: Vec<f64> = source.iter().map(|&k| rec[k].lens).collect();
        let spline = CatmullRom::new(&cams, &knots, PAPER_RHO);
        let replay: Vec<RecordedCamera> = rec
            .iter()
            .map(|r| RecordedCamera::from_camera(r.time, spline.at(r.time), 2.0 * scalar_catmull_rom(&lenses, &knots, r.time).exp().atan(), ASPECT))
            .collect();
        let fit = fit_keyframes(&replay, options(DEFAULT_TOLERANCE));
        assert_eq!(fit.keys, source, "the keyframes of a 5-key path");
        assert!(fit.worst().1 < 1e-9, "worst {}", fit.worst().1);
    }

    #[test]
    fn is_scale_invariant() {
        let small = fit_keyframes(&orbit(300, 1e-9), options(DEFAULT_TOLERANCE));
        let large = fit_keyframes(&orbit(300, 1e12), options(DEFAULT_TOLERANCE));
        assert_eq!(small.keys, large.keys);
    }

    #[test]
    fn no_interior_key_can_be_removed() {
        let rec = orbit(301, 1.0);
        let fit = fit_keyframes(&rec, options(1e-3));
        for p in 1..fit.keys.len() - 1 {
            let mut fewer = fit.keys.clone();
            fewer.remove(p);
            assert!(check(&rec, &fewer) > 1e-3, "key {} (sample {}) is redundant", p, fit.keys[p]);
        }
    }

    #[test]
    fn max_keys_caps_the_count_and_reports_the_deviation() {
        let rec = orbit(301, 1.0);
        let fit = fit_keyframes(&rec, FitOptions { max_keys: 3, ..options(1e-6) });
        assert_eq!(fit.keys.len(), 3);
        assert!(fit.worst().1 > 1e-6);
        assert!((fit.worst().1 - check(&rec, &fit.keys)).abs() < 1e-12);
    }

    #[test]
    fn the_poi_along_the_view_ray_does_not_matter() {
        let rec = RecordedCamera::new(0.0, DVec3::new(1.0, 2.0, 3.0), DVec3::new(0.5, 1.0, 4.0), DVec3::Y, 0.7, ASPECT);
        for scale in [1e-6, 0.3, 1.0, 7.0, 1e5] {
            let moved = RecordedCamera::new(0.0, DVec3::new(1.0, 2.0, 3.0) - DVec3::new(0.5, 1.0, 4.0) * (scale - 1.0), DVec3::new(0.5, 1.0, 4.0) * scale, DVec3::Y, 0.7, ASPECT);
            let d = deviation(&moved.camera, moved.lens, &rec, PAPER_RHO);
            assert!(d < 1e-7, "POI at {scale}× the distance: deviation {d}");
        }
    }

    #[test]
    fn the_nearest_camera_minimises_the_geodesic_distance() {
        let rec = RecordedCamera::new(0.0, DVec3::new(1.0, 2.0, 3.0), DVec3::new(0.5, 1.0, 4.0), DVec3::Y, 0.7, ASPECT);
        let other = RecordedCamera::new(0.0, DVec3::new(1.3, 1.8, 3.1), DVec3::new(0.2, 1.3, 3.0), DVec3::new(0.1, 1.0, 0.0), 0.7, ASPECT);
        let closed = deviation(&other.camera, other.lens, &rec, PAPER_RHO);
        // Brute force over σ with the geodesic's own distance (Eq. 36).
        let a = rec.camera.view();
        let eye = rec.camera.eye(rec.focal);
        let brute = (0..20_000)
            .map(|i| rec.camera.s * (f64::from(i) / 2_000.0 - 5.0).exp())
            .map(|sigma| distance(&other.camera, &Camera { m: eye + rec.focal * sigma * a, s: sigma, q: rec.camera.q }, PAPER_RHO))
            .fold(f64::INFINITY, f64::min);
        assert!((closed - brute).abs() < 1e-6 * brute, "closed form {closed} vs brute force {brute}");
        assert!(closed > 0.05, "a visibly different camera: {closed}");
    }

    #[test]
    fn a_still_camera_needs_two_keys() {
        let rec: Vec<RecordedCamera> =
            (0..50).map(|i| RecordedCamera::new(f64::from(i), DVec3::ZERO, DVec3::new(0.0, 0.0, 5.0), DVec3::Y, 0.8, ASPECT)).collect();
        let fit = fit_keyframes(&rec, options(DEFAULT_TOLERANCE));
        assert_eq!(fit.keys, vec![0, 49]);
        assert!(fit.worst().1 < 1e-12);
    }

    #[test]
    fn the_offset_keeps_precision_far_from_the_origin() {
        // POI at 1e16 m, eye 1 µm away: s and the view come from the offset alone.
        let poi = DVec3::new(1e16, -3e15, 2e16);
        let c = RecordedCamera::new(0.0, poi, DVec3::new(0.0, 0.0, 1e-6), DVec3::Y, 0.8, 1.0);
        let f = focal_from_vfov(0.8, 1.0);
        assert!((c.camera.s * f - 1e-6).abs() < 1e-21);
        assert!((c.camera.view() - DVec3::NEG_Z).length() < 1e-15);
    }
}
