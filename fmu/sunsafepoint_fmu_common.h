/* What the FMI 2.0 and FMI 3.0 interfaces of the sunsafepoint FMUs share (docs/fmi.md):
 * the variables and their value references, the instance's state as one plain struct, its
 * state machine's states, and the calls into the library. Included by one C file per FMI
 * version; every function here is static, and none depends on an FMI header. */
#ifndef SUNSAFEPOINT_FMU_COMMON_H
#define SUNSAFEPOINT_FMU_COMMON_H

#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "sunsafepoint.h"

/* ---- value references: the order of the model description templates ---- */
enum {
    VR_SHAT_BDY_CMD = 0,      /* 0..2  parameter sHatBdyCmd[1..3] */
    VR_MIN_UNIT_MAG = 3,      /* parameter minUnitMag */
    VR_SMALL_ANGLE = 4,       /* parameter smallAngle [rad] */
    VR_SEARCH_RATE = 5,       /* 5..7  parameter omega_RN_B[1..3] [rad/s] */
    VR_SPIN_RATE = 8,         /* parameter sunAxisSpinRate [rad/s] */
    VR_SUN = 9,               /* 9..11 input sunDirectionInMsg.vehSunPntBdy[1..3] */
    VR_RATE = 12,             /* 12..14 input imuInMsg.omega_BN_B[1..3] [rad/s] */
    VR_SIGMA_BR = 15,         /* 15..17 output attGuidanceOutMsg.sigma_BR[1..3] */
    VR_OMEGA_BR_B = 18,       /* 18..20 output attGuidanceOutMsg.omega_BR_B[1..3] */
    VR_OMEGA_RN_B = 21,       /* 21..23 output attGuidanceOutMsg.omega_RN_B[1..3] */
    VR_DOMEGA_RN_B = 24,      /* 24..26 output attGuidanceOutMsg.domega_RN_B[1..3] */
    VR_SUN_ANGLE_ERR = 27,    /* output sunAngleErr [rad] */
    VR_REAL_COUNT = 28,
    VR_STATUS = 28,           /* integer output status */
    VR_TIME = 29              /* FMI 3.0's independent variable time [s] */
};

/* The states of the standard's state machine this FMU can be in (stepInProgress,
 * stepFailed, stepCanceled, configuration and event modes never occur: steps are
 * synchronous and there are no events). Step complete is FMI 3.0's step mode. */
enum {
    PHASE_INSTANTIATED = 1 << 0,
    PHASE_INITIALIZATION = 1 << 1,
    PHASE_STEP_COMPLETE = 1 << 2,
    PHASE_TERMINATED = 1 << 3,
    PHASE_ERROR = 1 << 4
};
#define PHASE_ANY_BUT_ERROR (PHASE_INSTANTIATED | PHASE_INITIALIZATION | PHASE_STEP_COMPLETE | PHASE_TERMINATED)
#define PHASE_ANY (PHASE_ANY_BUT_ERROR | PHASE_ERROR)
#define PHASE_GETTABLE (PHASE_INITIALIZATION | PHASE_STEP_COMPLETE | PHASE_TERMINATED | PHASE_ERROR)
#define PHASE_SETTABLE (PHASE_INSTANTIATED | PHASE_INITIALIZATION | PHASE_STEP_COMPLETE)

/* Everything that makes up an instance's FMU state (GetFMUstate copies it whole). */
typedef struct {
    SunSafePointConfig parameters;        /* as set through SetReal/SetFloat64; parameter fields only */
    SunSafePointConfig config;            /* the library's, from the last reset */
    NavAttMsgPayload sunDirectionInMsg;   /* input: vehSunPntBdy */
    NavAttMsgPayload imuInMsg;            /* input: omega_BN_B */
    AttGuidMsgPayload attGuidanceOutMsg;  /* output, written by the library only */
    double time;                          /* [s] current communication point */
    double stopTime;                      /* [s] valid if stopTimeDefined */
    int32_t status;                       /* last status of a library call */
    int32_t phase;                        /* PHASE_* */
    int32_t stopTimeDefined;
    int32_t reserved;
} FmuState;

/* An FMU state handed to the environment, and the serialized form: the header, then the
 * FmuState's bytes. `fmiVersion` keeps the two FMUs' states apart. */
#define STATE_MAGIC 0x46505353u /* "SSPF" */
typedef struct {
    uint32_t magic;           /* STATE_MAGIC while alive */
    FmuState state;
} SavedState;
typedef struct {
    uint32_t magic;           /* STATE_MAGIC */
    uint16_t fmiVersion;      /* 2 or 3 */
    uint16_t reserved;
    uint32_t libraryVersion;  /* SUNSAFEPOINT_VERSION */
    uint32_t stateSize;       /* sizeof(FmuState) */
} SerializedHeader;
#define SERIALIZED_SIZE (sizeof(SerializedHeader) + sizeof(FmuState))

/* The log categories of both model descriptions. */
#define LOG_CATEGORY_COUNT 3
static const char *const LOG_CATEGORIES[LOG_CATEGORY_COUNT] = {"logStatusWarning", "logStatusError", "logAll"};
enum { LOG_WARNING = 0, LOG_ERROR = 1, LOG_ALL = 2 };

#if defined(__GNUC__)
#define PRINTF_LIKE(f, a) __attribute__((format(printf, f, a)))
#else
#define PRINTF_LIKE(f, a)
#endif

static const char *const REAL_NAMES[VR_REAL_COUNT] = {
    "sHatBdyCmd[1]", "sHatBdyCmd[2]", "sHatBdyCmd[3]", "minUnitMag", "smallAngle",
    "omega_RN_B[1]", "omega_RN_B[2]", "omega_RN_B[3]", "sunAxisSpinRate",
    "sunDirectionInMsg.vehSunPntBdy[1]", "sunDirectionInMsg.vehSunPntBdy[2]", "sunDirectionInMsg.vehSunPntBdy[3]",
    "imuInMsg.omega_BN_B[1]", "imuInMsg.omega_BN_B[2]", "imuInMsg.omega_BN_B[3]",
    "attGuidanceOutMsg.sigma_BR[1]", "attGuidanceOutMsg.sigma_BR[2]", "attGuidanceOutMsg.sigma_BR[3]",
    "attGuidanceOutMsg.omega_BR_B[1]", "attGuidanceOutMsg.omega_BR_B[2]", "attGuidanceOutMsg.omega_BR_B[3]",
    "attGuidanceOutMsg.omega_RN_B[1]", "attGuidanceOutMsg.omega_RN_B[2]", "attGuidanceOutMsg.omega_RN_B[3]",
    "attGuidanceOutMsg.domega_RN_B[1]", "attGuidanceOutMsg.domega_RN_B[2]", "attGuidanceOutMsg.domega_RN_B[3]",
    "sunAngleErr"};

static inline const char *phase_name(int32_t phase) {
    switch (phase) {
        case PHASE_INSTANTIATED: return "instantiated";
        case PHASE_INITIALIZATION: return "initialization mode";
        case PHASE_STEP_COMPLETE: return "step complete";
        case PHASE_TERMINATED: return "terminated";
        case PHASE_ERROR: return "error";
        default: return "unknown";
    }
}

static inline int is_finite(double x) { return x - x == 0.0; }

static inline double magnitude(double x) { return x < 0.0 ? -x : x; }

/* The start values of the model descriptions: the memo's commanded axis b3, every other
 * parameter at Basilisk's default (zero), inputs zero, and an output message of zeros. */
static inline void start_state(FmuState *s) {
    memset(s, 0, sizeof *s);
    s->parameters.sHatBdyCmd[2] = 1.0;
    s->phase = PHASE_INSTANTIATED;
}

/* The storage of real value reference `vr` (< VR_REAL_COUNT). */
static inline double *real_slot(FmuState *s, uint32_t vr) {
    if (vr < VR_MIN_UNIT_MAG) return &s->parameters.sHatBdyCmd[vr - VR_SHAT_BDY_CMD];
    if (vr == VR_MIN_UNIT_MAG) return &s->parameters.minUnitMag;
    if (vr == VR_SMALL_ANGLE) return &s->parameters.smallAngle;
    if (vr < VR_SPIN_RATE) return &s->parameters.omega_RN_B[vr - VR_SEARCH_RATE];
    if (vr == VR_SPIN_RATE) return &s->parameters.sunAxisSpinRate;
    if (vr < VR_RATE) return &s->sunDirectionInMsg.vehSunPntBdy[vr - VR_SUN];
    if (vr < VR_SIGMA_BR) return &s->imuInMsg.omega_BN_B[vr - VR_RATE];
    if (vr < VR_OMEGA_BR_B) return &s->attGuidanceOutMsg.sigma_BR[vr - VR_SIGMA_BR];
    if (vr < VR_OMEGA_RN_B) return &s->attGuidanceOutMsg.omega_BR_B[vr - VR_OMEGA_BR_B];
    if (vr < VR_DOMEGA_RN_B) return &s->attGuidanceOutMsg.omega_RN_B[vr - VR_OMEGA_RN_B];
    if (vr < VR_SUN_ANGLE_ERR) return &s->attGuidanceOutMsg.domega_RN_B[vr - VR_DOMEGA_RN_B];
    return &s->config.sunAngleErr;
}

/* Why a real value reference may not be set now: NULL if it may. */
static inline const char *real_not_settable(const FmuState *s, uint32_t vr) {
    if (vr >= VR_SIGMA_BR) return "is an output and cannot be set";
    if (vr < VR_SUN && s->phase == PHASE_STEP_COMPLETE) {
        return "is a parameter, fixed after initialization: reset the FMU, set it and initialize again";
    }
    return NULL;
}

/* Leaving initialization mode: the parameters into a fresh config, then the reset. */
static inline int32_t fmu_initialize(FmuState *s) {
    s->config = s->parameters;
    s->status = SunSafePoint_reset(&s->config, 0);
    if (s->status == SUNSAFEPOINT_STATUS_OK) s->phase = PHASE_STEP_COMPLETE;
    return s->status;
}

/* Names the parameter that a refused reset points at (the header's order of checks). */
static inline const char *refused_parameter(const SunSafePointConfig *p, int32_t status) {
    int i;
    if (status == SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS) return "sHatBdyCmd";
    if (!(p->minUnitMag >= 0.0 && is_finite(p->minUnitMag))) return "minUnitMag";
    if (!(p->smallAngle >= 0.0 && is_finite(p->smallAngle))) return "smallAngle";
    for (i = 0; i < 3; i++) {
        if (!is_finite(p->omega_RN_B[i])) return "omega_RN_B";
    }
    return "sunAxisSpinRate";
}

/* Whether a step from `t` over `h` may be taken: h finite and > 0, t the FMU's time (up to
 * the rounding of a master's time arithmetic), not past a defined stop time. */
static inline int step_ok(const FmuState *s, double t, double h) {
    double tolerance = 1e-9 * (1.0 + magnitude(s->time));
    return h > 0.0 && is_finite(h) && magnitude(t - s->time) <= tolerance &&
           !(s->stopTimeDefined && t + h > s->stopTime + tolerance);
}

/* One communication step: one update on the inputs as they are; returns its status. */
static inline int32_t fmu_step(FmuState *s, double t, double h) {
    s->imuInMsg.timeTag = s->sunDirectionInMsg.timeTag = t;
    s->status = SunSafePoint_updateNav(&s->config, 0, &s->sunDirectionInMsg, &s->imuInMsg, &s->attGuidanceOutMsg);
    s->time = t + h;
    return s->status;
}

static inline void serialize_state(const FmuState *s, uint16_t fmiVersion, unsigned char *out) {
    SerializedHeader header;
    memset(&header, 0, sizeof header);
    header.magic = STATE_MAGIC;
    header.fmiVersion = fmiVersion;
    header.libraryVersion = SUNSAFEPOINT_VERSION;
    header.stateSize = (uint32_t)sizeof(FmuState);
    memcpy(out, &header, sizeof header);
    memcpy(out + sizeof header, s, sizeof *s);
}

/* Reads a serialized state into `s`; 0 if it is not one of this FMU (size, magic number,
 * FMI version, library version, state machine state). */
static inline int deserialize_state(const unsigned char *in, size_t size, uint16_t fmiVersion, FmuState *s) {
    SerializedHeader header;
    if (in == NULL || size != SERIALIZED_SIZE) return 0;
    memcpy(&header, in, sizeof header);
    memcpy(s, in + sizeof header, sizeof *s);
    return header.magic == STATE_MAGIC && header.fmiVersion == fmiVersion &&
           header.libraryVersion == SUNSAFEPOINT_VERSION && header.stateSize == sizeof(FmuState) &&
           (s->phase & PHASE_ANY) != 0 && (s->phase & (s->phase - 1)) == 0;
}

#endif /* SUNSAFEPOINT_FMU_COMMON_H */
