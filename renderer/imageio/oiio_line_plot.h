#pragma once
// experiment/line_plot.h's picture, drawn in the image I/O module: the canvas is the project's,
// the text goes through OpenImageIO's ImageBufAlgo::render_text (FreeType).

#include <ndrender/encode/float_image.h>
#include <ndrender/experiment/line_plot.h>

namespace ndr {

// RGB float, values in [0, 1]. Throws OutputError if no font can be loaded.
FloatImage oiio_render_line_plot(const LinePlot& plot);

}  // namespace ndr
