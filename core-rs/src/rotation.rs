//! The rotational part of the geodesic, Sec. 4.4.1 (Eqs. 23–26).
//!
//! The geodesic between `R0` and `R1` under the metric block `M̂` (Eq. 42) is a
//! rotation at constant angular speed about a fixed world axis `k`:
//! `R(t) = Rot(k, t·ξ)·R0` with `R1 = Rot(k, ξ)·R0` and `ξ ∈ [0, π]` (the
//! shortest rotation). This is Eq. (26) with the trailing `R0` that the
//! printed equation omits.
//!
//! Instead of the eigenvector of Eq. (23) and the `atan2` of Eq. (25), which
//! break for `R0 = R1` and for a pure roll about the view axis, the relative
//! rotation is taken as a quaternion `q = q1·q0⁻¹` on the hemisphere `w ≥ 0`:
//! `ξ = 2·atan2(|v|, w)` is exact for tiny angles and well defined up to π.
//! At exactly `ξ = π` there are two geodesics; the one about `+v` is taken.

use glam::{DQuat, DVec3};

/// Constant-speed rotation from `q0` to `q1` about a fixed world axis.
#[derive(Clone, Copy, Debug)]
pub struct RotationGeodesic {
    q0: DQuat,
    /// Vector part of the relative rotation, `sin(ξ/2)·k`.
    v: DVec3,
    /// `|v| = sin(ξ/2)`.
    v_len: f64,
    /// Rotation angle `ξ ∈ [0, π]`.
    angle: f64,
    /// Whether `at(1)` is `−q1` (the short way needed the other sign).
    flips_end_sign: bool,
}

impl RotationGeodesic {
    /// The shortest rotation geodesic from `q0` to `q1` (unit quaternions).
    #[must_use]
    #[inline(always)]
    pub fn new(q0: DQuat, q1: DQuat) -> Self {
        let rel = relative(q0, q1);
        let (rel, flips_end_sign) = to_positive_hemisphere(rel);
        let v = DVec3::new(rel.x, rel.y, rel.z);
        let v_len = v.length();
        let angle = 2.0 * v_len.atan2(rel.w);
        Self { q0, v, v_len, angle, flips_end_sign }
    }

    /// The rotation angle `|ξ| ∈ [0, π]`.
    #[must_use]
    pub fn angle(&self) -> f64 {
        self.angle
    }

    /// The unit rotation axis `k` in world coordinates, or `None` when `ξ = 0`.
    #[must_use]
    pub fn axis(&self) -> Option<DVec3> {
        (self.v_len > 0.0).then(|| self.v / self.v_len)
    }

    /// The sign (±1) that makes `q1` continuous with `at(t)` as `t → 1`.
    ///
    /// Quaternions cover rotations twice; callers that return `q1` exactly at
    /// `t = 1` multiply by this so that the quaternion path has no sign jump.
    #[must_use]
    pub fn end_sign(&self) -> f64 {
        if self.flips_end_sign {
            -1.0
        } else {
            1.0
        }
    }

    /// `R(t)` as a quaternion, for any real `t` (extrapolation included).
    #[must_use]
    #[inline(always)]
    pub fn at(&self, t: f64) -> DQuat {
        self.turn(t) * self.q0
    }

    /// The world-frame turn `Rot(k, t·ξ)`, so that `R(t) = turn(t)·R0`.
    #[must_use]
    pub fn turn(&self, t: f64) -> DQuat {
        let (sin_half, cos_half) = sin_cos(0.5 * t * self.angle);
        // sin(t·ξ/2)·k = v · sin(t·ξ/2)/sin(ξ/2); for ξ → 0 the ratio tends to t.
        let ratio = if self.v_len > 0.0 { sin_half / self.v_len } else { t };
        DQuat::from_xyzw(self.v.x * ratio, self.v.y * ratio, self.v.z * ratio, cos_half)
    }
}

/// The rotation of `Geodesic::new(c0, c1, ρ).at(t)` for cameras with rotations
/// `q0`, `q1`, without the `(m, s)` part: `q0` at `t = 0`, `q1` (sign made
/// continuous) at `t = 1`, else [`RotationGeodesic::at`]. Gap detection reads
/// only rotations, so it uses this.
#[must_use]
pub(crate) fn rotation_between(q0: DQuat, q1: DQuat, t: f64) -> DQuat {
    if t == 0.0 {
        return q0;
    }
    let g = RotationGeodesic::new(q0, q1);
    if t == 1.0 {
        q1 * g.end_sign()
    } else {
        g.at(t)
    }
}

/// `(sin x, cos x)` with one trigonometric call for `|x| ≤ π`.
///
/// The other value comes from `√(1 − v²)`, which is accurate where it is
/// large (≥ 1/√2): `sin` is computed directly where it is small (below π/4,
/// so tiny angles keep their relative accuracy, and above 3π/4), `cos` in
/// between.
#[inline]
fn sin_cos(x: f64) -> (f64, f64) {
    use std::f64::consts::{FRAC_PI_4, PI};
    const FRAC_3PI_4: f64 = 3.0 * FRAC_PI_4;
    let a = x.abs();
    if a <= FRAC_PI_4 {
        let s = x.sin();
        (s, (1.0 - s * s).sqrt())
    } else if a <= FRAC_3PI_4 {
        let c = x.cos();
        ((1.0 - c * c).sqrt().copysign(x), c)
    } else if a <= PI {
        let s = x.sin();
        (s, -(1.0 - s * s).sqrt())
    } else {
        x.sin_cos()
    }
}

/// `q1·q0⁻¹` (world-frame relative rotation), not sign-normalised.
#[must_use]
pub fn relative(q0: DQuat, q1: DQuat) -> DQuat {
    q1 * q0.conjugate()
}

/// `q` or `−q`, whichever has `w ≥ 0`; the flag tells whether it was negated.
#[must_use]
pub fn to_positive_hemisphere(q: DQuat) -> (DQuat, bool) {
    if q.w < 0.0 {
        (-q, true)
    } else {
        (q, false)
    }
}

/// The angle of the rotation between two unit quaternions, in `[0, π]`.
#[must_use]
pub fn angle_between(q0: DQuat, q1: DQuat) -> f64 {
    let (rel, _) = to_positive_hemisphere(relative(q0, q1));
    2.0 * DVec3::new(rel.x, rel.y, rel.z).length().atan2(rel.w)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: DQuat, b: DQuat, tol: f64) -> bool {
        // Same rotation: q or −q.
        let d1 = (a - b).length();
        let d2 = (a + b).length();
        d1.min(d2) < tol
    }

    #[test]
    fn endpoints_and_half_way() {
        let q0 = DQuat::from_axis_angle(DVec3::new(1.0, 2.0, 0.5).normalize(), 0.7);
        let q1 = DQuat::from_axis_angle(DVec3::new(-0.3, 1.0, 2.0).normalize(), 2.1);
        let g = RotationGeodesic::new(q0, q1);
        assert!(close(g.at(0.0), q0, 1e-15));
        assert!(close(g.at(1.0), q1, 1e-14), "{:?} vs {:?}", g.at(1.0), q1);
        let mid = g.at(0.5);
        let a = angle_between(q0, mid);
        let b = angle_between(mid, q1);
        assert!((a - b).abs() < 1e-14 && (a - 0.5 * g.angle()).abs() < 1e-14);
    }

    #[test]
    fn one_call_sin_cos_matches_std() {
        for x in [0.0, 1e-300, -1e-9, 0.3, -0.785, 0.786, 1.5707963267948966, -2.0, 2.4, -2.36, 3.0, 3.14159, -3.5, 7.0] {
            let (s, c) = sin_cos(x);
            assert!((s - x.sin()).abs() <= 2.0 * f64::EPSILON * x.sin().abs().max(1e-300) + 2e-16, "sin {x}: {s} vs {}", x.sin());
            assert!((c - x.cos()).abs() <= 4e-16, "cos {x}: {c} vs {}", x.cos());
        }
    }

    #[test]
    fn identical_rotations_give_a_constant() {
        let q = DQuat::from_axis_angle(DVec3::Y, 1.0);
        let g = RotationGeodesic::new(q, q);
        assert_eq!(g.angle(), 0.0);
        assert!(g.axis().is_none());
        for t in [-2.0, 0.3, 5.0] {
            assert!(close(g.at(t), q, 1e-16));
        }
    }

    #[test]
    fn tiny_rotation_keeps_its_relative_accuracy() {
        let q0 = DQuat::from_axis_angle(DVec3::X, 0.3);
        let xi = 3e-9;
        let q1 = DQuat::from_axis_angle(DVec3::Z, xi) * q0;
        let g = RotationGeodesic::new(q0, q1);
        assert!((g.angle() - xi).abs() < 1e-22, "angle {} vs {xi}", g.angle());
        assert!((g.axis().unwrap() - DVec3::Z).length() < 1e-7);
        assert!(close(g.at(1.0), q1, 1e-16));
    }

    #[test]
    fn pure_roll_about_the_view_axis() {
        // The case where Eq. (24) divides by zero: k ∥ a0.
        let q0 = DQuat::IDENTITY;
        let q1 = DQuat::from_axis_angle(DVec3::Z, 1.2);
        let g = RotationGeodesic::new(q0, q1);
        assert!((g.angle() - 1.2).abs() < 1e-15);
        assert!((g.axis().unwrap() - DVec3::Z).length() < 1e-15);
        assert!(close(g.at(0.5), DQuat::from_axis_angle(DVec3::Z, 0.6), 1e-15));
    }

    #[test]
    fn near_pi_takes_the_short_way() {
        let q0 = DQuat::IDENTITY;
        let axis = DVec3::new(0.0, 1.0, 1.0).normalize();
        let q1 = DQuat::from_axis_angle(axis, std::f64::consts::PI - 1e-3);
        let g = RotationGeodesic::new(q0, q1);
        assert!((g.angle() - (std::f64::consts::PI - 1e-3)).abs() < 1e-13);
        // Past π the shortest rotation goes the other way round.
        let q2 = DQuat::from_axis_angle(axis, std::f64::consts::PI + 1e-3);
        let g2 = RotationGeodesic::new(q0, q2);
        assert!((g2.angle() - (std::f64::consts::PI - 1e-3)).abs() < 1e-13);
        assert!(g2.axis().unwrap().dot(axis) < 0.0);
    }

    #[test]
    fn extrapolation_continues_at_constant_speed() {
        let q0 = DQuat::IDENTITY;
        let q1 = DQuat::from_axis_angle(DVec3::X, 0.4);
        let g = RotationGeodesic::new(q0, q1);
        assert!(close(g.at(2.5), DQuat::from_axis_angle(DVec3::X, 1.0), 1e-15));
        assert!(close(g.at(-1.0), DQuat::from_axis_angle(DVec3::X, -0.4), 1e-15));
    }
}
