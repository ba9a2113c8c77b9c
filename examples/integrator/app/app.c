/* The README's program as an application of a mission: one update with the sun on +b1 and
 * +b3 commanded, printed as decimals (where the platform has printf) and as the doubles' bit
 * patterns, which must be the same on every processor. */
#include <stdint.h>
#include <string.h>

#include "platform.h"
#include "sunsafepoint.h"

/* "sigma_BR bits = XXXXXXXXXXXXXXXX XXXXXXXXXXXXXXXX XXXXXXXXXXXXXXXX\n" */
static void write_bits(const double sigma[3]) {
    static const char digits[] = "0123456789abcdef";
    char line[16 + 3 * 17 + 2] = "sigma_BR bits =";
    size_t at = strlen(line);
    for (int i = 0; i < 3; i++) {
        uint64_t bits;
        memcpy(&bits, &sigma[i], sizeof bits);
        line[at++] = ' ';
        for (int shift = 60; shift >= 0; shift -= 4) line[at++] = digits[(bits >> shift) & 0xFu];
    }
    line[at++] = '\n';
    line[at] = '\0';
    platform_write(line);
}

int main(void) {
    SunSafePointConfig config = {0}; /* all zero: Basilisk's defaults */
    config.sHatBdyCmd[2] = 1.0;      /* point +b3 at the sun */
    config.omega_RN_B[2] = 0.1;      /* search rate without sun [rad/s] */
    if (SunSafePoint_reset(&config, 0) != SUNSAFEPOINT_STATUS_OK) return 1;
    NavAttMsgPayload sun = {0};
    IMUSensorBodyMsgPayload imu = {0};
    AttGuidMsgPayload guidance = {0};
    sun.vehSunPntBdy[0] = 1.0;
    if (SunSafePoint_update(&config, 0, &sun, &imu, &guidance) != SUNSAFEPOINT_STATUS_OK) return 2;
    platform_write_decimal(guidance.sigma_BR);
    write_bits(guidance.sigma_BR);
    return 0;
}
