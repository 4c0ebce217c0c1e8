// The lab's window and frame loop, in the shape of Dear ImGui's example_glfw_opengl3. What the lab does is
// the model (model/lab_model.h); what draws and reads the mouse is in app/shell/.
#include "shell/lab.h"

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <chrono>
#include <filesystem>
#include <iostream>

#include "model/session_autosave.h"
#include "model/shadertoy_import.h"
#include "settings/session.h"
#include "settings/user_path.h"
#include "shell/lab_shell.h"
#include "shell/panel_table.h"
#include "shell/view_registry.h"
#include "vislab/util/error.h"

namespace vislab::app {

namespace {

// The command line's choices over the last session (interactive runs) or a --session file.
void applyOptions(Lab& lab) {
  LabModel& m = lab.model;
  bool restored = false;
  if (const std::string last = autosavePath(lab.opt); !last.empty() && std::filesystem::exists(last)) {
    try {
      m.openSession(last);  // an older or newer session: defaults for what it lacks
      m.message = "restored the last session";
      restored = true;
    } catch (const std::exception& e) {
      m.message = std::string("error: ") + e.what() + " (starting with defaults)";
    }
  }
  if (!lab.opt.session.empty()) {
    m.openSession(lab.opt.session);  // throws: a bad --session is a command-line error
    lab.dialogs.sessionPath = lab.opt.session;
  }
  AppState& s = m.state;
  if (!lab.opt.view.empty() && !viewFromName(lab.opt.view, s.view))
    throw Error("--view " + lab.opt.view, "choose " + viewNames().choices());
  if (!lab.opt.shadertoy.empty()) {
    s.a().shadertoy.file = userPath(lab.opt.shadertoy);  // from the folder the lab was started in
    if (lab.opt.view.empty()) s.view = ViewKind::ShaderToy;
  }
  if (lab.opt.session.empty() && !restored)
    m.isoFromVolume = s.a().raycaster.volume;  // a first start: the default volume's iso from its range
  if (!lab.opt.replay.empty()) s.simulation.replay = lab.opt.replay;  // opened on the first frame (a bad one: said)
  if (!lab.opt.volume.empty()) {
    s.a().raycaster.volume = lab.opt.volume;
    m.isoFromVolume = lab.opt.volume;
    // A volume on the command line is what the user wants to see (unless --view says otherwise, or it feeds a shader).
    if (lab.opt.view.empty() && lab.opt.shadertoy.empty()) s.view = ViewKind::Volume;
  }
  for (int k = 0; k < 4; ++k)
    if (!lab.opt.ichannel[k].empty()) applyChannelOption(k, lab.opt.ichannel[k], s.a().shadertoy, s.a().raycaster);
  if (!lab.opt.keys.empty()) m.keyTrack = glsl::parseKeyTrack(lab.opt.keys);  // throws: a command-line error
  m.solver.setParams(s.simulation.params);
}

// Files dropped on the window (or picked from File > Open recent) this frame.
void openDropped(Lab& lab) {
  for (const std::string& f : lab.dropped) {
    try {
      lab.model.openFile(f);
    } catch (const std::exception& e) {
      lab.model.message = std::string("error: ") + e.what();
    }
    rememberFile(lab, f);
  }
  lab.dropped.clear();
}

// Shift+drag draws the rake, Shift+click adds a seed point, where the Streamlines panel seeds so; true when the
// mouse went to the seeds (not to stirring).
bool placeSeeds(VectorSettings& v, const ViewInput& in, glm::vec2 cell) {
  if (!in.shift || !v.streamlines || (v.seeding != SeedMode::Rake && v.seeding != SeedMode::Points)) return false;
  const glm::vec2 c = cell - glm::vec2(0.5f);  // cell centres at integers, as the lines' positions
  if (v.seeding == SeedMode::Points) {
    if (in.leftClicked) v.seedPoints.push_back(c);
  } else if (in.leftClicked) {
    v.rakeX0 = v.rakeX1 = c.x, v.rakeY0 = v.rakeY1 = c.y;
  } else {
    v.rakeX1 = c.x, v.rakeY1 = c.y;
  }
  return true;
}

// The user stirs the smoke by dragging over the 2D view (or places seeds with Shift).
void stirFromMouse(Lab& lab) {
  const ViewInput in = sideInput(lab, lab.viewInput);
  if (!in.hovered || !in.leftDown || lab.state().view != ViewKind::Field2D) return;
  glm::vec2 cell;
  const int n = lab.model.solver.dim();
  if (!lab.views(Side::A).field2d().cellAt(in.mouse, n, n, cell)) return;
  if (placeSeeds(lab.state().side(editedSide(lab)).vectors, in, cell)) return;
  lab.model.stir(glm::ivec2(cell), {in.mouseDelta.x, -in.mouseDelta.y});  // screen y down, grid y up
}

// What the panels and the views read this frame, before ImGui draws.
void updateModel(Lab& lab, double dt) {
  stirFromMouse(lab);
  const SeriesStatus series = lab.views(Side::A).volume().pipeline().seriesStatus();
  lab.model.seriesFrames = series.series ? static_cast<int>(series.series->size()) : 0;
  lab.model.frameShown = series.onScreen(lab.state().a().raycaster.frame);
  lab.model.advance(dt);
  readShadertoyKeys(lab);
  openDropped(lab);
  syncFiles(lab, Side::A);
  if (lab.state().compare.enabled) {
    makeSide(lab, Side::B);
    syncFiles(lab, Side::B);
  }
  updateVolumeInfo(lab);
}

void drawUi(Lab& lab) {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  drawMenuBar(lab);
  drawPanels(lab);
  drawViewWindow(lab);
  drawDialogs(lab);
  handleKeys(lab);
  ImGui::Render();
}

void drawWindow(Lab& lab, float dt) {
  renderView(lab, dt);
  updateCompareNumbers(lab);
  gl::Framebuffer::unbind();  // whatever a view left bound, the window is drawn into the default framebuffer
  int fw = 0, fh = 0;
  glfwGetFramebufferSize(lab.window, &fw, &fh);
  glViewport(0, 0, fw, fh);
  glClearColor(0.08f, 0.08f, 0.09f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

// After a frame is drawn: the requested screenshot, the --record frame; true when an offline run is done.
bool afterFrame(Lab& lab) {
  saveRequestedScreenshot(lab);
  ++lab.frame;
  if (lab.recording.active()) recordFrame(lab);
  if (lab.opt.frames <= 0 || lab.frame < lab.opt.frames) return false;
  if (!lab.opt.screenshot.empty()) {
    if (lab.opt.screenshotView)
      saveViewScaled(lab, lab.opt.screenshot, lab.opt.screenshotScale);
    else
      saveWindowPng(lab, lab.opt.screenshot);
  }
  return true;
}

// The moment a frame drawn with a rebuilt program was handed to the display, as Unix seconds (the clock a script
// that saves the file reads).
void traceReload() {
  glFinish();
  const double t = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  std::fprintf(stderr, "reload: on screen at %.6f\n", t);
  std::fflush(stderr);
}

// The live lab's shortest time between frames: the display's refresh period (60 Hz where it does not say). Swapping
// with vsync waits that long on a real display; where nothing waits (Xvfb, a compositor that does not throttle) the
// panels would be redrawn as fast as the processor goes, taking the cores from the view's renders and loads.
double framePeriod() {
  const GLFWvidmode* mode = glfwGetPrimaryMonitor() ? glfwGetVideoMode(glfwGetPrimaryMonitor()) : nullptr;
  const int hz = mode && mode->refreshRate >= 30 && mode->refreshRate <= 500 ? mode->refreshRate : 60;
  return 1.0 / hz;
}

// Live frames at most one a period, on a schedule (a wait that overshoots is made up by the next one, so the frames
// keep the display's rate rather than drifting below it); a frame that ran late starts the schedule again. Input
// ends a wait at once.
class FramePacer {
 public:
  explicit FramePacer(double period) : period_(std::chrono::duration<double>(period)) {}
  void wait() {
    const auto now = std::chrono::steady_clock::now();
    due_ += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period_);
    if (due_ <= now)
      due_ = now;
    else
      glfwWaitEventsTimeout(std::chrono::duration<double>(due_ - now).count());
  }

 private:
  std::chrono::duration<double> period_;
  std::chrono::steady_clock::time_point due_ = std::chrono::steady_clock::now();
};

int loop(Lab& lab) {
  const bool offline = lab.opt.frames > 0;
  FramePacer pacer(framePeriod());
  const double fixedStep = lab.opt.timeStep > 0 ? lab.opt.timeStep : offline ? 1.0 / 60.0 : 0.0;
  auto last = std::chrono::steady_clock::now();
  const auto start = last;
  // VISLAB_FRAME_STATS=1: the median time between frames (after 10 frames of warm-up) printed at the end.
  const bool stats = std::getenv("VISLAB_FRAME_STATS") != nullptr;
  // VISLAB_RELOAD_TRACE=1: the wall-clock time each hot reload is on screen (tests/bench/reload_latency.py).
  const bool trace = std::getenv("VISLAB_RELOAD_TRACE") != nullptr;
  std::vector<double> frameTimes;
  // The session on disk at most 2 s behind the lab (where the lab keeps one: not offline, not with --session).
  SessionAutosave autosave(autosavePath(lab.opt), 2.0);
  while (!glfwWindowShouldClose(lab.window)) {
    glfwPollEvents();
    const auto now = std::chrono::steady_clock::now();
    const double realDt = std::chrono::duration<double>(now - last).count();
    last = now;
    if (stats && lab.frame > 10) frameTimes.push_back(realDt);
    // Deterministic time offline; while recording, one video frame's time per frame (the video plays at lab speed).
    const double dt = lab.recording.active() ? lab.recording.step : fixedStep > 0 ? fixedStep : std::min(realDt, 0.25);
    updateModel(lab, dt);  // the lab's clock (model.clock) moves on by dt
    const int rebuilt =
        lab.watcher.poll(offline ? lab.model.clock : std::chrono::duration<double>(now - start).count());
    drawUi(lab);
    drawWindow(lab, static_cast<float>(dt));
    updateSound(lab);
    const bool done = afterFrame(lab);
    const double elapsed = std::chrono::duration<double>(now - start).count();
    updateFrameRates(lab, elapsed);
    if (done || (lab.opt.seconds > 0.0 && elapsed >= lab.opt.seconds)) break;
    glfwSwapBuffers(lab.window);
    if (trace && rebuilt > 0) traceReload();
    if (!offline && !lab.recording.active()) pacer.wait();
    std::string saveError;
    autosave.update(
        std::chrono::duration<double>(now - start).count(), [&] { return sessionToJson(lab.model.stateToSave()); },
        saveError);
    if (!saveError.empty()) lab.model.message = "error: " + saveError;
  }
  if (stats) printFrameStats(lab, frameTimes);
  return 0;
}

GLFWwindow* openWindow(const LabOptions& opt) {
  glfwSetErrorCallback([](int code, const char* desc) { std::cerr << "glfw error " << code << ": " << desc << "\n"; });
  if (!glfwInit()) throw Error("window", "cannot initialise GLFW (no display? run under xvfb-run or set DISPLAY)");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GL_TRUE);
  GLFWwindow* window = glfwCreateWindow(opt.width, opt.height, "vislab", nullptr, nullptr);
  if (!window) {
    glfwTerminate();
    throw Error("window", "cannot create an OpenGL 3.3 core window");
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(opt.frames > 0 ? 0 : 1);
  if (!gladLoadGL(glfwGetProcAddress)) throw Error("OpenGL", "cannot load the OpenGL 3.3 functions");
  return window;
}

void startImGui(GLFWwindow* window) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // layout is fixed; nothing to persist next to the user's files
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
}

// Runs the lab in an open window; the views live (and are freed) inside, while the GL context does.
int runInWindow(Lab& lab) {
  makeSide(lab, Side::A);
  glfwSetWindowUserPointer(lab.window, &lab);
  glfwSetDropCallback(lab.window, [](GLFWwindow* w, int n, const char** paths) {
    auto* l = static_cast<Lab*>(glfwGetWindowUserPointer(w));
    for (int i = 0; i < n; ++i) l->dropped.emplace_back(paths[i]);
  });
  syncFiles(lab, Side::A);  // the shader and its hints
  loadRecent(lab);
  if (!lab.opt.record.empty())
    startRecording(lab, lab.opt.record, lab.opt.timeStep > 0 ? lab.opt.timeStep : 1.0 / 60.0);
  const int rc = loop(lab);
  stopRecording(lab);
  stopSound(lab);
  if (const std::string last = autosavePath(lab.opt); !last.empty()) {
    try {
      saveSession(last, lab.model.stateToSave());  // written to a temporary file and renamed: never half a file
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << "\n";
    }
  }
  lab.sides = {};
  lab.compare.reset();
  return rc;
}

}  // namespace

int runLab(const LabOptions& opt) {
  checkPanelTable();
  checkViewRegistry();
  Lab lab(opt);
  applyOptions(lab);  // before the window: a bad --session fails fast with error: ... and exit 1
  if (!opt.record.empty() && !recordsVideo(opt.record)) {
    std::error_code ec;
    std::filesystem::create_directories(opt.record, ec);
    if (ec) throw Error("--record " + opt.record, ec.message());
  }
  lab.window = openWindow(opt);
  startImGui(lab.window);
  const int rc = runInWindow(lab);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(lab.window);
  glfwTerminate();
  return rc;
}

}  // namespace vislab::app
