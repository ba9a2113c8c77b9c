"""Basilisk 2.12.1's compiled sunSafePoint as a black-box reference, with the same calls as
bindings.Library: one module and its input messages, reused from case to case."""

from Basilisk.architecture import messaging
from Basilisk.fswAlgorithms import sunSafePoint

OUTPUT_FIELDS = ("sigma_BR", "omega_BR_B", "omega_RN_B", "domega_RN_B")


class Basilisk:
    def __init__(self):
        self.module = sunSafePoint.sunSafePoint()
        self.sun = messaging.NavAttMsgPayload()
        self.rate = messaging.NavAttMsgPayload()
        # The message objects must outlive the subscriptions.
        self.sun_msg = messaging.NavAttMsg().write(self.sun)
        self.rate_msg = messaging.NavAttMsg().write(self.rate)
        self.module.sunDirectionInMsg.subscribeTo(self.sun_msg)
        self.module.imuInMsg.subscribeTo(self.rate_msg)
        self.module.SelfInit()

    def reset(self, sHatBdyCmd, minUnitMag=0.0, smallAngle=0.0, omega_RN_B=(0.0, 0.0, 0.0), sunAxisSpinRate=0.0):
        m = self.module
        m.sHatBdyCmd = list(sHatBdyCmd)
        m.minUnitMag = minUnitMag
        m.smallAngle = smallAngle
        m.omega_RN_B = list(omega_RN_B)
        m.sunAxisSpinRate = sunAxisSpinRate
        m.Reset(0)

    def set_telemetry(self, sunAngleErr, sunMnvrVec):
        self.module.sunAngleErr = sunAngleErr
        self.module.sunMnvrVec = list(sunMnvrVec)

    def held_axes(self):
        return tuple(self.module.sHatBdyCmd), tuple(self.module.eHat180_B)

    def update(self, s, omega_BN_B):
        """One update. Basilisk reads the body rate from a NavAttMsg's omega_BN_B; both of our
        entry points are compared with this one call."""
        self.sun.vehSunPntBdy = list(s)
        self.sun_msg.write(self.sun)
        self.rate.omega_BN_B = list(omega_BN_B)
        self.rate_msg.write(self.rate)
        self.module.UpdateState(0)

    def output(self):
        out = self.module.attGuidanceOutMsg.read()
        result = {name: tuple(getattr(out, name)) for name in OUTPUT_FIELDS}
        result["sunAngleErr"] = self.module.sunAngleErr
        result["sunMnvrVec"] = tuple(self.module.sunMnvrVec)
        return result
