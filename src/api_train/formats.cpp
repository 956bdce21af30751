// The formats libvoxface_train adds to the one registry when it is loaded (export/registry.h):
// the MP4 previews, which need OpenCV and video encoding (preview/mp4_format.h). A static
// initialiser in the shared library: it runs whenever the library is loaded, before main.
#include "export/registry.h"
#include "preview/mp4_format.h"

namespace voxface {
namespace {

const bool kRegistered = [] {
  vox::exporting::RegisterFormat(vox::preview::MakeMp4Format());
  return true;
}();

}  // namespace
}  // namespace voxface
