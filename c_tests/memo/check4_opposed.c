/* Memo check 4 (section 4.4): s = -sHatBdyCmd, so sigma = eHat180_B = sc x b1 = (0,1,0) (eq. 8).
 * Verifies: SSP-EQ-8, SSP-BR-3 */
#include "memo_check.h"

int main(int argc, char **argv) {
    SunSafePointConfig config;
    AttGuidMsgPayload want;
    double s[3], omega_BN_B[3];
    nominal_case(&config, s, omega_BN_B, &want);

    s[0] = 0.0;
    s[2] = -1.0;
    want.sigma_BR[1] = 1.0; /* tan(180 deg / 4) = 1 */
    return argc == 2 && run_check(argv[1], &config, s, omega_BN_B, &want) == 0 ? 0 : 1;
}
