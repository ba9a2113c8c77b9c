/* FMI 3.0 Co-Simulation interface of the sunsafepoint library (fmu/, docs/fmi.md): the
 * standard's functions and state machine over the instance core (sunsafepoint_fmu_core.h),
 * which the FMI 2.0 interface shares. FMI 3.0 has no memory callbacks, so instances and FMU
 * states come from the C library's calloc and go back through free; there is no global
 * state. A NULL instance is refused; a freed one is the caller's error, which the standard
 * does not ask an FMU to detect.
 *
 * The FMU has no event mode (hasEventMode="false"): leaving initialization mode goes
 * straight to step mode. The functions of Model Exchange, Scheduled Execution, clocks, other
 * variable types and derivatives are exported, as the standard asks: those with arrays
 * succeed when the arrays are empty, and every other call refuses with fmi3Error and a log
 * message. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi3Functions.h"
#include "sunsafepoint_fmu_core.h"

#ifndef SUNSAFEPOINT_FMU_GUID
#error "SUNSAFEPOINT_FMU_GUID must be defined by the build (fmu/CMakeLists.txt)"
#endif

/* fmi3Status and the core's statuses are the same numbers. */
typedef char status_numbers_agree[(fmi3OK == (int)FMU_OK && fmi3Warning == (int)FMU_WARNING &&
                                   fmi3Discard == (int)FMU_DISCARD && fmi3Error == (int)FMU_ERROR)
                                      ? 1
                                      : -1];

typedef struct {
    FmuInstance core;
    fmi3InstanceEnvironment environment;
    fmi3LogMessageCallback logMessage;
} Instance;

/* The instance's name starts each message (FMI 3.0's callback has no argument for it). */
static void emit(const FmuInstance *core, FmuStatus status, const char *category, const char *message) {
    const Instance *c = (const Instance *)core;
    char text[600];
    if (c->logMessage == NULL) return;
    (void)snprintf(text, sizeof text, "%s: %s", core->name, message);
    c->logMessage(c->environment, (fmi3Status)status, category, text);
}

static int allowed(FmuInstance *c, const char *function, int phases) {
    if ((c->state.phase & phases) != 0) return 1;
    fmu_log(c, FMU_ERROR, LOG_ERROR, "%s must not be called in state %s", function, fmu_phase_name(c));
    (void)fmu_fail(c);
    return 0;
}

#define CORE_OR_ERROR(c, instance)              \
    FmuInstance *c = (FmuInstance *)(instance); \
    if (c == NULL) return fmi3Error

/* Refuses a call this FMU does not provide. */
static fmi3Status unsupported(fmi3Instance instance, const char *function, const char *why) {
    CORE_OR_ERROR(c, instance);
    return (fmi3Status)fmu_refuse(c, function, why);
}

/* A call this FMU does not provide: fmi3OK when it asks for nothing. */
static fmi3Status not_provided(fmi3Instance instance, const char *function, size_t count, const char *why) {
    CORE_OR_ERROR(c, instance);
    return (fmi3Status)fmu_not_provided(c, function, count, why);
}

/* A call for variables of a kind this FMU has none of: fmi3OK when it names none. */
static fmi3Status no_variables(fmi3Instance instance, const char *function, const fmi3ValueReference vr[],
                               size_t nvr, const char *kind) {
    CORE_OR_ERROR(c, instance);
    return (fmi3Status)fmu_no_variables(c, function, vr, nvr, kind);
}

/* ---- common functions ---- */

const char *fmi3GetVersion(void) { return fmi3Version; }

fmi3Status fmi3SetDebugLogging(fmi3Instance instance, fmi3Boolean loggingOn, size_t nCategories,
                               const fmi3String categories[]) {
    CORE_OR_ERROR(c, instance);
    return (fmi3Status)fmu_set_debug_logging(c, "fmi3SetDebugLogging", loggingOn, nCategories, categories);
}

/* Why fmi3InstantiateCoSimulation refuses these arguments, or NULL. */
static const char *refusal(fmi3String instanceName, fmi3String instantiationToken, fmi3Boolean eventModeUsed,
                           size_t nRequiredIntermediateVariables) {
    if (instanceName == NULL || instanceName[0] == '\0') return "the instance name must not be empty";
    if (instantiationToken == NULL || strcmp(instantiationToken, SUNSAFEPOINT_FMU_GUID) != 0) {
        return "the instantiation token is not that of this FMU's modelDescription.xml";
    }
    if (eventModeUsed) return "this FMU has no event mode (hasEventMode=\"false\")";
    if (nRequiredIntermediateVariables > 0) return "this FMU provides no intermediate updates";
    return NULL;
}

fmi3Instance fmi3InstantiateCoSimulation(fmi3String instanceName, fmi3String instantiationToken,
                                         fmi3String resourcePath, fmi3Boolean visible, fmi3Boolean loggingOn,
                                         fmi3Boolean eventModeUsed, fmi3Boolean earlyReturnAllowed,
                                         const fmi3ValueReference requiredIntermediateVariables[],
                                         size_t nRequiredIntermediateVariables,
                                         fmi3InstanceEnvironment instanceEnvironment,
                                         fmi3LogMessageCallback logMessage,
                                         fmi3IntermediateUpdateCallback intermediateUpdate) {
    Instance standard; /* the fields of this standard, for the core to copy */
    char text[160];
    const char *why = refusal(instanceName, instantiationToken, eventModeUsed, nRequiredIntermediateVariables);
    (void)resourcePath;
    (void)visible;
    (void)earlyReturnAllowed;
    (void)requiredIntermediateVariables;
    (void)intermediateUpdate;
    if (why != NULL) {
        if (logMessage != NULL) {
            (void)snprintf(text, sizeof text, "fmi3InstantiateCoSimulation: %s", why);
            logMessage(instanceEnvironment, fmi3Error, "logStatusError", text);
        }
        return NULL;
    }
    memset(&standard, 0, sizeof standard);
    standard.environment = instanceEnvironment;
    standard.logMessage = logMessage;
    return fmu_instantiate(&standard.core, sizeof standard, "fmi3InstantiateCoSimulation", instanceName, 3, calloc,
                           free, emit, loggingOn);
}

void fmi3FreeInstance(fmi3Instance instance) {
    if (instance != NULL) fmu_free((FmuInstance *)instance);
}

fmi3Status fmi3EnterInitializationMode(fmi3Instance instance, fmi3Boolean toleranceDefined, fmi3Float64 tolerance,
                                       fmi3Float64 startTime, fmi3Boolean stopTimeDefined, fmi3Float64 stopTime) {
    CORE_OR_ERROR(c, instance);
    (void)toleranceDefined;
    (void)tolerance;
    if (!allowed(c, "fmi3EnterInitializationMode", PHASE_INSTANTIATED)) return fmi3Error;
    if (fmu_set_experiment(c, "fmi3EnterInitializationMode", startTime, stopTimeDefined, stopTime) != FMU_OK) {
        return fmi3Error;
    }
    c->state.phase = PHASE_INITIALIZATION;
    return fmi3OK;
}

fmi3Status fmi3ExitInitializationMode(fmi3Instance instance) {
    CORE_OR_ERROR(c, instance);
    if (!allowed(c, "fmi3ExitInitializationMode", PHASE_INITIALIZATION)) return fmi3Error;
    return (fmi3Status)fmu_exit_initialization(c, "fmi3ExitInitializationMode");
}

fmi3Status fmi3Terminate(fmi3Instance instance) {
    CORE_OR_ERROR(c, instance);
    if (!allowed(c, "fmi3Terminate", PHASE_STEP_COMPLETE)) return fmi3Error;
    c->state.phase = PHASE_TERMINATED;
    return fmi3OK;
}

fmi3Status fmi3Reset(fmi3Instance instance) {
    CORE_OR_ERROR(c, instance);
    fmu_reset(c);
    return fmi3OK;
}

/* ---- getting and setting values ---- */

fmi3Status fmi3GetFloat64(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                          size_t nValueReferences, fmi3Float64 values[], size_t nValues) {
    CORE_OR_ERROR(c, instance);
    if (!allowed(c, "fmi3GetFloat64", PHASE_GETTABLE)) return fmi3Error;
    return (fmi3Status)fmu_get_reals(c, "fmi3GetFloat64", valueReferences, nValueReferences, values, nValues);
}

fmi3Status fmi3SetFloat64(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                          size_t nValueReferences, const fmi3Float64 values[], size_t nValues) {
    CORE_OR_ERROR(c, instance);
    if (!allowed(c, "fmi3SetFloat64", PHASE_SETTABLE)) return fmi3Error;
    return (fmi3Status)fmu_set_reals(c, "fmi3SetFloat64", valueReferences, nValueReferences, values, nValues);
}

fmi3Status fmi3GetInt32(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences,
                        fmi3Int32 values[], size_t nValues) {
    CORE_OR_ERROR(c, instance);
    if (!allowed(c, "fmi3GetInt32", PHASE_GETTABLE)) return fmi3Error;
    return (fmi3Status)fmu_get_integers(c, "fmi3GetInt32", valueReferences, nValueReferences, values, nValues);
}

fmi3Status fmi3SetInt32(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences,
                        const fmi3Int32 values[], size_t nValues) {
    CORE_OR_ERROR(c, instance);
    if (!allowed(c, "fmi3SetInt32", PHASE_SETTABLE)) return fmi3Error;
    return (fmi3Status)fmu_set_integers(c, "fmi3SetInt32", valueReferences, nValueReferences, values, nValues);
}

/* The other variable types: this FMU has none, so only empty calls succeed. */
#define NO_VARIABLES_OF_TYPE(function, kind, ValueType, qualifier)                                               \
    fmi3Status function(fmi3Instance instance, const fmi3ValueReference valueReferences[], size_t nValueReferences, \
                        qualifier ValueType values[], size_t nValues) {                                           \
        CORE_OR_ERROR(c, instance);                                                                               \
        if (!fmu_arrays_ok(c, #function, valueReferences, nValueReferences, values, nValues)) return fmi3Error;   \
        return (fmi3Status)fmu_no_variables(c, #function, valueReferences, nValueReferences, kind);               \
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

fmi3Status fmi3GetBinary(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                         size_t nValueReferences, size_t valueSizes[], fmi3Binary values[], size_t nValues) {
    CORE_OR_ERROR(c, instance);
    (void)valueSizes;
    if (!fmu_arrays_ok(c, "fmi3GetBinary", valueReferences, nValueReferences, values, nValues)) return fmi3Error;
    return (fmi3Status)fmu_no_variables(c, "fmi3GetBinary", valueReferences, nValueReferences, "Binary");
}

fmi3Status fmi3SetBinary(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                         size_t nValueReferences, const size_t valueSizes[], const fmi3Binary values[],
                         size_t nValues) {
    CORE_OR_ERROR(c, instance);
    (void)valueSizes;
    if (!fmu_arrays_ok(c, "fmi3SetBinary", valueReferences, nValueReferences, values, nValues)) return fmi3Error;
    return (fmi3Status)fmu_no_variables(c, "fmi3SetBinary", valueReferences, nValueReferences, "Binary");
}

/* ---- FMU state: allowed in every state ---- */

fmi3Status fmi3GetFMUState(fmi3Instance instance, fmi3FMUState *FMUState) {
    CORE_OR_ERROR(c, instance);
    return (fmi3Status)fmu_get_state(c, "fmi3GetFMUState", FMUState);
}

fmi3Status fmi3SetFMUState(fmi3Instance instance, fmi3FMUState FMUState) {
    CORE_OR_ERROR(c, instance);
    return (fmi3Status)fmu_set_state(c, "fmi3SetFMUState", FMUState);
}

fmi3Status fmi3FreeFMUState(fmi3Instance instance, fmi3FMUState *FMUState) {
    CORE_OR_ERROR(c, instance);
    return (fmi3Status)fmu_free_state(c, "fmi3FreeFMUState", FMUState);
}

fmi3Status fmi3SerializedFMUStateSize(fmi3Instance instance, fmi3FMUState FMUState, size_t *size) {
    CORE_OR_ERROR(c, instance);
    return (fmi3Status)fmu_serialized_size(c, "fmi3SerializedFMUStateSize", FMUState, size);
}

fmi3Status fmi3SerializeFMUState(fmi3Instance instance, fmi3FMUState FMUState, fmi3Byte serializedState[],
                                 size_t size) {
    CORE_OR_ERROR(c, instance);
    return (fmi3Status)fmu_serialize(c, "fmi3SerializeFMUState", FMUState, serializedState, size);
}

fmi3Status fmi3DeserializeFMUState(fmi3Instance instance, const fmi3Byte serializedState[], size_t size,
                                   fmi3FMUState *FMUState) {
    CORE_OR_ERROR(c, instance);
    return (fmi3Status)fmu_deserialize(c, "fmi3DeserializeFMUState", serializedState, size, FMUState);
}

/* ---- Co-Simulation ---- */

fmi3Status fmi3DoStep(fmi3Instance instance, fmi3Float64 currentCommunicationPoint,
                      fmi3Float64 communicationStepSize, fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                      fmi3Boolean *eventHandlingNeeded, fmi3Boolean *terminateSimulation, fmi3Boolean *earlyReturn,
                      fmi3Float64 *lastSuccessfulTime) {
    FmuStatus status;
    CORE_OR_ERROR(c, instance);
    (void)noSetFMUStatePriorToCurrentPoint;
    if (!allowed(c, "fmi3DoStep", PHASE_STEP_COMPLETE)) return fmi3Error;
    if (eventHandlingNeeded == NULL || terminateSimulation == NULL || earlyReturn == NULL ||
        lastSuccessfulTime == NULL) {
        fmu_log(c, FMU_ERROR, LOG_ERROR, "fmi3DoStep: NULL output argument");
        return (fmi3Status)fmu_fail(c);
    }
    status = fmu_do_step(c, "fmi3DoStep", currentCommunicationPoint, communicationStepSize);
    *eventHandlingNeeded = fmi3False;
    *terminateSimulation = fmi3False;
    *earlyReturn = fmi3False;
    *lastSuccessfulTime = fmu_time(c);
    return (fmi3Status)status;
}

/* ---- what this FMU does not provide ---- */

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

#define CS_ONLY "this FMU supports Co-Simulation only"

/* Clocks: this FMU has none, so only calls that name no clock succeed. */
fmi3Status fmi3GetClock(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                        size_t nValueReferences, fmi3Clock values[]) {
    return no_variables(instance, "fmi3GetClock", valueReferences, nValueReferences, "Clock");
}
fmi3Status fmi3SetClock(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                        size_t nValueReferences, const fmi3Clock values[]) {
    return no_variables(instance, "fmi3SetClock", valueReferences, nValueReferences, "Clock");
}
fmi3Status fmi3GetIntervalDecimal(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                  size_t nValueReferences, fmi3Float64 intervals[],
                                  fmi3IntervalQualifier qualifiers[]) {
    return no_variables(instance, "fmi3GetIntervalDecimal", valueReferences, nValueReferences, "Clock");
}
fmi3Status fmi3GetIntervalFraction(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                   size_t nValueReferences, fmi3UInt64 counters[], fmi3UInt64 resolutions[],
                                   fmi3IntervalQualifier qualifiers[]) {
    return no_variables(instance, "fmi3GetIntervalFraction", valueReferences, nValueReferences, "Clock");
}
fmi3Status fmi3GetShiftDecimal(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                               size_t nValueReferences, fmi3Float64 shifts[]) {
    return no_variables(instance, "fmi3GetShiftDecimal", valueReferences, nValueReferences, "Clock");
}
fmi3Status fmi3GetShiftFraction(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                size_t nValueReferences, fmi3UInt64 counters[], fmi3UInt64 resolutions[]) {
    return no_variables(instance, "fmi3GetShiftFraction", valueReferences, nValueReferences, "Clock");
}
fmi3Status fmi3SetIntervalDecimal(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                  size_t nValueReferences, const fmi3Float64 intervals[]) {
    return no_variables(instance, "fmi3SetIntervalDecimal", valueReferences, nValueReferences, "Clock");
}
fmi3Status fmi3SetIntervalFraction(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                   size_t nValueReferences, const fmi3UInt64 counters[],
                                   const fmi3UInt64 resolutions[]) {
    return no_variables(instance, "fmi3SetIntervalFraction", valueReferences, nValueReferences, "Clock");
}
fmi3Status fmi3SetShiftDecimal(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                               size_t nValueReferences, const fmi3Float64 shifts[]) {
    return no_variables(instance, "fmi3SetShiftDecimal", valueReferences, nValueReferences, "Clock");
}
fmi3Status fmi3SetShiftFraction(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                size_t nValueReferences, const fmi3UInt64 counters[],
                                const fmi3UInt64 resolutions[]) {
    return no_variables(instance, "fmi3SetShiftFraction", valueReferences, nValueReferences, "Clock");
}

/* Derivatives and dependencies: only empty calls succeed. */
fmi3Status fmi3GetNumberOfVariableDependencies(fmi3Instance instance, fmi3ValueReference valueReference,
                                               size_t *nDependencies) {
    return unsupported(instance, "fmi3GetNumberOfVariableDependencies",
                       "providesPerElementDependencies=\"false\": the dependencies are those of ModelStructure");
}
fmi3Status fmi3GetVariableDependencies(fmi3Instance instance, fmi3ValueReference dependent,
                                       size_t elementIndicesOfDependent[], fmi3ValueReference independents[],
                                       size_t elementIndicesOfIndependents[], fmi3DependencyKind dependencyKinds[],
                                       size_t nDependencies) {
    return not_provided(instance, "fmi3GetVariableDependencies", nDependencies,
                        "providesPerElementDependencies=\"false\": the dependencies are those of ModelStructure");
}
fmi3Status fmi3GetDirectionalDerivative(fmi3Instance instance, const fmi3ValueReference unknowns[],
                                        size_t nUnknowns, const fmi3ValueReference knowns[], size_t nKnowns,
                                        const fmi3Float64 seed[], size_t nSeed, fmi3Float64 sensitivity[],
                                        size_t nSensitivity) {
    return not_provided(instance, "fmi3GetDirectionalDerivative", nUnknowns * nKnowns,
                        "providesDirectionalDerivatives=\"false\"");
}
fmi3Status fmi3GetAdjointDerivative(fmi3Instance instance, const fmi3ValueReference unknowns[], size_t nUnknowns,
                                    const fmi3ValueReference knowns[], size_t nKnowns, const fmi3Float64 seed[],
                                    size_t nSeed, fmi3Float64 sensitivity[], size_t nSensitivity) {
    return not_provided(instance, "fmi3GetAdjointDerivative", nUnknowns * nKnowns,
                        "providesAdjointDerivatives=\"false\"");
}
fmi3Status fmi3GetOutputDerivatives(fmi3Instance instance, const fmi3ValueReference valueReferences[],
                                    size_t nValueReferences, const fmi3Int32 orders[], fmi3Float64 values[],
                                    size_t nValues) {
    return not_provided(instance, "fmi3GetOutputDerivatives", nValueReferences, "maxOutputDerivativeOrder=\"0\"");
}

/* Modes and interfaces this FMU does not have. */
fmi3Status fmi3EnterEventMode(fmi3Instance instance) {
    return unsupported(instance, "fmi3EnterEventMode", "hasEventMode=\"false\"");
}
fmi3Status fmi3EnterConfigurationMode(fmi3Instance instance) {
    return unsupported(instance, "fmi3EnterConfigurationMode", "this FMU has no structural parameters");
}
fmi3Status fmi3ExitConfigurationMode(fmi3Instance instance) {
    return unsupported(instance, "fmi3ExitConfigurationMode", "this FMU has no structural parameters");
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
fmi3Status fmi3EnterStepMode(fmi3Instance instance) {
    return unsupported(instance, "fmi3EnterStepMode", "hasEventMode=\"false\": initialization leads to step mode");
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
fmi3Status fmi3ActivateModelPartition(fmi3Instance instance, fmi3ValueReference clockReference,
                                      fmi3Float64 activationTime) {
    return unsupported(instance, "fmi3ActivateModelPartition", CS_ONLY);
}
