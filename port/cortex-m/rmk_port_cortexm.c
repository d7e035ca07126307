/*
 * rmk_port_cortexm.c - the rmk port hooks for Armv7-M (Cortex-M3/M4/M7).
 *
 * rmk_port_cycles(): the DWT cycle counter (CYCCNT) where the core has one,
 * else SysTick. The first call picks the source:
 *   1. DEMCR.TRCENA = 1 (turns the DWT on), then DWT_CTRL.NOCYCCNT must be 0,
 *      then CYCCNT is zeroed and enabled (DWT_CTRL.CYCCNTENA) and must be
 *      seen to advance: an emulator (QEMU 7.2 has no DWT) reads the
 *      registers as zero, so "present" alone is not trusted.
 *   2. Otherwise SysTick on the processor clock, free-running with reload
 *      0xFFFFFF and no interrupt (if it is already running, its reload is
 *      kept). SysTick counts down and is 24 bits wide: it is turned into an
 *      up-counter and extended to 32 bits in software, which is exact as long
 *      as two calls are less than one SysTick period (2^24 ticks when this
 *      port configured it) apart.
 * Under QEMU with -icount shift=0 the counts repeat exactly from run to run.
 *
 * rmk_port_log(): semihosting SYS_WRITE0 (bkpt 0xab). Without a debugger or
 * emulator attached a semihosting call stops the core: build with
 * -DRMK_PORT_NO_SEMIHOSTING for a board, which makes the log a no-op.
 */
#include <stddef.h>
#include "rmk_port.h"

#define RMK_DEMCR (*(volatile uint32_t *)0xE000EDFCu)
#define RMK_DEMCR_TRCENA (1u << 24)
#define RMK_DWT_CTRL (*(volatile uint32_t *)0xE0001000u)
#define RMK_DWT_CTRL_CYCCNTENA (1u << 0)
#define RMK_DWT_CTRL_NOCYCCNT (1u << 25)
#define RMK_DWT_CYCCNT (*(volatile uint32_t *)0xE0001004u)
#define RMK_DWT_LAR (*(volatile uint32_t *)0xE0001FB0u)
#define RMK_SYST_CSR (*(volatile uint32_t *)0xE000E010u)
#define RMK_SYST_RVR (*(volatile uint32_t *)0xE000E014u)
#define RMK_SYST_CVR (*(volatile uint32_t *)0xE000E018u)
#define RMK_SYST_CSR_ENABLE (1u << 0)
#define RMK_SYST_CSR_CLKSOURCE (1u << 2)

enum { RMK_SRC_NONE = 0, RMK_SRC_DWT = 1, RMK_SRC_SYSTICK = 2 };

/* Port state (the port, unlike the kernel, may keep some). */
static uint32_t rmk_port_src;
static uint32_t rmk_port_st_last; /* last SysTick up-count, 0..reload */
static uint32_t rmk_port_st_high; /* accumulated full periods */

static int rmk_port_try_dwt(void)
{
    uint32_t a, b;
    unsigned i;
    RMK_DEMCR |= RMK_DEMCR_TRCENA;
    __asm__ volatile("dsb\n\tisb" ::: "memory");
    if ((RMK_DWT_CTRL & RMK_DWT_CTRL_NOCYCCNT) != 0u) {
        return 0;
    }
    RMK_DWT_LAR = 0xC5ACCE55u; /* unlock (Cortex-M7); ignored where absent */
    RMK_DWT_CYCCNT = 0u;
    RMK_DWT_CTRL |= RMK_DWT_CTRL_CYCCNTENA;
    __asm__ volatile("dsb\n\tisb" ::: "memory");
    a = RMK_DWT_CYCCNT;
    for (i = 0; i < 16u; i++) {
        __asm__ volatile("nop");
    }
    b = RMK_DWT_CYCCNT;
    return a != b;
}

static void rmk_port_start_systick(void)
{
    if ((RMK_SYST_CSR & RMK_SYST_CSR_ENABLE) == 0u) {
        RMK_SYST_RVR = 0x00FFFFFFu;
        RMK_SYST_CVR = 0u; /* any write clears it; reloads on the next tick */
        RMK_SYST_CSR = RMK_SYST_CSR_ENABLE | RMK_SYST_CSR_CLKSOURCE; /* TICKINT = 0 */
    }
    rmk_port_st_last = 0u;
    rmk_port_st_high = 0u;
}

uint32_t rmk_port_cycles(void)
{
    uint32_t reload, up;
    if (rmk_port_src == RMK_SRC_NONE) {
        if (rmk_port_try_dwt()) {
            rmk_port_src = RMK_SRC_DWT;
        } else {
            rmk_port_start_systick();
            rmk_port_src = RMK_SRC_SYSTICK;
        }
    }
    if (rmk_port_src == RMK_SRC_DWT) {
        return RMK_DWT_CYCCNT;
    }
    reload = RMK_SYST_RVR & 0x00FFFFFFu;
    up = reload - (RMK_SYST_CVR & 0x00FFFFFFu);
    if (up < rmk_port_st_last) {
        rmk_port_st_high += reload + 1u; /* one period passed */
    }
    rmk_port_st_last = up;
    return rmk_port_st_high + up;
}

void rmk_port_log(const char *text)
{
#if defined(RMK_PORT_NO_SEMIHOSTING)
    (void)text;
#else
    register uintptr_t r0 __asm__("r0") = 0x04u; /* SYS_WRITE0 */
    register uintptr_t r1 __asm__("r1") = (uintptr_t)text;
    if (text == NULL) {
        return;
    }
    __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
#endif
}
