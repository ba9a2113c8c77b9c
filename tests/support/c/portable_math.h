/* sqrt, atan, acos and tan in double precision from the four IEEE basic operations alone,
 * which every target rounds correctly: the C tests' expected values and their memo
 * transcription (memo_transcription.h) run on processors whose libm is unusable under QEMU
 * (LEON3 has none; glibc's PowerPC tan executes mffscrni, which qemu-ppc 7.2 rejects).
 * Accurate to a few units in the last place, as c_tests/support/portable_math.c measures
 * against the host's libm: far below the checks' 1e-12. Written to be read, not to be fast.
 * No header needed: bits through a union, NaN from 0/0 at run time. */
#ifndef SUNSAFEPOINT_PORTABLE_MATH_H
#define SUNSAFEPOINT_PORTABLE_MATH_H

#define PORTABLE_PI 3.14159265358979323846

typedef union {
    double value;
    unsigned long long bits;
} PortableDouble;

static inline double portable_fabs(double x) { return x < 0.0 ? -x : x; }

static inline double portable_nan(double x) { return (x - x) / (x - x); }

/* 2^k for -1022 <= k <= 1023. */
static inline double portable_pow2(int k) {
    PortableDouble p;
    p.bits = (unsigned long long)(k + 1023) << 52;
    return p.value;
}

/* The square root: x = m 2^(2k) with m in [1, 4), Newton's iteration on m from above
 * (quadratic: six steps take the start's 25 % to the last place), then 2^k exactly. */
static inline double portable_sqrt(double x) {
    PortableDouble d;
    double m, y, scale = 1.0;
    int e, i;
    if (x != x || x == 0.0 || x > 1.7976931348623157e308) return x; /* NaN, +-0, +inf */
    if (x < 0.0) return portable_nan(x);
    if (x < 2.2250738585072014e-308) { /* subnormal: 2^108 x is normal, its root 2^54 larger */
        x *= portable_pow2(108);
        scale = portable_pow2(-54);
    }
    d.value = x;
    e = (int)(d.bits >> 52) - 1023;
    if (e % 2 != 0) e -= 1; /* even, so that m = x / 2^e is in [1, 4) */
    d.bits = (d.bits & 0x000fffffffffffffULL) | ((unsigned long long)((int)(d.bits >> 52) - e) << 52);
    m = d.value;
    y = 0.5 * (m + 1.0);
    for (i = 0; i < 6; i++) y = 0.5 * (y + m / y);
    return y * portable_pow2(e / 2) * scale;
}

/* The arctangent: x itself where tiny, atan(a) = pi/2 - atan(1/a) above 1, then three halvings
 * atan(a) = 2 atan(a / (1 + sqrt(1 + a^2))) to |a| <= tan(pi/32) < 0.099, where the series
 * a - a^3/3 + ... - a^19/19 is exact to a^21/21 < 1e-21 relative. */
static inline double portable_atan(double x) {
    double a = portable_fabs(x), a2, sum, result, factor = 1.0;
    int k;
    if (x != x || a < 0x1p-30) return x; /* NaN; tiny: atan(x) = x to x^2/3 < 1e-18 relative */
    if (a > 1.0) return x < 0.0 ? -(0.5 * PORTABLE_PI - portable_atan(1.0 / a)) : 0.5 * PORTABLE_PI - portable_atan(1.0 / a);
    for (k = 0; k < 3; k++) {
        a = a / (1.0 + portable_sqrt(1.0 + a * a));
        factor *= 2.0;
    }
    a2 = a * a;
    sum = 0.0;
    for (k = 19; k >= 3; k -= 2) sum = a2 * ((k % 4 == 1 ? 1.0 : -1.0) / k + sum);
    result = factor * (a + a * sum);
    return x < 0.0 ? -result : result;
}

/* The arccosine on [-1, 1]: 2 atan(sqrt((1 - x) / (1 + x))); NaN outside. */
static inline double portable_acos(double x) {
    if (!(x >= -1.0 && x <= 1.0)) return portable_nan(x);
    if (x == -1.0) return PORTABLE_PI;
    return 2.0 * portable_atan(portable_sqrt((1.0 - x) / (1.0 + x)));
}

/* The tangent on |x| <= pi/4 (the memo's quarter angle of eq. 3), NaN outside: x where tiny, else the series of
 * tan(x/16), exact to its x^17 term (< 1e-20 relative), then four doublings
 * tan(2a) = 2 tan(a) / (1 - tan(a)^2). */
static inline double portable_tan(double x) {
    static const double coefficients[7] = {/* of a^3, a^5, ..., a^15 */
                                           1.0 / 3.0,
                                           2.0 / 15.0,
                                           17.0 / 315.0,
                                           62.0 / 2835.0,
                                           1382.0 / 155925.0,
                                           21844.0 / 6081075.0,
                                           929569.0 / 638512875.0};
    double a = x / 16.0, a2 = a * a, sum = 0.0, t;
    int k;
    if (!(portable_fabs(x) <= PORTABLE_PI / 4.0)) return portable_nan(x);
    if (portable_fabs(x) < 0x1p-30) return x; /* tan(x) = x to x^2/3 < 1e-18 relative */
    for (k = 6; k >= 0; k--) sum = a2 * (coefficients[k] + sum);
    t = a + a * sum;
    for (k = 0; k < 4; k++) t = 2.0 * t / (1.0 - t * t);
    return t;
}

#endif /* SUNSAFEPOINT_PORTABLE_MATH_H */
