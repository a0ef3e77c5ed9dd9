//! The wasm-bindgen façade: JSON-shaped values in, JSON-shaped values out,
//! errors as plain messages. No computation lives here; every function is a
//! translation of one core call.

use serde::Serialize;
use wasm_bindgen::prelude::*;

use crate::report::AnalysisRequest;

#[wasm_bindgen(start)]
pub fn start() {
    console_error_panic_hook::set_once();
}

fn to_js<T: Serialize>(value: &T) -> Result<JsValue, JsValue> {
    value
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| JsValue::from_str(&format!("internal error: {e}")))
}

fn request_from(options: JsValue) -> Result<AnalysisRequest, JsValue> {
    if options.is_undefined() || options.is_null() {
        return Ok(AnalysisRequest::default());
    }
    serde_wasm_bindgen::from_value(options).map_err(|e| JsValue::from_str(&format!("options: {e}")))
}

/// Texture metrics of the bytes of a profile file (`texroll metrics`).
#[wasm_bindgen]
pub fn analyse(bytes: &[u8], options: JsValue) -> Result<JsValue, JsValue> {
    let request = request_from(options)?;
    let report = crate::analyse_file(bytes, &request).map_err(|e| JsValue::from_str(&e.to_string()))?;
    to_js(&report)
}

/// The crate version, shown in the page footer.
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}
