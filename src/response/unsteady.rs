//! Leishman-Beddoes unsteady airloads in the periodic response, by "delta airloads" (the loose
//! coupling of comprehensive codes with an aerodynamic model the structural solver does not
//! carry: Tung, Caradonna & Johnson, J. AHS 31(3), 1986; Potsdam et al., J. Aircraft 43(3),
//! 2006).
//!
//! The finite elements in time solve a second-order system; the Leishman-Beddoes states are
//! first order and driven by the section kinematics. Along a given periodic response, the
//! states of every aerodynamic station are marched (the recursive Duhamel form,
//! [`LbDiscreteState::update`]) through [`REVOLUTIONS`] revolutions of [`SAMPLES`] steps from
//! the steady state of the first input; the attached-flow lags decay in a small fraction of a
//! revolution, so the last revolution is periodic. The correction is the Leishman-Beddoes load
//! minus the quasi-steady load of the same kinematics, `dF(station, psi)`, a periodic forcing
//! that the response adds to its quasi-steady loads ([`ModalBlade::airload_correction`]); the
//! caller re-solves and repeats until the correction settles ([`AirloadCorrection::change_from`]).
//! Where the model does not apply the correction is zero: in reverse flow (`U_T <= 0`, where the
//! lags restart from steady on leaving it), inboard of the root cutout, and it fades with the
//! airfoil's attached-flow weight ([`crate::aero::airfoil::attached_weight`]) toward broadside
//! flow.

use std::f64::consts::TAU;

use super::blade::{ModalBlade, Operating};
use super::fet::PeriodicResponse;
use crate::aero::airfoil::attached_weight;
use crate::aero::leishman_beddoes::{self as lb, LbDiscreteState, LbInput, LbOutput, LbParameters};
use crate::aero::{SectionInput, SectionLoads, SectionParameters};

/// Steps of the march over one revolution (2.5 deg).
pub const SAMPLES: usize = 144;
/// Revolutions marched; the last one is kept.
pub const REVOLUTIONS: usize = 3;

/// A periodic correction of the section loads at every aerodynamic station, sampled at
/// `samples` equally spaced azimuths from psi = 0 and interpolated linearly between them.
#[derive(Clone, Debug, PartialEq)]
pub struct AirloadCorrection {
    samples: usize,
    /// `values[station * samples + k]`: `[dF_y, dF_z, dM]` in the blade frame (N/m, N m/m).
    values: Vec<[f64; 3]>,
    /// Largest quasi-steady `|F_z|` over the stations and the revolution (N/m): the scale of
    /// [`Self::change_from`].
    reference: f64,
    /// The chord (m), scale of the moments.
    chord: f64,
}

impl AirloadCorrection {
    /// The correction `[dF_y, dF_z, dM]` of a station at azimuth `psi` (any value; periodic).
    pub fn at(&self, station: usize, psi: f64) -> [f64; 3] {
        let p = psi.rem_euclid(TAU) / TAU * self.samples as f64;
        let k = (p.floor() as usize).min(self.samples - 1);
        let t = p - k as f64;
        let (a, b) = (self.values[station * self.samples + k], self.values[station * self.samples + (k + 1) % self.samples]);
        std::array::from_fn(|i| a[i] + t * (b[i] - a[i]))
    }

    /// Adds the correction of a station at `psi` to its section loads.
    pub(crate) fn add_to(&self, station: usize, psi: f64, loads: &mut SectionLoads) {
        let [fy, fz, m] = self.at(station, psi);
        loads.force.y += fy;
        loads.force.z += fz;
        loads.moment += m;
    }

    /// The largest difference from `other` anywhere, forces relative to the largest
    /// quasi-steady section normal force and moments to that times the chord.
    pub fn change_from(&self, other: &AirloadCorrection) -> f64 {
        let scale = [self.reference, self.reference, self.reference * self.chord];
        self.values.iter().zip(&other.values).flat_map(|(a, b)| (0..3).map(move |i| (a[i] - b[i]).abs() / scale[i])).fold(0.0, f64::max)
    }

    /// The largest correction anywhere, in the units of [`Self::change_from`].
    pub fn size(&self) -> f64 {
        let zero = AirloadCorrection { values: vec![[0.0; 3]; self.values.len()], ..self.clone() };
        self.change_from(&zero)
    }
}

/// The Leishman-Beddoes minus quasi-steady section loads along the periodic `response` of
/// `blade` in flight condition `op` (any correction the blade already carries is taken out of
/// its loads first, so the result replaces it).
pub fn leishman_beddoes_correction(blade: &ModalBlade, op: &Operating, response: &PeriodicResponse, params: &LbParameters) -> AirloadCorrection {
    let sampled = sample_quasi_steady(blade, op, response);
    let mut values = vec![[0.0; 3]; blade.stations.len() * SAMPLES];
    march_periodic(blade, params, &sampled, |station, k, unsteady| {
        if let Some((lb_input, _, out)) = unsteady {
            let (qs, input) = &sampled[k][station];
            values[station * SAMPLES + k] = correction_of(&blade.aero, input, qs, lb_input, out);
        }
    });
    let reference = sampled.iter().flatten().map(|(l, _)| l.force.z.abs()).fold(0.0, f64::max).max(f64::MIN_POSITIVE);
    AirloadCorrection { samples: SAMPLES, values, reference, chord: blade.aero.chord }
}

/// The continuous lag states `y = u - d` (module table of [`crate::aero::leishman_beddoes`]) of
/// every station on the periodic `response`, at each of the azimuths `psi` (rad; the nearest of
/// the [`SAMPLES`] azimuths): `result[azimuth][station]`, `None` where the model does not apply
/// (reverse flow, root cutout). The marching rotor starts from these.
pub fn periodic_lags(blade: &ModalBlade, op: &Operating, response: &PeriodicResponse, params: &LbParameters, psi: &[f64]) -> Vec<Vec<Option<[f64; lb::STATES]>>> {
    let sampled = sample_quasi_steady(blade, op, response);
    let sample_of = |p: f64| ((p.rem_euclid(TAU) / TAU * SAMPLES as f64).round() as usize) % SAMPLES;
    let mut lags = vec![vec![None; blade.stations.len()]; psi.len()];
    march_periodic(blade, params, &sampled, |station, k, unsteady| {
        for (a, p) in psi.iter().enumerate() {
            if sample_of(*p) == k {
                lags[a][station] = unsteady.map(|(input, state, _)| {
                    let u = input.term_inputs();
                    std::array::from_fn(|i| u[i] - state.deficits[i])
                });
            }
        }
    });
    lags
}

/// The Leishman-Beddoes minus quasi-steady loads `[dF_y, dF_z, dM]` of a section with
/// kinematics `input`, quasi-steady loads `qs`, model input `lb_input` and outputs `out`,
/// faded with the airfoil's attached-flow weight toward broadside flow.
pub(crate) fn correction_of(aero: &SectionParameters, input: &SectionInput, qs: &SectionLoads, lb_input: &LbInput, out: &LbOutput) -> [f64; 3] {
    let unsteady = lb::section_loads(aero, input, lb_input, out);
    let w = attached_weight(lb_input.alpha);
    [w * (unsteady.force.y - qs.force.y), w * (unsteady.force.z - qs.force.z), w * (unsteady.moment - qs.moment)]
}

/// The model input of a section where the model applies: forward flow, outboard of the root
/// cutout.
pub(crate) fn model_input(aero: &SectionParameters, input: &SectionInput) -> Option<LbInput> {
    (input.r >= aero.options.root_cutout).then(|| LbInput::from_section(aero, input)).flatten()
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
/// with the model input, state and outputs where the model applies.
fn march_periodic(blade: &ModalBlade, params: &LbParameters, sampled: &[Vec<(SectionLoads, SectionInput)>], mut visit: impl FnMut(usize, usize, Option<(&LbInput, &LbDiscreteState, &LbOutput)>)) {
    let dt = TAU / (SAMPLES as f64 * blade.beam.omega);
    for station in 0..blade.stations.len() {
        let mut state: Option<LbDiscreteState> = None;
        for step in 0..REVOLUTIONS * SAMPLES {
            let k = step % SAMPLES;
            let last = step >= (REVOLUTIONS - 1) * SAMPLES;
            match model_input(&blade.aero, &sampled[k][station].1) {
                Some(lb_input) => {
                    let s = state.get_or_insert_with(|| LbDiscreteState::steady(&lb_input));
                    let out = s.update(params, &lb_input, dt);
                    if last {
                        visit(station, k, Some((&lb_input, s, &out)));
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
