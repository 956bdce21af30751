// live_web_util.h's test clients: Boost.Beast, each client on its own io_context, one
// read and one write chain in flight at once (what a WebSocket stream allows).
#include "live_web/live_web_util.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <thread>

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

namespace voxface::live::webtest {
namespace {

namespace net = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = net::ip::tcp;

tcp::endpoint Loopback(int port) { return {net::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)}; }

class Client {
 public:
  Client(int port, const ClientPlan& plan) : port_(port), plan_(plan), ws_(io_), pace_(io_), deadline_(io_) {}

  ClientResult Run() {
    try {
      beast::get_lowest_layer(ws_).connect(Loopback(port_));
      ws_.handshake("127.0.0.1:" + std::to_string(port_), "/stream");
      ws_.text(true);
      if (!plan_.hello.empty()) ws_.write(net::buffer(plan_.hello));
    } catch (const std::exception& e) {
      result_.error = e.what();
      return result_;
    }
    const std::size_t frames = plan_.audio.size() / static_cast<std::size_t>(plan_.channels);
    chunks_ = (frames + plan_.chunk_frames - 1) / plan_.chunk_frames;
    deadline_.expires_after(std::chrono::seconds(30));
    deadline_.async_wait([this](beast::error_code ec) {
      if (!ec) Drop();
    });
    Read();
    if (plan_.bad_binary_bytes) {
      bad_.assign(plan_.bad_binary_bytes, '\0');
      ws_.binary(true);
      ws_.async_write(net::buffer(bad_), [](beast::error_code, std::size_t) {});
    } else {
      SendNext();
    }
    io_.run();
    return result_;
  }

 private:
  void Drop() {
    beast::error_code ec;
    beast::get_lowest_layer(ws_).socket().close(ec);
  }

  void Done() {
    done_ = true;
    pace_.cancel();
    deadline_.cancel();
  }

  void Read() {
    ws_.async_read(buffer_, [this](beast::error_code ec, std::size_t) {
      if (ec) {
        if (ec == websocket::error::closed) {
          result_.closed = true;
          result_.close_code = ws_.reason().code;
          result_.close_reason.assign(ws_.reason().reason.data(), ws_.reason().reason.size());
        } else if (!dropped_) {
          result_.read_error = ec.message();
        }
        return Done();
      }
      const std::string text = beast::buffers_to_string(buffer_.data());
      buffer_.consume(buffer_.size());
      nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
      if (j.is_discarded()) {
        ++result_.unparsed;
      } else if (j.contains("voxface_live")) {
        result_.header = std::move(j);
      } else {
        result_.frames.push_back(std::move(j));
        if (result_.chunks_sent < chunks_) ++result_.frames_before_last_chunk;
      }
      Read();
    });
  }

  // One chunk every chunk_frames / rate / speed seconds: a tag, then its samples.
  void SendNext() {
    if (done_) return;
    if (result_.chunks_sent >= chunks_) {
      if (!plan_.end) return;
      tag_ = R"({"end": true})";
      ws_.text(true);
      return ws_.async_write(net::buffer(tag_), [](beast::error_code, std::size_t) {});
    }
    if (result_.chunks_sent == plan_.disconnect_after) {
      dropped_ = true;
      return Drop();
    }
    // On a fixed schedule from the first chunk, as a sound card delivers them, without drift.
    const std::chrono::duration<double> every(plan_.chunk_frames / static_cast<double>(plan_.rate) / plan_.speed);
    if (result_.chunks_sent == 0) start_ = std::chrono::steady_clock::now();
    pace_.expires_at(start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                  every * static_cast<double>(result_.chunks_sent + 1)));
    pace_.async_wait([this](beast::error_code ec) {
      if (ec || done_) return;
      const auto t = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch());
      tag_ = nlohmann::json({{"chunk", result_.chunks_sent + 1}, {"t", t.count()}}).dump();
      ws_.text(true);
      ws_.async_write(net::buffer(tag_), [this](beast::error_code ec, std::size_t) {
        if (ec) return;
        const std::size_t c = static_cast<std::size_t>(plan_.channels);
        const std::size_t begin = result_.chunks_sent * plan_.chunk_frames * c;
        const std::size_t end = std::min(plan_.audio.size(), begin + plan_.chunk_frames * c);
        ws_.binary(true);
        ws_.async_write(net::buffer(plan_.audio.data() + begin, (end - begin) * sizeof(float)),
                        [this](beast::error_code ec, std::size_t) {
                          if (ec) return;
                          ++result_.chunks_sent;
                          SendNext();
                        });
      });
    });
  }

  int port_;
  const ClientPlan& plan_;
  net::io_context io_;
  websocket::stream<beast::tcp_stream> ws_;
  net::steady_timer pace_, deadline_;
  beast::flat_buffer buffer_;
  std::string tag_, bad_;
  std::size_t chunks_ = 0;
  std::chrono::steady_clock::time_point start_;
  bool done_ = false, dropped_ = false;
  ClientResult result_;
};

}  // namespace

ClientResult RunClient(int port, const ClientPlan& plan) { return Client(port, plan).Run(); }

HttpResult HttpGet(int port, const std::string& target) {
  HttpResult r;
  try {
    net::io_context io;
    beast::tcp_stream stream(io);
    stream.expires_after(std::chrono::seconds(5));
    stream.connect(Loopback(port));
    http::request<http::empty_body> request(http::verb::get, target, 11);
    request.set(http::field::host, "127.0.0.1:" + std::to_string(port));
    http::write(stream, request);
    beast::flat_buffer buffer;
    http::response<http::string_body> response;
    http::read(stream, buffer, response);
    r.status = static_cast<int>(response.result_int());
    r.body = std::move(response.body());
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  return r;
}

std::string RawExchange(int port, const std::string& bytes) {
  std::string got;
  try {
    net::io_context io;
    tcp::socket socket(io);
    socket.connect(Loopback(port));
    net::write(socket, net::buffer(bytes));
    beast::error_code ec;
    char buf[4096];
    // The server answers and closes, or closes: read until it does (5 s guard below).
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    socket.non_blocking(true);
    while (std::chrono::steady_clock::now() < until) {
      const std::size_t n = socket.read_some(net::buffer(buf), ec);
      if (ec == net::error::would_block) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        continue;
      }
      if (ec) break;
      got.append(buf, n);
    }
  } catch (const std::exception& e) {
    got += std::string("(") + e.what() + ")";
  }
  return got;
}

std::vector<float> SyllableSignal(double silence, double voiced, double seconds) {
  const int rate = 16000;
  std::vector<float> x(static_cast<std::size_t>(std::lround(seconds * rate)), 0.0f);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double t = static_cast<double>(i) / rate - silence;
    if (t < 0 || t >= voiced) continue;
    // Syllables at 4 Hz (a raised cosine envelope) of a 140 Hz buzz whose harmonics near 700 and
    // 1,200 Hz are loudest, as an open vowel's formants make them.
    const double envelope = 0.5 - 0.5 * std::cos(2 * std::numbers::pi * 4 * t);
    double v = 0;
    for (int h = 1; h <= 20; ++h) {
      const double f = 140.0 * h;
      const double formants = 1 / (1 + std::pow((f - 700) / 150, 2)) + 0.6 / (1 + std::pow((f - 1200) / 200, 2));
      v += (0.02 + formants) * std::sin(2 * std::numbers::pi * f * t) / h;
    }
    x[i] = static_cast<float>(0.25 * envelope * v);
  }
  return x;
}

}  // namespace voxface::live::webtest
