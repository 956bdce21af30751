/* voxface: voice-driven facial animation (Brand & Shan, MERL TR-98-20). The C API of the
 * runtime library (libvoxface), for callers that cannot use C++ (C programs, FFI from Python,
 * Rust, C#, game engines). It wraps the C++ API of voxface.hpp one to one; see docs/c-api.md.
 *
 *   vf_model* model; vf_motion* motion;
 *   if (vf_model_load_default(&model) != VF_OK) { fprintf(stderr, "%s\n", vf_last_error()); ... }
 *   if (vf_animate_file(model, "speech.wav", NULL, &motion) != VF_OK) { ... }
 *   vf_motion_save(motion, "speech.json");
 *   vf_motion_free(motion); vf_model_free(model);
 *
 * Conventions:
 *  - Every function that can fail returns a vf_status; on failure vf_last_error() gives a
 *    one-line message naming the file or argument and the problem. No C++ exception ever
 *    leaves the library. A NULL where an object is required gives VF_INVALID_ARGUMENT.
 *  - Objects are opaque; each *_free accepts NULL. Pointers returned by accessors (arrays,
 *    names) are owned by the object they came from and stay valid until it is freed.
 *  - Frames are 0-based; frame t is at t * den / num seconds (vf_motion_fps). Points are in the
 *    model's registered face pixels, in the order of vf_model_point_name.
 *  - Objects may be used from several threads at once for reading (animating with one model
 *    or animator from several threads is safe); freeing must not race with use.
 * The header is C89-compatible apart from <stdint.h> (C99, and every C89 toolchain in use). */
#ifndef VOXFACE_VOXFACE_H
#define VOXFACE_VOXFACE_H

#include <stddef.h>
#include <stdint.h>

#include "voxface/export.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum vf_status {
  VF_OK = 0,
  VF_ERROR = 1,            /* bad input: a missing or corrupt file, audio too short, ... */
  VF_INVALID_ARGUMENT = 2  /* a NULL pointer, a rate or count out of range, an index past the end */
} vf_status;

typedef struct vf_model vf_model;
typedef struct vf_animator vf_animator;
typedef struct vf_motion vf_motion;

/* How the motion is synthesised (voxface::AnimateOptions). Fill with vf_animate_options_init,
 * then change fields: `size` tells the library which fields the caller's header had, so fields
 * added in later versions take their defaults for programs built earlier. A NULL options
 * pointer means the defaults. */
typedef struct vf_animate_options {
  size_t size;            /* sizeof(vf_animate_options), set by vf_animate_options_init */
  int soft;               /* 1: posterior-weighted (the default); 0: eq. 3 through the Viterbi path */
  double velocity_weight; /* weight of eq. 3's velocity term, in (0, 1000]; 1 as trained */
  double gain;            /* scale of the motion about the rest face, in (0, 10]; 1 as learned */
  /* Since 0.2 (read only when `size` covers them): */
  double warp;            /* every frequency of the voice scaled by this before analysis (VTLN), in
                             [0.8, 1.25]; 1 as recorded */
  int adapt;              /* 1: adapted to the input's voice: the warp from its pitch against the model's
                             speaker's, then an fMLLR transform of its features (2 s or more) */
  /* Since December 2026 (read only when `size` covers it): */
  int phonetic;           /* 1: a model's phonetic stream used (the default); 0: left out, ~20x faster */
  const char* transcript; /* what the speech says (UTF-8 text), aligned into the phonetic stream; NULL:
                             unknown. Copied during the call; the library keeps no pointer to it */
} vf_animate_options;

/* The library's version, "MAJOR.MINOR.PATCH"; a static string. */
VOXFACE_API const char* vf_version(void);

/* The message of the last failed call on this thread ("" when none has failed). Successful
 * calls leave it as it was. Valid until the next failing call on the same thread. */
VOXFACE_API const char* vf_last_error(void);

/* Progress messages (what the voxface CLI prints to stderr) go to stderr by default. A callback
 * receives them instead, one line each without the newline, never concurrently; `user` is passed
 * back untouched. NULL restores stderr. level: 1 info, 2 debug. */
typedef void (*vf_log_callback)(int level, const char* message, void* user);
VOXFACE_API void vf_set_log_callback(vf_log_callback callback, void* user);
/* Messages above `level` are not produced (0 quiet, 1 info, the default, 2 debug). */
VOXFACE_API vf_status vf_set_log_level(int level);

/* ---- models ---------------------------------------------------------------------------- */

/* Reads a .vxf model (`voxface train` writes one) into *out, which the caller frees with
 * vf_model_free. VF_ERROR naming `path` when it is missing, truncated or corrupt. */
VOXFACE_API vf_status vf_model_load(const char* path, vf_model** out);
/* The default model embedded in the library (GRID speaker 1; credit in models/ATTRIBUTION.md,
 * installed as share/voxface/ATTRIBUTION.md). Parsed once; each call returns a new handle. */
VOXFACE_API vf_status vf_model_load_default(vf_model** out);
/* A model from `size` bytes of a .vxf file in memory (copied: the buffer may be freed after the
 * call). `name` (may be NULL: "<memory>") is used in error messages. */
VOXFACE_API vf_status vf_model_from_bytes(const void* data, size_t size, const char* name, vf_model** out);
VOXFACE_API void vf_model_free(vf_model* model);
/* The model adapted to one voice from `count` recordings of it (any files the library decodes; at
 * least 2 s voiced in all): a vocal-tract-length warp from the voice's pitch against the model's
 * speaker's and an fMLLR transform of its features under that warp, stored in *out (free it with
 * vf_model_free), which every animation with it applies.
 * VF_ERROR for too little voiced speech (the message gives the minimum) or a file that does not
 * decode; VF_INVALID_ARGUMENT for NULL paths or count 0. */
VOXFACE_API vf_status vf_model_adapt(const vf_model* model, const char* const* paths, size_t count, vf_model** out);
/* The warp the model applies to every input (1: none); -1 (and vf_last_error) for a NULL model. */
VOXFACE_API double vf_model_warp(const vf_model* model);

/* Its path, the name given to vf_model_from_bytes, or "<default>"; NULL for a NULL model. */
VOXFACE_API const char* vf_model_name(const vf_model* model);
/* The frame rate as an exact ratio num/den frames per second (25/1, 30000/1001). */
VOXFACE_API vf_status vf_model_fps(const vf_model* model, int64_t* num, int64_t* den);
/* P, the number of tracked points a motion has; -1 (and vf_last_error) for a NULL model. */
VOXFACE_API int vf_model_point_count(const vf_model* model);
/* The name of point i in 0..P-1 ("lip_inner_upper_mid"); NULL when out of range. */
VOXFACE_API const char* vf_model_point_name(const vf_model* model, int i);
/* K, the face space's dimension (coefficients per frame); the vocal HMM's state count. */
VOXFACE_API int vf_model_components(const vf_model* model);
VOXFACE_API int vf_model_states(const vf_model* model);

/* ---- animating ------------------------------------------------------------------------- */

/* The defaults: soft 1 (0 in releases before December 2026), velocity_weight 1, gain 1, warp 1, adapt 0,
 * phonetic 1, transcript NULL (and size). Options whose size is 0 or too
 * small for the fields below (a struct not filled by this function) give VF_INVALID_ARGUMENT. */
VOXFACE_API void vf_animate_options_init(vf_animate_options* options);

/* An animator precomputes the model's densities once for many inputs; the vf_animate_*
 * functions below build one per call. It keeps its own reference to the model's data, so the
 * model may be freed first. VF_INVALID_ARGUMENT for an option out of range. */
VOXFACE_API vf_status vf_animator_new(const vf_model* model, const vf_animate_options* options, vf_animator** out);
VOXFACE_API void vf_animator_free(vf_animator* animator);

/* Animates any audio file the library decodes (WAV, FLAC, Ogg, MP3, a video's sound track)
 * into *out, which the caller frees with vf_motion_free. VF_ERROR naming `path` for a missing,
 * undecodable or too short file. */
VOXFACE_API vf_status vf_animator_animate_file(const vf_animator* animator, const char* path, vf_motion** out);
/* How far a long call has got (voxface::Progress): `stage` ("analysing speech.wav", "recognising
 * phones", "synthesising") and `unit` ("frames") are valid during the call only; `done` of
 * `total` (0: not known in advance) rises from 0 to total in each stage. Called often, on the
 * calling thread or, one at a time, from the library's worker threads: return quickly. Return 0
 * to go on; anything else stops the call, which then fails with VF_ERROR ("stopped by the
 * progress callback") and gives no motion. */
typedef int (*vf_progress_callback)(const char* stage, const char* unit, int64_t done, int64_t total,
                                    void* user_data);
/* vf_animator_animate_file, telling `progress` (with `user_data`) how far it has got; a NULL
 * progress is vf_animator_animate_file. */
VOXFACE_API vf_status vf_animator_animate_file_progress(const vf_animator* animator, const char* path,
                                                        vf_progress_callback progress, void* user_data,
                                                        vf_motion** out);
/* `count` floats (all channels together), `channels` interleaved, at `rate` Hz, full scale 1.0;
 * downmixed and resampled to the model's analysis rate, not kept. VF_INVALID_ARGUMENT for a
 * NULL buffer with count > 0, a rate or channel count < 1, or a count that is not a whole
 * number of frames; VF_ERROR for audio shorter than one frame (count 0 included). */
VOXFACE_API vf_status vf_animator_animate_samples(const vf_animator* animator, const float* samples, size_t count,
                                                  int rate, int channels, vf_motion** out);

/* The same with a temporary animator (options may be NULL: the defaults). */
VOXFACE_API vf_status vf_animate_file(const vf_model* model, const char* path, const vf_animate_options* options,
                                      vf_motion** out);
VOXFACE_API vf_status vf_animate_samples(const vf_model* model, const float* samples, size_t count, int rate,
                                         int channels, const vf_animate_options* options, vf_motion** out);

/* ---- motion ------------------------------------------------------------------------------ */

/* T frames and P points (the model's); -1 for a NULL motion. */
VOXFACE_API int vf_motion_frames(const vf_motion* motion);
VOXFACE_API int vf_motion_point_count(const vf_motion* motion);
VOXFACE_API const char* vf_motion_point_name(const vf_motion* motion, int i);
VOXFACE_API vf_status vf_motion_fps(const vf_motion* motion, int64_t* num, int64_t* den);
/* Frame `frame`'s time in seconds, frame * den / num; VF_INVALID_ARGUMENT outside 0..T-1. */
VOXFACE_API vf_status vf_motion_time(const vf_motion* motion, int frame, double* seconds);
/* Every position, T x P x 2 doubles row-major: x of point p at frame t is [(t * P + p) * 2],
 * y the next one; in the model's face pixels. Owned by the motion. */
VOXFACE_API const double* vf_motion_points(const vf_motion* motion);
/* T vocal-HMM states (Viterbi path), 0-based. Owned by the motion. */
VOXFACE_API const int* vf_motion_states(const vf_motion* motion);
/* T posteriors P(state t | the whole audio), in [0, 1]. Owned by the motion. */
VOXFACE_API const double* vf_motion_confidence(const vf_motion* motion);
/* K, and the face-space trajectory T x K row-major (deviations from the rest face). Owned. */
VOXFACE_API int vf_motion_components(const vf_motion* motion);
VOXFACE_API const double* vf_motion_coefficients(const vf_motion* motion);
/* Writes the motion to `path` atomically, the format chosen by its extension, case-insensitive
 * (.json, .csv; .mp4 when libvoxface_train is loaded). VF_ERROR listing the known formats for
 * an unknown extension. */
VOXFACE_API vf_status vf_motion_save(const vf_motion* motion, const char* path);
VOXFACE_API void vf_motion_free(vf_motion* motion);

/* ---- Streams: audio pushed as it arrives, each frame delivered as soon as it is final ----
 * (voxface.hpp's Stream; docs/live.md). A stream normalises the features by the audio so far and
 * does without the phonetic stream; an animator made with `adapt` cannot start one. */

typedef struct vf_stream vf_stream;

/* One final frame; its pointers are valid during the callback only. */
typedef struct vf_frame {
  int index;
  double time;                /* seconds */
  int state;
  double confidence;
  const double* points;       /* point_count x 2: x0, y0, x1, y1, ... */
  int point_count;
  const double* blendshapes;  /* ARKit's 52, in [0, 1] (docs/controls.md's order) */
  int blendshape_count;
  const double* visemes;      /* the 15 visemes, summing to 1 */
  int viseme_count;
  double mouth_opening;       /* [0, 1], times voicing */
  double voicing;             /* speech 1 .. silence 0 */
  char mouth_shape;           /* Rhubarb's letter, 'A'-'H' or 'X' */
  double audio_seconds;       /* audio pushed when the frame became final */
} vf_frame;

/* Called for every final frame, in order; a non-zero return ends the stream (the push or finish
 * that delivered the frame returns VF_ERROR, "stopped by the frame callback"). */
typedef int (*vf_frame_callback)(const vf_frame* frame, void* user_data);

typedef struct vf_stream_options {
  size_t size;      /* sizeof(vf_stream_options), set by vf_stream_options_init */
  int lag;          /* frames of look-ahead past the features' own (1: under 120 ms in all) */
  int block;        /* frames made final together (1: each as soon as it can) */
} vf_stream_options;

VOXFACE_API void vf_stream_options_init(vf_stream_options* options);

/* `sample_rate` Hz, `channels` interleaved; `options` NULL for the defaults. */
VOXFACE_API vf_status vf_stream_start(const vf_animator* animator, int sample_rate, int channels,
                                      const vf_stream_options* options, vf_frame_callback on_frame,
                                      void* user_data, vf_stream** out);
/* `count` floats (a whole number of frames), full scale 1.0. */
VOXFACE_API vf_status vf_stream_push(vf_stream* stream, const float* samples, size_t count);
/* Ends the audio and delivers the remaining frames. */
VOXFACE_API vf_status vf_stream_finish(vf_stream* stream);
/* Seconds of audio past a frame's time needed before it is delivered; -1 for NULL. */
VOXFACE_API double vf_stream_lookahead_seconds(const vf_stream* stream);
VOXFACE_API void vf_stream_free(vf_stream* stream);

#ifdef __cplusplus
}
#endif

#endif /* VOXFACE_VOXFACE_H */
