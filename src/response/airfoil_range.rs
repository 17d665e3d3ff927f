//! Where the aerodynamic stations of a periodic response run outside their airfoil tables: a C81
//! table holds its end values beyond its angle and Mach grids, so a station that leaves them
//! takes coefficients the table does not give (docs/cases.md, "The rotor's aerodynamic
//! sections").

use std::f64::consts::TAU;
use std::fmt;

use super::fet::PeriodicResponse;
use crate::aero::{Airfoil, TableRange};
use crate::rotor::blade::{ModalBlade, Operating};

/// Azimuths sampled over the revolution (5 deg).
const SAMPLES: usize = 72;

/// One station's angles of attack and Mach numbers over the revolution beyond its table's grid.
#[derive(Clone, Debug, PartialEq)]
pub struct TableExcursion {
    /// The station's radius r/R.
    pub radius: f64,
    /// The table's name (both names where the station blends two).
    pub table: String,
    /// Smallest and largest angle of attack seen (rad).
    pub alpha: (f64, f64),
    /// Smallest and largest Mach number seen.
    pub mach: (f64, f64),
    /// What the table covers.
    pub range: TableRange,
}

impl fmt::Display for TableExcursion {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let deg = f64::to_degrees;
        write!(
            f,
            "station r/R = {:.3} (airfoil table `{}`) reaches alpha {:.1} to {:.1} deg and Mach {:.3} to {:.3}, beyond the table's alpha {:.1} to {:.1} deg, Mach {:.3} to {:.3}",
            self.radius,
            self.table,
            deg(self.alpha.0),
            deg(self.alpha.1),
            self.mach.0,
            self.mach.1,
            deg(self.range.alpha.0),
            deg(self.range.alpha.1),
            self.range.mach.0,
            self.range.mach.1
        )
    }
}

/// The stations of `blade` whose angle of attack or Mach number along the periodic `response`
/// in flight condition `op` leave their airfoil table's grid, root to tip (stations of
/// polynomial airfoils and inside the root cutout have none).
pub fn table_excursions(blade: &ModalBlade, op: &Operating, response: &PeriodicResponse) -> Vec<TableExcursion> {
    let count = blade.stations().len();
    let (mut alpha, mut mach) = (vec![(f64::INFINITY, f64::NEG_INFINITY); count], vec![(f64::INFINITY, f64::NEG_INFINITY); count]);
    for k in 0..SAMPLES {
        let psi = TAU * k as f64 / SAMPLES as f64;
        let (eta, eta_psi) = response.at(psi);
        let q = blade.state(&eta);
        let mut q_t = vec![0.0; q.len()];
        blade.add_modal(&mut q_t, &eta_psi, blade.beam.omega);
        for (j, (_, _, loads, _)) in blade.section_loads(op, psi, &q, &q_t).into_iter().enumerate() {
            alpha[j] = (alpha[j].0.min(loads.alpha), alpha[j].1.max(loads.alpha));
            mach[j] = (mach[j].0.min(loads.mach), mach[j].1.max(loads.mach));
        }
    }
    let cutout = blade.aero().options.root_cutout * blade.beam.radius;
    blade
        .stations()
        .iter()
        .zip(alpha.into_iter().zip(mach))
        .filter(|(st, _)| st.radius() >= cutout)
        .filter_map(|(st, (alpha, mach))| {
            let range = st.aero().airfoil.table_range()?;
            let outside = |(lo, hi): (f64, f64), (min, max): (f64, f64)| lo < min || hi > max;
            (outside(alpha, range.alpha) || outside(mach, range.mach)).then(|| TableExcursion {
                radius: st.radius() / blade.beam.radius,
                table: table_names(&st.aero().airfoil),
                alpha,
                mach,
                range,
            })
        })
        .collect()
}

/// The names of the tables of `airfoil`, inboard first.
fn table_names(airfoil: &Airfoil) -> String {
    match airfoil {
        Airfoil::Polynomial(_) => "polynomial".into(),
        Airfoil::Table(t) => t.name.trim().to_string(),
        Airfoil::Blend { inboard, outboard, .. } => format!("{} / {}", table_names(inboard), table_names(outboard)),
    }
}
