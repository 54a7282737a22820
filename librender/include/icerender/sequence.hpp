// Sequences of frames: which run frames to draw, the series-wide colour
// range and camera box, and the render loop that writes numbered PNGs
// (resumable: frames already there are skipped unless forced), the resolved
// spec (render.json) and an index (frames.csv) beside them; then optionally
// an H.264 video through ffmpeg.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "icerender/overlay.hpp"
#include "icerender/renderer.hpp"
#include "icerender/spec.hpp"

namespace ice::render {

struct SequenceFrame {
  int frame = 0;      // index into the run's frames
  double time = 0.0;  // [s]
  int event = -1;     // peak event number (0-based) or -1
};

// The stored frames nearest to from, from + every, ... up to `to` (each at
// most once, in order). every <= 0: every stored frame in [from, to].
// ice::Error if the run has no frame in the interval.
std::vector<SequenceFrame> frames_between(const std::vector<double>& times, double from, double to, double every);
// The frame nearest to t.
SequenceFrame nearest_frame(const std::vector<double>& times, double t);

// A peak load event's times [s] (icefl --events).
struct EventTimes {
  double start = 0.0, peak = 0.0, end = 0.0;
};
// icefl's events.json ({"events": [{"start_time", "peak_time", "end_time", ...}]})
// or events.csv (a header naming start_time*, peak_time*, end_time* columns;
// '#' comments skipped). ice::Error naming the file and what is missing.
std::vector<EventTimes> read_events(const std::string& path);
// For each event, frames from `before` s before its start to `after` s after
// its end, `every` s apart (<= 0: every stored frame).
std::vector<SequenceFrame> event_frames(const std::vector<double>& times, const std::vector<EventTimes>& events,
                                        double every, double before, double after);

struct SequenceOptions {
  std::string out_dir;           // must exist
  std::string prefix = "frame_";  // frame_00000.png, ...
  bool force = false;             // re-render frames that exist
  std::string single_path;        // if set: one image at this path (the sequence must have one frame)
  // Identity of the frames' source (icerender: run path, size, mtime),
  // written into render.json so frames of an older run are not kept.
  std::string source_id;
  // With spec.inset: the inset's F-L record in place of the source's own
  // (icerender --inset-record: a whole run's record beside the frames of one
  // stretch). Empty: the source's. Name it in source_id too.
  LoadCurve inset_curve;
};

struct SequenceReport {
  int rendered = 0, skipped = 0;
  Range range;
  Box box;
  std::string spec_path;  // the resolved spec written
  std::vector<std::string> files;
};

// What a sequence resolves to before drawing: the colour range and the box
// over all its frames (so frames are comparable), the camera of every frame
// (one fixed camera for side/iso/top/custom; edge and interaction move), the
// overlay sizes, and the part of the image the scene is drawn in (the
// header and legend strips, when shown, are the rest: the header along the
// top, the legend at the right or the bottom).
struct ResolvedSequence {
  Range range;
  Box box;
  std::string camera;           // the preset used ("custom" for eye/target)
  std::vector<Camera> cameras;  // one per sequence frame
  bool moving_camera = false;   // edge, interaction
  OverlayStyle style;
  Rect scene;                   // the part of the image the scene is drawn in [px]
};
// The interaction camera follows the zone's box with faces moving at most
// this fast [m/s of simulated time].
inline constexpr double interaction_follow_speed = 0.25;

ResolvedSequence resolve_sequence(const SceneModel& scene, const FrameSource& source, const RenderSpec& spec,
                                  const std::vector<SequenceFrame>& frames);
// The resolved spec as JSON text (what render.json holds).
std::string resolved_spec_json(const RenderSpec& spec, const ResolvedSequence& r,
                               const std::vector<SequenceFrame>& frames);

// A renderer of the scene part of a resolved sequence's images.
std::unique_ptr<Renderer> make_renderer(const SceneModel& scene, const RenderSpec& spec, const ResolvedSequence& r);
// Draws frame `position` of the sequence (the frame itself is `frame`) with
// overlays (legend strip, labels, inset) as the spec says; `renderer` from
// make_renderer.
Image render_frame(Renderer& renderer, const SceneModel& scene, const RunFrame& frame, const RenderSpec& spec,
                   const ResolvedSequence& r, int position, const LoadCurve& curve, int event = -1);

// Renders the sequence. progress(done, total) after each frame.
SequenceReport render_sequence(const SceneModel& scene, const FrameSource& source, const RenderSpec& spec,
                               const std::vector<SequenceFrame>& frames, const SequenceOptions& options,
                               const std::function<void(int, int)>& progress = {});

// ffmpeg on PATH?
bool ffmpeg_available();
// Assembles dir/prefix%05d.png into an H.264 (yuv420p) MP4 at `fps`, written
// atomically. ice::Error if ffmpeg is missing or fails.
void make_video(const std::string& dir, const std::string& prefix, double fps, const std::string& out_path);

}  // namespace ice::render
