"""Initializes a Co-Simulation FMU with fmpy and prints its calculated parameters as JSON
{name: value} (reals and strings): the trim results and the Floquet table of `mode = 2`.

usage: initialize.py FMU START_VALUES_JSON
"""
import json
import sys

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave
from fmpy.simulation import apply_start_values

fmu_path, start_values = sys.argv[1:3]
md = read_model_description(fmu_path)
folder = extract(fmu_path)
identifier = md.coSimulation.modelIdentifier
if md.fmiVersion == "2.0":
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=folder, modelIdentifier=identifier, instanceName="initialize")
    fmu.instantiate()
    apply_start_values(fmu, md, json.loads(start_values))
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    get_real, get_string = fmu.getReal, fmu.getString
else:
    fmu = FMU3Slave(guid=md.guid, unzipDirectory=folder, modelIdentifier=identifier, instanceName="initialize")
    fmu.instantiate()
    apply_start_values(fmu, md, json.loads(start_values))
    fmu.enterInitializationMode(startTime=0.0)
    get_real, get_string = fmu.getFloat64, fmu.getString
fmu.exitInitializationMode()
values = {}
for v in md.modelVariables:
    if v.causality == "calculatedParameter":
        if v.type == "String":
            text = get_string([v.valueReference])[0]
            values[v.name] = text.decode() if isinstance(text, bytes) else text
        else:
            values[v.name] = get_real([v.valueReference])[0]
fmu.terminate()
fmu.freeInstance()
print(json.dumps(values))
