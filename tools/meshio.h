/*
 * meshio.h - the host tool's in-memory triangle mesh and its file formats.
 *
 * Host only (libc, malloc). Formats are chosen by file extension:
 *   .msh   read Gmsh MSH 2.2 and 4.1 ASCII, write MSH 2.2 ASCII
 *   .mesh  read/write Medit (mmg), per-vertex sizes in a .sol beside it
 *   .vtk   write legacy VTK ASCII (UNSTRUCTURED_GRID)
 *   .svg   write a picture of the triangles coloured by quality
 *
 * Every function that can fail returns 0 on success and -1 on error, with a
 * message "FILE:LINE: what" (or "FILE: what" when no line applies) in the
 * meshio_error. Nothing is printed.
 */
#ifndef MESHIO_H
#define MESHIO_H

#include <stddef.h>
#include <stdint.h>

#define MESHIO_NAME_MAX 64
#define MESHIO_MSG_MAX 768

/* One named per-node field: values[ncomp * v + c]. */
typedef struct meshio_field {
    char name[MESHIO_NAME_MAX];
    int ncomp;
    double *values;
} meshio_field;

typedef struct meshio_mesh {
    size_t nv, nt;
    double *xy;        /* [2 nv] x0 y0 x1 y1 ... */
    uint32_t *tri;     /* [3 nt] 0-based vertex indices, as stored in the file */
    int32_t *vref;     /* [nv] vertex references (Medit), or NULL */
    int32_t *tref;     /* [nt] triangle references (Medit ref, MSH physical tag), or NULL */
    uint64_t *vtag;    /* [nv] node tags of the file (MSH), or NULL: then tag = index + 1 */
    uint64_t *ttag;    /* [nt] element tags of the file (MSH), or NULL: then tag = index + 1 */
    size_t nfields;
    meshio_field *fields;
    /* What the reader skipped (for notes). */
    size_t skipped_points_lines; /* MSH element types 15 and 1 */
    size_t skipped_other;        /* other MSH element types */
    /* Per-triangle fields: efields[k].values[ncomp * t + c] for triangle t
     * (MSH $ElementData). Triangles keep their order, so nothing to remap. */
    size_t nefields;
    meshio_field *efields;
    /* $ElementData values given for skipped (non-triangle) elements. */
    size_t skipped_element_values;
} meshio_mesh;

typedef struct meshio_error {
    char msg[MESHIO_MSG_MAX];
} meshio_error;

typedef enum meshio_format {
    MESHIO_FMT_UNKNOWN = 0,
    MESHIO_FMT_MSH,
    MESHIO_FMT_MEDIT,
    MESHIO_FMT_VTK,
    MESHIO_FMT_SVG
} meshio_format;

/* The format named by the extension of path (case-insensitive). */
meshio_format meshio_format_of(const char *path);
int meshio_can_read(meshio_format f);
int meshio_can_write(meshio_format f);

void meshio_init(meshio_mesh *m);
void meshio_free(meshio_mesh *m);   /* frees everything and re-inits */

/* Reads path into m (which must be freshly initialised or freed). On error
 * m is left empty (everything freed). */
int meshio_read(const char *path, meshio_mesh *m, meshio_error *err);
int meshio_write(const char *path, const meshio_mesh *m, meshio_error *err);

/* Per format. */
int meshio_read_msh(const char *path, meshio_mesh *m, meshio_error *err);
int meshio_write_msh(const char *path, const meshio_mesh *m, meshio_error *err);
int meshio_read_medit(const char *path, meshio_mesh *m, meshio_error *err);
int meshio_write_medit(const char *path, const meshio_mesh *m, meshio_error *err);
int meshio_write_vtk(const char *path, const meshio_mesh *m, meshio_error *err);
int meshio_write_svg(const char *path, const meshio_mesh *m, meshio_error *err);

/* Reads a Medit .sol (SolAtVertices, one value set per mesh vertex) into
 * new fields of m: the first scalar one named first_name, others "sol2"... */
int meshio_read_sol(const char *path, meshio_mesh *m, const char *first_name, meshio_error *err);

/* The .sol path beside a .mesh path (same basename). Returns 0, or -1 if
 * out is too small. */
int meshio_sol_path(const char *mesh_path, char *out, size_t outsz);

/* Adds a field of nv*ncomp values (copied if values != NULL, else zeros).
 * Returns the field or NULL when out of memory. */
meshio_field *meshio_add_field(meshio_mesh *m, const char *name, int ncomp, const double *values);
meshio_field *meshio_find_field(const meshio_mesh *m, const char *name);

/* Per-triangle fields: like meshio_add_field / meshio_find_field, with
 * nt*ncomp values (values[ncomp * t + c]), in their own name space. */
meshio_field *meshio_add_efield(meshio_mesh *m, const char *name, int ncomp, const double *values);
meshio_field *meshio_find_efield(const meshio_mesh *m, const char *name);

/* Removes the vertices no triangle uses (and their field values, refs and
 * tags), renumbering the triangles. Returns how many were removed, or
 * (size_t)-1 when out of memory (m unchanged). */
size_t meshio_compact(meshio_mesh *m);

/* Twice the signed area (> 0 counter-clockwise) and the quality
 * q = (b+c-a)(c+a-b)(a+b-c)/(abc) in [0, 1] of a triangle. */
double meshio_tri_area2(const double *p0, const double *p1, const double *p2);
double meshio_tri_quality(const double *p0, const double *p1, const double *p2);

/* Sets err to "path:line: fmt..." (line 0: "path: fmt..."). Returns -1. */
int meshio_fail(meshio_error *err, const char *path, long line, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

/* ---- Shared lexer for the ASCII readers (meshio_lex.c) ---- */
typedef struct meshio_lex {
    char *buf;         /* the whole file, NUL-terminated */
    size_t len, pos;
    long line;         /* line of the next character */
    long tok_line;     /* line of the last token returned */
    long last_line;    /* last line of the file that has content */
    int hash_comments; /* Medit: '#' starts a comment up to the end of line */
    const char *path;
    meshio_error *err;
    const char *tok;   /* last token (points into a scratch copy) */
    char tokbuf[128];  /* NUL-terminated copy of the last token (truncated) */
    size_t toklen;     /* its real length */
} meshio_lex;

int meshio_lex_open(meshio_lex *lx, const char *path, meshio_error *err);
void meshio_lex_close(meshio_lex *lx);
/* Next whitespace-separated token: 1 found, 0 end of file. */
int meshio_lex_next(meshio_lex *lx);
/* Like next, but end of file is an error mentioning `what`. */
int meshio_lex_need(meshio_lex *lx, const char *what);
/* Skips the rest of the current line. */
void meshio_lex_skip_line(meshio_lex *lx);
/* Reads an unsigned count; rejects negatives, non-numbers, values above max. */
int meshio_lex_count(meshio_lex *lx, const char *what, uint64_t max, uint64_t *out);
int meshio_lex_int(meshio_lex *lx, const char *what, long long lo, long long hi, long long *out);
int meshio_lex_real(meshio_lex *lx, const char *what, double *out);
/* A string: "quoted (may hold spaces)" or a bare token. */
int meshio_lex_string(meshio_lex *lx, const char *what, char *out, size_t outsz);
/* Bytes left to read: a count N of entries, each at least `min_bytes` long,
 * cannot be present if N * min_bytes > bytes left. */
int meshio_lex_check_room(meshio_lex *lx, uint64_t n, size_t min_bytes, const char *what);
int meshio_lex_fail(meshio_lex *lx, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

#endif /* MESHIO_H */
