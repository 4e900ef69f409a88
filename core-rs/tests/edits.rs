//! In-place edits of a path (replace, insert, remove one keyframe) against
//! building it anew: the same samples to the last bit, the same gaps from a
//! [`GapCache`] that searched only the changed segments, and samples outside
//! the reported [`Change`] untouched.

mod common;

use glam::DVec3;
use optflowcam_core::{find_gaps, CameraPath, GapCache, Method, UserKey, PAPER_RHO};
use common::unit_quat;
use proptest::prelude::*;

const ASPECT: f64 = 1.5;

/// A keyframe with a random view (offset along −a of a random rotation), FOV 30°–70°.
fn key() -> impl Strategy<Value = UserKey> {
    (prop::array::uniform3(-10.0..10.0f64), 0.1..20.0f64, unit_quat(), 30.0..70.0f64).prop_map(|(poi, dist, q, fov)| UserKey {
        time: 0.0,
        poi: DVec3::from_array(poi),
        offset: -(q * DVec3::Z) * dist,
        up: q * DVec3::Y,
        vfov: fov.to_radians(),
    })
}

fn timed(keys: Vec<UserKey>) -> Vec<UserKey> {
    keys.into_iter().enumerate().map(|(i, k)| UserKey { time: 1.5 * i as f64, ..k }).collect()
}

#[derive(Clone, Debug)]
enum Edit {
    Replace(usize, UserKey),
    Insert(usize, UserKey),
    Remove(usize),
}

fn edit() -> impl Strategy<Value = Edit> {
    prop_oneof![
        (any::<prop::sample::Index>(), key()).prop_map(|(i, k)| Edit::Replace(i.index(1000), k)),
        (any::<prop::sample::Index>(), key()).prop_map(|(i, k)| Edit::Insert(i.index(1000), k)),
        any::<prop::sample::Index>().prop_map(|i| Edit::Remove(i.index(1000))),
    ]
}

fn samples(path: &CameraPath, times: &[f64]) -> Vec<f64> {
    let mut out = Vec::new();
    path.sample_into(times, &mut out).expect("a finite path");
    out
}

fn method() -> impl Strategy<Value = Method> {
    (0u32..4).prop_map(|c| Method::from_code(c).unwrap())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(60))]

    #[test]
    fn edits_in_place_equal_a_new_path(keys in prop::collection::vec(key(), 3..8), edits in prop::collection::vec(edit(), 1..6), method in method()) {
        let mut keys = timed(keys);
        let mut path = CameraPath::new(&keys, method, PAPER_RHO, ASPECT);
        let mut cache = GapCache::new(keys.len() - 1);
        if let Some(spline) = path.spline() {
            cache.gaps(spline).expect("gaps");
        }
        for e in edits {
            let before_keys = keys.clone();
            let times: Vec<f64> = (0..=120).map(|i| before_keys[before_keys.len() - 1].time * f64::from(i) / 120.0).collect();
            let before = samples(&path, &times);
            let n = keys.len();
            let change = match e {
                Edit::Replace(i, k) => {
                    let i = i % n;
                    let k = UserKey { time: keys[i].time, ..k };
                    keys[i] = k;
                    let c = path.replace_key(i, k);
                    cache.invalidate(c.segments.clone());
                    c
                }
                Edit::Insert(i, k) => {
                    // Between keyframes i−1 and i (or after the last).
                    let i = 1 + i % (n - 1);
                    let k = UserKey { time: 0.5 * (keys[i - 1].time + keys[i].time), ..k };
                    keys.insert(i, k);
                    let c = path.insert_key(i, k);
                    cache.key_inserted(i, c.segments.clone());
                    c
                }
                Edit::Remove(i) if n > 3 => {
                    let i = i % n;
                    keys.remove(i);
                    let c = path.remove_key(i);
                    cache.key_removed(i, c.segments.clone());
                    c
                }
                Edit::Remove(_) => continue,
            };
            let fresh = CameraPath::new(&keys, method, PAPER_RHO, ASPECT);
            let times_after: Vec<f64> = times.iter().map(|t| t.min(keys[keys.len() - 1].time)).collect();
            prop_assert_eq!(samples(&path, &times_after), samples(&fresh, &times_after), "after {:?}", e);
            // Outside the change, the path is as before (same times, same values).
            let after = samples(&path, &times);
            for (j, &t) in times.iter().enumerate() {
                // Within both the old and the new knot range (an end keyframe's edit moves the range).
                let inside = t >= keys[0].time.max(before_keys[0].time) && t <= keys[keys.len() - 1].time.min(before_keys[before_keys.len() - 1].time);
                if !change.everything && inside && (t < change.start || t > change.end) {
                    prop_assert_eq!(&after[13 * j..13 * j + 13], &before[13 * j..13 * j + 13], "t = {} outside {:?}", t, change);
                }
            }
            if let (Some(spline), Some(fresh_spline)) = (path.spline(), fresh.spline()) {
                let cached: Vec<f64> = cache.gaps(spline).expect("gaps").iter().map(|g| g.time).collect();
                let searched: Vec<f64> = find_gaps(fresh_spline).expect("gaps").iter().map(|g| g.time).collect();
                prop_assert_eq!(cached, searched);
            }
        }
    }
}
