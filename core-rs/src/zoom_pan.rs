//! The `(m, s)` part of a geodesic: van Wijk & Nuij's zoom-and-pan path,
//! Sec. 4.4.2 (Eqs. 27–34), for zoom-out amount ρ (`κ = ρ²`, `d = |m1 − m0|`):
//!
//! * `b_i = (s1² − s0² + (−1)^i κ² d²) / (2κ s_i d)`          (Eq. 28 for κ = 2)
//! * `r_i = −asinh(b_i)`                                        (Eq. 29, exact form)
//! * `s(t) = s0 cosh(r0) / cosh(r0 + Δr·t)`                     (Eq. 30)
//! * `m(t) = (s0/κ) sinh(Δr·t) / cosh(r0 + Δr·t)`               (Eq. 31, non-cancelling form)
//! * `d = 0`: `s(t) = s0·e^{Δr·t}`, `Δr = ln(s1/s0)`, `m(t) = m0`  (Eqs. 33–34)
//!
//! In the half-space `(m, s/κ)` the path is a half circle standing on the
//! plane `s = 0`, with centre `m0 + (s0·b0/κ)·dir` and radius `s0·cosh(r0)/κ`;
//! `y = r0 + Δr·t` runs along it from one foot (`y → −∞`) to the other.
//!
//! # Numerics
//!
//! No thresholds on `d` or `s`: the metric is scale invariant.
//!
//! * **Fast form** (every ordinary evaluation): `e^{r0}`, `e^{−r0}` are formed
//!   from `b0` without cancellation (`1/(√(1+b²) + b)` for `b > 0`), `Δr` takes
//!   one logarithm and each evaluation one `exp`, `e^{Δr·t}`. This makes
//!   Eq. (40) unnecessary.
//! * **Log form** (`crate::log_geodesic`), where the fast form leaves the `f64`
//!   range: far extrapolation (the Catmull-Rom pyramid evaluates level-1
//!   geodesics at parameters up to the knot ratio, where `e^{Δr·t}` overflows
//!   although `s(t)` may not), and pairs whose scales differ by hundreds of
//!   orders of magnitude (`b_i` overflows). It returns `s = 0` or `∞` only
//!   where the true `s(t)` is outside `f64`, and `m` always finite.
//! * The limit `d = 0` (Eqs. 33–34) is used only when `d` is exactly zero or
//!   so small against *both* scales that `b0` and `b1` overflow together.

use crate::camera::Camera;
use crate::log_geodesic::{r_of, LogPan, LogZoomPan, B_LOG_FORM};
use glam::DVec3;

/// The quantities of Eqs. (28)–(29) for a pair with `d > 0`, for inspection
/// (the reference vectors list them).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ZoomPanParameters {
    /// `d = |m1 − m0|`.
    pub d: f64,
    /// `b0, b1` (Eq. 28); infinite where they overflow `f64`.
    pub b: [f64; 2],
    /// `r_i = −asinh(b_i)` (Eq. 29), exact also where `b_i` overflows.
    pub r: [f64; 2],
}

impl ZoomPanParameters {
    /// Eqs. (28)–(29) for `c0`, `c1` and `κ`; `None` when `d = 0`.
    #[must_use]
    pub fn of(c0: &Camera, c1: &Camera, kappa: f64) -> Option<Self> {
        let d = (c1.m - c0.m).length();
        if d == 0.0 {
            return None;
        }
        let g = (c1.s - c0.s) * (c1.s + c0.s) * (0.5 / kappa) / d;
        let h = 0.5 * kappa * d;
        let (p, s) = ([g + h, g - h], [c0.s, c1.s]);
        let b = [p[0] / s[0], p[1] / s[1]];
        let r = [0, 1].map(|i| r_of(p[i], s[i], s[i].ln(), !(b[i].abs() <= B_LOG_FORM)));
        Some(Self { d, b, r })
    }
}

/// The `(m, s)` part of a geodesic, Eqs. (27)–(34).
#[derive(Clone, Copy, Debug)]
pub(crate) enum ZoomPan {
    /// `d = 0`: pure zoom, `s(t) = s0·exp(Δr·t)`, `m(t) = m0` (Eqs. 33–34).
    Zoom { m0: DVec3, s0: f64, dr: f64 },
    /// `d > 0`: Eqs. (30)–(32) in the fast form.
    Pan(Pan),
    /// `d > 0` with `|b_i|` beyond [`B_LOG_FORM`]: the log form throughout.
    Log(LogZoomPan),
}

/// A zoom-and-pan half circle in the fast form, Eqs. (30)–(32).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Pan {
    m0: DVec3,
    /// Unit direction from `m0` to `m1`.
    dir: DVec3,
    /// `2·s0·cosh(r0)`.
    two_s0_c0: f64,
    /// `2·s0/κ`.
    two_s0_over_k: f64,
    /// `e^{r0}` and `e^{−r0}`.
    exp_r0: f64,
    exp_neg_r0: f64,
    dr: f64,
}

impl ZoomPan {
    /// The `(m, s)` path from `c0` to `c1`; preconditions: `s0, s1` positive, normal, finite; `κ > 0`.
    #[inline(always)]
    pub(crate) fn new(c0: &Camera, c1: &Camera, kappa: f64) -> Self {
        let (s0, s1) = (c0.s, c1.s);
        debug_assert!(c0.is_representable() && c1.is_representable() && kappa > 0.0);
        let delta = c1.m - c0.m;
        let d = delta.length();
        let zoom = || Self::Zoom { m0: c0.m, s0, dr: (s1 / s0).ln() };
        if d == 0.0 {
            return zoom();
        }
        // Eq. (28), with s1² − s0² as a product and d² kept out of overflow.
        // Independent reciprocals instead of a chain of divisions (this setup runs
        // three times per sample inside the spline).
        let (inv_d, inv_s0, inv_s1) = (1.0 / d, 1.0 / s0, 1.0 / s1);
        let g = (s1 - s0) * (s1 + s0) * (0.5 / kappa) * inv_d;
        let h = 0.5 * kappa * d;
        let (b0, b1) = ((g + h) * inv_s0, (g - h) * inv_s1);
        if !(b0.abs() <= B_LOG_FORM && b1.abs() <= B_LOG_FORM) {
            return Self::extreme(c0, c1, kappa);
        }
        let c0h = cosh_from_sinh(b0); // cosh r0 = √(1+b0²)
        let (exp_r0, exp_neg_r0) = exp_pm_r(b0, c0h);
        let (exp_r1, _) = exp_pm_r(b1, cosh_from_sinh(b1));
        let ratio = exp_r1 * exp_neg_r0; // e^{r1 − r0}
        let dr = if ratio.is_finite() && ratio > 0.0 {
            ratio.ln()
        } else {
            b0.asinh() - b1.asinh() // r1 − r0 with r = −asinh(b)
        };
        Self::Pan(Pan {
            m0: c0.m,
            dir: delta * inv_d,
            two_s0_c0: 2.0 * s0 * c0h,
            two_s0_over_k: 2.0 * s0 / kappa,
            exp_r0,
            exp_neg_r0,
            dr,
        })
    }

    /// One scale negligible against `d` (a pan from near a foot of the half
    /// circle), or `d` negligible against both (the zoom limit): decided in log form.
    #[cold]
    #[inline(never)]
    fn extreme(c0: &Camera, c1: &Camera, kappa: f64) -> Self {
        match LogZoomPan::new(c0.m, c0.s.ln(), c1.m, c1.s.ln(), kappa) {
            LogZoomPan::Zoom { .. } => Self::Zoom { m0: c0.m, s0: c0.s, dr: (c1.s / c0.s).ln() },
            pan => Self::Log(pan),
        }
    }

    /// `Δr = r1 − r0` (Eq. 29), or `ln(s1/s0)` when `d = 0` (Eq. 33).
    pub(crate) fn dr(&self) -> f64 {
        match self {
            Self::Zoom { dr, .. } => *dr,
            Self::Pan(p) => p.dr,
            Self::Log(l) => l.dr(),
        }
    }

    /// `(m, s)` at parameter `t` (any real `t`); `s` is 0 or ∞ only where the
    /// true value is outside the `f64` range.
    #[inline(always)]
    pub(crate) fn at(&self, t: f64) -> (DVec3, f64) {
        let x = self.dr() * t;
        let (exp_x, exp_neg_x) = exp_pm(x);
        self.from_exp(x, exp_x, exp_neg_x)
    }

    /// `(m, ln s)` at parameter `t`, for scales beyond the `f64` range.
    pub(crate) fn at_ln(&self, t: f64) -> (DVec3, f64) {
        let x = self.dr() * t;
        match self {
            Self::Zoom { m0, s0, .. } => (*m0, s0.ln() + x),
            Self::Log(l) => l.at_x(x),
            Self::Pan(p) => match p.fast(exp_pm(x)) {
                Some((m, s)) => (m, s.ln()),
                None => p.to_log().at_x(x),
            },
        }
    }

    /// `(m, s)` at `x = Δr·t` given `e^{x}` and `e^{−x}` (possibly out of range).
    #[inline(always)]
    pub(crate) fn from_exp(&self, x: f64, exp_x: f64, exp_neg_x: f64) -> (DVec3, f64) {
        match self {
            Self::Zoom { m0, s0, .. } => {
                let s = s0 * exp_x;
                if s >= f64::MIN_POSITIVE && s.is_finite() {
                    (*m0, s)
                } else {
                    (*m0, zoom_out_of_range(*s0, x))
                }
            }
            Self::Pan(p) => match p.fast((exp_x, exp_neg_x)) {
                Some(ms) => ms,
                None => p.out_of_range(x),
            },
            Self::Log(l) => log_form(l, x),
        }
    }
}

/// `s0·e^x` with `e^x` out of range.
#[cold]
#[inline(never)]
fn zoom_out_of_range(s0: f64, x: f64) -> f64 {
    (s0.ln() + x).exp()
}

/// `(m, s)` of a log-form path at `x`.
#[cold]
#[inline(never)]
fn log_form(l: &LogZoomPan, x: f64) -> (DVec3, f64) {
    let (m, ln_s) = l.at_x(x);
    (m, ln_s.exp())
}

impl Pan {
    /// The fast form from `(e^{x}, e^{−x})`, or `None` where it leaves the `f64` range.
    #[inline(always)]
    fn fast(&self, (exp_x, exp_neg_x): (f64, f64)) -> Option<(DVec3, f64)> {
        // 2·cosh(r0 + x) = e^{r0}·e^{x} + e^{−r0}·e^{−x}.
        let inv_two_cosh = 1.0 / (self.exp_r0 * exp_x + self.exp_neg_r0 * exp_neg_x);
        let s = self.two_s0_c0 * inv_two_cosh; // Eq. (30)
        // sinh x = (e^x − e^{−x})/2; see `exp_pm` for its accuracy.
        let m = self.two_s0_over_k * 0.5 * (exp_x - exp_neg_x) * inv_two_cosh; // Eq. (31)
        (s >= f64::MIN_POSITIVE && m.is_finite()).then(|| (self.m0 + m * self.dir, s)) // Eq. (32)
    }

    /// `(m, s)` at `x` where the fast form leaves the `f64` range: the log form.
    #[cold]
    #[inline(never)]
    fn out_of_range(&self, x: f64) -> (DVec3, f64) {
        let (m, ln_s) = self.to_log().at_x(x);
        (m, ln_s.exp())
    }

    /// The same half circle in log form (unit `λ = 1`), for evaluations out of range.
    /// The fast form's fields give the rest: `2·cosh r0 = e^{r0} + e^{−r0}`,
    /// `2·b0 = e^{−r0} − e^{r0}`.
    #[cold]
    fn to_log(&self) -> LogPan {
        let s0 = self.two_s0_c0 / (self.exp_r0 + self.exp_neg_r0);
        let b0 = 0.5 * (self.exp_neg_r0 - self.exp_r0);
        LogPan {
            m0: self.m0,
            dir: self.dir,
            ln_lambda: 0.0,
            ln_sigma0: s0.ln(),
            p0: s0 * b0,
            r0: -b0.asinh(),
            dr: self.dr,
            inv_kappa: self.two_s0_over_k / (2.0 * s0),
        }
    }
}

/// `√(1 + b²)` (`cosh r` from `sinh r = −b`); `hypot` is slower and only needed against overflow.
fn cosh_from_sinh(b: f64) -> f64 {
    // Beyond 1e150, b² would overflow; there √(1+b²) = |b| to the last bit.
    const SQUARE_SAFE: f64 = 1e150;
    if b.abs() < SQUARE_SAFE {
        (1.0 + b * b).sqrt()
    } else {
        b.abs()
    }
}

/// `(e^{r}, e^{−r})` for `r = −asinh(b)`, given `cosh r = √(1+b²)`, without cancellation.
fn exp_pm_r(b: f64, cosh_r: f64) -> (f64, f64) {
    // e^{r} = √(1+b²) − b and e^{−r} = √(1+b²) + b; each is a difference for one sign of b.
    if b > 0.0 {
        (1.0 / (cosh_r + b), cosh_r + b)
    } else {
        (cosh_r - b, 1.0 / (cosh_r - b))
    }
}

/// `(e^{x}, e^{−x})` from one `exp`.
///
/// The `(m, s)` path uses `sinh x = (e^x − e^{−x})/2`, which loses relative
/// accuracy for small `|x|`, but its absolute error stays `≤ eps·cosh x`; that
/// makes the error of `m(t)` at most a few `eps·s(t)`: within every tolerance
/// that is relative to the scale.
pub(crate) fn exp_pm(x: f64) -> (f64, f64) {
    let e = x.exp();
    (e, 1.0 / e)
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DQuat;

    fn cam(m: [f64; 3], s: f64) -> Camera {
        Camera { m: DVec3::from_array(m), s, q: DQuat::IDENTITY }
    }

    #[test]
    fn exp_pm_gives_exp_and_sinh() {
        for x in [-30.0, -1.0, -1e-9, 0.0, 1e-12, 0.5, 20.0] {
            let (e, inv) = exp_pm(x);
            let s = 0.5 * (e - inv);
            assert!((inv * e - 1.0).abs() < 4.0 * f64::EPSILON);
            assert!((e - f64::exp(x)).abs() <= 4.0 * f64::EPSILON * f64::exp(x), "exp {x}");
            // Absolute accuracy relative to cosh x (see exp_pm).
            assert!((s - x.sinh()).abs() <= 4.0 * f64::EPSILON * x.cosh(), "sinh {x}: {s} vs {}", x.sinh());
        }
    }

    /// The log form agrees with the fast form wherever both apply.
    #[test]
    fn log_form_matches_the_fast_form() {
        let pairs = [
            (cam([0.0, 0.0, 0.0], 1.0), cam([3.0, 1.0, 0.0], 0.2)),
            (cam([1.0, 2.0, 3.0], 0.8), cam([40.0, -1.0, 2.5], 0.02)),
            (cam([0.0, 0.0, 0.0], 1e-3), cam([1e-9, 0.0, 0.0], 2.0)),
        ];
        for (a, b) in pairs {
            let ZoomPan::Pan(p) = ZoomPan::new(&a, &b, 2.0) else { panic!("expected a pan") };
            for t in [-3.0, -0.5, 0.1, 0.5, 0.9, 2.0, 7.0] {
                let x = p.dr * t;
                let (fast_m, fast_s) = p.fast(exp_pm(x)).expect("in range");
                let (m, ln_s) = p.to_log().at_x(x);
                let scale = fast_s.max(fast_m.length()).max(a.s);
                assert!((ln_s.exp() - fast_s).abs() <= 1e-13 * fast_s, "s at {t}: {} vs {fast_s}", ln_s.exp());
                assert!((m - fast_m).length() <= 1e-13 * scale, "m at {t}: {m:?} vs {fast_m:?}");
            }
        }
    }

    /// Far extrapolation (a knot ratio of 1e5) stays on the half circle: `s → 0`
    /// continuously towards its feet, `m` bounded, never NaN; `ln s` keeps going.
    #[test]
    fn far_extrapolation_stays_on_the_half_circle() {
        let (a, b) = (cam([0.0, 0.0, 0.0], 1.0), cam([3.0, 1.0, 0.0], 0.2));
        let zp = ZoomPan::new(&a, &b, 2.0);
        let ZoomPan::Pan(p) = zp else { panic!("expected a pan") };
        let log = p.to_log();
        let centre = p.m0 + log.p0 * log.inv_kappa * p.dir;
        let radius = 0.5 * p.two_s0_c0 * log.inv_kappa;
        let mut last_ln_s = f64::INFINITY;
        for t in [40.0, 300.0, 1e4, 1e5] {
            let (m, s) = zp.at(t);
            assert!(m.is_finite() && s.is_finite() && s >= 0.0, "t = {t}: {m:?}, {s}");
            let on_circle = ((m - centre).length_squared() + (s * log.inv_kappa).powi(2)).sqrt();
            assert!((on_circle - radius).abs() < 1e-12 * radius, "t = {t}: off the half circle");
            let (_, ln_s) = zp.at_ln(t);
            assert!(ln_s < last_ln_s && ln_s.is_finite(), "ln s({t}) = {ln_s}");
            last_ln_s = ln_s;
        }
        for t in [-1e5, -300.0, -40.0] {
            let (m, s) = zp.at(t);
            assert!(m.is_finite() && s.is_finite() && s >= 0.0, "t = {t}: {m:?}, {s}");
        }
    }

    /// A camera hundreds of orders of magnitude nearer the plane s = 0 than the
    /// other (b0 overflows, b1 does not) is a pan from near the half circle's
    /// foot, not the pure zoom of d = 0.
    #[test]
    fn extreme_scale_pairs_are_pans_not_zooms() {
        let (a, b) = (cam([0.0, 0.0, 0.0], 1e-305), cam([1.0, 0.0, 0.0], 1.0));
        let zp = ZoomPan::new(&a, &b, 2.0);
        assert!(matches!(zp, ZoomPan::Log(LogZoomPan::Pan(_))));
        let (m_end, s_end) = zp.at(1.0);
        assert!((m_end - b.m).length() < 1e-12 && (s_end - b.s).abs() < 1e-12, "end {m_end:?}, {s_end}");
        let (m_start, s_start) = zp.at(0.0);
        assert!(m_start.length() < 1e-15 && (s_start / a.s - 1.0).abs() < 1e-12, "start {m_start:?}, {s_start:e}");
        // d negligible against both scales: the pure zoom of Eqs. (33)–(34).
        assert!(matches!(ZoomPan::new(&cam([0.0; 3], 1.0), &cam([1e-310, 0.0, 0.0], 2.0), 2.0), ZoomPan::Zoom { .. }));
    }
}
