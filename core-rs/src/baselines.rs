//! The comparison methods of Sec. 6, piecewise over the keyframes.
//!
//! * [`linear_eye_poi`]: linear interpolation of the eye and the look-at point.
//! * [`transformation`]: the rotation geodesic (Eq. 26) with linear `m` and `s`
//!   (after Alexa 2002).
//! * [`EuclideanCatmullRom`]: a centripetal Catmull-Rom on the eye points and on
//!   the POI points, exactly as three.js's `CatmullRomCurve3` evaluates it
//!   (what three.js users do today), with each segment mapped to its keyframe
//!   time interval.
//!
//! For the look-at methods the up vector follows the rotation geodesic
//! between the keyframes' orientations and is then made orthogonal to the
//! view, which keeps their roll.

use crate::camera::Camera;
use crate::rotation::RotationGeodesic;
use glam::{DMat3, DQuat, DVec3};

/// Segment index and local parameter in `[0, 1]` of time `t` (clamped to the knots).
#[must_use]
pub fn locate(knots: &[f64], t: f64) -> (usize, f64) {
    let last = knots.len() - 1;
    let seg = knots.partition_point(|&k| k <= t).saturating_sub(1).min(last - 1);
    let (t0, t1) = (knots[seg], knots[seg + 1]);
    (seg, ((t - t0) / (t1 - t0)).clamp(0.0, 1.0))
}

/// Orientation looking from `eye` to `poi`, with the up vector of `reference`.
fn look_rotation(eye: DVec3, poi: DVec3, reference: DQuat) -> DQuat {
    let a = (poi - eye).normalize_or_zero();
    let up = reference * DVec3::Y;
    let r = up.cross(a);
    if a == DVec3::ZERO || r.length_squared() < 1e-24 {
        // The eye passes through the POI or looks straight along the up vector.
        return reference;
    }
    let r = r.normalize();
    DQuat::from_mat3(&DMat3::from_cols(r, a.cross(r), a)).normalize()
}

/// A camera from eye and POI: `s = |poi − eye| / f`.
fn look_at_camera(eye: DVec3, poi: DVec3, reference: DQuat, f: f64) -> Camera {
    Camera { m: poi, s: (poi - eye).length() / f, q: look_rotation(eye, poi, reference) }
}

/// Piecewise linear eye and POI. `keys` are look-at cameras at `knots`; `f` is
/// the focal factor at `t`, `key_f[i]` that of keyframe `i`.
#[must_use]
pub fn linear_eye_poi(keys: &[Camera], key_f: &[f64], knots: &[f64], t: f64, f: f64) -> Camera {
    let (i, u) = locate(knots, t);
    let (e0, e1) = (keys[i].eye(key_f[i]), keys[i + 1].eye(key_f[i + 1]));
    let eye = e0.lerp(e1, u);
    let poi = keys[i].m.lerp(keys[i + 1].m, u);
    let reference = RotationGeodesic::new(keys[i].q, keys[i + 1].q).at(u);
    look_at_camera(eye, poi, reference, f)
}

/// Rotation geodesic with piecewise linear `m` and `s` (Sec. 6, method 2).
#[must_use]
pub fn transformation(keys: &[Camera], knots: &[f64], t: f64) -> Camera {
    let (i, u) = locate(knots, t);
    let (a, b) = (keys[i], keys[i + 1]);
    Camera { m: a.m.lerp(b.m, u), s: a.s + (b.s - a.s) * u, q: RotationGeodesic::new(a.q, b.q).at(u) }
}

/// three.js `CatmullRomCurve3` ('centripetal', open) on the eye and POI points.
#[derive(Clone, Debug)]
pub struct EuclideanCatmullRom {
    eyes: Vec<DVec3>,
    pois: Vec<DVec3>,
    rotations: Vec<DQuat>,
    knots: Vec<f64>,
}

impl EuclideanCatmullRom {
    /// From look-at keyframe cameras, their focal factors and times.
    #[must_use]
    pub fn new(keys: &[Camera], key_f: &[f64], knots: &[f64]) -> Self {
        Self {
            eyes: keys.iter().zip(key_f).map(|(k, &f)| k.eye(f)).collect(),
            pois: keys.iter().map(|k| k.m).collect(),
            rotations: keys.iter().map(|k| k.q).collect(),
            knots: knots.to_vec(),
        }
    }

    /// Replaces keyframe `i` (camera, focal factor, time).
    pub fn replace_key(&mut self, i: usize, key: &Camera, f: f64, time: f64) {
        (self.eyes[i], self.pois[i], self.rotations[i], self.knots[i]) = (key.eye(f), key.m, key.q, time);
    }

    /// Inserts a keyframe as index `i`.
    pub fn insert_key(&mut self, i: usize, key: &Camera, f: f64, time: f64) {
        self.eyes.insert(i, key.eye(f));
        self.pois.insert(i, key.m);
        self.rotations.insert(i, key.q);
        self.knots.insert(i, time);
    }

    /// Removes keyframe `i`.
    pub fn remove_key(&mut self, i: usize) {
        self.eyes.remove(i);
        self.pois.remove(i);
        self.rotations.remove(i);
        self.knots.remove(i);
    }

    /// The camera at time `t` with focal factor `f`.
    #[must_use]
    pub fn at(&self, t: f64, f: f64) -> Camera {
        let (i, u) = locate(&self.knots, t);
        let eye = centripetal_point(&self.eyes, i, u);
        let poi = centripetal_point(&self.pois, i, u);
        let reference = RotationGeodesic::new(self.rotations[i], self.rotations[i + 1]).at(u);
        look_at_camera(eye, poi, reference, f)
    }
}

/// three.js `CatmullRomCurve3.getPoint` for an open curve, segment `i`, weight `u`.
fn centripetal_point(points: &[DVec3], i: usize, u: f64) -> DVec3 {
    let n = points.len();
    let p1 = points[i];
    let p2 = points[i + 1];
    // three.js extrapolates the missing end points linearly.
    let p0 = if i > 0 { points[i - 1] } else { p1 - (p2 - p1) };
    let p3 = if i + 2 < n { points[i + 2] } else { p2 + (p2 - p1) };
    // Centripetal knot intervals, with three.js's guards for repeated points (1e-4).
    let mut dt0 = p0.distance_squared(p1).powf(0.25);
    let mut dt1 = p1.distance_squared(p2).powf(0.25);
    let mut dt2 = p2.distance_squared(p3).powf(0.25);
    if dt1 < 1e-4 {
        dt1 = 1.0;
    }
    if dt0 < 1e-4 {
        dt0 = dt1;
    }
    if dt2 < 1e-4 {
        dt2 = dt1;
    }
    // Non-uniform Catmull-Rom tangents, scaled to the [0, 1] segment (three.js initNonuniformCatmullRom).
    let t1 = ((p1 - p0) / dt0 - (p2 - p0) / (dt0 + dt1) + (p2 - p1) / dt1) * dt1;
    let t2 = ((p2 - p1) / dt1 - (p3 - p1) / (dt1 + dt2) + (p3 - p2) / dt2) * dt1;
    // Cubic Hermite.
    let (u2, u3) = (u * u, u * u * u);
    let c2 = -3.0 * p1 + 3.0 * p2 - 2.0 * t1 - t2;
    let c3 = 2.0 * p1 - 2.0 * p2 + t1 + t2;
    p1 + t1 * u + c2 * u2 + c3 * u3
}

#[cfg(test)]
mod tests {
    use super::*;

    fn key(eye: [f64; 3], poi: [f64; 3]) -> Camera {
        Camera::from_look_at(DVec3::from_array(eye), DVec3::from_array(poi), DVec3::Y, 1.0)
    }

    #[test]
    fn linear_interpolates_eye_and_poi() {
        let keys = [key([0.0, 0.0, 5.0], [0.0, 0.0, 0.0]), key([10.0, 0.0, 5.0], [10.0, 0.0, 0.0])];
        let c = linear_eye_poi(&keys, &[1.0, 1.0], &[0.0, 2.0], 0.5, 1.0);
        assert!((c.eye(1.0) - DVec3::new(2.5, 0.0, 5.0)).length() < 1e-12);
        assert!((c.m - DVec3::new(2.5, 0.0, 0.0)).length() < 1e-12);
    }

    #[test]
    fn transformation_is_linear_in_m_and_s() {
        let keys = [key([0.0, 0.0, 5.0], [0.0, 0.0, 0.0]), key([10.0, 0.0, 1.0], [10.0, 0.0, 0.0])];
        let c = transformation(&keys, &[0.0, 1.0], 0.25);
        assert!((c.s - (5.0 + (1.0 - 5.0) * 0.25)).abs() < 1e-12);
        assert!((c.m.x - 2.5).abs() < 1e-12);
    }

    #[test]
    fn euclidean_catmull_rom_passes_through_the_points() {
        let keys = [
            key([0.0, 0.0, 5.0], [0.0, 0.0, 0.0]),
            key([4.0, 1.0, 5.0], [3.0, 0.0, 0.0]),
            key([9.0, 0.0, 2.0], [8.0, 1.0, 0.0]),
        ];
        let spline = EuclideanCatmullRom::new(&keys, &[1.0; 3], &[0.0, 1.0, 3.0]);
        for (k, t) in keys.iter().zip([0.0, 1.0, 3.0]) {
            let c = spline.at(t, 1.0);
            assert!((c.eye(1.0) - k.eye(1.0)).length() < 1e-12, "t={t}");
            assert!((c.m - k.m).length() < 1e-12);
        }
    }
}
