/* Instructions per update, counted by valgrind's callgrind: sunsafepoint through both C entry
 * points, Basilisk 2.12.1's compiled module and the plain C transcription of the memo, on the
 * inputs of the timing benchmark (bench_inputs.h), and, for sunsafepoint alone, on inputs
 * chosen to take every path of the code (extremes, exact collinearity) and on every refusal.
 *
 * Run only under callgrind, by benches/run_instruction_counts.sh:
 *   valgrind --tool=callgrind --toggle-collect=SunSafePoint_updateNav ... --combine-dumps=yes
 * --toggle-collect makes callgrind count exactly the instructions executed from the entry of
 * an update function to its return, callees included (libm for Basilisk and the transcription,
 * the fused multiply-add for ours), and nothing of this program. After each call the program
 * asks callgrind for a dump (CALLGRIND_DUMP_STATS_AT, which also zeroes the counters), named
 * "implementation set index label"; the script reads the totals of the dumps back.
 *
 * Each pass starts with a warm-up over its inputs, whose counts are discarded, so one-time work
 * of the process (lazy binding, a CPU-feature check on the first call of a routine) is not
 * charged to the first input.
 *
 * usage: bench_instructions LIBPYTHON BASILISK_SUNSAFEPOINT_SO */
#define _DEFAULT_SOURCE /* M_PI */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <valgrind/callgrind.h>

#include "bench_inputs.h"

/* The transcription as a C team would export it: one function over the messages. Not
 * inlined, so that callgrind can count its calls as it counts the other two. */
__attribute__((noinline)) void memo_update_messages(MemoConfig *c, const NavAttMsgPayload *sun,
                                                     const NavAttMsgPayload *nav, AttGuidMsgPayload *out) {
    memo_update(c, sun->vehSunPntBdy, nav->omega_BN_B, out->sigma_BR, out->omega_BR_B, out->omega_RN_B, out->domega_RN_B);
}

enum { OURS_NAV, OURS_IMU, BASILISK, MEMO, IMPLEMENTATIONS };
static const char *const NAMES[IMPLEMENTATIONS] = {"ours-updateNav", "ours-update", "basilisk", "memo-C"};

static volatile double sink;
static volatile int status_sink;

static void dump(int which, const char *set, int index, const char *label) {
    char name[160];
    snprintf(name, sizeof name, "%s %s %d %s", NAMES[which], set, index, label);
    CALLGRIND_DUMP_STATS_AT(name);
}

/* Ends a warm-up: its counts go to a dump the script ignores. (A dump, not
 * CALLGRIND_ZERO_STATS, which leaves part of the warm-up's cost in the next dump.) */
static void discard_counts(void) { CALLGRIND_DUMP_STATS_AT("warm-up"); }

/* One update of `which`, its inputs first copied into the messages as flight code does. The
 * pointers may be replaced by NULL to count the refusals. */
static int call(Modules *m, int which, const double sun_in[3], const double omega_in[3], int null_argument) {
    NavAttMsgPayload sun, nav;
    IMUSensorBodyMsgPayload imu;
    AttGuidMsgPayload out;
    int status = 0;
    memset(&sun, 0, sizeof sun);
    memset(&nav, 0, sizeof nav);
    memset(&imu, 0, sizeof imu);
    memset(&out, 0, sizeof out);
    memcpy(sun.vehSunPntBdy, sun_in, sizeof sun.vehSunPntBdy);
    memcpy(nav.omega_BN_B, omega_in, sizeof nav.omega_BN_B);
    memcpy(imu.AngVelBody, omega_in, sizeof imu.AngVelBody);
    switch (which) {
    case OURS_NAV:
        status = SunSafePoint_updateNav(null_argument == 1 ? NULL : &m->ours, 0, null_argument == 2 ? NULL : &sun,
                                        null_argument == 3 ? NULL : &nav, null_argument == 4 ? NULL : &out);
        break;
    case OURS_IMU:
        status = SunSafePoint_update(null_argument == 1 ? NULL : &m->ours, 0, null_argument == 2 ? NULL : &sun,
                                     null_argument == 3 ? NULL : &imu, null_argument == 4 ? NULL : &out);
        break;
    case BASILISK: {
        const double *bsk;
        basilisk_update(m->basilisk, sun_in, omega_in);
        bsk = basilisk_output(m->basilisk);
        sink += bsk[1] + bsk[5] + bsk[6];
        return 0;
    }
    default:
        memo_update_messages(&m->memo, &sun, &nav, &out);
        break;
    }
    sink += out.sigma_BR[1] + out.omega_BR_B[2] + out.omega_RN_B[0];
    return status;
}

/* The branches of the timing benchmark, every implementation. */
static void count_branches(Modules *m, const Inputs *inputs) {
    int b, w, i;
    for (b = 0; b < BRANCH_COUNT; b++) {
        if (!configure(m, &BRANCHES[b]) || !outputs_agree(m, &inputs[b])) {
            fprintf(stderr, "branch %s: implementations disagree or reset failed\n", BRANCHES[b].name);
            exit(1);
        }
        for (w = 0; w < IMPLEMENTATIONS; w++) {
            for (i = 0; i < INPUTS; i++) call(m, w, inputs[b].sun[i], inputs[b].omega[i], 0);
            discard_counts();
            for (i = 0; i < INPUTS; i++) {
                if (call(m, w, inputs[b].sun[i], inputs[b].omega[i], 0) != SUNSAFEPOINT_STATUS_OK) {
                    fprintf(stderr, "%s refused input %d of branch %s\n", NAMES[w], i, BRANCHES[b].name);
                    exit(1);
                }
                dump(w, BRANCHES[b].name, i, "-");
            }
        }
    }
}

/* A configuration for the cases below: the benchmark's, or one with smallAngle = 0 and
 * minUnitMag = 0 (so that every sun heading is used and the plain and the fused axis paths
 * are taken right up to exact collinearity), and a spin, so that eq. (4) divides. */
static void configure_case(Modules *m, int strict, double spin) {
    static const Branch normal = {"normal", 0, 0, 0, 0, 0};
    Branch b = normal;
    b.spin = spin;
    configure(m, &b);
    if (strict) {
        m->ours.smallAngle = 0.0;
        m->ours.minUnitMag = 0.0;
        if (SunSafePoint_reset(&m->ours, 0) != SUNSAFEPOINT_STATUS_OK) exit(1);
    }
}

typedef struct {
    const char *label;
    int strict;       /* configure_case's choice */
    double spin;      /* [rad/s] */
    double sun[3];
    int edit;         /* after the reset: 1 minUnitMag = -1, 2 smallAngle = NaN, 3 sHatBdyCmd doubled,
                         4 eHat180_B doubled, 5 not reset, 6 omega_RN_B = 1e308 */
    int null_argument; /* 1 config, 2 sun, 3 rate, 4 output */
    double rate_x;    /* [rad/s] first body-rate component */
    int expected;     /* status */
} Case;

/* Inputs that take each path of sunsafepoint's update at least once (ŝc = b3). */
static const Case EDGE_CASES[] = {
    {"exactly-along", 1, 0.1, {0.0, 0.0, 1.0}, 0, 0, 0.1, SUNSAFEPOINT_STATUS_OK},
    {"exactly-opposite", 1, 0.1, {0.0, 0.0, -1.0}, 0, 0, 0.1, SUNSAFEPOINT_STATUS_OK},
    {"1e-150-from-along", 1, 0.1, {1e-150, 1e-150, 1.0}, 0, 0, 0.1, SUNSAFEPOINT_STATUS_OK},
    {"1e-150-from-opposite", 1, 0.1, {1e-150, -1e-150, -1.0}, 0, 0, 0.1, SUNSAFEPOINT_STATUS_OK},
    {"1e-300-from-opposite", 1, 0.1, {1e-300, 3e-300, -1.0}, 0, 0, 0.1, SUNSAFEPOINT_STATUS_OK},
    {"1e-9-from-opposite", 1, 0.1, {1e-9, 2e-9, -1.0}, 0, 0, 0.1, SUNSAFEPOINT_STATUS_OK},
    {"perpendicular", 1, 0.1, {1.0, 0.0, 0.0}, 0, 0, 0.1, SUNSAFEPOINT_STATUS_OK},
    {"subnormal", 1, 0.1, {4.9e-324, -1e-310, 2e-320}, 0, 0, 0.1, SUNSAFEPOINT_STATUS_OK},
    {"subnormal-opposite", 1, 0.1, {4.9e-324, 0.0, -1e-310}, 0, 0, 0.1, SUNSAFEPOINT_STATUS_OK},
    {"huge", 1, 0.1, {1e308, -1.7e308, -1.5e308}, 0, 0, 0.1, SUNSAFEPOINT_STATUS_OK},
    {"huge-no-spin", 1, 0.0, {1e308, -1.7e308, -1.5e308}, 0, 0, 0.1, SUNSAFEPOINT_STATUS_OK},
    {"opposed-smallAngle", 0, 0.1, {1e-7, 0.0, -1.0}, 0, 0, 0.1, SUNSAFEPOINT_STATUS_OK},
    {"aligned-smallAngle", 0, 0.1, {1e-7, 0.0, 1.0}, 0, 0, 0.1, SUNSAFEPOINT_STATUS_OK},
    {"no-sun", 0, 0.1, {0.01, 0.0, 0.0}, 0, 0, 0.1, SUNSAFEPOINT_STATUS_OK},
    {"zero-sun", 1, 0.1, {0.0, 0.0, 0.0}, 0, 0, 0.1, SUNSAFEPOINT_STATUS_OK},
};

static const Case REFUSALS[] = {
    {"NULL-config", 0, 0.0, {1.0, 0.0, 0.0}, 0, 1, 0.1, SUNSAFEPOINT_STATUS_NULL_POINTER},
    {"NULL-sun", 0, 0.0, {1.0, 0.0, 0.0}, 0, 2, 0.1, SUNSAFEPOINT_STATUS_NULL_POINTER},
    {"NULL-rate", 0, 0.0, {1.0, 0.0, 0.0}, 0, 3, 0.1, SUNSAFEPOINT_STATUS_NULL_POINTER},
    {"NULL-output", 0, 0.0, {1.0, 0.0, 0.0}, 0, 4, 0.1, SUNSAFEPOINT_STATUS_NULL_POINTER},
    {"not-reset", 0, 0.0, {1.0, 0.0, 0.0}, 5, 0, 0.1, SUNSAFEPOINT_STATUS_NOT_RESET},
    {"minUnitMag-edited-negative", 0, 0.0, {1.0, 0.0, 0.0}, 1, 0, 0.1, SUNSAFEPOINT_STATUS_INVALID_PARAMETER},
    {"smallAngle-edited-NaN", 0, 0.0, {1.0, 0.0, 0.0}, 2, 0, 0.1, SUNSAFEPOINT_STATUS_INVALID_PARAMETER},
    {"NaN-sun", 0, 0.0, {1.0, NAN, 0.0}, 0, 0, 0.1, SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR},
    {"infinite-sun", 0, 0.0, {1.0, 0.0, -INFINITY}, 0, 0, 0.1, SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR},
    {"NaN-rate", 0, 0.0, {1.0, 0.0, 0.0}, 0, 0, NAN, SUNSAFEPOINT_STATUS_NONFINITE_BODY_RATE},
    {"infinite-rate", 0, 0.0, {1.0, 0.0, 0.0}, 0, 0, INFINITY, SUNSAFEPOINT_STATUS_NONFINITE_BODY_RATE},
    {"sHatBdyCmd-edited", 1, 0.1, {1e-9, 2e-9, -1.0}, 3, 0, 0.1, SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS},
    {"eHat180_B-edited", 0, 0.1, {1e-7, 0.0, -1.0}, 4, 0, 0.1, SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS},
    {"output-overflows", 0, 0.0, {0.01, 0.0, 0.0}, 6, 0, -1.7e308, SUNSAFEPOINT_STATUS_NONFINITE_OUTPUT},
    {"output-overflows-spin", 1, 1e308, {1.0, 0.0, 0.0}, 0, 0, -1.7e308, SUNSAFEPOINT_STATUS_NONFINITE_OUTPUT},
};

static void edit_config(Modules *m, int edit) {
    int k;
    switch (edit) {
    case 1: m->ours.minUnitMag = -1.0; break;
    case 2: m->ours.smallAngle = NAN; break;
    case 3: for (k = 0; k < 3; k++) m->ours.sHatBdyCmd[k] *= 2.0; break;
    case 4: for (k = 0; k < 3; k++) m->ours.eHat180_B[k] *= 2.0; break;
    case 5: memset(&m->ours, 0, sizeof m->ours); break;
    case 6: m->ours.omega_RN_B[0] = 1e308; break;
    default: break;
    }
}

/* Each case through both entry points, warmed up first. */
static void count_cases(Modules *m, const char *set, const Case *cases, int count) {
    int c, w, pass;
    for (c = 0; c < count; c++) {
        const Case *k = &cases[c];
        const double rate[3] = {k->rate_x, -0.2, 0.3};
        for (w = OURS_NAV; w <= OURS_IMU; w++) {
            int status;
            for (pass = 0; pass < 2; pass++) {
                configure_case(m, k->strict, k->spin);
                edit_config(m, k->edit);
                if (pass == 1) discard_counts();
                status = call(m, w, k->sun, rate, k->null_argument);
            }
            if (status != k->expected) {
                fprintf(stderr, "%s %s: status %d, expected %d\n", NAMES[w], k->label, status, k->expected);
                exit(1);
            }
            dump(w, set, c, k->label);
        }
    }
}

/* Sun headings within 1e-17..1e-8 rad of -ŝc with smallAngle = 0: the fused axis path,
 * where rounding can put |σ| just above 1 (and the update scales it back). */
static void count_near_opposition(Modules *m) {
    int i, w;
    for (w = OURS_NAV; w <= OURS_IMU; w++) {
        configure_case(m, 1, 0.1);
        for (i = 0; i < INPUTS; i++) {
            double psi = uniform(0.0, 2.0 * M_PI), angle = pow(10.0, uniform(-17.0, -8.0));
            double sun[3] = {angle * cos(psi), angle * sin(psi), -1.0}, rate[3] = {0.1, -0.2, 0.3};
            call(m, w, sun, rate, 0);
            discard_counts();
            if (call(m, w, sun, rate, 0) != SUNSAFEPOINT_STATUS_OK) exit(1);
            dump(w, "near-opposition", i, "-");
        }
    }
}

int main(int argc, char **argv) {
    static Inputs inputs[BRANCH_COUNT];
    Modules m;
    int b;
    if (argc != 3) {
        fprintf(stderr, "usage: %s LIBPYTHON BASILISK_SUNSAFEPOINT_SO\n", argv[0]);
        return 2;
    }
    if (!RUNNING_ON_VALGRIND) {
        fprintf(stderr, "%s counts nothing outside callgrind: run benches/run_instruction_counts.sh\n", argv[0]);
        return 2;
    }
    m.basilisk = basilisk_open(argv[1], argv[2]);
    if (!m.basilisk) return 2;
    for (b = 0; b < BRANCH_COUNT; b++) make_inputs(&BRANCHES[b], &inputs[b]);
    count_branches(&m, inputs);
    count_cases(&m, "edge", EDGE_CASES, (int)(sizeof EDGE_CASES / sizeof EDGE_CASES[0]));
    count_cases(&m, "refusal", REFUSALS, (int)(sizeof REFUSALS / sizeof REFUSALS[0]));
    count_near_opposition(&m);
    return 0;
}
