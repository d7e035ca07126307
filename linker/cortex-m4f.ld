/*
 * cortex-m4f.ld - cortex-m4f on QEMU's mps2-an386 (MPS2 AN386).
 * Code/read-only data in the 4 MiB region at 0x00000000, RAM (data, bss,
 * stack) in the 4 MiB region at 0x20000000. Layout: linker/cortex-m-common.ld.
 */
MEMORY
{
    FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 4M
    RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}

/* Reserved main stack at the top of RAM. */
RMK_STACK_SIZE = 64K;

INCLUDE cortex-m-common.ld

/* Stack and bss must not collide: end of .bss + reserved stack <= end of RAM. */
ASSERT(__bss_end + RMK_STACK_SIZE <= ORIGIN(RAM) + LENGTH(RAM),
       "cortex-m4f: .data + .bss + RMK_STACK_SIZE do not fit in RAM")
ASSERT(__data_load + SIZEOF(.data) <= ORIGIN(FLASH) + LENGTH(FLASH),
       "cortex-m4f: code + .data load image do not fit in FLASH")
