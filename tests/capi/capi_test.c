/* The C API (include/voxface/voxface.h) from a C program, compiled as C: the default model, a
 * synthetic buffer, a WAV written here, and the bad inputs a C caller can pass (case "core"); a
 * file spoken by espeak-ng ("spoken") and the log callback on an AAC file the ffmpeg CLI writes
 * ("log-callback"), each its own CTest test that exits 77 (skipped) when its tool is missing.
 * Usage: vox_capi_test WORK_DIR core|spoken|log-callback. The comparison with the C++ API is in
 * tests/api/capi_match_test.cpp (it needs a C++ compiler). */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "voxface/voxface.h"

static int failures = 0;

#define CHECK(cond)                                                         \
  do {                                                                      \
    if (!(cond)) {                                                          \
      fprintf(stderr, "%s:%d: CHECK(%s) failed; vf_last_error: %s\n",      \
              __FILE__, __LINE__, #cond, vf_last_error());                  \
      ++failures;                                                           \
    }                                                                       \
  } while (0)

/* 1 s of a 220 Hz tone with its harmonics plus a little noise: voiced enough to move the face. */
static float* Synthetic(int rate, int channels, size_t* count) {
  size_t frames = (size_t)rate, i;
  int c;
  float* s = (float*)malloc(frames * (size_t)channels * sizeof(float));
  srand(1);
  for (i = 0; i < frames; ++i) {
    double t = (double)i / rate, v = 0;
    int h;
    for (h = 1; h <= 5; ++h) v += 0.3 / h * sin(2 * 3.14159265358979 * 220.0 * h * t);
    v += 0.02 * ((double)rand() / RAND_MAX - 0.5);
    for (c = 0; c < channels; ++c) s[i * (size_t)channels + (size_t)c] = (float)v;
  }
  *count = frames * (size_t)channels;
  return s;
}

static void Put16(FILE* f, unsigned v) { fputc((int)(v & 255), f); fputc((int)((v >> 8) & 255), f); }
static void Put32(FILE* f, unsigned long v) { Put16(f, (unsigned)(v & 65535)); Put16(f, (unsigned)(v >> 16)); }

/* A 16-bit PCM WAV of `samples` (rounded the way the decoder reads them back, /32768). */
static int WriteWav(const char* path, const float* samples, size_t count, int rate, int channels) {
  FILE* f = fopen(path, "wb");
  size_t i;
  if (f == NULL) return 0;
  fwrite("RIFF", 1, 4, f); Put32(f, 36 + 2 * (unsigned long)count); fwrite("WAVEfmt ", 1, 8, f);
  Put32(f, 16); Put16(f, 1); Put16(f, (unsigned)channels); Put32(f, (unsigned long)rate);
  Put32(f, (unsigned long)rate * 2 * (unsigned long)channels); Put16(f, 2 * (unsigned)channels); Put16(f, 16);
  fwrite("data", 1, 4, f); Put32(f, 2 * (unsigned long)count);
  for (i = 0; i < count; ++i) {
    long v = (long)floor(samples[i] * 32768.0 + 0.5);
    Put16(f, (unsigned)(v < -32768 ? -32768 : v > 32767 ? 32767 : v) & 65535u);
  }
  return fclose(f) == 0;
}

/* Frames as the audio's length says, every value finite, states and confidences sane. */
static void CheckMotion(const vf_motion* m, double seconds, int points) {
  int t, frames = vf_motion_frames(m), k = vf_motion_components(m);
  const double* p = vf_motion_points(m);
  const double* conf = vf_motion_confidence(m);
  const double* coef = vf_motion_coefficients(m);
  const int* states = vf_motion_states(m);
  double time;
  CHECK(frames >= (int)(seconds * 25) - 1 && frames <= (int)(seconds * 25) + 1);
  CHECK(vf_motion_point_count(m) == points && k > 0);
  CHECK(p != NULL && conf != NULL && coef != NULL && states != NULL);
  if (p == NULL || conf == NULL || coef == NULL || states == NULL) return;
  for (t = 0; t < frames * points * 2; ++t) CHECK(isfinite(p[t]));
  for (t = 0; t < frames * k; ++t) CHECK(isfinite(coef[t]));
  for (t = 0; t < frames; ++t) CHECK(conf[t] >= 0 && conf[t] <= 1 && states[t] >= 0);
  CHECK(vf_motion_time(m, frames - 1, &time) == VF_OK && fabs(time - (frames - 1) / 25.0) < 1e-12);
  CHECK(vf_motion_time(m, frames, &time) == VF_INVALID_ARGUMENT && strstr(vf_last_error(), "frame") != NULL);
}

static double MaxDiff(const vf_motion* a, const vf_motion* b) {
  int i, n = vf_motion_frames(a) * vf_motion_point_count(a) * 2;
  double d = 0;
  if (vf_motion_frames(a) != vf_motion_frames(b)) return 1e9;
  for (i = 0; i < n; ++i) d = fmax(d, fabs(vf_motion_points(a)[i] - vf_motion_points(b)[i]));
  return d;
}

/* The file's bytes, NUL-terminated (NULL when unreadable); *size gets their count. */
static char* ReadAll(const char* path, long* size) {
  FILE* f = fopen(path, "rb");
  char* bytes;
  long n;
  if (f == NULL) return NULL;
  fseek(f, 0, SEEK_END);
  n = ftell(f);
  fseek(f, 0, SEEK_SET);
  bytes = (char*)malloc((size_t)n + 1);
  if (bytes != NULL && fread(bytes, 1, (size_t)n, f) != (size_t)n) n = -1;
  fclose(f);
  if (bytes == NULL || n < 0) return free(bytes), (char*)NULL;
  bytes[n] = '\0';
  *size = n;
  return bytes;
}

/* A saved motion JSON read back with no JSON library (the layout of docs/api.md's motion file:
 * one {"frame": t, "time": ..., "state": ..., "confidence": ..., "points": {"NAME": [x, y], ...}}
 * per frame) against the motion's own arrays, to the printed precision (3 decimals for points, 6
 * for times, 6 significant digits for confidences). Returns the frames read. */
static int CheckSavedJson(const char* path, const vf_model* model, const vf_motion* m) {
  long size = 0;
  char* text = ReadAll(path, &size);
  const char* at = text;
  int t, p, frames = vf_motion_frames(m), points = vf_motion_point_count(m);
  char key[64];
  CHECK(text != NULL && size > 0 && text[0] == '{');
  if (text == NULL) return 0;
  for (t = 0; t < frames; ++t) {
    double time, conf;
    int state;
    sprintf(key, "{\"frame\": %d, ", t);
    at = strstr(at, key);
    CHECK(at != NULL);
    if (at == NULL) break;
    CHECK(sscanf(at + strlen(key), "\"time\": %lf, \"state\": %d, \"confidence\": %lf", &time, &state, &conf) == 3);
    CHECK(fabs(time - t / 25.0) <= 5e-7 && state == vf_motion_states(m)[t]);
    CHECK(fabs(conf - vf_motion_confidence(m)[t]) <= 5e-6 * fabs(vf_motion_confidence(m)[t]) + 1e-12);
    for (p = 0; p < points; ++p) {
      double x = NAN, y = NAN;
      char name[96];
      /* The model's names in its order, each once per frame: "NAME": [x, y]. */
      sprintf(name, "\"%.80s\": [", vf_model_point_name(model, p));
      at = strstr(at, name);
      CHECK(at != NULL);
      if (at == NULL) break;
      at += strlen(name);
      CHECK(sscanf(at, "%lf, %lf]", &x, &y) == 2);
      CHECK(fabs(x - vf_motion_points(m)[(t * points + p) * 2]) <= 5e-4 + 1e-9);
      CHECK(fabs(y - vf_motion_points(m)[(t * points + p) * 2 + 1]) <= 5e-4 + 1e-9);
    }
    if (at == NULL) break;
  }
  sprintf(key, "{\"frame\": %d, ", frames);
  CHECK(strstr(text, key) == NULL); /* no frame past the motion's */
  free(text);
  return t;
}

/* Frames as a live caller takes them; stops the stream at `stop_at` frames. */
typedef struct FramesSeen {
  int calls, stop_at, bad, last_index;
} FramesSeen;
static int OnFrame(const vf_frame* f, void* user) {
  FramesSeen* seen = (FramesSeen*)user;
  if (f->index != seen->last_index + 1 || f->point_count != 68 || f->blendshape_count != 52 || f->viseme_count != 15 ||
      f->points == NULL || f->blendshapes == NULL || f->visemes == NULL || f->voicing < 0 || f->voicing > 1 ||
      !((f->mouth_shape >= 'A' && f->mouth_shape <= 'H') || f->mouth_shape == 'X'))
    ++seen->bad;
  seen->last_index = f->index;
  ++seen->calls;
  return seen->stop_at > 0 && seen->calls >= seen->stop_at;
}

/* Progress reports as a caller's bar would take them; stops the call at `stop_at` reports. */
typedef struct ProgressSeen {
  int calls, stop_at, bad;
  int64_t last_done, last_total;
  char last_stage[64];
} ProgressSeen;
static int OnProgress(const char* stage, const char* unit, int64_t done, int64_t total, void* user) {
  ProgressSeen* seen = (ProgressSeen*)user;
  ++seen->calls;
  if (stage == NULL || unit == NULL || stage[0] == '\0' || strcmp(unit, "frames") != 0 || done < 0 ||
      (total > 0 && done > total))
    ++seen->bad;
  seen->last_done = done;
  seen->last_total = total;
  snprintf(seen->last_stage, sizeof seen->last_stage, "%s", stage ? stage : "");
  return seen->stop_at > 0 && seen->calls >= seen->stop_at;
}

static int log_lines = 0;
static void OnLog(int level, const char* message, void* user) {
  /* One line naming the file and what was skipped; count only those. */
  if (level == 1 && strstr(message, "capi_damaged.aac: skipped") != NULL) *(int*)user += 1;
}

/* Everything that needs no other program. */
static void Core(const char* dir) {
  char wav[1024], bad[1024], json[1024];
  vf_model* model = NULL;
  vf_motion *a = NULL, *b = NULL, *m = NULL;
  vf_animate_options options;
  size_t count;
  float* mono;
  float* stereo;
  int64_t num = 0, den = 0;
  FILE* f;
  sprintf(wav, "%.900s/capi_stereo.wav", dir);
  sprintf(bad, "%.900s/capi_corrupt.wav", dir);
  sprintf(json, "%.900s/capi_motion.JSON", dir);

  CHECK(strcmp(vf_version(), "0.1.0") == 0);
  CHECK(vf_model_load_default(&model) == VF_OK);
  CHECK(vf_model_fps(model, &num, &den) == VF_OK && num == 25 && den == 1);
  CHECK(vf_model_point_count(model) == 68 && vf_model_point_name(model, 0) != NULL);
  CHECK(vf_model_point_name(model, 68) == NULL && strstr(vf_last_error(), "68") != NULL);
  CHECK(strcmp(vf_model_name(model), "<default>") == 0 && vf_model_states(model) > 0);

  /* A buffer at 16 kHz mono, and the same signal at 44.1 kHz stereo through a WAV file. */
  mono = Synthetic(16000, 1, &count);
  CHECK(vf_animate_samples(model, mono, count, 16000, 1, NULL, &a) == VF_OK);
  CheckMotion(a, 1.0, 68);
  stereo = Synthetic(44100, 2, &count);
  CHECK(WriteWav(wav, stereo, count, 44100, 2));
  CHECK(vf_animate_file(model, wav, NULL, &b) == VF_OK);
  CheckMotion(b, 1.0, 68);
  vf_motion_free(b);
  CHECK(vf_animate_samples(model, stereo, count, 44100, 2, NULL, &b) == VF_OK);
  CHECK(MaxDiff(a, b) < 0.5); /* the same signal, resampled from another rate */
  CHECK(vf_animate_file(model, wav, NULL, &m) == VF_OK);
  CHECK(m != NULL && MaxDiff(b, m) < 1e-3); /* the file holds the buffer at 16 bits */
  vf_motion_free(m);
  m = NULL;

  /* Progress: the same motion with a callback told each stage, ending at its total; a non-zero
     answer stops the call with no motion and says why. */
  {
    vf_animator* animator = NULL;
    ProgressSeen seen;
    memset(&seen, 0, sizeof seen);
    CHECK(vf_animator_new(model, NULL, &animator) == VF_OK);
    CHECK(vf_animator_animate_file_progress(animator, wav, OnProgress, &seen, &m) == VF_OK);
    CHECK(m != NULL && MaxDiff(b, m) < 1e-3);
    CHECK(seen.calls >= 3 && seen.bad == 0);
    CHECK(strcmp(seen.last_stage, "synthesising") == 0 && seen.last_total == vf_motion_frames(m) &&
          seen.last_done == seen.last_total);
    vf_motion_free(m);
    memset(&seen, 0, sizeof seen);
    seen.stop_at = 1;
    CHECK(vf_animator_animate_file_progress(animator, wav, OnProgress, &seen, &m) == VF_ERROR && m == NULL);
    CHECK(seen.calls == 1 && strstr(vf_last_error(), "stopped by the progress callback") != NULL);
    CHECK(vf_animator_animate_file_progress(animator, wav, NULL, NULL, &m) == VF_OK && m != NULL);
    vf_motion_free(m);
    m = NULL;
    vf_animator_free(animator);
  }

  /* A stream: frames while the audio arrives, every one once, in order; a non-zero answer stops it. */
  {
    vf_animator* animator = NULL;
    vf_stream* stream = NULL;
    vf_stream_options so;
    FramesSeen seen;
    size_t at;
    memset(&seen, 0, sizeof seen);
    seen.last_index = -1;
    vf_stream_options_init(&so);
    CHECK(so.size == sizeof so && so.lag == 1 && so.block == 1);
    CHECK(vf_animator_new(model, NULL, &animator) == VF_OK);
    CHECK(vf_stream_start(animator, 16000, 1, &so, OnFrame, &seen, &stream) == VF_OK && stream != NULL);
    CHECK(vf_stream_lookahead_seconds(stream) > 0.04 && vf_stream_lookahead_seconds(stream) <= 0.12);
    for (at = 0; at < 16000; at += 160) CHECK(vf_stream_push(stream, mono + at, 160) == VF_OK);
    CHECK(seen.calls >= 20); /* most of the second's 25 frames before the end */
    CHECK(vf_stream_finish(stream) == VF_OK);
    CHECK(seen.calls == 25 && seen.bad == 0);
    vf_stream_free(stream);
    memset(&seen, 0, sizeof seen);
    seen.last_index = -1;
    seen.stop_at = 3;
    CHECK(vf_stream_start(animator, 16000, 1, NULL, OnFrame, &seen, &stream) == VF_OK);
    CHECK(vf_stream_push(stream, mono, 16000) == VF_ERROR && strstr(vf_last_error(), "stopped by the frame callback"));
    CHECK(seen.calls == 3 && vf_stream_finish(stream) == VF_ERROR);
    vf_stream_free(stream);
    CHECK(vf_stream_start(animator, 0, 1, NULL, OnFrame, &seen, &stream) == VF_ERROR && stream == NULL);
    CHECK(vf_stream_push(NULL, mono, 10) == VF_INVALID_ARGUMENT && vf_stream_lookahead_seconds(NULL) == -1);
    vf_animator_free(animator);
  }

  /* Options: a larger gain moves the points further from the default motion. */
  vf_animate_options_init(&options);
  CHECK(options.size == sizeof options && options.gain == 1 && options.velocity_weight == 1 && options.soft == 1 &&
        options.phonetic == 1);
  options.gain = 2;
  CHECK(vf_animate_samples(model, mono, 16000, 16000, 1, &options, &m) == VF_OK && MaxDiff(a, m) > 0);
  vf_motion_free(m);
  options.gain = 0;
  CHECK(vf_animate_samples(model, mono, 16000, 16000, 1, &options, &m) == VF_INVALID_ARGUMENT && m == NULL);
  CHECK(strstr(vf_last_error(), "gain") != NULL);
  /* VTLN: a warp out of range is refused; --adapt on the default model (it records its speaker's
     pitch) keeps the frames; a caller built before the fields (a 0.1 size) gets no warp. */
  vf_animate_options_init(&options);
  CHECK(options.warp == 1 && options.adapt == 0);
  options.warp = 0.5;
  CHECK(vf_animate_samples(model, mono, 16000, 16000, 1, &options, &m) == VF_INVALID_ARGUMENT && m == NULL);
  CHECK(strstr(vf_last_error(), "warp") != NULL);
  /* --adapt chooses the warp from the input's pitch: for this 220 Hz tone, twice the default
     speaker's, the lowest, 0.84 (as vf_model_adapt below finds from the same tone), so the motion
     is the one with that warp given, and not the unwarped one (a tone barely moves the face, so
     by little). */
  {
    vf_motion* warped = NULL;
    options.warp = 0.84;
    CHECK(vf_animate_samples(model, mono, 16000, 16000, 1, &options, &warped) == VF_OK);
    options.warp = 1;
    options.adapt = 1;
    CHECK(vf_animate_samples(model, mono, 16000, 16000, 1, &options, &m) == VF_OK);
    CHECK(m != NULL && warped != NULL && MaxDiff(m, warped) == 0 && MaxDiff(m, a) > 0);
    vf_motion_free(m);
    vf_motion_free(warped);
  }
  /* The phonetic stream of the default model: left out, the motion changes and keeps its frames;
     a transcript is accepted (a tone: its words find no path, and the loop is used). */
  vf_animate_options_init(&options);
  CHECK(options.transcript == NULL);
  options.phonetic = 0;
  CHECK(vf_animate_samples(model, mono, 16000, 16000, 1, &options, &m) == VF_OK);
  CHECK(m != NULL && vf_motion_frames(m) == vf_motion_frames(a) && MaxDiff(a, m) > 0);
  vf_motion_free(m);
  options.phonetic = 1;
  options.transcript = "bin blue at f two now";
  CHECK(vf_animate_samples(model, mono, 16000, 16000, 1, &options, &m) == VF_OK);
  CHECK(m != NULL && MaxDiff(a, m) == 0); /* no path for the words: the phone loop's motion */
  vf_motion_free(m);
  options.size = offsetof(vf_animate_options, gain) + sizeof(double);
  options.warp = 0.5; /* beyond this caller's struct: not read */
  CHECK(vf_animate_samples(model, mono, 16000, 16000, 1, &options, &m) == VF_OK && MaxDiff(a, m) == 0);
  vf_motion_free(m);
  /* Adaptation: the 1 s 220 Hz tone file three times is 3 s voiced at twice the default model's
     speaker's pitch, so the lowest warp; one second alone is too little. */
  {
    const char* three[3];
    vf_model* adapted = NULL;
    three[0] = three[1] = three[2] = wav;
    CHECK(vf_model_adapt(model, three, 3, &adapted) == VF_OK && adapted != NULL);
    CHECK(fabs(vf_model_warp(adapted) - 0.84) < 1e-9 && vf_model_warp(model) == 1.0);
    vf_model_free(adapted);
    CHECK(vf_model_adapt(model, three, 1, &adapted) == VF_ERROR && adapted == NULL);
    CHECK(strstr(vf_last_error(), "at least 2 s voiced") != NULL);
    CHECK(vf_model_adapt(model, three, 0, &adapted) == VF_INVALID_ARGUMENT);
    CHECK(vf_model_warp(NULL) == -1);
  }
  memset(&options, 0, sizeof options); /* not filled by vf_animate_options_init */
  options.gain = 1;
  CHECK(vf_animate_samples(model, mono, 16000, 16000, 1, &options, &m) == VF_INVALID_ARGUMENT && m == NULL);
  CHECK(strstr(vf_last_error(), "vf_animate_options_init") != NULL);

  /* Saving by extension (case-insensitive), and an unknown one naming the known formats. */
  CHECK(vf_motion_save(a, json) == VF_OK);
  CHECK(CheckSavedJson(json, model, a) == vf_motion_frames(a));
  CHECK(vf_motion_save(a, "out.xyz") == VF_ERROR && strstr(vf_last_error(), ".json") != NULL);

  /* Bad input: each a status, a message naming the culprit, and no object. */
  vf_model_free(model);
  CHECK(vf_model_load("/nonexistent/speaker.vxf", &model) == VF_ERROR && model == NULL);
  CHECK(strstr(vf_last_error(), "/nonexistent/speaker.vxf") != NULL);
  CHECK(vf_model_from_bytes("not a model", 11, "junk.vxf", &model) == VF_ERROR && model == NULL);
  CHECK(strstr(vf_last_error(), "junk.vxf") != NULL);
  CHECK(vf_model_load(NULL, &model) == VF_INVALID_ARGUMENT && model == NULL && strstr(vf_last_error(), "path") != NULL);
  CHECK(vf_model_load_default(NULL) == VF_INVALID_ARGUMENT);
  CHECK(vf_model_load_default(&model) == VF_OK);
  f = fopen(bad, "wb");
  CHECK(f != NULL);
  if (f != NULL) fputs("RIFF\x10\0\0\0WAVEfmt this is not audio at all", f), fclose(f);
  CHECK(vf_animate_file(model, bad, NULL, &m) == VF_ERROR && m == NULL && strstr(vf_last_error(), bad) != NULL);
  CHECK(vf_animate_file(model, "/nonexistent.wav", NULL, &m) == VF_ERROR && strstr(vf_last_error(), "/nonexistent.wav"));
  CHECK(vf_animate_samples(NULL, mono, 16000, 16000, 1, NULL, &m) == VF_INVALID_ARGUMENT && m == NULL);
  CHECK(vf_animate_samples(model, NULL, 16000, 16000, 1, NULL, &m) == VF_INVALID_ARGUMENT);
  CHECK(vf_animate_samples(model, mono, 16000, 16000, 1, NULL, NULL) == VF_INVALID_ARGUMENT);
  CHECK(vf_animate_samples(model, mono, 0, 16000, 1, NULL, &m) == VF_ERROR && m == NULL);
  CHECK(strstr(vf_last_error(), "shorter than one frame") != NULL);
  CHECK(vf_animate_samples(model, mono, 16000, 0, 1, NULL, &m) == VF_INVALID_ARGUMENT);
  CHECK(strstr(vf_last_error(), "rate") != NULL);
  CHECK(vf_animate_samples(model, mono, 15999, 16000, 2, NULL, &m) == VF_INVALID_ARGUMENT);
  CHECK(vf_motion_frames(NULL) == -1 && vf_motion_points(NULL) == NULL && vf_motion_save(NULL, json) != VF_OK);
  CHECK(vf_motion_save(a, NULL) == VF_INVALID_ARGUMENT && vf_set_log_level(7) == VF_INVALID_ARGUMENT);

  vf_motion_free(m);
  vf_motion_free(a);
  vf_motion_free(b);
  vf_model_free(model);
  vf_model_free(NULL);
  vf_motion_free(NULL);
  free(mono);
  free(stereo);
}

/* The length a 16-bit PCM WAV's header gives (its "fmt " and "data" chunks), in seconds; -1 when
 * the file is not one. */
static double WavSeconds(const char* path) {
  long size = 0, at = 12;
  unsigned char* b = (unsigned char*)ReadAll(path, &size);
  double rate = 0, frame_bytes = 0, seconds = -1;
  while (b != NULL && at + 8 <= size) {
    unsigned long n = b[at + 4] | (unsigned long)b[at + 5] << 8 | (unsigned long)b[at + 6] << 16 | (unsigned long)b[at + 7] << 24;
    if (memcmp(b + at, "fmt ", 4) == 0 && at + 24 <= size) {
      rate = b[at + 12] | (unsigned long)b[at + 13] << 8 | (unsigned long)b[at + 14] << 16;
      frame_bytes = b[at + 20] | b[at + 21] << 8; /* block align: channels x bytes a sample */
    } else if (memcmp(b + at, "data", 4) == 0 && rate > 0 && frame_bytes > 0) {
      if (n > (unsigned long)(size - at - 8)) n = (unsigned long)(size - at - 8); /* a streamed header */
      seconds = n / frame_bytes / rate;
      break;
    }
    at += 8 + (long)n + (long)(n & 1);
  }
  free(b);
  return seconds;
}

/* espeak-ng speech: a real voice at 22.05 kHz through the file path. */
static int Spoken(const char* dir) {
  char spoken[1024], command[2200];
  vf_model* model = NULL;
  vf_motion* m = NULL;
  double seconds;
  if (system("command -v espeak-ng >/dev/null 2>&1") != 0)
    return printf("espeak-ng not installed (scripts/install-deps installs it): skipped\n"), 77;
  sprintf(spoken, "%.900s/capi_spoken.wav", dir);
  sprintf(command, "espeak-ng -w '%s' 'Place blue at F two now.'", spoken);
  CHECK(system(command) == 0);
  seconds = WavSeconds(spoken);
  CHECK(seconds > 1 && seconds < 5);
  CHECK(vf_model_load_default(&model) == VF_OK);
  CHECK(vf_animate_file(model, spoken, NULL, &m) == VF_OK);
  if (m != NULL) {
    const double* p = vf_motion_points(m);
    double lo = 1e9, hi = -1e9;
    int t, k = vf_motion_point_count(m), lip = 0;
    CheckMotion(m, seconds, 68);
    while (lip < k && strcmp(vf_model_point_name(model, lip), "lip_inner_lower_mid") != 0) ++lip;
    CHECK(lip < k);
    /* Speech moves the mouth: the inner lower lip's y travels more than a pixel. */
    for (t = 0; lip < k && t < vf_motion_frames(m); ++t) {
      lo = fmin(lo, p[(t * k + lip) * 2 + 1]);
      hi = fmax(hi, p[(t * k + lip) * 2 + 1]);
    }
    CHECK(hi - lo > 1);
  }
  vf_motion_free(m);
  vf_model_free(model);
  return 0;
}

/* The log callback receives the library's messages: an AAC file with damaged packets makes the
 * decoder report the ones it skipped. Needs the ffmpeg CLI to write the file. */
static int LogCallback(const char* dir) {
  char spoken[1024], command[2200];
  vf_model* model = NULL;
  vf_motion* m = NULL;
  FILE* f;
  long off;
  if (system("command -v ffmpeg >/dev/null 2>&1") != 0)
    return printf("ffmpeg not installed (scripts/install-deps installs it): skipped\n"), 77;
  CHECK(vf_model_load_default(&model) == VF_OK);
  sprintf(spoken, "%.900s/capi_damaged.aac", dir);
  sprintf(command, "ffmpeg -v error -y -f lavfi -i sine=frequency=220:duration=1 -ar 16000 -c:a aac '%s'", spoken);
  CHECK(system(command) == 0);
  f = fopen(spoken, "r+b");
  CHECK(f != NULL);
  /* Inverted bytes every 500: FFmpeg's AAC decoder rejects those packets and goes on (other
   * damage can make it fail outright with EPERM, which the library reports as an error). */
  for (off = 2000; f != NULL && off < 6000; off += 500) {
    int c;
    fseek(f, off, SEEK_SET);
    c = fgetc(f);
    fseek(f, off, SEEK_SET);
    fputc(c ^ 0xff, f);
  }
  if (f != NULL) fclose(f);
  vf_set_log_callback(OnLog, &log_lines);
  CHECK(vf_animate_file(model, spoken, NULL, &m) == VF_OK);
  vf_set_log_callback(NULL, NULL);
  CHECK(log_lines >= 1);
  vf_motion_free(m);
  vf_model_free(model);
  return 0;
}

int main(int argc, char** argv) {
  int rc = 0;
  if (argc != 3) return fprintf(stderr, "usage: %s WORK_DIR core|spoken|log-callback\n", argv[0]), 2;
  if (strcmp(argv[2], "core") == 0) Core(argv[1]);
  else if (strcmp(argv[2], "spoken") == 0) rc = Spoken(argv[1]);
  else if (strcmp(argv[2], "log-callback") == 0) rc = LogCallback(argv[1]);
  else return fprintf(stderr, "%s: unknown case '%s'\n", argv[0], argv[2]), 2;
  if (failures > 0) return fprintf(stderr, "%d check(s) failed\n", failures), 1;
  if (rc == 0) printf("capi %s: all checks passed\n", argv[2]);
  return rc;
}
