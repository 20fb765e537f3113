"""Calls every FMI entry point of an exported FMU after `freeInstance`, as a misusing host
would, and reports whether the host survived: `python after_free.py LEG.fmu 3|2`.

First through FMPy's own slave (whose `freeInstance` also unloads the library), then every
exported function that takes an instance, through ctypes with null and zero arguments. Each
call must answer the error status (FMPy raises `FMICallException`); none may crash the host.
Prints one line per call and `host survived N calls after freeInstance` at the end."""

import ctypes
import subprocess
import sys

from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException


def main(fmu: str, version: str) -> int:
    md = read_model_description(fmu)
    unzipped = extract(fmu)
    kw = dict(
        guid=md.guid,
        unzipDirectory=unzipped,
        modelIdentifier=md.coSimulation.modelIdentifier,
        instanceName="leg",
    )
    if version == "3":
        from fmpy.fmi3 import FMU3Slave as Slave
    else:
        from fmpy.fmi2 import FMU2Slave as Slave
    f = Slave(**kw)
    f.instantiate()
    library = f.dll._name
    component = f.component
    f.freeInstance()
    vr = [md.modelVariables[0].valueReference]
    if version == "3":
        calls = {
            "doStep": lambda: f.doStep(0.0, 1e-3),
            "getFloat64": lambda: f.getFloat64(vr),
            "setFloat64": lambda: f.setFloat64(vr, [0.0]),
            "getInt64": lambda: f.getInt64(vr),
            "setInt64": lambda: f.setInt64(vr, [1]),
            "getBoolean": lambda: f.getBoolean(vr),
            "enterInitializationMode": lambda: f.enterInitializationMode(),
            "exitInitializationMode": lambda: f.exitInitializationMode(),
            "terminate": lambda: f.terminate(),
            "reset": lambda: f.reset(),
            "getFMUState": lambda: f.getFMUState(),
        }
    else:
        calls = {
            "doStep": lambda: f.doStep(0.0, 1e-3),
            "getReal": lambda: f.getReal(vr),
            "setReal": lambda: f.setReal(vr, [0.0]),
            "getInteger": lambda: f.getInteger(vr),
            "getBoolean": lambda: f.getBoolean(vr),
            "setupExperiment": lambda: f.setupExperiment(),
            "enterInitializationMode": lambda: f.enterInitializationMode(),
            "exitInitializationMode": lambda: f.exitInitializationMode(),
            "terminate": lambda: f.terminate(),
            "reset": lambda: f.reset(),
            "getFMUstate": lambda: f.getFMUstate(),
        }
    count = 0
    for name, call in calls.items():
        try:
            call()
        except FMICallException as e:
            print(f"FMPy {name}: error status ({e})")
        else:
            print(f"FMPy {name}: returned OK on a freed instance")
            return 1
        count += 1
    # Every exported function that takes an instance, with null pointers and zero counts.
    lib = ctypes.CDLL(library)
    symbols = subprocess.run(
        ["nm", "-D", "--defined-only", library], capture_output=True, text=True, check=True
    ).stdout.split()
    prefix = f"fmi{version}"
    no_instance = {"GetVersion", "GetTypesPlatform", "Instantiate", "InstantiateCoSimulation",
                   "InstantiateModelExchange", "InstantiateScheduledExecution"}
    for name in sorted(s for s in symbols if s.startswith(prefix)):
        if name[len(prefix):] in no_instance:
            continue
        fn = getattr(lib, name)
        fn.restype = ctypes.c_int
        status = fn(ctypes.c_void_p(component), *([None] * 9))
        is_void = name.endswith("FreeInstance")
        print(f"{name}: {'(void)' if is_void else status}")
        if not is_void and status != 3:
            print(f"{name} answered {status}, not the error status 3")
            return 1
        count += 1
    f.freeInstance()  # a second free through FMPy: ignored
    print(f"host survived {count} calls after freeInstance")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
