// Format::Open's default and BlockFormat (format.h): a format written block by block writes the
// whole motion as its one block.
#include <ostream>

#include "core/atomic_file.h"
#include "export/format.h"

namespace vox::exporting {

std::unique_ptr<FrameWriter> Format::Open(const ExportRequest&, std::int64_t, std::ostream&) const { return nullptr; }
FrameWriter::~FrameWriter() = default;
bool Format::blockwise() const { return false; }
bool BlockFormat::blockwise() const { return true; }

void BlockFormat::Write(const ExportRequest& request, const std::filesystem::path& path) const {
  AtomicFile file(path);
  Stream(request, file.stream());
  file.Commit();
}

void BlockFormat::Stream(const ExportRequest& request, std::ostream& out) const {
  const std::unique_ptr<FrameWriter> writer = Open(request, request.animation->frames(), out);
  writer->Block(request, 0);
  writer->Finish(request);
}

}  // namespace vox::exporting
