/* ns per update of SunSafePoint_updateNav through the C ABI, against two baselines in the
 * same process on the same precomputed inputs: Basilisk 2.12.1's compiled module and a
 * plain C transcription of the memo's equations. Medians over alternating rounds, of the
 * times and of each round's ratios.
 *
 * usage: bench_update LIBPYTHON BASILISK_SUNSAFEPOINT_SO */
#define _DEFAULT_SOURCE /* M_PI, clock_gettime */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "basilisk_module.h"
#include "memo_transcription.h"
#include "sunsafepoint.h"

enum { INPUTS = 512, REPS = 40, ROUNDS = 31, PER_INPUT_CALLS = 64, PER_INPUT_TRIES = 15 };
enum { OURS, BASILISK, MEMO, IMPLEMENTATIONS };
static const char *const IMPLEMENTATION_NAMES[IMPLEMENTATIONS] = {"sunsafepoint", "basilisk", "memo-C"};

typedef struct {
    const char *name;
    double angle_min, angle_max; /* [rad] sun angle from the commanded axis */
    double norm_min, norm_max;   /* |s| */
    double spin;                 /* [rad/s] sunAxisSpinRate */
} Branch;

static const double SMALL_ANGLE = 0.01 * M_PI / 180.0; /* the memo's test value */
static const double MIN_UNIT_MAG = 0.1;
static const double SHAT[3] = {0.0, 0.0, 1.0};
static const double SEARCH_RATE[3] = {0.0, 0.0, 0.1};

static const Branch BRANCHES[] = {
    {"normal", 0.05, M_PI - 0.05, 0.5, 2.0, 0.0},
    {"aligned", 0.0, 0.5 * 0.01 * M_PI / 180.0, 0.5, 2.0, 0.0},
    {"opposed", M_PI - 0.5 * 0.01 * M_PI / 180.0, M_PI, 0.5, 2.0, 0.0},
    {"no-sun", 0.05, M_PI - 0.05, 0.001, 0.09, 0.0},
    {"spin", 0.05, M_PI - 0.05, 0.5, 2.0, 0.1},
};
enum { BRANCH_COUNT = sizeof BRANCHES / sizeof BRANCHES[0] };

typedef struct {
    double sun[INPUTS][3], omega[INPUTS][3];
} Inputs;

typedef struct {
    SunSafePointConfig ours;
    BasiliskSunSafePoint *basilisk;
    MemoConfig memo;
} Modules;

static volatile double sink; /* keeps every output live */

static double now_ns(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e9 + (double)ts.tv_nsec;
}

static unsigned long long rng_state = 0x9E3779B97F4A7C15ull;
static double uniform(double lo, double hi) {
    rng_state = rng_state * 6364136223846793005ull + 1442695040888963407ull;
    return lo + (hi - lo) * (double)(rng_state >> 11) / 9007199254740992.0;
}

static void make_inputs(const Branch *b, Inputs *in) {
    int i;
    for (i = 0; i < INPUTS; i++) {
        double phi = uniform(b->angle_min, b->angle_max), psi = uniform(0.0, 2.0 * M_PI);
        double n = uniform(b->norm_min, b->norm_max);
        in->sun[i][0] = n * sin(phi) * cos(psi);
        in->sun[i][1] = n * sin(phi) * sin(psi);
        in->sun[i][2] = n * cos(phi);
        in->omega[i][0] = uniform(-0.5, 0.5);
        in->omega[i][1] = uniform(-0.5, 0.5);
        in->omega[i][2] = uniform(-0.5, 0.5);
    }
}

static int configure(Modules *m, const Branch *b) {
    memset(&m->ours, 0, sizeof m->ours);
    memcpy(m->ours.sHatBdyCmd, SHAT, sizeof SHAT);
    memcpy(m->ours.omega_RN_B, SEARCH_RATE, sizeof SEARCH_RATE);
    m->ours.minUnitMag = MIN_UNIT_MAG;
    m->ours.smallAngle = SMALL_ANGLE;
    m->ours.sunAxisSpinRate = b->spin;
    if (SunSafePoint_reset(&m->ours, 0) != SUNSAFEPOINT_STATUS_OK) return 0;
    basilisk_configure(m->basilisk, SHAT, MIN_UNIT_MAG, SMALL_ANGLE, SEARCH_RATE, b->spin);
    memset(&m->memo, 0, sizeof m->memo);
    memcpy(m->memo.sHatBdyCmd, SHAT, sizeof SHAT);
    memcpy(m->memo.omega_RN_B, SEARCH_RATE, sizeof SEARCH_RATE);
    memcpy(m->memo.eHat180_B, m->ours.eHat180_B, sizeof m->memo.eHat180_B);
    m->memo.minUnitMag = MIN_UNIT_MAG;
    m->memo.smallAngle = SMALL_ANGLE;
    m->memo.sunAxisSpinRate = b->spin;
    return 1;
}

/* One component of each output vector, so no output can be optimised away. */
static double checksum(const double *sigma_BR, const double *omega_BR_B, const double *omega_RN_B) {
    return sigma_BR[1] + omega_BR_B[2] + omega_RN_B[0];
}

/* Runs `reps` passes of implementation `which` over inputs [first, first + count); returns
 * ns per update. Each implementation copies its inputs into its own messages. */
static double run(Modules *m, int which, const Inputs *in, int first, int count, int reps) {
    NavAttMsgPayload sun, nav;
    AttGuidMsgPayload out;
    double acc = 0.0, t0, t1;
    int r, i;
    memset(&sun, 0, sizeof sun);
    memset(&nav, 0, sizeof nav);
    memset(&out, 0, sizeof out);
    t0 = now_ns();
    for (r = 0; r < reps; r++) {
        for (i = first; i < first + count; i++) {
        switch (which) {
        case OURS:
            memcpy(sun.vehSunPntBdy, in->sun[i], sizeof sun.vehSunPntBdy);
            memcpy(nav.omega_BN_B, in->omega[i], sizeof nav.omega_BN_B);
            SunSafePoint_updateNav(&m->ours, 0, &sun, &nav, &out);
            acc += checksum(out.sigma_BR, out.omega_BR_B, out.omega_RN_B);
            break;
        case BASILISK: {
            const double *bsk;
            basilisk_update(m->basilisk, in->sun[i], in->omega[i]);
            bsk = basilisk_output(m->basilisk);
            acc += checksum(bsk, bsk + 3, bsk + 6);
        }
            break;
        default:
            memo_update(&m->memo, in->sun[i], in->omega[i], out.sigma_BR, out.omega_BR_B, out.omega_RN_B, out.domega_RN_B);
            acc += checksum(out.sigma_BR, out.omega_BR_B, out.omega_RN_B);
            break;
        }
        }
    }
    t1 = now_ns();
    sink += acc;
    return (t1 - t0) / ((double)reps * count);
}

static int compare_doubles(const void *a, const void *b) {
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *v, int n) {
    qsort(v, (size_t)n, sizeof *v, compare_doubles);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* The harness is only meaningful if all three compute the same guidance: compare them on
 * the branch's inputs (well conditioned here, so 1e-9 is generous). */
static int outputs_agree(Modules *m, const Inputs *in) {
    int i, j;
    for (i = 0; i < INPUTS; i++) {
        NavAttMsgPayload sun, nav;
        AttGuidMsgPayload ours_msg, memo_msg;
        double ours[12], memo[12];
        const double *bsk;
        memset(&sun, 0, sizeof sun);
        memset(&nav, 0, sizeof nav);
        memcpy(sun.vehSunPntBdy, in->sun[i], sizeof sun.vehSunPntBdy);
        memcpy(nav.omega_BN_B, in->omega[i], sizeof nav.omega_BN_B);
        if (SunSafePoint_updateNav(&m->ours, 0, &sun, &nav, &ours_msg) != SUNSAFEPOINT_STATUS_OK) return 0;
        basilisk_update(m->basilisk, in->sun[i], in->omega[i]);
        bsk = basilisk_output(m->basilisk);
        memo_update(&m->memo, in->sun[i], in->omega[i], memo_msg.sigma_BR, memo_msg.omega_BR_B, memo_msg.omega_RN_B,
                    memo_msg.domega_RN_B);
        memcpy(ours, &ours_msg, sizeof ours);
        memcpy(memo, &memo_msg, sizeof memo);
        for (j = 0; j < 12; j++) {
            if (fabs(ours[j] - bsk[j]) > 1e-9 || fabs(ours[j] - memo[j]) > 1e-9) {
                fprintf(stderr, "outputs differ at input %d, component %d: %.17g %.17g %.17g\n", i, j, ours[j], bsk[j],
                        memo[j]);
                return 0;
            }
        }
    }
    return 1;
}

int main(int argc, char **argv) {
    static Inputs inputs[BRANCH_COUNT];
    static double samples[IMPLEMENTATIONS][ROUNDS], ratio_basilisk[ROUNDS], ratio_memo[ROUNDS], per_input[INPUTS];
    Modules m;
    int b, r, w, i, all_ok = 1;
    if (argc != 3) {
        fprintf(stderr, "usage: %s LIBPYTHON BASILISK_SUNSAFEPOINT_SO\n", argv[0]);
        return 2;
    }
    m.basilisk = basilisk_open(argv[1], argv[2]);
    if (!m.basilisk) return 2;
    for (b = 0; b < BRANCH_COUNT; b++) make_inputs(&BRANCHES[b], &inputs[b]);

    printf("ns per update, median of %d alternating rounds of %d updates (%d inputs per branch)\n", ROUNDS,
           INPUTS * REPS, INPUTS);
    printf("%-8s %13s %10s %8s %15s %15s %14s %14s\n", "branch", IMPLEMENTATION_NAMES[OURS], IMPLEMENTATION_NAMES[BASILISK],
           IMPLEMENTATION_NAMES[MEMO], "ours/basilisk", "ours/memo-C", "ours median*", "ours worst*");
    for (b = 0; b < BRANCH_COUNT; b++) {
        double med[IMPLEMENTATIONS], vs_basilisk, vs_memo, input_median, input_worst = 0.0;
        if (!configure(&m, &BRANCHES[b]) || !outputs_agree(&m, &inputs[b])) {
            fprintf(stderr, "branch %s: implementations disagree or reset failed\n", BRANCHES[b].name);
            return 1;
        }
        for (r = 0; r < ROUNDS; r++) {
            for (w = 0; w < IMPLEMENTATIONS; w++) {
                int which = (w + r) % IMPLEMENTATIONS; /* rotate the order every round */
                samples[which][r] = run(&m, which, &inputs[b], 0, INPUTS, REPS);
            }
        }
        /* The ratios are medians of each round's own ratio: a round runs all three back to
         * back, so a slow spell of the machine cancels out of it. */
        for (r = 0; r < ROUNDS; r++) {
            ratio_basilisk[r] = samples[OURS][r] / samples[BASILISK][r];
            ratio_memo[r] = samples[OURS][r] / samples[MEMO][r];
        }
        vs_basilisk = median(ratio_basilisk, ROUNDS);
        vs_memo = median(ratio_memo, ROUNDS);
        for (w = 0; w < IMPLEMENTATIONS; w++) med[w] = median(samples[w], ROUNDS);
        /* Per input: the fastest of a few tries of repeated calls on that one input, the
         * tries spread over time so that a burst of machine noise cannot hit them all;
         * what still differs between inputs is the data. */
        for (i = 0; i < INPUTS; i++) per_input[i] = 1e30;
        for (r = 0; r < PER_INPUT_TRIES; r++) {
            for (i = 0; i < INPUTS; i++) {
                double ns = run(&m, OURS, &inputs[b], i, 1, PER_INPUT_CALLS);
                if (ns < per_input[i]) per_input[i] = ns;
            }
        }
        for (i = 0; i < INPUTS; i++)
            if (per_input[i] > input_worst) input_worst = per_input[i];
        input_median = median(per_input, INPUTS);
        printf("%-8s %13.1f %10.1f %8.1f %15.3f %15.3f %14.1f %14.1f\n", BRANCHES[b].name, med[OURS], med[BASILISK], med[MEMO],
               vs_basilisk, vs_memo, input_median, input_worst);
        if (vs_basilisk > 0.4) all_ok = 0;
    }
    printf("* per input: fastest of %d spread-out tries of %d calls on one input; median and worst over the %d inputs\n",
           PER_INPUT_TRIES, PER_INPUT_CALLS, INPUTS);
    printf("goal ours <= 0.4 x basilisk in every branch: %s\n", all_ok ? "met" : "NOT met");
    return 0;
}
