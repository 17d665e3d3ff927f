//! A synthetic run shared by the log tests: a four-bladed rotor at 40 rad/s whose channels
//! are smooth functions of time, so every message of step k is known exactly.

#![allow(dead_code)] // each test binary uses part of it

use std::io::{Seek, Write};

use flexrotor::log::{BladeState, Blades, HubLoads, Inflow, Inputs, LoggedMessage, RotorState, RunInfo, RunLogger, rotor_frames, sim_time_ns};
use flexrotor::log::{TOPIC_BLADES, TOPIC_HUB_LOADS, TOPIC_INPUTS, TOPIC_ROTOR, TOPIC_TF};

/// Blades of the synthetic rotor.
pub const BLADES: usize = 4;
/// Time step, s.
pub const DT: f64 = 0.005;
/// Rotor speed, rad/s.
pub const OMEGA: f64 = 40.0;
/// Messages per step: four channels and the hub and blade frames.
pub const MESSAGES_PER_STEP: usize = 4 + 1 + BLADES;
/// The case text stored as attachment.
pub const CASE_TEXT: &str = "name = \"synthetic\"\n# a, b = \"quoted\"\n[blade]\nradius = 4.9\n";

/// Everything logged at one step.
pub struct Step {
    pub t: f64,
    pub inputs: Inputs,
    pub loads: HubLoads,
    pub rotor: RotorState,
    pub blades: Blades,
    pub azimuths: Vec<f64>,
}

/// The run information of the synthetic run.
pub fn run_info() -> RunInfo {
    RunInfo::new("synthetic", CASE_TEXT).option("aero", "quasi-steady").option("n_modes", 3).build("v0-test")
}

/// Step k of the synthetic run.
pub fn step(k: usize) -> Step {
    let t = k as f64 * DT;
    let psi0 = OMEGA * t;
    let azimuths: Vec<f64> = (0..BLADES).map(|b| psi0 + b as f64 * std::f64::consts::TAU / BLADES as f64).collect();
    let rotor = flexrotor::sim::RotorInputs {
        theta0: 0.1 + 0.01 * t,
        theta1c: 0.02,
        theta1s: -0.03,
        alpha_s: 0.05,
        phi_s: 0.0,
        airspeed: 50.0,
        p_hub: 0.0,
        q_hub: 0.001 * t,
        u_hub: 0.0,
        v_hub: 0.0,
        w_hub: 0.0,
        ..Default::default()
    };
    let inputs = Inputs { rotor, omega: OMEGA };
    let loads = HubLoads { fx: 100.0 * (4.0 * psi0).sin(), fy: -50.0, fz: 20_000.0 + 300.0 * (4.0 * psi0).cos(), mx: 10.0, my: -20.0, mz: -3000.0 };
    let rotor = RotorState { ct: 0.0065, power: 3.0e5, torque: 7.5e3, inflow: Inflow { lambda0: 0.05, lambda1c: 0.01 * t, lambda1s: 0.0 } };
    let blade = |psi: f64| BladeState {
        azimuth: psi,
        tip_flap: 0.1 * psi.cos(),
        tip_lag: 0.02 * psi.sin(),
        tip_twist: -0.01,
        modal: vec![psi.sin(), 0.5 * psi.cos(), 0.1],
        ..BladeState::default()
    };
    let blades = Blades { blade: azimuths.iter().map(|&psi| blade(psi)).collect() };
    Step { t, inputs, loads, rotor, blades, azimuths }
}

/// Logs one step.
pub fn log_step<W: Write + Seek>(logger: &mut RunLogger<W>, s: &Step) {
    logger.log(TOPIC_INPUTS, s.t, &s.inputs).unwrap();
    logger.log(TOPIC_HUB_LOADS, s.t, &s.loads).unwrap();
    logger.log(TOPIC_ROTOR, s.t, &s.rotor).unwrap();
    logger.log(TOPIC_BLADES, s.t, &s.blades).unwrap();
    logger.log_frames(s.t, &s.azimuths).unwrap();
}

/// The messages of step k in the order `log_step` writes them, as a fresh run's stream.
pub fn messages(k: usize) -> Vec<LoggedMessage> {
    let s = step(k);
    let t = sim_time_ns(s.t).unwrap();
    let mut messages = vec![
        LoggedMessage::new(TOPIC_INPUTS, t, &s.inputs),
        LoggedMessage::new(TOPIC_HUB_LOADS, t, &s.loads),
        LoggedMessage::new(TOPIC_ROTOR, t, &s.rotor),
        LoggedMessage::new(TOPIC_BLADES, t, &s.blades),
    ];
    messages.extend(rotor_frames(t, &s.azimuths).iter().map(|f| LoggedMessage::new(TOPIC_TF, t, f)));
    messages.into_iter().map(Option::unwrap).collect()
}

/// Writes a complete synthetic run of `steps` steps to `path`.
pub fn write_run(path: &std::path::Path, steps: usize) {
    write_run_with(path, steps, Default::default());
}

/// Writes a complete synthetic run of `steps` steps to `path` with the given options.
pub fn write_run_with(path: &std::path::Path, steps: usize, options: flexrotor::log::LogOptions) {
    let mut logger = RunLogger::create(path, &run_info(), options).unwrap();
    (0..steps).for_each(|k| log_step(&mut logger, &step(k)));
    logger.finish().unwrap();
}

/// A fresh directory for one test's files.
pub fn scratch(test: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("flexrotor-log-{test}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}
