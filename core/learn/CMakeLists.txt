# libsvm (Debian libsvm-dev: libsvm/svm.h, -lsvm), only included by svm.cpp.
find_library(LIBSVM_LIB svm REQUIRED)
hribench_module(learn DEPS hribench_core_util PRIVATE_DEPS ${LIBSVM_LIB})
# Benchmark program (not a test): online vs batch OISVM vs libsvm on DOGMA's demo problem.
add_executable(oisvm_bench oisvm_bench.cpp)
target_link_libraries(oisvm_bench PRIVATE hribench_core_learn)
hribench_target_options(oisvm_bench)
# Its outputs do not depend on the thread count (tiny draw, no libsvm or batch timing).
add_test(NAME oisvm_bench_determinism
         COMMAND bash -c "set -e; d=$(mktemp -d); for t in 1 2; do $<TARGET_FILE:oisvm_bench> --n 600 --chi2-frames 150 --no-libsvm --no-batch --threads $t --out $d/t$t > /dev/null; done; for f in summary curve eta_sweep chi2_9class; do cmp $d/t1/oisvm_$f.csv $d/t2/oisvm_$f.csv; done; rm -rf $d")
