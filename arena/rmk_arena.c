/*
 * rmk_arena.c - bump allocator with marks. See rmk_arena.h for contracts.
 * No loops: every function is constant time.
 */
#include "rmk_arena.h"
#include "rmk_status.h"

static int is_pow2(size_t x) { return x != 0u && (x & (x - 1u)) == 0u; }

int rmk_arena_init(rmk_arena *arena, void *base, size_t size)
{
    uintptr_t addr;
    if (arena == NULL || base == NULL) {
        return RMK_E_ARG;
    }
    /* cppcheck-suppress misra-c2012-11.6 ; the alignment of the caller's buffer can only be
     * tested on its address */
    addr = (uintptr_t)base;
    if ((addr & ((uintptr_t)RMK_ARENA_ALIGN - 1u)) != 0u) {
        return RMK_E_ALIGN;
    }
    if (size == 0u) {
        return RMK_E_NOMEM;
    }
    if (addr + (uintptr_t)size < addr) { /* the buffer would wrap the address space */
        return RMK_E_ARG;
    }
    arena->base = (unsigned char *)base;
    arena->size = size;
    arena->used = 0u;
    arena->peak = 0u;
    arena->failures = 0u;
    return RMK_OK;
}

static void count_failure(rmk_arena *arena)
{
    if (arena->failures != UINT32_MAX) {
        arena->failures++;
    }
}

void *rmk_arena_alloc(rmk_arena *arena, size_t size, size_t align)
{
    uintptr_t start;
    size_t pad;
    size_t rounded;
    void *block;
    if (arena == NULL) {
        return NULL;
    }
    if (size == 0u || !is_pow2(align) || align > RMK_ARENA_MAX_ALIGN) {
        count_failure(arena);
        return NULL;
    }
    /* Padding that brings the next free byte to `align`. */
    /* cppcheck-suppress misra-c2012-11.4 ; the padding to an alignment is computed on the
     * address */
    start = (uintptr_t)arena->base + (uintptr_t)arena->used;
    pad = (size_t)((align - (size_t)(start & (uintptr_t)(align - 1u))) & (align - 1u));
    /* Round the length up without overflow: size <= SIZE_MAX - 7 is needed. */
    if (size > (size_t)-1 - (RMK_ARENA_ALIGN - 1u)) {
        count_failure(arena);
        return NULL;
    }
    rounded = RMK_ARENA_ROUND(size);
    /* arena->used <= arena->size always, so `left` cannot underflow. */
    if (pad > arena->size - arena->used || rounded > arena->size - arena->used - pad) {
        count_failure(arena);
        return NULL;
    }
    /* cppcheck-suppress misra-c2012-18.4 ; the bump pointer: base + used + pad stays inside the
     * caller's buffer (checked just above) */
    block = arena->base + arena->used + pad;
    arena->used += pad + rounded;
    if (arena->used > arena->peak) {
        arena->peak = arena->used;
    }
    return block;
}

size_t rmk_arena_mark(const rmk_arena *arena)
{
    return arena == NULL ? 0u : arena->used;
}

int rmk_arena_rollback(rmk_arena *arena, size_t mark)
{
    if (arena == NULL || mark > arena->used) {
        return RMK_E_ARG;
    }
    arena->used = mark;
    return RMK_OK;
}

size_t rmk_arena_used(const rmk_arena *arena) { return arena == NULL ? 0u : arena->used; }
size_t rmk_arena_left(const rmk_arena *arena) { return arena == NULL ? 0u : arena->size - arena->used; }
size_t rmk_arena_peak(const rmk_arena *arena) { return arena == NULL ? 0u : arena->peak; }
uint32_t rmk_arena_failures(const rmk_arena *arena) { return arena == NULL ? 0u : arena->failures; }
