//! Validation where user data enters the core (the wasm boundary).
//!
//! # Keyframe layout ([`KEY_STRIDE`] = 11 `f64` per keyframe)
//!
//! | offset | 0 | 1–3 | 4–6 | 7–9 | 10 |
//! |---|---|---|---|---|---|
//! | value | time (s) | eye xyz | POI xyz | up xyz | vertical FOV (rad) |
//!
//! Keyframes are numbered from 1 in messages, as the editor lists them.

use crate::path::UserKey;
use crate::user_error::UserError;
use glam::DVec3;

/// `f64`s per input keyframe.
pub const KEY_STRIDE: usize = 11;
/// Largest sample count one call produces (keeps a hostile request from exhausting memory).
pub const MAX_SAMPLES: usize = 4_000_000;
/// Largest keyframe count accepted.
pub const MAX_KEYS: usize = 100_000;
/// `|poi − eye|` must exceed this fraction of the coordinates' size, or the view direction is lost to rounding.
const SAME_POINT_RELATIVE: f64 = 1e-13;
/// Sine of the angle between up and the view below which the roll is undefined.
const UP_PARALLEL_SINE: f64 = 1e-9;

/// Reads and checks a flat keyframe array; `min_keys` is 2 for a path.
///
/// # Errors
/// A message naming the keyframe and the problem.
pub fn parse_keys(flat: &[f64], min_keys: usize) -> Result<Vec<UserKey>, UserError> {
    if flat.len() % KEY_STRIDE != 0 {
        return Err(UserError::new(format!(
            "keyframe data has {} numbers, not a multiple of {KEY_STRIDE} (time, eye xyz, POI xyz, up xyz, FOV)",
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
    let mut keys = Vec::with_capacity(n);
    for (i, k) in flat.chunks_exact(KEY_STRIDE).enumerate() {
        let refuse = |template: String| Err(UserError::about(&[i], template));
        if let Some(bad) = k.iter().position(|v| !v.is_finite()) {
            let field = match bad {
                0 => "time",
                1..=3 => "eye",
                4..=6 => "POI",
                7..=9 => "up",
                _ => "FOV",
            };
            return refuse(format!("keyframe {{0}}: {field} is not a finite number"));
        }
        let key = UserKey {
            time: k[0],
            eye: DVec3::new(k[1], k[2], k[3]),
            poi: DVec3::new(k[4], k[5], k[6]),
            up: DVec3::new(k[7], k[8], k[9]),
            vfov: k[10],
        };
        let view = key.poi - key.eye;
        let size = key.eye.length().max(key.poi.length());
        if !(view.length() > SAME_POINT_RELATIVE * size) || !view.length().is_finite() {
            return refuse("keyframe {0}: the POI is at the eye; move it in front of the camera".into());
        }
        let up_len = key.up.length();
        if !(up_len > 0.0) || key.up.cross(view).length() <= UP_PARALLEL_SINE * up_len * view.length() {
            return refuse("keyframe {0}: the up vector is zero or parallel to the view direction".into());
        }
        if !(key.vfov > 0.0 && key.vfov < std::f64::consts::PI) {
            return refuse(format!("keyframe {{0}}: FOV {} rad is outside (0, π)", key.vfov));
        }
        if let Some(prev) = keys.last().map(|p: &UserKey| p.time) {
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

    fn key(t: f64) -> [f64; KEY_STRIDE] {
        [t, 0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.8]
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
        bad[5] = f64::NAN;
        assert_eq!(parse_keys(&flat(&[key(0.0), bad]), 2).unwrap_err().to_string(), "keyframe 2: POI is not a finite number");
        let mut same = key(1.0);
        same[4..7].copy_from_slice(&[0.0, 0.0, 5.0]);
        assert!(parse_keys(&flat(&[key(0.0), same]), 2).unwrap_err().to_string().contains("POI is at the eye"));
        let mut parallel = key(1.0);
        parallel[7..10].copy_from_slice(&[0.0, 0.0, -2.0]);
        assert!(parse_keys(&flat(&[key(0.0), parallel]), 2).unwrap_err().to_string().contains("parallel"));
        let mut fov = key(1.0);
        fov[10] = 3.5;
        assert!(parse_keys(&flat(&[key(0.0), fov]), 2).unwrap_err().to_string().contains("FOV"));
        assert!(parse_keys(&flat(&[key(1.0), key(1.0)]), 2).unwrap_err().to_string().contains("strictly increase"));
        assert!(parse_keys(&flat(&[key(0.0)]), 2).unwrap_err().to_string().contains("at least 2"));
        assert!(parse_keys(&[1.0, 2.0], 2).unwrap_err().to_string().contains("multiple of 11"));
    }

    #[test]
    fn tiny_scales_are_not_mistaken_for_degenerate_keys() {
        let mut k = key(1.0);
        k[1..4].copy_from_slice(&[1.0, 0.0, 1e-12]);
        k[4..7].copy_from_slice(&[1.0, 0.0, 0.0]);
        assert!(parse_keys(&flat(&[key(0.0), k]), 2).is_ok());
    }

    #[test]
    fn settings_are_checked() {
        assert!(check_settings(std::f64::consts::SQRT_2, 1.5).is_ok());
        assert!(check_settings(0.0, 1.5).unwrap_err().to_string().contains("ρ"));
        assert!(check_settings(1.0, f64::NAN).unwrap_err().to_string().contains("aspect"));
    }
}
