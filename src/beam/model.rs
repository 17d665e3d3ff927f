//! The discretized rotating blade: geometry, sections per element, root condition, rotor speed.

use super::BeamError;
use super::element::GAUSS_4;
use crate::case::{BladeSections, Case, Pretwist, RootSpec};
use crate::section::Section;

/// The cross-sections of one element at its Gauss points ([`GAUSS_4`]), where the element's
/// energies are integrated.
#[derive(Clone, Debug, PartialEq)]
pub enum ElementSections {
    /// One section over the whole element.
    Uniform(Box<Section>),
    /// A section at each Gauss point, root to tip (a blade of spanwise tables).
    AtGaussPoints(Box<[Section; GAUSS_4.len()]>),
}

impl ElementSections {
    /// The section at Gauss point `point`.
    pub fn at(&self, point: usize) -> &Section {
        match self {
            Self::Uniform(section) => section,
            Self::AtGaussPoints(sections) => &sections[point],
        }
    }

    /// Every distinct section of the element, to edit.
    pub fn each_mut(&mut self) -> impl Iterator<Item = &mut Section> {
        match self {
            Self::Uniform(section) => std::slice::from_mut(section.as_mut()).iter_mut(),
            Self::AtGaussPoints(sections) => sections.iter_mut(),
        }
    }

    /// The mass per length (kg/m) at `xi` in `[0, 1]` along the element: the cubic through the
    /// Gauss points' values, which the Gauss rule integrates as it does the mass matrix.
    fn mass_at(&self, xi: f64) -> f64 {
        match self {
            Self::Uniform(section) => section.inertia.mass_per_length,
            Self::AtGaussPoints(sections) => (0..GAUSS_4.len())
                .map(|i| {
                    let basis: f64 = (0..GAUSS_4.len()).filter(|&j| j != i).map(|j| (xi - GAUSS_4[j].0) / (GAUSS_4[i].0 - GAUSS_4[j].0)).product();
                    basis * sections[i].inertia.mass_per_length
                })
                .sum(),
        }
    }
}

impl From<Section> for ElementSections {
    fn from(section: Section) -> Self {
        Self::Uniform(Box::new(section))
    }
}

/// Boundary condition at the elastic root `x = hub_length` (blade frame).
#[derive(Clone, Debug, PartialEq)]
pub enum RootCondition {
    /// Hingeless: all eight root DOFs fixed.
    Cantilever,
    /// A flap and/or lag hinge at the elastic root, with optional rotational springs (N m/rad)
    /// and a linear lag damper (N m s/rad). A hinge frees the bending slope (`w_b'` flap, `v_b'`
    /// lag); the displacements and the twist stay fixed.
    Hinged {
        /// Free flap slope at the root.
        flap_hinge: bool,
        /// Free lag slope at the root.
        lag_hinge: bool,
        /// Flap hinge spring (N m/rad).
        flap_spring: f64,
        /// Lag hinge spring (N m/rad).
        lag_spring: f64,
        /// Lag damper C (N m s/rad): the moment `-C d(v_b')/dt` on the lag hinge, finite and
        /// not negative, zero without a lag hinge.
        lag_damper: f64,
    },
}

impl RootCondition {
    /// The lag damper C (N m s/rad), zero without one.
    pub fn lag_damper(&self) -> f64 {
        match self {
            RootCondition::Hinged { lag_damper, .. } => *lag_damper,
            RootCondition::Cantilever => 0.0,
        }
    }
}

/// A rotating blade modelled by 19-DOF elements of equal length between the elastic root
/// (`hub_length` from the rotation axis) and the tip (`radius`), in the preconed blade frame.
#[derive(Clone, Debug)]
pub struct BeamModel {
    /// Sections of each element, root to tip.
    pub sections: Vec<ElementSections>,
    /// Rotation axis to blade tip (m).
    pub radius: f64,
    /// Rotation axis to the elastic root, a rigid hub arm (m).
    pub hub_length: f64,
    /// Precone angle beta_p (rad, + up).
    pub precone: f64,
    /// Rigid pitch at 0.75 R, theta_75 (rad, + nose up).
    pub collective: f64,
    /// The built-in twist: `theta_0 = theta_75 + tw(r) - tw(0.75 R)` ([`Pretwist::at`]).
    pub pretwist: Pretwist,
    /// Rotor speed Omega (rad/s).
    pub omega: f64,
    /// Root condition.
    pub root: RootCondition,
    /// The pitch bearing's radius (m from the rotation axis): the control pitch (collective and
    /// cyclic) turns the blade outboard of it ([`Self::control_share`]).
    pub pitch_bearing: f64,
    /// Include the trapeze (tension-torsion) term with `k_A^2 = (EI_flap + EI_lag) / EA` (paper Eq. 1a).
    pub trapeze: bool,
}

impl BeamModel {
    /// A uniform cantilevered, untwisted, unconed blade of `elements` equal elements.
    pub fn uniform(section: Section, elements: usize, radius: f64, hub_length: f64, omega: f64) -> Self {
        Self {
            sections: vec![ElementSections::from(section); elements],
            radius,
            hub_length,
            precone: 0.0,
            collective: 0.0,
            pretwist: Pretwist::Linear(0.0),
            omega,
            root: RootCondition::Cantilever,
            trapeze: true,
            pitch_bearing: hub_length,
        }
    }

    /// The blade of a case: its element sections, geometry, nominal rotor speed and root; zero
    /// collective, trapeze term on.
    pub fn from_case(case: &Case) -> Result<Self, BeamError> {
        let blade = &case.blade;
        let root = match blade.root {
            RootSpec::Cantilever => RootCondition::Cantilever,
            RootSpec::Hinged { flap_hinge, lag_hinge, flap_spring, lag_spring, lag_damper } => RootCondition::Hinged { flap_hinge, lag_hinge, flap_spring, lag_spring, lag_damper },
        };
        let sections = match case.blade_sections()? {
            BladeSections::PerElement(sections) => sections.into_iter().map(ElementSections::from).collect(),
            BladeSections::Table(table) => {
                let l = (blade.radius - blade.hub_length) / blade.elements as f64;
                let at = |e: usize| GAUSS_4.map(|(xi, _)| table.at(blade.hub_length + (e as f64 + xi) * l));
                (0..blade.elements).map(|e| ElementSections::AtGaussPoints(Box::new(at(e)))).collect()
            }
        };
        let model = Self {
            sections,
            radius: blade.radius,
            hub_length: blade.hub_length,
            precone: blade.precone,
            collective: 0.0,
            pretwist: blade.pretwist.clone(),
            omega: blade.omega,
            root,
            trapeze: true,
            pitch_bearing: blade.pitch_bearing,
        };
        model.validate().map_err(|e| match e {
            BeamError::InvalidModel { field, value, reason } if case.blade.properties.is_some() && field.starts_with("sections[") => {
                BeamError::InvalidModel { field: format!("{}: the [blade.properties] section of {field}", case.origin), value, reason }
            }
            other => other,
        })?;
        Ok(model)
    }

    /// Number of elements.
    pub fn elements(&self) -> usize {
        self.sections.len()
    }

    /// Length of the elastic blade, `radius - hub_length` (m).
    pub fn length(&self) -> f64 {
        self.radius - self.hub_length
    }

    /// Length of one element (m).
    pub fn element_length(&self) -> f64 {
        self.length() / self.elements().max(1) as f64
    }

    /// Rigid pitch `theta_0` (rad) and its span rate (rad/m) at `x` from the elastic root, with
    /// the control pitch `collective`.
    pub fn pitch(&self, x: f64) -> (f64, f64) {
        let r = self.hub_length + x;
        (self.rigid_pitch(r, self.collective), self.pretwist.at(r, self.radius).1)
    }

    /// The share of the control pitch that turns the section at radius `r` (m from the
    /// rotation axis): 1 outboard of the pitch bearing, 0 inboard.
    pub fn control_share(&self, r: f64) -> f64 {
        if r >= self.pitch_bearing { 1.0 } else { 0.0 }
    }

    /// Rigid pitch (rad) of the section at radius `r` (m) under the control pitch `control`
    /// (theta_75 plus cyclic): `control share(r) + tw(r) - tw(0.75 R)`.
    pub fn rigid_pitch(&self, r: f64, control: f64) -> f64 {
        control * self.control_share(r) + self.pretwist.at(r, self.radius).0
    }

    /// The section of element `element` at its Gauss point `point`.
    pub fn section(&self, element: usize, point: usize) -> &Section {
        self.sections[element].at(point)
    }

    /// Centrifugal tension of the undeformed blade at `x` from the elastic root,
    /// `cos^2(beta_p) Omega^2 int_x^L m (x_hub + s) ds` (N), with the mass of each element the
    /// cubic through its Gauss points (exact by the Gauss rule over each element's part).
    pub fn centrifugal_tension(&self, x: f64) -> f64 {
        let l = self.element_length();
        let xh = self.hub_length;
        let integral: f64 = self
            .sections
            .iter()
            .enumerate()
            .map(|(e, sec)| {
                let (a, b) = ((e as f64 * l).max(x), (e as f64 + 1.0) * l);
                if b <= a {
                    return 0.0;
                }
                if let ElementSections::Uniform(section) = sec {
                    return section.inertia.mass_per_length * ((xh + b).powi(2) - (xh + a).powi(2)) / 2.0;
                }
                GAUSS_4
                    .iter()
                    .map(|&(t, w)| {
                        let s = a + t * (b - a);
                        w * (b - a) * sec.mass_at(s / l - e as f64) * (xh + s)
                    })
                    .sum()
            })
            .sum();
        self.precone.cos().powi(2) * self.omega * self.omega * integral
    }

    /// The same blade at another rotor speed.
    pub fn at_speed(&self, omega: f64) -> Self {
        Self { omega, ..self.clone() }
    }

    /// Check the parameters; every solver calls this first.
    pub fn validate(&self) -> Result<(), BeamError> {
        let bad = |field: &str, value: f64, reason: &str| Err(BeamError::InvalidModel { field: field.into(), value, reason: reason.into() });
        if self.sections.is_empty() {
            return bad("elements", 0.0, "at least one element");
        }
        if !(self.hub_length >= 0.0 && self.radius > self.hub_length) {
            return bad("radius", self.radius, "must exceed hub_length >= 0");
        }
        if !(self.pitch_bearing >= self.hub_length && self.pitch_bearing < self.radius) {
            return bad("pitch_bearing", self.pitch_bearing, "must lie in [hub_length, radius)");
        }
        for (name, v) in [("omega", self.omega), ("precone", self.precone), ("pretwist", self.pretwist.at(self.radius, self.radius).0), ("collective", self.collective)] {
            if !v.is_finite() {
                return bad(name, v, "must be finite");
            }
        }
        if let RootCondition::Hinged { lag_hinge, lag_damper, .. } = self.root {
            if !(lag_damper.is_finite() && lag_damper >= 0.0) {
                return bad("root.lag_damper", lag_damper, "must be zero or positive and finite");
            }
            if lag_damper != 0.0 && !lag_hinge {
                return bad("root.lag_damper", lag_damper, "needs a lag hinge");
            }
        }
        for (e, element) in self.sections.iter().enumerate() {
            for (point, &(xi, _)) in GAUSS_4.iter().enumerate() {
                let at = format!("sections[{e}] at r = {:.4} m", self.hub_length + (e as f64 + xi) * self.element_length());
                let sec = element.at(point);
                let m = sec.inertia.mass_per_length;
                if !(m > 0.0 && m.is_finite()) {
                    return bad(&format!("{at}: mass_per_length"), m, "must be positive");
                }
                if sec.stiffness.0.iter().any(|k| !k.is_finite()) {
                    return bad(&format!("{at}: stiffness"), f64::NAN, "must be finite");
                }
                if let Some(i) = (0..6).find(|&i| sec.stiffness.0[(i, i)] <= 0.0) {
                    return bad(&format!("{at}: stiffness {}", crate::section::STRAIN_LABELS[i]), sec.stiffness.0[(i, i)], "every direct stiffness must be positive");
                }
            }
        }
        Ok(())
    }
}
