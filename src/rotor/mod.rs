//! The rotor model below every driver: the modal blade with its aerodynamics, the
//! Leishman-Beddoes parameters of its section and its dynamic-stall model, the blade count, the solidity and the rotor's
//! scales, built once from a case. The periodic response and trim ([`crate::response`],
//! [`crate::trim`]), the stability analysis ([`crate::stability`]) and the marching rotor
//! ([`crate::sim`]) take a [`RotorModel`] and a flight condition; only the free-flight trim
//! needs the case's vehicle.
//!
//! Scales (docs/conventions.md): the thrust scale `rho pi R^2 (Omega R)^2` (N) turns a thrust
//! into its coefficient `C_T`; the blade loading is `C_T / sigma` with the solidity
//! `sigma = N c / (pi R)`.

pub mod blade;
pub mod equations;
pub mod hub;
pub mod loads;
mod modal_residual;
pub mod mount;
pub mod range;
pub mod unsteady;

use crate::aero::leishman_beddoes::LbParameters;
use std::collections::BTreeMap;

use crate::aero::{AeroModel, Airfoil, DynamicStallParameters, SectionParameters};
use crate::beam::{BeamError, BeamModel, assembly};
use crate::case::{Case, CaseError, RotorSpec};
use blade::ModalBlade;
use unsteady::UnsteadyModel;

/// The blade loading `C_T / sigma` that sets the reference pitch of a case without a
/// `[vehicle]` table: the paper's trim loading (MODEL.md 5, Smith & Chopra 1993).
pub const REFERENCE_LOADING: f64 = 0.07;

/// Errors of building a rotor model; each names the case and what is wrong.
#[derive(Debug, thiserror::Error)]
pub enum RotorError {
    /// The case or a setting cannot make a rotor.
    #[error("{case}: {reason}")]
    Case {
        /// The case's name.
        case: String,
        /// What is wrong.
        reason: String,
    },
    /// The blade's finite element model or its modes could not be built.
    #[error(transparent)]
    Beam(#[from] BeamError),
    /// A file the case names (an airfoil table) could not be read.
    #[error(transparent)]
    File(#[from] CaseError),
}

/// A rotor of identical blades, built once from a case at an air density and a mode count.
#[derive(Clone, Debug)]
pub struct RotorModel {
    name: String,
    blade: ModalBlade,
    unsteady: Vec<LbParameters>,
    stall: Option<Vec<DynamicStallParameters>>,
    blades: usize,
    solidity: f64,
}

impl RotorModel {
    /// The rotor of a case with a `[rotor]` table at air density `density` (kg/m^3) with
    /// `modes` blade modes about the static equilibrium at the reference pitch: the
    /// blade-element momentum collective ([`collective_guess`]) at the case's weight, or at
    /// [`REFERENCE_LOADING`] for a case without a `[vehicle]` table. A trim of the same case,
    /// density and mode count has the same blade.
    pub fn from_case(case: &Case, density: f64, modes: usize) -> Result<Self, RotorError> {
        let bad = |reason: String| RotorError::Case { case: case.name.clone(), reason };
        let rotor = case.rotor.as_ref().ok_or_else(|| bad("the case has no [rotor] table".into()))?;
        if !(density.is_finite() && density > 0.0) {
            return Err(bad(format!("air density {density} kg/m^3 must be positive and finite")));
        }
        let mut beam = BeamModel::from_case(case)?;
        let free = assembly::free_dofs(&beam).len();
        if !(1..=free).contains(&modes) {
            return Err(bad(format!("{modes} blade modes asked for: the blade has {free} free degrees of freedom, give 1 to {free}")));
        }
        let solidity = rotor.solidity(beam.radius);
        let thrust_scale = thrust_scale(density, beam.omega, beam.radius);
        let ct = match &case.vehicle {
            Some(vehicle) => vehicle.weight / thrust_scale,
            None => REFERENCE_LOADING * solidity,
        };
        let library = case.rotor_airfoils()?;
        let table_names = rotor.spanwise.as_ref().map(|t| t.airfoil_names()).unwrap_or_default();
        let fallback = match (rotor.airfoil, table_names.is_empty()) {
            (Some(polynomial), _) => Airfoil::Polynomial(polynomial),
            (None, false) => library[table_names[0]].clone(),
            (None, true) => return Err(bad("the rotor has no airfoil: give `[rotor] airfoil` or an airfoil column in `[rotor.spanwise]`".into())),
        };
        let mut base = SectionParameters::new(rotor.chord, fallback.clone()).map_err(|e| bad(e.to_string()))?;
        base.air_density = density;
        base.options.root_cutout = rotor.root_cutout;
        base.options.compressibility = rotor.compressibility;
        base.options.tip_loss = rotor.tip_loss.for_rotor(rotor.blades, rotor.root_cutout);
        let section_at = |x: f64| spanwise_section(&base, rotor, (&library, &fallback), x);
        let reference = section_at(0.75 * beam.radius);
        beam.collective = collective_guess(ct, solidity, reference.airfoil.lift_slope());
        let blade = ModalBlade::new(beam, modes, section_at)?;
        let unsteady: Vec<LbParameters> = blade
            .stations()
            .iter()
            .map(|st| LbParameters::new(st.aero().chord, st.aero().speed_of_sound, st.aero().airfoil.lift_slope()))
            .collect::<Result<_, _>>()
            .map_err(|e| bad(e.to_string()))?;
        let mach = 0.75 * blade.beam.omega * blade.beam.radius / reference.speed_of_sound;
        let stall = match case.stall_table(mach).map_err(|e| bad(e.to_string()))? {
            Some(table) => Some(
                unsteady.iter().map(|lb| DynamicStallParameters::over_attached(lb.clone(), &table)).collect::<Result<Vec<_>, _>>().map_err(|e| bad(format!("rotor.stall: {e}")))?,
            ),
            None => None,
        };
        Ok(Self { name: case.name.clone(), blade, unsteady, stall, blades: rotor.blades, solidity })
    }

    /// The case's name, for messages.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The blade reduced to its modes, with its aerodynamics.
    pub fn blade(&self) -> &ModalBlade {
        &self.blade
    }

    /// The Leishman-Beddoes parameters of each aerodynamic station's section, root to tip.
    pub fn unsteady(&self) -> &[LbParameters] {
        &self.unsteady
    }

    /// The dynamic-stall model of each station's section (the separated-flow constants over
    /// [`Self::unsteady`]), if the case gives the constants.
    pub fn stall(&self) -> Option<&[DynamicStallParameters]> {
        self.stall.as_deref()
    }

    /// The unsteady section model of aerodynamics `aero` (none for quasi-steady); the error
    /// names the case and what is missing.
    pub fn unsteady_model(&self, aero: AeroModel) -> Result<Option<UnsteadyModel>, String> {
        UnsteadyModel::of(aero, &self.unsteady, self.stall.as_deref()).map_err(|e| format!("{}: {e}", self.name))
    }

    /// Number of blades.
    pub fn blades(&self) -> usize {
        self.blades
    }

    /// Solidity `sigma = N c / (pi R)`.
    pub fn solidity(&self) -> f64 {
        self.solidity
    }

    /// Air density (kg/m^3).
    pub fn density(&self) -> f64 {
        self.blade.aero().air_density
    }

    /// Rotor speed Omega (rad/s).
    pub fn omega(&self) -> f64 {
        self.blade.beam.omega
    }

    /// Rotor radius R (m).
    pub fn radius(&self) -> f64 {
        self.blade.beam.radius
    }

    /// Tip speed `Omega R` (m/s).
    pub fn tip_speed(&self) -> f64 {
        self.omega() * self.radius()
    }

    /// The thrust scale `rho pi R^2 (Omega R)^2` (N): thrust over thrust coefficient.
    pub fn thrust_scale(&self) -> f64 {
        thrust_scale(self.density(), self.omega(), self.radius())
    }

    /// The blade loading `C_T / sigma` of a thrust (N).
    pub fn loading(&self, thrust: f64) -> f64 {
        thrust / self.thrust_scale() / self.solidity
    }

    /// The thrust (N) of a blade loading `C_T / sigma`, checked against the flight range at
    /// advance ratio `mu` ([`range::check_flight_range`]); the error names `what` set it.
    pub fn thrust_at_loading(&self, mu: f64, ct_over_sigma: f64, what: &str) -> Result<f64, String> {
        range::check_flight_range(mu, ct_over_sigma, what)?;
        Ok(ct_over_sigma * self.solidity * self.thrust_scale())
    }

    /// The incompressible lift slope of the airfoil at 0.75 R (1/rad).
    pub fn lift_slope(&self) -> f64 {
        self.blade.aero().airfoil.lift_slope()
    }
}

/// The aerodynamic section at radius `x` (m) of `rotor`: `base` (the air and the strip-theory
/// options) with the spanwise table's chord, quarter-chord offset and blended airfoil there, the
/// airfoils taken from `library` (which holds every name the table uses); without a table
/// (column), the reference chord (the airfoil `fallback`).
fn spanwise_section(base: &SectionParameters, rotor: &RotorSpec, (library, fallback): (&BTreeMap<String, Airfoil>, &Airfoil), x: f64) -> SectionParameters {
    let table = rotor.spanwise.as_ref();
    let airfoil = match table.and_then(|t| t.airfoils_at(x)) {
        Some((inboard, outboard, weight)) => Airfoil::blend(&library[inboard], &library[outboard], weight),
        None => fallback.clone(),
    };
    SectionParameters {
        chord: table.and_then(|t| t.chord_at(x)).unwrap_or(rotor.chord),
        axis_aft_of_quarter_chord: table.map_or(base.axis_aft_of_quarter_chord, |t| t.quarter_chord_y_at(x)),
        airfoil,
        ..base.clone()
    }
}

/// `rho pi R^2 (Omega R)^2` (N) at density `density`, rotor speed `omega` and radius `radius`.
pub fn thrust_scale(density: f64, omega: f64, radius: f64) -> f64 {
    let tip = omega * radius;
    density * std::f64::consts::PI * radius.powi(2) * tip * tip
}

/// Blade-element momentum collective at 0.75 R for thrust coefficient `ct`:
/// `6 C_T / (sigma a) + (3/2) sqrt(C_T / 2)` (Johnson, *Helicopter Theory*, 1980, Sec. 2.4).
pub fn collective_guess(ct: f64, solidity: f64, lift_slope: f64) -> f64 {
    6.0 * ct / (solidity * lift_slope) + 1.5 * (0.5 * ct).sqrt()
}
