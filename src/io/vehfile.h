/* vehfile.h - vehicle files: INI text (through inih) into a struct vehicle, all or nothing.
 * Knows the file format and its messages; no terminal, no printing. */
#ifndef SPLANE_IO_VEHFILE_H
#define SPLANE_IO_VEHFILE_H

#include <stdint.h>
#include <stdio.h>

#include "core/vehicle.h"

/* Error of a load: where ("FILE:LINE", or "FILE" when no line applies) and what. */
struct vehfile_error {
    char *where; /* allocated */
    char *msg;   /* allocated */
};

void vehfile_error_clear(struct vehfile_error *e);

#define VEHFILE_MAX_BYTES (16 * 1024 * 1024)
#define VEHFILE_MAX_LINE 4000 /* longest line, characters without "\n" or "\r\n" */

/* What is known of a vehicle file as it was loaded or saved, to tell later whether another
 * program changed it: the content hash decides, size and time describe the change. */
struct vehfile_ident {
    int known;                   /* 0: nothing recorded */
    int saved;                   /* recorded by a save (1) or a load (0) */
    long long size;              /* bytes */
    long long mtime_s, mtime_ns; /* modification time, s and ns since the epoch */
    unsigned long long dev, ino; /* the file's device and inode */
    uint64_t hash;               /* vehfile_hash of its content */
};

/* FNV-1a 64-bit hash of n bytes at p (Fowler, Noll, Vo; offset basis 14695981039346656037,
 * prime 1099511628211). */
uint64_t vehfile_hash(const char *p, size_t n);

/* Loads the vehicle file at path. On success returns 0 and a new vehicle in *out (caller
 * frees), the file's text in *text (allocated, caller frees) when text is not NULL ('save'
 * keeps the original layout), and the identity of the bytes read in *id (from the
 * descriptor they were read from) when id is not NULL; on failure returns -1, fills *e
 * (caller clears) and allocates nothing else. */
int vehfile_load_ident(const char *path, struct vehicle **out, char **text,
                       struct vehfile_ident *id, struct vehfile_error *e);

/* The identity of the file at path now (read whole, at most VEHFILE_MAX_BYTES). Returns 0,
 * or an errno value (ENOENT when it is gone, EFBIG when too large). */
int vehfile_ident_of(const char *path, struct vehfile_ident *id);

/* As vehfile_load_ident, for text already in memory; name is used in messages and as the
 * path. */
int vehfile_parse(const char *text, const char *name, struct vehicle **out,
                  struct vehfile_error *e);

/* Valid state names of a [statespace.NAME] section, space-separated. */
extern const char vehfile_state_names[];

#endif
