// PoCL's kernel cache checked before the runtime loads it: every file against
// the seal written when it was last found good, new files by their structure
// (ELF objects, LLVM bitcode), and the small file helpers the program cache
// shares with it (content hashes, whole-file reads).
#pragma once

#include "cl/program_cache.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace clr::cache_file {

// FNV-1a, 64 bit: a stable content hash for cache file names.
std::uint64_t fnv1a(const std::string& text, std::uint64_t h = 1469598103934665603ull);
std::string hex(std::uint64_t v);
// The whole file, or nothing when it cannot be read.
std::optional<std::string> read_whole_file(const std::filesystem::path& path);

// Checks PoCL's cache under `root` (program directories holding a broken file
// removed, stale temporary files too) and writes the seal of what is good.
RuntimeCacheCheck check_pocl_cache(const std::filesystem::path& root, const std::filesystem::path& seal_path);

} // namespace clr::cache_file
