/* Memory map of QEMU's mps2-an505 (Cortex-M33 with the Security Extension, Arm's AN505 FPGA
 * image) for the example's start code (examples/bare-metal/startup.c), whose link.ld does
 * not fit this board. The processor resets in the Secure state and takes its vector table
 * from 0x10000000 (the IoTKit's INITSVTOR0 at reset); addresses with bit 28 set are the
 * Secure aliases of the memories below them. So the image goes to the Secure alias of
 * SSRAM1 (4 MB at 0x00000000, seen at 0x10000000), data and stack to that of SSRAM2 and
 * SSRAM3 (4 MB at 0x28000000, seen at 0x38000000). 0x20000000, the RAM of the AN386 and
 * AN500, is the IoTKit's internal SRAM here: 32 KB, and link.ld puts the stack at 1 MB. The
 * memory protection controllers in front of the SSRAMs reset to Secure and the checks never
 * leave the Secure state: nothing to configure. */
MEMORY
{
    CODE (rx) : ORIGIN = 0x10000000, LENGTH = 4M
    RAM (rwx) : ORIGIN = 0x38000000, LENGTH = 4M
}
ENTRY(reset_handler)
SECTIONS
{
    .text : {
        KEEP(*(.vectors))
        *(.text .text.*)
    } > CODE
    .rodata : { *(.rodata .rodata.*) } > CODE
    .ARM.exidx : { *(.ARM.exidx .ARM.exidx.*) } > CODE
    .data : {
        . = ALIGN(4);
        __data_start = .;
        *(.data .data.*)
        . = ALIGN(4);
        __data_end = .;
    } > RAM AT > CODE
    __data_load = LOADADDR(.data);
    .bss (NOLOAD) : {
        . = ALIGN(4);
        __bss_start = .;
        *(.bss .bss.* COMMON)
        . = ALIGN(4);
        __bss_end = .;
    } > RAM
    /* Where newlib's heap starts (_sbrk; the C checks link newlib's semihosting C library). */
    PROVIDE(end = __bss_end);
    __stack_top = ORIGIN(RAM) + LENGTH(RAM);
}
