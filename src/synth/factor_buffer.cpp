#include "synth/factor_buffer.h"

#include <cstdlib>
#include <new>
#include <utility>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace vox::synth {
namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;

}  // namespace

FactorBuffer::FactorBuffer(FactorBuffer&& other) noexcept
    : data_(std::exchange(other.data_, nullptr)),
      size_(std::exchange(other.size_, 0)),
      capacity_(std::exchange(other.capacity_, 0)) {}

FactorBuffer& FactorBuffer::operator=(FactorBuffer&& other) noexcept {
  if (this != &other) {
    std::free(data_);
    data_ = std::exchange(other.data_, nullptr);
    size_ = std::exchange(other.size_, 0);
    capacity_ = std::exchange(other.capacity_, 0);
  }
  return *this;
}

FactorBuffer::~FactorBuffer() { std::free(data_); }

void FactorBuffer::Resize(std::size_t n) {
  size_ = n;
  if (n <= capacity_) return;
  std::free(data_);
  data_ = nullptr;
  capacity_ = 0;
  const std::size_t bytes = n * sizeof(double);
  const bool huge = bytes >= 2 * kHugePage;
  // Round up to whole huge pages so the advice covers the tail too.
  const std::size_t alloc = huge ? (bytes + kHugePage - 1) / kHugePage * kHugePage : bytes;
  void* p = nullptr;
  if (posix_memalign(&p, huge ? kHugePage : 64, alloc) != 0 || p == nullptr) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (huge) madvise(p, alloc, MADV_HUGEPAGE);  // advice only: failure leaves 4 KiB pages
#endif
  data_ = static_cast<double*>(p);
  capacity_ = alloc / sizeof(double);
}

}  // namespace vox::synth
