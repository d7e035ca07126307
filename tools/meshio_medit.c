/*
 * meshio_medit.c - Medit / mmg ASCII meshes (.mesh) and solutions (.sol).
 *
 * Read: MeshVersionFormatted 1 or 2, Dimension 2 (or 3 with every z
 * equal), Vertices (x y [z] ref), Triangles (v1 v2 v3 ref, 1-based); any
 * other keyword (Edges, Corners, RequiredVertices, Ridges, ...) is skipped
 * with its numbers. '#' starts a comment. The .sol beside the .mesh, if
 * present, gives the field "h" (SolAtVertices; scalar type 1; other types
 * become fields "sol2", ...).
 * Write: Dimension 2 .mesh, and a .sol with the field "h" or else the first scalar field if any
 * (without one, a .sol of the same basename is removed).
 */
#include "meshio.h"
#include "meshio_fmt.h"

#include <ctype.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_ITEMS ((uint64_t)UINT32_MAX - 1u)

static int kw_is(const meshio_lex *lx, const char *kw)
{
    const char *s = lx->tok;
    if (s == NULL) return 0;
    for (; *s && *kw; s++, kw++)
        if (tolower((unsigned char)*s) != tolower((unsigned char)*kw)) return 0;
    return *s == '\0' && *kw == '\0';
}

static int tok_numeric(const meshio_lex *lx)
{
    char c = lx->tok[0];
    return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.';
}

/* Skips the numbers after an unknown keyword. Returns 1 with the next
 * keyword as the current token, 0 at end of file. */
static int skip_numbers(meshio_lex *lx)
{
    while (meshio_lex_next(lx))
        if (!tok_numeric(lx)) return 1;
    return 0;
}

static int read_header_kw(meshio_lex *lx, int *version, int *dim)
{
    long long v;
    if (kw_is(lx, "MeshVersionFormatted")) {
        if (meshio_lex_int(lx, "MeshVersionFormatted", -1000000, 1000000, &v) != 0) return -1;
        if (v != 1 && v != 2)
            return meshio_lex_fail(lx, "unsupported MeshVersionFormatted %lld (supported: 1, 2)", v);
        *version = (int)v;
        return 1;
    }
    if (kw_is(lx, "Dimension")) {
        if (meshio_lex_int(lx, "Dimension", -1000000, 1000000, &v) != 0) return -1;
        if (v != 2 && v != 3) return meshio_lex_fail(lx, "unsupported Dimension %lld (supported: 2, 3)", v);
        *dim = (int)v;
        return 1;
    }
    return 0;
}

static int read_mesh_body(meshio_lex *lx, meshio_mesh *m)
{
    int version = 0, dim = 0, have = 0, have_vertices = 0;
    long tri_line = 0;
    double z0 = 0.0;
    for (;;) {
        int h;
        if (!have && !meshio_lex_next(lx)) break;
        have = 0;
        if (tok_numeric(lx))
            return meshio_lex_fail(lx, "expected a keyword, found '%s'", lx->tokbuf);
        h = read_header_kw(lx, &version, &dim);
        if (h < 0) return -1;
        if (h > 0) continue;
        if (version == 0) return meshio_lex_fail(lx, "not a Medit file: expected MeshVersionFormatted, found '%s'", lx->tokbuf);
        if (kw_is(lx, "End")) break;
        if (dim == 0) return meshio_lex_fail(lx, "'%s' before Dimension", lx->tokbuf);
        if (kw_is(lx, "Vertices")) {
            uint64_t n, i;
            if (have_vertices) return meshio_lex_fail(lx, "second Vertices section");
            if (meshio_lex_count(lx, "vertex count", MAX_ITEMS, &n) != 0) return -1;
            if (meshio_lex_check_room(lx, n, 2u * (size_t)(dim + 1), "vertex count") != 0) return -1;
            m->xy = malloc((n ? n : 1) * 2 * sizeof *m->xy);
            m->vref = malloc((n ? n : 1) * sizeof *m->vref);
            if (m->xy == NULL || m->vref == NULL) return meshio_lex_fail(lx, "out of memory");
            for (i = 0; i < n; i++) {
                long long ref;
                if (meshio_lex_real(lx, "vertex x", &m->xy[2 * i]) != 0) return -1;
                if (meshio_lex_real(lx, "vertex y", &m->xy[2 * i + 1]) != 0) return -1;
                if (dim == 3) {
                    double z;
                    if (meshio_lex_real(lx, "vertex z", &z) != 0) return -1;
                    if (i == 0) z0 = z;
                    else if (z != z0)
                        return meshio_lex_fail(lx, "Dimension 3 mesh is not planar: z = %.17g here, %.17g at vertex 1 (only constant z is supported)", z, z0);
                }
                if (meshio_lex_int(lx, "vertex reference", INT32_MIN, INT32_MAX, &ref) != 0) return -1;
                m->vref[i] = (int32_t)ref;
            }
            m->nv = (size_t)n;
            have_vertices = 1;
        } else if (kw_is(lx, "Triangles")) {
            uint64_t n, i;
            if (!have_vertices) return meshio_lex_fail(lx, "Triangles before Vertices");
            if (m->tri != NULL) return meshio_lex_fail(lx, "second Triangles section");
            tri_line = lx->tok_line;
            if (meshio_lex_count(lx, "triangle count", MAX_ITEMS, &n) != 0) return -1;
            if (meshio_lex_check_room(lx, n, 8, "triangle count") != 0) return -1;
            m->tri = malloc((n ? n : 1) * 3 * sizeof *m->tri);
            m->tref = malloc((n ? n : 1) * sizeof *m->tref);
            if (m->tri == NULL || m->tref == NULL) return meshio_lex_fail(lx, "out of memory");
            for (i = 0; i < n; i++) {
                int k;
                long long ref;
                for (k = 0; k < 3; k++) {
                    uint64_t v;
                    if (meshio_lex_count(lx, "triangle vertex", MAX_ITEMS, &v) != 0) return -1;
                    if (v < 1 || v > m->nv)
                        return meshio_lex_fail(lx, "triangle %llu: vertex %llu out of range [1, %zu]",
                                               (unsigned long long)(i + 1), (unsigned long long)v, m->nv);
                    m->tri[3 * i + (size_t)k] = (uint32_t)(v - 1);
                }
                if (meshio_lex_int(lx, "triangle reference", INT32_MIN, INT32_MAX, &ref) != 0) return -1;
                m->tref[i] = (int32_t)ref;
            }
            m->nt = (size_t)n;
        } else {
            /* Edges, Corners, RequiredVertices, Ridges, Normals, ...: skip. */
            if (!skip_numbers(lx)) break;
            have = 1;
        }
    }
    if (!have_vertices) return meshio_fail(lx->err, lx->path, lx->last_line, "no Vertices section");
    if (m->nt == 0)
        return meshio_fail(lx->err, lx->path, tri_line ? tri_line : lx->last_line, "no triangles");
    return 0;
}

int meshio_read_sol(const char *path, meshio_mesh *m, const char *first_name, meshio_error *err)
{
    meshio_lex lx;
    int version = 0, dim = 0, have = 0, got = 0, rc = 0;
    if (meshio_lex_open(&lx, path, err) != 0) return -1;
    lx.hash_comments = 1;
    for (;;) {
        int h;
        if (!have && !meshio_lex_next(&lx)) break;
        have = 0;
        if (tok_numeric(&lx)) { rc = meshio_lex_fail(&lx, "expected a keyword, found '%s'", lx.tokbuf); break; }
        h = read_header_kw(&lx, &version, &dim);
        if (h < 0) { rc = -1; break; }
        if (h > 0) continue;
        if (version == 0) { rc = meshio_lex_fail(&lx, "not a Medit .sol file: expected MeshVersionFormatted"); break; }
        if (kw_is(&lx, "End")) break;
        if (dim == 0) { rc = meshio_lex_fail(&lx, "'%s' before Dimension", lx.tokbuf); break; }
        if (kw_is(&lx, "SolAtVertices") && !got) {
            uint64_t n, ntypes, k, i;
            int ncomp[16], total = 0;
            size_t first = m->nfields;
            if (meshio_lex_count(&lx, "solution count", MAX_ITEMS, &n) != 0) { rc = -1; break; }
            if (n != m->nv) {
                rc = meshio_lex_fail(&lx, "SolAtVertices count %llu differs from the %zu mesh vertices",
                                     (unsigned long long)n, m->nv);
                break;
            }
            if (meshio_lex_count(&lx, "number of solution types", 16, &ntypes) != 0) { rc = -1; break; }
            if (ntypes == 0) { rc = meshio_lex_fail(&lx, "SolAtVertices with no solution type"); break; }
            for (k = 0; k < ntypes; k++) {
                long long t;
                if (meshio_lex_int(&lx, "solution type", 1, 3, &t) != 0) { rc = -1; break; }
                ncomp[k] = t == 1 ? 1 : t == 2 ? dim : dim * (dim + 1) / 2;
                total += ncomp[k];
            }
            if (rc != 0) break;
            if (meshio_lex_check_room(&lx, n, 2u * (size_t)total, "solution count") != 0) { rc = -1; break; }
            for (k = 0; k < ntypes; k++) {
                char name[MESHIO_NAME_MAX];
                if (k == 0 && ncomp[0] == 1) snprintf(name, sizeof name, "%s", first_name);
                else snprintf(name, sizeof name, "sol%llu", (unsigned long long)(k + 1));
                if (meshio_add_field(m, name, ncomp[k], NULL) == NULL) { rc = meshio_lex_fail(&lx, "out of memory"); break; }
            }
            if (rc != 0) break;
            for (i = 0; i < n && rc == 0; i++)
                for (k = 0; k < ntypes && rc == 0; k++) {
                    meshio_field *f = &m->fields[first + k];
                    int c;
                    for (c = 0; c < f->ncomp && rc == 0; c++)
                        rc = meshio_lex_real(&lx, "solution value", &f->values[(size_t)f->ncomp * i + (size_t)c]);
                }
            if (rc != 0) break;
            got = 1;
        } else {
            if (!skip_numbers(&lx)) break;
            have = 1;
        }
    }
    if (rc == 0 && !got) rc = meshio_fail(err, path, lx.last_line, "no SolAtVertices section");
    meshio_lex_close(&lx);
    return rc;
}

int meshio_read_medit(const char *path, meshio_mesh *m, meshio_error *err)
{
    meshio_lex lx;
    char sol[4096];
    FILE *f;
    int rc;
    meshio_init(m);
    if (meshio_lex_open(&lx, path, err) != 0) return -1;
    lx.hash_comments = 1;
    rc = read_mesh_body(&lx, m);
    meshio_lex_close(&lx);
    if (rc == 0 && meshio_sol_path(path, sol, sizeof sol) == 0 && (f = fopen(sol, "rb")) != NULL) {
        fclose(f);
        rc = meshio_read_sol(sol, m, "h", err);
    }
    if (rc != 0) meshio_free(m);
    return rc;
}

int meshio_write_medit(const char *path, const meshio_mesh *m, meshio_error *err)
{
    FILE *f;
    size_t i, k;
    int bad;
    char sol[4096];
    const meshio_field *fd = NULL;
    meshio_out *o;
    f = fopen(path, "w");
    if (f == NULL) return meshio_fail(err, path, 0, "cannot create: %s", strerror(errno));
    o = malloc(sizeof *o);
    if (o == NULL) {
        fclose(f);
        return meshio_fail(err, path, 0, "out of memory");
    }
    meshio_out_init(o, f);
    meshio_out_str(o, "MeshVersionFormatted 2\n\nDimension 2\n\nVertices\n");
    meshio_out_u64(o, m->nv);
    meshio_out_char(o, '\n');
    for (i = 0; i < m->nv; i++) {
        meshio_out_g17(o, m->xy[2 * i]);
        meshio_out_char(o, ' ');
        meshio_out_g17(o, m->xy[2 * i + 1]);
        meshio_out_char(o, ' ');
        meshio_out_i64(o, m->vref ? (int64_t)m->vref[i] : 0);
        meshio_out_char(o, '\n');
    }
    meshio_out_str(o, "\nTriangles\n");
    meshio_out_u64(o, m->nt);
    meshio_out_char(o, '\n');
    for (i = 0; i < m->nt; i++) {
        for (k = 0; k < 3; k++) {
            meshio_out_u64(o, (uint64_t)m->tri[3 * i + k] + 1u);
            meshio_out_char(o, ' ');
        }
        meshio_out_i64(o, m->tref ? (int64_t)m->tref[i] : 0);
        meshio_out_char(o, '\n');
    }
    meshio_out_str(o, "\nEnd\n");
    bad = meshio_out_flush(o) != 0 || ferror(f);
    if (fclose(f) != 0) bad = 1;
    if (bad) {
        free(o);
        return meshio_fail(err, path, 0, "write error");
    }
    /* The size field: the one named "h" (what gradlimit and sizefield
     * write), else the first scalar field. */
    fd = meshio_find_field(m, "h");
    if (fd != NULL && fd->ncomp != 1) fd = NULL;
    for (k = 0; k < m->nfields && fd == NULL; k++)
        if (m->fields[k].ncomp == 1) fd = &m->fields[k];
    if (meshio_sol_path(path, sol, sizeof sol) != 0) {
        free(o);
        return meshio_fail(err, path, 0, "path too long");
    }
    if (fd == NULL) {
        /* No sizes: drop a stale .sol so that the pair stays consistent. */
        free(o);
        remove(sol);
        return 0;
    }
    f = fopen(sol, "w");
    if (f == NULL) {
        free(o);
        return meshio_fail(err, sol, 0, "cannot create: %s", strerror(errno));
    }
    meshio_out_init(o, f);
    meshio_out_str(o, "MeshVersionFormatted 2\n\nDimension 2\n\nSolAtVertices\n");
    meshio_out_u64(o, m->nv);
    meshio_out_str(o, "\n1 1\n");
    for (i = 0; i < m->nv; i++) {
        meshio_out_g17(o, fd->values[i]);
        meshio_out_char(o, '\n');
    }
    meshio_out_str(o, "\nEnd\n");
    bad = meshio_out_flush(o) != 0 || ferror(f);
    free(o);
    if (fclose(f) != 0) bad = 1;
    if (bad) return meshio_fail(err, sol, 0, "write error");
    return 0;
}
