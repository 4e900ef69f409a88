//! Strategies shared by the property tests: random rotations and cameras at a scale.
//! (Each test target compiles this module and uses part of it.)
#![allow(dead_code)]

use glam::{DQuat, DVec3};
use optflowcam_core::Camera;
use proptest::prelude::*;

/// A uniformly random-ish unit quaternion (normalised from a box, away from zero).
pub fn unit_quat() -> impl Strategy<Value = DQuat> {
    (-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64)
        .prop_filter("non-zero", |(x, y, z, w)| x * x + y * y + z * z + w * w > 1e-3)
        .prop_map(|(x, y, z, w)| DQuat::from_xyzw(x, y, z, w).normalize())
}

/// A camera at `scale`: position within ±10·scale, s within [0.01, 100]·scale.
pub fn camera_at(scale: f64) -> impl Strategy<Value = Camera> {
    (prop::array::uniform3(-10.0..10.0f64), -2.0..2.0f64, unit_quat())
        .prop_map(move |(m, log_s, q)| Camera { m: DVec3::from_array(m) * scale, s: 10f64.powf(log_s) * scale, q })
}
