//! A fast, verified evaluation of the modal structural residual `Phi^T R(q0 + Phi eta; theta)`
//! of the modal blade (docs/response.md, "Modal residual").
//!
//! The rigid pitch enters the beam energy only through `cos` and `sin` of `theta_0 + phi`
//! (src/beam/energy.rs), and the energy is of degree two in them (quadratic elastic and
//! centrifugal forms of section quantities linear in `cos` and `sin`). With `theta_0 =
//! theta_ref + delta` the residual is therefore exactly
//! `sum_j h_j(delta) r_j(eta)`, `h = [1, cos delta, sin delta, cos 2 delta, sin 2 delta]`,
//! and the harmonics `r_j` follow exactly from five pitch offsets spread over a full turn.
//! Each `r_j` is kept as its Taylor polynomial of degree three in the modal coordinates: value
//! and tangent stiffness exact at the reference, the quadratic and cubic terms from central
//! differences of the exact modal tangent stiffness (step [`STEP`]). The energy is polynomial in
//! every field but the elastic twist, so what is left out is of relative order `phi^3 / 6`
//! (about 2e-5 at a twist of 0.05 rad) plus the differencing error; tests bound the difference
//! from the exact residual over the operating envelope.

use faer::Mat;

use crate::beam::BeamModel;
use crate::beam::assembly;

/// Modal step of the central differences (unit-mass modes).
const STEP: f64 = 0.01;

/// The pitch harmonics `[1, cos delta, sin delta, cos 2 delta, sin 2 delta]`.
const HARMONICS: usize = 5;

/// The monomials of degree 0 to 3 in `n` variables, as sorted index lists.
fn monomials(n: usize) -> Vec<Vec<usize>> {
    let mut out = vec![vec![]];
    out.extend((0..n).map(|a| vec![a]));
    for a in 0..n {
        out.extend((a..n).map(|b| vec![a, b]));
    }
    for a in 0..n {
        for b in a..n {
            out.extend((b..n).map(|c| vec![a, b, c]));
        }
    }
    out
}

/// The modal residual as pitch harmonics of cubic polynomials in the modal coordinates.
#[derive(Clone, Debug)]
pub(crate) struct ModalResidual {
    /// Reference pitch theta_ref (rad).
    reference_pitch: f64,
    /// Monomials, as in [`monomials`].
    monomials: Vec<Vec<usize>>,
    /// Per harmonic: coefficients, modes by monomials.
    coefficients: Vec<Mat<f64>>,
    /// The same, flat by monomial, then harmonic, then mode (`[(monomial * HARMONICS +
    /// harmonic) * modes + mode]`), for the residual alone: each monomial's value scales one
    /// contiguous block.
    terms: Vec<f64>,
}

impl ModalResidual {
    /// The expansion of the blade `beam` about the state `q0` on the modes `basis` (columns).
    pub(crate) fn new(beam: &BeamModel, q0: &[f64], basis: &Mat<f64>) -> Self {
        let n = basis.ncols();
        let monomials = monomials(n);
        let samples: Vec<(f64, Mat<f64>)> = (0..HARMONICS)
            .map(|i| {
                let delta = std::f64::consts::TAU * i as f64 / HARMONICS as f64;
                let mut pitched = beam.clone();
                pitched.collective += delta;
                (delta, taylor_coefficients(&pitched, q0, basis, &monomials))
            })
            .collect();
        let coefficients: Vec<Mat<f64>> = (0..HARMONICS)
            .map(|j| {
                let mut c = Mat::<f64>::zeros(n, monomials.len());
                for (delta, sample) in &samples {
                    let weight = harmonics(*delta)[j] * if j == 0 { 1.0 } else { 2.0 } / HARMONICS as f64;
                    c += sample * weight;
                }
                c
            })
            .collect();
        let terms = (0..monomials.len()).flat_map(|k| coefficients.iter().flat_map(move |c| (0..n).map(move |i| c[(i, k)]))).collect();
        Self { reference_pitch: beam.collective, monomials, coefficients, terms }
    }

    /// Adds `scale` times the modal residual at modal state `eta` and rigid pitch `pitch` to
    /// `out`.
    pub(crate) fn add_scaled(&self, eta: &[f64], pitch: f64, scale: f64, out: &mut [f64]) {
        let h = harmonics(pitch - self.reference_pitch).map(|hj| scale * hj);
        let mut blocks = self.terms.chunks_exact(HARMONICS * eta.len());
        let mut add = |value: f64| {
            let block = blocks.next().expect("one block of coefficients per monomial");
            for (harmonic, hj) in block.chunks_exact(eta.len()).zip(h) {
                let scale = hj * value;
                for (o, c) in out.iter_mut().zip(harmonic) {
                    *o += scale * c;
                }
            }
        };
        for_each_monomial(eta, &mut add);
    }

    /// The expansion of `self - other`, two expansions on the same modes and reference pitch
    /// (the residual is linear in its coefficients).
    pub(crate) fn minus(&self, other: &Self) -> Self {
        let coefficients = self.coefficients.iter().zip(&other.coefficients).map(|(a, b)| a - b).collect();
        let terms = self.terms.iter().zip(&other.terms).map(|(a, b)| a - b).collect();
        Self { reference_pitch: self.reference_pitch, monomials: self.monomials.clone(), coefficients, terms }
    }

    /// Writes the modal residual at modal state `eta` and rigid pitch `pitch` into `out` and,
    /// if given, its Jacobian `d out / d eta` into `jacobian`.
    pub(crate) fn evaluate(&self, eta: &[f64], pitch: f64, out: &mut [f64], jacobian: Option<&mut Mat<f64>>) {
        let h = harmonics(pitch - self.reference_pitch);
        let n = eta.len();
        out.fill(0.0);
        self.add_scaled(eta, pitch, 1.0, out);
        if let Some(jac) = jacobian {
            let mut combined = Mat::<f64>::zeros(n, self.monomials.len());
            for (c, hj) in self.coefficients.iter().zip(h) {
                combined += c * hj;
            }
            jac.fill(0.0);
            for (k, m) in self.monomials.iter().enumerate() {
                for (pos, &a) in m.iter().enumerate() {
                    let partial: f64 = m.iter().enumerate().filter(|&(p, _)| p != pos).map(|(_, &b)| eta[b]).product();
                    for i in 0..n {
                        jac[(i, a)] += combined[(i, k)] * partial;
                    }
                }
            }
        }
    }
}

/// Calls `f` with the value at `eta` of each monomial of [`monomials`], in its order.
fn for_each_monomial(eta: &[f64], mut f: impl FnMut(f64)) {
    let n = eta.len();
    f(1.0);
    eta.iter().for_each(|&e| f(e));
    for a in 0..n {
        (a..n).for_each(|b| f(eta[a] * eta[b]));
    }
    for a in 0..n {
        for b in a..n {
            let ab = eta[a] * eta[b];
            (b..n).for_each(|c| f(ab * eta[c]));
        }
    }
}

/// `[1, cos delta, sin delta, cos 2 delta, sin 2 delta]`.
fn harmonics(delta: f64) -> [f64; HARMONICS] {
    let (s, c) = delta.sin_cos();
    let (s2, c2) = (2.0 * delta).sin_cos();
    [1.0, c, s, c2, s2]
}

/// The Taylor coefficients (modes by monomials) of `Phi^T R(q0 + Phi eta)` at one pitch.
#[expect(clippy::needless_range_loop, reason = "the mixed derivatives fill both triangles of a symmetric table")]
fn taylor_coefficients(beam: &BeamModel, q0: &[f64], basis: &Mat<f64>, monomials: &[Vec<usize>]) -> Mat<f64> {
    let n = basis.ncols();
    let at = |eta: &[(usize, f64)]| {
        let mut q = q0.to_vec();
        for &(k, e) in eta {
            for (i, qi) in q.iter_mut().enumerate() {
                *qi += e * basis[(i, k)];
            }
        }
        let sys = assembly::residual_and_stiffness(beam, &q);
        let r = Mat::from_fn(q.len(), 1, |i, _| sys.residual[i]);
        (basis.transpose() * r, basis.transpose() * &sys.stiffness * basis)
    };
    let (r0, k0) = at(&[]);
    let h = STEP;
    let plus: Vec<Mat<f64>> = (0..n).map(|k| at(&[(k, h)]).1).collect();
    let minus: Vec<Mat<f64>> = (0..n).map(|k| at(&[(k, -h)]).1).collect();
    // d K / d eta_k and d2 K / d eta_k d eta_l.
    let first: Vec<Mat<f64>> = (0..n).map(|k| (&plus[k] - &minus[k]) * (0.5 / h)).collect();
    let mut second = vec![vec![Mat::<f64>::zeros(n, n); n]; n];
    for k in 0..n {
        second[k][k] = (&plus[k] - &k0 * 2.0 + &minus[k]) * (1.0 / (h * h));
        for l in k + 1..n {
            let d = at(&[(k, h), (l, h)]).1 - at(&[(k, h), (l, -h)]).1 - at(&[(k, -h), (l, h)]).1 + at(&[(k, -h), (l, -h)]).1;
            let mixed = d * (0.25 / (h * h));
            second[l][k] = mixed.clone();
            second[k][l] = mixed;
        }
    }
    // r = r0 + K0 eta + 1/2 sum dK/deta_k eta_k eta + 1/6 sum d2K/deta_k deta_l eta_k eta_l eta:
    // the coefficient of a monomial sums the tensor entries over its orderings.
    Mat::from_fn(n, monomials.len(), |i, m| match monomials[m].as_slice() {
        [] => r0[(i, 0)],
        &[a] => k0[(i, a)],
        &[a, b] => {
            let sum = first[b][(i, a)] + if a == b { 0.0 } else { first[a][(i, b)] };
            0.5 * sum
        }
        &[a, b, c] => {
            let orderings = distinct_orderings([a, b, c]);
            orderings.iter().map(|&[j, k, l]| second[k][l][(i, j)]).sum::<f64>() / 6.0
        }
        _ => unreachable!("monomials are of degree 3 at most"),
    })
}

/// The distinct orderings of three indices.
fn distinct_orderings(m: [usize; 3]) -> Vec<[usize; 3]> {
    let [a, b, c] = m;
    let mut all = vec![[a, b, c], [a, c, b], [b, a, c], [b, c, a], [c, a, b], [c, b, a]];
    all.sort_unstable();
    all.dedup();
    all
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::case::Case;
    use crate::rotor::RotorModel;

    /// The baseline's modal blade with `modes` modes and its polynomial residual.
    fn baseline(modes: usize) -> (crate::rotor::blade::ModalBlade, ModalResidual) {
        let case = Case::resolve("baseline").unwrap();
        let blade = RotorModel::from_case(&case, 1.225, modes).unwrap().blade().clone();
        let basis = Mat::from_fn(blade.equilibrium.len(), blade.mode_count(), |i, j| blade.modes.modes[j].shape[i]);
        let fast = ModalResidual::new(&blade.beam, &blade.equilibrium, &basis);
        (blade, fast)
    }

    /// The polynomial against the exact residual (`assembly::static_residual`) over the
    /// operating envelope: rigid pitch from 0.25 rad below to 0.3 rad above the reference
    /// (collective plus cyclic of the mu = 0 ... 0.35 trims) and modal amplitudes up to 1.5
    /// times the largest of the baseline's mu = 0.35 trimmed response (flap 1 0.44, lag 1 1.11,
    /// flap 2 0.056, the higher modes below 0.007), at every sign pattern of a deterministic
    /// sample. Bound: 1e-4 of the size of the linear term `|K0 eta|`, fifty times below the
    /// 0.5% the marching and periodic responses are held to (tests/sim_rotor.rs); measured
    /// 1.1e-5, the same for steps of 0.005 and 0.02, so it is the quartic terms the cubic leaves
    /// out, not the differencing.
    #[test]
    fn polynomial_residual_matches_the_exact_one_over_the_envelope() {
        let (blade, fast) = baseline(8);
        let n = blade.mode_count();
        let amplitude = [0.66, 1.67, 0.084, 0.0093, 0.0099, 0.0026, 0.0021, 0.001];
        let mut seed = 12345u64;
        let mut uniform = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        let mut worst: f64 = 0.0;
        for delta in [-0.25, -0.1, 0.0, 0.15, 0.3] {
            let mut beam = blade.beam.clone();
            beam.collective += delta;
            for _ in 0..12 {
                let eta: Vec<f64> = amplitude.iter().map(|a| a * uniform()).collect();
                let exact = blade.project(&assembly::static_residual(&beam, &blade.state(&eta)));
                let mut approx = vec![0.0; n];
                fast.evaluate(&eta, beam.collective, &mut approx, None);
                let mut linear = vec![0.0; n];
                let mut zero_jac = Mat::zeros(n, n);
                fast.evaluate(&vec![0.0; n], beam.collective, &mut linear, Some(&mut zero_jac));
                let scale = (0..n).map(|i| (0..n).map(|j| zero_jac[(i, j)] * eta[j]).sum::<f64>().powi(2)).sum::<f64>().sqrt();
                let error = (0..n).map(|i| (exact[i] - approx[i]).powi(2)).sum::<f64>().sqrt();
                worst = worst.max(error / scale);
            }
        }
        eprintln!("largest relative difference {worst:.2e}");
        assert!(worst < 1e-4, "polynomial modal residual off by {worst:.2e} of |K0 eta|");
    }

    /// The Jacobian of the polynomial agrees with central differences of its values.
    #[test]
    fn polynomial_jacobian_is_its_derivative() {
        let (blade, fast) = baseline(4);
        let n = blade.mode_count();
        let eta = [0.3, -0.7, 0.04, 0.005];
        let pitch = blade.beam.collective + 0.1;
        let mut jac = Mat::zeros(n, n);
        let mut r = vec![0.0; n];
        fast.evaluate(&eta, pitch, &mut r, Some(&mut jac));
        for j in 0..n {
            let h = 1e-6;
            let (mut plus, mut minus) = (vec![0.0; n], vec![0.0; n]);
            let mut e = eta.to_vec();
            e[j] += h;
            fast.evaluate(&e, pitch, &mut plus, None);
            e[j] -= 2.0 * h;
            fast.evaluate(&e, pitch, &mut minus, None);
            for i in 0..n {
                let fd = (plus[i] - minus[i]) / (2.0 * h);
                assert!((fd - jac[(i, j)]).abs() < 1e-6 * (1.0 + jac[(i, i)].abs()), "d r{i} / d eta{j}: {fd} vs {}", jac[(i, j)]);
            }
        }
    }
}
