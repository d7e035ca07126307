/* cases.c - see cases.h; formulas from CASES.md. */
#include "cases.h"

#include <math.h>
#include <string.h>

enum { H_CIRCLE, H_RECT_HOLE, H_POLYGON, H_ELLIPSE, H_SQUARE_SOURCES, H_NACA };

const char *const tool_case_names[] = { "circle", "rect_hole", "polygon", "ellipse", "square_sources", "naca", NULL };

static const char *const whats[] = {
    "unit disc, h = 0.2",
    "[-1,1]^2 minus the disc r = 0.5, h = 0.05 + 0.3 (r - 0.5), corners fixed",
    "a 10-gon, h = 0.1, its vertices fixed",
    "x^2/4 + y^2 < 1, h = 0.2",
    "unit square, h = min(0.01 + 0.3 |p|, 0.025 + 0.3 dist to a segment, 0.15), corners fixed",
    "disc centre (2,0) r = 4 minus NACA0012, h = min(0.01 + 0.3 |p|, 0.04 + 0.3 |p - (1,0)|, 2)",
};

const char *tool_case_what(const char *name)
{
    int i;
    for (i = 0; tool_case_names[i] != NULL; i++)
        if (strcmp(name, tool_case_names[i]) == 0) return whats[i];
    return NULL;
}

static void fix(tool_case *c, double x, double y)
{
    if (c->nfixed < TOOL_CASE_MAX_FIXED) {
        c->fixed[2 * c->nfixed] = (rmk_real)x;
        c->fixed[2 * c->nfixed + 1] = (rmk_real)y;
        c->nfixed++;
    }
}

/* The distance from p to the segment a-b. */
static double seg_dist(double px, double py, double ax, double ay, double bx, double by)
{
    double ex = bx - ax, ey = by - ay;
    double t = ((px - ax) * ex + (py - ay) * ey) / (ex * ex + ey * ey);
    double dx, dy;
    if (t < 0.0) t = 0.0;
    if (t > 1.0) t = 1.0;
    dx = px - (ax + t * ex);
    dy = py - (ay + t * ey);
    return sqrt(dx * dx + dy * dy);
}

rmk_real tool_case_h(const rmk_real p[2], void *ctx)
{
    const tool_case *c = (const tool_case *)ctx;
    double x = (double)p[0], y = (double)p[1], h;
    double r = sqrt(x * x + y * y);
    switch (c->kind) {
    case H_RECT_HOLE: h = 0.05 + 0.3 * (r - 0.5); if (h < 0.05) h = 0.05; break;
    case H_POLYGON: h = 0.1; break;
    case H_SQUARE_SOURCES: {
        double a = 0.01 + 0.3 * r, b = 0.025 + 0.3 * seg_dist(x, y, 0.3, 0.7, 0.7, 0.5);
        h = a < b ? a : b;
        if (h > 0.15) h = 0.15;
        break;
    }
    case H_NACA: {
        double a = 0.01 + 0.3 * r, b = 0.04 + 0.3 * sqrt((x - 1.0) * (x - 1.0) + y * y);
        h = a < b ? a : b;
        if (h > 2.0) h = 2.0;
        break;
    }
    default: h = 0.2; break;
    }
    return (rmk_real)(h * c->scale);
}

int tool_case_setup(tool_case *c, const char *name, double scale)
{
    static const double polygon[10][2] = { { -0.4, -0.5 }, { 0.4, -0.2 }, { 0.4, -0.7 }, { 1.5, -0.4 },
                                           { 0.9, 0.1 },   { 1.6, 0.8 },  { 0.5, 0.5 },  { 0.2, 1.0 },
                                           { 0.1, 0.4 },   { -0.7, 0.7 } };
    int i, rc = 0;
    memset(c, 0, sizeof *c);
    c->scale = scale;
    if (rmk_geom_init(&c->geom, c->nodes, TOOL_CASE_MAX_NODES) != RMK_OK) return -1;
    if (strcmp(name, "circle") == 0) {
        c->kind = H_CIRCLE;
        rc |= rmk_geom_add_circle(&c->geom, 0, 0, 1);
        c->bar_min_q = 0.882; c->bar_mean_q = 0.974;
    } else if (strcmp(name, "rect_hole") == 0) {
        c->kind = H_RECT_HOLE;
        rc |= rmk_geom_add_box(&c->geom, -1, -1, 1, 1);
        rc |= rmk_geom_add_circle(&c->geom, 0, 0, (rmk_real)0.5);
        rc |= rmk_geom_add_op(&c->geom, RMK_GEOM_DIFFERENCE);
        fix(c, -1, -1); fix(c, 1, -1); fix(c, 1, 1); fix(c, -1, 1);
        c->bar_min_q = 0.681; c->bar_mean_q = 0.954;
    } else if (strcmp(name, "polygon") == 0) {
        c->kind = H_POLYGON;
        for (i = 0; i < 10; i++) {
            c->poly[2 * i] = (rmk_real)polygon[i][0];
            c->poly[2 * i + 1] = (rmk_real)polygon[i][1];
            fix(c, polygon[i][0], polygon[i][1]);
        }
        rc |= rmk_geom_add_polygon(&c->geom, c->poly, 10);
        c->bar_min_q = 0.611; c->bar_mean_q = 0.978;
    } else if (strcmp(name, "ellipse") == 0) {
        c->kind = H_ELLIPSE;
        rc |= rmk_geom_add_ellipse(&c->geom, 0, 0, 2, 1, 1, 0);
        c->bar_min_q = 0.838; c->bar_mean_q = 0.984;
    } else if (strcmp(name, "square_sources") == 0) {
        c->kind = H_SQUARE_SOURCES;
        rc |= rmk_geom_add_box(&c->geom, 0, 0, 1, 1);
        fix(c, 0, 0); fix(c, 1, 0); fix(c, 1, 1); fix(c, 0, 1);
        c->bar_min_q = 0.810; c->bar_mean_q = 0.957;
    } else if (strcmp(name, "naca") == 0) {
        /* DistMesh's fixed points: the circle's extremes, leading and
         * trailing edge, five points on each side near the trailing edge. */
        const double a0 = 0.12 / 0.2 * 0.2969, a1 = -0.12 / 0.2 * 0.1260, a2 = -0.12 / 0.2 * 0.3516;
        const double a3 = 0.12 / 0.2 * 0.2843, a4 = -0.12 / 0.2 * 0.1036, htrail = 0.04;
        double fx = 1.0, step = 1.0;
        c->kind = H_NACA;
        rc |= rmk_geom_add_circle(&c->geom, 2, 0, 4);
        rc |= rmk_geom_add_naca4(&c->geom, 0, 0, 1, (rmk_real)0.12, 1, 0);
        rc |= rmk_geom_add_op(&c->geom, RMK_GEOM_DIFFERENCE);
        fix(c, -2, 0); fix(c, 6, 0); fix(c, 2, -4); fix(c, 2, 4); fix(c, 0, 0); fix(c, 1, 0);
        for (i = 0; i < 5; i++) {
            double fy;
            fx -= htrail * step;
            step *= 1.3;
            fy = a0 * sqrt(fx) + (((a4 * fx + a3) * fx + a2) * fx + a1) * fx;
            fix(c, fx, fy);
            fix(c, fx, -fy);
        }
        c->bar_min_q = 0.730; c->bar_mean_q = 0.961;
    } else {
        return -1;
    }
    if (c->kind == H_CIRCLE || c->kind == H_POLYGON || c->kind == H_ELLIPSE)
        c->uniform_h = (double)tool_case_h(c->fixed, c); /* any point: h is constant */
    c->name = name;
    c->what = tool_case_what(name);
    if (rc != 0 || rmk_geom_finish(&c->geom, NULL) != RMK_OK) return -1;
    return 0;
}
