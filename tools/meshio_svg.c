/*
 * meshio_svg.c - an SVG picture of the mesh: each triangle a <polygon>
 * filled by its quality (red q=0 -> yellow q=0.5 -> green q=1), thin
 * edges, y axis up, fitted to an 800 px wide picture, with a legend (the
 * colour scale labelled 0..1 and the vertex/triangle counts, min and mean
 * quality).
 */
#include "meshio.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#define SVG_W 800.0
#define SVG_MARGIN 20.0
#define SVG_LEGEND 170.0

static void ramp(double q, int *r, int *g, int *b)
{
    double t;
    if (!(q >= 0.0)) q = 0.0;
    if (q > 1.0) q = 1.0;
    if (q < 0.5) {
        t = 2.0 * q;
        *r = 255;
        *g = (int)lround(255.0 * t);
    } else {
        t = 2.0 * (q - 0.5);
        *r = (int)lround(255.0 * (1.0 - t));
        *g = (int)lround(255.0 + (160.0 - 255.0) * t);
    }
    *b = 0;
}

int meshio_write_svg(const char *path, const meshio_mesh *m, meshio_error *err)
{
    FILE *f;
    size_t i;
    double xmin = HUGE_VAL, xmax = -HUGE_VAL, ymin = HUGE_VAL, ymax = -HUGE_VAL;
    double aw = SVG_W - 2.0 * SVG_MARGIN - SVG_LEGEND, ah = 600.0, s, dh, H, lx;
    double minq = 1.0, sumq = 0.0, stroke;
    int bad, k;
    for (i = 0; i < m->nv; i++) {
        double x = m->xy[2 * i], y = m->xy[2 * i + 1];
        if (x < xmin) xmin = x;
        if (x > xmax) xmax = x;
        if (y < ymin) ymin = y;
        if (y > ymax) ymax = y;
    }
    if (m->nv == 0) xmin = xmax = ymin = ymax = 0.0;
    {
        double dx = xmax - xmin, dy = ymax - ymin;
        if (dx <= 0.0 && dy <= 0.0) s = 1.0;
        else if (dx <= 0.0) s = ah / dy;
        else if (dy <= 0.0) s = aw / dx;
        else s = fmin(aw / dx, ah / dy);
        dh = dy * s;
    }
    H = (dh > 320.0 ? dh : 320.0) + 2.0 * SVG_MARGIN;
    lx = SVG_W - SVG_MARGIN - SVG_LEGEND + 20.0;
    stroke = m->nt > 20000 ? 0.1 : m->nt > 2000 ? 0.25 : 0.5;
    f = fopen(path, "w");
    if (f == NULL) return meshio_fail(err, path, 0, "cannot create: %s", strerror(errno));
    fprintf(f, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    fprintf(f, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" viewBox=\"0 0 %.0f %.0f\">\n",
            SVG_W, H, SVG_W, H);
    fprintf(f, "<rect x=\"0\" y=\"0\" width=\"%.0f\" height=\"%.0f\" fill=\"white\"/>\n", SVG_W, H);
    fprintf(f, "<g stroke=\"#303030\" stroke-width=\"%.2f\" stroke-linejoin=\"round\">\n", stroke);
    for (i = 0; i < m->nt; i++) {
        const uint32_t *t = &m->tri[3 * i];
        double q = meshio_tri_quality(&m->xy[2 * t[0]], &m->xy[2 * t[1]], &m->xy[2 * t[2]]);
        int r, g, b, c;
        if (q < minq) minq = q;
        sumq += q;
        ramp(q, &r, &g, &b);
        fprintf(f, "<polygon points=\"");
        for (c = 0; c < 3; c++) {
            const double *p = &m->xy[2 * t[c]];
            double px = SVG_MARGIN + (p[0] - xmin) * s;
            double py = SVG_MARGIN + (ymax - p[1]) * s; /* y up */
            fprintf(f, "%s%.2f,%.2f", c ? " " : "", px, py);
        }
        fprintf(f, "\" fill=\"#%02x%02x%02x\"/>\n", r, g, b);
    }
    fprintf(f, "</g>\n");
    /* Legend: a vertical colour bar, q = 1 at the top. */
    fprintf(f, "<defs><linearGradient id=\"qramp\" x1=\"0\" y1=\"1\" x2=\"0\" y2=\"0\">\n");
    for (k = 0; k <= 10; k++) {
        int r, g, b;
        ramp(k / 10.0, &r, &g, &b);
        fprintf(f, "<stop offset=\"%.1f\" stop-color=\"#%02x%02x%02x\"/>\n", k / 10.0, r, g, b);
    }
    fprintf(f, "</linearGradient></defs>\n");
    fprintf(f, "<g font-family=\"sans-serif\" font-size=\"12\" fill=\"black\">\n");
    fprintf(f, "<text x=\"%.1f\" y=\"%.1f\">quality</text>\n", lx, SVG_MARGIN + 12.0);
    fprintf(f, "<rect x=\"%.1f\" y=\"%.1f\" width=\"20\" height=\"200\" fill=\"url(#qramp)\" stroke=\"black\" stroke-width=\"0.5\"/>\n",
            lx, SVG_MARGIN + 20.0);
    for (k = 0; k <= 5; k++) {
        double y = SVG_MARGIN + 20.0 + 200.0 * (1.0 - k / 5.0);
        fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"black\" stroke-width=\"0.5\"/>\n",
                lx + 20.0, y, lx + 25.0, y);
        fprintf(f, "<text x=\"%.1f\" y=\"%.1f\">%.1f</text>\n", lx + 28.0, y + 4.0, k / 5.0);
    }
    {
        double ty = SVG_MARGIN + 245.0;
        fprintf(f, "<text x=\"%.1f\" y=\"%.1f\">vertices: %zu</text>\n", lx, ty, m->nv);
        fprintf(f, "<text x=\"%.1f\" y=\"%.1f\">triangles: %zu</text>\n", lx, ty + 16.0, m->nt);
        fprintf(f, "<text x=\"%.1f\" y=\"%.1f\">min q: %.4f</text>\n", lx, ty + 32.0, m->nt ? minq : 0.0);
        fprintf(f, "<text x=\"%.1f\" y=\"%.1f\">mean q: %.4f</text>\n", lx, ty + 48.0,
                m->nt ? sumq / (double)m->nt : 0.0);
    }
    fprintf(f, "</g>\n</svg>\n");
    bad = ferror(f);
    if (fclose(f) != 0) bad = 1;
    if (bad) return meshio_fail(err, path, 0, "write error");
    return 0;
}
