#pragma once
// Counts the heap memory the hostile-input tests' process allocates (this executable replaces the global
// operator new and delete): a deterministic measure of a loader's memory, peak and traffic, per case.
#include <cstddef>

namespace eurosim::test {

struct HeapUse {
  std::size_t peak_bytes = 0;       ///< most bytes live at once since the scope began, above its start
  std::size_t allocated_bytes = 0;  ///< every byte allocated since the scope began (freed or not)
};

/// Measures the heap between its construction and use(): HeapScope s; run(); s.use().peak_bytes.
class HeapScope {
 public:
  HeapScope();
  HeapUse use() const;

 private:
  std::size_t live_at_start_;
  std::size_t allocated_at_start_;
};

}  // namespace eurosim::test
