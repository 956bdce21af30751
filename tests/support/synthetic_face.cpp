// Synthetic face and known warps for ground-truth tracking checks.
#include "support/synthetic_face.h"

#include <cmath>
#include <numbers>
#include <random>

#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace vox::track {

namespace {

// Smoothed Gaussian noise in [-amp, amp]-ish: the skin texture that lets every patch lock.
cv::Mat Texture(cv::Size size, double amp, double blur, std::mt19937_64& rng) {
  cv::Mat n(size, CV_32F);
  std::normal_distribution<float> g(0.f, 1.f);
  for (int y = 0; y < size.height; ++y)
    for (int x = 0; x < size.width; ++x) n.at<float>(y, x) = g(rng);
  cv::GaussianBlur(n, n, cv::Size(0, 0), blur);
  cv::Scalar mean, sd;
  cv::meanStdDev(n, mean, sd);
  return n * (amp / sd[0]);
}

cv::Point Px(cv::Point2d p) { return {static_cast<int>(std::lround(p.x * 16)), static_cast<int>(std::lround(p.y * 16))}; }

}  // namespace

SyntheticFace DrawSyntheticFace(cv::Size size, const cv::Rect2d& box, uint64_t seed) {
  const FaceTemplate& face = DefaultFaceTemplate();
  std::mt19937_64 rng(seed);
  SyntheticFace out;
  out.box = box;
  out.points = face.Place(box);
  auto pt = [&](const char* name) { return out.points[face.Find(name)]; };
  const int shift = 4, aa = cv::LINE_AA;  // sub-pixel drawing: 4 fractional bits
  cv::Mat img(size, CV_8UC3, cv::Scalar(70, 80, 90));
  cv::Mat mask(size, CV_8UC1, cv::Scalar(0));
  const cv::Point2d c(box.x + 0.5 * box.width, box.y + 0.55 * box.height);
  const cv::Size axes(static_cast<int>(0.40 * box.width * 16), static_cast<int>(0.42 * box.height * 16));
  cv::ellipse(img, Px(c), axes, 0, 0, 360, cv::Scalar(120, 150, 200), cv::FILLED, aa, shift);
  cv::ellipse(mask, Px(c), axes, 0, 0, 360, cv::Scalar(255), cv::FILLED, aa, shift);
  const int thick = std::max(2, static_cast<int>(box.height * 0.025));
  // Brows: a dark band through the three brow points of each side.
  for (const char* side : {"l", "r"}) {
    std::vector<cv::Point> brow;
    for (const char* part : {"outer", "mid", "inner"})
      brow.push_back(Px(pt(fmt::format("brow_{}_{}", side, part).c_str())));
    cv::polylines(img, brow, false, cv::Scalar(40, 45, 55), thick, aa, shift);
    // Eyes: white almond from outer to inner corner, dark iris between.
    const cv::Point2d o = pt(fmt::format("eye_{}_outer", side).c_str());
    const cv::Point2d i = pt(fmt::format("eye_{}_inner", side).c_str());
    const cv::Point2d m = 0.5 * (o + i);
    const cv::Size ea(static_cast<int>(0.5 * std::abs(i.x - o.x) * 16), static_cast<int>(0.035 * box.height * 16));
    cv::ellipse(img, Px(m), ea, 0, 0, 360, cv::Scalar(50, 60, 70), thick / 2 + 1, aa, shift);
    cv::ellipse(img, Px(m), ea, 0, 0, 360, cv::Scalar(225, 230, 235), cv::FILLED, aa, shift);
    cv::circle(img, Px(m), ea.height, cv::Scalar(30, 35, 45), cv::FILLED, aa, shift);
  }
  // Nose: a shaded tip with a highlight, and two dark nostrils.
  cv::circle(img, Px(pt("nose_tip")), static_cast<int>(0.03 * box.width * 16), cv::Scalar(150, 180, 230), cv::FILLED, aa, shift);
  for (const char* n : {"nostril_l", "nostril_r"})
    cv::ellipse(img, Px(pt(n)), cv::Size(static_cast<int>(0.022 * box.width * 16), static_cast<int>(0.014 * box.height * 16)),
                0, 0, 360, cv::Scalar(35, 40, 60), cv::FILLED, aa, shift);
  // Lips: a reddish ring through the lip points, a dark line between the mouth corners.
  std::vector<cv::Point> lips;
  for (const char* n : {"mouth_l", "lip_upper_l", "lip_upper_mid", "lip_upper_r", "mouth_r",
                        "lip_lower_r", "lip_lower_mid", "lip_lower_l"})
    lips.push_back(Px(pt(n)));
  cv::fillPoly(img, std::vector<std::vector<cv::Point>>{lips}, cv::Scalar(90, 90, 170), aa, shift);
  cv::line(img, Px(pt("mouth_l")), Px(pt("mouth_r")), cv::Scalar(30, 30, 60), thick, aa, shift);
  // Texture everywhere (finer on the face), so cheeks, jaw and chin have something to lock on.
  cv::Mat skin = Texture(size, 14, 1.2, rng), back = Texture(size, 18, 2.0, rng);
  std::vector<cv::Mat> ch;
  cv::split(img, ch);
  for (cv::Mat& channel : ch) {
    cv::Mat f;
    channel.convertTo(f, CV_32F);
    cv::Mat m;
    mask.convertTo(m, CV_32F, 1.0 / 255);
    f += skin.mul(m) + back.mul(1 - m);
    f.convertTo(channel, CV_8U);
  }
  cv::merge(ch, out.bgr);
  return out;
}

MouthField MouthFieldFor(const FaceTemplate& face, const std::vector<cv::Point2d>& p) {
  const cv::Point2d l = p[face.Find("mouth_l")], r = p[face.Find("mouth_r")];
  MouthField f;
  f.lip_line_y = 0.5 * (l.y + r.y);
  f.centre_x = 0.5 * (l.x + r.x);
  f.sigma_x = std::max(2.0, 0.9 * std::abs(r.x - l.x));
  return f;
}

namespace {

double Drop(const MouthField& f, double open, double x, double y) {
  const double gx = std::exp(-0.5 * std::pow((x - f.centre_x) / f.sigma_x, 2));
  return open * gx * 0.5 * (1 + std::tanh((y - f.lip_line_y) / f.edge));
}

}  // namespace

cv::Point2d WarpPoint(const FaceWarp& w, const MouthField& f, cv::Point2d p) {
  return w.head.Apply({p.x, p.y + Drop(f, w.mouth_open, p.x, p.y)});
}

cv::Mat WarpImage(const cv::Mat& src, const FaceWarp& w, const MouthField& f) {
  cv::Mat mx(src.size(), CV_32F), my(src.size(), CV_32F);
  for (int y = 0; y < src.rows; ++y)
    for (int x = 0; x < src.cols; ++x) {
      const cv::Point2d q = w.head.ApplyInverse(cv::Point2d(x, y));
      // Solve v + Drop(v) = q.y for the source row v (monotone in v: Newton converges).
      double v = q.y;
      if (w.mouth_open != 0)
        for (int it = 0; it < 6; ++it) {
          const double d = Drop(f, w.mouth_open, q.x, v);
          const double t = std::tanh((v - f.lip_line_y) / f.edge);
          const double dd = w.mouth_open * std::exp(-0.5 * std::pow((q.x - f.centre_x) / f.sigma_x, 2)) *
                            0.5 * (1 - t * t) / f.edge;
          v -= (v + d - q.y) / (1 + dd);
        }
      mx.at<float>(y, x) = static_cast<float>(q.x);
      my.at<float>(y, x) = static_cast<float>(v);
    }
  cv::Mat dst;
  cv::remap(src, dst, mx, my, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  return dst;
}

KnownMotion MakeKnownMotion(const cv::Mat& bgr, const std::vector<cv::Point2d>& points,
                            const FaceTemplate& face, int frames, double noise_sd, uint64_t seed) {
  VOX_ASSERT(frames >= 1 && static_cast<int>(points.size()) == face.size());
  const MouthField field = MouthFieldFor(face, points);
  cv::Point2d c(0, 0);
  for (const cv::Point2d& p : points) c += p;
  c /= static_cast<double>(points.size());
  VOX_ASSERT(bgr.type() == CV_8UC3);
  // Per-channel s.d. giving noise_sd in gray: 1 / sqrt(0.299² + 0.587² + 0.114²) = 1.496.
  const double channel_sd = noise_sd / std::sqrt(0.299 * 0.299 + 0.587 * 0.587 + 0.114 * 0.114);
  std::mt19937_64 rng(seed);
  KnownMotion km;
  constexpr double kTwoPi = 2 * std::numbers::pi;
  for (int t = 0; t < frames; ++t) {
    // Smooth, incommensurate periods; all start at the identity so frame 0 is the original.
    FaceWarp w;
    w.head.scale = 1 + 0.06 * std::sin(kTwoPi * t / 70);
    w.head.angle = 5 * std::numbers::pi / 180 * std::sin(kTwoPi * t / 60);
    const cv::Point2d rc = w.head.ApplyLinear(c);
    w.head.tx = c.x - rc.x + 8 * std::sin(kTwoPi * t / 50);
    w.head.ty = c.y - rc.y + 5 * std::sin(kTwoPi * t / 40);
    w.mouth_open = 3.5 * 0.5 * (1 - std::cos(kTwoPi * t / 25));
    cv::Mat f = WarpImage(bgr, w, field);
    cv::Mat noise(f.size(), CV_32FC3);
    std::normal_distribution<float> g(0.f, static_cast<float>(channel_sd));
    for (int y = 0; y < noise.rows; ++y)
      for (int x = 0; x < noise.cols; ++x)
        for (int c = 0; c < 3; ++c) noise.at<cv::Vec3f>(y, x)[c] = g(rng);
    cv::Mat ff, gray;
    f.convertTo(ff, CV_32FC3);
    ff += noise;
    ff.convertTo(f, CV_8UC3);
    cv::cvtColor(f, gray, cv::COLOR_BGR2GRAY);
    std::vector<cv::Point2d> truth;
    for (const cv::Point2d& p : points) truth.push_back(WarpPoint(w, field, p));
    km.bgr.push_back(f);
    km.gray.push_back(gray);
    km.truth.push_back(std::move(truth));
    km.warps.push_back(w);
  }
  return km;
}

}  // namespace vox::track
