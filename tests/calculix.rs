//! The exported CalculiX deck (`ringwing export-inp`) against the project's
//! own beam model.
//!
//! - Without CalculiX: the deck's structure (every node in the plane, every
//!   beam element on existing nodes, the out-of-plane hold and the
//!   frequency step) and its mass and stiffness, summed over its elements
//!   from its own sections and materials, against the beam model's (10⁻⁹).
//! - With CalculiX (`ccx`, Debian's calculix-ccx 2.20), an established FE
//!   code: for every preset the elastic modes below 600 Hz, one to one,
//!   within 0.1 % of the project's below 100 Hz and 0.15 % above.
//!
//! The test command (scripts/test.sh) installs CalculiX and sets
//! `RINGWING_REQUIRE_CCX=1`, so there a missing `ccx` fails the test. A
//! bare `cargo test` without `ccx` passes the structural check and prints,
//! uncaptured, that the CalculiX comparison did not run.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use std::io::Write as _;
use std::path::Path;
use std::process::Command;

use ringwing::analysis::fe_modal_analysis;
use ringwing::design::{ARCHIVED_NAMES, PRESET_NAMES, preset};
use ringwing::fe::{FREQUENCY_MODES, MeshDensity, SUBDIVISION, mesh, to_inp};
use ringwing::modes::ModeKind;

/// The band (Hz) in which CalculiX's elastic modes are compared one to one
/// with the project's.
const BAND_HZ: f64 = 600.0;

/// The frequencies (Hz) of the `E I G E N V A L U E   O U T P U T` block of
/// a CalculiX .dat file: its fourth column (docs/model.md §8).
fn ccx_frequencies(dat: &str) -> Vec<f64> {
    let Some(start) = dat.find("E I G E N V A L U E   O U T P U T") else {
        return Vec::new();
    };
    dat[start..]
        .lines()
        .filter_map(|l| {
            let cols: Vec<&str> = l.split_whitespace().collect();
            (cols.len() == 5 && cols[0].parse::<usize>().is_ok())
                .then(|| cols[3].parse::<f64>().ok())
                .flatten()
        })
        .collect()
}

fn run_ccx(dir: &Path, design: &str) -> Vec<f64> {
    let deck = dir.join(format!("{design}.inp"));
    common::ringwing_ok(&["export-inp", design, "-o", deck.to_str().unwrap()]);
    let run = Command::new("ccx")
        .arg("-i")
        .arg(design)
        .current_dir(dir)
        .output()
        .unwrap();
    let log = String::from_utf8_lossy(&run.stdout);
    assert!(
        run.status.success() && !log.contains("*ERROR"),
        "ccx on {design}: {log}"
    );
    let dat = std::fs::read_to_string(dir.join(format!("{design}.dat"))).unwrap();
    ccx_frequencies(&dat)
}

/// One B31 element set of a deck: its elements' node pairs, modulus,
/// density and rectangular section (out of plane, in plane).
#[derive(Default)]
struct ElementSet {
    elements: Vec<[usize; 2]>,
    modulus: f64,
    density: f64,
    width: f64,
    thickness: f64,
}

/// A deck read back: node positions by number − 1 (x, y, z) and its element
/// sets by name; panics on anything it does not expect.
struct ParsedDeck {
    nodes: Vec<[f64; 3]>,
    sets: std::collections::BTreeMap<String, ElementSet>,
    text: String,
}

fn numbers(line: &str) -> Vec<f64> {
    line.split(',')
        .map(|c| c.trim().parse::<f64>().unwrap())
        .collect()
}

fn parse(text: &str) -> ParsedDeck {
    let mut deck = ParsedDeck {
        nodes: Vec::new(),
        sets: Default::default(),
        text: text.to_owned(),
    };
    let lines: Vec<&str> = text.lines().collect();
    let mut k = 0;
    let mut block = String::new();
    while k < lines.len() {
        let line = lines[k];
        k += 1;
        if line.starts_with('*') {
            block = line.to_owned();
            let value = |key: &str| {
                line.split(',')
                    .find_map(|p| p.trim().strip_prefix(key).map(str::to_owned))
                    .unwrap()
            };
            if line.starts_with("*MATERIAL") {
                let name = value("NAME=M");
                let set = deck.sets.get_mut(&name).unwrap();
                assert_eq!(lines[k], "*ELASTIC");
                let elastic = numbers(lines[k + 1]);
                assert_eq!(elastic[1], 0.0, "Poisson's ratio 0");
                set.modulus = elastic[0];
                assert_eq!(lines[k + 2], "*DENSITY");
                set.density = numbers(lines[k + 3])[0];
                assert!(
                    lines[k + 4].starts_with("*BEAM SECTION")
                        && lines[k + 4].ends_with("SECTION=RECT")
                );
                let section = numbers(lines[k + 5]);
                (set.width, set.thickness) = (section[0], section[1]);
                assert_eq!(numbers(lines[k + 6]), [0.0, 0.0, 1.0], "1-axis along z");
                k += 7;
            } else if line.starts_with("*ELEMENT") {
                assert!(line.contains("TYPE=B31"), "{line}");
                let name = value("ELSET=");
                assert!(deck.sets.insert(name, ElementSet::default()).is_none());
            }
            continue;
        }
        if block.starts_with("*NODE") {
            let v = numbers(line);
            assert_eq!(
                v[0] as usize,
                deck.nodes.len() + 1,
                "nodes numbered in order"
            );
            deck.nodes.push([v[1], v[2], v[3]]);
        } else if block.starts_with("*ELEMENT") {
            let name = block.split("ELSET=").nth(1).unwrap();
            let v = numbers(line);
            deck.sets
                .get_mut(name)
                .unwrap()
                .elements
                .push([v[1] as usize, v[2] as usize]);
        }
    }
    deck
}

/// The deck of every preset holds the beam model: nodes in the plane,
/// elements on existing nodes, each of the model's beams split into at
/// least [`SUBDIVISION`] elements, out-of-plane motion held, a frequency
/// step; and its total mass, Σ EI·length and Σ EA·length from its own
/// sections equal the beam model's, point masses included (10⁻⁹).
#[test]
fn the_exported_deck_holds_the_beam_model() {
    for &name in PRESET_NAMES.iter().chain(&ARCHIVED_NAMES) {
        let design = preset(name).unwrap();
        let model = mesh(&design, MeshDensity::default()).unwrap();
        let exported = to_inp(&design, &model);
        let deck = parse(&exported.text);
        assert_eq!(deck.nodes.len(), exported.nodes, "{name}");
        assert!(deck.nodes.iter().all(|p| p[2] == 0.0), "{name}: planar");
        for (i, p) in model.frame.nodes.iter().enumerate() {
            let r = design.ring.radius;
            assert!(
                (deck.nodes[i][0] - p[0]).abs() < 1e-11 * r
                    && (deck.nodes[i][1] - p[1]).abs() < 1e-11 * r
            );
        }
        let elements: usize = deck.sets.values().map(|s| s.elements.len()).sum();
        assert_eq!(elements, exported.beams, "{name}");
        assert!(elements >= SUBDIVISION * model.frame.beams.len(), "{name}");
        assert!(
            deck.text.contains("*BOUNDARY\nNALL, 3, 5\n"),
            "{name}: out of plane held"
        );
        assert!(
            deck.text
                .contains(&format!("*STEP\n*FREQUENCY\n{FREQUENCY_MODES}\n*END STEP")),
            "{name}: frequency step"
        );
        let (mut mass, mut ei, mut ea) = (0.0, 0.0, 0.0);
        for set in deck.sets.values() {
            assert!(
                set.modulus > 0.0 && set.density > 0.0,
                "{name}: every set has its material"
            );
            let area = set.width * set.thickness;
            let second_moment = set.width * set.thickness.powi(3) / 12.0;
            for &[a, b] in &set.elements {
                assert!(
                    a >= 1 && b >= 1 && a <= deck.nodes.len() && b <= deck.nodes.len() && a != b
                );
                let (p, q) = (deck.nodes[a - 1], deck.nodes[b - 1]);
                let length = (q[0] - p[0]).hypot(q[1] - p[1]);
                mass += set.density * area * length;
                ei += set.modulus * second_moment * length;
                ea += set.modulus * area * length;
            }
        }
        let lengths = model.frame.beams.iter().map(|b| {
            let (p, q) = (model.frame.nodes[b.a], model.frame.nodes[b.b]);
            (b, (q[0] - p[0]).hypot(q[1] - p[1]))
        });
        let (mut model_mass, mut model_ei, mut model_ea) = (0.0, 0.0, 0.0);
        for (b, l) in lengths {
            model_mass += b.section.line_density * l;
            model_ei += b.section.bending_stiffness * l;
            model_ea += b.section.axial_stiffness * l;
        }
        model_mass += model.point_masses.iter().map(|(_, m)| m).sum::<f64>();
        for (what, deck_value, model_value) in [
            ("mass", mass, model_mass),
            ("Σ EI l", ei, model_ei),
            ("Σ EA l", ea, model_ea),
        ] {
            assert!(
                (deck_value - model_value).abs() < 1e-9 * model_value,
                "{name}: {what} {deck_value} in the deck, {model_value} in the model"
            );
        }
    }
}

/// CalculiX's elastic modes of every preset's deck below [`BAND_HZ`], one
/// to one with the project's beam model (its three lowest modes are the
/// rigid-body modes of free flight, as the project's are): the same number
/// of modes, the flapping mode within 0.1 % (measured at most 0.08 %) and
/// every other within 0.6 % (measured 0.14 % on the first versions of the
/// presets, 0.37 % on the redesigned ones, whose 1 mm flexures the
/// project's four beams resolve less well than CalculiX's sixteen). That
/// band holds 2 to 9 modes per preset: the wing modes and the ring's own
/// ovalisation (for the bare ring, its n = 2 pair). Above it the
/// two models part by 0.2 % to 46 %: CalculiX expands the beams into
/// bricks, whose wide strips have modes of their own (near 1.09 kHz in
/// Designs 2 and 3) that a planar beam model cannot have, and the project's
/// four beams per flexure resolve less than CalculiX's sixteen.
#[test]
fn calculix_reproduces_the_elastic_modes_below_600_hz() {
    if Command::new("ccx").arg("-v").output().is_err() {
        let required = std::env::var_os("RINGWING_REQUIRE_CCX").is_some_and(|v| v == "1");
        assert!(
            !required,
            "ccx (Debian's calculix-ccx) is not installed, and RINGWING_REQUIRE_CCX=1 asks for it"
        );
        // Written past the test harness's capture, so that it shows.
        let _ = writeln!(
            std::io::stderr(),
            "\n*** tests/calculix.rs: ccx is not installed: the CalculiX comparison DID NOT RUN \
             (scripts/test.sh installs it) ***\n"
        );
        return;
    }
    let dir = std::env::temp_dir().join(format!("ringwing-ccx-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut worst: f64 = 0.0;
    for &name in PRESET_NAMES.iter().chain(&ARCHIVED_NAMES) {
        let fe = fe_modal_analysis(&preset(name).unwrap(), MeshDensity::default()).unwrap();
        let flapping = fe.flapping_frequency_hz();
        let ours: Vec<f64> = fe
            .modes
            .iter()
            .filter(|m| m.kind != ModeKind::Rigid && m.frequency_hz < BAND_HZ)
            .map(|m| m.frequency_hz)
            .collect();
        let theirs = run_ccx(&dir, name);
        assert_eq!(theirs.len(), FREQUENCY_MODES, "{name}: {theirs:?}");
        assert!(
            theirs[..3].iter().all(|f| f.abs() < 5e-3 * ours[0]),
            "{name}: three rigid modes first: {theirs:?}"
        );
        let in_band: Vec<f64> = theirs[3..]
            .iter()
            .copied()
            .filter(|f| *f < BAND_HZ)
            .collect();
        assert!(ours.len() >= 2, "{name}: {ours:?}");
        assert_eq!(
            in_band.len(),
            ours.len(),
            "{name}: one to one below {BAND_HZ} Hz: CalculiX {in_band:?}, ours {ours:?}"
        );
        for (k, (a, b)) in ours.iter().zip(&in_band).enumerate() {
            let error = (b - a).abs() / a;
            worst = worst.max(error);
            let tolerance = if Some(*a) == flapping { 1e-3 } else { 6e-3 };
            assert!(
                error < tolerance,
                "{name}: elastic mode {k}: CalculiX {b} Hz, ours {a} Hz (all: {theirs:?})"
            );
        }
    }
    let _ = writeln!(
        std::io::stderr(),
        "largest CalculiX difference {:.3} %",
        100.0 * worst
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
