#!/usr/bin/env python3
"""Why symmetric A stays above the baseline at high speed: the study of docs/stability.md.

Writes docs/symmetric_a_study.md (or the file given) from `flexrotor` runs alone:
  - symmetric A's 6 x 6 section stiffness (`flexrotor section symmetric_a --json`) as a
    `type = "matrix"` section with one coupling removed or the pitch-flap coupling K45 scaled
    (same inertia, warping rigidity, blade, rotor and vehicle: only the coupling changes);
  - the regressive lag decay rate (`flexrotor stability --json`) of each, with and without the
    Pitt-Peters inflow, and with one inflow state at a time (`--inflow-states`);
  - the first flap mode's frequency and decay, and the hover tip twist (`flexrotor trim --json`);
  - the baseline and A with other hub lengths (the paper's is not legible), mode counts and
    the incompressible airfoil (`[rotor] compressibility = false`).

Nothing here is tuned: the scaled couplings are a sensitivity study; the cases keep their values.

Usage: scripts/symmetric_a_study.py [--flexrotor target/release/flexrotor] [--out docs/symmetric_a_study.md]
"""

import argparse
import json
import re
import subprocess
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
MU = [0.0, 0.1, 0.2, 0.3, 0.35]
K45_SCALES = [0.5, 1.25, 1.5, 2.0]
HUB_LENGTHS = [0.03, 0.04]  # x_hub / R; the cases use 0.05
INFLOW_STATES = ["0", "1s", "1c", "1s,1c"]
MODE_COUNTS = [6, 10, 12]  # the paper's 8 elsewhere


def run(flexrotor, *args):
    out = subprocess.run([flexrotor, *args], check=True, capture_output=True, text=True)
    return json.loads(out.stdout)


def matrix_case(directory, name, section, base_text, scale_k12=1.0, scale_k45=1.0):
    """A copy of `base_text` whose spar is `section`'s stiffness with K12 and K45 scaled."""
    k = [row[:] for row in section["stiffness"]]
    for (i, j), scale in (((0, 1), scale_k12), ((3, 4), scale_k45)):
        k[i][j] *= scale
        k[j][i] *= scale
    rows = ",\n  ".join("[" + ", ".join(repr(x) for x in row) + "]" for row in k)
    inertia = section["inertia"]
    spar = (
        f'[sections.spar]\ntype = "matrix"\nstiffness = [\n  {rows}\n]\n'
        f'warping_rigidity = {section["warping_rigidity"]!r}\n'
        f'inertia = {{ mass_per_length = {inertia["mass_per_length"]!r}, km1 = {inertia["km1"]!r}, '
        f'km2 = {inertia["km2"]!r}, cg_y = 0.0, cg_z = 0.0 }}\n\n'
    )
    text = re.sub(r"\[sections\.spar\].*?(?=\[blade\])", lambda _: spar, base_text, flags=re.S)
    return write_case(directory, name, text)


def hub_case(directory, name, base_text, hub_over_r):
    radius = float(re.search(r"^radius = ([0-9.e+-]+)", base_text, flags=re.M).group(1))
    text = re.sub(r"^hub_length = .*$", f"hub_length = {hub_over_r * radius!r}", base_text, flags=re.M)
    return write_case(directory, name, text)


def incompressible_case(directory, name, base_text):
    text = re.sub(r"^(root_cutout = .*)$", r"\1\ncompressibility = false", base_text, count=1, flags=re.M)
    return write_case(directory, name, text)


def write_case(directory, name, text):
    text = re.sub(r'^name = ".*"$', f'name = "{name}"', text, flags=re.M)
    path = Path(directory) / f"{name}.toml"
    path.write_text(text)
    return str(path)


def stability(flexrotor, cases, *extra):
    """{(case, mu): point} of `flexrotor stability --json`."""
    mu = ",".join(str(m) for m in MU)
    points = run(flexrotor, "stability", *cases, "--mu", mu, "--json", *extra)
    return {(p["case"], p["mu"]): p for p in points}


def decay(points, case, mu):
    d = points[(case, mu)]["regressive_lag_decay"]
    return "no result" if d is None else f"{d:.3f}"


def mode(points, case, mu, label):
    """(rotating frequency, decay) per rev of the least damped eigenvalue labelled `label`."""
    found = [e for e in points[(case, mu)]["eigenvalues"] if e["label"] == label]
    if not found:
        return "-"
    e = max(found, key=lambda e: e["real"])
    return f"{e['frequency_rotating_per_rev']:.3f} / {e['decay_rate_per_rev']:.3f}"


def hover_tip_twist(flexrotor, case):
    twist = run(flexrotor, "trim", case, "--mu", "0", "--json")["tip.twist_deg"]
    return sum(twist) / len(twist)


def table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--flexrotor", default=str(ROOT / "target" / "release" / "flexrotor"))
    parser.add_argument("--out", default=str(ROOT / "docs" / "symmetric_a_study.md"))
    args = parser.parse_args()
    fr = args.flexrotor
    section = run(fr, "section", "symmetric_a", "--json")
    a_text = (ROOT / "cases" / "symmetric_a.toml").read_text()
    base_text = (ROOT / "cases" / "baseline.toml").read_text()
    with tempfile.TemporaryDirectory() as tmp:
        coupling = [
            ("baseline", "baseline", str(ROOT / "cases" / "baseline.toml")),
            ("symmetric A", "symmetric_a", str(ROOT / "cases" / "symmetric_a.toml")),
            ("A as a matrix section (check)", "a_matrix", matrix_case(tmp, "a_matrix", section, a_text)),
            ("A without K12 (extension-lag shear)", "a_no_k12", matrix_case(tmp, "a_no_k12", section, a_text, scale_k12=0.0)),
            ("A without K45 (pitch-flap)", "a_no_k45", matrix_case(tmp, "a_no_k45", section, a_text, scale_k45=0.0)),
            ("A without either", "a_neither", matrix_case(tmp, "a_neither", section, a_text, 0.0, 0.0)),
        ]
        for s in K45_SCALES:
            name = f"a_k45_{s:g}".replace(".", "_")
            coupling.append((f"A with {s:g} K45", name, matrix_case(tmp, name, section, a_text, scale_k45=s)))
        hubs = []
        for h in HUB_LENGTHS:
            for blade, text in (("baseline", base_text), ("symmetric_a", a_text)):
                name = f"{blade}_hub_{h:g}".replace(".", "_")
                hubs.append((f"{blade}, x_hub = {h:g} R", name, hub_case(tmp, name, text, h)))
        paths = [p for _, _, p in coupling]
        with_inflow = stability(fr, paths)
        without = stability(fr, paths, "--no-dynamic-inflow")
        single = {states: stability(fr, paths[:2], "--inflow-states", states) for states in INFLOW_STATES}
        hub_points = stability(fr, [p for _, _, p in hubs])
        by_modes = {m: stability(fr, paths[:2], "--modes", str(m)) for m in MODE_COUNTS}
        incompressible = [("baseline", "baseline_incompressible", incompressible_case(tmp, "baseline_incompressible", base_text)),
                          ("symmetric A", "symmetric_a_incompressible", incompressible_case(tmp, "symmetric_a_incompressible", a_text))]
        incompressible_points = {inflow: stability(fr, [p for _, _, p in incompressible], *extra)
                                 for inflow, extra in (("Pitt-Peters", ()), ("none", ("--no-dynamic-inflow",)))}
        twist = {name: hover_tip_twist(fr, path) for _, name, path in coupling}
        lag_frequency = {name: run(fr, "modes", path, "--json") for _, name, path in hubs}

    mu_head = [f"mu = {m:g}" for m in MU]
    out = ["# Symmetric A against the baseline: the study behind docs/stability.md\n\n",
           "Generated by `scripts/symmetric_a_study.py` (every number is a `flexrotor` run; the case files "
           "are built from `flexrotor section symmetric_a --json`). Regressive lag decay rate in 1/s, "
           "sea level, the cases' gross weight, 8 modes. The scaled couplings are a sensitivity study, "
           "not a change to any case.\n\n"]
    out.append("## Regressive lag decay, Pitt-Peters inflow\n\n")
    out.append(table(["blade", "hover tip twist (deg)", *mu_head],
                     [[label, f"{twist[name]:.2f}", *[decay(with_inflow, name, m) for m in MU]] for label, name, _ in coupling]))
    out.append("\n## Regressive lag decay, no dynamic inflow\n\n")
    out.append(table(["blade", *mu_head], [[label, *[decay(without, name, m) for m in MU]] for label, name, _ in coupling]))
    out.append("\n## One inflow state at a time (`--inflow-states`; the others held at zero)\n\n")
    rows = []
    for label, name, _ in coupling[:2]:
        rows.append([label, "all (0, 1s, 1c)", *[decay(with_inflow, name, m) for m in MU]])
        rows.append([label, "none", *[decay(without, name, m) for m in MU]])
        rows += [[label, states, *[decay(single[states], name, m) for m in MU]] for states in INFLOW_STATES]
    out.append(table(["blade", "inflow states", *mu_head], rows))
    out.append("\n## The first flap mode: rotating frequency / decay rate (per rev)\n\n")
    out.append("The collective flap 1 eigenvalue of the rotor (fixed-frame collective, so its rotating "
               "frequency is its own), beside the collective lag 1.\n\n")
    rows = []
    for label, name, _ in [c for c in coupling if c[1] in ("baseline", "symmetric_a") or c[1].startswith("a_k45")]:
        for inflow, points in (("Pitt-Peters", with_inflow), ("none", without)):
            rows.append([label, inflow, *[mode(points, name, m, "collective flap 1") for m in (0.0, 0.35)],
                         *[mode(points, name, m, "collective lag 1") for m in (0.0, 0.35)]])
    out.append(table(["blade", "inflow", "flap 1, hover", "flap 1, mu = 0.35", "lag 1, hover", "lag 1, mu = 0.35"], rows))
    out.append("\n## Hub length (not legible in the paper; the cases use 0.05 R)\n\n")
    rows = []
    for label, name, _ in hubs:
        lag = next(m for m in lag_frequency[name]["modes"] if m["label"] == "lag" and m["index"] == 1)
        rows.append([label, f"{lag['per_rev']:.3f}", *[decay(hub_points, name, m) for m in MU]])
    out.append(table(["blade", "lag 1 (per rev, no aero)", *mu_head], rows))
    out.append("\n## Compressibility (`[rotor] compressibility = false`: the airfoil at Mach 0)\n\n")
    rows = []
    for (label, name, _), (_, incompressible_name, _) in zip(coupling[:2], incompressible):
        for inflow, points in (("Pitt-Peters", with_inflow), ("none", without)):
            rows.append([label, inflow, "Prandtl-Glauert", *[decay(points, name, m) for m in MU]])
            rows.append([label, inflow, "none", *[decay(incompressible_points[inflow], incompressible_name, m) for m in MU]])
    out.append(table(["blade", "inflow", "compressibility", *mu_head], rows))
    out.append("\n## Number of blade modes (the paper's 8 above)\n\n")
    rows = [[label, str(m), *[decay(by_modes[m], name, mu) for mu in MU]] for label, name, _ in coupling[:2] for m in MODE_COUNTS]
    out.append(table(["blade", "modes", *mu_head], rows))
    Path(args.out).write_text("".join(out))
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
