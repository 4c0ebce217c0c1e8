// The menu bar, the dialogs it opens, and the keyboard shortcuts.
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <filesystem>

#include "model/paraview_export.h"
#include "model/volume_pipeline.h"
#include "settings/session.h"
#include "shell/lab_shell.h"
#include "vislab/io/volume_format.h"
#include "vislab/io/volume_io.h"
#include "vislab/util/error.h"
#include "widgets/file_browser.h"

namespace vislab::app {

namespace {
void drawFileMenu(Lab& lab) {
  Dialogs& d = lab.dialogs;
  if (!ImGui::BeginMenu("File")) return;
  if (ImGui::MenuItem("Open...")) d.open = true;  // a session, a volume or a shader, as a dropped file
  if (ImGui::MenuItem("Save session...")) d.session = true, d.sessionSave = true;
  if (ImGui::BeginMenu("Open recent", !lab.recent.empty())) {
    for (const auto& f : lab.recent)
      if (ImGui::MenuItem(f.c_str())) lab.dropped.push_back(f);  // opened like a dropped file, next frame
    ImGui::EndMenu();
  }
  if (ImGui::MenuItem("Save screenshot...")) d.screenshot = true;
  if (!lab.recording.active() && ImGui::MenuItem("Record video...")) d.record = true;
  if (lab.recording.active()) {
    const std::string stop = "Stop recording (" + std::to_string(lab.recording.frames) + " frames)";
    if (ImGui::MenuItem(stop.c_str())) stopRecording(lab);
  }
  if (ImGui::MenuItem("Export for ParaView...")) d.paraview = true;
  if (ImGui::MenuItem("Quit")) glfwSetWindowShouldClose(lab.window, 1);
  ImGui::EndMenu();
}

void drawShortcuts(Lab& lab) {
  if (!lab.dialogs.showShortcuts) return;
  ImGui::SetNextWindowPos(ImVec2(420, 60), ImGuiCond_Appearing);
  ImGui::Begin("Shortcuts (F1)", &lab.dialogs.showShortcuts, ImGuiWindowFlags_AlwaysAutoResize);
  ImGui::TextUnformatted(
      "Ctrl+Z / Ctrl+Y   undo / redo any settings change\n"
      "Space             pause or run the simulation\n"
      "R                 reset the camera (height plot, volume)\n"
      "F1                this list\n"
      "Mouse             drag on the 2D field stirs it; in 3D views left drag rotates,\n"
      "                  right drag pans (height plot) or zooms (volume), wheel zooms\n"
      "Drop a file       a volume, a .glsl ShaderToy shader or a .json session");
  ImGui::End();
}

void drawScreenshotDialog(Lab& lab) {
  Dialogs& d = lab.dialogs;
  if (d.screenshot) {
    ImGui::OpenPopup("Save screenshot");
    d.screenshot = false;
  }
  if (!ImGui::BeginPopupModal("Save screenshot", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::InputText("path (.png)", &d.screenshotPath);
  ImGui::Checkbox("view only (not the whole window)", &d.screenshotViewOnly);
  ImGui::BeginDisabled(!d.screenshotViewOnly);
  ImGui::Checkbox("2x resolution", &d.screenshotDouble);
  ImGui::EndDisabled();
  helpMarker(
      "The view renders once more at twice its size for the picture (for figures in papers). The "
      "isolines and labels drawn over the 2D view are in window screenshots only.");
  if (ImGui::Button("Save")) {
    d.screenshotPending = true;  // written after this frame is drawn
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

// The session's movie as `vislab animate` makes it at 25 frames a second (its keyframes, a series played), the edited
// side's volume view at each frame; none where nothing moves.
// The edited side's volume view as volume.vti (or .pvti) and view.py; the result lines stay in the dialog.
void exportParaView(Lab& lab) {
  Dialogs& d = lab.dialogs;
  const VolumeScene* scene = lab.views(editedSide(lab)).volume().pipeline().scene();
  try {
    if (!scene) throw Error("Export for ParaView", "no volume is loaded yet (open one in the Raycaster panel)");
    ParaViewExport e;
    e.dir = d.paraviewDir, e.pieces = d.paraviewPieces, e.width = lab.viewSize.x, e.height = lab.viewSize.y;
    e.madeBy = "the lab, File > Export for ParaView";
    const SeriesStatus series = lab.views(editedSide(lab)).volume().pipeline().seriesStatus();
    if (series.series && series.series->size() > 1) e.series = series.series;
    std::vector<std::string> more;
    addParaViewMovie(lab.state(), editedSide(lab), 0.0, "Export for ParaView", "a duration (Keyframes panel)", more, e);
    const auto pv = exportForParaView(lab.state().side(editedSide(lab)).raycaster, scene->volume, e);
    d.paraviewResult = "wrote " + d.paraviewDir + "/" + pv.dataFile + " and view.py\nrun: pvbatch " + d.paraviewDir +
                       "/view.py --screenshot out.png";
    if (pv.animation.frames > 0)
      d.paraviewResult += "\nthe movie (" + std::to_string(pv.animation.frames) + " frames): pvbatch " + d.paraviewDir +
                          "/view.py --animate frames/frame.png";
    for (const auto& k : pv.skipped) d.paraviewResult += "\nnot in ParaView, left out: " + k;
    lab.model.message = "exported for ParaView: " + d.paraviewDir;
  } catch (const std::exception& e) {
    d.paraviewResult = std::string("error: ") + e.what();
  }
}

void drawParaViewDialog(Lab& lab) {
  Dialogs& d = lab.dialogs;
  if (d.paraview) {
    ImGui::OpenPopup("Export for ParaView");
    d.paraview = false;
    d.paraviewResult.clear();
  }
  if (!ImGui::BeginPopupModal("Export for ParaView", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::TextUnformatted("The volume view's data and a pvbatch script of the same view (TFs, camera, mode).");
  ImGui::InputText("folder", &d.paraviewDir);
  ImGui::InputInt("pieces", &d.paraviewPieces);
  d.paraviewPieces = std::max(1, d.paraviewPieces);
  helpMarker(
      "1: one volume.vti. N > 1: volume.pvti with N slabs along z, which ParaView spreads over the ranks of "
      "`mpiexec -n N pvbatch view.py`.");
  if (ImGui::Button("Export")) exportParaView(lab);
  ImGui::SameLine();
  if (ImGui::Button("Close")) ImGui::CloseCurrentPopup();
  if (!d.paraviewResult.empty()) ImGui::TextWrapped("%s", d.paraviewResult.c_str());
  ImGui::EndPopup();
}

void drawRecordDialog(Lab& lab) {
  Dialogs& d = lab.dialogs;
  if (d.record) {
    ImGui::OpenPopup("Record video");
    d.record = false;
  }
  if (!ImGui::BeginPopupModal("Record video", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::InputText("path", &d.recordPath);
  helpMarker(
      ".mp4: H.264, .webm: VP9 (FFmpeg's libraries), anything else: a folder of frame_NNNNN.png. Written "
      "as <path>.part and renamed when you stop (File > Stop recording), so a file under the name is whole.");
  ImGui::InputInt("frames per second", &d.recordFps);
  d.recordFps = std::clamp(d.recordFps, 1, 240);
  ImGui::TextDisabled("while recording the lab clock steps 1/%d s per frame: the video plays at the lab's speed",
                      d.recordFps);
  if (ImGui::Button("Start")) {
    try {
      startRecording(lab, d.recordPath, 1.0 / d.recordFps);
      lab.model.message = "recording to " + d.recordPath + " (File > Stop recording)";
    } catch (const std::exception& e) {
      lab.model.message = std::string("error: ") + e.what();
    }
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
  ImGui::SameLine();  // on the buttons' row: the dialog keeps its width (and its buttons their places)
  browseButton("record", d.recordPath, d.browseFolder, {".mp4", ".webm"});
  ImGui::EndPopup();
}

void saveOrOpenSession(Lab& lab) {
  Dialogs& d = lab.dialogs;
  try {
    if (d.sessionSave) {
      saveSession(d.sessionPath, lab.model.stateToSave());
      lab.model.message = "saved " + d.sessionPath;
    } else {
      lab.model.openSession(d.sessionPath);
    }
    rememberFile(lab, d.sessionPath);
  } catch (const std::exception& e) {
    lab.model.message = std::string("error: ") + e.what();  // the GUI keeps running with its previous state
  }
}

void drawSessionDialog(Lab& lab) {
  Dialogs& d = lab.dialogs;
  if (d.session) {
    ImGui::OpenPopup("Session file");
    d.session = false;
  }
  if (!ImGui::BeginPopupModal("Session file", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::InputText("path", &d.sessionPath);
  if (ImGui::Button(d.sessionSave ? "Save" : "Open")) {
    saveOrOpenSession(lab);
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
  ImGui::SameLine();
  browseButton("session", d.sessionPath, d.browseFolder, {".json"});
  ImGui::EndPopup();
}

// File > Open: one browser over everything the lab opens (sessions, shadertoy.com exports, shaders, volumes); the
// pick is opened as a dropped file is.
void drawOpenDialog(Lab& lab) {
  Dialogs& d = lab.dialogs;
  if (d.open) {
    ImGui::OpenPopup("Open file");
    d.open = false;
    std::error_code ec;
    if (d.browseFolder.empty()) d.browseFolder = std::filesystem::current_path(ec).string();
  }
  if (!ImGui::BeginPopupModal("Open file", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  std::vector<std::string> kinds = io::formatExtensions(false);
  for (const char* e : {".json", ".glsl", ".frag"}) kinds.push_back(e);
  std::string chosen;
  if (fileBrowser(d.browseFolder, chosen, kinds)) {
    lab.dropped.push_back(chosen);
    ImGui::CloseCurrentPopup();
  }
  ImGui::TextDisabled("sessions and shadertoy.com exports (.json), shaders (.glsl, .frag), volumes");
  if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}
}  // namespace

void drawMenuBar(Lab& lab) {
  if (!ImGui::BeginMainMenuBar()) return;
  drawFileMenu(lab);
  if (ImGui::BeginMenu("Edit")) {
    if (ImGui::MenuItem("Undo", "Ctrl+Z", false, lab.model.history.canUndo())) lab.model.undo();
    if (ImGui::MenuItem("Redo", "Ctrl+Y", false, lab.model.history.canRedo())) lab.model.redo();
    if (ImGui::MenuItem("Shortcuts", "F1")) lab.dialogs.showShortcuts = true;
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    const auto& names = viewNames();
    for (int v = 0; v < names.count(); ++v)
      if (ImGui::MenuItem(names.name(v), nullptr, lab.state().view == static_cast<ViewKind>(v)))
        lab.state().view = static_cast<ViewKind>(v);
    ImGui::EndMenu();
  }
  if (lab.recording.active())
    ImGui::TextColored(ImVec4(1.0f, 0.25f, 0.2f, 1.0f), "REC %.1f s", lab.recording.frames * lab.recording.step);
  const std::string& message = lab.model.message;
  if (!message.empty()) ImGui::TextColored(ImVec4(1.0f, 0.7f, 0.4f, 1.0f), "%s", message.c_str());
  ImGui::EndMainMenuBar();
}

void drawDialogs(Lab& lab) {
  drawSessionDialog(lab);
  drawOpenDialog(lab);
  drawScreenshotDialog(lab);
  drawParaViewDialog(lab);
  drawRecordDialog(lab);
  drawShortcuts(lab);
}

// Undo/redo (Ctrl+Z / Ctrl+Y), space pauses the simulation, R resets the camera of the view, F1 lists
// the shortcuts; only when ImGui does not want the keyboard (a text field has focus).
void handleKeys(Lab& lab) {
  const ImGuiIO& io = ImGui::GetIO();
  if (!io.WantCaptureKeyboard) {
    if (io.KeyCtrl && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Z))) lab.model.undo();
    if (io.KeyCtrl && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Y))) lab.model.redo();
    if (!io.KeyCtrl && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Space)))
      lab.state().simulation.running = !lab.state().simulation.running;
    if (!io.KeyCtrl && ImGui::IsKeyPressed('R')) lab.model.resetCamera();
    if (ImGui::IsKeyPressed(GLFW_KEY_F1)) lab.dialogs.showShortcuts = !lab.dialogs.showShortcuts;
  }
  // A settings change becomes one undo step once the mouse is released (a drag is one step).
  if (!ImGui::IsMouseDown(ImGuiMouseButton_Left) && !ImGui::IsMouseDown(ImGuiMouseButton_Right)) lab.model.recordEdit();
}

}  // namespace vislab::app
