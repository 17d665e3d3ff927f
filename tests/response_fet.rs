//! Finite elements in time against closed-form periodic solutions and against marching the
//! same equations in time until periodic (two independent methods).

use faer::Mat;
use flexrotor::response::fet::{FetOptions, ResponseError, SecondOrderSystem, gauss_legendre, solve_periodic, solve_periodic_reusing};

/// `q'' + 2 zeta w q' + w^2 q + beta q^3 = A cos psi + B sin 2 psi + delta cos(psi) q` for one
/// degree of freedom: linear, Duffing-nonlinear or parametrically excited.
struct Oscillator {
    mass: Mat<f64>,
    w: f64,
    zeta: f64,
    beta: f64,
    delta: f64,
}

impl Oscillator {
    fn new(w: f64, zeta: f64, beta: f64, delta: f64) -> Self {
        Self { mass: Mat::identity(1, 1), w, zeta, beta, delta }
    }
    fn acceleration(&self, psi: f64, q: f64, v: f64) -> f64 {
        let mut f = [0.0];
        self.force(psi, &[q], &[v], &mut f);
        -f[0]
    }
}

impl SecondOrderSystem for Oscillator {
    fn dofs(&self) -> usize {
        1
    }
    fn mass(&self) -> &Mat<f64> {
        &self.mass
    }
    fn force(&self, psi: f64, q: &[f64], v: &[f64], out: &mut [f64]) {
        let forcing = psi.cos() + 0.3 * (2.0 * psi).sin();
        out[0] = 2.0 * self.zeta * self.w * v[0] + (self.w * self.w - self.delta * psi.cos()) * q[0] + self.beta * q[0].powi(3) - forcing;
    }
}

/// Exact steady state of the linear oscillator, harmonic by harmonic.
fn linear_exact(o: &Oscillator, psi: f64) -> f64 {
    let response = |n: f64| {
        let (re, im) = (o.w * o.w - n * n, 2.0 * o.zeta * o.w * n);
        let d = re * re + im * im;
        (re / d, im / d) // 1 / (re + i im) = (re - i im)/d: amplitude of cos and sin parts
    };
    let (a1, b1) = response(1.0);
    let (a2, b2) = response(2.0);
    // cos psi -> a1 cos + b1 sin; 0.3 sin 2psi -> 0.3 (a2 sin 2psi - b2 cos 2psi).
    a1 * psi.cos() + b1 * psi.sin() + 0.3 * (a2 * (2.0 * psi).sin() - b2 * (2.0 * psi).cos())
}

#[test]
fn linear_oscillator_matches_the_exact_steady_state() {
    let o = Oscillator::new(1.7, 0.05, 0.0, 0.0);
    let amplitude = 1.0 / (1.7f64.powi(2) - 1.0);
    // The paper's 6 fourth-order elements interpolate the 2/rev content with ~3 elements a
    // cycle (error ~ 3e-4 of the amplitude); 12 elements cut it by the 5th power of the width.
    for (elements, bound) in [(6, 1e-3), (12, 3e-5)] {
        let solution = solve_periodic(&o, &FetOptions { elements, ..FetOptions::default() }, None).unwrap();
        let worst = (0..200).map(|k| k as f64 * 0.0314).map(|psi| (solution.at(psi).0[0] - linear_exact(&o, psi)).abs()).fold(0.0, f64::max);
        assert!(worst < bound * amplitude, "{elements} elements: worst error {worst:.3e}");
        assert!(solution.residual_history.len() <= 3, "a linear problem converges in one Newton step");
    }
}

#[test]
fn error_falls_with_element_count_at_the_expected_order() {
    let o = Oscillator::new(1.7, 0.05, 0.0, 0.0);
    let error = |elements| {
        let s = solve_periodic(&o, &FetOptions { elements, ..FetOptions::default() }, None).unwrap();
        (0..400).map(|k| k as f64 * 0.0157).map(|psi| (s.at(psi).0[0] - linear_exact(&o, psi)).abs()).fold(0.0, f64::max)
    };
    let (coarse, fine) = (error(6), error(12));
    // Fourth-order Lagrange elements: the nodal error falls at least as h^4 (here ~ h^5).
    assert!(coarse / fine > 14.0, "error ratio {:.1}", coarse / fine);
}

/// Marching `q'' = -F` with RK4 from rest for many periods until the transient dies away.
fn march_until_periodic(o: &Oscillator, periods: usize, steps_per_period: usize) -> Vec<(f64, f64)> {
    let h = std::f64::consts::TAU / steps_per_period as f64;
    let (mut q, mut v, mut psi) = (0.0, 0.0, 0.0);
    let mut last = Vec::new();
    for step in 0..periods * steps_per_period {
        let f = |psi: f64, q: f64, v: f64| (v, o.acceleration(psi, q, v));
        let k1 = f(psi, q, v);
        let k2 = f(psi + h / 2.0, q + h / 2.0 * k1.0, v + h / 2.0 * k1.1);
        let k3 = f(psi + h / 2.0, q + h / 2.0 * k2.0, v + h / 2.0 * k2.1);
        let k4 = f(psi + h, q + h * k3.0, v + h * k3.1);
        q += h / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
        v += h / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
        psi += h;
        if step >= (periods - 1) * steps_per_period {
            last.push((psi % std::f64::consts::TAU, q));
        }
    }
    last
}

fn agree_with_marching(o: &Oscillator) {
    let fet = solve_periodic(o, &FetOptions { elements: 12, ..FetOptions::default() }, None).unwrap();
    let marched = march_until_periodic(o, 400, 720);
    let amplitude = marched.iter().map(|(_, q)| q.abs()).fold(0.0, f64::max);
    let worst = marched.iter().map(|(psi, q)| (fet.at(*psi).0[0] - q).abs()).fold(0.0, f64::max);
    // 12 fourth-order elements: discretization error ~1e-5 of the amplitude (see the linear case).
    assert!(worst < 3e-5 * amplitude, "worst difference {worst:.3e} of amplitude {amplitude:.3e}");
}

#[test]
fn duffing_oscillator_agrees_with_time_marching() {
    agree_with_marching(&Oscillator::new(1.3, 0.08, 0.8, 0.0));
}

#[test]
fn parametric_excitation_agrees_with_time_marching() {
    agree_with_marching(&Oscillator::new(1.4, 0.06, 0.0, 0.5));
}

#[test]
fn harmonics_of_the_linear_solution_are_exact() {
    let o = Oscillator::new(1.7, 0.05, 0.0, 0.0);
    let s = solve_periodic(&o, &FetOptions { elements: 12, ..FetOptions::default() }, None).unwrap();
    let (c1, s1) = s.harmonic(0, 1);
    let (re, im) = (1.7f64.powi(2) - 1.0, 2.0 * 0.05 * 1.7);
    assert!((c1 - re / (re * re + im * im)).abs() < 1e-6 && (s1 - im / (re * re + im * im)).abs() < 1e-6, "{c1} {s1}");
    let (mean, _) = s.harmonic(0, 0);
    assert!(mean.abs() < 1e-9);
}

#[test]
fn gauss_legendre_integrates_polynomials_exactly() {
    let (x, w) = gauss_legendre(6);
    for degree in 0..12 {
        let integral: f64 = x.iter().zip(&w).map(|(x, w)| w * x.powi(degree)).sum();
        let exact = if degree % 2 == 0 { 2.0 / (degree + 1) as f64 } else { 0.0 };
        assert!((integral - exact).abs() < 1e-14, "degree {degree}");
    }
}

/// A system with no periodic solution reachable by Newton (undamped resonance) fails with the
/// residual history, not a panic; the message shows a long history's first and last norms.
#[test]
fn failure_reports_the_residual_history() {
    let o = Oscillator::new(1.0, 0.0, 0.0, 0.0);
    for max_iterations in [5, 50] {
        let err = solve_periodic(&o, &FetOptions { max_iterations, ..FetOptions::default() }, None).unwrap_err();
        match err {
            ResponseError::NotConverged { iterations, ref history } => {
                assert_eq!((iterations, history.len()), (max_iterations, max_iterations));
                let message = err.to_string();
                assert!(message.contains("residual norm per iteration"));
                let list = message.split("iteration: ").nth(1).and_then(|t| t.split(';').next()).unwrap();
                let shown = list.split(", ").filter(|t| t.parse::<f64>().is_ok()).count();
                let (expected, elided) = if max_iterations > 8 { (6, true) } else { (5, false) };
                assert_eq!((shown, list.contains("(44 more)")), (expected, elided), "{message}");
            }
            ResponseError::Singular(_) => {}
            other => panic!("unexpected {other}"),
        }
    }
}

/// Chord iterations with the factorized matrix of a nearby system (a warm start in a nearby
/// condition) reach the same periodic solution as full Newton from rest, without a Jacobian
/// assembly, and a matrix too far away is replaced by a fresh one.
#[test]
fn reusing_a_nearby_newton_matrix_reaches_the_same_solution() {
    let options = FetOptions { elements: 12, ..FetOptions::default() };
    let near = Oscillator::new(1.3, 0.08, 0.8, 0.0);
    let mut matrix = None;
    let first = solve_periodic_reusing(&near, &options, None, &mut matrix).unwrap();
    assert!(matrix.is_some());
    for beta in [0.81, 3.0] {
        let system = Oscillator::new(1.3, 0.08, beta, 0.0);
        let reference = solve_periodic(&system, &options, None).unwrap();
        let reused = solve_periodic_reusing(&system, &options, Some(&first), &mut matrix).unwrap();
        for k in 0..36 {
            let psi = std::f64::consts::TAU * k as f64 / 36.0;
            assert!((reused.at(psi).0[0] - reference.at(psi).0[0]).abs() < 1e-9, "beta {beta}, psi {psi}");
        }
    }
}
