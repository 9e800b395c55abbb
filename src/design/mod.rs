//! The design: plain data a designer edits, saved as JSON in SI units.
//!
//! Lengths are metres, masses kilograms, forces newtons, moduli and strengths
//! pascals, densities kg/m³, angles radians, frequencies hertz (the field name
//! then ends in `_hz`). Positions on the ring are angles measured from the +x
//! axis, counter-clockwise; the actuator pushes along the y axis, so the upper
//! half of the ring (y > 0) is body R1 and the lower half is body R2.
//!
//! A [`Design`] is turned into a general mechanism by
//! [`crate::mechanism::Mechanism::from_design`], which validates it first
//! ([`Design::validate`]).

mod fragment;
mod overrides;
mod parameters;
mod presets;
mod validate;

pub use fragment::{
    MAX_FRAGMENT_BYTES, MAX_FRAGMENT_ENTRIES, PRESET_VERSION, from_fragment, to_fragment,
};
pub use parameters::{Group, Optional, PARAMETERS, Parameter, UnsetMeans, ValidRange, parameter};
pub use presets::{ARCHIVED_NAMES, PRESET_NAMES, is_named_design, preset};

use serde::{Deserialize, Serialize};

use crate::aero::QuasiSteadyWing;
use crate::error::{Error, Result};

/// The schema version this build reads and writes.
pub const SCHEMA_VERSION: u32 = 1;

/// A linear elastic material.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Material {
    /// Name for display ("spring steel").
    pub name: String,
    /// Young's modulus E, Pa.
    pub youngs_modulus: f64,
    /// Density ρ, kg/m³.
    pub density: f64,
    /// Poisson's ratio ν (dimensionless); used by the plane-strain option.
    pub poissons_ratio: f64,
    /// Allowed bending stress (yield or fatigue design limit), Pa.
    pub yield_strength: f64,
}

/// The ring: a strip of radial `thickness` and axial `width` bent into a circle.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Ring {
    /// Mean radius R, m.
    pub radius: f64,
    /// Radial strip thickness t, m.
    pub thickness: f64,
    /// Axial strip width w, m.
    pub width: f64,
    /// Strip material.
    pub material: Material,
}

/// A flexure hinge: a short thin strip modelled as a small-length flexural
/// pivot (Howell & Midha 1994).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FlexureHinge {
    /// Free length l of the flexure, m.
    pub length: f64,
    /// Thickness t (in the bending plane), m.
    pub thickness: f64,
    /// Width w (out of plane), m.
    pub width: f64,
    /// Flexure material.
    pub material: Material,
}

impl FlexureHinge {
    /// The modulus its bending uses, Pa: Young's E, or the plane-strain
    /// E/(1 − ν²) of a strip much wider than thick.
    pub fn bending_modulus(&self, plane_strain: bool) -> f64 {
        let e = self.material.youngs_modulus;
        if plane_strain {
            e / (1.0 - self.material.poissons_ratio.powi(2))
        } else {
            e
        }
    }
}

/// A round rod (wing spar, strut).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Rod {
    /// Diameter, m.
    pub diameter: f64,
    /// Rod material.
    pub material: Material,
}

/// A wing's membrane: a thin sheet spanning `span` × `chord`.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Membrane {
    /// Sheet thickness, m.
    pub thickness: f64,
    /// Sheet material.
    pub material: Material,
}

/// The wing section shared by all wings of a design.
///
/// The wing flaps in the ring's plane; its spar lies in that plane and its
/// chord stands out of it, so the membrane adds mass but no in-plane
/// moment of inertia beyond that of a line mass along the span.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Wing {
    /// Span from root (on the ring) to tip, m.
    pub span: f64,
    /// Chord, m.
    pub chord: f64,
    /// The spar along the span; its bending stiffness makes a clamped wing
    /// flexible (Design 1).
    pub spar: Rod,
    /// The membrane.
    pub membrane: Membrane,
    /// Centre of pressure as a fraction of the span from the root (0, 1].
    pub centre_of_pressure_fraction: f64,
    /// Number of rigid segments of the pseudo-rigid-body wing (1 = rigid wing).
    pub segments: u32,
}

/// How a wing's root meets the ring.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WingRoot {
    /// Through a wing flexure hinge (Designs 2, 3, 4).
    Hinged,
    /// Rigidly clamped: the wing bends as a beam (Design 1).
    Clamped,
}

/// Which way a wing points from its root at rest.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Side {
    /// Along −x.
    Left,
    /// Along +x.
    Right,
}

impl Side {
    /// The unit x component of the wing's direction at rest.
    pub fn sign(self) -> f64 {
        match self {
            Side::Left => -1.0,
            Side::Right => 1.0,
        }
    }
}

/// Where one wing sits.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WingMount {
    /// Position of the wing root on the ring, rad from +x counter-clockwise.
    pub ring_angle: f64,
    /// Direction the wing points at rest.
    pub side: Side,
    /// Hinged or clamped root.
    pub root: WingRoot,
}

/// One end of a strut.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "on", rename_all = "snake_case", deny_unknown_fields)]
pub enum StrutEnd {
    /// On the ring.
    Ring {
        /// Position on the ring, rad from +x counter-clockwise.
        angle: f64,
    },
    /// On a wing.
    Wing {
        /// Index into [`Design::wings`].
        wing: usize,
        /// Distance from the wing root along the span, m.
        position: f64,
        /// Offset perpendicular to the span, m, positive towards +y at rest.
        offset: f64,
    },
}

/// A strut: a rigid rod with a strut flexure hinge at each end.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StrutMount {
    /// First end.
    pub from: StrutEnd,
    /// Second end.
    pub to: StrutEnd,
}

/// Drive waveform of the actuator.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Waveform {
    /// The paper's force pair F(t) = F₀ sin(2π f t), pushing and pulling.
    #[default]
    Sine,
    /// A solenoid, which only pulls: F = ½ i² dL/dx with the current
    /// i = I₀ + I₁ sin(2π f t), so F(t) = −F₀ (b + sin 2πft)² / (1 + b)²
    /// with the bias b = I₀/I₁ (`Actuator::current_bias`) and F₀ the peak
    /// pull (physics.md §12).
    Pulling,
}

/// What the actuator's force is over a drive period, as a fraction of F₀:
/// its waveform and bias.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DriveSignal {
    /// The waveform.
    pub waveform: Waveform,
    /// The current's bias b = I₀/I₁ of a pulling solenoid (unused by the
    /// sine).
    pub bias: f64,
}

impl DriveSignal {
    /// F/F₀ at drive phase `phase` = 2π f t (rad), positive pushing the
    /// actuator's points apart: sin φ, or −(b + sin φ)² / (1 + b)².
    pub fn unit_force(&self, phase: f64) -> f64 {
        match self.waveform {
            Waveform::Sine => phase.sin(),
            Waveform::Pulling => {
                let b = self.bias;
                -(b + phase.sin()).powi(2) / (1.0 + b).powi(2)
            }
        }
    }

    /// The mean of F/F₀ over a period: 0, or −(b² + ½) / (1 + b)².
    pub fn mean(&self) -> f64 {
        match self.waveform {
            Waveform::Sine => 0.0,
            Waveform::Pulling => {
                let b = self.bias;
                -(b * b + 0.5) / (1.0 + b).powi(2)
            }
        }
    }

    /// The coefficient of sin φ in F/F₀ (the fundamental at the drive
    /// frequency): 1, or −2b / (1 + b)².
    pub fn fundamental(&self) -> f64 {
        match self.waveform {
            Waveform::Sine => 1.0,
            Waveform::Pulling => -2.0 * self.bias / (1.0 + self.bias).powi(2),
        }
    }

    /// The amplitude of the force's harmonic at the drive frequency for a
    /// force amplitude F₀ (N): |fundamental| F₀, what the linear analyses
    /// drive with.
    pub fn harmonic_amplitude(&self, force_amplitude: f64) -> f64 {
        force_amplitude * self.fundamental().abs()
    }

    /// The coefficient of cos 2φ in F/F₀ (the second harmonic, at twice the
    /// drive frequency): 0, or ½ / (1 + b)². No other harmonic is present.
    pub fn second_harmonic(&self) -> f64 {
        match self.waveform {
            Waveform::Sine => 0.0,
            Waveform::Pulling => 0.5 / (1.0 + self.bias).powi(2),
        }
    }
}

/// The solenoid across the ring's diameter (along y).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Actuator {
    /// Total actuator mass, kg; half is lumped on R1, half on R2.
    pub mass: f64,
    /// Force amplitude F₀ of the equal and opposite force pair (a pulling
    /// solenoid's peak pull), N.
    pub force_amplitude: f64,
    /// Drive frequency (a solenoid's current's), Hz; `null` drives at the
    /// flapping eigenfrequency.
    pub drive_frequency_hz: Option<f64>,
    /// Waveform.
    pub waveform: Waveform,
    /// A pulling solenoid's current bias b = I₀/I₁ (0: no bias, pulling at
    /// twice the current's frequency); 0 when absent.
    #[serde(default)]
    pub current_bias: f64,
}

impl Actuator {
    /// The drive's waveform and bias.
    pub fn signal(&self) -> DriveSignal {
        DriveSignal {
            waveform: self.waveform,
            bias: self.current_bias,
        }
    }
}

/// Aerodynamic loss: the paper's viscous drag at each wing's centre of
/// pressure, or the quasi-steady blade-element drag of a rectangular wing
/// (`crate::aero`). Either way the analyses report the quasi-steady lift
/// and power of the wings' steady stroke.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Aerodynamics {
    /// Viscous damping coefficient c at each wing's centre of pressure, N s/m
    /// (the drag of [`DragModel::Viscous`]).
    pub damping_coefficient: f64,
    /// Which drag acts on the wings.
    #[serde(default)]
    pub model: DragModel,
    /// The wings' angle of attack in each half-stroke, held constant (the
    /// wing's pitch is not modelled), rad; 45° when absent.
    #[serde(default = "default_angle_of_attack")]
    pub angle_of_attack: f64,
    /// Air density, kg/m³; sea level when absent.
    #[serde(default = "default_air_density")]
    pub air_density: f64,
}

fn default_angle_of_attack() -> f64 {
    std::f64::consts::FRAC_PI_4
}

fn default_air_density() -> f64 {
    crate::aero::SEA_LEVEL_AIR_DENSITY
}

/// The drag on the wings.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DragModel {
    /// The paper's viscous damper c at each wing's centre of pressure (the
    /// default, so that the paper's results stay reproducible).
    #[default]
    Viscous,
    /// Quasi-steady translational drag (Sane & Dickinson 2001): the
    /// blade-element torque k Φ̇|Φ̇| about the wing root, as a quadratic
    /// damper at the centre of pressure; the linear analyses use the
    /// equivalent viscous damping at the steady amplitude.
    QuasiSteady,
}

/// Modelling choices that are not geometry.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelOptions {
    /// Use the plane-strain modulus E/(1 − ν²) for flexure hinges (more
    /// accurate for wide strips, w ≳ 10 t).
    pub plane_strain_hinges: bool,
    /// Which pseudo-rigid-body model the design is analysed with.
    #[serde(default)]
    pub prb_model: PrbModel,
    /// How the attached-ring PRB model represents a flexure hinge.
    #[serde(default)]
    pub flexures: FlexureModel,
}

/// The pseudo-rigid-body model of a design (docs/model.md §4 and §12).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PrbModel {
    /// The ring as a linear super-element with a node at every point where
    /// something attaches to it, riding in floating frames; flexures as
    /// beam connectors or pins at their middles (the default).
    #[default]
    Attached,
    /// The paper's model (§4.5): two rigid ring halves joined by the ring's
    /// stiffness, flexures as pins at the ring points (the model the
    /// presets' strut levers were tuned in, to Table 1).
    TwoHalves,
}

/// How the attached-ring PRB model represents a flexure hinge.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FlexureModel {
    /// A massless co-rotational beam between the two bodies it joins: the
    /// pivot floats under end loads.
    #[default]
    Beam,
    /// Howell's small-length flexural pivot: a pin with K = EI/l at the
    /// flexure's middle.
    Pin,
}

/// A complete ring-resonator design.
///
/// `Design::default()` is an empty placeholder (schema 0, every size zero,
/// no wings) that validation refuses; the designs to start from are the
/// presets ([`preset`]).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Design {
    /// Must equal [`SCHEMA_VERSION`].
    pub schema_version: u32,
    /// Short name.
    pub name: String,
    /// Where the design comes from and how its dimensions were chosen.
    pub description: String,
    /// The ring.
    pub ring: Ring,
    /// The flexure between each hinged wing and the ring.
    pub wing_hinge: FlexureHinge,
    /// The flexure at each end of each strut.
    pub strut_hinge: FlexureHinge,
    /// The wing section shared by all wings.
    pub wing: Wing,
    /// The strut section shared by all struts.
    pub strut: Rod,
    /// Where each wing sits.
    pub wings: Vec<WingMount>,
    /// Where each strut runs.
    pub struts: Vec<StrutMount>,
    /// The actuator.
    pub actuator: Actuator,
    /// Aerodynamic damping.
    pub aerodynamics: Aerodynamics,
    /// The laboratory suspension the design hangs from on the test bench;
    /// none (free flight) when absent.
    #[serde(default)]
    pub suspension: Suspension,
    /// Modelling options.
    pub options: ModelOptions,
}

/// A test rig: at each of its points on the ring, a spring to the ground
/// (the same stiffness along x and y) and a lumped mass, for the lead
/// wires and fixtures of a laboratory suspension (the paper's test rig).
/// With no stiffness and no mass the design flies free, with its three
/// rigid modes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Suspension {
    /// Stiffness of each point's spring to the ground, N/m.
    pub stiffness: f64,
    /// Mass lumped at each point, kg.
    pub mass: f64,
    /// Where the points are on the ring, rad from +x; the actuator's two
    /// points (±90°, where its lead wires leave) when absent.
    #[serde(default = "actuator_points")]
    pub points: Vec<f64>,
}

fn actuator_points() -> Vec<f64> {
    vec![std::f64::consts::FRAC_PI_2, -std::f64::consts::FRAC_PI_2]
}

impl Default for Suspension {
    fn default() -> Self {
        Suspension {
            stiffness: 0.0,
            mass: 0.0,
            points: actuator_points(),
        }
    }
}

impl Suspension {
    /// Whether the design hangs from a rig (a stiffness or a mass at some
    /// point) rather than flying free.
    pub fn is_present(&self) -> bool {
        (self.stiffness > 0.0 || self.mass > 0.0) && !self.points.is_empty()
    }

    /// The points where the rig holds the ring, rad (none in free flight).
    pub fn held_points(&self) -> &[f64] {
        if self.is_present() { &self.points } else { &[] }
    }
}

/// One value in which two designs differ: its dotted key as in the
/// design's JSON (`ring.thickness`, `wings.0.ring_angle`) and its value in
/// each, SI as stored (`None` where one design has no such entry: a wing
/// the other lacks).
#[derive(Debug, Clone, PartialEq)]
pub struct Difference {
    /// The dotted key.
    pub key: String,
    /// The value in the first design.
    pub first: Option<serde_json::Value>,
    /// The value in the second design.
    pub second: Option<serde_json::Value>,
}

/// Every value in which `first` and `second` differ, in the order of the
/// design's JSON: what an edit changed, or how a design differs from a
/// pinned reference. Numbers within 10⁻¹² relative count as equal (a value
/// typed back to what it was); an entry only one design has (a wing the
/// other lacks) is listed leaf by leaf against none. (A link's fragment
/// needs something else: the keys that rebuild a design exactly, an array
/// whose length changed given whole; see `fragment::to_fragment`.)
pub fn differences(first: &Design, second: &Design) -> Vec<Difference> {
    use serde_json::Value;
    /// An object's or array's entries by key, in order; `None` for a leaf.
    fn entries(v: &Value) -> Option<Vec<(String, &Value)>> {
        match v {
            Value::Object(m) => Some(m.iter().map(|(k, v)| (k.clone(), v)).collect()),
            Value::Array(a) => Some(
                a.iter()
                    .enumerate()
                    .map(|(i, v)| (i.to_string(), v))
                    .collect(),
            ),
            _ => None,
        }
    }
    /// The entry at `k` in `list`.
    fn find<'v>(list: &[(String, &'v Value)], k: &str) -> Option<&'v Value> {
        list.iter().find(|(j, _)| j == k).map(|&(_, v)| v)
    }
    fn walk(key: &str, a: Option<&Value>, b: Option<&Value>, out: &mut Vec<Difference>) {
        let (ea, eb) = (a.and_then(entries), b.and_then(entries));
        let branches = (ea.is_some() || a.is_none()) && (eb.is_some() || b.is_none());
        if branches {
            let (ea, eb) = (ea.unwrap_or_default(), eb.unwrap_or_default());
            let join = |k: &str| {
                if key.is_empty() {
                    k.to_owned()
                } else {
                    format!("{key}.{k}")
                }
            };
            for (k, v) in &ea {
                walk(&join(k), Some(v), find(&eb, k), out);
            }
            for (k, v) in eb.iter().filter(|(k, _)| find(&ea, k).is_none()) {
                walk(&join(k), None, Some(v), out);
            }
            return;
        }
        let same = match (a, b) {
            (Some(Value::Number(x)), Some(Value::Number(y))) => {
                let (x, y) = (
                    x.as_f64().unwrap_or(f64::NAN),
                    y.as_f64().unwrap_or(f64::NAN),
                );
                (x - y).abs() <= 1e-12 * x.abs().max(y.abs())
            }
            _ => a == b,
        };
        if !same {
            out.push(Difference {
                key: key.to_owned(),
                first: a.cloned(),
                second: b.cloned(),
            });
        }
    }
    let (a, b) = (serde_json::to_value(first), serde_json::to_value(second));
    let mut out = Vec::new();
    if let (Ok(a), Ok(b)) = (a, b) {
        walk("", Some(&a), Some(&b), &mut out);
    }
    out
}

impl Design {
    /// The quasi-steady aerodynamics of the design's rectangular wing
    /// (`wing.span` × `wing.chord` from its ring point) at its angle of
    /// attack.
    pub fn quasi_steady_wing(&self) -> QuasiSteadyWing {
        let aero = &self.aerodynamics;
        QuasiSteadyWing::rectangular(
            self.wing.span,
            self.wing.chord,
            aero.angle_of_attack,
            aero.air_density,
        )
    }

    /// A wing's drag damper at `cp` (m from its ring point along the span):
    /// (viscous c in N s/m, quadratic κ in N s²/m²). The paper's viscous
    /// drag is the design's c; the quasi-steady drag of a rectangular wing
    /// turning about its ring point is κ = ½ ρ C_D I₃ / r_cp³, so that the
    /// damper's torque about the root is the blade element's k Φ̇|Φ̇|.
    pub fn wing_drag(&self, cp: f64) -> (f64, f64) {
        let aero = &self.aerodynamics;
        match aero.model {
            DragModel::Viscous => (aero.damping_coefficient, 0.0),
            DragModel::QuasiSteady => (0.0, self.quasi_steady_wing().point_drag_coefficient(cp)),
        }
    }

    /// Parses and validates a design document. `source_name` names the origin
    /// (a file path) in error messages.
    pub fn from_json(text: &str, source_name: &str) -> Result<Design> {
        let value: serde_json::Value =
            serde_json::from_str(text).map_err(|e| Error::Malformed {
                source_name: source_name.to_owned(),
                message: format!("not valid JSON: {e}"),
            })?;
        let version = value.get("schema_version").and_then(|v| v.as_u64());
        if version != Some(u64::from(SCHEMA_VERSION)) {
            return Err(Error::Malformed {
                source_name: source_name.to_owned(),
                message: format!(
                    "schema_version must be {SCHEMA_VERSION} (found {})",
                    value
                        .get("schema_version")
                        .map_or("nothing".to_owned(), |v| v.to_string())
                ),
            });
        }
        let design: Design = serde_json::from_value(value).map_err(|e| Error::Malformed {
            source_name: source_name.to_owned(),
            message: e.to_string(),
        })?;
        design.validate()?;
        Ok(design)
    }

    /// The design as pretty-printed JSON.
    pub fn to_json(&self) -> String {
        // A Design holds only strings, numbers, booleans, options and vectors:
        // serialisation cannot fail. Fall back to an empty object regardless.
        serde_json::to_string_pretty(self).unwrap_or_else(|_| "{}".to_owned())
    }

    /// Returns a copy with the parameter at dotted `key` set to `value`
    /// (parsed as JSON where possible, else taken as a string), validated.
    ///
    /// Keys follow the JSON document: `ring.thickness`,
    /// `ring.material.youngs_modulus`, `wings.0.ring_angle`,
    /// `struts.1.to.position`.
    pub fn with_override(&self, key: &str, value: &str) -> Result<Design> {
        overrides::apply_all(self, &[(key, value)])
    }

    /// This design with every (dotted key, value text) pair set in order and
    /// validated once at the end, so that keys that only make sense together
    /// may come in any order.
    pub fn with_overrides(&self, pairs: &[(&str, &str)]) -> Result<Design> {
        overrides::apply_all(self, pairs)
    }

    /// [`Design::with_overrides`] for numbers (SI), each set as its text
    /// would be (`value.to_string()` reads back as the same number) and
    /// refused as it would be, without writing the numbers out: what a
    /// study that sets many numbers in many designs asks.
    pub fn with_numbers(&self, values: &[(&str, f64)]) -> Result<Design> {
        overrides::apply_numbers(self, values)
    }

    /// The number at dotted `key` (as [`Design::with_override`] names it),
    /// SI; `None` for an optional number left unset. Fails naming the key
    /// when it is unknown or holds no number.
    pub fn number_at(&self, key: &str) -> Result<Option<f64>> {
        overrides::number_at(self, key)
    }

    /// Checks every rule a design must satisfy, reporting the first broken one.
    pub fn validate(&self) -> Result<()> {
        validate::validate(self)
    }

    /// World position (m) of the point at `angle` (rad) on the ring's mean line.
    pub fn ring_point(&self, angle: f64) -> [f64; 2] {
        [
            self.ring.radius * angle.cos(),
            self.ring.radius * angle.sin(),
        ]
    }

    /// World position (m) of a wing's root at rest.
    pub fn wing_root(&self, wing: usize) -> Option<[f64; 2]> {
        self.wings.get(wing).map(|w| self.ring_point(w.ring_angle))
    }

    /// World position (m) of a strut end at rest.
    pub fn strut_end_point(&self, end: &StrutEnd) -> Option<[f64; 2]> {
        match *end {
            StrutEnd::Ring { angle } => Some(self.ring_point(angle)),
            StrutEnd::Wing {
                wing,
                position,
                offset,
            } => {
                let mount = self.wings.get(wing)?;
                let root = self.ring_point(mount.ring_angle);
                Some([root[0] + mount.side.sign() * position, root[1] + offset])
            }
        }
    }
}
