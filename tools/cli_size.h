/* cli_size.h - the size-field commands of `rmk` (cli_size.c). */
#ifndef RMK_TOOL_CLI_SIZE_H
#define RMK_TOOL_CLI_SIZE_H

#include <stdio.h>

extern const char rmk_usage_gradlimit[];
int rmk_cmd_gradlimit(int argc, char **argv, const char *prog, FILE *out, FILE *err);
extern const char rmk_usage_sizefield[];
int rmk_cmd_sizefield(int argc, char **argv, const char *prog, FILE *out, FILE *err);

#endif
