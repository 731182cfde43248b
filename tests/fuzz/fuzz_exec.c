/* fuzz_exec.c - fuzz target: the command dispatcher cmd_exec_line on an in-memory session.
 * The input is a script, one command line per line; a first line "#json" selects JSON
 * output. Output goes to a memory sink. The process works in a temporary folder holding
 * copies of the shipped and test vehicles (load bizjet.veh), plots are dry runs and no
 * gnuplot can be found (PATH is a folder that does not exist), and an input with a word
 * that leaves the folder (an absolute path, '..', '-') is skipped, so nothing is written
 * outside it. After each input the folder is put back as it was.
 * Properties: no crash, no leak, no sanitizer report; the session's invariants hold. */
#include "config.h"

#include "fuzz.h"

#include "cmd/cmd.h"
#include "cmd/session.h"
#include "io/out.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#ifndef FUZZ_SRCDIR
#define FUZZ_SRCDIR "."
#endif

#define MAX_FILES 64

/* The temporary folder and the files it started with (restored after each input). */
static struct pristine {
    char name[256];   /* file name in dir */
    char *data;       /* its content */
    size_t len;       /* its length, bytes */
    struct stat st;   /* after it was written: size and mtime tell a change */
} files[MAX_FILES];
static int nfiles;

/* Writes files[k] into dir (the current folder) and records its stat. */
static void put_file(int k)
{
    FILE *f = fopen(files[k].name, "wb");
    if (!f || fwrite(files[k].data, 1, files[k].len, f) != files[k].len || fclose(f))
        abort();
    if (stat(files[k].name, &files[k].st))
        abort();
}

/* Copies every regular *.veh file of src/sub into the list. */
static void take_folder(const char *sub)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", FUZZ_SRCDIR, sub);
    DIR *d = opendir(path);
    if (!d)
        return;
    struct dirent *de;
    while ((de = readdir(d)) && nfiles < MAX_FILES) {
        size_t n = strlen(de->d_name);
        if (n < 5 || n >= sizeof files[0].name || strcmp(de->d_name + n - 4, ".veh"))
            continue;
        snprintf(path, sizeof path, "%s/%s/%s", FUZZ_SRCDIR, sub, de->d_name);
        FILE *f = fopen(path, "rb");
        if (!f)
            continue;
        struct pristine *p = &files[nfiles];
        p->data = malloc(1 << 20);
        if (!p->data)
            abort();
        p->len = fread(p->data, 1, 1 << 20, f);
        fclose(f);
        snprintf(p->name, sizeof p->name, "%s", de->d_name);
        nfiles++;
    }
    closedir(d);
}

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    fuzz_absolute_args(*argc, *argv);
    fuzz_workdir();
    take_folder("vehicles");
    take_folder("tests/data");
    take_folder("tests/data/bad");
    for (int k = 0; k < nfiles; k++)
        put_file(k);
    return 0;
}

/* Puts the folder back: files the input made are removed, changed ones rewritten. */
static void restore_dir(void)
{
    DIR *d = opendir(".");
    if (!d)
        abort();
    struct dirent *de;
    while ((de = readdir(d))) {
        if (!strcmp(de->d_name, ".") || !strcmp(de->d_name, ".."))
            continue;
        int k = 0;
        while (k < nfiles && strcmp(files[k].name, de->d_name))
            k++;
        if (k == nfiles)
            unlink(de->d_name); /* made by this input (save, record, plot) */
    }
    closedir(d);
    for (int k = 0; k < nfiles; k++) {
        struct stat st;
        if (stat(files[k].name, &st) || st.st_size != files[k].st.st_size ||
            st.st_mtim.tv_sec != files[k].st.st_mtim.tv_sec ||
            st.st_mtim.tv_nsec != files[k].st.st_mtim.tv_nsec || st.st_ino != files[k].st.st_ino)
            put_file(k);
    }
}

/* Whether every word of line stays inside the folder: no absolute path, no '..', no '-'
 * (stdin). Lines that do not split are fine (they fail before running anything). */
static int line_confined(const char *line)
{
    const char *p = line;
    while (p) {
        char *w[CMD_MAX_ARGS];
        const char *rest = NULL;
        char *err = NULL;
        int n = cmd_split(p, w, CMD_MAX_ARGS, &rest, &err);
        if (n < 0) {
            free(err);
            return 1;
        }
        int ok = 1;
        for (int i = 0; i < n; i++)
            if (w[i][0] == '/' || strstr(w[i], "..") || strcmp(w[i], "-") == 0)
                ok = 0;
        cmd_free_words(w, n);
        if (!ok)
            return 0;
        p = rest;
    }
    return 1;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = fuzz_text(data, size);
    for (char *line = text, *nl; line; line = nl ? nl + 1 : NULL) {
        nl = strchr(line, '\n');
        if (nl)
            *nl = 0;
        int ok = line_confined(line);
        if (nl)
            *nl = '\n';
        if (!ok) {
            free(text);
            return 0;
        }
    }
    struct session *s = session_new();
    if (!s)
        abort();
    s->plot_dryrun = 1;
    s->keep_going = 1;
    struct out_buffer ob = {0};
    struct out o;
    out_init_buffer(&o, &ob, strncmp(text, "#json", 5) == 0);
    int lineno = 0;
    for (char *line = text, *nl; line && !s->quit; line = nl ? nl + 1 : NULL) {
        nl = strchr(line, '\n');
        if (nl)
            *nl = 0;
        char where[32];
        snprintf(where, sizeof where, "fuzz:%d", ++lineno);
        int rc = cmd_exec_line(s, line, where, &o);
        FUZZ_CHECK(rc == 0 || rc == 1 || rc == 3, "a status other than 0, 1 or 3");
        FUZZ_CHECK(!s->veh == !s->orig && !s->veh == !s->base && !s->veh == !s->base_text &&
                       !s->veh == !s->save_path,
                   "vehicle, orig, base and its file not set together");
        FUZZ_CHECK(session_undo_count(s) >= 0 && session_redo_count(s) >= 0, "undo position outside the log");
        FUZZ_CHECK(s->source_depth == 0, "source depth not unwound");
    }
    session_free(s);
    out_buffer_free(&ob);
    restore_dir();
    free(text);
    return 0;
}
