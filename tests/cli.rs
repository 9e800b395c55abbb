//! The command line: every subcommand, `--set`, and clear one-line errors
//! with exit status 2 for bad input.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use common::{ringwing, ringwing_ok as ok};

/// Runs a command that must fail with status 2 and one line on stderr.
fn bad(args: &[&str]) -> String {
    let out = ringwing(args);
    assert_eq!(out.status.code(), Some(2), "{args:?}");
    assert!(out.stdout.is_empty(), "{args:?}: nothing on stdout");
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(
        err.trim_end().lines().count(),
        1,
        "{args:?}: one line: {err}"
    );
    assert!(!err.contains("panicked"), "{err}");
    err
}

fn json(args: &[&str]) -> serde_json::Value {
    serde_json::from_str(&ok(args)).unwrap()
}

#[test]
fn presets_are_listed_and_printed() {
    let list = ok(&["presets"]);
    for name in ["ring", "design1", "design2", "design3", "design4"] {
        assert!(list.contains(name), "{list}");
        let design = json(&["preset", name]);
        assert_eq!(design["schema_version"], 1);
        assert!(design["ring"]["radius"].as_f64().unwrap() > 0.0);
    }
}

#[test]
fn a_printed_preset_reads_back_as_a_file() {
    let dir = std::env::temp_dir().join(format!("ringwing-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("d3.json");
    std::fs::write(&path, ok(&["preset", "design3"])).unwrap();
    let from_file = json(&["modal", path.to_str().unwrap(), "--json"]);
    let from_preset = json(&["modal", "design3", "--json"]);
    assert_eq!(from_file, from_preset);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn modal_json_has_flapping_frequency_and_sorted_modes() {
    let v = json(&["modal", "design3", "--json"]);
    let f = v["flapping_frequency_hz"].as_f64().unwrap();
    assert!((f - 21.88).abs() < 0.02 * 21.88);
    let modes = v["modes"].as_array().unwrap();
    let freqs: Vec<f64> = modes
        .iter()
        .map(|m| m["frequency_hz"].as_f64().unwrap())
        .collect();
    assert!(freqs.windows(2).all(|w| w[0] <= w[1]));
    let kinds: Vec<&str> = modes.iter().map(|m| m["kind"].as_str().unwrap()).collect();
    assert_eq!(kinds.iter().filter(|k| **k == "rigid").count(), 3);
    assert_eq!(kinds.iter().filter(|k| **k == "flapping").count(), 1);
    assert!(
        kinds
            .iter()
            .all(|k| ["rigid", "flapping", "other"].contains(k))
    );
}

/// `--model fe` answers in the same shape, says which model it is and how
/// big the mesh is; `--model prb` is the default; another model is refused.
#[test]
fn modal_takes_the_beam_model_too() {
    for design in ["design1", "design3"] {
        let fe = json(&["modal", design, "--json", "--model", "fe"]);
        assert_eq!(fe["model"], "fe");
        assert!(fe["beams"].as_u64().unwrap() > 48);
        let modes = fe["modes"].as_array().unwrap();
        let kinds: Vec<&str> = modes.iter().map(|m| m["kind"].as_str().unwrap()).collect();
        assert_eq!(kinds.iter().filter(|k| **k == "rigid").count(), 3);
        assert_eq!(kinds.iter().filter(|k| **k == "flapping").count(), 1);
        assert!(fe["flapping_frequency_hz"].as_f64().unwrap() > 0.0);
        let prb = json(&["modal", design, "--json", "--model", "prb"]);
        assert_eq!(prb, json(&["modal", design, "--json"]));
        assert_eq!(prb["model"], "prb");
    }
    let sweep = json(&[
        "sweep", "design1", "--from", "150", "--to", "210", "--points", "50", "--json", "--model",
        "fe",
    ]);
    let peak = sweep["peak"]["frequency_hz"].as_f64().unwrap();
    let fe_flapping =
        json(&["modal", "design1", "--json", "--model", "fe"])["flapping_frequency_hz"]
            .as_f64()
            .unwrap();
    assert!(
        (peak - fe_flapping).abs() < 1e-3 * fe_flapping,
        "{peak} vs {fe_flapping}"
    );
    let text = ok(&["modal", "design3", "--model", "fe"]);
    assert!(text.contains("beam finite elements") && text.contains("flapping frequency"));
    let e = bad(&["modal", "design3", "--model", "abaqus"]);
    assert!(
        e.contains("--model") && e.contains("prb") && e.contains("fe"),
        "{e}"
    );
}

/// A thicker ring is stiffer: the flapping frequency rises.
#[test]
fn set_overrides_a_parameter_on_every_subcommand() {
    let base = json(&["modal", "design3", "--json"])["flapping_frequency_hz"]
        .as_f64()
        .unwrap();
    let stiffer = json(&[
        "modal",
        "design3",
        "--json",
        "--set",
        "ring.thickness=0.0002",
    ])["flapping_frequency_hz"]
        .as_f64()
        .unwrap();
    assert!(stiffer > base * 1.05);
    let mech = json(&[
        "mechanism",
        "design2",
        "--json",
        "--set",
        "actuator.mass=0.003",
    ]);
    let r1 = mech["bodies"][0]["mass"].as_f64().unwrap();
    assert!(r1 > 0.0015);
    let s = ok(&[
        "sweep",
        "design2",
        "--from",
        "10",
        "--to",
        "40",
        "--points",
        "5",
        "--csv",
        "--set",
        "aerodynamics.damping_coefficient=0.005",
    ]);
    assert_eq!(s.lines().count(), 6);
    let t = ok(&[
        "transient",
        "design2",
        "--duration",
        "0.05",
        "--csv",
        "--set",
        "wings.0.ring_angle=1.0",
    ]);
    assert!(t.starts_with("time_s,"));
    assert!(
        ok(&["energy", "design2", "--set", "actuator.force_amplitude=0.2"]).contains("imbalance")
    );
}

#[test]
fn mechanism_json_describes_bodies_joints_and_elements() {
    let v = json(&["mechanism", "design3", "--json"]);
    assert_eq!(v["bodies"].as_array().unwrap().len(), 10);
    assert_eq!(v["joints"].as_array().unwrap().len(), 12);
    assert_eq!(v["coordinates"], 30);
    let joint = &v["joints"][0];
    assert!(joint["stiffness"].as_f64().unwrap() > 0.0);
    assert_eq!(joint["point"].as_array().unwrap().len(), 2);
    assert!(v["bushings"][0]["stiffness"][1][1].as_f64().unwrap() > 0.0);
    assert!(v["actuator"]["force_amplitude"].as_f64().unwrap() > 0.0);
    assert_eq!(v["dampers"].as_array().unwrap().len(), 4);
    assert!(ok(&["mechanism", "design3"]).contains("R1"));
}

#[test]
fn sweep_and_transient_formats() {
    let v = json(&[
        "sweep", "design3", "--from", "15", "--to", "30", "--points", "31", "--json",
    ]);
    assert_eq!(v["points"].as_array().unwrap().len(), 31);
    let q = v["peak"]["quality_factor"].as_f64().unwrap();
    assert!(q > 1.0 && q < 20.0, "{q}");
    let text = ok(&[
        "sweep", "design3", "--from", "15", "--to", "30", "--points", "31",
    ]);
    assert!(text.contains("quality factor"));
    let t = json(&[
        "transient",
        "design3",
        "--duration",
        "0.1",
        "--frequency",
        "21.88",
        "--json",
    ]);
    let samples = t["samples"].as_array().unwrap();
    assert!(samples.len() > 100);
    assert!(
        samples
            .iter()
            .all(|s| s["wing_root_rotation"].as_f64().unwrap().is_finite())
    );
    assert!(
        ok(&["transient", "design3", "--duration", "0.1"]).contains("largest wing-root rotation")
    );
}

#[test]
fn bad_input_names_the_parameter_and_the_rule() {
    let e = bad(&["modal", "design3", "--set", "ring.thickness=-0.001"]);
    assert!(
        e.contains("ring.thickness") && e.contains("positive"),
        "{e}"
    );
    let e = bad(&["modal", "design3", "--set", "ring.thickness=0"]);
    assert!(e.contains("ring.thickness"), "{e}");
    let e = bad(&["modal", "design3", "--set", "ring.thickness=NaN"]);
    assert!(
        e.contains("ring.thickness") && e.contains("finite number"),
        "{e}"
    );
    let e = bad(&["modal", "design3", "--set", "ring.thikness=0.001"]);
    assert!(e.contains("ring.thikness") && e.contains("radius"), "{e}");
    let e = bad(&["modal", "design3", "--set", "wings.9.ring_angle=1"]);
    assert!(e.contains("wings.9"), "{e}");
    let e = bad(&["modal", "design3", "--set", "ring.radius"]);
    assert!(e.contains("key=value"), "{e}");
    let e = bad(&["modal", "design3", "--set", "wing_hinge.length=0.04"]);
    assert!(
        e.contains("wing_hinge.length") && e.contains("shorter than wing.span"),
        "{e}"
    );
    // Design 1's wings are clamped: its hinge dimensions are not used.
    ok(&["modal", "design1", "--set", "wing_hinge.length=0.04"]);
    // A strut whose line passes through its wing's hinge cannot close its loop.
    let e = bad(&[
        "modal",
        "design2",
        "--set",
        "struts.0.from.angle=-1.0471975511965976",
        "--set",
        "struts.0.to.position=0.00001",
    ]);
    assert!(
        e.contains("struts.0") && e.contains("cannot close its loop"),
        "{e}"
    );
    let e = bad(&["modal", "design2", "--set", "struts.0.to.position=0.5"]);
    assert!(
        e.contains("struts.0.to.position") && e.contains("wing.span"),
        "{e}"
    );
    let e = bad(&["modal", "design3", "--set", "wings.0.ring_angle=0.01"]);
    assert!(
        e.contains("wings.0.ring_angle") && e.contains("half"),
        "{e}"
    );
    let e = bad(&["modal", "no-such-design"]);
    assert!(e.contains("no-such-design"), "{e}");
    let e = bad(&["sweep", "design3", "--from", "30", "--to", "10"]);
    assert!(e.contains("to"), "{e}");
    let e = bad(&["transient", "design3", "--duration", "-1"]);
    assert!(e.contains("duration"), "{e}");
    let e = bad(&[
        "transient",
        "design3",
        "--duration",
        "100",
        "--frequency",
        "1e6",
    ]);
    assert!(e.contains("duration") && e.contains("periods"), "{e}");
    let e = bad(&["preset", "design9"]);
    assert!(e.contains("design9") && e.contains("design3"), "{e}");
}

#[test]
fn malformed_files_are_rejected() {
    let dir = std::env::temp_dir().join(format!("ringwing-bad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let cases = [
        ("truncated.json", "{\"schema_version\": 1, \"ring\": {"),
        ("version.json", "{\"schema_version\": 7}"),
        (
            "unknown.json",
            &ok(&["preset", "design2"]).replacen("\"ring\": {", "\"ring\": {\"colour\": 1,", 1),
        ),
    ];
    for (file, text) in cases {
        let path = dir.join(file);
        std::fs::write(&path, text).unwrap();
        let e = bad(&["modal", path.to_str().unwrap()]);
        assert!(e.contains(file), "{e}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A ring angle beyond one turn either way is refused, naming it.
#[test]
fn ring_angles_beyond_a_turn_are_refused() {
    let e = bad(&["modal", "design3", "--set", "wings.0.ring_angle=1e9"]);
    assert!(e.contains("wings.0.ring_angle") && e.contains("2π"), "{e}");
    let e = bad(&["modal", "design3", "--set", "struts.0.from.angle=-7"]);
    assert!(e.contains("struts.0.from.angle"), "{e}");
}

/// `transient --model fe --shape FILE.csv` writes the deformed shape at the
/// largest wing-root rotation, one row per beam of the mesh; with the PRB
/// model the option is refused, naming it.
#[test]
fn the_beam_models_deformed_shape_is_written() {
    let dir = std::env::temp_dir().join(format!("ringwing-shape-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("shape.csv");
    let p = path.to_str().unwrap();
    let text = ok(&["transient", "design3", "--model", "fe", "--shape", p]);
    assert!(
        text.contains("deformed shape at the largest wing-root rotation"),
        "{text}"
    );
    let csv = std::fs::read_to_string(&path).unwrap();
    let beams = json(&["modal", "design3", "--json", "--model", "fe"])["beams"]
        .as_u64()
        .unwrap();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next().unwrap(),
        "time_s,role,part,rest_xa_m,rest_ya_m,rest_xb_m,rest_yb_m,xa_m,ya_m,xb_m,yb_m"
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len() as u64, beams);
    assert!(rows.iter().all(|r| r.len() == 11));
    assert!(rows.iter().any(|r| r[1] == "wing_flexure") && rows.iter().any(|r| r[1] == "ring"));
    // Somewhere the shape differs from rest.
    assert!(rows.iter().any(|r| {
        let v: Vec<f64> = r[3..].iter().map(|x| x.parse().unwrap()).collect();
        (v[4] - v[0]).abs() > 1e-4
    }));
    let e = bad(&["transient", "design3", "--shape", p]);
    assert!(e.contains("shape") && e.contains("--model fe"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// `--refine N` meshes the beam model N times finer: more beams, the
/// flapping frequency within 0.5 % (the mesh has converged); beyond 4, or
/// on the PRB model, it is refused, naming the option.
#[test]
fn the_beam_mesh_can_be_refined() {
    let coarse = json(&["modal", "design3", "--json", "--model", "fe"]);
    let fine = json(&[
        "modal", "design3", "--json", "--model", "fe", "--refine", "3",
    ]);
    assert!(fine["beams"].as_u64().unwrap() > 2 * coarse["beams"].as_u64().unwrap());
    let (f0, f1) = (
        coarse["flapping_frequency_hz"].as_f64().unwrap(),
        fine["flapping_frequency_hz"].as_f64().unwrap(),
    );
    assert!((f1 - f0).abs() < 5e-3 * f0, "{f0} -> {f1} Hz");
    let e = bad(&["modal", "design3", "--model", "fe", "--refine", "9"]);
    assert!(e.contains("--refine"), "{e}");
    let e = bad(&["modal", "design3", "--refine", "2"]);
    assert!(e.contains("refine") && e.contains("--model fe"), "{e}");
}
