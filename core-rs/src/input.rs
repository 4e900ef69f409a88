//! Validation where user data enters the core (the wasm boundary).
//!
//! # Keyframe layout ([`KEY_STRIDE`] = 11 `f64` per keyframe)
//!
//! | offset | 0 | 1–3 | 4–6 | 7–9 | 10 |
//! |---|---|---|---|---|---|
//! | value | time (s) | POI xyz | eye offset xyz (`eye − POI`) | up xyz | vertical FOV (rad) |
//!
//! The eye is given relative to the POI so that the view direction and the
//! distance keep full relative precision at any zoom (issue 10: a camera
//! 1.4e-12 from a surface at |m| ≈ 1.2 kept 4 digits as an absolute eye).
//!
//! # One set of rules
//!
//! The limits below are the document's (`web/headless/model/schema.ts`: `LIMITS`,
//! `SAME_POINT_RELATIVE_TOLERANCE`, `MIN_VECTOR_LENGTH`,
//! `UP_PARALLEL_SINE_TOLERANCE`), so a keyframe the editor accepts is one the
//! core accepts and the other way round. [`VALIDATION_LIMITS`] exports them
//! across the boundary (the facade's tests compare), and both sides are tested
//! against one table of cases (`tests/validation-cases.json`). Every rule is
//! relative or about the range of `f64`, never in scene units: lengths are
//! taken after scaling by the largest component, so vectors of 1e-200 are fine.
//!
//! Keyframes are numbered from 1 in messages, as the editor lists them.

use crate::camera::unit_and_length;
use crate::path::UserKey;
use crate::user_error::UserError;
use glam::DVec3;

/// `f64`s per input keyframe.
pub const KEY_STRIDE: usize = 11;
/// Largest sample count one call produces (keeps a hostile request from exhausting memory).
pub const MAX_SAMPLES: usize = 4_000_000;
/// Largest keyframe count accepted (`LIMITS.maxKeyframes`).
pub const MAX_KEYS: usize = 1000;
/// Keyframe times lie in `[0, MAX_TIME]` seconds (`LIMITS.maxTime`).
pub const MAX_TIME: f64 = 1e6;
/// Vertical FOV range in degrees, inclusive (`LIMITS.fovMin`, `LIMITS.fovMax`); radians cross the boundary.
pub const FOV_MIN_DEG: f64 = 0.01;
pub const FOV_MAX_DEG: f64 = 179.0;
/// Largest |component| of the POI, the eye and up, scene units (`LIMITS.maxAbsCoordinate`).
pub const MAX_ABS_COORDINATE: f64 = 1e30;
/// The POI counts as at the eye when `|eye − poi| ≤` this × `max(|eye|, |poi|)`
/// (`SAME_POINT_RELATIVE_TOLERANCE`): relative, so it holds at every scale.
pub const SAME_POINT_RELATIVE: f64 = 1e-12;
/// Eye offsets and up vectors shorter than this count as zero (`MIN_VECTOR_LENGTH`):
/// `s = |offset|/f` must stay a normal `f64` for every allowed FOV and aspect.
pub const MIN_VECTOR_LENGTH: f64 = 1e-300;
/// Sine of the angle between up and the view at or below which the roll is
/// undefined (`UP_PARALLEL_SINE_TOLERANCE`).
pub const UP_PARALLEL_SINE: f64 = 1e-6;

/// The limits above in one array for the facade: `[MAX_KEYS, MAX_TIME,
/// FOV_MIN_DEG, FOV_MAX_DEG, MAX_ABS_COORDINATE, SAME_POINT_RELATIVE,
/// MIN_VECTOR_LENGTH, UP_PARALLEL_SINE]`.
pub const VALIDATION_LIMITS: [f64; 8] = [
    MAX_KEYS as f64,
    MAX_TIME,
    FOV_MIN_DEG,
    FOV_MAX_DEG,
    MAX_ABS_COORDINATE,
    SAME_POINT_RELATIVE,
    MIN_VECTOR_LENGTH,
    UP_PARALLEL_SINE,
];

/// Radians per degree, as the facade converts (`fov · (π/180)`), so the FOV
/// limits compare equal on both sides to the last bit.
const DEG: f64 = std::f64::consts::PI / 180.0;
/// The eye is `poi + offset`, which may differ from the document's eye by an
/// ulp; the coordinate limit allows that rounding.
const EYE_ROUNDING: f64 = 4.0 * f64::EPSILON;

/// Reads and checks a flat keyframe array; `min_keys` is 2 for a path.
///
/// # Errors
/// A message naming the keyframe and the problem.
pub fn parse_keys(flat: &[f64], min_keys: usize) -> Result<Vec<UserKey>, UserError> {
    if flat.len() % KEY_STRIDE != 0 {
        return Err(UserError::new(format!(
            "keyframe data has {} numbers, not a multiple of {KEY_STRIDE} (time, POI xyz, eye offset xyz, up xyz, FOV)",
            flat.len()
        )));
    }
    let n = flat.len() / KEY_STRIDE;
    if n < min_keys {
        return Err(UserError::new(format!("a path needs at least {min_keys} keyframes, got {n}")));
    }
    if n > MAX_KEYS {
        return Err(UserError::new(format!("too many keyframes: {n} (at most {MAX_KEYS})")));
    }
    let mut keys: Vec<UserKey> = Vec::with_capacity(n);
    for (i, k) in flat.chunks_exact(KEY_STRIDE).enumerate() {
        let key = check_key(k).map_err(|template| UserError::about(&[i], template))?;
        if let Some(prev) = keys.last().map(|p| p.time) {
            if key.time <= prev {
                return Err(UserError::about(
                    &[i, i - 1],
                    format!("keyframe {{0}}: time {} s is not after keyframe {{1}}'s {prev} s (times must strictly increase)", key.time),
                ));
            }
        }
        keys.push(key);
    }
    Ok(keys)
}

/// One keyframe record for an edit, to become keyframe `index` of a path:
/// the rules of [`parse_keys`] for one keyframe (the caller checks its time
/// against the neighbours').
///
/// # Errors
/// A message naming keyframe `index` and the problem.
pub fn parse_key_at(record: &[f64], index: usize) -> Result<UserKey, UserError> {
    if record.len() != KEY_STRIDE {
        return Err(UserError::new(format!("a keyframe is {KEY_STRIDE} numbers (time, POI xyz, eye offset xyz, up xyz, FOV), got {}", record.len())));
    }
    check_key(record).map_err(|template| UserError::about(&[index], template))
}

/// One keyframe record, or the problem as a template naming it `{0}`.
fn check_key(k: &[f64]) -> Result<UserKey, String> {
    if let Some(bad) = k.iter().position(|v| !v.is_finite()) {
        let field = match bad {
            0 => "time",
            1..=3 => "POI",
            4..=6 => "eye offset",
            7..=9 => "up",
            _ => "FOV",
        };
        return Err(format!("keyframe {{0}}: {field} is not a finite number"));
    }
    let key = UserKey {
        time: k[0],
        poi: DVec3::new(k[1], k[2], k[3]),
        offset: DVec3::new(k[4], k[5], k[6]),
        up: DVec3::new(k[7], k[8], k[9]),
        vfov: k[10],
    };
    if !(0.0..=MAX_TIME).contains(&key.time) {
        return Err(format!("keyframe {{0}}: time {} s is outside 0 to {MAX_TIME} s", key.time));
    }
    let eye = key.eye();
    let too_far = |v: DVec3, slack: f64| v.abs().max_element() > MAX_ABS_COORDINATE * (1.0 + slack);
    if too_far(key.poi, 0.0) || too_far(eye, EYE_ROUNDING) || too_far(key.up, 0.0) {
        return Err(format!("keyframe {{0}}: a coordinate of the POI, the eye or up is beyond ±{MAX_ABS_COORDINATE:e}"));
    }
    let (back, distance) = unit_and_length(key.offset);
    let size = unit_and_length(key.poi).1.max(unit_and_length(eye).1);
    if !(distance >= MIN_VECTOR_LENGTH && distance > SAME_POINT_RELATIVE * size) {
        return Err("keyframe {0}: the POI is at the eye; move it in front of the camera".into());
    }
    let (up, up_len) = unit_and_length(key.up);
    if !(up_len >= MIN_VECTOR_LENGTH) || up.cross(back).length() <= UP_PARALLEL_SINE {
        return Err("keyframe {0}: the up vector is zero or parallel to the view direction".into());
    }
    if !(key.vfov >= FOV_MIN_DEG * DEG && key.vfov <= FOV_MAX_DEG * DEG) {
        return Err(format!(
            "keyframe {{0}}: vertical FOV {}° is outside {FOV_MIN_DEG}° to {FOV_MAX_DEG}°",
            key.vfov / DEG
        ));
    }
    Ok(key)
}

/// Checks the path settings shared by every call.
///
/// # Errors
/// A message naming the setting.
pub fn check_settings(rho: f64, aspect: f64) -> Result<(), UserError> {
    if !(rho.is_finite() && rho > 0.0) {
        return Err(UserError::new(format!("zoom-out amount ρ must be a positive number, got {rho}")));
    }
    if !(aspect.is_finite() && aspect > 0.0) {
        return Err(UserError::new(format!("output aspect must be a positive number, got {aspect}")));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// POI at the origin, eye at +5 z, up +y.
    fn key(t: f64) -> [f64; KEY_STRIDE] {
        [t, 0.0, 0.0, 0.0, 0.0, 0.0, 5.0, 0.0, 1.0, 0.0, 0.8]
    }

    fn flat(keys: &[[f64; KEY_STRIDE]]) -> Vec<f64> {
        keys.iter().flatten().copied().collect()
    }

    #[test]
    fn accepts_good_keys() {
        assert_eq!(parse_keys(&flat(&[key(0.0), key(1.0)]), 2).unwrap().len(), 2);
    }

    #[test]
    fn names_the_keyframe_and_the_problem() {
        let mut bad = key(1.0);
        bad[2] = f64::NAN;
        assert_eq!(parse_keys(&flat(&[key(0.0), bad]), 2).unwrap_err().to_string(), "keyframe 2: POI is not a finite number");
        bad[2] = 0.0;
        bad[5] = f64::INFINITY;
        assert_eq!(parse_keys(&flat(&[key(0.0), bad]), 2).unwrap_err().to_string(), "keyframe 2: eye offset is not a finite number");
        let mut same = key(1.0);
        same[4..7].copy_from_slice(&[0.0, 0.0, 0.0]);
        assert!(parse_keys(&flat(&[key(0.0), same]), 2).unwrap_err().to_string().contains("POI is at the eye"));
        let mut parallel = key(1.0);
        parallel[7..10].copy_from_slice(&[0.0, 0.0, -2.0]);
        assert!(parse_keys(&flat(&[key(0.0), parallel]), 2).unwrap_err().to_string().contains("parallel"));
        let mut fov = key(1.0);
        fov[10] = 3.5;
        assert!(parse_keys(&flat(&[key(0.0), fov]), 2).unwrap_err().to_string().contains("FOV"));
        let mut late = key(2e6);
        late[0] = 2e6;
        assert!(parse_keys(&flat(&[key(0.0), late]), 2).unwrap_err().to_string().contains("outside 0 to"));
        assert!(parse_keys(&flat(&[key(1.0), key(1.0)]), 2).unwrap_err().to_string().contains("strictly increase"));
        assert!(parse_keys(&flat(&[key(0.0)]), 2).unwrap_err().to_string().contains("at least 2"));
        assert!(parse_keys(&[1.0, 2.0], 2).unwrap_err().to_string().contains("multiple of 11"));
    }

    #[test]
    fn tiny_scales_are_not_mistaken_for_degenerate_keys() {
        let mut k = key(1.0);
        k[1..4].copy_from_slice(&[1.0, 0.0, 0.0]);
        k[4..7].copy_from_slice(&[0.0, 0.0, 2e-12]); // just above SAME_POINT_RELATIVE
        assert!(parse_keys(&flat(&[key(0.0), k]), 2).is_ok());
        k[4..7].copy_from_slice(&[0.0, 0.0, 0.5e-12]);
        assert!(parse_keys(&flat(&[key(0.0), k]), 2).is_err());
        k[1..4].copy_from_slice(&[0.0, 0.0, 0.0]);
        // Offsets and up vectors of length 1e-200 (their squares underflow).
        k[4..7].copy_from_slice(&[0.0, 0.0, 1e-200]);
        k[7..10].copy_from_slice(&[0.0, 1e-200, 0.0]);
        assert!(parse_keys(&flat(&[key(0.0), k]), 2).is_ok());
    }

    #[test]
    fn settings_are_checked() {
        assert!(check_settings(std::f64::consts::SQRT_2, 1.5).is_ok());
        assert!(check_settings(0.0, 1.5).unwrap_err().to_string().contains("ρ"));
        assert!(check_settings(1.0, f64::NAN).unwrap_err().to_string().contains("aspect"));
    }
}
