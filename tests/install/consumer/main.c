/* The C consumer, built with `pkg-config --cflags --libs voxface` only: animates a WAV with the
 * embedded model and saves its motion JSON (consumer_test.sh compares it with the build tree's
 * CLI's). Usage: c-consumer IN.wav OUT.json */
#include <stdio.h>

#include <voxface/voxface.h>

int main(int argc, char** argv) {
  vf_model* model = NULL;
  vf_motion* motion = NULL;
  if (argc != 3) return fprintf(stderr, "usage: c-consumer IN.wav OUT.json\n"), 2;
  if (vf_model_load_default(&model) != VF_OK || vf_animate_file(model, argv[1], NULL, &motion) != VF_OK ||
      vf_motion_save(motion, argv[2]) != VF_OK) {
    fprintf(stderr, "c_consumer: %s\n", vf_last_error());
    vf_model_free(model);
    return 1;
  }
  printf("voxface %s (C): %d frames of %d points\n", vf_version(), vf_motion_frames(motion), vf_motion_point_count(motion));
  vf_motion_free(motion);
  vf_model_free(model);
  return 0;
}
