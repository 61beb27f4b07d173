#include "app/svg_png.hpp"

#include <cairo.h>
#include <librsvg/rsvg.h>

#include <cmath>
#include <memory>

namespace labansim::app {
namespace {

Result<void> failed(const std::string& png, const std::string& why) {
  Diagnostics d;
  d.add({png, {}, "cannot draw the PNG: " + why, "", "", ""});
  return failure(d);
}

cairo_status_t to_stream(void* closure, const unsigned char* data, unsigned int length) {
  auto* out = static_cast<std::ostream*>(closure);
  out->write(reinterpret_cast<const char*>(data), length);
  return *out ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
}

}  // namespace

Result<void> write_png_of_svg(std::ostream& out, std::string_view svg, const std::string& png) {
  GError* error = nullptr;
  std::unique_ptr<RsvgHandle, void (*)(gpointer)> handle(
      rsvg_handle_new_from_data(reinterpret_cast<const guint8*>(svg.data()), svg.size(), &error),
      g_object_unref);
  if (!handle) {
    const std::string why = error ? error->message : "unreadable SVG";
    if (error) g_error_free(error);
    return failed(png, why);
  }
  gdouble width = 0, height = 0;
  if (!rsvg_handle_get_intrinsic_size_in_pixels(handle.get(), &width, &height))
    return failed(png, "the SVG has no size in pixels");
  std::unique_ptr<cairo_surface_t, void (*)(cairo_surface_t*)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, static_cast<int>(std::ceil(width)),
                                 static_cast<int>(std::ceil(height))),
      cairo_surface_destroy);
  std::unique_ptr<cairo_t, void (*)(cairo_t*)> cr(cairo_create(surface.get()), cairo_destroy);
  const RsvgRectangle viewport{0, 0, width, height};
  if (!rsvg_handle_render_document(handle.get(), cr.get(), &viewport, &error)) {
    const std::string why = error ? error->message : "librsvg could not draw it";
    if (error) g_error_free(error);
    return failed(png, why);
  }
  if (cairo_surface_write_to_png_stream(surface.get(), to_stream, &out) != CAIRO_STATUS_SUCCESS)
    return failed(png, "cannot write it");
  return boost::outcome_v2::success();
}

}  // namespace labansim::app
