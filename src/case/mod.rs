//! Case files: TOML, SI units (angles in degrees where the key says `_deg`), read with serde.
//!
//! A case names its ply materials, its cross-sections and the blade that uses them. Unknown
//! keys, missing keys and out-of-range values are errors that name the file, the key and what
//! was expected. The built-in cases are embedded in the binary and also live in `cases/`.
//! The format is documented in `docs/cases.md`.

mod builtin;
pub mod rotor;
pub mod spanwise;
mod spec;
pub mod vehicle;

use std::collections::BTreeMap;
use std::path::Path;

use std::sync::Arc;

use crate::aero::{Airfoil, C81Table, StallTable, stall_source};
use crate::section::laminate::PlyMaterial;
use crate::section::{Section, SectionMethod};

pub use crate::section::BuiltSection;
pub use builtin::{BUILTIN_CASES, BuiltinCase};
pub use rotor::{AeroTable, AirfoilSpec, RotorSpec};
pub use spanwise::{Pretwist, PropertyTable, SectionTable, SpanwiseTable};
pub use spec::{BladeSpec, RootSpec, SectionSpec};
pub use vehicle::Vehicle;

/// Errors of the case layer; each names where the problem is.
#[derive(Debug, thiserror::Error)]
pub enum CaseError {
    /// The file could not be read.
    #[error("{file}: cannot read the case file: {source}")]
    Io { file: String, source: std::io::Error },
    /// The TOML does not parse, or a key is unknown, missing or of the wrong type.
    #[error("{file}: {message}")]
    Parse { file: String, message: String },
    /// A value parses but is out of range or inconsistent.
    #[error("{file}: `{field}` = {value}: {reason}")]
    Invalid { file: String, field: String, value: String, reason: String },
    /// Neither a built-in case nor an existing file.
    #[error("unknown case `{name}`: not a built-in case (one of: {known}) and not a readable file")]
    Unknown { name: String, known: String },
}

/// The sections of a blade as its case gives them.
#[derive(Clone, Debug, PartialEq)]
pub enum BladeSections {
    /// One section per beam element, root to tip.
    PerElement(Vec<Section>),
    /// Sections at radial stations, to be taken at any radius.
    Table(SectionTable),
}

/// A validated case: what the analyses read.
#[derive(Clone, Debug)]
pub struct Case {
    /// Short name (the built-in name for built-in cases).
    pub name: String,
    /// One-line description.
    pub description: String,
    /// Where the case came from: a file path or `built-in:<name>`.
    pub origin: String,
    /// Ply materials by name.
    pub materials: BTreeMap<String, PlyMaterial>,
    /// Cross-section definitions by name.
    pub sections: BTreeMap<String, SectionSpec>,
    /// The blade (or test beam).
    pub blade: BladeSpec,
    /// The rotor's aerodynamic data (rotor cases; absent for test beams).
    pub rotor: Option<RotorSpec>,
    /// The helicopter around the rotor (rotor cases; absent for test beams).
    pub vehicle: Option<Vehicle>,
}

impl Case {
    /// The case file's text: the embedded text of a built-in case, or the file read again.
    pub fn source_text(&self) -> Result<String, CaseError> {
        let known = || BUILTIN_CASES.iter().map(|c| c.name).collect::<Vec<_>>().join(", ");
        match self.origin.strip_prefix("built-in:") {
            Some(name) => BUILTIN_CASES.iter().find(|c| c.name == name).map(|c| c.text.to_string()).ok_or_else(|| CaseError::Unknown { name: name.to_string(), known: known() }),
            None => std::fs::read_to_string(&self.origin).map_err(|source| CaseError::Io { file: self.origin.clone(), source }),
        }
    }
}

impl Case {
    /// A built-in case by name, or else a case file at that path.
    pub fn resolve(name_or_path: &str) -> Result<Self, CaseError> {
        if let Some(builtin) = BUILTIN_CASES.iter().find(|c| c.name == name_or_path) {
            return Self::from_toml(builtin.text, &format!("built-in:{}", builtin.name));
        }
        let path = Path::new(name_or_path);
        if path.is_file() {
            return Self::load(path);
        }
        Err(CaseError::Unknown { name: name_or_path.to_string(), known: BUILTIN_CASES.iter().map(|c| c.name).collect::<Vec<_>>().join(", ") })
    }

    /// Reads and validates a case file.
    pub fn load(path: &Path) -> Result<Self, CaseError> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|source| CaseError::Io { file: file.clone(), source })?;
        Self::from_toml(&text, &file)
    }

    /// Parses and validates case text; `origin` names it in errors.
    pub fn from_toml(text: &str, origin: &str) -> Result<Self, CaseError> {
        let raw: spec::CaseFile = toml::from_str(text).map_err(|e| CaseError::Parse { file: origin.to_string(), message: e.to_string() })?;
        raw.validate(origin)
    }

    /// The blade's sections: by element, root to tip, or as a spanwise table.
    pub fn blade_sections(&self) -> Result<BladeSections, CaseError> {
        if let Some(table) = &self.blade.properties {
            return Ok(BladeSections::Table(table.resolve(|name| self.build_section(name).map(|built| built.section))?));
        }
        let mut built: BTreeMap<&str, Section> = BTreeMap::new();
        let mut sections = Vec::with_capacity(self.blade.elements);
        for name in &self.blade.element_sections {
            if !built.contains_key(name.as_str()) {
                built.insert(name, self.build_section(name)?.section);
            }
            sections.push(built[name.as_str()].clone());
        }
        Ok(BladeSections::PerElement(sections))
    }

    /// Builds one named section.
    pub fn build_section(&self, name: &str) -> Result<BuiltSection, CaseError> {
        let spec = self.sections.get(name).ok_or_else(|| self.invalid("blade.section", name, "no such section"))?;
        spec.build(name, &self.materials, self.folder()).map_err(|(field, value, reason)| self.invalid(&field, &value, &reason))
    }

    /// The mesh the finite-element analysis uses for section `name`, whichever analysis the
    /// section is computed with (a thin-walled box meshed as the finite-element analysis would
    /// mesh it); `None` for a section given by its stiffness.
    pub fn section_mesh(&self, name: &str) -> Result<Option<crate::section::fe::Mesh>, CaseError> {
        let spec = self.sections.get(name).ok_or_else(|| self.invalid("blade.section", name, "no such section"))?;
        spec.mesh(name, &self.materials, self.folder()).map_err(|(field, value, reason)| self.invalid(&field, &value, &reason))
    }

    /// The dynamic-stall constants of the rotor's section (`[rotor] stall`; docs/aero.md,
    /// section 5), identified at Mach number `mach` from a constants file that names a C81
    /// table; `None` for a case without them.
    pub fn stall_table(&self, mach: f64) -> Result<Option<StallTable>, CaseError> {
        let Some(name) = self.rotor.as_ref().and_then(|r| r.stall.as_deref()) else { return Ok(None) };
        let (table, _) = stall_source::resolve(name, self.folder(), mach).map_err(|reason| self.invalid("rotor.stall", name, &reason))?;
        Ok(Some(table))
    }

    /// The rotor's named airfoils (`[rotor.airfoils]`), each C81 table read from its file
    /// (relative to the case file); empty for a case without them.
    pub fn rotor_airfoils(&self) -> Result<BTreeMap<String, Airfoil>, CaseError> {
        let Some(rotor) = &self.rotor else { return Ok(BTreeMap::new()) };
        rotor
            .airfoils
            .iter()
            .map(|(name, spec)| {
                let airfoil = match spec {
                    AirfoilSpec::Polynomial(coefficients) => Airfoil::Polynomial(*coefficients),
                    AirfoilSpec::C81 { file } => {
                        let field = format!("rotor.airfoils.{name}.file");
                        let path = self.folder().join(file);
                        let text = std::fs::read_to_string(&path).map_err(|e| self.invalid(&field, file, &format!("cannot read {}: {e}", path.display())))?;
                        let table = C81Table::parse(&text, &path.display().to_string()).map_err(|e| self.invalid(&field, file, &e.to_string()))?;
                        Airfoil::Table(Arc::new(table))
                    }
                };
                Ok((name.clone(), airfoil))
            })
            .collect()
    }

    /// The folder the case's files are read from: the case file's, or the working folder for a
    /// built-in case.
    fn folder(&self) -> &Path {
        match self.origin.strip_prefix("built-in:") {
            Some(_) => Path::new("."),
            None => Path::new(&self.origin).parent().unwrap_or(Path::new(".")),
        }
    }

    /// The same case with every box section computed by `method` (the CLI's `--analysis`, the
    /// FMU's `section_analysis`), whatever its own `analysis` key says.
    pub fn with_section_method(mut self, method: SectionMethod) -> Self {
        for spec in self.sections.values_mut() {
            if let SectionSpec::Box { analysis, .. } = spec {
                *analysis = method;
            }
        }
        self
    }

    fn invalid(&self, field: &str, value: &str, reason: &str) -> CaseError {
        CaseError::Invalid { file: self.origin.clone(), field: field.to_string(), value: value.to_string(), reason: reason.to_string() }
    }
}
