/* script.c - the non-interactive input loop; no terminal handling. A script is text: a
 * read error, a line longer than SCRIPT_LINE_MAX or a NUL byte is an error, and the journal
 * being recorded is never read. */
#include "config.h"

#include "cmd/script.h"
#include "cmd/cmd.h"
#include "base/err.h"
#include "base/interrupt.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

int script_is_journal(const struct session *s, int fd)
{
    struct stat a, b;
    return s->record && fstat(fd, &a) == 0 && fstat(fileno(s->record), &b) == 0 &&
           a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

/* What read_line got. */
enum line_read {
    LINE_GOT,     /* a line (its line end dropped) */
    LINE_END,     /* the end of the file */
    LINE_LONG,    /* a line longer than SCRIPT_LINE_MAX: nothing more is read */
    LINE_NOMEM,   /* no memory to hold the line */
    LINE_ERROR,   /* a read error (errno in *e) */
    LINE_STOPPED  /* a signal interrupted the read and the session is to stop */
};

/* Reads the next line of fp into *buf (capacity *cap, grown as needed; never beyond
 * SCRIPT_LINE_MAX + 2 bytes), without its "\n" (a "\r" before it is kept but not counted), NUL-terminated, its length in *len (NUL
 * bytes in it included). A read that a signal interrupted is retried unless the signal
 * asks the session to stop. A failed read is never taken for the end of the file. */
static enum line_read read_line(FILE *fp, char **buf, size_t *cap, size_t *len, int *e)
{
    size_t n = 0;
    enum line_read r = LINE_GOT;
    flockfile(fp);
    for (;;) {
        errno = 0;
        int ch = getc_unlocked(fp);
        if (ch == EOF) {
            if (ferror(fp)) {
                if (errno == EINTR && !core_interrupt) {
                    clearerr_unlocked(fp); /* a signal that does not stop the session */
                    continue;
                }
                *e = errno ? errno : EIO;
                r = errno == EINTR ? LINE_STOPPED : LINE_ERROR;
            } else if (n == 0) {
                r = LINE_END;
            }
            break;
        }
        if (ch == '\n')
            break;
        size_t max = (size_t)SCRIPT_LINE_MAX;
        if (n >= max + (n == max && ch == '\r')) {
            /* a "\r\n" line end is not counted in the line */
            r = LINE_LONG;
            break;
        }
        if (n + 1 >= *cap) {
            size_t nc = *cap ? *cap * 2 : 256;
            if (nc > (size_t)SCRIPT_LINE_MAX + 2)
                nc = (size_t)SCRIPT_LINE_MAX + 2;
            char *nb = realloc(*buf, nc);
            if (!nb) {
                r = LINE_NOMEM;
                break;
            }
            *buf = nb;
            *cap = nc;
        }
        (*buf)[n++] = (char)ch;
    }
    funlockfile(fp);
    if (r == LINE_GOT) {
        if (!*buf && !(*buf = malloc(*cap = 1)))
            return LINE_NOMEM;
        (*buf)[n] = 0;
        *len = n;
    }
    return r;
}

int script_run(struct session *s, FILE *fp, const char *name, struct out *o)
{
    char *line = NULL;
    size_t cap = 0, len = 0;
    int status = 0, e = 0;
    long lineno = 0;
    while (!s->quit) {
        enum line_read lr = read_line(fp, &line, &cap, &len, &e);
        if (lr == LINE_END || lr == LINE_STOPPED)
            break;
        lineno++;
        char where[512];
        snprintf(where, sizeof where, "%s:%ld", name, lineno);
        if (lr != LINE_GOT) {
            /* never the end of the script: what follows (an assert) must not be skipped */
            if (lr == LINE_LONG)
                out_eprintf(o, "%s: line too long (at most %d bytes)\n", where,
                            SCRIPT_LINE_MAX);
            else if (lr == LINE_NOMEM)
                out_eprintf(o, "%s: out of memory reading the line\n", where);
            else
                out_eprintf(o, "%s: cannot read the script: %s\n", lineno > 1 ? where : name,
                            err_errno(e));
            status = 1;
            break;
        }
        int rc;
        if (script_is_journal(s, fileno(fp))) {
            /* checked on every line: recording may start while the script runs */
            out_eprintf(o, "%s: cannot run the script: it is the journal being recorded (use "
                           "'record off' first)\n",
                        where);
            status = 1;
            break;
        }
        if (memchr(line, 0, len)) {
            out_eprintf(o, "%s: a NUL byte in the line (not a text script?)\n", where);
            rc = 1;
        } else {
            rc = cmd_exec_line(s, line, where, o);
        }
        if (rc) {
            status = cmd_status_merge(status, rc);
            if (!s->keep_going)
                break;
        }
        if (core_interrupt)
            break; /* Ctrl-C, SIGTERM or SIGHUP: the script stops, --keep-going or not */
    }
    free(line);
    return core_interrupt ? cmd_status_merge(status, 1) : status;
}

int script_run_string(struct session *s, const char *cmds, int which, struct out *o)
{
    int status = 0, n = 0;
    const char *p = cmds;
    while (p && *p && !s->quit) {
        /* one command at a time so each gets its own location */
        char *w[CMD_MAX_ARGS];
        const char *rest = NULL;
        char *err = NULL;
        int nw = cmd_split(p, w, CMD_MAX_ARGS, &rest, &err);
        n++;
        char where[64];
        if (which > 0)
            snprintf(where, sizeof where, "-c#%d:%d", which, n);
        else
            snprintf(where, sizeof where, "-c:%d", n);
        if (nw < 0) {
            out_eprintf(o, "%s: %s\n", where, err);
            free(err);
            return 1;
        }
        cmd_free_words(w, nw);
        size_t len = rest ? (size_t)(rest - p - 1) : strlen(p);
        char *one = strndup(p, len);
        if (!one)
            return 1;
        int rc = nw > 0 ? cmd_exec_line(s, one, where, o) : 0;
        free(one);
        if (nw == 0)
            n--;
        if (rc) {
            status = cmd_status_merge(status, rc);
            if (!s->keep_going)
                break;
        }
        if (core_interrupt)
            break;
        p = rest;
    }
    return core_interrupt ? cmd_status_merge(status, 1) : status;
}
