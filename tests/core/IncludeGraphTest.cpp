// The layering of the source tree, checked on the files themselves: every quoted include is a path from the
// repository root, core includes no library above it (workbench, render, net, plot, app), no library
// includes one above it, the engine and the GUI's model include no SDL, ImGui, OpenGL or ZeroMQ, and core's
// modules form no include cycle. The checker runs on this tree and on small trees made to break each rule.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

/// The libraries in layer order, and which ones each may include (itself included).
const std::map<std::string, std::set<std::string>>& allowed() {
  static const std::map<std::string, std::set<std::string>> m{
      {"core", {"core"}},
      {"workbench", {"core", "workbench"}},
      {"plot", {"core", "plot"}},
      {"net", {"core", "net"}},
      {"render", {"core", "workbench", "render"}},
      {"app", {"core", "workbench", "plot", "net", "render", "app"}},
  };
  return m;
}

/// System headers of the window and the network: below render and net, nobody includes them.
bool is_window_or_network_header(const std::string& h) {
  static const std::regex re(R"(^(imgui|backends/|SDL|GL/|zmq|cppzmq))");
  return std::regex_search(h, re);
}

struct Include {
  std::string file;  ///< path from the root
  int line = 0;
  std::string target;
  bool quoted = true;
};

std::vector<Include> includes_under(const fs::path& root, const std::vector<std::string>& dirs) {
  static const std::regex re(R"(^\s*#\s*include\s*([<"])([^">]+)[">])");
  std::vector<Include> out;
  for (const std::string& d : dirs) {
    if (!fs::exists(root / d)) continue;
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(root / d)) {
      const std::string ext = e.path().extension().string();
      if (!e.is_regular_file() || (ext != ".h" && ext != ".cpp")) continue;
      std::ifstream in(e.path());
      std::string text;
      int n = 0;
      while (std::getline(in, text)) {
        ++n;
        std::smatch m;
        if (std::regex_search(text, m, re)) {
          out.push_back({fs::relative(e.path(), root).generic_string(), n, m[2].str(), m[1].str() == "\""});
        }
      }
    }
  }
  std::sort(out.begin(), out.end(), [](const Include& a, const Include& b) {
    return a.file != b.file ? a.file < b.file : a.line < b.line;
  });
  return out;
}

std::string first_part(const std::string& path) { return path.substr(0, path.find('/')); }

/// Every rule broken under `root`, one line each: FILE:LINE: what.
std::vector<std::string> layering_problems(const fs::path& root) {
  std::vector<std::string> problems;
  const std::vector<Include> all = includes_under(root, {"core", "workbench", "plot", "net", "render", "app", "tests", "bench"});
  std::map<std::string, std::set<std::string>> module_graph;  // core/X -> core/Y
  for (const Include& inc : all) {
    const std::string where = inc.file + ":" + std::to_string(inc.line) + ": ";
    const std::string from = first_part(inc.file);
    if (!inc.quoted) {
      if ((from == "core" || from == "workbench") && is_window_or_network_header(inc.target)) {
        problems.push_back(where + from + " includes <" + inc.target + ">: the window and the network stay in render and net");
      }
      continue;
    }
    if (!fs::is_regular_file(root / inc.target)) {
      problems.push_back(where + "\"" + inc.target + "\" is not a path from the repository root");
      continue;
    }
    const std::string to = first_part(inc.target);
    const auto rule = allowed().find(from);
    if (rule != allowed().end() && rule->second.count(to) == 0) {
      problems.push_back(where + from + " includes " + inc.target + " (a library above it or beside it)");
    }
    if (from == "core" && to == "core") {
      const std::string a = inc.file.substr(0, inc.file.find('/', 5));
      const std::string b = inc.target.substr(0, inc.target.find('/', 5));
      if (a != b && a.find('.') == std::string::npos && b.find('.') == std::string::npos) module_graph[a].insert(b);
    }
  }
  // Core's modules (core/world, core/grid, ...): a depth-first search for a cycle.
  std::map<std::string, int> colour;  // 0 new, 1 on the path, 2 done
  std::vector<std::string> path;
  std::function<void(const std::string&)> visit = [&](const std::string& m) {
    colour[m] = 1;
    path.push_back(m);
    for (const std::string& next : module_graph[m]) {
      if (colour[next] == 1) {
        std::string cycle;
        for (auto it = std::find(path.begin(), path.end(), next); it != path.end(); ++it) cycle += *it + " -> ";
        problems.push_back("include cycle between core's modules: " + cycle + next);
      } else if (colour[next] == 0) {
        visit(next);
      }
    }
    path.pop_back();
    colour[m] = 2;
  };
  std::vector<std::string> modules;
  for (const auto& [m, _] : module_graph) modules.push_back(m);
  for (const std::string& m : modules) {
    if (colour[m] == 0) visit(m);
  }
  return problems;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

/// A scratch tree of files: path -> contents.
fs::path make_tree(const std::string& name, const std::map<std::string, std::string>& files) {
  const fs::path root = fs::path(::testing::TempDir()) / ("include_graph_" + name);
  fs::remove_all(root);
  for (const auto& [path, text] : files) {
    fs::create_directories((root / path).parent_path());
    std::ofstream(root / path) << text;
  }
  return root;
}

}  // namespace

TEST(IncludeGraph, TheSourceTreeKeepsItsLayers) {
  const std::vector<std::string> problems = layering_problems(EUROSIM_SOURCE_DIR);
  EXPECT_TRUE(problems.empty()) << joined(problems);
  // The walk found the tree (a wrong root would pass vacuously).
  EXPECT_GT(includes_under(EUROSIM_SOURCE_DIR, {"core"}).size(), 500u);
}

TEST(IncludeGraph, EachBrokenRuleIsReportedWithFileAndLine) {
  const fs::path root = make_tree("broken", {
      {"core/world/Map.h", "#pragma once\n#include \"core/grid/Grid.h\"\n"},
      {"core/grid/Grid.h", "#pragma once\n#include \"core/world/Map.h\"\n#include \"workbench/Model.h\"\n"},
      {"workbench/Model.h", "#pragma once\n#include <imgui.h>\n#include \"render/Window.h\"\n"},
      {"render/Window.h", "#pragma once\n#include \"Local.h\"\n"},
      {"render/Local.h", "#pragma once\n"},
      {"net/Socket.h", "#pragma once\n#include \"workbench/Model.h\"\n"},
  });
  const std::string p = joined(layering_problems(root));
  EXPECT_NE(p.find("core/grid/Grid.h:3: core includes workbench/Model.h"), std::string::npos) << p;
  EXPECT_NE(p.find("workbench/Model.h:2: workbench includes <imgui.h>"), std::string::npos) << p;
  EXPECT_NE(p.find("workbench/Model.h:3: workbench includes render/Window.h"), std::string::npos) << p;
  EXPECT_NE(p.find("render/Window.h:2: \"Local.h\" is not a path from the repository root"), std::string::npos) << p;
  EXPECT_NE(p.find("net/Socket.h:2: net includes workbench/Model.h"), std::string::npos) << p;
  EXPECT_NE(p.find("include cycle between core's modules: core/grid -> core/world -> core/grid"), std::string::npos) << p;
  const fs::path clean = make_tree("clean", {
      {"core/world/Map.h", "#pragma once\n#include <vector>\n"},
      {"core/grid/Grid.h", "#pragma once\n#include \"core/world/Map.h\"\n"},
      {"render/Window.h", "#pragma once\n#include <imgui.h>\n#include \"core/grid/Grid.h\"\n"},
  });
  EXPECT_TRUE(layering_problems(clean).empty()) << joined(layering_problems(clean));
}
