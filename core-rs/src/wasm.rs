//! The wasm-bindgen API: one call per path, flat `Float64Array`s in and out.
//!
//! Layouts (documented once, mirrored in `web/headless/core/layout.ts`):
//! * keyframes in: [`KEY_STRIDE`] = 11 — time, POI xyz, eye offset xyz (`eye − POI`), up xyz, vertical FOV (rad);
//! * samples out: [`SAMPLE_STRIDE`] = 13 — time, eye xyz, POI xyz, three.js quaternion xyzw, s, vertical FOV;
//! * gaps out: [`GAP_STRIDE`] = 5 — time, segment, level (0 B0, 1 B1, 2 C), eye jump, rotation jump (rad);
//! * paper cameras (`*_msr`): [`MSR_STRIDE`] = 13 — m xyz, s, R row-major (9).
//!
//! Worked example: sample `i`'s eye is `out[13·i + 1 .. 13·i + 4]`.
//!
//! Every function validates its input and throws a [`Failure`] (a message
//! template and the keyframes it names, see [`UserError`]) instead of
//! panicking (a panic would poison the module). Every number returned is
//! finite (`crate::limits`).

use crate::camera::Camera;
use crate::gaps::{find_gaps as find_spline_gaps, repair_gaps, Gap};
use crate::geodesic::Geodesic;
use crate::input::{check_settings, parse_keys, KEY_STRIDE, MAX_SAMPLES, VALIDATION_LIMITS};
use crate::limits::out_of_range;
use crate::user_error::UserError;
use crate::knots::parametrized_knots;
use crate::path::{CameraPath, Method, UserKey, SAMPLE_STRIDE};
use crate::spline::CatmullRom;
use crate::speed::speed_of_samples;
use glam::{DMat3, DVec3};
use wasm_bindgen::prelude::*;

/// `f64`s per gap record.
pub const GAP_STRIDE: usize = 5;
/// `f64`s per paper camera `(m, s, R)`.
pub const MSR_STRIDE: usize = 13;

/// `[KEY_STRIDE, SAMPLE_STRIDE, GAP_STRIDE, MSR_STRIDE]`, so the facade can check it matches.
#[wasm_bindgen]
#[must_use]
pub fn layout() -> Vec<u32> {
    [KEY_STRIDE, SAMPLE_STRIDE, GAP_STRIDE, MSR_STRIDE].iter().map(|&v| v as u32).collect()
}

/// What every function throws: a problem with the caller's data.
///
/// `template` is the sentence with `{0}`, `{1}`, … where the keyframes of
/// `keys` (0-based, time order) go; `message` is it with keyframes numbered
/// from 1. The facade reads all three and frees the object.
#[wasm_bindgen]
pub struct Failure {
    error: UserError,
}

#[wasm_bindgen]
impl Failure {
    #[wasm_bindgen(getter)]
    #[must_use]
    pub fn template(&self) -> String {
        self.error.template().to_owned()
    }

    #[wasm_bindgen(getter)]
    #[must_use]
    pub fn keys(&self) -> Vec<u32> {
        self.error.keys().iter().map(|&k| k as u32).collect()
    }

    #[wasm_bindgen(getter)]
    #[must_use]
    pub fn message(&self) -> String {
        self.error.to_string()
    }
}

impl From<UserError> for Failure {
    fn from(error: UserError) -> Self {
        Self { error }
    }
}

/// The validation limits the core applies (`crate::input::VALIDATION_LIMITS`:
/// max keyframes, max time, FOV min/max in degrees, max |coordinate|, same-point
/// relative tolerance, min vector length, up-parallel sine), so the editor's
/// tests can check they are the document's.
#[wasm_bindgen]
#[must_use]
pub fn validation_limits() -> Vec<f64> {
    VALIDATION_LIMITS.to_vec()
}

pub(crate) fn err(message: impl Into<String>) -> Failure {
    UserError::new(message).into()
}

pub(crate) fn path_from(keys: &[f64], method: u32, rho: f64, aspect: f64) -> Result<(Vec<UserKey>, CameraPath), Failure> {
    check_settings(rho, aspect)?;
    let method = Method::from_code(method).ok_or_else(|| err(format!("unknown interpolation method code {method}")))?;
    let user = parse_keys(keys, 2)?;
    let path = CameraPath::new(&user, method, rho, aspect);
    Ok((user, path))
}

/// Samples the path at the given times (seconds). See the module docs for layouts.
///
/// # Errors
/// Invalid keyframes or settings, non-finite times, too many samples.
#[wasm_bindgen]
pub fn sample_path(keys: &[f64], method: u32, rho: f64, aspect: f64, times: &[f64]) -> Result<Vec<f64>, Failure> {
    check_times(times)?;
    let (_, path) = path_from(keys, method, rho, aspect)?;
    let mut out = Vec::new();
    path.sample_into(times, &mut out)?;
    Ok(out)
}

/// Sample times must be finite and at most [`MAX_SAMPLES`].
pub(crate) fn check_times(times: &[f64]) -> Result<(), Failure> {
    if times.len() > MAX_SAMPLES {
        return Err(err(format!("too many samples requested: {} (at most {MAX_SAMPLES})", times.len())));
    }
    if times.iter().any(|t| !t.is_finite()) {
        return Err(err("sample times must be finite numbers"));
    }
    Ok(())
}

/// `count` samples equally spaced from the first to the last keyframe time, both included.
///
/// # Errors
/// As [`sample_path`]; `count` must be at least 2.
#[wasm_bindgen]
pub fn sample_uniform(keys: &[f64], method: u32, rho: f64, aspect: f64, count: u32) -> Result<Vec<f64>, Failure> {
    let count = count as usize;
    if !(2..=MAX_SAMPLES).contains(&count) {
        return Err(err(format!("sample count must be between 2 and {MAX_SAMPLES}, got {count}")));
    }
    let (_, path) = path_from(keys, method, rho, aspect)?;
    let mut out = Vec::with_capacity(count * SAMPLE_STRIDE);
    path.sample_into(&uniform_times(&path, count, 0, count - 1), &mut out)?;
    Ok(out)
}

/// Times `first..=last` of `count` equally spaced from the first to the last
/// keyframe time (both exact), as [`sample_uniform`] samples them.
pub(crate) fn uniform_times(path: &CameraPath, count: usize, first: usize, last: usize) -> Vec<f64> {
    let keys = path.user_keys();
    let (start, end) = (keys[0].time, keys[keys.len() - 1].time);
    let step = (end - start) / (count - 1) as f64;
    (first..=last).map(|i| if i + 1 == count { end } else { start + step * i as f64 }).collect()
}

/// New keyframe times with spacing `∝ dist^alpha` (0 uniform, ½ centripetal,
/// 1 chordal), keeping the first and last times.
///
/// # Errors
/// Invalid keyframes, or neighbours at distance 0 with `alpha > 0`.
#[wasm_bindgen]
pub fn redistribute_times(keys: &[f64], rho: f64, aspect: f64, alpha: f64) -> Result<Vec<f64>, Failure> {
    let (_, path) = path_from(keys, 0, rho, aspect)?;
    redistributed(&path, alpha)
}

/// [`redistribute_times`] for `path`.
pub(crate) fn redistributed(path: &CameraPath, alpha: f64) -> Result<Vec<f64>, Failure> {
    if !(alpha.is_finite() && (0.0..=1.0).contains(&alpha)) {
        return Err(err(format!("parametrization exponent must be in [0, 1], got {alpha}")));
    }
    let keys = path.user_keys();
    let (first, last) = (keys[0].time, keys[keys.len() - 1].time);
    parametrized_knots(path.key_cameras(), alpha, first, last, path.settings().1).map_err(|e| UserError::from(&e).into())
}

pub(crate) fn push_gap(out: &mut Vec<f64>, gap: &Gap, path: &CameraPath) {
    let f = path.at(gap.time).f;
    let eye_jump = (gap.before.eye(f) - gap.after.eye(f)).length();
    out.extend_from_slice(&[gap.time, gap.segment as f64, f64::from(gap.level.code()), eye_jump, gap.rotation_jump()]);
}

/// The gaps of the OptFlowCam spline through the keyframes ([`GAP_STRIDE`] per gap).
///
/// # Errors
/// Invalid keyframes or settings.
#[wasm_bindgen]
pub fn find_gaps(keys: &[f64], rho: f64, aspect: f64) -> Result<Vec<f64>, Failure> {
    let (_, path) = path_from(keys, 0, rho, aspect)?;
    let mut out = Vec::new();
    if let Some(spline) = path.spline() {
        for gap in find_spline_gaps(spline)? {
            push_gap(&mut out, &gap, &path);
        }
    }
    Ok(out)
}

/// Repairs the gaps by inserting keyframes. Layout:
/// `[passes, inserted count N, remaining count M]`, then N records of
/// `KEY_STRIDE + GAP_STRIDE` (the new keyframe, then the gap it repairs), then
/// M gap records still present.
///
/// # Errors
/// Invalid keyframes or settings.
#[wasm_bindgen]
pub fn fix_gaps(keys: &[f64], rho: f64, aspect: f64) -> Result<Vec<f64>, Failure> {
    let (_, path) = path_from(keys, 0, rho, aspect)?;
    repair_output(&path)
}

/// [`fix_gaps`]'s result for `path` (an OptFlowCam path).
pub(crate) fn repair_output(path: &CameraPath) -> Result<Vec<f64>, Failure> {
    let knots: Vec<f64> = path.user_keys().iter().map(|k| k.time).collect();
    let rho = path.settings().1;
    let repair = repair_gaps(path.key_cameras(), &knots, rho)?;
    let mut out = vec![repair.passes as f64, repair.inserted.len() as f64, repair.remaining.len() as f64];
    for ins in &repair.inserted {
        let vfov = path.vfov_at(ins.time);
        let f = path.at(ins.time).f;
        // −f·s·a directly, not eye − m: full precision at any zoom.
        let offset = ins.camera.eye_offset(f);
        let (poi, up) = (ins.camera.m, ins.camera.up());
        out.extend_from_slice(&[ins.time, poi.x, poi.y, poi.z, offset.x, offset.y, offset.z, up.x, up.y, up.z, vfov]);
        push_gap(&mut out, &ins.gap, path);
    }
    for gap in &repair.remaining {
        push_gap(&mut out, gap, path);
    }
    Ok(out)
}

/// Image-flow speed (Eq. 22) per sample of a [`sample_path`] result.
///
/// # Errors
/// A length that is not a whole number of samples.
#[wasm_bindgen]
pub fn image_flow_speed(samples: &[f64]) -> Result<Vec<f64>, Failure> {
    if samples.len() % SAMPLE_STRIDE != 0 {
        return Err(err(format!("sample data length {} is not a multiple of {SAMPLE_STRIDE}", samples.len())));
    }
    Ok(speed_of_samples(samples))
}

fn msr_cameras(flat: &[f64]) -> Result<Vec<Camera>, Failure> {
    if flat.len() % MSR_STRIDE != 0 || flat.iter().any(|v| !v.is_finite()) {
        return Err(err("cameras must be finite numbers, 13 per camera (m xyz, s, R row-major)"));
    }
    flat.chunks_exact(MSR_STRIDE)
        .enumerate()
        .map(|(i, c)| {
            let r = DMat3::from_cols(
                DVec3::new(c[4], c[7], c[10]),
                DVec3::new(c[5], c[8], c[11]),
                DVec3::new(c[6], c[9], c[12]),
            );
            if !(c[3] >= f64::MIN_POSITIVE) {
                return Err(err(format!("camera {}: s must be positive, got {}", i + 1, c[3])));
            }
            if crate::camera::rotation_error(&r) > 1e-6 {
                return Err(err(format!("camera {}: R is not a rotation matrix", i + 1)));
            }
            Ok(Camera::from_msr(DVec3::new(c[0], c[1], c[2]), c[3], r))
        })
        .collect()
}

fn push_msr(out: &mut Vec<f64>, c: &Camera) {
    let r = c.rotation();
    out.extend_from_slice(&[c.m.x, c.m.y, c.m.z, c.s]);
    for row in 0..3 {
        out.extend_from_slice(&[r.col(0)[row], r.col(1)[row], r.col(2)[row]]);
    }
}

/// The geodesic Catmull-Rom spline on paper cameras (for reference-vector tests).
///
/// # Errors
/// Bad cameras, fewer than 2, or knots that do not strictly increase.
#[wasm_bindgen]
pub fn spline_msr(knots: &[f64], cameras: &[f64], times: &[f64], rho: f64) -> Result<Vec<f64>, Failure> {
    let cams = msr_cameras(cameras)?;
    if times.iter().any(|t| !t.is_finite()) {
        return Err(err("sample times must be finite numbers"));
    }
    if cams.len() < 2 || cams.len() != knots.len() {
        return Err(err("need at least 2 cameras and one knot per camera"));
    }
    if !knots.windows(2).all(|w| w[0] < w[1]) || knots.iter().any(|k| !k.is_finite()) {
        return Err(err("knots must be finite and strictly increasing"));
    }
    check_settings(rho, 1.0)?;
    let spline = CatmullRom::new(&cams, knots, rho);
    let mut out = Vec::with_capacity(times.len() * MSR_STRIDE);
    for &t in times {
        let c = spline.at(t);
        if !c.is_representable() {
            return Err(out_of_range(knots, spline.segment_of(t)).into());
        }
        push_msr(&mut out, &c);
    }
    Ok(out)
}

/// The geodesic between two paper cameras at parameters `ts` (for reference-vector tests).
///
/// # Errors
/// Bad cameras.
#[wasm_bindgen]
pub fn geodesic_msr(c0: &[f64], c1: &[f64], ts: &[f64], rho: f64) -> Result<Vec<f64>, Failure> {
    let (a, b) = (msr_cameras(c0)?, msr_cameras(c1)?);
    if a.len() != 1 || b.len() != 1 {
        return Err(err("geodesic_msr takes exactly one camera at each end"));
    }
    check_settings(rho, 1.0)?;
    let g = Geodesic::new(a[0], b[0], rho);
    let mut out = Vec::with_capacity(ts.len() * MSR_STRIDE + 1);
    out.push(g.distance());
    for &t in ts {
        let c = g.at(t);
        if !c.is_representable() {
            return Err(err(format!("the geodesic at parameter {t} leaves the range of numbers")));
        }
        push_msr(&mut out, &c);
    }
    Ok(out)
}
