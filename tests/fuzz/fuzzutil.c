/* fuzzutil.c - helpers shared by the fuzz targets (fuzz.h); no knowledge of any target. */
#include "config.h"

#include "fuzz.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

char *fuzz_text(const uint8_t *data, size_t size)
{
    char *t = malloc(size + 1);
    if (!t)
        abort();
    if (size)
        memcpy(t, data, size);
    t[size] = 0;
    return t;
}

void fuzz_fail(const char *file, int line, const char *what)
{
    fprintf(stderr, "%s:%d: fuzz property broken: %s\n", file, line, what);
    abort();
}

void fuzz_absolute_args(int argc, char **argv)
{
    char cwd[4096];
    if (!getcwd(cwd, sizeof cwd))
        abort();
    /* not argv[0]: libFuzzer refuses to run when it was changed ("argv[0] has been
     * modified in LLVMFuzzerInitialize"); run the target by an absolute path for -jobs */
    for (int i = 1; i < argc; i++) {
        if (argv[i][0] == '-' || argv[i][0] == '/')
            continue;
        char *a = malloc(strlen(cwd) + strlen(argv[i]) + 2);
        if (!a)
            abort();
        sprintf(a, "%s/%s", cwd, argv[i]);
        argv[i] = a; /* kept for the life of the process */
    }
}

static char workdir[4096];

/* Removes workdir's files, then workdir (at exit). */
static void remove_workdir(void)
{
    if (chdir(workdir) == 0) {
        DIR *d = opendir(".");
        struct dirent *de;
        while (d && (de = readdir(d)))
            if (strcmp(de->d_name, ".") && strcmp(de->d_name, ".."))
                unlink(de->d_name);
        if (d)
            closedir(d);
    }
    if (chdir("/") == 0)
        rmdir(workdir);
}

const char *fuzz_workdir(void)
{
    const char *tmp = getenv("TMPDIR");
    snprintf(workdir, sizeof workdir, "%s/splane-fuzz.XXXXXX", tmp && *tmp ? tmp : "/tmp");
    if (!mkdtemp(workdir) || chdir(workdir))
        abort();
    atexit(remove_workdir);
    setenv("PATH", "/nonexistent-splane-fuzz", 1); /* no gnuplot to start */
    setenv("TMPDIR", workdir, 1);
    setenv("HOME", workdir, 1);
    return workdir;
}
