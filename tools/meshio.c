/*
 * meshio.c - the host mesh: life cycle, fields, compaction, geometry, and
 * dispatch of reading/writing by file extension.
 */
#include "meshio.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <ctype.h>

void meshio_init(meshio_mesh *m)
{
    memset(m, 0, sizeof *m);
}

void meshio_free(meshio_mesh *m)
{
    size_t i;
    if (m == NULL) return;
    free(m->xy);
    free(m->tri);
    free(m->vref);
    free(m->tref);
    free(m->vtag);
    free(m->ttag);
    for (i = 0; i < m->nfields; i++) free(m->fields[i].values);
    free(m->fields);
    for (i = 0; i < m->nefields; i++) free(m->efields[i].values);
    free(m->efields);
    meshio_init(m);
}

static const char *ext_of(const char *path)
{
    const char *dot = strrchr(path, '.');
    const char *slash = strrchr(path, '/');
    if (dot == NULL || (slash != NULL && dot < slash)) return "";
    return dot + 1;
}

static int ieq(const char *a, const char *b)
{
    while (*a && *b) {
        if (tolower((unsigned char)*a) != tolower((unsigned char)*b)) return 0;
        a++;
        b++;
    }
    return *a == *b;
}

meshio_format meshio_format_of(const char *path)
{
    const char *e = ext_of(path);
    if (ieq(e, "msh")) return MESHIO_FMT_MSH;
    if (ieq(e, "mesh")) return MESHIO_FMT_MEDIT;
    if (ieq(e, "vtk")) return MESHIO_FMT_VTK;
    if (ieq(e, "svg")) return MESHIO_FMT_SVG;
    return MESHIO_FMT_UNKNOWN;
}

int meshio_can_read(meshio_format f)
{
    return f == MESHIO_FMT_MSH || f == MESHIO_FMT_MEDIT;
}

int meshio_can_write(meshio_format f)
{
    return f != MESHIO_FMT_UNKNOWN;
}

int meshio_read(const char *path, meshio_mesh *m, meshio_error *err)
{
    meshio_init(m);
    switch (meshio_format_of(path)) {
    case MESHIO_FMT_MSH: return meshio_read_msh(path, m, err);
    case MESHIO_FMT_MEDIT: return meshio_read_medit(path, m, err);
    case MESHIO_FMT_VTK:
    case MESHIO_FMT_SVG: return meshio_fail(err, path, 0, "reading this format is not supported (read .msh or .mesh)");
    default: return meshio_fail(err, path, 0, "unknown file format (use .msh, .mesh, .vtk or .svg)");
    }
}

int meshio_write(const char *path, const meshio_mesh *m, meshio_error *err)
{
    switch (meshio_format_of(path)) {
    case MESHIO_FMT_MSH: return meshio_write_msh(path, m, err);
    case MESHIO_FMT_MEDIT: return meshio_write_medit(path, m, err);
    case MESHIO_FMT_VTK: return meshio_write_vtk(path, m, err);
    case MESHIO_FMT_SVG: return meshio_write_svg(path, m, err);
    default: return meshio_fail(err, path, 0, "unknown file format (use .msh, .mesh, .vtk or .svg)");
    }
}

int meshio_sol_path(const char *mesh_path, char *out, size_t outsz)
{
    size_t n = strlen(mesh_path);
    const char *e = ext_of(mesh_path);
    size_t base = (*e != '\0') ? (size_t)(e - mesh_path) - 1u : n;
    if (base + 5 > outsz) return -1;
    memcpy(out, mesh_path, base);
    memcpy(out + base, ".sol", 5);
    return 0;
}

/* Appends a field of n * ncomp values to the list *list of *count fields. */
static meshio_field *add_field_to(meshio_field **list, size_t *count, size_t n, const char *name, int ncomp,
                                  const double *values)
{
    meshio_field *nf, *f;
    size_t nval;
    if (ncomp <= 0 || (n > 0 && (size_t)ncomp > SIZE_MAX / sizeof(double) / n)) return NULL;
    nval = n * (size_t)ncomp;
    nf = realloc(*list, (*count + 1) * sizeof *nf);
    if (nf == NULL) return NULL;
    *list = nf;
    f = &nf[*count];
    memset(f, 0, sizeof *f);
    f->values = calloc(nval ? nval : 1, sizeof(double));
    if (f->values == NULL) return NULL;
    if (values != NULL && nval > 0) memcpy(f->values, values, nval * sizeof(double));
    strncpy(f->name, name, MESHIO_NAME_MAX - 1);
    f->name[MESHIO_NAME_MAX - 1] = '\0';
    f->ncomp = ncomp;
    (*count)++;
    return f;
}

static meshio_field *find_field_in(meshio_field *list, size_t count, const char *name)
{
    size_t i;
    for (i = 0; i < count; i++)
        if (strcmp(list[i].name, name) == 0) return &list[i];
    return NULL;
}

meshio_field *meshio_add_field(meshio_mesh *m, const char *name, int ncomp, const double *values)
{
    return add_field_to(&m->fields, &m->nfields, m->nv, name, ncomp, values);
}

meshio_field *meshio_find_field(const meshio_mesh *m, const char *name)
{
    return find_field_in(m->fields, m->nfields, name);
}

meshio_field *meshio_add_efield(meshio_mesh *m, const char *name, int ncomp, const double *values)
{
    return add_field_to(&m->efields, &m->nefields, m->nt, name, ncomp, values);
}

meshio_field *meshio_find_efield(const meshio_mesh *m, const char *name)
{
    return find_field_in(m->efields, m->nefields, name);
}

/* Only nodes move: the triangles keep their order and count, so the
 * per-triangle data (tref, ttag, efields) needs no change. */
size_t meshio_compact(meshio_mesh *m)
{
    uint32_t *map;
    size_t v, t, k, nnew = 0;
    map = malloc((m->nv ? m->nv : 1) * sizeof *map);
    if (map == NULL) return (size_t)-1;
    for (v = 0; v < m->nv; v++) map[v] = UINT32_MAX;
    for (t = 0; t < 3 * m->nt; t++)
        if (m->tri[t] < m->nv) map[m->tri[t]] = 0;
    for (v = 0; v < m->nv; v++)
        if (map[v] == 0) map[v] = (uint32_t)nnew++;
    if (nnew == m->nv) { free(map); return 0; }
    /* Move in place: the new index is never above the old one. */
    for (v = 0; v < m->nv; v++) {
        size_t w = map[v];
        if (w == UINT32_MAX) continue;
        m->xy[2 * w] = m->xy[2 * v];
        m->xy[2 * w + 1] = m->xy[2 * v + 1];
        if (m->vref) m->vref[w] = m->vref[v];
        if (m->vtag) m->vtag[w] = m->vtag[v];
        for (k = 0; k < m->nfields; k++) {
            meshio_field *f = &m->fields[k];
            size_t c, nc = (size_t)f->ncomp;
            for (c = 0; c < nc; c++) f->values[nc * w + c] = f->values[nc * v + c];
        }
    }
    for (t = 0; t < 3 * m->nt; t++)
        if (m->tri[t] < m->nv) m->tri[t] = map[m->tri[t]];
    free(map);
    {
        size_t removed = m->nv - nnew;
        m->nv = nnew;
        return removed;
    }
}

double meshio_tri_area2(const double *p0, const double *p1, const double *p2)
{
    return (p1[0] - p0[0]) * (p2[1] - p0[1]) - (p1[1] - p0[1]) * (p2[0] - p0[0]);
}

double meshio_tri_quality(const double *p0, const double *p1, const double *p2)
{
    double a = hypot(p1[0] - p2[0], p1[1] - p2[1]);
    double b = hypot(p2[0] - p0[0], p2[1] - p0[1]);
    double c = hypot(p0[0] - p1[0], p0[1] - p1[1]);
    double den = a * b * c, q;
    if (!(den > 0.0)) return 0.0;
    q = (b + c - a) * (c + a - b) * (a + b - c) / den;
    if (q < 0.0) q = 0.0;
    if (q > 1.0) q = 1.0;
    return q;
}
