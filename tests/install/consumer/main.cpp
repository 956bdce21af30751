// Animates a WAV with the installed library's embedded model and writes its motion JSON: proof
// that find_package(voxface) gives a working voxface::voxface (consumer_test.sh compares the file
// with the build tree's CLI's, byte for byte). Usage: consumer IN.wav OUT.json
#include <cstdio>

#include <voxface/voxface.hpp>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: consumer IN.wav OUT.json\n");
    return 2;
  }
  try {
    const voxface::Animator animator(voxface::Model::Default());
    const voxface::Motion motion = animator.AnimateFile(argv[1]);
    voxface::Export(motion, argv[2]);
    std::printf("voxface %s: %d frames of %d points\n", voxface::Version().c_str(), motion.frames(),
                motion.point_count());
    return 0;
  } catch (const voxface::Error& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 1;
  }
}
