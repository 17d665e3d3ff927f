//! The modelDescription.xml files kept in modelDescription/ are the ones the variable table
//! generates, and the generated descriptions are consistent with the table.

use flexrotor_fmu::model_description::{FMI2_FILE, FMI3_FILE, fmi2, fmi3};
use flexrotor_fmu::units::UNITS;
use flexrotor_fmu::variables::{Kind, STATE_SLOTS, common};

const REGENERATE: &str = "cargo run --release -p flexrotor-fmu --bin model-description";

#[test]
fn kept_files_match_the_variable_table() {
    let folder = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../modelDescription");
    for (file, generated) in [(FMI2_FILE, fmi2()), (FMI3_FILE, fmi3())] {
        let kept = std::fs::read_to_string(folder.join(file)).unwrap_or_default();
        assert!(kept == generated, "modelDescription/{file} drifted from fmu/src/variables.rs: run `{REGENERATE}` and commit the result");
    }
}

#[test]
fn value_references_are_unique_and_sorted() {
    let table = common();
    assert!(table.windows(2).all(|w| w[0].vr < w[1].vr), "the table is in strictly increasing value-reference order");
}

#[test]
fn every_unit_used_is_defined_once() {
    for v in common() {
        if let Kind::Real { unit: Some(u), .. } = v.kind {
            assert_eq!(UNITS.iter().filter(|d| d.name == u).count(), 1, "{}: unit {u}", v.name);
        }
    }
}

#[test]
fn starts_lie_within_bounds() {
    for v in common() {
        match v.kind {
            Kind::Real { start: Some(s), min, max, .. } => {
                assert!(min.is_none_or(|m| s >= m) && max.is_none_or(|m| s <= m), "{}: start {s} outside [{min:?}, {max:?}]", v.name)
            }
            Kind::Integer { start, min, max } => assert!((min..=max).contains(&start), "{}", v.name),
            _ => {}
        }
    }
}

/// FMI 2.0: one `Unknown` per state derivative, and `numberOfContinuousStates` (the
/// derivative count) equal to the instance's slot count.
#[test]
fn fmi2_lists_every_state_derivative() {
    let xml = fmi2();
    let derivatives = xml.split("<Derivatives>").nth(1).unwrap().split("</Derivatives>").next().unwrap();
    assert_eq!(derivatives.matches("<Unknown ").count(), STATE_SLOTS);
    assert_eq!(xml.matches(" derivative=\"").count(), STATE_SLOTS);
}
