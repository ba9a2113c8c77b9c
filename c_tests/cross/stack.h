/* The worst paths of each export with their stack painted (stack.c). */
#ifndef CROSS_STACK_H
#define CROSS_STACK_H

/* Calls each export on the inputs of its deepest paths and prints, per export,
 * "stack EXPORT BYTES CASE": the most bytes a call wrote below its caller's stack pointer. */
void stack_checks(void);

#endif
