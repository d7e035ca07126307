/*
 * cli_svg.c - `rmk svg IN OUT.svg [--field NAME] [--log]`: a picture of a
 * mesh coloured by quality (the default, as `rmk convert IN OUT.svg`) or by
 * a field, e.g. the sizes h0 and the gradient-limited h side by side.
 */
#include "cli_svg.h"
#include "meshio.h"

#include <string.h>

#define EXIT_USAGE 2

const char rmk_usage_svg[] =
    "usage: rmk svg IN OUT.svg [--field NAME [--log]] [--title TEXT] [--no-edges]\n"
    "\n"
    "Writes a picture of the mesh IN (.msh or .mesh, with its .sol as field \"h\").\n"
    "Without --field the triangles are coloured by quality, red (0) -> yellow ->\n"
    "green (1), as `rmk convert IN OUT.svg` does. With --field NAME each triangle\n"
    "gets the mean of the node field NAME at its corners (or its value, for a\n"
    "per-triangle $ElementData field), dark blue (the field's minimum) -> green ->\n"
    "yellow (its maximum), with the range in the legend.\n"
    "\n"
    "  --field NAME  colour by this scalar field\n"
    "  --log         log10 colour scale (for sizes spanning decades; the corner\n"
    "                mean is then the mean of the logs); values <= 0 are grey\n"
    "  --title TEXT  a caption above the legend\n"
    "  --no-edges    do not draw the triangle edges (dense meshes)\n";

static int usage(FILE *err, const char *what, const char *arg)
{
    fprintf(err, "rmk: %s%s%s\n", what, arg ? " " : "", arg ? arg : "");
    fputs(rmk_usage_svg, err);
    return EXIT_USAGE;
}

int rmk_cmd_svg(int argc, char **argv, const char *prog, FILE *out, FILE *err)
{
    const char *in = NULL, *outp = NULL;
    meshio_svg_opts o;
    meshio_mesh m;
    meshio_error e;
    int i, rc;
    (void)prog;
    memset(&o, 0, sizeof o);
    o.edges = 1;
    for (i = 0; i < argc; i++) {
        const char *a = argv[i];
        int nx = i + 1 < argc;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) { fputs(rmk_usage_svg, out); return 0; }
        else if (strcmp(a, "--field") == 0 && nx) o.field = argv[++i];
        else if (strcmp(a, "--title") == 0 && nx) o.title = argv[++i];
        else if (strcmp(a, "--log") == 0) o.log_scale = 1;
        else if (strcmp(a, "--no-edges") == 0) o.edges = 0;
        else if (a[0] == '-' && a[1] != '\0') return usage(err, "unknown or incomplete option", a);
        else if (in == NULL) in = a;
        else if (outp == NULL) outp = a;
        else return usage(err, "unexpected argument", a);
    }
    if (in == NULL || outp == NULL) return usage(err, "svg needs IN and OUT.svg", NULL);
    if (o.log_scale && o.field == NULL) return usage(err, "--log needs --field NAME", NULL);
    if (!meshio_can_read(meshio_format_of(in))) return usage(err, "cannot read (input must be .msh or .mesh):", in);
    if (meshio_format_of(outp) != MESHIO_FMT_SVG) return usage(err, "output must be .svg:", outp);
    meshio_init(&m);
    if (meshio_read(in, &m, &e) != 0) {
        fprintf(err, "rmk: %s\n", e.msg);
        return 1;
    }
    if (o.field != NULL && meshio_find_field(&m, o.field) == NULL && meshio_find_efield(&m, o.field) == NULL) {
        size_t k;
        fprintf(err, "rmk: %s: no node or triangle field \"%s\" (node fields:", in, o.field);
        for (k = 0; k < m.nfields; k++) fprintf(err, " \"%s\"", m.fields[k].name);
        fprintf(err, "%s)\n", m.nfields ? "" : " none");
        meshio_free(&m);
        return 1;
    }
    rc = meshio_write_svg_opts(outp, &m, &o, &e);
    meshio_free(&m);
    if (rc != 0) {
        fprintf(err, "rmk: %s\n", e.msg);
        return 1;
    }
    return 0;
}
