//! The vehicle and its free-flight propulsive trim: the six equilibrium equations of the
//! helicopter (MODEL.md 3, "Vehicle and trim") and a Newton-Broyden solver that reports its
//! iteration history when it fails.

pub mod coupled;
pub mod error;
pub mod power;
pub mod solver;
pub mod vehicle;
