//! Isolated-blade Floquet stability: one blade's equations linearized along the trimmed
//! periodic response ([`super::linear`]), in the rotating frame, without inflow dynamics.
//!
//! With `x = [xi; xi']` and `' = d/dpsi`, `x' = A(psi) x`, `A = [0, I; -M^-1 K, -M^-1 C]`,
//! period 2 pi: the exponents come out per rev; times Omega they are in 1/s. For identical
//! blades without inflow coupling, the multiblade transformation shifts these exponents' frequencies
//! by integer multiples of Omega and keeps their decay rates (checked in
//! tests/stability_rotor.rs against [`super::rotor`]).

use faer::c64;
use faer::linalg::solvers::Solve;

use super::floquet::{self, FloquetAnalysis, FloquetOptions, StabilityError};
use super::labels::Layout;
use super::linear::LinearizedBlade;
use super::mbc::Multiblade;
use crate::beam::ModeLabel;

/// A blade mode's Floquet result.
#[derive(Clone, Debug, PartialEq)]
pub struct BladeModeStability {
    /// The blade mode that dominates the Floquet eigenvector.
    pub label: ModeLabel,
    /// Its rank among the modes of the same label.
    pub index: usize,
    /// Decay rate `-Re(eta) Omega` (1/s; positive is stable).
    pub decay_rate: f64,
    /// Frequency in the rotating frame, per rev (resolved).
    pub frequency_per_rev: f64,
    /// Damping ratio `-Re / |eta|`.
    pub damping_ratio: f64,
}

/// Floquet analysis of one linearized blade; one entry per conjugate pair (positive
/// frequency) or real exponent, labelled by the blade mode as the rotor's eigenvalues are
/// ([`super::labels`], one blade, collective only).
pub fn blade_stability(blade: &LinearizedBlade, options: &FloquetOptions) -> Result<(FloquetAnalysis, Vec<BladeModeStability>), StabilityError> {
    let n = blade.dofs();
    let mass_lu = blade.mass.partial_piv_lu();
    let analysis = floquet::analyse(2 * n, std::f64::consts::TAU, options, |psi, a| {
        let m = blade.at(psi);
        let (k, c) = (mass_lu.solve(&m.stiffness), mass_lu.solve(&m.damping));
        for i in 0..n {
            a[(i, n + i)] = 1.0;
            for j in 0..n {
                a[(n + i, j)] = -k[(i, j)];
                a[(n + i, n + j)] = -c[(i, j)];
            }
        }
    })?;
    let mbc = Multiblade::new(1).ok_or_else(|| StabilityError::Input("one blade".into()))?;
    let layout = Layout { mbc: &mbc, modes: &blade.modes.modes, omega: blade.omega, inflow_weights: Vec::new() };
    let kept: Vec<(usize, c64)> = analysis.exponents_resolved().into_iter().enumerate().filter(|(_, eta)| eta.im >= -1e-9).collect();
    let vectors: Vec<Vec<c64>> = kept.iter().map(|(j, _)| (0..2 * n).map(|i| analysis.eigenvectors[(i, *j)]).collect()).collect();
    let exponents: Vec<c64> = kept.iter().map(|(_, eta)| c64::new(eta.re, eta.im.max(0.0))).collect();
    let assigned = layout.assigned_modes(&vectors, &exponents);
    let out = exponents
        .iter()
        .zip(assigned)
        .map(|(eta, mode)| {
            let mode = &blade.modes.modes[mode.unwrap_or(0)];
            BladeModeStability {
                label: mode.label,
                index: mode.index,
                decay_rate: -eta.re * blade.omega,
                frequency_per_rev: eta.im,
                damping_ratio: -eta.re / eta.norm().max(f64::MIN_POSITIVE),
            }
        })
        .collect();
    Ok((analysis, out))
}
