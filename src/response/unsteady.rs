//! Unsteady airloads (Leishman-Beddoes attached flow or Beddoes-Leishman dynamic stall,
//! [`UnsteadyModel`]) in the periodic response, by "delta airloads" (the loose
//! coupling of comprehensive codes with an aerodynamic model the structural solver does not
//! carry: Tung, Caradonna & Johnson, J. AHS 31(3), 1986; Potsdam et al., J. Aircraft 43(3),
//! 2006).
//!
//! The finite elements in time solve a second-order system; the unsteady states are first
//! order and driven by the section kinematics. Along a given periodic response, the states of
//! every aerodynamic station are marched (the recursive form, [`SectionState::update`])
//! through [`REVOLUTIONS`] revolutions of [`SAMPLES`] steps from the steady state of the first
//! input; the attached-flow lags decay in a small fraction of a revolution and the
//! separated-flow ones within a few tens of semichords, so the last revolution is periodic.
//! The correction is the unsteady load minus the quasi-steady load of the same kinematics, `dF(station, psi)`, a periodic forcing
//! that the response adds to its quasi-steady loads ([`ModalBlade::airload_correction`]); the
//! caller re-solves and repeats until the correction settles ([`AirloadCorrection::change_from`]).
//! Where the model does not apply the correction is zero: in reverse flow (`U_T <= 0`, where the
//! lags restart from steady on leaving it), inboard of the root cutout, and it fades with the
//! airfoil's attached-flow weight ([`crate::aero::airfoil::attached_weight`]) toward broadside
//! flow.

use std::f64::consts::TAU;

use super::fet::PeriodicResponse;
use crate::aero::leishman_beddoes::{LbInput, UnsteadyCoefficients};
use crate::aero::{SectionInput, SectionLoads};
use crate::rotor::blade::{ModalBlade, Operating};
use crate::rotor::unsteady::{AirloadCorrection, SectionState, UnsteadyModel, correction_of, model_input};

/// Steps of the march over one revolution (2.5 deg).
pub const SAMPLES: usize = 144;
/// Revolutions marched; the last one is kept.
pub const REVOLUTIONS: usize = 3;

/// The unsteady minus quasi-steady section loads of `model` along the periodic `response` of
/// `blade` in flight condition `op` (any correction the blade already carries is taken out of
/// its loads first, so the result replaces it).
pub fn airload_correction(blade: &ModalBlade, op: &Operating, response: &PeriodicResponse, model: &UnsteadyModel) -> AirloadCorrection {
    let sampled = sample_quasi_steady(blade, op, response);
    let mut values = vec![[0.0; 3]; blade.stations().len() * SAMPLES];
    march_periodic(blade, model, &sampled, |station, k, unsteady| {
        if let Some((lb_input, _, coefficients)) = unsteady {
            let (qs, input) = &sampled[k][station];
            values[station * SAMPLES + k] = correction_of(blade.stations()[station].aero(), input, qs, lb_input, coefficients);
        }
    });
    let reference = sampled.iter().flatten().map(|(l, _)| l.force.z.abs()).fold(0.0, f64::max).max(f64::MIN_POSITIVE);
    AirloadCorrection::new(SAMPLES, values, reference, blade.aero().chord)
}

/// The continuous states of `model` (length [`UnsteadyModel::states`]) of every station on the
/// periodic `response`, at each of the azimuths `psi` (rad; the nearest of the [`SAMPLES`]
/// azimuths): `result[azimuth][station]`, `None` where the model does not apply (reverse flow,
/// root cutout). The marching rotor starts from these.
pub fn periodic_states(blade: &ModalBlade, op: &Operating, response: &PeriodicResponse, model: &UnsteadyModel, psi: &[f64]) -> Vec<Vec<Option<Vec<f64>>>> {
    let sampled = sample_quasi_steady(blade, op, response);
    let sample_of = |p: f64| ((p.rem_euclid(TAU) / TAU * SAMPLES as f64).round() as usize) % SAMPLES;
    let mut states = vec![vec![None; blade.stations().len()]; psi.len()];
    march_periodic(blade, model, &sampled, |station, k, unsteady| {
        for (a, p) in psi.iter().enumerate() {
            if sample_of(*p) == k {
                states[a][station] = unsteady.map(|(_, state, _)| {
                    let mut x = vec![0.0; model.states()];
                    state.write_continuous(&mut x);
                    x
                });
            }
        }
    });
    states
}

/// The flow state over the disk along a periodic response: at each of the [`SAMPLES`] azimuths
/// and every aerodynamic station, the angle of attack, the separation point f'' and the vortex
/// lift C_N^v (f'' = 1 and no vortex where the model does not apply or for attached flow).
#[derive(Clone, Debug, PartialEq)]
pub struct StallMap {
    /// Station radii r/R, root to tip.
    pub radius: Vec<f64>,
    /// `alpha[sample][station]` (rad; NaN where the model does not apply).
    pub alpha: Vec<Vec<f64>>,
    /// `separation[sample][station]`.
    pub separation: Vec<Vec<f64>>,
    /// `cn_vortex[sample][station]`.
    pub cn_vortex: Vec<Vec<f64>>,
}

/// The [`StallMap`] of `model` along the periodic `response` of `blade` in condition `op`.
pub fn stall_map(blade: &ModalBlade, op: &Operating, response: &PeriodicResponse, model: &UnsteadyModel) -> StallMap {
    let sampled = sample_quasi_steady(blade, op, response);
    let stations = blade.stations().len();
    let radius = blade.stations().iter().map(|st| st.radius() / blade.beam.radius).collect();
    let mut map =
        StallMap { radius, alpha: vec![vec![f64::NAN; stations]; SAMPLES], separation: vec![vec![1.0; stations]; SAMPLES], cn_vortex: vec![vec![0.0; stations]; SAMPLES] };
    march_periodic(blade, model, &sampled, |station, k, unsteady| {
        if let Some((input, state, _)) = unsteady {
            let (f, v) = state.separation_and_vortex();
            (map.alpha[k][station], map.separation[k][station], map.cn_vortex[k][station]) = (input.alpha, f, v);
        }
    });
    map
}

/// Quasi-steady section loads (without the blade's correction) and kinematics of every station
/// at the [`SAMPLES`] azimuths of the periodic `response`: `result[sample][station]`.
fn sample_quasi_steady(blade: &ModalBlade, op: &Operating, response: &PeriodicResponse) -> Vec<Vec<(SectionLoads, SectionInput)>> {
    let omega = blade.beam.omega;
    (0..SAMPLES)
        .map(|k| {
            let psi = TAU * k as f64 / SAMPLES as f64;
            let (eta, eta_psi) = response.at(psi);
            let q = blade.state(&eta);
            let mut q_t = vec![0.0; q.len()];
            blade.add_modal(&mut q_t, &eta_psi, omega);
            blade
                .section_loads(op, psi, &q, &q_t)
                .into_iter()
                .enumerate()
                .map(|(station, (_, _, mut loads, input))| {
                    if let Some(c) = &blade.airload_correction {
                        let [fy, fz, m] = c.at(station, psi);
                        loads.force.y -= fy;
                        loads.force.z -= fz;
                        loads.moment -= m;
                    }
                    (loads, input)
                })
                .collect()
        })
        .collect()
}

/// Marches the recursive states of every station through [`REVOLUTIONS`] revolutions of the
/// `sampled` kinematics from the steady state of the first input (restarting from steady on
/// leaving reverse flow) and calls `visit(station, sample, state)` over the last revolution,
/// with the model input, state and coefficients where the model applies.
#[expect(clippy::needless_range_loop, reason = "the station indexes the inner rows of the azimuth-major sample table")]
fn march_periodic(
    blade: &ModalBlade,
    model: &UnsteadyModel,
    sampled: &[Vec<(SectionLoads, SectionInput)>],
    mut visit: impl FnMut(usize, usize, Option<(&LbInput, &SectionState, &UnsteadyCoefficients)>),
) {
    let dt = TAU / (SAMPLES as f64 * blade.beam.omega);
    for station in 0..blade.stations().len() {
        let (aero, section) = (blade.stations()[station].aero(), model.section(station));
        let mut state: Option<SectionState> = None;
        for step in 0..REVOLUTIONS * SAMPLES {
            let k = step % SAMPLES;
            let last = step >= (REVOLUTIONS - 1) * SAMPLES;
            match model_input(aero, &sampled[k][station].1) {
                Some(lb_input) => {
                    let s = state.get_or_insert_with(|| section.steady(&lb_input));
                    let coefficients = s.update(section, &lb_input, dt);
                    if last {
                        visit(station, k, Some((&lb_input, s, &coefficients)));
                    }
                }
                None => {
                    state = None;
                    if last {
                        visit(station, k, None);
                    }
                }
            }
        }
    }
}
