// make_assets OUT_DIR: writes helicopter.glb and airfield.glb into OUT_DIR.
#include <cstdio>
#include <exception>
#include <filesystem>

#include "render/assetgen/models.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_assets OUT_DIR\n");
    return 2;
  }
  try {
    const std::filesystem::path out_dir = argv[1];
    std::filesystem::create_directories(out_dir);
    vtol::assetgen::WriteGlb(vtol::assetgen::MakeHelicopter(), out_dir / "helicopter.glb");
    vtol::assetgen::WriteGlb(vtol::assetgen::MakeAirfield(), out_dir / "airfield.glb");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_assets: %s\n", e.what());
    return 1;
  }
  return 0;
}
