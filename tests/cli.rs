//! The command line: every subcommand, `--set`, and clear one-line errors
//! with exit status 2 for bad input. The tests that pin numbers or override
//! geometry use the first versions of Designs 2 to 4 (`design3-v1`), whose
//! dimensions they were written for.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use common::{ringwing, ringwing_ok as ok};
use ringwing::analysis::{
    Linearised, energy_balance, fe_frequency_response, fe_modal_analysis, fe_start_up, start_up,
};
use ringwing::analysis::{StartUp, frequency_response};
use ringwing::design::{Design, preset};
use ringwing::fe::MeshDensity;
use serde_json::Value;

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

/// The preset `name` with `pairs` applied through the library's overrides,
/// as `--set key=value` applies them.
fn overridden(name: &str, pairs: &[(&str, &str)]) -> Design {
    preset(name).unwrap().with_overrides(pairs).unwrap()
}

/// `value` as the command line's JSON reads back: written and parsed, so
/// that it compares number for number with parsed command-line output.
fn as_printed(value: &impl serde::Serialize) -> Value {
    serde_json::from_str(&serde_json::to_string(value).unwrap()).unwrap()
}

/// The number at `key` of `v`.
fn num(v: &Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("{key} is not a number in {v}"))
}

/// The largest |`key`| over the samples of a `transient --json` output.
fn largest(v: &Value, key: &str) -> f64 {
    v["samples"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| num(s, key).abs())
        .fold(0.0, f64::max)
}

/// The relative difference of `a` from `b`.
fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn presets_are_listed_and_printed() {
    let list = ok(&["presets"]);
    for name in ringwing::design::PRESET_NAMES {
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
    std::fs::write(&path, ok(&["preset", "design3-v1"])).unwrap();
    let from_file = json(&["modal", path.to_str().unwrap(), "--json"]);
    let from_preset = json(&["modal", "design3-v1", "--json"]);
    assert_eq!(from_file, from_preset);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn modal_json_has_flapping_frequency_and_sorted_modes() {
    let v = json(&["modal", "design3-v1", "--json", "--model", "paper"]);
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
    for design in ["design1", "design3-v1"] {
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
    let text = ok(&["modal", "design3-v1", "--model", "fe"]);
    assert!(text.contains("beam finite elements") && text.contains("flapping frequency"));
    let e = bad(&["modal", "design3-v1", "--model", "abaqus"]);
    assert!(
        e.contains("--model") && e.contains("prb") && e.contains("fe"),
        "{e}"
    );
}

/// A thicker ring is stiffer: the flapping frequency rises.
#[test]
fn set_overrides_a_parameter_on_every_subcommand() {
    let base = json(&["modal", "design3-v1", "--json"])["flapping_frequency_hz"]
        .as_f64()
        .unwrap();
    let stiffer = json(&[
        "modal",
        "design3-v1",
        "--json",
        "--set",
        "ring.thickness=0.0002",
    ])["flapping_frequency_hz"]
        .as_f64()
        .unwrap();
    assert!(stiffer > base * 1.05);
    let mech = json(&[
        "mechanism",
        "design2-v1",
        "--json",
        "--model",
        "paper",
        "--set",
        "actuator.mass=0.003",
    ]);
    let r1 = mech["bodies"][0]["mass"].as_f64().unwrap();
    assert!(r1 > 0.0015);
    let s = ok(&[
        "sweep",
        "design2-v1",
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
        "design2-v1",
        "--duration",
        "0.05",
        "--csv",
        "--set",
        "wings.0.ring_angle=1.0",
    ]);
    assert!(t.starts_with("time_s,"));
    assert!(
        ok(&[
            "energy",
            "design2-v1",
            "--set",
            "actuator.force_amplitude=0.2"
        ])
        .contains("imbalance")
    );
}

#[test]
fn mechanism_json_describes_bodies_joints_and_elements() {
    let v = json(&["mechanism", "design3-v1", "--json", "--model", "paper"]);
    assert_eq!(v["bodies"].as_array().unwrap().len(), 10);
    assert_eq!(v["joints"].as_array().unwrap().len(), 12);
    assert_eq!(v["coordinates"], 30);
    let joint = &v["joints"][0];
    assert!(joint["stiffness"].as_f64().unwrap() > 0.0);
    assert_eq!(joint["point"].as_array().unwrap().len(), 2);
    assert!(v["bushings"][0]["stiffness"][1][1].as_f64().unwrap() > 0.0);
    assert!(v["actuator"]["force_amplitude"].as_f64().unwrap() > 0.0);
    assert_eq!(v["dampers"].as_array().unwrap().len(), 4);
    assert!(ok(&["mechanism", "design3-v1", "--model", "paper"]).contains("R1"));
    // The default, attached-ring model: a ring node at each of the
    // actuator's 2 points, the 4 hinges and the 4 struts' ring ends, and 2
    // more that split the long arcs across the equator to 90° (their
    // clamped modes lie far above ten times the flapping frequency, so no
    // more); one arc between each pair of neighbours; a beam connector per
    // wing hinge and per strut end; no joints.
    let v = json(&["mechanism", "design3-v1", "--json"]);
    let ring = &v["ring_element"];
    assert_eq!(ring["nodes"].as_array().unwrap().len(), 12);
    assert_eq!(ring["band_hz"], 0.0);
    let flapping = json(&["modal", "design3-v1", "--json"])["flapping_frequency_hz"]
        .as_f64()
        .unwrap();
    assert!(ring["fixed_interface_hz"].as_f64().unwrap() > 10.0 * flapping);
    let arcs = ring["arcs"].as_array().unwrap();
    assert_eq!(arcs.len(), 12);
    assert_eq!(arcs[0]["mass"].as_array().unwrap().len(), 6);
    assert_eq!(arcs[0]["stiffness"].as_array().unwrap().len(), 3);
    assert_eq!(v["connectors"].as_array().unwrap().len(), 12);
    assert_eq!(v["joints"].as_array().unwrap().len(), 0);
    let e = bad(&["mechanism", "design3-v1", "--model", "fe"]);
    assert!(e.contains("model") && e.contains("export-inp"), "{e}");
}

#[test]
fn sweep_and_transient_formats() {
    let sweep = [
        "sweep",
        "design3-v1",
        "--from",
        "15",
        "--to",
        "30",
        "--points",
        "31",
    ];
    let v = json(&[&sweep[..], &["--json"]].concat());
    assert_eq!(v["points"].as_array().unwrap().len(), 31);
    let q = v["peak"]["quality_factor"].as_f64().unwrap();
    assert!(q > 1.0 && q < 20.0, "{q}");
    let text = ok(&sweep);
    assert!(text.contains("quality factor"));
    let t = json(&[
        "transient",
        "design3-v1",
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
        ok(&["transient", "design3-v1", "--duration", "0.1"])
            .contains("largest wing-root rotation")
    );
}

#[test]
fn bad_input_names_the_parameter_and_the_rule() {
    let e = bad(&["modal", "design3-v1", "--set", "ring.thickness=-0.001"]);
    assert!(
        e.contains("ring.thickness") && e.contains("positive"),
        "{e}"
    );
    let e = bad(&["modal", "design3-v1", "--set", "ring.thickness=0"]);
    assert!(e.contains("ring.thickness"), "{e}");
    let e = bad(&["modal", "design3-v1", "--set", "ring.thickness=NaN"]);
    assert!(
        e.contains("ring.thickness") && e.contains("finite number"),
        "{e}"
    );
    let e = bad(&["modal", "design3-v1", "--set", "ring.thikness=0.001"]);
    assert!(e.contains("ring.thikness") && e.contains("radius"), "{e}");
    let e = bad(&["modal", "design3-v1", "--set", "wings.9.ring_angle=1"]);
    assert!(e.contains("wings.9"), "{e}");
    let e = bad(&["modal", "design3-v1", "--set", "ring.radius"]);
    assert!(e.contains("key=value"), "{e}");
    let e = bad(&["modal", "design3-v1", "--set", "wing_hinge.length=0.04"]);
    assert!(
        e.contains("wing_hinge.length") && e.contains("shorter than wing.span"),
        "{e}"
    );
    // Design 1's wings are clamped: its hinge dimensions are not used.
    ok(&["modal", "design1", "--set", "wing_hinge.length=0.04"]);
    // A strut end on the wing's flexure would bend it sideways.
    let e = bad(&["modal", "design2", "--set", "struts.0.to.position=0.0009"]);
    assert!(
        e.contains("struts.0.to.position = 0.0009")
            && e.contains("must lie on the rigid wing, at least the flexure's length"),
        "{e}"
    );
    ok(&["modal", "design2", "--set", "struts.0.to.position=0.001"]);
    let e = bad(&["modal", "design2-v1", "--set", "struts.0.to.position=0.5"]);
    assert!(
        e.contains("struts.0.to.position") && e.contains("wing.span"),
        "{e}"
    );
    let e = bad(&["modal", "design3-v1", "--set", "wings.0.ring_angle=0.01"]);
    assert!(
        e.contains("wings.0.ring_angle") && e.contains("half"),
        "{e}"
    );
    // Two wings on one side less than a spar's diameter apart overlap.
    let e = bad(&[
        "modal",
        "design3-v1",
        "--set",
        "wings.2.ring_angle=1.0471975511965976",
    ]);
    assert!(
        e.contains("wings.2.ring_angle") && e.contains("wing 0's") && e.contains("overlap"),
        "{e}"
    );
    let e = bad(&["modal", "no-such-design"]);
    assert!(e.contains("no-such-design"), "{e}");
    let e = bad(&["sweep", "design3-v1", "--from", "30", "--to", "10"]);
    assert!(e.contains("to"), "{e}");
    let e = bad(&["transient", "design3-v1", "--duration", "-1"]);
    assert!(e.contains("duration"), "{e}");
    let e = bad(&[
        "transient",
        "design3-v1",
        "--duration",
        "100",
        "--frequency",
        "1e6",
    ]);
    assert!(e.contains("duration") && e.contains("periods"), "{e}");
    let e = bad(&["preset", "design9"]);
    assert!(e.contains("design9") && e.contains("design3-v1"), "{e}");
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
            &ok(&["preset", "design2-v1"]).replacen("\"ring\": {", "\"ring\": {\"colour\": 1,", 1),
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
    let e = bad(&["modal", "design3-v1", "--set", "wings.0.ring_angle=1e9"]);
    assert!(e.contains("wings.0.ring_angle") && e.contains("2π"), "{e}");
    let e = bad(&["modal", "design3-v1", "--set", "struts.0.from.angle=-7"]);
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
    let text = ok(&["transient", "design3-v1", "--model", "fe", "--shape", p]);
    assert!(
        text.contains("deformed shape at the largest wing-root rotation"),
        "{text}"
    );
    let csv = std::fs::read_to_string(&path).unwrap();
    let beams = json(&["modal", "design3-v1", "--json", "--model", "fe"])["beams"]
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
    let e = bad(&["transient", "design3-v1", "--shape", p]);
    assert!(e.contains("shape") && e.contains("--model fe"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// `--refine N` meshes the beam model N times finer: more beams, the
/// flapping frequency within 0.5 % (the mesh has converged); beyond 4, or
/// on the PRB model, it is refused, naming the option.
#[test]
fn the_beam_mesh_can_be_refined() {
    let coarse = json(&["modal", "design3-v1", "--json", "--model", "fe"]);
    let fine = json(&[
        "modal",
        "design3-v1",
        "--json",
        "--model",
        "fe",
        "--refine",
        "3",
    ]);
    assert!(fine["beams"].as_u64().unwrap() > 2 * coarse["beams"].as_u64().unwrap());
    let (f0, f1) = (
        coarse["flapping_frequency_hz"].as_f64().unwrap(),
        fine["flapping_frequency_hz"].as_f64().unwrap(),
    );
    assert!((f1 - f0).abs() < 5e-3 * f0, "{f0} -> {f1} Hz");
    let e = bad(&["modal", "design3-v1", "--model", "fe", "--refine", "9"]);
    assert!(e.contains("--refine"), "{e}");
    let e = bad(&["modal", "design3-v1", "--refine", "2"]);
    assert!(e.contains("refine") && e.contains("--model fe"), "{e}");
}

/// `sweep --set` sweeps the overridden design: `--set ring.thickness=0.0002`
/// gives exactly the library's `frequency_response` of Design 3 with that
/// override (every point and the peak); the stiffer ring moves the peak up
/// by more than 4 % from the unset sweep (measured 5.3 %: the flexures hold
/// most of Design 3's strain energy), to just below (within 5 %) the
/// overridden design's flapping eigenfrequency, as a damped resonance
/// peaks. `--set actuator.force_amplitude=0.6` (twice the preset's) doubles
/// every amplitude and leaves the phases, the peak frequency and its
/// quality factor as they were (the response is linear in the force).
#[test]
fn sweep_set_sweeps_the_overridden_design() {
    let range = ["--from", "15", "--to", "35", "--points", "81", "--json"];
    let sweep = |set: &[&str]| json(&[&["sweep", "design3-v1"], &range[..], set].concat());
    let thicker = sweep(&["--set", "ring.thickness=0.0002"]);
    let d = overridden("design3-v1", &[("ring.thickness", "0.0002")]);
    let lin = Linearised::new(&d).unwrap();
    let library = frequency_response(
        &lin.linear,
        &lin.modal,
        lin.force_amplitude(),
        15.0,
        35.0,
        81,
    )
    .unwrap();
    assert!(
        thicker == as_printed(&library),
        "the CLI's sweep differs from the library's"
    );
    let unset = sweep(&[]);
    let (peak, peak0) = (
        num(&thicker["peak"], "frequency_hz"),
        num(&unset["peak"], "frequency_hz"),
    );
    assert!(peak > 1.04 * peak0, "{peak0} -> {peak} Hz");
    let flapping = lin.flapping_hz().unwrap();
    assert!(
        peak < flapping && peak > 0.95 * flapping,
        "peak {peak} Hz, flapping {flapping} Hz"
    );

    let stronger = sweep(&["--set", "actuator.force_amplitude=0.6"]);
    let (a, b) = (
        unset["points"].as_array().unwrap(),
        stronger["points"].as_array().unwrap(),
    );
    assert_eq!(a.len(), b.len());
    for (p, q) in a.iter().zip(b) {
        for key in [
            "wing_root_rotation_amplitude",
            "stroke_amplitude",
            "wing_tip_amplitude",
        ] {
            assert!(
                rel(num(q, key), 2.0 * num(p, key)) < 1e-9,
                "{key}: {p} vs {q}"
            );
        }
        for key in ["wing_root_rotation_phase", "stroke_phase"] {
            assert!(
                (num(q, key) - num(p, key)).abs() < 1e-9,
                "{key}: {p} vs {q}"
            );
        }
    }
    let (p, q) = (&unset["peak"], &stronger["peak"]);
    assert!(rel(num(q, "frequency_hz"), num(p, "frequency_hz")) < 1e-9);
    assert!(rel(num(q, "quality_factor"), num(p, "quality_factor")) < 1e-9);
    assert!(rel(num(q, "amplitude"), 2.0 * num(p, "amplitude")) < 1e-9);
}

/// `transient --set` integrates the overridden design: with
/// `--set actuator.force_amplitude=0.15` its JSON is exactly the library's
/// `start_up` of Design 3 with that override; over the first 0.05 s (about
/// one period, wing-root rotation up to 16°, where the mechanism is
/// nearly linear) half the preset's force gives half the largest wing-root
/// rotation and stroke, within 2 % (measured 0.49998 and 0.505).
#[test]
fn transient_set_integrates_the_overridden_design() {
    let run = |set: &[&str]| {
        json(
            &[
                &["transient", "design3-v1", "--duration", "0.05", "--json"],
                set,
            ]
            .concat(),
        )
    };
    let half = run(&["--set", "actuator.force_amplitude=0.15"]);
    let d = overridden("design3-v1", &[("actuator.force_amplitude", "0.15")]);
    let samples: Vec<_> = start_up(&d, 0.05, None)
        .unwrap()
        .iter()
        .map(|s| {
            serde_json::json!({
                "time": s.time,
                "wing_root_rotation": s.wing_root_rotation,
                "stroke": s.stroke,
                "force": s.force,
                "energy": s.energy,
                "constraint_violation": s.constraint_violation.unwrap(),
            })
        })
        .collect();
    let library = serde_json::json!({ "samples": samples });
    assert!(
        half == as_printed(&library),
        "the CLI's transient differs from the library's"
    );
    let full = run(&[]);
    assert_eq!(
        half["samples"].as_array().unwrap().len(),
        full["samples"].as_array().unwrap().len()
    );
    for key in ["wing_root_rotation", "stroke"] {
        let ratio = largest(&half, key) / largest(&full, key);
        assert!((ratio - 0.5).abs() < 0.01, "{key}: ratio {ratio}");
    }
}

/// `energy --set` balances the overridden design: with
/// `--set actuator.force_amplitude=0.15` its JSON is exactly the library's
/// `energy_balance` of Design 3 with that override; the linear model's
/// actuator work and dissipation per cycle at half the preset's force are
/// a quarter of the unset ones (to 10⁻⁹: the linear response is
/// proportional to the force, the work to its square), at the same drive
/// frequency. At small forces (60 and 30 mN, wing-root amplitude 5° and
/// 2.7°) the nonlinear cycle's actuator work also falls to a quarter
/// within 1 % (measured 0.2504), and its wing-root amplitude to half
/// (measured 0.5003).
#[test]
fn energy_set_balances_the_overridden_design() {
    let energy = |force: Option<&str>| {
        let set = force.map(|f| format!("actuator.force_amplitude={f}"));
        let mut args = vec!["energy", "design3-v1", "--json"];
        if let Some(set) = &set {
            args.extend(["--set", set]);
        }
        json(&args)
    };
    let half = energy(Some("0.15"));
    let d = overridden("design3-v1", &[("actuator.force_amplitude", "0.15")]);
    assert!(
        half == as_printed(&energy_balance(&d).unwrap()),
        "the CLI's energy balance differs from the library's: {half}"
    );
    let full = energy(None);
    assert_eq!(num(&half, "drive_hz"), num(&full, "drive_hz"));
    for key in ["linear_actuator_work", "linear_dissipated"] {
        assert!(
            rel(num(&half, key), 0.25 * num(&full, key)) < 1e-9,
            "{key}: {} vs {}",
            num(&half, key),
            num(&full, key)
        );
    }
    let (small, smaller) = (energy(Some("0.06")), energy(Some("0.03")));
    let work = num(&smaller, "actuator_work") / num(&small, "actuator_work");
    assert!((work - 0.25).abs() < 0.0025, "work ratio {work}");
    let amplitude = num(&smaller, "wing_root_amplitude") / num(&small, "wing_root_amplitude");
    assert!(
        (amplitude - 0.5).abs() < 0.005,
        "amplitude ratio {amplitude}"
    );
}

/// `--set` reaches the beam model too. `transient --model fe --set
/// actuator.force_amplitude=0.15` is exactly the library's `fe_start_up` of
/// the overridden Design 3 on the default mesh, and over its first 0.05 s
/// half the force gives half the largest wing-root rotation and stroke
/// within 2 % (measured 0.503 and 0.497). `sweep --model fe --set
/// ring.thickness=0.0002` is exactly the library's `fe_frequency_response`
/// of the overridden design, its peak above the unset one's and just below
/// (within 5 %) the overridden beam model's flapping frequency.
#[test]
fn set_reaches_the_beam_model() {
    let run = |set: &[&str]| {
        json(
            &[
                &[
                    "transient",
                    "design3-v1",
                    "--model",
                    "fe",
                    "--duration",
                    "0.05",
                    "--json",
                ],
                set,
            ]
            .concat(),
        )
    };
    let half = run(&["--set", "actuator.force_amplitude=0.15"]);
    let d = overridden("design3-v1", &[("actuator.force_amplitude", "0.15")]);
    let fe = fe_modal_analysis(&d, MeshDensity::refined(1)).unwrap();
    let start = fe_start_up(&fe, &d, 0.05, None).unwrap();
    let library = serde_json::json!({ "model": "fe", "samples": start.samples() });
    assert!(
        half == as_printed(&library),
        "the CLI's FE transient differs from the library's"
    );
    let full = run(&[]);
    for key in ["wing_root_rotation", "stroke"] {
        let ratio = largest(&half, key) / largest(&full, key);
        assert!((ratio - 0.5).abs() < 0.01, "{key}: ratio {ratio}");
    }

    let sweep = |set: &[&str]| {
        json(
            &[
                &[
                    "sweep",
                    "design3-v1",
                    "--model",
                    "fe",
                    "--from",
                    "15",
                    "--to",
                    "35",
                    "--points",
                    "41",
                    "--json",
                ],
                set,
            ]
            .concat(),
        )
    };
    let thicker = sweep(&["--set", "ring.thickness=0.0002"]);
    let d = overridden("design3-v1", &[("ring.thickness", "0.0002")]);
    let fe = fe_modal_analysis(&d, MeshDensity::refined(1)).unwrap();
    let library = fe_frequency_response(&fe, 15.0, 35.0, 41).unwrap();
    assert!(
        thicker == as_printed(&library),
        "the CLI's FE sweep differs from the library's"
    );
    let peak = num(&thicker["peak"], "frequency_hz");
    let peak0 = num(&sweep(&[])["peak"], "frequency_hz");
    assert!(peak > 1.02 * peak0, "{peak0} -> {peak} Hz");
    let flapping = fe.flapping_frequency_hz().unwrap();
    assert!(
        peak < flapping && peak > 0.95 * flapping,
        "peak {peak} Hz, flapping {flapping} Hz"
    );
}

/// `sensitivity --json` ranks the parameters by the flapping frequency's
/// derivative and gives the library's numbers, with `--set` applied; the
/// beam model gives the frequency's derivatives only; a bad model is one
/// line.
#[test]
fn sensitivity_ranks_the_parameters() {
    let v = json(&[
        "sensitivity",
        "design3",
        "--set",
        "ring.thickness=0.00017",
        "--json",
    ]);
    let design = overridden("design3", &[("ring.thickness", "0.00017")]);
    let study =
        ringwing::analysis::sensitivity(&design, ringwing::analysis::StudyModel::Prb).unwrap();
    let rows = v["parameters"].as_array().unwrap();
    assert_eq!(rows.len(), study.rows.len());
    let flapping: Vec<f64> = rows.iter().map(|r| num(r, "flapping").abs()).collect();
    assert!(flapping.windows(2).all(|w| w[0] >= w[1]), "{flapping:?}");
    assert_eq!(rows[0]["key"], study.rows[0].parameter.key);
    assert_eq!(num(&rows[0], "flapping"), study.rows[0].flapping);
    assert_eq!(
        num(&v, "flapping_frequency_hz"),
        study.at.flapping_hz,
        "at the overridden design"
    );
    let fe = json(&["sensitivity", "ring", "--model", "fe", "--json"]);
    let rows = fe["parameters"].as_array().unwrap();
    assert!(rows.iter().all(|r| r["amplitude"].is_null()));
    assert_eq!(fe["model"], "fe");
    let err = bad(&["sensitivity", "design3", "--model", "cfd"]);
    assert!(err.contains("cfd"), "{err}");
}

/// `map --json`: every cell equals a single `modal --set` run of its two
/// values, to the bit; the amplitude map equals the library's quantities;
/// a refused cell is null with the reason kept; a bad axis or the beam
/// model's amplitude is one line naming the option.
#[test]
fn map_cells_equal_single_modal_runs() {
    let v = json(&[
        "map",
        "design3",
        "--x",
        "ring.thickness:0.00014:0.00018:3",
        "--y",
        "wing_hinge.length:0.0008:0.0012:2",
        "--json",
    ]);
    let xs = v["x"]["values"].as_array().unwrap();
    let ys = v["y"]["values"].as_array().unwrap();
    assert_eq!((xs.len(), ys.len()), (3, 2));
    for (j, y) in ys.iter().enumerate() {
        for (i, x) in xs.iter().enumerate() {
            let single = json(&[
                "modal",
                "design3",
                "--set",
                &format!("ring.thickness={x}"),
                "--set",
                &format!("wing_hinge.length={y}"),
                "--json",
            ]);
            assert_eq!(
                v["values"][j][i], single["flapping_frequency_hz"],
                "cell ({i}, {j})"
            );
        }
    }
    let amplitude = json(&[
        "map",
        "design3",
        "--x",
        "ring.thickness:0.00014:0.00018:2",
        "--y",
        "actuator.mass:0.001:0.002:2",
        "--quantity",
        "amplitude",
        "--json",
    ]);
    let design = overridden(
        "design3",
        &[("ring.thickness", "0.00018"), ("actuator.mass", "0.002")],
    );
    let q = ringwing::analysis::quantities(&design, ringwing::analysis::StudyModel::Prb).unwrap();
    assert_eq!(amplitude["values"][1][1].as_f64(), q.amplitude_rad);
    // The lift and check maps: each cell as `lift --set` and `check --set`
    // report it (the number of checks that fail).
    for (quantity, force) in [("lift", "0.054"), ("check", "0.08")] {
        let map = json(&[
            "map",
            "design3",
            "--x",
            "ring.thickness:0.00014:0.00018:2",
            "--y",
            &format!("actuator.force_amplitude:0.03:{force}:2"),
            "--quantity",
            quantity,
            "--json",
        ]);
        let set = [
            "--set",
            "ring.thickness=0.00018",
            "--set",
            &format!("actuator.force_amplitude={force}"),
            "--json",
        ];
        let single = json(&[&[quantity, "design3"], &set[..]].concat());
        let expected = match quantity {
            "lift" => single["lift"].clone(),
            _ => {
                let failing = single["checks"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .filter(|c| c["verdict"] == "fail")
                    .count();
                assert!(failing > 0, "the stronger drive overstresses a part");
                serde_json::json!(failing as f64)
            }
        };
        assert_eq!(map["values"][1][1], expected, "{quantity}");
    }
    let refused = json(&[
        "map",
        "design3",
        "--x",
        "ring.thickness:-0.0001:0.00016:2",
        "--y",
        "actuator.mass:0.001:0.002:2",
        "--json",
    ]);
    assert!(refused["values"][0][0].is_null());
    assert!(refused["values"][0][1].is_number());
    assert!(
        refused["first_refusal"]
            .as_str()
            .unwrap()
            .contains("ring.thickness")
    );
    let err = bad(&[
        "map",
        "design3",
        "--x",
        "ring.thickness:1",
        "--y",
        "ring.radius:0.01:0.02:3",
    ]);
    assert!(err.contains("x") && err.contains("KEY:FROM:TO:N"), "{err}");
    let err = bad(&[
        "map",
        "design3",
        "--x",
        "ring.thickness:0.0001:0.0002:2",
        "--y",
        "ring.radius:0.02:0.03:2",
        "--quantity",
        "amplitude",
        "--model",
        "fe",
    ]);
    assert!(err.contains("PRB"), "{err}");
}
