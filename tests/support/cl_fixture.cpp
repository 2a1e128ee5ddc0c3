#include "support/cl_fixture.hpp"

namespace clr::test {
namespace {

bool& cl_env_created() {
  static bool created = false;
  return created;
}

// The programs the tests built are written to the disk cache when the tests
// are done (ProgramCache::save_pending_binaries), not at exit: by then the
// runtime's compiler, which writing a binary runs, has destroyed its statics.
class SaveProgramBinaries : public ::testing::Environment {
public:
  void TearDown() override {
    if (cl_env_created())
      cl_env().cache.save_pending_binaries();
  }
};

[[maybe_unused]] const ::testing::Environment* const kSaveProgramBinaries =
    ::testing::AddGlobalTestEnvironment(new SaveProgramBinaries);

} // namespace

ClEnv::ClEnv() : device(""), cache(device, ProgramCache::default_disk_dir()) {}

ClEnv& cl_env() {
  static ClEnv env; // one per process: creating a context costs ~80 ms
  cl_env_created() = true;
  return env;
}

} // namespace clr::test
