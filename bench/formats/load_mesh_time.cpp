// The time of clraster's own load_mesh (median of 5) per file: the OBJ loader, and
// assimp plus the checks and the flattening for glTF and PLY. Built and run by
// bench/formats/measure.sh against build/host/libclraster.so.
#include "scene/mesh_load.hpp"
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>
int main(int argc, char** argv) {
  for (int a = 1; a < argc; ++a) {
    std::vector<double> ms;
    for (int i = 0; i < 5; ++i) {
      auto t0 = std::chrono::steady_clock::now();
      clr::MeshData m = clr::load_mesh(argv[a], argv[a]);
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(ms.begin(), ms.end());
    std::printf("%s\tload_mesh: %.1f ms\n", argv[a], ms[2]);
  }
}
