/* plotrun.h - a plot builder (src/plot) run through the session's gnuplot: into a file, as a
 * text plot without one, or written as gnuplot's script under plot.dryrun. What every plot
 * command shares; it knows nothing of what a plot shows. */
#ifndef SPLANE_CMD_PLOTRUN_H
#define SPLANE_CMD_PLOTRUN_H

#include "cmd/cmd.h"

struct strbuf;
struct plot_out;

/* Builds a script for po into sb: 0 and the number of values left out (not plottable) in
 * *left_out, or -1 with *err allocated. */
typedef int (*plotrun_build_fn)(struct strbuf *sb, const struct plot_out *po, void *arg,
                                long *left_out, char **err);

/* Renders the script build(arg) into FILE (the output folder's, cmd_outpath; .png, .svg or
 * .pdf) through a temporary file beside it, or as a text plot (gnuplot's dumb terminal,
 * the terminal's size) without one, or writes it as FILE.gp under plot.dryrun. The result
 * c->result: "wrote FILE" (JSON: kind, file; script in a dry run) or the text (JSON: kind,
 * text), and a note of the values left out, counted as noun ("root"); the caller adds its
 * own keys. 0, or -1 with c->err and no file changed or left behind. */
int plotrun_render(struct cmd_ctx *c, const char *kind, const char *noun, const char *file,
                   plotrun_build_fn build, void *arg);

#endif
