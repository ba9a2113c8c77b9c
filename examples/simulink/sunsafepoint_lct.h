/* Glue for Simulink's Legacy Code Tool (LCT). LCT cannot fill a work vector's fields from
 * block parameters, so the block's initialize-conditions function copies its parameters
 * into the SunSafePointConfig work vector and resets it. The update entry points are
 * called directly. See "Simulink (Legacy Code Tool)" in README.md. */
#ifndef SUNSAFEPOINT_LCT_H
#define SUNSAFEPOINT_LCT_H

#include "sunsafepoint.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Zeroes *config, sets the parameters (Basilisk's names and units) and calls
 * SunSafePoint_reset. If the parameters are invalid, every update then returns
 * SUNSAFEPOINT_STATUS_NOT_RESET on the block's status output and writes nothing. */
void sunsafepoint_lct_reset(SunSafePointConfig *config, const double sHatBdyCmd[3], double minUnitMag,
                            double smallAngle, const double omega_RN_B[3], double sunAxisSpinRate);

#ifdef __cplusplus
}
#endif

#endif /* SUNSAFEPOINT_LCT_H */
