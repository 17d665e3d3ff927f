//! Errors of the coupled trim and the report of a failed trim (its iteration history and what to
//! change).

use super::solver::Iterate;

/// The flight condition of a trim, kept with a failure to suggest what to change.
#[derive(Clone, Debug, PartialEq)]
pub struct TrimCondition {
    /// Advance ratio V / (Omega R).
    pub mu: f64,
    /// Thrust coefficient over solidity aimed at.
    pub ct_over_sigma: f64,
    /// Blade modes.
    pub modes: usize,
    /// The section aerodynamics.
    pub aero: crate::aero::AeroModel,
}

/// Errors of the coupled trim.
#[derive(Debug, thiserror::Error)]
pub enum TrimError {
    /// The case or the flight condition is not one a trim can be attempted for.
    #[error("{case}: cannot trim: {reason}")]
    Case { case: String, reason: String },
    /// The blade model could not be built.
    #[error(transparent)]
    Beam(#[from] crate::beam::BeamError),
    /// A file the case names (an airfoil table) could not be read.
    #[error(transparent)]
    File(#[from] crate::case::CaseError),
    /// No trim: the Newton iteration did not converge, or a rotor response failed on the way;
    /// every iterate is kept.
    #[error("{}", describe_failure(equations, history, reason, condition))]
    NotConverged { reason: String, equations: Vec<&'static str>, history: Vec<Iterate>, condition: TrimCondition },
    /// A rotor response or inflow evaluation failed outside the Newton iteration.
    #[error("trim evaluation failed: {0}")]
    Evaluation(String),
}

/// The report of a failed trim: why, the history (residual norm, step, residual per named
/// equation at every iterate) and suggestions.
fn describe_failure(equations: &[&str], history: &[Iterate], reason: &str, condition: &TrimCondition) -> String {
    let iterations = history.len().saturating_sub(1);
    let plural = if iterations == 1 { "" } else { "s" };
    let mut text = format!("trim did not converge after {iterations} Newton iteration{plural}: {reason}\n");
    text += &format!("  {:>4} {:>10} {:>6} {:>10}", "iter", "|r|", "step", "|dx|");
    for name in equations {
        text += &format!(" {name:>10}");
    }
    for (k, it) in history.iter().enumerate() {
        text += &format!("\n  {k:>4} {:>10.3e} {:>6.3} {:>10.3e}", it.residual_norm(), it.step_fraction, it.step_norm);
        for r in &it.residuals {
            text += &format!(" {r:>+10.2e}");
        }
    }
    text += "\n  what to change:";
    for hint in suggestions(equations, history, condition) {
        text += &format!("\n  - {hint}");
    }
    text
}

/// What to change after a failed trim, the likeliest first.
fn suggestions(equations: &[&str], history: &[Iterate], c: &TrimCondition) -> Vec<String> {
    let mut hints = Vec::new();
    if c.ct_over_sigma > 0.12 {
        hints.push(format!("lower the blade loading: C_T/sigma = {:.3} is near stall (real rotors reach 0.12 to 0.15)", c.ct_over_sigma));
    }
    if c.mu > 0.3 {
        hints.push(format!("lower the advance ratio (mu = {}) and continue from that trim (`--mu 0.1:{}:0.05` does)", c.mu, c.mu));
    }
    if c.aero != crate::aero::AeroModel::QuasiSteady {
        hints.push(format!("trim with quasi-steady aerodynamics first (`--aero {}` now)", c.aero));
    }
    if c.modes < 8 {
        hints.push(format!("use more blade modes (--modes {} now; 8 is the default)", c.modes));
    }
    let worst = history.last().and_then(|last| last.residuals.iter().enumerate().max_by(|a, b| a.1.abs().total_cmp(&b.1.abs())).and_then(|(i, _)| equations.get(i)));
    if let Some(name) = worst {
        hints.push(format!(
            "`{name}` is the largest residual: check the case data it depends on (the [vehicle] table for the balance equations, the [rotor] table for the thrust and inflow)"
        ));
    }
    hints
}

impl From<crate::rotor::RotorError> for TrimError {
    fn from(e: crate::rotor::RotorError) -> Self {
        match e {
            crate::rotor::RotorError::Case { case, reason } => Self::Case { case, reason },
            crate::rotor::RotorError::Beam(e) => Self::Beam(e),
            crate::rotor::RotorError::File(e) => Self::File(e),
        }
    }
}
