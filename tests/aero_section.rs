//! Quasi-steady section loads: airfoil polynomial, compressibility, reverse flow, apparent mass,
//! root cutout, tip loss and yawed flow.

use flexrotor::aero::section::quasi_steady_loads;
use flexrotor::aero::{Airfoil, PolynomialAirfoil, SectionInput, SectionParameters, TipLoss};
use proptest::prelude::*;
use std::f64::consts::PI;

const CHORD: f64 = 0.3950; // c/R = 0.08 with R = 16.2 ft (Smith & Chopra 1993, Table 2)

fn naca0015(noncirculatory: bool) -> SectionParameters {
    let mut p = SectionParameters::new(CHORD, Airfoil::Polynomial(PolynomialAirfoil::naca0015())).unwrap();
    p.options.noncirculatory = noncirculatory;
    p
}

fn q_chord(p: &SectionParameters, u: &SectionInput) -> f64 {
    0.5 * p.air_density * (u.ut * u.ut + u.up * u.up) * p.chord
}

#[test]
fn lift_slope_and_drag_polynomial_of_naca0015() {
    // Smith & Chopra (1993), Table 2: c_l = 5.73 alpha, c_d = 0.0095 + 0.2 alpha^2.
    let p = naca0015(false);
    let speed = 10.0; // M = 0.03: Prandtl-Glauert factor 0.99957
    let beta = (1.0 - (speed / p.speed_of_sound).powi(2)).sqrt();
    for alpha in [-0.1, 0.0, 0.05, 0.15] {
        let u = SectionInput { ut: speed, theta: alpha, r: 0.5, ..Default::default() };
        let l = quasi_steady_loads(&p, &u);
        let q = q_chord(&p, &u);
        assert!((l.alpha - alpha).abs() < 1e-15);
        assert!((l.lift / q - 5.73 * alpha / beta).abs() < 1e-12);
        assert!((l.drag / q - (0.0095 + 0.2 * alpha * alpha)).abs() < 1e-12);
        // No inflow: lift along z, drag along -y (the air moves toward the trailing edge).
        assert!((l.force.z - l.lift).abs() < 1e-9 && (l.force.y + l.drag).abs() < 1e-9);
        // Moment about the quarter chord of a symmetric section is zero.
        assert!(l.moment.abs() < 1e-12);
    }
}

#[test]
fn prandtl_glauert_scaling_and_cap() {
    // Glauert (1928): lift slope / sqrt(1 - M^2).
    let p = naca0015(false);
    let slope = |mach: f64| {
        let u = SectionInput { ut: mach * p.speed_of_sound, theta: 0.02, r: 0.5, ..Default::default() };
        quasi_steady_loads(&p, &u).lift / q_chord(&p, &u) / 0.02
    };
    for mach in [0.3, 0.6, 0.8] {
        assert!((slope(mach) - 5.73 / (1.0 - mach * mach).sqrt()).abs() < 1e-10);
    }
    // Above the cap (0.95) the factor is frozen.
    assert!((slope(0.99) - 5.73 / (1.0 - 0.95_f64 * 0.95).sqrt()).abs() < 1e-10);
    // The compressibility switch off: the incompressible slope at every Mach number.
    let mut incompressible = p.clone();
    incompressible.options.compressibility = false;
    for mach in [0.3, 0.8, 0.99] {
        let u = SectionInput { ut: mach * p.speed_of_sound, theta: 0.02, r: 0.5, ..Default::default() };
        let loads = quasi_steady_loads(&incompressible, &u);
        assert!((loads.lift / q_chord(&p, &u) / 0.02 - 5.73).abs() < 1e-10 && (loads.mach - mach).abs() < 1e-15);
    }
}

#[test]
fn reverse_flow_on_the_retreating_side() {
    // psi = 270 deg, mu = 0.35, r = 0.2: U_T = (r + mu sin psi) Omega R < 0.
    let p = naca0015(false);
    let tip_speed = 198.12; // 650 ft/s
    let ut = (0.2 - 0.35) * tip_speed;
    let (theta, up) = (0.1, 0.02 * tip_speed);
    let u = SectionInput { ut, up, theta, r: 0.2, ..Default::default() };
    let l = quasi_steady_loads(&p, &u);
    // Johnson, Helicopter Theory (1980), Sec. 5.2 (reverse flow): the linear strip theory holds
    // with U_T^2 replaced by U_T |U_T| and U_T by |U_T|:
    // F_z = (rho c a / 2)(U_T |U_T| theta - |U_T| U_P): a nose-up section lifts downward.
    let a = 5.73 / (1.0 - (ut.hypot(up) / p.speed_of_sound).powi(2)).sqrt();
    let linear = 0.5 * p.air_density * CHORD * a * (ut * ut.abs() * theta - ut.abs() * up);
    assert!(l.force.z < 0.0);
    assert!((l.force.z - linear).abs() < 0.05 * linear.abs(), "{} vs {linear}", l.force.z);
    // The air comes from the trailing edge: drag pushes the section toward its leading edge
    // (seen alone without inflow, where the lift has no in-plane component).
    let level = quasi_steady_loads(&p, &SectionInput { ut, theta, r: 0.2, ..Default::default() });
    assert!(level.force.y > 0.0 && (level.force.y - level.drag).abs() < 1e-12);
    // The reversed section's aerodynamic centre is the physical three-quarter chord (Johnson
    // 1980, Sec. 5.2): about the quarter chord M = -(c/2) N, N the normal force.
    let normal = l.force.z * theta.cos() - l.force.y * theta.sin();
    assert!((l.moment + 0.5 * CHORD * normal).abs() < 1e-9 * normal.abs());
    assert!(l.moment > 0.0);
}

#[test]
fn apparent_mass_terms_of_theodorsen() {
    // Theodorsen (NACA Rep. 496, 1935), noncirculatory terms, axis at mid-chord (a = 0):
    // plunge acceleration h'' (down) gives N = -pi rho b^2 h'' and no moment; pitch acceleration
    // gives M = -pi rho b^4 theta'' / 8 and no force.
    let mut p = naca0015(true);
    p.axis_aft_of_quarter_chord = 0.25 * CHORD;
    let b = 0.5 * CHORD;
    let k = PI * p.air_density * b * b;
    // U_P' = -h'' : the section accelerating down makes the air accelerate up relative to it.
    let plunge = quasi_steady_loads(&p, &SectionInput { up_dot: 3.0, r: 0.5, ..Default::default() });
    assert!((plunge.normal_noncirculatory + k * 3.0).abs() < 1e-12 && plunge.moment.abs() < 1e-12);
    let pitch = quasi_steady_loads(&p, &SectionInput { theta_ddot: 2.0, r: 0.5, ..Default::default() });
    assert!(pitch.normal_noncirculatory.abs() < 1e-12);
    assert!((pitch.moment + k * b * b * 2.0 / 8.0).abs() < 1e-12);
    // Pitch rate at a quarter-chord axis (a = -1/2): N = pi rho b^2 U theta', M = -pi rho b^3 U theta'.
    let mut p = naca0015(true);
    p.axis_aft_of_quarter_chord = 0.0;
    let rate = quasi_steady_loads(&p, &SectionInput { ut: 100.0, theta_dot: 0.5, r: 0.5, ..Default::default() });
    assert!((rate.normal_noncirculatory - k * 100.0 * 0.5).abs() < 1e-9);
    let p_qs = naca0015(false);
    let circ = quasi_steady_loads(&p_qs, &SectionInput { ut: 100.0, theta_dot: 0.5, r: 0.5, ..Default::default() });
    assert!((rate.moment - circ.moment + k * b * 100.0 * 0.5).abs() < 1e-9);
}

#[test]
fn root_cutout_and_prandtl_tip_loss() {
    let mut p = naca0015(false);
    p.options.root_cutout = 0.10; // Smith & Chopra (1993), Table 2
    let at = |p: &SectionParameters, r: f64| quasi_steady_loads(p, &SectionInput { ut: 200.0 * r, up: 2.0, theta: 0.12, r, ..Default::default() });
    assert_eq!(at(&p, 0.09).force, nalgebra::Vector3::zeros());
    assert!(at(&p, 0.11).lift > 0.0);
    p.options.tip_loss = TipLoss::Prandtl { blades: 4 };
    let mut plain = p.clone();
    plain.options.tip_loss = TipLoss::None;
    // F = (2/pi) acos(exp(-f)), f = (N_b/2)(1 - r)/(r phi) (Leishman 2006, Sec. 3.3): 1 inboard,
    // falling to 0 at the tip.
    let ratio = |r: f64| at(&p, r).lift / at(&plain, r).lift;
    assert!((ratio(0.5) - 1.0).abs() < 1e-12);
    let (r, phi) = (0.98_f64, (2.0_f64 / (200.0 * 0.98)).atan());
    let f = 2.0 * (1.0 - r) / (r * phi);
    assert!((ratio(r) - 2.0 / PI * (-f).exp().acos()).abs() < 1e-12);
    assert!(ratio(0.9) > ratio(0.95) && ratio(0.95) > ratio(0.99) && ratio(0.99) > 0.0);
    assert_eq!(at(&p, 1.0).lift, 0.0);
}

proptest! {
    #[test]
    fn loads_decompose_into_lift_and_drag(
        ut in -200.0..200.0_f64, up in -30.0..30.0_f64, ur in -60.0..60.0_f64,
        theta in -0.4..0.4_f64, theta_dot in -2.0..2.0_f64, yawed in proptest::bool::ANY,
    ) {
        prop_assume!(ut.abs() > 1.0);
        let mut p = naca0015(false);
        p.options.yawed_flow = yawed;
        let u = SectionInput { ut, up, ur, theta, theta_dot, r: 0.6, ..Default::default() };
        let l = quasi_steady_loads(&p, &u);
        let speed = ut.hypot(up);
        // Lift is perpendicular to the in-plane/normal flow, drag along the relative velocity.
        let lift_dir = nalgebra::Vector3::new(0.0, -up / speed, ut / speed);
        let air = if yawed { nalgebra::Vector3::new(ur, -ut, -up) } else { nalgebra::Vector3::new(0.0, -ut, -up) };
        let f_drag = l.force - l.lift * lift_dir;
        prop_assert!((f_drag.cross(&air)).norm() <= 1e-9 * (1.0 + f_drag.norm() * air.norm()));
        prop_assert!((f_drag.norm() - l.drag).abs() <= 1e-9 * (1.0 + l.drag));
        prop_assert!(f_drag.dot(&air) >= 0.0);
        // Yawed flow only adds: the drag is at least the 2-D drag.
        let mut p2 = p.clone();
        p2.options.yawed_flow = false;
        prop_assert!(l.drag >= quasi_steady_loads(&p2, &u).drag - 1e-9);
    }

    #[test]
    fn mirror_symmetry_of_a_symmetric_section(ut in 5.0..200.0_f64, up in -20.0..20.0_f64, theta in -0.3..0.3_f64) {
        // NACA 0015 is symmetric: reflecting the flow about the chord line flips lift and moment.
        let p = naca0015(false);
        let a = quasi_steady_loads(&p, &SectionInput { ut, up, theta, r: 0.5, ..Default::default() });
        let b = quasi_steady_loads(&p, &SectionInput { ut, up: -up, theta: -theta, r: 0.5, ..Default::default() });
        prop_assert!((a.lift + b.lift).abs() < 1e-9 * (1.0 + a.lift.abs()));
        prop_assert!((a.drag - b.drag).abs() < 1e-9 * (1.0 + a.drag));
        prop_assert!((a.moment + b.moment).abs() < 1e-9 * (1.0 + a.moment.abs()));
    }
}

#[test]
fn polynomial_airfoil_from_toml() {
    let a: PolynomialAirfoil = toml::from_str("c0 = 0.0\nc1 = 5.73\nd0 = 0.0095\nd1 = 0.0\nd2 = 0.2\n").unwrap();
    assert_eq!(a, PolynomialAirfoil::naca0015());
    assert!(toml::from_str::<PolynomialAirfoil>("c0 = 0.0\nc1 = 5.73\nd0 = 0.0095\nd1 = 0.0\nd2 = 0.2\ncl2 = 1.0\n").is_err());
    assert!(SectionParameters::new(-0.1, Airfoil::Polynomial(a)).is_err());
}

proptest! {
    #[test]
    fn apparent_mass_matrix_is_symmetric_positive_definite(axis in -0.3..0.3_f64) {
        // In still air the noncirculatory loads are the inertia of the displaced air (Theodorsen
        // 1935): [N, M] = -m_a [[1, b a], [b a, b^2 (1/8 + a^2)]] [z'', theta''], a symmetric,
        // positive definite apparent-mass matrix (no work over a cycle).
        let mut p = naca0015(true);
        p.axis_aft_of_quarter_chord = axis * CHORD;
        // z'' = U_P' (the section accelerating up makes the air accelerate down relative to it).
        let plunge = quasi_steady_loads(&p, &SectionInput { up_dot: 1.0, r: 0.5, ..Default::default() });
        let pitch = quasi_steady_loads(&p, &SectionInput { theta_ddot: 1.0, r: 0.5, ..Default::default() });
        let m = [[-plunge.normal_noncirculatory, -pitch.normal_noncirculatory], [-plunge.moment, -pitch.moment]];
        prop_assert!((m[0][1] - m[1][0]).abs() < 1e-12 * m[0][0]);
        prop_assert!(m[0][0] > 0.0 && m[0][0] * m[1][1] - m[0][1] * m[1][0] > 0.0);
        let b = 0.5 * CHORD;
        prop_assert!((m[0][0] - PI * p.air_density * b * b).abs() < 1e-12);
    }
}

#[test]
fn polynomial_coefficients_are_continuous_through_broadside_flow() {
    // A section at U_T = 0 is broadside to the flow from either side: the coefficients of the
    // forward and the reversed section must meet there (a flat plate: no lift, normal force at
    // mid-chord), and below 45 deg the polynomial of Smith & Chopra (1993, Table 2) holds as is.
    let airfoil = PolynomialAirfoil { cm0: 0.01, cm1: -0.02, d1: 0.003, ..PolynomialAirfoil::naca0015() };
    for broadside in [PI / 2.0, -PI / 2.0] {
        let below = airfoil.coefficients(broadside - broadside.signum() * 1e-9, 1.0);
        let above = airfoil.coefficients(broadside + broadside.signum() * 1e-9, 1.0);
        for (a, b) in [(below.cl, above.cl), (below.cd, above.cd), (below.cm, above.cm)] {
            assert!((a - b).abs() < 1e-7, "{below:?} vs {above:?} at {broadside}");
        }
        assert!(below.cl.abs() < 1e-7);
        let cn = below.cl * broadside.cos() + below.cd * broadside.sin();
        assert!((below.cm + 0.25 * cn).abs() < 1e-7);
    }
    for deg in [-45.0_f64, -10.0, 0.0, 12.0, 45.0] {
        let (a, c) = (deg.to_radians(), airfoil.coefficients(deg.to_radians(), 1.0));
        assert!((c.cl - 5.73 * a).abs() < 1e-12 && (c.cm - (0.01 - 0.02 * a)).abs() < 1e-12);
    }
    // Slopes are continuous too: one-sided differences agree across broadside flow.
    let h = 1e-5;
    let slope = |a: f64| (airfoil.coefficients(a + h, 1.0).cl - airfoil.coefficients(a, 1.0).cl) / h;
    assert!((slope(PI / 2.0 - 2.0 * h) - slope(PI / 2.0 + h)).abs() < 1e-3);
}
