// What the live server's parts share (src/api_live/server.cpp, stream_session.cpp,
// live_page.cpp): libvoxface_live's own, not installed.
#pragma once

#include <cstddef>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>

#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>

#include "voxface/live.hpp"

namespace voxface::live::detail {

// A connection the server can end from another thread when it stops.
class Session {
 public:
  virtual ~Session() = default;
  // Ends the connection soon, from any thread (posted to the connection's strand).
  virtual void Close() = 0;
};

// The open connections, so Stop can end them: each adds itself when it starts and is removed
// when its last handler lets go of it (weak pointers: the registry keeps nothing alive).
class Sessions {
 public:
  std::size_t Add(const std::shared_ptr<Session>& s) {
    std::lock_guard lock(mutex_);
    open_[next_] = s;
    return next_++;
  }
  void Remove(std::size_t id) {
    std::lock_guard lock(mutex_);
    open_.erase(id);
  }
  std::size_t size() const {
    std::lock_guard lock(mutex_);
    return open_.size();
  }
  void CloseAll() {
    std::unordered_map<std::size_t, std::weak_ptr<Session>> open;
    {
      std::lock_guard lock(mutex_);
      open = open_;
    }
    for (auto& [id, weak] : open)  // outside the lock: Close may end a session, which removes it
      if (const auto s = weak.lock()) s->Close();
  }

 private:
  mutable std::mutex mutex_;
  std::unordered_map<std::size_t, std::weak_ptr<Session>> open_;
  std::size_t next_ = 0;
};

struct ServerState {
  const Animator* animator = nullptr;
  StreamOptions stream;  // each client's, keep_motion off
  std::string page;      // GET /
  Sessions sessions;
};

// The page GET / serves: the "html" exporter's player for `animator`'s model (its reference
// photo and warp) with the live script (live_page.html) that streams the microphone to its
// server's /stream and draws the frames that come back. `websockets` are the origins besides the
// page's own ("ws://127.0.0.1:8765 ws://localhost:8765") its policy lets it connect to. Throws
// Error when the player page cannot be made.
std::string LivePage(const Animator& animator, const std::string& websockets);

// Takes over a connection whose request asked for a WebSocket at /stream: accepts it and runs
// one client's Stream (stream_session.cpp).
void StartStreamSession(const std::shared_ptr<ServerState>& state, boost::beast::tcp_stream&& stream,
                        boost::beast::http::request<boost::beast::http::string_body>&& upgrade);

}  // namespace voxface::live::detail
