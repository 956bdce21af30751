// The page template, src/web/player_template.html, embedded at build time (VOX_PLAYER_TEMPLATE_FILE,
// with the object depending on the file, as src/api/default_model.cpp embeds the default model):
// the writer reads no file at run time, so an installed CLI needs no data directory.
#include "web/player_html.h"

#ifndef VOX_PLAYER_TEMPLATE_FILE
#error "VOX_PLAYER_TEMPLATE_FILE must name src/web/player_template.html"
#endif

asm(".section .rodata\n"
    ".global vox_player_template_begin\n"
    ".hidden vox_player_template_begin\n"
    ".global vox_player_template_size\n"
    ".hidden vox_player_template_size\n"
    "vox_player_template_begin:\n"
    ".incbin \"" VOX_PLAYER_TEMPLATE_FILE "\"\n"
    "vox_player_template_end:\n"
    ".balign 8\n"
    "vox_player_template_size:\n"
    ".quad vox_player_template_end - vox_player_template_begin\n"
    ".previous\n");

extern "C" {
extern const char vox_player_template_begin[] __asm__("vox_player_template_begin");
extern const unsigned long long vox_player_template_size __asm__("vox_player_template_size");
}

namespace vox::web {

std::string_view PlayerTemplate() {
  return {vox_player_template_begin, static_cast<std::size_t>(vox_player_template_size)};
}

}  // namespace vox::web
