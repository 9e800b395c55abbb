//! Pseudo-rigid-body multibody dynamics of a [`crate::mechanism::Mechanism`]:
//! the equations of motion ([`System`]), their linearisation about rest
//! ([`LinearModel`]), modal analysis, the harmonic response and the
//! nonlinear start-up transient.

mod geometry;
mod linalg;
mod linear;
mod mirror;
mod modal;
mod response;
mod sparse_lu;
mod system;
mod transient;

pub use geometry::{
    ArcMoment, Flexure, Member, Pose, StrainEnergies, body_rotation, pose, rest_configuration,
    ring_arc_moments, ring_peak_moment, strain_energies, world_point,
};
pub use linalg::null_space;
pub use linear::LinearModel;
pub use modal::{
    ModalAnalysis, Mode, flapping_frequency_hz, flapping_frequency_hz_by_inverse_iteration,
    modal_analysis, static_response,
};
pub use response::{
    Harmonic, ModalResponse, harmonic_outputs, harmonic_solution, modal_harmonic_solution, row_dot,
};
pub use system::{AxialRow, GivenAxial, System};
pub use transient::{Transient, TransientSample, TransientSettings};
