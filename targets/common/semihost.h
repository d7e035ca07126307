/*
 * semihost.h - the few semihosting calls the emulated targets need.
 *
 * Arm: `bkpt 0xab`, r0 = operation, r1 = argument.
 * RISC-V: `slli x0,x0,0x1f; ebreak; srai x0,x0,7` (uncompressed, 16-byte
 * aligned, see targets/riscv/start.S), a0 = operation, a1 = argument.
 * QEMU must run with -semihosting-config enable=on,target=native.
 */
#ifndef RMK_TARGET_SEMIHOST_H
#define RMK_TARGET_SEMIHOST_H

#include <stdint.h>

#define RMK_SH_SYS_WRITE0 0x04u
#define RMK_SH_SYS_EXIT_EXTENDED 0x20u
#define RMK_SH_ADP_STOPPED_APPLICATION_EXIT 0x20026u

/* One raw semihosting call. */
uintptr_t rmk_target_semihost(uint32_t op, uintptr_t arg);

/* Writes a NUL-terminated text to the host's console (SYS_WRITE0). */
void rmk_target_write0(const char *text);

/* Writes `v` as 0x-prefixed, 8-digit hexadecimal. */
void rmk_target_puthex(uint32_t v);

/* Writes `v` in decimal. */
void rmk_target_putdec(uint32_t v);

/* Ends the program: QEMU exits with `status` (SYS_EXIT_EXTENDED). */
void rmk_target_exit(int status) __attribute__((noreturn));

/* Start-up helpers shared by every target (targets/common/crt.c). */
void rmk_target_c_start(void) __attribute__((noreturn));
/* Bytes of the reserved stack touched so far (high-water mark) and whether
 * the lowest word of the stack region was overwritten (likely overflow). */
uint32_t rmk_target_stack_used(void);
int rmk_target_stack_overflowed(void);
uint32_t rmk_target_stack_size(void);

#endif /* RMK_TARGET_SEMIHOST_H */
