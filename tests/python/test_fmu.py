"""The FMUs (fmu/, docs/fmi.md): sunsafepoint.fmu (FMI 2.0) and sunsafepoint-fmi3.fmu
(FMI 3.0) Co-Simulation, run with FMPy.

The fixture builds the CMake targets `sunsafepoint_fmu` and `sunsafepoint_fmu3` (in
SUNSAFEPOINT_FMU_BUILD_DIR, by default build/fmu, configured there if it is not yet). The
oracle is the C library itself, through the ctypes binding (bindings.py), driven with the
same call sequence: a reset when initialization mode is left, then one
SunSafePoint_updateNav per setting of the inputs at a communication point, with the tunable
parameters edited in its config where the FMU's are set. "Identical" means bit for bit.
"""

import ctypes
import math
import os
import random
import re
import shutil
import struct
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (FMU2Slave, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                       fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, fmi2FMUstate, fmi2Integer, fmi2Real,
                       fmi2ValueReference)
from fmpy.validation import validate_fmu

from bindings import C_LIBRARY_VERSION, CONSTANTS, ROOT, Library

BUILD_DIR = Path(os.environ.get("SUNSAFEPOINT_FMU_BUILD_DIR", ROOT / "build" / "fmu"))

FMI_OK, FMI_WARNING, FMI_DISCARD, FMI_ERROR = 0, 1, 2, 3
STATUS_NONFINITE_SUN_VECTOR = CONSTANTS["SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR"]

PARAMETERS = ("sHatBdyCmd", "minUnitMag", "smallAngle", "omega_RN_B", "sunAxisSpinRate")
VECTORS = {"sHatBdyCmd", "omega_RN_B"}
SUN = [f"sunDirectionInMsg.vehSunPntBdy[{i}]" for i in (1, 2, 3)]
RATE = [f"imuInMsg.omega_BN_B[{i}]" for i in (1, 2, 3)]
FIELDS = ("sigma_BR", "omega_BR_B", "omega_RN_B", "domega_RN_B")
MESSAGE = [f"attGuidanceOutMsg.{f}[{i}]" for f in FIELDS for i in (1, 2, 3)]
REAL_OUTPUTS = MESSAGE + ["sunAngleErr"]
EXPORTS = sorted("""fmi2GetTypesPlatform fmi2GetVersion fmi2SetDebugLogging fmi2Instantiate fmi2FreeInstance
    fmi2SetupExperiment fmi2EnterInitializationMode fmi2ExitInitializationMode fmi2Terminate fmi2Reset
    fmi2GetReal fmi2GetInteger fmi2GetBoolean fmi2GetString fmi2SetReal fmi2SetInteger fmi2SetBoolean
    fmi2SetString fmi2GetFMUstate fmi2SetFMUstate fmi2FreeFMUstate fmi2SerializedFMUstateSize
    fmi2SerializeFMUstate fmi2DeSerializeFMUstate fmi2GetDirectionalDerivative fmi2SetRealInputDerivatives
    fmi2GetRealOutputDerivatives fmi2DoStep fmi2CancelStep fmi2GetStatus fmi2GetRealStatus
    fmi2GetIntegerStatus fmi2GetBooleanStatus fmi2GetStringStatus""".split())

# The memo's nominal case (section 5, c_tests/memo/memo_check.h) and its seven checks.
NOMINAL = dict(sHatBdyCmd=(0.0, 0.0, 1.0), minUnitMag=0.1, smallAngle=0.01 * math.pi / 180.0,
               omega_RN_B=(0.0, 0.0, 0.1), sunAxisSpinRate=0.0)
NOMINAL_OMEGA = (0.01, 0.50, -0.20)
T8 = math.tan(math.pi / 8.0)
MEMO_CHECKS = {
    # name: (parameter changes, s, expected sigma_BR, expected omega_RN_B)
    "check1_nominal": ({}, (1.0, 0.0, 0.0), (0.0, -T8, 0.0), (0.0, 0.0, 0.0)),
    "check2_no_sun": ({}, (0.01, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.1)),
    "check3_aligned": ({}, (0.0, 0.0, 2.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)),
    "check4_opposed": ({}, (0.0, 0.0, -1.0), (0.0, 1.0, 0.0), (0.0, 0.0, 0.0)),
    "check5_opposed_b1": ({"sHatBdyCmd": (1.0, 0.0, 0.0)}, (-1.0, 0.0, 0.0), (0.0, 0.0, 1.0), (0.0, 0.0, 0.0)),
    "check6_no_sun_no_search": ({"omega_RN_B": (0.0, 0.0, 0.0)}, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)),
    "check7_spin": ({"sunAxisSpinRate": 0.1}, (3.0, 0.0, 0.0), (0.0, -T8, 0.0), (0.1, 0.0, 0.0)),
}


def bits(values):
    """The IEEE 754 bit patterns of floats, for bit-for-bit comparison (NaN included)."""
    return [struct.pack("<d", float(v)).hex() for v in values]


def start_values(parameters):
    """FMU variable name -> value for a parameter dict in the C config's terms."""
    values = {}
    for name in PARAMETERS:
        if name in VECTORS:
            values.update({f"{name}[{i + 1}]": v for i, v in enumerate(parameters[name])})
        else:
            values[name] = parameters[name]
    return values


def oracle_output(library):
    """The C library's output message and sunAngleErr, in REAL_OUTPUTS order."""
    out = library.output()
    return [x for field in FIELDS for x in out[field]] + [out["sunAngleErr"]]


@pytest.fixture(scope="session")
def fmu_file():
    """Builds the CMake target sunsafepoint_fmu and returns the .fmu it writes."""
    cmake = shutil.which("cmake") or str(Path(sys.executable).parent / "cmake")
    if not (BUILD_DIR / "CMakeCache.txt").is_file():
        import fmpy

        headers = Path(fmpy.__file__).parent / "c-code"
        subprocess.run([cmake, "-S", str(ROOT), "-B", str(BUILD_DIR), "-DCMAKE_BUILD_TYPE=Release",
                        "-DBUILD_TESTING=OFF", f"-DSUNSAFEPOINT_FMI2_INCLUDE_DIR={headers}"],
                       check=True, stdout=subprocess.DEVNULL)
    subprocess.run([cmake, "--build", str(BUILD_DIR), "--target", "sunsafepoint_fmu", "sunsafepoint_fmu3", "-j2"],
                   check=True, stdout=subprocess.DEVNULL)
    path = BUILD_DIR / "sunsafepoint.fmu"
    assert path.is_file(), f"the target sunsafepoint_fmu did not write {path}"
    return path


@pytest.fixture(scope="session")
def fmu3_file(fmu_file):
    """The FMI 3.0 FMU, which the same build writes (target sunsafepoint_fmu3)."""
    path = fmu_file.parent / "sunsafepoint-fmi3.fmu"
    assert path.is_file(), f"the target sunsafepoint_fmu3 did not write {path}"
    return path


@pytest.fixture(scope="session")
def model(fmu_file):
    return read_model_description(str(fmu_file))


@pytest.fixture(scope="session")
def unzipped(fmu_file, tmp_path_factory):
    return extract(str(fmu_file), unzipdir=str(tmp_path_factory.mktemp("fmu")))


class Driver:
    """What the FMI 2.0 and 3.0 drivers share: `slave`, FMPy's FMU2Slave or FMU3Slave, and
    `prefix`, "fmi2" or "fmi3"."""

    def call(self, function, *args):
        """An FMI function's status (FMPy raises on fmi2Error and fmi3Error; this returns it)."""
        try:
            return getattr(self.slave, function)(*args)
        except FMICallException as error:
            return error.status

    def set_inputs(self, s, omega):
        self.set(dict(zip(SUN + RATE, list(s) + list(omega))))

    def read(self):
        """Reads the 13 real outputs, then status: (the two calls' FMI statuses, the reals,
        the status), through the FMI functions themselves so that a warning is seen."""
        vr = (ctypes.c_uint32 * 13)(*[self.vr[n] for n in REAL_OUTPUTS])
        reals = (ctypes.c_double * 13)()
        status_vr = (ctypes.c_uint32 * 1)(self.vr["status"])
        status = (ctypes.c_int32 * 1)()
        if self.prefix == "fmi2":
            got = (self.call("fmi2GetReal", self.c, vr, 13, reals),
                   self.call("fmi2GetInteger", self.c, status_vr, 1, status))
        else:
            got = (self.call("fmi3GetFloat64", self.c, vr, 13, reals, 13),
                   self.call("fmi3GetInt32", self.c, status_vr, 1, status, 1))
        return got, list(reals), status[0]

    def do_step(self, t, h):
        """One doStep from t over h, inputs as they are; returns its FMI status."""
        if self.prefix == "fmi2":
            return self.call("fmi2DoStep", self.c, t, h, 1)
        flags = [ctypes.c_bool() for _ in range(3)]
        last = ctypes.c_double()
        return self.call("fmi3DoStep", self.c, t, h, True, *map(ctypes.byref, flags), ctypes.byref(last))

    def messages(self):
        """The log as (status, category, message) tuples."""
        return [entry[-3:] for entry in self.log]

    def step(self, t, h, s, omega):
        """Sets the inputs and steps from t over h without reading the outputs first (as a
        master without direct feedthrough does); returns the step's FMI status."""
        self.set_inputs(s, omega)
        return self.do_step(t, h)


class Instance(Driver):
    """One FMU instance driven through FMPy's low-level FMU2Slave, with a logger that keeps
    every message and memory callbacks that count what is allocated and freed."""

    prefix = "fmi2"

    libc = ctypes.CDLL(None)
    libc.calloc.restype = ctypes.c_void_p
    libc.calloc.argtypes = [ctypes.c_size_t, ctypes.c_size_t]
    libc.free.argtypes = [ctypes.c_void_p]

    def __init__(self, model, unzipped, name="sunsafepoint", loggingOn=False):
        self.model = model
        self.vr = {v.name: v.valueReference for v in model.modelVariables}
        self.log = []
        self.live = set()
        self.allocations = 0
        self.refuse_memory = False  # allocateMemory returns NULL while set

        def logger(env, instance, status, category, message):
            self.log.append((instance.decode(), status, category.decode(), message.decode()))

        def allocate(nobj, size):
            if self.refuse_memory:
                return None
            pointer = self.libc.calloc(nobj, size)
            self.live.add(pointer)
            self.allocations += 1
            return pointer

        def free(pointer):
            if pointer:
                self.live.remove(pointer)
            self.libc.free(pointer)

        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(logger)
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(allocate)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        self._keep = (logger, allocate, free)
        self.slave = FMU2Slave(guid=model.guid, unzipDirectory=unzipped,
                               modelIdentifier=model.coSimulation.modelIdentifier, instanceName=name)
        self.slave.instantiate(callbacks=self.callbacks, loggingOn=loggingOn)
        self.c = self.slave.component

    def set(self, values):
        names = list(values)
        self.slave.setReal([self.vr[n] for n in names], [values[n] for n in names])

    def initialize(self, parameters, start_time=0.0):
        self.slave.setupExperiment(startTime=start_time)
        self.set(start_values(parameters))
        self.slave.enterInitializationMode()
        return self.call("fmi2ExitInitializationMode", self.c)

    def outputs(self):
        return self.slave.getReal([self.vr[n] for n in REAL_OUTPUTS])

    def status(self):
        return self.slave.getInteger([self.vr["status"]])[0]

    def free(self):
        self.slave.freeInstance()


def test_fmu_archive_holds_the_model_description_and_a_libc_only_binary(fmu_file, unzipped):
    """The target writes sunsafepoint.fmu holding exactly modelDescription.xml,
    binaries/linux64/sunsafepoint.so and binaries/win64/sunsafepoint.dll (the test command
    installs MinGW-w64; tests/windows/run.sh runs the DLL under Wine); the .so needs no library
    but libc and exports exactly the 34 FMI 2.0 Co-Simulation functions (the library's own
    symbols stay hidden).
    Verifies: SSP-FMI-1"""
    with zipfile.ZipFile(fmu_file) as archive:
        assert sorted(archive.namelist()) == ["binaries/linux64/sunsafepoint.so", "binaries/win64/sunsafepoint.dll",
                                              "modelDescription.xml"]
    so = Path(unzipped) / "binaries" / "linux64" / "sunsafepoint.so"
    dynamic = subprocess.run(["readelf", "-d", str(so)], check=True, capture_output=True, text=True).stdout
    assert re.findall(r"\(NEEDED\)\s+Shared library: \[(.+?)\]", dynamic) == ["libc.so.6"]
    symbols = subprocess.run(["nm", "-D", "--defined-only", str(so)], check=True, capture_output=True,
                             text=True).stdout.split("\n")
    exported = sorted(line.split()[2] for line in symbols if len(line.split()) == 3 and line.split()[1] in "TW")
    assert exported == EXPORTS
    assert not [line for line in symbols if "SunSafePoint" in line]


def test_a_configure_without_fmi_headers_leaves_the_fmu_out_of_all(tmp_path):
    """Configured where no FMI 2.0 headers are found, the project still configures (an
    install-only build needs no fmpy); `sunsafepoint_fmu` and `sunsafepoint_fmu3` are then
    not part of `all`, and building them fails with a message saying what to install or set.
    Verifies: SSP-FMI-12"""
    cmake = shutil.which("cmake") or str(Path(sys.executable).parent / "cmake")
    build = tmp_path / "build"
    configure = subprocess.run([cmake, "-S", str(ROOT), "-B", str(build), "-G", "Unix Makefiles",
                                "-DBUILD_TESTING=OFF", f"-DSUNSAFEPOINT_FMI2_INCLUDE_DIR={tmp_path / 'none'}"],
                               capture_output=True, text=True)
    assert configure.returncode == 0, configure.stderr
    assert "target sunsafepoint_fmu is not part of all" in configure.stdout
    # The Makefile generator's `all` of the fmu folder lists the targets that are in `all`.
    makefile = (build / "CMakeFiles" / "Makefile2").read_text()
    assert re.search(r"^fmu/all:\s*$", makefile, re.M) and not re.search(r"^fmu/all: \S", makefile, re.M)
    for target in ("sunsafepoint_fmu", "sunsafepoint_fmu3"):
        built = subprocess.run([cmake, "--build", str(build), "--target", target], capture_output=True, text=True)
        assert built.returncode != 0
        assert f"{target} needs the FMI C headers" in built.stdout + built.stderr


def test_model_description_is_valid_and_complete(fmu_file, model):
    """FMPy's validate_fmu finds nothing; the model description declares FMI 2.0
    Co-Simulation with the capabilities the FMU has, structured names after the module's
    messages and fields, units declared in UnitDefinitions, a description on every
    variable, the parameter rule in the model's description, and Cargo.toml's version.
    Verifies: SSP-FMI-2"""
    assert validate_fmu(str(fmu_file)) == []
    assert model.fmiVersion == "2.0" and model.modelExchange is None
    assert model.variableNamingConvention == "structured"
    assert model.version == C_LIBRARY_VERSION
    cs = model.coSimulation
    assert cs.modelIdentifier == "sunsafepoint"
    assert (cs.canGetAndSetFMUstate, cs.canSerializeFMUstate, cs.providesDirectionalDerivative) == (True, True, False)
    assert cs.canHandleVariableCommunicationStepSize and not cs.canBeInstantiatedOnlyOncePerProcess
    assert "fmi2ExitInitializationMode runs SunSafePoint_reset" in model.description
    assert "call fmi2Reset, set the parameters and initialize again" in model.description
    assert "the outputs at a communication point are the guidance update on the inputs" in model.description
    units = {u.name for u in model.unitDefinitions}
    assert {"rad", "rad/s", "rad/s2"} <= units
    variables = {v.name: v for v in model.modelVariables}
    parameters = [f"sHatBdyCmd[{i}]" for i in (1, 2, 3)] + ["minUnitMag", "smallAngle"] + \
        [f"omega_RN_B[{i}]" for i in (1, 2, 3)] + ["sunAxisSpinRate"]
    assert list(variables) == parameters + SUN + RATE + REAL_OUTPUTS + ["status"]
    for name in parameters:
        v = variables[name]
        variability = "fixed" if name.startswith("sHatBdyCmd") else "tunable"
        assert (v.causality, v.variability, v.initial, v.type) == ("parameter", variability, "exact", "Real")
    for name in SUN + RATE:
        v = variables[name]
        assert (v.causality, v.variability, v.start) == ("input", "discrete", "0")
    for name in REAL_OUTPUTS + ["status"]:
        v = variables[name]
        assert (v.causality, v.variability, v.initial) == ("output", "discrete", "calculated")
    assert variables["status"].type == "Integer"
    expected_units = {"smallAngle": "rad", "sunAngleErr": "rad", "sunAxisSpinRate": "rad/s"}
    expected_units.update({n: "rad/s" for n in RATE + [f"omega_RN_B[{i}]" for i in (1, 2, 3)]})
    expected_units.update({n: "rad/s" for n in MESSAGE if ".omega_" in n})
    expected_units.update({n: "rad/s2" for n in MESSAGE if ".domega_" in n})
    for name, v in variables.items():
        assert v.unit == expected_units.get(name), name
        assert v.description, name
    assert [v.start for v in (variables[p] for p in parameters)] == ["0", "0", "1", "0", "0", "0", "0", "0", "0"]


@pytest.mark.parametrize("check", sorted(MEMO_CHECKS))
def test_memo_checks_through_simulate_fmu_match_the_c_library(fmu_file, library, check):
    """The memo's seven checks (c_tests/memo/check1..check7), run through FMPy's simulate_fmu
    with input tables over several steps, give outputs identical bit for bit to the C
    library's (ctypes, same call sequence), and the memo's values within 1e-12.
    Verifies: SSP-FMI-3"""
    run_memo_check(fmu_file, library, check)


def run_memo_check(fmu_file, library, check):
    """simulate_fmu over four steps of one memo check, compared with the C library. FMPy's
    simulate_fmu sets the inputs, steps, then records: so the first record, at t = 0 after
    initialization, is the first update, and each later one the update held over a step."""
    changes, s, sigma, omega_RN = MEMO_CHECKS[check]
    parameters = dict(NOMINAL, **changes)
    h, steps = 0.1, 4
    times = [k * h for k in range(steps + 1)]
    signal = np.array([(t, *s, *NOMINAL_OMEGA) for t in times],
                      dtype=[("time", np.float64)] + [(n, np.float64) for n in SUN + RATE])
    result = simulate_fmu(str(fmu_file), start_time=0.0, stop_time=steps * h, output_interval=h,
                          input=signal, start_values=start_values(parameters), output=REAL_OUTPUTS + ["status"])
    assert list(result["time"]) == times
    assert library.reset(**parameters) == 0
    for k in range(steps + 1):
        assert library.update(s, NOMINAL_OMEGA, "nav") == 0
        want = oracle_output(library)
        assert bits([result[n][k] for n in REAL_OUTPUTS]) == bits(want), f"{check}, step {k}"
        assert result["status"][k] == 0
        got = [result[n][k] for n in MESSAGE]
        memo = list(sigma) + [w - r for w, r in zip(NOMINAL_OMEGA, omega_RN)] + list(omega_RN) + [0.0] * 3
        assert max(abs(a - b) for a, b in zip(got, memo)) <= 1e-12


def test_two_instances_in_one_process_do_not_interfere(model, unzipped):
    """Two instances of one loaded FMU, with different parameters and inputs, stepped in
    turn, each give exactly what the same instance gives alone; each instance's memory comes
    from its environment's allocateMemory and all of it goes back through freeMemory.
    Verifies: SSP-FMI-4"""
    second = dict(NOMINAL, sHatBdyCmd=(1.0, 0.0, 0.0), sunAxisSpinRate=0.05)
    rng = random.Random(4)
    inputs = [[(tuple(rng.uniform(-1, 1) for _ in range(3)), tuple(rng.uniform(-0.1, 0.1) for _ in range(3)))
               for _ in range(20)] for _ in range(2)]

    def alone(parameters, sequence):
        instance = Instance(model, unzipped)
        assert instance.initialize(parameters) == FMI_OK
        outputs = []
        for k, (s, omega) in enumerate(sequence):
            assert instance.step(k * 0.5, 0.5, s, omega) == FMI_OK
            outputs.append(bits(instance.outputs()))
        instance.free()
        assert not instance.live
        return outputs

    want = [alone(NOMINAL, inputs[0]), alone(second, inputs[1])]
    a, b = Instance(model, unzipped, "a"), Instance(model, unzipped, "b")
    assert a.allocations >= 1 and b.allocations >= 1 and a.live and b.live
    assert a.initialize(NOMINAL) == FMI_OK and b.initialize(second) == FMI_OK
    got = [[], []]
    for k in range(20):
        for i, instance in ((1, b), (0, a)) if k % 2 else ((0, a), (1, b)):
            s, omega = inputs[i][k]
            assert instance.step(k * 0.5, 0.5, s, omega) == FMI_OK
            got[i].append(bits(instance.outputs()))
    assert got == want
    state = a.slave.getFMUstate()
    assert len(a.live) > 0
    a.slave.freeFMUstate(state)
    a.free()
    b.free()
    assert not a.live and not b.live


NAN_RUN = [((1.0, 0.0, 0.0), NOMINAL_OMEGA)] * 3 + [((math.nan, 0.0, 0.0), NOMINAL_OMEGA)] + \
    [((0.6, 0.0, 0.8), (0.02, -0.1, 0.3)), ((0.0, 1.0, 0.0), (0.0, math.inf, 0.0)),
     ((0.0, 1.0, 0.0), NOMINAL_OMEGA), ((0.01, 0.0, 0.0), (0.0, 0.0, 0.0))]
STATUS_NONFINITE_BODY_RATE = CONSTANTS["SUNSAFEPOINT_STATUS_NONFINITE_BODY_RATE"]


def run_nan_case(model, unzipped):
    instance = Instance(model, unzipped)
    assert instance.initialize(NOMINAL) == FMI_OK
    results = []
    for k, (s, omega) in enumerate(NAN_RUN):
        status = instance.step(k * 0.1, 0.1, s, omega)
        results.append((status, instance.status(), instance.outputs(), list(instance.log)))
        instance.log.clear()
    instance.free()
    return results


def test_nan_sun_heading_mid_run_warns_and_matches_the_c_library(model, unzipped, library):
    """A NaN sun heading mid-run: that fmi2DoStep returns fmi2Warning and logs, as a
    warning, SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR by name; status is 5; the outputs after
    every step are identical to the C library's after the same calls (whatever the library's
    policy writes on that status); and the run goes on with fmi2OK steps. A step with an
    infinite body rate, which the library refuses, holds the last guidance bit for bit.
    Verifies: SSP-FMI-5"""
    results = run_nan_case(model, unzipped)
    assert library.reset(**NOMINAL) == 0
    for k, ((s, omega), (fmi_status, status, outputs, log)) in enumerate(zip(NAN_RUN, results)):
        want_status = library.update(s, omega, "nav")
        assert status == want_status
        assert bits(outputs) == bits(oracle_output(library)), f"step {k}"
        refused = {3: STATUS_NONFINITE_SUN_VECTOR, 5: STATUS_NONFINITE_BODY_RATE}
        if k in refused:
            assert status == refused[k] and fmi_status == FMI_WARNING
            assert len(log) == 1 and log[0][1] == FMI_WARNING and log[0][2] == "logStatusWarning"
            name = {3: "SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR", 5: "SUNSAFEPOINT_STATUS_NONFINITE_BODY_RATE"}[k]
            assert name in log[0][3]
        else:
            assert status == 0 and fmi_status == FMI_OK and log == []
    assert bits(results[5][2]) == bits(results[4][2])  # the refused step held the guidance


def test_nan_sun_heading_gives_the_no_sun_guidance_of_release_1_2(model, unzipped):
    """Release 1.2.0's policy: an update with a non-finite sun heading and a finite body rate
    writes the memo's no-sun guidance (sigma_BR = 0, omega_RN_B = the search rate,
    omega_BR_B = omega_BN_B - search rate, domega_RN_B = 0) with status 5; the FMU shows it.
    Verifies: SSP-FMI-6"""
    fmi_status, status, outputs, _ = run_nan_case(model, unzipped)[3]
    assert (fmi_status, status) == (FMI_WARNING, STATUS_NONFINITE_SUN_VECTOR)
    search = NOMINAL["omega_RN_B"]
    want = [0.0] * 3 + [w - r for w, r in zip(NOMINAL_OMEGA, search)] + list(search) + [0.0] * 3
    assert bits(outputs[:12]) == bits(want)


@pytest.mark.parametrize("name, value, status, parameter", [
    ("sHatBdyCmd", (0.0, 0.0, 0.0), "SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS", "sHatBdyCmd"),
    ("sHatBdyCmd", (math.nan, 0.0, 1.0), "SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS", "sHatBdyCmd"),
    ("minUnitMag", -1.0, "SUNSAFEPOINT_STATUS_INVALID_PARAMETER", "minUnitMag"),
    ("smallAngle", math.nan, "SUNSAFEPOINT_STATUS_INVALID_PARAMETER", "smallAngle"),
    ("omega_RN_B", (0.0, math.inf, 0.0), "SUNSAFEPOINT_STATUS_INVALID_PARAMETER", "omega_RN_B"),
    ("sunAxisSpinRate", -math.inf, "SUNSAFEPOINT_STATUS_INVALID_PARAMETER", "sunAxisSpinRate"),
    ("minUnitMag", math.inf, "SUNSAFEPOINT_STATUS_INVALID_PARAMETER", "minUnitMag"),
    ("minUnitMag", math.nan, "SUNSAFEPOINT_STATUS_INVALID_PARAMETER", "minUnitMag"),
    ("smallAngle", -1e-3, "SUNSAFEPOINT_STATUS_INVALID_PARAMETER", "smallAngle"),
    ("smallAngle", math.inf, "SUNSAFEPOINT_STATUS_INVALID_PARAMETER", "smallAngle"),
    ("omega_RN_B", (math.nan, 0.0, 0.0), "SUNSAFEPOINT_STATUS_INVALID_PARAMETER", "omega_RN_B"),
    ("omega_RN_B", (0.0, 0.0, -math.inf), "SUNSAFEPOINT_STATUS_INVALID_PARAMETER", "omega_RN_B"),
    ("sunAxisSpinRate", math.nan, "SUNSAFEPOINT_STATUS_INVALID_PARAMETER", "sunAxisSpinRate"),
])
def test_invalid_parameters_fail_initialization_with_the_status_named(model, unzipped, library, name, value,
                                                                     status, parameter):
    """Invalid parameters make fmi2ExitInitializationMode return fmi2Error with an error
    logged that names the library's status and the parameter; the status output holds the
    reset's status; stepping is refused; fmi2Reset, valid parameters and a new initialization
    give a working instance.
    Verifies: SSP-FMI-7"""
    instance = Instance(model, unzipped)
    parameters = dict(NOMINAL, **{name: value})
    assert instance.initialize(parameters) == FMI_ERROR
    assert [entry[1:3] for entry in instance.log] == [(FMI_ERROR, "logStatusError")]
    message = instance.log[0][3]
    assert status in message and f"check {parameter}" in message, message
    assert instance.status() == CONSTANTS[status] == library.reset(**parameters)
    assert instance.call("fmi2DoStep", instance.c, 0.0, 0.1, 1) == FMI_ERROR
    assert instance.call("fmi2Reset", instance.c) == FMI_OK
    assert instance.initialize(NOMINAL) == FMI_OK
    assert instance.step(0.0, 0.1, (1.0, 0.0, 0.0), NOMINAL_OMEGA) == FMI_OK
    assert abs(instance.outputs()[1] + T8) <= 1e-12
    instance.free()


def test_fmu_state_round_trips_and_continues_identically(model, unzipped):
    """fmi2GetFMUstate/SetFMUstate, and the serialized form through
    SerializeFMUstate/DeSerializeFMUstate (into the same and into a fresh instance), restore
    the whole state: the runs that follow are identical bit for bit, a NaN step included. A
    serialized state of the wrong size or with a wrong magic number is refused.
    Verifies: SSP-FMI-8"""
    rng = random.Random(8)
    steps = [(tuple(rng.uniform(-1, 1) for _ in range(3)), tuple(rng.uniform(-0.1, 0.1) for _ in range(3)))
             for _ in range(12)]
    steps[8] = ((0.0, math.nan, 0.0), steps[8][1])
    parameters = dict(NOMINAL, sunAxisSpinRate=0.02)
    a = Instance(model, unzipped)
    assert a.initialize(parameters) == FMI_OK
    for k in range(5):
        a.step(k * 0.1, 0.1, *steps[k])
    state = a.slave.getFMUstate()
    serialized = a.slave.serializeFMUstate(state)

    def go_on(instance):
        out = []
        for k in range(5, 12):
            out.append((instance.step(k * 0.1, 0.1, *steps[k]), instance.status(), bits(instance.outputs())))
        return out

    want = go_on(a)
    assert [s for s, _, _ in want].count(FMI_WARNING) == 1
    a.slave.setFMUstate(state)
    assert go_on(a) == want
    restored = a.slave.deSerializeFMUstate(serialized)
    a.slave.setFMUstate(restored)
    assert go_on(a) == want
    b = Instance(model, unzipped, "b")  # instantiated, never initialized: the state brings its own phase
    b_state = b.slave.deSerializeFMUstate(serialized)
    b.slave.setFMUstate(b_state)
    assert go_on(b) == want
    for bad in (serialized[:-1], serialized + b"\0", b"X" + serialized[1:]):
        assert b.call("deSerializeFMUstate", bad) == FMI_ERROR
        assert "fmi2DeSerializeFMUstate" in b.log[-1][3]
        assert b.call("fmi2Reset", b.c) == FMI_OK
    for instance, states in ((a, (state, restored)), (b, (b_state,))):
        for s in states:
            instance.slave.freeFMUstate(s)
        instance.free()
        assert not instance.live


def test_bad_calls_return_error_and_log(model, unzipped):
    """Bad calls return fmi2Error (or NULL from fmi2Instantiate), log an error naming the
    function when there is an instance to log through, and never crash: a NULL component,
    unknown value references, outputs and fixed parameters set, calls in the wrong state
    (fmi2DoStep before initialization, a second fmi2ExitInitializationMode), a step from the
    wrong time or of size <= 0, directional derivatives, foreign FMU states, and a wrong
    GUID or interface type.
    Verifies: SSP-FMI-9"""
    a = Instance(model, unzipped)
    f = a.slave
    vr1 = (fmi2ValueReference * 1)(0)
    real1 = (fmi2Real * 1)(0.0)
    int1 = (fmi2Integer * 1)(0)
    for call in (lambda: f.fmi2DoStep(None, 0.0, 0.1, 1), lambda: f.fmi2GetReal(None, vr1, 1, real1),
                 lambda: f.fmi2SetReal(None, vr1, 1, real1), lambda: f.fmi2EnterInitializationMode(None),
                 lambda: f.fmi2ExitInitializationMode(None), lambda: f.fmi2Reset(None),
                 lambda: f.fmi2SetDebugLogging(None, 1, 0, None), lambda: f.fmi2GetFMUstate(None, None),
                 lambda: f.fmi2Terminate(None)):
        try:
            status = call()
        except FMICallException as error:
            status = error.status
        assert status == FMI_ERROR
    f.fmi2FreeInstance(None)

    def refused(function, *args, says):
        """Calls `function` on the instance, expects fmi2Error with an error logged, resets."""
        a.log.clear()
        assert a.call(function, a.c, *args) == FMI_ERROR, function
        assert a.log and a.log[-1][1] == FMI_ERROR and says in a.log[-1][3], (function, a.log)
        assert a.call("fmi2DoStep", a.c, 0.0, 0.1, 1) == FMI_ERROR  # the Error state refuses steps
        assert a.call("fmi2Reset", a.c) == FMI_OK

    def initialized():
        assert a.initialize(NOMINAL) == FMI_OK

    refused("fmi2DoStep", 0.0, 0.1, 1, says="fmi2DoStep must not be called in state instantiated")
    refused("fmi2ExitInitializationMode", says="must not be called in state instantiated")
    refused("fmi2GetReal", vr1, 1, real1, says="fmi2GetReal must not be called in state instantiated")
    big = (fmi2ValueReference * 1)(999)
    refused("fmi2SetReal", big, 1, real1, says="999 is not the value reference of a Real")
    out_vr = (fmi2ValueReference * 1)(a.vr["attGuidanceOutMsg.sigma_BR[1]"])
    refused("fmi2SetReal", out_vr, 1, real1, says="is an output")
    refused("fmi2SetReal", vr1, 1, None, says="NULL")
    refused("fmi2SetBoolean", vr1, 1, int1, says="not the value reference of a Boolean")
    initialized()
    refused("fmi2GetReal", big, 1, real1, says="999 is not the value reference of a Real")
    initialized()
    refused("fmi2GetInteger", vr1, 1, int1, says="0 is not the value reference of an Integer")
    initialized()
    refused("fmi2SetReal", vr1, 1, real1, says="sHatBdyCmd[1] is a fixed parameter")
    initialized()
    status_vr = (fmi2ValueReference * 1)(a.vr["status"])
    refused("fmi2SetInteger", status_vr, 1, int1, says="status is an output")
    initialized()
    refused("fmi2ExitInitializationMode", says="must not be called in state step complete")
    initialized()
    refused("fmi2SetupExperiment", 0, 0.0, 0.0, 0, 0.0, says="must not be called in state step complete")
    initialized()
    refused("fmi2DoStep", 5.0, 0.1, 1, says="expected a step from t = 0")
    initialized()
    refused("fmi2DoStep", 0.0, -0.1, 1, says="of finite size > 0")
    initialized()
    refused("fmi2DoStep", 0.0, math.nan, 1, says="of finite size > 0")
    initialized()
    refused("fmi2GetDirectionalDerivative", vr1, 1, vr1, 1, real1, real1, says="not provided")
    initialized()
    refused("fmi2SetFMUstate", None, says="not an FMU state of this instance")
    foreign = (ctypes.c_uint64 * 64)()
    refused("fmi2SetFMUstate", fmi2FMUstate(ctypes.addressof(foreign)), says="not an FMU state of this instance")
    refused("fmi2SetDebugLogging", 1, 1, None, says="NULL categories")
    # After all that, the instance still works.
    initialized()
    assert a.step(0.0, 0.1, (1.0, 0.0, 0.0), NOMINAL_OMEGA) == FMI_OK
    assert abs(a.outputs()[1] + T8) <= 1e-12
    assert a.call("fmi2Terminate", a.c) == FMI_OK
    refused("fmi2DoStep", 0.1, 0.1, 1, says="must not be called in state terminated")
    a.free()
    assert not a.live

    # fmi2Instantiate refuses a wrong GUID and Model Exchange, logging why.
    for guid, kind, says in (("{00000000-0000-0000-0000-000000000000}", 1, "GUID"),
                             (model.guid, 0, "Co-Simulation only")):
        probe = Instance(model, unzipped, "probe")
        component = probe.slave.fmi2Instantiate(b"other", kind, guid.encode(), b"", ctypes.byref(probe.callbacks),
                                                0, 0)
        assert not component
        assert says in probe.log[-1][3]
        probe.free()


def test_commanded_axis_is_fixed_until_reset_and_steps_may_vary(model, unzipped, library):
    """The parameters take effect when initialization mode is left, and sHatBdyCmd stays
    fixed afterwards (test_bad_calls_return_error_and_log): fmi2Reset returns every variable
    to its start value, and a new axis then applies after the next initialization; variable
    communication step sizes are accepted, each step running one update, with the output
    identical to the C library's.
    Verifies: SSP-FMI-10"""
    a = Instance(model, unzipped)
    assert a.initialize(NOMINAL) == FMI_OK
    params = [a.vr[n] for n in start_values(NOMINAL)]
    assert list(a.slave.getReal(params)) == list(start_values(NOMINAL).values())
    assert library.reset(**NOMINAL) == 0
    t = 0.0
    for h, s in ((0.1, (1.0, 0.0, 0.0)), (0.25, (0.0, 0.3, 0.4)), (0.05, (0.0, 0.0, 0.05)), (1.5, (1.0, 1.0, 1.0))):
        assert a.step(t, h, s, NOMINAL_OMEGA) == FMI_OK
        assert library.update(s, NOMINAL_OMEGA, "nav") == 0
        assert bits(a.outputs()) == bits(oracle_output(library))
        t += h
    assert a.slave.getRealStatus(2) == pytest.approx(1.9)  # fmi2LastSuccessfulTime
    assert a.call("fmi2Reset", a.c) == FMI_OK
    a.slave.setupExperiment(startTime=0.0)
    a.slave.enterInitializationMode()
    assert list(a.slave.getReal(params)) == [0.0, 0.0, 1.0] + [0.0] * 6  # the start values
    assert bits(a.slave.getReal([a.vr[n] for n in REAL_OUTPUTS])) == bits([0.0] * 13)
    changed = dict(NOMINAL, sHatBdyCmd=(1.0, 0.0, 0.0))
    a.set(start_values(changed))
    assert a.call("fmi2ExitInitializationMode", a.c) == FMI_OK
    assert a.step(0.0, 0.1, (-1.0, 0.0, 0.0), NOMINAL_OMEGA) == FMI_OK
    assert list(a.outputs()[:3]) == [0.0, 0.0, 1.0]  # check 5: opposed to b1
    a.free()


# ---- the main job's safe-mode scenario (examples/safe_mode/sim.rs), simplified ----

INERTIA = (900.0, 800.0, 600.0)
K_GAIN, P_GAIN, TORQUE_LIMIT = 3.5, 30.0, 0.2
SAFE_MODE = dict(sHatBdyCmd=(0.0, 0.0, 1.0), minUnitMag=0.1, smallAngle=0.0,
                 omega_RN_B=(math.radians(0.3), 0.0, 0.0), sunAxisSpinRate=0.0)


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def dcm_times(sigma, v):
    """[BN(sigma)] v = v + (8 [s x]^2 v - 4 (1 - s^2) [s x] v) / (1 + s^2)^2."""
    s2 = dot(sigma, sigma)
    sv = cross(sigma, v)
    ssv = cross(sigma, sv)
    d = (1.0 + s2) ** 2
    return tuple(v[i] + (8.0 * ssv[i] - 4.0 * (1.0 - s2) * sv[i]) / d for i in range(3))


def derivatives(sigma, omega, torque):
    s2 = dot(sigma, sigma)
    so = cross(sigma, omega)
    sdo = dot(sigma, omega)
    sigma_dot = tuple(0.25 * ((1.0 - s2) * omega[i] + 2.0 * so[i] + 2.0 * sigma[i] * sdo) for i in range(3))
    h = tuple(INERTIA[i] * omega[i] for i in range(3))
    g = cross(omega, h)
    omega_dot = tuple((torque[i] - g[i]) / INERTIA[i] for i in range(3))
    return sigma_dot, omega_dot


def propagate(sigma, omega, torque, dt):
    """One RK4 step of the MRP kinematics and Euler's equations, then the shadow-set switch."""
    def add(x, d, h):
        return tuple(x[i] + d[i] * h for i in range(3))
    k1 = derivatives(sigma, omega, torque)
    k2 = derivatives(add(sigma, k1[0], dt / 2), add(omega, k1[1], dt / 2), torque)
    k3 = derivatives(add(sigma, k2[0], dt / 2), add(omega, k2[1], dt / 2), torque)
    k4 = derivatives(add(sigma, k3[0], dt), add(omega, k3[1], dt), torque)
    sigma = tuple(sigma[i] + (k1[0][i] + 2 * k2[0][i] + 2 * k3[0][i] + k4[0][i]) * dt / 6 for i in range(3))
    omega = tuple(omega[i] + (k1[1][i] + 2 * k2[1][i] + 2 * k3[1][i] + k4[1][i]) * dt / 6 for i in range(3))
    s2 = dot(sigma, sigma)
    if s2 > 1.0:
        sigma = tuple(-x / s2 for x in sigma)
    return sigma, omega


def control(guidance, omega):
    """MRP feedback u = -K sigma_BR - P omega_BR + omega x (I omega), each component limited."""
    g = cross(omega, tuple(INERTIA[i] * omega[i] for i in range(3)))
    u = (-K_GAIN * guidance[i] - P_GAIN * guidance[3 + i] + g[i] for i in range(3))
    return tuple(min(max(c, -TORQUE_LIMIT), TORQUE_LIMIT) for c in u)


def safe_mode_run(guidance_step, duration=2500.0, period=0.1, substeps=4):
    """The rigid body in safe mode with a 500 s eclipse: at each flight-software period the
    sensors (sun heading scaled 0.8, with seeded noise; the body rate) go to `guidance_step`,
    whose guidance sets the torque held over the period, integrated in `substeps` RK4 steps.
    Returns the trajectory (t, sigma_BN, omega_BN_B, sun angle) per period."""
    rng = random.Random(1)
    sun_N = (-1.0, 0.0, 0.0)
    sigma, omega = (0.1, 0.2, -0.3), (0.001, -0.01, 0.03)
    trajectory = []
    for k in range(int(round(duration / period))):
        t = k * period
        sun_B = dcm_times(sigma, sun_N)
        illumination = 0.0 if 1000.0 <= t < 1500.0 else 0.8
        heading = tuple(sun_B[i] * illumination + 0.002 * rng.gauss(0.0, 1.0) for i in range(3))
        guidance = guidance_step(t, period, heading, omega)
        angle = math.atan2(math.hypot(sun_B[0], sun_B[1]), sun_B[2])
        trajectory.append((t, sigma, omega, angle))
        torque = control(guidance, omega)
        for _ in range(substeps):
            sigma, omega = propagate(sigma, omega, torque, period / substeps)
    return trajectory


def test_safe_mode_closed_loop_through_the_fmu_matches_the_c_loop(new_instance, summary):
    """The main job's safe-mode scenario (rigid body, MRP feedback, 500 s eclipse) with the
    guidance from the FMU stepped at the flight software's period converges as the C run
    does (sun within 1 degree and rates below 1e-3 rad/s at the end, the sun reacquired after
    the eclipse) and its trajectory is identical, bit for bit, to the same loop with the
    guidance from the C library through ctypes. The master sets the sensors at a
    communication point, reads the guidance there (the same tick, as Basilisk's task runs
    the module) and then steps. The same loop with the guidance one period late (the outputs
    read only after doStep, from an FMU without direct feedthrough) follows another
    trajectory.
    Verifies: SSP-FMI-11"""
    instance = new_instance()
    assert instance.initialize(SAFE_MODE) == FMI_OK

    def through_fmu(t, h, heading, omega):
        instance.set_inputs(heading, omega)
        statuses, guidance, status = instance.read()
        assert statuses == (FMI_OK, FMI_OK) and status == 0
        assert instance.do_step(t, h) == FMI_OK
        return guidance

    c_library = Library()
    assert c_library.reset(**SAFE_MODE) == 0

    def through_c(t, h, heading, omega):
        assert c_library.update(heading, omega, "nav") == 0
        return oracle_output(c_library)

    late_library, held = Library(), [[0.0] * 13]
    assert late_library.reset(**SAFE_MODE) == 0

    def one_period_late(t, h, heading, omega):
        guidance = held[0]
        assert late_library.update(heading, omega, "nav") == 0
        held[0] = oracle_output(late_library)
        return guidance

    fmu_run = safe_mode_run(through_fmu)
    c_run = safe_mode_run(through_c)
    late_run = safe_mode_run(one_period_late)
    instance.free()
    assert fmu_run == c_run
    t, _, omega, angle = fmu_run[-1]
    assert angle < math.radians(1.0) and math.sqrt(dot(omega, omega)) < 1e-3
    before = [a for t, _, _, a in fmu_run if 900.0 <= t < 1000.0]
    assert max(before) < math.radians(1.0)

    def reacquired(run):
        return next(t for t, _, _, a in run if t >= 1500.0 and a < math.radians(1.0)) - 1500.0

    deviation = max(abs(a - b) for (_, _, _, a), (_, _, _, b) in zip(fmu_run, late_run))
    assert deviation > 0.0
    summary([f"FMU {instance.prefix} safe mode, same tick: identical to the C loop over {len(fmu_run)} periods; "
             f"final sun angle {math.degrees(angle):.4f} deg, |omega| {math.sqrt(dot(omega, omega)):.2e} rad/s; "
             f"within 1 deg {reacquired(fmu_run):.1f} s after the eclipse (guidance one period late: "
             f"{reacquired(late_run):.1f} s, sun angle up to {math.degrees(deviation):.3f} deg away)"])


# ---- FMI 3.0 Co-Simulation: sunsafepoint-fmi3.fmu, from the same sources ----

class Instance3(Driver):
    """One instance of the FMI 3.0 FMU through FMPy's FMU3Slave, keeping every log message
    as (status, category, message)."""

    prefix = "fmi3"

    def __init__(self, model, unzipped, name="sunsafepoint", loggingOn=False):
        from fmpy.fmi3 import FMU3Slave

        self.vr = {v.name: v.valueReference for v in model.modelVariables}
        self.log = []

        def log_message(env, status, category, message):
            self.log.append((status, category.decode(), message.decode()))

        self._keep = log_message
        self.slave = FMU3Slave(guid=model.guid, unzipDirectory=unzipped,
                               modelIdentifier=model.coSimulation.modelIdentifier, instanceName=name)
        self.slave.instantiate(loggingOn=loggingOn, logMessage=log_message)
        self.c = self.slave.component

    def set(self, values):
        names = list(values)
        self.slave.setFloat64([self.vr[n] for n in names], [values[n] for n in names])

    def initialize(self, parameters):
        self.set(start_values(parameters))
        self.slave.enterInitializationMode(startTime=0.0)
        return self.call("fmi3ExitInitializationMode", self.c)

    def outputs(self):
        return self.slave.getFloat64([self.vr[n] for n in REAL_OUTPUTS])

    def status(self):
        return self.slave.getInt32([self.vr["status"]])[0]

    def free(self):
        self.slave.freeInstance()


@pytest.fixture(scope="session")
def model3(fmu3_file):
    return read_model_description(str(fmu3_file))


@pytest.fixture(scope="session")
def unzipped3(fmu3_file, tmp_path_factory):
    return extract(str(fmu3_file), unzipdir=str(tmp_path_factory.mktemp("fmu3")))


def test_fmi3_fmu_is_valid_needs_only_libc_and_exports_only_fmi3(fmu3_file, unzipped3, model, model3):
    """The target sunsafepoint_fmu3 writes sunsafepoint-fmi3.fmu (FMI 3.0 Co-Simulation):
    modelDescription.xml, binaries/x86_64-windows/sunsafepoint.dll and
    binaries/x86_64-linux/sunsafepoint.so, which needs only libc and exports exactly FMI
    3.0's functions; validate_fmu finds nothing; the variables are the FMI 2.0 FMU's, with
    the same value references, causality, variability and units, plus the independent
    variable time; no text of its model description speaks of FMI 2.0.
    Verifies: SSP-FMI-13"""
    from fmpy.fmi3 import _FMU3

    with zipfile.ZipFile(fmu3_file) as archive:
        assert sorted(archive.namelist()) == ["binaries/x86_64-linux/sunsafepoint.so",
                                              "binaries/x86_64-windows/sunsafepoint.dll", "modelDescription.xml"]
    so = Path(unzipped3) / "binaries" / "x86_64-linux" / "sunsafepoint.so"
    dynamic = subprocess.run(["readelf", "-d", str(so)], check=True, capture_output=True, text=True).stdout
    assert re.findall(r"\(NEEDED\)\s+Shared library: \[(.+?)\]", dynamic) == ["libc.so.6"]
    symbols = subprocess.run(["nm", "-D", "--defined-only", str(so)], check=True, capture_output=True,
                             text=True).stdout.split("\n")
    exported = sorted(line.split()[2] for line in symbols if len(line.split()) == 3)
    assert exported == sorted(name for name in dir(_FMU3) if name.startswith("fmi3"))
    assert validate_fmu(str(fmu3_file)) == []
    assert model3.fmiVersion == "3.0" and model3.version == C_LIBRARY_VERSION
    assert model3.variableNamingConvention == "structured"
    cs = model3.coSimulation
    assert (cs.canGetAndSetFMUstate, cs.canSerializeFMUstate, cs.hasEventMode) == (True, True, False)
    assert "fmi3ExitInitializationMode runs SunSafePoint_reset" in model3.description
    with zipfile.ZipFile(fmu3_file) as archive:
        assert not re.search(r"fmi2|FMI 2", archive.read("modelDescription.xml").decode())
    two = {v.name: (v.valueReference, v.causality, v.variability, v.initial, v.unit, v.start)
           for v in model.modelVariables}
    three = {v.name: (v.valueReference, v.causality, v.variability, v.initial, v.unit, v.start)
             for v in model3.modelVariables}
    assert three.pop("time") == (29, "independent", "continuous", None, "s", None)
    assert three == two


@pytest.mark.parametrize("check", sorted(MEMO_CHECKS))
def test_fmi3_memo_checks_through_simulate_fmu_match_the_c_library(fmu3_file, library, check):
    """The memo's seven checks through simulate_fmu with the FMI 3.0 FMU give outputs
    identical bit for bit to the C library's after the same calls.
    Verifies: SSP-FMI-14"""
    run_memo_check(fmu3_file, library, check)


def test_fmi3_warnings_errors_and_fmu_state_behave_as_fmi2s(model3, unzipped3, library):
    """Through FMI 3.0: a NaN sun heading gives fmi3Warning with the status named in the
    log and the outputs the C library holds; invalid parameters fail
    fmi3ExitInitializationMode with the status and parameter named, and fmi3Reset recovers;
    a serialized FMU state continues identically bit for bit in a fresh instance; bad calls
    (a step before initialization, an unknown value reference, event mode, Model Exchange)
    return fmi3Error or NULL with a log message.
    Verifies: SSP-FMI-15"""
    a = Instance3(model3, unzipped3)
    bad = dict(NOMINAL, minUnitMag=-1.0)
    assert a.initialize(bad) == FMI_ERROR
    assert "SUNSAFEPOINT_STATUS_INVALID_PARAMETER" in a.log[-1][2] and "check minUnitMag" in a.log[-1][2]
    assert a.status() == library.reset(**bad)
    assert a.call("fmi3Reset", a.c) == FMI_OK
    assert a.initialize(NOMINAL) == FMI_OK
    assert library.reset(**NOMINAL) == 0
    for k, (s, omega) in enumerate(NAN_RUN[:5]):
        status = a.step(k * 0.1, 0.1, s, omega)
        assert a.status() == library.update(s, omega, "nav")
        assert bits(a.outputs()) == bits(oracle_output(library))
        assert status == (FMI_WARNING if k == 3 else FMI_OK)
    assert a.log[-1][:2] == (FMI_WARNING, "logStatusWarning")
    assert "SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR" in a.log[-1][2]
    serialized = a.slave.serializeFMUState(a.slave.getFMUState())
    rest = [(s, omega) for s, omega in NAN_RUN[5:]] * 2
    want = [(a.step((5 + k) * 0.1, 0.1, s, omega), bits(a.outputs())) for k, (s, omega) in enumerate(rest)]
    b = Instance3(model3, unzipped3, "b")
    b.slave.setFMUState(b.slave.deserializeFMUState(serialized))
    assert [(b.step((5 + k) * 0.1, 0.1, s, omega), bits(b.outputs())) for k, (s, omega) in enumerate(rest)] == want
    assert b.call("deserializeFMUState", serialized[:-1]) == FMI_ERROR
    c = Instance3(model3, unzipped3, "c")
    assert c.step(0.0, 0.1, (1.0, 0.0, 0.0), NOMINAL_OMEGA) == FMI_ERROR
    assert "fmi3DoStep must not be called in state instantiated" in c.log[-1][2]
    assert c.call("fmi3Reset", c.c) == FMI_OK
    assert c.initialize(NOMINAL) == FMI_OK
    assert c.call("getFloat64", [999]) == FMI_ERROR and "999 is not the value reference" in c.log[-1][2]
    assert c.call("fmi3Reset", c.c) == FMI_OK and c.initialize(NOMINAL) == FMI_OK
    assert c.call("fmi3EnterEventMode", c.c) == FMI_ERROR and "hasEventMode" in c.log[-1][2]
    assert not c.slave.fmi3InstantiateModelExchange(b"me", model3.guid.encode(), b"", False, False, None,
                                                    c.slave.logMessage)
    assert "Co-Simulation only" in c.log[-1][2]
    for instance in (a, b, c):
        instance.slave.freeInstance()


# ---- both standards: the same tick, tunable parameters, lenient calls ----

TUNABLE = ["minUnitMag", "smallAngle", "omega_RN_B[1]", "omega_RN_B[2]", "omega_RN_B[3]", "sunAxisSpinRate"]
FIXED = [f"sHatBdyCmd[{i}]" for i in (1, 2, 3)]


@pytest.fixture(params=["fmi2", "fmi3"])
def new_instance(request, model, unzipped, model3, unzipped3):
    """Makes instances of the FMI 2.0 or the FMI 3.0 FMU (one test run for each)."""
    if request.param == "fmi2":
        return lambda name="sunsafepoint": Instance(model, unzipped, name)
    return lambda name="sunsafepoint": Instance3(model3, unzipped3, name)


def sun_heading(rng):
    """A sun heading of one of the kinds the update tells apart, for NOMINAL's parameters
    (sHatBdyCmd b3, minUnitMag 0.1, smallAngle 0.01 deg): (kind, heading)."""
    kind = rng.choice(("random", "tiny", "aligned", "opposed", "nonfinite"))
    if kind == "random":
        v = [rng.gauss(0.0, 1.0) for _ in range(3)]
        scale = 10.0 ** rng.uniform(-0.9, 3.0)
        return kind, tuple(scale * x for x in v)
    if kind == "tiny":
        # At and around minUnitMag, far below it, and the zero vector.
        norm = rng.choice((0.1, math.nextafter(0.1, 1.0), math.nextafter(0.1, 0.0), 1e-310, 0.0, 0.05))
        v = [rng.gauss(0.0, 1.0) for _ in range(3)]
        n = math.sqrt(sum(x * x for x in v))
        return kind, tuple(norm * x / n for x in v)
    # Within and just beyond smallAngle of +-b3 (and exactly on the axis).
    angle = rng.choice((0.0, rng.uniform(0.0, 2.0 * NOMINAL["smallAngle"])))
    phase = rng.uniform(0.0, 2.0 * math.pi)
    scale = 10.0 ** rng.uniform(-0.9, 2.0)
    v = (math.sin(angle) * math.cos(phase), math.sin(angle) * math.sin(phase), math.cos(angle))
    if kind == "aligned":
        return kind, tuple(scale * x for x in v)
    if kind == "opposed":
        return kind, (scale * v[0], scale * v[1], -scale * v[2])
    v = [rng.uniform(-1.0, 1.0) for _ in range(3)]
    v[rng.randrange(3)] = rng.choice((math.nan, math.inf, -math.inf))
    return kind, tuple(v)


def body_rate(rng):
    """A body rate, now and then non-finite (a refused update)."""
    omega = [rng.uniform(-0.05, 0.05) for _ in range(3)]
    if rng.random() < 0.02:
        omega[rng.randrange(3)] = math.nan
    return tuple(omega)


def read_at_point(instance, want_status, want, reads=1):
    """Reads the outputs `reads` times at one communication point, after its inputs were set:
    each read gives the C library's update, the first one runs it (fmi2Warning/fmi3Warning
    when its status is not OK, with one warning logged) and the others change nothing."""
    instance.log.clear()
    expected_fmi = FMI_OK if want_status == 0 else FMI_WARNING
    for k in range(reads):
        statuses, reals, status = instance.read()
        assert bits(reals) == want and status == want_status
        assert statuses == ((expected_fmi if k == 0 else FMI_OK), FMI_OK)
    warnings = [m for m in instance.messages() if m[0] == FMI_WARNING]
    assert len(warnings) == (0 if want_status == 0 else 1), instance.messages()


def test_outputs_are_the_update_on_the_inputs_of_the_same_communication_point(new_instance, library, summary):
    """Driven as Basilisk's task runs the module, for 2,000 communication points of random,
    tiny, aligned, opposed and non-finite sun headings (and now and then a non-finite body
    rate): after the inputs are set and before doStep, the outputs and status are the C
    library's SunSafePoint_updateNav on those inputs bit for bit, from t = 0 on; reading
    them again runs no second update (one warning per refused update); inputs set again at
    the same point give a fresh update; doStep returns the warning of a refused update and
    leaves the outputs unchanged.
    Verifies: SSP-FMI-16"""
    rng = random.Random(27)
    a = new_instance()
    assert a.initialize(NOMINAL) == FMI_OK
    assert library.reset(**NOMINAL) == 0
    h, kinds, statuses = 0.5, {}, {}
    for k in range(2000):
        kind, s = sun_heading(rng)
        omega = body_rate(rng)
        kinds[kind] = kinds.get(kind, 0) + 1
        a.set_inputs(s, omega)
        want_status = library.update(s, omega, "nav")
        read_at_point(a, want_status, bits(oracle_output(library)), reads=3 if k % 7 == 0 else 1)
        if k % 11 == 5:  # the master sets the inputs again at this point
            kind, s = sun_heading(rng)
            a.set_inputs(s, omega)
            want_status = library.update(s, omega, "nav")
            read_at_point(a, want_status, bits(oracle_output(library)))
        statuses[want_status] = statuses.get(want_status, 0) + 1
        want = bits(oracle_output(library))
        assert a.do_step(k * h, h) == (FMI_OK if want_status == 0 else FMI_WARNING)
        after, reals, status = a.read()
        assert after == (FMI_OK, FMI_OK) and bits(reals) == want and status == want_status
    a.free()
    names = {v: n for n, v in CONSTANTS.items() if n.startswith("SUNSAFEPOINT_STATUS_")}
    summary([f"FMU {a.prefix} same tick: 2000 points bit-identical to SunSafePoint_updateNav on the same inputs; "
             f"headings {dict(sorted(kinds.items()))}; statuses "
             f"{ {names[s][20:]: n for s, n in sorted(statuses.items())} }"])


def test_tunable_parameters_take_effect_at_the_next_update_as_in_c(new_instance, library):
    """minUnitMag, smallAngle, omega_RN_B and sunAxisSpinRate set between communication
    points (valid values and invalid ones) take effect at the next update exactly as the same
    fields edited in the C library's config: the outputs and status are bit-identical over
    600 points, a value set after the outputs were read at a point gives a fresh update
    there, and the parameters read back as set. sHatBdyCmd stays fixed: setting it in step
    mode is refused.
    Verifies: SSP-FMI-17"""
    rng = random.Random(17)
    a = new_instance()
    assert a.initialize(NOMINAL) == FMI_OK
    assert library.reset(**NOMINAL) == 0
    values = dict(start_values(NOMINAL))
    edited = set()

    def edit():
        name = rng.choice(TUNABLE)
        if name == "minUnitMag":
            value = rng.choice((0.0, 0.5, 1.0, rng.uniform(0.0, 2.0), -1.0, math.nan))
        elif name == "smallAngle":
            value = rng.choice((0.0, 0.1, 1.0, rng.uniform(0.0, 0.5), -0.1, math.inf))
        else:
            value = rng.choice((0.0, rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), math.nan))
        a.set({name: value})
        values[name] = value
        edited.add(name)
        field, _, index = name.partition("[")
        if index:
            getattr(library.config, field)[int(index[0]) - 1] = value
        else:
            setattr(library.config, field, value)

    statuses = set()
    for k in range(600):
        if rng.random() < 0.3:
            edit()
        kind, s = sun_heading(rng)
        omega = tuple(rng.uniform(-0.05, 0.05) for _ in range(3))
        a.set_inputs(s, omega)
        want_status = library.update(s, omega, "nav")
        statuses.add(want_status)
        read_at_point(a, want_status, bits(oracle_output(library)))
        if k % 13 == 0:  # edited after the read: the next read at this point is a fresh update
            edit()
            want_status = library.update(s, omega, "nav")
            read_at_point(a, want_status, bits(oracle_output(library)))
        assert a.do_step(k * 0.1, 0.1) in (FMI_OK, FMI_WARNING)
    assert edited == set(TUNABLE)
    assert {0, CONSTANTS["SUNSAFEPOINT_STATUS_INVALID_PARAMETER"]} <= statuses
    names = TUNABLE + FIXED
    if a.prefix == "fmi2":
        read_back = a.slave.getReal([a.vr[n] for n in names])
    else:
        read_back = a.slave.getFloat64([a.vr[n] for n in names])
    assert bits(read_back) == bits([values[n] for n in names])
    a.log.clear()
    setter = "fmi2SetReal" if a.prefix == "fmi2" else "setFloat64"
    args = (a.c, (ctypes.c_uint32 * 1)(0), 1, (ctypes.c_double * 1)(1.0)) if a.prefix == "fmi2" else ([0], [1.0])
    assert a.call(setter, *args) == FMI_ERROR
    assert "sHatBdyCmd[1] is a fixed parameter" in a.messages()[-1][2]
    a.free()


def test_every_output_depends_on_the_six_inputs_and_four_parameters_are_tunable(model, model3):
    """Both model descriptions, as FMPy's read_model_description reads them: every output
    (the 13 reals and status) depends on the six inputs (<ModelStructure>), with no
    dependency in initialization mode (where they keep their start values); minUnitMag,
    smallAngle, omega_RN_B and sunAxisSpinRate are tunable parameters, sHatBdyCmd fixed.
    Verifies: SSP-FMI-18"""
    for m in (model, model3):
        assert [u.variable.name for u in m.outputs] == REAL_OUTPUTS + ["status"]
        for unknown in m.outputs:
            assert [d.name for d in unknown.dependencies] == SUN + RATE, (m.fmiVersion, unknown.variable.name)
        assert [u.variable.name for u in m.initialUnknowns] == REAL_OUTPUTS + ["status"]
        assert all(u.dependencies == [] for u in m.initialUnknowns)
        parameters = {v.name: v.variability for v in m.modelVariables if v.causality == "parameter"}
        assert parameters == dict([(n, "fixed") for n in FIXED] + [(n, "tunable") for n in TUNABLE])


def test_an_unlisted_log_category_is_ignored_with_a_warning_and_the_instance_goes_on(new_instance, library):
    """SetDebugLogging with a category the FMU does not list (the standard's logEvents, as
    importers pass by default) beside one it lists returns a warning naming the ignored
    category, switches the listed one, and leaves the instance usable: it initializes and
    its outputs are the C library's.
    Verifies: SSP-FMI-19"""
    a = new_instance()
    categories = (ctypes.c_char_p * 2)(b"logEvents", b"logAll")
    assert a.call(f"{a.prefix}SetDebugLogging", a.c, True, 2, categories) == FMI_WARNING
    status, category, message = a.messages()[-1]
    assert (status, category) == (FMI_WARNING, "logStatusWarning")
    assert 'log category "logEvents" ignored' in message
    assert a.initialize(NOMINAL) == FMI_OK
    assert library.reset(**NOMINAL) == 0
    a.set_inputs((1.0, 0.0, 0.0), NOMINAL_OMEGA)
    assert library.update((1.0, 0.0, 0.0), NOMINAL_OMEGA, "nav") == 0
    statuses, reals, status = a.read()
    assert statuses == (FMI_OK, FMI_OK) and status == 0 and bits(reals) == bits(oracle_output(library))
    assert a.do_step(0.0, 0.1) == FMI_OK
    a.free()


def test_calls_with_empty_arrays_succeed(model, unzipped, model3, unzipped3):
    """Array functions the FMUs do not provide succeed when the arrays are empty and refuse
    a value reference: FMI 3.0's Binary, Clock, interval, shift and derivative functions and
    FMI 2.0's derivative functions; the instances go on stepping.
    Verifies: SSP-FMI-20"""
    a = Instance3(model3, unzipped3)
    assert a.initialize(NOMINAL) == FMI_OK
    empty = {
        "fmi3GetBinary": (None, 0, None, None, 0), "fmi3SetBinary": (None, 0, None, None, 0),
        "fmi3GetClock": (None, 0, None), "fmi3SetClock": (None, 0, None),
        "fmi3GetIntervalDecimal": (None, 0, None, None), "fmi3GetIntervalFraction": (None, 0, None, None, None),
        "fmi3GetShiftDecimal": (None, 0, None), "fmi3GetShiftFraction": (None, 0, None, None),
        "fmi3SetIntervalDecimal": (None, 0, None), "fmi3SetIntervalFraction": (None, 0, None, None),
        "fmi3SetShiftDecimal": (None, 0, None), "fmi3SetShiftFraction": (None, 0, None, None),
        "fmi3GetFloat32": (None, 0, None, 0), "fmi3SetUInt64": (None, 0, None, 0),
        "fmi3GetOutputDerivatives": (None, 0, None, None, 0),
        "fmi3GetDirectionalDerivative": (None, 0, None, 0, None, 0, None, 0),
        "fmi3GetAdjointDerivative": (None, 0, None, 0, None, 0, None, 0),
    }
    for function, args in empty.items():
        assert a.call(function, a.c, *args) == FMI_OK, function
    assert a.step(0.0, 0.1, (1.0, 0.0, 0.0), NOMINAL_OMEGA) == FMI_OK
    one = (ctypes.c_uint32 * 1)(0)
    sizes, binaries = (ctypes.c_size_t * 1)(), (ctypes.POINTER(ctypes.c_ubyte) * 1)()
    for function, args, kind in (("fmi3GetBinary", (one, 1, sizes, binaries, 1), "Binary"),
                                 ("fmi3SetClock", (one, 1, (ctypes.c_bool * 1)()), "Clock")):
        assert a.call(function, a.c, *args) == FMI_ERROR
        assert f"0 is not the value reference of a {kind} variable" in a.log[-1][2]
        assert a.call("fmi3Reset", a.c) == FMI_OK and a.initialize(NOMINAL) == FMI_OK
    a.free()
    b = Instance(model, unzipped)
    assert b.initialize(NOMINAL) == FMI_OK
    assert b.call("fmi2GetDirectionalDerivative", b.c, None, 0, None, 0, None, None) == FMI_OK
    assert b.call("fmi2SetRealInputDerivatives", b.c, None, 0, None, None) == FMI_OK
    assert b.call("fmi2GetRealOutputDerivatives", b.c, None, 0, None, None) == FMI_OK
    assert b.step(0.0, 0.1, (1.0, 0.0, 0.0), NOMINAL_OMEGA) == FMI_OK
    b.free()


def test_the_platform_folders_come_from_system_and_processor_and_windows_needs_mingw(tmp_path, fmu_file):
    """Configured for Linux on 64-bit Arm, only the FMI 3.0 FMU is built (aarch64-linux: FMI
    2.0 names no folder for it); on RISC-V, neither, with a message naming the combination;
    without x86_64-w64-mingw32-gcc the FMUs hold their Linux binary only, which the configure
    says, and there is no Windows library to build (the cargo target directory is the test
    command's, so the library is not built again).
    Verifies: SSP-FMI-21"""
    import fmpy

    cmake = shutil.which("cmake") or str(Path(sys.executable).parent / "cmake")
    headers = Path(fmpy.__file__).parent / "c-code"

    def configure(name, *options):
        build = tmp_path / name
        done = subprocess.run([cmake, "-S", str(ROOT), "-B", str(build), "-G", "Unix Makefiles",
                               "-DBUILD_TESTING=OFF", f"-DSUNSAFEPOINT_FMI2_INCLUDE_DIR={headers}", *options],
                              capture_output=True, text=True)
        assert done.returncode == 0, done.stderr
        targets = subprocess.run([cmake, "--build", str(build), "--target", "help"], capture_output=True,
                                 text=True).stdout
        return done.stdout, targets

    # A native build on that processor, as the project sees it (a cross build has no FMUs).
    native = ("-DCMAKE_SYSTEM_NAME=Linux", "-DCMAKE_CROSSCOMPILING=OFF")
    out, targets = configure("arm", *native, "-DCMAKE_SYSTEM_PROCESSOR=aarch64")
    assert "FMI 2.0 names no platform folder for aarch64; no sunsafepoint.fmu" in out
    assert "sunsafepoint_fmu3_binary" in targets and "sunsafepoint_fmu_binary" not in targets
    out, targets = configure("riscv", *native, "-DCMAKE_SYSTEM_PROCESSOR=riscv64")
    assert "no FMU for Linux on riscv64" in out and "sunsafepoint_fmu3_binary" not in targets
    out, targets = configure("no-mingw", "-DSUNSAFEPOINT_MINGW_CC=/nonexistent/x86_64-w64-mingw32-gcc",
                             f"-DSUNSAFEPOINT_CARGO_TARGET_DIR={os.environ.get('CARGO_TARGET_DIR', ROOT / 'target')}")
    assert "no x86_64-w64-mingw32-gcc: the FMUs hold the x86_64-linux binary only" in out
    assert "sunsafepoint_fmu3_binary" in targets and "sunsafepoint_windows_library" not in targets
    subprocess.run([cmake, "--build", str(tmp_path / "no-mingw"), "--target", "sunsafepoint_fmu"], check=True,
                   capture_output=True)
    with zipfile.ZipFile(tmp_path / "no-mingw" / "sunsafepoint.fmu") as archive:
        assert sorted(archive.namelist()) == ["binaries/linux64/sunsafepoint.so", "modelDescription.xml"]


# ---- every decision of the FMUs' C both ways (.ci/fmu_mcdc.sh measures them) ----

def refused(instance, function, *args, says):
    """Calls `function` on the instance: fmi2Error/fmi3Error with an error naming the
    function logged, the instance in the Error state (a step refused), and a reset."""
    instance.log.clear()
    assert instance.call(function, instance.c, *args) == FMI_ERROR, function
    status, category, message = instance.messages()[-1]
    assert (status, category) == (FMI_ERROR, "logStatusError") and function in message and says in message, \
        (function, instance.messages())
    assert instance.do_step(0.0, 0.1) == FMI_ERROR
    assert "must not be called in state error" in instance.messages()[-1][2]
    assert instance.call(f"{instance.prefix}Reset", instance.c) == FMI_OK


def test_debug_logging_follows_set_debug_logging_and_errors_are_always_logged(new_instance):
    """Leaving initialization mode logs a debug message (status OK, category logAll) exactly
    when debug logging is on and logAll among its categories: off at instantiation, on after
    SetDebugLogging(true) for all categories or for logAll, off for another category only
    or after SetDebugLogging(false); errors are logged whatever the settings. A NULL
    category name is ignored with a warning, as an unlisted one is; a NULL category array
    with a count is an error.
    Verifies: SSP-FMI-22"""
    a = new_instance()
    set_logging = f"{a.prefix}SetDebugLogging"
    in_step_mode = "step complete" if a.prefix == "fmi2" else "step mode"

    def debug_messages_of_initialization():
        a.log.clear()
        assert a.initialize(NOMINAL) == FMI_OK
        assert a.call(f"{a.prefix}Reset", a.c) == FMI_OK
        return [m for m in a.messages() if m[0] == FMI_OK]

    def categories(*names):
        return (ctypes.c_char_p * len(names))(*names)

    assert debug_messages_of_initialization() == []
    assert a.call(set_logging, a.c, True, 1, categories(b"logStatusWarning")) == FMI_OK
    assert debug_messages_of_initialization() == []
    assert a.call(set_logging, a.c, True, 1, categories(b"logAll")) == FMI_OK
    (message,) = debug_messages_of_initialization()
    assert message[1] == "logAll"
    assert f"{a.prefix}ExitInitializationMode: SunSafePoint_reset accepted the parameters, now in {in_step_mode}" \
        in message[2]
    assert a.call(set_logging, a.c, False, 0, None) == FMI_OK
    assert debug_messages_of_initialization() == []
    refused(a, f"{a.prefix}DoStep", *((0.0, 0.1, 1) if a.prefix == "fmi2" else
                                      (0.0, 0.1, True, None, None, None, None)),
            says="must not be called in state instantiated")
    assert a.call(set_logging, a.c, True, 0, None) == FMI_OK
    assert len(debug_messages_of_initialization()) == 1
    assert a.call(set_logging, a.c, True, 1, categories(None)) == FMI_WARNING
    assert 'log category "(NULL)" ignored' in a.messages()[-1][2]
    refused(a, set_logging, True, 2, None, says="NULL categories for 2 categories")
    assert a.initialize(NOMINAL) == FMI_OK and a.do_step(0.0, 0.1) == FMI_OK
    a.free()


def test_a_long_message_is_cut_to_the_loggers_buffer(model, unzipped):
    """A message is cut to 511 characters, and the FMI 2.0 logger gets it with each '%'
    doubled: a message of '%' signs (an ignored category's name, echoed) arrives whole.
    Verifies: SSP-FMI-22"""
    a = Instance(model, unzipped)
    name = b"%" * 600
    assert a.call("fmi2SetDebugLogging", a.c, True, 1, (ctypes.c_char_p * 1)(name)) == FMI_WARNING
    head = 'fmi2SetDebugLogging: log category "'
    assert a.log[-1][3] == head + "%%" * (511 - len(head))
    a.free()


def test_fmi2_instantiate_refuses_missing_callbacks_names_and_guids_and_survives_no_memory(model, unzipped):
    """fmi2Instantiate returns NULL for NULL callbacks or missing memory callbacks (no logger
    to tell), a NULL or empty instance name, a NULL GUID (logging why when there is a logger,
    silently otherwise), and when allocateMemory returns NULL, for the instance or for its
    name: then nothing stays allocated. With loggingOn it logs the library's version.
    Verifies: SSP-FMI-23"""
    probe = Instance(model, unzipped, "probe")
    f, guid = probe.slave, model.guid.encode()

    def instantiate(name, callbacks, guid=guid):
        probe.log.clear()
        return f.fmi2Instantiate(name, 1, guid, b"", callbacks if callbacks is None else ctypes.byref(callbacks),
                                 0, 0)

    assert not instantiate(b"x", None) and not probe.log
    for missing in ("allocateMemory", "freeMemory"):
        callbacks = fmi2CallbackFunctions()
        ctypes.memmove(ctypes.byref(callbacks), ctypes.byref(probe.callbacks), ctypes.sizeof(callbacks))
        setattr(callbacks, missing, type(getattr(callbacks, missing))())
        assert not instantiate(b"x", callbacks) and not probe.log, missing
    for name, guid_given, says in ((None, guid, "the instance name must not be empty"),
                                   (b"", guid, "the instance name must not be empty"),
                                   (b"x", None, "the GUID is not that of this FMU")):
        assert not instantiate(name, probe.callbacks, guid_given)
        assert probe.log[-1][1:3] == (FMI_ERROR, "logStatusError") and says in probe.log[-1][3]
    silent = fmi2CallbackFunctions()
    ctypes.memmove(ctypes.byref(silent), ctypes.byref(probe.callbacks), ctypes.sizeof(silent))
    silent.logger = fmi2CallbackLoggerTYPE()
    assert not instantiate(b"", silent) and not probe.log
    # Without a logger an instance still works, and its errors go nowhere.
    quiet = instantiate(b"quiet", silent)
    assert quiet and f.fmi2EnterInitializationMode(quiet) == FMI_OK
    try:
        f.fmi2EnterInitializationMode(quiet)
    except FMICallException as error:
        assert error.status == FMI_ERROR
    f.fmi2FreeInstance(quiet)
    allocations = probe.allocations
    probe.refuse_memory = True
    assert not instantiate(b"x", probe.callbacks)
    probe.refuse_memory = False
    budget = [1]

    def one_allocation(nobj, size):
        if budget[0] == 0:
            return None
        budget[0] -= 1
        return probe._keep[1](nobj, size)

    limited = fmi2CallbackFunctions()
    ctypes.memmove(ctypes.byref(limited), ctypes.byref(probe.callbacks), ctypes.sizeof(limited))
    limited.allocateMemory = fmi2CallbackAllocateMemoryTYPE(one_allocation)
    assert not instantiate(b"x", limited)  # the instance was allocated, its name was not
    assert probe.allocations == allocations + 1 and len(probe.live) == 2  # probe's own two
    probe.free()
    assert not probe.live
    logging = Instance(model, unzipped, "logging", loggingOn=True)
    assert logging.log == [("logging", FMI_OK, "logAll", f"fmi2Instantiate: sunsafepoint {C_LIBRARY_VERSION}")]
    logging.free()


def test_fmi3_instantiate_refuses_bad_arguments_and_do_step_null_outputs(model3, unzipped3):
    """fmi3InstantiateCoSimulation returns NULL for a NULL or empty instance name, a NULL or
    wrong instantiation token, event mode asked for and intermediate variables asked for,
    logging why (and nothing without a callback); with loggingOn it logs the version. An
    instance without a callback logs nothing. Model Exchange and Scheduled Execution are
    refused, logged when there is a callback.
    fmi3DoStep refuses a NULL for each of its four output arguments.
    Verifies: SSP-FMI-23"""
    from fmpy.fmi3 import fmi3IntermediateUpdateCallback, fmi3LogMessageCallback

    a = Instance3(model3, unzipped3)
    f, token = a.slave, model3.guid.encode()
    one = (ctypes.c_uint32 * 1)(a.vr["status"])

    def instantiate(name, token=token, event_mode=False, required=0, log=True, logging=False):
        a.log.clear()
        return f.fmi3InstantiateCoSimulation(name, token, b"", False, logging, event_mode, False, one, required,
                                             None, f.logMessage if log else fmi3LogMessageCallback(),
                                             fmi3IntermediateUpdateCallback())

    for args, says in (((None,), "the instance name must not be empty"),
                       ((b"",), "the instance name must not be empty"),
                       ((b"x", None), "the instantiation token is not that of this FMU's modelDescription.xml"),
                       ((b"x", b"{wrong}"), "the instantiation token is not that of this FMU's modelDescription.xml"),
                       ((b"x", token, True), "this FMU has no event mode (hasEventMode=\"false\")"),
                       ((b"x", token, False, 1), "this FMU provides no intermediate updates")):
        assert not instantiate(*args)
        assert a.log == [(FMI_ERROR, "logStatusError", f"fmi3InstantiateCoSimulation: {says}")], a.log
    assert not instantiate(b"", log=False) and not a.log
    quiet = instantiate(b"quiet", log=False)  # errors go nowhere without a callback
    assert quiet and a.call("fmi3EnterEventMode", quiet) == FMI_ERROR and not a.log
    f.fmi3FreeInstance(quiet)
    for other in ("fmi3InstantiateModelExchange", "fmi3InstantiateScheduledExecution"):
        function = f._functions[other]
        arguments = null_arguments(function.argtypes, 0)
        arguments[:2] = [b"x", token]
        assert not function(*arguments) and not a.log, other  # NULL logMessage (argument 7)
        arguments[6] = f.logMessage
        assert not function(*arguments)
        assert a.log == [(FMI_ERROR, "logStatusError", f"{other}: this FMU supports Co-Simulation only")]
        a.log.clear()
    logging = instantiate(b"logging", logging=True)
    assert a.log == [(FMI_OK, "logAll", f"logging: fmi3InstantiateCoSimulation: sunsafepoint {C_LIBRARY_VERSION}")]
    f.fmi3FreeInstance(logging)
    assert a.initialize(NOMINAL) == FMI_OK
    for k in range(4):
        pointers = [ctypes.byref(ctypes.c_bool()) for _ in range(3)] + [ctypes.byref(ctypes.c_double())]
        pointers[k] = None
        refused(a, "fmi3DoStep", 0.0, 0.1, True, *pointers, says="NULL output argument")
        assert a.initialize(NOMINAL) == FMI_OK
    assert a.do_step(0.0, 0.1) == FMI_OK
    a.free()


def test_experiment_times_are_checked_and_the_stop_time_bounds_the_steps(new_instance):
    """The start time must be finite, and a defined stop time finite and not before it
    (fmi2SetupExperiment, fmi3EnterInitializationMode); an undefined stop time is not looked
    at. Steps must start at the FMU's time, have a finite size > 0, and end by a defined
    stop time (up to rounding): a step to it is taken, one beyond it refused.
    Verifies: SSP-FMI-24"""
    a = new_instance()

    def experiment(start, stop_defined, stop):
        if a.prefix == "fmi2":
            return a.call("fmi2SetupExperiment", a.c, 0, 0.0, start, stop_defined, stop)
        return a.call("fmi3EnterInitializationMode", a.c, False, 0.0, start, stop_defined, stop)

    function = "fmi2SetupExperiment" if a.prefix == "fmi2" else "fmi3EnterInitializationMode"
    says = "the start time must be finite and the stop time finite and not before it"
    for start, stop_defined, stop in ((math.nan, False, 0.0), (math.inf, False, 0.0), (1.0, True, 0.5),
                                      (1.0, True, math.inf), (1.0, True, math.nan)):
        a.log.clear()
        assert experiment(start, stop_defined, stop) == FMI_ERROR, (start, stop_defined, stop)
        assert function in a.messages()[-1][2] and says in a.messages()[-1][2]
        assert a.call(f"{a.prefix}Reset", a.c) == FMI_OK

    def started(start, stop_defined, stop):
        assert experiment(start, stop_defined, stop) == FMI_OK
        if a.prefix == "fmi2":
            assert a.call("fmi2EnterInitializationMode", a.c) == FMI_OK
        a.set(start_values(NOMINAL))
        assert a.call(f"{a.prefix}ExitInitializationMode", a.c) == FMI_OK
        a.set_inputs((1.0, 0.0, 0.0), NOMINAL_OMEGA)

    started(1.0, False, math.nan)  # no stop time: its value does not matter
    assert a.do_step(1.0, 1e6) == FMI_OK
    assert a.call(f"{a.prefix}Reset", a.c) == FMI_OK
    started(1.0, True, 1.3)
    assert a.do_step(1.0, 0.2) == FMI_OK
    a.log.clear()
    assert a.do_step(1.2, 0.2) == FMI_ERROR
    assert "expected a step from t = 1.2 of finite size > 0 up to the stop time, got t = 1.2" in a.messages()[-1][2]
    assert a.call(f"{a.prefix}Reset", a.c) == FMI_OK
    started(1.0, True, 1.3)
    assert a.do_step(1.0, 0.2) == FMI_OK and a.do_step(1.2, 0.1) == FMI_OK  # 1.2 + 0.1 rounds above 1.3
    for t, h in ((1.3, math.inf), (1.3, 0.0), (1.4, 0.1)):
        assert a.call(f"{a.prefix}Reset", a.c) == FMI_OK
        started(1.3, False, 0.0)
        a.log.clear()
        assert a.do_step(t, h) == FMI_ERROR, (t, h)
        message = a.messages()[-1][2]
        assert "expected a step from t = 1.3 of finite size > 0, got" in message, message
    a.free()


def test_value_references_and_arrays_are_checked_before_anything_changes(new_instance):
    """Get and set calls check their arrays and every value reference first: a count of
    values other than of references (FMI 3.0), a NULL array with a count, a reference of
    another variable type or of none, time (FMI 3.0 only: readable, the FMU's time, and not
    settable; in FMI 2.0 no Real), and status (an output) as an integer to set; a refused
    set changes no variable. Empty calls succeed.
    Verifies: SSP-FMI-25"""
    a = new_instance()
    two = a.prefix == "fmi2"
    get_real, set_real = ("fmi2GetReal", "fmi2SetReal") if two else ("fmi3GetFloat64", "fmi3SetFloat64")
    set_int, get_int = ("fmi2SetInteger", "fmi2GetInteger") if two else ("fmi3SetInt32", "fmi3GetInt32")
    real, integer = ("Real", "Integer") if two else ("Float64", "Int32")

    def args(vr, values, n_values=None):
        """The arrays and their counts: as many references as `vr` has (1 for NULL), and
        in FMI 3.0 `n_values` values, by default as many as `values` has (1 for NULL)."""
        nvr = 1 if vr is None else len(vr)
        if n_values is None:
            n_values = 1 if values is None else len(values)
        return (vr, nvr, values) if two else (vr, nvr, values, n_values)

    def vrs(*refs):
        return (ctypes.c_uint32 * len(refs))(*refs)

    def reals(*values):
        return (ctypes.c_double * len(values))(*values)

    assert a.initialize(NOMINAL) == FMI_OK
    assert a.do_step(0.0, 0.25) == FMI_OK
    refused(a, get_real, *args(vrs(a.vr["minUnitMag"]), None), says="got 1, or a NULL array")
    assert a.initialize(NOMINAL) == FMI_OK
    refused(a, set_real, *args(None, reals(1.0)), says="1 value references need 1 values")
    assert a.initialize(NOMINAL) == FMI_OK
    for function in (get_real, set_real):
        refused(a, function, *args(vrs(29 if two else 30), reals(0.0)),
                says=f"{29 if two else 30} is not the value reference of a {real} variable")
        assert a.initialize(NOMINAL) == FMI_OK
    refused(a, get_int, *args(vrs(a.vr["status"], 5), (ctypes.c_int32 * 2)()),
            says=f"5 is not the value reference of an {integer} variable")
    assert a.initialize(NOMINAL) == FMI_OK
    refused(a, set_int, *args(vrs(5), (ctypes.c_int32 * 1)()), says=f"5 is not the value reference of an {integer}")
    assert a.initialize(NOMINAL) == FMI_OK
    refused(a, set_int, *args(vrs(a.vr["status"]), (ctypes.c_int32 * 1)()), says="status is an output")
    assert a.initialize(NOMINAL) == FMI_OK
    assert a.call(set_int, a.c, *args(vrs(), (ctypes.c_int32 * 1)(), 0)) == FMI_OK
    assert a.call(set_real, a.c, *args(vrs(), None, 0)) == FMI_OK
    # A refused set writes nothing, not even the references before the refused one (the
    # Error state allows reading).
    assert a.call(set_real, a.c, *args(vrs(a.vr["minUnitMag"], a.vr["sunAngleErr"]), reals(0.5, 0.0))) == FMI_ERROR
    assert "sunAngleErr is an output and cannot be set" in a.messages()[-1][2]
    got = reals(-1.0)
    assert a.call(get_real, a.c, *args(vrs(a.vr["minUnitMag"]), got)) == FMI_OK
    assert got[0] == NOMINAL["minUnitMag"]
    assert a.call(f"{a.prefix}Reset", a.c) == FMI_OK
    if two:
        a.free()
        return
    assert a.initialize(NOMINAL) == FMI_OK and a.do_step(0.0, 0.25) == FMI_OK
    assert a.slave.getFloat64([29]) == [0.25]
    refused(a, "fmi3GetFloat64", vrs(29), 1, reals(0.0, 0.0), 2, says="1 value references need 1 values")
    assert a.initialize(NOMINAL) == FMI_OK
    refused(a, "fmi3SetFloat64", vrs(29), 1, reals(1.0), 1, says="time is the independent variable")
    a.free()


def test_fmu_state_calls_refuse_null_foreign_and_malformed_states(new_instance):
    """The FMU state functions of both standards refuse a NULL state pointer, a state of
    another instance or none, a NULL size pointer, a NULL or wrong-sized buffer, and bytes
    that are not a serialized state of this FMU (another standard's, another library
    version's, another state size, a state machine state that is none or two); getting or
    deserializing into an FMU state the instance handed out overwrites it; freeing a NULL
    FMU state does nothing; states freed in any order are all released.
    Verifies: SSP-FMI-26"""
    a = new_instance()
    p = a.prefix
    fmu_state = ctypes.c_void_p
    names = {"get": f"{p}GetFMUstate", "set": f"{p}SetFMUstate", "free": f"{p}FreeFMUstate",
             "size": f"{p}SerializedFMUstateSize", "serialize": f"{p}SerializeFMUstate",
             "deserialize": f"{p}DeSerializeFMUstate"}
    if p == "fmi3":
        names = {k: v.replace("FMUstate", "FMUState").replace("DeSerialize", "Deserialize") for k, v in names.items()}
    byte = ctypes.c_char if p == "fmi2" else ctypes.c_uint8  # fmi2Byte, fmi3Byte

    def as_buffer(data):
        return (byte * len(data)).from_buffer_copy(data)

    foreign = (ctypes.c_uint64 * 64)()
    foreign_state = fmu_state(ctypes.addressof(foreign))
    assert a.initialize(NOMINAL) == FMI_OK
    refused(a, names["get"], None, says="NULL FMU state pointer")
    refused(a, names["get"], ctypes.byref(fmu_state(ctypes.addressof(foreign))), says="not an FMU state of this")
    refused(a, names["free"], None, says="NULL FMU state pointer")
    refused(a, names["free"], ctypes.byref(fmu_state(ctypes.addressof(foreign))), says="not an FMU state of this")
    assert a.call(names["free"], a.c, ctypes.byref(fmu_state())) == FMI_OK
    first, second = fmu_state(), fmu_state()
    assert a.call(names["get"], a.c, ctypes.byref(first)) == FMI_OK  # instantiated
    assert a.initialize(NOMINAL) == FMI_OK
    assert a.call(names["get"], a.c, ctypes.byref(second)) == FMI_OK  # step mode
    size = ctypes.c_size_t()
    refused(a, names["size"], foreign_state, ctypes.byref(size), says="not an FMU state of this")
    refused(a, names["size"], second, None, says="NULL size pointer")
    assert a.call(names["size"], a.c, second, ctypes.byref(size)) == FMI_OK
    buffer = (byte * size.value)()
    refused(a, names["serialize"], foreign_state, buffer, size.value, says="not an FMU state of this")
    refused(a, names["serialize"], second, None, size.value, says=f"a buffer of {size.value} bytes is needed")
    refused(a, names["serialize"], second, buffer, size.value - 1, says=f"is needed, got {size.value - 1}")
    assert a.call(names["serialize"], a.c, second, buffer, size.value) == FMI_OK
    serialized = bytes(buffer)
    # The header: magic "SSPF", FMI version, reserved, library version, state size; the
    # state's phase is the third int32 from its end: 4 (step mode) here.
    magic, version, _, library, state_size = struct.unpack_from("<IHHII", serialized)
    assert (magic, version, state_size) == (0x46505353, int(p[-1]), size.value - 16)
    assert struct.unpack_from("<i", serialized, len(serialized) - 12)[0] == 4
    refused(a, names["deserialize"], None, size.value, ctypes.byref(fmu_state()), says="NULL serialized state")

    def edited(offset, form, value):
        data = bytearray(serialized)
        struct.pack_into(form, data, offset, value)
        return bytes(data)

    phase = len(serialized) - 12
    for bad in (edited(4, "<H", 5 - int(p[-1])), edited(8, "<I", library + 1), edited(12, "<I", state_size - 8),
                edited(phase, "<i", 0), edited(phase, "<i", 32), edited(phase, "<i", 6), edited(phase, "<i", -4)):
        refused(a, names["deserialize"], as_buffer(bad), len(bad), ctypes.byref(fmu_state()),
                says="not a serialized state of this FMU")
    refused(a, names["deserialize"], as_buffer(serialized), len(serialized),
            ctypes.byref(fmu_state(ctypes.addressof(foreign))), says="not an FMU state of this")
    # Into a state handed out: `first` (instantiated) becomes the step-mode state.
    assert a.call(names["deserialize"], a.c, as_buffer(serialized), len(serialized), ctypes.byref(first)) == FMI_OK
    assert a.call(names["set"], a.c, first) == FMI_OK
    assert a.do_step(0.0, 0.1) == FMI_OK
    # Getting into a state handed out overwrites it: `second` now holds t = 0.1.
    assert a.call(names["get"], a.c, ctypes.byref(second)) == FMI_OK
    assert a.call(names["set"], a.c, first) == FMI_OK and a.do_step(0.0, 0.1) == FMI_OK
    assert a.call(names["set"], a.c, second) == FMI_OK and a.do_step(0.1, 0.1) == FMI_OK
    third = fmu_state()
    assert a.call(names["get"], a.c, ctypes.byref(third)) == FMI_OK
    freed = first.value
    for state in (second, first, third):  # the middle of the list, its end, its head
        assert a.call(names["free"], a.c, ctypes.byref(state)) == FMI_OK and not state.value
    refused(a, names["set"], fmu_state(freed), says="not an FMU state of this")  # compared, not read
    if p == "fmi2":
        a.refuse_memory = True
        refused(a, names["get"], ctypes.byref(fmu_state()), says="out of memory")
        a.refuse_memory = False
    a.free()
    if p == "fmi2":
        assert not a.live


def test_fmi3_serialized_state_is_refused_by_the_fmi2_fmu(model, unzipped, model3, unzipped3):
    """A serialized FMU state of one standard is refused by the other's FMU.
    Verifies: SSP-FMI-26"""
    two, three = Instance(model, unzipped), Instance3(model3, unzipped3)
    assert two.initialize(NOMINAL) == FMI_OK and three.initialize(NOMINAL) == FMI_OK
    from_two = two.slave.serializeFMUstate(two.slave.getFMUstate())
    from_three = three.slave.serializeFMUState(three.slave.getFMUState())
    assert len(from_two) == len(from_three)
    assert two.call("deSerializeFMUstate", from_three) == FMI_ERROR
    assert three.call("deserializeFMUState", from_two) == FMI_ERROR
    assert "not a serialized state of this FMU" in two.log[-1][3] and "not a serialized state" in three.log[-1][2]
    two.free()
    three.free()


def null_arguments(kinds, count):
    """Arguments of the ctypes types `kinds`: NULL for every pointer and callback, `count`
    for every size_t (every array count), zero for every other number (time 0, step size 0,
    value reference 0, false)."""
    arguments = []
    for kind in kinds:
        code = getattr(kind, "_type_", None)
        if isinstance(kind, type) and issubclass(kind, ctypes._CFuncPtr):
            arguments.append(kind())
        elif not isinstance(code, str) or code in "zZP":
            arguments.append(None)
        else:
            arguments.append(count if kind is ctypes.c_size_t else 0)
    return arguments


def plain_arguments(function, count):
    """null_arguments for an FMPy-loaded FMI function, after its instance argument."""
    return null_arguments(function.argtypes[1:], count)


def sweep(a, functions, count):
    """Calls every function on a fresh instance brought to each state: instantiated, step
    mode (initialized), terminated. Returns {state: the functions that returned OK}; every
    other call returned fmi2Error/fmi3Error with an error naming the function logged."""
    p = a.prefix
    states = {"instantiated": lambda: None,
              "step mode": lambda: a.initialize(NOMINAL),
              "terminated": lambda: (a.initialize(NOMINAL), a.call(f"{p}Terminate", a.c))}
    ok = {}
    for state, reach in states.items():
        ok[state] = set()
        for name, function in sorted(functions.items()):
            reach()
            a.log.clear()
            status = function(a.c, *plain_arguments(function, count))
            if status == FMI_OK:
                ok[state].add(name)
            else:
                assert status == FMI_ERROR, (state, name, status)
                level, category, message = a.messages()[-1]
                assert (level, category) == (FMI_ERROR, "logStatusError") and name in message, (name, message)
            assert a.call(f"{p}Reset", a.c) == FMI_OK
    return ok


FMI2_VALUES = {f"fmi2{kind}{t}" for kind in ("Get", "Set") for t in ("Real", "Integer", "Boolean", "String")}
FMI3_TYPED = ("Float32 Float64 Int8 UInt8 Int16 UInt16 Int32 UInt32 Int64 UInt64 Boolean String Binary Clock "
              "IntervalDecimal IntervalFraction ShiftDecimal ShiftFraction").split()
FMI3_VALUES = {f"fmi3{kind}{t}" for kind in ("Get", "Set") for t in FMI3_TYPED}
FMI2_NOT_PROVIDED = {"fmi2GetDirectionalDerivative", "fmi2SetRealInputDerivatives", "fmi2GetRealOutputDerivatives"}
FMI3_NOT_PROVIDED = {"fmi3GetVariableDependencies", "fmi3GetDirectionalDerivative", "fmi3GetAdjointDerivative",
                     "fmi3GetOutputDerivatives"}


@pytest.mark.parametrize("standard", ["fmi2", "fmi3"])
def test_every_entry_point_refuses_a_null_instance_and_answers_in_each_state(standard, model, unzipped, model3,
                                                                            unzipped3):
    """Every exported function that takes an instance returns fmi2Error/fmi3Error for a NULL
    one, logging nothing (there is no instance to log through); fmi2FreeInstance and
    fmi3FreeInstance ignore NULL; GetVersion (and fmi2GetTypesPlatform) name the standard
    (and its default types). Called in the states instantiated, step mode and
    terminated with NULL arrays and zero numbers, each returns OK exactly where it may be
    called in that state and asks for nothing: the value functions (FMI 2.0's Real and
    Integer ones only where the state machine allows them), the functions not provided
    when asked for nothing, SetDebugLogging, Reset, and in their states SetupExperiment,
    EnterInitializationMode and Terminate; and otherwise fmi2Error/fmi3Error, with an error
    that names the function (a state not allowed, a NULL pointer, a step of size 0, a
    function not provided). With counts of 1 and NULL arrays, only Reset and the state
    machine's steps succeed.
    Verifies: SSP-FMI-9, SSP-FMI-20"""
    two = standard == "fmi2"
    a = Instance(model, unzipped) if two else Instance3(model3, unzipped3)
    takes_no_instance = {f"{standard}{name}" for name in ("GetTypesPlatform", "GetVersion", "Instantiate",
                                                           "FreeInstance", "InstantiateCoSimulation",
                                                           "InstantiateModelExchange",
                                                           "InstantiateScheduledExecution")}
    functions = {name: f for name, f in a.slave._functions.items() if name not in takes_no_instance}
    assert len(functions) == (30 if two else 70)  # every export but those
    for name, function in sorted(functions.items()):
        assert function(None, *plain_arguments(function, 0)) == FMI_ERROR, name
    assert not a.log
    a.slave._functions[f"{standard}FreeInstance"](None)
    assert a.slave._functions[f"{standard}GetVersion"]() == (b"2.0" if two else b"3.0")
    if two:
        assert a.slave._functions["fmi2GetTypesPlatform"]() == b"default"
    common = {f"{standard}SetDebugLogging", f"{standard}Reset"}
    if two:
        gettable = {f"fmi2Get{t}" for t in ("Real", "Integer", "Boolean", "String")}
        settable = FMI2_VALUES - gettable
        want = {"instantiated": common | settable | FMI2_NOT_PROVIDED | {"fmi2SetupExperiment",
                                                                         "fmi2EnterInitializationMode"},
                "step mode": common | FMI2_VALUES | FMI2_NOT_PROVIDED | {"fmi2Terminate"},
                "terminated": common | gettable | FMI2_NOT_PROVIDED}
        with_counts = {"instantiated": {"fmi2Reset", "fmi2SetupExperiment", "fmi2EnterInitializationMode"},
                       "step mode": {"fmi2Reset", "fmi2Terminate"}, "terminated": {"fmi2Reset"}}
    else:
        stateful = {"fmi3GetFloat64", "fmi3SetFloat64", "fmi3GetInt32", "fmi3SetInt32"}
        free_values = FMI3_VALUES - stateful
        want = {"instantiated": common | free_values | FMI3_NOT_PROVIDED | {"fmi3SetFloat64", "fmi3SetInt32",
                                                                              "fmi3EnterInitializationMode"},
                "step mode": common | FMI3_VALUES | FMI3_NOT_PROVIDED | {"fmi3Terminate"},
                "terminated": common | free_values | FMI3_NOT_PROVIDED | {"fmi3GetFloat64", "fmi3GetInt32"}}
        with_counts = {"instantiated": {"fmi3Reset", "fmi3EnterInitializationMode"},
                       "step mode": {"fmi3Reset", "fmi3Terminate"}, "terminated": {"fmi3Reset"}}
    assert sweep(a, functions, 0) == want
    assert sweep(a, functions, 1) == with_counts
    a.free()


def test_fmi2_status_queries(model, unzipped):
    """fmi2GetStatus, fmi2GetIntegerStatus and fmi2GetStringStatus return fmi2Discard
    (nothing is asynchronous); fmi2GetRealStatus gives fmi2LastSuccessfulTime and
    fmi2GetBooleanStatus fmi2Terminated (false), fmi2Discard for the other kinds; each
    refuses a NULL value pointer and the state instantiated with fmi2Error, logged.
    Verifies: SSP-FMI-9"""
    DO_STEP_STATUS, PENDING_STATUS, LAST_SUCCESSFUL_TIME, TERMINATED = range(4)
    a = Instance(model, unzipped)
    integer, real, boolean, string = ctypes.c_int(), ctypes.c_double(), ctypes.c_int(7), ctypes.c_char_p()
    queries = {"fmi2GetStatus": integer, "fmi2GetRealStatus": real, "fmi2GetIntegerStatus": integer,
               "fmi2GetBooleanStatus": boolean, "fmi2GetStringStatus": string}
    for function, value in queries.items():
        refused(a, function, DO_STEP_STATUS, ctypes.byref(value), says="must not be called in state instantiated")
        assert a.initialize(NOMINAL) == FMI_OK
        refused(a, function, DO_STEP_STATUS, None, says="NULL value pointer")
    assert a.initialize(NOMINAL) == FMI_OK and a.do_step(0.0, 0.375) == FMI_OK
    for function, value in queries.items():
        for kind in range(4):
            answered = (function, kind) in {("fmi2GetRealStatus", LAST_SUCCESSFUL_TIME),
                                            ("fmi2GetBooleanStatus", TERMINATED)}
            assert a.call(function, a.c, kind, ctypes.byref(value)) == (FMI_OK if answered else FMI_DISCARD)
    assert real.value == 0.375 and boolean.value == 0
    assert a.call("fmi2Terminate", a.c) == FMI_OK
    assert a.call("fmi2GetRealStatus", a.c, LAST_SUCCESSFUL_TIME, ctypes.byref(real)) == FMI_OK
    a.free()
