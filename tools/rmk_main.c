/*
 * rmk_main.c - the host tool `rmk`.
 */
#include "rmk_cli.h"

int main(int argc, char **argv)
{
    return rmk_cli(argc, argv, stdout, stderr);
}
