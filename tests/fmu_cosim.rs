//! The FMI 2.0 FMU in Open Simulation Platform's libcosim (libcosimpy), alone and in an SSP
//! with a partner FMU built with pythonfmu (a rigid body pitching under the hub moment, whose
//! pitch rate feeds back as the rotor's q_hub), run by libcosimpy and by fmpy.ssp.

mod fmu_common;
mod support;

use std::collections::BTreeMap;

use flexrotor::case::Case;
use flexrotor::sim::{Rotor, RotorInputs, SimOptions};

const STEP: f64 = 0.005;
const STOP: f64 = 0.2;

fn json(text: &str) -> serde_json::Value {
    let last = text.lines().last().expect("the driver prints one JSON line last");
    serde_json::from_str(last).expect("JSON from cosim.py")
}

/// libcosim steps the rotor alone (2 modes, 40 m/s): the azimuth is Omega t and the thrust is
/// the library's marching with the same steps. libcosim's clock counts nanoseconds, so each
/// step it asks for is 5 ms to within 1e-18 s; 1e-12 of the thrust covers that.
#[test]
fn libcosim_steps_the_fmi2_fmu() {
    let (fmi2, _) = fmu_common::fmus();
    let (step, stop) = (STEP.to_string(), STOP.to_string());
    let out = json(&fmu_common::run_python(&support::python(), "cosim.py", &["libcosim", fmi2.to_str().unwrap(), &step, &stop]));
    let case = Case::resolve("baseline").unwrap();
    let omega = case.blade.omega;
    let expected_azimuth = (omega * STOP).rem_euclid(std::f64::consts::TAU);
    assert!((out["azimuth"].as_f64().unwrap() - expected_azimuth).abs() < 1e-9, "azimuth {} vs Omega t {expected_azimuth}", out["azimuth"]);

    let mut rotor = Rotor::new(&case, &SimOptions { modes: 2, ..SimOptions::default() }).unwrap();
    rotor.set_inputs(&RotorInputs { theta0: 8f64.to_radians(), airspeed: 40.0, ..RotorInputs::default() }).unwrap();
    for _ in 0..(STOP / STEP).round() as usize {
        rotor.advance(STEP).unwrap();
    }
    let fz = rotor.outputs().hub.force.z;
    let got = out["hub.Fz"].as_f64().unwrap();
    assert!(((got - fz) / fz).abs() < 1e-12, "libcosim Fz {got} vs library {fz}");
}

/// The SSP (rotor + pythonfmu body, hub.My -> body.My, body.q -> rotor.q_hub, parameters bound
/// in the SSD) runs in both libcosimpy and fmpy.ssp. The two masters exchange the coupled
/// values at different points of a step (libcosim's rotor sees the body's rate one step
/// later), so they agree to the coupling error, O(step): within 1e-3 (measured 4e-5 on My).
/// fmpy.ssp 0.3.32 does not apply the SSD's parameter bindings itself; the driver passes them
/// as its parameter set (tests/fmu_common/cosim.py).
#[test]
fn an_ssp_with_a_pythonfmu_body_runs_in_libcosim_and_fmpy() {
    let (fmi2, _) = fmu_common::fmus();
    let work = std::env::temp_dir().join(format!("flexrotor-ssp-{}", std::process::id()));
    std::fs::create_dir_all(&work).unwrap();
    let (step, stop) = (STEP.to_string(), STOP.to_string());
    let out = json(&fmu_common::run_python(&support::python(), "cosim.py", &["ssp", fmi2.to_str().unwrap(), work.to_str().unwrap(), &step, &stop]));
    let _ = std::fs::remove_dir_all(&work);
    assert_eq!(out["errors"], serde_json::json!({}), "a runner failed");
    let runs: BTreeMap<&str, &serde_json::Value> = [("libcosim", &out["libcosim"]), ("fmpy.ssp", &out["fmpy"])].into();
    for (runner, r) in &runs {
        let (my, q, q_hub) = (r["hub.My"].as_f64().unwrap(), r["q"].as_f64().unwrap(), r["q_hub"].as_f64().unwrap());
        assert!(my.abs() > 1e3, "{runner}: with 40 m/s and cyclic the hub pitch moment is not small ({my})");
        assert!(q * my > 0.0, "{runner}: the body pitches with the moment (q = {q}, My = {my})");
        assert!((q_hub - q).abs() < 0.1 * q.abs(), "{runner}: the rotor's q_hub {q_hub} carries the body's rate {q}");
    }
    for name in ["hub.Fz", "hub.My", "q"] {
        let (a, b) = (runs["libcosim"][name].as_f64().unwrap(), runs["fmpy.ssp"][name].as_f64().unwrap());
        assert!(((a - b) / b).abs() < 1e-3, "{name}: libcosim {a} vs fmpy.ssp {b}");
    }
}
