/* Our layouts, from include/sunsafepoint.h. */
#include "sunsafepoint.h"

#include "layout.h"

const struct field_layout sunsafepoint_layout[PAYLOAD_FIELD_COUNT] = {PAYLOAD_FIELDS(FIELD_LAYOUT)};
