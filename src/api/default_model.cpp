// The default model, models/default.vxf, embedded in the library at build time (VOX_DEFAULT_MODEL_FILE,
// with the object depending on the file), so a copied or installed library has it without a
// path: the assembler's .incbin copies the file into read-only data.
#include <string>

#ifndef VOX_DEFAULT_MODEL_FILE
#error "VOX_DEFAULT_MODEL_FILE must name models/default.vxf"
#endif

asm(".section .rodata\n"
    ".global vox_default_model_begin\n"
    ".hidden vox_default_model_begin\n"
    ".global vox_default_model_size\n"
    ".hidden vox_default_model_size\n"
    ".balign 16\n"
    "vox_default_model_begin:\n"
    ".incbin \"" VOX_DEFAULT_MODEL_FILE "\"\n"
    "vox_default_model_end:\n"
    ".balign 16\n"
    "vox_default_model_size:\n"
    ".quad vox_default_model_end - vox_default_model_begin\n"
    ".previous\n");

extern "C" {
extern const char vox_default_model_begin[] __asm__("vox_default_model_begin");
extern const unsigned long long vox_default_model_size __asm__("vox_default_model_size");
}

namespace voxface {

std::string DefaultModelBytes() {
  return std::string(vox_default_model_begin, static_cast<std::size_t>(vox_default_model_size));
}

}  // namespace voxface
