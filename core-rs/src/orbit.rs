//! Orbit and spiral shots: keyframes around a centre whose geodesic
//! Catmull-Rom stays within a tolerance of the ideal curve.
//!
//! # The ideal curve
//!
//! Around the centre `c` with the unit axis `n` (the shot's up), from the
//! unit reference direction `e₁ ⊥ n` (where the orbit starts), `e₂ = n × e₁`:
//!
//! `eye(θ) = c + R(θ)·(cos φ·(cos θ·e₁ + sin θ·e₂) + sin φ·n)`, `R(θ) = r·Z^(θ/Θ)`
//!
//! for `θ` from 0 to `Θ = ±2π·turns` (the sign is the direction), elevation
//! `φ` and the distance factor `Z` over the shot (1: an orbit; ≠ 1: a
//! logarithmic spiral, zooming in or out). The camera looks at `c` with up
//! `n`.
//!
//! # Why the spline stays on the ideal curve
//!
//! Two orbit cameras share `m = c`; their rotations differ by a rotation about
//! `n` (the camera frame is turned about the world axis), and their scales by
//! the factor of `R`. The geodesic (Eqs. 26, 36) is then a constant-speed
//! rotation about `n` with `m` fixed and `ln s` linear: exactly an arc of the
//! circle (or of the logarithmic spiral), as long as the turn between
//! neighbours stays below π (the shortest rotation must go the orbit's way).
//! Every level of the pyramid joins such cameras, so the whole geodesic
//! Catmull-Rom — open or closed — lies on the ideal curve; only its pace can
//! differ (the open ends ease in and out, Eqs. 38/39). The deviation measured
//! below is that of rounding (about 1e-15) for every orbit this module makes;
//! the measurement guards the claim and chooses the count for specs where it
//! would not hold.
//!
//! # Keyframes
//!
//! `N` keyframes equally spaced in `θ` with `R` geometric in `θ` are equally
//! spaced in the paper's metric (the curve is self-similar: each step is the
//! same camera motion at another scale, and the metric is scale invariant), so
//! their times are equally spaced too and the perceived speed is even for any
//! `Z` (1e-12 ≤ Z ≤ 1e12). One full turn of an orbit (`turns = 1`, `Z = 1`)
//! is a closed path (`CatmullRom::closed`, `N` keyframes, the loop back to
//! the first); otherwise the path is open with `N + 1` keyframes, both ends on
//! the ideal curve.
//!
//! # Deviation
//!
//! [`orbit_deviation`] samples the spline ([`SAMPLES_PER_SEGMENT`] per
//! segment) and measures at each sample the eye's distance from the ideal
//! curve at the same azimuth, relative to `R` there: scale free, so a spiral
//! over 24 decades is measured as evenly as an orbit. [`orbit`] takes the
//! fewest keyframes whose deviation is within the tolerance: it doubles `N`
//! until the tolerance holds, then bisects (the deviation falls with `N`).

use crate::camera::{focal_from_vfov, Camera};
use crate::spline::CatmullRom;
use glam::DVec3;
use std::f64::consts::TAU;

/// Samples per segment where the deviation is measured (the deviation peaks
/// once per segment, between keyframes; 32 resolve the peak to < 1 % of it).
pub const SAMPLES_PER_SEGMENT: usize = 32;
/// Fewest keyframes per full turn: a keyframe every quarter turn keeps every
/// neighbour's turn (and every extrapolation of the pyramid, up to twice it)
/// below π, and editing one keyframe reshapes a quarter of the orbit.
pub const MIN_KEYS_PER_TURN: f64 = 4.0;
/// Most keyframes an orbit may take (the document's limit).
pub const MAX_ORBIT_KEYS: usize = 1000;
/// Largest and smallest distance factor of a spiral (zoom in or out by up to 10¹²).
pub const MAX_ZOOM_FACTOR: f64 = 1e12;

/// What the user asks for (module docs for the symbols).
#[derive(Clone, Copy, Debug)]
pub struct OrbitSpec {
    /// The centre `c` (the POI of every keyframe).
    pub center: DVec3,
    /// The axis `n`, unit (the keyframes' up).
    pub axis: DVec3,
    /// Where the orbit starts: any direction not parallel to the axis (projected to `e₁`).
    pub start: DVec3,
    /// Distance from the centre at the start, `r` (> 0).
    pub radius: f64,
    /// Elevation `φ` above the plane ⊥ axis, radians, in (−π/2, π/2).
    pub elevation: f64,
    /// Number of turns (> 0).
    pub turns: f64,
    /// +1 counter-clockwise seen from above (along −n), −1 clockwise.
    pub direction: f64,
    /// Distance factor `Z` from the start to the end (1: orbit).
    pub zoom: f64,
    /// Seconds from the first to the last keyframe (a loop: to the loop end).
    pub duration: f64,
    /// Vertical FOV, radians, and the output aspect (for `f`).
    pub vfov: f64,
    pub aspect: f64,
    pub rho: f64,
    /// Largest allowed deviation (relative to the distance, e.g. 1e-3).
    pub tolerance: f64,
}

/// One keyframe of an orbit: time, eye offset from the centre, up.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrbitKey {
    pub time: f64,
    pub offset: DVec3,
}

/// The generated shot.
#[derive(Clone, Debug)]
pub struct Orbit {
    pub keys: Vec<OrbitKey>,
    /// A closed loop: the last keyframe joins back to the first; `closing` is that segment's duration.
    pub closing: Option<f64>,
    /// The measured deviation of its spline (relative to the distance).
    pub deviation: f64,
}

impl OrbitSpec {
    /// Whether the shot is one full turn of an orbit (a closed loop).
    #[must_use]
    pub fn is_loop(&self) -> bool {
        self.turns == 1.0 && self.zoom == 1.0
    }

    fn sweep(&self) -> f64 {
        self.direction.signum() * TAU * self.turns
    }

    /// `(e₁, e₂)` of the module docs.
    fn frame(&self) -> (DVec3, DVec3) {
        let e1 = (self.start - self.axis * self.start.dot(self.axis)).normalize();
        (e1, self.axis.cross(e1))
    }

    /// The ideal eye offset at azimuth `theta` (radians from `e₁`).
    #[must_use]
    pub fn ideal_offset(&self, theta: f64) -> DVec3 {
        let (e1, e2) = self.frame();
        let (sp, cp) = self.elevation.sin_cos();
        let around = e1 * theta.cos() + e2 * theta.sin();
        (around * cp + self.axis * sp) * self.distance_at(theta)
    }

    /// `R(θ)`.
    fn distance_at(&self, theta: f64) -> f64 {
        self.radius * self.zoom.powf(theta / self.sweep())
    }

    /// `N` keyframes (a loop: `N` around the circle; otherwise `N + 1`, both ends included).
    #[must_use]
    pub fn keys(&self, n: usize) -> (Vec<OrbitKey>, Option<f64>) {
        let step = self.duration / n as f64;
        let count = if self.is_loop() { n } else { n + 1 };
        let keys = (0..count)
            .map(|k| {
                let x = k as f64 / n as f64;
                OrbitKey { time: if k == n { self.duration } else { self.duration * x }, offset: self.ideal_offset(self.sweep() * x) }
            })
            .collect();
        (keys, self.is_loop().then_some(step))
    }

    fn camera(&self, offset: DVec3) -> Camera {
        Camera::from_offset(self.center, offset, self.axis, focal_from_vfov(self.vfov, self.aspect))
    }

    /// The spline through `keys` (closed when `closing` is given).
    fn spline(&self, keys: &[OrbitKey], closing: Option<f64>) -> CatmullRom {
        let cameras: Vec<Camera> = keys.iter().map(|k| self.camera(k.offset)).collect();
        let knots: Vec<f64> = keys.iter().map(|k| k.time).collect();
        match closing {
            Some(dt) => CatmullRom::closed(&cameras, &knots, knots[knots.len() - 1] + dt, self.rho),
            None => CatmullRom::new(&cameras, &knots, self.rho),
        }
    }
}

/// The largest deviation of the spline through `keys` from the ideal curve
/// (module docs), relative to the distance.
#[must_use]
pub fn orbit_deviation(spec: &OrbitSpec, keys: &[OrbitKey], closing: Option<f64>) -> f64 {
    let spline = spec.spline(keys, closing);
    let f = focal_from_vfov(spec.vfov, spec.aspect);
    let (e1, e2) = spec.frame();
    let (first, last) = (spline.knots()[0], spline.knots()[spline.knots().len() - 1]);
    let count = SAMPLES_PER_SEGMENT * spline.segment_count();
    let times: Vec<f64> = (0..=count).map(|i| first + (last - first) * i as f64 / count as f64).collect();
    let mut worst: f64 = 0.0;
    // The azimuth unwrapped along the path, starting at 0 (the first keyframe is on e₁).
    let mut theta = 0.0;
    let mut previous = 0.0;
    spline.sample_sorted(&times, |_, camera| {
        // The eye's offset from the centre without forming the eye (an eye 4e-12
        // from a centre at 2 keeps only 4 digits as an absolute position).
        let offset = (camera.m - spec.center) + camera.eye_offset(f);
        let planar = offset - spec.axis * offset.dot(spec.axis);
        let azimuth = planar.dot(e2).atan2(planar.dot(e1));
        let mut turn = azimuth - previous;
        turn -= TAU * (turn / TAU).round();
        theta += turn;
        previous = azimuth;
        let ideal = spec.ideal_offset(theta);
        worst = worst.max((offset - ideal).length() / ideal.length());
    });
    worst
}

/// The orbit or spiral with the fewest keyframes within `spec.tolerance`
/// (module docs), or the most allowed ([`MAX_ORBIT_KEYS`]) with its deviation
/// when even those are not enough.
#[must_use]
pub fn orbit(spec: &OrbitSpec) -> Orbit {
    debug_assert!(spec.radius > 0.0 && spec.turns > 0.0 && spec.duration > 0.0 && spec.tolerance > 0.0);
    let count_limit = if spec.is_loop() { MAX_ORBIT_KEYS } else { MAX_ORBIT_KEYS - 1 };
    let fewest = ((MIN_KEYS_PER_TURN * spec.turns).ceil() as usize).clamp(2, count_limit);
    let within = |n: usize| {
        let (keys, closing) = spec.keys(n);
        let deviation = orbit_deviation(spec, &keys, closing);
        (deviation <= spec.tolerance, Orbit { keys, closing, deviation })
    };
    let (ok, mut best) = within(fewest);
    if ok {
        return best;
    }
    // Double until the tolerance holds, then bisect between the last miss and the hit.
    let mut miss = fewest;
    loop {
        let n = (miss * 2).min(count_limit);
        let (ok, shot) = within(n);
        if ok {
            best = shot;
            break;
        }
        if n == count_limit {
            return shot;
        }
        miss = n;
    }
    let mut hit = best.keys.len() - usize::from(!spec.is_loop());
    while hit - miss > 1 {
        let mid = (miss + hit) / 2;
        match within(mid) {
            (true, shot) => {
                hit = mid;
                best = shot;
            }
            (false, _) => miss = mid,
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geodesic::{distance, PAPER_RHO};

    fn spec(turns: f64, zoom: f64) -> OrbitSpec {
        OrbitSpec {
            center: DVec3::new(1.0, 0.5, -2.0),
            axis: DVec3::Y,
            start: DVec3::new(0.0, 0.3, 1.0),
            radius: 4.0,
            elevation: 0.3,
            turns,
            direction: 1.0,
            zoom,
            duration: 12.0,
            vfov: 0.8,
            aspect: 16.0 / 9.0,
            rho: PAPER_RHO,
            tolerance: 1e-3,
        }
    }

    #[test]
    fn one_full_turn_is_a_closed_loop_on_the_circle() {
        let s = spec(1.0, 1.0);
        let shot = orbit(&s);
        assert_eq!(shot.keys.len(), 4, "a keyframe every quarter turn");
        assert_eq!(shot.closing, Some(3.0), "the closing segment lasts as long as the others");
        assert!(shot.deviation < 1e-12, "deviation {}", shot.deviation);
        // Every keyframe lies on the circle: distance r, elevation φ.
        for k in &shot.keys {
            assert!((k.offset.length() - 4.0).abs() < 1e-12);
            assert!((k.offset.normalize().y - 0.3f64.sin()).abs() < 1e-12);
        }
    }

    #[test]
    fn open_orbits_take_a_keyframe_per_quarter_turn_and_end_on_the_circle() {
        for turns in [0.3, 1.25, 2.0, 5.0] {
            let shot = orbit(&spec(turns, 1.0));
            assert!(shot.closing.is_none(), "{turns} turns are not a loop");
            assert_eq!(shot.keys.len(), (4.0 * turns).ceil() as usize + 1, "{turns} turns");
            assert!(shot.deviation < 1e-12, "{turns} turns: deviation {}", shot.deviation);
            assert_eq!(shot.keys.last().unwrap().time, 12.0);
        }
    }

    #[test]
    fn the_deviation_sees_a_keyframe_off_the_circle() {
        let s = spec(1.0, 1.0);
        let (mut keys, closing) = s.keys(8);
        keys[3].offset *= 1.01;
        let d = orbit_deviation(&s, &keys, closing);
        assert!((0.009..0.011).contains(&d), "one keyframe 1 % out: deviation {d}");
    }

    #[test]
    fn a_spiral_over_24_decades_keeps_its_keyframes_evenly_spaced_in_the_metric() {
        for zoom in [1e-12, 1e12, 0.5] {
            let s = spec(1.5, zoom);
            let shot = orbit(&s);
            assert!(shot.deviation < 1e-12, "zoom {zoom}: deviation {}", shot.deviation);
            println!("zoom {zoom}: {} keyframes, deviation {:e}", shot.keys.len(), shot.deviation);
            let end = shot.keys.last().unwrap().offset.length();
            assert!((end / (4.0 * zoom) - 1.0).abs() < 1e-9, "zoom {zoom}: ends at distance {end}");
            let f = focal_from_vfov(s.vfov, s.aspect);
            let cams: Vec<Camera> = shot.keys.iter().map(|k| Camera::from_offset(s.center, k.offset, s.axis, f)).collect();
            let steps: Vec<f64> = cams.windows(2).map(|w| distance(&w[0], &w[1], PAPER_RHO)).collect();
            for d in &steps {
                assert!((d / steps[0] - 1.0).abs() < 1e-9, "zoom {zoom}: metric steps {steps:?}");
            }
        }
    }

    #[test]
    fn clockwise_turns_the_other_way() {
        let ccw = spec(0.25, 1.0).ideal_offset(spec(0.25, 1.0).sweep() * 0.5);
        let cw_spec = OrbitSpec { direction: -1.0, ..spec(0.25, 1.0) };
        let cw = cw_spec.ideal_offset(cw_spec.sweep() * 0.5);
        let (e1, e2) = spec(0.25, 1.0).frame();
        assert!(ccw.dot(e2) > 0.0 && cw.dot(e2) < 0.0 && (ccw.dot(e1) - cw.dot(e1)).abs() < 1e-12);
    }
}
