//! The unsteady correction of the quasi-steady section loads, as the blade equations add it:
//! a periodic table of delta airloads ([`AirloadCorrection`], from the periodic response's
//! iteration, [`crate::response::unsteady`]) or the loads of the section's own states (the
//! marching rotor), of either unsteady model ([`UnsteadyModel`]: Leishman-Beddoes attached
//! flow, or Beddoes-Leishman dynamic stall over it). Where the model does not apply the
//! correction is zero: in reverse flow, inboard of the root cutout, and it fades with the
//! airfoil's attached-flow weight ([`crate::aero::airfoil::attached_weight`]) toward broadside
//! flow.
//!
//! A section's state is the continuous one of its model (docs/aero.md, sections 4 and 5): the
//! eight attached-flow lags `y`, then for dynamic stall `[C_N', f'', C_N^v, tau_v]`.

use std::f64::consts::TAU;

use crate::aero::airfoil::attached_weight;
use crate::aero::dynamic_stall::{self as ds, DsContinuousState, DsDiscreteState, DynamicStallParameters};
use crate::aero::leishman_beddoes::{self as lb, LbContinuousState, LbDiscreteState, LbInput, LbParameters, UnsteadyCoefficients};
use crate::aero::{AeroModel, SectionInput, SectionLoads, SectionParameters};

/// The most states a section carries (dynamic stall's).
pub const MAX_STATES: usize = ds::STATES;

/// Names of the dynamic-stall model's separated-flow states, after the eight lags `y<i>`.
const SEPARATED_NAMES: [&str; 4] = ["cn_lagged", "separation", "cn_vortex", "vortex_time"];

/// The unsteady section model the blade equations carry: one model for the blade, with each
/// aerodynamic station's parameters (its chord and lift slope), root to tip.
#[derive(Clone, Debug, PartialEq)]
pub enum UnsteadyModel {
    /// Leishman-Beddoes attached flow.
    Attached(Vec<LbParameters>),
    /// Beddoes-Leishman dynamic stall over the attached flow.
    DynamicStall(Vec<DynamicStallParameters>),
}

/// One station's unsteady section model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SectionModel<'a> {
    /// Leishman-Beddoes attached flow.
    Attached(&'a LbParameters),
    /// Beddoes-Leishman dynamic stall over the attached flow.
    DynamicStall(&'a DynamicStallParameters),
}

/// One section's discrete state of either model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SectionState {
    /// Leishman-Beddoes attached flow.
    Attached(LbDiscreteState),
    /// Beddoes-Leishman dynamic stall.
    DynamicStall(DsDiscreteState),
}

impl UnsteadyModel {
    /// The model of aerodynamics `aero` (none for quasi-steady), from the stations' attached-flow
    /// parameters and dynamic-stall models (if the rotor has them); the error says what is missing.
    pub fn of(aero: AeroModel, attached: &[LbParameters], stall: Option<&[DynamicStallParameters]>) -> Result<Option<Self>, String> {
        match aero {
            AeroModel::QuasiSteady => Ok(None),
            AeroModel::LeishmanBeddoes => Ok(Some(Self::Attached(attached.to_vec()))),
            AeroModel::DynamicStall => stall.map(|p| Some(Self::DynamicStall(p.to_vec()))).ok_or_else(|| {
                "`--aero dynamic-stall` needs the section's dynamic-stall constants: add `stall = \"naca0012\"` (or a constants file) to the case's [rotor] table".to_string()
            }),
        }
    }

    /// The model of station `station`.
    pub fn section(&self, station: usize) -> SectionModel<'_> {
        match self {
            Self::Attached(p) => SectionModel::Attached(&p[station]),
            Self::DynamicStall(p) => SectionModel::DynamicStall(&p[station]),
        }
    }

    /// Number of states of one section.
    pub fn states(&self) -> usize {
        match self {
            Self::Attached(_) => lb::STATES,
            Self::DynamicStall(_) => ds::STATES,
        }
    }

    /// Name of state `i` of a section: `y<i>` for the lags, then the separated-flow states.
    pub fn state_name(&self, i: usize) -> String {
        if i < lb::STATES { format!("y{i}") } else { SEPARATED_NAMES[i - lb::STATES].to_string() }
    }
}

impl SectionModel<'_> {
    /// The attached-flow parameters.
    pub fn attached(&self) -> &LbParameters {
        match self {
            Self::Attached(p) => p,
            Self::DynamicStall(p) => &p.attached,
        }
    }

    /// The discrete state at rest at constant input `input`.
    pub fn steady(&self, input: &LbInput) -> SectionState {
        match self {
            Self::Attached(_) => SectionState::Attached(LbDiscreteState::steady(input)),
            Self::DynamicStall(p) => SectionState::DynamicStall(DsDiscreteState::steady(p, input)),
        }
    }

    /// The discrete state of the continuous state `x` (length [`UnsteadyModel::states`]) at
    /// input `input`.
    pub fn discrete(&self, input: &LbInput, x: &[f64]) -> SectionState {
        match self {
            Self::Attached(_) => SectionState::Attached(LbDiscreteState::from_continuous(input, &LbContinuousState(nalgebra::SVector::from_column_slice(x)))),
            Self::DynamicStall(p) => SectionState::DynamicStall(DsDiscreteState::from_continuous(p, input, &DsContinuousState(nalgebra::SVector::from_column_slice(x)))),
        }
    }

    /// The coefficients and, into `rates`, the time derivative (1/s) of the continuous state
    /// `x` at input `input`.
    pub fn continuous(&self, input: &LbInput, x: &[f64], rates: &mut [f64]) -> UnsteadyCoefficients {
        match self {
            Self::Attached(p) => {
                let state = LbContinuousState(nalgebra::SVector::from_column_slice(x));
                rates.copy_from_slice(lb::derivative(p, input, &state).0.as_slice());
                (&lb::outputs(p, input, &state)).into()
            }
            Self::DynamicStall(p) => {
                let state = DsContinuousState(nalgebra::SVector::from_column_slice(x));
                rates.copy_from_slice(ds::derivative(p, input, &state).0.as_slice());
                (&ds::outputs(p, input, &state)).into()
            }
        }
    }
}

impl SectionState {
    /// Advances one step of `dt` seconds to input `input` (first-order hold) and returns the
    /// coefficients there.
    pub fn update(&mut self, model: SectionModel<'_>, input: &LbInput, dt: f64) -> UnsteadyCoefficients {
        match (self, model) {
            (Self::Attached(s), SectionModel::Attached(p)) => (&s.update(p, input, dt)).into(),
            (Self::DynamicStall(s), SectionModel::DynamicStall(p)) => (&s.update(p, input, dt)).into(),
            _ => unreachable!("a section state of one model advanced by the other"),
        }
    }

    /// The continuous state at the input of the last step, into `x` (length
    /// [`UnsteadyModel::states`]).
    pub fn write_continuous(&self, x: &mut [f64]) {
        match self {
            Self::Attached(s) => x.copy_from_slice(s.continuous().0.as_slice()),
            Self::DynamicStall(s) => x.copy_from_slice(s.continuous().0.as_slice()),
        }
    }

    /// The separation point f'' and vortex lift C_N^v (1 and 0 for attached flow).
    pub fn separation_and_vortex(&self) -> (f64, f64) {
        match self {
            Self::Attached(_) => (1.0, 0.0),
            Self::DynamicStall(s) => (s.separated[1].clamp(0.0, 1.0), s.separated[2]),
        }
    }
}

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
    /// The correction `values[station * samples + k]` at `samples` azimuths per revolution, with
    /// the scales of [`Self::change_from`]: the largest quasi-steady `|F_z|` (N/m) and the chord (m).
    pub(crate) fn new(samples: usize, values: Vec<[f64; 3]>, reference: f64, chord: f64) -> Self {
        Self { samples, values, reference, chord }
    }

    /// The correction `[dF_y, dF_z, dM]` of a station at azimuth `psi` (any value; periodic).
    pub fn at(&self, station: usize, psi: f64) -> [f64; 3] {
        let p = psi.rem_euclid(TAU) / TAU * self.samples as f64;
        let k = (p.floor() as usize).min(self.samples - 1);
        let t = p - k as f64;
        let (a, b) = (self.values[station * self.samples + k], self.values[station * self.samples + (k + 1) % self.samples]);
        std::array::from_fn(|i| a[i] + t * (b[i] - a[i]))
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

/// The unsteady minus quasi-steady loads `[dF_y, dF_z, dM]` of a section with kinematics
/// `input`, quasi-steady loads `qs`, model input `lb_input` and model coefficients
/// `coefficients`, faded with the airfoil's attached-flow weight toward broadside flow.
pub(crate) fn correction_of(aero: &SectionParameters, input: &SectionInput, qs: &SectionLoads, lb_input: &LbInput, coefficients: &UnsteadyCoefficients) -> [f64; 3] {
    let unsteady = lb::section_loads(aero, input, lb_input, coefficients);
    let w = attached_weight(lb_input.alpha);
    [w * (unsteady.force.y - qs.force.y), w * (unsteady.force.z - qs.force.z), w * (unsteady.moment - qs.moment)]
}

/// The model input of a section where the model applies: forward flow, outboard of the root
/// cutout.
pub(crate) fn model_input(aero: &SectionParameters, input: &SectionInput) -> Option<LbInput> {
    (input.r >= aero.options.root_cutout).then(|| LbInput::from_section(aero, input)).flatten()
}
