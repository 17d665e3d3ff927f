//! One sample of a marching [`Rotor`] on the flexrotor channels (docs/logging.md).

use std::io::{Seek, Write};

use super::channels::{BladeState, Blades, HubLoads, Inflow, Inputs, RotorState};
use super::writer::RunLogger;
use super::{LogError, TOPIC_BLADES, TOPIC_HUB_LOADS, TOPIC_INPUTS, TOPIC_ROTOR};
use crate::sim::Rotor;

/// Logs the rotor at simulated time `t` (s): its inputs, hub loads, performance and inflow,
/// every blade's tip deflections and modal coordinates, and the hub and blade frames.
pub fn log_rotor<W: Write + Seek>(logger: &mut RunLogger<W>, t: f64, rotor: &Rotor) -> Result<(), LogError> {
    let o = rotor.outputs();
    logger.log(TOPIC_INPUTS, t, &Inputs { rotor: *rotor.inputs(), omega: rotor.omega() })?;
    let h = &o.hub;
    logger.log(TOPIC_HUB_LOADS, t, &HubLoads { fx: h.force.x, fy: h.force.y, fz: h.force.z, mx: h.moment.x, my: h.moment.y, mz: h.moment.z })?;
    let inflow = Inflow { lambda0: o.inflow[0], lambda1c: o.inflow[1], lambda1s: o.inflow[2] };
    logger.log(TOPIC_ROTOR, t, &RotorState { ct: o.ct, power: o.power, torque: o.torque, inflow })?;
    let azimuths: Vec<f64> = (0..o.tip.len()).map(|m| rotor.blade_azimuth(m)).collect();
    let blade = o
        .tip
        .iter()
        .enumerate()
        .map(|(m, tip)| BladeState { azimuth: azimuths[m], tip_flap: tip.flap, tip_lag: -tip.lag, tip_twist: tip.twist, modal: rotor.modal_coordinates(m).to_vec() })
        .collect();
    logger.log(TOPIC_BLADES, t, &Blades { blade })?;
    logger.log_frames(t, &azimuths)
}
