//! The wasm-bindgen API of `optflowcam-core`: one shape for every call — a handle built
//! from the caller's data ([`PathHandle`] for a camera path, [`FitHandle`] for a recording),
//! queried, then freed by the caller; flat `Float64Array`s in and out; one structured
//! [`Failure`]; one [`layout`] check. The facade (web/headless/core) turns the editor's
//! one-shot calls into build → query → free.
//!
//! Layouts (documented once, mirrored in `web/headless/core/layout.ts` and `fit.ts`):
//! * keyframes in: [`KEY_STRIDE`] = 11 — time, POI xyz, eye offset xyz (`eye − POI`), up xyz, vertical FOV (rad);
//! * samples out: [`SAMPLE_STRIDE`] = 13 — time, eye xyz, POI xyz, three.js quaternion xyzw, s, vertical FOV;
//! * gaps out: [`GAP_STRIDE`] = 5 — time, segment, level (0 B0, 1 B1, 2 C), eye jump, rotation jump (rad);
//! * paper cameras (`*_msr`, the `test-exports` feature only): [`MSR_STRIDE`] = 13 — m xyz, s, R row-major (9);
//! * recorded cameras and fit results: [`RECORDED_STRIDE`], [`FIT_HEADER`] (see `fit.rs`).
//!
//! Worked example: sample `i`'s eye is `out[13·i + 1 .. 13·i + 4]`.
//!
//! Every function validates its input and throws a [`Failure`] (a message
//! template and the keyframes — or recorded cameras — it names, see [`UserError`])
//! instead of panicking (a panic would poison the module). Every number returned is
//! finite (`optflowcam_core::limits`).

mod fit;
mod path;
mod shots;
#[cfg(feature = "test-exports")]
mod reference;

pub use fit::{parse_recorded, FitHandle, FIT_HEADER, RECORDED_STRIDE};
pub use path::PathHandle;
pub use shots::{orbit_keyframes, ORBIT_SPEC_LEN};

use optflowcam_core::input::{check_settings, parse_keys, KEY_STRIDE, MAX_SAMPLES, VALIDATION_LIMITS};
use optflowcam_core::{parametrized_knots, repair_spline_gaps, speed_of_samples, CameraPath, Gap, Method, UserError, UserKey, SAMPLE_STRIDE};
use wasm_bindgen::prelude::*;

/// `f64`s per gap record.
pub const GAP_STRIDE: usize = 5;
/// `f64`s per paper camera `(m, s, R)`.
pub const MSR_STRIDE: usize = 13;

/// `[KEY_STRIDE, SAMPLE_STRIDE, GAP_STRIDE, MSR_STRIDE, RECORDED_STRIDE, FIT_HEADER]`, so the
/// facade can check in one comparison that it reads the module as it was built.
#[wasm_bindgen]
#[must_use]
pub fn layout() -> Vec<u32> {
    [KEY_STRIDE, SAMPLE_STRIDE, GAP_STRIDE, MSR_STRIDE, RECORDED_STRIDE, FIT_HEADER].iter().map(|&v| v as u32).collect()
}

/// What every function throws: a problem with the caller's data.
///
/// `template` is the sentence with `{0}`, `{1}`, … where the keyframes (for a
/// recording: the recorded cameras) of `keys` (0-based, time order) go; `message`
/// is it with them numbered from 1. The facade reads all three and frees the object.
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

/// The validation limits the core applies (`optflowcam_core::input::VALIDATION_LIMITS`:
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

/// The path through `keys`, closed over `closing` seconds when `closing > 0` (0: open;
/// `CameraPath::closed`: the last keyframe joined back to the first).
pub(crate) fn path_closed_from(keys: &[f64], method: u32, rho: f64, aspect: f64, closing: f64) -> Result<(Vec<UserKey>, CameraPath), Failure> {
    check_settings(rho, aspect)?;
    let method = Method::from_code(method).ok_or_else(|| err(format!("unknown interpolation method code {method}")))?;
    if !(closing.is_finite() && closing >= 0.0) {
        return Err(err(format!("the loop's closing segment must last a finite number of seconds ≥ 0 (0: an open path), got {closing}")));
    }
    let user = parse_keys(keys, 2)?;
    let path = if closing > 0.0 { CameraPath::closed(&user, method, rho, aspect, closing) } else { CameraPath::new(&user, method, rho, aspect) };
    Ok((user, path))
}

/// Sample times must be finite and at most `MAX_SAMPLES`.
pub(crate) fn check_times(times: &[f64]) -> Result<(), Failure> {
    if times.len() > MAX_SAMPLES {
        return Err(err(format!("too many samples requested: {} (at most {MAX_SAMPLES})", times.len())));
    }
    if times.iter().any(|t| !t.is_finite()) {
        return Err(err("sample times must be finite numbers"));
    }
    Ok(())
}

/// Times `first..=last` of `count` equally spaced from the first to the last
/// keyframe time (a closed path: to the loop end; both exact).
pub(crate) fn uniform_times(path: &CameraPath, count: usize, first: usize, last: usize) -> Vec<f64> {
    let (start, end) = path.time_span();
    let step = (end - start) / (count - 1) as f64;
    (first..=last).map(|i| if i + 1 == count { end } else { start + step * i as f64 }).collect()
}

/// New keyframe times with spacing `∝ dist^alpha` (0 uniform, ½ centripetal,
/// 1 chordal), keeping the first and last times. A closed path spaces its closing
/// segment too and keeps the loop end: one more time, the loop end.
pub(crate) fn redistributed(path: &CameraPath, alpha: f64) -> Result<Vec<f64>, Failure> {
    if !(alpha.is_finite() && (0.0..=1.0).contains(&alpha)) {
        return Err(err(format!("parametrization exponent must be in [0, 1], got {alpha}")));
    }
    let (first, last) = path.time_span();
    parametrized_knots(path.key_cameras(), alpha, first, last, path.settings().1).map_err(|e| UserError::from(&e).into())
}

pub(crate) fn push_gap(out: &mut Vec<f64>, gap: &Gap, path: &CameraPath) {
    let f = path.at(gap.time).f;
    let eye_jump = (gap.before.eye(f) - gap.after.eye(f)).length();
    out.extend_from_slice(&[gap.time, gap.segment as f64, f64::from(gap.level.code()), eye_jump, gap.rotation_jump()]);
}

/// The repair of `path`'s gaps (an OptFlowCam path) by inserting keyframes. Layout:
/// `[passes, inserted count N, remaining count M]`, then N records of
/// `KEY_STRIDE + GAP_STRIDE` (the new keyframe, then the gap it repairs), then
/// M gap records still present.
pub(crate) fn repair_output(path: &CameraPath) -> Result<Vec<f64>, Failure> {
    // The spline as built: a closed one repairs its closing segment too.
    let spline = path.spline().ok_or_else(|| err("gaps exist only on OptFlowCam paths"))?;
    let repair = repair_spline_gaps(spline.clone())?;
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

/// Image-flow speed (Eq. 22) per sample of a `PathHandle::sample_at` result.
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
