/*
 * meshio_vtk.c - legacy VTK ASCII output: UNSTRUCTURED_GRID of triangles
 * (cell type 5), POINT_DATA with every node field, CELL_DATA "quality" and
 * every element field.
 */
#include "meshio.h"
#include "meshio_fmt.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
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
        for (c = 0; c < nc; c++) {
            char num[MESHIO_FMT_MAX];
            meshio_fmt_g17(num, fd->values[nc * i + c]);
            fputs(num, f);
            fputc(c + 1 == nc ? '\n' : ' ', f);
        }
}

int meshio_write_vtk(const char *path, const meshio_mesh *m, meshio_error *err)
{
    FILE *f = fopen(path, "w");
    size_t i, k;
    int bad;
    if (f == NULL) return meshio_fail(err, path, 0, "cannot create: %s", strerror(errno));
    fprintf(f, "# vtk DataFile Version 3.0\nrmk mesh\nASCII\nDATASET UNSTRUCTURED_GRID\n");
    fprintf(f, "POINTS %zu double\n", m->nv);
    {
        /* The two big sections through the block writer (meshio_fmt.h). */
        meshio_out *o = malloc(sizeof *o);
        if (o == NULL) {
            fclose(f);
            return meshio_fail(err, path, 0, "out of memory");
        }
        meshio_out_init(o, f);
        for (i = 0; i < m->nv; i++) meshio_out_xy0(o, m->xy[2 * i], m->xy[2 * i + 1]);
        meshio_out_str(o, "CELLS ");
        meshio_out_u64(o, m->nt);
        meshio_out_char(o, ' ');
        meshio_out_u64(o, 4 * (uint64_t)m->nt);
        meshio_out_char(o, '\n');
        for (i = 0; i < m->nt; i++) {
            meshio_out_char(o, '3');
            for (k = 0; k < 3; k++) {
                meshio_out_char(o, ' ');
                meshio_out_u64(o, m->tri[3 * i + k]);
            }
            meshio_out_char(o, '\n');
        }
        bad = meshio_out_flush(o);
        free(o);
        if (bad != 0) {
            fclose(f);
            return meshio_fail(err, path, 0, "write error");
        }
    }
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
