/* fsutil.c - whole writes and reads, atomic file replacement, the temporary folder. */
#include "config.h"

#include "base/fsutil.h"
#include "base/interrupt.h"
#include "base/err.h"

#include <errno.h>
#include <fcntl.h>
#include <libgen.h>
#include <limits.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

/* What kind of non-regular file st is, for messages. */
static const char *file_kind(const struct stat *st)
{
    if (S_ISDIR(st->st_mode))
        return "a folder";
    if (S_ISLNK(st->st_mode))
        return "a symbolic link";
    if (S_ISFIFO(st->st_mode))
        return "a named pipe";
    if (S_ISSOCK(st->st_mode))
        return "a socket";
    return "a device";
}

/* Sets *err (when err) from fmt, errno to e; returns refusal r. */
static int refuse(int r, int e, char **err, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
static int refuse(int r, int e, char **err, const char *fmt, ...)
{
    if (err) {
        va_list ap;
        va_start(ap, fmt);
        char buf[9000];
        vsnprintf(buf, sizeof buf, fmt, ap);
        va_end(ap);
        *err = strdup(buf);
    }
    errno = e;
    return r;
}

int fs_check_target(const char *path, int flags, const char *verb, char **err)
{
    size_t n = strlen(path);
    if (n == 0)
        return refuse(FS_BAD_NAME, EINVAL, err, "cannot %s '': the name is empty", verb);
    if (n >= 4096)
        return refuse(FS_BAD_NAME, ENAMETOOLONG, err, "cannot %s '%.60s...': file name too long",
                      verb, path);
    if (path[n - 1] == '/')
        return refuse(FS_BAD_NAME, EISDIR, err,
                      "cannot %s '%s': the name ends in '/', which names a folder", verb, path);
    char d[4096];
    memcpy(d, path, n + 1);
    const char *dir = dirname(d);
    struct stat st;
    if (stat(dir, &st) != 0) {
        int e = errno;
        if (e == ENOENT)
            return refuse(FS_BAD_FOLDER, e, err, "cannot %s '%s': folder '%s' does not exist",
                          verb, path, dir);
        if (e == ENOTDIR)
            return refuse(FS_BAD_FOLDER, e, err, "cannot %s '%s': '%s' is not a folder", verb,
                          path, dir);
        return refuse(FS_BAD_FOLDER, e, err, "cannot %s '%s': folder '%s': %s", verb, path, dir,
                      err_errno(e));
    }
    if (!S_ISDIR(st.st_mode))
        return refuse(FS_BAD_FOLDER, ENOTDIR, err, "cannot %s '%s': '%s' is not a folder", verb,
                      path, dir);
    if (access(dir, W_OK) != 0 && errno == EACCES)
        return refuse(FS_BAD_FOLDER, EACCES, err, "cannot %s '%s': folder '%s' is not writable",
                      verb, path, dir);
    if (lstat(path, &st) != 0) {
        int e = errno;
        if (e == ENOENT)
            return FS_OK;
        return refuse(FS_BAD_NAME, e, err, "cannot %s '%s': %s", verb, path, err_errno(e));
    }
    if (S_ISLNK(st.st_mode)) {
        char to[4096];
        ssize_t k = readlink(path, to, sizeof to - 1);
        to[k > 0 ? k : 0] = 0;
        return refuse(FS_SYMLINK, ELOOP, err,
                      "cannot %s '%s': it is not a regular file but a symbolic link (to '%s')",
                      verb, path, to);
    }
    if (!S_ISREG(st.st_mode))
        return refuse(FS_NOT_REGULAR, EINVAL, err, "cannot %s '%s': it is not a regular file but %s",
                      verb, path, file_kind(&st));
    if (!(flags & FS_REPLACE))
        return refuse(FS_EXISTS, EEXIST, err, "cannot %s '%s': it exists", verb, path);
    if (flags & FS_FORCE)
        return FS_OK;
    int nowrite = (st.st_mode & 0222) == 0;
    if (nowrite || (access(path, W_OK) != 0 && errno == EACCES))
        return refuse(FS_READONLY, EACCES, err, "cannot %s '%s': it is %s (mode %04o)", verb, path,
                      nowrite ? "read-only" : "not writable for you",
                      (unsigned)(st.st_mode & 07777));
    if (st.st_nlink > 1)
        return refuse(FS_LINKED, EMLINK, err,
                      "cannot %s '%s': it has %lu hard links, which keep the old text when it "
                      "is replaced",
                      verb, path, (unsigned long)st.st_nlink);
    return FS_OK;
}

int fs_write_all(int fd, const char *p, size_t n)
{
    while (n > 0) {
        ssize_t w = write(fd, p, n);
        if (w < 0 && errno == EINTR)
            continue;
        if (w <= 0)
            return w < 0 ? errno : ENOSPC;
        p += w;
        n -= (size_t)w;
    }
    return 0;
}

int fs_read_stream(FILE *fp, size_t max, char **out, size_t *len)
{
    size_t cap = 8192, n = 0, r;
    char *buf = malloc(cap);
    *out = NULL;
    *len = 0;
    if (!buf)
        return ENOMEM;
    while ((r = fread(buf + n, 1, cap - n - 1, fp)) > 0) {
        n += r;
        if (n > max) {
            free(buf);
            return EFBIG;
        }
        if (n + 1 >= cap) {
            char *nb = realloc(buf, cap *= 2);
            if (!nb) {
                free(buf);
                return ENOMEM;
            }
            buf = nb;
        }
    }
    if (ferror(fp)) {
        free(buf);
        return EIO;
    }
    buf[n] = 0;
    *out = buf;
    *len = n;
    return 0;
}

int fs_temp_beside(const char *path, char *buf, size_t len)
{
    char d[4096], b[4096];
    if (strlen(path) >= sizeof d) {
        errno = ENAMETOOLONG;
        return -1;
    }
    snprintf(d, sizeof d, "%s", path);
    snprintf(b, sizeof b, "%s", path);
    /* "." + NAME + ".XXXXXX" within NAME_MAX: a long NAME is cut in the temporary name */
    const char *base = basename(b);
    int keep = (int)strnlen(base, NAME_MAX - 8);
    if ((size_t)snprintf(buf, len, "%s/.%.*s.XXXXXX", dirname(d), keep, base) >= len) {
        errno = ENAMETOOLONG;
        return -1;
    }
    int fd = mkstemp(buf);
    if (fd < 0)
        return -1;
    /* mkstemp makes 0600; a finished file gets the usual 0666 less the umask */
    mode_t um = umask(0);
    umask(um);
    fchmod(fd, 0666 & ~um);
    return fd;
}

int fs_replace(const char *path, const char *text, const char *verb, int keep_backup,
               char **err)
{
    struct stat st;
    if (fs_check_target(path, FS_REPLACE | FS_FORCE, verb, err))
        return -1; /* rules 1-3: the caller's policy has decided 4 and 5 */
    int exists = lstat(path, &st) == 0;
    char d[4096], tmp[4200];
    snprintf(d, sizeof d, "%s", path);
    const char *dir = dirname(d);
    if (exists && keep_backup) {
        char b[4096];
        snprintf(b, sizeof b, "%s", path);
        if (strlen(basename(b)) + 1 > NAME_MAX)
            return err_set(err,
                           "cannot %s '%s': the name of its backup (NAME~) would be longer "
                           "than %d bytes",
                           verb, path, NAME_MAX);
    }
    int fd = fs_temp_beside(path, tmp, sizeof tmp);
    if (fd < 0)
        return err_set(err, "cannot %s '%s': cannot create a temporary file in folder '%s': %s",
                       verb, path, dir, err_errno(errno));
    if (exists)
        fchmod(fd, st.st_mode & 07777); /* an existing file keeps its permissions */
    int e = fs_write_all(fd, text, strlen(text));
    if (e) {
        close(fd);
        unlink(tmp);
        return err_set(err, "cannot %s '%s': write error: %s", verb, path, err_errno(e));
    }
    if (fsync(fd) != 0 || close(fd) != 0) {
        e = errno;
        unlink(tmp);
        return err_set(err, "cannot %s '%s': %s", verb, path, err_errno(e));
    }
    if (exists && keep_backup) {
        /* keep the previous version as path~ (a hard link: the rename below stays atomic) */
        char bak[4200];
        snprintf(bak, sizeof bak, "%s~", path);
        struct stat bs;
        if (lstat(bak, &bs) == 0 && !S_ISREG(bs.st_mode)) {
            unlink(tmp);
            return err_set(err, "cannot %s '%s': backup '%s' is not a regular file", verb, path,
                           bak);
        }
        unlink(bak);
        if (link(path, bak) != 0) {
            e = errno;
            unlink(tmp);
            return err_set(err, "cannot %s '%s': cannot keep the backup '%s': %s", verb, path,
                           bak, err_errno(e));
        }
    }
    if (rename(tmp, path) != 0) {
        e = errno;
        unlink(tmp);
        return err_set(err, "cannot %s '%s': %s", verb, path, err_errno(e));
    }
    int dfd = open(dir, O_RDONLY | O_DIRECTORY);
    if (dfd >= 0) {
        fsync(dfd);
        close(dfd);
    }
    return 0;
}

/* Syncs the folder of path, so that a rename or link in it survives a crash. */
static void sync_folder_of(const char *path)
{
    char d[4096];
    snprintf(d, sizeof d, "%s", path);
    int dfd = open(dirname(d), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd >= 0) {
        fsync(dfd);
        close(dfd);
    }
}

int fs_write_new(const char *path, const char *text, const char *verb, char **err)
{
    if (fs_check_target(path, 0, verb, err))
        return -1; /* rules 1-3, and it exists (errno EEXIST) */
    char d[4096], tmp[4200];
    snprintf(d, sizeof d, "%s", path);
    int fd = fs_temp_beside(path, tmp, sizeof tmp);
    if (fd < 0) {
        int e = errno;
        err_set(err, "cannot %s '%s': cannot create a temporary file in folder '%s': %s", verb,
                path, dirname(d), err_errno(e));
        errno = e;
        return -1;
    }
    int e = fs_write_all(fd, text, strlen(text));
    if (e == 0 && fsync(fd) != 0)
        e = errno;
    if (close(fd) != 0 && e == 0)
        e = errno;
    /* link, unlike rename, never replaces: of two writers of one name, one gets EEXIST */
    if (e == 0 && link(tmp, path) != 0)
        e = errno;
    unlink(tmp);
    if (e) {
        if (e == EEXIST)
            err_set(err, "cannot %s '%s': it exists", verb, path);
        else
            err_set(err, "cannot %s '%s': %s", verb, path, err_errno(e));
        errno = e;
        return -1;
    }
    sync_folder_of(path);
    return 0;
}

int fs_lock_folder(const char *path, const char *verb, char **err)
{
    char d[4096];
    snprintf(d, sizeof d, "%s", path);
    const char *dir = dirname(d);
    /* a folder that cannot be opened to read (mode -wx: written, not listed) or locked (NFS
     * without its lock service, a file system without flock) is saved to unlocked, as
     * before the lock: the content check alone stands there; a missing folder is the
     * check's to report */
    int fd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0)
        return FS_NO_LOCK;
    /* 500 tries 10 ms apart: another save holds it for the time of its fsync */
    for (int i = 0; i < 500; i++) {
        if (flock(fd, LOCK_EX | LOCK_NB) == 0)
            return fd;
        if (errno != EWOULDBLOCK && errno != EINTR) {
            close(fd);
            return FS_NO_LOCK;
        }
        if (core_interrupt) { /* Ctrl-C, SIGTERM, SIGHUP: no 5 s wait for a holder */
            close(fd);
            return err_set(err, "cannot %s '%s': interrupted while waiting for the lock of "
                           "folder '%s'", verb, path, dir);
        }
        nanosleep(&(struct timespec){.tv_nsec = 10000000}, NULL);
    }
    close(fd);
    return err_set(err,
                   "cannot %s '%s': another splane process has held the lock of folder '%s' "
                   "for 5 s; try again",
                   verb, path, dir);
}

void fs_unlock_folder(int fd)
{
    if (fd >= 0)
        close(fd); /* releases the flock */
}

int fs_stage_open(struct fs_stage *st, const char *path, const char *verb, char **err)
{
    struct stat ps;
    st->path = path;
    st->tmp[0] = st->bak[0] = 0;
    st->fd = -1;
    st->existed = 0;
    if (fs_check_target(path, FS_REPLACE | FS_FORCE, verb, err))
        return -1; /* rules 1-3: the caller's policy has decided 4 and 5 */
    st->existed = lstat(path, &ps) == 0;
    st->fd = fs_temp_beside(path, st->tmp, sizeof st->tmp);
    if (st->fd < 0) {
        char d[4096];
        snprintf(d, sizeof d, "%s", path);
        st->tmp[0] = 0;
        return err_set(err, "cannot %s '%s': cannot create a temporary file in folder '%s': %s",
                       verb, path, dirname(d), err_errno(errno));
    }
    if (st->existed)
        fchmod(st->fd, ps.st_mode & 07777); /* a replaced file keeps its permissions */
    return 0;
}

void fs_stage_abort(struct fs_stage *st, int n)
{
    for (int k = 0; k < n; k++) {
        if (st[k].fd >= 0)
            close(st[k].fd);
        st[k].fd = -1;
        if (st[k].tmp[0])
            unlink(st[k].tmp);
        st[k].tmp[0] = 0;
    }
}

int fs_stage_commit(struct fs_stage *st, int n, const char *verb, char **err)
{
    int k, e = 0, bad = -1;
    /* 1. every text on disk under its temporary name */
    for (k = 0; k < n && !e; k++) {
        if (fsync(st[k].fd) != 0)
            e = errno;
        if (close(st[k].fd) != 0 && !e)
            e = errno;
        st[k].fd = -1;
        bad = k;
    }
    if (e) {
        fs_stage_abort(st, n);
        return err_set(err, "cannot %s '%s': write error: %s", verb, st[bad].path,
                       err_errno(e));
    }
    /* 2. the files to be replaced kept under a second name until all are in place */
    for (k = 0; k < n && !e; k++) {
        if (!st[k].existed)
            continue;
        snprintf(st[k].bak, sizeof st[k].bak, "%s~", st[k].tmp);
        if (link(st[k].path, st[k].bak) != 0) {
            e = errno;
            st[k].bak[0] = 0;
            if (e == ENOENT) { /* gone since it was opened: nothing to restore */
                st[k].existed = 0;
                e = 0;
            } else
                bad = k;
        }
    }
    /* 3. the renames; one that fails undoes those before it */
    for (k = 0; k < n && !e; k++)
        if (rename(st[k].tmp, st[k].path) != 0) {
            e = errno;
            bad = k;
            for (int j = 0; j < k; j++) {
                if (st[j].bak[0] && rename(st[j].bak, st[j].path) == 0)
                    st[j].bak[0] = 0; /* the old text back under its name */
                else if (!st[j].existed)
                    unlink(st[j].path);
            }
        } else
            st[k].tmp[0] = 0;
    for (k = 0; k < n; k++) {
        if (st[k].bak[0])
            unlink(st[k].bak);
        st[k].bak[0] = 0;
    }
    fs_stage_abort(st, n); /* the temporary files not renamed */
    if (e)
        return err_set(err, "cannot %s '%s': %s", verb, st[bad].path, err_errno(e));
    for (k = 0; k < n; k++)
        sync_folder_of(st[k].path);
    return 0;
}

int fs_create(const char *path, int replace, const char *verb, int *created, char **err)
{
    struct stat st;
    int e;
    *created = 0;
    if (fs_check_target(path, replace ? FS_REPLACE | FS_FORCE : 0, verb, err))
        return -1; /* errno set: EEXIST when it exists */
    int exists = lstat(path, &st) == 0;
    /* O_EXCL: a file (or symlink) made since the lstat is never truncated or followed;
     * O_NOFOLLOW and O_NONBLOCK: a symlink or FIFO swapped in is refused, not waited on */
    int flags = O_WRONLY | O_CREAT | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK;
    if (!exists)
        flags |= O_EXCL;
    int fd = open(path, flags, 0666);
    if (fd < 0) {
        e = errno;
        if (e == ELOOP)
            err_set(err, "cannot %s '%s': it is not a regular file but a symbolic link", verb,
                    path);
        else if (e == EEXIST)
            err_set(err, "cannot %s '%s': it exists", verb, path);
        else if (e == ENXIO || e == EISDIR)
            err_set(err, "cannot %s '%s': it is not a regular file", verb, path);
        else
            err_set(err, "cannot %s '%s': %s", verb, path, err_errno(e));
        errno = e;
        return -1;
    }
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        close(fd);
        err_set(err, "cannot %s '%s': it is not a regular file", verb, path);
        errno = EINVAL;
        return -1;
    }
    *created = !exists;
    int fl = fcntl(fd, F_GETFL);
    if ((exists && ftruncate(fd, 0) != 0) || fl < 0 || fcntl(fd, F_SETFL, fl & ~O_NONBLOCK) != 0) {
        e = errno;
        close(fd);
        if (*created)
            unlink(path);
        *created = 0;
        err_set(err, "cannot %s '%s': %s", verb, path, err_errno(e));
        errno = e;
        return -1;
    }
    return fd;
}

int fs_mkdirs(const char *path, char **err)
{
    char d[4096];
    size_t n = strlen(path);
    if (n == 0)
        return err_set(err, "cannot create folder '': the name is empty");
    if (n >= sizeof d)
        return err_set(err, "cannot create folder '%.60s...': name too long", path);
    memcpy(d, path, n + 1);
    /* each prefix ending before a '/', then the whole path */
    for (size_t i = 1; i <= n; i++) {
        if (d[i] != '/' && d[i] != 0)
            continue;
        if (d[i - 1] == '/')
            continue; /* "a//b", or a trailing '/' */
        char keep = d[i];
        d[i] = 0;
        struct stat st;
        if (mkdir(d, 0777) != 0) {
            int e = errno;
            if (stat(d, &st) == 0 && S_ISDIR(st.st_mode)) {
                d[i] = keep;
                continue;
            }
            if (e == EEXIST || e == ENOTDIR)
                return err_set(err, "cannot create folder '%s': '%s' exists and is not a folder",
                               path, d);
            return err_set(err, "cannot create folder '%s': cannot make '%s': %s", path, d,
                           err_errno(e));
        }
        d[i] = keep;
    }
    return 0;
}

const char *fs_tmpdir(void)
{
    const char *td = getenv("TMPDIR");
    if (!td || !*td || strlen(td) > 3000 || strchr(td, '\''))
        return "/tmp";
    for (const unsigned char *p = (const unsigned char *)td; *p; p++)
        if (*p < 0x20 || *p == 0x7f)
            return "/tmp";
    return td;
}
