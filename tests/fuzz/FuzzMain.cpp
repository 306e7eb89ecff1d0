// libFuzzer entry point of one target, chosen at compile time by EUROSIM_FUZZ_TARGET (its index in
// eurosim::fuzz::targets()). A broken property aborts with the target's explanation.
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "tests/fuzz/FuzzTargets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const eurosim::fuzz::Target& t = eurosim::fuzz::targets().at(EUROSIM_FUZZ_TARGET);
  const std::string failure = t.check({reinterpret_cast<const char*>(data), size});
  if (!failure.empty()) {
    std::fprintf(stderr, "fuzz target %s: %s\n", t.name, failure.c_str());
    std::abort();
  }
  return 0;
}
