/*
 * rmk_port.h - the only functions the kernel calls outside itself.
 *
 * A firmware provides these two hooks (port/<platform>/ has ready ones for
 * the host, Cortex-M and RISC-V). Both must be safe to call at any time
 * after start-up, must not allocate and must return in bounded time.
 */
#ifndef RMK_PORT_H
#define RMK_PORT_H

#include <stdint.h>

/* A free-running counter of CPU cycles (or of any fixed time unit). It may
 * wrap; rmk only uses differences of two readings taken less than one wrap
 * apart, computed modulo 2^32. Host: nanoseconds of CLOCK_MONOTONIC;
 * Cortex-M: DWT CYCCNT where present, else SysTick; RISC-V: mcycle. */
uint32_t rmk_port_cycles(void);

/* Write a NUL-terminated text to the firmware's log. A firmware without
 * output implements it as an empty function. */
void rmk_port_log(const char *text);

#endif /* RMK_PORT_H */
