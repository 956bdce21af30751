// voxface::Motion over the runtime's Animation (points T x 2P, coefficients T x K).
#include <utility>

#include "api/internal.h"
#include "export/block_export.h"

namespace voxface {
namespace {

void CheckFrame(const vox::runtime::Animation& a, int t) {
  if (t < 0 || t >= a.frames()) throw Error("motion: frame " + std::to_string(t) + " is outside 0.." +
                                            std::to_string(a.frames() - 1));
}

void CheckIndex(const char* what, int i, int count) {
  if (i < 0 || i >= count) throw Error("motion: " + std::string(what) + " " + std::to_string(i) + " is out of range");
}

// An Eigen (column-major) matrix as the row-major array the API hands out.
std::vector<double> RowMajor(const Eigen::MatrixXd& m) {
  std::vector<double> out(static_cast<std::size_t>(m.size()));
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(out.data(), m.rows(), m.cols()) = m;
  return out;
}

// Every control, as the accessors hand them out (computed on the first call).
const vox::controls::Controls& AllControls(const Motion& m) { return m.impl().Controls(vox::controls::kAllControls); }

}  // namespace

Motion::Motion() : impl_(std::make_unique<Impl>()) {}
Motion::Motion(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Motion::~Motion() = default;
Motion::Motion(const Motion& other) : impl_(std::make_unique<Impl>(*other.impl_)) {}
Motion::Motion(Motion&& other) noexcept : impl_(std::exchange(other.impl_, std::make_unique<Impl>())) {}
Motion& Motion::operator=(const Motion& other) {
  if (this != &other) *impl_ = *other.impl_;
  return *this;
}
Motion& Motion::operator=(Motion&& other) noexcept {
  std::swap(impl_, other.impl_);
  return *this;
}

int Motion::frames() const { return impl_->animation.frames(); }
FrameRate Motion::fps() const { return {impl_->animation.frame_rate.num, impl_->animation.frame_rate.den}; }
double Motion::time(int frame) const { return impl_->animation.time(frame); }
const std::vector<std::string>& Motion::point_names() const { return impl_->animation.point_names; }
int Motion::point_count() const { return static_cast<int>(impl_->animation.point_names.size()); }

double Motion::x(int frame, int point) const {
  CheckFrame(impl_->animation, frame);
  CheckIndex("point", point, point_count());
  return impl_->animation.points(frame, 2 * point);
}

double Motion::y(int frame, int point) const {
  CheckFrame(impl_->animation, frame);
  CheckIndex("point", point, point_count());
  return impl_->animation.points(frame, 2 * point + 1);
}

std::vector<double> Motion::points() const { return RowMajor(impl_->animation.points); }

int Motion::state(int frame) const {
  CheckFrame(impl_->animation, frame);
  return impl_->animation.states[static_cast<std::size_t>(frame)];
}
const std::vector<int>& Motion::states() const { return impl_->animation.states; }

double Motion::confidence(int frame) const {
  CheckFrame(impl_->animation, frame);
  return impl_->animation.confidence(frame);
}
std::vector<double> Motion::confidences() const {
  const Eigen::VectorXd& c = impl_->animation.confidence;
  return std::vector<double>(c.data(), c.data() + c.size());
}

int Motion::components() const { return static_cast<int>(impl_->animation.coefficients.cols()); }
double Motion::coefficient(int frame, int component) const {
  CheckFrame(impl_->animation, frame);
  CheckIndex("component", component, components());
  return impl_->animation.coefficients(frame, component);
}
std::vector<double> Motion::coefficients() const { return RowMajor(impl_->animation.coefficients); }

int64_t Motion::samples() const { return impl_->animation.samples; }
int Motion::sample_rate() const { return impl_->animation.sample_rate; }

const std::vector<std::string>& Motion::blendshape_names() const { return vox::controls::ArkitNames(); }
std::vector<double> Motion::blendshapes() const { return RowMajor(AllControls(*this).blendshapes); }
const std::vector<std::string>& Motion::undriven_blendshapes() const { return AllControls(*this).undriven; }
const std::vector<std::string>& Motion::viseme_names() const { return vox::controls::VisemeNames(); }
std::vector<double> Motion::visemes() const { return RowMajor(AllControls(*this).visemes); }
const std::vector<std::string>& Motion::action_unit_names() const { return AllControls(*this).action_units; }
std::vector<double> Motion::action_units() const { return RowMajor(AllControls(*this).action_unit_values); }
std::vector<double> Motion::mouth_opening() const {
  const Eigen::VectorXd& v = AllControls(*this).opening;
  return {v.data(), v.data() + v.size()};
}
std::vector<double> Motion::voicing() const {
  const Eigen::VectorXd& v = AllControls(*this).voiced;
  return {v.data(), v.data() + v.size()};
}
std::string Motion::mouth_shapes() const {
  std::string out;
  for (vox::controls::MouthShape s : AllControls(*this).shapes) out += vox::controls::MouthShapeLetter(s);
  return out;
}
std::vector<Motion::MouthCue> Motion::mouth_cues() const {
  std::vector<MouthCue> out;
  for (const vox::controls::MouthCue& c : AllControls(*this).cues)
    out.push_back({c.start, c.end, vox::controls::MouthShapeLetter(c.shape)});
  return out;
}

Motion::Impl::Impl(const Impl& other) : animation(other.animation), model(other.model) {
  const std::lock_guard lock(other.mutex_);
  controls_ = other.controls_;
  computed_ = other.computed_;
}

Motion::Impl& Motion::Impl::operator=(const Impl& other) {
  if (this == &other) return *this;
  Impl copy(other);
  const std::lock_guard lock(mutex_);
  animation = std::move(copy.animation);
  model = std::move(copy.model);
  controls_ = std::move(copy.controls_);
  computed_ = copy.computed_;
  return *this;
}

const vox::controls::Controls& Motion::Impl::Controls(unsigned parts) const {
  const std::lock_guard lock(mutex_);
  const unsigned missing = parts & ~computed_;
  if (missing == 0 || !model) return controls_;
  // From the points and the audio's energy, as the block-by-block writers (export/block_export.h).
  vox::controls::Controls c = vox::controls::ComputeControls(
      model->impl().model, animation.points, vox::exporting::MotionVoice(animation), animation.frame_rate.value(),
      vox::exporting::MotionControlOptions(animation), vox::exporting::MotionDuration(animation), missing);
  if ((missing & vox::controls::kBlendshapes) != 0) {
    controls_.blendshapes = std::move(c.blendshapes);
    controls_.undriven = std::move(c.undriven);
  }
  if ((missing & vox::controls::kMouth) != 0) {
    controls_.visemes = std::move(c.visemes);
    controls_.opening = std::move(c.opening);
    controls_.voiced = std::move(c.voiced);
    controls_.shapes = std::move(c.shapes);
    controls_.cues = std::move(c.cues);
  }
  if ((missing & vox::controls::kActionUnits) != 0) {
    controls_.action_units = std::move(c.action_units);
    controls_.action_unit_values = std::move(c.action_unit_values);
  }
  computed_ |= missing;
  return controls_;
}

Motion detail::WrapMotion(vox::runtime::Animation animation, const Model& model) {
  return Motion(std::make_unique<Motion::Impl>(std::move(animation), model));
}

}  // namespace voxface
