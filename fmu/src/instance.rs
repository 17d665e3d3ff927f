//! One FMU instance without FFI: the FMI state machine (FMI 2.0 sections 3.2.3 and 4.2.4,
//! FMI 3.0 section 4.2.3), value access by value reference, Co-Simulation steps and the Model
//! Exchange state interface, all over [`flexrotor::sim::Rotor`]. The fmi2 and fmi3 adapters
//! only convert arguments and statuses.

use std::path::PathBuf;

use flexrotor::aero::AeroModel;
use flexrotor::log::table::FloquetField;
use flexrotor::names::FmuCoded;
use flexrotor::sim::{InflowModel, Rotor, RotorInputs, RotorOutputs, RotorSpeed, Start};
use flexrotor::stability::rotor::{self as rotor_stability, EigenvalueEntry, RotorOptions};
use flexrotor::trim::coupled::TrimProblem;
use flexrotor::trim::solver::NewtonOptions;

use crate::parameters::{Parameters, Value, check_real};
use crate::problem::Problem;
use crate::run_log::{LogSlot, RunDescription, RunLog, floquet_path, write_floquet};
use crate::snapshot::Saved;
use crate::variables::{DERIVATIVE_VR, INPUT_COUNT, INPUTS, Kind, MAX_BLADES, MAX_MODES, OUTPUTS, STATE_SLOTS, STATE_VR, TRIM_RESULTS, floquet_slot, vr};

/// Which FMI interface the instance serves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interface {
    /// The FMU marches itself between communication points.
    CoSimulation,
    /// The importer integrates the states.
    ModelExchange,
}

/// Where the instance is in the FMI state machine.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    /// After instantiation or reset: parameters and inputs may be set.
    Instantiated,
    /// Between enter and exit of initialization mode.
    Initialization,
    /// Co-Simulation after initialization: ready for a step.
    StepComplete,
    /// Model Exchange event mode.
    Event,
    /// Model Exchange continuous-time mode.
    ContinuousTime,
    /// After terminate.
    Terminated,
    /// A step or an evaluation failed: only getters, state restore, reset and free remain.
    Failed,
}

impl Phase {
    const ALL: [Phase; 7] = [Phase::Instantiated, Phase::Initialization, Phase::StepComplete, Phase::Event, Phase::ContinuousTime, Phase::Terminated, Phase::Failed];

    /// The phase's code in a serialized state.
    pub(crate) fn code(self) -> u8 {
        Self::ALL.iter().position(|p| *p == self).unwrap_or(0) as u8
    }

    /// The phase of a code of [`Self::code`].
    pub(crate) fn from_code(code: u8) -> Option<Self> {
        Self::ALL.get(code as usize).copied()
    }

    fn after_initialization(self) -> bool {
        matches!(self, Phase::StepComplete | Phase::Event | Phase::ContinuousTime | Phase::Terminated | Phase::Failed)
    }
}

/// One instance: parameters, inputs, the marching rotor once initialized, the trim results and
/// the Floquet table. `Clone` is the FMU state of `fmi2GetFMUstate` / `fmi3GetFMUState`.
#[derive(Clone)]
pub struct Instance {
    interface: Interface,
    resources: Option<PathBuf>,
    phase: Phase,
    parameters: Parameters,
    /// The inputs, in the variable table's ([`INPUTS`]) order: the marching model's, then the
    /// rotor speed's.
    inputs: [f64; INPUT_COUNT],
    start_time: f64,
    rotor: Option<Rotor>,
    /// The parameters the rotor was built with.
    built_with: Option<Parameters>,
    /// Outputs at the current time, state and inputs, once asked for.
    outputs: Option<RotorOutputs>,
    /// The trim results in [`TRIM_RESULTS`] order (zero in `rest` mode).
    trim: Vec<f64>,
    /// The Floquet table about the trim (`trim` mode), by increasing fixed-frame frequency.
    floquet: Vec<EigenvalueEntry>,
    /// Advance ratio of the initial airspeed, the trim's in `trim` mode.
    mu: f64,
    /// The importer's stop time (s), if it gave one (for the log's metadata).
    stop_time: Option<f64>,
    /// The MCAP log while one is open (Co-Simulation with a `log_file`).
    log: LogSlot,
}

/// Internal steps one `doStep` may march at the most (baseline: 218 s of simulated time, some
/// 10 s of wall time at 8 modes); a longer step, likely a unit mistake, is refused rather than
/// run for hours, and the instance stays ready to step.
pub const MAX_STEPS_PER_DO_STEP: f64 = 1e5;

fn rotor_missing() -> Problem {
    Problem::error("the rotor exists from initialization on")
}

fn sim_error(context: &str) -> impl Fn(flexrotor::sim::SimError) -> Problem + '_ {
    move |e| Problem::error(format!("{context}: {e}"))
}

impl Instance {
    /// A fresh instance; `resources` is the unpacked FMU's resources/ folder, if known.
    pub fn new(interface: Interface, resources: Option<PathBuf>) -> Self {
        // The dense solves run on the importer's thread: worker threads would outlive the
        // library when the importer unloads it, and the host schedules its own parallelism.
        faer::set_global_parallelism(faer::Par::Seq);
        let inputs = std::array::from_fn(|i| match INPUTS[i].kind {
            Kind::Real { start, .. } => start.unwrap_or(0.0),
            _ => 0.0,
        });
        Self {
            interface,
            resources,
            phase: Phase::Instantiated,
            parameters: Parameters::default(),
            inputs,
            start_time: 0.0,
            rotor: None,
            built_with: None,
            outputs: None,
            trim: vec![0.0; TRIM_RESULTS.len()],
            floquet: Vec::new(),
            mu: 0.0,
            stop_time: None,
            log: LogSlot::default(),
        }
    }

    /// The phase.
    pub fn phase(&self) -> Phase {
        self.phase
    }

    /// The interface.
    pub fn interface(&self) -> Interface {
        self.interface
    }

    /// The parameters.
    pub fn parameters(&self) -> &Parameters {
        &self.parameters
    }

    /// Simulated time (s): the rotor's once built, else the start time.
    pub fn time(&self) -> f64 {
        self.rotor.as_ref().map_or(self.start_time, Rotor::time)
    }

    fn expect(&self, call: &str, allowed: &[Phase]) -> Result<(), Problem> {
        if allowed.contains(&self.phase) { Ok(()) } else { Err(Problem::error(format!("{call} called in phase {:?}: allowed in {allowed:?}", self.phase))) }
    }

    /// FMI 2 `setupExperiment` / the start time of FMI 3 `enterInitializationMode`.
    pub fn setup_experiment(&mut self, start_time: f64) -> Result<(), Problem> {
        self.expect("setupExperiment", &[Phase::Instantiated])?;
        if !start_time.is_finite() {
            return Err(Problem::error(format!("start time = {start_time}: must be finite")));
        }
        self.start_time = start_time;
        Ok(())
    }

    /// The stop time of FMI 2 `setupExperiment` / FMI 3 `enterInitializationMode`, if the
    /// importer defined one; it only goes into the log's metadata.
    pub fn set_stop_time(&mut self, stop_time: Option<f64>) {
        self.stop_time = stop_time.filter(|t| t.is_finite());
    }

    /// Enters initialization mode.
    pub fn enter_initialization(&mut self) -> Result<(), Problem> {
        self.expect("enterInitializationMode", &[Phase::Instantiated])?;
        self.phase = Phase::Initialization;
        Ok(())
    }

    /// Leaves initialization mode: the rotor is built (and trimmed in `trim` mode) if it is not
    /// yet, the log is opened if `log_file` names one, and the instance is ready to step (CS)
    /// or in event mode (ME).
    pub fn exit_initialization(&mut self) -> Result<(), Problem> {
        self.expect("exitInitializationMode", &[Phase::Initialization])?;
        self.prepare()?;
        let logged = self.open_log();
        self.phase = match self.interface {
            Interface::CoSimulation => Phase::StepComplete,
            Interface::ModelExchange => Phase::Event,
        };
        logged
    }

    /// Opens the MCAP log of a non-empty `log_file` and logs the initial sample; in `trim`
    /// mode also writes the Floquet table beside it. Model Exchange writes no log (the
    /// importer's integrator owns the time steps): a warning.
    fn open_log(&mut self) -> Result<(), Problem> {
        let path = self.parameters.log_file().to_string();
        if path.is_empty() {
            return Ok(());
        }
        if self.interface == Interface::ModelExchange {
            return Err(Problem::warning(format!("`log_file` = \"{path}\": Model Exchange writes no log (Co-Simulation does)")));
        }
        let case = self.parameters.case(self.resources.as_deref())?;
        let options = self.parameters.sim_options()?;
        let start_from = self.parameters.mode()?;
        let start = self.time();
        let duration = self.stop_time.map(|stop| stop - start);
        let run = RunDescription {
            case_name: self.parameters.case_name(),
            case: &case,
            options: &options,
            start: start_from,
            mu: self.mu,
            duration,
            interval: self.parameters.log_interval(),
        };
        let mut log = RunLog::create(&path, &run, start)?;
        log.sample(self.rotor_mut()?)?;
        self.log = LogSlot(Some(log));
        if start_from == Start::Trim {
            write_floquet(&floquet_path(&path), &case, self.mu, &self.floquet)?;
        }
        Ok(())
    }

    /// Terminates: only getters, reset and free remain. An open log is finished.
    pub fn terminate(&mut self) -> Result<(), Problem> {
        self.expect("terminate", &[Phase::StepComplete, Phase::Event, Phase::ContinuousTime, Phase::Failed])?;
        self.phase = Phase::Terminated;
        self.log.0.take().map_or(Ok(()), RunLog::finish)
    }

    /// Marks the instance failed (after a caught panic): only getters, restore, reset, free.
    pub fn mark_failed(&mut self) {
        self.phase = Phase::Failed;
    }

    /// Back to the state after instantiation (parameters at their start values).
    pub fn reset(&mut self) {
        *self = Self::new(self.interface, self.resources.take());
    }

    /// Builds the rotor for the current parameters unless it already is (and in trim mode
    /// trims it); the inputs are applied.
    fn prepare(&mut self) -> Result<(), Problem> {
        if self.built_with.as_ref() != Some(&self.parameters) {
            self.build()?;
        }
        self.apply_inputs()
    }

    fn build(&mut self) -> Result<(), Problem> {
        let case = self.parameters.case(self.resources.as_deref())?;
        let options = self.parameters.sim_options()?;
        if self.interface == Interface::ModelExchange {
            if options.aero != AeroModel::QuasiSteady {
                return Err(Problem::error(format!(
                    "`aero` = {} ({}): Model Exchange has no slots for the unsteady section states (use Co-Simulation)",
                    options.aero.fmu_code(),
                    options.aero
                )));
            }
            let blades = case.rotor.as_ref().map_or(0, |r| r.blades);
            if options.drivetrain_inertia.is_some() {
                return Err(Problem::error("`speed_control` = drivetrain: Model Exchange has no slot for the drivetrain's rotor speed (use Co-Simulation)"));
            }
            if blades > MAX_BLADES {
                return Err(Problem::error(format!(
                    "`case` = \"{}\": {blades} blades; Model Exchange holds at most {MAX_BLADES} (use Co-Simulation)",
                    self.parameters.case_name()
                )));
            }
        }
        let mut rotor = Rotor::new(&case, &options).map_err(sim_error("cannot build the rotor"))?;
        self.mu = in_plane_speed(&self.inputs) / (case.blade.omega * case.blade.radius);
        self.trim = vec![0.0; TRIM_RESULTS.len()];
        self.floquet.clear();
        if self.parameters.mode()? == Start::Trim {
            self.trim_and_analyse(&case, &mut rotor)?;
        }
        let x = rotor.state().to_vec();
        rotor.set_state(self.start_time, &x).map_err(sim_error("initial state"))?;
        self.rotor = Some(rotor);
        self.built_with = Some(self.parameters.clone());
        self.outputs = None;
        Ok(())
    }

    /// `trim` mode: the coupled trim at the initial in-plane hub speed, the rotor started on it, the
    /// trimmed controls as inputs, and the whole-rotor Floquet analysis about the trim (with
    /// the Pitt-Peters states when the inflow is Pitt-Peters).
    fn trim_and_analyse(&mut self, case: &flexrotor::case::Case, rotor: &mut Rotor) -> Result<(), Problem> {
        let options = self.parameters.sim_options()?;
        let (speed, mu) = (in_plane_speed(&self.inputs), self.mu);
        let at = |e: &dyn std::fmt::Display| Problem::error(format!("trim at the in-plane hub speed {speed} m/s of `airspeed`, `u_hub`, `v_hub` (mu = {mu:.4}): {e}"));
        let problem = TrimProblem::from_case(case, mu, options.density, options.modes).map_err(|e| at(&e))?;
        let trim = problem.solve(&NewtonOptions::tools()).map_err(|e| at(&e))?;
        rotor.start_from_trim(&trim).map_err(sim_error("starting from the trim"))?;
        self.inputs[..RotorInputs::FIELDS.len()].copy_from_slice(&rotor.inputs().to_array());
        self.trim = TRIM_RESULTS.iter().map(|c| c.quantity.of_controls(&trim.controls).unwrap_or(0.0)).collect();
        let stability = RotorOptions { inflow_states: [options.inflow == InflowModel::PittPeters; 3], ..RotorOptions::default() };
        let analysis = rotor_stability::analyse(problem.rotor(), &trim, &stability)
            .map_err(|e| Problem::error(format!("Floquet stability about the trim at the in-plane hub speed {speed} m/s (mu = {mu:.4}): {e}")))?;
        self.floquet = analysis.entries;
        Ok(())
    }

    /// The Floquet table about the trim (empty in `march` mode), by increasing fixed-frame
    /// frequency; the FMU exposes its first [`crate::variables::FLOQUET_ENTRIES`] entries.
    pub fn floquet(&mut self) -> Result<&[EigenvalueEntry], Problem> {
        self.prepare_if_initializing()?;
        Ok(&self.floquet)
    }

    fn apply_inputs(&mut self) -> Result<(), Problem> {
        let (inputs, speed) = split_inputs(&self.inputs);
        if let Some(rotor) = self.rotor.as_mut() {
            rotor.set_inputs(&inputs).map_err(sim_error("inputs"))?;
            let speed = match (speed, rotor.options().drivetrain_inertia) {
                ([_, _, torque], Some(_)) => RotorSpeed::Engine { torque },
                ([0.0, omega_dot, _], None) => RotorSpeed::Prescribed { omega: rotor.omega(), omega_dot },
                ([omega, omega_dot, _], None) => RotorSpeed::Prescribed { omega, omega_dot },
            };
            rotor.set_speed(speed).map_err(sim_error("inputs"))?;
        }
        self.outputs = None;
        Ok(())
    }

    fn rotor(&self) -> Result<&Rotor, Problem> {
        self.rotor.as_ref().ok_or_else(rotor_missing)
    }

    fn rotor_mut(&mut self) -> Result<&mut Rotor, Problem> {
        self.rotor.as_mut().ok_or_else(rotor_missing)
    }

    fn outputs(&mut self) -> Result<&RotorOutputs, Problem> {
        self.prepare_if_initializing()?;
        if self.outputs.is_none() {
            // `sample`: the derivative evaluated for the outputs is the next step's first stage.
            let outputs = self.rotor_mut()?.sample();
            self.outputs = Some(outputs);
        }
        Ok(self.outputs.as_ref().expect("just computed"))
    }

    /// FMI `doStep`: marches from `current` (s), which must be the instance's time, by `h`.
    pub fn do_step(&mut self, current: f64, h: f64) -> Result<(), Problem> {
        self.expect("doStep", &[Phase::StepComplete])?;
        let t = self.time();
        if !(current.is_finite() && (current - t).abs() <= 1e-9 * t.abs().max(1.0)) {
            return Err(Problem::error(format!("doStep: currentCommunicationPoint = {current} s, but the instance is at t = {t} s")));
        }
        if !(h.is_finite() && h >= 0.0) {
            return Err(Problem::error(format!("doStep: communicationStepSize = {h} s: must be finite and not negative")));
        }
        let rotor = self.rotor.as_mut().expect("built at initialization");
        let internal = rotor.options().azimuth_step / rotor.omega();
        if h / internal > MAX_STEPS_PER_DO_STEP {
            return Err(Problem::error(format!(
                "doStep: communicationStepSize = {h} s is {:.3e} internal steps of {internal:.3e} s; at most {MAX_STEPS_PER_DO_STEP:e} ({:.1} s) per doStep",
                h / internal,
                MAX_STEPS_PER_DO_STEP * internal
            )));
        }
        self.outputs = None;
        if let Err(e) = rotor.advance(h) {
            self.phase = Phase::Failed;
            return Err(Problem::error(format!("doStep from t = {current} s by {h} s: {e}")));
        }
        self.log_sample()
    }

    /// Logs the rotor if a log is open and a sample is due; a failed write closes the log.
    fn log_sample(&mut self) -> Result<(), Problem> {
        let (Some(log), Some(rotor)) = (self.log.0.as_mut(), self.rotor.as_mut()) else { return Ok(()) };
        let result = log.sample(rotor);
        if result.is_err() {
            self.log = LogSlot::default();
        }
        result
    }

    /// Model Exchange: enters event mode.
    pub fn enter_event_mode(&mut self) -> Result<(), Problem> {
        self.expect("enterEventMode", &[Phase::Event, Phase::ContinuousTime])?;
        self.phase = Phase::Event;
        Ok(())
    }

    /// Model Exchange: leaves event mode (the model has no discrete states or events).
    pub fn enter_continuous_time_mode(&mut self) -> Result<(), Problem> {
        self.expect("enterContinuousTimeMode", &[Phase::Event])?;
        self.phase = Phase::ContinuousTime;
        Ok(())
    }

    /// Model Exchange: checks that a discrete-state update is called in event mode (there are
    /// none to update).
    pub fn new_discrete_states(&self) -> Result<(), Problem> {
        self.expect("newDiscreteStates", &[Phase::Event])
    }

    fn expect_model_exchange(&self, call: &str) -> Result<(), Problem> {
        if self.interface != Interface::ModelExchange {
            return Err(Problem::error(format!("{call}: a Model Exchange call on a Co-Simulation instance")));
        }
        self.expect(call, &[Phase::Event, Phase::ContinuousTime, Phase::Initialization])
    }

    /// Model Exchange: sets the time (s).
    pub fn set_time(&mut self, time: f64) -> Result<(), Problem> {
        self.expect_model_exchange("setTime")?;
        self.prepare()?;
        let rotor = self.rotor.as_mut().expect("just prepared");
        let x = rotor.state().to_vec();
        rotor.set_state(time, &x).map_err(sim_error("setTime"))?;
        self.outputs = None;
        Ok(())
    }

    /// Number of blades and of modes of the built rotor (for the ME slot layout).
    fn layout(&self) -> Result<(usize, usize), Problem> {
        Ok((self.rotor()?.blades(), self.parameters.n_modes()))
    }

    /// The rotor state index of each Model Exchange slot (`None`: an unused slot).
    fn slot_indices(&self) -> Result<Vec<Option<usize>>, Problem> {
        let (blades, n) = self.layout()?;
        let per_blade = 2 * MAX_MODES;
        Ok((0..STATE_SLOTS)
            .map(|slot| {
                if slot < per_blade * MAX_BLADES {
                    let (blade, k) = (slot / per_blade, slot % per_blade);
                    let (rate, mode) = (k / MAX_MODES, k % MAX_MODES);
                    (blade < blades && mode < n).then_some(2 * n * blade + rate * n + mode)
                } else {
                    Some(2 * n * blades + slot - per_blade * MAX_BLADES)
                }
            })
            .collect())
    }

    /// Checks an importer's state count against [`STATE_SLOTS`].
    pub fn check_state_count(&self, nx: usize) -> Result<(), Problem> {
        if nx == STATE_SLOTS { Ok(()) } else { Err(Problem::error(format!("nx = {nx}: the FMU has {STATE_SLOTS} continuous states"))) }
    }

    /// Model Exchange: the state slots into `out` (length [`STATE_SLOTS`]).
    pub fn continuous_states(&mut self, out: &mut [f64]) -> Result<(), Problem> {
        self.expect_model_exchange("getContinuousStates")?;
        self.check_state_count(out.len())?;
        self.state_slots(out)
    }

    /// The state slots; any interface (importers read the state variables in Co-Simulation too).
    fn state_slots(&mut self, out: &mut [f64]) -> Result<(), Problem> {
        self.prepare_if_initializing()?;
        let x = self.rotor()?.state();
        for (o, i) in out.iter_mut().zip(self.slot_indices()?) {
            *o = i.map_or(0.0, |i| x[i]);
        }
        Ok(())
    }

    /// Model Exchange: sets the state from the slots (unused slots are ignored).
    pub fn set_continuous_states(&mut self, slots: &[f64]) -> Result<(), Problem> {
        self.expect_model_exchange("setContinuousStates")?;
        self.check_state_count(slots.len())?;
        self.prepare()?;
        let rotor = self.rotor.as_ref().expect("just prepared");
        let mut x = rotor.state().to_vec();
        for (value, i) in slots.iter().zip(self.slot_indices()?) {
            if let Some(i) = i {
                x[i] = *value;
            }
        }
        let t = rotor.time();
        self.rotor.as_mut().expect("just prepared").set_state(t, &x).map_err(sim_error("setContinuousStates"))?;
        self.outputs = None;
        Ok(())
    }

    /// Model Exchange: the state derivatives into `out` (zero for unused slots).
    pub fn derivatives(&mut self, out: &mut [f64]) -> Result<(), Problem> {
        self.expect_model_exchange("getDerivatives")?;
        self.check_state_count(out.len())?;
        self.derivative_slots(out)
    }

    /// The derivative slots; any interface.
    fn derivative_slots(&mut self, out: &mut [f64]) -> Result<(), Problem> {
        self.prepare_if_initializing()?;
        let rotor = self.rotor()?;
        let mut dx = vec![0.0; rotor.state_len()];
        rotor.derivatives(&mut dx);
        if let Some(i) = dx.iter().position(|d| !d.is_finite()) {
            let names = rotor.state_names();
            return Err(Problem::error(format!("at t = {} s the derivative of `{}` is {}: the model left its domain", rotor.time(), names[i], dx[i])));
        }
        for (o, i) in out.iter_mut().zip(self.slot_indices()?) {
            *o = i.map_or(0.0, |i| dx[i]);
        }
        Ok(())
    }

    /// In initialization mode, builds the rotor so that calculated values can be read.
    fn prepare_if_initializing(&mut self) -> Result<(), Problem> {
        if !self.phase.after_initialization() {
            self.expect("reading a calculated value", &[Phase::Initialization])?;
            self.prepare()?;
        }
        Ok(())
    }

    /// Value of the real variable `vr`.
    pub fn real(&mut self, vr: u32) -> Result<f64, Problem> {
        if let Some(v) = self.parameters.real(vr) {
            return Ok(v);
        }
        let first_output = vr::FIRST_OUTPUT;
        match vr {
            _ if (vr::FIRST_INPUT..vr::FIRST_INPUT + INPUTS.len() as u32).contains(&vr) => Ok(self.inputs[(vr - vr::FIRST_INPUT) as usize]),
            _ if (first_output..first_output + OUTPUTS.len() as u32).contains(&vr) => {
                let channel = OUTPUTS[(vr - first_output) as usize];
                let mount = self.parameters.body_mount();
                let outputs = self.outputs()?;
                let value = channel.quantity.of_outputs(outputs, 0).or_else(|| channel.quantity.of_body(&mount.loads_at_cg(&outputs.hub)));
                value.ok_or_else(|| Problem::error(format!("`{}`: not an output of the marching rotor", channel.name)))
            }
            _ if (vr::FIRST_TRIM..vr::FIRST_TRIM + TRIM_RESULTS.len() as u32).contains(&vr) => {
                self.prepare_if_initializing()?;
                Ok(self.trim[(vr - vr::FIRST_TRIM) as usize])
            }
            _ if floquet_slot(vr).is_some_and(|(_, field)| field != FloquetField::Label) => {
                let (k, field) = floquet_slot(vr).expect("just checked");
                Ok(self.floquet()?.get(k).and_then(|e| field.of(e)).unwrap_or(0.0))
            }
            _ if (STATE_VR..STATE_VR + STATE_SLOTS as u32).contains(&vr) => {
                let mut x = vec![0.0; STATE_SLOTS];
                self.state_slots(&mut x)?;
                Ok(x[(vr - STATE_VR) as usize])
            }
            _ if (DERIVATIVE_VR..DERIVATIVE_VR + STATE_SLOTS as u32).contains(&vr) => {
                let mut dx = vec![0.0; STATE_SLOTS];
                self.derivative_slots(&mut dx)?;
                Ok(dx[(vr - DERIVATIVE_VR) as usize])
            }
            _ => Err(unknown("real", vr)),
        }
    }

    /// Sets the real variable `vr`: a parameter before initialization ends, an input at any
    /// time before termination. Non-finite and out-of-range values are refused.
    pub fn set_real(&mut self, vr: u32, value: f64) -> Result<(), Problem> {
        if self.parameters.real(vr).is_some() {
            self.expect_parameter_phase(vr)?;
            return self.parameters.set(vr, Value::Real(value), None);
        }
        if !(vr::FIRST_INPUT..vr::FIRST_INPUT + INPUTS.len() as u32).contains(&vr) {
            return Err(unknown("settable real", vr));
        }
        self.expect("setting an input", &[Phase::Instantiated, Phase::Initialization, Phase::StepComplete, Phase::Event, Phase::ContinuousTime])?;
        let index = (vr - vr::FIRST_INPUT) as usize;
        check_real(&INPUTS[index], value)?;
        let previous = self.inputs[index];
        self.inputs[index] = value;
        if let Err(e) = self.apply_inputs() {
            self.inputs[index] = previous;
            self.apply_inputs()?;
            return Err(e);
        }
        Ok(())
    }

    fn expect_parameter_phase(&self, vr: u32) -> Result<(), Problem> {
        let name = crate::variables::PARAMETERS.iter().find(|v| v.vr == vr).map_or("?", |v| v.name);
        self.expect(&format!("setting parameter `{name}`"), &[Phase::Instantiated, Phase::Initialization])
    }

    /// Value of the integer variable `vr`.
    pub fn integer(&self, vr: u32) -> Result<i32, Problem> {
        self.parameters.integer(vr).ok_or_else(|| unknown("integer", vr))
    }

    /// Sets the integer parameter `vr`.
    pub fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), Problem> {
        if self.parameters.integer(vr).is_none() {
            return Err(unknown("integer", vr));
        }
        self.expect_parameter_phase(vr)?;
        self.parameters.set(vr, Value::Integer(value), None)
    }

    /// Value of the string variable `vr`: a parameter or a Floquet mode label (empty in an
    /// unused slot).
    pub fn string(&mut self, vr: u32) -> Result<&str, Problem> {
        if let Some((k, FloquetField::Label)) = floquet_slot(vr) {
            return Ok(self.floquet()?.get(k).map_or("", |e| e.label.as_str()));
        }
        self.parameters.string(vr).ok_or_else(|| unknown("string", vr))
    }

    /// Sets the string parameter `vr`.
    pub fn set_string(&mut self, vr: u32, value: &str) -> Result<(), Problem> {
        if self.parameters.string(vr).is_none() {
            return Err(unknown("string", vr));
        }
        self.expect_parameter_phase(vr)?;
        self.parameters.set(vr, Value::Text(value.to_string()), self.resources.as_deref())
    }

    /// Restores a state taken with `clone` (FMI `setFMUstate`), keeping this instance's
    /// interface and resources.
    pub fn restore(&mut self, saved: &Instance) -> Result<(), Problem> {
        if saved.interface != self.interface {
            return Err(Problem::error(format!("setFMUstate: a {:?} state given to a {:?} instance", saved.interface, self.interface)));
        }
        let (resources, log) = (self.resources.take(), std::mem::take(&mut self.log));
        *self = saved.clone();
        (self.resources, self.log) = (resources, log);
        Ok(())
    }

    /// The FMU state as bytes (FMI `serializeFMUstate`, [`crate::snapshot`]): phase,
    /// parameters, inputs, start time, advance ratio, trim results, Floquet table, rotor time
    /// and state, all bit for bit.
    pub fn serialize(&self) -> Vec<u8> {
        let saved = Saved {
            phase: self.phase,
            parameters: self.parameters.clone(),
            inputs: self.inputs.to_vec(),
            start_time: self.start_time,
            mu: self.mu,
            trim: self.trim.clone(),
            floquet: self.floquet.clone(),
            rotor: self.rotor.as_ref().map(|r| (r.time(), r.state().to_vec())),
        };
        saved.to_bytes()
    }

    /// Restores a state from [`Self::serialize`]'s bytes. The rotor is rebuilt only when the
    /// saved parameters differ from the ones this instance's rotor was built with.
    pub fn deserialize(&mut self, bytes: &[u8]) -> Result<(), Problem> {
        let bad = |what: &str| Problem::error(format!("deSerializeFMUstate: {what}"));
        let saved = Saved::from_bytes(bytes)?;
        let inputs: [f64; INPUT_COUNT] = saved.inputs.try_into().map_err(|_| bad("inputs"))?;
        if saved.trim.len() != TRIM_RESULTS.len() {
            return Err(bad("trim results"));
        }
        let mut restored = Self::new(self.interface, self.resources.clone());
        restored.parameters = saved.parameters;
        restored.inputs = inputs;
        restored.start_time = saved.start_time;
        if let Some((time, x)) = saved.rotor {
            let reusable = self.built_with.as_ref() == Some(&restored.parameters);
            let mut rotor = match self.rotor.take() {
                Some(rotor) if reusable => rotor,
                _ => {
                    let case = restored.parameters.case(restored.resources.as_deref())?;
                    Rotor::new(&case, &restored.parameters.sim_options()?).map_err(sim_error("deSerializeFMUstate"))?
                }
            };
            rotor.set_state(time, &x).map_err(sim_error("deSerializeFMUstate"))?;
            restored.rotor = Some(rotor);
            restored.built_with = Some(restored.parameters.clone());
            restored.apply_inputs()?;
        }
        restored.trim = saved.trim;
        restored.floquet = saved.floquet;
        restored.mu = saved.mu;
        restored.phase = saved.phase;
        restored.log = std::mem::take(&mut self.log);
        *self = restored;
        Ok(())
    }
}

fn unknown(kind: &str, vr: u32) -> Problem {
    Problem::error(format!("value reference {vr} is not a {kind} variable of this FMU"))
}

/// The hub's in-plane speed (m/s) of the inputs `inputs` (in [`INPUTS`] order): the airspeed's
/// and the hub velocity's ([`RotorInputs::hub_velocity`]).
fn in_plane_speed(inputs: &[f64; INPUT_COUNT]) -> f64 {
    let [u, v, _] = split_inputs(inputs).0.hub_velocity();
    u.hypot(v)
}

/// The inputs in [`INPUTS`] order as the marching model's and the rotor speed's
/// (`omega`, `omega_dot`, `engine_torque`).
fn split_inputs(inputs: &[f64; INPUT_COUNT]) -> (RotorInputs, [f64; 3]) {
    let (rotor, speed) = inputs.split_at(RotorInputs::FIELDS.len());
    (RotorInputs::from_array(rotor.try_into().expect("the model's inputs come first")), speed.try_into().expect("then the speed's three"))
}
