//! Prandtl's tip loss in a rotor case (`[rotor] tip_loss = "prandtl"`): the hover thrust with a
//! uniform inflow against the closed form with Prandtl's factor, and the name read or refused.

use flexrotor::case::Case;
use flexrotor::response::fet::{FetOptions, solve_periodic};
use flexrotor::rotor::RotorModel;
use flexrotor::rotor::blade::{InflowField, Operating, PitchControls};

/// Uniform inflow ratio and collective (rad) of the hover check.
const LAMBDA: f64 = 0.05;
const THETA: f64 = 0.14;

/// The baseline case with the `[rotor]` line `extra` added.
fn baseline_with(extra: &str) -> Result<Case, String> {
    let text = Case::resolve("baseline").unwrap().source_text().unwrap().replace("stall = \"naca0012\"", &format!("stall = \"naca0012\"\n{extra}"));
    Case::from_toml(&text, "tip_loss.toml").map_err(|e| e.to_string())
}

/// The hover thrust (N) of the rotor of `case` at [`THETA`] with the uniform inflow [`LAMBDA`].
fn hover_thrust(rotor: &RotorModel) -> f64 {
    let op = Operating { wind_azimuth: 0.0, mu: 0.0, inflow: InflowField::Uniform(LAMBDA), controls: PitchControls { theta_75: THETA, ..Default::default() } };
    let response = solve_periodic(&rotor.blade().problem(&op), &FetOptions::default(), None).unwrap();
    rotor.blade().hub_loads(&op, &response, rotor.blades(), 0.0).force.z
}

/// The strip-theory thrust of a rigid untwisted blade in hover with uniform inflow, per unit
/// `N rho c (Omega R)^2 R / 2`: `int (c_l U_T - c_d U_P) V dr` over the aerodynamic span with
/// `U_T = r`, `U_P = lambda`, `alpha = theta - atan(lambda / r)`, `c_l = c1 alpha / beta(M)` and,
/// with tip loss, `c_l` times Prandtl's `F = (2/pi) acos(exp(-(N/2)(1 - r)/(r phi)))`,
/// `phi = atan(lambda / r)` (Leishman, *Principles of Helicopter Aerodynamics*, 2006, Sec. 3.3),
/// and with root loss also times `(2/pi) acos(exp(-(N/2)(r - r_0)/(r_0 phi)))` at the root
/// cutout `r_0` (Moriarty & Hansen, AeroDyn Theory Manual, NREL/TP-500-36881, 2005), summed over
/// `points` (r, weight) of the span outboard of `r_0`.
fn closed_form_thrust(rotor: &RotorModel, root: f64, (tip_loss, root_loss): (bool, bool), points: &[(f64, f64)]) -> f64 {
    let case = Case::resolve("baseline").unwrap();
    let airfoil = case.rotor.as_ref().unwrap().airfoil.unwrap();
    let tip_mach = rotor.tip_speed() / rotor.blade().aero().speed_of_sound;
    points
        .iter()
        .filter(|(r, _)| *r >= root)
        .map(|&(r, weight)| {
            let (speed, phi) = (r.hypot(LAMBDA), LAMBDA.atan2(r));
            let beta = (1.0 - (speed * tip_mach).powi(2)).sqrt();
            let alpha = THETA - phi;
            let prandtl = |f: f64| 2.0 / std::f64::consts::PI * (-(rotor.blades() as f64) / 2.0 * f).exp().acos();
            let f_tip = if tip_loss { prandtl((1.0 - r) / (r * phi)) } else { 1.0 };
            let f = f_tip * if root_loss { prandtl((r - root) / (root * phi)) } else { 1.0 };
            let (cl, cd) = (f * airfoil.c1 * alpha / beta, airfoil.d0 + airfoil.d1 * alpha + airfoil.d2 * alpha * alpha);
            (cl * r - cd * LAMBDA) * speed * weight
        })
        .sum()
}

/// The midpoint rule on 20,000 intervals of the span outboard of the root cutout `root`.
fn midpoints(root: f64) -> Vec<(f64, f64)> {
    let n = 20_000;
    (0..n).map(|k| (root + (1.0 - root) * (k as f64 + 0.5) / n as f64, (1.0 - root) / n as f64)).collect()
}

/// The rotor's own aerodynamic stations: their radii r/R and quadrature weights per R.
fn stations(rotor: &RotorModel) -> Vec<(f64, f64)> {
    rotor.blade().stations().iter().map(|st| (st.radius() / rotor.radius(), st.weight() / rotor.radius())).collect()
}

/// Prandtl's factor takes the thrust the closed form says: the ratio of the hover thrusts with
/// and without tip loss (the elastic blade, 5 modes, its 20 Gauss stations) within 0.005 of the
/// closed form's ratio for the rigid blade (a loss of about a tenth of the thrust here).
#[test]
fn prandtl_tip_loss_takes_the_closed_form_share_of_the_hover_thrust() {
    let plain = RotorModel::from_case(&baseline_with("").unwrap(), 1.225, 5).unwrap();
    let lossy = RotorModel::from_case(&baseline_with("tip_loss = \"prandtl\"").unwrap(), 1.225, 5).unwrap();
    let root = plain.blade().aero().options.root_cutout;
    let ours = hover_thrust(&lossy) / hover_thrust(&plain);
    let closed = closed_form_thrust(&plain, root, (true, false), &midpoints(root)) / closed_form_thrust(&plain, root, (false, false), &midpoints(root));
    eprintln!("thrust with tip loss over without: ours {ours:.5}, closed form {closed:.5}");
    assert!(closed < 0.99, "the check needs a visible loss: closed form {closed}");
    assert!((ours - closed).abs() < 0.005, "ours {ours:.5} against the closed form {closed:.5}");
}

/// Prandtl's root factor at the root cutout takes its closed-form share too. The factor falls
/// to zero within a few hundredths of R of the cutout, inside the first element, where the
/// blade's 4-point Gauss rule cannot integrate it as the midpoint rule on 20,000 intervals
/// does; so the closed form is summed over the blade's own stations. Of the hover thrust with
/// tip loss, the root loss's share (inboard the lift is negative at this collective and inflow,
/// so the loss raises the thrust) is the closed form's within a tenth of the share, about the
/// tip check's tolerance relative to its share.
#[test]
fn prandtl_root_loss_takes_the_closed_form_share_of_the_hover_thrust() {
    let tip = RotorModel::from_case(&baseline_with("tip_loss = \"prandtl\"").unwrap(), 1.225, 5).unwrap();
    let both = RotorModel::from_case(&baseline_with("tip_loss = \"prandtl-tip-and-root\"").unwrap(), 1.225, 5).unwrap();
    let root = tip.blade().aero().options.root_cutout;
    let ours = hover_thrust(&both) / hover_thrust(&tip);
    let closed = closed_form_thrust(&tip, root, (true, true), &stations(&tip)) / closed_form_thrust(&tip, root, (true, false), &stations(&tip));
    let fine = closed_form_thrust(&tip, root, (true, true), &midpoints(root)) / closed_form_thrust(&tip, root, (true, false), &midpoints(root));
    eprintln!("thrust with tip and root loss over tip loss alone: ours {ours:.5}, closed form at the stations {closed:.5}, on 20,000 intervals {fine:.5}");
    assert!((closed - 1.0).abs() > 1e-3, "the check needs a visible root loss: {closed}");
    assert!((ours - closed).abs() < 0.1 * (closed - 1.0).abs(), "ours {ours:.5} against the closed form {closed:.5}");
}

/// Without the key the paper's cases have no tip loss (the paper used none); an unknown name is
/// refused naming the valid ones.
#[test]
fn tip_loss_is_off_unless_named_and_bad_names_are_refused() {
    let plain = RotorModel::from_case(&Case::resolve("baseline").unwrap(), 1.225, 3).unwrap();
    assert_eq!(plain.blade().aero().options.tip_loss, flexrotor::aero::TipLoss::None);
    let message = baseline_with("tip_loss = \"goldstein\"").unwrap_err();
    assert!(message.contains("tip_loss.toml") && message.contains("goldstein") && message.contains("\"prandtl\""), "{message}");
}

/// The unsteady models take the same factor: in steady hover the Leishman-Beddoes delta
/// airloads of the rotor with tip loss stay as small as without it (below 2% of the largest
/// section load, the bound of the hover test in tests/response_unsteady.rs), where a model
/// without the factor would give back the lift the tip loses.
#[test]
fn the_unsteady_correction_keeps_the_tip_loss() {
    use flexrotor::aero::AeroModel;
    use flexrotor::response::unsteady::airload_correction;
    let lossy = RotorModel::from_case(&baseline_with("tip_loss = \"prandtl\"").unwrap(), 1.225, 5).unwrap();
    let op = Operating { wind_azimuth: 0.0, mu: 0.0, inflow: InflowField::Uniform(LAMBDA), controls: PitchControls { theta_75: THETA, ..Default::default() } };
    let response = solve_periodic(&lossy.blade().problem(&op), &FetOptions::default(), None).unwrap();
    let model = lossy.unsteady_model(AeroModel::LeishmanBeddoes).unwrap().unwrap();
    let size = airload_correction(lossy.blade(), &op, &response, &model).size();
    assert!(size < 0.02, "steady Leishman-Beddoes minus quasi-steady with tip loss: {size:.3e} of the largest section load");
}
