//! The steps of keyframe fitting (`crate::fit` states what they guarantee).
//!
//! Keyframes are recorded samples whose POI may slide along the view ray
//! ([`Key::depth`]): the image stays the recorded one, only the spline through
//! the keyframes changes. A Catmull-Rom segment depends on its four nearest
//! keyframes alone, so every step re-evaluates only the samples of the
//! segments it touches (segment `j` runs from keyframe `j` to `j + 1` and
//! depends on keyframes `j − 1 ..= j + 2`).

use crate::camera::Camera;
use super::kinks::kink_candidates;
use super::{deviation, Fit, FitOptions, Key, RecordedCamera};
use crate::gaps::find_gaps;
use crate::lens::scalar_catmull_rom;
use crate::spline::CatmullRom;
use std::ops::RangeInclusive;

/// Kinks of the recording smaller than this fraction of the tolerance (`T ≈ |Δc''|·h²`, see
/// `super::kinks`) are not worth a keyframe: smoothing over a kink across a segment of
/// length `L` costs about `|Δc''|·L²/8 = T·(L/h)²/8`, below the tolerance for segments up
/// to 30 steps long when `T < tolerance/112`.
const KINK_FLOOR: f64 = 1e-2;
/// How many times gap repair and re-insertion may alternate.
const MAX_GAP_PASSES: usize = 8;
/// A keyframe's POI may move to between `1/e^this` and `e^this` times its recorded distance (×/÷ 10).
pub(crate) const MAX_LN_DEPTH: f64 = 3.0 * std::f64::consts::LN_10;
/// Parabolic steps per depth search, its first probe and smallest probe in `ln depth`, and its largest step.
const DEPTH_STEPS: usize = 12;
const DEPTH_PROBE: f64 = 0.05;
const DEPTH_MIN_PROBE: f64 = 1e-7;
const DEPTH_MAX_STEP: f64 = 0.5;
/// A removal whose excess is below this multiple of the tolerance is retried with the POIs of
/// the keyframes beside the hole slid along their rays.
const REPAIRABLE: f64 = 3.0;
/// Samples per segment the depth search looks at (the result is checked at all of them).
const DEPTH_SAMPLES: usize = 24;

pub(crate) fn fit(recorded: &[RecordedCamera], options: FitOptions) -> Fit {
    let f = Fitter { recorded, times: recorded.iter().map(|r| r.time).collect(), options };
    let n = recorded.len();
    let key = |sample| Key { sample, depth: 1.0 };
    let mut keys = vec![key(0)];
    let kinks = kink_candidates(recorded, options.rho, options.tolerance * KINK_FLOOR);
    if kinks.len() + 2 <= options.max_keys {
        keys.extend(kinks.into_iter().filter(|&k| k > 0 && k < n - 1).map(key));
    }
    keys.push(key(n - 1));
    let mut dev = vec![0.0; n];
    f.evaluate(&keys, 0..=keys.len() - 2, &mut dev);
    f.settle_seed_depths(&mut keys, &mut dev);
    f.insert_until_within(&mut keys, &mut dev);
    f.remove_redundant(&mut keys, &mut dev);
    let mut gaps = 0;
    for _ in 0..MAX_GAP_PASSES {
        gaps = f.insert_at_gaps(&mut keys, &mut dev);
        if gaps == 0 {
            break;
        }
        f.insert_until_within(&mut keys, &mut dev);
    }
    if gaps > 0 {
        gaps = find_gaps(&f.spline(&keys)).map_or(0, |g| g.len());
    }
    Fit { keys, deviations: dev, gaps }
}

pub(crate) struct Fitter<'a> {
    pub(crate) recorded: &'a [RecordedCamera],
    pub(crate) times: Vec<f64>,
    pub(crate) options: FitOptions,
}

/// Segments whose four keyframes include keyframe `p` of `count`.
pub(crate) fn segments_of(p: usize, count: usize) -> RangeInclusive<usize> {
    p.saturating_sub(2)..=(p + 1).min(count - 2)
}

impl Fitter<'_> {
    pub(crate) fn spline(&self, keys: &[Key]) -> CatmullRom {
        let cams: Vec<Camera> = keys.iter().map(|k| self.recorded[k.sample].at_depth(k.depth)).collect();
        let knots: Vec<f64> = keys.iter().map(|k| self.times[k.sample]).collect();
        CatmullRom::new(&cams, &knots, self.options.rho)
    }

    /// Writes the deviation of every sample in segments `segs` into `out`; returns their maximum.
    ///
    /// A spline over the segments' keyframes plus one on each side equals the full spline there.
    pub(crate) fn evaluate(&self, keys: &[Key], segs: RangeInclusive<usize>, out: &mut [f64]) -> f64 {
        let (first, last) = (*segs.start(), *segs.end());
        let window = &keys[first.saturating_sub(1)..=(last + 2).min(keys.len() - 1)];
        let spline = self.spline(window);
        let knots: Vec<f64> = window.iter().map(|k| self.times[k.sample]).collect();
        let lenses: Vec<f64> = window.iter().map(|k| self.recorded[k.sample].lens).collect();
        let from = keys[first].sample;
        let mut i = from;
        let mut worst = 0.0_f64;
        spline.sample_sorted(&self.times[from..=keys[last + 1].sample], |t, camera| {
            let d = deviation(&camera, scalar_catmull_rom(&lenses, &knots, t), &self.recorded[i], self.options.rho);
            out[i] = d;
            worst = worst.max(d);
            i += 1;
        });
        worst
    }

    /// The eye-to-POI distance of keyframe `k`.
    fn poi_distance(&self, k: Key) -> f64 {
        let r = &self.recorded[k.sample];
        k.depth * r.focal * r.camera.s
    }

    /// Inserts `sample` as a keyframe and re-evaluates what it changed. Its POI distance is
    /// interpolated (in log, by time) from its neighbours', so the spline between them keeps
    /// their scale whatever the importer's POI rule said for this sample.
    fn insert(&self, keys: &mut Vec<Key>, sample: usize, dev: &mut [f64]) {
        let p = keys.partition_point(|k| k.sample < sample);
        debug_assert!(p > 0 && p < keys.len() && keys[p].sample != sample);
        let (a, b) = (keys[p - 1], keys[p]);
        let u = (self.times[sample] - self.times[a.sample]) / (self.times[b.sample] - self.times[a.sample]);
        let distance = (self.poi_distance(a).ln() * (1.0 - u) + self.poi_distance(b).ln() * u).exp();
        let own = &self.recorded[sample];
        let depth = (distance / (own.focal * own.camera.s)).clamp((-MAX_LN_DEPTH).exp(), MAX_LN_DEPTH.exp());
        keys.insert(p, Key { sample, depth });
        self.evaluate(keys, segments_of(p, keys.len()), dev);
    }

    /// The worst sample becomes a keyframe until all are within the tolerance (or `max_keys`).
    fn insert_until_within(&self, keys: &mut Vec<Key>, dev: &mut [f64]) {
        while keys.len() < self.options.max_keys {
            let (worst, d) = worst_of(dev);
            if d <= self.options.tolerance {
                return;
            }
            self.insert(keys, worst, dev);
        }
    }

    /// Sum of squared deviations and the largest one over segments `segs`, from at most
    /// [`DEPTH_SAMPLES`] samples per segment (the objective of the depth search).
    pub(crate) fn cost(&self, keys: &[Key], segs: RangeInclusive<usize>) -> (f64, f64) {
        let (first, last) = (*segs.start(), *segs.end());
        let lo = first.saturating_sub(1);
        let window = &keys[lo..=(last + 2).min(keys.len() - 1)];
        let spline = self.spline(window);
        let knots: Vec<f64> = window.iter().map(|k| self.times[k.sample]).collect();
        let lenses: Vec<f64> = window.iter().map(|k| self.recorded[k.sample].lens).collect();
        let mut picks: Vec<usize> = Vec::new();
        for seg in first..=last {
            let (a, b) = (keys[seg].sample, keys[seg + 1].sample);
            let step = ((b - a) / DEPTH_SAMPLES).max(1);
            picks.extend((a..b).step_by(step));
        }
        picks.push(keys[last + 1].sample);
        let times: Vec<f64> = picks.iter().map(|&i| self.times[i]).collect();
        let (mut sum, mut worst, mut at) = (0.0, 0.0_f64, 0);
        spline.sample_sorted(&times, |t, camera| {
            let d = deviation(&camera, scalar_catmull_rom(&lenses, &knots, t), &self.recorded[picks[at]], self.options.rho);
            sum += d * d;
            worst = worst.max(d);
            at += 1;
        });
        (sum, worst)
    }

    /// Slides keyframe `p`'s POI along its view ray (the image stays the recorded one) to the
    /// depth that minimises the squared deviations of its segments: parabolic steps on
    /// `ln depth`, within ×/÷ `e^MAX_LN_DEPTH` of the recorded depth. The move is kept only
    /// if the worst deviation of those segments stays within `max(before, tolerance)`.
    /// Returns that worst deviation (all samples, written to `dev`).
    pub(crate) fn optimize_depth(&self, keys: &mut [Key], p: usize, dev: &mut [f64]) -> f64 {
        let segs = segments_of(p, keys.len());
        let at = |keys: &mut [Key], x: f64| {
            keys[p].depth = x.exp();
            self.cost(keys, segs.clone())
        };
        let start = keys[p].depth.ln();
        let (start_sum, start_worst) = at(keys, start);
        let (mut x, mut fx) = (start, start_sum);
        let mut h = DEPTH_PROBE;
        for _ in 0..DEPTH_STEPS {
            let (fm, fp) = (at(keys, x - h).0, at(keys, x + h).0);
            let curvature = fp - 2.0 * fx + fm;
            // The parabola's vertex, or a downhill step where the cost is not convex here.
            let step = if curvature > 0.0 { -0.5 * h * (fp - fm) / curvature } else if fp < fm { h } else { -h };
            let next = (x + step.clamp(-DEPTH_MAX_STEP, DEPTH_MAX_STEP)).clamp(-MAX_LN_DEPTH, MAX_LN_DEPTH);
            let f_next = at(keys, next).0;
            if f_next < fx {
                (x, fx) = (next, f_next);
                h = (0.5 * step.abs()).clamp(DEPTH_MIN_PROBE, DEPTH_PROBE);
            } else {
                h *= 0.25;
            }
            if h < DEPTH_MIN_PROBE {
                break;
            }
        }
        keys[p].depth = x.exp();
        let worst = self.cost(keys, segs.clone()).1;
        if fx >= start_sum || worst > start_worst.max(self.options.tolerance) {
            keys[p].depth = start.exp();
        }
        self.evaluate(keys, segs, dev)
    }

    /// Drops every interior keyframe the tolerance allows, left to right; when the rest
    /// exceeds it, the two keyframes beside the hole may slide their POIs to make up.
    fn remove_redundant(&self, keys: &mut Vec<Key>, dev: &mut [f64]) {
        let mut trial_dev = dev.to_vec();
        let mut p = 1;
        while p + 1 < keys.len() {
            let mut trial = keys.clone();
            trial.remove(p);
            // The segments that had keyframe p among their four, and those of its neighbours.
            let segs = p.saturating_sub(3)..=(p + 1).min(trial.len() - 2);
            let (from, to) = (trial[*segs.start()].sample, trial[*segs.end() + 1].sample);
            // A subset of the samples already too far off rules the removal out (cheaply).
            if self.cost(&trial, segs.clone()).1 >= REPAIRABLE * self.options.tolerance {
                p += 1;
                continue;
            }
            let mut worst = self.evaluate(&trial, segs.clone(), &mut trial_dev);
            // Sliding the neighbours' POIs can make up for a small excess, rarely for a large one.
            if worst > self.options.tolerance && worst < REPAIRABLE * self.options.tolerance {
                self.optimize_depth(&mut trial, p - 1, &mut trial_dev);
                self.optimize_depth(&mut trial, p, &mut trial_dev);
                worst = self.evaluate(&trial, segs, &mut trial_dev);
            }
            if worst <= self.options.tolerance {
                dev[from..=to].copy_from_slice(&trial_dev[from..=to]);
                *keys = trial;
            } else {
                trial_dev[from..=to].copy_from_slice(&dev[from..=to]);
                p += 1;
            }
        }
    }

    /// Makes the samples around every gap keyframes; returns how many gaps there were.
    fn insert_at_gaps(&self, keys: &mut Vec<Key>, dev: &mut [f64]) -> usize {
        // A spline that leaves the range of f64 beside a gap has infinite deviations
        // there, which the insertion pass repairs; there is no gap to place keys at.
        let Ok(gaps) = find_gaps(&self.spline(keys)) else { return 0 };
        for gap in &gaps {
            let after = self.times.partition_point(|&t| t <= gap.time).min(self.times.len() - 1);
            for sample in [after.saturating_sub(1), after] {
                if keys.len() < self.options.max_keys && !keys.iter().any(|k| k.sample == sample) {
                    self.insert(keys, sample, dev);
                }
            }
        }
        gaps.len()
    }
}

fn worst_of(dev: &[f64]) -> (usize, f64) {
    dev.iter().copied().enumerate().fold((0, f64::NEG_INFINITY), |best, (i, d)| if d > best.1 { (i, d) } else { best })
}
