// Where tests find the project's files, the shared models and their scratch space.
#pragma once

#include <filesystem>
#include <string>

namespace clr::test {

std::filesystem::path source_dir();      // the project root
std::filesystem::path shared_dir();      // ../shared next to the project root
std::filesystem::path models_dir();      // ../shared/models
std::filesystem::path clraster_binary(); // the built clraster executable
// A fresh, empty directory for this test's outputs (under the build tree).
std::filesystem::path scratch_dir(const std::string& name);
// True when ../shared/models holds `file`; tests that need it skip otherwise.
bool have_model(const std::string& file);

} // namespace clr::test
