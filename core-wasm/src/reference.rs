//! Reference-vector access on paper cameras `(m, s, R)` for the facade's tests
//! (web/headless/core/core.test.ts checks the wasm build against core-rs/tests/vectors):
//! compiled only with the `test-exports` feature, so the shipped module has no such export.

use crate::{err, Failure, MSR_STRIDE};
use glam::{DMat3, DVec3};
use optflowcam_core::input::check_settings;
use optflowcam_core::{out_of_range, rotation_error, Camera, CatmullRom, Geodesic};
use wasm_bindgen::prelude::*;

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
            if rotation_error(&r) > 1e-6 {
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
