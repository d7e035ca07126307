/*
 * start.S - reset entry, trap entry and the semihosting call for the
 * rv32imac target (QEMU riscv32 virt, -bios none, M-mode, load address
 * 0x80000000; see linker/rv32imac.ld).
 */
    /* -march=rv32imac has no Zicsr: enable the CSR instructions here only. */
    .option arch, +zicsr

    .section .text.init, "ax", @progbits
    .globl _start
    .type _start, @function
_start:
    .option push
    .option norelax
    la gp, __global_pointer$
    .option pop
    /* Only hart 0 runs the program; any other hart parks. */
    csrr t0, mhartid
    bnez t0, 2f
    la sp, __stack_top
    la t0, rmk_rv_trap_entry
    csrw mtvec, t0              /* direct mode: the address is 4-aligned */
    csrw mie, zero              /* no interrupts */
    j rmk_target_c_start
2:  wfi
    j 2b
    .size _start, . - _start

/* Trap entry: every exception or interrupt is fatal. Reset the stack (the
 * trap may be a stack overflow) and report mcause/mepc/mtval from C. */
    .section .text.rmk_rv_trap, "ax", @progbits
    .balign 4
    .globl rmk_rv_trap_entry
    .type rmk_rv_trap_entry, @function
rmk_rv_trap_entry:
    la sp, __stack_top
    csrr a0, mcause
    csrr a1, mepc
    csrr a2, mtval
    j rmk_rv_trap_c
    .size rmk_rv_trap_entry, . - rmk_rv_trap_entry

/* uintptr_t rmk_target_semihost(uint32_t op, uintptr_t arg)
 * The semihosting sequence must be uncompressed and must not cross a page,
 * hence norvc and the 16-byte alignment. a0 = op, a1 = arg, result in a0. */
    .section .text.rmk_target_semihost, "ax", @progbits
    .balign 16
    .globl rmk_target_semihost
    .type rmk_target_semihost, @function
rmk_target_semihost:
    .option push
    .option norvc
    slli x0, x0, 0x1f
    ebreak
    srai x0, x0, 7
    .option pop
    ret
    .size rmk_target_semihost, . - rmk_target_semihost
