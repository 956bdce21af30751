// A training-API user outside the tree: lists the training options and sets one, through the
// installed voxface::train target alone.
#include <cstdio>

#include "voxface/train.hpp"

int main() {
  voxface::TrainOptions options;
  options.Set("states", "30");
  std::printf("%zu training options, states %s\n", voxface::TrainOptions::Describe().size(),
              options.Get("states").c_str());
  try {
    options.Set("states", "many");
  } catch (const voxface::Error& e) {
    std::printf("error: %s\n", e.what());
  }
  return 0;
}
