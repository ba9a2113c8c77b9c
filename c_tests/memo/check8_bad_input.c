/* The input policy from C: NULL and misaligned pointers, updates before or after a failed
 * reset, invalid parameters, a config edited in place since its reset, non-finite body
 * rates and an overflowing rate error each return their status and write nothing (checked
 * byte for byte, padding included); subnormal and huge sun headings are accepted with
 * finite outputs. A NaN or infinite sun heading (since 1.2.0) writes the no-sun guidance
 * and returns SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR, the config untouched; with a
 * non-finite body rate too, the rate's refusal wins and nothing is written. Run with "imu"
 * or "nav" to choose the update entry point; under SUNSAFEPOINT_SANITIZE, AddressSanitizer
 * and UndefinedBehaviorSanitizer watch every call. Built against the debug library by
 * `cargo test` (capi/ffi/tests/c_abi.rs) and the release library by CTest: a misaligned pointer
 * returns its status promptly in both.
 * Verifies: SSP-RST-2, SSP-RST-3, SSP-RST-4, SSP-POL-1, SSP-POL-2, SSP-POL-3, SSP-POL-4, SSP-ABI-5, SSP-ABI-11, SSP-SM-1, SSP-SM-2
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "../../tests/support/c/portable_math.h"
#include "../common/expect.h"
#include "../common/update_inputs.h"
#include "wiring.h"
#include "sunsafepoint.h"

static int failures = 0;
static int through_nav = 0;

static void good_config(SunSafePointConfig *config) {
    memset(config, 0, sizeof *config);
    config->sHatBdyCmd[2] = 1.0;
    config->minUnitMag = 0.1;
    config->smallAngle = 0.01;
    config->omega_RN_B[2] = 0.1;
}

/* One update through the chosen entry point; NULL message pointers pass through. */
static int32_t update(SunSafePointConfig *config, const double *sun, const double *rate, AttGuidMsgPayload *out,
                      int null_sun, int null_rate) {
    UpdateInputs in;
    update_inputs_fill(&in, sun, rate);
    return update_call(config, through_nav, null_sun ? NULL : &in.sun, null_rate ? NULL : &in.nav,
                       null_rate ? NULL : &in.imu, out);
}

/* An update that must be refused with `want` and leave the config and output untouched. */
static void expect_refused(const char *what, SunSafePointConfig *config, const double sun[3], const double rate[3],
                           int32_t want) {
    AttGuidMsgPayload out, out_before;
    SunSafePointConfig before = *config;
    int32_t status;
    memset(&out, 0xA5, sizeof out);
    out_before = out;
    status = update(config, sun, rate, &out, 0, 0);
    EXPECT(status == want, "%s: status %d, want %d", what, (int)status, (int)want);
    EXPECT(memcmp(&before, config, sizeof before) == 0, "%s: the config changed", what);
    EXPECT(memcmp(&out_before, &out, sizeof out) == 0, "%s: the output was written", what);
}

/* A reset that must fail with `want`, changing nothing but resetState, after which the
 * config refuses updates. */
static void expect_reset_refused(const char *what, SunSafePointConfig *config, int32_t want) {
    static const double sun[3] = {1.0, 0.0, 0.0}, rate[3] = {0.0, 0.0, 0.0};
    SunSafePointConfig before = *config;
    int32_t status = SunSafePoint_reset(config, 0);
    EXPECT(status == want, "%s: reset status %d, want %d", what, (int)status, (int)want);
    EXPECT(config->resetState != SUNSAFEPOINT_RESET_DONE, "%s: the config is still marked reset", what);
    before.resetState = config->resetState;
    EXPECT(memcmp(&before, config, sizeof before) == 0, "%s: reset changed more than resetState", what);
    expect_refused(what, config, sun, rate, SUNSAFEPOINT_STATUS_NOT_RESET);
}

/* A sun heading that is not finite: the no-sun guidance of memo section 1.2.2 written
 * (sigma_BR = 0, the search rate as reference, rate error = body rate minus it, zero
 * acceleration), status NONFINITE_SUN_VECTOR, the config (telemetry included) untouched. */
static void expect_no_sun(const char *what, SunSafePointConfig *config, const double sun[3], const double rate[3]) {
    AttGuidMsgPayload out, want;
    SunSafePointConfig before = *config;
    int32_t status;
    int i;
    memset(&out, 0xA5, sizeof out);
    memset(&want, 0xA5, sizeof want);
    for (i = 0; i < 3; i++) {
        want.sigma_BR[i] = 0.0;
        want.omega_RN_B[i] = config->omega_RN_B[i];
        want.omega_BR_B[i] = rate[i] - config->omega_RN_B[i];
        want.domega_RN_B[i] = 0.0;
    }
    status = update(config, sun, rate, &out, 0, 0);
    EXPECT(status == SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR, "%s: status %d, want %d", what, (int)status,
           (int)SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR);
    EXPECT(memcmp(&want, &out, sizeof out) == 0, "%s: not the no-sun guidance", what);
    EXPECT(memcmp(&before, config, sizeof before) == 0, "%s: the config changed", what);
}

static void expect_accepted(const char *what, SunSafePointConfig *config, const double sun[3], const double rate[3]) {
    AttGuidMsgPayload out;
    const double *v = &out.sigma_BR[0];
    int32_t status;
    int i;
    memset(&out, 0xA5, sizeof out);
    status = update(config, sun, rate, &out, 0, 0);
    EXPECT(status == SUNSAFEPOINT_STATUS_OK, "%s: status %d", what, (int)status);
    for (i = 0; i < 3; i++) {
        EXPECT(isfinite(out.sigma_BR[i]) && isfinite(out.omega_BR_B[i]) && isfinite(out.omega_RN_B[i]) &&
                   out.domega_RN_B[i] == 0.0,
               "%s: non-finite output component %d", what, i);
    }
    EXPECT(portable_sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) <= 1.0, "%s: |sigma_BR| > 1", what);
    EXPECT(isfinite(config->sunAngleErr), "%s: non-finite sunAngleErr", what);
}

int main(int argc, char **argv) {
    static const double one_x[3] = {1.0, 0.0, 0.0}, rest[3] = {0.0, 0.0, 0.0};
    const double rate[3] = {0.01, 0.5, -0.2};
    SunSafePointConfig config;
    AttGuidMsgPayload out, out_before;
    int32_t status;

    through_nav = wiring_of(argc == 2 ? argv[1] : NULL);
    if (through_nav < 0) {
        return 1;
    }

    /* NULL pointers. */
    EXPECT(SunSafePoint_reset(NULL, 0) == SUNSAFEPOINT_STATUS_NULL_POINTER, "reset(NULL)");
    good_config(&config);
    EXPECT(SunSafePoint_reset(&config, 0) == SUNSAFEPOINT_STATUS_OK, "good reset");
    {
        SunSafePointConfig before = config;
        memset(&out, 0xA5, sizeof out);
        out_before = out;
        EXPECT(update(NULL, one_x, rate, &out, 0, 0) == SUNSAFEPOINT_STATUS_NULL_POINTER, "NULL config");
        EXPECT(update(&config, one_x, rate, &out, 1, 0) == SUNSAFEPOINT_STATUS_NULL_POINTER, "NULL sun message");
        EXPECT(update(&config, one_x, rate, &out, 0, 1) == SUNSAFEPOINT_STATUS_NULL_POINTER, "NULL rate message");
        EXPECT(update(&config, one_x, rate, NULL, 0, 0) == SUNSAFEPOINT_STATUS_NULL_POINTER, "NULL output");
        EXPECT(update(NULL, one_x, rate, NULL, 1, 1) == SUNSAFEPOINT_STATUS_NULL_POINTER, "all NULL");
        EXPECT(memcmp(&before, &config, sizeof before) == 0, "a NULL argument changed the config");
        EXPECT(memcmp(&out_before, &out, sizeof out) == 0, "a NULL argument wrote the output");
    }

    /* Pointers not aligned to their type (8 bytes): refused before anything is read or
     * written, each argument in turn, with the inputs otherwise good. */
    {
        static double storage[64]; /* aligned to double: storage + 1 byte is misaligned */
        unsigned char *odd = (unsigned char *)storage + 1;
        UpdateInputs in;
        SunSafePointConfig before;
        int arg;
        memset(storage, 0x5A, sizeof storage);
        update_inputs_fill(&in, one_x, rest);
        EXPECT(SunSafePoint_reset((SunSafePointConfig *)(void *)odd, 0) == SUNSAFEPOINT_STATUS_MISALIGNED_POINTER,
               "reset(misaligned)");
        good_config(&config);
        EXPECT(SunSafePoint_reset(&config, 0) == SUNSAFEPOINT_STATUS_OK, "good reset");
        before = config;
        memset(&out, 0xA5, sizeof out);
        out_before = out;
        for (arg = 0; arg < 4; arg++) {
            SunSafePointConfig *c = arg == 0 ? (SunSafePointConfig *)(void *)odd : &config;
            const NavAttMsgPayload *s = arg == 1 ? (const NavAttMsgPayload *)(void *)odd : &in.sun;
            const NavAttMsgPayload *n = arg == 2 ? (const NavAttMsgPayload *)(void *)odd : &in.nav;
            const IMUSensorBodyMsgPayload *m = arg == 2 ? (const IMUSensorBodyMsgPayload *)(void *)odd : &in.imu;
            AttGuidMsgPayload *o = arg == 3 ? (AttGuidMsgPayload *)(void *)odd : &out;
            int32_t got = update_call(c, through_nav, s, n, m, o);
            EXPECT(got == SUNSAFEPOINT_STATUS_MISALIGNED_POINTER, "misaligned argument %d: status %d", arg, (int)got);
        }
        EXPECT(memcmp(&before, &config, sizeof before) == 0, "a misaligned argument changed the config");
        EXPECT(memcmp(&out_before, &out, sizeof out) == 0, "a misaligned argument wrote the output");
        {
            static double untouched[64];
            memset(untouched, 0x5A, sizeof untouched);
            EXPECT(memcmp(untouched, storage, sizeof storage) == 0, "a misaligned pointer was written through");
        }
    }

    /* Updates before any reset. */
    good_config(&config);
    expect_refused("update before reset", &config, one_x, rate, SUNSAFEPOINT_STATUS_NOT_RESET);

    /* Invalid parameters, each after a good reset so the failure also revokes it. */
    {
        struct {
            const char *what;
            int field;
            double value;
            int32_t want;
        } cases[] = {
            {"NaN sHatBdyCmd", 0, NAN, SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS},
            {"infinite sHatBdyCmd", 0, INFINITY, SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS},
            {"short sHatBdyCmd", 1, 0.05, SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS},
            {"negative minUnitMag", 2, -1.0, SUNSAFEPOINT_STATUS_INVALID_PARAMETER},
            {"NaN minUnitMag", 2, NAN, SUNSAFEPOINT_STATUS_INVALID_PARAMETER},
            {"infinite smallAngle", 3, INFINITY, SUNSAFEPOINT_STATUS_INVALID_PARAMETER},
            {"negative smallAngle", 3, -0.01, SUNSAFEPOINT_STATUS_INVALID_PARAMETER},
            {"NaN omega_RN_B", 4, NAN, SUNSAFEPOINT_STATUS_INVALID_PARAMETER},
            {"infinite sunAxisSpinRate", 5, -INFINITY, SUNSAFEPOINT_STATUS_INVALID_PARAMETER},
        };
        size_t i;
        for (i = 0; i < sizeof cases / sizeof cases[0]; i++) {
            good_config(&config);
            EXPECT(SunSafePoint_reset(&config, 0) == SUNSAFEPOINT_STATUS_OK, "good reset");
            switch (cases[i].field) {
            case 0: config.sHatBdyCmd[1] = cases[i].value; break;
            case 1: config.sHatBdyCmd[2] = cases[i].value; break;
            case 2: config.minUnitMag = cases[i].value; break;
            case 3: config.smallAngle = cases[i].value; break;
            case 4: config.omega_RN_B[0] = cases[i].value; break;
            default: config.sunAxisSpinRate = cases[i].value; break;
            }
            expect_reset_refused(cases[i].what, &config, cases[i].want);
        }
    }

    /* A config edited in place since its reset, so that it no longer holds what reset left
     * where the update uses it. */
    {
        good_config(&config);
        EXPECT(SunSafePoint_reset(&config, 0) == SUNSAFEPOINT_STATUS_OK, "good reset");
        config.sHatBdyCmd[2] = 2.0;
        expect_refused("sHatBdyCmd edited", &config, one_x, rate, SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS);
        EXPECT(SunSafePoint_reset(&config, 0) == SUNSAFEPOINT_STATUS_OK, "reset after the edit");
        /* eHat180_B is checked where it is used: with the sun opposite sHatBdyCmd. */
        config.eHat180_B[0] = NAN;
        {
            const double opposite[3] = {0.0, 0.0, -1.0};
            expect_refused("eHat180_B edited", &config, opposite, rate, SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS);
        }
        EXPECT(SunSafePoint_reset(&config, 0) == SUNSAFEPOINT_STATUS_OK, "reset after the edit");
        config.minUnitMag = -1.0;
        expect_refused("minUnitMag edited", &config, one_x, rate, SUNSAFEPOINT_STATUS_INVALID_PARAMETER);
    }

    /* NaN and infinite inputs, and an overflowing rate error, on a good config. A sun
     * heading that is not finite gets the no-sun guidance (since 1.2.0; it was refused
     * before); after a good update, so that the telemetry it keeps is not zero. */
    good_config(&config);
    EXPECT(SunSafePoint_reset(&config, 0) == SUNSAFEPOINT_STATUS_OK, "good reset");
    EXPECT(update(&config, one_x, rate, &out, 0, 0) == SUNSAFEPOINT_STATUS_OK, "good update");
    {
        const double nan_sun[3] = {1.0, NAN, 0.0}, inf_sun[3] = {INFINITY, 0.0, 0.0}, minus_inf_sun[3] = {0.0, 0.0, -INFINITY};
        const double huge_nan_sun[3] = {1e300, 0.0, NAN};
        const double nan_rate[3] = {0.0, 0.0, NAN}, inf_rate[3] = {-INFINITY, 0.0, 0.0};
        expect_no_sun("NaN sun heading", &config, nan_sun, rate);
        expect_no_sun("infinite sun heading", &config, inf_sun, rate);
        expect_no_sun("-infinite sun heading", &config, minus_inf_sun, rate);
        expect_no_sun("huge sun heading with a NaN", &config, huge_nan_sun, rate);
        expect_refused("NaN body rate", &config, one_x, nan_rate, SUNSAFEPOINT_STATUS_NONFINITE_BODY_RATE);
        expect_refused("infinite body rate", &config, one_x, inf_rate, SUNSAFEPOINT_STATUS_NONFINITE_BODY_RATE);
        expect_refused("NaN sun and rate", &config, nan_sun, nan_rate, SUNSAFEPOINT_STATUS_NONFINITE_BODY_RATE);
        expect_refused("infinite sun and rate", &config, inf_sun, inf_rate, SUNSAFEPOINT_STATUS_NONFINITE_BODY_RATE);
    }
    {
        const double no_sun[3] = {0.0, 0.0, 0.0}, nan_sun[3] = {NAN, 0.0, 0.0}, huge_rate[3] = {0.0, 0.0, 1e308};
        good_config(&config);
        config.omega_RN_B[2] = -1e308; /* search rate: 1e308 - (-1e308) overflows */
        EXPECT(SunSafePoint_reset(&config, 0) == SUNSAFEPOINT_STATUS_OK, "good reset");
        expect_refused("overflowing rate error", &config, no_sun, huge_rate, SUNSAFEPOINT_STATUS_NONFINITE_OUTPUT);
        expect_refused("overflowing no-sun guidance of a NaN heading", &config, nan_sun, huge_rate,
                       SUNSAFEPOINT_STATUS_NONFINITE_OUTPUT);
    }

    /* Any finite magnitude is accepted, subnormal and huge ones included. */
    good_config(&config);
    config.minUnitMag = 0.0;
    EXPECT(SunSafePoint_reset(&config, 0) == SUNSAFEPOINT_STATUS_OK, "good reset");
    {
        const double subnormal[3] = {5e-324, 0.0, -1e-310}, huge[3] = {1.7e308, -1.7e308, 1.7e308};
        const double opposed[3] = {0.0, 0.0, -1.0};
        expect_accepted("subnormal sun heading", &config, subnormal, rate);
        expect_accepted("huge sun heading", &config, huge, rate);
        expect_accepted("opposed sun heading", &config, opposed, rest);
    }

    status = failures == 0 ? 0 : 1;
    printf("%s: %s\n", argv[1], status == 0 ? "PASSED" : "FAILED");
    return status;
}
