#pragma once
/// `eurosim robot`: a process that behaves like the robot's own software on the wire. It serves the
/// MotorController API (EmulatedMotors behind a CommandServer) and publishes pose, sensors, actuators and
/// controller telemetry at a fixed rate; in autonomous mode it plays a full Match in real time instead and
/// publishes every tick (both robots, sensors, controller, score, events), so a live viewer has a match to
/// watch. Runs on two threads of its own (publication loop, command server) between start() and stop().
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "net/CommandServer.h"
#include "net/EmulatedMotors.h"
#include "net/TelemetryPublisher.h"
#include "core/match/Match.h"
#include "core/match/MatchRecord.h"
#include "core/world/TeamFrame.h"
#include "core/match/NavMeshNavigator.h"
#include "core/world/Map.h"

namespace eurosim::net {

struct EmulatorOptions {
  PublisherOptions telemetry;
  CommandServerOptions commands;
  double rate_hz = 50.0;          ///< telemetry messages per topic per second [Limit: (0, 1000]]
  double noise_mm = 0.0;          ///< uniform noise in [-noise, noise] on published x and y (not on the log) [Units: mm]
  double latency_ms = 0.0;        ///< every message is sent this long after it was sampled [Units: ms]
  std::uint64_t seed = 1;         ///< noise and the autonomous match
  bool autonomous = false;        ///< play a Match instead of obeying move_to (commands then get an error)
  match::PolicyRef policy;        ///< the autonomous match's planner policy (must outlive the emulator)
  bool keep_log = false;          ///< keep true_log() (unbounded: one entry per published pose)
};

/// The robot's true pose when a pose message was sampled; `t_s` is that message's timestamp.
struct TruePose {
  double t_s = 0.0;
  Pose pose;
};

class RobotEmulator {
 public:
  /// `map` is a field map with a robot (checked by the caller) and must outlive the emulator.
  RobotEmulator(const Map& map, EmulatorOptions options);
  ~RobotEmulator();
  RobotEmulator(const RobotEmulator&) = delete;
  RobotEmulator& operator=(const RobotEmulator&) = delete;

  /// Binds both sockets and starts; false with `error` set when a socket cannot be bound.
  bool start(std::string& error);
  /// Stops publishing and serving and joins the threads (idempotent).
  void stop();

  std::string telemetry_endpoint() const;
  std::string command_endpoint() const;
  /// Pose messages sent so far (one per period; the other topics go with them).
  std::uint64_t poses_published() const { return poses_published_; }
  std::uint64_t commands_refused() const;
  /// Requests that were not exactly one frame (refused and counted by the command server).
  std::uint64_t commands_bad_framing() const;
  std::vector<TruePose> true_log() const;
  /// The log as text: a header line, then `time_s x_mm y_mm theta_rad` per line.
  std::string true_log_text() const;
  /// The true pose now (for tests).
  Pose pose() const;
  /// Autonomous mode: true once the match has ended.
  bool match_finished() const { return match_finished_; }

 private:
  struct Delayed {
    double due_s;
    telemetry::Frame frame;
  };
  std::string handle_command(const std::string& text);
  void run();
  void sample(double t_s, double wall_s);
  void sample_manual(double t_s, double wall_s);
  void sample_match(double t_s, double wall_s);
  void queue_frame(const telemetry::Message& m, double wall_s);
  void flush_due(double t_s);

  const Map& map_;
  OwnFrame frame_;  // the autonomous match plays the mirror image when our robot is green
  EmulatorOptions options_;
  std::unique_ptr<TelemetryPublisher> publisher_;
  std::unique_ptr<CommandServer> server_;
  mutable std::mutex mutex_;  // guards motors_, match_, log_ (the command thread and the loop share them)
  EmulatedMotors motors_;
  match::NavMeshNavigatorFactory navigators_;
  std::unique_ptr<match::Match> match_;  // autonomous mode
  std::size_t events_sent_ = 0;
  std::size_t elements_sent_ = 0;
  std::size_t scores_sent_ = 0;
  match::PlanMessages plans_;  ///< our robot's plan messages (autonomous)
  double last_board_resend_s_ = -1e9;
  std::vector<TruePose> log_;
  std::vector<Delayed> delayed_;  // in due order
  Rng rng_;
  double start_wall_s_ = 0.0;
  std::atomic<bool> stopping_{false};
  std::atomic<bool> match_finished_{false};
  std::atomic<std::uint64_t> poses_published_{0};
  std::thread thread_;
};

}  // namespace eurosim::net
