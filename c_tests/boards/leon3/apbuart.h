/* The console of QEMU's leon3_generic: the APBUART's transmitter. */
#ifndef SUNSAFEPOINT_BOARD_APBUART_H
#define SUNSAFEPOINT_BOARD_APBUART_H

/* Writes one character, waiting until the transmitter is ready. */
void apbuart_put(char c);

#endif
