#include "Gui.h"

#include <SDL.h>
#include <SDL_opengl.h>
#include <backends/imgui_impl_opengl3.h>
#include <backends/imgui_impl_sdl.h>
#include <imgui.h>
#include <stb_image_write.h>

#include <cfloat>
#include <cstdlib>
#include <cstring>

#include "BoardView.h"
#include "Layout.h"
#include "Theme.h"
#include "common/AtomicFile.h"
#include "world/MapSummary.h"

namespace eurosim::render {
namespace {

// GL 3.0 with GLSL 1.30 is what Mesa's llvmpipe (headless CI) and every desktop driver provide.
constexpr int kGlMajor = 3;
constexpr int kGlMinor = 0;
constexpr const char* kGlslVersion = "#version 130";

// ---- Resources, released in reverse order of acquisition ------------------------------------------------------

/// SDL (video), one window and its OpenGL context.
class GlWindow {
 public:
  GlWindow() = default;
  GlWindow(const GlWindow&) = delete;
  GlWindow& operator=(const GlWindow&) = delete;
  ~GlWindow() {
    if (context_ != nullptr) SDL_GL_DeleteContext(context_);
    if (window_ != nullptr) SDL_DestroyWindow(window_);
    if (sdl_) SDL_Quit();  // all of SDL, including its D-Bus connection: the GUI is SDL's only user
  }

  bool open(const std::string& title, int width_px, int height_px, bool interactive, std::string& error) {
    if (SDL_Init(SDL_INIT_VIDEO) != 0) return fail("cannot initialise SDL video", error);
    sdl_ = true;
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_COMPATIBILITY);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, kGlMajor);
    SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, kGlMinor);
    SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
    const Uint32 flags = SDL_WINDOW_OPENGL | SDL_WINDOW_SHOWN |
                         (interactive ? SDL_WINDOW_RESIZABLE | SDL_WINDOW_ALLOW_HIGHDPI : 0u);
    window_ = SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, width_px, height_px,
                               flags);
    if (window_ == nullptr) return fail("cannot open a window", error);
    context_ = SDL_GL_CreateContext(window_);
    if (context_ == nullptr) return fail("cannot create an OpenGL 3.0 context", error);
    SDL_GL_MakeCurrent(window_, context_);
    SDL_GL_SetSwapInterval(interactive ? 1 : 0);  // screenshots need no vsync wait
    return true;
  }

  SDL_Window* window() const { return window_; }
  SDL_GLContext context() const { return context_; }

 private:
  static bool fail(const char* what, std::string& error) {
    error = std::string(what) + ": " + SDL_GetError();
    return false;
  }

  bool sdl_ = false;
  SDL_Window* window_ = nullptr;
  SDL_GLContext context_ = nullptr;
};

/// The ImGui context with its SDL2 and OpenGL3 backends.
class ImGuiSession {
 public:
  ImGuiSession() = default;
  ImGuiSession(const ImGuiSession&) = delete;
  ImGuiSession& operator=(const ImGuiSession&) = delete;
  ~ImGuiSession() {
    if (renderer_) ImGui_ImplOpenGL3_Shutdown();
    if (platform_) ImGui_ImplSDL2_Shutdown();
    if (context_ != nullptr) ImGui::DestroyContext(context_);
  }

  bool open(const GlWindow& w, bool save_settings, std::string& error) {
    IMGUI_CHECKVERSION();
    context_ = ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    // Headless runs leave no files behind; interactive runs remember window placement in imgui.ini.
    if (!save_settings) io.IniFilename = nullptr;
    ImGui::StyleColorsDark();
    platform_ = ImGui_ImplSDL2_InitForOpenGL(w.window(), w.context());
    if (!platform_) return fail("cannot initialise ImGui's SDL2 backend", error);
    renderer_ = ImGui_ImplOpenGL3_Init(kGlslVersion);
    if (!renderer_) return fail("cannot initialise ImGui's OpenGL3 backend", error);
    return true;
  }

 private:
  static bool fail(const char* what, std::string& error) {
    error = what;
    return false;
  }

  ImGuiContext* context_ = nullptr;
  bool platform_ = false;
  bool renderer_ = false;
};

// ---- Input -----------------------------------------------------------------------------------------------------

/// Drains SDL's event queue, forwarding events to ImGui when `forward`. False once the window is closed.
bool pump_events(SDL_Window* window, bool forward) {
  bool open = true;
  SDL_Event e;
  while (SDL_PollEvent(&e) != 0) {
    if (forward) ImGui_ImplSDL2_ProcessEvent(&e);
    if (e.type == SDL_QUIT) open = false;
    if (e.type == SDL_WINDOWEVENT && e.window.event == SDL_WINDOWEVENT_CLOSE &&
        e.window.windowID == SDL_GetWindowID(window)) {
      open = false;
    }
  }
  return open;
}

/// Screenshot mode ignores the user: wherever the pointer is, no hover, click or wheel reaches the frame.
/// The SDL backend polls the mouse state itself in NewFrame, so the state is overwritten afterwards.
void hide_input(ImGuiIO& io) {
  io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
  for (bool& down : io.MouseDown) down = false;
  io.MouseWheel = 0.0f;
  io.MouseWheelH = 0.0f;
}

/// Key presses by SDL scancode: the ImGui 1.86 SDL backend indexes io.KeysDown by scancode.
bool key_pressed(SDL_Scancode key) { return ImGui::IsKeyPressed(static_cast<int>(key), false); }

// ---- The workbench UI -------------------------------------------------------------------------------------------

ImVec2 im(double x, double y) { return ImVec2(static_cast<float>(x), static_cast<float>(y)); }

/// What the window shows around the board, and the per-window UI state (never game state).
class Workbench {
 public:
  explicit Workbench(const GuiOptions& options) : options_(options), summary_(summarize_map(options.map)) {}

  /// Builds one frame of UI for a window of `width_px` × `height_px`. [Units: px]
  void frame(double width_px, double height_px, bool interactive) {
    const GuiLayout layout = layout_for(width_px, height_px);
    if (interactive) shortcuts();
    menu_bar();
    side_panel(layout.side_panel);
    board_.frame(options_.map, layout.board, interactive);
    if (show_demo_) ImGui::ShowDemoWindow(&show_demo_);
    if (show_metrics_) ImGui::ShowMetricsWindow(&show_metrics_);
  }

  bool quit_requested() const { return quit_; }

 private:
  void shortcuts() {
    const ImGuiIO& io = ImGui::GetIO();
    if (io.WantCaptureKeyboard) return;
    if (key_pressed(SDL_SCANCODE_F)) board_.request_fit();
    if (io.KeyCtrl && key_pressed(SDL_SCANCODE_Q)) quit_ = true;
  }

  void menu_bar() {
    if (!ImGui::BeginMainMenuBar()) return;
    if (ImGui::BeginMenu("File")) {
      if (ImGui::MenuItem("Quit", "Ctrl+Q")) quit_ = true;
      ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("View")) {
      if (ImGui::MenuItem("Fit board", "F")) board_.request_fit();
      ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Debug")) {
      ImGui::MenuItem("ImGui demo window", nullptr, &show_demo_);
      ImGui::MenuItem("ImGui metrics", nullptr, &show_metrics_);
      ImGui::EndMenu();
    }
    ImGui::EndMainMenuBar();
  }

  void side_panel(const Viewport& area) {
    ImGui::SetNextWindowPos(im(area.x_px, area.y_px));
    ImGui::SetNextWindowSize(im(area.width_px, area.height_px));
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                   ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                   ImGuiWindowFlags_NoBringToFrontOnFocus;
    if (ImGui::Begin("Map", nullptr, flags)) {
      map_header();
      ImGui::Separator();
      if (options_.map.kind == MapKind::Field) {
        field_counts();
      } else {
        grid_counts();
      }
      ImGui::Separator();
      view_status();
    }
    ImGui::End();
  }

  void map_header() {
    ImGui::TextUnformatted(options_.map.name.c_str());
    if (!options_.map_path.empty()) ImGui::TextDisabled("%s", options_.map_path.c_str());
    ImGui::Text("%s map, rules %s", to_string(summary_.kind), to_string(summary_.rules));
    if (!options_.map.description.empty()) ImGui::TextWrapped("%s", options_.map.description.c_str());
  }

  void field_counts() {
    ImGui::Text("%d elements, %d obstacles, %zu zones", summary_.total_elements,
                static_cast<int>(summary_.obstacles.size()), options_.map.zones.size());
    if (ImGui::BeginTable("elements", 4, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
      for (const char* head : {"element", "yellow", "green", "common"}) ImGui::TableSetupColumn(head);
      ImGui::TableHeadersRow();
      for (int t = 0; t < kElementTypeCount; ++t) element_row(static_cast<ElementType>(t));
      ImGui::EndTable();
    }
    for (const std::string& r : summary_.robots) bullet(r);
    if (!summary_.opponent.empty()) bullet(summary_.opponent);
    ImGui::Text("max score: yellow %d, green %d", summary_.max_score[0].total, summary_.max_score[1].total);
  }

  static void bullet(const std::string& line) {
    ImGui::Bullet();
    ImGui::TextWrapped("%s", line.c_str());
  }

  void element_row(ElementType type) {
    if (summary_.elements(type) == 0) return;
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(to_string(type));
    for (Team team : {Team::Yellow, Team::Green, Team::Common}) {
      ImGui::TableNextColumn();
      ImGui::Text("%d", summary_.elements(type, team));
    }
  }

  void grid_counts() {
    const GridSpec& g = options_.map.grid;
    ImGui::Text("%d x %d cells, %zu blocked", g.width_cells, g.height_cells, g.blocked.size());
    ImGui::Text("%zu boxes, %zu stands, capacity %d", g.boxes.size(), g.stands.size(), g.capacity);
    if (g.time_limit_updates) ImGui::Text("time limit %d updates", *g.time_limit_updates);
    if (g.opponent) ImGui::Text("opponent, threat distance %d", g.opponent->threat_distance_cells);
    ImGui::Text("best Gs %.0f, best Pf %.1f", summary_.grid_bound.game_score, summary_.grid_bound.performance);
  }

  void view_status() {
    ImGui::Text("zoom %.0f %%", board_.zoom() * 100.0);
    if (const auto p = board_.cursor_field()) {
      ImGui::Text(options_.map.kind == MapKind::Field ? "cursor (%.0f, %.0f) mm" : "cursor (%.1f, %.1f) cells",
                  p->x, p->y);
    } else {
      ImGui::TextDisabled("cursor off the board");
    }
    if (ImGui::Button("Fit (F)")) board_.request_fit();
    ImGui::TextDisabled("wheel: zoom, right/middle drag: pan");
  }

  const GuiOptions& options_;
  MapSummary summary_;
  BoardView board_;
  bool show_demo_ = false;
  bool show_metrics_ = false;
  bool quit_ = false;
};

// ---- Screenshot ------------------------------------------------------------------------------------------------

void append_bytes(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
}

/// Reads the back buffer (the frame just rendered, before the swap) and writes it as an opaque RGBA PNG.
bool write_screenshot(const std::string& path, int width_px, int height_px, std::string& error) {
  const std::size_t row = static_cast<std::size_t>(width_px) * 4;
  std::vector<unsigned char> gl_rows(row * static_cast<std::size_t>(height_px));
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_px, height_px, GL_RGBA, GL_UNSIGNED_BYTE, gl_rows.data());
  if (const GLenum gl_error = glGetError(); gl_error != GL_NO_ERROR) {
    error = "cannot read the frame back (OpenGL error " + std::to_string(gl_error) + ")";
    return false;
  }
  // GL's origin is the bottom-left corner, PNG's the top-left one; a screenshot has no transparency.
  std::vector<unsigned char> image(gl_rows.size());
  for (std::size_t y = 0; y < static_cast<std::size_t>(height_px); ++y) {
    std::memcpy(&image[y * row], &gl_rows[(static_cast<std::size_t>(height_px) - 1 - y) * row], row);
  }
  for (std::size_t i = 3; i < image.size(); i += 4) image[i] = 255;
  std::string png;
  if (stbi_write_png_to_func(append_bytes, &png, width_px, height_px, 4, image.data(), static_cast<int>(row)) == 0) {
    error = "cannot encode the PNG for " + path;
    return false;
  }
  const WriteResult written = write_file_atomically(path, png);
  if (!written.ok) error = "cannot write PNG to " + path + " (" + written.error + ")";
  return written.ok;
}

// ---- Main loop -------------------------------------------------------------------------------------------------

bool check_options(const GuiOptions& o, std::string& error) {
  if (o.width_px < 320 || o.width_px > 8192 || o.height_px < 240 || o.height_px > 8192) {
    error = "window size " + std::to_string(o.width_px) + "x" + std::to_string(o.height_px) +
            " is outside 320..8192 x 240..8192";
    return false;
  }
  if (!o.screenshot_path.empty() && o.frames < 1) {
    error = "frames must be at least 1, got " + std::to_string(o.frames);
    return false;
  }
  return true;
}

std::string window_title(const GuiOptions& o) {
  std::string title = "EuroSim - " + o.map.name;
  if (!o.map_path.empty()) title += " (" + o.map_path + ")";
  return title;
}

/// A screenshot is only meaningful at the requested size: a window manager or a small screen may refuse it.
bool check_drawable_size(SDL_Window* window, const GuiOptions& o, std::string& error) {
  int w = 0;
  int h = 0;
  SDL_GL_GetDrawableSize(window, &w, &h);
  if (w == o.width_px && h == o.height_px) return true;
  error = "the window is " + std::to_string(w) + "x" + std::to_string(h) + " pixels, not the requested " +
          std::to_string(o.width_px) + "x" + std::to_string(o.height_px) + " (is the screen large enough?)";
  return false;
}

void render_frame(SDL_Window* window) {
  ImGui::Render();
  int w = 0;
  int h = 0;
  SDL_GL_GetDrawableSize(window, &w, &h);
  glViewport(0, 0, w, h);
  glClearColor(kBackground.r / 255.0f, kBackground.g / 255.0f, kBackground.b / 255.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

/// Runs frames until the user quits or, in screenshot mode, until the PNG of the last frame is written.
int main_loop(const GuiOptions& options, SDL_Window* window, std::string& error) {
  const bool interactive = options.screenshot_path.empty();
  Workbench workbench(options);
  for (int frame = 1;; ++frame) {
    if (!pump_events(window, interactive)) {
      if (interactive) return 0;
      error = "the window was closed before the screenshot was taken";
      return 1;
    }
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplSDL2_NewFrame();
    ImGuiIO& io = ImGui::GetIO();
    if (!interactive) hide_input(io);
    ImGui::NewFrame();
    workbench.frame(io.DisplaySize.x, io.DisplaySize.y, interactive);
    render_frame(window);
    if (!interactive && frame >= options.frames) {
      return write_screenshot(options.screenshot_path, options.width_px, options.height_px, error) ? 0 : 1;
    }
    SDL_GL_SwapWindow(window);
    if (interactive && workbench.quit_requested()) return 0;
  }
}

}  // namespace

bool display_available() {
  const auto set = [](const char* name) {
    const char* v = std::getenv(name);
    return v != nullptr && v[0] != '\0';
  };
  return set("DISPLAY") || set("WAYLAND_DISPLAY");
}

int run_gui(const GuiOptions& options, std::string& error) {
  const bool interactive = options.screenshot_path.empty();
  if (!check_options(options, error)) return 1;
  if (!display_available()) {
    error = "no display: neither DISPLAY nor WAYLAND_DISPLAY is set";
    return 1;
  }
  GlWindow window;
  if (!window.open(window_title(options), options.width_px, options.height_px, interactive, error)) return 1;
  if (!interactive && !check_drawable_size(window.window(), options, error)) return 1;
  ImGuiSession imgui;
  if (!imgui.open(window, interactive, error)) return 1;
  return main_loop(options, window.window(), error);
}

}  // namespace eurosim::render
