/*
 * semihost.c - semihosting output and exit for the emulated targets.
 * No libc: every formatting routine is written out here.
 */
#include "semihost.h"

#if defined(__arm__)
uintptr_t rmk_target_semihost(uint32_t op, uintptr_t arg)
{
    register uintptr_t r0 __asm__("r0") = op;
    register uintptr_t r1 __asm__("r1") = arg;
    __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}
#elif defined(__riscv)
/* rmk_target_semihost is written in assembly (targets/riscv/start.S): the
 * three-instruction sequence must be uncompressed and 16-byte aligned. */
#else
#error "targets/common/semihost.c: unknown architecture"
#endif

void rmk_target_write0(const char *text)
{
    (void)rmk_target_semihost(RMK_SH_SYS_WRITE0, (uintptr_t)text);
}

void rmk_target_puthex(uint32_t v)
{
    char buf[11];
    unsigned i;
    buf[0] = '0';
    buf[1] = 'x';
    for (i = 0; i < 8u; i++) {
        uint32_t nib = (v >> (28u - 4u * i)) & 0xFu;
        buf[2u + i] = (char)(nib < 10u ? '0' + (int)nib : 'a' + (int)(nib - 10u));
    }
    buf[10] = '\0';
    rmk_target_write0(buf);
}

void rmk_target_putdec(uint32_t v)
{
    char buf[11];
    unsigned i = 10u;
    buf[10] = '\0';
    do {
        buf[--i] = (char)('0' + (int)(v % 10u));
        v /= 10u;
    } while (v != 0u && i > 0u);
    rmk_target_write0(&buf[i]);
}

void rmk_target_exit(int status)
{
    /* Parameter block of SYS_EXIT_EXTENDED: reason, subcode (exit status). */
    volatile uintptr_t block[2];
    block[0] = RMK_SH_ADP_STOPPED_APPLICATION_EXIT;
    block[1] = (uintptr_t)(uint32_t)status;
    (void)rmk_target_semihost(RMK_SH_SYS_EXIT_EXTENDED, (uintptr_t)block);
    /* Not reached under QEMU; on a debugger-less board, stop here. */
    for (;;) {
    }
}
