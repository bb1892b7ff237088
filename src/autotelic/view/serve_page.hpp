#pragma once
// The browser page of `autotelic run --serve` and `autotelic serve`: plain HTML, SVG, canvas and JavaScript,
// built into the program from src/autotelic/view/page/ (page/embed.cmake), so that it loads with no network
// beyond the program's own port.

#include <string_view>

namespace autotelic::view {

/// The page (/).
std::string_view page_html();
/// Its script (/serve.js): polls /api/index, draws the curves and, for a live run, its frames.
std::string_view page_js();
/// Its styles (/serve.css).
std::string_view page_css();

}  // namespace autotelic::view
