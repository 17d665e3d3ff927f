//! The one table of the FMU's variables: names, value references, causality, variability,
//! units, start values, bounds and descriptions. The modelDescription.xml files
//! ([`crate::model_description`]) and the value access of an instance ([`crate::instance`]) are
//! both read off it; docs/fmu.md lists it for people.
//!
//! Angles are radians (display unit degrees), everything else SI (docs/conventions.md).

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

/// One variable of the FMU.
#[derive(Clone, Copy, Debug, PartialEq)]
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
    /// One line for the importer's user.
    pub description: &'static str,
}

/// The coded choices of an integer parameter, `(name, value)`. Integers rather than FMI
/// enumerations, which libcosim ignores.
pub type Choices = &'static [(&'static str, i32)];

/// `mode`: what happens at initialization.
pub const MODE: Choices = &[("march", 1), ("trim", 2)];
/// `aero`: section aerodynamics.
pub const AERO: Choices = &[("quasi-steady", 1), ("leishman-beddoes", 2)];
/// `inflow`: rotor inflow model.
pub const INFLOW: Choices = &[("drees", 1), ("pitt-peters", 2)];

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
    /// `omega` (rad/s).
    pub const OMEGA: u32 = 8;
    /// `log_file` (string).
    pub const LOG_FILE: u32 = 9;
    /// `log_interval` (s).
    pub const LOG_INTERVAL: u32 = 10;
    /// First input, `theta0`; the eight inputs follow in `RotorInputs::FIELDS` order.
    pub const FIRST_INPUT: u32 = 100;
    /// First output, `hub.Fx`; the outputs follow in [`super::OUTPUTS`] order.
    pub const FIRST_OUTPUT: u32 = 200;
    /// First trim result, `trim.theta0`; they follow in [`super::TRIM_RESULTS`] order.
    pub const FIRST_TRIM: u32 = 300;
    /// First Floquet table variable, `floquet[1].re`; entry `k` (1-based) has the value
    /// references `FIRST_FLOQUET + 5 (k - 1) + f`, `f` indexing [`super::FLOQUET_FIELDS`].
    pub const FIRST_FLOQUET: u32 = 400;
}

/// Value reference of Model Exchange state slot 0.
pub const STATE_VR: u32 = 1000;
/// Value reference of the derivative of state slot 0.
pub const DERIVATIVE_VR: u32 = 2000;

const DEG: f64 = std::f64::consts::PI / 180.0;

const fn parameter(name: &'static str, vr: u32, kind: Kind, description: &'static str) -> Variable {
    Variable { name, vr, causality: Causality::Parameter, variability: Variability::Fixed, kind, description }
}

/// An integer choosing item 1 or 2 of its [`Choices`].
const fn choice(start: i32) -> Kind {
    Kind::Integer { start, min: 1, max: 2 }
}

const fn real(unit: &'static str, start: f64, min: f64, max: f64) -> Kind {
    Kind::Real { unit: Some(unit), start: Some(start), min: Some(min), max: Some(max) }
}

const fn input(name: &'static str, index: u32, unit: &'static str, start: f64, min: f64, max: f64, description: &'static str) -> Variable {
    Variable {
        name,
        vr: vr::FIRST_INPUT + index,
        causality: Causality::Input,
        variability: Variability::Continuous,
        kind: real(unit, start, min, max),
        description,
    }
}

/// The parameters, set before initialization.
pub const PARAMETERS: [Variable; 10] = [
    parameter(
        "case",
        vr::CASE,
        Kind::String { start: Some("baseline") },
        "Case: a built-in name (baseline, symmetric_a, symmetric_b, symmetric_c, antisymmetric, baseline_twisted) or a case file path",
    ),
    parameter("mode", vr::MODE, choice(1), "1 = march: from the blades at rest; 2 = trim: coupled propulsive trim, then march from it"),
    parameter("aero", vr::AERO, choice(1), "Section aerodynamics: 1 = quasi-steady, 2 = Leishman-Beddoes"),
    parameter("inflow", vr::INFLOW, choice(2), "Inflow: 1 = Drees (momentum mean), 2 = Pitt-Peters dynamic inflow"),
    parameter(
        "n_modes",
        vr::N_MODES,
        Kind::Integer { start: 8, min: 1, max: MAX_MODES as i32 },
        "Coupled blade modes kept (the paper: 8)",
    ),
    parameter("azimuth_step", vr::AZIMUTH_STEP, real("rad", flexrotor::sim::DEFAULT_AZIMUTH_STEP, 1e-4, 0.2), "Internal fixed integration step as an azimuth increment"),
    parameter("rho", vr::RHO, real("kg/m3", 1.225, 0.01, 2.0), "Air density"),
    parameter("omega", vr::OMEGA, real("rad/s", 0.0, 0.0, 1000.0), "Rotor speed; 0 takes the case's"),
    parameter("log_file", vr::LOG_FILE, Kind::String { start: Some("") }, "MCAP time-history log path (Co-Simulation; trim mode also writes <stem>.floquet.json beside it); empty: no log"),
    parameter("log_interval", vr::LOG_INTERVAL, real("s", 0.0, 0.0, 1e6), "Time between log records (at the first communication point on or after each multiple); 0: every communication point"),
];

/// The inputs, in `flexrotor::sim::RotorInputs::FIELDS` order.
pub const INPUTS: [Variable; 8] = [
    input("theta0", 0, "rad", 8.0 * DEG, -0.5, 0.5, "Collective pitch at 0.75 R"),
    input("theta1c", 1, "rad", 0.0, -0.5, 0.5, "Lateral cyclic pitch (cos psi coefficient)"),
    input("theta1s", 2, "rad", 0.0, -0.5, 0.5, "Longitudinal cyclic pitch (sin psi coefficient)"),
    input("alpha_s", 3, "rad", 0.0, -1.5, 1.5, "Longitudinal shaft tilt, + forward"),
    input("phi_s", 4, "rad", 0.0, -1.5, 1.5, "Lateral shaft tilt, + toward starboard"),
    input("airspeed", 5, "m/s", 0.0, 0.0, 150.0, "Flight speed"),
    input("p_hub", 6, "rad/s", 0.0, -5.0, 5.0, "Hub roll rate about +x_H (aft)"),
    input("q_hub", 7, "rad/s", 0.0, -5.0, 5.0, "Hub pitch rate about +y_H (starboard)"),
];

/// What an output is, for the instance to read it off `flexrotor::sim::RotorOutputs`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Output {
    /// Hub force component 0..3 (x aft, y starboard, z up).
    Force(usize),
    /// Hub moment component 0..3.
    Moment(usize),
    /// Thrust coefficient.
    Ct,
    /// Shaft power.
    Power,
    /// Rotor torque.
    Torque,
    /// Inflow state `[lambda0, lambda1c, lambda1s]` component.
    Inflow(usize),
    /// Blade 1 tip flap.
    TipFlap,
    /// Blade 1 tip lag.
    TipLag,
    /// Blade 1 tip elastic twist.
    TipTwist,
    /// Blade 1 azimuth.
    Azimuth,
}

/// The outputs: name, unit, what, description; value references from [`vr::FIRST_OUTPUT`].
pub const OUTPUTS: [(&str, Option<&str>, Output, &str); 16] = [
    ("hub.Fx", Some("N"), Output::Force(0), "Hub force along x_H (aft), fixed hub frame"),
    ("hub.Fy", Some("N"), Output::Force(1), "Hub force along y_H (starboard)"),
    ("hub.Fz", Some("N"), Output::Force(2), "Hub force along z_H (up, thrust)"),
    ("hub.Mx", Some("N.m"), Output::Moment(0), "Hub moment about x_H (roll)"),
    ("hub.My", Some("N.m"), Output::Moment(1), "Hub moment about y_H (pitch)"),
    ("hub.Mz", Some("N.m"), Output::Moment(2), "Hub moment about z_H (the shaft)"),
    ("CT", None, Output::Ct, "Thrust coefficient Fz / (rho pi R^2 (Omega R)^2)"),
    ("power", Some("W"), Output::Power, "Shaft power"),
    ("torque", Some("N.m"), Output::Torque, "Shaft torque driving the rotor (-Mz)"),
    ("inflow.lambda0", None, Output::Inflow(0), "Mean induced inflow ratio"),
    ("inflow.lambda1c", None, Output::Inflow(1), "Induced inflow cos psi harmonic"),
    ("inflow.lambda1s", None, Output::Inflow(2), "Induced inflow sin psi harmonic"),
    ("blade1.tip_flap", Some("m"), Output::TipFlap, "Blade 1 tip flap deflection w, + up"),
    ("blade1.tip_lag", Some("m"), Output::TipLag, "Blade 1 tip lag deflection v, + lead"),
    ("blade1.tip_twist", Some("rad"), Output::TipTwist, "Blade 1 tip elastic twist, + nose up"),
    ("azimuth", Some("rad"), Output::Azimuth, "Blade 1 azimuth in [0, 2 pi), 0 aft"),
];

/// The trim results (calculated parameters; zero in `march` mode): name and description.
pub const TRIM_RESULTS: [(&str, &str); 6] = [
    ("trim.theta0", "Trimmed collective pitch at 0.75 R"),
    ("trim.theta1c", "Trimmed lateral cyclic"),
    ("trim.theta1s", "Trimmed longitudinal cyclic"),
    ("trim.theta_tail", "Trimmed tail rotor collective"),
    ("trim.alpha_s", "Trimmed longitudinal shaft tilt, + forward"),
    ("trim.phi_s", "Trimmed lateral shaft tilt"),
];

/// Entries of the Floquet table the FMU exposes: the eigenvalue count of a [`MAX_BLADES`]-bladed
/// rotor at [`MAX_MODES`] modes with the three Pitt-Peters states (two states per blade mode
/// and blade, one entry per real eigenvalue or conjugate pair), so that every 4-bladed table
/// fits whole. A rotor with more blades (Co-Simulation only) exposes its first entries.
pub const FLOQUET_ENTRIES: usize = 2 * MAX_MODES * MAX_BLADES + 3;

/// One field of a Floquet table entry (`flexrotor::stability::rotor::EigenvalueEntry`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FloquetField {
    /// Real part of the characteristic exponent (1/s).
    Real,
    /// Imaginary part, fixed frame (1/s).
    Imag,
    /// Damping ratio.
    Damping,
    /// Fixed-frame frequency (Hz).
    Frequency,
    /// The mode's label (a string).
    Label,
}

/// The fields of a Floquet table entry in value-reference order: name suffix, unit, what,
/// description.
pub const FLOQUET_FIELDS: [(&str, Option<&str>, FloquetField, &str); 5] = [
    ("re", Some("1/s"), FloquetField::Real, "Floquet characteristic exponent, real part (negative: stable); 0 in an unused slot"),
    ("im", Some("1/s"), FloquetField::Imag, "Floquet characteristic exponent, fixed-frame imaginary part (>= 0)"),
    ("damping", None, FloquetField::Damping, "Damping ratio -re / |exponent|"),
    ("frequency", Some("Hz"), FloquetField::Frequency, "Fixed-frame frequency im / (2 pi)"),
    ("mode", None, FloquetField::Label, "Mode label, e.g. `regressive lag 1`; empty in an unused slot"),
];

/// The Floquet table's variable names, `floquet[k].<field>` for k = 1..=[`FLOQUET_ENTRIES`],
/// in value-reference order (made once: the table's names are `&'static str`).
static FLOQUET_NAMES: std::sync::LazyLock<Vec<String>> = std::sync::LazyLock::new(|| {
    (1..=FLOQUET_ENTRIES).flat_map(|k| FLOQUET_FIELDS.iter().map(move |(field, ..)| format!("floquet[{k}].{field}"))).collect()
});

/// Which entry (0-based) and field a Floquet value reference is, if it is one.
pub fn floquet_slot(vr: u32) -> Option<(usize, FloquetField)> {
    let i = vr.checked_sub(vr::FIRST_FLOQUET)? as usize;
    (i < FLOQUET_ENTRIES * FLOQUET_FIELDS.len()).then(|| (i / FLOQUET_FIELDS.len(), FLOQUET_FIELDS[i % FLOQUET_FIELDS.len()].2))
}

/// The Floquet table's variables (calculated parameters; in `march` mode every slot unused).
fn floquet_variables() -> impl Iterator<Item = Variable> {
    FLOQUET_NAMES.iter().zip(FLOQUET_FIELDS.iter().cycle()).zip(vr::FIRST_FLOQUET..).map(|((name, &(_, unit, what, description)), vr)| Variable {
        name,
        vr,
        causality: Causality::CalculatedParameter,
        variability: Variability::Fixed,
        kind: match what {
            FloquetField::Label => Kind::String { start: None },
            _ => Kind::Real { unit, start: None, min: None, max: None },
        },
        description,
    })
}

/// Every variable but the Model Exchange states, in value-reference order.
pub fn common() -> Vec<Variable> {
    let outputs = OUTPUTS.iter().zip(vr::FIRST_OUTPUT..).map(|(&(name, unit, _, description), vr)| Variable {
        name,
        vr,
        causality: Causality::Output,
        variability: Variability::Continuous,
        kind: Kind::Real { unit, start: None, min: None, max: None },
        description,
    });
    let trim = TRIM_RESULTS.iter().zip(vr::FIRST_TRIM..).map(|(&(name, description), vr)| Variable {
        name,
        vr,
        causality: Causality::CalculatedParameter,
        variability: Variability::Fixed,
        kind: Kind::Real { unit: Some("rad"), start: None, min: None, max: None },
        description,
    });
    PARAMETERS.iter().copied().chain(INPUTS).chain(outputs).chain(trim).chain(floquet_variables()).collect()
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
        match slot - per_blade * MAX_BLADES {
            0 => ("state.lambda0".into(), None, "Mean induced inflow ratio".into()),
            1 => ("state.lambda1s".into(), None, "Induced inflow sin psi harmonic".into()),
            2 => ("state.lambda1c".into(), None, "Induced inflow cos psi harmonic".into()),
            _ => ("state.azimuth".into(), Some("rad"), "Blade 1 azimuth, not wrapped".into()),
        }
    }
}

/// Unit of the time derivative of a state of unit `unit` (`None`: no unit).
pub fn derivative_unit(unit: Option<&str>) -> Option<&'static str> {
    unit.map(|_| "rad/s")
}
