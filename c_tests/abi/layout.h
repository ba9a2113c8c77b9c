/* The payload fields whose layout must match Basilisk's, and the table entry one
 * translation unit records for each. Included after either our header or Basilisk's
 * payload headers, which declare the same typedef names. */
#ifndef ABI_LAYOUT_H
#define ABI_LAYOUT_H

#include <stddef.h>

#define PAYLOAD_FIELDS(X)                 \
    X(NavAttMsgPayload, timeTag)          \
    X(NavAttMsgPayload, sigma_BN)         \
    X(NavAttMsgPayload, omega_BN_B)       \
    X(NavAttMsgPayload, vehSunPntBdy)     \
    X(IMUSensorBodyMsgPayload, DVFrameBody) \
    X(IMUSensorBodyMsgPayload, AccelBody) \
    X(IMUSensorBodyMsgPayload, DRFrameBody) \
    X(IMUSensorBodyMsgPayload, AngVelBody) \
    X(AttGuidMsgPayload, sigma_BR)        \
    X(AttGuidMsgPayload, omega_BR_B)      \
    X(AttGuidMsgPayload, omega_RN_B)      \
    X(AttGuidMsgPayload, domega_RN_B)

struct field_layout {
    const char *payload;
    const char *field;
    size_t offset;
    size_t size;
    const char *type; /* element type; arrays decay in _Generic, so "double *" is double[N] */
    size_t payload_size;
    size_t payload_align;
};

#define FIELD_TYPE(expr)                                                                            \
    _Generic((expr), double: "double", double *: "double *", float: "float", float *: "float *", \
             int: "int", int *: "int *", unsigned: "unsigned", unsigned *: "unsigned *",           \
             long: "long", long *: "long *", unsigned long: "unsigned long",                      \
             unsigned long *: "unsigned long *", default: "other")

#define FIELD_LAYOUT(T, f) \
    {#T, #f, offsetof(T, f), sizeof(((T *)0)->f), FIELD_TYPE(((T *)0)->f), sizeof(T), _Alignof(T)},

#define FIELD_COUNT(T, f) +1
enum { PAYLOAD_FIELD_COUNT = 0 PAYLOAD_FIELDS(FIELD_COUNT) };

extern const struct field_layout basilisk_layout[PAYLOAD_FIELD_COUNT];
extern const struct field_layout sunsafepoint_layout[PAYLOAD_FIELD_COUNT];

#endif /* ABI_LAYOUT_H */
