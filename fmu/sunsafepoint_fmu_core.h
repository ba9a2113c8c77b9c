/* The instance core of the sunsafepoint FMUs (docs/fmi.md), shared by the FMI 2.0 entry
 * points (sunsafepoint_fmu.c) and the FMI 3.0 ones (sunsafepoint_fmu3.c): the variables and
 * their value references, an instance's state, logging, values, FMU states, the update and
 * the step. Each standard's file holds its function signatures and its state machine (which
 * call is allowed in which state) and turns its callbacks into the core's; nothing here
 * depends on an FMI header.
 *
 * Statuses are the standards' own numbers (FMI 2.0's fmi2Status and FMI 3.0's fmi3Status
 * agree on OK 0, Warning 1, Discard 2, Error 3). A call that fails logs why, puts the
 * instance into the Error state and returns FMU_ERROR. */
#ifndef SUNSAFEPOINT_FMU_CORE_H
#define SUNSAFEPOINT_FMU_CORE_H

#include <stddef.h>
#include <stdint.h>

#include "sunsafepoint.h"

typedef enum { FMU_OK = 0, FMU_WARNING = 1, FMU_DISCARD = 2, FMU_ERROR = 3 } FmuStatus;

/* ---- value references: the order of the model description templates ---- */
enum {
    VR_SHAT_BDY_CMD = 0,   /* 0..2  parameter sHatBdyCmd[1..3], fixed */
    VR_MIN_UNIT_MAG = 3,   /* parameter minUnitMag, tunable */
    VR_SMALL_ANGLE = 4,    /* parameter smallAngle [rad], tunable */
    VR_SEARCH_RATE = 5,    /* 5..7  parameter omega_RN_B[1..3] [rad/s], tunable */
    VR_SPIN_RATE = 8,      /* parameter sunAxisSpinRate [rad/s], tunable */
    VR_SUN = 9,            /* 9..11 input sunDirectionInMsg.vehSunPntBdy[1..3] */
    VR_RATE = 12,          /* 12..14 input imuInMsg.omega_BN_B[1..3] [rad/s] */
    VR_SIGMA_BR = 15,      /* 15..17 output attGuidanceOutMsg.sigma_BR[1..3] */
    VR_OMEGA_BR_B = 18,    /* 18..20 output attGuidanceOutMsg.omega_BR_B[1..3] */
    VR_OMEGA_RN_B = 21,    /* 21..23 output attGuidanceOutMsg.omega_RN_B[1..3] */
    VR_DOMEGA_RN_B = 24,   /* 24..26 output attGuidanceOutMsg.domega_RN_B[1..3] */
    VR_SUN_ANGLE_ERR = 27, /* output sunAngleErr [rad] */
    VR_REAL_COUNT = 28,
    VR_STATUS = 28,        /* integer output status */
    VR_TIME = 29           /* FMI 3.0's independent variable time [s] */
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
#define PHASE_GETTABLE (PHASE_INITIALIZATION | PHASE_STEP_COMPLETE | PHASE_TERMINATED | PHASE_ERROR)
#define PHASE_SETTABLE (PHASE_INSTANTIATED | PHASE_INITIALIZATION | PHASE_STEP_COMPLETE)

/* Everything that makes up an instance's FMU state (GetFMUstate copies it whole). */
typedef struct {
    SunSafePointConfig parameters;       /* as set through SetReal/SetFloat64; parameter fields only */
    SunSafePointConfig config;           /* the library's, from the last reset */
    NavAttMsgPayload sunDirectionInMsg;  /* input: vehSunPntBdy */
    NavAttMsgPayload imuInMsg;           /* input: omega_BN_B */
    AttGuidMsgPayload attGuidanceOutMsg; /* output, written by the library only */
    double time;                         /* [s] current communication point */
    double stopTime;                     /* [s] valid if stopTimeDefined */
    int32_t status;                      /* last status of a library call */
    int32_t phase;                       /* PHASE_* */
    int32_t stopTimeDefined;
    int32_t updated; /* 1: the outputs are the update on the inputs and tunable parameters as set */
} FmuState;

/* An FMU state handed to the environment: one node of its instance's list of them. */
typedef struct SavedState {
    struct SavedState *next;
    FmuState state;
} SavedState;

typedef struct FmuInstance FmuInstance;
/* A formatted message is cut to FMU_MESSAGE_SIZE - 1 characters. */
#define FMU_MESSAGE_SIZE 512
/* Passes one formatted message (NUL-terminated, shorter than FMU_MESSAGE_SIZE) to the
 * standard's logger. */
typedef void FmuEmit(const FmuInstance *instance, FmuStatus status, const char *category, const char *message);
typedef void *FmuAllocate(size_t count, size_t size); /* zeroed memory, as calloc */
typedef void FmuRelease(void *memory);

#define LOG_CATEGORY_COUNT 3
enum { LOG_WARNING = 0, LOG_ERROR = 1, LOG_ALL = 2 };

/* The core's part of an instance; a standard's instance struct starts with one. */
struct FmuInstance {
    FmuState state;
    SavedState *savedStates; /* the FMU states this instance handed out and not yet freed */
    FmuEmit *emit;
    FmuAllocate *allocate;
    FmuRelease *release;
    char *name;
    const char *prefix; /* "fmi2" or "fmi3": names the standard's functions in messages */
    int fmiVersion;     /* 2 or 3 */
    int loggingOn;
    int categoryOn[LOG_CATEGORY_COUNT];
};

#if defined(__GNUC__)
#define PRINTF_LIKE(f, a) __attribute__((format(printf, f, a)))
#else
#define PRINTF_LIKE(f, a)
#endif

/* An instance of the standard's struct (FmuInstance first, `size` bytes) from `allocate`:
 * the standard's fields after the FmuInstance copied from `standard`, a struct of that
 * type, and a copy of `name`; in the state instantiated, its creation logged as `function`'s
 * debug message. NULL if memory runs out. */
FmuInstance *fmu_instantiate(const FmuInstance *standard, size_t size, const char *function, const char *name,
                             int fmiVersion, FmuAllocate *allocate, FmuRelease *release, FmuEmit *emit,
                             int loggingOn);
/* Frees the instance and the FMU states it handed out. A freed instance must not be passed
 * again: the standards leave that to the caller, and nothing here reads freed memory. */
void fmu_free(FmuInstance *c);

/* Errors and warnings always reach the logger (they explain a return other than OK); other
 * messages only with debug logging on for their category. */
void fmu_log(const FmuInstance *c, FmuStatus status, int category, const char *format, ...) PRINTF_LIKE(4, 5);
/* Enters the Error state (only getters, FMU state functions, reset and free allowed). */
FmuStatus fmu_fail(FmuInstance *c);
const char *fmu_phase_name(const FmuInstance *c);

FmuStatus fmu_set_debug_logging(FmuInstance *c, const char *function, int loggingOn, size_t nCategories,
                                const char *const categories[]);
/* Every variable back to its start value, in the state instantiated. */
void fmu_reset(FmuInstance *c);
/* The experiment's times (state unchanged). */
FmuStatus fmu_set_experiment(FmuInstance *c, const char *function, double startTime, int stopTimeDefined,
                             double stopTime);
/* Leaving initialization mode: the parameters into the library's config and its reset. */
FmuStatus fmu_exit_initialization(FmuInstance *c, const char *function);

/* Checks a get or set call's arrays: NULL only when empty, nValues == nvr. */
int fmu_arrays_ok(FmuInstance *c, const char *function, const uint32_t vr[], size_t nvr, const void *values,
                  size_t nValues);
FmuStatus fmu_get_reals(FmuInstance *c, const char *function, const uint32_t vr[], size_t nvr, double values[],
                        size_t nValues);
FmuStatus fmu_set_reals(FmuInstance *c, const char *function, const uint32_t vr[], size_t nvr,
                        const double values[], size_t nValues);
FmuStatus fmu_get_integers(FmuInstance *c, const char *function, const uint32_t vr[], size_t nvr,
                           int32_t values[], size_t nValues);
FmuStatus fmu_set_integers(FmuInstance *c, const char *function, const uint32_t vr[], size_t nvr,
                           const int32_t values[], size_t nValues);
/* A call for variables of a kind this FMU has none of: OK when empty, else an error. */
FmuStatus fmu_no_variables(FmuInstance *c, const char *function, const uint32_t vr[], size_t nvr,
                           const char *kind);
/* A call this FMU does not provide: an error saying why. */
FmuStatus fmu_refuse(FmuInstance *c, const char *function, const char *why);
/* The same, but OK when the call asks for nothing (`count` 0). */
FmuStatus fmu_not_provided(FmuInstance *c, const char *function, size_t count, const char *why);

FmuStatus fmu_get_state(FmuInstance *c, const char *function, void **state);
FmuStatus fmu_set_state(FmuInstance *c, const char *function, void *state);
FmuStatus fmu_free_state(FmuInstance *c, const char *function, void **state);
FmuStatus fmu_serialized_size(FmuInstance *c, const char *function, void *state, size_t *size);
FmuStatus fmu_serialize(FmuInstance *c, const char *function, void *state, unsigned char serialized[],
                        size_t size);
FmuStatus fmu_deserialize(FmuInstance *c, const char *function, const unsigned char serialized[], size_t size,
                          void **state);

/* One communication step from `t` over `h`: the outputs of point t (the update, if the
 * inputs were not read since they were set) held over the step. OK, or a warning when that
 * update's status is not SUNSAFEPOINT_STATUS_OK. */
FmuStatus fmu_do_step(FmuInstance *c, const char *function, double t, double h);
double fmu_time(const FmuInstance *c);

#endif /* SUNSAFEPOINT_FMU_CORE_H */
