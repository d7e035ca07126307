/*
 * trap.c - fatal trap report for the rv32imac target: prints mcause, mepc
 * and mtval in hexadecimal and exits with status 1, so a crashing test
 * fails fast instead of hanging.
 */
#include <stdint.h>
#include "semihost.h"

void rmk_rv_trap_c(uint32_t mcause, uint32_t mepc, uint32_t mtval) __attribute__((noreturn));

void rmk_rv_trap_c(uint32_t mcause, uint32_t mepc, uint32_t mtval)
{
    rmk_target_write0("\nTrap: mcause=");
    rmk_target_puthex(mcause);
    rmk_target_write0(" mepc=");
    rmk_target_puthex(mepc);
    rmk_target_write0(" mtval=");
    rmk_target_puthex(mtval);
    rmk_target_write0("\n");
    rmk_target_exit(1);
}
