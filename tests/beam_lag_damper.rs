//! A linear lag damper at the blade root: the rigid lag mode of an articulated blade against its
//! closed form in vacuum, the root moment the damper carries by force summation, the damper's
//! share of the hover lag damping through the trim and the rotor's Floquet analysis, a marched
//! free lag decay against the Floquet rate, and the case checks of the damper's key.

use std::f64::consts::TAU;
use std::sync::OnceLock;

use faer::Mat;
use faer::linalg::solvers::Solve;
use flexrotor::aero::{Airfoil, PolynomialAirfoil, SectionParameters};
use flexrotor::beam::assembly::node_index;
use flexrotor::beam::element::node_dof;
use flexrotor::beam::{BeamError, BeamModel, ModeLabel, RootCondition};
use flexrotor::case::Case;
use flexrotor::loads::periodic::BladeState;
use flexrotor::response::fet::{FetOptions, SecondOrderSystem, solve_periodic};
use flexrotor::rotor::blade::{InflowField, ModalBlade, Operating, PitchControls};
use flexrotor::rotor::{REFERENCE_LOADING, RotorModel};
use flexrotor::sim::{InflowModel, Rotor, SimOptions};
use flexrotor::stability::blade::{BladeModeStability, blade_stability};
use flexrotor::stability::floquet::FloquetOptions;
use flexrotor::stability::linear::LinearizedBlade;
use flexrotor::stability::rotor::{self, RotorOptions, RotorStability};
use flexrotor::trim::coupled::{TrimProblem, TrimSolution, TunnelTarget, WindTunnel};
use flexrotor::trim::solver::NewtonOptions;

/// The lag damper of the damped cases (N m s/rad): about a fifth of critical on their rigid
/// lag mode.
const DAMPER: f64 = 1000.0;
/// Blade modes kept: the rigid lag and the first flap mode.
const MODES: usize = 2;

/// A stiff uniform blade (isotropic section, small radii of gyration) on a lag hinge at 10% of
/// the radius with the lag damper `lag_damper`, flap and torsion clamped, four blades: its
/// elastic modes (flap 1 near 19/rev, lag 2 near 270/rev) lie far from the rigid lag mode near
/// 0.4/rev.
fn case(lag_damper: f64) -> Case {
    let text = format!(
        r#"
name = "damped_lag"
description = "stiff uniform blade on a lag hinge with a lag damper"

[sections.stiff]
type = "isotropic"
ea = 1e10
ga_y = 1e10
ga_z = 1e10
gj = 1e5
ei_flap = 1e8
ei_lag = 1e9
inertia = {{ mass_per_length = 5.0, km1 = 0.001, km2 = 0.001 }}

[blade]
radius = 5.0
hub_length = 0.5
omega = 40.0
elements = 4
section = "stiff"
root = {{ type = "hinged", lag_hinge = true, lag_damper = {lag_damper:?} }}

[rotor]
blades = 4
chord = 0.4
root_cutout = 0.15
airfoil = {{ c0 = 0.0, c1 = 5.73, d0 = 0.0095, d1 = 0.0, d2 = 0.2 }}
"#
    );
    Case::from_toml(&text, "damped_lag.toml").unwrap()
}

/// The rigid lag mode of a blade on a lag hinge at offset `e` without a spring (Johnson,
/// *Helicopter Theory*, 1980, sec. 9.3):
/// `I zeta'' + C zeta' + Omega^2 e S zeta = 0` with `S = int m (r - e) dr` and
/// `I = int m (r - e)^2 dr` about the hinge, so `nu^2 = e S / I` per rev, the damping ratio
/// `zeta = C / (2 I omega_zeta)` and the decay rate `zeta omega_zeta = C / (2 I)`. The
/// integrals are exact for the element-wise constant mass of the model.
struct RigidLag {
    /// Undamped frequency per rev.
    nu: f64,
    /// Damping ratio.
    zeta: f64,
    /// Decay rate (1/s).
    decay: f64,
}

impl RigidLag {
    /// `(S, I)`: the first and second mass moments about the hinge (kg m, kg m^2), of a blade
    /// of uniform elements.
    fn moments(beam: &BeamModel) -> (f64, f64) {
        let l = beam.element_length();
        beam.sections.iter().enumerate().fold((0.0, 0.0), |(s, i), (e, sec)| {
            let (a, b) = (e as f64 * l, (e + 1) as f64 * l);
            let m = sec.at(0).inertia.mass_per_length;
            (s + m * (b * b - a * a) / 2.0, i + m * (b.powi(3) - a.powi(3)) / 3.0)
        })
    }

    fn of(beam: &BeamModel) -> Self {
        let (first, second) = Self::moments(beam);
        let c = beam.root.lag_damper();
        let nu = (beam.hub_length * first / second).sqrt();
        Self { nu, zeta: c / (2.0 * second * nu * beam.omega), decay: c / (2.0 * second) }
    }

    /// The damped frequency per rev, `nu sqrt(1 - zeta^2)`.
    fn damped_nu(&self) -> f64 {
        self.nu * (1.0 - self.zeta * self.zeta).sqrt()
    }
}

fn scientific(values: &[f64]) -> String {
    values.iter().map(|v| format!("{v:.2e}")).collect::<Vec<_>>().join(", ")
}

fn lag_1(modes: &[BladeModeStability]) -> &BladeModeStability {
    modes.iter().find(|m| m.label == ModeLabel::Lag && m.index == 1).expect("lag 1 identified")
}

/// The blade in vacuum: an airfoil without lift, drag or moment, no apparent mass; and its
/// flight condition, which the airless blade does not feel.
fn in_vacuum(beam: BeamModel) -> (ModalBlade, Operating) {
    let airless = PolynomialAirfoil { c0: 0.0, c1: 0.0, d0: 0.0, d1: 0.0, d2: 0.0, cm0: 0.0, cm1: 0.0 };
    let mut aero = SectionParameters::new(0.4, Airfoil::Polynomial(airless)).unwrap();
    aero.options.noncirculatory = false;
    let op = Operating { wind_azimuth: 0.0, mu: 0.0, inflow: InflowField::Uniform(0.0), controls: PitchControls::default() };
    (ModalBlade::new(beam, MODES, |_| aero.clone()).unwrap(), op)
}

/// Isolated-blade Floquet analysis in vacuum about the blade's own static equilibrium, whose
/// periodic response is rest.
fn vacuum_floquet(beam: BeamModel) -> (ModalBlade, BladeModeStability) {
    let (blade, op) = in_vacuum(beam);
    let response = solve_periodic(&blade.problem(&op), &FetOptions::default(), None).unwrap();
    let linear = LinearizedBlade::new(&blade, &op, &response, 8).unwrap();
    let (_, modes) = blade_stability(&linear, &FloquetOptions::default()).unwrap();
    let lag = lag_1(&modes).clone();
    (blade, lag)
}

/// In vacuum the stiff blade's lag mode is the rigid one of the closed form: its normal-mode
/// frequency is `nu`, and with the damper its Floquet exponent is
/// `-zeta omega_zeta +- i omega_zeta sqrt(1 - zeta^2)` (Johnson 1980, sec. 9.3).
#[test]
fn rigid_lag_mode_of_a_damped_hinge_matches_the_closed_form() {
    let beam = BeamModel::from_case(&case(DAMPER)).unwrap();
    let exact = RigidLag::of(&beam);
    let (blade, lag) = vacuum_floquet(beam);
    let normal = blade.modes.modes.iter().find(|m| m.label == ModeLabel::Lag && m.index == 1).unwrap().omega / blade.beam.omega;
    let errors = [normal / exact.nu - 1.0, lag.frequency_per_rev / exact.damped_nu() - 1.0, lag.decay_rate / exact.decay - 1.0, lag.damping_ratio / exact.zeta - 1.0];
    eprintln!(
        "nu {normal:.6} vs {:.6}; damped {:.6} vs {:.6} per rev; decay {:.5} vs {:.5} 1/s; zeta {:.5} vs {:.5}; relative errors {}",
        exact.nu,
        lag.frequency_per_rev,
        exact.damped_nu(),
        lag.decay_rate,
        exact.decay,
        lag.damping_ratio,
        exact.zeta,
        scientific(&errors)
    );
    assert!(errors.iter().all(|e| e.abs() < 1e-4), "relative errors {errors:?}");
}

/// The physical state (all global DOFs) of modal coordinates `eta` and rates `eta_t` (1/s),
/// accelerations from the modal equations of motion at azimuth 0.
fn state_of(blade: &ModalBlade, op: &Operating, eta: &[f64], eta_t: &[f64]) -> BladeState {
    let omega = blade.beam.omega;
    let eta_psi: Vec<f64> = eta_t.iter().map(|v| v / omega).collect();
    let problem = blade.problem(op);
    let mut force = vec![0.0; eta.len()];
    problem.force(0.0, eta, &eta_psi, &mut force);
    let rhs = Mat::from_fn(eta.len(), 1, |i, _| -force[i]);
    let eta_psipsi = problem.mass().partial_piv_lu().solve(&rhs);
    let eta_tt: Vec<f64> = (0..eta.len()).map(|i| omega * omega * eta_psipsi[(i, 0)]).collect();
    let modal = |v: &[f64]| {
        let mut q = vec![0.0; blade.equilibrium.len()];
        blade.add_modal(&mut q, v, 1.0);
        q
    };
    BladeState { q: blade.state(eta), q_t: modal(eta_t), q_tt: modal(&eta_tt) }
}

/// At a damped hinge the root lag moment by force summation (the blade's inertia and air
/// loads about the hinge, d'Alembert) is the one the hinge carries, the damper's `C d(v_b')/dt`:
/// in vacuum, passing the undeflected position at a lag rate, the inertia moment of the damped
/// deceleration is `C d(v_b')/dt`; at rest at a lag angle the inertia and centrifugal moments
/// cancel. (A state with both a lag angle and a lag rate also carries the foreshortening's
/// Coriolis moment, which the force summation leaves out: docs/response.md.)
#[test]
fn root_lag_moment_by_force_summation_is_the_damper_moment() {
    let (blade, op) = in_vacuum(BeamModel::from_case(&case(DAMPER)).unwrap());
    let lag = blade.modes.modes.iter().position(|m| m.label == ModeLabel::Lag && m.index == 1).unwrap();
    let hinge = node_index(0, node_dof::V_SLOPE);
    let slope = blade.modes.modes[lag].shape[hinge];
    let along_lag = |angle: f64| (0..MODES).map(|k| if k == lag { angle / slope } else { 0.0 }).collect::<Vec<f64>>();
    let beam = &blade.beam;
    let centrifugal = beam.omega.powi(2) * beam.hub_length * RigidLag::moments(beam).0;
    let (angle, rate) = (0.01, 0.4);
    let moving = state_of(&blade, &op, &along_lag(0.0), &along_lag(rate));
    let damper = beam.root.lag_damper() * moving.q_t[hinge];
    let summed = blade.root_loads(&op, &moving, 0.0).moment.z;
    let resting = state_of(&blade, &op, &along_lag(angle), &along_lag(0.0));
    let at_rest = blade.root_loads(&op, &resting, 0.0).moment.z;
    let errors = [summed / damper - 1.0, at_rest / (centrifugal * angle)];
    eprintln!(
        "root lag moment {summed:.5} vs damper {damper:.5} N m at {rate} rad/s; {at_rest:.2e} N m at rest at {angle} rad against the centrifugal {:.2} N m; relative errors {}",
        centrifugal * angle,
        scientific(&errors)
    );
    assert!(errors.iter().all(|e| e.abs() < 1e-4), "relative errors {errors:?}");
}

/// The damped and the undamped rotor trimmed in hover at the reference blade loading
/// (`C_T / sigma = 0.07`, zero first-harmonic flapping: no cyclic), sea level, once per test
/// binary.
fn hover(lag_damper: f64) -> &'static (TrimProblem, TrimSolution) {
    static TRIMS: OnceLock<Vec<(f64, (TrimProblem, TrimSolution))>> = OnceLock::new();
    let all = TRIMS.get_or_init(|| {
        [0.0, DAMPER]
            .into_iter()
            .map(|c| {
                let problem = TrimProblem::new(RotorModel::from_case(&case(c), 1.225, MODES).unwrap(), 0.0).unwrap();
                let tunnel = WindTunnel { alpha_s: 0.0, thrust_coefficient: REFERENCE_LOADING * problem.rotor().solidity(), target: TunnelTarget::Flapping };
                let trim = problem.solve_wind_tunnel(&tunnel, &NewtonOptions { tolerance: 1e-9, ..NewtonOptions::default() }).unwrap();
                (c, (problem, trim))
            })
            .collect()
    });
    &all.iter().find(|(c, _)| *c == lag_damper).expect("a trimmed damper").1
}

/// Through the hover trim and the rotor's Floquet analysis in multiblade coordinates
/// (`flexrotor stability`): the damper adds its closed-form decay rate `C / (2 I)` to the lag
/// modes' aerodynamic one (the damping forces of a one-degree-of-freedom lag mode add: Johnson
/// 1980, sec. 9.3); to 1e-4 on every multiblade lag mode with the blades alone, and to 2e-3 on
/// the regressive lag mode with the Pitt-Peters inflow coupled, whose coupling with the cyclic
/// inflow depends a little on the lag mode's frequency and damping.
#[test]
fn the_damper_adds_its_closed_form_decay_to_the_hover_lag_modes() {
    let exact = RigidLag::of(&hover(DAMPER).0.blade().beam).decay;
    let analyse = |c: f64, inflow_states: [bool; 3]| {
        let (problem, trim) = hover(c);
        rotor::analyse(problem.rotor(), trim, &RotorOptions { inflow_states, ..RotorOptions::default() }).unwrap()
    };
    let decay = |result: &RotorStability, label: &str| -result.find(label).unwrap_or_else(|| panic!("{label} identified: {:#?}", result.entries)).real;
    let blades_alone = ["collective lag 1", "regressive lag 1", "progressive lag 1", "differential lag 1"];
    for (inflow_states, labels, tolerance) in [([false; 3], &blades_alone[..], 1e-4), ([true; 3], &blades_alone[1..2], 2e-3)] {
        let (without, with) = (analyse(0.0, inflow_states), analyse(DAMPER, inflow_states));
        for label in labels {
            let (undamped, damped) = (decay(&without, label), decay(&with, label));
            let error = (damped - undamped) / exact - 1.0;
            eprintln!(
                "inflow states {inflow_states:?}, {label}: decay {undamped:.5} 1/s without, {damped:.5} 1/s with the damper: added {:.5} vs {exact:.5} 1/s, error {error:.2e}",
                damped - undamped
            );
            assert!(undamped > 0.0, "the undamped hover {label} mode is stable: {undamped}");
            assert!(error.abs() < tolerance, "{label}: added decay {} vs {exact} 1/s", damped - undamped);
        }
    }
}

/// The time march (`sim`, frozen inflow: the isolated blade's system) of the damped hover rotor
/// with blade 1's lag mode kicked: the lag deviation from an unkicked march decays at the
/// isolated-blade Floquet rate and oscillates at its frequency (one damped period between its
/// first two maxima).
#[test]
fn marched_lag_disturbance_decays_at_the_floquet_rate() {
    let (problem, trim) = hover(DAMPER);
    let blade = problem.blade();
    let linear = LinearizedBlade::new(blade, &trim.operating, &trim.response, 16).unwrap();
    let (_, modes) = blade_stability(&linear, &FloquetOptions { tolerance: 1e-10, ..FloquetOptions::default() }).unwrap();
    let floquet = lag_1(&modes).clone();
    let options = SimOptions { modes: MODES, inflow: InflowModel::Frozen, ..SimOptions::default() };
    let mut calm = Rotor::new(&case(DAMPER), &options).unwrap();
    calm.start_from_trim(trim).unwrap();
    let mut kicked = calm.clone();
    let n = blade.mode_count();
    let lag = blade.modes.modes.iter().position(|m| m.label == ModeLabel::Lag && m.index == 1).unwrap();
    let mut x = kicked.state().to_vec();
    x[n + lag] += 0.2;
    kicked.set_state(0.0, &x).unwrap();
    let omega = blade.beam.omega;
    let dt = options.azimuth_step / omega;
    let steps = (3.5 / floquet.frequency_per_rev * TAU / options.azimuth_step) as usize;
    let mut deviation = Vec::with_capacity(steps);
    for _ in 0..steps {
        deviation.push(kicked.modal_coordinates(0)[lag] - calm.modal_coordinates(0)[lag]);
        kicked.advance(dt).unwrap();
        calm.advance(dt).unwrap();
    }
    let maxima: Vec<(f64, f64)> = (1..steps - 1)
        .filter(|&k| deviation[k] > deviation[k - 1] && deviation[k] >= deviation[k + 1])
        .map(|k| {
            let (a, b, c) = (deviation[k - 1], deviation[k], deviation[k + 1]);
            let shift = 0.5 * (a - c) / (a - 2.0 * b + c);
            ((k as f64 + shift) * dt, b - 0.25 * (a - c) * shift)
        })
        .collect();
    let ((t1, a1), (t2, a2)) = (maxima[0], maxima[1]);
    let (decay, frequency) = ((a1 / a2).ln() / (t2 - t1), TAU / (t2 - t1) / omega);
    let errors = [decay / floquet.decay_rate - 1.0, frequency / floquet.frequency_per_rev - 1.0];
    eprintln!(
        "marched decay {decay:.5} vs Floquet {:.5} 1/s, frequency {frequency:.6} vs {:.6} per rev; relative errors {}",
        floquet.decay_rate,
        floquet.frequency_per_rev,
        scientific(&errors)
    );
    assert!(errors.iter().all(|e| e.abs() < 1e-4), "relative errors {errors:?}");
}

/// A negative or NaN lag damper, or one without a lag hinge, is refused naming the file, the
/// key and the value; so is a blade model built with such a damper.
#[test]
fn a_negative_nan_or_hingeless_lag_damper_is_refused() {
    let base = "name = \"x\"\ndescription = \"x\"\n[sections.s]\ntype = \"isotropic\"\nea = 1e8\nga_y = 1e7\nga_z = 1e7\ngj = 1e4\nei_flap = 1e4\nei_lag = 1e5\ninertia = { mass_per_length = 5.0, km1 = 0.01, km2 = 0.02 }\n[blade]\nradius = 5.0\nhub_length = 0.2\nomega = 40.0\nelements = 4\nsection = \"s\"\n";
    for (root, want) in [
        ("{ type = \"hinged\", lag_hinge = true, lag_damper = -5.0 }", "damper.toml: `blade.root.lag_damper` = -5: must be zero or positive and finite"),
        ("{ type = \"hinged\", lag_hinge = true, lag_damper = nan }", "damper.toml: `blade.root.lag_damper` = NaN: must be zero or positive and finite"),
        ("{ type = \"hinged\", flap_hinge = true, lag_damper = 100.0 }", "damper.toml: `blade.root.lag_damper` = 100: needs a lag hinge (`lag_hinge = true`)"),
    ] {
        let e = Case::from_toml(&format!("{base}root = {root}\n"), "damper.toml").unwrap_err().to_string();
        assert_eq!(e, want);
    }
    let mut model = BeamModel::from_case(&case(0.0)).unwrap();
    for (lag_hinge, lag_damper) in [(false, 100.0), (true, -1.0), (true, f64::NAN)] {
        model.root = RootCondition::Hinged { flap_hinge: true, lag_hinge, flap_spring: 0.0, lag_spring: 0.0, lag_damper };
        let e = model.validate().unwrap_err();
        assert!(matches!(&e, BeamError::InvalidModel { field, .. } if field == "root.lag_damper"), "{e}");
    }
}
