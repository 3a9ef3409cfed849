// toyrun render: one shader to PNG/EXR, a frame or a sequence.
#include "cmd_render.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>

#include "cli_common.hpp"
#include "toyrun/clock.hpp"
#include "toyrun/contact_sheet.hpp"
#include "toyrun/harness/batch.hpp"
#include "toyrun/sound.hpp"

namespace toyrun::cli {

Result<RenderJob> make_job(const RenderFlags& f) {
  auto spec = resolve_spec(f.shader, f.scene);
  if (!spec) return std::move(spec).error();
  RenderJob job;
  job.spec = std::move(spec).value();
  job.output = f.output;
  job.pass = f.pass;
  job.pointcloud = f.pointcloud;
  job.pointcloud_pass = f.pointcloud_pass;
  auto opt = from_flag(parse_opt_request(f.opt), "--opt");
  if (!opt) return std::move(opt).error();
  job.opt = *opt;
  job.video.codec = f.codec;
  job.video.crf = f.crf;
  if ((!f.codec.empty() || f.crf >= 0) && !is_video_path(f.output)) {
    return make_error(ErrorKind::kUsage,
                      "--codec and --crf are for a video output (-o .mp4/.webm)");
  }
  RenderSpec& s = job.spec;
  s.target.float_target = f.float_target;
  if (!f.frames.empty()) {
    auto r = from_flag(parse_frame_range(f.frames), "--frames");
    if (!r) return std::move(r).error();
    s.frames = *r;
  }
  if (!(f.fps > 0)) return make_error(ErrorKind::kUsage, "--fps must be positive");
  if (!(f.timeout >= 0)) return make_error(ErrorKind::kUsage, "--timeout must be >= 0");
  s.frame = f.frame;
  s.time = f.time;
  s.fps = f.fps;
  s.timeout_s = f.timeout;
  if (!f.mouse.empty()) {
    auto m = from_flag(parse_mouse(f.mouse), "--mouse");
    if (!m) return std::move(m).error();
    s.mouse = *m;
  }
  if (!f.input.empty()) {
    if (!f.mouse.empty()) {
      return make_error(ErrorKind::kUsage, "--input gives iMouse per frame: no --mouse with it");
    }
    auto t = from_flag(load_input_timeline(f.input), "--input");
    if (!t) return std::move(t).error();
    s.input = std::move(t).value();
  }
  if (!f.date.empty()) {
    auto d = from_flag(parse_date(f.date), "--date");
    if (!d) return std::move(d).error();
    s.date = *d;
  }
  // A long sequence or video tries the optimised compile within a budget, in a child process
  // made before this one's context (compile_plan.hpp).
  job.probe = [spec = job.spec](double budget) { return probe_full_compile(spec, budget); };
  return job;
}

namespace {

nlohmann::json stats_json(const RenderStats& s) {
  return {{"context_ms", s.context_ms},
          {"load_ms", s.load_ms},
          {"compile_ms", s.compile_ms},
          {"upload_ms", s.upload_ms},
          {"draw_ms", s.draw_ms},
          {"first_draw_ms", s.first_draw_ms},
          {"readback_ms", s.readback_ms},
          {"encode_ms", s.encode_ms},
          {"total_ms", s.total_ms},
          {"frames_drawn", s.frames_drawn},
          {"frames_written", s.frames_written},
          {"frames_simulated", s.frames_simulated},
          {"points", s.points},
          {"simulate_ms", s.simulate_ms},
          {"media_decode_ms", s.media.decode_ms},
          {"media_frames_uploaded", s.media.frames_uploaded},
          {"media_analyse_ms", s.media.analyse_ms},
          {"compile_mode", s.compile_mode},
          {"compile_reason", with_flag_names(s.compile_reason)}};
}

void print_stats(const RenderStats& s) {
  std::fprintf(stderr, "compile mode %s%s%s\n", s.compile_mode.c_str(),
               s.compile_reason.empty() ? "" : ": ", with_flag_names(s.compile_reason).c_str());
  std::fprintf(stderr,
               "device    %s (%s)\n"
               "load      %8.2f ms\ncontext   %8.2f ms\ncompile   %8.2f ms  (GL + glslang in "
               "parallel)\nupload    %8.2f ms\ndraw      %8.2f ms  (%d frame%s)\n"
               "  first   %8.2f ms  (the first frame: the driver compiles the shader inside it)\n"
               "simulate  %8.2f ms  (%d frame%s before the first: buffers with feedback)\n"
               "readback  %8.2f ms\nencode    %8.2f ms  (%d file%s)\ntotal     %8.2f ms\n",
               s.device.renderer.c_str(), s.device.backend.c_str(), s.load_ms, s.context_ms,
               s.compile_ms, s.upload_ms, s.draw_ms, s.frames_drawn, s.frames_drawn == 1 ? "" : "s",
               s.first_draw_ms, s.simulate_ms, s.frames_simulated,
               s.frames_simulated == 1 ? "" : "s", s.readback_ms, s.encode_ms, s.frames_written,
               s.frames_written == 1 ? "" : "s", s.total_ms);
  if (s.media.frames_uploaded > 0 || s.media.analyse_ms > 0) {
    std::fprintf(stderr,
                 "media     %8.2f ms  (in draw: %d video frame%s decoded and uploaded; audio "
                 "analysis %.2f ms)\n",
                 s.media.decode_ms + s.media.analyse_ms, s.media.frames_uploaded,
                 s.media.frames_uploaded == 1 ? "" : "s", s.media.analyse_ms);
  }
}

// --sound: the shader's Sound pass (mainSound) into a WAV.
int run_sound(const RenderFlags& f) {
  if (!f.duration) {
    return report_error(make_error(ErrorKind::kUsage, "--sound needs --duration SECONDS"), f.json);
  }
  if (!f.frames.empty() || f.frame || f.time) {
    return report_error(make_error(ErrorKind::kUsage,
                                   "--sound renders the Sound pass from time 0: --frame, "
                                   "--frames and --time are for images"),
                        f.json);
  }
  auto spec = resolve_spec(f.shader, f.scene);
  if (!spec) return report_error(spec.error(), f.json);
  spec->timeout_s = f.timeout;
  auto stats = render_sound_once(*spec, *f.duration, f.sound);
  if (!stats) return report_error(stats.error(), f.json);
  print_warnings(stats->warnings);
  if (f.stats) {
    std::fprintf(stderr,
                 "sound     %lld samples in %d block%s of 512x512\nload      %8.2f ms\n"
                 "context   %8.2f ms\ncompile   %8.2f ms\ndraw      %8.2f ms\n"
                 "readback  %8.2f ms\nencode    %8.2f ms  (WAV)\ntotal     %8.2f ms\n",
                 static_cast<long long>(stats->samples), stats->blocks,
                 stats->blocks == 1 ? "" : "s", stats->load_ms, stats->context_ms,
                 stats->compile_ms, stats->draw_ms, stats->readback_ms, stats->encode_ms,
                 stats->total_ms);
  }
  if (f.json) {
    nlohmann::json j = {{"ok", true},
                        {"sound", f.sound},
                        {"samples", stats->samples},
                        {"blocks", stats->blocks},
                        {"warnings", to_json(stats->warnings)},
                        {"stats",
                         {{"load_ms", stats->load_ms},
                          {"context_ms", stats->context_ms},
                          {"compile_ms", stats->compile_ms},
                          {"draw_ms", stats->draw_ms},
                          {"readback_ms", stats->readback_ms},
                          {"encode_ms", stats->encode_ms},
                          {"total_ms", stats->total_ms}}}};
    std::cout << j.dump(2) << "\n";
  }
  return 0;
}

// --contact-sheet: frames FIRST:LAST:STEP as one grid PNG with their time stamps.
int run_contact_sheet(const RenderFlags& f) {
  if (f.frames.empty()) {
    return report_error(
        make_error(ErrorKind::kUsage, "--contact-sheet needs --frames FIRST:LAST[:STEP]"), f.json);
  }
  auto steps = from_flag(parse_frame_steps(f.frames), "--frames");
  if (!steps) return report_error(steps.error(), f.json);
  // The other frame inputs as a one-frame job would take them (--fps, --mouse, --date...).
  RenderFlags one = f;
  one.frames.clear();
  auto job = make_job(one);
  if (!job) return report_error(job.error(), f.json);
  const std::string& path = f.contact_sheet;
  if (!path.ends_with(".png")) {
    return report_error(make_error(ErrorKind::kUsage, "--contact-sheet " + path +
                                                          ": a contact sheet is written as .png"),
                        f.json);
  }
  auto stats = render_contact_sheet(job->spec, *steps, path);
  if (!stats) return report_error(stats.error(), f.json);
  print_warnings(stats->warnings);
  if (f.stats) {
    std::fprintf(stderr,
                 "sheet     %d tiles, %dx%d\ndraw      %8.2f ms  (%d frames, %d simulated)\n"
                 "encode    %8.2f ms\ntotal     %8.2f ms\n",
                 stats->tiles, stats->width, stats->height, stats->draw_ms, stats->frames_drawn,
                 stats->frames_simulated, stats->encode_ms, stats->total_ms);
  }
  if (f.json) {
    nlohmann::json j = {{"ok", true},
                        {"contact_sheet", f.contact_sheet},
                        {"tiles", stats->tiles},
                        {"width", stats->width},
                        {"height", stats->height},
                        {"warnings", to_json(stats->warnings)}};
    std::cout << j.dump(2) << "\n";
  }
  return 0;
}

// The rules between render's flags (which outputs go together), before anything is read.
Status check_render_flags(const RenderFlags& f) {
  const auto usage = [](const char* text) -> Status { return make_error(ErrorKind::kUsage, text); };
  const bool many = f.shaders.size() > 1 || !f.batch.empty();
  if (f.shaders.empty() && f.batch.empty()) return usage("render needs a shader (or --batch FILE)");
  if (!f.sound.empty() && !f.contact_sheet.empty()) {
    return usage("--sound and --contact-sheet are separate runs");
  }
  if ((!f.pass.empty() || !f.pointcloud.empty()) &&
      (!f.sound.empty() || !f.contact_sheet.empty())) {
    return usage("--pass and --pointcloud are for images (-o), not --sound or --contact-sheet");
  }
  if (!f.contact_sheet.empty()) {
    if (many || !f.output.empty()) {
      return usage("--contact-sheet takes one shader and writes the sheet alone (no -o, no batch)");
    }
    return {};
  }
  if (!f.sound.empty()) {
    if (many) return usage("--sound takes one shader, not a batch");
    if (!f.output.empty()) {
      return usage("--sound writes the WAV alone: render the images (-o) in a run of their own");
    }
    return {};
  }
  if (f.output.empty() && f.pointcloud.empty()) {
    return usage(
        "render needs -o FILE (or --sound FILE.wav, --contact-sheet FILE.png, --pointcloud "
        "FILE.ply)");
  }
  if (many && !f.pointcloud.empty()) return usage("--pointcloud takes one shader, not a batch");
  return {};
}

// One shader to -o (and --pointcloud): the job, its progress line on a terminal, its result.
int run_single(RenderFlags& f) {
  f.shader = f.shaders.front();
  if (harness::has_name_conversion(f.output)) {
    f.output = harness::expand_output_name(f.output, f.shader);
  }
  auto job = make_job(f);
  if (!job) return report_error(job.error(), f.json);
  bool tty = isatty(STDERR_FILENO) && !f.json;
  ProgressFn progress;
  if (tty && job->spec.frames && job->spec.frames->count() > 1) {
    progress = [](int done, int total) {
      std::fprintf(stderr, "\rrendering frame %d/%d", done, total);
      if (done == total) std::fputc('\n', stderr);
      std::fflush(stderr);
    };
  }
  auto stats = render_once(*job, progress);
  if (!stats) return report_error(stats.error(), f.json);
  print_warnings(stats->warnings);
  if (f.stats) print_stats(*stats);
  if (f.json) {
    nlohmann::json j = {{"ok", true},
                        {"output", f.output},
                        {"pointcloud", f.pointcloud},
                        {"warnings", to_json(stats->warnings)},
                        {"device", to_json(stats->device)},
                        {"usage", to_json(stats->usage)},
                        {"stats", stats_json(*stats)}};
    std::cout << j.dump(2) << "\n";
  }
  return 0;
}

int run(RenderFlags& f) {
  if (Status s = check_render_flags(f); !s) return report_error(s.error(), f.json);
  if (!f.contact_sheet.empty()) {
    f.shader = f.shaders.front();
    return run_contact_sheet(f);
  }
  if (!f.sound.empty()) {
    f.shader = f.shaders.front();
    return run_sound(f);
  }
  // --index, --shard, --resume and --list make even one shader a batch (of one).
  if (f.shaders.size() > 1 || !f.batch.empty() || !f.index.empty() || !f.shard.empty() ||
      f.resume || f.list) {
    return run_render_batch(f);
  }
  return run_single(f);
}

// The flags of the frames drawn: time, frame, sequence, fps, inputs, date, time limit.
void add_frame_flags(CLI::App& cmd, RenderFlags& f) {
  cmd.add_option("--time", f.time, "iTime in seconds (default: frame / fps)")
      ->check(real_in(0, kMaxTimeSeconds));
  cmd.add_option("--frame", f.frame, "iFrame (default 0, or floor(time * fps))")
      ->check(integer_in(0, kMaxFrameIndex));
  cmd.add_option("--frames", f.frames,
                 "Render a sequence: FIRST:LAST (inclusive); --contact-sheet takes FIRST:LAST:STEP")
      ->check(not_empty("FIRST:LAST"));
  cmd.add_option("--fps", f.fps, "Frames per second of the fixed timestep")
      ->check(real_in(kMinFps, kMaxFps))
      ->capture_default_str();
  cmd.add_option("--mouse", f.mouse, "iMouse as x,y,z,w in pixels, bottom-left origin")
      ->check(not_empty("x,y or x,y,z,w"));
  cmd.add_option("--input", f.input,
                 "Mouse and keyboard events per frame (JSON: {\"events\": [{\"frame\": 0, "
                 "\"mouse\": \"down\", \"x\": 10, \"y\": 20}, {\"frame\": 2, \"key\": 65, "
                 "\"down\": true}, ...]}; what view --record writes)")
      ->check(not_empty("FILE.json"));
  cmd.add_option("--date", f.date,
                 "iDate as YYYY-MM-DD[THH:MM:SS[.fff]] (default 2025-01-01, advancing with iTime)")
      ->check(not_empty("YYYY-MM-DD[THH:MM:SS[.fff]]"));
  cmd.add_option("--timeout", f.timeout,
                 "Seconds a frame may take before the render is stopped (0: no limit)")
      ->check(real_in(0, kMaxTimeoutSeconds))
      ->capture_default_str();
}

}  // namespace

void register_render(CLI::App& app, int& exit_code) {
  auto flags = std::make_shared<RenderFlags>();
  CLI::App* cmd = app.add_subcommand("render", "Render a shader offscreen to PNG or EXR");
  cmd->add_option("shader", flags->shaders,
                  "Shadertoy-style shader (mainImage); several render as a batch");
  cmd->add_option(
      "-o,--output", flags->output,
      "Output image: .png (RGBA8), .exr/.hdr/.tif (with --float, RGBA32F), or a video of the "
      "frames: .mp4 (H.264), .webm (VP9); a "
      "sequence takes a pattern such as f%04d.png; a batch takes %s, the shader's "
      "file name without its extension (out/%s.png); required unless --sound or "
      "--contact-sheet");
  cmd->add_option("--batch", flags->batch,
                  "Render the shaders listed in FILE (one per line, # comments; -: standard "
                  "input) as a batch, after any given as arguments");
  cmd->add_option("-j,--jobs", flags->jobs, "Batch: worker processes rendering side by side")
      ->capture_default_str();
  add_render_batch_flags(*cmd, *flags);
  add_scene_flags(*cmd, flags->scene);
  add_frame_flags(*cmd, *flags);
  cmd->add_option("--opt", flags->opt,
                  "How the driver compiles: auto (GALLIVM_PERF=nopt, unless 60 frames or more "
                  "are drawn and full optimisation compiles within 2 s), full, fast "
                  "(GALLIVM_PERF=nopt), nounroll (loops that do not unroll)")
      ->capture_default_str();
  cmd->add_option("--contact-sheet", flags->contact_sheet,
                  "Write frames FIRST:LAST:STEP (--frames) as one grid PNG, each tile the "
                  "frame's pixels with its index and time below it")
      ->check(not_empty("FILE.png"));
  cmd->add_option("--sound", flags->sound,
                  "Render the Sound pass (a .json export's, or a .glsl file's mainSound) to a "
                  "16-bit stereo 44100 Hz WAV, as the site does (blocks of 512x512 samples)")
      ->check(not_empty("FILE.wav"));
  cmd->add_option("--duration", flags->duration, "--sound: seconds of sound")
      ->check(real_in(1.0 / kSoundSampleRate, kMaxSoundSeconds));
  cmd->add_option("--codec", flags->codec,
                  "Video: an FFmpeg encoder (default libx264 for .mp4, libvpx-vp9 for .webm)")
      ->check(not_empty("an FFmpeg encoder name"));
  cmd->add_option("--crf", flags->crf,
                  "Video: constant quality (x264 0-51, VP9 0-63; lower is better)")
      ->check(integer_in(0, 63));
  cmd->add_option("--pass", flags->pass,
                  "Write this pass's output instead of the Image pass's: Buffer A..D (also A, a, "
                  "bufferA), Cube A (six files, suffixes _px _nx _py _ny _pz _nz) or Image; "
                  "the names toyrun info shows")
      ->check(not_empty("a pass name"));
  cmd->add_option("--pointcloud", flags->pointcloud,
                  "Write the hit pixels (w == 1) of --pointcloud-pass, whose xyz is a world "
                  "position, as a binary PLY coloured from the Image pass")
      ->check(not_empty("FILE.ply"));
  cmd->add_option("--pointcloud-pass", flags->pointcloud_pass, "The position pass of --pointcloud")
      ->check(not_empty("a pass name"))
      ->capture_default_str();
  cmd->add_flag("--float", flags->float_target,
                "Render to RGBA32F (no clamping, NaN/Inf kept; a buffer's raw values with --pass)");
  cmd->add_flag("--stats", flags->stats, "Print where the time went");
  cmd->add_flag("--json", flags->json, "Print the result (or the diagnostics) as JSON");
  cmd->callback([flags, &exit_code] { exit_code = run(*flags); });
}

}  // namespace toyrun::cli
