//! Periodic blade response: the modal blade model and the finite element in time solver for
//! periodic second-order systems.

pub mod blade;
pub mod fet;
pub mod loads;
mod modal_residual;
