// Sequence renders (`clraster render SCENE --frames A:B[:STEP] -o out/frame-%04d.png`):
// the frame list (range, step, shard), the manifest (manifest.jsonl beside
// the frames: one JSON line per finished frame, appended and flushed line by
// line), the --resume check of a finished frame, and the one unit of work a
// scheduler hands out: SequenceRenderer::render_frame (render frame f to its
// file, return its manifest line). The loop here runs them in order; the MPI
// driver (cli/sequence_mpi.hpp) calls the same function per claimed frame.
#pragma once

#include "clraster/clraster.hpp"

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace clr::sequence {

struct FrameRange {
  int first = 0, last = 0, step = 1; // first and last inclusive
};
// "A:B" or "A:B:STEP", 0 <= A <= B, STEP >= 1; std::invalid_argument otherwise.
FrameRange parse_frame_range(const std::string& text);

struct Shard {
  int index = 0, count = 1; // 0 <= index < count
};
// "I/N"; std::invalid_argument otherwise.
Shard parse_shard(const std::string& text);

// The frames of `range`, then every count-th of them from the index-th.
std::vector<int> sequence_frames(const FrameRange& range, const Shard& shard);

// `pattern` with its one printf frame conversion (%d or %0Nd) replaced by
// `frame`; check_pattern throws std::invalid_argument for a pattern with none,
// more than one, or another conversion.
void check_pattern(const std::string& pattern);
std::string frame_path(const std::string& pattern, int frame);

// "manifest.jsonl", or "manifest-I-of-N.jsonl" for a shard of N > 1.
std::string manifest_name(const Shard& shard);

struct ManifestEntry {
  int frame = 0;
  std::string file; // relative to the manifest's directory
  std::uint64_t size = 0;
  std::string hash;         // "xxh64:<16 hex digits>" of the file's bytes
  double seconds = 0;       // render and write time
  std::string stats_json;   // the frame's clraster-stats/1 object, compact
  std::string line() const; // one JSON line, without the newline
};

// One manifest line (without its newline); an error names `origin` and `line`.
ManifestEntry parse_manifest_line(const std::string& text, const std::filesystem::path& origin, std::size_t line);

// The complete lines of a manifest in file order; a last line without its
// newline (torn by a kill) is ignored; a missing file is empty. A malformed
// complete line is an error naming the file and line.
std::vector<ManifestEntry> read_manifest(const std::filesystem::path& path);

// xxh64 of a file's bytes, as ManifestEntry::hash.
std::string file_hash(const std::filesystem::path& path);

// Whether the frame `entry` records is on disk as recorded: that size, that
// hash, and it decodes as a width x height image.
bool frame_on_disk(const std::filesystem::path& dir, const ManifestEntry& entry, int width, int height);

// Appends ManifestEntry lines (or the claim log's), each written with one
// write() and fsync'd, so a kill leaves at most a torn last line.
class ManifestWriter {
public:
  // `fresh`: the manifest starts empty (replaced atomically); else appended to.
  ManifestWriter(const std::filesystem::path& path, bool fresh);
  ~ManifestWriter();
  ManifestWriter(const ManifestWriter&) = delete;
  ManifestWriter& operator=(const ManifestWriter&) = delete;
  void append(const ManifestEntry& entry) { append_line(entry.line()); }
  void append_line(const std::string& line); // without its newline

private:
  std::filesystem::path path_;
  int fd_ = -1;
};

class SequenceRenderer {
public:
  SequenceRenderer(const Scene& scene, const RenderOptions& options, std::string pattern);
  // Frame `frame` of the scene rendered (the renderer moved, not prepared
  // again) and written atomically to its file; its manifest line returned.
  ManifestEntry render_frame(int frame);
  const RenderStats& stats() const { return renderer_.stats(); }

private:
  const Scene& scene_;
  Renderer renderer_;
  std::string pattern_;
  bool prepared_ = false;
};

// The progress of a run on stderr: one rewritten line on a terminal (frames
// done of total, frames per second, time left), log lines otherwise.
class SequenceProgress {
public:
  explicit SequenceProgress(std::size_t total);
  void skipped(std::size_t n); // frames --resume found finished
  void finished(const ManifestEntry& e);

private:
  std::size_t total_, done_ = 0, rendered_ = 0;
  bool tty_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

struct SequenceOptions {
  FrameRange range;
  Shard shard;
  bool resume = false;
};

// What a run of `options` has to do: every frame of the range (or shard),
// checked against the scene's range and the inputs before any is rendered;
// the manifest's path; and the frames still to render (all, or with --resume
// those whose manifest line and file do not check out). A scheduler hands
// out `todo` to SequenceRenderer::render_frame calls.
struct SequencePlan {
  std::vector<int> frames, todo;
  std::filesystem::path manifest;
};
SequencePlan plan_sequence(const Scene& scene, const std::string& pattern, const SequenceOptions& options);

// Renders the frames of `options` to `pattern`, in order, skipping (with
// --resume) the frames the manifest shows finished; progress on stderr.
// Returns 0.
int run_sequence(const Scene& scene, const RenderOptions& render, const std::string& pattern,
                 const SequenceOptions& options);

// `clraster manifest merge -o OUT IN...`: the entries of every input, the
// last line of a frame winning within a file; a frame two inputs record
// differently is an error. Written atomically, in frame order.
int merge_manifests(const std::vector<std::string>& inputs, const std::string& out);

} // namespace clr::sequence
