//! The command line: JSON shapes the docs promise, clear failures, and the validation
//! document kept in step with the code.

use std::process::Command;

fn flexrotor(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_flexrotor")).args(args).output().unwrap()
}

fn json(args: &[&str]) -> serde_json::Value {
    let out = flexrotor(args);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn section_json_has_the_documented_shape() {
    let doc = json(&["section", "antisymmetric", "--json"]);
    let k = doc["stiffness"].as_array().unwrap();
    assert_eq!(k.len(), 6);
    assert!(k.iter().all(|row| row.as_array().unwrap().len() == 6));
    assert_eq!(doc["strain_order"][3], "kappa_x");
    assert!(doc["inertia"]["mass_per_length"].as_f64().unwrap() > 0.0);
    assert!(doc["engineering"]["gj"].as_f64().unwrap() > 0.0);
    let k14 = doc["couplings"].as_array().unwrap().iter().find(|c| c["name"] == "K14").unwrap();
    assert!(k14["normalized"].as_f64().unwrap().abs() > 0.1);
    assert_eq!(doc["classical_stiffness"].as_array().unwrap().len(), 4);
    assert_eq!(doc["hoop"], "stress_free", "the default wall hoop condition is reported");
}

#[test]
fn cases_lists_every_builtin() {
    let doc = json(&["cases", "--json"]);
    assert_eq!(doc["cases"].as_array().unwrap().len(), 12);
}

#[test]
fn an_unknown_case_fails_with_a_message() {
    let out = flexrotor(&["section", "nope"]);
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("unknown case `nope`") && stderr.contains("baseline"), "{stderr}");
    assert!(out.stdout.is_empty());
}

#[test]
fn validation_document_is_up_to_date() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/validation.md");
    let committed = std::fs::read_to_string(path).unwrap();
    let generated = flexrotor::validation::document().unwrap();
    assert!(committed == generated, "docs/validation.md is stale: run `cargo run --release -- validate`");
}

#[test]
fn trim_json_and_plots_have_the_documented_shape() {
    let dir = std::env::temp_dir().join(format!("flexrotor-trim-plots-{}", std::process::id()));
    let doc = json(&["trim", "baseline", "--mu", "0.1", "--json", "--plots", dir.to_str().unwrap()]);
    assert_eq!(doc["converged"], true);
    assert!(doc["iterations"].as_u64().unwrap() > 0);
    assert_eq!(doc["residuals"].as_object().unwrap().len(), 7);
    for key in ["hub.Fx", "hub.Fy", "hub.Fz", "hub.Mx", "hub.My", "hub.Mz", "tip.flap_m", "tip.lag_m", "tip.twist_deg", "root.My", "azimuth_deg"] {
        assert_eq!(doc[key].as_array().unwrap().len(), 72, "{key}");
    }
    assert!(doc["power_w"]["main_rotor"].as_f64().unwrap() > 0.0);
    for file in ["baseline_mu0.100_tip_deflections.svg", "baseline_mu0.100_root_moments.svg", "baseline_mu0.100_root_shears.svg", "baseline_mu0.100_hub_4per_rev.svg"] {
        assert!(std::fs::metadata(dir.join(file)).unwrap().len() > 1000, "{file}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}
