/*
 * fuzz_import.c - libFuzzer target: rmk_mesh2_import on arrays decoded from
 * the input, built once per tested configuration (fuzz_import_f16:
 * float/uint16, fuzz_import_d32: double/uint32). docs/fuzzing.md.
 *
 * Input: byte 0 = mode bits, then the counts, capacities and arena slack,
 * then either random arrays (coordinates from fuzz_real: grid values,
 * perturbations, specials, NaN/inf, raw bits; indices mostly in range,
 * sometimes past nv, RMK_NONE or raw) or a structured grid followed by
 * mutations (move a corner, swap two corners, copy a triangle over another,
 * drop one, set a coordinate).
 *
 * Properties:
 *   - error: the mesh (header and every array over its whole capacity) is
 *     byte for byte as before, and the arena is back at its level;
 *   - success: rmk_mesh2_check passes; nv/nt are the input's; every
 *     coordinate is the input's bit for bit; each triangle holds the input
 *     triangle's corners (either orientation); h = 0, only boundary flags,
 *     empty free lists; info.boundary_edges counts the adj == RMK_NONE;
 *     the arena is back at its level;
 *   - success is impossible with a non-finite or too large coordinate, a
 *     corner >= nv, a repeated corner or an unused vertex;
 *   - an unmutated grid within the capacities with enough arena succeeds;
 *   - less arena than RMK_MESH2_IMPORT_SCRATCH_BYTES gives RMK_E_NOMEM,
 *     exactly that many never does (the buffer ends there, so ASan sees an
 *     overrun of the formula).
 */
#include <math.h>
#include "fuzz_util.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define MAXV 160u
#define MAXT 300u

enum {
    M_PRELOAD = 1u,   /* import a valid 2x2 grid first (something to preserve) */
    M_STRUCT = 2u,    /* a grid plus mutations, else random arrays */
    M_TIGHT = 4u,     /* capacities from the input (maybe too small) */
    M_DEFICIT = 8u,   /* arena smaller than the scratch formula */
    M_NOINFO = 16u,   /* info == NULL */
    M_ZERO = 32u      /* nv or nt 0 */
};

static rmk_real xy[2u * MAXV];
static rmk_index tri[3u * MAXT];

static rmk_index fuzz_index(fuzz_in *in, size_t nv)
{
    uint8_t k = fuzz_u8(in);
    if (k < 0xF0u) return (rmk_index)(k % nv);
    switch (k & 7u) {
    case 0: return RMK_NONE;
    case 1: return (rmk_index)nv;
    case 2: return (rmk_index)(nv + (fuzz_u8(in) & 15u));
    case 3: return (rmk_index)fuzz_u32(in);
    case 4: return (rmk_index)(RMK_NONE - 1u);
    default: return (rmk_index)(fuzz_u16(in) % (nv ? nv : 1u));
    }
}

/* An (nx+1) x (ny+1) grid, two counter-clockwise triangles per cell. */
static void grid(unsigned nx, unsigned ny, size_t *nv, size_t *nt)
{
    unsigned i, j;
    size_t t = 0;
    for (j = 0; j <= ny; j++)
        for (i = 0; i <= nx; i++) {
            size_t v = (size_t)j * (nx + 1u) + i;
            xy[2 * v] = (rmk_real)i;
            xy[2 * v + 1] = (rmk_real)j;
        }
    for (j = 0; j < ny; j++)
        for (i = 0; i < nx; i++) {
            rmk_index a = (rmk_index)(j * (nx + 1u) + i), b = (rmk_index)(a + 1u);
            rmk_index c = (rmk_index)(a + nx + 1u), d = (rmk_index)(c + 1u);
            if ((i + j) & 1u) {
                tri[3 * t] = a; tri[3 * t + 1] = b; tri[3 * t + 2] = d; t++;
                tri[3 * t] = a; tri[3 * t + 1] = d; tri[3 * t + 2] = c; t++;
            } else {
                tri[3 * t] = a; tri[3 * t + 1] = b; tri[3 * t + 2] = c; t++;
                tri[3 * t] = b; tri[3 * t + 1] = d; tri[3 * t + 2] = c; t++;
            }
        }
    *nv = (size_t)(nx + 1u) * (ny + 1u);
    *nt = t;
}

static int same_corners(const rmk_index *a, const rmk_index *b)
{
    int i, j, used[3] = { 0, 0, 0 };
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 3; j++)
            if (!used[j] && a[i] == b[j]) { used[j] = 1; break; }
        if (j == 3) return 0;
    }
    return 1;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz_in in;
    unsigned mode;
    size_t nv, nt, max_v, max_t, i, bytes, mesh_bytes, scratch, used0;
    size_t deficit = 0, slack;
    int pristine = 0, st;
    unsigned char *buf;
    rmk_arena arena;
    rmk_mesh2 mesh;
    rmk_mesh2_import_info info;
    fuzz_mesh_snap snap = { { 0 }, NULL, 0 };

    fuzz_in_init(&in, data, size);
    mode = fuzz_u8(&in);
    if (mode & M_STRUCT) {
        unsigned nx = 1u + fuzz_u8(&in) % 8u, ny = 1u + fuzz_u8(&in) % 8u;
        unsigned muts = fuzz_u8(&in) % 8u, k;
        grid(nx, ny, &nv, &nt);
        pristine = muts == 0u;
        for (k = 0; k < muts; k++) {
            uint8_t op = fuzz_u8(&in);
            size_t t = fuzz_u16(&in) % nt, u = fuzz_u16(&in) % nt;
            switch (op % 6u) {
            case 0: tri[3 * t + op / 6u % 3u] = fuzz_index(&in, nv); break;
            case 1: { rmk_index x = tri[3 * t]; tri[3 * t] = tri[3 * t + 1]; tri[3 * t + 1] = x; break; }
            case 2: memcpy(&tri[3 * u], &tri[3 * t], 3 * sizeof(rmk_index)); break;
            case 3: /* drop t: the last triangle takes its place */
                if (nt > 1) { memcpy(&tri[3 * t], &tri[3 * (nt - 1)], 3 * sizeof(rmk_index)); nt--; }
                break;
            case 4: { size_t v = fuzz_u16(&in) % nv; xy[2 * v + (op & 1u)] = fuzz_real(&in); break; }
            default: { /* a small move of a vertex */
                size_t v = fuzz_u16(&in) % nv;
                xy[2 * v] += (rmk_real)((double)(int8_t)fuzz_u8(&in) / 64.0);
                xy[2 * v + 1] += (rmk_real)((double)(int8_t)fuzz_u8(&in) / 64.0);
                break;
            }
            }
        }
    } else {
        nv = 1u + fuzz_u8(&in) % 24u;
        nt = 1u + fuzz_u8(&in) % 40u;
        for (i = 0; i < 2 * nv; i++) xy[i] = fuzz_real(&in);
        for (i = 0; i < 3 * nt; i++) tri[i] = fuzz_index(&in, nv);
    }
    if (mode & M_ZERO) {
        if (fuzz_u8(&in) & 1u) nv = 0; else nt = 0;
        pristine = 0;
    }
    if (mode & M_TIGHT) {
        max_v = 1u + fuzz_u8(&in) % (nv + 4u);
        max_t = 1u + fuzz_u8(&in) % (nt + 4u);
    } else {
        max_v = (nv > 9u ? nv : 9u) + fuzz_u8(&in) % 4u;
        max_t = (nt > 8u ? nt : 8u) + fuzz_u8(&in) % 4u;
    }
    scratch = RMK_MESH2_IMPORT_SCRATCH_BYTES(nv, nt);
    if (mode & M_DEFICIT) deficit = 1u + fuzz_u16(&in) % (scratch ? scratch : 1u);
    if (deficit > scratch) deficit = scratch;
    slack = (mode & M_DEFICIT) ? 0u : 8u * (fuzz_u8(&in) % 3u);
    if (RMK_MESH2_IMPORT_SCRATCH_BYTES(9u, 8u) > scratch) {
        /* The preload needs its own scratch; keep it there only without a deficit. */
    }
    mesh_bytes = RMK_MESH2_BYTES(max_v, max_t);
    bytes = mesh_bytes + scratch - deficit + slack;
    if ((mode & M_PRELOAD) && deficit == 0 && max_v >= 9u && max_t >= 8u &&
        bytes < mesh_bytes + RMK_MESH2_IMPORT_SCRATCH_BYTES(9u, 8u))
        bytes = mesh_bytes + RMK_MESH2_IMPORT_SCRATCH_BYTES(9u, 8u); /* preload room */
    buf = (unsigned char *)malloc(bytes ? bytes : 1u);
    if (buf == NULL) abort();
    memset(buf, 0xA5, bytes);
    FUZZ_REQUIRE(rmk_arena_init(&arena, buf, bytes) == RMK_OK, "arena");
    FUZZ_REQUIRE(rmk_mesh2_init(&mesh, &arena, max_v, max_t) == RMK_OK, "init %zu %zu", max_v, max_t);

    if ((mode & M_PRELOAD) && max_v >= 9u && max_t >= 8u &&
        rmk_arena_left(&arena) >= RMK_MESH2_IMPORT_SCRATCH_BYTES(9u, 8u)) {
        static const rmk_real gxy[18] = { 0, 0, 1, 0, 2, 0, 0, 1, 1, 1, 2, 1, 0, 2, 1, 2, 2, 2 };
        static const rmk_index gtri[24] = { 0, 1, 4, 0, 4, 3, 1, 2, 4, 2, 5, 4,
                                            3, 4, 6, 4, 7, 6, 4, 5, 8, 4, 8, 7 };
        st = rmk_mesh2_import(&mesh, &arena, gxy, 9u, gtri, 8u, NULL);
        FUZZ_REQUIRE(st == RMK_OK, "preload import: %s", rmk_status_str(st));
        for (i = 0; i < 9u; i++) mesh.h[i] = (rmk_real)(0.5 + (double)i);
        mesh.vflag[4] |= RMK_VF_FIXED;
    }
    fuzz_mesh_snap_take(&snap, &mesh);
    used0 = rmk_arena_used(&arena);
    memset(&info, 0x5A, sizeof info);

    st = rmk_mesh2_import(&mesh, &arena, xy, nv, tri, nt, (mode & M_NOINFO) ? NULL : &info);

    FUZZ_REQUIRE(rmk_arena_used(&arena) == used0, "import kept %zu arena bytes",
                 rmk_arena_used(&arena) - used0);
    if (st != RMK_OK) {
        FUZZ_REQUIRE(fuzz_mesh_snap_same(&snap, &mesh), "import failed with %s but changed the mesh",
                     rmk_status_str(st));
    }
    if (nv == 0 || nt == 0) {
        FUZZ_REQUIRE(st == RMK_E_ARG, "nv %zu nt %zu: %s", nv, nt, rmk_status_str(st));
    } else if (nv > max_v || nt > max_t) {
        FUZZ_REQUIRE(st == RMK_E_CAPACITY, "capacity %zu/%zu for %zu/%zu: %s", max_v, max_t, nv, nt,
                     rmk_status_str(st));
    } else if (rmk_arena_left(&arena) < scratch) {
        FUZZ_REQUIRE(st == RMK_E_NOMEM, "%zu arena bytes left, scratch formula %zu: %s",
                     rmk_arena_left(&arena), scratch, rmk_status_str(st));
    } else {
        FUZZ_REQUIRE(st != RMK_E_NOMEM, "RMK_E_NOMEM with %zu bytes left, scratch formula %zu",
                     rmk_arena_left(&arena), scratch);
        if (pristine)
            FUZZ_REQUIRE(st == RMK_OK, "a plain grid (%zu v, %zu t) refused: %s", nv, nt, rmk_status_str(st));
    }
    if (st == RMK_OK) {
        size_t nb = 0;
        unsigned char *usedv = (unsigned char *)calloc(nv, 1);
        if (usedv == NULL) abort();
        fuzz_mesh_valid(&mesh, "a successful import");
        FUZZ_REQUIRE(mesh.nv == nv && mesh.nt == nt, "counts %zu/%zu, input %zu/%zu", (size_t)mesh.nv,
                     (size_t)mesh.nt, nv, nt);
        FUZZ_REQUIRE(mesh.free_vertex == RMK_NONE && mesh.free_triangle == RMK_NONE, "free lists");
        FUZZ_REQUIRE(memcmp(mesh.xy, xy, 2 * nv * sizeof(rmk_real)) == 0, "coordinates changed");
        for (i = 0; i < 2 * nv; i++)
            FUZZ_REQUIRE(isfinite(xy[i]) && xy[i] <= RMK_MESH2_COORD_MAX && xy[i] >= -RMK_MESH2_COORD_MAX,
                         "accepted coordinate %zu = %.17g", i, (double)xy[i]);
        for (i = 0; i < nv; i++) {
            FUZZ_REQUIRE(mesh.h[i] == 0, "h[%zu] = %.17g", i, (double)mesh.h[i]);
            FUZZ_REQUIRE((mesh.vflag[i] & ~RMK_VF_BOUNDARY) == 0, "vflag[%zu] = %#x", i, mesh.vflag[i]);
        }
        for (i = 0; i < nt; i++) {
            const rmk_index *c = &tri[3 * i];
            FUZZ_REQUIRE(c[0] < nv && c[1] < nv && c[2] < nv, "accepted corner out of range (t %zu)", i);
            FUZZ_REQUIRE(c[0] != c[1] && c[1] != c[2] && c[2] != c[0], "accepted repeated corner (t %zu)", i);
            FUZZ_REQUIRE(same_corners(&mesh.tri[3 * i], c), "triangle %zu has other corners", i);
            usedv[c[0]] = usedv[c[1]] = usedv[c[2]] = 1;
        }
        for (i = 0; i < nv; i++) FUZZ_REQUIRE(usedv[i], "accepted an unused vertex %zu", i);
        for (i = 0; i < 3 * nt; i++) nb += mesh.adj[i] == RMK_NONE;
        if (!(mode & M_NOINFO))
            FUZZ_REQUIRE(info.boundary_edges == nb && info.reoriented <= nt && info.index == 0,
                         "info: boundary %zu (counted %zu), reoriented %zu, index %zu", info.boundary_edges,
                         nb, info.reoriented, info.index);
        free(usedv);
    }
    fuzz_mesh_snap_free(&snap);
    free(buf);
    return 0;
}
