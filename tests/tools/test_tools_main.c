/*
 * test_tools_main.c - host tests of the mesh formats and the rmk command
 * line. Run from the repository root (data files are found relative to
 * it; temporary files go to build/tmp/).
 */
#include "rmk_test.h"

#include <stdio.h>

void suite_tools_formats(rmk_test *t);
void suite_tools_cli(rmk_test *t);
void suite_tools_elementdata(rmk_test *t);
void suite_tools_cli_size(rmk_test *t);
void suite_tools_svg(rmk_test *t);
void suite_tools_move(rmk_test *t);
void suite_tools_fmt(rmk_test *t);

void rmk_test_write(const char *text)
{
    fputs(text, stdout);
}

int main(void)
{
    rmk_test t = {0u, 0u, 0u, 0u, NULL, 0};
    suite_tools_formats(&t);
    suite_tools_cli(&t);
    suite_tools_elementdata(&t);
    suite_tools_cli_size(&t);
    suite_tools_svg(&t);
    suite_tools_move(&t);
    suite_tools_fmt(&t);
    rmk_test_putu(t.passed);
    rmk_test_write(" passed, ");
    rmk_test_putu(t.failed);
    rmk_test_write(" failed\n");
    fflush(stdout);
    return t.failed == 0u ? 0 : 1;
}
