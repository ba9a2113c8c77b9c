/* Compares every payload field's offset, size and element type, and each payload's size and
 * alignment, between Basilisk's headers and ours; also checks that the listed fields tile
 * each struct exactly, so a field Basilisk has and the list lacks cannot go unnoticed.
 * Verifies: SSP-ABI-1
 */
#include <stdio.h>
#include <string.h>

#include "layout.h"

int main(void) {
    int failures = 0;
    size_t i, covered = 0;
    for (i = 0; i < PAYLOAD_FIELD_COUNT; i++) {
        const struct field_layout *b = &basilisk_layout[i], *o = &sunsafepoint_layout[i];
        int same = b->offset == o->offset && b->size == o->size && strcmp(b->type, o->type) == 0 &&
                   b->payload_size == o->payload_size && b->payload_align == o->payload_align;
        printf("%-24s %-13s offset %3zu/%3zu size %2zu/%2zu %-8s/%-8s %s\n", b->payload, b->field, b->offset,
               o->offset, b->size, o->size, b->type, o->type, same ? "ok" : "DIFFERENT");
        if (!same) failures++;
        if (strcmp(b->type, "other") == 0) {
            printf("  unexpected field type in %s.%s\n", b->payload, b->field);
            failures++;
        }
        /* Fields are listed in declaration order: each must start where the previous ended. */
        if (i == 0 || strcmp(b->payload, basilisk_layout[i - 1].payload) != 0) covered = 0;
        if (b->offset != covered) {
            printf("  %s.%s starts at %zu, not at %zu: a field is missing from the list\n", b->payload, b->field,
                   b->offset, covered);
            failures++;
        }
        covered = b->offset + b->size;
        if (i + 1 == PAYLOAD_FIELD_COUNT || strcmp(b->payload, basilisk_layout[i + 1].payload) != 0) {
            if (covered != b->payload_size) {
                printf("  %s is %zu bytes, its listed fields %zu: a field is missing from the list\n", b->payload,
                       b->payload_size, covered);
                failures++;
            }
        }
    }
    printf("payload layouts: %s\n", failures == 0 ? "PASSED" : "FAILED");
    return failures == 0 ? 0 : 1;
}
