//! A design as a URL fragment: it round-trips exactly, and malformed or
//! hostile fragments are refused with a message naming what is wrong.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use ringwing::design::{
    ARCHIVED_NAMES, MAX_FRAGMENT_BYTES, PRESET_NAMES, PRESET_VERSION, from_fragment, preset,
    to_fragment,
};
use ringwing::error::Error;

#[test]
fn an_unchanged_preset_is_just_its_name() {
    for &name in PRESET_NAMES.iter().chain(&ARCHIVED_NAMES) {
        let f = to_fragment(&preset(name).unwrap(), name).unwrap();
        assert_eq!(f, format!("v={PRESET_VERSION}&preset={name}"));
        let (base, design) = from_fragment(&format!("#{f}")).unwrap();
        assert_eq!(base, name);
        assert_eq!(design, preset(name).unwrap());
    }
}

#[test]
fn an_edited_design_round_trips_exactly() {
    let mut d = preset("design3").unwrap();
    d.ring.thickness = 0.000_173_456_789_012_345_6;
    d.wings[0].ring_angle = 1.234_567_890_123;
    d.name = "My design & 10% more: \"wide\" ring #2 — ünïcode".to_owned();
    d.actuator.drive_frequency_hz = Some(23.5);
    d.options.plane_strain_hinges = true;
    d.struts.pop();
    let f = to_fragment(&d, "design3").unwrap();
    assert!(!f.contains('#') && !f.contains(' '), "{f}");
    let (base, back) = from_fragment(&f).unwrap();
    assert_eq!(base, "design3");
    assert_eq!(back, d);
    // Each changed parameter appears once, by its dotted key.
    assert!(f.contains("&ring.thickness=0.0001734567890123456"), "{f}");
    assert!(f.contains("&actuator.drive_frequency_hz=23.5"), "{f}");
}

#[test]
fn bad_fragments_are_refused_with_a_reason() {
    let cases: Vec<(String, &str)> = vec![
        ("".to_owned(), "preset=NAME"),
        ("#ring.radius=1".to_owned(), "preset=NAME"),
        ("preset=design9".to_owned(), "design9"),
        ("preset=design3&ring.thikness=1".to_owned(), "ring.thikness"),
        (
            "preset=design3&ring.thickness=-1".to_owned(),
            "ring.thickness",
        ),
        ("preset=design3&ring.thickness=NaN".to_owned(), "finite"),
        ("preset=design3&ring.thickness".to_owned(), "key=value"),
        ("preset=design3&name=%FF%FE".to_owned(), "UTF-8"),
        ("preset=design3&wings=%5B%5D".to_owned(), "struts.0"),
        (
            format!("preset=design3&{}", "x".repeat(MAX_FRAGMENT_BYTES)),
            "longer",
        ),
        (
            format!("preset=design3{}", "&ring.radius=0.015".repeat(300)),
            "more than",
        ),
        (
            "preset=design3&struts.0.to=%7B%22on%22%3A%22lab%22%7D".to_owned(),
            "struts.0.to",
        ),
    ];
    for (fragment, expect) in cases {
        let e = from_fragment(&fragment).unwrap_err();
        let text = e.to_string();
        assert!(text.contains(expect), "{fragment:.60}: {text}");
        assert!(
            matches!(
                e,
                Error::Malformed { .. } | Error::InvalidParameter { .. } | Error::UnknownKey { .. }
            ),
            "{text}"
        );
    }
}

/// Keys that only make sense together round-trip in whatever order the
/// fragment lists them: a longer span with a strut end beyond the old span
/// (the fragment lists `struts…` before `wing.span`), and a wider ring with a
/// thicker strip.
#[test]
fn keys_that_belong_together_round_trip_in_any_order() {
    let design = preset("design3")
        .unwrap()
        .with_overrides(&[("wing.span", "0.06"), ("struts.0.to.position", "0.05")])
        .unwrap();
    let link = to_fragment(&design, "design3").unwrap();
    assert!(
        link.find("struts.0").unwrap() < link.find("wing.span").unwrap(),
        "{link}"
    );
    let (name, back) = from_fragment(&link).unwrap();
    assert_eq!(name, "design3");
    assert_eq!(back, design);
    // One at a time, in that order, the first would be refused.
    assert!(
        preset("design3")
            .unwrap()
            .with_override("struts.0.to.position", "0.05")
            .is_err()
    );
}

/// A link made before Designs 2 to 4 were redesigned carries no preset
/// version: it opens the first versions it was made for, by their names
/// today; a version other than today's is refused.
#[test]
fn a_link_without_a_version_opens_the_first_presets() {
    for n in [2, 3, 4] {
        let (name, design) = from_fragment(&format!("#preset=design{n}")).unwrap();
        assert_eq!(name, format!("design{n}-v1"));
        assert_eq!(design, preset(&name).unwrap());
        let (name, design) =
            from_fragment(&format!("preset=design{n}&ring.thickness=0.0002")).unwrap();
        assert_eq!(name, format!("design{n}-v1"));
        assert_eq!(design.ring.thickness, 0.0002);
        assert_eq!(design.ring.radius, preset(&name).unwrap().ring.radius);
    }
    let (name, _) = from_fragment("preset=ring").unwrap();
    assert_eq!(name, "ring");
    let (name, _) = from_fragment(&format!("v={PRESET_VERSION}&preset=design3")).unwrap();
    assert_eq!(name, "design3");
    let e = from_fragment("v=7&preset=design3").unwrap_err().to_string();
    assert!(e.contains("v = 7") && e.contains("version"), "{e}");
}

/// A dragged hinge's angle, whose shortest decimal the default float parser
/// read back one unit in the last place off: links and `--set` values
/// read every f64 back to the bit.
#[test]
fn every_float_reads_back_to_the_bit() {
    let angle = 0.974_992_066_199_824_3_f64;
    let mut d = preset("design3").unwrap();
    d.wings[0].ring_angle = angle;
    let link = to_fragment(&d, "design3").unwrap();
    assert!(
        link.contains("wings.0.ring_angle=0.9749920661998243"),
        "{link}"
    );
    let (_, back) = from_fragment(&link).unwrap();
    assert_eq!(back.wings[0].ring_angle.to_bits(), angle.to_bits());
    let set = preset("design3")
        .unwrap()
        .with_override("wings.0.ring_angle", "0.9749920661998243")
        .unwrap();
    assert_eq!(set.wings[0].ring_angle.to_bits(), angle.to_bits());
}

/// Of several bad values, the refusal names the first in order, whether it
/// no longer fits the design (an unknown model) or has the wrong type (text
/// for a number); a later unknown key does not hide an earlier misfit, nor
/// a later value that overwrites it.
#[test]
fn the_first_bad_value_is_the_one_refused() {
    let design = preset("design3").unwrap();
    let refusal = |pairs: &[(&str, &str)]| design.with_overrides(pairs).unwrap_err().to_string();
    let misfit = refusal(&[("options.prb_model", "bogus"), ("ring.thickness", "abc")]);
    assert!(
        misfit.contains("options.prb_model") && misfit.contains("does not fit"),
        "{misfit}"
    );
    let wrong_type = refusal(&[("ring.thickness", "abc"), ("options.prb_model", "bogus")]);
    assert!(
        wrong_type.contains("ring.thickness = abc: must be a finite number"),
        "{wrong_type}"
    );
    let unknown = refusal(&[("options.prb_model", "bogus"), ("ring.thicknes", "1")]);
    assert!(unknown.contains("options.prb_model"), "{unknown}");
    // A bad value is refused even where a later one overwrites it: the
    // same key, or an object that holds it.
    let overwritten = refusal(&[
        ("options.prb_model", "bogus"),
        ("options.prb_model", "attached"),
    ]);
    assert!(
        overwritten.contains("options.prb_model = bogus"),
        "{overwritten}"
    );
    let options = serde_json::to_string(&design.options).unwrap();
    let within = refusal(&[
        ("options.prb_model", "bogus"),
        ("options", options.as_str()),
    ]);
    assert!(within.contains("options.prb_model = bogus"), "{within}");
}
