/* Basilisk's layouts, from bsk-sdk's own payload headers. */
#include "NavAttMsgPayload.h"
#include "IMUSensorBodyMsgPayload.h"
#include "AttGuidMsgPayload.h"

#include "layout.h"

const struct field_layout basilisk_layout[PAYLOAD_FIELD_COUNT] = {PAYLOAD_FIELDS(FIELD_LAYOUT)};
