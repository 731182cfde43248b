/* err.h - the engine's error values: an allocated printf-formatted message for the
 * caller, who frees it. Used by every layer above src/num. */
#ifndef SPLANE_BASE_ERR_H
#define SPLANE_BASE_ERR_H

#include <stdarg.h>

/* Sets *err (when err is not NULL) to an allocated message; returns -1. */
int err_set(char **err, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* The same with a va_list. */
int err_vset(char **err, const char *fmt, va_list ap) __attribute__((format(printf, 2, 0)));

/* strerror(e), but "out of memory" for ENOMEM (the words every allocation failure says). */
const char *err_errno(int e);

#endif
