"""Co-simulation drivers for the FMU tests; each prints JSON.

  cosim.py libcosim FMU STEP STOP         the rotor alone in libcosimpy (fixed step, n_modes 2)
  cosim.py ssp FMU WORKDIR STEP STOP      the rotor and a pythonfmu rigid body (body.py) in an SSP,
                                          run by libcosimpy and by fmpy.ssp
"""
import json
import os
import shutil
import subprocess
import sys
import zipfile

from libcosimpy.CosimEnums import CosimVariableType
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

HERE = os.path.dirname(os.path.abspath(__file__))
NS = 1_000_000_000
OUTPUTS = ["hub.Fz", "hub.My", "azimuth"]


def references(execution, index):
    return {v.name.decode(): v.reference for v in execution.slave_variables(index)}


def last_reals(observer, index, refs, names):
    return dict(zip(names, observer.last_real_values(index, [refs[n] for n in names])))


def libcosim_alone(fmu, step, stop):
    execution = CosimExecution.from_step_size(round(step * NS))
    rotor = execution.add_local_slave(CosimLocalSlave(fmu_path=fmu, instance_name="rotor"))
    refs = references(execution, rotor)
    assert execution.integer_initial_value(rotor, refs["n_modes"], 2)
    assert execution.real_initial_value(rotor, refs["airspeed"], 40.0)
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    assert execution.simulate_until(round(stop * NS)), "libcosim simulate_until failed"
    return last_reals(observer, rotor, refs, OUTPUTS)


SSD = """<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription version="1.0" name="RotorOnBody"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">
  <ssd:System name="system">
    <ssd:Elements>
      <ssd:Component name="rotor" type="application/x-fmu-sharedlibrary" source="resources/FlexRotor.fmu">
        <ssd:Connectors>
          <ssd:Connector name="hub.Fz" kind="output"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="hub.My" kind="output"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="q_hub" kind="input"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding>
            <ssd:ParameterValues>
              <ssv:ParameterSet version="1.0" name="rotor">
                <ssv:Parameters>
                  <ssv:Parameter name="n_modes"><ssv:Integer value="2"/></ssv:Parameter>
                  <ssv:Parameter name="airspeed"><ssv:Real value="40"/></ssv:Parameter>
                  <ssv:Parameter name="theta1s"><ssv:Real value="-0.05"/></ssv:Parameter>
                </ssv:Parameters>
              </ssv:ParameterSet>
            </ssd:ParameterValues>
          </ssd:ParameterBinding>
        </ssd:ParameterBindings>
      </ssd:Component>
      <ssd:Component name="body" type="application/x-fmu-sharedlibrary" source="resources/Body.fmu">
        <ssd:Connectors>
          <ssd:Connector name="My" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="q" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="rotor" startConnector="hub.My" endElement="body" endConnector="My"/>
      <ssd:Connection startElement="body" startConnector="q" endElement="rotor" endConnector="q_hub"/>
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="{stop}"/>
</ssd:SystemStructureDescription>
"""


def make_ssp(fmu, workdir, stop):
    """The SSP unpacked in WORKDIR/ssp (for libcosim, which reads an .ssd) and zipped as
    WORKDIR/RotorOnBody.ssp (for fmpy.ssp)."""
    root = os.path.join(workdir, "ssp")
    shutil.rmtree(root, ignore_errors=True)
    os.makedirs(os.path.join(root, "resources"))
    shutil.copy(fmu, os.path.join(root, "resources", "FlexRotor.fmu"))
    subprocess.run([sys.executable, "-m", "pythonfmu", "build", "-f", os.path.join(HERE, "body.py"), "-d", os.path.join(root, "resources")],
                   check=True, capture_output=True)
    with open(os.path.join(root, "SystemStructure.ssd"), "w") as f:
        f.write(SSD.format(stop=stop))
    archive = os.path.join(workdir, "RotorOnBody.ssp")
    with zipfile.ZipFile(archive, "w") as z:
        for name in ["SystemStructure.ssd", "resources/FlexRotor.fmu", "resources/Body.fmu"]:
            z.write(os.path.join(root, name), name)
    return root, archive


def libcosim_ssp(root, step, stop):
    execution = CosimExecution.from_ssp_file(root, round(step * NS))
    infos = {s.name.decode(): s.index for s in execution.slave_infos()}
    rotor, body = infos["rotor"], infos["body"]
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    assert execution.simulate_until(round(stop * NS)), "libcosim simulate_until failed"
    result = last_reals(observer, rotor, references(execution, rotor), ["hub.Fz", "hub.My", "q_hub"])
    result.update(last_reals(observer, body, references(execution, body), ["q", "My"]))
    return result


def fmpy_ssp(archive, step, stop):
    """fmpy.ssp (0.3.32) reads the components' ParameterBindings but does not apply them:
    they are passed again as the parameter set it does apply, named by component path."""
    from fmpy.ssp.simulation import simulate_ssp
    from fmpy.ssp.ssd import Parameter, ParameterSet, read_ssd

    bound = ParameterSet(name="bindings")
    for component in read_ssd(archive).system.elements:
        for binding in component.parameterBindings:
            for values in binding.parameterValues:
                bound.parameters += [Parameter(name=f"{component.name}.{p.name}", type=p.type, value=p.value) for p in values.parameters]
    r = simulate_ssp(archive, stop_time=stop, step_size=step, parameter_set=bound)
    return {name.replace("rotor.", "").replace("body.", ""): float(r[name][-1]) for name in r.dtype.names if name != "time"}


def skip_exit_handlers_of_pythonfmu():
    """Ends the process without running C exit handlers, after both runners have freed their
    instances and the JSON is flushed. pythonfmu 0.7.0's Body.so keeps a static
    std::shared_ptr<PyState> and also resets it from an __attribute__((destructor)):
    at exit the static's destructor frees the control block, then the destructor function
    decrements the use count inside the freed block (valgrind: "Invalid read of size 4 at
    finalizePythonInterpreter (Body.so), 8 bytes inside a block of size 128 free'd by
    __run_exit_handlers"; alloc'd by pythonfmu::createInstance). That write lands on glibc's
    free-list pointer, and about 1 exit in 20 aborts with "corrupted double-linked list"
    (docs/fmu.md). The FlexRotor FMU is not involved: the Body FMU alone in fmpy shows the
    same invalid access. Exit handlers are all that is skipped: every FMU call, including
    fmi2Terminate and fmi2FreeInstance, has been made by then."""
    os._exit(0)


if __name__ == "__main__":
    mode = sys.argv[1]
    if mode == "libcosim":
        fmu, step, stop = sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
        print(json.dumps(libcosim_alone(fmu, step, stop)))
    else:
        fmu, workdir, step, stop = sys.argv[2], sys.argv[3], float(sys.argv[4]), float(sys.argv[5])
        root, archive = make_ssp(fmu, workdir, stop)
        out = {"libcosim": None, "fmpy": None, "errors": {}}
        for key, run in [("libcosim", lambda: libcosim_ssp(root, step, stop)), ("fmpy", lambda: fmpy_ssp(archive, step, stop))]:
            try:
                out[key] = run()
            except Exception as e:  # reported to the test, which names the runner that failed
                out["errors"][key] = f"{type(e).__name__}: {e}"
        print(json.dumps(out), flush=True)
        skip_exit_handlers_of_pythonfmu()
