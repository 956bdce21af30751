// The model file reader (src/model): the container (header, length, CRC-32, section headers),
// every section type's payload check and getter, and ParseModel's schema and Validate. A model
// that loads must also save and load again unchanged.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "fuzz_util.h"
#include "model_fixup.h"
#include "model/model_reader.h"
#include "model/voxface_model.h"

namespace {

// Reads every section through the getter of its type, as the model loader and tools would.
void ReadEverySection(const vox::model::ModelReader& r) {
  using vox::model::SectionType;
  for (const std::string& name : r.Names()) {
    switch (r.TypeOf(name)) {
      case SectionType::kMatrixF64: r.GetMatrix(name); break;
      case SectionType::kVectorI64: r.GetInts(name); break;
      case SectionType::kString: r.GetString(name), r.GetLines(name); break;
      case SectionType::kJson: r.GetJson(name); break;
      case SectionType::kBytes: r.GetBytes(name); break;
    }
  }
}

void Check(const std::string& bytes) {
  vox::fuzz::Run([&] { ReadEverySection(vox::model::ModelReader::Parse(bytes, "fuzz.vxf")); });
  std::string saved;
  vox::fuzz::Run([&] { saved = vox::model::SerializeModel(vox::model::ParseModel(bytes, "fuzz.vxf")); });
  if (saved.empty()) return;
  // Whatever loads must survive a save: a model that cannot be written back is a reader bug.
  vox::fuzz::Run([&] {
    try {
      if (vox::model::SerializeModel(vox::model::ParseModel(saved, "saved.vxf")) != saved) {
        std::fprintf(stderr, "fuzz: a saved model does not load back to the same bytes\n");
        std::abort();
      }
    } catch (const vox::Error& e) {
      std::fprintf(stderr, "fuzz: a saved model does not load: %s\n", vox::DescribeException(e).c_str());
      std::abort();
    }
  });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(vox::fuzz::AsText(data, size));
  Check(bytes);
  if (auto repaired = vox::fuzz::RepairedModel(bytes); repaired && *repaired != bytes) Check(*repaired);
  return 0;
}
