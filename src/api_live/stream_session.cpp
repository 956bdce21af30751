// One live client at /stream (docs/live-page.md): a WebSocket whose first message is the JSON
// hello {"rate": R, "channels": C}, then binary messages of little-endian Float32 interleaved PCM,
// each optionally preceded by a tag {"chunk": n, "t": ms}; {"end": true} finishes the stream. Out
// go the stream's header line, then one line per final frame with the newest tag that had arrived
// when the frame became final, so the page can time the round trip. Everything of a session runs
// on its strand: the Stream's callback (inside Push) queues frames, one write at a time.
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <deque>
#include <optional>
#include <vector>

#include <boost/beast/websocket.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "api_live/server_session.h"

namespace voxface::live::detail {
namespace {

namespace beast = boost::beast;
namespace websocket = beast::websocket;
using CloseCode = websocket::close_code;

// Frames queued for a client that does not read them: 10 s at 25 fps, then it is closed rather
// than letting memory grow.
constexpr std::size_t kMaxQueued = 250;
// A browser's rates and channel counts, with room; anything else is a confused client.
constexpr long long kMinRate = 8000, kMaxRate = 384000, kMaxChannels = 8;

// A whole number in a JSON value (the page's sampleRate is a JS number: 48000 or 48000.0).
std::optional<long long> WholeNumber(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number()) return std::nullopt;
  const double v = it->get<double>();
  if (!std::isfinite(v) || v != std::floor(v) || std::abs(v) > 1e12) return std::nullopt;
  return static_cast<long long>(v);
}

// A WebSocket close reason holds 123 bytes: cut at a character boundary.
std::string Reason(std::string text) {
  if (text.size() > 123) {
    std::size_t n = 123;
    while (n > 0 && (static_cast<unsigned char>(text[n]) & 0xC0) == 0x80) --n;
    text.resize(n);
  }
  return text;
}

class StreamSession final : public Session, public std::enable_shared_from_this<StreamSession> {
 public:
  StreamSession(std::shared_ptr<ServerState> state, beast::tcp_stream&& stream)
      : state_(std::move(state)), ws_(std::move(stream)), strand_(ws_.get_executor()) {}
  ~StreamSession() override { state_->sessions.Remove(id_); }

  void Start(beast::http::request<beast::http::string_body>&& upgrade) {
    id_ = state_->sessions.Add(shared_from_this());
    beast::error_code ec;
    const auto peer = beast::get_lowest_layer(ws_).socket().remote_endpoint(ec);
    peer_ = ec ? "a client" : fmt::format("{}:{}", peer.address().to_string(), peer.port());
    // The WebSocket's own timeouts (handshake, and pings to an idle peer) replace the stream's.
    beast::get_lowest_layer(ws_).expires_never();
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.read_message_max(1 << 20);  // a 20 ms chunk of 8-channel 384 kHz audio is 100 KB
    upgrade_ = std::move(upgrade);  // kept until the accept is done
    ws_.async_accept(upgrade_, [self = shared_from_this()](beast::error_code e) {
      self->accepted_ = !e;
      if (!e) self->Read();
    });
  }

  // Through the strand copied at the start, so Stop's thread never touches ws_.
  void Close() override {
    boost::asio::post(strand_, [self = shared_from_this()] {
      if (self->accepted_) return self->Reject(CloseCode::going_away, "the server is stopping");
      beast::error_code ec;
      beast::get_lowest_layer(self->ws_).socket().close(ec);
    });
  }

 private:
  struct Tag {
    long long chunk = 0;
    double t = 0;
  };

  void Read() {
    ws_.async_read(buffer_, [self = shared_from_this()](beast::error_code ec, std::size_t) { self->OnRead(ec); });
  }

  // Reads go on until the connection ends, after a close too: that is how its handshake finishes.
  void OnRead(beast::error_code ec) {
    if (ec) return End(ec == websocket::error::closed ? "closed" : ec.message());
    if (!closing_) {
      const auto* data = static_cast<const char*>(buffer_.data().data());
      if (ws_.got_text()) OnText({data, buffer_.size()});
      else OnBinary(data, buffer_.size());
    }
    buffer_.consume(buffer_.size());
    Read();
  }

  void OnText(std::string_view text) {
    const nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (!stream_) return Hello(j);
    if (!j.is_object()) return Reject(CloseCode::policy_error, "a text message is not a JSON object");
    const std::optional<long long> chunk = WholeNumber(j, "chunk");
    const auto t = j.find("t");
    if (chunk && t != j.end() && t->is_number() && std::isfinite(t->get<double>()) && std::abs(t->get<double>()) < 1e15)
      pending_tag_ = Tag{*chunk, t->get<double>()};
    if (const auto end = j.find("end"); end != j.end() && *end == true) {
      // The client's audio is over: the rest of the frames, then a normal close once they are out.
      if (!Finish()) return;
      close_ = {CloseCode::normal, "end of stream"};
      closing_ = true;
      MaybeClose();
    }
  }

  void Hello(const nlohmann::json& j) {
    if (!j.is_object())
      return Reject(CloseCode::policy_error, "the first message must be the JSON hello {\"rate\": R, \"channels\": C}");
    const std::optional<long long> rate = WholeNumber(j, "rate"), channels = WholeNumber(j, "channels");
    if (!rate || *rate < kMinRate || *rate > kMaxRate)
      return Reject(CloseCode::policy_error, fmt::format("hello: rate must be whole Hz in [{}, {}]", kMinRate, kMaxRate));
    if (!channels || *channels < 1 || *channels > kMaxChannels)
      return Reject(CloseCode::policy_error, fmt::format("hello: channels must be 1 to {}", kMaxChannels));
    channels_ = static_cast<int>(*channels);
    try {
      stream_.emplace(state_->animator->Start(static_cast<int>(*rate), channels_,
                                              [this](const Frame& f) { OnFrame(f); }, state_->stream));
      Send(HeaderJson(Describe(*state_->animator, *stream_)));
    } catch (const std::exception& e) {
      return Reject(CloseCode::internal_error, e.what());
    }
    Log(LogLevel::kInfo, fmt::format("voxface live: {} streams {} Hz, {} channel(s)", peer_, *rate, channels_));
  }

  void OnBinary(const char* data, std::size_t bytes) {
    if (!stream_)
      return Reject(CloseCode::policy_error, "the first message must be the JSON hello {\"rate\": R, \"channels\": C}");
    if (finished_) return Reject(CloseCode::policy_error, "audio after {\"end\": true}");
    const std::size_t frame_bytes = 4 * static_cast<std::size_t>(channels_);
    if (bytes % frame_bytes != 0)
      return Reject(CloseCode::policy_error, fmt::format("a binary message of {} bytes is not whole {}-channel Float32 "
                                                         "frames of {} bytes", bytes, channels_, frame_bytes));
    samples_.resize(bytes / 4);
    std::memcpy(samples_.data(), data, bytes);
    if constexpr (std::endian::native == std::endian::big) {  // the wire is little-endian
      for (float& v : samples_) {
        std::uint32_t u = std::bit_cast<std::uint32_t>(v);
        u = (u >> 24) | ((u >> 8) & 0xff00u) | ((u << 8) & 0xff0000u) | (u << 24);
        v = std::bit_cast<float>(u);
      }
    }
    for (std::size_t i = 0; i < samples_.size(); ++i)
      if (!std::isfinite(samples_[i])) return Reject(CloseCode::policy_error, fmt::format("sample {} is not finite", i));
    tag_ = pending_tag_;  // the newest chunk that has arrived: it completes the frames this Push makes final
    try {
      stream_->Push(samples_.data(), samples_.size());
    } catch (const std::exception& e) {
      Reject(CloseCode::internal_error, e.what());
    }
  }

  void OnFrame(const Frame& f) {
    if (closing_ || ended_) return;
    if (queue_.size() >= kMaxQueued)
      return Reject(CloseCode::policy_error, "the client is not reading its frames");
    std::string line = FrameJson(f, Clock::Seconds());
    std::string extra = fmt::format(",\"audio_seconds\":{:.4f}", f.audio_seconds);
    if (tag_) extra += fmt::format(",\"chunk\":{},\"t\":{:.3f}", tag_->chunk, tag_->t);
    line.insert(line.size() - 1, extra);  // inside FrameJson's closing brace
    ++frames_;
    Send(std::move(line));
  }

  // Ends the stream once (the remaining frames go out unless the connection is over); false when
  // Finish failed and the client was closed.
  bool Finish() {
    if (!stream_ || finished_) return true;
    finished_ = true;
    try {
      stream_->Finish();
    } catch (const std::exception& e) {
      if (!ended_) Reject(CloseCode::internal_error, e.what());
      return false;
    }
    return true;
  }

  // The connection is over (the client left or closed, a timeout, the server stopped).
  void End(const std::string& why) {
    ended_ = true;
    queue_.clear();
    Finish();  // a client gone mid-stream: its stream ends, its frames go nowhere, errors ignored
    if (stream_) Log(LogLevel::kInfo, fmt::format("voxface live: {} left after {} frames ({})", peer_, frames_, why));
  }

  void Reject(CloseCode code, const std::string& why) {
    if (closing_ || ended_) return;
    closing_ = true;
    while (queue_.size() > (writing_ ? 1u : 0u)) queue_.pop_back();  // the one being written stays
    close_ = {code, Reason(why)};
    MaybeClose();
  }

  void MaybeClose() {
    if (!closing_ || writing_ || close_sent_ || !queue_.empty() || ended_) return;
    close_sent_ = true;
    ws_.async_close(close_, [self = shared_from_this()](beast::error_code) {});
  }

  void Send(std::string text) {
    if (close_sent_ || ended_) return;
    queue_.push_back(std::move(text));
    if (!writing_) WriteNext();
  }

  void WriteNext() {
    writing_ = true;
    ws_.text(true);
    ws_.async_write(boost::asio::buffer(queue_.front()), [self = shared_from_this()](beast::error_code ec, std::size_t) {
      self->writing_ = false;
      if (ec) return self->queue_.clear();  // the read side sees the end too, and ends the stream
      if (!self->queue_.empty()) self->queue_.pop_front();
      if (!self->queue_.empty()) return self->WriteNext();
      self->MaybeClose();
    });
  }

  std::shared_ptr<ServerState> state_;
  websocket::stream<beast::tcp_stream> ws_;
  const websocket::stream<beast::tcp_stream>::executor_type strand_;
  beast::http::request<beast::http::string_body> upgrade_;
  beast::flat_buffer buffer_;
  std::size_t id_ = 0;
  std::string peer_;
  std::optional<Stream> stream_;
  int channels_ = 1;
  std::vector<float> samples_;
  std::optional<Tag> pending_tag_, tag_;
  std::deque<std::string> queue_;
  websocket::close_reason close_;
  long long frames_ = 0;
  bool accepted_ = false, writing_ = false, closing_ = false, close_sent_ = false, finished_ = false, ended_ = false;
};

}  // namespace

void StartStreamSession(const std::shared_ptr<ServerState>& state, beast::tcp_stream&& stream,
                        beast::http::request<beast::http::string_body>&& upgrade) {
  std::make_shared<StreamSession>(state, std::move(stream))->Start(std::move(upgrade));
}

}  // namespace voxface::live::detail
