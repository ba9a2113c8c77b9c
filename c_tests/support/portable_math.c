/* The portable maths of the C tests (tests/support/c/portable_math.h) against the host's
 * libm (glibc: sqrt correctly rounded, atan, acos and tan within one unit in the last
 * place): over every binade of each domain, the edges and the special values, each function
 * within its bound in units in the last place (ulp) of libm's result. The memo checks need
 * 1e-12 absolute on values below 4; these bounds are some 10^3 times tighter. Host only:
 * it is the reference that the targets lack.
 * Verifies: SSP-ACC-1 (the memo checks' expected values are as accurate as they need) */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "../../tests/support/c/portable_math.h"

static uint64_t rng_state = 0x9e3779b97f4a7c15ULL;

static uint64_t next64(void) {
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 7;
    rng_state ^= rng_state << 17;
    return rng_state;
}

/* Uniform in [lo, hi). */
static double uniform(double lo, double hi) { return lo + (hi - lo) * (double)(next64() >> 11) * 0x1p-53; }

/* A random double of binade k (2^k <= x < 2^(k+1); below -1022 a subnormal of that scale). */
static double in_binade(int k) {
    uint64_t bits = next64() >> 12;
    double x;
    if (k >= -1022) {
        bits |= (uint64_t)(k + 1023) << 52;
    } else {
        bits = (bits | (1ULL << 52)) >> (-1022 - k);
    }
    memcpy(&x, &bits, sizeof x);
    return x;
}

/* The distance between got and want in ulp of want (ulp of the smallest normal at 0). */
static double ulps(double got, double want) {
    int exponent;
    if (isnan(want)) return isnan(got) ? 0.0 : INFINITY;
    if (got == want) return 0.0;
    (void)frexp(want, &exponent);
    if (exponent < -1021) exponent = -1021;
    return fabs(got - want) / ldexp(1.0, exponent - 53);
}

typedef struct {
    const char *name;
    double (*portable)(double);
    double (*reference)(double);
    double bound; /* ulp */
    double worst, worst_at;
    long count;
} Function;

static void compare(Function *f, double x) {
    double error = ulps(f->portable(x), f->reference(x));
    f->count++;
    if (!(error <= f->worst)) {
        f->worst = error;
        f->worst_at = x;
    }
}

int main(void) {
    static const double specials[] = {0.0, -0.0, 1.0, -1.0, 0.5, -0.5, 0x1p-1074, 0x1p-1022, 1.7976931348623157e308,
                                      PORTABLE_PI / 4.0, -PORTABLE_PI / 4.0, PORTABLE_PI / 8.0, 1e-300, 3.0};
    Function functions[] = {
        {"sqrt", portable_sqrt, sqrt, 1.0, 0.0, 0.0, 0},
        {"atan", portable_atan, atan, 6.0, 0.0, 0.0, 0},
        {"acos", portable_acos, acos, 6.0, 0.0, 0.0, 0},
        {"tan", portable_tan, tan, 6.0, 0.0, 0.0, 0},
    };
    int failures = 0, k, i;
    size_t s;
    for (s = 0; s < sizeof specials / sizeof specials[0]; s++) {
        compare(&functions[0], fabs(specials[s]));
        compare(&functions[1], specials[s]);
        if (fabs(specials[s]) <= 1.0) compare(&functions[2], specials[s]);
        if (fabs(specials[s]) <= PORTABLE_PI / 4.0) compare(&functions[3], specials[s]);
    }
    for (k = -1074; k <= 1023; k++) { /* every binade, subnormal ones included */
        for (i = 0; i < 200; i++) {
            double x = in_binade(k);
            compare(&functions[0], x);
            compare(&functions[1], x);
            compare(&functions[1], -x);
            if (x < 1.0) {
                compare(&functions[2], x);
                compare(&functions[2], -x);
                compare(&functions[2], 1.0 - x); /* near the edges: acos(1 - x), acos(x - 1) */
                compare(&functions[2], x - 1.0);
            }
            if (x <= PORTABLE_PI / 4.0) {
                compare(&functions[3], x);
                compare(&functions[3], -x);
            }
        }
    }
    for (i = 0; i < 200000; i++) { /* uniform over the memo's ranges */
        compare(&functions[2], uniform(-1.0, 1.0));
        compare(&functions[3], uniform(-PORTABLE_PI / 4.0, PORTABLE_PI / 4.0));
    }
    for (s = 0; s < sizeof functions / sizeof functions[0]; s++) {
        const Function *f = &functions[s];
        int ok = f->worst <= f->bound;
        printf("%-4s %7ld inputs, worst %.2f ulp at %.17g (bound %.0f): %s\n", f->name, f->count, f->worst, f->worst_at,
               f->bound, ok ? "PASSED" : "FAILED");
        failures += !ok;
    }
    /* Outside their domains, NaN; NaN in, NaN out. */
    if (!isnan(portable_sqrt(-1.0)) || !isnan(portable_acos(1.5)) || !isnan(portable_tan(1.0)) ||
        !isnan(portable_atan(NAN)) || portable_sqrt(INFINITY) != INFINITY || portable_atan(-INFINITY) != -PORTABLE_PI / 2.0) {
        printf("FAIL: special values\n");
        failures++;
    }
    return failures == 0 ? 0 : 1;
}
