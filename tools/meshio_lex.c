/*
 * meshio_lex.c - whitespace tokenizer with line numbers, shared by the
 * ASCII readers. The whole file is read into memory first.
 */
#include "meshio.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int vfail(meshio_error *err, const char *path, long line, const char *fmt, va_list ap)
{
    int n;
    if (err == NULL) return -1;
    if (line > 0) n = snprintf(err->msg, sizeof err->msg, "%s:%ld: ", path ? path : "?", line);
    else n = snprintf(err->msg, sizeof err->msg, "%s: ", path ? path : "?");
    if (n < 0) n = 0;
    if ((size_t)n < sizeof err->msg) vsnprintf(err->msg + n, sizeof err->msg - (size_t)n, fmt, ap);
    return -1;
}

int meshio_fail(meshio_error *err, const char *path, long line, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vfail(err, path, line, fmt, ap);
    va_end(ap);
    return -1;
}

int meshio_lex_fail(meshio_lex *lx, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vfail(lx->err, lx->path, lx->tok_line, fmt, ap);
    va_end(ap);
    return -1;
}

int meshio_lex_open(meshio_lex *lx, const char *path, meshio_error *err)
{
    FILE *f;
    size_t cap = 65536, len = 0, i;
    char *buf;
    memset(lx, 0, sizeof *lx);
    lx->path = path;
    lx->err = err;
    lx->line = 1;
    lx->tok_line = 0;
    f = fopen(path, "rb");
    if (f == NULL) return meshio_fail(err, path, 0, "cannot open: %s", strerror(errno));
    buf = malloc(cap);
    if (buf == NULL) { fclose(f); return meshio_fail(err, path, 0, "out of memory"); }
    for (;;) {
        size_t got;
        if (len + 1 >= cap) {
            char *nb;
            if (cap > SIZE_MAX / 2) { free(buf); fclose(f); return meshio_fail(err, path, 0, "file too large"); }
            nb = realloc(buf, cap * 2);
            if (nb == NULL) { free(buf); fclose(f); return meshio_fail(err, path, 0, "out of memory"); }
            buf = nb;
            cap *= 2;
        }
        got = fread(buf + len, 1, cap - 1 - len, f);
        len += got;
        if (got == 0) break;
    }
    if (ferror(f)) {
        int e = errno;
        free(buf);
        fclose(f);
        return meshio_fail(err, path, 0, "read error: %s", strerror(e));
    }
    fclose(f);
    buf[len] = '\0';
    lx->buf = buf;
    lx->len = len;
    /* The last line holding a non-blank character, for end-of-file errors. */
    lx->last_line = 1;
    {
        long line = 1, last = 1;
        for (i = 0; i < len; i++) {
            char c = buf[i];
            if (c == '\n') line++;
            else if (c != ' ' && c != '\t' && c != '\r') last = line;
        }
        lx->last_line = last;
    }
    return 0;
}

void meshio_lex_close(meshio_lex *lx)
{
    free(lx->buf);
    lx->buf = NULL;
}

static int is_space(char c)
{
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}

/* Skips blanks (and comments) without consuming a token. */
static void skip_blank(meshio_lex *lx)
{
    while (lx->pos < lx->len) {
        char c = lx->buf[lx->pos];
        if (c == '\n') { lx->line++; lx->pos++; }
        else if (is_space(c) || c == '\0') lx->pos++;
        else if (c == '#' && lx->hash_comments) {
            while (lx->pos < lx->len && lx->buf[lx->pos] != '\n') lx->pos++;
        } else break;
    }
}

static void set_tok(meshio_lex *lx, size_t start, size_t end)
{
    size_t n = end - start;
    lx->toklen = n;
    if (n > sizeof lx->tokbuf - 1) n = sizeof lx->tokbuf - 1;
    memcpy(lx->tokbuf, lx->buf + start, n);
    lx->tokbuf[n] = '\0';
    lx->tok = lx->tokbuf;
}

int meshio_lex_next(meshio_lex *lx)
{
    size_t start;
    skip_blank(lx);
    if (lx->pos >= lx->len) {
        lx->tok_line = lx->last_line;
        lx->tok = NULL;
        lx->tokbuf[0] = '\0';
        lx->toklen = 0;
        return 0;
    }
    lx->tok_line = lx->line;
    start = lx->pos;
    while (lx->pos < lx->len && !is_space(lx->buf[lx->pos]) && lx->buf[lx->pos] != '\0')
        lx->pos++;
    set_tok(lx, start, lx->pos);
    return 1;
}

int meshio_lex_need(meshio_lex *lx, const char *what)
{
    if (meshio_lex_next(lx)) return 0;
    return meshio_lex_fail(lx, "unexpected end of file: expected %s", what);
}

void meshio_lex_skip_line(meshio_lex *lx)
{
    while (lx->pos < lx->len && lx->buf[lx->pos] != '\n') lx->pos++;
}

/* The token quoted for a message (shortened). */
static const char *shown(const meshio_lex *lx)
{
    return lx->tokbuf;
}

static int tok_is_int(const char *s)
{
    if (*s == '+' || *s == '-') s++;
    if (*s < '0' || *s > '9') return 0;
    while (*s >= '0' && *s <= '9') s++;
    return *s == '\0';
}

int meshio_lex_count(meshio_lex *lx, const char *what, uint64_t max, uint64_t *out)
{
    unsigned long long v;
    char *end;
    if (meshio_lex_need(lx, what) != 0) return -1;
    if (lx->toklen >= sizeof lx->tokbuf - 1 || !tok_is_int(lx->tok))
        return meshio_lex_fail(lx, "expected %s (a non-negative integer), found '%s'", what, shown(lx));
    if (lx->tok[0] == '-' && strspn(lx->tok + 1, "0") != strlen(lx->tok + 1))
        return meshio_lex_fail(lx, "negative %s: %s", what, shown(lx));
    errno = 0;
    v = strtoull(lx->tok[0] == '-' ? lx->tok + 1 : lx->tok, &end, 10);
    if (errno == ERANGE || v > max)
        return meshio_lex_fail(lx, "%s %s is too large (at most %llu)", what, shown(lx),
                               (unsigned long long)max);
    *out = (uint64_t)v;
    return 0;
}

int meshio_lex_int(meshio_lex *lx, const char *what, long long lo, long long hi, long long *out)
{
    long long v;
    char *end;
    if (meshio_lex_need(lx, what) != 0) return -1;
    if (lx->toklen >= sizeof lx->tokbuf - 1 || !tok_is_int(lx->tok))
        return meshio_lex_fail(lx, "expected %s (an integer), found '%s'", what, shown(lx));
    errno = 0;
    v = strtoll(lx->tok, &end, 10);
    if (errno == ERANGE || v < lo || v > hi)
        return meshio_lex_fail(lx, "%s %s out of range [%lld, %lld]", what, shown(lx), lo, hi);
    *out = v;
    return 0;
}

int meshio_lex_real(meshio_lex *lx, const char *what, double *out)
{
    double v;
    char *end;
    if (meshio_lex_need(lx, what) != 0) return -1;
    if (lx->toklen >= sizeof lx->tokbuf - 1)
        return meshio_lex_fail(lx, "expected %s (a number), found '%s...'", what, shown(lx));
    errno = 0;
    v = strtod(lx->tok, &end);
    if (end == lx->tok || *end != '\0')
        return meshio_lex_fail(lx, "expected %s (a number), found '%s'", what, shown(lx));
    if (!isfinite(v))
        return meshio_lex_fail(lx, "%s is not finite: '%s'", what, shown(lx));
    *out = v;
    return 0;
}

int meshio_lex_string(meshio_lex *lx, const char *what, char *out, size_t outsz)
{
    size_t start, n;
    skip_blank(lx);
    if (lx->pos >= lx->len) {
        lx->tok_line = lx->last_line;
        return meshio_lex_fail(lx, "unexpected end of file: expected %s", what);
    }
    lx->tok_line = lx->line;
    if (lx->buf[lx->pos] == '"') {
        start = ++lx->pos;
        while (lx->pos < lx->len && lx->buf[lx->pos] != '"' && lx->buf[lx->pos] != '\n') lx->pos++;
        if (lx->pos >= lx->len || lx->buf[lx->pos] != '"')
            return meshio_lex_fail(lx, "unterminated string in %s", what);
        n = lx->pos - start;
        lx->pos++;
    } else {
        start = lx->pos;
        while (lx->pos < lx->len && !is_space(lx->buf[lx->pos]) && lx->buf[lx->pos] != '\0') lx->pos++;
        n = lx->pos - start;
    }
    set_tok(lx, start, start + n);
    if (n >= outsz) return meshio_lex_fail(lx, "%s is too long (at most %zu characters)", what, outsz - 1);
    memcpy(out, lx->buf + start, n);
    out[n] = '\0';
    return 0;
}

int meshio_lex_check_room(meshio_lex *lx, uint64_t n, size_t min_bytes, const char *what)
{
    size_t left = lx->len - lx->pos;
    if (min_bytes == 0) min_bytes = 1;
    if (n > (uint64_t)(left / min_bytes))
        return meshio_lex_fail(lx, "%s %llu exceeds the data present in the file", what,
                               (unsigned long long)n);
    return 0;
}
