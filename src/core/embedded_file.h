// A file copied into the library's read-only data at build time (the assembler's .incbin), so a
// copied or installed library carries it without a path: the default model, the player page.
// The compile definition giving FILE must come with OBJECT_DEPENDS on it (src/CMakeLists.txt),
// so editing the file rebuilds the object. The symbols are hidden: each library has its own.
#pragma once

#include <cstddef>
#include <string_view>

// Defines `std::string_view NAME()` returning the bytes of FILE (a string literal path).
#define VOX_EMBED_FILE(NAME, FILE)                                                              \
  asm(".section .rodata\n"                                                                      \
      ".global vox_embed_" #NAME "_begin\n"                                                     \
      ".hidden vox_embed_" #NAME "_begin\n"                                                     \
      ".global vox_embed_" #NAME "_size\n"                                                      \
      ".hidden vox_embed_" #NAME "_size\n"                                                      \
      ".balign 16\n"                                                                            \
      "vox_embed_" #NAME "_begin:\n"                                                            \
      ".incbin \"" FILE "\"\n"                                                                  \
      "vox_embed_" #NAME "_end:\n"                                                              \
      ".balign 16\n"                                                                            \
      "vox_embed_" #NAME "_size:\n"                                                             \
      ".quad vox_embed_" #NAME "_end - vox_embed_" #NAME "_begin\n"                             \
      ".previous\n");                                                                           \
  extern "C" const char vox_embed_##NAME##_begin[] __asm__("vox_embed_" #NAME "_begin");        \
  extern "C" const unsigned long long vox_embed_##NAME##_size __asm__("vox_embed_" #NAME "_size"); \
  static std::string_view NAME() {                                                              \
    return {vox_embed_##NAME##_begin, static_cast<std::size_t>(vox_embed_##NAME##_size)};       \
  }
