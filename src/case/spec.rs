//! The serde shape of a case file and its validation into [`Case`].

use std::collections::BTreeMap;

use nalgebra::Matrix6;
use serde::Deserialize;

use super::rotor::RotorFile;
use super::spanwise::{Pretwist, PropertiesFile, PropertyTable, TwistFile};
use super::vehicle::Vehicle;
use super::{BuiltSection, Case, CaseError};
use crate::section::box_beam::{BoxWalls, HoopCondition, ThinWalledSection};
use crate::section::inertia::{InertiaTarget, NonstructuralMass};
use crate::section::laminate::{Laminate, PlyMaterial, SectionError};
use crate::section::{Section, SectionDetails, SectionInertia, SectionMethod, SectionStiffness, fe, stacking};

/// A problem found while building a section: (field path, value, reason).
type FieldProblem = (String, String, String);

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct CaseFile {
    name: String,
    description: String,
    #[serde(default)]
    materials: BTreeMap<String, PlyMaterial>,
    sections: BTreeMap<String, SectionSpec>,
    blade: BladeFile,
    #[serde(default)]
    rotor: Option<RotorFile>,
    #[serde(default)]
    vehicle: Option<Vehicle>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct BladeFile {
    radius: f64,
    hub_length: f64,
    #[serde(default)]
    precone_deg: f64,
    #[serde(default)]
    pretwist_deg: Option<f64>,
    #[serde(default)]
    twist: Option<TwistFile>,
    omega: f64,
    elements: usize,
    #[serde(default)]
    section: Option<String>,
    #[serde(default)]
    element_sections: Vec<String>,
    #[serde(default)]
    properties: Option<PropertiesFile>,
    #[serde(default)]
    root: RootSpec,
    #[serde(default)]
    pitch_bearing: Option<f64>,
}

/// The blade (or test beam) of a case, SI, angles in radians.
#[derive(Clone, Debug, PartialEq)]
pub struct BladeSpec {
    /// Rotation axis to tip (m).
    pub radius: f64,
    /// Rotation axis to the elastic root, rigid in between (m).
    pub hub_length: f64,
    /// Precone (rad, + up).
    pub precone: f64,
    /// The built-in twist: linear (`pretwist_deg`, theta_tw over the radius, pitch = ... +
    /// theta_tw (x/R - 0.75)) or a table (`[blade.twist]`).
    pub pretwist: Pretwist,
    /// Nominal rotor speed (rad/s).
    pub omega: f64,
    /// Number of beam elements.
    pub elements: usize,
    /// Section name of each element, root to tip; empty for a blade of spanwise tables.
    pub element_sections: Vec<String>,
    /// The pitch bearing's radius (m from the rotation axis, at a node): the control pitch
    /// turns the blade outboard of it; the elastic root unless given.
    pub pitch_bearing: f64,
    /// The spanwise property table (`[blade.properties]`), if the blade is given by one.
    pub properties: Option<PropertyTable>,
    /// Root condition at the elastic root.
    pub root: RootSpec,
}

/// The blade root at the elastic root (x = hub_length).
#[derive(Clone, Debug, Default, PartialEq, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum RootSpec {
    /// Hingeless: all degrees of freedom fixed.
    #[default]
    Cantilever,
    /// Flap and/or lag hinge, each with an optional rotational spring (N m/rad); the lag hinge
    /// with an optional linear damper (N m s/rad).
    Hinged {
        /// A flap hinge (w' free at the root).
        #[serde(default)]
        flap_hinge: bool,
        /// A lag hinge (v' free at the root).
        #[serde(default)]
        lag_hinge: bool,
        /// Flap hinge spring (N m/rad).
        #[serde(default)]
        flap_spring: f64,
        /// Lag hinge spring (N m/rad).
        #[serde(default)]
        lag_spring: f64,
        /// Lag damper (N m s/rad): the moment `-C d(v_b')/dt` on the lag hinge; needs
        /// `lag_hinge`.
        #[serde(default)]
        lag_damper: f64,
    },
}

/// How a cross-section is given.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum SectionSpec {
    /// A thin-walled rectangular box of four laminated walls.
    Box {
        /// Ply material name (from `[materials]`).
        material: String,
        /// Outer chordwise width (m).
        width: f64,
        /// Outer flapwise depth (m).
        depth: f64,
        /// Stacking of the upper wall (ply angles positive toward the leading edge).
        top: String,
        /// Stacking of the lower wall (positive toward the leading edge).
        bottom: String,
        /// Stacking of the trailing-edge wall (positive toward the bottom).
        right: String,
        /// Stacking of the leading-edge wall (positive toward the bottom).
        left: String,
        /// Non-structural masses.
        #[serde(default)]
        nonstructural: Vec<NonstructuralMass>,
        /// Totals to reach by one more non-structural mass.
        #[serde(default)]
        fill_to: Option<InertiaTarget>,
        /// The walls' hoop condition, `"stress_free"` (default) or `"strain_free"`
        /// (docs/section.md).
        #[serde(default, deserialize_with = "hoop_condition")]
        hoop: HoopCondition,
        /// The section analysis, `"thin-walled"` (default) or `"finite-element"`
        /// (docs/section.md); the hoop condition applies to the thin-walled one only.
        #[serde(default, deserialize_with = "section_method")]
        analysis: SectionMethod,
    },
    /// An airfoil section meshed from its contour, skin segments and webs for the
    /// finite-element analysis (`section::fe::airfoil_section`, docs/cases.md).
    Airfoil(Box<fe::airfoil_section::AirfoilSection>),
    /// A section read from a mesh file for the finite-element analysis
    /// (`section::fe::mesh_file`, docs/cases.md).
    Mesh {
        /// The mesh file, beside the case file: Gmsh `.msh` 4.1 ASCII if it ends in `.msh`,
        /// else the plain format.
        file: String,
        /// A Gmsh file's physical groups: their materials and angles.
        #[serde(default)]
        gmsh: Option<fe::mesh_file::GmshGroups>,
        /// Non-structural masses.
        #[serde(default)]
        nonstructural: Vec<NonstructuralMass>,
    },
    /// A 6x6 stiffness given directly.
    Matrix {
        /// Rows of the symmetric stiffness, in the order of `section::STRAIN_LABELS` (SI).
        stiffness: [[f64; 6]; 6],
        /// Torsion warping rigidity (N m^4).
        #[serde(default)]
        warping_rigidity: f64,
        /// Mass properties.
        inertia: SectionInertia,
    },
    /// An uncoupled section from its engineering constants (SI).
    Isotropic {
        /// EA (N).
        ea: f64,
        /// GA_y, chordwise shear (N).
        ga_y: f64,
        /// GA_z, flapwise shear (N).
        ga_z: f64,
        /// GJ (N m^2).
        gj: f64,
        /// EI_flap (N m^2).
        ei_flap: f64,
        /// EI_lag (N m^2).
        ei_lag: f64,
        /// Torsion warping rigidity (N m^4).
        #[serde(default)]
        warping_rigidity: f64,
        /// Mass properties.
        inertia: SectionInertia,
    },
}

/// The `hoop` key of a box section, with an error that names the key and the valid names.
fn section_method<'de, D: serde::Deserializer<'de>>(deserializer: D) -> Result<SectionMethod, D::Error> {
    let name = String::deserialize(deserializer)?;
    SectionMethod::from_name(&name).map_err(serde::de::Error::custom)
}

fn hoop_condition<'de, D: serde::Deserializer<'de>>(deserializer: D) -> Result<HoopCondition, D::Error> {
    let name = String::deserialize(deserializer)?;
    HoopCondition::from_name(&name).map_err(serde::de::Error::custom)
}

fn problem(field: String, value: impl ToString, reason: impl ToString) -> FieldProblem {
    (field, value.to_string(), reason.to_string())
}

/// `value` must be finite and above zero (a length, a modulus, a density, a mass).
fn positive(field: String, value: f64) -> Result<(), FieldProblem> {
    if value.is_finite() && value > 0.0 { Ok(()) } else { Err(problem(field, value, "must be positive and finite")) }
}

/// `value` must be finite and not below zero (a spring, a radius of gyration, an added mass).
fn non_negative(field: String, value: f64) -> Result<(), FieldProblem> {
    if value.is_finite() && value >= 0.0 { Ok(()) } else { Err(problem(field, value, "must be zero or positive and finite")) }
}

/// `value` must be a finite number (an offset, a coefficient).
fn finite(field: String, value: f64) -> Result<(), FieldProblem> {
    if value.is_finite() { Ok(()) } else { Err(problem(field, value, "must be a finite number")) }
}

/// A section-layer error as a problem of the field under `prefix` it names.
fn section_problem(prefix: &str, error: SectionError) -> FieldProblem {
    match error {
        SectionError::Material { field, value, reason } => problem(format!("{prefix}.{field}"), value, reason),
        SectionError::Geometry { field, value, reason } | SectionError::Inertia { field, value, reason } => problem(format!("{prefix}.{field}"), value, reason),
        SectionError::Stacking(e) => problem(prefix.to_string(), format!("\"{}\"", e.input), e),
    }
}

impl CaseFile {
    pub(super) fn validate(self, origin: &str) -> Result<Case, CaseError> {
        let invalid = |(field, value, reason): FieldProblem| CaseError::Invalid { file: origin.to_string(), field, value, reason };
        for (name, material) in &self.materials {
            material.validate().map_err(|e| invalid(section_problem(&format!("materials.{name}"), e)))?;
        }
        let blade = self.blade.validate(&self.sections).map_err(invalid)?;
        let rotor = self.rotor.map(|rotor| rotor.validate((blade.hub_length, blade.radius))).transpose().map_err(invalid)?;
        if let Some(vehicle) = &self.vehicle {
            vehicle.validate().map_err(|(field, value, reason)| invalid(problem(format!("vehicle.{field}"), value, reason)))?;
        }
        Ok(Case {
            name: self.name,
            description: self.description,
            origin: origin.to_string(),
            materials: self.materials,
            sections: self.sections,
            blade,
            rotor,
            vehicle: self.vehicle,
        })
    }
}

impl BladeFile {
    fn validate(self, sections: &BTreeMap<String, SectionSpec>) -> Result<BladeSpec, FieldProblem> {
        positive("blade.radius".into(), self.radius)?;
        positive("blade.omega".into(), self.omega)?;
        if let RootSpec::Hinged { lag_hinge, flap_spring, lag_spring, lag_damper, .. } = self.root {
            non_negative("blade.root.flap_spring".into(), flap_spring)?;
            non_negative("blade.root.lag_spring".into(), lag_spring)?;
            non_negative("blade.root.lag_damper".into(), lag_damper)?;
            if lag_damper != 0.0 && !lag_hinge {
                return Err(problem("blade.root.lag_damper".into(), lag_damper, "needs a lag hinge (`lag_hinge = true`)"));
            }
        }
        if !(self.hub_length >= 0.0 && self.hub_length < self.radius) {
            return Err(problem("blade.hub_length".into(), self.hub_length, "must lie in [0, radius)"));
        }
        if self.elements == 0 || self.elements > 200 {
            return Err(problem("blade.elements".into(), self.elements, "must be 1 to 200"));
        }
        for (field, deg) in [("precone_deg", self.precone_deg), ("pretwist_deg", self.pretwist_deg.unwrap_or(0.0))] {
            if !(deg.is_finite() && deg.abs() <= 45.0) {
                return Err(problem(format!("blade.{field}"), deg, "must lie within -45 and 45 degrees"));
            }
        }
        let pretwist = match (&self.twist, self.pretwist_deg) {
            (Some(_), Some(deg)) => return Err(problem("blade.pretwist_deg".into(), deg, "give the twist either linear (`pretwist_deg`) or as a `[blade.twist]` table, not both")),
            (Some(table), None) => Pretwist::Table(table.validate((self.hub_length, self.radius))?),
            (None, deg) => Pretwist::Linear(deg.unwrap_or(0.0).to_radians()),
        };
        let (element_sections, properties) = match &self.properties {
            Some(table) => {
                if self.section.is_some() || !self.element_sections.is_empty() {
                    let field = if self.section.is_some() { "blade.section" } else { "blade.element_sections" };
                    return Err(problem(field.into(), "given", "a blade of `[blade.properties]` takes its sections from the table: give one or the other"));
                }
                (Vec::new(), Some(table.validate((self.hub_length, self.radius), sections)?))
            }
            None => (self.element_sections_by_name(sections)?, None),
        };
        let pitch_bearing = self.pitch_bearing()?;
        Ok(BladeSpec {
            radius: self.radius,
            hub_length: self.hub_length,
            pitch_bearing,
            precone: self.precone_deg.to_radians(),
            pretwist,
            omega: self.omega,
            elements: self.elements,
            element_sections,
            properties,
            root: self.root,
        })
    }
}

impl BladeFile {
    /// The pitch bearing's radius (m): the elastic root unless given, else a node of the
    /// elements inboard of the tip, so that every element turns with the control pitch or
    /// not as a whole.
    fn pitch_bearing(&self) -> Result<f64, FieldProblem> {
        let Some(r) = self.pitch_bearing else { return Ok(self.hub_length) };
        let l = (self.radius - self.hub_length) / self.elements as f64;
        let node = ((r - self.hub_length) / l).round();
        let at_node = r.is_finite() && (0.0..self.elements as f64).contains(&node) && (self.hub_length + node * l - r).abs() <= 1e-9 * self.radius;
        if !at_node {
            let nodes = (0..self.elements).map(|k| format!("{:.6}", self.hub_length + k as f64 * l)).collect::<Vec<_>>().join(", ");
            return Err(problem("blade.pitch_bearing".into(), r, format!("must be a node inboard of the tip, m from the rotation axis: one of {nodes}")));
        }
        Ok(self.hub_length + node * l)
    }

    /// The section name of each element: `section` for all, or `element_sections` one by one,
    /// each defined under `[sections]`.
    fn element_sections_by_name(&self, sections: &BTreeMap<String, SectionSpec>) -> Result<Vec<String>, FieldProblem> {
        let names = match (&self.section, self.element_sections.len()) {
            (None, 0) => {
                return Err(problem("blade.section".into(), "absent", "give the blade's sections by `section` (or `element_sections`), or by a `[blade.properties]` table"));
            }
            (Some(name), 0) => vec![name.clone(); self.elements],
            (_, n) if n == self.elements => self.element_sections.clone(),
            (_, n) => return Err(problem("blade.element_sections".into(), n, format!("must list one section per element ({})", self.elements))),
        };
        let named = self.section.iter().map(|name| ("blade.section".to_string(), name));
        let listed = self.element_sections.iter().enumerate().map(|(i, name)| (format!("blade.element_sections[{i}]"), name));
        for (field, name) in named.chain(listed) {
            if !sections.contains_key(name) {
                let known = sections.keys().cloned().collect::<Vec<_>>().join(", ");
                return Err(problem(field, format!("\"{name}\""), format!("no such section (defined: {known})")));
            }
        }
        Ok(names)
    }
}

impl SectionSpec {
    /// Builds the section; `name` is its key under `[sections]`.
    /// Files it names (an airfoil's coordinate file) are read relative to `folder`.
    pub(super) fn build(&self, name: &str, materials: &BTreeMap<String, PlyMaterial>, folder: &std::path::Path) -> Result<BuiltSection, FieldProblem> {
        let field = |key: &str| format!("sections.{name}.{key}");
        match self {
            SectionSpec::Box { material: material_name, width, depth, top, bottom, right, left, nonstructural, fill_to, hoop, analysis } => {
                let walls = box_walls(name, materials, material_name, [top, bottom, right, left])?;
                let (stiffness, warping_rigidity, structural, details) = match analysis {
                    SectionMethod::ThinWalled => {
                        let geometry = ThinWalledSection::rectangular_box(*width, *depth, walls).map_err(|e| section_problem(&format!("sections.{name}"), e))?.with_hoop(*hoop);
                        let analysis = geometry.analyse().map_err(|e| problem(field("type"), "box", e))?;
                        (analysis.stiffness.clone(), analysis.warping_rigidity, geometry.structural_mass(), SectionDetails::ThinWalled(Box::new(analysis)))
                    }
                    SectionMethod::FiniteElement => {
                        let mesh = box_mesh(name, (*width, *depth), &walls, material_name)?;
                        let analysis = fe::analyse(&mesh).map_err(|e| problem(field("analysis"), "\"finite-element\"", e))?;
                        (analysis.stiffness.clone(), analysis.warping_rigidity, analysis.mass, SectionDetails::FiniteElement(Box::new((mesh, analysis))))
                    }
                };
                if !stiffness.0.iter().all(|k| k.is_finite()) {
                    return Err(problem(
                        field("material"),
                        format!("\"{material_name}\""),
                        "the section stiffness overflows: check the material's moduli (Pa) and the section's dimensions (m)",
                    ));
                }
                let mut moments = structural;
                for (k, mass) in nonstructural.iter().enumerate() {
                    check_nonstructural(&field(&format!("nonstructural[{k}]")), mass)?;
                    moments = moments + mass.moments();
                }
                if let Some(target) = fill_to {
                    check_fill_to(&field("fill_to"), target)?;
                    moments = moments + target.filler(&moments).map_err(|e| section_problem(&field("fill_to"), e))?.moments();
                }
                let section = Section { stiffness, warping_rigidity, inertia: moments.inertia() };
                Ok(BuiltSection { section, analysis: Some(details) })
            }
            SectionSpec::Airfoil(airfoil) => {
                let mesh = airfoil_mesh(name, airfoil, folder)?;
                let analysis = fe::analyse(&mesh).map_err(|e| section_problem(&format!("sections.{name}"), e))?;
                let moments = analysis.mass + airfoil.nonstructural_moments();
                let section = Section { stiffness: analysis.stiffness.clone(), warping_rigidity: analysis.warping_rigidity, inertia: moments.inertia() };
                Ok(BuiltSection { section, analysis: Some(SectionDetails::FiniteElement(Box::new((mesh, analysis)))) })
            }
            SectionSpec::Mesh { file, gmsh, nonstructural } => {
                let mesh = file_mesh(name, file, gmsh.as_ref(), folder)?;
                let analysis = fe::analyse(&mesh).map_err(|e| section_problem(&format!("sections.{name}"), e))?;
                let mut moments = analysis.mass;
                for (k, mass) in nonstructural.iter().enumerate() {
                    check_nonstructural(&field(&format!("nonstructural[{k}]")), mass)?;
                    moments = moments + mass.moments();
                }
                let section = Section { stiffness: analysis.stiffness.clone(), warping_rigidity: analysis.warping_rigidity, inertia: moments.inertia() };
                Ok(BuiltSection { section, analysis: Some(SectionDetails::FiniteElement(Box::new((mesh, analysis)))) })
            }
            SectionSpec::Matrix { stiffness, warping_rigidity, inertia } => {
                for (i, row) in stiffness.iter().enumerate() {
                    for (j, v) in row.iter().enumerate() {
                        finite(field(&format!("stiffness[{i}][{j}]")), *v)?;
                    }
                }
                let k = Matrix6::from_fn(|i, j| stiffness[i][j]);
                direct_section(name, SectionStiffness(k), *warping_rigidity, inertia)
            }
            SectionSpec::Isotropic { ea, ga_y, ga_z, gj, ei_flap, ei_lag, warping_rigidity, inertia } => {
                for (key, v) in [("ea", ea), ("ga_y", ga_y), ("ga_z", ga_z), ("gj", gj), ("ei_flap", ei_flap), ("ei_lag", ei_lag)] {
                    positive(field(key), *v)?;
                }
                let k = SectionStiffness::isotropic(*ea, *ga_y, *ga_z, *gj, *ei_flap, *ei_lag);
                direct_section(name, k, *warping_rigidity, inertia)
            }
        }
    }

    /// The mesh the finite-element analysis uses for the section (`name` its key under
    /// `[sections]`), whichever analysis the section is computed with; `None` for a section
    /// given by its stiffness.
    pub(super) fn mesh(&self, name: &str, materials: &BTreeMap<String, PlyMaterial>, folder: &std::path::Path) -> Result<Option<fe::Mesh>, FieldProblem> {
        match self {
            SectionSpec::Box { material, width, depth, top, bottom, right, left, .. } => {
                let walls = box_walls(name, materials, material, [top, bottom, right, left])?;
                Ok(Some(box_mesh(name, (*width, *depth), &walls, material)?))
            }
            SectionSpec::Airfoil(airfoil) => Ok(Some(airfoil_mesh(name, airfoil, folder)?)),
            SectionSpec::Mesh { file, gmsh, .. } => Ok(Some(file_mesh(name, file, gmsh.as_ref(), folder)?)),
            SectionSpec::Matrix { .. } | SectionSpec::Isotropic { .. } => Ok(None),
        }
    }
}

/// The walls of box section `name` of ply material `material_name` from their stacking
/// strings `[top, bottom, right, left]`.
fn box_walls(name: &str, materials: &BTreeMap<String, PlyMaterial>, material_name: &str, stackings: [&String; 4]) -> Result<BoxWalls, FieldProblem> {
    let field = |key: &str| format!("sections.{name}.{key}");
    let material = materials.get(material_name).ok_or_else(|| {
        let known = materials.keys().cloned().collect::<Vec<_>>().join(", ");
        problem(field("material"), format!("\"{material_name}\""), format!("no such material (defined: {known})"))
    })?;
    let laminate = |key: &str, text: &str| -> Result<Laminate, FieldProblem> {
        let degrees = stacking::parse(text).map_err(|e| problem(field(key), format!("\"{text}\""), e))?;
        Ok(Laminate { material: material.clone(), angles: degrees.iter().map(|d| d.to_radians()).collect() })
    };
    let [top, bottom, right, left] = stackings;
    Ok(BoxWalls { top: laminate("top", top)?, bottom: laminate("bottom", bottom)?, right: laminate("right", right)?, left: laminate("left", left)? })
}

/// The finite-element mesh of box section `name` of outer `(width, depth)`.
fn box_mesh(name: &str, (width, depth): (f64, f64), walls: &BoxWalls, material_name: &str) -> Result<fe::Mesh, FieldProblem> {
    let contour =
        fe::box_section::box_contour(width, depth, walls, material_name, fe::box_section::BoxResolution::default()).map_err(|e| section_problem(&format!("sections.{name}"), e))?;
    fe::contour::mesh(&contour).map_err(|e| section_problem(&format!("sections.{name}"), e))
}

/// The mesh of airfoil section `name`, its contour file (if any) in `folder`.
fn airfoil_mesh(name: &str, airfoil: &fe::airfoil_section::AirfoilSection, folder: &std::path::Path) -> Result<fe::Mesh, FieldProblem> {
    airfoil.mesh(folder).map_err(|e| problem(format!("sections.{name}.contour"), format!("\"{}\"", airfoil.contour), e))
}

/// The mesh of section `name` read from `file` in `folder` (a Gmsh file with its `gmsh` groups).
fn file_mesh(name: &str, file: &str, gmsh: Option<&fe::mesh_file::GmshGroups>, folder: &std::path::Path) -> Result<fe::Mesh, FieldProblem> {
    let field = |key: &str| format!("sections.{name}.{key}");
    let path = folder.join(file);
    let named = path.display().to_string();
    let text = fe::file_error::read(&path).map_err(|e| problem(field("file"), format!("\"{file}\""), e))?;
    match (file.ends_with(".msh"), gmsh) {
        (true, Some(groups)) => fe::mesh_file::parse_gmsh(&text, &named, groups),
        (true, None) => return Err(problem(field("gmsh"), "absent", "a Gmsh mesh needs its physical groups' materials and angles")),
        (false, _) => fe::mesh_file::parse_plain(&text, &named),
    }
    .map_err(|e| problem(field("file"), format!("\"{file}\""), e))
}

fn direct_section(name: &str, stiffness: SectionStiffness, warping_rigidity: f64, inertia: &SectionInertia) -> Result<BuiltSection, FieldProblem> {
    let field = |key: &str| format!("sections.{name}.{key}");
    let k = &stiffness.0;
    let scale = k.diagonal().abs().max();
    if (k - k.transpose()).abs().max() > 1e-12 * scale {
        return Err(problem(field("stiffness"), "", "must be symmetric"));
    }
    if k.cholesky().is_none() {
        return Err(problem(field("stiffness"), "", "must be positive definite (every diagonal term positive, couplings bounded)"));
    }
    non_negative(field("warping_rigidity"), warping_rigidity)?;
    positive(field("inertia.mass_per_length"), inertia.mass_per_length)?;
    non_negative(field("inertia.km1"), inertia.km1)?;
    non_negative(field("inertia.km2"), inertia.km2)?;
    finite(field("inertia.cg_y"), inertia.cg_y)?;
    finite(field("inertia.cg_z"), inertia.cg_z)?;
    Ok(BuiltSection { section: Section { stiffness, warping_rigidity, inertia: inertia.clone() }, analysis: None })
}

/// A non-structural mass: a mass per length not below zero, then [`check_radii_and_position`].
fn check_nonstructural(at: &str, m: &NonstructuralMass) -> Result<(), FieldProblem> {
    non_negative(format!("{at}.mass_per_length"), m.mass_per_length)?;
    check_radii_and_position(at, [m.km1, m.km2], [m.y, m.z])
}

/// Inertia totals to fill to: a positive mass per length, then [`check_radii_and_position`].
fn check_fill_to(at: &str, t: &InertiaTarget) -> Result<(), FieldProblem> {
    positive(format!("{at}.mass_per_length"), t.mass_per_length)?;
    check_radii_and_position(at, [t.km1, t.km2], [t.y, t.z])
}

/// Radii of gyration `km1, km2` not below zero and a finite position `y, z` (m).
fn check_radii_and_position(at: &str, [km1, km2]: [f64; 2], [y, z]: [f64; 2]) -> Result<(), FieldProblem> {
    non_negative(format!("{at}.km1"), km1)?;
    non_negative(format!("{at}.km2"), km2)?;
    finite(format!("{at}.y"), y)?;
    finite(format!("{at}.z"), z)
}
