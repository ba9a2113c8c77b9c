/* What the two C benchmarks share: the branches, their precomputed inputs (the same in every
 * run), the three implementations' configuration and the check that they agree. */
#ifndef BENCH_INPUTS_H
#define BENCH_INPUTS_H

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "basilisk_module.h"
#include "../../tests/support/c/memo_transcription.h"
#include "sunsafepoint.h"

enum { INPUTS = 512 };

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

#endif
