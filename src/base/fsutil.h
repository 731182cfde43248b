/* fsutil.h - file plumbing shared by the writers of vehicle files, journals, plot scripts
 * and gnuplot's temporary files: whole writes, whole reads, atomic replacement, the
 * temporary folder. No terminal, no printing. */
#ifndef SPLANE_BASE_FSUTIL_H
#define SPLANE_BASE_FSUTIL_H

#include <stddef.h>
#include <stdio.h>

/* The rules every file splane writes (save, record, plots and their scripts, the recovery
 * file) is checked by, in this order (doc/commands.md "Files splane writes"):
 *  1. the name: not empty, under 4096 bytes, not ending in '/';
 *  2. its folder exists, is a folder, and is writable;
 *  3. an existing path must be a regular file: never a symbolic link (refused, not
 *     followed), a folder, a named pipe, a socket or a device;
 *  4. an existing file is replaced only with FS_REPLACE (else FS_EXISTS, errno EEXIST);
 *  5. and unless FS_FORCE, not when it is read-only or not writable for the user, nor when
 *     it has other hard links (they would keep the old text: files are replaced by rename).
 * Errors are written "cannot VERB 'path': REASON". */
enum fs_target_flag {
    FS_REPLACE = 1, /* an existing regular file may be replaced */
    FS_FORCE = 2    /* even a read-only one, or one with other hard links */
};

/* Why fs_check_target refused a path (0: it did not). */
enum fs_target_refusal {
    FS_OK = 0,
    FS_BAD_NAME,    /* rule 1 */
    FS_BAD_FOLDER,  /* rule 2 */
    FS_SYMLINK,     /* rule 3, a symbolic link */
    FS_NOT_REGULAR, /* rule 3, anything else but a regular file */
    FS_EXISTS,      /* rule 4 */
    FS_READONLY,    /* rule 5, permissions */
    FS_LINKED       /* rule 5, hard links */
};

/* Checks path against the rules above (flags: enum fs_target_flag). Returns FS_OK, or the
 * refusal with *err allocated ("cannot VERB 'path': ...") and errno set (EEXIST for
 * FS_EXISTS). Touches nothing. */
int fs_check_target(const char *path, int flags, const char *verb, char **err);

/* Writes all n bytes at p to fd, retrying after signals. Returns 0, or an errno value
 * (ENOSPC when the system wrote nothing without saying why). */
int fs_write_all(int fd, const char *p, size_t n);

/* Reads the rest of fp into an allocated NUL-terminated buffer (*out, length *len). Returns
 * 0, or EFBIG when it holds more than max bytes, ENOMEM, or EIO on a read error; *out is
 * then NULL. */
int fs_read_stream(FILE *fp, size_t max, char **out, size_t *len);

/* A new empty temporary file ".NAME.XXXXXX" beside path (name in buf; NAME cut so that the
 * name fits NAME_MAX), mode 0666 less the umask: the open descriptor, or -1 with errno. */
int fs_temp_beside(const char *path, char *buf, size_t len);

/* Replaces path by text atomically: a temporary file in the same folder, fsync, rename, the
 * folder synced; an existing file keeps its permissions and, with keep_backup, stays as
 * path~ (refused when that name would not fit NAME_MAX). Checks rules 1-3 of
 * fs_check_target itself (the caller has checked 4 and 5 by its own policy). Messages
 * read "cannot VERB 'path': ..." (verb: "save to", "write"). Returns 0, or -1 with *err
 * and path untouched. */
int fs_replace(const char *path, const char *text, const char *verb, int keep_backup,
               char **err);

/* Writes text to path as a new file, never replacing one: a temporary file in the same
 * folder, fsync, then a hard link under path, which fails when path exists (even when it
 * came a moment ago from another process: two writers never both succeed), and the folder
 * synced. Checks rules 1-3 of fs_check_target and refuses an existing path (FS_EXISTS,
 * errno EEXIST, "cannot VERB 'path': it exists"). Returns 0, or -1 with *err and errno;
 * nothing is left behind on failure. */
int fs_write_new(const char *path, const char *text, const char *verb, char **err);

/* An advisory lock (flock) on the folder of path, for a check of the file followed by its
 * replacement that must be one step against other splane processes doing the same (save):
 * waits up to 5 s for another holder. Returns the descriptor that holds it (give it to
 * fs_unlock_folder); FS_NO_LOCK when the folder cannot be opened (missing, or writable but
 * not readable) or does not take a flock (NFS without its lock service), so that the
 * caller goes on without the lock; or -1 with *err ("cannot VERB 'path': ...") when
 * another process held it for 5 s. A lock dies with its process (no stale lock). */
#define FS_NO_LOCK (-2)
int fs_lock_folder(const char *path, const char *verb, char **err);

/* Releases the lock of fs_lock_folder (fd < 0: nothing). */
void fs_unlock_folder(int fd);

/* A set of files written under temporary names and then put in place together (a
 * multi-file export): fs_stage_open each, write through .fd (fs_write_all), then
 * fs_stage_commit all, or fs_stage_abort all. */
struct fs_stage {
    const char *path; /* the file to make or replace (the caller's string) */
    char tmp[4200];   /* the temporary file beside it ("" when none) */
    char bak[4208];   /* during a commit: the replaced file's old text, linked ("" when none) */
    int fd;           /* open on tmp, or -1 */
    int existed;      /* path was a regular file when the stage was opened */
};

/* Opens a stage of path: rules 1-3 of fs_check_target (the caller decides 4 and 5), then a
 * temporary file ".NAME.XXXXXX" beside path, with path's permissions when it exists.
 * Returns 0, or -1 with *err ("cannot VERB 'path': ...") and st->fd -1, st->tmp "". */
int fs_stage_open(struct fs_stage *st, const char *path, const char *verb, char **err);

/* Puts n opened stages in place, all or none: each temporary file synced and closed, then
 * each renamed over its path (a replaced file kept under a hard link until all are in
 * place); when anything fails, every path is as before (new ones removed, replaced ones
 * restored) and no temporary file is left. Returns 0, or -1 with *err. Either way the
 * stages are finished (no descriptor open). */
int fs_stage_commit(struct fs_stage *st, int n, const char *verb, char **err);

/* Gives up n stages: descriptors closed, temporary files removed (those not opened, with
 * fd -1 and tmp "", are skipped). */
void fs_stage_abort(struct fs_stage *st, int n);

/* Opens path to write a file from its start (a journal), close-on-exec. Checked by
 * fs_check_target (FS_REPLACE | FS_FORCE with replace, else none): without replace the
 * file must not exist (created exclusively: nothing is truncated, no symlink followed);
 * with replace an existing regular file is emptied. Either way a symlink, a folder, a
 * device or a FIFO is refused (never opened for writing, so nothing blocks). *created says
 * whether the file is new (the caller removes it when it gives up). Messages read "cannot
 * VERB 'path': ...", "it exists" (errno EEXIST) when it exists and replace is 0. Returns
 * the descriptor, or -1 with *err and errno. */
int fs_create(const char *path, int replace, const char *verb, int *created, char **err);

/* Makes the folder path and any missing parents (mkdir -p: mode 0777 less the umask); an
 * existing folder is fine. Messages read "cannot create folder 'path': ...", naming the
 * part that is not a folder or could not be made. Returns 0, or -1 with *err. */
int fs_mkdirs(const char *path, char **err);

/* The folder for private temporary files: $TMPDIR when set to a usable path (no quotes or
 * control characters, since gnuplot scripts name these files), else /tmp. */
const char *fs_tmpdir(void);

#endif
