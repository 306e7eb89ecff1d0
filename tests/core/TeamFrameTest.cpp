// Playing either colour (world/TeamFrame.h): mirror images of elements and zones, the map played as green,
// and the green match on the shipped map as the exact mirror image of the yellow one.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <regex>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tests/core/TestUtil.h"
#include "core/learn/PolicyFile.h"
#include "core/match/Match.h"
#include "core/match/MatchRecord.h"
#include "core/match/NavMeshNavigator.h"
#include "core/world/TeamFrame.h"

using namespace eurosim;

namespace {

const Map& field() { return test::eurobot2015(); }

Map green_field() {
  std::string error;
  std::optional<Map> m = play_as(field(), Team::Green, error);
  EXPECT_TRUE(m) << error;
  return m ? *m : Map{};
}

const learn::Policy& shipped_policy() {
  static const learn::Policy p = [] {
    learn::PolicyLoadResult r =
        learn::load_policy_file(std::string(EUROSIM_TEST_DATA_DIR) + "/../../assets/policies/default.json");
    EXPECT_TRUE(r.ok());
    return r.policy ? *r.policy : learn::Policy{};
  }();
  return p;
}

/// Every element and zone name of the shipped map to the name of its mirror image.
std::map<std::string, std::string> image_names(const Map& m) {
  std::map<std::string, std::string> out;
  const std::vector<int> e = element_mirrors(m);
  for (std::size_t i = 0; i < e.size(); ++i) out[m.elements[i].name] = m.elements[static_cast<std::size_t>(e[i])].name;
  const std::vector<int> z = zone_mirrors(m);
  for (std::size_t i = 0; i < z.size(); ++i) out[m.zones[i].name] = m.zones[static_cast<std::size_t>(z[i])].name;
  return out;
}

/// `text` with every element or zone name replaced by its image's.
std::string mirrored_names(const std::string& text, const std::map<std::string, std::string>& images) {
  static const std::regex name(R"([a-z_]+(\.[a-z0-9_]+)+)");
  std::string out;
  std::size_t last = 0;
  for (std::sregex_iterator it(text.begin(), text.end(), name), end; it != end; ++it) {
    out += text.substr(last, static_cast<std::size_t>(it->position()) - last);
    const auto found = images.find(it->str());
    out += found != images.end() ? found->second : it->str();
    last = static_cast<std::size_t>(it->position() + it->length());
  }
  return out + text.substr(last);
}

struct Played {
  std::vector<match::MatchEvent> events;
  int ours = 0;
  int theirs = 0;
  std::string record;
};

Played play(const Map& table, match::OpponentKind kind, std::uint64_t seed, bool with_record = true) {
  const OwnFrame frame = own_frame(table);
  match::MatchConfig c;
  c.opponent = kind;
  c.seed = seed;
  c.policy = {&shipped_policy().q, shipped_policy().features};
  match::NavMeshNavigatorFactory navigators;
  match::Match m(frame.map, c, std::ref(navigators));
  m.run();
  Played p;
  p.events = m.events();
  p.ours = m.score(frame.map.robots[0].team).total;
  p.theirs = m.score(opposite(frame.map.robots[0].team)).total;
  if (with_record) p.record = match::record_to_jsonl(m, {table.name, seed, to_string(kind), "test", to_string(table.robots[0].team), &frame});
  return p;
}

std::vector<nlohmann::json> lines(const std::string& jsonl) {
  std::vector<nlohmann::json> out;
  std::istringstream in(jsonl);
  for (std::string l; std::getline(in, l);) out.push_back(nlohmann::json::parse(l));
  return out;
}

}  // namespace

TEST(TeamFrame, EveryElementAndZoneOfTheShippedFieldHasItsMirrorImage) {
  const std::vector<int> e = element_mirrors(field());
  for (std::size_t i = 0; i < e.size(); ++i) {
    ASSERT_GE(e[i], 0) << field().elements[i].name;
    EXPECT_EQ(e[static_cast<std::size_t>(e[i])], static_cast<int>(i));  // pairs
  }
  const auto names = image_names(field());
  EXPECT_EQ(names.at("stand.yellow.6"), "stand.green.6");
  EXPECT_EQ(names.at("popcorn_machine.1"), "popcorn_machine.4");
  EXPECT_EQ(names.at("cup.3"), "cup.3");  // on the axis: its own image
  EXPECT_EQ(names.at("start.yellow"), "start.green");
  EXPECT_EQ(names.at("cinema.yellow.back"), "cinema.green.back");
  EXPECT_EQ(names.at("building.common"), "building.common");
  EXPECT_TRUE(unmirrored_parts(field()).empty());
}

TEST(TeamFrame, AMapWithMovedElementsListsThoseWithoutAnImage) {
  // The untuned field variant moves stands and cups on both sides alike: still symmetric.
  EXPECT_TRUE(unmirrored_parts(test::load_valid(test::data_dir() + "/field_variant.json")).empty());
  Map one = field();
  one.elements[0].position_mm.x += 40.0;  // stand.yellow.1 moved: it and stand.green.1 lose their images
  std::get<Rect>(one.zones[one.zones.size() - 1].shapes[0]).max.y += 10.0;  // one walkway longer
  EXPECT_EQ(unmirrored_parts(one),
            (std::vector<std::string>{"element stand.yellow.1", "element stand.green.1",
                                      "zone " + one.zones[one.zones.size() - 3].name,
                                      "zone " + one.zones[one.zones.size() - 1].name}));
}

TEST(TeamFrame, PlayingGreenSwapsTheRobotsSidesAndTheCarpetsTheyHold) {
  const Map g = green_field();
  EXPECT_EQ(g.robots[0].team, Team::Green);
  EXPECT_EQ(g.robots[0].start.position_mm.x, 3000.0 - field().robots[0].start.position_mm.x);
  EXPECT_NEAR(g.robots[0].start.theta_rad, M_PI, 1e-12);
  EXPECT_EQ(g.opponent->team, Team::Yellow);
  EXPECT_EQ(g.opponent->start.position_mm.x, 3000.0 - field().opponent->start.position_mm.x);
  for (const Element& e : g.elements) {
    if (e.type != ElementType::Carpet) continue;
    EXPECT_EQ(e.held_by, e.team == Team::Green ? "main" : "opponent") << e.name;
  }
  // Yellow stays the map itself; a held element without an image cannot change hands.
  std::string error;
  EXPECT_EQ(serialize_map(*play_as(field(), Team::Yellow, error)), serialize_map(field()));
  Map broken = field();
  broken.elements[broken.find_element("carpet.yellow.1").index].position_mm.x = 600.0;
  EXPECT_FALSE(play_as(broken, Team::Green, error));
  EXPECT_NE(error.find("element carpet.yellow.1 (held by main) has no mirror image"), std::string::npos) << error;
}

TEST(TeamFrame, TheGreenEnginesMapIsTheYellowMapUnderTheImagesNames) {
  const OwnFrame f = own_frame(green_field());
  ASSERT_TRUE(f.mirrored);
  const auto names = image_names(field());
  ASSERT_EQ(f.map.elements.size(), field().elements.size());
  for (std::size_t i = 0; i < f.map.elements.size(); ++i) {
    const Element& a = field().elements[i];
    const Element& b = f.map.elements[i];
    EXPECT_EQ(b.name, names.at(a.name));
    EXPECT_EQ(b.position_mm, a.position_mm) << b.name;
    EXPECT_EQ(b.team, a.team) << b.name;
    EXPECT_EQ(b.held_by, a.held_by) << b.name;
  }
  for (std::size_t i = 0; i < f.map.zones.size(); ++i) {
    EXPECT_EQ(f.map.zones[i].name, names.at(field().zones[i].name));
    EXPECT_EQ(f.map.zones[i].team, field().zones[i].team);
  }
  EXPECT_EQ(f.map.robots[0].start.position_mm, field().robots[0].start.position_mm);
  EXPECT_EQ(f.map.robots[0].team, Team::Yellow);
  EXPECT_FALSE(own_frame(field()).mirrored);
}

// Seeds per opponent behaviour; the records (slow to read back) are compared on the first few.
#ifndef EUROSIM_MIRROR_SEEDS
#define EUROSIM_MIRROR_SEEDS 20
#endif
#ifndef EUROSIM_MIRROR_RECORD_SEEDS
#define EUROSIM_MIRROR_RECORD_SEEDS 3
#endif

TEST(TeamFrame, TheGreenMatchIsTheMirrorImageOfTheYellowMatchForEveryOpponent) {
  const Map patrol = [] {
    Map p = field();
    p.opponent->behaviour = OpponentBehaviour::Patrol;
    return p;
  }();
  const auto names = image_names(field());
  std::string error;
  const Map green_patrol = *play_as(patrol, Team::Green, error);
  for (match::OpponentKind kind : {match::OpponentKind::Static, match::OpponentKind::Patrol,
                                   match::OpponentKind::RandomWalk, match::OpponentKind::Rival}) {
    const Map& yellow_map = kind == match::OpponentKind::Patrol ? patrol : field();
    const Map green_map = kind == match::OpponentKind::Patrol ? green_patrol : green_field();
    int stops = 0;
    for (std::uint64_t seed = 1; seed <= EUROSIM_MIRROR_SEEDS; ++seed) {
      // The records are compared on the first seeds: reading one back costs more than playing the match.
      const bool records = seed <= EUROSIM_MIRROR_RECORD_SEEDS;
      const Played y = play(yellow_map, kind, seed, records);
      const Played g = play(green_map, kind, seed, records);
      const std::string at = std::string(match::to_string(kind)) + " seed " + std::to_string(seed);
      EXPECT_EQ(g.ours, y.ours) << at;
      EXPECT_EQ(g.theirs, y.theirs) << at;
      ASSERT_EQ(g.events.size(), y.events.size()) << at;
      for (std::size_t i = 0; i < y.events.size(); ++i) {
        EXPECT_EQ(g.events[i].t, y.events[i].t) << at;
        EXPECT_EQ(g.events[i].kind, y.events[i].kind) << at;
        EXPECT_EQ(g.events[i].detail, mirrored_names(y.events[i].detail, names)) << at;
        stops += y.events[i].kind == "emergency_stop";
      }
      // The records in table coordinates: every pose mirrored, the rear sensors swapped, the same scores.
      if (!records) continue;
      const auto ly = lines(y.record), lg = lines(g.record);
      ASSERT_EQ(lg.size(), ly.size()) << at;
      EXPECT_EQ(ly[0]["team"], "yellow");
      EXPECT_EQ(lg[0]["team"], "green");
      for (std::size_t i = 1; i < ly.size(); ++i) {
        const nlohmann::json &a = ly[i]["payload"], &b = lg[i]["payload"];
        ASSERT_EQ(lg[i]["topic"], ly[i]["topic"]) << at;
        const std::string topic = ly[i]["topic"];
        if (topic == "pose") {
          EXPECT_EQ(b["x_mm"].get<double>(), 3000.0 - a["x_mm"].get<double>()) << at << " t " << ly[i]["t"];
          EXPECT_EQ(b["y_mm"], a["y_mm"]);
          EXPECT_EQ(b["theta_rad"].get<double>(), mirror_heading(a["theta_rad"].get<double>()));
        } else if (topic == "sensors") {
          EXPECT_EQ(b["rear_left_mm"], a["rear_right_mm"]);
          EXPECT_EQ(b["front_mm"], a["front_mm"]);
        } else if (topic == "match") {
          EXPECT_EQ(b["score"], a["score"]);
          EXPECT_EQ(b["team"], "green");
        }
      }
    }
    if (kind == match::OpponentKind::RandomWalk) {
      EXPECT_GT(stops, 0);  // the random opponent did get in the way
    }
  }
}

TEST(TeamFrame, GoldenHashesOfBothColours) {
  const Played y = play(field(), match::OpponentKind::Rival, 7);
  const Played g = play(green_field(), match::OpponentKind::Rival, 7);
  // pinned: any change of the engine, the planner, the policy or the mirror shows here
  // (re-pinned when records gained the element and score topics, and our robot's plan; without them, the
  // hashes pinned before)
  EXPECT_EQ(match::record_hash(y.record), "db907c2e02d9690b") << match::record_hash(y.record);
  EXPECT_EQ(match::record_hash(g.record), "8c29703c4a1c0c59") << match::record_hash(g.record);
  EXPECT_EQ(match::record_hash(test::without_topics(y.record, {"plan"})), "0ac9a83a6e77c573");
  EXPECT_EQ(match::record_hash(test::without_topics(g.record, {"plan"})), "5d673ef9e255b8c7");
  EXPECT_EQ(match::record_hash(test::without_topics(y.record, {"element", "score", "plan"})), "c14c10c06c48e04c");
  EXPECT_EQ(match::record_hash(test::without_topics(g.record, {"element", "score", "plan"})), "7a9dd449c8168506");
  EXPECT_EQ(y.ours, g.ours);
}

namespace {

/// Drives that remember what they were told and report a fixed pose.
class RecordingMotors final : public match::Motors {
 public:
  bool drive(const std::vector<Vec2>& waypoints) override {
    driven = waypoints;
    return true;
  }
  bool stop() override { return true; }
  bool poll(Pose& pose, bool& moving) override {
    pose = reported;
    moving = false;
    return true;
  }
  const std::string& error() const override { return error_; }
  std::vector<Vec2> driven;
  Pose reported{{2600.0, 700.0}, 0.25};

 private:
  std::string error_;
};

}  // namespace

TEST(TeamFrame, AGreenEnginesDrivesAreCommandedAndReadInTableCoordinates) {
  auto table = std::make_shared<RecordingMotors>();
  match::MirroredMotors motors(table, Mirror{3000.0});
  ASSERT_TRUE(motors.drive({{400.0, 700.0}, {1000.0, 1500.0}}));
  EXPECT_EQ(table->driven, (std::vector<Vec2>{{2600.0, 700.0}, {2000.0, 1500.0}}));
  Pose engine;
  bool moving = true;
  ASSERT_TRUE(motors.poll(engine, moving));
  EXPECT_EQ(engine.position_mm, (Vec2{400.0, 700.0}));
  EXPECT_DOUBLE_EQ(engine.theta_rad, M_PI - 0.25);
}
