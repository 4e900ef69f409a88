//! Checking the reference vectors (`tests/vectors/README.md`) at the **strict**
//! tier. Shared by the `vectors` target (which prints and exits) and its
//! negative test (`vectors_malformed`), so both run the same code.
//!
//! Everything the schema defines is required and compared: a case that lacks
//! samples, a field (`eye`, `distance`, `xi_abs`, `f`, …) or a file without
//! `cases` fails, it is never skipped. Every spline case runs twice: through
//! the paper-camera API (`CatmullRom` on `(m, s, R)`) and through the keyframe
//! path the editor uses (each camera as a keyframe — POI `m`, eye offset
//! `−f·s·a`, up `u`, vertical FOV from `f` at [`KEY_ASPECT`] — through input
//! validation and `CameraPath`), and counts twice.

use glam::{DMat3, DQuat, DVec3};
use optflowcam_core::input::{parse_keys, KEY_STRIDE};
use optflowcam_core::{
    distance, find_gaps, focal_from_vfov, parametrized_knots, Camera, CameraPath, CatmullRom, Gap, Geodesic, Method,
    PAPER_RHO, SAMPLE_STRIDE,
};
use serde_json::Value;
use std::path::Path;

/// Output aspect of the keyframe path (any fixed value; `f` carries the lens).
pub const KEY_ASPECT: f64 = 1.5;
/// Discontinuity times agree to this fraction of the knot span.
const GAP_TIME_REL: f64 = 1e-9;
/// Jump sizes are measured 1e-9 of a segment either side of the gap: this relative agreement.
const GAP_JUMP_REL: f64 = 1e-6;
/// Failure lines printed per case.
const LINES_PER_CASE: usize = 5;

/// The outcome of a run over a directory.
#[derive(Debug, Default)]
pub struct Outcome {
    pub passed: usize,
    pub failed: usize,
    /// One line per failure, `FAIL file:case[path]: what`.
    pub lines: Vec<String>,
}

impl Outcome {
    /// The summary line, `vectors: N passed, M failed`.
    #[must_use]
    pub fn summary(&self) -> String {
        format!("vectors: {} passed, {} failed", self.passed, self.failed)
    }

    /// The process exit code: 0 only when something passed and nothing failed.
    #[must_use]
    pub fn exit_code(&self) -> i32 {
        i32::from(self.failed > 0 || self.passed == 0)
    }

    fn record(&mut self, at: &str, errors: Vec<String>) {
        if errors.is_empty() {
            self.passed += 1;
            return;
        }
        self.failed += 1;
        self.lines.extend(errors.iter().take(LINES_PER_CASE).map(|e| format!("FAIL {at}: {e}")));
        if errors.len() > LINES_PER_CASE {
            self.lines.push(format!("FAIL {at}: … and {} more", errors.len() - LINES_PER_CASE));
        }
    }
}

/// Checks every `*.json` in `dir`.
#[must_use]
pub fn run(dir: &Path) -> Outcome {
    let mut outcome = Outcome::default();
    let mut files: Vec<_> = match std::fs::read_dir(dir) {
        Ok(entries) => entries.filter_map(|e| e.ok().map(|e| e.path())).filter(|p| p.extension().is_some_and(|x| x == "json")).collect(),
        Err(e) => {
            outcome.record(&dir.display().to_string(), vec![format!("cannot read the vectors directory: {e}")]);
            return outcome;
        }
    };
    files.sort();
    if files.is_empty() {
        outcome.record(&dir.display().to_string(), vec!["no *.json vector file".into()]);
    }
    for file in &files {
        let name = file.file_name().map_or_else(String::new, |n| n.to_string_lossy().into_owned());
        let doc = match std::fs::read_to_string(file).map_err(|e| e.to_string()).and_then(|t| serde_json::from_str::<Value>(&t).map_err(|e| e.to_string())) {
            Ok(doc) => doc,
            Err(e) => {
                outcome.record(&name, vec![format!("unreadable: {e}")]);
                continue;
            }
        };
        let Some(cases) = doc.get("cases").and_then(Value::as_array).filter(|c| !c.is_empty()) else {
            outcome.record(&name, vec!["no `cases` array (or it is empty)".into()]);
            continue;
        };
        for (i, case) in cases.iter().enumerate() {
            let id = case.get("id").and_then(Value::as_str).map_or_else(|| format!("#{i}"), str::to_owned);
            let kind = case.get("kind").or_else(|| doc.get("kind")).and_then(Value::as_str).unwrap_or("");
            let at = format!("{name}:{id}");
            match kind {
                "geodesic" => outcome.record(&at, errors_of(check_geodesic(case))),
                "catmull_rom" => {
                    outcome.record(&format!("{at}[cameras]"), errors_of(check_spline(case, Route::Cameras)));
                    outcome.record(&format!("{at}[keyframes]"), errors_of(check_spline(case, Route::Keyframes)));
                }
                other => outcome.record(&at, vec![format!("unknown case kind {other:?} (expected geodesic or catmull_rom)")]),
            }
        }
    }
    outcome
}

/// A check's errors: the unreadable-field error alone, or the comparison errors.
fn errors_of(result: Result<Vec<String>, String>) -> Vec<String> {
    result.unwrap_or_else(|missing| vec![missing])
}

/// How a spline case is evaluated.
#[derive(Clone, Copy, PartialEq)]
enum Route {
    /// `CatmullRom` on the paper cameras.
    Cameras,
    /// The editor's keyframes through `parse_keys` and `CameraPath`.
    Keyframes,
}

// ---- reading fields: a missing or malformed field is an error naming it ----

fn field<'a>(v: &'a Value, path: &str, key: &str) -> Result<&'a Value, String> {
    v.get(key).ok_or_else(|| format!("missing field `{path}.{key}`"))
}

fn num(v: &Value, path: &str, key: &str) -> Result<f64, String> {
    field(v, path, key)?.as_f64().ok_or_else(|| format!("`{path}.{key}` is not a number"))
}

/// A number, or `None` where the schema allows `null` (the key must be there).
fn num_or_null(v: &Value, path: &str, key: &str) -> Result<Option<f64>, String> {
    let x = field(v, path, key)?;
    if x.is_null() {
        return Ok(None);
    }
    x.as_f64().map(Some).ok_or_else(|| format!("`{path}.{key}` is neither a number nor null"))
}

fn array<'a>(v: &'a Value, path: &str, key: &str) -> Result<&'a Vec<Value>, String> {
    field(v, path, key)?.as_array().ok_or_else(|| format!("`{path}.{key}` is not an array"))
}

fn vec3_of(v: &Value, path: &str) -> Result<DVec3, String> {
    let a = v.as_array().filter(|a| a.len() == 3).ok_or_else(|| format!("`{path}` is not 3 numbers"))?;
    let c = |i: usize| a[i].as_f64().ok_or_else(|| format!("`{path}[{i}]` is not a number"));
    Ok(DVec3::new(c(0)?, c(1)?, c(2)?))
}

fn vec3(v: &Value, path: &str, key: &str) -> Result<DVec3, String> {
    vec3_of(field(v, path, key)?, &format!("{path}.{key}"))
}

/// `R` is stored row-major: `R[i][j]` is row i, column j.
fn mat3(v: &Value, path: &str, key: &str) -> Result<DMat3, String> {
    let rows = array(v, path, key)?;
    if rows.len() != 3 {
        return Err(format!("`{path}.{key}` is not 3 rows"));
    }
    let r: Vec<DVec3> = rows.iter().enumerate().map(|(i, row)| vec3_of(row, &format!("{path}.{key}[{i}]"))).collect::<Result<_, _>>()?;
    Ok(DMat3::from_cols(DVec3::new(r[0].x, r[1].x, r[2].x), DVec3::new(r[0].y, r[1].y, r[2].y), DVec3::new(r[0].z, r[1].z, r[2].z)))
}

fn camera(v: &Value, path: &str) -> Result<Camera, String> {
    Ok(Camera::from_msr(vec3(v, path, "m")?, num(v, path, "s")?, mat3(v, path, "R")?))
}

// ---- tolerances ----

struct Tol {
    s_rel: f64,
    pos_rel: f64,
    r_abs: f64,
    dist_rel: f64,
    dist_abs: f64,
}

/// The case's strict tier; the README's defaults where a case gives none.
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

fn check_scalar(what: &str, got: f64, exp: f64, tol: &Tol) -> Option<String> {
    ((got - exp).abs() > tol.dist_rel * exp.abs() + tol.dist_abs).then(|| format!("{what}: expected {exp:e}, got {got:e}"))
}

/// Compares one sample (`t`, `m`, `s`, `R`, `eye` all required); `f` turns `s` into the eye.
fn check_sample(got: &Camera, f: f64, exp: &Value, path: &str, p_inputs: f64, tol: &Tol) -> Result<Option<String>, String> {
    let (m_exp, s_exp, r_exp, eye_exp) = (vec3(exp, path, "m")?, num(exp, path, "s")?, mat3(exp, path, "R")?, vec3(exp, path, "eye")?);
    let p = p_inputs.max(m_exp.length()).max(eye_exp.length()).max(s_exp);
    let ds = (got.s - s_exp).abs();
    if !(ds <= tol.s_rel * s_exp) {
        return Ok(Some(format!("s: expected {s_exp:e}, got {:e} (|Δ| {ds:.2e})", got.s)));
    }
    let dm = (got.m - m_exp).length();
    if !(dm <= tol.pos_rel * p) {
        return Ok(Some(format!("m: expected {m_exp:?}, got {:?} (|Δ|/P {:.2e})", got.m, dm / p)));
    }
    let de = (got.eye(f) - eye_exp).length();
    if !(de <= tol.pos_rel * p) {
        return Ok(Some(format!("eye: expected {eye_exp:?}, got {:?} (|Δ|/P {:.2e})", got.eye(f), de / p)));
    }
    let dr = (got.rotation() - r_exp).to_cols_array().iter().fold(0.0_f64, |a, v| a.max(v.abs()));
    if !(dr <= tol.r_abs) {
        return Ok(Some(format!("R: max |ΔR_ij| {dr:.2e}")));
    }
    Ok(None)
}

/// The samples list: required and non-empty.
fn samples<'a>(expected: &'a Value, path: &str) -> Result<&'a Vec<Value>, String> {
    Some(array(expected, path, "samples")?).filter(|s| !s.is_empty()).ok_or_else(|| format!("`{path}.samples` is empty"))
}

// ---- geodesic cases ----

fn check_geodesic(case: &Value) -> Result<Vec<String>, String> {
    let tol = tol(case);
    let f = num(case, "case", "f")?;
    let (c0, c1) = (camera(field(case, "case", "c0")?, "c0")?, camera(field(case, "case", "c1")?, "c1")?);
    let exp = field(case, "case", "expected")?;
    let p_inputs = c0.m.length().max(c1.m.length());
    let g = Geodesic::new(c0, c1, PAPER_RHO);
    let mut errors = Vec::new();
    errors.extend(check_scalar("distance", g.distance(), num(exp, "expected", "distance")?, &tol));
    let xi = num(exp, "expected", "xi_abs")?;
    let angle = g.rotation().angle();
    if !((angle - xi).abs() <= tol.r_abs) {
        errors.push(format!("xi_abs: expected {xi}, got {angle}"));
    }
    // The axis (null when ξ = 0), up to the sign that goes with ξ (two geodesics at exactly π).
    let axis = field(exp, "expected", "axis")?;
    if axis.is_null() {
        if angle > tol.r_abs {
            errors.push(format!("axis: expected none (ξ = 0), got ξ = {angle}"));
        }
    } else {
        let want = vec3_of(axis, "expected.axis")?;
        let got = g.rotation().axis().unwrap_or(DVec3::ZERO);
        // k is found from sin(ξ/2)·k, so its error grows like 1/ξ.
        let axis_tol = tol.r_abs / xi.max(tol.r_abs);
        let near_pi = std::f64::consts::PI - xi <= tol.r_abs;
        if !((got - want).length() <= axis_tol || (near_pi && (got + want).length() <= axis_tol)) {
            errors.push(format!("axis: expected {want:?}, got {got:?}"));
        }
    }
    let (d, got_d) = (num(exp, "expected", "d")?, (c1.m - c0.m).length());
    if !((got_d - d).abs() <= tol.pos_rel * p_inputs.max(d)) {
        errors.push(format!("d: expected {d:e}, got {got_d:e}"));
    }
    errors.extend(check_scalar("dr", g.dr(), num(exp, "expected", "dr")?, &tol));
    let pan = [("b0", 0), ("b1", 1), ("r0", 0), ("r1", 1)]
        .into_iter()
        .map(|(k, i)| num_or_null(exp, "expected", k).map(|v| (k, i, v)))
        .collect::<Result<Vec<_>, _>>()?;
    match g.zoom_pan_parameters() {
        Some(params) => {
            for (k, i, want) in pan {
                let Some(want) = want else {
                    errors.push(format!("{k}: null in the vector, but d = {:e} > 0", params.d));
                    continue;
                };
                let got = if k.starts_with('b') { params.b[i] } else { params.r[i] };
                errors.extend(check_scalar(k, got, want, &tol));
            }
        }
        None => {
            for (k, _, want) in pan {
                if let Some(want) = want {
                    errors.push(format!("{k}: expected {want:e}, but d = 0 here"));
                }
            }
        }
    }
    for (i, sample) in samples(exp, "expected")?.iter().enumerate() {
        let path = format!("expected.samples[{i}]");
        let t = num(sample, &path, "t")?;
        if let Some(e) = check_sample(&g.at(t), f, sample, &path, p_inputs, &tol)? {
            errors.push(format!("t={t}: {e}"));
        }
    }
    Ok(errors)
}

// ---- spline cases ----

/// The camera of one output sample (stride 13): m, s, and R from the three.js quaternion.
fn camera_of_sample(s: &[f64]) -> Camera {
    // three.js quaternion = q_R · (half turn about local Y), so q_R = q_three · (0, −1, 0, 0).
    let q = DQuat::from_xyzw(s[7], s[8], s[9], s[10]) * DQuat::from_xyzw(0.0, -1.0, 0.0, 0.0);
    Camera { m: DVec3::new(s[4], s[5], s[6]), s: s[11], q }
}

/// The vertical FOV for which `f` holds at [`KEY_ASPECT`]: `f = 1/(2·aspect·tan(vfov/2))`.
fn vfov_of(f: f64) -> f64 {
    2.0 * (1.0 / (2.0 * KEY_ASPECT * f)).atan()
}

fn check_spline(case: &Value, route: Route) -> Result<Vec<String>, String> {
    let tol = tol(case);
    let f = num(case, "case", "f")?;
    let keys: Vec<Camera> =
        array(case, "case", "keys")?.iter().enumerate().map(|(i, k)| camera(k, &format!("keys[{i}]"))).collect::<Result<_, _>>()?;
    let expected_knots: Vec<f64> =
        array(case, "case", "knots")?.iter().map(|k| k.as_f64().ok_or("`knots` holds a non-number")).collect::<Result<_, _>>()?;
    if keys.len() < 2 || expected_knots.len() != keys.len() {
        return Err(format!("{} keys and {} knots (need ≥ 2, one knot per key)", keys.len(), expected_knots.len()));
    }
    let exp = field(case, "case", "expected")?;
    let span = expected_knots[expected_knots.len() - 1] - expected_knots[0];
    let p_inputs = keys.iter().fold(0.0_f64, |a, c| a.max(c.m.length()));
    let mut errors = Vec::new();

    // The keyframe route: cameras as the document stores them, validated as the editor's are.
    let vfov = vfov_of(f);
    let flat: Vec<f64> = keys
        .iter()
        .zip(&expected_knots)
        .flat_map(|(c, &t)| {
            let (m, o, u) = (c.m, c.eye_offset(f), c.up());
            [t, m.x, m.y, m.z, o.x, o.y, o.z, u.x, u.y, u.z, vfov]
        })
        .collect();
    debug_assert_eq!(flat.len(), keys.len() * KEY_STRIDE);
    let user = parse_keys(&flat, 2).map_err(|e| format!("keyframes refused: {e}"))?;
    let keyframe_path = CameraPath::new(&user, Method::OptFlowCam, PAPER_RHO, KEY_ASPECT);
    let route_keys = match route {
        Route::Cameras => keys.clone(),
        Route::Keyframes => keyframe_path.key_cameras().to_vec(),
    };

    // Knots: the stored ones, or the parametrization recomputed (Redistribute times in the editor).
    let knots = match field(case, "case", "parametrization")? {
        Value::Null => expected_knots.clone(),
        p => {
            let (alpha, first, last) = (num(p, "parametrization", "alpha")?, num(p, "parametrization", "first")?, num(p, "parametrization", "last")?);
            match parametrized_knots(&route_keys, alpha, first, last, PAPER_RHO) {
                Ok(k) => {
                    for (i, (a, b)) in k.iter().zip(&expected_knots).enumerate() {
                        if !((a - b).abs() <= 1e-12 * span) {
                            errors.push(format!("knot {i}: expected {b}, got {a}"));
                        }
                    }
                    k
                }
                Err(e) => return Ok(vec![format!("knots: {e}")]),
            }
        }
    };
    let key_distances = array(exp, "expected", "key_distances")?;
    if key_distances.len() + 1 != keys.len() {
        return Err(format!("`expected.key_distances` has {} entries for {} keys", key_distances.len(), keys.len()));
    }
    for (i, d) in key_distances.iter().enumerate() {
        let want = d.as_f64().ok_or_else(|| format!("`expected.key_distances[{i}]` is not a number"))?;
        errors.extend(check_scalar(&format!("key_distances[{i}]"), distance(&route_keys[i], &route_keys[i + 1], PAPER_RHO), want, &tol));
    }

    let sensitive: Vec<u64> = match exp.get("sensitive_samples") {
        None | Some(Value::Null) => Vec::new(),
        Some(v) => v.as_array().ok_or("`expected.sensitive_samples` is not an array")?.iter().map(|i| i.as_u64().ok_or("`expected.sensitive_samples` holds a non-index")).collect::<Result<_, _>>()?,
    };
    let expected_samples = samples(exp, "expected")?;
    let times: Vec<f64> = expected_samples.iter().enumerate().map(|(i, s)| num(s, &format!("expected.samples[{i}]"), "t")).collect::<Result<_, _>>()?;
    let spline;
    let got: Vec<Camera> = match route {
        Route::Cameras => {
            spline = CatmullRom::new(&keys, &knots, PAPER_RHO);
            times.iter().map(|&t| spline.at(t)).collect()
        }
        Route::Keyframes => {
            let timed: Vec<_> = user.iter().zip(&knots).map(|(k, &time)| optflowcam_core::UserKey { time, ..*k }).collect();
            let path = CameraPath::new(&timed, Method::OptFlowCam, PAPER_RHO, KEY_ASPECT);
            let mut out = Vec::new();
            if let Err(e) = path.sample_into(&times, &mut out) {
                return Ok(vec![format!("sampling the keyframes: {e}")]);
            }
            spline = path.spline().cloned().ok_or("no spline for OptFlowCam")?;
            out.chunks_exact(SAMPLE_STRIDE).map(camera_of_sample).collect()
        }
    };
    // The eye of the keyframe route comes from f at the aspect (a rounding away from f).
    let f_route = if route == Route::Keyframes { focal_from_vfov(vfov, KEY_ASPECT) } else { f };
    for (i, (sample, c)) in expected_samples.iter().zip(&got).enumerate() {
        if sensitive.contains(&(i as u64)) {
            continue;
        }
        if let Some(e) = check_sample(c, f_route, sample, &format!("expected.samples[{i}]"), p_inputs, &tol)? {
            errors.push(format!("sample {i} (t={}): {e}", times[i]));
        }
    }
    errors.extend(check_discontinuities(exp, &spline, f_route, span)?);
    errors.extend(check_jumps(exp, &got, f_route)?);
    Ok(errors)
}

/// `expected.discontinuities` (required, possibly empty): each time found, no
/// other, and each jump's size.
fn check_discontinuities(exp: &Value, spline: &CatmullRom, f: f64, span: f64) -> Result<Vec<String>, String> {
    let disc = array(exp, "expected", "discontinuities")?;
    let found: Vec<Gap> = match find_gaps(spline) {
        Ok(found) => found,
        Err(e) => return Ok(vec![format!("gap search: {e}")]),
    };
    let mut errors = Vec::new();
    let time_tol = GAP_TIME_REL * span;
    let mut matched = vec![false; found.len()];
    for (i, d) in disc.iter().enumerate() {
        let path = format!("expected.discontinuities[{i}]");
        let (t, eye_jump, rot_jump) = (num(d, &path, "time")?, num(d, &path, "eye_jump")?, num(d, &path, "rotation_jump_deg")?);
        let Some(j) = found.iter().position(|g| (g.time - t).abs() <= time_tol) else {
            errors.push(format!("discontinuity at t={t} not found (found {:?})", found.iter().map(|g| g.time).collect::<Vec<_>>()));
            continue;
        };
        matched[j] = true;
        let g = &found[j];
        let got_eye = (g.before.eye(f) - g.after.eye(f)).length();
        if !((got_eye - eye_jump).abs() <= GAP_JUMP_REL * eye_jump.max(g.before.s)) {
            errors.push(format!("discontinuity at t={t}: eye jump expected {eye_jump:e}, got {got_eye:e}"));
        }
        let got_rot = g.rotation_jump().to_degrees();
        if !((got_rot - rot_jump).abs() <= GAP_JUMP_REL * rot_jump.max(1.0)) {
            errors.push(format!("discontinuity at t={t}: rotation jump expected {rot_jump}°, got {got_rot}°"));
        }
    }
    for (g, _) in found.iter().zip(&matched).filter(|(_, &m)| !m) {
        errors.push(format!("spurious discontinuity reported at t={}", g.time));
    }
    Ok(errors)
}

/// `expected.jumps` (optional): the sample steps whose eye step is more than 4×
/// both neighbouring steps, as step indices `k` (samples `k`, `k + 1`) or pairs `[k, k + 1]`.
fn check_jumps(exp: &Value, got: &[Camera], f: f64) -> Result<Vec<String>, String> {
    let Some(listed) = exp.get("jumps").filter(|j| !j.is_null()) else { return Ok(Vec::new()) };
    let listed = listed.as_array().ok_or("`expected.jumps` is not an array")?;
    let want: Vec<u64> = listed
        .iter()
        .map(|j| j.as_u64().or_else(|| j.as_array().and_then(|p| p.first()).and_then(Value::as_u64)))
        .collect::<Option<_>>()
        .ok_or("`expected.jumps` holds an entry that is neither a step index nor a pair of sample indices")?;
    let steps: Vec<f64> = got.windows(2).map(|w| (w[1].eye(f) - w[0].eye(f)).length()).collect();
    let ours: Vec<u64> = (1..steps.len().saturating_sub(1))
        .filter(|&k| steps[k] > 4.0 * steps[k - 1] && steps[k] > 4.0 * steps[k + 1])
        .map(|k| k as u64)
        .collect();
    Ok(if ours == want { Vec::new() } else { vec![format!("jumps: expected steps {want:?}, got {ours:?}")] })
}
