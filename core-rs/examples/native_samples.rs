//! Prints, as JSON, the native results for every case of the reference vectors
//! (geodesic samples and distances, spline samples), so that the wasm build can
//! be compared with native code (web/headless/core/core.test.ts).
//!
//! `cargo run -p optflowcam-core --example native_samples -- <vectors dir>`
//! Output: `{ "<case id>": [m x, m y, m z, s, R row-major…, per sample] }`; geodesic
//! entries start with the distance.

use glam::{DMat3, DVec3};
use optflowcam_core::{Camera, CatmullRom, Geodesic, PAPER_RHO};
use serde_json::{json, Map, Value};

fn camera(v: &Value) -> Camera {
    let f = |x: &Value| x.as_f64().unwrap();
    let e = |i: usize, j: usize| f(&v["R"][i][j]);
    let r = DMat3::from_cols(
        DVec3::new(e(0, 0), e(1, 0), e(2, 0)),
        DVec3::new(e(0, 1), e(1, 1), e(2, 1)),
        DVec3::new(e(0, 2), e(1, 2), e(2, 2)),
    );
    Camera::from_msr(DVec3::new(f(&v["m"][0]), f(&v["m"][1]), f(&v["m"][2])), f(&v["s"]), r)
}

fn push(out: &mut Vec<f64>, c: &Camera) {
    let r = c.rotation();
    out.extend_from_slice(&[c.m.x, c.m.y, c.m.z, c.s]);
    for row in 0..3 {
        out.extend_from_slice(&[r.col(0)[row], r.col(1)[row], r.col(2)[row]]);
    }
}

fn main() {
    let dir = std::env::args().nth(1).expect("usage: native_samples <vectors dir>");
    let mut result = Map::new();
    let mut files: Vec<_> = std::fs::read_dir(&dir).unwrap().filter_map(|e| e.ok().map(|e| e.path())).collect();
    files.sort();
    for file in files.iter().filter(|p| p.extension().is_some_and(|x| x == "json")) {
        let doc: Value = serde_json::from_str(&std::fs::read_to_string(file).unwrap()).unwrap();
        for case in doc["cases"].as_array().into_iter().flatten() {
            let times: Vec<f64> =
                case["expected"]["samples"].as_array().into_iter().flatten().map(|s| s["t"].as_f64().unwrap()).collect();
            let mut out = Vec::new();
            match case["kind"].as_str().or(doc["kind"].as_str()) {
                Some("geodesic") => {
                    let g = Geodesic::new(camera(&case["c0"]), camera(&case["c1"]), PAPER_RHO);
                    out.push(g.distance());
                    times.iter().for_each(|&t| push(&mut out, &g.at(t)));
                }
                Some("catmull_rom") => {
                    let keys: Vec<Camera> = case["keys"].as_array().unwrap().iter().map(camera).collect();
                    let knots: Vec<f64> = case["knots"].as_array().unwrap().iter().map(|k| k.as_f64().unwrap()).collect();
                    let spline = CatmullRom::new(&keys, &knots, PAPER_RHO);
                    times.iter().for_each(|&t| push(&mut out, &spline.at(t)));
                }
                _ => continue,
            }
            result.insert(case["id"].as_str().unwrap().to_string(), json!(out));
        }
    }
    println!("{}", Value::Object(result));
}
