// The export stage's registry (names, extensions, the longest one winning, the unknown-format
// error), what each built-in format records it needs, and that a format computes no controls it
// does not write: the request's controls() counts what it is asked for.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <numbers>
#include <filesystem>
#include <set>
#include <sstream>

#include "audio/memory_source.h"
#include "controls/controls.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "export/registry.h"
#include "model/voxface_model.h"
#include "runtime/animate.h"

namespace vox::exporting {
namespace {

const model::VoxfaceModel& DefaultModel() {
  static const model::VoxfaceModel m = model::LoadModel(std::string(VOX_SOURCE_DIR) + "/models/default.vxf");
  return m;
}

// Half a second of a vowel-like buzz with a pause, animated by the default model.
const runtime::Animation& ShortAnimation() {
  static const runtime::Animation a = [] {
    const runtime::Animator animator(DefaultModel(), {});
    std::vector<float> x(16000);
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double t = static_cast<double>(i) / 16000;
      x[i] = t < 0.3 || t > 0.7 ? static_cast<float>(0.3 * std::sin(2 * std::numbers::pi * 140 * t) * std::sin(2 * std::numbers::pi * 3 * t))
                                : 0.0f;
    }
    auto source = audio::OpenSamples(x.data(), x.size(), 16000, 1, "buzz", animator.open_options());
    return animator.Run(*source);
  }();
  return a;
}

// A request whose controls() records every group asked for and computes exactly those.
struct CountingRequest {
  mutable unsigned asked = 0;
  mutable controls::Controls controls;
  ExportRequest request;
  CountingRequest() {
    const runtime::Animation& a = ShortAnimation();
    request.animation = &a;
    request.model = &DefaultModel();
    request.controls = [this, &a](unsigned parts) -> const controls::Controls& {
      asked |= parts;
      controls = controls::ComputeControls(DefaultModel(), a.points, a.energy, a.frame_rate.value(), {},
                                           static_cast<double>(a.samples) / a.sample_rate, asked);
      return controls;
    };
  }
};

std::filesystem::path Scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("vox_export_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

TEST(ExportRegistry, FindsByNameOrLongestExtension) {
  EXPECT_EQ(FindFormat("JSON")->name(), "json");
  EXPECT_EQ(FindFormat("out/a.json")->name(), "json");
  EXPECT_EQ(FindFormat("out/a.Controls.JSON")->name(), "controls-json");
  EXPECT_EQ(FindFormat("a.controls.csv")->name(), "controls-csv");
  EXPECT_EQ(FindFormat("a.visemes.csv")->name(), "visemes-csv");
  EXPECT_EQ(FindFormat("a.csv")->name(), "csv");
  EXPECT_EQ(FindFormat("a.tsv")->name(), "rhubarb-tsv");
  EXPECT_EQ(FindFormat("a.xml")->name(), "rhubarb-xml");
  EXPECT_EQ(FindFormat("a.rhubarb.json")->name(), "rhubarb-json");
  EXPECT_EQ(FindFormat("a.dat")->name(), "rhubarb-dat");
  EXPECT_EQ(FindFormat("a.htm")->name(), "html");
  EXPECT_EQ(FindFormat("a.glb")->name(), "glb");
  EXPECT_EQ(FindFormat("a.3d.mp4")->name(), "mp4");
  try {
    FindFormat("speech.xyz");
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("speech.xyz: unknown output format '.xyz' (known: ", 0), 0u) << what;
    EXPECT_NE(what.find(".rhubarb.json"), std::string::npos) << what;
  }
  const std::vector<std::string> names = FormatNames();
  EXPECT_EQ(names.size(), BuiltinFormats().size()) << "a name given twice";
}

// Each format asks for the controls it writes and no more (an hour of CSV computes none).
TEST(ExportRegistry, FormatsComputeOnlyTheControlsTheyWrite) {
  const std::vector<std::pair<std::string, unsigned>> expected = {
      {"csv", 0u},
      {"json", controls::kAllControls},
      {"controls-json", controls::kAllControls},
      {"controls-csv", controls::kBlendshapes},
      {"visemes-csv", controls::kMouth},
      {"rhubarb-tsv", controls::kMouth},
      {"rhubarb-xml", controls::kMouth},
      {"rhubarb-json", controls::kMouth},
      {"rhubarb-dat", controls::kMouth},
      {"html", controls::kMouth},
      {"glb", controls::kBlendshapes},
  };
  for (const auto& [name, parts] : expected) {
    const std::shared_ptr<const Format> f = FindFormat(name);
    EXPECT_EQ(f->needs().controls, parts) << name;
    CountingRequest r;
    f->Write(r.request, Scratch("out" + f->extensions().front()));
    EXPECT_EQ(r.asked, parts) << name << " asked for groups it does not record (or none it does)";
  }
}

// A group's values are the same whichever others are computed with it.
TEST(ExportRegistry, ControlGroupsAreIndependent) {
  const runtime::Animation& a = ShortAnimation();
  const double d = static_cast<double>(a.samples) / a.sample_rate;
  const auto all = controls::ComputeControls(DefaultModel(), a.points, a.energy, 25, {}, d);
  const auto blend = controls::ComputeControls(DefaultModel(), a.points, a.energy, 25, {}, d, controls::kBlendshapes);
  const auto mouth = controls::ComputeControls(DefaultModel(), a.points, a.energy, 25, {}, d, controls::kMouth);
  EXPECT_EQ(blend.blendshapes, all.blendshapes);
  EXPECT_EQ(blend.undriven, all.undriven);
  EXPECT_EQ(blend.visemes.size(), 0);
  EXPECT_EQ(mouth.visemes, all.visemes);
  EXPECT_EQ(mouth.opening, all.opening);
  EXPECT_EQ(mouth.shapes, all.shapes);
  EXPECT_EQ(mouth.cues.size(), all.cues.size());
  EXPECT_EQ(mouth.blendshapes.size(), 0);
  EXPECT_EQ(mouth.action_unit_values.size(), 0);
}

TEST(ExportRegistry, NeedsAreRecorded) {
  EXPECT_FALSE(FindFormat("csv")->needs().model);
  EXPECT_TRUE(FindFormat("html")->needs().model);
  EXPECT_TRUE(FindFormat("html")->needs().audio);
  EXPECT_TRUE(FindFormat("glb")->needs().model);
  const Needs mp4 = FindFormat("mp4")->needs();
  EXPECT_TRUE(mp4.training && mp4.model && mp4.audio);
}

// Without libvoxface_train the name is known and the error says what to link; nothing is written.
TEST(ExportRegistry, Mp4WithoutTheTrainingLibrarySaysWhatToLink) {
  CountingRequest r;
  const auto path = Scratch("x.mp4");
  try {
    FindFormat("x.mp4")->Write(r.request, path);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("libvoxface_train"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(path));
}

// Write and Stream give the same bytes; a format without a stream says so.
TEST(ExportRegistry, StreamEqualsTheFile) {
  for (const std::string name : {"json", "csv", "controls-json", "controls-csv", "visemes-csv", "rhubarb-tsv",
                                 "rhubarb-xml", "rhubarb-json", "rhubarb-dat"}) {
    const std::shared_ptr<const Format> f = FindFormat(name);
    CountingRequest a, b;
    a.request.audio_path = b.request.audio_path = "speech.wav";
    const auto path = Scratch("stream" + f->extensions().front());
    f->Write(a.request, path);
    std::ostringstream out;
    f->Stream(b.request, out);
    EXPECT_EQ(ReadFile(path), out.str()) << name;
  }
  CountingRequest r;
  std::ostringstream out;
  EXPECT_THROW(FindFormat("glb")->Stream(r.request, out), Error);
}

TEST(VisemesCsv, OneRowPerFrameSummingToOne) {
  CountingRequest r;
  std::ostringstream out;
  FindFormat("visemes-csv")->Stream(r.request, out);
  std::istringstream lines(out.str());
  std::string header, row;
  std::getline(lines, header);
  EXPECT_EQ(header, "frame,time,sil,PP,FF,TH,DD,kk,CH,SS,nn,RR,aa,E,ih,oh,ou");
  int rows = 0;
  while (std::getline(lines, row)) {
    std::istringstream cells(row);
    std::string cell;
    std::getline(cells, cell, ',');
    EXPECT_EQ(std::stoi(cell), rows);
    std::getline(cells, cell, ',');
    double sum = 0;
    while (std::getline(cells, cell, ',')) sum += std::stod(cell);
    EXPECT_NEAR(sum, 1.0, 1e-3) << row;
    ++rows;
  }
  EXPECT_EQ(rows, ShortAnimation().frames());
  // Weights that are not frames x 15 are refused, naming the mismatch.
  CountingRequest empty;
  controls::Controls none;
  empty.request.controls = [&none](unsigned) -> const controls::Controls& { return none; };
  std::ostringstream ignored;
  EXPECT_THROW(FindFormat("visemes-csv")->Stream(empty.request, ignored), Error);
}

}  // namespace
}  // namespace vox::exporting
