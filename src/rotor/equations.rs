//! The blade equations, written once for every driver: the periodic solver
//! ([`crate::response::periodic`]), the marching rotor ([`crate::sim`]) and the linearization
//! ([`crate::stability::linear`]) evaluate [`ModalBlade::evaluate`] (or, for a state off the
//! modes, [`ModalBlade::airloads`] and [`ModalBlade::root_loads`]) and nothing else of the
//! blade's physics.
//!
//! One evaluation takes the parameters (the [`ModalBlade`]), the inputs ([`BladeInputs`]: flight
//! condition, azimuth, hub rate along the blade) and the state ([`ModalState`]: modal
//! coordinates and their time rates) to [`BladeOutputs`]: the modal structural and aerodynamic
//! forces, the generalized forces of the second-order system in azimuth
//! ([`BladeOutputs::generalized_forces`]), and the root loads by force summation with their
//! aerodynamic part (from which the aerodynamic hub contribution follows,
//! [`crate::rotor::hub::blade_contribution`]).
//!
//! Section kinematics (Johnson, *Helicopter Theory*, 1980, Sec. 5.2 and 5.12, small elastic
//! slopes): `U_T = Omega (x + u) + mu Omega R sin psi + v' U_r + v_t`, `U_P = lambda Omega R + w_t +
//! mu Omega R beta_p cos psi + w' U_r` with the air's radial velocity past the section
//! `U_r = mu Omega R cos psi + Omega v - u_t`, `U_R = mu Omega R cos psi`, pitch `theta_0 + phi`.
//! The section loads are the quasi-steady strip theory's ([`crate::aero::section`]) plus an
//! unsteady correction `[dF_y, dF_z, dM]` where one is given ([`Correction`]); the total force
//! acts in the deflected section, `F_x = -v' F_y - w' F_z` (the lift leans inboard with the flap
//! slope, the tilt of the thrust with the tip-path plane). The apparent-mass terms take the rigid
//! pitch acceleration and the rigid-body parts of U_T' and U_P'; the elastic accelerations they
//! would add (an added mass of about 2% of the blade's in flap) are left out.
//!
//! The hub's motion ([`HubMotion`], docs/sim.md, "Hub motion") enters through the blade's
//! speed in space (the structure's centrifugal and Coriolis forces, the sections' rotational
//! velocity) and the inertia load `-m a` of the acceleration the hub gives each station beyond
//! the steady spin ([`HubMotion::acceleration_at`]; the gyroscopic flap load `2 Omega p_b m r`
//! of the hub's pitch and roll rates among it).

use nalgebra::Vector3;

use super::blade::{KineticFields, ModalBlade, Operating, Station};
use super::hub::BladeRootLoads;
use crate::aero::section::quasi_steady_loads;
use crate::aero::{SectionInput, SectionLoads};

/// What a blade sees at one instant besides its own state.
#[derive(Clone, Copy, Debug)]
pub struct BladeInputs<'a> {
    /// The flight condition: free stream, inflow and pitch controls.
    pub op: &'a Operating,
    /// The blade's azimuth (rad).
    pub psi: f64,
    /// The hub's motion as the blade sees it.
    pub motion: HubMotion,
}

/// The hub's motion as one blade sees it (docs/sim.md, "Hub motion"), in the blade's axes
/// (precone left out): the rotor speed, the blade's speed in space and the hub's rates and
/// accelerations. [`HubMotion::steady`] is a hub fixed in space turning at a steady speed.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct HubMotion {
    /// The rotor speed relative to the hub, `dpsi/dt` (rad/s): the rate of the swashplate's
    /// cyclic pitch.
    pub azimuth_rate: f64,
    /// The blade's angular speed about the shaft in space, `Omega + r` (rad/s).
    pub spin: f64,
    /// Its time rate (rad/s^2).
    pub spin_rate: f64,
    /// The hub's angular velocity along the blade axis, `p cos psi + q sin psi` (rad/s).
    pub rate_along: f64,
    /// The out-of-plane acceleration per unit radius of the hub's angular acceleration,
    /// `p_dot sin psi - q_dot cos psi` (rad/s^2).
    pub tilt_acceleration: f64,
    /// The hub centre's acceleration in space along the blade's radial, lead and up axes
    /// (m/s^2).
    pub acceleration: [f64; 3],
}

impl HubMotion {
    /// A hub fixed in space, the rotor turning steadily at `omega` (rad/s).
    pub fn steady(omega: f64) -> Self {
        Self { azimuth_rate: omega, spin: omega, ..Self::default() }
    }

    /// Whether the hub's motion accelerates the blade beyond its steady spin.
    pub fn accelerates(&self) -> bool {
        self.spin_rate != 0.0 || self.rate_along != 0.0 || self.tilt_acceleration != 0.0 || self.acceleration != [0.0; 3]
    }

    /// The acceleration (m/s^2, blade axes) of the point at radius `x` (m) on the blade axis
    /// beyond that of a hub fixed in space turning steadily at [`Self::spin`]: the hub's own,
    /// the tangential `spin_rate x`, and out of plane the gyroscopic `2 spin rate_along x`
    /// with the hub's angular acceleration `tilt_acceleration x` (first order in the hub's
    /// rates; their products with the deflections left out).
    pub fn acceleration_at(&self, x: f64) -> Vector3<f64> {
        let [radial, lead, up] = self.acceleration;
        Vector3::new(radial, lead + self.spin_rate * x, up + x * (2.0 * self.spin * self.rate_along + self.tilt_acceleration))
    }
}

/// One blade's state in its modes.
#[derive(Clone, Copy, Debug)]
pub struct ModalState<'a> {
    /// Modal coordinates (unit-mass modes).
    pub eta: &'a [f64],
    /// Their time rates (1/s).
    pub eta_t: &'a [f64],
}

/// The kinematics of one station: its kinetic fields and their time rates.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StationState {
    /// The fields.
    pub x: KineticFields,
    /// Their time rates.
    pub x_t: KineticFields,
}

/// The aerodynamics of one station: the section loads (blade frame, per unit span, leaning
/// with the section) and the kinematic input they were computed from.
#[derive(Clone, Copy, Debug)]
pub struct StationAirloads {
    /// The section loads.
    pub loads: SectionLoads,
    /// The section kinematics.
    pub input: SectionInput,
}

/// An unsteady correction `[dF_y, dF_z, dM]` (blade frame, N/m, N m/m) of a station's
/// quasi-steady loads, given the station, its kinematic input and its quasi-steady loads; `None`
/// where there is none.
pub type Correction<'a> = dyn FnMut(&Station, &SectionInput, &SectionLoads) -> Option<[f64; 3]> + 'a;

/// Which parts of [`BladeOutputs`] an evaluation computes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Parts {
    /// The modal forces, structural and aerodynamic.
    Forces,
    /// The aerodynamic modal forces only (the structural ones are left zero).
    Aerodynamic,
    /// The modal forces and the root loads.
    ForcesAndRootLoads,
}

/// What one evaluation of the blade equations gives.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct BladeOutputs {
    /// `Phi^T (R(q; theta) + Omega G eta')` (N m per unit modal coordinate).
    pub structural: Vec<f64>,
    /// `Phi^T Q_aero` (N m per unit modal coordinate).
    pub aerodynamic: Vec<f64>,
    /// `Phi^T` of the inertia loads of the hub's motion (N m per unit modal coordinate; zero
    /// for a steady hub).
    pub hub_inertia: Vec<f64>,
    /// The modal rates per rev `eta' = eta_t / Omega` the structural forces were evaluated with (empty when only the aerodynamic forces are asked for).
    pub rates: Vec<f64>,
    /// Root loads (blade frame, at the elastic root) of the aerodynamic and inertia loads but
    /// for the inertia of the elastic accelerations ([`ModalBlade::acceleration_root_loads`]);
    /// zero unless asked for.
    pub root: BladeRootLoads,
    /// The aerodynamic part of [`Self::root`].
    pub aerodynamic_root: BladeRootLoads,
    /// The kinematics of every station the evaluation used.
    pub stations: Vec<StationState>,
}

impl BladeOutputs {
    /// The generalized forces of the second-order system in the azimuth of the reference
    /// speed Omega, `[Phi^T (R + Omega G eta') - Phi^T Q_aero - Phi^T Q_hub] / Omega^2`, for the
    /// blade `blade`: `(Phi^T M Phi) eta'' + f = 0`.
    pub fn generalized_forces(&self, blade: &ModalBlade, out: &mut [f64]) {
        let omega = blade.beam.omega;
        for (k, f) in out.iter_mut().enumerate() {
            *f = (self.structural[k] - self.aerodynamic[k] - self.hub_inertia[k]) / (omega * omega);
        }
    }
}

impl ModalBlade {
    /// The blade equations at one instant: the parts `parts` of [`BladeOutputs`] for inputs
    /// `inputs` and state `state`, the section loads corrected by `correction`, written into
    /// `out` (sized here).
    pub fn evaluate(&self, inputs: &BladeInputs, state: &ModalState, correction: &mut Correction, parts: Parts, out: &mut BladeOutputs) {
        let n = self.mode_count();
        let (pitch, _, pitch_psipsi) = inputs.op.controls.at(inputs.psi);
        out.structural.clear();
        out.structural.resize(n, 0.0);
        out.aerodynamic.clear();
        out.aerodynamic.resize(n, 0.0);
        out.hub_inertia.clear();
        out.hub_inertia.resize(n, 0.0);
        let motion = &inputs.motion;
        out.root = BladeRootLoads::default();
        out.aerodynamic_root = BladeRootLoads::default();
        out.stations.clear();
        out.rates.clear();
        if parts != Parts::Aerodynamic {
            let omega = self.beam.omega;
            out.rates.extend(state.eta_t.iter().map(|v| v / omega));
            self.structural_forces_into(pitch, state.eta, &out.rates, &mut out.structural, None);
            self.add_spin_change(motion.spin, pitch, state.eta, state.eta_t, &mut out.structural);
        }
        for st in self.stations() {
            let kinematics = self.station_state(st, state);
            let air = self.station_airloads(st, inputs.op, inputs.psi, motion, &kinematics, correction);
            st.add_modal_load(&KineticFields::load(&air.loads.force, air.loads.moment), st.weight(), &mut out.aerodynamic);
            if motion.accelerates() {
                let inertia = -st.section(&self.beam).inertia.mass_per_length * motion.acceleration_at(st.radius());
                st.add_modal_load(&KineticFields::load(&inertia, 0.0), st.weight(), &mut out.hub_inertia);
            }
            if parts == Parts::ForcesAndRootLoads {
                let (rest, aerodynamic) = self.station_root_loads(st, motion, (pitch, pitch_psipsi), &air.loads, &kinematics.x, &kinematics.x_t);
                out.root = out.root + rest;
                out.aerodynamic_root = out.aerodynamic_root + aerodynamic;
            }
            out.stations.push(kinematics);
        }
    }

    /// The kinematics of station `st` in modal state `state`.
    pub fn station_state(&self, st: &Station, state: &ModalState) -> StationState {
        StationState { x: st.modal_values(st.reference(), state.eta), x_t: st.modal_values(&KineticFields::default(), state.eta_t) }
    }

    /// The aerodynamics of every station for the station kinematics `states` (one per station,
    /// for a state that need not lie in the modes), corrected by `correction`.
    /// The hub is fixed in space and the rotor turns at the reference speed.
    pub fn airloads(&self, op: &Operating, psi: f64, states: &[StationState], correction: &mut Correction) -> Vec<StationAirloads> {
        let motion = HubMotion::steady(self.beam.omega);
        self.stations().iter().zip(states).map(|(st, s)| self.station_airloads(st, op, psi, &motion, s, correction)).collect()
    }

    /// The root loads (blade frame, at the elastic root) and their aerodynamic part, for station
    /// kinematics `states` and aerodynamics `airloads`, but for the inertia of the elastic
    /// accelerations ([`Self::acceleration_root_loads`]), the hub fixed in space and the rotor
    /// turning at the reference speed.
    pub fn root_loads_without_accelerations(&self, op: &Operating, psi: f64, states: &[StationState], airloads: &[StationAirloads]) -> (BladeRootLoads, BladeRootLoads) {
        let (pitch, _, pitch_psipsi) = op.controls.at(psi);
        let motion = HubMotion::steady(self.beam.omega);
        let (mut root, mut aerodynamic_root) = (BladeRootLoads::default(), BladeRootLoads::default());
        for ((st, s), air) in self.stations().iter().zip(states).zip(airloads) {
            let (rest, aerodynamic) = self.station_root_loads(st, &motion, (pitch, pitch_psipsi), &air.loads, &s.x, &s.x_t);
            root = root + rest;
            aerodynamic_root = aerodynamic_root + aerodynamic;
        }
        (root, aerodynamic_root)
    }

    /// The root loads of the inertia of the elastic accelerations `accelerations` (the fields'
    /// accelerations at each station, m/s^2 and rad/s^2) with station kinematics `states`
    /// (blade frame, at the elastic root).
    pub fn acceleration_root_loads(&self, states: &[StationState], accelerations: &[KineticFields]) -> BladeRootLoads {
        self.stations().iter().zip(states).zip(accelerations).fold(BladeRootLoads::default(), |root, ((st, s), a)| root + self.station_acceleration_root_loads(st, &s.x, a))
    }

    /// The kinematics of every station in modal state `state`.
    pub fn station_states(&self, state: &ModalState) -> Vec<StationState> {
        self.stations().iter().map(|st| self.station_state(st, state)).collect()
    }

    /// The kinematics of every station for displacements `q` and rates `q_t` on all global DOFs.
    pub fn station_states_of(&self, q: &[f64], q_t: &[f64]) -> Vec<StationState> {
        self.stations().iter().map(|st| StationState { x: st.values(q), x_t: st.values(q_t) }).collect()
    }

    /// The fields `Phi v` of the modal vector `v` (modal rates or accelerations) at every station.
    pub fn modal_fields(&self, v: &[f64]) -> Vec<KineticFields> {
        self.stations().iter().map(|st| st.modal_values(&KineticFields::default(), v)).collect()
    }

    /// The correction of the blade's own periodic airload table ([`Self::airload_correction`])
    /// at azimuth `psi`, none without one.
    pub fn periodic_correction(&self, psi: f64) -> impl FnMut(&Station, &SectionInput, &SectionLoads) -> Option<[f64; 3]> + '_ {
        move |st, _, _| self.airload_correction.as_ref().map(|c| c.at(st.index(), psi))
    }

    /// The aerodynamics of station `st` with kinematics `s` at azimuth `psi`, the hub moving
    /// as `motion`.
    fn station_airloads(&self, st: &Station, op: &Operating, psi: f64, motion: &HubMotion, s: &StationState, correction: &mut Correction) -> StationAirloads {
        let input = self.section_input(st, op, psi, motion, s);
        let mut loads = quasi_steady_loads(st.aero(), &input);
        if let Some([fy, fz, m]) = correction(st, &input, &loads) {
            loads.force.y += fy;
            loads.force.z += fz;
            loads.moment += m;
        }
        loads.force.x -= s.x.lag_slope * loads.force.y + s.x.flap_slope * loads.force.z;
        StationAirloads { loads, input }
    }

    /// The kinematic input of the strip theory at station `st` with kinematics `s`, the hub
    /// moving as `motion`. The free stream and the inflow are by the reference tip speed
    /// ([`Operating`]); the section turns at the blade's speed in space.
    fn section_input(&self, st: &Station, op: &Operating, psi: f64, motion: &HubMotion, s: &StationState) -> SectionInput {
        let (x, x_t) = (&s.x, &s.x_t);
        let radius = self.beam.radius;
        let tip_speed = self.beam.omega * radius;
        let (omega, azimuth_rate) = (motion.spin, motion.azimuth_rate);
        let r = st.radius() / radius;
        // The blade's azimuth from the in-plane free stream's direction.
        let (sin_w, cos_w) = (psi - op.wind_azimuth).sin_cos();
        let slope = x.flap_slope + self.beam.precone;
        let (pitch, pitch_psi, pitch_psipsi) = op.controls.at(psi);
        let share = self.beam.control_share(st.radius());
        // The air's radial velocity past the section: the free stream's, and the section's own
        // (the lagged section sweeps radially through the air at -Omega v, plus u_t).
        let radial = op.mu * tip_speed * cos_w + omega * x.lag - x_t.axial;
        SectionInput {
            ut: omega * (st.radius() + x.axial) + op.mu * tip_speed * sin_w + x.lag_slope * radial + x_t.lag,
            up: op.inflow.at(r, psi) * tip_speed + x_t.flap + op.mu * tip_speed * cos_w * self.beam.precone + x.flap_slope * radial,
            ur: op.mu * tip_speed * cos_w,
            theta: self.beam.rigid_pitch(st.radius(), pitch) + x.twist,
            theta_dot: azimuth_rate * share * pitch_psi + x_t.twist,
            theta_ddot: azimuth_rate * azimuth_rate * share * pitch_psipsi,
            ut_dot: op.mu * tip_speed * omega * cos_w,
            up_dot: -op.mu * tip_speed * omega * sin_w * slope,
            r,
        }
    }
}
