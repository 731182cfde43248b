/* vehwrite.h - writing vehicle files: the loaded file's text with changed values put back
 * in place (keys, spacing and comments kept), new keys added to their sections (the file is
 * replaced by fs_replace, base/fsutil.h). No terminal, no printing. */
#ifndef SPLANE_IO_VEHWRITE_H
#define SPLANE_IO_VEHWRITE_H

#include <stddef.h>

#include "core/vehicle.h"
#include "io/vehfile.h"

/* The text of base_text (parsed as base) with every parameter of v that differs from base
 * rewritten on its line, removed, or added to its section. Returns an allocated text, or
 * NULL with *err. The result reloads to v's values (the caller checks). */
char *vehwrite_text(const char *base_text, const struct vehicle *base, const struct vehicle *v,
                    char **err);

/* Whether 'save' may replace path, before anything is written: the rules of every file
 * splane writes (base/fsutil.h, fs_check_target), then save's own. Refused always: no name, a name ending in '/', a folder, a symbolic link,
 * another non-regular file, a missing folder or a path through a file. Refused unless
 * force: a read-only file, a file with other hard links, the loaded file (loaded_path, or
 * the file *loaded describes) changed or gone since *loaded was recorded, any other existing
 * file. Returns 0, or -1 with *err ("cannot save to 'path': ..."). */
int vehwrite_check_target(const char *path, const char *loaded_path,
                          const struct vehfile_ident *loaded, int force, char **err);

/* Recovery files (the unsaved edits of a session that ended without its user's say). */
#define VEHWRITE_RECOVER_MAX 99 /* FILE.splane-recover, then .2 ... .99 */

/* The places of the recovery file of the vehicle file at path, in the order they are tried:
 * FILE.splane-recover beside it, NAME.splane-recover in the current folder (when path
 * names another folder), then STATE/NAME.splane-recover (STATE: $XDG_STATE_HOME/splane,
 * else ~/.local/state/splane; none without either). Fills base[0..2], each allocated or
 * NULL (a place that does not apply, or out of memory); the caller frees them. */
void vehwrite_recover_bases(const char *path, char *base[3]);

/* The name of the k-th recovery file of base (k = 1: base itself, else "base.k"):
 * allocated, or NULL. */
char *vehwrite_recover_name(const char *base, int k);

/* The recovery files of the vehicle file at path that exist (regular files, in the first
 * two places of vehwrite_recover_bases: the state folder's are named by the file's name
 * alone, which other folders' files share), joined by ", ", the first
 * VEHWRITE_RECOVER_SHOWN of them named and the rest counted (", and 95 more"): allocated,
 * or NULL when there are none (or out of memory); *n their count. */
#define VEHWRITE_RECOVER_SHOWN 4
char *vehwrite_recover_found(const char *path, int *n);

/* The shortest decimal text of x that reads back as x exactly. */
void vehwrite_number(char *buf, size_t len, double x);

#endif
