/* plotrun.c - a plot builder run through the session's gnuplot (plotrun.h): the target
 * checked, the script rendered into a temporary file beside it and renamed, or written as
 * FILE.gp under plot.dryrun, or a text plot through gnuplot's dumb terminal. */
#include "config.h"

#include "cmd/plotrun.h"
#include "base/fsutil.h"
#include "base/strbuf.h"
#include "plot/gnuplot.h"
#include "plot/plots.h"

#include <errno.h>
#include <fcntl.h>
#include <libgen.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <unistd.h>

/* how long gnuplot may take over one plot, s */
#define PLOT_TIMEOUT_S 60.0

/* The longest name of one file or folder in a path, in bytes (most file systems take 255). */
#define PLOT_NAME_MAX 255
/* The longest path of a plot, in bytes (room for the temporary name beside it) */
#define PLOT_PATH_MAX 4000

/* Checks that path can be written: no control characters (gnuplot cannot take them), not
 * too long, its folder exists and is writable, and an existing path is a regular file. 0,
 * or -1 with c->err. */
static int check_writable(struct cmd_ctx *c, const char *path)
{
    if (!plot_path_ok(path))
        return cmd_fail(c, "cannot write a file whose name has a control character (a "
                           "newline, a tab, ...): gnuplot cannot take it");
    if (strlen(path) > PLOT_PATH_MAX)
        return cmd_fail(c, "file name too long (%zu bytes; at most %d)", strlen(path),
                        PLOT_PATH_MAX);
    for (const char *p = path; *p;) {
        size_t n = strcspn(p, "/");
        if (n > PLOT_NAME_MAX)
            return cmd_fail(c, "file name too long: '%.40s...' has %zu bytes (at most %d in "
                               "one name)",
                            p, n, PLOT_NAME_MAX);
        p += n;
        p += *p == '/';
    }
    /* the rules of every file splane writes (base/fsutil.h, fs_check_target) */
    char *err = NULL;
    if (fs_check_target(path, FS_REPLACE, "write", &err)) {
        cmd_fail(c, "%s", err ? err : "out of memory");
        free(err);
        return -1;
    }
    return 0;
}

/* Builds the script (build, arg) for po, whose path is a temporary file, and runs it
 * through the session's gnuplot; on failure removes the temporary file. 0, or -1 with
 * c->err. */
static int render_into(struct cmd_ctx *c, struct plot_out *po, struct strbuf *sb,
                       plotrun_build_fn build, void *arg, long *left_out)
{
    char *err = NULL;
    if (build(sb, po, arg, left_out, &err) || sb->oom ||
        gp_run(c->s->gp, sb_str(sb), PLOT_TIMEOUT_S, &err)) {
        unlink(po->path);
        cmd_fail(c, "%s", err ? err : "out of memory");
        free(err);
        return -1;
    }
    return 0;
}

/* The temporary file beside path for a render, "DIR/.NAME.XXXXXX" with NAME cut to 200
 * bytes so that a name of up to 255 bytes still has one. The open descriptor, or -1. */
static int temp_for(const char *path, char *buf, size_t len)
{
    char d[4096], b[4096], p[4400];
    snprintf(d, sizeof d, "%s", path);
    snprintf(b, sizeof b, "%s", path);
    snprintf(p, sizeof p, "%s/%.200s", dirname(d), basename(b));
    return fs_temp_beside(p, buf, len);
}

/* The note on what a plot left out, after the plot's own line; JSON: left_out. */
static void note_left_out(struct cmd_ctx *c, long left_out, const char *noun)
{
    if (left_out <= 0)
        return;
    char t[200];
    snprintf(t, sizeof t, "note: left out %ld %s%s that %s not finite or beyond 1e300 in magnitude",
             left_out, noun, left_out == 1 ? "" : "s", left_out == 1 ? "is" : "are");
    res_add(c->result, "left_out", NULL, RES_F_JSON, res_int(left_out));
    res_add(c->result, "left_out_text", NULL, RES_F_TEXT, res_str(t));
}

/* The size of a text plot, characters: the terminal's (COLUMNS and LINES, as readline
 * keeps them; else the session's terminal when interactive; else 80 x 24), less a column
 * (no wrap at the right edge) and a line (the prompt). */
static void text_size(const struct session *s, int *w, int *h)
{
    int cols = 0, rows = 0;
    const char *ce = getenv("COLUMNS"), *le = getenv("LINES");
    if (ce)
        cols = atoi(ce);
    if (le)
        rows = atoi(le);
    struct winsize ws;
    if (s->interactive && (cols <= 0 || rows <= 0) &&
        ioctl(STDOUT_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0 && ws.ws_row > 0) {
        if (cols <= 0)
            cols = ws.ws_col;
        if (rows <= 0)
            rows = ws.ws_row;
    }
    if (cols <= 0)
        cols = 80;
    if (rows <= 0)
        rows = 24;
    /* gnuplot's dumb terminal needs some room; a huge one is no use */
    *w = (cols < 40 ? 40 : cols > 1000 ? 1000 : cols) - 1;
    *h = (rows < 16 ? 16 : rows > 500 ? 500 : rows) - 1;
}

int plotrun_render(struct cmd_ctx *c, const char *kind, const char *noun, const char *file,
                   plotrun_build_fn build, void *arg)
{
    struct session *s = c->s;
    struct plot_out po = {.width = s->plot_width, .height = s->plot_height};
    char *path = NULL;
    int rc = -1;
    long left_out = 0;
    struct strbuf sb = {0};
    /* the result: "wrote FILE" (JSON: kind, file; script in a dry run), or the text plot
     * (JSON: kind, text); the caller adds its own keys (models, ...) */
    struct res *r = c->result = res_rec();
    if (!r)
        return cmd_fail(c, "out of memory");
    res_add(r, "kind", NULL, RES_F_JSON, res_str(kind));
    if (file) {
        int t = plot_type_for(file);
        if (t < 0) {
            const char *dot = strrchr(file, '.');
            return cmd_fail(c, "unsupported plot file type '%s' (use .png, .svg or .pdf)",
                            dot ? dot : file);
        }
        po.type = (enum plot_type)t;
        path = cmd_outpath(s, file);
        if (!path)
            return cmd_fail(c, "out of memory");
        size_t pl = strlen(path), fl = strlen(file);
        if (pl < fl || strcmp(path + pl - fl, file) != 0) {
            /* cmd_outpath cut it */
            cmd_fail(c, "file name too long (at most %d bytes)", PLOT_PATH_MAX);
            goto done;
        }
        if (check_writable(c, path))
            goto done;
        if (s->plot_dryrun) {
            char gp[4200];
            snprintf(gp, sizeof gp, "%s.gp", path);
            if (check_writable(c, gp))
                goto done;
            if (gp[0] == '<' || gp[0] == '|') {
                /* 'gnuplot <cmd.gp' would run cmd (gnuplot 5.4 loads "<cmd" from a pipe) */
                cmd_fail(c, "cannot write '%s': gnuplot would take a script name starting with "
                            "'%c' for a command (write ./%s)",
                         gp, gp[0], file);
                goto done;
            }
            po.path = path;
            char *err = NULL;
            if (build(&sb, &po, arg, &left_out, &err) || sb.oom) {
                cmd_fail(c, "%s", err ? err : "out of memory");
                free(err);
                goto done;
            }
            if (fs_replace(gp, sb_str(&sb), "write", 0, &err)) {
                cmd_fail(c, "%s", err);
                free(err);
                goto done;
            }
            res_add(r, "script", NULL, RES_F_JSON, res_str(gp));
            res_add(r, "file", NULL, RES_F_JSON, res_str(path));
            res_title(r, "wrote %s (dry run for %s)", gp, path);
            res_title_whole(r);
            note_left_out(c, left_out, noun);
            rc = 0;
            goto done;
        }
        char tmp[4400];
        int tfd = temp_for(path, tmp, sizeof tmp);
        if (tfd < 0) {
            cmd_fail(c, "cannot write '%s': %s", path, strerror(errno));
            goto done;
        }
        close(tfd);
        po.path = tmp;
        if (render_into(c, &po, &sb, build, arg, &left_out))
            goto done;
        struct stat st;
        if (stat(tmp, &st) != 0 || st.st_size == 0 || rename(tmp, path) != 0) {
            unlink(tmp);
            cmd_fail(c, "gnuplot wrote no output for '%s'", path);
            goto done;
        }
        res_add(r, "file", NULL, RES_F_JSON, res_str(path));
        res_title(r, "wrote %s", path);
        res_title_whole(r); /* one line: the screen shows it on its status line */
        note_left_out(c, left_out, noun);
        rc = 0;
        goto done;
    }
    if (s->plot_dryrun)
        return cmd_fail(c, "plot.dryrun needs a FILE to write FILE.gp beside");
    /* no file: a text plot through the dumb terminal */
    char tmp[4200];
    snprintf(tmp, sizeof tmp, "%s/splane-dumb.XXXXXX", fs_tmpdir());
    int fd = mkostemp(tmp, O_CLOEXEC);
    if (fd < 0)
        return cmd_fail(c, "cannot create a temporary file: %s", strerror(errno));
    close(fd);
    po.type = PT_DUMB;
    text_size(s, &po.width, &po.height);
    po.path = tmp;
    if (render_into(c, &po, &sb, build, arg, &left_out))
        goto done;
    FILE *f = fopen(tmp, "re");
    char *txt = NULL;
    size_t tlen;
    if (f) {
        fs_read_stream(f, (size_t)1 << 24, &txt, &tlen);
        fclose(f);
    }
    unlink(tmp);
    res_add(r, "text", NULL, RES_F_RAW, res_str(txt ? txt : ""));
    free(txt);
    note_left_out(c, left_out, noun);
    rc = 0;
done:
    sb_free(&sb);
    free(path);
    return rc;
}
