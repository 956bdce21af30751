/* The C consumer, built with `pkg-config --cflags --libs voxface` only. */
#include <math.h>
#include <stdio.h>

#include <voxface/voxface.h>

int main(void) {
  static float audio[8000];
  vf_model* model = NULL;
  vf_motion* motion = NULL;
  int i;
  for (i = 0; i < 8000; ++i) audio[i] = (float)(0.3 * sin(0.0864 * i));
  if (vf_model_load_default(&model) != VF_OK || vf_animate_samples(model, audio, 8000, 16000, 1, NULL, &motion) != VF_OK) {
    fprintf(stderr, "c_consumer: %s\n", vf_last_error());
    return 1;
  }
  printf("voxface %s (C): %d frames of %d points\n", vf_version(), vf_motion_frames(motion), vf_motion_point_count(motion));
  vf_motion_free(motion);
  vf_model_free(model);
  return 0;
}
