/* The C runtime of a test program on QEMU's MPS2 boards (mps2-an386, Cortex-M4F; mps2-an500,
 * Cortex-M7; mps2-an505, Cortex-M33), over the bare-metal example's start code
 * (examples/bare-metal/startup.c: the vector table, the FPU enabled, .data and .bss, and the
 * exit through semihosting with main's status) and newlib's semihosting C library
 * (--specs=rdimon.specs, without its start files). The test program's own main is compiled as sunsafepoint_test_main
 * (c_tests/boards/board.cmake); this main hands it the command line that QEMU's
 * -semihosting-config arg=... gives (SYS_GET_CMDLINE), split at spaces. */
#include <stdint.h>
#include <stdio.h>

#include "../command_line.h"

#define SYS_GET_CMDLINE 0x15u
#define MAX_ARGS 8

void initialise_monitor_handles(void); /* newlib's librdimon: stdin, stdout, stderr */
int sunsafepoint_test_main(int argc, char **argv);

static uintptr_t semihosting(uintptr_t operation, void *argument) {
    register uintptr_t r0 __asm__("r0") = operation;
    register void *r1 __asm__("r1") = argument;
    __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

int main(void) {
    static char line[256];
    static char *argv[MAX_ARGS + 1];
    struct {
        char *buffer;
        uintptr_t length;
    } block = {line, sizeof line - 1};
    int argc, status;

    initialise_monitor_handles();
    if (semihosting(SYS_GET_CMDLINE, &block) != 0u) {
        block.length = 0;
    }
    line[block.length] = '\0';
    argc = split_command_line(line, argv, MAX_ARGS);
    status = sunsafepoint_test_main(argc, argv);
    return fflush(stdout) == 0 && fflush(stderr) == 0 ? status : 1;
}
