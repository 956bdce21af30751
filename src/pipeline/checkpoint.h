// A training job's checkpoint (`voxface train --checkpoint DIR`, issue 26): the loaded clips
// (DIR/clips.bin: tracking them is most of a job's time) and EM's state after each iteration
// (DIR/em.bin, hmm::EmState). Rank 0 writes each file atomically (a temporary renamed into
// place), so a job killed at any moment leaves the previous state whole; every rank reads rank
// 0's copy (a broadcast), so the folder need only be on rank 0's disk.
//
// Each file starts with the job's fingerprint: the software version, every recorded option and
// the inputs (path, tracks file, size and modification time). A checkpoint of another job
// (other clips, options or build) is refused with a message, never half-used.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/collective.h"
#include "hmm/baum_welch.h"
#include "pipeline/clip_data.h"
#include "pipeline/train.h"

namespace vox::pipeline {

class TrainCheckpoint final : public hmm::EmCheckpoint {
 public:
  // Creates `dir` if needed (on rank 0). Throws vox::Error naming it when it cannot be made.
  TrainCheckpoint(std::string dir, const std::vector<ClipInput>& inputs, const TrainModelOptions& options,
                  const Collective& ranks);
  // The clips saved by an earlier run of this job, or none.
  std::optional<std::vector<ClipData>> LoadClips() const;
  void SaveClips(const std::vector<ClipData>& clips) const;
  std::optional<hmm::EmState> Resume() override;
  void Save(const hmm::EmState& state) override;
  const std::string& dir() const { return dir_; }

 private:
  std::optional<std::string> Read(const std::string& name) const;  // the body after the fingerprint
  void Write(const std::string& name, const std::string& body) const;
  std::string dir_;
  std::string fingerprint_;
  const Collective& ranks_;
};

}  // namespace vox::pipeline
