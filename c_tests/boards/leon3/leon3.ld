/* QEMU's leon3_generic: RAM at 0x40000000 (the program is loaded there, and runs there). */
MEMORY
{
    RAM (rwx) : ORIGIN = 0x40000000, LENGTH = 1M
}
ENTRY(_start)
SECTIONS
{
    .text : {
        KEEP(*(.text.start))
        *(.text .text.*)
    } > RAM
    .rodata : { *(.rodata .rodata.*) } > RAM
    .data : { *(.data .data.*) } > RAM
    .bss (NOLOAD) : {
        . = ALIGN(4);
        __bss_start = .;
        *(.bss .bss.* COMMON)
        . = ALIGN(4);
        __bss_end = .;
    } > RAM
    __stack_top = ORIGIN(RAM) + LENGTH(RAM);
}
