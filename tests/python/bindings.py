"""ctypes mirror of include/sunsafepoint.h and a thin caller for the shared library.

The Structures list the header's fields in order with the header's types, so ctypes lays
them out as the C compiler does; test_bindings.py checks them against the header text.
"""

import ctypes
import re
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
HEADER = ROOT / "include" / "sunsafepoint.h"
# The C libraries' version (the header's, the FMUs', the extension's): [workspace.package] in
# Cargo.toml; the Rust crate's own version, in [package], is another.
C_LIBRARY_VERSION = tomllib.loads((ROOT / "Cargo.toml").read_text())["workspace"]["package"]["version"]
LIBRARY = ROOT / "target" / "release" / "libsunsafepoint.so"

Vec3 = ctypes.c_double * 3


class SunSafePointConfig(ctypes.Structure):
    _fields_ = [
        ("sHatBdyCmd", Vec3),
        ("minUnitMag", ctypes.c_double),
        ("smallAngle", ctypes.c_double),
        ("omega_RN_B", Vec3),
        ("sunAxisSpinRate", ctypes.c_double),
        ("eHat180_B", Vec3),
        ("sunAngleErr", ctypes.c_double),
        ("sunMnvrVec", Vec3),
        ("resetState", ctypes.c_uint32),
    ]


class NavAttMsgPayload(ctypes.Structure):
    _fields_ = [
        ("timeTag", ctypes.c_double),
        ("sigma_BN", Vec3),
        ("omega_BN_B", Vec3),
        ("vehSunPntBdy", Vec3),
    ]


class IMUSensorBodyMsgPayload(ctypes.Structure):
    _fields_ = [
        ("DVFrameBody", Vec3),
        ("AccelBody", Vec3),
        ("DRFrameBody", Vec3),
        ("AngVelBody", Vec3),
    ]


class AttGuidMsgPayload(ctypes.Structure):
    _fields_ = [
        ("sigma_BR", Vec3),
        ("omega_BR_B", Vec3),
        ("omega_RN_B", Vec3),
        ("domega_RN_B", Vec3),
    ]


STRUCTURES = (SunSafePointConfig, NavAttMsgPayload, IMUSensorBodyMsgPayload, AttGuidMsgPayload)
OUTPUT_FIELDS = tuple(name for name, _ in AttGuidMsgPayload._fields_)


def header_constants(text=None):
    """The header's `#define SUNSAFEPOINT_* <integer>` constants, by name."""
    text = HEADER.read_text() if text is None else text
    return {m[1]: int(m[2]) for m in re.finditer(r"^#define (SUNSAFEPOINT_\w+) (\d+)\s*$", text, re.M)}


CONSTANTS = header_constants()
STATUS_OK = CONSTANTS["SUNSAFEPOINT_STATUS_OK"]


class Library:
    """The exported functions with their header signatures, and a module instance to call
    them on: one config and one set of messages, reused from case to case."""

    def __init__(self, path=LIBRARY):
        self.dll = ctypes.CDLL(str(path))
        P = ctypes.POINTER
        self.dll.SunSafePoint_reset.argtypes = [P(SunSafePointConfig), ctypes.c_uint64]
        self.dll.SunSafePoint_update.argtypes = [
            P(SunSafePointConfig), ctypes.c_uint64, P(NavAttMsgPayload),
            P(IMUSensorBodyMsgPayload), P(AttGuidMsgPayload)]
        self.dll.SunSafePoint_updateNav.argtypes = [
            P(SunSafePointConfig), ctypes.c_uint64, P(NavAttMsgPayload),
            P(NavAttMsgPayload), P(AttGuidMsgPayload)]
        for name in ("SunSafePoint_reset", "SunSafePoint_update", "SunSafePoint_updateNav"):
            getattr(self.dll, name).restype = ctypes.c_int32
        self.config = SunSafePointConfig()
        self.sun = NavAttMsgPayload()
        self.imu = IMUSensorBodyMsgPayload()
        self.nav = NavAttMsgPayload()
        self.out = AttGuidMsgPayload()
        self._refs = tuple(ctypes.byref(x) for x in (self.config, self.sun, self.imu, self.nav, self.out))

    def reset(self, sHatBdyCmd, minUnitMag=0.0, smallAngle=0.0, omega_RN_B=(0.0, 0.0, 0.0), sunAxisSpinRate=0.0):
        """Sets the parameters on a zeroed config and resets it; returns the status."""
        ctypes.memset(self._refs[0], 0, ctypes.sizeof(SunSafePointConfig))
        c = self.config
        c.sHatBdyCmd[:] = sHatBdyCmd
        c.minUnitMag = minUnitMag
        c.smallAngle = smallAngle
        c.omega_RN_B[:] = omega_RN_B
        c.sunAxisSpinRate = sunAxisSpinRate
        return self.dll.SunSafePoint_reset(self._refs[0], 0)

    def set_telemetry(self, sunAngleErr, sunMnvrVec):
        """Presets the telemetry, which an update keeps where its branch does not define it."""
        self.config.sunAngleErr = sunAngleErr
        self.config.sunMnvrVec[:] = sunMnvrVec

    def held_axes(self):
        """`sHatBdyCmd` and `eHat180_B` as the last reset left them."""
        return tuple(self.config.sHatBdyCmd), tuple(self.config.eHat180_B)

    def update(self, s, omega_BN_B, wiring):
        """One update through `SunSafePoint_update` (wiring "imu", rate in AngVelBody) or
        `SunSafePoint_updateNav` (wiring "nav", rate in omega_BN_B); returns the status."""
        config, sun, imu, nav, out = self._refs
        self.sun.vehSunPntBdy[:] = s
        if wiring == "imu":
            self.imu.AngVelBody[:] = omega_BN_B
            return self.dll.SunSafePoint_update(config, 0, sun, imu, out)
        if wiring == "nav":
            self.nav.omega_BN_B[:] = omega_BN_B
            return self.dll.SunSafePoint_updateNav(config, 0, sun, nav, out)
        raise ValueError(wiring)

    def output(self):
        """The output message's fields and the telemetry, as tuples of floats."""
        result = {name: tuple(getattr(self.out, name)) for name in OUTPUT_FIELDS}
        result["sunAngleErr"] = self.config.sunAngleErr
        result["sunMnvrVec"] = tuple(self.config.sunMnvrVec)
        return result
