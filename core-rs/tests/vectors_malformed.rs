//! The `vectors` target must fail on anything it cannot check, and on wrong
//! values of every field it compares: each test writes a vectors directory
//! with one defect and runs the same checker (`tests/reference/mod.rs`) the
//! target runs, expecting a failure that names the defect and a non-zero exit.

mod reference;

use serde_json::{json, Value};
use std::path::{Path, PathBuf};

fn public(file: &str) -> Value {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/vectors").join(file);
    serde_json::from_str(&std::fs::read_to_string(path).expect("the public vectors")).expect("JSON")
}

/// A fresh directory holding `files` (name, content).
fn vectors_dir(test: &str, files: &[(&str, Value)]) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("optflowcam-vectors-{test}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temp dir");
    for (name, content) in files {
        std::fs::write(dir.join(name), content.to_string()).expect("write vector file");
    }
    dir
}

/// Runs the checker on a copy of `file` whose first case `mutate` changes (case
/// `id`), and asserts that it fails with a line containing `needle`.
fn fails_with(test: &str, file: &str, id: &str, mutate: impl Fn(&mut Value), needle: &str) {
    let mut doc = public(file);
    let cases = doc["cases"].as_array_mut().expect("cases");
    let case = cases.iter_mut().find(|c| c["id"] == id).expect("the case");
    mutate(case);
    let dir = vectors_dir(test, &[(file, doc)]);
    let outcome = reference::run(&dir);
    std::fs::remove_dir_all(&dir).ok();
    assert_ne!(outcome.exit_code(), 0, "{test}: expected a failure, got {}", outcome.summary());
    assert!(outcome.failed >= 1);
    assert!(outcome.lines.iter().any(|l| l.contains(id) && l.contains(needle)), "{test}: no line with {needle:?} in {:#?}", outcome.lines);
}

fn remove(path: &'static [&'static str]) -> impl Fn(&mut Value) {
    move |case: &mut Value| {
        let (last, parents) = path.split_last().expect("a path");
        let mut v = case;
        for p in parents {
            v = if let Ok(i) = p.parse::<usize>() { &mut v[i] } else { &mut v[*p] };
        }
        v.as_object_mut().expect("an object").remove(*last);
    }
}

#[test]
fn the_public_copy_passes_with_every_spline_case_twice() {
    let outcome = reference::run(&Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/vectors"));
    let (geodesics, splines) = (public("geodesic.json")["cases"].as_array().unwrap().len(), public("spline.json")["cases"].as_array().unwrap().len());
    assert_eq!((outcome.passed, outcome.failed), (geodesics + 2 * splines, 0), "{:#?}", outcome.lines);
    assert_eq!(outcome.exit_code(), 0);
}

#[test]
fn missing_fields_fail() {
    fails_with("no-samples", "spline.json", "sp3_generic", remove(&["expected", "samples"]), "`expected.samples`");
    fails_with("no-eye", "spline.json", "sp4_generic", remove(&["expected", "samples", "3", "eye"]), "`expected.samples[3].eye`");
    fails_with("no-f", "geodesic.json", "geo_generic_1", remove(&["f"]), "`case.f`");
    fails_with("no-distance", "geodesic.json", "geo_generic_2", remove(&["expected", "distance"]), "`expected.distance`");
    fails_with("no-xi", "geodesic.json", "geo_generic_3", remove(&["expected", "xi_abs"]), "`expected.xi_abs`");
    fails_with("no-axis", "geodesic.json", "geo_generic_3", remove(&["expected", "axis"]), "`expected.axis`");
    fails_with("no-discontinuities", "spline.json", "sp4_generic", remove(&["expected", "discontinuities"]), "`expected.discontinuities`");
    fails_with("no-key-distances", "spline.json", "sp_two_keys", remove(&["expected", "key_distances"]), "`expected.key_distances`");
    fails_with("empty-samples", "geodesic.json", "geo_identical", |c| c["expected"]["samples"] = json!([]), "is empty");
}

#[test]
fn wrong_values_of_every_compared_field_fail() {
    let nudge = |path: &'static [&'static str], by: f64| {
        move |case: &mut Value| {
            let mut v = &mut *case;
            for p in path {
                v = if let Ok(i) = p.parse::<usize>() { &mut v[i] } else { &mut v[*p] };
            }
            *v = json!(v.as_f64().expect("a number") * (1.0 + by));
        }
    };
    fails_with("b0", "geodesic.json", "geo_generic_1", nudge(&["expected", "b0"], 1e-6), "b0");
    fails_with("r1", "geodesic.json", "geo_generic_1", nudge(&["expected", "r1"], 1e-6), "r1");
    fails_with("dr", "geodesic.json", "geo_scale_1e3", nudge(&["expected", "dr"], 1e-6), "dr");
    fails_with("d", "geodesic.json", "geo_generic_2", nudge(&["expected", "d"], 1e-6), "d:");
    fails_with("axis", "geodesic.json", "geo_generic_2", nudge(&["expected", "axis", "0"], -2.0), "axis");
    fails_with("eye", "spline.json", "sp6_rover_frames", nudge(&["expected", "samples", "10", "eye", "1"], 1e-7), "eye");
    fails_with("eye-jump", "spline.json", "sp4_generic", nudge(&["expected", "discontinuities", "1", "eye_jump"], 1e-3), "eye jump");
    fails_with("rotation-jump", "spline.json", "sp4_generic", nudge(&["expected", "discontinuities", "0", "rotation_jump_deg"], 1e-3), "rotation jump");
    fails_with("jumps", "spline.json", "sp3_generic", |c| c["expected"]["jumps"] = json!([17]), "jumps");
    fails_with("b-for-zoom", "geodesic.json", "geo_zoom_only", |c| c["expected"]["b0"] = json!(1.0), "d = 0");
}

#[test]
fn files_without_cases_and_empty_directories_fail() {
    let dir = vectors_dir("no-cases", &[("spline.json", json!({ "kind": "catmull_rom" }))]);
    let outcome = reference::run(&dir);
    assert!(outcome.exit_code() != 0 && outcome.lines.iter().any(|l| l.contains("no `cases`")), "{:#?}", outcome.lines);
    let dir2 = vectors_dir("empty", &[]);
    let empty = reference::run(&dir2);
    assert!(empty.exit_code() != 0 && empty.lines.iter().any(|l| l.contains("no *.json")), "{:#?}", empty.lines);
    let dir3 = vectors_dir("unknown-kind", &[("x.json", json!({ "cases": [{ "id": "odd", "kind": "bezier" }] }))]);
    let odd = reference::run(&dir3);
    assert!(odd.exit_code() != 0 && odd.lines.iter().any(|l| l.contains("unknown case kind")), "{:#?}", odd.lines);
    for d in [dir, dir2, dir3] {
        std::fs::remove_dir_all(d).ok();
    }
}
