#pragma once
// `mmmsim view`: a MotionView in a GLFW window (play/pause, step, scrub, mouse camera), or the
// same view recorded headless into a video file with OpenCV's VideoWriter.
//
// Window controls: Space play/pause · ←/→ one frame · ↓/↑ ten frames · Home/End first/last ·
// click or drag on the bar at the bottom to scrub · left drag rotate · right drag pan ·
// scroll zoom · C collision highlight on/off · R reset the camera · Q or Esc quit.
#include <filesystem>
#include <opencv2/core.hpp>

#include "mmmsim/render/gl_context.hpp"
#include "mmmsim/render/motion_view.hpp"

namespace mmmsim::render {

struct ViewerOptions {
  int width = 1280, height = 720;   ///< window or video size (pixels)
  double speed = 1.0;               ///< playback speed (1 = real time)
  GlBackend backend = GlBackend::Auto;  ///< the window needs GLFW; video works with either
  int quit_after_frames = 0;        ///< window: close after this many drawn frames (tests); 0 = never
};

/// Opens the window and returns when it is closed. Throws std::runtime_error without a display.
void runViewer(MotionView& view, const ViewerOptions& options);

/// Writes the view of every video frame (at `fps`, 0 = the motion's rate, at most 60) to `path`
/// (.mp4: mp4v codec, .avi: MJPG), atomically (a temporary file renamed into place). Returns the
/// number of video frames.
int recordVideo(MotionView& view, const std::filesystem::path& path, const ViewerOptions& options, double fps = 0);

/// One frame of the view as the video shows it (BGR, options.width × options.height, headless).
cv::Mat renderViewFrame(MotionView& view, int frame, const ViewerOptions& options);

}  // namespace mmmsim::render
