//! The FOV channel of a path: the lens `ln tan(vfov/2)` (a zoom lens changes the
//! FOV multiplicatively, so its log is what moves evenly) and the scalar
//! Barry–Goldman Catmull-Rom that interpolates it on the spline's own knots, with
//! the paper's end conditions (Eqs. 38/39) or, for a closed path, wrapped neighbours.

use crate::baselines::locate;

/// `ln tan(vfov/2)`, the FOV as interpolated.
pub(crate) fn lens_of(vfov: f64) -> f64 {
    (0.5 * vfov).tan().ln()
}

/// Barry–Goldman Catmull-Rom of scalars with the end conditions of Eqs. (38)/(39).
pub(crate) fn scalar_catmull_rom(values: &[f64], knots: &[f64], t: f64) -> f64 {
    scalar_catmull_rom_ends(values, knots, t, false)
}

/// [`scalar_catmull_rom`], or with `periodic` the closed spline's wrapped
/// neighbours (`values[n−1]` repeats `values[0]` at the loop end, as in `crate::spline`).
pub(crate) fn scalar_catmull_rom_ends(values: &[f64], knots: &[f64], t: f64, periodic: bool) -> f64 {
    let n = values.len();
    let (i, _) = locate(knots, t);
    let t = t.clamp(knots[0], knots[n - 1]);
    let (p1, p2) = (values[i], values[i + 1]);
    let (t1, t2) = (knots[i], knots[i + 1]);
    let (p0, t0) = match (i, periodic) {
        (0, false) => (p1, 2.0 * t1 - t2),
        (0, true) => (values[n - 2], t1 - (knots[n - 1] - knots[n - 2])),
        _ => (values[i - 1], knots[i - 1]),
    };
    let (p3, t3) = match (i + 2 == n, periodic) {
        (true, false) => (p2, 2.0 * t2 - t1),
        (true, true) => (values[1], t2 + (knots[1] - knots[0])),
        _ => (values[i + 2], knots[i + 2]),
    };
    let lerp = |a: f64, b: f64, ta: f64, tb: f64| a + (b - a) * ((t - ta) / (tb - ta));
    let (a0, a1, a2) = (lerp(p0, p1, t0, t1), lerp(p1, p2, t1, t2), lerp(p2, p3, t2, t3));
    let (b0, b1) = (lerp(a0, a1, t0, t2), lerp(a1, a2, t1, t3));
    lerp(b0, b1, t1, t2)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interior_segments_reproduce_a_quadratic_and_every_knot_is_hit() {
        let knots = [0.0, 0.7, 1.5, 3.0, 3.4, 5.0];
        let f = |t: f64| 0.3 * t * t - 1.1 * t + 2.0;
        let values: Vec<f64> = knots.iter().map(|&t| f(t)).collect();
        for (&t, &v) in knots.iter().zip(&values) {
            assert_eq!(scalar_catmull_rom(&values, &knots, t), v);
        }
        // Segments with both neighbours (not the first or the last) are exact for quadratics.
        for t in [0.9, 1.2, 2.2, 2.9, 3.1, 3.3] {
            assert!((scalar_catmull_rom(&values, &knots, t) - f(t)).abs() < 1e-13, "t = {t}");
        }
    }

    #[test]
    fn the_periodic_lens_is_c1_across_the_seam() {
        // values[n−1] repeats values[0] at the loop end.
        let knots = [0.0, 1.0, 2.5, 4.0];
        let values = [lens_of(0.6), lens_of(1.1), lens_of(0.4), lens_of(0.6)];
        let h = 1e-6;
        let at = |t: f64| scalar_catmull_rom_ends(&values, &knots, t, true);
        let left = (at(4.0) - at(4.0 - h)) / h;
        let right = (at(h) - at(0.0)) / h;
        assert!((left - right).abs() < 1e-4 * left.abs().max(1.0), "slopes {left} and {right}");
        assert_eq!(at(0.0), at(4.0));
    }
}
