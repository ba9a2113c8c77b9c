#include "SunSafePointModule.h"

#include <cstring>

namespace {

void copy3(double to[3], const double from[3]) { std::memcpy(to, from, 3 * sizeof(double)); }

}  // namespace

SunSafePointModule::SunSafePointModule() = default;

void SunSafePointModule::SelfInit() {
    AttGuidMsg_C_init(&this->attGuidanceOutMsg);
    this->published = false;
    this->lastStatus = -1;
}

/* The library's parameter rule (SunSafePointConfig in sunsafepoint.h): the tuning
 * parameters take effect at the next update, so every step copies them in, as Basilisk's
 * module reads them at every update; sHatBdyCmd takes effect only at a reset, so only Reset
 * copies it in (a new sHatBdyCmd set between resets waits for the next Reset). */
void SunSafePointModule::copyTuningIn() {
    this->config.minUnitMag = this->minUnitMag;
    this->config.smallAngle = this->smallAngle;
    copy3(this->config.omega_RN_B, this->omega_RN_B);
    this->config.sunAxisSpinRate = this->sunAxisSpinRate;
}

/* As Basilisk 2.12.1: an unconnected input, then a commanded axis shorter than 0.1, raise
 * BasiliskError (bskLog at BSK_ERROR throws it). Parameters the library refuses beyond
 * that (non-finite values, negative thresholds) raise it too, naming the status. */
void SunSafePointModule::Reset(uint64_t currentSimNanos) {
    if (!NavAttMsg_C_isLinked(&this->sunDirectionInMsg)) {
        this->bskLogger.bskLog(BSK_ERROR, "Error: sunSafePoint.sunDirectionInMsg wasn't connected.");
    }
    if (!NavAttMsg_C_isLinked(&this->imuInMsg)) {
        this->bskLogger.bskLog(BSK_ERROR, "Error: sunSafePoint.imuInMsg wasn't connected.");
    }
    copy3(this->config.sHatBdyCmd, this->sHatBdyCmd);
    this->copyTuningIn();
    const int32_t status = SunSafePoint_reset(&this->config, currentSimNanos);
    if (status == SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS) {
        this->bskLogger.bskLog(BSK_ERROR,
                               "sunSafePoint %s: Reset refused (%s): sHatBdyCmd [%g, %g, %g] must be finite "
                               "with a norm of at least 0.1",
                               this->ModelTag.c_str(), SunSafePoint_statusName(status), this->sHatBdyCmd[0],
                               this->sHatBdyCmd[1], this->sHatBdyCmd[2]);
    } else if (status != SUNSAFEPOINT_STATUS_OK) {
        this->bskLogger.bskLog(BSK_ERROR,
                               "sunSafePoint %s: Reset refused (%s): minUnitMag and smallAngle must be finite "
                               "and non-negative, omega_RN_B and sunAxisSpinRate finite",
                               this->ModelTag.c_str(), SunSafePoint_statusName(status));
    }
    copy3(this->sHatBdyCmd, this->config.sHatBdyCmd);
    copy3(this->eHat180_B, this->config.eHat180_B);
    this->lastStatus = -1;
}

/* Reads both inputs as Basilisk's module does (an input linked but never written reads
 * as zeros, with the messaging layer's own error print), then computes the guidance. The
 * library's rule: on SUNSAFEPOINT_STATUS_OK and SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR (a
 * sun heading that is not finite: the no-sun guidance, the search rate) it wrote the
 * output, which is published; on every other status it wrote nothing, and the message
 * keeps its last value and time tag while the simulation goes on. */
void SunSafePointModule::UpdateState(uint64_t currentSimNanos) {
    const NavAttMsgPayload sun = NavAttMsg_C_read(&this->sunDirectionInMsg);
    const NavAttMsgPayload nav = NavAttMsg_C_read(&this->imuInMsg);
    this->copyTuningIn();
    AttGuidMsgPayload out{};
    const int32_t status = SunSafePoint_updateNav(&this->config, currentSimNanos, &sun, &nav, &out);
    const bool written = status == SUNSAFEPOINT_STATUS_OK || status == SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR;
    if (written) {
        this->sunAngleErr = this->config.sunAngleErr;
        copy3(this->sunMnvrVec, this->config.sunMnvrVec);
        this->attGuidanceOutBuffer = out;
        AttGuidMsg_C_write(&this->attGuidanceOutBuffer, &this->attGuidanceOutMsg, this->moduleID, currentSimNanos);
        this->published = true;
        this->publishedNanos = currentSimNanos;
    }
    if (status != this->lastStatus) {
        this->logChange(status, currentSimNanos);
        this->lastStatus = status;
    }
}

namespace {

/* What the user can do about a status that wrote nothing (short: with the rest, a log line
 * must fit BSKLogger's 255 characters). */
const char *remedy(int32_t status) {
    switch (status) {
    case SUNSAFEPOINT_STATUS_NOT_RESET:
        return "Reset with valid parameters";
    case SUNSAFEPOINT_STATUS_INVALID_COMMANDED_AXIS:
        return "Reset after fixing sHatBdyCmd";
    case SUNSAFEPOINT_STATUS_INVALID_PARAMETER:
        return "fix minUnitMag or smallAngle (used from the next update on)";
    case SUNSAFEPOINT_STATUS_NONFINITE_BODY_RATE:
        return "check the rate source of imuInMsg";
    case SUNSAFEPOINT_STATUS_NONFINITE_OUTPUT:
        return "check the body rate, omega_RN_B and sunAxisSpinRate";
    default:
        return "see sunsafepoint.h";
    }
}

}  // namespace

/* One log line when the condition changes (not at every step it lasts): what was
 * published, and what the user can do. */
void SunSafePointModule::logChange(int32_t status, uint64_t currentSimNanos) {
    const double t = static_cast<double>(currentSimNanos) * 1e-9;
    const char *tag = this->ModelTag.c_str();
    const char *name = SunSafePoint_statusName(status);
    if (status == SUNSAFEPOINT_STATUS_OK) {
        if (this->lastStatus != -1) {
            this->bskLogger.bskLog(BSK_INFORMATION,
                                   "sunSafePoint %s: %.3f s: update succeeds again (after %s); publishing the "
                                   "guidance from the sun heading",
                                   tag, t, SunSafePoint_statusName(this->lastStatus));
        }
    } else if (status == SUNSAFEPOINT_STATUS_NONFINITE_SUN_VECTOR) {
        this->bskLogger.bskLog(BSK_WARNING,
                               "sunSafePoint %s: %.3f s: sun heading not finite (%s); publishing the no-sun "
                               "guidance (search rate) until it is: check the sensor feeding sunDirectionInMsg",
                               tag, t, name);
    } else if (this->published) {
        this->bskLogger.bskLog(BSK_WARNING,
                               "sunSafePoint %s: %.3f s: update refused (%s); holding the guidance published at "
                               "%.3f s: %s",
                               tag, t, name, static_cast<double>(this->publishedNanos) * 1e-9, remedy(status));
    } else {
        this->bskLogger.bskLog(BSK_WARNING,
                               "sunSafePoint %s: %.3f s: update refused (%s); nothing published yet: %s", tag, t,
                               name, remedy(status));
    }
}
