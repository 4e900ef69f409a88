//! The shot generators' API: `orbit_keyframes` (orbits and spirals, `optflowcam_core::orbit`).
//!
//! # Spec layout ([`ORBIT_SPEC_LEN`] = 19 `f64`)
//!
//! | offset | 0–2 | 3–5 | 6–8 | 9 | 10 | 11 | 12 | 13 | 14 | 15 | 16 | 17 | 18 |
//! |---|---|---|---|---|---|---|---|---|---|---|---|---|---|
//! | value | centre xyz | axis xyz | start direction xyz | radius | elevation (rad) | turns | direction (±1) | distance factor | duration (s) | vertical FOV (rad) | aspect | ρ | tolerance |
//!
//! # Output
//!
//! `[N, closing (s; 0 = open), deviation]`, then `N` keyframes in the
//! [`KEY_STRIDE`] layout of `optflowcam_core::input` (time, POI = centre, eye offset, up = axis, FOV).

use crate::{err, Failure};
use optflowcam_core::input::{check_settings, KEY_STRIDE};
use optflowcam_core::{orbit, OrbitSpec, MAX_ZOOM_FACTOR};
use glam::DVec3;
use wasm_bindgen::prelude::*;

/// `f64`s in an orbit spec.
pub const ORBIT_SPEC_LEN: usize = 19;

/// The orbit or spiral with the fewest keyframes within the tolerance (layouts above).
///
/// # Errors
/// A spec of the wrong length, a non-finite value, or one outside its range (the message names it).
#[wasm_bindgen]
pub fn orbit_keyframes(spec: &[f64]) -> Result<Vec<f64>, Failure> {
    let spec = parse_spec(spec)?;
    let shot = orbit(&spec);
    let mut out = Vec::with_capacity(3 + KEY_STRIDE * shot.keys.len());
    out.extend_from_slice(&[shot.keys.len() as f64, shot.closing.unwrap_or(0.0), shot.deviation]);
    let (c, n) = (spec.center, spec.axis);
    for k in &shot.keys {
        out.extend_from_slice(&[k.time, c.x, c.y, c.z, k.offset.x, k.offset.y, k.offset.z, n.x, n.y, n.z, spec.vfov]);
    }
    Ok(out)
}

fn parse_spec(v: &[f64]) -> Result<OrbitSpec, Failure> {
    if v.len() != ORBIT_SPEC_LEN {
        return Err(err(format!("an orbit spec has {ORBIT_SPEC_LEN} numbers, got {}", v.len())));
    }
    if v.iter().any(|x| !x.is_finite()) {
        return Err(err("every number of an orbit must be finite"));
    }
    let vec = |i: usize| DVec3::new(v[i], v[i + 1], v[i + 2]);
    let (center, axis, start) = (vec(0), vec(3), vec(6));
    let check = |ok: bool, what: &str| if ok { Ok(()) } else { Err(err(what.to_owned())) };
    check(axis.length() > 0.0, "the orbit's axis (up) must not be zero")?;
    let axis = axis.normalize();
    check(start.cross(axis).length() > 1e-9 * start.length(), "the orbit's start direction must not be parallel to its axis")?;
    let [radius, elevation, turns, direction, zoom, duration, vfov, aspect, rho, tolerance] =
        [v[9], v[10], v[11], v[12], v[13], v[14], v[15], v[16], v[17], v[18]];
    check(radius > 0.0, &format!("the orbit's distance must be positive, got {radius}"))?;
    check(elevation.abs() < 89.5f64.to_radians(), &format!("the orbit's elevation must be between −89.5° and 89.5°, got {:.2}°", elevation.to_degrees()))?;
    check(turns > 0.0 && turns <= 100.0, &format!("the orbit's turns must be in (0, 100], got {turns}"))?;
    check(direction == 1.0 || direction == -1.0, "the orbit's direction must be 1 or −1")?;
    check(
        (1.0 / MAX_ZOOM_FACTOR..=MAX_ZOOM_FACTOR).contains(&zoom),
        &format!("the spiral's distance factor must be between 1e-12 and 1e12, got {zoom}"),
    )?;
    check(duration > 0.0, &format!("the shot's duration must be positive, got {duration} s"))?;
    check(vfov > 0.0 && vfov < std::f64::consts::PI, "the FOV must be between 0° and 180°")?;
    check((1e-6..=0.5).contains(&tolerance), &format!("the orbit's tolerance must be in [1e-6, 0.5], got {tolerance}"))?;
    check_settings(rho, aspect)?;
    Ok(OrbitSpec { center, axis, start, radius, elevation, turns, direction, zoom, duration, vfov, aspect, rho, tolerance })
}
