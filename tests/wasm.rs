//! The core compiled to WebAssembly and run in headless Chromium
//! (`wasm-pack test --headless --chrome`): it must give the native numbers.
#![cfg(target_arch = "wasm32")]

mod common;

use common::{json_close, CAPTIF_STATION1, CAPTIF_STATION1_GOLDEN};
use wasm_bindgen::JsValue;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

fn golden() -> serde_json::Value {
    serde_json::from_str(CAPTIF_STATION1_GOLDEN).unwrap()
}

#[wasm_bindgen_test]
fn core_metrics_in_wasm_equal_native_to_1e_12() {
    let report = texroll::analyse_file(CAPTIF_STATION1, &Default::default()).unwrap();
    let actual = serde_json::to_value(&report).unwrap();
    json_close(&actual, &golden(), 1e-12, "").unwrap();
}

#[wasm_bindgen_test]
fn facade_gives_the_same_numbers_to_javascript() {
    let value = texroll::wasm::analyse(CAPTIF_STATION1, JsValue::UNDEFINED).unwrap();
    let actual: serde_json::Value = serde_wasm_bindgen::from_value(value).unwrap();
    json_close(&actual, &golden(), 1e-12, "").unwrap();
}

#[wasm_bindgen_test]
fn facade_reports_errors_as_messages() {
    let err = texroll::wasm::analyse(b"0 1\n1 2\n2 abc\n", JsValue::UNDEFINED).unwrap_err();
    assert_eq!(err.as_string().unwrap(), "line 3: column 2: `abc` is not a number");
    let options = js_sys::JSON::parse(r#"{"texture":{"mpd":{"spike_alpha":-1}}}"#).unwrap();
    let err = texroll::wasm::analyse(CAPTIF_STATION1, options).unwrap_err();
    assert_eq!(
        err.as_string().unwrap(),
        "parameter `spike_alpha` = -1: must lie between 0.5 and 100"
    );
}

#[wasm_bindgen_test]
fn rolling_resistance_in_wasm_equals_native_to_1e_9() {
    let golden: serde_json::Value = serde_json::from_str(common::RANDOM_MACRO_RRC_GOLDEN).unwrap();
    let report = texroll::rolling_resistance(common::RANDOM_MACRO, &Default::default(), &mut |_| true).unwrap();
    json_close(&common::rrc_digest(&report.result), &golden, 1e-9, "").unwrap();
    // And through the JavaScript façade.
    let value = texroll::wasm::rrc(common::RANDOM_MACRO, JsValue::UNDEFINED, JsValue::UNDEFINED).unwrap();
    let js: serde_json::Value = serde_wasm_bindgen::from_value(value).unwrap();
    json_close(
        &js["result"]["rrc_texture"],
        &golden["rrc_texture"],
        1e-9,
        "rrc_texture",
    )
    .unwrap();
}

#[wasm_bindgen_test]
fn the_lossy_tread_and_the_modal_belt_damping_in_wasm_equal_native_to_1e_9() {
    // Issue 11's two loss laws, through the request as the page sends it.
    let golden: serde_json::Value = serde_json::from_str(common::RANDOM_MACRO_LOSSY_RRC_GOLDEN).unwrap();
    let request = serde_wasm_bindgen::to_value(&common::lossy_request()).unwrap();
    let value = texroll::wasm::rrc(common::RANDOM_MACRO, request, JsValue::UNDEFINED).unwrap();
    let js: serde_json::Value = serde_wasm_bindgen::from_value(value).unwrap();
    for key in [
        "rrc_texture",
        "belt_damping_w",
        "tread_damping_w",
        "tread_smooth_road_w",
    ] {
        let got = if key == "rrc_texture" {
            &js["result"][key]
        } else {
            &js["result"]["energy"][key]
        };
        json_close(got, &golden[key], 1e-9, key).unwrap();
    }
}

#[wasm_bindgen_test]
fn an_area_scan_of_one_line_repeated_is_the_2d_golden_in_wasm() {
    // The generated macrotexture as a point list of 45 copies 5 mm apart:
    // the 3D run on it is the 2D run (tests/surface.rs natively).
    let p = texroll::profile::read_profile(common::RANDOM_MACRO, &Default::default()).unwrap();
    let mut text = String::from("x (m),y (m),z (m)\n");
    for iy in 0..45 {
        for (i, z) in p.heights_m.iter().enumerate() {
            text += &format!("{:e},{:e},{:e}\n", i as f64 * p.spacing_m, iy as f64 * 5e-3, z);
        }
    }
    assert!(texroll::wasm::is_area_scan(text.as_bytes()));
    let value = texroll::wasm::rrc(text.as_bytes(), JsValue::UNDEFINED, JsValue::UNDEFINED).unwrap();
    let js: serde_json::Value = serde_wasm_bindgen::from_value(value).unwrap();
    let golden: serde_json::Value = serde_json::from_str(common::RANDOM_MACRO_RRC_GOLDEN).unwrap();
    json_close(
        &js["result"]["rrc_texture"],
        &golden["rrc_texture"],
        1e-9,
        "rrc_texture",
    )
    .unwrap();
    assert_eq!(js["wheel_path"]["columns"].as_array().unwrap().len(), 8);
}
