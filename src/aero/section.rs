//! Quasi-steady strip theory: loads per unit span of one blade section from its local velocities.
//!
//! Frame: the rotating blade frame of MODEL.md (x outboard, y in-plane toward the leading edge,
//! z up). Velocities are those of the air relative to the section at the reference (pitch) axis,
//! written as in Johnson, Helicopter Theory (1980), Sec. 5.2: the air moves with `-U_T` along y
//! (`U_T > 0` in normal flow, the blade advancing leading edge first), `-U_P` along z
//! (`U_P > 0` down through the disk, like the inflow ratio lambda) and `+U_R` along x (outboard).
//!
//! Circulatory loads: lift and drag from the airfoil coefficients at the angle of attack of the
//! three-quarter-chord collocation point (the quarter-chord point in reverse flow, the reversed
//! section's three-quarter chord), Prandtl-Glauert on the lift slope, lift acting at the
//! quarter chord. Noncirculatory (apparent mass) loads: Theodorsen's terms (NACA Rep. 496, 1935)
//! with Greenberg's time-varying free stream (NACA TN 1326, 1947), as in Johnson (1980),
//! Sec. 10.5, normal to the chord. Equations and signs: docs/aero.md.

use nalgebra::Vector3;
use std::f64::consts::PI;

use super::airfoil::{Airfoil, wrap_angle};
use super::{AeroError, require_finite, require_positive};

/// Tip-loss model applied to the circulatory lift.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TipLoss {
    /// No tip loss.
    None,
    /// Prandtl's tip-loss factor `F = (2/pi) acos(exp(-f))`, `f = (N_b/2)(1 - r)/(r phi)`, phi the
    /// local inflow angle (Leishman, Principles of Helicopter Aerodynamics, 2nd ed., 2006, Sec. 3.3).
    Prandtl {
        /// Number of blades N_b.
        blades: u32,
    },
    /// Prandtl's tip-loss factor times its root-loss factor `F_root = (2/pi) acos(exp(-f_root))`,
    /// `f_root = (N_b/2)(r - r_root)/(r_root phi)`, the loss at the inner edge of the lifting
    /// span (Moriarty & Hansen, *AeroDyn Theory Manual*, NREL/TP-500-36881, 2005, Sec. 4).
    PrandtlTipAndRoot {
        /// Number of blades N_b.
        blades: u32,
        /// The inner edge of the lifting span `r_root = x_root / R` (the root cutout).
        root: f64,
    },
}

/// The tip-loss model a rotor case names (`[rotor] tip_loss`); [`TipLoss`] with the blade count.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum TipLossModel {
    /// No tip loss.
    #[default]
    None,
    /// Prandtl's tip-loss factor on the circulatory lift.
    Prandtl,
    /// Prandtl's tip-loss and root-loss factors on the circulatory lift.
    PrandtlTipAndRoot,
}

crate::named_option!(TipLossModel, "tip_loss", {
    None => ("none", "no tip loss"),
    Prandtl => ("prandtl", "Prandtl's tip-loss factor on the circulatory lift"),
    PrandtlTipAndRoot => ("prandtl-tip-and-root", "Prandtl's tip-loss and root-loss factors on the circulatory lift, the root at the root cutout"),
});

impl TipLossModel {
    /// The model for a rotor of `blades` blades whose lifting span starts at the root cutout
    /// `root_cutout = x_root / R`.
    pub fn for_rotor(self, blades: usize, root_cutout: f64) -> TipLoss {
        let blades = blades as u32;
        match self {
            Self::None => TipLoss::None,
            Self::Prandtl => TipLoss::Prandtl { blades },
            Self::PrandtlTipAndRoot => TipLoss::PrandtlTipAndRoot { blades, root: root_cutout },
        }
    }
}

/// Options of the strip theory.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StripOptions {
    /// Include the noncirculatory (apparent mass) terms.
    pub noncirculatory: bool,
    /// Yawed flow: drag acts along the full relative velocity including the radial component
    /// `U_R` (independence principle for lift). Off: drag from the in-plane and normal components.
    pub yawed_flow: bool,
    /// Aerodynamic root cutout `x_root / R`: no loads inboard of it.
    pub root_cutout: f64,
    /// Tip-loss model.
    pub tip_loss: TipLoss,
    /// Compressibility: the airfoil is evaluated at the section's Mach number (Prandtl-Glauert
    /// on a polynomial airfoil's lift slope, the Mach column of a table). Off: at Mach 0, the
    /// incompressible airfoil (a sensitivity switch; the reported Mach number is unchanged).
    pub compressibility: bool,
}

impl Default for StripOptions {
    fn default() -> Self {
        Self { noncirculatory: true, yawed_flow: false, root_cutout: 0.0, tip_loss: TipLoss::None, compressibility: true }
    }
}

/// Parameters of a blade section (SI).
#[derive(Clone, Debug, PartialEq)]
pub struct SectionParameters {
    /// Chord c (m).
    pub chord: f64,
    /// Distance of the reference (pitch) axis aft of the quarter chord (m).
    pub axis_aft_of_quarter_chord: f64,
    /// Air density rho (kg/m^3).
    pub air_density: f64,
    /// Speed of sound (m/s).
    pub speed_of_sound: f64,
    /// Largest Mach number used in the Prandtl-Glauert factor.
    pub mach_cap: f64,
    /// Airfoil coefficients.
    pub airfoil: Airfoil,
    /// Strip theory options.
    pub options: StripOptions,
}

impl SectionParameters {
    /// A section with sea-level ISA air (1.225 kg/m^3, 340.29 m/s), reference axis at the
    /// quarter chord, Mach cap 0.95 and the default options; checks the chord.
    pub fn new(chord: f64, airfoil: Airfoil) -> Result<Self, AeroError> {
        let p = Self { chord, axis_aft_of_quarter_chord: 0.0, air_density: 1.225, speed_of_sound: 340.29, mach_cap: 0.95, airfoil, options: StripOptions::default() };
        p.validate()?;
        Ok(p)
    }

    /// Checks every field: positive chord, density and speed of sound, Mach cap in (0, 1),
    /// finite axis offset and root cutout.
    pub fn validate(&self) -> Result<(), AeroError> {
        require_positive("chord", self.chord)?;
        require_positive("air_density", self.air_density)?;
        require_positive("speed_of_sound", self.speed_of_sound)?;
        require_finite("axis_aft_of_quarter_chord", self.axis_aft_of_quarter_chord)?;
        require_finite("root_cutout", self.options.root_cutout)?;
        if !(self.mach_cap > 0.0 && self.mach_cap < 1.0) {
            return Err(AeroError::Parameter { field: "mach_cap", value: self.mach_cap, reason: "must lie in (0, 1)" });
        }
        Ok(())
    }

    /// Theodorsen's `a`: reference axis aft of mid-chord in semichords.
    fn theodorsen_a(&self) -> f64 {
        2.0 * self.axis_aft_of_quarter_chord / self.chord - 0.5
    }
}

/// Kinematic input of a section at one instant (SI, radians).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SectionInput {
    /// Tangential air velocity U_T (m/s), positive when the air meets the leading edge.
    pub ut: f64,
    /// Perpendicular air velocity U_P (m/s), positive down through the disk; it contains the
    /// inflow and the section's own plunge (flap) rate.
    pub up: f64,
    /// Radial air velocity U_R (m/s), positive outboard.
    pub ur: f64,
    /// Pitch angle of the chord to the y axis, theta (rad, nose up +).
    pub theta: f64,
    /// Pitch rate (rad/s).
    pub theta_dot: f64,
    /// Pitch acceleration (rad/s^2).
    pub theta_ddot: f64,
    /// Rate of change of U_T (m/s^2).
    pub ut_dot: f64,
    /// Rate of change of U_P (m/s^2): minus the plunge acceleration relative to the air.
    pub up_dot: f64,
    /// Radial station r = x / R of the section.
    pub r: f64,
}

/// Section loads per unit span (SI), blade frame.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SectionLoads {
    /// Angle of attack at the collocation point (rad, `(-pi, pi]`).
    pub alpha: f64,
    /// Mach number of the in-plane and normal velocity.
    pub mach: f64,
    /// Circulatory lift perpendicular to the flow (N/m), after tip loss.
    pub lift: f64,
    /// Drag along the flow (N/m).
    pub drag: f64,
    /// Noncirculatory force normal to the chord, up positive (N/m).
    pub normal_noncirculatory: f64,
    /// Pitching moment about the reference axis, nose up (+x) positive (N m/m).
    pub moment: f64,
    /// Force per unit span `(F_x, F_y, F_z)` in the blade frame (N/m).
    pub force: Vector3<f64>,
}

/// Quasi-steady loads of a section: circulatory lift, drag and moment from the airfoil data,
/// noncirculatory terms if enabled, reverse flow where `U_T < 0`; zero inboard of the root
/// cutout.
///
/// ```
/// use flexrotor::aero::section::quasi_steady_loads;
/// use flexrotor::aero::{Airfoil, PolynomialAirfoil, SectionInput, SectionParameters};
/// let p = SectionParameters::new(0.395, Airfoil::Polynomial(PolynomialAirfoil::naca0015())).unwrap();
/// // 150 m/s, 10 m/s down through the disk, 8 deg of pitch.
/// let u = SectionInput { ut: 150.0, up: 10.0, theta: 8f64.to_radians(), r: 0.75, ..Default::default() };
/// let loads = quasi_steady_loads(&p, &u);
/// assert!((loads.alpha - (8f64.to_radians() - (10.0f64 / 150.0).atan())).abs() < 1e-12);
/// assert!(loads.force.z > 0.0 && loads.force.y < 0.0); // thrust up, drag and induced drag aft
/// ```
pub fn quasi_steady_loads(p: &SectionParameters, u: &SectionInput) -> SectionLoads {
    if u.r < p.options.root_cutout {
        return SectionLoads::default();
    }
    let b = 0.5 * p.chord;
    let a = p.theodorsen_a();
    let (sin_t, cos_t) = u.theta.sin_cos();
    let mut loads = circulatory(p, u, b, a, (sin_t, cos_t));
    if p.options.noncirculatory {
        let (normal, moment) = noncirculatory(p, u, b, a);
        loads.normal_noncirculatory = normal;
        loads.moment += moment;
        loads.force.y -= normal * sin_t;
        loads.force.z += normal * cos_t;
    }
    loads
}

/// Circulatory lift and drag at the quarter chord and the airfoil moment, carried to the
/// reference axis.
fn circulatory(p: &SectionParameters, u: &SectionInput, b: f64, a: f64, (sin_t, cos_t): (f64, f64)) -> SectionLoads {
    let speed_sq = u.ut * u.ut + u.up * u.up;
    if speed_sq == 0.0 {
        return SectionLoads::default();
    }
    let speed = speed_sq.sqrt();
    // Collocation point aft of the reference axis: 3/4 chord, or 1/4 chord in reverse flow.
    let collocation = if u.ut >= 0.0 { b * (0.5 - a) } else { -b * (0.5 + a) };
    let alpha = wrap_angle(u.theta - (u.up - collocation * u.theta_dot).atan2(u.ut));
    let mach = speed / p.speed_of_sound;
    let coef = p.airfoil.coefficients(alpha, if p.options.compressibility { mach } else { 0.0 }, p.mach_cap);
    let q_chord = 0.5 * p.air_density * speed_sq * p.chord;
    let lift = q_chord * coef.cl * tip_loss_factor(p.options.tip_loss, u);
    let (drag, drag_force) = drag_force(p, u, coef.cd, speed);
    let force = Vector3::new(drag_force.x, -lift * u.up / speed + drag_force.y, lift * u.ut / speed + drag_force.z);
    let normal = force.z * cos_t - force.y * sin_t;
    let moment = q_chord * p.chord * coef.cm + p.axis_aft_of_quarter_chord * normal;
    SectionLoads { alpha, mach, lift, drag, normal_noncirculatory: 0.0, moment, force }
}

/// Drag magnitude and force vector; along the full relative velocity with yawed flow.
fn drag_force(p: &SectionParameters, u: &SectionInput, cd: f64, speed: f64) -> (f64, Vector3<f64>) {
    let half_rho_c_cd = 0.5 * p.air_density * p.chord * cd;
    if p.options.yawed_flow {
        let total = (speed * speed + u.ur * u.ur).sqrt();
        let k = half_rho_c_cd * total;
        (k * total, Vector3::new(k * u.ur, -k * u.ut, -k * u.up))
    } else {
        let k = half_rho_c_cd * speed;
        (k * speed, Vector3::new(0.0, -k * u.ut, -k * u.up))
    }
}

/// Apparent-mass normal force and moment about the reference axis (Theodorsen/Greenberg):
/// `N = pi rho b^2 (U_T' theta + U_T theta' - U_P' - b a theta'')`,
/// `M = pi rho b^2 (b a (U_T' theta - U_P') - |U_T| b theta'/2 + U_T b a theta' - b^2 (1/8 + a^2) theta'')`.
fn noncirculatory(p: &SectionParameters, u: &SectionInput, b: f64, a: f64) -> (f64, f64) {
    let k = PI * p.air_density * b * b;
    let heave = u.ut_dot * u.theta - u.up_dot;
    let normal = k * (heave + u.ut * u.theta_dot - b * a * u.theta_ddot);
    let rate = -0.5 * u.ut.abs() * b * u.theta_dot + u.ut * b * a * u.theta_dot;
    let moment = k * (b * a * heave + rate - b * b * (0.125 + a * a) * u.theta_ddot);
    (normal, moment)
}

/// Prandtl's tip-loss factor at the section, times its root-loss factor where the model has
/// one (1 without tip loss).
pub(crate) fn tip_loss_factor(model: TipLoss, u: &SectionInput) -> f64 {
    let phi = u.up.abs().atan2(u.ut.abs());
    match model {
        TipLoss::None => 1.0,
        TipLoss::Prandtl { blades } => prandtl_tip(blades, u.r, phi),
        TipLoss::PrandtlTipAndRoot { blades, root } => prandtl_tip(blades, u.r, phi) * prandtl_root(blades, root, u.r, phi),
    }
}

/// `(2/pi) acos(exp(-f))`, Prandtl's factor of the exponent `f`.
fn prandtl(f: f64) -> f64 {
    (2.0 / PI) * (-f).exp().acos()
}

/// Prandtl's tip-loss factor at `r` with inflow angle `phi` (rad) for `blades` blades.
fn prandtl_tip(blades: u32, r: f64, phi: f64) -> f64 {
    if r >= 1.0 {
        return 0.0;
    }
    if r <= 0.0 || phi == 0.0 {
        return 1.0;
    }
    prandtl(0.5 * f64::from(blades) * (1.0 - r) / (r * phi))
}

/// Prandtl's root-loss factor at `r` with inflow angle `phi` (rad) for `blades` blades whose
/// lifting span starts at `root`; no loss for a span from the axis.
fn prandtl_root(blades: u32, root: f64, r: f64, phi: f64) -> f64 {
    if root <= 0.0 || phi == 0.0 {
        return 1.0;
    }
    if r <= root {
        return 0.0;
    }
    prandtl(0.5 * f64::from(blades) * (r - root) / (root * phi))
}
