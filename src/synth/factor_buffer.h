// Storage for the trajectory solver's per-frame factors: T·D(D+1)/2 doubles, 1.7 GB at T = 10⁶
// and D = 20, written once in the forward sweep and read once backwards. Large buffers are
// 2 MiB-aligned and advised for transparent huge pages (Linux MADV_HUGEPAGE, where the system
// allows it on request) before they are first touched, which spares the sweeps a page walk
// every 4 KiB; contents are not initialised, since the forward sweep writes every element.
#pragma once

#include <cstddef>

namespace vox::synth {

class FactorBuffer {
 public:
  FactorBuffer() = default;
  FactorBuffer(const FactorBuffer&) = delete;
  FactorBuffer& operator=(const FactorBuffer&) = delete;
  FactorBuffer(FactorBuffer&& other) noexcept;
  FactorBuffer& operator=(FactorBuffer&& other) noexcept;
  ~FactorBuffer();

  // Makes room for n doubles; keeps the allocation when it is already large enough (so a
  // second solve of the same size allocates nothing). Contents are unspecified afterwards.
  void Resize(std::size_t n);
  double* data() { return data_; }
  const double* data() const { return data_; }
  std::size_t size() const { return size_; }

 private:
  double* data_ = nullptr;
  std::size_t size_ = 0, capacity_ = 0;
};

}  // namespace vox::synth
