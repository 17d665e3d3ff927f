//! The UH-60A blade (the built-in case `uh60a`, docs/uh60a.md): its rotating frequencies beside
//! Bowen-Davies's computed fan plot (PhD thesis, University of Maryland; as digitized in the
//! SONATA repository), the choice between the two property sources' bending stiffness, and a
//! wind-tunnel trim at mu = 0.3, C_T/sigma = 0.09.

use std::error::Error;

use super::beam::frequency_of;
use super::percent;
use crate::beam::{BeamModel, ModeLabel, modes};
use crate::case::Case;
use crate::trim::coupled::{TrimProblem, TunnelTarget, WindTunnel};
use crate::trim::solver::NewtonOptions;

/// Bowen-Davies's fan plot: rotor speed over nominal, then the frequencies (Hz) of the modes of
/// [`BOWEN_DAVIES_MODES`].
const BOWEN_DAVIES: &str = include_str!("data/uh60a/fanplot_uh60a_bowen-davies-PhD.txt");

/// The digitized columns as our modes. The column named `f4` (17.5 Hz at rest, 21.0 Hz at full
/// speed: an in-plane mode's small centrifugal stiffening) is the second lag mode, and `f5`
/// (21.0 to 33.8 Hz) the fourth flap mode.
const BOWEN_DAVIES_MODES: [(&str, ModeLabel, usize); 7] = [
    ("l1", ModeLabel::Lag, 1),
    ("f1", ModeLabel::Flap, 1),
    ("f2", ModeLabel::Flap, 2),
    ("f3", ModeLabel::Flap, 3),
    ("f4", ModeLabel::Lag, 2),
    ("t1", ModeLabel::Torsion, 1),
    ("f5", ModeLabel::Flap, 4),
];

/// The rotor speeds (fractions of nominal) the table compares.
const SPEEDS: [f64; 3] = [0.0, 0.5, 1.0];

/// The same case with EI flap and EI lag from Davis's tables (`scripts/uh60a_case.py
/// --stiffness davis`), the other source of the comparison.
const DAVIS_EI: &str = include_str!("data/uh60a/uh60a_davis_ei.toml");

/// Modes computed at each speed.
const MODE_COUNT: usize = 10;

/// The trim of the document: advance ratio, blade loading, shaft tilt (deg, + forward).
const TRIM: (f64, f64, f64) = (0.3, 0.09, 4.0);

/// One row of Bowen-Davies's fan plot: the speed fraction and the seven frequencies (Hz).
type FanRow = (f64, [f64; 7]);

/// Bowen-Davies's rows.
fn bowen_davies() -> Result<Vec<FanRow>, Box<dyn Error>> {
    BOWEN_DAVIES
        .lines()
        .skip(1)
        .filter(|l| !l.trim().is_empty())
        .map(|line| {
            let v = line.split(',').map(|x| x.trim().parse::<f64>()).collect::<Result<Vec<_>, _>>()?;
            Ok((v[0], std::array::from_fn(|k| v[k + 1])))
        })
        .collect()
}

/// The fan figure of section 7, written beside the document by `flexrotor validate`.
pub const FAN_FILE: &str = "fan_uh60a.svg";

/// Speed fractions of the figure's curves: 0 to 110% of nominal by 5%.
const FAN_STEPS: usize = 22;

/// Our fan diagram of the UH-60A beside Bowen-Davies's digitized points.
#[derive(Clone, Debug, PartialEq)]
pub struct FanComparison {
    /// The nominal rotor speed (rad/s).
    pub omega: f64,
    /// Rotor speeds of our curves, fractions of nominal.
    pub fractions: Vec<f64>,
    /// One entry per mode Bowen-Davies digitized.
    pub modes: Vec<FanMode>,
}

/// One mode of the [`FanComparison`].
#[derive(Clone, Debug, PartialEq)]
pub struct FanMode {
    /// Its dominant motion (as `modes` labels them).
    pub label: ModeLabel,
    /// Its index among the modes of that motion, from 1.
    pub index: usize,
    /// Our frequency (Hz) at each of the fractions, NaN where no mode has the label.
    pub ours: Vec<f64>,
    /// Bowen-Davies's points: speed fraction, frequency (Hz).
    pub reference: Vec<(f64, f64)>,
}

/// The UH-60A fan diagram of the built-in case beside Bowen-Davies's: each mode labelled at
/// rest and tracked from there by its shape ([`modes::sweep`]), so that a curve stays one mode
/// where coupled modes trade their dominant motion (the labels are then those at rest, which
/// near 20 Hz, where the fourth flap and first torsion modes lie close, need not be the
/// digitizer's).
pub fn fan_comparison() -> Result<FanComparison, Box<dyn Error>> {
    let model = BeamModel::from_case(&Case::resolve("uh60a")?)?;
    let fractions: Vec<f64> = (0..=FAN_STEPS).map(|k| 1.1 * k as f64 / FAN_STEPS as f64).collect();
    let speeds: Vec<f64> = fractions.iter().map(|f| f * model.omega).collect();
    let sets = modes::sweep(&model, &speeds, MODE_COUNT, false)?;
    let reference = bowen_davies()?;
    let modes = BOWEN_DAVIES_MODES
        .iter()
        .enumerate()
        .map(|(k, &(_, label, index))| FanMode {
            label,
            index,
            ours: sets.iter().map(|set| set.modes.iter().find(|m| m.label == label && m.index == index).map_or(f64::NAN, |m| m.frequency_hz())).collect(),
            reference: reference.iter().map(|(x, f)| (*x, f[k])).collect(),
        })
        .collect();
    Ok(FanComparison { omega: model.omega, fractions, modes })
}

/// Our frequency (Hz) of each of [`BOWEN_DAVIES_MODES`] at `fraction` of the nominal speed.
fn ours(model: &BeamModel, fraction: f64) -> Result<[Option<f64>; 7], Box<dyn Error>> {
    let set = modes::normal_modes(&model.at_speed(fraction * model.omega), MODE_COUNT, false)?;
    Ok(BOWEN_DAVIES_MODES.map(|(_, label, index)| frequency_of(&set, label, index)))
}

/// Section 7 of the validation document.
pub(super) fn markdown() -> Result<String, Box<dyn Error>> {
    let model = BeamModel::from_case(&Case::resolve("uh60a")?)?;
    let davis = BeamModel::from_case(&Case::from_toml(DAVIS_EI, "uh60a_davis_ei.toml")?)?;
    let reference = bowen_davies()?;
    let row_at = |fraction: f64| reference.iter().find(|(x, _)| (x - fraction).abs() < 1e-9).map(|(_, f)| *f).ok_or("no Bowen-Davies row at that speed");
    let mut out = String::from(
        "## 7. The UH-60A blade\n\n\
         The built-in `uh60a` (docs/uh60a.md: Davis's property tables, EI flap and EI lag from the Dymore file after Yeo, hinged at 0.381 m, 20 elements, no lag damper) \
         against the fan plot computed by Bowen-Davies (PhD thesis, University of Maryland; another code's result, digitized). Frequencies in Hz, modes about the undeformed blade \
         without Coriolis terms. The last column has EI flap and EI lag from Davis's tables instead (NASA CR-166155, 1981).\n\n\
         | mode | speed | Bowen-Davies | ours | error | ours, Davis EI | error |\n|---|---|---|---|---|---|---|\n",
    );
    let mut worst_at_rest: (f64, f64) = (0.0, 0.0);
    for fraction in SPEEDS {
        let (bd, a, b) = (row_at(fraction)?, ours(&model, fraction)?, ours(&davis, fraction)?);
        for (k, (name, _, _)) in BOWEN_DAVIES_MODES.iter().enumerate() {
            let cell = |f: Option<f64>| f.map_or_else(|| ("-".to_string(), "-".to_string()), |f| (format!("{f:.3}"), format!("{:+.1}%", percent(f, bd[k]))));
            let ((fa, ea), (fb, eb)) = (cell(a[k]), cell(b[k]));
            out += &format!("| {name} | {:.0}% | {:.3} | {fa} | {ea} | {fb} | {eb} |\n", 100.0 * fraction, bd[k]);
            if fraction == 0.0 && k == 2 {
                worst_at_rest = (a[k].map_or(f64::NAN, |f| percent(f, bd[k])), b[k].map_or(f64::NAN, |f| percent(f, bd[k])));
            }
        }
    }
    let mid = model.elements() / 2;
    let ratio = |k: fn(&crate::section::SectionStiffness) -> f64| k(&davis.section(mid, 0).stiffness) / k(&model.section(mid, 0).stiffness);
    let at_rest = row_at(0.0)?;
    out += &format!(
        "\nAt mid-span Davis's EI flap is {:.2} and his EI lag {:.2} times the Dymore file's. The second flap mode at rest depends on EI and the mass only: \
         with the Dymore EI it is {:+.1}% from Bowen-Davies, with Davis's {:+.1}%; the case takes the Dymore (Yeo) stiffness. This settles which set the \
         Maryland model used more than which is physical (docs/uh60a.md). At rest Bowen-Davies has {:.2} Hz lag and {:.2} Hz flap where our free hinges \
         give 0: their model has a lag damper, and the digitized points at zero speed may not be exact. At full speed the second lag, third flap and first \
         torsion modes are close and strongly coupled, so which is which is a matter of labels there, and with Davis's EI the labels by dominant \
         motion differ further from the digitizer's.\n\n\
         ![UH-60A fan diagram: our modes (lines, each labelled at rest and tracked by its shape) and Bowen-Davies's digitized points (markers)]({FAN_FILE})\n\n",
        ratio(crate::section::SectionStiffness::ei_flap),
        ratio(crate::section::SectionStiffness::ei_lag),
        worst_at_rest.0,
        worst_at_rest.1,
        at_rest[0],
        at_rest[1],
    );
    out += &trim_markdown()?;
    Ok(out)
}

/// The wind-tunnel trim paragraph.
fn trim_markdown() -> Result<String, Box<dyn Error>> {
    let (mu, loading, alpha_deg) = TRIM;
    let case = Case::resolve("uh60a")?;
    let problem = TrimProblem::from_case(&case, mu, 1.225, 8)?;
    let tunnel = WindTunnel { alpha_s: alpha_deg.to_radians(), thrust_coefficient: loading * problem.rotor().solidity(), target: TunnelTarget::Flapping };
    let s = problem.solve_wind_tunnel(&tunnel, &NewtonOptions::tools())?;
    let power = crate::trim::power::power_balance(&problem, &s, 72);
    let c = &s.controls;
    Ok(format!(
        "A wind-tunnel trim (quasi-steady aerodynamics, Drees inflow, 8 modes) at mu = {mu}, C_T/sigma = {loading}, the shaft {alpha_deg} deg forward, \
         no tip-path-plane tilt to the shaft: collective {:.2} deg, cyclics theta_1c {:.2} deg and theta_1s {:.2} deg, shaft power {:.0} kW (induced {:.0}, \
         profile {:.0}, parasite {:.0}), {} iterations. There is no measured trim to compare with here: the airfoil is a stand-in for the SC1095 and the \
         test's shaft angle at this point is not in our data (docs/uh60a.md).\n\n",
        c.theta_75.to_degrees(),
        c.theta_1c.to_degrees(),
        c.theta_1s.to_degrees(),
        power.shaft / 1e3,
        power.induced / 1e3,
        power.profile / 1e3,
        power.parasite / 1e3,
        s.history.len()
    ))
}
