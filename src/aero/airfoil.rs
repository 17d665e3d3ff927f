//! Static airfoil coefficients: the paper's polynomial fit or a C81 table, behind one enum.
//!
//! Angles of attack are in radians over the full circle `(-pi, pi]`, measured from the chord
//! line (leading edge) to the oncoming flow, nose up positive. `|alpha| > pi/2` is reverse flow:
//! the air meets the trailing edge first. Coefficients are per unit span on the chord `c`:
//! lift perpendicular to the flow, drag along it, moment about the quarter chord (nose up +).

use serde::{Deserialize, Serialize};
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI, TAU};
use std::sync::Arc;

use super::c81::C81Table;

/// Lift, drag and quarter-chord moment coefficients of a section (dimensionless).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Coefficients {
    /// Lift coefficient, perpendicular to the oncoming flow.
    pub cl: f64,
    /// Drag coefficient, along the oncoming flow.
    pub cd: f64,
    /// Pitching moment coefficient about the quarter chord, nose up positive.
    pub cm: f64,
}

/// Polynomial airfoil (Smith & Chopra 1993, Table 2): `c_l = c0 + c1 alpha`,
/// `c_d = d0 + d1 alpha + d2 alpha^2`, `c_m = cm0 + cm1 alpha` about the quarter chord,
/// alpha in radians. The paper's NACA 0015 is [`PolynomialAirfoil::naca0015`].
#[derive(Clone, Copy, Debug, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct PolynomialAirfoil {
    /// Lift at zero angle of attack.
    pub c0: f64,
    /// Incompressible lift slope (1/rad).
    pub c1: f64,
    /// Profile drag at zero angle of attack.
    pub d0: f64,
    /// Linear drag term (1/rad).
    pub d1: f64,
    /// Quadratic drag term (1/rad^2).
    pub d2: f64,
    /// Quarter-chord moment at zero angle of attack.
    #[serde(default)]
    pub cm0: f64,
    /// Quarter-chord moment slope (1/rad).
    #[serde(default)]
    pub cm1: f64,
}

impl PolynomialAirfoil {
    /// NACA 0015 of Smith & Chopra (1993), Table 2: c1 = 5.73/rad, d0 = 0.0095, d2 = 0.2.
    pub fn naca0015() -> Self {
        Self { c0: 0.0, c1: 5.73, d0: 0.0095, d1: 0.0, d2: 0.2, cm0: 0.0, cm1: 0.0 }
    }

    /// Coefficients in forward flow (`|alpha| <= pi/2`), Prandtl-Glauert factor `beta` applied to
    /// the lift slope only (MODEL.md section 3).
    pub fn forward(&self, alpha: f64, beta: f64) -> Coefficients {
        Coefficients { cl: self.c0 + self.c1 * alpha / beta, cd: self.d0 + alpha * (self.d1 + self.d2 * alpha), cm: self.cm0 + self.cm1 * alpha }
    }

    /// Coefficients over the full circle. In reverse flow the section is seen from its trailing
    /// edge: the polynomial is evaluated at the angle `alpha'` the reversed section sees, its
    /// lift is turned over, and its moment (about the physical three-quarter chord, the reversed
    /// quarter chord) is carried to the physical quarter chord. Between 45 and 90 deg from
    /// either edge, where the small-angle fit has no meaning, lift and moment pass continuously
    /// to those of a flat plate broadside to the flow (no lift, normal force at mid-chord), so
    /// that nothing jumps at `|alpha| = pi/2`. See docs/aero.md, "Reverse flow".
    pub fn coefficients(&self, alpha: f64, beta: f64) -> Coefficients {
        let cn = |c: &Coefficients| c.cl * alpha.cos() + c.cd * alpha.sin();
        if alpha.abs() <= FRAC_PI_2 {
            let w = attached_weight(alpha);
            let mut c = self.forward(alpha, beta);
            c.cl *= w;
            c.cm = w * c.cm - (1.0 - w) * 0.25 * cn(&c);
            return c;
        }
        let reversed_alpha = -wrap_angle(alpha - PI);
        let w = attached_weight(reversed_alpha);
        let reversed = self.forward(reversed_alpha, beta);
        let mut c = Coefficients { cl: -w * reversed.cl, cd: reversed.cd, cm: 0.0 };
        c.cm = -w * reversed.cm - (0.5 * w + 0.25 * (1.0 - w)) * cn(&c);
        c
    }
}

/// The share of the polynomial (attached-flow) lift and moment at an angle of attack within
/// `[-pi/2, pi/2]` from the edge that meets the flow: 1 up to 45 deg, then a cubic
/// `1 - 3 s^2 + 2 s^3` (s from 0 at 45 deg to 1 at 90 deg) to 0 broadside, with zero slope at
/// both ends, so that the coefficients and their slopes are continuous at `|alpha| = pi/2`.
/// Broadside a flat plate carries only a normal force, at mid-chord (Hoerner, *Fluid-Dynamic
/// Lift*, 1985, ch. 4; the polynomial's lift `c1 pi / 2` there has no physical meaning).
pub fn attached_weight(alpha: f64) -> f64 {
    let s = ((alpha.abs() - FRAC_PI_4) / FRAC_PI_4).clamp(0.0, 1.0);
    1.0 - s * s * (3.0 - 2.0 * s)
}

/// Airfoil data used by the section models.
#[derive(Clone, Debug, PartialEq)]
pub enum Airfoil {
    /// Polynomial fit with Prandtl-Glauert compressibility on the lift slope.
    Polynomial(PolynomialAirfoil),
    /// C81 table (angle of attack by Mach number); compressibility is in the data. Shared, as
    /// the stations of a blade take the same table.
    Table(Arc<C81Table>),
    /// Between two stations of different airfoils: the coefficients of both, blended linearly.
    Blend {
        /// The inboard station's airfoil.
        inboard: Box<Airfoil>,
        /// The outboard station's airfoil.
        outboard: Box<Airfoil>,
        /// The outboard airfoil's share, in (0, 1).
        weight: f64,
    },
}

/// The angles of attack (rad) and Mach numbers an airfoil table covers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TableRange {
    /// Smallest and largest angle of attack (rad).
    pub alpha: (f64, f64),
    /// Smallest and largest Mach number.
    pub mach: (f64, f64),
}

impl Airfoil {
    /// Coefficients at angle of attack `alpha` (rad, any value: wrapped to `(-pi, pi]`) and Mach
    /// number `mach`; `mach_cap` limits the Mach number used by the Prandtl-Glauert factor.
    pub fn coefficients(&self, alpha: f64, mach: f64, mach_cap: f64) -> Coefficients {
        let alpha = wrap_angle(alpha);
        match self {
            Airfoil::Polynomial(p) => p.coefficients(alpha, super::prandtl_glauert_beta(mach, mach_cap)),
            Airfoil::Table(t) => t.coefficients(alpha, mach),
            Airfoil::Blend { inboard, outboard, weight } => {
                let (a, b) = (inboard.coefficients(alpha, mach, mach_cap), outboard.coefficients(alpha, mach, mach_cap));
                let blend = |x: f64, y: f64| (1.0 - weight) * x + weight * y;
                Coefficients { cl: blend(a.cl, b.cl), cd: blend(a.cd, b.cd), cm: blend(a.cm, b.cm) }
            }
        }
    }

    /// `inboard` and `outboard` blended with the outboard share `weight` (clamped to [0, 1]):
    /// either airfoil alone at a share of 0 or 1, or where both are the same.
    pub fn blend(inboard: &Airfoil, outboard: &Airfoil, weight: f64) -> Airfoil {
        let weight = weight.clamp(0.0, 1.0);
        if weight == 0.0 || inboard == outboard {
            return inboard.clone();
        }
        if weight == 1.0 {
            return outboard.clone();
        }
        Airfoil::Blend { inboard: Box::new(inboard.clone()), outboard: Box::new(outboard.clone()), weight }
    }

    /// The incompressible lift slope (1/rad): a polynomial's `c1`; for a table, the central
    /// difference of `c_l` over +-2 deg about zero at the table's lowest Mach number `M_0`,
    /// times `sqrt(1 - M_0^2)` (Prandtl-Glauert back to Mach 0); blended as the coefficients.
    pub fn lift_slope(&self) -> f64 {
        match self {
            Airfoil::Polynomial(p) => p.c1,
            Airfoil::Table(t) => {
                let (h, mach) = (2f64.to_radians(), t.lift.mach[0]);
                let slope = (t.lift.interpolate(h, mach) - t.lift.interpolate(-h, mach)) / (2.0 * h);
                slope * super::prandtl_glauert_beta(mach, 1.0)
            }
            Airfoil::Blend { inboard, outboard, weight } => (1.0 - weight) * inboard.lift_slope() + weight * outboard.lift_slope(),
        }
    }

    /// The ranges the airfoil's tables cover (the narrowest over a blend's tables); `None` for a
    /// polynomial, which has no range.
    pub fn table_range(&self) -> Option<TableRange> {
        match self {
            Airfoil::Polynomial(_) => None,
            Airfoil::Table(t) => Some(t.range()),
            Airfoil::Blend { inboard, outboard, .. } => match (inboard.table_range(), outboard.table_range()) {
                (Some(a), Some(b)) => Some(TableRange { alpha: (a.alpha.0.max(b.alpha.0), a.alpha.1.min(b.alpha.1)), mach: (a.mach.0.max(b.mach.0), a.mach.1.min(b.mach.1)) }),
                (a, b) => a.or(b),
            },
        }
    }
}

/// The angle `a` wrapped to `(-pi, pi]` (rad).
pub fn wrap_angle(a: f64) -> f64 {
    if a > -PI && a <= PI {
        return a;
    }
    let w = a - TAU * ((a + PI) / TAU).floor();
    if w == -PI { PI } else { w }
}
