//! The core's keyframe validation against the table both sides share
//! (`tests/validation-cases.json`; web/headless/model/validationRules.test.ts reads the
//! same file for parseDocument and the facade).

use optflowcam_core::input::{parse_keys, KEY_STRIDE};
use serde_json::Value;

const DEG: f64 = std::f64::consts::PI / 180.0;

fn vec3(v: &Value) -> [f64; 3] {
    [0, 1, 2].map(|i| v[i].as_f64().expect("a number"))
}

/// The flat record packKeys (web/headless/core/index.ts) makes of a document keyframe.
fn record(key: &Value) -> [f64; KEY_STRIDE] {
    let (eye, poi, up) = (vec3(&key["eye"]), vec3(&key["poi"]), vec3(&key["up"]));
    let fov = key["fov"].as_f64().expect("fov");
    let t = key["time"].as_f64().expect("time");
    [t, poi[0], poi[1], poi[2], eye[0] - poi[0], eye[1] - poi[1], eye[2] - poi[2], up[0], up[1], up[2], fov * DEG]
}

#[test]
fn the_shared_validation_table() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/validation-cases.json");
    let table: Value = serde_json::from_str(&std::fs::read_to_string(path).expect("the table")).expect("JSON");
    let base = &table["base"];
    let cases = table["cases"].as_array().expect("cases");
    assert!(cases.len() > 20);
    for case in cases {
        let name = case["name"].as_str().expect("name");
        let valid = case["valid"].as_bool().expect("valid");
        let flat: Vec<f64> = if let Some(count) = case["count"].as_u64() {
            (0..count)
                .flat_map(|i| {
                    let mut key = base.clone();
                    key["time"] = Value::from(i as f64);
                    record(&key)
                })
                .collect()
        } else {
            let mut key = base.clone();
            for (field, value) in case["key"].as_object().expect("key overrides") {
                key[field] = value.clone();
            }
            let mut first = base.clone();
            first["time"] = Value::from(0.0);
            [record(&first), record(&key)].concat()
        };
        let result = parse_keys(&flat, 2);
        match (valid, &result) {
            (true, Ok(_)) => {}
            (true, Err(e)) => panic!("{name}: refused by the core: {e}"),
            (false, Ok(_)) => panic!("{name}: accepted by the core"),
            (false, Err(e)) => {
                let field = case["field"].as_str().expect("field");
                if field == "keyframes" {
                    assert!(e.keys().is_empty() && e.to_string().contains("too many keyframes"), "{name}: {e}");
                } else {
                    assert_eq!(e.keys(), &[1], "{name}: {e}");
                    let word = match field {
                        "poi" => "POI",
                        "eyeOffset" if e.to_string().contains("coordinate") => "the eye",
                        "eyeOffset" => "POI is at the eye",
                        "up" if e.to_string().contains("coordinate") => "up",
                        "up" => "up vector",
                        "fov" => "FOV",
                        "time" => "time",
                        other => panic!("{name}: unknown field {other}"),
                    };
                    assert!(e.to_string().contains(word), "{name}: {e} (expected a message about {field})");
                }
            }
        }
    }
}
