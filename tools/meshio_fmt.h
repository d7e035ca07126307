/*
 * meshio_fmt.h - fast text output for the mesh writers.
 *
 * The writers print hundreds of thousands of numbers; fprintf's "%.17g"
 * was 40% of the instructions of `rmk mesh circle -s 0.025 -o OUT.msh`
 * (callgrind: 2.2e9 of 5.5e9). meshio_fmt_g17 gives the same characters
 * as "%.17g" (so files stay byte for byte as before and read back to the
 * same doubles) from exact integer arithmetic, and falls back to snprintf
 * where its fast path does not apply (docs/formats.md, "Writing numbers").
 * meshio_out buffers a FILE in large blocks.
 */
#ifndef MESHIO_FMT_H
#define MESHIO_FMT_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

/* Longest text of one number: "-1.2345678901234567e-308" is 24 chars. */
#define MESHIO_FMT_MAX 32

/* Writes x as printf("%.17g", x) would into buf (at least MESHIO_FMT_MAX
 * bytes), NUL-terminated; returns the length. */
size_t meshio_fmt_g17(char *buf, double x);

/* Decimal text of an unsigned / signed integer; returns the length. */
size_t meshio_fmt_u64(char *buf, uint64_t v);
size_t meshio_fmt_i64(char *buf, int64_t v);

/* A FILE with its own block buffer. */
typedef struct {
    FILE *f;
    size_t n;
    int bad;
    char buf[1 << 16];
} meshio_out;

void meshio_out_init(meshio_out *o, FILE *f);
void meshio_out_str(meshio_out *o, const char *s);
void meshio_out_char(meshio_out *o, char c);
void meshio_out_g17(meshio_out *o, double x);
void meshio_out_u64(meshio_out *o, uint64_t v);
void meshio_out_i64(meshio_out *o, int64_t v);
/* "x y 0\n": a planar point with z = 0 (the .msh and .vtk node rows). */
void meshio_out_xy0(meshio_out *o, double x, double y);
/* Writes what is buffered; 0, or -1 if any write failed. */
int meshio_out_flush(meshio_out *o);

#endif
