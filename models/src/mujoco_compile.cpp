#include "mmmsim/models/mujoco_compile.hpp"

#include <array>
#include <cstring>
#include <memory>
#include <mutex>

#include "mmmsim/core/error.hpp"

namespace mmmsim::models {

namespace {

std::string trimmed(const char* text) {
  std::string s(text);
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ' || s.back() == '\r')) s.pop_back();
  return s;
}

std::mutex& loadMutex() {
  static std::mutex m;
  return m;
}

// MuJoCo may report compiler warnings through mju_user_warning; capture them while loading.
std::string* g_captured = nullptr;
void captureWarning(const char* msg) {
  if (!g_captured) return;
  if (!g_captured->empty()) *g_captured += "\n";
  *g_captured += trimmed(msg);
}

struct WarningCapture {
  std::string text;
  void (*previous)(const char*);
  WarningCapture() : previous(mju_user_warning) {
    g_captured = &text;
    mju_user_warning = captureWarning;
  }
  ~WarningCapture() {
    mju_user_warning = previous;
    g_captured = nullptr;
  }
};

// "<source>: MuJoCo: <message>" (appended piecewise: GCC 12 warns falsely on chained +).
std::string mujocoMessage(const std::string& source, const std::string& message) {
  std::string s = source;
  s.append(": MuJoCo: ").append(message);
  return s;
}

mjModel* load(const char* file, const mjVFS* vfs, const std::string& source, std::string* warning) {
  std::array<char, 2048> error{};
  WarningCapture capture;
  mjModel* m = mj_loadXML(file, vfs, error.data(), static_cast<int>(error.size()));
  if (!m) throw InputError(mujocoMessage(source, trimmed(error.data())));
  if (warning) {
    *warning = capture.text;
    if (error[0] != '\0') {
      if (!warning->empty()) warning->push_back('\n');
      warning->append(trimmed(error.data()));
    }
  }
  return m;
}

}  // namespace

mjModel* compileMjcf(const std::string& text, const std::string& source, std::string* warning) {
  std::lock_guard<std::mutex> lock(loadMutex());
  auto vfs = std::make_unique<mjVFS>();  // large (mjMAXVFS names): keep it off the stack
  mj_defaultVFS(vfs.get());
  const char* file = "model.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), file, static_cast<int>(text.size())) != 0)
    throw InputError(mujocoMessage(source, "could not create the virtual file"));
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), file)], text.data(), text.size());
  struct Cleanup {
    mjVFS* v;
    ~Cleanup() { mj_deleteVFS(v); }
  } cleanup{vfs.get()};
  return load(file, vfs.get(), source, warning);
}

mjModel* compileMjcfFile(const std::string& path, std::string* warning) {
  std::lock_guard<std::mutex> lock(loadMutex());
  return load(path.c_str(), nullptr, path, warning);
}

}  // namespace mmmsim::models
