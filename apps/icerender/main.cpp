// icerender: off-screen pictures and videos of an icesim run (OSMesa).
// Argument parsing only; the work is in librender (icerender/*.hpp).
#include <CLI/CLI.hpp>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <optional>
#include <unistd.h>

#include "icerender/sequence.hpp"
#include "ice/analysis.hpp"
#include "ice/run_file.hpp"
#include "ice/version.hpp"

using namespace ice;
using namespace ice::render;

namespace {

Vec3 vec3(const std::vector<double>& v, const char* name) {
  if (v.size() != 3) throw Error(std::string("--") + name + " needs x,y,z");
  return Vec3(v[0], v[1], v[2]);
}

// A file's path, size and modification time: frames drawn from an older
// version of it are not kept.
std::string file_identity(const std::string& path) {
  namespace fs = std::filesystem;
  return fs::absolute(path).string() + " size " + std::to_string(fs::file_size(path)) + " mtime " +
         std::to_string(fs::last_write_time(path).time_since_epoch().count());
}

int run(int argc, char** argv) {
  CLI::App app{
      "icerender: off-screen OpenGL (OSMesa) pictures of an icesim run.\n"
      "Draws every element as its polyhedron at its pose, the translucent water surface, the structure and\n"
      "the static ice cover, coloured by a field with a colour bar, and writes numbered PNGs (frame_00000.png,\n"
      "...) plus the resolved spec (render.json) into the output folder; -o FILE.png writes one image.\n"
      "Frames already rendered with the same spec are skipped (resumable) unless --force.\n\n"
      "Examples:\n"
      "  icerender run.h5 -o last.png --camera iso --color damage          # the last frame\n"
      "  icerender run.h5 -o frames/ --from 10 --to 40 --every 0.5 --inset  # a sequence with the F-L inset\n"
      "  icerender run.h5 -o events/ --events events.json --video events.mp4  # interaction camera\n"
      "  icerender run.h5 -o fig.png --time 20 --size 120x80mm --dpi 300 --font-size 8  # a print figure\n"
      "Units: times in s, lengths in m, speeds in m/s; print sizes in mm, cm or in, text in pt.",
      "icerender"};
  app.set_help_flag("-h,--help", "show this help and exit");
  std::string run_path, out, spec_path, camera, colour, damage, events_path, video, size, inset_record;
  std::vector<double> eye, target, up, range;
  std::optional<double> fov, from, to, time, dpi, font_pt;
  double every = 0.0, before = 2.0, after = 2.0, fps = 10.0;
  std::optional<int> width, height, frame_index, samples;
  bool last = false, inset = false, no_labels = false, no_edges = false, no_bar = false, force = false, quiet = false;

  app.add_option("run", run_path, "icesim run file (run.h5)")->required();
  app.add_option("-o,--output", out, "output folder for a sequence, or FILE.png for one image")->required();
  app.add_option("--spec", spec_path, "render spec JSON (keys: docs/user-guide.md); options below override it");
  app.add_option("--camera", camera,
                 "camera preset: iso (default; the whole scene), side, top, edge (follows the ice edge at the\n"
                 "structure), interaction (the structure and the ice and rubble at it, following the rubble;\n"
                 "the default with --events)");
  app.add_option("--eye", eye, "custom camera eye x,y,z [m] (with --target)")->delimiter(',')->expected(3);
  app.add_option("--target", target, "custom camera target x,y,z [m]")->delimiter(',')->expected(3);
  app.add_option("--up", up, "custom camera up x,y,z (default 0,0,1)")->delimiter(',')->expected(3);
  app.add_option("--fov", fov, "vertical field of view [degrees] (default 30)");
  app.add_option("--color,--colour", colour, "colour by: fragment (default), damage, speed, elevation");
  app.add_option("--damage", damage, "a body's damage from its beams: max (default) or mean");
  app.add_option("--range", range, "fixed colour range lo,hi in the field's units (default: over the whole sequence)")
      ->delimiter(',')->expected(2);
  app.add_option("--width", width, "image width [px] (default 1280)");
  app.add_option("--height", height, "image height [px] (default 720)");
  app.add_option("--size", size, "print size instead of --width/--height: WxHmm, WxHcm or WxHin (e.g. 120x80mm), at --dpi");
  app.add_option("--dpi", dpi, "output resolution [dots per inch] (default 96): sizes the text, lines and --size, and is\n"
                               "recorded in the PNG (e.g. 300 for print)");
  app.add_option("--font-size", font_pt, "text size [pt] at --dpi (default 9)");
  app.add_option("--samples", samples, "multisampling 1 or 4; 0 = auto (default: 4 up to 10 000 bodies, else 1)");
  app.add_option("--from", from, "sequence start time [s] (default: first frame)");
  app.add_option("--to", to, "sequence end time [s] (default: last frame)");
  app.add_option("--every", every, "time between sequence frames [s] (default: every stored frame)");
  app.add_option("--time", time, "one frame: the stored frame nearest to this time [s]");
  app.add_option("--frame", frame_index, "one frame: this stored frame index (0-based)");
  app.add_flag("--last", last, "one frame: the last stored frame (default for -o FILE.png)");
  app.add_option("--events", events_path, "icefl's events.json or events.csv: frames around each peak load event");
  app.add_option("--before", before, "with --events: start this long before each event's start [s] (default 2)");
  app.add_option("--after", after, "with --events: end this long after each event's end [s] (default 2)");
  app.add_flag("--inset", inset, "draw the F-L record with a marker at the current L (lower right)");
  app.add_option("--inset-record", inset_record,
                 "the inset's F-L record from this file instead of the run's own (implies --inset): another run\n"
                 "file or icefl's CSV record, e.g. a whole ensemble run's record.csv beside one stretch's frames");
  app.add_flag("--no-labels", no_labels, "no time / L text");
  app.add_flag("--no-edges", no_edges, "no element edge lines");
  app.add_flag("--no-colour-bar,--no-color-bar", no_bar, "no colour bar or legend");
  app.add_flag("--force", force, "re-render frames that exist (and replace a different render.json)");
  app.add_option("--video", video, "also assemble the frames into an H.264 MP4 (needs ffmpeg)");
  app.add_option("--fps", fps, "video frame rate [1/s] (default 10)");
  app.add_flag("-q,--quiet", quiet, "no progress output");
  app.set_version_flag("--version", std::string("icerender ") + ice::code_version() + ", commit " + ice::code_commit());
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "icerender: error: " << e.what() << " (see --help)\n";
    return 2;
  }

  RenderSpec spec = spec_path.empty() ? RenderSpec{} : read_spec(spec_path);
  if (!camera.empty()) {
    parse_preset(camera);
    spec.camera = camera;
  }
  if (!eye.empty() || !target.empty()) {
    if (eye.empty() || target.empty()) throw Error("a custom camera needs both --eye and --target");
    spec.camera = "custom";
    spec.custom_camera.eye = vec3(eye, "eye");
    spec.custom_camera.target = vec3(target, "target");
  }
  if (!up.empty()) spec.custom_camera.up = vec3(up, "up");
  if (fov) spec.custom_camera.fov_deg = *fov;
  if (!colour.empty()) spec.colour = parse_field(colour);
  if (!damage.empty()) {
    if (damage != "max" && damage != "mean") throw Error("--damage must be max or mean");
    spec.damage = damage == "max" ? DamageReduce::max : DamageReduce::mean;
  }
  if (!range.empty()) spec.range = Range{range[0], range[1]};
  if (width) spec.width = *width;
  if (height) spec.height = *height;
  if (dpi) spec.dpi = *dpi;
  if (font_pt) spec.font_pt = *font_pt;
  if (!size.empty()) {
    if (width || height) throw Error("give either --size or --width/--height");
    const PixelSize px = print_size_pixels(size, spec.dpi);
    spec.width = px.width;
    spec.height = px.height;
  }
  if (samples) spec.samples = *samples;
  if (inset || !inset_record.empty()) spec.inset = true;
  if (no_labels) spec.labels = false;
  if (no_edges) spec.edges = false;
  if (no_bar) spec.colour_bar = false;
  validate(spec);
  if (!video.empty() && !ffmpeg_available())
    throw Error("--video needs ffmpeg, which is not on PATH (apt-get install ffmpeg); nothing rendered");

  // The output is decided before the run is read: FILE.png (any case) is one
  // image; another picture format is refused; anything else is a folder.
  std::string extension = std::filesystem::path(out).extension().string();
  for (char& ch : extension) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  for (const char* other : {".jpg", ".jpeg", ".tif", ".tiff", ".bmp", ".gif", ".webp", ".pdf", ".svg", ".eps"})
    if (extension == other)
      throw Error("-o " + out + ": icerender writes PNG images; give FILE.png for one image or a folder for a sequence");
  const bool single = extension == ".png";

  RunReader reader(run_path);
  SceneModel scene = scene_from_run(reader);
  RunFrames source(reader);
  const std::vector<double> times = source.frame_times();
  if (times.empty()) throw Error(run_path + ": the run has no frames yet");

  const bool one = single || last || time || frame_index;
  std::vector<SequenceFrame> frames;
  if (!events_path.empty()) {
    if (one) throw Error("--events makes a sequence: give an output folder and no --time/--frame/--last");
    frames = event_frames(times, read_events(events_path), every, before, after);
  } else if (one) {
    if (frame_index) {
      if (*frame_index < 0 || *frame_index >= static_cast<int>(times.size()))
        throw Error("--frame " + std::to_string(*frame_index) + " out of range (the run has " +
                    std::to_string(times.size()) + " frames)");
      frames = {{*frame_index, times[*frame_index], -1}};
    } else if (time) {
      frames = {nearest_frame(times, *time)};
    } else {
      frames = {{static_cast<int>(times.size()) - 1, times.back(), -1}};
    }
  } else {
    frames = frames_between(times, from.value_or(times.front()), to.value_or(times.back()), every);
  }

  SequenceOptions opt;
  opt.force = force;
  // A re-run of icesim into the same file must not keep the old frames.
  opt.source_id = file_identity(run_path);
  if (!inset_record.empty()) {
    // The inset draws F [N] against L [m]: a CSV record's width (for line
    // loads) is not used, so any positive value will do.
    const FLRecord record = read_fl_record(inset_record, "", 1.0);
    opt.inset_curve = LoadCurve{record.pushed_length, record.horizontal};
    opt.source_id += "; inset record " + file_identity(inset_record);
  }
  if (single) opt.single_path = out;
  else opt.out_dir = out;
  const bool tty = isatty(STDERR_FILENO);
  auto progress = [&](int done, int total) {
    if (quiet || !tty) return;
    std::fprintf(stderr, "\ricerender: frame %d/%d", done, total);
    if (done == total) std::fprintf(stderr, "\n");
  };
  SequenceReport rep = render_sequence(scene, source, spec, frames, opt, progress);
  if (!quiet)
    std::printf("icerender: %zu frame%s (%d rendered, %d skipped) -> %s; spec %s; %s range [%g, %g]\n", frames.size(),
                frames.size() == 1 ? "" : "s", rep.rendered, rep.skipped, single ? out.c_str() : out.c_str(),
                rep.spec_path.c_str(), field_name(spec.colour).c_str(), rep.range.lo, rep.range.hi);
  if (!video.empty()) {
    if (single) throw Error("--video needs a sequence (an output folder), not one image");
    make_video(out, opt.prefix, fps, video);
    if (!quiet) std::printf("icerender: video %s (%zu frames at %g fps)\n", video.c_str(), frames.size(), fps);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "icerender: error: " << e.what() << "\n";
    return 1;
  }
}
