//! One sample of a marching [`Rotor`] on the flexrotor channels (docs/logging.md).

use std::io::{Seek, Write};

use super::channels::{BladeState, Blades, HubLoads, Inflow, Inputs, RotorState};
use super::table::tip_lag;
use super::writer::RunLogger;
use super::{LogError, TOPIC_BLADES, TOPIC_HUB_LOADS, TOPIC_INPUTS, TOPIC_ROTOR};
use crate::sim::Rotor;

/// Internal steps of the rotor between two samples of the default log interval: 4 azimuth
/// steps (20 deg at the default 5 deg step, 18 samples a revolution). A whole number of steps,
/// so that sampling never cuts a step short: the logged march is the unlogged one, bit for bit.
pub const DEFAULT_LOG_STEPS: u32 = 4;

/// The default log interval of `rotor` (s): [`DEFAULT_LOG_STEPS`] internal steps of
/// `azimuth_step / Omega` (baseline: 8.7 ms).
pub fn default_log_interval(rotor: &Rotor) -> f64 {
    f64::from(DEFAULT_LOG_STEPS) * (rotor.options().azimuth_step / rotor.omega())
}

/// Logs the rotor at simulated time `t` (s): its inputs, hub loads, performance and inflow,
/// every blade's tip deflections, modal coordinates and (with dynamic stall) each station's
/// separation point and vortex lift, and the hub and blade frames. The
/// outputs come from [`Rotor::sample`], which keeps its derivative for the next step.
pub fn log_rotor<W: Write + Seek>(logger: &mut RunLogger<W>, t: f64, rotor: &mut Rotor) -> Result<(), LogError> {
    let o = rotor.sample();
    logger.log(TOPIC_INPUTS, t, &Inputs { rotor: *rotor.inputs(), omega: rotor.rotor_speed() })?;
    let h = &o.hub;
    logger.log(TOPIC_HUB_LOADS, t, &HubLoads { fx: h.force.x, fy: h.force.y, fz: h.force.z, mx: h.moment.x, my: h.moment.y, mz: h.moment.z })?;
    logger.log(TOPIC_ROTOR, t, &RotorState { ct: o.ct, power: o.power, torque: o.torque, inflow: Inflow::from_states(o.inflow) })?;
    let azimuths: Vec<f64> = (0..o.tip.len()).map(|m| rotor.blade_azimuth(m)).collect();
    let blade = o
        .tip
        .iter()
        .enumerate()
        .map(|(m, tip)| {
            let (separation, cn_vortex) = rotor.separated_flow(m);
            BladeState { azimuth: azimuths[m], tip_flap: tip.flap, tip_lag: tip_lag(tip), tip_twist: tip.twist, modal: rotor.modal_coordinates(m).to_vec(), separation, cn_vortex }
        })
        .collect();
    logger.log(TOPIC_BLADES, t, &Blades { blade })?;
    logger.log_frames(t, &azimuths)
}
