#include "core/telemetry/Signals.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/common/JsonReader.h"
#include "core/common/Text.h"

namespace eurosim::telemetry {
namespace {

bool is_name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
}

bool valid_part(std::string_view s) { return !s.empty() && std::all_of(s.begin(), s.end(), is_name_char); }

std::optional<SignalRef> parse_one(std::string_view text, std::string& error) {
  const auto bad = [&](const std::string& why) {
    error = "signal \"" + printable(text, 80) + "\": " + why;
    return std::nullopt;
  };
  if (text.size() > kMaxSignalNameBytes) return bad("longer than " + std::to_string(kMaxSignalNameBytes) + " bytes");
  SignalRef r;
  const std::size_t dot = text.find('.');
  if (dot == std::string_view::npos) return bad("expected TOPIC.FIELD or TOPIC[ROBOT].FIELD");
  std::string_view head = text.substr(0, dot);
  r.field = std::string(text.substr(dot + 1));
  if (const std::size_t open = head.find('['); open != std::string_view::npos) {
    if (head.back() != ']') return bad("expected ] after the robot's name");
    r.robot = std::string(head.substr(open + 1, head.size() - open - 2));
    head = head.substr(0, open);
    if (!valid_part(r.robot)) return bad("the robot's name must be letters, digits, _ or -");
  }
  r.topic = std::string(head);
  if (!valid_part(r.topic)) return bad("the topic must be letters, digits, _ or -");
  std::size_t from = 0;
  while (from <= r.field.size()) {
    const std::size_t next = std::min(r.field.find('.', from), r.field.size());
    if (!valid_part(std::string_view(r.field).substr(from, next - from))) return bad("every field part must be letters, digits, _ or -");
    from = next + 1;
  }
  return r;
}

/// The numeric value at `path` (dot-separated keys) of `j`, if any.
std::optional<double> number_at(const Json& j, const std::string& path) {
  const Json* at = &j;
  std::size_t from = 0;
  while (from <= path.size()) {
    const std::size_t next = std::min(path.find('.', from), path.size());
    if (!at->is_object()) return std::nullopt;
    const auto it = at->find(path.substr(from, next - from));
    if (it == at->end()) return std::nullopt;
    at = &*it;
    from = next + 1;
  }
  if (at->is_boolean()) return at->get<bool>() ? 1.0 : 0.0;
  if (at->is_number()) {
    const double v = at->get<double>();
    if (std::isfinite(v)) return v;
  }
  return std::nullopt;
}

std::optional<Json> payload_object(const std::string& payload) {
  Json j;
  std::vector<JsonProblem> problems;
  if (payload.size() > kMaxPayloadBytes || !parse_json_document(payload, j, problems) || !j.is_object()) return std::nullopt;
  return j;
}

std::string robot_of(const Json& j) {
  const auto it = j.find("robot");
  return it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
}

std::optional<double> timestamp_of(const Frame& f) {
  char* end = nullptr;
  const double v = std::strtod(f.timestamp.c_str(), &end);
  if (f.timestamp.empty() || end == f.timestamp.c_str() || *end != '\0' || !std::isfinite(v)) return std::nullopt;
  return v;
}

void collect_leaves(const Json& j, const std::string& prefix, int depth, std::vector<std::string>& out) {
  if (depth > 4) return;
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (!valid_part(it.key())) continue;
    const std::string path = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it->is_object()) {
      collect_leaves(*it, path, depth + 1, out);
    } else if ((it->is_number() || it->is_boolean()) && it.key() != "v") {
      out.push_back(path);
    }
  }
}

std::string format_value(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

}  // namespace

std::string SignalRef::name() const { return topic + (robot.empty() ? "" : "[" + robot + "]") + "." + field; }

std::optional<std::vector<SignalRef>> parse_signal_list(std::string_view text, std::string& error) {
  std::vector<SignalRef> out;
  std::size_t from = 0;
  while (from <= text.size()) {
    const std::size_t next = std::min(text.find(',', from), text.size());
    const std::optional<SignalRef> r = parse_one(text.substr(from, next - from), error);
    if (!r) return std::nullopt;
    out.push_back(*r);
    if (out.size() > kMaxSignals) {
      error = "more than " + std::to_string(kMaxSignals) + " signals";
      return std::nullopt;
    }
    from = next + 1;
  }
  return out;
}

SignalExtractor::SignalExtractor(std::vector<SignalRef> refs, std::vector<std::string> derived_topics) {
  for (SignalRef& r : refs) {
    derived_.push_back(std::find(derived_topics.begin(), derived_topics.end(), r.topic) != derived_topics.end());
    if (r.field == "rate_hz" && !derived_.back()) rate_topics_.push_back(r.topic);
    series_.push_back({std::move(r), {}, {}});
  }
}

bool SignalExtractor::wants(std::string_view topic) const {
  for (std::size_t i = 0; i < series_.size(); ++i) {
    if (!derived_[i] && series_[i].ref.topic == topic) return true;
  }
  return false;
}

void SignalExtractor::add(const RecordedFrame& rf) {
  if (!wants(rf.frame.topic)) return;
  const std::optional<Json> j = payload_object(rf.frame.payload);
  if (!j) return;
  const std::string robot = robot_of(*j);
  // Receive times of the last second of this topic and robot (for rate_hz).
  std::deque<double>* window = nullptr;
  if (std::find(rate_topics_.begin(), rate_topics_.end(), rf.frame.topic) != rate_topics_.end()) {
    const auto key = std::make_pair(rf.frame.topic, robot);
    auto it = recent_.find(key);
    if (it == recent_.end() && recent_.size() < kMaxRateWindows) it = recent_.emplace(key, std::deque<double>{}).first;
    if (it != recent_.end()) {
      window = &it->second;
      window->push_back(rf.rx_s);
      while (!window->empty() && window->front() <= rf.rx_s - 1.0) window->pop_front();
    }
  }
  for (std::size_t i = 0; i < series_.size(); ++i) {
    SignalSeries& s = series_[i];
    if (derived_[i] || s.ref.topic != rf.frame.topic || (!s.ref.robot.empty() && s.ref.robot != robot)) continue;
    std::optional<double> v;
    if (s.ref.field == "latency_ms") {
      if (const std::optional<double> ts = timestamp_of(rf.frame)) v = (rf.rx_s - *ts) * 1000.0;
    } else if (s.ref.field == "rate_hz") {
      if (window != nullptr) v = static_cast<double>(window->size());
    } else {
      v = number_at(*j, s.ref.field);
    }
    if (v) append(i, rf.rx_s, *v);
  }
}

void SignalExtractor::append(std::size_t index, double t_s, double value) {
  series_[index].t_s.push_back(t_s);
  series_[index].value.push_back(value);
}

void SignalExtractor::drop_before(double t_s) {
  for (SignalSeries& s : series_) {
    std::size_t n = 0;
    while (n < s.t_s.size() && s.t_s[n] < t_s) ++n;
    if (n == 0) continue;
    s.t_s.erase(s.t_s.begin(), s.t_s.begin() + static_cast<std::ptrdiff_t>(n));
    s.value.erase(s.value.begin(), s.value.begin() + static_cast<std::ptrdiff_t>(n));
  }
}

std::vector<SignalSeries> extract_signals(const std::vector<RecordedFrame>& frames, const std::vector<SignalRef>& refs) {
  SignalExtractor x(refs);
  for (const RecordedFrame& rf : frames) x.add(rf);
  return x.take();
}

void SignalCatalog::add(const RecordedFrame& rf) {
  if (names_.size() >= limit_ || seen_.size() >= limit_ || !valid_part(rf.frame.topic)) return;
  const std::optional<Json> j = payload_object(rf.frame.payload);
  if (!j) return;
  const std::string robot = valid_part(robot_of(*j)) ? robot_of(*j) : std::string();
  if (!seen_.insert({rf.frame.topic, robot}).second) return;
  std::vector<std::string> leaves{"latency_ms", "rate_hz"};
  collect_leaves(*j, "", 0, leaves);
  for (const std::string& leaf : leaves) names_.insert(rf.frame.topic + (robot.empty() ? "" : "[" + robot + "]") + "." + leaf);
}

std::vector<std::string> SignalCatalog::names() const {
  std::vector<std::string> out(names_.begin(), names_.end());
  if (out.size() > limit_) out.resize(limit_);
  return out;
}

std::vector<std::string> available_signals(const std::vector<RecordedFrame>& frames, std::size_t limit) {
  SignalCatalog catalog(limit);
  for (const RecordedFrame& rf : frames) catalog.add(rf);
  return catalog.names();
}

std::string signals_csv(const std::vector<SignalSeries>& series) {
  std::string out = "t_s";
  for (const SignalSeries& s : series) out += "," + s.ref.name();
  out += "\n";
  // A merge of the series by time: one row per distinct time, each series' value at it (or empty).
  std::vector<std::size_t> next(series.size(), 0);
  for (;;) {
    double t = INFINITY;
    for (std::size_t i = 0; i < series.size(); ++i) {
      if (next[i] < series[i].t_s.size()) t = std::min(t, series[i].t_s[next[i]]);
    }
    if (!std::isfinite(t)) break;
    out += format_value(t);
    for (std::size_t i = 0; i < series.size(); ++i) {
      out += ",";
      if (next[i] < series[i].t_s.size() && series[i].t_s[next[i]] == t) out += format_value(series[i].value[next[i]++]);
    }
    out += "\n";
  }
  return out;
}

}  // namespace eurosim::telemetry
