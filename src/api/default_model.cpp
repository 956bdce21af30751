// The default model, models/default.vxf, embedded in the library at build time (VOX_DEFAULT_MODEL_FILE,
// core/embedded_file.h), so a copied or installed library has it without a path.
#include <string>

#include "core/embedded_file.h"

#ifndef VOX_DEFAULT_MODEL_FILE
#error "VOX_DEFAULT_MODEL_FILE must name models/default.vxf"
#endif

VOX_EMBED_FILE(EmbeddedDefaultModel, VOX_DEFAULT_MODEL_FILE)

namespace voxface {

std::string DefaultModelBytes() { return std::string(EmbeddedDefaultModel()); }

}  // namespace voxface
