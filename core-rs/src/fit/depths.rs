//! The POI depths of all keyframes at once: Levenberg–Marquardt on `ln depth`.
//!
//! A recording does not say where its POIs are, yet the spline through the
//! keyframes depends on them. When the recording was made from a spline
//! (ours, Blender's), the right depths make the fit exact; they are coupled
//! (each segment depends on four keyframes), so one keyframe at a time
//! converges slowly. Here the residuals are the fitted cameras in the
//! POI-free chart of `crate::fit::view_chart` around each recorded camera (at
//! most `SAMPLES_PER_SEGMENT` samples per segment, 7 numbers each, smooth in
//! the depths and zero for a perfect fit); the Jacobian comes from forward
//! differences, one keyframe at a time (a keyframe moves only its four
//! segments), and the damped normal equations are solved by Cholesky.

use super::fitter::{segments_of, Fitter, MAX_LN_DEPTH};
use super::{view_chart, Key, VIEW_CHART};
use crate::lens::scalar_catmull_rom;
use std::ops::Range;

/// Samples per segment in the residuals.
const SAMPLES_PER_SEGMENT: usize = 24;
/// Iterations, forward-difference step in `ln depth`, first damping.
const ITERATIONS: usize = 20;
const STEP: f64 = 1e-6;
const FIRST_DAMPING: f64 = 1e-3;
/// Give up on a step once the damping exceeds this.
const MAX_DAMPING: f64 = 1e10;
/// Stop when an iteration improves the squared residuals by less than this fraction.
const CONVERGED: f64 = 1e-6;
/// The dense normal equations are solved only up to this many keyframes.
pub(crate) const MAX_KEYS: usize = 300;
/// The coarse scan before the joint fit: this step in `ln depth` over the whole allowed
/// range, and this many passes over the keyframes.
const SCAN_STEP: f64 = 0.5;
const SCAN_PASSES: usize = 2;
/// How far (samples) a seed may slide: a kink whose third derivative also jumps is only
/// located to about a sample (`super::kinks`).
const SLIDE: usize = 2;
/// Rounds of scan and joint fit for the seeds, and the most seeds they are run for.
const SETTLE_ROUNDS: usize = 3;
const SETTLE_MAX_KEYS: usize = 40;

impl Fitter<'_> {
    /// Each keyframe's depth in turn, the best of a coarse grid over the whole allowed range
    /// (the others fixed; squared deviations of its segments): a start for the joint fit that
    /// is not trapped near the importer's depths when those are far off.
    pub(crate) fn scan_depths(&self, keys: &mut [Key]) {
        let steps = (MAX_LN_DEPTH / SCAN_STEP).round() as i32;
        for _ in 0..SCAN_PASSES {
            for p in 0..keys.len() {
                let segs = segments_of(p, keys.len());
                let mut best = (self.cost(keys, segs.clone()).0, keys[p].depth);
                for i in -steps..=steps {
                    keys[p].depth = (f64::from(i) * SCAN_STEP).exp();
                    let c = self.cost(keys, segs.clone()).0;
                    if c < best.0 {
                        best = (c, keys[p].depth);
                    }
                }
                keys[p].depth = best.1;
            }
        }
    }

    /// The seeds' depths: coarse scan and joint fit, alternated while they improve (each
    /// alone can stall: the scan on its grid, the joint fit in a valley of the start).
    /// Keeps the best depths found, never worse than the start.
    pub(crate) fn settle_seed_depths(&self, keys: &mut [Key], dev: &mut [f64]) {
        if keys.len() > SETTLE_MAX_KEYS {
            self.fit_depths(keys, dev);
            return;
        }
        let worst = |dev: &[f64]| dev.iter().copied().fold(0.0, f64::max);
        let mut best = (worst(dev), keys.to_vec());
        let mut trial = keys.to_vec();
        let mut trial_dev = dev.to_vec();
        for _ in 0..SETTLE_ROUNDS {
            self.scan_depths(&mut trial);
            self.evaluate(&trial, 0..=trial.len() - 2, &mut trial_dev);
            self.fit_depths(&mut trial, &mut trial_dev);
            let w = worst(&trial_dev);
            let halved = w < 0.5 * best.0;
            if w < best.0 {
                best = (w, trial.clone());
            }
            if !halved {
                break;
            }
        }
        keys.copy_from_slice(&best.1);
        self.evaluate(keys, 0..=keys.len() - 2, dev);
        if best.0 > self.options.tolerance && self.slide_seeds(keys, dev) {
            self.fit_depths(keys, dev);
        }
    }

    /// Moves each interior seed by up to [`SLIDE`] samples (its depth re-optimised) where
    /// that lowers the squared deviations of its segments. Returns whether any moved.
    fn slide_seeds(&self, keys: &mut [Key], dev: &mut [f64]) -> bool {
        let mut moved = false;
        for p in 1..keys.len() - 1 {
            let segs = segments_of(p, keys.len());
            let mut best = (self.cost(keys, segs.clone()).0, keys[p]);
            let (lo, hi) = (keys[p - 1].sample + 1, keys[p + 1].sample - 1);
            let home = keys[p].sample;
            for sample in home.saturating_sub(SLIDE).max(lo)..=(home + SLIDE).min(hi) {
                if sample == home {
                    continue;
                }
                let mut trial = keys.to_vec();
                trial[p] = Key { sample, depth: keys[p].depth };
                self.optimize_depth(&mut trial, p, dev);
                let c = self.cost(&trial, segs.clone()).0;
                if c < best.0 {
                    best = (c, trial[p]);
                }
            }
            moved |= best.1 != keys[p];
            keys[p] = best.1;
        }
        self.evaluate(keys, 0..=keys.len() - 2, dev);
        moved
    }

    /// The samples the residuals use, and per segment the range of them it covers.
    fn residual_samples(&self, keys: &[Key]) -> (Vec<usize>, Vec<Range<usize>>) {
        let mut picks = Vec::new();
        let mut ranges = Vec::with_capacity(keys.len() - 1);
        for seg in 0..keys.len() - 1 {
            let (a, b) = (keys[seg].sample, keys[seg + 1].sample);
            let start = picks.len();
            picks.extend((a..b).step_by(((b - a) / SAMPLES_PER_SEGMENT).max(1)));
            if seg + 2 == keys.len() {
                picks.push(b);
            }
            ranges.push(start..picks.len());
        }
        (picks, ranges)
    }

    /// Residuals (module docs) of the picked samples `rows` of segments `first..=last`, into `out`.
    fn residuals(&self, keys: &[Key], first: usize, last: usize, picks: &[usize], out: &mut [f64]) {
        let window = &keys[first.saturating_sub(1)..=(last + 2).min(keys.len() - 1)];
        let spline = self.spline(window);
        let knots: Vec<f64> = window.iter().map(|k| self.times[k.sample]).collect();
        let lenses: Vec<f64> = window.iter().map(|k| self.recorded[k.sample].lens).collect();
        let times: Vec<f64> = picks.iter().map(|&i| self.times[i]).collect();
        let mut row = 0;
        spline.sample_sorted(&times, |t, camera| {
            let rec = &self.recorded[picks[row]];
            let lens = scalar_catmull_rom(&lenses, &knots, t);
            // f scales with 1/tan(vfov/2) = e^{−lens}.
            let focal = rec.focal * (rec.lens - lens).exp();
            out[row * VIEW_CHART..(row + 1) * VIEW_CHART].copy_from_slice(&view_chart(rec, &camera, focal, lens, self.options.rho));
            row += 1;
        });
    }

    /// Fits every keyframe's depth jointly (module docs); keeps the result only if the
    /// largest true deviation does not grow. Returns whether the depths changed.
    pub(crate) fn fit_depths(&self, keys: &mut [Key], dev: &mut [f64]) -> bool {
        let k = keys.len();
        if k > MAX_KEYS {
            return false;
        }
        let (picks, ranges) = self.residual_samples(keys);
        let rows = |segs: std::ops::RangeInclusive<usize>| ranges[*segs.start()].start..ranges[*segs.end()].end;
        let all = |keys: &[Key], out: &mut [f64]| self.residuals(keys, 0, k - 2, &picks, out);
        let mut r = vec![0.0; picks.len() * VIEW_CHART];
        all(keys, &mut r);
        let mut cost: f64 = r.iter().map(|v| v * v).sum();
        let before = keys.to_vec();
        let worst_before = self.evaluate(keys, 0..=k - 2, dev);
        let mut damping = FIRST_DAMPING;
        let mut trial_r = r.clone();
        for _ in 0..ITERATIONS {
            // Jacobian columns, each over the rows of the keyframe's segments.
            let columns: Vec<(Range<usize>, Vec<f64>)> = (0..k)
                .map(|p| {
                    let segs = segments_of(p, k);
                    let span = rows(segs.clone());
                    let mut moved = keys.to_vec();
                    moved[p].depth *= STEP.exp();
                    let mut local = vec![0.0; span.len() * VIEW_CHART];
                    self.residuals(&moved, *segs.start(), *segs.end(), &picks[span.clone()], &mut local);
                    let base = &r[span.start * VIEW_CHART..span.end * VIEW_CHART];
                    (span, local.iter().zip(base).map(|(a, b)| (a - b) / STEP).collect())
                })
                .collect();
            let (normal, gradient) = normal_equations(&columns, &r);
            let mut improved = false;
            while damping < MAX_DAMPING {
                let mut a = normal.clone();
                for p in 0..k {
                    a[p * k + p] += damping * normal[p * k + p].max(1e-300);
                }
                let Some(step) = cholesky_solve(&mut a, &gradient, k) else {
                    damping *= 4.0;
                    continue;
                };
                let mut trial = keys.to_vec();
                for (key, delta) in trial.iter_mut().zip(&step) {
                    key.depth = (key.depth.ln() - delta).clamp(-MAX_LN_DEPTH, MAX_LN_DEPTH).exp();
                }
                all(&trial, &mut trial_r);
                let trial_cost: f64 = trial_r.iter().map(|v| v * v).sum();
                if trial_cost < cost {
                    let gain = (cost - trial_cost) / cost.max(f64::MIN_POSITIVE);
                    keys.copy_from_slice(&trial);
                    std::mem::swap(&mut r, &mut trial_r);
                    cost = trial_cost;
                    damping = (damping / 3.0).max(1e-12);
                    improved = gain > CONVERGED;
                    break;
                }
                damping *= 4.0;
            }
            if !improved {
                break;
            }
        }
        let worst = self.evaluate(keys, 0..=k - 2, dev);
        if worst > worst_before {
            keys.copy_from_slice(&before);
            self.evaluate(keys, 0..=k - 2, dev);
            return false;
        }
        true
    }
}

/// `JᵀJ` (dense, `k × k`) and `Jᵀr` from sparse columns.
fn normal_equations(columns: &[(Range<usize>, Vec<f64>)], r: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let k = columns.len();
    let mut normal = vec![0.0; k * k];
    let mut gradient = vec![0.0; k];
    for (p, (span_p, col_p)) in columns.iter().enumerate() {
        gradient[p] = col_p.iter().zip(&r[span_p.start * VIEW_CHART..span_p.end * VIEW_CHART]).map(|(a, b)| a * b).sum();
        for (q, (span_q, col_q)) in columns.iter().enumerate().skip(p) {
            let (lo, hi) = (span_p.start.max(span_q.start), span_p.end.min(span_q.end));
            if lo >= hi {
                continue;
            }
            let a = &col_p[(lo - span_p.start) * VIEW_CHART..(hi - span_p.start) * VIEW_CHART];
            let b = &col_q[(lo - span_q.start) * VIEW_CHART..(hi - span_q.start) * VIEW_CHART];
            let v: f64 = a.iter().zip(b).map(|(x, y)| x * y).sum();
            normal[p * k + q] = v;
            normal[q * k + p] = v;
        }
    }
    (normal, gradient)
}

/// Solves `A x = b` for symmetric positive definite `A` (overwritten); None if it is not.
fn cholesky_solve(a: &mut [f64], b: &[f64], k: usize) -> Option<Vec<f64>> {
    for j in 0..k {
        let mut d = a[j * k + j];
        for m in 0..j {
            d -= a[j * k + m] * a[j * k + m];
        }
        if !(d > 0.0) {
            return None;
        }
        let d = d.sqrt();
        a[j * k + j] = d;
        for i in j + 1..k {
            let mut v = a[i * k + j];
            for m in 0..j {
                v -= a[i * k + m] * a[j * k + m];
            }
            a[i * k + j] = v / d;
        }
    }
    let mut y = b.to_vec();
    for i in 0..k {
        for m in 0..i {
            y[i] -= a[i * k + m] * y[m];
        }
        y[i] /= a[i * k + i];
    }
    for i in (0..k).rev() {
        for m in i + 1..k {
            y[i] -= a[m * k + i] * y[m];
        }
        y[i] /= a[i * k + i];
    }
    Some(y)
}
