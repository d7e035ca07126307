/*
 * fuzz_meshfile.h - what fuzz_msh and fuzz_medit check after a reader ran
 * (docs/fuzzing.md). Double / uint32 configuration (the tool's).
 *
 * fuzz_meshfile_after_read(path, m, rc, err, writer):
 *   - failed read: m is empty again (everything freed) and the message
 *     starts with the path;
 *   - successful read: nt >= 1, every corner < nv, every coordinate finite,
 *     every field has its values;
 *   - meshio_compact: removes exactly the unused nodes, keeps every
 *     triangle's corner coordinates bit for bit, leaves every node used;
 *   - tool_kmesh_load (the tool's import path): success => rmk_mesh2_check
 *     passes, the counts and the coordinates are the file's; failure =>
 *     a documented import status;
 *   - with a scalar node field > 0: rmk_gradlimit succeeds with
 *     0 < h <= h0 everywhere and gives the scratch back; a field with a
 *     value <= 0 is refused with RMK_E_ARG and h untouched;
 *   - the writer given (MSH 2.2 or Medit) round-trips the mesh: write,
 *     read back, same counts, coordinates and corners bit for bit.
 */
#ifndef RMK_FUZZ_MESHFILE_H
#define RMK_FUZZ_MESHFILE_H

#include <math.h>
#include "fuzz_util.h"
#include "meshio.h"
#include "kmesh.h"

typedef int (*fuzz_writer_fn)(const char *path, const meshio_mesh *m, meshio_error *err);
typedef int (*fuzz_reader_fn)(const char *path, meshio_mesh *m, meshio_error *err);

static FILE *fuzz__devnull;

static inline int fuzz__import_status_ok(int st)
{
    switch (st) {
    case RMK_E_CAPACITY: case RMK_E_NOMEM: case RMK_E_NONFINITE: case RMK_E_INDEX:
    case RMK_E_REPEATED: case RMK_E_DEGENERATE: case RMK_E_NONMANIFOLD: case RMK_E_FOLDED:
    case RMK_E_NONMANIFOLD_VERTEX: case RMK_E_ISOLATED: case RMK_E_RANGE: case RMK_E_FOLDED_VERTEX:
        return 1;
    default:
        return 0;
    }
}

static inline void fuzz__check_host_mesh(const meshio_mesh *m, const char *what)
{
    size_t i, k;
    FUZZ_REQUIRE(m->nt >= 1 && m->nv >= 1, "%s: nv %zu nt %zu", what, m->nv, m->nt);
    FUZZ_REQUIRE(m->xy != NULL && m->tri != NULL, "%s: arrays missing", what);
    for (i = 0; i < 3 * m->nt; i++)
        FUZZ_REQUIRE(m->tri[i] < m->nv, "%s: corner %zu = %u, nv %zu", what, i, (unsigned)m->tri[i], m->nv);
    for (i = 0; i < 2 * m->nv; i++)
        FUZZ_REQUIRE(isfinite(m->xy[i]), "%s: coordinate %zu not finite", what, i);
    for (k = 0; k < m->nfields; k++)
        FUZZ_REQUIRE(m->fields[k].ncomp >= 1 && m->fields[k].values != NULL, "%s: field %zu", what, k);
    for (k = 0; k < m->nefields; k++)
        FUZZ_REQUIRE(m->efields[k].ncomp >= 1 && m->efields[k].values != NULL, "%s: efield %zu", what, k);
}

static inline void fuzz__check_empty(const meshio_mesh *m, const char *what)
{
    FUZZ_REQUIRE(m->nv == 0 && m->nt == 0 && m->xy == NULL && m->tri == NULL && m->nfields == 0 &&
                     m->fields == NULL && m->nefields == 0 && m->efields == NULL && m->vref == NULL &&
                     m->tref == NULL && m->vtag == NULL && m->ttag == NULL,
                 "%s: a failed read left data in the mesh (nv %zu nt %zu)", what, m->nv, m->nt);
}

static inline void fuzz__compact(meshio_mesh *m)
{
    size_t nv0 = m->nv, nt = m->nt, i, used = 0, removed;
    double *xy0 = (double *)malloc(2 * nv0 * sizeof *xy0);
    uint32_t *tri0 = (uint32_t *)malloc(3 * nt * sizeof *tri0);
    unsigned char *mark = (unsigned char *)calloc(nv0, 1);
    if (xy0 == NULL || tri0 == NULL || mark == NULL) abort();
    memcpy(xy0, m->xy, 2 * nv0 * sizeof *xy0);
    memcpy(tri0, m->tri, 3 * nt * sizeof *tri0);
    for (i = 0; i < 3 * nt; i++) mark[tri0[i]] = 1;
    for (i = 0; i < nv0; i++) used += mark[i];
    removed = meshio_compact(m);
    FUZZ_REQUIRE(removed != (size_t)-1, "meshio_compact: out of memory");
    FUZZ_REQUIRE(removed == nv0 - used && m->nv == used && m->nt == nt,
                 "meshio_compact removed %zu of %zu nodes, %zu unused", removed, nv0, nv0 - used);
    memset(mark, 0, nv0);
    for (i = 0; i < 3 * nt; i++) {
        uint32_t a = tri0[i], b = m->tri[i];
        FUZZ_REQUIRE(b < m->nv, "compact: corner %zu = %u >= nv %zu", i, (unsigned)b, m->nv);
        FUZZ_REQUIRE(memcmp(&xy0[2 * (size_t)a], &m->xy[2 * (size_t)b], 2 * sizeof(double)) == 0,
                     "compact: corner %zu moved", i);
        mark[b] = 1;
    }
    for (i = 0; i < m->nv; i++) FUZZ_REQUIRE(mark[i], "compact: node %zu unused", i);
    free(xy0);
    free(tri0);
    free(mark);
}

static inline void fuzz__gradlimit(tool_kmesh *k, const meshio_field *f)
{
    rmk_mesh2 *mesh = &k->mesh;
    size_t nv = mesh->nv, v, used0 = rmk_arena_used(&k->arena);
    rmk_real *h0 = (rmk_real *)malloc(nv * sizeof *h0), *h = (rmk_real *)malloc(nv * sizeof *h);
    int positive = 1, st;
    rmk_gradlimit_report rep;
    if (h0 == NULL || h == NULL) abort();
    for (v = 0; v < nv; v++) {
        h0[v] = (rmk_real)f->values[v];
        h[v] = (rmk_real)-7.0;
        if (!(h0[v] > 0)) positive = 0;
    }
    st = rmk_gradlimit(mesh, &k->arena, RMK_R(0.3), h0, h, &rep);
    FUZZ_REQUIRE(rmk_arena_used(&k->arena) == used0, "gradlimit kept scratch");
    if (positive) {
        FUZZ_REQUIRE(st == RMK_OK, "gradlimit on a valid mesh with h0 > 0: %s", rmk_status_str(st));
        for (v = 0; v < nv; v++)
            FUZZ_REQUIRE(h[v] > 0 && h[v] <= h0[v] && isfinite(h[v]),
                         "gradlimit: v %zu h0 %.17g h %.17g", v, (double)h0[v], (double)h[v]);
        FUZZ_REQUIRE(rep.pops <= 2 * nv, "gradlimit pops %zu > 2 nv", rep.pops);
    } else {
        FUZZ_REQUIRE(st == RMK_E_ARG, "gradlimit with some h0 <= 0: %s", rmk_status_str(st));
        for (v = 0; v < nv; v++) FUZZ_REQUIRE(h[v] == (rmk_real)-7.0, "gradlimit error wrote h[%zu]", v);
    }
    fuzz_mesh_valid(mesh, "gradlimit");
    free(h0);
    free(h);
}

static inline void fuzz__import(const meshio_mesh *m, const char *path)
{
    tool_kmesh k;
    const meshio_field *scalar = NULL;
    size_t i;
    int st;
    for (i = 0; i < m->nfields && scalar == NULL; i++)
        if (m->fields[i].ncomp == 1) scalar = &m->fields[i];
    if (fuzz__devnull == NULL) fuzz__devnull = fopen("/dev/null", "w");
    st = tool_kmesh_load(&k, m, RMK_GRADLIMIT_SCRATCH_BYTES(m->nv), path, fuzz__devnull);
    if (st != RMK_OK) {
        FUZZ_REQUIRE(fuzz__import_status_ok(st), "tool_kmesh_load: undocumented status %d", st);
        return;
    }
    fuzz_mesh_valid(&k.mesh, "import of a read mesh");
    FUZZ_REQUIRE(k.mesh.nv == m->nv && k.mesh.nt == m->nt, "import counts");
    FUZZ_REQUIRE(memcmp(k.mesh.xy, m->xy, 2 * m->nv * sizeof(double)) == 0, "import moved a vertex");
    {
        rmk_mesh2_stats s;
        FUZZ_REQUIRE(rmk_mesh2_stats_compute(&k.mesh, &s) == RMK_OK && s.vertices == m->nv &&
                         s.triangles == m->nt,
                     "stats");
    }
    if (scalar != NULL) fuzz__gradlimit(&k, scalar);
    tool_kmesh_free(&k);
}

static inline void fuzz__roundtrip(const meshio_mesh *m, const char *name, fuzz_writer_fn wr,
                                   fuzz_reader_fn rd)
{
    char p[320];
    meshio_mesh b;
    meshio_error e;
    int rc;
    fuzz_tmp_path(p, sizeof p, name);
    e.msg[0] = '\0';
    rc = wr(p, m, &e);
    FUZZ_REQUIRE(rc == 0, "write %s: %s", name, e.msg);
    meshio_init(&b);
    rc = rd(p, &b, &e);
    FUZZ_REQUIRE(rc == 0, "read back %s: %s", name, e.msg);
    FUZZ_REQUIRE(b.nv == m->nv && b.nt == m->nt, "round trip counts %zu/%zu -> %zu/%zu", m->nv, m->nt,
                 b.nv, b.nt);
    FUZZ_REQUIRE(memcmp(b.xy, m->xy, 2 * m->nv * sizeof(double)) == 0, "round trip coordinates");
    FUZZ_REQUIRE(memcmp(b.tri, m->tri, 3 * m->nt * sizeof(uint32_t)) == 0, "round trip triangles");
    meshio_free(&b);
}

/* After `rc = reader(path, m, err)`. */
static inline void fuzz_meshfile_after_read(const char *path, meshio_mesh *m, int rc,
                                            const meshio_error *err, const char *rt_name,
                                            fuzz_writer_fn wr, fuzz_reader_fn rd)
{
    if (rc != 0) {
        FUZZ_REQUIRE(rc == -1, "reader returned %d", rc);
        /* "PATH:LINE: what" (a .sol error names the .sol beside the .mesh) */
        const char *dot = strrchr(path, '.');
        size_t stem = dot ? (size_t)(dot - path) : strlen(path);
        FUZZ_REQUIRE(strncmp(err->msg, path, stem) == 0 && strlen(err->msg) > stem + 2,
                     "error message '%s'", err->msg);
        fuzz__check_empty(m, "read");
        return;
    }
    fuzz__check_host_mesh(m, "read");
    fuzz__compact(m);
    fuzz__check_host_mesh(m, "compact");
    fuzz__import(m, path);
    if (wr != NULL) fuzz__roundtrip(m, rt_name, wr, rd);
}

#endif /* RMK_FUZZ_MESHFILE_H */
