// Live mode and replay without sockets: a fake frame source, recordings written and replayed exactly, match
// records replayed at the poses the match had, the ghost's prediction, and the model's commands.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <deque>

#include "tests/cli/CliRun.h"
#include "tests/core/TestUtil.h"
#include "tests/workbench/ReplayCompare.h"
#include "core/match/MatchRecord.h"
#include "core/match/NavMeshNavigator.h"
#include "core/motion/MotionModel.h"
#include "core/world/TeamFrame.h"
#include "workbench/LiveView.h"
#include "workbench/WorkbenchModel.h"

using namespace eurosim;
using namespace eurosim::workbench;

namespace {

const Map& field() { return test::eurobot2015(); }

/// Frames handed over by the test, as a network subscriber would.
class FakeSource final : public telemetry::FrameSource {
 public:
  explicit FakeSource(std::deque<telemetry::RecordedFrame>* feed) : feed_(feed) {}
  void poll(std::vector<telemetry::RecordedFrame>& out) override {
    while (!feed_->empty()) {
      out.push_back(feed_->front());
      feed_->pop_front();
    }
  }
  std::uint64_t dropped() const override { return dropped_; }
  std::string describe() const override { return "fake"; }
  std::uint64_t dropped_ = 0;

 private:
  std::deque<telemetry::RecordedFrame>* feed_;
};

telemetry::RecordedFrame pose_frame(double t, double x, double y, double theta = 0.0) {
  telemetry::PoseMsg m{"main", {{x, y}, theta}, true};
  return {t, telemetry::encode(m, t)};
}

std::string temp_file(const std::string& name) { return ::testing::TempDir() + "/" + name; }

/// A short rival match and its record, as `eurosim sim --record` writes it.
const std::pair<std::vector<match::TickRecord>, std::string>& match_record() {
  static const auto r = [] {
    match::NavMeshNavigatorFactory navigators;
    match::MatchConfig c;
    c.opponent = match::OpponentKind::Rival;
    match::Match m(field(), c, std::ref(navigators));
    m.run();
    return std::make_pair(m.record(), match::record_to_jsonl(m, {"eurobot2015", 1, "rival", "test"}));
  }();
  return r;
}

}  // namespace

TEST(LiveView, AppliesFramesCountsDropsAndRecordsWhatArrives) {
  std::deque<telemetry::RecordedFrame> feed;
  auto source = std::make_unique<FakeSource>(&feed);
  FakeSource* raw = source.get();
  LiveView live(field(), std::move(source));
  EXPECT_EQ(live.state().status(0.0), telemetry::LinkStatus::Disconnected);
  const std::string rec = temp_file("live_view_test.jsonl");
  ASSERT_TRUE(live.start_recording(rec, "2026-12-12T09:00:00Z"));
  for (int i = 0; i < 50; ++i) feed.push_back(pose_frame(10.0 + i * 0.02, 500.0 + i, 800.0));
  feed.push_back({11.0, {"pose", "{not json", "11.0"}});
  raw->dropped_ = 3;
  live.update(11.01);
  EXPECT_EQ(live.state().status(11.01), telemetry::LinkStatus::Connected);
  EXPECT_EQ(live.state().counters().valid, 50u);
  EXPECT_EQ(live.state().counters().invalid, 1u);
  EXPECT_EQ(live.state().counters().dropped, 3u);
  ASSERT_NE(live.state().robot("main"), nullptr);
  EXPECT_EQ(live.state().robot("main")->pose->pose.position_mm, (Vec2{549.0, 800.0}));
  EXPECT_EQ(live.status_line().rfind("connected  44 msg/s", 0), 0u) << live.status_line();
  live.update(20.0);
  EXPECT_EQ(live.state().status(20.0), telemetry::LinkStatus::Disconnected);  // 9 s without a message
  live.stop_recording();
  // The recording holds every received frame, the bad one too, exactly.
  const telemetry::RecordingContents back = telemetry::read_recording(rec);
  ASSERT_TRUE(back.ok) << back.error;
  ASSERT_EQ(back.frames.size(), 51u);
  EXPECT_EQ(back.frames.back().frame.payload, "{not json");
  EXPECT_EQ(back.frames[7].rx_s, 10.0 + 7 * 0.02);
  EXPECT_EQ(back.frames[7].frame.payload, pose_frame(10.0 + 7 * 0.02, 507.0, 800.0).frame.payload);
}

TEST(ReplaySession, AMatchRecordReplaysAtTheMatchsPosesBothWays) {
  const auto& [ticks, jsonl] = match_record();
  const telemetry::RecordingContents rec = telemetry::parse_recording(jsonl, "match.jsonl");
  ASSERT_TRUE(rec.ok) << rec.error;
  ReplaySession r(field(), rec);
  EXPECT_DOUBLE_EQ(r.start_s(), 0.0);
  EXPECT_DOUBLE_EQ(r.end_s(), 90.0);
  const auto expect_at = [&](std::size_t k) {
    r.seek(ticks[k].t);
    const telemetry::RobotView* main = r.state().robot(ticks[k].ours.name);
    const telemetry::RobotView* opp = r.state().robot(ticks[k].opponent.name);
    ASSERT_NE(main, nullptr);
    ASSERT_NE(opp, nullptr);
    EXPECT_NEAR(main->pose->pose.position_mm.x, ticks[k].ours.pose.position_mm.x, 1e-6) << "tick " << k;
    EXPECT_NEAR(main->pose->pose.position_mm.y, ticks[k].ours.pose.position_mm.y, 1e-6) << "tick " << k;
    EXPECT_NEAR(opp->pose->pose.position_mm.x, ticks[k].opponent.pose.position_mm.x, 1e-6) << "tick " << k;
    EXPECT_EQ(r.state().counters().invalid, 0u);
  };
  for (std::size_t k : {std::size_t{10}, std::size_t{700}, std::size_t{1500}, std::size_t{300}, std::size_t{5}, std::size_t{1200}}) {
    expect_at(k);  // forwards and backwards through the checkpoints
  }
  // Playing advances by wall time x speed and stops at the end.
  r.seek(0.0);
  r.set_speed(10.0);
  r.play();
  r.update(1.0);
  EXPECT_NEAR(r.cursor_s(), 10.0, 1e-9);
  r.update(100.0);
  EXPECT_FALSE(r.playing());
  EXPECT_DOUBLE_EQ(r.cursor_s(), 90.0);
  EXPECT_EQ(r.frames_applied(), rec.frames.size());
}

TEST(ReplaySession, TheEventListAndTheScoreOverTimeAreTheMatchRecordsAndSeekToAnEvent) {
  match::NavMeshNavigatorFactory navigators;
  match::MatchConfig c;
  c.opponent = match::OpponentKind::Rival;
  match::Match m(field(), c, std::ref(navigators));
  m.run();
  const telemetry::RecordingContents rec =
      telemetry::parse_recording(match::record_to_jsonl(m, {"eurobot2015", 1, "rival", "test"}), "match.jsonl");
  ASSERT_TRUE(rec.ok) << rec.error;
  ReplaySession r(field(), rec);
  ASSERT_EQ(r.events().size(), m.events().size());
  for (std::size_t i = 0; i < m.events().size(); ++i) {
    EXPECT_NEAR(r.events()[i].t_s, m.events()[i].t, 1e-9) << i;
    EXPECT_EQ(r.events()[i].kind, m.events()[i].kind) << i;
    EXPECT_EQ(r.events()[i].robot, m.events()[i].robot) << i;
  }
  ASSERT_FALSE(r.scores().empty());
  EXPECT_EQ(r.scores().back().score, m.score(m.our_team()).total);
  for (std::size_t i = 1; i < r.scores().size(); ++i) EXPECT_GE(r.scores()[i].t_s, r.scores()[i - 1].t_s);
  EXPECT_FALSE(r.event_at_cursor());  // before the first event
  const std::size_t k = r.events().size() / 2;
  ASSERT_TRUE(r.seek_event(k));
  // At the end of the tick that brought the event: the first match message not before it.
  EXPECT_GE(r.cursor_s(), r.events()[k].t_s);
  EXPECT_LT(r.cursor_s(), r.events()[k].t_s + c.tick_s + 1e-9);
  ASSERT_TRUE(r.event_at_cursor());
  EXPECT_GE(*r.event_at_cursor(), k);
  EXPECT_FALSE(r.seek_event(r.events().size()));
}

TEST(ReplaySession, TheReplayedBoardAndScorePerRuleAreTheMatchsAtEveryEvent) {
  for (const bool green : {false, true}) {
    std::string error;
    const std::optional<Map> played = play_as(field(), green ? Team::Green : Team::Yellow, error);
    ASSERT_TRUE(played) << error;
    const Map& table = *played;
    const OwnFrame frame = own_frame(table);
    match::NavMeshNavigatorFactory navigators;
    match::MatchConfig c;
    c.opponent = match::OpponentKind::Rival;
    c.seed = 3;
    match::Match m(frame.map, c, std::ref(navigators));
    // The truth: the engine's board and scores right after every tick that brought events, in table terms.
    struct Moment {
      double t;
      BoardState board;
      ScoreBreakdown ours, theirs;
    };
    std::vector<Moment> moments;
    std::size_t seen = 0;
    while (!m.finished()) {
      m.step();
      if (m.events().size() == seen) continue;
      seen = m.events().size();
      moments.push_back({m.time(), m.board(), m.score(m.our_team()), m.score(opposite(m.our_team()))});
    }
    const std::string team = green ? "green" : "yellow";
    const telemetry::RecordingContents rec =
        telemetry::parse_recording(match::record_to_jsonl(m, {"eurobot2015", 3, "rival", "test", team, &frame}), "m.jsonl");
    ASSERT_TRUE(rec.ok) << rec.error;
    ReplaySession r(table, rec);
    ASSERT_GT(moments.size(), 10u);
    int held_seen = 0;
    for (const Moment& at : moments) {
      r.seek(at.t);
      const std::string where = team + " t=" + std::to_string(at.t);
      // The engine plays green on the mirror image, under the table's names: compared on the table.
      held_seen += test::expect_same_elements(table, board_from_telemetry(table, r.state()),
                                              test::table_board(table, frame, at.board), where);
      // Both teams' score per rule, as the score topic last said it.
      const auto score = [&](Team engine_team, const ScoreBreakdown& b) {
        return match::score_message({at.t, engine_team, b}, &frame);
      };
      test::expect_same_score(r.state().scores()[green ? 1 : 0], score(m.our_team(), at.ours), where);
      test::expect_same_score(r.state().scores()[green ? 0 : 1], score(opposite(m.our_team()), at.theirs), where);
    }
    EXPECT_GT(held_seen, 0) << team;  // the match did pick things up
  }
}

TEST(ReplaySession, ARecordingReplaysTheRecordedStreamExactly) {
  // Live view -> recording -> replay: the same frames in the same order at the same times give the same state.
  std::deque<telemetry::RecordedFrame> feed;
  LiveView live(field(), std::make_unique<FakeSource>(&feed));
  const std::string rec = temp_file("replay_exact.jsonl");
  ASSERT_TRUE(live.start_recording(rec, "now"));
  const auto& [ticks, jsonl] = match_record();
  const telemetry::RecordingContents source = telemetry::parse_recording(jsonl, "m");
  for (const telemetry::RecordedFrame& f : source.frames) feed.push_back({f.rx_s + 1000.0, f.frame});
  live.update(1091.0);
  live.stop_recording();
  const telemetry::RecordingContents back = telemetry::read_recording(rec);
  ASSERT_TRUE(back.ok) << back.error;
  ASSERT_EQ(back.frames.size(), source.frames.size());
  for (std::size_t i = 0; i < back.frames.size(); ++i) {
    ASSERT_EQ(back.frames[i].rx_s, source.frames[i].rx_s + 1000.0) << i;
    ASSERT_EQ(back.frames[i].frame.topic, source.frames[i].frame.topic) << i;
    ASSERT_EQ(back.frames[i].frame.payload, source.frames[i].frame.payload) << i;
    ASSERT_EQ(back.frames[i].frame.timestamp, source.frames[i].frame.timestamp) << i;
  }
  ReplaySession r(field(), back);
  r.seek(r.end_s());
  EXPECT_EQ(r.state().counters().valid, live.state().counters().valid);
  for (const telemetry::RobotView& v : live.state().robots()) {
    ASSERT_NE(r.state().robot(v.name), nullptr);
    EXPECT_EQ(r.state().robot(v.name)->pose->pose.position_mm, v.pose->pose.position_mm);
    EXPECT_EQ(r.state().robot(v.name)->history.size(), v.history.size());
  }
  (void)ticks;
}

TEST(LiveView, TheGhostFollowsThePlanWithTheMotionModel) {
  std::deque<telemetry::RecordedFrame> feed;
  LiveView live(field(), std::make_unique<FakeSource>(&feed));
  feed.push_back(pose_frame(1.0, 500.0, 1000.0, 0.0));
  telemetry::PlanMsg plan{"main", "stand.yellow.6", {"PickBox stand.yellow.6"}, {{1300.0, 1000.0}}};
  feed.push_back({1.0, telemetry::encode(plan, 1.0)});
  live.update(1.0);
  feed.push_back(pose_frame(2.0, 700.0, 1000.0, 0.0));  // the real robot, 2 s into the plan... at 1 s
  live.update(2.0);
  const std::vector<Ghost> ghosts = live.ghosts();
  ASSERT_EQ(ghosts.size(), 1u);
  const motion::MotionPlan expected(motion::MotionParams::from(field().robots[0]), {{500.0, 1000.0}, 0.0}, {{1300.0, 1000.0}});
  EXPECT_NEAR(ghosts[0].pose.position_mm.x, expected.pose_at(1.0).position_mm.x, 1e-9);
  EXPECT_NEAR(ghosts[0].drift_mm, std::abs(expected.pose_at(1.0).position_mm.x - 700.0), 1e-9);
}

TEST(LiveView, EachDecisionEndsWithItsDriftInMillimetresAndDegreesAndWarnsPastTheThreshold) {
  std::deque<telemetry::RecordedFrame> feed;
  LiveView live(field(), std::make_unique<FakeSource>(&feed));
  const motion::MotionParams params = motion::MotionParams::from(field().robots[0]);
  const motion::MotionPlan first(params, {{500.0, 1000.0}, 0.0}, {{1300.0, 1000.0}});
  feed.push_back(pose_frame(1.0, 500.0, 1000.0, 0.0));
  feed.push_back({1.0, telemetry::encode(telemetry::PlanMsg{"main", "a", {"A"}, {{1300.0, 1000.0}}}, 1.0)});
  live.update(1.0);
  // On the ghost exactly: no drift, no warning.
  const Pose on = first.pose_at(0.8);
  feed.push_back(pose_frame(1.8, on.position_mm.x, on.position_mm.y, on.theta_rad));
  live.update(1.8);
  ASSERT_EQ(live.ghosts().size(), 1u);
  EXPECT_NEAR(live.ghosts()[0].drift_mm, 0.0, 1e-9);
  EXPECT_FALSE(live.ghosts()[0].warning);
  // 150 mm to the side and turned by 0.5 rad: warned.
  const Pose off = first.pose_at(1.5);
  feed.push_back(pose_frame(2.5, off.position_mm.x, off.position_mm.y + 150.0, off.theta_rad + 0.5));
  live.update(2.5);
  const Ghost g = live.ghosts()[0];
  EXPECT_NEAR(g.drift_mm, 150.0, 1e-9);
  EXPECT_NEAR(g.drift_deg, 0.5 * 180.0 / M_PI, 1e-9);
  EXPECT_TRUE(g.warning);
  EXPECT_TRUE(live.decision_drifts().empty());
  // The next plan ends the first decision with the drift it had then.
  feed.push_back({2.5, telemetry::encode(telemetry::PlanMsg{"main", "b", {"B"}, {{500.0, 500.0}}}, 2.5)});
  live.update(2.5);
  ASSERT_EQ(live.decision_drifts().size(), 1u);
  const DecisionDrift& d = live.decision_drifts()[0];
  EXPECT_EQ(d.robot, "main");
  EXPECT_DOUBLE_EQ(d.decided_s, 1.0);
  EXPECT_DOUBLE_EQ(d.ended_s, 2.5);
  EXPECT_NEAR(d.drift_mm, 150.0, 1e-9);
  EXPECT_NEAR(d.drift_deg, 0.5 * 180.0 / M_PI, 1e-9);
}

TEST(WorkbenchModel, LiveAndReplayCommands) {
  WorkbenchModel w(field(), "", "");
  EXPECT_EQ(w.command("connect tcp://127.0.0.1:5556"), "live mode is not available here (no network layer)");
  std::deque<telemetry::RecordedFrame> feed;
  double clock = 5.0;
  w.set_live_connector([&](const std::string& ep, std::string& error) -> std::unique_ptr<telemetry::FrameSource> {
    if (ep == "bad") {
      error = "no such endpoint";
      return nullptr;
    }
    return std::make_unique<FakeSource>(&feed);
  });
  w.set_live_clock([&] { return clock; });
  EXPECT_EQ(w.command("connect bad"), "cannot connect to bad: no such endpoint");
  ASSERT_EQ(w.command("connect tcp://127.0.0.1:5556"), "");
  EXPECT_EQ(w.board_mode, WorkbenchModel::BoardMode::Live);
  feed.push_back(pose_frame(5.0, 900.0, 900.0));
  w.update_live(0.016);
  ASSERT_NE(w.live(), nullptr);
  EXPECT_EQ(w.live()->state().counters().valid, 1u);
  // The live signals by script: wait for messages, choose, export.
  for (int i = 1; i <= 4; ++i) feed.push_back(pose_frame(5.0 + 0.1 * i, 900.0 + i, 900.0));
  clock = 5.4;
  ASSERT_EQ(w.command("live-wait 5"), "");
  EXPECT_EQ(w.live()->state().counters().valid, 5u);
  EXPECT_EQ(w.command("live-csv x.csv"), "live-csv: no signals chosen (live-signals NAME,... first)");
  EXPECT_EQ(w.command("live-signals pose[main].x_mm,pose.y_mm"), "");
  const std::string live_csv = temp_file("model_live.csv");
  ASSERT_EQ(w.command("live-csv " + live_csv), "");
  EXPECT_EQ(test::read_text(live_csv), "t_s,pose[main].x_mm,pose.y_mm\n5,900,900\n5.1,901,900\n5.2,902,900\n5.3,903,900\n5.4,904,900\n");
  EXPECT_EQ(w.command("live-signals pose"), "live-signals: signal \"pose\": expected TOPIC.FIELD or TOPIC[ROBOT].FIELD");
  EXPECT_EQ(w.command("replay /nonexistent/rec.jsonl").find("/nonexistent/rec.jsonl"), 0u);
  const std::string path = temp_file("model_match.jsonl");
  ASSERT_TRUE(write_file_atomically(path, match_record().second).ok);
  ASSERT_EQ(w.command("replay " + path), "");
  EXPECT_EQ(w.board_mode, WorkbenchModel::BoardMode::Replay);
  ASSERT_EQ(w.command("replay-seek 30"), "");
  EXPECT_NEAR(w.replay()->cursor_s(), 30.0, 1e-9);
  EXPECT_EQ(w.command("board live"), "");
  w.disconnect_live();
  EXPECT_EQ(w.board_mode, WorkbenchModel::BoardMode::Match);
  EXPECT_EQ(w.command("board live"), "board: expected match, live (when connected) or replay (with a recording), got \"live\"");
  EXPECT_EQ(w.command("record x.jsonl"), "record: not connected (connect ENDPOINT first)");
}

namespace {

/// A robot driving its plans badly: a plan every 2 s, poses at 20 Hz off the ghost by a growing amount.
std::vector<telemetry::RecordedFrame> drifting_robot() {
  std::vector<telemetry::RecordedFrame> out;
  for (int i = 0; i < 120; ++i) {
    const double t = 10.0 + i * 0.05;
    if (i % 40 == 0) {
      const telemetry::PlanMsg plan{"main", "t", {"Go"}, {{500.0 + 20.0 * i, 1200.0}, {1500.0, 1500.0}}};
      out.push_back({t, telemetry::encode(plan, t)});
    }
    out.push_back(pose_frame(t, 500.0 + 3.0 * i, 1000.0 + (i % 7) * 4.0, 0.01 * i));
  }
  return out;
}

std::vector<telemetry::SignalRef> signal_refs(const std::string& names) {
  std::string error;
  const auto r = parse_signals(names, error);
  EXPECT_TRUE(r) << error;
  return r.value_or(std::vector<telemetry::SignalRef>{});
}

void expect_same_series(const std::vector<telemetry::SignalSeries>& a, const std::vector<telemetry::SignalSeries>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].ref.name(), b[i].ref.name());
    EXPECT_EQ(a[i].t_s, b[i].t_s) << a[i].ref.name();
    EXPECT_EQ(a[i].value, b[i].value) << a[i].ref.name();
  }
}

}  // namespace

TEST(LiveView, ALiveLinksSignalsGrowFrameByFrameAsTheWholeStreamsWouldGive) {
  // A match record arriving live, a few frames per update; the signals are chosen a third of the way in.
  const telemetry::RecordingContents source = telemetry::parse_recording(match_record().second, "m");
  std::vector<telemetry::RecordedFrame> frames;
  for (const telemetry::RecordedFrame& f : source.frames) frames.push_back({f.rx_s + 1000.0, f.frame});
  std::deque<telemetry::RecordedFrame> feed;
  LiveView live(field(), std::make_unique<FakeSource>(&feed));
  const std::string names = "pose[main].x_mm,pose.rate_hz,sensors[main].front_mm,match.score,controller[main].latency_ms";
  std::string error;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    feed.push_back(frames[i]);
    if (i % 7 == 6 || i + 1 == frames.size()) live.update(frames[i].rx_s);
    if (i == frames.size() / 3) {
      live.update(frames[i].rx_s);
      ASSERT_TRUE(live.set_signals(names, error)) << error;
    }
  }
  EXPECT_EQ(live.history().size(), frames.size());
  const std::vector<telemetry::SignalSeries> whole = telemetry::extract_signals(frames, signal_refs(names));
  for (const telemetry::SignalSeries& s : whole) EXPECT_GT(s.t_s.size(), 100u) << s.ref.name();
  expect_same_series(live.signals(), whole);
  EXPECT_EQ(live.signals_csv(), telemetry::signals_csv(whole));
  const std::vector<std::string> offered = live.available_signals();
  EXPECT_EQ(offered, with_ghost_signals(telemetry::available_signals(frames)));  // the record's plans give a ghost
  EXPECT_NE(std::find(offered.begin(), offered.end(), "ghost[main].drift_mm"), offered.end());
  // A bad name says why; a name the link has not sent yet is taken (it may come), "none" clears.
  EXPECT_FALSE(live.set_signals("pose.x..y", error));
  EXPECT_NE(error.find("every field part"), std::string::npos) << error;
  EXPECT_FALSE(live.set_signals("ghost[main].speed", error));
  EXPECT_NE(error.find("the ghost's signals are ghost[ROBOT].drift_mm and ghost[ROBOT].drift_deg"), std::string::npos) << error;
  EXPECT_TRUE(live.set_signals("lidar[main].range_mm", error)) << error;
  ASSERT_EQ(live.signals().size(), 1u);
  EXPECT_TRUE(live.signals()[0].t_s.empty());
  EXPECT_TRUE(live.set_signals("none", error));
  EXPECT_TRUE(live.signals().empty());
}

TEST(LiveView, TheHistoryAndItsSignalsStayWithinTheirBoundsAgainstAFlood) {
  // The documented defaults, then small bounds to flood them.
  const LiveHistoryLimits defaults;
  EXPECT_EQ(defaults.max_age_s, 600.0);
  EXPECT_EQ(defaults.max_frames, 200'000u);
  EXPECT_EQ(defaults.max_bytes, 64u << 20);
  LiveHistoryLimits limits;
  limits.max_age_s = 5.0;
  limits.max_frames = 1000;
  limits.max_bytes = 1u << 20;
  std::deque<telemetry::RecordedFrame> feed;
  LiveView live(field(), std::make_unique<FakeSource>(&feed), {}, limits);
  std::string error;
  ASSERT_TRUE(live.set_signals("pose[main].x_mm", error)) << error;
  // Many small frames: the frame count holds.
  for (int i = 0; i < 20000; ++i) feed.push_back(pose_frame(100.0 + i * 1e-4, 500.0 + (i % 100), 900.0));
  live.update(102.0);
  EXPECT_EQ(live.history().size(), 1000u);
  ASSERT_EQ(live.signals()[0].t_s.size(), 1000u);
  EXPECT_EQ(live.signals()[0].t_s.front(), live.history().front().rx_s);
  // Frames of the largest payload: the bytes hold.
  const std::string big(telemetry::kMaxPayloadBytes, 'x');
  for (int i = 0; i < 100; ++i) feed.push_back({102.0 + i * 1e-3, {"pose", big, "102"}});
  live.update(102.1);
  EXPECT_LE(live.history_bytes(), limits.max_bytes);
  EXPECT_GE(live.history_bytes(), limits.max_bytes - telemetry::kMaxPayloadBytes - 200);
  EXPECT_EQ(live.history().size(), 15u);
  EXPECT_TRUE(live.signals()[0].t_s.empty());  // its samples went with their frames
  // And the age: 5 s later nothing of that is left.
  feed.push_back(pose_frame(107.5, 600.0, 900.0));
  live.update(107.5);
  ASSERT_EQ(live.history().size(), 1u);
  EXPECT_EQ(live.signals()[0].value, (std::vector<double>{600.0}));
  live.update(113.0);
  EXPECT_TRUE(live.history().empty());
  EXPECT_EQ(live.history_bytes(), 0u);
  EXPECT_TRUE(live.signals()[0].t_s.empty());
}

TEST(LiveView, TheDriftSignalsAreTheGhostsDriftAtEveryPoseLiveAndReplayed) {
  const std::vector<telemetry::RecordedFrame> frames = drifting_robot();
  // What the ghost tracker says at every pose, applying the frames one by one.
  telemetry::LiveState state;
  GhostTracker tracker(field());
  std::vector<double> times, mm, deg;
  for (const telemetry::RecordedFrame& f : frames) {
    state.apply(f.rx_s, telemetry::decode(f.frame.topic, f.frame.payload, f.frame.timestamp, field().field));
    tracker.observe(state, f.rx_s);
    if (f.frame.topic != "pose") continue;
    const std::optional<Ghost> g = tracker.ghost(state, "main", f.rx_s);
    ASSERT_TRUE(g);  // the first plan comes before the first pose
    times.push_back(f.rx_s);
    mm.push_back(g->drift_mm);
    deg.push_back(g->drift_deg);
  }
  ASSERT_EQ(times.size(), 120u);
  EXPECT_GT(*std::max_element(mm.begin(), mm.end()), 100.0);
  EXPECT_GT(*std::max_element(deg.begin(), deg.end()), 10.0);
  const std::string names = "ghost[main].drift_mm,pose[main].x_mm,ghost[main].drift_deg";
  // Live: chosen before the frames, and chosen after them (from the history), both the tracker's values.
  std::string error;
  for (const bool before : {true, false}) {
    std::deque<telemetry::RecordedFrame> feed;
    LiveView live(field(), std::make_unique<FakeSource>(&feed));
    if (before) {
      ASSERT_TRUE(live.set_signals(names, error)) << error;
    }
    for (std::size_t i = 0; i < frames.size(); i += 5) {
      for (std::size_t j = i; j < std::min(i + 5, frames.size()); ++j) feed.push_back(frames[j]);
      live.update(frames[std::min(i + 5, frames.size()) - 1].rx_s);
    }
    if (!before) {
      ASSERT_TRUE(live.set_signals(names, error)) << error;
    }
    ASSERT_EQ(live.signals().size(), 3u);
    EXPECT_EQ(live.signals()[0].t_s, times) << before;
    EXPECT_EQ(live.signals()[0].value, mm) << before;
    EXPECT_EQ(live.signals()[2].t_s, times) << before;
    EXPECT_EQ(live.signals()[2].value, deg) << before;
    EXPECT_EQ(live.signals()[1].value.size(), 120u);
    const std::vector<std::string> offered = live.available_signals();
    for (const char* n : {"ghost[main].drift_mm", "ghost[main].drift_deg", "plan[main].rate_hz"}) {
      EXPECT_NE(std::find(offered.begin(), offered.end(), n), offered.end()) << n;
    }
  }
  // Replay: the same values from the recorded frames.
  telemetry::RecordingContents rec;
  rec.ok = true;
  rec.frames = frames;
  ReplaySession replay(field(), rec);
  const std::vector<std::string>& offered = replay.available_signals();
  EXPECT_NE(std::find(offered.begin(), offered.end(), "ghost[main].drift_deg"), offered.end());
  ASSERT_TRUE(replay.set_signals(names, error)) << error;
  EXPECT_EQ(replay.signals()[0].value, mm);
  EXPECT_EQ(replay.signals()[2].value, deg);
  EXPECT_FALSE(replay.set_signals("ghost[opponent].drift_mm", error));
  EXPECT_NE(error.find("the file has no value of ghost[opponent].drift_mm"), std::string::npos) << error;
}

TEST(LiveView, ReplayCsvGivesTheGhostDriftHeadless) {
  const std::string rec = temp_file("drifting_robot.jsonl");
  {
    telemetry::RecordingWriter w(rec, "test", "now");
    for (const telemetry::RecordedFrame& f : drifting_robot()) ASSERT_TRUE(w.append(f.rx_s, f.frame));
  }
  const test::CliRun csv = test::run_eurosim("replay " + rec + " --csv 'ghost[main].drift_mm,pose[main].x_mm'");
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  telemetry::RecordingContents contents;
  contents.ok = true;
  contents.frames = drifting_robot();
  ReplaySession replay(field(), contents);
  std::string error;
  ASSERT_TRUE(replay.set_signals("ghost[main].drift_mm,pose[main].x_mm", error)) << error;
  EXPECT_EQ(csv.out, replay.signals_csv());
  const test::CliRun list = test::run_eurosim("replay " + rec + " --signals");
  EXPECT_NE(list.out.find("ghost[main].drift_deg\nghost[main].drift_mm\n"), std::string::npos) << list.out;
  const test::CliRun bad = test::run_eurosim("replay " + rec + " --csv 'ghost[main].heading'");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("the ghost's signals are ghost[ROBOT].drift_mm and ghost[ROBOT].drift_deg"), std::string::npos)
      << bad.err;
  std::remove(rec.c_str());
}

TEST(ReplaySession, AMatchRecordsPlansGiveAGhostThatTheSimulatedRobotFollows) {
  // The engine's robot drives its own plans with the motion model the ghost predicts by: replayed, every
  // plan of the record gives a ghost, and the drift stays small except where the plan was interrupted.
  const telemetry::RecordingContents contents = telemetry::parse_recording(match_record().second, "record");
  ASSERT_TRUE(contents.ok) << contents.error;
  const auto plans = std::count_if(contents.frames.begin(), contents.frames.end(),
                                   [](const telemetry::RecordedFrame& f) { return f.frame.topic == "plan"; });
  EXPECT_GT(plans, 10);
  ReplaySession replay(field(), contents);
  const std::vector<std::string>& names = replay.available_signals();
  EXPECT_NE(std::find(names.begin(), names.end(), "ghost[main].drift_mm"), names.end());
  std::string error;
  ASSERT_TRUE(replay.set_signals("ghost[main].drift_mm,ghost[main].drift_deg", error)) << error;
  const std::vector<double>& mm = replay.signals()[0].value;
  ASSERT_GT(mm.size(), 100u);
  std::vector<double> sorted = mm;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_LT(sorted[sorted.size() / 2], 20.0) << "median drift";
  EXPECT_LT(sorted[sorted.size() * 9 / 10], kGhostDriftWarnMm) << "90th percentile";
}

TEST(ReplaySession, EveryChoiceOfSignalsHasItsOwnRevisionAcrossReplays) {
  // The window keeps a replay's signal charts while signals_revision() stays: a new choice (even of series
  // with as many samples, pose x then pose y) or another replay must never look like the old one.
  const telemetry::RecordingContents contents = telemetry::parse_recording(match_record().second, "record");
  ASSERT_TRUE(contents.ok) << contents.error;
  ReplaySession a(field(), contents);
  ReplaySession b(field(), contents);
  std::string error;
  ASSERT_TRUE(a.set_signals("pose[main].x_mm", error)) << error;
  const std::uint64_t x = a.signals_revision();
  ASSERT_TRUE(a.set_signals("pose[main].y_mm", error)) << error;
  const std::uint64_t y = a.signals_revision();
  ASSERT_TRUE(b.set_signals("pose[main].y_mm", error)) << error;
  EXPECT_NE(x, 0u);
  EXPECT_NE(x, y);
  EXPECT_NE(b.signals_revision(), y) << "another replay";
  EXPECT_FALSE(a.set_signals("pose[main].nothing", error));
  EXPECT_EQ(a.signals_revision(), y) << "a refused choice changes nothing";
  ASSERT_TRUE(a.set_signals("", error));
  EXPECT_NE(a.signals_revision(), y);
  EXPECT_TRUE(a.signals().empty());
}
