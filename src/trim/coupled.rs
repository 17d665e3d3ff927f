//! The coupled free-flight propulsive trim (Smith & Chopra 1993, "Coupled Trim Solution"): the
//! six vehicle equilibrium equations and the momentum balance of the inflow, solved together
//! for the main rotor collective and cyclics, the tail rotor collective, the two shaft tilts and
//! the mean induced inflow, with the rotor forces from the elastic periodic blade response at
//! every evaluation (finite elements in time, warm-started from the previous response and, if
//! that fails, started again from rest).
//!
//! Inflow: Drees' linear distribution about the mean induced inflow `lambda_i`, whose residual
//! is Glauert's balance `lambda_i - C_T / (2 sqrt(mu^2 + lambda^2))` with the rotor's own C_T.
//! The free stream seen by the shaft: `mu = V cos(alpha_s) / (Omega R)` in the disk plane along
//! +x_H and `V sin(alpha_s) cos(phi_s) / (Omega R)` down through the disk; its small lateral
//! in-plane component `V sin(alpha_s) sin(phi_s)` is neglected.
//!
//! Also the wind-tunnel trim of an isolated rotor at a given shaft tilt ([`TrimProblem::solve_wind_tunnel`])
//! and, with either, unsteady airloads (Leishman-Beddoes attached flow or dynamic stall) by
//! delta airloads ([`crate::response::unsteady`]): trim with the current correction, recompute the correction
//! along the trimmed response, repeat until it changes by less than [`AIRLOAD_TOLERANCE`].

use std::cell::RefCell;
use std::sync::Arc;

use nalgebra::DMatrix;

use crate::aero::AeroModel;
use crate::case::Case;
use crate::inflow::DreesInflow;
use crate::response::fet::{FetOptions, NewtonMatrix, PeriodicResponse, solve_periodic, solve_periodic_reusing};
use crate::response::unsteady::airload_correction;
use crate::rotor::blade::{InflowField, ModalBlade, Operating, PitchControls};
use crate::rotor::hub::HubLoads;
use crate::rotor::range::{check_advance_ratio, check_flight_range};
use crate::rotor::unsteady::UnsteadyModel;
use crate::rotor::{RotorModel, collective_guess};

pub use super::error::{TrimCondition, TrimError};
use super::solver::{Iterate, NewtonError, NewtonOptions, Solution, solve_from};
use super::vehicle::{Equilibrium, FlightCondition, TrimControls, Vehicle};

/// Names of the seven free-flight trim equations, in order.
pub const EQUATIONS: [&str; 7] = ["Fx / W", "Fy / W", "Fz / W", "Mx / WR", "My / WR", "Mz / WR", "inflow"];

/// The delta-airloads iteration stops when the correction changes by less than this, relative
/// to the largest quasi-steady section normal force (moments: times the chord).
pub const AIRLOAD_TOLERANCE: f64 = 1e-3;
/// Trims allowed in the delta-airloads iteration.
pub const AIRLOAD_PASSES: usize = 60;

/// What the wind-tunnel trim zeroes besides the thrust error.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TunnelTarget {
    /// The tip flap's first harmonics (1c, 1s): no tip-path-plane tilt relative to the shaft.
    Flapping,
    /// The mean hub roll and pitch moments.
    HubMoments,
}

/// A wind-tunnel trim: the shaft is held at `alpha_s` (rad, + forward, free stream down
/// through the disk) with no lateral tilt, and the collective and cyclics are found for the
/// thrust coefficient `thrust_coefficient` (C_T = T / (rho pi R^2 (Omega R)^2)) and the target.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WindTunnel {
    /// Shaft tilt (rad).
    pub alpha_s: f64,
    /// Thrust coefficient to reach.
    pub thrust_coefficient: f64,
    /// The other two targets.
    pub target: TunnelTarget,
}

impl WindTunnel {
    /// Names of the four equations, in order.
    pub fn equations(&self) -> Vec<&'static str> {
        match self.target {
            TunnelTarget::Flapping => vec!["C_T / C_T* - 1", "w_1c / R", "w_1s / R", "inflow"],
            TunnelTarget::HubMoments => vec!["C_T / C_T* - 1", "Mx / TR", "My / TR", "inflow"],
        }
    }
}

/// One residual evaluation: residuals, flight condition, response, mean hub loads.
#[derive(Clone)]
struct Evaluation {
    residuals: Vec<f64>,
    operating: Operating,
    response: PeriodicResponse,
    hub: HubLoads,
}

/// A converged trim.
#[derive(Clone, Debug)]
pub struct TrimSolution {
    /// Controls and shaft attitudes (rad; the wind-tunnel trim has no tail rotor and no
    /// lateral tilt).
    pub controls: TrimControls,
    /// Mean induced inflow ratio.
    pub induced_inflow: f64,
    /// The flight condition of the blade.
    pub operating: Operating,
    /// The blade as trimmed: the problem's blade with the airload correction of the
    /// Leishman-Beddoes iteration (none for quasi-steady aerodynamics). Loads and deflections
    /// of the response are to be evaluated with it.
    pub blade: ModalBlade,
    /// The blade's periodic response at the trim.
    pub response: PeriodicResponse,
    /// Hub loads averaged over one revolution (N, N m, frame H).
    pub mean_hub_loads: HubLoads,
    /// The vehicle balance at the trim (free flight only).
    pub equilibrium: Option<Equilibrium>,
    /// Names of the equations.
    pub equations: Vec<&'static str>,
    /// Residuals of the equations at the trim.
    pub residuals: Vec<f64>,
    /// Every Newton iterate (of the last trim of a delta-airloads iteration).
    pub history: Vec<Iterate>,
    /// Rotor response solutions computed (residual evaluations, all trims).
    pub evaluations: usize,
    /// The change of the airload correction at each pass of the delta-airloads iteration
    /// (empty for quasi-steady aerodynamics).
    pub airload_changes: Vec<f64>,
}

/// A rotor ready to trim: the rotor model in a flight condition and, for the free-flight trim,
/// the vehicle around it.
pub struct TrimProblem {
    rotor: RotorModel,
    vehicle: Option<Vehicle>,
    flight: FlightCondition,
    fet: FetOptions,
    aero: AeroModel,
    unsteady: Option<UnsteadyModel>,
    inflow_gradients: Option<(f64, f64)>,
}

impl TrimProblem {
    /// The trim problem of `rotor` at advance ratio `mu` (V / Omega R), without a vehicle (the
    /// wind-tunnel trim; [`Self::with_vehicle`] for the free-flight trim), quasi-steady
    /// aerodynamics, the default time discretization.
    pub fn new(rotor: RotorModel, mu: f64) -> Result<Self, TrimError> {
        check_advance_ratio(mu).map_err(|reason| TrimError::Case { case: rotor.name().to_string(), reason })?;
        let flight = FlightCondition { airspeed: mu * rotor.tip_speed(), density: rotor.density(), omega: rotor.omega() };
        Ok(Self { rotor, vehicle: None, flight, fet: FetOptions::default(), aero: AeroModel::QuasiSteady, unsteady: None, inflow_gradients: None })
    }

    /// The trim problem of a case at advance ratio `mu`, air density `density` and `modes`
    /// blade modes: its rotor model ([`RotorModel::from_case`]) and its vehicle, if it has one
    /// (a case without a `[vehicle]` table trims in the wind tunnel only).
    pub fn from_case(case: &Case, mu: f64, density: f64, modes: usize) -> Result<Self, TrimError> {
        let problem = Self::new(RotorModel::from_case(case, density, modes)?, mu)?;
        Ok(match case.vehicle.clone() {
            Some(vehicle) => problem.with_vehicle(vehicle),
            None => problem,
        })
    }

    /// The problem with the helicopter `vehicle` around the rotor, for the free-flight trim.
    pub fn with_vehicle(self, vehicle: Vehicle) -> Self {
        Self { vehicle: Some(vehicle), ..self }
    }

    /// The rotor model.
    pub fn rotor(&self) -> &RotorModel {
        &self.rotor
    }

    /// The blade reduced to its modes.
    pub fn blade(&self) -> &ModalBlade {
        self.rotor.blade()
    }

    /// The helicopter, if the problem has one.
    pub fn vehicle(&self) -> Option<&Vehicle> {
        self.vehicle.as_ref()
    }

    /// The flight condition.
    pub fn flight(&self) -> &FlightCondition {
        &self.flight
    }

    /// The time discretization of the response.
    pub fn fet(&self) -> &FetOptions {
        &self.fet
    }

    /// Sets the time discretization of the response.
    pub fn set_fet(&mut self, fet: FetOptions) {
        self.fet = fet;
    }

    /// The section aerodynamics.
    pub fn aero(&self) -> AeroModel {
        self.aero
    }

    /// The unsteady section model of the aerodynamics (none for quasi-steady).
    pub fn unsteady(&self) -> Option<&UnsteadyModel> {
        self.unsteady.as_ref()
    }

    /// Sets the section aerodynamics; dynamic stall needs the rotor's dynamic-stall constants.
    pub fn set_aero(&mut self, aero: AeroModel) -> Result<(), TrimError> {
        self.unsteady = self.rotor.unsteady_model(aero).map_err(|reason| TrimError::Case { case: self.rotor.name().to_string(), reason })?;
        self.aero = aero;
        Ok(())
    }

    /// Drees' gradients `(kx, ky)` held at these values in forward flight, in place of Drees'
    /// formulas (`None`, the default): a trim about another inflow distribution, such as the
    /// Pitt-Peters harmonics the marching rotor settles on (docs/stability.md).
    pub fn inflow_gradients(&self) -> Option<(f64, f64)> {
        self.inflow_gradients
    }

    /// Sets the gradients of [`Self::inflow_gradients`].
    pub fn set_inflow_gradients(&mut self, gradients: Option<(f64, f64)>) {
        self.inflow_gradients = gradients;
    }

    /// Sets the weight so that the thrust coefficient over solidity at the trim is about
    /// `ct_over_sigma` (exactly, when the rotor carries the whole weight along the shaft).
    pub fn set_thrust_over_solidity(&mut self, ct_over_sigma: f64) -> Result<(), TrimError> {
        let weight =
            self.rotor.thrust_at_loading(self.advance_ratio(), ct_over_sigma, "the thrust target").map_err(|reason| TrimError::Case { case: "--ct-sigma".into(), reason })?;
        self.vehicle_mut()?.weight = weight;
        Ok(())
    }

    /// The vehicle, or the error of a free-flight trim without one.
    fn vehicle_mut(&mut self) -> Result<&mut Vehicle, TrimError> {
        let case = self.rotor.name().to_string();
        self.vehicle.as_mut().ok_or(TrimError::Case { case, reason: "the case has no [vehicle] table".into() })
    }

    /// The advance ratio V / (Omega R) of the flight condition.
    pub fn advance_ratio(&self) -> f64 {
        self.flight.airspeed / (self.flight.omega * self.rotor.radius())
    }

    /// The flight condition of the problem as a failure report states it, at thrust
    /// coefficient `ct`.
    fn condition(&self, ct: f64) -> TrimCondition {
        TrimCondition { mu: self.advance_ratio(), ct_over_sigma: ct / self.rotor.solidity(), modes: self.blade().mode_count(), aero: self.aero }
    }

    /// The blade's flight condition for the seven free-flight unknowns `x` (controls,
    /// attitudes, induced inflow).
    fn operating(&self, x: &[f64]) -> Result<Operating, TrimError> {
        let c = TrimControls::from_array([x[0], x[1], x[2], x[3], x[4], x[5]]);
        let tip = self.rotor.tip_speed();
        let mu = self.flight.airspeed * c.alpha_s.cos() / tip;
        let lambda = self.flight.airspeed * c.alpha_s.sin() * c.phi_s.cos() / tip + x[6];
        let inflow = if mu > 1e-9 {
            let drees = DreesInflow::new(mu, lambda, x[6]).map_err(|e| TrimError::Evaluation(e.to_string()))?;
            InflowField::Drees(match self.inflow_gradients {
                Some((kx, ky)) => DreesInflow { kx, ky, ..drees },
                None => drees,
            })
        } else {
            InflowField::Uniform(lambda)
        };
        Ok(Operating { mu, wind_azimuth: 0.0, inflow, controls: PitchControls { theta_75: c.theta_75, theta_1c: c.theta_1c, theta_1s: c.theta_1s } })
    }

    /// Hub loads averaged over a revolution from 12 azimuths (exact for the 0th harmonic of
    /// a 4-bladed rotor's loads up to harmonic 11).
    pub fn mean_hub_loads(&self, blade: &ModalBlade, op: &Operating, response: &PeriodicResponse) -> HubLoads {
        let n = 12;
        let sum = (0..n).map(|k| blade.hub_loads(op, response, self.rotor.blades(), std::f64::consts::TAU * (k as f64 + 0.5) / n as f64)).fold(HubLoads::default(), |a, b| a + b);
        HubLoads { force: sum.force / n as f64, moment: sum.moment / n as f64 }
    }

    /// Glauert's momentum balance `lambda_i - C_T / (2 sqrt(mu^2 + lambda^2))`.
    fn inflow_residual(&self, induced: f64, op: &Operating, hub: &HubLoads) -> f64 {
        let lambda = match op.inflow {
            InflowField::Drees(d) => d.free + d.induced,
            InflowField::Uniform(l) => l,
        };
        induced - hub.force.z / self.rotor.thrust_scale() / (2.0 * (op.mu * op.mu + lambda * lambda).sqrt())
    }

    /// Solves the free-flight propulsive trim from the momentum-theory starting point.
    pub fn solve(&self, options: &NewtonOptions) -> Result<TrimSolution, TrimError> {
        self.solve_from(&self.starting_point()?, options)
    }

    /// Solves the free-flight propulsive trim from `start` (the seven unknowns of
    /// [`EQUATIONS`]' order: theta_75, theta_1c, theta_1s, theta_tail, alpha_s, phi_s, lambda_i).
    pub fn solve_from(&self, start: &[f64], options: &NewtonOptions) -> Result<TrimSolution, TrimError> {
        let vehicle = self.vehicle.as_ref().ok_or_else(|| TrimError::Case { case: self.rotor.name().to_string(), reason: "the case has no [vehicle] table".into() })?;
        let loading = self.rotor.loading(vehicle.weight);
        check_flight_range(self.advance_ratio(), loading, "the [vehicle] weight").map_err(|reason| TrimError::Case { case: self.rotor.name().to_string(), reason })?;
        let residuals = |x: &[f64], op: &Operating, _: &ModalBlade, _: &PeriodicResponse, hub: &HubLoads| {
            let controls = TrimControls::from_array([x[0], x[1], x[2], x[3], x[4], x[5]]);
            let mut r = vehicle.equilibrium(&controls, &self.flight, hub).scaled(vehicle.weight, self.rotor.radius()).to_vec();
            r.push(self.inflow_residual(x[6], op, hub));
            r
        };
        let condition = self.condition(vehicle.weight / self.rotor.thrust_scale());
        let mut s = self.with_airloads(start, options, &EQUATIONS, &condition, |x| self.operating(x), residuals)?;
        s.controls = TrimControls::from_array(std::array::from_fn(|i| s.history.last().map_or(start[i], |h| h.x[i])));
        s.induced_inflow = s.history.last().map_or(start[6], |h| h.x[6]);
        s.equilibrium = Some(vehicle.equilibrium(&s.controls, &self.flight, &s.mean_hub_loads));
        Ok(s)
    }

    /// Solves the wind-tunnel trim (unknowns theta_75, theta_1c, theta_1s, lambda_i) at the
    /// problem's advance ratio `V / (Omega R)`.
    pub fn solve_wind_tunnel(&self, tunnel: &WindTunnel, options: &NewtonOptions) -> Result<TrimSolution, TrimError> {
        let bad = |reason: String| TrimError::Case { case: "wind tunnel".into(), reason };
        let what = format!("the thrust target C_T = {}", tunnel.thrust_coefficient);
        check_flight_range(self.advance_ratio(), tunnel.thrust_coefficient / self.rotor.solidity(), &what).map_err(bad)?;
        if !(tunnel.alpha_s.abs() < 0.5) {
            return Err(bad(format!("shaft tilt |alpha_s| = {} rad must be below 0.5", tunnel.alpha_s)));
        }
        let full = |x: &[f64]| [x[0], x[1], x[2], 0.0, tunnel.alpha_s, 0.0, x[3]];
        let thrust = tunnel.thrust_coefficient * self.rotor.thrust_scale();
        let radius = self.rotor.radius();
        let residuals = |x: &[f64], op: &Operating, blade: &ModalBlade, response: &PeriodicResponse, hub: &HubLoads| {
            let (a, b) = match tunnel.target {
                TunnelTarget::Flapping => tip_flap_first_harmonic(blade, response),
                TunnelTarget::HubMoments => (hub.moment.x / thrust, hub.moment.y / thrust),
            };
            vec![hub.force.z / thrust - 1.0, a / radius, b / radius, self.inflow_residual(x[3], op, hub)]
        };
        let ct = tunnel.thrust_coefficient;
        let mu = self.flight.airspeed / (self.flight.omega * radius);
        let lambda_i = crate::inflow::glauert_inflow(ct, mu, 0.0).map(|m| m.lambda_induced).unwrap_or((0.5 * ct).sqrt());
        let start = [collective_guess(ct, self.rotor.solidity(), self.rotor.lift_slope()), 0.0, 0.0, lambda_i];
        let equations = tunnel.equations();
        let mut s = self.with_airloads(&start, options, &equations, &self.condition(ct), |x| self.operating(&full(x)), residuals)?;
        let x = s.history.last().map_or(start.to_vec(), |h| h.x.clone());
        s.controls = TrimControls { theta_75: x[0], theta_1c: x[1], theta_1s: x[2], theta_tail: 0.0, alpha_s: tunnel.alpha_s, phi_s: 0.0 };
        s.induced_inflow = x[3];
        Ok(s)
    }

    /// The trim with the problem's aerodynamics: one Newton trim for quasi-steady; for
    /// Leishman-Beddoes the delta-airloads iteration, each trim starting from the last one's
    /// unknowns and Jacobian.
    fn with_airloads<O, R>(
        &self,
        start: &[f64],
        options: &NewtonOptions,
        equations: &[&'static str],
        condition: &TrimCondition,
        operating: O,
        residuals: R,
    ) -> Result<TrimSolution, TrimError>
    where
        O: Fn(&[f64]) -> Result<Operating, TrimError>,
        R: Fn(&[f64], &Operating, &ModalBlade, &PeriodicResponse, &HubLoads) -> Vec<f64>,
    {
        let mut blade = self.blade().clone();
        let (mut x, mut jacobian, mut evaluations, mut changes) = (start.to_vec(), None, 0, Vec::new());
        loop {
            let (solution, last) = self.newton(&blade, &x, jacobian, options, equations, condition, &operating, &residuals)?;
            evaluations += solution.evaluations;
            let done = self.unsteady.is_none() || changes.len() + 1 >= AIRLOAD_PASSES || changes.last().is_some_and(|c| *c < AIRLOAD_TOLERANCE);
            if done {
                let converged = self.unsteady.is_none() || changes.last().is_some_and(|c| *c < AIRLOAD_TOLERANCE);
                if !converged {
                    let reason = format!("the {} airload correction still changed by {:.1e} after {AIRLOAD_PASSES} trims", self.aero, changes.last().copied().unwrap_or(f64::NAN));
                    return Err(TrimError::NotConverged { reason, equations: equations.to_vec(), history: solution.history, condition: condition.clone() });
                }
                return Ok(TrimSolution {
                    controls: TrimControls::default(),
                    induced_inflow: 0.0,
                    operating: last.operating,
                    blade,
                    response: last.response,
                    mean_hub_loads: last.hub,
                    equilibrium: None,
                    equations: equations.to_vec(),
                    residuals: last.residuals,
                    history: solution.history,
                    evaluations,
                    airload_changes: changes,
                });
            }
            let model = self.unsteady.as_ref().expect("an unsteady model while correcting");
            let correction = airload_correction(&blade, &last.operating, &last.response, model);
            changes.push(match &blade.airload_correction {
                Some(old) => correction.change_from(old),
                None => correction.size(),
            });
            blade.airload_correction = Some(Arc::new(correction));
            x = solution.x;
            jacobian = solution.jacobian;
        }
    }

    /// One Newton trim of `blade` (its airload correction held fixed) from `start`; the
    /// solution and its last evaluation (kept, not recomputed).
    #[allow(clippy::too_many_arguments)]
    fn newton<O, R>(
        &self,
        blade: &ModalBlade,
        start: &[f64],
        jacobian: Option<DMatrix<f64>>,
        options: &NewtonOptions,
        equations: &[&'static str],
        condition: &TrimCondition,
        operating: &O,
        residuals: &R,
    ) -> Result<(Solution, Evaluation), TrimError>
    where
        O: Fn(&[f64]) -> Result<Operating, TrimError>,
        R: Fn(&[f64], &Operating, &ModalBlade, &PeriodicResponse, &HubLoads) -> Vec<f64>,
    {
        let warm: RefCell<Option<PeriodicResponse>> = RefCell::new(None);
        let matrix: RefCell<Option<NewtonMatrix>> = RefCell::new(None);
        let last: RefCell<Option<(Vec<f64>, Evaluation)>> = RefCell::new(None);
        let evaluate = |x: &[f64]| -> Result<Evaluation, TrimError> {
            let op = operating(x)?;
            let problem = blade.problem(&op);
            // Warm start from the last response and its Newton matrix; should that fail, once
            // more from rest.
            let response = solve_periodic_reusing(&problem, &self.fet, warm.borrow().as_ref(), &mut matrix.borrow_mut())
                .or_else(|_| solve_periodic(&problem, &FetOptions { max_iterations: 100, ..self.fet.clone() }, None))
                .map_err(|e| TrimError::Evaluation(e.to_string()))?;
            let hub = self.mean_hub_loads(blade, &op, &response);
            let r = residuals(x, &op, blade, &response, &hub);
            *warm.borrow_mut() = Some(response.clone());
            let evaluation = Evaluation { residuals: r, operating: op, response, hub };
            *last.borrow_mut() = Some((x.to_vec(), evaluation.clone()));
            Ok(evaluation)
        };
        let solution = solve_from(start, jacobian, options, |x| {
            evaluate(x).map(|e| e.residuals).map_err(|e| match e {
                TrimError::Evaluation(message) => message,
                other => other.to_string(),
            })
        });
        let solution = match solution {
            Ok(s) => s,
            Err(NewtonError::NotConverged { reason, history }) => {
                return Err(TrimError::NotConverged { reason, equations: equations.to_vec(), history, condition: condition.clone() });
            }
            Err(NewtonError::Evaluation { iteration, source, history }) => {
                let reason = format!("the rotor response failed at iteration {iteration}: {source}");
                return Err(TrimError::NotConverged { reason, equations: equations.to_vec(), history, condition: condition.clone() });
            }
        };
        let kept = last.borrow_mut().take().filter(|(x, _)| *x == solution.x).map(|(_, e)| e);
        let evaluation = match kept {
            Some(evaluation) => evaluation,
            None => evaluate(&solution.x)?,
        };
        Ok((solution, evaluation))
    }

    /// Momentum theory for the collective and inflow, the drag-over-weight shaft tilt, zero
    /// cyclic, and a tail rotor collective of 0.1 rad; an error without a vehicle.
    pub fn starting_point(&self) -> Result<Vec<f64>, TrimError> {
        let vehicle = self.vehicle.as_ref().ok_or_else(|| TrimError::Case { case: self.rotor.name().to_string(), reason: "the case has no [vehicle] table".into() })?;
        let mu = self.advance_ratio();
        let ct = vehicle.weight / self.rotor.thrust_scale();
        let lambda_i = crate::inflow::glauert_inflow(ct, mu, 0.0).map(|m| m.lambda_induced).unwrap_or((0.5 * ct).sqrt());
        let drag = 0.5 * self.flight.density * self.flight.airspeed.powi(2) * vehicle.flat_plate_area;
        Ok(vec![collective_guess(ct, self.rotor.solidity(), self.rotor.lift_slope()), 0.0, 0.0, 0.1, drag / vehicle.weight, 0.0, lambda_i])
    }
}

/// Cosine and sine first harmonics of the tip flap (m) over a revolution, from 24 azimuths.
fn tip_flap_first_harmonic(blade: &ModalBlade, response: &PeriodicResponse) -> (f64, f64) {
    let n = 24;
    let flap: Vec<f64> = (0..n).map(|k| blade.tip(&blade.state(&response.at(std::f64::consts::TAU * k as f64 / n as f64).0)).flap).collect();
    crate::loads::harmonics::harmonic(&flap, 1)
}
