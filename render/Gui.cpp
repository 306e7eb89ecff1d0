#include "render/Gui.h"

#include <SDL.h>
#include <SDL_opengl.h>
#include <backends/imgui_impl_opengl3.h>
#include <backends/imgui_impl_sdl.h>
#include <imgui.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <cfloat>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "render/Layout.h"
#include "render/Theme.h"
#include "render/WorkbenchWindow.h"
#include "core/common/AtomicFile.h"
#include "core/common/InputLimits.h"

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

/// Writes ImGui's window layout to `path` atomically when ImGui asks for it (every few seconds after a change)
/// or when `force`; an empty path saves nothing. A failed write keeps the previous file, which is all a layout
/// needs.
void save_layout(const std::string& path, bool force) {
  ImGuiIO& io = ImGui::GetIO();
  if (path.empty() || (!force && !io.WantSaveIniSettings)) return;
  std::size_t size = 0;
  const char* text = ImGui::SaveIniSettingsToMemory(&size);
  write_file_atomically(path, std::string(text, size));
  io.WantSaveIniSettings = false;
}

/// The ImGui context with its SDL2 and OpenGL3 backends.
class ImGuiSession {
 public:
  ImGuiSession() = default;
  ImGuiSession(const ImGuiSession&) = delete;
  ImGuiSession& operator=(const ImGuiSession&) = delete;
  ~ImGuiSession() {
    if (context_ != nullptr) save_layout(ini_path_, true);
    if (renderer_) ImGui_ImplOpenGL3_Shutdown();
    if (platform_) ImGui_ImplSDL2_Shutdown();
    if (context_ != nullptr) ImGui::DestroyContext(context_);
  }

  /// `ini_path` empty: nothing is saved (headless runs leave no files behind); else ImGui keeps its window
  /// placement there (the user's config directory).
  bool open(const GlWindow& w, const std::string& ini_path, std::string& error) {
    IMGUI_CHECKVERSION();
    context_ = ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    // ImGui's own ini writer truncates the file in place, so a crash mid-write would lose the layout: EuroSim
    // reads and writes it itself (save_layout, atomically).
    ini_path_ = ini_path;
    io.IniFilename = nullptr;
    std::string text, why;
    if (!ini_path_.empty() && read_whole_file(ini_path_, text, why, kMaxSettingsFileBytes)) ImGui::LoadIniSettingsFromMemory(text.data(), text.size());
    ImGui::StyleColorsDark();
    // Opaque windows: the frame is cleared to the table's colour, which must not show through the panels.
    ImGui::GetStyle().Colors[ImGuiCol_WindowBg].w = 1.0f;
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
  std::string ini_path_;
  bool platform_ = false;
  bool renderer_ = false;
};

// ---- Input -----------------------------------------------------------------------------------------------------

/// Drains SDL's event queue, forwarding events to ImGui when `forward`. False once the window is closed.
/// Takes every pending event; false when the window is to close. `count` is set to the events taken.
bool pump_events(SDL_Window* window, bool forward, int& count) {
  bool open = true;
  count = 0;
  SDL_Event e;
  while (SDL_PollEvent(&e) != 0) {
    ++count;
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

/// Clears the frame to `clear` and `panel` (when given, in window pixels) to the windows' background
/// colour, then draws the UI. Clearing is a fill the rasteriser does at memory speed; the same area drawn
/// as a window background goes through blending and texturing for every pixel.
void render_frame(SDL_Window* window, Rgba clear, const Viewport* panel = nullptr) {
  int w = 0;
  int h = 0;
  SDL_GL_GetDrawableSize(window, &w, &h);
  glViewport(0, 0, w, h);
  glClearColor(clear.r / 255.0f, clear.g / 255.0f, clear.b / 255.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  if (panel != nullptr && panel->width_px > 0 && panel->height_px > 0) {
    // The colour ImGui would have drawn, through the same 8-bit packing (pixel for pixel the same frame).
    const ImU32 bg = ImGui::GetColorU32(ImGuiCol_WindowBg);
    const auto channel = [&](int shift) { return static_cast<float>((bg >> shift) & 0xFF) / 255.0f; };
    const auto x0 = static_cast<GLint>(std::lround(panel->x_px));
    const auto y0 = static_cast<GLint>(std::lround(panel->y_px));
    const auto x1 = static_cast<GLint>(std::lround(panel->x_px + panel->width_px));
    const auto y1 = static_cast<GLint>(std::lround(panel->y_px + panel->height_px));
    glEnable(GL_SCISSOR_TEST);
    glScissor(x0, h - y1, x1 - x0, y1 - y0);  // GL counts rows from the bottom
    glClearColor(channel(IM_COL32_R_SHIFT), channel(IM_COL32_G_SHIFT), channel(IM_COL32_B_SHIFT), 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
  }
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

/// p50 and p99 of frame times, for `--frame-stats`. [Units: ms]
std::string frame_stats(std::vector<double> ms) {
  if (ms.empty()) return "no frames";
  std::sort(ms.begin(), ms.end());
  const auto at = [&](double q) { return ms[static_cast<std::size_t>(q * static_cast<double>(ms.size() - 1))]; };
  char line[128];
  std::snprintf(line, sizeof line, "p50 %.2f ms, p99 %.2f ms, max %.2f ms over %zu frames", at(0.5), at(0.99), ms.back(), ms.size());
  return line;
}

/// One frame: events, UI, render. `ui` builds the frame's UI. Returns the frame's duration with the GPU
/// work finished (glFinish), for frame statistics. [Units: ms]
/// `ui_ms`, when given, receives the part spent building the UI (our code and ImGui, on the CPU).
template <typename Ui>
double timed_frame(SDL_Window* window, Rgba clear, bool interactive, Ui&& ui, double* ui_ms = nullptr,
                   const Viewport* panel = nullptr) {
  const auto ms_since = [](Uint64 t) {
    return 1000.0 * static_cast<double>(SDL_GetPerformanceCounter() - t) / static_cast<double>(SDL_GetPerformanceFrequency());
  };
  const Uint64 start = SDL_GetPerformanceCounter();
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplSDL2_NewFrame();
  ImGuiIO& io = ImGui::GetIO();
  if (!interactive) hide_input(io);
  ImGui::NewFrame();
  ui(io);
  ImGui::Render();
  if (ui_ms != nullptr) *ui_ms = ms_since(start);
  render_frame(window, clear, panel);
  glFinish();
  return ms_since(start);
}

/// Runs frames until the user quits or, in screenshot mode, until the PNG of the last frame is written.
int main_loop(const GuiOptions& options, const Theme& theme, SDL_Window* window, std::string& error) {
  const bool interactive = options.screenshot_path.empty() && options.measure_frames == 0;
  workbench::WorkbenchModel model(options.map, options.map_path, options.policy_path);
  if (options.live_connector) model.set_live_connector(options.live_connector);
  if (options.live_clock) model.set_live_clock(options.live_clock);
  if (options.teleop_connector) model.set_teleop_connector(options.teleop_connector);
  for (const workbench::UserMessage& m : model.messages()) {
    if (m.error && !interactive) {
      error = m.text;
      return 2;
    }
  }
  if (!options.team.empty()) {
    const std::string failed = model.command("team " + options.team);
    if (!failed.empty()) {
      error = "--team: " + failed;
      return 2;
    }
  }
  if (!options.script.empty()) {
    const std::string failed = model.run_script(options.script, options.script_source);
    if (!failed.empty()) {
      error = failed;
      return 2;
    }
  }
  WorkbenchWindow workbench(model, interactive ? options.settings_path : std::string(), theme,
                            {options.template_map_path, options.maps_dir, options.default_policy_path});
  std::vector<double> frame_ms;
  std::vector<double> build_ms;
  const double fixed_dt = 1.0 / 60.0;  // screenshots and measurements advance playback by exactly one frame
  Uint64 last = SDL_GetPerformanceCounter();
  int idle_frames = 0;  // loop turns since the last input while nothing animates
  for (int frame = 1;; ++frame) {
    int events = 0;
    if (!pump_events(window, interactive, events)) {
      if (!interactive) {
        error = "the window was closed before the screenshot was taken";
        return 1;
      }
      workbench.request_quit();
    }
    // Interactive and idle (no input, nothing playing, training or live): after two frames for ImGui to
    // settle, wait for input instead of drawing the same picture again; one frame a second still (message
    // time-outs). Screenshots and measurements draw every frame.
    if (interactive) {
      idle_frames = events == 0 && !model.animating() ? idle_frames + 1 : 0;
      if (idle_frames > 2 && idle_frames % 5 != 0) {
        SDL_WaitEventTimeout(nullptr, 250);
        last = SDL_GetPerformanceCounter();
        continue;
      }
    }
    const Uint64 now = SDL_GetPerformanceCounter();
    const double dt = interactive ? static_cast<double>(now - last) / static_cast<double>(SDL_GetPerformanceFrequency()) : fixed_dt;
    last = now;
    double ui_ms = 0.0;
    const double ms = timed_frame(window, theme.frame_clear(), interactive, [&](ImGuiIO& io) {
      workbench.frame(io.DisplaySize.x, io.DisplaySize.y, std::min(dt, 0.25), interactive);
    }, &ui_ms, &workbench.side_panel_area());
    if (frame > 10) {  // the first frames build fonts and shaders
      frame_ms.push_back(ms);
      build_ms.push_back(ui_ms);
    }
    if (!interactive && options.measure_frames > 0 && frame >= options.measure_frames + 10) {
      std::vector<double> empty_ms;
      for (int i = 0; i < options.measure_frames; ++i) {
        empty_ms.push_back(timed_frame(window, theme.frame_clear(), false, [](ImGuiIO&) {}));
        SDL_GL_SwapWindow(window);
      }
      std::printf("workbench frame: %s\n  of which UI:  %s\nempty frame:     %s\n", frame_stats(frame_ms).c_str(),
                  frame_stats(build_ms).c_str(), frame_stats(empty_ms).c_str());
      return 0;
    }
    if (!options.screenshot_path.empty() && frame >= options.frames) {
      return write_screenshot(options.screenshot_path, options.width_px, options.height_px, error) ? 0 : 1;
    }
    SDL_GL_SwapWindow(window);
    save_layout(interactive ? options.imgui_ini_path : std::string(), false);
    if (interactive && workbench.quit_confirmed()) {
      workbench.save_settings();
      return 0;
    }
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
  const bool interactive = options.screenshot_path.empty() && options.measure_frames == 0;
  if (!check_options(options, error)) return 1;
  const Loaded<Theme> theme = load_theme_file(options.theme_path);
  if (!theme.ok()) {
    error = theme.error;
    return 2;
  }
  if (!display_available()) {
    error = "no display: neither DISPLAY nor WAYLAND_DISPLAY is set";
    return 1;
  }
  GlWindow window;
  if (!window.open(window_title(options), options.width_px, options.height_px, interactive, error)) return 1;
  if (!interactive && !check_drawable_size(window.window(), options, error)) return 1;
  ImGuiSession imgui;
  if (!imgui.open(window, interactive ? options.imgui_ini_path : std::string(), error)) return 1;
  return main_loop(options, *theme.value, window.window(), error);
}

}  // namespace eurosim::render
