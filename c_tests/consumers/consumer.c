/* What a downstream program does with sunsafepoint: memo check 1 (section 4.1) and the
 * no-sun case (section 4.2) through both update entry points, against the memo's closed
 * forms, and the version of the header and of the library linked. Exits non-zero on any
 * mismatch. EXPECTED_VERSION_STRING is the version the build says it installed. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "sunsafepoint.h"

#define TOLERANCE 1e-12 /* memo Table 2, absolute per component */

static int compare(const char *what, const double got[3], const double want[3]) {
    int i, failures = 0;
    for (i = 0; i < 3; i++) {
        if (!(fabs(got[i] - want[i]) <= TOLERANCE)) {
            fprintf(stderr, "FAIL %s[%d]: got %.17g, want %.17g\n", what, i, got[i], want[i]);
            failures++;
        }
    }
    return failures;
}

/* Memo section 5 parameters; the sun heading s, the body rate (0.01, 0.5, -0.2). */
static int check(int nav_wiring, const double s[3], const double sigma_want[3], const double omega_RN_want[3]) {
    static const double rate[3] = {0.01, 0.5, -0.2}, zero[3] = {0.0, 0.0, 0.0};
    SunSafePointConfig config;
    NavAttMsgPayload sun, nav;
    IMUSensorBodyMsgPayload imu;
    AttGuidMsgPayload out;
    double omega_BR_want[3];
    int32_t status;
    int i;
    memset(&config, 0, sizeof config);
    memset(&sun, 0, sizeof sun);
    memset(&nav, 0, sizeof nav);
    memset(&imu, 0, sizeof imu);
    config.sHatBdyCmd[2] = 1.0;
    config.minUnitMag = 0.1;
    config.smallAngle = 0.01 * 3.14159265358979323846 / 180.0;
    config.omega_RN_B[2] = 0.1;
    for (i = 0; i < 3; i++) {
        sun.vehSunPntBdy[i] = s[i];
        nav.omega_BN_B[i] = rate[i];
        imu.AngVelBody[i] = rate[i];
        omega_BR_want[i] = rate[i] - omega_RN_want[i]; /* eqs. (5), (7) */
    }
    if (SunSafePoint_reset(&config, 0) != SUNSAFEPOINT_STATUS_OK) {
        fprintf(stderr, "FAIL reset\n");
        return 1;
    }
    status = nav_wiring ? SunSafePoint_updateNav(&config, 0, &sun, &nav, &out)
                        : SunSafePoint_update(&config, 0, &sun, &imu, &out);
    if (status != SUNSAFEPOINT_STATUS_OK) {
        fprintf(stderr, "FAIL update returned %d\n", (int)status);
        return 1;
    }
    return compare("sigma_BR", out.sigma_BR, sigma_want) + compare("omega_BR_B", out.omega_BR_B, omega_BR_want) +
           compare("omega_RN_B", out.omega_RN_B, omega_RN_want) + compare("domega_RN_B", out.domega_RN_B, zero);
}

int main(void) {
    static const double sun_b1[3] = {1.0, 0.0, 0.0}, no_sun[3] = {0.0, 0.0, 0.0};
    static const double at_rest[3] = {0.0, 0.0, 0.0}, search[3] = {0.0, 0.0, 0.1};
    double sigma_nominal[3] = {0.0, 0.0, 0.0};
    int failures = 0, wiring;
    /* s x sc = (0, -1, 0), Phi = 90 deg: sigma_BR = tan(pi/8) (0, -1, 0), eqs. (1)-(3). */
    sigma_nominal[1] = -tan(3.14159265358979323846 / 8.0);
    for (wiring = 0; wiring < 2; wiring++) {
        failures += check(wiring, sun_b1, sigma_nominal, at_rest);
        failures += check(wiring, no_sun, at_rest, search); /* |s| <= minUnitMag: search rate */
    }
    if (strcmp(SUNSAFEPOINT_VERSION_STRING, EXPECTED_VERSION_STRING) != 0 ||
        SunSafePoint_version() != SUNSAFEPOINT_VERSION) {
        fprintf(stderr, "FAIL version: header %s (%ld), library %ld, installed %s\n", SUNSAFEPOINT_VERSION_STRING,
                (long)SUNSAFEPOINT_VERSION, (long)SunSafePoint_version(), EXPECTED_VERSION_STRING);
        failures++;
    }
    printf("sunsafepoint %s consumer: %s\n", SUNSAFEPOINT_VERSION_STRING, failures == 0 ? "PASSED" : "FAILED");
    return failures == 0 ? 0 : 1;
}
