/* FMI 2.0 Co-Simulation interface of the sunsafepoint library (fmu/, docs/fmi.md): the
 * standard's functions and state machine over the instance core (sunsafepoint_fmu_core.h).
 *
 * Memory comes only from the environment's allocateMemory/freeMemory; there is no global
 * state, so any number of instances may live in one process. Every refused call returns
 * fmi2Error and says why through the logger. A NULL component is refused; a freed one is
 * the caller's error, which the standard does not ask an FMU to detect. */
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "fmi2Functions.h"
#include "sunsafepoint_fmu_core.h"

#ifndef SUNSAFEPOINT_FMU_GUID
#error "SUNSAFEPOINT_FMU_GUID must be defined by the build (fmu/CMakeLists.txt)"
#endif

/* fmi2Status and the core's statuses are the same numbers. */
typedef char status_numbers_agree[(fmi2OK == (int)FMU_OK && fmi2Warning == (int)FMU_WARNING &&
                                   fmi2Discard == (int)FMU_DISCARD && fmi2Error == (int)FMU_ERROR)
                                      ? 1
                                      : -1];

typedef struct {
    FmuInstance core;
    fmi2CallbackFunctions functions;
} Component;

/* The message goes to the logger with its '%' doubled, so that loggers that format it and
 * loggers that print it as it is both show it: twice its size holds it whole. */
static void emit(const FmuInstance *core, FmuStatus status, const char *category, const char *message) {
    const Component *c = (const Component *)core;
    char escaped[2 * FMU_MESSAGE_SIZE];
    size_t i, j = 0;
    if (c->functions.logger == NULL) return;
    for (i = 0; message[i] != '\0'; i++) {
        if (message[i] == '%') escaped[j++] = '%';
        escaped[j++] = message[i];
    }
    escaped[j] = '\0';
    c->functions.logger(c->functions.componentEnvironment, core->name, (fmi2Status)status, category, escaped);
}

/* Checks that `function` may be called in the instance's current state. */
static int allowed(FmuInstance *c, const char *function, int phases) {
    if ((c->state.phase & phases) != 0) return 1;
    fmu_log(c, FMU_ERROR, LOG_ERROR, "%s must not be called in state %s", function, fmu_phase_name(c));
    (void)fmu_fail(c);
    return 0;
}

#define CORE_OR_ERROR(c, instance)                 \
    FmuInstance *c = (FmuInstance *)(instance);    \
    if (c == NULL) return fmi2Error

/* ---- common functions ---- */

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }

const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Status fmi2SetDebugLogging(fmi2Component instance, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[]) {
    CORE_OR_ERROR(c, instance);
    return (fmi2Status)fmu_set_debug_logging(c, "fmi2SetDebugLogging", loggingOn, nCategories, categories);
}

/* A refusal of fmi2Instantiate, through the logger if there is one. */
static fmi2Component refuse(const fmi2CallbackFunctions *functions, fmi2String instanceName, const char *why) {
    char text[160];
    if (functions->logger != NULL) {
        (void)snprintf(text, sizeof text, "fmi2Instantiate: %s", why);
        functions->logger(functions->componentEnvironment, instanceName, fmi2Error, "logStatusError", text);
    }
    return NULL;
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation, const fmi2CallbackFunctions *functions,
                              fmi2Boolean visible, fmi2Boolean loggingOn) {
    Component standard; /* the fields of this standard, for the core to copy */
    (void)fmuResourceLocation;
    (void)visible;
    if (functions == NULL || functions->allocateMemory == NULL || functions->freeMemory == NULL) return NULL;
    if (instanceName == NULL || instanceName[0] == '\0') {
        return refuse(functions, "?", "the instance name must not be empty");
    }
    if (fmuType != fmi2CoSimulation) return refuse(functions, instanceName, "this FMU supports Co-Simulation only");
    if (fmuGUID == NULL || strcmp(fmuGUID, SUNSAFEPOINT_FMU_GUID) != 0) {
        return refuse(functions, instanceName, "the GUID is not that of this FMU's modelDescription.xml");
    }
    memset(&standard, 0, sizeof standard);
    standard.functions = *functions;
    return fmu_instantiate(&standard.core, sizeof standard, "fmi2Instantiate", instanceName, 2,
                           functions->allocateMemory, functions->freeMemory, emit, loggingOn);
}

void fmi2FreeInstance(fmi2Component instance) {
    if (instance != NULL) fmu_free((FmuInstance *)instance);
}

fmi2Status fmi2SetupExperiment(fmi2Component instance, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
    CORE_OR_ERROR(c, instance);
    (void)toleranceDefined;
    (void)tolerance;
    if (!allowed(c, "fmi2SetupExperiment", PHASE_INSTANTIATED)) return fmi2Error;
    return (fmi2Status)fmu_set_experiment(c, "fmi2SetupExperiment", startTime, stopTimeDefined, stopTime);
}

fmi2Status fmi2EnterInitializationMode(fmi2Component instance) {
    CORE_OR_ERROR(c, instance);
    if (!allowed(c, "fmi2EnterInitializationMode", PHASE_INSTANTIATED)) return fmi2Error;
    c->state.phase = PHASE_INITIALIZATION;
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component instance) {
    CORE_OR_ERROR(c, instance);
    if (!allowed(c, "fmi2ExitInitializationMode", PHASE_INITIALIZATION)) return fmi2Error;
    return (fmi2Status)fmu_exit_initialization(c, "fmi2ExitInitializationMode");
}

fmi2Status fmi2Terminate(fmi2Component instance) {
    CORE_OR_ERROR(c, instance);
    if (!allowed(c, "fmi2Terminate", PHASE_STEP_COMPLETE)) return fmi2Error;
    c->state.phase = PHASE_TERMINATED;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component instance) {
    CORE_OR_ERROR(c, instance);
    fmu_reset(c);
    return fmi2OK;
}

/* ---- getting and setting values ---- */

fmi2Status fmi2GetReal(fmi2Component instance, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[]) {
    CORE_OR_ERROR(c, instance);
    if (!allowed(c, "fmi2GetReal", PHASE_GETTABLE)) return fmi2Error;
    return (fmi2Status)fmu_get_reals(c, "fmi2GetReal", vr, nvr, value, nvr);
}

fmi2Status fmi2GetInteger(fmi2Component instance, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[]) {
    CORE_OR_ERROR(c, instance);
    if (!allowed(c, "fmi2GetInteger", PHASE_GETTABLE)) return fmi2Error;
    return (fmi2Status)fmu_get_integers(c, "fmi2GetInteger", vr, nvr, value, nvr);
}

fmi2Status fmi2GetBoolean(fmi2Component instance, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[]) {
    CORE_OR_ERROR(c, instance);
    if (!allowed(c, "fmi2GetBoolean", PHASE_GETTABLE)) return fmi2Error;
    if (!fmu_arrays_ok(c, "fmi2GetBoolean", vr, nvr, value, nvr)) return fmi2Error;
    return (fmi2Status)fmu_no_variables(c, "fmi2GetBoolean", vr, nvr, "Boolean");
}

fmi2Status fmi2GetString(fmi2Component instance, const fmi2ValueReference vr[], size_t nvr, fmi2String value[]) {
    CORE_OR_ERROR(c, instance);
    if (!allowed(c, "fmi2GetString", PHASE_GETTABLE)) return fmi2Error;
    if (!fmu_arrays_ok(c, "fmi2GetString", vr, nvr, value, nvr)) return fmi2Error;
    return (fmi2Status)fmu_no_variables(c, "fmi2GetString", vr, nvr, "String");
}

fmi2Status fmi2SetReal(fmi2Component instance, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[]) {
    CORE_OR_ERROR(c, instance);
    if (!allowed(c, "fmi2SetReal", PHASE_SETTABLE)) return fmi2Error;
    return (fmi2Status)fmu_set_reals(c, "fmi2SetReal", vr, nvr, value, nvr);
}

fmi2Status fmi2SetInteger(fmi2Component instance, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Integer value[]) {
    CORE_OR_ERROR(c, instance);
    if (!allowed(c, "fmi2SetInteger", PHASE_SETTABLE)) return fmi2Error;
    return (fmi2Status)fmu_set_integers(c, "fmi2SetInteger", vr, nvr, value, nvr);
}

fmi2Status fmi2SetBoolean(fmi2Component instance, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Boolean value[]) {
    CORE_OR_ERROR(c, instance);
    if (!allowed(c, "fmi2SetBoolean", PHASE_SETTABLE)) return fmi2Error;
    if (!fmu_arrays_ok(c, "fmi2SetBoolean", vr, nvr, value, nvr)) return fmi2Error;
    return (fmi2Status)fmu_no_variables(c, "fmi2SetBoolean", vr, nvr, "Boolean");
}

fmi2Status fmi2SetString(fmi2Component instance, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[]) {
    CORE_OR_ERROR(c, instance);
    if (!allowed(c, "fmi2SetString", PHASE_SETTABLE)) return fmi2Error;
    if (!fmu_arrays_ok(c, "fmi2SetString", vr, nvr, value, nvr)) return fmi2Error;
    return (fmi2Status)fmu_no_variables(c, "fmi2SetString", vr, nvr, "String");
}

/* ---- FMU state: allowed in every state ---- */

fmi2Status fmi2GetFMUstate(fmi2Component instance, fmi2FMUstate *FMUstate) {
    CORE_OR_ERROR(c, instance);
    return (fmi2Status)fmu_get_state(c, "fmi2GetFMUstate", FMUstate);
}

fmi2Status fmi2SetFMUstate(fmi2Component instance, fmi2FMUstate FMUstate) {
    CORE_OR_ERROR(c, instance);
    return (fmi2Status)fmu_set_state(c, "fmi2SetFMUstate", FMUstate);
}

fmi2Status fmi2FreeFMUstate(fmi2Component instance, fmi2FMUstate *FMUstate) {
    CORE_OR_ERROR(c, instance);
    return (fmi2Status)fmu_free_state(c, "fmi2FreeFMUstate", FMUstate);
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component instance, fmi2FMUstate FMUstate, size_t *size) {
    CORE_OR_ERROR(c, instance);
    return (fmi2Status)fmu_serialized_size(c, "fmi2SerializedFMUstateSize", FMUstate, size);
}

fmi2Status fmi2SerializeFMUstate(fmi2Component instance, fmi2FMUstate FMUstate, fmi2Byte serializedState[],
                                 size_t size) {
    CORE_OR_ERROR(c, instance);
    return (fmi2Status)fmu_serialize(c, "fmi2SerializeFMUstate", FMUstate, (unsigned char *)serializedState, size);
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component instance, const fmi2Byte serializedState[], size_t size,
                                   fmi2FMUstate *FMUstate) {
    CORE_OR_ERROR(c, instance);
    return (fmi2Status)fmu_deserialize(c, "fmi2DeSerializeFMUstate", (const unsigned char *)serializedState, size,
                                       FMUstate);
}

/* ---- what this FMU does not provide: fmi2OK for an empty call, else fmi2Error ---- */

fmi2Status fmi2GetDirectionalDerivative(fmi2Component instance, const fmi2ValueReference vUnknown_ref[],
                                        size_t nUnknown, const fmi2ValueReference vKnown_ref[], size_t nKnown,
                                        const fmi2Real dvKnown[], fmi2Real dvUnknown[]) {
    CORE_OR_ERROR(c, instance);
    (void)vUnknown_ref;
    (void)vKnown_ref;
    (void)dvKnown;
    (void)dvUnknown;
    return (fmi2Status)fmu_not_provided(c, "fmi2GetDirectionalDerivative", nUnknown * nKnown,
                                        "providesDirectionalDerivative=\"false\"");
}

fmi2Status fmi2SetRealInputDerivatives(fmi2Component instance, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[]) {
    CORE_OR_ERROR(c, instance);
    (void)vr;
    (void)order;
    (void)value;
    return (fmi2Status)fmu_not_provided(c, "fmi2SetRealInputDerivatives", nvr, "canInterpolateInputs=\"false\"");
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component instance, const fmi2ValueReference vr[], size_t nvr,
                                        const fmi2Integer order[], fmi2Real value[]) {
    CORE_OR_ERROR(c, instance);
    (void)vr;
    (void)order;
    (void)value;
    return (fmi2Status)fmu_not_provided(c, "fmi2GetRealOutputDerivatives", nvr, "maxOutputDerivativeOrder=\"0\"");
}

/* ---- Co-Simulation ---- */

fmi2Status fmi2DoStep(fmi2Component instance, fmi2Real currentCommunicationPoint, fmi2Real communicationStepSize,
                      fmi2Boolean noSetFMUStatePriorToCurrentPoint) {
    CORE_OR_ERROR(c, instance);
    (void)noSetFMUStatePriorToCurrentPoint;
    if (!allowed(c, "fmi2DoStep", PHASE_STEP_COMPLETE)) return fmi2Error;
    return (fmi2Status)fmu_do_step(c, "fmi2DoStep", currentCommunicationPoint, communicationStepSize);
}

fmi2Status fmi2CancelStep(fmi2Component instance) {
    CORE_OR_ERROR(c, instance);
    return (fmi2Status)fmu_refuse(c, "fmi2CancelStep", "fmi2DoStep never returns fmi2Pending");
}

/* The status queries: fmi2Discard where the standard says "not available" (nothing is
 * asynchronous here), fmi2Error only for a bad instance or pointer. */
static int status_query_ok(FmuInstance *c, const char *function, const void *value) {
    if (value == NULL) {
        fmu_log(c, FMU_ERROR, LOG_ERROR, "%s: NULL value pointer", function);
        (void)fmu_fail(c);
        return 0;
    }
    return allowed(c, function, PHASE_GETTABLE);
}

fmi2Status fmi2GetStatus(fmi2Component instance, const fmi2StatusKind s, fmi2Status *value) {
    CORE_OR_ERROR(c, instance);
    (void)s;
    if (!status_query_ok(c, "fmi2GetStatus", value)) return fmi2Error;
    return fmi2Discard; /* fmi2DoStep never returns fmi2Pending */
}

fmi2Status fmi2GetRealStatus(fmi2Component instance, const fmi2StatusKind s, fmi2Real *value) {
    CORE_OR_ERROR(c, instance);
    if (!status_query_ok(c, "fmi2GetRealStatus", value)) return fmi2Error;
    if (s != fmi2LastSuccessfulTime) return fmi2Discard;
    *value = fmu_time(c);
    return fmi2OK;
}

fmi2Status fmi2GetIntegerStatus(fmi2Component instance, const fmi2StatusKind s, fmi2Integer *value) {
    CORE_OR_ERROR(c, instance);
    (void)s;
    if (!status_query_ok(c, "fmi2GetIntegerStatus", value)) return fmi2Error;
    return fmi2Discard; /* no integer status is defined */
}

fmi2Status fmi2GetBooleanStatus(fmi2Component instance, const fmi2StatusKind s, fmi2Boolean *value) {
    CORE_OR_ERROR(c, instance);
    if (!status_query_ok(c, "fmi2GetBooleanStatus", value)) return fmi2Error;
    if (s != fmi2Terminated) return fmi2Discard;
    *value = fmi2False; /* the FMU never asks to end the simulation */
    return fmi2OK;
}

fmi2Status fmi2GetStringStatus(fmi2Component instance, const fmi2StatusKind s, fmi2String *value) {
    CORE_OR_ERROR(c, instance);
    (void)s;
    if (!status_query_ok(c, "fmi2GetStringStatus", value)) return fmi2Error;
    return fmi2Discard; /* fmi2PendingStatus: nothing is ever pending */
}
