#pragma once
/// A value read from a file, or the reason it could not be: every loader at the boundary returns one.
#include <optional>
#include <string>

namespace eurosim {

/// `value`, or `error`: one line per problem, each `FILE: WHERE: WHAT`.
template <class T>
struct Loaded {
  std::optional<T> value;
  std::string error;
  bool ok() const { return value.has_value(); }
};

}  // namespace eurosim
