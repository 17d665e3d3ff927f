//! The FMU's parameters: their values, their checks, and what they make (the case and the
//! marching model's options). The values are held, read, set, checked and serialized in the
//! order and by the kinds of the variable table's [`PARAMETERS`]; the coded choices are
//! decoded through the option enums' tables of names.

use std::path::{Path, PathBuf};

use flexrotor::aero::AeroModel;
use flexrotor::case::Case;
use flexrotor::names::FmuCoded;
use flexrotor::rotor::mount::BodyMount;
use flexrotor::section::SectionMethod;
use flexrotor::sim::{InflowModel, SimOptions, SpeedControl, Start};

use crate::problem::Problem;
use crate::snapshot::{Reader, Writer};
use crate::variables::{Kind, PARAMETERS, Variable, vr};

/// The value of one parameter, of its table kind.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// A real.
    Real(f64),
    /// An integer or a coded choice.
    Integer(i32),
    /// A string.
    Text(String),
}

impl Value {
    /// The start value of `v`.
    fn start(v: &Variable) -> Self {
        match v.kind {
            Kind::Real { start, .. } => Value::Real(start.unwrap_or(0.0)),
            Kind::Integer { .. } | Kind::Choice { .. } => Value::Integer(v.kind.integer_start().unwrap_or(0)),
            Kind::String { start } => Value::Text(start.unwrap_or_default().to_string()),
        }
    }
}

/// The parameter values of one instance, in [`PARAMETERS`] order; defaults are the table's
/// start values.
#[derive(Clone, Debug, PartialEq)]
pub struct Parameters {
    values: Vec<Value>,
}

impl Default for Parameters {
    fn default() -> Self {
        Self { values: PARAMETERS.iter().map(Value::start).collect() }
    }
}

/// The table position of parameter `vr`, if `vr` is a parameter.
fn position(vr: u32) -> Option<usize> {
    PARAMETERS.iter().position(|v| v.vr == vr)
}

impl Parameters {
    fn value(&self, vr: u32) -> Option<&Value> {
        self.values.get(position(vr)?)
    }

    /// The real parameter `vr`, if `vr` is one.
    pub fn real(&self, vr: u32) -> Option<f64> {
        match self.value(vr)? {
            Value::Real(v) => Some(*v),
            _ => None,
        }
    }

    /// The integer (or coded choice) parameter `vr`, if `vr` is one.
    pub fn integer(&self, vr: u32) -> Option<i32> {
        match self.value(vr)? {
            Value::Integer(v) => Some(*v),
            _ => None,
        }
    }

    /// The string parameter `vr`, if `vr` is one.
    pub fn string(&self, vr: u32) -> Option<&str> {
        match self.value(vr)? {
            Value::Text(v) => Some(v),
            _ => None,
        }
    }

    /// Sets parameter `vr` to `value` after checking it against the table (kind, bounds,
    /// choices). A `case` is resolved at once (in `resources`, the FMU's resources/ folder),
    /// so an unknown case is an error here.
    pub fn set(&mut self, vr: u32, value: Value, resources: Option<&Path>) -> Result<(), Problem> {
        let i = position(vr).ok_or_else(|| Problem::error(format!("value reference {vr} is not a parameter of this FMU")))?;
        check(&PARAMETERS[i], &value)?;
        if let (vr::CASE, Value::Text(name)) = (vr, &value) {
            resolve_case(name, resources)?;
        }
        self.values[i] = value;
        Ok(())
    }

    /// Writes the values in table order.
    pub fn write(&self, w: &mut Writer) {
        for value in &self.values {
            match value {
                Value::Real(v) => w.f64(*v),
                Value::Integer(v) => w.i32(*v),
                Value::Text(v) => w.string(v),
            }
        }
    }

    /// Reads what [`Self::write`] wrote and checks every value against the table (a `case`
    /// is resolved when the rotor is built); an error if the bytes end early or a value is
    /// refused.
    pub fn read(r: &mut Reader) -> Result<Self, Problem> {
        let truncated = || Problem::error("deSerializeFMUstate: the parameters are truncated");
        let values = PARAMETERS
            .iter()
            .map(|v| {
                let value = match v.kind {
                    Kind::Real { .. } => Value::Real(r.f64().ok_or_else(truncated)?),
                    Kind::Integer { .. } | Kind::Choice { .. } => Value::Integer(r.i32().ok_or_else(truncated)?),
                    Kind::String { .. } => Value::Text(r.string().ok_or_else(truncated)?),
                };
                check(v, &value).map_err(|e| Problem::error(format!("deSerializeFMUstate: {}", e.message)))?;
                Ok(value)
            })
            .collect::<Result<_, Problem>>()?;
        Ok(Self { values })
    }

    fn real_or_zero(&self, vr: u32) -> f64 {
        self.real(vr).unwrap_or(0.0)
    }

    /// The `case` parameter.
    pub fn case_name(&self) -> &str {
        self.string(vr::CASE).unwrap_or_default()
    }

    /// The `log_file` parameter (empty: no log).
    pub fn log_file(&self) -> &str {
        self.string(vr::LOG_FILE).unwrap_or_default()
    }

    /// The `log_interval` parameter (s).
    pub fn log_interval(&self) -> f64 {
        self.real_or_zero(vr::LOG_INTERVAL)
    }

    /// The `n_modes` parameter.
    pub fn n_modes(&self) -> usize {
        self.integer(vr::N_MODES).map_or(0, |n| n.max(0) as usize)
    }

    /// The coded choice `vr` decoded through its enum's table.
    fn choice<T: FmuCoded>(&self, vr: u32) -> Result<T, Problem> {
        let code = self.integer(vr).ok_or_else(|| Problem::error(format!("value reference {vr} is not a coded choice")))?;
        T::from_fmu_code(code).map_err(|e| Problem::error(e.to_string()))
    }

    /// How the march starts (the `mode` parameter).
    pub fn mode(&self) -> Result<Start, Problem> {
        self.choice(vr::MODE)
    }

    /// The case these parameters name, with `section_analysis` and `omega_ref` applied.
    pub fn case(&self, resources: Option<&Path>) -> Result<Case, Problem> {
        let mut case = resolve_case(self.case_name(), resources)?;
        if let Some(code) = self.integer(vr::SECTION_ANALYSIS).filter(|&c| c != 0) {
            case = case.with_section_method(SectionMethod::from_fmu_code(code).map_err(|e| Problem::error(e.to_string()))?);
        }
        let omega = self.real_or_zero(vr::OMEGA_REF);
        if omega > 0.0 {
            case.blade.omega = omega;
        }
        Ok(case)
    }

    /// Where the rotor sits on the body, for the `body.*` loads.
    pub fn body_mount(&self) -> BodyMount {
        BodyMount {
            shaft_tilt_forward: self.real_or_zero(vr::SHAFT_TILT_FORWARD),
            shaft_tilt_lateral: self.real_or_zero(vr::SHAFT_TILT_LATERAL),
            hub_position: vr::HUB_POSITION.map(|vr| self.real_or_zero(vr)),
        }
    }

    /// The marching model's options.
    pub fn sim_options(&self) -> Result<SimOptions, Problem> {
        let omega = self.real_or_zero(vr::OMEGA_REF);
        Ok(SimOptions {
            modes: self.n_modes(),
            aero: self.choice::<AeroModel>(vr::AERO)?,
            inflow: self.choice::<InflowModel>(vr::INFLOW)?,
            azimuth_step: self.real_or_zero(vr::AZIMUTH_STEP),
            density: self.real_or_zero(vr::RHO),
            omega: (omega > 0.0).then_some(omega),
            drivetrain_inertia: (self.choice::<SpeedControl>(vr::SPEED_CONTROL)? == SpeedControl::Drivetrain).then(|| self.real_or_zero(vr::DRIVETRAIN_INERTIA)),
        })
    }
}

/// A case by name: `resources/<name>.toml` in the FMU first, then a built-in case or a file.
pub fn resolve_case(name: &str, resources: Option<&Path>) -> Result<Case, Problem> {
    let packaged: Option<PathBuf> = resources.map(|r| r.join(format!("{name}.toml"))).filter(|p| p.is_file());
    let case = match packaged {
        Some(path) => Case::load(&path),
        None => Case::resolve(name),
    };
    case.map_err(|e| Problem::error(format!("`case` = \"{name}\": {e}")))
}

/// A value against its variable's kind, bounds and choices.
fn check(v: &Variable, value: &Value) -> Result<(), Problem> {
    match (v.kind, value) {
        (Kind::Real { .. }, Value::Real(x)) => check_real(v, *x),
        (Kind::Integer { min, max, .. }, Value::Integer(x)) if !(min..=max).contains(x) => Err(Problem::error(format!("`{}` = {x}: must lie in [{min}, {max}]", v.name))),
        (Kind::Choice { choices, .. }, Value::Integer(x)) if !choices.iter().any(|(_, code)| code == x) => {
            let items: Vec<String> = choices.iter().map(|(n, code)| format!("{code} = {n}")).collect();
            Err(Problem::error(format!("`{}` = {x}: not one of {}", v.name, items.join(", "))))
        }
        (Kind::Integer { .. } | Kind::Choice { .. }, Value::Integer(_)) | (Kind::String { .. }, Value::Text(_)) => Ok(()),
        _ => Err(Problem::error(format!("`{}`: a value of another type ({value:?})", v.name))),
    }
}

/// A real value against the variable's bounds; non-finite values are errors.
pub fn check_real(v: &Variable, value: f64) -> Result<(), Problem> {
    if !value.is_finite() {
        return Err(Problem::error(format!("`{}` = {value}: must be finite", v.name)));
    }
    if let Kind::Real { min, max, .. } = v.kind {
        let below = min.is_some_and(|m| value < m);
        let above = max.is_some_and(|m| value > m);
        if below || above {
            return Err(Problem::error(format!("`{}` = {value}: must lie in [{}, {}]", v.name, min.unwrap_or(f64::NEG_INFINITY), max.unwrap_or(f64::INFINITY))));
        }
    }
    Ok(())
}
