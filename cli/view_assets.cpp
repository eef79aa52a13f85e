// The assembler copies the files in at build time (.incbin), so the program needs no data files
// at run time and the page never fetches anything. Paths come from cli/CMakeLists.txt.
#include "view_assets.hpp"

#define FIBTREE_EMBED(symbol, file)                                                                    \
  asm(".pushsection .rodata\n.global " #symbol "_begin\n.balign 16\n" #symbol "_begin:\n.incbin \"" file \
      "\"\n.global " #symbol "_end\n" #symbol "_end:\n.byte 0\n.popsection\n");                         \
  extern "C" const char symbol##_begin[];                                                              \
  extern "C" const char symbol##_end[];

FIBTREE_EMBED(fibtree_three_min_js, FIBTREE_THREE_JS)
FIBTREE_EMBED(fibtree_orbit_controls_js, FIBTREE_ORBIT_CONTROLS_JS)
FIBTREE_EMBED(fibtree_view_page_html, FIBTREE_VIEW_PAGE_HTML)

namespace fibtree::cli::view_assets {

std::string_view threeMinJs() {
  return {fibtree_three_min_js_begin, static_cast<std::size_t>(fibtree_three_min_js_end - fibtree_three_min_js_begin)};
}
std::string_view orbitControlsJs() {
  return {fibtree_orbit_controls_js_begin,
          static_cast<std::size_t>(fibtree_orbit_controls_js_end - fibtree_orbit_controls_js_begin)};
}
std::string_view pageTemplate() {
  return {fibtree_view_page_html_begin, static_cast<std::size_t>(fibtree_view_page_html_end - fibtree_view_page_html_begin)};
}

}  // namespace fibtree::cli::view_assets
