//! The finite-output guarantee: every sampled camera is made of ordinary
//! `f64`s, or the caller gets a [`UserError`] naming the keyframes that cause
//! the trouble. Never a NaN.
//!
//! # Why a path can leave the range of numbers
//!
//! The Barry–Goldman pyramid (Sec. 4.5) extrapolates each level-1 geodesic
//! to a parameter as large as the ratio of neighbouring knot intervals: with
//! keyframes at 0 s, 1e-5 s and 1 s, the geodesic between the first two is
//! followed to parameter 1e5 on the segment after them. As in the Euclidean
//! non-uniform Catmull-Rom spline, the tangent at the middle keyframe is then
//! about ratio × the short step, so the path overshoots by about
//! ratio × dist(short pair). In the camera space that overshoot is a metric
//! distance, and the scale changes exponentially with it (`s ∝ e^{±2·dist}`):
//! at a knot ratio of 1e5 the path genuinely zooms by `e^{10⁴}` — beyond any
//! floating-point number, whatever the implementation. That is a property of
//! the spline, not of its evaluation; the evaluation is exact up to there
//! (`crate::log_geodesic` carries `ln s` where intermediate pyramid cameras
//! leave `f64` while the path does not).
//!
//! # The guaranteed range
//!
//! [`KNOT_RATIO_LIMIT`]: whenever no two neighbouring keyframe intervals
//! differ by more than this factor, every sample is finite for keyframes in
//! the tested range: scales `s` from `1e-15` to `1e15`, neighbouring
//! keyframes within a zoom of `10⁴` and a pan of about 2000 view widths of
//! each other, any orientations (the property tests in `tests/limits.rs`).
//! Measured on that range: the path's `|ln s|` excursion grows about
//! `2.4 × ratio`, so the first non-finite samples appear between ratio 256
//! and 512; the limit keeps a factor of two from that. Beyond the limit a path
//! is usually still finite; where it is not, the error names the short pair of
//! keyframes and the intervals.

use crate::user_error::UserError;

/// The largest ratio of neighbouring keyframe intervals for which every path
/// in the tested range is finite (module docs).
pub const KNOT_RATIO_LIMIT: f64 = 128.0;

/// Below this ratio the knots count as evenly spaced: a failure there comes
/// from the cameras (a zoom by hundreds of orders of magnitude), not the times.
const EVEN_KNOTS: f64 = 2.0;

/// The largest ratio of neighbouring intervals of `knots` (strictly increasing, ≥ 2).
#[must_use]
pub fn knot_ratio(knots: &[f64]) -> f64 {
    knots
        .windows(3)
        .map(|w| {
            let (a, b) = (w[1] - w[0], w[2] - w[1]);
            a.max(b) / a.min(b)
        })
        .fold(1.0, f64::max)
}

/// Why the path through `knots` leaves the range of numbers in `segment`
/// (between keyframes `segment` and `segment + 1`, 0-based).
#[must_use]
pub fn out_of_range(knots: &[f64], segment: usize) -> UserError {
    debug_assert!(segment + 1 < knots.len());
    let gap = |i: usize| knots[i + 1] - knots[i];
    let here = gap(segment);
    // The level-1 geodesics of this segment extrapolate the intervals on either side.
    let before = (segment > 0).then(|| (here / gap(segment - 1), [segment - 1, segment], gap(segment - 1)));
    let after = (segment + 2 < knots.len()).then(|| (here / gap(segment + 1), [segment + 1, segment + 2], gap(segment + 1)));
    let worst = [before, after].into_iter().flatten().max_by(|a, b| a.0.total_cmp(&b.0));
    match worst {
        Some((ratio, pair, short)) if ratio >= EVEN_KNOTS => UserError::about(
            &pair,
            format!(
                "keyframes {{0}} and {{1}} are {} apart but their neighbours {}: the spline overshoots \
                 beyond the range of numbers; space them more evenly (at most {}× apart) or use Redistribute times",
                duration(short),
                duration(here),
                KNOT_RATIO_LIMIT
            ),
        ),
        _ => UserError::about(
            &[segment, segment + 1],
            "the path between keyframes {0} and {1} zooms beyond the range of numbers; \
             add keyframes in between or bring their scales closer",
        ),
    }
}

/// A duration in seconds, short: `1e-5 s`, `0.25 s`, `12 s`.
fn duration(seconds: f64) -> String {
    if (0.01..10_000.0).contains(&seconds) {
        let text = format!("{seconds:.3}");
        let text = text.trim_end_matches('0').trim_end_matches('.');
        format!("{text} s")
    } else {
        format!("{} s", format!("{seconds:.2e}").replace(".00e", "e").replace("0e", "e"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_the_short_pair_of_an_uneven_spacing() {
        let e = out_of_range(&[0.0, 1e-5, 1.0], 1);
        assert_eq!(e.keys(), &[0, 1]);
        assert_eq!(
            e.fill(|i| ["A", "B", "C"][i].to_string()),
            "keyframes A and B are 1e-5 s apart but their neighbours 1 s: the spline overshoots beyond the range \
             of numbers; space them more evenly (at most 128× apart) or use Redistribute times"
        );
        assert_eq!(out_of_range(&[0.0, 2.0, 4.0, 4.0005, 9.0], 1).keys(), &[2, 3]);
    }

    #[test]
    fn even_knots_blame_the_cameras() {
        let e = out_of_range(&[0.0, 1.0, 2.0], 0);
        assert_eq!(e.keys(), &[0, 1]);
        assert!(e.to_string().starts_with("the path between keyframes 1 and 2 zooms beyond"), "{e}");
    }

    #[test]
    fn knot_ratio_is_the_largest_neighbour_ratio() {
        assert_eq!(knot_ratio(&[0.0, 1.0]), 1.0);
        assert_eq!(knot_ratio(&[0.0, 1.0, 3.0, 3.5]), 4.0);
        assert_eq!(duration(0.25), "0.25 s");
        assert_eq!(duration(2.5e-7), "2.5e-7 s");
        assert_eq!(duration(12.0), "12 s");
    }
}
