/*
 * rmk_cli.h - the rmk command line, callable in-process (tests).
 */
#ifndef RMK_CLI_H
#define RMK_CLI_H

#include <stdio.h>

/* Runs `rmk argv[1] ...`: normal output on out, messages on err.
 * Returns the exit status: 0 success, 1 I/O, format or mesh error,
 * 2 usage error. */
int rmk_cli(int argc, char **argv, FILE *out, FILE *err);

/* `rmk move` (cli_move.c): the moving-mesh demos. */
extern const char rmk_usage_move[];
int rmk_cmd_move(int argc, char **argv, const char *prog, FILE *out, FILE *err);

#endif /* RMK_CLI_H */
