/* strbuf.c - growable text buffer; no knowledge of its contents. */
#include "config.h"

#include "base/strbuf.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int grow(struct strbuf *sb, size_t need)
{
    if (sb->oom)
        return -1; /* cut short once: nothing after the hole, never text with one */
    if (sb->len + need + 1 <= sb->cap)
        return 0;
    size_t cap = sb->cap ? sb->cap : 256;
    while (cap < sb->len + need + 1)
        cap *= 2;
    char *s = realloc(sb->s, cap);
    if (!s) {
        sb->oom = 1;
        return -1;
    }
    sb->s = s;
    sb->cap = cap;
    return 0;
}

void sb_append(struct strbuf *sb, const char *s, size_t n)
{
    if (grow(sb, n))
        return;
    memcpy(sb->s + sb->len, s, n);
    sb->len += n;
    sb->s[sb->len] = 0;
}

void sb_printf(struct strbuf *sb, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    char small[256];
    va_list ap2;
    va_copy(ap2, ap);
    int n = vsnprintf(small, sizeof small, fmt, ap);
    va_end(ap);
    if (n < 0) {
        va_end(ap2);
        return;
    }
    if ((size_t)n < sizeof small) {
        sb_append(sb, small, (size_t)n);
    } else if (grow(sb, (size_t)n) == 0) {
        vsnprintf(sb->s + sb->len, (size_t)n + 1, fmt, ap2);
        sb->len += (size_t)n;
    }
    va_end(ap2);
}

void sb_puts(struct strbuf *sb, const char *s)
{
    sb_append(sb, s, strlen(s));
}

void sb_pad(struct strbuf *sb, int n)
{
    static const char spaces[64] = "                                                               ";
    while (n > 0) {
        int k = n < 63 ? n : 63;
        sb_append(sb, spaces, (size_t)k);
        n -= k;
    }
}

const char *sb_str(const struct strbuf *sb)
{
    return sb->s ? sb->s : "";
}

void sb_free(struct strbuf *sb)
{
    free(sb->s);
    memset(sb, 0, sizeof *sb);
}

char *str_printf(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    char *r = NULL;
    if (vasprintf(&r, fmt, ap) < 0)
        r = NULL;
    va_end(ap);
    return r;
}
