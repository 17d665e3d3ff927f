//! Validation of the laminate and section stage.

use std::f64::consts::{FRAC_PI_2, PI};
use std::fmt::Write;

use nalgebra::Vector2;

use super::percent;
use crate::case::Case;
use crate::section::box_beam::{HoopCondition, ThinWalledSection, Wall};
use crate::section::laminate::{Laminate, PlyMaterial, SectionError, rotated_stiffness};
use crate::section::report::PAPER_COUPLINGS;

/// Graphite/epoxy T300/5208, Kaw, *Mechanics of Composite Materials*, 2nd ed., 2006, Table 2.1.
fn kaw_material() -> PlyMaterial {
    PlyMaterial { e1: 181e9, e2: 10.3e9, g12: 7.17e9, nu12: 0.28, density: 1590.0, ply_thickness: 0.005 }
}

/// The laminate and section tables.
pub(super) fn markdown() -> Result<String, Box<dyn std::error::Error>> {
    let mut out = String::from("## 1. Laminates and box-beam sections\n\n");
    out += &laminate_table();
    out += &coupling_table()?;
    out += &pipe_table()?;
    out += &inertia_table()?;
    out += &hoop_tables()?;
    out += &super::section_fe::markdown()?;
    Ok(out)
}

/// The lamina angle of Kaw's Ex. 2.6 (deg).
const KAW_LAMINA_DEG: f64 = 60.0;
/// The laminate of Kaw's Ex. 4.2, ply angles (deg) from the top.
const KAW_LAMINATE_DEG: [f64; 3] = [0.0, 30.0, -45.0];

/// The lamination-theory checks: quantity, source, ours, Kaw's.
fn laminate_rows() -> [(String, &'static str, f64, f64); 6] {
    let m = kaw_material();
    let qbar = rotated_stiffness(&m.reduced_stiffness(), KAW_LAMINA_DEG.to_radians());
    let abd = Laminate { material: m, angles: KAW_LAMINATE_DEG.iter().map(|a| a.to_radians()).collect() }.abd();
    let lamina = format!("{KAW_LAMINA_DEG} deg lamina");
    let laminate = format!("[{}]", KAW_LAMINATE_DEG.map(|a| a.to_string()).join("/"));
    [
        (format!("Q-bar_11, {lamina} (GPa)"), "Kaw Ex. 2.6", qbar[(0, 0)] / 1e9, 23.65),
        (format!("Q-bar_16, {lamina} (GPa)"), "Kaw Ex. 2.6", qbar[(0, 2)] / 1e9, 20.05),
        (format!("Q-bar_26, {lamina} (GPa)"), "Kaw Ex. 2.6", qbar[(1, 2)] / 1e9, 54.19),
        (format!("A_11, {laminate} (MPa m)"), "Kaw Ex. 4.2", abd.a[(0, 0)] / 1e6, 1739.0),
        (format!("B_11, {laminate} (MPa m^2)"), "Kaw Ex. 4.2", abd.b[(0, 0)] / 1e6, -3.129),
        (format!("D_11, {laminate} (kPa m^3)"), "Kaw Ex. 4.2", abd.d[(0, 0)] / 1e3, 33.43),
    ]
}

fn laminate_table() -> String {
    let mut out = format!(
        "### Classical lamination theory\n\nKaw, *Mechanics of Composite Materials*, 2nd ed. (2006), \
         T300/5208 graphite/epoxy, {:.0} mm plies.\n\n| quantity | source | ours | reference | error % |\n|---|---|---|---|---|\n",
        kaw_material().ply_thickness * 1e3
    );
    for (what, source, ours, reference) in laminate_rows() {
        let _ = writeln!(out, "| {what} | {source} | {ours:.4} | {reference} | {:+.3} |", percent(ours, reference));
    }
    out + "\n"
}

/// The largest error (%, absolute) of the lamination-theory checks against Kaw.
pub(super) fn laminate_largest_error() -> f64 {
    laminate_rows().iter().map(|(_, _, ours, reference)| percent(*ours, *reference).abs()).fold(0.0, f64::max)
}

/// What the paper says of each spar's couplings (Table 3 and text) and which terms show it.
const SIGNATURES: [(&str, &str); 11] = [
    ("baseline", "none"),
    ("symmetric_a", "negative pitch-flap (K45 < 0), extension-lag shear (K12)"),
    ("symmetric_b", "positive pitch-flap (K45 > 0), extension-lag shear (K12)"),
    ("symmetric_c", "negative pitch-lag (pitch up when lagging back, K46 > 0), extension-flap shear (K13)"),
    ("antisymmetric", "extension-torsion, nose down under tension (K14), bending-shear (K25, K36)"),
    ("beam-sym-15", "bending-torsion (K45)"),
    ("beam-sym-30", "bending-torsion (K45)"),
    ("beam-sym-45", "bending-torsion (K45)"),
    ("beam-anti-15", "extension-torsion (K14), bending-shear (K25, K36)"),
    ("beam-anti-0-30", "extension-torsion (K14), bending-shear (K25, K36)"),
    ("beam-anti-0-45", "extension-torsion (K14), bending-shear (K25, K36)"),
];

/// The root section's stiffness of a built-in case.
fn root_stiffness(name: &str) -> Result<crate::section::SectionStiffness, Box<dyn std::error::Error>> {
    let case = Case::resolve(name)?;
    Ok(case.build_section(&case.blade.element_sections[0])?.section.stiffness)
}

fn coupling_table() -> Result<String, Box<dyn std::error::Error>> {
    let baseline = root_stiffness("baseline")?;
    let residual = PAPER_COUPLINGS.iter().map(|&(i, j)| baseline.normalized_coupling(i - 1, j - 1).abs()).fold(0.0, f64::max);
    let mut out = format!(
        "### Coupling signatures of the paper's laminates\n\n\
         Normalized couplings `K_ij / sqrt(K_ii K_jj)` from our box-beam analysis beside what \
         Smith & Chopra (1993, Table 3 and text; MODEL.md 4.1) say each layup has. Twist under \
         tension is the sign of the compliance term d(phi')/dN (negative: nose down). The \
         baseline's residual couplings of order 1e{} are the walls' own bending-twist terms \
         D16 of the angle-ply pairs, which a membrane theory drops (docs/section.md).\n\n| case |",
        residual.log10().floor()
    );
    for (i, j) in PAPER_COUPLINGS {
        let _ = write!(out, " K{i}{j} |");
    }
    out += " twist under tension | the paper |\n|---|";
    out += &"---|".repeat(PAPER_COUPLINGS.len() + 2);
    out += "\n";
    for (name, statement) in SIGNATURES {
        let k = root_stiffness(name)?;
        let _ = write!(out, "| {name} |");
        for (i, j) in PAPER_COUPLINGS {
            let v = k.normalized_coupling(i - 1, j - 1);
            let _ = if v.abs() < 1e-12 { write!(out, " 0 |") } else { write!(out, " {v:+.2e} |") };
        }
        let twist = k.0.try_inverse().map(|c| c[(3, 0)]).unwrap_or(f64::NAN);
        let sense = if k.normalized_coupling(0, 3).abs() < 1e-3 {
            "none"
        } else if twist < 0.0 {
            "nose down"
        } else {
            "nose up"
        };
        let _ = writeln!(out, " {sense} | {statement} |");
    }
    Ok(out
        + "\nBesides this, `tests/section_box.rs` checks the analysis against closed-form \
        thin-walled theory (isotropic box: EA, EI, Bredt-Batho GJ, shear-flow GA; \
        circumferentially uniform composite box: the Berdichevsky-Armanios-Badir extension-twist \
        closed form).\n\n")
}

fn inertia_table() -> Result<String, Box<dyn std::error::Error>> {
    let case = Case::resolve("baseline")?;
    let inertia = case.build_section("spar")?.section.inertia;
    let r = case.blade.radius;
    let m0 = 0.135 * crate::units::SLUG / crate::units::FOOT;
    let rotor = case.rotor.as_ref().ok_or("the baseline case has no [rotor] table")?;
    // Lock number rho a c R^4 / I_b, I_b = m0 R^3 / 3 for a uniform blade from the axis.
    let airfoil = rotor.airfoil.as_ref().ok_or("the baseline case has no uniform airfoil")?;
    let lock = 1.225 * airfoil.c1 * rotor.chord * r.powi(4) / (inertia.mass_per_length * r.powi(3) / 3.0);
    let rows = [
        ("m0 (kg/m)", inertia.mass_per_length, m0),
        ("km1^2 / R^2", (inertia.km1 / r).powi(2), 0.0001),
        ("km2^2 / R^2", (inertia.km2 / r).powi(2), 0.0004),
        ("Lock number (sea level)", lock, 6.34),
        ("solidity", rotor.solidity(r), 0.10),
    ];
    let mut out = format!(
        "### Rotor section inertia\n\nThe spar's walls plus the non-structural mass that brings the \
         section to the paper's Table 2 values; the Lock number and solidity follow from them and \
         the chord (c/R = {:.2} gives N c / (pi R) = {:.3} with N = {} blades, which the table rounds to {:.2}).\n\n\
         | quantity | ours | Table 2 | error % |\n|---|---|---|---|\n",
        rotor.chord / r,
        rotor.solidity(r),
        rotor.blades,
        rows[4].2
    );
    for (what, ours, reference) in rows {
        let _ = writeln!(out, "| {what} | {ours:.6} | {reference:.6} | {:+.4} |", percent(ours, reference));
    }
    Ok(out + "\n")
}

/// One stiffness term of the composite pipe: label, 0-based indices, VABS value.
pub struct PipeTerm {
    /// `"K11"` and so on, in our strain order.
    pub label: &'static str,
    /// Our value (lb, lb in, lb in^2).
    pub ours: f64,
    /// The VABS generalized Timoshenko value.
    pub vabs: f64,
}

/// The multi-layer composite pipe of Yu & Hodges, "Generalized Timoshenko theory of the
/// variational asymptotic beam sectional analysis", J. AHS 50(1), 2005 (VABS values as quoted
/// in GXBeam.jl's `test/section.jl`): AS4/3501-6 (E1 = 20.59 Msi, E2 = 1.42 Msi, G12 = 0.87 Msi,
/// nu12 = 0.42), flat walls from y = -1 to 1 in at z = +-(0.3 ... 0.5) in with [0 outer / 90
/// inner] layers 0.1 in thick, semicircular ends of radii 0.3 to 0.5 in with [-45 outer / 45
/// inner]. Our thin-walled model: the midline (radius 0.4 in) with each end as `arc_segments`
/// straight walls. Lengths in inches and moduli in psi, so the stiffness is in lb and lb in^2.
pub fn composite_pipe(arc_segments: usize, hoop: HoopCondition) -> Result<Vec<PipeTerm>, SectionError> {
    let material = PlyMaterial { e1: 20.59e6, e2: 1.42e6, g12: 0.87e6, nu12: 0.42, density: 1.0, ply_thickness: PIPE_PLY_THICKNESS };
    let plies = |outer: f64, inner: f64| Laminate { material: material.clone(), angles: vec![outer.to_radians(), inner.to_radians()] };
    let (flat, end) = (plies(0.0, 90.0), plies(45.0, -45.0));
    let r = PIPE_MIDLINE_RADIUS;
    let mut walls = vec![Wall { start: Vector2::new(1.0, r), end: Vector2::new(-1.0, r), laminate: flat.clone() }];
    let arc = |centre: f64, from: f64, walls: &mut Vec<Wall>| {
        let point = |k: usize| {
            let a = from + PI * k as f64 / arc_segments as f64;
            Vector2::new(centre + r * a.cos(), r * a.sin())
        };
        for k in 0..arc_segments {
            walls.push(Wall { start: point(k), end: point(k + 1), laminate: end.clone() });
        }
    };
    arc(-1.0, FRAC_PI_2, &mut walls);
    walls.push(Wall { start: Vector2::new(-1.0, -r), end: Vector2::new(1.0, -r), laminate: flat });
    arc(1.0, -FRAC_PI_2, &mut walls);
    let k = ThinWalledSection::new(walls)?.with_hoop(hoop).analyse()?.stiffness.0;
    Ok(PIPE_VABS.iter().map(|&(label, i, j, v)| PipeTerm { label, ours: k[(i, j)], vabs: v }).collect())
}

/// The composite pipe's wall midline radius (in).
const PIPE_MIDLINE_RADIUS: f64 = 0.4;
/// Its ply thickness (in); each wall has two plies.
const PIPE_PLY_THICKNESS: f64 = 0.1;
/// Straight walls of each semicircular end in the validation table.
const PIPE_ARC_SEGMENTS: usize = 48;

/// The composite pipe's VABS stiffness (Yu & Hodges 2005): label, 0-based indices, value.
const PIPE_VABS: [(&str, usize, usize, f64); 9] = [
    ("K11", 0, 0, 1.03892e7),
    ("K22", 1, 1, 7.85310e5),
    ("K33", 2, 2, 3.29279e5),
    ("K44", 3, 3, 6.87275e5),
    ("K55", 4, 4, 1.88238e6),
    ("K66", 5, 5, 5.38987e6),
    ("K14", 0, 3, 9.84575e4),
    ("K25", 1, 4, -8.21805e3),
    ("K36", 2, 5, -5.20981e4),
];

/// The composite pipe's agreement with VABS, hoop stresses free: errors (%) of the axial,
/// bending and chordwise shear stiffnesses (largest absolute), of torsion and of flapwise shear.
pub(super) struct PipeAgreement {
    /// Largest |error| of K11, K22, K55, K66.
    pub direct: f64,
    /// Error of K44.
    pub torsion: f64,
    /// Error of K33.
    pub flap_shear: f64,
}

/// The error (%) of term `label` among `terms`.
fn pipe_error(terms: &[PipeTerm], label: &str) -> f64 {
    terms.iter().find(|t| t.label == label).map_or(f64::NAN, |t| percent(t.ours, t.vabs))
}

/// The composite pipe against VABS at [`PIPE_ARC_SEGMENTS`], hoop stresses free.
pub(super) fn pipe_agreement() -> Result<PipeAgreement, SectionError> {
    let free = composite_pipe(PIPE_ARC_SEGMENTS, HoopCondition::StressFree)?;
    Ok(PipeAgreement {
        direct: ["K11", "K22", "K55", "K66"].map(|l| pipe_error(&free, l).abs()).into_iter().fold(0.0, f64::max),
        torsion: pipe_error(&free, "K44"),
        flap_shear: pipe_error(&free, "K33"),
    })
}

/// A case with every box section's hoop condition set to `hoop`.
pub fn case_with_hoop(name: &str, hoop: HoopCondition) -> Result<Case, crate::case::CaseError> {
    let mut case = Case::resolve(name)?;
    for spec in case.sections.values_mut() {
        if let crate::case::SectionSpec::Box { hoop: h, .. } = spec {
            *h = hoop;
        }
    }
    Ok(case)
}

fn pipe_table() -> Result<String, Box<dyn std::error::Error>> {
    let free = composite_pipe(PIPE_ARC_SEGMENTS, HoopCondition::StressFree)?;
    let restrained = composite_pipe(PIPE_ARC_SEGMENTS, HoopCondition::StrainFree)?;
    let agreement = pipe_agreement()?;
    let vabs = |label: &str| PIPE_VABS.iter().find(|t| t.0 == label).map_or(f64::NAN, |t| t.3);
    let normalized = [("K14", "K11", "K44"), ("K25", "K22", "K55"), ("K36", "K33", "K66")].map(|(c, i, j)| vabs(c).abs() / (vabs(i) * vabs(j)).sqrt());
    let stiffening = ["K11", "K22", "K33", "K44", "K55", "K66"].map(|l| pipe_error(&restrained, l));
    let range = |v: &[f64]| (v.iter().copied().fold(f64::INFINITY, f64::min), v.iter().copied().fold(f64::NEG_INFINITY, f64::max));
    let ((coupling_low, coupling_high), (stiffening_low, stiffening_high)) = (range(&normalized), range(&stiffening));
    let mut out = format!(
        "### A published independent result: VABS for a composite pipe\n\n\
         The multi-layer composite pipe of Yu & Hodges (J. AHS 50(1), 2005), AS4/3501-6, \
         VABS generalized Timoshenko stiffness, against our thin-walled analysis of its midline \
         (each semicircular end as {PIPE_ARC_SEGMENTS} straight walls), with the walls' hoop stresses free (the \
         default) and with their hoop strains restrained (docs/section.md). The walls are thick \
         (t / R = {:.1} at the ends), well outside a thin-walled theory's range: with the hoop \
         stresses free the axial, bending and chordwise shear stiffnesses still agree within \
         {:.1}%; torsion is off by {:+.0}% and flapwise shear by {:+.0}% (through-thickness variation of the \
         shear flow in thick curved walls); the three couplings, which here come only from the \
         through-thickness placement of the +-45 layers (normalized {coupling_low:.3} to {coupling_high:.3}), are not \
         captured in magnitude: a thin-walled theory sees them only through the walls' B terms. \
         Signs of the couplings depend on the sense of the +-45 layers, which the source does \
         not state in our frame. Restraining the hoop strains changes the direct terms by {stiffening_low:+.0}% \
         to {stiffening_high:+.0}% against VABS: the [0/90] flats and [45/-45] ends have large A12 and D12, whose \
         Poisson stiffening a wall free across its contour does not have.\n\n\
         | term | VABS | ours, hoop stress-free | error % | ours, hoop strain-free | error % |\n\
         |---|---|---|---|---|---|\n",
        2.0 * PIPE_PLY_THICKNESS / PIPE_MIDLINE_RADIUS,
        agreement.direct,
        agreement.torsion,
        agreement.flap_shear
    );
    for (f, r) in free.iter().zip(&restrained) {
        let _ = writeln!(out, "| {} | {:.5e} | {:.5e} | {:+.1} | {:.5e} | {:+.1} |", f.label, f.vabs, f.ours, percent(f.ours, f.vabs), r.ours, percent(r.ours, r.vabs));
    }
    Ok(out + "\n")
}

/// The paper rotor's spars: each coupled blade and the baseline it is compared with (the
/// antisymmetric blade is pretwisted like `baseline_twisted`).
const ROTOR_BLADES: [(&str, &str); 6] = [
    ("baseline", "baseline"),
    ("baseline_twisted", "baseline_twisted"),
    ("symmetric_a", "baseline"),
    ("symmetric_b", "baseline"),
    ("symmetric_c", "baseline"),
    ("antisymmetric", "baseline_twisted"),
];

/// The paper rotor and the Table 1 test beams under both hoop conditions.
fn hoop_tables() -> Result<String, Box<dyn std::error::Error>> {
    Ok(hoop_stiffness_table()? + &hoop_rotor_table()? + &hoop_table1()?)
}

/// The rotor spars' stiffness, strain-free over stress-free.
fn hoop_stiffness_table() -> Result<String, Box<dyn std::error::Error>> {
    let mut out = format!(
        "### The hoop condition on the paper's rotor and test beams\n\n\
         The same spars with the walls' hoop stresses free (`stress_free`, the default: \
         N_ss = M_ss = 0) and with their hoop strains restrained (`strain_free`: \
         eps_ss = kappa_ss = 0), docs/section.md. Stiffness ratios are strain-free over \
         stress-free; the coupling is the layup's largest normalized term. Rotating \
         frequencies: {} elements, modes about the undeformed blade as in section 2, each blade \
         against its own baseline under the same hoop condition (the paper: {} \
         /rev for the baseline, coupled blades within {}% of it).\n\n\
         | blade | EA ratio | GJ ratio | EI_flap ratio | EI_lag ratio | coupling: stress-free, strain-free |\n\
         |---|---|---|---|---|---|\n",
        super::beam::case_model("baseline")?.sections.len(),
        super::beam::paper_per_rev_text(),
        super::beam::PAPER_COUPLED_FREQUENCY_SPREAD
    );
    let stiffness = |name: &str, hoop| -> Result<_, Box<dyn std::error::Error>> {
        let case = case_with_hoop(name, hoop)?;
        Ok(case.build_section(&case.blade.element_sections[0])?.section.stiffness)
    };
    for (name, _) in ROTOR_BLADES {
        let (f, r) = (stiffness(name, HoopCondition::StressFree)?, stiffness(name, HoopCondition::StrainFree)?);
        let (i, j) =
            PAPER_COUPLINGS.into_iter().max_by(|a, b| f.normalized_coupling(a.0 - 1, a.1 - 1).abs().total_cmp(&f.normalized_coupling(b.0 - 1, b.1 - 1).abs())).unwrap_or((1, 4));
        let coupling = if f.normalized_coupling(i - 1, j - 1).abs() < 1e-3 {
            "none".to_string()
        } else {
            format!("K{i}{j} {:+.3}, {:+.3}", f.normalized_coupling(i - 1, j - 1), r.normalized_coupling(i - 1, j - 1))
        };
        let _ = writeln!(out, "| {name} | {:.3} | {:.3} | {:.3} | {:.3} | {coupling} |", r.ea() / f.ea(), r.gj() / f.gj(), r.ei_flap() / f.ei_flap(), r.ei_lag() / f.ei_lag());
    }
    Ok(out)
}

/// The rotor's fundamental rotating frequencies under both hoop conditions.
fn hoop_rotor_table() -> Result<String, Box<dyn std::error::Error>> {
    use super::beam::rotor_per_rev;
    use crate::beam::BeamModel;
    let mut out = String::from("\n| blade | hoop | flap 1 | lag 1 | torsion 1 | vs its baseline (flap, lag, torsion) |\n|---|---|---|---|---|---|\n");
    for hoop in HoopCondition::ALL {
        let per_rev = |name: &str| -> Result<[f64; 3], Box<dyn std::error::Error>> {
            let f = rotor_per_rev(&BeamModel::from_case(&case_with_hoop(name, hoop)?)?)?;
            Ok(f.map(|v| v.unwrap_or(f64::NAN)))
        };
        for (name, reference) in ROTOR_BLADES {
            let (f, base) = (per_rev(name)?, per_rev(reference)?);
            let diffs = if name == reference {
                let paper = super::beam::BASELINE_PER_REV.map(|(_, v)| v);
                format!("vs paper {:+.1}%, {:+.1}%, {:+.1}%", percent(f[0], paper[0]), percent(f[1], paper[1]), percent(f[2], paper[2]))
            } else {
                format!("{:+.1}%, {:+.1}%, {:+.1}%", percent(f[0], base[0]), percent(f[1], base[1]), percent(f[2], base[2]))
            };
            let _ = writeln!(out, "| {name} | {} | {:.3} | {:.3} | {:.3} | {diffs} |", hoop.name(), f[0], f[1], f[2]);
        }
    }
    Ok(out)
}

/// The Table 1 test beams' largest errors under both hoop conditions.
fn hoop_table1() -> Result<String, Box<dyn std::error::Error>> {
    use super::beam::{TABLE1, Table1Beam, table1_frequencies};
    use crate::beam::BeamModel;
    let mut out = String::new();
    let count = |pick: fn(&Table1Beam) -> &[Option<f64>; 5]| TABLE1.iter().map(|b| pick(b).iter().flatten().count()).sum::<usize>();
    let _ = write!(
        out,
        "\nTable 1 test beams ({} elements, as in section 2): the largest error of each beam against \
         the experiment and against the detailed FEM, and its mode; the last rows over all the \
         modes each reference gives ({} measured, {} computed by the FEM).\n\n",
        super::beam::case_model(TABLE1[0].case)?.sections.len(),
        count(|b| &b.experiment),
        count(|b| &b.detailed_fem)
    );
    out += "| beam | vs exp., stress-free | vs exp., strain-free | vs FEM, stress-free | vs FEM, strain-free |\n\
            |---|---|---|---|---|\n";
    // Errors (%) against [experiment, FEM] for [stress-free, strain-free].
    let mut all: [[Vec<f64>; 2]; 2] = Default::default();
    for beam in &TABLE1 {
        let mut ours = Vec::new();
        for hoop in HoopCondition::ALL {
            ours.push(table1_frequencies(&BeamModel::from_case(&case_with_hoop(beam.case, hoop)?)?)?);
        }
        let mut cells = Vec::new();
        for (r, reference) in [&beam.experiment, &beam.detailed_fem].into_iter().enumerate() {
            for (h, f) in ours.iter().enumerate() {
                cells.push(super::beam::worst_error(f, reference, &mut all[r][h]));
            }
        }
        let _ = writeln!(out, "| `{}` | {} |", beam.case, cells.join(" | "));
    }
    let summary = |f: &dyn Fn(&[f64]) -> f64| all.iter().flatten().map(|e| format!("{:.1}%", f(e))).collect::<Vec<_>>().join(" | ");
    let _ = writeln!(out, "| all: largest \\|error\\| | {} |", summary(&|e| e.iter().fold(0.0, |m, v| v.abs().max(m))));
    let _ = writeln!(out, "| all: mean \\|error\\| | {} |", summary(&|e| e.iter().map(|v| v.abs()).sum::<f64>() / e.len() as f64));
    Ok(out + "\n")
}

/// The README summary's rows of the section stage: check, result.
pub(super) fn summary_rows() -> Result<Vec<[String; 2]>, Box<dyn std::error::Error>> {
    let pipe = pipe_agreement()?;
    Ok(vec![
        ["lamination theory vs Kaw (2006) Ex. 2.6 and 4.2".into(), format!("within {:.2}%", laminate_largest_error())],
        [
            "thick composite pipe vs VABS (Yu & Hodges 2005): EA, EI, GA_y / GJ / GA_z".into(),
            format!("within {:.1}% / {:+.0}% / {:+.0}%", pipe.direct, pipe.torsion, pipe.flap_shear),
        ],
        ["coupling signatures of the paper's five spars and six test beams".into(), "beside the paper's statements".into()],
    ])
}
