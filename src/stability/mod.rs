//! Stability tools: Floquet theory for linear periodic systems, the multiblade (Fourier)
//! coordinate transformation, the blade equations linearized about a periodic response, and
//! the isolated-blade and whole-rotor (multiblade, dynamic inflow) stability about the trim.

pub mod blade;
pub mod floquet;
pub mod labels;
pub mod linear;
pub mod mbc;
pub mod rotor;
