//! fmpy simulates both FMUs as Co-Simulation and as Model Exchange; the runs agree with each
//! other and with the library's own marching (`flexrotor::sim::Rotor`).

mod fmu_common;
mod support;

use std::collections::BTreeMap;

use flexrotor::case::Case;
use flexrotor::sim::{Rotor, RotorInputs, SimOptions};

type Series = BTreeMap<String, Vec<f64>>;

const OUTPUTS: [&str; 6] = ["hub.Fz", "hub.Mx", "hub.My", "blade1.tip_flap", "blade1.tip_twist", "inflow.lambda0"];
const STOP: f64 = 0.3;
const INTERVAL: f64 = 0.01;
/// Forward flight with cyclic, 3 modes (short runs; the FMU plumbing does not depend on the
/// mode count). Binary fractions, so that JSON carries them exactly.
const START: &str = r#"{"n_modes": 3, "theta0": 0.125, "theta1s": -0.0625, "airspeed": 40.0}"#;

fn simulate(fmu: &std::path::Path, fmi_type: &str, start: &str, rtol: Option<f64>) -> Series {
    let outputs = serde_json::to_string(&OUTPUTS).unwrap();
    let (stop, interval, rtol) = (STOP.to_string(), INTERVAL.to_string(), rtol.map(|r| r.to_string()));
    let mut args = vec![fmu.to_str().unwrap(), fmi_type, &stop, &interval, start, &outputs];
    if let Some(r) = &rtol {
        args.push(r);
    }
    serde_json::from_str(&fmu_common::run_python(&support::python(), "simulate.py", &args)).expect("JSON from simulate.py")
}

/// Largest difference over the run relative to the largest magnitude of the reference.
fn relative_difference(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    let scale = b.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    a.iter().zip(b).fold(0.0f64, |m, (x, y)| m.max((x - y).abs())) / scale
}

fn with_step(degrees: f64) -> String {
    START.replace('}', &format!(r#", "azimuth_step": {}}}"#, degrees.to_radians()))
}

/// The library's marching with the FMU's defaults, the same inputs and the same steps: the
/// FMU's Co-Simulation runs the same code, so the two agree to the last bit but for the JSON
/// transport (serde_json reads a decimal to within an ulp, 2e-16 relative).
#[test]
fn cosimulation_equals_the_library_marching() {
    let (fmi2, fmi3) = fmu_common::fmus();
    let case = Case::resolve("baseline").unwrap();
    let options = SimOptions { modes: 3, ..SimOptions::default() };
    let mut rotor = Rotor::new(&case, &options).unwrap();
    rotor.set_inputs(&RotorInputs { theta0: 0.125, theta1s: -0.0625, airspeed: 40.0, ..RotorInputs::default() }).unwrap();
    for fmu in [fmi2, fmi3] {
        let cs = simulate(fmu, "CoSimulation", START, None);
        let mut march = rotor.clone();
        let mut library: Series = BTreeMap::new();
        for (k, t) in cs["time"].iter().enumerate() {
            if k > 0 {
                // The step fmpy asked for: its communication grid's own spacing.
                march.advance(t - cs["time"][k - 1]).unwrap();
            }
            let o = march.outputs();
            for (name, value) in OUTPUTS.iter().zip([o.hub.force.z, o.hub.moment.x, o.hub.moment.y, o.tip[0].flap, o.tip[0].twist, o.inflow[0]]) {
                library.entry(name.to_string()).or_default().push(value);
            }
        }
        for name in OUTPUTS {
            let d = relative_difference(&cs[name], &library[name]);
            assert!(d < 1e-15, "{}: {name} differs from the library's marching by {d:e} (relative)", fmu.display());
        }
    }
}

/// Model Exchange (CVode, relative tolerance 1e-10) against Co-Simulation (RK4 at a fixed
/// azimuth step): two independent integrators of the same equations. At a 2.5 deg
/// step they agree to 1e-5 of each signal's peak (measured: 2e-6 at most, on the inflow);
/// halving the step from 5 deg cuts the hub-load and flap differences by more than 4
/// (measured 10 to 14: RK4's fourth order, 16, less the ME integrator's own error), which
/// shows the difference is the CS step's truncation error and not a modelling mismatch.
#[test]
fn model_exchange_and_cosimulation_agree() {
    let (fmi2, _) = fmu_common::fmus();
    let me = simulate(fmi2, "ModelExchange", START, Some(1e-10));
    let coarse = simulate(fmi2, "CoSimulation", &with_step(5.0), None);
    let default = simulate(fmi2, "CoSimulation", &with_step(2.5), None);
    for name in OUTPUTS {
        let d = relative_difference(&default[name], &me[name]);
        assert!(d < 1e-5, "{name}: CS at 2.5 deg and ME differ by {d:e} of the peak");
    }
    for name in ["hub.Fz", "hub.My", "blade1.tip_flap"] {
        let (d5, d25) = (relative_difference(&coarse[name], &me[name]), relative_difference(&default[name], &me[name]));
        assert!(d5 > 4.0 * d25, "{name}: halving the CS step from 5 deg cut the CS-ME difference only from {d5:e} to {d25:e}");
    }
}

/// FMI 3.0 Model Exchange: fmpy's CVode run of the FMI 3.0 FMU is the FMI 2.0 one to the last
/// bit (the same equations through the same integrator and tolerance), and it agrees with the
/// FMI 3.0 Co-Simulation at 2.5 deg as the FMI 2.0 pair does above.
#[test]
fn fmi3_model_exchange_is_fmi2_model_exchange_and_agrees_with_cosimulation() {
    let (fmi2, fmi3) = fmu_common::fmus();
    let me3 = simulate(fmi3, "ModelExchange", START, Some(1e-10));
    let me2 = simulate(fmi2, "ModelExchange", START, Some(1e-10));
    let cs3 = simulate(fmi3, "CoSimulation", &with_step(2.5), None);
    for name in OUTPUTS {
        assert_eq!(me3[name], me2[name], "{name}: FMI 3.0 ME against FMI 2.0 ME");
        let d = relative_difference(&cs3[name], &me3[name]);
        assert!(d < 1e-5, "{name}: FMI 3.0 CS at 2.5 deg and ME differ by {d:e} of the peak");
    }
}
