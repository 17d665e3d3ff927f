//! One point of a sweep: the coupled propulsive trim of the point's case and, if asked, the
//! stability about it, reduced to the output columns of [`OUTPUTS`].

use crate::loads::harmonics::harmonic;
use crate::stability::floquet::FloquetOptions;
use crate::stability::rotor::{self, RotorOptions};
use crate::trim::coupled::{TrimProblem, TrimSolution};
use crate::trim::solver::NewtonOptions;

use super::parquet::ColumnType;
use super::spec::{Analysis, Sweep};
use super::{Cell, Row, SweepError};

/// Every output a point can keep, in column order (units in the names: deg, kW, N, N m, 1/s,
/// Hz). Hub loads are the N/rev amplitudes (N blades) in the hub frame H; the stability
/// columns are the named modes' entries of the stability table.
pub const OUTPUTS: [&str; 27] = [
    "trim_iterations",
    "theta_75_deg",
    "theta_1c_deg",
    "theta_1s_deg",
    "theta_tail_deg",
    "alpha_s_deg",
    "phi_s_deg",
    "induced_inflow",
    "thrust_ct_sigma",
    "power_main_kw",
    "power_tail_kw",
    "hub_np_fx_n",
    "hub_np_fy_n",
    "hub_np_fz_n",
    "hub_np_mx_nm",
    "hub_np_my_nm",
    "hub_np_mz_nm",
    "flap1_decay_per_s",
    "flap1_frequency_hz",
    "flap1_damping_ratio",
    "lag1_decay_per_s",
    "lag1_frequency_hz",
    "lag1_damping_ratio",
    "torsion1_decay_per_s",
    "torsion1_frequency_hz",
    "torsion1_damping_ratio",
    "stability_modes",
];

/// The type of output column `name`: the iteration count an integer, the stability table's
/// labels text, every other output a number.
pub fn output_type(name: &str) -> ColumnType {
    match name {
        "trim_iterations" => ColumnType::Integer,
        "stability_modes" => ColumnType::Text,
        _ => ColumnType::Number,
    }
}

/// Modes whose stability entries become columns, by their table label: the regressive flap and
/// lag modes (the paper's Figs. 7 and 10 plot the regressive lag) and the collective torsion.
const KEY_MODES: [(&str, &str); 3] = [("regressive flap 1", "flap1"), ("regressive lag 1", "lag1"), ("collective torsion 1", "torsion1")];

/// Azimuths at which the hub loads are sampled for their harmonics.
const HUB_SAMPLES: usize = 48;

/// One entry of a stability table about the trim.
#[derive(Clone, Debug, PartialEq)]
pub struct StabilityEntry {
    /// The mode, e.g. `lag 1`.
    pub label: String,
    /// Decay rate (1/s; positive is stable).
    pub decay_rate: f64,
    /// Frequency (Hz).
    pub frequency_hz: f64,
    /// Damping ratio (positive is stable).
    pub damping_ratio: f64,
}

/// The stability table about a trim: the whole-rotor Floquet analysis in multiblade
/// coordinates with dynamic inflow (`stability::rotor`), fixed-frame frequencies.
pub fn stability_table(problem: &TrimProblem, trim: &TrimSolution, tolerance: f64) -> Result<Vec<StabilityEntry>, String> {
    let defaults = RotorOptions::default();
    let options = RotorOptions { floquet: FloquetOptions { tolerance, ..defaults.floquet }, ..defaults };
    let stability = rotor::analyse(problem, trim, &options).map_err(|e| format!("stability: {e}"))?;
    Ok(stability
        .entries
        .iter()
        .map(|e| StabilityEntry { label: e.label.clone(), decay_rate: -e.real, frequency_hz: e.frequency_hz, damping_ratio: e.damping_ratio })
        .collect())
}

/// Runs point `k` of the sweep: its row, with the error of a failed point in it. A panic in
/// the analysis (a defect, not an input error) also fails only its point, with its message.
pub fn run(sweep: &Sweep, k: usize) -> Row {
    let mut outputs = vec![Cell::Empty; OUTPUTS.len()];
    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| analyse(sweep, k, &mut outputs)));
    let error = match result {
        Ok(done) => done.err().map(|e| e.to_string()),
        Err(panic) => Some(format!("the analysis panicked: {}", panic.downcast_ref::<String>().map(String::as_str).or(panic.downcast_ref::<&str>().copied()).unwrap_or("(no message)"))),
    };
    row(sweep, k, error, &outputs)
}

/// The row of point `k` failed outside its analysis (a worker process that died, say).
pub fn failed_row(sweep: &Sweep, k: usize, message: &str) -> Row {
    row(sweep, k, Some(message.to_string()), &vec![Cell::Empty; OUTPUTS.len()])
}

/// The row of point `k` from all its outputs (in [`OUTPUTS`] order) and its error, if any.
fn row(sweep: &Sweep, k: usize, error: Option<String>, outputs: &[Cell]) -> Row {
    let mut cells = vec![Cell::Integer(k as i64)];
    cells.extend(sweep.inputs(k));
    cells.push(Cell::Text(if error.is_some() { "failed" } else { "converged" }.into()));
    cells.push(error.map_or(Cell::Empty, Cell::Text));
    cells.extend(sweep.outputs.iter().map(|name| OUTPUTS.iter().position(|o| o == name).map_or(Cell::Empty, |i| outputs[i].clone())));
    Row(cells)
}

/// Fills `outputs` (in [`OUTPUTS`] order) as far as the analyses get.
fn analyse(sweep: &Sweep, k: usize, outputs: &mut [Cell]) -> Result<(), SweepError> {
    let point = sweep.setup(k)?;
    let a = &sweep.analysis;
    let (problem, trim) = trim(&point.case, point.flight.mu, point.flight.density, a).map_err(SweepError::Point)?;
    let trim_columns = trim_outputs(&problem, &trim);
    for (cell, value) in outputs.iter_mut().zip(trim_columns) {
        *cell = value;
    }
    if !a.stability {
        return Ok(());
    }
    let table = stability_table(&problem, &trim, a.floquet_tolerance).map_err(SweepError::Point)?;
    let first = OUTPUTS.iter().position(|o| *o == "flap1_decay_per_s").unwrap_or(0);
    for (j, (label, _)) in KEY_MODES.iter().enumerate() {
        if let Some(e) = table.iter().find(|e| e.label == *label) {
            for (offset, v) in [e.decay_rate, e.frequency_hz, e.damping_ratio].into_iter().enumerate() {
                outputs[first + 3 * j + offset] = Cell::Number(v);
            }
        }
    }
    outputs[OUTPUTS.len() - 1] = Cell::Text(table.iter().map(|e| e.label.as_str()).collect::<Vec<_>>().join("; "));
    Ok(())
}

fn trim(case: &crate::case::Case, mu: f64, density: f64, a: &Analysis) -> Result<(TrimProblem, TrimSolution), String> {
    let mut problem = TrimProblem::new(case, mu, density, a.modes).map_err(|e| e.to_string())?;
    problem.fet.elements = a.time_elements;
    problem.fet.order = a.time_order;
    let options = NewtonOptions { tolerance: a.trim_tolerance, max_iterations: a.trim_iterations, ..NewtonOptions::default() };
    let solution = problem.solve(&options).map_err(|e| e.to_string())?;
    Ok((problem, solution))
}

/// The trim columns of [`OUTPUTS`], from `trim_iterations` to `hub_np_mz_nm`.
fn trim_outputs(problem: &TrimProblem, s: &TrimSolution) -> Vec<Cell> {
    let c = &s.controls;
    let (radius, omega, density) = (problem.blade.beam.radius, problem.flight.omega, problem.flight.density);
    let sigma = problem.blades as f64 * problem.blade.aero.chord / (std::f64::consts::PI * radius);
    let thrust_scale = density * std::f64::consts::PI * radius * radius * (omega * radius).powi(2) * sigma;
    let mut cells = vec![Cell::Integer(s.history.len() as i64)];
    cells.extend([c.theta_75, c.theta_1c, c.theta_1s, c.theta_tail, c.alpha_s, c.phi_s].map(|v| Cell::Number(v.to_degrees())));
    cells.push(Cell::Number(s.induced_inflow));
    cells.push(Cell::Number(s.mean_hub_loads.force.z / thrust_scale));
    cells.push(Cell::Number(-s.mean_hub_loads.moment.z * omega / 1e3));
    cells.push(s.equilibrium.as_ref().map_or(Cell::Empty, |e| Cell::Number(e.tail_rotor.power / 1e3)));
    cells.extend(hub_harmonic_amplitudes(problem, s, problem.blades).map(Cell::Number));
    cells
}

/// Amplitudes of harmonic `n` of the six hub loads (N, N m; frame H).
fn hub_harmonic_amplitudes(problem: &TrimProblem, s: &TrimSolution, n: usize) -> [f64; 6] {
    let hub: Vec<_> = (0..HUB_SAMPLES).map(|k| s.blade.hub_loads(&s.operating, &s.response, problem.blades, std::f64::consts::TAU * k as f64 / HUB_SAMPLES as f64)).collect();
    std::array::from_fn(|i| {
        let series: Vec<f64> = hub.iter().map(|h| if i < 3 { h.force[i] } else { h.moment[i - 3] }).collect();
        let (a, b) = harmonic(&series, n);
        a.hypot(b)
    })
}
