//! The serde mirror of a style in a scenario (`style = "tired"` or a `[walker.style]` table),
//! apart from its meaning in [`crate::style_spec`] so that the scenario's tables ([`crate::spec`],
//! [`crate::walker_spec`]) do not import the style logic, which imports them.

use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// `style = "tired"` or a `[walker.style]` table (`preset = "tired"` and knob overrides).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum StyleSpec {
    /// A preset name.
    Preset(String),
    /// `preset` and knobs.
    Table(BTreeMap<String, StyleValue>),
}

/// A value in a `[walker.style]` table.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum StyleValue {
    /// A number (a knob).
    Number(f64),
    /// A name (`preset`).
    Name(String),
}
