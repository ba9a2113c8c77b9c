/* Basilisk 2.12.1's compiled sunSafePoint, loaded at run time from the bsk wheel. This
 * interface uses plain doubles so that the caller need not see Basilisk's payload types,
 * which share their names with ours. */
#ifndef BASILISK_MODULE_H
#define BASILISK_MODULE_H

typedef struct BasiliskSunSafePoint BasiliskSunSafePoint;

/* Loads libpython (RTLD_GLOBAL) and Basilisk's _sunSafePoint.so; NULL with a message on failure. */
BasiliskSunSafePoint *basilisk_open(const char *libpython, const char *module_so);

/* Sets the parameters, subscribes the inputs, runs SelfInit and Reset. */
void basilisk_configure(BasiliskSunSafePoint *b, const double sHatBdyCmd[3], double minUnitMag, double smallAngle,
                        const double omega_RN_B[3], double sunAxisSpinRate);

/* Writes the inputs into the subscribed source messages and runs Update_sunSafePoint. */
void basilisk_update(BasiliskSunSafePoint *b, const double sun[3], const double omega_BN_B[3]);

/* The output message's payload, 12 contiguous doubles: sigma_BR, omega_BR_B, omega_RN_B, domega_RN_B. */
const double *basilisk_output(const BasiliskSunSafePoint *b);

#endif
