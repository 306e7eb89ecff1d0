#pragma once
/// Problems found at an input boundary (files, sockets, command lines), reported with where and what.
#include <string>
#include <vector>

namespace eurosim {

/// One problem in an input: `where` is a JSON path such as `elements[3].x_mm`, a byte offset such as
/// `byte 112`, or empty for the input as a whole; `what` says what was expected and what was found.
struct Diagnostic {
  std::string where;
  std::string what;
};

/// Every problem of one input, in the order found. Validation never stops at the first problem, so a user
/// fixes a file in one round.
class Diagnostics {
 public:
  void add(std::string where, std::string what) { items_.push_back({std::move(where), std::move(what)}); }
  bool empty() const { return items_.empty(); }
  std::size_t size() const { return items_.size(); }
  const std::vector<Diagnostic>& items() const { return items_; }

  /// Lines of the form `SOURCE: WHERE: WHAT` (the source is a file name or a channel name).
  std::vector<std::string> format(const std::string& source) const {
    std::vector<std::string> out;
    out.reserve(items_.size());
    for (const Diagnostic& d : items_) {
      out.push_back(d.where.empty() ? source + ": " + d.what : source + ": " + d.where + ": " + d.what);
    }
    return out;
  }

 private:
  std::vector<Diagnostic> items_;
};

}  // namespace eurosim
