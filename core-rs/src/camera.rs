//! The simplified 7D camera of the paper (Sec. 4.3) and its conversions.
//!
//! # Conventions (stated once for the whole crate)
//!
//! * World: right-handed, Y up (three.js, glTF). All values `f64`.
//! * A camera is `c = (m, s, R)`: `m` the frustum mid point (the point of
//!   interest, POI), `s > 0` the cube scale, `R = (r u a)` a rotation whose
//!   **columns** are `r`, `u`, `a` (Eq. 7).
//! * `a` is the unit view direction and points **from the eye to `m`**; `u` is
//!   up; `r = u × a`, so `det R = +1` and `r` is the screen's **left**.
//! * `eye = m − f·s·a` (Eq. 9). `f` depends only on the field of view:
//!   `f = 1 / (2·tan(hfov/2))` with the horizontal FOV, as in the authors'
//!   add-on (`f = lens / sensor_width`); so `s` is the width of the view at the
//!   POI distance. With the vertical FOV and the output aspect (width/height),
//!   `tan(hfov/2) = aspect·tan(vfov/2)`.
//! * A three.js camera looks down its local −Z with local +Y up and +X right,
//!   so its world rotation matrix is `(−r, u, −a)`. Quaternions are stored
//!   `(x, y, z, w)`.
//!
//! Internally the rotation is held as a unit quaternion (`DQuat`) whose matrix
//! is `R`; it is cheaper to interpolate than a matrix and converts exactly.

use glam::{DMat3, DQuat, DVec3};

/// A point of the 7D simplified camera space: POI `m`, scale `s`, orientation `R`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// Frustum mid point / point of interest, world units.
    pub m: DVec3,
    /// Cube scale `s > 0`, world units (the view's width at the POI distance).
    pub s: f64,
    /// Unit quaternion of `R = (r u a)`.
    pub q: DQuat,
}

impl Camera {
    /// A camera from `m`, `s` and the rotation matrix `R = (r u a)`.
    ///
    /// `R` must be a rotation (orthonormal, `det = +1`); see [`rotation_error`].
    #[must_use]
    pub fn from_msr(m: DVec3, s: f64, r: DMat3) -> Self {
        Self { m, s, q: DQuat::from_mat3(&r).normalize() }
    }

    /// Whether every part is an ordinary `f64`: `m` and `q` finite, `s` positive,
    /// normal and finite. Extrapolation inside the spline pyramid can leave the
    /// `f64` range (see `crate::limits`); such a camera is never used further.
    #[must_use]
    #[inline(always)]
    pub fn is_representable(&self) -> bool {
        self.m.is_finite() && self.q.is_finite() && self.s >= f64::MIN_POSITIVE && self.s.is_finite()
    }

    /// The part of [`Self::is_representable`] that can fail for a camera evaluated
    /// on a geodesic between representable cameras: its scale (`m` and `R` are
    /// finite there by construction). Two comparisons; NaN fails.
    #[must_use]
    #[inline(always)]
    pub fn scale_in_range(&self) -> bool {
        self.s >= f64::MIN_POSITIVE && self.s <= f64::MAX
    }

    /// A camera of NaNs: what an evaluation returns once it has left the `f64` range.
    pub const UNREPRESENTABLE: Self = Self { m: DVec3::NAN, s: f64::NAN, q: DQuat::from_xyzw(f64::NAN, f64::NAN, f64::NAN, f64::NAN) };

    /// The rotation matrix `R = (r u a)`.
    #[must_use]
    pub fn rotation(&self) -> DMat3 {
        DMat3::from_quat(self.q)
    }

    /// The unit view direction `a` (third column of `R`), from the eye to `m`.
    #[must_use]
    pub fn view(&self) -> DVec3 {
        self.q * DVec3::Z
    }

    /// The unit up vector `u` (second column of `R`).
    #[must_use]
    pub fn up(&self) -> DVec3 {
        self.q * DVec3::Y
    }

    /// The eye point, Eq. (9): `e = m − f·s·a`.
    #[must_use]
    pub fn eye(&self, f: f64) -> DVec3 {
        self.m - (f * self.s) * self.view()
    }

    /// The camera of a keyframe given as its POI and the eye's offset from it,
    /// `offset = eye − poi` (Eq. 9 read backwards): `a = −offset/|offset|`,
    /// `s = |offset| / f`.
    ///
    /// Nothing here subtracts two absolute positions, so `s` and `a` keep their
    /// full relative precision at any zoom (a camera 1e-12 from a surface at
    /// |m| ≈ 1 has 16 digits of `s`, not 4). Lengths are taken after scaling by
    /// the largest component, so vectors of length 1e-200 neither underflow nor
    /// overflow. `up` only needs to be non-parallel to the view; it is made
    /// orthogonal (it sets the roll). Preconditions (checked where user data
    /// enters, `crate::input`): `offset ≠ 0`, `up ∦ offset`, `f > 0`.
    #[must_use]
    pub fn from_offset(poi: DVec3, offset: DVec3, up: DVec3, f: f64) -> Self {
        let (back, dist) = unit_and_length(offset);
        let (up, _) = unit_and_length(up);
        debug_assert!(dist > 0.0 && f > 0.0);
        let a = -back;
        let r = up.cross(a).normalize();
        let u = a.cross(r);
        Self::from_msr(poi, dist / f, DMat3::from_cols(r, u, a))
    }

    /// The camera looking from `eye` at `poi`: [`Self::from_offset`] with
    /// `offset = eye − poi` (which loses precision when both are far from the
    /// origin compared with their distance; keyframes carry the offset instead).
    #[must_use]
    pub fn from_look_at(eye: DVec3, poi: DVec3, up: DVec3, f: f64) -> Self {
        Self::from_offset(poi, eye - poi, up, f)
    }

    /// The eye's offset from the POI, `eye − m = −f·s·a` (Eq. 9), formed without
    /// subtracting positions.
    #[must_use]
    pub fn eye_offset(&self, f: f64) -> DVec3 {
        -(f * self.s) * self.view()
    }

    /// The world rotation of the equivalent three.js / glTF camera, `(−r, u, −a)`.
    #[must_use]
    pub fn three_quaternion(&self) -> DQuat {
        // (−r, u, −a) = (r u a) · diag(−1, 1, −1): a half turn about the local Y axis.
        self.q * DQuat::from_xyzw(0.0, 1.0, 0.0, 0.0)
    }
}

/// The unit vector along `v` and the length of `v`, computed after scaling by
/// the largest component (no underflow for `|v| = 1e-300`, no overflow near
/// `f64::MAX`). `(0, 0)` for the zero vector.
#[must_use]
pub fn unit_and_length(v: DVec3) -> (DVec3, f64) {
    let scale = v.abs().max_element();
    if !(scale > 0.0) || !scale.is_finite() {
        return (DVec3::ZERO, if scale.is_nan() { f64::NAN } else { scale });
    }
    let w = v / scale;
    let len = w.length();
    (w / len, len * scale)
}

/// `f` of Eq. (9) from the vertical FOV (radians) and the output aspect (width/height).
///
/// `f = 1 / (2·tan(hfov/2))`, `tan(hfov/2) = aspect·tan(vfov/2)`.
#[must_use]
pub fn focal_from_vfov(vfov: f64, aspect: f64) -> f64 {
    1.0 / (2.0 * aspect * (0.5 * vfov).tan())
}

/// How far a matrix is from a rotation: `max |RᵀR − I|` plus `|det R − 1|`.
#[must_use]
pub fn rotation_error(r: &DMat3) -> f64 {
    let g = r.transpose() * *r - DMat3::IDENTITY;
    let worst = g.to_cols_array().iter().fold(0.0_f64, |acc, v| acc.max(v.abs()));
    worst + (r.determinant() - 1.0).abs()
}

#[cfg(test)]
mod tests {
    use super::*;

    const EPS: f64 = 1e-14;

    #[test]
    fn look_at_puts_the_eye_back_where_it_was() {
        let eye = DVec3::new(1.0, 2.0, 5.0);
        let poi = DVec3::new(-0.5, 0.25, 0.0);
        let f = focal_from_vfov(50f64.to_radians(), 16.0 / 9.0);
        let c = Camera::from_look_at(eye, poi, DVec3::Y, f);
        assert!((c.eye(f) - eye).length() < EPS * 10.0, "eye {:?} vs {:?}", c.eye(f), eye);
        assert_eq!(c.m, poi);
        assert!((c.s * f - (poi - eye).length()).abs() < EPS);
    }

    #[test]
    fn offset_keeps_full_precision_at_extreme_zoom() {
        // The paper's Mandelbulb case: 1.4e-12 from a surface at |m| ≈ 1.2.
        let poi = DVec3::new(1.2, -0.3, 0.05);
        let offset = DVec3::new(1.0, 2.0, -0.5).normalize() * 1.4e-12;
        let f = 1.3;
        let c = Camera::from_offset(poi, offset, DVec3::Y, f);
        assert!((c.s * f / 1.4e-12 - 1.0).abs() < 4.0 * f64::EPSILON, "s = {:e}", c.s);
        assert!((c.eye_offset(f) - offset).length() < 4.0 * f64::EPSILON * 1.4e-12);
        // Through absolute eye and POI the same camera keeps about 4 digits.
        let rebuilt = Camera::from_look_at(poi + offset, poi, DVec3::Y, f);
        assert!((rebuilt.s * f / 1.4e-12 - 1.0).abs() > 1e-6, "expected the look-at form to lose digits");
    }

    #[test]
    fn tiny_and_huge_vectors_keep_their_direction() {
        for scale in [1e-300, 1e-200, 1.0, 1e200, 1e300] {
            let (u, len) = unit_and_length(DVec3::new(3.0, 4.0, 0.0) * scale);
            assert!((u - DVec3::new(0.6, 0.8, 0.0)).length() < 1e-15 && (len / (5.0 * scale) - 1.0).abs() < 1e-15, "{scale:e}");
            let c = Camera::from_offset(DVec3::ZERO, DVec3::new(0.0, 0.0, 5.0) * scale, DVec3::Y * scale, 1.0);
            assert!((c.view() - DVec3::NEG_Z).length() < 1e-15 && (c.up() - DVec3::Y).length() < 1e-15, "{scale:e}");
        }
        assert_eq!(unit_and_length(DVec3::ZERO), (DVec3::ZERO, 0.0));
    }

    #[test]
    fn columns_follow_the_paper_convention() {
        // Looking down −Z from +Z with Y up: a = −Z, u = +Y, r = u × a = −X = screen left.
        let c = Camera::from_look_at(DVec3::new(0.0, 0.0, 5.0), DVec3::ZERO, DVec3::Y, 1.0);
        let r = c.rotation();
        assert!((r.z_axis - DVec3::NEG_Z).length() < EPS, "a = {:?}", r.z_axis);
        assert!((r.y_axis - DVec3::Y).length() < EPS, "u = {:?}", r.y_axis);
        assert!((r.x_axis - DVec3::NEG_X).length() < EPS, "r = {:?}", r.x_axis);
        assert!((r.determinant() - 1.0).abs() < EPS);
    }

    #[test]
    fn three_quaternion_looks_down_local_minus_z() {
        let eye = DVec3::new(3.0, 1.0, -2.0);
        let poi = DVec3::new(0.0, 0.5, 1.0);
        let up = DVec3::new(0.2, 1.0, 0.1);
        let c = Camera::from_look_at(eye, poi, up, 1.2);
        let q = c.three_quaternion();
        let forward = q * DVec3::NEG_Z;
        let right = q * DVec3::X;
        assert!((forward - (poi - eye).normalize()).length() < 1e-14, "forward {forward:?}");
        // Screen right is −r.
        assert!((right + c.rotation().x_axis).length() < 1e-14, "right {right:?}");
        assert!((q * DVec3::Y - c.up()).length() < 1e-14);
        assert!(c.up().dot(up) > 0.0, "up keeps its side");
    }

    #[test]
    fn focal_matches_the_blender_add_on() {
        // 50 mm lens on a 36 mm sensor: f = 50/36, hfov = 2·atan(18/50).
        let hfov = 2.0 * (18.0_f64 / 50.0).atan();
        let aspect = 16.0 / 9.0;
        let vfov = 2.0 * ((0.5 * hfov).tan() / aspect).atan();
        assert!((focal_from_vfov(vfov, aspect) - 50.0 / 36.0).abs() < 1e-14);
    }

    #[test]
    fn rotation_error_detects_non_rotations() {
        assert!(rotation_error(&DMat3::IDENTITY) < 1e-15);
        assert!(rotation_error(&DMat3::from_diagonal(DVec3::new(1.0, 1.0, -1.0))) > 1.0);
        assert!(rotation_error(&(DMat3::IDENTITY * 1.001)) > 1e-3);
    }
}
