#include "scene/mesh_assimp_io.hpp"

#include "scene/input_file.hpp"
#include "scene/scene_text.hpp"

#include <algorithm>
#include <cstring>

namespace clr {
namespace {

namespace fs = std::filesystem;

// An assimp stream over bytes read by read_input_bytes.
class ByteStream : public Assimp::IOStream {
public:
  explicit ByteStream(std::string bytes) : bytes_(std::move(bytes)) {}
  size_t Read(void* out, size_t size, size_t count) override {
    if (size == 0)
      return 0;
    const size_t n = std::min(count, (bytes_.size() - pos_) / size);
    std::memcpy(out, bytes_.data() + pos_, n * size);
    pos_ += n * size;
    return n;
  }
  size_t Write(const void*, size_t, size_t) override { return 0; }
  aiReturn Seek(size_t offset, aiOrigin origin) override {
    const size_t base = origin == aiOrigin_SET ? 0 : origin == aiOrigin_CUR ? pos_ : bytes_.size();
    if (offset > bytes_.size() - base)
      return aiReturn_FAILURE;
    pos_ = base + offset;
    return aiReturn_SUCCESS;
  }
  size_t Tell() const override { return pos_; }
  size_t FileSize() const override { return bytes_.size(); }
  void Flush() override {}

private:
  std::string bytes_;
  size_t pos_ = 0;
};

} // namespace

bool CheckedFiles::Exists(const char* file) const {
  std::error_code ec;
  return fs::path(file) == model_ || fs::exists(file, ec);
}

Assimp::IOStream* CheckedFiles::Open(const char* file, const char* mode) {
  if (std::strchr(mode, 'w') || std::strchr(mode, 'a'))
    return nullptr; // loading never writes
  const fs::path path(file);
  const std::string label = label_of(path);
  try {
    std::string bytes = read_input_bytes(path, label, InputKind::mesh, limits_);
    if (path != model_)
      read.push_back(path);
    return new ByteStream(std::move(bytes));
  } catch (const InputFileError& e) {
    if (failure.empty())
      failure = path == model_ ? e.reason() : "names " + quote(label) + ", which cannot be read: " + e.reason();
    return nullptr;
  }
}

std::string CheckedFiles::label_of(const fs::path& path) const {
  const fs::path rel = path.lexically_normal().lexically_relative(model_.parent_path().lexically_normal());
  if (path == model_)
    return label_;
  if (rel.empty() || *rel.begin() == "..")
    return path.generic_string();
  return (fs::path(label_).parent_path() / rel).lexically_normal().generic_string();
}

} // namespace clr
