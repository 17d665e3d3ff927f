//! The `[rotor]` table of a case: the blade count, the aerodynamic sections along the span and
//! the strip-theory options (docs/cases.md, "The rotor").
//!
//! A rotor has one chord and one polynomial airfoil, or spanwise tables (`[rotor.spanwise]`) of
//! chord, quarter-chord offset and airfoil at radial stations, piecewise linear between them,
//! a repeated station a step, the airfoils named in `[rotor.airfoils]` (a polynomial or a C81
//! table file) and their coefficients blended linearly between stations of different airfoils.

use std::collections::BTreeMap;

use serde::Deserialize;

use super::spanwise::{SpanwiseTable, Stations};
use crate::aero::{PolynomialAirfoil, TipLossModel};

/// A problem found in the table: (field path, value, reason).
type FieldProblem = (String, String, String);

/// `[rotor]` as written.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RotorFile {
    blades: usize,
    chord: f64,
    root_cutout: f64,
    #[serde(default)]
    airfoil: Option<PolynomialAirfoil>,
    #[serde(default = "compressible")]
    compressibility: bool,
    #[serde(default)]
    stall: Option<String>,
    #[serde(default, deserialize_with = "crate::names::deserialize_name")]
    tip_loss: TipLossModel,
    #[serde(default)]
    airfoils: BTreeMap<String, AirfoilSpec>,
    #[serde(default)]
    spanwise: Option<AeroTableFile>,
}

fn compressible() -> bool {
    true
}

/// The rotor of a case: what the aerodynamics needs beyond the blade structure, SI.
#[derive(Clone, Debug, PartialEq)]
pub struct RotorSpec {
    /// Number of blades.
    pub blades: usize,
    /// The reference chord (m): the solidity's, and the chord of a rotor without a chord table.
    pub chord: f64,
    /// Aerodynamic root cutout x_root / R.
    pub root_cutout: f64,
    /// The airfoil of a rotor without an airfoil table (`[rotor] airfoil`).
    pub airfoil: Option<PolynomialAirfoil>,
    /// Prandtl-Glauert compressibility in the quasi-steady strip theory (the default); `false`
    /// evaluates the airfoil at Mach 0, a sensitivity switch (docs/aero.md).
    pub compressibility: bool,
    /// The section's dynamic-stall constants (`--aero dynamic-stall`): `naca0012` or a
    /// constants file relative to the case file (docs/aero.md, section 5); none without the key.
    pub stall: Option<String>,
    /// The tip-loss model of the strip theory, by name (`none`, the default, `prandtl`, or
    /// `prandtl-tip-and-root`).
    pub tip_loss: TipLossModel,
    /// Named airfoils (`[rotor.airfoils]`), for the airfoil column of the spanwise table.
    pub airfoils: BTreeMap<String, AirfoilSpec>,
    /// Spanwise chord, quarter-chord offset and airfoil (`[rotor.spanwise]`), if given.
    pub spanwise: Option<AeroTable>,
}

/// A named airfoil of `[rotor.airfoils]`.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum AirfoilSpec {
    /// Polynomial coefficients, as `[rotor] airfoil`.
    Polynomial(PolynomialAirfoil),
    /// A C81 table file, relative to the case file.
    C81 {
        /// The file.
        file: String,
    },
}

impl RotorFile {
    /// The checked rotor of a blade from `hub_length` to `radius` (m).
    pub(super) fn validate(self, (hub_length, radius): (f64, f64)) -> Result<RotorSpec, FieldProblem> {
        if !(1..=12).contains(&self.blades) {
            return Err(problem("rotor.blades", self.blades, "must be 1 to 12"));
        }
        check_chord("rotor.chord", self.chord, radius)?;
        if !(0.0..1.0).contains(&self.root_cutout) {
            return Err(problem("rotor.root_cutout", self.root_cutout, "must lie in [0, 1)"));
        }
        if let Some(a) = &self.airfoil {
            check_polynomial("rotor.airfoil", a)?;
        }
        for (name, spec) in &self.airfoils {
            match spec {
                AirfoilSpec::Polynomial(coefficients) => check_polynomial(&format!("rotor.airfoils.{name}"), coefficients)?,
                AirfoilSpec::C81 { file } if file.trim().is_empty() => return Err(problem(&format!("rotor.airfoils.{name}.file"), "\"\"", "must name a C81 file")),
                AirfoilSpec::C81 { .. } => {}
            }
        }
        let aerodynamic_root = hub_length.max(self.root_cutout * radius);
        let spanwise = self.spanwise.as_ref().map(|t| t.validate((aerodynamic_root, radius), &self.airfoils)).transpose()?;
        let named = spanwise.as_ref().is_some_and(|t| t.airfoils.is_some());
        match (&self.airfoil, named) {
            (Some(_), true) => {
                return Err(problem("rotor.airfoil", "given", "the spanwise table names the airfoils: give `[rotor] airfoil` or the table's `airfoil` column, not both"));
            }
            (None, false) => return Err(problem("rotor.airfoil", "absent", "give the rotor's airfoil (`[rotor] airfoil`) or an `airfoil` column in `[rotor.spanwise]`")),
            _ => {}
        }
        Ok(RotorSpec {
            blades: self.blades,
            chord: self.chord,
            root_cutout: self.root_cutout,
            airfoil: self.airfoil,
            compressibility: self.compressibility,
            stall: self.stall,
            tip_loss: self.tip_loss,
            airfoils: self.airfoils,
            spanwise,
        })
    }
}

impl RotorSpec {
    /// Solidity `N c / (pi R)` of the reference chord.
    pub fn solidity(&self, radius: f64) -> f64 {
        self.blades as f64 * self.chord / (std::f64::consts::PI * radius)
    }
}

/// `[rotor.spanwise]` as written: stations (m from the rotation axis) and the columns.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct AeroTableFile {
    radius: Vec<f64>,
    #[serde(default)]
    chord: Option<Vec<f64>>,
    #[serde(default)]
    quarter_chord_y: Option<Vec<f64>>,
    #[serde(default)]
    airfoil: Option<Vec<String>>,
}

/// `[rotor.spanwise]` checked: chord, quarter-chord offset and airfoil names at stations.
#[derive(Clone, Debug, PartialEq)]
pub struct AeroTable {
    stations: Stations,
    chord: Option<SpanwiseTable>,
    quarter_chord_y: Option<SpanwiseTable>,
    airfoils: Option<Vec<String>>,
}

impl AeroTable {
    /// The chord at radius `r` (m), if the table gives it.
    pub fn chord_at(&self, r: f64) -> Option<f64> {
        self.chord.as_ref().map(|t| t.at(r))
    }

    /// The quarter chord's offset ahead of the reference axis at radius `r` (m, blade y, + toward
    /// the leading edge): the reference axis lies that far aft of the quarter chord. Zero where
    /// the table does not give it.
    pub fn quarter_chord_y_at(&self, r: f64) -> f64 {
        self.quarter_chord_y.as_ref().map_or(0.0, |t| t.at(r))
    }

    /// The airfoils around radius `r` (m), if the table names them: the inboard station's name,
    /// the outboard station's and the outboard share of the blend.
    pub fn airfoils_at(&self, r: f64) -> Option<(&str, &str, f64)> {
        let names = self.airfoils.as_ref()?;
        let (i, j, t) = self.stations.locate(r);
        Some((&names[i], &names[j], t))
    }

    /// The airfoil names the table uses, in order, each once.
    pub fn airfoil_names(&self) -> Vec<&str> {
        let mut names: Vec<&str> = Vec::new();
        for name in self.airfoils.iter().flatten() {
            if !names.contains(&name.as_str()) {
                names.push(name);
            }
        }
        names
    }
}

impl AeroTableFile {
    /// The table over the aerodynamic span `[from, to]` (m); airfoil names must be among `airfoils`.
    fn validate(&self, (from, to): (f64, f64), airfoils: &BTreeMap<String, AirfoilSpec>) -> Result<AeroTable, FieldProblem> {
        let field = |key: &str| format!("rotor.spanwise.{key}");
        let stations = Stations::new(&field("radius"), self.radius.clone())?;
        let r = stations.radii();
        if !(r[0] <= from && r[r.len() - 1] >= to) {
            let reason = format!("the stations must cover the aerodynamic span, from {from} m (the elastic root or the root cutout, whichever is outboard) to the radius {to} m");
            return Err((field("radius"), format!("{} to {}", r[0], r[r.len() - 1]), reason));
        }
        let n = r.len();
        if self.chord.is_none() && self.quarter_chord_y.is_none() && self.airfoil.is_none() {
            return Err((field("radius"), "given".into(), "the table needs at least one column: chord, quarter_chord_y or airfoil".into()));
        }
        let chord = match &self.chord {
            Some(values) => {
                for (k, &c) in values.iter().enumerate() {
                    check_chord(&format!("{}[{k}]", field("chord")), c, to)?;
                }
                Some(SpanwiseTable::new(&field("chord"), stations.clone(), values.clone())?)
            }
            None => None,
        };
        let quarter_chord_y = self.quarter_chord_y.as_ref().map(|v| SpanwiseTable::new(&field("quarter_chord_y"), stations.clone(), v.clone())).transpose()?;
        if let Some(names) = &self.airfoil {
            if names.len() != n {
                return Err((field("airfoil"), format!("{} values", names.len()), format!("must have one value per station ({n})")));
            }
            for (k, name) in names.iter().enumerate() {
                if !airfoils.contains_key(name) {
                    let known = airfoils.keys().cloned().collect::<Vec<_>>().join(", ");
                    return Err((format!("{}[{k}]", field("airfoil")), format!("\"{name}\""), format!("no such airfoil in [rotor.airfoils] (defined: {known})")));
                }
            }
        }
        Ok(AeroTable { stations, chord, quarter_chord_y, airfoils: self.airfoil.clone() })
    }
}

/// A chord must be positive and below the radius.
fn check_chord(field: &str, chord: f64, radius: f64) -> Result<(), FieldProblem> {
    if chord > 0.0 && chord < radius { Ok(()) } else { Err(problem(field, chord, "must be positive and below the radius")) }
}

/// A polynomial airfoil needs a positive lift slope and finite coefficients.
fn check_polynomial(at: &str, a: &PolynomialAirfoil) -> Result<(), FieldProblem> {
    if !(a.c1.is_finite() && a.c1 > 0.0) {
        return Err(problem(&format!("{at}.c1"), a.c1, "must be positive and finite"));
    }
    for (key, v) in [("c0", a.c0), ("d0", a.d0), ("d1", a.d1), ("d2", a.d2), ("cm0", a.cm0), ("cm1", a.cm1)] {
        if !v.is_finite() {
            return Err(problem(&format!("{at}.{key}"), v, "must be finite"));
        }
    }
    Ok(())
}

fn problem(field: &str, value: impl ToString, reason: impl ToString) -> FieldProblem {
    (field.to_string(), value.to_string(), reason.to_string())
}
