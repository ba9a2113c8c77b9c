/* The test boards' command line ("PROGRAM ARG...", as the QEMU wrappers pass it) split at
 * spaces into a C main's argument vector. */
#ifndef SUNSAFEPOINT_BOARD_COMMAND_LINE_H
#define SUNSAFEPOINT_BOARD_COMMAND_LINE_H

#include <stddef.h>

/* Splits line in place into at most max words, into argv[0..argc-1], and argv[argc] = NULL
 * (argv holds max + 1 pointers); returns argc. */
static inline int split_command_line(char *line, char **argv, int max) {
    char *p = line;
    int argc = 0;
    while (*p != '\0' && argc < max) {
        while (*p == ' ') *p++ = '\0';
        if (*p == '\0') break;
        argv[argc++] = p;
        while (*p != '\0' && *p != ' ') p++;
    }
    argv[argc] = NULL;
    return argc;
}

#endif
