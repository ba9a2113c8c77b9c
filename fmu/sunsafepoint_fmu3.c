/* FMI 3.0 Co-Simulation interface of the sunsafepoint library (fmu/, docs/fmi.md): the same
 * instance state, variables and library calls as the FMI 2.0 one (sunsafepoint_fmu_common.h),
 * behind FMI 3.0's functions. FMI 3.0 has no memory callbacks, so instances and FMU states
 * come from the C library's calloc and go back through free; there is no global state.
 *
 * The FMU has no event mode (hasEventMode="false"): leaving initialization mode goes
 * straight to step mode, and each fmi3DoStep runs one SunSafePoint_updateNav. The functions
 * of Model Exchange, Scheduled Execution, clocks, other variable types and derivatives are
 * exported, as the standard asks, and refuse with fmi3Error and a log message. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

#include "fmi3Functions.h"
#include "sunsafepoint_fmu_common.h"

#ifndef SUNSAFEPOINT_FMU_GUID
#error "SUNSAFEPOINT_FMU_GUID must be defined by the build (fmu/CMakeLists.txt)"
#endif

#define INSTANCE_MAGIC 0x33505353u /* "SSP3" */

typedef struct {
    uint32_t magic;            /* INSTANCE_MAGIC while alive */
    FmuState state;
    fmi3InstanceEnvironment environment;
    fmi3LogMessageCallback logMessage;
    char *instanceName;
    fmi3Boolean loggingOn;
    fmi3Boolean categoryOn[LOG_CATEGORY_COUNT];
} Instance;

/* Errors and warnings always reach the logger (they explain a return other than fmi3OK);
 * other messages only with debug logging on for their category. The instance's name
 * starts each message (FMI 3.0's callback has no argument for it). */
static void log_message(const Instance *c, fmi3Status status, int category, const char *format, ...)
    PRINTF_LIKE(4, 5);
static void log_message(const Instance *c, fmi3Status status, int category, const char *format, ...) {
    char text[600];
    int n;
    va_list args;
    if (c == NULL || c->logMessage == NULL) return;
    if (status == fmi3OK && !(c->loggingOn && (c->categoryOn[category] || c->categoryOn[LOG_ALL]))) return;
    n = snprintf(text, sizeof text, "%s: ", c->instanceName);
    if (n < 0 || (size_t)n >= sizeof text) n = 0;
    va_start(args, format);
    (void)vsnprintf(text + n, sizeof text - (size_t)n, format, args);
    va_end(args);
    c->logMessage(c->environment, status, LOG_CATEGORIES[category], text);
}

static fmi3Status fail(Instance *c) {
    c->state.phase = PHASE_ERROR;
    return fmi3Error;
}

static const char *state_name(int32_t phase) {
    return phase == PHASE_STEP_COMPLETE ? "step mode" : phase_name(phase);
}

static Instance *instance_of(fmi3Instance instance) {
    Instance *c = (Instance *)instance;
    return c != NULL && c->magic == INSTANCE_MAGIC ? c : NULL;
}

static int allowed(Instance *c, const char *function, int phases) {
    if ((c->state.phase & phases) != 0) return 1;
    log_message(c, fmi3Error, LOG_ERROR, "%s must not be called in state %s", function, state_name(c->state.phase));
    if (c->state.phase != PHASE_ERROR) (void)fail(c);
    return 0;
}

#define INSTANCE_OR_ERROR(c, instance)       \
    Instance *c = instance_of(instance);     \
    if (c == NULL) return fmi3Error

/* Checks a get or set call's arrays: NULL only when empty, one value per scalar reference. */
static int arrays_ok(Instance *c, const char *function, const void *vr, size_t nvr, const void *values,
                     size_t nValues) {
    if ((nvr > 0 && (vr == NULL || values == NULL)) || nValues != nvr) {
        log_message(c, fmi3Error, LOG_ERROR,
                    "%s: %lu value references need %lu values (every variable is a scalar), got %lu%s", function,
                    (unsigned long)nvr, (unsigned long)nvr, (unsigned long)nValues,
                    nvr > 0 && (vr == NULL || values == NULL) ? " and a NULL array" : "");
        (void)fail(c);
        return 0;
    }
    return 1;
}

static fmi3Status bad_reference(Instance *c, const char *function, fmi3ValueReference vr, const char *type) {
    log_message(c, fmi3Error, LOG_ERROR, "%s: %u is not the value reference of a%s %s variable", function,
                (unsigned)vr, type[0] == 'I' ? "n" : "", type);
    return fail(c);
}

static fmi3Status unsupported(fmi3Instance instance, const char *function, const char *why) {
    INSTANCE_OR_ERROR(c, instance);
    log_message(c, fmi3Error, LOG_ERROR, "%s: not supported (%s)", function, why);
    return fail(c);
}

/* ---- common functions ---- */

const char *fmi3GetVersion(void) { return fmi3Version; }

fmi3Status fmi3SetDebugLogging(fmi3Instance instance, fmi3Boolean loggingOn, size_t nCategories,
                               const fmi3String categories[]) {
    size_t i;
    int k;
    INSTANCE_OR_ERROR(c, instance);
    if (nCategories > 0 && categories == NULL) {
        log_message(c, fmi3Error, LOG_ERROR, "fmi3SetDebugLogging: NULL categories");
        return fail(c);
    }
    for (i = 0; i < nCategories; i++) {
        for (k = 0; k < LOG_CATEGORY_COUNT; k++) {
            if (categories[i] != NULL && strcmp(categories[i], LOG_CATEGORIES[k]) == 0) break;
        }
        if (k == LOG_CATEGORY_COUNT) {
            log_message(c, fmi3Error, LOG_ERROR, "fmi3SetDebugLogging: unknown log category \"%s\"",
                        categories[i] != NULL ? categories[i] : "(NULL)");
            return fail(c);
        }
    }
    c->loggingOn = loggingOn;
    for (k = 0; k < LOG_CATEGORY_COUNT; k++) {
        int named = nCategories == 0;
        for (i = 0; i < nCategories; i++) named |= strcmp(categories[i], LOG_CATEGORIES[k]) == 0;
        if (named) c->categoryOn[k] = loggingOn;
    }
    return fmi3OK;
}

fmi3Instance fmi3InstantiateCoSimulation(fmi3String instanceName, fmi3String instantiationToken,
                                         fmi3String resourcePath, fmi3Boolean visible, fmi3Boolean loggingOn,
                                         fmi3Boolean eventModeUsed, fmi3Boolean earlyReturnAllowed,
                                         const fmi3ValueReference requiredIntermediateVariables[],
                                         size_t nRequiredIntermediateVariables,
                                         fmi3InstanceEnvironment instanceEnvironment,
                                         fmi3LogMessageCallback logMessage,
                                         fmi3IntermediateUpdateCallback intermediateUpdate) {
    Instance *c;
    size_t length;
    const char *refusal = NULL;
    (void)resourcePath;
    (void)visible;
    (void)earlyReturnAllowed;
    (void)requiredIntermediateVariables;
    (void)intermediateUpdate;
    if (instanceName == NULL || instanceName[0] == '\0') {
        refusal = "fmi3InstantiateCoSimulation: the instance name must not be empty";
    } else if (instantiationToken == NULL || strcmp(instantiationToken, SUNSAFEPOINT_FMU_GUID) != 0) {
        refusal = "fmi3InstantiateCoSimulation: the instantiation token is not that of this FMU's modelDescription.xml";
    } else if (eventModeUsed) {
        refusal = "fmi3InstantiateCoSimulation: this FMU has no event mode (hasEventMode=\"false\")";
    } else if (nRequiredIntermediateVariables > 0) {
        refusal = "fmi3InstantiateCoSimulation: this FMU provides no intermediate updates";
    }
    if (refusal != NULL) {
        if (logMessage != NULL) logMessage(instanceEnvironment, fmi3Error, "logStatusError", refusal);
        return NULL;
    }
    c = (Instance *)calloc(1, sizeof(Instance));
    if (c == NULL) return NULL;
    length = strlen(instanceName) + 1;
    c->instanceName = (char *)malloc(length);
    if (c->instanceName == NULL) {
        free(c);
        return NULL;
    }
    memcpy(c->instanceName, instanceName, length);
    c->environment = instanceEnvironment;
    c->logMessage = logMessage;
    c->loggingOn = loggingOn;
    c->categoryOn[LOG_WARNING] = c->categoryOn[LOG_ERROR] = c->categoryOn[LOG_ALL] = loggingOn;
    start_state(&c->state);
    c->magic = INSTANCE_MAGIC;
    log_message(c, fmi3OK, LOG_ALL, "fmi3InstantiateCoSimulation: sunsafepoint %s", SUNSAFEPOINT_VERSION_STRING);
    return c;
}

void fmi3FreeInstance(fmi3Instance instance) {
    Instance *c = instance_of(instance);
    if (c == NULL) return;
    c->magic = 0;
    free(c->instanceName);
    free(c);
}

fmi3Status fmi3EnterInitializationMode(fmi3Instance instance, fmi3Boolean toleranceDefined, fmi3Float64 tolerance,
                                       fmi3Float64 startTime, fmi3Boolean stopTimeDefined, fmi3Float64 stopTime) {
    INSTANCE_OR_ERROR(c, instance);
    (void)toleranceDefined;
    (void)tolerance;
    if (!allowed(c, "fmi3EnterInitializationMode", PHASE_INSTANTIATED)) return fmi3Error;
    if (!is_finite(startTime) || (stopTimeDefined && !(stopTime >= startTime && is_finite(stopTime)))) {
        log_message(c, fmi3Error, LOG_ERROR,
                    "fmi3EnterInitializationMode: the start time must be finite and the stop time finite and not "
                    "before it");
        return fail(c);
    }
    c->state.time = startTime;
    c->state.stopTimeDefined = stopTimeDefined ? 1 : 0;
    c->state.stopTime = stopTimeDefined ? stopTime : 0.0;
    c->state.phase = PHASE_INITIALIZATION;
    return fmi3OK;
}

fmi3Status fmi3ExitInitializationMode(fmi3Instance instance) {
    INSTANCE_OR_ERROR(c, instance);
    if (!allowed(c, "fmi3ExitInitializationMode", PHASE_INITIALIZATION)) return fmi3Error;
    if (fmu_initialize(&c->state) != SUNSAFEPOINT_STATUS_OK) {
        log_message(c, fmi3Error, LOG_ERROR,
                    "fmi3ExitInitializationMode: SunSafePoint_reset refused the parameters with %s (%d): check %s; "
                    "call fmi3Reset, set valid parameters and initialize again",
                    SunSafePoint_statusName(c->state.status), (int)c->state.status,
                    refused_parameter(&c->state.parameters, c->state.status));
        return fail(c);
    }
    return fmi3OK;
}

fmi3Status fmi3EnterEventMode(fmi3Instance instance) {
    return unsupported(instance, "fmi3EnterEventMode", "hasEventMode=\"false\"");
}

fmi3Status fmi3Terminate(fmi3Instance instance) {
    INSTANCE_OR_ERROR(c, instance);
    if (!allowed(c, "fmi3Terminate", PHASE_STEP_COMPLETE)) return fmi3Error;
    c->state.phase = PHASE_TERMINATED;
    return fmi3OK;
}

fmi3Status fmi3Reset(fmi3Instance instance) {
    INSTANCE_OR_ERROR(c, instance);
    start_state(&c->state);
    return fmi3OK;
}

/* ---- getting and setting values ---- */

fmi3Status fmi3GetFloat64(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                          size_t nValueReferences, fmi3Float64 values[], size_t nValues) {
    size_t i;
    INSTANCE_OR_ERROR(c, instance);
    if (!allowed(c, "fmi3GetFloat64", PHASE_GETTABLE)) return fmi3Error;
    if (!arrays_ok(c, "fmi3GetFloat64", valueReferences, nValueReferences, values, nValues)) return fmi3Error;
    for (i = 0; i < nValueReferences; i++) {
        if (valueReferences[i] >= VR_REAL_COUNT && valueReferences[i] != VR_TIME) {
            return bad_reference(c, "fmi3GetFloat64", valueReferences[i], "Float64");
        }
    }
    for (i = 0; i < nValueReferences; i++) {
        values[i] = valueReferences[i] == VR_TIME ? c->state.time : *real_slot(&c->state, valueReferences[i]);
    }
    return fmi3OK;
}

fmi3Status fmi3SetFloat64(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                          size_t nValueReferences, const fmi3Float64 values[], size_t nValues) {
    size_t i;
    INSTANCE_OR_ERROR(c, instance);
    if (!allowed(c, "fmi3SetFloat64", PHASE_SETTABLE)) return fmi3Error;
    if (!arrays_ok(c, "fmi3SetFloat64", valueReferences, nValueReferences, values, nValues)) return fmi3Error;
    for (i = 0; i < nValueReferences; i++) {
        if (valueReferences[i] == VR_TIME) {
            log_message(c, fmi3Error, LOG_ERROR, "fmi3SetFloat64: time is the independent variable and cannot be set");
            return fail(c);
        }
        if (valueReferences[i] >= VR_REAL_COUNT) {
            return bad_reference(c, "fmi3SetFloat64", valueReferences[i], "Float64");
        }
        if (real_not_settable(&c->state, valueReferences[i]) != NULL) {
            log_message(c, fmi3Error, LOG_ERROR, "fmi3SetFloat64: %s %s", REAL_NAMES[valueReferences[i]],
                        real_not_settable(&c->state, valueReferences[i]));
            return fail(c);
        }
    }
    for (i = 0; i < nValueReferences; i++) *real_slot(&c->state, valueReferences[i]) = values[i];
    return fmi3OK;
}

fmi3Status fmi3GetInt32(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences,
                        fmi3Int32 values[], size_t nValues) {
    size_t i;
    INSTANCE_OR_ERROR(c, instance);
    if (!allowed(c, "fmi3GetInt32", PHASE_GETTABLE)) return fmi3Error;
    if (!arrays_ok(c, "fmi3GetInt32", valueReferences, nValueReferences, values, nValues)) return fmi3Error;
    for (i = 0; i < nValueReferences; i++) {
        if (valueReferences[i] != VR_STATUS) return bad_reference(c, "fmi3GetInt32", valueReferences[i], "Int32");
    }
    for (i = 0; i < nValueReferences; i++) values[i] = c->state.status;
    return fmi3OK;
}

fmi3Status fmi3SetInt32(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences,
                        const fmi3Int32 values[], size_t nValues) {
    INSTANCE_OR_ERROR(c, instance);
    if (!allowed(c, "fmi3SetInt32", PHASE_SETTABLE)) return fmi3Error;
    if (!arrays_ok(c, "fmi3SetInt32", valueReferences, nValueReferences, values, nValues)) return fmi3Error;
    if (nValueReferences > 0) {
        if (valueReferences[0] == VR_STATUS) {
            log_message(c, fmi3Error, LOG_ERROR, "fmi3SetInt32: status is an output and cannot be set");
            return fail(c);
        }
        return bad_reference(c, "fmi3SetInt32", valueReferences[0], "Int32");
    }
    return fmi3OK;
}

/* The other variable types: this FMU has none, so only empty calls succeed. */
#define NO_VARIABLES_OF_TYPE(function, type, ValueType, qualifier)                                                \
    fmi3Status function(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, \
                        qualifier ValueType values[], size_t nValues) {                                           \
        INSTANCE_OR_ERROR(c, instance);                                                                           \
        if (!arrays_ok(c, #function, valueReferences, nValueReferences, values, nValues)) return fmi3Error;       \
        if (nValueReferences > 0) return bad_reference(c, #function, valueReferences[0], type);                   \
        return fmi3OK;                                                                                            \
    }
NO_VARIABLES_OF_TYPE(fmi3GetFloat32, "Float32", fmi3Float32, )
NO_VARIABLES_OF_TYPE(fmi3GetInt8, "Int8", fmi3Int8, )
NO_VARIABLES_OF_TYPE(fmi3GetUInt8, "UInt8", fmi3UInt8, )
NO_VARIABLES_OF_TYPE(fmi3GetInt16, "Int16", fmi3Int16, )
NO_VARIABLES_OF_TYPE(fmi3GetUInt16, "UInt16", fmi3UInt16, )
NO_VARIABLES_OF_TYPE(fmi3GetUInt32, "UInt32", fmi3UInt32, )
NO_VARIABLES_OF_TYPE(fmi3GetInt64, "Int64", fmi3Int64, )
NO_VARIABLES_OF_TYPE(fmi3GetUInt64, "UInt64", fmi3UInt64, )
NO_VARIABLES_OF_TYPE(fmi3GetBoolean, "Boolean", fmi3Boolean, )
NO_VARIABLES_OF_TYPE(fmi3GetString, "String", fmi3String, )
NO_VARIABLES_OF_TYPE(fmi3SetFloat32, "Float32", fmi3Float32, const)
NO_VARIABLES_OF_TYPE(fmi3SetInt8, "Int8", fmi3Int8, const)
NO_VARIABLES_OF_TYPE(fmi3SetUInt8, "UInt8", fmi3UInt8, const)
NO_VARIABLES_OF_TYPE(fmi3SetInt16, "Int16", fmi3Int16, const)
NO_VARIABLES_OF_TYPE(fmi3SetUInt16, "UInt16", fmi3UInt16, const)
NO_VARIABLES_OF_TYPE(fmi3SetUInt32, "UInt32", fmi3UInt32, const)
NO_VARIABLES_OF_TYPE(fmi3SetInt64, "Int64", fmi3Int64, const)
NO_VARIABLES_OF_TYPE(fmi3SetUInt64, "UInt64", fmi3UInt64, const)
NO_VARIABLES_OF_TYPE(fmi3SetBoolean, "Boolean", fmi3Boolean, const)
NO_VARIABLES_OF_TYPE(fmi3SetString, "String", fmi3String, const)

/* ---- FMU state ---- */

static SavedState *saved_state(Instance *c, const char *function, fmi3FMUState FMUState) {
    SavedState *saved = (SavedState *)FMUState;
    if (saved == NULL || saved->magic != STATE_MAGIC) {
        log_message(c, fmi3Error, LOG_ERROR, "%s: not an FMU state of this FMU (NULL or freed)", function);
        (void)fail(c);
        return NULL;
    }
    return saved;
}

/* The FMU state that *FMUState names, or a new one stored there; NULL after logging. */
static SavedState *state_to_write(Instance *c, const char *function, fmi3FMUState *FMUState) {
    SavedState *saved;
    if (FMUState == NULL) {
        log_message(c, fmi3Error, LOG_ERROR, "%s: NULL FMUState pointer", function);
        (void)fail(c);
        return NULL;
    }
    if (*FMUState != NULL) return saved_state(c, function, *FMUState);
    saved = (SavedState *)calloc(1, sizeof(SavedState));
    if (saved == NULL) {
        log_message(c, fmi3Error, LOG_ERROR, "%s: out of memory", function);
        (void)fail(c);
        return NULL;
    }
    saved->magic = STATE_MAGIC;
    *FMUState = saved;
    return saved;
}

fmi3Status fmi3GetFMUState(fmi3Instance instance, fmi3FMUState *FMUState) {
    SavedState *saved;
    INSTANCE_OR_ERROR(c, instance);
    saved = state_to_write(c, "fmi3GetFMUState", FMUState);
    if (saved == NULL) return fmi3Error;
    saved->state = c->state;
    return fmi3OK;
}

fmi3Status fmi3SetFMUState(fmi3Instance instance, fmi3FMUState FMUState) {
    SavedState *saved;
    INSTANCE_OR_ERROR(c, instance);
    saved = saved_state(c, "fmi3SetFMUState", FMUState);
    if (saved == NULL) return fmi3Error;
    c->state = saved->state;
    return fmi3OK;
}

fmi3Status fmi3FreeFMUState(fmi3Instance instance, fmi3FMUState *FMUState) {
    SavedState *saved;
    INSTANCE_OR_ERROR(c, instance);
    if (FMUState == NULL) {
        log_message(c, fmi3Error, LOG_ERROR, "fmi3FreeFMUState: NULL FMUState pointer");
        return fail(c);
    }
    if (*FMUState == NULL) return fmi3OK;
    saved = saved_state(c, "fmi3FreeFMUState", *FMUState);
    if (saved == NULL) return fmi3Error;
    saved->magic = 0;
    free(saved);
    *FMUState = NULL;
    return fmi3OK;
}

fmi3Status fmi3SerializedFMUStateSize(fmi3Instance instance, fmi3FMUState FMUState, size_t *size) {
    INSTANCE_OR_ERROR(c, instance);
    if (saved_state(c, "fmi3SerializedFMUStateSize", FMUState) == NULL) return fmi3Error;
    if (size == NULL) {
        log_message(c, fmi3Error, LOG_ERROR, "fmi3SerializedFMUStateSize: NULL size pointer");
        return fail(c);
    }
    *size = SERIALIZED_SIZE;
    return fmi3OK;
}

fmi3Status fmi3SerializeFMUState(fmi3Instance instance, fmi3FMUState FMUState, fmi3Byte serializedState[],
                                 size_t size) {
    SavedState *saved;
    INSTANCE_OR_ERROR(c, instance);
    saved = saved_state(c, "fmi3SerializeFMUState", FMUState);
    if (saved == NULL) return fmi3Error;
    if (serializedState == NULL || size != SERIALIZED_SIZE) {
        log_message(c, fmi3Error, LOG_ERROR, "fmi3SerializeFMUState: a buffer of %lu bytes is needed, got %lu",
                    (unsigned long)SERIALIZED_SIZE, (unsigned long)size);
        return fail(c);
    }
    serialize_state(&saved->state, 3, serializedState);
    return fmi3OK;
}

fmi3Status fmi3DeserializeFMUState(fmi3Instance instance, const fmi3Byte serializedState[], size_t size,
                                   fmi3FMUState *FMUState) {
    FmuState state;
    SavedState *saved;
    INSTANCE_OR_ERROR(c, instance);
    if (!deserialize_state(serializedState, size, 3, &state)) {
        log_message(c, fmi3Error, LOG_ERROR,
                    "fmi3DeserializeFMUState: %lu bytes that are not a serialized state of this FMU (sunsafepoint %s, "
                    "%lu bytes)",
                    (unsigned long)size, SUNSAFEPOINT_VERSION_STRING, (unsigned long)SERIALIZED_SIZE);
        return fail(c);
    }
    saved = state_to_write(c, "fmi3DeserializeFMUState", FMUState);
    if (saved == NULL) return fmi3Error;
    saved->state = state;
    return fmi3OK;
}

/* ---- Co-Simulation ---- */

fmi3Status fmi3DoStep(fmi3Instance instance, fmi3Float64 currentCommunicationPoint,
                      fmi3Float64 communicationStepSize, fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                      fmi3Boolean *eventHandlingNeeded, fmi3Boolean *terminateSimulation, fmi3Boolean *earlyReturn,
                      fmi3Float64 *lastSuccessfulTime) {
    INSTANCE_OR_ERROR(c, instance);
    (void)noSetFMUStatePriorToCurrentPoint;
    if (!allowed(c, "fmi3DoStep", PHASE_STEP_COMPLETE)) return fmi3Error;
    if (eventHandlingNeeded == NULL || terminateSimulation == NULL || earlyReturn == NULL ||
        lastSuccessfulTime == NULL) {
        log_message(c, fmi3Error, LOG_ERROR, "fmi3DoStep: NULL output argument");
        return fail(c);
    }
    if (!step_ok(&c->state, currentCommunicationPoint, communicationStepSize)) {
        log_message(c, fmi3Error, LOG_ERROR,
                    "fmi3DoStep: expected a step from t = %.17g of finite size > 0%s, got t = %.17g, size %.17g",
                    c->state.time, c->state.stopTimeDefined ? " up to the stop time" : "", currentCommunicationPoint,
                    communicationStepSize);
        return fail(c);
    }
    *eventHandlingNeeded = fmi3False;
    *terminateSimulation = fmi3False;
    *earlyReturn = fmi3False;
    if (fmu_step(&c->state, currentCommunicationPoint, communicationStepSize) != SUNSAFEPOINT_STATUS_OK) {
        log_message(c, fmi3Warning, LOG_WARNING, "fmi3DoStep at t = %.17g: SunSafePoint_updateNav returned %s (%d)",
                    currentCommunicationPoint, SunSafePoint_statusName(c->state.status), (int)c->state.status);
        *lastSuccessfulTime = c->state.time;
        return fmi3Warning;
    }
    *lastSuccessfulTime = c->state.time;
    return fmi3OK;
}

/* ---- what this FMU does not provide: fmi3Error and a log message ---- */

#if defined(__GNUC__)
#pragma GCC diagnostic ignored "-Wunused-parameter"
#endif

fmi3Instance fmi3InstantiateModelExchange(fmi3String instanceName, fmi3String instantiationToken,
                                          fmi3String resourcePath, fmi3Boolean visible, fmi3Boolean loggingOn,
                                          fmi3InstanceEnvironment instanceEnvironment,
                                          fmi3LogMessageCallback logMessage) {
    if (logMessage != NULL) {
        logMessage(instanceEnvironment, fmi3Error, "logStatusError",
                   "fmi3InstantiateModelExchange: this FMU supports Co-Simulation only");
    }
    return NULL;
}

fmi3Instance fmi3InstantiateScheduledExecution(fmi3String instanceName, fmi3String instantiationToken,
                                               fmi3String resourcePath, fmi3Boolean visible, fmi3Boolean loggingOn,
                                               fmi3InstanceEnvironment instanceEnvironment,
                                               fmi3LogMessageCallback logMessage, fmi3ClockUpdateCallback clockUpdate,
                                               fmi3LockPreemptionCallback lockPreemption,
                                               fmi3UnlockPreemptionCallback unlockPreemption) {
    if (logMessage != NULL) {
        logMessage(instanceEnvironment, fmi3Error, "logStatusError",
                   "fmi3InstantiateScheduledExecution: this FMU supports Co-Simulation only");
    }
    return NULL;
}

#define NO_CLOCKS "this FMU has no clocks"
#define CS_ONLY "this FMU supports Co-Simulation only"

fmi3Status fmi3GetBinary(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                         size_t nValueReferences, size_t valueSizes[], fmi3Binary values[], size_t nValues) {
    return unsupported(instance, "fmi3GetBinary", "this FMU has no Binary variables");
}
fmi3Status fmi3SetBinary(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                         size_t nValueReferences, const size_t valueSizes[], const fmi3Binary values[],
                         size_t nValues) {
    return unsupported(instance, "fmi3SetBinary", "this FMU has no Binary variables");
}
fmi3Status fmi3GetClock(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                        size_t nValueReferences, fmi3Clock values[]) {
    return unsupported(instance, "fmi3GetClock", NO_CLOCKS);
}
fmi3Status fmi3SetClock(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                        size_t nValueReferences, const fmi3Clock values[]) {
    return unsupported(instance, "fmi3SetClock", NO_CLOCKS);
}
fmi3Status fmi3GetNumberOfVariableDependencies(fmi3Instance instance, fmi3ValueReference valueReference,
                                               size_t *nDependencies) {
    return unsupported(instance, "fmi3GetNumberOfVariableDependencies", "see ModelStructure: no output depends on "
                                                                        "an input at the same communication point");
}
fmi3Status fmi3GetVariableDependencies(fmi3Instance instance, fmi3ValueReference dependent,
                                       size_t elementIndicesOfDependent[], fmi3ValueReference independents[],
                                       size_t elementIndicesOfIndependents[], fmi3DependencyKind dependencyKinds[],
                                       size_t nDependencies) {
    return unsupported(instance, "fmi3GetVariableDependencies", "see ModelStructure");
}
fmi3Status fmi3GetDirectionalDerivative(fmi3Instance instance, const fmi3ValueReference unknowns[],
                                        size_t nUnknowns, const fmi3ValueReference knowns[], size_t nKnowns,
                                        const fmi3Float64 seed[], size_t nSeed, fmi3Float64 sensitivity[],
                                        size_t nSensitivity) {
    return unsupported(instance, "fmi3GetDirectionalDerivative", "providesDirectionalDerivatives=\"false\"");
}
fmi3Status fmi3GetAdjointDerivative(fmi3Instance instance, const fmi3ValueReference unknowns[], size_t nUnknowns,
                                    const fmi3ValueReference knowns[], size_t nKnowns, const fmi3Float64 seed[],
                                    size_t nSeed, fmi3Float64 sensitivity[], size_t nSensitivity) {
    return unsupported(instance, "fmi3GetAdjointDerivative", "providesAdjointDerivatives=\"false\"");
}
fmi3Status fmi3EnterConfigurationMode(fmi3Instance instance) {
    return unsupported(instance, "fmi3EnterConfigurationMode", "this FMU has no structural parameters");
}
fmi3Status fmi3ExitConfigurationMode(fmi3Instance instance) {
    return unsupported(instance, "fmi3ExitConfigurationMode", "this FMU has no structural parameters");
}
fmi3Status fmi3GetIntervalDecimal(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                  size_t nValueReferences, fmi3Float64 intervals[],
                                  fmi3IntervalQualifier qualifiers[]) {
    return unsupported(instance, "fmi3GetIntervalDecimal", NO_CLOCKS);
}
fmi3Status fmi3GetIntervalFraction(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                   size_t nValueReferences, fmi3UInt64 counters[], fmi3UInt64 resolutions[],
                                   fmi3IntervalQualifier qualifiers[]) {
    return unsupported(instance, "fmi3GetIntervalFraction", NO_CLOCKS);
}
fmi3Status fmi3GetShiftDecimal(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                               size_t nValueReferences, fmi3Float64 shifts[]) {
    return unsupported(instance, "fmi3GetShiftDecimal", NO_CLOCKS);
}
fmi3Status fmi3GetShiftFraction(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                size_t nValueReferences, fmi3UInt64 counters[], fmi3UInt64 resolutions[]) {
    return unsupported(instance, "fmi3GetShiftFraction", NO_CLOCKS);
}
fmi3Status fmi3SetIntervalDecimal(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                  size_t nValueReferences, const fmi3Float64 intervals[]) {
    return unsupported(instance, "fmi3SetIntervalDecimal", NO_CLOCKS);
}
fmi3Status fmi3SetIntervalFraction(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                   size_t nValueReferences, const fmi3UInt64 counters[],
                                   const fmi3UInt64 resolutions[]) {
    return unsupported(instance, "fmi3SetIntervalFraction", NO_CLOCKS);
}
fmi3Status fmi3SetShiftDecimal(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                               size_t nValueReferences, const fmi3Float64 shifts[]) {
    return unsupported(instance, "fmi3SetShiftDecimal", NO_CLOCKS);
}
fmi3Status fmi3SetShiftFraction(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                size_t nValueReferences, const fmi3UInt64 counters[],
                                const fmi3UInt64 resolutions[]) {
    return unsupported(instance, "fmi3SetShiftFraction", NO_CLOCKS);
}
fmi3Status fmi3EvaluateDiscreteStates(fmi3Instance instance) {
    return unsupported(instance, "fmi3EvaluateDiscreteStates", "providesEvaluateDiscreteStates=\"false\"");
}
fmi3Status fmi3UpdateDiscreteStates(fmi3Instance instance, fmi3Boolean *discreteStatesNeedUpdate,
                                    fmi3Boolean *terminateSimulation, fmi3Boolean *nominalsOfContinuousStatesChanged,
                                    fmi3Boolean *valuesOfContinuousStatesChanged, fmi3Boolean *nextEventTimeDefined,
                                    fmi3Float64 *nextEventTime) {
    return unsupported(instance, "fmi3UpdateDiscreteStates", "hasEventMode=\"false\"");
}
fmi3Status fmi3EnterContinuousTimeMode(fmi3Instance instance) {
    return unsupported(instance, "fmi3EnterContinuousTimeMode", CS_ONLY);
}
fmi3Status fmi3CompletedIntegratorStep(fmi3Instance instance, fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi3Boolean *enterEventMode, fmi3Boolean *terminateSimulation) {
    return unsupported(instance, "fmi3CompletedIntegratorStep", CS_ONLY);
}
fmi3Status fmi3SetTime(fmi3Instance instance, fmi3Float64 time) {
    return unsupported(instance, "fmi3SetTime", CS_ONLY);
}
fmi3Status fmi3SetContinuousStates(fmi3Instance instance, const fmi3Float64 continuousStates[],
                                   size_t nContinuousStates) {
    return unsupported(instance, "fmi3SetContinuousStates", CS_ONLY);
}
fmi3Status fmi3GetContinuousStateDerivatives(fmi3Instance instance, fmi3Float64 derivatives[],
                                             size_t nContinuousStates) {
    return unsupported(instance, "fmi3GetContinuousStateDerivatives", CS_ONLY);
}
fmi3Status fmi3GetEventIndicators(fmi3Instance instance, fmi3Float64 eventIndicators[], size_t nEventIndicators) {
    return unsupported(instance, "fmi3GetEventIndicators", CS_ONLY);
}
fmi3Status fmi3GetContinuousStates(fmi3Instance instance, fmi3Float64 continuousStates[],
                                   size_t nContinuousStates) {
    return unsupported(instance, "fmi3GetContinuousStates", CS_ONLY);
}
fmi3Status fmi3GetNominalsOfContinuousStates(fmi3Instance instance, fmi3Float64 nominals[],
                                             size_t nContinuousStates) {
    return unsupported(instance, "fmi3GetNominalsOfContinuousStates", CS_ONLY);
}
fmi3Status fmi3GetNumberOfEventIndicators(fmi3Instance instance, size_t *nEventIndicators) {
    return unsupported(instance, "fmi3GetNumberOfEventIndicators", CS_ONLY);
}
fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance instance, size_t *nContinuousStates) {
    return unsupported(instance, "fmi3GetNumberOfContinuousStates", CS_ONLY);
}
fmi3Status fmi3EnterStepMode(fmi3Instance instance) {
    return unsupported(instance, "fmi3EnterStepMode", "hasEventMode=\"false\": initialization leads to step mode");
}
fmi3Status fmi3GetOutputDerivatives(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                    size_t nValueReferences, const fmi3Int32 orders[], fmi3Float64 values[],
                                    size_t nValues) {
    return unsupported(instance, "fmi3GetOutputDerivatives", "maxOutputDerivativeOrder=\"0\"");
}
fmi3Status fmi3ActivateModelPartition(fmi3Instance instance, fmi3ValueReference clockReference,
                                      fmi3Float64 activationTime) {
    return unsupported(instance, "fmi3ActivateModelPartition", CS_ONLY);
}
