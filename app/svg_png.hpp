#pragma once
// A PNG of an SVG document (`labansim render --png`), rasterised by librsvg (Debian's
// librsvg2, the library GNOME draws SVG with) onto a cairo image surface at the document's
// own size in pixels. Chosen over drawing the picture twice: the PNG is exactly the SVG.
#include <ostream>
#include <string>
#include <string_view>

#include "support/result.hpp"

namespace labansim::app {

/// Writes the PNG to `out`; errors name `name` (the PNG file).
Result<void> write_png_of_svg(std::ostream& out, std::string_view svg, const std::string& name);

}  // namespace labansim::app
