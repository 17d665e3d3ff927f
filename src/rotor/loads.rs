//! Blade root loads by force summation at the aerodynamic stations (Smith & Chopra 1993,
//! "Coupled Trim Solution": blade aerodynamic and inertia forces integrated over the blade).
//!
//! At each station the distributed load is the aerodynamic force plus the inertia force `-m a`
//! of the section, with the acceleration in the rotating frame
//! `a = (u_tt - 2 Omega v_t - Omega^2 (x + u), v_tt + 2 Omega u_t - Omega^2 v, w_tt)` (no
//! precone; section centre of mass on the reference axis), and the distributed torsion moment
//! is the aerodynamic moment plus `-m km^2 theta_tt - m Omega^2 (km2^2 - km1^2) sin theta cos theta`
//! (the propeller moment). The root force is their integral over the blade and the root moment
//! their moment about the elastic root in the deformed position, so that the centrifugal force
//! acting on the deflected blade relieves the bending moments. Rotary inertia of the sections in
//! flap and lag is neglected.

use nalgebra::Vector3;

use super::blade::{KineticFields, ModalBlade, Operating, Station};
use super::equations::HubMotion;
use super::hub::BladeRootLoads;
use crate::aero::SectionLoads;
use crate::beam::assembly;
use crate::beam::element::node_dof;

impl ModalBlade {
    /// One station's share of the root loads (weighted, about the elastic root) with the
    /// section loads `aero` at fields `x` and rates `x_t`, but for the inertia of the elastic
    /// accelerations ([`Self::station_acceleration_root_loads`]): (loads, the aerodynamic part).
    /// `pitch` and `pitch_psipsi` are the rigid pitch and its second azimuth derivative
    /// ([`super::blade::PitchControls::at`]); the rotor turns at `motion.spin` in space and
    /// the hub's motion adds its acceleration ([`HubMotion::acceleration_at`]).
    pub(super) fn station_root_loads(
        &self,
        st: &Station,
        motion: &HubMotion,
        (pitch, pitch_psipsi): (f64, f64),
        aero: &SectionLoads,
        x: &KineticFields,
        x_t: &KineticFields,
    ) -> (BladeRootLoads, BladeRootLoads) {
        let omega = motion.spin;
        let section = st.section(&self.beam);
        let m = section.inertia.mass_per_length;
        let radius = st.radius() + x.axial;
        let a = Vector3::new(-2.0 * omega * x_t.lag - omega * omega * radius, 2.0 * omega * x_t.axial - omega * omega * x.lag, 0.0) + motion.acceleration_at(st.radius());
        let p = aero.force - m * a;
        let theta = self.beam.rigid_pitch(st.radius(), pitch) + x.twist;
        let (km1, km2) = (section.inertia.km1, section.inertia.km2);
        let pitch_acceleration = self.beam.control_share(st.radius()) * pitch_psipsi;
        let pitch_inertia = m * (km1 * km1 + km2 * km2) * motion.azimuth_rate * motion.azimuth_rate * pitch_acceleration;
        let torsion = aero.moment - pitch_inertia - m * omega * omega * (km2 * km2 - km1 * km1) * theta.sin() * theta.cos();
        let arm = self.arm(st, x);
        let w = st.weight();
        let total = BladeRootLoads { force: w * p, moment: w * (arm.cross(&p) + Vector3::new(torsion, 0.0, 0.0)) };
        let aerodynamic = BladeRootLoads { force: w * aero.force, moment: w * (arm.cross(&aero.force) + Vector3::new(aero.moment, 0.0, 0.0)) };
        (total, aerodynamic)
    }

    /// One station's share of the root loads from the inertia of the elastic accelerations
    /// `x_tt` (weighted, about the elastic root, fields `x`).
    pub(super) fn station_acceleration_root_loads(&self, st: &Station, x: &KineticFields, x_tt: &KineticFields) -> BladeRootLoads {
        let section = st.section(&self.beam);
        let m = section.inertia.mass_per_length;
        let (km1, km2) = (section.inertia.km1, section.inertia.km2);
        let p = -m * Vector3::new(x_tt.axial, x_tt.lag, x_tt.flap);
        let torsion = -m * (km1 * km1 + km2 * km2) * x_tt.twist;
        BladeRootLoads { force: st.weight() * p, moment: st.weight() * (self.arm(st, x).cross(&p) + Vector3::new(torsion, 0.0, 0.0)) }
    }

    /// The torsion moment (N m, + nose up, about the blade's x axis) that the blade outboard of
    /// the pitch bearing puts on the bearing at azimuth `psi`, with displacements `q`, rates
    /// `q_t` and accelerations `q_tt` on all global DOFs: the outboard stations' share of the
    /// root loads moved from the elastic root to the bearing's deflected position,
    /// `M_x - (v_b F_z - w_b F_y)`. With the bearing at the elastic root it is the root torsion
    /// moment.
    pub fn pitch_bearing_moment(&self, op: &Operating, psi: f64, (q, q_t, q_tt): (&[f64], &[f64], &[f64])) -> f64 {
        let stations = self.station_states_of(q, q_t);
        let airloads = self.airloads(op, psi, &stations, &mut self.periodic_correction(psi));
        let (pitch, _, pitch_psipsi) = op.controls.at(psi);
        let motion = HubMotion::steady(self.beam.omega);
        let outboard = self.stations().iter().zip(&stations).zip(&airloads).filter(|((st, _), _)| self.beam.control_share(st.radius()) == 1.0);
        let loads = outboard.fold(BladeRootLoads::default(), |sum, ((st, s), air)| {
            let (rest, _) = self.station_root_loads(st, &motion, (pitch, pitch_psipsi), &air.loads, &s.x, &s.x_t);
            sum + rest + self.station_acceleration_root_loads(st, &s.x, &st.values(q_tt))
        });
        let node = ((self.beam.pitch_bearing - self.beam.hub_length) / self.beam.element_length()).round() as usize;
        let at = |dof| q[assembly::node_index(node, dof)];
        let (v, w) = (at(node_dof::V), at(node_dof::W));
        loads.moment.x - (v * loads.force.z - w * loads.force.y)
    }

    /// The deformed position of a station with fields `x` relative to the elastic root.
    fn arm(&self, st: &Station, x: &KineticFields) -> Vector3<f64> {
        Vector3::new(st.radius() + x.axial - self.beam.hub_length, x.lag, x.flap)
    }
}
