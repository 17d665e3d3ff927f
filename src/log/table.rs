//! The one table of flexrotor's output channels: each quantity's name, unit, sign, frame,
//! description and how it is computed, and which outputs carry it. The FMU's inputs, outputs
//! and trim results, the MCAP log's schemas and fields, and the `flexrotor trim --json` keys
//! are all read off it, and so are the columns of a design-space sweep (`crate::sweep`), so a
//! quantity has one name, one unit and one sign everywhere. [`FLOQUET_FIELDS`] is the same for
//! the fields of a Floquet table entry (the FMU's `floquet[k].<field>`, the sweep's
//! `<mode>.<field>`).
//!
//! A channel's `name` is its FMU variable name and its `flexrotor trim --json` key (a dotted
//! path such as `hub.Fx`, `inflow.lambda1s` or `blade1.tip_lag`); in the log it sits on the
//! topic of its [`Group`], as the name itself (`/rotor` `inflow.lambda1s`) or, on `/hub_loads`,
//! `/inputs` and `/blades`, as its last part under the group (`/hub_loads` `Fx`, `/blades`
//! `blade[k-1].tip_lag` for blade k). Frames and signs: docs/conventions.md.

use std::f64::consts::TAU;

use crate::rotor::blade::TipDeflections;
use crate::rotor::hub::HubLoads;
use crate::sim::{RotorInputs, RotorOutputs};
use crate::stability::rotor::EigenvalueEntry;
use crate::trim::coupled::{TrimProblem, TrimSolution};
use crate::trim::vehicle::TrimControls;

/// Where a channel sits in the outputs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Group {
    /// A marching model input: FMU input `<name>`, log `/inputs` `<name>`.
    Input,
    /// A hub load: FMU `hub.<x>`, log `/hub_loads` `<x>`, trim JSON `hub.<x>` (a history
    /// over one revolution).
    Hub,
    /// Rotor performance and azimuth: FMU `<name>`, log `/rotor` `<name>`.
    Rotor,
    /// An inflow state: FMU `inflow.<x>`, log `/rotor` `inflow.<x>`.
    Inflow,
    /// One blade's response: FMU and trim JSON `blade1.<x>` (blade 1, the trim's reference
    /// blade), log `/blades` `blade[k-1].<x>` for every blade k.
    Blade,
    /// A trim result: FMU `trim.<x>` (a calculated parameter), trim JSON and sweep column
    /// `trim.<x>`.
    Trim,
    /// A hub load in the flight model's body axes about its centre of gravity: FMU
    /// `body.<x>` ([`crate::rotor::mount::BodyMount`], the FMU's mounting parameters).
    Body,
}

impl Group {
    /// The prefix of every name in the group (`hub.`, `inflow.`, ...; empty for inputs and
    /// rotor performance).
    pub fn prefix(self) -> &'static str {
        match self {
            Group::Input | Group::Rotor => "",
            Group::Hub => "hub.",
            Group::Inflow => "inflow.",
            Group::Blade => "blade1.",
            Group::Trim => "trim.",
            Group::Body => "body.",
        }
    }

    /// The log topic of the group's channels, if the log carries the group.
    pub fn topic(self) -> Option<&'static str> {
        match self {
            Group::Input => Some(super::TOPIC_INPUTS),
            Group::Hub => Some(super::TOPIC_HUB_LOADS),
            Group::Rotor | Group::Inflow => Some(super::TOPIC_ROTOR),
            Group::Blade => Some(super::TOPIC_BLADES),
            Group::Trim | Group::Body => None,
        }
    }
}

/// A Cartesian axis of the hub frame H (or, for a body load, of the body axes).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Axis {
    /// x_H, aft.
    X,
    /// y_H, starboard.
    Y,
    /// z_H, up along the shaft.
    Z,
}

impl Axis {
    /// The component of `v` along the axis.
    fn of(self, v: &nalgebra::Vector3<f64>) -> f64 {
        match self {
            Axis::X => v.x,
            Axis::Y => v.y,
            Axis::Z => v.z,
        }
    }
}

/// How a channel's value is computed from the model's results.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    /// Input `RotorInputs::FIELDS[k]`.
    Input(usize),
    /// An input of the rotor speed ([`SPEED_INPUTS`]`[k]`, [`crate::sim::RotorSpeed`]).
    SpeedInput(usize),
    /// The rotor speed in force ([`RotorOutputs::omega`]).
    RotorSpeed,
    /// The rotor's polar moment of inertia ([`RotorOutputs::polar_inertia`]).
    PolarInertia,
    /// Hub force component ([`HubLoads::force`]).
    HubForce(Axis),
    /// Hub moment component ([`HubLoads::moment`]).
    HubMoment(Axis),
    /// Force component in body axes at the centre of gravity
    /// ([`crate::rotor::mount::BodyMount::loads_at_cg`]).
    BodyForce(Axis),
    /// Moment component in body axes about the centre of gravity.
    BodyMoment(Axis),
    /// Thrust coefficient ([`RotorOutputs::ct`]).
    Ct,
    /// Shaft power ([`RotorOutputs::power`]).
    Power,
    /// Shaft torque ([`RotorOutputs::torque`]).
    Torque,
    /// Inflow state `k` in the state's order `[lambda0, lambda1s, lambda1c]`
    /// ([`RotorOutputs::inflow`], [`crate::sim::INFLOW_STATES`]).
    Inflow(usize),
    /// Tip flap `w` ([`TipDeflections::flap`]).
    TipFlap,
    /// Tip lag, `-v` ([`TipDeflections::lag`] is `v`, + lead).
    TipLag,
    /// Tip elastic twist ([`TipDeflections::twist`]).
    TipTwist,
    /// A blade's azimuth in `[0, 2 pi)`: blade `k` (from 0) of `N` at `psi + 2 pi k / N`.
    Azimuth,
    /// Trimmed collective at 0.75 R ([`TrimControls::theta_75`]).
    TrimCollective,
    /// Trimmed lateral cyclic ([`TrimControls::theta_1c`]).
    TrimLateralCyclic,
    /// Trimmed longitudinal cyclic ([`TrimControls::theta_1s`]).
    TrimLongitudinalCyclic,
    /// Trimmed tail rotor collective ([`TrimControls::theta_tail`]).
    TrimTailCollective,
    /// Trimmed longitudinal shaft tilt ([`TrimControls::alpha_s`]).
    TrimShaftTilt,
    /// Trimmed lateral shaft tilt ([`TrimControls::phi_s`]).
    TrimLateralTilt,
    /// Newton iterations of the trim, a count (the length of [`TrimSolution::history`]).
    TrimIterations,
    /// Trimmed mean induced inflow ratio ([`TrimSolution::induced_inflow`]).
    TrimInflow,
    /// Blade loading C_T/sigma of the trimmed mean hub `Fz`, with the case's solidity
    /// ([`crate::rotor::RotorModel::loading`]).
    TrimLoading,
    /// Main rotor shaft power of the trim, `-Mz Omega` of the mean hub moment.
    TrimPower,
    /// Tail rotor power of the free-flight trim (`Equilibrium::tail_rotor`).
    TrimTailPower,
}

impl Quantity {
    /// The value among the inputs, if an input.
    pub fn of_inputs(self, i: &RotorInputs) -> Option<f64> {
        match self {
            Quantity::Input(k) => i.to_array().get(k).copied(),
            _ => None,
        }
    }

    /// The value among the hub loads, if a hub load.
    pub fn of_hub(self, h: &HubLoads) -> Option<f64> {
        match self {
            Quantity::HubForce(axis) => Some(axis.of(&h.force)),
            Quantity::HubMoment(axis) => Some(axis.of(&h.moment)),
            _ => None,
        }
    }

    /// The value among the loads in body axes at the centre of gravity `b`, if a body load.
    pub fn of_body(self, b: &HubLoads) -> Option<f64> {
        match self {
            Quantity::BodyForce(axis) => Some(axis.of(&b.force)),
            Quantity::BodyMoment(axis) => Some(axis.of(&b.moment)),
            _ => None,
        }
    }

    /// The value among a blade's tip deflections, if a tip deflection.
    pub fn of_tip(self, t: &TipDeflections) -> Option<f64> {
        match self {
            Quantity::TipFlap => Some(t.flap),
            Quantity::TipLag => Some(tip_lag(t)),
            Quantity::TipTwist => Some(t.twist),
            _ => None,
        }
    }

    /// The value among the trimmed controls, if a trim result.
    pub fn of_controls(self, c: &TrimControls) -> Option<f64> {
        match self {
            Quantity::TrimCollective => Some(c.theta_75),
            Quantity::TrimLateralCyclic => Some(c.theta_1c),
            Quantity::TrimLongitudinalCyclic => Some(c.theta_1s),
            Quantity::TrimTailCollective => Some(c.theta_tail),
            Quantity::TrimShaftTilt => Some(c.alpha_s),
            Quantity::TrimLateralTilt => Some(c.phi_s),
            _ => None,
        }
    }

    /// The value of a trim result (a trim channel) of `problem` solved as `s`; `None` for the
    /// tail rotor's power of a trim without a vehicle (the wind tunnel).
    pub fn of_trim(self, problem: &TrimProblem, s: &TrimSolution) -> Option<f64> {
        match self {
            Quantity::TrimIterations => Some(s.history.len() as f64),
            Quantity::TrimInflow => Some(s.induced_inflow),
            Quantity::TrimLoading => Some(problem.rotor().loading(s.mean_hub_loads.force.z)),
            Quantity::TrimPower => Some(-s.mean_hub_loads.moment.z * problem.rotor().omega()),
            Quantity::TrimTailPower => s.equilibrium.as_ref().map(|e| e.tail_rotor.power),
            _ => self.of_controls(&s.controls),
        }
    }

    /// Whether the value is a count (an integer).
    pub fn is_count(self) -> bool {
        self == Quantity::TrimIterations
    }

    /// The value among the marching model's outputs for blade `blade` (from 0), if an output
    /// (and the blade exists).
    pub fn of_outputs(self, o: &RotorOutputs, blade: usize) -> Option<f64> {
        match self {
            Quantity::Ct => Some(o.ct),
            Quantity::Power => Some(o.power),
            Quantity::Torque => Some(o.torque),
            Quantity::RotorSpeed => Some(o.omega),
            Quantity::PolarInertia => Some(o.polar_inertia),
            Quantity::Inflow(k) => o.inflow.get(k).copied(),
            Quantity::Azimuth if blade == 0 => Some(o.azimuth),
            Quantity::Azimuth => (blade < o.tip.len()).then(|| (o.azimuth + TAU * blade as f64 / o.tip.len() as f64).rem_euclid(TAU)),
            Quantity::TipFlap | Quantity::TipLag | Quantity::TipTwist => self.of_tip(o.tip.get(blade)?),
            _ => self.of_hub(&o.hub),
        }
    }
}

/// The tip lag of every output, `-v` (+ lagging back; [`TipDeflections::lag`] is `v`, + lead).
pub fn tip_lag(t: &TipDeflections) -> f64 {
    -t.lag
}

/// Which outputs carry a channel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Outputs {
    /// The FMU (an input, output or calculated parameter).
    pub fmu: bool,
    /// The MCAP log.
    pub log: bool,
    /// `flexrotor trim --json` (hub loads and blade 1 as histories over one revolution).
    pub trim_json: bool,
    /// The columns of a design-space sweep (`crate::sweep::outputs`): a trim result as
    /// itself, a hub load as its N/rev amplitude.
    pub sweep: bool,
}

const FMU_LOG: Outputs = Outputs { fmu: true, log: true, trim_json: false, sweep: false };
const EVERY: Outputs = Outputs { fmu: true, log: true, trim_json: true, sweep: true };
const FMU_LOG_JSON: Outputs = Outputs { fmu: true, log: true, trim_json: true, sweep: false };
const FMU_JSON_SWEEP: Outputs = Outputs { fmu: true, log: false, trim_json: true, sweep: true };
const JSON_SWEEP: Outputs = Outputs { fmu: false, log: false, trim_json: true, sweep: true };
const LOG: Outputs = Outputs { fmu: false, log: true, trim_json: false, sweep: false };
const FMU_JSON: Outputs = Outputs { fmu: true, log: false, trim_json: true, sweep: false };
const FMU: Outputs = Outputs { fmu: true, log: false, trim_json: false, sweep: false };

/// The names of the rotor speed's inputs, in [`Quantity::SpeedInput`] order: the prescribed
/// speed `omega` and its rate `omega_dot`, and the drivetrain's `engine_torque`
/// ([`crate::sim::RotorSpeed`]). The log carries the speed in force as `/inputs` `omega`.
pub const SPEED_INPUTS: [&str; 3] = ["omega", "omega_dot", "engine_torque"];

/// One output channel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Channel {
    /// The name in every output: the FMU variable, the trim JSON key, and the log field
    /// under the group's topic (module documentation).
    pub name: &'static str,
    /// Where it sits.
    pub group: Group,
    /// Unit (the FMU's unit names: `N`, `N.m`, `W`, `m`, `m/s`, `rad`, `rad/s`); `None`:
    /// dimensionless.
    pub unit: Option<&'static str>,
    /// Its sign convention.
    pub sign: &'static str,
    /// The frame it is measured in (`hub frame H`, `blade frame`; empty if none).
    pub frame: &'static str,
    /// What it is, in one line.
    pub description: &'static str,
    /// How it is computed.
    pub quantity: Quantity,
    /// Which outputs carry it.
    pub outputs: Outputs,
}

impl Channel {
    /// The log field of blade `k` (from 0), or of the channel if not a blade's: the name
    /// under the group's topic (module documentation).
    pub fn log_field(&self, blade: usize) -> String {
        match self.group {
            Group::Blade => format!("blade[{blade}].{}", self.leaf()),
            Group::Hub | Group::Input => self.leaf().to_string(),
            Group::Rotor | Group::Inflow | Group::Trim | Group::Body => self.name.to_string(),
        }
    }

    /// The last part of the name (`Fx` of `hub.Fx`, `tip_lag` of `blade1.tip_lag`).
    pub fn leaf(&self) -> &'static str {
        self.name.strip_prefix(self.group.prefix()).unwrap_or(self.name)
    }

    /// The description with sign, frame and unit, as the log's schemas and the FMU's model
    /// description give it: `tip in-plane deflection, + lagging back (-v), blade frame, m`.
    pub fn documentation(&self) -> String {
        format!("{}, {}", self.meaning(), self.unit.unwrap_or("dimensionless"))
    }

    /// The description with sign and frame: `tip in-plane deflection, + lagging back (-v),
    /// blade frame`.
    pub fn meaning(&self) -> String {
        [self.description, self.sign, self.frame].iter().filter(|s| !s.is_empty()).copied().collect::<Vec<_>>().join(", ")
    }
}

/// A row: name, group, unit, `(description, sign, frame)`, quantity and outputs.
const fn channel(name: &'static str, group: Group, unit: Option<&'static str>, text: (&'static str, &'static str, &'static str), quantity: Quantity, outputs: Outputs) -> Channel {
    let (description, sign, frame) = text;
    Channel { name, group, unit, sign, frame, description, quantity, outputs }
}

const H: &str = "hub frame H";
const BLADE: &str = "blade frame";
const BODY: &str = "body axes (x forward, y starboard, z down), about the centre of gravity";
const AZIMUTH_SIGN: &str = "0 aft, + counter-clockwise seen from above";

/// Every channel: the marching model's inputs (in `RotorInputs::FIELDS` order), hub loads,
/// rotor performance, inflow states (in the state's order), blade response, the rotor azimuth
/// and the trim results.
pub static CHANNELS: [Channel; 57] = [
    channel(RotorInputs::FIELDS[0], Group::Input, Some("rad"), ("collective pitch at 0.75 R", "+ nose up", BLADE), Quantity::Input(0), FMU_LOG),
    channel(RotorInputs::FIELDS[1], Group::Input, Some("rad"), ("lateral cyclic pitch, the cos psi coefficient", "", ""), Quantity::Input(1), FMU_LOG),
    channel(RotorInputs::FIELDS[2], Group::Input, Some("rad"), ("longitudinal cyclic pitch, the sin psi coefficient", "", ""), Quantity::Input(2), FMU_LOG),
    channel(RotorInputs::FIELDS[3], Group::Input, Some("rad"), ("longitudinal shaft tilt", "+ forward", ""), Quantity::Input(3), FMU_LOG),
    channel(RotorInputs::FIELDS[4], Group::Input, Some("rad"), ("lateral shaft tilt", "+ toward starboard", ""), Quantity::Input(4), FMU_LOG),
    channel(RotorInputs::FIELDS[5], Group::Input, Some("m/s"), ("flight speed", "", ""), Quantity::Input(5), FMU_LOG),
    channel(RotorInputs::FIELDS[6], Group::Input, Some("rad/s"), ("hub roll rate", "+ right-handed about +x_H (aft): rolls the starboard side up", H), Quantity::Input(6), FMU_LOG),
    channel(RotorInputs::FIELDS[7], Group::Input, Some("rad/s"), ("hub pitch rate", "+ right-handed about +y_H (starboard): pitches the nose up", H), Quantity::Input(7), FMU_LOG),
    channel(RotorInputs::FIELDS[8], Group::Input, Some("m/s"), ("hub velocity, added to the airspeed's", "+ along +x_H (aft)", H), Quantity::Input(8), FMU_LOG),
    channel(RotorInputs::FIELDS[9], Group::Input, Some("m/s"), ("hub velocity", "+ along +y_H (starboard)", H), Quantity::Input(9), FMU_LOG),
    channel(RotorInputs::FIELDS[10], Group::Input, Some("m/s"), ("hub velocity", "+ along +z_H (up the shaft)", H), Quantity::Input(10), FMU_LOG),
    channel(
        RotorInputs::FIELDS[11],
        Group::Input,
        Some("rad/s"),
        ("hub yaw rate; the blades turn at Omega + r_hub in space", "+ right-handed about +z_H (up the shaft), the rotor's sense", H),
        Quantity::Input(11),
        FMU_LOG,
    ),
    channel(
        RotorInputs::FIELDS[12],
        Group::Input,
        Some("m/s2"),
        ("hub centre's acceleration in space (zero unless connected)", "+ along +x_H (aft)", H),
        Quantity::Input(12),
        FMU_LOG,
    ),
    channel(RotorInputs::FIELDS[13], Group::Input, Some("m/s2"), ("hub centre's acceleration in space", "+ along +y_H (starboard)", H), Quantity::Input(13), FMU_LOG),
    channel(RotorInputs::FIELDS[14], Group::Input, Some("m/s2"), ("hub centre's acceleration in space", "+ along +z_H (up the shaft)", H), Quantity::Input(14), FMU_LOG),
    channel(RotorInputs::FIELDS[15], Group::Input, Some("rad/s2"), ("hub roll acceleration", "+ right-handed about +x_H", H), Quantity::Input(15), FMU_LOG),
    channel(RotorInputs::FIELDS[16], Group::Input, Some("rad/s2"), ("hub pitch acceleration", "+ right-handed about +y_H", H), Quantity::Input(16), FMU_LOG),
    channel(RotorInputs::FIELDS[17], Group::Input, Some("rad/s2"), ("hub yaw acceleration", "+ right-handed about +z_H", H), Quantity::Input(17), FMU_LOG),
    channel(
        SPEED_INPUTS[0],
        Group::Input,
        Some("rad/s"),
        ("prescribed rotor speed relative to the hub (0: the reference speed), changing at omega_dot from when it is set", "", ""),
        Quantity::SpeedInput(0),
        FMU,
    ),
    channel(SPEED_INPUTS[1], Group::Input, Some("rad/s2"), ("rate of the prescribed rotor speed", "", ""), Quantity::SpeedInput(1), FMU),
    channel(SPEED_INPUTS[2], Group::Input, Some("N.m"), ("engine torque on the shaft, with a drivetrain", "+ driving the rotor", ""), Quantity::SpeedInput(2), FMU),
    channel("hub.Fx", Group::Hub, Some("N"), ("hub force along x_H", "+ aft", H), Quantity::HubForce(Axis::X), EVERY),
    channel("hub.Fy", Group::Hub, Some("N"), ("hub force along y_H", "+ starboard", H), Quantity::HubForce(Axis::Y), EVERY),
    channel("hub.Fz", Group::Hub, Some("N"), ("hub force along z_H", "+ up (thrust)", H), Quantity::HubForce(Axis::Z), EVERY),
    channel("hub.Mx", Group::Hub, Some("N.m"), ("hub rolling moment", "+ right-handed about +x_H: rolls the starboard side up", H), Quantity::HubMoment(Axis::X), EVERY),
    channel("hub.My", Group::Hub, Some("N.m"), ("hub pitching moment", "+ right-handed about +y_H: pitches the nose up", H), Quantity::HubMoment(Axis::Y), EVERY),
    channel(
        "hub.Mz",
        Group::Hub,
        Some("N.m"),
        ("hub moment about the shaft", "+ right-handed about +z_H: counter-clockwise seen from above", H),
        Quantity::HubMoment(Axis::Z),
        EVERY,
    ),
    channel("body.X", Group::Body, Some("N"), ("rotor force along the body's x at the c.g.", "+ forward", BODY), Quantity::BodyForce(Axis::X), FMU),
    channel("body.Y", Group::Body, Some("N"), ("rotor force along the body's y at the c.g.", "+ starboard", BODY), Quantity::BodyForce(Axis::Y), FMU),
    channel("body.Z", Group::Body, Some("N"), ("rotor force along the body's z at the c.g.", "+ down", BODY), Quantity::BodyForce(Axis::Z), FMU),
    channel(
        "body.L",
        Group::Body,
        Some("N.m"),
        ("rotor rolling moment about the c.g.", "+ right-handed about the body's x: rolls the starboard side down", BODY),
        Quantity::BodyMoment(Axis::X),
        FMU,
    ),
    channel(
        "body.M",
        Group::Body,
        Some("N.m"),
        ("rotor pitching moment about the c.g.", "+ right-handed about the body's y: pitches the nose up", BODY),
        Quantity::BodyMoment(Axis::Y),
        FMU,
    ),
    channel(
        "body.N",
        Group::Body,
        Some("N.m"),
        ("rotor yawing moment about the c.g.", "+ right-handed about the body's z: yaws the nose to starboard", BODY),
        Quantity::BodyMoment(Axis::Z),
        FMU,
    ),
    channel("CT", Group::Rotor, None, ("thrust coefficient Fz / (rho pi R^2 (Omega R)^2)", "+ up", H), Quantity::Ct, FMU_LOG),
    channel("power", Group::Rotor, Some("W"), ("shaft power, torque Omega", "+ when the rotor absorbs power", ""), Quantity::Power, FMU_LOG),
    channel("torque", Group::Rotor, Some("N.m"), ("shaft torque driving the rotor, -Mz", "+ when the rotor absorbs power", ""), Quantity::Torque, FMU_LOG),
    channel(
        "rotor_speed",
        Group::Rotor,
        Some("rad/s"),
        ("rotor speed relative to the hub in force: the prescribed omega or the drivetrain's state", "", ""),
        Quantity::RotorSpeed,
        FMU,
    ),
    channel("polar_inertia", Group::Rotor, Some("kg.m2"), ("the blades' polar moment of inertia about the shaft, int m r^2 dx", "", ""), Quantity::PolarInertia, FMU),
    channel("inflow.lambda0", Group::Inflow, None, ("mean induced inflow ratio, by Omega R", "+ down through the disk", ""), Quantity::Inflow(0), FMU_LOG),
    channel("inflow.lambda1s", Group::Inflow, None, ("induced inflow ratio, r sin psi harmonic (lateral)", "+ more inflow at psi = 90 deg", ""), Quantity::Inflow(1), FMU_LOG),
    channel(
        "inflow.lambda1c",
        Group::Inflow,
        None,
        ("induced inflow ratio, r cos psi harmonic (longitudinal)", "+ more inflow at psi = 0 (aft)", ""),
        Quantity::Inflow(2),
        FMU_LOG,
    ),
    channel("blade1.tip_flap", Group::Blade, Some("m"), ("tip out-of-plane deflection", "+ up (w)", BLADE), Quantity::TipFlap, FMU_LOG_JSON),
    channel("blade1.tip_lag", Group::Blade, Some("m"), ("tip in-plane deflection", "+ lagging back (-v)", BLADE), Quantity::TipLag, FMU_LOG_JSON),
    channel("blade1.tip_twist", Group::Blade, Some("rad"), ("tip elastic twist", "+ nose up (phi)", BLADE), Quantity::TipTwist, FMU_LOG_JSON),
    channel("blade1.azimuth", Group::Blade, Some("rad"), ("the blade's azimuth psi in [0, 2 pi)", AZIMUTH_SIGN, H), Quantity::Azimuth, LOG),
    channel("azimuth", Group::Rotor, Some("rad"), ("blade 1 azimuth psi in [0, 2 pi)", AZIMUTH_SIGN, H), Quantity::Azimuth, FMU_JSON),
    channel("trim.theta0", Group::Trim, Some("rad"), ("trimmed collective pitch at 0.75 R", "+ nose up", BLADE), Quantity::TrimCollective, FMU_JSON_SWEEP),
    channel("trim.theta1c", Group::Trim, Some("rad"), ("trimmed lateral cyclic pitch, the cos psi coefficient", "", ""), Quantity::TrimLateralCyclic, FMU_JSON_SWEEP),
    channel("trim.theta1s", Group::Trim, Some("rad"), ("trimmed longitudinal cyclic pitch, the sin psi coefficient", "", ""), Quantity::TrimLongitudinalCyclic, FMU_JSON_SWEEP),
    channel("trim.theta_tail", Group::Trim, Some("rad"), ("trimmed tail rotor collective", "", ""), Quantity::TrimTailCollective, FMU_JSON_SWEEP),
    channel("trim.alpha_s", Group::Trim, Some("rad"), ("trimmed longitudinal shaft tilt", "+ forward", ""), Quantity::TrimShaftTilt, FMU_JSON_SWEEP),
    channel("trim.phi_s", Group::Trim, Some("rad"), ("trimmed lateral shaft tilt", "+ toward starboard", ""), Quantity::TrimLateralTilt, FMU_JSON_SWEEP),
    channel("trim.iterations", Group::Trim, None, ("Newton iterations of the trim", "", ""), Quantity::TrimIterations, JSON_SWEEP),
    channel("trim.lambda0", Group::Trim, None, ("trimmed mean induced inflow ratio, by Omega R", "+ down through the disk", ""), Quantity::TrimInflow, JSON_SWEEP),
    channel("trim.ct_sigma", Group::Trim, None, ("blade loading C_T/sigma of the trimmed mean Fz (the case's solidity)", "+ up", H), Quantity::TrimLoading, JSON_SWEEP),
    channel(
        "trim.power",
        Group::Trim,
        Some("W"),
        ("main rotor shaft power, -Mz Omega of the trimmed mean hub moment", "+ when the rotor absorbs power", ""),
        Quantity::TrimPower,
        JSON_SWEEP,
    ),
    channel("trim.power_tail", Group::Trim, Some("W"), ("tail rotor power of the free-flight trim", "+ when the rotor absorbs power", ""), Quantity::TrimTailPower, JSON_SWEEP),
];

/// The channels of `group` that `outputs` selects (`|o| o.fmu`, ...), in table order.
pub fn channels(group: Group, outputs: impl Fn(&Outputs) -> bool) -> impl Iterator<Item = &'static Channel> {
    CHANNELS.iter().filter(move |c| c.group == group && outputs(&c.outputs))
}

/// What a field of a Floquet table entry holds ([`EigenvalueEntry`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FloquetField {
    /// Real part of the characteristic exponent ([`EigenvalueEntry::real`], 1/s).
    Real,
    /// Imaginary part, fixed frame ([`EigenvalueEntry::imag`], 1/s).
    Imag,
    /// Damping ratio ([`EigenvalueEntry::damping_ratio`]).
    Damping,
    /// Fixed-frame frequency ([`EigenvalueEntry::frequency_hz`], Hz).
    Frequency,
    /// The mode's label ([`EigenvalueEntry::label`], text).
    Label,
}

impl FloquetField {
    /// The field's number in `e`; `None` for the label.
    pub fn of(self, e: &EigenvalueEntry) -> Option<f64> {
        match self {
            FloquetField::Real => Some(e.real),
            FloquetField::Imag => Some(e.imag),
            FloquetField::Damping => Some(e.damping_ratio),
            FloquetField::Frequency => Some(e.frequency_hz),
            FloquetField::Label => None,
        }
    }
}

/// A row of the Floquet field table: the field's name, unit, what it holds and its description.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FloquetFieldRow {
    /// The name after the entry's (`re` of `floquet[1].re`, `regressive_lag1.re`).
    pub name: &'static str,
    /// Unit (the FMU's unit names); `None`: dimensionless, or text.
    pub unit: Option<&'static str>,
    /// What it holds.
    pub field: FloquetField,
    /// What it is, with its sign, in one line.
    pub description: &'static str,
}

const fn floquet_field(name: &'static str, unit: Option<&'static str>, field: FloquetField, description: &'static str) -> FloquetFieldRow {
    FloquetFieldRow { name, unit, field, description }
}

/// The fields of a Floquet table entry, in the FMU's value-reference order.
pub static FLOQUET_FIELDS: [FloquetFieldRow; 5] = [
    floquet_field("re", Some("1/s"), FloquetField::Real, "Floquet characteristic exponent, real part (negative: stable)"),
    floquet_field("im", Some("1/s"), FloquetField::Imag, "Floquet characteristic exponent, fixed-frame imaginary part (>= 0)"),
    floquet_field("damping", None, FloquetField::Damping, "Damping ratio -re / |exponent|"),
    floquet_field("frequency", Some("Hz"), FloquetField::Frequency, "Fixed-frame frequency im / (2 pi)"),
    floquet_field("mode", None, FloquetField::Label, "Mode label, e.g. `regressive lag 1`"),
];
