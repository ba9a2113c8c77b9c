/* Memo check 3 (section 4.3): s aligned with sHatBdyCmd, so sigma = 0 and omega_BR_B = omega_BN_B.
 * Verifies: SSP-EQ-5, SSP-BR-2 */
#include "memo_check.h"

int main(int argc, char **argv) {
    SunSafePointConfig config;
    AttGuidMsgPayload want;
    double s[3], omega_BN_B[3];
    nominal_case(&config, s, omega_BN_B, &want);

    s[0] = 0.0;
    s[2] = 2.0; /* along sHatBdyCmd, not normalised */
    return argc == 2 && run_check(argv[1], &config, s, omega_BN_B, &want) == 0 ? 0 : 1;
}
