#include "support/cl_fixture.hpp"

namespace clr::test {

ClEnv::ClEnv() : device(""), cache(device, ProgramCache::default_disk_dir()) {}

ClEnv& cl_env() {
  static ClEnv env; // one per process: creating a context costs ~80 ms
  return env;
}

} // namespace clr::test
