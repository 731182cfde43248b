/* gnuplot.c - the gnuplot child process: spawn, feed, synchronize, restart.
 * Its stdin is a socket (so a dead child gives EPIPE, never SIGPIPE), its stderr a pipe
 * we read for error messages and the synchronization marker. */
#include "config.h"

#include "plot/gnuplot.h"
#include "plot/plots.h"
#include "base/err.h"
#include "base/interrupt.h"
#include "base/fsutil.h"

#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

extern char **environ;

struct gp {
    pid_t pid;         /* child, 0 when not running */
    int in;            /* socket to its stdin */
    int err;           /* pipe from its stderr */
    unsigned long seq; /* synchronization counter */
};

struct gp *gp_new(void)
{
    struct gp *g = calloc(1, sizeof *g);
    if (g)
        g->in = g->err = -1;
    return g;
}

/* Closes the pipes and reaps the child. */
static void stop(struct gp *g)
{
    if (g->in >= 0)
        close(g->in);
    if (g->err >= 0)
        close(g->err);
    g->in = g->err = -1;
    if (g->pid > 0) {
        /* closing stdin makes gnuplot exit; give it a moment, then insist */
        for (int i = 0; i < 50; i++) {
            if (waitpid(g->pid, NULL, WNOHANG) == g->pid) {
                g->pid = 0;
                return;
            }
            struct timespec ts = {0, 2000000};
            nanosleep(&ts, NULL);
        }
        kill(g->pid, SIGKILL);
        waitpid(g->pid, NULL, 0);
    }
    g->pid = 0;
}

void gp_free(struct gp *g)
{
    if (!g)
        return;
    stop(g);
    free(g);
}

pid_t gp_pid(const struct gp *g)
{
    return g->pid;
}

int gp_find(char *buf, size_t len)
{
    const char *path = getenv("PATH");
    if (!path || !*path)
        path = "/usr/bin:/bin";
    const char *p = path;
    while (*p) {
        const char *e = strchr(p, ':');
        size_t n = e ? (size_t)(e - p) : strlen(p);
        if (n > 0 && n + 9 < len) {
            snprintf(buf, len, "%.*s/gnuplot", (int)n, p);
            struct stat st;
            if (stat(buf, &st) == 0 && S_ISREG(st.st_mode) && access(buf, X_OK) == 0)
                return 0;
        }
        p = e ? e + 1 : p + n;
    }
    return -1;
}

static int start(struct gp *g, char **err)
{
    char exe[4096];
    if (gp_find(exe, sizeof exe))
        return err_set(err, "gnuplot not found (apt-get install gnuplot-nox)");
    int sv[2], ep[2];
    if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv))
        return err_set(err, "cannot start gnuplot: %s", strerror(errno));
    if (pipe2(ep, O_CLOEXEC)) {
        close(sv[0]);
        close(sv[1]);
        return err_set(err, "cannot start gnuplot: %s", strerror(errno));
    }
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, sv[1], 0);
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_adddup2(&fa, ep[1], 2);
#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 34))
    /* nothing else of ours reaches gnuplot, whoever opened it without close-on-exec (the
     * journal, a script being run, descriptors inherited from our parent) */
    posix_spawn_file_actions_addclosefrom_np(&fa, 3);
#endif
    char *argv[] = {"gnuplot", NULL};
    /* the child's environment: ours, with a UTF-8 C locale so that plots do not depend on
     * the user's locale (decimal signs, the degree and zeta glyphs) */
    size_t ne = 0;
    while (environ[ne])
        ne++;
    char **envp = calloc(ne + 2, sizeof *envp);
    if (!envp) {
        posix_spawn_file_actions_destroy(&fa);
        close(sv[0]);
        close(sv[1]);
        close(ep[0]);
        close(ep[1]);
        return err_set(err, "out of memory");
    }
    size_t k = 0;
    for (size_t i = 0; i < ne; i++)
        if (strncmp(environ[i], "LC_ALL=", 7) != 0)
            envp[k++] = environ[i];
    envp[k++] = "LC_ALL=C.UTF-8";
    envp[k] = NULL;
    /* a process group of its own: Ctrl-C at the terminal reaches splane, which cancels the
     * plot (and restarts gnuplot), not gnuplot, which would die in the middle of it. The
     * child's signal dispositions are the defaults (splane's handlers are not inherited). */
    posix_spawnattr_t sa;
    posix_spawnattr_init(&sa);
    posix_spawnattr_setflags(&sa, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&sa, 0);
    pid_t pid;
    int rc = posix_spawn(&pid, exe, &fa, &sa, argv, envp);
    posix_spawnattr_destroy(&sa);
    free(envp);
    posix_spawn_file_actions_destroy(&fa);
    close(sv[1]);
    close(ep[1]);
    if (rc) {
        close(sv[0]);
        close(ep[0]);
        return err_set(err, "cannot start gnuplot (%s): %s", exe, strerror(rc));
    }
    g->pid = pid;
    g->in = sv[0];
    g->err = ep[0];
    return 0;
}

/* Writes all of s; -1 when gnuplot is gone. */
static int send_all(struct gp *g, const char *s, size_t n)
{
    while (n > 0) {
        ssize_t w = send(g->in, s, n, MSG_NOSIGNAL);
        if (w < 0) {
            if (errno == EINTR)
                continue;
            return -1;
        }
        s += w;
        n -= (size_t)w;
    }
    return 0;
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

/* Whether the n bytes at s hold gnuplot's error location "line N:". */
static int has_line_marker(const char *s, size_t n)
{
    for (const char *p = s; p + 5 < s + n; p++) {
        if (memcmp(p, "line ", 5) != 0)
            continue;
        const char *q = p + 5;
        while (q < s + n && *q >= '0' && *q <= '9')
            q++;
        if (q > p + 5 && q < s + n && *q == ':')
            return 1;
    }
    return 0;
}

/* Whether the n bytes at s, a line of gnuplot's stderr, are an error ('... line N:
 * message' or '...rror: ...', not a warning); *skip is the count of its leading spaces. */
static int error_line(const char *s, size_t n, size_t *skip)
{
    size_t k = 0;
    while (k < n && s[k] == ' ')
        k++;
    *skip = k;
    s += k;
    n -= k;
    return !memmem(s, n, "warning:", 8) && (has_line_marker(s, n) || memmem(s, n, "rror:", 5));
}

#define GP_LINE_MAX 65536 /* bytes of one line of gnuplot's stderr examined as one */

/* gnuplot's reply to a plot as it is read: line by line, each examined once (linear in
 * the reply's size, whatever its length), holding one line at most (GP_LINE_MAX bytes,
 * a longer one examined in parts that overlap by the marker's length). */
struct reply {
    const char *marker; /* the synchronization marker awaited */
    size_t mlen;        /* its length */
    char *line;         /* the line being read, not yet ended */
    size_t len, cap;
    char *err;          /* the first error line (allocated), or NULL */
    int done;           /* the marker was seen */
    int oom;            /* no memory for a line */
};

#define GP_ERR_MAX 400 /* bytes of an error line kept: its end, where gnuplot's message is */

/* Examines the n bytes at s, a line or a part of one: the marker, else a first error. */
static void reply_line(struct reply *rp, const char *s, size_t n)
{
    size_t skip;
    if (memmem(s, n, rp->marker, rp->mlen)) {
        rp->done = 1;
    } else if (!rp->err && error_line(s, n, &skip)) {
        s += skip, n -= skip;
        int cut = n > GP_ERR_MAX;
        if (asprintf(&rp->err, "%s%.*s", cut ? "..." : "", (int)(cut ? GP_ERR_MAX : n),
                     cut ? s + n - GP_ERR_MAX : s) < 0) {
            rp->err = NULL;
            rp->oom = 1;
        }
    }
}

/* Appends n bytes to the line being read; 0, or -1 when out of memory. */
static int reply_append(struct reply *rp, const char *s, size_t n)
{
    if (rp->len + n + 1 > rp->cap) {
        size_t nc = rp->cap ? rp->cap : 4096;
        while (nc < rp->len + n + 1)
            nc *= 2;
        char *nb = realloc(rp->line, nc);
        if (!nb)
            return rp->oom = 1, -1;
        rp->line = nb;
        rp->cap = nc;
    }
    memcpy(rp->line + rp->len, s, n);
    rp->len += n;
    return 0;
}

/* Takes n more bytes of gnuplot's stderr (until the marker is seen). */
static void reply_feed(struct reply *rp, const char *s, size_t n)
{
    while (n > 0 && !rp->done && !rp->oom) {
        const char *nl = memchr(s, '\n', n);
        size_t k = nl ? (size_t)(nl - s) : n;
        if (reply_append(rp, s, k))
            return;
        if (nl) {
            reply_line(rp, rp->line, rp->len);
            rp->len = 0;
            k++;
        } else if (rp->len > GP_LINE_MAX) {
            /* a line without end: examined so far, its last bytes kept (a marker across) */
            reply_line(rp, rp->line, rp->len);
            size_t keep = rp->mlen - 1;
            memmove(rp->line, rp->line + rp->len - keep, keep);
            rp->len = keep;
        }
        s += k;
        n -= k;
    }
}

int gp_run(struct gp *g, const char *script, double timeout_s, char **err)
{
    if (g->pid > 0 && waitpid(g->pid, NULL, WNOHANG) == g->pid) {
        g->pid = 0; /* died since the last plot: start a new one */
        stop(g);
    }
    int fresh = g->pid <= 0;
    if (fresh && start(g, err))
        return -1;
    /* gnuplot reads a script from a file several times faster than from its stdin, so
     * the script goes to a private temporary file that gnuplot is told to load */
    char path[4096];
    const char *td = fs_tmpdir();
    snprintf(path, sizeof path, "%s/splane-gp.XXXXXX", td);
    int fd = mkostemp(path, O_CLOEXEC);
    if (fd < 0)
        return err_set(err, "cannot create a temporary file in %s: %s", td, strerror(errno));
    int we = fs_write_all(fd, script, strlen(script));
    close(fd);
    if (we) {
        unlink(path);
        return err_set(err, "cannot write a temporary file: %s", strerror(we));
    }
    char marker[64];
    g->seq++;
    snprintf(marker, sizeof marker, "SPLANE_SYNC_%lu_%ld", g->seq, (long)g->pid);
    /* TMPDIR may be relative and look like "|command": quoted as a plain file name */
    struct strbuf cb = {0};
    sb_printf(&cb, "load ");
    plot_quote_path(&cb, path);
    sb_printf(&cb, "\nprint '%s'\n", marker);
    if (cb.oom) {
        sb_free(&cb);
        unlink(path);
        return err_set(err, "out of memory");
    }
    const char *cmd = sb_str(&cb);
    if (send_all(g, cmd, strlen(cmd))) {
        /* an old gnuplot that died since the last plot: start a new one, once */
        stop(g);
        if (fresh || start(g, err) || send_all(g, cmd, strlen(cmd))) {
            unlink(path);
            sb_free(&cb);
            stop(g);
            if (err && !*err)
                *err = strdup("gnuplot died (it will be restarted for the next plot)");
            return -1;
        }
    }
    /* read stderr until the marker line */
    struct reply rp = {.marker = marker, .mlen = strlen(marker)};
    char chunk[4096];
    double deadline = now() + timeout_s;
    int rc = 0;
    for (;;) {
        if (rp.done)
            break;
        if (rp.oom) {
            rc = err_set(err, "out of memory");
            stop(g);
            break;
        }
        if (core_interrupt) {
            rc = err_set(err, "interrupted (gnuplot will be restarted for the next plot)");
            stop(g);
            break;
        }
        double left = deadline - now();
        if (left <= 0) {
            rc = err_set(err, "gnuplot did not answer within %.0f s", timeout_s);
            stop(g);
            break;
        }
        struct pollfd pf = {.fd = g->err, .events = POLLIN};
        int pr = poll(&pf, 1, left > 0.2 ? 200 : (int)(left * 1000) + 1);
        if (pr < 0 && errno == EINTR)
            continue;
        if (pr <= 0)
            continue;
        ssize_t r = read(g->err, chunk, sizeof chunk);
        if (r < 0 && errno == EINTR)
            continue;
        if (r <= 0) {
            rc = err_set(err, "gnuplot died (it will be restarted for the next plot)");
            stop(g);
            break;
        }
        reply_feed(&rp, chunk, (size_t)r);
    }
    unlink(path);
    sb_free(&cb);
    if (rc == 0 && rp.err)
        rc = err_set(err, "gnuplot: %s", rp.err);
    free(rp.err);
    free(rp.line);
    return rc;
}
