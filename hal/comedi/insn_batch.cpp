#include "comedi/insn_batch.hpp"

namespace rig::comedi {

std::size_t InsnBatch::add(unsigned insn, unsigned subdevice, unsigned chanspec,
                           unsigned n) noexcept {
  const std::size_t i = size_++;
  data_[i] = {};
  insns_[i] = {};
  insns_[i].insn = insn;
  insns_[i].n = n;
  insns_[i].data = data_[i].data();
  insns_[i].subdev = subdevice;
  insns_[i].chanspec = chanspec;
  return i;
}

void InsnBatch::copy_to(InsnBatch& into) const noexcept {
  into.size_ = size_;
  for (std::size_t i = 0; i < size_; ++i) {
    into.insns_[i] = insns_[i];
    into.data_[i] = data_[i];
    into.insns_[i].data = into.data_[i].data();
  }
}

}  // namespace rig::comedi
