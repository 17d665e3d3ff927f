//! Section aerodynamics: airfoil data, quasi-steady strip theory, the Leishman-Beddoes
//! attached-flow indicial model and its Beddoes-Leishman dynamic-stall extension.
//!
//! Each model is a function of typed parameters, inputs and states (OpenFAST style): an
//! [`airfoil::Airfoil`] gives the static coefficients, [`section`] the quasi-steady loads per unit
//! span in the blade frame from the local velocities, [`leishman_beddoes`] the unsteady attached
//! flow coefficients in continuous state-space and recursive (Duhamel) form, [`dynamic_stall`]
//! its separated-flow extension with the airfoil constants of [`stall_constants`] (identified
//! from a static polar by [`stall_fit`]), and [`theodorsen`] the classical references
//! (Theodorsen's function, Wagner's function) the unsteady models are checked against. Frames,
//! signs and equations: `docs/aero.md`.

pub mod airfoil;
pub mod c81;
pub mod dynamic_stall;
pub mod leishman_beddoes;
pub mod pitching;
pub mod section;
pub mod stall_constants;
pub mod stall_fit;
pub mod stall_source;
pub mod theodorsen;

pub use airfoil::{Airfoil, Coefficients, PolynomialAirfoil, TableRange};
pub use c81::C81Table;
pub use dynamic_stall::{DsContinuousState, DsDiscreteState, DsOutput, DynamicStallParameters};
pub use leishman_beddoes::{IndicialCoefficients, LbContinuousState, LbDiscreteState, LbInput, LbOutput, LbParameters, UnsteadyCoefficients};
pub use section::{SectionInput, SectionLoads, SectionParameters, StripOptions, TipLoss, TipLossModel};
pub use stall_constants::{StallConstants, StallTable};

/// The section aerodynamics of a rotor analysis, the same choice for every driver (periodic
/// response and trim, stability, marching rotor, FMU).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum AeroModel {
    /// Quasi-steady strip theory with apparent-mass terms ([`section`]).
    #[default]
    QuasiSteady,
    /// Leishman-Beddoes attached flow ([`leishman_beddoes`]): indicial states in the marching
    /// rotor, delta airloads in the periodic response.
    LeishmanBeddoes,
    /// Beddoes-Leishman dynamic stall ([`dynamic_stall`]): the attached-flow model with
    /// trailing-edge separation and vortex lift, by the same states and delta airloads; needs
    /// the rotor's dynamic-stall constants (`[rotor] stall`).
    DynamicStall,
}

crate::named_option!(AeroModel, "aero", {
    QuasiSteady => ("quasi-steady", 1, "quasi-steady strip theory with apparent-mass terms"),
    LeishmanBeddoes => ("leishman-beddoes", 2, "Leishman-Beddoes attached flow (indicial states when marching, delta airloads in the periodic response)"),
    DynamicStall => ("dynamic-stall", 3, "Beddoes-Leishman dynamic stall (the attached flow with trailing-edge separation and vortex lift)"),
});

/// Errors of the aerodynamics layer.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum AeroError {
    /// A C81 airfoil table could not be read.
    #[error("C81 table `{source_name}`, line {line}: {message}")]
    C81 {
        /// File name or other label of the table text.
        source_name: String,
        /// 1-based line number of the offending line.
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// A static polar from which the dynamic-stall constants cannot be identified.
    #[error("dynamic-stall constants from the static polar: {message}")]
    PolarFit {
        /// What cannot be fitted.
        message: String,
    },
    /// A parameter is outside its physical range.
    #[error("aero parameter `{field}` = {value}: {reason}")]
    Parameter {
        /// Name of the parameter.
        field: &'static str,
        /// Value given.
        value: f64,
        /// Why it is rejected.
        reason: &'static str,
    },
}

/// Rejects a parameter unless it is finite and strictly positive.
pub(crate) fn require_positive(field: &'static str, value: f64) -> Result<f64, AeroError> {
    if value.is_finite() && value > 0.0 { Ok(value) } else { Err(AeroError::Parameter { field, value, reason: "must be finite and positive" }) }
}

/// Rejects a parameter unless it is finite.
pub(crate) fn require_finite(field: &'static str, value: f64) -> Result<f64, AeroError> {
    if value.is_finite() { Ok(value) } else { Err(AeroError::Parameter { field, value, reason: "must be finite" }) }
}

/// Prandtl-Glauert factor `beta = sqrt(1 - M^2)` with the Mach number limited to `[0, mach_cap]`.
pub fn prandtl_glauert_beta(mach: f64, mach_cap: f64) -> f64 {
    let m = mach.abs().min(mach_cap);
    (1.0 - m * m).sqrt()
}
