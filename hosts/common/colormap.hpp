#pragma once

namespace tp::hosts {

struct Rgb {
  double r = 0, g = 0, b = 0;  // each in [0, 1]
};

// Matplotlib's viridis (perceptually uniform, readable in grey and by colour-blind readers),
// linearly interpolated from 17 samples; t is clamped to [0, 1].
Rgb viridis(double t);

// Well-separated colours for categories (soil classes): Paul Tol's "bright" scheme without its
// grey (grey means unknown here), then his "muted" scheme; repeating after 14 classes.
Rgb categoryColour(int index);

inline constexpr Rgb kInk{0.1, 0.1, 0.1};  // text, axes and frames of every figure

// Fixed colours for cells a colour scale cannot show.
inline constexpr Rgb kUnknownColour{0.62, 0.62, 0.62};  // NaN: unknown
inline constexpr Rgb kObstacleColour{0.0, 0.0, 0.0};    // +inf: obstacle

}  // namespace tp::hosts
