#!/usr/bin/env python3
"""Writes the built-in UH-60A case (cases/uh60a.toml) from the property tables in
src/validation/data/uh60a/ (their sources: that folder's README.md; the choices: docs/uh60a.md).

    python3 scripts/uh60a_case.py [--stiffness davis|dymore] [--out cases/uh60a.toml] [--name uh60a]

src/validation/data/uh60a/uh60a_davis_ei.toml is `--stiffness davis --name uh60a_davis_ei`.

The structure is Davis's step tables (NASA CR-166155, 1981): mass, torsional and edgewise mass
moments, GJ, c.g. offset; EI flap and EI lag from the source `--stiffness` names (Davis, or the
Dymore property file after Yeo); EA and the shear stiffnesses, which Davis does not give, from
the Dymore file. The twist is SONATA's table. Radii in the data are mm from the rotation axis,
the Dymore file's curvilinear coordinate is m from its first station.
"""

import argparse
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "src" / "validation" / "data" / "uh60a"

RADIUS = 8.178  # m, rotation axis to tip
HINGE = 0.381  # m, coincident flap and lag hinges (15 in)
FITTING_END = 0.3855  # m, end of the hinge hardware's 2.6 mm mass and stiffness spike
DYMORE_START = 0.818  # m, radius of the Dymore file's first station (R minus its length)


def read_table(name):
    """(radius m, value) rows of a Davis/SONATA `.dat` file, comments skipped."""
    rows = []
    for line in (DATA / name).read_text().splitlines():
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        x, v = line.split()[:2]
        rows.append((float(x) / 1000.0, float(v)))
    return rows


def step_value(rows, r, side):
    """The value of a step or point table at radius r: the inboard (`side` -1) or outboard
    (+1) limit, linear between stations, the end value outside."""
    if r <= rows[0][0]:
        return rows[0][1]
    if r >= rows[-1][0]:
        return rows[-1][1]
    for (x0, v0), (x1, v1) in zip(rows, rows[1:]):
        if x0 == x1 == r:
            return v0 if side < 0 else v1
        if x0 <= r < x1 or (side < 0 and x0 < r <= x1):
            return v0 + (v1 - v0) * (r - x0) / (x1 - x0)
    return rows[-1][1]


def dymore_stations():
    """Dymore stations: (radius m, {EA, EI_flap, EI_lag, GA}) from the SECTIONAL_PROPERTIES."""
    text = (DATA / "dymore_uh60a_rotor_blade.dat").read_text()
    block = text[text.index("@BEAM_PROPERTY_DEFINITION") :]
    number = r"[-+0-9.eE]+"
    out = []
    for m in re.finditer(r"@CURVILINEAR_COORDINATE\s*\{\s*(" + number + r")\s*\}\s*\{(.*?)\}\s*\n\s*\}", block, re.S):
        body = m.group(2)

        def values(key):
            return [float(v) for v in re.search("@" + key + r"\s*\{([^}]*)\}", body).group(1).split(",")]

        out.append(
            (
                DYMORE_START + float(m.group(1)),
                {"ea": values("AXIAL_STIFFNESS")[0], "ei_flap": values("BENDING_STIFFNESSES")[0], "ei_lag": values("BENDING_STIFFNESSES")[1], "ga": values("SHEARING_STIFFNESSES")[0]},
            )
        )
    return out


def read_airfoils():
    """(radius m, airfoil name) rows of SONATA's airfoil.dat."""
    rows = []
    for line in (DATA / "airfoil.dat").read_text().splitlines():
        fields = line.split()
        if fields and not fields[0].startswith("#"):
            rows.append((float(fields[0]) / 1000.0, fields[1]))
    return rows


def airfoil_at(names, r):
    """The airfoil of (radius, name) `names` at radius `r`: a row's, or that of the two rows
    around it where they agree (a station inside a blend between two airfoils has none)."""
    inboard = [n for x, n in names if x <= r][-1]
    outboard = [n for x, n in names if x >= r][0]
    if inboard != outboard:
        raise ValueError(f"{r} m lies between {inboard} and {outboard}: no single airfoil there")
    return inboard


def interpolate(rows, r):
    """The piecewise-linear value of (radius, value) `rows` at radius `r`, inside the rows."""
    for (r0, v0), (r1, v1) in zip(rows, rows[1:]):
        if r0 <= r <= r1:
            return v0 + (v1 - v0) * (r - r0) / (r1 - r0)
    raise ValueError(f"radius {r} m outside the table {rows[0][0]} to {rows[-1][0]} m")


def spanwise_lines(array):
    """`[rotor.spanwise]` and `[rotor.airfoils]`: SONATA's chord, quarter-line and airfoil tables
    on the union of their stations (each linear between its own, so nothing is lost); the quarter
    line's y (mm, + toward the leading edge) is the quarter chord ahead of the reference axis."""
    chord = [(r, c / 1000.0) for r, c in read_table("chord.dat")]
    quarter = [(r, y / 1000.0) for r, y in read_table("quarter_line.dat")]
    names = read_airfoils()
    stations = sorted({r for rows in (chord, quarter, names) for r, _ in rows})
    airfoil = [airfoil_at(names, r) for r in stations]
    lines = [
        "",
        "[rotor.spanwise]",
        "# SONATA's chord.dat, quarter_line.dat (y) and airfoil.dat on the union of their stations.",
        f"radius = {array(stations)}",
        f"chord = {array([interpolate(chord, r) for r in stations])}",
        f"quarter_chord_y = {array([interpolate(quarter, r) for r in stations])}",
        "airfoil = [" + ", ".join(f'"{n}"' for n in airfoil) + "]",
    ]
    for name in sorted(set(airfoil)):
        lines += [
            "",
            f"[rotor.airfoils.{name}]",
            "# A stand-in polynomial (no public table here): docs/uh60a.md. A C81 table replaces it:",
            '# type = "c81" and file = "<table>.c81", relative to this file.',
            'type = "polynomial"',
            "c0 = 0.0",
            "c1 = 5.73",
            "d0 = 0.008",
            "d1 = 0.0",
            "d2 = 0.3",
        ]
    return lines


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--stiffness", choices=["davis", "dymore"], default="dymore")
    parser.add_argument("--out", default=str(ROOT / "cases" / "uh60a.toml"))
    parser.add_argument("--name", default="uh60a", help="the case's name field")
    args = parser.parse_args()

    steps = {
        "mass": read_table("mass.dat"),
        "gj": read_table("torsional_stiffness.dat"),
        "polar": read_table("torsional_inertia.dat"),
        "edgewise": read_table("edgewise_inertia.dat"),
        "ei_flap": read_table("flapping_stiffness.dat"),
        "ei_lag": read_table("edgewise_stiffness2.dat"),
    }
    # The c.g. table inboard of the blade's root fitting is the hinge hardware's: zero there.
    cg = [(r, v / 1000.0) for r, v in read_table("cg.dat") if r >= 0.6055 or v == 0.0]
    dymore = dymore_stations()
    dymore_rows = {key: [(r, d[key]) for r, d in dymore] for key in ("ea", "ei_flap", "ei_lag", "ga")}

    breaks = sorted({r for rows in steps.values() for r, _ in rows} | {r for r, _ in cg} | {r for r, _ in dymore})
    breaks = [r for r in breaks if FITTING_END < r < RADIUS] + [RADIUS]
    pairs = [(HINGE, +1)]
    for r in breaks:
        is_step = r < RADIUS and any(sum(1 for x, _ in rows if x == r) == 2 for rows in steps.values())
        pairs += [(r, -1), (r, +1)] if is_step else [(r, +1)]
    stations = [r for r, _ in pairs]
    sides = [side for _, side in pairs]

    def column(rows):
        return [step_value(rows, max(r, FITTING_END), side) for r, side in zip(stations, sides)]

    mass = column(steps["mass"])
    polar = column(steps["polar"])
    edgewise = column(steps["edgewise"])
    cg_y = [step_value(cg, r, side) for r, side in zip(stations, sides)]
    km2 = [((e + m * y * y) / m) ** 0.5 for e, m, y in zip(edgewise, mass, cg_y)]
    km1 = [(max(p - e, 0.0) / m) ** 0.5 for p, e, m in zip(polar, edgewise, mass)]
    bending = {key: column(steps[key]) if args.stiffness == "davis" else column(dymore_rows[key]) for key in ("ei_flap", "ei_lag")}
    table = {
        "radius": stations,
        "mass_per_length": mass,
        "km1": km1,
        "km2": km2,
        "cg_y": cg_y,
        "ea": column(dymore_rows["ea"]),
        "ga_y": column(dymore_rows["ga"]),
        "ga_z": column(dymore_rows["ga"]),
        "gj": column(steps["gj"]),
        "ei_flap": bending["ei_flap"],
        "ei_lag": bending["ei_lag"],
    }
    twist = read_table("twist.dat")
    twist = [(HINGE, twist[0][1])] + twist

    def array(values, digits=6):
        return "[" + ", ".join(f"{v:.{digits}g}" for v in values) + "]"

    source = {"davis": "Davis (NASA CR-166155, 1981)", "dymore": "the Dymore property file after Yeo (W. Garre, TUM, 2017)"}[args.stiffness]
    lines = [
        "# Generated by scripts/uh60a_case.py from src/validation/data/uh60a/ (sources: its README.md);",
        "# the choices are in docs/uh60a.md. Do not edit by hand: change the script and run it again.",
        f'name = "{args.name}"',
        'description = "UH-60A main rotor: articulated, 4 blades, Davis\'s property tables, EI from ' + args.stiffness + '"',
        "",
        "[sections]",
        "",
        "[blade]",
        f"radius = {RADIUS}                 # m (26.83 ft)",
        f"hub_length = {HINGE}               # coincident flap and lag hinges, m (15 in)",
        "precone_deg = 0.0",
        "omega = 27.0                    # rad/s (258 rpm)",
        "elements = 20",
        'root = { type = "hinged", flap_hinge = true, lag_hinge = true }',
        "",
        "[blade.twist]",
        "# SONATA's twist table (deg), held constant inboard of its first station (1.22 m).",
        f"radius = {array([r for r, _ in twist])}",
        f"twist_deg = {array([v for _, v in twist])}",
        "",
        "[blade.properties]",
        "# Davis's step tables (mass, mass moments, GJ, c.g.) from the end of the hinge fitting",
        f"# ({FITTING_END} m) outboard; EI flap and EI lag from {source};",
        "# EA and GA from the Dymore file. Reference axis: the elastic axis at the quarter chord.",
    ]
    lines += [f"{key} = {array(values)}" for key, values in table.items()]
    lines += [
        "",
        "[rotor]",
        "blades = 4",
        "chord = 0.53                    # m: the reference chord of the published solidity",
        "root_cutout = 0.1492            # 1.22 m, SONATA's first aerodynamic station",
        'stall = "naca0012"',
    ]
    lines += spanwise_lines(array)
    Path(args.out).write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
