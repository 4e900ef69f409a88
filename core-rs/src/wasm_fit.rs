//! The wasm-bindgen API of keyframe fitting (`crate::fit`), one call per recording.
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

use crate::fit::{deviation, fit_keyframes as fit, FitOptions, RecordedCamera};
use crate::input::{check_settings, MAX_SAMPLES};
use glam::DVec3;
use wasm_bindgen::prelude::*;

/// `f64`s per recorded camera.
pub const RECORDED_STRIDE: usize = 11;
/// `f64`s before the keyframe indices in a fit result.
pub const FIT_HEADER: usize = 4;
/// Sine of the angle between up and the view below which the roll is undefined.
const UP_PARALLEL_SINE: f64 = 1e-9;

/// `[RECORDED_STRIDE, FIT_HEADER]`, so the facade can check it matches.
#[wasm_bindgen]
#[must_use]
pub fn fit_layout() -> Vec<u32> {
    [RECORDED_STRIDE, FIT_HEADER].iter().map(|&v| v as u32).collect()
}

/// Reads and checks recorded cameras (numbered from 1 in messages).
///
/// # Errors
/// A message naming the camera and the problem.
pub fn parse_recorded(flat: &[f64], aspect: f64) -> Result<Vec<RecordedCamera>, String> {
    if flat.len() % RECORDED_STRIDE != 0 {
        return Err(format!(
            "recorded camera data has {} numbers, not a multiple of {RECORDED_STRIDE} (time, POI xyz, eye offset xyz, up xyz, FOV)",
            flat.len()
        ));
    }
    let n = flat.len() / RECORDED_STRIDE;
    if n < 2 {
        return Err(format!("a recording needs at least 2 cameras, got {n}"));
    }
    if n > MAX_SAMPLES {
        return Err(format!("too many recorded cameras: {n} (at most {MAX_SAMPLES})"));
    }
    let mut out: Vec<RecordedCamera> = Vec::with_capacity(n);
    for (i, c) in flat.chunks_exact(RECORDED_STRIDE).enumerate() {
        let no = i + 1;
        if let Some(bad) = c.iter().position(|v| !v.is_finite()) {
            let field = ["time", "POI", "POI", "POI", "eye offset", "eye offset", "eye offset", "up", "up", "up", "FOV"][bad];
            return Err(format!("recorded camera {no}: {field} is not a finite number"));
        }
        let (time, poi) = (c[0], DVec3::new(c[1], c[2], c[3]));
        let (offset, up, vfov) = (DVec3::new(c[4], c[5], c[6]), DVec3::new(c[7], c[8], c[9]), c[10]);
        if !(offset.length() > 0.0 && offset.length().is_finite()) {
            return Err(format!("recorded camera {no}: the eye is at the POI"));
        }
        if !(up.length() > 0.0) || up.cross(offset).length() <= UP_PARALLEL_SINE * up.length() * offset.length() {
            return Err(format!("recorded camera {no}: the up vector is zero or parallel to the view direction"));
        }
        if !(vfov > 0.0 && vfov < std::f64::consts::PI) {
            return Err(format!("recorded camera {no}: FOV {vfov} rad is outside (0, π)"));
        }
        if let Some(prev) = out.last() {
            if time <= prev.time {
                return Err(format!("recorded camera {no}: time {time} s is not after the previous {} s", prev.time));
            }
        }
        out.push(RecordedCamera::new(time, poi, offset, up, vfov, aspect));
    }
    Ok(out)
}

fn err(message: impl std::fmt::Display) -> JsError {
    JsError::new(&message.to_string())
}

/// Fits keyframes to a recording (see `crate::fit` and the module docs for the layouts).
///
/// # Errors
/// Invalid cameras or settings, a tolerance that is not a positive number, `max_keys < 2`.
#[wasm_bindgen]
pub fn fit_keyframes(recorded: &[f64], rho: f64, aspect: f64, tolerance: f64, max_keys: u32) -> Result<Vec<f64>, JsError> {
    check_settings(rho, aspect).map_err(err)?;
    if !(tolerance.is_finite() && tolerance > 0.0) {
        return Err(err(format!("the tolerance must be a positive number, got {tolerance}")));
    }
    if max_keys < 2 {
        return Err(err(format!("at least 2 keyframes are needed, got a limit of {max_keys}")));
    }
    let cameras = parse_recorded(recorded, aspect).map_err(err)?;
    let result = fit(&cameras, FitOptions { tolerance, max_keys: max_keys as usize, rho });
    let (worst_index, worst) = result.worst();
    let mut out = Vec::with_capacity(FIT_HEADER + 2 * result.keys.len() + result.deviations.len());
    out.extend_from_slice(&[result.keys.len() as f64, worst, worst_index as f64, result.gaps as f64]);
    out.extend(result.keys.iter().map(|k| k.sample as f64));
    out.extend(result.keys.iter().map(|k| k.depth));
    out.extend_from_slice(&result.deviations);
    Ok(out)
}

/// The deviation (`crate::fit`, metric units) of each camera of `a` from the same camera of `b`
/// (both in the recorded layout, same count).
///
/// # Errors
/// Invalid cameras or settings, different counts.
#[wasm_bindgen]
pub fn camera_deviations(a: &[f64], b: &[f64], rho: f64, aspect: f64) -> Result<Vec<f64>, JsError> {
    check_settings(rho, aspect).map_err(err)?;
    if a.len() != b.len() {
        return Err(err(format!("the two camera lists differ in length ({} and {} numbers)", a.len(), b.len())));
    }
    let (a, b) = (parse_recorded(a, aspect).map_err(err)?, parse_recorded(b, aspect).map_err(err)?);
    Ok(a.iter().zip(&b).map(|(x, y)| deviation(&x.camera, x.lens, y, rho)).collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::camera::focal_from_vfov;

    fn camera(t: f64) -> [f64; RECORDED_STRIDE] {
        [t, 0.0, 0.0, 0.0, 0.0, 1.0, 5.0, 0.0, 1.0, 0.0, 0.8]
    }

    #[test]
    fn names_the_camera_and_the_problem() {
        let flat = |cams: &[[f64; RECORDED_STRIDE]]| cams.iter().flatten().copied().collect::<Vec<f64>>();
        assert_eq!(parse_recorded(&flat(&[camera(0.0), camera(1.0)]), 1.5).unwrap().len(), 2);
        let mut bad = camera(1.0);
        bad[5] = f64::NAN;
        assert_eq!(parse_recorded(&flat(&[camera(0.0), bad]), 1.5).unwrap_err(), "recorded camera 2: eye offset is not a finite number");
        let mut still = camera(1.0);
        still[4..7].copy_from_slice(&[0.0, 0.0, 0.0]);
        assert!(parse_recorded(&flat(&[camera(0.0), still]), 1.5).unwrap_err().contains("eye is at the POI"));
        let mut parallel = camera(1.0);
        parallel[7..10].copy_from_slice(&[0.0, 2.0, 10.0]);
        assert!(parse_recorded(&flat(&[camera(0.0), parallel]), 1.5).unwrap_err().contains("parallel"));
        assert!(parse_recorded(&flat(&[camera(1.0), camera(1.0)]), 1.5).unwrap_err().contains("not after"));
        assert!(parse_recorded(&flat(&[camera(0.0)]), 1.5).unwrap_err().contains("at least 2"));
        assert!(parse_recorded(&[1.0; 5], 1.5).unwrap_err().contains("multiple of 11"));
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
