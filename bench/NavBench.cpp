// NavMesh benchmarks: being written.
#include <benchmark/benchmark.h>
