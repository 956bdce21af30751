// VMC protocol over OSC/UDP with liblo (include/voxface/live.hpp VmcSender). One bundle per
// frame, so a receiver never applies half a frame: VMC receivers apply the values they hold when
// /VMC/Ext/Blend/Apply arrives (protocol.vmc.info; ../shared/design/peers.md §8).
#include <lo/lo.h>

#include <algorithm>
#include <charconv>
#include <set>

#include "voxface/live.hpp"

namespace voxface::live {
namespace {

// VRM 0.x's mouth presets and the viseme each follows (OVRLipSync's names).
constexpr std::pair<const char*, const char*> kVrmPresets[] = {{"A", "aa"}, {"I", "ih"}, {"U", "ou"}, {"E", "E"}, {"O", "oh"}};

}  // namespace

struct VmcSender::Impl {
  struct Target {
    std::string name;
    int index = 0;      // into the frame's blendshapes or visemes
    bool viseme = false;
  };
  lo_address address = nullptr;
  std::string text;  // the address as given, for errors
  std::vector<Target> targets;
  std::string error;
  ~Impl() {
    if (address) lo_address_free(address);
  }
};

VmcSender::VmcSender(const std::string& address, const StreamInfo& info, const VmcOptions& options)
    : impl_(std::make_unique<Impl>()) {
  impl_->text = address;
  const auto colon = address.rfind(':');
  int port = 0;
  const char* begin = address.data() + (colon == std::string::npos ? 0 : colon + 1);
  const auto [end, ec] = std::from_chars(begin, address.data() + address.size(), port);
  if (colon == std::string::npos || colon == 0 || ec != std::errc() || end != address.data() + address.size() ||
      port < 1 || port > 65535)
    throw UsageError("--osc: '" + address + "' is not HOST:PORT (e.g. 127.0.0.1:39540)");
  std::string host = address.substr(0, colon);
  if (host.size() > 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
  impl_->address = lo_address_new(host.c_str(), std::to_string(port).c_str());
  if (!impl_->address) throw UsageError("--osc: cannot use the address '" + address + "'");
  const std::set<std::string> known(info.blendshape_names.begin(), info.blendshape_names.end());
  for (const auto& [from, to] : options.rename)
    if (!known.count(from)) throw UsageError("--osc-map: '" + from + "' is not an ARKit blendshape voxface drives");
  for (std::size_t i = 0; i < info.blendshape_names.size(); ++i) {
    const auto it = options.rename.find(info.blendshape_names[i]);
    const std::string name = it == options.rename.end() ? info.blendshape_names[i] : it->second;
    if (!name.empty()) impl_->targets.push_back({name, static_cast<int>(i), false});
  }
  if (options.vrm_presets)
    for (const auto& [preset, viseme] : kVrmPresets) {
      const auto v = std::find(info.viseme_names.begin(), info.viseme_names.end(), viseme);
      if (v != info.viseme_names.end())
        impl_->targets.push_back({preset, static_cast<int>(v - info.viseme_names.begin()), true});
    }
}

VmcSender::~VmcSender() = default;

const std::string& VmcSender::last_error() const { return impl_->error; }

bool VmcSender::Send(const Frame& frame) {
  lo_bundle bundle = lo_bundle_new(LO_TT_IMMEDIATE);
  const auto add = [&](const char* path, lo_message m) { lo_bundle_add_message(bundle, path, m); };
  lo_message ok = lo_message_new();
  lo_message_add_int32(ok, 1);  // loaded
  add("/VMC/Ext/OK", ok);
  lo_message t = lo_message_new();
  lo_message_add_float(t, static_cast<float>(frame.time));
  add("/VMC/Ext/T", t);
  for (const Impl::Target& target : impl_->targets) {
    const int n = target.viseme ? frame.viseme_count : frame.blendshape_count;
    const double* v = target.viseme ? frame.visemes : frame.blendshapes;
    if (target.index >= n || !v) continue;
    lo_message m = lo_message_new();
    lo_message_add_string(m, target.name.c_str());
    lo_message_add_float(m, static_cast<float>(v[target.index]));
    add("/VMC/Ext/Blend/Val", m);
  }
  add("/VMC/Ext/Blend/Apply", lo_message_new());
  const int sent = lo_send_bundle(impl_->address, bundle);
  lo_bundle_free_recursive(bundle);
  if (sent >= 0) return true;
  impl_->error = impl_->text + ": cannot send frame " + std::to_string(frame.index) + ": " +
                 lo_address_errstr(impl_->address);
  return false;
}

}  // namespace voxface::live
