/*
 * rmk_arena.h - a bump allocator over one caller-owned buffer.
 *
 * Every byte rmk uses comes from an arena the caller owns. Allocation is a
 * pointer bump (constant time); memory comes back only by rolling back to a
 * mark, so an operation that fails part-way returns every byte it took:
 *
 *     size_t m = rmk_arena_mark(a);
 *     ... allocations, some fail ...
 *     rmk_arena_rollback(a, m);
 *
 * Diagnostics follow o1heap: bytes used, left, the peak and the number of
 * failed requests. Nothing here calls malloc or libc.
 */
#ifndef RMK_ARENA_H
#define RMK_ARENA_H

#include <stddef.h>
#include <stdint.h>

/* Alignment of the arena base and the largest alignment an allocation may
 * ask for. 8 covers double and uint64_t on every target. */
#define RMK_ARENA_ALIGN 8u
#define RMK_ARENA_MAX_ALIGN 64u

/* Bytes an array of n elements of size s takes in an arena, rounded up to
 * RMK_ARENA_ALIGN (every rmk allocation is a multiple of it). */
#define RMK_ARENA_ROUND(bytes) \
    ((((size_t)(bytes)) + ((size_t)RMK_ARENA_ALIGN - 1u)) & ~((size_t)RMK_ARENA_ALIGN - 1u))
#define RMK_ARENA_ARRAY_BYTES(n, s) RMK_ARENA_ROUND((size_t)(n) * (size_t)(s))

typedef struct rmk_arena {
    unsigned char *base; /* first byte, aligned to RMK_ARENA_ALIGN */
    size_t size;         /* bytes in the buffer */
    size_t used;         /* bytes handed out (offset of the next allocation) */
    size_t peak;         /* largest `used` ever seen */
    uint32_t failures;   /* allocation requests refused (saturates at UINT32_MAX) */
} rmk_arena;

/* Makes `arena` hand out the `size` bytes at `base`.
 * Fails, leaving *arena untouched, iff arena == NULL or base == NULL
 * (RMK_E_ARG), base is not a multiple of RMK_ARENA_ALIGN (RMK_E_ALIGN),
 * size == 0 (RMK_E_NOMEM) or base + size would wrap the address space
 * (RMK_E_ARG). Returns RMK_OK otherwise. Constant time. */
int rmk_arena_init(rmk_arena *arena, void *base, size_t size);

/* Returns `size` bytes aligned to `align` (a power of two, at most
 * RMK_ARENA_MAX_ALIGN); the block's length is rounded up to a multiple of
 * RMK_ARENA_ALIGN. Returns NULL iff arena == NULL, size == 0, align is not
 * a power of two or exceeds RMK_ARENA_MAX_ALIGN, or too few bytes are left;
 * each refusal of a non-NULL arena counts in `failures`. Constant time.
 * The bytes are not cleared. */
void *rmk_arena_alloc(rmk_arena *arena, size_t size, size_t align);

/* The current fill level, to roll back to later. 0 for a NULL arena. */
size_t rmk_arena_mark(const rmk_arena *arena);

/* Returns every byte allocated since `mark` was taken. Fails with RMK_E_ARG
 * (and changes nothing) iff arena == NULL or mark > used. Constant time. */
int rmk_arena_rollback(rmk_arena *arena, size_t mark);

/* Diagnostics; each returns 0 for a NULL arena. */
size_t rmk_arena_used(const rmk_arena *arena);
size_t rmk_arena_left(const rmk_arena *arena);  /* size - used */
size_t rmk_arena_peak(const rmk_arena *arena);
uint32_t rmk_arena_failures(const rmk_arena *arena);

#endif /* RMK_ARENA_H */
