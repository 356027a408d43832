#pragma once

#include <cairo.h>

#include <filesystem>
#include <memory>

namespace tp::hosts {

// Owning handles for Cairo objects, so that an exception while drawing leaks nothing.
struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
using SurfacePtr = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using ContextPtr = std::unique_ptr<cairo_t, ContextDeleter>;

// An ARGB32 (or A8, for masks) image surface; throws std::runtime_error if Cairo cannot make it.
SurfacePtr makeImageSurface(int width, int height, cairo_format_t format = CAIRO_FORMAT_ARGB32);
ContextPtr makeContext(cairo_surface_t* surface);

// Writes the surface as PNG; throws InputError naming the file and Cairo's reason.
void writePng(cairo_surface_t* surface, const std::filesystem::path& file);

}  // namespace tp::hosts
