#!/usr/bin/env python3
"""Simulates FlexRotor.fmu with fmpy and prints the hub loads averaged over the last
revolution; with --benchmark, the simulated seconds per wall second instead.

usage: scripts/fmpy_example.py [--fmu PATH] [--fmi-type CoSimulation|ModelExchange]
                               [--stop S] [--step S] [--airspeed M/S] [--n-modes N]
                               [--azimuth-step DEG] [--benchmark]

Build the FMU first: scripts/build_fmu.sh (it prints the path; default here:
$CARGO_TARGET_DIR or target/, then fmu/FlexRotor.fmu). Needs fmpy (scripts/requirements-test.txt).
"""
import argparse
import math
import os
import time

import fmpy
import numpy

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TARGET = os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target"))
OUTPUTS = ["hub.Fx", "hub.Fy", "hub.Fz", "hub.Mx", "hub.My", "hub.Mz", "CT", "power"]


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--fmu", default=os.path.join(TARGET, "fmu", "FlexRotor.fmu"))
    p.add_argument("--fmi-type", default="CoSimulation", choices=["CoSimulation", "ModelExchange"])
    p.add_argument("--stop", type=float, default=1.0, help="simulated time (s)")
    p.add_argument("--step", type=float, default=0.01, help="communication step (s)")
    p.add_argument("--airspeed", type=float, default=40.0, help="flight speed (m/s)")
    p.add_argument("--n-modes", type=int, default=8)
    p.add_argument("--azimuth-step", type=float, default=2.5, help="internal step (deg)")
    p.add_argument("--benchmark", action="store_true", help="print simulated s per wall s")
    a = p.parse_args()

    start = {"airspeed": a.airspeed, "theta1s": -0.05, "n_modes": a.n_modes, "azimuth_step": math.radians(a.azimuth_step)}
    began = time.perf_counter()
    r = fmpy.simulate_fmu(a.fmu, fmi_type=a.fmi_type, stop_time=a.stop, output_interval=a.step, start_values=start, output=OUTPUTS + ["azimuth"])
    wall = time.perf_counter() - began
    if a.benchmark:
        print(f"{a.fmi_type}: {a.stop} s simulated in {wall:.2f} s wall = {a.stop / wall:.3f} simulated s per wall s "
              f"({a.n_modes} modes, azimuth step {a.azimuth_step} deg, communication step {a.step} s, including loading)")
        return
    psi = numpy.unwrap(r["azimuth"])
    revolution = 2 * math.pi * (r["time"][-1] - r["time"][0]) / (psi[-1] - psi[0])
    last = r["time"] >= r["time"][-1] - revolution
    for name in OUTPUTS:
        print(f"{name:8s} {r[name][last].mean():14.6g}")


if __name__ == "__main__":
    main()
