/*
 * meshio_svg.c - an SVG picture of the mesh: each triangle a <polygon>
 * filled by its quality (red q=0 -> yellow q=0.5 -> green q=1) or by a
 * field (a viridis-like ramp, dark blue = the field's minimum -> yellow =
 * its maximum, linear or log10), thin edges, y axis up, fitted to an 800 px
 * wide picture, with a legend (the colour scale with labelled ticks and the
 * vertex/triangle counts, min and mean quality or the field's range).
 */
#include "cli_svg.h"
#include "meshio.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define SVG_W 800.0
#define SVG_MARGIN 20.0
#define SVG_LEGEND 170.0
#define SVG_BAR 200.0 /* height of the colour bar */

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

/* Viridis at nine stops, linearly interpolated; t in [0, 1]. */
static void field_ramp(double t, int *r, int *g, int *b)
{
    static const unsigned char stops[9][3] = {
        {68, 1, 84},    {71, 44, 122},  {59, 81, 139},  {44, 113, 142}, {33, 144, 141},
        {39, 173, 129}, {92, 200, 99},  {170, 220, 50}, {253, 231, 37}};
    double u;
    int k;
    if (!(t >= 0.0)) t = 0.0;
    if (t > 1.0) t = 1.0;
    u = t * 8.0;
    k = (int)u;
    if (k > 7) k = 7;
    u -= (double)k;
    *r = (int)lround(stops[k][0] + (stops[k + 1][0] - stops[k][0]) * u);
    *g = (int)lround(stops[k][1] + (stops[k + 1][1] - stops[k][1]) * u);
    *b = (int)lround(stops[k][2] + (stops[k + 1][2] - stops[k][2]) * u);
}

static void xml_text(FILE *f, const char *s)
{
    for (; *s; s++) {
        if (*s == '<') fputs("&lt;", f);
        else if (*s == '>') fputs("&gt;", f);
        else if (*s == '&') fputs("&amp;", f);
        else if ((unsigned char)*s < 0x20) fputc(' ', f);
        else fputc(*s, f);
    }
}

/* The colouring of a field picture: one value per triangle (on the colour
 * scale: log10 when log_scale), and the scale's ends. */
typedef struct field_colors {
    double *tval;    /* [nt]; NAN = no colour (grey) */
    double lo, hi;   /* range of the usable values, on the colour scale */
    double vmin, vmax; /* the same in field units */
    size_t unusable; /* triangles drawn grey */
} field_colors;

static int usable(double v, int log_scale)
{
    return isfinite(v) && (!log_scale || v > 0.0);
}

static int field_colors_make(const char *path, const meshio_mesh *m, const meshio_svg_opts *o, field_colors *fc,
                             meshio_error *err)
{
    const meshio_field *f = meshio_find_field(m, o->field);
    int node = f != NULL;
    size_t t, n = 0;
    if (f == NULL) f = meshio_find_efield(m, o->field);
    if (f == NULL) return meshio_fail(err, path, 0, "no node or triangle field \"%s\" to colour by", o->field);
    if (f->ncomp != 1)
        return meshio_fail(err, path, 0, "field \"%s\" has %d components: only scalar fields can be coloured",
                           o->field, f->ncomp);
    fc->tval = malloc((m->nt ? m->nt : 1) * sizeof *fc->tval);
    if (fc->tval == NULL) return meshio_fail(err, path, 0, "out of memory");
    fc->lo = HUGE_VAL;
    fc->hi = -HUGE_VAL;
    fc->unusable = 0;
    for (t = 0; t < m->nt; t++) {
        double s = 0.0;
        int ok = 1, c;
        if (node) {
            for (c = 0; c < 3; c++) {
                double v = f->values[m->tri[3 * t + c]];
                if (!usable(v, o->log_scale)) ok = 0;
                else s += o->log_scale ? log10(v) : v;
            }
            s /= 3.0;
        } else {
            double v = f->values[t];
            ok = usable(v, o->log_scale);
            if (ok) s = o->log_scale ? log10(v) : v;
        }
        if (!ok) {
            fc->tval[t] = NAN;
            fc->unusable++;
            continue;
        }
        fc->tval[t] = s;
        n++;
    }
    /* The range: of the values themselves (corners, not corner means). */
    {
        size_t cnt = node ? m->nv : m->nt, i;
        for (i = 0; i < cnt; i++) {
            double v = f->values[i];
            if (!usable(v, o->log_scale)) continue;
            if (o->log_scale) v = log10(v);
            if (v < fc->lo) fc->lo = v;
            if (v > fc->hi) fc->hi = v;
        }
    }
    if (n == 0 && m->nt > 0) {
        free(fc->tval);
        fc->tval = NULL;
        return meshio_fail(err, path, 0, "field \"%s\" has no %s value to colour by", o->field,
                           o->log_scale ? "finite value > 0 (log scale)" : "finite");
    }
    if (!(fc->lo <= fc->hi)) fc->lo = fc->hi = 0.0;
    fc->vmin = o->log_scale ? pow(10.0, fc->lo) : fc->lo;
    fc->vmax = o->log_scale ? pow(10.0, fc->hi) : fc->hi;
    return 0;
}

static double unit(double v, const field_colors *fc)
{
    return fc->hi > fc->lo ? (v - fc->lo) / (fc->hi - fc->lo) : 0.5;
}

/* Ticks of the field legend: on a log scale the 1-2-5 values of each decade
 * inside the range (only the decades if more than three), plus both ends. */
static void field_legend(FILE *f, const field_colors *fc, int log_scale, double lx, double y0)
{
    int k;
    double last_y = -1e9;
    fprintf(f, "<defs><linearGradient id=\"framp\" x1=\"0\" y1=\"1\" x2=\"0\" y2=\"0\">\n");
    for (k = 0; k <= 16; k++) {
        int r, g, b;
        field_ramp(k / 16.0, &r, &g, &b);
        fprintf(f, "<stop offset=\"%.4f\" stop-color=\"#%02x%02x%02x\"/>\n", k / 16.0, r, g, b);
    }
    fprintf(f, "</linearGradient></defs>\n");
    fprintf(f, "<rect x=\"%.1f\" y=\"%.1f\" width=\"20\" height=\"%.0f\" fill=\"url(#framp)\" stroke=\"black\" stroke-width=\"0.5\"/>\n",
            lx, y0, SVG_BAR);
#define TICK(val, label)                                                                                       \
    do {                                                                                                       \
        double ty_ = y0 + SVG_BAR * (1.0 - unit((val), fc));                                                  \
        fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"black\" stroke-width=\"0.5\"/>\n", \
                lx + 20.0, ty_, lx + 25.0, ty_);                                                               \
        if (fabs(ty_ - last_y) >= 13.0 || (label) == 2) {                                                      \
            fprintf(f, "<text x=\"%.1f\" y=\"%.1f\">%.3g</text>\n", lx + 28.0, ty_ + 4.0,                      \
                    log_scale ? pow(10.0, (val)) : (val));                                                     \
            last_y = ty_;                                                                                      \
        }                                                                                                      \
    } while (0)
    if (!(fc->hi > fc->lo)) {
        TICK(fc->lo, 2);
        return;
    }
    TICK(fc->lo, 2);
    if (log_scale) {
        static const double mult[3] = {1.0, 2.0, 5.0};
        int d0 = (int)floor(fc->lo), d1 = (int)ceil(fc->hi), d, j;
        int nj = (d1 - d0 > 3) ? 1 : 3;
        for (d = d0; d <= d1; d++)
            for (j = 0; j < nj; j++) {
                double v = (double)d + log10(mult[j]);
                if (v <= fc->lo + 1e-9 || v >= fc->hi - 1e-9) continue;
                if (SVG_BAR * (fc->hi - v) / (fc->hi - fc->lo) < 13.0) continue; /* leave room for the max */
                TICK(v, 1);
            }
    } else {
        for (k = 1; k < 5; k++) {
            double v = fc->lo + (fc->hi - fc->lo) * k / 5.0;
            if (SVG_BAR * (fc->hi - v) / (fc->hi - fc->lo) < 13.0) continue;
            TICK(v, 1);
        }
    }
    TICK(fc->hi, 2);
#undef TICK
}

int meshio_write_svg_opts(const char *path, const meshio_mesh *m, const meshio_svg_opts *opts, meshio_error *err)
{
    static const meshio_svg_opts quality = {NULL, 0, NULL, 1};
    const meshio_svg_opts *o = opts != NULL ? opts : &quality;
    FILE *f;
    size_t i;
    double xmin = HUGE_VAL, xmax = -HUGE_VAL, ymin = HUGE_VAL, ymax = -HUGE_VAL;
    double aw = SVG_W - 2.0 * SVG_MARGIN - SVG_LEGEND, ah = 600.0, s, dh, H, lx, y0;
    double minq = 1.0, sumq = 0.0, stroke;
    field_colors fc;
    int bad, k;
    memset(&fc, 0, sizeof fc);
    if (o->field != NULL && field_colors_make(path, m, o, &fc, err) != 0) return -1;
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
    {
        double hmin = (o->field == NULL && o->title == NULL) ? 320.0 : 360.0; /* room for the legend */
        H = (dh > hmin ? dh : hmin) + 2.0 * SVG_MARGIN;
    }
    lx = SVG_W - SVG_MARGIN - SVG_LEGEND + 20.0;
    stroke = m->nt > 20000 ? 0.1 : m->nt > 2000 ? 0.25 : 0.5;
    f = fopen(path, "w");
    if (f == NULL) {
        free(fc.tval);
        return meshio_fail(err, path, 0, "cannot create: %s", strerror(errno));
    }
    fprintf(f, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    fprintf(f, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" viewBox=\"0 0 %.0f %.0f\">\n",
            SVG_W, H, SVG_W, H);
    fprintf(f, "<rect x=\"0\" y=\"0\" width=\"%.0f\" height=\"%.0f\" fill=\"white\"/>\n", SVG_W, H);
    if (o->edges)
        fprintf(f, "<g stroke=\"#303030\" stroke-width=\"%.2f\" stroke-linejoin=\"round\">\n", stroke);
    else
        fprintf(f, "<g>\n");
    for (i = 0; i < m->nt; i++) {
        const uint32_t *t = &m->tri[3 * i];
        double q = meshio_tri_quality(&m->xy[2 * t[0]], &m->xy[2 * t[1]], &m->xy[2 * t[2]]);
        int r, g, b, c;
        if (q < minq) minq = q;
        sumq += q;
        if (o->field == NULL) ramp(q, &r, &g, &b);
        else if (isnan(fc.tval[i])) r = g = b = 160;
        else field_ramp(unit(fc.tval[i], &fc), &r, &g, &b);
        fprintf(f, "<polygon points=\"");
        for (c = 0; c < 3; c++) {
            const double *p = &m->xy[2 * t[c]];
            double px = SVG_MARGIN + (p[0] - xmin) * s;
            double py = SVG_MARGIN + (ymax - p[1]) * s; /* y up */
            fprintf(f, "%s%.2f,%.2f", c ? " " : "", px, py);
        }
        if (o->edges || o->field == NULL)
            fprintf(f, "\" fill=\"#%02x%02x%02x\"/>\n", r, g, b);
        else /* no edges: a hairline of the fill colour closes the seams */
            fprintf(f, "\" fill=\"#%02x%02x%02x\" stroke=\"#%02x%02x%02x\" stroke-width=\"0.3\"/>\n", r, g, b, r, g, b);
    }
    fprintf(f, "</g>\n");
    fprintf(f, "<g font-family=\"sans-serif\" font-size=\"12\" fill=\"black\">\n");
    y0 = SVG_MARGIN + 20.0;
    if (o->title != NULL) {
        fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" font-weight=\"bold\">", lx, SVG_MARGIN + 12.0);
        xml_text(f, o->title);
        fprintf(f, "</text>\n");
        y0 += 18.0;
    }
    if (o->field == NULL) {
        /* Legend: a vertical colour bar, q = 1 at the top. */
        fprintf(f, "<defs><linearGradient id=\"qramp\" x1=\"0\" y1=\"1\" x2=\"0\" y2=\"0\">\n");
        for (k = 0; k <= 10; k++) {
            int r, g, b;
            ramp(k / 10.0, &r, &g, &b);
            fprintf(f, "<stop offset=\"%.1f\" stop-color=\"#%02x%02x%02x\"/>\n", k / 10.0, r, g, b);
        }
        fprintf(f, "</linearGradient></defs>\n");
        fprintf(f, "<text x=\"%.1f\" y=\"%.1f\">quality</text>\n", lx, y0 - 8.0);
        fprintf(f, "<rect x=\"%.1f\" y=\"%.1f\" width=\"20\" height=\"%.0f\" fill=\"url(#qramp)\" stroke=\"black\" stroke-width=\"0.5\"/>\n",
                lx, y0, SVG_BAR);
        for (k = 0; k <= 5; k++) {
            double y = y0 + SVG_BAR * (1.0 - k / 5.0);
            fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"black\" stroke-width=\"0.5\"/>\n",
                    lx + 20.0, y, lx + 25.0, y);
            fprintf(f, "<text x=\"%.1f\" y=\"%.1f\">%.1f</text>\n", lx + 28.0, y + 4.0, k / 5.0);
        }
    } else {
        fprintf(f, "<text x=\"%.1f\" y=\"%.1f\">", lx, y0 - 8.0);
        xml_text(f, o->field);
        fprintf(f, "%s</text>\n", o->log_scale ? " (log scale)" : "");
        field_legend(f, &fc, o->log_scale, lx, y0);
    }
    {
        double ty = y0 + SVG_BAR + 25.0;
        fprintf(f, "<text x=\"%.1f\" y=\"%.1f\">vertices: %zu</text>\n", lx, ty, m->nv);
        fprintf(f, "<text x=\"%.1f\" y=\"%.1f\">triangles: %zu</text>\n", lx, ty + 16.0, m->nt);
        if (o->field == NULL) {
            fprintf(f, "<text x=\"%.1f\" y=\"%.1f\">min q: %.4f</text>\n", lx, ty + 32.0, m->nt ? minq : 0.0);
            fprintf(f, "<text x=\"%.1f\" y=\"%.1f\">mean q: %.4f</text>\n", lx, ty + 48.0,
                    m->nt ? sumq / (double)m->nt : 0.0);
        } else {
            fprintf(f, "<text x=\"%.1f\" y=\"%.1f\">min: %.4g</text>\n", lx, ty + 32.0, fc.vmin);
            fprintf(f, "<text x=\"%.1f\" y=\"%.1f\">max: %.4g</text>\n", lx, ty + 48.0, fc.vmax);
            if (fc.vmin > 0.0)
                fprintf(f, "<text x=\"%.1f\" y=\"%.1f\">max / min: %.3g</text>\n", lx, ty + 64.0, fc.vmax / fc.vmin);
            if (fc.unusable > 0)
                fprintf(f, "<text x=\"%.1f\" y=\"%.1f\">grey: %zu (no value)</text>\n", lx, ty + 80.0, fc.unusable);
        }
    }
    fprintf(f, "</g>\n</svg>\n");
    free(fc.tval);
    bad = ferror(f);
    if (fclose(f) != 0) bad = 1;
    if (bad) return meshio_fail(err, path, 0, "write error");
    return 0;
}

int meshio_write_svg(const char *path, const meshio_mesh *m, meshio_error *err)
{
    return meshio_write_svg_opts(path, m, NULL, err);
}
