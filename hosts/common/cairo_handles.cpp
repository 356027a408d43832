#include "cairo_handles.hpp"

#include <stdexcept>
#include <string>

#include "tp/diagnostics.hpp"

namespace tp::hosts {

SurfacePtr makeImageSurface(int width, int height, cairo_format_t format) {
  SurfacePtr s(cairo_image_surface_create(format, width, height));
  if (cairo_surface_status(s.get()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cannot make a " + std::to_string(width) + " x " +
                             std::to_string(height) +
                             " image: " + cairo_status_to_string(cairo_surface_status(s.get())));
  return s;
}

ContextPtr makeContext(cairo_surface_t* surface) {
  ContextPtr c(cairo_create(surface));
  if (cairo_status(c.get()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("cannot draw: ") +
                             cairo_status_to_string(cairo_status(c.get())));
  return c;
}

void writePng(cairo_surface_t* surface, const std::filesystem::path& file) {
  cairo_surface_flush(surface);
  const cairo_status_t status = cairo_surface_write_to_png(surface, file.c_str());
  if (status != CAIRO_STATUS_SUCCESS)
    throw InputError(file.string() + ": cannot write PNG: " + cairo_status_to_string(status));
}

}  // namespace tp::hosts
