/* A plain C transcription of the memo's equations (1)-(7), acos and tan as written: the
 * baseline for what a straightforward implementation costs (benches/), and the C checks'
 * independent evaluation of the memo (c_tests/memo/). Not accurate near 0 and pi.
 * Its square root, arccosine and tangent are MEMO_SQRT, MEMO_ACOS and MEMO_TAN: the C
 * library's sqrt, acos and tan unless the includer defines them first (the checks bind
 * them to portable_math.h, which runs on every target; the benchmarks keep the target's
 * libm, whose cost is the baseline).
 * It stores every output the equations define and nothing more: the message fields
 * sigma_BR, omega_BR_B, omega_RN_B, domega_RN_B and, as Basilisk and sunsafepoint keep them
 * in the config, the telemetry sunAngleErr (eq. 2's angle, with a usable sun heading) and
 * sunMnvrVec (eq. 1's unit axis, or eHat180_B, where a rotation is commanded). */
#ifndef MEMO_TRANSCRIPTION_H
#define MEMO_TRANSCRIPTION_H

#if !defined(MEMO_SQRT) || !defined(MEMO_ACOS) || !defined(MEMO_TAN)
#include <math.h>
#endif
#ifndef MEMO_SQRT
#define MEMO_SQRT sqrt
#endif
#ifndef MEMO_ACOS
#define MEMO_ACOS acos
#endif
#ifndef MEMO_TAN
#define MEMO_TAN tan
#endif

#ifndef M_PI /* strict ISO C (-std=c99, as the C tests are built) does not define it */
#define M_PI 3.14159265358979323846
#endif

typedef struct {
    double sHatBdyCmd[3], minUnitMag, smallAngle, omega_RN_B[3], sunAxisSpinRate, eHat180_B[3];
    double sunAngleErr, sunMnvrVec[3]; /* telemetry, written by memo_update */
} MemoConfig;

static inline double memo_dot(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

static inline void memo_update(MemoConfig *c, const double s[3], const double omega_BN_B[3], double sigma_BR[3],
                               double omega_BR_B[3], double omega_RN_B[3], double domega_RN_B[3]) {
    double sn = MEMO_SQRT(memo_dot(s, s));
    int i;
    sigma_BR[0] = sigma_BR[1] = sigma_BR[2] = 0.0;
    if (sn > c->minUnitMag) {
        double ct = memo_dot(s, c->sHatBdyCmd) / sn;
        double phi = MEMO_ACOS(ct > 1.0 ? 1.0 : (ct < -1.0 ? -1.0 : ct)); /* eq. (2) */
        c->sunAngleErr = phi;
        if (phi >= c->smallAngle) {
            double e[3], en, t = MEMO_TAN(phi / 4.0);
            if (M_PI - phi < c->smallAngle) {
                e[0] = c->eHat180_B[0], e[1] = c->eHat180_B[1], e[2] = c->eHat180_B[2];
            } else { /* eq. (1) */
                e[0] = s[1] * c->sHatBdyCmd[2] - s[2] * c->sHatBdyCmd[1];
                e[1] = s[2] * c->sHatBdyCmd[0] - s[0] * c->sHatBdyCmd[2];
                e[2] = s[0] * c->sHatBdyCmd[1] - s[1] * c->sHatBdyCmd[0];
            }
            en = MEMO_SQRT(memo_dot(e, e));
            if (en > 0.0) {
                double inverse = 1.0 / en;
                for (i = 0; i < 3; i++) e[i] *= inverse;
            }
            for (i = 0; i < 3; i++) {
                c->sunMnvrVec[i] = e[i];
                sigma_BR[i] = t * e[i]; /* eq. (3) */
            }
        }
        for (i = 0; i < 3; i++) omega_RN_B[i] = s[i] / sn * c->sunAxisSpinRate; /* eq. (4) */
    } else {
        for (i = 0; i < 3; i++) omega_RN_B[i] = c->omega_RN_B[i];
    }
    for (i = 0; i < 3; i++) {
        omega_BR_B[i] = omega_BN_B[i] - omega_RN_B[i]; /* eqs. (5), (7) */
        domega_RN_B[i] = 0.0;                          /* eq. (6) */
    }
}

#endif
