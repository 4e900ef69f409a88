//! Where a recording's second derivative jumps: candidate keyframes for the fit.
//!
//! A Catmull-Rom spline — the paper's geodesic one (Sec. 4.5) as much as
//! Blender's Bézier F-curves with automatic handles — is C¹ at its keyframes
//! but not C²: the second derivative jumps there. A recording sampled at a
//! constant rate `h` shows such a jump `Δc''` as a spike of the five-point
//! third difference
//!
//! `T_k = x_{k+2} − 2·x_{k+1} + 2·x_{k−1} − x_{k−2}`
//!
//! (`≈ |Δc''|·h²` at a keyframe, `≈ 2·|c'''|·h³` elsewhere). The cameras
//! `x_j` are written in the chart around `c_k` of `crate::fit::view_chart`:
//! scale invariant, close to the metric's units, and independent of the POIs
//! the importer chose (a POI depth that jumps where a ray crosses a silhouette
//! is not a kink of the shot).
//!
//! Starting the fit from these samples lets it find the keyframes a recording
//! was made from (a round trip of our own exports needs no more keyframes than
//! the original), and costs nothing on recordings without kinks: candidates
//! that are not needed are removed by the fit's removal pass.

use super::{view_chart, RecordedCamera, VIEW_CHART as CHART};

/// A spike counts when it is this many times the median of its neighbourhood.
const SPIKE_RATIO: f64 = 8.0;
/// Samples on each side whose median is the neighbourhood level.
const NEIGHBOURHOOD: usize = 16;
/// Samples between a third difference and the two that estimate its smooth trend.
const TREND_OFFSET: usize = 3;
/// A spike's trend estimate echoes it, at half its size, `TREND_OFFSET` samples away: only
/// the largest spike within this many samples counts.
const ECHO: usize = 2 * TREND_OFFSET;
/// Time steps in a stencil may differ by this fraction (the stencil assumes a constant rate).
const STEP_VARIATION: f64 = 1e-3;

/// `T_k` (module docs) for every sample, in the chart around `c_k`; `None` where the stencil does not fit.
fn third_differences(recorded: &[RecordedCamera], rho: f64) -> Vec<Option<[f64; CHART]>> {
    let n = recorded.len();
    let mut out = vec![None; n];
    for k in 2..n.saturating_sub(2) {
        let h = recorded[k - 1].time - recorded[k - 2].time;
        if (k - 2..k + 2).any(|j| (recorded[j + 1].time - recorded[j].time - h).abs() > STEP_VARIATION * h) {
            continue;
        }
        let x = |j: usize| view_chart(&recorded[k], &recorded[j].camera, recorded[j].focal, recorded[j].lens, rho);
        let (a, b, d, e) = (x(k - 2), x(k - 1), x(k + 1), x(k + 2));
        out[k] = Some(std::array::from_fn(|i| e[i] - 2.0 * d[i] + 2.0 * b[i] - a[i]));
    }
    out
}

/// The part of `T_k` that its smooth trend does not explain: `T_k − (T_{k−3} + T_{k+3})/2`.
///
/// Inside a segment `T` varies smoothly and the residual is of order `h⁵`; at a
/// keyframe on sample `k` it is `|Δc''|·h²` (the spike's neighbours `T_{k±1}`
/// carry half of it, `T_{k±3}` none).
fn residuals(recorded: &[RecordedCamera], rho: f64) -> Vec<Option<[f64; CHART]>> {
    let t = third_differences(recorded, rho);
    let n = t.len();
    let mut out = vec![None; n];
    for k in TREND_OFFSET..n.saturating_sub(TREND_OFFSET) {
        if let (Some(a), Some(c), Some(b)) = (t[k - TREND_OFFSET], t[k], t[k + TREND_OFFSET]) {
            out[k] = Some(std::array::from_fn(|i| c[i] - 0.5 * (a[i] + b[i])));
        }
    }
    out
}

fn norm(v: &Option<[f64; CHART]>) -> f64 {
    v.map_or(0.0, |v| v.iter().map(|x| x * x).sum::<f64>().sqrt())
}

/// What the residual operator makes of a pattern of `T` centred on a keyframe (`d` = offset):
/// a jump of `c''` is a spike of `T` (1 at the keyframe, ½ beside it), a jump of `c'''` a
/// step (−½ before, 0 at, +½ after the keyframe).
fn pattern(raw: fn(i64) -> f64, d: i64) -> f64 {
    let o = TREND_OFFSET as i64;
    raw(d) - 0.5 * (raw(d - o) + raw(d + o))
}

fn spike_shape(d: i64) -> f64 {
    match d.abs() {
        0 => 1.0,
        1 => 0.5,
        _ => 0.0,
    }
}

fn step_shape(d: i64) -> f64 {
    0.5 * d.signum() as f64
}

/// The keyframe near a spike of `|R|` at `k`: the sample within ±2 whose spike and step
/// patterns explain most of the residuals around it (they are orthogonal: one even, one odd).
fn locate(r: &[Option<[f64; CHART]>], k: usize) -> usize {
    let reach = 2 * TREND_OFFSET as i64;
    let explained = |c: usize| {
        let mut total = 0.0;
        for shape in [spike_shape as fn(i64) -> f64, step_shape] {
            let (mut dot, mut energy) = ([0.0; CHART], 0.0);
            for d in -reach..=reach {
                let Some(Some(v)) = usize::try_from(c as i64 + d).ok().and_then(|j| r.get(j)) else { continue };
                let w = pattern(shape, d);
                energy += w * w;
                (0..CHART).for_each(|i| dot[i] += w * v[i]);
            }
            if energy > 0.0 {
                total += dot.iter().map(|x| x * x).sum::<f64>() / energy;
            }
        }
        total
    };
    (k.saturating_sub(2)..=(k + 2).min(r.len() - 1)).max_by(|&a, &b| explained(a).total_cmp(&explained(b))).unwrap_or(k)
}

/// Samples where the recording's second derivative jumps by more than `floor`
/// (metric units per step², see the module docs), in increasing order.
#[must_use]
pub fn kink_candidates(recorded: &[RecordedCamera], rho: f64, floor: f64) -> Vec<usize> {
    let r = residuals(recorded, rho);
    let t: Vec<f64> = r.iter().map(norm).collect();
    let n = t.len();
    let mut out = Vec::new();
    let mut around: Vec<f64> = Vec::with_capacity(2 * NEIGHBOURHOOD);
    for k in 2..n.saturating_sub(2) {
        let v = t[k];
        if !(v > floor) || (k.saturating_sub(ECHO)..=(k + ECHO).min(n - 1)).any(|j| j != k && t[j] >= v) {
            continue;
        }
        around.clear();
        let (lo, hi) = (k.saturating_sub(NEIGHBOURHOOD), (k + NEIGHBOURHOOD).min(n - 1));
        around.extend((lo..=hi).filter(|&j| j.abs_diff(k) > ECHO).map(|j| t[j]));
        around.sort_by(f64::total_cmp);
        let median = around.get(around.len() / 2).copied().unwrap_or(0.0);
        if v > SPIKE_RATIO * median {
            let at = locate(&r, k);
            if out.last() != Some(&at) {
                out.push(at);
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::camera::Camera;
    use crate::geodesic::PAPER_RHO;
    use crate::spline::CatmullRom;
    use glam::{DQuat, DVec3};

    fn recording_of(keys: &[Camera], knots: &[f64], frames: usize) -> Vec<RecordedCamera> {
        let spline = CatmullRom::new(keys, knots, PAPER_RHO);
        let end = knots[knots.len() - 1];
        (0..frames)
            .map(|i| {
                let time = end * i as f64 / (frames - 1) as f64;
                RecordedCamera::from_camera(time, spline.at(time), 0.8, 1.5)
            })
            .collect()
    }

    #[test]
    fn finds_the_keyframes_of_a_spline_recording() {
        let c = |m: [f64; 3], s: f64, ang: f64| Camera { m: DVec3::from_array(m), s, q: DQuat::from_rotation_y(ang) };
        let keys = [c([0.0, 0.0, 0.0], 1.0, 0.0), c([3.0, 1.0, 0.0], 0.2, 0.6), c([5.0, -1.0, 2.0], 4.0, 1.0), c([6.0, 0.0, 3.0], 0.5, 1.3)];
        // Knots on frames 0, 120, 240, 330 of a 331-frame recording.
        let rec = recording_of(&keys, &[0.0, 4.0, 8.0, 11.0], 331);
        assert_eq!(kink_candidates(&rec, PAPER_RHO, 1e-9), vec![120, 240]);
    }

    #[test]
    fn a_smooth_recording_has_none() {
        let rec: Vec<RecordedCamera> = (0..300)
            .map(|i| {
                let t = f64::from(i) / 30.0;
                let camera = Camera { m: DVec3::new(t.sin(), 0.2 * t, t.cos()), s: (0.3 * t).exp(), q: DQuat::from_rotation_y(0.4 * t) };
                RecordedCamera::from_camera(t, camera, 0.8, 1.5)
            })
            .collect();
        assert_eq!(kink_candidates(&rec, PAPER_RHO, 1e-9), Vec::<usize>::new());
    }
}
