/* The parameter rule of SunSafePointConfig from C: the tuning parameters minUnitMag,
 * smallAngle, omega_RN_B and sunAxisSpinRate, edited between updates without a reset, take
 * effect at the next update, which refuses a negative or non-finite threshold
 * (SUNSAFEPOINT_STATUS_INVALID_PARAMETER) and a non-finite rate it uses
 * (SUNSAFEPOINT_STATUS_NONFINITE_OUTPUT), writing nothing; sHatBdyCmd takes effect only at a
 * reset (an axis edited to a non-unit vector is refused with
 * SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS until a reset normalises it). Run with "imu" or
 * "nav" to choose the update entry point.
 * Verifies: SSP-POL-6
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

int main(int argc, char **argv) {
    static const double sun_x[3] = {1.0, 0.0, 0.0}, short_sun[3] = {0.5, 0.0, 0.0}, near_axis[3] = {0.01, 0.0, 1.0};
    static const double rate[3] = {0.01, 0.5, -0.2};
    const double t = portable_tan(PORTABLE_PI / 8.0);
    SunSafePointConfig config;
    AttGuidMsgPayload out, before;
    int32_t status;

    through_nav = wiring_of(argc == 2 ? argv[1] : NULL);
    if (through_nav < 0) {
        return 1;
    }

    memset(&config, 0, sizeof config);
    config.sHatBdyCmd[2] = 1.0;
    EXPECT(SunSafePoint_reset(&config, 0) == SUNSAFEPOINT_STATUS_OK, "reset");
    EXPECT(update_from(&config, through_nav, short_sun, rate, &out) == SUNSAFEPOINT_STATUS_OK, "update");
    EXPECT(portable_fabs(out.sigma_BR[1] + t) < 1e-15, "sun used: sigma_BR[1] = %g", out.sigma_BR[1]);

    /* minUnitMag edited, no reset: the 0.5-long heading is now no sun; omega_RN_B edited:
     * the search rate is the new one. */
    config.minUnitMag = 0.75;
    config.omega_RN_B[2] = 0.1;
    EXPECT(update_from(&config, through_nav, short_sun, rate, &out) == SUNSAFEPOINT_STATUS_OK, "update after minUnitMag edit");
    EXPECT(out.sigma_BR[0] == 0.0 && out.sigma_BR[1] == 0.0 && out.sigma_BR[2] == 0.0, "no-sun guidance");
    EXPECT(out.omega_RN_B[2] == 0.1, "edited search rate used: %g", out.omega_RN_B[2]);

    /* smallAngle edited: a heading 0.01 rad off the axis counts as aligned. */
    config.smallAngle = 0.02;
    EXPECT(update_from(&config, through_nav, near_axis, rate, &out) == SUNSAFEPOINT_STATUS_OK, "update after smallAngle edit");
    EXPECT(out.sigma_BR[0] == 0.0 && out.sigma_BR[1] == 0.0 && out.sigma_BR[2] == 0.0, "aligned: no correction");

    /* sunAxisSpinRate edited: omega_RN_B = s_hat * rate. */
    config.sunAxisSpinRate = 0.2;
    EXPECT(update_from(&config, through_nav, sun_x, rate, &out) == SUNSAFEPOINT_STATUS_OK, "update after sunAxisSpinRate edit");
    EXPECT(out.omega_RN_B[0] == 0.2, "spin about the sun: %g", out.omega_RN_B[0]);

    /* Invalid edits are refused with nothing written, and valid values work again at once. */
    before = out;
    config.minUnitMag = -1.0;
    status = update_from(&config, through_nav, sun_x, rate, &out);
    EXPECT(status == SUNSAFEPOINT_STATUS_INVALID_PARAMETER, "negative minUnitMag: %d", (int)status);
    config.minUnitMag = 0.75;
    config.smallAngle = NAN;
    status = update_from(&config, through_nav, sun_x, rate, &out);
    EXPECT(status == SUNSAFEPOINT_STATUS_INVALID_PARAMETER, "NaN smallAngle: %d", (int)status);
    config.smallAngle = 0.02;
    config.sunAxisSpinRate = INFINITY;
    status = update_from(&config, through_nav, sun_x, rate, &out);
    EXPECT(status == SUNSAFEPOINT_STATUS_NONFINITE_OUTPUT, "infinite sunAxisSpinRate: %d", (int)status);
    EXPECT(memcmp(&out, &before, sizeof out) == 0, "refusals wrote nothing");
    config.sunAxisSpinRate = 0.0;
    EXPECT(update_from(&config, through_nav, sun_x, rate, &out) == SUNSAFEPOINT_STATUS_OK, "valid again without a reset");

    /* sHatBdyCmd takes effect only at a reset: a non-unit axis written in place is refused,
     * and a reset normalises and applies it. */
    config.sHatBdyCmd[2] = 2.0;
    status = update_from(&config, through_nav, sun_x, rate, &out);
    EXPECT(status == SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS, "axis edited without reset: %d", (int)status);
    config.sHatBdyCmd[0] = 2.0;
    config.sHatBdyCmd[2] = 0.0;
    EXPECT(SunSafePoint_reset(&config, 0) == SUNSAFEPOINT_STATUS_OK, "reset with the new axis");
    EXPECT(config.sHatBdyCmd[0] == 1.0, "reset normalised the axis");
    EXPECT(update_from(&config, through_nav, sun_x, rate, &out) == SUNSAFEPOINT_STATUS_OK, "update along the new axis");
    EXPECT(out.sigma_BR[0] == 0.0 && out.sigma_BR[1] == 0.0 && out.sigma_BR[2] == 0.0, "sun on the new axis");

    printf("%s: %s\n", argv[1], failures == 0 ? "PASSED" : "FAILED");
    return failures == 0 ? 0 : 1;
}
