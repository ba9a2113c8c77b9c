/* No sun heading and no search rate: sigma = 0, omega_RN_B = 0, omega_BR_B = omega_BN_B.
 * Verifies: SSP-EQ-7, SSP-BR-1 */
#include "memo_check.h"

int main(int argc, char **argv) {
    SunSafePointConfig config;
    AttGuidMsgPayload want;
    double s[3], omega_BN_B[3];
    nominal_case(&config, s, omega_BN_B, &want);

    memset(config.omega_RN_B, 0, sizeof config.omega_RN_B);
    s[0] = 0.0; /* zero-length sun heading: not available */
    return argc == 2 && run_check(argv[1], &config, s, omega_BN_B, &want) == 0 ? 0 : 1;
}
