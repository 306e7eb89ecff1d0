// The pieces of the input policy (docs/formats.md) one by one: printable text, the problem cap, the JSON
// parser's rules, file reading by type and size, writing through links with the mode kept, left-over
// temporary files. The hostile-input suite (tests/hostile) runs them against whole hostile inputs.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/common/AtomicFile.h"
#include "core/common/JsonReader.h"
#include "core/common/Text.h"

using namespace eurosim;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
  fs::path dir = fs::temp_directory_path() / ("eurosim_policy_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

}  // namespace

TEST(Printable, KeepsUtf8AndEscapesControlsAndBadBytes) {
  EXPECT_EQ(printable("h\xc3\xa9llo \xe2\x82\xac"), "h\xc3\xa9llo \xe2\x82\xac");
  EXPECT_EQ(printable("a\xff" "b"), "a\\xffb");
  EXPECT_EQ(printable(std::string("a\0b", 3)), "a\\x00b");
  EXPECT_EQ(printable("\x1b[31mred"), "\\x1b[31mred");
  EXPECT_EQ(printable("\x7f"), "\\x7f");
  EXPECT_EQ(printable("\xc2\x85"), "\\xc2\\x85");      // C1 control NEL
  EXPECT_EQ(printable("\xed\xa0\x80"), "\\xed\\xa0\\x80");  // a surrogate is not UTF-8
  EXPECT_EQ(printable("\xe2\x82"), "\\xe2\\x82");      // cut short
}

TEST(Printable, CutsBetweenCharactersAndIsIdempotent) {
  EXPECT_EQ(printable(std::string(20, 'x'), 10), "xxxxxxx...");
  EXPECT_EQ(printable(std::string(10, 'x'), 10), std::string(10, 'x'));  // fits exactly: not cut
  const std::string euros = "\xe2\x82\xac\xe2\x82\xac\xe2\x82\xac\xe2\x82\xac";  // 4 x 3 bytes
  EXPECT_EQ(printable(euros, 10), "\xe2\x82\xac\xe2\x82\xac...");
  for (const std::string& s : {std::string("\xff\xfe\x01 abc \xe2\x82\xac", 12), std::string(3000, '\x80'), euros}) {
    for (std::size_t n : {8u, 16u, 1024u}) {
      const std::string once = printable(s, n);
      EXPECT_LE(once.size(), n);
      EXPECT_TRUE(is_valid_utf8(once));
      EXPECT_FALSE(has_control_character(once));
      EXPECT_EQ(printable(once, n), once);
    }
  }
}

TEST(Diagnostics, KeepsTheFirstThousandAndCountsTheRest) {
  Diagnostics d;
  for (int i = 0; i < 2500; ++i) d.add("elements[" + std::to_string(i) + "]", "bad");
  EXPECT_EQ(d.size(), 2500u);
  EXPECT_EQ(d.items().size(), Diagnostics::kMaxKept);
  EXPECT_TRUE(d.full());
  const auto lines = d.format("m.json");
  ASSERT_EQ(lines.size(), Diagnostics::kMaxKept + 1);
  EXPECT_EQ(lines.front(), "m.json: elements[0]: bad");
  EXPECT_EQ(lines.back(), "m.json: ... and 1500 more problems (the first 1000 are shown)");
  Diagnostics raw;
  raw.add("a\xff", std::string("b\0", 2));
  EXPECT_EQ(raw.format("f\x1b").front(), "f\\x1b: a\\xff: b\\x00");
}

TEST(JsonDocument, RulesOfEveryReader) {
  const auto first = [](const std::string& text) {
    Diagnostics d;
    EXPECT_FALSE(parse_json_strict(text, d)) << text;
    return d.empty() ? std::string() : d.format("f").front();
  };
  EXPECT_EQ(first("\xEF\xBB\xBF{}"), "f: byte 0: invalid JSON: starts with a UTF-8 byte order mark (BOM); expected UTF-8 "
                                     "without one");
  EXPECT_EQ(first(std::string("{}\0{}", 5)), "f: byte 2: invalid JSON: a NUL byte (JSON text holds none)");
  EXPECT_EQ(first(R"({"a":{"b":1,"b":2},"c":[{"d":0,"d":1}]})"), "f: a.b: duplicate key (each key may appear once per object)");
  EXPECT_EQ(first("[1, 1e400]"), "f: byte 4: invalid JSON: number overflow parsing '1e400'");
  EXPECT_EQ(first("{\"a\":\"\xff\"}"),
            "f: byte 6: invalid JSON: parse error at line 1, column 7: syntax error while parsing value - invalid string: "
            "ill-formed UTF-8 byte; last read: '\"\\xff'");
  // Every repeated key, by path, also inside arrays.
  Diagnostics d;
  parse_json_strict(R"({"a":{"b":1,"b":2},"c":[{"d":0},{"d":0,"d":1}]})", d);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d.items()[1].where, "c[1].d");
  // The order of an ordered_json document is the text's.
  nlohmann::ordered_json o;
  std::vector<JsonProblem> problems;
  ASSERT_TRUE(parse_json_document(std::string_view(R"({"z":1,"a":2,"m":{"y":1,"b":2}})"), o, problems));
  EXPECT_EQ(o.dump(), R"({"z":1,"a":2,"m":{"y":1,"b":2}})");
  // The document of a failed parse is empty, never half built.
  Json j = Json::array({1, 2});
  EXPECT_FALSE(parse_json_document(std::string_view(R"([1,2,{"a":1,"a":2}])"), j, problems));
  EXPECT_TRUE(j.is_null());
}

TEST(ReadWholeFile, RegularFilesOnlyAndAtMostTheCap) {
  const fs::path dir = fresh_dir("read");
  std::string text, why;
  EXPECT_FALSE(read_whole_file(dir.string(), text, why));
  EXPECT_EQ(why, "is a directory (expected a file)");
  EXPECT_FALSE(read_whole_file("/dev/null", text, why));
  EXPECT_EQ(why, "is a device (only regular files are read)");
  const std::string fifo = (dir / "fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_FALSE(read_whole_file(fifo, text, why));  // returns at once: no writer needed
  EXPECT_EQ(why, "is a FIFO (only regular files are read)");
  const std::string file = (dir / "ten").string();
  std::ofstream(file) << "0123456789";
  EXPECT_TRUE(read_whole_file(file, text, why, 10));
  EXPECT_EQ(text, "0123456789");
  EXPECT_FALSE(read_whole_file(file, text, why, 9));
  EXPECT_EQ(why, "file of 10 bytes is over the limit of 9 bytes for this kind of file");
  fs::remove_all(dir);
}

TEST(WriteFileAtomically, KeepsTheModeAndWritesThroughLinks) {
  const fs::path dir = fresh_dir("write");
  const std::string real = (dir / "real.json").string();
  ASSERT_TRUE(write_file_atomically(real, "one").ok);
  struct stat st {};
  ASSERT_EQ(::stat(real.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0644u);  // a new file
  ASSERT_EQ(::chmod(real.c_str(), 0600), 0);
  const std::string link = (dir / "link.json").string();
  const std::string link2 = (dir / "link2.json").string();
  fs::create_symlink("real.json", link);  // relative, as `ln -s` makes them
  fs::create_symlink(link, link2);        // a link to a link
  ASSERT_TRUE(write_file_atomically(link2, "two").ok);
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_TRUE(fs::is_symlink(link2));
  std::string text, why;
  ASSERT_TRUE(read_whole_file(real, text, why));
  EXPECT_EQ(text, "two");
  ASSERT_EQ(::stat(real.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0600u);
  EXPECT_TRUE(leftover_temporary_files(dir.string()).empty());
  fs::remove_all(dir);
}

TEST(WriteFileAtomically, LeftoverTemporaryFilesAreFoundByTheirPattern) {
  const fs::path dir = fresh_dir("leftover");
  for (const char* name : {"a.json.tmp-Ab12Cd", "b.json.tmp-XXXXXX", "c.json", "d.json.tmp-short", "e.tmp-Ab12Cd.json"})
    std::ofstream(dir / name) << "x";
  fs::create_directory(dir / "f.json.tmp-Ab12Cd");  // a folder is not a temporary file
  const std::vector<std::string> left = leftover_temporary_files(dir.string());
  ASSERT_EQ(left.size(), 2u);
  EXPECT_EQ(fs::path(left[0]).filename(), "a.json.tmp-Ab12Cd");
  EXPECT_EQ(fs::path(left[1]).filename(), "b.json.tmp-XXXXXX");
  EXPECT_TRUE(leftover_temporary_files((dir / "missing").string()).empty());
  fs::remove_all(dir);
}
