//! Geodesic Catmull-Rom spline, Sec. 4.5.
//!
//! The Barry–Goldman pyramid (Barry & Goldman 1988; Yuksel et al. 2009) with
//! every linear interpolation replaced by the camera-space geodesic, including
//! extrapolation outside `[0, 1]`. For the segment `[t1, t2]` with cameras
//! `P0..P3` and knots `t0..t3`:
//!
//! * `A_i = geo(P_i, P_i+1, (t − t_i)/(t_i+1 − t_i))`, i = 0, 1, 2
//! * `B_0 = geo(A_0, A_1, (t − t0)/(t2 − t0))`, `B_1 = geo(A_1, A_2, (t − t1)/(t3 − t1))`
//! * `C = geo(B_0, B_1, (t − t1)/(t2 − t1))`
//!
//! End conditions are Eqs. (38)/(39): `c_−1 = c_0`, `t_−1 = 2t_0 − t_1`,
//! `c_n+1 = c_n`, `t_n+1 = 2t_n − t_n−1`. Two keyframes use the same pyramid
//! (the result is not the plain geodesic).
//!
//! # Closed paths (the periodic spline)
//!
//! [`CatmullRom::closed`] joins the last keyframe back to the first: it appends
//! a copy of the first camera at the closing knot `t_n` (after the last), and
//! the neighbours wrap around instead of the end conditions — the first
//! segment's `P0` is the last keyframe at `t_0 − (t_n − t_n−1)`, the closing
//! segment's `P3` is the second keyframe at `t_n + (t_1 − t_0)`. Every segment
//! is then an ordinary interior segment of the periodic keyframe sequence
//! (period `t_n − t_0`), so the path is C¹ across the seam exactly as at any
//! knot, and segments not adjacent to the seam (`2 ..= n − 3`) are those of the
//! open spline.
//!
//! Knots are in the caller's time unit (seconds in the editor, frames in the
//! reference vectors). The level-1 geodesics depend only on the keyframe pair
//! and are set up once per segment.

use crate::camera::Camera;
use crate::geodesic::{Geodesic, GeodesicStepper, STEPPER_RESEED};
use crate::lanes::F2;
use crate::log_geodesic::{LogCamera, LogGeodesic};
use crate::pair_pyramid::{path_pair, CameraPair};
use crate::rotation::rotation_between;
use glam::DQuat;

/// Whether two time steps are the same up to rounding of the sample times.
fn same_step(dt: f64, step: f64) -> bool {
    (dt - step).abs() <= 1e-9 * step
}

/// A sample time in segment `seg` with its level-1 cameras `A_i`.
struct Level1 {
    seg: usize,
    t: f64,
    a: [Camera; 3],
}

/// The three levels of the pyramid at one time, for inspection (gap detection).
#[derive(Clone, Copy, Debug)]
pub struct Pyramid {
    pub a: [Camera; 3],
    pub b: [Camera; 2],
    pub c: Camera,
}

/// One segment `[t1, t2]`: its four knots and its three level-1 geodesics.
#[derive(Clone, Copy, Debug)]
struct Segment {
    t: [f64; 4],
    level1: [Geodesic; 3],
}

/// A geodesic Catmull-Rom spline through keyframe cameras at given knots.
#[derive(Clone, Debug)]
pub struct CatmullRom {
    keys: Vec<Camera>,
    knots: Vec<f64>,
    /// The level-1 geodesics between consecutive keyframes (`n − 1`); each is
    /// set up once and copied into the (up to) three segments that use it.
    edges: Vec<Geodesic>,
    segments: Vec<Segment>,
    rho: f64,
    /// A closed path: `keys[last]` is `keys[0]` (at the closing knot) and neighbours wrap around.
    periodic: bool,
}

impl CatmullRom {
    /// The spline through `keys` at strictly increasing `knots` (same length, ≥ 2).
    ///
    /// Preconditions are checked where user data enters (`crate::input`).
    #[must_use]
    pub fn new(keys: &[Camera], knots: &[f64], rho: f64) -> Self {
        let n = keys.len();
        debug_assert!(n >= 2 && knots.len() == n);
        debug_assert!(knots.windows(2).all(|w| w[0] < w[1]));
        Self::build(keys.to_vec(), knots.to_vec(), rho, false)
    }

    /// The closed (periodic) spline through `keys` at strictly increasing
    /// `knots` (same length, ≥ 2), joined back from the last keyframe to the
    /// first over `[knots[n−1], closing_knot]` (module docs). [`Self::keys`] and
    /// [`Self::knots`] then hold `n + 1` entries: the first camera again at
    /// `closing_knot`; there are `n` segments.
    #[must_use]
    pub fn closed(keys: &[Camera], knots: &[f64], closing_knot: f64, rho: f64) -> Self {
        debug_assert!(keys.len() >= 2 && knots.len() == keys.len());
        debug_assert!(closing_knot > knots[knots.len() - 1]);
        let mut keys = keys.to_vec();
        let mut knots = knots.to_vec();
        keys.push(keys[0]);
        knots.push(closing_knot);
        Self::build(keys, knots, rho, true)
    }

    fn build(keys: Vec<Camera>, knots: Vec<f64>, rho: f64, periodic: bool) -> Self {
        let n = keys.len();
        debug_assert!(n >= 2 && knots.len() == n);
        debug_assert!(knots.windows(2).all(|w| w[0] < w[1]));
        let edges = keys.windows(2).map(|w| Geodesic::new(w[0], w[1], rho)).collect();
        let mut spline = Self { keys, knots, edges, segments: Vec::with_capacity(n - 1), rho, periodic };
        spline.segments = (0..n - 1).map(|i| spline.segment(i)).collect();
        spline
    }

    /// Whether the path is closed ([`Self::closed`]).
    #[must_use]
    pub fn is_closed(&self) -> bool {
        self.periodic
    }

    /// Segment `i` from the keys, knots and edges, with the end conditions of
    /// Eqs. (38)/(39), or the wrapped neighbours of a closed path.
    fn segment(&self, i: usize) -> Segment {
        let (keys, knots, last) = (&self.keys, &self.knots, self.keys.len() - 1);
        // c_−1 = c_0 and c_n+1 = c_n: the geodesic from a keyframe to itself.
        // Closed: c_−1 = c_n−1 one closing interval before t_0, c_n+1 = c_1 one first interval after t_n.
        let (g01, t0) = match (i, self.periodic) {
            (0, false) => (Geodesic::new(keys[0], keys[0], self.rho), 2.0 * knots[0] - knots[1]),
            (0, true) => (self.edges[last - 1], knots[0] - (knots[last] - knots[last - 1])),
            _ => (self.edges[i - 1], knots[i - 1]),
        };
        let (g23, t3) = match (i + 1 == last, self.periodic) {
            (true, false) => (Geodesic::new(keys[last], keys[last], self.rho), 2.0 * knots[last] - knots[last - 1]),
            (true, true) => (self.edges[0], knots[last] + (knots[1] - knots[0])),
            _ => (self.edges[i + 1], knots[i + 2]),
        };
        Segment { t: [t0, knots[i], knots[i + 1], t3], level1: [g01, self.edges[i], g23] }
    }

    /// Sets up `edges` and then `segments` again (both ranges clamped to what exists).
    fn rebuild(&mut self, edges: std::ops::Range<usize>, segments: std::ops::RangeInclusive<usize>) {
        let n = self.keys.len();
        for j in edges.start..edges.end.min(n - 1) {
            self.edges[j] = Geodesic::new(self.keys[j], self.keys[j + 1], self.rho);
        }
        for i in *segments.start()..=(*segments.end()).min(n - 2) {
            self.segments[i] = self.segment(i);
        }
    }

    /// Segments whose pyramid uses keyframe `i`: `i − 2 ..= i + 1` (clamped);
    /// every segment of a closed path (its neighbours wrap around and its first
    /// keyframe is also its last, so an edit there reaches both ends).
    fn segments_using(&self, i: usize) -> std::ops::RangeInclusive<usize> {
        if self.periodic {
            return 0..=self.segments.len() - 1;
        }
        i.saturating_sub(2)..=(i + 1).min(self.segments.len() - 1)
    }

    /// After an edit of a closed path: the copy of the first keyframe follows
    /// it, and every edge and segment is set up again.
    fn rebuild_closed(&mut self) {
        let last = self.keys.len() - 1;
        self.keys[last] = self.keys[0];
        self.rebuild(0..last, 0..=last);
    }

    /// Replaces keyframe `i` (camera and knot; the knots must stay strictly
    /// increasing). Only the four segments that use it are set up again; returns them.
    pub fn replace_key(&mut self, i: usize, camera: Camera, knot: f64) -> std::ops::RangeInclusive<usize> {
        self.keys[i] = camera;
        self.knots[i] = knot;
        debug_assert!(self.knots.windows(2).all(|w| w[0] < w[1]));
        let changed = self.segments_using(i);
        if self.periodic {
            debug_assert!(i < self.keys.len() - 1, "the closing copy follows keyframe 0");
            self.rebuild_closed();
        } else {
            self.rebuild(i.saturating_sub(1)..i + 1, changed.clone());
        }
        changed
    }

    /// Inserts a keyframe as index `i` (the knots must stay strictly increasing).
    /// Returns the segments (new indices) that differ from before.
    pub fn insert_key(&mut self, i: usize, camera: Camera, knot: f64) -> std::ops::RangeInclusive<usize> {
        self.keys.insert(i, camera);
        self.knots.insert(i, knot);
        debug_assert!(self.knots.windows(2).all(|w| w[0] < w[1]));
        let placeholder = self.edges[i.min(self.edges.len() - 1)];
        self.edges.insert(i.min(self.edges.len()), placeholder);
        let seg = self.segments[i.min(self.segments.len() - 1)];
        self.segments.insert(i.min(self.segments.len()), seg);
        let changed = self.segments_using(i);
        if self.periodic {
            debug_assert!(i > 0 && i < self.keys.len() - 1, "a closed path inserts between its first keyframe and its closing copy");
            self.rebuild_closed();
        } else {
            self.rebuild(i.saturating_sub(1)..i + 1, changed.clone());
        }
        changed
    }

    /// Removes keyframe `i` (at least 3 keyframes). Returns the segments (new
    /// indices) that differ from before.
    pub fn remove_key(&mut self, i: usize) -> std::ops::RangeInclusive<usize> {
        debug_assert!(self.keys.len() >= 3);
        self.keys.remove(i);
        self.knots.remove(i);
        self.edges.remove(i.min(self.edges.len() - 1));
        self.segments.remove(i.min(self.segments.len() - 1));
        if self.periodic {
            debug_assert!(i > 0 && i < self.keys.len(), "a closed path keeps its first keyframe and its copy");
            self.rebuild_closed();
            return 0..=self.segments.len() - 1;
        }
        // Segments that used the removed keyframe: old i − 2 ..= i + 1, now i − 2 ..= i.
        let changed = i.saturating_sub(2)..=i.min(self.segments.len() - 1);
        self.rebuild(i.saturating_sub(1)..i, changed.clone());
        changed
    }

    /// The keyframe cameras (a closed path: the first again at the end).
    #[must_use]
    pub fn keys(&self) -> &[Camera] {
        &self.keys
    }

    /// The knots (keyframe times; a closed path: the closing knot at the end).
    #[must_use]
    pub fn knots(&self) -> &[f64] {
        &self.knots
    }

    /// Number of segments (keyframes − 1; a closed path: keyframes).
    #[must_use]
    pub fn segment_count(&self) -> usize {
        self.segments.len()
    }

    /// The segment that contains `t` (clamped to the first and last).
    #[must_use]
    pub fn segment_of(&self, t: f64) -> usize {
        // Interior knots belong to the segment on their right; the path is continuous there.
        let idx = self.knots.partition_point(|&k| k <= t);
        idx.saturating_sub(1).min(self.segments.len() - 1)
    }

    /// The camera at time `t`. Outside the knot range the end segments extrapolate.
    /// Not [`Camera::is_representable`] where the path itself leaves the `f64`
    /// range (`crate::limits`).
    #[must_use]
    pub fn at(&self, t: f64) -> Camera {
        let seg = self.segment_of(t);
        self.path_at(seg, t, &self.level1(seg, t))
    }

    /// The whole pyramid of segment `seg` at time `t`.
    #[must_use]
    pub fn pyramid_in(&self, seg: usize, t: f64) -> Pyramid {
        self.upper_levels(seg, t, self.level1(seg, t))
    }

    /// The rotations of levels 1 and 2 of segment `seg` at time `t`: the same
    /// quaternions as [`Self::pyramid_in`]'s `a` and `b`, without the `(m, s)`
    /// parts (all that gap detection reads, and five times cheaper).
    #[must_use]
    pub(crate) fn rotations_in(&self, seg: usize, t: f64) -> ([DQuat; 3], [DQuat; 2]) {
        let Segment { t: [t0, t1, t2, t3], level1: [g01, g12, g23] } = &self.segments[seg];
        let a = [g01.rotation_at((t - t0) / (t1 - t0)), g12.rotation_at((t - t1) / (t2 - t1)), g23.rotation_at((t - t2) / (t3 - t2))];
        let b = [rotation_between(a[0], a[1], (t - t0) / (t2 - t0)), rotation_between(a[1], a[2], (t - t1) / (t3 - t1))];
        (a, b)
    }

    /// How far the level-1 rotations of segment `seg` turn across it, radians:
    /// `Σ ξ_i·|Δu_i|` over its three geodesics, `Δu_i` the span of their
    /// parameter over `[t1, t2]` (large where neighbouring intervals are much
    /// shorter: the extrapolation). Bounds how fast the pyramid's relative
    /// rotations can change, so gap search sizes its grid by it.
    #[must_use]
    pub fn level1_turn(&self, seg: usize) -> f64 {
        let Segment { t: [t0, t1, t2, t3], level1 } = &self.segments[seg];
        let spans = [(t2 - t1) / (t1 - t0), 1.0, (t2 - t1) / (t3 - t2)];
        level1.iter().zip(spans).map(|(g, span)| g.rotation().angle() * span).sum()
    }

    /// The knots `t1`, `t2` of segment `seg`.
    #[must_use]
    pub fn segment_range(&self, seg: usize) -> (f64, f64) {
        (self.knots[seg], self.knots[seg + 1])
    }

    /// The level-1 cameras `A_i` of segment `seg` at time `t`.
    fn level1(&self, seg: usize, t: f64) -> [Camera; 3] {
        let Segment { t: [t0, t1, t2, t3], level1: [g01, g12, g23] } = &self.segments[seg];
        [g01.at((t - t0) / (t1 - t0)), g12.at((t - t1) / (t2 - t1)), g23.at((t - t2) / (t3 - t2))]
    }

    /// Levels 2 and 3 of segment `seg` at time `t` from its level-1 cameras.
    ///
    /// Where a level leaves the `f64` range (extrapolation at large knot ratios,
    /// see `crate::limits`), the pyramid is evaluated again with `ln s`
    /// ([`Self::log_pyramid`]).
    fn upper_levels(&self, seg: usize, t: f64, a: [Camera; 3]) -> Pyramid {
        match self.levels_2_3(seg, t, &a) {
            Some((b, c)) => Pyramid { a, b, c },
            None => self.log_pyramid(seg, t),
        }
    }

    /// The path (level 3) of segment `seg` at `t` from its level-1 cameras: the
    /// hot path of sampling, which needs none of the other levels.
    #[inline]
    fn path_at(&self, seg: usize, t: f64, a: &[Camera; 3]) -> Camera {
        match self.levels_2_3(seg, t, a) {
            Some((_, c)) => c,
            None => self.log_pyramid(seg, t).c,
        }
    }

    /// Levels 2 and 3 in the ordinary form, or `None` where a level leaves `f64`.
    /// Level-1 and level-2 cameras come from geodesics between representable
    /// cameras, so only their scale can leave the range ([`Camera::scale_in_range`]).
    #[inline(always)]
    fn levels_2_3(&self, seg: usize, t: f64, a: &[Camera; 3]) -> Option<([Camera; 2], Camera)> {
        let [t0, t1, t2, t3] = self.segments[seg].t;
        if !a.iter().all(Camera::scale_in_range) {
            return None;
        }
        let b = [
            Geodesic::new(a[0], a[1], self.rho).at((t - t0) / (t2 - t0)),
            Geodesic::new(a[1], a[2], self.rho).at((t - t1) / (t3 - t1)),
        ];
        if !b.iter().all(Camera::scale_in_range) {
            return None;
        }
        let c = Geodesic::new(b[0], b[1], self.rho).at((t - t1) / (t2 - t1));
        c.is_representable().then_some((b, c))
    }

    /// The pyramid with every scale as `ln s` (`crate::log_geodesic`): exact where
    /// level-1 or level-2 cameras are beyond the `f64` range but the path is not.
    /// Cameras whose scale is out of range come back with `s` = 0 or ∞ (their `m`
    /// and rotation are exact, which is what gap detection reads).
    #[cold]
    #[inline(never)]
    fn log_pyramid(&self, seg: usize, t: f64) -> Pyramid {
        let Segment { t: [t0, t1, t2, t3], level1: [g01, g12, g23] } = &self.segments[seg];
        let kappa = self.rho * self.rho;
        let a = [g01.at_ln((t - t0) / (t1 - t0)), g12.at_ln((t - t1) / (t2 - t1)), g23.at_ln((t - t2) / (t3 - t2))];
        let join = |p: &LogCamera, q: &LogCamera, u: f64| LogGeodesic::new(p, q, kappa).at(u);
        let b = [join(&a[0], &a[1], (t - t0) / (t2 - t0)), join(&a[1], &a[2], (t - t1) / (t3 - t1))];
        let c = join(&b[0], &b[1], (t - t1) / (t2 - t1));
        Pyramid { a: a.map(LogCamera::to_camera), b: b.map(LogCamera::to_camera), c: c.to_camera() }
    }

    /// Evaluates at sorted `times`, handing each camera to `emit`; no allocation
    /// per sample, and the segment search only moves forward.
    ///
    /// Samples go through the pyramid two at a time (`crate::pair_pyramid`),
    /// knots one at a time.
    ///
    /// Runs of equally spaced times (the common case: frames, uniform samples)
    /// advance the level-1 geodesics with [`GeodesicStepper`]s instead of
    /// evaluating their closed form, re-seeded at each segment, at knots and
    /// every [`STEPPER_RESEED`] steps. The result agrees with [`Self::at`] to
    /// about `1e-14` relative on ordinary paths, and within `1e-12` for random
    /// keyframes at scales from 1e-15 to 1e15 with knot ratios up to 16
    /// (`tests/invariants.rs`); far outside the keyframes, extrapolation
    /// amplifies the roundings of both.
    pub fn sample_sorted(&self, times: &[f64], mut emit: impl FnMut(f64, Camera)) {
        debug_assert!(times.windows(2).all(|w| w[0] <= w[1]));
        let mut seg = 0;
        // (segment, last time, step, steps since seeding, the three level-1 steppers)
        let mut run: Option<(usize, f64, f64, usize, [GeodesicStepper; 3])> = None;
        // A sample with its level-1 cameras, waiting for a second one to share the pair pyramid.
        let mut waiting: Option<Level1> = None;
        for (k, &t) in times.iter().enumerate() {
            // The same segment as `segment_of`: a knot belongs to the segment on its right.
            while seg + 1 < self.segments.len() && t >= self.knots[seg + 1] {
                seg += 1;
            }
            let on_knot = t == self.knots[seg] || t == self.knots[seg + 1];
            let a = match &mut run {
                Some((s, last, step, count, steppers))
                    if *s == seg && !on_knot && *count < STEPPER_RESEED && same_step(t - *last, *step) =>
                {
                    steppers.iter_mut().for_each(GeodesicStepper::advance);
                    *last = t;
                    *count += 1;
                    [steppers[0].camera(), steppers[1].camera(), steppers[2].camera()]
                }
                _ => {
                    let next = times.get(k + 1).copied();
                    run = next.filter(|&n| n > t && !on_knot).map(|n| (seg, t, n - t, 0, self.steppers(seg, t, n - t)));
                    self.level1(seg, t)
                }
            };
            let sample = Level1 { seg, t, a };
            // Pairs stay within a segment, so a segment's samples do not depend on
            // how many samples came before it (an edit elsewhere leaves them bit for bit).
            if waiting.as_ref().is_some_and(|w| w.seg != seg) {
                if let Some(w) = waiting.take() {
                    self.emit_one(&w, &mut emit);
                }
            }
            // Knots take the scalar pyramid, whose geodesics return their endpoints exactly.
            if on_knot {
                if let Some(w) = waiting.take() {
                    self.emit_one(&w, &mut emit);
                }
                self.emit_one(&sample, &mut emit);
            } else if let Some(first) = waiting.take() {
                self.emit_two(&first, &sample, &mut emit);
            } else {
                waiting = Some(sample);
            }
        }
        if let Some(w) = waiting {
            self.emit_one(&w, &mut emit);
        }
    }

    /// The path at one sample from its level-1 cameras.
    fn emit_one(&self, s: &Level1, emit: &mut impl FnMut(f64, Camera)) {
        emit(s.t, self.path_at(s.seg, s.t, &s.a));
    }

    /// The path at two samples through the pair pyramid (`crate::pair_pyramid`),
    /// or one by one where a lane needs the scalar pyramid.
    fn emit_two(&self, first: &Level1, second: &Level1, emit: &mut impl FnMut(f64, Camera)) {
        let a = [0, 1, 2].map(|i| CameraPair::new(&first.a[i], &second.a[i]));
        let (k0, k1) = (self.segments[first.seg].t, self.segments[second.seg].t);
        let knots = [0, 1, 2, 3].map(|j| F2::new(k0[j], k1[j]));
        match path_pair(&a, F2::new(first.t, second.t), knots, self.rho * self.rho) {
            Some(c) => {
                let [c0, c1] = c.split();
                emit(first.t, c0);
                emit(second.t, c1);
            }
            None => {
                self.emit_one(first, emit);
                self.emit_one(second, emit);
            }
        }
    }

    /// Level-1 steppers of segment `seg` from time `t` in steps of `dt`.
    fn steppers(&self, seg: usize, t: f64, dt: f64) -> [GeodesicStepper; 3] {
        let Segment { t: [t0, t1, t2, t3], level1: [g01, g12, g23] } = &self.segments[seg];
        [
            GeodesicStepper::new(g01, (t - t0) / (t1 - t0), dt / (t1 - t0)),
            GeodesicStepper::new(g12, (t - t1) / (t2 - t1), dt / (t2 - t1)),
            GeodesicStepper::new(g23, (t - t2) / (t3 - t2), dt / (t3 - t2)),
        ]
    }
}

#[cfg(test)]
#[path = "spline_tests.rs"]
mod tests;
