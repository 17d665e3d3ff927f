//! Errors of the coupled trim, the report of a failed trim (its iteration history and what to
//! change) and the range of flight conditions a trim is attempted in.

use super::solver::Iterate;

/// The largest advance ratio V / (Omega R) a trim is attempted at. Beyond it the reverse-flow
/// circle (diameter mu R on the retreating side) covers more than half the retreating blade,
/// where quasi-steady strip theory with a linear airfoil says little (the paper's range is
/// mu <= 0.35, MODEL.md 5).
pub const MAX_ADVANCE_RATIO: f64 = 0.5;

/// The largest blade loading C_T / sigma a trim is attempted at. `6 C_T / sigma` is the blade's
/// mean lift coefficient (Johnson, *Helicopter Theory*, 1980, ch. 2, blade loading); above 0.2 it exceeds
/// 1.2, about the maximum lift coefficient of helicopter airfoils at rotor Mach numbers, and a
/// real rotor is stalled (its measured thrust boundary lies near C_T / sigma = 0.12 to 0.15 in
/// forward flight: McHugh, NASA CP-2052, 1978). The polynomial airfoil of a case does not stall,
/// so a trim beyond the bound would converge to a rotor that cannot exist.
pub const MAX_THRUST_OVER_SOLIDITY: f64 = 0.2;

/// The flight condition of a trim, kept with a failure to suggest what to change.
#[derive(Clone, Debug, PartialEq)]
pub struct TrimCondition {
    /// Advance ratio V / (Omega R).
    pub mu: f64,
    /// Thrust coefficient over solidity aimed at.
    pub ct_over_sigma: f64,
    /// Blade modes.
    pub modes: usize,
    /// Leishman-Beddoes unsteady airloads (delta airloads) rather than quasi-steady ones.
    pub unsteady: bool,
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
    /// No trim: the Newton iteration did not converge, or a rotor response failed on the way;
    /// every iterate is kept.
    #[error("{}", describe_failure(equations, history, reason, condition))]
    NotConverged { reason: String, equations: Vec<&'static str>, history: Vec<Iterate>, condition: TrimCondition },
    /// A rotor response or inflow evaluation failed outside the Newton iteration.
    #[error("trim evaluation failed: {0}")]
    Evaluation(String),
}

/// Checks the advance ratio against [`MAX_ADVANCE_RATIO`].
pub fn check_advance_ratio(mu: f64) -> Result<(), String> {
    if !(0.0..=MAX_ADVANCE_RATIO).contains(&mu) {
        return Err(format!(
            "advance ratio {mu} must lie in [0, {MAX_ADVANCE_RATIO}]: beyond it reverse flow covers most of the retreating blade and the quasi-steady aerodynamics does not hold"
        ));
    }
    Ok(())
}

/// Checks the advance ratio and the blade loading against [`MAX_ADVANCE_RATIO`] and
/// [`MAX_THRUST_OVER_SOLIDITY`]; the error names `what` set the loading.
pub fn check_flight_range(mu: f64, ct_over_sigma: f64, what: &str) -> Result<(), String> {
    check_advance_ratio(mu)?;
    if !(ct_over_sigma > 0.0 && ct_over_sigma <= MAX_THRUST_OVER_SOLIDITY) {
        let why = if ct_over_sigma > MAX_THRUST_OVER_SOLIDITY {
            format!("the mean lift coefficient 6 C_T/sigma = {:.2} is beyond the stall of a helicopter airfoil (about 1.2)", 6.0 * ct_over_sigma)
        } else {
            "a trim needs a positive thrust".to_string()
        };
        return Err(format!("{what}: C_T/sigma = {ct_over_sigma} must lie in (0, {MAX_THRUST_OVER_SOLIDITY}]: {why}"));
    }
    Ok(())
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
    if c.unsteady {
        hints.push("trim with quasi-steady aerodynamics first".to_string());
    }
    if c.modes < 8 {
        hints.push(format!("use more blade modes (--modes {} now; 8 is the default)", c.modes));
    }
    let worst = history.last().and_then(|last| {
        last.residuals.iter().enumerate().max_by(|a, b| a.1.abs().total_cmp(&b.1.abs())).and_then(|(i, _)| equations.get(i))
    });
    if let Some(name) = worst {
        hints.push(format!("`{name}` is the largest residual: check the case data it depends on (the [vehicle] table for the balance equations, the [rotor] table for the thrust and inflow)"));
    }
    hints
}
