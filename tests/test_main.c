/*
 * test_main.c - the list of suites; the same on the host and every target.
 */
#include "rmk_test.h"
#include "rmk_config.h"

void suite_arena(rmk_test *t);
void suite_sqrt(rmk_test *t);
void suite_mesh2_import(rmk_test *t);
void suite_mesh2_check(rmk_test *t);
void suite_quality(rmk_test *t);
void suite_predicates(rmk_test *t);
void suite_size_geom(rmk_test *t);
void suite_gradlimit(rmk_test *t);
void suite_elem(rmk_test *t);
void suite_size_error(rmk_test *t);
void suite_ops(rmk_test *t);
void suite_ops_random(rmk_test *t);
void suite_geom(rmk_test *t);
void suite_bsdf(rmk_test *t);
void suite_density(rmk_test *t);
void suite_smooth(rmk_test *t);
void suite_remesh(rmk_test *t);
void suite_faults(rmk_test *t);
void suite_bad_inputs(rmk_test *t);
void suite_bounds(rmk_test *t);
void suite_move(rmk_test *t);
void suite_bgmesh(rmk_test *t);

int rmk_tests_run(int quick)
{
    rmk_test t;
    t.passed = 0u;
    t.failed = 0u;
    t.checks = 0u;
    t.test_failures = 0u;
    t.test_name = NULL;
    t.quick = quick;
    rmk_test_write("rmk tests: real=" RMK_REAL_NAME ", index=");
    rmk_test_putu((uint64_t)RMK_INDEX_BITS);
    rmk_test_write(" bits\n");
    suite_arena(&t);
    suite_sqrt(&t);
    suite_mesh2_import(&t);
    suite_mesh2_check(&t);
    suite_quality(&t);
    suite_predicates(&t);
    suite_size_geom(&t);
    suite_gradlimit(&t);
    suite_elem(&t);
    suite_size_error(&t);
    suite_ops(&t);
    suite_ops_random(&t);
    suite_geom(&t);
    suite_bsdf(&t);
    suite_density(&t);
    suite_smooth(&t);
    suite_remesh(&t);
    suite_faults(&t);
    suite_bad_inputs(&t);
    suite_bounds(&t);
    suite_move(&t);
    suite_bgmesh(&t);
    rmk_test_write("checks: ");
    rmk_test_putu(t.checks);
    rmk_test_write("\n");
    rmk_test_putu(t.passed);
    rmk_test_write(" passed, ");
    rmk_test_putu(t.failed);
    rmk_test_write(" failed\n");
    return (int)t.failed;
}
