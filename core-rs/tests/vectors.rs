//! Reference vectors: every `*.json` in `$OPTFLOWCAM_VECTORS` (default: the copy
//! of the public set in `tests/vectors/`), checked at the **strict** tier of
//! the vectors README. Prints one line per failing check, then `N passed, N failed`.
//!
//! Run: `cargo test -p optflowcam-core --test vectors`.

use glam::{DMat3, DVec3};
use optflowcam_core::{distance, find_gaps, parametrized_knots, Camera, CatmullRom, Geodesic, PAPER_RHO};
use serde_json::Value;
use std::path::PathBuf;

struct Tol {
    s_rel: f64,
    pos_rel: f64,
    r_abs: f64,
    dist_rel: f64,
    dist_abs: f64,
}

fn tol(case: &Value) -> Tol {
    let t = &case["tolerance"]["strict"];
    let get = |k: &str, default: f64| t[k].as_f64().unwrap_or(default);
    Tol {
        s_rel: get("s_rel", 1e-9),
        pos_rel: get("pos_rel", 1e-10),
        r_abs: get("R_abs", 1e-9),
        dist_rel: get("dist_rel", 1e-9),
        dist_abs: get("dist_abs", 1e-15),
    }
}

fn vec3(v: &Value) -> DVec3 {
    DVec3::new(v[0].as_f64().unwrap(), v[1].as_f64().unwrap(), v[2].as_f64().unwrap())
}

/// `R` is stored row-major: `R[i][j]` is row i, column j.
fn mat3(v: &Value) -> DMat3 {
    let e = |i: usize, j: usize| v[i][j].as_f64().unwrap();
    DMat3::from_cols(
        DVec3::new(e(0, 0), e(1, 0), e(2, 0)),
        DVec3::new(e(0, 1), e(1, 1), e(2, 1)),
        DVec3::new(e(0, 2), e(1, 2), e(2, 2)),
    )
}

fn camera(v: &Value) -> Camera {
    Camera::from_msr(vec3(&v["m"]), v["s"].as_f64().unwrap(), mat3(&v["R"]))
}

/// Compares one sample; returns a description of the first mismatch.
fn check_sample(got: &Camera, exp: &Value, f: f64, p_inputs: f64, tol: &Tol) -> Result<(), String> {
    let (m_exp, s_exp, r_exp) = (vec3(&exp["m"]), exp["s"].as_f64().unwrap(), mat3(&exp["R"]));
    let eye_exp = exp.get("eye").filter(|e| !e.is_null()).map(vec3);
    let p = p_inputs.max(m_exp.length()).max(eye_exp.map_or(0.0, |e| e.length())).max(s_exp);
    let ds = (got.s - s_exp).abs();
    if ds > tol.s_rel * s_exp {
        return Err(format!("s: expected {s_exp:e}, got {:e} (|Δ| {ds:.2e})", got.s));
    }
    let dm = (got.m - m_exp).length();
    if dm > tol.pos_rel * p {
        return Err(format!("m: expected {m_exp:?}, got {:?} (|Δ|/P {:.2e})", got.m, dm / p));
    }
    if let Some(eye_exp) = eye_exp {
        let de = (got.eye(f) - eye_exp).length();
        if de > tol.pos_rel * p {
            return Err(format!("eye: expected {eye_exp:?}, got {:?} (|Δ|/P {:.2e})", got.eye(f), de / p));
        }
    }
    let dr = (got.rotation() - r_exp).to_cols_array().iter().fold(0.0_f64, |a, v| a.max(v.abs()));
    if dr > tol.r_abs {
        return Err(format!("R: max |ΔR_ij| {dr:.2e}"));
    }
    Ok(())
}

fn check_distance(what: &str, got: f64, exp: f64, tol: &Tol) -> Result<(), String> {
    if (got - exp).abs() > tol.dist_rel * exp + tol.dist_abs {
        return Err(format!("{what}: expected {exp:e}, got {got:e}"));
    }
    Ok(())
}

fn check_geodesic(case: &Value) -> Vec<String> {
    let tol = tol(case);
    let f = case["f"].as_f64().unwrap_or(1.0);
    let (c0, c1) = (camera(&case["c0"]), camera(&case["c1"]));
    let p_inputs = c0.m.length().max(c1.m.length());
    let g = Geodesic::new(c0, c1, PAPER_RHO);
    let exp = &case["expected"];
    let mut errors = Vec::new();
    if let Some(d) = exp["distance"].as_f64() {
        errors.extend(check_distance("distance", g.distance(), d, &tol).err());
    }
    if let Some(xi) = exp["xi_abs"].as_f64() {
        if (g.rotation().angle() - xi).abs() > tol.r_abs {
            errors.push(format!("xi_abs: expected {xi}, got {}", g.rotation().angle()));
        }
    }
    for sample in exp["samples"].as_array().into_iter().flatten() {
        let t = sample["t"].as_f64().unwrap();
        if let Err(e) = check_sample(&g.at(t), sample, f, p_inputs, &tol) {
            errors.push(format!("t={t}: {e}"));
        }
    }
    errors
}

fn check_spline(case: &Value) -> Vec<String> {
    let tol = tol(case);
    let f = case["f"].as_f64().unwrap_or(1.0);
    let keys: Vec<Camera> = case["keys"].as_array().unwrap().iter().map(camera).collect();
    let expected_knots: Vec<f64> = case["knots"].as_array().unwrap().iter().map(|k| k.as_f64().unwrap()).collect();
    let span = expected_knots[expected_knots.len() - 1] - expected_knots[0];
    let p_inputs = keys.iter().fold(0.0_f64, |a, c| a.max(c.m.length()));
    let exp = &case["expected"];
    let mut errors = Vec::new();

    let knots = match case["parametrization"].as_object() {
        Some(p) => {
            let (alpha, first, last) =
                (p["alpha"].as_f64().unwrap(), p["first"].as_f64().unwrap(), p["last"].as_f64().unwrap());
            match parametrized_knots(&keys, alpha, first, last, PAPER_RHO) {
                Ok(k) => {
                    for (i, (a, b)) in k.iter().zip(&expected_knots).enumerate() {
                        if (a - b).abs() > 1e-12 * span {
                            errors.push(format!("knot {i}: expected {b}, got {a}"));
                        }
                    }
                    k
                }
                Err(e) => return vec![format!("knots: {e}")],
            }
        }
        None => expected_knots.clone(),
    };
    for (i, d) in exp["key_distances"].as_array().into_iter().flatten().enumerate() {
        let got = distance(&keys[i], &keys[i + 1], PAPER_RHO);
        errors.extend(check_distance(&format!("key_distances[{i}]"), got, d.as_f64().unwrap(), &tol).err());
    }

    let spline = CatmullRom::new(&keys, &knots, PAPER_RHO);
    let sensitive: Vec<u64> = exp["sensitive_samples"].as_array().into_iter().flatten().filter_map(Value::as_u64).collect();
    for (i, sample) in exp["samples"].as_array().into_iter().flatten().enumerate() {
        if sensitive.contains(&(i as u64)) {
            continue;
        }
        let t = sample["t"].as_f64().unwrap();
        if let Err(e) = check_sample(&spline.at(t), sample, f, p_inputs, &tol) {
            errors.push(format!("sample {i} (t={t}): {e}"));
        }
    }

    if let Some(disc) = exp["discontinuities"].as_array() {
        let found = match find_gaps(&spline) {
            Ok(found) => found,
            Err(e) => return vec![format!("gap search: {e}")],
        };
        let times: Vec<f64> = found.iter().map(|g| g.time).collect();
        let time_tol = 1e-9 * span;
        for d in disc {
            let t = d["time"].as_f64().unwrap();
            if !times.iter().any(|g| (g - t).abs() <= time_tol) {
                errors.push(format!("discontinuity at t={t} not found (found {times:?})"));
            }
        }
        for g in &times {
            if !disc.iter().any(|d| (d["time"].as_f64().unwrap() - g).abs() <= time_tol) {
                errors.push(format!("spurious discontinuity reported at t={g}"));
            }
        }
    }
    errors
}

fn main() {
    let dir = std::env::var_os("OPTFLOWCAM_VECTORS")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/vectors"));
    let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("cannot read vectors directory {}: {e}", dir.display()))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .collect();
    files.sort();
    let (mut passed, mut failed) = (0, 0);
    for file in &files {
        let text = std::fs::read_to_string(file).unwrap();
        let doc: Value = serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
        let file_kind = doc["kind"].as_str().unwrap_or("");
        for case in doc["cases"].as_array().into_iter().flatten() {
            let kind = case["kind"].as_str().unwrap_or(file_kind);
            let errors = match kind {
                "geodesic" => check_geodesic(case),
                "catmull_rom" => check_spline(case),
                other => vec![format!("unknown case kind {other:?}")],
            };
            let id = case["id"].as_str().unwrap_or("?");
            if errors.is_empty() {
                passed += 1;
            } else {
                failed += 1;
                for e in errors.iter().take(5) {
                    println!("FAIL {}:{id}: {e}", file.file_name().unwrap().to_string_lossy());
                }
                if errors.len() > 5 {
                    println!("FAIL {}:{id}: … and {} more", file.file_name().unwrap().to_string_lossy(), errors.len() - 5);
                }
            }
        }
    }
    println!("vectors: {passed} passed, {failed} failed");
    if passed + failed == 0 {
        println!("no vector case found in {}", dir.display());
        std::process::exit(1);
    }
    if failed > 0 {
        std::process::exit(1);
    }
}
