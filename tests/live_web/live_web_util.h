// Test helpers for the live server (include/voxface/live.hpp Server) and its page: plain HTTP
// GET, a WebSocket client that streams audio at /stream as the live page does, paced like a
// microphone, while it reads what comes back (live_client_util.cpp); and headless Chromium driven
// over the DevTools protocol, for a page that runs in real time (devtools_util.cpp):
// `--dump-dom` dumps at the load event and `--virtual-time-budget` does not wait for
// getUserMedia, so the test asks the running page for its state instead (Runtime.evaluate).
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace voxface::live::webtest {

struct HttpResult {
  int status = 0;  // 0: no answer (error says why)
  std::string body;
  std::string error;
};
// GET `target` from 127.0.0.1:`port`, 5 s at most.
HttpResult HttpGet(int port, const std::string& target);
// Writes `bytes` as they are (a malformed request) and returns what comes back before the server
// closes, 5 s at most.
std::string RawExchange(int port, const std::string& bytes);

struct ClientPlan {
  std::string hello = R"({"rate": 16000, "channels": 1})";  // "" sends none
  int channels = 1;
  int rate = 16000;
  std::vector<float> audio;        // interleaved
  std::size_t chunk_frames = 320;  // 20 ms at 16 kHz
  double speed = 2.0;  // chunks sent this many times faster than real time
  // After this many chunks the socket is closed without a word (a tab closed mid-stream).
  std::size_t disconnect_after = std::numeric_limits<std::size_t>::max();
  bool end = true;  // {"end": true} after the audio
  // Not 0: one binary message of this many bytes right after the hello, instead of the audio.
  std::size_t bad_binary_bytes = 0;
};

struct ClientResult {
  std::string error;  // the connection or handshake failed
  nlohmann::json header;
  std::vector<nlohmann::json> frames;
  std::size_t unparsed = 0;  // text messages that are not JSON (NaN would be one)
  std::size_t frames_before_last_chunk = 0;  // received while audio was still being sent
  std::size_t chunks_sent = 0;
  bool closed = false;  // the server closed the WebSocket (close_code, close_reason)
  int close_code = 0;
  std::string close_reason;
  std::string read_error;  // the connection ended otherwise
};

// Runs one client to its end (30 s at most).
ClientResult RunClient(int port, const ClientPlan& plan);

// 16 kHz mono: `silence` s, a vowel-like 140 Hz buzz in syllables for `voiced` s, `silence` s.
std::vector<float> SyllableSignal(double silence, double voiced, double seconds);

// Whether `chromium` is on the PATH.
bool ChromiumInstalled();

class Chromium {
 public:
  // Starts `chromium --headless=new ... ARGS URL` in a process group of its own, with its own
  // profile under `profile` and its output in `log`. Throws std::runtime_error if it cannot start.
  Chromium(const std::vector<std::string>& args, const std::string& url, const std::filesystem::path& profile,
           const std::filesystem::path& log);
  // Ends the browser and its helpers (the process group): SIGTERM, then SIGKILL after 3 s.
  ~Chromium();
  Chromium(const Chromium&) = delete;
  Chromium& operator=(const Chromium&) = delete;

  // Connects to the page whose URL starts with `url_prefix`, waiting up to `seconds`; "" when
  // connected, else what went wrong.
  std::string Connect(const std::string& url_prefix, double seconds);
  // The value of a JavaScript expression in the page, which must give a string (JSON.stringify
  // it); throws std::runtime_error on a protocol error or an exception in the page.
  std::string Evaluate(const std::string& expression);

 private:
  struct Session;
  pid_t pid_ = -1;
  std::filesystem::path profile_;
  std::unique_ptr<Session> session_;
  int next_id_ = 0;
};

}  // namespace voxface::live::webtest
