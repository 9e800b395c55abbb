//! ringwing: design explorer for insect-inspired, resonant, ring-type wing
//! actuation mechanisms of flapping-wing micro air vehicles.
//!
//! A spring-steel ring is driven across its diameter by a solenoid; wings are
//! coupled to it as flexible beams (Design 1) or through flexure hinges and
//! struts that turn a small ring deflection into a large wing rotation
//! (Designs 2, 3, 4). The solver core sizes them with a pseudo-rigid-body
//! (PRB) multibody model: modal analysis for the flapping eigenfrequency,
//! frequency response, the start-up transient at resonance and the energy
//! balance of a steady cycle.
//!
//! Data flows one way: [`design::Design`] (plain serde data) →
//! [`mechanism::Mechanism`] (bodies, joints, force elements) →
//! [`prb`] (equations of motion and their solutions) → [`analysis`] results
//! (plain data) → [`report`]s (a subcommand's results, written as text, CSV
//! or JSON) → views ([`cli`]; with the `app` feature, the eframe design
//! explorer in `app` and its wgpu canvas renderer in `render`). The solver
//! core (design, mechanism, prb, analysis) imports no GUI or GPU crate.
//!
//! # Units and signs
//! SI throughout: metres, kilograms, seconds, newtons, pascals, radians;
//! frequencies in hertz are named `_hz`. The ring lies in the x–y plane with
//! its centre at the origin, the actuator pushes along y, angles are
//! counter-clockwise from +x, and a body's angle is its rotation from rest.
//! Millimetres, grams and degrees appear only in the command line's text
//! output.

pub mod aero;
pub mod analysis;
#[cfg(feature = "app")]
pub mod app;
pub mod cli;
pub mod design;
pub mod error;
pub mod fe;
pub mod mechanism;
pub mod modes;
pub mod prb;
#[cfg(feature = "app")]
pub mod render;
pub mod report;
pub mod roots;

pub use error::{Error, Result};
