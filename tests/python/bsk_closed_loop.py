"""Sun-safe-pointing closed loops built from Basilisk 2.12.1's own modules, with the
guidance module's class as a parameter, so the same loop flies with Basilisk's sunSafePoint
and with sunsafepoint_bsk's: Spacecraft (rigid hub), a sun ephemeris message, simpleNav for
attitude and rate, mrpFeedback and extForceTorque; the sun heading comes from simpleNav or,
in the second loop, from eight coarse sun sensors through cssWlsEst."""

import math

import numpy as np
from Basilisk.architecture import messaging
from Basilisk.fswAlgorithms import cssWlsEst, mrpFeedback
from Basilisk.simulation import coarseSunSensor, extForceTorque, simpleNav, spacecraft
from Basilisk.utilities import SimulationBaseClass, macros

STEP = 0.5  # [s] guidance, control and dynamics rate
INERTIA = [900.0, 0.0, 0.0, 0.0, 800.0, 0.0, 0.0, 0.0, 600.0]  # [kg m^2]
SUN_POSITION_N = [1.496e11, 0.0, 0.0]  # [m] the sun along inertial x, the spacecraft near the origin
SIGMA_BN_0 = [0.4, -0.3, 0.2]  # sun about 115 deg from the commanded axis at the start
OMEGA_BN_B_0 = [0.01, -0.02, 0.015]  # [rad/s]
GUIDANCE = dict(sHatBdyCmd=[0.0, 0.0, 1.0], minUnitMag=0.1, smallAngle=math.radians(0.01),
                omega_RN_B=[0.0, 0.0, 0.0], sunAxisSpinRate=0.0)
# Coarse sun sensors along the eight corner directions of a cube: at least three see the
# sun for any heading, as cssWlsEst needs.
CSS_NORMALS_B = [[sx / math.sqrt(3), sy / math.sqrt(3), sz / math.sqrt(3)]
                 for sx in (1, -1) for sy in (1, -1) for sz in (1, -1)]


def fly(guidance_class, duration, sun_source="simpleNav", parameters=None, nan_sun=()):
    """Flies the loop for `duration` seconds and returns the time tags [s], the attitude
    sigma_BN and rate omega_BN_B of the spacecraft, and the guidance output sigma_BR and
    omega_RN_B, each recorded every step. `parameters` override GUIDANCE's. During each
    interval [start, end) [s] of `nan_sun` the guidance reads a sun heading of NaNs (a failed
    sun sensor) instead of simpleNav's."""
    sim = SimulationBaseClass.SimBaseClass()
    process = sim.CreateNewProcess("process")
    process.addTask(sim.CreateNewTask("task", macros.sec2nano(STEP)))
    keep = []  # message objects the subscriptions point into

    sc = spacecraft.Spacecraft()
    sc.ModelTag = "spacecraft"
    sc.hub.mHub = 750.0
    sc.hub.IHubPntBc_B = np.array(INERTIA).reshape(3, 3).tolist()
    sc.hub.r_CN_NInit = [[0.0], [0.0], [0.0]]
    sc.hub.v_CN_NInit = [[0.0], [0.0], [0.0]]
    sc.hub.sigma_BNInit = [[x] for x in SIGMA_BN_0]
    sc.hub.omega_BN_BInit = [[x] for x in OMEGA_BN_B_0]
    torque = extForceTorque.ExtForceTorque()
    torque.ModelTag = "externalTorque"
    sc.addDynamicEffector(torque)

    sun = messaging.SpicePlanetStateMsgPayload()
    sun.PositionVector = SUN_POSITION_N
    sun_msg = messaging.SpicePlanetStateMsg().write(sun)
    keep.append(sun_msg)

    nav = simpleNav.SimpleNav()
    nav.ModelTag = "simpleNav"
    nav.scStateInMsg.subscribeTo(sc.scStateOutMsg)
    nav.sunStateInMsg.subscribeTo(sun_msg)

    guidance = guidance_class()
    guidance.ModelTag = "sunSafePoint"
    for name, value in {**GUIDANCE, **(parameters or {})}.items():
        setattr(guidance, name, value)
    guidance.imuInMsg.subscribeTo(nav.attOutMsg)

    models = [sc, torque, nav]
    if sun_source == "simpleNav":
        guidance.sunDirectionInMsg.subscribeTo(nav.attOutMsg)
    else:
        sensors = []
        for i, normal in enumerate(CSS_NORMALS_B):
            css = coarseSunSensor.CoarseSunSensor()
            css.ModelTag = f"css{i}"
            css.fov = math.radians(90.0)
            css.scaleFactor = 1.0
            css.maxOutput = 2.0
            css.minOutput = 0.0
            css.nHat_B = normal
            css.sunInMsg.subscribeTo(sun_msg)
            css.stateInMsg.subscribeTo(sc.scStateOutMsg)
            sensors.append(css)
        array = coarseSunSensor.CSSConstellation()
        array.ModelTag = "cssArray"
        array.sensorList = coarseSunSensor.CSSVector(sensors)
        css_config = messaging.CSSConfigMsgPayload()
        css_config.nCSS = len(CSS_NORMALS_B)
        units = []
        for normal in CSS_NORMALS_B:
            unit = messaging.CSSUnitConfigMsgPayload()
            unit.CBias = 1.0
            unit.nHat_B = normal
            units.append(unit)
        css_config.cssVals = units
        css_config_msg = messaging.CSSConfigMsg().write(css_config)
        keep.append(css_config_msg)
        estimator = cssWlsEst.cssWlsEst()
        estimator.ModelTag = "cssWlsEst"
        estimator.sensorUseThresh = 0.01
        estimator.cssDataInMsg.subscribeTo(array.constellationOutMsg)
        estimator.cssConfigInMsg.subscribeTo(css_config_msg)
        guidance.sunDirectionInMsg.subscribeTo(estimator.navStateOutMsg)
        keep.extend(sensors)
        models += [array, estimator]

    vehicle = messaging.VehicleConfigMsgPayload()
    vehicle.ISCPntB_B = INERTIA
    vehicle_msg = messaging.VehicleConfigMsg().write(vehicle)
    keep.append(vehicle_msg)
    control = mrpFeedback.mrpFeedback()
    control.ModelTag = "mrpFeedback"
    control.K = 3.5
    control.P = 30.0
    control.Ki = -1.0  # no integral feedback
    control.guidInMsg.subscribeTo(guidance.attGuidanceOutMsg)
    control.vehConfigInMsg.subscribeTo(vehicle_msg)
    torque.cmdTorqueInMsg.subscribeTo(control.cmdTorqueOutMsg)

    for model in models + [guidance, control]:
        sim.AddModelToTask("task", model)
    state_log = sc.scStateOutMsg.recorder()
    guidance_log = guidance.attGuidanceOutMsg.recorder()
    sim.AddModelToTask("task", state_log)
    sim.AddModelToTask("task", guidance_log)

    failed = messaging.NavAttMsgPayload()
    failed.vehSunPntBdy = [math.nan, math.nan, math.nan]
    failed_msg = messaging.NavAttMsg().write(failed)
    keep.append(failed_msg)
    # Segments of the run, each [start, end) with the sun heading good or failed; the source
    # is switched between them (the guidance's first step of a segment runs at its start).
    edges = sorted({0.0, float(duration) + STEP, *[t for interval in nan_sun for t in interval]})
    segments = [(a, b) for a, b in zip(edges, edges[1:]) if a < duration + STEP]

    def failed_at(t):
        return any(start <= t < end for start, end in nan_sun)

    for i, (start, end) in enumerate(segments):
        source = failed_msg if failed_at(start) else nav.attOutMsg
        if sun_source == "simpleNav":
            guidance.sunDirectionInMsg.subscribeTo(source)
        if i == 0:
            sim.InitializeSimulation()
        sim.ConfigureStopTime(macros.sec2nano(min(end, duration + STEP) - STEP))
        sim.ExecuteSimulation()
    return dict(t=state_log.times() * 1e-9, sigma_BN=np.array(state_log.sigma_BN),
                omega_BN_B=np.array(state_log.omega_BN_B), sigma_BR=np.array(guidance_log.sigma_BR),
                omega_RN_B=np.array(guidance_log.omega_RN_B), keep=keep)


def sun_angle(sigma_BN):
    """[rad] Angle between the commanded axis and the true sun heading for each attitude."""
    angles = []
    for s in sigma_BN:
        s = np.asarray(s)
        s2 = s @ s
        # DCM [BN] from the MRP, applied to the inertial sun direction (x).
        tilde = np.array([[0, -s[2], s[1]], [s[2], 0, -s[0]], [-s[1], s[0], 0]])
        dcm = np.eye(3) + (8 * tilde @ tilde - 4 * (1 - s2) * tilde) / (1 + s2) ** 2
        sun_B = dcm @ np.array([1.0, 0.0, 0.0])
        angles.append(math.atan2(np.linalg.norm(np.cross(sun_B, GUIDANCE["sHatBdyCmd"])), sun_B @ GUIDANCE["sHatBdyCmd"]))
    return np.array(angles)
