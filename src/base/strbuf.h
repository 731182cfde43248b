/* strbuf.h - a growable NUL-terminated text buffer (gnuplot scripts, captured output). */
#ifndef SPLANE_BASE_STRBUF_H
#define SPLANE_BASE_STRBUF_H

#include <stddef.h>

struct strbuf {
    char *s;    /* text, NUL-terminated (NULL until the first append) */
    size_t len; /* length without the NUL */
    size_t cap; /* allocated bytes */
    int oom;    /* an append failed for lack of memory */
};

/* Appends formatted text; on allocation failure sets sb->oom and appends nothing, then or
 * ever after (the text ends where it was cut short, with no hole in it). */
void sb_printf(struct strbuf *sb, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
void sb_append(struct strbuf *sb, const char *s, size_t n);
/* Appends the string s (sb_append of its length), and n spaces (none when n <= 0): the
 * text sinks' hot paths, without a printf per cell. */
void sb_puts(struct strbuf *sb, const char *s);
void sb_pad(struct strbuf *sb, int n);
/* The text ("" when empty). */
const char *sb_str(const struct strbuf *sb);
void sb_free(struct strbuf *sb);

/* An allocated printf result, or NULL when out of memory. */
char *str_printf(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

#endif
