//! The FMU's parameters: their values, their checks, and what they make (the case and the
//! marching model's options).

use std::path::{Path, PathBuf};

use flexrotor::case::Case;
use flexrotor::sim::{AeroModel, InflowModel, SimOptions};

use crate::problem::Problem;
use crate::variables::{AERO, Choices, INFLOW, Kind, MODE, PARAMETERS, Variable, vr};

/// What the FMU does at initialization (the `mode` parameter).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// March from the blades at rest.
    March,
    /// Coupled propulsive trim at the initial airspeed, then march from its periodic state.
    Trim,
}

/// The parameter values of one instance; defaults are the variable table's start values.
#[derive(Clone, Debug, PartialEq)]
pub struct Parameters {
    /// `case`: a built-in name, a file in the FMU's resources/ or a case file path.
    pub case: String,
    /// `mode` (a [`MODE`] code).
    pub mode: i32,
    /// `aero` (an [`AERO`] code).
    pub aero: i32,
    /// `inflow` (an [`INFLOW`] code).
    pub inflow: i32,
    /// `n_modes`.
    pub n_modes: i32,
    /// `azimuth_step` (rad).
    pub azimuth_step: f64,
    /// `rho` (kg/m^3).
    pub rho: f64,
    /// `omega` (rad/s, 0: the case's).
    pub omega: f64,
    /// `log_file` (empty: none).
    pub log_file: String,
    /// `log_interval` (s).
    pub log_interval: f64,
}

fn parameter(vr: u32) -> &'static Variable {
    PARAMETERS.iter().find(|v| v.vr == vr).expect("every parameter value reference is in the table")
}

fn real_start(vr: u32) -> f64 {
    match parameter(vr).kind {
        Kind::Real { start: Some(s), .. } => s,
        _ => unreachable!("parameter {vr} is a real with a start value"),
    }
}

fn integer_start(vr: u32) -> i32 {
    match parameter(vr).kind {
        Kind::Integer { start, .. } => start,
        _ => unreachable!("parameter {vr} is an integer"),
    }
}

fn string_start(vr: u32) -> String {
    match parameter(vr).kind {
        Kind::String { start } => start.unwrap_or_default().to_string(),
        _ => unreachable!("parameter {vr} is a string"),
    }
}

impl Default for Parameters {
    fn default() -> Self {
        Self {
            case: string_start(vr::CASE),
            mode: integer_start(vr::MODE),
            aero: integer_start(vr::AERO),
            inflow: integer_start(vr::INFLOW),
            n_modes: integer_start(vr::N_MODES),
            azimuth_step: real_start(vr::AZIMUTH_STEP),
            rho: real_start(vr::RHO),
            omega: real_start(vr::OMEGA),
            log_file: string_start(vr::LOG_FILE),
            log_interval: real_start(vr::LOG_INTERVAL),
        }
    }
}

impl Parameters {
    /// The real parameter `vr`, if `vr` is one.
    pub fn real(&self, vr: u32) -> Option<f64> {
        Some(match vr {
            vr::AZIMUTH_STEP => self.azimuth_step,
            vr::RHO => self.rho,
            vr::OMEGA => self.omega,
            vr::LOG_INTERVAL => self.log_interval,
            _ => return None,
        })
    }

    /// Sets the real parameter `vr` after checking it against the table's bounds.
    pub fn set_real(&mut self, vr: u32, value: f64) -> Result<(), Problem> {
        let v = parameter(vr);
        check_real(v, value)?;
        let slot = match vr {
            vr::AZIMUTH_STEP => &mut self.azimuth_step,
            vr::RHO => &mut self.rho,
            vr::OMEGA => &mut self.omega,
            vr::LOG_INTERVAL => &mut self.log_interval,
            _ => unreachable!("the caller passes real parameters only"),
        };
        *slot = value;
        Ok(())
    }

    /// The integer parameter `vr`, if `vr` is one.
    pub fn integer(&self, vr: u32) -> Option<i32> {
        Some(match vr {
            vr::MODE => self.mode,
            vr::AERO => self.aero,
            vr::INFLOW => self.inflow,
            vr::N_MODES => self.n_modes,
            _ => return None,
        })
    }

    /// Sets the integer parameter `vr` after checking it (a coded choice against its items).
    pub fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), Problem> {
        let v = parameter(vr);
        let (slot, choices) = match vr {
            vr::MODE => (&mut self.mode, Some(MODE)),
            vr::AERO => (&mut self.aero, Some(AERO)),
            vr::INFLOW => (&mut self.inflow, Some(INFLOW)),
            vr::N_MODES => (&mut self.n_modes, None),
            _ => unreachable!("the caller passes integer parameters only"),
        };
        match (choices, v.kind) {
            (Some(choices), _) => check_choice(v.name, choices, value)?,
            (None, Kind::Integer { min, max, .. }) if !(min..=max).contains(&value) => {
                return Err(Problem::error(format!("`{}` = {value}: must lie in [{min}, {max}]", v.name)));
            }
            _ => {}
        }
        *slot = value;
        Ok(())
    }

    /// The string parameter `vr`, if `vr` is one.
    pub fn string(&self, vr: u32) -> Option<&str> {
        match vr {
            vr::CASE => Some(&self.case),
            vr::LOG_FILE => Some(&self.log_file),
            _ => None,
        }
    }

    /// Sets the string parameter `vr`. A `case` is resolved at once, so an unknown case is an
    /// error here; a `log_file` is opened at the end of initialization.
    pub fn set_string(&mut self, vr: u32, value: &str, resources: Option<&Path>) -> Result<(), Problem> {
        match vr {
            vr::CASE => {
                resolve_case(value, resources)?;
                self.case = value.to_string();
                Ok(())
            }
            vr::LOG_FILE => {
                self.log_file = value.to_string();
                Ok(())
            }
            _ => unreachable!("the caller passes string parameters only"),
        }
    }

    /// The mode.
    pub fn mode(&self) -> Mode {
        if self.mode == 2 { Mode::Trim } else { Mode::March }
    }

    /// The case these parameters name, with `omega` applied.
    pub fn case(&self, resources: Option<&Path>) -> Result<Case, Problem> {
        let mut case = resolve_case(&self.case, resources)?;
        if self.omega > 0.0 {
            case.blade.omega = self.omega;
        }
        Ok(case)
    }

    /// The marching model's options.
    pub fn sim_options(&self) -> SimOptions {
        SimOptions {
            modes: self.n_modes as usize,
            aero: if self.aero == 2 { AeroModel::LeishmanBeddoes } else { AeroModel::QuasiSteady },
            inflow: if self.inflow == 1 { InflowModel::Drees } else { InflowModel::PittPeters },
            azimuth_step: self.azimuth_step,
            density: self.rho,
            omega: (self.omega > 0.0).then_some(self.omega),
        }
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

/// A real value against the variable's bounds; non-finite values are errors.
pub fn check_real(v: &Variable, value: f64) -> Result<(), Problem> {
    if !value.is_finite() {
        return Err(Problem::error(format!("`{}` = {value}: must be finite", v.name)));
    }
    if let Kind::Real { min, max, .. } = v.kind {
        let below = min.is_some_and(|m| value < m);
        let above = max.is_some_and(|m| value > m);
        if below || above {
            return Err(Problem::error(format!(
                "`{}` = {value}: must lie in [{}, {}]",
                v.name,
                min.unwrap_or(f64::NEG_INFINITY),
                max.unwrap_or(f64::INFINITY)
            )));
        }
    }
    Ok(())
}

fn check_choice(name: &str, choices: Choices, value: i32) -> Result<(), Problem> {
    if choices.iter().any(|(_, v)| *v == value) {
        return Ok(());
    }
    let items: Vec<String> = choices.iter().map(|(n, v)| format!("{v} = {n}")).collect();
    Err(Problem::error(format!("`{name}` = {value}: not one of {}", items.join(", "))))
}
