"""Simulates an FMU with fmpy and prints the results as JSON {"time": [...], name: [...]}.

usage: simulate.py FMU FMI_TYPE STOP INTERVAL START_VALUES_JSON OUTPUTS_JSON [RTOL]
FMI_TYPE is CoSimulation or ModelExchange (CVode, relative tolerance RTOL).
"""
import json
import sys

import fmpy

fmu, fmi_type, stop, interval, start_values, outputs = sys.argv[1:7]
rtol = float(sys.argv[7]) if len(sys.argv) > 7 else None
outputs = json.loads(outputs)
result = fmpy.simulate_fmu(
    fmu,
    fmi_type=fmi_type,
    stop_time=float(stop),
    output_interval=float(interval),
    start_values=json.loads(start_values),
    output=outputs,
    relative_tolerance=rtol,
)
print(json.dumps({name: result[name].tolist() for name in ["time"] + outputs}))
