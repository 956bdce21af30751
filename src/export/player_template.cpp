// The page template, src/export/player_template.html, embedded at build time (VOX_PLAYER_TEMPLATE_FILE,
// core/embedded_file.h): the writer reads no file at run time, so an installed CLI needs no data
// directory.
#include "core/embedded_file.h"
#include "export/player_html.h"

#ifndef VOX_PLAYER_TEMPLATE_FILE
#error "VOX_PLAYER_TEMPLATE_FILE must name src/export/player_template.html"
#endif

VOX_EMBED_FILE(EmbeddedTemplate, VOX_PLAYER_TEMPLATE_FILE)

namespace vox::exporting {

std::string_view PlayerTemplate() { return EmbeddedTemplate(); }

}  // namespace vox::exporting
