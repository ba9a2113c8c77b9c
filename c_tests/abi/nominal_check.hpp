// The memo's nominal check (section 4.1) for the C++ test programs: both update entry points
// on the memo's section 5 inputs, against the closed form, within the memo's tolerance.
// Include after sunsafepoint.h (and, for the shared-header test, Basilisk's payload headers).
#ifndef SUNSAFEPOINT_TESTS_NOMINAL_CHECK_HPP
#define SUNSAFEPOINT_TESTS_NOMINAL_CHECK_HPP

#include <cmath>
#include <cstdint>
#include <cstdio>

namespace {

const double kTolerance = 1e-12;  // memo Table 2, absolute per component

int compare(const char *what, const double (&got)[3], const double (&want)[3]) {
    int failures = 0;
    for (int i = 0; i < 3; ++i) {
        if (!(std::fabs(got[i] - want[i]) <= kTolerance)) {
            std::fprintf(stderr, "FAIL %s[%d]: got %.17g, want %.17g\n", what, i, got[i], want[i]);
            ++failures;
        }
    }
    return failures;
}

// Memo section 5 inputs: sHatBdyCmd = b3, s = b1, omega_BN_B = (0.01, 0.5, -0.2); the
// rate from a NavAttMsgPayload (nav_wiring) or an IMUSensorBodyMsgPayload. Returns the
// number of mismatches.
int nominal(bool nav_wiring) {
    SunSafePointConfig config{};
    config.sHatBdyCmd[2] = 1.0;
    config.minUnitMag = 0.1;
    config.omega_RN_B[2] = 0.1;
    if (SunSafePoint_reset(&config, 0) != SUNSAFEPOINT_STATUS_OK) {
        std::fprintf(stderr, "FAIL reset\n");
        return 1;
    }
    NavAttMsgPayload sun{};
    sun.vehSunPntBdy[0] = 1.0;
    const double rate[3] = {0.01, 0.5, -0.2};
    NavAttMsgPayload nav{};
    IMUSensorBodyMsgPayload imu{};
    for (int i = 0; i < 3; ++i) {
        nav.omega_BN_B[i] = rate[i];
        imu.AngVelBody[i] = rate[i];
    }
    AttGuidMsgPayload out{};
    const std::int32_t status = nav_wiring ? SunSafePoint_updateNav(&config, 0, &sun, &nav, &out)
                                           : SunSafePoint_update(&config, 0, &sun, &imu, &out);
    if (status != SUNSAFEPOINT_STATUS_OK) {
        std::fprintf(stderr, "FAIL update returned %d\n", static_cast<int>(status));
        return 1;
    }
    // s x sc = (0, -1, 0), Phi = 90 deg: sigma_BR = tan(pi/8) (0, -1, 0) (eqs. 1-3); the
    // reference is at rest, so omega_BR_B = omega_BN_B (eqs. 4-7).
    const double sigma[3] = {0.0, -std::tan(std::atan(1.0) / 2.0), 0.0};
    const double zero[3] = {0.0, 0.0, 0.0};
    return compare("sigma_BR", out.sigma_BR, sigma) + compare("omega_BR_B", out.omega_BR_B, rate) +
           compare("omega_RN_B", out.omega_RN_B, zero) + compare("domega_RN_B", out.domega_RN_B, zero);
}

}  // namespace

#endif
