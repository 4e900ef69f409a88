//! The fit handle of the wasm boundary (keyframe fitting, `optflowcam_core::fit_keyframes`):
//! a recording validated once, then fitted or compared, in the shape of the path handle.
//!
//! Layouts (mirrored in `web/headless/core/fit.ts`):
//! * recorded cameras in: [`RECORDED_STRIDE`] = 11 — time (s), POI xyz, eye offset xyz
//!   (`eye − POI`), up xyz, vertical FOV (rad);
//! * fit out: a header of [`FIT_HEADER`] = 4 numbers — keyframe count `K`, worst deviation,
//!   index of the worst sample, gaps left — then the `K` sample indices of the keyframes,
//!   then their `K` depths (the keyframe's POI is `depth` times as far from the eye as the
//!   recorded one, on the same ray), then one deviation per recorded camera (metric units).
//!
//! Worked example: with `n` cameras, keyframe `j` is recorded camera `out[4 + j]` with its
//! POI at `eye − out[4 + K + j]·offset`, and camera `i`'s deviation is `out[4 + 2K + i]`.
//!
//! Errors are the crate's one [`Failure`]; a bad recorded camera is named like a keyframe
//! (`{0}` in the template, its 0-based index in `keys`).

use crate::{err, Failure};
use glam::DVec3;
use optflowcam_core::input::{check_settings, MAX_SAMPLES};
use optflowcam_core::{deviation, fit_keyframes, FitOptions, RecordedCamera, UserError};
use wasm_bindgen::prelude::*;

/// `f64`s per recorded camera.
pub const RECORDED_STRIDE: usize = 11;
/// `f64`s before the keyframe indices in a fit result.
pub const FIT_HEADER: usize = 4;
/// Sine of the angle between up and the view below which the roll is undefined.
const UP_PARALLEL_SINE: f64 = 1e-9;

/// Reads and checks recorded cameras (named `recorded camera {0}`, numbered from 1 in messages).
///
/// # Errors
/// A failure naming the camera and the problem.
pub fn parse_recorded(flat: &[f64], aspect: f64) -> Result<Vec<RecordedCamera>, UserError> {
    if flat.len() % RECORDED_STRIDE != 0 {
        return Err(UserError::new(format!(
            "recorded camera data has {} numbers, not a multiple of {RECORDED_STRIDE} (time, POI xyz, eye offset xyz, up xyz, FOV)",
            flat.len()
        )));
    }
    let n = flat.len() / RECORDED_STRIDE;
    if n < 2 {
        return Err(UserError::new(format!("a recording needs at least 2 cameras, got {n}")));
    }
    if n > MAX_SAMPLES {
        return Err(UserError::new(format!("too many recorded cameras: {n} (at most {MAX_SAMPLES})")));
    }
    let mut out: Vec<RecordedCamera> = Vec::with_capacity(n);
    for (i, c) in flat.chunks_exact(RECORDED_STRIDE).enumerate() {
        let camera = |problem: String| UserError::about(&[i], format!("recorded camera {{0}}: {problem}"));
        if let Some(bad) = c.iter().position(|v| !v.is_finite()) {
            let field = ["time", "POI", "POI", "POI", "eye offset", "eye offset", "eye offset", "up", "up", "up", "FOV"][bad];
            return Err(camera(format!("{field} is not a finite number")));
        }
        let (time, poi) = (c[0], DVec3::new(c[1], c[2], c[3]));
        let (offset, up, vfov) = (DVec3::new(c[4], c[5], c[6]), DVec3::new(c[7], c[8], c[9]), c[10]);
        if !(offset.length() > 0.0 && offset.length().is_finite()) {
            return Err(camera("the eye is at the POI".to_owned()));
        }
        if !(up.length() > 0.0) || up.cross(offset).length() <= UP_PARALLEL_SINE * up.length() * offset.length() {
            return Err(camera("the up vector is zero or parallel to the view direction".to_owned()));
        }
        if !(vfov > 0.0 && vfov < std::f64::consts::PI) {
            return Err(camera(format!("FOV {vfov} rad is outside (0, π)")));
        }
        if let Some(prev) = out.last() {
            if time <= prev.time {
                return Err(camera(format!("time {time} s is not after the previous {} s", prev.time)));
            }
        }
        out.push(RecordedCamera::new(time, poi, offset, up, vfov, aspect));
    }
    Ok(out)
}

/// A recording held by the core: validated once, then fitted or compared.
#[wasm_bindgen]
pub struct FitHandle {
    cameras: Vec<RecordedCamera>,
    rho: f64,
    aspect: f64,
}

#[wasm_bindgen]
impl FitHandle {
    /// Validates the recorded cameras (module layout) and the settings.
    ///
    /// # Errors
    /// Invalid settings, or the recorded camera and its problem.
    #[wasm_bindgen(constructor)]
    pub fn new(recorded: &[f64], rho: f64, aspect: f64) -> Result<FitHandle, Failure> {
        check_settings(rho, aspect)?;
        Ok(Self { cameras: parse_recorded(recorded, aspect)?, rho, aspect })
    }

    /// Number of recorded cameras.
    #[wasm_bindgen(getter)]
    #[must_use]
    pub fn camera_count(&self) -> u32 {
        self.cameras.len() as u32
    }

    /// Fits keyframes to the recording (see `optflowcam_core::fit_keyframes`; module docs for the layout).
    ///
    /// # Errors
    /// A tolerance that is not a positive number, `max_keys < 2`.
    pub fn fit(&self, tolerance: f64, max_keys: u32) -> Result<Vec<f64>, Failure> {
        if !(tolerance.is_finite() && tolerance > 0.0) {
            return Err(err(format!("the tolerance must be a positive number, got {tolerance}")));
        }
        if max_keys < 2 {
            return Err(err(format!("at least 2 keyframes are needed, got a limit of {max_keys}")));
        }
        let result = fit_keyframes(&self.cameras, FitOptions { tolerance, max_keys: max_keys as usize, rho: self.rho });
        let (worst_index, worst) = result.worst();
        let mut out = Vec::with_capacity(FIT_HEADER + 2 * result.keys.len() + result.deviations.len());
        out.extend_from_slice(&[result.keys.len() as f64, worst, worst_index as f64, result.gaps as f64]);
        out.extend(result.keys.iter().map(|k| k.sample as f64));
        out.extend(result.keys.iter().map(|k| k.depth));
        out.extend_from_slice(&result.deviations);
        Ok(out)
    }

    /// The deviation (metric units, as the fit measures it) of each recorded camera from the
    /// same camera of `other` (the recorded layout, as many cameras).
    ///
    /// # Errors
    /// Invalid cameras in `other`, or a different count.
    pub fn deviations_from(&self, other: &[f64]) -> Result<Vec<f64>, Failure> {
        let numbers = self.cameras.len() * RECORDED_STRIDE;
        if other.len() != numbers {
            return Err(err(format!("the two camera lists differ in length ({numbers} and {} numbers)", other.len())));
        }
        let other = parse_recorded(other, self.aspect)?;
        Ok(self.cameras.iter().zip(&other).map(|(x, y)| deviation(&x.camera, x.lens, y, self.rho)).collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use optflowcam_core::focal_from_vfov;

    fn camera(t: f64) -> [f64; RECORDED_STRIDE] {
        [t, 0.0, 0.0, 0.0, 0.0, 1.0, 5.0, 0.0, 1.0, 0.0, 0.8]
    }

    fn problem(flat: &[f64]) -> UserError {
        parse_recorded(flat, 1.5).unwrap_err()
    }

    #[test]
    fn names_the_camera_and_the_problem() {
        let flat = |cams: &[[f64; RECORDED_STRIDE]]| cams.iter().flatten().copied().collect::<Vec<f64>>();
        assert_eq!(parse_recorded(&flat(&[camera(0.0), camera(1.0)]), 1.5).unwrap().len(), 2);
        let mut bad = camera(1.0);
        bad[5] = f64::NAN;
        let nan = problem(&flat(&[camera(0.0), bad]));
        assert_eq!(nan.to_string(), "recorded camera 2: eye offset is not a finite number");
        assert_eq!((nan.template(), nan.keys()), ("recorded camera {0}: eye offset is not a finite number", &[1][..]));
        let mut still = camera(1.0);
        still[4..7].copy_from_slice(&[0.0, 0.0, 0.0]);
        assert!(problem(&flat(&[camera(0.0), still])).to_string().contains("eye is at the POI"));
        let mut parallel = camera(1.0);
        parallel[7..10].copy_from_slice(&[0.0, 2.0, 10.0]);
        assert!(problem(&flat(&[camera(0.0), parallel])).to_string().contains("parallel"));
        assert!(problem(&flat(&[camera(1.0), camera(1.0)])).to_string().contains("not after"));
        assert!(problem(&flat(&[camera(0.0)])).to_string().contains("at least 2"));
        assert!(problem(&[1.0; 5]).to_string().contains("multiple of 11"));
        // A tiny offset far from the origin is a valid camera.
        let mut far = camera(1.0);
        far[1..7].copy_from_slice(&[1e16, 0.0, 0.0, 0.0, 0.0, 1e-9]);
        assert!(parse_recorded(&flat(&[camera(0.0), far]), 1.5).is_ok());
    }

    #[test]
    fn the_focal_factor_follows_the_aspect() {
        let cams = parse_recorded(&[camera(0.0), camera(1.0)].concat(), 2.0).unwrap();
        let f = focal_from_vfov(0.8, 2.0);
        assert!((cams[0].camera.s * f - 5.0f64.hypot(1.0)).abs() < 1e-12);
    }
}
