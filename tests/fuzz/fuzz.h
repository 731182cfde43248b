/* fuzz.h - what every fuzz target defines (libFuzzer's entry points) and the helpers they
 * share. A target builds two ways: with clang -fsanitize=fuzzer (configure --enable-fuzzing)
 * libFuzzer supplies main(); otherwise replay.c does, running the target over the files
 * named on its command line (make check replays tests/fuzz/regress/ that way). */
#ifndef SPLANE_TESTS_FUZZ_H
#define SPLANE_TESTS_FUZZ_H

#include <stddef.h>
#include <stdint.h>

/* Runs the target on one input; returns 0 (libFuzzer's convention). A broken property
 * aborts, so that libFuzzer and the replay driver both report it. */
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* Once before the first input (libFuzzer calls it when defined; replay.c always does). */
int LLVMFuzzerInitialize(int *argc, char ***argv);

/* A NUL-terminated copy of the input (aborts when out of memory); caller frees. */
char *fuzz_text(const uint8_t *data, size_t size);

/* Makes the relative paths of the command line (corpus folders, files) absolute, for a
 * target that works in a folder of its own: libFuzzer reads them after
 * LLVMFuzzerInitialize. argv[0] stays (libFuzzer forbids changing it): a target run with
 * -jobs or -fork is named by an absolute path. Options (-dict=PATH ...) must name absolute
 * paths. */
void fuzz_absolute_args(int argc, char **argv);

/* Makes a temporary folder (under $TMPDIR, else /tmp) and works in it: the current folder,
 * $TMPDIR and $HOME name it, $PATH finds no gnuplot. The folder and the files in it are
 * removed at exit. Returns its path; aborts when it cannot be made. */
const char *fuzz_workdir(void);

/* Aborts with a message on stderr when cond is false: a broken property of the target. */
#define FUZZ_CHECK(cond, what)                                                               \
    do {                                                                                     \
        if (!(cond))                                                                         \
            fuzz_fail(__FILE__, __LINE__, what);                                             \
    } while (0)
void fuzz_fail(const char *file, int line, const char *what) __attribute__((noreturn));

#endif
