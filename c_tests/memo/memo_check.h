/* Shared by the memo checks: the memo's nominal inputs (section 5), its equations evaluated
 * independently of the library (tests/support/c/memo_transcription.h, and eqs. 8-9 here),
 * and the Table 2 tolerance comparison. Their square roots, arccosines and tangents come
 * from tests/support/c/portable_math.h, not the C library's libm, so that the checks run on
 * every target under QEMU (c_tests/boards/).
 * Each check program takes one argument, "imu" or "nav", choosing the update entry point. */
#ifndef MEMO_CHECK_H
#define MEMO_CHECK_H

#include <stdio.h>
#include <string.h>

#include "../../tests/support/c/portable_math.h"
#define MEMO_SQRT portable_sqrt
#define MEMO_ACOS portable_acos
#define MEMO_TAN portable_tan
#include "../../tests/support/c/memo_transcription.h"
#include "../common/update_inputs.h"
#include "wiring.h"
#include "sunsafepoint.h"

#define TOLERANCE 1e-12 /* memo Table 2, absolute per component */
#define MEMO_PI 3.14159265358979323846

static const double NOMINAL_SHAT_BDY_CMD[3] = {0.0, 0.0, 1.0};
static const double NOMINAL_SUN[3] = {1.0, 0.0, 0.0};
static const double NOMINAL_OMEGA_BN_B[3] = {0.01, 0.50, -0.20};
static const double NOMINAL_SEARCH_RATE[3] = {0.0, 0.0, 0.1};
static const double NOMINAL_SMALL_ANGLE = 0.01 * MEMO_PI / 180.0;

static void nominal_config(SunSafePointConfig *config) {
    memset(config, 0, sizeof *config);
    memcpy(config->sHatBdyCmd, NOMINAL_SHAT_BDY_CMD, sizeof config->sHatBdyCmd);
    memcpy(config->omega_RN_B, NOMINAL_SEARCH_RATE, sizeof config->omega_RN_B);
    config->smallAngle = NOMINAL_SMALL_ANGLE;
    config->minUnitMag = 0.1;
}

static double norm3(const double a[3]) { return portable_sqrt(memo_dot(a, a)); }
static void cross3(const double a[3], const double b[3], double out[3]) {
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

/* The memo's section 5 case, which each check varies: the nominal config, s and body rate,
 * and the guidance expected of a reference at rest with sigma_BR = 0 (eqs. 5-7). */
static void nominal_case(SunSafePointConfig *config, double s[3], double omega_BN_B[3], AttGuidMsgPayload *want) {
    nominal_config(config);
    memcpy(s, NOMINAL_SUN, 3 * sizeof *s);
    memcpy(omega_BN_B, NOMINAL_OMEGA_BN_B, 3 * sizeof *omega_BN_B);
    memset(want, 0, sizeof *want);
    memcpy(want->omega_BR_B, omega_BN_B, sizeof want->omega_BR_B);
}

/* Memo eqs. (8)-(9): the 180-degree eigen-axis of a unit commanded axis. */
static void memo_ehat180(const double sc[3], double out[3]) {
    static const double b1[3] = {1.0, 0.0, 0.0}, b2[3] = {0.0, 1.0, 0.0};
    double n;
    int i;
    cross3(sc, b1, out);
    if (norm3(out) < 0.1) cross3(sc, b2, out);
    n = norm3(out);
    for (i = 0; i < 3; i++) out[i] /= n;
}

/* Memo section 1.2 for a config as set (before reset): the expected guidance message, from
 * the plain C transcription of eqs. (1)-(7) that the benchmarks use, given the commanded
 * axis normalised and eHat180_B of eqs. (8)-(9) as a reset leaves them. */
static AttGuidMsgPayload memo_expected(const SunSafePointConfig *config, const double s[3], const double omega_BN_B[3]) {
    AttGuidMsgPayload out;
    MemoConfig memo;
    double scn = norm3(config->sHatBdyCmd);
    int i;
    memset(&out, 0, sizeof out);
    memset(&memo, 0, sizeof memo);
    for (i = 0; i < 3; i++) {
        memo.sHatBdyCmd[i] = config->sHatBdyCmd[i] / scn;
        memo.omega_RN_B[i] = config->omega_RN_B[i];
    }
    memo.minUnitMag = config->minUnitMag;
    memo.smallAngle = config->smallAngle;
    memo.sunAxisSpinRate = config->sunAxisSpinRate;
    memo_ehat180(memo.sHatBdyCmd, memo.eHat180_B);
    memo_update(&memo, s, omega_BN_B, out.sigma_BR, out.omega_BR_B, out.omega_RN_B, out.domega_RN_B);
    return out;
}

static int expect_vector(const char *name, const double got[3], const double want[3]) {
    int i, failures = 0;
    for (i = 0; i < 3; i++) {
        if (!(portable_fabs(got[i] - want[i]) <= TOLERANCE)) {
            fprintf(stderr, "FAIL %s[%d]: got %.17g, want %.17g\n", name, i, got[i], want[i]);
            failures++;
        }
    }
    return failures;
}

/* Resets, updates through the entry point named by `wiring` ("imu" or "nav"), and compares
 * the guidance message with `want` (and with the memo's equations). Returns the failures. */
static int run_check(const char *wiring, SunSafePointConfig *config, const double s[3], const double omega_BN_B[3],
                     const AttGuidMsgPayload *want) {
    AttGuidMsgPayload got, memo = memo_expected(config, s, omega_BN_B);
    const int through_nav = wiring_of(wiring);
    int32_t status;
    int failures = 0;
    memset(&got, 0, sizeof got);

    if (through_nav < 0) {
        return 1;
    }
    status = SunSafePoint_reset(config, 0);
    if (status != SUNSAFEPOINT_STATUS_OK) {
        fprintf(stderr, "FAIL reset returned %d\n", (int)status);
        return 1;
    }
    status = update_from(config, through_nav, s, omega_BN_B, &got);
    if (status != SUNSAFEPOINT_STATUS_OK) {
        fprintf(stderr, "FAIL update returned %d\n", (int)status);
        return 1;
    }
    failures += expect_vector("sigma_BR", got.sigma_BR, want->sigma_BR);
    failures += expect_vector("omega_BR_B", got.omega_BR_B, want->omega_BR_B);
    failures += expect_vector("omega_RN_B", got.omega_RN_B, want->omega_RN_B);
    failures += expect_vector("domega_RN_B", got.domega_RN_B, want->domega_RN_B);
    failures += expect_vector("sigma_BR (memo equations)", got.sigma_BR, memo.sigma_BR);
    failures += expect_vector("omega_BR_B (memo equations)", got.omega_BR_B, memo.omega_BR_B);
    failures += expect_vector("omega_RN_B (memo equations)", got.omega_RN_B, memo.omega_RN_B);
    printf("%s: %s\n", wiring, failures == 0 ? "PASSED" : "FAILED");
    return failures;
}

/* Memo check 1 (section 4.1), s of non-zero length not aligned with sHatBdyCmd, through the
 * entry point named by `wiring`: s x sc = (1,0,0) x (0,0,1) = (0,-1,0) and Phi = 90 deg, so
 * sigma = tan(pi/8) (0,-1,0) (eqs. 1-3), and the reference is at rest (eqs. 4-7). Inline, so
 * that the other checks, which include this header without calling it, do not warn. */
static inline int memo_check1(const char *wiring) {
    SunSafePointConfig config;
    AttGuidMsgPayload want;
    double s[3], omega_BN_B[3];
    nominal_case(&config, s, omega_BN_B, &want);
    want.sigma_BR[1] = -portable_tan(MEMO_PI / 8.0);
    return run_check(wiring, &config, s, omega_BN_B, &want);
}

#endif /* MEMO_CHECK_H */
