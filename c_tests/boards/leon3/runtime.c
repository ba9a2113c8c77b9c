/* The C runtime of a test program on the LEON3 test board, where Debian has no C library:
 * main, which hands the test program's own main (compiled as sunsafepoint_test_main,
 * c_tests/boards/board.cmake) the command line that the emulator wrapper (qemu.sh) loads at
 * __command_line, split at spaces; and the few functions of <stdio.h> and <string.h> the
 * checks call (include/). Formatting covers the conversions they use: %d %i %u %x %c %s %%
 * with '-', a width and a precision; doubles are printed exactly, as %a does. */
#include <stdarg.h>
#include <stdint.h>

#include "../command_line.h"
#include "apbuart.h"
#include "stdio.h"
#include "string.h"

#define MAX_ARGS 8

struct BoardStream {
    int unused;
};
static struct BoardStream console;
FILE *const stdout = &console;
FILE *const stderr = &console;

extern char __command_line[]; /* "PROGRAM ARG...", NUL-terminated; see board.cmake */
int sunsafepoint_test_main(int argc, char **argv);

int main(void) {
    static char *argv[MAX_ARGS + 1];
    int argc = split_command_line(__command_line, argv, MAX_ARGS);
    return sunsafepoint_test_main(argc, argv);
}

int strcmp(const char *a, const char *b) {
    while (*a != '\0' && *a == *b) {
        a++;
        b++;
    }
    return (int)(unsigned char)*a - (int)(unsigned char)*b;
}

int fputs(const char *text, FILE *stream) {
    (void)stream;
    while (*text) apbuart_put(*text++);
    return 0;
}

int fflush(FILE *stream) {
    (void)stream;
    return 0;
}

/* One converted field: text of length n, padded to width (left-justified with '-'). */
static int put_field(const char *text, int n, int width, int left) {
    int i, pad = width > n ? width - n : 0;
    if (!left)
        for (i = 0; i < pad; i++) apbuart_put(' ');
    for (i = 0; i < n; i++) apbuart_put(text[i]);
    if (left)
        for (i = 0; i < pad; i++) apbuart_put(' ');
    return n + pad;
}

/* Digits of value in base 10 or 16, most significant first, into out; returns their count. */
static int digits_of(uint64_t value, unsigned base, char *out) {
    char reversed[24];
    int n = 0, i;
    do {
        reversed[n++] = "0123456789abcdef"[value % base];
        value /= base;
    } while (value != 0u);
    for (i = 0; i < n; i++) out[i] = reversed[n - 1 - i];
    return n;
}

/* x exactly, as C99's %a: [-]0x1.hhhhhhhhhhhhhp[+-]d (0x0.h...p-1022 for subnormals). */
static int format_double(double x, char *out) {
    union {
        double value;
        uint64_t bits;
    } d;
    uint64_t mantissa;
    int exponent, n = 0, k;
    d.value = x;
    mantissa = d.bits & 0x000fffffffffffffULL;
    exponent = (int)((d.bits >> 52) & 0x7ffu);
    if (d.bits >> 63) out[n++] = '-';
    if (exponent == 0x7ff) {
        const char *s = mantissa ? "nan" : "inf";
        while (*s) out[n++] = *s++;
        return n;
    }
    out[n++] = '0';
    out[n++] = 'x';
    out[n++] = exponent == 0 ? '0' : '1';
    out[n++] = '.';
    for (k = 48; k >= 0; k -= 4) out[n++] = "0123456789abcdef"[(mantissa >> k) & 15u];
    out[n++] = 'p';
    exponent = exponent == 0 ? (mantissa == 0 ? 0 : -1022) : exponent - 1023;
    out[n++] = exponent < 0 ? '-' : '+';
    return n + digits_of((uint64_t)(exponent < 0 ? -exponent : exponent), 10, out + n);
}

static int format(const char *f, va_list args) {
    int written = 0;
    for (; *f; f++) {
        char buffer[40];
        const char *text = buffer;
        int n = 0, width = 0, precision = -1, left = 0;
        if (*f != '%') {
            apbuart_put(*f);
            written++;
            continue;
        }
        f++;
        if (*f == '-') {
            left = 1;
            f++;
        }
        while (*f >= '0' && *f <= '9') width = 10 * width + (*f++ - '0');
        if (*f == '.') {
            precision = 0;
            for (f++; *f >= '0' && *f <= '9'; f++) precision = 10 * precision + (*f - '0');
        }
        switch (*f) {
        case 'd':
        case 'i': {
            int v = va_arg(args, int);
            if (v < 0) buffer[n++] = '-';
            n += digits_of(v < 0 ? 0u - (uint64_t)(int64_t)v : (uint64_t)v, 10, buffer + n);
            break;
        }
        case 'u': n = digits_of(va_arg(args, unsigned), 10, buffer); break;
        case 'x': n = digits_of(va_arg(args, unsigned), 16, buffer); break;
        case 'c': buffer[n++] = (char)va_arg(args, int); break;
        case 's':
            text = va_arg(args, const char *);
            while (text[n] != '\0' && (precision < 0 || n < precision)) n++;
            break;
        case 'a':
        case 'e':
        case 'f':
        case 'g': n = format_double(va_arg(args, double), buffer); break;
        case '%': buffer[n++] = '%'; break;
        default: return -1; /* a conversion this runtime does not have */
        }
        written += put_field(text, n, width, left);
    }
    return written;
}

int printf(const char *f, ...) {
    va_list args;
    int n;
    va_start(args, f);
    n = format(f, args);
    va_end(args);
    return n;
}

int fprintf(FILE *stream, const char *f, ...) {
    va_list args;
    int n;
    (void)stream;
    va_start(args, f);
    n = format(f, args);
    va_end(args);
    return n;
}
