// `eurosim sim`: full headless matches on the 2015 field, one with its event timeline and score breakdown,
// or statistics over many seeded matches.
#include <algorithm>
#include <chrono>
#include <functional>
#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>

#include "app/Cli.h"
#include "core/world/TeamFrame.h"
#include "app/ExitCodes.h"
#include "core/Version.h"
#include "core/common/AtomicFile.h"
#include "core/common/Hash.h"
#include "core/common/JsonReader.h"
#include "core/field/FieldModel.h"
#include "core/field/PlanFile.h"
#include "core/world/MapFile.h"
#include "core/learn/PolicyFile.h"
#include "core/match/Match.h"
#include "core/match/MatchRecord.h"
#include "core/match/NavMeshNavigator.h"
#include "net/Endpoint.h"
#include "net/RemoteMotors.h"
#include "net/TelemetryPublisher.h"
#include "net/TelemetrySubscriber.h"

#include <thread>

namespace eurosim::app {
namespace {

/// Reads a plan file and resolves its steps on our robot's domain; prints the problems otherwise.
/// `map` is the engine's (own frame), `table` the table's (its hash and our colour).
bool load_plan_reporting(const std::string& path, const Map& map, const Map& table, std::vector<goap::PlanAction>& out) {
  const field::PlanLoadResult r = field::load_plan_file(path);
  if (!r.ok()) {
    for (const std::string& line : r.problems.format(path)) std::cerr << line << "\n";
    return false;
  }
  const field::FieldModel model(map, 0, r.plan->duration_s);
  Diagnostics problems;
  if (r.plan->robot != map.robots[0].name) {
    problems.add("robot", "the plan is for robot " + describe_json(Json(r.plan->robot)) + ", the map's is " +
                              describe_json(Json(map.robots[0].name)));
  }
  if (r.plan->team != table.robots[0].team) {
    problems.add("team", std::string("the plan is for the ") + to_string(r.plan->team) + " robot, this match plays " +
                             to_string(table.robots[0].team) + " (eurosim solve --team " + to_string(table.robots[0].team) +
                             " writes one)");
    for (const std::string& line : problems.format(path)) std::cerr << line << "\n";
    return false;
  }
  const auto actions = field::resolve_plan(*r.plan, model.domain(), problems);
  if (!actions || !problems.empty()) {
    for (const std::string& line : problems.format(path)) std::cerr << line << "\n";
    return false;
  }
  if (!r.plan->map_hash.empty() && r.plan->map_hash != content_hash(serialize_map(table))) {
    std::cerr << path << ": map_hash: made for another version of map " << describe_json(Json(r.plan->map)) << "; playing it anyway\n";
  }
  out = *actions;
  return true;
}

struct SimArgs {
  std::string map;
  std::string policy;
  std::string opponent_policy;
  std::string strategy = "auto";
  int lookahead = match::MatchConfig{}.policy_lookahead;
  std::string plan;               ///< plan file (eurosim solve --out): Strategy::Plan
  std::string opponent = "static";
  std::uint64_t seed = 1;
  int runs = 1;
  std::string record;
  bool json = false;
  std::string team;
  bool no_emergency_stop = false;
  std::string robot;              ///< MotorController endpoint: drive a real robot (or the emulator) in real time
  std::string client_key;         ///< CURVE: our secret key file
  std::string server_public_key;  ///< CURVE: the robot's public key file
  std::string telemetry;          ///< with --robot: PUB endpoint the match's telemetry is published on
  double telemetry_wait_s = 2.0;  ///< how long to wait for a first subscriber before the match starts [Units: s]
  bool allow_remote = false;      ///< --telemetry may bind other than loopback
  double duration_s = 90.0;
};

/// `ours` is our engine colour, `label` our table colour (they differ when the engine played the mirror image).
void print_breakdown(const match::Match& m, Team ours, Team label) {
  const ScoreBreakdown a = m.score(ours);
  const ScoreBreakdown b = m.score(opposite(ours));
  std::cout << "\n  score            " << std::setw(8) << to_string(label) << std::setw(8) << to_string(opposite(label)) << "\n";
  const auto ra = a.rows();
  const auto rb = b.rows();
  for (std::size_t i = 0; i < ra.size(); ++i) {
    std::cout << "  " << std::left << std::setw(15) << ra[i].first << std::right << std::setw(8) << ra[i].second
              << std::setw(8) << rb[i].second << "\n";
  }
}

void print_timeline(const match::Match& m) {
  std::cout << "   time  robot     event           detail\n";
  for (const match::MatchEvent& e : m.events()) {
    std::cout << std::fixed << std::setprecision(2) << std::setw(7) << e.t << std::defaultfloat << "  " << std::left
              << std::setw(10) << e.robot << std::setw(16) << e.kind << e.detail << std::right << "\n";
  }
}

/// A match on a robot that never answered, or stopped answering, is not a match: exit 3 or 4 as `live` does.
/// How long `sim --robot` waits for the robot's first answer before it gives up (exit 3).
constexpr std::chrono::milliseconds kConnectTimeout{2000};

int robot_exit_code(const net::RemoteMotors& remote, const std::string& endpoint) {
  if (remote.answered() == 0) {
    std::cerr << "eurosim sim: never reached the robot at " << endpoint << " (" << remote.error()
              << "); the score above is not a match result\n";
    return kExitNeverConnected;
  }
  if (remote.unreachable()) {
    std::cerr << "eurosim sim: lost the robot at " << endpoint << " (" << remote.error()
              << ") and it had not answered again at the end\n";
    return kExitConnectionLost;
  }
  return kExitOk;
}

/// --telemetry: the match record's messages sent as the match plays (what a robot's own AI would publish),
/// and the latest board and both scores again once a second of match time for viewers that joined late.
class MatchPublisher {
 public:
  MatchPublisher(std::unique_ptr<net::TelemetryPublisher> pub, const match::RecordHeader& header)
      : pub_(std::move(pub)), header_(header), stream_(header) {}
  net::TelemetryPublisher& socket() { return *pub_; }

  /// Sends what the last step(s) logged, stamped with the wall clock.
  void after_step(const match::Match& m) {
    const double wall_s = net::wall_clock_s();
    batch_.clear();
    stream_.next(m, batch_);
    for (const match::TimedMessage& msg : batch_) pub_->send(telemetry::encode(msg.message, wall_s));
    if (m.time() - last_board_s_ < 1.0) return;
    last_board_s_ = m.time();
    for (const telemetry::Message& msg : match::board_messages(m, header_.frame)) pub_->send(telemetry::encode(msg, wall_s));
  }

 private:
  std::unique_ptr<net::TelemetryPublisher> pub_;
  match::RecordHeader header_;
  match::RecordStream stream_;
  std::vector<match::TimedMessage> batch_;
  double last_board_s_ = 0.0;
};

/// How long the publisher may still deliver the last messages when sim exits.
constexpr int kTelemetryLingerMs = 1000;

/// Binds --telemetry; null (after printing why, naming the endpoint) when it cannot: `code` is 2 for an
/// endpoint the bind guard refuses, 1 for one that cannot be bound (a port in use), as `eurosim robot` does.
std::unique_ptr<net::TelemetryPublisher> bind_telemetry(const SimArgs& a, int& code) {
  if (const std::string why = net::check_bind_endpoint(a.telemetry, a.allow_remote); !why.empty()) {
    std::cerr << "eurosim sim: --telemetry: " << why << "\n";
    code = kExitBadInput;
    return nullptr;
  }
  net::PublisherOptions o;
  o.endpoint = a.telemetry;
  o.allow_remote = a.allow_remote;
  o.linger_ms = kTelemetryLingerMs;
  o.send_hwm = 100000;  // a viewer that stalls a moment loses nothing: a whole match is ~50,000 messages
  std::string error;
  std::unique_ptr<net::TelemetryPublisher> pub = net::TelemetryPublisher::bind(o, error);
  if (!pub) {
    std::cerr << "eurosim sim: --telemetry: " << error << "\n";
    code = kExitFailure;
  }
  return pub;
}

/// Prints the bound endpoint (parents read it, useful with port `*`) and waits for a first subscriber.
void wait_for_viewer(net::TelemetryPublisher& pub, double wait_s) {
  std::cout << "telemetry " << pub.endpoint() << std::endl;
  if (pub.wait_for_subscriber(std::chrono::milliseconds(static_cast<long>(wait_s * 1000.0)))) return;
  std::cerr << "eurosim sim: no telemetry subscriber on " << pub.endpoint() << " within " << wait_s
            << " s: starting anyway (a viewer that joins later has the board and scores within a second, not the "
               "events before it joined)\n";
}

int run_sim(const SimArgs& a) {
  std::optional<Map> table = load_map_for_team(a.map, a.team);
  if (!table) return kExitBadInput;
  const Map* map = &*table;
  if (map->kind != MapKind::Field || map->robots.empty()) {
    std::cerr << a.map << ": kind: a match needs a field map with a robot\n";
    return kExitBadInput;
  }
  if (a.opponent == "patrol" && (!map->opponent || map->opponent->waypoints_mm.empty())) {
    std::cerr << a.map << ": opponent.waypoints_mm: a patrolling opponent needs waypoints in the map\n";
    return kExitBadInput;
  }
  // The engine plays our robot as yellow: green is played on the mirror image (names stay the table's).
  const OwnFrame frame = own_frame(*table);
  const Team table_ours = table->robots[0].team;
  map = &frame.map;
  match::MatchConfig config;
  config.policy_lookahead = a.lookahead;
  config.strategy = *match::parse_strategy(a.plan.empty() || a.strategy != "auto" ? a.strategy : "plan");
  // Without --policy, the policy strategy (and auto, which is the default) plays the shipped policy, as the
  // workbench does: `eurosim sim --map M` is the shipped play, not A* goal by goal.
  const bool shipped = a.policy.empty() &&
                       (config.strategy == match::Strategy::Policy || config.strategy == match::Strategy::Auto);
  const std::string policy_path = shipped ? default_policy_path() : a.policy;
  std::optional<learn::Policy> policy;
  if (!load_policy_reporting(policy_path, policy)) return kExitBadInput;
  if (policy && !policy_fits_map(policy_path, *policy, *map)) return kExitBadInput;
  if (config.strategy == match::Strategy::Plan) {
    if (a.plan.empty()) {
      std::cerr << "eurosim sim: --strategy plan needs --plan FILE (eurosim solve --map ... -o FILE writes one)\n";
      return kExitBadInput;
    }
    if (!load_plan_reporting(a.plan, *map, *table, config.plan)) return kExitBadInput;
  }
  config.opponent = *match::parse_opponent_kind(a.opponent);
  config.emergency_stop = !a.no_emergency_stop;
  if (policy) config.policy = {&policy->q, policy->features};
  std::optional<learn::Policy> opponent_policy;
  if (!a.opponent_policy.empty()) {
    if (a.opponent != "rival") {
      std::cerr << "eurosim sim: --opponent-policy: only the rival plays with a policy (got --opponent " << a.opponent << ")\n";
      return kExitBadInput;
    }
    if (!load_policy_reporting(a.opponent_policy, opponent_policy)) return kExitBadInput;
    if (!policy_fits_map(a.opponent_policy, *opponent_policy, *map)) return kExitBadInput;
    config.opponent_policy = {&opponent_policy->q, opponent_policy->features};
  }
  const Team ours = map->robots[0].team;
  std::vector<int> scores;
  std::vector<std::pair<std::string, std::vector<int>>> rules;  // points per score row, match by match
  int stops = 0;
  int collisions = 0;
  config.duration_s = a.duration_s;
  std::shared_ptr<net::RemoteMotors> remote;  // --robot: its drives, and whether they ever answered
  std::optional<MatchPublisher> publisher;     // --telemetry
  const match::RecordHeader header{map->name, a.seed, a.opponent, version_string(), to_string(table_ours), &frame};
  if (!a.telemetry.empty() && a.robot.empty()) {
    std::cerr << "eurosim sim: --telemetry: only a match on a robot (--robot) plays in real time and publishes\n";
    return kExitBadInput;
  }
  if (!a.robot.empty()) {
    if (a.runs != 1) {
      std::cerr << "eurosim sim: --runs: a match on a real robot is one match (got " << a.runs << ")\n";
      return kExitBadInput;
    }
    net::CommandClientOptions o;
    o.endpoint = a.robot;
    o.timeout_ms = 500;
    if (!a.client_key.empty() || !a.server_public_key.empty()) {
      std::string error;
      o.curve = net::load_client_curve(a.client_key, a.server_public_key, error);
      if (!o.curve) {
        std::cerr << "eurosim sim: " << error << "\n";
        return kExitBadInput;
      }
    }
    remote = std::make_shared<net::RemoteMotors>(o, table->field);
    config.motors = remote;
    if (frame.mirrored) config.motors = std::make_shared<match::MirroredMotors>(remote, frame.mirror);
    if (!a.telemetry.empty()) {
      int code = kExitOk;
      std::unique_ptr<net::TelemetryPublisher> pub = bind_telemetry(a, code);
      if (!pub) return code;
      publisher.emplace(std::move(pub), header);
    }
    std::cout << "driving the robot at " << a.robot << " in real time for " << a.duration_s << " s\n";
    if (publisher) wait_for_viewer(publisher->socket(), a.telemetry_wait_s);
  }
  match::NavMeshNavigatorFactory navigators;  // each mesh is built once for all the matches
  const auto t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < a.runs; ++r) {
    config.seed = a.seed + static_cast<std::uint64_t>(r);
    match::Match m(*map, config, std::ref(navigators));
    if (config.motors) {
      // Real drives: one controller update every tick of wall time.
      const auto start = std::chrono::steady_clock::now();
      for (int k = 1; !m.finished(); ++k) {
        std::this_thread::sleep_until(start + std::chrono::duration<double>(k * config.tick_s));
        m.step();
        if (publisher) publisher->after_step(m);
        // A robot that never answered within the connect timeout is not coming: stop (exit 3) instead of
        // waiting out the match one unanswered request per tick.
        if (remote->answered() == 0 && std::chrono::steady_clock::now() - start > kConnectTimeout) {
          std::cerr << "eurosim sim: no answer from " << a.robot << " within "
                    << std::chrono::duration<double>(kConnectTimeout).count() << " s: giving up\n";
          break;
        }
      }
    } else {
      m.run();
    }
    scores.push_back(m.score(ours).total);
    const auto rows = m.score(ours).rows();
    if (rules.empty()) {
      for (const auto& [name, pts] : rows) rules.push_back({name, {}});
    }
    for (std::size_t i = 0; i < rows.size() && i < rules.size(); ++i) rules[i].second.push_back(rows[i].second);
    stops += m.emergency_stops();
    collisions += m.collisions();
    if (a.runs == 1) {
      if (!a.record.empty()) {
        const WriteResult w = write_file_atomically(
            a.record, match::record_to_jsonl(m, header));
        if (!w.ok) {
          std::cerr << w.error << "\n";
          return kExitFailure;
        }
      }
      if (a.json) {
        nlohmann::ordered_json j{{"seed", config.seed}, {"team", to_string(table_ours)}, {"opponent", a.opponent}, {"emergency_stops", m.emergency_stops()},
                                 {"collisions", m.collisions()}, {"events", nlohmann::ordered_json::array()}};
        for (const auto& [name, pts] : m.score(ours).rows()) j["score"][name] = pts;
        for (const auto& [name, pts] : m.score(opposite(ours)).rows()) j["opponent_score"][name] = pts;
        for (const match::MatchEvent& e : m.events()) j["events"].push_back({{"t", e.t}, {"robot", e.robot}, {"kind", e.kind}, {"detail", e.detail}});
        // What our robot still holds when the match ends (unlaid preloaded carpets included).
        j["held_at_end"] = nlohmann::ordered_json::array();
        for (std::size_t i = 0; i < map->elements.size(); ++i) {
          if (m.board().elements[i].held_by == map->robots.front().name) j["held_at_end"].push_back(map->elements[i].name);
        }
        std::cout << dump_json(j, 2) << "\n";
      } else {
        print_timeline(m);
        print_breakdown(m, ours, table_ours);
        std::cout << "\n  emergency stops " << m.emergency_stops() << ", collisions " << m.collisions() << "\n";
        if (!a.record.empty()) std::cout << "  record written to " << a.record << "\n";
        if (publisher) std::cout << "  telemetry: " << publisher->socket().sent() << " messages published on " << publisher->socket().endpoint() << "\n";
      }
    }
  }
  if (remote) return robot_exit_code(*remote, a.robot);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (a.runs > 1) {
    double mean = 0;
    for (int s : scores) mean += s;
    mean /= static_cast<double>(scores.size());
    const auto [mn, mx] = std::minmax_element(scores.begin(), scores.end());
    // Per rule: mean, min, max and in how many matches it scored.
    struct RuleStats {
      double mean = 0;
      int min = 0, max = 0, scored_in = 0;
    };
    std::vector<std::pair<std::string, RuleStats>> per_rule;
    for (const auto& [name, pts] : rules) {
      RuleStats st;
      for (int v : pts) st.mean += v;
      st.mean /= static_cast<double>(pts.size());
      st.min = *std::min_element(pts.begin(), pts.end());
      st.max = *std::max_element(pts.begin(), pts.end());
      st.scored_in = static_cast<int>(std::count_if(pts.begin(), pts.end(), [](int v) { return v != 0; }));
      per_rule.push_back({name, st});
    }
    if (a.json) {
      nlohmann::ordered_json j{{"runs", a.runs}, {"team", to_string(table_ours)}, {"opponent", a.opponent}, {"duration_s", a.duration_s}, {"first_seed", a.seed},
                               {"mean_score", mean}, {"min_score", *mn}, {"max_score", *mx}, {"emergency_stops", stops},
                               {"collisions", collisions}};
      for (const auto& [name, st] : per_rule) {
        j["breakdown"][name] = {{"mean", st.mean}, {"min", st.min}, {"max", st.max}, {"scored_in", st.scored_in}};
      }
      j["seconds"] = secs;
      std::cout << dump_json(j, 2) << "\n";
    } else {
      std::cout << a.runs << " matches against a " << a.opponent << " opponent (seeds " << a.seed << ".."
                << a.seed + static_cast<std::uint64_t>(a.runs) - 1 << "): score mean " << std::fixed << std::setprecision(1)
                << mean << ", min " << *mn << ", max " << *mx << "; emergency stops " << stops << ", collisions "
                << collisions << "; " << std::setprecision(2) << secs * 1000.0 / a.runs << " ms per match\n\n";
      std::cout << "  " << std::left << std::setw(14) << "rule" << std::right << std::setw(8) << "mean" << std::setw(6) << "min"
                << std::setw(6) << "max" << "  scored in\n";
      for (const auto& [name, st] : per_rule) {
        std::cout << "  " << std::left << std::setw(14) << name << std::right << std::setprecision(1) << std::setw(8) << st.mean
                  << std::setw(6) << st.min << std::setw(6) << st.max << "  " << st.scored_in << " of " << a.runs << "\n";
      }
      std::cout << std::defaultfloat;
    }
  }
  return kExitOk;
}

}  // namespace

void add_sim_command(CLI::App& app, Action& action) {
  auto a = std::make_shared<SimArgs>();
  a->map = default_map_path();
  CLI::App* cmd = app.add_subcommand("sim", "Run full 90 s matches headless: event timeline and score breakdown");
  cmd->add_option("--map", a->map, "Field map")->capture_default_str();
  add_team_option(cmd, a->team);
  cmd->add_option("--policy", a->policy, "Field policy for the planner (without it: the shipped policies/default.json of the data folder)");
  cmd->add_option("--opponent-policy", a->opponent_policy,
                  "The rival's field policy (it plays the other colour; default: the same as ours)");
  cmd->add_option("--strategy", a->strategy,
                  "How our robot plans: policy (the planner ranks actions by the policy's Q), astar (A* goal by goal: "
                  "a stack, a cup, the clapperboards, the carpets), admissible (A* for the most points to the end, "
                  "within the node budget), plan (play --plan FILE); auto: plan with --plan, "
                  "else policy")
      ->check(CLI::IsMember({"auto", "policy", "astar", "admissible", "plan"}))
      ->capture_default_str();
  cmd->add_option("--lookahead", a->lookahead,
                  "Policy strategy: the best-rated first actions followed to the end of the match before choosing "
                  "(0 or 1: the policy's plan alone)")
      ->check(CLI::Range(0, 32))
      ->capture_default_str();
  cmd->add_option("--plan", a->plan, "Plan file to play (eurosim solve --map MAP -o FILE): its steps in order, those that "
                                     "no longer apply skipped");
  cmd->add_option("--opponent", a->opponent, "static, patrol (the map's waypoints), random (random walk) or rival (the same AI)")
      ->check(CLI::IsMember({"static", "patrol", "random", "rival"}))
      ->capture_default_str();
  cmd->add_option("--seed", a->seed, "Seed of the first match")->capture_default_str();
  cmd->add_option("--robot", a->robot,
                  "Drive a real robot (or `eurosim robot`) through its MotorController endpoint, in real time, "
                  "e.g. tcp://127.0.0.1:5557");
  cmd->add_option("--client-key", a->client_key, "With --robot and CURVE: our secret key file (eurosim keys generate)");
  cmd->add_option("--server-public-key", a->server_public_key, "With --robot and CURVE: the robot's public key file");
  cmd->add_option("--telemetry", a->telemetry,
                  "With --robot: publish the match's telemetry as it plays (the topics and payloads of its match record: "
                  "pose, controller, sensors, match, event, element, score), and the board and both scores again every "
                  "second, on a PUB socket bound here, e.g. tcp://127.0.0.1:5556 (port * lets the OS choose; the bound "
                  "endpoint is printed as `telemetry ENDPOINT`); no CURVE");
  cmd->add_option("--telemetry-wait", a->telemetry_wait_s,
                  "With --telemetry: wait up to this many seconds for a first subscriber before the match starts (a "
                  "PUB socket drops what it sends before a subscriber has joined); without one it starts anyway")
      ->check(CLI::Range(0.0, 60.0))
      ->capture_default_str();
  cmd->add_flag("--allow-remote", a->allow_remote, "With --telemetry: allow binding addresses other than loopback");
  cmd->add_option("--duration", a->duration_s, "Match length in seconds")->check(CLI::Range(0.1, 90.0))->capture_default_str();
  cmd->add_option("--runs", a->runs, "Matches (seeds seed, seed+1, ...); more than one prints statistics")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  cmd->add_option("--record", a->record, "Write the match record (JSON Lines) of a single match");
  cmd->add_flag("--no-emergency-stop", a->no_emergency_stop, "Disable the emergency stop");
  cmd->add_flag("--json", a->json, "Print JSON");
  cmd->footer("Exit codes: 0 ok, 1 cannot write the record or bind --telemetry (a port in use), 2 bad input (a "
              "--telemetry endpoint that is not loopback without --allow-remote, or not tcp/ipc/inproc); with --robot "
              "also 3 the robot never answered (within 2 s of the match's start, which with --telemetry comes after "
              "the --telemetry-wait), 4 the robot stopped answering and had "
              "not answered again at the end.");
  cmd->callback([&action, a] { action = [a] { return run_sim(*a); }; });
}

}  // namespace eurosim::app
