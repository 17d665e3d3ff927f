//! `flexrotor stability <case>... --mu 0:0.35:0.05 [--ct-sigma 0.07] [--json] [--plot FILE]`:
//! whole-rotor Floquet stability in multiblade coordinates with dynamic inflow about the
//! coupled trim at each advance ratio; the eigenvalue table per point and the regressive lag
//! decay rate against mu for all cases on one plot (the paper's Figs. 7 and 10).

use std::path::{Path, PathBuf};

use flexrotor::aero::AeroModel;
use flexrotor::case::Case;
use flexrotor::response::airfoil_range::table_excursions;
use flexrotor::sim::INFLOW_STATES;
use flexrotor::stability::rotor::{self, EigenvalueEntry, RotorOptions};
use flexrotor::sweep::range::parse_values;
use flexrotor::trim::coupled::TrimProblem;
use flexrotor::trim::solver::NewtonOptions;
use plotters::prelude::*;
use rayon::prelude::*;
use serde::Serialize;

use super::{CommandResult, print_json};

/// Arguments of `flexrotor stability`.
#[derive(clap::Args)]
pub struct StabilityArgs {
    /// One or more built-in rotor cases (see `flexrotor cases`) or case files.
    #[arg(required = true)]
    cases: Vec<String>,
    /// Advance ratios: one value, a list `0,0.1,0.2`, or a range `START:STOP:STEP` (bounded in
    /// length: `flexrotor::sweep::range`).
    #[arg(long, default_value = "0:0.35:0.05")]
    mu: String,
    /// Trim to this blade loading C_T / sigma instead of the case's gross weight.
    #[arg(long)]
    ct_sigma: Option<f64>,
    /// Air density (kg/m^3); sea level by default.
    #[arg(long, default_value_t = 1.225)]
    density: f64,
    /// Number of blade modes.
    #[arg(long, default_value_t = 8)]
    modes: usize,
    /// Leave the Pitt-Peters inflow states out (blades only).
    #[arg(long)]
    no_dynamic_inflow: bool,
    /// Couple only these Pitt-Peters states, a list of `0`, `1s`, `1c` (uniform, lateral,
    /// longitudinal); the others are held at zero. A diagnostic: which inflow harmonic a
    /// result comes from.
    #[arg(long, conflicts_with = "no_dynamic_inflow", value_parser = parse_inflow_states)]
    inflow_states: Option<[bool; 3]>,
    /// Section aerodynamics of the trim about whose periodic orbit the rotor is linearized
    /// (the linearization's aerodynamic derivatives are quasi-steady: docs/stability.md).
    #[arg(long, value_enum, default_value_t = AeroModel::QuasiSteady)]
    aero: AeroModel,
    /// Write one JSON document to stdout.
    #[arg(long)]
    json: bool,
    /// Write the regressive lag decay rate against mu of every case as an SVG plot.
    #[arg(long)]
    plot: Option<PathBuf>,
    #[command(flatten)]
    analysis: super::AnalysisArg,
}

/// One analysed point.
#[derive(Serialize)]
struct Point {
    case: String,
    mu: f64,
    /// Regressive lag decay rate (1/s, positive is stable), if the mode was identified.
    regressive_lag_decay: Option<f64>,
    /// Why the point has no result.
    error: Option<String>,
    /// Where the trimmed rotor's stations leave their airfoil tables.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    warnings: Vec<String>,
    eigenvalues: Vec<EigenvalueEntry>,
}

/// Parses a list of Pitt-Peters states such as `0,1s` (the state names of
/// [`INFLOW_STATES`] without `lambda`) into flags in the state's order.
fn parse_inflow_states(text: &str) -> Result<[bool; 3], String> {
    let short = |state: &'static str| state.strip_prefix("lambda").unwrap_or(state);
    let mut keep = [false; 3];
    for name in text.split(',').map(str::trim) {
        let index = INFLOW_STATES.iter().position(|s| short(s) == name).ok_or_else(|| {
            let known: Vec<&str> = INFLOW_STATES.iter().map(|s| short(s)).collect();
            format!("`{name}` is not a Pitt-Peters state: expected one of {}", known.join(", "))
        })?;
        keep[index] = true;
    }
    Ok(keep)
}

/// Parses `--mu`: a value, a comma list or `START:STOP:STEP` ([`parse_values`]), each in [0, 0.5].
pub fn parse_advance_ratios(text: &str) -> Result<Vec<f64>, String> {
    let values = parse_values("--mu", text).map_err(|e| e.to_string())?;
    match values.iter().find(|v| !(0.0..=0.5).contains(*v)) {
        Some(v) => Err(format!("--mu {text}: advance ratio {v} is outside [0, 0.5]")),
        None => Ok(values),
    }
}

/// Trims and analyses every (case, mu) point, both cores, and reports.
pub fn run(args: &StabilityArgs) -> CommandResult {
    let mus = parse_advance_ratios(&args.mu)?;
    if let Some(v) = args.ct_sigma.filter(|v| !(v.is_finite() && *v > 0.0)) {
        return Err(format!("--ct-sigma {v}: must be positive").into());
    }
    let cases: Vec<Case> = args.cases.iter().map(|c| args.analysis.case(c)).collect::<Result<_, _>>()?;
    let inflow_states = if args.no_dynamic_inflow { [false; 3] } else { args.inflow_states.unwrap_or([true; 3]) };
    let options = RotorOptions { inflow_states, ..RotorOptions::default() };
    let jobs: Vec<(&Case, f64)> = cases.iter().flat_map(|c| mus.iter().map(move |&mu| (c, mu))).collect();
    eprintln!("trimming and analysing {} points ...", jobs.len());
    let points: Vec<Point> = jobs.par_iter().map(|&(case, mu)| point(case, mu, args, &options)).collect();
    if let Some(path) = &args.plot {
        let curves: Vec<LagCurve> = cases
            .iter()
            .enumerate()
            .map(|(k, c)| LagCurve {
                name: c.name.clone(),
                points: points.iter().filter(|p| p.case == c.name).filter_map(|p| p.regressive_lag_decay.map(|d| (p.mu, d))).collect(),
                colour: k,
                dashed: false,
            })
            .collect();
        draw_lag_damping(path, "Regressive lag decay rate", &curves)?;
        eprintln!("wrote {}", path.display());
    }
    if args.json {
        return print_json(&points);
    }
    for p in &points {
        print_point(p);
    }
    Ok(())
}

fn point(case: &Case, mu: f64, args: &StabilityArgs, options: &RotorOptions) -> Point {
    let result = (|| -> Result<(Vec<EigenvalueEntry>, Vec<String>), Box<dyn std::error::Error + Send + Sync>> {
        let mut problem = TrimProblem::from_case(case, mu, args.density, args.modes)?;
        if let Some(ct_sigma) = args.ct_sigma {
            problem.set_thrust_over_solidity(ct_sigma)?;
        }
        problem.set_aero(args.aero)?;
        let trim = problem.solve(&NewtonOptions::tools())?;
        let warnings = table_excursions(&trim.blade, &trim.operating, &trim.response).iter().map(ToString::to_string).collect();
        Ok((rotor::analyse(problem.rotor(), &trim, options)?.entries, warnings))
    })();
    match result {
        Ok((eigenvalues, warnings)) => {
            let regressive_lag_decay = eigenvalues.iter().find(|e| e.label == "regressive lag 1").map(|e| -e.real);
            Point { case: case.name.clone(), mu, regressive_lag_decay, error: None, warnings, eigenvalues }
        }
        Err(e) => Point { case: case.name.clone(), mu, regressive_lag_decay: None, error: Some(e.to_string()), warnings: Vec::new(), eigenvalues: Vec::new() },
    }
}

fn print_point(p: &Point) {
    println!("`{}` at mu = {:.3}", p.case, p.mu);
    if let Some(e) = &p.error {
        println!("  no result: {e}");
        return;
    }
    for warning in &p.warnings {
        println!("  warning: {warning}");
    }
    println!("  {:<26} {:>10} {:>10} {:>9} {:>9} {:>9} {:>8}", "mode", "real 1/s", "imag 1/s", "f (Hz)", "rot /rev", "decay/rev", "zeta");
    for e in &p.eigenvalues {
        println!(
            "  {:<26} {:>10.4} {:>10.3} {:>9.3} {:>9.3} {:>9.4} {:>8.4}",
            e.label, e.real, e.imag, e.frequency_hz, e.frequency_rotating_per_rev, e.decay_rate_per_rev, e.damping_ratio
        );
    }
}

/// One curve of [`draw_lag_damping`]: its legend, its (mu, decay rate) points, the index of its
/// colour, and whether it is dashed.
pub struct LagCurve {
    /// The legend.
    pub name: String,
    /// (mu, decay rate (1/s)).
    pub points: Vec<(f64, f64)>,
    /// Index into the palette.
    pub colour: usize,
    /// A dashed line.
    pub dashed: bool,
}

/// The regressive lag decay rate (1/s) against mu, one curve per named series (the form of
/// Smith & Chopra 1993, Figs. 7 and 10).
pub fn draw_lag_damping(path: &Path, title: &str, curves: &[LagCurve]) -> CommandResult {
    let points = || curves.iter().flat_map(|c| c.points.iter());
    let mu_max = points().map(|p| p.0).fold(0.05, f64::max);
    let decay_max = points().map(|p| p.1).fold(0.0, f64::max);
    let decay_min = points().map(|p| p.1).fold(0.0, f64::min);
    let rows = curves.len().div_ceil(2) as u32;
    let root = SVGBackend::new(path, (800, 480 + 22 * rows)).into_drawing_area();
    root.fill(&WHITE)?;
    let (plot, legend) = root.split_vertically(480);
    let mut chart = ChartBuilder::on(&plot)
        .caption(title, ("sans-serif", 20))
        .margin(15)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..mu_max * 1.02, decay_min * 1.1..decay_max * 1.1 + 1e-9)?;
    chart.configure_mesh().x_desc("advance ratio mu").y_desc("regressive lag decay rate -Re (1/s)").draw()?;
    let colours = [RGBColor(0, 90, 200), RGBColor(200, 60, 0), RGBColor(0, 150, 60), RGBColor(120, 0, 160), RGBColor(160, 120, 0), RGBColor(0, 0, 0)];
    for (k, curve) in curves.iter().enumerate() {
        let style = colours[curve.colour % colours.len()].stroke_width(2);
        let line = curve.points.iter().copied();
        if curve.dashed {
            chart.draw_series(DashedLineSeries::new(line, 8, 5, style))?;
        } else {
            chart.draw_series(LineSeries::new(line, style))?;
        }
        chart.draw_series(curve.points.iter().map(|&p| Circle::new(p, 3, style.color.filled())))?;
        draw_legend_entry(&legend, k, curve, style)?;
    }
    root.present()?;
    Ok(())
}

/// Entry `k` of the legend below the lag-damping chart: two columns, a line sample and the name.
fn draw_legend_entry(area: &DrawingArea<SVGBackend, plotters::coord::Shift>, k: usize, curve: &LagCurve, style: ShapeStyle) -> CommandResult {
    let (x, y) = (75 + 360 * (k % 2) as i32, 8 + 22 * (k / 2) as i32);
    let dashes: &[(i32, i32)] = if curve.dashed { &[(0, 10), (18, 28)] } else { &[(0, 28)] };
    for &(from, to) in dashes {
        area.draw(&PathElement::new(vec![(x + from, y), (x + to, y)], style))?;
    }
    area.draw(&Text::new(curve.name.clone(), (x + 36, y - 7), ("sans-serif", 14)))?;
    Ok(())
}
