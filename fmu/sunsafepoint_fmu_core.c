/* The instance core of the sunsafepoint FMUs: see sunsafepoint_fmu_core.h.
 *
 * Same tick: the outputs at a communication point are the library's update on the inputs
 * and tunable parameters set at that point, as Basilisk runs sunSafePoint in the tick of the
 * navigation message it reads. The update runs when an output is first read after an input
 * or a tunable parameter was set (or at the step, when nothing read it before); reading
 * again gives the same values without a new update; setting inputs again gives a fresh one;
 * the step holds the outputs. The tunable parameters reach the library's config at each
 * update, exactly as editing the config's fields does in C. */
#include "sunsafepoint_fmu_core.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

static const char *const LOG_CATEGORIES[LOG_CATEGORY_COUNT] = {"logStatusWarning", "logStatusError", "logAll"};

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

/* The serialized form of an FMU state: this header, then the FmuState's bytes. */
#define STATE_MAGIC 0x46505353u /* "SSPF" */
typedef struct {
    uint32_t magic;          /* STATE_MAGIC */
    uint16_t fmiVersion;     /* 2 or 3: keeps the two FMUs' states apart */
    uint16_t reserved;
    uint32_t libraryVersion; /* SUNSAFEPOINT_VERSION */
    uint32_t stateSize;      /* sizeof(FmuState) */
} SerializedHeader;
#define SERIALIZED_SIZE (sizeof(SerializedHeader) + sizeof(FmuState))

/* The phases in which reading an output runs a pending update: after a successful reset. */
#define PHASE_UPDATING (PHASE_STEP_COMPLETE | PHASE_TERMINATED)

static int is_finite(double x) { return x - x == 0.0; }

static double magnitude(double x) { return x < 0.0 ? -x : x; }

/* ---- the instance ---- */

/* The start values of the model descriptions: the memo's commanded axis b3, every other
 * parameter at Basilisk's default (zero), inputs zero, and an output message of zeros. */
static void start_state(FmuState *s) {
    memset(s, 0, sizeof *s);
    s->parameters.sHatBdyCmd[2] = 1.0;
    s->phase = PHASE_INSTANTIATED;
}

FmuInstance *fmu_instantiate(const FmuInstance *standard, size_t size, const char *function, const char *name,
                             int fmiVersion, FmuAllocate *allocate, FmuRelease *release, FmuEmit *emit,
                             int loggingOn) {
    FmuInstance *c = (FmuInstance *)allocate(1, size);
    size_t length = strlen(name) + 1;
    int k;
    if (c == NULL) return NULL;
    memset(c, 0, sizeof *c);
    memcpy((char *)c + sizeof *c, (const char *)standard + sizeof *c, size - sizeof *c);
    c->name = (char *)allocate(length, 1);
    if (c->name == NULL) {
        release(c);
        return NULL;
    }
    memcpy(c->name, name, length);
    c->allocate = allocate;
    c->release = release;
    c->emit = emit;
    c->fmiVersion = fmiVersion;
    c->prefix = fmiVersion == 2 ? "fmi2" : "fmi3";
    c->loggingOn = loggingOn != 0;
    for (k = 0; k < LOG_CATEGORY_COUNT; k++) c->categoryOn[k] = c->loggingOn;
    start_state(&c->state);
    fmu_log(c, FMU_OK, LOG_ALL, "%s: sunsafepoint %s", function, SUNSAFEPOINT_VERSION_STRING);
    return c;
}

void fmu_free(FmuInstance *c) {
    FmuRelease *release = c->release;
    while (c->savedStates != NULL) {
        SavedState *next = c->savedStates->next;
        release(c->savedStates);
        c->savedStates = next;
    }
    release(c->name);
    release(c);
}

/* Whether debug logging is on for `category` (the debug messages are all logAll's). */
static int debug_logging(const FmuInstance *c, int category) { return c->loggingOn && c->categoryOn[category]; }

void fmu_log(const FmuInstance *c, FmuStatus status, int category, const char *format, ...) {
    char text[FMU_MESSAGE_SIZE];
    va_list args;
    if (status == FMU_OK && !debug_logging(c, category)) return;
    va_start(args, format);
    (void)vsnprintf(text, sizeof text, format, args);
    va_end(args);
    c->emit(c, status, LOG_CATEGORIES[category], text);
}

FmuStatus fmu_fail(FmuInstance *c) {
    c->state.phase = PHASE_ERROR;
    return FMU_ERROR;
}

const char *fmu_phase_name(const FmuInstance *c) {
    switch (c->state.phase) {
        case PHASE_INSTANTIATED: return "instantiated";
        case PHASE_INITIALIZATION: return "initialization mode";
        case PHASE_STEP_COMPLETE: return c->fmiVersion == 2 ? "step complete" : "step mode";
        case PHASE_TERMINATED: return "terminated";
        default: return "error";
    }
}

/* The index of a log category of the model descriptions, or LOG_CATEGORY_COUNT. */
static int category_index(const char *category) {
    int k;
    if (category == NULL) return LOG_CATEGORY_COUNT;
    for (k = 0; k < LOG_CATEGORY_COUNT; k++) {
        if (strcmp(category, LOG_CATEGORIES[k]) == 0) return k;
    }
    return LOG_CATEGORY_COUNT;
}

/* The standards let an FMU ignore categories it does not list (importers pass the
 * standard's own, such as logEvents, by default): those are named in a warning, the others
 * take effect, and the instance goes on. */
FmuStatus fmu_set_debug_logging(FmuInstance *c, const char *function, int loggingOn, size_t nCategories,
                                const char *const categories[]) {
    FmuStatus status = FMU_OK;
    size_t i;
    int k;
    if (nCategories > 0 && categories == NULL) {
        fmu_log(c, FMU_ERROR, LOG_ERROR, "%s: NULL categories for %lu categories", function,
                (unsigned long)nCategories);
        return fmu_fail(c);
    }
    c->loggingOn = loggingOn != 0;
    if (nCategories == 0) {
        for (k = 0; k < LOG_CATEGORY_COUNT; k++) c->categoryOn[k] = c->loggingOn;
    }
    for (i = 0; i < nCategories; i++) {
        k = category_index(categories[i]);
        if (k < LOG_CATEGORY_COUNT) {
            c->categoryOn[k] = c->loggingOn;
        } else {
            fmu_log(c, FMU_WARNING, LOG_WARNING,
                    "%s: log category \"%s\" ignored: this FMU's are logStatusWarning, logStatusError and logAll",
                    function, categories[i] != NULL ? categories[i] : "(NULL)");
            status = FMU_WARNING;
        }
    }
    return status;
}

void fmu_reset(FmuInstance *c) { start_state(&c->state); }

FmuStatus fmu_set_experiment(FmuInstance *c, const char *function, double startTime, int stopTimeDefined,
                             double stopTime) {
    FmuState *s = &c->state;
    int stop_ok = stopTime >= startTime && is_finite(stopTime);
    int stop_bad = stopTimeDefined && !stop_ok;
    if (!is_finite(startTime) || stop_bad) {
        fmu_log(c, FMU_ERROR, LOG_ERROR,
                "%s: the start time must be finite and the stop time finite and not before it", function);
        return fmu_fail(c);
    }
    s->time = startTime;
    s->stopTimeDefined = stopTimeDefined ? 1 : 0;
    s->stopTime = stopTimeDefined ? stopTime : 0.0;
    return FMU_OK;
}

/* Names the parameter that a refused reset points at (the header's order of checks). */
static const char *refused_parameter(const SunSafePointConfig *p, int32_t status) {
    int i;
    if (status == SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS) return "sHatBdyCmd";
    if (!(p->minUnitMag >= 0.0 && is_finite(p->minUnitMag))) return "minUnitMag";
    if (!(p->smallAngle >= 0.0 && is_finite(p->smallAngle))) return "smallAngle";
    for (i = 0; i < 3; i++) {
        if (!is_finite(p->omega_RN_B[i])) return "omega_RN_B";
    }
    return "sunAxisSpinRate";
}

FmuStatus fmu_exit_initialization(FmuInstance *c, const char *function) {
    FmuState *s = &c->state;
    s->config = s->parameters;
    s->status = SunSafePoint_reset(&s->config, 0);
    s->updated = 0;
    if (s->status != SUNSAFEPOINT_STATUS_OK) {
        fmu_log(c, FMU_ERROR, LOG_ERROR,
                "%s: SunSafePoint_reset refused the parameters with %s (%d): check %s; "
                "call %sReset, set valid parameters and initialize again",
                function, SunSafePoint_statusName(s->status), (int)s->status, refused_parameter(&s->parameters, s->status),
                c->prefix);
        return fmu_fail(c);
    }
    s->phase = PHASE_STEP_COMPLETE;
    fmu_log(c, FMU_OK, LOG_ALL, "%s: SunSafePoint_reset accepted the parameters, now in %s", function,
            fmu_phase_name(c));
    return FMU_OK;
}

/* ---- the update ---- */

/* One update at the current communication point on the inputs and tunable parameters as
 * set; a status other than OK is logged as a warning and returned as one. */
static FmuStatus update(FmuInstance *c, const char *function) {
    FmuState *s = &c->state;
    s->config.minUnitMag = s->parameters.minUnitMag;
    s->config.smallAngle = s->parameters.smallAngle;
    memcpy(s->config.omega_RN_B, s->parameters.omega_RN_B, sizeof s->config.omega_RN_B);
    s->config.sunAxisSpinRate = s->parameters.sunAxisSpinRate;
    s->imuInMsg.timeTag = s->sunDirectionInMsg.timeTag = s->time;
    s->status = SunSafePoint_updateNav(&s->config, 0, &s->sunDirectionInMsg, &s->imuInMsg, &s->attGuidanceOutMsg);
    s->updated = 1;
    if (s->status == SUNSAFEPOINT_STATUS_OK) return FMU_OK;
    fmu_log(c, FMU_WARNING, LOG_WARNING, "%s at t = %.17g: SunSafePoint_updateNav returned %s (%d)", function,
            s->time, SunSafePoint_statusName(s->status), (int)s->status);
    return FMU_WARNING;
}

/* Makes the outputs current: the update, if one is pending and the library was reset. */
static FmuStatus outputs_current(FmuInstance *c, const char *function) {
    if (c->state.updated || (c->state.phase & PHASE_UPDATING) == 0) return FMU_OK;
    return update(c, function);
}

/* ---- values ---- */

static int is_output(uint32_t vr) { return vr >= VR_SIGMA_BR && vr < VR_TIME; }

/* Whether `vr` names a real variable: FMI 3.0 has time besides the 28 of both. */
static int is_real(const FmuInstance *c, uint32_t vr) {
    if (vr < VR_REAL_COUNT) return 1;
    return vr == VR_TIME && c->fmiVersion == 3;
}

/* The storage of real value reference `vr` (is_real). */
static double *real_slot(FmuState *s, uint32_t vr) {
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
    if (vr == VR_SUN_ANGLE_ERR) return &s->config.sunAngleErr;
    return &s->time;
}

/* Why a real value reference may not be set now: NULL if it may. */
static const char *real_not_settable(const FmuState *s, uint32_t vr) {
    if (vr == VR_TIME) return "is the independent variable and cannot be set";
    if (is_output(vr)) return "is an output and cannot be set";
    if (vr < VR_MIN_UNIT_MAG && s->phase == PHASE_STEP_COMPLETE) {
        return "is a fixed parameter: reset the FMU, set it and initialize again";
    }
    return NULL;
}

static FmuStatus bad_reference(FmuInstance *c, const char *function, uint32_t vr, const char *kind) {
    fmu_log(c, FMU_ERROR, LOG_ERROR, "%s: %u is not the value reference of a%s %s variable", function, (unsigned)vr,
            kind[0] == 'I' ? "n" : "", kind);
    return fmu_fail(c);
}

int fmu_arrays_ok(FmuInstance *c, const char *function, const uint32_t vr[], size_t nvr, const void *values,
                  size_t nValues) {
    int null_array = vr == NULL || values == NULL;
    int arrays_given = nvr == 0 || !null_array;
    if (nValues == nvr && arrays_given) return 1;
    fmu_log(c, FMU_ERROR, LOG_ERROR,
            "%s: %lu value references need %lu values (every variable is a scalar), got %lu%s", function,
            (unsigned long)nvr, (unsigned long)nvr, (unsigned long)nValues, null_array ? ", or a NULL array" : "");
    (void)fmu_fail(c);
    return 0;
}

/* Whether any of the references is an output: reading one makes the outputs current. */
static int reads_an_output(const uint32_t vr[], size_t nvr) {
    size_t i;
    for (i = 0; i < nvr; i++) {
        if (is_output(vr[i])) return 1;
    }
    return 0;
}

FmuStatus fmu_get_reals(FmuInstance *c, const char *function, const uint32_t vr[], size_t nvr, double values[],
                        size_t nValues) {
    FmuStatus status = FMU_OK;
    size_t i;
    if (!fmu_arrays_ok(c, function, vr, nvr, values, nValues)) return FMU_ERROR;
    for (i = 0; i < nvr; i++) {
        if (!is_real(c, vr[i])) return bad_reference(c, function, vr[i], c->fmiVersion == 2 ? "Real" : "Float64");
    }
    if (reads_an_output(vr, nvr)) status = outputs_current(c, function);
    for (i = 0; i < nvr; i++) values[i] = *real_slot(&c->state, vr[i]);
    return status;
}

FmuStatus fmu_set_reals(FmuInstance *c, const char *function, const uint32_t vr[], size_t nvr,
                        const double values[], size_t nValues) {
    size_t i;
    if (!fmu_arrays_ok(c, function, vr, nvr, values, nValues)) return FMU_ERROR;
    /* Every reference checked before any is written, so a refused call changes nothing. */
    for (i = 0; i < nvr; i++) {
        const char *why;
        if (!is_real(c, vr[i])) return bad_reference(c, function, vr[i], c->fmiVersion == 2 ? "Real" : "Float64");
        why = real_not_settable(&c->state, vr[i]);
        if (why != NULL) {
            fmu_log(c, FMU_ERROR, LOG_ERROR, "%s: %s %s", function, vr[i] == VR_TIME ? "time" : REAL_NAMES[vr[i]],
                    why);
            return fmu_fail(c);
        }
    }
    for (i = 0; i < nvr; i++) *real_slot(&c->state, vr[i]) = values[i];
    if (nvr > 0) c->state.updated = 0;
    return FMU_OK;
}

FmuStatus fmu_get_integers(FmuInstance *c, const char *function, const uint32_t vr[], size_t nvr,
                           int32_t values[], size_t nValues) {
    FmuStatus status = FMU_OK;
    const char *kind = c->fmiVersion == 2 ? "Integer" : "Int32";
    size_t i;
    if (!fmu_arrays_ok(c, function, vr, nvr, values, nValues)) return FMU_ERROR;
    for (i = 0; i < nvr; i++) {
        if (vr[i] != VR_STATUS) return bad_reference(c, function, vr[i], kind);
    }
    if (nvr > 0) status = outputs_current(c, function);
    for (i = 0; i < nvr; i++) values[i] = c->state.status;
    return status;
}

FmuStatus fmu_set_integers(FmuInstance *c, const char *function, const uint32_t vr[], size_t nvr,
                           const int32_t values[], size_t nValues) {
    if (!fmu_arrays_ok(c, function, vr, nvr, values, nValues)) return FMU_ERROR;
    if (nvr > 0 && vr[0] == VR_STATUS) {
        fmu_log(c, FMU_ERROR, LOG_ERROR, "%s: status is an output and cannot be set", function);
        return fmu_fail(c);
    }
    return fmu_no_variables(c, function, vr, nvr, c->fmiVersion == 2 ? "Integer" : "Int32");
}

FmuStatus fmu_no_variables(FmuInstance *c, const char *function, const uint32_t vr[], size_t nvr,
                           const char *kind) {
    if (nvr == 0) return FMU_OK;
    if (vr == NULL) {
        fmu_log(c, FMU_ERROR, LOG_ERROR, "%s: NULL value references for %lu variables", function, (unsigned long)nvr);
        return fmu_fail(c);
    }
    return bad_reference(c, function, vr[0], kind);
}

FmuStatus fmu_refuse(FmuInstance *c, const char *function, const char *why) {
    fmu_log(c, FMU_ERROR, LOG_ERROR, "%s: not provided (%s)", function, why);
    return fmu_fail(c);
}

FmuStatus fmu_not_provided(FmuInstance *c, const char *function, size_t count, const char *why) {
    if (count == 0) return FMU_OK;
    return fmu_refuse(c, function, why);
}

/* ---- FMU states ---- */

/* The FMU state `state` names among those this instance handed out, compared by address
 * only: a NULL, foreign or freed pointer is never dereferenced. */
static SavedState *saved_state(FmuInstance *c, const char *function, const void *state) {
    SavedState *saved;
    for (saved = c->savedStates; saved != NULL; saved = saved->next) {
        if ((const void *)saved == state) return saved;
    }
    fmu_log(c, FMU_ERROR, LOG_ERROR, "%s: not an FMU state of this instance (NULL, freed or another's)", function);
    (void)fmu_fail(c);
    return NULL;
}

/* The FMU state that *state names, or a new one stored there; NULL after logging. */
static SavedState *state_to_write(FmuInstance *c, const char *function, void **state) {
    SavedState *saved;
    if (state == NULL) {
        fmu_log(c, FMU_ERROR, LOG_ERROR, "%s: NULL FMU state pointer", function);
        (void)fmu_fail(c);
        return NULL;
    }
    if (*state != NULL) return saved_state(c, function, *state);
    saved = (SavedState *)c->allocate(1, sizeof(SavedState));
    if (saved == NULL) {
        fmu_log(c, FMU_ERROR, LOG_ERROR, "%s: out of memory", function);
        (void)fmu_fail(c);
        return NULL;
    }
    saved->next = c->savedStates;
    c->savedStates = saved;
    *state = saved;
    return saved;
}

FmuStatus fmu_get_state(FmuInstance *c, const char *function, void **state) {
    SavedState *saved = state_to_write(c, function, state);
    if (saved == NULL) return FMU_ERROR;
    saved->state = c->state;
    return FMU_OK;
}

FmuStatus fmu_set_state(FmuInstance *c, const char *function, void *state) {
    SavedState *saved = saved_state(c, function, state);
    if (saved == NULL) return FMU_ERROR;
    c->state = saved->state;
    return FMU_OK;
}

FmuStatus fmu_free_state(FmuInstance *c, const char *function, void **state) {
    SavedState **link;
    if (state == NULL) {
        fmu_log(c, FMU_ERROR, LOG_ERROR, "%s: NULL FMU state pointer", function);
        return fmu_fail(c);
    }
    if (*state == NULL) return FMU_OK;
    if (saved_state(c, function, *state) == NULL) return FMU_ERROR;
    link = &c->savedStates;
    while ((void *)*link != *state) link = &(*link)->next;
    *link = (*link)->next;
    c->release(*state);
    *state = NULL;
    return FMU_OK;
}

FmuStatus fmu_serialized_size(FmuInstance *c, const char *function, void *state, size_t *size) {
    if (saved_state(c, function, state) == NULL) return FMU_ERROR;
    if (size == NULL) {
        fmu_log(c, FMU_ERROR, LOG_ERROR, "%s: NULL size pointer", function);
        return fmu_fail(c);
    }
    *size = SERIALIZED_SIZE;
    return FMU_OK;
}

FmuStatus fmu_serialize(FmuInstance *c, const char *function, void *state, unsigned char serialized[],
                        size_t size) {
    SerializedHeader header;
    SavedState *saved = saved_state(c, function, state);
    if (saved == NULL) return FMU_ERROR;
    if (serialized == NULL || size != SERIALIZED_SIZE) {
        fmu_log(c, FMU_ERROR, LOG_ERROR, "%s: a buffer of %lu bytes is needed, got %lu%s", function,
                (unsigned long)SERIALIZED_SIZE, (unsigned long)size, serialized == NULL ? " (NULL)" : "");
        return fmu_fail(c);
    }
    memset(&header, 0, sizeof header);
    header.magic = STATE_MAGIC;
    header.fmiVersion = (uint16_t)c->fmiVersion;
    header.libraryVersion = SUNSAFEPOINT_VERSION;
    header.stateSize = (uint32_t)sizeof(FmuState);
    memcpy(serialized, &header, sizeof header);
    memcpy(serialized + sizeof header, &saved->state, sizeof saved->state);
    return FMU_OK;
}

/* Whether the bytes are a serialized state of this FMU: size, magic number, FMI version,
 * library version, and one state machine state. */
static int is_serialized_state(const FmuInstance *c, const unsigned char serialized[], size_t size,
                               FmuState *state) {
    SerializedHeader header;
    int32_t phase;
    if (size != SERIALIZED_SIZE) return 0;
    memcpy(&header, serialized, sizeof header);
    memcpy(state, serialized + sizeof header, sizeof *state);
    phase = state->phase;
    return header.magic == STATE_MAGIC && header.fmiVersion == c->fmiVersion &&
           header.libraryVersion == SUNSAFEPOINT_VERSION && header.stateSize == sizeof(FmuState) && phase > 0 &&
           phase <= PHASE_ERROR && (phase & (phase - 1)) == 0;
}

FmuStatus fmu_deserialize(FmuInstance *c, const char *function, const unsigned char serialized[], size_t size,
                          void **state) {
    FmuState read;
    SavedState *saved;
    if (serialized == NULL) {
        fmu_log(c, FMU_ERROR, LOG_ERROR, "%s: NULL serialized state", function);
        return fmu_fail(c);
    }
    if (!is_serialized_state(c, serialized, size, &read)) {
        fmu_log(c, FMU_ERROR, LOG_ERROR,
                "%s: %lu bytes that are not a serialized state of this FMU (sunsafepoint %s, %lu bytes)", function,
                (unsigned long)size, SUNSAFEPOINT_VERSION_STRING, (unsigned long)SERIALIZED_SIZE);
        return fmu_fail(c);
    }
    saved = state_to_write(c, function, state);
    if (saved == NULL) return FMU_ERROR;
    saved->state = read;
    return FMU_OK;
}

/* ---- the step ---- */

/* Whether a step from `t` over `h` may be taken: h finite and > 0, t the FMU's time (up to
 * the rounding of a master's time arithmetic), not past a defined stop time. */
static int step_ok(const FmuState *s, double t, double h) {
    double tolerance = 1e-9 * (1.0 + magnitude(s->time));
    int past_stop = s->stopTimeDefined && t + h > s->stopTime + tolerance;
    return h > 0.0 && is_finite(h) && magnitude(t - s->time) <= tolerance && !past_stop;
}

FmuStatus fmu_do_step(FmuInstance *c, const char *function, double t, double h) {
    FmuState *s = &c->state;
    if (!step_ok(s, t, h)) {
        fmu_log(c, FMU_ERROR, LOG_ERROR,
                "%s: expected a step from t = %.17g of finite size > 0%s, got t = %.17g, size %.17g", function,
                s->time, s->stopTimeDefined ? " up to the stop time" : "", t, h);
        return fmu_fail(c);
    }
    (void)outputs_current(c, function);
    s->time = t + h;
    return s->status == SUNSAFEPOINT_STATUS_OK ? FMU_OK : FMU_WARNING;
}

double fmu_time(const FmuInstance *c) { return c->state.time; }
