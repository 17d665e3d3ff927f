//! Physical range checks at case load and at trim set-up (issue 10): every out-of-range value
//! is an error naming the file, the field and the value, with the bound and why.

use flexrotor::beam::BeamModel;
use flexrotor::beam::assembly::free_dofs;
use flexrotor::case::{BUILTIN_CASES, Case};
use flexrotor::sim::{Rotor, SimOptions};
use flexrotor::trim::coupled::TrimProblem;
use flexrotor::trim::error::{MAX_ADVANCE_RATIO, MAX_THRUST_OVER_SOLIDITY};
use flexrotor::trim::solver::NewtonOptions;

fn baseline() -> &'static str {
    BUILTIN_CASES.iter().find(|c| c.name == "baseline").unwrap().text
}

/// The error of the baseline case with `from` replaced by `to`, at load or at section build.
fn error_with(from: &str, to: &str) -> String {
    let text = baseline().replacen(from, to, 1);
    assert_ne!(text, baseline(), "`{from}` is not in the baseline case");
    match Case::from_toml(&text, "edited.toml") {
        Err(e) => e.to_string(),
        Ok(case) => case.element_sections().expect_err("the edited case was accepted").to_string(),
    }
}

#[test]
fn non_positive_lengths_moduli_densities_and_thicknesses_are_named() {
    for (from, to, needle) in [
        ("e1 = 1.41963e+11", "e1 = 0.0", "`materials.as4_3501_6.e1` = 0: must be positive"),
        ("e2 = 9.79055e+09", "e2 = -9.79055e9", "`materials.as4_3501_6.e2` = -9790550000"),
        ("g12 = 6.13633e+09", "g12 = nan", "`materials.as4_3501_6.g12` = NaN"),
        ("density = 1444.92", "density = -1.0", "`materials.as4_3501_6.density` = -1"),
        ("ply_thickness = 0.000127", "ply_thickness = 0.0", "`materials.as4_3501_6.ply_thickness` = 0"),
        ("width = 0.10668", "width = -0.1", "`sections.spar.width` = -0.1: must be positive"),
        ("depth = 0.05588", "depth = inf", "`sections.spar.depth` = inf"),
        ("width = 0.10668", "width = 0.004", "`sections.spar.width` = 0.004: the walls are thicker than the box"),
        ("radius = 4.93776", "radius = 0.0", "`blade.radius` = 0: must be positive"),
        ("hub_length = 0.246888", "hub_length = -0.1", "`blade.hub_length` = -0.1"),
        ("omega = 40.1235", "omega = -40.0", "`blade.omega` = -40"),
        ("chord = 0.395021", "chord = 0.0", "`rotor.chord` = 0"),
        ("mass_per_length = 6.46383", "mass_per_length = -1.0", "`sections.spar.fill_to.mass_per_length` = -1"),
    ] {
        let e = error_with(from, to);
        assert!(e.starts_with("edited.toml: ") && e.contains(needle), "{to}: {e}");
    }
}

#[test]
fn a_poisson_ratio_that_makes_the_ply_compliance_indefinite_is_named() {
    // E1/E2 = 14.5 for the spar's material: |nu12| < sqrt(14.5) = 3.81 keeps 1 - nu12 nu21 > 0.
    let e = error_with("nu12 = 0.42", "nu12 = 3.9");
    assert!(e.contains("`materials.as4_3501_6.nu12` = 3.9") && e.contains("1 - nu12 nu21"), "{e}");
    let e = error_with("nu12 = 0.42", "nu12 = -3.9");
    assert!(e.contains("`materials.as4_3501_6.nu12` = -3.9"), "{e}");
    // Just inside the bound the ply is still a (stiff in Poisson) valid material.
    let text = baseline().replacen("nu12 = 0.42", "nu12 = 3.8", 1);
    Case::from_toml(&text, "edited.toml").unwrap().element_sections().unwrap();
}

#[test]
fn springs_added_masses_and_direct_sections_are_checked() {
    let hinged = baseline().replacen("[blade]", "[blade]\nroot = { type = \"hinged\", flap_hinge = true, flap_spring = -5.0 }", 1);
    let e = Case::from_toml(&hinged, "edited.toml").unwrap_err().to_string();
    assert!(e.contains("`blade.root.flap_spring` = -5"), "{e}");
    let isotropic = "name = \"x\"\ndescription = \"x\"\n[sections.s]\ntype = \"isotropic\"\nea = 1e8\nga_y = 1e7\nga_z = 1e7\ngj = 1e4\nei_flap = 0.0\nei_lag = 1e5\ninertia = { mass_per_length = 5.0, km1 = 0.01, km2 = 0.02 }\n[blade]\nradius = 5.0\nhub_length = 0.2\nomega = 40.0\nelements = 4\nsection = \"s\"\n";
    let e = Case::from_toml(isotropic, "iso.toml").unwrap().element_sections().unwrap_err().to_string();
    assert!(e.contains("`sections.s.ei_flap` = 0: must be positive"), "{e}");
    let e = Case::from_toml(&isotropic.replace("km1 = 0.01", "km1 = -0.01").replace("ei_flap = 0.0", "ei_flap = 1e4"), "iso.toml").unwrap().element_sections().unwrap_err().to_string();
    assert!(e.contains("`sections.s.inertia.km1` = -0.01"), "{e}");
}

#[test]
fn advance_ratios_and_blade_loadings_where_no_trim_exists_are_refused() {
    let case = Case::resolve("baseline").unwrap();
    for mu in [-0.1, MAX_ADVANCE_RATIO + 0.1, f64::NAN] {
        let e = TrimProblem::new(&case, mu, 1.225, 8).err().expect("accepted").to_string();
        assert!(e.contains(&format!("advance ratio {mu} must lie in [0, 0.5]")), "{e}");
    }
    let mut problem = TrimProblem::new(&case, 0.2, 1.225, 8).unwrap();
    for ct_sigma in [0.4, 0.0, -0.07, f64::INFINITY] {
        let e = problem.set_thrust_over_solidity(ct_sigma).unwrap_err().to_string();
        assert!(e.contains(&format!("C_T/sigma = {ct_sigma} must lie in (0, {MAX_THRUST_OVER_SOLIDITY}]")), "{e}");
    }
    problem.set_thrust_over_solidity(MAX_THRUST_OVER_SOLIDITY).unwrap();
    // The case's own weight is checked when it is trimmed: five times the paper's helicopter.
    // It does not stop the blade being built (the marching rotor flies whatever controls it is
    // given) or a trim at another blade loading.
    let heavy = Case::from_toml(&BUILTIN_CASES[0].text.replacen("weight = 25799.7", "weight = 128998.5", 1), "heavy.toml").unwrap();
    let mut problem = TrimProblem::new(&heavy, 0.2, 1.225, 8).unwrap();
    let e = problem.solve(&NewtonOptions::tools()).err().expect("accepted").to_string();
    assert!(e.contains("baseline: cannot trim: the [vehicle] weight: C_T/sigma = 0.3"), "{e}");
    problem.set_thrust_over_solidity(0.07).unwrap();
    assert!(problem.solve(&NewtonOptions::tools()).is_ok());
    assert!(Rotor::new(&heavy, &SimOptions::default()).is_ok());
    for density in [0.0, f64::NAN] {
        let e = TrimProblem::new(&case, 0.2, density, 8).err().expect("accepted").to_string();
        assert!(e.contains("air density"), "{e}");
    }
}

#[test]
fn more_modes_than_degrees_of_freedom_are_refused() {
    let case = Case::resolve("baseline").unwrap();
    let free = free_dofs(&BeamModel::from_case(&case).unwrap()).len();
    for modes in [0, free + 1] {
        let e = TrimProblem::new(&case, 0.2, 1.225, modes).err().expect("accepted").to_string();
        assert!(e.contains(&format!("{modes} blade modes asked for: the blade has {free} free degrees of freedom")), "{e}");
    }
}
