//! `flexrotor modes <case>` (rotating natural frequencies and labels at one rotor speed) and
//! `flexrotor fan <case> --rpm A:B:STEP` (frequencies against rotor speed, tracked by MAC, with
//! an SVG fan / Campbell diagram). Results on stdout, diagnostics on stderr.

use std::path::Path;

use flexrotor::beam::modes::{self, ModeSet};
use flexrotor::beam::{BeamModel, ModeLabel};
use flexrotor::case::Case;
use flexrotor::sweep::range::parse_values;
use flexrotor::units::{rad_per_s_to_rpm, rpm_to_rad_per_s};
use flexrotor::validation::uh60a::FanComparison;
use plotters::prelude::*;
use serde::Serialize;

use super::{CommandResult, print_json};

/// Arguments of `flexrotor modes`.
#[derive(clap::Args)]
pub struct ModesArgs {
    /// A built-in case name (see `flexrotor cases`) or a case file.
    case: String,
    /// Rotor speed (rpm); default the case's nominal speed.
    #[arg(long)]
    rpm: Option<f64>,
    /// Linearize about the nonlinear static equilibrium instead of the undeformed blade.
    #[arg(long)]
    deflected: bool,
    /// Include the Coriolis (gyroscopic) terms.
    #[arg(long)]
    gyroscopic: bool,
    /// Number of modes.
    #[arg(long, default_value_t = 8)]
    count: usize,
    /// Write one JSON document to stdout.
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    analysis: super::AnalysisArg,
}

/// Arguments of `flexrotor fan`.
#[derive(clap::Args)]
pub struct FanArgs {
    /// A built-in case name (see `flexrotor cases`) or a case file.
    case: String,
    /// Rotor speeds (rpm): a sweep `START:STOP:STEP` (bounded in length:
    /// `flexrotor::sweep::range`) or a list `0,200,400`.
    #[arg(long)]
    rpm: String,
    /// Write the fan diagram to this SVG file.
    #[arg(long)]
    plot: Option<String>,
    /// Linearize about the static equilibrium at each speed.
    #[arg(long)]
    deflected: bool,
    /// Number of modes tracked.
    #[arg(long, default_value_t = 6)]
    count: usize,
    /// Write one JSON document to stdout.
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    analysis: super::AnalysisArg,
}

/// One mode in the JSON output.
#[derive(Serialize)]
struct ModeRow {
    label: ModeLabel,
    index: usize,
    frequency_hz: f64,
    /// Frequency over the rotor frequency; `null` when not rotating.
    per_rev: Option<f64>,
    /// Kinetic-energy shares [flap, lag, torsion, axial].
    shares: [f64; 4],
}

/// The `modes --json` document.
#[derive(Serialize)]
struct ModesReport {
    case: String,
    rpm: f64,
    deflected: bool,
    gyroscopic: bool,
    normalization: &'static str,
    modes: Vec<ModeRow>,
}

/// Rows of a mode set.
fn rows(set: &ModeSet) -> Vec<ModeRow> {
    let rev = set.rotor_speed / std::f64::consts::TAU;
    set.modes
        .iter()
        .map(|m| ModeRow { label: m.label, index: m.index, frequency_hz: m.frequency_hz(), per_rev: (rev > 0.0).then(|| m.frequency_hz() / rev), shares: m.shares })
        .collect()
}

/// The case's model at the requested speed.
fn model_at(case: Case, rpm: Option<f64>) -> Result<(Case, BeamModel), Box<dyn std::error::Error>> {
    let model = BeamModel::from_case(&case)?;
    let model = match rpm {
        Some(r) if r.is_finite() && r >= 0.0 => model.at_speed(rpm_to_rad_per_s(r)),
        Some(r) => return Err(format!("--rpm {r}: must be a finite speed >= 0").into()),
        None => model,
    };
    Ok((case, model))
}

/// Runs `flexrotor modes`.
pub fn run_modes(args: &ModesArgs) -> CommandResult {
    let (case, model) = model_at(args.analysis.case(&args.case)?, args.rpm)?;
    let set = if args.gyroscopic { modes::gyroscopic_modes(&model, args.count, args.deflected)? } else { modes::normal_modes(&model, args.count, args.deflected)? };
    let report = ModesReport {
        case: case.name.clone(),
        rpm: rad_per_s_to_rpm(model.omega),
        deflected: args.deflected,
        gyroscopic: args.gyroscopic,
        normalization: "unit generalized mass, dominant tip deflection positive",
        modes: rows(&set),
    };
    if args.json {
        return print_json(&report);
    }
    println!("{}: rotating modes at {:.1} rpm{}", report.case, report.rpm, if args.deflected { ", about the static equilibrium" } else { "" });
    println!("{:>10} {:>12} {:>9}   shares flap/lag/torsion/axial", "mode", "freq (Hz)", "per rev");
    for r in &report.modes {
        let per_rev = r.per_rev.map_or("-".to_string(), |p| format!("{p:.3}"));
        let s = r.shares;
        println!("{:>8} {:<1} {:>12.3} {:>9}   {:.2} {:.2} {:.2} {:.2}", r.label.name(), r.index, r.frequency_hz, per_rev, s[0], s[1], s[2], s[3]);
    }
    Ok(())
}

/// The rotor speeds (rpm) of `--rpm`: a value, a list or `A:B:STEP`, each finite and >= 0.
fn parse_speeds(text: &str) -> Result<Vec<f64>, String> {
    let rpm = parse_values("--rpm", text).map_err(|e| e.to_string())?;
    match rpm.iter().find(|v| **v < 0.0) {
        Some(v) => Err(format!("--rpm {text}: the speed {v} is negative")),
        None => Ok(rpm),
    }
}

/// One tracked mode across the sweep, for JSON.
#[derive(Serialize)]
struct FanCurve {
    label: ModeLabel,
    index: usize,
    frequency_hz: Vec<f64>,
}

/// The `fan --json` document.
#[derive(Serialize)]
pub struct FanReport {
    case: String,
    nominal_rpm: f64,
    rpm: Vec<f64>,
    modes: Vec<FanCurve>,
}

/// The fan diagram data of a case over rotor speeds `rpm`, with `count` modes.
pub fn fan_report(case: Case, rpm: Vec<f64>, count: usize, deflected: bool) -> Result<FanReport, Box<dyn std::error::Error>> {
    let (case, model) = model_at(case, None)?;
    eprintln!("fan: {} speeds from {} to {} rpm", rpm.len(), rpm[0], rpm[rpm.len() - 1]);
    let speeds: Vec<f64> = rpm.iter().map(|&r| rpm_to_rad_per_s(r)).collect();
    let sets = modes::sweep(&model, &speeds, count, deflected)?;
    let curves: Vec<FanCurve> = (0..sets[0].modes.len())
        .map(|k| FanCurve {
            label: sets[0].modes[k].label,
            index: sets[0].modes[k].index,
            frequency_hz: sets.iter().map(|s| s.modes.get(k).map_or(f64::NAN, |m| m.frequency_hz())).collect(),
        })
        .collect();
    Ok(FanReport { case: case.name.clone(), nominal_rpm: rad_per_s_to_rpm(model.omega), rpm, modes: curves })
}

/// Runs `flexrotor fan`.
pub fn run_fan(args: &FanArgs) -> CommandResult {
    let report = fan_report(args.analysis.case(&args.case)?, parse_speeds(&args.rpm)?, args.count, args.deflected)?;
    if let Some(path) = &args.plot {
        draw_fan(&report, path)?;
        eprintln!("fan: wrote {path}");
    }
    if args.json {
        return print_json(&report);
    }
    print!("{:>9}", "rpm");
    for c in &report.modes {
        print!(" {:>10}", format!("{}{}", c.label.name(), c.index));
    }
    println!();
    for (i, r) in report.rpm.iter().enumerate() {
        print!("{r:>9.1}");
        for c in &report.modes {
            print!(" {:>10.3}", c.frequency_hz[i]);
        }
        println!();
    }
    Ok(())
}

/// Colour of a mode family in the fan diagram.
fn colour(label: ModeLabel) -> RGBColor {
    match label {
        ModeLabel::Flap => RGBColor(0, 90, 200),
        ModeLabel::Lag => RGBColor(200, 60, 0),
        ModeLabel::Torsion => RGBColor(0, 150, 60),
        ModeLabel::Axial => RGBColor(120, 0, 160),
    }
}

/// Draw the UH-60A fan diagram of the validation document: our modes as lines, Bowen-Davies's
/// digitized points as black markers (their labels are the digitizer's, which need not be ours
/// where modes lie close), against the rotor speed in % of nominal, with the 1/rev, 2/rev, ...
/// lines.
pub fn draw_fan_comparison(c: &FanComparison, path: &Path) -> Result<(), Box<dyn std::error::Error>> {
    const PALETTE: [RGBColor; 7] =
        [RGBColor(200, 60, 0), RGBColor(0, 90, 200), RGBColor(0, 150, 200), RGBColor(90, 0, 200), RGBColor(230, 150, 0), RGBColor(0, 150, 60), RGBColor(150, 0, 120)];
    let x_max = 100.0 * c.fractions.iter().cloned().fold(1.0, f64::max);
    let y_max = c.modes.iter().flat_map(|m| m.ours.iter().cloned().chain(m.reference.iter().map(|p| p.1))).filter(|f| f.is_finite()).fold(1.0, f64::max) * 1.05;
    let root = SVGBackend::new(path, (900, 650)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption("UH-60A fan diagram: flexrotor (lines), Bowen-Davies (triangles)", ("sans-serif", 22))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..x_max, 0.0..y_max)?;
    chart.configure_mesh().x_desc("rotor speed (% of nominal)").y_desc("frequency (Hz)").draw()?;
    let per_rev = c.omega / std::f64::consts::TAU;
    for n in 1..=((y_max / (per_rev * x_max / 100.0)).ceil() as usize).min(12) {
        let end = (x_max, n as f64 * per_rev * x_max / 100.0);
        chart.draw_series(LineSeries::new(vec![(0.0, 0.0), end], RGBColor(190, 190, 190).stroke_width(1)))?;
        if end.1 < y_max {
            chart.draw_series(std::iter::once(Text::new(format!("{n}/rev"), (x_max * 0.95, end.1 * 0.95), ("sans-serif", 12).into_font().color(&RGBColor(120, 120, 120)))))?;
        }
    }
    for (m, colour) in c.modes.iter().zip(PALETTE.iter().cycle()) {
        let style = colour.stroke_width(2);
        let ours: Vec<(f64, f64)> = c.fractions.iter().zip(&m.ours).filter(|p| p.1.is_finite()).map(|(x, f)| (100.0 * x, *f)).collect();
        chart.draw_series(LineSeries::new(ours, style))?.label(format!("{} {}", m.label.name(), m.index)).legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style));
    }
    let points = c.modes.iter().flat_map(|m| m.reference.iter().map(|&(x, f)| TriangleMarker::new((100.0 * x, f), 5, BLACK.filled())));
    chart.draw_series(points)?.label("Bowen-Davies (digitized)").legend(|(x, y)| TriangleMarker::new((x + 10, y), 5, BLACK.filled()));
    chart.configure_series_labels().background_style(WHITE.mix(0.8)).border_style(BLACK).position(SeriesLabelPosition::UpperLeft).draw()?;
    root.present()?;
    Ok(())
}

/// Draw the fan (Campbell) diagram: tracked frequencies against rpm, with 1/rev, 2/rev, ...
/// lines and the nominal speed marked.
pub fn draw_fan(report: &FanReport, path: &str) -> Result<(), Box<dyn std::error::Error>> {
    let x_max = report.rpm.iter().cloned().fold(1.0, f64::max);
    let y_max = report.modes.iter().flat_map(|c| c.frequency_hz.iter().cloned()).filter(|f| f.is_finite()).fold(1.0, f64::max) * 1.05;
    let root = SVGBackend::new(path, (900, 650)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(format!("Fan diagram: {}", report.case), ("sans-serif", 22))
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..x_max, 0.0..y_max)?;
    chart.configure_mesh().x_desc("rotor speed (rpm)").y_desc("frequency (Hz)").draw()?;
    for n in 1..=((y_max * 60.0 / x_max).ceil() as usize).min(40) {
        let line = vec![(0.0, 0.0), (x_max, n as f64 * x_max / 60.0)];
        chart.draw_series(LineSeries::new(line, RGBColor(170, 170, 170).stroke_width(1)))?;
        let (x, y) = if n as f64 * x_max / 60.0 > y_max { (y_max * 60.0 / n as f64, y_max * 0.97) } else { (x_max * 0.97, n as f64 * x_max / 60.0) };
        chart.draw_series(std::iter::once(Text::new(format!("{n}/rev"), (x, y), ("sans-serif", 12).into_font().color(&RGBColor(120, 120, 120)))))?;
    }
    let nominal = report.nominal_rpm;
    chart.draw_series(LineSeries::new(vec![(nominal, 0.0), (nominal, y_max)], BLACK.stroke_width(1)))?;
    for c in &report.modes {
        let points: Vec<(f64, f64)> = report.rpm.iter().cloned().zip(c.frequency_hz.iter().cloned()).filter(|p| p.1.is_finite()).collect();
        let style = colour(c.label).stroke_width(2);
        chart
            .draw_series(LineSeries::new(points.clone(), style))?
            .label(format!("{} {}", c.label.name(), c.index))
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style));
        chart.draw_series(points.iter().map(|&p| Circle::new(p, 2, colour(c.label).filled())))?;
    }
    chart.configure_series_labels().background_style(WHITE.mix(0.8)).border_style(BLACK).position(SeriesLabelPosition::UpperLeft).draw()?;
    root.present()?;
    Ok(())
}
