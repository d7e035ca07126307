/*
 * fuzz_util.h - shared by the libFuzzer targets in fuzz/ (docs/fuzzing.md).
 *
 * Host only (libc). Everything is static so each target is one translation
 * unit plus the kernel and tools sources it is linked with.
 *   FUZZ_REQUIRE(cond, ...)  a property: prints the message and traps
 *   fuzz_in                  a cursor over the input bytes (0 past the end)
 *   fuzz_mesh_snap/_same     a byte-for-byte copy of a kernel mesh
 *   fuzz_write_file          the path-based readers get a file in /dev/shm
 */
#ifndef RMK_FUZZ_UTIL_H
#define RMK_FUZZ_UTIL_H

#include <stdint.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <sys/stat.h>
#include <sys/types.h>

#include "rmk.h"

#define FUZZ_REQUIRE(cond, ...)                                                          \
    do {                                                                                 \
        if (!(cond)) {                                                                   \
            fprintf(stderr, "fuzz property broken at %s:%d: %s\n  ", __FILE__, __LINE__, \
                    #cond);                                                              \
            fprintf(stderr, __VA_ARGS__);                                                \
            fputc('\n', stderr);                                                         \
            fflush(stderr);                                                              \
            __builtin_trap();                                                            \
        }                                                                                \
    } while (0)

/* ---------------------------------------------------------------- input */

typedef struct fuzz_in {
    const uint8_t *p;
    size_t n, pos;
} fuzz_in;

static inline void fuzz_in_init(fuzz_in *in, const uint8_t *p, size_t n)
{
    in->p = p;
    in->n = n;
    in->pos = 0;
}
static inline int fuzz_in_left(const fuzz_in *in) { return in->pos < in->n; }
static inline uint8_t fuzz_u8(fuzz_in *in) { return in->pos < in->n ? in->p[in->pos++] : 0u; }
static inline uint16_t fuzz_u16(fuzz_in *in)
{
    uint16_t a = fuzz_u8(in);
    return (uint16_t)(a | (uint16_t)(fuzz_u8(in) << 8));
}
static inline uint32_t fuzz_u32(fuzz_in *in)
{
    uint32_t a = fuzz_u16(in);
    return a | ((uint32_t)fuzz_u16(in) << 16);
}
static inline uint64_t fuzz_u64(fuzz_in *in)
{
    uint64_t a = fuzz_u32(in);
    return a | ((uint64_t)fuzz_u32(in) << 32);
}

/* A real from the input: mostly small grid values (so collinear points,
 * duplicates and exact ties are common), sometimes special values or raw
 * bit patterns (NaN, infinities, subnormals, huge). */
static inline rmk_real fuzz_real(fuzz_in *in)
{
    static const double special[16] = {
        0.0, -0.0, 1.0, -1.0, 0.5, 1e-300, -1e-300, 4.9e-324,
        1e9, 1.0000001e9, 1e75, 1.0000001e75, 1e300, 1e308, 3.4028234663852886e38, 0.1
    };
    uint8_t k = fuzz_u8(in);
    switch (k >> 5) {
    case 0: case 1: case 2: case 3: /* half: a grid value -8 .. 7.75 in quarters */
        return (rmk_real)((double)((int)(k & 63u) - 32) * 0.25);
    case 4: /* a fine perturbation of a small value */
        return (rmk_real)((double)((int)(k & 31u) - 16) + (double)(int16_t)fuzz_u16(in) * 1e-6);
    case 5: {
        double s = special[k & 15u];
        if (k & 16u) s = -s;
#if !RMK_REAL_DOUBLE
        if (s > 3.4e38) s = 3.4e38; /* stay a float */
        if (s < -3.4e38) s = -3.4e38;
#endif
        return (rmk_real)s;
    }
    case 6: { /* NaN / infinity */
        double inf = 1e308 * 10.0;
        double v = (k & 1u) ? inf : -inf;
        if (k & 2u) v = v - v; /* NaN */
        return (rmk_real)v;
    }
    default: { /* raw bits */
        rmk_real r;
#if RMK_REAL_DOUBLE
        uint64_t b = fuzz_u64(in);
#else
        uint32_t b = fuzz_u32(in);
#endif
        memcpy(&r, &b, sizeof r);
        return r;
    }
    }
}

/* ------------------------------------------------------------ snapshots */

/* A copy of every array of a mesh over its whole capacity, plus the
 * header, in one malloc'ed block. */
typedef struct fuzz_mesh_snap {
    rmk_mesh2 head;
    unsigned char *bytes;
    size_t len;
} fuzz_mesh_snap;

static inline size_t fuzz__mesh_bytes(const rmk_mesh2 *m)
{
    size_t V = m->max_vertices, T = m->max_triangles;
    return 3u * V * sizeof(rmk_real) + V * sizeof(rmk_index) + V + 6u * T * sizeof(rmk_index);
}

static inline void fuzz__gather(const rmk_mesh2 *m, unsigned char *out)
{
    size_t V = m->max_vertices, T = m->max_triangles, o = 0;
    memcpy(out + o, m->xy, 2u * V * sizeof(rmk_real)); o += 2u * V * sizeof(rmk_real);
    memcpy(out + o, m->h, V * sizeof(rmk_real)); o += V * sizeof(rmk_real);
    memcpy(out + o, m->vtri, V * sizeof(rmk_index)); o += V * sizeof(rmk_index);
    memcpy(out + o, m->vflag, V); o += V;
    memcpy(out + o, m->tri, 3u * T * sizeof(rmk_index)); o += 3u * T * sizeof(rmk_index);
    memcpy(out + o, m->adj, 3u * T * sizeof(rmk_index));
}

static inline void fuzz_mesh_snap_take(fuzz_mesh_snap *s, const rmk_mesh2 *m)
{
    size_t len = fuzz__mesh_bytes(m);
    if (s->bytes == NULL || s->len != len) {
        free(s->bytes);
        s->bytes = (unsigned char *)malloc(len);
        if (s->bytes == NULL) abort();
        s->len = len;
    }
    s->head = *m;
    fuzz__gather(m, s->bytes);
}

/* 1 iff m is byte for byte the snapshot (header and every array). */
static inline int fuzz_mesh_snap_same(const fuzz_mesh_snap *s, const rmk_mesh2 *m)
{
    unsigned char *now;
    int same;
    if (memcmp(&s->head, m, sizeof *m) != 0) return 0;
    now = (unsigned char *)malloc(s->len);
    if (now == NULL) abort();
    fuzz__gather(m, now);
    same = memcmp(now, s->bytes, s->len) == 0;
    free(now);
    return same;
}

static inline void fuzz_mesh_snap_free(fuzz_mesh_snap *s)
{
    free(s->bytes);
    s->bytes = NULL;
    s->len = 0;
}

/* The mesh passes rmk_mesh2_check, else trap with the fault and `what`. */
static inline void fuzz_mesh_valid(const rmk_mesh2 *mesh, const char *what)
{
    rmk_mesh2_check_report rep;
    int st = rmk_mesh2_check(mesh, &rep);
    FUZZ_REQUIRE(st == RMK_OK, "rmk_mesh2_check after %s: %s, fault %s at %zu", what,
                 rmk_status_str(st), rmk_mesh2_fault_str(rep.fault), rep.where);
}

/* ---------------------------------------------------------------- files */

/* A directory of this process for the reader inputs: /dev/shm if there,
 * else $TMPDIR or /tmp. */
static char fuzz__dir[256];

static inline void fuzz__cleanup(void);

static inline const char *fuzz_tmp_dir(void)
{
    if (fuzz__dir[0] == '\0') {
        struct stat st;
        const char *base = "/dev/shm";
        if (stat(base, &st) != 0 || !S_ISDIR(st.st_mode)) {
            base = getenv("TMPDIR");
            if (base == NULL || base[0] == '\0') base = "/tmp";
        }
        snprintf(fuzz__dir, sizeof fuzz__dir, "%s/rmk-fuzz-%ld", base, (long)getpid());
        if (mkdir(fuzz__dir, 0700) != 0 && stat(fuzz__dir, &st) != 0) {
            perror(fuzz__dir);
            abort();
        }
        atexit(fuzz__cleanup);
    }
    return fuzz__dir;
}

static inline void fuzz_tmp_path(char *out, size_t outsz, const char *name)
{
    snprintf(out, outsz, "%s/%s", fuzz_tmp_dir(), name);
}

static inline void fuzz_write_file(const char *path, const uint8_t *data, size_t n)
{
    FILE *f = fopen(path, "wb");
    if (f == NULL) { perror(path); abort(); }
    if (n > 0 && fwrite(data, 1, n, f) != n) { perror(path); abort(); }
    if (fclose(f) != 0) { perror(path); abort(); }
}

static const char *const fuzz__names[] = { "in.msh", "in.mesh", "in.sol", "rt.msh", "rt.mesh", "rt.sol" };

static inline void fuzz__cleanup(void)
{
    size_t i;
    char p[320];
    for (i = 0; i < sizeof fuzz__names / sizeof fuzz__names[0]; i++) {
        snprintf(p, sizeof p, "%s/%s", fuzz__dir, fuzz__names[i]);
        remove(p);
    }
    rmdir(fuzz__dir);
}

#endif /* RMK_FUZZ_UTIL_H */
