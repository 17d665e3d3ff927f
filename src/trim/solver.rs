//! Newton's method with a finite-difference Jacobian and Broyden updates for small square
//! nonlinear systems such as the six trim equations, with an iteration history that is
//! reported when it fails.
//!
//! The Jacobian is formed by forward differences at the start (n extra evaluations) and then
//! updated by Broyden's rank-one formula after each accepted step; when a step fails to reduce
//! the residual norm it is halved (up to four times) and the Jacobian is formed afresh.

use nalgebra::{DMatrix, DVector};

/// Settings of the solver.
#[derive(Clone, Debug, PartialEq)]
pub struct NewtonOptions {
    /// Iterations allowed (each costs one residual evaluation, plus n when the Jacobian is
    /// formed afresh).
    pub max_iterations: usize,
    /// Converged when every scaled residual is below this.
    pub tolerance: f64,
    /// Forward-difference step of each unknown.
    pub step: f64,
}

impl Default for NewtonOptions {
    fn default() -> Self {
        Self { max_iterations: 40, tolerance: 1e-8, step: 1e-5 }
    }
}

/// One iteration: the unknowns tried and the residuals found there.
#[derive(Clone, Debug, PartialEq)]
pub struct Iterate {
    /// The unknowns.
    pub x: Vec<f64>,
    /// The (scaled) residuals.
    pub residuals: Vec<f64>,
}

/// A converged solution with its history.
#[derive(Clone, Debug, PartialEq)]
pub struct Solution {
    /// The unknowns.
    pub x: Vec<f64>,
    /// The residuals there.
    pub residuals: Vec<f64>,
    /// Every iterate, first to last.
    pub history: Vec<Iterate>,
    /// Residual evaluations, Jacobian columns included.
    pub evaluations: usize,
    /// The last Jacobian estimate (Broyden-updated), to start a related solve from.
    pub jacobian: Option<DMatrix<f64>>,
}

/// Why the solver stopped without a solution.
#[derive(Debug, thiserror::Error)]
pub enum NewtonError<E: std::fmt::Display> {
    /// The residual function failed.
    #[error("residual evaluation failed at iteration {iteration}: {source}")]
    Evaluation { iteration: usize, source: E },
    /// No convergence within the iterations allowed, or a singular Jacobian.
    #[error("no convergence after {} iterations ({reason}); last residuals {:?}", history.len(), history.last().map(|h| &h.residuals))]
    NotConverged { reason: String, history: Vec<Iterate> },
}

/// Solves `residuals(x) = 0` from `x0` (as many residuals as unknowns).
pub fn solve<E, F>(x0: &[f64], options: &NewtonOptions, residuals: F) -> Result<Solution, NewtonError<E>>
where
    E: std::fmt::Display,
    F: FnMut(&[f64]) -> Result<Vec<f64>, E>,
{
    solve_from(x0, None, options, residuals)
}

/// [`solve`] with a first Jacobian estimate (e.g. a related solve's [`Solution::jacobian`]);
/// should it fail to give a step that reduces the residual, a fresh one is formed.
pub fn solve_from<E, F>(x0: &[f64], jacobian: Option<DMatrix<f64>>, options: &NewtonOptions, mut residuals: F) -> Result<Solution, NewtonError<E>>
where
    E: std::fmt::Display,
    F: FnMut(&[f64]) -> Result<Vec<f64>, E>,
{
    let mut evaluations = 0;
    let mut eval = |x: &DVector<f64>, iteration: usize, evaluations: &mut usize| {
        *evaluations += 1;
        residuals(x.as_slice()).map(DVector::from_vec).map_err(|source| NewtonError::Evaluation { iteration, source })
    };
    let iterate = |x: &DVector<f64>, r: &DVector<f64>| Iterate { x: x.as_slice().to_vec(), residuals: r.as_slice().to_vec() };
    let mut x = DVector::from_column_slice(x0);
    let mut r = eval(&x, 0, &mut evaluations)?;
    let mut history = vec![iterate(&x, &r)];
    let mut jacobian = jacobian.filter(|j| j.nrows() == x0.len() && j.ncols() == x0.len());
    for iteration in 1..=options.max_iterations {
        if r.amax() < options.tolerance {
            return Ok(Solution { x: x.as_slice().to_vec(), residuals: r.as_slice().to_vec(), history, evaluations, jacobian });
        }
        let fresh = jacobian.is_none();
        let j = match jacobian.take() {
            Some(j) => j,
            None => finite_difference(&x, &r, options.step, |x| eval(x, iteration, &mut evaluations))?,
        };
        let Some(step) = j.clone().lu().solve(&(-&r)) else {
            return Err(NewtonError::NotConverged { reason: "singular Jacobian".into(), history });
        };
        let (mut alpha, mut accepted) = (1.0, None);
        for _ in 0..5 {
            let trial = &x + &step * alpha;
            let rt = eval(&trial, iteration, &mut evaluations)?;
            if rt.norm() < r.norm() {
                accepted = Some((trial, rt));
                break;
            }
            alpha *= 0.5;
        }
        match accepted {
            Some((trial, rt)) => {
                let dx = &trial - &x;
                // Broyden: J += (dr - J dx) dx^T / (dx^T dx).
                let correction = (&rt - &r - &j * &dx) * dx.transpose() / dx.norm_squared();
                jacobian = Some(j + correction);
                x = trial;
                r = rt;
                history.push(iterate(&x, &r));
            }
            None if !fresh => jacobian = None, // a stale Broyden update: form J afresh
            None => return Err(NewtonError::NotConverged { reason: "no step reduced the residual".into(), history }),
        }
    }
    if r.amax() < options.tolerance {
        return Ok(Solution { x: x.as_slice().to_vec(), residuals: r.as_slice().to_vec(), history, evaluations, jacobian });
    }
    Err(NewtonError::NotConverged { reason: format!("{} iterations allowed", options.max_iterations), history })
}

fn finite_difference<E: std::fmt::Display, G>(x: &DVector<f64>, r: &DVector<f64>, step: f64, mut eval: G) -> Result<DMatrix<f64>, NewtonError<E>>
where
    G: FnMut(&DVector<f64>) -> Result<DVector<f64>, NewtonError<E>>,
{
    let mut j = DMatrix::<f64>::zeros(r.len(), x.len());
    for k in 0..x.len() {
        let mut xp = x.clone();
        let h = step * (1.0 + x[k].abs());
        xp[k] += h;
        j.set_column(k, &((eval(&xp)? - r) / h));
    }
    Ok(j)
}
