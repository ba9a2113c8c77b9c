/* The part of <string.h> that the C checks use, for the LEON3 test board: memcpy, memset and
 * memcmp are the library archive's compiler builtins, strcmp the board runtime's. */
#ifndef SUNSAFEPOINT_BOARD_STRING_H
#define SUNSAFEPOINT_BOARD_STRING_H

#include <stddef.h>

void *memcpy(void *restrict dst, const void *restrict src, size_t n);
void *memset(void *dst, int c, size_t n);
int memcmp(const void *a, const void *b, size_t n);
int strcmp(const char *a, const char *b);

#endif
