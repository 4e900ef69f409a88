//! Closed-form geodesics of the simplified camera space, Sec. 4.4 (Eqs. 26–37).
//!
//! The metric `M̄` (Eq. 22) splits into a position/scale block and a rotation
//! block (Eq. 41), so a geodesic is the rotation geodesic of
//! [`RotationGeodesic`] combined with the van Wijk–Nuij zoom-and-pan path for
//! `(m, s)` (`crate::zoom_pan`, Eqs. 27–34, with its numerics). The length of
//! the `(m, s)` part is `|Δr| / κ`, so with the rotation block
//! `dist = sqrt(Δr²/κ² + ξ²/6)` (Eq. 36).
//!
//! # Zoom-out amount ρ
//!
//! Van Wijk & Nuij (2003) weight zooming against panning with a parameter ρ,
//! `κ = ρ²`, for the metric `ds² = (|dm|² + dw²/ρ⁴)/w²`. The paper's metric
//! (Eq. 22: `1/s²` for m, `1/(4s²)` for s) is `ρ = √2` ([`PAPER_RHO`]), which
//! reproduces Eqs. (28)–(37) exactly. A larger ρ makes a change of scale
//! cheaper, so the camera zooms out further between two views.

use crate::camera::Camera;
use crate::rotation::RotationGeodesic;
use crate::log_geodesic::LogCamera;
use crate::zoom_pan::{exp_pm, ZoomPan, ZoomPanParameters};

/// ρ of the paper (Eq. 22): zoom-out amount √2.
pub const PAPER_RHO: f64 = std::f64::consts::SQRT_2;

/// A geodesic of the simplified camera space from `c0` (t = 0) to `c1` (t = 1).
#[derive(Clone, Copy, Debug)]
pub struct Geodesic {
    c0: Camera,
    c1: Camera,
    zoom_pan: ZoomPan,
    rotation: RotationGeodesic,
    /// κ = ρ².
    kappa: f64,
}

impl Geodesic {
    /// Sets up the geodesic from `c0` to `c1` for zoom-out amount `rho` (> 0).
    ///
    /// Preconditions: both cameras [`Camera::is_representable`]; unit quaternions.
    #[must_use]
    #[inline(always)]
    pub fn new(c0: Camera, c1: Camera, rho: f64) -> Self {
        debug_assert!(c0.is_representable() && c1.is_representable() && rho > 0.0);
        let kappa = rho * rho;
        Self {
            c0,
            c1,
            zoom_pan: ZoomPan::new(&c0, &c1, kappa),
            rotation: RotationGeodesic::new(c0.q, c1.q),
            kappa,
        }
    }

    /// The camera at parameter `t` (0 → `c0`, 1 → `c1`; any real `t`).
    ///
    /// The endpoints are returned exactly (the quaternion of `c1` possibly
    /// negated, so that the quaternion path is continuous in `t`). Far outside
    /// `[0, 1]`, `s` is 0 or ∞ where the true scale is outside the `f64` range
    /// (`m` and `R` stay exact); see [`Camera::is_representable`].
    #[must_use]
    #[inline(always)]
    pub fn at(&self, t: f64) -> Camera {
        if t == 0.0 {
            return self.c0;
        }
        if t == 1.0 {
            return Camera { q: self.c1.q * self.rotation.end_sign(), ..self.c1 };
        }
        let (m, s) = self.zoom_pan.at(t);
        Camera { m, s, q: self.rotation.at(t) }
    }

    /// The rotation of [`Self::at`] alone (endpoints exact as there).
    #[must_use]
    pub(crate) fn rotation_at(&self, t: f64) -> glam::DQuat {
        if t == 0.0 {
            self.c0.q
        } else if t == 1.0 {
            self.c1.q * self.rotation.end_sign()
        } else {
            self.rotation.at(t)
        }
    }

    /// [`Self::at`] with the scale as `ln s`, for parameters where `s` leaves the
    /// `f64` range (far extrapolation inside the spline pyramid).
    pub(crate) fn at_ln(&self, t: f64) -> LogCamera {
        let (m, ln_s) = self.zoom_pan.at_ln(t);
        LogCamera { m, ln_s, q: self.rotation.at(t) }
    }

    /// `Δr = r1 − r0` (Eq. 29), or `ln(s1/s0)` when `d = 0` (Eq. 33).
    #[must_use]
    pub fn dr(&self) -> f64 {
        self.zoom_pan.dr()
    }

    /// `d`, `b_i`, `r_i` of Eqs. (28)–(29) (`None` when `d = 0`), for inspection.
    #[must_use]
    pub fn zoom_pan_parameters(&self) -> Option<ZoomPanParameters> {
        ZoomPanParameters::of(&self.c0, &self.c1, self.kappa)
    }

    /// The rotation part.
    #[must_use]
    pub fn rotation(&self) -> &RotationGeodesic {
        &self.rotation
    }

    /// Geodesic distance, Eq. (36) (Eq. 37 when `d = 0`), for this geodesic's ρ.
    #[must_use]
    pub fn distance(&self) -> f64 {
        let zoom = self.dr() / self.kappa;
        let xi = self.rotation.angle();
        (zoom * zoom + xi * xi / 6.0).sqrt()
    }
}

/// Geodesic distance between two cameras (Eq. 36) for zoom-out amount `rho`.
#[must_use]
pub fn distance(c0: &Camera, c1: &Camera, rho: f64) -> f64 {
    Geodesic::new(*c0, *c1, rho).distance()
}

/// Evaluates one geodesic at equally spaced parameters `t0, t0 + dt, …` with
/// one multiplication per step instead of `exp` and a sine: `e^{Δr·t}` and the
/// rotation `Rot(k, t·ξ)` advance by fixed factors. Each step adds about one
/// ulp of relative error; callers re-seed every [`STEPPER_RESEED`] steps.
#[derive(Clone, Copy, Debug)]
pub(crate) struct GeodesicStepper {
    zoom_pan: ZoomPan,
    /// `x = Δr·t` at the start, its step, and the steps taken (for the stable form
    /// once `e^{x}` leaves the `f64` range).
    x0: f64,
    dx: f64,
    steps: f64,
    exp_x: f64,
    exp_neg_x: f64,
    exp_step: f64,
    exp_neg_step: f64,
    q: glam::DQuat,
    turn_step: glam::DQuat,
}

/// Steps of a [`GeodesicStepper`] before it is set up anew from the closed form.
pub(crate) const STEPPER_RESEED: usize = 32;

impl GeodesicStepper {
    pub(crate) fn new(g: &Geodesic, t0: f64, dt: f64) -> Self {
        let dr = g.zoom_pan.dr();
        let (exp_x, exp_neg_x) = exp_pm(dr * t0);
        let (exp_step, exp_neg_step) = exp_pm(dr * dt);
        Self {
            zoom_pan: g.zoom_pan,
            x0: dr * t0,
            dx: dr * dt,
            steps: 0.0,
            exp_x,
            exp_neg_x,
            exp_step,
            exp_neg_step,
            q: g.rotation.at(t0),
            turn_step: g.rotation.turn(dt),
        }
    }

    /// The camera at the current parameter.
    #[inline(always)]
    pub(crate) fn camera(&self) -> Camera {
        let x = self.x0 + self.steps * self.dx;
        let (m, s) = self.zoom_pan.from_exp(x, self.exp_x, self.exp_neg_x);
        Camera { m, s, q: self.q }
    }

    /// Moves on by `dt`.
    #[inline(always)]
    pub(crate) fn advance(&mut self) {
        self.steps += 1.0;
        self.exp_x *= self.exp_step;
        self.exp_neg_x *= self.exp_neg_step;
        self.q = self.turn_step * self.q;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::{DQuat, DVec3};

    fn cam(m: [f64; 3], s: f64, axis: [f64; 3], angle: f64) -> Camera {
        Camera { m: DVec3::from_array(m), s, q: DQuat::from_axis_angle(DVec3::from_array(axis).normalize(), angle) }
    }

    #[test]
    fn interpolates_endpoints_exactly() {
        let a = cam([1.0, 2.0, 3.0], 0.8, [1.0, 0.0, 0.0], 0.3);
        let b = cam([4.0, -1.0, 2.5], 2.3, [0.0, 1.0, 0.2], 1.1);
        let g = Geodesic::new(a, b, PAPER_RHO);
        assert_eq!(g.at(0.0), a);
        assert_eq!((g.at(1.0).m, g.at(1.0).s), (b.m, b.s));
        assert!(crate::rotation::angle_between(g.at(1.0).q, b.q) == 0.0);
        // And nearly exactly through the closed form just beside them.
        let near = g.at(1.0 - 1e-12);
        assert!((near.m - b.m).length() < 1e-10 && (near.s - b.s).abs() < 1e-10);
    }

    #[test]
    fn stepper_follows_the_closed_form() {
        let a = cam([1.0, 2.0, 3.0], 0.8, [1.0, 0.0, 0.0], 0.3);
        let b = cam([40.0, -1.0, 2.5], 0.02, [0.0, 1.0, 0.2], 2.9);
        for g in [Geodesic::new(a, b, PAPER_RHO), Geodesic::new(a, Camera { m: a.m, ..b }, PAPER_RHO)] {
            let (t0, dt) = (-0.7, 0.05);
            let mut stepper = GeodesicStepper::new(&g, t0, dt);
            for k in 0..STEPPER_RESEED {
                let t = t0 + dt * k as f64;
                let (got, want) = (stepper.camera(), g.at(t));
                let scale = want.s.max(want.m.length());
                assert!((got.m - want.m).length() < 1e-13 * scale, "m at {t}");
                assert!((got.s - want.s).abs() < 1e-13 * want.s, "s at {t}");
                assert!(crate::rotation::angle_between(got.q, want.q) < 1e-13, "R at {t}");
                stepper.advance();
            }
        }
    }

    #[test]
    fn distance_is_zero_for_identical_cameras() {
        let a = cam([1.0, 2.0, 3.0], 0.8, [1.0, 0.0, 0.0], 0.3);
        assert_eq!(distance(&a, &a, PAPER_RHO), 0.0);
    }

    #[test]
    fn pure_zoom_is_exponential_in_s() {
        let a = cam([0.0; 3], 1.0, [0.0, 1.0, 0.0], 0.0);
        let b = cam([0.0; 3], 1e12, [0.0, 1.0, 0.0], 0.0);
        let g = Geodesic::new(a, b, PAPER_RHO);
        let mid = g.at(0.5);
        assert!((mid.s - 1e6).abs() < 1e-9 * 1e6, "s(½) = {}", mid.s);
        assert!((g.distance() - (1e12f64).ln() / 2.0).abs() < 1e-14);
    }

    #[test]
    fn scale_invariance() {
        let a = cam([1.0, 2.0, 3.0], 0.8, [1.0, 0.0, 0.0], 0.3);
        let b = cam([4.0, -1.0, 2.5], 2.3, [0.0, 1.0, 0.2], 1.1);
        let g = Geodesic::new(a, b, PAPER_RHO);
        for scale in [1e-9, 1e9] {
            let sa = Camera { m: a.m * scale, s: a.s * scale, q: a.q };
            let sb = Camera { m: b.m * scale, s: b.s * scale, q: b.q };
            let gs = Geodesic::new(sa, sb, PAPER_RHO);
            assert!((gs.distance() - g.distance()).abs() < 1e-13);
            for t in [-0.5, 0.25, 0.7, 1.5] {
                let (c, cs) = (g.at(t), gs.at(t));
                assert!((cs.m / scale - c.m).length() < 1e-13 * c.m.length().max(c.s), "m at {t}");
                assert!((cs.s / scale - c.s).abs() < 1e-13 * c.s, "s at {t}");
            }
        }
    }

    #[test]
    fn larger_rho_zooms_out_further() {
        let a = cam([0.0, 0.0, 0.0], 1.0, [0.0, 1.0, 0.0], 0.0);
        let b = cam([10.0, 0.0, 0.0], 1.0, [0.0, 1.0, 0.0], 0.0);
        let s_mid = |rho| Geodesic::new(a, b, rho).at(0.5).s;
        assert!(s_mid(1.0) < s_mid(PAPER_RHO) && s_mid(PAPER_RHO) < s_mid(3.0));
        // Symmetric case: the middle of m is the middle of the segment for every ρ.
        for rho in [0.1, 1.0, PAPER_RHO, 10.0] {
            let m = Geodesic::new(a, b, rho).at(0.5).m;
            assert!((m.x - 5.0).abs() < 1e-12, "rho {rho}: m = {m:?}");
        }
    }
}
