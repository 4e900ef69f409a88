//! Levels 2 and 3 of the Catmull-Rom pyramid (Sec. 4.5) for two samples at
//! once, one per lane of [`F2`]: the hot path of [`crate::CatmullRom::sample_sorted`].
//!
//! Every sample needs three geodesics set up between moving cameras (two at
//! level 2, one at level 3), each with a logarithm, an arc tangent, an
//! exponential and a sine; the level-1 cameras come from steppers. Here those
//! geodesics are evaluated for two samples together: the same formulas as
//! [`crate::Geodesic::new`] and [`crate::Geodesic::at`] in their ordinary
//! (fast) form, Eqs. (26) and (28)–(33), with the lane functions of
//! `crate::lane_math`.
//!
//! This is a fast path, not a second implementation of the numerics: where
//! any lane needs something else — a scale beyond the `f64` range, `|b_i|` near
//! overflow (the log form of `crate::log_geodesic`), an argument outside a lane
//! function's range, a parameter of exactly 0 or 1 (the exact endpoints) — it
//! answers `None` and the caller evaluates both samples with the scalar
//! pyramid. Results agree with the scalar pyramid to a few ulps (tested).

use crate::camera::Camera;
use crate::lane_math::{atan2_first_quadrant, exp, exp_valid, ln, ln_valid, sin_cos, sin_cos_valid};
use crate::lanes::{F2, M2};
use glam::{DQuat, DVec3};

/// `|b_i|` below which `1 + b²` cannot overflow (the scalar form switches there too).
const SQUARE_SAFE: f64 = 1e150;

/// Two cameras, one per lane. `q` is `(x, y, z, w)`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct CameraPair {
    m: [F2; 3],
    s: F2,
    q: [F2; 4],
}

impl CameraPair {
    #[inline(always)]
    pub(crate) fn new(a: &Camera, b: &Camera) -> Self {
        Self {
            m: [F2::new(a.m.x, b.m.x), F2::new(a.m.y, b.m.y), F2::new(a.m.z, b.m.z)],
            s: F2::new(a.s, b.s),
            q: [F2::new(a.q.x, b.q.x), F2::new(a.q.y, b.q.y), F2::new(a.q.z, b.q.z), F2::new(a.q.w, b.q.w)],
        }
    }

    /// The two cameras.
    #[inline(always)]
    pub(crate) fn split(&self) -> [Camera; 2] {
        let [mx, my, mz] = self.m.map(F2::to_array);
        let [qx, qy, qz, qw] = self.q.map(F2::to_array);
        let s = self.s.to_array();
        [0, 1].map(|i| Camera { m: DVec3::new(mx[i], my[i], mz[i]), s: s[i], q: DQuat::from_xyzw(qx[i], qy[i], qz[i], qw[i]) })
    }

    /// [`Camera::scale_in_range`] per lane.
    #[inline(always)]
    fn scale_in_range(&self) -> M2 {
        self.s.ge(F2::splat(f64::MIN_POSITIVE)) & self.s.le(F2::splat(f64::MAX))
    }

    /// [`Camera::is_representable`] per lane.
    #[inline(always)]
    fn is_representable(&self) -> M2 {
        let finite = |v: &[F2]| v.iter().fold(self.scale_in_range(), |ok, c| ok & c.is_finite());
        finite(&self.m) & finite(&self.q)
    }
}

/// `a·b` (Hamilton product) per lane, on `(x, y, z, w)`.
#[inline(always)]
fn quat_mul(a: [F2; 4], b: [F2; 4]) -> [F2; 4] {
    let [ax, ay, az, aw] = a;
    let [bx, by, bz, bw] = b;
    [
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
        aw * bw - ax * bx - ay * by - az * bz,
    ]
}

/// `Geodesic::new(c0, c1, ρ).at(u)` per lane (`κ = ρ²`), and the lanes where
/// the fast form held; other lanes hold garbage.
#[inline(always)]
fn geodesic_at(c0: &CameraPair, c1: &CameraPair, u: F2, kappa: f64) -> (CameraPair, M2) {
    let interior = !(u.eq(F2::splat(0.0)) | u.eq(F2::splat(1.0)));
    let (m, s, zoom_pan_ok) = zoom_pan_at(c0, c1, u, kappa);
    let (q, rotation_ok) = rotation_at(c0.q, c1.q, u);
    (CameraPair { m, s, q }, interior & zoom_pan_ok & rotation_ok)
}

/// `(m, s)` of the geodesic at `u`: Eqs. (28)–(32), or (33)–(34) where `d = 0`,
/// exactly as `crate::zoom_pan::ZoomPan` computes them.
#[inline(always)]
fn zoom_pan_at(c0: &CameraPair, c1: &CameraPair, u: F2, kappa: f64) -> ([F2; 3], F2, M2) {
    let (s0, s1) = (c0.s, c1.s);
    let delta = [c1.m[0] - c0.m[0], c1.m[1] - c0.m[1], c1.m[2] - c0.m[2]];
    let d = (delta[0] * delta[0] + delta[1] * delta[1] + delta[2] * delta[2]).sqrt();
    let zoom = d.eq(F2::splat(0.0));
    // Eq. (28) with independent reciprocals.
    let (inv_d, inv_s0, inv_s1) = (1.0 / d, 1.0 / s0, 1.0 / s1);
    let g = (s1 - s0) * (s1 + s0) * (0.5 / kappa) * inv_d;
    let h = (0.5 * kappa) * d;
    let (b0, b1) = ((g + h) * inv_s0, (g - h) * inv_s1);
    let b_ok = b0.abs().lt(F2::splat(SQUARE_SAFE)) & b1.abs().lt(F2::splat(SQUARE_SAFE));
    let c0h = (1.0 + b0 * b0).sqrt();
    let (exp_r0, exp_neg_r0) = exp_pm_r(b0, c0h);
    let (exp_r1, _) = exp_pm_r(b1, (1.0 + b1 * b1).sqrt());
    let ratio = exp_r1 * exp_neg_r0; // e^{r1 − r0}
    let log_of = if zoom.any() { F2::select(zoom, s1 / s0, ratio) } else { ratio };
    let dr = ln(log_of);
    let x = dr * u;
    let e = exp(x);
    let inv_e = 1.0 / e;
    // Pan: Eqs. (30)–(32).
    let inv_two_cosh = 1.0 / (exp_r0 * e + exp_neg_r0 * inv_e);
    let pan_s = (2.0 * s0) * c0h * inv_two_cosh;
    let along = (2.0 * s0) / kappa * 0.5 * (e - inv_e) * inv_two_cosh;
    let pan_m = [0, 1, 2].map(|i| c0.m[i] + along * (delta[i] * inv_d));
    let pan_ok = b_ok & pan_s.ge(F2::splat(f64::MIN_POSITIVE)) & pan_s.le(F2::splat(f64::MAX)) & along.is_finite();
    // Zoom: Eqs. (33)–(34).
    let zoom_s = s0 * e;
    let zoom_ok = zoom_s.ge(F2::splat(f64::MIN_POSITIVE)) & zoom_s.le(F2::splat(f64::MAX));
    let m = [0, 1, 2].map(|i| F2::select(zoom, c0.m[i], pan_m[i]));
    let ok = ((zoom & zoom_ok) | (!zoom & pan_ok)) & ln_valid(log_of) & exp_valid(x);
    (m, F2::select(zoom, zoom_s, pan_s), ok)
}

/// `(e^{r}, e^{−r})` for `r = −asinh(b)` from `cosh r`, without cancellation (as `crate::zoom_pan`).
#[inline(always)]
fn exp_pm_r(b: F2, cosh_r: F2) -> (F2, F2) {
    let big = cosh_r + b.abs();
    let small = 1.0 / big;
    let positive = b.gt(F2::splat(0.0));
    (F2::select(positive, small, big), F2::select(positive, big, small))
}

/// The rotation of the geodesic at `u`: Eq. (26) as `crate::rotation::RotationGeodesic` computes it.
#[inline(always)]
fn rotation_at(q0: [F2; 4], q1: [F2; 4], u: F2) -> ([F2; 4], M2) {
    let rel = quat_mul(q1, [-q0[0], -q0[1], -q0[2], q0[3]]);
    let flip = rel[3].lt(F2::splat(0.0));
    let rel = rel.map(|c| F2::select(flip, -c, c));
    let v_len = (rel[0] * rel[0] + rel[1] * rel[1] + rel[2] * rel[2]).sqrt();
    let angle = 2.0 * atan2_first_quadrant(v_len, rel[3]);
    let half = 0.5 * u * angle;
    let (sin_half, cos_half) = sin_cos(half);
    // sin(u·ξ/2)·k = v · sin(u·ξ/2)/sin(ξ/2); for ξ = 0 the ratio is u.
    let turns = v_len.gt(F2::splat(0.0));
    let ratio = F2::select(turns, sin_half / v_len, u);
    let turn = [rel[0] * ratio, rel[1] * ratio, rel[2] * ratio, cos_half];
    (quat_mul(turn, q0), sin_cos_valid(half))
}

/// Level 3 (the path) of two samples from their level-1 cameras `a` (per lane)
/// at times `t` with segment knots `knots = [t0, t1, t2, t3]` (per lane), for `κ = ρ²`;
/// `None` when a lane needs the scalar pyramid.
#[inline(always)]
pub(crate) fn path_pair(a: &[CameraPair; 3], t: F2, knots: [F2; 4], kappa: f64) -> Option<CameraPair> {
    let [t0, t1, t2, t3] = knots;
    let level1_ok = a[0].scale_in_range() & a[1].scale_in_range() & a[2].scale_in_range();
    let (b0, ok0) = geodesic_at(&a[0], &a[1], (t - t0) / (t2 - t0), kappa);
    let (b1, ok1) = geodesic_at(&a[1], &a[2], (t - t1) / (t3 - t1), kappa);
    let (c, ok_c) = geodesic_at(&b0, &b1, (t - t1) / (t2 - t1), kappa);
    (level1_ok & ok0 & ok1 & ok_c & c.is_representable()).all().then_some(c)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geodesic::{Geodesic, PAPER_RHO};
    use crate::rotation::angle_between;

    fn cam(m: [f64; 3], s: f64, axis: [f64; 3], angle: f64) -> Camera {
        Camera { m: DVec3::from_array(m), s, q: DQuat::from_axis_angle(DVec3::from_array(axis).normalize(), angle) }
    }

    /// Within `tol` relative to the largest scale or position involved (the
    /// conditioning of `m` on a half circle through distant cameras).
    fn close(got: &Camera, want: &Camera, ends: [&Camera; 2], tol: f64) -> bool {
        let scale = [want, ends[0], ends[1]].iter().fold(0.0f64, |s, c| s.max(c.s).max(c.m.length()));
        (got.m - want.m).length() <= tol * scale && (got.s - want.s).abs() <= tol * want.s && angle_between(got.q, want.q) <= tol
    }

    /// Deterministic cameras: positions and scales over many orders of magnitude, any rotation.
    fn cameras(count: usize) -> Vec<Camera> {
        let mut seed: u64 = 7;
        let mut rnd = move || {
            seed = seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        (0..count)
            .map(|_| {
                let magnitude = 10f64.powf(rnd() * 24.0 - 12.0);
                let m = [rnd() - 0.5, rnd() - 0.5, rnd() - 0.5].map(|c| c * magnitude);
                cam(m, magnitude * 10f64.powf(rnd() * 4.0 - 2.0), [rnd() - 0.5, rnd() - 0.5, rnd() - 0.5 + 1e-3], rnd() * 6.0)
            })
            .collect()
    }

    #[test]
    fn geodesics_match_the_scalar_form() {
        let cams = cameras(400);
        let kappa = PAPER_RHO * PAPER_RHO;
        for (k, w) in cams.windows(4).enumerate() {
            let u = F2::new(0.03 + 0.9 * (k % 10) as f64 / 9.0, 0.5);
            let (got, ok) = geodesic_at(&CameraPair::new(&w[0], &w[2]), &CameraPair::new(&w[1], &w[3]), u, kappa);
            assert!(ok.all(), "pair {k}: fast form refused ordinary cameras");
            let uu = u.to_array();
            let want = [Geodesic::new(w[0], w[1], PAPER_RHO).at(uu[0]), Geodesic::new(w[2], w[3], PAPER_RHO).at(uu[1])];
            for (i, (g, want)) in got.split().iter().zip(&want).enumerate() {
                assert!(close(g, want, [&w[2 * i], &w[2 * i + 1]], 1e-14), "pair {k}: {g:?} vs {want:?}");
            }
        }
    }

    #[test]
    fn singular_lanes_match_the_scalar_form() {
        let kappa = PAPER_RHO * PAPER_RHO;
        let a = cam([1.0, 2.0, 3.0], 0.5, [0.0, 1.0, 0.0], 0.4);
        // Same POI (pure zoom, d = 0), same rotation (ξ = 0), both, and a half turn (ξ = π).
        let cases = [
            Camera { s: 3.0, q: cam([0.0; 3], 1.0, [1.0, 0.0, 0.0], 1.0).q, ..a },
            Camera { m: DVec3::new(4.0, 0.0, -1.0), ..a },
            Camera { s: 1e-9, ..a },
            Camera { q: DQuat::from_axis_angle(DVec3::Z, std::f64::consts::PI) * a.q, ..a },
        ];
        for b in cases {
            for u in [1e-9, 0.3, 0.999_999] {
                let (got, ok) = geodesic_at(&CameraPair::new(&a, &b), &CameraPair::new(&b, &a), F2::splat(u), kappa);
                assert!(ok.all(), "{b:?} at {u}");
                let [ab, ba] = got.split();
                assert!(close(&ab, &Geodesic::new(a, b, PAPER_RHO).at(u), [&a, &b], 1e-14), "{ab:?} at {u}");
                assert!(close(&ba, &Geodesic::new(b, a, PAPER_RHO).at(u), [&a, &b], 1e-14), "{ba:?} at {u}");
            }
        }
    }

    #[test]
    fn refuses_what_needs_the_scalar_pyramid() {
        let kappa = PAPER_RHO * PAPER_RHO;
        let a = cam([0.0; 3], 1.0, [0.0, 1.0, 0.0], 0.0);
        let ordinary = cam([3.0, 1.0, 0.0], 0.2, [0.0, 1.0, 0.1], 0.6);
        let near_foot = cam([1.0, 0.0, 0.0], 1e-305, [0.0, 1.0, 0.0], 0.0); // |b| overflows: log form
        for (b, u, why) in [(ordinary, 0.0, "u = 0"), (ordinary, 1.0, "u = 1"), (near_foot, 0.5, "log form"), (ordinary, 2e3, "far extrapolation")] {
            let (_, ok) = geodesic_at(&CameraPair::new(&a, &a), &CameraPair::new(&ordinary, &b), F2::new(0.5, u), kappa);
            assert_eq!(ok.to_array(), [true, false], "{why}");
        }
    }
}
