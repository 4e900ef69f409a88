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
//! Keyframes are recorded samples; each keeps the recorded image but may slide
//! its POI along the view ray (its *depth*, ×/÷ 1000 of the importer's choice),
//! because the spline through the keyframes depends on the POIs.
//!
//! 0. **Seeds**: the first and last samples, and every sample where the
//!    recording's second derivative jumps (`kinks`): the keyframes of a
//!    recorded spline (ours, or Blender's F-curves) are found there. Their
//!    depths are settled by a coarse scan and a joint Levenberg–Marquardt fit
//!    (`depths`): for a recording of an OptFlowCam path this finds
//!    the original POIs, and the original keyframes reproduce it exactly.
//! 1. **Greedy insertion**: while the worst deviation exceeds the tolerance,
//!    its sample becomes a keyframe, its POI distance interpolated from its
//!    neighbours'. A Catmull-Rom segment depends only on its four nearest
//!    keyframes, so every step re-evaluates only the samples it touches.
//! 2. **Removal pass**: each interior keyframe, left to right, is dropped if
//!    every sample of the segments it touched stays within the tolerance —
//!    if need be after sliding the POIs of the two keyframes beside it.
//! 3. **Gaps** (Sec. 4.5, Fig. 4): a gap between recorded samples would be
//!    invisible to the deviation check, so the samples on both sides of every
//!    gap of the result become keyframes and steps 1 and 3 repeat.
//!
//! The result is within the tolerance at **every recorded sample** (unless
//! `max_keys` stops the insertion first, which the result reports), always
//! terminates (with every sample a keyframe the spline interpolates them all),
//! and is **1-minimal** for its POIs: no single keyframe can be removed without
//! exceeding the tolerance somewhere. It is not guaranteed to be the global
//! minimum (a combinatorial search). Between samples nothing is known about
//! the recording, so nothing is checked there.
//!
//! # Input
//!
//! Recorded cameras come as POI, eye offset (`eye − POI`), up and vertical FOV,
//! so that a camera a nanometre from its POI at 10¹⁶ m keeps its precision:
//! `s = |offset|/f` and `a = −offset/|offset|` never subtract large numbers.

mod depths;
mod fitter;
mod kinks;

use crate::camera::{focal_from_vfov, Camera};
use crate::lens::lens_of;
use crate::rotation::{angle_between, to_positive_hemisphere};
use glam::{DMat3, DVec3};

/// Default tolerance, metric units: `2.5·10⁻⁴`.
///
/// On a 1920-pixel-wide frame that is a pan of 0.48 px at the POI distance, a
/// zoom that moves the frame's edge by 0.48 px, a roll that moves its corners
/// by 0.7 px, or a turn (yaw/pitch) of 6.1·10⁻⁴ rad that moves the image
/// centre by 1.0 px at a 60° horizontal FOV: the fitted shot looks identical.
pub const DEFAULT_TOLERANCE: f64 = 2.5e-4;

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
    /// Preconditions (checked where user data enters, core-wasm/src/fit.rs):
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

    /// The same image with the POI `depth` times as far from the eye (`depth > 0`).
    #[must_use]
    pub fn at_depth(&self, depth: f64) -> Camera {
        let c = self.camera;
        // The eye is m − f·s·a; the POI moves along a by (depth − 1)·f·s.
        Camera { m: c.m + ((depth - 1.0) * self.focal * c.s) * c.view(), s: depth * c.s, q: c.q }
    }

    /// The eye, `m − f·s·a` (Eq. 9).
    #[must_use]
    pub fn eye(&self) -> DVec3 {
        self.camera.eye(self.focal)
    }

    /// A paper camera with its vertical FOV (rad) at `time`.
    #[must_use]
    pub fn from_camera(time: f64, camera: Camera, vfov: f64, aspect: f64) -> Self {
        Self { time, camera, lens: lens_of(vfov), focal: focal_from_vfov(vfov, aspect) }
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

/// Coordinates of [`view_chart`].
pub(crate) const VIEW_CHART: usize = 7;

/// A camera (with its focal factor and lens) in a chart around a recorded one that
/// sees only what the image shows — never the POI: the eye `(e − e_o)/s_o` (a pan
/// by the view's width is 1, as in the metric), the rotation vector of `q·q_o⁻¹`
/// over `√6` (the metric's rotation weight), and the lens difference over `ρ²`.
pub(crate) fn view_chart(origin: &RecordedCamera, camera: &Camera, focal: f64, lens: f64, rho: f64) -> [f64; VIEW_CHART] {
    let o = origin.camera;
    // e − e_o = (m − m_o) − f·s·a + f_o·s_o·a_o: no large coordinates cancel.
    let eye = ((camera.m - o.m) - (focal * camera.s) * camera.view() + (origin.focal * o.s) * o.view()) / o.s;
    let (rel, _) = to_positive_hemisphere(camera.q * o.q.conjugate());
    let r = rel.to_scaled_axis() / 6f64.sqrt();
    [eye.x, eye.y, eye.z, r.x, r.y, r.z, (lens - origin.lens) / (rho * rho)]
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

/// A keyframe of the fit: a recorded sample, its POI moved along the view ray.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Key {
    /// Index of the recorded sample.
    pub sample: usize,
    /// The POI's distance from the eye as a multiple of the recorded one (the image is the same).
    pub depth: f64,
}

/// The fitted keyframes.
#[derive(Clone, Debug)]
pub struct Fit {
    /// The keyframes, in time order; the first and last recorded samples included.
    pub keys: Vec<Key>,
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
    fitter::fit(recorded, options)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geodesic::{distance, PAPER_RHO};
    use crate::lens::scalar_catmull_rom;
    use crate::spline::CatmullRom;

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

    fn samples(keys: &[Key]) -> Vec<usize> {
        keys.iter().map(|k| k.sample).collect()
    }

    /// Deviations of the spline through `keys`, evaluated independently of the fitter (full spline, pointwise).
    fn check(recorded: &[RecordedCamera], keys: &[Key]) -> f64 {
        let cams: Vec<Camera> = keys.iter().map(|k| recorded[k.sample].at_depth(k.depth)).collect();
        let knots: Vec<f64> = keys.iter().map(|k| recorded[k.sample].time).collect();
        let lenses: Vec<f64> = keys.iter().map(|k| recorded[k.sample].lens).collect();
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
            assert_eq!(fit.keys.first().map(|k| k.sample), Some(0));
            assert_eq!(fit.keys.last().map(|k| k.sample), Some(rec.len() - 1));
            assert!(fit.keys.windows(2).all(|w| w[0].sample < w[1].sample));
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
        assert_eq!(samples(&fit.keys), source, "the keyframes of a 5-key path");
        assert!(fit.worst().1 < 1e-9, "worst {}", fit.worst().1);
    }

    #[test]
    fn finds_the_keyframes_and_pois_of_a_spline_recording_whose_pois_are_unknown() {
        let rec = orbit(451, 1.0);
        let source: Vec<usize> = vec![0, 120, 240, 330, 450];
        let cams: Vec<Camera> = source.iter().map(|&k| rec[k].camera).collect();
        let knots: Vec<f64> = source.iter().map(|&k| rec[k].time).collect();
        let spline = CatmullRom::new(&cams, &knots, PAPER_RHO);
        // The same images, with POIs at a smoothly varying wrong depth (as a raycast would give).
        let replay: Vec<RecordedCamera> = rec
            .iter()
            .map(|r| {
                let exact = RecordedCamera::from_camera(r.time, spline.at(r.time), 0.7, ASPECT);
                RecordedCamera { camera: exact.at_depth(1.5 + 0.4 * (0.7 * r.time).sin()), ..exact }
            })
            .collect();
        let fit = fit_keyframes(&replay, options(DEFAULT_TOLERANCE));
        assert_eq!(samples(&fit.keys), source, "the keyframes of a 5-key path");
        assert!(fit.worst().1 < 1e-9, "worst {}", fit.worst().1);
    }

    #[test]
    fn is_scale_invariant() {
        let small = fit_keyframes(&orbit(300, 1e-9), options(DEFAULT_TOLERANCE));
        let large = fit_keyframes(&orbit(300, 1e12), options(DEFAULT_TOLERANCE));
        assert_eq!(samples(&small.keys), samples(&large.keys));
    }

    #[test]
    fn no_interior_key_can_be_removed() {
        let rec = orbit(301, 1.0);
        let fit = fit_keyframes(&rec, options(1e-3));
        for p in 1..fit.keys.len() - 1 {
            let mut fewer = fit.keys.clone();
            fewer.remove(p);
            assert!(check(&rec, &fewer) > 1e-3, "key {} (sample {}) is redundant", p, fit.keys[p].sample);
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
        assert_eq!(samples(&fit.keys), vec![0, 49]);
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
