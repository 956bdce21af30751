// Rhubarb 1.14's exporters, byte for byte, against golden files that voxface did not write
// (tests/data/rhubarb/README.md gives each file's source; make-goldens.mjs there regenerates the
// ones from Rhubarb's analysis), on cues that do not come from the file compared: the "Hello
// there!" cues as Rhubarb's documentation lists them, and bbaf2n's as Rhubarb itself found them
// (bbaf2n-wasm.json). The XML is compared with what Boost.PropertyTree, the library Rhubarb's
// XmlExporter writes it with, makes of the same tree. Hand-written expectations follow:
//   TSV  rhubarb/src/exporters/TsvExporter.cpp — "start\tshape\n" per cue, then "end\t" plus
//        convertToTargetShapeSet(Shape::X, targetShapeSet).
//   XML  XmlExporter.cpp — ptree put/add, write_xml(..., xml_writer_settings(' ', 2)).
//   JSON JsonExporter.cpp — hand-written, `if (!isFirst) outputStream << ",\n";` between cues.
//   DAT  DatExporter.cpp — toFrameNumber = 1 + static_cast<int>(frameRate * seconds),
//        `if (frameNumber == lastFrameNumber) continue;`, `if (frameNumber == lastFrameNumber)
//        ++frameNumber;` for the end line; frame rate outside [24, 100] throws in the constructor.
//   Both XML and JSON use exporterTools.cpp dummyShapeIfEmpty (a 0-0 closed cue).
//   --machineReadable: rhubarb/src/rhubarb/sinks.cpp MachineReadableStderrSink::receive,
//        lastProgressPercent = -1 (sinks.h); escaping: tools/stringTools.cpp escapeJsonString.
#include "export/rhubarb_files.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.h"

namespace vox::exporting {
namespace {

using controls::MouthCue;
using controls::MouthShape;
using controls::TargetShapeSet;
using controls::kMouthShapeCount;

std::string Golden(const std::string& name) {
  std::ifstream in(std::string(VOX_SOURCE_DIR) + "/tests/data/rhubarb/" + name, std::ios::binary);
  EXPECT_TRUE(in) << name;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

constexpr std::string_view kShapes = "ABCDEFGHX";

MouthShape Shape(char c) { return static_cast<MouthShape>(kShapes.find(c)); }

// "Hello there!" as Rhubarb's documentation (website/docs/output-formats) lists its cues.
std::vector<MouthCue> HelloThereCues() {
  const std::pair<double, char> starts[] = {{0.00, 'X'}, {0.14, 'C'}, {0.19, 'E'}, {0.38, 'F'},
                                            {0.45, 'B'}, {0.52, 'C'}, {0.59, 'B'}, {0.73, 'X'}};
  std::vector<MouthCue> cues;
  for (std::size_t i = 0; i < std::size(starts); ++i)
    cues.push_back({starts[i].first, i + 1 < std::size(starts) ? starts[i + 1].first : 0.77, Shape(starts[i].second)});
  return cues;
}

// bbaf2n's cues as rhubarb-lip-sync-wasm returned them, on Rhubarb's timeline: whole
// centiseconds, a later cue overwriting an earlier one over its range (Timeline::set; the port
// returns a few overlapping), equal neighbours one cue, the end the clip's whole centiseconds.
std::vector<MouthCue> RhubarbsGridCues() {
  const nlohmann::json raw = nlohmann::json::parse(Golden("bbaf2n-wasm.json"))["mouthCues"];
  auto cs = [](double t) {
    const double c = t * 100;
    return static_cast<int>(std::abs(c - std::round(c)) < 1e-6 ? std::round(c) : std::floor(c));
  };
  int end = 0;
  for (const auto& c : raw) end = std::max(end, cs(c["end"].get<double>()));
  std::string at(static_cast<std::size_t>(end), 'X');
  for (const auto& c : raw)
    for (int t = cs(c["start"].get<double>()); t < std::min(end, cs(c["end"].get<double>())); ++t)
      at[static_cast<std::size_t>(t)] = c["value"].get<std::string>().at(0);
  std::vector<MouthCue> cues;
  for (int t = 0; t < end; ++t) {
    if (!cues.empty() && cues.back().shape == Shape(at[static_cast<std::size_t>(t)])) {
      cues.back().end = (t + 1) / 100.0;
    } else {
      cues.push_back({t / 100.0, (t + 1) / 100.0, Shape(at[static_cast<std::size_t>(t)])});
    }
  }
  return cues;
}

// Rhubarb's XmlExporter with Boost.PropertyTree: the same tree, written by the same library.
// `placeholder` is dummyShapeIfEmpty's cue for an empty animation (X, or A without X).
std::string BoostXml(const std::vector<MouthCue>& cues, const std::string& sound, char placeholder = 'X') {
  namespace pt = boost::property_tree;
  pt::ptree tree;
  const double duration = cues.empty() ? 0.0 : cues.back().end - cues.front().start;
  tree.put("rhubarbResult.metadata.soundFile", sound);
  tree.put("rhubarbResult.metadata.duration", fmt::format("{:.2f}", duration));
  std::vector<MouthCue> written = cues;
  if (written.empty()) written.push_back({0, 0, Shape(placeholder)});
  for (const MouthCue& c : written) {
    pt::ptree& cue = tree.add("rhubarbResult.mouthCues.mouthCue", std::string(1, kShapes[static_cast<std::size_t>(c.shape)]));
    cue.put("<xmlattr>.start", fmt::format("{:.2f}", c.start));
    cue.put("<xmlattr>.end", fmt::format("{:.2f}", c.end));
  }
  std::ostringstream out;
  pt::write_xml(out, tree, pt::xml_writer_settings<std::string>(' ', 2));
  return out.str();
}

std::string Write(const std::vector<MouthCue>& cues, std::string_view sound, RhubarbFormat format,
                  RhubarbExportOptions o = {}) {
  o.format = format;
  std::ostringstream out;
  WriteRhubarb(cues, sound, o, out);
  return out.str();
}

TEST(RhubarbFormat, HelloThereAsInRhubarbsDocumentation) {
  const std::vector<MouthCue> cues = HelloThereCues();
  const std::string sound = "C:\\Documents\\hello-there.wav";
  EXPECT_EQ(Write(cues, sound, RhubarbFormat::kTsv), Golden("hello-there.tsv"));
  EXPECT_EQ(Write(cues, sound, RhubarbFormat::kXml), Golden("hello-there.xml"));
  EXPECT_EQ(BoostXml(cues, sound), Golden("hello-there.xml"));
  EXPECT_EQ(Write(cues, sound, RhubarbFormat::kJson), Golden("hello-there.json"));
  EXPECT_EQ(Write(cues, sound, RhubarbFormat::kDat), Golden("hello-there.dat"));
  RhubarbExportOptions pb;
  pb.dat_use_preston_blair = true;
  EXPECT_EQ(Write(cues, sound, RhubarbFormat::kDat, pb), Golden("hello-there-pb.dat"));
}

TEST(RhubarbFormat, GridClipAnalysedByRhubarb) {
  const std::vector<MouthCue> cues = RhubarbsGridCues();
  ASSERT_EQ(cues.size(), 18u);
  EXPECT_DOUBLE_EQ(cues.back().end, 2.97);
  const std::string sound = "/home/anim/grid/bbaf2n.wav";
  EXPECT_EQ(Write(cues, sound, RhubarbFormat::kTsv), Golden("bbaf2n.tsv"));
  EXPECT_EQ(Write(cues, sound, RhubarbFormat::kXml), BoostXml(cues, sound));
  EXPECT_EQ(BoostXml(cues, sound), Golden("bbaf2n.xml"));
  EXPECT_EQ(Write(cues, sound, RhubarbFormat::kJson), Golden("bbaf2n.json"));
  EXPECT_EQ(Write(cues, sound, RhubarbFormat::kDat), Golden("bbaf2n-24fps.dat"));
  RhubarbExportOptions pb;
  pb.dat_frame_rate = 60;
  pb.dat_use_preston_blair = true;
  EXPECT_EQ(Write(cues, sound, RhubarbFormat::kDat, pb), Golden("bbaf2n-60fps-pb.dat"));
}

TEST(RhubarbFormat, XmlEscapesAsBoostPropertyTree) {
  const std::vector<MouthCue> cue{{0, 0.5, MouthShape::A}};
  const std::string sound = "/tmp/R&D <\"Tom's\">/a.wav";
  EXPECT_EQ(Write(cue, sound, RhubarbFormat::kXml), BoostXml(cue, sound));
  EXPECT_EQ(BoostXml(cue, sound), Golden("escaped.xml"));
  // Controls, non-ASCII and leading or trailing spaces, as Boost writes them.
  for (const std::string name : {"  a b .wav ", "caf\xc3\xa9\t\xe2\x82\xac.wav", "'quoted' & \"double\""})
    EXPECT_EQ(Write(cue, name, RhubarbFormat::kXml), BoostXml(cue, name)) << name;
}

TEST(RhubarbFormat, EmptyAnimation) {
  EXPECT_EQ(Write({}, "", RhubarbFormat::kXml), BoostXml({}, ""));
  EXPECT_EQ(BoostXml({}, ""), Golden("empty-name.xml"));
  RhubarbExportOptions no_x;
  no_x.target_shapes = TargetShapeSet("");
  EXPECT_EQ(Write({}, "   ", RhubarbFormat::kXml, no_x), BoostXml({}, "   ", 'A'));
  EXPECT_EQ(BoostXml({}, "   ", 'A'), Golden("empty-no-x.xml"));
  EXPECT_EQ(
      Write({}, "a.wav", RhubarbFormat::kJson, no_x),
      "{\n  \"metadata\": {\n    \"soundFile\": \"a.wav\",\n    \"duration\": 0.00\n  },\n"
      "  \"mouthCues\": [\n    { \"start\": 0.00, \"end\": 0.00, \"value\": \"A\" }\n  ]\n}\n");
  // TSV and DAT iterate the animation itself: only the closing line.
  EXPECT_EQ(Write({}, "a.wav", RhubarbFormat::kTsv, no_x), "0.00\tA\n");
  EXPECT_EQ(Write({}, "a.wav", RhubarbFormat::kDat), "MohoSwitch1\n1 X\n");
}

TEST(RhubarbFormat, ClosingShapeFollowsTargetSet) {
  const std::vector<MouthCue> cues{{0, 0.2, MouthShape::A}, {0.2, 0.5, MouthShape::B}};
  RhubarbExportOptions no_x;
  no_x.target_shapes = TargetShapeSet("GH");
  EXPECT_EQ(Write(cues, "a.wav", RhubarbFormat::kTsv, no_x), "0.00\tA\n0.20\tB\n0.50\tA\n");
  no_x.dat_use_preston_blair = true;
  EXPECT_EQ(Write(cues, "a.wav", RhubarbFormat::kDat, no_x), "MohoSwitch1\n1 MBP\n5 etc\n13 MBP\n");
}

TEST(RhubarbFormat, DatSkipsTakenFramesAndMovesTheEnd) {
  // At 24 fps 0.10 s and 0.11 s are both frame 1 + int(2.4) = 1 + int(2.64) = 3; the end, 0.12 s,
  // is frame 3 too, so it moves to 4.
  const std::vector<MouthCue> cues{
      {0, 0.1, MouthShape::X}, {0.1, 0.11, MouthShape::B}, {0.11, 0.12, MouthShape::C}};
  EXPECT_EQ(Write(cues, "", RhubarbFormat::kDat), "MohoSwitch1\n1 X\n3 B\n4 X\n");
}

TEST(RhubarbFormat, DatFrameRateRange) {
  RhubarbExportOptions o;
  for (const double fps : {23.9, 100.5}) {
    o.dat_frame_rate = fps;
    try {
      Write({}, "", RhubarbFormat::kDat, o);
      ADD_FAILURE() << fps;
    } catch (const Error& e) {
      EXPECT_STREQ(e.what(), "Frame rate must be between 24 and 100 fps.");
    }
  }
  o.dat_frame_rate = 100;
  EXPECT_EQ(Write({{0, 0.5, MouthShape::X}}, "", RhubarbFormat::kDat, o),
            "MohoSwitch1\n1 X\n51 X\n");
}

TEST(RhubarbFormat, TimesAreWholeCentiseconds) {
  // 1/30 s and 2/30 s round to 0.03 and 0.07 before printing, in every format alike.
  const std::vector<MouthCue> cues{{0, 1 / 30.0, MouthShape::X},
                                   {1 / 30.0, 2 / 30.0, MouthShape::D}};
  EXPECT_EQ(Write(cues, "", RhubarbFormat::kTsv), "0.00\tX\n0.03\tD\n0.07\tX\n");
}

TEST(RhubarbFormat, JsonEscapingAsRhubarb) {
  EXPECT_EQ(EscapeJsonLikeRhubarb("a\"b\\c/d"), "a\\\"b\\\\c/d");
  EXPECT_EQ(EscapeJsonLikeRhubarb("\b\f\n\r\t\x01\x1f"), "\\b\\f\\n\\r\\t\\u0001\\u001f");
  EXPECT_EQ(EscapeJsonLikeRhubarb("\x7f"), "\x7f");               // only < 0x20 and >= 0x80
  EXPECT_EQ(EscapeJsonLikeRhubarb("caf\xc3\xa9"), "caf\\u00e9");  // lowercase hex
  EXPECT_EQ(EscapeJsonLikeRhubarb("\xe2\x82\xac"), "\\u20ac");
  EXPECT_EQ(EscapeJsonLikeRhubarb("\xf0\x9f\x98\x80"), "\\ud83d\\ude00");  // UTF-16 surrogates
  for (const char* bad :
       {"\xff", "\xc0\xaf", "\xe2\x82", "\xed\xa0\x80", "\xf4\x90\x80\x80", "\x80"})
    EXPECT_THROW(EscapeJsonLikeRhubarb(bad), Error) << bad;
}

TEST(RhubarbFormat, MachineReadableEvents) {
  std::ostringstream out;
  RhubarbEventWriter events(out);
  events.Start(
      "clips/\xc3\x9cn\xc3\xaf"
      "code \"q\".wav");
  for (const double p : {0.0, 0.004, 0.0151, 0.019, 0.28, 0.29, 0.5}) events.Progress(p);
  events.Log(RhubarbLogLevel::kInfo, "Starting animation.");  // below the default Error level
  events.Log(RhubarbLogLevel::kError, "tab\there \\ back");
  events.Progress(1.0);
  events.Success();
  events.Failure("Error processing file a.wav.\n\xf0\x9f\x98\x80");
  // 0.29 * 100 is 28.999... in binary, so Rhubarb's int() sees 28 again and skips it; so do we.
  EXPECT_EQ(out.str(), Golden("events.jsonl"));

  std::ostringstream verbose;
  RhubarbEventWriter all(verbose, RhubarbLogLevel::kTrace);
  all.Log(RhubarbLogLevel::kDebug, "x");
  EXPECT_EQ(verbose.str(),
            "{ \"type\": \"log\", \"log\": { \"level\": \"Debug\", \"message\": \"x\" } }\n");
}

TEST(RhubarbFormat, NamesAndPaths) {
  EXPECT_EQ(ParseRhubarbFormat("JSON"), RhubarbFormat::kJson);
  EXPECT_EQ(ParseRhubarbFormat("dat"), RhubarbFormat::kDat);
  EXPECT_EQ(ParseRhubarbFormat("csv"), std::nullopt);
  const std::string names[] = {"MBP", "etc", "E", "AI", "O", "U", "FV", "L", "rest"};
  for (int s = 0; s < kMouthShapeCount; ++s)
    EXPECT_EQ(PrestonBlairName(static_cast<MouthShape>(s)), names[s]);
  EXPECT_EQ(RhubarbSoundFile("a b.wav"), (std::filesystem::current_path() / "a b.wav").string());
  EXPECT_EQ(RhubarbSoundFile("/x/../y.wav"), "/x/../y.wav");  // absolute() does not normalise
}

}  // namespace
}  // namespace vox::exporting
