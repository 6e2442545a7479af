//! Metrics as pretty-printed JSON.

use serde::Serialize;

/// Pretty JSON text of any serializable metrics value, with a trailing newline.
pub fn pretty<T: Serialize>(value: &T) -> String {
    let mut s = serde_json::to_string_pretty(value).expect("metrics are plain data");
    s.push('\n');
    s
}
