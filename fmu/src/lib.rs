//! The flexrotor FMU: the marching rotor [`flexrotor::sim::Rotor`] as an FMI 2.0
//! Co-Simulation and Model Exchange FMU (`FlexRotor.fmu`) and an FMI 3.0 Co-Simulation and
//! Model Exchange FMU (`FlexRotor-fmi3.fmu`), from one shared library (docs/fmu.md).
//!
//! After the FMI Reference FMUs: one variable table ([`variables`]) describes every variable;
//! the model descriptions ([`model_description`]) are generated from it; an [`instance`] holds
//! the state machine and the value access in plain Rust; [`fmi2`] and [`fmi3`] are thin C
//! adapters. The physics never sees an FMI type.

pub mod ffi;
pub mod fmi2;
pub mod fmi3;
pub mod instance;
pub mod model_description;
pub mod parameters;
pub mod problem;
pub mod run_log;
pub mod snapshot;
pub mod units;
pub mod variables;
