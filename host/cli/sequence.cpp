#include "cli/sequence.hpp"

#include "image/atomic_file.hpp"
#include "image/image_write.hpp"
#include "image/message_text.hpp"
#include "image/render_output.hpp"

#include <cerrno>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <unistd.h>
#include <xxhash.h>

namespace clr::sequence {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

int whole_number(const std::string& text, const std::string& what) {
  int n = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), n);
  if (text.empty() || error != std::errc() || end != text.data() + text.size())
    throw std::invalid_argument(what + " must be a whole number, not '" + shorten_for_message(text, 40) + "'");
  return n;
}

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::stringstream s(text);
  std::string part;
  while (std::getline(s, part, sep))
    parts.push_back(part);
  if (!text.empty() && text.back() == sep)
    parts.push_back("");
  return parts;
}

const std::regex& conversion() {
  static const std::regex r("%0?([0-9]*)d");
  return r;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

[[noreturn]] void fail_manifest(const fs::path& path, std::size_t line, const std::string& reason) {
  throw std::runtime_error(path_for_message(path.string()) + ": line " + std::to_string(line) + ": " + reason);
}

} // namespace

ManifestEntry parse_manifest_line(const std::string& text, const fs::path& path, std::size_t line) {
  try {
    const json j = json::parse(text);
    ManifestEntry e;
    e.frame = j.at("frame").get<int>();
    e.file = j.at("file").get<std::string>();
    e.size = j.at("size").get<std::uint64_t>();
    e.hash = j.at("hash").get<std::string>();
    e.seconds = j.at("time").get<double>();
    e.stats_json = j.at("stats").dump();
    return e;
  } catch (const json::exception& ex) {
    fail_manifest(path, line, std::string("not a manifest line: ") + ex.what());
  }
}

FrameRange parse_frame_range(const std::string& text) {
  const std::vector<std::string> p = split(text, ':');
  if (p.size() != 2 && p.size() != 3)
    throw std::invalid_argument("--frames is A:B or A:B:STEP (first and last frame inclusive), not '" +
                                shorten_for_message(text, 40) + "'");
  FrameRange r{whole_number(p[0], "the first frame"), whole_number(p[1], "the last frame"),
               p.size() == 3 ? whole_number(p[2], "the step") : 1};
  if (r.first < 0 || r.last < r.first)
    throw std::invalid_argument("--frames " + text + ": need 0 <= first <= last");
  if (r.step < 1)
    throw std::invalid_argument("--frames " + text + ": the step must be at least 1");
  return r;
}

Shard parse_shard(const std::string& text) {
  const std::vector<std::string> p = split(text, '/');
  if (p.size() != 2)
    throw std::invalid_argument("--shard is I/N (shard I of N, from 0), not '" + shorten_for_message(text, 40) + "'");
  Shard s{whole_number(p[0], "the shard index"), whole_number(p[1], "the shard count")};
  if (s.count < 1 || s.index < 0 || s.index >= s.count)
    throw std::invalid_argument("--shard " + text + ": need 0 <= I < N");
  return s;
}

std::vector<int> sequence_frames(const FrameRange& range, const Shard& shard) {
  std::vector<int> out;
  int position = 0;
  for (long long f = range.first; f <= range.last; f += range.step, ++position)
    if (position % shard.count == shard.index)
      out.push_back(int(f));
  return out;
}

void check_pattern(const std::string& pattern) {
  const std::string name = fs::path(pattern).filename().string();
  const std::string dir = fs::path(pattern).parent_path().string();
  const auto matches = std::distance(std::sregex_iterator(name.begin(), name.end(), conversion()), {});
  if (matches != 1 || std::count(name.begin(), name.end(), '%') != 1 || dir.find('%') != std::string::npos)
    throw std::invalid_argument("-o " + shorten_for_message(pattern, 80) +
                                ": a sequence needs one frame number in the file name, e.g. out/frame-%04d.png");
}

std::string frame_path(const std::string& pattern, int frame) {
  std::smatch m;
  std::regex_search(pattern, m, conversion());
  const int width = m[1].length() ? std::stoi(m[1].str()) : 0;
  std::string number = std::to_string(frame);
  if (int(number.size()) < width)
    number.insert(0, std::size_t(width) - number.size(), '0');
  return m.prefix().str() + number + m.suffix().str();
}

std::string manifest_name(const Shard& shard) {
  if (shard.count == 1)
    return "manifest.jsonl";
  return "manifest-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) + ".jsonl";
}

std::string ManifestEntry::line() const {
  json j;
  j["frame"] = frame;
  j["file"] = file;
  j["size"] = size;
  j["hash"] = hash;
  j["time"] = seconds; // seconds to render and write the frame
  j["stats"] = json::parse(stats_json);
  return j.dump();
}

std::vector<ManifestEntry> read_manifest(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return {};
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<ManifestEntry> out;
  std::size_t start = 0, line = 1;
  for (std::size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1, ++line)
    out.push_back(parse_manifest_line(text.substr(start, end - start), path, line));
  return out; // text after the last newline: a line torn by a kill, ignored
}

std::string file_hash(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  char hex[24];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(XXH64(bytes.data(), bytes.size(), 0)));
  return std::string("xxh64:") + hex;
}

bool frame_on_disk(const fs::path& dir, const ManifestEntry& entry, int width, int height) {
  const fs::path file = dir / entry.file;
  std::error_code ec;
  if (fs::file_size(file, ec) != entry.size || ec || file_hash(file) != entry.hash)
    return false;
  try {
    const FloatImage image = read_image(file);
    return image.width == width && image.height == height;
  } catch (const std::exception&) {
    return false;
  }
}

namespace {
// The length of `path` up to the end of its last complete line.
std::uintmax_t complete_lines_length(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t last = text.rfind('\n');
  return last == std::string::npos ? 0 : last + 1;
}
} // namespace

ManifestWriter::ManifestWriter(const fs::path& path, bool fresh) : path_(path) {
  if (fresh)
    write_file_atomically(path, "");
  else if (fs::exists(path))
    fs::resize_file(path, complete_lines_length(path)); // a torn line would run into the next one
  fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0666);
  if (fd_ < 0)
    throw FileWriteError(path, std::strerror(errno));
}

ManifestWriter::~ManifestWriter() {
  if (fd_ >= 0)
    ::close(fd_);
}

void ManifestWriter::append_line(const std::string& text) {
  const std::string line = text + "\n";
  const ssize_t n = ::write(fd_, line.data(), line.size()); // O_APPEND: one write, one line
  if (n != ssize_t(line.size()) || ::fsync(fd_) != 0)
    throw FileWriteError(path_, n < 0 || n == ssize_t(line.size()) ? std::strerror(errno) : "short write");
}

SequenceRenderer::SequenceRenderer(const Scene& scene, const RenderOptions& options, std::string pattern)
    : scene_(scene), renderer_(options), pattern_(std::move(pattern)) {}

ManifestEntry SequenceRenderer::render_frame(int frame) {
  const auto t0 = std::chrono::steady_clock::now();
  const Scene moved = scene_at_frame(scene_, frame);
  if (prepared_)
    renderer_.update(moved);
  else
    renderer_.prepare(moved);
  prepared_ = true;
  const RenderResult image = renderer_.render_frame();
  const fs::path path = frame_path(pattern_, frame);
  write_render_result(path, image);
  ManifestEntry e;
  e.frame = frame;
  e.file = path.filename().string();
  e.size = fs::file_size(path);
  e.hash = file_hash(path);
  e.seconds = seconds_since(t0);
  e.stats_json = json::parse(renderer_.stats().to_json()).dump();
  return e;
}

SequenceProgress::SequenceProgress(std::size_t total) : total_(total), tty_(::isatty(STDERR_FILENO) == 1) {}

void SequenceProgress::skipped(std::size_t n) {
  if (n)
    std::cerr << "clraster: resume: " << n << " of " << total_ << " frames already finished\n";
  done_ = n;
}

void SequenceProgress::finished(const ManifestEntry& e) {
  ++done_;
  ++rendered_;
  const double elapsed = seconds_since(start_);
  const double fps = elapsed > 0 ? rendered_ / elapsed : 0;
  const double left = fps > 0 ? double(total_ - done_) / fps : 0;
  char line[200];
  std::snprintf(line, sizeof line, "frame %d: %zu/%zu done, %.2f frames/s, %.0f s left", e.frame, done_, total_, fps,
                left);
  if (tty_)
    std::cerr << "\r\033[K" << line << (done_ == total_ ? "\n" : "") << std::flush;
  else
    std::cerr << "clraster: " << line << " (" << e.file << ", " << e.seconds << " s)\n";
}

SequencePlan plan_sequence(const Scene& scene, const std::string& pattern, const SequenceOptions& options) {
  check_pattern(pattern);
  SequencePlan plan;
  plan.frames = sequence_frames(options.range, options.shard);
  for (int f : plan.frames) { // every frame valid before the first is rendered
    scene_at_frame(scene, f);
    refuse_to_overwrite_inputs(frame_path(pattern, f), scene.source_files);
  }
  const fs::path dir = fs::path(pattern).parent_path();
  if (!dir.empty())
    fs::create_directories(dir);
  plan.manifest = dir / manifest_name(options.shard);
  std::map<int, ManifestEntry> finished; // the last line of each frame
  if (options.resume)
    for (ManifestEntry& e : read_manifest(plan.manifest))
      finished[e.frame] = std::move(e);
  for (int f : plan.frames) {
    const auto it = finished.find(f);
    const bool done = it != finished.end() && it->second.file == fs::path(frame_path(pattern, f)).filename() &&
                      frame_on_disk(dir, it->second, scene.image.width, scene.image.height);
    if (!done)
      plan.todo.push_back(f);
  }
  return plan;
}

int run_sequence(const Scene& scene, const RenderOptions& render, const std::string& pattern,
                 const SequenceOptions& options) {
  const SequencePlan plan = plan_sequence(scene, pattern, options);
  ManifestWriter manifest(plan.manifest, !options.resume);
  SequenceProgress progress(plan.frames.size());
  progress.skipped(plan.frames.size() - plan.todo.size());
  SequenceRenderer renderer(scene, render, pattern);
  for (int f : plan.todo) {
    const ManifestEntry e = renderer.render_frame(f);
    manifest.append(e);
    progress.finished(e);
  }
  return 0;
}

int merge_manifests(const std::vector<std::string>& inputs, const std::string& out) {
  std::map<int, std::pair<ManifestEntry, std::string>> merged; // frame -> entry, the input it came from
  for (const std::string& in : inputs) {
    if (!fs::exists(in))
      throw std::runtime_error("cannot read " + path_for_message(in) + ": no such file");
    std::map<int, ManifestEntry> last;
    for (ManifestEntry& e : read_manifest(in))
      last[e.frame] = std::move(e);
    for (auto& [frame, e] : last) {
      const auto it = merged.find(frame);
      if (it != merged.end() && (it->second.first.hash != e.hash || it->second.first.file != e.file))
        throw std::runtime_error("frame " + std::to_string(frame) + " differs between " +
                                 path_for_message(it->second.second) + " and " + path_for_message(in));
      merged[frame] = {std::move(e), in};
    }
  }
  std::string text;
  for (const auto& [frame, e] : merged)
    text += e.first.line() + "\n";
  write_file_atomically(out, text);
  return 0;
}

} // namespace clr::sequence
