// The live server without a browser: a Beast WebSocket client streams a synthetic voice at
// /stream as the page does (a hello, then tagged 20 ms Float32 chunks at twice real time) and
// reads the header and frames back. Every frame comes once, in order, most of them while the
// audio is still arriving; clients at once get their own streams; a client that leaves, a
// malformed hello or bad audio ends only that client, and the server goes on serving.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <future>
#include <thread>

#include "live_web/live_web_util.h"
#include "voxface/live.hpp"

namespace voxface::live {
namespace {

using webtest::ClientPlan;
using webtest::ClientResult;
using webtest::RunClient;

const Animator& TheAnimator() {
  static const Animator animator(Model::Default());
  return animator;
}

ServerOptions At(int port, const std::string& address = "127.0.0.1") {
  ServerOptions o;
  o.port = port;
  o.address = address;
  return o;
}

// A server on a free port, served from its own thread until the test ends.
struct RunningServer {
  Server server{TheAnimator(), At(0)};
  std::thread thread{[this] { server.Run(); }};
  ~RunningServer() {
    server.Stop();
    thread.join();
  }
};

constexpr double kSeconds = 2.03;  // not whole frames: the last one is partial

ClientPlan Voice(double seconds = kSeconds) {
  ClientPlan plan;
  plan.audio = webtest::SyllableSignal(0.4, seconds - 0.8, seconds);
  return plan;
}

// Every frame once, in order, each with its tag; ceil(seconds x 25) of them; a normal close.
void ExpectComplete(const ClientResult& r, double seconds, const char* who) {
  SCOPED_TRACE(who);
  ASSERT_TRUE(r.error.empty()) << r.error;
  ASSERT_TRUE(r.header.is_object()) << "no header; closed " << r.close_code << " " << r.close_reason;
  EXPECT_EQ(r.header.value("voxface_live", 0), 1);
  EXPECT_EQ(r.unparsed, 0u) << "text messages that are not JSON";
  const auto expected = static_cast<std::size_t>(std::ceil(seconds * 25 - 1e-9));
  ASSERT_EQ(r.frames.size(), expected);
  long long last_chunk = 0;
  for (std::size_t i = 0; i < r.frames.size(); ++i) {
    const nlohmann::json& f = r.frames[i];
    ASSERT_EQ(f.value("frame", -1), static_cast<int>(i));
    ASSERT_EQ(f["points"].size(), r.header["points"].size());
    ASSERT_TRUE(f.contains("chunk") && f.contains("t")) << f.dump().substr(0, 200);
    EXPECT_GE(f["chunk"].get<long long>(), last_chunk) << "frame " << i;
    last_chunk = f["chunk"].get<long long>();
    // A frame is final only once the audio past it has arrived.
    EXPECT_GE(f["audio_seconds"].get<double>() + 1e-6, std::min(seconds, f["time"].get<double>())) << "frame " << i;
  }
  EXPECT_TRUE(r.closed);
  EXPECT_EQ(r.close_code, 1000) << r.close_reason;
}

TEST(LiveServer, StreamsEveryFrameOnceInOrderWhileAudioArrives) {
  SetLogLevel(LogLevel::kQuiet);
  RunningServer s;
  ASSERT_GT(s.server.port(), 0);
  const ClientResult r = RunClient(s.server.port(), Voice());
  ExpectComplete(r, kSeconds, "one client");
  const double lookahead = r.header.value("lookahead_ms", 0.0);
  EXPECT_GT(lookahead, 0);
  EXPECT_LT(lookahead, 500);
  EXPECT_EQ(r.header["blendshapes"].size(), 52u);
  // Frames come while the audio is still being sent, not all at its end: all but the last
  // look-ahead's worth (3-4 frames) and the partial chunk's.
  EXPECT_GE(r.frames_before_last_chunk + 8, r.frames.size());
  // How far behind the audio each frame became final, in frames of stream time.
  double behind = 0;
  for (const auto& f : r.frames) behind = std::max(behind, f["audio_seconds"].get<double>() - f["time"].get<double>());
  std::printf("[ live ] %zu frames, %zu before the last chunk was sent; look-ahead %.1f ms; a frame final at most %.0f ms of audio after its time\n",
              r.frames.size(), r.frames_before_last_chunk, lookahead, 1000 * behind);
}

TEST(LiveServer, TwoClientsAtOnceEachGetTheirOwnStream) {
  SetLogLevel(LogLevel::kQuiet);
  RunningServer s;
  const ClientPlan a = Voice(), b = Voice(1.5);
  auto first = std::async(std::launch::async, [&] { return RunClient(s.server.port(), a); });
  auto second = std::async(std::launch::async, [&] { return RunClient(s.server.port(), a); });
  auto third = std::async(std::launch::async, [&] { return RunClient(s.server.port(), b); });
  const ClientResult r1 = first.get(), r2 = second.get(), r3 = third.get();
  ExpectComplete(r1, kSeconds, "first");
  ExpectComplete(r2, kSeconds, "second");
  ExpectComplete(r3, 1.5, "third, shorter");
  // The same audio at the same time: the same motion, so no state is shared between streams.
  for (std::size_t i = 0; i < std::min(r1.frames.size(), r2.frames.size()); ++i)
    ASSERT_EQ(r1.frames[i]["points"], r2.frames[i]["points"]) << "frame " << i;
}

TEST(LiveServer, ClientLeavingMidStreamEndsOnlyItsStream) {
  SetLogLevel(LogLevel::kQuiet);
  RunningServer s;
  ClientPlan leaving = Voice();
  leaving.disconnect_after = 40;
  const ClientPlan staying = Voice();
  auto stays = std::async(std::launch::async, [&] { return RunClient(s.server.port(), staying); });
  auto leaves = std::async(std::launch::async, [&] { return RunClient(s.server.port(), leaving); });
  const ClientResult left = leaves.get(), stayed = stays.get();
  EXPECT_EQ(left.chunks_sent, 40u);
  EXPECT_LT(left.frames.size(), 40u);
  ExpectComplete(stayed, kSeconds, "the client that stayed");
  ExpectComplete(RunClient(s.server.port(), Voice()), kSeconds, "a client after");
}

TEST(LiveServer, MalformedHelloIsClosedWithAReason) {
  SetLogLevel(LogLevel::kQuiet);
  RunningServer s;
  for (const char* hello : {"not json", "[16000, 1]", R"({"rate": 0, "channels": 1})", R"({"rate": 16000, "channels": 0})",
                            R"({"rate": "16000", "channels": 1})", R"({"rate": 16000.5, "channels": 1})",
                            R"({"channels": 1})", R"({"rate": 1e300, "channels": 1})"}) {
    ClientPlan plan = Voice();
    plan.hello = hello;
    const ClientResult r = RunClient(s.server.port(), plan);
    EXPECT_TRUE(r.closed) << hello << ": " << r.read_error;
    EXPECT_EQ(r.close_code, 1008) << hello;
    EXPECT_FALSE(r.close_reason.empty()) << hello;
    EXPECT_TRUE(r.header.is_null()) << hello;
    std::printf("[ live ] hello %s: closed %d \"%s\"\n", hello, r.close_code, r.close_reason.c_str());
  }
  ClientPlan binary_first = Voice();
  binary_first.hello = "";
  binary_first.bad_binary_bytes = 8;
  const ClientResult r = RunClient(s.server.port(), binary_first);
  EXPECT_EQ(r.close_code, 1008) << r.close_reason;
  // The server still serves: the page, a 404, and a stream.
  const webtest::HttpResult page = webtest::HttpGet(s.server.port(), "/");
  EXPECT_EQ(page.status, 200) << page.error;
  EXPECT_NE(page.body.find("id=\"voxface-data\""), std::string::npos) << "not the player page";
  EXPECT_NE(page.body.find("/stream"), std::string::npos) << "not the live page";
  EXPECT_NE(page.body.find("connect-src 'self' ws://127.0.0.1:" + std::to_string(s.server.port())), std::string::npos);
  EXPECT_EQ(webtest::HttpGet(s.server.port(), "/?report=1").status, 200);
  EXPECT_EQ(webtest::HttpGet(s.server.port(), "/favicon.ico").status, 404);
  EXPECT_EQ(webtest::HttpGet(s.server.port(), "/stream").status, 404);  // not a WebSocket request
  const std::string garbage = webtest::RawExchange(s.server.port(), "GARBAGE\r\n\r\n");
  EXPECT_TRUE(garbage.empty() || garbage.find(" 400 ") != std::string::npos) << garbage;
  ExpectComplete(RunClient(s.server.port(), Voice()), kSeconds, "a client after the bad ones");
}

TEST(LiveServer, BadAudioIsClosedWithAReason) {
  SetLogLevel(LogLevel::kQuiet);
  RunningServer s;
  ClientPlan odd = Voice();
  odd.bad_binary_bytes = 6;  // not whole Float32 samples
  ClientPlan stereo = Voice();
  stereo.hello = R"({"rate": 16000, "channels": 2})";
  stereo.bad_binary_bytes = 12;  // three floats: not whole 2-channel frames
  for (const ClientPlan* plan : {&odd, &stereo}) {
    const ClientResult r = RunClient(s.server.port(), *plan);
    EXPECT_TRUE(r.header.is_object()) << "the hello was good";
    EXPECT_TRUE(r.closed) << r.read_error;
    EXPECT_EQ(r.close_code, 1008);
    EXPECT_NE(r.close_reason.find("bytes"), std::string::npos) << r.close_reason;
    std::printf("[ live ] %zu bytes: closed %d \"%s\"\n", plan->bad_binary_bytes, r.close_code, r.close_reason.c_str());
  }
  ExpectComplete(RunClient(s.server.port(), Voice()), kSeconds, "a client after the bad audio");
}

TEST(LiveServer, StopsWhenAskedAndClosesItsClients) {
  SetLogLevel(LogLevel::kQuiet);
  std::atomic<bool> flag = false;
  Server server(TheAnimator(), At(0));
  std::thread run([&] { server.Run([&] { return flag.load(); }); });
  ClientPlan slow = Voice();
  slow.speed = 1;  // 2 s of sending: the server stops in the middle
  auto client = std::async(std::launch::async, [&] { return RunClient(server.port(), slow); });
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  const auto asked = std::chrono::steady_clock::now();
  flag = true;
  run.join();
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - asked).count();
  const ClientResult r = client.get();
  EXPECT_LT(took, 1.5) << "Run polls `stop` every 100 ms";
  EXPECT_TRUE(r.closed) << r.read_error;
  EXPECT_EQ(r.close_code, 1001) << r.close_reason;  // going away
  EXPECT_GT(r.frames.size(), 0u);
  std::printf("[ live ] Run returned %.0f ms after stop() said so; the client had %zu frames\n", 1000 * took,
              r.frames.size());
  // The port is free again, and a second server on a taken port says so.
  Server other(TheAnimator(), At(0));
  EXPECT_THROW(Server(TheAnimator(), At(other.port())), Error);
  EXPECT_THROW(Server(TheAnimator(), At(70000)), UsageError);
  EXPECT_THROW(Server(TheAnimator(), At(0, "localhost:1")), UsageError);
}

}  // namespace
}  // namespace voxface::live
