//! Finding the gaps of one spline segment (Sec. 4.5, Fig. 4): the roots of
//! the scalar part `w` of the pyramid's relative rotations (see `crate::gaps`
//! for why these are the gaps).
//!
//! # Method
//!
//! One scan per segment on a grid of [`scan_steps`] steps reads all three
//! levels at once — `w_B0` and `w_B1` from the level-1 rotations, `w_C` from
//! the level-2 rotations — and nothing else of the pyramid: no `(m, s)` part
//! and no level-3 geodesic, which is five times cheaper than evaluating the
//! path (`CatmullRom::rotations_in`). Sign changes are bisected to full `f64`
//! precision; a root counts when `w` passes through zero continuously (a sign
//! jump of the quaternion itself has `|w|` near 1 on both sides). `C` is
//! continuous only between the jumps of `B0` and `B1`, so its scan skips across
//! them.
//!
//! # Grid
//!
//! The grid is sized by how far the level-1 rotations turn across the segment
//! (`CatmullRom::level1_turn`, which grows with the knot ratio: the
//! extrapolated geodesics spin): one step per [`SCAN_STEP_TURN`] radians, at
//! least [`MIN_SCAN_STEPS`]. Measured with `examples/gap_scan_steps.rs` on
//! 20000 random paths (random orientations, scales 1e-3…1e3, 3–8 keyframes;
//! uniform, centripetal and chordal knots, and random intervals up to 128×
//! uneven; 104397 gaps) against a scan with max(768, 32 per radian) steps:
//! this rule missed none; one step per 0.5 rad (at least 8) missed 4, a fixed
//! 32 steps 1.8 %, the former fixed 96 none (but it scanned 96 points per
//! level with the whole pyramid, and cannot follow a faster spin). A missed
//! root is one of a close pair (`w` dips below zero and back between two grid
//! points: two jumps that nearly cancel). A typical segment (a few radians of
//! turn) takes 12 scan points, all levels together, instead of 3 × 96.

use super::GapLevel;
use crate::rotation::relative;
use crate::spline::CatmullRom;

/// Fewest grid steps per segment (module docs: measured).
pub const MIN_SCAN_STEPS: usize = 12;
/// One grid step per this many radians of level-1 turn across the segment.
pub const SCAN_STEP_TURN: f64 = 0.25;
/// Most grid steps per segment (a turn of 16000 rad: knot ratios far beyond
/// `crate::limits::KNOT_RATIO_LIMIT`); bounds the work on hostile input.
pub const MAX_SCAN_STEPS: usize = 1 << 16;

/// The grid steps for segment `seg` (module docs).
#[must_use]
pub fn scan_steps(spline: &CatmullRom, seg: usize) -> usize {
    let by_turn = (spline.level1_turn(seg) / SCAN_STEP_TURN).ceil();
    // NaN-free: the turn is a sum of finite angles times finite spans.
    (by_turn.min(MAX_SCAN_STEPS as f64) as usize).clamp(MIN_SCAN_STEPS, MAX_SCAN_STEPS)
}
/// `|w|` beside a bracketed sign change must be below this for a continuous root
/// (a quaternion sign jump has `|w|` near 1 on both sides).
const ROOT_CONTINUITY: f64 = 1e-3;
/// Probes for the continuity check, this fraction of the bracket either side of the root.
const PROBE_FRACTION: f64 = 1e-6;
/// Around a `B` root the `C` scan leaves out this fraction of the segment (C jumps there).
const C_SKIP_FRACTION: f64 = 1e-12;

/// `w` of each level at `t` in `seg`: `[B0, B1, C]`.
fn w_all(spline: &CatmullRom, seg: usize, t: f64) -> [f64; 3] {
    let (a, b) = spline.rotations_in(seg, t);
    [relative(a[0], a[1]).w, relative(a[1], a[2]).w, relative(b[0], b[1]).w]
}

/// `w` of one level at `t` in `seg`.
fn w_of(spline: &CatmullRom, seg: usize, level: GapLevel, t: f64) -> f64 {
    w_all(spline, seg, t)[usize::from(level.code())]
}

/// The gap times of segment `seg` and their levels, in time order, scanning
/// with `steps` grid steps ([`scan_steps`] is what the search uses; other
/// values are for measuring it).
#[must_use]
pub fn segment_gap_times(spline: &CatmullRom, seg: usize, steps: usize) -> Vec<(f64, GapLevel)> {
    let (t1, t2) = spline.segment_range(seg);
    let grid: Vec<f64> = (0..=steps).map(|i| if i == steps { t2 } else { t1 + (t2 - t1) * (i as f64 / steps as f64) }).collect();
    let values: Vec<[f64; 3]> = grid.iter().map(|&t| w_all(spline, seg, t)).collect();
    let mut found = Vec::new();
    for level in [GapLevel::B0, GapLevel::B1] {
        let column: Vec<(f64, f64)> = grid.iter().zip(&values).map(|(&t, v)| (t, v[usize::from(level.code())])).collect();
        found.extend(roots_on(&column, |t| w_of(spline, seg, level, t)).into_iter().map(|t| (t, level)));
    }
    found.sort_by(|a, b| a.0.total_cmp(&b.0));
    // C between the jumps of B: the grid with each B root cut out, scanned piece by piece.
    let skip = (t2 - t1) * C_SKIP_FRACTION;
    let w_c = |t: f64| w_of(spline, seg, GapLevel::C, t);
    let mut piece: Vec<(f64, f64)> = Vec::new();
    let mut cuts = found.iter().map(|f| f.0).peekable();
    let mut c_roots = Vec::new();
    for (&t, v) in grid.iter().zip(&values) {
        while let Some(&r) = cuts.peek().filter(|&&r| r < t) {
            piece.push((r - skip, w_c(r - skip)));
            c_roots.extend(roots_on(&piece, w_c));
            piece = vec![(r + skip, w_c(r + skip))];
            cuts.next();
        }
        piece.push((t, v[2]));
    }
    c_roots.extend(roots_on(&piece, w_c));
    found.extend(c_roots.into_iter().map(|t| (t, GapLevel::C)));
    found.sort_by(|a, b| a.0.total_cmp(&b.0));
    found
}

/// Roots of a continuous `f` bracketed by the sign changes of its samples
/// `(t, f(t))` (increasing `t`), bisected to full precision; zeros at sample
/// points are stepped over (the bracket keeps its last non-zero end).
fn roots_on(samples: &[(f64, f64)], f: impl Fn(f64) -> f64) -> Vec<f64> {
    let mut out = Vec::new();
    let Some(&(mut lo, mut f_lo)) = samples.first() else { return out };
    for &(hi, f_hi) in &samples[1..] {
        if !(hi > lo) {
            continue;
        }
        if f_lo != 0.0 && f_hi != 0.0 && (f_lo < 0.0) != (f_hi < 0.0) {
            let root = bisect(&f, lo, hi, f_lo < 0.0);
            // A real root: f passes through zero continuously (no jump of f itself).
            let probe = (hi - lo) * PROBE_FRACTION;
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
