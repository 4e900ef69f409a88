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
//! The gaps are the roots of `w(t)`, found per segment (`search`:
//! one scan of all three levels' rotations, bisection to full `f64`
//! precision). There is no tolerance in scene units and nothing fires on
//! smooth paths, however fast they decelerate (the add-on's length rule does).
//! A [`GapCache`] keeps each segment's gaps, so an edit searches again only the
//! segments it changed.
//!
//! # Repair
//!
//! As in the paper, a keyframe is inserted just before each gap, on its
//! continuous side, at its true time; the spline is rebuilt and searched again
//! until no gap remains (at most [`MAX_REPAIR_PASSES`] passes, one insertion per
//! segment and pass). Each pass inserts into the same spline in place and
//! searches only the segments around the insertions again.

pub(crate) mod search;

use crate::camera::Camera;
use search::{scan_steps, segment_gap_times, MIN_SCAN_STEPS};
use crate::limits::out_of_range;
use crate::rotation::angle_between;
use crate::spline::CatmullRom;
use crate::user_error::UserError;

/// Passes of insert-and-search before the repair gives up.
pub const MAX_REPAIR_PASSES: usize = 8;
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

/// The gaps of segment `seg` of `spline`, in time order.
///
/// # Errors
/// Where the path beside a gap leaves the range of `f64` (`crate::limits`).
pub fn segment_gaps(spline: &CatmullRom, seg: usize) -> Result<Vec<Gap>, UserError> {
    let (t1, t2) = spline.segment_range(seg);
    let h = (t2 - t1) * 1e-9;
    segment_gap_times(spline, seg, scan_steps(spline, seg))
        .into_iter()
        .map(|(time, level)| {
            let (before, after) = (spline.pyramid_in(seg, time - h).c, spline.pyramid_in(seg, time + h).c);
            if before.is_representable() && after.is_representable() {
                Ok(Gap { time, segment: seg, level, before, after })
            } else {
                Err(out_of_range(spline.knots(), seg))
            }
        })
        .collect()
}

/// All gaps of `spline`, in time order.
///
/// # Errors
/// Where the path beside a gap leaves the range of `f64` (`crate::limits`).
pub fn find_gaps(spline: &CatmullRom) -> Result<Vec<Gap>, UserError> {
    GapCache::new(spline.segment_count()).gaps(spline)
}

/// Each segment's gaps, searched when first asked for and kept until an edit
/// of the spline invalidates the segment.
#[derive(Clone, Debug, Default)]
pub struct GapCache {
    segments: Vec<Option<Vec<Gap>>>,
}

impl GapCache {
    /// Nothing searched yet for a spline of `segments` segments.
    #[must_use]
    pub fn new(segments: usize) -> Self {
        Self { segments: vec![None; segments] }
    }

    /// Forgets the gaps of `range` (segments set up again by an edit).
    pub fn invalidate(&mut self, range: std::ops::RangeInclusive<usize>) {
        let last = self.segments.len().saturating_sub(1);
        for entry in &mut self.segments[*range.start()..=(*range.end()).min(last)] {
            *entry = None;
        }
    }

    /// A keyframe was inserted as index `key` (`CatmullRom::insert_key` returned `changed`).
    pub fn key_inserted(&mut self, key: usize, changed: std::ops::RangeInclusive<usize>) {
        self.segments.insert(key.min(self.segments.len()), None);
        self.invalidate(changed);
    }

    /// Keyframe `key` was removed (`CatmullRom::remove_key` returned `changed`).
    pub fn key_removed(&mut self, key: usize, changed: std::ops::RangeInclusive<usize>) {
        self.segments.remove(key.min(self.segments.len() - 1));
        self.invalidate(changed);
    }

    /// All gaps of `spline` in time order, searching only segments not known yet.
    ///
    /// # Errors
    /// As [`segment_gaps`].
    pub fn gaps(&mut self, spline: &CatmullRom) -> Result<Vec<Gap>, UserError> {
        debug_assert_eq!(self.segments.len(), spline.segment_count());
        let mut all = Vec::new();
        for (seg, entry) in self.segments.iter_mut().enumerate() {
            let gaps = match entry {
                Some(gaps) => gaps,
                None => entry.insert(segment_gaps(spline, seg)?),
            };
            all.extend(gaps.iter().map(|g| Gap { segment: seg, ..*g }));
        }
        Ok(all)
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
    repair_spline_gaps(CatmullRom::new(keys, knots, rho))
}

/// [`repair_gaps`] for a spline as built, open or closed (`CatmullRom::closed`:
/// the closing segment is repaired like any other, its keyframes inserted
/// before the closing copy). [`Repair::keys`] and [`Repair::knots`] are the
/// spline's (a closed one's end with the first keyframe again at the loop end).
///
/// # Errors
/// As [`repair_gaps`].
pub fn repair_spline_gaps(mut spline: CatmullRom) -> Result<Repair, UserError> {
    let original = spline.knots().to_vec();
    let knots = original.as_slice();
    let mut cache = GapCache::new(spline.segment_count());
    let mut inserted = Vec::new();
    for pass in 0..=MAX_REPAIR_PASSES {
        // An error on the repaired path names the caller's keyframes around it.
        let gaps = cache.gaps(&spline).map_err(|_| out_of_range_near(knots, &spline))?;
        if gaps.is_empty() || pass == MAX_REPAIR_PASSES {
            let (keys, knots) = (spline.keys().to_vec(), spline.knots().to_vec());
            return Ok(Repair { keys, knots, inserted, remaining: gaps, passes: pass });
        }
        // One insertion per segment and pass: the earliest gap of each segment,
        // all placed on this pass's spline.
        let mut new_keys: Vec<(f64, Camera, Gap)> = Vec::new();
        for gap in gaps {
            if new_keys.last().is_some_and(|(_, _, g)| g.segment == gap.segment) {
                continue;
            }
            let (t1, t2) = spline.segment_range(gap.segment);
            let lead = INSERT_LEAD * (t2 - t1);
            let time = match gap.level.repair_side() {
                Side::Before if gap.time - lead > t1 => gap.time - lead,
                Side::Before => 0.5 * (t1 + gap.time),
                Side::After if gap.time + lead < t2 => gap.time + lead,
                Side::After => 0.5 * (gap.time + t2),
            };
            let camera = spline.at(time);
            if !camera.is_representable() {
                return Err(out_of_range_near(knots, &spline));
            }
            new_keys.push((time, camera, gap));
        }
        for (time, camera, gap) in new_keys {
            let at = spline.knots().partition_point(|&k| k < time);
            let changed = spline.insert_key(at, camera, time);
            cache.key_inserted(at, changed);
            inserted.push(Insertion { time, camera, gap });
        }
    }
    unreachable!("the last pass returns")
}

/// The error for a repaired spline that left the `f64` range, in terms of the
/// caller's keyframes (`original` knots): the first segment whose samples fail,
/// mapped back to the original segment containing it.
fn out_of_range_near(original: &[f64], spline: &CatmullRom) -> UserError {
    let bad = (0..spline.segment_count()).find(|&seg| {
        let (t1, t2) = spline.segment_range(seg);
        (0..=MIN_SCAN_STEPS).any(|i| !spline.at(t1 + (t2 - t1) * (i as f64 / MIN_SCAN_STEPS as f64)).is_representable())
    });
    let time = bad.map_or(original[0], |seg| {
        let (t1, t2) = spline.segment_range(seg);
        0.5 * (t1 + t2)
    });
    let segment = original.partition_point(|&k| k <= time).saturating_sub(1).min(original.len() - 2);
    out_of_range(original, segment)
}
