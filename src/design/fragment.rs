//! A design as a URL fragment: the preset it starts from plus the
//! parameters that differ, as `--set`-style dotted keys, so that a link
//! reproduces a design exactly and reads like the command line:
//! `v=2&preset=design3&ring.thickness=0.0002&struts.0.to.position=0.0013`.
//!
//! `v` is the version of the presets the link was made against
//! ([`PRESET_VERSION`]). A link without it was made before Designs 2 to 4
//! were redesigned, and opens the first versions it was made for
//! (`design3` names `design3-v1`).
//!
//! Decoding goes through [`Design::with_overrides`] (every key set, then one
//! validation), so a malformed or hostile
//! fragment is refused with the same messages as a bad `--set`.

use percent_encoding::{AsciiSet, NON_ALPHANUMERIC, percent_decode_str, utf8_percent_encode};
use serde_json::Value;

use super::{Design, PRESET_NAMES, preset};
use crate::error::{Error, Result};

/// The version of the presets a link names: 2 since Designs 2 to 4 were
/// redesigned to pass the design checks (links without a version are 1).
pub const PRESET_VERSION: u32 = 2;

/// The name in today's presets of preset `name` of a version-1 link.
fn version_1_name(name: &str) -> String {
    match name {
        "design2" | "design3" | "design4" => format!("{name}-v1"),
        other => other.to_owned(),
    }
}

/// Longest fragment accepted, bytes.
pub const MAX_FRAGMENT_BYTES: usize = 16 * 1024;
/// Most parameters a fragment may set.
pub const MAX_FRAGMENT_ENTRIES: usize = 256;

/// Characters kept as they are: RFC 3986's unreserved set.
const ESCAPED: &AsciiSet = &NON_ALPHANUMERIC
    .remove(b'-')
    .remove(b'.')
    .remove(b'_')
    .remove(b'~');

fn malformed(message: impl Into<String>) -> Error {
    Error::Malformed {
        source_name: "URL fragment".to_owned(),
        message: message.into(),
    }
}

/// Collects (dotted key, value) for every leaf of `now` that differs from
/// `base`; an array whose length changed is given whole.
fn differences(prefix: &str, base: &Value, now: &Value, out: &mut Vec<(String, String)>) {
    let key = |k: &str| {
        if prefix.is_empty() {
            k.to_owned()
        } else {
            format!("{prefix}.{k}")
        }
    };
    match (base, now) {
        (Value::Object(b), Value::Object(n)) => {
            for (k, v) in n {
                match b.get(k) {
                    Some(bv) => differences(&key(k), bv, v, out),
                    None => out.push((key(k), v.to_string())),
                }
            }
        }
        (Value::Array(b), Value::Array(n)) if b.len() == n.len() => {
            for (i, (bv, nv)) in b.iter().zip(n).enumerate() {
                differences(&key(&i.to_string()), bv, nv, out);
            }
        }
        _ if base == now => {}
        // JSON text, so that a string stays a string when read back.
        _ => out.push((prefix.to_owned(), now.to_string())),
    }
}

/// `design` as a fragment relative to the preset `base` (without the `#`).
pub fn to_fragment(design: &Design, base: &str) -> Result<String> {
    let start = preset(base)?;
    let a = serde_json::to_value(&start).map_err(|e| malformed(e.to_string()))?;
    let b = serde_json::to_value(design).map_err(|e| malformed(e.to_string()))?;
    let mut diffs = Vec::new();
    differences("", &a, &b, &mut diffs);
    let mut out = format!("v={PRESET_VERSION}&preset={base}");
    for (k, v) in diffs {
        out.push('&');
        out.push_str(&k);
        out.push('=');
        out.extend(utf8_percent_encode(&v, ESCAPED));
    }
    if out.len() > MAX_FRAGMENT_BYTES {
        return Err(malformed(format!(
            "the design differs from {base} in more than a {MAX_FRAGMENT_BYTES}-byte link holds"
        )));
    }
    Ok(out)
}

/// The preset name and design a fragment (with or without its leading `#`)
/// describes, validated.
pub fn from_fragment(fragment: &str) -> Result<(String, Design)> {
    let text = fragment.strip_prefix('#').unwrap_or(fragment);
    if text.len() > MAX_FRAGMENT_BYTES {
        return Err(malformed(format!("longer than {MAX_FRAGMENT_BYTES} bytes")));
    }
    let mut parts = text.split('&').filter(|p| !p.is_empty());
    let Some(mut first) = parts.next() else {
        return Err(malformed("empty: expected preset=NAME first"));
    };
    let versioned = match first.strip_prefix("v=") {
        Some(v) if v == PRESET_VERSION.to_string() => {
            first = parts.next().unwrap_or("");
            true
        }
        Some(v) => {
            return Err(malformed(format!(
                "v = {v}: the presets' version must be {PRESET_VERSION} (or absent, for a link \
                 made before it)"
            )));
        }
        None => false,
    };
    let Some(given) = first.strip_prefix("preset=") else {
        return Err(malformed(format!(
            "must start with preset=NAME, one of {}",
            PRESET_NAMES.join(", ")
        )));
    };
    let name = if versioned {
        given.to_owned()
    } else {
        version_1_name(given)
    };
    let design = preset(&name)?;
    let mut values: Vec<(&str, String)> = Vec::new();
    for (count, part) in parts.enumerate() {
        if count >= MAX_FRAGMENT_ENTRIES {
            return Err(malformed(format!(
                "sets more than {MAX_FRAGMENT_ENTRIES} parameters"
            )));
        }
        let Some((key, raw)) = part.split_once('=') else {
            return Err(malformed(format!("`{part}` is not key=value")));
        };
        let value = percent_decode_str(raw)
            .decode_utf8()
            .map_err(|_| malformed(format!("the value of {key} is not UTF-8")))?;
        values.push((key, value.into_owned()));
    }
    let pairs: Vec<(&str, &str)> = values.iter().map(|(k, v)| (*k, v.as_str())).collect();
    Ok((name, design.with_overrides(&pairs)?))
}
