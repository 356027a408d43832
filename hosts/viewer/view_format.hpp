#pragma once

// The view data format (docs/viewer.md): what `tplan run --out` writes under view/ for the
// web viewer and for any other tool. A reader checks `format` and `format_version`; a change
// that an old reader would misread bumps the version, additions do not.
namespace tp::viewer {

inline constexpr const char* kViewFormat = "terrainplanner-view";
inline constexpr int kViewFormatVersion = 1;
inline constexpr const char* kViewDir = "view";
inline constexpr const char* kManifestFile = "view/manifest.json";

// A map larger than this a side is stored every n-th cell (EncodedLayer::stride), so that a
// run's view data stays a few tens of MB and a browser draws it at once.
inline constexpr int kMaxStoredSide = 2048;

}  // namespace tp::viewer
