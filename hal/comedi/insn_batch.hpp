#pragma once
// A comedi instruction list built once at configure() and issued every cycle without
// allocation: fixed arrays of instructions and their data, the data pointers bound at add().
// Not copyable or movable, since the instructions point into the object's own data.

#include <comedilib.h>

#include <array>
#include <cstddef>

#include "rig/hal/daq.hpp"

namespace rig::comedi {

class InsnBatch {
 public:
  // One instruction per analog line and at most one per digital line (a bank of 32 bits).
  static constexpr std::size_t kMaxInsns = hal::daq::kMaxAnalogLines + hal::daq::kMaxDigitalLines;
  // INSN_BITS uses two words (mask, bits); INSN_READ/INSN_WRITE with n = 1 one.
  static constexpr std::size_t kWordsPerInsn = 2;

  InsnBatch() = default;
  InsnBatch(const InsnBatch&) = delete;
  InsnBatch& operator=(const InsnBatch&) = delete;

  void clear() noexcept { size_ = 0; }
  // Non-RT. Appends an instruction with `n` data words (zeroed) and returns its index; the
  // caller has checked the capacity (kMaxInsns).
  std::size_t add(unsigned insn, unsigned subdevice, unsigned chanspec, unsigned n) noexcept;

  [[nodiscard]] std::size_t size() const noexcept { return size_; }
  [[nodiscard]] lsampl_t* data(std::size_t i) noexcept { return data_[i].data(); }
  [[nodiscard]] const lsampl_t* data(std::size_t i) const noexcept { return data_[i].data(); }
  [[nodiscard]] const comedi_insn& insn(std::size_t i) const noexcept { return insns_[i]; }

  // RT. The list to hand to COMEDI_INSNLIST.
  [[nodiscard]] comedi_insnlist* list() noexcept {
    list_ = {static_cast<unsigned>(size_), insns_.data()};
    return &list_;
  }

  // RT, async-signal-safe. Makes `into` an independent copy (its own data words), so that a
  // batch the kernel writes back into (INSN_BITS returns the line states in data[1]) can be
  // issued from several threads at once off one constant template.
  void copy_to(InsnBatch& into) const noexcept;

 private:
  std::array<comedi_insn, kMaxInsns> insns_{};
  std::array<std::array<lsampl_t, kWordsPerInsn>, kMaxInsns> data_{};
  comedi_insnlist list_{};
  std::size_t size_ = 0;
};

}  // namespace rig::comedi
