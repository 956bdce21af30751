// The live page's local server (include/voxface/live.hpp, docs/live-page.md): Boost.Beast over
// one io_context, a few threads running it and a strand per connection, so one client's Push
// (the animation's work) never blocks another's reads. GET / is the page, /stream the WebSocket
// (stream_session.cpp); anything else 404. Run's own thread only waits and polls `stop`, so a
// signal flag stops the server without any handler running on it.
#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/strand.hpp>
#include <boost/beast/websocket.hpp>
#include <fmt/format.h>

#include "api_live/server_session.h"

namespace voxface::live {
namespace {

namespace net = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using tcp = net::ip::tcp;

// Plain HTTP on one connection (keep-alive), until it asks for the WebSocket.
class HttpSession final : public detail::Session, public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(std::shared_ptr<detail::ServerState> state, tcp::socket&& socket)
      : state_(std::move(state)), stream_(std::move(socket)), strand_(stream_.get_executor()) {}
  ~HttpSession() override {
    if (registered_) state_->sessions.Remove(id_);
  }

  void Start() {
    id_ = state_->sessions.Add(shared_from_this());
    registered_ = true;
    net::dispatch(strand_, [self = shared_from_this()] { self->Read(); });
  }

  // Through the strand copied at the start: Stop's thread must not touch stream_, which an
  // upgrade moves away on the strand.
  void Close() override {
    net::post(strand_, [self = shared_from_this()] {
      if (self->upgraded_) return;
      beast::error_code ec;
      self->stream_.socket().shutdown(tcp::socket::shutdown_both, ec);
      self->stream_.socket().close(ec);
    });
  }

 private:
  void Read() {
    parser_.emplace();
    parser_->body_limit(64 * 1024);  // the page takes no uploads: a large body is not ours
    stream_.expires_after(std::chrono::seconds(30));  // an idle or trickling client is let go
    http::async_read(stream_, buffer_, *parser_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      self->OnRead(ec);
    });
  }

  void OnRead(beast::error_code ec) {
    if (ec == http::error::end_of_stream) return Shut();
    if (ec) {
      // A request that does not parse gets a 400 (when the connection is still there); a timeout
      // or a reset ends the connection without one.
      if (ec.category() == http::make_error_code(http::error::bad_target).category())
        return Respond(http::status::bad_request, "text/plain; charset=utf-8", "bad request\n", false);
      return Shut();
    }
    http::request<http::string_body> request = parser_->release();
    const std::string_view target(request.target().data(), request.target().size());
    const std::string_view path = target.substr(0, target.find('?'));
    if (beast::websocket::is_upgrade(request)) {
      if (path == "/stream") {
        upgraded_ = true;  // the connection is the stream session's from here on
        return detail::StartStreamSession(state_, std::move(stream_), std::move(request));
      }
      return Respond(http::status::not_found, "text/plain; charset=utf-8", "no WebSocket here: /stream\n", false);
    }
    const bool keep = request.keep_alive();
    if (request.method() != http::verb::get)
      return Respond(http::status::method_not_allowed, "text/plain; charset=utf-8", "GET only\n", keep);
    if (path != "/") return Respond(http::status::not_found, "text/plain; charset=utf-8", "not found\n", keep);
    Respond(http::status::ok, "text/html; charset=utf-8", state_->page, keep);
  }

  void Respond(http::status status, const char* type, std::string body, bool keep_alive) {
    auto response = std::make_shared<http::response<http::string_body>>(status, 11);
    response->set(http::field::server, "voxface live");
    response->set(http::field::content_type, type);
    response->set(http::field::cache_control, "no-store");  // the page is made for this run's port
    response->keep_alive(keep_alive);
    response->body() = std::move(body);
    response->prepare_payload();
    http::async_write(stream_, *response, [self = shared_from_this(), response](beast::error_code ec, std::size_t) {
      if (ec || !response->keep_alive()) return self->Shut();
      self->Read();
    });
  }

  void Shut() {
    beast::error_code ec;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
  }

  std::shared_ptr<detail::ServerState> state_;
  beast::tcp_stream stream_;
  const beast::tcp_stream::executor_type strand_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
  std::size_t id_ = 0;
  bool registered_ = false, upgraded_ = false;
};

}  // namespace

struct Server::Impl {
  std::shared_ptr<detail::ServerState> state = std::make_shared<detail::ServerState>();
  net::io_context io;
  tcp::acceptor acceptor{io};
  int port = 0;
  std::mutex mutex;
  std::condition_variable wake;
  bool stopping = false;

  void Accept() {
    acceptor.async_accept(net::make_strand(io), [this](beast::error_code ec, tcp::socket socket) {
      if (ec == net::error::operation_aborted || !acceptor.is_open()) return;  // stopped
      if (!ec) std::make_shared<HttpSession>(state, std::move(socket))->Start();
      // Other errors (too many open files) are the moment's: keep accepting.
      Accept();
    });
  }

  // One thread's share of the handlers; a handler's exception is logged, not the server's end.
  void Work() {
    for (;;) {
      try {
        io.run();
        return;
      } catch (const std::exception& e) {
        Log(LogLevel::kInfo, fmt::format("voxface live: server: {}", e.what()));
      }
    }
  }
};

Server::Server(const Animator& animator, const ServerOptions& options) : impl_(std::make_unique<Impl>()) {
  if (options.port < 0 || options.port > 65535)
    throw UsageError(fmt::format("live server: port {} is not in [0, 65535]", options.port));
  if (animator.options().adapt)
    throw UsageError("live server: a stream cannot adapt to its voice as it goes; adapt the model first (Model::AdaptedTo)");
  beast::error_code ec;
  const net::ip::address address = net::ip::make_address(options.address, ec);
  if (ec) throw UsageError(fmt::format("live server: '{}' is not an IP address", options.address));
  const tcp::endpoint endpoint(address, static_cast<unsigned short>(options.port));
  tcp::acceptor& a = impl_->acceptor;
  // Each step only if the one before worked: ec holds the first failure.
  a.open(endpoint.protocol(), ec);
  if (!ec) a.set_option(net::socket_base::reuse_address(true), ec);
  if (!ec) a.bind(endpoint, ec);
  if (!ec) a.listen(net::socket_base::max_listen_connections, ec);
  if (!ec) impl_->port = a.local_endpoint(ec).port();
  if (ec) throw Error(fmt::format("{}:{}: cannot listen: {}", options.address, options.port, ec.message()));
  impl_->state->animator = &animator;
  impl_->state->stream = options.stream;
  impl_->state->stream.keep_motion = false;  // a live client streams for hours: memory stays flat
  // The page's WebSocket goes to the host it was loaded from; 'self' covers that in current
  // browsers, the explicit origins in older ones (and localhost for the loopback address).
  const std::string host = address.is_v6() ? fmt::format("[{}]:{}", options.address, impl_->port)
                                           : fmt::format("{}:{}", options.address, impl_->port);
  std::string websockets = "ws://" + host;
  if (address.is_loopback()) websockets += fmt::format(" ws://localhost:{}", impl_->port);
  impl_->state->page = detail::LivePage(animator, websockets);
}

Server::~Server() = default;

int Server::port() const { return impl_->port; }

void Server::Run(const std::function<bool()>& stop) {
  Impl& s = *impl_;
  {
    std::lock_guard lock(s.mutex);
    if (s.stopping) return;
  }
  s.Accept();
  auto work = net::make_work_guard(s.io);
  const unsigned n = std::clamp(std::thread::hardware_concurrency(), 2u, 4u);
  std::vector<std::thread> threads;
  for (unsigned i = 0; i < n; ++i) threads.emplace_back([&s] { s.Work(); });
  {
    std::unique_lock lock(s.mutex);
    while (!s.stopping) {
      s.wake.wait_for(lock, std::chrono::milliseconds(100));
      if (s.stopping || !stop) continue;
      lock.unlock();
      bool done = true;  // a `stop` that throws stops the server rather than leaving it unstoppable
      try {
        done = stop();
      } catch (...) {
      }
      lock.lock();
      if (done) s.stopping = true;
    }
  }
  // Stop accepting, close every connection (a stream's client gets "the server is stopping"),
  // give them 2 s to finish their handshakes, then stop whatever is left.
  net::post(s.io, [&s] {
    beast::error_code ec;
    s.acceptor.close(ec);
  });
  s.state->sessions.CloseAll();
  work.reset();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (s.state->sessions.size() > 0 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  s.io.stop();
  for (std::thread& t : threads) t.join();
}

void Server::Stop() {
  {
    std::lock_guard lock(impl_->mutex);
    impl_->stopping = true;
  }
  impl_->wake.notify_all();
}

}  // namespace voxface::live
