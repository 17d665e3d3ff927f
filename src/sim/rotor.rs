//! The marching rotor: state layout, derivatives, integration and outputs (docs/sim.md).

use std::f64::consts::TAU;
use std::sync::Arc;

use nalgebra::Vector3;

use super::rk4::Rk4;
use super::{InflowModel, RotorInputs, RotorOutputs, RotorSpeed, SimError, SimOptions};
use crate::aero::dynamic_stall as ds;
use crate::aero::leishman_beddoes::LbInput;
use crate::aero::{SectionInput, SectionLoads};
use crate::case::Case;
use crate::inflow::{DreesInflow, PittPetersInput, PittPetersState, pitt_peters};
use crate::response::unsteady;
use crate::rotor::RotorModel;
use crate::rotor::blade::{InflowField, ModalBlade, Operating, PitchControls, Station};
use crate::rotor::equations::{BladeInputs, BladeOutputs, HubMotion, ModalState, Parts};
use crate::rotor::hub::{self, HubLoads};
use crate::rotor::unsteady::{self as rotor_unsteady, SectionState, UnsteadyModel};
use crate::trim::coupled::TrimSolution;

/// Mean induced inflow ratio a start from rest begins with: the Pitt-Peters mass flow needs
/// flow through the disk, which the still air of a hovering rotor at rest does not give.
const REST_INFLOW: f64 = 1e-3;
/// The largest advance ratio the marching rotor takes (docs/sim.md, "Hub motion").
const MAX_ADVANCE_RATIO: f64 = 0.5;
/// The largest rotor speed the marching rotor takes, over the reference speed (docs/sim.md,
/// "Rotor speed").
const MAX_SPEED_RATIO: f64 = 1.5;

/// What does not change while marching: the blade and the rotor's constants.
struct Model {
    blade: ModalBlade,
    blades: usize,
    /// Loads normalization `rho pi R^2 (Omega R)^2` (N).
    force_scale: f64,
    /// The unsteady section model when the aerodynamics carry its states.
    unsteady: Option<UnsteadyModel>,
    /// One blade's response to a spin-up ([`spin_up`]).
    spin_up: SpinUp,
}

/// One blade's response to a rate of change of the rotor speed at the reference equilibrium,
/// per unit rate (rad/s^2): its modal accelerations (1/s^2 per rad/s^2) and the shaft torque
/// its inertia takes (kg m^2: the blade's polar inertia less the relief of its lag modes).
#[derive(Clone, Debug)]
struct SpinUp {
    accelerations: Vec<f64>,
    inertia: f64,
}

impl Model {
    fn omega(&self) -> f64 {
        self.blade.beam.omega
    }

    fn tip_speed(&self) -> f64 {
        self.blade.beam.omega * self.blade.beam.radius
    }
}

/// A rotor of identical blades marched in time, each blade on its own. `Clone` copies the
/// whole state (the FMU's saved state); the blade model is shared, read only.
#[derive(Clone)]
pub struct Rotor {
    model: Arc<Model>,
    options: SimOptions,
    inputs: RotorInputs,
    /// The rotor speed in force.
    speed: RotorSpeed,
    /// The time it was set (s), from which a prescribed speed changes at its rate.
    speed_time: f64,
    time: f64,
    /// `[blade 1: eta, eta_t, blade 2: ..., lambda0, lambda1s, lambda1c, psi]`, the section
    /// states, then with a drivetrain the rotor speed.
    x: Vec<f64>,
    rk4: Rk4,
    scratch: Scratch,
}

/// Work vectors of one evaluation, kept between steps to avoid allocation; every evaluation
/// overwrites them, so they carry no state.
#[derive(Clone, Debug, Default)]
struct Scratch {
    /// One blade's generalized forces (per rev^2 units, [`BladeOutputs::generalized_forces`]).
    forces: Vec<f64>,
    /// One blade's evaluation of the blade equations.
    outputs: BladeOutputs,
    /// Every blade's modal accelerations (1/s^2), as in the state.
    accelerations: Vec<f64>,
    /// Unsteady model: every station's discrete state at the start of the step (written by the
    /// step's first stage; `None` where the model does not apply), `[blade * stations + station]`.
    section_start: Vec<Option<SectionState>>,
    /// Unsteady model: the time rates of the section states (1/s; zero within a step).
    section_rates: Vec<f64>,
}

/// How the unsteady model's loads are formed at an evaluation (docs/sim.md, "Unsteady
/// section states").
#[derive(Clone, Copy, Debug, PartialEq)]
enum SectionMode {
    /// From the continuous section states of the state vector (outputs, Model Exchange).
    Continuous,
    /// At a stage `elapsed` seconds into a step: the discrete (first-order-hold) form advanced
    /// from the step's start (the section states of the state vector are those of the start);
    /// `elapsed = 0` records the start states.
    Stage { elapsed: f64 },
}

impl Scratch {
    fn sized(&mut self, modes: usize, blades: usize) -> &mut Self {
        self.forces.resize(modes, 0.0);
        self.accelerations.resize(modes * blades, 0.0);
        self
    }
}

/// What the derivatives give at one state besides the modal accelerations: the hub loads of
/// all blades, if asked for, their aerodynamic part, and the inflow rates (1/s).
struct Evaluation {
    hub: Option<HubLoads>,
    aerodynamic: HubLoads,
    inflow_rate: [f64; 3],
    /// The rate of the rotor speed (rad/s^2).
    speed_rate: f64,
}

impl Rotor {
    /// The rotor of a case with a `[rotor]` table: its rotor model ([`RotorModel::from_case`])
    /// at the options' density, mode count and rotor speed (the case's, unless the options give
    /// one), so that a trim of the same case, density and mode count can start it.
    pub fn new(case: &Case, options: &SimOptions) -> Result<Self, SimError> {
        let mut case = case.clone();
        if let Some(omega) = options.omega {
            if !(omega.is_finite() && omega > 0.0) {
                return Err(SimError::Setup(format!("omega = {omega} rad/s: must be positive")));
            }
            case.blade.omega = omega;
        }
        if options.modes == 0 {
            return Err(SimError::Setup("modes = 0: at least one blade mode is needed".into()));
        }
        let rotor = RotorModel::from_case(&case, options.density, options.modes).map_err(|e| SimError::Setup(e.to_string()))?;
        Self::from_model(&rotor, options)
    }

    /// The marching rotor of a rotor model; the options' mode count, density and rotor speed
    /// (if given) must be the model's.
    pub fn from_model(rotor: &RotorModel, options: &SimOptions) -> Result<Self, SimError> {
        if !(options.azimuth_step > 0.0 && options.azimuth_step <= 0.2) {
            return Err(SimError::Setup(format!("azimuth_step = {} rad: must lie in (0, 0.2]", options.azimuth_step)));
        }
        let blade = rotor.blade().clone();
        blade.speed_parts();
        let n = blade.mode_count();
        let mismatch = [("modes", options.modes as f64, n as f64), ("density", options.density, rotor.density()), ("omega", options.omega.unwrap_or(rotor.omega()), rotor.omega())];
        if let Some((name, asked, model)) = mismatch.into_iter().find(|(_, a, m)| a != m) {
            return Err(SimError::Setup(format!("the options ask for {name} = {asked}, the rotor model {} has {model}", rotor.name())));
        }
        if let Some(inertia) = options.drivetrain_inertia.filter(|i| !(i.is_finite() && *i >= 0.0)) {
            return Err(SimError::Setup(format!("drivetrain_inertia = {inertia} kg m^2: must be finite and not negative")));
        }
        let force_scale = rotor.thrust_scale();
        let unsteady = rotor.unsteady_model(options.aero).map_err(SimError::Setup)?;
        let spin_up = spin_up(&blade);
        let model = Model { blade, blades: rotor.blades(), force_scale, unsteady, spin_up };
        let speed = match options.drivetrain_inertia {
            Some(_) => RotorSpeed::Engine { torque: 0.0 },
            None => RotorSpeed::Prescribed { omega: model.omega(), omega_dot: 0.0 },
        };
        let mut marching = Self {
            model: Arc::new(model),
            options: options.clone(),
            inputs: RotorInputs::default(),
            speed,
            speed_time: 0.0,
            time: 0.0,
            x: Vec::new(),
            rk4: Rk4::default(),
            scratch: Scratch::default(),
        };
        marching.start_from_rest();
        Ok(marching)
    }

    /// The options the rotor was made with.
    pub fn options(&self) -> &SimOptions {
        &self.options
    }

    /// Sets the inputs held from now on; a non-finite value is an error naming the field.
    pub fn set_inputs(&mut self, inputs: &RotorInputs) -> Result<(), SimError> {
        for (field, value) in RotorInputs::FIELDS.iter().zip(inputs.to_array()) {
            if !value.is_finite() {
                return Err(SimError::Input { field, value, reason: "must be finite" });
            }
        }
        if inputs.airspeed < 0.0 {
            return Err(SimError::Input { field: "airspeed", value: inputs.airspeed, reason: "must not be negative" });
        }
        if inputs.alpha_s.cos() <= 0.0 {
            return Err(SimError::Input { field: "alpha_s", value: inputs.alpha_s, reason: "the shaft tilt must stay within +-90 deg" });
        }
        let [u, v, _] = inputs.hub_velocity();
        if u.hypot(v) > MAX_ADVANCE_RATIO * self.rotor_speed() * self.model.blade.beam.radius {
            let field = if inputs.u_hub == 0.0 && inputs.v_hub == 0.0 { "airspeed" } else { "u_hub, v_hub" };
            let reason = "the hub's in-plane speed must stay within the model's advance ratio 0.5 (docs/sim.md, \"Hub motion\")";
            return Err(SimError::Input { field, value: u.hypot(v), reason });
        }
        self.inputs = *inputs;
        Ok(())
    }

    /// The inputs in force.
    pub fn inputs(&self) -> &RotorInputs {
        &self.inputs
    }

    /// Sets the rotor speed from now on: prescribed without a drivetrain, the engine torque
    /// with one. A value that is not finite, or a speed not in `(0, 1.5 Omega_ref]`, is an
    /// error naming the input.
    pub fn set_speed(&mut self, speed: RotorSpeed) -> Result<(), SimError> {
        let limit = MAX_SPEED_RATIO * self.model.omega();
        match (speed, self.options.drivetrain_inertia) {
            (RotorSpeed::Prescribed { omega, .. }, None) if !(omega > 0.0 && omega <= limit) => {
                Err(SimError::Input { field: "omega", value: omega, reason: "the rotor speed must lie in (0, 1.5 times the reference speed]" })
            }
            (RotorSpeed::Prescribed { omega_dot, .. }, None) if !omega_dot.is_finite() => Err(SimError::Input { field: "omega_dot", value: omega_dot, reason: "must be finite" }),
            (RotorSpeed::Engine { torque }, Some(_)) if !torque.is_finite() => Err(SimError::Input { field: "engine_torque", value: torque, reason: "must be finite" }),
            (RotorSpeed::Prescribed { omega, .. }, Some(_)) => {
                Err(SimError::Input { field: "omega", value: omega, reason: "with a drivetrain the rotor speed is a state: set the engine torque" })
            }
            (RotorSpeed::Engine { torque }, None) => Err(SimError::Input { field: "engine_torque", value: torque, reason: "without a drivetrain the rotor speed is prescribed" }),
            _ => {
                self.speed = speed;
                self.speed_time = self.time;
                Ok(())
            }
        }
    }

    /// The rotor speed setting in force.
    pub fn speed(&self) -> RotorSpeed {
        self.speed
    }

    /// The rotor speed relative to the hub now (rad/s).
    pub fn rotor_speed(&self) -> f64 {
        self.speed_at(self.time, &self.x)
    }

    /// The rotor's polar moment of inertia about the shaft, its blades' `int m r^2 dx` (kg m^2;
    /// the drivetrain's not included).
    pub fn polar_inertia(&self) -> f64 {
        self.model.blades as f64 * self.model.blade.polar_inertia()
    }

    /// Time zero, blade 1 at azimuth zero, every blade at the reference static equilibrium
    /// at rest in the rotating frame, the inflow states zero but for a small mean inflow
    /// (1e-3) that gives the Pitt-Peters mass flow a direction; unsteady section states zero.
    pub fn start_from_rest(&mut self) {
        self.time = 0.0;
        self.speed_time = 0.0;
        self.x = vec![0.0; self.section_offset() + self.section_len() + usize::from(self.options.drivetrain_inertia.is_some())];
        let i = self.inflow_offset();
        self.x[i] = REST_INFLOW;
        if let Some(k) = self.speed_index() {
            self.x[k] = self.model.omega();
        }
    }

    /// Time zero, blade 1 at azimuth zero and every blade on the trim's periodic response at
    /// its own azimuth; the inputs become the trim's controls, shaft tilts and airspeed (hub
    /// rates zero) and the rotor speed the reference speed (prescribed, steady; with a
    /// drivetrain the state); the mean inflow is the trim's, the Pitt-Peters harmonics Drees' gradients
    /// of it; the unsteady section states (if carried) those of the trimmed response
    /// ([`unsteady::periodic_states`]: the trim's own states with its delta airloads).
    /// The trim must be of the same case, density and mode count.
    pub fn start_from_trim(&mut self, trim: &TrimSolution) -> Result<(), SimError> {
        let n = self.model.blade.mode_count();
        let got = trim.response.at(0.0).0.len();
        if got != n {
            return Err(SimError::State(format!("the trim has {got} blade modes, the rotor {n}")));
        }
        let c = &trim.controls;
        let airspeed = trim.operating.mu * self.model.tip_speed() / c.alpha_s.cos();
        let inputs = RotorInputs { theta0: c.theta_75, theta1c: c.theta_1c, theta1s: c.theta_1s, alpha_s: c.alpha_s, phi_s: c.phi_s, airspeed, ..RotorInputs::default() };
        self.set_inputs(&inputs)?;
        self.time = 0.0;
        self.speed_time = 0.0;
        let omega = self.model.omega();
        match self.speed_index() {
            Some(k) => self.x[k] = omega,
            None => self.speed = RotorSpeed::Prescribed { omega, omega_dot: 0.0 },
        }
        for m in 0..self.model.blades {
            let (eta, eta_psi) = trim.response.at(self.azimuth_of(0.0, m));
            let o = 2 * n * m;
            self.x[o..o + n].copy_from_slice(&eta);
            for (rate, v) in self.x[o + n..o + 2 * n].iter_mut().zip(&eta_psi) {
                *rate = omega * v;
            }
        }
        let lambda0 = trim.induced_inflow;
        let (kx, ky) = match (trim.operating.inflow, self.options.inflow) {
            (InflowField::Drees(d), InflowModel::PittPeters | InflowModel::Frozen) => (d.kx, d.ky),
            _ => (0.0, 0.0),
        };
        let i = self.inflow_offset();
        self.x[i..i + 4].copy_from_slice(&[lambda0, lambda0 * ky, lambda0 * kx, 0.0]);
        if let Some(model) = &self.model.unsteady {
            let azimuths: Vec<f64> = (0..self.model.blades).map(|m| self.azimuth_of(0.0, m)).collect();
            let states = unsteady::periodic_states(&trim.blade, &trim.operating, &trim.response, model, &azimuths);
            let (o, k) = (self.section_offset(), model.states());
            for (j, y) in states.iter().flatten().enumerate() {
                let slot = &mut self.x[o + k * j..o + k * (j + 1)];
                match y {
                    Some(y) => slot.copy_from_slice(y),
                    None => slot.fill(0.0),
                }
            }
        }
        Ok(())
    }

    /// Simulated time (s).
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Marches `dt` seconds with the inputs held: whole fixed steps of `azimuth_step / Omega`,
    /// then one partial step to land on `t + dt` exactly.
    pub fn advance(&mut self, dt: f64) -> Result<(), SimError> {
        if !(dt.is_finite() && dt >= 0.0) {
            return Err(SimError::Input { field: "dt", value: dt, reason: "the time step must be finite and not negative" });
        }
        let h = self.options.azimuth_step / self.model.omega();
        let whole = (dt / h + 1e-9).floor();
        let rest = dt - whole * h;
        let steps = (0..whole as usize).map(|_| h).chain((rest.abs() > 1e-12 * h).then_some(rest));
        let (mut rk4, mut x, mut scratch) = (std::mem::take(&mut self.rk4), std::mem::take(&mut self.x), std::mem::take(&mut self.scratch));
        let mut t = self.time;
        let context = self.inputs.to_array();
        let result = steps.into_iter().try_for_each(|step| {
            let start = t;
            rk4.step(t, step, &mut x, &context, |t, x, dx| self.evaluate_derivatives(t, x, dx, &mut scratch, false, SectionMode::Stage { elapsed: t - start }).map(|_| ()))?;
            t += step;
            self.update_sections(t, step, &mut x, &scratch.section_start)
        });
        (self.rk4, self.x, self.scratch) = (rk4, x, scratch);
        result?;
        self.time += dt;
        Ok(())
    }

    /// The outputs at the current time, state and inputs.
    pub fn outputs(&self) -> RotorOutputs {
        let mut dx = vec![0.0; self.x.len()];
        self.outputs_and_derivatives(&mut dx, &mut Scratch::default()).0
    }

    /// The outputs at the current time, state and inputs, as [`Self::outputs`]; the state
    /// derivative evaluated for them is kept for the first stage of the next step, so that
    /// sampling the outputs between steps (a log) costs only the hub loads and the march
    /// stays bit for bit the same.
    pub fn sample(&mut self) -> RotorOutputs {
        let (mut dx, mut scratch) = (vec![0.0; self.x.len()], std::mem::take(&mut self.scratch));
        let (outputs, evaluated) = self.outputs_and_derivatives(&mut dx, &mut scratch);
        self.scratch = scratch;
        // With unsteady section states a step's first stage also records the section states
        // at its start (`SectionMode::Stage`), so it is never skipped.
        if evaluated && self.model.unsteady.is_none() {
            self.rk4.remember_first_stage(self.time, &self.x, &self.inputs.to_array(), &dx);
        }
        outputs
    }

    /// The outputs and `dx/dt` (into `dx`) at the current time, state and inputs; false (and
    /// NaN hub loads) where the model is outside its domain.
    fn outputs_and_derivatives(&self, dx: &mut [f64], scratch: &mut Scratch) -> (RotorOutputs, bool) {
        let model = &self.model;
        let evaluated = self.evaluate_derivatives(self.time, &self.x, dx, scratch, true, SectionMode::Continuous);
        let not_evaluated = HubLoads { force: Vector3::repeat(f64::NAN), moment: Vector3::repeat(f64::NAN) };
        let (hub, hub_aerodynamic) = match &evaluated {
            Ok(Evaluation { hub: Some(hub), aerodynamic, .. }) => (*hub, *aerodynamic),
            _ => (not_evaluated, not_evaluated),
        };
        let n = model.blade.mode_count();
        let psi = self.x[self.inflow_offset() + 3];
        let tip = (0..model.blades).map(|m| model.blade.tip(&model.blade.state(&self.x[2 * n * m..2 * n * m + n]))).collect();
        let inflow = self.inflow_state(&self.x);
        let torque = -hub.moment.z;
        let omega = self.rotor_speed();
        let outputs = RotorOutputs {
            ct: hub.force.z / model.force_scale,
            power: torque * omega,
            torque,
            omega,
            polar_inertia: self.polar_inertia(),
            hub_aerodynamic,
            hub,
            inflow: [inflow.lambda0, inflow.lambda1s, inflow.lambda1c],
            tip,
            azimuth: psi.rem_euclid(TAU),
            time: self.time,
        };
        (outputs, evaluated.is_ok())
    }

    /// Length of the state vector: `2 N_modes` per blade, 3 inflow states, the azimuth, and
    /// with an unsteady model its states (8 attached-flow lags, 12 with dynamic stall) per blade
    /// and aerodynamic station.
    pub fn state_len(&self) -> usize {
        self.x.len()
    }

    /// The state vector (layout in [`Self::state_names`]).
    pub fn state(&self) -> &[f64] {
        &self.x
    }

    /// Names of the states: `blade<m>.eta<k>` (modal displacement, unit-mass modes) and
    /// `blade<m>.eta<k>_dot` (its time rate, 1/s), then `lambda0`, `lambda1s`, `lambda1c`
    /// (induced inflow ratios) and `azimuth` (blade 1, rad, not wrapped), then the section
    /// states of aerodynamic station s (from 1, root to tip): with Leishman-Beddoes
    /// aerodynamics `blade<m>.lb<s>.y<i>`, lag state i (from 0, the table of docs/aero.md
    /// section 4; rad or dimensionless); with dynamic stall `blade<m>.ds<s>.y<i>` and
    /// `blade<m>.ds<s>.cn_lagged`, `.separation`, `.cn_vortex`, `.vortex_time` (C_N', f'',
    /// C_N^v, tau_v in semichords; docs/aero.md section 5).
    pub fn state_names(&self) -> Vec<String> {
        let n = self.model.blade.mode_count();
        let mut names = Vec::with_capacity(self.x.len());
        for m in 1..=self.model.blades {
            names.extend((1..=n).map(|k| format!("blade{m}.eta{k}")));
            names.extend((1..=n).map(|k| format!("blade{m}.eta{k}_dot")));
        }
        names.extend(["lambda0", "lambda1s", "lambda1c", "azimuth"].map(String::from));
        let drivetrain = self.speed_index().map(|_| "omega".to_string());
        if let Some(model) = &self.model.unsteady {
            let prefix = match model {
                UnsteadyModel::Attached(_) => "lb",
                UnsteadyModel::DynamicStall(_) => "ds",
            };
            for m in 1..=self.model.blades {
                for s in 1..=self.model.blade.stations().len() {
                    names.extend((0..model.states()).map(|i| format!("blade{m}.{prefix}{s}.{}", model.state_name(i))));
                }
            }
        }
        names.extend(drivetrain);
        names
    }

    /// Sets the time and the whole state (for Model Exchange and to restore a saved run).
    pub fn set_state(&mut self, time: f64, x: &[f64]) -> Result<(), SimError> {
        if x.len() != self.x.len() {
            return Err(SimError::State(format!("{} values given, the rotor has {} states", x.len(), self.x.len())));
        }
        if !time.is_finite() {
            return Err(SimError::State(format!("time = {time} must be finite")));
        }
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            return Err(SimError::State(format!("state {} (`{}`) = {} must be finite", i, self.state_names()[i], x[i])));
        }
        self.time = time;
        self.x.copy_from_slice(x);
        Ok(())
    }

    /// Writes `dx/dt` at the current time, state and inputs into `out` (length
    /// [`Self::state_len`]); all NaN where the model is outside its domain.
    pub fn derivatives(&self, out: &mut [f64]) {
        if self.evaluate_derivatives(self.time, &self.x, out, &mut Scratch::default(), false, SectionMode::Continuous).is_err() {
            out.fill(f64::NAN);
        }
    }

    /// Modal displacements of blade `blade` (from 0), unit-mass modes.
    pub fn modal_coordinates(&self, blade: usize) -> &[f64] {
        let n = self.model.blade.mode_count();
        &self.x[2 * n * blade..2 * n * blade + n]
    }

    /// Number of blades.
    pub fn blades(&self) -> usize {
        self.model.blades
    }

    /// With dynamic stall, the separation point f'' (clamped to [0, 1]) and the vortex lift
    /// C_N^v of each aerodynamic station of blade `blade` (from 0), root to tip, from the state;
    /// empty otherwise.
    pub fn separated_flow(&self, blade: usize) -> (Vec<f64>, Vec<f64>) {
        let Some(UnsteadyModel::DynamicStall(_)) = &self.model.unsteady else { return (Vec::new(), Vec::new()) };
        let (k, stations) = (self.section_states(), self.model.blade.stations().len());
        let first = self.section_offset() + k * stations * blade;
        let states: Vec<&[f64]> = (0..stations).map(|j| &self.x[first + k * j..first + k * (j + 1)]).collect();
        (states.iter().map(|x| x[ds::SEPARATION].clamp(0.0, 1.0)).collect(), states.iter().map(|x| x[ds::CN_VORTEX]).collect())
    }

    /// The reference rotor speed Omega (rad/s): the modes', the nondimensional free stream's
    /// and inflow's, and the internal step's ([`SimOptions::azimuth_step`] over it).
    pub fn omega(&self) -> f64 {
        self.model.omega()
    }

    /// Azimuth of blade `blade` (from 0) in `[0, 2 pi)` (rad): blade 1's plus `2 pi blade / N`.
    pub fn blade_azimuth(&self, blade: usize) -> f64 {
        self.azimuth_of(self.x[self.inflow_offset() + 3], blade).rem_euclid(TAU)
    }

    /// Index of `lambda0` in the state.
    fn inflow_offset(&self) -> usize {
        2 * self.model.blade.mode_count() * self.model.blades
    }

    /// Index of the first section state (after the azimuth).
    fn section_offset(&self) -> usize {
        self.inflow_offset() + 4
    }

    /// Number of section states per station (zero without an unsteady model).
    fn section_states(&self) -> usize {
        self.model.unsteady.as_ref().map_or(0, UnsteadyModel::states)
    }

    /// Number of section states (zero without an unsteady model).
    fn section_len(&self) -> usize {
        self.section_states() * self.model.blades * self.model.blade.stations().len()
    }

    /// Index of the rotor speed in the state, with a drivetrain.
    fn speed_index(&self) -> Option<usize> {
        self.options.drivetrain_inertia.map(|_| self.section_offset() + self.section_len())
    }

    /// The rotor speed relative to the hub (rad/s) at time `time` and state `x`.
    fn speed_at(&self, time: f64, x: &[f64]) -> f64 {
        match self.speed {
            RotorSpeed::Prescribed { omega, omega_dot } => omega + omega_dot * (time - self.speed_time),
            RotorSpeed::Engine { .. } => x[self.speed_index().expect("an engine torque drives the drivetrain's state")],
        }
    }

    /// The hub's motion as the blade at azimuth `psi` sees it, the rotor turning at `omega`
    /// (rad/s) relative to the hub and speeding up at `omega_dot` (rad/s^2).
    fn motion(&self, psi: f64, omega: f64, omega_dot: f64) -> HubMotion {
        let i = &self.inputs;
        let (s, c) = psi.sin_cos();
        HubMotion {
            azimuth_rate: omega,
            spin: omega + i.r_hub,
            spin_rate: omega_dot + i.rdot_hub,
            rate_along: i.p_hub * c + i.q_hub * s,
            tilt_acceleration: i.pdot_hub * s - i.qdot_hub * c,
            acceleration: [i.ax_hub * c + i.ay_hub * s, i.ay_hub * c - i.ax_hub * s, i.az_hub],
        }
    }

    /// Azimuth of blade `m` when blade 1 is at `psi`.
    fn azimuth_of(&self, psi: f64, m: usize) -> f64 {
        psi + TAU * m as f64 / self.model.blades as f64
    }

    fn inflow_state(&self, x: &[f64]) -> PittPetersState {
        let i = self.inflow_offset();
        PittPetersState { lambda0: x[i], lambda1s: x[i + 1], lambda1c: x[i + 2] }
    }

    /// The free stream of the inputs' hub velocity ([`RotorInputs::hub_velocity`]), the air's
    /// velocity past the hub reversed.
    fn free_stream(&self) -> FreeStream {
        FreeStream::of(self.inputs.hub_velocity(), self.model.tip_speed())
    }

    /// The blade's flight condition: the inflow field over the disk as a Drees-form linear
    /// distribution about the mean induced inflow, with the hub rates' apparent inflow
    /// `r (p sin psi - q cos psi) / Omega` (docs/sim.md, "Hub rates").
    fn operating(&self, inflow: &PittPetersState) -> Result<Operating, String> {
        let FreeStream { mu, lambda_free, wind_azimuth } = self.free_stream();
        let lambda0 = inflow.lambda0;
        if !(lambda0 > 0.0) {
            return Err(format!("mean induced inflow lambda0 = {lambda0} is not positive"));
        }
        let omega = self.model.omega();
        let (mut kx, mut ky) = match self.options.inflow {
            InflowModel::Drees => {
                let d = DreesInflow::new(mu, lambda_free + lambda0, lambda0).map_err(|e| e.to_string())?;
                rotate((d.kx, d.ky), wind_azimuth)
            }
            InflowModel::PittPeters | InflowModel::Frozen => (inflow.lambda1c / lambda0, inflow.lambda1s / lambda0),
        };
        kx -= self.inputs.q_hub / (omega * lambda0);
        ky += self.inputs.p_hub / (omega * lambda0);
        let controls = PitchControls { theta_75: self.inputs.theta0, theta_1c: self.inputs.theta1c, theta_1s: self.inputs.theta1s };
        Ok(Operating { mu, wind_azimuth, inflow: InflowField::Drees(DreesInflow { free: lambda_free, induced: lambda0, kx, ky }), controls })
    }

    /// The state derivative and, if `with_hub`, the hub loads; or why the model cannot give them.
    fn evaluate_derivatives(&self, time: f64, x: &[f64], out: &mut [f64], scratch: &mut Scratch, with_hub: bool, mode: SectionMode) -> Result<Evaluation, SimError> {
        let e = self.evaluate(time, x, scratch, with_hub, mode).map_err(|reason| SimError::Evaluation { time, reason })?;
        let n = self.model.blade.mode_count();
        for (m, accel) in scratch.accelerations.chunks_exact(n).enumerate() {
            let o = 2 * n * m;
            out[o..o + n].copy_from_slice(&x[o + n..o + 2 * n]);
            out[o + n..o + 2 * n].copy_from_slice(accel);
        }
        let i = self.inflow_offset();
        out[i..i + 3].copy_from_slice(&e.inflow_rate);
        out[i + 3] = self.speed_at(time, x);
        let sections = self.section_offset();
        out[sections..sections + scratch.section_rates.len()].copy_from_slice(&scratch.section_rates);
        if let Some(k) = self.speed_index() {
            out[k] = e.speed_rate;
        }
        Ok(e)
    }

    /// The section states at the end of a step of `h` seconds that reached `x` at time `time`
    /// (its section states still those of the start, `start`): the discrete form advanced
    /// from the start where the model applied at both ends; restarted from steady where the
    /// section has just left reverse flow (as the periodic response, [`unsteady`]); held where
    /// it does not apply.
    fn update_sections(&self, time: f64, h: f64, x: &mut [f64], start: &[Option<SectionState>]) -> Result<(), SimError> {
        let Some(model) = &self.model.unsteady else { return Ok(()) };
        let now = self.section_inputs(time, x).map_err(|reason| SimError::Evaluation { time, reason })?;
        let (o, k) = (self.section_offset(), model.states());
        let stations = self.model.blade.stations().len();
        for (j, (start, now)) in start.iter().zip(&now).enumerate() {
            let Some(now) = now else { continue };
            let section = model.section(j % stations);
            let mut state = start.unwrap_or_else(|| section.steady(now));
            if start.is_some() {
                state.update(section, now, h);
            }
            state.write_continuous(&mut x[o + k * j..o + k * (j + 1)]);
        }
        Ok(())
    }

    /// The unsteady model's input of every blade's stations at time `time` and state `x`,
    /// `[blade * stations + station]` (`None` where the model does not apply).
    fn section_inputs(&self, time: f64, x: &[f64]) -> Result<Vec<Option<LbInput>>, String> {
        let omega = self.speed_at(time, x);
        let blade = &self.model.blade;
        let op = self.operating(&self.inflow_state(x))?;
        let psi = x[self.inflow_offset() + 3];
        let mut inputs = Vec::with_capacity(self.model.blades * blade.stations().len());
        let mut outputs = BladeOutputs::default();
        for m in 0..self.model.blades {
            let psi_m = self.azimuth_of(psi, m);
            let mut record = |st: &Station, input: &SectionInput, _: &SectionLoads| {
                inputs.push(rotor_unsteady::model_input(st.aero(), input));
                None
            };
            let inputs_m = BladeInputs { op: &op, psi: psi_m, motion: self.motion(psi_m, omega, 0.0) };
            blade.evaluate(&inputs_m, &self.blade_state(x, m), &mut record, Parts::Aerodynamic, &mut outputs);
        }
        Ok(inputs)
    }

    /// The modal state of blade `m` (from 0) in the state vector `x`.
    fn blade_state<'a>(&self, x: &'a [f64], m: usize) -> ModalState<'a> {
        let n = self.model.blade.mode_count();
        let o = 2 * n * m;
        ModalState { eta: &x[o..o + n], eta_t: &x[o + n..o + 2 * n] }
    }

    /// Modal accelerations of every blade (into `scratch.accelerations`), the inflow rates, the
    /// rate of the rotor speed and, if `with_hub`, the hub loads at time `time` and state `x`.
    /// One evaluation of the blade equations per blade gives its modal forces and the
    /// aerodynamic root loads that drive the inflow; the total root loads add the inertia of
    /// the accelerations, only when asked for or when the drivetrain needs the shaft torque.
    /// With a drivetrain the blades are evaluated steadily turning, and the spin-up's share
    /// ([`SpinUp`]) is added once the rate of the rotor speed is known.
    fn evaluate(&self, time: f64, x: &[f64], scratch: &mut Scratch, with_hub: bool, mode: SectionMode) -> Result<Evaluation, String> {
        let model = &self.model;
        let blade = &model.blade;
        let n = blade.mode_count();
        let omega = model.omega();
        let speed = self.speed_at(time, x);
        if !(speed > 0.0 && speed <= MAX_SPEED_RATIO * omega) {
            return Err(format!("the rotor speed {speed} rad/s left (0, 1.5 times the reference speed {omega} rad/s]"));
        }
        let (prescribed_rate, engine_torque) = match self.speed {
            RotorSpeed::Prescribed { omega_dot, .. } => (omega_dot, None),
            RotorSpeed::Engine { torque } => (0.0, Some(torque)),
        };
        let hub_wanted = with_hub || engine_torque.is_some();
        let inflow = self.inflow_state(x);
        let op = self.operating(&inflow)?;
        let psi = x[self.inflow_offset() + 3];
        let (mut hub, mut aerodynamic) = (HubLoads::default(), HubLoads::default());
        let stations = blade.stations().len();
        let (offset, k) = (self.section_offset(), self.section_states());
        let Scratch { forces, outputs, accelerations, section_start, section_rates } = scratch.sized(n, model.blades);
        section_start.resize(model.blades * stations, None);
        section_rates.clear();
        section_rates.resize(self.section_len(), 0.0);
        for (m, accel) in accelerations.chunks_exact_mut(n).enumerate() {
            let psi_m = self.azimuth_of(psi, m);
            let state = self.blade_state(x, m);
            let mut correction = |st: &Station, input: &SectionInput, loads: &SectionLoads| {
                let unsteady = model.unsteady.as_ref()?.section(st.index());
                let j = m * stations + st.index();
                let o = offset + k * j;
                let now = rotor_unsteady::model_input(st.aero(), input);
                let coefficients = match (mode, now) {
                    (SectionMode::Continuous, Some(now)) => Some(unsteady.continuous(&now, &x[o..o + k], &mut section_rates[o - offset..o - offset + k])),
                    (SectionMode::Continuous, None) => None,
                    (SectionMode::Stage { elapsed }, now) => {
                        if elapsed == 0.0 {
                            section_start[j] = now.map(|now| unsteady.discrete(&now, &x[o..o + k]));
                        }
                        // A section that left reverse flow within the step restarts from steady.
                        now.map(|now| match section_start[j] {
                            Some(mut start) => start.update(unsteady, &now, elapsed),
                            None => unsteady.steady(&now).update(unsteady, &now, 0.0),
                        })
                    }
                };
                Some(rotor_unsteady::correction_of(st.aero(), input, loads, &now?, &coefficients?))
            };
            let inputs = BladeInputs { op: &op, psi: psi_m, motion: self.motion(psi_m, speed, prescribed_rate) };
            blade.evaluate(&inputs, &state, &mut correction, Parts::ForcesAndRootLoads, outputs);
            outputs.generalized_forces(blade, forces);
            modal_accelerations(blade, forces, accel);
            aerodynamic = aerodynamic + hub::blade_contribution(&outputs.aerodynamic_root, psi_m, blade.beam.precone, blade.beam.hub_length);
            if hub_wanted {
                let root = outputs.root + blade.acceleration_root_loads(&outputs.stations, &blade.modal_fields(accel));
                hub = hub + hub::blade_contribution(&root, psi_m, blade.beam.precone, blade.beam.hub_length);
            }
        }
        let speed_rate = match engine_torque {
            Some(torque) => self.drive(torque, &mut hub, accelerations),
            None => prescribed_rate,
        };
        let inflow_rate = self.inflow_rate(&inflow, &aerodynamic)?;
        Ok(Evaluation { hub: with_hub.then_some(hub), aerodynamic, inflow_rate, speed_rate })
    }

    /// The drivetrain `(I_d + N J) dOmega/dt = Q_engine - Q_0`: the rate of the rotor speed
    /// (rad/s^2) given the engine torque `torque` and the hub loads `hub` of the blades turning
    /// steadily (shaft torque `Q_0 = -Mz`); adds the spin-up's share to the modal
    /// `accelerations` and to the shaft torque (the spin-up's in-plane forces cancel over the
    /// blades).
    fn drive(&self, torque: f64, hub: &mut HubLoads, accelerations: &mut [f64]) -> f64 {
        let SpinUp { accelerations: per_rate, inertia } = &self.model.spin_up;
        let blades_inertia = self.model.blades as f64 * inertia;
        let rate = (torque + hub.moment.z) / (self.options.drivetrain_inertia.unwrap_or(0.0) + blades_inertia);
        for accel in accelerations.chunks_exact_mut(per_rate.len()) {
            for (a, p) in accel.iter_mut().zip(per_rate) {
                *a += rate * p;
            }
        }
        hub.moment.z -= blades_inertia * rate;
        rate
    }

    /// `dlambda/dt`: Pitt-Peters driven by the aerodynamic thrust and moments at the hub
    /// `aerodynamic`, in the wind's axes (the moments and the harmonics turned by the wind
    /// azimuth, the rates turned back); Drees: the mean state alone, `M_0 dlambda0/dpsi = C_T -
    /// 2 V_T lambda0` (momentum with apparent mass); frozen: zero.
    fn inflow_rate(&self, inflow: &PittPetersState, aerodynamic: &HubLoads) -> Result<[f64; 3], String> {
        let hub = aerodynamic;
        let FreeStream { mu, lambda_free, wind_azimuth } = self.free_stream();
        let scale = self.model.force_scale;
        let radius = self.model.blade.beam.radius;
        let (c_roll, c_pitch) = rotate((hub.moment.x / (scale * radius), hub.moment.y / (scale * radius)), -wind_azimuth);
        let input = PittPetersInput { ct: hub.force.z / scale, c_roll, c_pitch, mu, lambda_free };
        let (lambda1c, lambda1s) = rotate((inflow.lambda1c, inflow.lambda1s), -wind_azimuth);
        let inflow = &PittPetersState { lambda1c, lambda1s, ..*inflow };
        let omega = self.model.omega();
        match self.options.inflow {
            InflowModel::Drees => {
                let (vt, _, _) = pitt_peters::mass_flow(&input, inflow.lambda0).map_err(|e| e.to_string())?;
                Ok([omega * (input.ct - 2.0 * vt * inflow.lambda0) / pitt_peters::APPARENT_MASS[0], 0.0, 0.0])
            }
            InflowModel::PittPeters => {
                let rate = pitt_peters::derivative(&input, inflow).map_err(|e| e.to_string())?;
                let (rate_1c, rate_1s) = rotate((rate.lambda1c, rate.lambda1s), wind_azimuth);
                Ok([omega * rate.lambda0, omega * rate_1s, omega * rate_1c])
            }
            InflowModel::Frozen => Ok([0.0; 3]),
        }
    }
}

/// The modal accelerations (1/s^2) of the generalized forces `forces`
/// ([`BladeOutputs::generalized_forces`]): `-Omega^2 (Phi^T M Phi)^-1 f`, into `out`.
fn modal_accelerations(blade: &ModalBlade, forces: &[f64], out: &mut [f64]) {
    let omega = blade.beam.omega;
    for (i, a) in out.iter_mut().enumerate() {
        *a = -omega * omega * forces.iter().enumerate().map(|(j, f)| blade.modal_mass_inverse()[(i, j)] * f).sum::<f64>();
    }
}

/// One blade's response to a spin-up at its reference equilibrium, with the pitch at the
/// reference, in still air: the difference of two evaluations of the blade equations, speeding
/// up at 1 rad/s^2 and steady (the aerodynamic and elastic forces cancel; the inertia is
/// linear in the rate).
fn spin_up(blade: &ModalBlade) -> SpinUp {
    let n = blade.mode_count();
    let zeros = vec![0.0; n];
    let controls = PitchControls { theta_75: blade.beam.collective, ..PitchControls::default() };
    let op = Operating { mu: 0.0, wind_azimuth: 0.0, inflow: InflowField::Uniform(0.0), controls };
    let omega = blade.beam.omega;
    let response = |spin_rate: f64| {
        let motion = HubMotion { spin_rate, ..HubMotion::steady(omega) };
        let mut out = BladeOutputs::default();
        blade.evaluate(&BladeInputs { op: &op, psi: 0.0, motion }, &ModalState { eta: &zeros, eta_t: &zeros }, &mut |_, _, _| None, Parts::ForcesAndRootLoads, &mut out);
        let mut forces = vec![0.0; n];
        out.generalized_forces(blade, &mut forces);
        let mut accel = vec![0.0; n];
        modal_accelerations(blade, &forces, &mut accel);
        let root = out.root + blade.acceleration_root_loads(&out.stations, &blade.modal_fields(&accel));
        (accel, -hub::blade_contribution(&root, 0.0, blade.beam.precone, blade.beam.hub_length).moment.z)
    };
    let ((steady, torque), (speeding, torque_speeding)) = (response(0.0), response(1.0));
    SpinUp { accelerations: speeding.iter().zip(&steady).map(|(a, b)| a - b).collect(), inertia: torque_speeding - torque }
}

/// The free stream over the disk, from the hub's velocity in frame H.
#[derive(Clone, Copy, Debug, PartialEq)]
struct FreeStream {
    /// The in-plane speed over Omega R.
    mu: f64,
    /// The free stream's inflow ratio, + down through the disk.
    lambda_free: f64,
    /// The azimuth the in-plane free stream blows toward (rad, [`Operating::wind_azimuth`]).
    wind_azimuth: f64,
}

impl FreeStream {
    /// The free stream of hub velocity `velocity` (m/s, frame H) at tip speed `tip_speed`: the
    /// air passes the hub at minus the hub's velocity. Zero wind azimuth without in-plane flow.
    fn of([u, v, w]: [f64; 3], tip_speed: f64) -> Self {
        let wind_azimuth = if u == 0.0 && v == 0.0 { 0.0 } else { (-v).atan2(-u) };
        Self { mu: u.hypot(v) / tip_speed, lambda_free: w / tip_speed, wind_azimuth }
    }
}

/// The pair `(c, s)` of cos psi and sin psi coefficients (or the x and y components of a
/// vector) in axes turned by `angle` (rad) about +z_H: `(c cos a - s sin a, c sin a + s cos a)`.
fn rotate((c, s): (f64, f64), angle: f64) -> (f64, f64) {
    let (sin, cos) = angle.sin_cos();
    (c * cos - s * sin, c * sin + s * cos)
}
