"""Closed loops of Basilisk 2.12.1's own modules (tests/python/bsk_closed_loop.py), flown
once with Basilisk's sunSafePoint and once with the extension: where the two agree in the
open loop (both use the memo's equations on well-conditioned inputs here), the attitude
histories agree within 1e-9, and both bring the commanded axis onto the sun and the body
to rest."""

import math

import numpy as np
import pytest
from Basilisk.fswAlgorithms import sunSafePoint as basilisk_sunSafePoint

from bsk_closed_loop import fly, sun_angle

from sunsafepoint_bsk import sunSafePoint

DURATION = 1200.0  # [s]
AGREEMENT = 1e-9
CONVERGED_ANGLE = math.radians(0.01)  # [rad] the loop's smallAngle
CONVERGED_RATE = 1e-5  # [rad/s]


@pytest.mark.parametrize("sun_source", ["simpleNav", "css"])
def test_closed_loop_matches_basilisks(summary, sun_source):
    """Verifies: SSP-BSK-10"""
    theirs = fly(basilisk_sunSafePoint.sunSafePoint, DURATION, sun_source)
    ours = fly(sunSafePoint.sunSafePoint, DURATION, sun_source)
    assert np.array_equal(theirs["t"], ours["t"]) and len(ours["t"]) == int(DURATION / 0.5) + 1

    worst_sigma = np.abs(ours["sigma_BN"] - theirs["sigma_BN"]).max()
    worst_omega = np.abs(ours["omega_BN_B"] - theirs["omega_BN_B"]).max()
    worst_guidance = np.abs(ours["sigma_BR"] - theirs["sigma_BR"]).max()
    summary([f"closed loop, sun heading from {sun_source}, {DURATION:.0f} s: worst |sigma_BN| difference "
             f"{worst_sigma:.2e}, |omega_BN_B| {worst_omega:.2e} rad/s, |sigma_BR| {worst_guidance:.2e}"])
    assert worst_sigma <= AGREEMENT
    assert worst_omega <= AGREEMENT

    for run in (theirs, ours):
        angle = sun_angle(run["sigma_BN"])
        assert angle[0] > math.radians(90.0), "the loop starts far from sun-pointing"
        assert angle[-1] <= CONVERGED_ANGLE, math.degrees(angle[-1])
        assert np.linalg.norm(run["omega_BN_B"][-1]) <= CONVERGED_RATE
        # Converging, not passing through: the last fifth of the run stays within 0.1 deg.
        assert angle[-len(angle) // 5:].max() <= math.radians(0.1)


SEARCH = [0.02, 0.0, 0.0]  # [rad/s] the body-fixed search rate (about b1, sweeping b3 across the sky)
SEARCH_PARAMETERS = dict(omega_RN_B=SEARCH)
SEARCH_CONVERGED = 1e-6  # [rad/s] |omega_BN_B - omega_RN_B| at the end of a long failure


def fly_both(capfd, duration, nan_sun):
    """The loop with Basilisk's module and with the extension, the sun heading NaN during
    `nan_sun`; returns both runs and the extension's log."""
    theirs = fly(basilisk_sunSafePoint.sunSafePoint, duration, parameters=SEARCH_PARAMETERS, nan_sun=nan_sun)
    capfd.readouterr()
    ours = fly(sunSafePoint.sunSafePoint, duration, parameters=SEARCH_PARAMETERS, nan_sun=nan_sun)
    log = capfd.readouterr().out
    assert np.array_equal(theirs["t"], ours["t"]) and len(ours["t"]) == int(duration / 0.5) + 1
    return theirs, ours, log


def index_at(run, t):
    return int(np.searchsorted(run["t"], t))


def search_error(run, i):
    """[rad/s] |omega_BN_B - the search rate| at record i."""
    return float(np.linalg.norm(run["omega_BN_B"][i] - np.array(SEARCH)))


def test_nan_sun_heading_from_the_first_step_searches_as_basilisk_does(summary, capfd):
    """A sun sensor failed from the first step for 400 s, then good: with both modules the
    guidance is the no-sun search (sigma_BR = 0, omega_RN_B = the search rate), the body rate
    converges to the search rate as with Basilisk's own module (histories within 1e-9), and
    sun pointing follows once the heading is back. The extension publishes on every step
    (mrpFeedback reads no unwritten message), logs one warning when the failure starts and
    one line when it ends.
    Verifies: SSP-SM-4, SSP-BSK-11"""
    failure = (0.0, 400.0)
    theirs, ours, log = fly_both(capfd, 1600.0, [failure])
    worst_omega = np.abs(ours["omega_BN_B"] - theirs["omega_BN_B"]).max()
    worst_sigma = np.abs(ours["sigma_BN"] - theirs["sigma_BN"]).max()
    end = index_at(ours, failure[1]) - 1
    summary([f"NaN sun heading for the first {failure[1]:.0f} s, search rate {SEARCH} rad/s: "
             f"|omega_BN_B - omega_RN_B| at {ours['t'][end]:.1f} s {search_error(ours, end):.2e} rad/s "
             f"(Basilisk's module {search_error(theirs, end):.2e}); worst |omega_BN_B| difference "
             f"{worst_omega:.2e} rad/s, |sigma_BN| {worst_sigma:.2e}; sun angle at 1600 s "
             f"{math.degrees(sun_angle(ours['sigma_BN'])[-1]):.2e} deg"])
    assert worst_omega <= AGREEMENT and worst_sigma <= AGREEMENT
    for run in (theirs, ours):
        assert np.all(run["sigma_BR"][:end + 1] == 0.0)
        assert np.all(run["omega_RN_B"][1:end + 1] == SEARCH)
        assert search_error(run, end) <= SEARCH_CONVERGED
        assert search_error(run, index_at(run, 100.0)) < search_error(run, 0)
        angle = sun_angle(run["sigma_BN"])
        assert angle[-1] <= CONVERGED_ANGLE, math.degrees(angle[-1])
        assert np.linalg.norm(run["omega_BN_B"][-1]) <= CONVERGED_RATE
    warnings = [line for line in log.splitlines() if "BSK_WARNING" in line]
    assert len(warnings) == 1 and "no-sun guidance" in warnings[0] and "NONFINITE_SUN_VECTOR" in warnings[0], log
    assert "BSK_ERROR" not in log and "succeeds again" in log, log


def test_nan_bursts_mid_run_search_and_reacquire(summary, capfd):
    """Sun sensor failures mid-run, a short one and a long one, on the way to sun pointing:
    during each the guidance is the search, the body rate heads for the search rate (and
    reaches it in the long one) as with Basilisk's module, and sun pointing resumes after
    each. One warning per failure, one line per recovery.
    Verifies: SSP-SM-4, SSP-SM-5, SSP-BSK-11"""
    bursts = [(150.0, 180.0), (500.0, 800.0)]
    theirs, ours, log = fly_both(capfd, 2000.0, bursts)
    worst_omega = np.abs(ours["omega_BN_B"] - theirs["omega_BN_B"]).max()
    worst_sigma = np.abs(ours["sigma_BN"] - theirs["sigma_BN"]).max()
    lines = []
    for run in (theirs, ours):
        angle = sun_angle(run["sigma_BN"])
        for start, end in bursts:
            first, last = index_at(run, start), index_at(run, end) - 1
            assert np.all(run["sigma_BR"][first:last + 1] == 0.0)
            assert np.all(run["omega_RN_B"][first:last + 1] == SEARCH)
            assert search_error(run, last) < search_error(run, first)
            # Sun pointing resumes: the guidance commands an attitude error again at once.
            assert np.linalg.norm(run["sigma_BR"][last + 1]) > 0.0
        long_end = index_at(run, bursts[1][1]) - 1
        assert search_error(run, long_end) <= SEARCH_CONVERGED
        assert angle[-1] <= CONVERGED_ANGLE, math.degrees(angle[-1])
        assert np.linalg.norm(run["omega_BN_B"][-1]) <= CONVERGED_RATE
        lines.append(f"|omega_BN_B - omega_RN_B| at {run['t'][long_end]:.1f} s {search_error(run, long_end):.2e} "
                     f"rad/s, sun angle at 2000 s {math.degrees(angle[-1]):.2e} deg")
    summary([f"NaN sun heading during {bursts} s: Basilisk's module {lines[0]}; the extension {lines[1]}; "
             f"worst |omega_BN_B| difference {worst_omega:.2e} rad/s, |sigma_BN| {worst_sigma:.2e}"])
    assert worst_omega <= AGREEMENT and worst_sigma <= AGREEMENT
    warnings = [line for line in log.splitlines() if "BSK_WARNING" in line]
    assert len(warnings) == len(bursts) and all("no-sun guidance" in line for line in warnings), log
    assert log.count("succeeds again") == len(bursts) and "BSK_ERROR" not in log, log
