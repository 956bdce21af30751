// The 3D head's software rendering (render/head_view.h) at 640x480 on one core: the default
// model's head posed from a moving frame and rasterised, per frame (issue 13's target: >= 100
// frames/s). Also the pose alone (the deformation's matrix product) and the fit (once per file).
#include <benchmark/benchmark.h>

#include <cmath>

#include <opencv2/imgcodecs.hpp>

#include "head/head_fit.h"
#include "model/voxface_model.h"
#include "render/head_view.h"

namespace {

using namespace vox;

struct Fixture {
  model::VoxfaceModel model = model::LoadModel(VOX_SOURCE_DIR "/models/default.vxf");
  cv::Mat reference = cv::imdecode(model.reference_png, cv::IMREAD_COLOR);
  head::Head head = head::FitHead(model.face_space.point_names(), model.reference_points, reference.cols, reference.rows);
  // 50 frames of the lower lip and jaw dropping and rising.
  Eigen::MatrixXd frames;
  Fixture() {
    Eigen::RowVectorXd row(2 * model.reference_points.rows());
    for (Eigen::Index i = 0; i < model.reference_points.rows(); ++i) row.segment(2 * i, 2) = model.reference_points.row(i);
    frames = row.replicate(50, 1);
    for (int t = 0; t < 50; ++t)
      for (const int i : {6, 7, 8, 9, 10, 55, 56, 57, 58, 59, 65, 66, 67}) frames(t, 2 * i + 1) += 8.0 * std::sin(t * 0.25);
  }
};
const Fixture& Data() {
  static const Fixture f;
  return f;
}

void BM_RenderHead640x480(benchmark::State& state) {
  const Fixture& f = Data();
  render::HeadViewOptions o;
  o.width = 640;
  o.height = 480;
  render::HeadView view(f.head, f.reference, o);
  Eigen::MatrixX3d x;
  int t = 0;
  for (auto _ : state) {
    f.head.Pose(f.frames.row(t % 50), x);
    benchmark::DoNotOptimize(view.Render(x, 15.0 * std::sin(t * 0.02)).data);
    ++t;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RenderHead640x480)->Unit(benchmark::kMillisecond);

void BM_RenderHeadReferenceSize(benchmark::State& state) {
  const Fixture& f = Data();
  render::HeadView view(f.head, f.reference);
  Eigen::MatrixX3d x;
  int t = 0;
  for (auto _ : state) {
    f.head.Pose(f.frames.row(t % 50), x);
    benchmark::DoNotOptimize(view.Render(x, 0).data);
    ++t;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RenderHeadReferenceSize)->Unit(benchmark::kMillisecond);

void BM_HeadPose(benchmark::State& state) {
  const Fixture& f = Data();
  Eigen::MatrixX3d x;
  int t = 0;
  for (auto _ : state) {
    f.head.Pose(f.frames.row(t++ % 50), x);
    benchmark::DoNotOptimize(x.data());
  }
}
BENCHMARK(BM_HeadPose)->Unit(benchmark::kMicrosecond);

void BM_FitHead(benchmark::State& state) {
  const Fixture& f = Data();
  for (auto _ : state)
    benchmark::DoNotOptimize(
        head::FitHead(f.model.face_space.point_names(), f.model.reference_points, f.reference.cols, f.reference.rows));
}
BENCHMARK(BM_FitHead)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
