//! The table of editable parameters (`ringwing::design::PARAMETERS`) against
//! what else describes them: README's key table (every parameter's key there
//! with its SI unit, and every numeric parameter README lists by its own key
//! in the table), the design's JSON tree that `--set` edits (each row's
//! accessors read and write the field its key names), and the validation
//! rules (a value outside a row's range is refused, naming the row's key).
//! Interface tests: each fails only if the table and the other disagree.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::collections::HashSet;

use ringwing::design::{Design, Group, PARAMETERS, PRESET_NAMES, preset};
use ringwing::error::Error;
use serde_json::Value;

/// One row of README's key table: its keys (as written, `.width` completed
/// from the key before it) and its unit.
struct ReadmeRow {
    keys: Vec<String>,
    unit: String,
}

/// The rows of the `| key | unit | meaning and rule |` table in README's
/// section "Designs".
fn readme_rows() -> Vec<ReadmeRow> {
    let readme = include_str!("../README.md");
    let section = readme
        .split("\n## Designs\n")
        .nth(1)
        .expect("README has a section \"Designs\"");
    let table = section
        .split("| key | unit | meaning and rule |")
        .nth(1)
        .expect("the section has the key table");
    let rows: Vec<ReadmeRow> = table
        .lines()
        .skip(2) // the rest of the header line, the separator
        .take_while(|line| line.starts_with('|'))
        .map(|line| {
            let cells: Vec<&str> = line.split('|').map(str::trim).collect();
            let mut keys: Vec<String> = Vec::new();
            for key in cells[1].split('`').skip(1).step_by(2) {
                let key = match (key.strip_prefix('.'), keys.last()) {
                    (Some(rest), Some(previous)) => {
                        let stem = previous.rsplit_once('.').map_or("", |(s, _)| s);
                        format!("{stem}.{rest}")
                    }
                    _ => key.to_owned(),
                };
                keys.push(key);
            }
            ReadmeRow {
                keys,
                unit: cells[2].to_owned(),
            }
        })
        .collect();
    assert!(rows.len() > 20, "README's key table: {} rows", rows.len());
    rows
}

/// Whether README's key `pattern` names the dotted `key`: `*` stands for
/// one or more names, `[i]` for a list index.
fn names(pattern: &str, key: &str) -> bool {
    fn matches(pattern: &[&str], key: &[&str]) -> bool {
        match (pattern.split_first(), key.split_first()) {
            (None, None) => true,
            (Some((&"*", rest)), Some(_)) => (1..=key.len()).any(|n| matches(rest, &key[n..])),
            (Some((&"#", rest)), Some((k, tail))) => {
                k.parse::<usize>().is_ok() && matches(rest, tail)
            }
            (Some((p, rest)), Some((k, tail))) => p == k && matches(rest, tail),
            _ => false,
        }
    }
    let pattern = pattern.replace("[i]", ".#").replace("[k]", ".#");
    let pattern: Vec<&str> = pattern.split('.').collect();
    let key: Vec<&str> = key.split('.').collect();
    matches(&pattern, &key)
}

/// README's unit for a number without one.
fn readme_unit(si_unit: &str) -> &str {
    if si_unit.is_empty() { "—" } else { si_unit }
}

/// The value at dotted `key` in `design`'s JSON tree, as `--set` finds it.
fn at(design: &Design, key: &str) -> Option<Value> {
    let tree = serde_json::to_value(design).unwrap();
    tree.pointer(&format!("/{}", key.replace('.', "/")))
        .cloned()
}

/// Every table parameter's key is in README's key table, by itself or in a
/// pattern (`*.material.density`), with its SI unit.
#[test]
fn every_parameter_is_in_readmes_key_table_with_its_unit() {
    let rows = readme_rows();
    for p in PARAMETERS {
        let units: Vec<&str> = rows
            .iter()
            .filter(|row| row.keys.iter().any(|k| names(k, p.key)))
            .map(|row| row.unit.as_str())
            .collect();
        assert!(!units.is_empty(), "{} is not in README's key table", p.key);
        for unit in units {
            assert_eq!(unit, readme_unit(p.si_unit), "README's unit of {}", p.key);
        }
    }
}

/// Every numeric parameter README's key table lists by its own key (not
/// by a pattern such as `*.material.density` or `wings[i].ring_angle`, which
/// stand for many keys, of which the panel edits few or none) is in the
/// table. A key is numeric where some preset holds a real number there (an
/// integer, such as `wing.segments`, is a count, not a dimension).
#[test]
fn readmes_numeric_keys_are_in_the_table() {
    let designs: Vec<Design> = PRESET_NAMES.iter().map(|n| preset(n).unwrap()).collect();
    let table: HashSet<&str> = PARAMETERS.iter().map(|p| p.key).collect();
    let mut numeric = 0;
    for row in readme_rows() {
        for key in &row.keys {
            if key.contains('*') || key.contains('[') {
                continue;
            }
            let real = designs
                .iter()
                .any(|d| at(d, key).is_some_and(|v| v.is_f64()));
            if real {
                numeric += 1;
                assert!(
                    table.contains(key.as_str()),
                    "README's {key} is not in PARAMETERS"
                );
            }
        }
    }
    assert!(numeric >= 19, "README's numeric keys: {numeric}");
}

/// Each row's `get` reads, and its `set` writes, exactly the field its key
/// names in the JSON tree `--set` edits, on every preset.
#[test]
fn the_accessors_are_the_keys_fields() {
    for name in PRESET_NAMES {
        let design = preset(name).unwrap();
        for p in PARAMETERS {
            let json = at(&design, p.key).unwrap_or_else(|| panic!("{name}: no {}", p.key));
            match (p.get)(&design) {
                Some(v) => assert_eq!(json.as_f64(), Some(v), "{name}: {}", p.key),
                None => {
                    assert!(json.is_null(), "{name}: {} is {json}", p.key);
                    assert!(p.optional.is_some(), "{name}: {} unset", p.key);
                }
            }
            let mut edited = design.clone();
            (p.set)(&mut edited, 0.123_456_789);
            let mut expected = serde_json::to_value(&design).unwrap();
            let pointer = format!("/{}", p.key.replace('.', "/"));
            *expected.pointer_mut(&pointer).unwrap() = Value::from(0.123_456_789);
            assert_eq!(
                serde_json::to_value(&edited).unwrap(),
                expected,
                "{name}: {}",
                p.key
            );
            assert_eq!((p.get)(&edited), Some(0.123_456_789), "{name}: {}", p.key);
            if let Some(optional) = &p.optional {
                (optional.clear)(&mut edited);
                assert_eq!(at(&edited, p.key), Some(Value::Null), "{name}: {}", p.key);
                assert_eq!((p.get)(&edited), None, "{name}: {}", p.key);
            }
        }
    }
}

/// Each row's range agrees with `validate.rs`: every preset's value lies in
/// it, and a value just outside a finite bound, an infinite one or NaN is
/// refused with an error naming the row's key.
#[test]
fn the_ranges_agree_with_validation() {
    for name in PRESET_NAMES {
        let design = preset(name).unwrap();
        for p in PARAMETERS {
            let r = &p.range;
            if let Some(v) = (p.get)(&design) {
                assert!(r.contains(v), "{name}: {} = {v} outside its range", p.key);
            }
            let step = |bound: f64| 1e-9 * (1.0 + bound.abs());
            let mut outside = vec![f64::NAN, f64::INFINITY, f64::NEG_INFINITY];
            if r.min.is_finite() {
                outside.push(if r.min_inclusive {
                    r.min - step(r.min)
                } else {
                    r.min
                });
            }
            if r.max.is_finite() {
                outside.push(if r.max_inclusive {
                    r.max + step(r.max)
                } else {
                    r.max
                });
            }
            for v in outside {
                assert!(!r.contains(v), "{}: {v}", p.key);
                let mut edited = design.clone();
                (p.set)(&mut edited, v);
                match edited.validate() {
                    Err(Error::InvalidParameter { key, .. }) => {
                        assert_eq!(key, p.key, "{name}: {} = {v}", p.key);
                    }
                    other => panic!("{name}: {} = {v}: {other:?}", p.key),
                }
            }
        }
    }
}

/// Keys and labels are unique, every group has a parameter, and the table
/// lists the groups one after the other in display order, so that it reads
/// as the panel shows it.
#[test]
fn the_table_reads_as_the_panel() {
    let keys: HashSet<&str> = PARAMETERS.iter().map(|p| p.key).collect();
    assert_eq!(keys.len(), PARAMETERS.len());
    let labels: HashSet<&str> = PARAMETERS.iter().map(|p| p.label).collect();
    assert_eq!(labels.len(), PARAMETERS.len());
    for group in Group::ALL {
        assert!(group.parameters().next().is_some(), "{group:?}");
    }
    let order: Vec<usize> = PARAMETERS
        .iter()
        .map(|p| Group::ALL.iter().position(|g| *g == p.group).unwrap())
        .collect();
    assert!(order.is_sorted(), "{order:?}");
    for p in PARAMETERS {
        assert!(p.scale.is_finite() && p.scale > 0.0, "{}", p.key);
        assert!(!p.tooltip.is_empty() && !p.unit.is_empty(), "{}", p.key);
    }
}

/// An unknown key keeps the message README shows; a key below a parameter,
/// which named nothing before, now says what the parameter is, from the
/// table.
#[test]
fn unknown_keys_say_what_is_there() {
    let design = preset("design3").unwrap();
    let e = design.with_override("ring.thikness", "0.001").unwrap_err();
    let text = format!("error: {e}");
    assert_eq!(
        text,
        "error: unknown parameter `ring.thikness` (known keys here: material, radius, thickness, \
         width)"
    );
    assert!(
        include_str!("../README.md").contains(&text),
        "README shows {text}"
    );
    let e = design.with_override("ring.thickness.mm", "1").unwrap_err();
    assert_eq!(
        e.to_string(),
        "unknown parameter `ring.thickness.mm` (ring.thickness is itself a parameter, a number \
         in m: > 0, at most ring.radius / 5 (thin-ring theory))"
    );
    let e = design
        .with_override("actuator.drive_frequency_hz.x", "1")
        .unwrap_err();
    assert!(e.to_string().contains("a number in Hz"), "{e}");
    let e = design.with_override("wing.segments.x", "1").unwrap_err();
    assert!(e.to_string().contains("no keys below it"), "{e}");
}

/// `differences` names exactly the values an edit changed, with both
/// values, and a wing one design has and the other lacks; a design does
/// not differ from itself.
#[test]
fn differences_name_what_an_edit_changed() {
    use ringwing::design::differences;
    let three = preset("design3").unwrap();
    assert!(differences(&three, &three).is_empty());
    let mut edited = three.clone();
    edited.ring.thickness = 1.5e-4;
    edited.wings[0].ring_angle = 1.2;
    let changed = differences(&three, &edited);
    let keys: Vec<&str> = changed.iter().map(|d| d.key.as_str()).collect();
    assert_eq!(keys, ["ring.thickness", "wings.0.ring_angle"]);
    assert_eq!(changed[0].first, Some(Value::from(three.ring.thickness)));
    assert_eq!(changed[0].second, Some(Value::from(1.5e-4)));
    let two = preset("design2").unwrap();
    assert!(
        differences(&two, &three)
            .iter()
            .any(|d| d.key == "wings.2.ring_angle" && d.first.is_none() && d.second.is_some()),
        "Design 3's third wing"
    );
}
