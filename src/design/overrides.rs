//! `--set key=value`: dotted-key overrides of any design parameter.

use serde::Deserialize;
use serde_json::Value;

use super::Design;
use crate::error::{Error, Result};

fn known_keys(v: &Value) -> String {
    match v {
        Value::Object(map) => {
            let keys: Vec<&str> = map.keys().map(String::as_str).collect();
            format!(" (known keys here: {})", keys.join(", "))
        }
        Value::Array(items) if items.is_empty() => " (the list here is empty)".to_owned(),
        Value::Array(items) => format!(" (indices here: 0 to {})", items.len() - 1),
        _ => String::new(),
    }
}

/// The hint for a key that goes on below `key`, a value (a number, text,
/// `null`): what that value is, with its unit and rule where it is one of
/// [`PARAMETERS`](super::PARAMETERS).
fn below_a_value(key: &str) -> String {
    match super::parameter(key) {
        Some(p) if p.si_unit.is_empty() => {
            format!(
                " ({key} is itself a parameter, a pure number: {})",
                p.range.rule
            )
        }
        Some(p) => format!(
            " ({key} is itself a parameter, a number in {}: {})",
            p.si_unit, p.range.rule
        ),
        None => format!(" ({key} is a value, with no keys below it)"),
    }
}

/// The error for a dotted key whose part `depth` of `parts` is not below
/// the node before it, with `hint` (the keys known there) or, where that
/// node is a value, what it is.
fn unknown_below(parts: &[&str], depth: usize, hint: String) -> Error {
    let hint = if hint.is_empty() {
        below_a_value(&parts[..depth].join("."))
    } else {
        hint
    };
    Error::UnknownKey {
        key: parts[..=depth].join("."),
        hint,
    }
}

/// Parses a `--set` value: JSON where it parses (numbers, booleans, `null`,
/// objects), else the text itself as a string.
fn parse_value(text: &str) -> Value {
    serde_json::from_str(text).unwrap_or_else(|_| Value::String(text.to_owned()))
}

fn describe(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a finite number",
        Value::String(_) => "a string",
        Value::Array(_) => "a list",
        Value::Object(_) => "an object",
    }
}

/// `design` with every (dotted key, value text) pair of `pairs` applied in
/// order, validated once at the end (so that keys that only make sense
/// together, such as a longer span and a strut end further out, may come in
/// any order).
pub(super) fn apply_all(design: &Design, pairs: &[(&str, &str)]) -> Result<Design> {
    let original = serde_json::to_value(design).map_err(|e| Error::Malformed {
        source_name: "design".to_owned(),
        message: e.to_string(),
    })?;
    let mut root = original.clone();
    let mut pointers = Vec::with_capacity(pairs.len());
    for (j, &(key, text)) in pairs.iter().enumerate() {
        match put(&mut root, key, text) {
            Ok(pointer) => pointers.push(pointer),
            // An earlier value that no longer fits the design comes first.
            Err(e) => return Err(first_misfit(original, &pairs[..j]).unwrap_or(e)),
        }
    }
    // A value that a later one overwrites (the same key, or a key within
    // it) must still have fitted when it was set: the pairs one by one.
    if overlapping(&pointers)
        && let Some(e) = first_misfit(original.clone(), pairs)
    {
        return Err(e);
    }
    let updated = match Design::deserialize(&root) {
        Ok(updated) => updated,
        // Which value no longer fits: the first whose tree does not read
        // as a design, the pairs applied again one by one.
        Err(e) => return Err(first_misfit(original, pairs).unwrap_or_else(|| misfit(e))),
    };
    updated.validate()?;
    Ok(updated)
}

/// `design` with every (dotted key, number) pair of `values` set, as
/// [`apply_all`] sets each number's text (`value.to_string()`, which reads
/// back as the same number), without [`apply_all`]'s bookkeeping for
/// refusals: each value goes straight into its slot of the design's tree.
/// Where a key is unknown, repeated or holds no number, or the tree does not
/// read back as a design, [`apply_all`] with the texts decides, so the
/// result and any refusal are [`apply_all`]'s.
pub(super) fn apply_numbers(design: &Design, values: &[(&str, f64)]) -> Result<Design> {
    let texts: Vec<(&str, String)> = values.iter().map(|&(k, v)| (k, v.to_string())).collect();
    let by_text = || {
        let pairs: Vec<(&str, &str)> = texts.iter().map(|(k, t)| (*k, t.as_str())).collect();
        apply_all(design, &pairs)
    };
    let Ok(mut root) = serde_json::to_value(design) else {
        return by_text();
    };
    let mut slots: Vec<String> = Vec::with_capacity(values.len());
    for (key, text) in &texts {
        let Ok(number @ Value::Number(_)) = serde_json::from_str::<Value>(text) else {
            return by_text();
        };
        let Some((slot, path)) = slot_mut(&mut root, key) else {
            return by_text();
        };
        if !matches!(slot, Value::Number(_) | Value::Null) || slots.contains(&path) {
            return by_text();
        }
        *slot = number;
        slots.push(path);
    }
    match Design::deserialize(&root) {
        Ok(updated) => {
            updated.validate()?;
            Ok(updated)
        }
        Err(_) => by_text(),
    }
}

/// The node at dotted `key` in `root` and its path with list indices as
/// numbers (`wings.0.ring_angle` however the index is written); `None`
/// where there is none.
fn slot_mut<'a>(root: &'a mut Value, key: &str) -> Option<(&'a mut Value, String)> {
    let mut node = root;
    let mut path = String::with_capacity(key.len());
    for part in key.split('.') {
        if !path.is_empty() {
            path.push('.');
        }
        node = match node {
            Value::Object(map) => {
                path.push_str(part);
                map.get_mut(part)?
            }
            Value::Array(items) => {
                let i = part.parse::<usize>().ok()?;
                path.push_str(&i.to_string());
                items.get_mut(i)?
            }
            _ => return None,
        };
    }
    Some((node, path))
}

/// Whether any of the JSON `pointers` is another's, or lies within it.
fn overlapping(pointers: &[String]) -> bool {
    let within = |inner: &str, outer: &str| {
        inner == outer || (inner.starts_with(outer) && inner[outer.len()..].starts_with('/'))
    };
    pointers.iter().enumerate().any(|(i, a)| {
        pointers[i + 1..]
            .iter()
            .any(|b| within(a, b) || within(b, a))
    })
}

/// The refusal of the first pair of `pairs` after which the design's tree
/// `root` no longer reads as a design, naming its key; `None` if none.
fn first_misfit(mut root: Value, pairs: &[(&str, &str)]) -> Option<Error> {
    for &(key, text) in pairs {
        if let Err(e) = put(&mut root, key, text) {
            return Some(e);
        }
        if let Err(e) = Design::deserialize(&root) {
            return Some(Error::invalid(
                key,
                text,
                format!("does not fit the design: {e}"),
            ));
        }
    }
    None
}

/// The refusal of overrides whose tree does not read as a design.
fn misfit(e: serde_json::Error) -> Error {
    Error::Malformed {
        source_name: "the overrides".to_owned(),
        message: e.to_string(),
    }
}

/// Sets `key` to the value `text` in the design's JSON tree `root`,
/// checking that the key exists and the value has the old value's type
/// (whether the tree still reads as a design, [`apply_all`] asks); its JSON
/// pointer.
fn put(root: &mut Value, key: &str, text: &str) -> Result<String> {
    let (_, pointer) = lookup(root, key)?;
    let Some(node) = root.pointer_mut(&pointer) else {
        return Err(Error::UnknownKey {
            key: key.to_owned(),
            hint: String::new(),
        });
    };
    let value = parse_value(text);
    let old = std::mem::replace(node, value.clone());
    // Optional numbers (drive_frequency_hz) may switch between null and a number.
    let compatible = matches!(
        (&old, &value),
        (Value::Number(_), Value::Number(_))
            | (Value::Bool(_), Value::Bool(_))
            | (Value::String(_), Value::String(_))
            | (Value::Null, Value::Number(_) | Value::Null)
            | (Value::Number(_), Value::Null)
            | (Value::Object(_), Value::Object(_))
            | (Value::Array(_), Value::Array(_))
    );
    if !compatible {
        return Err(Error::invalid(
            key,
            text,
            format!("must be {}", describe(&old)),
        ));
    }
    Ok(pointer)
}

/// The value at dotted `key` in the design's JSON tree `root` and its JSON
/// pointer (RFC 6901), naming the key and what is known there when it is
/// unknown.
fn lookup<'a>(root: &'a Value, key: &str) -> Result<(&'a Value, String)> {
    let parts: Vec<&str> = key.split('.').collect();
    if key.is_empty() || parts.iter().any(|p| p.is_empty()) {
        return Err(Error::UnknownKey {
            key: key.to_owned(),
            hint: " (a key is dotted names such as ring.thickness)".to_owned(),
        });
    }
    let mut node = root;
    let mut pointer = String::new();
    for (depth, part) in parts.iter().enumerate() {
        let next = match node {
            Value::Object(map) => map.get(*part).inspect(|_| {
                pointer.push('/');
                pointer.push_str(&part.replace('~', "~0").replace('/', "~1"));
            }),
            Value::Array(items) => part.parse::<usize>().ok().and_then(|i| {
                pointer.push_str(&format!("/{i}"));
                items.get(i)
            }),
            _ => None,
        };
        let Some(next) = next else {
            return Err(unknown_below(&parts, depth, known_keys(node)));
        };
        node = next;
    }
    Ok((node, pointer))
}

/// The number at dotted `key` in `design` (`None` for an optional number left
/// unset), naming the key when it is unknown or holds no number.
pub(super) fn number_at(design: &Design, key: &str) -> Result<Option<f64>> {
    let root = serde_json::to_value(design).map_err(|e| Error::Malformed {
        source_name: "design".to_owned(),
        message: e.to_string(),
    })?;
    let (node, _) = lookup(&root, key)?;
    match node {
        Value::Number(n) => Ok(n.as_f64()),
        Value::Null => Ok(None),
        other => Err(Error::invalid(
            key,
            other,
            format!("is {}, not a number", describe(other)),
        )),
    }
}
