//! Periodic blade response: the finite element in time solver for periodic second-order
//! systems, the blade's periodic system for it, and the Leishman-Beddoes delta airloads read
//! off a periodic response (its loads are [`crate::loads`]), and where its stations leave their
//! airfoil tables.

pub mod airfoil_range;
pub mod fet;
pub mod periodic;
pub mod unsteady;
