#pragma once
// oiio_message: OpenImageIO's error text as one line of ours. OIIO joins the messages of its
// layers (the plugin, libpng, zlib) with newlines, and a message may echo bytes from a file;
// ndrender's errors are one line (core/error.h), so the parts are joined with "; " and the whole
// goes through printable(). An empty text becomes "unknown error".

#include <string>

namespace ndr {

std::string oiio_message(const std::string& text);

}  // namespace ndr
