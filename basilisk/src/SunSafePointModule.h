/* Basilisk's sunSafePoint (2.12.1) as a C++ Basilisk module backed by the sunsafepoint
 * library. Python sees it as sunsafepoint_bsk.sunSafePoint.sunSafePoint, with Basilisk's
 * attribute and message names; the C++ class name is its own, so SWIG's type table, which
 * every Basilisk module in the process shares, never confuses it with Basilisk's module. */
#ifndef SUNSAFEPOINT_BSK_MODULE_H
#define SUNSAFEPOINT_BSK_MODULE_H

#include <stdint.h>

#include "architecture/_GeneralModuleFiles/sys_model.h"
#include "architecture/utilities/bskLogging.h"
#include "cMsgCInterface/AttGuidMsg_C.h"
#include "cMsgCInterface/NavAttMsg_C.h"
#include "sunsafepoint.h"

/*! Sun-safe-pointing attitude guidance: Basilisk's sunSafePoint, computed by sunsafepoint. */
class SunSafePointModule : public SysModel {
  public:
    SunSafePointModule();

    void SelfInit() override;
    void Reset(uint64_t currentSimNanos) override;
    void UpdateState(uint64_t currentSimNanos) override;

    double sHatBdyCmd[3] = {0.0, 0.0, 0.0};  //!< [-] commanded body axis to point at the sun; Reset normalises it
    double minUnitMag = 0.0;                  //!< [-] sun heading used only when its norm exceeds this
    double smallAngle = 0.0;                  //!< [rad] aligned/opposed threshold
    double omega_RN_B[3] = {0.0, 0.0, 0.0};  //!< [rad/s] search rate while no sun heading is available
    double sunAxisSpinRate = 0.0;             //!< [rad/s] spin rate about the sun heading
    double eHat180_B[3] = {0.0, 0.0, 0.0};   //!< [-] eigen-axis for the sun opposite sHatBdyCmd, set by Reset
    double sunAngleErr = 0.0;                 //!< [rad] telemetry: angle from sHatBdyCmd to the sun heading
    double sunMnvrVec[3] = {0.0, 0.0, 0.0};  //!< [-] telemetry: eigen-axis of the last correction

    NavAttMsg_C sunDirectionInMsg{};  //!< sun heading in vehSunPntBdy
    NavAttMsg_C imuInMsg{};           //!< body rate in omega_BN_B
    AttGuidMsg_C attGuidanceOutMsg{};  //!< attitude guidance output
    AttGuidMsgPayload attGuidanceOutBuffer{};  //!< last output published, held when an update is refused

    BSKLogger bskLogger;  //!< changes of condition logged here (warnings, recovery as information), Reset errors as errors

  private:
    /* The library's config: the tuning parameters are copied in from the members above
     * before each call, sHatBdyCmd before each Reset (the library's parameter rule), and
     * what the library writes (normalised axis, eHat180_B, telemetry) is copied back after
     * a successful call. */
    SunSafePointConfig config{};

    /* The status of the last update, -1 before the first since SelfInit or Reset: a
     * condition is logged when it starts, not at every step it lasts. */
    int32_t lastStatus = -1;
    bool published = false;      /* attGuidanceOutMsg written since SelfInit */
    uint64_t publishedNanos = 0;  /* [ns] when it was last written */

    void copyTuningIn();
    void logChange(int32_t status, uint64_t currentSimNanos);
};

#endif
