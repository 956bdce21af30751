// live_web_util.h's Chromium: chromium started with --remote-debugging-port=0 writes the port
// it chose to DevToolsActivePort in its profile; /json/list names each page's WebSocket, where
// Runtime.evaluate runs an expression. Replies are read with a deadline (io_context::run_for), so
// a browser that hangs fails the test instead of hanging it.
#include "live_web/live_web_util.h"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <fcntl.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <fstream>
#include <stdexcept>
#include <thread>

#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <nlohmann/json.hpp>

extern char** environ;

namespace voxface::live::webtest {

namespace net = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = net::ip::tcp;

bool ChromiumInstalled() { return std::system("command -v chromium > /dev/null 2>&1") == 0; }

struct Chromium::Session {
  net::io_context io;
  websocket::stream<beast::tcp_stream> ws{io};
};

Chromium::Chromium(const std::vector<std::string>& args, const std::string& url, const std::filesystem::path& profile,
                   const std::filesystem::path& log)
    : profile_(profile) {
  std::filesystem::remove_all(profile);
  std::filesystem::create_directories(profile);
  std::vector<std::string> argv = {"chromium", "--headless=new", "--no-sandbox", "--disable-gpu", "--no-first-run",
                                   "--disable-background-networking", "--disable-component-update", "--disable-sync",
                                   "--remote-debugging-port=0", "--user-data-dir=" + profile.string()};
  argv.insert(argv.end(), args.begin(), args.end());
  argv.push_back(url);
  std::vector<char*> c;
  for (std::string& a : argv) c.push_back(a.data());
  c.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&files, 1, 2);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attr, 0);  // its own group: the destructor ends its helpers too
  const int rc = posix_spawnp(&pid_, "chromium", &files, &attr, c.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) throw std::runtime_error("cannot start chromium: " + std::string(std::strerror(rc)));
}

Chromium::~Chromium() {
  session_.reset();
  if (pid_ <= 0) return;
  kill(-pid_, SIGTERM);
  // Waited for without reaping (WNOWAIT): until it is reaped the browser's id names its group
  // alone, so the SIGKILL below reaches only helpers it left behind, never a reused id.
  for (int i = 0; i < 300; ++i) {
    siginfo_t info{};
    if (waitid(P_PID, static_cast<id_t>(pid_), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == pid_) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  kill(-pid_, SIGKILL);
  waitpid(pid_, nullptr, 0);
}

std::string Chromium::Connect(const std::string& url_prefix, double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  std::string why = "no DevToolsActivePort in " + profile_.string();
  for (; std::chrono::steady_clock::now() < until; std::this_thread::sleep_for(std::chrono::milliseconds(100))) {
    std::ifstream active(profile_ / "DevToolsActivePort");
    int port = 0;
    if (!(active >> port) || port <= 0) continue;
    try {
      net::io_context io;
      beast::tcp_stream stream(io);
      stream.expires_after(std::chrono::seconds(5));
      stream.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)));
      http::request<http::empty_body> request(http::verb::get, "/json/list", 11);
      request.set(http::field::host, "127.0.0.1:" + std::to_string(port));
      http::write(stream, request);
      beast::flat_buffer buffer;
      http::response<http::string_body> response;
      http::read(stream, buffer, response);
      why = "no page at " + url_prefix + " in " + response.body();
      for (const nlohmann::json& target : nlohmann::json::parse(response.body())) {
        if (target.value("type", "") != "page" || target.value("url", "").rfind(url_prefix, 0) != 0) continue;
        const std::string ws = target.value("webSocketDebuggerUrl", "");
        const std::size_t path = ws.find('/', std::string("ws://").size());
        if (path == std::string::npos) continue;
        auto s = std::make_unique<Session>();
        beast::get_lowest_layer(s->ws).connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)));
        s->ws.handshake("127.0.0.1:" + std::to_string(port), ws.substr(path));
        s->ws.read_message_max(64 << 20);
        session_ = std::move(s);
        return "";
      }
    } catch (const std::exception& e) {
      why = e.what();
    }
  }
  return why;
}

std::string Chromium::Evaluate(const std::string& expression) {
  if (!session_) throw std::runtime_error("not connected to the page");
  Session& s = *session_;
  const int id = ++next_id_;
  const std::string call = nlohmann::json{
      {"id", id}, {"method", "Runtime.evaluate"}, {"params", {{"expression", expression}, {"returnByValue", true}}}}.dump();
  s.ws.text(true);
  s.ws.write(net::buffer(call));
  // Events the page sends are skipped: no domain is enabled, so there are few.
  beast::flat_buffer buffer;
  nlohmann::json reply;
  bool got = false;
  std::function<void()> read = [&] {
    s.ws.async_read(buffer, [&](beast::error_code ec, std::size_t) {
      if (ec) return;
      nlohmann::json j = nlohmann::json::parse(beast::buffers_to_string(buffer.data()), nullptr, false);
      buffer.consume(buffer.size());
      if (j.is_object() && j.value("id", -1) == id) {
        reply = std::move(j);
        got = true;
        return;
      }
      read();
    });
  };
  read();
  s.io.restart();
  s.io.run_for(std::chrono::seconds(10));
  if (!got) {
    session_.reset();  // an abandoned read leaves the stream unusable
    throw std::runtime_error("no reply from the page to Runtime.evaluate within 10 s");
  }
  if (reply.contains("error")) throw std::runtime_error("DevTools: " + reply["error"].dump());
  const nlohmann::json& result = reply["result"];
  if (result.contains("exceptionDetails")) throw std::runtime_error("the page threw: " + result["exceptionDetails"].dump());
  const nlohmann::json& value = result["result"];
  return value.value("type", "") == "string" ? value["value"].get<std::string>() : value.dump();
}

}  // namespace voxface::live::webtest
