#pragma once
// The files a view page inlines, built into the program: Debian's three.js (libjs-three, r111)
// with its OrbitControls, and the page template (cli/view_page.html).
#include <string_view>

namespace fibtree::cli::view_assets {

std::string_view threeMinJs();
std::string_view orbitControlsJs();
std::string_view pageTemplate();

}  // namespace fibtree::cli::view_assets
