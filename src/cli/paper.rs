//! `flexrotor paper [--out DIR] [--quick]`: the paper's tables and figures reproduced from the
//! built-in cases, as Markdown, SVG, CSV and JSON files. The trims and stability points run once,
//! all on all cores, and feed both the figures and the validation sections of the report.

use std::path::{Path, PathBuf};
use std::time::Instant;

use flexrotor::aero::AeroModel;
use flexrotor::case::{BUILTIN_CASES, Case};
use flexrotor::section::SectionMethod;
use flexrotor::section::report::SectionReport;
use flexrotor::validation::{self, Data, Settings};
use rayon::prelude::*;

use super::{CommandResult, figures, modes, section, stability};

/// Arguments of `flexrotor paper`.
#[derive(clap::Args)]
pub struct PaperArgs {
    /// Output folder (created if missing).
    #[arg(long, default_value = "out/paper")]
    out: PathBuf,
    /// A reduced run through the same code (5 modes, 4 time elements, mu = 0 and 0.35 only, a
    /// coarse fan diagram), for tests: the files of the full report, not its numbers.
    #[arg(long)]
    quick: bool,
}

/// Writes the report into the output folder; progress and the time of each stage on stderr.
pub fn run(args: &PaperArgs) -> CommandResult {
    std::fs::create_dir_all(&args.out).map_err(|e| format!("{}: {e}", args.out.display()))?;
    let settings = if args.quick { Settings::quick() } else { Settings::full() };
    let started = Instant::now();
    eprintln!("trims and stability points of the validation, {FIGURE_JOBS} trims of the figures, sections and fan on {} threads", rayon::current_num_threads());
    let ((data, histories), light) = rayon::join(
        || {
            rayon::join(
                || timed(started, "validation trims and stability points", || validation::compute(&settings)),
                || timed(started, "forward-flight trims for the figures", || forward_flight_histories(&settings)),
            )
        },
        || timed(started, "sections and fan diagram", || light_stages(&args.out, args.quick)),
    );
    let mut report = String::from("# flexrotor: Smith & Chopra (1993) reproduced\n\n");
    if args.quick {
        report += &format!(
            "**Reduced run (`--quick`)**: {} modes, {} time elements, mu = {:?}; the files of the report, not its numbers.\n\n",
            settings.modes, settings.time_elements, settings.trim_mu
        );
    }
    report += "Section properties of every built-in case are in `sections.json` (SI, fields as in docs/section.md).\n\n";
    report += &light?;
    report += &timed(started, "figures", || -> Result<String, Box<dyn std::error::Error>> {
        Ok(forward_flight_figures(&args.out, &histories?)? + &lag_damping_figures(&args.out, &data)?)
    })?;
    report += &timed(started, "validation document", || validation::document_from(&data))?.replacen("# Validation\n", "", 1);
    draw_stall_map(&args.out, &data)?;
    draw_uh60a_fan(&args.out)?;
    write(&args.out.join("report.md"), &report)?;
    eprintln!("wrote {}", args.out.join("report.md").display());
    Ok(())
}

/// The stall map of the rotor stall study into `folder` ([`validation::rotor_stall::MAP_FILE`]),
/// if its point trimmed.
pub fn draw_stall_map(folder: &Path, data: &Data) -> CommandResult {
    if let Some((p, map)) = validation::rotor_stall::map_point(&data.rotor_stall) {
        let path = folder.join(validation::rotor_stall::MAP_FILE);
        let title = format!("{}: separation point f'', C_T/sigma = {:.2}, mu = {:.2}", p.blade, p.loading, p.mu);
        super::stall_map::draw_stall_map(&path, &title, map)?;
        eprintln!("wrote {}", path.display());
    }
    Ok(())
}

/// The UH-60A fan diagram of the validation document into `folder`
/// ([`validation::uh60a::FAN_FILE`]).
pub fn draw_uh60a_fan(folder: &Path) -> CommandResult {
    let path = folder.join(validation::uh60a::FAN_FILE);
    super::modes::draw_fan_comparison(&validation::uh60a::fan_comparison()?, &path)?;
    eprintln!("wrote {}", path.display());
    Ok(())
}

/// Runs one stage and reports on stderr, when it ends, the time since `started`.
fn timed<T>(started: Instant, stage: &str, run: impl FnOnce() -> T) -> T {
    let value = run();
    eprintln!("[{:6.1} s] {stage}", started.elapsed().as_secs_f64());
    value
}

/// The section properties (`sections.json`) and the fan diagram, with their Markdown.
fn light_stages(out: &Path, quick: bool) -> Result<String, String> {
    let mut sections = Vec::new();
    for builtin in BUILTIN_CASES {
        let case = Case::resolve(builtin.name).map_err(|e| e.to_string())?;
        // The section of each case whose blade names its sections (not a table of constants).
        let Some(name) = case.blade.element_sections.first() else { continue };
        sections.push(SectionReport::new(&case.name, name, &case.build_section(name).map_err(|e| format!("{}: {e}", case.name))?));
    }
    write(&out.join("sections.json"), &serde_json::to_string_pretty(&sections).map_err(|e| e.to_string())?).map_err(|e| e.to_string())?;
    let sections = section_figures(out).map_err(|e| e.to_string())?;
    Ok(sections + &fan_figure(out, if quick { 4 } else { 22 }).map_err(|e| e.to_string())?)
}

/// The symmetric 15 deg test box (Chandra's beam of Table 1) by the finite-element analysis:
/// its mesh with the centres and its torsion warping, as `flexrotor section` draws them.
fn section_figures(out: &Path) -> Result<String, Box<dyn std::error::Error>> {
    let case = Case::resolve(SECTION_FIGURE_CASE)?.with_section_method(flexrotor::section::SectionMethod::FiniteElement);
    let name = case.blade.element_sections[0].clone();
    let built = case.build_section(&name)?;
    let (mesh, warping) = (format!("section_{SECTION_FIGURE_CASE}.svg"), format!("section_{SECTION_FIGURE_CASE}_warping.svg"));
    section::plot_section(&out.join(&mesh), &case, &name, &built)?;
    section::plot_warping(&out.join(&warping), &case.name, &name, &built)?;
    Ok(format!("## The {SECTION_FIGURE_CASE} section by the finite-element analysis\n\n![mesh, materials and centres]({mesh})\n\n![axial torsion warping]({warping})\n\n"))
}

/// The case whose section `flexrotor paper` draws.
const SECTION_FIGURE_CASE: &str = "beam-sym-15";

/// The baseline blade's fan diagram from 0 to 110% of the nominal rotor speed in `steps` steps.
fn fan_figure(out: &Path, steps: usize) -> Result<String, Box<dyn std::error::Error>> {
    let nominal = flexrotor::units::rad_per_s_to_rpm(Case::resolve("baseline")?.blade.omega);
    let rpm: Vec<f64> = (0..=steps).map(|k| 1.1 * nominal * k as f64 / steps as f64).collect();
    let report = modes::fan_report(Case::resolve("baseline")?, rpm, 6, false)?;
    let path = out.join("fan_baseline.svg");
    modes::draw_fan(&report, &path.to_string_lossy())?;
    Ok("## Fan diagram of the baseline blade\n\n![Fan diagram](fan_baseline.svg)\n\n".to_string())
}

/// Blades trimmed at mu = 0.35 for the forward-flight figures.
const FIGURE_BLADES: [&str; 6] = ["baseline", "symmetric_a", "symmetric_b", "symmetric_c", "antisymmetric", "baseline_twisted"];

/// The figures of one comparison: file prefix, title and the blades shown.
type Comparison = (&'static str, &'static str, &'static [&'static str]);

/// The paper's comparisons at mu = 0.35.
const COMPARISONS: [Comparison; 3] = [
    ("fig3_6", "baseline, symmetric A and B", &["baseline", "symmetric_a", "symmetric_b"]),
    ("fig8_9", "baseline and symmetric C", &["baseline", "symmetric_c"]),
    ("fig11_12", "antisymmetric and pretwisted baseline", &["antisymmetric", "baseline_twisted"]),
];

/// Trims of the figures: the blades with quasi-steady aerodynamics and the baseline with
/// Leishman-Beddoes.
const FIGURE_JOBS: usize = FIGURE_BLADES.len() + 1;

/// The blades of the forward-flight figures trimmed at mu = 0.35, C_T/sigma = 0.07, in the order
/// of [`FIGURE_BLADES`], then the baseline with Leishman-Beddoes; on all cores.
fn forward_flight_histories(settings: &Settings) -> Result<Vec<figures::BladeHistories>, String> {
    let jobs: Vec<(&str, AeroModel)> = FIGURE_BLADES.iter().map(|b| (*b, AeroModel::QuasiSteady)).chain([("baseline", AeroModel::LeishmanBeddoes)]).collect();
    jobs.par_iter().map(|(b, aero)| figures::trimmed_histories(b, 0.35, *aero, settings)).collect()
}

/// The paper's Figs. 3-6, 8, 9, 11 and 12 as SVG (tip deflections, root moments and shears, 4/rev
/// hub loads), quasi-steady against Leishman-Beddoes for the baseline, their data as CSV, and the
/// Markdown that shows them.
fn forward_flight_figures(out: &Path, histories: &[figures::BladeHistories]) -> Result<String, Box<dyn std::error::Error>> {
    let (quasi_steady, unsteady) = histories.split_at(FIGURE_BLADES.len());
    write_csv(&out.join("forward_flight_mu035.csv"), quasi_steady)?;
    let pick = |names: &[&str]| names.iter().filter_map(|n| quasi_steady.iter().find(|h| h.name == *n)).collect::<Vec<_>>();
    let mut md = String::from("## Forward flight (mu = 0.35, C_T/sigma = 0.07, quasi-steady aerodynamics)\n\n");
    for (prefix, title, names) in COMPARISONS {
        let blades = pick(names);
        let files = [("tip", "tip deflections"), ("root_moments", "root moments"), ("root_shears", "root shears"), ("hub_4p", "4/rev hub loads")];
        for (i, (kind, what)) in files.iter().enumerate() {
            let file = format!("{prefix}_{kind}.svg");
            let heading = format!("{what}: {title}");
            let path = out.join(&file);
            match i {
                0 => figures::draw_tip(&path, &heading, &blades)?,
                1 => figures::draw_root_moments(&path, &heading, &blades)?,
                2 => figures::draw_root_shears(&path, &heading, &blades)?,
                _ => figures::draw_hub_bars(&path, &heading, &blades)?,
            }
            md += &format!("![{heading}]({file})\n\n");
        }
    }
    md += "Data: `forward_flight_mu035.csv`. The paper prints these as figures without numbers; compare \
           the trends (its text: torsion changed in magnitude and phase by the couplings, flap nearly \
           unchanged, root loads little changed).\n\n";
    md += &unsteady_comparison(&quasi_steady[0], &unsteady[0]);
    let pair = [&quasi_steady[0], &unsteady[0]];
    figures::draw_hub_bars(&out.join("hub_4p_qs_vs_lb.svg"), "4/rev hub loads, baseline: quasi-steady and Leishman-Beddoes", &pair)?;
    Ok(md)
}

/// The baseline's 4/rev hub loads with quasi-steady and with Leishman-Beddoes aerodynamics.
fn unsteady_comparison(quasi_steady: &figures::BladeHistories, unsteady: &figures::BladeHistories) -> String {
    let mut md = String::from(
        "### Quasi-steady against Leishman-Beddoes (baseline, mu = 0.35)\n\n4/rev hub loads over the steady \
         vertical shear (forces) and torque (moments); the paper: up to about 30% higher with unsteady \
         aerodynamics.\n\n| load | quasi-steady | Leishman-Beddoes | change |\n|---|---|---|---|\n",
    );
    for (i, name) in ["Fx", "Fy", "Fz", "Mx", "My", "Mz"].iter().enumerate() {
        let (q, u) = (quasi_steady.hub_4_per_rev[i], unsteady.hub_4_per_rev[i]);
        md += &format!("| {name} | {q:.4} | {u:.4} | {:+.0}% |\n", 100.0 * (u / q - 1.0));
    }
    md + "\n![4/rev hub loads, QS and LB](hub_4p_qs_vs_lb.svg)\n\n"
}

/// The lag-damping figures: file, title and blades (the antisymmetric blade beside the
/// pretwisted baseline, as the paper compares them).
const LAG_FIGURES: [(&str, &str, &[&str]); 2] = [
    ("fig7_lag_damping.svg", "Fig. 7: regressive lag decay rate, baseline, symmetric A and B", &["baseline", "symmetric_a", "symmetric_b"]),
    ("fig10_lag_damping.svg", "Fig. 10: baseline, symmetric C, antisymmetric and the pretwisted baseline", &["baseline", "symmetric_c", "antisymmetric", "baseline_twisted"]),
];

/// What Smith & Chopra (1993) say of each tailored blade's lag damping against its comparison
/// blade, quoted with where it is said.
const LAG_STATEMENTS: [(&str, &str); 4] = [
    (
        "symmetric_a",
        "\"Symmetric case A is stabilizing in hover; however, as the forward speed increases, this blade becomes less stable than the baseline case.\" (text of Fig. 7)",
    ),
    ("symmetric_b", "\"The stability margins of the symmetric B blade are decreased.\" (text of Fig. 7)"),
    (
        "symmetric_c",
        "\"significantly more stable than the baseline blade throughout the entire range of vehicle forward speeds\" (text of Fig. 10); \"more than 300% increases in lag mode damping\" (conclusion 4; abstract: \"increased 300%\")",
    ),
    ("antisymmetric", "\"the stability margin of the antisymmetric blade is decreased over the entire range of flight speeds\" (text of Figs. 10-12)"),
];

/// The paper's Figs. 7 and 10 (regressive lag decay rate against mu) as SVG from the validation's
/// stability points, their data as CSV, and a table of the changes beside the paper's words.
fn lag_damping_figures(out: &Path, data: &Data) -> Result<String, Box<dyn std::error::Error>> {
    let mu = &data.settings.lag_mu;
    let methods: &[SectionMethod] = if data.finite_element_lag.is_empty() { &[SectionMethod::ThinWalled] } else { &[SectionMethod::ThinWalled, SectionMethod::FiniteElement] };
    let change = |blade: &str, m: f64, method: SectionMethod| -> Result<f64, String> {
        Ok(100.0 * (data.lag_decay(blade, m, method)? / data.lag_decay(comparison(blade), m, method)? - 1.0))
    };
    let mut md = String::from(
        "## Lag damping against advance ratio (paper Figs. 7 and 10)\n\nRegressive lag decay rate (1/s, positive \
         is stable) of the whole rotor trimmed at the Table 2 gross weight (C_T/sigma = 0.069; the paper's \
         figures are at 0.07): Floquet analysis in multiblade coordinates with Pitt-Peters inflow, the \
         points of section 4 below (computed once for both), with the thin-walled box sections and, where \
         computed, the finite-element ones.\n\n",
    );
    for (file, title, blades) in LAG_FIGURES {
        let curves: Vec<stability::LagCurve> = methods
            .iter()
            .flat_map(|&method| blades.iter().enumerate().map(move |(k, b)| (k, *b, method)))
            .map(|(k, b, method)| stability::LagCurve {
                name: lag_curve_label(b, method),
                points: mu.iter().filter_map(|&m| data.lag_decay(b, m, method).ok().map(|d| (m, d))).collect(),
                colour: k,
                dashed: method == SectionMethod::FiniteElement,
            })
            .collect();
        stability::draw_lag_damping(&out.join(file), title, &curves)?;
        md += &format!("![{title}]({file})\n\n");
    }
    let mut csv = String::from("case,section_analysis,mu,regressive_lag_decay_per_s,comparison_case,change_percent\n");
    for &method in methods {
        for (blade, reference, _) in validation::stability::BLADES {
            for &m in mu {
                let cell = |v: Result<f64, String>| v.map_or(String::new(), |v| format!("{v:.6}"));
                let changed = if reference.is_empty() { String::new() } else { cell(change(blade, m, method)) };
                csv += &format!("{blade},{},{m:.2},{},{reference},{changed}\n", method.name(), cell(data.lag_decay(blade, m, method)));
            }
        }
    }
    write(&out.join("lag_damping.csv"), &csv)?;
    md += &lag_change_table(data, methods, &change);
    Ok(md)
}

/// The blade `blade` is compared with (empty for the comparison blades themselves).
fn comparison(blade: &str) -> &'static str {
    validation::stability::BLADES.iter().find(|b| b.0 == blade).map_or("", |b| b.1)
}

/// A curve's legend: the blade, and the section analysis when it is not the default.
fn lag_curve_label(blade: &str, method: SectionMethod) -> String {
    match method {
        SectionMethod::ThinWalled => blade.to_string(),
        SectionMethod::FiniteElement => format!("{blade} (finite-element sections)"),
    }
}

/// The table of each tailored blade's change against its comparison blade beside the paper's
/// words, a column per section analysis at the highest advance ratio.
fn lag_change_table(data: &Data, methods: &[SectionMethod], change: &dyn Fn(&str, f64, SectionMethod) -> Result<f64, String>) -> String {
    let mu = &data.settings.lag_mu;
    let (first, last) = (mu[0], mu[mu.len() - 1]);
    let mut md = format!("Change of the decay rate against the comparison blade (data: `lag_damping.csv`):\n\n| blade | against | mu = {first:.2} | mu = {last:.2} |");
    for method in &methods[1..] {
        md += &format!(" mu = {last:.2}, {} sections |", method.name());
    }
    md += &format!(" range over mu | the paper |\n|---|---|---|---|{}---|---|\n", "---|".repeat(methods.len() - 1));
    for (blade, statement) in LAG_STATEMENTS {
        let changes: Vec<f64> = mu.iter().filter_map(|&m| change(blade, m, SectionMethod::ThinWalled).ok()).collect();
        let cell = |m: f64, method: SectionMethod| change(blade, m, method).map_or("no result".to_string(), |c| format!("{c:+.0}%"));
        let (low, high) = changes.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), c| (a.min(*c), b.max(*c)));
        let range = if changes.is_empty() { "no result".to_string() } else { format!("{low:+.0}% to {high:+.0}% ({} of {} points)", changes.len(), mu.len()) };
        md += &format!("| {blade} | {} | {} | {} |", comparison(blade), cell(first, SectionMethod::ThinWalled), cell(last, SectionMethod::ThinWalled));
        for &method in &methods[1..] {
            md += &format!(" {} |", cell(last, method));
        }
        md += &format!(" {range} | {statement} |\n");
    }
    md + "\n"
}

/// The sampled histories as CSV, one row per blade and azimuth (nondimensional as in the figures).
fn write_csv(path: &Path, blades: &[figures::BladeHistories]) -> CommandResult {
    let mut text = String::from("case,psi_deg,flap_over_R,lag_over_R,twist_deg,root_fx,root_fy,root_fz,root_mx,root_my,root_mz\n");
    for b in blades {
        for (t, r) in b.tip.iter().zip(&b.root) {
            text += &format!("{},{:.1},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e}\n", b.name, t[0], t[1], t[2], t[3], r[1], r[2], r[3], r[4], r[5], r[6]);
        }
    }
    write(path, &text)
}

fn write(path: &Path, text: &str) -> CommandResult {
    std::fs::write(path, text).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(())
}
