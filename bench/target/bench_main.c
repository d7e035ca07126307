/*
 * bench_main.c - main() of the target benchmark ELF ($(BUILD)/<t>/bench.elf).
 *
 * Runs every benchmark listed in bench_list.h, which mk/bench.mk generates
 * from the files bench/target/bench_<name>_target.c (one line
 * BENCH(<name>) each, in name order): adding a benchmark is adding such a
 * file that defines void bench_<name>(void). Each benchmark prints its JSON
 * lines; a last line sums up. Returns 0 iff the counter passed its
 * self-check and no benchmark called bench_fail().
 */
#include "bench_target.h"
#include "semihost.h"

#define BENCH(name) void bench_##name(void);
#include "bench_list.h"
#undef BENCH

typedef struct bench_entry {
    const char *name;
    void (*run)(void);
} bench_entry;

static const bench_entry bench_table[] = {
#define BENCH(name) { #name, bench_##name },
#include "bench_list.h"
#undef BENCH
};

int main(void)
{
    unsigned i, n = (unsigned)(sizeof bench_table / sizeof bench_table[0]);
    int counter_ok = bench_counter_init() == 0;
    if (counter_ok) {
        for (i = 0u; i < n; i++) {
            bench_table[i].run();
        }
    }
    bench_json_begin("summary");
    bench_json_u32("benchmarks", counter_ok ? n : 0u);
    bench_json_u32("failures", bench_failures());
    bench_json_bool("exact", bench_counter_exact());
    bench_json_u32("stack_used_bytes", rmk_target_stack_used());
    bench_json_u32("stack_size_bytes", rmk_target_stack_size());
    bench_json_bool("stack_overflow", rmk_target_stack_overflowed());
    bench_json_end();
    return (bench_failures() == 0u && !rmk_target_stack_overflowed()) ? 0 : 1;
}
