//! The one table of the FMU's variables: names, value references, causality, variability,
//! units, start values, bounds and descriptions. The modelDescription.xml files
//! ([`crate::model_description`]) and the value access of an instance ([`crate::instance`]) are
//! both read off it; docs/fmu.md lists it for people.
//!
//! The inputs, outputs and trim results take their names, units and descriptions from the
//! library's channel table (`flexrotor::log::table`), the coded choices of `mode`, `aero` and
//! `inflow` from the option enums' tables of names (`flexrotor::names`). Angles are radians
//! (display unit degrees), everything else SI (docs/conventions.md).

use std::borrow::Cow;
use std::sync::LazyLock;

use flexrotor::aero::AeroModel;
use flexrotor::log::table::SPEED_INPUTS;
use flexrotor::log::table::{CHANNELS, Channel, FLOQUET_FIELDS, FloquetField, Group};
use flexrotor::names::FmuCoded;
use flexrotor::sim::{INFLOW_STATES, InflowModel, RotorInputs, SpeedControl, Start};

/// What a variable is to the importer (FMI 2.0 section 2.2.7, FMI 3.0 section 2.4.7.4).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    /// Set before initialization, fixed afterwards.
    Parameter,
    /// Computed by the FMU during initialization, fixed afterwards.
    CalculatedParameter,
    /// Set by the importer, read by the model.
    Input,
    /// Computed by the model.
    Output,
    /// Internal (the Model Exchange states and their derivatives).
    Local,
}

/// When a variable can change (FMI 2.0 section 2.2.7).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    /// Set once, before initialization ends.
    Fixed,
    /// Changes at any time.
    Continuous,
}

/// The value type of a variable with its type-specific attributes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kind {
    /// A real (FMI 2 Real, FMI 3 Float64).
    Real {
        /// Unit name from [`crate::units::UNITS`] (`None`: dimensionless, no unit).
        unit: Option<&'static str>,
        /// Start value (`None` for calculated variables).
        start: Option<f64>,
        /// Lower bound accepted by the setter.
        min: Option<f64>,
        /// Upper bound accepted by the setter.
        max: Option<f64>,
    },
    /// A coded choice (FMI 2 Integer, FMI 3 Int32) of an option enum's table.
    Choice {
        /// The name of the start choice.
        start: &'static str,
        /// The codes.
        choices: Choices,
    },
    /// An integer (FMI 2 Integer, FMI 3 Int32).
    Integer {
        /// Start value.
        start: i32,
        /// Lower bound.
        min: i32,
        /// Upper bound.
        max: i32,
    },
    /// A string.
    String {
        /// Start value (`None` for calculated variables).
        start: Option<&'static str>,
    },
}

impl Kind {
    /// The integer start value of an integer or a choice.
    pub fn integer_start(&self) -> Option<i32> {
        match *self {
            Kind::Integer { start, .. } => Some(start),
            Kind::Choice { start, choices } => choice_code(choices, start),
            _ => None,
        }
    }

    /// The integer bounds of an integer or a choice (a choice's smallest and largest code).
    pub fn integer_bounds(&self) -> Option<(i32, i32)> {
        match *self {
            Kind::Integer { min, max, .. } => Some((min, max)),
            Kind::Choice { choices, .. } => Some((choices.iter().map(|c| c.1).min()?, choices.iter().map(|c| c.1).max()?)),
            _ => None,
        }
    }
}

/// The code of the choice called `name`.
pub fn choice_code(choices: Choices, name: &str) -> Option<i32> {
    choices.iter().find(|(n, _)| *n == name).map(|(_, code)| *code)
}

/// One variable of the FMU.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    /// Structured name (FMI `variableNamingConvention="structured"`).
    pub name: &'static str,
    /// Value reference, unique over the whole table.
    pub vr: u32,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// Type, unit, start, bounds.
    pub kind: Kind,
    /// One line for the importer's user (a choice's codes are added in the model description).
    pub description: Cow<'static, str>,
}

impl Variable {
    /// The description as the model description gives it: with a choice's codes.
    pub fn documentation(&self) -> Cow<'_, str> {
        match self.kind {
            Kind::Choice { choices, .. } => {
                let codes: Vec<String> = choices.iter().map(|(name, code)| format!("{code} = {name}")).collect();
                Cow::Owned(format!("{}: {}", self.description, codes.join(", ")))
            }
            _ => Cow::Borrowed(&self.description),
        }
    }
}

/// The coded choices of an integer parameter, `(name, value)`. Integers rather than FMI
/// enumerations, which libcosim ignores.
pub type Choices = &'static [(&'static str, i32)];

/// `mode`: how the march starts (`flexrotor::sim::Start`).
pub const MODE: Choices = Start::CODES;
/// `aero`: section aerodynamics (`flexrotor::aero::AeroModel`).
pub const AERO: Choices = AeroModel::CODES;
/// `inflow`: rotor inflow model (`flexrotor::sim::InflowModel`).
pub const INFLOW: Choices = InflowModel::CODES;
/// `speed_control`: the rotor speed prescribed or the drivetrain's state
/// (`flexrotor::sim::SpeedControl`).
pub const SPEED_CONTROL: Choices = SpeedControl::CODES;

/// `section_analysis`: how the case's box sections are computed: as each section's own
/// `analysis` key says (0), or all by one of `flexrotor::section::SectionMethod`'s choices,
/// with their codes (checked against the library's table by `fmu/tests/channels.rs`).
pub const SECTION_ANALYSIS: Choices = &[("case", 0), ("thin-walled", 1), ("finite-element", 2)];

/// Largest `n_modes` the FMU accepts; it also sizes the Model Exchange state slots.
pub const MAX_MODES: usize = 10;
/// Largest blade count a Model Exchange instance holds (the paper's rotor has 4).
pub const MAX_BLADES: usize = 4;
/// Model Exchange state slots: `2 MAX_MODES` per blade, three inflow states, the azimuth.
pub const STATE_SLOTS: usize = 2 * MAX_MODES * MAX_BLADES + 4;

/// Value references of the parameters (1..), inputs (100..), outputs (200..), trim results
/// (300..) and the Floquet table (400..); the Model Exchange states are [`STATE_VR`].. and
/// their derivatives [`DERIVATIVE_VR`]...
pub mod vr {
    /// `case` (string).
    pub const CASE: u32 = 1;
    /// `mode` (integer, items of [`super::MODE`]).
    pub const MODE: u32 = 2;
    /// `aero` (integer, items of [`super::AERO`]).
    pub const AERO: u32 = 3;
    /// `inflow` (integer, items of [`super::INFLOW`]).
    pub const INFLOW: u32 = 4;
    /// `n_modes` (integer).
    pub const N_MODES: u32 = 5;
    /// `azimuth_step` (rad).
    pub const AZIMUTH_STEP: u32 = 6;
    /// `rho` (kg/m^3).
    pub const RHO: u32 = 7;
    /// `omega_ref` (rad/s).
    pub const OMEGA_REF: u32 = 8;
    /// `log_file` (string).
    pub const LOG_FILE: u32 = 9;
    /// `log_interval` (s).
    pub const LOG_INTERVAL: u32 = 10;
    /// `section_analysis` (integer, items of [`super::SECTION_ANALYSIS`]).
    pub const SECTION_ANALYSIS: u32 = 11;
    /// `speed_control` (integer, items of [`super::SPEED_CONTROL`]).
    pub const SPEED_CONTROL: u32 = 12;
    /// `drivetrain_inertia` (kg m^2).
    pub const DRIVETRAIN_INERTIA: u32 = 13;
    /// `shaft_tilt_forward` (rad).
    pub const SHAFT_TILT_FORWARD: u32 = 14;
    /// `shaft_tilt_lateral` (rad).
    pub const SHAFT_TILT_LATERAL: u32 = 15;
    /// `hub_x`, `hub_y`, `hub_z` (m): 16, 17, 18.
    pub const HUB_POSITION: [u32; 3] = [16, 17, 18];
    /// First input, `theta0`; the inputs follow in `RotorInputs::FIELDS` order, then the
    /// rotor speed's (`flexrotor::log::table::SPEED_INPUTS`).
    pub const FIRST_INPUT: u32 = 100;
    /// First output; the outputs follow in [`super::OUTPUTS`] order.
    pub const FIRST_OUTPUT: u32 = 200;
    /// First trim result; they follow in [`super::TRIM_RESULTS`] order.
    pub const FIRST_TRIM: u32 = 300;
    /// First Floquet table variable, `floquet[1].re`; entry `k` (1-based) has the value
    /// references `FIRST_FLOQUET + 5 (k - 1) + f`, `f` indexing the library's Floquet fields
    /// (`flexrotor::log::table::FLOQUET_FIELDS`).
    pub const FIRST_FLOQUET: u32 = 400;
}

/// Value reference of Model Exchange state slot 0.
pub const STATE_VR: u32 = 1000;
/// Value reference of the derivative of state slot 0.
pub const DERIVATIVE_VR: u32 = 2000;

const DEG: f64 = std::f64::consts::PI / 180.0;

const fn parameter(name: &'static str, vr: u32, kind: Kind, description: &'static str) -> Variable {
    Variable { name, vr, causality: Causality::Parameter, variability: Variability::Fixed, kind, description: Cow::Borrowed(description) }
}

const fn real(unit: &'static str, start: f64, min: f64, max: f64) -> Kind {
    Kind::Real { unit: Some(unit), start: Some(start), min: Some(min), max: Some(max) }
}

/// The parameters, set before initialization.
pub static PARAMETERS: [Variable; 18] = [
    parameter(
        "case",
        vr::CASE,
        Kind::String { start: Some("baseline") },
        "Case: a built-in name (baseline, symmetric_a, symmetric_b, symmetric_c, antisymmetric, baseline_twisted) or a case file path",
    ),
    parameter("mode", vr::MODE, Kind::Choice { start: "rest", choices: MODE }, "How the march starts (rest: from the blades at rest; trim: coupled propulsive trim, then from it)"),
    parameter("aero", vr::AERO, Kind::Choice { start: "quasi-steady", choices: AERO }, "Section aerodynamics"),
    parameter("inflow", vr::INFLOW, Kind::Choice { start: "pitt-peters", choices: INFLOW }, "Inflow model (frozen: the Pitt-Peters states held where they start)"),
    parameter("n_modes", vr::N_MODES, Kind::Integer { start: 8, min: 1, max: MAX_MODES as i32 }, "Coupled blade modes kept (the paper: 8)"),
    parameter("azimuth_step", vr::AZIMUTH_STEP, real("rad", flexrotor::sim::DEFAULT_AZIMUTH_STEP, 1e-4, 0.2), "Internal fixed integration step as an azimuth increment"),
    parameter("rho", vr::RHO, real("kg/m3", 1.225, 0.01, 2.0), "Air density"),
    parameter("omega_ref", vr::OMEGA_REF, real("rad/s", 0.0, 0.0, 1000.0), "Reference rotor speed (the blade's modes, mu, the inflow and CT are by it); 0 takes the case's"),
    parameter(
        "log_file",
        vr::LOG_FILE,
        Kind::String { start: Some("") },
        "MCAP time-history log path (Co-Simulation; trim mode also writes <stem>.floquet.json beside it); empty: no log",
    ),
    parameter(
        "log_interval",
        vr::LOG_INTERVAL,
        real("s", 0.0, 0.0, 1e6),
        "Time between log records (at the first communication point on or after each multiple); 0: every communication point",
    ),
    parameter(
        "section_analysis",
        vr::SECTION_ANALYSIS,
        Kind::Choice { start: "case", choices: SECTION_ANALYSIS },
        "Analysis of the case's box sections (case: each section's own `analysis` key; thin-walled; finite-element: meshed ply by ply)",
    ),
    parameter(
        "speed_control",
        vr::SPEED_CONTROL,
        Kind::Choice { start: "prescribed", choices: SPEED_CONTROL },
        "Rotor speed: prescribed by the inputs omega and omega_dot, or the drivetrain's state driven by engine_torque (Co-Simulation)",
    ),
    parameter(
        "drivetrain_inertia",
        vr::DRIVETRAIN_INERTIA,
        real("kg.m2", 0.0, 0.0, 1e7),
        "The drivetrain's inertia about the shaft, the blades' not included (speed_control = drivetrain)",
    ),
    parameter(
        "shaft_tilt_forward",
        vr::SHAFT_TILT_FORWARD,
        real("rad", 0.0, -0.5, 0.5),
        "The shaft's forward tilt from the body's -z axis, for the body.* loads (+ the shaft's top forward)",
    ),
    parameter("shaft_tilt_lateral", vr::SHAFT_TILT_LATERAL, real("rad", 0.0, -0.5, 0.5), "The shaft's tilt toward starboard, for the body.* loads"),
    parameter("hub_x", vr::HUB_POSITION[0], real("m", 0.0, -100.0, 100.0), "The hub centre forward of the centre of gravity, body axes, for the body.* loads"),
    parameter("hub_y", vr::HUB_POSITION[1], real("m", 0.0, -100.0, 100.0), "The hub centre starboard of the centre of gravity, body axes"),
    parameter("hub_z", vr::HUB_POSITION[2], real("m", 0.0, -100.0, 100.0), "The hub centre below the centre of gravity, body axes (negative: above)"),
];

/// The number of inputs: `RotorInputs::FIELDS` and the rotor speed's.
pub const INPUT_COUNT: usize = RotorInputs::FIELDS.len() + SPEED_INPUTS.len();

/// Start value and bounds `(start, min, max)` of each input, in `RotorInputs::FIELDS` order,
/// then the rotor speed's.
const INPUT_RANGES: [(f64, f64, f64); INPUT_COUNT] = [
    (8.0 * DEG, -0.5, 0.5),
    (0.0, -0.5, 0.5),
    (0.0, -0.5, 0.5),
    (0.0, -1.5, 1.5),
    (0.0, -1.5, 1.5),
    (0.0, 0.0, 150.0),
    (0.0, -5.0, 5.0),
    (0.0, -5.0, 5.0),
    (0.0, -150.0, 150.0),
    (0.0, -150.0, 150.0),
    (0.0, -50.0, 50.0),
    (0.0, -5.0, 5.0),
    (0.0, -100.0, 100.0),
    (0.0, -100.0, 100.0),
    (0.0, -100.0, 100.0),
    (0.0, -20.0, 20.0),
    (0.0, -20.0, 20.0),
    (0.0, -20.0, 20.0),
    (0.0, 0.0, 1000.0),
    (0.0, -100.0, 100.0),
    (0.0, -1e7, 1e7),
];

/// A table channel as an FMU variable: its name, unit and description with sign and frame.
fn from_channel(c: &Channel, vr: u32, causality: Causality, variability: Variability, kind: Kind) -> Variable {
    Variable { name: c.name, vr, causality, variability, kind, description: Cow::Owned(c.documentation()) }
}

/// The inputs: the channel table's, in `flexrotor::sim::RotorInputs::FIELDS` order.
pub static INPUTS: LazyLock<Vec<Variable>> = LazyLock::new(|| {
    flexrotor::log::table::channels(Group::Input, |o| o.fmu)
        .zip(INPUT_RANGES)
        .zip(vr::FIRST_INPUT..)
        .map(|((c, (start, min, max)), vr)| {
            from_channel(c, vr, Causality::Input, Variability::Continuous, Kind::Real { unit: c.unit, start: Some(start), min: Some(min), max: Some(max) })
        })
        .collect()
});

/// The outputs: the channel table's FMU channels that the marching model computes (hub loads,
/// rotor performance and azimuth, inflow states, blade 1), in table order; value references
/// from [`vr::FIRST_OUTPUT`].
pub static OUTPUTS: LazyLock<Vec<&'static Channel>> = LazyLock::new(|| CHANNELS.iter().filter(|c| c.outputs.fmu && !matches!(c.group, Group::Input | Group::Trim)).collect());

/// The trim results (calculated parameters; zero in `rest` mode): the channel table's trim
/// channels, in table order; value references from [`vr::FIRST_TRIM`].
pub static TRIM_RESULTS: LazyLock<Vec<&'static Channel>> = LazyLock::new(|| flexrotor::log::table::channels(Group::Trim, |o| o.fmu).collect());

/// Entries of the Floquet table the FMU exposes: the eigenvalue count of a [`MAX_BLADES`]-bladed
/// rotor at [`MAX_MODES`] modes with the three Pitt-Peters states (two states per blade mode
/// and blade, one entry per real eigenvalue or conjugate pair), so that every 4-bladed table
/// fits whole. A rotor with more blades (Co-Simulation only) exposes its first entries.
pub const FLOQUET_ENTRIES: usize = 2 * MAX_MODES * MAX_BLADES + 3;

/// The Floquet table's variable names, `floquet[k].<field>` for k = 1..=[`FLOQUET_ENTRIES`],
/// in value-reference order (made once: the table's names are `&'static str`).
static FLOQUET_NAMES: std::sync::LazyLock<Vec<String>> =
    std::sync::LazyLock::new(|| (1..=FLOQUET_ENTRIES).flat_map(|k| FLOQUET_FIELDS.iter().map(move |f| format!("floquet[{k}].{}", f.name))).collect());

/// Which entry (0-based) and field a Floquet value reference is, if it is one.
pub fn floquet_slot(vr: u32) -> Option<(usize, FloquetField)> {
    let i = vr.checked_sub(vr::FIRST_FLOQUET)? as usize;
    (i < FLOQUET_ENTRIES * FLOQUET_FIELDS.len()).then(|| (i / FLOQUET_FIELDS.len(), FLOQUET_FIELDS[i % FLOQUET_FIELDS.len()].field))
}

/// The Floquet table's variables (calculated parameters; in `march` mode every slot unused):
/// the library's Floquet fields (`flexrotor::log::table::FLOQUET_FIELDS`) of each entry, their
/// descriptions saying what an unused slot holds.
fn floquet_variables() -> impl Iterator<Item = Variable> {
    FLOQUET_NAMES.iter().zip(FLOQUET_FIELDS.iter().cycle()).zip(vr::FIRST_FLOQUET..).map(|((name, f), vr)| {
        let (kind, unused) = match f.field {
            FloquetField::Label => (Kind::String { start: None }, "empty"),
            _ => (Kind::Real { unit: f.unit, start: None, min: None, max: None }, "0"),
        };
        Variable {
            name,
            vr,
            causality: Causality::CalculatedParameter,
            variability: Variability::Fixed,
            kind,
            description: Cow::Owned(format!("{}; {unused} in an unused slot", f.description)),
        }
    })
}

/// Every variable but the Model Exchange states, in value-reference order.
pub fn common() -> Vec<Variable> {
    let calculated = |c: &Channel| Kind::Real { unit: c.unit, start: None, min: None, max: None };
    let outputs = OUTPUTS.iter().zip(vr::FIRST_OUTPUT..).map(|(c, vr)| from_channel(c, vr, Causality::Output, Variability::Continuous, calculated(c)));
    let trim = TRIM_RESULTS.iter().zip(vr::FIRST_TRIM..).map(|(c, vr)| from_channel(c, vr, Causality::CalculatedParameter, Variability::Fixed, calculated(c)));
    PARAMETERS.iter().cloned().chain(INPUTS.iter().cloned()).chain(outputs).chain(trim).chain(floquet_variables()).collect()
}

/// A Model Exchange state slot's name, unit and description. Slot layout: per blade `m`
/// (1..=[`MAX_BLADES`]) `MAX_MODES` modal displacements `eta<k>` then their time rates, then
/// the inflow states and the azimuth (the order of `flexrotor::sim::Rotor::state_names`).
/// Slots past the instance's `n_modes` or blade count stay zero with zero derivative. The
/// modal coordinates of unit-mass modes carry no unit of their own.
pub fn state_slot(slot: usize) -> (String, Option<&'static str>, String) {
    let per_blade = 2 * MAX_MODES;
    if slot < per_blade * MAX_BLADES {
        let (blade, k) = (slot / per_blade + 1, slot % per_blade);
        if k < MAX_MODES {
            (format!("state.blade{blade}.eta{}", k + 1), None, format!("Blade {blade} modal displacement {}", k + 1))
        } else {
            let k = k - MAX_MODES + 1;
            (format!("state.blade{blade}.eta{k}_dot"), None, format!("Blade {blade} modal displacement {k} time rate"))
        }
    } else {
        let k = slot - per_blade * MAX_BLADES;
        match INFLOW_STATES.get(k) {
            Some(state) => {
                let channel = CHANNELS.iter().find(|c| c.group == Group::Inflow && c.leaf() == *state);
                (format!("state.{state}"), None, channel.map_or_else(|| "Induced inflow state".into(), |c| c.documentation()))
            }
            None => ("state.azimuth".into(), Some("rad"), "Blade 1 azimuth, not wrapped".into()),
        }
    }
}

/// Unit of the time derivative of a state of unit `unit` (`None`: no unit).
pub fn derivative_unit(unit: Option<&str>) -> Option<&'static str> {
    unit.map(|_| "rad/s")
}
