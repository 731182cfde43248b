/* err.c - error messages as values (see err.h). */
#include "config.h"

#include "base/err.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* A message buffer allocated ahead (ERR_RESERVE bytes): when a message cannot be
 * allocated it goes into this one, handed to the caller like any other (free() it), and
 * the next message allocates a new reserve. So that an allocation failure still has its
 * message, and no caller needs to tell a static message from an allocated one. */
#define ERR_RESERVE 1024
static char *reserve;

int err_vset(char **err, const char *fmt, va_list ap)
{
    if (err) {
        char buf[ERR_RESERVE];
        vsnprintf(buf, sizeof buf, fmt, ap);
        if (!reserve)
            reserve = malloc(ERR_RESERVE);
        *err = strdup(buf);
        if (!*err && reserve) {
            /* out of memory: the message in the reserve (it fits: both ERR_RESERVE) */
            memcpy(reserve, buf, strlen(buf) + 1);
            *err = reserve;
            reserve = NULL;
        }
    }
    return -1;
}

int err_set(char **err, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    err_vset(err, fmt, ap);
    va_end(ap);
    return -1;
}

const char *err_errno(int e)
{
    return e == ENOMEM ? "out of memory" : strerror(e);
}
