// clraster command line: a thin front end over the library.
//   clraster render SCENE -o OUT.png|OUT.exr [--width W --height H] [--stats] ...
//   clraster devices
// Every error is one line on stderr (bounded, see image/message_text.hpp) and
// an exit code the same in every subcommand (docs/reliability.md): 0 done,
// 1 input or runtime error, 2 usage, 3 `compare` found a difference. No
// partial output file, and no output over a file the command reads.
#include "cl/program_cache.hpp"
#include "cli/bench_command.hpp"
#include "cli/sequence.hpp"
#include "cli/sequence_mpi.hpp"
#include "cli/video.hpp"
#include "cli/warm_command.hpp"
#include "clraster/clraster.hpp"
#include "compare/compare_command.hpp"
#include "image/atomic_file.hpp"
#include "image/image_plugin.hpp"
#include "image/message_text.hpp"
#include "image/render_output.hpp"
#include "reference/reference_command.hpp"
#include "render/aov.hpp"
#include "render/feature_plan.hpp"
#include "render/memory_budget.hpp"
#include "render/quality_preset.hpp"
#include "scene/scene_error.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>
#include <new>
#include <unistd.h>

#ifndef CLRASTER_VERSION
#define CLRASTER_VERSION "unknown"
#endif

namespace {

constexpr int kExitError = 1, kExitUsage = 2;
constexpr int kMaxImageSide = 1 << 16; // the scene format's own bound on image.width/height

struct RenderArgs {
  std::string scene, out, device, aov, quality;
  std::string format;        // png | exr: the format of `-o -` (stdout)
  std::string stats_json;    // --stats-json FILE
  std::string frames, shard; // --frames A:B[:STEP], --shard I/N
  std::string video;         // --video out.mp4
  bool resume = false;
  int threads = 0;                // --threads: PoCL workers (per rank under mpirun); 0: PoCL's or the rank's share
  int width = 0, height = 0;      // 0: the scene's
  double oit_memory_mib = 2048;   // the transparency node pool's cap
  std::uint64_t memory_limit = 0; // --memory-limit; 0: none
  clr::ReadLimits read_limits;    // --max-scene-size, --max-mesh-size, --max-material-size
  bool stats = false, srgb = false, no_cache = false;
  std::uint32_t tile_height = 16; // RenderOptions::tile_height
  std::uint32_t lanes = 0;        // RenderOptions::lanes (0: the measured default)
  std::vector<std::string> overrides;
};

// `-o -`: the image bytes on stdout, the one output not written through a
// temporary file (a pipe has no old content to keep); a failed write (a
// closed pipe, a full disk behind a redirection) is an error like any other.
void write_to_stdout(const std::string& bytes) {
  std::signal(SIGPIPE, SIG_IGN); // a reader that went away: EPIPE and a message, not a silent death
  std::fflush(stdout);
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(STDOUT_FILENO, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR)
      continue;
    if (n <= 0)
      throw std::runtime_error(std::string("cannot write the image to stdout: ") +
                               (n < 0 ? std::strerror(errno) : "nothing written"));
    done += std::size_t(n);
  }
}

// --video encodes every frame of the range, from 8-bit PNGs: checked before the first frame.
void check_video_request(const RenderArgs& a, const clr::sequence::SequenceOptions& sequence, clr::ImageKind kind,
                         const clr::Scene& scene) {
  if (sequence.range.step != 1 || sequence.shard.count != 1)
    throw std::runtime_error("--video needs every frame of the range in one run (no STEP, no --shard); encode the "
                             "shards' frames with ffmpeg after merging");
  if (kind != clr::ImageKind::png8)
    throw std::runtime_error("--video encodes PNG frames: -o out/frame-%04d.png");
  clr::refuse_to_overwrite_inputs(a.video, scene.source_files);
}

int run_render(const RenderArgs& a) {
  // Every render writes an image: the image plugin loads beside the scene
  // parsing and the cache check instead of after the frame.
  clr::image_plugin::start_loading();
  std::vector<std::string> overrides = a.overrides;
  if (a.width > 0) // 0: not given (the option itself refuses 0 and below)
    overrides.push_back("image.width=" + std::to_string(a.width));
  if (a.height > 0)
    overrides.push_back("image.height=" + std::to_string(a.height));
  clr::Scene scene = clr::load_scene_file(a.scene, overrides, a.read_limits);
  if (!a.quality.empty())
    clr::apply_quality_preset(scene, a.quality); // after --set: the preset's knobs win
  for (const std::string& w : scene.warnings)
    std::cerr << "clraster: warning: " << w << "\n";
  // The name that chooses the format and appears in errors: stdout gets one of its own.
  const bool to_stdout = a.out == "-";
  const std::filesystem::path image_name = to_stdout ? "<stdout>." + a.format : a.out;
  if (!to_stdout && !a.format.empty() && image_name.extension() != "." + a.format)
    throw std::runtime_error("--format " + a.format + " disagrees with the output file " +
                             clr::path_for_message(a.out) + " (--format is for -o -)");
  clr::ImageKind kind = clr::image_kind_for(image_name); // checks the format before any work
  if (!to_stdout && a.frames.empty())
    clr::refuse_to_overwrite_inputs(a.out, scene.source_files);
  if (!a.stats_json.empty())
    clr::refuse_to_overwrite_inputs(a.stats_json, scene.source_files);
  clr::configure_runtime_cache(a.no_cache ? std::filesystem::path() : clr::ProgramCache::default_disk_dir());
  if (a.threads > 0) // read by PoCL when the first OpenCL call loads it, which is later
    setenv("POCL_MAX_PTHREAD_COUNT", std::to_string(a.threads).c_str(), 1);
  clr::RenderOptions options;
  options.device = a.device;
  options.aov = a.aov;
  options.srgb = a.srgb;
  options.disk_cache = !a.no_cache;
  options.oit_memory_cap = std::size_t(a.oit_memory_mib * 1024.0 * 1024.0);
  options.memory_limit = a.memory_limit;
  options.tile_height = a.tile_height;
  options.lanes = a.lanes;
  options.format = kind == clr::ImageKind::png8 ? clr::OutputFormat::rgb8 : clr::OutputFormat::float_rgb;
  if (!a.frames.empty()) {
    clr::sequence::SequenceOptions sequence;
    sequence.range = clr::sequence::parse_frame_range(a.frames);
    if (!a.shard.empty())
      sequence.shard = clr::sequence::parse_shard(a.shard);
    sequence.resume = a.resume;
    if (!a.video.empty())
      check_video_request(a, sequence, kind, scene);
    const bool lead = clr::sequence::launcher_world_size() > 1
                          ? clr::sequence::run_sequence_mpi(scene, options, a.out, sequence, a.threads)
                          : clr::sequence::run_sequence(scene, options, a.out, sequence) == 0;
    if (lead && !a.video.empty())
      clr::sequence::encode_video(a.out, sequence.range.first, sequence.range.last,
                                  scene.animation ? scene.animation->fps : 24.0, a.video);
    return 0;
  }
  clr::Renderer renderer(options);
  clr::RenderResult image = renderer.render(scene);
  for (const std::string& w : renderer.stats().compile.warnings)
    std::cerr << "clraster: warning: " << clr::shorten_for_message(w, clr::kMaxMessageChars) << "\n";
  if (to_stdout)
    write_to_stdout(clr::encode_render_result(image, image_name));
  else
    clr::write_render_result(a.out, image);
  if (!a.stats_json.empty())
    clr::write_file_atomically(a.stats_json, renderer.stats().to_json() + "\n");
  if (a.stats) // on stderr when stdout carries the image
    (to_stdout ? std::cerr : std::cout) << "feature plan:\n"
                                        << clr::make_feature_plan(scene, clr::PlanOptions{a.aov}).describe()
                                        << renderer.stats().describe();
  return 0;
}

int run_plan(const std::string& scene_path, const std::vector<std::string>& overrides, const std::string& aov,
             const std::string& quality, const clr::ReadLimits& limits) {
  clr::Scene scene = clr::load_scene_file(scene_path, overrides, limits);
  if (!quality.empty())
    clr::apply_quality_preset(scene, quality);
  std::cout << clr::make_feature_plan(scene, clr::PlanOptions{aov}).describe();
  return 0;
}

int run_devices() {
  for (const clr::DeviceInfo& d : clr::list_devices())
    std::cout << d.describe() << (d.is_cpu ? "  [cpu]" : "") << "\n";
  return 0;
}

// One line on stderr for a command-line mistake, then exit code 2.
std::string usage_failure(const CLI::App* app, const CLI::Error& e) {
  std::string name = app->get_name();
  for (const CLI::App* parent = app->get_parent(); parent; parent = parent->get_parent())
    name = parent->get_name() + " " + name;
  return "clraster: " + clr::shorten_for_message(e.what(), clr::kMaxMessageChars) + " (see `" + name + " --help`)\n";
}

// A perfect square >= 1, or 0 for the scene's own sample count.
std::string check_sample_count(const std::string& text) {
  long long n = 0;
  try {
    std::size_t used = 0;
    n = std::stoll(text, &used);
    if (used != text.size())
      return "samples must be a whole number";
  } catch (const std::exception&) {
    return "samples must be a whole number";
  }
  if (n < 0 || n > 1 << 20)
    return "samples must be between 0 (the scene's) and 1048576";
  const long long root = std::llround(std::sqrt(double(n)));
  return root * root == n ? std::string() : "samples must be a square (1, 4, 9, 16, ...)";
}

// A validator from a parser that throws std::invalid_argument: its message is the usage error.
template <class F> CLI::Validator parsed_by(F parse, const std::string& name) {
  return CLI::Validator(
      [parse](const std::string& text) {
        try {
          parse(text);
          return std::string();
        } catch (const std::invalid_argument& e) {
          return std::string(e.what());
        }
      },
      name);
}

// A SIZE option (K, M, G, T suffixes) on `cmd` into `bytes`, strictly parsed:
// a bad value is a usage error.
CLI::Option* add_size_option(CLI::App* cmd, const std::string& name, std::uint64_t& bytes, const std::string& help) {
  return cmd
      ->add_option_function<std::string>(
          name, [&bytes](const std::string& text) { bytes = clr::parse_memory_size(text); }, help)
      ->type_name("SIZE")
      ->check(CLI::Validator(
          [](const std::string& text) {
            try {
              clr::parse_memory_size(text);
              return std::string();
            } catch (const std::invalid_argument& e) {
              return std::string(e.what());
            }
          },
          "SIZE"));
}

CLI::Option* add_memory_limit(CLI::App* cmd, std::uint64_t& bytes) {
  return add_size_option(cmd, "--memory-limit", bytes,
                         "cap on the host plus device memory the render plans and grows to, e.g. 512M, 2G (K, M, G, "
                         "T: binary multiples); over it the render fails before it starts");
}

// The size caps of the files a scene reads (docs/reliability.md, "Reading inputs").
void add_read_limits(CLI::App* cmd, clr::ReadLimits& limits) {
  auto cap = [](const char* kind, std::uint64_t bytes) {
    return std::string("largest ") + kind + " file read (default " + clr::format_bytes(bytes) + "; K, M, G, T)";
  };
  add_size_option(cmd, "--max-scene-size", limits.scene_bytes, cap("scene", limits.scene_bytes));
  add_size_option(cmd, "--max-mesh-size", limits.mesh_bytes, cap("mesh", limits.mesh_bytes));
  add_size_option(cmd, "--max-material-size", limits.material_bytes, cap("material (MTL)", limits.material_bytes));
}

} // namespace

int main(int argc, char** argv) {
  CLI::App app{"clraster: a rasterizing renderer in OpenCL kernels"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("clraster ") + CLRASTER_VERSION);
  app.failure_message(usage_failure);
  RenderArgs render;
  CLI::App* cmd_render = app.add_subcommand("render", "render a scene file to an image");
  cmd_render->add_option("scene", render.scene, "scene file (clraster-scene/1 JSON)")->required();
  cmd_render->add_option("-o,--output", render.out, "output image (.png 8-bit or .exr float; - for stdout)")
      ->required();
  CLI::Option* format = cmd_render->add_option("--format", render.format, "png or exr: the format of -o - (stdout)")
                            ->check(CLI::IsMember({"png", "exr"}));
  cmd_render->add_option("--stats-json", render.stats_json,
                         "write the statistics as JSON (schema clraster-stats/1, docs/stats.md) to this file");
  cmd_render->add_option("--width", render.width, "override image.width")->check(CLI::Range(1, kMaxImageSide));
  cmd_render->add_option("--height", render.height, "override image.height")->check(CLI::Range(1, kMaxImageSide));
  cmd_render->add_option("--set", render.overrides, "override a scene value: json.path=value");
  cmd_render->add_option("--device", render.device, "OpenCL device: platform:device or a name substring");
  cmd_render->add_option("--aov", render.aov, "write one quantity instead of the colour: " + clr::aov_name_list());
  cmd_render->add_option("--quality", render.quality, "accuracy preset (docs/accuracy.md), applied after --set")
      ->check(CLI::IsMember(clr::quality_preset_names()));
  cmd_render->add_flag("--stats", render.stats, "print the feature plan, per-stage device times and counters");
  cmd_render->add_flag("--srgb", render.srgb, "sRGB-encode an 8-bit output");
  cmd_render->add_flag("--no-cache", render.no_cache, "do not use the on-disk program cache");
  cmd_render->add_option("--tile-height", render.tile_height, "rows of a screen tile, 16 or 8 (same image; speed)")
      ->check(CLI::IsMember({8, 16}));
  cmd_render
      ->add_option("--lanes", render.lanes,
                   "vector lanes of the kernels, 16 or 8; default: the width measured fastest for the device "
                   "(16 on the CPUs measured) (same image; speed)")
      ->check(CLI::IsMember({8, 16}));
  cmd_render
      ->add_option("--oit-memory", render.oit_memory_mib,
                   "cap of the transparency node pool in MiB (default 2048); fragments beyond it are "
                   "dropped and counted in --stats")
      ->check(CLI::Range(0.001, 1048576.0));
  CLI::Option* frames =
      cmd_render
          ->add_option(
              "--frames", render.frames,
              "render frames A to B (inclusive) of an animated scene, every STEP-th, to -o out/frame-%04d.png; "
              "a manifest.jsonl beside them records each finished frame")
          ->type_name("A:B[:STEP]")
          ->check(parsed_by(clr::sequence::parse_frame_range, "A:B[:STEP]"));
  cmd_render->add_option("--shard", render.shard, "render every N-th frame of --frames from the I-th (from 0)")
      ->type_name("I/N")
      ->check(parsed_by(clr::sequence::parse_shard, "I/N"))
      ->needs(frames);
  cmd_render
      ->add_flag("--resume", render.resume,
                 "skip frames the manifest records and whose files are intact; render the rest")
      ->needs(frames);
  cmd_render
      ->add_option("--threads", render.threads,
                   "PoCL worker threads (POCL_MAX_PTHREAD_COUNT); under mpirun per rank, by default the "
                   "machine's CPUs shared among its ranks")
      ->check(CLI::Range(1, 4096));
  cmd_render->add_option("--video", render.video, "encode the frames into this video with ffmpeg (H.264, .mp4)")
      ->needs(frames);
  CLI::Option* render_limit = add_memory_limit(cmd_render, render.memory_limit);
  add_read_limits(cmd_render, render.read_limits);
  CLI::App* cmd_devices = app.add_subcommand("devices", "list OpenCL devices");
  std::string plan_scene, plan_aov, plan_quality;
  std::vector<std::string> plan_overrides;
  clr::ReadLimits plan_limits;
  CLI::App* cmd_plan = app.add_subcommand("plan", "print the feature plan: passes, buffers, kernel variants");
  cmd_plan->add_option("scene", plan_scene, "scene file")->required();
  cmd_plan->add_option("--set", plan_overrides, "override a scene value: json.path=value");
  cmd_plan->add_option("--aov", plan_aov, "plan for an AOV instead of the colour: " + clr::aov_name_list());
  cmd_plan->add_option("--quality", plan_quality, "accuracy preset (docs/accuracy.md), applied after --set")
      ->check(CLI::IsMember(clr::quality_preset_names()));
  add_read_limits(cmd_plan, plan_limits);
  std::string cmp_a, cmp_b;
  clr::CompareCliOptions cmp;
  std::string cmp_diff;
  CLI::App* cmd_compare = app.add_subcommand("compare", "error metrics between two images (PNG/EXR)");
  cmd_compare->add_option("a", cmp_a, "first image")->required();
  cmd_compare->add_option("b", cmp_b, "second image")->required();
  cmd_compare->add_option("--diff", cmp_diff, "write a false-colour error image");
  cmd_compare->add_option("--threshold", cmp.threshold, "per-pixel max-channel error counted as over")
      ->check(CLI::NonNegativeNumber);
  cmd_compare->add_option("--diff-max", cmp.diff_max, "error at the top of the colour map")->check(CLI::PositiveNumber);
  double cmp_max_over = -1;
  CLI::Option* max_over =
      cmd_compare
          ->add_option("--max-over", cmp_max_over,
                       "fail (exit 3) when more than this share (0..1) of the pixels is over the threshold")
          ->check(CLI::Range(0.0, 1.0));
  bool cmp_no_flip = false;
  cmd_compare->add_flag("--no-flip", cmp_no_flip, "leave out FLIP (which needs the PyPI package flip-evaluator)");
  std::string ref_scene, ref_out, ref_aov;
  clr::ReferenceCommandOptions ref;
  CLI::App* cmd_ref = app.add_subcommand("reference", "render the exact ray-cast reference image");
  cmd_ref->add_option("scene", ref_scene, "scene file")->required();
  cmd_ref->add_option("-o,--output", ref_out, "output image (.png or .exr)")->required();
  cmd_ref->add_option("--set", ref.overrides, "override a scene value: json.path=value");
  cmd_ref->add_option("--aov", ref_aov, "write one quantity instead of the colour: " + clr::aov_name_list());
  cmd_ref->add_option("--samples", ref.render.samples, "samples per pixel (a square; 0 = the scene's)")
      ->check(CLI::Validator(check_sample_count, "SQUARE"));
  cmd_ref
      ->add_option("--texture-samples", ref.render.texture_samples,
                   "texture lookups per sample over its footprint on the triangle's plane (a square; 0 = one at "
                   "the hit)")
      ->check(CLI::Validator(check_sample_count, "SQUARE"));
  cmd_ref->add_flag("--srgb", ref.srgb, "sRGB-encode an 8-bit output");
  add_memory_limit(cmd_ref, ref.render.memory_limit);
  add_read_limits(cmd_ref, ref.read_limits);
  cmd_ref
      ->add_option("--max-work", ref.render.max_work,
                   "most ray casts (pixels x samples x (1 + light samples)) the render may take; default " +
                       std::to_string(clr::ref::ReferenceOptions::kDefaultMaxWork))
      ->check(CLI::Validator(
          [](const std::string& text) {
            std::uint64_t n = 0;
            const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), n);
            return error == std::errc() && end == text.data() + text.size() && n > 0
                       ? std::string()
                       : "a whole number from 1 to 18446744073709551615 is needed, not '" +
                             clr::shorten_for_message(text, 40) + "'";
          },
          "N"));
  clr::cli::BenchArgs bench;
  CLI::App* cmd_bench = app.add_subcommand("bench", "render N frames, reusing programs and buffers");
  cmd_bench->add_option("scene", bench.scene, "scene file")->required();
  cmd_bench->add_option("--frames", bench.frames, "timed frames")->check(CLI::Range(1, 100000));
  cmd_bench->add_option("--warmup", bench.warmup, "untimed frames first")->check(CLI::Range(0, 1000));
  cmd_bench->add_flag("--orbit", bench.orbit, "orbit the camera around its target");
  cmd_bench->add_flag("--rebuild-shadow-maps", bench.rebuild_shadow_maps,
                      "render every shadow map every frame (as if the lights moved)");
  cmd_bench->add_option("--set", bench.overrides, "override a scene value: json.path=value");
  cmd_bench->add_option("--device", bench.device, "OpenCL device");
  cmd_bench->add_option("--quality", bench.quality, "accuracy preset (docs/accuracy.md), applied after --set")
      ->check(CLI::IsMember(clr::quality_preset_names()));
  cmd_bench
      ->add_option("--lanes", bench.lanes,
                   "vector lanes of the kernels, 16 or 8 (default: the width measured fastest, 16)")
      ->check(CLI::IsMember({8, 16}));
  cmd_bench->add_option("--tile-height", bench.tile_height, "rows of a screen tile, 16 or 8")
      ->check(CLI::IsMember({8, 16}));
  add_memory_limit(cmd_bench, bench.memory_limit);
  add_read_limits(cmd_bench, bench.read_limits);
  clr::cli::WarmArgs warm;
  CLI::App* cmd_warm = app.add_subcommand(
      "warm", "fill a program cache ahead of time (default: the shared one every user reads) from scenes");
  cmd_warm->add_option("scenes", warm.scenes, "scene files whose programs to build")->required();
  cmd_warm->add_option("--cache-dir", warm.cache_dir,
                       "the cache to fill (default: CLRASTER_SHARED_CACHE_DIR or /var/cache/clraster)");
  cmd_warm->add_option("--device", warm.device, "OpenCL device");
  add_read_limits(cmd_warm, warm.read_limits);
  std::vector<std::string> merge_inputs;
  std::string merge_out;
  CLI::App* cmd_manifest = app.add_subcommand("manifest", "work with the manifests of sequence renders");
  cmd_manifest->require_subcommand(1);
  CLI::App* cmd_merge = cmd_manifest->add_subcommand("merge", "merge the manifests of shards into one");
  cmd_merge->add_option("inputs", merge_inputs, "manifest files (manifest-I-of-N.jsonl)")->required();
  cmd_merge->add_option("-o,--output", merge_out, "the merged manifest")->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : kExitUsage; // --help and --version are not errors
  }
  if (const int ranks = clr::sequence::launcher_world_size(); ranks > 1) {
    const char* refusal = !clr::sequence::built_with_mpi()
                              ? "this clraster was built without MPI (cmake -DCLRASTER_MPI=ON, with libopenmpi-dev): "
                                "run it without mpirun, or split the frames with --shard I/N"
                          : !(*cmd_render && *frames) ? "under mpirun only `render --frames` is spread over the ranks: "
                                                        "run other commands without mpirun"
                                                      : nullptr;
    if (refusal) {
      if (clr::sequence::launcher_rank_zero()) // one line for the job, not one a rank
        std::cerr << "clraster: " << refusal << "\n";
      return kExitUsage;
    }
  }
  try {
    if (*cmd_render) {
      if (render.out == "-" && !*format) {
        std::cerr << "clraster: -o - (stdout) needs --format png or --format exr (see `clraster render --help`)\n";
        return kExitUsage;
      }
      if (*render_limit && cmd_render->count("--oit-memory") &&
          render.oit_memory_mib * 1024.0 * 1024.0 > double(render.memory_limit)) {
        std::cerr << "clraster: --oit-memory " << render.oit_memory_mib << " MiB is above --memory-limit "
                  << clr::format_bytes(render.memory_limit)
                  << ": the node pool is a part of the budget (see `clraster render --help`)\n";
        return kExitUsage;
      }
      if (*frames && (render.out == "-" || !render.stats_json.empty())) {
        std::cerr << "clraster: --frames writes files and a manifest (with each frame's stats): -o - and "
                     "--stats-json do not apply (see `clraster render --help`)\n";
        return kExitUsage;
      }
      return run_render(render);
    }
    if (*cmd_merge)
      return clr::sequence::merge_manifests(merge_inputs, merge_out);
    if (*cmd_devices)
      return run_devices();
    if (*cmd_bench)
      return clr::cli::run_bench(bench);
    if (*cmd_warm)
      return clr::cli::run_warm(warm);
    if (*cmd_plan)
      return run_plan(plan_scene, plan_overrides, plan_aov, plan_quality, plan_limits);
    if (*cmd_compare) {
      if (!cmp_diff.empty())
        cmp.diff = cmp_diff;
      if (*max_over)
        cmp.max_over = cmp_max_over;
      cmp.flip = !cmp_no_flip;
      return clr::run_compare_command(cmp_a, cmp_b, cmp);
    }
    if (*cmd_ref) {
      if (!ref_aov.empty()) {
        std::optional<clr::ref::Aov> aov = clr::ref::parse_aov(ref_aov);
        if (!aov) {
          std::cerr << "clraster: --aov: unknown AOV '" << clr::shorten_for_message(ref_aov) << "' (see docs/aov.md)\n";
          return kExitUsage;
        }
        ref.render.aov = *aov;
      }
      return clr::run_reference_command(ref_scene, ref_out, ref);
    }
  } catch (const std::bad_alloc&) {
    std::cerr << "clraster: out of memory\n";
    return kExitError;
  } catch (const std::exception& e) {
    std::cerr << "clraster: " << clr::shorten_for_message(e.what(), clr::kMaxMessageChars) << "\n";
    return kExitError;
  }
  return 0;
}
