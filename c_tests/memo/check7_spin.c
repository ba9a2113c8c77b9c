/* Spin about the sun heading (eq. 4): omega_RN_B = s/|s| * sunAxisSpinRate, omega_BR_B = omega_BN_B - omega_RN_B.
 * Verifies: SSP-EQ-4, SSP-EQ-5, SSP-BR-4 */
#include "memo_check.h"

int main(int argc, char **argv) {
    SunSafePointConfig config;
    AttGuidMsgPayload want;
    double s[3], omega_BN_B[3];
    nominal_case(&config, s, omega_BN_B, &want);

    config.sunAxisSpinRate = 0.1;
    s[0] = 3.0; /* |s| = 3: the spin axis is the unit heading (1,0,0) */
    want.sigma_BR[1] = -portable_tan(MEMO_PI / 8.0);
    want.omega_RN_B[0] = 0.1;
    want.omega_BR_B[0] = omega_BN_B[0] - 0.1;
    return argc == 2 && run_check(argv[1], &config, s, omega_BN_B, &want) == 0 ? 0 : 1;
}
