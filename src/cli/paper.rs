//! `flexrotor paper [--out DIR]`: the paper's tables reproduced from the built-in cases, as
//! Markdown and JSON files. Each stage of the analysis chain adds its tables and figures here.

use std::path::{Path, PathBuf};

use flexrotor::case::{BUILTIN_CASES, Case};
use flexrotor::section::report::SectionReport;

use flexrotor::trim::coupled::AeroModel;
use rayon::prelude::*;

use super::{CommandResult, figures, modes};

/// Arguments of `flexrotor paper`.
#[derive(clap::Args)]
pub struct PaperArgs {
    /// Output folder (created if missing).
    #[arg(long, default_value = "out/paper")]
    out: PathBuf,
}

/// Writes the report into the output folder.
pub fn run(args: &PaperArgs) -> CommandResult {
    std::fs::create_dir_all(&args.out).map_err(|e| format!("{}: {e}", args.out.display()))?;
    let mut sections = Vec::new();
    for builtin in BUILTIN_CASES {
        eprintln!("section analysis: {}", builtin.name);
        let case = Case::resolve(builtin.name)?;
        let name = &case.blade.element_sections[0];
        sections.push(SectionReport::new(&case.name, name, &case.build_section(name)?));
    }
    write(&args.out.join("sections.json"), &serde_json::to_string_pretty(&sections)?)?;
    let mut figures = fan_figure(&args.out)?;
    figures += &forward_flight_figures(&args.out)?;
    let mut report = String::from("# flexrotor: Smith & Chopra (1993) reproduced\n\n");
    report += "Section properties of every built-in case are in `sections.json` (SI, fields as in docs/section.md).\n\n";
    report += &figures;
    report += &flexrotor::validation::document()?.replacen("# Validation\n", "", 1);
    write(&args.out.join("report.md"), &report)?;
    eprintln!("wrote {}", args.out.join("report.md").display());
    Ok(())
}

/// The baseline blade's fan diagram from 0 to 110% of the nominal rotor speed.
fn fan_figure(out: &Path) -> Result<String, Box<dyn std::error::Error>> {
    let nominal = flexrotor::units::rad_per_s_to_rpm(Case::resolve("baseline")?.blade.omega);
    let rpm: Vec<f64> = (0..=22).map(|k| 1.1 * nominal * k as f64 / 22.0).collect();
    let report = modes::fan_report("baseline", rpm, 6, false)?;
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

/// The paper's Figs. 3-6, 8, 9, 11 and 12 as SVG (tip deflections, root moments and shears, 4/rev
/// hub loads), quasi-steady against Leishman-Beddoes for the baseline, their data as CSV, and the
/// Markdown that shows them. The trims run on all cores.
fn forward_flight_figures(out: &Path) -> Result<String, Box<dyn std::error::Error>> {
    eprintln!("trimming {} blades at mu = 0.35 (and the baseline with Leishman-Beddoes) for the figures", FIGURE_BLADES.len());
    let jobs: Vec<(&str, AeroModel)> = FIGURE_BLADES.iter().map(|b| (*b, AeroModel::QuasiSteady)).chain([("baseline", AeroModel::LeishmanBeddoes)]).collect();
    let histories = jobs.par_iter().map(|(b, aero)| figures::trimmed_histories(b, 0.35, *aero)).collect::<Result<Vec<_>, String>>()?;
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
