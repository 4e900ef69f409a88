//! Metric arc length of a camera path, the table behind constant perceived
//! speed (web/headless/analysis/timing.ts turns it into the playback warp).
//!
//! `S(t) = ∫ v dt` from the first keyframe time, `v` the image-flow speed
//! (Eq. 22, the paper's metric; `crate::speed`). `S` is measured on a grid of
//! path times whose nodes include every keyframe time, refined where the
//! speed changes quickly, in one call:
//!
//! * the chord speed of an interval is the metric length of the chord between
//!   its nodes, measured in the chart at its midpoint, over its duration, so
//!   `S` is the sum of chord lengths (the midpoint rule: exactly 0 where the
//!   camera stands still, and nothing is averaged across a keyframe, where a
//!   C⁰ method's path bends);
//! * the speed at a node is the central difference between the midpoints
//!   either side, and at keyframe nodes a one-sided value (the chord speeds of
//!   the two intervals on that side, extrapolated), which sets the slope of
//!   the inverse `t(S)` there.
//!
//! Refinement splits an interval whose start, end and chord speeds differ by
//! more than [`REFINE_SPEED_RATIO`] into `⌈log ratio / log 1.02⌉` parts (at most
//! [`MAX_REFINE_SPLIT`]), the most uneven first while the grid stays within
//! [`MAX_NODES`], for at most [`MAX_REFINE_ROUNDS`] rounds. Each round samples
//! only the new nodes and midpoints; the rest keep their cameras. This is the
//! algorithm web/headless/analysis/arcLength.ts ran through the facade (one sampling
//! call and one speed call per round, every node each time), now in one pass.

use crate::camera::Camera;
use crate::path::CameraPath;
use crate::speed::step_length;
use crate::user_error::UserError;

/// Intervals of the first, uniform grid.
pub const BASE_INTERVALS: usize = 4096;
/// The grid never grows beyond this many nodes.
pub const MAX_NODES: usize = 32768;
/// An interval whose speeds differ by more than this factor is split…
pub const REFINE_SPEED_RATIO: f64 = 1.02;
/// …into up to this many equal parts per round (more where the speed varies more)…
pub const MAX_REFINE_SPLIT: usize = 16;
/// …in at most this many rounds.
pub const MAX_REFINE_ROUNDS: usize = 8;
/// Grid times closer than this fraction of the duration to a keyframe time are replaced by it.
const SNAP_FRACTION: f64 = 1e-9;

/// `S(t)` on a grid; all arrays per node (`times`, `lengths`) or per interval.
#[derive(Clone, Debug, PartialEq)]
pub struct ArcLengthTable {
    /// Path times of the nodes, seconds, strictly increasing; every keyframe time is one of them.
    pub times: Vec<f64>,
    /// `S` at each node, metric units: 0 at the first, nondecreasing.
    pub lengths: Vec<f64>,
    /// Per interval: chord length / duration, metric units per second.
    pub chord_speeds: Vec<f64>,
    /// Per interval: the speed at its start and its end (one-sided at keyframes).
    pub start_speeds: Vec<f64>,
    pub end_speeds: Vec<f64>,
}

impl ArcLengthTable {
    /// The metric length of the whole path.
    #[must_use]
    pub fn total(&self) -> f64 {
        self.lengths.last().copied().unwrap_or(0.0)
    }
}

/// The nodes and midpoints of the grid with their cameras.
struct Grid {
    times: Vec<f64>,
    nodes: Vec<Camera>,
    /// Per interval, the camera at its midpoint.
    mids: Vec<Camera>,
}

/// Measures `S(t)` for `path` over its keyframe times.
///
/// # Errors
/// Where the path leaves the range of `f64` (`crate::limits`).
pub fn measure_arc_length(path: &CameraPath) -> Result<ArcLengthTable, UserError> {
    let knots: Vec<f64> = path.knots().to_vec();
    let times = initial_grid(&knots);
    let mut grid = Grid { nodes: cameras(path, &times)?, mids: cameras(path, &midpoints(&times))?, times };
    let mut speeds = interval_speeds(&grid, &knots);
    for _ in 0..MAX_REFINE_ROUNDS {
        let Some(parts) = refine(&grid.times, &speeds) else { break };
        grid = split(path, &grid, &parts)?;
        speeds = interval_speeds(&grid, &knots);
    }
    let mut lengths = Vec::with_capacity(grid.times.len());
    lengths.push(0.0);
    for (j, w) in grid.times.windows(2).enumerate() {
        let last = lengths[j];
        lengths.push(last + speeds.chord[j] * (w[1] - w[0]));
    }
    Ok(ArcLengthTable { times: grid.times, lengths, chord_speeds: speeds.chord, start_speeds: speeds.start, end_speeds: speeds.end })
}

fn cameras(path: &CameraPath, times: &[f64]) -> Result<Vec<Camera>, UserError> {
    let mut out = Vec::with_capacity(times.len());
    path.sample_points(times, |_, c, _, _| out.push(c))?;
    Ok(out)
}

fn midpoints(times: &[f64]) -> Vec<f64> {
    times.windows(2).map(|w| 0.5 * (w[0] + w[1])).collect()
}

/// `BASE_INTERVALS + 1` equally spaced times with every keyframe time merged
/// in (grid times within `SNAP_FRACTION` of a keyframe time replaced by it).
fn initial_grid(knots: &[f64]) -> Vec<f64> {
    let (start, end) = (knots[0], knots[knots.len() - 1]);
    let span = end - start;
    let snap = SNAP_FRACTION * span;
    let mut out: Vec<f64> = Vec::with_capacity(BASE_INTERVALS + knots.len() + 1);
    let mut k = 0;
    for i in 0..=BASE_INTERVALS {
        let t = if i == BASE_INTERVALS { end } else { start + span * i as f64 / BASE_INTERVALS as f64 };
        while k < knots.len() && knots[k] <= t + snap {
            if out.last().is_none_or(|&last| knots[k] > last) {
                out.push(knots[k]);
            }
            k += 1;
        }
        if out.last().is_none_or(|&last| t > last + snap) {
            out.push(t);
        }
    }
    out
}

struct Speeds {
    chord: Vec<f64>,
    start: Vec<f64>,
    end: Vec<f64>,
}

/// Chord, start and end speeds of every interval (module docs).
fn interval_speeds(grid: &Grid, knots: &[f64]) -> Speeds {
    let (t, n) = (&grid.times, grid.times.len());
    let mid_t = |j: usize| 0.5 * (t[j] + t[j + 1]);
    let chord: Vec<f64> = (0..n - 1).map(|j| step_length(&grid.nodes[j], &grid.nodes[j + 1], grid.mids[j].s) / (t[j + 1] - t[j])).collect();
    // Central differences between the midpoints either side (one-sided at the ends).
    let node_speed = |j: usize| {
        let (a, ta) = if j == 0 { (&grid.nodes[0], t[0]) } else { (&grid.mids[j - 1], mid_t(j - 1)) };
        let (b, tb) = if j + 1 == n { (&grid.nodes[n - 1], t[n - 1]) } else { (&grid.mids[j], mid_t(j)) };
        step_length(a, b, grid.nodes[j].s) / (tb - ta)
    };
    let mut is_key = vec![false; n];
    for &k in knots {
        is_key[t.partition_point(|&x| x < k).min(n - 1)] = true;
    }
    let one_sided = |j: usize, other: Option<usize>| {
        let c = chord[j];
        let Some(o) = other.filter(|&o| o < chord.len()) else { return c };
        let node = if o > j { t[j] } else { t[j + 1] };
        let slope = (chord[o] - c) / (mid_t(o) - mid_t(j));
        (c + slope * (node - mid_t(j))).max(0.0)
    };
    let start = (0..n - 1).map(|j| if is_key[j] { one_sided(j, Some(j + 1)) } else { node_speed(j) }).collect();
    let end = (0..n - 1).map(|j| if is_key[j + 1] { one_sided(j, j.checked_sub(1)) } else { node_speed(j + 1) }).collect();
    Speeds { chord, start, end }
}

/// Parts per interval (1 = keep) for the next round, or `None` when nothing is split.
fn refine(times: &[f64], speeds: &Speeds) -> Option<Vec<usize>> {
    let n = times.len();
    let mut uneven: Vec<(usize, f64, usize)> = Vec::new();
    for j in 0..n - 1 {
        let (a, b, c) = (speeds.start[j], speeds.end[j], speeds.chord[j]);
        let ratio = a.max(b).max(c) / a.min(b).min(c); // ∞ next to a standstill, NaN when all are 0 (not split)
        if !(ratio > REFINE_SPEED_RATIO) {
            continue;
        }
        let parts = ((ratio.ln() / REFINE_SPEED_RATIO.ln()).ceil().min(MAX_REFINE_SPLIT as f64)) as usize;
        // Intervals too short to split in floating point are left alone.
        let first = times[j] + (times[j + 1] - times[j]) / parts as f64;
        if first > times[j] && first < times[j + 1] {
            uneven.push((j, ratio, parts));
        }
    }
    let mut room = MAX_NODES.saturating_sub(n);
    if uneven.is_empty() || room == 0 {
        return None;
    }
    uneven.sort_by(|x, y| y.1.total_cmp(&x.1).then(x.0.cmp(&y.0)));
    let mut parts = vec![1; n - 1];
    for (j, _, p) in uneven {
        let extra = (p - 1).min(room);
        if extra == 0 {
            break;
        }
        parts[j] = extra + 1;
        room -= extra;
    }
    Some(parts)
}

/// The grid with interval `j` split into `parts[j]` equal parts, sampling only
/// the new nodes and midpoints.
fn split(path: &CameraPath, grid: &Grid, parts: &[usize]) -> Result<Grid, UserError> {
    let (t, n) = (&grid.times, grid.times.len());
    let mut times = Vec::with_capacity(n + parts.iter().sum::<usize>());
    // Where each new node and interval comes from: an old one (kept) or none (sampled).
    let mut old_node: Vec<Option<usize>> = Vec::with_capacity(times.capacity());
    for j in 0..n {
        times.push(t[j]);
        old_node.push(Some(j));
        if j + 1 < n {
            let p = parts[j];
            for q in 1..p {
                let x = t[j] + (t[j + 1] - t[j]) * q as f64 / p as f64;
                if x > times[times.len() - 1] && x < t[j + 1] {
                    times.push(x);
                    old_node.push(None);
                }
            }
        }
    }
    let new_nodes: Vec<f64> = times.iter().zip(&old_node).filter(|(_, o)| o.is_none()).map(|(&x, _)| x).collect();
    // An interval is unchanged when both its nodes are old and adjacent before.
    let kept_mid = |k: usize| match (old_node[k], old_node[k + 1]) {
        (Some(a), Some(b)) if b == a + 1 => Some(a),
        _ => None,
    };
    let new_mids: Vec<f64> = (0..times.len() - 1).filter(|&k| kept_mid(k).is_none()).map(|k| 0.5 * (times[k] + times[k + 1])).collect();
    let (mut sampled_nodes, mut sampled_mids) = (cameras(path, &new_nodes)?.into_iter(), cameras(path, &new_mids)?.into_iter());
    let nodes = old_node.iter().map(|o| o.map_or_else(|| sampled_nodes.next(), |j| Some(grid.nodes[j]))).collect::<Option<Vec<_>>>();
    let mids = (0..times.len() - 1).map(|k| kept_mid(k).map_or_else(|| sampled_mids.next(), |j| Some(grid.mids[j]))).collect::<Option<Vec<_>>>();
    match (nodes, mids) {
        (Some(nodes), Some(mids)) => Ok(Grid { times, nodes, mids }),
        _ => unreachable!("one sampled camera per new node and midpoint"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geodesic::PAPER_RHO;
    use crate::path::{Method, UserKey};
    use glam::DVec3;

    fn zoom_path(method: Method) -> CameraPath {
        // A pure zoom by 1e6 in 3 s: constant speed ln(1e6)/2 / 3 along the geodesic, any timing.
        let k = |t: f64, z: f64| UserKey::look_at(t, DVec3::new(0.0, 0.0, z), DVec3::ZERO, DVec3::Y, 0.8);
        CameraPath::new(&[k(0.0, 1.0), k(3.0, 1e6)], method, PAPER_RHO, 1.5)
    }

    #[test]
    fn nodes_hold_every_keyframe_and_lengths_add_up() {
        let k = |t: f64, x: f64| UserKey::look_at(t, DVec3::new(x, 1.0, 5.0), DVec3::new(x, 0.0, 0.0), DVec3::Y, 0.8);
        let path = CameraPath::new(&[k(0.0, 0.0), k(0.37, 2.0), k(2.0, 3.0), k(5.0, -4.0)], Method::OptFlowCam, PAPER_RHO, 1.5);
        let table = measure_arc_length(&path).unwrap();
        for t in [0.0, 0.37, 2.0, 5.0] {
            assert!(table.times.contains(&t), "keyframe time {t} is a node");
        }
        assert!(table.times.windows(2).all(|w| w[0] < w[1]));
        assert!(table.lengths.windows(2).all(|w| w[0] <= w[1]));
        assert!(table.times.len() <= MAX_NODES + 4);
        assert_eq!(table.chord_speeds.len(), table.times.len() - 1);
    }

    #[test]
    fn a_geodesic_zoom_measures_its_distance() {
        let table = measure_arc_length(&zoom_path(Method::OptFlowCam)).unwrap();
        let distance = (1e6f64).ln() / 2.0;
        // The spline through two keyframes of a pure zoom is a pure zoom, monotone in ln s:
        // its metric length is the geodesic distance |ln(s1/s0)|/2, and zoom chords are exact.
        assert!((table.total() - distance).abs() < 1e-6 * distance, "{} vs {distance}", table.total());
    }
}
