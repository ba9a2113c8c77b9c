/* The cross test: one C program, built for the x86-64 host and for each target of
 * tests/cross/run.sh (c_tests/cross/CMakeLists.txt). The memo's checks are c_tests/memo's
 * programs, which CTest runs on every target beside this one.
 *
 * 1. The policy checks: a misaligned config, sun message or rate message, each alone and
 *    by each of 1 to 7 bytes, through both update entry points (and the config through
 *    reset), must be refused with SUNSAFEPOINT_STATUS_MISALIGNED_POINTER with nothing
 *    written; SunSafePoint_statusName must name each status as the header spells it and
 *    answer "SUNSAFEPOINT_STATUS_UNKNOWN" for values that are none. One line per check.
 * 2. Fixed headings, hashed (fixed_headings: what the cases are unlikely to draw).
 * 3. A deterministic set of CASES cases (or the first N, as the object-code coverage
 *    asks), drawn with an integer PRNG (xorshift64): random
 *    configs (edited in place after reset in some cases), sun headings and body rates from
 *    subnormal to near overflow, NaN, infinite and subnormal bit patterns, NULL pointers
 *    and a misaligned output message, both entry points, one to three updates per case.
 *    For each case it prints the case number and a 64-bit FNV-1a hash of every status and
 *    every output and config value (bit patterns as uint64 values, so byte order does not
 *    matter), and checks on the spot the status rule: a refused update left the output and the config
 *    untouched, and a non-finite sun heading gave the no-sun guidance. cross.bit_identity
 *    (bit_identity.cmake) compares the target's lines with the host's: every bit must be
 *    the same.
 * 4. A summary of the cases: the status and branch counts (each must be non-zero, so the
 *    set keeps covering every status and branch; the policy checks are not counted) and a
 *    hash of all case hashes.
 * 5. Each export's worst paths with the stack painted (stack.c): lines "stack ...", whose
 *    values are the processor's, which cross.bit_identity leaves out.
 *
 * No libm, no libc maths: only integer operations and the four IEEE basic operations,
 * which are correctly rounded on every target (build with -ffp-contract=off).
 */
#include <stddef.h>
#include <stdint.h>

#include "../common/update_inputs.h"
#include "platform.h"
#include "stack.h"
#include "sunsafepoint.h"

#define CASES 50000L

/* Every C runtime has these (on bare metal, the library archive's compiler builtins); no C
 * library header is needed, as a LEON3 image has none. */
void *memcpy(void *restrict dst, const void *restrict src, size_t n);
void *memset(void *dst, int c, size_t n);

/* ---- Output, buffered, with its own number formatting ---------------------------- */

static char out_buffer[2048];
static size_t out_length;

static void out_flush(void) {
    if (out_length > 0) {
        out_buffer[out_length] = '\0';
        platform_write(out_buffer);
        out_length = 0;
    }
}

static void out_char(char c) {
    if (out_length + 1 >= sizeof out_buffer) out_flush();
    out_buffer[out_length++] = c;
}

static void out_str(const char *s) {
    while (*s) out_char(*s++);
}

static void out_hex(uint64_t value) {
    int shift;
    for (shift = 60; shift >= 0; shift -= 4) out_char("0123456789abcdef"[(unsigned)(value >> shift) & 15u]);
}

static void out_dec(uint32_t value) {
    char digits[10];
    int n = 0;
    do {
        digits[n++] = (char)('0' + value % 10u);
        value /= 10u;
    } while (value != 0u);
    while (n > 0) out_char(digits[--n]);
}

/* ---- Bits, hashing ------------------------------------------------------------------ */

static uint64_t bits_of(double x) {
    uint64_t b;
    memcpy(&b, &x, sizeof b);
    return b;
}

static double from_bits(uint64_t b) {
    double x;
    memcpy(&x, &b, sizeof x);
    return x;
}

static int is_finite(double x) { return (bits_of(x) & 0x7ff0000000000000ULL) != 0x7ff0000000000000ULL; }

#define FNV_OFFSET 0xcbf29ce484222325ULL
#define FNV_PRIME 0x100000001b3ULL

/* FNV-1a over the 8 bytes of a value, least significant first: the same on any byte order. */
static uint64_t hash_u64(uint64_t h, uint64_t value) {
    int i;
    for (i = 0; i < 8; i++) {
        h ^= (value >> (8 * i)) & 0xffu;
        h *= FNV_PRIME;
    }
    return h;
}

static uint64_t hash_vec(uint64_t h, const double v[3]) {
    int i;
    for (i = 0; i < 3; i++) h = hash_u64(h, bits_of(v[i]));
    return h;
}

/* The config field by field (not its bytes: the padding after resetState is no value). */
static uint64_t hash_config(uint64_t h, const SunSafePointConfig *c) {
    h = hash_vec(h, c->sHatBdyCmd);
    h = hash_u64(h, bits_of(c->minUnitMag));
    h = hash_u64(h, bits_of(c->smallAngle));
    h = hash_vec(h, c->omega_RN_B);
    h = hash_u64(h, bits_of(c->sunAxisSpinRate));
    h = hash_vec(h, c->eHat180_B);
    h = hash_u64(h, bits_of(c->sunAngleErr));
    h = hash_vec(h, c->sunMnvrVec);
    return hash_u64(h, c->resetState);
}

static uint64_t hash_output(uint64_t h, const AttGuidMsgPayload *o) {
    h = hash_vec(h, o->sigma_BR);
    h = hash_vec(h, o->omega_BR_B);
    h = hash_vec(h, o->omega_RN_B);
    return hash_vec(h, o->domega_RN_B);
}

static int same_vec(const double a[3], const double b[3]) {
    return bits_of(a[0]) == bits_of(b[0]) && bits_of(a[1]) == bits_of(b[1]) && bits_of(a[2]) == bits_of(b[2]);
}

static int same_config(const SunSafePointConfig *a, const SunSafePointConfig *b) {
    return same_vec(a->sHatBdyCmd, b->sHatBdyCmd) && bits_of(a->minUnitMag) == bits_of(b->minUnitMag) &&
           bits_of(a->smallAngle) == bits_of(b->smallAngle) && same_vec(a->omega_RN_B, b->omega_RN_B) &&
           bits_of(a->sunAxisSpinRate) == bits_of(b->sunAxisSpinRate) && same_vec(a->eHat180_B, b->eHat180_B) &&
           bits_of(a->sunAngleErr) == bits_of(b->sunAngleErr) && same_vec(a->sunMnvrVec, b->sunMnvrVec) &&
           a->resetState == b->resetState;
}

static int same_output(const AttGuidMsgPayload *a, const AttGuidMsgPayload *b) {
    return same_vec(a->sigma_BR, b->sigma_BR) && same_vec(a->omega_BR_B, b->omega_BR_B) &&
           same_vec(a->omega_RN_B, b->omega_RN_B) && same_vec(a->domega_RN_B, b->domega_RN_B);
}

/* ---- Failures ----------------------------------------------------------------------- */

static int failures;

static int same_string(const char *a, const char *b) {
    while (*a && *a == *b) {
        a++;
        b++;
    }
    return *a == *b;
}

static void fail(const char *what) {
    out_str("FAIL ");
    out_str(what);
    out_char('\n');
    failures++;
}

/* ---- The policy checks: misaligned inputs, status names ------------------------------
 *
 * What the random cases never draw, fixed here so that every image runs it: the refusal of
 * a misaligned config, sun message and rate message (the cases misalign only the output),
 * every combination of NULL and misaligned pointers, and the status names, unknown values
 * included. Without them, those checks and the unknown
 * name would be library code that no run on a target executes (the object-code coverage of
 * docs/verification.md, "Object code on the Cortex-M4F", reads this program's run there).
 *
 * The policy (docs/input-policy.md, include/sunsafepoint.h): a pointer not aligned to its
 * struct (_Alignof: 8 bytes, or 4 where the ABI aligns doubles to 4, as on i686) gets
 * SUNSAFEPOINT_STATUS_MISALIGNED_POINTER and nothing is read or written. Each pointer is
 * misaligned alone, by each of 1 to 7 bytes that is not a multiple of that alignment (4:
 * where a struct of doubles lands in memory aligned for 32-bit words only), holding a copy
 * of what the same call, aligned, acts on (an update accepts it; a reset accepts it, or
 * refuses it and so clears resetState), so that the alignment alone makes the difference;
 * and nothing may change: not the misplaced copy, nor the output message, nor the config,
 * byte for byte. */

/* Room for any struct of the header 1 to 7 bytes past an 8-byte boundary. */
static union {
    SunSafePointConfig config;
    NavAttMsgPayload nav;
    IMUSensorBodyMsgPayload imu;
    AttGuidMsgPayload out;
} misplaced_room[2];
#define MISPLACED_BYTES (sizeof misplaced_room)

static int same_bytes(const void *a, const void *b, size_t n) {
    const unsigned char *x = a, *y = b;
    size_t i;
    for (i = 0; i < n; i++) {
        if (x[i] != y[i]) return 0;
    }
    return 1;
}

/* Copies n bytes of `value` to `offset` bytes past the room's 8-byte aligned start, the rest
 * of the room 0x5A, and returns where it went; `snapshot` receives the whole room. */
static unsigned char *misplace(const void *value, size_t n, size_t offset, unsigned char snapshot[MISPLACED_BYTES]) {
    unsigned char *room = (unsigned char *)(void *)misplaced_room;
    memset(room, 0x5A, MISPLACED_BYTES);
    memcpy(room + offset, value, n);
    memcpy(snapshot, room, MISPLACED_BYTES);
    return room + offset;
}

static int room_unchanged(const unsigned char snapshot[MISPLACED_BYTES]) {
    return same_bytes(misplaced_room, snapshot, MISPLACED_BYTES);
}

static void policy_result(const char *function, const char *what, int ok) {
    out_str("policy check ");
    out_str(function);
    out_str(", ");
    out_str(what);
    out_str(ok ? ": PASSED\n" : ": FAILED\n");
    if (!ok) failures++;
}

/* A reset config and messages that an update accepts (memo check 1's axis, heading and body
 * rate), and the output message filled with 0xA5 bytes, which a refused update must leave
 * so. */
struct policy_inputs {
    SunSafePointConfig config;
    UpdateInputs in;
    AttGuidMsgPayload out;
};

static int policy_inputs_prepare(struct policy_inputs *p) {
    static const double s[3] = {1.0, 0.0, 0.0}, omega_BN_B[3] = {0.01, 0.50, -0.20};
    memset(&p->config, 0, sizeof p->config);
    p->config.sHatBdyCmd[2] = 1.0;
    p->config.minUnitMag = 0.1;
    p->config.omega_RN_B[2] = 0.1;
    update_inputs_fill(&p->in, s, omega_BN_B);
    memset(&p->out, 0xA5, sizeof p->out);
    return SunSafePoint_reset(&p->config, 0) == SUNSAFEPOINT_STATUS_OK;
}

enum { MISPLACED_CONFIG, MISPLACED_SUN, MISPLACED_RATE };

/* The alignment of each struct as this compiler lays it out (C99 has no _Alignof). */
struct config_alignment { char c; SunSafePointConfig t; };
struct nav_alignment { char c; NavAttMsgPayload t; };
struct imu_alignment { char c; IMUSensorBodyMsgPayload t; };
#define CONFIG_ALIGNMENT offsetof(struct config_alignment, t)

/* Whether `offset` bytes past an aligned address misalign the argument `which`. */
static int misaligns(int through_nav, int which, size_t offset) {
    size_t alignment = which == MISPLACED_CONFIG ? CONFIG_ALIGNMENT
                       : (which == MISPLACED_SUN || through_nav) ? offsetof(struct nav_alignment, t)
                                                                 : offsetof(struct imu_alignment, t);
    return offset % alignment != 0;
}

/* Whether one update through the entry point `through_nav` chooses, with argument `which`
 * misplaced by `offset` bytes and every other one as prepared, returned
 * SUNSAFEPOINT_STATUS_MISALIGNED_POINTER and changed nothing; and whether the same call,
 * all aligned, is accepted (status OK). */
static int misaligned_update_refused(int through_nav, int which, size_t offset) {
    struct policy_inputs p, before, aligned;
    unsigned char snapshot[MISPLACED_BYTES];
    SunSafePointConfig *config = &p.config;
    const NavAttMsgPayload *sun = &p.in.sun, *nav = &p.in.nav;
    const IMUSensorBodyMsgPayload *imu = &p.in.imu;
    int32_t status;
    if (!policy_inputs_prepare(&p)) return 0;
    aligned = p;
    if (update_call(&aligned.config, through_nav, &aligned.in.sun, &aligned.in.nav, &aligned.in.imu, &aligned.out) !=
        SUNSAFEPOINT_STATUS_OK)
        return 0;
    if (which == MISPLACED_CONFIG) {
        config = (SunSafePointConfig *)(void *)misplace(&p.config, sizeof p.config, offset, snapshot);
    } else if (which == MISPLACED_SUN) {
        sun = (const NavAttMsgPayload *)(const void *)misplace(&p.in.sun, sizeof p.in.sun, offset, snapshot);
    } else if (through_nav) {
        nav = (const NavAttMsgPayload *)(const void *)misplace(&p.in.nav, sizeof p.in.nav, offset, snapshot);
    } else {
        imu = (const IMUSensorBodyMsgPayload *)(const void *)misplace(&p.in.imu, sizeof p.in.imu, offset, snapshot);
    }
    memcpy(&before, &p, sizeof p); /* the padding too */
    status = update_call(config, through_nav, sun, nav, imu, &p.out);
    return status == SUNSAFEPOINT_STATUS_MISALIGNED_POINTER && room_unchanged(snapshot) &&
           same_bytes(&p, &before, sizeof p);
}

/* Whether an update through the entry point `through_nav` chooses, with its four pointers
 * (config, sun message, rate message, output message) each usable, NULL or misaligned (one
 * byte past a usable one) as `faults` says (two bits each, in argument order: 0 usable,
 * 1 NULL, 2 misaligned), returned the status of the first at fault and changed nothing. */
static int pointer_faults_refused(int through_nav, unsigned faults) {
    struct policy_inputs p, before;
    void *pointer[4];
    int32_t expected = SUNSAFEPOINT_STATUS_OK, status;
    int k;
    if (!policy_inputs_prepare(&p)) return 0;
    pointer[0] = &p.config;
    pointer[1] = &p.in.sun;
    pointer[2] = through_nav ? (void *)&p.in.nav : (void *)&p.in.imu;
    pointer[3] = &p.out;
    for (k = 0; k < 4; k++) {
        unsigned fault = (faults >> (2 * k)) & 3u;
        if (fault == 1u) pointer[k] = NULL;
        if (fault == 2u) pointer[k] = (unsigned char *)pointer[k] + 1;
        if (expected == SUNSAFEPOINT_STATUS_OK && fault != 0u)
            expected = fault == 1u ? SUNSAFEPOINT_STATUS_NULL_POINTER : SUNSAFEPOINT_STATUS_MISALIGNED_POINTER;
    }
    memcpy(&before, &p, sizeof p);
    status = update_call(pointer[0], through_nav, pointer[1], pointer[2], pointer[2], pointer[3]);
    return status == expected && same_bytes(&p, &before, sizeof p);
}

/* Whether a reset of a misplaced copy of `config` returned
 * SUNSAFEPOINT_STATUS_MISALIGNED_POINTER and wrote nothing, for each offset 1 to 7 that
 * misaligns it, where
 * the same reset of the aligned config returns `aligned_status`. */
static int misaligned_reset_refused(const SunSafePointConfig *config, int32_t aligned_status) {
    SunSafePointConfig aligned = *config;
    unsigned char snapshot[MISPLACED_BYTES];
    size_t offset;
    int ok = SunSafePoint_reset(&aligned, 0) == aligned_status;
    for (offset = 1; offset < 8; offset++) {
        SunSafePointConfig *misplaced;
        if (offset % CONFIG_ALIGNMENT == 0) continue;
        misplaced = (SunSafePointConfig *)(void *)misplace(config, sizeof *config, offset, snapshot);
        ok &= SunSafePoint_reset(misplaced, 0) == SUNSAFEPOINT_STATUS_MISALIGNED_POINTER && room_unchanged(snapshot);
    }
    return ok;
}

#define STATUS_NAMED(constant) {constant, #constant}

static void policy_checks(void) {
    static const char *const argument[3] = {"config", "sun message", "rate message"};
    /* Each status constant with its name as the header spells it. */
    static const struct {
        int32_t status;
        const char *name;
    } named[] = {
        STATUS_NAMED(SUNSAFEPOINT_STATUS_OK),
        STATUS_NAMED(SUNSAFEPOINT_STATUS_NULL_POINTER),
        STATUS_NAMED(SUNSAFEPOINT_STATUS_NOT_RESET),
        STATUS_NAMED(SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS),
        STATUS_NAMED(SUNSAFEPOINT_STATUS_INVALID_PARAMETER),
        STATUS_NAMED(SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR),
        STATUS_NAMED(SUNSAFEPOINT_STATUS_NONFINITE_BODY_RATE),
        STATUS_NAMED(SUNSAFEPOINT_STATUS_NONFINITE_OUTPUT),
        STATUS_NAMED(SUNSAFEPOINT_STATUS_MISALIGNED_POINTER),
    };
    /* No status: the neighbours of the range 0-8, values whose low byte or low half is a
     * status (a name looked up by a truncated value would be wrong), the extremes. */
    static const int32_t unknown[] = {-1, 9, 10, 255, 256, 0x108, 0x10002, -0x7ffffff8, INT32_MAX, INT32_MIN};
    SunSafePointConfig config;
    size_t i, offset;
    int which, through_nav, ok;

    for (which = MISPLACED_CONFIG; which <= MISPLACED_RATE; which++) {
        for (through_nav = 0; through_nav < 2; through_nav++) {
            ok = 1;
            for (offset = 1; offset < 8; offset++) {
                if (misaligns(through_nav, which, offset)) ok &= misaligned_update_refused(through_nav, which, offset);
            }
            policy_result(through_nav ? "SunSafePoint_updateNav" : "SunSafePoint_update", argument[which], ok);
        }
    }

    /* Every combination of usable, NULL and misaligned pointers but all usable: 80 a call. */
    for (through_nav = 0; through_nav < 2; through_nav++) {
        unsigned faults;
        ok = 1;
        for (faults = 1; faults < 256; faults++) {
            if ((faults & 0x55u & (faults >> 1)) == 0u) ok &= pointer_faults_refused(through_nav, faults);
        }
        policy_result(through_nav ? "SunSafePoint_updateNav" : "SunSafePoint_update",
                      "each combination of NULL and misaligned pointers", ok);
    }

    /* A reset that would succeed (and write the normalised axis, eHat180_B, resetState) and
     * one that would fail (and clear resetState). */
    memset(&config, 0, sizeof config);
    config.sHatBdyCmd[2] = 2.0;
    policy_result("SunSafePoint_reset", "config", misaligned_reset_refused(&config, SUNSAFEPOINT_STATUS_OK));
    config.sHatBdyCmd[2] = 1.0;
    config.minUnitMag = -1.0;
    config.resetState = SUNSAFEPOINT_RESET_DONE;
    policy_result("SunSafePoint_reset", "config of a failing reset",
                  misaligned_reset_refused(&config, SUNSAFEPOINT_STATUS_INVALID_PARAMETER));

    ok = 1;
    for (i = 0; i < sizeof named / sizeof named[0]; i++) {
        const char *name = SunSafePoint_statusName(named[i].status);
        ok &= name != NULL && same_string(name, named[i].name);
    }
    policy_result("SunSafePoint_statusName", "each status", ok);
    ok = 1;
    for (i = 0; i < sizeof unknown / sizeof unknown[0]; i++) {
        const char *name = SunSafePoint_statusName(unknown[i]);
        ok &= name != NULL && same_string(name, "SUNSAFEPOINT_STATUS_UNKNOWN");
    }
    policy_result("SunSafePoint_statusName", "values that are no status", ok);
}

/* ---- Fixed headings ------------------------------------------------------------------
 *
 * Headings the random cases are unlikely to draw, each with what it exercises, hashed like
 * a case (the line "heading N HASH"), so that each processor's bits are compared with the
 * host's there too:
 * 0. s = (1.5, b, 0) with |s|² = 2.25 + b², whose square root by Newton's iteration on the
 *    fused multiply-add (newton_sqrt, the PowerPC's) rounds one double low before the
 *    correction to the neighbour above; found by searching such sums. */
static void fixed_headings(void) {
    static const uint64_t headings[][3] = {
        {0x3ff8000000000000ULL, 0x3fe5f483ca55f82cULL, 0},
    };
    size_t i;
    for (i = 0; i < sizeof headings / sizeof headings[0]; i++) {
        struct policy_inputs p;
        double s[3], omega_BN_B[3] = {0.01, 0.50, -0.20};
        int k;
        int32_t status;
        uint64_t h = FNV_OFFSET;
        for (k = 0; k < 3; k++) s[k] = from_bits(headings[i][k]);
        if (!policy_inputs_prepare(&p)) fail("fixed headings: the reset failed");
        status = update_from(&p.config, 0, s, omega_BN_B, &p.out);
        h = hash_u64(h, (uint64_t)(uint32_t)status);
        h = hash_output(h, &p.out);
        out_str("heading ");
        out_dec((uint32_t)i);
        out_char(' ');
        out_hex(h);
        out_char('\n');
    }
}

/* ---- The PRNG and what it draws (each draw in a statement of its own) --------------- */

static uint64_t rng_state = 0x5d5b1f0a2c8e4b67ULL;

static uint64_t next64(void) {
    uint64_t x = rng_state;
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    rng_state = x;
    return x;
}

/* Uniform in [0, n). */
static uint32_t below(uint32_t n) {
    uint64_t r = next64();
    return (uint32_t)(r >> 32) % n;
}

/* Uniform in [0, 1), 53 random bits. */
static double uniform01(void) {
    uint64_t r = next64();
    return (double)(r >> 11) * (1.0 / 9007199254740992.0);
}

static double signed_unit(void) {
    double u = uniform01();
    return 2.0 * u - 1.0;
}

static double with_random_sign(double x) {
    uint32_t sign = below(2);
    return sign ? -x : x;
}

/* A random magnitude in binade k (2^k <= x < 2^(k+1) for normal k >= -1022; a random
 * subnormal of that scale below), positive. */
static double in_binade(int k) {
    uint64_t mantissa = next64() >> 12;
    if (k >= -1022) return from_bits(((uint64_t)(k + 1023) << 52) | mantissa);
    return from_bits((mantissa | (1ULL << 52)) >> (-1022 - k));
}

/* A magnitude from any binade in [lo, hi], random sign. */
static double any_scale(int lo, int hi) {
    int k = lo + (int)below((uint32_t)(hi - lo + 1));
    double x = in_binade(k);
    return with_random_sign(x);
}

/* 2^k exactly, k in [-1074, 1023]. */
static double pow2(int k) {
    if (k >= -1022) return from_bits((uint64_t)(k + 1023) << 52);
    return from_bits(1ULL << (k + 1074));
}

static const uint64_t SPECIAL[] = {
    0x0000000000000000ULL, /* +0 */
    0x8000000000000000ULL, /* -0 */
    0x0000000000000001ULL, /* smallest subnormal */
    0x800fffffffffffffULL, /* -largest subnormal */
    0x0010000000000000ULL, /* smallest normal */
    0x7fefffffffffffffULL, /* largest finite */
    0xffefffffffffffffULL, /* -largest finite */
    0x3ff0000000000000ULL, /* 1 */
    0x7ff0000000000000ULL, /* +inf */
    0xfff0000000000000ULL, /* -inf */
    0x7ff8000000000000ULL, /* quiet NaN */
    0xfff8000000000000ULL, /* -quiet NaN */
    0x7ff0000000000001ULL, /* signalling NaN */
    0x7ff4000000000000ULL, /* signalling NaN */
    0xfff00000deadbeefULL, /* -signalling NaN with payload */
    0x7ffc00000000cafeULL, /* quiet NaN with payload */
};
#define SPECIAL_FINITE 8 /* the first 8 are finite */
#define SPECIAL_COUNT (sizeof SPECIAL / sizeof SPECIAL[0])

static double special(void) { return from_bits(SPECIAL[below(SPECIAL_COUNT)]); }
static double special_finite(void) { return from_bits(SPECIAL[below(SPECIAL_FINITE)]); }
static double special_nonfinite(void) { return from_bits(SPECIAL[SPECIAL_FINITE + below(SPECIAL_COUNT - SPECIAL_FINITE)]); }

static void random_direction(double v[3]) {
    int i;
    for (i = 0; i < 3; i++) v[i] = signed_unit();
}

static void scale_vec(double v[3], double factor) {
    int i;
    for (i = 0; i < 3; i++) v[i] *= factor;
}

/* A vector of any kind: moderate, any scale, subnormal, special values, raw bit patterns. */
static void random_vector(double v[3], double moderate) {
    uint32_t kind = below(100);
    int i;
    random_direction(v);
    if (kind < 55) {
        scale_vec(v, moderate);
    } else if (kind < 62) {
        v[0] = v[1] = v[2] = 0.0;
    } else if (kind < 72) {
        for (i = 0; i < 3; i++) v[i] = any_scale(-1074, 1023);
    } else if (kind < 77) {
        for (i = 0; i < 3; i++) v[i] = any_scale(-1074, -1023); /* subnormal */
    } else if (kind < 84) {
        double huge = from_bits(0x7fefffffffffffffULL) * (0.5 + 0.5 * uniform01());
        for (i = 0; i < 3; i++) v[i] = with_random_sign(huge);
    } else if (kind < 88) {
        for (i = 0; i < 3; i++) v[i] = special_finite();
    } else if (kind < 96) {
        scale_vec(v, moderate);
        v[below(3)] = special_nonfinite();
    } else {
        for (i = 0; i < 3; i++) v[i] = from_bits(next64());
    }
}

/* A threshold: mostly ordinary, sometimes negative, huge, subnormal or not finite. */
static double random_threshold(double ordinary) {
    uint32_t kind = below(100);
    double u = uniform01();
    if (kind < 30) return 0.0;
    if (kind < 70) return u * ordinary;
    if (kind < 78) return in_binade((int)below(2098) - 1074);
    if (kind < 80) return -u * ordinary - 1e-300;
    if (kind < 86) return u * 4.0;
    if (kind < 89) return special();
    return ordinary;
}

static double random_rate(void) {
    uint32_t kind = below(100);
    if (kind < 40) return 0.0;
    if (kind < 82) return signed_unit() * 0.2;
    if (kind < 92) return any_scale(-1074, 1023);
    if (kind < 98) return with_random_sign(from_bits(0x7fefffffffffffffULL) * (0.5 + 0.5 * uniform01()));
    return special();
}

/* ---- The cases ------------------------------------------------------------------------ */

enum { BRANCH_NORMAL, BRANCH_NO_SUN, BRANCH_ALIGNED, BRANCH_OPPOSED, BRANCH_SPIN, BRANCHES };
static const char *const BRANCH_NAMES[BRANCHES] = {"normal", "no-sun", "aligned", "opposed", "spin"};

/* Status values 0 (SUNSAFEPOINT_STATUS_OK) to 8 (SUNSAFEPOINT_STATUS_MISALIGNED_POINTER). */
#define STATUSES 9
static uint32_t reset_counts[STATUSES], update_counts[STATUSES], branch_counts[BRANCHES], edited_ok, edited_refused;
static int tracing;

static void trace_value(const char *name, double x) {
    if (!tracing) return;
    out_str("    ");
    out_str(name);
    out_str(" = 0x");
    out_hex(bits_of(x));
    out_str("  ");
    out_flush();
    platform_write_decimal(x);
    out_char('\n');
}

static void trace_vec(const char *name, const double v[3]) {
    static const char *const suffix[3] = {"[0]", "[1]", "[2]"};
    char label[64];
    size_t n = 0;
    int i;
    while (name[n]) n++;
    if (!tracing || n + 4 > sizeof label) return;
    for (i = 0; i < 3; i++) {
        memcpy(label, name, n);
        memcpy(label + n, suffix[i], 4);
        trace_value(label, v[i]);
    }
}

static void trace_config(const char *what, const SunSafePointConfig *c) {
    if (!tracing) return;
    out_str("  config ");
    out_str(what);
    out_str(":\n");
    trace_vec("sHatBdyCmd", c->sHatBdyCmd);
    trace_value("minUnitMag", c->minUnitMag);
    trace_value("smallAngle", c->smallAngle);
    trace_vec("omega_RN_B", c->omega_RN_B);
    trace_value("sunAxisSpinRate", c->sunAxisSpinRate);
    trace_vec("eHat180_B", c->eHat180_B);
    trace_value("sunAngleErr", c->sunAngleErr);
    trace_vec("sunMnvrVec", c->sunMnvrVec);
    out_str("    resetState = 0x");
    out_hex(c->resetState);
    out_char('\n');
}

static void trace_status(const char *what, int32_t status) {
    if (!tracing) return;
    out_str("  ");
    out_str(what);
    out_str(" -> ");
    out_str(SunSafePoint_statusName(status));
    out_char('\n');
}

static void random_config(SunSafePointConfig *c) {
    uint32_t kind = below(100);
    int i;
    random_direction(c->sHatBdyCmd);
    if (kind < 40) {
        scale_vec(c->sHatBdyCmd, pow2((int)below(9) - 4));
    } else if (kind < 52) { /* a body axis, either sign */
        c->sHatBdyCmd[0] = c->sHatBdyCmd[1] = c->sHatBdyCmd[2] = 0.0;
        c->sHatBdyCmd[below(3)] = with_random_sign(pow2((int)below(5) - 2));
    } else if (kind < 64) { /* near b1: eq. (9)'s side of the 0.1 test, or eq. (8)'s */
        c->sHatBdyCmd[0] = with_random_sign(1.0);
        c->sHatBdyCmd[1] *= 0.15;
        c->sHatBdyCmd[2] *= 0.15;
    } else if (kind < 72) {
        scale_vec(c->sHatBdyCmd, any_scale(-1074, 1023));
    } else if (kind < 78) { /* norms about 0.1 */
        scale_vec(c->sHatBdyCmd, 0.04 + 0.08 * uniform01());
    } else if (kind < 81) {
        c->sHatBdyCmd[below(3)] = special();
    } else if (kind < 85) {
        for (i = 0; i < 3; i++) c->sHatBdyCmd[i] = from_bits(next64());
    } /* else a random direction as drawn */
    c->minUnitMag = random_threshold(0.5);
    c->smallAngle = random_threshold(0.2);
    for (i = 0; i < 3; i++) c->omega_RN_B[i] = random_rate();
    c->sunAxisSpinRate = random_rate();
    /* The state and telemetry fields hold leftovers, which reset and update overwrite or
     * keep; sunAngleErr starts negative, so that an update that sets it shows. */
    for (i = 0; i < 3; i++) c->eHat180_B[i] = from_bits(next64());
    for (i = 0; i < 3; i++) c->sunMnvrVec[i] = signed_unit();
    c->sunAngleErr = -1.0 - uniform01();
    c->resetState = (uint32_t)next64();
}

/* An in-place edit after reset: thresholds, rates, axes, state. */
static void edit_config(SunSafePointConfig *c) {
    uint32_t what = below(11);
    uint32_t i = below(3);
    switch (what) {
    case 0: c->minUnitMag = random_threshold(0.5); break;
    case 1: c->smallAngle = random_threshold(0.2); break;
    case 2: c->omega_RN_B[i] = random_rate(); break;
    case 3: c->sunAxisSpinRate = random_rate(); break;
    case 4: c->sHatBdyCmd[i] = from_bits(bits_of(c->sHatBdyCmd[i]) ^ (1ULL << below(64))); break;
    case 5: c->sHatBdyCmd[i] = -c->sHatBdyCmd[i]; break;
    case 6: c->eHat180_B[i] = from_bits(bits_of(c->eHat180_B[i]) ^ (1ULL << below(64))); break;
    case 7: c->sHatBdyCmd[i] = special(); break;
    case 8: c->resetState ^= 1u << below(32); break;
    case 9: c->sunAngleErr = special(); break;
    default: c->minUnitMag = random_threshold(0.5); c->smallAngle = random_threshold(0.2); break;
    }
}

/* A sun heading; those near the commanded axis only where it is finite (after a successful
 * reset, a unit vector unless edited since), so that no NaN is ever computed here (NaN
 * arithmetic may give different bit patterns on different processors). */
static void random_sun(double s[3], const SunSafePointConfig *c, int reset_ok) {
    int axis_usable = reset_ok && is_finite(c->sHatBdyCmd[0]) && is_finite(c->sHatBdyCmd[1]) && is_finite(c->sHatBdyCmd[2]);
    uint32_t kind = axis_usable ? below(100) : below(40);
    double m = pow2((int)below(17) - 8);
    int i;
    random_direction(s);
    if (kind < 22) { /* ordinary */
        scale_vec(s, m);
    } else if (kind < 30) { /* any size: scaled, subnormal, near overflow, raw bits */
        random_vector(s, m);
    } else if (kind < 34) {
        scale_vec(s, any_scale(-1074, 1023));
    } else if (kind < 40) { /* shorter than an ordinary minUnitMag */
        scale_vec(s, 0.5 * uniform01() * (is_finite(c->minUnitMag) ? c->minUnitMag : 0.1));
    } else if (kind < 58) { /* near +sHatBdyCmd or near -sHatBdyCmd */
        double along = kind < 49 ? m : -m, across = m * pow2(-(int)below(60)) * uniform01();
        for (i = 0; i < 3; i++) s[i] = c->sHatBdyCmd[i] * along + s[i] * across;
    } else if (kind < 66) { /* exactly along +sHatBdyCmd or -sHatBdyCmd, any scale */
        double along = kind < 62 ? pow2((int)below(2098) - 1074) : -pow2((int)below(2098) - 1074);
        for (i = 0; i < 3; i++) s[i] = c->sHatBdyCmd[i] * along;
    } else if (kind < 72) { /* the axis perturbed by a few ulps, either sign */
        double sign = kind < 69 ? 1.0 : -1.0;
        for (i = 0; i < 3; i++) s[i] = from_bits(bits_of(sign * c->sHatBdyCmd[i]) + below(5)) * m;
    } else if (kind < 80) {
        for (i = 0; i < 3; i++) s[i] = any_scale(-1074, 1023);
    } else if (kind < 85) {
        s[below(3)] = special_nonfinite();
    } else {
        scale_vec(s, m);
    }
}

/* Counts the branch an accepted update took, from what it wrote. */
static void count_branch(const SunSafePointConfig *before, const SunSafePointConfig *after,
                         const AttGuidMsgPayload *out) {
    static const double zero[3] = {0.0, 0.0, 0.0};
    int sigma_zero = out->sigma_BR[0] == 0.0 && out->sigma_BR[1] == 0.0 && out->sigma_BR[2] == 0.0;
    int sun_used = before->sunAngleErr < 0.0 && after->sunAngleErr >= 0.0;
    if (!sun_used && bits_of(after->sunAngleErr) == bits_of(before->sunAngleErr) && sigma_zero &&
        same_vec(out->omega_RN_B, before->omega_RN_B)) {
        branch_counts[BRANCH_NO_SUN]++;
    }
    if (!sun_used) return;
    if (sigma_zero) {
        branch_counts[BRANCH_ALIGNED]++;
    } else {
        double minus[3];
        int i;
        for (i = 0; i < 3; i++) minus[i] = -before->eHat180_B[i];
        if (same_vec(after->sunMnvrVec, before->eHat180_B) || same_vec(after->sunMnvrVec, minus)) {
            branch_counts[BRANCH_OPPOSED]++;
        } else {
            branch_counts[BRANCH_NORMAL]++;
        }
    }
    if (!same_vec(out->omega_RN_B, zero)) branch_counts[BRANCH_SPIN]++;
}

static uint64_t run_case(long index) {
    SunSafePointConfig config;
    NavAttMsgPayload sun, rate_nav;
    IMUSensorBodyMsgPayload rate_imu;
    AttGuidMsgPayload out;
    uint64_t h = FNV_OFFSET;
    int32_t status;
    int reset_ok, edited = 0, updates, u, i;

    memset(&config, 0, sizeof config);
    random_config(&config);
    trace_config("before reset", &config);
    if (below(100) < 3) {
        status = SunSafePoint_reset(NULL, 0);
        if (status != SUNSAFEPOINT_STATUS_NULL_POINTER) fail("reset(NULL)");
        reset_counts[SUNSAFEPOINT_STATUS_NULL_POINTER]++;
    }
    if (below(100) < 4) {
        status = SUNSAFEPOINT_STATUS_NOT_RESET; /* never reset: updates must refuse */
        if (config.resetState == SUNSAFEPOINT_RESET_DONE) config.resetState = 0;
        trace_status("no reset", status);
    } else {
        status = SunSafePoint_reset(&config, (uint64_t)index);
        reset_counts[status >= 0 && status < STATUSES ? status : 0]++;
        trace_status("reset", status);
    }
    reset_ok = status == SUNSAFEPOINT_STATUS_OK;
    h = hash_u64(h, (uint64_t)(uint32_t)status);
    h = hash_config(h, &config);
    trace_config("after reset", &config);
    if (reset_ok && below(100) < 25) {
        edit_config(&config);
        edited = 1;
        trace_config("edited in place", &config);
    }

    updates = 1 + (int)below(3);
    for (u = 0; u < updates; u++) {
        SunSafePointConfig before = config;
        AttGuidMsgPayload out_before;
        unsigned char misplaced_snapshot[MISPLACED_BYTES];
        /* bad_arg 1-4: that argument NULL; 5: the output message misaligned. */
        uint32_t nav = below(2), bad_arg = below(100) < 4 ? 1 + below(5) : 0;
        AttGuidMsgPayload *out_arg = bad_arg == 4 ? NULL : &out;
        double omega[3];
        random_sun(sun.vehSunPntBdy, &config, reset_ok);
        random_vector(omega, 0.5);
        /* The fields the update does not read hold random bits. */
        sun.timeTag = from_bits(next64());
        for (i = 0; i < 3; i++) sun.sigma_BN[i] = from_bits(next64());
        for (i = 0; i < 3; i++) sun.omega_BN_B[i] = from_bits(next64());
        memset(&rate_nav, 0, sizeof rate_nav);
        memset(&rate_imu, 0, sizeof rate_imu);
        for (i = 0; i < 3; i++) {
            rate_imu.AngVelBody[i] = omega[i];
            rate_nav.omega_BN_B[i] = omega[i];
            rate_imu.DVFrameBody[i] = from_bits(next64());
            rate_nav.vehSunPntBdy[i] = from_bits(next64());
        }
        for (i = 0; i < 3; i++) {
            out.sigma_BR[i] = from_bits(next64());
            out.omega_BR_B[i] = from_bits(next64());
            out.omega_RN_B[i] = from_bits(next64());
            out.domega_RN_B[i] = from_bits(next64());
        }
        out_before = out;
        if (tracing) {
            out_str(nav ? "  update through SunSafePoint_updateNav" : "  update through SunSafePoint_update");
            if (bad_arg) {
                out_str(bad_arg == 5 ? ", misaligned output" : ", NULL argument ");
                if (bad_arg < 5) out_dec(bad_arg);
            }
            out_str(":\n");
            trace_vec("vehSunPntBdy", sun.vehSunPntBdy);
            trace_vec(nav ? "omega_BN_B" : "AngVelBody", omega);
        }
        if (bad_arg == 5) /* a copy of the output message one byte off its alignment */
            out_arg = (AttGuidMsgPayload *)(void *)misplace(&out, sizeof out, 1, misplaced_snapshot);
        status = update_call(bad_arg == 1 ? NULL : &config, (int)nav, bad_arg == 2 ? NULL : &sun,
                             bad_arg == 3 ? NULL : &rate_nav, bad_arg == 3 ? NULL : &rate_imu, out_arg);
        trace_status("update", status);
        if (status >= 0 && status < STATUSES) update_counts[status]++;
        if (bad_arg == 5) {
            if (!room_unchanged(misplaced_snapshot)) fail("an update wrote through a misaligned output");
            if (status != SUNSAFEPOINT_STATUS_MISALIGNED_POINTER) fail("a misaligned output was not refused");
        }
        if (status == SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR) {
            /* The heading is not finite: the memo's no-sun guidance, the telemetry kept. */
            for (i = 0; i < 3; i++) {
                if (bits_of(out.sigma_BR[i]) != 0 || bits_of(out.domega_RN_B[i]) != 0 ||
                    bits_of(out.omega_RN_B[i]) != bits_of(before.omega_RN_B[i]) ||
                    bits_of(out.omega_BR_B[i]) != bits_of(omega[i] - before.omega_RN_B[i]))
                    fail("a non-finite sun heading did not give the no-sun guidance");
            }
            if (!same_config(&config, &before)) fail("a non-finite sun heading changed the telemetry");
        } else if (status == SUNSAFEPOINT_STATUS_OK) {
            for (i = 0; i < 3; i++) {
                if (!is_finite(out.sigma_BR[i]) || !is_finite(out.omega_BR_B[i]) || !is_finite(out.omega_RN_B[i]) ||
                    !is_finite(out.domega_RN_B[i]))
                    fail("an accepted update wrote a value that is not finite");
            }
            count_branch(&before, &config, &out);
            if (edited) edited_ok++;
        } else {
            if (!same_output(&out, &out_before)) fail("a refused update wrote the output");
            if (!same_config(&config, &before)) fail("a refused update wrote the config");
            if (edited) edited_refused++;
        }
        if (tracing) {
            trace_vec("sigma_BR", out.sigma_BR);
            trace_vec("omega_BR_B", out.omega_BR_B);
            trace_vec("omega_RN_B", out.omega_RN_B);
            trace_vec("domega_RN_B", out.domega_RN_B);
            trace_config("after update", &config);
        }
        h = hash_u64(h, nav);
        h = hash_u64(h, (uint64_t)(uint32_t)status);
        h = hash_output(h, &out);
        h = hash_config(h, &config);
    }
    return h;
}

/* A decimal integer, optionally negative (no C library on bare metal). */
static long parse_long(const char *text) {
    long value = 0, sign = 1;
    if (*text == '-') {
        sign = -1;
        text++;
    }
    for (; *text >= '0' && *text <= '9'; text++) value = value * 10 + (*text - '0');
    return sign * value;
}

int cross_test_main(int argc, char **argv) {
    long verbose_case = argc > 1 ? parse_long(argv[1]) : -1;
    long cases = argc > 2 ? parse_long(argv[2]) : CASES;
    uint64_t all = FNV_OFFSET;
    long index;
    int i;

    if (SunSafePoint_version() != SUNSAFEPOINT_VERSION) fail("SunSafePoint_version() != SUNSAFEPOINT_VERSION");
    policy_checks();
    fixed_headings();

    for (index = 0; index < cases; index++) {
        uint64_t h;
        tracing = index == verbose_case;
        if (tracing) {
            out_str("case ");
            out_dec((uint32_t)index);
            out_str(" (values as bit patterns, and in decimal where the program has a C library):\n");
        }
        h = run_case(index);
        tracing = 0;
        all = hash_u64(all, h);
        out_dec((uint32_t)index);
        out_char(' ');
        out_hex(h);
        out_char('\n');
    }

    /* The set must keep covering every status and branch: none of these may be zero. */
    for (i = 0; i < STATUSES; i++) {
        if (update_counts[i] == 0) fail("a status no update returned");
    }
    if (reset_counts[SUNSAFEPOINT_STATUS_OK] == 0 || reset_counts[SUNSAFEPOINT_STATUS_NULL_POINTER] == 0 ||
        reset_counts[SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS] == 0 ||
        reset_counts[SUNSAFEPOINT_STATUS_INVALID_PARAMETER] == 0)
        fail("a status no reset returned");
    for (i = 0; i < BRANCHES; i++) {
        if (branch_counts[i] == 0) fail("a branch no case took");
    }
    if (edited_ok == 0 || edited_refused == 0) fail("no edited config accepted, or none refused");

    out_str("summary: update statuses");
    for (i = 0; i < STATUSES; i++) {
        out_char(' ');
        out_dec(update_counts[i]);
    }
    out_str("; reset statuses");
    for (i = 0; i < 5; i++) {
        out_char(' ');
        out_dec(reset_counts[i]);
    }
    out_str("; branches");
    for (i = 0; i < BRANCHES; i++) {
        out_char(' ');
        out_str(BRANCH_NAMES[i]);
        out_char('=');
        out_dec(branch_counts[i]);
    }
    out_str("; edited accepted ");
    out_dec(edited_ok);
    out_str(" refused ");
    out_dec(edited_refused);
    out_str("; all 0x");
    out_hex(all);
    out_char('\n');
    out_str(failures == 0 ? "END PASSED\n" : "END FAILED\n");
    out_flush();
    stack_checks();
    return failures;
}
