//! Gaps of the geodesic Catmull-Rom spline and their repair (Sec. 4.5, Fig. 4; Sec. 5).
//!
//! # Why the path jumps
//!
//! Every level of the pyramid takes the *shortest* rotation between its two
//! (moving) cameras. In the segment `[t1, t2]` the level-1 cameras `A_i(t)`
//! come from fixed geodesics and are continuous in `t`, so the relative
//! rotation `q_B0(t) = q_A1(t)·q_A0(t)⁻¹` is a continuous quaternion. When its
//! scalar part `w` changes sign, its angle passes π, the shortest rotation
//! flips to the other way round, and `B0` — hence the path — jumps. The same
//! holds for `B1` and, between the jumps of `B0` and `B1`, for `C`.
//!
//! # Detection
//!
//! The gaps are the roots of `w(t)`, found per segment and level by sampling
//! ([`SCAN_STEPS`] steps) and bisection to full `f64` precision. There is no
//! tolerance in scene units and nothing fires on smooth paths, however fast
//! they decelerate (the add-on's length rule does).
//!
//! # Repair
//!
//! As in the paper, a keyframe is inserted just before each gap, on its
//! continuous side, at its true time; the spline is rebuilt and searched again
//! until no gap remains (at most [`MAX_REPAIR_PASSES`] passes, one insertion per
//! segment and pass).

use crate::camera::Camera;
use crate::rotation::{angle_between, relative};
use crate::limits::out_of_range;
use crate::spline::CatmullRom;
use crate::user_error::UserError;

/// Samples per segment and level when bracketing roots of `w(t)`.
pub const SCAN_STEPS: usize = 96;
/// Passes of insert-and-search before the repair gives up.
pub const MAX_REPAIR_PASSES: usize = 8;
/// `|w|` beside a bracketed sign change must be below this for a continuous root
/// (a quaternion sign jump has `|w|` near 1 on both sides).
const ROOT_CONTINUITY: f64 = 1e-3;
/// Where the repair keyframe goes: this fraction of the segment before the gap.
pub const INSERT_LEAD: f64 = 0.02;

/// The pyramid level whose shortest rotation flips.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GapLevel {
    /// `B0 = geo(A0, A1)`.
    B0,
    /// `B1 = geo(A1, A2)`.
    B1,
    /// `C = geo(B0, B1)`.
    C,
}

impl GapLevel {
    /// A stable numeric code for the wasm boundary (0, 1, 2).
    #[must_use]
    pub fn code(self) -> u8 {
        match self {
            Self::B0 => 0,
            Self::B1 => 1,
            Self::C => 2,
        }
    }
}

/// On which side of a gap the repair keyframe goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    Before,
    After,
}

impl GapLevel {
    /// `B0` flips because `A0` extrapolates the previous segment forwards:
    /// a keyframe just before the gap replaces that extrapolation. `B1`
    /// flips because `A2` extrapolates the next segment backwards, the
    /// mirror image, so its keyframe goes just after the gap. `C` is
    /// repaired from before, as in the paper.
    #[must_use]
    pub fn repair_side(self) -> Side {
        match self {
            Self::B0 | Self::C => Side::Before,
            Self::B1 => Side::After,
        }
    }
}

/// A genuine discontinuity of the spline.
#[derive(Clone, Copy, Debug)]
pub struct Gap {
    /// Time of the jump (knot units), exact to a few ulps.
    pub time: f64,
    /// Segment index: the gap lies between keyframes `segment` and `segment + 1`.
    pub segment: usize,
    pub level: GapLevel,
    /// The path just before and just after the jump.
    pub before: Camera,
    pub after: Camera,
}

impl Gap {
    /// The jump of the view orientation, radians.
    #[must_use]
    pub fn rotation_jump(&self) -> f64 {
        angle_between(self.before.q, self.after.q)
    }
}

/// All gaps of `spline`, in time order.
///
/// # Errors
/// Where the path beside a gap leaves the range of `f64` (`crate::limits`).
pub fn find_gaps(spline: &CatmullRom) -> Result<Vec<Gap>, UserError> {
    let mut gaps = Vec::new();
    let knots = spline.knots();
    for seg in 0..spline.segment_count() {
        let (t1, t2) = (knots[seg], knots[seg + 1]);
        let w_b = |level: usize| move |t: f64| {
            let p = spline.pyramid_in(seg, t);
            relative(p.a[level].q, p.a[level + 1].q).w
        };
        let mut found: Vec<(f64, GapLevel)> = Vec::new();
        found.extend(roots(w_b(0), t1, t2).into_iter().map(|t| (t, GapLevel::B0)));
        found.extend(roots(w_b(1), t1, t2).into_iter().map(|t| (t, GapLevel::B1)));
        found.sort_by(|a, b| a.0.total_cmp(&b.0));
        // C is continuous only between the jumps of B0 and B1.
        let w_c = |t: f64| {
            let p = spline.pyramid_in(seg, t);
            relative(p.b[0].q, p.b[1].q).w
        };
        let mut bounds = vec![t1];
        bounds.extend(found.iter().map(|f| f.0));
        bounds.push(t2);
        for pair in bounds.windows(2) {
            let (a, b) = (pair[0], pair[1]);
            let shrink = (b - a) * 1e-12;
            found.extend(roots(w_c, a + shrink, b - shrink).into_iter().map(|t| (t, GapLevel::C)));
        }
        found.sort_by(|a, b| a.0.total_cmp(&b.0));
        for (time, level) in found {
            let h = (t2 - t1) * 1e-9;
            let (before, after) = (spline.pyramid_in(seg, time - h).c, spline.pyramid_in(seg, time + h).c);
            if !(before.is_representable() && after.is_representable()) {
                return Err(out_of_range(knots, seg));
            }
            gaps.push(Gap { time, segment: seg, level, before, after });
        }
    }
    Ok(gaps)
}

/// Sign changes of a continuous `f` on `(a, b)`, bisected to full precision.
fn roots(f: impl Fn(f64) -> f64, a: f64, b: f64) -> Vec<f64> {
    let mut out = Vec::new();
    if !(b > a) {
        return out;
    }
    let at = |i: usize| a + (b - a) * (i as f64 / SCAN_STEPS as f64);
    let (mut lo, mut f_lo) = (a, f(a));
    for i in 1..=SCAN_STEPS {
        let hi = at(i);
        let f_hi = f(hi);
        if f_lo != 0.0 && f_hi != 0.0 && (f_lo < 0.0) != (f_hi < 0.0) {
            let root = bisect(&f, lo, hi, f_lo < 0.0);
            // A real root: f passes through zero continuously (no jump of f itself).
            let probe = (hi - lo) * 1e-6;
            if f(root - probe).abs().max(f(root + probe).abs()) < ROOT_CONTINUITY {
                out.push(root);
            }
        }
        if f_hi != 0.0 {
            (lo, f_lo) = (hi, f_hi);
        }
    }
    out
}

fn bisect(f: &impl Fn(f64) -> f64, mut lo: f64, mut hi: f64, lo_negative: bool) -> f64 {
    loop {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            return mid;
        }
        let v = f(mid);
        if v == 0.0 {
            return mid;
        }
        if (v < 0.0) == lo_negative {
            lo = mid;
        } else {
            hi = mid;
        }
    }
}

/// A keyframe inserted by [`repair_gaps`].
#[derive(Clone, Copy, Debug)]
pub struct Insertion {
    pub time: f64,
    pub camera: Camera,
    /// The gap it repairs (found in the pass that inserted it).
    pub gap: Gap,
}

/// The outcome of [`repair_gaps`].
#[derive(Clone, Debug)]
pub struct Repair {
    pub keys: Vec<Camera>,
    pub knots: Vec<f64>,
    pub inserted: Vec<Insertion>,
    /// Gaps still present after the last pass (empty on success).
    pub remaining: Vec<Gap>,
    pub passes: usize,
}

/// Inserts keyframes just before each gap until none remain.
///
/// # Errors
/// Where the path leaves the range of `f64` (`crate::limits`), before or
/// after an insertion; keyframes are named as the caller numbered them.
pub fn repair_gaps(keys: &[Camera], knots: &[f64], rho: f64) -> Result<Repair, UserError> {
    let (mut keys, mut knots) = (keys.to_vec(), knots.to_vec());
    let original = knots.clone();
    let mut inserted = Vec::new();
    for pass in 0..=MAX_REPAIR_PASSES {
        let spline = CatmullRom::new(&keys, &knots, rho);
        // An error on the repaired path names the caller's keyframes around it.
        let gaps = find_gaps(&spline).map_err(|_| out_of_range_near(&original, &knots, &spline))?;
        if gaps.is_empty() || pass == MAX_REPAIR_PASSES {
            return Ok(Repair { keys, knots, inserted, remaining: gaps, passes: pass });
        }
        // One insertion per segment and pass: the earliest gap of each segment.
        let mut new_keys: Vec<(f64, Camera, Gap)> = Vec::new();
        for gap in gaps {
            if new_keys.last().is_some_and(|(_, _, g)| g.segment == gap.segment) {
                continue;
            }
            let (t1, t2) = (knots[gap.segment], knots[gap.segment + 1]);
            let lead = INSERT_LEAD * (t2 - t1);
            let time = match gap.level.repair_side() {
                Side::Before if gap.time - lead > t1 => gap.time - lead,
                Side::Before => 0.5 * (t1 + gap.time),
                Side::After if gap.time + lead < t2 => gap.time + lead,
                Side::After => 0.5 * (gap.time + t2),
            };
            let camera = spline.at(time);
            if !camera.is_representable() {
                return Err(out_of_range_near(&original, &knots, &spline));
            }
            new_keys.push((time, camera, gap));
        }
        for (time, camera, gap) in new_keys {
            let at = knots.partition_point(|&k| k < time);
            knots.insert(at, time);
            keys.insert(at, camera);
            inserted.push(Insertion { time, camera, gap });
        }
    }
    unreachable!("the last pass returns")
}

/// The error for a repaired spline that left the `f64` range, in terms of the
/// caller's keyframes (`original` knots): the first segment whose samples fail,
/// mapped back to the original segment containing it.
fn out_of_range_near(original: &[f64], knots: &[f64], spline: &CatmullRom) -> UserError {
    let bad = (0..knots.len() - 1).find(|&seg| {
        let (t1, t2) = (knots[seg], knots[seg + 1]);
        (0..=SCAN_STEPS).any(|i| !spline.at(t1 + (t2 - t1) * (i as f64 / SCAN_STEPS as f64)).is_representable())
    });
    let time = bad.map_or(original[0], |seg| 0.5 * (knots[seg] + knots[seg + 1]));
    let segment = original.partition_point(|&k| k <= time).saturating_sub(1).min(original.len() - 2);
    out_of_range(original, segment)
}
