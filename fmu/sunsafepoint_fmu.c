/* FMI 2.0 Co-Simulation interface of the sunsafepoint library (fmu/, docs/fmi.md).
 *
 * One instance is one plain struct (FmuState: the parameters as set, the library's config,
 * the three messages, the last status, the FMI state machine's state and the time) plus
 * what the environment gave fmi2Instantiate (callbacks, instance name, logging switches).
 * Memory comes only from the environment's allocateMemory/freeMemory; there is no global
 * state, so any number of instances may live in one process.
 *
 * Leaving initialization mode copies the parameters into the library's config and runs
 * SunSafePoint_reset; each fmi2DoStep runs one SunSafePoint_updateNav on the current inputs
 * (the communication step is the flight software's period). The outputs are the library's
 * output message and sunAngleErr, which the library writes only per its status rule, and the
 * status of the last library call. Every refused call returns fmi2Error and says why through
 * the logger; nothing here dereferences a pointer it has not checked. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "fmi2Functions.h"
#include "sunsafepoint_fmu_common.h"

#ifndef SUNSAFEPOINT_FMU_GUID
#error "SUNSAFEPOINT_FMU_GUID must be defined by the build (fmu/CMakeLists.txt)"
#endif

#define COMPONENT_MAGIC 0x53535046u

typedef struct {
    uint32_t magic;            /* COMPONENT_MAGIC while alive */
    FmuState state;
    fmi2CallbackFunctions functions;
    char *instanceName;
    fmi2Boolean loggingOn;
    fmi2Boolean categoryOn[LOG_CATEGORY_COUNT];
} Component;

/* ---- logging ---- */

/* Errors and warnings always reach the logger (they explain a return other than fmi2OK);
 * other messages only with debug logging on for their category. The message is formatted
 * here and passed with its '%' doubled, so loggers that format and loggers that print the
 * text as it is both show it. */
static void log_message(const Component *c, fmi2Status status, int category, const char *format, ...)
    PRINTF_LIKE(4, 5);
static void log_message(const Component *c, fmi2Status status, int category, const char *format, ...) {
    char text[512], escaped[1024];
    size_t i, j = 0;
    va_list args;
    if (c == NULL || c->functions.logger == NULL) return;
    if (status == fmi2OK && !(c->loggingOn && (c->categoryOn[category] || c->categoryOn[LOG_ALL]))) return;
    va_start(args, format);
    (void)vsnprintf(text, sizeof text, format, args);
    va_end(args);
    for (i = 0; text[i] != '\0' && j + 2 < sizeof escaped; i++) {
        if (text[i] == '%') escaped[j++] = '%';
        escaped[j++] = text[i];
    }
    escaped[j] = '\0';
    c->functions.logger(c->functions.componentEnvironment, c->instanceName, status, LOG_CATEGORIES[category],
                        escaped);
}

/* Marks the instance failed (the standard's Error state: only getters, fmi2GetFMUstate,
 * fmi2SetFMUstate, fmi2Reset and fmi2FreeInstance are allowed) and returns fmi2Error. */
static fmi2Status fail(Component *c) {
    c->state.phase = PHASE_ERROR;
    return fmi2Error;
}

/* The component behind `instance`, or NULL (a NULL or foreign pointer, or a freed instance). */
static Component *component(fmi2Component instance) {
    Component *c = (Component *)instance;
    return c != NULL && c->magic == COMPONENT_MAGIC ? c : NULL;
}

/* Checks that `function` may be called in the instance's current state. */
static int allowed(Component *c, const char *function, int phases) {
    if ((c->state.phase & phases) != 0) return 1;
    log_message(c, fmi2Error, LOG_ERROR, "%s must not be called in state %s", function, phase_name(c->state.phase));
    if (c->state.phase != PHASE_ERROR) (void)fail(c);
    return 0;
}

#define COMPONENT_OR_ERROR(c, instance)      \
    Component *c = component(instance);      \
    if (c == NULL) return fmi2Error

static int vector_args_ok(Component *c, const char *function, const void *vr, size_t nvr, const void *value) {
    if (nvr > 0 && (vr == NULL || value == NULL)) {
        log_message(c, fmi2Error, LOG_ERROR, "%s: NULL value reference or value array for %lu variables", function,
                    (unsigned long)nvr);
        (void)fail(c);
        return 0;
    }
    return 1;
}

static fmi2Status bad_reference(Component *c, const char *function, fmi2ValueReference vr, const char *type) {
    log_message(c, fmi2Error, LOG_ERROR, "%s: %u is not the value reference of a%s %s variable", function,
                (unsigned)vr, type[0] == 'I' ? "n" : "", type);
    return fail(c);
}

/* ---- common functions ---- */

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }

const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component instance, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[]) {
    size_t i;
    int k;
    COMPONENT_OR_ERROR(c, instance);
    if (!allowed(c, "fmi2SetDebugLogging", PHASE_ANY)) return fmi2Error;
    if (nCategories > 0 && categories == NULL) {
        log_message(c, fmi2Error, LOG_ERROR, "fmi2SetDebugLogging: NULL categories for %lu categories",
                    (unsigned long)nCategories);
        return fail(c);
    }
    for (i = 0; i < nCategories; i++) {
        for (k = 0; k < LOG_CATEGORY_COUNT; k++) {
            if (categories[i] != NULL && strcmp(categories[i], LOG_CATEGORIES[k]) == 0) break;
        }
        if (k == LOG_CATEGORY_COUNT) {
            log_message(c, fmi2Error, LOG_ERROR, "fmi2SetDebugLogging: unknown log category \"%s\"",
                        categories[i] != NULL ? categories[i] : "(NULL)");
            return fail(c);
        }
    }
    c->loggingOn = loggingOn ? fmi2True : fmi2False;
    for (k = 0; k < LOG_CATEGORY_COUNT; k++) {
        int named = nCategories == 0;
        for (i = 0; i < nCategories; i++) named |= strcmp(categories[i], LOG_CATEGORIES[k]) == 0;
        if (named) c->categoryOn[k] = c->loggingOn;
    }
    return fmi2OK;
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation, const fmi2CallbackFunctions *functions,
                              fmi2Boolean visible, fmi2Boolean loggingOn) {
    Component *c;
    size_t length;
    (void)fmuResourceLocation;
    (void)visible;
    if (functions == NULL || functions->allocateMemory == NULL || functions->freeMemory == NULL) return NULL;
    if (instanceName == NULL || instanceName[0] == '\0') {
        if (functions->logger != NULL) {
            functions->logger(functions->componentEnvironment, "?", fmi2Error, "logStatusError",
                              "fmi2Instantiate: the instance name must not be empty");
        }
        return NULL;
    }
    if (fmuType != fmi2CoSimulation) {
        if (functions->logger != NULL) {
            functions->logger(functions->componentEnvironment, instanceName, fmi2Error, "logStatusError",
                              "fmi2Instantiate: this FMU supports Co-Simulation only");
        }
        return NULL;
    }
    if (fmuGUID == NULL || strcmp(fmuGUID, SUNSAFEPOINT_FMU_GUID) != 0) {
        if (functions->logger != NULL) {
            functions->logger(functions->componentEnvironment, instanceName, fmi2Error, "logStatusError",
                              "fmi2Instantiate: the GUID is not that of this FMU's modelDescription.xml");
        }
        return NULL;
    }
    c = (Component *)functions->allocateMemory(1, sizeof(Component));
    if (c == NULL) return NULL;
    length = strlen(instanceName) + 1;
    c->instanceName = (char *)functions->allocateMemory(length, 1);
    if (c->instanceName == NULL) {
        functions->freeMemory(c);
        return NULL;
    }
    memcpy(c->instanceName, instanceName, length);
    c->functions = *functions;
    c->loggingOn = loggingOn ? fmi2True : fmi2False;
    c->categoryOn[LOG_WARNING] = c->categoryOn[LOG_ERROR] = c->categoryOn[LOG_ALL] = c->loggingOn;
    start_state(&c->state);
    c->magic = COMPONENT_MAGIC;
    log_message(c, fmi2OK, LOG_ALL, "fmi2Instantiate: sunsafepoint %s", SUNSAFEPOINT_VERSION_STRING);
    return c;
}

void fmi2FreeInstance(fmi2Component instance) {
    Component *c = component(instance);
    fmi2CallbackFreeMemory freeMemory;
    if (c == NULL) return;
    freeMemory = c->functions.freeMemory;
    c->magic = 0;
    freeMemory(c->instanceName);
    freeMemory(c);
}

fmi2Status fmi2SetupExperiment(fmi2Component instance, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
    COMPONENT_OR_ERROR(c, instance);
    (void)toleranceDefined;
    (void)tolerance;
    if (!allowed(c, "fmi2SetupExperiment", PHASE_INSTANTIATED)) return fmi2Error;
    if (!is_finite(startTime) || (stopTimeDefined && !(stopTime >= startTime && is_finite(stopTime)))) {
        log_message(c, fmi2Error, LOG_ERROR,
                    "fmi2SetupExperiment: the start time must be finite and the stop time finite and not before it");
        return fail(c);
    }
    c->state.time = startTime;
    c->state.stopTimeDefined = stopTimeDefined ? 1 : 0;
    c->state.stopTime = stopTimeDefined ? stopTime : 0.0;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component instance) {
    COMPONENT_OR_ERROR(c, instance);
    if (!allowed(c, "fmi2EnterInitializationMode", PHASE_INSTANTIATED)) return fmi2Error;
    c->state.phase = PHASE_INITIALIZATION;
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component instance) {
    COMPONENT_OR_ERROR(c, instance);
    if (!allowed(c, "fmi2ExitInitializationMode", PHASE_INITIALIZATION)) return fmi2Error;
    if (fmu_initialize(&c->state) != SUNSAFEPOINT_STATUS_OK) {
        log_message(c, fmi2Error, LOG_ERROR,
                    "fmi2ExitInitializationMode: SunSafePoint_reset refused the parameters with %s (%d): check %s; "
                    "call fmi2Reset, set valid parameters and initialize again",
                    SunSafePoint_statusName(c->state.status), (int)c->state.status,
                    refused_parameter(&c->state.parameters, c->state.status));
        return fail(c);
    }
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component instance) {
    COMPONENT_OR_ERROR(c, instance);
    if (!allowed(c, "fmi2Terminate", PHASE_STEP_COMPLETE)) return fmi2Error;
    c->state.phase = PHASE_TERMINATED;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component instance) {
    COMPONENT_OR_ERROR(c, instance);
    if (!allowed(c, "fmi2Reset", PHASE_ANY)) return fmi2Error;
    start_state(&c->state);
    return fmi2OK;
}

/* ---- getting and setting values ---- */

fmi2Status fmi2GetReal(fmi2Component instance, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[]) {
    size_t i;
    COMPONENT_OR_ERROR(c, instance);
    if (!allowed(c, "fmi2GetReal", PHASE_GETTABLE)) return fmi2Error;
    if (!vector_args_ok(c, "fmi2GetReal", vr, nvr, value)) return fmi2Error;
    for (i = 0; i < nvr; i++) {
        if (vr[i] >= VR_REAL_COUNT) return bad_reference(c, "fmi2GetReal", vr[i], "Real");
    }
    for (i = 0; i < nvr; i++) value[i] = *real_slot(&c->state, vr[i]);
    return fmi2OK;
}

fmi2Status fmi2GetInteger(fmi2Component instance, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[]) {
    size_t i;
    COMPONENT_OR_ERROR(c, instance);
    if (!allowed(c, "fmi2GetInteger", PHASE_GETTABLE)) return fmi2Error;
    if (!vector_args_ok(c, "fmi2GetInteger", vr, nvr, value)) return fmi2Error;
    for (i = 0; i < nvr; i++) {
        if (vr[i] != VR_STATUS) return bad_reference(c, "fmi2GetInteger", vr[i], "Integer");
    }
    for (i = 0; i < nvr; i++) value[i] = (fmi2Integer)c->state.status;
    return fmi2OK;
}

fmi2Status fmi2GetBoolean(fmi2Component instance, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[]) {
    COMPONENT_OR_ERROR(c, instance);
    if (!allowed(c, "fmi2GetBoolean", PHASE_GETTABLE)) return fmi2Error;
    if (!vector_args_ok(c, "fmi2GetBoolean", vr, nvr, value)) return fmi2Error;
    if (nvr > 0) return bad_reference(c, "fmi2GetBoolean", vr[0], "Boolean");
    return fmi2OK;
}

fmi2Status fmi2GetString(fmi2Component instance, const fmi2ValueReference vr[], size_t nvr, fmi2String value[]) {
    COMPONENT_OR_ERROR(c, instance);
    if (!allowed(c, "fmi2GetString", PHASE_GETTABLE)) return fmi2Error;
    if (!vector_args_ok(c, "fmi2GetString", vr, nvr, value)) return fmi2Error;
    if (nvr > 0) return bad_reference(c, "fmi2GetString", vr[0], "String");
    return fmi2OK;
}

fmi2Status fmi2SetReal(fmi2Component instance, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[]) {
    size_t i;
    COMPONENT_OR_ERROR(c, instance);
    if (!allowed(c, "fmi2SetReal", PHASE_SETTABLE)) return fmi2Error;
    if (!vector_args_ok(c, "fmi2SetReal", vr, nvr, value)) return fmi2Error;
    /* Check every reference before writing any, so a refused call changes nothing. */
    for (i = 0; i < nvr; i++) {
        if (vr[i] >= VR_REAL_COUNT) return bad_reference(c, "fmi2SetReal", vr[i], "Real");
        if (real_not_settable(&c->state, vr[i]) != NULL) {
            log_message(c, fmi2Error, LOG_ERROR, "fmi2SetReal: %s %s", REAL_NAMES[vr[i]],
                        real_not_settable(&c->state, vr[i]));
            return fail(c);
        }
    }
    for (i = 0; i < nvr; i++) *real_slot(&c->state, vr[i]) = value[i];
    return fmi2OK;
}

fmi2Status fmi2SetInteger(fmi2Component instance, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Integer value[]) {
    COMPONENT_OR_ERROR(c, instance);
    if (!allowed(c, "fmi2SetInteger", PHASE_SETTABLE)) return fmi2Error;
    if (!vector_args_ok(c, "fmi2SetInteger", vr, nvr, value)) return fmi2Error;
    if (nvr > 0) {
        if (vr[0] == VR_STATUS) {
            log_message(c, fmi2Error, LOG_ERROR, "fmi2SetInteger: status is an output and cannot be set");
            return fail(c);
        }
        return bad_reference(c, "fmi2SetInteger", vr[0], "Integer");
    }
    return fmi2OK;
}

fmi2Status fmi2SetBoolean(fmi2Component instance, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Boolean value[]) {
    COMPONENT_OR_ERROR(c, instance);
    if (!allowed(c, "fmi2SetBoolean", PHASE_SETTABLE)) return fmi2Error;
    if (!vector_args_ok(c, "fmi2SetBoolean", vr, nvr, value)) return fmi2Error;
    if (nvr > 0) return bad_reference(c, "fmi2SetBoolean", vr[0], "Boolean");
    return fmi2OK;
}

fmi2Status fmi2SetString(fmi2Component instance, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[]) {
    COMPONENT_OR_ERROR(c, instance);
    if (!allowed(c, "fmi2SetString", PHASE_SETTABLE)) return fmi2Error;
    if (!vector_args_ok(c, "fmi2SetString", vr, nvr, value)) return fmi2Error;
    if (nvr > 0) return bad_reference(c, "fmi2SetString", vr[0], "String");
    return fmi2OK;
}

/* ---- FMU state ---- */

#define STATE_PHASES PHASE_ANY

static SavedState *saved_state(Component *c, const char *function, fmi2FMUstate FMUstate) {
    SavedState *saved = (SavedState *)FMUstate;
    if (saved == NULL || saved->magic != STATE_MAGIC) {
        log_message(c, fmi2Error, LOG_ERROR, "%s: not an FMU state of this FMU (NULL or freed)", function);
        (void)fail(c);
        return NULL;
    }
    return saved;
}

fmi2Status fmi2GetFMUstate(fmi2Component instance, fmi2FMUstate *FMUstate) {
    SavedState *saved;
    COMPONENT_OR_ERROR(c, instance);
    if (!allowed(c, "fmi2GetFMUstate", STATE_PHASES)) return fmi2Error;
    if (FMUstate == NULL) {
        log_message(c, fmi2Error, LOG_ERROR, "fmi2GetFMUstate: NULL FMUstate pointer");
        return fail(c);
    }
    if (*FMUstate != NULL) {
        saved = saved_state(c, "fmi2GetFMUstate", *FMUstate);
        if (saved == NULL) return fmi2Error;
    } else {
        saved = (SavedState *)c->functions.allocateMemory(1, sizeof(SavedState));
        if (saved == NULL) {
            log_message(c, fmi2Error, LOG_ERROR, "fmi2GetFMUstate: out of memory");
            return fail(c);
        }
        saved->magic = STATE_MAGIC;
        *FMUstate = saved;
    }
    saved->state = c->state;
    return fmi2OK;
}

fmi2Status fmi2SetFMUstate(fmi2Component instance, fmi2FMUstate FMUstate) {
    SavedState *saved;
    COMPONENT_OR_ERROR(c, instance);
    if (!allowed(c, "fmi2SetFMUstate", STATE_PHASES)) return fmi2Error;
    saved = saved_state(c, "fmi2SetFMUstate", FMUstate);
    if (saved == NULL) return fmi2Error;
    c->state = saved->state;
    return fmi2OK;
}

fmi2Status fmi2FreeFMUstate(fmi2Component instance, fmi2FMUstate *FMUstate) {
    SavedState *saved;
    COMPONENT_OR_ERROR(c, instance);
    if (!allowed(c, "fmi2FreeFMUstate", STATE_PHASES)) return fmi2Error;
    if (FMUstate == NULL) {
        log_message(c, fmi2Error, LOG_ERROR, "fmi2FreeFMUstate: NULL FMUstate pointer");
        return fail(c);
    }
    if (*FMUstate == NULL) return fmi2OK;
    saved = saved_state(c, "fmi2FreeFMUstate", *FMUstate);
    if (saved == NULL) return fmi2Error;
    saved->magic = 0;
    c->functions.freeMemory(saved);
    *FMUstate = NULL;
    return fmi2OK;
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component instance, fmi2FMUstate FMUstate, size_t *size) {
    COMPONENT_OR_ERROR(c, instance);
    if (!allowed(c, "fmi2SerializedFMUstateSize", STATE_PHASES)) return fmi2Error;
    if (saved_state(c, "fmi2SerializedFMUstateSize", FMUstate) == NULL) return fmi2Error;
    if (size == NULL) {
        log_message(c, fmi2Error, LOG_ERROR, "fmi2SerializedFMUstateSize: NULL size pointer");
        return fail(c);
    }
    *size = SERIALIZED_SIZE;
    return fmi2OK;
}

fmi2Status fmi2SerializeFMUstate(fmi2Component instance, fmi2FMUstate FMUstate, fmi2Byte serializedState[],
                                 size_t size) {
    SavedState *saved;
    COMPONENT_OR_ERROR(c, instance);
    if (!allowed(c, "fmi2SerializeFMUstate", STATE_PHASES)) return fmi2Error;
    saved = saved_state(c, "fmi2SerializeFMUstate", FMUstate);
    if (saved == NULL) return fmi2Error;
    if (serializedState == NULL || size != SERIALIZED_SIZE) {
        log_message(c, fmi2Error, LOG_ERROR, "fmi2SerializeFMUstate: a buffer of %lu bytes is needed, got %lu%s",
                    (unsigned long)SERIALIZED_SIZE, (unsigned long)size, serializedState == NULL ? " (NULL)" : "");
        return fail(c);
    }
    serialize_state(&saved->state, 2, (unsigned char *)serializedState);
    return fmi2OK;
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component instance, const fmi2Byte serializedState[], size_t size,
                                   fmi2FMUstate *FMUstate) {
    FmuState state;
    SavedState *saved;
    COMPONENT_OR_ERROR(c, instance);
    if (!allowed(c, "fmi2DeSerializeFMUstate", STATE_PHASES)) return fmi2Error;
    if (serializedState == NULL || FMUstate == NULL) {
        log_message(c, fmi2Error, LOG_ERROR, "fmi2DeSerializeFMUstate: NULL argument");
        return fail(c);
    }
    if (!deserialize_state((const unsigned char *)serializedState, size, 2, &state)) {
        log_message(c, fmi2Error, LOG_ERROR,
                    "fmi2DeSerializeFMUstate: %lu bytes that are not a serialized state of this FMU (sunsafepoint %s, "
                    "%lu bytes)",
                    (unsigned long)size, SUNSAFEPOINT_VERSION_STRING, (unsigned long)SERIALIZED_SIZE);
        return fail(c);
    }
    if (*FMUstate != NULL) {
        saved = saved_state(c, "fmi2DeSerializeFMUstate", *FMUstate);
        if (saved == NULL) return fmi2Error;
    } else {
        saved = (SavedState *)c->functions.allocateMemory(1, sizeof(SavedState));
        if (saved == NULL) {
            log_message(c, fmi2Error, LOG_ERROR, "fmi2DeSerializeFMUstate: out of memory");
            return fail(c);
        }
        saved->magic = STATE_MAGIC;
        *FMUstate = saved;
    }
    saved->state = state;
    return fmi2OK;
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component instance, const fmi2ValueReference vUnknown_ref[],
                                        size_t nUnknown, const fmi2ValueReference vKnown_ref[], size_t nKnown,
                                        const fmi2Real dvKnown[], fmi2Real dvUnknown[]) {
    COMPONENT_OR_ERROR(c, instance);
    (void)vUnknown_ref;
    (void)nUnknown;
    (void)vKnown_ref;
    (void)nKnown;
    (void)dvKnown;
    (void)dvUnknown;
    log_message(c, fmi2Error, LOG_ERROR,
                "fmi2GetDirectionalDerivative: not provided (providesDirectionalDerivative=\"false\")");
    return fail(c);
}

/* ---- Co-Simulation ---- */

fmi2Status fmi2SetRealInputDerivatives(fmi2Component instance, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[]) {
    COMPONENT_OR_ERROR(c, instance);
    (void)vr;
    (void)nvr;
    (void)order;
    (void)value;
    log_message(c, fmi2Error, LOG_ERROR, "fmi2SetRealInputDerivatives: not supported (canInterpolateInputs=\"false\")");
    return fail(c);
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component instance, const fmi2ValueReference vr[], size_t nvr,
                                        const fmi2Integer order[], fmi2Real value[]) {
    COMPONENT_OR_ERROR(c, instance);
    (void)vr;
    (void)nvr;
    (void)order;
    (void)value;
    log_message(c, fmi2Error, LOG_ERROR, "fmi2GetRealOutputDerivatives: not supported (maxOutputDerivativeOrder=\"0\")");
    return fail(c);
}

fmi2Status fmi2DoStep(fmi2Component instance, fmi2Real currentCommunicationPoint, fmi2Real communicationStepSize,
                      fmi2Boolean noSetFMUStatePriorToCurrentPoint) {
    COMPONENT_OR_ERROR(c, instance);
    (void)noSetFMUStatePriorToCurrentPoint;
    if (!allowed(c, "fmi2DoStep", PHASE_STEP_COMPLETE)) return fmi2Error;
    if (!step_ok(&c->state, currentCommunicationPoint, communicationStepSize)) {
        log_message(c, fmi2Error, LOG_ERROR,
                    "fmi2DoStep: expected a step from t = %.17g of finite size > 0%s, got t = %.17g, size %.17g",
                    c->state.time, c->state.stopTimeDefined ? " up to the stop time" : "", currentCommunicationPoint,
                    communicationStepSize);
        return fail(c);
    }
    if (fmu_step(&c->state, currentCommunicationPoint, communicationStepSize) != SUNSAFEPOINT_STATUS_OK) {
        log_message(c, fmi2Warning, LOG_WARNING, "fmi2DoStep at t = %.17g: SunSafePoint_updateNav returned %s (%d)",
                    currentCommunicationPoint, SunSafePoint_statusName(c->state.status), (int)c->state.status);
        return fmi2Warning;
    }
    return fmi2OK;
}

fmi2Status fmi2CancelStep(fmi2Component instance) {
    COMPONENT_OR_ERROR(c, instance);
    log_message(c, fmi2Error, LOG_ERROR, "fmi2CancelStep: fmi2DoStep never returns fmi2Pending");
    return fail(c);
}

/* The status queries: fmi2Discard where the standard says "not available" (nothing is
 * asynchronous here), fmi2Error only for a bad instance or pointer. */
static fmi2Status status_query(Component *c, const char *function, const void *value) {
    if (value == NULL) {
        log_message(c, fmi2Error, LOG_ERROR, "%s: NULL value pointer", function);
        return fail(c);
    }
    if (!allowed(c, function, PHASE_GETTABLE)) return fmi2Error;
    return fmi2OK;
}

fmi2Status fmi2GetStatus(fmi2Component instance, const fmi2StatusKind s, fmi2Status *value) {
    COMPONENT_OR_ERROR(c, instance);
    (void)s;
    if (status_query(c, "fmi2GetStatus", value) != fmi2OK) return fmi2Error;
    return fmi2Discard; /* fmi2DoStep never returns fmi2Pending */
}

fmi2Status fmi2GetRealStatus(fmi2Component instance, const fmi2StatusKind s, fmi2Real *value) {
    COMPONENT_OR_ERROR(c, instance);
    if (status_query(c, "fmi2GetRealStatus", value) != fmi2OK) return fmi2Error;
    if (s != fmi2LastSuccessfulTime) return fmi2Discard;
    *value = c->state.time;
    return fmi2OK;
}

fmi2Status fmi2GetIntegerStatus(fmi2Component instance, const fmi2StatusKind s, fmi2Integer *value) {
    COMPONENT_OR_ERROR(c, instance);
    (void)s;
    if (status_query(c, "fmi2GetIntegerStatus", value) != fmi2OK) return fmi2Error;
    return fmi2Discard; /* no integer status is defined */
}

fmi2Status fmi2GetBooleanStatus(fmi2Component instance, const fmi2StatusKind s, fmi2Boolean *value) {
    COMPONENT_OR_ERROR(c, instance);
    if (status_query(c, "fmi2GetBooleanStatus", value) != fmi2OK) return fmi2Error;
    if (s != fmi2Terminated) return fmi2Discard;
    *value = fmi2False; /* the FMU never asks to end the simulation */
    return fmi2OK;
}

fmi2Status fmi2GetStringStatus(fmi2Component instance, const fmi2StatusKind s, fmi2String *value) {
    COMPONENT_OR_ERROR(c, instance);
    (void)s;
    if (status_query(c, "fmi2GetStringStatus", value) != fmi2OK) return fmi2Error;
    return fmi2Discard; /* fmi2PendingStatus: nothing is ever pending */
}
