// Animates half a second of a tone with the installed library's embedded model and prints the
// frame count: proof that find_package(voxface) gives a working voxface::voxface.
#include <cmath>
#include <cstdio>
#include <vector>

#include <voxface/voxface.hpp>

int main() {
  std::vector<float> audio(8000);
  for (std::size_t i = 0; i < audio.size(); ++i) audio[i] = 0.3f * std::sin(0.0864f * static_cast<float>(i));
  try {
    const voxface::Animator animator(voxface::Model::Default());
    const voxface::Motion motion = animator.Animate(audio.data(), audio.size(), 16000);
    std::printf("voxface %s: %d frames of %d points\n", voxface::Version().c_str(), motion.frames(),
                motion.point_count());
    return motion.frames() > 0 ? 0 : 1;
  } catch (const voxface::Error& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 1;
  }
}
