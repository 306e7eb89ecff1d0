// The Live tab's teleop section under a (virtual) display, on a fake robot that answers at once: the big red
// emergency-stop button, the connected state in the ok colour, and the latched emergency stop in the error
// colour; and the keys' rule (no display needed): they act only while armed and not typing.
#include <algorithm>
#include <cstdlib>
#include <memory>
#include <string>

#include "core/telemetry/Commands.h"
#include "render/Layout.h"
#include "render/TeleopKeys.h"
#include "tests/gui/ScreenshotUtil.h"

namespace eurosim::render {
namespace {

constexpr int kW = 1280;
constexpr int kH = 800;
constexpr Rgba kEstopRed{200, 30, 30};  // render/TeleopPanel.cpp
constexpr Rgba kOk{120, 220, 120};      // render/Widgets.h kOkText and kErrorText
constexpr Rgba kError{255, 110, 100};

/// A robot at (1000, 1000) that accepts everything, answering at the next poll.
class AnsweringLink final : public telemetry::CommandLink {
 public:
  void send(std::int64_t id, std::string request) override {
    const telemetry::DecodedRequest d = telemetry::decode_request(request, FieldSpec{});
    telemetry::Reply reply;
    reply.id = d.id;
    if (d.request && std::holds_alternative<telemetry::GetState>(d.request->command)) {
      reply.state = telemetry::MotorState{{{1000.0, 1000.0}, 0.0}, false, 0, {{"arm", 0.0}}};
    }
    replies_.push_back({id, true, telemetry::encode_reply(reply), ""});
  }
  void poll(std::vector<telemetry::LinkReply>& out) override {
    for (telemetry::LinkReply& r : replies_) out.push_back(std::move(r));
    replies_.clear();
  }
  std::string describe() const override { return "fake robot"; }

 private:
  std::vector<telemetry::LinkReply> replies_;
};

struct TeleopShot {
  TempDir dir;
  std::string error;
  int exit_code = -1;
  Image image;

  TeleopShot(const std::string& script, const std::string& name) {
    GuiOptions o;
    o.map = load_reference_map();
    o.map_path = EUROSIM_MAPS_DIR "/eurobot2015.json";
    o.theme_path = EUROSIM_THEME;
    o.script = script;
    o.screenshot_path = dir.file(name);
    o.width_px = kW;
    o.height_px = kH;
    o.frames = 2;
    o.teleop_connector = [](const std::string&, std::string&) -> std::unique_ptr<telemetry::CommandLink> {
      return std::make_unique<AnsweringLink>();
    };
    exit_code = run_gui(o, error);
    if (exit_code == 0) image = Image::load(o.screenshot_path);
    if (const char* keep = std::getenv("EUROSIM_SCREENSHOT_DIR"); keep != nullptr && *keep != '\0' && exit_code == 0) {
      std::error_code ec;
      fs::copy_file(o.screenshot_path, fs::path(keep) / name, fs::copy_options::overwrite_existing, ec);
    }
  }

  int count(Rgba c) const {
    const Viewport a = layout_for(kW, kH).side_panel;
    int n = 0;
    for (int y = static_cast<int>(a.y_px); y < static_cast<int>(a.y_px + a.height_px); ++y) {
      for (int x = static_cast<int>(a.x_px); x < static_cast<int>(a.x_px + a.width_px); ++x) {
        const Rgba p = image.at(x, y);
        n += std::abs(p.r - c.r) <= kTolerance && std::abs(p.g - c.g) <= kTolerance && std::abs(p.b - c.b) <= kTolerance;
      }
    }
    return n;
  }
};

TEST(TeleopScreenshot, TheSectionShowsTheRedEmergencyStopAndTheLatchedState) {
  REQUIRE_DISPLAY_OR_SKIP();
  const TeleopShot idle("panel live\n", "teleop-idle.png");
  const TeleopShot connected("panel live\nteleop-connect tcp://127.0.0.1:5557\n", "teleop-connected.png");
  const TeleopShot latched("panel live\nteleop-connect tcp://127.0.0.1:5557\nteleop-estop\n", "teleop-estop.png");
  for (const TeleopShot* s : {&idle, &connected, &latched}) {
    ASSERT_EQ(s->exit_code, 0) << s->error;
    ASSERT_NE(s->image.pixels, nullptr);
  }
  const double button_px = (layout_for(kW, kH).side_panel.width_px - 16.0) * 48.0;  // full width, 48 px high
  // Not connected: only the endpoint and Connect, no button.
  EXPECT_EQ(idle.count(kEstopRed), 0);
  // Connected: the button (most of it; its label is white), the status in the ok colour, no error text.
  EXPECT_GT(connected.count(kEstopRed), 0.8 * button_px);
  EXPECT_GT(connected.count(kOk), 50);
  EXPECT_EQ(connected.count(kError), 0);
  // Latched: the same button, and "not driving: emergency stop latched" in the error colour.
  EXPECT_GT(latched.count(kEstopRed), 0.8 * button_px);
  EXPECT_GT(latched.count(kError), 50);
}

TEST(TeleopKeys, TheKeysDriveOnlyWhileArmedAndNoTextFieldHasTheKeyboard) {
  TeleopKeys k;
  k.space = true;
  k.up = true;
  k.a = true;
  EXPECT_FALSE(teleop_input_from_keys(k, false, false).has_value()) << "not armed";
  EXPECT_FALSE(teleop_input_from_keys(k, true, true).has_value()) << "typing in a text field";
  const std::optional<telemetry::TeleopInput> in = teleop_input_from_keys(k, true, false);
  ASSERT_TRUE(in.has_value());
  EXPECT_TRUE(in->deadman);
  EXPECT_EQ(in->forward, 1.0);
  EXPECT_EQ(in->turn, 1.0);
  EXPECT_FALSE(in->estop);
  // WASD as the arrows; opposite keys cancel; no Space, no dead-man; Esc the emergency stop.
  TeleopKeys back;
  back.s = true;
  back.d = true;
  back.left = true;
  back.escape_pressed = true;
  const std::optional<telemetry::TeleopInput> b = teleop_input_from_keys(back, true, false);
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(b->forward, -1.0);
  EXPECT_EQ(b->turn, 0.0);
  EXPECT_FALSE(b->deadman);
  EXPECT_TRUE(b->estop);
}

}  // namespace
}  // namespace eurosim::render
