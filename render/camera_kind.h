// The cameras' names, header-only, so that the command line can check a --camera before
// it starts the renderer (a program of its own, cli/render_main.cpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace vtol::render {

enum class CameraKind { kChase, kSide, kTower, kApproach, kCockpit };

// Every camera, in the order of CameraKind.
inline constexpr CameraKind kAllCameraKinds[] = {CameraKind::kChase, CameraKind::kSide,
                                                 CameraKind::kTower, CameraKind::kApproach,
                                                 CameraKind::kCockpit};

inline std::string CameraName(CameraKind kind) {
  switch (kind) {
    case CameraKind::kChase:
      return "chase";
    case CameraKind::kSide:
      return "side";
    case CameraKind::kTower:
      return "tower";
    case CameraKind::kApproach:
      return "approach";
    case CameraKind::kCockpit:
      return "cockpit";
  }
  return "?";
}

// Every camera's name, in the order of CameraKind: "chase", "side", "tower", "approach",
// "cockpit".
inline std::vector<std::string> CameraNames() {
  std::vector<std::string> names;
  for (const CameraKind kind : kAllCameraKinds) {
    names.push_back(CameraName(kind));
  }
  return names;
}

inline std::optional<CameraKind> ParseCameraKind(const std::string& name) {
  for (const CameraKind kind : kAllCameraKinds) {
    if (CameraName(kind) == name) return kind;
  }
  return std::nullopt;
}

}  // namespace vtol::render
