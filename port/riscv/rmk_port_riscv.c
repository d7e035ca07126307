/*
 * rmk_port_riscv.c - the rmk port hooks for RISC-V in machine mode.
 *
 * rmk_port_cycles(): the low 32 bits of mcycle (csrr mcycle). QEMU with
 * -icount shift=0 counts instructions, so the counts repeat exactly.
 * A port for S/U-mode firmware would read the `cycle` CSR (rdcycle).
 *
 * rmk_port_log(): semihosting SYS_WRITE0 through the sequence
 * `slli x0,x0,0x1f; ebreak; srai x0,x0,7`, which must be uncompressed and
 * 16-byte aligned (so it never crosses a page). Build with
 * -DRMK_PORT_NO_SEMIHOSTING for a board without a debugger: the log is then
 * a no-op (an ebreak without a debugger would trap).
 */
#include <stddef.h>
#include "rmk_port.h"

uint32_t rmk_port_cycles(void)
{
    uint32_t c;
    /* -march=rv32imac has no Zicsr: allow the CSR read for this line only. */
    __asm__ volatile(".option push\n\t.option arch, +zicsr\n\tcsrr %0, mcycle\n\t.option pop"
                     : "=r"(c));
    return c;
}

#if defined(RMK_PORT_NO_SEMIHOSTING)
void rmk_port_log(const char *text)
{
    (void)text;
}
#else
/* uintptr_t rmk_port_rv_semihost(uintptr_t op, uintptr_t arg), local to
 * this object. */
__asm__(
    "    .section .text.rmk_port_rv_semihost, \"ax\", @progbits\n"
    "    .balign 16\n"
    "    .type rmk_port_rv_semihost, @function\n"
    "rmk_port_rv_semihost:\n"
    "    .option push\n"
    "    .option norvc\n"
    "    slli x0, x0, 0x1f\n"
    "    ebreak\n"
    "    srai x0, x0, 7\n"
    "    .option pop\n"
    "    ret\n"
    "    .size rmk_port_rv_semihost, . - rmk_port_rv_semihost\n"
    "    .text\n");

uintptr_t rmk_port_rv_semihost(uintptr_t op, uintptr_t arg);

void rmk_port_log(const char *text)
{
    if (text != NULL) {
        (void)rmk_port_rv_semihost(0x04u, (uintptr_t)text); /* SYS_WRITE0 */
    }
}
#endif
