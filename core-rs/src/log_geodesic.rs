//! Geodesics between cameras whose scale is given by its logarithm: the
//! zoom-and-pan path of Eqs. (27)–(34) (see `crate::zoom_pan`) and the
//! rotation of Eq. (26), valid for scales far outside the `f64` range.
//!
//! # Why
//!
//! The Catmull-Rom pyramid (Sec. 4.5) extrapolates its level-1 geodesics to
//! parameters as large as the ratio of neighbouring knot intervals. Along a
//! zoom-and-pan half circle, `s` falls like `e^{−|Δr·t|}`, so at a knot ratio
//! of a few dozen a level-1 camera can have `s = 10^{−400}` while the level-2
//! and level-3 cameras built from it — the path itself — are ordinary numbers.
//! With `ln s` carried instead of `s`, the pyramid stays exact there; the path
//! leaves `f64` only where the path itself does.
//!
//! # Form
//!
//! A pair is measured in its own unit `λ = max(s0, s1, κd)` (the metric is
//! scale invariant): `σ_i = s_i/λ ≤ 1` (possibly below the `f64` range, kept
//! as `ln σ_i`), `δ = d/λ`. Then `p_i = σ_i·b_i` (Eq. 28 times `σ_i`) is
//! ordinary, `r_i = −asinh(p_i/σ_i)` is taken as `−(ln 2|p_i| − ln σ_i)·sign p_i`
//! where `p_i/σ_i` overflows, and with `y = r0 + Δr·t`, `S = σ0·cosh r0`:
//!
//! * `ln s = ln λ + ln 2S − |y| − ln(1 + e^{−2|y|})`   (Eq. 30, `s = S·sech y`)
//! * `m = m0 + λ·(σ0/κ)·sinh(Δr·t)/cosh y · dir`         (Eq. 31), with numerator
//!   and denominator multiplied by `2e^{−|Δr·t|}` so no factor exceeds 1; or,
//!   when `|r0|` is beyond the `exp` range, `m = m0 + λ·(S·tanh y + p0)/κ · dir`
//!   (from the half circle's centre; exact to `eps·λS`, the pair's own scale).

use crate::camera::Camera;
use crate::rotation::RotationGeodesic;
use glam::{DQuat, DVec3};
use std::f64::consts::LN_2;

/// Beyond this `|b|`, `e^{∓r}` leave the range where products of them are safe
/// (`|r| ≈ ln 2|b| ≈ 691`), so `r` is taken in log form.
pub(crate) const B_LOG_FORM: f64 = 1e300;
/// `|r0|` below which `e^{±r0}` are normal numbers and the factored form of `m` applies.
const R_FACTORED: f64 = 690.0;

/// A camera `(m, ln s, R)`; `ln s` may lie outside the range of `ln f64`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct LogCamera {
    pub m: DVec3,
    pub ln_s: f64,
    pub q: DQuat,
}

impl LogCamera {
    /// The ordinary camera; `s` is 0 or ∞ where `ln s` is beyond the `f64` range.
    pub(crate) fn to_camera(self) -> Camera {
        Camera { m: self.m, s: self.ln_s.exp(), q: self.q }
    }
}

/// The `(m, s)` part in log form.
#[derive(Clone, Copy, Debug)]
pub(crate) enum LogZoomPan {
    /// `d = 0` or negligible: `ln s(t) = ln s0 + Δr·t`, `m(t) = m0` (Eqs. 33–34).
    Zoom { m0: DVec3, ln_s0: f64, dr: f64 },
    Pan(LogPan),
}

/// A zoom-and-pan half circle in the pair's unit `λ` (module docs). Only what
/// cannot be derived cheaply is stored (it is evaluated rarely, but copied with
/// every geodesic).
#[derive(Clone, Copy, Debug)]
pub(crate) struct LogPan {
    pub(crate) m0: DVec3,
    pub(crate) dir: DVec3,
    /// `ln λ`.
    pub(crate) ln_lambda: f64,
    /// `ln σ0 = ln(s0/λ)` (σ0 itself may be below the `f64` range).
    pub(crate) ln_sigma0: f64,
    /// `p0 = σ0·b0`.
    pub(crate) p0: f64,
    pub(crate) r0: f64,
    pub(crate) dr: f64,
    pub(crate) inv_kappa: f64,
}

impl LogZoomPan {
    /// The path from `(m0, ln s0)` to `(m1, ln s1)` for `κ > 0`; any finite `ln s`
    /// (non-finite input gives a non-finite path, never a panic).
    pub(crate) fn new(m0: DVec3, ln_s0: f64, m1: DVec3, ln_s1: f64, kappa: f64) -> Self {
        debug_assert!(kappa > 0.0);
        let delta = m1 - m0;
        let d = delta.length();
        let zoom = Self::Zoom { m0, ln_s0, dr: ln_s1 - ln_s0 };
        if d == 0.0 || !d.is_finite() {
            return zoom;
        }
        let ln_lambda = ln_s0.max(ln_s1).max((kappa * d).ln());
        let (ln_sigma0, ln_sigma1) = (ln_s0 - ln_lambda, ln_s1 - ln_lambda);
        let (sigma0, sigma1) = (ln_sigma0.exp(), ln_sigma1.exp());
        let delta_n = (d.ln() - ln_lambda).exp();
        let g = (sigma1 - sigma0) * (sigma1 + sigma0) * (0.5 / kappa) / delta_n;
        let h = 0.5 * kappa * delta_n;
        let (p0, p1) = (g + h, g - h);
        if !(p0.is_finite() && p1.is_finite()) {
            return zoom; // δ negligible against the scales
        }
        let huge = |p: f64, sigma: f64| sigma == 0.0 || p.abs() > B_LOG_FORM * sigma;
        let (huge0, huge1) = (huge(p0, sigma0), huge(p1, sigma1));
        if huge0 && huge1 && (p0 > 0.0) == (p1 > 0.0) {
            return zoom; // d negligible against both scales: Eqs. (33)–(34)
        }
        let (r0, r1) = (r_of(p0, sigma0, ln_sigma0, huge0), r_of(p1, sigma1, ln_sigma1, huge1));
        Self::Pan(LogPan { m0, dir: delta / d, ln_lambda, ln_sigma0, p0, r0, dr: r1 - r0, inv_kappa: 1.0 / kappa })
    }

    /// `Δr` (Eq. 29; `ln(s1/s0)` for the zoom).
    pub(crate) fn dr(&self) -> f64 {
        match self {
            Self::Zoom { dr, .. } => *dr,
            Self::Pan(p) => p.dr,
        }
    }

    /// `(m, ln s)` at `x = Δr·t`.
    pub(crate) fn at_x(&self, x: f64) -> (DVec3, f64) {
        match self {
            Self::Zoom { m0, ln_s0, .. } => (*m0, ln_s0 + x),
            Self::Pan(p) => p.at_x(x),
        }
    }
}

impl LogPan {
    /// `(m, ln s)` at `x = Δr·t`, Eqs. (30)–(32) in the form of the module docs.
    pub(crate) fn at_x(&self, x: f64) -> (DVec3, f64) {
        let sigma0 = self.ln_sigma0.exp();
        let top = sigma0.hypot(self.p0); // S = σ0·cosh r0
        let y = self.r0 + x;
        let e2y = (-2.0 * y.abs()).exp(); // ≤ 1
        let ln_s = self.ln_lambda + (2.0 * top).ln() - y.abs() - e2y.ln_1p();
        let offset = if self.r0.abs() > R_FACTORED {
            let tanh_y = ((1.0 - e2y) / (1.0 + e2y)).copysign(y);
            (top * tanh_y + self.p0) * self.inv_kappa
        } else {
            // sinh(x)/cosh(r0 + x) with both multiplied by 2·e^{−|x|}.
            let (exp_r0, exp_neg_r0) = (self.r0.exp(), (-self.r0).exp());
            let e2x = (-2.0 * x.abs()).exp();
            let ratio = if x >= 0.0 {
                -(-2.0 * x).exp_m1() / (exp_r0 + exp_neg_r0 * e2x)
            } else {
                (2.0 * x).exp_m1() / (exp_r0 * e2x + exp_neg_r0)
            };
            sigma0 * self.inv_kappa * ratio
        };
        let m = if offset == 0.0 { self.m0 } else { self.m0 + (self.ln_lambda.exp() * offset) * self.dir };
        (m, ln_s)
    }
}

/// `r = −asinh(p/σ)` (Eq. 29 with `b = p/σ`), in log form when `huge` (`p/σ` beyond [`B_LOG_FORM`] or σ = 0).
pub(crate) fn r_of(p: f64, sigma: f64, ln_sigma: f64, huge: bool) -> f64 {
    if huge {
        // asinh|b| = ln 2|b| + O(b⁻²), exact in f64 beyond 1e8.
        -(LN_2 + p.abs().ln() - ln_sigma).copysign(p)
    } else {
        -(p / sigma).asinh()
    }
}

/// A geodesic between two [`LogCamera`]s.
#[derive(Clone, Copy, Debug)]
pub(crate) struct LogGeodesic {
    zoom_pan: LogZoomPan,
    rotation: RotationGeodesic,
}

impl LogGeodesic {
    pub(crate) fn new(c0: &LogCamera, c1: &LogCamera, kappa: f64) -> Self {
        Self {
            zoom_pan: LogZoomPan::new(c0.m, c0.ln_s, c1.m, c1.ln_s, kappa),
            rotation: RotationGeodesic::new(c0.q, c1.q),
        }
    }

    /// The camera at parameter `t` (any real `t`).
    pub(crate) fn at(&self, t: f64) -> LogCamera {
        let (m, ln_s) = self.zoom_pan.at_x(self.zoom_pan.dr() * t);
        LogCamera { m, ln_s, q: self.rotation.at(t) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geodesic::Geodesic;

    fn cam(m: [f64; 3], s: f64, angle: f64) -> Camera {
        Camera { m: DVec3::from_array(m), s, q: DQuat::from_axis_angle(DVec3::new(0.3, 1.0, 0.2).normalize(), angle) }
    }

    fn log(c: &Camera) -> LogCamera {
        LogCamera { m: c.m, ln_s: c.s.ln(), q: c.q }
    }

    /// Where both apply, the log form is the ordinary geodesic.
    #[test]
    fn agrees_with_the_ordinary_geodesic() {
        let pairs = [
            (cam([0.0, 0.0, 0.0], 1.0, 0.0), cam([3.0, 1.0, 0.0], 0.2, 0.6)),
            (cam([1.0, 2.0, 3.0], 0.8, 0.3), cam([40.0, -1.0, 2.5], 0.02, 2.9)),
            (cam([0.0, 0.0, 0.0], 1e-3, 0.1), cam([1e-9, 0.0, 0.0], 2.0, 0.2)),
            (cam([5.0, 5.0, 5.0], 2.0, 0.1), cam([5.0, 5.0, 5.0], 7.0, 1.2)),
            (cam([1e12, 0.0, 0.0], 3e9, 0.1), cam([1e12, 2e9, 0.0], 1e11, -0.4)),
        ];
        for (a, b) in pairs {
            let (g, lg) = (Geodesic::new(a, b, 2f64.sqrt()), LogGeodesic::new(&log(&a), &log(&b), 2.0));
            for t in [-3.0, -0.5, 0.0, 0.1, 0.5, 0.9, 1.0, 2.0, 7.0] {
                let (want, got) = (g.at(t), lg.at(t));
                let scale = want.s.max(want.m.length()).max(a.s).max(b.s);
                assert!((got.ln_s.exp() - want.s).abs() <= 1e-12 * want.s, "s at {t}: {} vs {}", got.ln_s.exp(), want.s);
                assert!((got.m - want.m).length() <= 1e-12 * scale, "m at {t}: {:?} vs {:?}", got.m, want.m);
                assert!(crate::rotation::angle_between(got.q, want.q) < 1e-12, "R at {t}");
            }
        }
    }

    /// Scales far below `f64` (`ln s = −2000`): a pure zoom stays exponential in
    /// `s`, and a pan of `d = 1` is the half circle of radius `d/2`, topping out at
    /// `s = κd/2` half way between its feet.
    #[test]
    fn scales_beyond_f64() {
        let low = |x: f64, ln_s: f64| LogCamera { m: DVec3::new(x, 0.0, 0.0), ln_s, q: DQuat::IDENTITY };
        let zoom = LogGeodesic::new(&low(0.0, -2000.0), &low(0.0, -2010.0), 2.0);
        assert!((zoom.at(0.5).ln_s + 2005.0).abs() < 1e-12 && (zoom.at(3.0).ln_s + 2030.0).abs() < 1e-12);
        let pan = LogGeodesic::new(&low(0.0, -2000.0), &low(1.0, -2000.0), 2.0);
        let LogZoomPan::Pan(p) = pan.zoom_pan else { panic!("expected a pan") };
        let top = pan.at(-p.r0 / p.dr);
        assert!((top.m.x - 0.5).abs() < 1e-12 && top.ln_s.abs() < 1e-12, "top {top:?}");
        let end = pan.at(1.0);
        assert!((end.m.x - 1.0).abs() < 1e-12 && (end.ln_s + 2000.0).abs() < 1e-9, "end {end:?}");
    }

    /// A camera far nearer the plane s = 0 than the other joins it along the
    /// half circle from its foot (the pyramid case), not as a pure zoom.
    #[test]
    fn a_camera_at_the_foot_joins_along_the_half_circle() {
        let foot = LogCamera { m: DVec3::ZERO, ln_s: -1500.0, q: DQuat::IDENTITY };
        let top = LogCamera { m: DVec3::X, ln_s: 0.0, q: DQuat::IDENTITY };
        let lg = LogGeodesic::new(&foot, &top, 2.0);
        assert!(matches!(lg.zoom_pan, LogZoomPan::Pan(_)));
        let end = lg.at(1.0);
        assert!((end.m - top.m).length() < 1e-12 && end.ln_s.abs() < 1e-12, "end {end:?}");
        let start = lg.at(0.0);
        assert!(start.m.length() < 1e-12 && (start.ln_s + 1500.0).abs() < 1e-9, "start {start:?}");
        // Metric length ≈ |ln s| ratio (Δr/κ ≈ 1500/2 + O(1)), and half way the scale is e^{−750}-ish.
        let mid = lg.at(0.5);
        assert!(mid.ln_s < -700.0 && mid.ln_s > -800.0 && mid.m.x >= 0.0 && mid.m.x < 1e-100, "mid {mid:?}");
    }
}
