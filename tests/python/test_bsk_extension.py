"""The Basilisk extension (basilisk/, installed as sunsafepoint-bsk) as a drop-in for
Basilisk 2.12.1's sunSafePoint: the same attributes, messages and Reset errors, the memo's
unit cases through a Basilisk simulation with both modules side by side in one process,
input reading as Basilisk reads, refused updates logged once with the output held, a
non-finite sun heading publishing the no-sun guidance, and our answers where Basilisk's
are wrong."""

import importlib.metadata
import math
import re
import subprocess
import tomllib

import pytest
from Basilisk.architecture import bskLogging, messaging
from Basilisk.fswAlgorithms import sunSafePoint as basilisk_sunSafePoint
from Basilisk.utilities import SimulationBaseClass, macros

from bindings import STATUS_OK
from test_basilisk_unit_cases import CASES, NOMINAL, OMEGA_BN_B, TOLERANCE, minus

from sunsafepoint_bsk import sunSafePoint

MODULES = {"basilisk": basilisk_sunSafePoint.sunSafePoint, "extension": sunSafePoint.sunSafePoint}
ATTRIBUTES = ("ModelTag", "sHatBdyCmd", "minUnitMag", "smallAngle", "omega_RN_B", "sunAxisSpinRate",
              "sunAngleErr", "sunMnvrVec", "eHat180_B", "attGuidanceOutBuffer")
MESSAGES = ("sunDirectionInMsg", "imuInMsg", "attGuidanceOutMsg")
OUTPUT_FIELDS = ("sigma_BR", "omega_BR_B", "omega_RN_B", "domega_RN_B")
STEP = macros.sec2nano(1.0)


class Simulation:
    """One Basilisk simulation with a task at 1 Hz, Basilisk's module and the extension in it
    (either may be left out), both reading the same two NavAttMsg inputs, each output
    recorded."""

    def __init__(self, parameters, kinds=("basilisk", "extension")):
        self.sim = SimulationBaseClass.SimBaseClass()
        self.sim.CreateNewProcess("process").addTask(self.sim.CreateNewTask("task", STEP))
        self.sun = messaging.NavAttMsgPayload()
        self.rate = messaging.NavAttMsgPayload()
        self.sun_msg = messaging.NavAttMsg()
        self.rate_msg = messaging.NavAttMsg()
        self.modules, self.recorders = {}, {}
        for kind in kinds:
            module = MODULES[kind]()
            module.ModelTag = f"sunSafePoint_{kind}"
            for name, value in parameters.items():
                setattr(module, name, list(value) if isinstance(value, tuple) else value)
            module.sunDirectionInMsg.subscribeTo(self.sun_msg)
            module.imuInMsg.subscribeTo(self.rate_msg)
            self.sim.AddModelToTask("task", module)
            recorder = module.attGuidanceOutMsg.recorder()
            self.sim.AddModelToTask("task", recorder)
            self.modules[kind], self.recorders[kind] = module, recorder
        self.steps = 0

    def write(self, s, omega_BN_B=OMEGA_BN_B):
        self.sun.vehSunPntBdy = list(s)
        self.sun_msg.write(self.sun, self.steps * STEP)
        self.rate.omega_BN_B = list(omega_BN_B)
        self.rate_msg.write(self.rate, self.steps * STEP)

    def start(self):
        self.sim.InitializeSimulation()

    def step(self):
        """Runs the task once more (the first call runs the update at t = 0)."""
        self.sim.ConfigureStopTime(self.steps * STEP)
        self.sim.ExecuteSimulation()
        self.steps += 1

    def output(self, kind):
        out = self.modules[kind].attGuidanceOutMsg.read()
        return {name: tuple(getattr(out, name)) for name in OUTPUT_FIELDS}


def assert_close(name, got, want, tolerance=TOLERANCE):
    assert all(abs(g - w) <= tolerance for g, w in zip(got, want)), f"{name}: got {got}, want {want}"


def test_the_wheel_carries_one_shared_library_that_needs_no_other():
    """Verifies: SSP-BSK-1"""
    files = importlib.metadata.files("sunsafepoint-bsk")
    shared = [f for f in files if re.search(r"\.so(\.|$)", f.name)]
    assert [f.name.split(".")[0] for f in shared] == ["_sunSafePoint"], shared
    assert importlib.metadata.version("sunsafepoint-bsk") == sunSafePoint_version()
    dynamic = subprocess.run(["readelf", "-d", str(shared[0].locate())], check=True, capture_output=True, text=True)
    needed = re.findall(r"\(NEEDED\)\s+Shared library: \[(.*)\]", dynamic.stdout)
    assert needed and not [n for n in needed if "sunsafepoint" in n or "Basilisk" in n], needed


def sunSafePoint_version():
    """The release version: the root Cargo.toml's [workspace.package] version."""
    from bindings import ROOT

    with open(ROOT / "Cargo.toml", "rb") as manifest:
        return tomllib.load(manifest)["workspace"]["package"]["version"]


def test_attributes_and_messages_are_basilisks():
    """The same attribute names, Python types and defaults, the same message classes and
    the same refusal of unknown attributes as Basilisk's module.
    Verifies: SSP-BSK-2"""
    theirs, ours = basilisk_sunSafePoint.sunSafePoint(), sunSafePoint.sunSafePoint()
    assert type(ours).__name__ == "sunSafePoint"
    assert isinstance(ours, type(ours).__mro__[1]) and type(ours).__mro__[1].__name__ == "SysModel"
    for name in ATTRIBUTES:
        mine, reference = getattr(ours, name), getattr(theirs, name)
        assert type(mine).__name__ == type(reference).__name__, name
        if name != "attGuidanceOutBuffer":
            assert mine == reference, name
    for name in MESSAGES:
        assert type(getattr(ours, name)) is type(getattr(theirs, name)), name
    assert type(ours.sunDirectionInMsg) is messaging.NavAttMsg_C
    assert type(ours.attGuidanceOutMsg) is messaging.AttGuidMsg_C
    ours.sHatBdyCmd = [0.0, 0.0, 2.0]
    assert ours.sHatBdyCmd == [0.0, 0.0, 2.0]
    for module in (theirs, ours):
        with pytest.raises(ValueError):
            module.sHatBdyCmdd = [0.0, 0.0, 1.0]
    ours.bskLogger.setLogLevel(bskLogging.BSK_WARNING)
    assert ours.bskLogger.getLogLevel() == bskLogging.BSK_WARNING


IMPORT_ORDERS = {
    "extension first": "from sunsafepoint_bsk import sunSafePoint as ours\n"
                       "from Basilisk.fswAlgorithms import sunSafePoint as theirs\n",
    "Basilisk first": "from Basilisk.fswAlgorithms import sunSafePoint as theirs\n"
                      "from sunsafepoint_bsk import sunSafePoint as ours\n",
}
SIDE_BY_SIDE = """
from Basilisk.architecture import messaging
a, b = theirs.sunSafePoint(), ours.sunSafePoint()
assert "SunSafePointModule" in repr(b) and "SunSafePointModule" not in repr(a), (repr(a), repr(b))
assert not isinstance(b, type(a)) and not isinstance(a, type(b))
for module in (a, b):
    assert type(module.sunDirectionInMsg) is messaging.NavAttMsg_C
    assert type(module.attGuidanceOutMsg) is messaging.AttGuidMsg_C
    module.sHatBdyCmd = [0.0, 0.0, 1.0]
    source = messaging.NavAttMsg().write(messaging.NavAttMsgPayload())
    module.sunDirectionInMsg.subscribeTo(source)
    module.imuInMsg.subscribeTo(source)
    module.SelfInit()
    module.Reset(0)
print("side by side ok")
"""


@pytest.mark.parametrize("order", IMPORT_ORDERS)
def test_both_modules_in_one_process_in_either_import_order(order):
    """Each module keeps its own SWIG type (the extension's C++ class has its own name), and
    both hand out Basilisk's message classes, whichever is imported first.
    Verifies: SSP-BSK-5"""
    import sys

    run = subprocess.run([sys.executable, "-c", IMPORT_ORDERS[order] + SIDE_BY_SIDE],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0 and "side by side ok" in run.stdout, run.stderr


def test_messages_wire_as_basilisks():
    """The input ports subscribe to C++ and C messages and report it; the output feeds a
    C module's input and a recorder that records every step.
    Verifies: SSP-BSK-3"""
    parameters = {**NOMINAL}
    sim = Simulation(parameters, kinds=("extension",))
    module = sim.modules["extension"]
    assert module.sunDirectionInMsg.isSubscribedTo(sim.sun_msg)
    assert module.imuInMsg.isSubscribedTo(sim.rate_msg)
    assert not module.sunDirectionInMsg.isSubscribedTo(messaging.NavAttMsg())
    c_source = messaging.NavAttMsg_C()
    module.imuInMsg.subscribeTo(c_source)
    assert module.imuInMsg.isSubscribedTo(c_source) and not module.imuInMsg.isSubscribedTo(sim.rate_msg)
    module.imuInMsg.subscribeTo(sim.rate_msg)
    downstream = messaging.AttGuidMsg_C()
    downstream.subscribeTo(module.attGuidanceOutMsg)
    assert downstream.isSubscribedTo(module.attGuidanceOutMsg)

    sim.start()
    for s in [(1.0, 0.0, 0.0), (0.0, 0.0, 2.0), (1.0, 0.0, 0.0)]:
        sim.write(s)
        sim.step()
    recorder = sim.recorders["extension"]
    assert list(recorder.times()) == [0, STEP, 2 * STEP]
    t90 = math.tan(math.pi / 8)
    for row, want in zip(recorder.sigma_BR, [(0.0, -t90, 0.0), (0.0, 0.0, 0.0), (0.0, -t90, 0.0)]):
        assert_close("recorded sigma_BR", row, want)
    assert tuple(downstream.read().sigma_BR) == tuple(module.attGuidanceOutMsg.read().sigma_BR)
    assert module.attGuidanceOutMsg.read().sigma_BR[1] == pytest.approx(-t90, abs=TOLERANCE)


@pytest.mark.parametrize("case", CASES)
def test_unit_case_in_a_simulation_side_by_side(case):
    """Basilisk's seven unit cases, with Basilisk's module and the extension in one
    simulation reading the same messages: both give the memo's values within 1e-12.
    Verifies: SSP-BSK-4, SSP-BSK-5"""
    changes, s, sigma_BR, omega_RN_B = CASES[case]
    want = {"sigma_BR": sigma_BR, "omega_BR_B": minus(OMEGA_BN_B, omega_RN_B), "omega_RN_B": omega_RN_B,
            "domega_RN_B": (0.0, 0.0, 0.0)}
    sim = Simulation({**NOMINAL, **changes})
    sim.start()
    sim.write(s)
    sim.step()
    for kind in sim.modules:
        out = sim.output(kind)
        for field, value in want.items():
            assert_close(f"{kind} {field}", out[field], value)
    ours, theirs = sim.modules["extension"], sim.modules["basilisk"]
    assert abs(ours.sunAngleErr - theirs.sunAngleErr) <= TOLERANCE
    assert_close("sunMnvrVec", ours.sunMnvrVec, theirs.sunMnvrVec)
    assert_close("sHatBdyCmd after Reset", ours.sHatBdyCmd, theirs.sHatBdyCmd)
    assert_close("eHat180_B", ours.eHat180_B, theirs.eHat180_B)


def reset_error(kind, subscribe, sHatBdyCmd):
    module = MODULES[kind]()
    module.ModelTag = "sunSafePoint"
    module.sHatBdyCmd = sHatBdyCmd
    source = messaging.NavAttMsg()
    for name in subscribe:
        getattr(module, name).subscribeTo(source)
    module.SelfInit()
    with pytest.raises(bskLogging.BasiliskError) as error:
        module.Reset(0)
    return str(error.value)


@pytest.mark.parametrize("subscribe", [(), ("sunDirectionInMsg",), ("imuInMsg",)])
def test_reset_raises_basilisks_error_for_an_unconnected_input(subscribe):
    """Verifies: SSP-BSK-6"""
    axis = [0.0, 0.0, 1.0]
    assert reset_error("extension", subscribe, axis) == reset_error("basilisk", subscribe, axis)


@pytest.mark.parametrize("sHatBdyCmd", [[0.0, 0.0, 0.0], [0.0, 0.0, 0.05], [0.0, 0.0, 0.0999999], [0.05, 0.05, 0.05]])
def test_reset_raises_basilisks_error_for_a_short_axis(sHatBdyCmd):
    """Verifies: SSP-BSK-6"""
    both = ("sunDirectionInMsg", "imuInMsg")
    reset_error("basilisk", both, sHatBdyCmd)
    assert "SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS" in reset_error("extension", both, sHatBdyCmd)


@pytest.mark.parametrize("sHatBdyCmd", [[0.0, 0.0, 0.1], [0.0, 0.1, 0.0], [0.0, 0.0, -5.0]])
def test_reset_accepts_an_axis_of_norm_0_1_and_longer_as_basilisk_does(sHatBdyCmd):
    """Verifies: SSP-BSK-6"""
    for kind in MODULES:
        sim = Simulation({**NOMINAL, "sHatBdyCmd": tuple(sHatBdyCmd)}, kinds=(kind,))
        sim.start()
        norm = math.sqrt(sum(x * x for x in sHatBdyCmd))
        assert_close(f"{kind} sHatBdyCmd", sim.modules[kind].sHatBdyCmd, [x / norm for x in sHatBdyCmd])


def test_initialize_simulation_raises_the_reset_error():
    """Verifies: SSP-BSK-6"""
    sim = Simulation({**NOMINAL, "sHatBdyCmd": (0.0, 0.0, 0.01)}, kinds=("extension",))
    with pytest.raises(bskLogging.BasiliskError, match="INVALID_COMMANDED_AXIS"):
        sim.start()


@pytest.mark.parametrize("changes, status", [
    ({"sHatBdyCmd": (math.nan, 0.0, 1.0)}, "SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS"),
    ({"minUnitMag": -0.1}, "SUNSAFEPOINT_STATUS_INVALID_PARAMETER"),
    ({"omega_RN_B": (0.0, math.inf, 0.0)}, "SUNSAFEPOINT_STATUS_INVALID_PARAMETER"),
])
def test_reset_refuses_parameters_basilisk_accepts(changes, status):
    """Basilisk 2.12.1 accepts these and computes with them; the extension raises its
    error, naming the status.
    Verifies: SSP-BSK-6, SSP-BSK-9"""
    sim = Simulation({**NOMINAL, **changes}, kinds=("basilisk",))
    sim.start()
    with pytest.raises(bskLogging.BasiliskError, match=status):
        Simulation({**NOMINAL, **changes}, kinds=("extension",)).start()


def test_inputs_linked_but_never_written_read_as_basilisks():
    """Both inputs subscribed to messages never written: Basilisk's module reads zeros and
    commands the search rate; so does the extension.
    Verifies: SSP-BSK-3, SSP-BSK-5"""
    sim = Simulation(NOMINAL)
    sim.start()
    sim.step()
    sim.step()
    ours, theirs = sim.output("extension"), sim.output("basilisk")
    assert ours == theirs
    assert ours["omega_RN_B"] == NOMINAL["omega_RN_B"] and ours["sigma_BR"] == (0.0, 0.0, 0.0)


@pytest.mark.parametrize("bad", [(0.0, math.inf, 0.0), (math.nan, 0.0, 0.0)])
def test_refused_update_mid_run_is_logged_and_the_output_held(capfd, bad):
    """A non-finite body rate for two steps in the middle of a run: the refusal logs one
    warning (not one per step) naming the status, what is published (the last guidance, and
    when) and what to do; the output message keeps its last value and time tag, the run goes
    on, and the first good input after it is used, with one line saying so. (Until 1.1.0 a
    NaN sun heading was refused like this; since 1.2.0 it publishes the no-sun guidance,
    below.)
    Verifies: SSP-BSK-7"""
    sim = Simulation(NOMINAL, kinds=("extension",))
    module = sim.modules["extension"]
    sim.start()
    good = (1.0, 0.0, 0.0)
    sim.write(good)
    sim.step()
    held = sim.output("extension")
    held_time = module.attGuidanceOutMsg.header.timeWritten
    capfd.readouterr()
    for _ in range(2):
        sim.write((math.nan, 0.0, 0.0), bad)  # the sun heading too: the rate's refusal wins
        sim.step()
        assert sim.output("extension") == held
        assert module.attGuidanceOutMsg.header.timeWritten == held_time
    log = capfd.readouterr().out
    warnings = [line for line in log.splitlines() if "BSK_WARNING" in line]
    assert len(warnings) == 1, log
    assert "SUNSAFEPOINT_STATUS_NONFINITE_BODY_RATE" in warnings[0] and "sunSafePoint_extension" in warnings[0]
    assert "holding the guidance published at 0.000 s" in warnings[0] and "imuInMsg" in warnings[0]
    sim.write((0.0, 0.0, 2.0))
    sim.step()
    assert sim.output("extension")["sigma_BR"] == (0.0, 0.0, 0.0)
    assert module.attGuidanceOutMsg.header.timeWritten == 3 * STEP
    recorded = [tuple(row) for row in sim.recorders["extension"].sigma_BR]
    assert recorded[1] == recorded[2] == recorded[0] == held["sigma_BR"]
    assert "succeeds again (after SUNSAFEPOINT_STATUS_NONFINITE_BODY_RATE)" in capfd.readouterr().out


def test_a_refusal_before_anything_was_published_says_so(capfd):
    """A non-finite rate from the first step: one warning, saying nothing has been published
    yet and what to check (the recorder warns, as it does for any unwritten message).
    Verifies: SSP-BSK-7"""
    sim = Simulation(NOMINAL, kinds=("extension",))
    sim.start()
    capfd.readouterr()
    for _ in range(2):
        sim.write((1.0, 0.0, 0.0), (math.nan, 0.0, 0.0))
        sim.step()
    log = capfd.readouterr().out.splitlines()
    warnings = [line for line in log if "BSK_WARNING" in line and "sunSafePoint_extension" in line]
    assert len(warnings) == 1 and "nothing published yet: check the rate source of imuInMsg" in warnings[0], log


@pytest.mark.parametrize("bad", [(math.nan, 0.0, 1.0), (0.0, math.inf, 0.0), (0.0, 0.0, -math.inf)])
def test_nonfinite_sun_heading_publishes_the_no_sun_guidance(capfd, bad):
    """A NaN or infinite sun heading from the first step, then for three steps mid-run: each
    step publishes the no-sun guidance (sigma_BR = 0, the search rate), with a new time tag,
    the telemetry as it was; one warning when the failure starts, saying what is published
    and what to check, one line when the heading is back. For a NaN heading Basilisk's
    module gives the same output (it takes NaN as no sun; an infinite one it hands on as NaN).
    Verifies: SSP-BSK-11"""
    sim = Simulation(NOMINAL)
    module = sim.modules["extension"]
    sim.start()
    no_sun = {"sigma_BR": (0.0, 0.0, 0.0), "omega_BR_B": tuple(w - r for w, r in zip(OMEGA_BN_B, NOMINAL["omega_RN_B"])),
              "omega_RN_B": tuple(NOMINAL["omega_RN_B"]), "domega_RN_B": (0.0, 0.0, 0.0)}
    capfd.readouterr()
    sim.write(bad)
    sim.step()
    assert sim.output("extension") == no_sun and module.attGuidanceOutMsg.header.timeWritten == 0
    sim.write((1.0, 0.0, 0.0))
    sim.step()
    telemetry = (module.sunAngleErr, list(module.sunMnvrVec))
    assert telemetry[0] == math.pi / 2
    for step in range(2, 5):
        sim.write(bad)
        sim.step()
        assert sim.output("extension") == no_sun
        assert module.attGuidanceOutMsg.header.timeWritten == step * STEP
        assert (module.sunAngleErr, list(module.sunMnvrVec)) == telemetry
        if math.isnan(bad[0]):
            assert sim.output("basilisk") == no_sun
    sim.write((1.0, 0.0, 0.0))
    sim.step()
    assert sim.output("extension")["sigma_BR"] != (0.0, 0.0, 0.0)
    log = capfd.readouterr().out
    warnings = [line for line in log.splitlines() if "BSK_WARNING" in line and "sunSafePoint_extension" in line]
    assert len(warnings) == 2, log
    for line in warnings:
        assert "SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR" in line and "publishing the no-sun guidance" in line, line
        assert "sunDirectionInMsg" in line, line
    assert log.count("succeeds again (after SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR)") == 2, log


def test_parameters_take_effect_as_the_library_rule_says(capfd):
    """The library's parameter rule in the extension: sHatBdyCmd edited mid-run waits for the
    next Reset (the updates keep the reset's axis, with no warning), a tuning parameter
    (minUnitMag) takes effect at the next step, and Reset applies the new axis.
    Verifies: SSP-BSK-12"""
    sim = Simulation(NOMINAL, kinds=("extension",))
    module = sim.modules["extension"]
    sim.start()
    sim.write((1.0, 0.0, 0.0))
    sim.step()
    before = sim.output("extension")
    assert before["sigma_BR"] != (0.0, 0.0, 0.0)
    assert math.isclose(module.sunAngleErr, math.pi / 2)
    capfd.readouterr()
    module.sHatBdyCmd = [1.0, 0.0, 0.0]
    sim.step()
    assert sim.output("extension") == before
    assert not [line for line in capfd.readouterr().out.splitlines() if "BSK_WARNING" in line]
    module.minUnitMag = 2.0
    sim.step()
    assert sim.output("extension")["sigma_BR"] == (0.0, 0.0, 0.0)
    assert math.isclose(module.sunAngleErr, math.pi / 2)
    module.minUnitMag = 0.0
    module.Reset(sim.steps * STEP)
    sim.step()
    assert module.sunAngleErr == 0.0
    assert list(module.sHatBdyCmd) == [1.0, 0.0, 0.0]


@pytest.mark.parametrize("case, parameters, s", [
    ("exact opposition, smallAngle = 0", {"sHatBdyCmd": (0.0, 0.0, 1.0)}, (0.0, 0.0, -1.0)),
    ("exact opposition, off-axis", {"sHatBdyCmd": (1.0, 2.0, 3.0)}, None),
    ("huge sun heading", {"sHatBdyCmd": (0.0, 0.0, 1.0)}, (1e300, 0.0, 1e300)),
    ("tiny sun heading", {"sHatBdyCmd": (0.0, 0.0, 1.0)}, (3e-300, 0.0, 4e-300)),
    ("1e-9 rad from aligned", {"sHatBdyCmd": (0.0, 0.0, 1.0)}, (1e-9, 0.0, 1.0)),
    ("1e-9 rad from opposed", {"sHatBdyCmd": (0.0, 0.0, 1.0)}, (1e-9, 0.0, -1.0)),
])
def test_our_answer_where_basilisks_is_wrong(library, case, parameters, s):
    """Inputs where Basilisk 2.12.1 loses accuracy or fails: the extension's output is our
    library's, bit for bit (the library's accuracy there is checked against exact arithmetic
    in test_degenerate.py and test_exact_arithmetic.py).
    Verifies: SSP-BSK-8"""
    assert library.reset(**parameters) == STATUS_OK
    if s is None:
        c, _ = library.held_axes()
        s = tuple(-x for x in c)
    sim = Simulation(parameters)
    sim.start()
    sim.write(s)
    sim.step()
    assert library.update(s, OMEGA_BN_B, "nav") == STATUS_OK
    want = library.output()
    ours, theirs = sim.output("extension"), sim.output("basilisk")
    for name in OUTPUT_FIELDS:
        assert ours[name] == tuple(want[name]), (name, ours[name], want[name])
    assert sim.modules["extension"].sunAngleErr == want["sunAngleErr"]
    assert ours != theirs, "Basilisk's answer was expected to differ here"
