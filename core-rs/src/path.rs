//! A user's camera path: look-at keyframes at times, an interpolation method,
//! and the flat sample layout of the wasm boundary.
//!
//! Keyframes carry the POI, the eye's offset from it (`eye − POI`, so that
//! extreme zooms keep their precision), up and a vertical FOV; the document's
//! output aspect turns the FOV into `f` (see [`crate::camera`]). The FOV itself is
//! interpolated as `ln tan(vfov/2)` (zoom lenses change it multiplicatively):
//! with a scalar Barry–Goldman Catmull-Rom on the same knots for the spline
//! methods, piecewise linearly for the piecewise methods.
//!
//! # Closed paths
//!
//! [`CameraPath::closed`] joins the last keyframe back to the first over a
//! closing interval (seconds, the caller's: the document stores it). The
//! path then runs from the first keyframe time to the *loop end*, last time +
//! closing interval, where it is at the first keyframe again. OptFlowCam and
//! the FOV use the periodic spline (`crate::spline`, C¹ across the seam); the
//! piecewise methods and the Euclidean Catmull-Rom get the first keyframe
//! again at the loop end (continuous, not smooth there — they are the
//! comparison baselines). An edit of a closed path sets up the whole path again.
//!
//! # Sample layout ([`SAMPLE_STRIDE`] = 13 `f64` per sample)
//!
//! | offset | 0 | 1–3 | 4–6 | 7–10 | 11 | 12 |
//! |---|---|---|---|---|---|---|
//! | value | time | eye xyz | POI xyz | three.js camera quaternion xyzw | s | vertical FOV (rad) |

use crate::baselines::{linear_eye_poi, locate, transformation, EuclideanCatmullRom};
use crate::camera::{focal_from_vfov, Camera};
use crate::lens::{lens_of, scalar_catmull_rom_ends};
use crate::limits::out_of_range;
use crate::user_error::UserError;
use crate::spline::CatmullRom;
use glam::DVec3;

/// `f64`s per output sample.
pub const SAMPLE_STRIDE: usize = 13;

/// Interpolation method.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// The paper: geodesic Catmull-Rom in the simplified camera space.
    OptFlowCam,
    /// Piecewise linear eye and POI (Sec. 6, method 1).
    LinearEyePoi,
    /// Piecewise rotation geodesic with linear `m`, `s` (Sec. 6, method 2).
    Transformation,
    /// Centripetal Catmull-Rom on eye and POI points (three.js `CatmullRomCurve3`).
    EuclideanCatmullRom,
}

impl Method {
    /// The method of a wasm-boundary code: 0 OptFlowCam, 1 linear, 2 transformation, 3 Euclidean CR.
    #[must_use]
    pub fn from_code(code: u32) -> Option<Self> {
        Some(match code {
            0 => Self::OptFlowCam,
            1 => Self::LinearEyePoi,
            2 => Self::Transformation,
            3 => Self::EuclideanCatmullRom,
            _ => return None,
        })
    }
}

/// One keyframe as the user sets it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UserKey {
    /// Seconds.
    pub time: f64,
    /// Point of interest (`m`), world units.
    pub poi: DVec3,
    /// `eye − poi`, world units (never zero).
    pub offset: DVec3,
    /// Any vector not parallel to the view; sets the roll.
    pub up: DVec3,
    /// Vertical field of view, radians, in `(0, π)`.
    pub vfov: f64,
}

impl UserKey {
    /// A keyframe looking from `eye` at `poi` (the offset `eye − poi` is formed here).
    #[must_use]
    pub fn look_at(time: f64, eye: DVec3, poi: DVec3, up: DVec3, vfov: f64) -> Self {
        Self { time, poi, offset: eye - poi, up, vfov }
    }

    /// The eye point, `poi + offset`.
    #[must_use]
    pub fn eye(&self) -> DVec3 {
        self.poi + self.offset
    }
}

/// A sampled camera in user terms.
#[derive(Clone, Copy, Debug)]
pub struct PathPoint {
    pub camera: Camera,
    pub f: f64,
    pub vfov: f64,
}

/// A camera path ready to be sampled, and edited in place: replacing,
/// inserting or removing one keyframe sets up again only the segments whose
/// pyramid uses it (four for the splines) and says which ([`Change`]).
#[derive(Clone, Debug)]
pub struct CameraPath {
    method: Method,
    aspect: f64,
    rho: f64,
    user: Vec<UserKey>,
    knots: Vec<f64>,
    keys: Vec<Camera>,
    key_f: Vec<f64>,
    /// `ln tan(vfov/2)` per keyframe.
    lens: Vec<f64>,
    spline: Option<CatmullRom>,
    euclidean: Option<EuclideanCatmullRom>,
    /// The FOV when every keyframe has the same (the common case, no per-sample work).
    constant_vfov: Option<f64>,
    /// A closed path's closing interval (seconds); `knots`, `keys`, `key_f`
    /// and `lens` then end with the first keyframe again at the loop end.
    closing: Option<f64>,
}

impl CameraPath {
    /// Preconditions (validated in `crate::input`): ≥ 2 keys, strictly increasing
    /// times, `poi ≠ eye`, `up ∦ view`, `vfov ∈ (0, π)`, `aspect > 0`, `rho > 0`.
    #[must_use]
    pub fn new(keys: &[UserKey], method: Method, rho: f64, aspect: f64) -> Self {
        Self::build(keys, method, rho, aspect, None)
    }

    /// The closed path (module docs): as [`Self::new`], joined from the last
    /// keyframe back to the first over `closing` seconds (finite, > 0).
    #[must_use]
    pub fn closed(keys: &[UserKey], method: Method, rho: f64, aspect: f64, closing: f64) -> Self {
        debug_assert!(closing > 0.0 && closing.is_finite());
        Self::build(keys, method, rho, aspect, Some(closing))
    }

    fn build(keys: &[UserKey], method: Method, rho: f64, aspect: f64, closing: Option<f64>) -> Self {
        let mut knots: Vec<f64> = keys.iter().map(|k| k.time).collect();
        let mut key_f: Vec<f64> = keys.iter().map(|k| focal_from_vfov(k.vfov, aspect)).collect();
        let mut cams: Vec<Camera> =
            keys.iter().zip(&key_f).map(|(k, &f)| Camera::from_offset(k.poi, k.offset, k.up, f)).collect();
        let mut lens: Vec<f64> = keys.iter().map(|k| lens_of(k.vfov)).collect();
        let spline = (method == Method::OptFlowCam).then(|| match closing {
            Some(dt) => CatmullRom::closed(&cams, &knots, knots[knots.len() - 1] + dt, rho),
            None => CatmullRom::new(&cams, &knots, rho),
        });
        if let Some(dt) = closing {
            knots.push(knots[knots.len() - 1] + dt);
            cams.push(cams[0]);
            key_f.push(key_f[0]);
            lens.push(lens[0]);
        }
        let euclidean =
            (method == Method::EuclideanCatmullRom).then(|| EuclideanCatmullRom::new(&cams, &key_f, &knots));
        let constant_vfov = constant_vfov(keys);
        Self { method, aspect, rho, user: keys.to_vec(), knots, keys: cams, key_f, lens, spline, euclidean, constant_vfov, closing }
    }

    /// A closed path's closing interval, seconds (`None`: open).
    #[must_use]
    pub fn closing(&self) -> Option<f64> {
        self.closing
    }

    /// The knots: the keyframe times, and a closed path's loop end after them.
    #[must_use]
    pub fn knots(&self) -> &[f64] {
        &self.knots
    }

    /// The path's time span: first keyframe time to the last (open) or to the loop end (closed).
    #[must_use]
    pub fn time_span(&self) -> (f64, f64) {
        (self.knots[0], self.knots[self.knots.len() - 1])
    }

    /// A closed path after an edit of its keyframes: built again, everything changed.
    fn rebuilt_closed(&mut self, closing: f64) -> Change {
        *self = Self::closed(&self.user, self.method, self.rho, self.aspect, closing);
        let (start, end) = self.time_span();
        Change { start, end, segments: 0..=self.knots.len() - 2, everything: true }
    }

    /// The keyframes as given.
    #[must_use]
    pub fn user_keys(&self) -> &[UserKey] {
        &self.user
    }

    /// The interpolation method, zoom-out amount ρ and output aspect the path was built for.
    #[must_use]
    pub fn settings(&self) -> (Method, f64, f64) {
        (self.method, self.rho, self.aspect)
    }

    /// Replaces keyframe `i`; its time must stay strictly between its
    /// neighbours' (checked where user data enters).
    pub fn replace_key(&mut self, i: usize, key: UserKey) -> Change {
        if let Some(closing) = self.closing {
            self.user[i] = key;
            return self.rebuilt_closed(closing);
        }
        let (cam, f) = self.camera_of(&key);
        self.user[i] = key;
        self.knots[i] = key.time;
        self.keys[i] = cam;
        self.key_f[i] = f;
        self.lens[i] = lens_of(key.vfov);
        if let Some(e) = &mut self.euclidean {
            e.replace_key(i, &cam, f, key.time);
        }
        let segments = match &mut self.spline {
            Some(spline) => spline.replace_key(i, cam, key.time),
            None => self.segments_using(i),
        };
        self.changed(segments)
    }

    /// Inserts `key` as keyframe `i` (times must stay strictly increasing).
    pub fn insert_key(&mut self, i: usize, key: UserKey) -> Change {
        if let Some(closing) = self.closing {
            self.user.insert(i, key);
            return self.rebuilt_closed(closing);
        }
        let (cam, f) = self.camera_of(&key);
        self.user.insert(i, key);
        self.knots.insert(i, key.time);
        self.keys.insert(i, cam);
        self.key_f.insert(i, f);
        self.lens.insert(i, lens_of(key.vfov));
        if let Some(e) = &mut self.euclidean {
            e.insert_key(i, &cam, f, key.time);
        }
        let segments = match &mut self.spline {
            Some(spline) => spline.insert_key(i, cam, key.time),
            None => self.segments_using(i),
        };
        self.changed(segments)
    }

    /// Removes keyframe `i` (at least 3 keyframes).
    pub fn remove_key(&mut self, i: usize) -> Change {
        debug_assert!(self.user.len() >= 3);
        if let Some(closing) = self.closing {
            self.user.remove(i);
            return self.rebuilt_closed(closing);
        }
        self.user.remove(i);
        self.knots.remove(i);
        self.keys.remove(i);
        self.key_f.remove(i);
        self.lens.remove(i);
        if let Some(e) = &mut self.euclidean {
            e.remove_key(i);
        }
        let segments = match &mut self.spline {
            Some(spline) => spline.remove_key(i),
            None => i.saturating_sub(2)..=i.min(self.knots.len() - 2),
        };
        self.changed(segments)
    }

    fn camera_of(&self, key: &UserKey) -> (Camera, f64) {
        let f = focal_from_vfov(key.vfov, self.aspect);
        (Camera::from_offset(key.poi, key.offset, key.up, f), f)
    }

    /// Segments whose evaluation uses keyframe `i` (`i − 2 ..= i + 1`: the
    /// splines' four; a superset of the piecewise methods' two).
    fn segments_using(&self, i: usize) -> std::ops::RangeInclusive<usize> {
        i.saturating_sub(2)..=(i + 1).min(self.knots.len() - 2)
    }

    /// The change after an edit of `segments`: everything when the FOV stopped
    /// or started being constant (every sample's FOV is then computed another way).
    fn changed(&mut self, segments: std::ops::RangeInclusive<usize>) -> Change {
        let constant = constant_vfov(&self.user);
        let everything = constant != self.constant_vfov;
        self.constant_vfov = constant;
        let last = self.knots.len() - 2;
        let segments = if everything { 0..=last } else { segments };
        Change { start: self.knots[*segments.start()], end: self.knots[(*segments.end()).min(last) + 1], segments, everything }
    }

    /// The keyframe cameras in the paper's form (a closed path: the first again at the loop end).
    #[must_use]
    pub fn key_cameras(&self) -> &[Camera] {
        &self.keys
    }

    /// The OptFlowCam spline (only for [`Method::OptFlowCam`]).
    #[must_use]
    pub fn spline(&self) -> Option<&CatmullRom> {
        self.spline.as_ref()
    }

    /// The path at time `t` (seconds).
    #[must_use]
    pub fn at(&self, t: f64) -> PathPoint {
        let vfov = self.vfov_at(t);
        let f = focal_from_vfov(vfov, self.aspect);
        let camera = match self.method {
            Method::OptFlowCam => self.spline.as_ref().map_or(self.keys[0], |s| s.at(t)),
            Method::LinearEyePoi => linear_eye_poi(&self.keys, &self.key_f, &self.knots, t, f),
            Method::Transformation => transformation(&self.keys, &self.knots, t),
            Method::EuclideanCatmullRom => self.euclidean.as_ref().map_or(self.keys[0], |e| e.at(t, f)),
        };
        PathPoint { camera, f, vfov }
    }

    /// Appends one sample per time to `out` in the [`SAMPLE_STRIDE`] layout.
    ///
    /// # Errors
    /// Where the path leaves the range of `f64` (`crate::limits`): a message
    /// naming the keyframes; `out` then holds the samples before that time.
    pub fn sample_into(&self, times: &[f64], out: &mut Vec<f64>) -> Result<(), UserError> {
        out.reserve(times.len() * SAMPLE_STRIDE);
        self.sample_points(times, |t, camera, eye, vfov| {
            let q = camera.three_quaternion();
            let (m, s) = (camera.m, camera.s);
            out.extend_from_slice(&[t, eye.x, eye.y, eye.z, m.x, m.y, m.z, q.x, q.y, q.z, q.w, s, vfov]);
        })
    }

    /// Evaluates the path at `times`, handing `(time, camera, eye, vfov)` to
    /// `emit` in order. Sorted times take the spline's incremental stepping.
    ///
    /// # Errors
    /// At the first time where the path leaves the range of `f64` (its camera
    /// or eye not finite): `emit` has then seen the samples before it.
    pub fn sample_points(&self, times: &[f64], mut emit: impl FnMut(f64, Camera, DVec3, f64)) -> Result<(), UserError> {
        let mut failed_at = None;
        match (&self.spline, sorted(times)) {
            (Some(spline), true) => spline.sample_sorted(times, |t, camera| {
                let vfov = self.vfov_at(t);
                let f = if self.constant_vfov.is_some() { self.key_f[0] } else { focal_from_vfov(vfov, self.aspect) };
                deliver(&mut failed_at, &mut emit, t, camera, f, vfov);
            }),
            _ => {
                for &t in times {
                    let p = self.at(t);
                    deliver(&mut failed_at, &mut emit, t, p.camera, p.f, p.vfov);
                }
            }
        }
        match failed_at {
            None => Ok(()),
            Some(t) => Err(self.out_of_range_at(t)),
        }
    }

    /// The error for a sample at `t` that left the `f64` range.
    #[must_use]
    pub fn out_of_range_at(&self, t: f64) -> UserError {
        let segment = locate(&self.knots, t).0;
        out_of_range(&self.knots, segment)
    }

    /// Vertical FOV at `t`, from `ln tan(vfov/2)`.
    #[must_use]
    pub fn vfov_at(&self, t: f64) -> f64 {
        if let Some(vfov) = self.constant_vfov {
            return vfov;
        }
        let lens = match self.method {
            Method::OptFlowCam | Method::EuclideanCatmullRom => {
                scalar_catmull_rom_ends(&self.lens, &self.knots, t, self.closing.is_some() && self.method == Method::OptFlowCam)
            }
            Method::LinearEyePoi | Method::Transformation => {
                let (i, u) = locate(&self.knots, t);
                self.lens[i] + (self.lens[i + 1] - self.lens[i]) * u
            }
        };
        2.0 * lens.exp().atan()
    }
}

/// Hands a sample to `emit`, or records the first time whose camera or eye is
/// not finite (and hands nothing from then on).
#[inline(always)]
fn deliver(failed_at: &mut Option<f64>, emit: &mut impl FnMut(f64, Camera, DVec3, f64), t: f64, camera: Camera, f: f64, vfov: f64) {
    if failed_at.is_some() {
        return;
    }
    let eye = camera.eye(f);
    if camera.is_representable() && eye.is_finite() {
        emit(t, camera, eye, vfov);
    } else {
        *failed_at = Some(t);
    }
}

/// What an in-place edit changed: the path differs only on `[start, end]`
/// (seconds; the knots around `segments`, the segments set up again, indices
/// after the edit). `everything` when the whole path may differ.
#[derive(Clone, Debug, PartialEq)]
pub struct Change {
    pub start: f64,
    pub end: f64,
    pub segments: std::ops::RangeInclusive<usize>,
    pub everything: bool,
}

/// The FOV when every keyframe has the same.
fn constant_vfov(keys: &[UserKey]) -> Option<f64> {
    keys.iter().all(|k| k.vfov == keys[0].vfov).then_some(keys[0].vfov)
}

fn sorted(times: &[f64]) -> bool {
    times.windows(2).all(|w| w[0] <= w[1])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geodesic::PAPER_RHO;

    fn keys() -> Vec<UserKey> {
        let k = |time: f64, eye: [f64; 3], poi: [f64; 3], fov: f64| {
            UserKey::look_at(time, DVec3::from_array(eye), DVec3::from_array(poi), DVec3::Y, fov.to_radians())
        };
        vec![k(0.0, [0.0, 1.0, 5.0], [0.0, 0.0, 0.0], 50.0), k(2.0, [4.0, 2.0, 1.0], [3.0, 0.0, 0.0], 30.0), k(5.0, [1.0, 8.0, 9.0], [0.0, 0.0, 0.0], 60.0)]
    }

    #[test]
    fn every_method_hits_the_keyframes() {
        for code in 0..4 {
            let method = Method::from_code(code).unwrap();
            let path = CameraPath::new(&keys(), method, PAPER_RHO, 16.0 / 9.0);
            let mut out = Vec::new();
            path.sample_into(&[0.0, 2.0, 5.0], &mut out).unwrap();
            for (i, k) in keys().iter().enumerate() {
                let s = &out[i * SAMPLE_STRIDE..(i + 1) * SAMPLE_STRIDE];
                let eye = DVec3::new(s[1], s[2], s[3]);
                let poi = DVec3::new(s[4], s[5], s[6]);
                assert!((eye - k.eye()).length() < 1e-12, "{method:?} key {i}: eye {eye:?}");
                assert!((poi - k.poi).length() < 1e-12, "{method:?} key {i}: poi {poi:?}");
                assert!((s[12] - k.vfov).abs() < 1e-14, "{method:?} key {i}: fov");
            }
        }
    }

    #[test]
    fn constant_fov_stays_constant() {
        let mut k = keys();
        for key in &mut k {
            key.vfov = 0.7;
        }
        let path = CameraPath::new(&k, Method::OptFlowCam, PAPER_RHO, 1.5);
        for t in [0.3, 1.7, 4.2] {
            assert!((path.vfov_at(t) - 0.7).abs() < 1e-15);
        }
    }

    #[test]
    fn samples_look_from_the_eye_to_the_poi() {
        let path = CameraPath::new(&keys(), Method::OptFlowCam, PAPER_RHO, 16.0 / 9.0);
        let mut out = Vec::new();
        path.sample_into(&[0.7, 3.3], &mut out).unwrap();
        for s in out.chunks(SAMPLE_STRIDE) {
            let eye = DVec3::new(s[1], s[2], s[3]);
            let poi = DVec3::new(s[4], s[5], s[6]);
            let q = glam::DQuat::from_xyzw(s[7], s[8], s[9], s[10]);
            let forward = q * DVec3::NEG_Z;
            assert!((forward - (poi - eye).normalize()).length() < 1e-12);
        }
    }
}
