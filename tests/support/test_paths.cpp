#include "support/test_paths.hpp"

namespace clr::test {

std::filesystem::path source_dir() {
  return CLRASTER_SOURCE_DIR;
}
std::filesystem::path shared_dir() {
  return CLRASTER_SHARED_DIR;
}
std::filesystem::path models_dir() {
  return shared_dir() / "models";
}
std::filesystem::path clraster_binary() {
  return CLRASTER_BINARY;
}

std::filesystem::path scratch_dir(const std::string& name) {
  std::filesystem::path dir = std::filesystem::path(CLRASTER_TEST_OUT) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

bool have_model(const std::string& file) {
  return std::filesystem::exists(models_dir() / file);
}

} // namespace clr::test
