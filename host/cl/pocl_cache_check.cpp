// The checks of PoCL's kernel cache (pocl_cache_check.hpp): the structure of
// the two kinds of file it loads, and the seal of the files found good.
#include "cl/pocl_cache_check.hpp"

#include "image/atomic_file.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <sys/stat.h>
#include <vector>

namespace clr::cache_file {

namespace fs = std::filesystem;

std::uint64_t fnv1a(const std::string& text, std::uint64_t h) {
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::string hex(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

std::optional<std::string> read_whole_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad())
    return std::nullopt;
  return std::move(s).str();
}

namespace {

// ---- PoCL's cache: structure checks of the two kinds of file it loads

// An ELF object whose section and loadable segment tables lie inside the file
// (a truncated or garbled .so fails; PoCL would abort in dlopen).
bool is_whole_elf(const std::string& f) {
  auto u16 = [&](std::size_t at) {
    return std::uint64_t(std::uint8_t(f[at])) | std::uint64_t(std::uint8_t(f[at + 1])) << 8;
  };
  auto u32 = [&](std::size_t at) { return u16(at) | u16(at + 2) << 16; };
  auto u64 = [&](std::size_t at) { return u32(at) | u32(at + 4) << 32; };
  if (f.size() < 64 ||
      f.compare(0, 4,
                "\x7f"
                "ELF") != 0 ||
      f[4] != 2 || f[5] != 1)
    return false; // 64-bit little-endian only: what PoCL's CPU device writes here
  const std::uint64_t size = f.size(), phoff = u64(32), shoff = u64(40);
  const std::uint64_t phentsize = u16(54), phnum = u16(56), shentsize = u16(58), shnum = u16(60);
  if (shoff > size || shnum * shentsize > size - shoff || phoff > size || phnum * phentsize > size - phoff)
    return false;
  for (std::uint64_t i = 0; i < phnum; ++i) {
    const std::size_t ph = std::size_t(phoff + i * phentsize);
    if (phentsize < 56 || u32(ph) != 1) // PT_LOAD
      continue;
    const std::uint64_t offset = u64(ph + 8), filesz = u64(ph + 32);
    if (offset > size || filesz > size - offset)
      return false;
  }
  return true;
}

// LLVM bitcode whose top-level blocks (each ENTER_SUBBLOCK with its length in
// 32-bit words) end exactly at the end of the file.
bool is_whole_bitcode(const std::string& f) {
  if (f.size() < 8 || f.size() % 4 != 0 || f.compare(0, 4, "BC\xc0\xde") != 0)
    return false;
  const std::uint64_t total_bits = std::uint64_t(f.size()) * 8;
  std::uint64_t pos = 32;
  auto bits = [&](unsigned n) {
    std::uint64_t v = 0;
    for (unsigned i = 0; i < n; ++i, ++pos)
      v |= std::uint64_t((std::uint8_t(f[std::size_t(pos >> 3)]) >> (pos & 7)) & 1) << i;
    return v;
  };
  auto vbr = [&](unsigned n) {
    std::uint64_t v = 0;
    for (unsigned shift = 0; shift < 64; shift += n - 1) {
      if (pos + n > total_bits)
        return ~std::uint64_t(0);
      const std::uint64_t chunk = bits(n);
      v |= (chunk & ((1u << (n - 1)) - 1)) << shift;
      if (!(chunk >> (n - 1)))
        return v;
    }
    return ~std::uint64_t(0);
  };
  while (pos < total_bits) {
    if (pos + 64 > total_bits || bits(2) != 1) // ENTER_SUBBLOCK, abbreviation width 2 at the top level
      return false;
    if (vbr(8) == ~std::uint64_t(0) || vbr(4) == ~std::uint64_t(0))
      return false;
    pos = (pos + 31) / 32 * 32;
    if (pos + 32 > total_bits)
      return false;
    const std::uint64_t words = bits(32);
    if (words * 32 > total_bits - pos)
      return false;
    pos += words * 32;
  }
  return pos == total_bits;
}

bool structurally_valid(const fs::path& file, const std::string& bytes) {
  const std::string ext = file.extension().string();
  if (ext == ".so")
    return is_whole_elf(bytes);
  if (ext == ".bc")
    return is_whole_bitcode(bytes);
  return true; // build logs and the like: PoCL does not load them
}

// ---- PoCL's cache: the seal, what was found good last time

struct SealEntry {
  std::uint64_t size = 0;
  long long mtime_ns = 0;
  std::string hash;
  bool operator==(const SealEntry&) const = default;
};
using Seal = std::map<std::string, SealEntry>; // path relative to the PoCL cache -> entry

long long mtime_ns(const struct stat& st) {
  return static_cast<long long>(st.st_mtim.tv_sec) * 1000000000LL + st.st_mtim.tv_nsec;
}

Seal read_seal(const fs::path& path) {
  Seal seal;
  const std::optional<std::string> text = read_whole_file(path);
  if (!text)
    return seal;
  std::istringstream lines(*text);
  std::string line;
  if (!std::getline(lines, line) || line != "clraster-pocl-seal-v1")
    return seal; // a garbled seal only costs a fresh check of every file
  while (std::getline(lines, line)) {
    std::istringstream fields(line);
    std::string rel;
    SealEntry e;
    if (std::getline(fields, rel, '\t') && fields >> e.size >> e.mtime_ns >> e.hash)
      seal[rel] = e;
  }
  return seal;
}

std::string seal_text(const Seal& seal) {
  std::string text = "clraster-pocl-seal-v1\n";
  for (const auto& [rel, e] : seal)
    text += rel + "\t" + std::to_string(e.size) + " " + std::to_string(e.mtime_ns) + " " + e.hash + "\n";
  return text;
}

// Checks one program directory of PoCL's cache against the seal, adding what
// is new and good to `next`; false when any file in it is broken.
bool check_program_dir(const fs::path& root, const fs::path& dir, const Seal& seal, Seal& next, int& checked) {
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    struct stat st;
    if (::lstat(it->path().c_str(), &st) != 0 || !S_ISREG(st.st_mode))
      continue;
    const std::string name = it->path().filename().string();
    if (name == "last_accessed" || name.rfind("tempfile_", 0) == 0)
      continue; // PoCL touches the first on every use, and the second are its writes in progress
    ++checked;
    const std::string rel = it->path().lexically_relative(root).generic_string();
    const auto sealed = seal.find(rel);
    if (sealed != seal.end() && sealed->second.size == std::uint64_t(st.st_size) &&
        sealed->second.mtime_ns == mtime_ns(st)) {
      next[rel] = sealed->second;
      continue;
    }
    const std::optional<std::string> bytes = read_whole_file(it->path());
    if (!bytes)
      return false;
    const std::string hash = hex(fnv1a(*bytes));
    if (sealed != seal.end() ? sealed->second.hash != hash : !structurally_valid(it->path(), *bytes))
      return false;
    next[rel] = {bytes->size(), mtime_ns(st), hash};
  }
  return !ec;
}

} // namespace

RuntimeCacheCheck check_pocl_cache(const fs::path& root, const fs::path& seal_path) {
  RuntimeCacheCheck result;
  result.dir = root;
  const Seal seal = read_seal(seal_path);
  Seal next;
  std::error_code ec;
  const auto now = fs::file_time_type::clock::now();
  std::vector<fs::path> program_dirs;
  for (fs::directory_iterator top(root, ec), end; !ec && top != end; top.increment(ec)) {
    if (top->path().filename().string().rfind("tempfile_", 0) == 0) {
      std::error_code age_ec;
      if (now - fs::last_write_time(top->path(), age_ec) > std::chrono::hours(1) && !age_ec &&
          fs::remove(top->path(), age_ec))
        ++result.temp_files_removed;
      continue;
    }
    std::error_code sub_ec;
    if (top->is_directory(sub_ec))
      for (fs::directory_iterator d(top->path(), sub_ec), dend; !sub_ec && d != dend; d.increment(sub_ec))
        program_dirs.push_back(d->path());
  }
  for (const fs::path& dir : program_dirs) {
    Seal mine;
    if (check_program_dir(root, dir, seal, mine, result.files_checked)) {
      next.insert(mine.begin(), mine.end());
    } else {
      std::error_code rm_ec;
      fs::remove_all(dir, rm_ec);
      ++result.programs_removed;
    }
  }
  if (next != seal) {
    try {
      write_file_atomically(seal_path, seal_text(next));
    } catch (const FileWriteError&) {
      // Without a seal the next run checks every file's structure again: slower, not wrong.
    }
  }
  return result;
}

} // namespace clr::cache_file
