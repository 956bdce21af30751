// The live page: the browser player the public "html" exporter writes for the server's model,
// with src/api_live/live_page.html spliced in (embedded at build time, VOX_LIVE_PAGE_FILE). The
// player's warp of the reference photo is reused as it is; the additions replace its recorded
// frames with the incoming ones (the page's first script says how).
#include "api_live/server_session.h"

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#ifndef VOX_LIVE_PAGE_FILE
#error "VOX_LIVE_PAGE_FILE must name src/api_live/live_page.html"
#endif

// The page's bytes in the library's read-only data (the assembler's .incbin), so an installed
// library serves it without a data folder. libvoxface_live may not include core/embedded_file.h
// (it is built on the public API alone), hence this one use of the same two directives.
asm(".section .rodata\n"
    ".global vox_live_page_begin\n.hidden vox_live_page_begin\n"
    ".global vox_live_page_size\n.hidden vox_live_page_size\n"
    ".balign 16\n"
    "vox_live_page_begin:\n.incbin \"" VOX_LIVE_PAGE_FILE "\"\nvox_live_page_end:\n"
    ".balign 16\n"
    "vox_live_page_size:\n.quad vox_live_page_end - vox_live_page_begin\n"
    ".previous\n");
extern "C" const char vox_live_page_begin[] __asm__("vox_live_page_begin");
extern "C" const unsigned long long vox_live_page_size __asm__("vox_live_page_size");

namespace voxface::live::detail {
namespace {

constexpr std::string_view kBodyMarker = "<!--@VOXFACE_LIVE_BODY@-->";

std::string_view Additions() { return {vox_live_page_begin, static_cast<std::size_t>(vox_live_page_size)}; }

// The player for a short motion of the model. The html format writes files only (its audio and
// photo can be large), so the page goes through a temporary file, removed whatever happens.
std::string PlayerPage(const Animator& animator) {
  // 0.2 s of silence: five frames of the model's rest, replaced by the live ones in the page.
  const std::vector<float> silence(3200, 0.0f);
  const Motion motion = animator.Animate(silence.data(), silence.size(), 16000, 1, "<live page>");
  ExportContext context;
  context.model = &animator.model();
  std::random_device random;
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     fmt::format("voxface-live-page-{:08x}{:08x}.html", random(), random());
  struct Remove {
    const std::filesystem::path& path;
    ~Remove() {
      std::error_code ec;
      std::filesystem::remove(path, ec);
    }
  } remove{path};
  Export(motion, path.string(), context, "html");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream page;
  page << in.rdbuf();
  if (!in || page.str().empty()) throw Error(path.string() + ": the player page could not be read back");
  return page.str();
}

// Inserts `text` at `at`, or says which part of the player's page is not as this file expects
// (the template is the project's own: a mismatch is a defect the tests catch, not a user error).
void InsertAt(std::string& page, std::size_t at, std::string_view text, const char* what) {
  if (at == std::string::npos) throw Error(std::string("live page: the player page has no ") + what);
  page.insert(at, text);
}

}  // namespace

std::string LivePage(const Animator& animator, const std::string& websockets) {
  std::string page = PlayerPage(animator);
  const std::string_view additions = Additions();
  const std::size_t marker = additions.find(kBodyMarker);
  if (marker == std::string_view::npos) throw Error("live page: live_page.html has no body marker");
  // The player's policy forbids every connection (default-src 'none'); the live page needs its
  // WebSocket, to its own server only.
  const std::string policy = "default-src 'none';";
  InsertAt(page, page.find(policy), fmt::format("connect-src 'self' {}; ", websockets), "default-src policy");
  // After the data block, before the player's script: the hook must be in place when it runs.
  const std::size_t data = page.find("id=\"voxface-data\">");
  const std::size_t data_end = data == std::string::npos ? data : page.find("</script>", data);
  InsertAt(page, data_end == std::string::npos ? data_end : data_end + 9, additions.substr(0, marker), "data block");
  InsertAt(page, page.rfind("</body>"), additions.substr(marker + kBodyMarker.size()), "</body>");
  return page;
}

}  // namespace voxface::live::detail
