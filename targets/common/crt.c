/*
 * crt.c - C start-up shared by every target: initialise .data, zero .bss,
 * paint the stack (for a high-water mark), call main(), exit through
 * semihosting. Also the four memory functions GCC may emit calls to even in
 * freestanding code (struct copies in the tests); the kernel itself must not
 * need them (`make freestanding` proves it).
 *
 * Symbols from the linker scripts (linker/<target>.ld):
 *   __data_load   load address of .data (flash on Cortex-M, = __data_start on RISC-V)
 *   __data_start, __data_end, __bss_start, __bss_end
 *   __stack_limit, __stack_top   the reserved stack [limit, top)
 *
 * The reset code (targets/cortex-m/startup.c, targets/riscv/start.S) sets
 * the stack pointer, enables the FPU where there is one, installs the trap
 * handler and jumps to rmk_target_c_start(). Nothing here may use floating
 * point before that.
 */
#include <stddef.h>
#include <stdint.h>
#include "semihost.h"

extern uint32_t __data_load[];
extern uint32_t __data_start[];
extern uint32_t __data_end[];
extern uint32_t __bss_start[];
extern uint32_t __bss_end[];
extern uint32_t __stack_limit[];
extern uint32_t __stack_top[];

int main(void);

#define RMK_STACK_PAINT 0x5aa5c33cu

static uintptr_t current_sp(void)
{
    uintptr_t sp;
#if defined(__arm__)
    __asm__ volatile("mov %0, sp" : "=r"(sp));
#elif defined(__riscv)
    __asm__ volatile("mv %0, sp" : "=r"(sp));
#endif
    return sp;
}

void rmk_target_c_start(void)
{
    volatile uint32_t *dst;
    const volatile uint32_t *src;
    uintptr_t paint_end;
    int rc;

    /* volatile pointers: keep these loops from being turned into calls. */
    if ((uintptr_t)__data_load != (uintptr_t)__data_start) {
        src = __data_load;
        for (dst = __data_start; dst < __data_end; dst++, src++) {
            *dst = *src;
        }
    }
    for (dst = __bss_start; dst < __bss_end; dst++) {
        *dst = 0u;
    }
    /* Paint the unused stack below this frame (leave 64 bytes of margin). */
    paint_end = current_sp() - 64u;
    for (dst = __stack_limit; (uintptr_t)dst < paint_end; dst++) {
        *dst = RMK_STACK_PAINT;
    }

    rc = main();
    rmk_target_exit(rc);
}

uint32_t rmk_target_stack_size(void)
{
    return (uint32_t)((uintptr_t)__stack_top - (uintptr_t)__stack_limit);
}

uint32_t rmk_target_stack_used(void)
{
    const volatile uint32_t *p = __stack_limit;
    while ((uintptr_t)p < (uintptr_t)__stack_top && *p == RMK_STACK_PAINT) {
        p++;
    }
    return (uint32_t)((uintptr_t)__stack_top - (uintptr_t)p);
}

int rmk_target_stack_overflowed(void)
{
    return __stack_limit[0] != RMK_STACK_PAINT;
}

/* ---- the memory functions a freestanding GCC program must provide ----
 * Byte loops through volatile pointers: -fno-tree-loop-distribute-patterns
 * and -fno-builtin (always on for target builds) keep GCC from turning them
 * back into calls to themselves. Only the tests and target code may end up
 * using them; kernel objects are checked to not reference them. */
void *memcpy(void *dest, const void *src, size_t n);
void *memmove(void *dest, const void *src, size_t n);
void *memset(void *dest, int c, size_t n);
int memcmp(const void *a, const void *b, size_t n);

void *memcpy(void *dest, const void *src, size_t n)
{
    volatile unsigned char *d = (volatile unsigned char *)dest;
    const volatile unsigned char *s = (const volatile unsigned char *)src;
    size_t i;
    for (i = 0; i < n; i++) {
        d[i] = s[i];
    }
    return dest;
}

void *memmove(void *dest, const void *src, size_t n)
{
    volatile unsigned char *d = (volatile unsigned char *)dest;
    const volatile unsigned char *s = (const volatile unsigned char *)src;
    size_t i;
    if ((uintptr_t)d < (uintptr_t)s) {
        for (i = 0; i < n; i++) {
            d[i] = s[i];
        }
    } else {
        for (i = n; i > 0; i--) {
            d[i - 1u] = s[i - 1u];
        }
    }
    return dest;
}

void *memset(void *dest, int c, size_t n)
{
    volatile unsigned char *d = (volatile unsigned char *)dest;
    size_t i;
    for (i = 0; i < n; i++) {
        d[i] = (unsigned char)c;
    }
    return dest;
}

int memcmp(const void *a, const void *b, size_t n)
{
    const volatile unsigned char *x = (const volatile unsigned char *)a;
    const volatile unsigned char *y = (const volatile unsigned char *)b;
    size_t i;
    for (i = 0; i < n; i++) {
        if (x[i] != y[i]) {
            return (int)x[i] - (int)y[i];
        }
    }
    return 0;
}
