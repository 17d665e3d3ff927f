//! `flexrotor trim <case> --mu MU`: the coupled propulsive trim with the elastic blade (or, with
//! `--wind-tunnel`, the isolated rotor at a given shaft tilt): controls and attitudes, power,
//! tip deflections, root and hub loads over one revolution. `--mu FIRST:LAST:STEP` sweeps the
//! advance ratio (progress on stderr; one entry per advance ratio). A trim that does not
//! converge is never printed as a result: its report (every iterate, what to change) goes to
//! stderr, or with `--json` its entry says `converged: false` with the Newton history, and the
//! exit status is 2 (docs/trim.md).

use std::collections::BTreeMap;
use std::path::Path;

use flexrotor::aero::AeroModel;
use flexrotor::case::Case;
use flexrotor::log::table::{CHANNELS, Channel, Group, Quantity, channels};
use flexrotor::response::airfoil_range::table_excursions;
use flexrotor::sweep::range::parse_values;
use flexrotor::trim::coupled::{TrimError, TrimProblem, TrimSolution, TunnelTarget, WindTunnel};
use flexrotor::trim::power::power_balance;
use flexrotor::trim::solver::NewtonOptions;
use serde::Serialize;

use super::figures::{self, BladeHistories, SAMPLES};
use super::{CommandResult, print_json};

/// What the wind-tunnel trim zeroes besides the thrust error (`--target`).
#[derive(Clone, Copy, clap::ValueEnum)]
enum Target {
    /// Tip flap 1c and 1s.
    Flapping,
    /// Mean hub roll and pitch moments.
    HubMoments,
}

/// Arguments of `flexrotor trim`.
#[derive(clap::Args)]
pub struct TrimArgs {
    /// A built-in rotor case (see `flexrotor cases`) or a case file.
    case: String,
    /// Advance ratio V / (Omega R), a list `0.1,0.2`, or a sweep `START:STOP:STEP` such as 0:0.35:0.05
    /// (bounded in length: `flexrotor::sweep::range`).
    #[arg(long, default_value = "0.35")]
    mu: String,
    /// Thrust coefficient over solidity: sets the weight (free flight) or the thrust target
    /// (wind tunnel) instead of the case's weight.
    #[arg(long)]
    ct_sigma: Option<f64>,
    /// Section aerodynamics of the blade response.
    #[arg(long, value_enum, default_value_t = AeroModel::QuasiSteady)]
    aero: AeroModel,
    /// Wind-tunnel trim of the isolated rotor at the shaft tilt `--alpha-s` instead of the
    /// free-flight propulsive trim.
    #[arg(long)]
    wind_tunnel: bool,
    /// Wind-tunnel shaft tilt (deg, + forward).
    #[arg(long, allow_hyphen_values = true, requires = "wind_tunnel")]
    alpha_s: Option<f64>,
    /// Wind-tunnel targets besides the thrust.
    #[arg(long, value_enum, default_value_t = Target::Flapping, requires = "wind_tunnel")]
    target: Target,
    /// Air density (kg/m^3); sea level by default.
    #[arg(long, default_value_t = 1.225)]
    density: f64,
    /// Number of blade modes.
    #[arg(long, default_value_t = 8)]
    modes: usize,
    /// Write one JSON document to stdout (an array for a sweep).
    #[arg(long)]
    json: bool,
    /// Write SVG plots of the tip deflections, root loads (the paper's Figs. 3-5 form) and 4/rev
    /// hub loads (Fig. 6 form) of every trim into this folder.
    #[arg(long)]
    plots: Option<std::path::PathBuf>,
    #[command(flatten)]
    analysis: super::AnalysisArg,
}

/// One advance ratio's result.
#[derive(Serialize)]
struct Entry {
    case: String,
    mu: f64,
    trim: &'static str,
    aero: &'static str,
    converged: bool,
    /// Newton iterations (of the last trim of a delta-airloads iteration), under the channel
    /// table's name (its `Quantity::TrimIterations`), also for a failed trim.
    #[serde(rename = "trim.iterations")]
    iterations: usize,
    /// Why a trim failed.
    #[serde(skip_serializing_if = "Option::is_none")]
    error: Option<String>,
    /// Residuals at the solution, or at the last iterate of a failed trim.
    residuals: BTreeMap<String, f64>,
    /// Largest residual of every Newton iterate.
    residual_history: Vec<f64>,
    /// Every Newton iterate of a failed trim: residual norm, step, residual per equation.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    newton_history: Vec<HistoryRow>,
    /// Where the trimmed rotor's stations leave their airfoil tables.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    warnings: Vec<String>,
    #[serde(flatten)]
    solution: Option<Trimmed>,
}

/// One Newton iterate of a failed trim.
#[derive(Serialize)]
struct HistoryRow {
    residual_norm: f64,
    /// Fraction of the Newton step taken (0 at the start).
    step_fraction: f64,
    /// Norm of the change of the unknowns (rad and inflow ratio).
    step_norm: f64,
    residuals: BTreeMap<String, f64>,
}

/// What a converged trim reports.
#[derive(Serialize)]
struct Trimmed {
    rotor_solutions: usize,
    airload_changes: Vec<f64>,
    /// The trim results but the iteration count under the channel table's names and units
    /// (`trim.theta0`, ..., rad; `trim.ct_sigma`, `trim.lambda0`, `trim.power` and
    /// `trim.power_tail` in W; the wind tunnel has no tail rotor or lateral tilt).
    #[serde(flatten)]
    results: BTreeMap<&'static str, f64>,
    /// The parts of the main rotor's power balance (W; its total is `trim.power`).
    power_w: BTreeMap<&'static str, f64>,
    hub_steady: [f64; 6],
    /// 4/rev amplitudes of the hub loads (N, N m).
    hub_4_per_rev: [f64; 6],
    /// Time histories over one revolution, `SAMPLES` points from psi = 0: the channel
    /// table's `azimuth`, `hub.*` and `blade1.*` (names, units and signs of the FMU and the
    /// log), and `root.*` (the blade root loads, blade frame, N and N m).
    #[serde(flatten)]
    histories: BTreeMap<String, Vec<f64>>,
}

/// Trims the rotor at each advance ratio and reports.
pub fn run(args: &TrimArgs) -> CommandResult {
    let case = args.analysis.case(&args.case)?;
    let mus = parse_values("--mu", &args.mu)?;
    let sweep = mus.len() > 1;
    let mut entries = Vec::new();
    let mut previous: Option<Vec<f64>> = None;
    for (k, &mu) in mus.iter().enumerate() {
        let clock = std::time::Instant::now();
        eprint!("[{}/{}] trimming {} at mu = {mu:.3} ... ", k + 1, mus.len(), case.name);
        let problem = problem(args, &case, mu)?;
        let result = solve(args, &problem, previous.as_deref());
        let entry = match result {
            Ok(s) => {
                eprintln!("converged in {} iterations ({:.1} s)", s.history.len(), clock.elapsed().as_secs_f64());
                previous = (!args.wind_tunnel).then(|| free_flight_unknowns(&s));
                if let Some(dir) = &args.plots {
                    plot(dir, &case.name, mu, &BladeHistories::new(&case.name, &problem, &s))?;
                }
                converged(args, &case, mu, &problem, &s)
            }
            Err(e @ TrimError::NotConverged { .. }) => {
                eprintln!("FAILED ({:.1} s)", clock.elapsed().as_secs_f64());
                previous = None;
                failed(args, &case, mu, e)
            }
            Err(e) => {
                eprintln!("FAILED ({:.1} s)", clock.elapsed().as_secs_f64());
                if !sweep {
                    return Err(e.into());
                }
                previous = None;
                failed(args, &case, mu, e)
            }
        };
        entries.push(entry);
    }
    if args.json {
        if sweep { print_json(&entries)? } else { print_json(&entries[0])? }
    } else {
        entries.iter().for_each(print_text);
    }
    let failures = entries.iter().filter(|e| !e.converged).count();
    if failures > 0 {
        return Err(format!("{failures} of {} trims did not converge", entries.len()).into());
    }
    Ok(())
}

fn problem(args: &TrimArgs, case: &Case, mu: f64) -> Result<TrimProblem, TrimError> {
    let mut problem = TrimProblem::from_case(case, mu, args.density, args.modes)?;
    problem.set_aero(args.aero)?;
    if let (Some(ct_sigma), false) = (args.ct_sigma, args.wind_tunnel) {
        problem.set_thrust_over_solidity(ct_sigma)?;
    }
    Ok(problem)
}

fn solve(args: &TrimArgs, problem: &TrimProblem, previous: Option<&[f64]>) -> Result<TrimSolution, TrimError> {
    let options = NewtonOptions::tools();
    if args.wind_tunnel {
        let alpha_s = args.alpha_s.ok_or_else(|| TrimError::Case { case: "--wind-tunnel".into(), reason: "give the shaft tilt with --alpha-s DEG".into() })?;
        let thrust_coefficient = match (args.ct_sigma, problem.vehicle()) {
            (Some(ct_sigma), _) => ct_sigma * problem.rotor().solidity(),
            (None, Some(vehicle)) => vehicle.weight / problem.rotor().thrust_scale(),
            (None, None) => return Err(TrimError::Case { case: "--wind-tunnel".into(), reason: "the case has no [vehicle] weight: give the thrust with --ct-sigma".into() }),
        };
        let target = match args.target {
            Target::Flapping => TunnelTarget::Flapping,
            Target::HubMoments => TunnelTarget::HubMoments,
        };
        return problem.solve_wind_tunnel(&WindTunnel { alpha_s: alpha_s.to_radians(), thrust_coefficient, target }, &options);
    }
    // A sweep continues from the previous advance ratio's trim; should that fail, from the
    // momentum-theory start.
    match previous {
        Some(start) => problem.solve_from(start, &options).or_else(|_| problem.solve(&options)),
        None => problem.solve(&options),
    }
}

/// The seven free-flight unknowns of a trim.
fn free_flight_unknowns(s: &TrimSolution) -> Vec<f64> {
    let mut x = s.controls.to_array().to_vec();
    x.push(s.induced_inflow);
    x
}

fn names(args: &TrimArgs) -> (&'static str, &'static str) {
    let trim = if args.wind_tunnel { "wind tunnel" } else { "free flight" };
    (trim, args.aero.name())
}

fn failed(args: &TrimArgs, case: &Case, mu: f64, e: TrimError) -> Entry {
    let (trim, aero) = names(args);
    let named = |equations: &[&str], r: &[f64]| equations.iter().map(|n| n.to_string()).zip(r.iter().copied()).collect::<BTreeMap<_, _>>();
    let (residuals, residual_history, newton_history) = match &e {
        TrimError::NotConverged { equations, history, .. } => (
            history.last().map(|h| named(equations, &h.residuals)).unwrap_or_default(),
            history.iter().map(|h| largest(&h.residuals)).collect(),
            history
                .iter()
                .map(|h| HistoryRow { residual_norm: h.residual_norm(), step_fraction: h.step_fraction, step_norm: h.step_norm, residuals: named(equations, &h.residuals) })
                .collect(),
        ),
        _ => (BTreeMap::new(), Vec::new(), Vec::new()),
    };
    let iterations = residual_history.len();
    Entry {
        case: case.name.clone(),
        mu,
        trim,
        aero,
        converged: false,
        iterations,
        error: Some(e.to_string()),
        residuals,
        residual_history,
        newton_history,
        warnings: Vec::new(),
        solution: None,
    }
}

fn largest(v: &[f64]) -> f64 {
    v.iter().fold(0.0_f64, |m, r| m.max(r.abs()))
}

fn converged(args: &TrimArgs, case: &Case, mu: f64, problem: &TrimProblem, s: &TrimSolution) -> Entry {
    let (trim, aero) = names(args);
    let blade = &s.blade;
    let azimuths: Vec<f64> = (0..SAMPLES).map(|k| std::f64::consts::TAU * k as f64 / SAMPLES as f64).collect();
    let mut histories: BTreeMap<String, Vec<f64>> = BTreeMap::new();
    let mut push = |key: String, v: f64| histories.entry(key).or_default().push(v);
    let logged: Vec<&Channel> = CHANNELS.iter().filter(|c| c.outputs.trim_json && c.group != Group::Trim).collect();
    for &psi in &azimuths {
        let state = blade.state_at(&s.operating, &s.response, psi);
        let tip = blade.tip(&state.q);
        let h = blade.hub_loads(&s.operating, &s.response, problem.rotor().blades(), psi);
        for c in &logged {
            let value = if c.quantity == Quantity::Azimuth { Some(psi) } else { c.quantity.of_tip(&tip).or_else(|| c.quantity.of_hub(&h)) };
            push(c.name.into(), value.unwrap_or(f64::NAN));
        }
        let r = blade.root_loads(&s.operating, &state, psi);
        for (k, axis) in ["Fx", "Fy", "Fz", "Mx", "My", "Mz"].iter().enumerate() {
            push(format!("root.{axis}"), if k < 3 { r.force[k] } else { r.moment[k - 3] });
        }
    }
    let blades = problem.rotor().blades();
    let hub = blade.hub_harmonics(&s.operating, &s.response, blades, blades);
    let (hub_steady, hub_4_per_rev) = (hub.mean.components(), hub.amplitude().components());
    let wind_tunnel = s.equilibrium.is_none();
    let results = channels(Group::Trim, |o| o.trim_json)
        .filter(|c| !c.quantity.is_count())
        .filter(|c| !(wind_tunnel && matches!(c.quantity, Quantity::TrimTailCollective | Quantity::TrimLateralTilt)))
        .filter_map(|c| Some((c.name, c.quantity.of_trim(problem, s)?)))
        .collect();
    let balance = power_balance(problem, s, SAMPLES);
    let power_w = BTreeMap::from([
        ("induced", balance.induced),
        ("profile", balance.profile),
        ("parasite", balance.parasite),
        ("pitch_control", balance.pitch_control),
        ("lag_damper", balance.lag_damper),
    ]);
    let residuals = s.equations.iter().map(|n| n.to_string()).zip(s.residuals.iter().copied()).collect();
    Entry {
        case: case.name.clone(),
        mu,
        trim,
        aero,
        converged: true,
        iterations: s.history.len(),
        error: None,
        residuals,
        residual_history: s.history.iter().map(|h| largest(&h.residuals)).collect(),
        newton_history: Vec::new(),
        warnings: table_excursions(blade, &s.operating, &s.response).iter().map(ToString::to_string).collect(),
        solution: Some(Trimmed { rotor_solutions: s.evaluations, airload_changes: s.airload_changes.clone(), results, power_w, hub_steady, hub_4_per_rev, histories }),
    }
}

/// The tip deflections, root moments and shears, and 4/rev hub loads of one trim.
fn plot(dir: &Path, case: &str, mu: f64, h: &BladeHistories) -> CommandResult {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let stem = format!("{case}_mu{mu:.3}");
    let files = [
        (format!("{stem}_tip_deflections.svg"), format!("{case}: tip deflections, mu = {mu:.3}")),
        (format!("{stem}_root_moments.svg"), format!("{case}: root moments, mu = {mu:.3}")),
        (format!("{stem}_root_shears.svg"), format!("{case}: root shears, mu = {mu:.3}")),
        (format!("{stem}_hub_4per_rev.svg"), format!("{case}: 4/rev hub loads, mu = {mu:.3}")),
    ];
    figures::draw_tip(&dir.join(&files[0].0), &files[0].1, &[h])?;
    figures::draw_root_moments(&dir.join(&files[1].0), &files[1].1, &[h])?;
    figures::draw_root_shears(&dir.join(&files[2].0), &files[2].1, &[h])?;
    figures::draw_hub_bars(&dir.join(&files[3].0), &files[3].1, &[h])?;
    eprintln!("wrote {}", files.iter().map(|(f, _)| dir.join(f).display().to_string()).collect::<Vec<_>>().join(", "));
    Ok(())
}

/// A converged trim as text on stdout; a failed one, its report, on stderr (never as a result).
fn print_text(e: &Entry) {
    let title = format!("{} trim of `{}` at mu = {} ({} aerodynamics)", e.trim, e.case, e.mu, e.aero);
    let Some(s) = &e.solution else {
        eprintln!("{title}: NOT CONVERGED\n{}", e.error.as_deref().unwrap_or(""));
        return;
    };
    println!("{title}");
    for warning in &e.warnings {
        println!("  warning: {warning}");
    }
    println!("  residuals: {}", e.residuals.iter().map(|(n, v)| format!("{n} {v:+.1e}")).collect::<Vec<_>>().join(", "));
    let result = |name: &str| s.results.get(name).copied().unwrap_or(f64::NAN);
    println!("  {} iterations, {} rotor solutions, C_T/sigma {:.4}", e.iterations, s.rotor_solutions, result("trim.ct_sigma"));
    let angles = channels(Group::Trim, |o| o.trim_json).filter(|c| c.unit == Some("rad") && s.results.contains_key(c.name));
    println!("  controls (deg): {}", angles.map(|c| format!("{} {:.3}", c.name, result(c.name).to_degrees())).collect::<Vec<_>>().join("  "));
    let totals = [("main_rotor", "trim.power"), ("tail_rotor", "trim.power_tail")].into_iter().filter_map(|(part, name)| Some((part, *s.results.get(name)?)));
    let power: Vec<String> = totals.chain(s.power_w.iter().map(|(n, v)| (*n, *v))).map(|(n, v)| format!("{n} {:.1}", v / 1e3)).collect();
    println!("  induced inflow {:.5}; power (kW): {}", result("trim.lambda0"), power.join(", "));
    println!("  hub loads (H frame, N and N m)       Fx         Fy         Fz         Mx         My         Mz");
    println!("    steady          {}", s.hub_steady.iter().map(|v| format!("{v:>11.1}")).collect::<String>());
    println!("    4/rev amplitude {}", s.hub_4_per_rev.iter().map(|v| format!("{v:>11.1}")).collect::<String>());
    println!("  blade 1 tip over one revolution (every 30 deg): psi (deg), flap (m, + up), lag (m, + lagging back), twist (deg, + nose up)");
    let h = |name: &str, k: usize| s.histories.get(name).map_or(f64::NAN, |v| v[k]);
    for k in (0..SAMPLES).step_by(SAMPLES / 12) {
        let (psi, twist) = (h("azimuth", k).to_degrees(), h("blade1.tip_twist", k).to_degrees());
        println!("    {psi:>5.0} {:>9.4} {:>9.4} {twist:>8.3}", h("blade1.tip_flap", k), h("blade1.tip_lag", k));
    }
}
