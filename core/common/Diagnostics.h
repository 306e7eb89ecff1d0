#pragma once
/// Problems found at an input boundary (files, sockets, command lines), reported with where and what.
#include <string>
#include <vector>

#include "core/common/Text.h"

namespace eurosim {

/// One problem in an input: `where` is a JSON path such as `elements[3].x_mm`, a byte offset such as
/// `byte 112`, or empty for the input as a whole; `what` says what was expected and what was found.
struct Diagnostic {
  std::string where;
  std::string what;
};

/// Every problem of one input, in the order found. Validation never stops at the first problem, so a user
/// fixes a file in one round. The first kMaxKept problems are kept (a hostile input could otherwise make
/// millions); size() counts them all, and format() ends with a line saying how many were left out.
class Diagnostics {
 public:
  static constexpr std::size_t kMaxKept = 1000;

  void add(std::string where, std::string what) {
    ++count_;
    if (items_.size() < kMaxKept) items_.push_back({std::move(where), std::move(what)});
  }
  /// True once kMaxKept problems are kept: callers may skip building further messages.
  bool full() const { return items_.size() >= kMaxKept; }
  bool empty() const { return count_ == 0; }
  std::size_t size() const { return count_; }
  const std::vector<Diagnostic>& items() const { return items_; }

  /// Lines of the form `SOURCE: WHERE: WHAT` (the source is a file name or a channel name), each made
  /// printable (Text.h: control characters and bytes that are not UTF-8 escaped, long parts cut).
  std::vector<std::string> format(const std::string& source) const {
    std::vector<std::string> out;
    out.reserve(items_.size() + 1);
    const std::string src = printable(source, 512);
    for (const Diagnostic& d : items_) {
      const std::string what = printable(d.what, 1024);
      out.push_back(d.where.empty() ? src + ": " + what : src + ": " + printable(d.where, 256) + ": " + what);
    }
    if (count_ > items_.size()) {
      out.push_back(src + ": ... and " + std::to_string(count_ - items_.size()) + " more problems (the first " +
                    std::to_string(kMaxKept) + " are shown)");
    }
    return out;
  }

 private:
  std::vector<Diagnostic> items_;
  std::size_t count_ = 0;
};

}  // namespace eurosim
