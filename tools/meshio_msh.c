/*
 * meshio_msh.c - Gmsh MSH files: read 2.2 and 4.1 ASCII, write 2.2 ASCII.
 *
 * Kept: nodes (x, y; z ignored), 3-node triangles (element type 2),
 * $NodeData fields (per node) and $ElementData fields (per triangle; values
 * of skipped elements are counted and dropped). Points (15) and lines (1)
 * are skipped silently, other element types are skipped and counted. Unknown sections are skipped up to
 * their $End line. Triangle references: the physical tag (2.2, first tag)
 * or the entity tag of the block (4.1).
 */
#include "meshio.h"
#include "meshio_fmt.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <errno.h>

typedef struct tagpair {
    uint64_t tag;
    uint32_t idx;
} tagpair;

typedef struct msh_reader {
    meshio_lex lx;
    meshio_mesh *m;
    int version;          /* 22 or 41 */
    tagpair *tags;        /* sorted node tags */
    size_t tri_cap;
    long elements_line;   /* line of the first $Elements, 0 if none */
    int have_nodes;
    uint64_t nelements;   /* elements announced by $Elements (all types) */
    uint64_t *skip_tags;  /* tags of the skipped elements (sorted once an $ElementData needs them) */
    size_t nskip, skip_cap;
    tagpair *etags;       /* sorted triangle tags, built by the first $ElementData */
} msh_reader;

#define MAX_TAG ((uint64_t)INT64_MAX)
#define MAX_NODES ((uint64_t)UINT32_MAX - 1u)

static int cmp_tag(const void *a, const void *b)
{
    const tagpair *x = a, *y = b;
    return (x->tag > y->tag) - (x->tag < y->tag);
}

static int lookup(const msh_reader *r, uint64_t tag, uint32_t *idx)
{
    size_t lo = 0, hi = r->m->nv;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (r->tags[mid].tag < tag) lo = mid + 1;
        else hi = mid;
    }
    if (lo < r->m->nv && r->tags[lo].tag == tag) { *idx = r->tags[lo].idx; return 0; }
    return -1;
}

static int is_tok(const meshio_lex *lx, const char *s)
{
    return lx->tok != NULL && lx->toklen == strlen(s) && strcmp(lx->tok, s) == 0;
}

static int expect_end(msh_reader *r, const char *end, long start_line)
{
    meshio_lex *lx = &r->lx;
    if (!meshio_lex_next(lx))
        return meshio_lex_fail(lx, "unexpected end of file: missing %s (section started at line %ld)",
                               end, start_line);
    if (!is_tok(lx, end))
        return meshio_lex_fail(lx, "expected %s, found '%s' (section started at line %ld)", end,
                               lx->tokbuf, start_line);
    return 0;
}

static int skip_section(msh_reader *r, const char *name, long start_line)
{
    meshio_lex *lx = &r->lx;
    char end[140];
    snprintf(end, sizeof end, "$End%s", name + 1);
    for (;;) {
        if (!meshio_lex_next(lx))
            return meshio_lex_fail(lx, "unexpected end of file: missing %s (section started at line %ld)",
                                   end, start_line);
        if (is_tok(lx, end)) return 0;
    }
}

static int read_format(msh_reader *r, long start)
{
    meshio_lex *lx = &r->lx;
    long long ft;
    uint64_t ds;
    if (meshio_lex_need(lx, "MSH version") != 0) return -1;
    if (strcmp(lx->tok, "2.2") == 0) r->version = 22;
    else if (strcmp(lx->tok, "4.1") == 0) r->version = 41;
    else return meshio_lex_fail(lx, "unsupported MSH version '%s' (supported: 2.2 and 4.1 ASCII)", lx->tokbuf);
    if (meshio_lex_int(lx, "file type", 0, 1, &ft) != 0) return -1;
    if (ft == 1) return meshio_lex_fail(lx, "binary MSH is not supported (save as ASCII)");
    if (meshio_lex_count(lx, "data size", 64, &ds) != 0) return -1;
    return expect_end(r, "$EndMeshFormat", start);
}

static int alloc_nodes(msh_reader *r, uint64_t n)
{
    meshio_mesh *m = r->m;
    size_t nn = (size_t)(n ? n : 1);
    m->xy = malloc(2 * nn * sizeof *m->xy);
    m->vtag = malloc(nn * sizeof *m->vtag);
    r->tags = malloc(nn * sizeof *r->tags);
    if (m->xy == NULL || m->vtag == NULL || r->tags == NULL)
        return meshio_lex_fail(&r->lx, "out of memory for %llu nodes", (unsigned long long)n);
    return 0;
}

static int read_xyz(msh_reader *r, size_t i)
{
    double z;
    if (meshio_lex_real(&r->lx, "node x", &r->m->xy[2 * i]) != 0) return -1;
    if (meshio_lex_real(&r->lx, "node y", &r->m->xy[2 * i + 1]) != 0) return -1;
    return meshio_lex_real(&r->lx, "node z", &z);
}

static int finish_nodes(msh_reader *r, long start)
{
    meshio_mesh *m = r->m;
    size_t i;
    for (i = 0; i < m->nv; i++) {
        r->tags[i].tag = m->vtag[i];
        r->tags[i].idx = (uint32_t)i;
    }
    qsort(r->tags, m->nv, sizeof *r->tags, cmp_tag);
    for (i = 1; i < m->nv; i++)
        if (r->tags[i].tag == r->tags[i - 1].tag)
            return meshio_fail(r->lx.err, r->lx.path, start, "duplicate node tag %llu in $Nodes",
                               (unsigned long long)r->tags[i].tag);
    r->have_nodes = 1;
    return expect_end(r, "$EndNodes", start);
}

static int read_nodes22(msh_reader *r, long start)
{
    meshio_lex *lx = &r->lx;
    uint64_t n, tag;
    size_t i;
    if (meshio_lex_count(lx, "node count", MAX_NODES, &n) != 0) return -1;
    if (meshio_lex_check_room(lx, n, 8, "node count") != 0) return -1;
    if (alloc_nodes(r, n) != 0) return -1;
    for (i = 0; i < n; i++) {
        if (meshio_lex_count(lx, "node tag", MAX_TAG, &tag) != 0) return -1;
        r->m->vtag[i] = tag;
        r->m->nv = i + 1;
        if (read_xyz(r, i) != 0) return -1;
    }
    r->m->nv = (size_t)n;
    return finish_nodes(r, start);
}

static int read_nodes41(msh_reader *r, long start)
{
    meshio_lex *lx = &r->lx;
    uint64_t nblocks, n, mintag, maxtag, b, done = 0;
    if (meshio_lex_count(lx, "number of entity blocks", MAX_NODES, &nblocks) != 0) return -1;
    if (meshio_lex_check_room(lx, nblocks, 8, "number of entity blocks") != 0) return -1;
    if (meshio_lex_count(lx, "node count", MAX_NODES, &n) != 0) return -1;
    if (meshio_lex_check_room(lx, n, 8, "node count") != 0) return -1;
    if (meshio_lex_count(lx, "minimum node tag", MAX_TAG, &mintag) != 0) return -1;
    if (meshio_lex_count(lx, "maximum node tag", MAX_TAG, &maxtag) != 0) return -1;
    if (alloc_nodes(r, n) != 0) return -1;
    for (b = 0; b < nblocks; b++) {
        long long dim, etag, param;
        uint64_t nb, k;
        size_t np;
        if (meshio_lex_int(lx, "entity dimension", 0, 3, &dim) != 0) return -1;
        if (meshio_lex_int(lx, "entity tag", -(long long)INT32_MAX, INT32_MAX, &etag) != 0) return -1;
        if (meshio_lex_int(lx, "parametric flag", 0, 1, &param) != 0) return -1;
        if (meshio_lex_count(lx, "nodes in block", MAX_NODES, &nb) != 0) return -1;
        if (nb > n - done)
            return meshio_lex_fail(lx, "block of %llu nodes exceeds the node count %llu of $Nodes",
                                   (unsigned long long)nb, (unsigned long long)n);
        for (k = 0; k < nb; k++) {
            uint64_t tag;
            if (meshio_lex_count(lx, "node tag", MAX_TAG, &tag) != 0) return -1;
            if (tag < mintag || tag > maxtag)
                return meshio_lex_fail(lx, "node tag %llu outside [%llu, %llu] of the $Nodes header",
                                       (unsigned long long)tag, (unsigned long long)mintag,
                                       (unsigned long long)maxtag);
            r->m->vtag[done + k] = tag;
        }
        np = param ? (size_t)dim : 0u;
        for (k = 0; k < nb; k++) {
            size_t p;
            double u;
            if (read_xyz(r, (size_t)(done + k)) != 0) return -1;
            for (p = 0; p < np; p++)
                if (meshio_lex_real(lx, "parametric coordinate", &u) != 0) return -1;
        }
        done += nb;
    }
    if (done != n) {
        if (!meshio_lex_next(lx)) lx->tok_line = lx->last_line;
        return meshio_lex_fail(lx, "$Nodes header announces %llu nodes, the blocks hold %llu",
                               (unsigned long long)n, (unsigned long long)done);
    }
    r->m->nv = (size_t)n;
    return finish_nodes(r, start);
}

static int reserve_tris(msh_reader *r, uint64_t more)
{
    meshio_mesh *m = r->m;
    size_t want = m->nt + (size_t)more;
    if (want <= r->tri_cap) return 0;
    if (want == 0) want = 1;
    {
        uint32_t *t = realloc(m->tri, 3 * want * sizeof *t);
        if (t == NULL) return meshio_lex_fail(&r->lx, "out of memory for triangles");
        m->tri = t;
    }
    {
        int32_t *t = realloc(m->tref, want * sizeof *t);
        if (t == NULL) return meshio_lex_fail(&r->lx, "out of memory for triangles");
        m->tref = t;
    }
    {
        uint64_t *t = realloc(m->ttag, want * sizeof *t);
        if (t == NULL) return meshio_lex_fail(&r->lx, "out of memory for triangles");
        m->ttag = t;
    }
    r->tri_cap = want;
    return 0;
}

static int read_tri_nodes(msh_reader *r, uint64_t etag, int32_t ref)
{
    meshio_mesh *m = r->m;
    int k;
    for (k = 0; k < 3; k++) {
        uint64_t tag;
        uint32_t idx;
        if (meshio_lex_count(&r->lx, "triangle node tag", MAX_TAG, &tag) != 0) return -1;
        if (lookup(r, tag, &idx) != 0)
            return meshio_lex_fail(&r->lx, "element %llu references undefined node tag %llu",
                                   (unsigned long long)etag, (unsigned long long)tag);
        m->tri[3 * m->nt + (size_t)k] = idx;
    }
    m->tref[m->nt] = ref;
    m->ttag[m->nt] = etag;
    m->nt++;
    return 0;
}

/* Counts a skipped element and keeps its tag, so that $ElementData can
 * tell a skipped element from an undefined one. */
static int count_skipped(msh_reader *r, long long type, uint64_t tag)
{
    if (type == 15 || type == 1) r->m->skipped_points_lines++;
    else r->m->skipped_other++;
    if (r->nskip == r->skip_cap) {
        size_t cap = r->skip_cap ? 2 * r->skip_cap : 64u;
        uint64_t *t = realloc(r->skip_tags, cap * sizeof *t);
        if (t == NULL) return meshio_lex_fail(&r->lx, "out of memory for element tags");
        r->skip_tags = t;
        r->skip_cap = cap;
    }
    r->skip_tags[r->nskip++] = tag;
    return 0;
}

static int read_elements22(msh_reader *r, long start)
{
    meshio_lex *lx = &r->lx;
    uint64_t n, i;
    if (meshio_lex_count(lx, "element count", MAX_TAG, &n) != 0) return -1;
    if (meshio_lex_check_room(lx, n, 8, "element count") != 0) return -1;
    if (reserve_tris(r, n) != 0) return -1;
    r->nelements = n;
    for (i = 0; i < n; i++) {
        uint64_t etag, ntags, k;
        long long type, tg, ref = 0;
        if (meshio_lex_count(lx, "element tag", MAX_TAG, &etag) != 0) return -1;
        if (meshio_lex_int(lx, "element type", 1, 1000000, &type) != 0) return -1;
        if (meshio_lex_count(lx, "number of element tags", 1000, &ntags) != 0) return -1;
        if (type != 2) {
            if (count_skipped(r, type, etag) != 0) return -1;
            meshio_lex_skip_line(lx);
            continue;
        }
        for (k = 0; k < ntags; k++) {
            if (meshio_lex_int(lx, "element tag value", INT32_MIN, INT32_MAX, &tg) != 0) return -1;
            if (k == 0) ref = tg;
        }
        if (read_tri_nodes(r, etag, (int32_t)ref) != 0) return -1;
    }
    return expect_end(r, "$EndElements", start);
}

static int read_elements41(msh_reader *r, long start)
{
    meshio_lex *lx = &r->lx;
    uint64_t nblocks, n, mintag, maxtag, b, done = 0;
    if (meshio_lex_count(lx, "number of entity blocks", MAX_TAG, &nblocks) != 0) return -1;
    if (meshio_lex_check_room(lx, nblocks, 8, "number of entity blocks") != 0) return -1;
    if (meshio_lex_count(lx, "element count", MAX_TAG, &n) != 0) return -1;
    if (meshio_lex_check_room(lx, n, 4, "element count") != 0) return -1;
    r->nelements = n;
    if (meshio_lex_count(lx, "minimum element tag", MAX_TAG, &mintag) != 0) return -1;
    if (meshio_lex_count(lx, "maximum element tag", MAX_TAG, &maxtag) != 0) return -1;
    for (b = 0; b < nblocks; b++) {
        long long dim, etag, type;
        uint64_t nb, k;
        if (meshio_lex_int(lx, "entity dimension", 0, 3, &dim) != 0) return -1;
        if (meshio_lex_int(lx, "entity tag", INT32_MIN, INT32_MAX, &etag) != 0) return -1;
        if (meshio_lex_int(lx, "element type", 1, 1000000, &type) != 0) return -1;
        if (meshio_lex_count(lx, "elements in block", MAX_TAG, &nb) != 0) return -1;
        if (nb > n - done)
            return meshio_lex_fail(lx, "block of %llu elements exceeds the element count %llu of $Elements",
                                   (unsigned long long)nb, (unsigned long long)n);
        if (type == 2 && reserve_tris(r, nb) != 0) return -1;
        for (k = 0; k < nb; k++) {
            uint64_t tag;
            if (meshio_lex_count(lx, "element tag", MAX_TAG, &tag) != 0) return -1;
            if (type != 2) {
                if (count_skipped(r, type, tag) != 0) return -1;
                meshio_lex_skip_line(lx);
                continue;
            }
            if (read_tri_nodes(r, tag, (int32_t)etag) != 0) return -1;
        }
        done += nb;
    }
    if (done != n) {
        if (!meshio_lex_next(lx)) lx->tok_line = lx->last_line;
        return meshio_lex_fail(lx, "$Elements header announces %llu elements, the blocks hold %llu",
                               (unsigned long long)n, (unsigned long long)done);
    }
    return expect_end(r, "$EndElements", start);
}

static int cmp_u64(const void *a, const void *b)
{
    const uint64_t *x = a, *y = b;
    return (*x > *y) - (*x < *y);
}

/* Sorts the triangle tags and the skipped element tags for the lookups of
 * $ElementData; every element tag must be unique. */
static int build_element_index(msh_reader *r)
{
    meshio_mesh *m = r->m;
    size_t i, j;
    if (r->etags != NULL) return 0;
    r->etags = malloc((m->nt ? m->nt : 1) * sizeof *r->etags);
    if (r->etags == NULL) return meshio_lex_fail(&r->lx, "out of memory for element tags");
    for (i = 0; i < m->nt; i++) {
        r->etags[i].tag = m->ttag[i];
        r->etags[i].idx = (uint32_t)i;
    }
    qsort(r->etags, m->nt, sizeof *r->etags, cmp_tag);
    if (r->nskip > 0) qsort(r->skip_tags, r->nskip, sizeof *r->skip_tags, cmp_u64);
    /* Merge the two sorted lists: a repeated tag anywhere is an error. */
    for (i = 0, j = 0; i < m->nt || j < r->nskip;) {
        uint64_t a = i < m->nt ? r->etags[i].tag : UINT64_MAX;
        uint64_t b = j < r->nskip ? r->skip_tags[j] : UINT64_MAX;
        uint64_t next;
        if (i < m->nt && (j >= r->nskip || a <= b)) { next = a; i++; }
        else { next = b; j++; }
        if ((i < m->nt && r->etags[i].tag == next) || (j < r->nskip && r->skip_tags[j] == next))
            return meshio_fail(r->lx.err, r->lx.path, r->elements_line, "duplicate element tag %llu in $Elements",
                               (unsigned long long)next);
    }
    return 0;
}

static int lookup_element(const msh_reader *r, uint64_t tag, uint32_t *idx)
{
    size_t lo = 0, hi = r->m->nt;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (r->etags[mid].tag < tag) lo = mid + 1;
        else hi = mid;
    }
    if (lo < r->m->nt && r->etags[lo].tag == tag) { *idx = r->etags[lo].idx; return 0; }
    return -1;
}

static int is_skipped_element(const msh_reader *r, uint64_t tag)
{
    return r->nskip > 0 && bsearch(&tag, r->skip_tags, r->nskip, sizeof *r->skip_tags, cmp_u64) != NULL;
}

/* $NodeData (elem = 0) or $ElementData (elem = 1): string tags (the first is
 * the name), real tags, integer tags (time step, components, count), then
 * count lines "tag value...". */
static int read_data(msh_reader *r, long start, int elem)
{
    meshio_lex *lx = &r->lx;
    meshio_mesh *m = r->m;
    const char *sect = elem ? "$ElementData" : "$NodeData";
    uint64_t ns, nr, ni, k, count;
    char name[MESHIO_NAME_MAX] = "";
    char skip[256];
    long long ints[3] = {0, 0, 0};
    double *vals = NULL;
    meshio_field *f;
    int ncomp;
    long name_line = start;
    if (!elem && !r->have_nodes) return meshio_lex_fail(lx, "$NodeData before $Nodes");
    if (elem && r->elements_line == 0) return meshio_lex_fail(lx, "$ElementData before $Elements");
    if (meshio_lex_count(lx, "number of string tags", 1000, &ns) != 0) return -1;
    for (k = 0; k < ns; k++) {
        if (meshio_lex_string(lx, "string tag", k == 0 ? name : skip, k == 0 ? sizeof name : sizeof skip) != 0)
            return -1;
        if (k == 0) name_line = lx->tok_line;
    }
    if (ns == 0) snprintf(name, sizeof name, elem ? "efield%zu" : "field%zu", elem ? m->nefields : m->nfields);
    if (meshio_lex_count(lx, "number of real tags", 1000, &nr) != 0) return -1;
    for (k = 0; k < nr; k++) {
        double d;
        if (meshio_lex_real(lx, "real tag", &d) != 0) return -1;
    }
    if (meshio_lex_count(lx, "number of integer tags", 1000, &ni) != 0) return -1;
    if (ni < 3) return meshio_lex_fail(lx, "%s needs 3 integer tags (time step, components, count), found %llu",
                                       sect, (unsigned long long)ni);
    for (k = 0; k < ni; k++) {
        long long v;
        if (meshio_lex_int(lx, "integer tag", -(long long)INT64_MAX, INT64_MAX, &v) != 0) return -1;
        if (k < 3) ints[k] = v;
        if (k == 1 && (v < 1 || v > 64))
            return meshio_lex_fail(lx, "%s component count %lld out of range [1, 64]", sect, v);
        if (k == 2 && v < 0) return meshio_lex_fail(lx, "negative %s count %lld", sect, v);
        if (k == 2 && !elem && (uint64_t)v > m->nv)
            return meshio_lex_fail(lx, "$NodeData count %lld exceeds the %zu nodes", v, m->nv);
        if (k == 2 && elem && (uint64_t)v > r->nelements)
            return meshio_lex_fail(lx, "$ElementData count %lld exceeds the %llu elements of $Elements", v,
                                   (unsigned long long)r->nelements);
    }
    ncomp = (int)ints[1];
    count = (uint64_t)ints[2];
    if (meshio_lex_check_room(lx, count, 2u * (size_t)(ncomp + 1), elem ? "$ElementData count" : "$NodeData count") != 0)
        return -1;
    if (elem && build_element_index(r) != 0) return -1;
    f = elem ? meshio_find_efield(m, name) : meshio_find_field(m, name);
    if (f != NULL && f->ncomp != ncomp)
        return meshio_fail(lx->err, lx->path, name_line, "%s '%s' has %d components, an earlier one had %d", sect,
                           name, ncomp, f->ncomp);
    if (f == NULL) {
        f = elem ? meshio_add_efield(m, name, ncomp, NULL) : meshio_add_field(m, name, ncomp, NULL);
        if (f == NULL) return meshio_lex_fail(lx, "out of memory for %s", sect);
    }
    vals = f->values;
    for (k = 0; k < count; k++) {
        uint64_t tag;
        uint32_t idx;
        int c;
        if (meshio_lex_count(lx, elem ? "element tag" : "node tag", MAX_TAG, &tag) != 0) return -1;
        if (elem) {
            if (lookup_element(r, tag, &idx) != 0) {
                double d;
                if (!is_skipped_element(r, tag))
                    return meshio_lex_fail(lx, "$ElementData references undefined element tag %llu",
                                           (unsigned long long)tag);
                for (c = 0; c < ncomp; c++)
                    if (meshio_lex_real(lx, "element value", &d) != 0) return -1;
                m->skipped_element_values++;
                continue;
            }
        } else if (lookup(r, tag, &idx) != 0) {
            return meshio_lex_fail(lx, "$NodeData references undefined node tag %llu", (unsigned long long)tag);
        }
        for (c = 0; c < ncomp; c++)
            if (meshio_lex_real(lx, elem ? "element value" : "node value", &vals[(size_t)ncomp * idx + (size_t)c]) != 0)
                return -1;
    }
    return expect_end(r, elem ? "$EndElementData" : "$EndNodeData", start);
}

static int read_all(msh_reader *r)
{
    meshio_lex *lx = &r->lx;
    meshio_mesh *m = r->m;
    int first = 1;
    while (meshio_lex_next(lx)) {
        long start = lx->tok_line;
        char sect[128];
        int rc;
        if (lx->tok[0] != '$')
            return meshio_lex_fail(lx, "expected a section header ($Name), found '%s'", lx->tokbuf);
        snprintf(sect, sizeof sect, "%s", lx->tokbuf);
        if (first && strcmp(sect, "$MeshFormat") != 0)
            return meshio_lex_fail(lx, "not an MSH file: expected $MeshFormat, found '%s'", lx->tokbuf);
        if (strcmp(sect, "$MeshFormat") == 0) {
            if (!first) return meshio_lex_fail(lx, "second $MeshFormat section");
            rc = read_format(r, start);
        } else if (strcmp(sect, "$Nodes") == 0) {
            if (r->have_nodes || m->xy != NULL) return meshio_lex_fail(lx, "second $Nodes section is not supported");
            rc = r->version == 22 ? read_nodes22(r, start) : read_nodes41(r, start);
        } else if (strcmp(sect, "$Elements") == 0) {
            if (!r->have_nodes) return meshio_lex_fail(lx, "$Elements before $Nodes");
            if (r->elements_line != 0) return meshio_lex_fail(lx, "second $Elements section is not supported");
            r->elements_line = start;
            rc = r->version == 22 ? read_elements22(r, start) : read_elements41(r, start);
        } else if (strcmp(sect, "$NodeData") == 0) {
            rc = read_data(r, start, 0);
        } else if (strcmp(sect, "$ElementData") == 0) {
            rc = read_data(r, start, 1);
        } else if (strncmp(sect, "$End", 4) == 0) {
            return meshio_lex_fail(lx, "'%s' without a matching section start", sect);
        } else {
            rc = skip_section(r, sect, start);
        }
        if (rc != 0) return -1;
        first = 0;
    }
    if (first) return meshio_fail(lx->err, lx->path, 0, "empty file: expected $MeshFormat");
    if (!r->have_nodes) return meshio_fail(lx->err, lx->path, lx->last_line, "no $Nodes section");
    if (r->elements_line == 0) return meshio_fail(lx->err, lx->path, lx->last_line, "no $Elements section");
    if (m->nt == 0)
        return meshio_fail(lx->err, lx->path, r->elements_line,
                           "no triangles (element type 2) in $Elements");
    return 0;
}

int meshio_read_msh(const char *path, meshio_mesh *m, meshio_error *err)
{
    msh_reader r;
    int rc;
    memset(&r, 0, sizeof r);
    meshio_init(m);
    r.m = m;
    if (meshio_lex_open(&r.lx, path, err) != 0) return -1;
    rc = read_all(&r);
    meshio_lex_close(&r.lx);
    free(r.tags);
    free(r.etags);
    free(r.skip_tags);
    if (rc != 0) { meshio_free(m); return -1; }
    /* Shrink the triangle arrays to their use. */
    if (r.tri_cap > m->nt) {
        uint32_t *t = realloc(m->tri, 3 * m->nt * sizeof *t);
        int32_t *rf = realloc(m->tref, m->nt * sizeof *rf);
        uint64_t *tg = realloc(m->ttag, m->nt * sizeof *tg);
        if (t) m->tri = t;
        if (rf) m->tref = rf;
        if (tg) m->ttag = tg;
    }
    return 0;
}

/* ---- writer ---- */

/* One $NodeData or $ElementData block of n tuples. */
static void put_data(meshio_out *o, const char *kind, const meshio_field *fd, size_t n)
{
    size_t i;
    int c;
    meshio_out_str(o, "$");
    meshio_out_str(o, kind);
    meshio_out_str(o, "\n1\n\"");
    for (i = 0; fd->name[i] != '\0'; i++) meshio_out_char(o, fd->name[i] == '"' ? '_' : fd->name[i]);
    meshio_out_str(o, "\"\n1\n0\n3\n0\n");
    meshio_out_i64(o, fd->ncomp);
    meshio_out_char(o, '\n');
    meshio_out_u64(o, n);
    meshio_out_char(o, '\n');
    for (i = 0; i < n; i++) {
        meshio_out_u64(o, i + 1);
        for (c = 0; c < fd->ncomp; c++) {
            meshio_out_char(o, ' ');
            meshio_out_g17(o, fd->values[(size_t)fd->ncomp * i + (size_t)c]);
        }
        meshio_out_char(o, '\n');
    }
    meshio_out_str(o, "$End");
    meshio_out_str(o, kind);
    meshio_out_char(o, '\n');
}

int meshio_write_msh(const char *path, const meshio_mesh *m, meshio_error *err)
{
    FILE *f = fopen(path, "w");
    meshio_out *o;
    size_t i, k;
    int bad;
    if (f == NULL) return meshio_fail(err, path, 0, "cannot create: %s", strerror(errno));
    o = malloc(sizeof *o);
    if (o == NULL) {
        fclose(f);
        return meshio_fail(err, path, 0, "out of memory");
    }
    meshio_out_init(o, f);
    meshio_out_str(o, "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n");
    meshio_out_u64(o, m->nv);
    meshio_out_char(o, '\n');
    for (i = 0; i < m->nv; i++) {
        meshio_out_u64(o, i + 1);
        meshio_out_char(o, ' ');
        meshio_out_xy0(o, m->xy[2 * i], m->xy[2 * i + 1]);
    }
    meshio_out_str(o, "$EndNodes\n$Elements\n");
    meshio_out_u64(o, m->nt);
    meshio_out_char(o, '\n');
    for (i = 0; i < m->nt; i++) {
        int64_t ref = m->tref ? (int64_t)m->tref[i] : 0;
        meshio_out_u64(o, i + 1);
        meshio_out_str(o, " 2 2 ");
        meshio_out_i64(o, ref);
        meshio_out_char(o, ' ');
        meshio_out_i64(o, ref);
        for (k = 0; k < 3; k++) {
            meshio_out_char(o, ' ');
            meshio_out_u64(o, (uint64_t)m->tri[3 * i + k] + 1u);
        }
        meshio_out_char(o, '\n');
    }
    meshio_out_str(o, "$EndElements\n");
    for (k = 0; k < m->nfields; k++) put_data(o, "NodeData", &m->fields[k], m->nv);
    for (k = 0; k < m->nefields; k++) put_data(o, "ElementData", &m->efields[k], m->nt);
    bad = meshio_out_flush(o) != 0 || ferror(f);
    free(o);
    if (fclose(f) != 0) bad = 1;
    if (bad) return meshio_fail(err, path, 0, "write error");
    return 0;
}
