/* host_main.c - runs the portable tests on the host. */
#include <stdio.h>
#include <string.h>
#include "rmk_test.h"

void rmk_test_write(const char *text)
{
    fputs(text, stdout);
}

int main(int argc, char **argv)
{
    int quick = (argc > 1 && strcmp(argv[1], "--quick") == 0) ? 1 : 0;
    int failed = rmk_tests_run(quick);
    fflush(stdout);
    return failed == 0 ? 0 : 1;
}
