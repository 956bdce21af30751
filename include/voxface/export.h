/* VOXFACE_API marks what libvoxface exports: the public classes and functions of voxface.hpp and
 * voxface.h. C-compatible (voxface.h includes it). */
#pragma once

#if defined(_WIN32)
#if defined(VOXFACE_BUILDING)
#define VOXFACE_API __declspec(dllexport)
#else
#define VOXFACE_API __declspec(dllimport)
#endif
#else
#define VOXFACE_API __attribute__((visibility("default")))
#endif
