//! The editable numeric parameters as one table: key, group, label,
//! tooltip, display unit and the rule each must satisfy.
//!
//! The parameter panel of the app draws [`PARAMETERS`] group by group, in
//! this order; `--set` names a parameter's unit and rule from it where a key
//! goes below a parameter. A new numeric parameter gets its field in
//! `design/mod.rs`, its rule in `validate.rs` and its row here.
//!
//! Values are SI (the field's own unit, [`Parameter::si_unit`]); the display
//! value is [`Parameter::scale`] × SI, in [`Parameter::unit`].
//!
//! # Accessors
//!
//! Each row reads and writes its field through plain function pointers
//! ([`Parameter::get`], [`Parameter::set`]) rather than through the dotted-key
//! overrides of `--set` (`overrides.rs`, which go through the design's JSON
//! tree): the panel reads every value every frame and writes one on every
//! frame of a drag, and a typed accessor cannot name a field that does not
//! exist. That the key and the accessors name the same field is checked by
//! `tests/parameters.rs` against the JSON tree the overrides use.
//!
//! # Rules
//!
//! [`validate.rs`](super::Design::validate) stays the authority on what a
//! design may be. A row's [`ValidRange`] holds the bounds that hold whatever the
//! other parameters are; its rule text also states those that depend on
//! other parameters (a flexure thinner than it is long), which only
//! validation checks.

use super::Design;

/// The panel's groups, in the order they are shown.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Group {
    /// The ring: its strip and material.
    Ring,
    /// The wing-root and strut-end flexure hinges.
    Hinges,
    /// The wing section shared by all wings.
    Wings,
    /// The strut section shared by all struts.
    Struts,
    /// The actuator's mass and drive.
    Actuator,
    /// The aerodynamic drag.
    Aerodynamics,
    /// The laboratory suspension.
    TestRig,
}

impl Group {
    /// Every group, in display order.
    pub const ALL: [Group; 7] = [
        Group::Ring,
        Group::Hinges,
        Group::Wings,
        Group::Struts,
        Group::Actuator,
        Group::Aerodynamics,
        Group::TestRig,
    ];

    /// The group's heading.
    pub fn title(self) -> &'static str {
        match self {
            Group::Ring => "Ring",
            Group::Hinges => "Hinges",
            Group::Wings => "Wings",
            Group::Struts => "Struts",
            Group::Actuator => "Actuator",
            Group::Aerodynamics => "Aerodynamics",
            Group::TestRig => "Test rig",
        }
    }

    /// The group's parameters, in display order.
    pub fn parameters(self) -> impl Iterator<Item = &'static Parameter> {
        PARAMETERS.iter().filter(move |p| p.group == self)
    }
}

/// The bounds of a parameter's valid values, SI, and the rule in words.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ValidRange {
    /// Lower bound (`f64::NEG_INFINITY`: none).
    pub min: f64,
    /// Whether `min` itself is allowed.
    pub min_inclusive: bool,
    /// Upper bound (`f64::INFINITY`: none).
    pub max: f64,
    /// Whether `max` itself is allowed.
    pub max_inclusive: bool,
    /// The whole rule in words, including the parts that depend on other
    /// parameters and are left to validation.
    pub rule: &'static str,
}

impl ValidRange {
    /// Values > 0.
    const fn positive(rule: &'static str) -> ValidRange {
        ValidRange {
            min: 0.0,
            min_inclusive: false,
            max: f64::INFINITY,
            max_inclusive: false,
            rule,
        }
    }

    /// Values ≥ 0.
    const fn non_negative(rule: &'static str) -> ValidRange {
        ValidRange {
            min_inclusive: true,
            ..ValidRange::positive(rule)
        }
    }

    /// Whether `value` (SI) is finite and within the bounds. A value inside
    /// may still break a rule that depends on other parameters.
    pub fn contains(&self, value: f64) -> bool {
        let above = if self.min_inclusive {
            value >= self.min
        } else {
            value > self.min
        };
        let below = if self.max_inclusive {
            value <= self.max
        } else {
            value < self.max
        };
        value.is_finite() && above && below
    }
}

/// What an optional parameter (`null` in JSON) stands for while unset.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum UnsetMeans {
    /// The solved flapping eigenfrequency, Hz.
    FlappingFrequency,
}

/// How an optional parameter is unset: the panel shows a checkbox, ticked
/// while it is unset, before the parameter's row (shown only while set).
#[derive(Debug, Clone, Copy)]
pub struct Optional {
    /// The checkbox's label.
    pub label: &'static str,
    /// The checkbox's tooltip.
    pub tooltip: &'static str,
    /// What the unset parameter stands for; unticking the box starts the
    /// parameter there.
    pub means: UnsetMeans,
    /// Unsets the parameter.
    pub clear: fn(&mut Design),
}

/// One editable numeric parameter.
#[derive(Debug, Clone, Copy)]
pub struct Parameter {
    /// The dotted `--set` key, as in the design's JSON (`ring.thickness`).
    pub key: &'static str,
    /// The panel group it is shown in.
    pub group: Group,
    /// The panel's label.
    pub label: &'static str,
    /// The panel's tooltip.
    pub tooltip: &'static str,
    /// The unit of the stored value, as README's key table writes it
    /// (`m`, `Pa`); empty for a pure number.
    pub si_unit: &'static str,
    /// The display unit (`mm`).
    pub unit: &'static str,
    /// Display value = `scale` × SI value.
    pub scale: f64,
    /// Valid values, SI.
    pub range: ValidRange,
    /// The value, SI; `None` while an optional parameter is unset.
    pub get: fn(&Design) -> Option<f64>,
    /// Sets the value, SI (an optional parameter becomes set).
    pub set: fn(&mut Design, f64),
    /// For a parameter the design may leave unset: how.
    pub optional: Option<Optional>,
}

/// The parameter at dotted `key`, if it is one of [`PARAMETERS`].
pub fn parameter(key: &str) -> Option<&'static Parameter> {
    PARAMETERS.iter().find(|p| p.key == key)
}

/// A required parameter's row, its accessors made from the one field path
/// (so that `get` and `set` cannot name different fields).
macro_rules! row {
    (
        key: $key:literal,
        group: $group:ident,
        label: $label:literal,
        tooltip: $tooltip:literal,
        si_unit: $si_unit:literal,
        unit: $unit:literal,
        scale: $scale:expr,
        range: $range:expr,
        field: $($field:ident).+ $(,)?
    ) => {
        Parameter {
            key: $key,
            group: Group::$group,
            label: $label,
            tooltip: $tooltip,
            si_unit: $si_unit,
            unit: $unit,
            scale: $scale,
            range: $range,
            get: |d| Some(d.$($field).+),
            set: |d, v| d.$($field).+ = v,
            optional: None,
        }
    };
}

/// Every numeric parameter the panel edits, in display order within each
/// group.
pub static PARAMETERS: &[Parameter] = &[
    // Ring
    row! {
        key: "ring.radius",
        group: Ring,
        label: "radius",
        tooltip: "Mean ring radius R",
        si_unit: "m",
        unit: "mm",
        scale: 1e3,
        range: ValidRange::positive("> 0"),
        field: ring.radius,
    },
    row! {
        key: "ring.thickness",
        group: Ring,
        label: "thickness",
        tooltip: "Radial strip thickness t",
        si_unit: "m",
        unit: "µm",
        scale: 1e6,
        range: ValidRange::positive("> 0, at most ring.radius / 5 (thin-ring theory)"),
        field: ring.thickness,
    },
    row! {
        key: "ring.width",
        group: Ring,
        label: "width",
        tooltip: "Axial strip width w",
        si_unit: "m",
        unit: "mm",
        scale: 1e3,
        range: ValidRange::positive("> 0"),
        field: ring.width,
    },
    row! {
        key: "ring.material.youngs_modulus",
        group: Ring,
        label: "Young's modulus",
        tooltip: "Ring material's E",
        si_unit: "Pa",
        unit: "GPa",
        scale: 1e-9,
        range: ValidRange::positive("> 0"),
        field: ring.material.youngs_modulus,
    },
    row! {
        key: "ring.material.density",
        group: Ring,
        label: "density",
        tooltip: "Ring material's density",
        si_unit: "kg/m³",
        unit: "kg/m³",
        scale: 1.0,
        range: ValidRange::positive("> 0"),
        field: ring.material.density,
    },
    // Hinges
    row! {
        key: "wing_hinge.length",
        group: Hinges,
        label: "wing hinge length",
        tooltip: "Free length of the flexure at each wing root",
        si_unit: "m",
        unit: "mm",
        scale: 1e3,
        range: ValidRange::positive(
            "> 0, longer than wing_hinge.thickness, and with a hinged wing shorter than wing.span"
        ),
        field: wing_hinge.length,
    },
    row! {
        key: "wing_hinge.thickness",
        group: Hinges,
        label: "wing hinge thickness",
        tooltip: "Thickness of the wing-root flexure",
        si_unit: "m",
        unit: "µm",
        scale: 1e6,
        range: ValidRange::positive("> 0, smaller than wing_hinge.length"),
        field: wing_hinge.thickness,
    },
    row! {
        key: "wing_hinge.width",
        group: Hinges,
        label: "wing hinge width",
        tooltip: "Width of the wing-root flexure",
        si_unit: "m",
        unit: "mm",
        scale: 1e3,
        range: ValidRange::positive("> 0"),
        field: wing_hinge.width,
    },
    row! {
        key: "strut_hinge.length",
        group: Hinges,
        label: "strut hinge length",
        tooltip: "Free length of the flexure at each strut end",
        si_unit: "m",
        unit: "mm",
        scale: 1e3,
        range: ValidRange::positive(
            "> 0, longer than strut_hinge.thickness, and each strut longer than twice it"
        ),
        field: strut_hinge.length,
    },
    row! {
        key: "strut_hinge.thickness",
        group: Hinges,
        label: "strut hinge thickness",
        tooltip: "Thickness of the strut-end flexures",
        si_unit: "m",
        unit: "µm",
        scale: 1e6,
        range: ValidRange::positive("> 0, smaller than strut_hinge.length"),
        field: strut_hinge.thickness,
    },
    row! {
        key: "strut_hinge.width",
        group: Hinges,
        label: "strut hinge width",
        tooltip: "Width of the strut-end flexures",
        si_unit: "m",
        unit: "mm",
        scale: 1e3,
        range: ValidRange::positive("> 0"),
        field: strut_hinge.width,
    },
    // Wings
    row! {
        key: "wing.span",
        group: Wings,
        label: "span",
        tooltip: "Root to tip",
        si_unit: "m",
        unit: "mm",
        scale: 1e3,
        range: ValidRange::positive(
            "> 0, with a hinged wing longer than wing_hinge.length, and at least every strut's \
             wing-end position and offset"
        ),
        field: wing.span,
    },
    row! {
        key: "wing.chord",
        group: Wings,
        label: "chord",
        tooltip: "Membrane chord (its mass)",
        si_unit: "m",
        unit: "mm",
        scale: 1e3,
        range: ValidRange::positive("> 0"),
        field: wing.chord,
    },
    row! {
        key: "wing.spar.diameter",
        group: Wings,
        label: "spar diameter",
        tooltip: "Carbon spar along the span",
        si_unit: "m",
        unit: "mm",
        scale: 1e3,
        range: ValidRange::positive("> 0"),
        field: wing.spar.diameter,
    },
    row! {
        key: "wing.membrane.thickness",
        group: Wings,
        label: "membrane thickness",
        tooltip: "PET membrane",
        si_unit: "m",
        unit: "µm",
        scale: 1e6,
        range: ValidRange::non_negative("≥ 0"),
        field: wing.membrane.thickness,
    },
    row! {
        key: "wing.centre_of_pressure_fraction",
        group: Wings,
        label: "centre of pressure",
        tooltip: "Where drag acts, as a fraction of the span",
        si_unit: "",
        unit: "of span",
        scale: 1.0,
        range: ValidRange {
            min: 0.0,
            min_inclusive: false,
            max: 1.0,
            max_inclusive: true,
            rule: "in (0, 1]: a fraction of the span from the root",
        },
        field: wing.centre_of_pressure_fraction,
    },
    // Struts
    row! {
        key: "strut.diameter",
        group: Struts,
        label: "strut diameter",
        tooltip: "Carbon strut rods",
        si_unit: "m",
        unit: "mm",
        scale: 1e3,
        range: ValidRange::positive("> 0"),
        field: strut.diameter,
    },
    // Actuator
    row! {
        key: "actuator.mass",
        group: Actuator,
        label: "mass",
        tooltip: "Solenoid mass, half on each ring half",
        si_unit: "kg",
        unit: "g",
        scale: 1e3,
        range: ValidRange::non_negative("≥ 0"),
        field: actuator.mass,
    },
    row! {
        key: "actuator.force_amplitude",
        group: Actuator,
        label: "force amplitude",
        tooltip: "Amplitude F0 of the force F0 sin(2 pi f t)",
        si_unit: "N",
        unit: "N",
        scale: 1.0,
        range: ValidRange::non_negative("≥ 0"),
        field: actuator.force_amplitude,
    },
    Parameter {
        key: "actuator.drive_frequency_hz",
        group: Group::Actuator,
        label: "drive frequency",
        tooltip: "Actuator drive frequency",
        si_unit: "Hz",
        unit: "Hz",
        scale: 1.0,
        range: ValidRange::positive("> 0, or null to drive at the flapping eigenfrequency"),
        get: |d| d.actuator.drive_frequency_hz,
        set: |d, v| d.actuator.drive_frequency_hz = Some(v),
        optional: Some(Optional {
            label: "drive at the flapping mode",
            tooltip: "Drive at the flapping eigenfrequency, or at a frequency of your own",
            means: UnsetMeans::FlappingFrequency,
            clear: |d| d.actuator.drive_frequency_hz = None,
        }),
    },
    row! {
        key: "actuator.current_bias",
        group: Actuator,
        label: "current bias",
        tooltip: "A pulling solenoid's bias current I₀ as a share of its alternating current I₁ (0: it pulls at twice the current's frequency)",
        si_unit: "",
        unit: "of I₁",
        scale: 1.0,
        range: ValidRange {
            max: 1000.0,
            max_inclusive: true,
            ..ValidRange::non_negative("≥ 0, at most 1000")
        },
        field: actuator.current_bias,
    },
    // Aerodynamics
    row! {
        key: "aerodynamics.damping_coefficient",
        group: Aerodynamics,
        label: "drag coefficient",
        tooltip: "Viscous damping c at each wing's centre of pressure",
        si_unit: "N s/m",
        unit: "mN s/m",
        scale: 1e3,
        range: ValidRange::non_negative("≥ 0"),
        field: aerodynamics.damping_coefficient,
    },
    row! {
        key: "aerodynamics.angle_of_attack",
        group: Aerodynamics,
        label: "angle of attack",
        tooltip: "The wings' angle of attack in each half-stroke, for the quasi-steady lift and drag",
        si_unit: "rad",
        unit: "°",
        scale: 180.0 / std::f64::consts::PI,
        range: ValidRange {
            max: std::f64::consts::FRAC_PI_2,
            max_inclusive: true,
            ..ValidRange::positive("> 0, at most 90°")
        },
        field: aerodynamics.angle_of_attack,
    },
    row! {
        key: "aerodynamics.air_density",
        group: Aerodynamics,
        label: "air density",
        tooltip: "Density of the air the wings move in",
        si_unit: "kg/m³",
        unit: "kg/m³",
        scale: 1.0,
        range: ValidRange {
            max: 10.0,
            max_inclusive: true,
            ..ValidRange::positive("> 0, at most 10 kg/m³")
        },
        field: aerodynamics.air_density,
    },
    // Test rig
    row! {
        key: "suspension.stiffness",
        group: TestRig,
        label: "spring to ground",
        tooltip: "Stiffness of the spring from each suspension point to the ground (0 and no mass: free flight)",
        si_unit: "N/m",
        unit: "N/m",
        scale: 1.0,
        range: ValidRange::non_negative("≥ 0"),
        field: suspension.stiffness,
    },
    row! {
        key: "suspension.mass",
        group: TestRig,
        label: "mass at each point",
        tooltip: "Mass of the lead wires and fixtures lumped at each suspension point",
        si_unit: "kg",
        unit: "g",
        scale: 1e3,
        range: ValidRange::non_negative("≥ 0"),
        field: suspension.mass,
    },
];
