/*
 * rv32imac.ld - rv32imac on QEMU's riscv32 virt board with -bios none.
 * QEMU loads the ELF into DRAM at 0x80000000 and starts hart 0 at _start
 * (put first). Code, data, bss and stack all live in one 16 MiB RAM region;
 * .data is loaded in place (LMA = VMA), so crt.c copies nothing.
 */
OUTPUT_ARCH("riscv")
ENTRY(_start)

MEMORY
{
    RAM (rwx) : ORIGIN = 0x80000000, LENGTH = 16M
}

RMK_STACK_SIZE = 64K;

SECTIONS
{
    .text ORIGIN(RAM) :
    {
        KEEP(*(.text.init))
        *(.text .text.*)
    } > RAM

    .rodata : ALIGN(8)
    {
        *(.rodata .rodata.*)
        *(.srodata .srodata.*)
    } > RAM

    .data : ALIGN(8)
    {
        __data_start = .;
        *(.data .data.*)
        . = ALIGN(8);
        /* gp points 2 KiB into the small data, so +-2 KiB is reachable. */
        __global_pointer$ = . + 0x800;
        *(.sdata .sdata.*)
        . = ALIGN(8);
        __data_end = .;
    } > RAM
    __data_load = LOADADDR(.data);

    .bss (NOLOAD) : ALIGN(8)
    {
        __bss_start = .;
        *(.sbss .sbss.*)
        *(.bss .bss.* COMMON)
        . = ALIGN(8);
        __bss_end = .;
    } > RAM

    __stack_top = ORIGIN(RAM) + LENGTH(RAM);
    __stack_limit = __stack_top - RMK_STACK_SIZE;
    __heap_start = __bss_end;
    __heap_end = __stack_limit;

    .init_array : { KEEP(*(.init_array*)) } > RAM
    .fini_array : { KEEP(*(.fini_array*)) } > RAM
}

ASSERT(SIZEOF(.init_array) == 0, "static constructors are not supported")
/* Stack and bss must not collide: end of .bss + reserved stack <= end of RAM. */
ASSERT(__bss_end + RMK_STACK_SIZE <= ORIGIN(RAM) + LENGTH(RAM),
       "rv32imac: image + .bss + RMK_STACK_SIZE do not fit in RAM")
