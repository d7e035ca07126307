/*
 * meshio_vtk.c - legacy VTK ASCII output: UNSTRUCTURED_GRID of triangles
 * (cell type 5), POINT_DATA with every node field, CELL_DATA "quality" and
 * every element field.
 */
#include "meshio.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>

/* VTK names may not hold blanks. */
static void put_name(FILE *f, const char *name)
{
    if (*name == '\0') { fputs("field", f); return; }
    for (; *name; name++) {
        char c = *name;
        fputc((c == ' ' || c == '\t' || c == '"') ? '_' : c, f);
    }
}

/* One array of n tuples of fd->ncomp values: SCALARS for up to 4
 * components, otherwise a one-array FIELD. */
static void put_array(FILE *f, const meshio_field *fd, size_t n)
{
    size_t i, c, nc = (size_t)fd->ncomp;
    if (nc <= 4) {
        fputs("SCALARS ", f);
        put_name(f, fd->name);
        fprintf(f, " double %zu\nLOOKUP_TABLE default\n", nc);
    } else {
        fputs("FIELD FieldData 1\n", f);
        put_name(f, fd->name);
        fprintf(f, " %zu %zu double\n", nc, n);
    }
    for (i = 0; i < n; i++)
        for (c = 0; c < nc; c++)
            fprintf(f, "%.17g%c", fd->values[nc * i + c], c + 1 == nc ? '\n' : ' ');
}

int meshio_write_vtk(const char *path, const meshio_mesh *m, meshio_error *err)
{
    FILE *f = fopen(path, "w");
    size_t i, k;
    int bad;
    if (f == NULL) return meshio_fail(err, path, 0, "cannot create: %s", strerror(errno));
    fprintf(f, "# vtk DataFile Version 3.0\nrmk mesh\nASCII\nDATASET UNSTRUCTURED_GRID\n");
    fprintf(f, "POINTS %zu double\n", m->nv);
    for (i = 0; i < m->nv; i++) fprintf(f, "%.17g %.17g 0\n", m->xy[2 * i], m->xy[2 * i + 1]);
    fprintf(f, "CELLS %zu %zu\n", m->nt, 4 * m->nt);
    for (i = 0; i < m->nt; i++)
        fprintf(f, "3 %lu %lu %lu\n", (unsigned long)m->tri[3 * i], (unsigned long)m->tri[3 * i + 1],
                (unsigned long)m->tri[3 * i + 2]);
    fprintf(f, "CELL_TYPES %zu\n", m->nt);
    for (i = 0; i < m->nt; i++) fputs("5\n", f);
    if (m->nfields > 0) {
        fprintf(f, "POINT_DATA %zu\n", m->nv);
        for (k = 0; k < m->nfields; k++) put_array(f, &m->fields[k], m->nv);
    }
    fprintf(f, "CELL_DATA %zu\nSCALARS quality double 1\nLOOKUP_TABLE default\n", m->nt);
    for (i = 0; i < m->nt; i++) {
        const uint32_t *t = &m->tri[3 * i];
        fprintf(f, "%.9g\n", meshio_tri_quality(&m->xy[2 * t[0]], &m->xy[2 * t[1]], &m->xy[2 * t[2]]));
    }
    for (k = 0; k < m->nefields; k++) put_array(f, &m->efields[k], m->nt);
    bad = ferror(f);
    if (fclose(f) != 0) bad = 1;
    if (bad) return meshio_fail(err, path, 0, "write error");
    return 0;
}
