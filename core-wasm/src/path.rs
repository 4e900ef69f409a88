//! The path handle of the wasm boundary (in the spirit of rapier.js's
//! handles): a camera path built once per document change — keyframes
//! validated once, knots, the spline's level-1 geodesics — then queried and
//! edited in place, with flat `Float64Array`s in and out (layouts as in
//! the crate docs). The facade's one-shot calls (`samplePath`, `findGaps`, …) are
//! this handle built, queried once and freed.
//!
//! # Lifecycle
//!
//! `new PathHandle(keys, method, rho, aspect)` builds it; queries never change
//! it; `replace_key` / `insert_key` / `remove_key` edit one keyframe and set up
//! again only the segments that use it (four for the splines), forget those
//! segments' gaps and return the time range `[start, end, everything]` where
//! the path changed, so the caller re-samples only there. The JavaScript side
//! frees it with `free()` when the document's path is replaced
//! (wasm-bindgen's FinalizationRegistry frees a forgotten one). A failed edit
//! leaves the handle as it was.

use crate::{check_times, err, path_closed_from, push_gap, redistributed, repair_output, uniform_times, Failure};
use optflowcam_core::input::{parse_key_at, MAX_KEYS, MAX_SAMPLES};
use optflowcam_core::{measure_arc_length, speed_of_samples, CameraPath, Change, GapCache, UserError, SAMPLE_STRIDE};
use wasm_bindgen::prelude::*;

/// A camera path held by the core for queries and in-place edits.
#[wasm_bindgen]
pub struct PathHandle {
    path: CameraPath,
    /// Each segment's gaps, searched on demand (OptFlowCam only).
    gaps: Option<GapCache>,
}

#[wasm_bindgen]
impl PathHandle {
    /// Validates `keys` (`optflowcam_core::input` layout) and settings and builds the
    /// path; `closing` > 0 closes it, joining the last keyframe back to the
    /// first over that many seconds (`CameraPath::closed`), 0 leaves it open.
    /// A closed path's samples, arc length, gaps, repair and redistribution
    /// cover the closing segment (to the loop end, last time + `closing`).
    ///
    /// # Errors
    /// As `sample_path`: the keyframe and the problem; a negative or non-finite `closing`.
    #[wasm_bindgen(constructor)]
    pub fn new(keys: &[f64], method: u32, rho: f64, aspect: f64, closing: f64) -> Result<PathHandle, Failure> {
        let (_, path) = path_closed_from(keys, method, rho, aspect, closing)?;
        let gaps = path.spline().map(|spline| GapCache::new(spline.segment_count()));
        Ok(Self { path, gaps })
    }

    /// Number of keyframes.
    #[wasm_bindgen(getter)]
    #[must_use]
    pub fn key_count(&self) -> u32 {
        self.path.user_keys().len() as u32
    }

    /// Samples at `times` (seconds), `SAMPLE_STRIDE` per sample.
    ///
    /// # Errors
    /// Non-finite times, too many, or a path that leaves the range of `f64`.
    pub fn sample_at(&self, times: &[f64]) -> Result<Vec<f64>, Failure> {
        check_times(times)?;
        let mut out = Vec::with_capacity(times.len() * SAMPLE_STRIDE);
        self.path.sample_into(times, &mut out)?;
        Ok(out)
    }

    /// Samples `first..=last` of `count` equally spaced from the first to the
    /// last keyframe time, both included.
    ///
    /// # Errors
    /// A count below 2 or above the limit, a range outside it, or a path that leaves `f64`.
    pub fn sample_uniform(&self, count: u32, first: u32, last: u32) -> Result<Vec<f64>, Failure> {
        let (count, first, last) = (count as usize, first as usize, last as usize);
        if !(2..=MAX_SAMPLES).contains(&count) {
            return Err(err(format!("sample count must be between 2 and {MAX_SAMPLES}, got {count}")));
        }
        if first > last || last >= count {
            return Err(err(format!("uniform samples {first}..={last} of {count} are not a range of 2 to {MAX_SAMPLES} samples")));
        }
        let mut out = Vec::with_capacity((last - first + 1) * SAMPLE_STRIDE);
        self.path.sample_into(&uniform_times(&self.path, count, first, last), &mut out)?;
        Ok(out)
    }

    /// Image-flow speed (Eq. 22) of the path sampled at `times` (sorted), as
    /// [`crate::image_flow_speed`] of those samples.
    ///
    /// # Errors
    /// As [`Self::sample_at`].
    pub fn speeds_at(&self, times: &[f64]) -> Result<Vec<f64>, Failure> {
        Ok(speed_of_samples(&self.sample_at(times)?))
    }

    /// The metric arc-length table (`optflowcam_core::measure_arc_length`): `[n, times (n),
    /// lengths (n), chord speeds (n − 1), start speeds (n − 1), end speeds (n − 1)]`.
    ///
    /// # Errors
    /// A path that leaves the range of `f64`.
    pub fn arc_length(&self) -> Result<Vec<f64>, Failure> {
        let table = measure_arc_length(&self.path)?;
        let mut out = Vec::with_capacity(1 + 5 * table.times.len());
        out.push(table.times.len() as f64);
        for part in [&table.times, &table.lengths, &table.chord_speeds, &table.start_speeds, &table.end_speeds] {
            out.extend_from_slice(part);
        }
        Ok(out)
    }

    /// The gaps of an OptFlowCam path (`GAP_STRIDE` per gap; none for the other
    /// methods, whose paths do not jump). Searches only segments changed since.
    ///
    /// # Errors
    /// A path that leaves the range of `f64` beside a gap.
    pub fn gaps(&mut self) -> Result<Vec<f64>, Failure> {
        let (Some(cache), Some(spline)) = (&mut self.gaps, self.path.spline()) else { return Ok(Vec::new()) };
        let mut out = Vec::new();
        for gap in cache.gaps(spline)? {
            push_gap(&mut out, &gap, &self.path);
        }
        Ok(out)
    }

    /// The repair of the gaps (layout: `crate::repair_output`; the path is not changed:
    /// the caller adds the keyframes to its document and builds the new path).
    ///
    /// # Errors
    /// Not an OptFlowCam path, or a path that leaves the range of `f64`.
    pub fn fix_gaps(&self) -> Result<Vec<f64>, Failure> {
        if self.path.spline().is_none() {
            return Err(err("gaps exist only on OptFlowCam paths; switch the interpolation to OptFlowCam to fix them"));
        }
        repair_output(&self.path)
    }

    /// New keyframe times with spacing `∝ dist^alpha` by geodesic distance (0 uniform,
    /// ½ centripetal, 1 chordal), keeping the first and last times.
    ///
    /// # Errors
    /// `alpha` outside `[0, 1]`, or neighbours at distance 0 with `alpha > 0`.
    pub fn redistribute_times(&self, alpha: f64) -> Result<Vec<f64>, Failure> {
        redistributed(&self.path, alpha)
    }

    /// Replaces keyframe `index` with `key` (one `optflowcam_core::input` record, its
    /// time strictly between its neighbours'). Returns `[start, end, everything]`.
    ///
    /// # Errors
    /// A bad index or keyframe, or a time out of order; the handle is unchanged.
    pub fn replace_key(&mut self, index: u32, key: &[f64]) -> Result<Vec<f64>, Failure> {
        let i = index as usize;
        let n = self.path.user_keys().len();
        if i >= n {
            return Err(err(format!("keyframe index {i} is out of range; the path has {n} keyframes")));
        }
        let key = parse_key_at(key, i)?;
        self.check_order(i, key.time, (i > 0).then(|| (i - 1, i - 1)), (i + 1 < n).then_some((i + 1, i + 1)))?;
        let change = self.path.replace_key(i, key);
        if let Some(cache) = &mut self.gaps {
            cache.invalidate(change.segments.clone());
        }
        Ok(change_record(&change))
    }

    /// Inserts `key` as keyframe `index` (its time strictly between keyframes
    /// `index − 1` and `index`). Returns `[start, end, everything]`.
    ///
    /// # Errors
    /// A bad index or keyframe, a time out of order, or too many keyframes; the handle is unchanged.
    pub fn insert_key(&mut self, index: u32, key: &[f64]) -> Result<Vec<f64>, Failure> {
        let i = index as usize;
        let n = self.path.user_keys().len();
        if i > n {
            return Err(err(format!("keyframe index {i} is out of range for an insertion into {n} keyframes")));
        }
        if n + 1 > MAX_KEYS {
            return Err(err(format!("too many keyframes: {} (at most {MAX_KEYS})", n + 1)));
        }
        let key = parse_key_at(key, i)?;
        // Keyframes i − 1 and i of the path become i − 1 and i + 1.
        self.check_order(i, key.time, (i > 0).then(|| (i - 1, i - 1)), (i < n).then_some((i, i + 1)))?;
        let change = self.path.insert_key(i, key);
        if let Some(cache) = &mut self.gaps {
            cache.key_inserted(i, change.segments.clone());
        }
        Ok(change_record(&change))
    }

    /// Removes keyframe `index` (a path keeps at least 2). Returns `[start, end, everything]`.
    ///
    /// # Errors
    /// A bad index, or only 2 keyframes left; the handle is unchanged.
    pub fn remove_key(&mut self, index: u32) -> Result<Vec<f64>, Failure> {
        let i = index as usize;
        let n = self.path.user_keys().len();
        if i >= n {
            return Err(err(format!("keyframe index {i} is out of range; the path has {n} keyframes")));
        }
        if n <= 2 {
            return Err(err("a path needs at least 2 keyframes; this one has 2"));
        }
        let change = self.path.remove_key(i);
        if let Some(cache) = &mut self.gaps {
            cache.key_removed(i, change.segments.clone());
        }
        Ok(change_record(&change))
    }
}

impl PathHandle {
    /// A keyframe at `time`, to be keyframe `i`, must come after the path's
    /// keyframe `before` and before `after`; each is `(index now, index named
    /// in the message)` (they differ for the keyframe after an insertion).
    fn check_order(&self, i: usize, time: f64, before: Option<(usize, usize)>, after: Option<(usize, usize)>) -> Result<(), Failure> {
        let keys = self.path.user_keys();
        if let Some((b, named)) = before.filter(|&(b, _)| !(time > keys[b].time)) {
            let message = format!("keyframe {{0}}: time {time} s is not after keyframe {{1}}'s {} s (times must strictly increase)", keys[b].time);
            return Err(UserError::about(&[i, named], message).into());
        }
        if let Some((a, named)) = after.filter(|&(a, _)| !(time < keys[a].time)) {
            let message = format!("keyframe {{0}}: time {time} s is not before keyframe {{1}}'s {} s (times must strictly increase)", keys[a].time);
            return Err(UserError::about(&[i, named], message).into());
        }
        Ok(())
    }
}

/// `[start, end, everything (0 or 1)]` of an edit.
fn change_record(change: &Change) -> Vec<f64> {
    vec![change.start, change.end, f64::from(u8::from(change.everything))]
}
