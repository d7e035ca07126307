/*
 * cortex-m-common.ld - sections shared by the Cortex-M targets. The
 * including script defines MEMORY (regions FLASH and RAM) and
 * RMK_STACK_SIZE, then INCLUDEs this file and ASSERTs the layout.
 *
 * FLASH: .vectors (must be first: QEMU/M-profile reset reads SP and PC from
 *        it), .text, .rodata, .ARM.exidx, then the load image of .data.
 * RAM:   .data, .bss, free space (__heap_start..__heap_end, unused by rmk
 *        itself, which allocates nothing), then the reserved stack
 *        [__stack_limit, __stack_top) at the top of RAM, growing down.
 */
ENTRY(rmk_cm_reset)

SECTIONS
{
    .vectors ORIGIN(FLASH) :
    {
        KEEP(*(.vectors))
    } > FLASH

    .text :
    {
        *(.text .text.*)
        *(.rodata .rodata.*)
        . = ALIGN(4);
    } > FLASH

    .ARM.extab : { *(.ARM.extab* .gnu.linkonce.armextab.*) } > FLASH
    .ARM.exidx :
    {
        __exidx_start = .;
        *(.ARM.exidx* .gnu.linkonce.armexidx.*)
        __exidx_end = .;
    } > FLASH

    .data : ALIGN(8)
    {
        __data_start = .;
        *(.data .data.*)
        . = ALIGN(8);
        __data_end = .;
    } > RAM AT > FLASH
    __data_load = LOADADDR(.data);

    .bss (NOLOAD) : ALIGN(8)
    {
        __bss_start = .;
        *(.bss .bss.* COMMON)
        . = ALIGN(8);
        __bss_end = .;
    } > RAM

    __stack_top = ORIGIN(RAM) + LENGTH(RAM);
    __stack_limit = __stack_top - RMK_STACK_SIZE;
    __heap_start = __bss_end;
    __heap_end = __stack_limit;

    /* No C++ constructors or destructors: nothing would run them. */
    .init_array : { KEEP(*(.init_array*)) } > FLASH
    .fini_array : { KEEP(*(.fini_array*)) } > FLASH
}

ASSERT(SIZEOF(.init_array) == 0, "static constructors are not supported")
ASSERT(__data_start == ORIGIN(RAM), "rmk: .data must start RAM")
