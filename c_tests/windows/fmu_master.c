/* A small Co-Simulation master for the binaries of sunsafepoint.fmu (FMI 2.0) and
 * sunsafepoint-fmi3.fmu (FMI 3.0) (tests/windows/run.sh).
 *
 * Usage: fmu_master 2|3 BINARY TOKEN
 *
 * Loads BINARY (binaries/win64 or x86_64-windows/sunsafepoint.dll with LoadLibrary and
 * GetProcAddress on Windows, binaries/linux64 or x86_64-linux/sunsafepoint.so with dlopen and
 * dlsym elsewhere) of the FMI version given, TOKEN being the model description's GUID
 * (instantiation token). For each of the memo's checks 1-7 it instantiates the FMU, sets the
 * check's parameters, leaves initialization mode (the library's reset) and runs four
 * communication points 0.1 s apart as Basilisk's task runs the module: set the inputs, read
 * the outputs, step, read them again. The inputs are the check's, then the sun heading halved
 * and the body rate negated, then an infinite body rate (a refused update, status and outputs
 * held), then the check's again. At each point it prints the read's and the step's statuses,
 * the status output and the 13 real outputs as bit patterns (hex), so that the Windows and
 * Linux builds of this program can be compared line for line, and so can the two standards'
 * lines after their first word. Exit status 0 when every call returned what the FMU
 * documents and the outputs after the step were those read before it. */
#include <math.h> /* HUGE_VAL only: no libm */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2FunctionTypes.h"
#include "fmi3FunctionTypes.h"

#ifdef _WIN32
#include <windows.h>
typedef HMODULE library_t;
static library_t library_open(const char *path) { return LoadLibraryA(path); }
static void *library_symbol(library_t library, const char *name) {
    FARPROC f = GetProcAddress(library, name);
    void *p;
    memcpy(&p, &f, sizeof p); /* function to object pointer, as dlsym's callers do */
    return p;
}
#else
#include <dlfcn.h>
typedef void *library_t;
static library_t library_open(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *library_symbol(library_t library, const char *name) { return dlsym(library, name); }
#endif

static library_t library;
static const char *binary;
static const char *token;

/* The function `name` of the loaded binary; exits if it has none. */
static void *function(const char *name) {
    void *symbol = library_symbol(library, name);
    if (symbol == NULL) {
        fprintf(stderr, "%s has no %s\n", binary, name);
        exit(1);
    }
    return symbol;
}
#define LOAD(pointer, name) \
    do { \
        void *symbol_ = function(name); \
        memcpy(&(pointer), &symbol_, sizeof symbol_); \
    } while (0)

static const unsigned parameter_vr[9] = {0, 1, 2, 3, 4, 5, 6, 7, 8};
static const unsigned input_vr[6] = {9, 10, 11, 12, 13, 14};
static const unsigned output_vr[13] = {15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27};
static const unsigned status_vr[1] = {28};

/* One standard's calls: 0 for OK, 1 for a warning, anything else an error (both standards
 * number their statuses so). `start` instantiates, sets the parameters and initializes. */
typedef struct {
    int (*start)(const double parameters[9]);
    int (*set_inputs)(const double inputs[6]);
    int (*read)(double outputs[13], int32_t *status);
    int (*step)(double t, double h);
    int (*stop)(void);
} Master;

/* ---- FMI 2.0 ---- */

static void logger2(fmi2ComponentEnvironment environment, fmi2String instance, fmi2Status status,
                    fmi2String category, fmi2String message, ...) {
    (void)environment;
    fprintf(stderr, "[%s %d %s] %s\n", instance ? instance : "?", (int)status, category ? category : "?",
            message ? message : "");
}

static void *allocate(size_t n, size_t size) { return calloc(n, size); }

static fmi2Component component;

static int start2(const double parameters[9]) {
    static const fmi2CallbackFunctions callbacks = {logger2, allocate, free, NULL, NULL};
    fmi2InstantiateTYPE *instantiate;
    fmi2SetupExperimentTYPE *setup;
    fmi2EnterInitializationModeTYPE *enter;
    fmi2SetRealTYPE *set;
    fmi2ExitInitializationModeTYPE *exit_;
    LOAD(instantiate, "fmi2Instantiate");
    LOAD(setup, "fmi2SetupExperiment");
    LOAD(enter, "fmi2EnterInitializationMode");
    LOAD(set, "fmi2SetReal");
    LOAD(exit_, "fmi2ExitInitializationMode");
    component = instantiate("master", fmi2CoSimulation, token, "", &callbacks, fmi2False, fmi2False);
    if (component == NULL) return 3;
    return setup(component, fmi2False, 0.0, 0.0, fmi2False, 0.0) | enter(component) |
           set(component, parameter_vr, 9, parameters) | exit_(component);
}

static int set_inputs2(const double inputs[6]) {
    fmi2SetRealTYPE *set;
    LOAD(set, "fmi2SetReal");
    return set(component, input_vr, 6, inputs);
}

static int read2(double outputs[13], int32_t *status) {
    fmi2GetRealTYPE *get_real;
    fmi2GetIntegerTYPE *get_integer;
    fmi2Integer value = -1;
    int result;
    LOAD(get_real, "fmi2GetReal");
    LOAD(get_integer, "fmi2GetInteger");
    result = get_real(component, output_vr, 13, outputs);
    result |= get_integer(component, status_vr, 1, &value);
    *status = value;
    return result;
}

static int step2(double t, double h) {
    fmi2DoStepTYPE *step;
    LOAD(step, "fmi2DoStep");
    return step(component, t, h, fmi2True);
}

static int stop2(void) {
    fmi2TerminateTYPE *terminate;
    fmi2FreeInstanceTYPE *free_instance;
    int result;
    LOAD(terminate, "fmi2Terminate");
    LOAD(free_instance, "fmi2FreeInstance");
    result = terminate(component);
    free_instance(component);
    return result;
}

/* ---- FMI 3.0 ---- */

static void logger3(fmi3InstanceEnvironment environment, fmi3Status status, fmi3String category,
                    fmi3String message) {
    (void)environment;
    fprintf(stderr, "[%d %s] %s\n", (int)status, category ? category : "?", message ? message : "");
}

static fmi3Instance instance;

static int start3(const double parameters[9]) {
    fmi3InstantiateCoSimulationTYPE *instantiate;
    fmi3EnterInitializationModeTYPE *enter;
    fmi3SetFloat64TYPE *set;
    fmi3ExitInitializationModeTYPE *exit_;
    LOAD(instantiate, "fmi3InstantiateCoSimulation");
    LOAD(enter, "fmi3EnterInitializationMode");
    LOAD(set, "fmi3SetFloat64");
    LOAD(exit_, "fmi3ExitInitializationMode");
    instance = instantiate("master", token, "", fmi3False, fmi3False, fmi3False, fmi3False, NULL, 0, NULL, logger3,
                           NULL);
    if (instance == NULL) return 3;
    return set(instance, parameter_vr, 9, parameters, 9) | enter(instance, fmi3False, 0.0, 0.0, fmi3False, 0.0) |
           exit_(instance);
}

static int set_inputs3(const double inputs[6]) {
    fmi3SetFloat64TYPE *set;
    LOAD(set, "fmi3SetFloat64");
    return set(instance, input_vr, 6, inputs, 6);
}

static int read3(double outputs[13], int32_t *status) {
    fmi3GetFloat64TYPE *get_float64;
    fmi3GetInt32TYPE *get_int32;
    int result;
    LOAD(get_float64, "fmi3GetFloat64");
    LOAD(get_int32, "fmi3GetInt32");
    result = get_float64(instance, output_vr, 13, outputs, 13);
    result |= get_int32(instance, status_vr, 1, status, 1);
    return result;
}

static int step3(double t, double h) {
    fmi3DoStepTYPE *step;
    fmi3Boolean event, terminate, early;
    fmi3Float64 last;
    LOAD(step, "fmi3DoStep");
    return step(instance, t, h, fmi3True, &event, &terminate, &early, &last);
}

static int stop3(void) {
    fmi3TerminateTYPE *terminate;
    fmi3FreeInstanceTYPE *free_instance;
    int result;
    LOAD(terminate, "fmi3Terminate");
    LOAD(free_instance, "fmi3FreeInstance");
    result = terminate(instance);
    free_instance(instance);
    return result;
}

/* ---- the run ---- */

/* The memo's checks 1-7: sHatBdyCmd, sun heading, omega_RN_B, sunAxisSpinRate. */
static const double memo[7][10] = {
    {0, 0, 1, 1, 0, 0, 0, 0, 0.1, 0.0},  {0, 0, 1, 0.01, 0, 0, 0, 0, 0.1, 0.0}, {0, 0, 1, 0, 0, 2, 0, 0, 0.1, 0.0},
    {0, 0, 1, 0, 0, -1, 0, 0, 0.1, 0.0}, {1, 0, 0, -1, 0, 0, 0, 0, 0.1, 0.0},   {0, 0, 1, 0, 0, 0, 0, 0, 0, 0.0},
    {0, 0, 1, 3, 0, 0, 0, 0, 0.1, 0.1},
};

static uint64_t bits(double x) {
    uint64_t b;
    memcpy(&b, &x, sizeof b);
    return b;
}

int main(int argc, char **argv) {
    static const Master masters[2] = {{start2, set_inputs2, read2, step2, stop2},
                                      {start3, set_inputs3, read3, step3, stop3}};
    static const int expected[4] = {0, 0, 1, 0}; /* the refused update's warning */
    const Master *m;
    int i, point, k, failures = 0;
    if (argc != 4 || (strcmp(argv[1], "2") != 0 && strcmp(argv[1], "3") != 0)) {
        fprintf(stderr, "usage: fmu_master 2|3 BINARY TOKEN\n");
        return 2;
    }
    m = &masters[argv[1][0] - '2'];
    binary = argv[2];
    token = argv[3];
    library = library_open(binary);
    if (!library) {
        fprintf(stderr, "cannot load %s\n", binary);
        return 1;
    }
    for (i = 0; i < 7; i++) {
        const double *c = memo[i];
        double p[9] = {c[0], c[1], c[2], 0.1, 0.01 * 3.14159265358979323846 / 180.0, c[6], c[7], c[8], c[9]};
        double u[6] = {c[3], c[4], c[5], 0.01, 0.50, -0.20}; /* memo section 5's body rate */
        if (m->start(p) != 0) {
            printf("memo check %d: initialization failed\n", i + 1);
            return 1;
        }
        for (point = 0; point < 4; point++) {
            double y[13], held[13], v[6];
            int32_t status = -1, held_status = -2;
            int read, step;
            memcpy(v, u, sizeof v);
            if (point == 1) {
                for (k = 0; k < 3; k++) v[k] = 0.5 * u[k];
                for (k = 3; k < 6; k++) v[k] = -u[k];
            } else if (point == 2) {
                v[4] = HUGE_VAL;
            }
            if (m->set_inputs(v) != 0) failures++;
            read = m->read(y, &status);
            step = m->step(0.1 * point, 0.1);
            if (read != expected[point] || step != expected[point]) failures++;
            if (m->read(held, &held_status) != 0 || memcmp(held, y, sizeof y) != 0 || held_status != status) {
                failures++;
            }
            printf("memo check %d point %d: read %d step %d status %d", i + 1, point, read, step, (int)status);
            for (k = 0; k < 13; k++) printf(" %016llx", (unsigned long long)bits(y[k]));
            printf("\n");
        }
        if (m->stop() != 0) failures++;
    }
    printf("%s\n", failures == 0 ? "fmu master: every call returned as documented" : "fmu master: FAILED");
    return failures == 0 ? 0 : 1;
}
