/*
 * target_main.c - the test program's main() on every emulated target.
 * Runs the portable test suites in quick mode, prints the stack high-water
 * mark, and returns 0 iff every test passed (crt.c turns the return value
 * into the semihosting exit status, so it becomes QEMU's exit status).
 */
#include "rmk_test.h"
#include "semihost.h"

/* The harness's output hook. */
void rmk_test_write(const char *text)
{
    rmk_target_write0(text);
}

int main(void)
{
    int failed = rmk_tests_run(1);
    rmk_target_write0("stack high-water mark: ");
    rmk_target_putdec(rmk_target_stack_used());
    rmk_target_write0(" of ");
    rmk_target_putdec(rmk_target_stack_size());
    rmk_target_write0(" bytes\n");
    if (rmk_target_stack_overflowed()) {
        rmk_target_write0("STACK OVERFLOW: the reserved stack was exhausted\n");
        return 1;
    }
    return failed == 0 ? 0 : 1;
}
