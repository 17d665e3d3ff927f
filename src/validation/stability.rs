//! Validation of the rotor stability: the regressive lag decay rate against mu for the five
//! spars and the pretwisted comparison blade, beside the trends of Smith & Chopra 1993
//! (Figs. 7 and 10 and their text).

use std::fmt::Write;

use super::Data;
use crate::case::Case;
use crate::stability::rotor::{self, RotorOptions};
use crate::trim::coupled::{TrimProblem, TrimSolution};
use crate::trim::solver::NewtonOptions;

/// The blades and the blade each is compared with (the antisymmetric blade against the
/// pretwisted baseline, as in the paper), with the paper's trend.
pub const BLADES: [(&str, &str, &str); 6] = [
    ("baseline", "", ""),
    ("symmetric_a", "baseline", "above the baseline in hover, below at high speed"),
    ("symmetric_b", "baseline", "below the baseline"),
    ("symmetric_c", "baseline", "far above the baseline everywhere (up to +300%)"),
    ("baseline_twisted", "", ""),
    ("antisymmetric", "baseline_twisted", "below the pretwisted baseline"),
];
/// The regressive lag decay rate (1/s) of a trimmed case, or why there is none.
pub fn regressive_lag_decay(name: &str, mu: f64, options: &RotorOptions) -> Result<f64, String> {
    let case = Case::resolve(name).map_err(|e| e.to_string())?;
    let problem = TrimProblem::new(&case, mu, 1.225, 8).map_err(|e| e.to_string())?;
    let trim = problem.solve(&NewtonOptions { tolerance: 1e-7, ..NewtonOptions::default() }).map_err(|e| e.to_string())?;
    lag_decay(&problem, &trim, options)
}

/// The regressive lag decay rate (1/s) of the rotor `problem` at its trim `trim`, or why there
/// is none.
pub fn lag_decay(problem: &TrimProblem, trim: &TrimSolution, options: &RotorOptions) -> Result<f64, String> {
    rotor::analyse(problem, trim, options).map_err(|e| e.to_string())?.regressive_lag_decay().ok_or_else(|| "no regressive lag mode identified".into())
}

/// The lag stability section as Markdown, from the computed points.
pub(super) fn markdown(data: &Data) -> String {
    let mu = &data.settings.lag_mu;
    let jobs: Vec<(usize, usize)> = (0..BLADES.len()).flat_map(|b| (0..mu.len()).map(move |m| (b, m))).collect();
    let results: Vec<Result<f64, String>> = jobs.iter().map(|&(b, m)| data.lag_decay(BLADES[b].0, mu[m])).collect();
    let decay = |b: usize, m: usize| results[b * mu.len() + m].as_ref().ok().copied();
    let index = |name: &str| BLADES.iter().position(|b| b.0 == name);
    let mut out = String::from(
        "## 4. Lag mode stability about the trim\n\nRegressive lag decay rate (1/s, positive is stable) \
         of the whole rotor: Floquet analysis in multiblade coordinates over the fixed-frame period, \
         the blade equations linearized about the trimmed periodic response in the modes about the mean \
         deflected position (quasi-steady aerodynamics, as the paper), with the 3-state Pitt-Peters \
         inflow (docs/stability.md). In parentheses the change against the comparison blade at the same \
         advance ratio; the last column says whether our numbers follow the paper's trend.\n\n| blade |",
    );
    for mu in mu {
        let _ = write!(out, " mu = {mu:.2} |");
    }
    out += " the paper | trend reproduced |\n|---|";
    out += &"---|".repeat(mu.len() + 2);
    out += "\n";
    let mut failures = Vec::new();
    for (b, (name, reference, trend)) in BLADES.iter().enumerate() {
        let _ = write!(out, "| {name} |");
        let reference = index(reference);
        let change_at = |m: usize| decay(b, m).zip(reference.and_then(|r| decay(r, m))).map(|(d, base)| 100.0 * (d / base - 1.0));
        let mut changes = Vec::new();
        for m in 0..mu.len() {
            match (decay(b, m), reference.and_then(|r| decay(r, m))) {
                (Some(d), Some(_)) => {
                    let change = change_at(m).unwrap_or(0.0);
                    changes.push(change);
                    let _ = write!(out, " {d:.3} ({change:+.0}%) |");
                }
                (Some(d), None) => {
                    let _ = write!(out, " {d:.3} |");
                }
                (None, _) => {
                    out += " no result |";
                    if let Err(e) = &results[b * mu.len() + m] {
                        failures.push(format!("{name} at mu = {:.2}: {}", mu[m], e.chars().take(90).collect::<String>()));
                    }
                }
            }
        }
        let verdict = match *name {
            _ if reference.is_none() => String::new(),
            "symmetric_a" => match (change_at(0), change_at(mu.len() - 1)) {
                (Some(hover), Some(fast)) => yes_no(hover > 0.0 && fast < 0.0).to_string(),
                _ => "no result".into(),
            },
            "symmetric_c" => yes_no(changes.iter().all(|c| *c > 100.0)).to_string(),
            _ => yes_no(changes.iter().all(|c| *c < 0.0)).to_string(),
        };
        let reproduced = if reference.is_some() && changes.len() < mu.len() { format!("{verdict} ({} of {} points)", changes.len(), mu.len()) } else { verdict };
        let _ = writeln!(out, " {trend} | {reproduced} |");
    }
    for f in &failures {
        let _ = writeln!(out, "\n- {f}");
    }
    if !failures.is_empty() {
        out += "\nA missing point is a trim that did not converge (section 3).\n";
    }
    out += "\nSymmetric A: the paper finds its lag damping above the baseline's in hover and below it at \
            high speed; ours is above everywhere, its advantage shrinking with speed. Not explained yet; \
            docs/stability.md lists what was checked.\n\n";
    out
}

fn yes_no(ok: bool) -> &'static str {
    if ok { "yes" } else { "no" }
}
