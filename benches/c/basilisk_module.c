/* Drives Basilisk's own compiled module through its C entry points. The message structs
 * come from bsk-sdk's headers; the module's config layout is Basilisk 2.12.1's
 * sunSafePointConfig, declared here because bsk-sdk ships no header for it. */
#define _GNU_SOURCE
#include "basilisk_module.h"

#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cMsgCInterface/AttGuidMsg_C.h"
#include "cMsgCInterface/NavAttMsg_C.h"

typedef struct BSKLogger BSKLogger;

typedef struct {
    AttGuidMsg_C attGuidanceOutMsg;
    NavAttMsg_C sunDirectionInMsg;
    NavAttMsg_C imuInMsg;
    double minUnitMag, sunAngleErr, smallAngle;
    double eHat180_B[3], sunMnvrVec[3], sHatBdyCmd[3], omega_RN_B[3];
    double sunAxisSpinRate;
    AttGuidMsgPayload attGuidanceOutBuffer;
    BSKLogger *bskLogger;
} sunSafePointConfig;

struct BasiliskSunSafePoint {
    sunSafePointConfig config;
    NavAttMsg_C sunSource, rateSource;
    void (*selfInit)(sunSafePointConfig *, int64_t);
    void (*reset)(sunSafePointConfig *, uint64_t, int64_t);
    void (*update)(sunSafePointConfig *, uint64_t, int64_t);
    void (*init)(NavAttMsg_C *);
    void (*subscribe)(NavAttMsg_C *, NavAttMsg_C *);
    void (*write)(NavAttMsgPayload *, NavAttMsg_C *, int64_t, uint64_t);
};

static void *symbol(void *lib, const char *name) {
    void *s = dlsym(lib, name);
    if (!s) fprintf(stderr, "missing symbol %s: %s\n", name, dlerror());
    return s;
}

BasiliskSunSafePoint *basilisk_open(const char *libpython, const char *module_so) {
    BasiliskSunSafePoint *b;
    void *lib;
    if (!dlopen(libpython, RTLD_NOW | RTLD_GLOBAL)) {
        fprintf(stderr, "cannot load %s: %s\n", libpython, dlerror());
        return NULL;
    }
    lib = dlopen(module_so, RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "cannot load %s: %s\n", module_so, dlerror());
        return NULL;
    }
    b = calloc(1, sizeof *b);
    if (!b) return NULL;
    *(void **)&b->selfInit = symbol(lib, "SelfInit_sunSafePoint");
    *(void **)&b->reset = symbol(lib, "Reset_sunSafePoint");
    *(void **)&b->update = symbol(lib, "Update_sunSafePoint");
    *(void **)&b->init = symbol(lib, "NavAttMsg_C_init");
    *(void **)&b->subscribe = symbol(lib, "NavAttMsg_C_subscribe");
    *(void **)&b->write = symbol(lib, "NavAttMsg_C_write");
    if (!b->selfInit || !b->reset || !b->update || !b->init || !b->subscribe || !b->write) {
        free(b);
        return NULL;
    }
    return b;
}

void basilisk_configure(BasiliskSunSafePoint *b, const double sHatBdyCmd[3], double minUnitMag, double smallAngle,
                        const double omega_RN_B[3], double sunAxisSpinRate) {
    NavAttMsgPayload zero;
    memset(&b->config, 0, sizeof b->config);
    memset(&zero, 0, sizeof zero);
    memcpy(b->config.sHatBdyCmd, sHatBdyCmd, sizeof b->config.sHatBdyCmd);
    memcpy(b->config.omega_RN_B, omega_RN_B, sizeof b->config.omega_RN_B);
    b->config.minUnitMag = minUnitMag;
    b->config.smallAngle = smallAngle;
    b->config.sunAxisSpinRate = sunAxisSpinRate;
    /* Source messages, written once so that they count as written; later updates write
     * their payloads in place, as an upstream module's output buffer would change. */
    memset(&b->sunSource, 0, sizeof b->sunSource);
    memset(&b->rateSource, 0, sizeof b->rateSource);
    b->init(&b->sunSource);
    b->init(&b->rateSource);
    b->write(&zero, &b->sunSource, 0, 0);
    b->write(&zero, &b->rateSource, 0, 0);
    b->selfInit(&b->config, 0);
    b->subscribe(&b->config.sunDirectionInMsg, &b->sunSource);
    b->subscribe(&b->config.imuInMsg, &b->rateSource);
    b->reset(&b->config, 0, 0);
}

void basilisk_update(BasiliskSunSafePoint *b, const double sun[3], const double omega_BN_B[3]) {
    memcpy(b->sunSource.payload.vehSunPntBdy, sun, sizeof b->sunSource.payload.vehSunPntBdy);
    memcpy(b->rateSource.payload.omega_BN_B, omega_BN_B, sizeof b->rateSource.payload.omega_BN_B);
    b->update(&b->config, 0, 0);
}

const double *basilisk_output(const BasiliskSunSafePoint *b) {
    return b->config.attGuidanceOutMsg.payloadPointer->sigma_BR; /* 12 contiguous doubles */
}
