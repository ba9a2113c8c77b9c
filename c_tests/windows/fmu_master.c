/* A small FMI 2.0 Co-Simulation master for sunsafepoint.fmu's binaries (tests/windows/run.sh).
 *
 * Usage: fmu_master BINARY GUID
 *
 * Loads BINARY (binaries/win64/sunsafepoint.dll with LoadLibrary/GetProcAddress on Windows,
 * binaries/linux64/sunsafepoint.so with dlopen/dlsym elsewhere), and for each of the memo's
 * checks 1-7 instantiates the FMU, sets the check's parameters, leaves initialization mode
 * (the library's reset) and takes four steps of 0.1 s: the check's inputs, then the sun
 * heading halved and the body rate negated, then an infinite body rate (a refused update,
 * status and outputs held), then the check's inputs again. After each step it prints the
 * step's fmi2Status, the status output and the 13 real outputs as bit patterns (hex), so that
 * the Windows and Linux builds of this program can be compared line for line. Exit status 0
 * when every call returned what the FMU documents. */
#include <math.h> /* HUGE_VAL only: no libm */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2FunctionTypes.h"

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

static void logger(fmi2ComponentEnvironment environment, fmi2String instance, fmi2Status status, fmi2String category,
                   fmi2String message, ...) {
    (void)environment;
    fprintf(stderr, "[%s %d %s] %s\n", instance ? instance : "?", (int)status, category ? category : "?",
            message ? message : "");
}

static void *allocate(size_t n, size_t size) { return calloc(n, size); }

struct fmi {
    fmi2InstantiateTYPE *instantiate;
    fmi2FreeInstanceTYPE *freeInstance;
    fmi2SetupExperimentTYPE *setupExperiment;
    fmi2EnterInitializationModeTYPE *enterInitializationMode;
    fmi2ExitInitializationModeTYPE *exitInitializationMode;
    fmi2TerminateTYPE *terminate;
    fmi2SetRealTYPE *setReal;
    fmi2GetRealTYPE *getReal;
    fmi2GetIntegerTYPE *getInteger;
    fmi2DoStepTYPE *doStep;
};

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
    static const fmi2ValueReference parameters[9] = {0, 1, 2, 3, 4, 5, 6, 7, 8};
    static const fmi2ValueReference inputs[6] = {9, 10, 11, 12, 13, 14};
    static const fmi2ValueReference outputs[13] = {15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27};
    static const fmi2ValueReference status_vr[1] = {28};
    static const fmi2Status expected_step[4] = {fmi2OK, fmi2OK, fmi2Warning, fmi2OK};
    fmi2CallbackFunctions callbacks = {logger, allocate, free, NULL, NULL};
    struct fmi f;
    library_t library;
    void *symbol;
    int i, step, k, failures = 0;
    if (argc != 3) {
        fprintf(stderr, "usage: fmu_master BINARY GUID\n");
        return 2;
    }
    library = library_open(argv[1]);
    if (!library) {
        fprintf(stderr, "cannot load %s\n", argv[1]);
        return 1;
    }
#define LOAD(field, name)                                 \
    if ((symbol = library_symbol(library, name)) == NULL) { \
        fprintf(stderr, "%s has no %s\n", argv[1], name); \
        return 1;                                         \
    }                                                     \
    memcpy(&f.field, &symbol, sizeof symbol);
    LOAD(instantiate, "fmi2Instantiate")
    LOAD(freeInstance, "fmi2FreeInstance")
    LOAD(setupExperiment, "fmi2SetupExperiment")
    LOAD(enterInitializationMode, "fmi2EnterInitializationMode")
    LOAD(exitInitializationMode, "fmi2ExitInitializationMode")
    LOAD(terminate, "fmi2Terminate")
    LOAD(setReal, "fmi2SetReal")
    LOAD(getReal, "fmi2GetReal")
    LOAD(getInteger, "fmi2GetInteger")
    LOAD(doStep, "fmi2DoStep")

    for (i = 0; i < 7; i++) {
        const double *m = memo[i];
        double p[9] = {m[0], m[1], m[2], 0.1, 0.01 * 3.14159265358979323846 / 180.0, m[6], m[7], m[8], m[9]};
        double u[6] = {m[3], m[4], m[5], 0.01, 0.50, -0.20}; /* memo section 5's body rate */
        fmi2Component c = f.instantiate("master", fmi2CoSimulation, argv[2], "", &callbacks, fmi2False, fmi2False);
        if (c == NULL) {
            fprintf(stderr, "fmi2Instantiate failed\n");
            return 1;
        }
        if (f.setupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) != fmi2OK ||
            f.enterInitializationMode(c) != fmi2OK || f.setReal(c, parameters, 9, p) != fmi2OK ||
            f.exitInitializationMode(c) != fmi2OK) {
            printf("memo check %d: initialization failed\n", i + 1);
            failures++;
            f.freeInstance(c);
            continue;
        }
        for (step = 0; step < 4; step++) {
            double y[13], v[6];
            fmi2Integer status = -1;
            fmi2Status s;
            memcpy(v, u, sizeof v);
            if (step == 1) {
                for (k = 0; k < 3; k++) v[k] = 0.5 * u[k];
                for (k = 3; k < 6; k++) v[k] = -u[k];
            } else if (step == 2) {
                v[4] = HUGE_VAL;
            }
            if (f.setReal(c, inputs, 6, v) != fmi2OK) failures++;
            s = f.doStep(c, 0.1 * step, 0.1, fmi2True);
            if (s != expected_step[step]) failures++;
            if (f.getReal(c, outputs, 13, y) != fmi2OK || f.getInteger(c, status_vr, 1, &status) != fmi2OK) failures++;
            printf("memo check %d step %d: fmi2Status %d status %d", i + 1, step, (int)s, (int)status);
            for (k = 0; k < 13; k++) printf(" %016llx", (unsigned long long)bits(y[k]));
            printf("\n");
        }
        if (f.terminate(c) != fmi2OK) failures++;
        f.freeInstance(c);
    }
    printf("%s\n", failures == 0 ? "fmu master: every call returned as documented" : "fmu master: FAILED");
    return failures == 0 ? 0 : 1;
}
