/* The part of <math.h> that the C checks use, for the LEON3 test board: the classification
 * macros and constants, which need no library. No functions: the checks take their maths
 * from tests/support/c/portable_math.h. */
#ifndef SUNSAFEPOINT_BOARD_MATH_H
#define SUNSAFEPOINT_BOARD_MATH_H

#define NAN (__builtin_nan(""))
#define INFINITY (__builtin_inf())
#define isnan(x) __builtin_isnan(x)
#define isinf(x) __builtin_isinf(x)
#define isfinite(x) __builtin_isfinite(x)

#endif
