/* The cross benchmark: one update per input through sunsafepoint's SunSafePoint_updateNav
 * (built with -DBENCH_OURS) or through the plain C transcription of the memo
 * (tests/support/c/memo_transcription.h, built with -DBENCH_PORT and the target's libm), on the
 * same inputs (inputs.h, written on the host by make_inputs.c), on each branch.
 *
 * 1. Instructions: every update is called between bench_marker_begin() and
 *    bench_marker_end(), two non-inlined functions that do nothing else; run.sh runs the
 *    program under QEMU with -singlestep -d exec,nochain (one log line per instruction) and
 *    counts the lines from the first marker's return to the second marker's entry
 *    (count_instructions.py). The updates come in a fixed order (branch by branch, input by
 *    input), so the n-th count is the n-th update.
 * 2. Stack: a second pass, without markers, paints PAINT_BYTES bytes below the stack pointer
 *    with a pattern, calls the update and finds the deepest byte no longer holding the
 *    pattern: the bytes the call wrote below the caller's stack pointer (return address,
 *    saved registers, locals, callees').
 *
 * Prints, per branch, "stack BRANCH BYTES" (the most over the inputs) and a checksum line.
 * Uses the cross test's start code (c_tests/cross; cross_test_main is its entry point). */
#define _DEFAULT_SOURCE /* M_PI in <math.h> */
#include <stddef.h>
#include <stdint.h>

#include "inputs.h"
#include "paint.h"
#include "platform.h"
#include "sunsafepoint.h"

#ifdef BENCH_PORT
#include "../../tests/support/c/memo_transcription.h"
#endif

void *memcpy(void *restrict dst, const void *restrict src, size_t n);
void *memset(void *dst, int c, size_t n);

static volatile uint32_t marker_sink;

/* The markers: distinct bodies, so that no pass of the compiler merges them. */
__attribute__((noinline, noipa)) void bench_marker_begin(void) { marker_sink = 1u; }
__attribute__((noinline, noipa)) void bench_marker_end(void) { marker_sink = 2u; }

#ifdef BENCH_OURS
static SunSafePointConfig config;
#else
static MemoConfig config;
#endif
static NavAttMsgPayload sun, nav;
static AttGuidMsgPayload out;
static int32_t status;

static int configure(int branch) {
    memset(&config, 0, sizeof config);
    memcpy(config.sHatBdyCmd, BENCH_SHAT, sizeof config.sHatBdyCmd);
    memcpy(config.omega_RN_B, BENCH_SEARCH_RATE, sizeof config.omega_RN_B);
    config.minUnitMag = BENCH_MIN_UNIT_MAG;
    config.smallAngle = BENCH_SMALL_ANGLE;
    config.sunAxisSpinRate = BENCH_SPIN[branch];
#ifdef BENCH_OURS
    return SunSafePoint_reset(&config, 0) == SUNSAFEPOINT_STATUS_OK;
#else
    /* What SunSafePoint_reset computes for sHatBdyCmd = b3 (eqs. 8-9): sHatBdyCmd x b1 = b2. */
    config.eHat180_B[0] = 0.0, config.eHat180_B[1] = 1.0, config.eHat180_B[2] = 0.0;
    return 1;
#endif
}

#ifdef BENCH_PORT
/* The transcription as a C team would export it (as in benches/c/bench_instructions.c). */
__attribute__((noinline)) void memo_update_messages(MemoConfig *c, const NavAttMsgPayload *s,
                                                     const NavAttMsgPayload *n, AttGuidMsgPayload *o) {
    memo_update(c, s->vehSunPntBdy, n->omega_BN_B, o->sigma_BR, o->omega_BR_B, o->omega_RN_B, o->domega_RN_B);
}
#endif

static void load(int branch, int i) {
    memset(&sun, 0, sizeof sun);
    memset(&nav, 0, sizeof nav);
    memset(&out, 0, sizeof out);
    memcpy(sun.vehSunPntBdy, BENCH_SUN[branch][i], sizeof sun.vehSunPntBdy);
    memcpy(nav.omega_BN_B, BENCH_OMEGA[branch][i], sizeof nav.omega_BN_B);
}

static inline __attribute__((always_inline)) void update(void) {
#ifdef BENCH_OURS
    status = SunSafePoint_updateNav(&config, 0, &sun, &nav, &out);
#else
    memo_update_messages(&config, &sun, &nav, &out);
    status = 0;
#endif
}

/* One update with the stack below this frame painted first (word by word, to keep the
 * exec log short); the bytes it wrote below this function's stack pointer. */
__attribute__((noinline)) static uint32_t painted_update(void) {
    uintptr_t top = stack_pointer();
    paint_below(top);
    update();
    return written_below(top);
}

/* ---- Output ---------------------------------------------------------------------------- */
static char line[160];
static size_t length;

static void put(const char *s) {
    while (*s && length + 1 < sizeof line) line[length++] = *s++;
}
static void put_dec(uint32_t v) {
    char d[10];
    int n = 0;
    do d[n++] = (char)('0' + v % 10u);
    while ((v /= 10u) != 0u);
    while (n > 0 && length + 1 < sizeof line) line[length++] = d[--n];
}
static void put_hex(uint64_t v) {
    int shift;
    for (shift = 60; shift >= 0; shift -= 4) {
        char c[2] = {"0123456789abcdef"[(unsigned)(v >> shift) & 15u], 0};
        put(c);
    }
}
static void flush(void) {
    line[length++] = '\n';
    line[length] = '\0';
    platform_write(line);
    length = 0;
}

static uint64_t checksum = 0xcbf29ce484222325ULL;
static void hash_vector(const double v[3]) {
    int i;
    for (i = 0; i < 3; i++) {
        uint64_t b;
        memcpy(&b, &v[i], sizeof b);
        checksum = (checksum ^ b) * 0x100000001b3ULL;
    }
}
static void hash_output(void) {
    hash_vector(out.sigma_BR);
    hash_vector(out.omega_BR_B);
    hash_vector(out.omega_RN_B);
    hash_vector(out.domega_RN_B);
}

int cross_test_main(long verbose_case) {
    int b, i, failures = 0;
    (void)verbose_case;
    /* Pass 1: instructions, between the markers. */
    for (b = 0; b < BENCH_BRANCHES; b++) {
        if (!configure(b)) failures++;
        for (i = 0; i < BENCH_INPUTS; i++) {
            load(b, i);
            bench_marker_begin();
            update();
            bench_marker_end();
            if (status != 0) failures++;
            hash_output();
        }
    }
    /* Pass 2: stack, by painting. */
    for (b = 0; b < BENCH_BRANCHES; b++) {
        uint32_t most = 0;
        (void)configure(b);
        for (i = 0; i < BENCH_INPUTS; i++) {
            uint32_t used;
            load(b, i);
            used = painted_update();
            if (used > most) most = used;
        }
        put("stack ");
        put(BENCH_NAMES[b]);
        put(" ");
        put_dec(most);
        if (most >= PAINT_BYTES - 64u) put(" (at least: the painted region was used up)");
        flush();
    }
    put("checksum ");
    put_hex(checksum);
    put(failures ? " FAILED" : " ok");
    flush();
    platform_write("END\n");
    return failures;
}
