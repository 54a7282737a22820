#include "icerender/sequence.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "icerender/overlay.hpp"
#include "ice/util/atomic_file.hpp"
#include "ice/util/format.hpp"

extern char** environ;

namespace ice::render {

namespace fs = std::filesystem;
using nlohmann::json;

SequenceFrame nearest_frame(const std::vector<double>& times, double t) {
  if (times.empty()) throw Error("the run has no frames");
  auto it = std::lower_bound(times.begin(), times.end(), t);
  int k = static_cast<int>(it - times.begin());
  if (k == static_cast<int>(times.size())) k = static_cast<int>(times.size()) - 1;
  else if (k > 0 && t - times[k - 1] <= times[k] - t) k = k - 1;
  return {k, times[k], -1};
}

std::vector<SequenceFrame> frames_between(const std::vector<double>& times, double from, double to, double every) {
  if (times.empty()) throw Error("the run has no frames");
  if (!(to >= from)) throw Error("--to (" + fmt(to) + " s) is before --from (" + fmt(from) + " s)");
  from = std::max(from, times.front());
  to = std::min(to, times.back());
  const double eps = 1e-9 * std::max(1.0, std::abs(times.back()));
  std::vector<SequenceFrame> out;
  if (every <= 0) {
    for (int k = 0; k < static_cast<int>(times.size()); ++k)
      if (times[k] >= from - eps && times[k] <= to + eps) out.push_back({k, times[k], -1});
  } else {
    for (long i = 0;; ++i) {
      double t = from + i * every;
      if (t > to + eps) break;
      SequenceFrame f = nearest_frame(times, t);
      if (out.empty() || out.back().frame != f.frame) out.push_back(f);
    }
  }
  if (out.empty())
    throw Error("no stored frame between " + fmt(from) + " s and " + fmt(to) +
                " s (the run has frames from " + fmt(times.front()) + " s to " + fmt(times.back()) + " s)");
  return out;
}

namespace {
std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error("cannot read '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

double event_time(const json& e, const char* key, const std::string& path) {
  std::string flat = std::string(key) + "_time";
  if (e.contains(flat) && e[flat].is_number()) return e[flat].get<double>();
  if (e.contains(key) && e[key].is_object() && e[key].contains("time") && e[key]["time"].is_number())
    return e[key]["time"].get<double>();
  throw Error(path + ": an event has no '" + flat + "'");
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::stringstream ss(line);
  while (std::getline(ss, cell, ',')) {
    cell.erase(0, cell.find_first_not_of(" \t\r"));
    cell.erase(cell.find_last_not_of(" \t\r") + 1);
    out.push_back(cell);
  }
  return out;
}
}  // namespace

std::vector<EventTimes> read_events(const std::string& path) {
  const std::string text = read_text(path);
  std::vector<EventTimes> events;
  size_t first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) throw Error(path + ": empty events file");
  if (text[first] == '{' || text[first] == '[') {
    json j = json::parse(text, nullptr, false);
    if (j.is_discarded()) throw Error(path + ": not valid JSON");
    const json& list = j.is_object() ? (j.contains("events") ? j["events"] : json()) : j;
    if (!list.is_array()) throw Error(path + ": no \"events\" array");
    for (const auto& e : list) {
      if (!e.is_object()) throw Error(path + ": each event must be an object");
      events.push_back({event_time(e, "start", path), event_time(e, "peak", path), event_time(e, "end", path)});
    }
  } else {
    std::stringstream ss(text);
    std::string line;
    int cs = -1, cp = -1, ce = -1;
    bool header = false;
    int line_no = 0;
    while (std::getline(ss, line)) {
      ++line_no;
      if (line.find_first_not_of(" \t\r") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
      auto cells = split_csv(line);
      if (!header) {
        for (int i = 0; i < static_cast<int>(cells.size()); ++i) {
          if (cells[i].rfind("start_time", 0) == 0) cs = i;
          if (cells[i].rfind("peak_time", 0) == 0) cp = i;
          if (cells[i].rfind("end_time", 0) == 0) ce = i;
        }
        if (cs < 0 || cp < 0 || ce < 0)
          throw Error(path + ": the header must name start_time, peak_time and end_time columns");
        header = true;
        continue;
      }
      auto cell = [&](int i) {
        if (i >= static_cast<int>(cells.size())) throw Error(path + ":" + std::to_string(line_no) + ": too few columns");
        char* end = nullptr;
        double v = std::strtod(cells[i].c_str(), &end);
        if (end == cells[i].c_str() || *end != '\0')
          throw Error(path + ":" + std::to_string(line_no) + ": '" + cells[i] + "' is not a number");
        return v;
      };
      events.push_back({cell(cs), cell(cp), cell(ce)});
    }
    if (!header) throw Error(path + ": no header line");
  }
  for (const auto& e : events)
    if (!(e.start <= e.peak && e.peak <= e.end)) throw Error(path + ": an event's times are not start <= peak <= end");
  return events;
}

std::vector<SequenceFrame> event_frames(const std::vector<double>& times, const std::vector<EventTimes>& events,
                                        double every, double before, double after) {
  if (events.empty()) throw Error("the events file lists no events");
  std::vector<SequenceFrame> out;
  for (size_t e = 0; e < events.size(); ++e) {
    auto f = frames_between(times, events[e].start - before, events[e].end + after, every);
    for (auto& x : f) x.event = static_cast<int>(e);
    out.insert(out.end(), f.begin(), f.end());
  }
  return out;
}

ResolvedSequence resolve_sequence(const SceneModel& scene, const FrameSource& source, const RenderSpec& spec,
                                  const std::vector<SequenceFrame>& frames) {
  validate(spec);
  ResolvedSequence r;
  RangeAccumulator acc{spec.colour};
  const bool events = std::any_of(frames.begin(), frames.end(), [](const SequenceFrame& f) { return f.event >= 0; });
  r.camera = !spec.camera.empty() ? spec.camera : events ? "interaction" : "iso";
  const CameraPreset preset = r.camera == "custom" ? CameraPreset::iso : parse_preset(r.camera);
  r.moving_camera = r.camera != "custom" && (preset == CameraPreset::edge || preset == CameraPreset::interaction);
  std::vector<Box> zones;
  std::vector<double> times;
  for (const auto& sf : frames) {
    RunFrame f = source.frame(sf.frame);
    check_frame(scene, f);
    if (!spec.range) acc.add(scene, f, spec.damage);
    r.box.add(scene_box(scene, f));
    if (r.moving_camera) {
      zones.push_back(preset == CameraPreset::edge ? edge_box(scene, f) : interaction_box(scene, f));
      if (zones.back().empty()) zones.back() = scene_box(scene, f);
      times.push_back(f.time);
    }
  }
  r.range = spec.range ? *spec.range : acc.range();
  if (r.box.empty()) throw Error("the scene has no bodies to draw");

  r.style.dpi = spec.dpi;
  r.style.font_pt = spec.font_pt;
  r.scene = spec.colour_bar ? scene_rect(spec.width, spec.height, r.style, spec.colour, r.range)
                            : Rect{0, 0, spec.width, spec.height};
  if (spec.labels) r.scene.y0 += header_height(r.style);
  if (r.scene.width() < 16 || r.scene.height() < 16)
    throw Error("the legend (at " + fmt(spec.font_pt) + " pt, " + fmt(spec.dpi) + " dpi) leaves no room for the scene in " +
                std::to_string(spec.width) + " x " + std::to_string(spec.height) +
                " px; use a larger image, a smaller font size or no colour bar");
  const double aspect = static_cast<double>(r.scene.width()) / r.scene.height();
  if (r.camera == "custom") {
    r.cameras.assign(frames.size(), spec.custom_camera);
  } else if (preset == CameraPreset::edge) {
    // The edge camera refits every frame (as it always has): no smoothing.
    for (const Box& b : zones) r.cameras.push_back(edge_camera(b, aspect));
  } else if (preset == CameraPreset::interaction) {
    for (const Box& b : follow_boxes(zones, times, interaction_follow_speed))
      r.cameras.push_back(interaction_camera(b, aspect));
  } else {
    r.cameras.assign(frames.size(), preset_camera(preset, r.box, aspect));
  }
  return r;
}

namespace {
json vec(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }

std::string frame_name(const std::string& prefix, int k) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%05d", k);
  return prefix + buf + ".png";
}
}  // namespace

std::string resolved_spec_json(const RenderSpec& spec, const ResolvedSequence& r, const std::vector<SequenceFrame>& frames) {
  // samples: the resolved value is written by render_sequence (needs the scene).
  json j;
  j["tool"] = "icerender";
  j["width"] = spec.width;
  j["height"] = spec.height;
  j["dpi"] = spec.dpi;
  j["font_pt"] = spec.font_pt;
  if (!r.moving_camera && !r.cameras.empty()) {
    const Camera& c = r.cameras.front();
    j["camera"] = {{"preset", r.camera}, {"eye", vec(c.eye)}, {"target", vec(c.target)}, {"up", vec(c.up)},
                   {"fov_deg", c.fov_deg}};
  } else {
    j["camera"] = r.camera;  // moves: each frame's eye and target are listed with the frame
  }
  j["colour"] = field_name(spec.colour);
  j["damage"] = spec.damage == DamageReduce::max ? "max" : "mean";
  j["range"] = json::array({r.range.lo, r.range.hi});
  j["edges"] = spec.edges;
  j["labels"] = spec.labels;
  j["colour_bar"] = spec.colour_bar;
  j["inset"] = spec.inset;
  j["samples"] = spec.samples;
  j["resolved"] = {{"range_source", spec.range ? "manual" : "series"},
                   {"scene_box", {vec(r.box.lo), vec(r.box.hi)}},
                   {"scene_px", {r.scene.x0, r.scene.y0, r.scene.x1, r.scene.y1}}};
  json list = json::array();
  for (size_t k = 0; k < frames.size(); ++k) {
    json f = {{"frame", frames[k].frame}, {"time", frames[k].time}, {"event", frames[k].event}};
    if (r.moving_camera) f["eye"] = vec(r.cameras[k].eye), f["target"] = vec(r.cameras[k].target);
    list.push_back(f);
  }
  j["frames"] = list;
  return j.dump(2) + "\n";
}

std::unique_ptr<Renderer> make_renderer(const SceneModel& scene, const RenderSpec& spec, const ResolvedSequence& r) {
  return std::make_unique<Renderer>(scene, r.scene.width(), r.scene.height(), resolved_samples(spec, scene.body_count()));
}

Image render_frame(Renderer& renderer, const SceneModel& scene, const RunFrame& frame, const RenderSpec& spec,
                   const ResolvedSequence& r, int position, const LoadCurve& curve, int event) {
  if (renderer.width() != r.scene.width() || renderer.height() != r.scene.height())
    throw Error("render_frame: the renderer is not the sequence's scene size (use make_renderer)");
  if (position < 0 || position >= static_cast<int>(r.cameras.size()))
    throw Error("render_frame: frame " + std::to_string(position) + " is not in the sequence");
  auto colours = body_colours(scene, frame, spec.colour, r.range, spec.damage);
  DrawOptions opt;
  opt.edges = spec.edges;
  opt.edge_width = static_cast<float>(std::max(1.0, spec.dpi / 144.0));
  const Image drawn = renderer.draw(frame, colours, r.cameras[position], r.box, opt);
  Image img(spec.width, spec.height);  // white: the paper of the header and the legend strip
  for (int y = 0; y < drawn.height; ++y) std::copy_n(drawn.at(0, y), 4 * drawn.width, img.at(r.scene.x0, r.scene.y0 + y));
  if (spec.colour_bar) draw_legend(img, r.style, spec.colour, r.range);
  if (spec.labels)
    draw_time_label(img, r.style, frame.time, frame.pushed_length,
                    event >= 0 ? "peak event " + std::to_string(event + 1) : "");
  if (spec.inset) draw_load_inset(img, r.style, r.scene, curve, frame.pushed_length);
  return img;
}

SequenceReport render_sequence(const SceneModel& scene, const FrameSource& source, const RenderSpec& spec,
                               const std::vector<SequenceFrame>& frames, const SequenceOptions& opt,
                               const std::function<void(int, int)>& progress) {
  if (frames.empty()) throw Error("no frames to render");
  const bool single = !opt.single_path.empty();
  if (single && frames.size() != 1) throw Error("a single image needs exactly one frame");
  SequenceReport rep;
  fs::path dir = single ? fs::path(opt.single_path).parent_path() : fs::path(opt.out_dir);
  if (dir.empty()) dir = ".";
  // (the frames are read first, so a damaged run leaves no empty folder)
  ResolvedSequence r = resolve_sequence(scene, source, spec, frames);
  if (!single && !fs::is_directory(dir)) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw Error("cannot create output folder '" + dir.string() + "': " + ec.message());
  }
  rep.range = r.range;
  rep.box = r.box;
  std::vector<std::string> files;
  for (size_t k = 0; k < frames.size(); ++k)
    files.push_back(single ? opt.single_path : (dir / frame_name(opt.prefix, static_cast<int>(k))).string());
  rep.files = files;

  // The resolved spec beside the frames. Frames rendered under another spec
  // are never silently mixed with new ones.
  std::string spec_path = single ? fs::path(opt.single_path).replace_extension(".json").string()
                                 : (dir / "render.json").string();
  rep.spec_path = spec_path;
  RenderSpec used = spec;
  used.samples = resolved_samples(spec, scene.body_count());
  used.camera = r.camera;
  std::string text = resolved_spec_json(used, r, frames);
  if (!opt.source_id.empty()) {
    json j = json::parse(text);
    j["resolved"]["source"] = opt.source_id;
    text = j.dump(2) + "\n";
  }
  bool same = fs::exists(spec_path) && read_text(spec_path) == text;
  bool any_frame = std::any_of(files.begin(), files.end(), [](const std::string& f) { return fs::exists(f); });
  if (!same && any_frame && !opt.force)
    throw Error("'" + (single ? opt.single_path : dir.string()) +
                "' holds frames rendered with a different spec (" + spec_path + "); use --force to re-render or choose another output");
  const bool redo = opt.force || !same;
  if (!same) {
    AtomicPath out(spec_path);
    {
      std::ofstream o(out.temporary());
      o << text;
      if (!o) throw Error("cannot write '" + spec_path + "'");
    }
    out.commit();
    // Frames of an older, longer sequence would end up in a video.
    if (!single)
      for (int k = static_cast<int>(frames.size());; ++k) {
        fs::path stale = dir / frame_name(opt.prefix, k);
        if (!fs::exists(stale)) break;
        fs::remove(stale);
      }
  }

  std::unique_ptr<Renderer> renderer;  // created only if a frame needs drawing
  const LoadCurve curve = !spec.inset ? LoadCurve{} : opt.inset_curve.empty() ? source.loads() : opt.inset_curve;
  for (size_t k = 0; k < frames.size(); ++k) {
    if (!redo && fs::exists(files[k])) {
      ++rep.skipped;
    } else {
      if (!renderer) renderer = make_renderer(scene, used, r);
      RunFrame f = source.frame(frames[k].frame);
      write_png(files[k], render_frame(*renderer, scene, f, used, r, static_cast<int>(k), curve, frames[k].event), spec.dpi);
      ++rep.rendered;
    }
    if (progress) progress(static_cast<int>(k) + 1, static_cast<int>(frames.size()));
  }
  return rep;
}

bool ffmpeg_available() {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::stringstream ss(path);
  std::string d;
  while (std::getline(ss, d, ':')) {
    if (d.empty()) continue;
    if (access((fs::path(d) / "ffmpeg").c_str(), X_OK) == 0) return true;
  }
  return false;
}

void make_video(const std::string& dir, const std::string& prefix, double fps, const std::string& out_path) {
  if (!ffmpeg_available())
    throw Error("ffmpeg not found on PATH: the PNG frames are in '" + dir + "'; install ffmpeg (apt-get install ffmpeg) for --video");
  if (!(fps > 0 && fps <= 240)) throw Error("--fps must be in (0, 240]");
  if (!fs::exists(fs::path(dir) / frame_name(prefix, 0))) throw Error("no frames in '" + dir + "' for the video");
  AtomicPath out(out_path);
  const std::string pattern = (fs::path(dir) / (prefix + "%05d.png")).string();
  const std::string rate = std::to_string(fps);
  std::vector<std::string> args = {"ffmpeg", "-nostdin", "-y", "-loglevel", "error", "-framerate", rate,
                                   "-i", pattern, "-c:v", "libx264", "-pix_fmt", "yuv420p",
                                   "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-f", "mp4", out.temporary()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid;
  if (posix_spawnp(&pid, "ffmpeg", nullptr, nullptr, argv.data(), environ) != 0)
    throw Error("cannot start ffmpeg");
  int status = 0;
  if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw Error("ffmpeg failed making '" + out_path + "' (see its message above)");
  out.commit();
}

}  // namespace ice::render
