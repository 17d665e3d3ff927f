//! The units of the variable table as FMI unit definitions: SI base-unit exponents and the
//! display units people read (degrees for angles, rpm for the rotor speed).

/// One unit: its name and the exponents of kg, m, s and rad (FMI `BaseUnit`; A, K, mol, cd
/// are zero for every unit here), with display units `(name, factor)` where
/// `display = factor * value`.
#[derive(Clone, Copy, Debug)]
pub struct Unit {
    /// The name the variable table uses.
    pub name: &'static str,
    /// The physical quantity (FMI `quantity`; the FMI 3 type definition's name).
    pub quantity: &'static str,
    /// Exponents `[kg, m, s, rad]`.
    pub base: [i32; 4],
    /// Display units and their factors.
    pub display: &'static [(&'static str, f64)],
}

const DEG_PER_RAD: f64 = 180.0 / std::f64::consts::PI;
const RPM_PER_RAD_S: f64 = 30.0 / std::f64::consts::PI;

/// Every unit the variable table uses.
pub const UNITS: [Unit; 14] = [
    Unit { name: "rad", quantity: "Angle", base: [0, 0, 0, 1], display: &[("deg", DEG_PER_RAD)] },
    Unit { name: "rad/s", quantity: "AngularVelocity", base: [0, 0, -1, 1], display: &[("deg/s", DEG_PER_RAD), ("rpm", RPM_PER_RAD_S)] },
    Unit { name: "m", quantity: "Length", base: [0, 1, 0, 0], display: &[] },
    Unit { name: "m/s", quantity: "Velocity", base: [0, 1, -1, 0], display: &[] },
    Unit { name: "m/s2", quantity: "Acceleration", base: [0, 1, -2, 0], display: &[] },
    Unit { name: "rad/s2", quantity: "AngularAcceleration", base: [0, 0, -2, 1], display: &[("deg/s2", DEG_PER_RAD)] },
    Unit { name: "s", quantity: "Time", base: [0, 0, 1, 0], display: &[] },
    Unit { name: "kg/m3", quantity: "Density", base: [1, -3, 0, 0], display: &[] },
    Unit { name: "kg.m2", quantity: "MomentOfInertia", base: [1, 2, 0, 0], display: &[] },
    Unit { name: "N", quantity: "Force", base: [1, 1, -2, 0], display: &[] },
    Unit { name: "N.m", quantity: "Torque", base: [1, 2, -2, 0], display: &[] },
    Unit { name: "W", quantity: "Power", base: [1, 2, -3, 0], display: &[] },
    Unit { name: "1/s", quantity: "Rate", base: [0, 0, -1, 0], display: &[] },
    Unit { name: "Hz", quantity: "Frequency", base: [0, 0, -1, 0], display: &[] },
];

/// The unit named `name`, if the table defines it.
pub fn unit(name: &str) -> Option<&'static Unit> {
    UNITS.iter().find(|u| u.name == name)
}

/// The display unit a variable of `unit` shows by default (degrees for angles).
pub fn default_display(unit: &str) -> Option<&'static str> {
    match unit {
        "rad" => Some("deg"),
        _ => None,
    }
}

/// The XML attributes of a unit's base-unit exponents, zero exponents left out.
pub fn base_unit_attributes(unit: &Unit) -> String {
    ["kg", "m", "s", "rad"].iter().zip(unit.base).filter(|(_, e)| *e != 0).map(|(name, e)| format!(" {name}=\"{e}\"")).collect()
}
