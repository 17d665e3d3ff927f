//! Validation of the coupled trim: convergence over the advance ratio for every spar, the
//! static elastic twist in hover, and the 4/rev hub loads at mu = 0.35 beside the paper's
//! statements (Smith & Chopra 1993; MODEL.md 4.4).

use std::fmt::Write;

use super::Data;
use crate::loads::harmonics::harmonic;
use crate::trim::coupled::{TrimProblem, TrimSolution};

/// The spars of the paper (Table 3) and the pretwisted comparison blade.
pub(super) const BLADES: [&str; 6] = ["baseline", "symmetric_a", "symmetric_b", "symmetric_c", "antisymmetric", "baseline_twisted"];
/// The blade trimmed only at the high-speed point (the comparison of the 4/rev hub loads).
pub(super) const HIGH_SPEED_ONLY: &str = "baseline_twisted";

/// One trimmed point, reduced to what the tables show.
struct Point {
    iterations: usize,
    power_kw: f64,
    theta_75_deg: f64,
    tip_twist_deg: f64,
    /// 4/rev amplitudes of the six hub loads over the steady Fz (forces) and Mz (moments).
    four_per_rev: [f64; 6],
    controls_deg: [f64; 5],
}

fn summarize(problem: &TrimProblem, s: &TrimSolution) -> Point {
    let n = 48;
    let blade = &s.blade;
    let azimuths: Vec<f64> = (0..n).map(|k| std::f64::consts::TAU * (k as f64 + 0.5) / n as f64).collect();
    let hub: Vec<_> = azimuths.iter().map(|&p| blade.hub_loads(&s.operating, &s.response, problem.blades, p)).collect();
    let series = |i: usize| hub.iter().map(|h| if i < 3 { h.force[i] } else { h.moment[i - 3] }).collect::<Vec<f64>>();
    let steady_fz = harmonic(&series(2), 0).0;
    let steady_mz = harmonic(&series(5), 0).0.abs();
    let four_per_rev = std::array::from_fn(|i| {
        let (a, b) = harmonic(&series(i), problem.blades);
        a.hypot(b) / if i < 3 { steady_fz } else { steady_mz }
    });
    let twist = azimuths.iter().map(|&p| blade.tip(&blade.state(&s.response.at(p).0)).twist).sum::<f64>() / n as f64;
    let c = &s.controls;
    Point {
        iterations: s.history.len(),
        power_kw: -s.mean_hub_loads.moment.z * problem.flight.omega / 1e3,
        theta_75_deg: c.theta_75.to_degrees(),
        tip_twist_deg: twist.to_degrees(),
        four_per_rev,
        controls_deg: [c.theta_75, c.theta_1c, c.theta_1s, c.alpha_s, c.phi_s].map(f64::to_degrees),
    }
}

/// The trims of one blade over the sweep (for the pretwisted comparison blade only the
/// high-speed point), each reduced to a [`Point`] or its error message.
fn sweep(data: &Data, name: &str) -> Vec<(f64, Result<Point, String>)> {
    let mus = &data.settings.trim_mu;
    let mus = if name == HIGH_SPEED_ONLY { &mus[mus.len() - 1..] } else { &mus[..] };
    let point = |mu: f64| match data.point(name, mu).map(|p| &p.trim) {
        Some(Ok((problem, solution))) => Ok(summarize(problem, solution)),
        Some(Err(e)) => Err(e.clone()),
        None => Err(format!("{name} at mu = {mu}: not computed")),
    };
    mus.iter().map(|&mu| (mu, point(mu))).collect()
}

/// The high-speed point (the last advance ratio) of a sweep, if it converged.
fn at_high_speed(points: &[(f64, Result<Point, String>)]) -> Option<&Point> {
    points.last().and_then(|(_, p)| p.as_ref().ok())
}

/// The trim tables as Markdown.
pub(super) fn markdown(data: &Data) -> String {
    let sweeps: Vec<_> = BLADES.iter().map(|b| sweep(data, b)).collect();
    let mu = &data.settings.trim_mu;
    let mut out = format!(
        "## 3. Coupled propulsive trim\n\n\
         Free-flight propulsive trim of the paper's helicopter (Table 2: W = 5800 lb at sea level, \
         C_T/sigma = 0.069) with the elastic blades ({} modes, {} fourth-order time elements, \
         quasi-steady aerodynamics, Drees inflow), every equation's residual below 1e-7 (forces over \
         W, moments over W R). Newton iterations and main rotor power (kW) at each advance ratio:\n\n| blade |",
        data.settings.modes, data.settings.time_elements
    );
    for mu in mu {
        let _ = write!(out, " mu = {mu:.2} |");
    }
    out += "\n|---|";
    out += &"---|".repeat(mu.len());
    out += "\n";
    let mut failures = Vec::new();
    for (name, points) in BLADES.iter().zip(&sweeps).take(5) {
        let _ = write!(out, "| {name} |");
        for (mu, p) in points {
            match p {
                Ok(p) => {
                    let _ = write!(out, " {} it, {:.0} kW |", p.iterations, p.power_kw);
                }
                Err(e) => {
                    out += " **no convergence** |";
                    failures.push(format!("{name} at mu = {mu:.2}: {}", e.chars().take(300).collect::<String>()));
                }
            }
        }
        out += "\n";
    }
    for f in &failures {
        let _ = writeln!(out, "\n- {f}");
    }
    if !failures.is_empty() {
        out += "\nA failing point is the periodic response's Newton iteration stalling in forward flight; \
                the suspect is the airfoil model's jump of the coefficients at |alpha| = 90 deg, crossed by \
                the retreating blade's inboard sections at the edge of the reverse-flow region, which makes \
                the residual non-smooth there. Not fixed yet.\n";
    }
    out += &twist_table(&sweeps);
    out += &forward_flight_table(&sweeps);
    out
}

fn twist_table(sweeps: &[Vec<(f64, Result<Point, String>)>]) -> String {
    let paper = ["under 0.5 deg", "about 2 deg", "about 2 deg", "under 0.2 deg", "about 5 deg nose down"];
    let mut out = String::from(
        "\n### Static elastic twist in hover\n\nMean elastic tip twist of the trimmed hovering blade \
         (+ nose up) and the trimmed collective, beside the paper's text under its Table 3:\n\n\
         | blade | tip twist (deg) | theta_75 (deg) | paper |\n|---|---|---|---|\n",
    );
    for ((name, points), paper) in BLADES.iter().zip(sweeps).zip(paper) {
        match &points[0].1 {
            Ok(p) => {
                let _ = writeln!(out, "| {name} | {:+.2} | {:.2} | {paper} |", p.tip_twist_deg, p.theta_75_deg);
            }
            Err(_) => {
                let _ = writeln!(out, "| {name} | no convergence | | {paper} |");
            }
        }
    }
    out + "\nSymmetric A and B twist mostly under flap bending (pitch-flap coupling), so in hover \
          their twist depends on the lift distribution; the paper's 2 deg is of the same order as \
          ours. The antisymmetric blade twists nose down under centrifugal tension through K14.\n"
}

fn forward_flight_table(sweeps: &[Vec<(f64, Result<Point, String>)>]) -> String {
    let mut out = String::from(
        "\n### Trim and 4/rev hub loads at mu = 0.35\n\nControls and attitudes (deg) and the 4/rev \
         hub loads in the paper's form (Eq. 10 and Figs. 6, 9, 12: shears over the steady Fz, \
         moments over the steady Mz):\n\n| blade | theta_75 | theta_1c | theta_1s | alpha_s | phi_s | Fx4 | Fy4 | Fz4 | Mx4 | My4 | Mz4 |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for (name, points) in BLADES.iter().zip(sweeps) {
        let Some(p) = at_high_speed(points) else {
            let _ = writeln!(out, "| {name} | no convergence |||||||||||");
            continue;
        };
        let _ = write!(out, "| {name} |");
        for c in p.controls_deg {
            let _ = write!(out, " {c:.2} |");
        }
        for v in p.four_per_rev {
            let _ = write!(out, " {v:.4} |");
        }
        out += "\n";
    }
    let (Some(anti), Some(twisted)) = (at_high_speed(&sweeps[4]), at_high_speed(&sweeps[5])) else {
        return out + "\nThe antisymmetric or the pretwisted blade did not trim at mu = 0.35.\n\n";
    };
    let change = |k: usize| 100.0 * (anti.four_per_rev[k] / twisted.four_per_rev[k] - 1.0);
    let _ = write!(
        out,
        "\nThe antisymmetric blade against the pretwisted baseline: 4/rev roll moment {:+.1}%, pitch \
         moment {:+.1}% (the paper: about 15% lower). What sets the sign is the comparison blade's \
         pretwist, which the paper does not print (ours, -5 deg linear, is a choice): trimmed at \
         mu = 0.35, C_T/sigma = 0.07 (`flexrotor trim` on copies of cases/baseline_twisted.toml), \
         the baseline's 4/rev roll and pitch moments over the steady torque fall steadily with its \
         linear pretwist, 0.087/0.092 untwisted, 0.074/0.079 at -2.5 deg, 0.062/0.066 at -5, \
         0.049/0.053 at -7.5 and 0.037/0.040 at -10, so the antisymmetric blade (0.067/0.071) is \
         -23%, -10%, +8%, +36% and +81% against them: it matches a linear pretwist of about -4 deg \
         although its tip twists -5 deg, and the paper's -15% corresponds to a comparison blade \
         of about -1.5 deg. The reason is the shape of the extension-torsion twist: its rate is \
         K14/GJ times the local tension, largest at the root and zero at the tip, so on a uniform \
         blade (tension as 1 - r^2) the twist \
         goes as (3r - r^3)/2 of the tip's, and outboard of 0.75 R, where the 4/rev loads arise, \
         the blade is twisted only about 0.4 deg against 1.25 deg for the linear blade. With \
         Leishman-Beddoes aerodynamics (docs/trim.md) the difference at -5 deg is +3%. Not tuned: \
         the comparison blade stays at -5 deg.\n\n",
        change(3),
        change(4)
    );
    out
}
