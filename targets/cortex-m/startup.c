/*
 * startup.c - reset, vector table and fault handlers for the Cortex-M
 * targets (cortex-m3, cortex-m4f, cortex-m7 on QEMU's MPS2 boards).
 *
 * The vector table sits at 0x00000000 (section .vectors, first in FLASH,
 * see linker/cortex-m-common.ld): QEMU loads the initial SP and the reset
 * vector from it. Reset enables the FPU when the build uses one (CPACR
 * CP10/CP11 full access, DSB, ISB) in assembly, before any C code runs that
 * could contain a floating-point instruction, then continues in
 * rmk_target_c_start() (targets/common/crt.c).
 *
 * Every fault ends the program with a message and exit status 1, so a
 * crashing test fails fast instead of hanging until the QEMU timeout.
 */
#include <stdint.h>
#include "semihost.h"

#define RMK_CM_IRQS 32u /* MPS2 AN385/AN386/AN500 use at most 32 external IRQs */

#define SCB_CCR (*(volatile uint32_t *)0xE000ED14u)
#define SCB_CFSR (*(volatile uint32_t *)0xE000ED28u)
#define SCB_HFSR (*(volatile uint32_t *)0xE000ED2Cu)
#define SCB_MMFAR (*(volatile uint32_t *)0xE000ED34u)
#define SCB_BFAR (*(volatile uint32_t *)0xE000ED38u)
#define SCB_CCR_DIV_0_TRP (1u << 4)

extern uint32_t __stack_top[];

void rmk_cm_reset(void) __attribute__((naked, noreturn));
void rmk_cm_hardfault(void) __attribute__((naked, noreturn));
void rmk_cm_hardfault_c(const uint32_t *frame, uint32_t exc_return) __attribute__((noreturn));
void rmk_cm_default(void) __attribute__((noreturn));
void rmk_cm_init_c(void) __attribute__((noreturn));

void rmk_cm_reset(void)
{
    __asm__ volatile(
        /* SP: loaded from vector 0 by the core; set again for debuggers
         * that jump straight to the entry point. */
        "movw r0, #:lower16:__stack_top\n\t"
        "movt r0, #:upper16:__stack_top\n\t"
        "msr msp, r0\n\t"
#if defined(__ARM_FP)
        /* CPACR (0xE000ED88) |= 0xF << 20: CP10 and CP11 full access. */
        "movw r0, #0xED88\n\t"
        "movt r0, #0xE000\n\t"
        "ldr r1, [r0]\n\t"
        "orr r1, r1, #(0xF << 20)\n\t"
        "str r1, [r0]\n\t"
        "dsb\n\t"
        "isb\n\t"
#endif
        "b rmk_cm_init_c\n\t");
}

void rmk_cm_init_c(void)
{
    /* Integer division by zero traps (UsageFault -> HardFault) instead of
     * quietly giving 0, like a crash on the host. */
    SCB_CCR |= SCB_CCR_DIV_0_TRP;
    __asm__ volatile("dsb\n\tisb" ::: "memory");
    rmk_target_c_start();
}

/* Finds the stacked exception frame (MSP or PSP, EXC_RETURN bit 2) and hands
 * it to C. Does not return. */
void rmk_cm_hardfault(void)
{
    __asm__ volatile(
        "tst lr, #4\n\t"
        "ite eq\n\t"
        "mrseq r0, msp\n\t"
        "mrsne r0, psp\n\t"
        "mov r1, lr\n\t"
        "b rmk_cm_hardfault_c\n\t");
}

void rmk_cm_hardfault_c(const uint32_t *frame, uint32_t exc_return)
{
    rmk_target_write0("\nHardFault: pc=");
    rmk_target_puthex(frame[6]);
    rmk_target_write0(" lr=");
    rmk_target_puthex(frame[5]);
    rmk_target_write0(" xpsr=");
    rmk_target_puthex(frame[7]);
    rmk_target_write0(" exc_return=");
    rmk_target_puthex(exc_return);
    rmk_target_write0("\n  cfsr=");
    rmk_target_puthex(SCB_CFSR);
    rmk_target_write0(" hfsr=");
    rmk_target_puthex(SCB_HFSR);
    rmk_target_write0(" mmfar=");
    rmk_target_puthex(SCB_MMFAR);
    rmk_target_write0(" bfar=");
    rmk_target_puthex(SCB_BFAR);
    rmk_target_write0("\n");
    rmk_target_exit(1);
}

void rmk_cm_default(void)
{
    uint32_t ipsr;
    __asm__ volatile("mrs %0, ipsr" : "=r"(ipsr));
    rmk_target_write0("\nunexpected exception ");
    rmk_target_putdec(ipsr & 0x1FFu);
    rmk_target_write0("\n");
    rmk_target_exit(1);
}

/* 16 system vectors + the external interrupts. The table is read-only data
 * of address constants: the linker sets the Thumb bit of each handler. */
__attribute__((section(".vectors"), used))
const uintptr_t rmk_cm_vectors[16u + RMK_CM_IRQS] = {
    (uintptr_t)__stack_top,        /*  0 initial SP */
    (uintptr_t)&rmk_cm_reset,      /*  1 Reset */
    (uintptr_t)&rmk_cm_default,    /*  2 NMI */
    (uintptr_t)&rmk_cm_hardfault,  /*  3 HardFault */
    (uintptr_t)&rmk_cm_hardfault,  /*  4 MemManage (disabled: escalates) */
    (uintptr_t)&rmk_cm_hardfault,  /*  5 BusFault */
    (uintptr_t)&rmk_cm_hardfault,  /*  6 UsageFault */
    0, 0, 0, 0,                    /*  7-10 reserved */
    (uintptr_t)&rmk_cm_default,    /* 11 SVCall */
    (uintptr_t)&rmk_cm_default,    /* 12 DebugMonitor */
    0,                             /* 13 reserved */
    (uintptr_t)&rmk_cm_default,    /* 14 PendSV */
    (uintptr_t)&rmk_cm_default,    /* 15 SysTick (the port never enables its interrupt) */
    [16 ... 16u + RMK_CM_IRQS - 1u] = (uintptr_t)&rmk_cm_default,
};
