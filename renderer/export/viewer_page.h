#pragma once
// viewer_page: the HTML viewer's page template, renderer/viewer/viewer.html with viewer.css and
// the scripts inlined, generated at build time (renderer/cmake/embed_viewer.cmake: full
// comment lines and indentation stripped). html_exporter.cpp fills in its placeholders
// @NDR_TITLE@, @NDR_HEAD@ and @NDR_DATA@.

#include <string_view>

namespace ndr {

std::string_view viewer_page_template();

}  // namespace ndr
